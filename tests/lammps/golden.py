"""Golden-value force tests: small fixed scenes per style and option set, with their forces,
torques, energies and virial stored in tests/lammps/golden/<case>.json.

In the spirit of LAMMPS's own force-style unit tests: each case builds 6-20 particles with
atom IDs in a fixed order (so every rank count numbers them alike), runs ``run 0`` and then a
few steps, and records

* after ``run 0``: per-atom force and torque, pair and bond energy, the six virial components;
* after ``steps``: the same, plus positions and velocities, and each fix's global outputs.

The values guard refactoring: a change of arithmetic order moves them by round-off only
(1e-12 relative, see test_golden.py); a change of physics moves them by far more, and must be
made on purpose, with the references regenerated in the same commit:

    scripts/python-ice tests/lammps/golden.py            # rewrite every reference
    scripts/python-ice tests/lammps/golden.py CASE ...   # rewrite the named ones
"""

import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from icedem import deck

HERE = Path(__file__).resolve().parent
GOLDEN_DIR = HERE / "golden"

RHO_ICE = 900.0


def _wiggle(k, a, b, c):
    """A deterministic, irregular number in [-1, 1] for particle k (no random generator, so the
    scene is the same on every rank count and every machine)."""
    return math.sin(a * k + b) * math.cos(c * k + 0.3 * b)


def _atoms(points, radius, dim, rho=RHO_ICE, mass=None, extra=None):
    """create_atoms lines for the given points, IDs 1..n in order, then their size and mass."""
    lines = []
    for k, p in enumerate(points, start=1):
        z = p[2] if dim == 3 else 0.0
        lines.append(f"create_atoms 1 single {p[0]!r} {p[1]!r} {z!r} units box")
    for k, p in enumerate(points, start=1):
        r = radius(k) if callable(radius) else radius
        if mass is not None:
            lines.append(f"set atom {k} diameter {2 * r!r} mass {mass(k, r)!r}")
        else:
            dens = "density/disc" if dim == 2 else "density"
            lines.append(f"set atom {k} diameter {2 * r!r} {dens} {rho!r}")
        if extra:
            lines.append(extra(k))
    return "\n".join(lines) + "\n"


def _velocities(n, dim, scale, spin=0.0):
    """Irregular velocities (and angular velocities) per atom ID."""
    lines = []
    for k in range(1, n + 1):
        vx, vy = scale * _wiggle(k, 1.7, 0.2, 2.3), scale * _wiggle(k, 2.9, 1.1, 0.7)
        vz = scale * _wiggle(k, 0.9, 2.5, 3.1) if dim == 3 else 0.0
        lines.append(f"set atom {k} vx {vx!r} vy {vy!r} vz {vz!r}")
        if spin:
            wz = spin * _wiggle(k, 3.3, 0.4, 1.9)
            wx = spin * _wiggle(k, 1.3, 2.2, 0.5) if dim == 3 else 0.0
            wy = spin * _wiggle(k, 2.1, 1.6, 2.7) if dim == 3 else 0.0
            lines.append(f"set atom {k} omega {wx!r} {wy!r} {wz!r}")
    return "\n".join(lines) + "\n"


def _grid(nx, ny, nz, spacing, jitter, dim):
    """nx*ny*nz points centred on the origin, spacing apart, each moved by up to 'jitter'."""
    pts = []
    k = 0
    for iz in range(nz if dim == 3 else 1):
        for iy in range(ny):
            for ix in range(nx):
                k += 1
                p = [(ix - 0.5 * (nx - 1)) * spacing + jitter * _wiggle(k, 1.1, 0.5, 2.9),
                     (iy - 0.5 * (ny - 1)) * spacing + jitter * _wiggle(k, 2.3, 1.7, 0.3),
                     ((iz - 0.5 * (nz - 1)) * spacing + jitter * _wiggle(k, 0.7, 2.9, 1.3)
                      if dim == 3 else 0.0)]
                pts.append(p)
    return pts


def _header(dim, atom_style="sphere", newton="off", box=3.0, create_extra=""):
    zbox = f"-{box} {box}" if dim == 3 else "-0.5 0.5"
    return f"""
units si
dimension {dim}
atom_style {atom_style}
atom_modify map array
boundary f f {'f' if dim == 3 else 'p'}
newton {newton}
comm_modify vel yes
region box block -{box} {box} -{box} {box} {zbox}
create_box 1 box {create_extra}
"""


def _integrator(dim, bonded=False):
    if bonded:
        text = "fix integrate all nve/bpm/sphere" + (" disc\n" if dim == 2 else "\n")
    else:
        text = "fix integrate all nve/sphere" + (" disc\n" if dim == 2 else "\n")
    if dim == 2:
        text += "fix plane all enforce2d\n"
    return text


