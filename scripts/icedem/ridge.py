"""3D ridge-length study: run input_decks/ridge_3d for several ridge lengths and analyse it.

After Muchow & Polojärvi (2024) and its ridge-length companion study ("Discrete element simulations on
pressure ridge formation: how the length-inclusion facilitates new research avenues"): the
ridging force per ridge length F/L against the ice pushed δ, its standard deviation over a δ
window (which grows as the ridge gets shorter), and how rubble particles come to rest and start
moving again (MDAnalysis on the dumps).

    scripts/python-ice -m icedem.ridge run --size reduced --lengths 60 30 10 --np 2
    scripts/python-ice -m icedem.ridge analyse out/ridge_3d
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from icedem import deck, env, lattice
from icedem.plotting import pyplot, save_figure

DECK = deck.path("ridge_3d")

# Sizes: sheet length in x, ice pushed, dump interval. "full" is the published setup
# (100 m sheet, 60 m pushed); "reduced" keeps the physics and shortens the push.
SIZES = {
    "tiny": dict(sheet_len=5.0, delta=0.6, dump_every=2500, thermo_every=250),
    "reduced": dict(sheet_len=25.0, delta=10.0, dump_every=12500, thermo_every=1250),
    "full": dict(sheet_len=100.0, delta=60.0, dump_every=25000, thermo_every=2500),
}

REST_SPEED = 0.001    # m/s: "a particle came to rest when its speed v_p <= 0.001 m/s" (companion study §3)


@dataclass
class DeckParams:
    """The deck variables the driver sets; the rest keep the deck's documented defaults."""

    h: float = 0.95
    a: float = 0.95
    E: float = 270e6
    nu: float = 0.3
    v: float = 0.16
    dt: float = 8e-5

    def section_width(self) -> float:
        """Beam width W that gives the hexagonal sheet the plate's bending stiffness (icedem.lattice)."""
        return lattice.sheet("hexagonal", 3, 4, self.a, self.h, self.E, self.nu).width


def run_one(outdir: Path, length: float, size: str, nprocs: int = 1, params: DeckParams | None = None,
            extra: dict | None = None) -> Path:
    """Run the deck for one ridge length into ``outdir``; returns that directory."""
    params = params or DeckParams()
    outdir.mkdir(parents=True, exist_ok=True)
    variables = dict(SIZES[size], L=length, h=params.h, a=params.a, E=params.E, nu=params.nu,
                     v=params.v, dt=params.dt, W=params.section_width(), outdir=".")
    variables.update(extra or {})
    result = deck.run(DECK, outdir, variables, nprocs, check=False)
    (outdir / "run.json").write_text(json.dumps(
        {"L": length, "size": size, "nprocs": nprocs, "variables": variables,
         "wall_s": result.wall_s, "returncode": result.returncode}, indent=1))
    if result.failed:
        errors = [line for line in (result.log + result.stdout + result.stderr).splitlines()
                  if "ERROR" in line]
        raise RuntimeError(f"ridge_3d failed for L = {length} m in {outdir}: "
                           f"{errors[-1] if errors else result.stderr[-2000:]}")
    return outdir


def read_force(rundir: Path):
    """(delta, F/L, Fz/L, broken bonds, mean height of the free sheet) columns of ridge_force.txt."""
    data = np.loadtxt(rundir / "ridge_force.txt", comments="#", ndmin=2)
    return tuple(data[:, k] for k in range(5))


def force_statistics(delta, force_per_length, window):
    """Mean and standard deviation of F/L over the pushed-ice window [lo, hi] (companion study: 30-60 m)."""
    lo, hi = window
    inside = (delta >= lo) & (delta <= hi)
    if inside.sum() < 2:
        raise ValueError(f"fewer than two force records in the window delta = {lo}..{hi} m")
    values = force_per_length[inside]
    return float(values.mean()), float(values.std(ddof=1))


