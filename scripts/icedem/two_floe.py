"""Two colliding floes in a 2D cross-section: deck driver, geometry and data-file builder.

The deck is ``input_decks/two_floe_2d/in.two_floe_2d``; it builds its own lattice. This module

* checks deck variables before anything runs (:func:`check_params`),
* runs the deck through the ``lammps`` Python module, serially or under ``mpirun``
  (:func:`run_deck`; ``python -m icedem.two_floe --help``),
* reads its outputs (:func:`read_record`, :func:`read_summary`),
* builds the same two-floe hexagonal lattice as a LAMMPS data file (:func:`write_data_file`),
* gives the lattice's bond modulus (:func:`bond_modulus`) and floating draft (:func:`draft`),
* and reads a floating-beam run (``-var load beam``) into the bending stiffness it measures
  (:func:`beam_stiffness`), for tests and the sweep.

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
    unknown = set(params) - set(DEFAULTS) - _TEXT
    if unknown:
        raise DeckError(f"two_floe_2d: unknown deck variable(s) {sorted(unknown)}; "
                        f"known: {sorted(DEFAULTS)}")
    p = dict(DEFAULTS)
    p.update(params)
    try:
        num = {k: float(v) for k, v in p.items() if k not in _TEXT}
    except (TypeError, ValueError) as exc:
        raise DeckError(f"two_floe_2d: every deck variable must be a number ({exc})") from None
    rules = [
        ("h", num["h"] > 0, "ice thickness h must be > 0 m"),
        ("nlayers", num["nlayers"] >= 2 and num["nlayers"] == int(num["nlayers"]),
         "nlayers must be an integer >= 2 (particles through the thickness)"),
        ("vpush", num["vpush"] > 0, "push speed vpush must be > 0 m/s"),
        ("dpush", num["dpush"] > 0, "push distance dpush must be > 0 (in thicknesses)"),
        ("Lell", num["Lell"] > 0, "Lell (floe length / flexural length) must be > 0"),
        ("tramp", num["tramp"] >= 0, "ramp time tramp must be >= 0 s"),
        ("xsec", 0 < num["xsec"] <= 1, "xsec must lie in (0, 1]"),
        ("core", 0 < num["core"] < 0.5, "core must lie in (0, 0.5) particle diameters"),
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
    if str(p["load"]) not in ("push", "beam"):
        raise DeckError(f"two_floe_2d: load must be push or beam, got {p['load']!r} (variable load)")
    for name, ok, message in rules:
        if not ok:
            raise DeckError(f"two_floe_2d: {message}, got {p[name]!r} (variable {name})")
    out = {k: (int(v) if k in _INTEGER else v) for k, v in num.items()}
    out.update({k: str(p[k]) for k in _TEXT if k in p})
    return out


_INTEGER = {"nlayers", "nout", "ndump", "nframes", "nthermo", "nclamp"}
_TEXT = {"prefix", "load"}


# ------------------------------------------------------------------------- geometry
def plate_stiffness(E: float, nu: float, h: float) -> float:
    """D = E h^3 / (12 (1 - nu^2)), the bending stiffness per metre of a plate (N m)."""
    return E * h ** 3 / (12.0 * (1.0 - nu * nu))


def flexural_length(D: float, rho_w: float, g: float) -> float:
    """ell = (D / (rho_w g))^(1/4), the flexural length of a floating plate (m)."""
    return (D / (rho_w * g)) ** 0.25


def lattice_modulus(k: float, x: float) -> float:
    """In-plane Young's modulus (per metre of depth) of a triangular lattice of beams with axial
    stiffness k and shear stiffness k x^2: 2 sqrt(3) k (1 + x^2)/(3 + x^2)."""
    return 2.0 * math.sqrt(3.0) * k * (1.0 + x * x) / (3.0 + x * x)


def bond_modulus(E: float, nu: float, xsec: float) -> float:
    """The bond modulus Eb that gives the lattice the plane-strain modulus E/(1 - nu^2), with a
    1 m deep section of height xsec times the bond length (axial stiffness k = Eb xsec)."""
    return E / (1.0 - nu * nu) / lattice_modulus(xsec, xsec)


def draft(h: float, rho_i: float, rho_w: float) -> float:
    """Floating draft h rho_i/rho_w: exact for particles that float as columns of their ice."""
    return h * rho_i / rho_w


def lattice(params: dict):
    """Particle positions, floe ids and bonds of the deck's two-floe hexagonal lattice.

    Rows j at y = level - draft + (j + 1/2) s, s = h/nlayers; even rows at x = (i + 1/4) a,
    odd rows at (i + 3/4) a, a = 2 s/sqrt(3); bonds join the six neighbours at distance a.
    Returns (xy [N,2], mol [N], diameter a, bonds [M,2] of 0-based indices).
    """
    from scipy.spatial import cKDTree

    p = check_params(params)
    n = int(p["nlayers"])
    s = p["h"] / n
    a = 2.0 * s / math.sqrt(3.0)
    ell = flexural_length(plate_stiffness(p["E"], p["nu"], p["h"]), p["rho_w"], p["g"])
    ncol = int(round(p["Lell"] * ell / a))
    y0 = p["level"] - draft(p["h"], p["rho_i"], p["rho_w"])
    floes = (1,) if p["load"] == "beam" else (1, 2)
    xs, ys, mol = [], [], []
    for floe in floes:
        x0 = 0.0 if floe == 1 else ncol * a + p["gap"] * a
        for j in range(n):
            for i in range(ncol):
                xs.append(x0 + (i + 0.25 + 0.5 * (j % 2)) * a)
                ys.append(y0 + (j + 0.5) * s)
                mol.append(floe)
    xy = np.column_stack([xs, ys])
    mol = np.asarray(mol)
    pairs = cKDTree(xy).query_pairs(r=1.05 * a, output_type="ndarray")
    pairs = pairs[mol[pairs[:, 0]] == mol[pairs[:, 1]]]
    return xy, mol, a, pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def write_data_file(path, params: dict) -> Path:
    """Write the two-floe lattice as a LAMMPS data file (atom_style bpm/sphere, 2D, with bonds).

    Its Atoms lines are ``id type mol diameter density x y z``, as write_data gives them.
    """
    p = check_params(params)
    xy, mol, d, bonds = lattice(p)
    # mass = rho_i a s, the lattice cell; the data file stores a 3D density with the same
    # mass, as LAMMPS does for a disc: rho_3d = m / (4/3 pi r^3)
    r = 0.5 * d
    rho3d = p["rho_i"] * d * p["h"] / p["nlayers"] / (4.0 / 3.0 * math.pi * r ** 3)
    pad = 0.5 * (xy[:, 0].max() - xy[:, 0].min())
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


def beam_deflection(D: float, P: float, L: float, rho_w: float, g: float) -> float:
    """Centre deflection of a free floating beam of length L under a central line load P
    (per metre), Hetenyi (1946, Beams on Elastic Foundation, ch. 4):
    w0 = P beta/(2 rho_w g) (cosh bL + cos bL + 2)/(sinh bL + sin bL), beta = (rho_w g/(4D))^(1/4);
    the infinite beam's P beta/(2 rho_w g) as L grows."""
    k = rho_w * g
    beta = (k / (4.0 * D)) ** 0.25
    bl = beta * L
    return P * beta / (2.0 * k) * (math.cosh(bl) + math.cos(bl) + 2.0) / (math.sinh(bl) + math.sin(bl))