# ---- the scenes --------------------------------------------------------------------------------

def contact_case(dim, pair_args, coeff, steps=40):
    """12 (3D) or 9 (2D) spheres of r = 0.25 m packed 0.45 m apart (10 % of d overlap, so the
    plastic cap is reached), moving irregularly at ~0.3 m/s and spinning, under gravity."""
    pts = _grid(3, 2, 2, 0.45, 0.02, 3) if dim == 3 else _grid(3, 3, 1, 0.45, 0.02, 2)
    text = _header(dim) + _atoms(pts, 0.25, dim) + _velocities(len(pts), dim, 0.3, spin=0.5)
    text += f"""
pair_style ice/contact {pair_args}
pair_coeff * * {coeff}
neighbor 0.1 bin
neigh_modify every 1 delay 0 check yes
{_integrator(dim)}
fix g all gravity 9.81 vector 0 {'0 -1' if dim == 3 else '-1 0'}
timestep 2e-4
"""
    return dict(deck=text, steps=steps, fixes=[])


def _bonded_header(dim, newton_bond="off"):
    return _header(dim, atom_style="bpm/sphere", newton=f"off {newton_bond}",
                   create_extra="bond/types 1 extra/bond/per/atom 16 extra/special/per/atom 60")


def _bond_lines(style_args, coeff, cutoff, pair="pair_style zero 1.0\npair_coeff * *\n"):
    return f"""
{pair}
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam {style_args}
bond_coeff 1 {coeff}
create_bonds many all all 1 0.1 {cutoff}
special_bonds lj 1 1 1 coul 1 1 1
"""


def beam_case(dim, style_args, coeff, steps=60, scale=0.05, spin=0.2, newton_bond="off",
              fixes=None):
    """A bonded block (3x2x2 in 3D, 4x3 in 2D) of r = 0.25 m spheres 0.5 m apart, bonded to
    nearest and diagonal neighbours, moving and spinning irregularly: every mode of the beam
    (axial, shear, bending, torsion) and its damping is loaded."""
    pts = _grid(3, 2, 2, 0.5, 0.01, 3) if dim == 3 else _grid(4, 3, 1, 0.5, 0.01, 2)
    text = _bonded_header(dim, newton_bond) + _atoms(pts, 0.25, dim)
    text += _bond_lines(style_args, coeff, 0.75)
    text += _velocities(len(pts), dim, scale, spin=spin)
    text += "neighbor 0.2 bin\n" + _integrator(dim, bonded=True) + "timestep 1e-5\n"
    return dict(deck=text, steps=steps, fixes=fixes or [])


def bonded_contact_case(steps=40):
    """A bonded 3x2x2 block hit by a loose row of 3 spheres: contacts between bonded particles
    are skipped (special_bonds lj 1 1 1 puts them in the list), the others are computed."""
    block = _grid(3, 2, 2, 0.5, 0.01, 3)
    loose = [[-0.5 + 0.5 * k, -0.25, 0.72 + 0.01 * k] for k in range(3)]
    text = _bonded_header(3) + _atoms(block, 0.25, 3) + "neighbor 0.3 bin\n"
    text += _bond_lines("break yes", "1e8 0.3 5e5 5e5 0.2", 0.75,
                        pair="pair_style ice/contact\npair_coeff * * 1e7 0.3 0.5 2e5 0.3\n")
    # the row comes after the bonds are made, so it stays loose (IDs 13-15)
    text += _atoms(loose, 0.25, 3).replace("set atom 1 ", "set atom 13 ").replace(
        "set atom 2 ", "set atom 14 ").replace("set atom 3 ", "set atom 15 ")
    text += _velocities(len(block) + len(loose), 3, 0.2, spin=0.3)
    text += "group loose id 13:15\nvelocity loose set NULL NULL -0.5\n"
    text += "neigh_modify every 1 delay 0 check yes\n"
    text += _integrator(3, bonded=True) + "timestep 1e-5\n"
    return dict(deck=text, steps=steps, fixes=[])


