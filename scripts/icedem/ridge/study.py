"""The study's analysis of all runs under a directory (``python -m icedem.ridge analyse``):
summary.json (the statistics table), per-particle rest tables, and the figures.

Per run: the δ reached, the mean and std of F/L over the window (only once the run has pushed
through the whole window) and over each 10 m segment of it pushed through so far, the
first-contact force against the later force, rest and reactivation of the tracked particles,
and the ridge geometry of every snapshot. Per L: the mean over realisations of the per-run
means and stds, their spread (std between realisations), the same per segment, and the ratio
of the std at the shortest to that at the longest L, over the window and per segment.
"""

from __future__ import annotations

import json
import os
import warnings
from pathlib import Path

import numpy as np

from icedem import deck
from icedem.plotting import pyplot, save_figure
from icedem.ridge import records, rubble, runs


def _meta(rundir: Path) -> dict:
    return json.loads((rundir / "run.json").read_text())


def _variables(rundir: Path) -> dict:
    """A run's deck variables: the deck's defaults, overridden by those the run was given."""
    return {**deck.defaults("ridge_3d"), **_meta(rundir)["variables"]}


def breaks(rundir: Path) -> np.ndarray:
    """Every bond break of a run: rows (ID 1, ID 2, step, time, x, y, z, stress ratio), each once."""
    rows = []
    for path in sorted(rundir.glob("ridge_breaks.*.txt")):
        lines = path.read_text().splitlines()
        start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")) + 1
        rows += [[float(v) for v in line.split()] for line in lines[start:] if line.strip()]
    if not rows:
        return np.zeros((0, 8))
    data = np.unique(np.array(rows), axis=0)
    return data[np.argsort(data[:, 2])]


def run_summary(rundir: Path, window) -> dict:
    meta = _meta(rundir)
    var = meta["variables"]
    rec = records.read_force(rundir)
    entry = {"run": rundir.name, "L": meta["L"], "realisation": meta["realisation"],
             "seed": int(var["seed"]), "delta": float(var["delta"]),
             "delta_reached": float(rec["delta"][-1]), "window": list(window),
             "wall_s": runs.wall_time(rundir, meta),
             "broken_bonds": int(rec["broken"][-1]),
             "max_overlap_ice_a": float(rec["overlap_ice"].max()),
             "max_overlap_floe_a": float(rec["overlap_floe"].max()),
             "max_overlap_side_a": float(rec["overlap_side"].max()),
             "deepest_ice_m": float(rec["z_min"].min()),
             "first_contact_delta": records.first_contact(rec),
             "first_peak_over_later_mean": records.first_peak_ratio(rec),
             "F_over_Fz": records.load_inclination(rec),
             "bounds": closed_form_bounds(_variables(rundir)), "first_failure": first_failure(rundir),
             "failure_coverage": failure_coverage(rundir),
             "mean_F_per_L": None, "std_F_per_L": None}
    if list(rundir.glob("ridge.*.lammpstrj")):
        # the front position against the face: the initial sheet's deepest pass of the floe's outline
        v = _variables(rundir)
        _, _, pos, _ = rubble.read_tracked(rundir, float(v["dt"]))
        radius = 0.5 * float(v["a"]) * (1 - 2 * np.sqrt(2) * float(v["jitter"]))
        h, rho_i, rho_w, a = float(v["h"]), float(v["rho_i"]), float(v["rho_w"]), float(v["a"])
        passed = rubble.floe_penetration(pos, radius, h, rho_i, rho_w)
        entry["max_floe_penetration_a"] = float(passed.max() / a)
        # the same beyond the lip's blunted edge (rubble riding over the lip there passes the
        # ideal outline without entering the floe's particles)
        tip = rubble.blunted_lip(0.5 * float(v["rigid_d"]) * a)
        beyond = rubble.lip_distance(pos, h, rho_i, rho_w) > tip
        entry["max_floe_penetration_beyond_lip_a"] = float(passed[beyond].max() / a) if beyond.any() else None
    if (rundir / "ridge_energy.txt").exists():
        entry["energy"] = records.energy_budget(records.read_energy(rundir), _length(rundir))
    if entry["delta_reached"] >= window[1] - 1e-9:
        entry["mean_F_per_L"], entry["std_F_per_L"] = records.force_statistics(rec["delta"], rec["F_per_L"], window)
        entry["std_F_per_L_smoothed_0.2m"] = records.smoothed_std(rec["delta"], rec["F_per_L"], window)
    entry["by_segment"] = segment_statistics(rec, window)
    return entry


SEGMENT = 10.0    # m of push per segment of the window (a run part-way through it has its first ones)


def segment_statistics(rec: dict, window, width: float = SEGMENT) -> list:
    """Mean and std of F/L over each ``width`` m segment of the window that the record has pushed
    through: statistics of a run still under way, and of how they move within a run."""
    out = []
    lo = window[0]
    while lo + width <= window[1] + 1e-9 and rec["delta"][-1] >= lo + width - 1e-9:
        mean, std = records.force_statistics(rec["delta"], rec["F_per_L"], (lo, lo + width))
        out.append({"window": [lo, lo + width], "mean_F_per_L": mean, "std_F_per_L": std})
        lo += width
    return out


REST_PERSIST = 5                      # snapshots a rest or a motion must last (the tables' value)
PERSIST_SCAN = (1, 2, 3, 5, 10, 20)   # the reactivated fraction's dependence on it


