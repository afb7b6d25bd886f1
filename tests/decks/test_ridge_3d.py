"""input_decks/ridge_3d at its tiny size (icedem.ridge.runs.SIZES["tiny"]): a 4 m ridge, a 14 m
floe of which 8 m are simulated at a time (rows are fed in at the far end), pushed 3.2 m into
the rigid floe, on 1 and 2 ranks; and a run stopped at 1.6 m and resumed from its restart file.
"""

import json
import os

import numpy as np
import pytest
from filelock import FileLock

from icedem import ridge
from icedem.ridge.rubble import floe_penetration, read_tracked

TINY_L = 4.0
A = 0.95


@pytest.fixture(scope="module")
def tiny_runs(tmp_path_factory, worker_id):
    """The serial and two-rank tiny runs, made once per test session: under pytest-xdist every
    worker that runs a test of this module would make them again, so the first makes them in
    the session's shared directory, under a lock, and the others read them."""
    if worker_id == "master":
        root = tmp_path_factory.mktemp("ridge")
    else:
        root = tmp_path_factory.getbasetemp().parent / "ridge_tiny_runs"
    with FileLock(f"{root}.lock"):
        if not (root / "made").exists():
            ridge.run_one(root / "serial", TINY_L, "tiny", nprocs=1)
            ridge.run_one(root / "parallel", TINY_L, "tiny", nprocs=2)
            (root / "made").touch()
    return root, root / "serial", root / "parallel"


def test_the_push_reaches_its_delta_and_ice_ridges(tiny_runs):
    """δ >= 3 m on both rank counts; after first contact the floe is loaded (F > 0) and bonds break."""
    _, serial, parallel = tiny_runs
    for run in (serial, parallel):
        rec = ridge.read_force(run)
        assert rec["delta"][-1] >= 3.0
        assert rec["broken"][-1] > 0
        contact = ridge.first_contact(rec)
        assert 0.1 < contact < 1.0          # the front starts a/4 = 0.24 m from the face
        after = rec["delta"] > contact
        assert rec["F_per_L"][after].mean() > 0.0


def test_no_penetration_of_the_rigid_floe_and_no_crushing_through(tiny_runs):
    """The largest overlap with the rigid floe (an upper bound: the largest over the ice and the
    floe) stays <= 0.1 a at every record, and the ice-ice overlap <= 2 core d_p (ice/contact's
    bound with core 0.05: 0.086 a), on both rank counts."""
    _, serial, parallel = tiny_runs
    d_p = 1 - 2 * np.sqrt(2) * 0.05
    for run in (serial, parallel):
        rec = ridge.read_force(run)
        assert rec["overlap_floe"].max() <= 0.1
        assert rec["overlap_ice"].max() <= 2 * 0.05 * d_p
        assert rec["overlap_side"].max() <= 0.1
        # and from the dumps: no particle of the initial sheet passes the floe's outline by more
        # than 0.1 a plus the bumps between its face particles (a/4 apart: 0.03 a)
        steps, _, pos, _ = read_tracked(run, 5e-5)
        radius = 0.5 * A * (1 - 2 * np.sqrt(2) * 0.05)
        assert len(steps) > 30
        assert floe_penetration(pos, radius, A, 920.0, 1010.0).max() <= (0.1 + 0.03) * A


def test_two_ranks_give_the_same_record(tiny_runs):
    """Before the first break the loading is smooth: 1 and 2 ranks agree to 1e-6 of the largest
    force (measured: 4e-8). Through the first failures, to δ = 0.5 m, the two stay within 1e-4
    of it (measured: 3e-7), with the same broken bonds: they differ by the round-off of a
    different summation order only. That difference then grows through the later failures
    (the failure sequence is chaotic), so beyond it both must ridge, and their statistics can
    only be compared as distributions over realisations."""
    _, serial, parallel = tiny_runs
    r1, r2 = ridge.read_force(serial), ridge.read_force(parallel)
    assert np.array_equal(r1["step"], r2["step"])
    intact = (r1["broken"] == 0) & (r2["broken"] == 0)
    scale = np.abs(r1["F_per_L"]).max()
    assert intact.sum() > 10
    assert np.max(np.abs(r1["F_per_L"][intact] - r2["F_per_L"][intact])) <= 1e-6 * scale
    early = r1["delta"] <= 0.5
    assert r1["broken"][early][-1] > 0
    assert np.max(np.abs(r1["F_per_L"][early] - r2["F_per_L"][early])) <= 1e-4 * scale
    assert np.array_equal(r1["broken"][early], r2["broken"][early])
    for rec in (r1, r2):
        assert rec["broken"][-1] > r1["broken"][early][-1]
        assert rec["F_per_L"][rec["delta"] > 1.0].mean() > 0.0


