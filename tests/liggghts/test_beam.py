"""bond_style ice/beam inside LIGGGHTS (fix ice/orient for the orientations, the bond factory
interposed by the launcher): 2D bonded chains, the same scenes through LAMMPS (atom_style
bpm/sphere, fix nve/bpm/sphere). Both engines evaluate each bond with the same kernel
(lammps/bond_ice_beam_kernel.h) on the same slot state, and turn the particles by the same
scheme (core/orientation.h in LIGGGHTS, fix nve/bpm/sphere in LAMMPS), so the trajectories agree
to round-off: the engines differ only in the order of floating-point sums (force accumulation,
the quaternion product written in another order). Closed forms: the cantilever's static tip
deflection P L^3 / (3 E I) and the chain's break at F = sigma_t A.
"""

import math

import numpy as np
import pytest

from icedem import deck
from .liggghts_util import read_dump, relative_difference, run, thermo_table

E, NU, RHO = 1.0e9, 0.3, 900.0
A_2D, I_2D = 1.0, 1.0 / 12.0    # 2D default section: 1 m deep, 2 r = 1 m high
COLUMNS = ["x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz"]
# the orientation quaternion (w i j k) in each engine's dump
ORIENT = {"liggghts": " ".join(f"f_orient[{k}]" for k in range(1, 5)),
          "lammps": " ".join(f"c_q[{k}]" for k in range(1, 5))}
# 15 digits in a local dump of compute ice/beam/local (7 columns)
LOCAL_FMT = {"liggghts": 'dump_modify bonds format "' + " ".join(["%.15g"] * 7) + '"',
             "lammps": "dump_modify bonds format float %.15g"}


def chain_data(path, engine, n, dim=2):
    """An n-particle chain along x (spacing 1 m, diameter 1 m), bonds i-(i+1), as a data file."""
    lines = ["IceDEM chain", "", f"{n} atoms", f"{n - 1} bonds", "1 atom types", "1 bond types"]
    if engine == "lammps":
        lines.append("2 extra bond per atom")
    lines += ["", f"-2 {n + 2} xlo xhi", "-8 8 ylo yhi", "-0.5 0.5 zlo zhi" if dim == 2 else "-8 8 zlo zhi", "", "Atoms", ""]
    for k in range(n):
        # bpm/sphere: id mol type diameter density x y z; hybrid sphere molecular: id type x y z diameter density mol
        lines.append(f"{k + 1} 1 1 1.0 {RHO} {k}.0 0.0 0.0" if engine == "lammps"
                     else f"{k + 1} 1 {k}.0 0.0 0.0 1.0 {RHO} 1")
    lines += ["", "Bonds", ""] + [f"{k + 1} 1 {k + 1} {k + 2}" for k in range(n - 1)]
    path.write_text("\n".join(lines) + "\n")


