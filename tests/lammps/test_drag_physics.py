"""fix ice/drag inside LAMMPS: coast-down, terminal velocity, current, air, skin, rotation, stability.

Closed forms of m dv/dt = -c |v| v (c = 0.5 rho Cd A): v(t) = v0 / (1 + c v0 t / m) and, under a
steady load F, the terminal speed sqrt(F / c). The scheme (docs/fix_ice_drag.md) is exact for the
first over one kick and has the second as its fixed point, so the 1 % the issue asks for is loose;
the measured errors are printed (pytest -s).
"""

import math

import numpy as np
import pytest

import float_util as fu

DIMS = [3, 2]


def sample(lmp, chunks, steps, name="v", index=0):
    """Run `chunks` x `steps` steps; return times and the per-atom vector `name` of atom `index`."""
    dt = lmp.extract_global("dt")
    times, values = [], []
    for n in range(chunks):
        lmp.command(f"run {steps} pre no post no")
        times.append((n + 1) * steps * dt)
        values.append(fu.atoms(lmp, name)[index].copy())
    return np.array(times), np.array(values)


def submerged_scene(dim, radius, rho_i, drag, vel=(0.0, 0.0, 0.0), omega=None, gravity=False):
    """One particle deep under the surface (level 1000 m), so A is the full cross-section."""
    text = fu.box(dim) + fu.add_particle(dim, 1, (0.0, 0.0, 0.0), radius, rho_i)
    text += f"velocity all set {vel[0]} {vel[1]} {vel[2]} units box\n"
    if omega is not None:
        text += f"set atom 1 omega {omega[0]} {omega[1]} {omega[2]}\n"
    if gravity:
        text += "fix g all gravity 9.81 vector {}\n".format("0 0 -1" if dim == 3 else "0 -1 0")
    return text + f"fix d all ice/drag {drag}\n" + fu.integrator(dim)


def mass(dim, r, rho):
    return rho * fu.full(dim, r)


def cross_section(dim, r):
    return math.pi * r * r if dim == 3 else 2 * r


@pytest.mark.parametrize("dim", DIMS)
def test_coast_down_matches_closed_form(lmp, dim):
    """A submerged particle coasting along an oblique direction slows as v0/(1 + c v0 t/m)."""
    r, rho_i, cd = 0.5, 900.0, 1.2
    v0 = np.array([1.2, -0.5, 0.9]) if dim == 3 else np.array([1.2, -0.9, 0.0])
    lmp.commands_string(submerged_scene(dim, r, rho_i, f"1000 {cd} 1000", v0))
    m, c = mass(dim, r, rho_i), 0.5 * 1000 * cd * cross_section(dim, r)
    s0 = np.linalg.norm(v0)
    tau = m / (c * s0)
    lmp.command(f"timestep {tau / 100}")
    t, v = sample(lmp, 50, 20)    # to t = 10 tau
    want = s0 / (1 + c * s0 * t / m)
    speed = np.linalg.norm(v, axis=1)
    err = np.max(np.abs(speed / want - 1))
    print(f"dim={dim}: coast-down max rel. error {err:.2e} over 10 tau at dt = tau/100")
    assert err < 0.01
    # direction is kept: drag is anti-parallel to the relative velocity
    assert np.allclose(v / speed[:, None], v0 / s0, rtol=0, atol=1e-12)


