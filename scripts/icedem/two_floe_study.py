"""Resolution study of the two-floe deck: bending stiffness, cost, convergence, mechanism.

``python -m icedem.two_floe_study {beam,runs,checks,damping,fixed-size,report} --out DIR`` (README.md of
input_decks/two_floe_2d, "Resolution study", gives the commands that made results/study):

* ``beam``    the floating-beam point load (``-var load beam``) at every resolution: the
              lattice's measured bending stiffness D (and mass per metre), ``beam.csv``;
* ``runs``    the push at every thickness and resolution of the study grid, one run at a time
              under ``nice``; a run whose ``result.json`` exists is kept (rerun to resume);
* ``cost``    one short timed push per resolution at h = 0.5, 1.5 and 3 m: the CPU seconds of
              each study run, extrapolated from its measured step rate (``cost.csv``, ``cost.md``);
* ``cracks``  where the first broken particles of each run lie (from the runs' dumps, which
              are not committed: it needs the runs made here);
* ``checks``  the convergence checks at one thickness: dt/2, dt/4, push speed/2, floes twice as
              long;
* ``damping`` the damping ratios zeta_b and zeta_c halved and doubled at that thickness
              (:data:`DAMPING`), for the accuracy table;
* ``fixed-size`` the runs beside the grid that hold the particle size fixed as h varies
              (:data:`FIXED_SIZE_EXTRA`); ``report`` fits F_first and F_peak against h at
              each fixed size (``fixed_size.json``, ``fixed_size.md``);
* ``report``  the table (``study.csv``), the per-resolution power-law fits with 95 % intervals
              (``fits.json``), the tolerance verdicts and the figures, from the runs in DIR; and
              the accuracy table (``accuracy.csv``): the error of the peak force and of the
              force-displacement curve (L2) against the finest run, at dt, dt/2, dt/4 and at
              4, 6 and 8 rows, and against the deck's damping, beside each run's wall time.

The tolerances are fixed here, before any run (:data:`TOLERANCE`).
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import resource
import sys
import time
from pathlib import Path

import numpy as np
from scipy import stats

from icedem import deck, two_floe
from icedem.analysis import record as recmod

THICKNESSES = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
RESOLUTIONS = [4, 6, 8]
#: the study's push: 0.15 h at 0.1 m/s after a 1 s ramp (the peak comes at < 0.06 h), 40 frames
STUDY = {"dpush": 0.15, "nframes": 40, "nout": 50}
#: the floating-beam test: one floe 6 flexural lengths long, h = 2 m, centre deflection 0.02 h
BEAM = {"load": "beam", "Lell": 6.0, "h": 2.0, "tsettle": 3.0}
#: the convergence checks, at one thickness and resolution (h = 1.5 m is also run at 8 rows, so
#: its resolution series is the accuracy study's too)
CHECK_H, CHECK_N = 1.5, 4
CHECKS = {"dt/2": {"dtfactor": 0.25}, "dt/4": {"dtfactor": 0.125}, "speed/2": {"vpush": 0.05},
          "length x2": {"Lell": 6.0}}
#: the damping ratios, numerical choices with no field value (the deck's zeta_b 0.1, zeta_c
#: 0.3), halved and doubled at the checks' thickness and resolution: what each costs in the
#: forces, reported beside the accuracy series, not a convergence check
DAMPING = {"zeta_b/2": {"zeta_b": 0.05}, "zeta_b x2": {"zeta_b": 0.2},
           "zeta_c/2": {"zeta_c": 0.15}, "zeta_c x2": {"zeta_c": 0.6}}
#: runs beside the grid that hold the particle size fixed as h varies, its row spacing
#: s = h / rows (the diameter is 2s/sqrt 3; with the grid's runs: s = 0.125 m at h = 0.5, 0.75,
#: 1 m; 0.25 m at 1, 1.5, 2, 3 m; 0.375 m at 1.5, 2.25, 3 m): whether a size effect appears
#: when the lattice has a length of its own
FIXED_SIZE_EXTRA = [(0.75, 6), (2.25, 6), (3.0, 12)]
#: stated before the runs: the largest relative change of the peak force each check allows
TOLERANCE = {"resolution": 0.05, "dt/2": 0.05, "dt/4": 0.05, "speed/2": 0.05, "length x2": 0.05}
#: the cost probe: thicknesses, and the push of each timed run (no ramp, 2e-3 h: a few hundred
#: to a few thousand steps)
COST_AT = [0.5, 1.5, 3.0]
COST_PROBE = {"dpush": 2e-3, "tramp": 0.0, "nout": 100}
#: the force-displacement curve kept in each result.json, on this many points of disp/h
CURVE_POINTS = 121
NICE = 10


def run_case(params: dict, wd: Path, log=print) -> dict:
    """One deck run in ``wd`` (kept if its result.json exists): its record, where and at which
    force the first bonds broke, its largest overlap, CPU and wall time."""
    wd = Path(wd)
    done = wd / "result.json"
    if done.exists():
        return json.loads(done.read_text())
    p = {k: v for k, v in two_floe.check_params(params).items() if k != "prefix"}
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    t0 = time.time()
    deck.run(two_floe.DECK, wd, p, nice=NICE)
    res = {"wall_s": time.time() - t0,
           "cpu_s": resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - cpu0}
    res.update(two_floe.read_summary(wd / "summary.txt"))
    res["natoms"] = int(2 * res["ncol"] * res["nlayers"])
    if p["load"] == "push":
        rec = two_floe.read_record(wd / "record.dat")
        res.update(recmod.analyse(rec))
        res["overlap_max_r"] = float(rec["overlap_max_r"].max())
        res.update(first_break(wd, res))
        res.update(curve(rec, res["h"], p["dpush"]))
    else:
        res.update(two_floe.beam_stiffness(wd, p["rho_w"], p["g"]))
    done.write_text(json.dumps(res, indent=2) + "\n")
    log(f"  {wd}: {res['cpu_s']:.0f} s CPU, {res['wall_s']:.0f} s wall")
    return res


def first_break(wd: Path, res: dict) -> dict:
    """Where the first bonds broke: the first dump frame with a broken bond, its broken
    particles' mean distance from the initial contact line (m) and height above the floe's
    mid-plane (in h)."""
    from icedem.analysis import snapshots

    frames = snapshots.load_frames(wd / "initial.data", wd / "dump.lammpstrj")
    x_contact = res["Lf"] + 0.5 * two_floe.DEFAULTS["gap"] * res["d"]
    mid = -res["draft_expected"] + 0.5 * res["h"]
    for f in frames:
        hit = f["v_brk"] > 0
        if hit.any():
            x, y = f["xy"][hit, 0], f["xy"][hit, 1]
            dx, dy = (x - x_contact) / res["h"], (y - mid) / res["h"]
            return {"break_x_m": float(np.mean(np.abs(x - x_contact))),
                    "break_y_h": float(np.mean(dy)),
                    "break_step": int(f["step"]), "break_nparticles": int(hit.sum()),
                    "break_extent_h": [float(dx.min()), float(dx.max()), float(dy.min()), float(dy.max())]}
    return {"break_x_m": None, "break_y_h": None, "break_step": None, "break_nparticles": 0}


def cmd_cracks(out: Path, log=print) -> list:
    """Where the first broken particles lie in every run of the grid that still has its dump:
    their span in x about the contact line and in y about the mid-plane, in h."""
    rows = []
    for h, n in grid():
        wd = case_dir(out, h, n)
        if not (wd / "dump.lammpstrj").exists():
            continue
        res = json.loads((wd / "result.json").read_text())
        b = first_break(wd, res)
        if b["break_step"] is not None:
            x0, x1, y0, y1 = b["break_extent_h"]
            log(f"h = {h:g} m, {n} rows: {b['break_nparticles']} particles at step {b['break_step']}, "
                f"x from {x0:+.2f} h to {x1:+.2f} h of the contact line, y from {y0:+.2f} h to {y1:+.2f} h")
            rows.append(dict(b, h=h, nlayers=n))
    return rows


def curve(rec: dict, h: float, dpush: float) -> dict:
    """The pusher force on CURVE_POINTS even points of disp/h over the push (linear
    interpolation of record.dat), kept so the accuracy table is recomputed from result.json."""
    x = np.linspace(0.0, dpush, CURVE_POINTS)
    f = np.interp(x, rec["disp_m"] / h, rec["Fpush_N_per_m"])
    return {"curve_d_over_h": [float(v) for v in x], "curve_F": [float(v) for v in f]}


def grid():
    """(h, nlayers) of the study: every h at every resolution."""
    return [(h, n) for n in RESOLUTIONS for h in THICKNESSES]


def run_order():
    """The grid in the order it is run, so that a study cut short is still of use: the
    coarsest resolution at every h, then its convergence checks, then the finer ones, each
    cheapest (thickest) first."""
    return sorted(grid(), key=lambda c: (c[1], -c[0]))


def case_dir(out: Path, h: float, n: int, tag: str = "") -> Path:
    return Path(out) / f"n{n}" / f"h{h:g}{tag}"


# ------------------------------------------------------------------------- fits and closed forms
def power_fit(h, f, level: float = 0.95) -> dict:
    """F = A h^b by least squares in log-log; A, b with two-sided ``level`` intervals from
    Student's t with n - 2 degrees of freedom."""
    lh, lf = np.log(np.asarray(h, float)), np.log(np.asarray(f, float))
    n = len(lh)
    r = stats.linregress(lh, lf)
    t = stats.t.ppf(0.5 + 0.5 * level, n - 2) if n > 2 else float("nan")
    b_half = t * r.stderr
    a_half = t * r.intercept_stderr
    return {"n": n, "exponent": r.slope, "exponent_lo": r.slope - b_half, "exponent_hi": r.slope + b_half,
            "prefactor": math.exp(r.intercept), "prefactor_lo": math.exp(r.intercept - a_half),
            "prefactor_hi": math.exp(r.intercept + a_half), "level": level}


