"""input_decks/drop_drift/in.drop_drift.liggghts: the drop_drift scene in LIGGGHTS's input language.

The same closed forms as the LAMMPS deck (tests/decks/test_drop_drift.py, input_decks/drop_drift/
README.md): each block settles at the cap depth h of rho_w V_cap(h) = rho_i V and is carried up to
the current, never past it. Then the same trajectories as LAMMPS: fix ice/buoyancy and ice/drag call
the same core functions in the same order, fix gravity and fix nve/sphere do the same arithmetic in
both engines, so the dumps agree to their printed precision (%.12g); and 2 ranks, with the blocks
crossing the sub-domain boundary, and a run split by write_restart/read_restart, give the same.
"""

import math

import pytest
from scipy.optimize import brentq

from icedem import deck, drop_drift
from .liggghts_util import DECKS, read_dump, relative_difference, run

DECK = DECKS / "drop_drift" / "in.drop_drift.liggghts"
COLUMNS = ["mass", "radius", "xu", "yu", "zu", "vx", "vy", "vz"]
# %.12g keeps 12 significant digits: a printed value is within 5e-12 relative of the double
PRINTED = 1e-11


def test_full_run_floats_at_the_draft_and_drifts_with_the_current(tmp_path):
    run(DECK, tmp_path)    # the deck's own 300 s
    _, _, _, want, rows = drop_drift.analyse(tmp_path, dict(drop_drift.DEFAULTS))
    assert [round(r["radius"], 6) for r in rows] == [0.5, 1.0, 1.5, 2.0]
    for row, h in zip(rows, want):
        r = row["radius"]
        cap = lambda x: math.pi * x * x * (3 * r - x) / 3 - 917 / 1025 * 4 / 3 * math.pi * r ** 3
        assert h == pytest.approx(brentq(cap, 0, 2 * r, xtol=1e-14), rel=1e-10)
        # input_decks/drop_drift/README.md: the mean draft over the last 60 s is within 1.4e-4 (the
        # ringing heave decays like 1/t under quadratic drag), vx/current >= 0.9997 at 300 s
        assert abs(row["draft_err_late_mean"]) < 2e-4
        assert 0.999 < row["drift_over_current"] and row["drift_max_over_current"] < 1.0


def test_same_trajectories_as_lammps(tmp_path):
    steps = 3000
    run(DECK, tmp_path / "liggghts", {"nsteps": steps})
    deck.run("drop_drift", tmp_path / "lammps", {"nsteps": steps})
    ours = read_dump(tmp_path / "liggghts" / "drop_drift.dump")
    theirs = read_dump(tmp_path / "lammps" / "drop_drift.dump")
    assert sorted(ours) == sorted(theirs) and max(ours) == steps
    diff = relative_difference(ours, theirs, COLUMNS)
    print(f"LIGGGHTS vs LAMMPS, {steps} steps: largest relative difference {diff:.1e}")
    assert diff <= PRINTED


def test_two_ranks_with_blocks_crossing_the_boundary(tmp_path):
    # x0 = -2: the blocks start on rank 0 of the 2 x 1 x 1 grid and drift across x = 0 to rank 1
    one = read_dump(run(DECK, tmp_path / "np1", {"nsteps": 3000, "x0": -2}).workdir / "drop_drift.dump")
    two = read_dump(run(DECK, tmp_path / "np2", {"nsteps": 3000, "x0": -2}, nprocs=2).workdir / "drop_drift.dump")
    assert (two[0]["xu"] < 0).all() and (two[3000]["xu"] > 0).all()
    assert relative_difference(one, two, COLUMNS) <= PRINTED


@pytest.mark.parametrize("nprocs", [1, 2])
def test_restart_continues_the_run(tmp_path, nprocs):
    """500 steps, write_restart, read_restart, 2500 more: the dumps of the uninterrupted run."""
    straight = run(DECK, tmp_path / "straight", {"nsteps": 3000, "x0": -2}, nprocs=nprocs)
    split = tmp_path / "split"
    run(DECK, split, {"nsteps": 500, "x0": -2, "restart": 1}, nprocs=nprocs)
    resumed = run(DECK, split, {"nsteps": 2500, "resume": 1}, nprocs=nprocs)
    assert "Resetting per-atom state of Fix ICE_VELOCITIES" in resumed.log
    a = read_dump(straight.workdir / "drop_drift.dump")
    b = read_dump(split / "drop_drift.dump")
    assert min(b) == 500 and max(b) == 3000
    assert relative_difference(a, b, COLUMNS) <= PRINTED
