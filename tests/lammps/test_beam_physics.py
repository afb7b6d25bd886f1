"""bond_style ice/beam inside LAMMPS against closed forms of beam theory (docs/bond_ice_beam.md).

Chains of 1 m spheres (beam_util): E = 1 GPa, circle section R = 0.5 m unless stated.
"""

import math

import numpy as np
import pytest

from beam_util import (A_CHAIN, E_CHAIN, I_CHAIN, MASS_CHAIN, NU_CHAIN, R_CHAIN, atoms_by_id, chain_deck,
                       default_section, read_record, record, zero_crossings)

G_CHAIN = E_CHAIN / (2 * (1 + NU_CHAIN))


def critical_dt(lmp):
    """Critical step from compute ice/timestep after a run 0."""
    lmp.command("compute dtc all ice/timestep")
    lmp.command("run 0")
    return lmp.extract_compute("dtc", 0, 0)


def relax(lmp, steps, gamma):
    """Damp to rest with fix viscous (static solution by dynamic relaxation)."""
    lmp.command(f"fix relax all viscous {gamma}")
    lmp.command(f"run {steps}")
    lmp.command("unfix relax")


# ---- static cantilever -----------------------------------------------------------------------

@pytest.mark.parametrize("dim,timoshenko,R", [(3, False, R_CHAIN), (2, False, R_CHAIN), (3, True, 2.0),
                                              (2, True, 2.0)])
def test_cantilever_tip_deflection(make_lmp, dim, timoshenko, R):
    """A 20-particle chain clamped at particle 1 (fix freeze: no force, no torque) under a tip
    load P: tip deflection P L^3/(3EI) (+ P L/(kappa G A) with Timoshenko) within 1 %.

    The chain is exact for nodal loads (cubic/Timoshenko element), so what remains is the
    geometric nonlinearity at deflection/L = 0.5 % (~1e-5) and the relaxation residue (~1e-5).
    The Timoshenko cases use a stubby section (R = 2 m) whose shear term is 2.5 %, so a missing
    term would fail the 1 % check.
    """
    n, L = 20, 19.0
    I = math.pi * R**4 / 4
    A = math.pi * R**2
    kappa = 6 * (1 + NU_CHAIN) / (7 + 6 * NU_CHAIN)
    if R == R_CHAIN:    # no section given: the default (in 2D, 1 m deep and 2r high)
        A, I = default_section(dim)
    bend = L**3 / (3 * E_CHAIN * I)
    shear = L / (kappa * G_CHAIN * A) if timoshenko else 0.0
    P = 0.005 * L / bend
    axis = "z" if dim == 3 else "y"
    load = f"0 0 {-P}" if dim == 3 else f"0 {-P} 0"
    lmp = make_lmp()
    style = f"break no timoshenko {'yes' if timoshenko else 'no'}"
    coeff = "1e12 1e12 0.0" + (f" section circle {R}" if R != R_CHAIN else "")
    lmp.commands_string(chain_deck(n, dim, style_args=style, coeff=coeff))
    lmp.commands_string(f"group clamp id 1\ngroup tip id {n}\nfix clamp clamp freeze\n"
                        f"fix load tip addforce {load}\n")
    dt = critical_dt(lmp)
    lmp.command(f"timestep {0.5 * dt}")
    omega1 = 1.8751**2 * math.sqrt(E_CHAIN * I / (MASS_CHAIN * L**4))
    relax(lmp, int(12.0 / omega1 / (0.5 * dt)), 2 * MASS_CHAIN * omega1)
    x = atoms_by_id(lmp)
    w = -x[n - 1, 2 if dim == 3 else 1]
    expect = P * (bend + shear)
    print(f"cantilever dim={dim} timoshenko={timoshenko}: w/theory = {w / expect:.6f}")
    assert w == pytest.approx(expect, rel=0.01), (axis, w, expect)
    if timoshenko:
        assert abs(w / (P * bend) - 1) > 0.02    # the shear term is really there


# ---- first bending mode ---------------------------------------------------------------------