def test_resumed_run_matches_the_uninterrupted_one(tiny_runs, tmp_path):
    """Stopped at δ = 1.6 m (a restart file) and resumed with one call to run_one: the record
    is the uninterrupted run's exactly up to the restart, and within 1e-9 of the largest force
    for the next 0.3 m (measured: 2e-12; the restarted run sums its forces in another order,
    a round-off difference), with the same broken bonds; the difference then grows through
    the later failures (measured: 1e-10 by 2.2 m, 1.5 % at 3.2 m), as any round-off does in a chaotic
    failure sequence. The resumed record has no gap or repeated step. Between the sittings the
    run is parked and its restart file, dumps and deck copy deleted, as in a fresh checkout of
    the committed run: the second sitting unparks them."""
    _, serial, _ = tiny_runs
    rundir = tmp_path / "resumed"
    ridge.run_one(rundir, TINY_L, "tiny", extra={"delta_stop": 1.6})
    assert ridge.read_force(rundir)["delta"][-1] == pytest.approx(1.6)
    parked = {p.name for p in ridge.runs.park(rundir)}
    assert {"ridge.restart.final.xz", "in.ridge_3d.xz"} <= parked
    for name in parked:
        (rundir / name[:-len(".xz")]).unlink()
    ridge.run_one(rundir, TINY_L, "tiny")
    meta = json.loads((rundir / "run.json").read_text())
    assert [s["resumed_from"] for s in meta["sittings"]] == [None, "ridge.restart.final"]
    full, resumed = ridge.read_force(serial), ridge.read_force(rundir)
    assert np.array_equal(full["step"], resumed["step"])
    scale = np.abs(full["F_per_L"]).max()
    before = full["delta"] <= 1.6 + 1e-9
    assert np.array_equal(full["F_per_L"][before], resumed["F_per_L"][before])
    after = ~before & (full["delta"] <= 1.9)
    assert np.max(np.abs(full["F_per_L"][after] - resumed["F_per_L"][after])) <= 1e-9 * scale
    assert np.array_equal(full["broken"][before | after], resumed["broken"][before | after])


def test_time_limit_ends_a_sitting_at_a_checkpoint_and_the_run_continues(tiny_runs, tmp_path, monkeypatch):
    """A sitting whose wall-time limit has passed before its first checkpoint ends just after
    it (the feed at δ = 1.904 m), is recorded as stopped and not failed; the next call
    continues from that chunk restart file to δ = 3.2 m. The record is the uninterrupted run's
    exactly up to the checkpoint and within 1e-9 of the largest force for the next 0.3 m, with
    the same broken bonds (the round-off of a restart, as above), and no gap or repeated step.
    The tiny scene's restart file is written in milliseconds, so it counts after 1 s here
    (5 s by default), well within its next chunk."""
    monkeypatch.setattr(ridge.runs.CheckpointDeadline, "POLL_S", 0.2)
    monkeypatch.setattr(ridge.runs.CheckpointDeadline, "SETTLE_S", 1.0)
    _, serial, _ = tiny_runs
    rundir = tmp_path / "limited"
    sitting = ridge.run_one(rundir, TINY_L, "tiny", time_limit_min=1e-3)
    meta = json.loads((rundir / "run.json").read_text())
    assert meta["sittings"] == [sitting]
    assert sitting["stopped"] == "time limit" and sitting["time_limit_min"] == 1e-3
    progress = [line for line in (rundir / "log.1.lammps").read_text().splitlines()
                if line.startswith("ridge_3d: progress:")]
    assert len(progress) == 1 and "delta = 1.904 of 3.2 m" in progress[0]
    checkpoint = 1.904
    ridge.run_one(rundir, TINY_L, "tiny")
    meta = json.loads((rundir / "run.json").read_text())
    assert [s["resumed_from"] for s in meta["sittings"]] == [None, "ridge.restart.chunk"]
    assert meta["sittings"][1]["returncode"] == 0 and "stopped" not in meta["sittings"][1]
    full, resumed = ridge.read_force(serial), ridge.read_force(rundir)
    assert np.array_equal(full["step"], resumed["step"])
    before = full["delta"] <= checkpoint + 1e-9
    assert np.array_equal(full["F_per_L"][before], resumed["F_per_L"][before])
    after = ~before & (full["delta"] <= checkpoint + 0.3)
    scale = np.abs(full["F_per_L"]).max()
    assert np.max(np.abs(full["F_per_L"][after] - resumed["F_per_L"][after])) <= 1e-9 * scale
    assert np.array_equal(full["broken"][before | after], resumed["broken"][before | after])


