"""ice/contact: every malformed input stops with an error that names the problem."""

import pytest

from conftest import lammps_error
from contact_util import header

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
    ("1 1 1e7 abc 0.5 0 0.1", "Expected floating point parameter"),
    ("1 3 1e7 0.3 0.5 0 0.1", "Numeric index 3 is out of bounds"),
])
def test_bad_pair_coeff(lmp, coeff, text):
    setup_two(lmp, "pair_style ice/contact\n")
    assert text in lammps_error(lmp, f"pair_coeff {coeff}\n")


@pytest.mark.parametrize("args,text", [
    ("foo 1", "unknown keyword 'foo'"),
    ("rolling", "keyword 'rolling' needs a value mu_r"),
    ("rolling -0.1", "rolling friction mu_r must be >= 0, got -0.1"),
    ("maxpartner 0", "maxpartner must be in [1, 1000], got 0"),
    ("maxpartner 5000", "maxpartner must be in [1, 1000], got 5000"),
    ("maxpartner", "keyword 'maxpartner' needs 1 value(s)"),
    ("dtcheck maybe", "Expected boolean parameter"),
    ("thickness -1", "thickness must be > 0, got -1"),
])
def test_bad_pair_style(lmp, args, text):
    setup_two(lmp)
    assert text in lammps_error(lmp, f"pair_style ice/contact {args}\n")


def test_newton_pair_on_is_refused(lmp):
    lmp.commands_string(header().replace("newton off", "newton on") + TWO)
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert "requires newton_pair off" in msg and "newton off" in msg


def test_ghost_velocities_required(lmp):
    lmp.commands_string(header().replace("comm_modify vel yes", "comm_modify vel no") + TWO)
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert "comm_modify vel yes" in msg


def test_wrong_atom_style(lmp):
    lmp.commands_string(header().replace("atom_style sphere", "atom_style atomic") + """
create_atoms 1 single 0 0 0
mass 1 1.0
""")
    msg = lammps_error(lmp, "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.5 0 0.1\nrun 0\n")
    assert "requires per-atom radius, mass, omega and torque" in msg and "atom_style sphere" in msg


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