@pytest.mark.parametrize("dim", [3, 2])
def test_first_bending_mode_frequency(make_lmp, dim, tmp_path):
    """Clamped-free chain released from its static tip-load shape: the period of the tip motion
    matches the first cantilever mode, omega1 = 1.8751^2 sqrt(EI/(mu L^4)), within 2 %.

    Lumped masses: the tip particle carries half a cell (m/2), so the chain is the lumped model of
    a uniform beam of length L = 19 m and mu = m/a; its first mode converges as 1/N^2 (~0.1 %
    here). Rotary inertia of the spheres lowers it by ~(r beta1)^2 ~ 1e-3. Measured over three
    periods between zero crossings of the tip deflection.
    """
    n, L = 20, 19.0
    mu = MASS_CHAIN / 1.0
    omega1 = 1.8751**2 * math.sqrt(E_CHAIN * default_section(dim)[1] / (mu * L**4))
    lmp = make_lmp()
    lmp.commands_string(chain_deck(n, dim))
    load = "0 0 -1000" if dim == 3 else "0 -1000 0"
    lmp.commands_string(f"group clamp id 1\ngroup tip id {n}\nset atom {n} mass {MASS_CHAIN / 2}\n"
                        f"fix clamp clamp freeze\nfix load tip addforce {load}\n")
    dt = 0.5 * critical_dt(lmp)
    lmp.command(f"timestep {dt}")
    relax(lmp, int(12.0 / omega1 / dt), 2 * MASS_CHAIN * omega1)
    lmp.command("unfix load")
    lmp.command(f"variable tipw equal {'z' if dim == 3 else 'y'}[{n}]")
    lmp.command("variable t equal time")
    record(lmp, "rec", 4, ["t", "tipw"], tmp_path / "tip.txt")
    period = 2 * math.pi / omega1
    lmp.command(f"run {int(3.6 * period / dt)}")
    lmp.command("unfix rec")
    rec = read_record(tmp_path / "tip.txt")
    crossings = zero_crossings(rec[:, 0], rec[:, 1])
    assert len(crossings) >= 7
    measured = (crossings[6] - crossings[0]) / 3.0
    print(f"first mode dim={dim}: period/theory = {measured / period:.5f}")
    assert measured == pytest.approx(period, rel=0.02), (measured, period)


# ---- breaking ---------------------------------------------------------------------------------

@pytest.mark.parametrize("dim", [3, 2])
def test_chain_pulled_apart_breaks_at_tensile_strength(make_lmp, dim):
    """A 5-particle chain, base frozen, tip pulled by a slowly ramped force F = rate t: the first
    bond breaks when F reaches sigma_t A, within 1 %.

    With a constant ramp the damped chain follows quasi-statically (N = F up to the decayed start
    transient); the ramp adds 2e-5 sigma_t A per step, the resolution of the check.
    """
    sigma_t = 1.0e6
    F_break = sigma_t * default_section(dim)[0]
    lmp = make_lmp()
    lmp.commands_string(chain_deck(5, dim, style_args="break yes", coeff=f"{sigma_t} 1e12 1.0"))
    dt = 0.5 * critical_dt(lmp)
    steps = 50000
    rate = 1.25 * F_break / (steps * dt)
    lmp.commands_string(f"""
timestep {dt}
group clamp id 1
group tip id 5
fix clamp clamp freeze
variable F equal {rate}*time
fix pull tip addforce v_F 0 0
fix br all ice/beam/breaks
variable nbroken equal f_br
fix stop all halt 1 v_nbroken > 0.5 error continue
run {steps}
""")
    assert lmp.extract_fix("br", 0, 1, 0) >= 1    # vector[1]: breaks recorded
    events = np.array(lmp.numpy.extract_fix("br", 2, 2))
    events = np.atleast_2d(events)
    t_first = events[:, 3].min()
    print(f"tensile break dim={dim}: F/(sigma_t A) = {rate * t_first / F_break:.5f}")
    assert rate * t_first == pytest.approx(F_break, rel=0.01)
    assert np.all(events[:, 7] >= 1.0)             # stress ratio at the break


