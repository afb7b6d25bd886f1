"""The static closed-form cases of the accuracy study: their error is set by the resolution of
the lattice (or is none at all), not by the time step.

* A cantilever of N beam elements under its own weight. The elements are exact for nodal loads
  (cubic Hermite), so the only error is that of lumping the weight q h on each particle: the tip
  deflection is sum_i q h x_i^2 (3L - x_i)/(6EI) = (q L^4/8EI)(1 + 4/(3N) + 1/(3N^2)), order 1
  in h/L.
* A hexagonal or square sheet floating on springs under a point load (Hetényi 1946), against
  the thin-plate solution w0 = F/(8 sqrt(D rho_w g)). w0 = (F/4pi^2) integral d^2q/(D(q) q^4 +
  k): the hexagonal lattice is isotropic in bending, with D(q) = D (1 + O(q^2 a^2)), and the
  integral stops at its Brillouin zone, q ~ 1/a; both change w0 by O((a/l)^2), the first with a
  factor ln(l/a) (the integrand falls as 1/q at large q): order 2, but (a/l)^2 ln(C/(a/l)) has
  the local slope 2 - 1/ln(C/(a/l)), between 1 and 2 wherever ln(C l/a) >= 1, so the order read
  from a/l = 1/6 ... 2/3 is checked within 1 of 2. The square lattice has no Poisson coupling: its twisting stiffness GJ/a
  differs from D (icedem.lattice reports the ratio), so it converges to another plate and its
  error tends to a constant, order 0.
* A sphere floating at rest (ice/buoyancy) and a sphere driven through still water at its
  terminal velocity (ice/drag). Both are fixed points of the scheme that do not depend on dt:
  at rest the buoyancy balances the weight exactly, and the implicit drag update
  v1 = (v0 + dt F/m)/(1 + dt c|v0|/m) has v1 = v0 exactly where c v0^2 = F. Expected: no error
  above round-off at any step.
"""

from __future__ import annotations

import math

from scipy.optimize import brentq

from icedem import deck, lattice, plate

from .cases import ONE_PARTICLE, RHO, RHO_W, G, Case, _value

# ---- cantilever under its own weight -------------------------------------------------------------

L_CANTILEVER, E_CANT, R_SECTION, MU, G_CANT = 8.0, 1.0e9, 0.5, 700.0, 0.01


def cantilever_deflection() -> float:
    """q L^4/(8 EI) of the continuous cantilever, q = mu g (Timoshenko & Gere 1961)."""
    EI = E_CANT * math.pi * R_SECTION**4 / 4.0
    return MU * G_CANT * L_CANTILEVER**4 / (8.0 * EI)


def _cantilever_run(h_over_L, workdir):
    """Relaxed by fix viscous at the continuum's critical rate for its first mode, for 60/omega1:
    the coarse chains' first mode lies lower and is overdamped by that rate, so it needs the
    longer run (14/omega1 left 3 % at N = 2)."""
    n = int(round(1.0 / h_over_L))
    h = L_CANTILEVER / n
    atoms = "\n".join(f"create_atoms 1 single {k * h!r} 0 0 units box" for k in range(n + 1))
    EI = E_CANT * math.pi * R_SECTION**4 / 4.0
    omega1 = 1.8751**2 * math.sqrt(EI / (MU * L_CANTILEVER**4))
    text = f"""
units si
atom_style bpm/sphere
atom_modify map array
boundary f f f
newton on off
comm_modify vel yes
region box block -1 {L_CANTILEVER + 1} -2 2 -2 2
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
{atoms}
set type 1 diameter {h!r}
set type 1 mass {MU * h!r}
pair_style zero {1.5 * h!r}
pair_coeff * *
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break no
bond_coeff 1 {E_CANT} 0.3 1e12 1e12 0.0 section circle {R_SECTION}
create_bonds many all all 1 {0.99 * h!r} {1.01 * h!r}
special_bonds lj 1 1 1 coul 1 1 1
group clamp id 1
fix integrate all nve/bpm/sphere
fix weight all gravity {G_CANT} vector 0 0 -1
fix clamp clamp freeze
fix relax all viscous {2 * MU * h * omega1!r}
compute dtc all ice/timestep
run 0
timestep $(0.5*c_dtc)
run $(ceil({60.0 / omega1!r}/dt))
print "deflection $(-z[{n + 1}]:%.17g)"
"""
    return _value(deck.run("cantilever", workdir, text=text).log, "deflection")


