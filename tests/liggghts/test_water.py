"""fix ice/buoyancy and ice/drag inside LIGGGHTS against closed forms, on column particles
(shape column H rho_i), whose heave is exactly linear:

  draft       A d rho_w = A H rho_i, so d = H rho_i / rho_w;
  heave       m z'' = -rho_w g A z, so omega^2 = rho_w g / (rho_i H) for any footprint A;
  drift       m v' = c (u - v)^2 with c = 0.5 rho_w Cd A_p (A_p = side x d seen along the flow),
              so v(t) = u - u / (1 + c u t / m);
  outputs     the buoyant force rho_w g A e and the potential rho_w g A e^2 / 2 at immersion e.

Velocity Verlet turns omega into omega (1 + (omega dt)^2 / 24 + ...), so after N periods the phase
is off by 2 pi N (omega dt)^2 / 24 (and its own discrete oscillation is exact for a linear force); the drag update is exact for the drift over one kick. The
LAMMPS side checks the same laws in tests/lammps/test_buoyancy_physics.py and test_drag_physics.py.
"""

import math

import numpy as np
import pytest

from .liggghts_util import read_dump, run

G, RHO_W, RHO_I, H = 9.81, 1025.0, 917.0, 1.0
FOOT = 2.0    # footprint A: m^2 in 3D, the width (m, per unit depth) in 2D


def scene(dim, z0, drag="", steps=1000, dt=0.001, every=10):
    """One column particle released with its centre at z0 (level 0) along the vertical axis."""
    mass = RHO_I * FOOT * H
    vertical = "z" if dim == 3 else "y"
    pos = f"0 0 {z0!r}" if dim == 3 else f"0 {z0!r} 0"
    region = "-10 10 -10 10 -5 5" if dim == 3 else "-10 10 -5 5 -0.5 0.5"
    boundary = "p p m" if dim == 3 else "p m p"
    gvec = "0 0 -1" if dim == 3 else "0 -1 0"
    extra = "fix e2d all enforce2d\n" if dim == 2 else ""
    return f"""
units si
dimension {dim}
atom_style sphere
atom_modify map array sort 0 0.0
boundary {boundary}
region box block {region}
create_box 1 box
communicate single vel yes cutoff 2.0
pair_style none
neighbor 0.5 bin
create_atoms 1 single {pos} units box
set atom 1 diameter 1.0
set atom 1 mass {mass!r}
fix g all gravity {G} vector {gvec}
fix b all ice/buoyancy {RHO_W} 0.0 shape column {H} {RHO_I} axis {vertical}
{drag}
fix nve all nve/sphere
{extra}
thermo_style custom step f_b f_b[1]
thermo_modify format float %.15g
thermo {every}
dump d all custom {every} out.dump id x y z vx vy vz
dump_modify d sort id format "%d %.15g %.15g %.15g %.15g %.15g %.15g"
timestep {dt}
run {steps}
"""


def series(result, dim):
    frames = read_dump(result.workdir / "out.dump")
    steps = sorted(frames)
    ax = "z" if dim == 3 else "y"
    return steps, np.array([frames[s][ax][0] for s in steps]), np.array([frames[s]["vx"][0] for s in steps])


@pytest.mark.parametrize("dim", [3, 2])
def test_column_heave_and_draft(tmp_path, dim):
    draft = H * RHO_I / RHO_W
    z_eq = 0.5 * H - draft    # centre of a column floating at its draft, level 0
    amp = 0.05
    omega = math.sqrt(RHO_W * G / (RHO_I * H))
    dt = 0.01 / omega
    periods = 5
    steps = int(round(periods * 2 * math.pi / omega / dt))
    result = run(None, tmp_path, text=scene(dim, z_eq + amp, steps=steps, dt=dt, every=10))
    step, z, _ = series(result, dim)
    t = np.array(step) * dt
    err = np.max(np.abs(z - (z_eq + amp * np.cos(omega * t))))
    bound = amp * 2 * math.pi * periods * (omega * dt) ** 2 / 24
    print(f"dim={dim}: heave max error {err:.2e} m, Verlet phase bound {bound:.2e} m")
    assert err < 2 * bound
    # Verlet's discrete oscillator, cos(w dt) = 1 - (omega dt)^2 / 2, is exact for a linear force:
    # a least-squares fit z = z_c + a cos(w t) + b sin(w t) gives the centre, the draft d = H rho_i/rho_w
    w = math.acos(1 - 0.5 * (omega * dt) ** 2) / dt
    basis = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    (z_c, a, b), *_ = np.linalg.lstsq(basis, z, rcond=None)
    print(f"dim={dim}: fitted centre {z_c:.15f}, expected {z_eq:.15f}, amplitude {math.hypot(a, b):.15f}")
    assert 0.5 * H - z_c == pytest.approx(draft, abs=1e-12)
    assert math.hypot(a, b) == pytest.approx(amp, rel=1e-3)
    # outputs at release: force rho_w g A e and potential rho_w g A e^2/2, immersion e = d - amp
    # (LIGGGHTS heads the thermo columns of f_b and f_b[1] as "b" and "b[1]")
    first = result.thermo()[0]
    e = draft - amp
    assert first["b[1]"] == pytest.approx(RHO_W * G * FOOT * e, rel=1e-12)
    assert first["b"] == pytest.approx(0.5 * RHO_W * G * FOOT * e * e, rel=1e-12)


@pytest.mark.parametrize("dim", [3, 2])
def test_column_drift_reaches_the_current(tmp_path, dim):
    draft = H * RHO_I / RHO_W
    u, cd = 0.4, 1.0
    vertical = "z" if dim == 3 else "y"
    drag = f"fix d all ice/drag {RHO_W} {cd} 0.0 current {u} 0 0 shape column {H} {RHO_I} axis {vertical}"
    side = math.sqrt(FOOT) if dim == 3 else 1.0
    m, c = RHO_I * FOOT * H, 0.5 * RHO_W * cd * side * draft
    tau = m / (c * u)
    dt = tau / 20
    result = run(None, tmp_path, text=scene(dim, 0.5 * H - draft, drag=drag, steps=4000, dt=dt, every=40))
    step, z, vx = series(result, dim)
    t = np.array(step) * dt
    want = u - u / (1 + c * u * t / m)
    err = np.max(np.abs(vx[1:] / want[1:] - 1))
    print(f"dim={dim}: drift max rel. error {err:.2e}; final {vx[-1]:.6f} of {u}")
    assert err < 1e-3    # measured 3.5e-5 at dt = tau/20 (the LAMMPS test allows 1 %)
    assert np.all(np.diff(vx) > 0) and np.all(vx < u) and vx[-1] > 0.99 * u
    # the heave balance is untouched: the column stays at its draft
    assert np.max(np.abs(z - (0.5 * H - draft))) < 1e-9
