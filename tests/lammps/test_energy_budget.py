"""compute ice/energy: each mechanism alone against a closed form, a scene with all of them whose
budget closes by mechanism, 1 and 2 ranks, restart, and the dynamics unchanged by the ledger.

Tolerances (docs/compute_ice_energy.md): the dissipative forces are booked with the work velocity
Verlet does with them and the history corrections as their trapezoidal work, so what is left of a
closure is the integrator's own energy error: of order (omega dt)^2 of the springs' energy, which
does not grow, plus dt^2 |F|^2 / (8 m) at the two ends of the record. Each test states its omega.
"""

import math

import numpy as np
import pytest

import energy_util as eu
import golden
from icedem import deck, energy


def run_budget(make_lmp, tmp_path, text, steps, every=100, work_in=None, name="log"):
    log = tmp_path / f"{name}.lammps"
    lmp = make_lmp("-log", str(log))
    lmp.commands_string(text + eu.outputs(every) + f"run {steps}\n")
    return lmp, energy.budget(energy.thermo_table(log.read_text()), stored=eu.STORED, work_in=work_in)


def tangential_ratio(nu):
    """k_t/k_n = 2(1 - nu)/(2 - nu) (Mindlin 1949), as ice/contact uses it."""
    return 2 * (1 - nu) / (2 - nu)


def contact_omega(meff=eu.MASS / 2):
    """omega of the stiffest contact mode of two r = 0.5 m spheres, E = 1e7: k_n = E R*."""
    return math.sqrt(1e7 * eu.R / 2 / meff)


def test_damping_impact_dissipates_the_kinetic_energy_lost(make_lmp, tmp_path):
    """Head-on, elastic, damped (zeta = 0.3): after the contact the normal dashpot's term is the
    kinetic energy lost, and it is the only term. omega dt = 0.01: the error bound (omega dt)^2 KE0
    holds with room; with dt/2 the error drops by about 4 (second order)."""
    errors = []
    for dt in (1e-4, 5e-5):
        text = eu.pair_of_spheres("1e7 0.3 0.0 0 0.3", dt=dt) + eu.no_water()
        lmp, b = run_budget(make_lmp, tmp_path, text, int(round(1.0 / dt)), name=f"dt{dt}")
        ke0 = eu.MASS * 1.0 ** 2
        lost = -b.stored["c_ke"][-1]
        assert 0.5 * ke0 < lost < ke0    # restitution e = exp(-zeta pi/sqrt(1-zeta^2)) = 0.37
        d = b.dissipated
        assert d["normal_damping"][-1] == pytest.approx(d["total"][-1], rel=1e-14)
        assert abs(d["normal_damping"][-1] - lost) <= (contact_omega() * dt) ** 2 * ke0
        errors.append(abs(b.closure[-1]))
    assert errors[1] < errors[0] / 3.0


