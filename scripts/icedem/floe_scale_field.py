"""Irregular floe field for input_decks/floe_scale_2d, from one seed: a LAMMPS data file.

``python -m icedem.floe_scale_field OUT.data [--seed 1] [--Lx 3000] [--Ly 3000] ...``

The floes (type 1) are discs with radii uniform in [rmin, rmax] and thicknesses uniform in
[hmin, hmax], placed at uniformly random positions in a box periodic in x and relaxed apart
until no two overlap by more than 1e-3 of the smaller radius (random placement followed by
overlap removal: no lattice, so no preferred failure direction). Two rows of overlapping wall
discs (type 2, radius ``rwall``, thickness ``hmax``) close the field below and above. Every
random number comes from one numpy generator seeded with ``seed``, in Python, so the field is
the same whatever number of MPI ranks later reads it. The thickness goes to a ``Thickness``
section, read by ``read_data FILE fix ID NULL Thickness`` into ``d_thickness``.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

WALL_TYPE = 2


@dataclass
class FieldSpec:
    Lx: float = 3000.0        # field width, periodic (m)
    Ly: float = 3000.0        # field height between the walls (m)
    rmin: float = 35.0        # floe radii (m)
    rmax: float = 60.0
    hmin: float = 0.5         # floe thicknesses (m)
    hmax: float = 3.0
    concentration: float = 0.78   # floe area over field area
    rwall: float = 60.0       # wall disc radius (m); wall discs are spaced by rwall
    seed: int = 1


@dataclass
class Field:
    spec: FieldSpec
    xy: np.ndarray            # (n, 2) floes then walls
    radius: np.ndarray
    thickness: np.ndarray
    type: np.ndarray

    @property
    def floes(self):
        return self.type == 1


def _relax(xy, r, Lx, Ly, rng, tol=1e-3, max_iter=4000):
    """Push overlapping discs apart (each pair by half its overlap along the centre line, x
    periodic, y kept inside [r, Ly - r]) until the largest overlap is below tol * r_min."""
    rmax = r.max()
    for _ in range(max_iter):
        tree = cKDTree(np.column_stack([xy[:, 0] % Lx, xy[:, 1]]), boxsize=[Lx, 1e12])
        pairs = tree.query_pairs(2.0 * rmax, output_type="ndarray")
        i, j = pairs[:, 0], pairs[:, 1]
        d = xy[i] - xy[j]
        d[:, 0] -= Lx * np.round(d[:, 0] / Lx)
        dist = np.hypot(d[:, 0], d[:, 1])
        over = r[i] + r[j] - dist
        hit = over > 0.0
        rel = over[hit] / np.minimum(r[i], r[j])[hit]
        if not hit.any() or rel.max() < tol:
            return xy
        i, j, d, dist, over = i[hit], j[hit], d[hit], dist[hit], over[hit]
        dist = np.maximum(dist, 1e-9)
        # a touch more than half the overlap each, with a little noise so no pair locks
        push = (0.5 * over * 1.02 / dist)[:, None] * d * rng.uniform(0.9, 1.1, (len(i), 1))
        step = np.zeros_like(xy)
        np.add.at(step, i, push)
        np.add.at(step, j, -push)
        xy = xy + step
        xy[:, 0] %= Lx
        xy[:, 1] = np.clip(xy[:, 1], r, Ly - r)
    raise RuntimeError(f"floe_scale_field: could not remove the overlaps in {max_iter} sweeps; "
                       "lower the concentration")


def make_field(spec: FieldSpec) -> Field:
    """The field of ``spec``: floes by random placement and overlap removal, then the walls."""
    if not (0 < spec.rmin <= spec.rmax and 0 < spec.hmin <= spec.hmax):
        raise ValueError("floe_scale_field: need 0 < rmin <= rmax and 0 < hmin <= hmax")
    if not 0.0 < spec.concentration < 0.85:
        raise ValueError(f"floe_scale_field: concentration must be in (0, 0.85), got {spec.concentration}")
    if spec.Lx < 4 * spec.rmax or spec.Ly < 4 * spec.rmax:
        raise ValueError("floe_scale_field: the field must be at least 4 rmax wide and high")
    rng = np.random.default_rng(spec.seed)
    mean_area = np.pi * (spec.rmin ** 2 + spec.rmin * spec.rmax + spec.rmax ** 2) / 3.0
    n = int(round(spec.concentration * spec.Lx * spec.Ly / mean_area))
    r = rng.uniform(spec.rmin, spec.rmax, n)
    h = rng.uniform(spec.hmin, spec.hmax, n)
    xy = np.column_stack([rng.uniform(0, spec.Lx, n), rng.uniform(r, spec.Ly - r)])
    xy = _relax(xy, r, spec.Lx, spec.Ly, rng)
    nw = int(np.ceil(spec.Lx / spec.rwall))
    xw = (np.arange(nw) + 0.5) * spec.Lx / nw
    walls = np.vstack([np.column_stack([xw, np.full(nw, -spec.rwall)]),
                       np.column_stack([xw, np.full(nw, spec.Ly + spec.rwall)])])
    return Field(spec, np.vstack([xy, walls]), np.concatenate([r, np.full(2 * nw, spec.rwall)]),
                 np.concatenate([h, np.full(2 * nw, spec.hmax)]),
                 np.concatenate([np.ones(n, int), np.full(2 * nw, WALL_TYPE)]))


def write_data(field: Field, path) -> Path:
    """LAMMPS data file (atom_style sphere: id type diameter density x y z; density 1, the deck
    sets the masses) with a Thickness section for fix property/atom d_thickness."""
    s = field.spec
    path = Path(path)
    n = len(field.radius)
    lines = [f"IceDEM floe_scale_2d field: {asdict(s)}", "", f"{n} atoms", "2 atom types", "",
             f"0 {float(s.Lx)!r} xlo xhi", f"{float(-3 * s.rwall)!r} {float(s.Ly + 3 * s.rwall)!r} ylo yhi",
             "-0.5 0.5 zlo zhi", "", "Atoms # sphere", ""]
    lines += [f"{k + 1} {t} {float(2 * rad)!r} 1.0 {float(x)!r} {float(y)!r} 0.0"
              for k, (t, rad, (x, y)) in enumerate(zip(field.type, field.radius, field.xy))]
    lines += ["", "Thickness", ""] + [f"{k + 1} {float(h)!r}" for k, h in enumerate(field.thickness)]
    path.write_text("\n".join(lines) + "\n")
    return path


def concentration(field: Field) -> float:
    f = field.floes
    return float(np.sum(np.pi * field.radius[f] ** 2) / (field.spec.Lx * field.spec.Ly))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.floe_scale_field",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("out", help="data file to write")
    units = {"concentration": "-", "seed": "seed"}
    for key, val in asdict(FieldSpec()).items():
        parser.add_argument(f"--{key}", type=type(val), default=val, help=f"({units.get(key, 'm')}, default {val})")
    args = vars(parser.parse_args(argv))
    out = args.pop("out")
    try:
        field = make_field(FieldSpec(**args))
    except (ValueError, RuntimeError) as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    write_data(field, out)
    print(f"floe_scale_field: {int(field.floes.sum())} floes, concentration {concentration(field):.3f}, "
          f"{int((~field.floes).sum())} wall discs -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
