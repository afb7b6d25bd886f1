"""Bad input to fix ice/buoyancy: each gives a LAMMPS error that names the fix, the argument and,
for a variable, the variable; and the rule by which the fix takes g."""

import pytest

import float_util as fu
from conftest import lammps_error

SPHERE_3D = fu.box(3) + fu.add_particle(3, 1, (0.0, 0.0, 0.0), 0.5, 900.0) + fu.BAD_VARIABLES
SPHERE_2D = fu.box(2) + fu.add_particle(2, 1, (0.0, 0.0, 0.0), 0.5, 900.0) + fu.BAD_VARIABLES
RUN = "\nfix nve all nve/sphere\nrun 0\n"
RUN2 = "\nfix nve all nve/sphere\nrun 2\n"
STYLE = "Fix ice/buoyancy"

CASES = [
    # (scene, command, words the error must contain besides the style)
    (SPHERE_3D, "fix b all ice/buoyancy", ["missing argument", "rho_w level", "got 0"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000", ["missing argument", "rho_w level", "got 1"]),
    (SPHERE_3D, "fix b all ice/buoyancy -1000 0", ["rho_w", "must be > 0", "-1000"]),
    (SPHERE_3D, "fix b all ice/buoyancy 0 0", ["rho_w", "must be > 0"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 g -9.81", ["keyword g", ">= 0"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 gravity 9.81", ["unknown keyword", "gravity"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 g", ["keyword g needs 1 value(s)"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 axis", ["keyword axis needs 1 value(s) (y or z)"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 axis x", ["axis", "y or z", "'x'"]),
    (SPHERE_2D, "fix b all ice/buoyancy 1000 0 axis z", ["axis z", "2d"]),
    (SPHERE_3D, "fix b all ice/buoyancy water 0", ["rho_w", "number or v_name", "'water'"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 nan", ["water level (arg 5)", "number or v_name", "'nan'"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 inf", ["water level (arg 5)", "number or v_name", "'inf'"]),
    (SPHERE_3D, "fix b all ice/buoyancy v_ 0", ["rho_w", "variable name"]),
    # out-of-range literals: a named error, not a bare 'stod' exception
    (SPHERE_3D, "fix b all ice/buoyancy 1e400 0", ["rho_w (arg 4)", "within the range of a double", "'1e400'"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 -1e400", ["water level (arg 5)", "range of a double", "'-1e400'"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 1e-400", ["water level (arg 5)", "range of a double", "'1e-400'"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 g 1e400", ["keyword g", "range of a double", "'1e400'"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 g 1e-400", ["keyword g", "range of a double", "'1e-400'"]),
    # variables
    (SPHERE_3D, "fix b all ice/buoyancy v_rho 0" + RUN, ["variable rho", "does not exist"]),
    (SPHERE_3D, "variable s string abc\nfix b all ice/buoyancy 1000 v_s" + RUN, ["variable s", "not equal-style"]),
    (SPHERE_3D, "fix b all ice/buoyancy v_hh 0" + RUN, ["rho_w", "must be > 0", "variable hh"]),
    # NaN or inf from a variable stops the run, naming the argument and the variable
    (SPHERE_3D, "fix b all ice/buoyancy 1000 v_nan" + RUN2,
     ["water level (arg 5)", "must be a finite number", "nan", "variable nan"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 v_inf" + RUN2,
     ["water level (arg 5)", "must be a finite number", "inf", "variable inf"]),
    (SPHERE_3D, "fix b all ice/buoyancy v_inf 0" + RUN2, ["rho_w", "must be a finite number", "variable inf"]),
    (SPHERE_3D, "fix b all ice/buoyancy 1000 0 g v_nan" + RUN2, ["keyword g", "finite", "variable nan"]),
]
for tail, words in fu.BAD_SHAPE_CASES:
    CASES.append((SPHERE_3D, "fix f all ice/buoyancy 1000 0 " + tail, words))


@pytest.mark.parametrize("scene,command,words", CASES, ids=[c[1].replace("\n", " ")[:50] for c in CASES])
def test_bad_input_names_the_problem(lmp, scene, command, words):
    lmp.commands_string(scene)
    message = lammps_error(lmp, command)
    for word in [STYLE] + words:
        assert word in message, f"{word!r} not in {message!r}"


def test_atom_style_without_radius(lmp):
    fu.assert_refuses_atoms_without_radius(lmp, "fix f all ice/buoyancy 1000 0", STYLE)


@pytest.mark.parametrize("units", fu.OTHER_UNITS)
def test_units_other_than_si_are_refused(lmp, units):
    fu.assert_refuses_units(lmp, units, "fix f all ice/buoyancy 1000 0", STYLE)


# ---- g: the keyword g, else fix gravity, else 9.81 with a warning ----

def buoyant_force(lmp, deck):
    """Run 0 on a half-submerged sphere (r = 0.5 m at the level 0): the fix's buoyant force."""
    lmp.commands_string(fu.box(3) + fu.add_particle(3, 1, (0.0, 0.0, 0.0), 0.5, 900.0) + deck +
                        "\nfix nve all nve/sphere\nrun 0\n")
    return lmp.extract_fix("b", 0, 1, 0)


HALF_SPHERE = 0.5 * 4.0 / 3.0 * 3.141592653589793 * 0.5 ** 3


@pytest.mark.parametrize("order", ["gravity first", "gravity after"])
def test_g_is_taken_from_fix_gravity(lmp, order):
    """Without keyword g the fix uses the g of fix gravity, defined before it or after it."""
    grav, buoy = "fix g all gravity 1.62 vector 0 0 -1", "fix b all ice/buoyancy 1000 0"
    deck = f"{grav}\n{buoy}" if order == "gravity first" else f"{buoy}\n{grav}"
    assert buoyant_force(lmp, deck) == pytest.approx(1000.0 * 1.62 * HALF_SPHERE, rel=1e-12)


def test_g_from_fix_gravity_in_2d(lmp):
    lmp.commands_string(fu.box(2) + fu.add_particle(2, 1, (0.0, 0.0, 0.0), 0.5, 900.0) +
                        "fix g all gravity 3.7 vector 0 -1 0\nfix b all ice/buoyancy 1000 0\n" + fu.integrator(2) +
                        "run 0\n")
    half_disc = 0.5 * 3.141592653589793 * 0.25
    assert lmp.extract_fix("b", 0, 1, 0) == pytest.approx(1000.0 * 3.7 * half_disc, rel=1e-12)


def test_same_g_in_keyword_and_fix_gravity_is_accepted(lmp):
    assert buoyant_force(lmp, "fix g all gravity 1.62 vector 0 0 -1\nfix b all ice/buoyancy 1000 0 g 1.62") == \
        pytest.approx(1000.0 * 1.62 * HALF_SPHERE, rel=1e-12)


def test_keyword_g_differing_from_fix_gravity_is_refused(lmp):
    lmp.commands_string(fu.box(3) + fu.add_particle(3, 1, (0.0, 0.0, 0.0), 0.5, 900.0))
    message = lammps_error(lmp, "fix b all ice/buoyancy 1000 0 g 9.81\nfix g all gravity 1.62 vector 0 0 -1\n" + RUN)
    for word in [STYLE, "keyword g = 9.81 differs from g = 1.62 of fix gravity g"]:
        assert word in message, message


def test_fix_gravity_across_the_axis_is_refused(lmp):
    lmp.commands_string(fu.box(3) + fu.add_particle(3, 1, (0.0, 0.0, 0.0), 0.5, 900.0))
    message = lammps_error(lmp, "fix b all ice/buoyancy 1000 0\nfix g all gravity 9.81 vector 1 0 -1\n" + RUN)
    for word in [STYLE, "fix gravity g accelerates along", "not along -z", "keyword g"]:
        assert word in message, message


def test_without_fix_gravity_g_is_9_81_with_a_warning(make_lmp, tmp_path):
    log = tmp_path / "log.lammps"
    lmp = make_lmp("-log", str(log))
    assert buoyant_force(lmp, "fix b all ice/buoyancy 1000 0") == pytest.approx(1000.0 * 9.81 * HALF_SPHERE,
                                                                                 rel=1e-12)
    text = log.read_text()
    assert "WARNING: Fix ice/buoyancy b: no fix gravity and no keyword g: using g = 9.81 m/s^2" in text
    lmp.command("run 0")
    assert log.read_text().count("no fix gravity and no keyword g") == 1    # once, not every run


def test_keyword_g_without_fix_gravity_gives_no_warning(make_lmp, tmp_path):
    log = tmp_path / "log.lammps"
    lmp = make_lmp("-log", str(log))
    assert buoyant_force(lmp, "fix b all ice/buoyancy 1000 0 g 2.5") == pytest.approx(1000.0 * 2.5 * HALF_SPHERE,
                                                                                    rel=1e-12)
    assert "no fix gravity" not in log.read_text()
