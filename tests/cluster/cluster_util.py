"""Helpers of tests/cluster: run a deck on the cluster build or on the wheel build, read dumps.

``make test-cluster`` exports the cluster build's environment (ICEDEM_LMP, ICEDEM_MPIRUN,
ICEDEM_BUILD), the python of the cluster build's venv (ICEDEM_CLUSTER_PYTHON) and the wheel
plugin build's directory (ICEDEM_WHEEL_BUILD); the wheel run drops the first three, so
scripts/lmp-ice and scripts/python-ice fall back to the venv's lmp, python and MPICH.
"""

import os
from pathlib import Path

import numpy as np
import pytest

from icedem import deck

ROOT = Path(__file__).resolve().parents[2]
PYTHON_ICE = ROOT / "scripts" / "python-ice"

if not os.environ.get("ICEDEM_CLUSTER"):
    pytest.skip("the cluster build is tested by 'make test-cluster'", allow_module_level=True)

CLUSTER_LMP = Path(os.environ["ICEDEM_LMP"])
CLUSTER_PLUGIN = Path(os.environ["ICEDEM_BUILD"])
CLUSTER_PREFIX = CLUSTER_LMP.parent.parent
WHEEL_PLUGIN = Path(os.environ.get("ICEDEM_WHEEL_BUILD", ROOT / "build"))
# the venv of the cluster build's lammps module and mpi4py (scripts/cluster/build-python.sh)
CLUSTER_PYTHON = Path(os.environ.get("ICEDEM_CLUSTER_PYTHON",
                                     f"{CLUSTER_PREFIX}-python/bin/python"))


def cluster_env() -> dict:
    return dict(os.environ)


def cluster_python_env() -> dict:
    """The cluster environment with scripts/python-ice pointed at the cluster build's python."""
    env = cluster_env()
    env["ICEDEM_PYTHON"] = str(CLUSTER_PYTHON)
    return env


def wheel_env() -> dict:
    drop = ("ICEDEM_LMP", "ICEDEM_MPIRUN", "ICEDEM_MPIRUN_FLAGS", "LAMMPS_PLUGIN_PATH",
            "ICEDEM_PYTHON")
    env = {k: v for k, v in os.environ.items() if k not in drop}
    env["ICEDEM_BUILD"] = str(WHEEL_PLUGIN)
    return env


def run_deck(text: str, workdir: Path, nprocs: int, env: dict, expect_fail: bool = False,
             timeout: int = 300) -> str:
    """Run input text with scripts/lmp-ice on nprocs ranks in workdir; return the log text."""
    result = deck.run("test", workdir, nprocs=nprocs, text=text, timeout=timeout, env=env, check=False)
    if expect_fail:
        assert result.returncode != 0, f"the run was expected to fail:\n{result.log[-2000:]}"
    elif result.returncode != 0:
        raise AssertionError(f"lmp-ice failed ({result.returncode}) in {workdir}:\n{result.stdout}\n"
                             f"{result.stderr}\n{result.log[-3000:]}")
    return result.log


def read_last_frame(path: Path) -> np.ndarray:
    """The last frame of a text 'dump custom' file, sorted by id, as an array of floats."""
    lines = path.read_text().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    data = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    return data[np.argsort(data[:, 0])]


def read_dump(path: Path) -> np.ndarray:
    """The atoms of a one-frame 'dump custom' text file, sorted by id, as an array of floats."""
    lines = path.read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    data = np.array([[float(v) for v in line.split()] for line in lines[start:] if line.strip()])
    return data[np.argsort(data[:, 0])]


# --- Deterministic host-style scenes, from data files (atom IDs independent of the rank count)