def closed_forms(h: float, D: float, p: dict) -> dict:
    """Per metre of width (N/m): crushing of the whole face, sigma_p h; flexural failure of the
    section under a centric and an edge (eccentricity h/2) load, sigma_t h and sigma_t h/4
    (sigma_t = F/h + 6 F e/h^2); buckling of an infinite floating beam, 2 sqrt(rho_w g D)."""
    return {"F_crush": p["sigma_p"] * h, "F_flex_centric": p["sigma_t"] * h,
            "F_flex_edge": p["sigma_t"] * h / 4.0,
            "F_buckle": 2.0 * math.sqrt(p["rho_w"] * p["g"] * D)}


def mechanism(row: dict) -> str:
    """What set the peak, from where the first bonds broke and the force at failure."""
    if row.get("break_x_m") is None:
        return "no bond broke"
    if row["F_peak"] >= 0.9 * row["F_buckle"]:
        return "buckling"
    if row["break_x_m"] <= 2.0 * row["h"]:
        return "edge failure at the contact"
    return f"flexural crack {row['break_x_m'] / row['ell']:.2g} ell from the contact"


# ------------------------------------------------------------------------- commands
def cmd_beam(out: Path, log=print):
    rows = [run_case(dict(BEAM, nlayers=n), Path(out) / "beam" / f"n{n}", log) for n in RESOLUTIONS]
    keys = ["nlayers", "h", "P", "L", "w0", "D", "D_target", "D_ratio", "mass_per_length", "ell",
            "cpu_s"]
    write_csv(Path(out) / "beam.csv", rows, keys)
    return rows


