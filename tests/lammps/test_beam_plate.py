"""A lattice sheet behaves like the floating ice plate it stands for (docs/lattice.md), and the
lattice builder (icedem.lattice) matches mass per area and bending stiffness."""

import math

import numpy as np
import pytest
from scipy.special import kei

from beam_util import atoms_by_id
from icedem import lattice, plate

RHO_W, G = lattice.RHO_WATER, lattice.G


# ---- the builder --------------------------------------------------------------------------

@pytest.mark.parametrize("kind", ["square", "hexagonal", "irregular"])
def test_builder_matches_mass_per_area_and_D(kind, tmp_path):
    """Every particle carries rho_i h (cell area), the section makes D_lattice = D to 1e-9, and
    the data file holds what the sheet says (LAMMPS reads it back: bpm/sphere mass = density x
    sphere volume)."""
    s = lattice.sheet(kind, 8, 9, 2.0, 0.8, 5e9, 0.33, jitter=0.25 if kind == "irregular" else None)
    cell = {"square": 4.0, "hexagonal": 4.0 * math.sqrt(3) / 2, "irregular": 4.0 * math.sqrt(3) / 2}[kind]
    assert s.cell_area == pytest.approx(cell)
    assert np.allclose(s.mass, lattice.RHO_ICE * 0.8 * cell)
    assert s.D_lattice == pytest.approx(lattice.plate_stiffness(5e9, 0.33, 0.8), rel=1e-9)
    assert s.height == 0.8 and s.width > 0
    bonds_per_atom = 2 * len(s.bonds) / s.n
    assert bonds_per_atom == pytest.approx(4 if kind == "square" else 6, rel=0.25)    # edges have fewer
    lengths = np.linalg.norm(s.positions[s.bonds[:, 0]] - s.positions[s.bonds[:, 1]], axis=1)
    assert 2 * s.radius.max() <= lengths.min() + 1e-12                               # no overlaps
    s.write_data(tmp_path / "s.data")
    from icedem import env
    lmp = env.lammps(quiet=True)
    try:
        lmp.commands_string(f"units si\natom_style bpm/sphere\nread_data {tmp_path / 's.data'}\n")
        assert lmp.get_natoms() == s.n
        assert np.allclose(atoms_by_id(lmp, "rmass"), s.mass, rtol=1e-10)
        assert lmp.extract_global("nbonds") == len(s.bonds)
    finally:
        lmp.close()


def test_builder_square_states_its_twist_error():
    """The square lattice has no Poisson coupling: its twisting term (D12 + 2 D66)/D = GJ/(a D)
    differs from 1, and the builder says by how much (docs/lattice.md)."""
    s = lattice.sheet("square", 4, 4, 1.0, 1.0, 1e9, 0.3)
    assert "twist_ratio" in s.info and s.info["twist_ratio"] != pytest.approx(1.0, abs=0.05)


def test_builder_rejects_unknown_kind():
    with pytest.raises(ValueError, match="unknown lattice kind"):
        lattice.sheet("kagome", 4, 4, 1.0, 1.0, 1e9, 0.3)


# ---- the floating plate ------------------------------------------------------------------

def relaxed_plate(lmp, data, s, ic, F, omega0, periods, foundation):
    """Load the sheet's data file, put the point load F on particle ic, and relax it to rest on
    the given water foundation (icedem.plate: fix viscous at twice the foundation mode's
    critical rate for `periods`/omega0 of simulated time, at half the lattice's critical step)."""
    lmp.commands_string(plate.relaxation(data, s, ic, F, omega0, periods, foundation))
    return lmp


