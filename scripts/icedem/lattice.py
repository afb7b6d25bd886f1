"""Sheet builder: one layer of bonded bpm/sphere particles that behaves like an ice plate.

A sheet of thickness ``h`` is laid out as a single layer of particles in the plane z = 0 on a
square, hexagonal (triangular close-packed) or jittered hexagonal ("irregular") lattice of
spacing ``a``. Two properties of the plate are matched (docs/lattice.md):

* mass per area: every particle carries ρ_i·h times the area of its lattice cell, so the sheet
  weighs what the plate weighs;
* bending stiffness D = E·h³/(12(1−ν²)): the bonds get a rectangular section of height H = h and
  a width W chosen so that the lattice's plate stiffness equals D. A bond of length L at angle θ
  under a uniform curvature κ_xx stores ½·EI·L·(κ cos²θ)² of bending and ½·GJ·L·(κ sinθ cosθ)²
  of torsion energy, so

      D_lattice = (1/A) Σ_bonds L·(EI·cos⁴θ + GJ·sin²θ·cos²θ)

  over a cell of area A. Hexagonal: (2/(√3 a))·(9/8·EI + 3/8·GJ), isotropic. Square:
  D_xx = EI/a, with a twisting term GJ/a in place of D (anisotropic, see docs/lattice.md).
  Irregular: the orientation average (1/A) Σ L·(3/8·EI + 1/8·GJ), an affine (upper) estimate.

The result is a :class:`Sheet`; :meth:`Sheet.write_data` writes a LAMMPS data file for
``atom_style bpm/sphere`` and :meth:`Sheet.bond_coeff` gives the matching ``bond_coeff`` line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.optimize import brentq
from scipy.spatial import cKDTree

RHO_ICE = 917.0      # kg/m^3
RHO_WATER = 1025.0   # kg/m^3
G = 9.81             # m/s^2


def plate_stiffness(E: float, nu: float, h: float) -> float:
    """Flexural rigidity of a thin plate, D = E h^3 / (12 (1 - nu^2)) (Timoshenko & Woinowsky-Krieger)."""
    return E * h**3 / (12.0 * (1.0 - nu * nu))


def characteristic_length(D: float, rho_w: float = RHO_WATER, g: float = G) -> float:
    """Characteristic length of a plate on a water foundation, (D / (rho_w g))^(1/4) (Hertz 1884)."""
    return (D / (rho_w * g)) ** 0.25


def point_load_deflection(F: float, D: float, rho_w: float = RHO_WATER, g: float = G) -> float:
    """Deflection under a point load on an infinite floating plate, F / (8 sqrt(D rho_w g)) (Hertz 1884)."""
    return F / (8.0 * math.sqrt(D * rho_w * g))


def rect_torsion_constant(a: float, b: float) -> float:
    """J of a solid a x b rectangle (Roark table 10.7): a b^3 [1/3 - 0.21 (b/a)(1 - b^4/(12 a^4))], a >= b.

    The same formula as src_ice/core/beam.h rect_torsion_constant.
    """
    if a < b:
        a, b = b, a
    r = b / a
    return a * b**3 * (1.0 / 3.0 - 0.21 * r * (1.0 - r**4 / 12.0))


@dataclass
class Sheet:
    """A built sheet: positions, bonds, per-particle mass and radius, and the bond section."""

    kind: str
    spacing: float
    thickness: float
    E: float
    nu: float
    rho_ice: float
    positions: np.ndarray            # (N, 3)
    bonds: np.ndarray                # (M, 2), 0-based particle indices, i < j
    mass: np.ndarray                 # (N,)
    radius: np.ndarray               # (N,)
    cell_area: float                 # area per particle
    width: float = 0.0               # section W of every bond
    height: float = 0.0              # section H = thickness
    D_target: float = 0.0
    D_lattice: float = 0.0
    info: dict = field(default_factory=dict)

    @property
    def n(self) -> int:
        return len(self.positions)

    def bond_coeff(self, *, sigma_t: float, tau_s: float, zeta: float, btype: int = 1) -> str:
        """``bond_coeff`` line for bond_style ice/beam with this sheet's section: tensile and
        shear strength (Pa) and damping ratio are the caller's; the sheet gives E, nu, W, H."""
        return (f"bond_coeff {btype} {self.E:.10g} {self.nu:.10g} {sigma_t:.10g} {tau_s:.10g} {zeta:.10g} "
                f"section rect {self.width:.10g} {self.height:.10g}")

    def box(self, margin: float | None = None, zhalf: float | None = None):
        """(lo, hi) of a box around the sheet with a margin of ``margin`` (default 2 spacings)."""
        m = 2.0 * self.spacing if margin is None else margin
        zh = 5.0 * self.spacing if zhalf is None else zhalf
        lo = self.positions.min(axis=0) - m
        hi = self.positions.max(axis=0) + m
        lo[2], hi[2] = -zh, zh
        return lo, hi

    def write_data(self, path, margin: float | None = None, zhalf: float | None = None) -> Path:
        """Write a LAMMPS data file (atom_style bpm/sphere: id type mol diameter density x y z)."""
        path = Path(path)
        lo, hi = self.box(margin, zhalf)
        density = self.mass / (4.0 / 3.0 * math.pi * self.radius**3)    # bpm/sphere: mass = density * sphere volume
        lines = [f"LAMMPS data file: {self.kind} ice sheet, a = {self.spacing:g} m, h = {self.thickness:g} m "
                 f"(icedem.lattice)", "",
                 f"{self.n} atoms", "1 atom types", f"{len(self.bonds)} bonds", "1 bond types", "",
                 f"{lo[0]:.10g} {hi[0]:.10g} xlo xhi", f"{lo[1]:.10g} {hi[1]:.10g} ylo yhi",
                 f"{lo[2]:.10g} {hi[2]:.10g} zlo zhi", "", "Atoms # bpm/sphere", ""]
        for k, (p, r, rho) in enumerate(zip(self.positions, self.radius, density)):
            lines.append(f"{k + 1} 1 1 {2.0 * r:.12g} {rho:.12g} {p[0]:.12g} {p[1]:.12g} {p[2]:.12g}")
        lines += ["", "Bonds", ""]
        for k, (i, j) in enumerate(self.bonds):
            lines.append(f"{k + 1} 1 {i + 1} {j + 1}")
        path.write_text("\n".join(lines) + "\n")
        return path


