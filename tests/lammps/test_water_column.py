"""shape column H rho_i in fix ice/buoyancy and fix ice/drag: a particle stands for a vertical prism
(3D) or rectangle of unit depth (2D) of height H whose footprint follows from its mass,
A = m/(rho_i H). Closed forms: V_sub = A clamp(level - (z - H/2), 0, H), draft H rho_i/rho_w,
projected area |e_h| sqrt(A) d + |e_z| A (3D; 2D: |e_h| d + |e_z| w), wetted surface A + 4 sqrt(A) d
(2D: w + 2 d). The measured errors are printed (pytest -s).
"""

import math

import numpy as np
import pytest

import beam_util as bu
import float_util as fu

DIMS = [3, 2]


def gvec(dim):
    return "0 0 -1" if dim == 3 else "0 -1 0"


def side(dim, footprint):
    """Width of the column across a horizontal flow: sqrt(A) in 3D, the unit depth in 2D."""
    return math.sqrt(footprint) if dim == 3 else 1.0


def wetted(dim, footprint, d):
    return footprint + (4 * math.sqrt(footprint) * d if dim == 3 else 2 * d)


@pytest.mark.parametrize("dim", DIMS)
def test_column_force_and_outputs_match_closed_form(lmp, dim):
    """run 0 at several heights: F = rho_w g A d, f_b[2] = A d, fraction d/H, f_b = rho_w g int A d."""
    H, A, rho_i, rho, g = 0.8, 2.5, 900.0, 1025.0, 9.5
    ax = fu.vertical(dim)
    lmp.commands_string(fu.box(dim) + fu.add_column(dim, 1, (0, 0, 0), 0.3, A, H, rho_i) + f"""
fix b all ice/buoyancy {rho} 0.0 g {g} shape column {H} {rho_i}
fix nve all nve/sphere
thermo_style custom step f_b f_b[1] f_b[2] f_b[3]
""")
    for centre in [1.0, 0.4, 0.1, 0.0, -0.3, -0.4, -2.0]:
        x = np.asarray(lmp.numpy.extract_atom("x"))
        x[0, ax] = centre
        lmp.command("run 0 post no")
        e = 0.0 - centre + H / 2    # unclamped immersion
        d = min(max(e, 0.0), H)
        potential = 0.0 if e <= 0 else (A * e * e / 2 if e <= H else A * H * (e - H / 2))
        f = np.asarray(lmp.numpy.extract_atom("f"))[0]
        # products and sums of a few doubles: round-off only
        assert f[ax] == pytest.approx(rho * g * A * d, rel=1e-13, abs=1e-10)
        assert lmp.numpy.extract_fix("b", 0, 1, 1) == pytest.approx(A * d, rel=1e-13, abs=1e-13)
        assert lmp.numpy.extract_fix("b", 0, 1, 2) == (1.0 if d > 0 else 0.0)
        assert lmp.numpy.extract_fix("b", 0, 0) == pytest.approx(rho * g * potential, rel=1e-13, abs=1e-10)
        assert np.asarray(lmp.numpy.extract_fix("b", 1, 1))[0] == pytest.approx(d / H, rel=1e-13, abs=1e-15)


@pytest.mark.parametrize("dim", DIMS)
def test_column_energy_is_conserved_without_drag(lmp, dim):
    """KE + gravity PE + f_b is conserved by velocity Verlet for a column dropped onto the water.

    Heave period 2 pi sqrt(rho_i H/(rho_w g)) = 1.9 s at dt = 1e-3 s: Verlet's bounded energy error is
    O((omega dt)^2) ~ 1e-5 of the exchanged energy (the force is continuous where the bottom enters
    the water, its slope is not, which costs no order); 1e-4 of it is asserted.
    """
    H, A, rho_i = 1.0, 2.0, 900.0
    pos = [0.0, 0.0, 0.0]
    pos[fu.vertical(dim)] = H / 2 + 0.3    # bottom 0.3 m above the water
    lmp.commands_string(fu.box(dim) + fu.add_column(dim, 1, pos, 0.5, A, H, rho_i) + f"""
fix g all gravity 9.81 vector {gvec(dim)}
fix b all ice/buoyancy 1000 0.0 shape column {H} {rho_i}
""" + fu.integrator(dim) + """
timestep 0.001
compute ke all ke
variable etot equal c_ke+f_g+f_b
thermo_style custom step c_ke f_g f_b v_etot
""")
    lmp.command("run 0")
    e0 = lmp.last_thermo()["v_etot"]
    swing, worst = 0.0, 0.0
    for _ in range(40):
        lmp.command("run 100 pre no post no")
        row = lmp.last_thermo()
        swing = max(swing, row["c_ke"])
        worst = max(worst, abs(row["v_etot"] - e0))
    print(f"dim={dim}: column energy error {worst:.2e} J of a kinetic swing {swing:.1f} J")
    assert swing > 1e3    # it did splash down and bob
    assert worst < 1e-4 * swing