def rest_and_reactivation(dump: Path, push_speed: float, dt_frame: float, track_length: float,
                          rest_speed: float = REST_SPEED):
    """Rest and reactivation of the particles that start in the front ``track_length`` of the sheet.

    A particle comes to rest at the first frame where its speed is <= ``rest_speed`` after it
    has moved faster than half the push speed (so the initial state at rest does not count). It
    is reactivated when, later, its speed exceeds ten times ``rest_speed``. Its displacement
    after rest, d = x(t) - x(t_rest), is split into the ridge's width (x), length (y) and depth
    (z) directions and normalised by the ice pushed after rest, delta_max = v (t_end - t_rest).
    Returns a dict of counts, fractions and the normalised displacements.
    """
    import MDAnalysis as mda

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        universe = mda.Universe(str(dump), format="LAMMPSDUMP", dt=dt_frame)
    positions, speeds = [], []
    for ts in universe.trajectory:
        positions.append(ts.positions.astype(float).copy())
        speeds.append(np.linalg.norm(ts.velocities, axis=1))
    positions = np.array(positions)                 # (frames, atoms, 3); MDAnalysis shifts the origin
    speeds = np.array(speeds)
    nframes = len(positions)
    x0 = positions[0, :, 0]
    tracked = np.where(x0 >= x0.max() - track_length)[0]
    moving = speeds > 0.5 * push_speed
    rest_frame = np.full(len(tracked), -1)
    reactivated = np.zeros(len(tracked), dtype=bool)
    for k, atom in enumerate(tracked):
        started = np.argmax(moving[:, atom]) if moving[:, atom].any() else nframes
        still = np.where(speeds[started:, atom] <= rest_speed)[0]
        if len(still):
            rest_frame[k] = started + still[0]
            reactivated[k] = (speeds[rest_frame[k] + 1:, atom] > 10.0 * rest_speed).any()
    rested = rest_frame >= 0
    normalised = []
    for k in np.where(rested)[0]:
        pushed_after = push_speed * dt_frame * (nframes - 1 - rest_frame[k])
        if pushed_after > 0.0:
            d = positions[-1, tracked[k]] - positions[rest_frame[k], tracked[k]]
            normalised.append(np.abs(d) / pushed_after)
    normalised = np.array(normalised).reshape(-1, 3)
    return {
        "tracked": int(len(tracked)),
        "came_to_rest": int(rested.sum()),
        "reactivated": int((reactivated & rested).sum()),
        "reactivated_fraction": float((reactivated & rested).sum() / rested.sum()) if rested.any() else 0.0,
        "d_over_delta": {"W": normalised[:, 0].tolist(), "L": normalised[:, 1].tolist(),
                         "D": normalised[:, 2].tolist()},
    }


def analyse(root: Path, window=None, track_length: float = 20.0) -> dict:
    """Force statistics of every run under ``root`` (one sub-directory per L), plots and summary.json."""
    runs = sorted((p for p in root.iterdir() if (p / "ridge_force.txt").exists()),
                  key=lambda p: -json.loads((p / "run.json").read_text())["L"])
    if not runs:
        raise FileNotFoundError(f"no ridge_3d runs (ridge_force.txt) under {root}")
    summary = {"runs": []}
    records = []
    for rundir in runs:
        meta = json.loads((rundir / "run.json").read_text())
        delta, fpl, _, broken, _ = read_force(rundir)
        win = window or (0.5 * delta[-1], delta[-1])
        mean, std = force_statistics(delta, fpl, win)
        entry = {"L": meta["L"], "dir": rundir.name, "window": list(win), "mean_F_per_L": mean,
                 "std_F_per_L": std, "broken_bonds": int(broken[-1]), "wall_s": meta["wall_s"],
                 "nprocs": meta["nprocs"]}
        dump = rundir / "ridge.lammpstrj"
        if dump.exists():
            var = meta["variables"]
            rest = rest_and_reactivation(dump, float(var["v"]), float(var["dt"]) * float(var["dump_every"]),
                                         min(track_length, float(var["sheet_len"])))
            entry["rest"] = {k: v for k, v in rest.items() if k != "d_over_delta"}
            entry["_d_over_delta"] = rest["d_over_delta"]
        summary["runs"].append(entry)
        records.append((meta["L"], delta, fpl))
    plot_force_records(records, root / "ridge_force_per_length.png")
    with_rest = [e for e in summary["runs"] if "_d_over_delta" in e]
    if with_rest:
        plot_rest_displacements(with_rest[0], root / "ridge_rest_displacement.png")
    for entry in summary["runs"]:
        entry.pop("_d_over_delta", None)
    if len(summary["runs"]) > 1:
        longest, shortest = summary["runs"][0], summary["runs"][-1]
        if longest["std_F_per_L"] > 0:
            summary["std_increase_shortest_vs_longest"] = shortest["std_F_per_L"] / longest["std_F_per_L"] - 1.0
    (root / "summary.json").write_text(json.dumps(summary, indent=1))
    return summary