def chain(engine, workdir, n, body, style="break no", coeff="1e12 1e12 0.1", dim=2, restart=None):
    """Input text of a chain clamped at atom 1 (left out of the integrator), tip = atom n, in a box
    that follows the atoms along the chain (a broken-off tip flies); with
    ``restart``, the system is read from that restart file instead of the data file."""
    workdir.mkdir(parents=True, exist_ok=True)
    chain_data(workdir / "chain.data", engine, n, dim)
    # (the sort setting is not in a restart file; sorting needs a bin size in a box this small)
    source = f"read_restart {restart}\natom_modify sort 0 0.0" if restart else "read_data chain.data"
    if engine == "lammps":
        head = (("atom_style bpm/sphere\natom_modify map array sort 0 0.0\n" if not restart else "")
                + f"comm_modify vel yes\n{source}\n")
        # LIGGGHTS's fix nve/sphere gives a particle the inertia of a disc, 0.5 m r^2, in 2D
        integrate = (f"fix integrate mobile nve/bpm/sphere{' disc' if dim == 2 else ''}\n"
                     "compute q all property/atom quatw quati quatj quatk\n")
        fmt = "dump_modify d sort id format float %.15g"
    else:
        head = (("atom_style hybrid sphere molecular\natom_modify map array sort 0 0.0\n" if not restart else "")
                # LIGGGHTS sizes the ghost shell by the neighbour cutoff alone: 1.5 bond lengths
                + f"communicate single vel yes cutoff 1.5\n{source}\n")
        integrate = "fix integrate mobile nve/sphere\nfix orient all ice/orient\n"
        fmt = 'dump_modify d sort id format "%d' + " %.15g" * (len(COLUMNS) + 4) + '"'
    setup = "" if restart else f"""units si
dimension {dim}
boundary m f {'p' if dim == 2 else 'f'}
"""
    bonds = "" if restart else f"""special_bonds lj 1 1 1 coul 1 1 1
bond_style ice/beam {style} simd no
bond_coeff 1 {E} {NU} {coeff}
"""
    return f"""{setup}newton on off
processors * 1 1
{head}neighbor 0.3 bin
{bonds}group clamp id 1
group mobile subtract all clamp
group tip id {n}
{integrate}{'fix plane all enforce2d' if dim == 2 else ''}
{body.format(orient=ORIENT[engine], fmt=fmt, load_z=-1e5 if dim == 3 else 0, local_fmt=LOCAL_FMT[engine])}"""


SWING = """fix load tip addforce 0 -2e5 {load_z}
timestep 1e-4
dump d all custom 200 chain.dump id x y z vx vy vz omegax omegay omegaz {orient}
{fmt}
run 4000
"""


def both(tmp_path, n, body, nprocs=1, **kw):
    ours = run(None, tmp_path / "liggghts", text=chain("liggghts", tmp_path / "liggghts", n, body, **kw),
               nprocs=nprocs)
    deck.run("chain", tmp_path / "lammps", text=chain("lammps", tmp_path / "lammps", n, body, **kw))
    return ours, read_dump(ours.workdir / "chain.dump"), read_dump(tmp_path / "lammps" / "chain.dump")


def orientation_difference(a, b):
    """Largest difference of the quaternions of two dumps (LIGGGHTS a, LAMMPS b)."""
    return max(float(np.max(np.abs(a[s][f"f_orient[{k}]"] - b[s][f"c_q[{k}]"]))) for s in a for k in range(1, 5))


@pytest.mark.parametrize("dim,nprocs", [(2, 1), (2, 2), (3, 1), (3, 2)])
def test_swinging_cantilever_matches_lammps_to_round_off(tmp_path, dim, nprocs):
    """A 9-particle damped cantilever under a sudden tip load (in 3D also out of plane, so it
    bends in both planes and twists) swings for 4000 steps: positions, velocities, spins and
    orientations as in LAMMPS. Measured: in 2D identical to the last digit of %.15g; in 3D within
    6e-12, the round-off of the quaternion update (the engines write its products in another
    order; 2e-15 in the quaternions) grown over 4000 steps of a stiff lattice."""
    _, a, b = both(tmp_path, 9, SWING, nprocs=nprocs, dim=dim)
    def largest(column, atom=None):
        return max(float(np.max(np.abs(a[s][column] if atom is None else a[s][column][atom]))) for s in a)
    assert largest("y", -1) > 0.05 and largest("omegaz") > 0.01    # it bent
    if dim == 3:
        assert largest("z", -1) > 0.02 and largest("omegay") > 0.005
    diff, turn = relative_difference(a, b, COLUMNS), orientation_difference(a, b)
    print(f"{dim}D, {nprocs} rank(s): largest relative difference {diff:.1e}, orientation {turn:.1e}")
    assert diff < 1e-9 and turn < 1e-12


