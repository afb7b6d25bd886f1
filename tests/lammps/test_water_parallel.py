"""Floating-and-drifting scenes on 1, 2 and 4 MPI ranks, and across restarts.

Twelve particles of several sizes on a grid that spans the box, dropped into a current under wind,
with skin and rotational drag, drift across periodic boundaries and so across rank domains. Every
force is per atom, so the trajectories must agree to round-off: 1e-10 relative is asserted, and in
practice they agree bit for bit. A restart written mid-run and read back must reproduce the
uninterrupted run: the velocities of the last force evaluation, kept per atom by the internal
fix ICE/VELOCITIES, let fix ice/drag compute the first step's force as the uninterrupted run did.
"""

import numpy as np
import pytest

NSTEPS = 1000


def scene(dim, part="full", restart_file="mid.restart", drag_id="d"):
    """part: 'full' (run 1000), 'split' (run 500 twice), 'first' (500 + restart), 'second' (from restart).

    Ranks are laid out along x only, and neighbour lists are rebuilt every 20 steps without a
    check: with no pair style nothing needs ghosts, and this keeps the per-step messages (the cost
    of oversubscribed MPI on a small machine) to two.
    """
    vert = "z" if dim == 3 else "y"
    gvec = "0 0 -1" if dim == 3 else "0 -1 0"
    current = "v_ux 0.15 0" if dim == 3 else "v_ux 0 0"
    wind = "8 3 0" if dim == 3 else "8 0 0"
    setup = f"""
variable ux equal 0.5+0.1*sin(0.05*time)
fix g all gravity 9.81 vector {gvec}
fix b all ice/buoyancy 1025 0.0
fix {drag_id} all ice/drag 1025 1.0 0.0 current {current} air 1.3 1.2 {wind} skin 0.004 rotational 0.2
fix nve all nve/sphere
{"fix e2d all enforce2d" if dim == 2 else ""}
thermo 250
thermo_style custom step f_b[1] f_{drag_id}[1] f_{drag_id}[2]
thermo_modify format float %.15g
"""
    dump = (f"write_dump all custom final.dump id xu yu zu vx vy vz omegax omegay omegaz "
            f"modify sort id format float %.17g")
    if part == "second":
        return f"""
read_restart {restart_file}
comm_modify vel yes
neigh_modify every 20 delay 0 check no
{setup}
run {NSTEPS // 2}
{dump}
"""
    if dim == 3:
        head = """
units si
processors * 1 1
atom_style sphere
atom_modify map array
dimension 3
boundary p p m
comm_modify vel yes
region box block -12 12 -12 12 -3 3
create_box 1 box
pair_style none
neighbor 0.5 bin
neigh_modify every 20 delay 0 check no
"""
        sites = [(x, y) for x in (-9, -3, 3, 9) for y in (-8, 0, 8)]
    else:
        head = """
units si
processors * 1 1
atom_style sphere
atom_modify map array
dimension 2
boundary p m p
comm_modify vel yes
region box block -24 24 -3 3 -0.5 0.5
create_box 1 box
pair_style none
neighbor 0.5 bin
neigh_modify every 20 delay 0 check no
"""
        sites = [(x, 0.0) for x in range(-22, 24, 4)]
    atoms = ""
    for n, (x, y) in enumerate(sites, start=1):
        r = 0.4 + 0.1 * (n % 5)
        height = r + 0.2 + 0.1 * (n % 3)
        rho = 880 + 10 * (n % 4)
        pos = f"{x} {y} {height}" if dim == 3 else f"{x} {height} 0"
        dens = f"density {rho}" if dim == 3 else f"density/disc {rho}"
        spin = f"{0.3 * (n % 3)} {-0.2 * (n % 2)} {0.5 - 0.1 * n}" if dim == 3 else f"0 0 {0.5 - 0.1 * n}"
        atoms += f"create_atoms 1 single {pos} units box\nset atom {n} diameter {2 * r} {dens}\n"
        atoms += f"set atom {n} omega {spin}\n"
    atoms += f"velocity all set 0.05 0 -0.1 units box\n".replace("0 -0.1", "0 -0.1" if dim == 3 else "-0.1 0")
    body = head + atoms + setup + "timestep 0.01\n"
    if part == "full":
        return body + f"run {NSTEPS}\n{dump}\n"
    if part == "split":
        return body + f"run {NSTEPS // 2}\nrun {NSTEPS // 2}\n{dump}\n"
    return body + f"run {NSTEPS // 2}\nwrite_restart {restart_file}\n"