def measured_D(out: Path) -> dict:
    """nlayers -> D/D_target from beam.csv (the lattice's ratio is the same at every h)."""
    with open(Path(out) / "beam.csv") as fh:
        return {int(r["nlayers"]): float(r["D_ratio"]) for r in csv.DictReader(fh)}


def cmd_runs(out: Path, log=print, rows=None):
    for h, n in run_order():
        if rows and n not in rows:
            continue
        log(f"h = {h:g} m, {n} rows")
        run_case(dict(STUDY, h=h, nlayers=n), case_dir(out, h, n), log)
        if n == CHECK_N and h == min(THICKNESSES):
            cmd_checks(out, log)


def _tag(name: str) -> str:
    return "_" + name.replace("/", "").replace(" ", "")


def cmd_checks(out: Path, log=print, checks=CHECKS):
    """The runs at CHECK_H and CHECK_N rows with each setting of ``checks`` changed (default
    the convergence checks; DAMPING for the damping series)."""
    run_case(dict(STUDY, h=CHECK_H, nlayers=CHECK_N), case_dir(out, CHECK_H, CHECK_N), log)
    for name, change in checks.items():
        log(f"check {name} at h = {CHECK_H:g} m, {CHECK_N} rows")
        run_case(dict(STUDY, h=CHECK_H, nlayers=CHECK_N, **change), case_dir(out, CHECK_H, CHECK_N, _tag(name)), log)


