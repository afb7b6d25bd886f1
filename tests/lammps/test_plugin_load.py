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
    ("fix", "ice/guard"),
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


@pytest.mark.parametrize("command", [
    "fix b all ice/buoyancy -1 0",
    "pair_style ice/contact rolling -1",
    "fix d all ice/drag 1000 1e400 0",
])
def test_error_names_the_source_file_relative_to_the_source_tree(lmp, command):
    """LAMMPS's own errors end in '(src/file.cpp:line)'; IceDEM's end in '(src_ice/...:line)', not
    in the absolute path of the machine the plugin was built on."""
    from conftest import lammps_error
    lmp.commands_string("units si\natom_style sphere\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n")
    message = lammps_error(lmp, command)
    assert "(src_ice/lammps/" in message, message
    assert str(env.ROOT) not in message, message