@pytest.mark.parametrize("dim", DIMS)
def test_terminal_velocity_with_buoyancy(lmp, dim):
    """A dense particle sinks at sqrt((rho_i - rho_w) V g / c), buoyancy and gravity both acting."""
    r, rho_i, cd = 0.3, 2500.0, 0.8
    text = submerged_scene(dim, r, rho_i, f"1000 {cd} 1000", gravity=True)
    text = text.replace("fix d all ice/drag", "fix b all ice/buoyancy 1000 1000\nfix d all ice/drag")
    lmp.commands_string(text)
    c = 0.5 * 1000 * cd * cross_section(dim, r)
    vt = math.sqrt((rho_i - 1000) * fu.full(dim, r) * 9.81 / c)
    tau = vt / ((rho_i - 1000) / rho_i * 9.81)    # time to reach vt at the net acceleration
    lmp.command(f"timestep {tau / 50}")
    t, v = sample(lmp, 20, 50)    # 20 tau: tanh(20) = 1 - 8e-18
    ax = fu.vertical(dim)
    err = abs(-v[-1, ax] / vt - 1)
    print(f"dim={dim}: terminal velocity {-v[-1, ax]:.10f} closed form {vt:.10f} rel. error {err:.2e}")
    assert err < 0.01
    # the closed-form approach, v(t) = vt tanh(t g'/vt), within 1 % at every sample
    assert np.allclose(-v[:, ax], vt * np.tanh(t / tau), rtol=0.01)


@pytest.mark.parametrize("dim", DIMS)
def test_floating_particle_reaches_current_speed(lmp, dim):
    """A particle floating at its draft is carried up to the current: u - du0/(1 + c du0 t/m), no overshoot."""
    r, rho_i, cd, u = 0.5, 900.0, 1.0, 0.4
    ax = fu.vertical(dim)
    h = fu.draft(dim, r, rho_i)
    pos = [0.0, 0.0, 0.0]
    pos[ax] = r - h
    gvec = "0 0 -1" if dim == 3 else "0 -1 0"
    lmp.commands_string(fu.box(dim) + fu.add_particle(dim, 1, pos, r, rho_i) + f"""
fix g all gravity 9.81 vector {gvec}
fix b all ice/buoyancy 1000 0.0
fix d all ice/drag 1000 {cd} 0.0 current {u} 0 0
""" + fu.integrator(dim))
    area = fu.segment_area(r, h) if dim == 3 else h    # submerged silhouette seen along x
    m, c = mass(dim, r, rho_i), 0.5 * 1000 * cd * area
    tau = m / (c * u)
    lmp.command(f"timestep {tau / 20}")
    t, v = sample(lmp, 100, 40)    # to t = 200 tau: the deficit u/(1 + t/tau) is 0.5 %
    want = u - u / (1 + c * u * t / m)
    err = np.max(np.abs(v[:, 0] / want - 1))
    print(f"dim={dim}: drift max rel. error {err:.2e}; final {v[-1, 0]:.6f} of {u}")
    assert err < 0.01
    assert np.all(np.diff(v[:, 0]) > 0) and np.all(v[:, 0] < u)    # monotone, never past the current
    assert v[-1, 0] > 0.99 * u
    assert abs(v[-1, ax]) < 1e-9    # the heave balance is untouched


@pytest.mark.parametrize("dim", DIMS)
def test_stable_and_monotone_at_100x_explicit_limit(lmp, dim):
    """dt = 100 m/(c |du|): explicit drag would reverse v by ~100x each step; here v decays monotonically."""
    r, rho_i, cd, v0 = 0.5, 900.0, 1.0, 3.0
    lmp.commands_string(submerged_scene(dim, r, rho_i, f"1000 {cd} 1000", (v0, 0.0, 0.0)))
    m, c = mass(dim, r, rho_i), 0.5 * 1000 * cd * cross_section(dim, r)
    lmp.command(f"timestep {100 * m / (c * v0)}")
    _, v = sample(lmp, 60, 1)
    vx = np.concatenate([[v0], v[:, 0]])
    print(f"dim={dim}: after 60 steps v = {vx[-1]:.3e} (v0 = {v0}), min step ratio {np.min(vx[1:] / vx[:-1]):.3f}")
    assert np.all(vx > 0)                     # no sign change
    assert np.all(np.diff(vx) < 0)            # strictly decreasing
    assert np.all(np.abs(v[:, 1:]) == 0.0)    # no spurious components
    assert vx[-1] < 0.01 * v0


