"""The one way IceDEM runs a deck: ``icedem.deck.run``, used by every driver, the benchmark and
the tests.

    from icedem import deck
    result = deck.run("two_floe_2d", "out/h1", {"h": 1.0}, nprocs=2)
    result.log            # log.lammps as text; result.wall_s: seconds the run took
    deck.defaults("two_floe_2d")["h"]                      # the deck's own default, 1.0

A run is ``scripts/lmp-ice`` (the engine with the plugin auto-loaded, under the venv's mpirun
for ``nprocs > 1``) in its own working directory, so runs can go side by side and a failing
run cannot take the caller down. ``ICEDEM_LMP``/``ICEDEM_MPIRUN`` select another LAMMPS (the
cluster build, docs/install.md), as for scripts/lmp-ice itself.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

from icedem import env

#: scripts/lmp-ice: lmp with the IceDEM plugin and the library paths set
LMP_ICE = env.ROOT / "scripts" / "lmp-ice"
DECKS = env.ROOT / "input_decks"


class RunFailed(RuntimeError):
    """A deck run failed: the message holds the command, the exit code and the log's tail."""


@dataclass
class Result:
    workdir: Path
    returncode: int
    log: str
    stdout: str
    stderr: str
    wall_s: float
    stopped: bool = False     # ended by the caller's ``stop`` (terminated), not by the deck

    @property
    def failed(self) -> bool:
        # a LAMMPS error starts its line ("ERROR: ..." or "ERROR on proc N: ..."); decks may
        # echo the word inside their own checks
        if re.search(r"^ERROR", self.log, flags=re.M):
            return True
        return self.returncode != 0 and not self.stopped


def path(deck) -> Path:
    """The input file of a deck: a name under input_decks/ (``two_floe_2d``) or a path."""
    p = Path(deck)
    if p.is_file():
        return p
    named = DECKS / str(deck) / f"in.{deck}"
    if named.is_file():
        return named
    known = sorted(d.name for d in DECKS.iterdir() if (d / f"in.{d.name}").is_file())
    raise FileNotFoundError(f"no deck {deck!r}: neither a file nor one of {known}")


_INDEX = re.compile(r"^\s*variable\s+(\w+)\s+index\s+(\S+)", re.M)


def defaults(deck) -> dict:
    """The deck's documented defaults: each ``variable NAME index VALUE`` line, the value as a
    float where it is a number (what ``-var NAME VALUE`` overrides)."""
    out = {}
    for name, value in _INDEX.findall(path(deck).read_text()):
        try:
            out[name] = float(value)
        except ValueError:
            out[name] = value
    return out


def _command(nprocs, wrapper, base_env):
    if wrapper:
        # the engine itself, not the lmp-ice shell wrapper, so that a tool such as valgrind sees
        # only lmp; the library and plugin paths are those lmp-ice sets
        import lammps as lammps_module
        lmp = Path(lammps_module.__file__).resolve().parent / "lmp"
        run_env = dict(base_env)
        run_env["LD_LIBRARY_PATH"] = f"{Path(sys.prefix) / 'lib'}:{run_env.get('LD_LIBRARY_PATH', '')}"
        run_env["LAMMPS_PLUGIN_PATH"] = str(env.build_dir())
        run_env.setdefault("OMP_NUM_THREADS", "1")
        if nprocs != 1:
            raise ValueError("deck.run: a wrapper runs serial only")
        return list(wrapper) + [str(lmp)], run_env
    return [str(LMP_ICE), "-np", str(nprocs)], dict(base_env)


def _own_mpi_session_dir(run_env: dict):
    """Open MPI 4's mpirun makes its session directory /tmp/ompi.<host>.<uid> at start, and two
    mpiruns started in the same instant on one node can race for it ("A call to mkdir was
    unable to create the desired directory ... File exists", a known Open MPI defect; the tests
    start several at once): each run gets a directory of its own, removed after it, unless the
    caller chose one. MPICH's mpirun ignores the variable. Returns the directory made, or None."""
    if "OMPI_MCA_orte_tmpdir_base" in run_env:
        return None
    session = tempfile.mkdtemp(prefix="icedem-mpi-")
    run_env["OMPI_MCA_orte_tmpdir_base"] = session
    return session


def run(deck, workdir, variables: dict | None = None, nprocs: int = 1, *, text: str | None = None,
        timeout: float | None = None, log: str = "log.lammps", check: bool = True, nice: int = 0,
        wrapper: list | None = None, args: list | None = None, cite: str | None = None,
        env: dict | None = None, stop=None, poll_s: float = 5.0) -> Result:
    """Run a deck in ``workdir`` (created) with ``-var`` settings on ``nprocs`` ranks.

    ``deck`` is a deck name or an input file; with ``text`` the input is that text instead,
    written to ``workdir/in.<deck>`` (the benchmark's edited decks, the tests' small scenes).
    ``check``: raise :class:`RunFailed` when the run fails. ``nice``: run under nice -n N.
    ``wrapper``: words before lmp (valgrind; serial only). ``args``: more lmp arguments.
    ``cite``: write the papers of the styles used to this file (LAMMPS's -cite); default none.
    ``env``: the environment of the run (default this process's; e.g. one that selects the
    cluster build through ICEDEM_LMP and ICEDEM_MPIRUN, docs/install.md).
    ``stop``: a function called every ``poll_s`` seconds while the run goes on; when it returns
    True the run is terminated (SIGTERM) and the result says ``stopped``.
    """
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    if text is not None:
        input_file = workdir / f"in.{Path(str(deck)).name}"
        input_file.write_text(text)
    else:
        input_file = path(deck).resolve()
    cmd, run_env = _command(nprocs, wrapper, os.environ if env is None else env)
    cmd += (["-cite", cite] if cite else ["-nocite"])
    cmd += ["-in", str(input_file), "-log", log, "-screen", "none"]
    for key, value in (variables or {}).items():
        cmd += ["-var", str(key), str(value)]
    cmd += list(args or [])
    if nice:
        cmd = ["nice", "-n", str(nice)] + cmd
    session = _own_mpi_session_dir(run_env)
    start = time.perf_counter()
    stopped = False
    try:
        if stop is None:
            proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                                  env=run_env)
            stdout, stderr = proc.stdout, proc.stderr
        else:
            proc = subprocess.Popen(cmd, cwd=workdir, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                    text=True, env=run_env)
            while True:
                try:
                    stdout, stderr = proc.communicate(timeout=poll_s)   # retrying loses no output
                    break
                except subprocess.TimeoutExpired:
                    if timeout is not None and time.perf_counter() - start > timeout:
                        proc.kill()
                        proc.communicate()
                        raise
                    if not stopped and stop():
                        stopped = True
                        proc.terminate()
    finally:
        if session:
            shutil.rmtree(session, ignore_errors=True)
    wall = time.perf_counter() - start
    log_file = workdir / log
    result = Result(workdir, proc.returncode, log_file.read_text() if log_file.exists() else "",
                    stdout, stderr, wall, stopped)
    if check and result.failed:
        tail = "\n".join(result.log.splitlines()[-15:])
        raise RunFailed(f"{' '.join(cmd)}\nin {workdir} failed ({proc.returncode}):\n"
                        f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}\n{tail}")
    return result