def write_impact_data(path: Path, seed: int = 20251212) -> None:
    """A bonded plate (7x1x7 spheres) and a bonded ball-cluster (3x3x3) flying at it, lj units.

    Positions sit on a unit simple-cubic lattice, jittered by up to 0.05 so that no contact or
    bond is symmetric; the cluster moves at -0.2 along y and both bodies spin a little.
    """
    rng = np.random.default_rng(seed)
    atoms = []
    for i in range(7):
        for k in range(7):
            atoms.append((1, (i - 3.0, 0.0, k - 3.0)))
    for i in range(3):
        for j in range(3):
            for k in range(3):
                atoms.append((2, (i - 1.0, j + 1.9, k - 1.0)))
    lines = ["IceDEM cluster test: bonded plate and impactor", "", f"{len(atoms)} atoms", "1 atom types",
             "1 bond types", "", "-6 6 xlo xhi", "-4 6 ylo yhi", "-6 6 zlo zhi", "", "Atoms # bpm/sphere", ""]
    vel = ["", "Velocities", ""]
    for n, (mol, xyz) in enumerate(atoms, start=1):
        x = np.array(xyz) + rng.uniform(-0.05, 0.05, 3)
        lines.append(f"{n} {mol} 1 1.0 1.9098593171027443 {x[0]:.17g} {x[1]:.17g} {x[2]:.17g}")
        v = rng.uniform(-0.01, 0.01, 3) + (np.array([0.0, -0.2, 0.0]) if mol == 2 else 0.0)
        w = rng.uniform(-0.01, 0.01, 3)
        vel.append(f"{n} {v[0]:.17g} {v[1]:.17g} {v[2]:.17g} {w[0]:.17g} {w[1]:.17g} {w[2]:.17g}")
    path.write_text("\n".join(lines + vel) + "\n")


IMPACT_DECK = """# bpm/rotational bonds and bpm/spring contacts: a bonded cluster hits a bonded plate
units lj
atom_style bpm/sphere
boundary p p p
newton on off
comm_modify vel yes cutoff 2.6
special_bonds lj 0.0 1.0 1.0 coul 0.0 1.0 1.0
read_data impact.data extra/bond/per/atom 20 extra/special/per/atom 50
group plate molecule 1
group ball molecule 2
neighbor 1.0 bin
pair_style bpm/spring
pair_coeff 1 1 1.0 1.0 1.0
bond_style bpm/rotational break no smooth no
bond_coeff 1 1.0 0.2 0.02 0.02 0.20 0.04 0.04 0.04 0.1 0.02 0.002 0.002
create_bonds many plate plate 1 0.0 1.5
create_bonds many ball ball 1 0.0 1.5
neighbor 0.3 bin
special_bonds lj 0.0 1.0 1.0 coul 1.0 1.0 1.0
fix 1 all nve/bpm/sphere
timestep 0.05
thermo 50
thermo_style custom step atoms ke pe ebond
thermo_modify norm no
run ${nsteps}
write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
"""


def write_ice_data(path: Path, seed: int = 7) -> None:
    """A floating 6x6 ice plate (spheres of 1 m on a 1 m square lattice at the water line) and one
    ice block just above its centre, falling at 10 m/s, units si; positions jittered by 1 mm."""
    rng = np.random.default_rng(seed)
    atoms = [(1, (i - 2.5, j - 2.5, -0.1)) for i in range(6) for j in range(6)]
    atoms.append((2, (0.02, -0.03, 0.92)))
    lines = ["IceDEM cluster test: a block hits a floating bonded plate", "", f"{len(atoms)} atoms",
             "1 atom types", "1 bond types", "", "-6 6 xlo xhi", "-6 6 ylo yhi", "-4 4 zlo zhi", "",
             "Atoms # bpm/sphere", ""]
    vel = ["", "Velocities", ""]
    for n, (mol, xyz) in enumerate(atoms, start=1):
        x = np.array(xyz) + rng.uniform(-1e-3, 1e-3, 3)
        lines.append(f"{n} {mol} 1 1.0 900 {x[0]:.17g} {x[1]:.17g} {x[2]:.17g}")
        v = (0.0, 0.0, -10.0) if mol == 2 else (0.0, 0.0, 0.0)
        vel.append(f"{n} {v[0]} {v[1]} {v[2]} 0 0 0")
    path.write_text("\n".join(lines + vel) + "\n")