@pytest.mark.parametrize("dim", DIMS)
def test_dropped_column_settles_at_the_draft(lmp, dim):
    """Released above the water with drag on, two columns settle at H rho_i/rho_w within 1e-3 relative.

    The vertical drag area is the footprint A, so heave of amplitude a decays as ~ 3 pi m/(8 c omega t)
    with m/c = 2 rho_i H/(rho_w Cd): with Cd = 40 that is < 2e-4 m after 300 s (15000 steps of
    0.02 s, omega dt < 0.11); the static balance does not depend on dt.
    """
    ax = fu.vertical(dim)
    specs = [(1.0, 2.0, 900.0, -6.0), (0.4, 0.5, 917.0, 6.0)]    # H, A, rho_i, x
    text = fu.box(dim)
    for n, (H, A, rho_i, x) in enumerate(specs, start=1):
        pos = [x, 0.0, 0.0]
        pos[ax] = H / 2 + 0.5    # bottom 0.5 m above the water
        text += fu.add_column(dim, n, pos, 0.3, A, H, rho_i)
    # one fix pair per block (H differs); its group holds that block
    for n, (H, _, rho_i, _) in enumerate(specs, start=1):
        text += f"""
group c{n} id {n}
fix b{n} c{n} ice/buoyancy 1000 0.0 shape column {H} {rho_i}
"""
    lmp.commands_string(text + f"""
fix g all gravity 9.81 vector {gvec(dim)}
""")
    for n, (H, _, rho_i, _) in enumerate(specs, start=1):
        lmp.command(f"fix d{n} c{n} ice/drag 1000 40 0.0 shape column {H} {rho_i}")
    lmp.commands_string(fu.integrator(dim) + "timestep 0.02\nrun 15000\n")
    x, v = fu.atoms(lmp, "x"), fu.atoms(lmp, "v")
    for n, (H, _, rho_i, _) in enumerate(specs):
        want = fu.column_draft(H, rho_i)
        got = 0.0 - x[n, ax] + H / 2
        print(f"dim={dim} H={H}: draft {got:.8f} analytic {want:.8f} rel.err {(got - want) / want:.2e}")
        assert got == pytest.approx(want, rel=1e-3)
        assert abs(v[n, ax]) < 1e-3


