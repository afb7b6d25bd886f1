"""An ensemble of LAMMPS instances in one MPI job: mpi4py splits the world communicator, and
each sub-communicator runs its own member (here: an ice sphere of its own density floating in
still water, fix ice/buoyancy + ice/drag), side by side.

    scripts/python-ice -np 2 -m icedem.ensemble                 # 2 members, 1 rank each
    scripts/python-ice -np 4 -m icedem.ensemble --members 2     # 2 members, 2 ranks each

Rank 0 prints each member's mean draft over the second half of the run against the analytic
draft (the cap depth h where rho_w V_cap(h) = rho_i V_sphere). The same pattern runs any set of
realisations: give each member its own seed or parameters.
"""

import argparse
import sys

import numpy as np

from icedem import env
from icedem.drop_drift import floating_draft

RHO_W = 1025.0     # kg/m^3
RADIUS = 1.0       # m


def member_density(color, members):
    """Ice density (kg/m^3) of member ``color``: spread evenly over 850-950."""
    return 850.0 + 100.0 * color / max(members - 1, 1)


def float_sphere(comm, rho_i, steps, dt=0.01):
    """One sphere released 5 cm below its draft; returns its mean immersion depth (m) over the
    second half of the run (the heave rings down under quadratic drag)."""
    lmp = env.lammps(comm=comm, quiet=True)
    draft = floating_draft(RADIUS, rho_i, RHO_W)
    lmp.commands_string(f"""
units si
atom_style sphere
atom_modify map array
boundary p p f
comm_modify vel yes
region box block -5 5 -5 5 -10 10
create_box 1 box
create_atoms 1 single 0 0 {RADIUS - draft - 0.05!r} units box
set atom 1 diameter {2 * RADIUS} density {rho_i!r}
fix grav all gravity 9.81 vector 0 0 -1
fix float all ice/buoyancy {RHO_W} 0.0 g 9.81
fix drag all ice/drag {RHO_W} 1.0 0.0
fix move all nve/sphere
timestep {dt}
variable depth equal {RADIUS}-z[1]
fix mean all ave/time 1 {steps // 2} {steps} v_depth
run {steps}
""")
    depth = lmp.extract_fix("mean", 0, 0)
    lmp.close()
    return depth


def main(argv=None):
    from mpi4py import MPI

    parser = argparse.ArgumentParser(prog="python -m icedem.ensemble", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--members", type=int, default=0,
                        help="ensemble members (count; default one per MPI rank)")
    parser.add_argument("--steps", type=int, default=4000,
                        help="time steps of 0.01 s per member (steps, default 4000, i.e. 40 s)")
    args = parser.parse_args(argv)

    world = MPI.COMM_WORLD
    members = args.members or world.size
    if members < 1 or world.size % members:
        if world.rank == 0:
            print(f"icedem.ensemble: {world.size} ranks cannot be split into {members} members",
                  file=sys.stderr)
        return 2
    color = world.rank % members
    sub = world.Split(color=color, key=world.rank)
    rho_i = member_density(color, members)
    depth = float_sphere(sub, rho_i, args.steps)
    results = world.gather((color, sub.size, rho_i, depth) if sub.rank == 0 else None, root=0)
    sub.Free()
    if world.rank == 0:
        print("member  ranks  rho_i (kg/m^3)  mean draft (m)  analytic (m)  rel. error")
        for color, size, rho, d in sorted(r for r in results if r is not None):
            want = floating_draft(RADIUS, rho, RHO_W)
            print(f"{color:6d}  {size:5d}  {rho:14.1f}  {d:14.6f}  {want:12.6f}  {d / want - 1:+10.2e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
