"""One small deck on the cluster build: input_decks/drop_drift (ice blocks dropped into a current:
ice/buoyancy, ice/drag, gravity, nve/sphere), shortened, on 1, 2 and 4 Open MPI ranks, against
the same deck on the wheel build."""

import shutil

import numpy as np
import pytest

from cluster_util import ROOT, cluster_env, read_last_frame, run_deck, wheel_env

DECK = ROOT / "input_decks" / "drop_drift" / "in.drop_drift"
NSTEPS = 1000  # 10 s: splash-down, the first heave and most of the drift spin-up

if not DECK.exists():
    pytest.skip("input_decks/drop_drift is not on this branch", allow_module_level=True)


def run(tmp_path, name, nprocs, env):
    workdir = tmp_path / name
    workdir.mkdir(parents=True)
    shutil.copy(DECK, workdir / "in.drop_drift")
    text = (f"variable nsteps index {NSTEPS}\nvariable every index {NSTEPS}\n"
            + (workdir / "in.drop_drift").read_text())
    log = run_deck(text, workdir, nprocs, env)
    assert "ERROR" not in log
    dump = workdir / "drop_drift.dump"
    header = next(line for line in dump.read_text().splitlines() if line.startswith("ITEM: ATOMS"))
    columns = header.split()[2:]
    frame = read_last_frame(dump)
    return {name: frame[:, k] for k, name in enumerate(columns)}


@pytest.fixture(scope="module")
def wheel_frame(tmp_path_factory):
    return run(tmp_path_factory.mktemp("deck"), "wheel", 1, wheel_env())


@pytest.mark.parametrize("nprocs", [1, 2, 4])
def test_drop_drift_on_cluster_matches_wheel(tmp_path, wheel_frame, nprocs):
    got = run(tmp_path, "cluster", nprocs, cluster_env())
    assert got.keys() == wheel_frame.keys()
    for name in ("id", "radius"):
        assert np.array_equal(got[name], wheel_frame[name])
    assert wheel_frame["vx"].min() > 0.05  # the current has carried every block along +x
    # The dump holds 12 significant digits (m, m/s of order 1); the runs differ only by round-off
    # (another compiler and engine build, other ranks), so they agree to that precision.
    for name in ("xu", "yu", "zu", "vx", "vy", "vz"):
        assert np.abs(got[name] - wheel_frame[name]).max() < 1e-9, name