@pytest.mark.parametrize("dim", DIMS)
def test_air_drag_on_a_dry_particle(lmp, dim):
    """Above the water only air drag acts: the particle is blown up to the wind, w - w/(1 + c w t/m)."""
    r, rho_i, rho_a, cd_a, w = 0.5, 900.0, 1.3, 1.0, 10.0
    lmp.commands_string(fu.box(dim) + fu.add_particle(dim, 1, (0.0, 0.0, 0.0), r, rho_i) + f"""
fix d all ice/drag 1000 1.0 -100 air {rho_a} {cd_a} {w} 0 0
""" + fu.integrator(dim))
    m, c = mass(dim, r, rho_i), 0.5 * rho_a * cd_a * cross_section(dim, r)
    tau = m / (c * w)
    lmp.command(f"timestep {tau / 100}")
    t, v = sample(lmp, 40, 25)
    want = w - w / (1 + c * w * t / m)
    err = np.max(np.abs(v[:, 0] / want - 1))
    print(f"dim={dim}: wind-driven max rel. error {err:.2e}")
    assert err < 0.01


@pytest.mark.parametrize("dim", DIMS)
def test_skin_drag_is_horizontal_and_area_proportional(lmp, dim):
    """skin Ch alone (Cd = 0): rho_w Ch S_wet |du_h| du_h on the horizontal part only."""
    r, rho_i, ch = 0.5, 900.0, 0.01
    ax = fu.vertical(dim)
    vel = [1.0, 0.0, 0.0]
    vel[ax] = 0.3
    lmp.commands_string(submerged_scene(dim, r, rho_i, f"1000 0.0 1000 skin {ch}", vel))
    wet = 4 * math.pi * r * r if dim == 3 else 2 * math.pi * r
    m, c = mass(dim, r, rho_i), 1000 * ch * wet
    tau = m / c
    lmp.command(f"timestep {tau / 100}")
    t, v = sample(lmp, 40, 25)
    want = 1.0 / (1 + c * t / m)
    err = np.max(np.abs(v[:, 0] / want - 1))
    print(f"dim={dim}: skin coast-down max rel. error {err:.2e}")
    assert err < 0.01
    assert np.all(v[:, ax] == 0.3)    # no skin drag across the surface


@pytest.mark.parametrize("dim", DIMS)
def test_rotational_drag_spin_down(lmp, dim):
    """rotational Cr alone: I dw/dt = -0.5 rho_w Cr S_wet r^3 |w| w, I = 2/5 m r^2 (fix nve/sphere)."""
    r, rho_i, cr, w0 = 0.5, 900.0, 0.5, 4.0
    omega = (1.0, 2.0, 2.0) if dim == 3 else (0.0, 0.0, w0)
    w0 = float(np.linalg.norm(omega))
    lmp.commands_string(submerged_scene(dim, r, rho_i, f"1000 0.0 1000 rotational {cr}", omega=omega))
    wet = 4 * math.pi * r * r if dim == 3 else 2 * math.pi * r
    inertia = 0.4 * mass(dim, r, rho_i) * r * r
    k = 0.5 * 1000 * cr * wet * r ** 3
    tau = inertia / (k * w0)
    lmp.command(f"timestep {tau / 100}")
    t, om = sample(lmp, 40, 25, name="omega")
    want = w0 / (1 + k * w0 * t / inertia)
    err = np.max(np.abs(np.linalg.norm(om, axis=1) / want - 1))
    print(f"dim={dim}: spin-down max rel. error {err:.2e}")
    assert err < 0.01
    assert np.all(fu.atoms(lmp, "v") == 0.0)    # rotation alone exerts no force


def test_current_as_variables_equals_numbers(make_lmp):
    """current v_ux v_uy v_uz gives bit-identical trajectories to the same numbers."""
    results = []
    for spec in ["0.3 -0.2 0.1", "v_ux v_uy v_uz"]:
        lmp = make_lmp()
        lmp.commands_string(fu.box(3) + fu.add_particle(3, 1, (0, 0, 0.2), 0.5, 900.0) + f"""
variable ux equal 0.3
variable uy equal -0.2
variable uz equal 0.1
fix g all gravity 9.81 vector 0 0 -1
fix b all ice/buoyancy 1000 0.0
fix d all ice/drag 1000 1.0 0.0 current {spec} air 1.3 1.5 5 2 0 skin 0.005 rotational 0.1
fix nve all nve/sphere
timestep 0.01
run 300
""")
        results.append(fu.atoms(lmp, "v"))
    assert np.array_equal(results[0], results[1])
    assert np.linalg.norm(results[0]) > 0.1


