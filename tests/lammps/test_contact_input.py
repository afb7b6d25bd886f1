"""pair_style ice/contact: every malformed input stops with an error that names the style and the
argument; hybrid/overlay instances keep separate contact histories; write_data warns that the
history is not in data files."""

import math

import numpy as np
import pytest

from conftest import lammps_error
from contact_util import header

STYLE = "Pair style ice/contact"

TWO = """
create_atoms 1 single 0 0 0
create_atoms 1 single 0.999 0 0
set type 1 diameter 1.0
set type 1 density 900
"""


def setup_two(lmp, pre=""):
    lmp.commands_string(header() + TWO + pre)


@pytest.mark.parametrize("coeff,text", [
    ("1 1 1e7 0.3 0.5 0", "pair_coeff needs 7 arguments 'I J E nu mu sigma_p zeta', got 6"),
    ("1 1 1e7 0.3 0.5 0 0.1 7", "pair_coeff needs 7 arguments 'I J E nu mu sigma_p zeta', got 8"),
    ("1 1 -1 0.3 0.5 0 0.1", "Young's modulus E must be > 0, got -1"),
    ("1 1 0 0.3 0.5 0 0.1", "Young's modulus E must be > 0, got 0"),
    ("1 1 1e7 0.7 0.5 0 0.1", "Poisson ratio nu must be in (-1, 0.5], got 0.7"),
    ("1 1 1e7 0.3 -0.5 0 0.1", "friction coefficient mu must be >= 0, got -0.5"),
    ("1 1 1e7 0.3 0.5 -2e5 0.1", "plastic limit sigma_p must be >= 0 (0 = no limit), got -200000"),
    ("1 1 1e7 0.3 0.5 0 1.0", "damping ratio zeta must be in [0, 1), got 1"),
    ("1 1 1e7 0.3 0.5 0 -0.1", "damping ratio zeta must be in [0, 1), got -0.1"),
    ("1 1 1e7 abc 0.5 0 0.1", "Poisson ratio nu (pair_coeff arg 4) must be a number, got 'abc'"),
    ("1 1 nan 0.3 0.5 0 0.1", "Young's modulus E (pair_coeff arg 3) must be a number, got 'nan'"),
    ("1 1 inf 0.3 0.5 0 0.1", "Young's modulus E (pair_coeff arg 3) must be a number, got 'inf'"),
    ("1 1 1e400 0.3 0.5 0 0.1", "Young's modulus E (pair_coeff arg 3) must be a finite number within the range"),
    ("1 1 1e7 1e-400 0.5 0 0.1", "Poisson ratio nu (pair_coeff arg 4) must be a finite number within the range"),
    ("1 1 1e7 0.3 -1e999 0 0.1", "friction coefficient mu (pair_coeff arg 5) must be a finite number within"),
    ("1 1 1e7 0.3 0.5 1e400 0.1", "plastic limit sigma_p (pair_coeff arg 6) must be a finite number within"),
    ("1 1 1e7 0.3 0.5 0 1e-400", "damping ratio zeta (pair_coeff arg 7) must be a finite number within"),
    ("1 3 1e7 0.3 0.5 0 0.1", "Numeric index 3 is out of bounds"),
])
def test_bad_pair_coeff(lmp, coeff, text):
    setup_two(lmp, "pair_style ice/contact\n")
    msg = lammps_error(lmp, f"pair_coeff {coeff}\n")
    assert text in msg
    if "out of bounds" not in text:
        assert STYLE in msg


@pytest.mark.parametrize("args,text", [
    ("foo 1", "unknown keyword 'foo'"),
    ("rolling", "keyword 'rolling' needs a value mu_r"),
    ("rolling -0.1", "rolling friction mu_r must be >= 0, got -0.1"),
    ("maxpartner 0", "maxpartner must be in [1, 1000], got 0"),
    ("maxpartner 5000", "maxpartner must be in [1, 1000], got 5000"),
    ("maxpartner", "keyword 'maxpartner' needs 1 value(s)"),
    ("maxpartner many", "keyword maxpartner must be an integer, got 'many'"),
    ("maxpartner 1e400", "keyword maxpartner must be an integer, got '1e400'"),
    ("maxpartner 99999999999", "keyword maxpartner must be an integer within the range of an int"),
    ("dtcheck maybe", "keyword dtcheck must be yes or no, got 'maybe'"),
    ("dtcheck", "keyword 'dtcheck' needs 1 value(s)"),
    ("rolling nan", "rolling friction mu_r must be a number, got 'nan'"),
    ("rolling 1e400", "rolling friction mu_r must be a finite number within the range of a double"),
    ("thickness -1", "thickness must be > 0, got -1"),
    ("thickness", "keyword 'thickness' needs a value"),
    # the 2d contact depth has no meaning in 3d, where the area follows from the overlap
    ("thickness 0.5", "keyword thickness (the depth of a 2d contact) applies to 2d runs only"),
])
def test_bad_pair_style(lmp, args, text):
    setup_two(lmp)
    msg = lammps_error(lmp, f"pair_style ice/contact {args}\n")
    assert STYLE in msg and text in msg


