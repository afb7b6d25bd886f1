"""pair_style ice/floe: every malformed input stops with an error that names the style and the
argument; hybrid/overlay instances keep separate contact histories; write_data warns that the
history (with the failed state) is not in data files."""

import math

import numpy as np
import pytest

from conftest import lammps_error
from contact_util import header

STYLE = "Pair style ice/floe"
R, H, RHO_I = 50.0, 1.0, 900.0
HYDRO = "rho_w 1025 rho_i 900 g 9.81"
COEFF = "1e9 0.3 0.5 0 0"    # K_Ic = 0: no failure, the contact stays elastic


def scene(dimension=2, thickness=True, extra=""):
    """Two floes (r = 50 m, h = 1 m) overlapping by 0.1 m, floe 1 sliding along y at 1 cm/s."""
    box = "-300 300 -300 300 -1 1" if dimension == 2 else "-300 300 -300 300 -300 300"
    text = header(dimension=dimension, boundary="f f p" if dimension == 2 else "f f f", box=box, extra=extra)
    if thickness:
        text += "fix th all property/atom d_thickness ghost yes\n"
    text += f"""
create_atoms 1 single 0 0 0
create_atoms 1 single {2 * R - 0.1} 0 0
set type 1 diameter {2 * R}
set type 1 mass {RHO_I * math.pi * R * R * H}
set atom 1 vx 0.0 vy 0.01 vz 0.0
timestep 0.01
"""
    if thickness:
        text += f"set type 1 d_thickness {H}\n"
    return text


@pytest.mark.parametrize("args,text", [
    ("", "needs the hydrostatic parameters of the post-failure slip surface"),
    ("rho_w 1025 rho_i 900", "needs the hydrostatic parameters"),
    ("rho_w 1025 rho_i 1100 g 9.81", "ice density rho_i = 1100 must be below the water density rho_w = 1025"),
    ("rho_w -1025 rho_i 900 g 9.81", "rho_w must be > 0, got -1025"),
    ("rho_w 1025 rho_i 900 g 0", "g must be > 0, got 0"),
    ("rho_w 1025 rho_i 900 g", "keyword 'g' needs a value"),
    ("rho_w 1025 rho_i 900 g 9.81 depth 2", "unknown keyword 'depth'"),
    ("rho_w nan rho_i 900 g 9.81", "rho_w must be a number, got 'nan'"),
    ("rho_w 1025 rho_i inf g 9.81", "rho_i must be a number, got 'inf'"),
    ("rho_w 1e400 rho_i 900 g 9.81", "rho_w must be a finite number within the range of a double"),
    ("rho_w 1025 rho_i 900 g 1e-400", "g must be a finite number within the range of a double"),
    (HYDRO + " ridging maybe", "keyword ridging must be yes or no, got 'maybe'"),
    (HYDRO + " heal -1", "heal time tau must be >= 0"),
    (HYDRO + " soften sometimes", "keyword soften must be yes or no, got 'sometimes'"),
    (HYDRO + " exponent 0", "failure exponent must be > 0, got 0"),
    (HYDRO + " exponent big", "failure exponent must be a number, got 'big'"),
    (HYDRO + " width -3", "contact width must be > 0 m, got -3"),
    (HYDRO + " width", "keyword 'width' needs a value"),
    (HYDRO + " heal 1e400", "heal time tau must be a finite number within the range of a double"),
    (HYDRO + " heal soon", "heal time tau must be a number, got 'soon'"),
    (HYDRO + " maxpartner 0", "maxpartner must be in [1, 1000], got 0"),
    (HYDRO + " maxpartner 2.5", "keyword maxpartner must be an integer, got '2.5'"),
    (HYDRO + " dtcheck perhaps", "keyword dtcheck must be yes or no, got 'perhaps'"),
])
def test_bad_pair_style(lmp, args, text):
    lmp.commands_string(scene())
    msg = lammps_error(lmp, f"pair_style ice/floe {args}\n")
    assert STYLE in msg and text in msg, msg


@pytest.mark.parametrize("coeff,text", [
    ("1 1 1e9 0.3 0.5 1e6", "pair_coeff needs 7 arguments 'I J E nu mu K_Ic zeta', got 6"),
    ("1 1 0 0.3 0.5 1e6 0", "Young's modulus E must be > 0"),
    ("1 1 1e9 0.3 0.5 -1 0", "fracture toughness K_Ic must be >= 0"),
    ("1 1 1e9 0.3 0.5 1e400 0", "fracture toughness K_Ic (pair_coeff arg 6) must be a finite number within"),
    ("1 1 1e9 0.3 0.5 1e6 nan", "damping ratio zeta (pair_coeff arg 7) must be a number, got 'nan'"),
    ("1 1 1e9 0.3 0.5 1e6 1", "damping ratio zeta must be in [0, 1), got 1"),
])
def test_bad_pair_coeff(lmp, coeff, text):
    lmp.commands_string(scene() + f"pair_style ice/floe {HYDRO}\n")
    msg = lammps_error(lmp, f"pair_coeff {coeff}\n")
    assert STYLE in msg and text in msg, msg