def test_output_vector_is_the_total_drag(lmp):
    """f_ID[1..3] sum the drag forces over the group (here one particle: m dv/dt in free coasting)."""
    lmp.commands_string(submerged_scene(3, 0.5, 900.0, "1000 1.0 1000", (1.0, 0.0, 0.0)) + "run 0 post no\n")
    c = 0.5 * 1000 * math.pi * 0.25
    dt, m = lmp.extract_global("dt"), mass(3, 0.5, 900.0)
    # setup applies the implicit force over the first half kick: c v^2 / (1 + c v dt/(2m))
    want = -c / (1 + c * dt / (2 * m))
    assert lmp.numpy.extract_fix("d", 0, 1, 0) == pytest.approx(want, rel=1e-12)
    assert fu.atoms(lmp, "f")[0, 0] == pytest.approx(want, rel=1e-12)


def test_bpm_sphere_integrator_gives_the_same_motion(make_lmp):
    """atom_style bpm/sphere with fix nve/bpm/sphere kicks v and omega as nve/sphere does, so the
    implicit drag (which assumes those two half kicks) gives the same trajectory, bit for bit."""
    states = []
    for style, integrate in [("sphere", "nve/sphere"), ("bpm/sphere", "nve/bpm/sphere")]:
        lmp = make_lmp()
        text = fu.box(3).replace("atom_style sphere", f"atom_style {style}")
        lmp.commands_string(text + fu.add_particle(3, 1, (0, 0, 0.1), 0.5, 900.0) + f"""
set atom 1 omega 0.5 1 -2
velocity all set 1 0.5 0 units box
fix g all gravity 9.81 vector 0 0 -1
fix b all ice/buoyancy 1000 0.0
fix d all ice/drag 1000 1 0 rotational 0.5 skin 0.01
fix nve all {integrate}
timestep 0.01
run 500
""")
        states.append(np.concatenate([fu.atoms(lmp, k) for k in ("x", "v", "omega")]))
    assert np.array_equal(states[0], states[1])
    assert np.linalg.norm(states[0][1:]) > 0.05    # rows: x, v, omega of the one atom; it moved and spun


def test_drag_defined_before_gravity_warns(run_mpi):
    """The implicit update needs every other force first: a force fix after ice/drag is reported."""
    result = run_mpi(fu.box(3) + fu.add_particle(3, 1, (0, 0, 0), 0.5, 900.0) + """
fix d all ice/drag 1000 1 0
fix g all gravity 9.81 vector 0 0 -1
fix nve all nve/sphere
run 0
""", 1)
    assert "WARNING" in result.log and "fix g (gravity) adds forces after it" in result.log


def test_velocity_reset_between_runs_is_not_overridden(lmp):
    """A continued run computes the drag of its first step from the saved velocities of the last
    evaluation only while v is what that run ended with: after a `velocity` command the next run
    starts from a fresh drag (here zero: the particle is at rest)."""
    lmp.commands_string(submerged_scene(3, 0.5, 900.0, "1000 1.0 1000", (2.0, 0.0, 0.0)) + """
timestep 0.01
run 100
""")
    assert lmp.numpy.extract_fix("d", 0, 1, 0) < -1.0    # coasting: drag against +x
    lmp.command("run 0 post no")                          # continued: the drag of the last evaluation again
    assert lmp.numpy.extract_fix("d", 0, 1, 0) < -1.0
    lmp.command("velocity all set 0 0 0")
    lmp.command("run 0 post no")
    assert lmp.numpy.extract_fix("d", 0, 1, 0) == 0.0
    assert np.all(fu.atoms(lmp, "f") == 0.0)


