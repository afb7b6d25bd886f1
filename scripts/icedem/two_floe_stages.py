"""Failure stages of a two-floe run, from its broken bonds and the blocks its intact bonds form.

``python -m icedem.two_floe_stages RUN_DIR [--png OUT.png] [--json OUT.json]``; the run needs
dumps (``-var nframes N``: dump.lammpstrj and bonds.dump). Each frame gets one stage, the first
rule that holds, in this order (h the thickness, n the rows, N the particles):

* ``rubble``     more than 10 % of the particles lie in pieces smaller than one thickness
                 square h × h;
* ``ridging``    no rubble, but the ice within 2 h of the meeting point spans more than 2.5 h
                 vertically (a sail and keel of blocks);
* ``rafting``    a block of at least one thickness square of one floe has its centre beyond the
                 other floe's front and lies wholly above or below that floe's intact part;
* ``flexural cracking``  bonds have broken (cracks), none of the above;
* ``elastic``    no bond has broken.

The blocks are the connected components of the intact bonds (bonds.dump, every frame). Sizes
are areas, so the labels do not depend on the resolution: the deck's lattice (rows h/n apart,
spacing 2h/(√3 n), ``two_floe.lattice``) holds √3 n²/2 particles per h × h
(:func:`square_particles`).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from icedem import two_floe

STAGES = ["elastic", "flexural cracking", "rafting", "ridging", "rubble"]


def read_bond_frames(path) -> dict:
    """bonds.dump (dump local of batom1 batom2 btype): step -> (M, 2) atom IDs of intact bonds."""
    out = {}
    lines = Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        rows = [ln.split() for ln in lines[k + 9:k + 9 + n]]
        out[step] = np.array([[int(r[1]), int(r[2])] for r in rows], dtype=int).reshape(-1, 2)
        k += 9 + n
    return out


def blocks(natoms: int, ids: np.ndarray, bonds: np.ndarray) -> np.ndarray:
    """Block label of every particle (in the frame's id order) from the intact bonds."""
    index = {int(i): k for k, i in enumerate(ids)}
    a = np.array([index[i] for i in bonds[:, 0]], dtype=int) if len(bonds) else np.zeros(0, int)
    b = np.array([index[i] for i in bonds[:, 1]], dtype=int) if len(bonds) else np.zeros(0, int)
    graph = coo_matrix((np.ones(len(a)), (a, b)), shape=(natoms, natoms))
    return connected_components(graph, directed=False)[1]


def square_particles(n: int) -> float:
    """Particles of the n-row lattice in one thickness square h × h: h² over the area per
    particle, (h/n) × 2h/(√3 n)."""
    return np.sqrt(3.0) / 2.0 * n * n


def classify(frame: dict, labels: np.ndarray, h: float, n: int) -> str:
    xy, mol, brk = frame["xy"], frame["mol"], frame["v_brk"]
    sizes = np.bincount(labels)
    square = square_particles(n)
    small = sizes[labels] < square
    if small.mean() > 0.10:
        return "rubble"
    x_meet = 0.5 * (np.percentile(xy[mol == 1, 0], 99) + np.percentile(xy[mol == 2, 0], 1))
    near = np.abs(xy[:, 0] - x_meet) < 2.0 * h
    if near.any() and np.ptp(xy[near, 1]) > 2.5 * h:
        return "ridging"
    for m, other in ((1, 2), (2, 1)):
        intact = (mol == other) & (brk == 0)
        if intact.sum() < 2:
            continue
        front = xy[intact, 0].min() if other == 2 else xy[intact, 0].max()
        lo, hi = xy[intact, 1].min(), xy[intact, 1].max()
        for lab in np.unique(labels[mol == m]):
            sel = (labels == lab) & (mol == m)
            if sel.sum() < square:
                continue
            cx = xy[sel, 0].mean()
            beyond = cx > front if other == 2 else cx < front
            if beyond and (xy[sel, 1].min() > hi or xy[sel, 1].max() < lo):
                return "rafting"
    if brk.sum() > 0:
        return "flexural cracking"
    return "elastic"


def stages(workdir) -> list:
    """[(step, stage, largest block share, particles in small blocks share)] for every frame."""
    from icedem.analysis import snapshots

    wd = Path(workdir)
    summ = two_floe.read_summary(wd / "summary.txt")
    h, n = summ["h"], int(summ["nlayers"])
    bond_frames = read_bond_frames(wd / "bonds.dump")
    out = []
    for f in snapshots.load_frames(wd / "initial.data", wd / "dump.lammpstrj"):
        labels = blocks(len(f["ids"]), f["ids"], bond_frames[f["step"]])
        sizes = np.bincount(labels)
        out.append({"step": f["step"], "stage": classify(f, labels, h, n),
                    "largest_block": float(sizes.max() / len(labels)),
                    "small_blocks": float((sizes[labels] < square_particles(n)).mean()),
                    "nbroken_particles": int((f["v_brk"] > 0).sum())})
    return out


def plot(workdir, table, path):
    """A snapshot of the first frame of each stage that occurred."""
    from icedem.analysis import snapshots

    wd = Path(workdir)
    firsts, titles = [], []
    for name in STAGES:
        hit = [r for r in table if r["stage"] == name]
        if hit:
            firsts.append(hit[0]["step"])
            titles.append(name)
    summ = two_floe.read_summary(wd / "summary.txt")
    xc = summ["Lf"]
    half = max(6.0 * summ["h"], 0.3 * summ["Lf"])
    snapshots.render(wd / "initial.data", wd / "dump.lammpstrj", path, steps=firsts, titles=titles,
                     xwindow=[(xc - half, xc + half)] * len(firsts))
    return path


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.two_floe_stages",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("run", help="run directory with dump.lammpstrj and bonds.dump")
    parser.add_argument("--png", help="snapshot of each stage (PNG)")
    parser.add_argument("--json", help="stage of every frame (JSON)")
    args = parser.parse_args(argv)
    table = stages(args.run)
    for r in table:
        print(f"step {r['step']:>8}: {r['stage']:<18} largest block {r['largest_block']:.2f}, "
              f"in small blocks {r['small_blocks']:.3f}")
    if args.json:
        Path(args.json).write_text(json.dumps(table, indent=1) + "\n")
    if args.png:
        print(f"wrote {plot(args.run, table, args.png)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