def test_floating_plate_point_load(make_lmp, tmp_path):
    """A hexagonal sheet (spacing a = 1 m, h = 1 m, E chosen for a characteristic length
    l = (D/(rho_w g))^(1/4) = 3 m; side 31 m > 10 l) on a water foundation, under a central point
    load F: the central deflection is F/(8 sqrt(D rho_w g)) within 5 %, and the deflection at
    r = l, 2l, 3l follows the thin-plate solution w(r)/w0 = -kei(r/l)/(pi/4) (Hertz 1884;
    Wyman 1950) within 0.02 of w0.

    Water foundation: a vertical spring rho_w g (cell area) per particle (fix spring/self ... z),
    the linearised buoyancy of a floating slab. fix ice/buoyancy acts on sphere caps, whose
    waterplane is not the lattice cell, so it gives a different foundation modulus: that case is
    test_floating_plate_on_ice_buoyancy below. Static solution by dynamic relaxation: fix viscous at twice the foundation
    mode's critical rate, 12/omega_0 of simulated time (residual < 1e-4 of w0).
    Discreteness: the continuum solution's wavenumbers beyond the lattice's Brillouin zone carry
    2/(pi (q_max l)^2) ~ 0.5 % of w0; free edges at 5 l change w0 by ~e^(-5/sqrt 2) ~ 3 %.
    """
    a, h, nu, ell = 1.0, 1.0, 0.3, 3.0
    E = ell**4 * 12 * (1 - nu**2) * RHO_W * G / h**3
    n = int(math.ceil(10 * ell / a)) + 1
    s = lattice.sheet("hexagonal", n, int(math.ceil(n * 2 / math.sqrt(3))), a, h, E, nu)
    assert lattice.characteristic_length(s.D_target) == pytest.approx(ell)
    s.write_data(tmp_path / "sheet.data")
    k_found = RHO_W * G * s.cell_area
    m = s.mass[0]
    omega0 = math.sqrt(k_found / m)
    centre = s.positions.mean(axis=0)
    ic = int(np.argmin(np.linalg.norm(s.positions - centre, axis=1)))
    F = 1.0e3
    lmp = relaxed_plate(make_lmp(), tmp_path / "sheet.data", s, ic, F, omega0, 12.0,
                        f"fix water all spring/self {k_found} z")
    x = atoms_by_id(lmp)
    w0 = lattice.point_load_deflection(F, s.D_target)
    print(f"floating plate (springs): w0/theory = {-x[ic, 2] / w0:.5f}")
    assert -x[ic, 2] == pytest.approx(w0, rel=0.05)
    r = np.linalg.norm(s.positions[:, :2] - s.positions[ic, :2], axis=1) / ell
    for rr in (1.0, 2.0, 3.0):
        ring = np.abs(r - rr) < 0.3
        measured = np.mean(-x[ring, 2]) / w0
        theory = np.mean(-kei(r[ring]) / (math.pi / 4))
        print(f"  r = {rr} l: w/w0 = {measured:.4f}, kei: {theory:.4f}")
        assert measured == pytest.approx(theory, abs=0.02), (rr, measured, theory)


def test_floating_plate_on_ice_buoyancy(make_lmp, tmp_path):
    """The same plate floating with fix ice/buoyancy and fix gravity (h = 0.5 m so the spheres
    float). Sphere caps give each particle the heave stiffness k_p = rho_w g pi (2 r d - d^2) at
    the floating draft d (its waterplane area), i.e. a foundation modulus k = k_p / A_cell; the
    plate theory then predicts w0 = F/(8 sqrt(D k)) over l = (D/k)^(1/4) = 3 m. Checked within 5 %
    (the cap stiffness varies by ~0.2 % over the deflection; discreteness and edges as above)."""
    from scipy.optimize import brentq

    a, h, nu, ell = 1.0, 0.5, 0.3, 3.0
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
    assert s.D_target == pytest.approx(D) and s.radius[0] == pytest.approx(r) and s.mass[0] == pytest.approx(m)
    s.write_data(tmp_path / "sheet.data")
    omega0 = math.sqrt(k_p / m)
    centre = s.positions.mean(axis=0)
    ic = int(np.argmin(np.linalg.norm(s.positions - centre, axis=1)))
    F = 500.0
    lmp = relaxed_plate(make_lmp(), tmp_path / "sheet.data", s, ic, F, omega0, 14.0,
                        f"fix weight all gravity {G} vector 0 0 -1\nfix float all ice/buoyancy {RHO_W} 0.0 g {G}")
    x = atoms_by_id(lmp)
    z_float = r - d                      # unloaded centre height at the floating draft
    far = np.linalg.norm(s.positions[:, :2] - s.positions[ic, :2], axis=1) > 4.5 * ell
    assert np.median(x[far, 2]) == pytest.approx(z_float, abs=1e-3 * r)
    w0 = F / (8 * math.sqrt(D * k))
    print(f"floating plate (ice/buoyancy): w0/theory = {(z_float - x[ic, 2]) / w0:.5f}")
    assert z_float - x[ic, 2] == pytest.approx(w0, rel=0.05)


