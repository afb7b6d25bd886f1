"""A floating bonded sheet under a central point load inside LIGGGHTS (the floating-plate check
of docs/lattice.md; Hertz 1884, Hetényi 1946): the same data file and deck through LAMMPS.

A hexagonal lattice (icedem.lattice; spacing a = 1 m, h = 0.5 m) bonded with ice/beam floats with
fix gravity and fix ice/buoyancy; a point load F on the central particle; fix viscous relaxes it to
rest (icedem.plate's recipe). Sphere caps give each particle the heave stiffness
k_p = rho_w g pi (2 r d - d^2) at its floating draft d, so the foundation modulus is k = k_p / A_cell
and thin-plate theory predicts the central deflection w0 = F / (8 sqrt(D k)), D chosen for a
characteristic length l = (D/k)^(1/4) = 2 m over a sheet of side 10 l. Discreteness and the free
edges at 5 l change w0 by a few per cent (docs/lattice.md; LAMMPS's tests/lammps/test_beam_plate.py
allows 5 %, as here).
"""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from icedem import deck, lattice
from .liggghts_util import read_dump, relative_difference, run

RHO_W, G = lattice.RHO_WATER, lattice.G


def liggghts_data(lammps_data, path):
    """The bpm/sphere data file (Atoms: id type mol diameter density x y z) rewritten for
    LIGGGHTS's atom_style hybrid sphere molecular (id type x y z diameter density mol)."""
    text = lammps_data.read_text()
    head, rest = text.split("Atoms # bpm/sphere")
    atoms, bonds = rest.split("Bonds")
    rows = []
    for line in atoms.strip().splitlines():
        i, t, mol, dia, rho, x, y, z = line.split()
        rows.append(f"{i} {t} {x} {y} {z} {dia} {rho} {mol}")
    path.write_text(head + "Atoms\n\n" + "\n".join(rows) + "\n\nBonds" + bonds)


def sheet_deck(engine, data, s, ic, F, omega0, periods):
    m = float(s.mass[ic])
    if engine == "lammps":
        style = "atom_style bpm/sphere\natom_modify map array sort 0 0.0\ncomm_modify vel yes"
        integrate = "fix integrate all nve/bpm/sphere"
        fmt = "dump_modify d sort id format float %.15g"
    else:
        # LIGGGHTS sizes the ghost shell by the neighbour cutoff alone: 1.5 bond lengths
        style = ("atom_style hybrid sphere molecular\natom_modify map array sort 0 0.0\n"
                 "communicate single vel yes cutoff 1.5")
        integrate = "fix integrate all nve/sphere\nfix orient all ice/orient"
        fmt = 'dump_modify d sort id format "%d %.15g %.15g %.15g %.15g %.15g %.15g"'
    return f"""units si
dimension 3
boundary f f f
newton on off
processors * 1 1
{style}
read_data {data}
neighbor 0.3 bin
special_bonds lj 1 1 1 coul 1 1 1
bond_style ice/beam break no simd no
{s.bond_coeff(sigma_t=1e12, tau_s=1e12, zeta=0.0)}
group load id {ic + 1}
{integrate}
fix weight all gravity {G} vector 0 0 -1
fix float all ice/buoyancy {RHO_W} 0.0 g {G}
fix point load addforce 0 0 {-F!r}
fix relax all viscous {2 * m * omega0!r}
compute dtc all ice/timestep
thermo_style custom step c_dtc
thermo_modify format float %.15g
run 0
variable dt equal 0.5*c_dtc
timestep ${{dt}}
variable steps equal ceil({periods / omega0!r}/dt)
dump d all custom ${{steps}} sheet.dump id x y z vx vy vz
{fmt}
run ${{steps}}
"""


def test_floating_sheet_point_load_matches_plate_theory_and_lammps(tmp_path):
    a, h, nu, ell = 1.0, 0.5, 0.3, 2.0
    r = a / 2
    cell = a * a * math.sqrt(3) / 2
    m = lattice.RHO_ICE * h * cell
    d = brentq(lambda x: RHO_W * math.pi * x * x * (3 * r - x) / 3 - m, 1e-9, 2 * r)
    k_p = RHO_W * G * math.pi * (2 * r * d - d * d)
    k = k_p / cell
    D = ell**4 * k
    E = D * 12 * (1 - nu**2) / h**3
    n = int(math.ceil(10 * ell / a)) + 1
    s = lattice.sheet("hexagonal", n, int(math.ceil(n * 2 / math.sqrt(3))), a, h, E, nu)
    assert s.D_target == pytest.approx(D) and s.radius[0] == pytest.approx(r)
    s.write_data(tmp_path / "sheet.data")
    liggghts_data(tmp_path / "sheet.data", tmp_path / "sheet.liggghts.data")
    omega0 = math.sqrt(k_p / m)
    centre = s.positions.mean(axis=0)
    ic = int(np.argmin(np.linalg.norm(s.positions - centre, axis=1)))
    F = 500.0
    ours = run(None, tmp_path / "liggghts", nprocs=2,
               text=sheet_deck("liggghts", tmp_path / "sheet.liggghts.data", s, ic, F, omega0, 14.0))
    deck.run("sheet", tmp_path / "lammps", text=sheet_deck("lammps", tmp_path / "sheet.data", s, ic, F, omega0, 14.0))
    a_dump, b_dump = read_dump(ours.workdir / "sheet.dump"), read_dump(tmp_path / "lammps" / "sheet.dump")
    last = max(a_dump)
    assert last > 500 and set(a_dump) == set(b_dump)
    z = a_dump[last]["z"]
    z_float = r - d
    far = np.linalg.norm(s.positions[:, :2] - s.positions[ic, :2], axis=1) > 4.5 * ell
    assert np.median(z[far]) == pytest.approx(z_float, abs=1e-3 * r)
    w0 = F / (8 * math.sqrt(D * k))
    diff = relative_difference(a_dump, b_dump, ["x", "y", "z", "vx", "vy", "vz"])
    print(f"floating sheet in LIGGGHTS (2 ranks): w0/theory = {(z_float - z[ic]) / w0:.5f}; "
          f"against LAMMPS (1 rank): largest relative difference {diff:.1e}")
    assert z_float - z[ic] == pytest.approx(w0, rel=0.05)
    assert diff < 1e-9