def test_pure_friction_slide_dissipates_mu_n_s(make_lmp, tmp_path):
    """A sphere sliding at 1 m/s on a fixed sphere of radius 1000 m (flat to 2e-5 m over the slide)
    under gravity, without spin (fix nve): it stops after s = v^2/(2 mu g), and the tangential term
    is mu m g s. Up to the spring stretch mu N / k_t left at rest (5e-4 of s), well inside 0.5 %.
    Undamped (zeta = 0, from rest at the normal equilibrium): with a tangential dashpot, a sliding
    contact's spring holds -(f_t + gamma_t v_t)/k_t, which the setup reports in evdwl without
    storing it, so a budget from a setup of sliding contacts would start from that energy."""
    mu, big = 0.3, 1000.0
    m = eu.MASS
    kn = 1e7 * eu.R * big / (eu.R + big)
    delta = m * eu.G / kn
    text = eu.HEADER.format(style="sphere").replace("region box block -8 8 -4 4 -4 4",
                                                     "region box block -1100 1100 -1100 1100 -2100 10")
    text += f"""
create_box 1 box
create_atoms 1 single 0 0 {-big}
create_atoms 1 single 0 0 {eu.R - delta}
set atom 1 diameter {2 * big} density {eu.RHO_ICE}
set atom 2 diameter {2 * eu.R} density {eu.RHO_ICE}
group slider id 2
velocity slider set 1.0 0 0
pair_style ice/contact
pair_coeff * * 1e7 0.3 {mu} 0 0.0
neighbor 0.1 bin
fix integrate slider nve
fix grav slider gravity {eu.G} vector 0 0 -1
variable zero equal 0.0
fix float all ave/time 1 1 1 v_zero
timestep 1e-4
"""
    lmp, b = run_budget(make_lmp, tmp_path, text, 5000, every=100)
    x = np.asarray(lmp.numpy.extract_atom("x"))
    v = np.asarray(lmp.numpy.extract_atom("v"))
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    k = int(np.flatnonzero(ids == 2)[0])
    # stuck: what motion is left oscillates on the tangential spring k_t, below its slip load
    kt = tangential_ratio(0.3) * kn
    fs = mu * m * eu.G
    assert 0.5 * m * v[k, 0] ** 2 <= fs ** 2 / (2 * kt), "the slider has not stopped"
    s = x[k, 0]
    assert s == pytest.approx(1.0 / (2 * mu * eu.G), rel=0.01)
    d = b.dissipated
    # s is known to the spring's swing, 2 f_s/k_t
    assert d["tangential"][-1] == pytest.approx(fs * s, rel=2 * fs / (kt * s) + 1e-3)
    assert abs(b.closure[-1]) <= 1e-4 * 0.5 * m


def test_plastic_work_is_the_area_under_the_cap(make_lmp, tmp_path):
    """Head-on at 1 m/s each, no damping, no friction, sigma_p = 1e5 Pa: k_n = 2.5e6 N/m exceeds the
    cap's slope sigma_p pi r, so the contact is on the cap f_c = sigma_p pi (r delta - delta^2/4)
    from the first touch. All the kinetic energy KE0 = m v^2 goes into it: the deepest overlap
    solves sigma_p pi (r d^2/2 - d^3/12) = KE0, the unloading is elastic and gives back
    f_c(d)^2/(2 k_n), and the plastic work is the rest: int f_c d(delta_p)."""
    sigma_p, r = 1e5, eu.R
    kn = 1e7 * r / 2
    ke0 = eu.MASS * 1.0 ** 2
    lo, hi = 0.0, r
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if sigma_p * math.pi * (r * mid ** 2 / 2 - mid ** 3 / 12) < ke0:
            lo = mid
        else:
            hi = mid
    fc = sigma_p * math.pi * (r * lo - lo ** 2 / 4)
    rebound = fc ** 2 / (2 * kn)
    text = eu.pair_of_spheres(f"1e7 0.3 0.0 {sigma_p} 0.0") + eu.no_water()
    lmp, b = run_budget(make_lmp, tmp_path, text, 20000)
    d = b.dissipated
    # the contact starts within a step of the touch (v dt = 2e-4 of the 0.3 m overlap)
    assert d["plastic"][-1] == pytest.approx(ke0 - rebound, rel=2e-3)
    assert ke0 + b.stored["c_ke"][-1] == pytest.approx(rebound, rel=2e-2)
    assert d["total"][-1] == pytest.approx(d["plastic"][-1], rel=1e-14)
    assert abs(b.closure[-1]) <= 1e-5 * ke0


