"""The drop_drift driver: ice blocks of four sizes dropped into a current (input_decks/drop_drift).

Runs the deck through scripts/lmp-ice, reads its dump through MDAnalysis in true coordinates
(icedem.analysis.readers.universe), then compares each block's heave with its analytic floating
draft (the cap depth h where rho_w V_cap(h) = rho_i V_sphere) and its drift with the current speed.
Writes, in the output directory (default input_decks/drop_drift/run/):
  log.lammps        the LAMMPS log
  drop_drift.dump   the trajectories
  drop_drift.png    heave and drift against the analytic draft and current speed
  drop_drift.log    the comparison, also printed

    python -m icedem.drop_drift [--steps N] [--out DIR] [--np N]
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from icedem import deck, env
from icedem.analysis import readers
from icedem.plotting import pyplot, save_figure

DEFAULTS = {k: v for k, v in deck.defaults("drop_drift").items() if k in ("dt", "current", "rho_i", "rho_w")}


def cap_volume(r, h):
    """Spherical cap of height h: pi h^2 (3r - h) / 3."""
    return math.pi * h * h * (3 * r - h) / 3


def floating_draft(r, rho_i, rho_w):
    """Cap depth (m) where the displaced water weighs as much as the sphere."""
    target = rho_i / rho_w * 4 / 3 * math.pi * r ** 3
    return brentq(lambda h: cap_volume(r, h) - target, 0.0, 2 * r, xtol=1e-14, rtol=1e-15)


def read_dump(path, dt):
    """The deck's dump through MDAnalysis -> (times in s, {column: array[frame, atom]}), atoms
    sorted by id, positions in the deck's own coordinates."""
    frames = list(readers.frames(readers.universe(path, timestep=dt)))
    t = np.array([f["time"] for f in frames])
    columns = {"xu": np.array([f["xyz"][:, 0] for f in frames]),
               "yu": np.array([f["xyz"][:, 1] for f in frames]),
               "zu": np.array([f["xyz"][:, 2] for f in frames])}
    for name in ("radius", "vx", "vy", "vz"):
        columns[name] = np.array([f[name] for f in frames])
    return t, columns


def analyse(out, params):
    t, data = read_dump(out / "drop_drift.dump", params["dt"])
    radius = data["radius"][0]
    draft = radius[None, :] - data["zu"]           # immersion depth of each block (level 0)
    drift = data["vx"]
    want = np.array([floating_draft(r, params["rho_i"], params["rho_w"]) for r in radius])
    late = t >= 0.8 * t[-1]                                   # the last fifth of the run
    rows = []
    for k, r in enumerate(radius):
        rows.append({
            "radius": r, "draft_analytic": want[k], "draft_final": draft[-1, k],
            "draft_err_final": draft[-1, k] / want[k] - 1,
            "draft_err_late_mean": draft[late, k].mean() / want[k] - 1,
            "drift_final": drift[-1, k], "drift_over_current": drift[-1, k] / params["current"],
            "drift_max_over_current": drift[:, k].max() / params["current"],
        })
    return t, draft, drift, want, rows


def plot(path, t, draft, drift, want, rows, current):
    plt = pyplot()

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for k, row in enumerate(rows):
        line, = ax1.plot(t, draft[:, k], lw=1.2, label=f"r = {row['radius']:g} m")
        ax1.axhline(want[k], color=line.get_color(), ls="--", lw=0.9)
        ax2.plot(t, drift[:, k], lw=1.2, color=line.get_color(), label=f"r = {row['radius']:g} m")
    ax2.axhline(current, color="k", ls="--", lw=0.9, label=f"current {current:g} m/s")
    ax1.set_ylabel("immersion depth h (m)\n(dashed: analytic draft)")
    ax1.set_title("drop_drift: ice blocks dropped into a current (fix ice/buoyancy + ice/drag)")
    ax1.legend(loc="lower right", fontsize=8)
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("drift velocity vx (m/s)")
    ax2.legend(loc="lower right", fontsize=8)
    ax1.grid(alpha=0.3)
    ax2.grid(alpha=0.3)
    save_figure(fig, path, dpi=110)


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m icedem.drop_drift", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--steps", type=int, default=30000,
                        help="time steps of dt = 0.01 s (steps, default 30000, i.e. 300 s)")
    parser.add_argument("--out", type=Path, default=env.ROOT / "input_decks" / "drop_drift" / "run",
                        help="output directory (default input_decks/drop_drift/run)")
    parser.add_argument("--np", type=int, default=1, dest="nprocs", help="MPI ranks (count, default 1)")
    args = parser.parse_args(argv)

    params = dict(DEFAULTS)
    deck.run("drop_drift", args.out, {"nsteps": args.steps}, nprocs=args.nprocs)
    t, draft, drift, want, rows = analyse(args.out, params)
    plot(args.out / "drop_drift.png", t, draft, drift, want, rows, params["current"])

    lines = [f"drop_drift: {len(rows)} blocks, rho_i = {params['rho_i']}, rho_w = {params['rho_w']}, "
             f"current = {params['current']} m/s, {t[-1]:g} s simulated",
             "radius  draft(analytic)  draft(final)  rel.err(final)  rel.err(mean last 20%)  "
             "vx/current(final)  max vx/current"]
    for row in rows:
        lines.append(f"{row['radius']:6.2f}  {row['draft_analytic']:15.6f}  {row['draft_final']:12.6f}  "
                     f"{row['draft_err_final']:+14.2e}  {row['draft_err_late_mean']:+22.2e}  "
                     f"{row['drift_over_current']:17.4f}  {row['drift_max_over_current']:14.4f}")
    lines.append(f"plot: {args.out / 'drop_drift.png'}; log: {args.out / 'log.lammps'}")
    text = "\n".join(lines)
    (args.out / "drop_drift.log").write_text(text + "\n")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
