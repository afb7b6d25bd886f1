"""Helpers for the ice/buoyancy and ice/drag tests: independent closed forms and small scenes.

The closed forms here are written from the geometry (not copied from src_ice/core), so the tests
check the C++ against an independent statement of the same law.
"""

import math

import numpy as np
from scipy.optimize import brentq

G = 9.81
RHO_W = 1000.0


def cap_volume(r, h):
    """Spherical cap of height h: pi h^2 (3r - h)/3."""
    h = min(max(h, 0.0), 2 * r)
    return math.pi * h * h * (3 * r - h) / 3


def segment_area(r, h):
    """Circular segment of height h: r^2 acos((r-h)/r) - (r-h) sqrt(2rh - h^2)."""
    h = min(max(h, 0.0), 2 * r)
    return r * r * math.acos((r - h) / r) - (r - h) * math.sqrt(max(2 * r * h - h * h, 0.0))


def full(dim, r):
    return 4 / 3 * math.pi * r ** 3 if dim == 3 else math.pi * r * r


def submerged(dim, r, h):
    return cap_volume(r, h) if dim == 3 else segment_area(r, h)


def draft(dim, r, rho_i, rho_w=RHO_W):
    """Immersion depth where the displaced water weighs as much as the particle (root finding)."""
    target = rho_i / rho_w * full(dim, r)
    return brentq(lambda h: submerged(dim, r, h) - target, 0.0, 2 * r, xtol=1e-15, rtol=1e-15)


def box(dim, half=20.0, zlo=-20.0, zhi=20.0, periodic=True):
    """units si, atom_style sphere, a box with the vertical axis shrink-wrapped (m), so nothing is lost."""
    bc = "p p m" if periodic else "m m m"
    if dim == 2:
        return f"""
units si
dimension 2
atom_style sphere
atom_modify map array
boundary {"p m p" if periodic else "m m p"}
comm_modify vel yes
region box block -{half} {half} {zlo} {zhi} -0.5 0.5
create_box 2 box
pair_style none
"""
    return f"""
units si
dimension 3
atom_style sphere
atom_modify map array
boundary {bc}
comm_modify vel yes
region box block -{half} {half} -{half} {half} {zlo} {zhi}
create_box 2 box
pair_style none
"""


def add_particle(dim, atom_id, pos, radius, density, atom_type=1):
    """One particle (ids must be created in order); in 2D its mass is a disc's (density/disc)."""
    x, y, z = pos
    dens = f"density/disc {density}" if dim == 2 else f"density {density}"
    return f"""
create_atoms {atom_type} single {x} {y} {z} units box
set atom {atom_id} diameter {2 * radius} {dens}
"""


def integrator(dim):
    text = "fix nve all nve/sphere\n"
    if dim == 2:
        text += "fix e2d all enforce2d\n"
    return text


def vertical(dim):
    """Index of the vertical axis."""
    return 2 if dim == 3 else 1


def atoms(lmp, name):
    """Per-atom array of a serial instance, ordered by atom id."""
    ids = np.asarray(lmp.numpy.extract_atom("id")).copy()
    values = np.asarray(lmp.numpy.extract_atom(name)).copy()
    order = np.argsort(ids)
    return values[order]


# ---- column particles (shape column H rho_i): a prism of height H, footprint A = m/(rho_i H) ----

def column_mass(footprint, height, rho_i):
    """Mass of a column: rho_i A H (3D; in 2D A is the width, per unit depth)."""
    return rho_i * footprint * height


def column_draft(height, rho_i, rho_w=RHO_W):
    """A d rho_w = A H rho_i: the draft is H rho_i/rho_w."""
    return height * rho_i / rho_w


def add_column(dim, atom_id, pos, radius, footprint, height, rho_i, atom_type=1):
    """One particle (ids in order) whose mass is a column's; the radius only sets its inertia."""
    x, y, z = pos
    return f"""
create_atoms {atom_type} single {x} {y} {z} units box
set atom {atom_id} diameter {2 * radius} mass {column_mass(footprint, height, rho_i)!r}
"""


# ---- bad input shared by ice/buoyancy and ice/drag ----

# the shape keyword: one parser shared by both fixes; (keyword text, words the error must contain)
BAD_SHAPE_CASES = [
    ("shape", ["keyword shape needs a value", "'sphere' or 'column H rho_i'"]),
    ("shape cube", ["unknown shape 'cube'", "'sphere' or 'column H rho_i'"]),
    ("shape column", ["shape column needs 2 values (H rho_i)", "got 0"]),
    ("shape column 0.5", ["shape column needs 2 values (H rho_i)", "got 1"]),
    ("shape column 0 900", ["column height H", "must be > 0", "got 0"]),
    ("shape column -0.5 900", ["column height H", "must be > 0", "-0.5"]),
    ("shape column 0.5 -900", ["column ice density rho_i", "must be > 0", "-900"]),
    ("shape column 0.5 0", ["column ice density rho_i", "must be > 0"]),
    ("shape column thick 900", ["column height H", "number or v_name", "'thick'"]),
    ("shape column 1e400 900", ["column height H", "finite number within the range of a double", "'1e400'"]),
    ("shape column 0.5 v_nope\nfix nve all nve/sphere\nrun 0\n",
     ["variable nope", "column ice density rho_i", "does not exist"]),
    ("shape column v_hh 900\nfix nve all nve/sphere\nrun 0\n", ["column height H", "must be > 0", "variable hh"]),
    ("shape column v_inf 900\nfix nve all nve/sphere\nrun 0\n",
     ["column height H", "must be a finite number", "inf", "variable inf"]),
]

# equal-style variables that give what no parameter may take
BAD_VARIABLES = "variable hh equal -1\nvariable inf equal 1e308*10\nvariable nan equal 1e308*10*0\n"

# units other than si: the styles' parameters and defaults (g = 9.81) are SI
OTHER_UNITS = ["metal", "lj", "real", "cgs"]


def units_box(units, dim=3):
    """A one-sphere scene (atom_style sphere) in the given units."""
    return box(dim).replace("units si", f"units {units}") + add_particle(dim, 1, (0.0, 0.0, 0.0), 0.5, 900.0)


# ---- what both water fixes refuse at construction (their shared base) ----

def assert_refuses_atoms_without_radius(lmp, command, style):
    """The fix needs per-atom radius and mass: atom_style atomic is refused, naming both."""
    from conftest import lammps_error
    lmp.commands_string("""
units si
atom_style atomic
region box block -1 1 -1 1 -1 1
create_box 1 box
""")
    message = lammps_error(lmp, command)
    for word in [style, "radius", "atom_style sphere", "atomic"]:
        assert word in message


def assert_refuses_units(lmp, units, command, style):
    """Any units but si are refused, naming the units given."""
    from conftest import lammps_error
    lmp.commands_string(units_box(units))
    message = lammps_error(lmp, command)
    assert f"{style} requires 'units si'" in message and f"got 'units {units}'" in message