def test_restart_continues_the_swing_on_two_ranks(tmp_path):
    """2000 steps, write_restart, read_restart (bond style and coefficients, the bonds' reference
    state, the orientations and the dashpots' velocities from the file), 2000 more: the same
    trajectory as 4000 uninterrupted steps, on 2 ranks; and so does a restart file that
    `restart 1000` wrote at step 2000 of a run of 4000."""
    whole = run(None, tmp_path / "whole", nprocs=2, text=chain("liggghts", tmp_path / "whole", 9, SWING))
    split = tmp_path / "split"
    first = SWING.replace("run 4000", "run 2000\nwrite_restart chain.restart")
    run(None, split, nprocs=2, text=chain("liggghts", split, 9, first))
    resumed = run(None, split, nprocs=2, text=chain("liggghts", split, 9, SWING.replace("run 4000", "run 2000"),
                                                   restart="chain.restart"))
    for fix in ("ICE_BEAM_STATE", "orient", "ICE_VELOCITIES"):
        assert f"Resetting per-atom state of Fix {fix}" in resumed.log, fix
    a, b = read_dump(whole.workdir / "chain.dump"), read_dump(split / "chain.dump")
    assert min(b) == 2000 and max(b) == 4000
    diff = relative_difference(a, b, COLUMNS)
    print(f"restart split vs uninterrupted: largest relative difference {diff:.1e}")
    assert diff < 1e-12

    # a restart file written during a run (every 1000 steps of run 4000, so step 2000 is not the
    # run's last): the dashpots' velocities must have been saved at that step too
    periodic = tmp_path / "periodic"
    run(None, periodic, nprocs=2,
        text=chain("liggghts", periodic, 9, SWING.replace("run 4000", "restart 1000 chain.*.restart\nrun 4000")))
    run(None, periodic, nprocs=2, text=chain("liggghts", periodic, 9, SWING.replace("run 4000", "run 2000"),
                                             restart="chain.2000.restart"))
    c = read_dump(periodic / "chain.dump")
    assert min(c) == 2000 and max(c) == 4000
    diff = relative_difference(a, c, COLUMNS)
    print(f"mid-run restart vs uninterrupted: largest relative difference {diff:.1e}")
    assert diff < 1e-12


# the load as a function of the step: LIGGGHTS's restart files do not hold the simulation time
PULL = """compute dtc all ice/timestep
compute bl all ice/beam/local
fix br all ice/beam/breaks
variable F equal {rate_per_step}*step
fix pull tip addforce v_F 0 0
variable x5 equal x[5]
variable vx5 equal vx[5]
timestep {dt}
thermo_style custom step c_dtc f_br f_br[1] v_x5 v_vx5
thermo_modify format float %.15g
thermo 50
dump bonds all local 10000 bonds.dump c_bl[1] c_bl[2] c_bl[3] c_bl[4] c_bl[5] c_bl[6] c_bl[7]
{{local_fmt}}
dump d all custom 10000 chain.dump id x y z vx vy vz omegax omegay omegaz {{orient}}
{{fmt}}
run {steps}
"""