def cmd_fixed_size(out: Path, log=print):
    for h, n in FIXED_SIZE_EXTRA:
        log(f"fixed particle size: h = {h:g} m, {n} rows (row spacing {h / n:g} m)")
        run_case(dict(STUDY, h=h, nlayers=n), case_dir(out, h, n), log)


def fixed_size_series(out: Path) -> list:
    """The study's push runs (the grid's and FIXED_SIZE_EXTRA, untagged) grouped by particle
    size, the row spacing s = h / rows; for each s with three or more thicknesses, the power
    laws of F_first and F_peak against h (power_fit). At a fixed number of rows the lattice is
    self-similar in h; at a fixed s it is not, so a size effect of the lattice's own length
    would show here."""
    runs = {}
    for f in Path(out).glob("n*/h*/result.json"):
        name = f.parent.name[1:]
        try:
            h = float(name)
        except ValueError:
            continue          # a check's run (h1.5_dt2, ...)
        r = json.loads(f.read_text())
        if r.get("F_first") is None:
            continue
        n = int(f.parent.parent.name[1:])
        runs.setdefault(round(h / n, 9), []).append({"h": h, "nlayers": n, "F_first": r["F_first"],
                                                     "F_peak": r["F_peak"]})
    series = []
    for spacing in sorted(runs):
        pts = sorted(runs[spacing], key=lambda p: p["h"])
        if len(pts) < 3:
            continue
        hs = [p["h"] for p in pts]
        series.append({"row_spacing": spacing, "runs": pts, "fit_first": power_fit(hs, [p["F_first"] for p in pts]),
                       "fit_peak": power_fit(hs, [p["F_peak"] for p in pts])})
    return series


def fixed_size_markdown(series) -> str:
    lines = ["| row spacing s = h / rows (m) | h (m): rows | F_first exponent [95 %] | F_peak exponent [95 %] |",
             "|---|---|---|---|"]
    for s in series:
        runs = ", ".join(f"{p['h']:g}: {p['nlayers']}" for p in s["runs"])
        ff, fp = s["fit_first"], s["fit_peak"]
        lines.append(f"| {s['row_spacing']:g} | {runs} | {ff['exponent']:.2f} [{ff['exponent_lo']:.2f}, {ff['exponent_hi']:.2f}] | "
                     f"{fp['exponent']:.2f} [{fp['exponent_lo']:.2f}, {fp['exponent_hi']:.2f}] |")
    return "\n".join(lines) + "\n"


_STEP_LINE = r"two_floe_2d: critical step .* dt ([-+.0-9eE]+) s, (\d+) steps"


def study_steps(h: float, dt: float, params: dict = STUDY) -> int:
    """The deck's npush for the study's push at thickness h and step dt."""
    p = two_floe.check_params(params)
    return round((p["dpush"] * h / p["vpush"] + 0.5 * p["tramp"]) / dt)


