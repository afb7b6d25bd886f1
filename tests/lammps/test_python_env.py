"""The venv as users meet it: 'import lammps' in a fresh interpreter, env.lammps() showing its
output, and mpi4py (for the venv's MPICH, the wheel's MPI) running two LAMMPS instances side by
side on split communicators (icedem.ensemble)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from icedem import env
from icedem.drop_drift import floating_draft

PYTHON_ICE = env.ROOT / "scripts" / "python-ice"


def _fresh_env():
    """The environment of a plain shell: no library path, no plugin path, no PYTHONPATH."""
    return {k: v for k, v in os.environ.items()
            if k not in ("LD_LIBRARY_PATH", "LAMMPS_PLUGIN_PATH", "PYTHONPATH")}


def test_import_lammps_first_in_a_fresh_interpreter():
    code = ("import lammps; lmp = lammps.lammps(cmdargs=['-log', 'none', '-screen', 'none']); "
            "print(lmp.version()); lmp.close()")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=_fresh_env(), timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert int(proc.stdout.split()[-1]) >= 20230802


def test_env_lammps_shows_its_output_unless_quiet():
    code = ("from icedem import env\n"
            "lmp = env.lammps(quiet={quiet})\n"
            "lmp.commands_string('units si\\nregion b block 0 1 0 1 0 1\\ncreate_box 1 b\\n"
            "mass 1 1.0\\nrun 0')\n")
    shown = subprocess.run([sys.executable, "-c", code.format(quiet=False)], capture_output=True,
                           text=True, timeout=60)
    quiet = subprocess.run([sys.executable, "-c", code.format(quiet=True)], capture_output=True,
                           text=True, timeout=60)
    assert shown.returncode == 0 and quiet.returncode == 0, shown.stderr + quiet.stderr
    assert "Step" in shown.stdout and "Loop time" in shown.stdout
    assert "Step" not in quiet.stdout


def test_mpi4py_uses_the_mpi_of_the_lammps_wheel():
    out = subprocess.run([sys.executable, "-c",
                          "from mpi4py import MPI; print(MPI.Get_library_version())"],
                         capture_output=True, text=True, check=True).stdout
    assert "MPICH" in out


def test_two_members_on_split_communicators():
    proc = subprocess.run([str(PYTHON_ICE), "-np", "2", "-m", "icedem.ensemble"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    rows = [line.split() for line in proc.stdout.splitlines()[1:] if line.strip()]
    assert [int(r[0]) for r in rows] == [0, 1] and all(int(r[1]) == 1 for r in rows)
    for _, _, rho, depth, _, _ in rows:
        # each member floats at its own draft: the mean over a ringing heave is within 0.5 %
        # (measured 5e-4 and 1.2e-3), while the two drafts differ by 13 %
        assert float(depth) == pytest.approx(floating_draft(1.0, float(rho), 1025.0), rel=5e-3)
    assert float(rows[1][3]) > 1.1 * float(rows[0][3])


def test_icedem_is_installed_in_the_venv(tmp_path):
    """'make venv' installs the package (pip install -e .): importable from anywhere, without
    PYTHONPATH, and its drivers are console scripts."""
    proc = subprocess.run([sys.executable, "-c", "import icedem.deck as d; print(d.LMP_ICE)"],
                          capture_output=True, text=True, env=_fresh_env(), cwd=tmp_path, timeout=60)
    assert proc.returncode == 0, proc.stderr
    lmp_ice = Path(proc.stdout.strip())     # the checkout make venv was last run in
    assert lmp_ice.name == "lmp-ice" and lmp_ice.is_file()
    script = os.path.join(os.path.dirname(sys.executable), "icedem-lattice")
    out = subprocess.run([script, "--help"], capture_output=True, text=True, env=_fresh_env(),
                         cwd=tmp_path, timeout=60)
    assert out.returncode == 0 and "--sigma-t" in out.stdout