def floe_case(pair_args, k_ic, steps=200):
    """7 floes (r = 50 m, h = 0.5-2 m) in a hexagon with overlaps of 0.5-3 m, converging: some
    contacts stay intact, some reach K_Ic h^1.5 and fail during the run."""
    pts = [[0.0, 0.0, 0.0]] + [[98.0 * math.cos(k * math.pi / 3), 98.0 * math.sin(k * math.pi / 3), 0.0]
                                for k in range(6)]
    pts = [[p[0] + 0.5 * _wiggle(k, 1.3, 0.2, 2.2), p[1] + 0.5 * _wiggle(k, 0.7, 1.9, 1.1), 0.0]
           for k, p in enumerate(pts, start=1)]

    def thick(k):
        return 0.5 + 1.5 * (0.5 + 0.5 * _wiggle(k, 2.1, 0.9, 0.4))

    radius = 50.0
    text = _header(2, box=300.0).replace("create_box 1 box",
                                         "create_box 1 box\nfix th all property/atom d_thickness ghost yes")
    text += _atoms(pts, radius, 2, mass=lambda k, r: RHO_ICE * math.pi * r * r * thick(k),
                   extra=lambda k: f"set atom {k} d_thickness {thick(k)!r}")
    lines = []
    for k, p in enumerate(pts, start=1):
        lines.append(f"set atom {k} vx {-0.002 * p[0]!r} vy {-0.002 * p[1]!r} vz 0.0")
    text += "\n".join(lines) + "\n"
    text += f"""
pair_style ice/floe rho_w 1025 rho_i {RHO_ICE} g 9.81 {pair_args}
pair_coeff * * 1e8 0.3 0.5 {k_ic} 0.3
neighbor 2 bin
neigh_modify every 1 delay 0 check yes
fix integrate all nve/sphere disc
timestep 0.01
"""
    return dict(deck=text, steps=steps, fixes=[])


def water_case(dim, shape="", drag_args="", steps=200):
    """6 ice blocks at every immersion (airborne, at the surface, fully under), moving, spinning,
    under gravity, with buoyancy and drag (one-particle forces: no pair style)."""
    vert = 2 if dim == 3 else 1
    pts = []
    for k in range(6):
        p = [-2.5 + 1.0 * k, 0.3 * _wiggle(k + 1, 1.1, 0.3, 0.8), 0.0]
        p[vert] = -0.8 + 0.35 * k          # from fully under to fully above the level 0
        pts.append(p)
    if shape:
        def mass(k, r):
            return RHO_ICE * 0.5 * 1.0 if dim == 3 else RHO_ICE * 0.5
        atoms = _atoms(pts, 0.3, dim, mass=mass)
    else:
        atoms = _atoms(pts, 0.3, dim)
    text = _header(dim, box=4.0).replace("newton off", "newton on") + atoms
    text += _velocities(len(pts), dim, 0.4, spin=0.8)
    text += f"""
pair_style none
{_integrator(dim)}
fix g all gravity 9.81 vector 0 {'0 -1' if dim == 3 else '-1 0'}
fix float all ice/buoyancy 1000.0 0.0 {shape}
fix drag all ice/drag 1000.0 1.0 0.0 {drag_args} {shape}
timestep 1e-3
"""
    return dict(deck=text, steps=steps, fixes=["float", "drag"])


CASES = {
    "contact_3d_elastic": lambda: contact_case(3, "", "1e7 0.3 0.0 0.0 0.3"),
    "contact_3d_friction_plastic_rolling": lambda: contact_case(3, "rolling 0.05",
                                                                "1e7 0.3 0.5 2e5 0.3"),
    "contact_3d_friction_only": lambda: contact_case(3, "", "1e7 0.3 0.5 0.0 0.1"),
    "contact_2d_friction_plastic": lambda: contact_case(2, "", "1e7 0.3 0.5 2e5 0.3"),
    "contact_2d_thickness": lambda: contact_case(2, "thickness 1.0", "1e7 0.3 0.5 2e5 0.3"),
    "contact_bonded_block": bonded_contact_case,
    "floe_intact_and_failing": lambda: floe_case("", 1e6),
    "floe_ridging_heal": lambda: floe_case("ridging yes heal 0.5", 1e6),
    "beam_3d_euler_bernoulli": lambda: beam_case(3, "break no", "1e8 0.3 1e12 1e12 0.1"),
    "beam_3d_timoshenko_rect": lambda: beam_case(
        3, "break no timoshenko yes", "1e8 0.3 1e12 1e12 0.1 section rect 0.4 0.3"),
    "beam_3d_undamped_newton_bond_on": lambda: beam_case(
        3, "break no", "1e8 0.3 1e12 1e12 0.0", newton_bond="on"),
    # strengths chosen so that no bond breaks at run 0 and a few break during the steps
    "beam_3d_breaking": lambda: beam_case(3, "break yes", "1e8 0.3 1.4e5 1.4e5 0.1", scale=0.3,
                                          spin=1.0, steps=150, fixes=["breaks"]),
    "beam_2d": lambda: beam_case(2, "break yes", "1e8 0.3 8e4 8e4 0.1 section rect 1.0 0.5",
                                 scale=0.2, spin=0.5, steps=100, fixes=["breaks"]),
    "water_3d_spheres": lambda: water_case(3),
    "water_3d_all_drag_terms": lambda: water_case(
        3, drag_args="current 0.3 0.1 0 air 1.3 1.0 8 2 0 skin 0.005 rotational 0.1"),
    "water_2d_discs": lambda: water_case(2, drag_args="current 0.2 0 0 skin 0.005"),
    "water_3d_column": lambda: water_case(3, shape="shape column 0.5 900"),
}


