"""pair_style ice/floe inside LIGGGHTS: a converging floe field, the same scene through LAMMPS.

24 floes (plan-view discs 100 m across, 1 m thick) on a periodic 6 x 4 lattice of spacing 99 m,
so neighbours start 1 m into each other, driven together and apart by a velocity field that is a
formula of position (the same start on any rank count). Every first contact fails at once
(k_n delta = 1e9 N against K_Ic h^1.5 = 2e5 N) and turns into a slip surface, so the history
carries the failed flag, the plastic offset and the tangential spring. Both engines run the same
core law (core/floe_contact.h); LIGGGHTS's fix nve/sphere gives a particle in 2D the inertia of a
disc, as LAMMPS's fix nve/sphere disc does (docs/liggghts.md), and the spins are compared too.
Then 2 ranks, and a write_restart/read_restart split, against the uninterrupted run.
"""

import math
import re

import numpy as np

from icedem import deck
from .liggghts_util import read_dump, relative_difference, run

COLUMNS = ["x", "y", "vx", "vy", "omegaz"]
RHO_W, RHO_I, G = 1025.0, 900.0, 9.81


def lattice():
    """The 6 x 4 floes, one create_atoms each (ids in order, the same in both engines)."""
    return "\n".join(f"create_atoms 1 single {99.0 * i!r} {99.0 * j!r} 0 units box"
                     for j in range(4) for i in range(6))


def field(engine, steps, resume=False, restart=False):
    lammps = engine == "lammps"
    thickness = ("fix th all property/atom d_thickness ghost yes" if lammps
                 else "fix th all property/atom thickness scalar yes yes no 1.0")
    setup = f"""
units si
dimension 2
atom_style sphere
atom_modify map array sort 0 0.0
boundary p p p
newton off
processors * 1 1
region box block 0 594 0 396 -1 1
create_box 1 box
{thickness}
{lattice()}
set type 1 diameter 100.0
set type 1 mass {RHO_I * math.pi * 2500.0!r}
{"set type 1 d_thickness 1.0" if lammps else ""}
variable vx atom 0.2*sin(2*PI*x/594)
variable vy atom 0.15*cos(2*PI*y/396+1.0)
velocity all set v_vx v_vy 0 units box
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} heal 20
pair_coeff 1 1 1e9 0.3 0.5 2e5 0.3
""" if not resume else f"newton off\nprocessors * 1 1\nread_restart field.restart\n{thickness}\n"
    fmt = ("dump_modify d sort id format float %.15g" if lammps
           else 'dump_modify d sort id format "%d %.15g %.15g %.15g %.15g %.15g"')
    return setup + f"""
{"comm_modify vel yes" if lammps else "communicate single vel yes"}
neighbor 2 bin
neigh_modify every 1 delay 0 check yes
fix nve all nve/sphere{" disc" if lammps else ""}
fix e2d all enforce2d
dump d all custom 100 field.dump id x y vx vy omegaz
{fmt}
{"compute p all pair ice/floe" if lammps else ""}
{"thermo_style custom step c_p[1] c_p[2] c_p[3]" if lammps else ""}
timestep 0.01
thermo 500
run {steps}
""" + ("write_restart field.restart\n" if restart else "")


def test_floe_field_matches_lammps(tmp_path):
    steps = 2000
    ours = read_dump(run(None, tmp_path / "liggghts", text=field("liggghts", steps)).workdir / "field.dump")
    log = deck.run("field", tmp_path / "lammps", text=field("lammps", steps)).log
    # LAMMPS's counts of contacts and failed contacts (LIGGGHTS has no compute pair)
    rows = [line.split() for line in log.splitlines() if re.match(r"^\s*\d+\s+[\d.]+\s+[\d.]+\s+[\d.]+\s*$", line)]
    failed = [float(r[2]) for r in rows]
    print(f"LAMMPS: failed contacts at the thermo steps {failed}")
    assert max(failed) >= 10
    theirs = read_dump(tmp_path / "lammps" / "field.dump")
    assert len(ours[0]["x"]) == 24
    for step in sorted(ours):
        print(f"step {step}: largest relative difference "
              f"{relative_difference({0: ours[step]}, {0: theirs[step]}, COLUMNS):.1e}")
    assert relative_difference(ours, theirs, COLUMNS) < 1e-9
    # the floes did interact: the field's velocities have changed
    assert np.max(np.abs(ours[steps]["vx"] - ours[0]["vx"])) > 1e-3


def test_floe_field_on_two_ranks_and_through_a_restart(tmp_path):
    steps = 2000
    one = read_dump(run(None, tmp_path / "np1", text=field("liggghts", steps)).workdir / "field.dump")
    two = read_dump(run(None, tmp_path / "np2", text=field("liggghts", steps), nprocs=2).workdir / "field.dump")
    assert relative_difference(one, two, COLUMNS) < 1e-9
    split = tmp_path / "split"
    run(None, split, text=field("liggghts", 700, restart=True), nprocs=2)
    resumed = run(None, split, text=field("liggghts", steps - 700, resume=True), nprocs=2)
    for fix in ("ICE_FLOE_HISTORY", "ICE_VELOCITIES", "th"):
        assert f"Resetting per-atom state of Fix {fix}" in resumed.log
    cont = read_dump(split / "field.dump")
    assert min(cont) == 700 and max(cont) == steps
    assert relative_difference(two, cont, COLUMNS) < 1e-9
