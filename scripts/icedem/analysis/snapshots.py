"""Pictures of dump frames: particles as discs coloured by broken bonds (or any dump column).

``python -m icedem.analysis.snapshots DATA DUMP OUT.png [--steps S ...] [--color v_brk]``
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from icedem.analysis import readers
from icedem.plotting import pyplot


def load_frames(data, dump, timestep=None):
    """Frames of a run in true coordinates (:func:`icedem.analysis.readers.universe`)."""
    return list(readers.frames(readers.universe(dump, data, timestep=timestep)))


def nearest_frames(frames, steps):
    have = np.array([f["step"] for f in frames])
    return [frames[int(np.argmin(np.abs(have - s)))] for s in steps]


def draw(ax, frame, color="v_brk", vmax=None, level=0.0, cmap="viridis"):
    """Draw one frame on ``ax``: discs of their radius, coloured by a dump column."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    xy = frame["xy"]
    rad = frame.get("radius", np.full(len(xy), 0.5))
    values = frame.get(color, np.zeros(len(xy)))
    coll = PatchCollection([Circle(p, r) for p, r in zip(xy, rad)], cmap=cmap, linewidths=0)
    coll.set_array(np.asarray(values, dtype=float))
    coll.set_clim(0, vmax if vmax is not None else max(1.0, float(np.max(values))))
    ax.add_collection(coll)
    pad = 2 * rad.max()
    ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
    ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
    ax.axhline(level, color="tab:blue", lw=0.8, alpha=0.6)
    ax.set_aspect("equal")
    return coll


def render(data, dump, out, steps=None, titles=None, color="v_brk", level=0.0, xwindow=None,
           ywindow=None, timestep=None):
    """Write a PNG with one panel per requested step (all frames if steps is None).

    ``xwindow`` is one (xmin, xmax) for every panel, or a list with one per panel.
    """
    plt = pyplot()

    frames = load_frames(data, dump, timestep)
    chosen = frames if steps is None else nearest_frames(frames, steps)
    vmax = max(1.0, max(float(np.max(f.get(color, [0]))) for f in chosen))
    if xwindow is None:
        xs = np.concatenate([f["xy"][:, 0] for f in chosen])
        xwindow = (xs.min(), xs.max())
    xwins = list(xwindow) if isinstance(xwindow, list) else [xwindow] * len(chosen)
    if ywindow is None:  # one y range for every panel: what the frames hold in the x window
        ys, pad = [], 0.0
        for f, xw in zip(chosen, xwins):
            inside = (f["xy"][:, 0] > xw[0]) & (f["xy"][:, 0] < xw[1])
            ys.append(f["xy"][inside, 1])
            pad = max(pad, 1.5 * float(np.max(f.get("radius", [0.5]))))
        ys = np.concatenate(ys)
        ywindow = (min(ys.min(), level) - pad, max(ys.max(), level) + pad)
    aspect = (ywindow[1] - ywindow[0]) / (xwins[0][1] - xwins[0][0])
    fig, axes = plt.subplots(len(chosen), 1, figsize=(10, len(chosen) * (8.5 * aspect + 0.55) + 0.5),
                             squeeze=False)
    coll = None
    for k, (ax, frame) in enumerate(zip(axes[:, 0], chosen)):
        coll = draw(ax, frame, color=color, vmax=vmax, level=level)
        ax.set_xlim(*xwins[k])
        if ywindow is not None:
            ax.set_ylim(*ywindow)
        label = titles[k] if titles else ""
        ax.set_title(f"{label}  (step {frame['step']})", fontsize=9, loc="left")
        ax.set_ylabel("y (m)")
    axes[-1, 0].set_xlabel("x (m)")
    fig.colorbar(coll, ax=axes[:, 0].tolist(), shrink=0.8,
                 label="broken bonds per particle" if color == "v_brk" else color)
    fig.savefig(out, dpi=130)
    plt.close(fig)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.analysis.snapshots",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("data", help="write_data file of the run (topology)")
    parser.add_argument("dump", help="custom dump of the run (log.lammps beside it gives dt)")
    parser.add_argument("out", help="PNG to write")
    parser.add_argument("--steps", type=int, nargs="*",
                        help="time steps to draw, the nearest frames (steps; default all)")
    parser.add_argument("--color", default="v_brk", help="dump column for the colour (default v_brk)")
    parser.add_argument("--level", type=float, default=0.0, help="water level to draw (m, default 0)")
    args = parser.parse_args(argv)
    render(args.data, args.dump, args.out, steps=args.steps, color=args.color, level=args.level)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
