"""Scenes of the energy-budget tests (tests/lammps/test_energy_budget.py): spheres of r = 0.5 m
of ice (900 kg/m^3), in SI units."""

import math

RHO_ICE = 900.0
RHO_W = 1025.0
G = 9.81
R = 0.5
MASS = RHO_ICE * 4.0 / 3.0 * math.pi * R ** 3

HEADER = """
units si
dimension 3
atom_style {style}
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
processors * 1 1
region box block -8 8 -4 4 -4 4
"""

# the stored energies every scene reports (kinetic, rotational, contact, bond, buoyancy and gravity
# potentials), and the compute's 8 values
THERMO = "step c_ke c_erot evdwl ebond f_float f_grav c_diss[*]"
STORED = ("c_ke", "c_erot", "E_vdwl", "E_bond", "f_float", "f_grav")


def float_height():
    """The centre height of a floating sphere at rest (water line 0): its submerged cap of depth
    h, pi h^2 (3r - h)/3, weighs as much as the sphere (Archimedes)."""
    want = RHO_ICE / RHO_W * 4.0 / 3.0 * R ** 3
    lo, hi = 0.0, 2 * R
    for _ in range(200):
        h = 0.5 * (lo + hi)
        lo, hi = (h, hi) if h * h * (3 * R - h) / 3.0 < want else (lo, h)
    return R - 0.5 * (lo + hi)


def outputs(every=100):
    return f"""
compute diss all ice/energy
compute erot all erotate/sphere
compute ke all ke
thermo_style custom {THERMO}
thermo_modify format float %.17g
thermo {every}
"""


def no_water():
    """Zero columns in place of the water fixes' potentials, for scenes without water."""
    return "variable zero equal 0.0\nfix float all ave/time 1 1 1 v_zero\nfix grav all ave/time 1 1 1 v_zero\n"


def water(drag="fix drag all ice/drag 1025.0 1.0 0.0"):
    return f"fix grav all gravity {G} vector 0 0 -1\nfix float all ice/buoyancy {RHO_W} 0.0\n{drag}\n"


def pair_of_spheres(coeff, v1=(1.0, 0.0, 0.0), v2=(-1.0, 0.0, 0.0), y2=0.0, pair_args="", dt=1e-4,
                    integrator="nve/sphere"):
    """Two free spheres 0.2 m apart (gap) along x, with ice/contact 'coeff' (E nu mu sigma_p zeta)."""
    return HEADER.format(style="sphere") + f"""
create_box 1 box
create_atoms 1 single -0.6 0 0
create_atoms 1 single 0.6 {y2} 0
set group all diameter {2 * R}
set group all density {RHO_ICE}
velocity all set 0 0 0
set atom 1 vx {v1[0]} vy {v1[1]} vz {v1[2]}
set atom 2 vx {v2[0]} vy {v2[1]} vz {v2[2]}
pair_style ice/contact {pair_args}
pair_coeff * * {coeff}
neighbor 0.1 bin
fix integrate all {integrator}
timestep {dt}
"""


FLOE = [(-2.5 + k, y, 0.0) for k in range(4) for y in (-0.5, 0.5)]
PILE = [(1.7, -0.45, 0.05), (1.7, 0.6, -0.05), (2.6, 0.1, 0.0)]


def floe_and_pile(sigma_t=1.5e4, sigma_p=1e5, mu=0.3, zeta=0.3):
    """A floe of 2x4 bonded spheres (ice/beam, breakable) floating at 2 m/s into a pile of three
    loose floating blocks: buoyancy, gravity and water drag, contacts with the plastic cap,
    friction and damping (ice/contact), bonds that bend and break. The floe and the pile each
    straddle a rank boundary on 2 ranks (x = 0, x = 2 on 4)."""
    text = HEADER.format(style="bpm/sphere")
    text += "create_box 1 box bond/types 1 extra/bond/per/atom 8 extra/special/per/atom 30\n"
    for p in FLOE + PILE:
        text += "create_atoms 1 single {} {} {}\n".format(*p)
    text += f"""
group floe id 1:{len(FLOE)}
set group all diameter {2 * R}
set group all density {RHO_ICE}
pair_style ice/contact
pair_coeff * * 1e7 0.3 {mu} {sigma_p} {zeta}
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break yes
bond_coeff 1 1e8 0.3 {sigma_t} {sigma_t} 0.1
create_bonds many floe floe 1 0.9 1.0
special_bonds lj 1 1 1 coul 1 1 1
velocity floe set 2.0 0.1 0.0
"""
    return text + floe_settings()


def floe_settings(dt=1e-4):
    """What a restart file does not hold: neighbour settings, fixes, time step."""
    return f"""
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
{water()}
fix integrate all nve/bpm/sphere
fix breaks all ice/beam/breaks
timestep {dt}
"""


def floe_restart(restart_file):
    return f"""
newton off
read_restart {restart_file}
comm_modify vel yes
""" + floe_settings()


def floe_pair(h=1.0, v=0.05, k_ic=1e6, pair_args="", e=1e9, gap=1e-3, r=50.0, dt=1e-3):
    """Two free plan-view floes (ice/floe, r = 50 m, thickness h) 'gap' apart along x, each moving
    at v towards the other; no friction, no damping, no water: the contact is the only mechanism."""
    return f"""
units si
dimension 2
atom_style sphere
atom_modify map array
boundary f f p
newton off
comm_modify vel yes
processors * 1 1
region box block -300 300 -300 300 -1 1
create_box 1 box
fix th all property/atom d_thickness ghost yes
create_atoms 1 single {-(r + 0.5 * gap)} 0 0
create_atoms 1 single {r + 0.5 * gap} 0 0
set type 1 diameter {2 * r}
set type 1 mass {RHO_ICE * math.pi * r * r * h}
set type 1 d_thickness {h}
velocity all set 0 0 0
set atom 1 vx {v}
set atom 2 vx {-v}
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_ICE} g {G} {pair_args}
pair_coeff 1 1 {e} 0.3 0.0 {k_ic} 0.0
neighbor 1 bin
fix integrate all nve/sphere disc
timestep {dt}
""" + no_water()
