"""Two colliding floes in a 2D cross-section: deck driver, geometry and data-file builder.

The deck is ``input_decks/two_floe_2d/in.two_floe_2d``; it builds its own lattice. This module

* checks deck variables before anything runs (:func:`check_params`),
* runs the deck through the ``lammps`` Python module, serially or under ``mpirun``
  (:func:`run_deck`; ``python -m icedem.two_floe --help``),
* reads its outputs (:func:`read_record`, :func:`read_summary`),
* builds the same two-floe lattice as a LAMMPS data file (:func:`write_data_file`), and
* gives the exact floating draft of that lattice (:func:`equilibrium_draft`), for tests.

Everything is per metre of floe width (2D, unit depth).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
from scipy.optimize import brentq

from icedem import deck

DECK = deck.path("two_floe_2d")

#: Deck variables and their defaults: the deck's own (its 'variable NAME index VALUE' lines)
DEFAULTS = {k: v for k, v in deck.defaults(DECK).items() if k != "prefix"}


class DeckError(ValueError):
    """A deck variable is out of range; raised before any run starts."""


def check_params(params: dict) -> dict:
    """Merge ``params`` into the defaults and check them; raise DeckError naming the variable."""
    unknown = set(params) - set(DEFAULTS) - {"prefix"}
    if unknown:
        raise DeckError(f"two_floe_2d: unknown deck variable(s) {sorted(unknown)}; "
                        f"known: {sorted(DEFAULTS)}")
    p = dict(DEFAULTS)
    p.update(params)
    try:
        num = {k: float(v) for k, v in p.items() if k != "prefix"}
    except (TypeError, ValueError) as exc:
        raise DeckError(f"two_floe_2d: every deck variable must be a number ({exc})") from None
    rules = [
        ("h", num["h"] > 0, "ice thickness h must be > 0 m"),
        ("nlayers", num["nlayers"] >= 2 and num["nlayers"] == int(num["nlayers"]),
         "nlayers must be an integer >= 2 (particles through the thickness)"),
        ("vpush", num["vpush"] > 0, "push speed vpush must be > 0 m/s"),
        ("dpush", num["dpush"] > 0, "push distance dpush must be > 0 (in thicknesses)"),
        ("Lratio", num["Lratio"] >= 2, "Lratio (floe length / thickness) must be >= 2"),
        ("gap", num["gap"] >= 0, "gap must be >= 0 particle diameters"),
        ("E", num["E"] > 0, "Young's modulus E must be > 0 Pa"),
        ("sigma_t", num["sigma_t"] > 0, "tensile strength sigma_t must be > 0 Pa"),
        ("tau_s", num["tau_s"] > 0, "shear strength tau_s must be > 0 Pa"),
        ("sigma_p", num["sigma_p"] > 0, "plastic limit sigma_p must be > 0 Pa"),
        ("mu", num["mu"] >= 0, "friction mu must be >= 0"),
        ("rho_i", 0 < num["rho_i"] < num["rho_w"], "need 0 < rho_i < rho_w (ice must float)"),
        ("dtfactor", 0 < num["dtfactor"] <= 1, "dtfactor must be in (0, 1]"),
        ("nout", num["nout"] >= 1, "nout must be >= 1 step"),
        ("ndump", num["ndump"] >= 0, "ndump must be >= 0 steps"),
        ("nframes", num["nframes"] >= 0, "nframes must be >= 0"),
        ("nclamp", num["nclamp"] >= 0, "nclamp must be >= 0 columns"),
    ]
    for name, ok, message in rules:
        if not ok:
            raise DeckError(f"two_floe_2d: {message}, got {p[name]!r} (variable {name})")
    out = {k: (int(v) if k in _INTEGER else v) for k, v in num.items()}
    if "prefix" in p:
        out["prefix"] = str(p["prefix"])
    return out


_INTEGER = {"nlayers", "nout", "ndump", "nframes", "nthermo", "nclamp"}


# ------------------------------------------------------------------------- geometry
def segment_area(r: float, s: float) -> float:
    """Area of the part of a disc of radius r below a line at height s above its bottom."""
    s = min(max(s, 0.0), 2.0 * r)
    theta = 2.0 * math.acos((r - s) / r)
    return 0.5 * r * r * (theta - math.sin(theta))


def equilibrium_draft(h: float, nlayers: int, rho_i: float, rho_w: float) -> float:
    """Draft of a column of ``nlayers`` touching discs (diameter h/nlayers) floating freely.

    Archimedes on disc segments: sum_k A_seg(draft - k d) = nlayers pi r^2 rho_i/rho_w,
    solved by Brent's method (independent of the deck's own bisection on theta - sin theta).
    """
    d = h / nlayers
    r = 0.5 * d
    target = nlayers * math.pi * r * r * rho_i / rho_w
    return brentq(lambda draft: sum(segment_area(r, draft - k * d) for k in range(nlayers)) - target,
                  0.0, h, xtol=1e-15 * h, rtol=4 * np.finfo(float).eps)


def lattice(params: dict):
    """Particle positions, floe ids and bonds of the deck's two-floe lattice.

    Returns (xy [N,2], mol [N], diameter, bonds [M,2] of 0-based indices).
    """
    p = check_params(params)
    n = int(p["nlayers"])
    d = p["h"] / n
    ncol = int(round(p["Lratio"] * n))
    draft = equilibrium_draft(p["h"], n, p["rho_i"], p["rho_w"])
    xs, ys, mol = [], [], []
    for floe in (1, 2):
        x0 = 0.0 if floe == 1 else ncol * d + p["gap"] * d
        for i in range(ncol):
            for j in range(n):
                xs.append(x0 + (i + 0.5) * d)
                ys.append(p["level"] - draft + (j + 0.5) * d)
                mol.append(floe)
    xy = np.column_stack([xs, ys])
    mol = np.asarray(mol)
    bonds = []
    for floe in (0, 1):
        base = floe * ncol * n
        for i in range(ncol):
            for j in range(n):
                a = base + i * n + j
                if j + 1 < n:
                    bonds.append((a, a + 1))
                if i + 1 < ncol:
                    bonds.append((a, a + n))
    return xy, mol, d, np.asarray(bonds, dtype=int)


def write_data_file(path, params: dict) -> Path:
    """Write the two-floe lattice as a LAMMPS data file (atom_style bpm/sphere, 2D, with bonds).

    Its Atoms lines are ``id type mol diameter density x y z``, as write_data gives them.
    """
    p = check_params(params)
    xy, mol, d, bonds = lattice(p)
    # density/disc in the deck: mass = rho_i pi r^2; the data file stores a 3D density with
    # the same mass, as LAMMPS does for a disc: rho_3d = m / (4/3 pi r^3)
    r = 0.5 * d
    rho3d = p["rho_i"] * math.pi * r * r / (4.0 / 3.0 * math.pi * r ** 3)
    pad = 0.5 * p["Lratio"] * p["h"]
    lines = ["LAMMPS data file: two floes (icedem.two_floe.write_data_file)", "",
             f"{len(xy)} atoms", "2 atom types", f"{len(bonds)} bonds", "1 bond types", "",
             f"{xy[:, 0].min() - pad:.10g} {xy[:, 0].max() + pad:.10g} xlo xhi",
             f"{xy[:, 1].min() - 2 * p['h']:.10g} {xy[:, 1].max() + 2 * p['h']:.10g} ylo yhi",
             "-0.5 0.5 zlo zhi", "", "Atoms # bpm/sphere", ""]
    for k, ((x, y), m) in enumerate(zip(xy, mol), start=1):
        lines.append(f"{k} {m} {m} {d:.10g} {rho3d:.10g} {x:.10g} {y:.10g} 0")
    lines += ["", "Bonds", ""]
    for k, (a, b) in enumerate(bonds, start=1):
        lines.append(f"{k} 1 {a + 1} {b + 1}")
    path = Path(path)
    path.write_text("\n".join(lines) + "\n")
    return path


# ------------------------------------------------------------------------- outputs
def read_record(path) -> dict:
    """record.dat as a dict of numpy arrays keyed by its header names."""
    path = Path(path)
    header = None
    rows = []
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            header = line[1:].split()
            rows = []  # a second header (restarted fix print) starts a fresh table
            continue
        if line.strip():
            rows.append([float(v) for v in line.split()])
    if header is None or not rows:
        raise ValueError(f"{path}: no records (was the deck run to the push stage?)")
    data = np.asarray(rows)
    return {name: data[:, k] for k, name in enumerate(header)}


def read_summary(path) -> dict:
    """summary.txt as a dict (numbers as floats)."""
    out = {}
    for line in Path(path).read_text().splitlines()[1:]:
        key, _, value = line.partition(" ")
        try:
            out[key] = float(value)
        except ValueError:
            out[key] = value
    return out


# ------------------------------------------------------------------------- running
def run_deck(params: dict, workdir, nprocs: int = 1, deck_file: Path = DECK, timeout=None) -> Path:
    """Check the variables, then run the deck in ``workdir`` (created, icedem.deck.run); return
    workdir."""
    p = {k: v for k, v in check_params(params).items() if k != "prefix"}
    return deck.run(deck_file, workdir, p, nprocs, timeout=timeout).workdir


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m icedem.two_floe",
        description="Two-floe 2D deck: run it, or write its lattice as a LAMMPS data file.")
    sub = parser.add_subparsers(dest="cmd", required=True)
    run = sub.add_parser("run", help="check the variables, then run the deck in the current "
                                     "directory")
    run.add_argument("--deck", default=str(DECK), help="deck file (default input_decks/two_floe_2d)")
    run.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                     help="deck variable (repeatable), e.g. --var h=2.0")
    data = sub.add_parser("data", help="write the two-floe lattice as a data file")
    data.add_argument("path", help="data file to write (e.g. floes.data)")
    data.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                      help="deck variable (repeatable), e.g. --var h=2.0")
    draft = sub.add_parser("draft", help="print the lattice's equilibrium draft (m)")
    draft.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                       help="deck variable (repeatable), e.g. --var h=2.0")
    args = parser.parse_args(argv)
    variables = {}
    for item in args.var:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--var wants NAME=VALUE, got {item!r}")
        variables[key] = value
    try:
        p = check_params(variables)
    except DeckError as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    if args.cmd == "run":
        run_deck(variables, Path.cwd(), deck_file=Path(args.deck))
    elif args.cmd == "data":
        print(write_data_file(args.path, p))
    else:
        print(equilibrium_draft(float(p["h"]), int(float(p["nlayers"])), float(p["rho_i"]),
                                float(p["rho_w"])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
