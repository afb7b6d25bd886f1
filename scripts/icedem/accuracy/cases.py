"""The closed-form cases of the accuracy study.

Each case is a small deck run through icedem.deck at one setting (a time-step factor), with the
quantity it measures, that quantity's analytic value, and the convergence order the scheme
predicts, with its derivation:

* velocity Verlet (fix nve/bpm/sphere, nve/sphere) integrates a linear oscillator of frequency
  omega with the phase error omega_h = (2/dt) asin(omega dt/2), so a period is off by
  (omega dt)^2/24 + O(dt^4): order 2 in dt, from any stable step;
* the implicit drag update v' = v/(1 + c|v|dt/m) is the exact solution of m dv/dt = -c|v|v over
  one step, applied to the half-step velocities; the full-step velocity LAMMPS reports is the
  mean of two of them (v_n = v_(n-1/2) + dt/2 f/m), off the exact solution by O(dt^2): order 2;
* a discrete impact starts and ends between steps, at a phase that changes with dt. Without
  damping velocity Verlet is time-reversible, so the errors at onset and at separation cancel
  to first order: order 2. The dashpot sees half-step velocities, half a step late, which
  breaks that symmetry: with damping the restitution is off by O(dt), order 1;
* a bond breaks at the first step whose stress exceeds the strength: under a pull at speed v the
  stretch at failure overshoots by up to v dt, order 1.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from icedem import deck

# a bonded pair of spheres, d = 1 m, 1 m apart (a circle section of radius 0.5 m)
E_BEAM, NU_BEAM, RHO = 1.0e9, 0.3, 900.0
R_SPHERE, L_BOND = 0.5, 1.0
MASS = RHO * 4.0 / 3.0 * math.pi * R_SPHERE**3
INERTIA = 0.4 * MASS * R_SPHERE**2


@dataclass
class Case:
    name: str
    title: str
    variable: str               # what the study varies: "dt / critical step" or "dt / tau"
    settings: list              # the values of that variable, coarse to fine
    expected_order: float | None    # None: exact (no error above round-off)
    derivation: str
    quantity: str
    analytic: float = 0.0
    run: object = None          # run(setting, workdir) -> measured value
    critical: float = 0.0       # the step the settings are fractions of (s); 0: not a step
    absolute: bool = False      # error |value - analytic| (a number in [0, 1]) instead of relative
    asymptotic: float = 0.3     # orders are fitted over settings at most this
    order_tolerance: float = 0.5    # the observed order agrees within this of the expected one


def _value(log, key):
    found = re.findall(rf"^{key} (\S+)$", log, flags=re.M)
    if not found:
        raise RuntimeError(f"accuracy: the run printed no '{key}' line")
    return float(found[-1])


def _crossing_period(times, signal):
    """Period from the zero crossings of a sampled oscillation (linear interpolation, which is
    exact to third order at a crossing, where a sine has no curvature)."""
    s = np.sign(signal)
    k = np.nonzero(s[:-1] * s[1:] < 0)[0]
    t = times[k] - signal[k] * (times[k + 1] - times[k]) / (signal[k + 1] - signal[k])
    if len(t) < 3:
        raise RuntimeError("accuracy: fewer than three zero crossings recorded")
    return 2.0 * (t[-1] - t[0]) / (len(t) - 1)


def _read_trace(path):
    data = np.loadtxt(path, comments="#")
    return data[:, 0], data[:, 1]


# ---- bonded pair: one element of cantilever --------------------------------------------------

def _pair_deck(extra: str) -> str:
    """Sphere 1 clamped (frozen), sphere 2 free, one ice/beam bond along x, no gravity."""
    return f"""
