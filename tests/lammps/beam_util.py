"""Deck fragments shared by the ice/beam tests: chains of bonded spheres and lattice sheets."""

import math

import numpy as np

# A chain of unit-spaced spheres of diameter 1 m (circle section R = 0.5 m by default).
E_CHAIN = 1.0e9
NU_CHAIN = 0.3
RHO_CHAIN = 900.0
R_CHAIN = 0.5
A_CHAIN = math.pi * R_CHAIN**2
I_CHAIN = math.pi * R_CHAIN**4 / 4.0
MASS_CHAIN = RHO_CHAIN * 4.0 / 3.0 * math.pi * R_CHAIN**3


def default_section(dim, r=R_CHAIN):
    """Area and second moment of ice/beam's default section: in 3D a circle of radius r, in 2D
    (a vertical section of unit depth) a rectangle 1 m deep and 2r high."""
    if dim == 3:
        return math.pi * r**2, math.pi * r**4 / 4.0
    return 1.0 * 2 * r, 1.0 * (2 * r) ** 3 / 12.0


def chain_deck(n=20, dim=3, style_args="break no", coeff="1e12 1e12 0.0", newton_bond="off",
               comm_vel=True, spacing=1.0, along="x"):
    """Input text that builds an n-sphere chain along x and bonds it with ice/beam.

    ``coeff`` is everything after ``bond_coeff 1 E nu`` (sigma_t tau_s zeta [section ...]).
    Bonds are made with special 1-2 weights 0 (create_bonds needs them) and then set to the
    project's 1 1 1 weights.
    """
    half = 6.0
    z = f"-{half} {half}" if dim == 3 else "-0.5 0.5"
    lines = [
        "units si",
        f"dimension {dim}",
        f"boundary f f {'f' if dim == 3 else 'p'}",
        "atom_style bpm/sphere",
        f"newton on {newton_bond}",
    ]
    if comm_vel:
        lines.append("comm_modify vel yes")
    lo, hi = -2.0, n * spacing + 2.0
    if along == "x":
        lines.append(f"region box block {lo} {hi} -{half} {half} {z}")
    else:
        lines.append(f"region box block -{half} {half} {lo} {hi} {z}")
    lines.append("create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4")
    for k in range(n):
        pos = (k * spacing, 0.0) if along == "x" else (0.0, k * spacing)
        lines.append(f"create_atoms 1 single {pos[0]} {pos[1]} 0")
    lines += [
        "set type 1 diameter 1.0",
        f"set type 1 density {RHO_CHAIN}",
        f"pair_style zero {1.5 * spacing}",
        "pair_coeff * *",
        "special_bonds lj 0 1 1 coul 0 1 1",
        f"bond_style ice/beam {style_args}",
        f"bond_coeff 1 {E_CHAIN} {NU_CHAIN} {coeff}",
        f"create_bonds many all all 1 {0.9 * spacing} {1.1 * spacing}",
        "special_bonds lj 1 1 1 coul 1 1 1",
        "fix integrate all nve/bpm/sphere" + (" disc" if dim == 2 else ""),
    ]
    if dim == 2:
        lines.append("fix plane all enforce2d")
    return "\n".join(lines) + "\n"


def sheet_deck(datafile, coeff_line, style_args="break yes", pair="zero", skin=0.3):
    """Input text that reads a lattice sheet data file and bonds it with ice/beam."""
    return "\n".join([
        "units si",
        "dimension 3",
        "boundary f f f",
        "atom_style bpm/sphere",
        "newton on off",
        "comm_modify vel yes",
        f"read_data {datafile}",
        f"neighbor {skin} bin",
        f"pair_style {pair} 1.5" if pair == "zero" else f"pair_style {pair}",
        "pair_coeff * *",
        "special_bonds lj 1 1 1 coul 1 1 1",
        f"bond_style ice/beam {style_args}",
        coeff_line,
        "fix integrate all nve/bpm/sphere",
    ]) + "\n"


def atoms_by_id(lmp, name="x"):
    """A per-atom array of the (serial) instance, ordered by atom ID."""
    n = lmp.get_natoms()
    values = np.array(lmp.numpy.extract_atom(name)[:n], dtype=float)
    ids = np.array(lmp.numpy.extract_atom("id")[:n])
    return values[np.argsort(ids)]


def read_dump_positions(path):
    """Positions from a text dump with columns 'id x y z', ordered by id (last snapshot)."""
    lines = open(path).read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    rows = np.array([[float(v) for v in line.split()] for line in lines[start + 1:] if line.strip()])
    return rows[np.argsort(rows[:, 0])]


def zero_crossings(t, y):
    """Times where y changes sign, by linear interpolation."""
    t, y = np.asarray(t), np.asarray(y)
    s = np.sign(y)
    k = np.nonzero(s[:-1] * s[1:] < 0)[0]
    return t[k] - y[k] * (t[k + 1] - t[k]) / (y[k + 1] - y[k])


def record(lmp, fix_id, every, names, path):
    """Record equal-style variables every N steps to a text file with fix print."""
    fields = " ".join(f"${{{n}}}" for n in names)
    lmp.command(f'fix {fix_id} all print {every} "{fields}" file {path} screen no')


def read_record(path):
    """The table written by record()."""
    return np.loadtxt(path, ndmin=2)
