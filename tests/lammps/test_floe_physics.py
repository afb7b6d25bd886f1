"""pair_style ice/floe inside LAMMPS: compressive failure at K_Ic h^1.5, the post-failure
slip surface, volume-conserving ridging, healing (docs/pair_ice_floe.md)."""

import math

import numpy as np
import pytest

from conftest import lammps_error
from contact_util import header
from floe_util import (DT, E, G, K_IC, MU, NU, R, RHO_I, RHO_W, V, ZETA, floe_deck, lens_area,
                       push)


@pytest.mark.parametrize("h,oblique", [(0.5, False), (1.0, False), (2.0, False), (1.0, True)])
def test_compressive_failure_at_threshold_then_slip_surface(lmp, h, oblique):
    """||f|| stays below K_Ic h^1.5 and fails when it reaches it: the largest intact force lies
    within one step's force increment (k_n |v| dt, the dashpot force being constant) below the
    threshold. After failure |f_n| <= sigma_n A_overlap and |f_t| <= mu |f_n|."""
    fc = K_IC * h ** 1.5
    kn = E * h
    vel = (-V * math.cos(0.5), -V * math.sin(0.5)) if oblique else (-V, 0.0)
    gap = 0.001
    x2, y2 = (2 * R + gap) * -vel[0] / V, (2 * R + gap) * -vel[1] / V
    lmp.commands_string(floe_deck(h, x2, v=vel, y2=y2) + "run 0\n")
    nsteps = int((fc / kn + gap) / V / DT) + 400
    rows = push(lmp, nsteps)
    fmag = np.hypot(rows[:, 0], rows[:, 1])
    failed = rows[:, 4]
    k = int(np.argmax(failed > 0))
    assert failed[k] == 1 and np.all(failed[k:] == 1), "the contact did not fail and stay failed"
    intact = fmag[:k]
    assert intact.max() < fc
    assert intact.max() > fc - 1.01 * kn * V * DT - 1e-9 * fc
    sigma_n = RHO_I * G * h * (1 - RHO_I / RHO_W)
    for fx, fy, dx, dy, _ in rows[k:]:
        d = math.hypot(dx, dy)
        n = np.array([dx, dy]) / d
        fvec = -np.array([fx, fy])          # force on b, along +n when compressive
        fn = fvec @ n
        ft = np.linalg.norm(fvec - fn * n)
        cap = sigma_n * lens_area(R, R, d)
        assert abs(fn) <= cap * (1 + 1e-9) + 1e-6
        assert ft <= MU * abs(fn) * (1 + 1e-9) + 1e-6
    # the post-failure load is far below the intact strength: the contact has weakened
    assert fmag[k:].max() < 0.1 * fc
    if oblique:
        assert np.max(np.abs(rows[:k, 1])) > 0.0      # friction carried load before failure


def test_ridging_conserves_ice_volume(lmp):
    """Three floes pressed together with 'ridging yes': sum(pi r^2 h) stays constant to 1e-10
    relative while the middle floe thickens and shrinks."""
    h = 1.0
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single -100.0 0 0
create_atoms 1 single 0 0 0
create_atoms 1 single 100.0 0 0
set type 1 diameter {2 * R}
set type 1 mass {RHO_I * math.pi * R * R * h}
set type 1 d_thickness {h}
group left id 1
group right id 3
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} ridging yes
pair_coeff 1 1 {E} {NU} {MU} 1e4 {ZETA}
neighbor 1 bin
fix 1 all nve/sphere disc
fix ml left move linear 0.5 0 0
fix mr right move linear -0.5 0 0
timestep {DT}
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2]
run 0
""")

    def volume():
        r = lmp.numpy.extract_atom("radius")[:3]
        t = lmp.numpy.extract_atom("d_thickness")[:3]
        return float(np.sum(math.pi * r * r * t)), r.copy(), t.copy()

    v0, r0, t0 = volume()
    lmp.command("run 3000")
    v1, r1, t1 = volume()
    assert lmp.extract_compute("p", 0, 1)[1] == 2, "the contacts did not fail"
    assert np.all(t1 > t0 * 1.01) and np.all(r1 < r0)
    assert abs(v1 / v0 - 1.0) < 1e-10


def test_thinner_floe_supplies_the_ridged_ice(lmp):
    """A thin floe (0.5 m) pressed between two thick ones (2 m): it alone turns the overlap growth
    into thickness; the thick floes keep their radius and thickness exactly; volume is conserved."""
    thick = (2.0, 0.5, 2.0)
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single -100.0 0 0
create_atoms 1 single 0 0 0
create_atoms 1 single 100.0 0 0
set type 1 diameter {2 * R}
""" + "".join(f"set atom {i + 1} d_thickness {h}\nset atom {i + 1} mass {RHO_I * math.pi * R * R * h}\n"
              for i, h in enumerate(thick)) + f"""
group left id 1
group right id 3
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} ridging yes
pair_coeff 1 1 {E} {NU} {MU} 1e4 {ZETA}
neighbor 1 bin
fix 1 all nve/sphere disc
fix ml left move linear 0.5 0 0
fix mr right move linear -0.5 0 0
timestep {DT}
compute p all pair ice/floe
run 0
""")
    r0 = lmp.numpy.extract_atom("radius")[:3].copy()
    t0 = lmp.numpy.extract_atom("d_thickness")[:3].copy()
    lmp.command("run 2000")
    r1 = lmp.numpy.extract_atom("radius")[:3]
    t1 = lmp.numpy.extract_atom("d_thickness")[:3]
    assert lmp.extract_compute("p", 0, 1)[1] == 2, "the contacts did not fail"
    assert t1[1] > 1.05 * t0[1] and r1[1] < r0[1]
    assert t1[1] < 2.0, "the middle floe became the thicker one: the test no longer isolates the rule"
    assert np.all(r1[[0, 2]] == r0[[0, 2]]) and np.all(t1[[0, 2]] == t0[[0, 2]])
    v0, v1 = np.sum(math.pi * r0 ** 2 * t0), np.sum(math.pi * r1 ** 2 * t1)
    assert abs(v1 / v0 - 1.0) < 1e-10


