"""Time-step checks with damping, and checks that follow the time step (docs/pair_ice_contact.md,
docs/fix_ice_buoyancy.md, docs/compute_ice_timestep.md).

Every step here is a fraction of the step the style itself reports as its limit (read from its
error message), so the tests hold the styles to their own bound.
"""

import math
import re

import numpy as np
import pytest

from beam_util import chain_deck
from conftest import lammps_error
from contact_util import header, sphere_mass

E, NU, R = 1e7, 0.3, 0.5
MASS = sphere_mass(R)
KN = E * R / 2                 # k_n = E R*, R* = R/2
OMEGA_N = math.sqrt(KN / (MASS / 2))
V0 = 0.5                       # approach speed (m/s)
PHASES = np.linspace(0.05, 0.95, 8)


def theory(zeta):
    return math.exp(-zeta * math.pi / math.sqrt(1 - zeta * zeta))


def row_deck(n, gap, zeta, mu, dt, dtcheck="no"):
    """Sphere 1 at the origin moving at V0 towards n-1 touching spheres at rest, the first `gap` away."""
    atoms = "create_atoms 1 single 0 0 0\n" + "".join(
        f"create_atoms 1 single {2 * R + gap + 2 * R * k} 0 0\n" for k in range(n - 1))
    return header(box="-5 20 -5 5 -5 5") + atoms + f"""
set type 1 diameter {2 * R}
set type 1 density 900
group a id 1
pair_style ice/contact dtcheck {dtcheck}
pair_coeff 1 1 {E} {NU} {mu} 0 {zeta}
neighbor 0.05 bin
neigh_modify every 1 delay 0 check yes
timestep {dt}
compute p all pair ice/contact
fix 1 all nve/sphere
velocity a set {V0} 0 0
thermo_style custom step ke pe
"""


def reported_limit(make_lmp, text, pattern):
    """The limit a style names in its error message when the step is far too large."""
    msg = lammps_error(make_lmp(), text)
    found = re.search(pattern + r" ([0-9.eE+-]+) \(ratio", msg)
    assert found, msg
    return float(found.group(1))


def contact_limit(make_lmp, zeta, mu):
    return reported_limit(make_lmp, row_deck(2, 0.1, zeta, mu, 1.0, dtcheck="yes") + "run 0\n",
                          "critical contact step")


def impact(make_lmp, zeta, mu, dt, phase):
    """Head-on impact whose first overlap is (1 - phase) of one step's travel; returns e."""
    travel = V0 * dt
    lmp = make_lmp()
    lmp.commands_string(row_deck(2, (5 + phase) * travel, zeta, mu, dt))
    duration = math.pi / (OMEGA_N * math.sqrt(1 - zeta * zeta))
    steps = int(5 + 3 * duration / dt) + 20
    lmp.command(f"run {steps}")
    assert lmp.extract_compute("p", 0, 1)[0] == 0, "the spheres are still in contact"
    v = lmp.numpy.extract_atom("v")
    return (v[1, 0] - v[0, 0]) / V0


@pytest.mark.parametrize("zeta", [0.0, 0.3, 0.6, 0.9])
def test_head_on_restitution_at_the_accepted_step(make_lmp, zeta):
    """At 0.9 of the accepted step, over 8 onset phases, the mean restitution is within 0.05 of
    exp(-pi zeta/sqrt(1 - zeta^2)), and no impact gains energy (zeta > 0) or leaves the band
    sqrt(1 - W^2/4) <= e <= 1/sqrt(1 - W^2/4), W = omega_n dt, that bounds the onset and exit error
    of an elastic one-sided contact under velocity Verlet (zeta = 0). The step depends on zeta:
    with mu = 0.3 the limit is 2.2 (zeta = 0.3) to 6.7 (zeta = 0.9) times smaller than at zeta = 0."""
    dt = 0.9 * contact_limit(make_lmp, zeta, mu=0.3)
    e = np.array([impact(make_lmp, zeta, 0.3, dt, p) for p in PHASES])
    assert abs(e.mean() - theory(zeta)) < 0.05, e
    if zeta > 0.0:
        assert e.max() <= 1.0, e
    else:
        w = OMEGA_N * dt
        assert np.all(e >= math.sqrt(1 - w * w / 4)) and np.all(e <= 1 / math.sqrt(1 - w * w / 4)), e


