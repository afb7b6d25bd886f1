"""Cost of fix ice/guard: the bench scenes with and without the guard, back to back.

    scripts/python-ice -m icedem.bench.guard_cost [--scale 0.5] [--steps 2000] [--repeat 3]
                                                  [--callgrind] [--guard "every 10"]

For each scene (the rubble pile with ice/contact, friction and plastic limit; the 3D sheet with
ice/beam), the timed run is made alternately without and with ``fix guard all ice/guard`` (the
deck default), ``--repeat`` times each (0: no timed runs); the fastest loop time of each is kept, and the ratio of
the two is the guard's cost. With ``--callgrind``, a small copy of each scene (``--cg-scale`` 0.1,
``--cg-steps`` 300) is also run under valgrind's callgrind, and the ratio of the instructions executed inside
``Verlet::run`` is printed: unlike wall time, it is free of the load of a shared machine.
Nothing of the scenes is changed but the one fix line.
"""

import argparse
import re
import subprocess
import tempfile
from pathlib import Path

from . import logparse, runner, scenes


def _scenes(scale, steps):
    pile = scenes.PileParams(scale=scale)
    sheet = scenes.SheetParams(scale=scale)
    return [
        ("pile/ice-contact, friction + plastic limit", scenes.pile_prep(pile, "data.pile"),
         lambda extra, n: scenes.pile_bench(pile, "data.pile", scenes.pile_pair_ice(pile), 20, n, extra=extra)),
        ("sheet3d/ice-beam, break yes", scenes.sheet_prep(sheet, "data.sheet"),
         lambda extra, n: scenes.sheet_bench(sheet, "data.sheet", scenes.sheet_bond_ice(sheet), 20, n,
                                             extra=extra)),
    ]


def _loop_time(log, steps):
    run = logparse.timed_run(log, steps)
    return run["loop_time_s"], run["sections"].get("Modify", {}).get("avg_s")


def _callgrind_ir(deck, workdir):
    out = workdir / "callgrind.out"
    wrapper = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", "--collect-atstart=no",
               "--toggle-collect=LAMMPS_NS::Verlet::run(int)"]
    runner.run_deck(deck, workdir, nranks=1, wrapper=wrapper, timeout=1800)
    ann = subprocess.run(["callgrind_annotate", str(out)], capture_output=True, text=True, check=True).stdout
    m = re.search(r"^\s*([\d,]+)\s+(?:\([^)]*\)\s+)?PROGRAM TOTALS", ann, flags=re.M)
    return int(m.group(1).replace(",", ""))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", type=float, default=0.5)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--guard", default="", help="keywords of the guard line (default: none, the deck default)")
    ap.add_argument("--callgrind", action="store_true")
    ap.add_argument("--cg-scale", type=float, default=0.1)
    ap.add_argument("--cg-steps", type=int, default=300)
    args = ap.parse_args(argv)
    guard = f"fix guard all ice/guard {args.guard}".rstrip() + "\n"
    with tempfile.TemporaryDirectory(prefix="guard_cost_") as tmp:
        tmp = Path(tmp)
        for name, prep, bench in _scenes(args.scale, args.steps):
            work = tmp / re.sub(r"\W+", "_", name)
            if args.repeat > 0:
                runner.run_deck(prep, work)
            best = {"without": None, "with": None}
            for _ in range(args.repeat):
                for key, extra in (("without", ""), ("with", guard)):
                    log, _ = runner.run_deck(bench(extra, args.steps), work)
                    t, _ = _loop_time(log, args.steps)
                    best[key] = t if best[key] is None else min(best[key], t)
            if args.repeat > 0:
                ratio = best["with"] / best["without"]
                print(f"{name}: {args.steps} steps, fastest of {args.repeat}: without {best['without']:.4g} s, "
                      f"with {best['with']:.4g} s, ratio {ratio:.4f} ({100 * (ratio - 1):+.2f} %)")
            if args.callgrind:
                cwork = tmp / (work.name + "_cg")
                prep_small = [p for n, p, _ in _scenes(args.cg_scale, 0) if n == name][0]
                bench_small = [b for n, _, b in _scenes(args.cg_scale, 0) if n == name][0]
                runner.run_deck(prep_small, cwork)
                ir = {key: _callgrind_ir(bench_small(extra, args.cg_steps), cwork)
                      for key, extra in (("without", ""), ("with", guard))}
                r = ir["with"] / ir["without"]
                print(f"{name}: callgrind, scale {args.cg_scale}, {args.cg_steps} steps, instructions in "
                      f"Verlet::run: without "
                      f"{ir['without']:,}, with {ir['with']:,}, ratio {r:.4f} ({100 * (r - 1):+.2f} %)")


if __name__ == "__main__":
    main()