def cmd_cost(out: Path, log=print) -> list:
    """One short push per resolution at each COST_AT thickness (COST_PROBE: no ramp, 2e-3 h);
    the push's LAMMPS loop time per step (bench.logparse), times the study run's step count,
    is that run's estimated cost. The rate is that of the first contact, before any bond has
    broken; the study's own runs record their real CPU and wall time (table.md)."""
    import re

    from icedem.bench import logparse

    rows = []
    for n in RESOLUTIONS:
        for h in COST_AT:
            wd = Path(out) / "cost" / f"n{n}" / f"h{h:g}"
            p = {k: v for k, v in two_floe.check_params(dict(COST_PROBE, h=h, nlayers=n)).items()
                 if k != "prefix"}
            res = deck.run(two_floe.DECK, wd, p, nice=NICE)
            push = logparse.run_summaries(res.log)[-1]
            dt = float(re.search(_STEP_LINE, res.log).group(1))
            sps = push["loop_time_s"] / push["steps"]
            cpu = push.get("cpu_use_percent") or 100.0
            steps = study_steps(h, dt)
            row = {"h": h, "nlayers": n, "natoms": push["atoms"], "dt": dt,
                   "probe_steps": push["steps"], "probe_loop_s": push["loop_time_s"],
                   "probe_cpu_percent": cpu, "study_steps": steps,
                   "est_wall_s": steps * sps, "est_cpu_s": steps * sps * cpu / 100.0}
            rows.append(row)
            log(f"  h = {h:g} m, {n} rows: {push['atoms']} particles, {steps} steps, "
                f"~{row['est_cpu_s']:.0f} s CPU")
    keys = list(rows[0])
    write_csv(Path(out) / "cost.csv", rows, keys)
    lines = ["| h (m) | rows | particles | dt (s) | study steps | est. CPU (s) | est. wall (s) "
             "| probe CPU use (%) |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['h']:g} | {r['nlayers']} | {r['natoms']} | {r['dt']:.3g} | "
                     f"{r['study_steps']} | {r['est_cpu_s']:.0f} | {r['est_wall_s']:.0f} | "
                     f"{r['probe_cpu_percent']:.0f} |")
    (Path(out) / "cost.md").write_text("\n".join(lines) + "\n")
    return rows


def write_csv(path: Path, rows, keys):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys)
        for r in rows:
            w.writerow(["" if r.get(k) is None else r.get(k) for k in keys])
    return path


STUDY_KEYS = ["h", "nlayers", "natoms", "steps", "dt", "cpu_s", "wall_s", "D", "ell", "Lf_over_ell",
              "F_peak", "F_first", "d_peak", "nbroken_end", "overlap_max_r", "overlap_bound_r",
              "break_x_m", "break_y_h", "F_crush", "F_flex_centric", "F_flex_edge", "F_buckle",
              "mechanism"]


def study_rows(out: Path) -> list:
    ratio = measured_D(out)
    p = two_floe.DEFAULTS
    rows = []
    for h, n in grid():
        f = case_dir(out, h, n) / "result.json"
        if not f.exists():
            continue
        r = json.loads(f.read_text())
        r["nlayers"] = int(r["nlayers"])
        D = ratio[n] * two_floe.plate_stiffness(p["E"], p["nu"], h)
        r.update(D=D, ell=two_floe.flexural_length(D, p["rho_w"], p["g"]), **closed_forms(h, D, p))
        r["Lf_over_ell"] = r["Lf"] / r["ell"]
        r["mechanism"] = mechanism(r)
        rows.append(r)
    return rows


def checks_table(out: Path) -> list:
    base = case_dir(out, CHECK_H, CHECK_N) / "result.json"
    if not base.exists():
        return []
    b = json.loads(base.read_text())
    f0 = b["F_peak"]
    rows = []
    for name in CHECKS:
        f = case_dir(out, CHECK_H, CHECK_N, _tag(name)) / "result.json"
        if f.exists():
            r = json.loads(f.read_text())
            fp = r["F_peak"]
            change = fp / f0 - 1.0
            rows.append({"check": name, "F_peak": fp, "F_peak_base": f0, "change": change,
                         "tolerance": TOLERANCE[name], "holds": abs(change) < TOLERANCE[name],
                         "change_first": r["F_first"] / b["F_first"] - 1.0})
    return rows


def _result(out: Path, h: float, n: int, tag: str = ""):
    f = case_dir(out, h, n, tag) / "result.json"
    return json.loads(f.read_text()) if f.exists() else None