# ice/beam bonds (breakable), ice/contact, ice/buoyancy, ice/drag: every style of the plugin
ICE_SETUP = """units si
atom_style bpm/sphere
boundary f f f
newton off
comm_modify vel yes cutoff 2.0
atom_modify map array
"""
ICE_STYLES = """neighbor 0.3 bin
pair_style ice/contact
pair_coeff * * 1e9 0.3 0.3 1e7 0.3
bond_style ice/beam break yes
bond_coeff 1 1e9 0.3 3e5 3e5 0.1
"""
ICE_FIXES = """fix grav all gravity 9.81 vector 0 0 -1
fix float all ice/buoyancy 1025 0.0
fix drag all ice/drag 1025 1.0 0.0
fix move all nve/bpm/sphere
compute nb all nbond/atom
compute bonds all reduce sum c_nb
thermo_style custom step ke c_bonds
thermo_modify norm no
thermo 50
timestep 1e-4
"""
ICE_DECK = (ICE_SETUP + "read_data ice.data extra/bond/per/atom 6 extra/special/per/atom 20\n"
            + "group plate molecule 1\n" + ICE_STYLES
            + "special_bonds lj 0 1 1 coul 0 1 1\ncreate_bonds many plate plate 1 0.9 1.1\n"
            + "special_bonds lj 1 1 1 coul 1 1 1\n" + ICE_FIXES
            + "run ${first}\nwrite_restart ice.restart\nrun ${second}\n"
            + "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz "
              "modify sort id format float %.17g\n")
ICE_RESTART_DECK = (ICE_SETUP + "read_restart ice.restart\n" + ICE_STYLES
                    + "special_bonds lj 1 1 1 coul 1 1 1\n" + ICE_FIXES + "run ${second}\n"
                    + "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz "
                      "modify sort id format float %.17g\n")


def floe_deck(first: int, second: int, restart: bool = False) -> str:
    """24 floe discs (2D, 100 m across, 1 m thick) on a converging velocity field with ice/floe:
    compressive failures and ridging (radius and thickness change) across rank boundaries.
    Atoms are made one by one, so that their IDs do not depend on the rank count."""
    head = """units si
dimension 2
atom_style sphere
atom_modify map array
boundary p p p
newton off
comm_modify vel yes
"""
    styles = """pair_style ice/floe rho_w 1025 rho_i 900 g 9.81 ridging yes
pair_coeff 1 1 1e9 0.3 0.5 2e5 0.3
neighbor 2 bin
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 0.01
compute p all pair ice/floe
thermo_style custom step ke c_p[1] c_p[2]
thermo_modify norm no
thermo 100
"""
    dump = ("write_dump all custom final.dump id x y z vx vy vz radius d_thickness "
            "modify sort id format float %.17g\n")
    if restart:
        return (head + "read_restart floe.restart\nfix th all property/atom d_thickness ghost yes\n"
                + styles + f"run {second}\n" + dump)
    atoms = "".join(f"create_atoms 1 single {5.0 + 99.0 * i + 0.3 * j} {10.0 + 99.0 * j - 0.2 * i} 0\n"
                    for i in range(6) for j in range(4))
    return (head + "region box block 0 594 0 396 -1 1\ncreate_box 1 box\n"
            + "fix th all property/atom d_thickness ghost yes\n" + atoms
            + "set type 1 diameter 100.0\nset type 1 mass 7068583.470577035\n"
            + "set type 1 d_thickness 1.0\n"
            + "variable vx atom 0.2*sin(2*PI*x/594)\nvariable vy atom 0.15*cos(2*PI*y/396+1.0)\n"
            + "velocity all set v_vx v_vy 0\n" + styles
            + f"run {first}\nwrite_restart floe.restart\nrun {second}\n" + dump)
