"""ice/beam state across run boundaries and restarts, its integrator check and its listeners.

Chains of 1 m spheres from beam_util (E = 1 GPa, circle section R = 0.5 m unless stated).
"""

import numpy as np
import pytest

from beam_util import atoms_by_id, chain_deck
from conftest import lammps_error

N = 8
# Energy at every 1000th step in every run compared here: the bond loop that also computes the
# energy is another instantiation, which the AVX2+FMA build may round differently in the last
# bit, so the runs compared must evaluate energies at the same steps.
THERMO = "thermo 1000\nthermo_style custom step ebond ke\n"


def _excite(n=N, dim=3):
    """Deterministic, non-trivial velocities and spins of every particle (all modes excited)."""
    lines = []
    for k in range(1, n + 1):
        if dim == 3:
            lines.append(f"set atom {k} vx {0.01 * (k % 3)} vy {0.02 * ((k * 7) % 5 - 2)} "
                         f"vz {0.015 * ((k * 3) % 4 - 1.5)}")
            lines.append(f"set atom {k} omega {0.03 * (k % 2)} {-0.02 * (k % 3)} {0.05 * ((k % 4) - 1.5)}")
        else:
            lines.append(f"set atom {k} vx {0.01 * (k % 3)} vy {0.02 * ((k * 7) % 5 - 2)} vz 0")
            lines.append(f"set atom {k} omega 0 0 {0.05 * ((k % 4) - 1.5)}")
    return "\n".join(lines) + "\n"


def _damped_chain(dim, zeta=0.3):
    return (chain_deck(N, dim, style_args="break no", coeff=f"1e12 1e12 {zeta}") + _excite(N, dim)
            + "timestep 2e-5\n" + THERMO)


def _state(lmp):
    return np.hstack([atoms_by_id(lmp, "x"), atoms_by_id(lmp, "v"), atoms_by_id(lmp, "omega"),
                      atoms_by_id(lmp, "quat")])


def _ebond(lmp):
    lmp.command("run 0 post no")
    return lmp.get_thermo("ebond")


def _continue_chain(lmp, restart, dim, steps=1000):
    """The damped chain read back from ``restart`` and run ``steps`` more."""
    lmp.commands_string(f"read_restart {restart}\ncomm_modify vel yes\n"
                        f"fix integrate all nve/bpm/sphere{' disc' if dim == 2 else ''}\n"
                        + ("fix plane all enforce2d\n" if dim == 2 else "")
                        + "timestep 2e-5\n" + THERMO + f"run {steps}\n")


# ---- continued runs and restarts ---------------------------------------------------------------

@pytest.mark.parametrize("dim", [3, 2])
def test_continued_run_and_restart_equal_the_uninterrupted_run(make_lmp, tmp_path, dim):
    """A damped chain (zeta = 0.3): run 1000 + run 1000, and run 1000 + restart + run 1000,
    end bit for bit where run 2000 ends (positions, velocities, spins, orientations and the
    bond energy). The damping force of the first step of a run must see the velocities of the
    last evaluation (v at the half step), as the uninterrupted integrator did; with the
    full-step velocity the bond energy differs in the 6th digit. Single rank, same atom order:
    the same arithmetic, so nothing but bit-identity is expected."""
    straight = make_lmp()
    straight.commands_string(_damped_chain(dim) + "run 2000\n")
    ref, e_ref = _state(straight), _ebond(straight)
    assert e_ref > 0.0

    split = make_lmp()
    split.commands_string(_damped_chain(dim) + "run 1000\nrun 1000\n")
    got, e_got = _state(split), _ebond(split)

    restart = tmp_path / "chain.restart"
    first = make_lmp()
    first.commands_string(_damped_chain(dim) + f"run 1000\nwrite_restart {restart}\n")
    second = make_lmp()
    _continue_chain(second, restart, dim)
    res, e_res = _state(second), _ebond(second)
    print(f"dim={dim}: split run vs straight: {np.abs(got - ref).max():.3e}, ebond {e_got / e_ref - 1:.3e}; "
          f"restart vs straight: {np.abs(res - ref).max():.3e}, ebond {e_res / e_ref - 1:.3e}")
    assert np.array_equal(got, ref)
    assert e_got == e_ref
    assert np.array_equal(res, ref)
    assert e_res == e_ref

    # a restart file written during a run (every 500 steps of run 2000, so step 1000 is not the
    # run's last), continued from step 1000
    periodic = make_lmp()
    periodic.commands_string(_damped_chain(dim) + f"restart 500 {tmp_path}/chain.*.restart\nrun 2000\n")
    third = make_lmp()
    _continue_chain(third, tmp_path / "chain.1000.restart", dim)
    assert np.array_equal(_state(third), ref)
    assert _ebond(third) == e_ref