# ---- floating plate under a point load -----------------------------------------------------------

H_PLATE, NU_PLATE, A_PLATE, F_PLATE = 1.0, 0.3, 1.0, 1.0e3
# sheet side in l: free edges at 10 l change w0 by < 1e-4 (0.15 % at 7 l, 0.34 % at 5 l)
SIDE_PLATE = 20.0


def _plate_run(kind, a_over_l, workdir):
    """w0 measured / w0 of the thin plate, on a sheet SIDE_PLATE l wide, spacing 1 m, l = 1/a_over_l m
    (the water of icedem.lattice, which the plate solution uses)."""
    ell = A_PLATE / a_over_l
    rho_w, g = lattice.RHO_WATER, lattice.G
    E = ell**4 * 12 * (1 - NU_PLATE**2) * rho_w * g / H_PLATE**3
    nx = int(math.ceil(SIDE_PLATE * ell / A_PLATE)) + 1
    ny = nx if kind == "square" else int(math.ceil(nx * 2 / math.sqrt(3)))
    s = lattice.sheet(kind, nx, ny, A_PLATE, H_PLATE, E, NU_PLATE)
    workdir.mkdir(parents=True, exist_ok=True)
    s.write_data(workdir / "sheet.data")
    foundation, k = plate.spring_foundation(s, rho_w, g)
    ic = plate.central_particle(s)
    text = plate.relaxation("sheet.data", s, ic, F_PLATE, plate.foundation_omega(s, k), 12.0,
                            foundation)
    text += f'print "w0 $(-z[{ic + 1}]:%.17g)"\n'
    w0 = _value(deck.run("plate", workdir, text=text).log, "w0")
    return w0 / lattice.point_load_deflection(F_PLATE, s.D_target, rho_w, g)


# ---- a floating sphere and a sphere at terminal velocity ---------------------------------------

R_BALL = 0.5


def floating_draft() -> float:
    """Draft d of a sphere of density rho_i: rho_w pi d^2 (3r - d)/3 = rho_i 4/3 pi r^3."""
    mass = RHO * 4.0 / 3.0 * math.pi * R_BALL**3
    return brentq(lambda d: RHO_W * math.pi * d * d * (3 * R_BALL - d) / 3.0 - mass,
                  0.0, 2 * R_BALL, xtol=1e-16)


def _heave_omega_sphere(waterplane=None):
    """sqrt(rho_w g A_w / m) at the floating draft, or for the given water-plane area."""
    d = floating_draft()
    mass = RHO * 4.0 / 3.0 * math.pi * R_BALL**3
    area = math.pi * (2 * R_BALL * d - d * d) if waterplane is None else waterplane
    return math.sqrt(RHO_W * G * area / mass)


def _draft_run(factor, workdir, critical):
    """Released 5 cm above its draft, damped at zeta = 0.05 by fix viscous (critical damping
    would be unstable at the coarse steps: an explicit dashpot needs omega dt <= 2(sqrt(1 +
    zeta^2) - zeta), docs/compute_ice_timestep.md) for 800/omega (residual e^-40 ~ 4e-18)."""
    omega = _heave_omega_sphere()
    dt = factor * critical
    mass = RHO * 4.0 / 3.0 * math.pi * R_BALL**3
    z0 = R_BALL - floating_draft() + 0.05
    text = ONE_PARTICLE + f"""
create_atoms 1 single 0 0 {z0!r} units box
set atom 1 diameter {2 * R_BALL} density {RHO}
fix grav all gravity {G} vector 0 0 -1
fix float all ice/buoyancy {RHO_W} 0.0 g {G}
fix relax all viscous {2 * 0.05 * mass * omega!r}
fix move all nve/sphere
timestep {dt!r}
run {int(math.ceil(800.0 / omega / dt))}
print "draft $({R_BALL!r}-z[1]:%.17g)"
"""
    return _value(deck.run("draft", workdir, text=text).log, "draft")


