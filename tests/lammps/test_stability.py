"""The stability suite: stiff, thin, thick, fast, mixed and extreme scenes, every one run with
``fix ice/guard`` on.

Each case either runs stably (no error, no NaN, no lost atom, energy bounded by what was put in,
and its physics within a stated tolerance) or stops at once with an error that names the limit
it broke: a style's own time-step check (docs/compute_ice_timestep.md, docs/pair_ice_contact.md,
docs/pair_ice_floe.md, docs/fix_ice_buoyancy.md) or one of fix ice/guard's causes
(docs/fix_ice_guard.md).

Time steps are always fractions of the limit that the style itself reports (compute
ice/timestep for ice/beam, the limit named in the error message of the others), so the suite
holds every style to its own bound.

**The energy bound of a stable step.** For one linear mode of frequency omega, velocity Verlet
conserves exactly H~ = v^2/2 + omega^2 x^2 (1 - W^2/4)/2, W = omega dt, so the energy measured at
full steps, E = v^2/2 + omega^2 x^2/2, stays within H~ <= E <= H~/(1 - W^2/4): it may swing by the
factor 1/(1 - W^2/4), and never more. Summed over the modes of a lattice (each with W at most the
largest, W_max), the total energy never exceeds E_0/(1 - W_max^2/4). Dashpots only remove energy
from that shadow energy. At a fraction f of the undamped limit 2/omega_max, W_max <= 2f, so the
bound is E_0/(1 - f^2): 1.33 at f = 0.5, 5.3 at f = 0.9. Steps above the limit grow exponentially
(the amplification of the fastest mode at 1.1x is 2.4 per step), so that bound is passed by orders
of magnitude within a few dozen steps. Where the damped limit is stricter, W_max is smaller, and
the bound is tighter than stated (it is kept as the stated tolerance).
"""

import math
import re

import numpy as np
import pytest

from conftest import lammps_error
from contact_util import header, sphere_mass
from float_util import cap_volume
from scipy.optimize import brentq

GUARD = "fix guard all ice/guard every 1 overlap/every 1"
GUARD_STOP = re.compile(r"Fix ice/guard guard: step (\d+)[^:]*: (.*)")
ZETAS = [0.0, 0.5, 0.9]


def shadow_bound(f):
    """The largest factor by which a linear lattice's energy can swing at f times 2/omega_max."""
    return 1.0 / (1.0 - f * f)


# ---- the scenes of the time-step matrix: one per style, built at a given step -----------------

def beam_chain(zeta, dt, dtcheck="yes", n=10, E=1e9, radii=None):
    """n bonded spheres (r = 0.5 m, 1 m apart, E = 1 GPa, unbreakable) with small irregular
    transverse velocities: every bond mode (axial, shear, bending, torsion) is excited. With
    ``radii`` (a list), the spheres have those radii and touch."""
    radii = radii or [0.5] * n
    xs = [0.0]
    for k in range(1, n):
        xs.append(xs[-1] + radii[k - 1] + radii[k])
    atoms = "".join(f"create_atoms 1 single {x!r} 0 0\n" for x in xs)
    sizes = "".join(f"set atom {k + 1} diameter {2 * r!r}\n" for k, r in enumerate(radii))
    gaps = [radii[k] + radii[k + 1] for k in range(n - 1)]
    hi = max(radii)
    return f"""units si
dimension 3
boundary f f f
atom_style bpm/sphere
atom_modify map array
newton on off
comm_modify vel yes
region box block -5 {xs[-1] + 5} -8 8 -8 8
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
{atoms}{sizes}set type 1 density 900
pair_style zero {2.2 * hi}
pair_coeff * *
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break no dtcheck {dtcheck}
bond_coeff 1 {E} 0.3 1e12 1e12 {zeta}
create_bonds many all all 1 {0.9 * min(gaps)!r} {1.01 * max(gaps)!r}
special_bonds lj 1 1 1 coul 1 1 1
fix integrate all nve/bpm/sphere
variable vz atom 0.01*sin(3.7*id)
variable vy atom 0.01*cos(1.3*id)
velocity all set 0 v_vy v_vz
compute erot all erotate/sphere
compute kt all ke
variable energy equal pe+c_kt+c_erot
{GUARD}
timestep {dt!r}
"""


def contact_row(zeta, dt, dtcheck="yes", E=1e7, n=6, mu=0.3, offset=0.25):
    """One sphere (r = 0.5 m) at 0.5 m/s into n-1 at rest, 0.25 m off the row's axis, so that
    friction and spin take part: a cascade of n-1 oblique impacts."""
    atoms = f"create_atoms 1 single 0 {offset} 0\n" + "".join(
        f"create_atoms 1 single {1.013 + k} 0 0\n" for k in range(n - 1))
    return header(box="-5 30 -5 5 -5 5") + f"""{atoms}
set type 1 diameter 1.0
set type 1 density 900
group a id 1
pair_style ice/contact dtcheck {dtcheck}
pair_coeff 1 1 {E} 0.3 {mu} 0 {zeta}
neighbor 0.05 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
velocity a set 0.5 0 0
compute erot all erotate/sphere
compute kt all ke
variable energy equal pe+c_kt+c_erot
{GUARD}
timestep {dt!r}
"""