def test_width_exponent_and_no_softening(lmp):
    """'width 3 exponent 1 soften no': the contact fails at F_c = K_Ic * 3 m * h (within one step's
    force increment) and then stays on F_c, perfectly plastic, instead of weakening."""
    h, w = 1.5, 3.0
    fc = K_IC * w * h
    kn = E * h
    gap = 0.001
    lmp.commands_string(floe_deck(h, 2 * R + gap, pair_args=f"width {w} exponent 1.0 soften no")
                        + "run 0\n")
    rows = push(lmp, int((fc / kn + gap) / V / DT) + 300)
    fmag = np.hypot(rows[:, 0], rows[:, 1])
    k = int(np.argmax(rows[:, 4] > 0))
    assert rows[k, 4] == 1 and np.all(rows[k:, 4] == 1)
    assert fc - 1.01 * kn * V * DT - 1e-9 * fc < fmag[:k].max() < fc
    # on the cap from the failing step on: the force is F_c to round-off, far above the slip stress
    assert np.all(np.abs(fmag[k:] - fc) < 1e-9 * fc)


def test_healing_restores_the_intact_contact(lmp):
    """'heal tau': a failed contact held still is intact again after tau, not before."""
    h, tau = 1.0, 5.0
    lmp.commands_string(floe_deck(h, 2 * R - 1e-3, pair_args=f"heal {tau}",
                                  coeff=f"{E} {NU} {MU} 1e5 {ZETA}", v=(0.0, 0.0)) + "run 1\n")
    assert lmp.extract_compute("p", 0, 1)[1] == 1, "the contact should fail at once"
    lmp.command(f"run {int(0.5 * tau / DT)}")
    assert lmp.extract_compute("p", 0, 1)[1] == 1
    lmp.command(f"run {int(0.6 * tau / DT)}")
    assert lmp.extract_compute("p", 0, 1)[0] == 1 and lmp.extract_compute("p", 0, 1)[1] == 0


def test_intact_floe_contact_is_linear_in_e_h(lmp):
    """Before failure f = E h_min delta (Damsgaard et al. 2018 k_n = E h_min); single() agrees."""
    h = 0.7
    delta = 1e-4
    lmp.commands_string(floe_deck(h, 2 * R - delta, v=(0.0, 0.0),
                                  extra="compute pl all pair/local p1 p3 p5 cutoff radius\n")
                        + "run 0\n")
    f = lmp.numpy.extract_atom("f")
    assert f[1, 0] == pytest.approx(E * h * delta, rel=1e-9)
    local = lmp.numpy.extract_compute("pl", 2, 2)
    assert local[0] == pytest.approx([E * h * delta, delta, 0.0], rel=1e-9)


def test_floe_time_step_check(lmp):
    """k_n = E h = 1e9 N/m on 7e6 kg floes: dt_crit = 2/omega ~ 0.07 s; dt = 1 s is refused."""
    text = floe_deck(1.0, 2 * R).replace(f"timestep {DT}", "timestep 1.0")
    msg = lammps_error(lmp, text + "run 0\n")
    assert "exceeds the critical contact step" in msg and "dtcheck no" in msg
