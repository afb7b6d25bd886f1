"""make bench: throughput of the IceDEM styles against the engine's own, in one invocation.

    scripts/python-ice -m icedem.bench                      the full benchmark (docs/performance.*)
    scripts/python-ice -m icedem.bench --scale 0.02 --steps 20 --md /tmp/p.md --json /tmp/p.json

Every figure written comes from a run made by this invocation.
"""

import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import time
from pathlib import Path

from icedem import env

from . import callgrind, cases, metrics, report, runner, solution

DEFAULT_STEPS = {"sheet3d": 250, "sheet2d": 250, "pile": 400}
SCENES = ("sheet3d", "sheet2d", "pile", "two_floe", "ridge")


def parse_args(argv=None):
    ap = argparse.ArgumentParser(prog="python -m icedem.bench", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scale", type=float, default=1.0,
                    help="scene size factor (x; 1.0 is about 10k particles per scene, default 1.0)")
    ap.add_argument("--steps", type=int, default=None,
                    help="timed steps per run, for every scene (steps; default sheet 250, pile 400)")
    ap.add_argument("--warmup", type=int, default=20,
                    help="untimed steps before the timed run (steps, default 20)")
    ap.add_argument("--ranks", default="1,2",
                    help="MPI rank counts for the main cases, comma-separated (default 1,2)")
    ap.add_argument("--repeat", type=int, default=2,
                    help="run every case this many times, interleaved, and keep the fastest "
                         "(repeats, default 2)")
    ap.add_argument("--only", default=",".join(SCENES),
                    help=f"comma-separated subset of scenes ({', '.join(SCENES)})")
    ap.add_argument("--callgrind", choices=("yes", "no"), default="yes",
                    help="instruction counts per evaluation with valgrind (default yes)")
    ap.add_argument("--callgrind-scale", type=float, default=0.03,
                    help="scene size factor of the valgrind runs (x, default 0.03)")
    ap.add_argument("--callgrind-steps", type=int, default=40,
                    help="steps of each valgrind run (steps, default 40)")
    ap.add_argument("--callgrind-only", default="",
                    help="profile only the cases whose id contains this text")
    ap.add_argument("--floe-steps", type=int, default=2000,
                    help="timed steps of the two-floe deck for the time-to-solution estimate "
                         "(steps, default 2000)")
    ap.add_argument("--floe-fraction", type=float, default=0.15,
                    help="push of the two-floe run that reads the deck's time step, as a fraction "
                         "of the full push (-, default 0.15)")
    ap.add_argument("--ridge-steps", type=int, default=100,
                    help="timed steps of each full-size ridge_3d run (steps, default 100)")
    ap.add_argument("--ridge-warmup", type=int, default=50,
                    help="untimed steps of each ridge_3d run before the timed ones (steps, default 50)")
    ap.add_argument("--decks", default=str(env.ROOT / "input_decks"),
                    help="where the decks are (default: input_decks/ of this checkout)")
    ap.add_argument("--nice", type=int, default=0, help="run LAMMPS under nice -n N (-, niceness; default 0)")
    ap.add_argument("--workdir", default=str(env.ROOT / "build" / "bench"),
                    help="scratch directory for the runs (emptied first)")
    ap.add_argument("--md", default=str(env.ROOT / "docs" / "performance.md"),
                    help="report to write (default docs/performance.md)")
    ap.add_argument("--rerender", metavar="JSON",
                    help="run nothing: rewrite --md from the results in JSON (a previous run)")
    ap.add_argument("--json", default=str(env.ROOT / "docs" / "performance.json"),
                    help="results to write (default docs/performance.json)")
    args = ap.parse_args(argv)
    args.ranks = sorted({int(r) for r in args.ranks.split(",") if r.strip()})
    args.only = [s.strip() for s in args.only.split(",") if s.strip()]
    bad = [s for s in args.only if s not in SCENES]
    if bad:
        ap.error(f"unknown scene(s) {bad}; choose from {SCENES}")
    return args