def floe_row(zeta, dt, dtcheck="yes", n=4):
    """One floe (r = 2 m, h = 1 m, 0.1 m/s) into n-1 floes at rest, in a plan view: the contacts
    stay intact (peak force 2.4e4 N, K_Ic h^1.5 = 1e5 N)."""
    atoms = "create_atoms 1 single 0 0 0\n" + "".join(
        f"create_atoms 1 single {4.02 + 4.0 * k} 0 0\n" for k in range(n - 1))
    return header(dimension=2, boundary="f f p", box="-20 40 -20 20 -0.5 0.5") + f"""
fix th all property/atom d_thickness ghost yes
{atoms}set type 1 diameter 4.0
set type 1 density/disc 900
set type 1 d_thickness 1.0
group a id 1
pair_style ice/floe rho_w 1025 rho_i 900 g 9.81 dtcheck {dtcheck}
pair_coeff 1 1 1e7 0.3 0.3 1e5 {zeta}
neighbor 0.1 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere disc
fix 2 all enforce2d
velocity a set 0.1 0 0
compute erot all erotate/sphere
compute kt all ke
variable energy equal pe+c_kt+c_erot
{GUARD}
timestep {dt!r}
"""


R_HEAVE = 0.5
M_HEAVE = sphere_mass(R_HEAVE)
OMEGA_HEAVE = math.sqrt(1025 * 9.81 * math.pi * R_HEAVE ** 2 / M_HEAVE)
Z0_HEAVE = 0.2
# the floating draft: rho_w V_cap(h*) = rho_i V
H_STAR = brentq(lambda h: 1025 * cap_volume(R_HEAVE, h) - M_HEAVE, 0.0, 2 * R_HEAVE, xtol=1e-15)
# the energy at rest there (gravity m g z + buoyancy rho_w g pi (r h^3/3 - h^4/12)), subtracted so that
# the heave's energy is measured from its minimum
E_REST_HEAVE = (M_HEAVE * 9.81 * (R_HEAVE - H_STAR)
                + 1025 * 9.81 * math.pi * (R_HEAVE * H_STAR ** 3 / 3 - H_STAR ** 4 / 12))


def heave_cd(zeta):
    """Form-drag coefficient whose linearised damping ratio at the starting heave speed
    omega*z0 is zeta: Gamma = rho_w Cd A omega z0 / 2 = 2 zeta m omega, A = pi r^2. The heave has no
    linear dashpot; its only damping is the quadratic drag of fix ice/drag."""
    return 4 * M_HEAVE * zeta / (1025 * math.pi * R_HEAVE ** 2 * Z0_HEAVE)


def heave(zeta, dt, dtcheck="yes", z0=Z0_HEAVE):
    """A floating sphere (r = 0.5 m) released Z0 above its floating position, with gravity,
    buoyancy and drag (fix_modify energy on, so pe holds the gravity and buoyancy potentials)."""
    return header(box="-5 5 -5 5 -40 40") + f"""
create_atoms 1 single 0 0 {R_HEAVE - H_STAR + z0!r}
set type 1 diameter {2 * R_HEAVE}
set type 1 density 900
fix 1 all nve/sphere
fix g all gravity 9.81 vector 0 0 -1
fix_modify g energy yes
fix b all ice/buoyancy 1025 0.0 dtcheck {dtcheck}
fix_modify b energy yes
fix d all ice/drag 1025 {heave_cd(zeta)!r} 0.0
compute erot all erotate/sphere
compute kt all ke
variable energy equal pe+c_kt+c_erot-{E_REST_HEAVE!r}
{GUARD}
timestep {dt!r}
"""


SCENES = {"ice/beam": beam_chain, "ice/contact": contact_row, "ice/floe": floe_row, "ice/buoyancy": heave}
ERRORS = {"ice/beam": "exceeds the critical time step", "ice/contact": "exceeds the critical contact step",
          "ice/floe": "exceeds the critical contact step", "ice/buoyancy": "exceeds the critical heave step"}


def reported_limit(make_lmp, style, zeta, **kw):
    """The critical step the style reports for its scene."""
    scene = SCENES[style]
    if style == "ice/beam":
        lmp = make_lmp()
        lmp.commands_string(scene(zeta, 1e-9, **kw) + "compute dtc all ice/timestep\nrun 0\n")
        return lmp.extract_compute("dtc", 0, 0)
    msg = lammps_error(make_lmp(), scene(zeta, 1e3, **kw) + "run 0\n")
    found = re.search(ERRORS[style] + r" ([0-9.eE+-]+) \(ratio", msg)
    assert found, msg
    return float(found.group(1))


