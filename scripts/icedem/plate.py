"""A lattice sheet on a water foundation under a central point load, relaxed to rest: the
floating-plate check of docs/lattice.md (Hertz 1884; Hetényi 1946), shared by the tests and the
accuracy study.

The foundation is a command string: ``fix water all spring/self k z`` (the linearised buoyancy
of a floating slab, k = rho_w g x cell area) or gravity with ``fix ice/buoyancy``. The static
solution comes from dynamic relaxation: fix viscous at twice the foundation mode's critical rate,
for ``periods``/omega0 of simulated time, at ``dt_fraction`` of the lattice's critical step.
"""

from __future__ import annotations

import math

import numpy as np


def central_particle(sheet) -> int:
    """Index (0-based) of the particle nearest the sheet's centre."""
    centre = sheet.positions.mean(axis=0)
    return int(np.argmin(np.linalg.norm(sheet.positions - centre, axis=1)))


def spring_foundation(sheet, rho_w: float, g: float) -> tuple[str, float]:
    """The water foundation as springs rho_w g (cell area) per particle, and its stiffness."""
    k = rho_w * g * sheet.cell_area
    return f"fix water all spring/self {k!r} z", k


def relaxation(data, sheet, ic: int, force: float, omega0: float, periods: float,
               foundation: str, dt_fraction: float = 0.5) -> str:
    """Input text: read the sheet's data file, load particle ic (0-based) with ``force`` along
    -z and relax it to rest on ``foundation``."""
    m = float(sheet.mass[ic])
    return f"""
units si
dimension 3
boundary f f f
atom_style bpm/sphere
atom_modify map array
newton on off
comm_modify vel yes
read_data {data}
pair_style zero {2 * sheet.spacing!r}
pair_coeff * *
special_bonds lj 1 1 1 coul 1 1 1
bond_style ice/beam break no
{sheet.bond_coeff(sigma_t=1e12, tau_s=1e12, zeta=0.0)}
group load id {ic + 1}
fix integrate all nve/bpm/sphere
{foundation}
fix point load addforce 0 0 {-force!r}
fix relax all viscous {2 * m * omega0!r}
compute dtc all ice/timestep
run 0
timestep $({dt_fraction!r}*c_dtc)
run $(ceil({periods / omega0!r}/dt))
"""


def foundation_omega(sheet, k: float) -> float:
    """Heave frequency sqrt(k/m) of one particle on its foundation spring."""
    return math.sqrt(k / float(sheet.mass[0]))
