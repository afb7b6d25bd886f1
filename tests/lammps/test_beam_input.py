"""bond_style ice/beam, its computes and fix: every malformed command is an error naming the style
and the argument."""

import pytest

from beam_util import chain_deck
from conftest import lammps_error

PRE = """
units si
atom_style bpm/sphere
newton on off
comm_modify vel yes
region box block 0 4 0 4 0 4
create_box 1 box bond/types 1 extra/bond/per/atom 2
"""


@pytest.mark.parametrize("coeff,text", [
    ("1 1e9 0.3 1e6 1e6", "needs 6 arguments"),
    ("1 1e9", "needs 6 arguments"),
    ("1 0 0.3 1e6 1e6 0.1", "Young's modulus E must be > 0"),
    ("1 -1 0.3 1e6 1e6 0.1", "Young's modulus E must be > 0"),
    ("1 1e9 0.5 1e6 1e6 0.1", "Poisson ratio nu must lie in (-1, 0.5)"),
    ("1 1e9 -1 1e6 1e6 0.1", "Poisson ratio nu must lie in (-1, 0.5)"),
    ("1 1e9 0.3 -1e6 1e6 0.1", "tensile strength sigma_t must be > 0"),
    ("1 1e9 0.3 1e6 -1 0.1", "shear strength tau_s must be > 0"),
    ("1 1e9 0.3 1e6 1e6 -0.1", "damping ratio zeta must be >= 0"),
    ("1 1e9 0.3 1e6 1e6 0.1 extra", "unknown bond_coeff keyword 'extra'"),
    ("1 1e9 0.3 1e6 1e6 0.1 section", "'section' needs"),
    ("1 1e9 0.3 1e6 1e6 0.1 section circle", "needs a radius"),
    ("1 1e9 0.3 1e6 1e6 0.1 section circle -1", "radius must be > 0"),
    ("1 1e9 0.3 1e6 1e6 0.1 section rect 1", "needs a width W and a height H"),
    ("1 1e9 0.3 1e6 1e6 0.1 section rect 1 0", "W and H must be > 0"),
    ("1 1e9 0.3 1e6 1e6 0.1 section hexagon 1", "section must be 'circle R' or 'rect W H'"),
    ("2 1e9 0.3 1e6 1e6 0.1", "Numeric index 2 is out of bounds"),
    ("1 stiff 0.3 1e6 1e6 0.1", "Young's modulus E (bond_coeff 1 arg 2) must be a number, got 'stiff'"),
    ("1 nan 0.3 1e6 1e6 0.1", "Young's modulus E (bond_coeff 1 arg 2) must be a number, got 'nan'"),
    ("1 1e9 inf 1e6 1e6 0.1", "Poisson ratio nu (bond_coeff 1 arg 3) must be a number, got 'inf'"),
    ("1 1e400 0.3 1e6 1e6 0.1", "Young's modulus E (bond_coeff 1 arg 2) must be a finite number within the range"),
    ("1 1e9 1e-400 1e6 1e6 0.1", "Poisson ratio nu (bond_coeff 1 arg 3) must be a finite number within"),
    ("1 1e9 0.3 1e999 1e6 0.1", "tensile strength sigma_t (bond_coeff 1 arg 4) must be a finite number within"),
    ("1 1e9 0.3 1e6 -1e400 0.1", "shear strength tau_s (bond_coeff 1 arg 5) must be a finite number within"),
    ("1 1e9 0.3 1e6 1e6 1e-999", "damping ratio zeta (bond_coeff 1 arg 6) must be a finite number within"),
    ("1 1e9 0.3 1e6 1e6 0.1 section circle 1e400", "section circle radius R must be a finite number within"),
    ("1 1e9 0.3 1e6 1e6 0.1 section rect 1 wide", "section rect height H must be a number, got 'wide'"),
])
def test_bad_bond_coeff(lmp, coeff, text):
    msg = lammps_error(lmp, PRE + f"bond_style ice/beam\nbond_coeff {coeff}\n")
    assert text in msg
    if "out of bounds" not in text:
        assert "ice/beam" in msg