def test_checkpoint_deadline_counts_whole_checkpoints_only(tmp_path):
    """The rule on a clock and a file of known times (a checkpoint counts once unchanged for
    5 s): at one the sitting ends if 1.5 times its chunk would pass the deadline; past the
    deadline it ends at once once it has written one, and never before its first; the file a
    sitting resumed from does not count."""
    now = [0.0]
    ckpt = tmp_path / "ridge.restart.chunk"

    def write(t, size):
        ckpt.write_bytes(b"x" * size)
        os.utime(ckpt, (t, t))

    def deadline(at, path=ckpt):
        return ridge.runs.CheckpointDeadline(path, deadline=at, clock=lambda: now[0])

    write(-50.0, 10)                              # the file this sitting resumed from
    late, early = deadline(100.0), deadline(40.0)
    assert not late() and not early()
    now[0] = 20.0
    write(20.0, 5)                                # being written
    assert not late() and not early()
    now[0] = 22.0
    write(20.0, 10)                               # still growing
    assert not late() and not early()
    now[0] = 26.0                                 # 4 s unchanged: not yet
    assert not late() and not early()
    now[0] = 27.0                                 # 5 s unchanged: a chunk of 20 s
    assert not late()                             # 27 + 30 < 100
    assert early()                                # 27 + 30 > 40
    now[0] = 80.0
    write(80.0, 10)
    assert not late()
    now[0] = 85.0
    assert late()                                 # a chunk of 60 s: 85 + 90 > 100
    none_yet = deadline(10.0, tmp_path / "elsewhere")
    now[0] = 500.0
    assert not none_yet()                         # past it, but no checkpoint of its own yet
    now[0] = 585.0
    passed = deadline(600.0)
    now[0] = 586.0
    write(586.0, 10)
    assert not passed()
    now[0] = 591.0
    assert not passed()                           # a chunk of 1 s: 591 + 1.5 < 600, go on
    now[0] = 601.0
    assert passed()                               # past the deadline with a checkpoint written


def test_rows_are_fed_in_and_bonded(tiny_runs):
    """With 8 of 14 m simulated, rows are fed in every 2a = 1.9 m pushed: after 3.2 m one feed
    (the log says so), each new particle bonded into the sheet."""
    _, serial, _ = tiny_runs
    log = (serial / "log.1.lammps").read_text()
    added = [int(line.split()[1]) for line in log.splitlines() if line.startswith("Added") and "bonds" in line]
    assert len(added) == 2                  # the build, then one feed
    assert added[1] >= 2 * 5                # 10 new particles (2 per row, 5 rows), >= 1 bond each