def _square(nx: int, ny: int, a: float):
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    pos = np.stack([ix.ravel() * a, iy.ravel() * a, np.zeros(nx * ny)], axis=1)
    idx = (ix * ny + iy)
    bonds = [np.stack([idx[:-1, :].ravel(), idx[1:, :].ravel()], axis=1),
             np.stack([idx[:, :-1].ravel(), idx[:, 1:].ravel()], axis=1)]
    return pos, np.concatenate(bonds), a * a


def _hexagonal(nx: int, ny: int, a: float):
    """Rows of nx particles a apart, ny rows sqrt(3)/2 a apart, odd rows shifted by a/2; bonds
    join the six nearest neighbours (distance a; the next ones are sqrt(3) a away)."""
    dy = a * math.sqrt(3.0) / 2.0
    j, i = np.divmod(np.arange(nx * ny), nx)
    pos = np.stack([i * a + 0.5 * a * (j % 2), j * dy, np.zeros(nx * ny)], axis=1)
    bonds = cKDTree(pos[:, :2]).query_pairs(r=1.01 * a, output_type="ndarray")
    return pos, bonds[np.lexsort((bonds[:, 1], bonds[:, 0]))], a * dy


def _solve_width(D: float, E: float, nu: float, h: float, stiffness) -> float:
    """Width W > 0 of the section so that stiffness(EI, GJ) = D (monotone in W: one root)."""
    Gm = E / (2.0 * (1.0 + nu))

    def f(W):
        return stiffness(E * W * h**3 / 12.0, Gm * rect_torsion_constant(W, h)) - D

    hi = h
    while f(hi) < 0.0:
        hi *= 2.0
    return brentq(f, 1e-9 * h, hi, xtol=1e-15 * h, rtol=4 * np.finfo(float).eps)