def style_checker():
    lmp = env.lammps(quiet=True)
    cache = {}

    def have(category, style):
        key = (category, style)
        if key not in cache:
            cache[key] = bool(lmp.has_style(category, style))
        return cache[key]

    for key in (("bond", "ice/beam"), ("pair", "ice/contact"), ("pair", "ice/floe"),
                ("fix", "ice/buoyancy"), ("fix", "ice/drag")):
        have(*key)
    lmp.close()
    return have, cache


def machine_info():
    info = {"platform": platform.platform(), "python": sys.version.split()[0]}
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        for line in out.splitlines():
            key, _, value = line.partition(":")
            if key.strip() in ("Model name", "CPU(s)", "Thread(s) per core", "Core(s) per socket",
                               "Socket(s)", "Hypervisor vendor", "L2 cache", "L3 cache"):
                info[key.strip()] = value.strip()
    except OSError:
        pass
    info["load_average_start"] = os.getloadavg()
    try:
        import lammps as lammps_module
        info["lammps_python_module"] = getattr(lammps_module, "__version__", "?")
    except ImportError:
        pass
    try:
        info["git_commit"] = subprocess.run(["git", "-C", str(env.ROOT), "rev-parse", "HEAD"],
                                            capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(env.ROOT), "status", "--porcelain",
                                "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        info["git_dirty"] = bool(dirty)
    except OSError:
        pass
    return info


def _error_text(text):
    """The LAMMPS error line of a failed run (or the first line of the message)."""
    for line in text.splitlines():
        if line.startswith("ERROR"):
            return line.strip()[:300]
    return text.strip().splitlines()[0][:300] if text.strip() else "unknown error"


def log(msg):
    print(f"[bench {time.strftime('%H:%M:%S')}] {msg}", flush=True)


def main(argv=None):
    args = parse_args(argv)
    if args.rerender:
        results = json.loads(Path(args.rerender).read_text())
        Path(args.md).write_text(report.markdown(results, json_name=Path(args.rerender).name))
        log(f"rewrote {args.md} from {args.rerender}")
        return results
    env.plugin_path()  # a clear error if the plugin is not built
    t_start = time.time()
    workdir = Path(args.workdir)
    if workdir.exists():
        shutil.rmtree(workdir)
    workdir.mkdir(parents=True)
    have, styles = style_checker()
    meta = machine_info()
    meta["date_utc"] = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    meta["command"] = "python -m icedem.bench " + " ".join(argv if argv is not None else sys.argv[1:])
    meta["options"] = {k: env.repo_relative(v) for k, v in vars(args).items()}
    meta["styles_present"] = {f"{c} {s}": v for (c, s), v in styles.items()}
    log(f"styles present: {meta['styles_present']}")

    results = {"meta": meta, "scenes": {}, "cases": {}, "comparisons": [], "parallel": [],
               "callgrind": [], "time_to_solution": {}, "failures": []}
    for sc in _scenes(args, have, workdir, args.scale, args.warmup, args.ranks):
        _run_scene(sc, args, workdir, results)
    _dimension_ratios(results)
    _time_to_solution(args, workdir, results)
    if args.callgrind == "yes":
        _callgrind(args, have, workdir / "callgrind", results)
    _instruction_ratios(results)

    meta["load_average_end"] = os.getloadavg()
    meta["bench_wall_s"] = time.time() - t_start
    if results["failures"]:
        log(f"{len(results['failures'])} run(s) failed; see the Failures section of {args.md}")
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps(results, indent=1, default=str) + "\n")
    Path(args.md).parent.mkdir(parents=True, exist_ok=True)
    Path(args.md).write_text(report.markdown(results, json_name=Path(args.json).name))
    log(f"wrote {args.md} and {args.json} ({meta['bench_wall_s']:.0f} s)")
    return results


def _scenes(args, have, workdir, scale, warmup, ranks, steps=None):
    """The sheet and pile scenes of --only, at this scale and these ranks."""
    out = []
    for name in args.only:
        n = steps or args.steps or DEFAULT_STEPS.get(name)
        if name in ("sheet3d", "sheet2d"):
            out.append(cases.sheet_scene(3 if name == "sheet3d" else 2, scale, n, warmup, ranks,
                                         have, workdir))
        elif name == "pile":
            out.append(cases.pile_scene(scale, n, warmup, ranks, have, workdir))
    return out


