"""Python drivers on the cluster build: the build's own ``lammps`` module and mpi4py compiled
against the same Open MPI, in the venv that ``make cluster-lammps`` makes beside the install
(scripts/cluster/build-python.sh), and a real driver on it under Open MPI's mpirun:
scripts/cluster/drop_drift_mpi.py runs input_decks/drop_drift through
``icedem.env.lammps(comm=...)``, on 2 ranks and split into two instances side by side, and the
same driver on the wheel (serial, MPICH) gives the reference."""

import json
import os
import re
import subprocess
import time

import numpy as np
import pytest

from cluster_util import (CLUSTER_LMP, CLUSTER_PLUGIN, CLUSTER_PREFIX, CLUSTER_PYTHON, PYTHON_ICE,
                          ROOT, cluster_python_env, wheel_env)

DRIVER = ROOT / "scripts" / "cluster" / "drop_drift_mpi.py"
CHECK = ROOT / "scripts" / "cluster" / "python_mpi_check.py"
STEPS = 1500  # 15 s: splash-down, the first heave and most of the drift spin-up
# Two parameter sets: the deck's defaults, and a faster current with lighter ice and less drag.
A = ("current=0.3",)
B = ("current=0.6", "rho_i=880", "cd=0.8")
STATE = ("x", "v", "omega", "radius")


def cluster_version() -> int:
    """The cluster lmp's LAMMPS version as the module reports it (e.g. 20250204)."""
    text = subprocess.run([str(CLUSTER_LMP), "-h"], capture_output=True, text=True, check=True).stdout
    date = re.search(r"Simulator - (\d+ \w+ \d{4})", text).group(1)
    return int(time.strftime("%Y%m%d", time.strptime(date, "%d %b %Y")))


def run(cmd, env, cwd, timeout=300):
    proc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)
    assert proc.returncode == 0, f"{cmd} failed ({proc.returncode}):\n{proc.stdout}\n{proc.stderr}"
    return proc


def run_driver(workdir, env, nprocs, *instances):
    """The driver through scripts/python-ice on nprocs ranks; the result of each instance."""
    cmd = [PYTHON_ICE] + (["-np", nprocs] if nprocs > 1 else [])
    cmd += [DRIVER, "--steps", STEPS, "--every", 100, "--out", workdir]
    for words in instances:
        cmd += ["--instance", *words]
    run(cmd, env, ROOT)
    return [json.loads((workdir / f"instance-{k}" / "result.json").read_text())
            for k in range(len(instances))]


def max_differences(got, want):
    """Largest difference of each state array, relative to that array's largest magnitude."""
    out = {}
    for name in STATE:
        a, b = np.array(got["state"][name]), np.array(want["state"][name])
        assert a.shape == b.shape == (4, 3 if name != "radius" else 1)
        scale = np.abs(b).max()
        out[name] = np.abs(a - b).max() / scale if scale > 0 else np.abs(a).max()
    return out


def assert_round_off(got, want):
    """The same run to round-off: another engine build (4Feb2025 with Open MPI against 22Jul2025
    with MPICH), other ranks; every state array within 1e-12 of its largest value."""
    assert got["params"] == want["params"]
    assert got["steps"] == want["steps"] == STEPS
    diffs = max_differences(got, want)
    assert all(d <= 1e-12 for d in diffs.values()), diffs
    for g, w in zip(got["blocks"], want["blocks"]):
        assert g["radius"] == w["radius"]
        assert g["draft_final"] == pytest.approx(w["draft_final"], rel=1e-10)
        assert g["drift_final"] == pytest.approx(w["drift_final"], rel=1e-10)


def assert_physical(result):
    """drop_drift's own checks, loosely (15 s is not yet steady): every block has splashed down
    to near its analytic draft and is being carried along +x, slower than the current."""
    for block in result["blocks"]:
        assert abs(block["draft_err_final"]) < 0.5, block
        assert 0.05 < block["drift_over_current"] < 1.0, block


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """The driver on the wheel (its python and mpi4py on the mpich wheel, serial): A and B."""
    base = tmp_path_factory.mktemp("wheel")
    results = {}
    for name, words in (("A", A), ("B", B)):
        results[name], = run_driver(base / name, wheel_env(), 1, words)
        assert results[name]["mpi_library"].startswith("MPICH")
        assert results[name]["lammps_ranks"] == 1
        assert results[name]["lammps_version"] != cluster_version()
    return results


def test_cluster_venv_is_its_own():
    """The venv is not the wheel's; its mpi4py is the pinned release built here (not a PyPI
    wheel) and links the system's Open MPI; its lammps module is the cluster build's version."""
    venv = CLUSTER_PYTHON.parent.parent
    assert venv != ROOT / ".venv" and (venv / ".icedem-cluster-python").exists()
    probe = ("import json, mpi4py, mpi4py.MPI, importlib.metadata as md; "
             "print(json.dumps({'wheel': md.distribution('mpi4py').read_text('WHEEL'), "
             "'ext': mpi4py.MPI.__file__, 'lammps': md.version('lammps'), "
             "'mpi4py': mpi4py.__version__}))")
    out = json.loads(run([CLUSTER_PYTHON, "-c", probe], cluster_python_env(), ROOT).stdout)
    # a wheel built on this machine is tagged linux_x86_64, the PyPI wheels manylinux
    tag = re.search(r"^Tag: (\S+)$", out["wheel"], flags=re.M).group(1)
    assert tag.endswith("-linux_x86_64"), out["wheel"]
    pinned = re.search(r"^mpi4py==(\S+)$", (ROOT / "requirements.txt").read_text(), flags=re.M)[1]
    assert out["mpi4py"] == pinned
    ldd = subprocess.run(["ldd", out["ext"]], capture_output=True, text=True, check=True).stdout
    libmpi = re.search(r"libmpi\.so\S* => (\S+)", ldd)
    assert libmpi and "libmpi.so.40" in ldd and not libmpi.group(1).startswith(str(venv)), ldd
    version = time.strptime(out["lammps"], "%Y.%m.%d")
    assert int(time.strftime("%Y%m%d", version)) == cluster_version()