def test_sheet_in_plane_stiffness_and_poisson_ratio(make_lmp, tmp_path):
    """A hexagonal sheet (15 x 17 particles) pulled apart in its plane by equal and opposite
    edge forces (uniaxial stress of 1e-5 E), relaxed to rest: the interior's strains give the
    in-plane modulus E_2D and Poisson ratio the builder states (docs/lattice.md). Its beams
    resist a transverse offset as well as stretch (k_s/k_n = (W/a)^2 = 0.44 here), which lifts
    E_2D to 0.96 E h from the 0.77 of axial springs alone and lowers the Poisson ratio from 1/3
    to 0.16. Checked within 2 % on E_2D; within 0.02 on the Poisson ratio, which the free
    edges and the point loads of the edge particles lower by 0.009 at this size (0.005 at
    25 x 29)."""
    a, h, E, nu = 1.0, 0.5, 1.0e9, 0.3
    s = lattice.sheet("hexagonal", 15, 17, a, h, E, nu)
    s.write_data(tmp_path / "sheet.data")
    x0 = s.positions
    left = np.nonzero(x0[:, 0] < x0[:, 0].min() + 0.6 * a)[0]
    right = np.nonzero(x0[:, 0] > x0[:, 0].max() - 0.6 * a)[0]
    width_y = 17 * a * math.sqrt(3) / 2
    pull = 1e-5 * E * h * width_y
    m = float(s.mass[0])
    omega = math.sqrt(E * s.width * h / a / m)
    lmp = make_lmp()
    lmp.commands_string(f"""
units si
boundary f f f
atom_style bpm/sphere
atom_modify map array
newton on off
comm_modify vel yes
read_data {tmp_path / "sheet.data"}
pair_style zero {2 * a}
pair_coeff * *
special_bonds lj 1 1 1 coul 1 1 1
bond_style ice/beam break no
{s.bond_coeff(sigma_t=1e12, tau_s=1e12, zeta=0.5)}
group left id {' '.join(str(i + 1) for i in left)}
group right id {' '.join(str(i + 1) for i in right)}
fix integrate all nve/bpm/sphere
fix pull_left left addforce {-pull / len(left)!r} 0 0
fix pull_right right addforce {pull / len(right)!r} 0 0
fix relax all viscous {0.3 * m * omega!r}
compute dtc all ice/timestep
run 0
timestep $(0.5*c_dtc)
run $(ceil({6000 / omega!r}/dt))
""")
    u = atoms_by_id(lmp) - x0
    span = x0.max(axis=0) - x0.min(axis=0)
    inner = np.all(np.abs(x0[:, :2] - x0[:, :2].mean(axis=0)) < 0.25 * span[:2], axis=1)
    strain_x = np.polyfit(x0[inner, 0], u[inner, 0], 1)[0]
    strain_y = np.polyfit(x0[inner, 1], u[inner, 1], 1)[0]
    print(f"in-plane: E_2D/(E h) = {pull / width_y / strain_x / (E * h):.4f} (builder {s.info['membrane_ratio']:.4f}), "
          f"Poisson {-strain_y / strain_x:.4f} (builder {s.info['in_plane_poisson']:.4f})")
    assert pull / width_y / strain_x == pytest.approx(s.info["membrane_ratio"] * E * h, rel=0.02)
    assert -strain_y / strain_x == pytest.approx(s.info["in_plane_poisson"], abs=0.02)


@pytest.mark.parametrize("nx,ny", [(10, 9), (7, 12)])
def test_hexagonal_bonds_are_the_six_nearest_neighbours(nx, ny):
    """Bond count of the hexagonal lattice: (nx-1) per row and 2nx-1 between two rows; every
    bond one spacing long."""
    s = lattice.sheet("hexagonal", nx, ny, 1.5, 0.5, 1e9, 0.3)
    assert len(s.bonds) == (nx - 1) * ny + (2 * nx - 1) * (ny - 1)
    lengths = np.linalg.norm(s.positions[s.bonds[:, 1]] - s.positions[s.bonds[:, 0]], axis=1)
    np.testing.assert_allclose(lengths, 1.5, rtol=1e-12)
    assert np.all(s.bonds[:, 0] < s.bonds[:, 1]) and len({tuple(b) for b in s.bonds}) == len(s.bonds)


def test_lattice_cli_needs_the_bond_strengths(tmp_path, capsys):
    with pytest.raises(SystemExit):
        lattice.main(["hexagonal", "4", "4", "1.0", "0.5", "9e9", "0.3", str(tmp_path / "s.data")])
    assert "--sigma-t" in capsys.readouterr().err
    assert lattice.main(["hexagonal", "4", "4", "1.0", "0.5", "9e9", "0.3", str(tmp_path / "s.data"),
                         "--sigma-t", "0.5e6", "--tau-s", "0.7e6", "--zeta", "0.1"]) == 0
    line = [l for l in capsys.readouterr().out.splitlines() if l.startswith("bond_coeff")][0]
    assert line.split()[2:7] == ["9000000000", "0.3", "500000", "700000", "0.1"]
    with pytest.raises(SystemExit):
        lattice.main(["hexagonal", "4", "4", "1.0", "0.5", "9e9", "0.3", str(tmp_path / "t.data"),
                      "--sigma-t", "1", "--tau-s", "1", "--zeta", "0", "--jitter", "0.1"])