@pytest.mark.parametrize("dim", DIMS)
def test_floating_column_coasts_with_form_skin_and_rotational_drag(lmp, dim):
    """At its draft d a column coasting horizontally feels c = 0.5 rho_w Cd s d + rho_w Ch (A + 4 s d):
    v(t) = v0/(1 + c v0 t/m); spinning, it feels k = 0.5 rho_w Cr S_wet (s/2)^3 on I = 2/5 m r^2:
    w(t) = w0/(1 + k w0 t/I). The scheme is exact for these over each kick; 1e-3 is asserted."""
    H, A, rho_i, cd, ch, cr, v0, w0, r = 0.6, 1.44, 900.0, 1.0, 0.01, 0.5, 0.8, 2.0, 0.4
    ax = fu.vertical(dim)
    d = fu.column_draft(H, rho_i)
    pos = [0.0, 0.0, 0.0]
    pos[ax] = H / 2 - d
    omega = "0 0 2.0"
    lmp.commands_string(fu.box(dim) + fu.add_column(dim, 1, pos, r, A, H, rho_i) + f"""
velocity all set {v0} 0 0 units box
set atom 1 omega {omega}
fix g all gravity 9.81 vector {gvec(dim)}
fix b all ice/buoyancy 1000 0.0 shape column {H} {rho_i}
fix d all ice/drag 1000 {cd} 0.0 skin {ch} rotational {cr} shape column {H} {rho_i}
""" + fu.integrator(dim))
    m = fu.column_mass(A, H, rho_i)
    s = side(dim, A)
    wet = wetted(dim, A, d)
    c = 0.5 * 1000 * cd * s * d + 1000 * ch * wet
    lever = 0.5 * (math.sqrt(A) if dim == 3 else A)
    inertia = 0.4 * m * r * r
    k = 0.5 * 1000 * cr * wet * lever ** 3
    tau = min(m / (c * v0), inertia / (k * w0))
    dt = tau / 100
    lmp.command(f"timestep {dt}")
    vs, ws = [], []
    for _ in range(40):
        lmp.command("run 25 pre no post no")
        vs.append(fu.atoms(lmp, "v")[0].copy())
        ws.append(fu.atoms(lmp, "omega")[0].copy())
    t = dt * 25 * np.arange(1, 41)
    vs, ws = np.array(vs), np.array(ws)
    err_v = np.max(np.abs(vs[:, 0] / (v0 / (1 + c * v0 * t / m)) - 1))
    err_w = np.max(np.abs(ws[:, 2] / (w0 / (1 + k * w0 * t / inertia)) - 1))
    print(f"dim={dim}: column coast-down rel. error {err_v:.2e}, spin-down {err_w:.2e}")
    assert err_v < 1e-3 and err_w < 1e-3
    assert np.max(np.abs(vs[:, ax])) < 1e-12    # the heave balance is exact at the draft


@pytest.mark.parametrize("dim", DIMS)
def test_wind_drift_sees_the_emerged_part(lmp, dim):
    """In a wind, a floating column drifts at the speed where water drag on s d balances air drag on
    s (H - d): v = w k/(1 + k), k = sqrt(rho_a Ca (H - d)/(rho_w Cd d)) (the scheme's exact fixed point)."""
    H, A, rho_i, wind, rho_a, ca = 1.0, 1.0, 900.0, 20.0, 1.3, 1.0
    ax = fu.vertical(dim)
    d = fu.column_draft(H, rho_i)
    pos = [0.0, 0.0, 0.0]
    pos[ax] = H / 2 - d
    lmp.commands_string(fu.box(dim) + fu.add_column(dim, 1, pos, 0.5, A, H, rho_i) + f"""
fix g all gravity 9.81 vector {gvec(dim)}
fix b all ice/buoyancy 1000 0.0 shape column {H} {rho_i}
fix d all ice/drag 1000 1.0 0.0 air {rho_a} {ca} {wind} 0 0 shape column {H} {rho_i}
""" + fu.integrator(dim) + "timestep 0.2\nrun 10000\n")
    kk = math.sqrt(rho_a * ca * (H - d) / (1000 * 1.0 * d))
    want = wind * kk / (1 + kk)
    got = fu.atoms(lmp, "v")[0, 0]
    print(f"dim={dim}: wind drift {got:.10f} closed form {want:.10f} rel. err {got / want - 1:.2e}")
    # linear relaxation time m/(2 c_w v + 2 c_a (w - v)) ~ 4 s: 2000 s is ~500 of them; round-off is left
    assert got == pytest.approx(want, rel=1e-6)