def test_undamped_chain_was_already_continuous(make_lmp):
    """Control: at zeta = 0 no force depends on velocity, so run 1000 + 1000 equals run 2000 with
    or without saved velocities; the damped case above is the one that tests the mechanism."""
    a, b = make_lmp(), make_lmp()
    a.commands_string(_damped_chain(3, zeta=0.0) + "run 2000\n")
    b.commands_string(_damped_chain(3, zeta=0.0) + "run 1000\nrun 1000\n")
    assert np.array_equal(_state(a), _state(b))


def test_velocity_change_between_runs_is_used(make_lmp):
    """After the velocities are changed between two runs (here: set to rest), the first damping
    force sees the new ones, not the saved half-step ones, which no longer belong to this state:
    at rest it is zero, and the setup force equals that of the same state with zeta = 0."""
    rest = "velocity all set 0 0 0\nset group all omega 0 0 0\n"
    a = make_lmp()
    a.commands_string(_damped_chain(3) + "run 500\n" + rest + "run 0 post no\n")
    b = make_lmp()
    b.commands_string(_damped_chain(3) + "run 500\n" + rest
                      + "bond_coeff 1 1e9 0.3 1e12 1e12 0.0\nrun 0 post no\n")
    fa, fb = atoms_by_id(a, "f"), atoms_by_id(b, "f")
    ta, tb = atoms_by_id(a, "torque"), atoms_by_id(b, "torque")
    print(f"force at rest, damped vs undamped: {np.abs(fa - fb).max():.3e} of {np.abs(fb).max():.3e}")
    assert np.abs(fb).max() > 0.0
    assert np.allclose(fa, fb, rtol=1e-13, atol=1e-13 * np.abs(fb).max())
    assert np.allclose(ta, tb, rtol=1e-13, atol=1e-13 * np.abs(tb).max())


# ---- the integrator must turn the bonded particles ---------------------------------------------

def _spun(integrate):
    """A 3-particle chain whose middle particle spins at 5 rad/s about the chain's normal."""
    return (chain_deck(3, 3, style_args="break no", coeff="1e12 1e12 0.0")
            .replace("fix integrate all nve/bpm/sphere\n", integrate)
            + "set atom 2 omega 0 0 5\ntimestep 1e-5\n")


@pytest.mark.parametrize("integrate,culprit", [
    ("fix integrate all nve/sphere\n", "fix integrate (nve/sphere)"),
    ("fix integrate all nve\n", "fix integrate (nve)"),
    ("group a id 1 2\ngroup b id 3\nfix ta a nve/bpm/sphere\nfix tb b nve/sphere\n", "fix tb (nve/sphere)"),
])
def test_integrator_that_leaves_orientations_fixed_is_refused(lmp, integrate, culprit):
    """Under nve/sphere or nve the orientations never change, so a spun particle would keep
    spinning with zero bond energy: the run must stop at init, naming the fix and the remedy."""
    msg = lammps_error(lmp, _spun(integrate) + "run 10\n")
    assert "Bond style ice/beam" in msg and culprit in msg and "fix nve/bpm/sphere" in msg, msg


def test_spun_particle_loads_its_bonds_under_nve_bpm_sphere(lmp):
    """The behaviour the check protects: with nve/bpm/sphere the spun particle twists its bonds
    (bending energy), and a clamped particle outside every integrator is allowed (it keeps its
    position and its frame)."""
    lmp.commands_string(_spun("group free id 2 3\nfix integrate free nve/bpm/sphere\n") + "run 100\n")
    assert lmp.get_thermo("ebond") > 1.0


def test_prescribed_motion_is_not_an_integrator(lmp):
    """fix move prescribes a particle's motion (and frame): it is allowed next to
    nve/bpm/sphere, and a run with no integrator at all (nothing moves) is allowed too."""
    lmp.commands_string(_spun("group root id 1\ngroup free id 2 3\nfix push root move linear 0 0 0.1\n"
                              "fix integrate free nve/bpm/sphere\n") + "run 10\n")
    assert lmp.get_thermo("ebond") > 0.0
    lmp.commands_string("unfix push\nunfix integrate\nrun 10\n")


# ---- settings survive a restart without re-issuing bond_style ------------------------------------

CANTILEVER = """
group root id 1
group tip id {n}
fix clamp root freeze
fix load tip addforce 0 {p} {p}
timestep 2e-5
thermo 100
thermo_style custom step ebond ke
"""
SETTINGS = "break no timoshenko yes up 0 1 0 inertia disc simd no"
NC = 6


def _cantilever_body(n=NC):
    # a tip load whose root stress is many times the strength: with 'break yes' the chain breaks
    return CANTILEVER.format(n=n, p=2e5)


def _cantilever(style_args, restart_file=None):
    deck = chain_deck(NC, 3, style_args=style_args, coeff="1e5 1e5 0.2 section rect 0.6 1.0")
    if restart_file:
        return deck + f"write_restart {restart_file}\n"
    return deck + _cantilever_body()