def test_broken_bond_releases_its_stored_energy(make_lmp, tmp_path):
    """Two bonded spheres pulled apart at 2 m/s relative, undamped: the bond breaks when
    N/A = sigma_t, and takes 1/2 k_a u^2 = (sigma_t A)^2/(2 k_a) with it, k_a = E A/L0; the
    kinetic energy left is KE0 less that. The break comes within one step's stretch v dt of the
    limit: at most 2 v dt/u relative."""
    E, sigma_t, v, dt = 1e8, 1e5, 1.0, 1e-6
    area, L0 = math.pi * eu.R ** 2, 2 * eu.R
    ka = E * area / L0
    u_break = sigma_t * area / ka
    text = eu.HEADER.format(style="bpm/sphere") + f"""
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
create_atoms 1 single -0.5 0 0
create_atoms 1 single 0.5 0 0
set group all diameter {2 * eu.R}
set group all density {eu.RHO_ICE}
pair_style zero 1.5
pair_coeff * *
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break yes
bond_coeff 1 {E} 0.3 {sigma_t} {10 * sigma_t} 0.0
create_bonds many all all 1 0.9 1.1
special_bonds lj 1 1 1 coul 1 1 1
velocity all set 0 0 0
set atom 1 vx {-v}
set atom 2 vx {v}
fix integrate all nve/bpm/sphere
fix breaks all ice/beam/breaks
timestep {dt}
""" + eu.no_water()
    lmp, b = run_budget(make_lmp, tmp_path, text, 2000, every=100)
    assert lmp.extract_fix("breaks", 0, 0) == 1
    released = 0.5 * ka * u_break ** 2
    d = b.dissipated
    assert d["bond_break"][-1] == pytest.approx(released, rel=2 * 2 * v * dt / u_break)
    ke0 = eu.MASS * v ** 2
    assert ke0 + b.stored["c_ke"][-1] == pytest.approx(ke0 - d["bond_break"][-1], rel=1e-6)


@pytest.mark.parametrize("current", [0.0, 0.5])
def test_drag_work_is_the_kinetic_energy_it_takes_or_gives(make_lmp, tmp_path, current):
    """A sphere floating at rest height: coasting down from 2 m/s in still water, the drag term is
    the kinetic energy lost; at rest in a 0.5 m/s current it is minus the kinetic energy gained
    (the current drives the ice). No spring is loaded, so the closure is at round-off level:
    1e-7 of the energy exchanged."""
    text = eu.HEADER.format(style="sphere") + f"""
create_box 1 box
create_atoms 1 single 0 0 {eu.float_height()}
set group all diameter {2 * eu.R}
set group all density {eu.RHO_ICE}
velocity all set {2.0 if current == 0.0 else 0.0} 0 0
pair_style zero 1.0
pair_coeff * *
fix integrate all nve/sphere
timestep 1e-4
""" + eu.water(f"fix drag all ice/drag {eu.RHO_W} 1.0 0.0 current {current} 0 0")
    lmp, b = run_budget(make_lmp, tmp_path, text, 30000, every=1000)
    drag = b.dissipated["drag"][-1]
    if current == 0.0:
        assert drag > 0.5 * eu.MASS * 2.0 ** 2 * 0.5
    else:
        assert drag < 0.0
    assert drag == pytest.approx(-b.stored["c_ke"][-1], rel=1e-7)
    assert abs(b.closure).max() <= 1e-7 * b.scale()


def floe_pair_budget(make_lmp, tmp_path, pair_args, steps, name):
    return run_budget(make_lmp, tmp_path, eu.floe_pair(pair_args=pair_args), steps, every=50, name=name)


def floe_pair_ke0(h=1.0, v=0.05, r=50.0):
    """The kinetic energy of eu.floe_pair's two floes, m v^2, m = rho_i pi r^2 h."""
    return eu.RHO_ICE * math.pi * r * r * h * v * v