def accuracy_rows(out: Path) -> list:
    """Error against the finest run, at CHECK_H: the time-step series at CHECK_N rows (dt,
    dt/2, dt/4; reference dt/4) and the resolution series at the deck's dt (4, 6, 8 rows;
    reference the finest run); and the damping series at CHECK_N rows (DAMPING), whose
    "error" is the change from the deck's damping ratios, the reference. Errors of the peak
    force, and of the force-displacement curve in the L2 norm relative to the reference
    curve's, on the result.json curves."""
    series = [("time step", [(f"dt ({CHECK_N} rows)", CHECK_N, ""),
                             (f"dt/2 ({CHECK_N} rows)", CHECK_N, "_dt2"),
                             (f"dt/4 ({CHECK_N} rows)", CHECK_N, "_dt4")]),
              ("resolution", [(f"{n} rows (dt)", n, "") for n in RESOLUTIONS]),
              ("damping", [(f"{name} ({CHECK_N} rows)", CHECK_N, _tag(name)) for name in DAMPING]
               + [(f"deck's damping ({CHECK_N} rows)", CHECK_N, "")])]
    rows = []
    for name, cases in series:
        found = [(label, n, r) for label, n, tag in cases
                 if (r := _result(out, CHECK_H, n, tag)) is not None and "curve_F" in r]
        if len(found) < 2:
            continue
        ref_label, _, ref = found[-1]
        fr = np.asarray(ref["curve_F"])
        for label, n, r in found:
            f = np.asarray(r["curve_F"])
            rows.append({"series": name, "setting": label, "h": CHECK_H, "nlayers": n,
                         "dt": r["dt"], "steps": int(r["steps"]), "wall_s": r["wall_s"],
                         "cpu_s": r["cpu_s"], "F_peak": r["F_peak"], "reference": ref_label,
                         "err_peak": abs(r["F_peak"] / ref["F_peak"] - 1.0),
                         "err_first": abs(r["F_first"] / ref["F_first"] - 1.0),
                         "err_L2": float(np.sqrt(np.mean((f - fr) ** 2) / np.mean(fr ** 2)))})
    return rows


ACCURACY_KEYS = ["series", "setting", "h", "nlayers", "dt", "steps", "wall_s", "cpu_s", "F_peak",
                 "reference", "err_peak", "err_first", "err_L2"]


def accuracy_markdown(rows) -> str:
    lines = [f"| series (h = {CHECK_H:g} m) | setting | wall (s) | CPU (s) | F_peak (kN/m) | "
             "peak error | F_first error | L2 error of F(d) | reference |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['series']} | {r['setting']} | {r['wall_s']:.0f} | {r['cpu_s']:.0f} | "
                     f"{r['F_peak'] / 1e3:.4g} | {100 * r['err_peak']:.2g} % | {100 * r['err_first']:.2g} % | "
                     f"{100 * r['err_L2']:.2g} % | {r['reference']} |")
    return "\n".join(lines) + "\n"


