"""make accuracy: error against run time of the closed-form cases.

    python -m icedem.accuracy --size smoke --out build/accuracy-smoke   (a few minutes; CI)
    python -m icedem.accuracy --size full                               (docs/accuracy.md)
"""

import argparse
import json
import sys
import time
from pathlib import Path

from icedem import env

from . import cases, report, static, study


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.accuracy", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", choices=("smoke", "full"), default="full",
                        help="smoke: 4 steps per case, a few minutes; full: 5-8 steps per case, "
                             "writes docs/accuracy.md (default full)")
    parser.add_argument("--out", type=Path, default=None,
                        help="output directory (default docs/ for full, build/accuracy-smoke "
                             "for smoke)")
    parser.add_argument("--only", nargs="*", default=None, help="run only these cases (names)")
    parser.add_argument("--work", type=Path, default=None,
                        help="scratch directory of the runs (default build/accuracy-SIZE-runs)")
    args = parser.parse_args(argv)
    out = args.out or (env.ROOT / "docs" if args.size == "full" else
                       env.ROOT / "build" / "accuracy-smoke")
    figs = out / "accuracy"
    figs.mkdir(parents=True, exist_ok=True)
    work = args.work or env.ROOT / "build" / f"accuracy-{args.size}-runs"
    start = time.time()
    results = []
    every = (cases.dynamic_cases(args.size, work) +
             static.static_cases(args.size, cases.DT_FACTORS[args.size]))
    for case in every:
        if args.only and case.name not in args.only:
            continue
        print(f"accuracy: {case.name} ({case.title})", flush=True)
        result = study.summary(case, study.sweep(case, work, log=lambda m: print(m, flush=True)))
        report.write_csv(figs / f"{case.name}.csv", result)
        report.figure(figs / f"{case.name}.png", result)
        results.append(result)
    command = "python -m icedem.accuracy " + " ".join(argv if argv is not None else sys.argv[1:])
    (out / "accuracy.md").write_text(report.markdown(results, command.strip(), args.size))
    (figs / "accuracy.json").write_text(json.dumps(results, indent=1) + "\n")
    bad = [r["case"] for r in results if not r["agrees"]]
    print(f"accuracy: {len(results)} cases in {time.time() - start:.0f} s -> {out / 'accuracy.md'}"
          + (f"; orders differ from the expected ones: {', '.join(bad)}" if bad else ""))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
