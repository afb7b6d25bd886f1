"""Where instability really starts, against the critical step each style reports
(docs/compute_ice_timestep.md, "Measured stability onset").

    scripts/python-ice -m icedem.stability

For each scene the step is f times the style's own limit (compute ice/timestep for ice/beam, the
limit named in the ice/contact error), with its check off, for f = 0.5, 0.55, ... 3.0. Two onsets
are the first f at which, at any sampled step, the total (kinetic + rotational + bond or contact)
energy exceeds its start by 1 % ("gain"; not for undamped scenes, whose energy at a step carries
the integrator's O(dt^2) error), or by 10 times, or LAMMPS loses atoms ("blow-up"). It prints one
line per scene.
"""

import math
import re

import numpy as np

from icedem import env

FACTORS = [round(0.5 + 0.05 * k, 2) for k in range(51)]


def chain(dim, zeta, n=10):
    """n bonded spheres (r = 0.5 m, 1 m apart, E = 1 GPa) with small transverse velocities."""
    z = "-6 6" if dim == 3 else "-0.5 0.5"
    integrate = "fix integrate all nve/bpm/sphere" + (" disc\nfix plane all enforce2d" if dim == 2 else "")
    atoms = "".join(f"create_atoms 1 single {k} 0 0\n" for k in range(n))
    vel = "velocity all set 0 v_vy v_vz" if dim == 3 else "velocity all set 0 v_vy 0"
    return f"""units si
dimension {dim}
boundary f f {'f' if dim == 3 else 'p'}
atom_style bpm/sphere
newton on off
comm_modify vel yes
region box block -2 {n + 2} -6 6 {z}
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
{atoms}set type 1 diameter 1.0
set type 1 density 900
pair_style zero 1.5
pair_coeff * *
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break no dtcheck no
bond_coeff 1 1e9 0.3 1e12 1e12 {zeta}
create_bonds many all all 1 0.9 1.1
special_bonds lj 1 1 1 coul 1 1 1
{integrate}
variable vz atom 0.01*sin(3.7*id)
variable vy atom 0.01*cos(1.3*id)
{vel}
compute erot all erotate/sphere
compute dtc all ice/timestep
thermo_style custom step pe ke c_erot
"""


def contact_scene(kind, zeta, mu=0.3):
    """'row': one sphere (0.5 m/s) into five at rest; 'oblique': the same sphere, 0.5 m off the
    row's axis, so friction and spin take part; 'block': 5x5x5 spheres on a cubic lattice at 0.98
    of a diameter, released, so every sphere keeps up to 6 contacts while it relaxes."""
    if kind in ("row", "oblique"):
        atoms = f"create_atoms 1 single 0 {0.5 if kind == 'oblique' else 0} 0\n" + "".join(
            f"create_atoms 1 single {1.0 + 0.013 + k} 0 0\n" for k in range(5))
        start = "group a id 1\nvelocity a set 0.5 0 0\n"
    else:
        atoms = "lattice sc 0.98\nregion blk block 0 4 0 4 0 4\ncreate_atoms 1 region blk\n"
        start = ""
    return f"""units si
atom_style sphere
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
region box block -5 20 -5 10 -5 10
create_box 1 box
{atoms}set type 1 diameter 1.0
set type 1 density 900
pair_style ice/contact dtcheck no
pair_coeff 1 1 1e7 0.3 {mu} 0 {zeta}
neighbor 0.05 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
compute erot all erotate/sphere
{start}thermo_style custom step pe ke c_erot
"""


def energy(lmp):
    return lmp.get_thermo("pe") + lmp.get_thermo("ke") + lmp.get_thermo("c_erot")


def gains(text, dt, steps, sample, ratio):
    lmp = env.lammps()
    try:
        lmp.commands_string(text + f"timestep {dt}\nrun 0\n")
        e0 = energy(lmp)
        for _ in range(steps // sample):
            lmp.command(f"run {sample} pre no post no")
            e = energy(lmp)
            if not math.isfinite(e) or e > ratio * e0:
                return True
        return False
    except Exception:    # lost atoms, missing bond atoms
        return True
    finally:
        lmp.close()


def beam_limit(text):
    lmp = env.lammps()
    lmp.commands_string(text + "run 0\n")
    dtc = lmp.extract_compute("dtc", 0, 0)
    lmp.close()
    return dtc


def contact_limit(text):
    lmp = env.lammps()
    try:
        lmp.commands_string(text.replace("dtcheck no", "dtcheck yes") + "timestep 10\nrun 0\n")
    except Exception as err:
        return float(re.search(r"critical contact step ([0-9.eE+-]+)", str(err)).group(1))
    finally:
        lmp.close()
    raise RuntimeError("ice/contact accepted a 10 s step")


def onset(text, limit, steps, sample, ratio):
    for f in FACTORS:
        if gains(text, f * limit, steps, sample, ratio):
            return f
    return math.inf


def report(name, text, limit, steps, sample, damped):
    gain = f"{onset(text, limit, steps, sample, 1.01):.2f}" if damped else "-"
    blow = onset(text, limit, steps, sample, 10.0)
    print(f"{name:40s} {limit:14.6g} {gain:>8s} {blow:8.2f}", flush=True)


def main():
    print(f"{'scene':40s} {'critical (s)':>14s} {'gain':>8s} {'blow-up':>8s}   (onset / critical step)")
    for dim in (3, 2):
        for zeta in (0.0, 0.5):
            text = chain(dim, zeta)
            dtc = beam_limit(text)
            report(f"ice/beam chain of 10, {dim}D, zeta {zeta}", text, dtc, 3000, 100, zeta > 0)
    for kind in ("row", "oblique", "block"):
        for zeta in (0.0, 0.3, 0.6, 0.9):
            text = contact_scene(kind, zeta)
            dtc = contact_limit(text)
            steps = int(40 * math.pi / math.sqrt(1e7 * 0.25 / (900 * math.pi / 12)) / dtc)
            report(f"ice/contact {kind}, zeta {zeta}, mu 0.3", text, dtc, steps, 1, zeta > 0)


if __name__ == "__main__":
    main()