def plot_accuracy(rows, path):
    from icedem.plotting import pyplot, save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    for name, marker in (("time step", "o"), ("resolution", "s"), ("damping", "^")):
        at = [r for r in rows if r["series"] == name and r["setting"] != r["reference"]]
        for key, fill in (("err_peak", "none"), ("err_first", "none"), ("err_L2", None)):
            pts = [(r["wall_s"], r[key], r["setting"]) for r in at if r[key] > 0]
            if not pts:
                continue
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker, mfc=fill,
                    label=f"{name}: " + {"err_peak": "peak force", "err_first": "force at first break",
                                         "err_L2": "L2 of F(d)"}[key])
            for x, y, label in pts:
                ax.annotate(label, (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the run (s, loaded 2-core machine)")
    ax.set_ylabel("relative error against the finest run")
    ax.set_title(f"Two-floe push at h = {CHECK_H:g} m: error against run time")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    save_figure(fig, path, dpi=130)
    return path


def resolution_table(rows) -> list:
    """Peak-force change between the two finest resolutions run at each h."""
    out = []
    for h in THICKNESSES:
        at = sorted((r for r in rows if r["h"] == h), key=lambda r: r["nlayers"])
        if len(at) >= 2:
            a, b = at[-2], at[-1]
            change = b["F_peak"] / a["F_peak"] - 1.0
            out.append({"h": h, "coarse": a["nlayers"], "fine": b["nlayers"], "change": change,
                        "holds": abs(change) < TOLERANCE["resolution"],
                        "change_first": b["F_first"] / a["F_first"] - 1.0})
    return out


def cmd_report(out: Path, log=print) -> dict:
    out = Path(out)
    rows = study_rows(out)
    write_csv(out / "study.csv", rows, STUDY_KEYS)
    fits, fits_first = {}, {}
    for n in RESOLUTIONS:
        at = [r for r in rows if r["nlayers"] == n]
        if len(at) >= 3:
            fits[str(n)] = power_fit([r["h"] for r in at], [r["F_peak"] for r in at])
            fits_first[str(n)] = power_fit([r["h"] for r in at], [r["F_first"] for r in at])
    # fits_first (the force at the first broken bond) was added after the runs, as a
    # description; the verdicts stay those of the peak force, stated before the runs
    doc = {"fits": fits, "fits_first": fits_first, "resolution": resolution_table(rows),
           "checks": checks_table(out), "tolerance": TOLERANCE}
    doc["converged"] = bool(doc["resolution"] and doc["checks"]
                            and all(x["holds"] for x in doc["resolution"] + doc["checks"]))
    (out / "fits.json").write_text(json.dumps(doc, indent=2) + "\n")
    plot_strength(rows, fits, out / "strength_resolution.png")
    (out / "table.md").write_text(markdown(rows, doc))
    fixed = fixed_size_series(out)
    if fixed:
        (out / "fixed_size.json").write_text(json.dumps(fixed, indent=2) + "\n")
        (out / "fixed_size.md").write_text(fixed_size_markdown(fixed))
        for s in fixed:
            log(f"row spacing {s['row_spacing']:g} m: F_first exponent {s['fit_first']['exponent']:.2f}, "
                f"F_peak exponent {s['fit_peak']['exponent']:.2f}")
    acc = accuracy_rows(out)
    if acc:
        write_csv(out / "accuracy.csv", acc, ACCURACY_KEYS)
        (out / "accuracy.md").write_text(accuracy_markdown(acc))
        plot_accuracy(acc, out / "accuracy.png")
    for n, f in fits.items():
        log(f"{n} rows: F = {f['prefactor'] / 1e3:.4g} kN/m (h/1 m)^b, b = {f['exponent']:.3f} "
            f"[{f['exponent_lo']:.3f}, {f['exponent_hi']:.3f}] (95 %)")
    for x in doc["resolution"] + doc["checks"]:
        log(f"  {x.get('check', 'resolution h = %g m' % x.get('h', 0))}: change {100 * x['change']:+.1f} %"
            f" ({'holds' if x['holds'] else 'fails'})")
    return doc


def markdown(rows, doc) -> str:
    """The cost, result, fit and check tables of the README, from the study's own numbers."""
    lines = ["| h (m) | rows | particles | steps | CPU (s) | wall (s) |", "|---|---|---|---|---|---|"]
    for r in sorted(rows, key=lambda r: (r["nlayers"], r["h"])):
        lines.append(f"| {r['h']:g} | {r['nlayers']} | {r['natoms']} | {int(r['steps'])} | "
                     f"{r['cpu_s']:.0f} | {r['wall_s']:.0f} |")
    lines += ["", "| h (m) | rows | F_peak (kN/m) | F_first / σ_t h | F_peak / σ_t h | F_peak / σ_p h "
              "| F_peak / 2√(ρ_w g D) | L / ℓ | first bonds: distance from contact (m), height / h "
              "| largest overlap (r) | mechanism |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(rows, key=lambda r: (r["h"], r["nlayers"])):
        where = ("–" if r.get("break_x_m") is None else
                 f"{r['break_x_m']:.2g}, {r['break_y_h']:+.2f}")
        lines.append(f"| {r['h']:g} | {r['nlayers']} | {r['F_peak'] / 1e3:.4g} | "
                     f"{r['F_first'] / r['F_flex_centric']:.3g} | {r['F_peak'] / r['F_flex_centric']:.3g} | "
                     f"{r['F_peak'] / r['F_crush']:.3g} | {r['F_peak'] / r['F_buckle']:.3g} | "
                     f"{r['Lf_over_ell']:.3g} | {where} | {r['overlap_max_r']:.3g} | {r['mechanism']} |")
    lines += ["", "| force | rows | thicknesses | exponent b [95 %] | prefactor A (kN/m at h = 1 m) [95 %] |",
              "|---|---|---|---|---|"]
    for what, key in (("F_peak", "fits"), ("F_first", "fits_first")):
        for n, f in doc.get(key, {}).items():
            lines.append(f"| {what} | {n} | {f['n']} | {f['exponent']:.3f} [{f['exponent_lo']:.3f}, "
                         f"{f['exponent_hi']:.3f}] | {f['prefactor'] / 1e3:.4g} [{f['prefactor_lo'] / 1e3:.4g}, "
                         f"{f['prefactor_hi'] / 1e3:.4g}] |")
    lines += ["", "| check | peak-force change | tolerance | holds | F_first change (not a criterion) |",
              "|---|---|---|---|---|"]
    for x in doc["resolution"]:
        lines.append(f"| h = {x['h']:g} m, {x['coarse']} → {x['fine']} rows | {100 * x['change']:+.1f} % | "
                     f"{100 * TOLERANCE['resolution']:.0f} % | {'yes' if x['holds'] else 'no'} | "
                     f"{100 * x['change_first']:+.1f} % |")
    for x in doc["checks"]:
        lines.append(f"| h = {CHECK_H:g} m, {CHECK_N} rows, {x['check']} | {100 * x['change']:+.1f} % | "
                     f"{100 * x['tolerance']:.0f} % | {'yes' if x['holds'] else 'no'} | "
                     f"{100 * x['change_first']:+.1f} % |")
    return "\n".join(lines) + "\n"


def plot_strength(rows, fits, path):
    from icedem.plotting import pyplot, save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for n in RESOLUTIONS:
        at = sorted((r for r in rows if r["nlayers"] == n), key=lambda r: r["h"])
        if not at:
            continue
        h = np.array([r["h"] for r in at])
        line, = ax.plot(h, [r["F_peak"] / 1e3 for r in at], "o", label=f"peak force, {n} rows")
        if str(n) in fits:
            f = fits[str(n)]
            hh = np.linspace(h.min(), h.max(), 50)
            ax.plot(hh, f["prefactor"] * hh ** f["exponent"] / 1e3, "-", color=line.get_color(), lw=1,
                    label=f"fit, exponent {f['exponent']:.2f} [{f['exponent_lo']:.2f}, {f['exponent_hi']:.2f}]")
    hs = np.array(sorted({r["h"] for r in rows}))
    if len(hs):
        fine = {r["h"]: r for r in rows}
        ax.plot(hs, [fine[h]["F_flex_centric"] / 1e3 for h in hs], "k--", lw=1, label=r"$\sigma_t h$")
        ax.plot(hs, [fine[h]["F_flex_edge"] / 1e3 for h in hs], "k:", lw=1, label=r"$\sigma_t h/4$")
        ax.plot(hs, [fine[h]["F_buckle"] / 1e3 for h in hs], "k-.", lw=1, label=r"$2\sqrt{\rho_w g D}$")
    ax.set_xlabel("ice thickness h (m)")
    ax.set_ylabel("force (kN per m width)")
    ax.set_yscale("log")
    ax.set_xscale("log")
    ax.set_title("Two-floe peak force against thickness, by resolution")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, which="both")
    save_figure(fig, path, dpi=130)
    return path


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.two_floe_study",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("command", choices=["beam", "cost", "runs", "checks", "damping", "fixed-size",
                                            "report", "cracks"])
    parser.add_argument("--out", default="demo_output/two_floe_study", help="output directory")
    parser.add_argument("--rows", type=int, nargs="+",
                        help="runs: only these resolutions (rows through the thickness)")
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    log = lambda m: print(m, flush=True)  # noqa: E731
    if args.command == "runs":
        cmd_runs(out, log, args.rows)
    else:
        {"beam": cmd_beam, "cost": cmd_cost, "checks": cmd_checks, "report": cmd_report,
         "damping": lambda o, lg: cmd_checks(o, lg, DAMPING), "fixed-size": cmd_fixed_size,
         "cracks": cmd_cracks}[args.command](out, log)
    return 0


if __name__ == "__main__":
    sys.exit(main())