@pytest.mark.parametrize("args,text", [
    ("break", "keyword 'break' needs 1 value"),
    ("break maybe", "keyword break must be yes or no, got 'maybe'"),
    ("timoshenko 2", "keyword timoshenko must be yes or no, got '2'"),
    ("dtcheck sure", "keyword dtcheck must be yes or no, got 'sure'"),
    ("simd fast", "keyword simd must be yes or no, got 'fast'"),
    ("up 0 0 1e400", "keyword up value 3 must be a finite number within the range of a double"),
    ("up 0 nan 1", "keyword up value 2 must be a number, got 'nan'"),
    ("timoshenko", "keyword 'timoshenko' needs"),
    ("dtcheck", "keyword 'dtcheck' needs"),
    ("inertia cube", "inertia must be 'sphere' or 'disc'"),
    ("up 0 0", "keyword 'up' needs 3 value"),
    ("up 0 0 0", "'up' vector must not be zero"),
    ("sideways yes", "unknown keyword 'sideways'"),
    ("simd", "keyword 'simd' needs"),
])
def test_bad_bond_style(lmp, args, text):
    msg = lammps_error(lmp, PRE + f"bond_style ice/beam {args}\n")
    assert "Bond style ice/beam" in msg and text in msg


# IceDEM's parameters and defaults are SI: every style, fix and compute refuses other units
@pytest.mark.parametrize("units", ["metal", "lj", "real", "cgs"])
@pytest.mark.parametrize("command,style", [
    ("bond_style ice/beam", "Bond style ice/beam"),
    ("compute c all ice/timestep", "Compute ice/timestep"),
    ("compute c all ice/beam/local", "Compute ice/beam/local"),
    ("fix f all ice/beam/breaks", "Fix ice/beam/breaks"),
])
def test_units_other_than_si_are_refused(lmp, units, command, style):
    msg = lammps_error(lmp, PRE.replace("units si", f"units {units}") + command + "\n")
    assert f"{style} requires 'units si'" in msg and f"got 'units {units}'" in msg


def test_units_changed_after_bond_style_are_refused(lmp):
    """bond_style may come before the box, and so before the units command: the run checks again."""
    msg = lammps_error(lmp, "units si\natom_style bpm/sphere\nbond_style ice/beam\n" +
                       PRE.replace("units si", "units metal").replace("atom_style bpm/sphere\n", "") +
                       "create_atoms 1 single 1 1 1\nbond_coeff 1 1e9 0.3 1e6 1e6 0.0\nrun 0\n")
    assert "Bond style ice/beam requires 'units si'" in msg and "got 'units metal'" in msg


def critical_step_2d(make_lmp, style_args):
    lmp = make_lmp()
    lmp.commands_string(chain_deck(5, 2, style_args=style_args, coeff="1e6 1e6 0.2") +
                        "compute dtc all ice/timestep\nrun 0\n")
    return lmp.extract_compute("dtc", 0, 0)


def test_2d_critical_step_without_inertia_keyword_holds_for_either_integrator(make_lmp):
    """In 2d the integrator's disc keyword is not visible to the style: without keyword inertia
    the time-step check takes the sphere inertia (2/5 m r^2), whose critical step is the smaller,
    so it holds under fix nve/bpm/sphere with or without disc."""
    sphere = critical_step_2d(make_lmp, "break no inertia sphere")
    disc = critical_step_2d(make_lmp, "break no inertia disc")
    default = critical_step_2d(make_lmp, "break no")
    assert sphere < disc
    assert default == sphere


def test_wrong_atom_style(lmp):
    msg = lammps_error(lmp, """
units si
atom_style bond
region box block 0 4 0 4 0 4
create_box 1 box bond/types 1 extra/bond/per/atom 2
create_atoms 1 single 1 1 1
create_atoms 1 single 2 1 1
mass 1 1.0
bond_style ice/beam
bond_coeff 1 1e9 0.3 1e6 1e6 0.0
create_bonds single/bond 1 1 2
run 0
""")
    assert "requires atom_style bpm/sphere" in msg


def test_damping_needs_ghost_velocities(lmp):
    msg = lammps_error(lmp, chain_deck(3, 3, coeff="1e6 1e6 0.2", comm_vel=False) + "run 0\n")
    assert "comm_modify vel yes" in msg


def test_no_damping_needs_no_ghost_velocities(lmp):
    lmp.commands_string(chain_deck(3, 3, coeff="1e6 1e6 0.0", comm_vel=False) + "run 0\n")