def test_chain_pulled_to_breaking_matches_lammps_and_the_tensile_strength(tmp_path):
    """A 5-particle chain, base clamped, tip pulled along the chain by F = rate t (given per step): the
    first bond
    breaks when F reaches sigma_t A (2D default section, A = 1 m^2), within 1 %, at the same step
    as in LAMMPS, with the same trajectory up to and after it; compute ice/timestep and compute
    ice/beam/local give LAMMPS's values.

    With a slow ramp the damped chain follows quasi-statically (N = F up to the decayed start
    transient); thermo every 50 steps resolves the break to 50 steps of 50000, 1.25e-3 of the ramp.
    """
    sigma_t, steps, dt = 1.0e6, 50000, 3.0e-5    # dt: half the critical step with zeta = 1 (6.7e-5)
    F_break = sigma_t * A_2D
    rate = 1.25 * F_break / (steps * dt)
    # the ramp reaches F_break at 0.8 steps; the run stops soon after, while the broken-off tip is near
    ours, a_dump, b_dump = both(tmp_path, 5, PULL.format(rate_per_step=rate * dt, dt=dt, steps=int(0.84 * steps)), style="break yes",
                                coeff=f"{sigma_t} 1e12 1.0")
    a = thermo_table(ours.workdir / "log.liggghts")
    b = thermo_table(tmp_path / "lammps" / "log.lammps")
    assert a.shape == b.shape and a.shape[0] == int(0.84 * steps) // 50 + 1
    broke = np.nonzero(a[:, 2] > 0.5)[0]
    assert len(broke) > 0, "the chain never broke"
    t_first = a[broke[0], 0] * dt
    print(f"tensile break: F/(sigma_t A) = {rate * t_first / F_break:.5f}; "
          f"largest thermo difference {np.max(np.abs(a - b) / np.maximum(np.abs(b), 1.0)):.1e}")
    assert rate * t_first == pytest.approx(F_break, rel=0.01)
    assert np.array_equal(a[:, :4], b[:, :4])      # step, critical step, broken bonds, breaks recorded
    assert np.max(np.abs(a[:, 4:] - b[:, 4:]) / np.maximum(np.abs(b[:, 4:]), 1.0)) < 1e-9
    assert a[-1, 2] >= 1 and a[-1, 3] == a[-1, 2]
    assert relative_difference(a_dump, b_dump, COLUMNS) < 1e-9
    # per-bond output before the break (step 10000: F = 0.25 sigma_t A): the same rows, axial N = F
    ours_local = (ours.workdir / "bonds.dump").read_text()
    theirs_local = (tmp_path / "lammps" / "bonds.dump").read_text()
    rows = [np.array([[float(v) for v in line.split()] for line in text.split("ITEM: ENTRIES")[2].split("ITEM:")[0]
                      .strip().splitlines()[1:]]) for text in (ours_local, theirs_local)]
    assert rows[0].shape == (4, 7)
    assert np.max(np.abs(rows[0] - rows[1]) / np.maximum(np.abs(rows[1]), 1.0)) < 1e-9
    assert rows[0][:, 3] == pytest.approx(rate * 10000 * dt, rel=0.01)


def test_cantilever_tip_deflection_closed_form(tmp_path):
    """A 20-particle 2D cantilever (clamped at atom 1) under a tip load P, relaxed to rest with fix
    viscous: tip deflection P L^3 / (3 E I), I = 1/12 m^4 (the 2D default section), within 1 %.
    The chain is exact for nodal loads (cubic element), so what remains is the geometric
    nonlinearity at deflection/L = 0.5 % and the relaxation residue (as in LAMMPS's test)."""
    n, L = 20, 19.0
    bend = L**3 / (3 * E * I_2D)
    P = 0.005 * L / bend
    mass = RHO * 4.0 / 3.0 * math.pi * 0.5**3
    omega1 = 1.8751**2 * math.sqrt(E * I_2D / (mass * L**4))
    dt = 2.0e-4
    body = f"""fix load tip addforce 0 {-P} 0
fix relax all viscous {2 * mass * omega1}
timestep {dt}
dump d all custom {{steps}} chain.dump id x y z vx vy vz omegax omegay omegaz {{orient}}
{{fmt}}
run {{steps}}
""".replace("{steps}", str(int(12.0 / omega1 / dt)))
    ours = run(None, tmp_path, text=chain("liggghts", tmp_path, n, body, coeff="1e12 1e12 0.0"))
    last = read_dump(ours.workdir / "chain.dump")
    w = -last[max(last)]["y"][-1]
    print(f"cantilever: w/theory = {w / (P * bend):.6f}")
    assert w == pytest.approx(P * bend, rel=0.01)