def test_floe_failure_without_softening_is_plastic_work_at_fc(make_lmp, tmp_path):
    """'soften no': two floes (h = 1 m, k_n = E h = 1e9 N/m) meet head-on at 0.05 m/s each, no
    friction, no damping. The contact loads elastically to F_c = K_Ic h^1.5 = 1e6 N, fails, and
    stays plastic at F_c until the floes stop; the unloading is elastic and gives back
    U_c = F_c^2/(2 k_n) = 500 J. So term 4 ends at KE0 - U_c (failure releases nothing: the cap
    stays F_c) and every other term stays 0. omega = sqrt(k_n/m_eff) = 16.8 1/s, omega dt = 0.017."""
    fc, kn = 1e6, 1e9
    uc = fc ** 2 / (2 * kn)
    ke0 = floe_pair_ke0()
    lmp, b = floe_pair_budget(make_lmp, tmp_path, "soften no", 1000, "floe_plastic")
    d = b.dissipated
    assert d["floe_slip"][-1] == pytest.approx(ke0 - uc, rel=1e-6)
    assert ke0 + b.stored["c_ke"][-1] == pytest.approx(uc, rel=1e-3)
    assert d["total"][-1] == pytest.approx(d["floe_slip"][-1], rel=1e-14)
    # the integrator's own error: dt^2 |F|^2/(8 m) of both floes at either end of the record while
    # they push at F_c (0.035 J measured), and (omega dt)^2/4 of the spring energy U_c
    m, dt = ke0 / 0.05 ** 2, 1e-3
    assert abs(b.closure).max() <= 2 * 2 * dt ** 2 * fc ** 2 / (8 * m) + (16.8 * dt) ** 2 / 4 * uc



def test_floe_slip_surface_dissipates_what_the_weakened_contact_does_not_give_back(make_lmp, tmp_path):
    """The same meeting with softening (the default): at failure the cap falls from F_c to the slip
    surface's sigma_n A (sigma_n = rho_i g h (1 - rho_i/rho_w) = 1.08 kPa, A the overlap lens), so
    the floes slide into each other until they stop (1.8 m, 26000 steps) and give back at most the
    slip surface's small spring energy: term 4 lies between KE0 - U_c (what 'soften no' dissipates)
    and KE0, with every other term 0, and the budget closes as above."""
    fc, kn = 1e6, 1e9
    uc = fc ** 2 / (2 * kn)
    ke0 = floe_pair_ke0()
    _, b = floe_pair_budget(make_lmp, tmp_path, "", 30000, "floe_slip")
    d = b.dissipated
    assert ke0 - uc < d["floe_slip"][-1] <= ke0 * (1 + 1e-9)
    assert d["total"][-1] == pytest.approx(d["floe_slip"][-1], rel=1e-14)
    m, dt = ke0 / 0.05 ** 2, 1e-3
    assert abs(b.closure).max() <= 2 * 2 * dt ** 2 * fc ** 2 / (8 * m) + (16.8 * dt) ** 2 / 4 * uc


def scene_budget(make_lmp, tmp_path, name="scene", steps=20000):
    return run_budget(make_lmp, tmp_path, eu.floe_and_pile(sigma_t=1e4), steps, every=500, name=name)


def test_scene_budget_closes_by_mechanism(make_lmp, tmp_path):
    """The floe hits the pile: every mechanism but the floe slip surface acts, bonds break, and
    the budget closes within (omega dt)^2/4 of its scale, omega = sqrt(2 k_a/m) = 577 1/s of the
    stiffest bond mode (omega dt = 0.058): the amplitude of Verlet's energy error of an
    oscillator relative to its energy; and within half the smallest mechanism's total."""
    lmp, b = scene_budget(make_lmp, tmp_path)
    assert lmp.extract_fix("breaks", 0, 0) > 0
    d = b.dissipated
    for term in ("normal_damping", "tangential", "plastic", "bond_damping", "bond_break", "drag"):
        assert d[term][-1] > 0.0, term
    assert d["floe_slip"][-1] == 0.0
    parts = sum(d[t] for t in energy.TERMS[:-1])
    assert np.allclose(parts, d["total"], rtol=1e-12, atol=0.0)
    omega = math.sqrt(2 * 1e8 * math.pi * eu.R ** 2 / (2 * eu.R) / eu.MASS)
    assert b.relative_error() <= (omega * 1e-4) ** 2 / 4
    # that bound is loose (9.6e-7 measured against 8.3e-4) and alone would pass with the smallest
    # terms missing (bond breaks 0.17 J, 6.5e-6 of the scale): the closure (0.025 J measured, the
    # dt^2 |F|^2/(8m) of the contact forces at the record's ends) is also below half the smallest
    # mechanism's total, so the budget would not close without any one of them
    smallest = min(d[t][-1] for t in ("normal_damping", "tangential", "plastic", "bond_damping",
                                      "bond_break", "drag"))
    assert abs(b.closure).max() < 0.5 * smallest