def final_state(result):
    lines = (result.workdir / "final.dump").read_text().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    return np.array([[float(v) for v in l.split()] for l in lines[start:]])


def max_rel_dev(a, b):
    assert a.shape == b.shape
    assert np.array_equal(a[:, 0], b[:, 0])    # same atom ids
    return float(np.max(np.abs(a[:, 1:] - b[:, 1:])) / np.max(np.abs(b[:, 1:])))


@pytest.mark.parametrize("dim,ranks,restart_ranks", [(3, (2, 4), 2), (2, (4,), 2)])
def test_ranks_and_restart_reproduce_the_serial_run(run_mpi, dim, ranks, restart_ranks):
    """np=1 is the reference for: np=2 and 4; run 500 + run 500; restart written at step 500 on
    one rank and read back on `restart_ranks` (so the saved velocities are redistributed too)."""
    ref = run_mpi(scene(dim), 1, name=f"d{dim}")
    base = final_state(ref)
    assert np.ptp(base[:, 1]) > 10.0    # particles really are spread over the box
    for nprocs in ranks:
        other = run_mpi(scene(dim), nprocs, name=f"d{dim}")
        dev = max_rel_dev(final_state(other), base)
        print(f"dim={dim} np={nprocs}: max relative deviation from np=1 after {NSTEPS} steps: {dev:.3e}")
        assert dev <= 1e-10
        # the reduced outputs agree too (sums in another order: round-off only)
        assert np.allclose([list(r.values()) for r in other.thermo()],
                           [list(r.values()) for r in ref.thermo()], rtol=1e-10, atol=1e-8)

    split = final_state(run_mpi(scene(dim, "split"), 1, name=f"split{dim}"))
    first = run_mpi(scene(dim, "first"), 1, name=f"rs{dim}")
    restart = str(first.workdir / "mid.restart")
    second = run_mpi(scene(dim, "second", restart), restart_ranks, name=f"rs{dim}b")
    dev_split, dev_restart = max_rel_dev(split, base), max_rel_dev(final_state(second), base)
    print(f"dim={dim}: run 500+500 vs 1000: {dev_split:.3e}; restart at 500 on np={restart_ranks}: "
          f"{dev_restart:.3e}")
    assert dev_split <= 1e-10
    assert dev_restart <= 1e-10
    # the thermo of the restarted half repeats the uninterrupted one: no force lost or doubled
    tail = [list(r.values()) for r in ref.thermo() if r["Step"] >= NSTEPS // 2]
    assert np.allclose([list(r.values()) for r in second.thermo()], tail, rtol=1e-10, atol=1e-8)

    if dim == 3:
        # control: the same restart with the record of the last evaluation's velocities wiped
        # recomputes the first half kick from v_n and so departs from the uninterrupted run: the
        # test can tell
        from icedem import env
        head, tail = scene(dim, "second", restart).split(f"run {NSTEPS // 2}\n")
        lmp = env.lammps()
        lmp.commands_string(head)
        lmp.numpy.extract_fix("ICE_VELOCITIES", 1, 2)[:, :] = 0.0
        lmp.commands_string(f"run {NSTEPS // 2}\n" + tail.replace("final.dump", str(first.workdir / "wiped.dump")))
        lmp.close()
        wiped = first.workdir / "wiped.dump"
        lines = wiped.read_text().splitlines()
        start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
        dev_wiped = max_rel_dev(np.array([[float(v) for v in l.split()] for l in lines[start:]]), base)
        print(f"control, saved velocities wiped after restart: {dev_wiped:.3e}")
        assert dev_wiped > 1e-9
