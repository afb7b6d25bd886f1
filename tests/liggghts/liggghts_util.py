"""Helpers of tests/liggghts: run ice-liggghts (Debian's Open MPI for several ranks), read logs
and dumps, and run the same deck through LAMMPS for comparison."""

import os
import re
import subprocess
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
DECKS = ROOT / "input_decks"
LAUNCHER = Path(os.environ.get("ICEDEM_LIGGGHTS", ROOT / "build-liggghts" / "ice-liggghts"))
MPIRUN = os.environ.get("ICEDEM_LIGGGHTS_MPIRUN", "mpirun.openmpi")


class Run:
    def __init__(self, workdir, proc):
        self.workdir = Path(workdir)
        self.returncode = proc.returncode
        self.stdout = proc.stdout
        self.stderr = proc.stderr
        log = self.workdir / "log.liggghts"
        self.log = log.read_text(errors="replace") if log.exists() else ""

    @property
    def failed(self):
        return self.returncode != 0 or re.search(r"^ERROR", self.log + self.stdout, flags=re.M) is not None

    def error(self):
        """The engine's error line(s), from the log or the screen."""
        return "\n".join(re.findall(r"^ERROR.*$", self.log + "\n" + self.stdout, flags=re.M))

    def thermo(self):
        """Rows of the last thermo table: a list of dicts of floats."""
        tables = re.findall(r"^\s*Step .*?\n(?=Loop time)", self.log, flags=re.M | re.S)
        assert tables, f"no thermo table in {self.workdir}/log.liggghts"
        lines = tables[-1].strip().splitlines()
        keys = lines[0].split()
        return [dict(zip(keys, map(float, line.split()))) for line in lines[1:]
                if len(line.split()) == len(keys)]


def run(deck, workdir, variables=None, nprocs=1, text=None, expect_fail=False, timeout=300):
    """Run a LIGGGHTS input file (or ``text``, written to workdir/in.test) on ``nprocs`` ranks."""
    assert LAUNCHER.is_file(), f"no launcher at {LAUNCHER}: run 'make liggghts' (docs/install.md)"
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    if text is not None:
        deck = workdir / "in.test"
        deck.write_text(text)
    cmd = [str(LAUNCHER), "-in", str(Path(deck).resolve()), "-log", "log.liggghts"]
    for key, value in (variables or {}).items():
        cmd += ["-var", str(key), str(value)]
    if nprocs > 1:
        cmd = [MPIRUN, "--allow-run-as-root", "--oversubscribe", "-np", str(nprocs)] + cmd
    # errors="replace": an error line of LIGGGHTS 3.8 is followed, one time in five, by a "comment from
    # the off" that it prints from freed memory (docs/liggghts.md)
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, errors="replace", timeout=timeout)
    result = Run(workdir, proc)
    if expect_fail:
        assert result.failed, f"{' '.join(cmd)} was expected to fail:\n{result.log[-2000:]}"
    else:
        assert not result.failed, (f"{' '.join(cmd)} in {workdir} failed ({proc.returncode}):\n"
                                   f"{proc.stdout[-3000:]}\n{proc.stderr[-2000:]}")
    return result


def read_dump(path):
    """A custom dump as {step: {column: array ordered by id}}."""
    frames, lines, i = {}, Path(path).read_text().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            natoms = int(lines[i + 3])
            columns = lines[i + 8].split()[2:]
            rows = np.array([[float(x) for x in lines[i + 9 + k].split()] for k in range(natoms)])
            rows = rows[np.argsort(rows[:, columns.index("id")])]
            frames[step] = {c: rows[:, k] for k, c in enumerate(columns)}
            i += 9 + natoms
        else:
            i += 1
    return frames


def relative_difference(a, b, columns):
    """Largest |a - b| / max(|a|, |b|, 1) over the common steps and the given columns."""
    common = sorted(set(a) & set(b))
    assert common, "no common dump steps"
    worst = 0.0
    for step in common:
        for c in columns:
            scale = np.maximum(np.maximum(np.abs(a[step][c]), np.abs(b[step][c])), 1.0)
            worst = max(worst, float(np.max(np.abs(a[step][c] - b[step][c]) / scale)))
    return worst


def thermo_table(log):
    """The last thermo table of a log file (either engine) as an array (the engines head the
    columns differently)."""
    lines = Path(log).read_text(errors="replace").splitlines()
    head = max(k for k, line in enumerate(lines) if line.split()[:1] == ["Step"])
    rows = []
    for line in lines[head + 1:]:
        if line.startswith("Loop time"):
            break
        rows.append([float(v) for v in line.split()])
    return np.array(rows)
