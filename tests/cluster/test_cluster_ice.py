"""IceDEM scenes on the cluster build. First, a block falls at 10 m/s onto a floating plate of spheres
bonded by breakable ice/beam bonds, with ice/contact, ice/buoyancy and ice/drag.
The same trajectories and the same broken bonds come out on the wheel (MPICH, 1 rank) and on the
cluster build (Open MPI, 1, 2, 4 ranks), and a restart written on 2 ranks and read on 1 or 4
continues the run as if it had never stopped. Then the same for ice/floe: 24 floes
on a converging field, failing and ridging (radius and thickness change) across rank boundaries."""

import re
import shutil

import numpy as np
import pytest

from cluster_util import (ICE_DECK, ICE_RESTART_DECK, cluster_env, floe_deck, read_dump, run_deck,
                          wheel_env, write_ice_data)

FIRST, SECOND = 300, 100  # the block reaches the plate at about step 250; bonds break from 300 on
BONDS0 = 120               # 60 nearest-neighbour bonds of the 6x6 plate, counted at both atoms
# Round-off only, as in test_cluster_trajectories.py (measured here: identical to the last bit
# between the builds, and within 1e-18 rad/s in the spins on 2 and 4 ranks); a lost contact
# history, a bond broken on one owner only or a missing restart state differs by order 1.
POSITION_TOL = 1e-11
RATE_TOL = 1e-9
BOX = 12.0


def deck(text):
    return text.replace("${first}", str(FIRST)).replace("${second}", str(SECOND))


def bonds_left(log):
    """c_bonds of the last thermo line."""
    rows = re.findall(r"^\s+(\d+)\s+(\S+)\s+(\S+)\s*$", log, flags=re.M)
    return float(rows[-1][2])


def run(workdir, nprocs, env, restart_from=None):
    workdir.mkdir(parents=True)
    write_ice_data(workdir / "ice.data")
    if restart_from is None:
        log = run_deck(deck(ICE_DECK), workdir, nprocs, env)
    else:
        shutil.copy(restart_from / "ice.restart", workdir / "ice.restart")
        log = run_deck(deck(ICE_RESTART_DECK), workdir, nprocs, env)
    return read_dump(workdir / "final.dump"), bonds_left(log)


def assert_same(got, ref):
    assert np.array_equal(got[:, 0], ref[:, 0])
    dx = np.abs(got[:, 1:4] - ref[:, 1:4]).max() / BOX
    dv = np.abs(got[:, 4:7] - ref[:, 4:7]).max() / np.abs(ref[:, 4:7]).max()
    dw = np.abs(got[:, 7:10] - ref[:, 7:10]).max() / np.abs(ref[:, 7:10]).max()
    assert dx < POSITION_TOL and dv < RATE_TOL and dw < RATE_TOL, (dx, dv, dw)


@pytest.fixture(scope="module")
def wheel_ice(tmp_path_factory):
    return run(tmp_path_factory.mktemp("ice") / "wheel", 1, wheel_env())


@pytest.fixture(scope="module")
def cluster_restart_dir(tmp_path_factory):
    workdir = tmp_path_factory.mktemp("ice") / "cluster-np2"
    run(workdir, 2, cluster_env())
    return workdir


def test_the_impact_breaks_bonds(wheel_ice):
    _, bonds = wheel_ice
    assert 0 < bonds < BONDS0


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_cluster_matches_wheel(tmp_path, wheel_ice, nprocs):
    ref, ref_bonds = wheel_ice
    got, bonds = run(tmp_path / "cluster", nprocs, cluster_env())
    assert bonds == ref_bonds
    assert_same(got, ref)


@pytest.mark.parametrize("nprocs", [1, 4])
def test_restart_from_two_ranks_continues_the_run(tmp_path, wheel_ice, cluster_restart_dir, nprocs):
    """The reference is the same split (run 300, write_restart, run 100): a run boundary itself
    recomputes the velocity-dependent forces from full-step velocities, so only the same split can
    be compared to the last bit."""
    ref, ref_bonds = wheel_ice
    got, bonds = run(tmp_path / "restart", nprocs, cluster_env(), restart_from=cluster_restart_dir)
    assert bonds == ref_bonds
    assert_same(got, ref)


# --- ice/floe: 24 discs on a converging field, failing and ridging across rank boundaries -------

FLOE_FIRST, FLOE_SECOND = 600, 400
FLOE_BOX = 594.0


def run_floe(workdir, nprocs, env, restart_from=None):
    workdir.mkdir(parents=True)
    if restart_from is not None:
        shutil.copy(restart_from / "floe.restart", workdir / "floe.restart")
    run_deck(floe_deck(FLOE_FIRST, FLOE_SECOND, restart=restart_from is not None), workdir, nprocs, env)
    return read_dump(workdir / "final.dump")  # id x y z vx vy vz radius d_thickness


def assert_same_floes(got, ref):
    assert np.array_equal(got[:, 0], ref[:, 0])
    dx = np.abs(got[:, 1:3] - ref[:, 1:3]).max() / FLOE_BOX
    dv = np.abs(got[:, 4:6] - ref[:, 4:6]).max() / np.abs(ref[:, 4:6]).max()
    dshape = np.abs(got[:, 7:9] - ref[:, 7:9]).max() / 50.0  # radius and thickness, m
    assert dx < POSITION_TOL and dv < RATE_TOL and dshape < POSITION_TOL, (dx, dv, dshape)


@pytest.fixture(scope="module")
def wheel_floes(tmp_path_factory):
    return run_floe(tmp_path_factory.mktemp("floe") / "wheel", 1, wheel_env())


@pytest.fixture(scope="module")
def floe_restart_dir(tmp_path_factory):
    workdir = tmp_path_factory.mktemp("floe") / "cluster-np2"
    run_floe(workdir, 2, cluster_env())
    return workdir


def test_the_floes_fail_and_ridge(wheel_floes):
    assert len(wheel_floes) == 24
    assert wheel_floes[:, 8].max() > 1.001  # a ridging floe thickened
    assert wheel_floes[:, 7].min() < 49.99  # ... and shrank, conserving its volume


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_floes_cluster_match_wheel(tmp_path, wheel_floes, nprocs):
    assert_same_floes(run_floe(tmp_path / "cluster", nprocs, cluster_env()), wheel_floes)


@pytest.mark.parametrize("nprocs", [1, 4])
def test_floes_restart_from_two_ranks(tmp_path, wheel_floes, floe_restart_dir, nprocs):
    got = run_floe(tmp_path / "restart", nprocs, cluster_env(), restart_from=floe_restart_dir)
    assert_same_floes(got, wheel_floes)