def test_cantilever_breaks_in_bending_at_the_root(make_lmp):
    """A 5-particle cantilever under a ramped tip load breaks at the root bond (1-2) when the
    fibre stress M R / I with M = P L reaches sigma_t, within 1 % (tau_s set out of reach)."""
    sigma_t = 1.0e6
    L = 4.0
    P_break = sigma_t * I_CHAIN / (R_CHAIN * L)
    lmp = make_lmp()
    lmp.commands_string(chain_deck(5, 3, style_args="break yes", coeff=f"{sigma_t} 1e15 1.0"))
    dt = 0.5 * critical_dt(lmp)
    steps = 60000
    rate = 1.25 * P_break / (steps * dt)
    lmp.commands_string(f"""
timestep {dt}
group clamp id 1
group tip id 5
fix clamp clamp freeze
variable P equal -{rate}*time
fix load tip addforce 0 0 v_P
fix damp all viscous {20 * MASS_CHAIN}
fix br all ice/beam/breaks
variable nbroken equal f_br
fix stop all halt 1 v_nbroken > 0.5 error continue
run {steps}
""")
    events = np.atleast_2d(np.array(lmp.numpy.extract_fix("br", 2, 2)))
    first = events[np.argmin(events[:, 3])]
    assert (first[0], first[1]) == (1, 2)
    print(f"bending break: P/P_theory = {rate * first[3] / P_break:.5f}")
    assert rate * first[3] == pytest.approx(P_break, rel=0.01)


def test_compression_never_breaks(make_lmp):
    """Pushing a chain together with ten times the tensile breaking load breaks nothing."""
    sigma_t = 1.0e6
    lmp = make_lmp()
    lmp.commands_string(chain_deck(5, 3, style_args="break yes", coeff=f"{sigma_t} 1e6 1.0"))
    dt = 0.5 * critical_dt(lmp)
    lmp.commands_string(f"""
timestep {dt}
group clamp id 1
group tip id 5
fix clamp clamp freeze
fix push tip addforce {-10 * sigma_t * A_CHAIN} 0 0
fix br all ice/beam/breaks
run 5000
""")
    assert lmp.extract_fix("br", 0, 0) == 0
    x = atoms_by_id(lmp)
    assert x[4, 0] < 4.0 - 0.03    # really compressed: 10 sigma_t A / (EA/L) = 0.01 m per bond


# ---- energy, virial, single() ---------------------------------------------------------------

def _energy_run(make_lmp, tmp_path, zeta, dt_fraction, steps=2000):
    lmp = make_lmp()
    lmp.commands_string(chain_deck(8, 3, coeff=f"1e12 1e12 {zeta}"))
    dt = dt_fraction * critical_dt(lmp)
    lmp.commands_string(f"""
timestep {dt}
velocity all create 1.0 4928459 mom yes rot yes
set group all omega 0.01 -0.02 0.015
compute erot all erotate/sphere
variable etot equal ke+c_erot+pe
""")
    path = tmp_path / f"e-{zeta}-{dt_fraction}.txt"
    record(lmp, "rec", 1, ["etot"], path)
    lmp.command(f"run {steps}")
    lmp.command("unfix rec")
    return read_record(path)[:, 0]


def test_energy_conserved_without_damping(make_lmp, tmp_path):
    """zeta = 0, no breaking: the total energy (translational + rotational KE + bond PE) stays
    within 1 % of its start at a tenth of the critical step, and its fluctuation shrinks as dt^2
    (halving dt: ratio 4, accepted 2.5 to 6) as it must for velocity Verlet. The spins excite
    the highest (rotational) modes, where (omega dt)^2/8 ~ 1e-3 at dt = dt_crit/10."""
    e1 = _energy_run(make_lmp, tmp_path, 0.0, 0.1)
    e2 = _energy_run(make_lmp, tmp_path, 0.0, 0.05, steps=4000)
    f1 = (e1.max() - e1.min()) / e1[0]
    f2 = (e2.max() - e2.min()) / e2[0]
    assert f1 < 1e-2
    print(f"energy fluctuation: {f1:.3e} at dt_c/10, {f2:.3e} at dt_c/20, ratio {f1 / f2:.2f}")
    assert 2.5 < f1 / f2 < 6.0, (f1, f2)