@pytest.mark.parametrize("phase", [0.1, 0.5, 0.9])
def test_row_of_six_never_gains_energy(make_lmp, phase):
    """One sphere runs into a row of five at rest, zeta = 0.8, at 0.99 of the accepted step: the
    total energy (kinetic + contact) never exceeds its start, at every step of the cascade."""
    zeta = 0.8
    dt = 0.99 * contact_limit(make_lmp, zeta, mu=0.3)
    lmp = make_lmp()
    lmp.commands_string(row_deck(6, (5 + phase) * V0 * dt, zeta, 0.3, dt) + "run 0\n")
    e0 = lmp.get_thermo("ke") + lmp.get_thermo("pe")
    worst = e0
    steps = int(5 + 12 * math.pi / OMEGA_N / dt)
    for _ in range(steps):
        lmp.command("run 1 pre no post no")
        worst = max(worst, lmp.get_thermo("ke") + lmp.get_thermo("pe"))
    # 1e-12: round-off of the energy sums only
    assert worst <= e0 * (1 + 1e-12), (worst, e0)
    assert lmp.get_thermo("ke") < 0.5 * e0    # the cascade did happen and dissipated


# ---- the checks follow the time step ---------------------------------------------------------

def beam_limit(make_lmp):
    lmp = make_lmp()
    lmp.commands_string(chain_deck(5, 3, coeff="1e12 1e12 0.2") + "compute dtc all ice/timestep\nrun 0\n")
    return lmp.extract_compute("dtc", 0, 0)


def floe_deck(dt):
    return header(dimension=2, boundary="f f p", box="-20 20 -20 20 -0.5 0.5") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single 0 0 0
create_atoms 1 single 4.01 0 0
set type 1 diameter 4.0
set type 1 density/disc 900
set type 1 d_thickness 1.0
group a id 1
pair_style ice/floe rho_w 1025 rho_i 900 g 9.81
pair_coeff 1 1 1e7 0.3 0.3 1e5 0.7
timestep {dt}
fix 1 all nve/sphere disc
fix 2 all enforce2d
velocity a set 0.1 0 0
"""


def buoyancy_deck(dt, keyword=""):
    return header(box="-5 5 -5 5 -20 20") + f"""
