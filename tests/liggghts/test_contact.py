"""pair_style ice/contact inside LIGGGHTS: a floating rubble pile, the same scene through LAMMPS.

27 ice blocks of slightly different sizes, stacked three high with a small offset per layer, fall
into each other and into the water (gravity, ice/buoyancy, ice/drag), with friction and the
plastic cap on (so the contact history carries the tangential springs and plastic offsets). Both
engines run the same core law (core/block_contact.h) on the same contacts; only the order in
which a particle's contact forces are summed may differ (the engines' neighbour lists), so the
trajectories agree to round-off until the pile's chaos amplifies it. Then LIGGGHTS on 2 ranks, and
a run split by write_restart/read_restart (contact history and velocities restored), against the
uninterrupted run; and the closed form of a head-on collision, whose coefficient of restitution
for the linear spring-dashpot is exp(-pi zeta / sqrt(1 - zeta^2)).
"""

import math

import numpy as np
import pytest

from icedem import deck
from .liggghts_util import read_dump, relative_difference, run, thermo_table

COLUMNS = ["x", "y", "z", "vx", "vy", "vz"]


def rubble_atoms():
    lines, n = [], 0
    for layer in range(3):
        for ix in range(3):
            for iy in range(3):
                n += 1
                x = -1.0 + ix * 1.0 + 0.13 + 0.05 * layer
                y = -1.0 + iy * 1.0 + 0.07 - 0.04 * layer
                z = -0.1 + 0.95 * layer
                diameter = 0.9 + 0.01 * ((7 * n) % 9)
                lines.append(f"create_atoms 1 single {x!r} {y!r} {z!r} units box")
                lines.append(f"set atom {n} diameter {diameter!r}")
    return "\n".join(lines)


def rubble(engine, steps, every=100, resume=False, restart=False):
    """The scene in one engine's language: 'lammps' or 'liggghts'."""
    comm = "comm_modify vel yes" if engine == "lammps" else "communicate single vel yes"
    setup = f"""
units si
atom_style sphere
atom_modify map array sort 0 0.0
boundary p p m
newton off
processors * 1 1
region box block -6 6 -6 6 -5 15
create_box 1 box
{rubble_atoms()}
set group all density 917
pair_style ice/contact
pair_coeff 1 1 5e7 0.3 0.3 2e5 0.3
""" if not resume else "newton off\nprocessors * 1 1\nread_restart pile.restart\n"
    fmt = ("dump_modify d sort id format float %.15g" if engine == "lammps"
           else 'dump_modify d sort id format "%d %.15g %.15g %.15g %.15g %.15g %.15g %.15g"')
    return setup + f"""
{comm}
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
fix g all gravity 9.81 vector 0 0 -1
fix b all ice/buoyancy 1025 0.0
fix d all ice/drag 1025 1.0 0.0
fix nve all nve/sphere
dump d all custom {every} pile.dump id radius x y z vx vy vz
{fmt}
timestep 0.001
compute t all temp
compute pr all pressure t pair
thermo_style custom step c_pr c_pr[1] c_pr[4] c_pr[6]
thermo_modify format float %.15g
thermo 100
run {steps}
""" + ("write_restart pile.restart\n" if restart else "")


def overlapping_pairs(frame):
    """Pairs whose spheres overlap in one dump frame (the minimum image along x and y)."""
    pos = np.column_stack([frame["x"], frame["y"], frame["z"]])
    d = pos[:, None, :] - pos[None, :, :]
    d[:, :, :2] -= 12.0 * np.round(d[:, :, :2] / 12.0)
    gap = np.linalg.norm(d, axis=2) - (frame["radius"][:, None] + frame["radius"][None, :])
    return int(np.sum(np.triu(gap < 0.0, 1)))