def beam_stiffness(workdir, rho_w: float = 1025.0, g: float = 9.81) -> dict:
    """The bending stiffness per metre that a floating-beam run (``-var load beam``) measured:
    its static centre deflection (Aitken's extrapolation of the last three records of the
    damped settling, beam.dat) inverted through :func:`beam_deflection`."""
    wd = Path(workdir)
    summ = read_summary(wd / "summary.txt")
    w = np.loadtxt(wd / "beam.dat")[:, 1]
    w1, w2, w3 = w[-21], w[-11], w[-1]
    den = (w3 - w2) - (w2 - w1)
    w0 = w3 - (w3 - w2) ** 2 / den if den != 0 and abs(w3 - w2) < abs(w2 - w1) else w3
    P, L = summ["P"], summ["Lf"]
    D = brentq(lambda D: beam_deflection(D, P, L, rho_w, g) - w0, 1e-3 * summ["D_target"],
               1e3 * summ["D_target"], rtol=1e-12)
    return {"h": summ["h"], "nlayers": int(summ["nlayers"]), "P": P, "L": L, "w0": w0,
            "w0_last": w3, "D": D, "D_target": summ["D_target"], "D_ratio": D / summ["D_target"],
            "mass_per_length": summ["mass_per_length"], "ell": flexural_length(D, rho_w, g)}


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
    drf = sub.add_parser("draft", help="print the lattice's floating draft (m)")
    drf.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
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
        print(draft(p["h"], p["rho_i"], p["rho_w"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