def test_energy_never_rises_with_damping(make_lmp, tmp_path):
    """zeta = 0.3: the total energy falls at every single step (to round-off, 1e-12 of E0). The
    damping loads act through the transposed Jacobian of the same measures, so their power is
    -(rates)^T C (rates) <= 0 (tests/core/test_beam.cpp DampingDissipates); at this zeta the
    dissipation per step exceeds velocity Verlet's own energy oscillation (measured at zeta = 0
    as the band below), so no step may gain energy."""
    e0 = _energy_run(make_lmp, tmp_path, 0.0, 0.2)
    band = (e0.max() - e0.min())
    e = _energy_run(make_lmp, tmp_path, 0.3, 0.2)
    assert e[-1] < 0.5 * e[0]
    rises = np.diff(e)
    print(f"damped energy: largest step change {rises.max():.3e} (E0 = {e[0]:.3e}, undamped band {band:.3e})")
    assert rises.max() <= 1e-12 * e[0], rises.max()


def test_axial_energy_virial_and_single(make_lmp):
    """Two particles, stretched by u: compute pe = 1/2 (EA/L) u^2, the pressure virial
    P_xx V = -N L (tension), and single() through compute bond/local gives the same energy and
    force (all to 1e-8 relative)."""
    lmp = make_lmp()
    lmp.commands_string(chain_deck(2, 3))
    lmp.command("run 0")
    u = 1e-4
    lmp.commands_string(f"""
set atom 2 x {1.0 + u}
compute bl all bond/local dist engpot force
compute press all pressure NULL virial
run 0
""")
    k = E_CHAIN * A_CHAIN / 1.0
    N = k * u
    assert lmp.get_thermo("pe") == pytest.approx(0.5 * k * u * u, rel=1e-8)
    vol = lmp.get_thermo("vol")
    assert lmp.extract_compute("press", 0, 1)[0] * vol == pytest.approx(-N * (1.0 + u), rel=1e-8)
    local = np.atleast_2d(np.array(lmp.numpy.extract_compute("bl", 2, 2)))
    assert local[0, 1] == pytest.approx(0.5 * k * u * u, rel=1e-8)
    assert abs(local[0, 2]) == pytest.approx(N, rel=1e-8)


def test_compute_local_reports_the_stress_ratio(make_lmp):
    """compute ice/beam/local: for an axially stretched bond, ratio = N/(A sigma_t)."""
    sigma_t = 1.0e6
    lmp = make_lmp()
    lmp.commands_string(chain_deck(2, 3, style_args="break yes", coeff=f"{sigma_t} 1e12 0.0"))
    lmp.command("run 0")
    u = 1e-4
    lmp.commands_string(f"set atom 2 x {1.0 + u}\ncompute st all ice/beam/local\nrun 0\n")
    rows = np.atleast_2d(np.array(lmp.numpy.extract_compute("st", 2, 2)))
    N = E_CHAIN * A_CHAIN * u
    assert rows.shape == (1, 7)
    assert tuple(rows[0, :2]) == (1, 2)
    assert rows[0, 3] == pytest.approx(N, rel=1e-8)
    assert rows[0, 2] == pytest.approx(N / (A_CHAIN * sigma_t), rel=1e-8)


# ---- critical time step --------------------------------------------------------------------

def test_critical_timestep_bounds_the_real_limit(make_lmp):
    """The reported step is safe: at 0.95 of it a vibrating chain stays bounded; and it is not
    useless: at 2.5 times it the chain blows up (LAMMPS stops with lost/missing atoms or the
    energy explodes)."""
    def vibrate(factor):
        lmp = make_lmp()
        lmp.commands_string(chain_deck(10, 3, style_args="break no dtcheck no", coeff="1e12 1e12 0.2"))
        dt = critical_dt(lmp)
        lmp.commands_string(f"timestep {factor * dt}\nvariable vz atom 0.01*sin(3.7*id)\n"
                            f"variable vy atom 0.01*cos(1.3*id)\nvelocity all set 0 v_vy v_vz\n"
                            f"compute erot all erotate/sphere\nthermo_style custom step pe ke c_erot\nrun 0\n")
        e0 = lmp.get_thermo("ke")
        try:
            lmp.command("run 3000")
        except Exception:
            return math.inf
        return (lmp.get_thermo("pe") + lmp.get_thermo("ke") + lmp.get_thermo("c_erot")) / e0

    assert vibrate(0.95) < 1.5
    assert vibrate(2.5) > 100.0