def run_floes(lmp, deck, pair=f"pair_style ice/floe {HYDRO}\npair_coeff 1 1 {COEFF}\n", steps=0):
    lmp.commands_string(deck)
    return lammps_error(lmp, pair + f"run {steps}\n")


def test_3d_is_refused(lmp):
    msg = run_floes(lmp, scene(dimension=3))
    assert STYLE in msg and "is for 2D runs only" in msg


def test_thickness_property_required(lmp):
    msg = run_floes(lmp, scene(thickness=False))
    assert STYLE in msg and "d_thickness" in msg and "property/atom" in msg


def test_zero_thickness_refused(lmp):
    msg = run_floes(lmp, scene() + "set atom 2 d_thickness 0\n")
    assert STYLE in msg and "atom 2 has thickness 0" in msg


def test_newton_pair_on_refused(lmp):
    msg = run_floes(lmp, scene().replace("newton off", "newton on"))
    assert STYLE in msg and "requires newton_pair off" in msg


def test_ghost_velocities_required(lmp):
    msg = run_floes(lmp, scene().replace("comm_modify vel yes", "comm_modify vel no"))
    assert STYLE in msg and "comm_modify vel yes" in msg


def test_wrong_atom_style(lmp):
    deck = header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1").replace(
        "atom_style sphere", "atom_style atomic") + "create_atoms 1 single 0 0 0\nmass 1 1.0\n"
    msg = run_floes(lmp, deck)
    assert STYLE in msg and "requires per-atom radius, mass, omega and torque" in msg


@pytest.mark.parametrize("units", ["metal", "lj", "real", "cgs"])
def test_units_other_than_si_are_refused(lmp, units):
    lmp.commands_string(scene().replace("units si", f"units {units}"))
    msg = lammps_error(lmp, f"pair_style ice/floe {HYDRO}\n")
    assert f"{STYLE} requires 'units si'" in msg and f"got 'units {units}'" in msg


# ---- ridging changes radii: it needs the disc integrator ----

@pytest.mark.parametrize("integrator", ["", "fix 1 all nve\n"])
def test_ridging_without_nve_sphere_is_refused(lmp, integrator):
    msg = run_floes(lmp, scene() + integrator,
                    pair=f"pair_style ice/floe {HYDRO} ridging yes\npair_coeff 1 1 {COEFF}\n")
    assert STYLE in msg and "ridging yes" in msg and "nve/sphere disc" in msg, msg


def test_ridging_with_nve_sphere_disc_runs(lmp):
    lmp.commands_string(scene() + "fix 1 all nve/sphere disc\n"
                        f"pair_style ice/floe {HYDRO} ridging yes\npair_coeff 1 1 {COEFF}\nrun 1\n")


# ---- hybrid/overlay instances keep separate histories ----

def force_on_first(lmp, pair_lines, steps=100):
    lmp.commands_string(scene() + pair_lines + f"run {steps}\n")
    ids = list(np.asarray(lmp.numpy.extract_atom("id")))
    return np.array(lmp.numpy.extract_atom("f")[ids.index(1)], dtype=float)


def test_two_identical_overlays_give_twice_the_force(make_lmp):
    single = force_on_first(make_lmp(), f"pair_style ice/floe {HYDRO}\npair_coeff 1 1 {COEFF}\n")
    double = force_on_first(make_lmp(), f"pair_style hybrid/overlay ice/floe {HYDRO} ice/floe {HYDRO}\n"
                            f"pair_coeff 1 1 ice/floe 1 {COEFF}\npair_coeff 1 1 ice/floe 2 {COEFF}\n")
    # k_t = k_n 2(1 - nu)/(2 - nu) with k_n = E h; the spring has grown by N dt v_t = 0.01 m
    kt = 1e9 * H * 2 * 0.7 / 1.7
    assert single[1] == pytest.approx(-kt * 100 * 0.01 * 0.01, rel=1e-9)
    np.testing.assert_allclose(double, 2 * single, rtol=1e-12, atol=0)


def test_write_data_warns_that_the_history_is_lost(make_lmp, tmp_path):
    log = tmp_path / "log.lammps"
    lmp = make_lmp("-log", str(log))
    force_on_first(lmp, f"pair_style ice/floe {HYDRO}\npair_coeff 1 1 {COEFF}\n", steps=10)
    lmp.command(f"write_data {tmp_path / 'floes.data'}")
    lmp.flush_buffers()
    text = log.read_text()
    assert "WARNING: Pair style ice/floe: write_data does not store the contact history" in text
    assert "failed and sliding state" in text and "use write_restart" in text
