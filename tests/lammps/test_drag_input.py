"""Bad input to fix ice/drag: each gives a LAMMPS error that names the fix, the argument and, for a
variable, the variable."""

import pytest

import float_util as fu
from conftest import lammps_error

SPHERE_3D = fu.box(3) + fu.add_particle(3, 1, (0.0, 0.0, 0.0), 0.5, 900.0) + fu.BAD_VARIABLES
SPHERE_2D = fu.box(2) + fu.add_particle(2, 1, (0.0, 0.0, 0.0), 0.5, 900.0) + fu.BAD_VARIABLES
RUN = "\nfix nve all nve/sphere\nrun 0\n"
RUN2 = "\nfix nve all nve/sphere\nrun 2\n"
RUN2_2D = "\nfix nve all nve/sphere\nfix e2d all enforce2d\nrun 2\n"
STYLE = "Fix ice/drag"

CASES = [
    # (scene, command, words the error must contain besides the style)
    (SPHERE_3D, "fix d all ice/drag", ["missing argument", "rho_w Cd level", "got 0"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1.0", ["missing argument", "rho_w Cd level", "got 2"]),
    (SPHERE_3D, "fix d all ice/drag 0 1.0 0", ["rho_w", "must be > 0"]),
    (SPHERE_3D, "fix d all ice/drag 1000 -0.5 0", ["Cd", "must be >= 0", "-0.5"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 skin -1", ["skin", "Ch", ">= 0"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 rotational -2", ["rotational", "Cr", ">= 0"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 air -1.3 1 0 0 0", ["air density", ">= 0"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 wind 5 0 0", ["unknown keyword", "wind"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 current 0.5 0", ["current", "needs 3 value"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 air 1.3 1.0 5", ["air", "needs 5 value"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 skin", ["skin", "needs 1 value"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 axis w", ["axis", "y or z", "'w'"]),
    (SPHERE_2D, "fix d all ice/drag 1000 1 0 axis z", ["axis z", "2d"]),
    (SPHERE_2D, "fix d all ice/drag 1000 1 0 current 0.5 0 0.1", ["current uz must be 0", "2d"]),
    (SPHERE_2D, "fix d all ice/drag 1000 1 0 air 1.3 1 5 0 0.1", ["wind wz must be 0", "2d"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 current v_ 0 0", ["current ux", "variable name"]),
    (SPHERE_3D, "fix d all ice/drag 1000 nan 0", ["Cd (arg 5)", "number or v_name", "'nan'"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 inf", ["water level (arg 6)", "number or v_name", "'inf'"]),
    # out-of-range literals: a named error, not a bare 'stod' exception
    (SPHERE_3D, "fix d all ice/drag 1e400 1 0", ["rho_w (arg 4)", "range of a double", "'1e400'"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1e-400 0", ["Cd (arg 5)", "range of a double", "'1e-400'"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 1e400", ["water level (arg 6)", "range of a double"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 current 1e999 0 0", ["current ux", "range of a double", "'1e999'"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 air 1.3 1 0 0 -1e400", ["wind wz", "range of a double"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 skin 1e-999", ["skin drag coefficient Ch", "range of a double"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 rotational 1e400", ["rotational drag coefficient Cr",
                                                                 "range of a double"]),
    # variables
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 current v_nope 0 0" + RUN,
     ["variable nope", "current ux", "does not exist"]),
    (SPHERE_3D, "variable cd equal -1\nfix d all ice/drag 1000 v_cd 0" + RUN, ["Cd", "must be >= 0", "variable cd"]),
    # NaN or inf from a variable stops the run, naming the argument and the variable
    (SPHERE_3D, "fix d all ice/drag 1000 1 v_nan" + RUN2,
     ["water level (arg 6)", "must be a finite number", "nan", "variable nan"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 v_inf" + RUN2, ["water level (arg 6)", "finite", "variable inf"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 current 0 v_nan 0" + RUN2, ["current uy", "finite", "variable nan"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 current v_inf 0 0" + RUN2, ["current ux", "finite", "variable inf"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 air 1.3 1 v_nan 0 0" + RUN2, ["wind wx", "finite", "variable nan"]),
    (SPHERE_3D, "fix d all ice/drag 1000 1 0 air 1.3 1 0 0 v_inf" + RUN2, ["wind wz", "finite", "variable inf"]),
    (SPHERE_3D, "fix d all ice/drag 1000 v_nan 0" + RUN2, ["Cd (arg 5)", "finite", "variable nan"]),
    # in 2d a variable must give 0 along z, as a constant must
    (SPHERE_2D, "variable wz equal 0.1\nfix d all ice/drag 1000 1 0 air 1.3 1 5 0 v_wz" + RUN2_2D,
     ["wind wz must be 0 in a 2d simulation", "got 0.1", "variable wz"]),
    (SPHERE_2D, "variable uz equal -0.2\nfix d all ice/drag 1000 1 0 current 0 0 v_uz" + RUN2_2D,
     ["current uz must be 0 in a 2d simulation", "got -0.2", "variable uz"]),
]
for tail, words in fu.BAD_SHAPE_CASES:
    CASES.append((SPHERE_3D, "fix f all ice/drag 1000 1 0 " + tail, words))


@pytest.mark.parametrize("scene,command,words", CASES, ids=[c[1].replace("\n", " ")[:50] for c in CASES])
def test_bad_input_names_the_problem(lmp, scene, command, words):
    lmp.commands_string(scene)
    message = lammps_error(lmp, command)
    for word in [STYLE] + words:
        assert word in message, f"{word!r} not in {message!r}"


def test_zero_variable_wz_in_2d_runs(lmp):
    lmp.commands_string(SPHERE_2D + "variable wz equal 0\nfix d all ice/drag 1000 1 0 air 1.3 1 5 0 v_wz" + RUN2_2D)


def test_atom_style_without_radius(lmp):
    fu.assert_refuses_atoms_without_radius(lmp, "fix f all ice/drag 1000 1 0", STYLE)


@pytest.mark.parametrize("units", fu.OTHER_UNITS)
def test_units_other_than_si_are_refused(lmp, units):
    fu.assert_refuses_units(lmp, units, "fix f all ice/drag 1000 1 0", STYLE)


# ---- ice/drag and ice/buoyancy on the same atoms describe one body ----

@pytest.mark.parametrize("buoy_shape,drag_shape", [
    ("", "shape column 0.5 900"),
    ("shape column 0.5 900", ""),
    ("shape column 0.5 900", "shape column 0.6 900"),
    ("shape column 0.5 900", "shape column 0.5 v_rho"),
    ("shape column v_hh 900", "shape column 0.5 900"),
])
def test_shape_differing_from_buoyancy_is_refused(lmp, buoy_shape, drag_shape):
    lmp.commands_string(SPHERE_3D + "variable rho equal 917\nvariable hh equal 0.6\n")
    message = lammps_error(lmp, f"fix b all ice/buoyancy 1000 0 g 9.81 {buoy_shape}\n"
                                f"fix d all ice/drag 1000 1 0 {drag_shape}" + RUN)
    for word in [STYLE, "keyword shape", "differs from that of fix ice/buoyancy b", "same atoms"]:
        assert word in message, message


@pytest.mark.parametrize("drag_shape", ["shape column 0.5 9e2", "shape column v_h 900", "shape column 0.5 v_rho"])
def test_same_shape_as_buoyancy_runs(lmp, drag_shape):
    """The same H and rho_i, as numbers or variables, in either fix (the drag may come first)."""
    lmp.commands_string(SPHERE_3D + "variable h equal 0.5\nvariable rho equal 900\n"
                        f"fix d all ice/drag 1000 1 0 {drag_shape}\n"
                        "fix b all ice/buoyancy 1000 0 g 9.81 shape column 0.50 v_rho" + RUN)


def test_different_shapes_on_different_atoms_run(lmp):
    lmp.commands_string(SPHERE_3D + fu.add_particle(3, 2, (3.0, 0.0, 0.0), 0.5, 900.0) +
                        "group one id 1\ngroup two id 2\n"
                        "fix b one ice/buoyancy 1000 0 g 9.81 shape column 0.5 900\n"
                        "fix d two ice/drag 1000 1 0" + RUN)