units si
atom_style bpm/sphere
atom_modify map array
boundary f f f
newton on off
comm_modify vel yes
region box block -2 3 -2 2 -2 2
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {L_BOND} 0 0 units box
set type 1 diameter {2 * R_SPHERE} density {RHO}
pair_style zero 1.5
pair_coeff * *
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break no dtcheck no
bond_coeff 1 {E_BEAM} {NU_BEAM} 1e12 1e12 0.0
create_bonds single/bond 1 1 2
special_bonds lj 1 1 1 coul 1 1 1
group clamp id 1
group tip id 2
fix integrate all nve/bpm/sphere
fix clamp clamp freeze
compute dtc all ice/timestep
thermo_style custom step c_dtc
run 0
print "critical $(c_dtc:%.17g)"
{extra}
"""


def beam_critical_step(workdir) -> float:
    """The critical step ice/timestep reports for the bonded pair."""
    return _value(deck.run("pair", workdir, text=_pair_deck("")).log, "critical")


def bending_modes():
    """Frequencies and first mode shape of the single-element cantilever: tip deflection w and
    rotation theta, K = EI/L^3 [[12, -6L], [-6L, 4L^2]] (Przemieniecki 1968), M = diag(m, I_p)."""
    EI = E_BEAM * math.pi * R_SPHERE**4 / 4.0
    L = L_BOND
    K = EI / L**3 * np.array([[12.0, -6.0 * L], [-6.0 * L, 4.0 * L * L]])
    M = np.diag([MASS, INERTIA])
    lam, vec = np.linalg.eig(np.linalg.solve(M, K))
    order = np.argsort(lam.real)
    omega = np.sqrt(lam.real[order])
    shape = vec[:, order[0]].real
    return omega, shape / shape[0]


def _bending_run(factor, workdir, critical):
    omega, shape = bending_modes()
    w0 = 1e-4
    theta = w0 * shape[1]                    # the first mode's tip rotation for deflection w0
    dt = factor * critical
    period = 2 * math.pi / omega[0]
    steps = int(3.3 * period / dt) + 2
    # deflection along +z, with the tip turned by theta about -y (slope dw/dx = theta)
    extra = f"""
set atom 2 z {w0!r}
set atom 2 quat 0 -1 0 {math.degrees(theta)!r}
timestep {dt!r}
fix trace all print 1 "$(time:%.17g) $(z[2]:%.17g)" file tip.txt screen no
run {steps}
"""
    deck.run("bending", workdir, text=_pair_deck(extra))
    return _crossing_period(*_read_trace(workdir / "tip.txt"))


def _torsion_run(factor, workdir, critical):
    dt = factor * critical
    G = E_BEAM / (2 * (1 + NU_BEAM))
    J = math.pi * R_SPHERE**4 / 2.0
    omega = math.sqrt(G * J / (L_BOND * INERTIA))
    steps = int(3.3 * 2 * math.pi / omega / dt) + 2
    extra = f"""
set atom 2 quat 1 0 0 {math.degrees(1e-3)!r}
compute om all property/atom omegax
variable wxa atom c_om
variable wx equal v_wxa[2]
timestep {dt!r}
fix trace all print 1 "$(time:%.17g) $(v_wx:%.17g)" file spin.txt screen no
run {steps}
"""
    deck.run("torsion", workdir, text=_pair_deck(extra))
    return _crossing_period(*_read_trace(workdir / "spin.txt"))


def _pull_run(factor, workdir, critical, speed=0.01, sigma_t=1.0e6):
    dt = factor * critical
    extra = f"""
bond_style ice/beam break yes dtcheck no
bond_coeff 1 {E_BEAM} {NU_BEAM} {sigma_t} 1e12 0.0
fix breaks all ice/beam/breaks
unfix integrate
fix integrate clamp nve/bpm/sphere
timestep {dt!r}
fix pull tip move linear {speed} 0 0
variable nb equal f_breaks
fix stop all halt 1 v_nb > 0.5 error continue
run {int(3 * sigma_t * L_BOND / E_BEAM / speed / dt) + 10}
print "stretch $(x[2]-{L_BOND}:%.17g)"
"""
    return _value(deck.run("pull", workdir, text=_pair_deck(extra)).log, "stretch")


# ---- floating column: heave ------------------------------------------------------------------

H_COLUMN, RHO_W, G = 1.0, 1000.0, 9.81

# one particle in water: periodic sides, a fixed bottom and top far from it
ONE_PARTICLE = """
units si
atom_style sphere
atom_modify map array
boundary p p f
region box block -2 2 -2 2 -5 5
create_box 1 box
"""


def heave_omega():
    """A column of height H floats with the linear restoring force rho_w g A d: omega^2 =
    rho_w g / (rho_i H)."""
    return math.sqrt(RHO_W * G / (RHO * H_COLUMN))


def _heave_run(factor, workdir, critical):
    dt = factor * critical
    draft = H_COLUMN * RHO / RHO_W
    z_eq = H_COLUMN / 2 - draft              # centre height at rest, water level 0
    steps = int(3.3 * 2 * math.pi / heave_omega() / dt) + 2
    text = ONE_PARTICLE + f"""