def test_thickness_in_2d_is_accepted(lmp):
    lmp.commands_string(header(dimension=2, boundary="f f p", box="-5 5 -5 5 -0.5 0.5") +
                        "pair_style ice/contact thickness 0.5\n")


@pytest.mark.parametrize("units", ["metal", "lj", "real", "cgs"])
def test_units_other_than_si_are_refused(lmp, units):
    lmp.commands_string(header().replace("units si", f"units {units}") + TWO)
    msg = lammps_error(lmp, "pair_style ice/contact\n")
    assert f"{STYLE} requires 'units si'" in msg and f"got 'units {units}'" in msg


def test_newton_pair_on_is_refused(lmp):
    lmp.commands_string(header().replace("newton off", "newton on") + TWO)
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert STYLE in msg and "requires newton_pair off" in msg and "newton off" in msg


def test_ghost_velocities_required(lmp):
    lmp.commands_string(header().replace("comm_modify vel yes", "comm_modify vel no") + TWO)
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert STYLE in msg and "comm_modify vel yes" in msg


def test_wrong_atom_style(lmp):
    lmp.commands_string(header().replace("atom_style sphere", "atom_style atomic") + """
create_atoms 1 single 0 0 0
mass 1 1.0
""")
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert STYLE in msg and "requires per-atom radius, mass, omega and torque" in msg and "atom_style sphere" in msg


def test_coefficients_missing(lmp):
    setup_two(lmp)
    assert "All pair coeffs are not set" in lammps_error(lmp, "pair_style ice/contact\nrun 0\n")


def test_time_step_above_critical_is_refused_unless_allowed(lmp):
    # k_n = 2.5e6, m = 471 kg: omega_t^2 = 3.5 k_t 2/m dominates, dt_crit = 2/omega ~ 1.1e-2 s
    setup_two(lmp, "timestep 0.02\n")
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert "exceeds the critical contact step" in msg and "dtcheck no" in msg
    lmp.commands_string("pair_style ice/contact dtcheck no\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")


def test_maxpartner_overflow_names_the_keyword(lmp):
    lmp.commands_string(header() + """
create_atoms 1 single 0 0 0
create_atoms 1 single 0.999 0 0
create_atoms 1 single -0.999 0 0
set type 1 diameter 1.0
set type 1 density 900
pair_style ice/contact maxpartner 1
pair_coeff 1 1 1e7 0.3 0.5 0 0.1
""")
    msg = lammps_error(lmp, "run 1\n")
    assert "more than 1 contacts" in msg and "maxpartner" in msg