def sheet(kind: str, nx: int, ny: int, spacing: float, thickness: float, E: float, nu: float,
          rho_ice: float = RHO_ICE, jitter: float | None = None, seed: int = 1) -> Sheet:
    """Build a sheet of nx x ny particles.

    kind: ``square``, ``hexagonal`` or ``irregular`` (hexagonal with every particle displaced by a
    uniform random vector of up to ``jitter``·spacing in x and y; ``jitter`` None means 0.2).
    The bonds are those of the hexagonal lattice before the jitter.
    """
    a, h = float(spacing), float(thickness)
    if kind == "square":
        pos, bonds, cell = _square(nx, ny, a)
    elif kind in ("hexagonal", "irregular"):
        pos, bonds, cell = _hexagonal(nx, ny, a)
        if kind == "irregular":
            jit = 0.2 if jitter is None else jitter
            if not 0.0 < jit < 0.4:
                raise ValueError(f"irregular sheet: jitter must lie in (0, 0.4) spacings, got {jit}")
            rng = np.random.default_rng(seed)
            pos[:, :2] += rng.uniform(-jit * a, jit * a, size=(len(pos), 2))
    else:
        raise ValueError(f"unknown lattice kind '{kind}' (square, hexagonal or irregular)")
    if kind != "irregular" and jitter:
        raise ValueError(f"{kind} sheet: jitter applies to irregular sheets only, got {jitter}")

    D = plate_stiffness(E, nu, h)
    d = pos[bonds[:, 1]] - pos[bonds[:, 0]]
    lengths = np.linalg.norm(d, axis=1)
    if kind == "square":
        def stiffness(EI, GJ):
            return EI / a
    elif kind == "hexagonal":
        def stiffness(EI, GJ):
            return (2.0 / (math.sqrt(3.0) * a)) * (9.0 / 8.0 * EI + 3.0 / 8.0 * GJ)
    else:
        # orientation average: an interior particle has 3 bonds (of the mean length) per cell
        total = 3.0 * lengths.mean() / cell

        def stiffness(EI, GJ):
            return total * (3.0 / 8.0 * EI + 1.0 / 8.0 * GJ)
    W = _solve_width(D, E, nu, h, stiffness)
    Gm = E / (2.0 * (1.0 + nu))
    D_lat = stiffness(E * W * h**3 / 12.0, Gm * rect_torsion_constant(W, h))

    # particle radius: half the shortest bond, so neighbours touch but never overlap
    r = 0.5 * lengths.min()
    mass = np.full(len(pos), rho_ice * h * cell)
    info = {"characteristic_length": characteristic_length(D), "bond_length_mean": float(lengths.mean())}
    if kind == "square":
        # twisting term of the orthotropic plate, D12 + 2 D66 = GJ/a, against D for an isotropic one
        info["twist_ratio"] = Gm * rect_torsion_constant(W, h) / a / D
    # in-plane stiffness of the bond network against the plate's E h: each beam resists stretch
    # with k_n = E W h / a and, its ends held at the lattice's rotation, a transverse offset with
    # k_s = 12 E I_w / a^3 (Euler-Bernoulli, in-plane I_w = h W^3/12), so k_s/k_n = (W/a)^2
    k_n = E * W * h / a
    k_s = k_n * (W / a) ** 2
    if kind == "square":
        # uniaxial along a lattice axis: only the bonds along it stretch
        info["membrane_ratio"] = k_n / (E * h)
        info["in_plane_poisson"] = 0.0
    else:
        # affine strain of the 3-orientation lattice: Lame lambda = sqrt(3)(k_n - k_s)/4,
        # mu = sqrt(3)(k_n + k_s)/4 (per width), so E_2D = 2 sqrt(3) k_n (k_n + k_s)/(3 k_n + k_s)
        info["membrane_ratio"] = 2.0 * math.sqrt(3.0) * k_n * (k_n + k_s) / (3.0 * k_n + k_s) / (E * h)
        info["in_plane_poisson"] = (k_n - k_s) / (3.0 * k_n + k_s)
    return Sheet(kind=kind, spacing=a, thickness=h, E=E, nu=nu, rho_ice=rho_ice, positions=pos,
                 bonds=bonds, mass=mass, radius=np.full(len(pos), r), cell_area=cell, width=W,
                 height=h, D_target=D, D_lattice=D_lat, info=info)


def main(argv=None) -> int:
    """Command line: python -m icedem.lattice KIND NX NY SPACING THICKNESS E NU OUT.data"""
    import argparse

    p = argparse.ArgumentParser(prog="python -m icedem.lattice",
                                description="Build a bonded ice sheet as a LAMMPS data file "
                                            "(atom_style bpm/sphere) and print its bond_coeff line "
                                            "for bond_style ice/beam (docs/lattice.md).")
    p.add_argument("kind", choices=["square", "hexagonal", "irregular"], help="lattice kind")
    p.add_argument("nx", type=int, help="particles along x (count)")
    p.add_argument("ny", type=int, help="rows of particles along y (count)")
    p.add_argument("spacing", type=float, help="lattice spacing (m)")
    p.add_argument("thickness", type=float, help="ice thickness h (m)")
    p.add_argument("E", type=float, help="Young's modulus of the ice (Pa)")
    p.add_argument("nu", type=float, help="Poisson ratio (-)")
    p.add_argument("out", help="data file to write (e.g. sheet.data)")
    p.add_argument("--sigma-t", type=float, required=True, help="tensile strength of the bonds (Pa)")
    p.add_argument("--tau-s", type=float, required=True, help="shear strength of the bonds (Pa)")
    p.add_argument("--zeta", type=float, required=True, help="damping ratio of the bonds (-)")
    p.add_argument("--rho-ice", type=float, default=RHO_ICE,
                   help=f"ice density (kg/m^3, default {RHO_ICE:g})")
    p.add_argument("--jitter", type=float, default=None,
                   help="irregular sheets: largest displacement (spacings, default 0.2)")
    p.add_argument("--seed", type=int, default=1, help="irregular sheets: random seed (seed, default 1)")
    args = p.parse_args(argv)
    try:
        s = sheet(args.kind, args.nx, args.ny, args.spacing, args.thickness, args.E, args.nu,
                  rho_ice=args.rho_ice, jitter=args.jitter, seed=args.seed)
    except ValueError as err:
        p.error(str(err))
    s.write_data(args.out)
    print(f"{s.n} particles, {len(s.bonds)} bonds -> {args.out}")
    print(s.bond_coeff(sigma_t=args.sigma_t, tau_s=args.tau_s, zeta=args.zeta))
    print(f"# D = {s.D_target:.6g} N m, lattice D = {s.D_lattice:.6g}, "
          f"characteristic length {s.info['characteristic_length']:.6g} m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