def test_energy_budget_closes_by_mechanism(tiny_runs):
    """W_push + E_fed = dE_kin + dE_elastic + dE_pot + D_total at every record, on 1 and 2 ranks,
    within 1e-3 of the energy put in (the two-floe deck's whole-push tolerance; measured 3.5e-5,
    the rectangle rule of the push's work and the sliding contacts re-set at each chunk's
    setup). The feed brings in what fed rows carry (kinetic energy of the push speed, floating
    at rest), every mechanism dissipates, and the ridge gains potential energy."""
    _, serial, parallel = tiny_runs
    budgets = []
    for run in (serial, parallel):
        budget = ridge.energy_budget(ridge.read_energy(run), TINY_L)
        assert budget["sittings"] == 1 and budget["delta_reached"] == pytest.approx(3.2)
        assert budget["max_residual_over_input"] <= 1e-3
        terms = budget["per_metre_J_per_m"]
        for name in ("D_contact_damping", "D_contact_tangential", "D_crushing", "D_bond_damping",
                     "D_broken_bonds", "D_drag", "dE_pot"):
            assert terms[name] > 0.0, name
        budgets.append(terms)
    # one feed of 10 particles (5 rows across the ridge, 2 deep), floating at rest relative to
    # the sheet: their kinetic energy at v = 0.16 m/s, 10 m v^2/2 per 4 m of ridge, m = rho_i h a
    # L_y/rows as the deck spreads the rows between the side ice (23.1 J/m; measured 23.5, the
    # new bonds and contacts settling)
    dy, y0 = 0.5 * np.sqrt(3) * A, (0.5 + 0.05) * A + 0.01 * A
    rows = round((TINY_L - 2 * y0) / dy) + 1
    mass = 920.0 * A * A * ((rows - 1) * dy + 2 * y0) / rows
    assert budgets[0]["E_fed"] == pytest.approx(10 * 0.5 * mass * 0.16 ** 2 / TINY_L, rel=0.05)
    # the push's work agrees between rank counts as the records do: to round-off through the
    # first failures, then apart by the chaos of the later ones (measured: 5e-5 at 1.5 m, 21 %
    # at 3.2 m, where the mean F/L differs by 27 %)
    (d1, w1), (d2, w2) = (ridge.records.chained(ridge.read_energy(run), "W_push") for run in (serial, parallel))
    assert np.array_equal(d1, d2)
    early = d1 <= 1.5
    assert np.max(np.abs(w1[early] - w2[early])) <= 1e-3 * w1[early][-1]


def test_resumed_energy_budget_chains_over_sittings(tmp_path_factory, tiny_runs):
    """A run stopped at δ = 1.6 m and resumed: each sitting's budget closes, and the push's work
    chained over the two sittings is the uninterrupted run's to 1e-9 up to δ = 1.9 m (the
    records agree to round-off there)."""
    _, serial, _ = tiny_runs
    rundir = tmp_path_factory.mktemp("resumed_energy") / "run"
    ridge.run_one(rundir, TINY_L, "tiny", extra={"delta_stop": 1.6})
    ridge.run_one(rundir, TINY_L, "tiny", extra={"delta_stop": 1.9})
    sittings = ridge.read_energy(rundir)
    assert len(sittings) == 2
    assert ridge.energy_budget(sittings, TINY_L)["max_residual_over_input"] <= 1e-3
    delta, work = ridge.records.chained(sittings, "W_push")
    full_delta, full_work = ridge.records.chained(ridge.read_energy(serial), "W_push")
    upto = full_delta <= 1.9 + 1e-9
    assert np.array_equal(delta, full_delta[upto])
    assert np.max(np.abs(work - full_work[upto])) <= 1e-9 * full_work[upto][-1]


def test_study_stops_at_the_time_limit_and_says_so(tmp_path, monkeypatch):
    """The study command's control flow, with the runs replaced by stand-ins that record
    their calls: with --time-limit, a run that the limit ended stops the command (exit status
    3) before the next realisation starts, each run getting the minutes left; without it,
    every realisation runs and the command exits 0."""
    from icedem.ridge import __main__ as cli

    calls = []

    def stand_in(rundir, length, size, r, nprocs, *, params, extra, nice, time_limit_min):
        calls.append((r, time_limit_min))
        return {"delta_reached": 1.0, **({"stopped": "time limit"} if time_limit_min else {})}

    monkeypatch.setattr(cli.runs, "run_one", stand_in)
    args = ["study", "--size", "tiny", "--lengths", "4", "--realisations", "2", "--out"]
    assert cli.main(args + [str(tmp_path / "limited"), "--time-limit", "30"]) == cli.TIME_LIMIT_STATUS
    assert len(calls) == 1 and calls[0][0] == 1 and 29.9 < calls[0][1] <= 30.0
    calls.clear()
    assert cli.main(args + [str(tmp_path / "unlimited")]) == 0
    assert calls == [(1, 0.0), (2, 0.0)]
    with pytest.raises(SystemExit):
        cli.main(args + [str(tmp_path / "bad"), "--time-limit", "-1"])