def test_restart_with_other_maxpartner_is_refused(lmp, tmp_path):
    setup_two(lmp, "pair_style ice/contact maxpartner 4\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    restart = tmp_path / "m.restart"
    lmp.command(f"write_restart {restart}")
    lmp.commands_string(f"clear\nnewton off\nread_restart {restart}\ncomm_modify vel yes\n")
    msg = lammps_error(lmp, "pair_style ice/contact maxpartner 8\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    # the store, restored from the restart, refuses the other width
    assert "restart holds 28 values per atom, this run needs 56" in msg


# ---- pair_style hybrid/overlay: each ice/contact instance keeps its own contact history ----

# two spheres overlapping by 1 mm, held in place (no integrator), sliding past each other at
# 1 cm/s along y: the history spring grows by dt v_t a step, xi = N dt v_t after N steps
FROZEN = "set atom 1 vx 0.0 vy 0.01 vz 0.0\ntimestep 1e-4\n"
NSTEP = 100
COEFF_A = "1e7 0.3 0.5 0 0"
COEFF_B = "4e7 0.25 0.8 0 0"


def force_on_first(lmp, pair_lines, steps=NSTEP):
    setup_two(lmp, FROZEN + pair_lines)
    lmp.command(f"run {steps}")
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    return np.array(lmp.numpy.extract_atom("f")[list(ids).index(1)], dtype=float)


def closed_form(coeff):
    """(f_x, f_y) on atom 1: k_n delta along the line of centres, -k_t N dt v_t along y, where
    k_n = E R*, k_t = k_n 2(1 - nu)/(2 - nu) and R* = 0.25 m (no sliding: k_t xi < mu f_n)."""
    e, nu = (float(v) for v in coeff.split()[:2])
    kn = e * 0.25
    kt = kn * 2 * (1 - nu) / (2 - nu)
    return -kn * 0.001, -kt * NSTEP * 1e-4 * 0.01


def test_single_style_matches_the_closed_form(lmp):
    f = force_on_first(lmp, f"pair_style ice/contact\npair_coeff 1 1 {COEFF_A}\n")
    fx, fy = closed_form(COEFF_A)
    assert f[0] == pytest.approx(fx, rel=1e-9) and f[1] == pytest.approx(fy, rel=1e-9)


def test_two_identical_overlays_give_twice_the_force(make_lmp):
    single = force_on_first(make_lmp(), f"pair_style ice/contact\npair_coeff 1 1 {COEFF_A}\n")
    double = force_on_first(make_lmp(), "pair_style hybrid/overlay ice/contact ice/contact\n"
                            f"pair_coeff 1 1 ice/contact 1 {COEFF_A}\npair_coeff 1 1 ice/contact 2 {COEFF_A}\n")
    fx, fy = closed_form(COEFF_A)
    assert double[1] == pytest.approx(2 * fy, rel=1e-9)    # a shared history doubled the spring
    assert double[0] == pytest.approx(2 * fx, rel=1e-9)
    np.testing.assert_allclose(double, 2 * single, rtol=1e-12, atol=0)


def test_two_different_overlays_add_up(make_lmp):
    a = force_on_first(make_lmp(), f"pair_style ice/contact\npair_coeff 1 1 {COEFF_A}\n")
    b = force_on_first(make_lmp(), f"pair_style ice/contact\npair_coeff 1 1 {COEFF_B}\n")
    both = force_on_first(make_lmp(), "pair_style hybrid/overlay ice/contact ice/contact\n"
                          f"pair_coeff 1 1 ice/contact 1 {COEFF_A}\npair_coeff 1 1 ice/contact 2 {COEFF_B}\n")
    fy = closed_form(COEFF_A)[1] + closed_form(COEFF_B)[1]
    assert both[1] == pytest.approx(fy, rel=1e-9)
    np.testing.assert_allclose(both, a + b, rtol=1e-12, atol=0)


def test_overlay_histories_survive_a_restart(make_lmp, tmp_path):
    coeffs = f"pair_coeff 1 1 ice/contact 1 {COEFF_A}\npair_coeff 1 1 ice/contact 2 {COEFF_B}\n"
    pair = "pair_style hybrid/overlay ice/contact ice/contact\n" + coeffs
    straight = force_on_first(make_lmp(), pair, steps=2 * NSTEP)
    lmp = make_lmp()
    force_on_first(lmp, pair)
    restart = tmp_path / "overlay.restart"
    lmp.command(f"write_restart {restart}")
    # hybrid styles keep their sub-styles' settings in a restart file, not their coefficients
    lmp.commands_string(f"clear\nnewton off\nread_restart {restart}\ncomm_modify vel yes\n{coeffs}run {NSTEP}\n")
    ids = np.asarray(lmp.numpy.extract_atom("id"))
    resumed = np.array(lmp.numpy.extract_atom("f")[list(ids).index(1)], dtype=float)
    np.testing.assert_allclose(resumed, straight, rtol=1e-12, atol=0)


def test_hybrid_with_another_style_keeps_one_history(lmp):
    """One ice/contact under hybrid/overlay with a style without history: as the single style."""
    f = force_on_first(lmp, "pair_style hybrid/overlay ice/contact zero 1.0\n"
                            f"pair_coeff 1 1 ice/contact {COEFF_A}\npair_coeff 1 1 zero\n")
    fx, fy = closed_form(COEFF_A)
    assert f[0] == pytest.approx(fx, rel=1e-9) and f[1] == pytest.approx(fy, rel=1e-9)


# ---- data files hold no contact history ----

def test_write_data_warns_that_the_history_is_lost(make_lmp, tmp_path):
    log = tmp_path / "log.lammps"
    lmp = make_lmp("-log", str(log))
    force_on_first(lmp, f"pair_style ice/contact\npair_coeff 1 1 {COEFF_A}\n", steps=10)
    lmp.command(f"write_data {tmp_path / 'two.data'}")
    lmp.flush_buffers()
    text = log.read_text()
    assert "WARNING: Pair style ice/contact: write_data does not store the contact history" in text
    assert "use write_restart" in text
