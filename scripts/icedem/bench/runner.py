"""Run a deck through scripts/lmp-ice on N MPI ranks and read back what LAMMPS printed."""

from pathlib import Path

from icedem import deck, env
from icedem.deck import RunFailed

from . import logparse


def run_deck(text, workdir: Path, nranks=1, timeout=1200, nice=0, wrapper=None):
    """Run the bench input ``text`` as ``workdir/in.bench`` (icedem.deck.run); return (log text,
    wall seconds). ``wrapper`` is a list of words put before lmp (e.g. valgrind), serial only."""
    result = deck.run("bench", workdir, nprocs=nranks, text=text, timeout=timeout, nice=nice,
                      wrapper=wrapper)
    return result.log, result.wall_s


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