def energies(lmp, steps, sample=1):
    """Total energy (kinetic, rotational, pair, bond, fix potentials) at the start and every
    ``sample`` steps; raises the LAMMPS error if the run is stopped."""
    lmp.command("run 0")
    e = [lmp.extract_variable("energy")]
    for _ in range(steps // sample):
        lmp.command(f"run {sample} pre no post no")
        e.append(lmp.extract_variable("energy"))
    return np.array(e)


# steps of each scene: 3000 steps for the chain (many periods of its fastest modes), and for the
# others long enough for the whole cascade (contacts), or for dozens of heave periods, at any factor
def steps_of(style, dt):
    return {"ice/beam": 3000, "ice/contact": int(1.0 / dt), "ice/floe": int(20 / dt),
            "ice/buoyancy": int(120 / dt)}[style]


# What happens above the limit with the style's check off ('dtcheck no'), as measured on these
# scenes (a control: it shows what the check prevents):
#   guard:CAUSE - fix ice/guard stops the run with that cause;
#   bounded     - the run completes and its energy never exceeds 2 E_0 (the style's bound is
#                 conservative there: the measured onsets are 1.2-1.45x for the chain and the
#                 undamped contacts, > 3x for damped contacts; the quadratic drag widens the heave
#                 limit, docs/fix_ice_buoyancy.md);
# (the undamped heave at 1.1x heaves until it leaves the box through its floor, which the guard
# stops;)
#   gains       - the run completes with its energy grown past 2 E_0 (the limit is real), and
#                 nothing stops it: the heave's energy comes in through the buoyancy force, which
#                 the guard counts as external work; the undamped floe impact gains it in a burst
#                 of 3 steps, over before the guard's energy check arms (see
#                 test_guard_catches_an_energy_burst_of_one_contact).
UNCHECKED = {
    ("ice/beam", 0.0): ("bounded", "guard:runaway"),
    ("ice/beam", 0.5): ("bounded", "guard:runaway"),
    ("ice/beam", 0.9): ("bounded", "guard:runaway"),
    ("ice/contact", 0.0): ("bounded", "guard:left the box"),
    ("ice/contact", 0.5): ("bounded", "bounded"),
    ("ice/contact", 0.9): ("bounded", "bounded"),
    ("ice/floe", 0.0): ("bounded", "gains"),
    ("ice/floe", 0.5): ("bounded", "bounded"),
    ("ice/floe", 0.9): ("bounded", "bounded"),
    ("ice/buoyancy", 0.0): ("guard:left the box", "gains"),
    ("ice/buoyancy", 0.5): ("bounded", "gains"),
    ("ice/buoyancy", 0.9): ("bounded", "gains"),
}
GUARD_CAUSES = {"runaway": "runaway kinetic energy", "left the box": "has left the box"}


@pytest.mark.parametrize("factor", [0.5, 0.9, 1.1, 2.0])
@pytest.mark.parametrize("zeta", ZETAS)
@pytest.mark.parametrize("style", list(SCENES))
def test_time_step_matrix(make_lmp, style, zeta, factor):
    """Each style's scene at a factor of the critical step the style reports for it, damping
    ratio zeta (for the heave, whose only damping is the quadratic drag, zeta is its linearised
    ratio at the starting heave speed).

    At 0.5x and 0.9x, with the check and the guard on: the run completes, and its energy (kinetic,
    rotational, stored, the gravity and buoyancy potentials) never exceeds E_0/(1 - f^2), the
    largest swing of a stable velocity-Verlet lattice (module docstring); nothing does work on
    these scenes, so E_0 is all that was put in. Damped (zeta > 0), more than a tenth of E_0 is
    dissipated by the end (the dashpots or the drag act), and the contact styles never exceed E_0
    at all (to round-off): their limit includes the dashpot's first-step condition, under which no
    impact gains energy (docs/pair_ice_contact.md).

    At 1.1x and 2x: the style refuses the step at the setup of the run, with an error that names
    its limit and the ratio; with its check off, the outcome of UNCHECKED is asserted."""
    limit = reported_limit(make_lmp, style, zeta)
    dt = factor * limit
    scene = SCENES[style]
    steps = steps_of(style, dt)
    sample = 10 if style == "ice/beam" else 1
    if factor < 1:
        lmp = make_lmp()
        lmp.commands_string(scene(zeta, dt))
        e = energies(lmp, steps, sample)
        assert lmp.get_thermo("step") == steps
        assert e[0] > 0 and np.all(np.isfinite(e))
        assert e.max() <= e[0] * shadow_bound(factor), (e.max() / e[0], shadow_bound(factor))
        if zeta > 0:
            assert e[-1] < 0.9 * e[0], e[-1] / e[0]
            if style in ("ice/contact", "ice/floe"):
                assert e.max() <= e[0] * (1 + 1e-12), e.max() / e[0] - 1
        return
    msg = lammps_error(make_lmp(), scene(zeta, dt) + "run 1\n")
    assert ERRORS[style] in msg and f"(ratio {factor:.4f})" in msg, msg
    assert "dtcheck no" in msg, msg
    outcome = UNCHECKED[(style, zeta)][0 if factor < 1.5 else 1]
    lmp = make_lmp()
    lmp.commands_string(scene(zeta, dt, dtcheck="no"))
    if outcome.startswith("guard:"):
        with pytest.raises(Exception) as err:
            energies(lmp, steps, sample)
        m = GUARD_STOP.search(str(err.value))
        assert m and GUARD_CAUSES[outcome[6:]] in m.group(2), str(err.value)
        assert int(m.group(1)) < steps
        return
    e = energies(lmp, steps, sample)
    assert lmp.get_thermo("step") == steps and np.all(np.isfinite(e))
    if outcome == "bounded":
        assert e.max() <= 2 * e[0], e.max() / e[0]
    else:
        assert e.max() > 2 * e[0], e.max() / e[0]


@pytest.mark.xfail(strict=True, reason="fix ice/guard arms its energy balance only after it has "
                   "seen the growth, so a gain completed within a few steps is never balanced")
def test_guard_catches_an_energy_burst_of_one_contact(make_lmp):
    """The undamped floe row at 2x its contact limit, check off: the first impact multiplies the
    kinetic energy by about 20 within 3 steps, with no external work and no stored energy to
    release (all of the gain unexplained), and then the floes coast. That is criterion (a) and
    (b) of the runaway check, relative to the step before the impact: the guard should stop it."""
    limit = reported_limit(make_lmp, "ice/floe", 0.0)
    lmp = make_lmp()
    lmp.commands_string(floe_row(0.0, 2 * limit, dtcheck="no"))
    with pytest.raises(Exception) as err:
        energies(lmp, 200)
    assert "runaway kinetic energy" in str(err.value)


def assert_stable(lmp, steps, sample=1, factor=0.5):
    """Run, and check what every stable case must show: all steps done (no guard stop, no
    style error), finite energies, never above the shadow bound of the step's factor."""
    e = energies(lmp, steps, sample)
    assert lmp.get_thermo("step") == steps
    assert np.all(np.isfinite(e)) and e[0] > 0
    assert e.max() <= e[0] * shadow_bound(factor), (e.max() / e[0], shadow_bound(factor))
    return e


# ---- stiff ice: 9 GPa --------------------------------------------------------------------------

def test_beams_at_9_gpa(make_lmp):
    """The chain with E = 9 GPa at 0.9x its limit, zeta = 0.5: stable (energy within the shadow
    bound, dissipating), and its reported limit is 1/3 of the 1 GPa chain's: every bond rate
    (stiffness and dashpot) scales with sqrt(E) at a fixed zeta, so the bound scales as 1/sqrt(E),
    to round-off."""
    soft = reported_limit(make_lmp, "ice/beam", 0.5)
    stiff = reported_limit(make_lmp, "ice/beam", 0.5, E=9e9)
    assert stiff == pytest.approx(soft / 3, rel=1e-9)
    lmp = make_lmp()
    lmp.commands_string(beam_chain(0.5, 0.9 * stiff, E=9e9))
    e = assert_stable(lmp, 3000, 10, 0.9)
    assert e[-1] < 0.9 * e[0]


def restitution(zeta):
    return math.exp(-math.pi * zeta / math.sqrt(1 - zeta * zeta))


@pytest.mark.parametrize("zeta", [0.0, 0.5])
def test_contacts_at_9_gpa(make_lmp, zeta):
    """Two spheres head-on with E = 9 GPa, at 0.9x the reported contact step (about 18 steps per
    contact at zeta = 0.5): stable, and over 4 onset phases the mean restitution is within 0.05
    of exp(-pi zeta/sqrt(1 - zeta^2)), the bound the contact test of the accepted step holds at
    10 MPa (docs/pair_ice_contact.md): the law and its limit are scale-free in E."""
    limit = reported_limit(make_lmp, "ice/contact", zeta, E=9e9, n=2, offset=0.0)
    dt = 0.9 * limit
    e = []
    for phase in (0.1, 0.35, 0.6, 0.85):
        text = contact_row(zeta, dt, E=9e9, n=2, offset=0.0).replace(
            "create_atoms 1 single 1.013 0 0", f"create_atoms 1 single {1.0 + (5 + phase) * 0.5 * dt!r} 0 0")
        lmp = make_lmp()
        lmp.commands_string(text)
        assert_stable(lmp, int(0.02 / dt), 1, 0.9)
        v = lmp.numpy.extract_atom("v")
        e.append((v[1, 0] - v[0, 0]) / 0.5)
    assert abs(np.mean(e) - restitution(zeta)) < 0.05, e


# ---- thin and thick ice ------------------------------------------------------------------------

def floating_strip(h, dt=None, n=8, E=1e9):
    """A strip of n particles, one plate cell each (a = h square cells, so the bonds have the
    section of the plate, rect a x h, and the particles' radius is h/2), with the plate's mass
    rho_i h a^2, floating as columns of height h (buoyancy and drag), released 0.05 of the draft
    above its rest height: its swing stays within the linear band of the column (0 < immersion < h)."""
    a = h
    mass = 900 * h * a * a
    draft = h * 900 / 1025
    z_rest = h / 2 - draft
    atoms = "".join(f"create_atoms 1 single {k * a!r} 0 {z_rest + 0.05 * draft!r}\n" for k in range(n))
    box = f"{-3 * a} {(n + 3) * a} {-3 * a} {3 * a} {-5 * h} {5 * h}"
    return f"""units si
dimension 3
boundary f f f
atom_style bpm/sphere
atom_modify map array
newton on off
comm_modify vel yes
region box block {box}
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
{atoms}set type 1 diameter {a!r}
set type 1 mass {mass!r}
pair_style zero {1.5 * a!r}
pair_coeff * *
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break yes
bond_coeff 1 {E} 0.3 1e6 1e6 0.1 section rect {a!r} {h!r}
create_bonds many all all 1 {0.9 * a!r} {1.1 * a!r}
special_bonds lj 1 1 1 coul 1 1 1
fix integrate all nve/bpm/sphere
fix g all gravity 9.81 vector 0 0 -1
fix b all ice/buoyancy 1025 0.0 shape column {h!r} 900
fix d all ice/drag 1025 1.0 0.0 shape column {h!r} 900
fix breaks all ice/beam/breaks
compute dtc all ice/timestep
{GUARD}
timestep {dt if dt else 1e-12!r}
""", z_rest


@pytest.mark.parametrize("h", [0.05, 10.0])
def test_thin_and_thick_floating_ice(make_lmp, h):
    """A strip of 0.05 m and of 10 m ice (1 GPa, cells as long as the ice is thick), released
    above its rest height, at half the smaller of the bonds' and the heave's limits: it heaves at
    omega^2 = rho_w g/(rho_i h) (the half-periods between crossings of the rest height within 2 %:
    the discrete frequency differs by (omega dt)^2/24 < 1e-3, and the quadratic drag shifts it by
    far less than its 1/t decay would need to reach 2 %), the amplitude decays, every
    particle heaves alike (to 1e-6 h: a uniform strip has no bending to excite), and no bond
    breaks; the guard stays silent throughout."""
    text, z_rest = floating_strip(h)
    lmp = make_lmp()
    lmp.commands_string(text + "run 0\n")
    heave_limit = 2 / math.sqrt(1025 * 9.81 / (900 * h))
    dt = 0.5 * min(lmp.extract_compute("dtc", 0, 0), heave_limit)
    omega = math.sqrt(1025 * 9.81 / (900 * h))
    period = 2 * math.pi / omega
    lmp = make_lmp()
    text, _ = floating_strip(h, dt)
    lmp.commands_string(text + "variable z equal z[1]\nvariable spread equal bound(all,zmax)-bound(all,zmin)\n"
                        "run 0\n")
    every = max(1, int(period / dt / 200))
    z, spread = [], 0.0
    for _ in range(int(3.2 * period / dt / every)):
        lmp.command(f"run {every} pre no post no")
        z.append(lmp.extract_variable("z") - z_rest)
        spread = max(spread, lmp.extract_variable("spread"))
    z = np.array(z)
    t = every * dt * np.arange(1, len(z) + 1)
    crossings = np.diff(t[:-1][np.sign(z[:-1]) != np.sign(z[1:])])
    assert len(crossings) >= 4
    assert np.all(np.abs(crossings / (period / 2) - 1) < 0.02), crossings / (period / 2)
    assert np.abs(z[len(z) // 2:]).max() < np.abs(z).max()
    assert spread < 1e-6 * h
    assert lmp.extract_fix("breaks", 0, 0) == 0


# ---- pushes at 2 m/s ---------------------------------------------------------------------------

def pushed(target, zeta=0.5, dt=None):
    """A sphere (r = 0.5 m) moved at 2 m/s by fix move into a target: 'block', one free sphere
    1.05 m ahead; 'chain', a chain of 10 bonded, breakable spheres across its path, hit at its
    middle. Contacts: E = 10 MPa, no plastic cap (so the guard checks their overlap bound)."""
    if target == "block":
        atoms = "create_atoms 1 single 1.05 0 0\n"
        bonds = "pair_style ice/contact\n"
    else:
        atoms = "".join(f"create_atoms 1 single {k - 4.5!r} 1.05 0\n" for k in range(10))
        bonds = ""
    text = f"""units si
dimension 3
boundary f f f
atom_style bpm/sphere
atom_modify map array
newton off off
comm_modify vel yes
region box block -12 40 -12 40 -8 8
create_box 1 box bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8
create_atoms 1 single 0 0 0
{atoms}set type 1 diameter 1.0
set type 1 density 900
group pusher id 1
group free subtract all pusher
pair_style ice/contact
pair_coeff 1 1 1e7 0.3 0.3 0 {zeta}
neighbor 0.3 bin
special_bonds lj 0 1 1 coul 0 1 1
bond_style ice/beam break yes
bond_coeff 1 1e8 0.3 2e5 2e5 {zeta}
"""
    if target == "chain":
        text += "create_bonds many free free 1 0.9 1.1\n"
    direction = "2.0 0 0" if target == "block" else "0 2.0 0"
    text += f"""special_bonds lj 1 1 1 coul 1 1 1
neigh_modify every 1 delay 0 check yes
fix m pusher move linear {direction}
fix integrate free nve/bpm/sphere
fix breaks all ice/beam/breaks
compute kt free ke
compute erot free erotate/sphere
compute p free momentum
variable energy equal pe+c_kt+c_erot
{GUARD}
timestep {dt if dt else 1e-9!r}
"""
    return text


def test_block_pushed_at_2_m_s(make_lmp):
    """A free block hit by a pusher at V = 2 m/s (prescribed motion: the relative coordinate has
    the block's mass m, and the dashpot, 2 zeta sqrt(k m*) with m* = m/2, is a damping ratio
    zeta/sqrt(2) for it), at 0.25 of the contact limit: the block leaves at V(1 + e) with e the
    restitution at that ratio, within 0.05 (the accuracy of the accepted step); the guard, with the
    pusher's work as input and the elastic overlap bound, stays silent."""
    zeta = 0.5
    msg = lammps_error(make_lmp(), pushed("block", zeta, 1e3) + "run 0\n")
    limit = float(re.search(r"critical contact step ([0-9.eE+-]+)", msg).group(1))
    lmp = make_lmp()
    lmp.commands_string(pushed("block", zeta, 0.25 * limit))
    steps = int(0.5 / (0.25 * limit))
    lmp.command(f"run {steps}")
    assert lmp.get_thermo("step") == steps
    v = lmp.numpy.extract_atom("v")[1, 0]
    assert abs(v / 2.0 - 1 - restitution(zeta / math.sqrt(2))) < 0.05, v
    assert lmp.extract_fix("guard", 0, 1, 0) < 1.0     # the largest overlap, of the radius


def test_chain_pushed_at_2_m_s(make_lmp):
    """A pusher at V = 2 m/s into the middle of a free bonded chain, at 0.25 of the smaller of
    the bond and contact limits: the chain bends and bonds break; the guard stays silent. Energy
    budget: the pusher is the only force from outside, so the work it does is V times the momentum
    it gave the chain, and the chain's energy (kinetic, rotational, bond and contact) never
    exceeds it by more than the shadow swing 1/(1 - 0.25^2) - 1 = 6.7 %."""
    lmp = make_lmp()
    lmp.commands_string(pushed("chain") + "compute dtc all ice/timestep\nrun 0\n")
    beam = lmp.extract_compute("dtc", 0, 0)
    msg = lammps_error(make_lmp(), pushed("chain", dt=1e3) + "run 0\n")
    contact = float(re.search(r"critical contact step ([0-9.eE+-]+)", msg).group(1))
    dt = 0.25 * min(beam, contact)
    lmp = make_lmp()
    lmp.commands_string(pushed("chain", dt=dt) + "run 0\n")
    worst = 0.0
    for _ in range(int(0.6 / dt / 20)):
        lmp.command("run 20 pre no post no")
        work = 2.0 * lmp.extract_compute("p", 0, 1)[1]
        worst = max(worst, lmp.extract_variable("energy") - shadow_bound(0.25) * work)
    assert lmp.extract_fix("breaks", 0, 0) > 0
    assert work > 0 and worst <= 0, (worst, work)


# ---- mixed radii -------------------------------------------------------------------------------

def test_radii_mixed_10_to_1_in_contact(make_lmp):
    """A big sphere (r = 0.5 m, 0.5 m/s) into a small one (r = 0.05 m, a thousandth of its
    mass) resting against another big one, zeta = 0.5, at 0.9 of the limit the style reports for
    the two types (stiffest pair, lightest atoms): stable, momentum conserved to round-off (the
    pair forces are equal and opposite), the energy never above its start (the damped contact
    limit, as in the matrix), and no overlap beyond the elastic bound (the guard checks it every
    step)."""
    text = header(box="-5 20 -5 5 -5 5", ntypes=2) + """create_atoms 1 single 0 0 0
create_atoms 2 single 0.56 0 0
create_atoms 1 single 1.1 0 0
set type 1 diameter 1.0
set type 2 diameter 0.1
set group all density 900
group a id 1
pair_style ice/contact dtcheck {dtcheck}
pair_coeff * * 1e7 0.3 0.3 0 0.5
neighbor 0.05 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
velocity a set 0.5 0 0
compute erot all erotate/sphere
compute kt all ke
compute p all momentum
variable energy equal pe+c_kt+c_erot
""" + GUARD + "\ntimestep {dt}\n"
    msg = lammps_error(make_lmp(), text.format(dtcheck="yes", dt=1e3) + "run 0\n")
    limit = float(re.search(r"critical contact step ([0-9.eE+-]+) \(ratio [0-9.]+\) of types (\d) (\d)", msg).group(1))
    assert "of types 2 2" in msg or "of types 1 2" in msg, msg    # the small spheres set it
    lmp = make_lmp()
    lmp.commands_string(text.format(dtcheck="yes", dt=0.9 * limit))
    p0 = 0.5 * sphere_mass(0.5)
    e = energies(lmp, int(1.0 / (0.9 * limit)))
    assert np.all(np.isfinite(e)) and e.max() <= e[0] * (1 + 1e-12)
    p = lmp.extract_compute("p", 0, 1)
    assert p[0] == pytest.approx(p0, rel=1e-10) and abs(p[1]) < 1e-10 * p0
    assert lmp.numpy.extract_atom("v")[2, 0] > 0.1      # the push went through the small sphere


def test_radii_mixed_10_to_1_bonded(make_lmp):
    """A chain alternating r = 0.5 m and 0.05 m, at 0.9 of its reported limit (set by the small
    particles' inertia), zeta = 0.5: stable within the shadow bound, and dissipating (over these
    3000 short steps the big particles' slow modes lose little, so only a loss is asserted)."""
    radii = [0.5, 0.05] * 5
    limit = reported_limit(make_lmp, "ice/beam", 0.5, radii=radii)
    assert limit < reported_limit(make_lmp, "ice/beam", 0.5) / 10
    lmp = make_lmp()
    lmp.commands_string(beam_chain(0.5, 0.9 * limit, radii=radii))
    e = assert_stable(lmp, 3000, 10, 0.9)
    assert e[-1] < e[0]


# ---- in the air, under water, and very high drag ----------------------------------------------

def one_sphere(z, vx=0.0, cd=1.0, air="air 1.3 1.0 0 0 0", rho=900, gravity=True, dt=0.01):
    """One sphere (r = 0.5 m) at height z over the water level 0, with buoyancy and drag."""
    grav = "fix g all gravity 9.81 vector 0 0 -1\n" if gravity else ""
    return header(box="-500 500 -50 50 -60 60") + f"""create_atoms 1 single 0 0 {z!r}
set type 1 diameter 1.0
set type 1 density {rho!r}
velocity all set {vx!r} 0 0
fix 1 all nve/sphere
{grav}fix b all ice/buoyancy 1025 0.0 g 9.81
fix d all ice/drag 1025 {cd!r} 0.0 {air}
{GUARD}
timestep {dt!r}
"""


def test_fully_airborne_with_air_drag(make_lmp):
    """A sphere falling from 50 m through air (rho_a = 1.3, Cd_a = 1) for 2 s, at 0.02 of its heave
    limit: no buoyancy (force and wetted count 0), and its speed follows v_t tanh(g t/v_t),
    v_t = sqrt(2 m g/(rho_a Cd_a pi r^2)), to 1e-3 relative: the drag lowers the speed by 1.3 %
    of the free fall here, and the scheme's error on that correction is of order dt/t = 0.5 %
    of it."""
    lmp = make_lmp()
    lmp.commands_string(one_sphere(50.0, dt=0.01) + "run 200\n")
    vt = math.sqrt(2 * M_HEAVE * 9.81 / (1.3 * math.pi * 0.25))
    v = -lmp.numpy.extract_atom("v")[0, 2]
    assert v == pytest.approx(vt * math.tanh(9.81 * 2.0 / vt), rel=1e-3)
    assert abs(v - 9.81 * 2.0) > 0.01 * v             # the drag acted
    assert lmp.extract_fix("b", 0, 1, 0) == 0.0 and lmp.extract_fix("b", 0, 1, 2) == 0.0


def test_fully_submerged_rises_to_terminal_speed(make_lmp):
    """A sphere released 20 m under water, dt = 0.1 s (0.2 of its heave limit): the buoyant force
    is rho_w g V exactly (fully submerged), and it rises to the terminal speed
    sqrt(2 (rho_w - rho_i) V g/(rho_w Cd pi r^2)) monotonically, never above it (the implicit drag
    is a weighted mean with the current: no overshoot, to round-off), reaching it within 1e-6
    after 10 s (11 time constants: tanh(11) = 1 - 5e-10)."""
    lmp = make_lmp()
    lmp.commands_string(one_sphere(-20.0, dt=0.1, air="") + "run 0\n")
    volume = 4 / 3 * math.pi * 0.125
    assert lmp.extract_fix("b", 0, 1, 0) == pytest.approx(1025 * 9.81 * volume, rel=1e-14)
    vt = math.sqrt(2 * (1025 - 900) * volume * 9.81 / (1025 * 1.0 * math.pi * 0.25))
    v = []
    for _ in range(100):
        lmp.command("run 1 pre no post no")
        v.append(lmp.numpy.extract_atom("v")[0, 2])
    v = np.array(v)
    assert np.all(np.diff(v) >= 0) and v.max() <= vt * (1 + 1e-12)
    assert v[-1] == pytest.approx(vt, rel=1e-6)


@pytest.mark.parametrize("current", [0.0, 1.0])
def test_very_high_drag_at_a_large_step(make_lmp, current):
    """A neutrally buoyant sphere under water (gravity and buoyancy cancel) coasting at 5 m/s
    with Cd = 1e4, at dt = 0.2 s (0.4 of its heave limit): the drag's relaxation time
    m/(c |du|) is 4e-5 s, 5000 times shorter than the step, where explicit drag would diverge.
    The implicit update stays monotone: the speed moves towards the current (0 or 1 m/s against
    the motion) at every step and never passes it, to round-off; after 40 steps it is within
    0.05 m/s of the current (1 % of the start), and the sphere stays submerged."""
    rho = 1025.0
    text = one_sphere(-5.0, vx=5.0, cd=1e4, air="", rho=rho, dt=0.2)
    text = text.replace(f"ice/drag 1025 {1e4!r} 0.0 ", f"ice/drag 1025 {1e4!r} 0.0 current {-current!r} 0 0")
    lmp = make_lmp()
    lmp.commands_string(text + "run 0\n")
    v = []
    for _ in range(40):
        lmp.command("run 1 pre no post no")
        v.append(lmp.numpy.extract_atom("v")[0, 0])
    v = np.array(v)
    assert np.all(np.diff(v) <= 1e-12) and v.min() >= -current - 1e-12, v
    assert abs(v[-1] + current) < 0.01 * 5.0 + 1e-9 * current, v[-1]
    assert lmp.numpy.extract_atom("x")[0, 2] < -0.5


# ---- breaking ----------------------------------------------------------------------------------

@pytest.mark.parametrize("zeta", [0.0, 0.5])
def test_bond_over_stretched_in_one_step(make_lmp, zeta):
    """Two bonded spheres (1 GPa, sigma_t = 1 MPa: it breaks at a stretch of 1 mm), one of them
    given 200 m/s along the bond at 0.5 of the bond limit: the first step stretches the bond by
    about 50 mm, fifty times its breaking stretch. It breaks within two steps, nothing becomes
    NaN, the guard stays silent, and the energy never exceeds the kinetic energy put in, times the
    shadow bound at 0.5 (a bond that breaks gives back at most what it stored)."""
    text = beam_chain(zeta, 1e-9, n=2).replace("bond_style ice/beam break no", "bond_style ice/beam break yes")
    text = text.replace("bond_coeff 1 1000000000.0 0.3 1e12 1e12", "bond_coeff 1 1000000000.0 0.3 1e6 1e6")
    text = text.replace("velocity all set 0 v_vy v_vz", "group two id 2\nvelocity two set 200 0 0")
    text += "fix breaks all ice/beam/breaks\ncompute dtc all ice/timestep\n"
    lmp = make_lmp()     # the limit of the intact bond, at rest
    lmp.commands_string(text.replace("velocity two set 200 0 0", "") + "run 0\n")
    dt = 0.5 * lmp.extract_compute("dtc", 0, 0)
    assert dt < 1.0
    lmp = make_lmp()
    lmp.commands_string(text.replace("timestep 1e-09", f"timestep {dt!r}"))
    e = energies(lmp, 2)
    assert lmp.extract_fix("breaks", 0, 0) == 1
    e = np.concatenate([e, energies(lmp, 20)])
    assert np.all(np.isfinite(e)) and e.max() <= e[0] * shadow_bound(0.5), e.max() / e[0]
    assert np.all(np.isfinite(lmp.numpy.extract_atom("v")))


def test_zero_damping_with_breaking(make_lmp):
    """A bonded 3x2x2 block (golden scene, zeta = 0, strengths that some bonds reach), moving and
    spinning irregularly, at 0.5 of its bond limit: bonds break, nothing becomes NaN, the guard
    stays silent, and without any damping the energy still never exceeds the shadow bound of its
    start (breaking only removes stored energy)."""
    from golden import beam_case
    text = beam_case(3, "break yes", "1e8 0.3 1.4e5 1.4e5 0.0", scale=0.3, spin=1.0)["deck"]
    text += ("fix breaks all ice/beam/breaks\ncompute dtc all ice/timestep\ncompute erot all erotate/sphere\n"
             "compute kt all ke\nvariable energy equal pe+c_kt+c_erot\n" + GUARD + "\n")
    msg = lammps_error(make_lmp(), text + "timestep 1e3\nrun 0\n")
    dt = 0.5 * float(re.search(r"critical time step ([0-9.eE+-]+)", msg).group(1))
    lmp = make_lmp()
    lmp.commands_string(text + f"timestep {dt!r}\n")
    assert_stable(lmp, 2000, 10, 0.5)
    assert lmp.extract_fix("breaks", 0, 0) > 0