def rest_summary(rundir: Path, out: Path) -> dict | None:
    """Rest and reactivation of a run's tracked particles at ``REST_PERSIST`` snapshots (the
    per-particle table goes to ``out``), the same restricted to rubble, and the counts against
    the persistence over ``PERSIST_SCAN`` (in snapshots and in seconds)."""
    var = _meta(rundir)["variables"]
    if not list(rundir.glob("ridge.*.lammpstrj")):
        return None
    steps, ids, pos, speed = rubble.read_tracked(rundir, float(var["dt"]))
    delta = float(var["v"]) * float(var["dt"]) * steps
    rest = rubble.rest_and_reactivation(delta, pos, speed, persist=REST_PERSIST)
    table = rest.pop("table")
    table[:, 0] = ids[table[:, 0].astype(int)]
    np.savetxt(out, table, fmt="%.6g", header=" ".join(["id"] + rest.pop("table_columns")[1:])
               + f" (persistence {REST_PERSIST} snapshots)")
    # the same restricted to rubble (a push shorter than the study's leaves intact level ice
    # among the particles at rest)
    among = rubble.rubble_mask(pos, ids, breaks(rundir)[:, :2].ravel(), float(var["h"]))
    counts = ("tracked", "came_to_rest", "long_trajectories", "reactivated", "reactivated_fraction", "cycles_mean")
    only = rubble.rest_and_reactivation(delta, pos, speed, among=among, persist=REST_PERSIST)
    rest["rubble_only"] = {k: only[k] for k in counts}
    snapshot_s = float(steps[1] - steps[0]) * float(var["dt"]) if len(steps) > 1 else float("nan")
    rest["snapshot_s"] = snapshot_s
    rest["by_persistence"] = []
    for n in PERSIST_SCAN:
        scan = rest if n == REST_PERSIST else rubble.rest_and_reactivation(delta, pos, speed, persist=n)
        rest["by_persistence"].append({"persist": n, "persist_s": n * snapshot_s, **{k: scan[k] for k in counts}})
    return rest


#: the slice of ridge length (m) over which the geometry is also taken, the study's shortest L
GEOMETRY_SLICE = 10.0


def _geometry_snapshots(rundir: Path, near_delta: float | None = None):
    """Each snapshot ridge_geo.<step>.lammpstrj (with ``near_delta``, the one nearest that δ)
    as its δ and the arguments of rubble.geometry: positions, radii, masses, L, h, rho_i,
    rho_w and the bin width a."""
    from icedem.analysis.readers import universe

    files = sorted(rundir.glob("ridge_geo.*.lammpstrj"), key=rubble.dump_step)
    if not files:
        return
    var = _variables(rundir)
    h, a, v, dt, rho_i, rho_w = (float(var[k]) for k in ("h", "a", "v", "dt", "rho_i", "rho_w"))
    if near_delta is not None:
        files = [min(files, key=lambda p: abs(rubble.dump_step(p) * v * dt - near_delta))]
    for path in files:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ts = universe(path, timestep=dt).trajectory[0]
        yield v * ts.time, (ts.positions.astype(float), ts.data["radius"], ts.data["mass"], _length(rundir),
                            h, rho_i, rho_w, a)


def geometry_series(rundir: Path, near_delta: float | None = None) -> list:
    """Ridge geometry of every snapshot ridge_geo.<step>.lammpstrj, over all the ice (the keel
    reaches 17 m in front of the rigid floe by δ = 60 m at L = 10 m), over the whole ridge
    length and (keys ``sliced_*``, with the count ``slices``) as the mean over slices of about
    ``GEOMETRY_SLICE`` m of it (rubble.geometry_in_slices); with ``near_delta``, of the one
    snapshot nearest that δ."""
    out = []
    for delta, args in _geometry_snapshots(rundir, near_delta):
        geo = rubble.geometry(*args)
        geo.pop("profile")
        sliced = rubble.geometry_in_slices(*args, slice_length=GEOMETRY_SLICE)
        geo["slices"] = sliced.pop("slices")
        geo.update({f"sliced_{key}": value for key, value in sliced.items()})
        geo["delta"] = delta
        out.append(geo)
    return out


def slice_geometries(rundir: Path, near_delta: float) -> list:
    """The ridge geometry of each ``GEOMETRY_SLICE`` m slice of the ridge length, in order
    along y, at the snapshot nearest δ = ``near_delta`` (rubble.geometry_of_slices)."""
    for _, args in _geometry_snapshots(rundir, near_delta):
        return rubble.geometry_of_slices(*args, slice_length=GEOMETRY_SLICE)
    return []


def _length(rundir: Path) -> float:
    for log in sorted(rundir.glob("log.*.lammps")):
        for line in log.read_text().splitlines():
            if line.startswith("ridge_3d: L = "):
                return float(line.split()[3])
    raise ValueError(f"{rundir}: no 'ridge_3d: L = ' line in its logs")


def per_length(entries) -> list:
    out = []
    for length in sorted({e["L"] for e in entries}, reverse=True):
        done = [e for e in entries if e["L"] == length and e["mean_F_per_L"] is not None]
        row = {"L": length, "runs": len([e for e in entries if e["L"] == length]), "complete": len(done)}
        if done:
            means = np.array([e["mean_F_per_L"] for e in done])
            stds = np.array([e["std_F_per_L"] for e in done])
            smooth = np.array([e["std_F_per_L_smoothed_0.2m"] for e in done])
            row.update(mean_F_per_L=float(means.mean()), std_F_per_L=float(stds.mean()),
                       spread_of_means=float(means.std(ddof=1)) if len(done) > 1 else None,
                       spread_of_stds=float(stds.std(ddof=1)) if len(done) > 1 else None,
                       std_F_per_L_smoothed_0_2m=float(smooth.mean()))
        # per segment of the window, over the runs of this L that pushed through it
        segments = {}
        for e in entries:
            if e["L"] == length:
                for seg in e.get("by_segment", []):
                    segments.setdefault(tuple(seg["window"]), []).append(seg)
        row["by_segment"] = [{"window": list(w), "runs": len(segs),
                              "mean_F_per_L": float(np.mean([s["mean_F_per_L"] for s in segs])),
                              "std_F_per_L": float(np.mean([s["std_F_per_L"] for s in segs]))}
                             for w, segs in sorted(segments.items())]
        out.append(row)
    return out


def _shortest_over_longest(at: dict) -> tuple:
    """The shortest and the longest L of ``at`` (L to statistics) and the std of F/L at the
    shortest over that at the longest."""
    short, long_ = min(at), max(at)
    return short, long_, at[short]["std_F_per_L"] / at[long_]["std_F_per_L"]


