"""fix ice/buoyancy inside LAMMPS: forces against closed forms, floating draft, energy, keywords."""

import math

import numpy as np
import pytest

import float_util as fu

DIMS = [3, 2]


def scene(dim, radius=1.0, rho_i=900.0, height=None, extra=""):
    """One particle with its centre at `height` above the water line (level 0)."""
    pos = [0.0, 0.0, 0.0]
    pos[fu.vertical(dim)] = 0.0 if height is None else height
    return fu.box(dim) + fu.add_particle(dim, 1, pos, radius, rho_i) + extra


@pytest.mark.parametrize("dim", DIMS)
def test_force_and_outputs_match_closed_form(lmp, dim):
    """run 0 at several immersions: force = rho_w g Vsub, f_ID[2] = Vsub, per-atom fraction = Vsub/V."""
    r, g, rho = 0.7, 9.5, 1025.0
    lmp.commands_string(scene(dim, r, 900.0, 0.0, f"""
fix b all ice/buoyancy {rho} 0.0 g {g}
fix nve all nve/sphere
thermo_style custom step f_b f_b[1] f_b[2] f_b[3]
"""))
    ax = fu.vertical(dim)
    for centre in [2.0, 0.5, 0.1, 0.0, -0.3, -0.7, -3.0]:
        x = np.asarray(lmp.numpy.extract_atom("x"))
        x[0, ax] = centre
        lmp.command("run 0 post no")
        h = min(max(0.0 - centre + r, 0.0), 2 * r)
        vsub = fu.submerged(dim, r, h)
        f = np.asarray(lmp.numpy.extract_atom("f"))[0]
        # closed form in double precision; 1e-12 relative leaves room for round-off in acos/atan2 forms
        assert f[ax] == pytest.approx(rho * g * vsub, rel=1e-12, abs=1e-9)
        assert lmp.numpy.extract_fix("b", 0, 1, 0) == pytest.approx(rho * g * vsub, rel=1e-12, abs=1e-9)
        assert lmp.numpy.extract_fix("b", 0, 1, 1) == pytest.approx(vsub, rel=1e-12, abs=1e-12)
        assert lmp.numpy.extract_fix("b", 0, 1, 2) == (1.0 if h > 0 else 0.0)
        frac = np.asarray(lmp.numpy.extract_fix("b", 1, 1))[0]    # per-atom submerged fraction
        assert frac == pytest.approx(vsub / fu.full(dim, r), rel=1e-12, abs=1e-14)
        others = [k for k in range(3) if k != ax]
        assert all(f[k] == 0.0 for k in others)


@pytest.mark.parametrize("dim", DIMS)
def test_energy_is_conserved_without_drag(lmp, dim):
    """f_ID is the buoyancy potential: KE + gravity PE + f_ID is conserved by velocity Verlet.

    dt = 1e-3 s against a heave period of ~2 s: Verlet's energy error is O((omega dt)^2) ~ 1e-5 of
    the oscillation energy, and it does not drift; 1e-4 of the exchanged energy bounds it safely.
    """
    lmp.commands_string(scene(dim, 1.0, 900.0, 1.5, """
fix g all gravity 9.81 vector 0 -1 0
fix b all ice/buoyancy 1000 0.0
""".replace("0 -1 0", "0 0 -1" if dim == 3 else "0 -1 0") + fu.integrator(dim) + """
timestep 0.001
compute ke all ke
variable etot equal c_ke+f_g+f_b
thermo_style custom step c_ke f_g f_b v_etot
"""))
    lmp.command("run 0")
    e0 = lmp.last_thermo()["v_etot"]
    swing = 0.0
    for _ in range(40):
        lmp.command("run 100 pre no post no")
        row = lmp.last_thermo()
        swing = max(swing, row["c_ke"])
        assert abs(row["v_etot"] - e0) < 1e-4 * swing + 1e-9
    assert swing > 1e3    # the particle did splash down and bob