def test_newton_bond_on_with_breaking_refused(lmp):
    msg = lammps_error(lmp, chain_deck(3, 3, style_args="break yes", newton_bond="on") + "run 0\n")
    assert "requires newton_bond off" in msg


def test_newton_bond_on_without_breaking_runs(lmp):
    """break no with newton_bond on is allowed: one owner computes each bond."""
    lmp.commands_string(chain_deck(3, 3, style_args="break no", newton_bond="on") + "run 10\n")


@pytest.mark.parametrize("cmd,text", [
    ("compute c all ice/timestep 1", "Compute ice/timestep takes no argument but the keyword"),
    ("compute c all ice/beam/local x", "Compute ice/beam/local takes no arguments"),
    ("fix f all ice/beam/breaks 3", "Fix ice/beam/breaks takes no arguments"),
])
def test_bad_outputs(lmp, cmd, text):
    assert text in lammps_error(lmp, PRE + cmd + "\n")


@pytest.mark.parametrize("cmd,text", [
    ("compute c all ice/timestep", "Compute ice/timestep c needs bond_style ice/beam"),
    ("compute c all ice/beam/local", "Compute ice/beam/local c needs bond_style ice/beam"),
    ("fix f all ice/beam/breaks", "Fix ice/beam/breaks f needs bond_style ice/beam"),
])
def test_outputs_need_ice_beam(lmp, cmd, text):
    deck = PRE + "create_atoms 1 single 1 1 1\nbond_style zero\nbond_coeff *\n" + cmd + "\nrun 0\n"
    assert text in lammps_error(lmp, deck)


def test_reordered_bond_list_is_detected(make_lmp, tmp_path):
    """delete_bonds ... remove compacts an atom's bond list, so a slot may then hold another
    bond's stored state: the style notices (each slot carries its two atom IDs), warns, and sets
    those bonds up afresh; the remaining bonds of a chain at rest carry no energy."""
    log = tmp_path / "log.lammps"
    lmp = make_lmp("-log", str(log))
    lmp.commands_string(chain_deck(4, 3, style_args="break no"))
    lmp.commands_string("set atom 3 x 2.001\nrun 0\ngroup two id 2 3\n"
                        "delete_bonds two bond 1 remove special\nrun 0\n")
    assert lmp.extract_global("nbonds") == 2
    assert "held the state of another bond" in log.read_text()
    assert abs(lmp.get_thermo("pe")) < 1e-9


def test_timestep_compute_before_any_run(lmp):
    """compute ice/timestep needs the bonds set up by a run: asked before, LAMMPS says so."""
    lmp.commands_string(chain_deck(3, 3) + "compute dtc all ice/timestep\n")
    msg = lammps_error(lmp, 'print "$(c_dtc)"\n')
    assert "before initialization by a run" in msg


def test_breaking_with_excluded_pairs_warns(make_lmp, tmp_path):
    """break yes with special_bonds lj 0: a broken bond's pair would never touch again; the
    style warns at the run (not during create_bonds, which needs those weights)."""
    log = tmp_path / "log.lammps"
    lmp = make_lmp("-log", str(log))
    deck = chain_deck(3, 3, style_args="break yes")
    lmp.commands_string(deck)
    assert "special_bonds lj/coul 1-2 weights are not 1" not in log.read_text()
    lmp.commands_string("special_bonds lj 0 1 1 coul 0 1 1\nrun 0\n")
    assert "special_bonds lj/coul 1-2 weights are not 1" in log.read_text()


def test_simd_no_gives_the_same_physics(make_lmp):
    """The AVX2+FMA build of the bond loop (chosen at init where every rank has it) and the
    baseline one ('simd no') differ by rounding only: a bent, damped chain after 200 steps has
    the same energy to 1e-9 relative."""
    energies = []
    for simd in ("yes", "no"):
        lmp = make_lmp()
        lmp.commands_string(chain_deck(6, 3, style_args=f"break yes simd {simd}", coeff="1e9 1e9 0.2"))
        lmp.commands_string("variable vz atom 0.01*sin(3.7*id)\nvelocity all set 0 0 v_vz\n"
                            "timestep 1e-5\nrun 200\n")
        energies.append(lmp.get_thermo("pe"))
    assert energies[0] > 0
    assert energies[1] == pytest.approx(energies[0], rel=1e-9)
