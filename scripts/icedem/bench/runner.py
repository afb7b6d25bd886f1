"""Run a deck through scripts/lmp-ice on N MPI ranks and read back what LAMMPS printed."""

import os
import re
import sys
import subprocess
import time
from pathlib import Path

from icedem import env

from . import logparse

LMP_ICE = env.ROOT / "scripts" / "lmp-ice"


class RunFailed(RuntimeError):
    pass


def run_deck(text, workdir: Path, nranks=1, timeout=1200, nice=0, wrapper=None):
    """Write ``in.bench`` in ``workdir`` and run it; return (log text, wall seconds).

    ``wrapper`` is a list of words put before lmp (e.g. valgrind), serial only."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "in.bench").write_text(text)
    run_env = dict(os.environ)
    if wrapper:
        # the engine itself, not the lmp-ice shell wrapper, so the tool sees only lmp; set the
        # library and plugin paths lmp-ice would set
        import lammps as lammps_module
        lmp = Path(lammps_module.__file__).resolve().parent / "lmp"
        venv_lib = Path(sys.prefix) / "lib"
        run_env["LD_LIBRARY_PATH"] = f"{venv_lib}:{run_env.get('LD_LIBRARY_PATH', '')}"
        run_env["LAMMPS_PLUGIN_PATH"] = str(env.build_dir())
        run_env.setdefault("OMP_NUM_THREADS", "1")
        cmd = list(wrapper) + [str(lmp)]
    else:
        cmd = [str(LMP_ICE), "-np", str(nranks)]
    cmd += ["-nocite", "-in", "in.bench", "-log", "log.lammps", "-screen", "none"]
    if nice:
        cmd = ["nice", "-n", str(nice)] + cmd
    start = time.perf_counter()
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=timeout,
                          env=run_env)
    wall = time.perf_counter() - start
    log_file = workdir / "log.lammps"
    log = log_file.read_text() if log_file.exists() else ""
    # a LAMMPS error starts its line ("ERROR: ..." or "ERROR on proc N: ..."); decks may echo
    # the word inside their own checks
    if proc.returncode != 0 or re.search(r"^ERROR", log, flags=re.M):
        tail = "\n".join(log.splitlines()[-15:])
        raise RunFailed(f"{' '.join(cmd)} in {workdir} failed ({proc.returncode}):\n"
                        f"{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}\n{tail}")
    return log, wall


def bench_case(text, workdir, nranks, steps, nice=0):
    """Run a bench deck; return the timed run's summary with the interaction counts."""
    log, wall = run_deck(text, workdir, nranks=nranks, nice=nice)
    run = logparse.timed_run(log, steps)
    marks = logparse.bench_lines(log)
    if "DONE" not in marks:
        raise RunFailed(f"{workdir}: the deck did not finish (no BENCH_DONE line)")
    run["count_start"] = marks["COUNT0"][0]
    run["count_end"] = marks["COUNT1"][0]
    run["process_wall_s"] = wall
    run["workdir"] = env.repo_relative(workdir)
    return run