def _record_failure(results, case, ranks, exc):
    results["failures"].append({"case": case, "ranks": ranks, "error": _error_text(str(exc))})


def _run_scene(sc, args, workdir, results):
    """Prepare a scene, run each case repeat times on each rank count (interleaved), keep the
    fastest run of each, and derive the scene's parallel efficiencies and comparisons."""
    log(f"{sc.name}: preparing ({sc.natoms} atoms)")
    _, prep_wall = runner.run_deck(sc.prep, workdir / sc.name / "prep", nranks=1,
                                   nice=args.nice)
    results["scenes"][sc.name] = {"title": sc.title, "natoms": sc.natoms,  # cases set below
                                  "neighbour": sc.neighbour, "params": sc.params,
                                  "prep_wall_s": prep_wall,
                                  "cases": [c.id for c in sc.cases]}
    raw = {c.id: {r: [] for r in c.ranks} for c in sc.cases}
    failed = {}
    for rep in range(args.repeat):
        for case in sc.cases:
            for r in case.ranks:
                tag = case.id.replace("/", "_") + f"_np{r}_rep{rep}"
                if (case.id, r) in failed:
                    continue
                try:
                    run = runner.bench_case(case.deck, workdir / sc.name / tag, r,
                                            case.steps, nice=args.nice)
                except (runner.RunFailed, ValueError, KeyError) as exc:
                    # one broken case must not take the whole benchmark down: record it
                    failed[(case.id, r)] = str(exc)
                    _record_failure(results, case.id, r, exc)
                    log(f"  {case.id} np{r}: FAILED ({_error_text(str(exc))})")
                    continue
                raw[case.id][r].append(run)
                log(f"  {case.id} np{r}: loop {run['loop_time_s']:.3f} s, "
                    f"CPU {run.get('cpu_use_percent')} %")
    for case in sc.cases:
        ok_ranks = [r for r in case.ranks if raw[case.id][r]]
        if not ok_ranks:
            continue
        case.ranks = ok_ranks
        derived = {str(r): metrics.derive(metrics.best(raw[case.id][r]), case.kind)
                   for r in case.ranks}
        results["cases"][case.id] = {"scene": sc.name, "label": case.label,  # ran
                                     "family": case.family, "kind": case.kind,
                                     "how": case.how, "steps": case.steps,
                                     "raw": {str(r): raw[case.id][r] for r in case.ranks},
                                     "best": derived}
        if 1 in case.ranks:
            for r in case.ranks:
                if r > 1:
                    results["parallel"].append({
                        "case": case.id, "ranks": r,
                        "efficiency": metrics.parallel_efficiency(derived["1"], derived[str(r)]),
                        "efficiency_cpu": metrics.parallel_efficiency(derived["1"],
                                                                      derived[str(r)], True),
                        "target": 0.85 if sc.name in ("sheet3d", "pile")
                        and case.family == "icedem" else None})
    results["scenes"][sc.name]["cases"] = [c.id for c in sc.cases if c.id in results["cases"]]
    for comp in sc.comparisons:
        num = results["cases"].get(comp.numerator, {}).get("best", {}).get(str(comp.ranks))
        den = results["cases"].get(comp.denominator, {}).get("best", {}).get(str(comp.ranks))
        results["comparisons"].append({
            "name": comp.name, "numerator": comp.numerator, "denominator": comp.denominator,
            "metric": comp.metric, "ranks": comp.ranks, "group": comp.group,
            "target": comp.target, "value": metrics.ratio(num, den, comp.metric),
            "value_cpu": metrics.ratio(num, den, comp.metric, cpu=True)})


def _dimension_ratios(results):
    """2D against 3D: the same lattice and bond count, one bond law in each dimension."""
    for fam, cid in (("icedem", "ice-beam"), ("engine", "bpm-rotational")):
        a = results["cases"].get(f"sheet2d/{cid}", {}).get("best", {}).get("1")
        b = results["cases"].get(f"sheet3d/{cid}", {}).get("best", {}).get("1")
        if a and b:
            results["comparisons"].append({
                "name": f"2D / 3D ({cid.replace('-', '/', 1) if cid == 'ice-beam' else 'bpm/rotational'}), bond time per evaluation",
                "numerator": f"sheet2d/{cid}", "denominator": f"sheet3d/{cid}", "metric": "cost",
                "ranks": 1, "group": "feature" if fam == "icedem" else "reference",
                "target": None, "value": metrics.ratio(a, b, "cost"),
                "value_cpu": metrics.ratio(a, b, "cost", cpu=True)})