@pytest.mark.parametrize("dim", DIMS)
def test_sinking_column_reaches_terminal_speed_on_its_footprint(lmp, dim):
    """A dense, fully submerged column sinks at sqrt(2 (rho_i - rho_w) H g/(rho_w Cd)): the vertical
    drag area is the footprint A (any A: it cancels against the mass)."""
    H, A, rho_i, cd = 0.5, 0.7, 2500.0, 0.8
    ax = fu.vertical(dim)
    lmp.commands_string(fu.box(dim) + fu.add_column(dim, 1, (0, 0, 0), 0.3, A, H, rho_i) + f"""
fix g all gravity 9.81 vector {gvec(dim)}
fix b all ice/buoyancy 1000 1000 shape column {H} {rho_i}
fix d all ice/drag 1000 {cd} 1000 shape column {H} {rho_i}
""" + fu.integrator(dim) + "timestep 0.01\nrun 2000\n")
    want = math.sqrt(2 * (rho_i - 1000) * H * 9.81 / (1000 * cd))
    got = -fu.atoms(lmp, "v")[0, ax]
    print(f"dim={dim}: column terminal speed {got:.10f} closed form {want:.10f}")
    # approach vt tanh(t g'/vt), vt/g' = 0.73 s: 20 s is 27 of them, tanh(27) = 1 - 1e-23; round-off is left
    assert got == pytest.approx(want, rel=1e-9)


def test_bonded_sheet_floats_flat_at_the_column_draft(make_lmp, tmp_path):
    """A 5 x 5 square sheet (icedem.lattice, h = spacing = 1 m, particle radius 0.5 m) released tilted
    above the water with ice/beam bonds settles flat at the draft h rho_i/rho_w. A sphere of that
    radius displaces at most 524 kg of water, less than the 917 kg per particle: without the column
    shape the sheet would sink.

    E = 0.3 MPa keeps the beam's critical step above dt = 5 ms. Quadratic heave damping (Cd = 40 on
    the footprint) leaves a residual ~ 1/t: measured 3.5e-4 of the draft after 100 s, 1.8e-4 after
    the 200 s run here; bond damping zeta = 0.3 calms the bending modes excited by the tilted landing.
    """
    from icedem import lattice

    h, a = 1.0, 1.0
    sheet = lattice.sheet("square", 5, 5, a, h, 3.0e5, 0.3, rho_ice=917.0)
    assert 1000 * 4 / 3 * math.pi * sheet.radius[0] ** 3 < sheet.mass[0]    # a sphere would sink
    data = sheet.write_data(tmp_path / "sheet.data", zhalf=6.0)
    lmp = make_lmp()
    lmp.commands_string(bu.sheet_deck(data, sheet.bond_coeff(sigma_t=1e12, tau_s=1e12, zeta=0.3), style_args="break no") + f"""
displace_atoms all ramp z 0.8 1.2 x {sheet.positions[:, 0].min()} {sheet.positions[:, 0].max()} units box
fix g all gravity 9.81 vector 0 0 -1
fix b all ice/buoyancy 1000 0.0 shape column {h} v_rho_i
fix d all ice/drag 1000 40 0.0 shape column v_h 917
variable rho_i equal 917
variable h equal {h}
timestep 0.005
run 40000
""")
    z = fu.atoms(lmp, "x")[:, 2]
    v = fu.atoms(lmp, "v")
    want = fu.column_draft(h, 917.0)
    got = h / 2 - z
    print(f"sheet: draft {got.mean():.8f} (spread {np.ptp(got):.2e}) analytic {want:.8f} "
          f"rel.err {got.mean() / want - 1:.2e}")
    assert got.mean() == pytest.approx(want, rel=1e-3)
    assert np.ptp(got) < 1e-3 * want    # flat
    assert np.max(np.abs(v)) < 1e-3