def test_group_and_unfix(lmp):
    """Only the fix group feels drag; unfix removes the fix, and a new fix with the same ID acts on
    its own group."""
    lmp.commands_string(fu.box(3) + fu.add_particle(3, 1, (-5, 0, 0), 0.5, 900.0)
                        + fu.add_particle(3, 2, (5, 0, 0), 0.5, 900.0) + """
velocity all set 1 0 0 units box
group one id 1
fix d one ice/drag 1000 1.0 1000
fix nve all nve/sphere
timestep 0.01
run 50
""")
    v = fu.atoms(lmp, "v")
    assert v[0, 0] < 1.0 and v[1, 0] == 1.0
    lmp.command("unfix d")
    assert not lmp.has_id("fix", "d")
    lmp.commands_string("fix d all ice/drag 1000 1.0 1000\nrun 10")
    v2 = fu.atoms(lmp, "v")
    assert v2[1, 0] < 1.0 and v2[0, 0] < v[0, 0]


def shadow_area(dim, r, h, direction, n=1200):
    """Independent raster of the submerged silhouette along `direction` (unit, vertical last).

    3D: a line of sight through offset q (perpendicular to the flow) meets the cap below the water
    line -t (t = r - h, relative to the centre) when the lowest point of its chord does; 2D: the
    extent of sampled boundary points of the segment across the flow. Raster error ~ 2/n.
    """
    t = r - h
    if dim == 2:
        ch, cv = direction
        phi = np.linspace(0, 2 * np.pi, 20001)
        x, y = r * np.cos(phi), r * np.sin(phi)
        a = math.sqrt(max(h * (2 * r - h), 0.0))
        wet = y <= -t
        pts = np.vstack([np.c_[x[wet], y[wet]], [[a, -t], [-a, -t]]])
        p = pts @ np.array([-cv, ch])
        return p.max() - p.min()
    e = np.asarray(direction, float)
    b1 = np.cross(e, [0.0, 0.0, 1.0]) if abs(e[2]) < 1 else np.array([1.0, 0.0, 0.0])
    b1 /= np.linalg.norm(b1)
    b2 = np.cross(e, b1)
    g = (np.arange(n) + 0.5) / n * 2 * r - r
    E, Z = np.meshgrid(g, g)
    q2 = E ** 2 + Z ** 2
    inside = q2 <= r * r
    centre_z = E * b1[2] + Z * b2[2]               # height of the chord's midpoint
    half = np.sqrt(np.where(inside, r * r - q2, 0.0))
    lowest = centre_z - abs(e[2]) * half
    return np.count_nonzero(inside & (lowest <= -t)) * (2 * r / n) ** 2


@pytest.mark.parametrize("dim", DIMS)
@pytest.mark.parametrize("h_over_r", [0.3, 1.0, 1.6])
def test_oblique_form_drag_uses_the_submerged_silhouette(lmp, dim, h_over_r):
    """A partly submerged particle moving obliquely (up and sideways) feels 0.5 rho Cd A |v| v with
    A its submerged silhouette along v, checked against an independent raster (to 1 %: raster
    error < 0.3 %, implicit correction c|v|dt/2m = 1e-9 at dt = 1e-8 s)."""
    r, cd, rho = 0.5, 1.0, 1000.0
    ax = fu.vertical(dim)
    pos = [0.0, 0.0, 0.0]
    pos[ax] = r - h_over_r * r
    vel = [0.6, 0.0, 0.0]
    vel[ax] = 0.8
    lmp.commands_string(fu.box(dim) + fu.add_particle(dim, 1, pos, r, 900.0)
                        + f"velocity all set {vel[0]} {vel[1]} {vel[2]} units box\n"
                        + f"fix d all ice/drag {rho} {cd} 0.0\n" + fu.integrator(dim)
                        + "timestep 1e-8\nrun 0 post no\n")
    f = fu.atoms(lmp, "f")[0]
    speed = 1.0
    direction = (0.6, 0.8) if dim == 2 else (0.6, 0.0, 0.8)
    area = shadow_area(dim, r, h_over_r * r, direction)
    want = -0.5 * rho * cd * area * speed * np.array(vel)
    assert np.allclose(f, want, rtol=0.01, atol=1e-12 * np.abs(want).max())
