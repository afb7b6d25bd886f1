"""Scenes shared by the ice/floe tests: two floes pushed together, a converging field."""

import math

import numpy as np

from contact_util import header

E = 1e9
NU = 0.3
MU = 0.5
K_IC = 1e6
ZETA = 0.3
RHO_W, RHO_I, G = 1025.0, 900.0, 9.81
R = 50.0
V = 1e-3
DT = 0.01


def floe_deck(h, x2, pair_args="", coeff=None, v=(-V, 0.0), extra="", y2=0.0):
    coeff = coeff or f"{E} {NU} {MU} {K_IC} {ZETA}"
    return header(dimension=2, boundary="f f p", box="-300 300 -300 300 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
create_atoms 1 single 0 0 0
create_atoms 1 single {x2} {y2} 0
set type 1 diameter {2 * R}
set type 1 mass {RHO_I * math.pi * R * R * h}
set type 1 d_thickness {h}
group a id 1
group b id 2
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} {pair_args}
pair_coeff 1 1 {coeff}
neighbor 1 bin
fix m b move linear {v[0]} {v[1]} 0
timestep {DT}
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2] c_p[3]
{extra}
"""


def lens_area(r1, r2, d):
    if d >= r1 + r2:
        return 0.0
    x1 = (d * d + r1 * r1 - r2 * r2) / (2 * d)
    x2 = d - x1
    a = math.sqrt(max(0.0, r1 * r1 - x1 * x1))
    return r1 * r1 * math.acos(x1 / r1) + r2 * r2 * math.acos(x2 / r2) - d * a


def push(lmp, nsteps):
    """Step one at a time; per step: force on the frozen floe a, positions, failed count."""
    rows = []
    for _ in range(nsteps):
        lmp.command("run 1 pre no post no")
        x = lmp.numpy.extract_atom("x")
        f = lmp.numpy.extract_atom("f")[0]
        rows.append((-f[0], -f[1], x[1, 0] - x[0, 0], x[1, 1] - x[0, 1],
                     lmp.extract_compute("p", 0, 1)[1]))
    return np.array(rows)


def field_deck(steps):
    """24 floes on a converging velocity field: failures, ridging across rank boundaries."""
    return header(dimension=2, boundary="p p p", box="0 594 0 396 -1 1") + f"""
fix th all property/atom d_thickness ghost yes
lattice sq 99.0
region fill block 0 5.5 0 3.5 -0.5 0.5
create_atoms 1 region fill
set type 1 diameter 100.0
set type 1 mass {RHO_I * math.pi * 2500.0}
set type 1 d_thickness 1.0
variable vx atom 0.2*sin(2*PI*x/594)
variable vy atom 0.15*cos(2*PI*y/396+1.0)
velocity all set v_vx v_vy 0
pair_style ice/floe rho_w {RHO_W} rho_i {RHO_I} g {G} ridging yes
pair_coeff 1 1 {E} {NU} {MU} 2e5 {ZETA}
neighbor 2 bin
write_dump all custom start.txt id x y z modify sort id format float %.17g
fix 1 all nve/sphere disc
timestep {DT}
compute p all pair ice/floe
thermo_style custom step c_p[1] c_p[2] c_p[3]
run {steps}
write_dump all custom pos.txt id xu yu vx vy radius d_thickness modify sort id format float %.17g
"""