def test_dtcheck_stops_a_too_large_step(lmp):
    from conftest import lammps_error
    lmp.commands_string(chain_deck(5, 3))
    msg = lammps_error(lmp, "timestep 0.1\nrun 10\n")
    assert "exceeds the critical time step" in msg and "dtcheck no" in msg


def test_dtcheck_no_allows_it(lmp):
    lmp.commands_string(chain_deck(5, 3, style_args="break no dtcheck no"))
    lmp.commands_string("timestep 1e-3\nrun 1\n")
    assert lmp.get_thermo("step") == 1


def test_changed_bond_coeff_acts_from_the_next_run(make_lmp):
    """The reference length and frame stay with the bond, the constants follow bond_coeff: a
    stretched pair's energy doubles when E doubles between runs (1e-12)."""
    lmp = make_lmp()
    lmp.commands_string(chain_deck(2, 3))
    lmp.commands_string("run 0\nset atom 2 x 1.0001\nrun 0\n")
    e1 = lmp.get_thermo("pe")
    lmp.commands_string(f"bond_coeff 1 {2 * E_CHAIN} {NU_CHAIN} 1e12 1e12 0.0\nrun 0\n")
    assert e1 > 0
    assert lmp.get_thermo("pe") == pytest.approx(2 * e1, rel=1e-12)


def test_first_torsion_mode_frequency(make_lmp, tmp_path):
    """Clamped-free chain spun about its axis with the first mode's profile sin(pi x/(2L)): the
    tip's spin oscillates at omega1 = (pi/(2L)) sqrt(GJ a / I_p) (shaft with rotary inertia
    I_p = 0.4 m r^2 per particle, tip half a cell), within 2 %; measured over three periods."""
    from beam_util import R_CHAIN
    n, L = 20, 19.0
    J = math.pi * R_CHAIN**4 / 2
    I_p = 0.4 * MASS_CHAIN * R_CHAIN**2
    omega1 = math.pi / (2 * L) * math.sqrt(G_CHAIN * J * 1.0 / I_p)
    lmp = make_lmp()
    lmp.commands_string(chain_deck(n, 3))
    lmp.commands_string(f"group clamp id 1\nset atom {n} mass {MASS_CHAIN / 2}\nfix clamp clamp freeze\n")
    dt = 0.5 * critical_dt(lmp)
    lmp.commands_string(f"""
timestep {dt}
set group all omega 0 0 0
velocity all set 0 0 0
group tip id {n}
""")
    # set omega_x per atom from the profile (set ... omega takes constants: loop over atoms)
    for k in range(2, n + 1):
        lmp.command(f"set atom {k} omega {0.01 * math.sin(math.pi * (k - 1) / (2 * L))} 0 0")
    lmp.command(f"dump spin tip custom 2 {tmp_path / 'spin.dump'} id omegax")
    lmp.command("dump_modify spin format float %.17g")
    period = 2 * math.pi / omega1
    lmp.command(f"run {int(3.6 * period / dt)}")
    lmp.command("undump spin")
    lines = (tmp_path / "spin.dump").read_text().splitlines()
    steps = [int(lines[k + 1]) for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    spins = [float(lines[k + 1].split()[1]) for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")]
    crossings = zero_crossings(np.array(steps) * dt, np.array(spins))
    assert len(crossings) >= 7
    measured = (crossings[6] - crossings[0]) / 3.0
    print(f"first torsion mode: period/theory = {measured / period:.5f}")
    assert measured == pytest.approx(period, rel=0.02), (measured, period)
