"""Shared fixtures: LAMMPS with the IceDEM plugin, in-process and under mpirun.

Run through ``make test`` (or ``scripts/python-ice -m pytest tests``), which builds the plugin
and sets the library paths.
"""

import re
from pathlib import Path

import pytest

from icedem import deck, env

ROOT = env.ROOT


@pytest.fixture
def make_lmp():
    """Factory of in-process LAMMPS instances with the plugin loaded; all closed after the test."""
    instances = []

    def factory(*cmdargs):
        lmp = env.lammps(cmdargs=list(cmdargs), quiet=True)
        instances.append(lmp)
        return lmp

    yield factory
    for lmp in instances:
        lmp.close()


@pytest.fixture
def lmp(make_lmp):
    """One in-process LAMMPS instance with the plugin loaded."""
    return make_lmp()


def run_commands(lmp, text: str) -> None:
    """Feed a block of LAMMPS input, one command a line (``#`` comments allowed)."""
    lmp.commands_string(text)


def lammps_error(lmp, text: str) -> str:
    """Run input that must fail, and return the LAMMPS error message."""
    with pytest.raises(Exception) as excinfo:
        lmp.commands_string(text)
    message = str(excinfo.value)
    assert "ERROR" in message, message
    return message


class MpiRun:
    """Result of a deck run under mpirun: log text and the run directory."""

    def __init__(self, workdir: Path, log: str):
        self.workdir = workdir
        self.log = log

    def thermo(self):
        """The last thermo table of the log, as a list of dicts of floats."""
        tables = re.findall(r"^\s*Step .*?\n(?=Loop time)", self.log, flags=re.M | re.S)
        if not tables:
            raise AssertionError("no thermo table in log")
        lines = tables[-1].strip().splitlines()
        keys = lines[0].split()
        rows = []
        for line in lines[1:]:
            fields = line.split()
            if len(fields) == len(keys):
                try:
                    rows.append(dict(zip(keys, map(float, fields))))
                except ValueError:
                    continue
        return rows


@pytest.fixture
def run_mpi(tmp_path):
    """Run LAMMPS input text on N ranks with scripts/lmp-ice, in its own directory.

    ``run_mpi(text, nprocs, name="run", variables={"x": 1}, timeout=300)``
    """

    def runner(text, nprocs=1, name="run", variables=None, timeout=300, expect_fail=False):
        workdir = tmp_path / f"{name}-np{nprocs}"
        result = deck.run("test", workdir, variables, nprocs, text=text, timeout=timeout,
                          check=not expect_fail)
        if expect_fail:
            assert result.returncode != 0 or "ERROR" in result.log, "the run was expected to fail"
        return MpiRun(workdir, result.log)

    return runner