create_atoms 1 single 0 0 {z_eq + 0.05!r} units box
set atom 1 diameter 1.0 mass {RHO * 1.0 * H_COLUMN!r}
fix grav all gravity {G} vector 0 0 -1
fix float all ice/buoyancy {RHO_W} 0.0 g {G} shape column {H_COLUMN} {RHO}
fix move all nve/sphere
timestep {dt!r}
fix trace all print 1 "$(time:%.17g) $(z[1]-({z_eq!r}):%.17g)" file heave.txt screen no
run {steps}
"""
    deck.run("heave", workdir, text=text)
    return _crossing_period(*_read_trace(workdir / "heave.txt"))


# ---- submerged sphere: drag coast-down ---------------------------------------------------------

CD = 1.0


def coast_tau():
    """m / (c v0) of a submerged sphere, c = 0.5 rho_w Cd pi r^2, v0 = 1 m/s."""
    c = 0.5 * RHO_W * CD * math.pi * R_SPHERE**2
    return MASS / (c * 1.0)


def _coast_run(factor, workdir, tau):
    dt = factor * tau
    steps = int(round(10 * tau / dt))
    text = ONE_PARTICLE + f"""
create_atoms 1 single 0 0 0 units box
set atom 1 diameter {2 * R_SPHERE} density {RHO}
velocity all set 1.0 0 0
fix drag all ice/drag {RHO_W} {CD} 100.0
fix move all nve/sphere
timestep {dt!r}
run {steps}
print "speed $(vx[1]:%.17g)"
print "time $(time:%.17g)"
"""
    log = deck.run("coast", workdir, text=text).log
    t = _value(log, "time")
    want = 1.0 / (1.0 + t / tau)             # v0 / (1 + c v0 t / m)
    return _value(log, "speed") / want       # the error is measured against 1


# ---- head-on impact: restitution ---------------------------------------------------------------

E_CONTACT = 1.0e7


def contact_omega():
    """sqrt(k_n / m*), k_n = E R* (ice/contact), R* = r/2, m* = m/2 for two equal spheres."""
    return math.sqrt(E_CONTACT * R_SPHERE / 2 / (MASS / 2))


def _restitution_run(factor, workdir, critical, zeta, phases=4):
    """Restitution of a head-on impact at 1 m/s, as e_th + the RMS of e - e_th over ``phases``
    contact onsets spread evenly over one step (the gap closes at 1 m/s): the error of one
    impact depends on where in a step contact begins."""
    dt = factor * critical
    omega = contact_omega()
    t_contact = math.pi / (omega * math.sqrt(1 - zeta * zeta))
    errors = []
    for k in range(phases):
        gap = 1e-3 + (k + 0.5) / phases * 1.0 * dt
        steps = int((2.5 * t_contact + gap) / dt) + 5
        text = f"""
