"""The cluster path itself: LAMMPS from source with Open MPI, and the plugin built against its
install through find_package(LAMMPS) with the project's own CMakeLists.txt (docs/install.md)."""

import re
import subprocess

import pytest

from cluster_util import CLUSTER_LMP, CLUSTER_PLUGIN, CLUSTER_PREFIX

# The packages make cluster-lammps builds (scripts/cluster/build-lammps.sh), all of which the
# decks and tests use.
DECK_PACKAGES = ["BPM", "EXTRA-FIX", "GRANULAR", "MOLECULE", "PLUGIN", "RIGID"]


def lmp_help() -> str:
    return subprocess.run([str(CLUSTER_LMP), "-h"], capture_output=True, text=True, check=True).stdout


def test_install_is_an_open_mpi_lammps_with_the_deck_packages():
    text = lmp_help()
    assert re.search(r"MPI v[0-9.]+: Open MPI", text), "the cluster lmp is not linked to Open MPI"
    installed = text.split("Installed packages:")[1].split("List of individual style options")[0].split()
    for package in DECK_PACKAGES:
        assert package in installed, f"{package} missing from {installed}"
    assert (CLUSTER_PREFIX / "include" / "lammps" / "pointers.h").exists()
    assert (CLUSTER_PREFIX / "lib" / "cmake" / "LAMMPS" / "LAMMPSConfig.cmake").exists()


def test_plugin_was_configured_through_find_package():
    """The plugin build used the CMake package of the install (CMAKE_PREFIX_PATH), not LAMMPS_ROOT."""
    cache = (CLUSTER_PLUGIN / "CMakeCache.txt").read_text()
    lammps_dir = re.search(r"^LAMMPS_DIR:PATH=(.*)$", cache, flags=re.M)
    assert lammps_dir and lammps_dir.group(1) == str(CLUSTER_PREFIX / "lib" / "cmake" / "LAMMPS")
    assert re.search(r"^LAMMPS_ROOT:PATH=$", cache, flags=re.M)


def test_plugin_links_the_cluster_lammps_and_open_mpi():
    """ldd: liblammps from the cluster prefix and Open MPI's libmpi.so.40, never the wheel's MPICH
    (libmpi.so.12); a mixed build would pass MPI handles of one ABI to the other."""
    ldd = subprocess.run(["ldd", str(CLUSTER_PLUGIN / "icedemplugin.so")], capture_output=True,
                         text=True, check=True).stdout
    liblammps = re.search(r"liblammps\.so\S* => (\S+)", ldd)
    assert liblammps and liblammps.group(1).startswith(str(CLUSTER_PREFIX)), ldd
    assert "libmpi.so.40" in ldd and "libmpi.so.12" not in ldd, ldd


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_plugin_loads_on_every_rank(run_mpi, nprocs):
    """LAMMPS_PLUGIN_PATH auto-loads the cluster plugin on every rank under Open MPI's mpirun."""
    version = re.search(r"Simulator - (.*)", lmp_help()).group(1).strip()
    deck = "region box block 0 4 0 4 0 4\ncreate_box 1 box\nplugin list\n"
    result = run_mpi(deck, nprocs=nprocs, name="load")
    assert f"LAMMPS ({version}" in result.log
    assert f"Loaded 1 plugins from {CLUSTER_PLUGIN}" in result.log
    assert "fix style plugin ICE/STORE" in result.log
    grid = re.search(r"(\d+) by (\d+) by (\d+) MPI processor grid", result.log)
    assert grid and int(grid[1]) * int(grid[2]) * int(grid[3]) == nprocs