def segment_std_ratios(per_l) -> list:
    """Per segment of the window pushed through at more than one L: the mean std of F/L at the
    shortest L over that at the longest, over the runs that reached the segment's end."""
    by_window = {}
    for row in per_l:
        for seg in row.get("by_segment", []):
            by_window.setdefault(tuple(seg["window"]), {})[row["L"]] = seg
    out = []
    for w, at in sorted(by_window.items()):
        if len(at) > 1:
            short, long_, ratio = _shortest_over_longest(at)
            out.append({"window": list(w), "L_short": short, "L_long": long_,
                        "runs": [at[short]["runs"], at[long_]["runs"]], "ratio": ratio})
    return out


def analyse(root: Path, window=(30.0, 60.0), figures: Path | None = None) -> dict:
    """The study's statistics (summary.json), rest tables and figures of every run under ``root``."""
    root = Path(root)
    figures = Path(figures or root.parent)
    rundirs = sorted(p.parent for p in root.glob("*/run.json") if (p.parent / "ridge_force.txt").exists())
    if not rundirs:
        raise FileNotFoundError(f"no ridge_3d runs (run.json and ridge_force.txt) under {root}")
    summary_file = figures / "summary.json"
    previous = {e["run"]: e for e in json.loads(summary_file.read_text())["runs"]} if summary_file.exists() else {}
    entries = []
    for rundir in rundirs:
        runs.unpark(rundir, restart=False)     # the dumps of a run parked in another checkout
        entry = run_summary(rundir, window)
        rest = rest_summary(rundir, figures / f"rest_{rundir.name}.txt")
        if rest is not None:
            entry["rest"] = {k: v for k, v in rest.items() if k != "histograms"}
            entry["_hist"] = rest["histograms"]
        entry["geometry"] = geometry_series(rundir)
        _carry_over_dump_results(entry, previous.get(rundir.name), figures / f"rest_{rundir.name}.txt")
        entries.append(entry)
    summary = {"window": list(window), "runs": entries, "per_L": per_length(entries)}
    by_l = {row["L"]: row for row in summary["per_L"] if "std_F_per_L" in row}
    if len(by_l) > 1:
        summary["std_ratio_shortest_over_longest"] = _shortest_over_longest(by_l)[2]
    summary["segment_std_ratios"] = segment_std_ratios(summary["per_L"])
    plot_force_records(rundirs, entries, figures / "ridge_force_per_length.png")
    plot_failure_positions(rundirs, figures / "ridge_failure_positions.png")
    with_hist = [e for e in entries if "_hist" in e]
    if with_hist:
        plot_rest_histograms(with_hist, figures / "ridge_rest_displacement.png")
    with_scan = [e for e in entries if "by_persistence" in e.get("rest", {})]
    if with_scan:
        plot_rest_persistence(with_scan, figures / "ridge_rest_persistence.png")
    for e in entries:
        e.pop("_hist", None)
    summary_file.write_text(json.dumps(summary, indent=1))
    return summary


DUMP_RESULTS = ("rest", "geometry", "max_floe_penetration_a", "max_floe_penetration_beyond_lip_a")
# what a previous summary's entry must share with this one to be of the same record
SAME_RECORD = ("seed", "delta_reached", "broken_bonds", "deepest_ice_m", "first_contact_delta", "max_overlap_ice_a")


def _carry_over_dump_results(entry: dict, previous: dict | None, rest_table: Path) -> None:
    """A run whose dumps this checkout lacks (dumps are not committed; a run finished before
    runs were parked left none) keeps what its dumps gave in the previous summary, when that
    summary is of the same force record; its displacement histograms come from its committed
    rest table. Without either, the entry has no rest, geometry or penetration results."""
    if previous is None:
        return
    missing = [k for k in DUMP_RESULTS if entry.get(k, []) == [] and k in previous and previous[k] != []]
    if previous.get("rest", {}).get("persist", REST_PERSIST) != REST_PERSIST:
        missing = [k for k in missing if k != "rest"]           # counted another way: not carried
    same = all(previous.get(k) == entry[k] for k in SAME_RECORD)
    if not missing or not same:
        return
    entry.update({k: previous[k] for k in missing})
    entry["from_previous_summary"] = missing
    ordered = {k: entry[k] for k in previous if k in entry}       # the previous summary's order
    ordered.update(entry)
    entry.clear()
    entry.update(ordered)
    if "rest" in missing:
        # its fractions follow from its counts by this analysis's definition
        rest = entry["rest"]
        for counts in [rest, rest.get("rubble_only", {})] + rest.get("by_persistence", []):
            if counts:
                counts["reactivated_fraction"] = rubble.reactivated_fraction(counts)
        if rest_table.exists():
            entry["_hist"] = rubble.displacement_histograms(np.loadtxt(rest_table, ndmin=2))


def plot_force_records(rundirs, entries, path: Path) -> None:
    """F/L against δ, one panel per L (longest on top, as the study's Fig. 3), shared y axis."""
    plt = pyplot()
    lengths = sorted({e["L"] for e in entries}, reverse=True)
    fig, axes = plt.subplots(len(lengths), 1, figsize=(7, 2.2 * len(lengths) + 0.6), sharex=True,
                             sharey=True, squeeze=False)
    for ax, length in zip(axes[:, 0], lengths):
        for rundir, e in zip(rundirs, entries):
            if e["L"] == length:
                rec = records.read_force(rundir)
                ax.plot(rec["delta"], rec["F_per_L"] / 1e3, lw=0.7, label=f"r{e['realisation']}")
        ax.set_ylabel("F/L (kN/m)")
        ax.set_title(f"L = {length:g} m", fontsize=9, loc="left")
        ax.legend(fontsize=7, loc="upper right")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("ice pushed δ (m)")
    save_figure(fig, path, dpi=120)