units si
atom_style sphere
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
region box block -3 3 -2 2 -2 2
create_box 1 box
create_atoms 1 single 0 0 0 units box
create_atoms 1 single {2 * R_SPHERE + gap!r} 0 0 units box
set type 1 diameter {2 * R_SPHERE} density {RHO}
velocity all set 0 0 0
set atom 1 vx 0.5
set atom 2 vx -0.5
pair_style ice/contact dtcheck no
pair_coeff 1 1 {E_CONTACT} 0.3 0.0 0 {zeta}
neighbor 0.1 bin
fix move all nve/sphere
timestep {dt!r}
run {steps}
print "e $((vx[2]-vx[1])/1.0:%.17g)"
"""
        e = _value(deck.run("impact", workdir / f"phase{k}", text=text).log, "e")
        errors.append(e - restitution(zeta))
    return restitution(zeta) + math.sqrt(np.mean(np.square(errors)))


def restitution(zeta):
    """e = exp(-zeta pi / sqrt(1 - zeta^2)) of the linear spring-dashpot (Schwager & Poeschel 2007)."""
    return math.exp(-zeta * math.pi / math.sqrt(1 - zeta * zeta))


# ---- the list ----------------------------------------------------------------------------------

DT_FACTORS = {"smoke": [0.9, 0.3, 0.1, 0.03, 0.01], "full": [0.9, 0.6, 0.3, 0.2, 0.1, 0.06, 0.03, 0.02]}


def dynamic_cases(size: str, workdir) -> list:
    factors = DT_FACTORS[size]
    crit = beam_critical_step(workdir / "critical")
    omega, _ = bending_modes()
    G_ = E_BEAM / (2 * (1 + NU_BEAM))
    torsion_omega = math.sqrt(G_ * math.pi * R_SPHERE**4 / 2 / (L_BOND * INERTIA))
    verlet = ("velocity Verlet: omega_h = (2/dt) asin(omega dt/2), a period error "
              "(omega dt)^2/24")
    cases = [
        Case("bending_period", "first bending period of a one-element cantilever (3D)",
             "dt / critical step", factors, 2.0, verlet, "period (s)", 2 * math.pi / omega[0],
             lambda f, wd: _bending_run(f, wd, crit), crit),
        Case("torsion_period", "torsion period of a bonded pair (3D)", "dt / critical step",
             factors, 2.0, verlet, "period (s)", 2 * math.pi / torsion_omega,
             lambda f, wd: _torsion_run(f, wd, crit), crit),
        Case("heave_period", "heave period of a floating column (ice/buoyancy shape column)",
             "dt / critical step", factors, 2.0, verlet, "period (s)",
             2 * math.pi / heave_omega(), lambda f, wd: _heave_run(f, wd, 2 / heave_omega()),
             2 / heave_omega()),
        Case("coast_down", "drag coast-down of a submerged sphere to t = 10 tau (ice/drag)",
             "dt / tau", [2.0, 1.0, 0.3, 0.1, 0.03] if size == "full" else [1.0, 0.3, 0.1, 0.03],
             2.0, "the half-step velocities follow the exact solution; the full-step velocity "
             "is their mean, off by O(dt^2)",
             "v(10 tau) / closed form", 1.0, lambda f, wd: _coast_run(f, wd, coast_tau()),
             coast_tau()),
        Case("breaking_stretch", "stretch at failure of a bond pulled at 0.01 m/s (sigma_t 1 MPa)",
             "dt / critical step", factors, 1.0,
             "breaks at the first step past the strength: overshoot up to v dt",
             "stretch at failure (m)", 1.0e6 * L_BOND / E_BEAM,
             lambda f, wd: _pull_run(f, wd, crit), crit),
    ]
    crit_contact = 2 / contact_omega()
    for zeta in ((0.0, 0.3, 0.6, 0.9) if size == "full" else (0.0, 0.6)):
        cases.append(Case(
            f"restitution_zeta{zeta:g}", f"restitution of a head-on impact, zeta = {zeta:g} "
            "(ice/contact)", "dt / (2/omega_n)", factors, 2.0 if zeta == 0 else 1.0,
            "without damping the scheme is time-reversible and the onset and separation errors "
            "cancel to first order" if zeta == 0 else
            "the dashpot sees half-step velocities, half a step late",
            "restitution e (e_th + RMS error over 4 onset phases)", restitution(zeta),
            lambda f, wd, z=zeta: _restitution_run(f, wd, crit_contact, z), crit_contact,
            absolute=True))
    return cases
