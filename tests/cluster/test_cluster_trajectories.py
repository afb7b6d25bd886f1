"""The same deterministic host-style scene (bpm/rotational bonds, bpm/spring contacts) on the
wheel build (MPICH, 1 rank) and on the cluster build
(Open MPI, 1, 2 and 4 ranks) gives the same trajectories to round-off."""

import numpy as np
import pytest

from cluster_util import IMPACT_DECK, cluster_env, read_dump, run_deck, wheel_env, write_impact_data

NSTEPS = 200  # the impactor reaches the plate and rebounds: contacts and bonds both loaded

# Round-off: each run does the same arithmetic in another order (other ranks, other compiler and
# engine build), which differs by ~1e-16 per operation; the stiff contacts of 200 steps amplify
# that to the ~1e-15 (positions, relative to the box) and ~1e-12 (velocities, spins, relative to
# their largest value) measured here. A missing force, stale ghost data or a wrong spin update
# gives differences of order 1 instead.
POSITION_TOL = 1e-11
RATE_TOL = 1e-9
BOX = 12.0


def final_state(tmp_path, name, nprocs, env):
    workdir = tmp_path / name
    workdir.mkdir()
    write_impact_data(workdir / "impact.data")
    log = run_deck(IMPACT_DECK.replace("${nsteps}", str(NSTEPS)), workdir, nprocs, env)
    assert "Loop time" in log
    return read_dump(workdir / "final.dump"), log


@pytest.fixture(scope="module")
def wheel_reference(tmp_path_factory):
    return final_state(tmp_path_factory.mktemp("wheel"), "wheel", 1, wheel_env())


def test_wheel_reference_is_the_wheel_engine(wheel_reference):
    _, log = wheel_reference
    assert "Loaded 1 plugins from" in log
    assert "22 Jul 2025" in log


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_cluster_matches_wheel(tmp_path, wheel_reference, nprocs):
    ref, _ = wheel_reference
    got, log = final_state(tmp_path, "cluster", nprocs, cluster_env())
    assert "22 Jul 2025" not in log  # really the other engine
    assert np.array_equal(got[:, 0], ref[:, 0])
    # the impact happened: the plate (atoms 1-49, initially at rest to +-0.01) was pushed along -y
    assert ref[:49, 5].mean() < -0.02, ref[:49, 5].mean()
    dx = np.abs(got[:, 1:4] - ref[:, 1:4]).max() / BOX
    dv = np.abs(got[:, 4:7] - ref[:, 4:7]).max() / np.abs(ref[:, 4:7]).max()
    dw = np.abs(got[:, 7:10] - ref[:, 7:10]).max() / np.abs(ref[:, 7:10]).max()
    assert dx < POSITION_TOL, dx
    assert dv < RATE_TOL, dv
    assert dw < RATE_TOL, dw
