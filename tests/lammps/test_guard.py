"""fix ice/guard: every watched failure stops the run with the step, the atom and the cause, and
normal runs are not stopped.

- a non-finite force (from a variable) stops at once, with the same step and atom on 1 and 2 ranks;
- a ring of contacts at a step beyond its stability limit stops on runaway kinetic energy, while
  the same ring at a stable step, whose kinetic energy grows a thousandfold from stored energy, runs;
- a light pusher (fix move) that sets a row of blocks moving runs: its work counts as input
  (with 'driven none' the same run is stopped, which shows the work is what keeps it running);
- overlaps beyond the bound of ice/contact (no plastic cap) or of intact ice/floe contacts stop,
  failed ice/floe contacts do not;
- every deck has the guard (the deck tests run them all with it on).
"""

import re

import pytest

from conftest import ROOT, lammps_error, run_commands
from contact_util import header

GUARD_ERROR = re.compile(r"Fix ice/guard (\S+): step (\d+)[^:]*: (?:atom|atoms) (\d+)")


def three_spheres(inject_step, extra_guard="", processors=""):
    """Three touching spheres at rest; from inject_step on, atom 2 gets an infinite force."""
    return header(box="-5 5 -5 5 -5 5").replace("units si", f"units si\n{processors}") + f"""
create_atoms 1 single -1.2 0 0
create_atoms 1 single 0 0 0
create_atoms 1 single 1.2 0 0
set group all diameter 1.0
set group all density 900
pair_style ice/contact
pair_coeff * * 1e7 0.3 0.5 2e5 0.3
fix 1 all nve/sphere
group two id 2
variable fx equal "ternary(step>={inject_step},1e308*1e308,0.0)"
fix push two addforce v_fx 0 0
fix guard all ice/guard {extra_guard}
timestep 1e-4
run 100
"""


def test_non_finite_force_stops_with_step_atom_and_cause(lmp):
    msg = lammps_error(lmp, three_spheres(37, "every 1"))
    m = GUARD_ERROR.search(msg)
    assert m, msg
    assert (m.group(2), m.group(3)) == ("37", "2"), msg
    assert re.search(r"non-finite [a-z, ]*force", msg), msg


def test_non_finite_caught_before_reneighbouring_with_the_default_every(lmp):
    """Default every 10: the infinite force of step 37 moves the atom to inf on step 38; the
    guard finds it before the exchange (where LAMMPS would drop or misplace it)."""
    msg = lammps_error(lmp, three_spheres(37))
    m = GUARD_ERROR.search(msg)
    assert m and (m.group(2), m.group(3)) == ("38", "2"), msg
    assert "before reneighbouring" in msg and "position" in msg, msg


def test_no_injection_no_stop(lmp):
    run_commands(lmp, three_spheres(10 ** 9))
    assert lmp.get_thermo("step") == 100


@pytest.mark.parametrize("nprocs", [1, 2])
def test_same_stop_on_1_and_2_ranks(run_mpi, nprocs):
    text = three_spheres(37, "every 1", processors="processors 2 1 1" if nprocs == 2 else "")
    run = run_mpi(text, nprocs=nprocs, name="nan", expect_fail=True)
    m = GUARD_ERROR.search(run.log)
    assert m, run.log[-2000:]
    assert (m.group(2), m.group(3)) == ("37", "2")


def ring(dt, zeta=0.0, guard=""):
    """Six spheres in a periodic row, each touching the next, one of them pushed 1 cm into its
    neighbour and all started with velocities of 1 mm/s: the stored energy (about 250 J) is
    some 1e5 times the starting kinetic energy. The row's fastest mode has omega = 2 sqrt(k/m),
    so velocity Verlet is stable for dt < 0.0137 s."""
    xs = [0.5 + 1.0 * k for k in range(6)]
    xs[3] += 0.01
    atoms = "\n".join(f"create_atoms 1 single {x:.3f} 0 0" for x in xs)
    return header(boundary="p f f", box="0 6 -5 5 -5 5") + f"""
{atoms}
set group all diameter 1.0
set group all density 900
variable vx atom 0.001*sin(2.0*x)
velocity all set v_vx 0 0
pair_style ice/contact dtcheck no
pair_coeff * * 1e7 0.3 0.0 0 {zeta}
fix 1 all nve/sphere
fix guard all ice/guard overlap none {guard}
thermo_style custom step ke f_guard[2]
timestep {dt}
run 3000
"""


def test_unstable_step_stops_on_runaway_kinetic_energy(lmp):
    msg = lammps_error(lmp, ring(0.015))
    assert "runaway kinetic energy" in msg, msg
    m = re.search(r"step (\d+): runaway", msg)
    assert m and int(m.group(1)) < 200, msg
    assert re.search(r"atom \d+ has the largest kinetic energy", msg), msg


def test_stable_step_with_thousandfold_growth_from_stored_energy_runs(lmp, tmp_path):
    record = tmp_path / "ke.txt"
    run_commands(lmp, ring(0.004).replace(
        "run 3000", f"compute kk all ke\nfix rec all ave/time 10 1 10 c_kk file {record}\nrun 3000"))
    assert lmp.get_thermo("step") == 3000
    lmp.command("unfix rec")
    # the growth the criterion must tolerate really happened: the kinetic energy rose from its
    # start to more than a thousand times that, paid for by the energy stored in the contacts
    ke = [float(line.split()[1]) for line in record.read_text().splitlines() if not line.startswith("#")]
    assert max(ke) > 1000 * ke[0], (ke[0], max(ke))