F_PUSH, CD_BALL = 100.0, 1.0


def terminal_speed() -> float:
    """v = sqrt(F/c), c = 0.5 rho_w Cd pi r^2 (Morison form drag)."""
    return math.sqrt(F_PUSH / (0.5 * RHO_W * CD_BALL * math.pi * R_BALL**2))


def _terminal_tau():
    mass = RHO * 4.0 / 3.0 * math.pi * R_BALL**3
    return mass / (0.5 * RHO_W * CD_BALL * math.pi * R_BALL**2 * terminal_speed())


def _terminal_run(factor, workdir, tau):
    """Start at rest, pushed by F for 40 tau (a relative residual ~ 4 e^-80 of the approach
    v = v_t tanh(t / tau))."""
    dt = factor * tau
    text = ONE_PARTICLE + f"""
create_atoms 1 single 0 0 0 units box
set atom 1 diameter {2 * R_BALL} density {RHO}
fix push all addforce {F_PUSH} 0 0
fix drag all ice/drag {RHO_W} {CD_BALL} 100.0
fix move all nve/sphere
timestep {dt!r}
run {int(math.ceil(40.0 / factor))}
print "speed $(vx[1]:%.17g)"
"""
    return _value(deck.run("terminal", workdir, text=text).log, "speed")


# ---- the list ----------------------------------------------------------------------------------

RESOLUTIONS = {"smoke": [0.5, 0.25, 0.125, 1 / 16], "full": [0.5, 0.25, 0.125, 1 / 16, 1 / 32]}
PLATE_SPACINGS = {"smoke": [1 / 1.5, 0.5, 1 / 3], "full": [1 / 1.5, 0.5, 1 / 3, 0.25, 1 / 6]}


def static_cases(size: str, factors: list) -> list:
    plate_order = ("isotropic in bending: its bending law and its Brillouin zone change w0 by "
                   "O((a/l)^2 ln(l/a)), a local slope between 1 and 2 here")
    cases = [
        Case("cantilever_weight", "tip deflection of a cantilever under its own weight "
             "(ice/beam, N elements)", "h / L", RESOLUTIONS[size], 1.0,
             "the elements are exact for nodal loads; lumping the weight gives "
             "1 + 4/(3N) + 1/(3N^2)", "tip deflection (m)", cantilever_deflection(),
             _cantilever_run, asymptotic=0.26),
        Case("plate_hexagonal", "floating plate under a point load, hexagonal lattice (Hetényi)",
             "a / l", PLATE_SPACINGS[size], 2.0, plate_order, "w0 / thin-plate w0", 1.0,
             lambda s, wd: _plate_run("hexagonal", s, wd), asymptotic=0.51, order_tolerance=1.0),
        Case("plate_square", "floating plate under a point load, square lattice (Hetényi)",
             "a / l", PLATE_SPACINGS[size], 0.0,
             "no Poisson coupling: its twisting stiffness GJ/a is not D, so it converges to "
             "another plate", "w0 / thin-plate w0", 1.0,
             lambda s, wd: _plate_run("square", s, wd), asymptotic=0.51),
    ]
    # the fix's own step check: 2/omega over the largest water-plane area, pi r^2
    critical = 2 / _heave_omega_sphere(math.pi * R_BALL**2)
    cases.append(Case(
        "floating_draft", "draft of a floating sphere at rest (ice/buoyancy)",
        "dt / (2/omega_max)", factors, None,
        "at rest the buoyancy of the sphere cap balances the weight, at any step",
        "draft (m)", floating_draft(), lambda f, wd: _draft_run(f, wd, critical), critical))
    cases.append(Case(
        "terminal_velocity", "terminal velocity of a pushed sphere in still water (ice/drag)",
        "dt / tau", [2.0, 1.0, 0.3, 0.1, 0.03], None,
        "the implicit update's fixed point is c v^2 = F, at any step",
        "speed (m/s)", terminal_speed(), lambda f, wd: _terminal_run(f, wd, _terminal_tau()),
        _terminal_tau()))
    return cases