def test_scene_terms_same_on_1_and_2_ranks(run_mpi):
    """Contacts and bonds cross the rank boundary at x = 0: counted once, the sums agree to
    round-off (each owner computes a contact from the lower-ID side; only the order of the sums
    over atoms differs). 4000 steps: the floe hits the pile and bonds break."""
    text = eu.floe_and_pile(sigma_t=1e4) + eu.outputs(4000) + "run 4000\n"
    rows = {n: run_mpi(text, nprocs=n, name="energy").thermo()[-1] for n in (1, 2)}
    for k in range(1, 9):
        a, b = rows[1][f"c_diss[{k}]"], rows[2][f"c_diss[{k}]"]
        assert b == pytest.approx(a, rel=1e-9, abs=1e-12), k
    assert rows[1]["c_diss[6]"] > 0.0 and rows[1]["c_diss[3]"] > 0.0


def test_restart_keeps_the_totals(make_lmp, tmp_path):
    """3000 steps, write_restart, read_restart in a fresh instance with the compute defined again,
    3000 more: the same sums as 6000 steps straight (the restart carries them; the continued run
    repeats the last evaluation bit for bit)."""
    restart = tmp_path / "scene.restart"
    _, straight = scene_budget(make_lmp, tmp_path, name="straight", steps=6000)
    lmp = make_lmp("-log", str(tmp_path / "first.lammps"))
    lmp.commands_string(eu.floe_and_pile(sigma_t=1e4) + eu.outputs(500) + f"run 3000\nwrite_restart {restart}\n")
    log = tmp_path / "second.lammps"
    lmp2 = make_lmp("-log", str(log))
    lmp2.commands_string(eu.floe_restart(restart) + eu.outputs(500) + "run 3000\n")
    cols = energy.thermo_table(log.read_text())
    for n, term in enumerate(energy.TERMS):
        want = straight.dissipated[term][-1]
        assert cols[f"c_diss[{n + 1}]"][-1] == pytest.approx(want, rel=1e-10, abs=1e-12), term
    assert cols["c_diss[8]"][-1] > 0.0


@pytest.mark.parametrize("case", ["contact_3d_friction_plastic_rolling", "contact_bonded_block",
                                  "beam_3d_breaking", "beam_2d", "floe_ridging_heal",
                                  "water_3d_all_drag_terms"])
def test_the_ledger_changes_no_force(case, tmp_path):
    """A golden case with compute ice/energy defined gives bit-identical positions, velocities,
    forces and torques."""
    plain = golden.run_case(case, workdir=tmp_path / "plain")
    text = golden.deck_text(case).replace("run 0\n", "compute ledger all ice/energy\nrun 0\n", 1)
    work = tmp_path / "ledger"
    deck.run("golden", work, text=text, timeout=300)
    for block in ("run0", "steps"):
        got = golden._read_block(work, block)
        for key in ("x", "v", "f", "torque"):
            assert got[key] == plain[block][key], f"{block} {key}"


def test_budget_helper_reads_columns_and_callables():
    """icedem.energy on synthetic columns: a drive given as a column, an array or a callable."""
    n = 5
    cols = {"c_ke": np.linspace(10.0, 4.0, n), "W": np.linspace(0.0, 2.0, n)}
    total = np.linspace(0.0, 8.0, n)
    for k in range(1, 9):
        cols[f"c_d[{k}]"] = total if k in (1, 8) else np.zeros(n)
    for work in ("W", cols["W"], lambda c: c["W"]):
        b = energy.budget(cols, compute="d", stored=("c_ke",), work_in=work)
        assert np.allclose(b.closure, 0.0)
    with pytest.raises(KeyError, match="no column 'E_bond'"):
        energy.budget(cols, compute="d", stored=("E_bond",))