def pusher_row(driven):
    """A light block moved at 1 m/s by fix move into a row of 20 resting blocks: it sets the
    whole row moving, so the kinetic energy grows about twentyfold, all of it paid by the
    pusher's work."""
    atoms = "\n".join(f"create_atoms 1 single {1.0 * k:.3f} 0 0" for k in range(21))
    return header(box="-5 60 -5 5 -5 5") + f"""
{atoms}
set group all diameter 1.0
set group all density 900
group pusher id 1
group row subtract all pusher
pair_style ice/contact
pair_coeff * * 1e7 0.3 0.0 0 0.5
fix m pusher move linear 1.0 0 0
fix 1 row nve/sphere
fix guard all ice/guard overlap none driven {driven}
compute k row ke
thermo_style custom step c_k
timestep 2e-3
run 8000
"""


def test_work_of_a_pusher_is_input_not_runaway(lmp):
    run_commands(lmp, pusher_row("auto"))
    assert lmp.get_thermo("step") == 8000
    ke_row = lmp.extract_compute("k", 0, 0)
    ke_pusher = 0.5 * 900 * 3.14159 / 6 * 1.0
    assert ke_row > 10 * ke_pusher    # the growth the check had to explain


def test_without_the_pushers_work_the_same_run_is_stopped(lmp):
    msg = lammps_error(lmp, pusher_row("none"))
    assert "runaway kinetic energy" in msg, msg


def crush(sigma_p, guard="", steps=100):
    """Two spheres pressed together by a large constant force: without a plastic cap they
    overlap past the smaller radius; with the cap they pass through each other."""
    return header(box="-50 50 -5 5 -5 5") + f"""
create_atoms 1 single -0.5 0 0
create_atoms 1 single 0.5 0 0
set group all diameter 1.0
set group all density 900
group a id 1
group b id 2
pair_style ice/contact dtcheck no
pair_coeff * * 1e5 0.3 0.0 {sigma_p} 0.9
fix 1 all nve/sphere
fix pa a addforce 2e5 0 0
fix pb b addforce -2e5 0 0
fix guard all ice/guard ke no overlap/every 1 {guard}
thermo_style custom step f_guard[1]
timestep 1e-3
run {steps}
"""


def test_overlap_beyond_the_elastic_contacts_bound_stops(lmp):
    msg = lammps_error(lmp, crush(0))
    assert re.search(r"atoms 1 and 2 overlap by \S+ = 1\.\d+ of the smaller radius, beyond the bound 1 "
                     r"that pair style ice/contact promises", msg), msg
    assert GUARD_ERROR.search(msg), msg


def test_capped_contact_promises_no_bound_but_the_keyword_sets_one(make_lmp):
    lmp = make_lmp()
    run_commands(lmp, crush(1e3))
    assert lmp.extract_fix("guard", 0, 1, 0) > 1.0    # they did go through each other
    msg = lammps_error(make_lmp(), crush(1e3, "overlap 0.5"))
    assert "beyond the bound 0.5 set by the keyword 'overlap'" in msg, msg


def floes(k_ic):
    """Floe b (fix move, 5 m/s) driven into the frozen floe a, 50 m radius, 1 m thick: with a
    realistic K_Ic the contact fails at once and the floes overlap by design; with K_Ic out of
    reach it stays intact and its overlap passes the bound."""
    return header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single 0 0 0
create_atoms 1 single 100.5 0 0
set type 1 diameter 100
set type 1 mass 7.0e6
set type 1 d_thickness 1.0
group b id 2
pair_style ice/floe rho_w 1025 rho_i 900 g 9.81 dtcheck no
pair_coeff 1 1 1e9 0.3 0.5 {k_ic} 0.3
neighbor 1 bin
fix m b move linear -5.0 0 0
fix guard all ice/guard ke no
compute p all pair ice/floe
thermo_style custom step c_p[2] f_guard[1]
timestep 0.01
run 1500
"""


def test_failed_floe_contacts_overlap_by_design(lmp):
    run_commands(lmp, floes(1e6))
    assert lmp.extract_compute("p", 0, 1)[1] == 1     # the contact failed
    assert lmp.extract_fix("guard", 0, 1, 0) > 1.0    # and the floes overlap past the radius


def test_intact_floe_contact_beyond_its_bound_stops(lmp):
    msg = lammps_error(lmp, floes(1e30))
    assert re.search(r"atoms 1 and 2 overlap .* that pair style ice/floe promises", msg), msg


@pytest.mark.parametrize("args, text", [
    ("every 0", "every must be >= 1"),
    ("overlap 3", "overlap bound must be auto, none or a fraction"),
    ("ke 1 100 0.5", "growth factor N must be a number > 1"),
    ("ke 10 100 2", "unexplained fraction f must be in (0, 1]"),
    ("driven nosuchgroup", "driven group nosuchgroup does not exist"),
    ("bogus 1", "unknown keyword 'bogus'"),
])
def test_bad_keywords_are_refused(lmp, args, text):
    msg = lammps_error(lmp, header() + f"fix guard all ice/guard {args}\n")
    assert "Fix ice/guard guard" in msg and text in msg, msg


def test_every_deck_runs_with_the_guard():
    # LAMMPS decks: in.<name>.liggghts is LIGGGHTS's input language, which has no ice/guard (docs/liggghts.md)
    decks = sorted(d for d in (ROOT / "input_decks").glob("*/in.*") if d.suffix != ".liggghts")
    assert len(decks) >= 4
    for deck in decks:
        lines = [line.split("#")[0] for line in deck.read_text().splitlines()]
        assert any(re.match(r"^\s*fix\s+\S+\s+all\s+ice/guard\b", line) for line in lines), deck