@pytest.mark.parametrize("nprocs", [1, 2])
def test_lammps_module_and_mpi4py_use_the_same_open_mpi(tmp_path, nprocs):
    """``import lammps, mpi4py`` in the cluster venv: both name Open MPI, the process maps one
    libmpi (Open MPI's libmpi.so.40, never the wheel's MPICH libmpi.so.12) and one liblammps
    (the cluster install's, the one the plugin links), and LAMMPS runs on mpi4py's ranks."""
    cmd = [PYTHON_ICE] + (["-np", nprocs] if nprocs > 1 else []) + [CHECK]
    report = json.loads(run(cmd, cluster_python_env(), tmp_path).stdout)
    venv = CLUSTER_PYTHON.parent.parent
    assert report["python"] == str(CLUSTER_PYTHON)
    assert report["lammps_file"].startswith(str(venv)) and report["mpi4py_file"].startswith(str(venv))
    assert report["lammps_version"] == cluster_version()
    assert report["lammps_has_mpi4py"]
    assert report["world_ranks"] == report["lammps_ranks"] == nprocs
    assert report["mpi4py_mpi_library"].startswith("Open MPI v"), report
    assert report["lammps_mpi_library"].startswith("Open MPI v"), report
    assert (report["lammps_mpi_library"].split(",")[0]
            == report["mpi4py_mpi_library"].split(",")[0]), report
    assert report["mapped_liblammps"] == [os.path.realpath(CLUSTER_PREFIX / "lib" / "liblammps.so")]
    libmpi, = report["mapped_libmpi"]
    assert os.path.basename(libmpi).startswith("libmpi.so.40"), report
    plugin_ldd = subprocess.run(["ldd", str(CLUSTER_PLUGIN / "icedemplugin.so")], capture_output=True,
                                text=True, check=True).stdout
    plugin_mpi = os.path.realpath(re.search(r"libmpi\.so\S* => (\S+)", plugin_ldd).group(1))
    assert report["mpi4py_links"] == report["liblammps_links"] == plugin_mpi == libmpi, report


def test_driver_on_two_ranks_matches_the_wheel(tmp_path, wheel):
    """drop_drift through icedem.env.lammps(comm=MPI.COMM_WORLD) on 2 Open MPI ranks with the
    cluster build's module: the wheel's serial result, to round-off."""
    got, = run_driver(tmp_path / "run", cluster_python_env(), 2, A)
    assert got["lammps_ranks"] == got["world_ranks"] == 2
    assert got["mpi_library"].startswith("Open MPI v")
    assert got["lammps_version"] == cluster_version()
    assert_round_off(got, wheel["A"])
    assert_physical(got)
    log = (tmp_path / "run" / "instance-0" / "log.lammps").read_text()
    assert re.search(r"2 by 1 by 1 MPI processor grid", log)
    assert f"Loaded 1 plugins from {CLUSTER_PLUGIN}" in log


@pytest.mark.parametrize("nprocs", [2, 4])
def test_split_communicator_runs_two_independent_instances(tmp_path, wheel, nprocs):
    """COMM_WORLD split in two: instance 0 runs A and instance 1 runs B at the same time, each on
    half the ranks. Each gives the wheel's result for its own parameters; the two differ."""
    first, second = run_driver(tmp_path / "split", cluster_python_env(), nprocs, A, B)
    for k, (result, want) in enumerate(((first, wheel["A"]), (second, wheel["B"]))):
        assert result["instance"] == k
        assert result["world_ranks"] == nprocs and result["lammps_ranks"] == nprocs // 2
        assert_round_off(result, want)
        assert_physical(result)
        log = (tmp_path / "split" / f"instance-{k}" / "log.lammps").read_text()
        assert f"{nprocs // 2} by 1 by 1 MPI processor grid" in log
    assert first["params"]["current"] == 0.3 and second["params"]["current"] == 0.6
    # independent: B's faster current carries every block faster, its lighter ice floats higher
    for a, b in zip(first["blocks"], second["blocks"]):
        assert b["drift_final"] > a["drift_final"] + 0.05
        assert b["draft_analytic"] < a["draft_analytic"]


def ensemble_table(stdout):
    """The member rows of icedem.ensemble's table: (member, ranks, rho_i, draft, analytic, err)."""
    rows = [line.split() for line in stdout.splitlines() if re.match(r"\s*\d+\s+\d+\s", line)]
    return [(int(r[0]), int(r[1])) + tuple(float(v) for v in r[2:]) for r in rows]


def test_package_ensemble_driver_on_the_cluster_module(tmp_path):
    """The package's own split-communicator driver (python -m icedem.ensemble: one floating
    sphere of its own density per member) on 2 Open MPI ranks prints the table the wheel prints
    on 2 MPICH ranks, and each member floats at its own analytic draft."""
    cmd = [PYTHON_ICE, "-np", 2, "-m", "icedem.ensemble", "--steps", 2000]
    got = ensemble_table(run(cmd, cluster_python_env(), tmp_path).stdout)
    want = ensemble_table(run(cmd, wheel_env(), tmp_path).stdout)
    assert [row[:2] for row in got] == [(0, 1), (1, 1)]
    assert got == want
    assert got[0][2] != got[1][2] and got[0][3] != got[1][3]
    for member in got:
        assert abs(member[3] / member[4] - 1) < 5e-3, member