create_atoms 1 single 0 0 0.3
set type 1 diameter {2 * R}
set type 1 density 900
fix 1 all nve/sphere
fix g all gravity 9.81 vector 0 0 -1
fix b all ice/buoyancy 1025 0.0 {keyword}
fix d all ice/drag 1025 1.0 0.0
timestep {dt}
"""


HEAVE_LIMIT = 2.0 / math.sqrt(1025 * 9.81 * math.pi * R * R / MASS)    # 2/omega, k = rho_w g pi r^2


# (deck at a safe step, its limit, words of its error)
def cases(make_lmp):
    return {
        "ice/beam": (lambda dt: chain_deck(5, 3, coeff="1e12 1e12 0.2"), beam_limit(make_lmp),
                     "critical time step"),
        "ice/contact": (lambda dt: row_deck(6, 0.0, 0.5, 0.3, dt, dtcheck="yes"),
                        contact_limit(make_lmp, 0.5, 0.3), "critical contact step"),
        "ice/floe": (floe_deck, reported_limit(make_lmp, floe_deck(10.0) + "run 0\n", "critical contact step"),
                     "critical contact step"),
        "ice/buoyancy": (lambda dt: buoyancy_deck(dt), HEAVE_LIMIT, "critical heave step"),
    }


STYLES = ["ice/beam", "ice/contact", "ice/floe", "ice/buoyancy"]


@pytest.mark.parametrize("style", STYLES)
def test_fix_dt_reset_above_the_limit_stops_the_run(make_lmp, style):
    """fix dt/reset raises the step to 5x the limit in the middle of a run: the style stops it at
    the next step with its own error (before, the run went on and blew up)."""
    deck, limit, words = cases(make_lmp)[style]
    lmp = make_lmp()
    lmp.commands_string(deck(0.5 * limit) + "run 10\n")
    big = 5 * limit
    msg = lammps_error(lmp, f"fix dtr all dt/reset 5 {big} NULL 1e-9 units box\nrun 20\n")
    assert words in msg and "exceeds" in msg
    assert lmp.get_thermo("step") <= 16    # stopped at the first step after the change at step 15


@pytest.mark.parametrize("style", STYLES)
def test_timestep_command_between_runs_is_checked(make_lmp, style):
    """A timestep command between runs is checked, also when the next run skips its setup
    (run N pre no); a safe step passes and the run goes on."""
    deck, limit, words = cases(make_lmp)[style]
    lmp = make_lmp()
    lmp.commands_string(deck(0.5 * limit) + "run 10\n")
    lmp.commands_string(f"timestep {0.6 * limit}\nrun 5 pre no\n")
    assert lmp.get_thermo("step") == 15
    msg = lammps_error(lmp, f"timestep {3 * limit}\nrun 5 pre no\n")
    assert words in msg


def test_limit_and_step_are_printed_to_differ(make_lmp):
    """A step 1e-7 above the limit prints two different numbers and their ratio."""
    limit = beam_limit(make_lmp)
    lmp = make_lmp()
    lmp.commands_string(chain_deck(5, 3, coeff="1e12 1e12 0.2"))
    msg = lammps_error(lmp, f"timestep {limit * (1 + 1e-7):.17g}\nrun 1\n")
    found = re.search(r"timestep ([0-9.eE+-]+) exceeds the critical time step ([0-9.eE+-]+) \(ratio ([0-9.]+)\)", msg)
    assert found, msg
    assert found.group(1) != found.group(2)
    assert float(found.group(2)) == pytest.approx(limit, rel=1e-9)


# ---- buoyancy heave ----------------------------------------------------------------------------

def heave_amplitude(make_lmp, dt, keyword="dtcheck no"):
    """Largest heave about the mean over the last quarter of 120 s, starting 0.3 m above the water line."""
    lmp = make_lmp()
    lmp.commands_string(buoyancy_deck(dt, keyword))
    z = []
    for _ in range(int(120 / dt)):
        lmp.command("run 1 pre no post no")
        z.append(lmp.numpy.extract_atom("x")[0, 2])
    tail = np.array(z[3 * len(z) // 4:])
    return np.abs(tail - tail.mean()).max()


def test_heave_limit_is_named_and_real(make_lmp):
    """A floating sphere (r = 0.5 m, Cd = 1): dt = 1 s is refused with the heave limit
    2/omega, omega^2 = rho_w g pi r^2 / m (0.489 s); run anyway it heaves by metres, while at 0.9
    of the limit the 0.3 m start decays under the drag to below a tenth (0.019 m after 120 s; 0.011 m
    at 0.5 of the limit: the quadratic drag's slow 1/t decay, not the step)."""
    msg = lammps_error(make_lmp(), buoyancy_deck(1.0) + "run 1\n")
    found = re.search(r"critical heave step ([0-9.eE+-]+)", msg)
    assert found and float(found.group(1)) == pytest.approx(HEAVE_LIMIT, rel=1e-9), msg
    assert "dtcheck no" in msg
    assert heave_amplitude(make_lmp, 1.0) > 1.0
    assert heave_amplitude(make_lmp, 0.9 * HEAVE_LIMIT) < 0.03


def test_buoyancy_keywords_still_parse_with_dtcheck(make_lmp):
    lmp = make_lmp()
    lmp.commands_string(buoyancy_deck(0.1, "g 9.81 axis z dtcheck yes") + "run 2\n")
    assert lmp.get_thermo("step") == 2
    msg = lammps_error(make_lmp(), buoyancy_deck(0.1, "dtcheck") + "run 1\n")
    assert "keyword dtcheck needs 1 value(s)" in msg


@pytest.mark.parametrize("ranks", [2, 4])
@pytest.mark.parametrize("style", STYLES)
def test_changed_step_stops_every_rank_alike(make_lmp, run_mpi, style, ranks):
    """The check is collective: on 2 and 4 ranks the run stops with the same error, no rank hangs
    (mpirun would time out) and no rank carries on."""
    deck, limit, words = cases(make_lmp)[style]
    big = 5 * limit
    text = deck(0.5 * limit) + f"run 10\nfix dtr all dt/reset 5 {big} NULL 1e-9 units box\nrun 20\n"
    result = run_mpi(text, ranks, name=style.replace("/", "_"), timeout=120, expect_fail=True)
    assert words in result.log and "exceeds" in result.log, result.log[-2000:]
