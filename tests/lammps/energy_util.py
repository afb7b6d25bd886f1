"""Scenes of the energy-budget tests (tests/lammps/test_energy_budget.py)."""

import math

RHO_ICE = 900.0
RHO_W = 1025.0
G = 9.81
R = 0.5    # sphere radius of every scene
MASS = RHO_ICE * 4.0 / 3.0 * math.pi * R ** 3

HEADER = """
units si
dimension 3
atom_style {style}
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
region box block -8 8 -4 4 -4 4
"""

# the stored energies of every scene, as thermo keywords, and the compute's 8 values
THERMO = "step c_ke c_erot evdwl ebond f_float f_grav c_diss[*]"
STORED = ("c_ke", "c_erot", "E_vdwl", "E_bond", "f_float", "f_grav")


def outputs(every=100):
    return f"""
compute diss all ice/energy
compute erot all erotate/sphere
compute ke all ke
thermo_style custom {THERMO}
thermo_modify format float %.15g
thermo {every}
"""


def no_water():
    """Stand-ins for the water fixes' columns where a scene has none (zero potentials)."""
    return "variable zero equal 0.0\nfix float all ave/time 1 1 1 v_zero\nfix grav all ave/time 1 1 1 v_zero\n"


def floe_and_pile(dt=1e-4, sigma_t=2.5e4, sigma_p=1e5, mu=0.3, zeta=0.3):
    """A floe of 2x4 bonded spheres (r = 0.5 m, ice/beam, breakable) floating at 2 m/s into a pile
    of three loose floating blocks: buoyancy, gravity and water drag, contacts with the plastic
    cap, friction and damping (ice/contact), bonds that bend and break."""
    floe = [(-5.0 + k, y, 0.0) for k in range(4) for y in (-0.5, 0.5)]
    pile = [(-0.3, -0.45, 0.05), (-0.3, 0.6, -0.05), (0.6, 0.1, 0.0)]
    text = HEADER.format(style="bpm/sphere")
    text += "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 30\n"
    for p in floe + pile:
        text += "create_atoms 1 single {} {} {}\n".format(*p)
    text += f"""
group floe id 1:{len(floe)}
set group all diameter {2 * R}
set group all density {RHO_ICE}
pair_style ice/contact
pair_coeff * * 1e7 0.3 {mu} {sigma_p} {zeta}
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break yes
bond_coeff 1 1e8 0.3 {sigma_t} {sigma_t} 0.1
create_bonds many floe floe 1 0.9 1.0
special_bonds lj 1 1 1 coul 1 1 1
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
velocity floe set 2.0 0.1 0.0
fix grav all gravity {G} vector 0 0 -1
fix float all ice/buoyancy {RHO_W} 0.0
fix drag all ice/drag {RHO_W} 1.0 0.0
fix integrate all nve/bpm/sphere
timestep {dt}
"""
    return text