def _measure(prefix, fixes):
    """Input that writes one block of results: forces and torques per atom, then a line of
    energies and virial, and the fixes' global values."""
    lines = [
        f"write_dump all custom {prefix}.atoms id x y z vx vy vz fx fy fz tqx tqy tqz "
        f"modify sort id format float %.17g",
        f'print "epair $(c_gold_epair:%.17g)" file {prefix}.globals screen no',
        f'print "ebond $(c_gold_ebond:%.17g)" append {prefix}.globals screen no',
    ]
    for k in range(1, 7):
        lines.append(f'print "virial{k} $(c_gold_virial[{k}]:%.17g)" append {prefix}.globals screen no')
    for fix in fixes:
        if fix == "breaks":
            lines.append(f'print "f_breaks $(f_breaks:%.17g)" append {prefix}.globals screen no')
        else:
            for k in range(1, 4):
                lines.append(f'print "f_{fix}[{k}] $(f_{fix}[{k}]:%.17g)" append {prefix}.globals '
                             f'screen no')
    return "\n".join(lines) + "\n"


def deck_text(case):
    """The full input of a case: scene, outputs after run 0 and after the steps."""
    spec = CASES[case]()
    text = spec["deck"]
    if "breaks" in spec["fixes"]:
        text += "fix breaks all ice/beam/breaks\n"
    text += ("compute gold_epair all pe pair\ncompute gold_ebond all pe bond\n"
             "compute gold_virial all pressure NULL virial\n"
             "thermo_style custom step pe c_gold_epair c_gold_ebond\nthermo_modify norm no\n")
    text += "run 0\n" + _measure("run0", spec["fixes"])
    text += f"run {spec['steps']}\n" + _measure("steps", spec["fixes"])
    return text


def _read_block(workdir, prefix):
    lines = (workdir / f"{prefix}.atoms").read_text().splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    rows = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    rows = rows[np.argsort(rows[:, 0])]
    block = {"id": rows[:, 0].astype(int).tolist(), "x": rows[:, 1:4].tolist(),
             "v": rows[:, 4:7].tolist(), "f": rows[:, 7:10].tolist(), "torque": rows[:, 10:13].tolist()}
    for line in (workdir / f"{prefix}.globals").read_text().splitlines():
        key, value = line.split()
        block[key] = float(value)
    return block


def run_case(case, nprocs=1, workdir=None):
    """Run a case through scripts/lmp-ice on nprocs ranks; returns {'run0': ..., 'steps': ...}."""
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(workdir) if workdir else Path(tmp)
        deck.run("golden", work, nprocs=nprocs, text=deck_text(case), timeout=300)
        return {"run0": _read_block(work, "run0"), "steps": _read_block(work, "steps")}


def reference(case):
    return json.loads((GOLDEN_DIR / f"{case}.json").read_text())


def _dumps(data):
    """JSON with one atom's row a line: readable in a diff, exact to the last bit (repr)."""
    def block(b):
        items = []
        for key, value in b.items():
            if isinstance(value, list) and value and isinstance(value[0], list):
                rows = ",\n    ".join(json.dumps(row) for row in value)
                items.append(f'  "{key}": [\n    {rows}]')
            else:
                items.append(f'  "{key}": {json.dumps(value)}')
        return "{\n" + ",\n".join(items) + "}"
    parts = [f'"{k}": {block(v) if isinstance(v, dict) else json.dumps(v)}' for k, v in data.items()]
    return "{" + ",\n".join(parts) + "}\n"


def write_reference(case):
    GOLDEN_DIR.mkdir(exist_ok=True)
    data = run_case(case, nprocs=1)
    data["steps_run"] = CASES[case]()["steps"]
    (GOLDEN_DIR / f"{case}.json").write_text(_dumps(data))
    return data


if __name__ == "__main__":
    names = sys.argv[1:] or list(CASES)
    for name in names:
        if name not in CASES:
            sys.exit(f"golden.py: unknown case '{name}' (known: {', '.join(CASES)})")
        write_reference(name)
        print(f"wrote {GOLDEN_DIR / name}.json")
