"""pair_style ice/contact inside LAMMPS against analytic cases (docs/pair_ice_contact.md)."""

import math

import numpy as np
import pytest

from contact_util import header, sphere_mass

E = 1e7
R = 0.5
NU = 0.3
MASS = sphere_mass(R)
KN = E * R * R / (2 * R)          # k_n = E R*, R* = R/2 for equal spheres
MEFF = MASS / 2


def restitution(zeta):
    return math.exp(-zeta * math.pi / math.sqrt(1 - zeta * zeta))


def contact_time(zeta):
    return math.pi / (math.sqrt(KN / MEFF) * math.sqrt(1 - zeta * zeta))


def two_spheres(lmp, gap=0.01, coeff=f"{E} {NU} 0.0 0 0.0", pair_args="", dt=1e-5,
                x2=None, extra=""):
    x2 = 2 * R + gap if x2 is None else x2
    lmp.commands_string(header() + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single {x2} 0 0
set type 1 diameter {2 * R}
set type 1 density 900
group a id 1
group b id 2
pair_style ice/contact {pair_args}
pair_coeff 1 1 {coeff}
neighbor 0.05 bin
timestep {dt}
compute p all pair ice/contact
{extra}
""")


@pytest.mark.parametrize("zeta", [0.75, 0.0])
def test_head_on_restitution(lmp, zeta):
    """Head-on impact: e = exp(-zeta pi/sqrt(1-zeta^2)) within 1 %; zeta = 0 conserves energy.

    dt = t_c/2000: velocity Verlet's damping error is first order in dt, ~0.2 % here.
    """
    dt = contact_time(zeta) / 2000
    two_spheres(lmp, gap=0.0, x2=2 * R + 1e-6, coeff=f"{E} {NU} 0.0 0 {zeta}", dt=dt,
                extra="velocity a set 0.5 0 0\nvelocity b set -0.5 0 0\nfix 1 all nve/sphere\n"
                      "thermo_style custom step ke pe")
    ke0 = 2 * 0.5 * MASS * 0.5 ** 2
    lmp.command(f"run {int(3000)}")
    assert lmp.extract_compute("p", 0, 1)[0] == 0, "the spheres are still in contact"
    v = lmp.numpy.extract_atom("v")
    e = (v[1, 0] - v[0, 0]) / 1.0
    assert e == pytest.approx(restitution(zeta), rel=0.01)
    if zeta == 0.0:
        ke = 0.5 * MASS * (v[0] ** 2).sum() + 0.5 * MASS * (v[1] ** 2).sum()
        # the elastic collision returns all kinetic energy, to the integrator's O(dt^2) error
        assert ke == pytest.approx(ke0, rel=1e-5)


def area_3d(r1, r2, d):
    x = (d * d + r1 * r1 - r2 * r2) / (2 * d)
    return math.pi * max(0.0, r1 * r1 - x * x)


def test_pressed_contact_never_exceeds_plastic_limit(lmp):
    """Push one sphere into a frozen one and pull it back: f_n <= sigma_p A(d) at every step,
    the limit is reached, and unloading is elastic with slope k_n from the plastic offset."""
    sigma_p = 2e5
    two_spheres(lmp, gap=0.0, x2=2 * R, coeff=f"{E} {NU} 0.0 {sigma_p} 0.0", dt=1e-4,
                extra="fix m b move linear -0.05 0 0")
    forces, dists = [], []
    for _ in range(600):
        lmp.command("run 1 pre no post no")
        x = lmp.numpy.extract_atom("x")
        forces.append(-lmp.numpy.extract_atom("f")[0, 0])
        dists.append(x[1, 0] - x[0, 0])
    lmp.command("unfix m")
    lmp.command("fix m b move linear 0.05 0 0")
    lmp.command("run 0 post no")
    for _ in range(600):
        lmp.command("run 1 pre no post no")
        x = lmp.numpy.extract_atom("x")
        forces.append(-lmp.numpy.extract_atom("f")[0, 0])
        dists.append(x[1, 0] - x[0, 0])
    f = np.array(forces)
    d = np.array(dists)
    cap = np.array([sigma_p * area_3d(R, R, di) for di in d])
    # never above the cap (relative round-off of the area formula ~1e-12)
    assert np.all(f <= cap * (1 + 1e-9) + 1e-9)
    loading = slice(0, 600)
    assert np.max(f[loading] / np.maximum(cap[loading], 1e-300)) > 0.999, "the limit was never reached"
    # unloading: from the turning point the force falls with slope k_n (elastic) ...
    k = 600
    slope = (f[k + 5] - f[k + 15]) / (d[k + 15] - d[k + 5])
    assert slope == pytest.approx(KN, rel=1e-6)
    # ... and vanishes at the plastic offset, before the spheres separate geometrically
    zero = np.argmax(f[k:] <= 0.0) + k
    assert d[zero] < 2 * R - 1e-4
    assert np.all(f >= 0.0)


@pytest.mark.parametrize("factor,slides", [(0.8, False), (1.2, True)])
def test_block_on_slope(lmp, factor, slides):
    """A non-rotating block on a row of frozen spheres under tilted gravity rests below the
    friction angle atan(mu) and slides above it."""
    mu = 0.5
    theta = factor * math.atan(mu)
    g = 9.81
    m = MASS
    delta = m * g * math.cos(theta) / KN
    kt = KN * 2 * (1 - NU) / (2 - NU)
    lmp.commands_string(header(box="-10 10 -5 5 -5 5") + f"""
create_atoms 1 single -1 0 0
create_atoms 1 single 0 0 0
create_atoms 1 single 1 0 0
create_atoms 1 single 0 0 {2 * R - delta}
set type 1 diameter {2 * R}
set type 1 density 900
group top id 4
pair_style ice/contact
pair_coeff 1 1 {E} {NU} {mu} 0 0.5
neighbor 0.05 bin
fix 1 top nve
fix g top gravity {g} vector {math.sin(theta)} 0 {-math.cos(theta)}
timestep 1e-4
run 10000
""")
    x = lmp.numpy.extract_atom("x")[3]
    elastic = m * g * math.sin(theta) / kt      # static tangential spring stretch
    if slides:
        assert x[0] > 0.2, f"block held at {x[0]} m above the friction angle"
    else:
        # rests: moved by no more than a few spring stretches (dynamic overshoot of the start)
        assert abs(x[0]) < 5 * elastic, f"block moved {x[0]} m below the friction angle"


@pytest.mark.parametrize("offset", [0.2, 0.5, 0.8])
def test_oblique_impact_never_gains_energy(lmp, offset):
    """Oblique impact with spin, friction and zeta = 0: the total energy (kinetic, rotational
    and stored spring energy) never rises above its start, within the integrator's error."""
    two_spheres(lmp, gap=0.05, x2=2 * R + 0.05, coeff=f"{E} {NU} 0.4 0 0.0", dt=2e-5,
                extra=f"displace_atoms b move 0 {offset * 2 * R} 0\n"
                      "velocity b set -1.0 0 0\nvelocity a set 0 0 0\n"
                      "set atom 1 omega 0 0 3.0\n"
                      "fix 1 all nve/sphere\n"
                      "compute rot all erotate/sphere\n"
                      "variable etot equal ke+c_rot+pe\n"
                      "thermo_style custom step ke pe c_rot v_etot\n")
    lmp.command("run 0")
    e0 = lmp.extract_variable("etot")
    emax = e0
    for _ in range(60):
        lmp.command("run 100 pre no post no")
        emax = max(emax, lmp.extract_variable("etot"))
    e1 = lmp.extract_variable("etot")
    # velocity Verlet's energy error at ~500 steps per contact time is below 1e-5 relative
    assert emax <= e0 * (1 + 1e-5)
    assert e1 <= e0 * (1 + 1e-5)


def test_static_overlap_energy_force_and_single(lmp):
    """A frozen overlap: force k_n delta, energy k_n delta^2/2, and single() agrees."""
    delta = 1e-3
    two_spheres(lmp, x2=2 * R - delta, coeff=f"{E} {NU} 0.3 0 0.2",
                extra="compute pl all pair/local dist p1 p2 p3 cutoff radius\n"
                      "thermo_style custom step pe\n")
    lmp.command("run 0")
    f = lmp.numpy.extract_atom("f")
    assert f[1, 0] == pytest.approx(KN * delta, rel=1e-9)
    assert f[0, 0] == pytest.approx(-KN * delta, rel=1e-9)
    assert lmp.get_thermo("pe") == pytest.approx(0.5 * KN * delta ** 2, rel=1e-9)
    local = lmp.numpy.extract_compute("pl", 2, 2)
    assert local.shape[0] == 1
    assert local[0, 1] == pytest.approx(KN * delta, rel=1e-9)     # single(): normal force
    assert local[0, 3] == pytest.approx(delta, rel=1e-9)          # overlap


def test_virial_matches_contact_force(lmp):
    """Pressure virial of one contact: W_xx = d_x f_x for the pair."""
    delta = 1e-3
    two_spheres(lmp, x2=2 * R - delta, extra="thermo_style custom step pxx pyy vol\n")
    lmp.command("run 0")
    wxx = (2 * R - delta) * KN * delta     # the atoms are at rest: no kinetic part
    assert lmp.get_thermo("pxx") == pytest.approx(wxx / lmp.get_thermo("vol"), rel=1e-9)
    assert lmp.get_thermo("pyy") == 0.0


def test_contact_counts_and_local_output(lmp):
    """compute pair gives contacts/plastic/sliding counts; pair/local lists each contact."""
    sigma_p = 1e4
    lmp.commands_string(header() + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single 0.99 0 0
create_atoms 1 single -0.99 0 0
create_atoms 1 single 3 0 0
set type 1 diameter 1.0
set type 1 density 900
pair_style ice/contact
pair_coeff 1 1 {E} {NU} 0.5 {sigma_p} 0.0
neighbor 0.05 bin
timestep 1e-5
compute p all pair ice/contact
compute pl all pair/local p1 p2 p3 p4 p5 p6 cutoff radius
run 1
""")
    counts = [lmp.extract_compute("p", 0, 1)[k] for k in range(3)]
    assert counts[0] == 2 and counts[1] == 2 and counts[2] == 0
    local = lmp.numpy.extract_compute("pl", 2, 2)
    assert local.shape == (2, 6)
    cap = sigma_p * area_3d(0.5, 0.5, 0.99)
    assert np.allclose(local[:, 0], cap, rtol=1e-9)     # on the cap
    assert np.all(local[:, 4] == 1.0)                   # plastic flag
    assert np.allclose(local[:, 2], 0.01, rtol=1e-9)    # overlap


def test_friction_and_plasticity_off_take_cheaper_paths(lmp):
    """mu = 0 and sigma_p = 0 need no history: the store stays empty (the cheap path runs)."""
    two_spheres(lmp, x2=2 * R - 1e-3, coeff=f"{E} {NU} 0.0 0 0.1")
    lmp.command("run 2")
    store = lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2)
    assert np.all(store[:2, :] == 0.0)
    lmp.command(f"pair_coeff 1 1 {E} {NU} 0.3 0 0.1")
    lmp.command("run 2")
    store = lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2)
    # columns 0..maxpartner-1 hold the partner tags: one slot each
    assert store[0, 0] == 2.0 and store[1, 0] == 1.0     # partner tags, one slot each


def test_mixing_rules(lmp):
    """Unset I J pairs: E harmonic mean (springs in series) and sigma_p the smaller one."""
    lmp.commands_string(header(ntypes=2) + """
create_atoms 1 single 0 0 0
create_atoms 2 single 0.999 0 0
set group all diameter 1.0
set group all density 900
pair_style ice/contact
pair_coeff 1 1 1e7 0.2 0.16 0 0.09
pair_coeff 2 2 4e7 0.4 0.25 0 0.25
run 0
""")
    f = lmp.numpy.extract_atom("f")
    emix = 2 * 1e7 * 4e7 / 5e7
    assert f[1, 0] == pytest.approx(emix * 0.25 * 1e-3, rel=1e-9)
    lmp.commands_string("""
pair_coeff 1 1 1e7 0.2 0.16 2e5 0.09
pair_coeff 2 2 4e7 0.4 0.25 1e5 0.25
run 0
""")
    f = lmp.numpy.extract_atom("f")
    assert f[1, 0] == pytest.approx(1e5 * area_3d(0.5, 0.5, 0.999), rel=1e-9)
    # an explicit I J coefficient overrides the mixing
    lmp.commands_string("""
pair_coeff 1 2 1e7 0.2 0.16 3e4 0.09
run 0
""")
    f = lmp.numpy.extract_atom("f")
    assert f[1, 0] == pytest.approx(3e4 * area_3d(0.5, 0.5, 0.999), rel=1e-9)


def test_rolling_resistance_decelerates_spin_at_constant_torque(lmp):
    """Frictionless contact with 'rolling mu_r': the spin of a sphere pressed on a frozen one
    falls linearly at mu_r R* f_n / I (constant-torque model) and stops there."""
    mu_r, delta, w0 = 0.1, 1e-3, 2.0
    fn = KN * delta
    inertia = 0.4 * MASS * R * R
    alpha = mu_r * (R / 2) * fn / inertia
    two_spheres(lmp, x2=2 * R - delta, coeff=f"{E} {NU} 0.0 0 0.0", pair_args=f"rolling {mu_r}",
                dt=1e-4, extra=f"set atom 2 omega 0 {w0} 0\nfix 1 b nve/sphere\n"
                               "fix 2 b setforce 0 0 0\n")
    nsteps = int(round(0.5 * w0 / alpha / 1e-4))
    t = nsteps * 1e-4
    lmp.command(f"run {nsteps}")
    w = lmp.numpy.extract_atom("omega")[1, 1]
    assert w == pytest.approx(w0 - alpha * t, rel=1e-6)
    lmp.command(f"run {nsteps}")
    # after the stopping time the spin dithers around zero by at most alpha dt per step
    lmp.command("run 100")
    assert abs(lmp.numpy.extract_atom("omega")[1, 1]) <= 2 * alpha * 1e-4


@pytest.mark.parametrize("thickness", [None, 0.3])
def test_plastic_limit_in_2d_uses_chord_times_thickness(lmp, thickness):
    """2D discs: A = 2 a t with t = 'thickness' (default 1 m, the unit depth of a vertical
    section: forces are per metre of depth); the force of a deep static overlap is the cap
    sigma_p A, and it rises with sqrt(delta), not linearly."""
    sigma_p = 1e5
    args = f"thickness {thickness}" if thickness else ""
    t = thickness or 1.0
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-5 5 -5 5 -0.5 0.5") + f"""
create_atoms 1 single 0 0 0
create_atoms 1 single {2 * R - 0.01} 0 0
set type 1 diameter {2 * R}
set type 1 density 900
pair_style ice/contact {args}
pair_coeff 1 1 {E} {NU} 0.0 {sigma_p} 0.0
neighbor 0.05 bin
run 0
""")
    d = 2 * R - 0.01
    a = math.sqrt(R * R - (d / 2) ** 2)
    assert lmp.numpy.extract_atom("f")[1, 0] == pytest.approx(sigma_p * 2 * a * t, rel=1e-9)


def test_ended_contact_is_dropped_between_list_builds(lmp):
    """With a skin so large that the list is never rebuilt, a contact that ends is removed
    from both atoms' history at once (a new touch starts afresh)."""
    two_spheres(lmp, gap=0.0, x2=2 * R + 1e-6, coeff=f"{E} {NU} 0.3 0 0.3", dt=1e-5,
                extra="neighbor 1.0 bin\nneigh_modify every 1 delay 0 check yes\n"
                      "velocity a set 0.5 0.01 0\nvelocity b set -0.5 0 0\nfix 1 all nve/sphere\n"
                      "thermo_style custom step ke\n")
    lmp.command("run 500")
    store = lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2)
    assert store[0, 0] == 2.0 and store[1, 0] == 1.0, "the spheres should be in contact"
    assert np.any(store[0, 1:] != 0.0)
    # the spheres move ~0.02 m in all: far less than half the 1 m skin, so no list build
    lmp.command("run 3000")
    assert lmp.extract_compute("p", 0, 1)[0] == 0
    store = lmp.numpy.extract_fix("ICE_CONTACT_HISTORY", 1, 2)
    assert np.all(store[:2, :16] == 0.0)     # no partner tags left (maxpartner 16)


@pytest.mark.parametrize("core", [0.05, 0.1])
def test_intact_core_stops_blocks_passing_through_each_other(lmp, core):
    """Two blocks pushed 0.2 m into each other (a prescribed motion), far beyond the plastic
    cap's force: with 'core f' the normal force is the intact core's k_n (delta - f d), ten times
    the cap here, so the blocks cannot slide through each other at the cap's force."""
    sigma_p = 1e5
    two_spheres(lmp, gap=0.0, x2=2 * R - 1e-6, coeff=f"{E} {NU} 0.0 {sigma_p} 0.0",
                pair_args=f"core {core}", dt=1e-5,
                extra="fix 1 b move linear -2.0 0 0\nfix 2 a setforce 0 0 0\n"
                      "compute pl all pair/local p1 p3 cutoff radius\n")
    lmp.command("run 10000")      # 2 m/s for 0.1 s
    from lammps import LMP_STYLE_LOCAL, LMP_TYPE_ARRAY
    fn, delta = np.atleast_2d(lmp.numpy.extract_compute("pl", LMP_STYLE_LOCAL, LMP_TYPE_ARRAY))[0]
    delta_c = core * 2 * R
    cap = sigma_p * math.pi * (R * R - (R - delta / 2) ** 2)
    assert delta == pytest.approx(0.2, rel=1e-3)
    assert fn == pytest.approx(KN * (delta - delta_c), rel=1e-6)
    assert fn > 5 * cap


@pytest.mark.parametrize("push,stops", [(0.08, False), (0.2, True)])
def test_guard_enforces_the_cores_overlap_bound(lmp, push, stops):
    """With 'core 0.05' the style promises overlaps below twice the crushable overlap, 0.2 of the
    smaller radius (0.1 m here): the guard lets a 0.08 m overlap run and stops a 0.2 m one."""
    two_spheres(lmp, gap=0.0, x2=2 * R - 1e-6, coeff=f"{E} {NU} 0.0 1e5 0.0", pair_args="core 0.05",
                dt=1e-5, extra=f"fix 1 b move linear {-push / 0.1} 0 0\nfix 2 a setforce 0 0 0\n"
                               "fix guard all ice/guard overlap/every 1\n")
    if stops:
        from conftest import lammps_error
        assert "overlap" in lammps_error(lmp, "run 10000\n")
    else:
        lmp.command("run 10000")


def test_intact_core_keyword_is_checked(lmp):
    from conftest import lammps_error
    two_spheres(lmp)
    assert "core (the crushable overlap" in lammps_error(lmp, "pair_style ice/contact core 0.7\n")