ERRORS = [
    ("no_orient", {"integrate": "fix integrate mobile nve/sphere\n"},
     ["Bond style ice/beam needs the particles' orientations", "fix ID all ice/orient", "found 0"]),
    ("orient_first", {"integrate": "fix orient all ice/orient\nfix integrate mobile nve/sphere\n"},
     ["Fix orient ice/orient must be defined after the time integrator fix integrate (nve/sphere)"]),
    ("not_turned", {"integrate": "group part id 1 2 3\nfix integrate mobile nve/sphere\nfix orient part ice/orient\n"},
     ["6 bonded particle(s) (e.g. atom 4) are moved by a time integrator but not turned by fix orient"]),
    ("simd", {"style": "break no simd yes"}, ["'simd yes' is not available in LIGGGHTS"]),
    ("newton", {"newton": "newton on on"}, ["with 'break yes' requires newton_bond off"]),
    ("coeff", {"coeff": "-1 1e12 0.1"}, ["Bond style ice/beam: tensile strength sigma_t must be > 0, got -1"]),
    ("ghost_cutoff", {"cutoff": "communicate single vel yes"},
     ["the longest bond (1) is longer than the ghost cutoff (0.3)", "communicate single vel yes cutoff 1.5"]),
]


@pytest.mark.parametrize("name,edit,words", ERRORS, ids=[e[0] for e in ERRORS])
def test_bad_bond_setups_are_refused(tmp_path, name, edit, words):
    text = chain("liggghts", tmp_path, 9, "timestep 1e-5\nrun 0\n",
                 style=edit.get("style", "break yes").replace(" simd no", ""), coeff=edit.get("coeff", "1e12 1e12 0.1"))
    text = text.replace(" simd no simd yes", " simd yes")
    if "integrate" in edit:
        text = text.replace("fix integrate mobile nve/sphere\nfix orient all ice/orient\n", edit["integrate"])
    if "newton" in edit:
        text = text.replace("newton on off", edit["newton"])
    if "cutoff" in edit:
        text = text.replace("communicate single vel yes cutoff 1.5", edit["cutoff"])
    result = run(None, tmp_path, text=text, expect_fail=True, nprocs=2 if "cutoff" in edit else 1)
    for w in words:
        assert w in result.error(), (w, result.error())


def test_broken_bonds_stay_broken_through_a_restart(tmp_path):
    """The pulled chain of the test above, split by write_restart/read_restart after its first
    break (42000 steps): the broken bond comes back broken (type 0, skipped by the bond list),
    fix ice/beam/breaks counts it again, and the next 3000 steps (on 2 ranks) give the thermo rows
    of the uninterrupted run."""
    sigma_t, steps, dt = 1.0e6, 50000, 3.0e-5
    rate = 1.25 * sigma_t * A_2D / (steps * dt)
    kw = dict(style="break yes", coeff=f"{sigma_t} 1e12 1.0")
    whole = run(None, tmp_path / "whole", nprocs=2,
                text=chain("liggghts", tmp_path / "whole", 5, PULL.format(rate_per_step=rate * dt, dt=dt, steps=45000), **kw))
    split = tmp_path / "split"
    run(None, split, nprocs=2, text=chain("liggghts", split, 5, PULL.format(rate_per_step=rate * dt, dt=dt, steps=42000)
                                         + "write_restart chain.restart\n", **kw))
    resumed = run(None, split, nprocs=2, text=chain("liggghts", split, 5, PULL.format(rate_per_step=rate * dt, dt=dt, steps=3000),
                                                   restart="chain.restart", **kw))
    a = thermo_table(whole.workdir / "log.liggghts")
    b = thermo_table(split / "log.liggghts")
    assert b[0, 0] == 42000 and b[-1, 0] == 45000 and b[0, 2] >= 1    # broken bonds counted at the start
    rows = a[np.isin(a[:, 0], b[:, 0])]
    assert rows.shape == b.shape
    # column 3 (breaks recorded since the fix was defined) restarts from 0 with the new fix
    cols = [0, 1, 2, 4, 5]
    diff = np.max(np.abs(rows[:, cols] - b[:, cols]) / np.maximum(np.abs(rows[:, cols]), 1.0))
    print(f"broken chain, restart split vs uninterrupted: largest relative difference {diff:.1e}")
    assert diff < 1e-12
    assert "Resetting per-atom state of Fix ICE_BEAM_STATE" in resumed.log