@pytest.mark.parametrize("dim", DIMS)
def test_oblique_coast_down_of_a_submerged_column(lmp, dim):
    """Deep under water, a column coasting along an oblique direction e keeps its direction and slows
    as v0/(1 + c v0 t/m) with c = 0.5 rho_w Cd (|e_h| s H + |e_z| A)."""
    H, A, rho_i, cd = 0.5, 2.0, 900.0, 1.0
    ax = fu.vertical(dim)
    v0 = np.array([0.6, 0.3, -0.8]) if dim == 3 else np.array([0.6, -0.8, 0.0])
    lmp.commands_string(fu.box(dim) + fu.add_column(dim, 1, (0, 0, 0), 0.3, A, H, rho_i) + f"""
velocity all set {v0[0]} {v0[1]} {v0[2]} units box
fix d all ice/drag 1000 {cd} 1000 shape column {H} {rho_i}
""" + fu.integrator(dim))
    s0 = np.linalg.norm(v0)
    ez = abs(v0[ax]) / s0
    eh = math.sqrt(1 - ez * ez)
    m = fu.column_mass(A, H, rho_i)
    c = 0.5 * 1000 * cd * (eh * side(dim, A) * H + ez * A)
    tau = m / (c * s0)
    dt = tau / 100
    lmp.command(f"timestep {dt}")
    vs = []
    for _ in range(40):
        lmp.command("run 25 pre no post no")
        vs.append(fu.atoms(lmp, "v")[0].copy())
    vs = np.array(vs)
    t = dt * 25 * np.arange(1, 41)
    speed = np.linalg.norm(vs, axis=1)
    err = np.max(np.abs(speed / (s0 / (1 + c * s0 * t / m)) - 1))
    print(f"dim={dim}: oblique column coast-down rel. error {err:.2e}")
    assert err < 1e-3    # exact per kick; what is left is the half-kick offset of v_n, O(dt/tau)^2
    assert np.allclose(vs / speed[:, None], v0 / s0, rtol=0, atol=1e-12)


def _drifting_columns(part):
    """Six columns of two kinds dropped into a current under wind (all drag terms), drifting across
    the periodic x boundary; part 'full' runs 600 steps, 'split' 300 + 300."""
    text = """
units si
processors * 1 1
atom_style sphere
atom_modify map array
dimension 3
boundary p p m
comm_modify vel yes
region box block -12 12 -4 4 -3 3
create_box 2 box
pair_style none
neighbor 0.5 bin
neigh_modify every 20 delay 0 check no
"""
    for n in range(1, 7):
        kind = 1 + n % 2
        H, A = (0.8, 1.5) if kind == 1 else (0.5, 0.8)
        text += fu.add_column(3, n, (-10 + 4 * n, 0.5 * n - 2, H / 2 + 0.1 * n), 0.4, A, H, 910.0, kind)
        text += f"set atom {n} omega 0.3 {-0.1 * n} {0.5 - 0.1 * n}\n"
    text += """
group k1 type 1
group k2 type 2
variable h2 equal 0.5
velocity all set 0.3 0 -0.1 units box
fix g all gravity 9.81 vector 0 0 -1
fix b1 k1 ice/buoyancy 1025 0.0 shape column 0.8 910
fix b2 k2 ice/buoyancy 1025 0.0 shape column v_h2 910
fix d1 k1 ice/drag 1025 1.0 0.0 current 0.6 0.1 0 air 1.3 1.2 9 3 0 skin 0.004 rotational 0.2 shape column 0.8 910
fix d2 k2 ice/drag 1025 1.0 0.0 current 0.6 0.1 0 air 1.3 1.2 9 3 0 skin 0.004 rotational 0.2 shape column v_h2 910
fix nve all nve/sphere
timestep 0.02
"""
    text += "run 600\n" if part == "full" else "run 300\nrun 300\n"
    return text + ("write_dump all custom final.dump id xu yu zu vx vy vz omegax omegay omegaz "
                   "modify sort id format float %.17g\n")


def test_columns_on_two_ranks_and_a_split_run_repeat_the_serial_run(run_mpi):
    """Column drag and buoyancy are per atom: np=2 and run 300 + run 300 (the drag store re-applies
    its impulse at the second setup) reproduce the serial 600-step run to 1e-10 relative."""
    def state(result):
        lines = (result.workdir / "final.dump").read_text().splitlines()
        start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
        return np.array([[float(v) for v in l.split()] for l in lines[start:]])

    base = state(run_mpi(_drifting_columns("full"), 1, name="col"))
    assert np.ptp(base[:, 1]) > 15.0    # spread across both rank domains
    for text, nprocs, name in [(_drifting_columns("full"), 2, "col"), (_drifting_columns("split"), 1, "split")]:
        other = state(run_mpi(text, nprocs, name=name))
        dev = float(np.max(np.abs(other[:, 1:] - base[:, 1:])) / np.max(np.abs(base[:, 1:])))
        print(f"columns {name} np={nprocs}: max relative deviation from the serial run {dev:.2e}")
        assert np.array_equal(other[:, 0], base[:, 0]) and dev <= 1e-10