def plot_failure_positions(rundirs, path: Path) -> None:
    """Where along the ridge (y) bonds break against δ, one panel per run."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(rundirs), figsize=(3.2 * len(rundirs), 3.2), squeeze=False)
    for ax, rundir in zip(axes[0], rundirs):
        var = _meta(rundir)["variables"]
        b = breaks(rundir)
        if len(b):
            sc = ax.scatter(float(var["v"]) * b[:, 3], b[:, 5], c=b[:, 4], s=3, cmap="viridis")
            fig.colorbar(sc, ax=ax, label="x of the break (m)")
        ax.set_xlabel("ice pushed δ (m)")
        ax.set_ylabel("y along the ridge (m)")
        ax.set_title(rundir.name, fontsize=9, loc="left")
    save_figure(fig, path, dpi=120)


def plot_rest_histograms(entries, path: Path) -> None:
    """Histograms of d/δ_max after rest in W, D, L (bin 0.01), one row per run (the study's Fig. 4)."""
    plt = pyplot()
    fig, axes = plt.subplots(len(entries), 3, figsize=(10, 2.6 * len(entries)), squeeze=False)
    for row, e in zip(axes, entries):
        for ax, key in zip(row, ("W", "D", "L")):
            counts, edges = e["_hist"][key]
            ax.stairs(counts, edges)
            ax.set_xlabel(f"d_{key}/δ_max")
        row[0].set_ylabel(f"{e['run']}: particles")
    save_figure(fig, path, dpi=120)


def plot_rest_persistence(entries, path: Path) -> None:
    """The reactivated fraction and the rest cycles per particle against how long a rest or a
    motion must last to count, one line per run, with the study's about one half."""
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.2))
    for e in entries:
        scan = e["rest"]["by_persistence"]
        seconds = [row["persist_s"] for row in scan]
        left.plot(seconds, [row["reactivated_fraction"] for row in scan], "o-", label=e["run"])
        right.plot(seconds, [row["cycles_mean"] for row in scan], "o-", label=e["run"])
    left.axhline(0.5, color="k", lw=0.8, ls="--", label="the study: about half")
    left.set_ylabel("reactivated fraction")
    right.set_ylabel("rest cycles per particle")
    right.set_yscale("symlog", linthresh=1.0)
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_xlabel("a rest or a motion lasts at least (s)")
        ax.grid(alpha=0.3)
    left.legend(fontsize=7)
    save_figure(fig, path, dpi=120)


def main(args) -> None:
    summary = analyse(args.root, tuple(args.window), args.figures)
    for e in summary["runs"]:
        stats = (f"F/L = {e['mean_F_per_L'] / 1e3:.2f} ± {e['std_F_per_L'] / 1e3:.2f} kN/m"
                 if e["mean_F_per_L"] is not None else "window not reached")
        print(f"{e['run']}: delta {e['delta_reached']:.2f} of {e['delta']:g} m, {stats}, "
              f"{e['broken_bonds']} broken bonds, largest overlaps ice {e['max_overlap_ice_a']:.3f} a, "
              f"floe <= {e['max_overlap_floe_a']:.3f} a")
    print(f"wrote {Path(args.figures) / 'summary.json'}")


def window_statistics(rundir: Path, window) -> dict:
    """One run over the push window [lo, hi]: mean, std and 0.2 m-smoothed std of F/L, the
    broken bonds at hi and the deepest ice up to hi (its z, m; the water line is z = 0)."""
    rec = records.read_force(rundir)
    lo, hi = window
    if rec["delta"][-1] < hi - 1e-9:
        raise ValueError(f"{rundir}: reached delta = {rec['delta'][-1]:g} m, short of the window's end {hi:g} m")
    mean, std = records.force_statistics(rec["delta"], rec["F_per_L"], window)
    upto = rec["delta"] <= hi + 1e-9
    return {"mean_F_per_L": mean, "std_F_per_L": std,
            "std_F_per_L_smoothed_0.2m": records.smoothed_std(rec["delta"], rec["F_per_L"], window),
            "broken_bonds": int(rec["broken"][upto][-1]), "deepest_ice_m": float(rec["z_min"][upto].min())}


# largest bending moment of a semi-infinite floating beam under a vertical load P at its free
# edge, over P l: M(x) = -(P/lam) exp(-lam x) sin(lam x), lam = 1/(sqrt(2) l), at lam x = pi/4,
# sqrt(2) exp(-pi/4) sin(pi/4) = exp(-pi/4) (Hetenyi 1946, beams on elastic foundation)
EDGE_LOAD_MOMENT = float(np.exp(-np.pi / 4))


def closed_form_bounds(var: dict) -> dict:
    """The closed-form loads per metre of ridge of the mechanisms that could set the ridging
    force, for a run's variables: crushing of the whole thickness sigma_p h; buckling of the
    floating plate, 2 sqrt(rho_w g D) for an infinite plate (or a hinged edge) and sqrt(rho_w g D)
    for a free edge; the flexural failure of a floating beam under a vertical line load at its
    edge, sigma_t h^2/6 = EDGE_LOAD_MOMENT P l (l = (D/(rho_w g))^(1/4)), at lam x = pi/4 from
    the edge, and as a horizontal load through ice sliding on the 30° face. The lattice's bonds
    along the bending carry the fibre stress E h kappa/2 where the plate's is
    E h kappa/(2(1 - nu^2)) at the same D, so its straight edge fails at 1/(1 - nu^2) of the
    plate's load (``flexural_vertical_lattice_N_per_m``)."""
    h, E, nu = float(var["h"]), float(var["E"]), float(var["nu"])
    rho_w, g = float(var["rho_w"]), float(var["gravity"])
    D = E * h**3 / (12.0 * (1.0 - nu**2))
    ell = (D / (rho_w * g)) ** 0.25
    vertical = float(var["sigma_t"]) * h**2 / 6.0 / (EDGE_LOAD_MOMENT * ell)
    return {"crushing_N_per_m": float(var["sigma_p"]) * h,
            "buckling_N_per_m": 2.0 * float(np.sqrt(rho_w * g * D)),
            "buckling_free_edge_N_per_m": float(np.sqrt(rho_w * g * D)),
            "characteristic_length_m": ell,
            "flexural_vertical_N_per_m": vertical,
            "flexural_vertical_lattice_N_per_m": vertical / (1.0 - nu**2),
            "flexural_horizontal_N_per_m": vertical * records.sliding_inclination(float(var["mu"])),
            "flexural_crack_distance_m": np.pi / 4 * np.sqrt(2.0) * ell,
            "sliding_inclination": records.sliding_inclination(float(var["mu"]))}