def plot_force_records(records, path: Path) -> None:
    """F/L against delta, one panel per ridge length, longest on top (as Fig. 3 of the study)."""
    plt = pyplot()

    fig, axes = plt.subplots(len(records), 1, figsize=(7, 2.2 * len(records) + 0.6), sharex=True, squeeze=False)
    for ax, (length, delta, fpl) in zip(axes[:, 0], records):
        ax.plot(delta, fpl / 1e3, lw=0.8)
        ax.set_ylabel("F/L (kN/m)")
        ax.set_title(f"L = {length:g} m", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("ice pushed δ (m)")
    save_figure(fig, path, dpi=120)


def plot_rest_displacements(entry: dict, path: Path) -> None:
    """Histograms of d/delta_max after rest in the width, depth and length directions (Fig. 4 top)."""
    plt = pyplot()

    fig, axes = plt.subplots(1, 3, figsize=(10, 3))
    for ax, key, label in zip(axes, ("W", "D", "L"), ("width (x)", "depth (z)", "length (y)")):
        values = np.asarray(entry["_d_over_delta"][key])
        ax.hist(values, bins=np.arange(0.0, max(0.05, values.max() if len(values) else 0.05) + 0.01, 0.01))
        ax.set_xlabel(f"d/δ_max, {label}")
    axes[0].set_ylabel("particles")
    rest = entry["rest"]
    fig.suptitle(f"L = {entry['L']:g} m: {rest['came_to_rest']} of {rest['tracked']} tracked particles came "
                 f"to rest, {rest['reactivated']} moved again", fontsize=9)
    save_figure(fig, path, dpi=120)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.ridge",
                                     description="3D ridge-length study (input_decks/ridge_3d).")
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run the deck for each ridge length, then analyse")
    run.add_argument("--size", choices=sorted(SIZES), default="reduced",
                     help="scene size (default reduced; full: the published sheet)")
    run.add_argument("--lengths", type=float, nargs="+", default=[60.0, 30.0, 10.0],
                     help="ridge lengths L (m; default 60 30 10, as published)")
    run.add_argument("--np", type=int, default=1, help="MPI ranks per run (count, default 1)")
    run.add_argument("--out", type=Path, default=env.ROOT / "out" / "ridge_3d",
                     help="output directory, one subdirectory per length (default out/ridge_3d)")
    run.add_argument("--set", nargs=2, action="append", default=[], metavar=("VAR", "VALUE"),
                     help="override any deck variable, e.g. --set mu 0.3")
    ana = sub.add_parser("analyse", help="force statistics, rest/reactivation and plots of finished runs")
    ana.add_argument("root", type=Path, help="output directory of 'run'")
    ana.add_argument("--window", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                     help="window of ice pushed for the force statistics (m; default the second "
                          "half of the push)")
    args = parser.parse_args(argv)

    if args.command == "run":
        if any(length <= 0 for length in args.lengths):
            parser.error("ridge lengths must be positive")
        for length in args.lengths:
            print(f"ridge_3d: L = {length:g} m, size {args.size}, {args.np} rank(s) ...", flush=True)
            started = time.time()
            run_one(args.out / f"L{length:g}", length, args.size, args.np, extra=dict(args.set))
            print(f"ridge_3d: L = {length:g} m done in {time.time() - started:.0f} s", flush=True)
        root = args.out
        window = None
    else:
        root, window = args.root, args.window
    summary = analyse(root, window)
    for entry in summary["runs"]:
        print(f"L = {entry['L']:5g} m: F/L = {entry['mean_F_per_L'] / 1e3:8.3f} ± {entry['std_F_per_L'] / 1e3:.3f} kN/m "
              f"over delta {entry['window'][0]:.2f}-{entry['window'][1]:.2f} m, {entry['broken_bonds']} broken bonds")
    print(f"wrote {root / 'summary.json'} and {root / 'ridge_force_per_length.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
