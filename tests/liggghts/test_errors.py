"""Bad input to the water fixes inside LIGGGHTS: a LAMMPS-style error naming the style and the
argument (LIGGGHTS's Error, through src_ice/liggghts/ice_compat.h), never a crash or a quiet default."""

import pytest

from .liggghts_util import run

BOX = """
units {units}
atom_style {atom_style}
atom_modify map array sort 0 0.0
boundary p p m
region box block -5 5 -5 5 -5 5
create_box 1 box
communicate single vel yes cutoff 2.0
pair_style none
create_atoms 1 single 0 0 0 units box
"""

CASES = [
    ("fix b all ice/buoyancy -1000 0.0", ["Fix ice/buoyancy", "water density rho_w (arg 4)", "must be > 0", "-1000"]),
    ("fix b all ice/buoyancy 1000", ["Fix ice/buoyancy: missing argument(s)", "rho_w level", "got 1"]),
    ("fix b all ice/buoyancy 1000 zero", ["water level (arg 5)", "number or v_name", "'zero'"]),
    ("fix b all ice/buoyancy 1000 0.0 gg 9.81", ["Fix ice/buoyancy: unknown keyword 'gg'"]),
    ("fix b all ice/buoyancy 1000 0.0 g", ["keyword g needs 1 value(s)", "got 0"]),
    ("fix b all ice/buoyancy 1000 0.0 shape cube", ["unknown shape 'cube'", "'sphere' or 'column H rho_i'"]),
    ("fix b all ice/buoyancy 1000 0.0 dtcheck maybe", ["keyword dtcheck must be yes or no", "'maybe'"]),
    ("fix b all ice/buoyancy 1000 1e400", ["water level", "finite number within the range of a double"]),
    ("fix b all ice/buoyancy 1000 v_nope\nfix n all nve/sphere\nrun 0",
     ["variable nope", "water level", "does not exist"]),
    ("fix d all ice/drag 1000 -1 0.0", ["Fix ice/drag", "drag coefficient Cd (arg 5)", "must be >= 0", "-1"]),
    ("fix d all ice/drag 1000 1.0 0.0 current 0.3 0", ["keyword current needs 3 value(s)", "ux uy uz"]),
    ("fix d all ice/drag 1000 1.0 0.0 skin", ["keyword skin needs 1 value(s)", "Ch"]),
    ("fix d all ice/drag 1000 1.0 0.0 axis x", ["axis must be y or z", "'x'"]),
    ("fix b all ice/buoyancy 1000 0.0\nfix g all gravity 9.81 vector 1 0 0\nfix n all nve/sphere\nrun 0",
     ["fix gravity g accelerates along (9.81, 0, 0)", "not along -z"]),
    ("fix b all ice/buoyancy 1000 0.0 shape column 0.5 900\nfix d all ice/drag 1000 1 0.0\n"
     "fix n all nve/sphere\nrun 0", ["keyword shape (sphere) differs from that of fix ice/buoyancy b",
                                      "column H = 0.5, rho_i = 900"]),
]

PAIR = "newton off on\npair_style ice/contact\n"    # pair off; bond stays (no change after the box)
CASES += [
    ("pair_style ice/contact rolling -1", ["Pair style ice/contact: rolling friction mu_r must be >= 0, got -1"]),
    ("pair_style ice/contact spin 1", ["Pair style ice/contact: unknown keyword 'spin'"]),
    ("pair_style ice/contact core 0.7", ["core (the crushable overlap", "must be in (0, 0.5), got 0.7"]),
    ("pair_style ice/contact thickness 1", ["keyword thickness", "applies to 2d runs only"]),
    (PAIR + "pair_coeff 1 1 1e7 0.3 0.3 0", ["pair_coeff needs 7 arguments 'I J E nu mu sigma_p zeta', got 6"]),
    (PAIR + "pair_coeff 1 1 1e7 0.7 0.3 0 0.1", ["Poisson ratio nu must be in (-1, 0.5], got 0.7 (pair_coeff arg 4)"]),
    (PAIR + "pair_coeff 1 1 stiff 0.3 0.3 0 0.1", ["Young's modulus E (pair_coeff arg 3) must be a number, got 'stiff'"]),
    ("newton on\npair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.3 0 0.1\nfix n all nve/sphere\nrun 0",
     ["requires newton_pair off", "newton off"]),
    (PAIR + "pair_coeff 1 1 1e9 0.3 0.3 0 0.1\nfix n all nve/sphere\ntimestep 0.1\nrun 1",
     ["timestep 0.1 exceeds the critical contact step", "dtcheck no"]),
    ("pair_style ice/floe rho_w 1025 rho_i 900 g 9.81 ridging yes",
     ["Pair style ice/floe: ridging yes is not available in LIGGGHTS yet", "not ported"]),
    ("pair_style ice/floe rho_w 1025 rho_i 1100 g 9.81", ["rho_i = 1100 must be below the water density rho_w = 1025"]),
    ("pair_style ice/floe rho_w 1025", ["needs the hydrostatic parameters"]),
    ("newton off on\npair_style ice/floe rho_w 1025 rho_i 900 g 9.81\npair_coeff 1 1 1e9 0.3 0.5 2e5 0.3\n"
     "fix n all nve/sphere\nrun 0", ["Pair style ice/floe is for 2D runs only"]),
]


@pytest.mark.parametrize("command,words", CASES, ids=[c[0].split("\n")[0] for c in CASES])
def test_bad_argument_names_style_and_argument(tmp_path, command, words):
    text = BOX.format(units="si", atom_style="sphere") + "set atom 1 diameter 1.0 density 900\n" + command + "\n"
    message = run(None, tmp_path, text=text, expect_fail=True).error()
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"


@pytest.mark.parametrize("fix", ["ice/buoyancy 1000 0.0", "ice/drag 1000 1.0 0.0"])
def test_units_and_atom_style_are_checked(tmp_path, fix):
    style = "Fix " + fix.split()[0]
    message = run(None, tmp_path / "units", text=BOX.format(units="metal", atom_style="sphere") + f"fix w all {fix}\n",
                  expect_fail=True).error()
    assert f"{style} requires 'units si'" in message and "got 'units metal'" in message
    message = run(None, tmp_path / "atomic", text=BOX.format(units="si", atom_style="atomic") + f"fix w all {fix}\n",
                  expect_fail=True).error()
    assert f"{style} requires per-atom radius and mass" in message and "atomic" in message


def test_heave_step_check_stops_a_run(tmp_path):
    text = BOX.format(units="si", atom_style="sphere") + """set atom 1 diameter 1.0 density 900
fix b all ice/buoyancy 1000 0.0
fix g all gravity 9.81 vector 0 0 -1
fix n all nve/sphere
timestep 1.0
run 10
"""
    message = run(None, tmp_path, text=text, expect_fail=True).error()
    assert "timestep 1 exceeds the critical heave step" in message and "dtcheck no" in message
