"""Command line of the ridge study: ``python -m icedem.ridge {study,status,park,analyse,timestep,thickness,variants,repose}``.

    python -m icedem.ridge study --size full --lengths 10 --realisations 2 --nice 10
    python -m icedem.ridge study --size full --lengths 10 --only 2     # one realisation, e.g. beside another
    python -m icedem.ridge study --size full --lengths 10 --only 1 --thickness 1.5 --set delta_stop 20
    python -m icedem.ridge status input_decks/ridge_3d/results/runs
    python -m icedem.ridge park input_decks/ridge_3d/results/runs     # before committing unfinished runs
    python -m icedem.ridge analyse input_decks/ridge_3d/results/runs --window 30 60
    python -m icedem.ridge timestep --window 5 20 --quarter results/runs_quarter_dt   # dt, dt/2 and dt/4
    python -m icedem.ridge thickness 0.95=results/runs 1.5=results/thickness/h1.5   # F/L against h
    python -m icedem.ridge variants periodic=results/periodic/L10_r1   # one setting changed, against runs/
    python -m icedem.ridge repose --mu-r 0 0.1 0.3      # slope angles of the rubble (in.repose)

``study`` runs one process at a time, each realisation to its δ, and is safe to stop: called
again it continues every run from its newest restart file. With ``--time-limit MIN`` (a
cluster job's wall time) it ends the run under way at a checkpoint before MIN minutes
(runs.CheckpointDeadline: its first checkpoint at the latest, so leave a chunk's time spare)
and exits with status 3; the same command continues. ``--only R`` runs realisation R
alone, so that two commands can share two cores.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from icedem import env
from icedem.ridge import runs

RESULTS = env.ROOT / "input_decks" / "ridge_3d" / "results"
#: the exit status of ``study`` when its time limit ended a run before its δ
TIME_LIMIT_STATUS = 3


def _study(args) -> int:
    params, extra = None, {}
    if args.thickness:
        # the uneven edge keeps its size in thicknesses (the deck's defaults: amplitude h,
        # correlation length 3 h)
        params = runs.DeckParams.for_thickness(args.thickness)
        extra = {"edge_amp": args.thickness, "edge_corr": 3.0 * args.thickness}
    extra.update(dict(args.set))
    deadline = time.time() + 60.0 * args.time_limit if args.time_limit else None
    for length in args.lengths:
        count = args.realisations or runs.REALISATIONS.get(length, 2)
        for r in ([args.only] if args.only else range(1, count + 1)):
            rundir = runs.run_dir(args.out, length, r)
            target = float(dict(args.set).get("delta", runs.SIZES[args.size]["delta"]))
            if runs.pushed_to(rundir, target):
                print(f"ridge_3d: {rundir.name} already at delta = {target:g} m", flush=True)
                continue
            cp = runs.resume_point(rundir)
            left_min = (deadline - time.time()) / 60.0 if deadline else 0.0
            if deadline and left_min <= 0.0:
                print(f"ridge_3d: time limit reached; {rundir.name} and the runs after it not started "
                      "(the same command continues)", flush=True)
                return TIME_LIMIT_STATUS
            print(f"ridge_3d: {rundir.name}: L = {length:g} m, realisation {r} (seed {runs.seed_of(r)}), "
                  f"size {args.size}, {'resuming from ' + cp.name if cp else 'fresh'}; progress: "
                  f"tail -f {rundir}/log.*.lammps", flush=True)
            started = time.time()
            sitting = runs.run_one(rundir, length, args.size, r, args.np, params=params, extra=extra,
                                   nice=args.nice, time_limit_min=left_min)
            took = f"in {time.time() - started:.0f} s, delta = {sitting['delta_reached']:g} m"
            if sitting.get("stopped"):
                print(f"ridge_3d: {rundir.name} ended at its checkpoint for the time limit {took}; "
                      "the same command continues it", flush=True)
                return TIME_LIMIT_STATUS
            print(f"ridge_3d: {rundir.name} done {took}", flush=True)
    return 0


def _status(args) -> int:
    for row in runs.status(args.root):
        eta = f", ETA {row['eta_s'] / 3600:.1f} h at this rate" if row["eta_s"] else ""
        parked = f", parked {row['parked']}" if row["parked"] else ""
        print(f"{row['run']}: delta {row['delta_reached']:.2f} of {row['delta']:g} m, "
              f"{row['wall_s'] / 3600:.2f} h so far, checkpoint {row['checkpoint']}{parked}{eta}")
    return 0


def _park(args) -> int:
    found = sorted(p.parent for p in Path(args.root).glob("*/run.json"))
    if not found:
        print(f"ridge_3d: no runs (*/run.json) under {args.root}", file=sys.stderr)
        return 1
    for rundir in found:
        written = runs.park(rundir)
        total = sum(p.stat().st_size for p in (rundir / runs.PARKED).glob("*.xz"))
        print(f"{rundir.name}: {len(written)} file(s) parked anew, {total / 1e6:.2f} MB in {rundir / runs.PARKED}")
    print("commit the parked/ directories with the runs' records; python -m icedem.ridge study resumes from them")
    return 0


def _key_dir_pairs(parser, items, form: str) -> list:
    """KEY=DIR arguments as (KEY, Path) pairs; a missing DIR is a usage error ending in ``form``."""
    pairs = []
    for item in items:
        key, _, directory = item.partition("=")
        if not directory:
            parser.error(f"{form}, got {item!r}")
        pairs.append((key, Path(directory)))
    return pairs


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.ridge",
                                     description="3D ridge-length study (input_decks/ridge_3d).")
    sub = parser.add_subparsers(dest="command", required=True)
    study = sub.add_parser("study", help="run (or continue) the realisations of each ridge length")
    study.add_argument("--size", choices=sorted(runs.SIZES), default="full",
                       help="scene size (default full: the published 100 m floe, delta = 60 m)")
    study.add_argument("--lengths", type=float, nargs="+", default=[10.0, 30.0, 60.0],
                       help="ridge lengths L (m; default 10 30 60, the order of the study's runs)")
    study.add_argument("--realisations", type=int, default=0,
                       help="realisations per length (count; default the study's: 3 at 60 m, else 2)")
    study.add_argument("--only", type=int, default=0, metavar="R",
                       help="run only realisation R of each length (count, from 1; default all)")
    study.add_argument("--np", type=int, default=1, help="MPI ranks per run (count, default 1)")
    study.add_argument("--nice", type=int, default=10, help="nice level of the runs (-, default 10)")
    study.add_argument("--out", type=Path, default=RESULTS / "runs",
                       help="directory of the runs, one per L and realisation (default results/runs)")
    study.add_argument("--thickness", type=float, default=0.0, metavar="H",
                       help="ice thickness (m; default the deck's 0.95): the spacing a = H, the "
                            "step dt and the edge profile scaled with it, W from the plate's D")
    study.add_argument("--time-limit", type=float, default=0.0, metavar="MIN",
                       help="wall-time limit of this command (min; default none): the run under way "
                            "ends at a checkpoint before it (at its first at the latest), the command "
                            "exits with status 3, and the same command continues")
    study.add_argument("--set", nargs=2, action="append", default=[], metavar=("VAR", "VALUE"),
                       help="override a deck variable, e.g. --set mu_r 0.2")
    st = sub.add_parser("status", help="where each run stands (delta reached, wall time, ETA)")
    st.add_argument("root", type=Path, nargs="?", default=RESULTS / "runs",
                    help="directory of the runs (default results/runs)")
    pk = sub.add_parser("park", help="compress each run's restart file, dumps and deck copy for committing")
    pk.add_argument("root", type=Path, nargs="?", default=RESULTS / "runs",
                    help="directory of the runs (default results/runs)")
    ana = sub.add_parser("analyse", help="statistics, figures and tables of the runs")
    ana.add_argument("root", type=Path, nargs="?", default=RESULTS / "runs",
                     help="directory of the runs (default results/runs)")
    ana.add_argument("--window", type=float, nargs=2, default=(30.0, 60.0), metavar=("LO", "HI"),
                     help="window of ice pushed for the force statistics (m; default 30 60, the study's)")
    ana.add_argument("--figures", type=Path, default=RESULTS, help="where figures and tables go")
    ts = sub.add_parser("timestep", help="the reported statistics at dt, dt/2 and dt/4, over realisations")
    ts.add_argument("coarse", type=Path, nargs="?", default=RESULTS / "runs",
                    help="directory of the runs at the deck's dt (default results/runs)")
    ts.add_argument("fine", type=Path, nargs="?", default=RESULTS / "runs_half_dt",
                    help="directory of the same realisations at dt/2 (default results/runs_half_dt)")
    ts.add_argument("--window", type=float, nargs=2, default=(5.0, 20.0), metavar=("LO", "HI"),
                    help="window of ice pushed (m; default 5 20: from a formed ridge to the check's δ = 20 m)")
    ts.add_argument("--extra", type=Path, nargs=2, action="append", default=[], metavar=("COARSE", "FINE"),
                    help="two more directories of realisations at dt and at dt/2 (repeatable)")
    ts.add_argument("--quarter", type=Path, action="append", default=[], metavar="DIR",
                    help="a directory of some of these realisations at dt/4, the reference step (repeatable)")
    ts.add_argument("--out", type=Path, default=RESULTS / "timestep_check.json",
                    help="where the table goes (JSON; default results/timestep_check.json)")
    th = sub.add_parser("thickness", help="the mean ridging force against the ice thickness")
    th.add_argument("runs", nargs="+", metavar="H=DIR",
                    help="a thickness (m) and a directory of its runs (every */run.json under it "
                         "at the ridge length --length)")
    th.add_argument("--length", type=float, default=10.0,
                    help="ridge length L of the series' runs (m; default 10, the study's series)")
    th.add_argument("--window", type=float, nargs=2, default=(10.0, 20.0), metavar=("LO", "HI"),
                    help="window of ice pushed (m; default 10 20, the series' delta = 20 m)")
    th.add_argument("--out", type=Path, default=RESULTS / "thickness" / "thickness_series.json",
                    help="where the table goes (JSON; default results/thickness/thickness_series.json)")
    va = sub.add_parser("variants", help="runs with one setting changed against the study's realisations")
    va.add_argument("runs", nargs="+", metavar="NAME=DIR",
                    help="a name and the run directory of a variant (one realisation, e.g. results/periodic/L10_r1)")
    va.add_argument("--base", type=Path, default=RESULTS / "runs",
                    help="directory of the study's runs, the baseline (default results/runs)")
    va.add_argument("--window", type=float, nargs=2, default=(5.0, 20.0), metavar=("LO", "HI"),
                    help="window of ice pushed (m; default 5 20, as the time-step check)")
    va.add_argument("--out", type=Path, default=RESULTS / "variants.json",
                    help="where the table goes (JSON, and beside it the markdown table .md; default results/variants.json)")
    rp = sub.add_parser("repose", help="slope angles of the rubble: the tilting-bed test (in.repose)")
    rp.add_argument("--mu-r", type=float, nargs="+", default=[0.0, 0.1, 0.3],
                    help="rolling resistances (-; default 0 0.1 0.3)")
    rp.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3],
                    help="seeds of the random beds (seeds; default 1 2 3)")
    rp.add_argument("--set", nargs=2, action="append", default=[], metavar=("VAR", "VALUE"),
                    help="override a variable of in.repose, e.g. --set tilt_rate 0.25")
    rp.add_argument("--nice", type=int, default=10, help="nice level of the runs (-, default 10)")
    rp.add_argument("--out", type=Path, default=RESULTS / "repose",
                    help="directory of the runs, repose.json and the figure (default results/repose)")
    args = parser.parse_args(argv)
    if args.command == "study" and args.time_limit < 0:
        parser.error(f"--time-limit (min) must be positive, or 0 for none, got {args.time_limit:g}")
    if args.command == "variants":
        from icedem.ridge import study as study_analysis
        variants = dict(_key_dir_pairs(parser, args.runs, "variants are given as NAME=DIR"))
        try:
            table = study_analysis.variant_check(args.base, variants, tuple(args.window))
        except ValueError as err:
            parser.error(str(err))
        args.out.write_text(json.dumps(table, indent=1))
        args.out.with_suffix(".md").write_text(study_analysis.variants_markdown(table))
        for key, row in table["statistics"].items():
            changes = ", ".join(f"{name} {row[name]['value']:.4g} ({row[name]['change_over_spread']:+.2f} spreads)"
                                if row[name]["value"] is not None and row[name]["change_over_spread"] is not None
                                else f"{name} {row[name]['value']}" for name in variants)
            base = "nan" if row["baseline_mean"] is None else f"{row['baseline_mean']:.4g}"
            print(f"{key}: baseline {base}; {changes}")
        print(f"wrote {args.out} and {args.out.with_suffix('.md')}")
        return 0
    if args.command == "repose":
        from icedem.ridge import repose
        if any(m < 0 for m in args.mu_r):
            parser.error("rolling resistances must not be negative")
        table = repose.study(args.out, args.mu_r, args.seeds, dict(args.set), nice=args.nice)
        for mu_r, row in table["per_mu_r"].items():
            if row["runs"]:
                print(f"mu_r {mu_r}: theta_start {row['theta_start']['mean']:.1f} "
                      f"(spread {row['theta_start']['spread']:.1f}), theta_stop {row['theta_stop']['mean']:.1f} "
                      f"(spread {row['theta_stop']['spread']:.1f}) degrees over {row['runs']} beds")
            else:
                print(f"mu_r {mu_r}: no bed flowed")
        print(f"wrote {args.out / 'repose.json'}")
        return 0
    if args.command == "study":
        if any(length <= 0 for length in args.lengths):
            parser.error("ridge lengths must be positive")
        if args.only < 0:
            parser.error(f"--only takes a realisation number from 1, got {args.only}")
        if args.thickness < 0:
            parser.error(f"--thickness must be positive, got {args.thickness}")
        return _study(args)
    if args.command == "status":
        return _status(args)
    if args.command == "park":
        return _park(args)
    if args.command == "timestep":
        from icedem.ridge import study as study_analysis
        table = study_analysis.timestep_check(args.coarse, args.fine, tuple(args.window), args.extra, args.quarter)
        args.out.write_text(json.dumps(table, indent=1))
        for key, row in table["statistics"].items():
            line = (f"{key}: dt {row['dt']['mean']:.4g}, dt/2 {row['dt/2']['mean']:.4g} "
                    f"(change {row['change']:+.3g}, {row['change_over_spread'] or float('nan'):+.2f} spreads)")
            if "dt/4" in row:
                against = {k: v["relative_change_from_dt/4"] for k, v in row["dt/4"]["against"].items()}
                line += (f"; dt/4 {row['dt/4']['mean']:.4g} on {', '.join(table['quarter_runs'])}, where "
                         + ", ".join(f"{k} {'–' if v is None else f'{v:+.1%}'}" for k, v in against.items()))
            print(line)
        print(f"wrote {args.out}")
        if "quarter_runs" in table:
            print(f"cheapest step per error target: {table['cheapest_step_per_target']}")
            print(f"wrote {study_analysis.plot_timestep_check(table, args.out.with_suffix('.png'))}")
        return 0
    if args.command == "thickness":
        from icedem.ridge import study as study_analysis
        by_h = {}
        for h, root in _key_dir_pairs(parser, args.runs, "thickness runs are given as H=DIR"):
            found = sorted(p.parent for p in root.glob("*/run.json")
                           if json.loads(p.read_text()).get("L") == args.length)
            if not found:
                parser.error(f"no runs at L = {args.length:g} m (*/run.json) under {root}")
            by_h.setdefault(float(h), []).extend(found)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        table = study_analysis.thickness_series(by_h, tuple(args.window), relative_to=args.out.parent)
        args.out.write_text(json.dumps(table, indent=1))
        for row in table["thicknesses"]:
            line = f"h = {row['h']:g} m: mean F/L {row['mean_F_per_L'] / 1e3:.3f} kN/m over {len(row['runs'])} run(s)"
            if "energy_per_metre_J_per_m" in row:
                e = row["energy_per_metre_J_per_m"]
                put_in = e["W_push"] + e["E_fed"]
                line += (f"; per metre of ridge ({row['energy_runs']} run(s)) {put_in / 1e3:.1f} kJ/m put in, "
                         f"{e['dE_pot'] / put_in:.1%} to potential energy, {e['D_contact_tangential'] / put_in:.1%} "
                         f"to friction, {e['D_drag'] / put_in:.1%} to drag")
            print(line)
        if "exponent" in table:
            print(f"mean F/L = {table['prefactor_N_per_m_at_1m'] / 1e3:.3g} kN/m (h/1 m)^{table['exponent']:.3f}; "
                  "local exponents " + ", ".join(f"{b:.2f}" for b in table["local_exponents"]))
            print(f"deepest ice (h/1 m)^{table['deepest_ice_exponent']:.2f}" + "".join(
                f"; {term} (h/1 m)^{b:.2f}" for term, b in table.get("energy_exponents", {}).items()
                if term in ("put_in", "dE_pot", "D_contact_tangential", "D_drag")))
        print(f"wrote {args.out}")
        return 0
    from icedem.ridge import study as study_analysis
    study_analysis.main(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