def _time_to_solution(args, workdir, results):
    """The decks' studies, timed at their own sizes (bench/solution.py)."""
    if "two_floe" in args.only:
        log("two-floe: time to solution")
        try:
            results["time_to_solution"]["two_floe_2d"] = solution.two_floe(
                Path(args.decks), workdir / "two_floe", args.floe_steps, args.floe_fraction,
                args.nice, log)
        except (runner.RunFailed, ValueError, KeyError) as exc:
            results["time_to_solution"]["two_floe_2d"] = {
                "status": "failed", "note": f"the two-floe deck failed: {_error_text(str(exc))}"}
            _record_failure(results, "two_floe_2d", 1, exc)
    if "ridge" in args.only:
        log("ridge_3d: time to solution")
        try:
            results["time_to_solution"]["ridge_3d"] = solution.ridge(
                Path(args.decks), workdir / "ridge_3d", args.ridge_steps, args.ridge_warmup,
                args.nice, log)
        except (runner.RunFailed, ValueError, KeyError) as exc:
            results["time_to_solution"]["ridge_3d"] = {
                "status": "failed", "note": f"the ridge deck failed: {_error_text(str(exc))}"}
            _record_failure(results, "ridge_3d", 1, exc)


def _callgrind(args, have, cg_dir, results):
    """Instruction counts of a small copy of each scene, for every case that ran timed."""
    if not callgrind.available():
        results["callgrind_note"] = "valgrind/callgrind_annotate not found: skipped"
        return
    for sc in _scenes(args, have, cg_dir, args.callgrind_scale, 0, [1], args.callgrind_steps):
        runner.run_deck(sc.prep, cg_dir / sc.name / "prep", nranks=1, nice=args.nice)
        for case in sc.cases:
            if args.callgrind_only and args.callgrind_only not in case.id:
                continue
            if case.id not in results["cases"]:
                continue  # it failed (or did not run) in the timed part
            log(f"callgrind {case.id}")
            try:
                res = callgrind.profile_case(case, cg_dir / case.id.replace("/", "_"), 0,
                                             args.callgrind_steps)
            except (runner.RunFailed, ValueError, KeyError) as exc:
                _record_failure(results, f"callgrind {case.id}", 1, exc)
                continue
            res["scale"] = args.callgrind_scale
            res["label"] = case.label
            res["family"] = case.family
            results["callgrind"].append(res)


def _instruction_ratios(results):
    """The same ratios by instruction count and cycle estimate, where callgrind profiled both
    sides."""
    ir = {c["case"]: c for c in results["callgrind"]}
    for comp in results["comparisons"]:
        a, b = ir.get(comp["numerator"]), ir.get(comp["denominator"])
        if not (a and b):
            continue
        for key, per_eval, per_step in (("ir_ratio", "ir_per_eval", ("force_ir_per_atom_step",
                                                                     "modify_ir_per_atom_step")),
                                        ("cest_ratio", "cest_per_eval",
                                         ("force_cest_per_atom_step", "modify_cest_per_atom_step"))):
            if comp["metric"] in ("kernel", "cost") and a.get(per_eval) and b.get(per_eval):
                # kernel: a speed ratio (fewer instructions is faster); cost: on / off
                x, y = a[per_eval], b[per_eval]
                comp[key] = y / x if comp["metric"] == "kernel" else x / y
            elif comp["metric"] == "loop":
                # fixes: per atom-step in the force kernels plus Modify (the fixes)
                x = sum(a[k] or 0 for k in per_step)
                y = sum(b[k] or 0 for k in per_step)
                if x and y:
                    comp[key] = x / y


if __name__ == "__main__":
    sys.exit(1 if main().get("failures") else 0)
