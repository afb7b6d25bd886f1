"""The plugin loads into the engine both ways LAMMPS offers (plugin load, LAMMPS_PLUGIN_PATH; docs/install.md), and registers
every style of the README's style table."""

import os

import pytest

from icedem import env

CONTRACT_STYLES = [
    ("bond", "ice/beam"),
    ("pair", "ice/contact"),
    ("pair", "ice/floe"),
    ("fix", "ice/buoyancy"),
    ("fix", "ice/drag"),
    ("fix", "ice/beam/breaks"),
    ("compute", "ice/beam/local"),
    ("compute", "ice/timestep"),
]


@pytest.mark.parametrize("category,name", CONTRACT_STYLES)
def test_plugin_load_command_registers_every_contract_style(lmp, category, name):
    """``plugin load`` (done by icedem.env.lammps) makes each contract style available."""
    assert lmp.has_style(category, name), f"{category} style {name} is not registered"


def test_plugin_path_autoload(run_mpi):
    """LAMMPS_PLUGIN_PATH, set by scripts/lmp-ice, auto-loads icedemplugin.so from the build in
    use (ICEDEM_BUILD, else build/) on every rank, with all the contract styles."""
    result = run_mpi("plugin list\n", nprocs=2)
    build = os.environ.get("ICEDEM_BUILD", str(env.build_dir()))
    assert f"Loaded 1 plugins from {build}" in result.log
    for category, name in CONTRACT_STYLES:
        assert f"{category} style plugin {name}\n" in result.log