@pytest.mark.parametrize("dim", DIMS)
def test_dropped_particle_settles_at_the_draft(lmp, dim):
    """Released above the water with drag on, two sizes settle at the draft within 1e-3 relative.

    Drafts are solved here numerically from Vsub(h) rho_w = V rho_i. Quadratic drag damps a heave
    of amplitude a at a rate ~ a^2, so the residual amplitude after t is ~ m/(c t): with Cd = 40 it
    is 6e-4 m after 60 s (measured), so 600 s (dt = 0.02 s, omega dt ~ 0.05) leave ~6e-5 m, well
    below 1e-3 of the draft; the static balance itself does not depend on dt.
    """
    ax = fu.vertical(dim)
    text = fu.box(dim)
    specs = [(1.0, 900.0, -6.0), (0.4, 917.0, 6.0)]
    for n, (r, rho_i, x) in enumerate(specs, start=1):
        pos = [x, 0.0, 0.0]
        pos[ax] = r + 0.5    # bottom 0.5 m above the water
        text += fu.add_particle(dim, n, pos, r, rho_i)
    gvec = "0 0 -1" if dim == 3 else "0 -1 0"
    lmp.commands_string(text + f"""
fix g all gravity 9.81 vector {gvec}
fix b all ice/buoyancy 1000 0.0
fix d all ice/drag 1000 40 0.0
""" + fu.integrator(dim) + """
timestep 0.02
run 30000
""")
    x = fu.atoms(lmp, "x")
    v = fu.atoms(lmp, "v")
    for n, (r, rho_i, _) in enumerate(specs):
        want = fu.draft(dim, r, rho_i)
        got = 0.0 - x[n, ax] + r
        print(f"dim={dim} r={r}: draft {got:.8f} analytic {want:.8f} rel.err {(got - want) / want:.2e}")
        assert got == pytest.approx(want, rel=1e-3)
        assert abs(v[n, ax]) < 1e-3


def test_axis_y_in_3d_and_group(lmp):
    """axis y makes +y the vertical in 3D; atoms outside the fix group feel nothing."""
    text = fu.box(3) + fu.add_particle(3, 1, (-5.0, 0.2, 0.0), 0.5, 900.0) + \
        fu.add_particle(3, 2, (5.0, 0.2, 0.0), 0.5, 900.0)
    lmp.commands_string(text + """
group one id 1
fix b one ice/buoyancy 1000 0.5 axis y g 10
fix nve all nve/sphere
run 0 post no
""")
    f = fu.atoms(lmp, "f")
    h = 0.5 - 0.2 + 0.5
    assert f[0, 1] == pytest.approx(1000 * 10 * fu.cap_volume(0.5, h), rel=1e-12)
    assert f[0, 0] == 0.0 and f[0, 2] == 0.0
    assert np.all(f[1] == 0.0)


@pytest.mark.parametrize("dim", DIMS)
def test_variable_level_and_density(lmp, dim):
    """level and rho_w as equal-style variables follow the variable's current value."""
    ax = fu.vertical(dim)
    lmp.commands_string(scene(dim, 0.5, 900.0, 0.0, """
variable lev equal 0.1+0.001*step
variable rho equal 1020
fix b all ice/buoyancy v_rho v_lev
fix nve all nve/sphere
run 0 post no
"""))
    f = fu.atoms(lmp, "f")
    assert f[0, ax] == pytest.approx(1020 * 9.81 * fu.submerged(dim, 0.5, 0.6), rel=1e-12)
    lmp.command("variable lev equal -0.2")
    lmp.command("run 0 post no")
    f = fu.atoms(lmp, "f")
    assert f[0, ax] == pytest.approx(1020 * 9.81 * fu.submerged(dim, 0.5, 0.3), rel=1e-12)


def _sphere_mass_scene(radii, density_keyword):
    text = fu.box(2)
    for n, r in enumerate(radii, start=1):
        text += f"""
create_atoms 1 single {-15 + 6 * n} 0 0 units box
set atom {n} diameter {2 * r} {density_keyword} 900
"""
    return text + """
fix b all ice/buoyancy 1000 0.0 g 9.81
fix nve all nve/sphere
fix e2d all enforce2d
run 0
"""


@pytest.mark.parametrize("radii,expect", [
    ([1.0], "cannot float"),                      # m/(pi r^2) = 1200 > rho_w
    ([0.1, 0.2, 0.3], "look like spheres'"),      # small: floats, but disc density grows with r
])
def test_2d_sphere_mass_warns(run_mpi, radii, expect):
    """A 2D particle whose mass was set as a sphere's (set ... density) gets a clear warning."""
    bad = run_mpi(_sphere_mass_scene(radii, "density"), 1, name="sphere")
    assert "WARNING" in bad.log and expect in bad.log and "density/disc" in bad.log
    good = run_mpi(_sphere_mass_scene(radii, "density/disc"), 1, name="disc")
    assert "ice/buoyancy" not in "".join(l for l in good.log.splitlines() if "WARNING" in l)