def first_failure(rundir: Path, span: float = 2.0, burst: float = 0.05) -> dict:
    """How the sheet first fails: the largest F/L within ``span`` m of push after first contact
    and F_z/L at it, the δ of the first bond break, and the breaks within ``burst`` m of push of
    it (their count and their extent in x and y, m; the lip is at x = 0)."""
    var = _variables(rundir)
    rec = records.read_force(rundir)
    peak = records.first_peak(rec, span)
    out = dict.fromkeys(("first_peak_F_per_L", "first_peak_Fz_per_L", "first_peak_delta", "first_break_delta",
                         "first_burst_breaks", "first_burst_x_m", "first_burst_y_m"))
    if peak is not None:
        out.update(first_peak_F_per_L=float(rec["F_per_L"][peak]), first_peak_Fz_per_L=float(rec["Fz_per_L"][peak]),
                   first_peak_delta=float(rec["delta"][peak]))
    rows = breaks(rundir)
    if len(rows):
        pushed = rows[:, 2] * float(var["v"]) * float(var["dt"])
        first = rows[pushed <= pushed[0] + burst]
        out.update(first_break_delta=float(pushed[0]), first_burst_breaks=int(len(first)),
                   first_burst_x_m=[float(first[:, 4].min()), float(first[:, 4].max())],
                   first_burst_y_m=[float(first[:, 5].min()), float(first[:, 5].max())])
    return out


COVERAGE_BIN = 0.5        # m of push in which breaks count as one failure
COVERAGE_MIN_BREAKS = 5   # breaks a bin needs to count as a failure
COVERAGE_SEGMENT = 10.0   # m of push over which the coverage is reported


def failure_coverage(rundir: Path, bin_m: float = COVERAGE_BIN) -> list:
    """How much of the ridge length the sheet's failures span, per ``COVERAGE_SEGMENT`` m of
    push the run has completed: its breaks grouped in bins of ``bin_m`` m of push; in each
    bin with at least ``COVERAGE_MIN_BREAKS`` breaks, the fraction of the sheet's rows (y cells
    of the row spacing a sqrt(3)/2 across the ridge length) holding a break. Per segment: the
    bins counted, their mean coverage and the fraction of them covering 0.8 of the length or
    more (a failure along a line across the whole ridge, as the study's at L = 10 m)."""
    var = _variables(rundir)
    rows = breaks(rundir)
    reached = runs.delta_reached(rundir)
    dy = float(var["a"]) * np.sqrt(3.0) / 2.0
    n_rows = max(1, int(round(_length(rundir) / dy)))
    pushed = rows[:, 2] * float(var["v"]) * float(var["dt"])     # breaks() is (0, 8) without any
    out = []
    for lo in np.arange(0.0, reached - COVERAGE_SEGMENT + 1e-9, COVERAGE_SEGMENT):
        cover = []
        for b0 in np.arange(lo, lo + COVERAGE_SEGMENT - 1e-9, bin_m):
            y = rows[(pushed >= b0) & (pushed < b0 + bin_m), 5]
            if len(y) >= COVERAGE_MIN_BREAKS:
                cover.append(min(1.0, len(np.unique(np.floor(y / dy))) / n_rows))
        out.append({"delta": [float(lo), float(lo + COVERAGE_SEGMENT)], "failures": len(cover),
                    "mean_coverage": float(np.mean(cover)) if cover else None,
                    "fraction_across": float(np.mean(np.array(cover) >= 0.8)) if cover else None})
    return out


def first_loading_statistics(rundir: Path, upto: float, span: float = 2.0) -> dict:
    """A run's first loading of the rigid floe, from its force record up to δ = ``upto`` only
    (so that runs pushed further compare on the same span): the load's mean inclination F/F_z
    over the first ``span`` m of push after first contact (records.load_inclination), the
    largest F/L there over the mean from there to ``upto`` (records.first_peak_ratio) and the
    largest overlap of the pairs with the floe or the ice up to ``upto`` (a; the record's bound
    on the overlap with the floe)."""
    rec = records.read_force(rundir)
    start = records.first_contact(rec)

    def cut(hi):
        rows = rec["delta"] <= hi + 1e-9
        return {name: column[rows] for name, column in rec.items()}
    return {"F_over_Fz": records.load_inclination(cut(start + span)),
            "first_peak_over_later_mean": records.first_peak_ratio(cut(upto), span=span, later=(start + span, upto)),
            "max_overlap_floe_a": float(cut(upto)["overlap_floe"].max())}


def _relative_to_results(path: Path, runs_root: Path) -> str:
    """``path`` relative to the parent of the study's run directory (results/), as committed."""
    return os.path.relpath(Path(path).resolve(), Path(runs_root).resolve().parent)


def cpu_seconds_to(rundir: Path, hi: float) -> float | None:
    """A run's CPU seconds to delta = ``hi`` (runs.cpu_time), when it was pushed to ``hi`` and
    no further in sittings that all finished (run.json); otherwise None, since its time does not
    measure that push."""
    sittings = _meta(rundir).get("sittings", [])
    if not sittings or any(s["wall_s"] is None for s in sittings) or abs(runs.delta_reached(rundir) - hi) > 0.05:
        return None
    return runs.cpu_time(rundir)