def test_rubble_pile_matches_lammps_to_round_off(tmp_path):
    steps = 3000
    ours = run(None, tmp_path / "liggghts", text=rubble("liggghts", steps))
    deck.run("rubble", tmp_path / "lammps", text=rubble("lammps", steps))
    a = read_dump(ours.workdir / "pile.dump")
    b = read_dump(tmp_path / "lammps" / "pile.dump")
    moved = np.max(np.abs(a[steps]["z"] - a[0]["z"]))
    assert moved > 0.1, "the pile did not fall"
    touching = [overlapping_pairs(a[step]) for step in sorted(a)]
    print(f"overlapping pairs per frame: {touching}")
    assert max(touching) >= 15    # up to 18 pairs at once while the pile settles (measured)
    for step in sorted(a):
        print(f"step {step}: largest relative difference {relative_difference({0: a[step]}, {0: b[step]}, COLUMNS):.1e}")
    assert relative_difference(a, b, COLUMNS) < 1e-9
    # the pair virial (pressure, xx, xy, yz), friction's non-central part included: tallied with the
    # force on a and the separation x_a - x_b, as in LAMMPS
    ours_p = thermo_table(ours.workdir / "log.liggghts")
    theirs_p = thermo_table(tmp_path / "lammps" / "log.lammps")
    assert ours_p.shape == theirs_p.shape == (steps // 100 + 1, 5) and np.max(np.abs(ours_p[:, 1:])) > 0
    assert np.array_equal(ours_p, theirs_p)


def test_rubble_pile_on_two_ranks_and_through_a_restart(tmp_path):
    """2 ranks (the 2 x 1 x 1 grid cuts the pile at x = 0, so contacts cross the boundary) equal 1;
    500 steps, write_restart, read_restart, 1500 more equal the uninterrupted 2000 on 2 ranks."""
    steps = 2000
    one = read_dump(run(None, tmp_path / "np1", text=rubble("liggghts", steps)).workdir / "pile.dump")
    two = read_dump(run(None, tmp_path / "np2", text=rubble("liggghts", steps), nprocs=2).workdir / "pile.dump")
    diff = relative_difference(one, two, COLUMNS)
    print(f"1 vs 2 ranks: largest relative difference {diff:.1e}")
    assert diff < 1e-9
    split = tmp_path / "split"
    run(None, split, text=rubble("liggghts", 500, restart=True), nprocs=2)
    resumed = run(None, split, text=rubble("liggghts", steps - 500, resume=True), nprocs=2)
    for fix in ("ICE_CONTACT_HISTORY", "ICE_VELOCITIES"):
        assert f"Resetting per-atom state of Fix {fix}" in resumed.log
    cont = read_dump(split / "pile.dump")
    assert min(cont) == 500 and max(cont) == steps
    diff = relative_difference(two, cont, COLUMNS)
    print(f"restart split vs uninterrupted: largest relative difference {diff:.1e}")
    assert diff < 1e-9


def test_head_on_collision_restitution(tmp_path):
    """Two equal blocks meet head-on at +-1 m/s, no friction or cap: e = exp(-pi zeta / sqrt(1 - zeta^2))."""
    zeta = 0.2
    text = f"""
units si
atom_style sphere
atom_modify map array sort 0 0.0
boundary m m m
newton off
region box block -5 5 -5 5 -5 5
create_box 1 box
communicate single vel yes
pair_style ice/contact
pair_coeff 1 1 1e7 0.3 0.0 0 {zeta}
neighbor 0.2 bin
create_atoms 1 single -0.6 0 0 units box
create_atoms 1 single 0.6 0 0 units box
set group all diameter 1.0
set group all density 900
set atom 1 vx 1.0
set atom 2 vx -1.0
fix nve all nve/sphere
dump d all custom 4000 out.dump id x y z vx vy vz
dump_modify d sort id format "%d %.15g %.15g %.15g %.15g %.15g %.15g"
timestep {{dt}}
run {{steps}}
"""
    want = math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))
    errors = []
    for dt, steps in [(1e-4, 4000), (5e-5, 8000)]:
        result = run(None, tmp_path / f"dt{dt}", text=text.format(dt=dt, steps=steps).replace("4000 out", f"{steps} out"))
        last = read_dump(result.workdir / "out.dump")[steps]
        e = (last["vx"][1] - last["vx"][0]) / 2.0
        errors.append(abs(e / want - 1))
        print(f"dt = {dt}: e = {e:.6f}, closed form {want:.6f}, rel. error {errors[-1]:.2e}")
    # omega dt = 0.01 and 0.005 (omega^2 = E R* / m*): the contact's start and end fall between steps,
    # an error below omega dt / 2 that depends on where they fall (measured 3.3e-3 and 1.7e-4)
    assert errors[0] < 5e-3 and errors[1] < 2.5e-3