def test_restart_keeps_bond_style_keywords(make_lmp, tmp_path):
    """bond_style ice/beam break no timoshenko yes up 0 1 0 inertia disc simd no, written to a
    restart file before the first run and read back without re-issuing bond_style, runs a loaded
    rectangular cantilever exactly as the same deck without the restart. Each keyword alone at
    its default changes that run by far more than round-off (break: the bonds break; timoshenko:
    the shear flexibility; up: which axis of the 0.6 x 1.0 section bends; inertia: the rotational
    damping), and simd no shows in the loop the log reports."""
    straight = make_lmp()
    straight.commands_string(_cantilever(SETTINGS) + "run 300\n")
    ref = _state(straight)

    restart = tmp_path / "cantilever.restart"
    make_lmp().commands_string(_cantilever(SETTINGS, restart))
    log = tmp_path / "log.restarted"
    again = make_lmp("-log", str(log))
    again.commands_string(f"read_restart {restart}\ncomm_modify vel yes\nfix integrate all nve/bpm/sphere\n"
                          + _cantilever_body() + "run 300\n")
    got = _state(again)
    print(f"restart vs straight: {np.abs(got - ref).max():.3e}")
    assert np.array_equal(got, ref)
    assert "3D loop, break no, damping on, baseline build" in log.read_text()

    for key, default in [("break no", "break yes"), ("timoshenko yes", "timoshenko no"),
                         ("up 0 1 0", "up 0 0 1"), ("inertia disc", "inertia sphere")]:
        other = make_lmp()
        other.commands_string(_cantilever(SETTINGS.replace(key, default)) + "run 300\n")
        dev = np.abs(_state(other) - ref).max()
        print(f"{default} instead of {key}: state differs by {dev:.3e}")
        assert dev > 1e-9, key


def test_restart_keeps_dtcheck_no(make_lmp, tmp_path):
    """'dtcheck no' comes back from the restart file: a step above the critical one runs (one
    step, before anything can grow), where the default 'dtcheck yes' stops the run."""
    restart = {}
    for flag in ("yes", "no"):
        restart[flag] = tmp_path / f"dt-{flag}.restart"
        make_lmp().commands_string(chain_deck(3, 3, style_args=f"break no dtcheck {flag}")
                                   + f"write_restart {restart[flag]}\n")
    body = "comm_modify vel yes\nfix integrate all nve/bpm/sphere\ntimestep 1.0\nrun 1\n"
    make_lmp().commands_string(f"read_restart {restart['no']}\n" + body)
    msg = lammps_error(make_lmp(), f"read_restart {restart['yes']}\n" + body)
    assert "exceeds the critical time step" in msg


# ---- every fix ice/beam/breaks records -------------------------------------------------------------

def test_two_break_recorders_both_record(lmp):
    """A chain pulled apart breaks; two fix ice/beam/breaks see the same breaks, row for row."""
    lmp.commands_string(chain_deck(4, 3, style_args="break yes", coeff="1e5 1e5 0.0") + """
fix br1 all ice/beam/breaks
fix br2 all ice/beam/breaks
velocity all ramp vx -0.5 0.5 x 0 3 units box
timestep 1e-5
run 200
""")
    n1, n2 = lmp.extract_fix("br1", 0, 1, 0), lmp.extract_fix("br2", 0, 1, 0)
    print(f"breaks recorded: {n1}, {n2}; broken now: {lmp.extract_fix('br1', 0, 0)}")
    assert n1 >= 1 and n2 == n1 == lmp.extract_fix("br1", 0, 0) == lmp.extract_fix("br2", 0, 0)
    rows1 = lmp.numpy.extract_fix("br1", 2, 2)
    rows2 = lmp.numpy.extract_fix("br2", 2, 2)
    assert np.array_equal(rows1, rows2)


def test_continued_run_on_2_and_4_ranks(run_mpi):
    """The damped chain cut by rank boundaries (bonds cross them): run 500 + run 500 on 2 and 4
    ranks equals run 1000 on 1 rank to round-off of another summation order (1e-12 of the
    largest displacement; with the full-step velocities at the second setup: 1.1e-7)."""
    from beam_util import read_dump_positions
    dump = "write_dump all custom final.dump id x y z modify format float %.17g sort id\n"
    ref = read_dump_positions(run_mpi(_damped_chain(3) + "run 1000\n" + dump, 1, name="straight").workdir
                              / "final.dump")
    start = np.stack([np.arange(N, dtype=float), np.zeros(N), np.zeros(N)], axis=1)
    disp = np.abs(ref[:, 1:] - start).max()
    assert disp > 1e-4
    for n in (2, 4):
        got = read_dump_positions(run_mpi(_damped_chain(3) + "run 500\nrun 500\n" + dump, n,
                                          name="split").workdir / "final.dump")
        err = np.abs(got[:, 1:] - ref[:, 1:]).max() / disp
        print(f"{n} ranks, run 500 + 500 vs 1 rank run 1000: {err:.2e} of the displacement")
        assert err < 1e-12