def timestep_check(coarse_root: Path, fine_root: Path, window, extra=(), quarter=()) -> dict:
    """The statistics the study reports, per realisation, at the deck's dt (runs under
    ``coarse_root``) and at dt/2 (the same realisations under ``fine_root``) over ``window``:
    per dt the mean over realisations and their spread (std between realisations), and the
    change from dt to dt/2 against that spread. Runs differ step by step once ice breaks, so
    the distributions, not the records, are compared. ``extra``: further (coarse, fine) pairs of
    directories holding more realisations (e.g. ones not pushed the study's whole way).
    ``quarter``: directories of some of these realisations at dt/4; each statistic then also gets
    their values, and the means at dt and dt/2 of the same realisations, each step's change
    from dt/4 (the finest step, taken as the reference) and that change over the larger spread
    between realisations, and per error target the cheapest step (:func:`cheapest_steps`).
    Each step's cost: the CPU time of each of its runs pushed to the window's end
    (:func:`cpu_seconds_to`), and their mean per realisation."""
    out = {"window": list(window), "statistics": {}}
    pairs = [(Path(coarse_root), Path(fine_root))] + [(Path(c), Path(f)) for c, f in extra]
    paired = [(coarse / p.parent.name, fine / p.parent.name)
             for coarse, fine in pairs for p in sorted(fine.glob("*/run.json"))]
    names = [c.name for c, _ in paired]
    if len(set(names)) != len(names):
        raise ValueError(f"a realisation appears twice among the runs: {sorted(names)}")
    finest = [p.parent for q in quarter for p in sorted(Path(q).glob("*/run.json"))]
    if quarter and not finest:
        raise ValueError(f"no runs (*/run.json) under the dt/4 directories {[str(q) for q in quarter]}")
    finest_names = [d.name for d in finest]
    if len(set(finest_names)) != len(finest_names) or not set(finest_names) <= set(names):
        raise ValueError(f"the dt/4 runs {finest_names} must be distinct realisations among {names}")
    per = {"dt": [window_statistics(c, window) for c, _ in paired],
           "dt/2": [window_statistics(f, window) for _, f in paired]}
    out["runs"] = names
    out["extra"] = [[_relative_to_results(c, coarse_root), _relative_to_results(f, coarse_root)]
                    for c, f in pairs[1:]]
    levels = {"dt": [c for c, _ in paired], "dt/2": [f for _, f in paired]}
    if finest:
        per["dt/4"] = [window_statistics(d, window) for d in finest]
        levels["dt/4"] = finest
        out["quarter"] = [_relative_to_results(Path(q), coarse_root) for q in quarter]
        out["quarter_runs"] = finest_names
    out["cpu_s"] = {label: {d.name: t for d in dirs if (t := cpu_seconds_to(d, window[1])) is not None}
                    for label, dirs in levels.items()}
    out["cpu_s_per_realisation"] = {label: float(np.mean(list(t.values()))) if t else None
                                    for label, t in out["cpu_s"].items()}
    for key in per["dt"][0]:
        row = {}
        for label, stats in per.items():
            values = np.array([s[key] for s in stats], dtype=float)
            row[label] = {"values": values.tolist(), "mean": float(values.mean()),
                          "spread": float(values.std(ddof=1)) if len(values) > 1 else None}
        spreads = [row[k]["spread"] for k in ("dt", "dt/2") if row[k]["spread"] is not None]
        largest = max(spreads) if spreads and max(spreads) > 0 else None
        change = row["dt/2"]["mean"] - row["dt"]["mean"]
        row["change"] = change
        row["relative_change"] = change / row["dt"]["mean"] if row["dt"]["mean"] else None
        row["change_over_spread"] = change / largest if largest else None
        if finest:
            same = [names.index(n) for n in finest_names]
            reference = row["dt/4"]["mean"]
            # a difference of two means over n chaotic realisations each is known to spread * sqrt(2/n)
            row["dt/4"]["relative_uncertainty"] = (max(spreads) * np.sqrt(2.0 / len(same)) / abs(reference)
                                                   if spreads and reference else None)
            row["dt/4"]["against"] = {}
            for label in ("dt", "dt/2"):
                mean_same = float(np.mean([row[label]["values"][k] for k in same]))
                diff = mean_same - reference
                row["dt/4"]["against"][label] = {
                    "mean_same_runs": mean_same, "change_from_dt/4": diff,
                    "relative_change_from_dt/4": diff / reference if reference else None,
                    "change_from_dt/4_over_spread": diff / largest if largest else None}
        out["statistics"][key] = row
    if finest:
        out["cheapest_step_per_target"] = cheapest_steps(out)
    return out


#: the statistics of the time-step check's error-against-cost figure and its table of targets
TIMESTEP_HEADLINES = ("mean_F_per_L", "std_F_per_L", "broken_bonds", "deepest_ice_m")


def cheapest_steps(table, targets=(0.10, 0.05, 0.01)) -> dict:
    """Per error target, the coarsest step of the time-step check whose every headline statistic
    lies within the target of dt/4's on the same realisations; None where dt/2 does not, and
    "unresolved" where the target is finer than some headline's change is known
    (relative_uncertainty: the spread between realisations)."""
    out = {}
    rows = [table["statistics"][key]["dt/4"] for key in TIMESTEP_HEADLINES]
    for target in targets:
        if any(row["relative_uncertainty"] is None or row["relative_uncertainty"] > target for row in rows):
            out[f"{target:g}"] = "unresolved"
            continue
        meets = [label for label in ("dt", "dt/2") if all(
            row["against"][label]["relative_change_from_dt/4"] is not None
            and abs(row["against"][label]["relative_change_from_dt/4"]) <= target for row in rows)]
        out[f"{target:g}"] = meets[0] if meets else None
    return out


