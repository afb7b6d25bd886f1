"""Bad input on the cluster build: every IceDEM style stops with a LAMMPS error naming itself on
1, 2 and 4 Open MPI ranks (error->all on all ranks; never a hang or a crash).

The styles are those of the README's style table; one the plugin does not register fails the
test (a broken build). Each area's own, more detailed
bad-input tests that go through ``run_mpi`` run on the cluster build too (cluster_plugin.py).
"""

import re

import pytest

from cluster_util import cluster_env, run_deck

BASE = """units si
atom_style bpm/sphere
region box block 0 1 0 1 0 1
create_box 1 box bond/types 1 extra/bond/per/atom 4
create_atoms 1 single 0.5 0.5 0.5
"""

# (registered style kind, style name, input that must fail, text the error must contain)
FLOE = "pair_style ice/floe rho_w 1025 rho_i 917 g 9.81\n"
CASES = [
    ("fix", "ICE/STORE", "fix s all ICE/STORE\n", "ICE/STORE"),
    ("fix", "ICE/STORE", "fix s all ICE/STORE -1\n", "ICE/STORE width must be positive"),
    ("fix", "ice/buoyancy", "fix b all ice/buoyancy\n", "ice/buoyancy"),
    ("fix", "ice/buoyancy", "fix b all ice/buoyancy 1025.0 0.0 nokeyword\n", "nokeyword"),
    ("fix", "ice/buoyancy", "fix b all ice/buoyancy -1025.0 0.0\n", "rho_w"),
    ("fix", "ice/drag", "fix d all ice/drag 1025.0\n", "ice/drag"),
    ("fix", "ice/drag", "fix d all ice/drag 1025.0 -1.0 0.0\n", "Cd"),
    ("bond", "ice/beam", "bond_style ice/beam\nbond_coeff 1 9e9\n", "ice/beam"),
    ("bond", "ice/beam", "bond_style ice/beam\nbond_coeff 1 -9e9 0.3 1e6 1e6 0.1\n", "Young's modulus"),
    ("pair", "ice/contact", "pair_style ice/contact\npair_coeff * * 9e9\n", "ice/contact"),
    ("pair", "ice/contact", "pair_style ice/contact\npair_coeff * * 9e9 0.3 0.5 1e6 1.5\n", "zeta"),
    ("pair", "ice/floe", "pair_style ice/floe\n", "ice/floe"),
    ("pair", "ice/floe", FLOE + "pair_coeff * * 9e9\n", "ice/floe"),
    ("pair", "ice/floe", FLOE + "pair_coeff * * 9e9 0.3 0.5 -1e5 0.1\n", "K_Ic"),
]


@pytest.fixture(scope="module")
def registered(tmp_path_factory):
    """The (kind, name) pairs the cluster plugin registers, from 'plugin list'."""
    workdir = tmp_path_factory.mktemp("plugins")
    log = run_deck("plugin list\n", workdir, 1, cluster_env())
    return set(re.findall(r"^\s*\d+: (\w+) style plugin (\S+)", log, flags=re.M))


@pytest.mark.parametrize("nprocs", [1, 2, 4])
@pytest.mark.parametrize("kind,style,bad,message", CASES, ids=[f"{c[1]}-{i}" for i, c in enumerate(CASES)])
def test_bad_input_stops_with_named_error(tmp_path, registered, kind, style, bad, message, nprocs):
    assert (kind, style) in registered, f"{kind} style {style} is not registered by the plugin"
    # timeout: a hung error path (one rank waiting in a collective) would run into it
    log = run_deck(BASE + bad, tmp_path, nprocs, cluster_env(), expect_fail=True, timeout=120)
    errors = [line for line in log.splitlines() if line.startswith("ERROR")]
    assert errors, log[-2000:]
    assert message in errors[0], errors[0]