def plot_timestep_check(table, path: Path) -> Path:
    """Each headline statistic's relative change from dt/4 against the CPU time per realisation,
    log-log, each point labelled with its step (a step without a timed run, or a change of
    exactly 0, is left out); dotted, how well the change is known (relative_uncertainty)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    cost = table["cpu_s_per_realisation"]
    for key, colour in zip(TIMESTEP_HEADLINES, ("C0", "C1", "C2", "C3")):
        row = table["statistics"][key]
        points = [(cost[label], abs(row["dt/4"]["against"][label]["relative_change_from_dt/4"]), label)
                  for label in ("dt", "dt/2") if cost[label]
                  and row["dt/4"]["against"][label]["relative_change_from_dt/4"]]
        if points:
            ax.loglog([p[0] for p in points], [p[1] for p in points], "o-", color=colour, label=key)
        for x, err, label in points:
            ax.annotate(label, (x, err), textcoords="offset points", xytext=(4, 4), fontsize=8)
        if row["dt/4"]["relative_uncertainty"]:
            ax.axhline(row["dt/4"]["relative_uncertainty"], color=colour, ls=":", lw=1)
    if cost["dt/4"]:
        ax.axvline(cost["dt/4"], color="0.5", lw=1)
        ax.annotate("dt/4 (reference)", (cost["dt/4"], ax.get_ylim()[0]), textcoords="offset points",
                    xytext=(-4, 6), fontsize=8, rotation=90, ha="right", va="bottom")
    lo, hi = table["window"]
    ax.set_xlabel(f"CPU time per realisation to δ = {hi:g} m (s)")
    ax.set_ylabel("relative change from dt/4")
    ax.set_title(f"ridge_3d, L = 10 m, δ = {lo:g}–{hi:g} m, realisations {', '.join(table['quarter_runs'])}\n"
                 "dotted: how well each change is known (the spread between realisations)", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    ax.grid(alpha=0.3, which="both")
    return save_figure(fig, path, dpi=110)


def variant_check(base_root: Path, variants: dict, window) -> dict:
    """Runs of one realisation with a setting changed (``variants``: name -> run directory)
    against the study's realisations at the deck's defaults (the runs under ``base_root`` of the
    variants' ridge length):
    per statistic of :func:`window_statistics`, and of the geometry at the window's end
    (geometry_series), the baseline's values, their mean and spread (std between
    realisations), each variant's value, its change from the baseline run of the same seed and
    that change over the spread. A change within the spread is not resolved by these runs.
    A baseline run without its dumps takes its geometry from the analysis beside ``base_root``
    (summary.json). The first loading (:func:`first_loading_statistics`) counts the record up
    to the window's end only. Each variant with an energy record also gets its budget per metre (records.energy_budget)."""
    # the baseline's analysis (python -m icedem.ridge analyse) keeps its geometry series, for
    # runs whose dumps are not committed
    summary_path = Path(base_root).parent / "summary.json"
    analysed = ({r["run"]: r.get("geometry", []) for r in json.loads(summary_path.read_text())["runs"]}
                if summary_path.exists() else {})

    def stats(rundir):
        row = window_statistics(rundir, window) | first_loading_statistics(rundir, window[1])
        geo = geometry_series(rundir, near_delta=window[1])
        if not geo and analysed.get(rundir.name) and rundir.parent.resolve() == Path(base_root).resolve():
            geo = [min(analysed[rundir.name], key=lambda g: abs(g["delta"] - window[1]))]
        if geo:
            row.update({f"geometry_{k}": v for k, v in geo[0].items()})
        return row

    for d in variants.values():
        if not (Path(d) / "run.json").exists():
            raise ValueError(f"{d}: not a ridge_3d run directory (no run.json)")
    # the requested ridge length (run.json): a periodic ridge spans whole lattice periods, so
    # its L_y differs from the side-ice ridge's at the same L
    lengths = {float(_meta(Path(d))["L"]) for d in variants.values()}
    if len(lengths) != 1:
        raise ValueError(f"the variants must share one ridge length, got {sorted(lengths)}")
    same_length = [p.parent for p in sorted(Path(base_root).glob("*/run.json"))
                   if float(_meta(p.parent)["L"]) in lengths]
    if not same_length:
        raise ValueError(f"{base_root}: no baseline run at L = {lengths.pop():g} m")
    base = {d.name: stats(d) for d in same_length}
    out = {"window": list(window), "baseline": sorted(base), "variants": {}, "statistics": {}}
    var = {name: (Path(d), stats(Path(d))) for name, d in variants.items()}
    for key in next(iter(base.values())):
        values = np.array([b.get(key, np.nan) for b in base.values()], dtype=float)
        finite = values[np.isfinite(values)]
        row = {"baseline": dict(zip(base, values.tolist())), "baseline_mean": float(finite.mean()) if len(finite) else None,
               "baseline_spread": float(finite.std(ddof=1)) if len(finite) > 1 else None}
        for name, (d, st) in var.items():
            value = st.get(key)
            same_seed = base.get(d.name, {}).get(key)
            change = None if value is None or same_seed is None else value - same_seed
            spread = row["baseline_spread"]
            row[name] = {"value": value, "change_from_same_seed": change,
                         "change_over_spread": change / spread if change is not None and spread else None}
        out["statistics"][key] = row
    out["energy"] = {name: records.energy_budget(records.read_energy(d), _length(d))
                     for name, (d, _) in var.items() if (d / "ridge_energy.txt").exists()}
    out["variants"] = {name: _relative_to_results(d, base_root) for name, (d, _) in var.items()}
    return out


#: the rows of variants_markdown: key, label, scale, format
VARIANT_ROWS = [("mean_F_per_L", "mean F/L (kN/m)", 1e-3, ".3g"), ("std_F_per_L", "std of F/L (kN/m)", 1e-3, ".3g"),
                ("std_F_per_L_smoothed_0.2m", "std smoothed over 0.2 m (kN/m)", 1e-3, ".3g"),
                ("broken_bonds", "broken bonds at the window's end", 1.0, ".0f"),
                ("deepest_ice_m", "deepest ice (m)", 1.0, ".2f"),
                ("geometry_keel_depth", "keel depth (m)", 1.0, ".2f"), ("geometry_keel_width", "keel width (m)", 1.0, ".1f"),
                ("geometry_keel_area", "keel cross-section (m²)", 1.0, ".1f"),
                ("geometry_sail_height", "sail height (m)", 1.0, ".2f"),
                ("F_over_Fz", "F/F_z over the first 2 m after contact", 1.0, ".2f"),
                ("first_peak_over_later_mean", "first peak over the later mean F/L", 1.0, ".2f"),
                ("max_overlap_floe_a", "largest overlap with the floe, at most (a)", 1.0, ".3f")]


def variants_markdown(table) -> str:
    """The variant check as a table: per statistic the baseline realisations, and each variant's
    value with its change from the baseline run of its seed and that change over the spread."""
    names = list(table["variants"])
    lines = ["| statistic (δ = %g–%g m) | %s | %s |" % (*table["window"], ", ".join(table["baseline"]),
                                                    " | ".join(names)),
             "|---|---|" + "---|" * len(names)]
    for key, label, scale, fmt in VARIANT_ROWS:
        row = table["statistics"].get(key)
        if row is None:
            continue
        base = ", ".join(f"{v * scale:{fmt}}" for v in row["baseline"].values())
        cells = []
        for name in names:
            v = row[name]
            if v["value"] is None:
                cells.append("–")
                continue
            over = "" if v["change_over_spread"] is None else f", {v['change_over_spread']:+.1f} spreads"
            cells.append(f"{v['value'] * scale:{fmt}} ({v['change_from_same_seed'] * scale:+{fmt}}{over})")
        lines.append(f"| {label} | {base} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _power_law(x, y):
    """The exponent b and prefactor A of y = A x^b, by least squares in log-log."""
    b, log_a = np.polyfit(np.log(x), np.log(y), 1)
    return float(b), float(np.exp(log_a))


def thickness_series(runs_by_h: dict, window, relative_to: Path | None = None) -> dict:
    """The mean ridging force against the ice thickness: ``runs_by_h`` maps h (m) to the run
    directories at that h; per h the window statistics of each run (:func:`window_statistics`)
    and their mean; the free power law mean F/L = A h^b fitted to the per-h means by least
    squares in log-log (b and A; with three thicknesses there are no useful intervals), and the
    local exponent between neighbouring thicknesses, ln(F2/F1)/ln(h2/h1), which a single power
    law would hold constant. Per h, the runs with an energy record also give the mean of their
    budgets per metre of ridge over their whole push (records.energy_budget) and its worst
    closure. With ``relative_to`` each row also gives its run directories relative to it, so
    that the table can be recomputed from where it is committed. All runs must be at one ridge
    length (their run.json's L), which the table states."""
    lengths = {str(d): _meta(Path(d)).get("L") for dirs in runs_by_h.values() for d in dirs}
    if None in lengths.values() or len(set(lengths.values())) != 1:
        raise ValueError("a thickness series needs runs at one ridge length L (run.json), got "
                         + ", ".join(f"{d}: L = {length}" for d, length in sorted(lengths.items())))
    rows = []
    for h in sorted(runs_by_h):
        stats = [window_statistics(Path(d), window) for d in runs_by_h[h]]
        row = {"h": float(h), "runs": [Path(d).name for d in runs_by_h[h]], "statistics": stats,
               "mean_F_per_L": float(np.mean([st["mean_F_per_L"] for st in stats]))}
        budgets = [records.energy_budget(records.read_energy(Path(d)), _length(Path(d)))
                   for d in runs_by_h[h] if (Path(d) / "ridge_energy.txt").exists()]
        if budgets:
            row["energy_per_metre_J_per_m"] = {term: float(np.mean([b["per_metre_J_per_m"][term] for b in budgets]))
                                               for term in budgets[0]["per_metre_J_per_m"]}
            row["energy_runs"] = len(budgets)
            row["energy_max_residual_over_input"] = max(b["max_residual_over_input"] for b in budgets)
        if relative_to is not None:
            row["dirs"] = [os.path.relpath(Path(d).resolve(), Path(relative_to).resolve()) for d in runs_by_h[h]]
        rows.append(row)
    out = {"window": list(window), "L": float(next(iter(lengths.values()))), "thicknesses": rows}
    if len(rows) > 1:
        h = np.array([r["h"] for r in rows])
        force = np.array([r["mean_F_per_L"] for r in rows])
        b, prefactor = _power_law(h, force)
        out.update(exponent=b, prefactor_N_per_m_at_1m=prefactor,
                   local_exponents=(np.diff(np.log(force)) / np.diff(np.log(h))).tolist())
        # the same free power law for the depth of the deepest ice (per-h mean) and, where every
        # h has a budget, for each energy term per metre of ridge (positive terms only)
        depth = [-np.mean([st["deepest_ice_m"] for st in r["statistics"]]) for r in rows]
        out["deepest_ice_exponent"] = _power_law(h, depth)[0]
        if all("energy_per_metre_J_per_m" in r for r in rows):
            terms = {t: [r["energy_per_metre_J_per_m"][t] for r in rows] for t in rows[0]["energy_per_metre_J_per_m"]}
            terms["put_in"] = [a + b for a, b in zip(terms["W_push"], terms["E_fed"])]
            out["energy_exponents"] = {t: _power_law(h, v)[0] for t, v in terms.items() if min(v) > 0}
    return out


def feed_check(whole: Path, fed: Path, window) -> dict:
    """The force record of a run fed in at the far end against that of the whole sheet: the
    largest difference before the first break (relative to the largest force), and the mean and
    std of F/L and the broken bonds of each over ``window``."""
    a, b = records.read_force(whole), records.read_force(fed)
    n = min(len(a["step"]), len(b["step"]))
    intact = (a["broken"][:n] == 0) & (b["broken"][:n] == 0)
    scale = float(np.abs(a["F_per_L"]).max())
    out = {"window": list(window), "records": n,
           "before_first_break_max_diff_over_max_F": float(np.abs(a["F_per_L"][:n] - b["F_per_L"][:n])[intact].max() / scale)}
    for name, rec in (("whole", a), ("fed", b)):
        mean, std = records.force_statistics(rec["delta"], rec["F_per_L"], window)
        inside = (rec["delta"] >= window[0]) & (rec["delta"] <= window[1])
        out[name] = {"mean_F_per_L": mean, "std_F_per_L": std, "broken_bonds": int(rec["broken"][inside][-1])}
    return out
