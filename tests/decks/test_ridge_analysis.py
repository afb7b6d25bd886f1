"""icedem.ridge's analysis on constructed data with known answers: force records across resumed
sittings, rest and reactivation (with a periodic wrap), the geometry and potential energy of a
synthetic pile, and the committed study numbers recomputed from the committed records."""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import quad

from icedem import env
from icedem.ridge import records, rubble

RESULTS = env.ROOT / "input_decks" / "ridge_3d" / "results"


def test_force_statistics_closed_form():
    delta = np.linspace(0.0, 60.0, 61)
    force = np.where(delta >= 30.0, 2.0 + (-1.0) ** np.arange(61), 0.0)    # 1, 3, 1, 3 ... over 30-60 m
    mean, std = records.force_statistics(delta, force, (30.0, 60.0))
    assert mean == pytest.approx((16 * 3 + 15 * 1) / 31)
    assert std == pytest.approx(force[30:].std(ddof=1))
    with pytest.raises(ValueError):
        records.force_statistics(delta, force, (70.0, 80.0))


def test_segments_of_a_run_part_way_through_the_window_and_their_ratio_between_lengths():
    """F/L = δ sampled every 0.01 m to δ = 47 m: the 30-40 m segment is complete (mean 35, the
    std of 1001 evenly spaced values, 0.01·sqrt(1001·1002/12)), 40-50 m is not and is left out.
    Per L the segment's mean std over the runs through it, and the shortest over the longest L."""
    from icedem.ridge import study

    delta = np.round(np.arange(0.0, 47.0 + 1e-9, 0.01), 10)
    segs = study.segment_statistics({"delta": delta, "F_per_L": delta.copy()}, (30.0, 60.0))
    assert [s["window"] for s in segs] == [[30.0, 40.0]]
    assert segs[0]["mean_F_per_L"] == pytest.approx(35.0, rel=1e-12)
    assert segs[0]["std_F_per_L"] == pytest.approx(0.01 * math.sqrt(1001 * 1002 / 12), rel=1e-9)

    def entry(length, stds):
        return {"L": length, "mean_F_per_L": None,
                "by_segment": [{"window": [30.0 + 10 * k, 40.0 + 10 * k], "mean_F_per_L": 5.0, "std_F_per_L": s}
                               for k, s in enumerate(stds)]}

    per_l = study.per_length([entry(10.0, [2.0, 3.0]), entry(10.0, [4.0]), entry(30.0, [1.5, 1.0])])
    ten = next(r for r in per_l if r["L"] == 10.0)
    assert [(s["runs"], s["std_F_per_L"]) for s in ten["by_segment"]] == [(2, 3.0), (1, 3.0)]
    ratios = study.segment_std_ratios(per_l)
    assert [(r["window"], r["runs"], r["ratio"]) for r in ratios] == [([30.0, 40.0], [2, 1], 2.0),
                                                                      ([40.0, 50.0], [1, 1], 3.0)]


def test_smoothed_std_keeps_slow_fluctuation_and_drops_fast():
    """Records every 0.016 m: a sawtooth alternating every record (std 1) averages out over
    0.2 m (13 records: what is left is the odd record's 1/13); a sine of 5 m period keeps its
    std (1/sqrt 2) to within the running mean's attenuation sinc(0.2/5) = 0.997."""
    delta = np.arange(0.0, 30.0, 0.016)
    fast = (-1.0) ** np.arange(len(delta))
    slow = np.sin(2 * np.pi * delta / 5.0)
    window = (5.0, 25.0)
    assert records.force_statistics(delta, fast, window)[1] == pytest.approx(1.0, rel=1e-3)
    assert records.smoothed_std(delta, fast, window) < 1.0 / 12
    s = records.smoothed_std(delta, slow, window)
    assert s == pytest.approx(records.force_statistics(delta, slow, window)[1] * np.sinc(0.2 / 5.0), rel=5e-3)
    with pytest.raises(ValueError):
        records.smoothed_std(delta, slow, (40.0, 50.0))


def write_run(root, name, delta, force, broken, zmin, length=10.0):
    """A run directory with only its force record (and a run.json of its ridge length) for the
    analysis."""
    d = Path(root) / name
    d.mkdir(parents=True)
    rows = [f"{k} {x} {f} 0 {b} 0 0 0 0 {z}" for k, (x, f, b, z) in enumerate(zip(delta, force, broken, zmin))]
    (d / "ridge_force.txt").write_text("\n".join(["# " + " ".join(records.COLUMNS)] + rows) + "\n")
    (d / "run.json").write_text(json.dumps({"L": length}))


def test_first_loading_counts_only_up_to_the_given_push(tmp_path):
    """A record loaded from delta = 1 m at 100 N/m, with a 300 N/m peak at 1.5 m and a 900 N/m
    one at 15 m, F = 2 Fz over the first 2 m of contact and F = Fz after: the first loading's
    inclination is 2, its peak 3 times the mean from 3 to 10 m, and the largest floe overlap up
    to 10 m that of the first 10 m (0.05 a, not the 0.2 a beyond)."""
    from icedem.ridge import study

    delta = np.arange(0.0, 20.001, 0.01)
    force = np.where(delta >= 1.0, 100.0, 0.0)
    force[np.isclose(delta, 1.5)] = 300.0
    force[np.isclose(delta, 15.0)] = 900.0
    vertical = np.where(delta <= 3.0 + 1e-9, 0.5, 1.0) * force
    overlap = np.where(delta <= 10.0 + 1e-9, 0.05, 0.2)
    d = tmp_path / "L10_r1"
    d.mkdir()
    rows = [f"{k} {x} {f} {fz} 0 0 0.01 {o} 0 -1" for k, (x, f, fz, o) in enumerate(zip(delta, force, vertical, overlap))]
    (d / "ridge_force.txt").write_text("\n".join(["# " + " ".join(records.COLUMNS)] + rows) + "\n")
    first = study.first_loading_statistics(d, 10.0)
    assert first["F_over_Fz"] == pytest.approx(2.0, rel=1e-12)
    assert first["first_peak_over_later_mean"] == pytest.approx(3.0, rel=1e-12)
    assert first["max_overlap_floe_a"] == pytest.approx(0.05, rel=1e-12)
    assert study.first_loading_statistics(d, 20.0)["max_overlap_floe_a"] == pytest.approx(0.2, rel=1e-12)


def test_timestep_check_compares_realisations_at_dt_and_dt_over_2(tmp_path):
    """Two realisations at each dt, with known means: the table gives each dt's mean over
    realisations, their spread, and the change against it; a run short of the window is refused."""
    from icedem.ridge import study

    delta = np.arange(0.0, 10.01, 0.01)
    for root, level in (("coarse", 0.0), ("fine", 1.0)):
        for r, shift in ((1, -1.0), (2, 1.0)):
            force = 100.0 + level + shift + np.sin(40 * delta)
            write_run(tmp_path / root, f"L10_r{r}", delta, force, np.minimum(delta * 10, 50 + r), np.full_like(delta, -1.0 - r - level * 0.1))
    table = study.timestep_check(tmp_path / "coarse", tmp_path / "fine", (2.0, 10.0))
    mean = table["statistics"]["mean_F_per_L"]
    assert table["runs"] == ["L10_r1", "L10_r2"]
    assert mean["dt"]["mean"] == pytest.approx(100.0, abs=0.02)
    assert mean["dt/2"]["mean"] == pytest.approx(101.0, abs=0.02)
    assert mean["dt"]["spread"] == pytest.approx(math.sqrt(2.0), rel=1e-3)    # values -1, +1 about 100
    assert mean["change_over_spread"] == pytest.approx(1.0 / math.sqrt(2.0), rel=2e-3)
    # a third realisation kept elsewhere, at the mean of each dt: the same means, a smaller spread
    for root, level in (("more/coarse", 0.0), ("more/fine", 1.0)):
        write_run(tmp_path / root, "L10_r3", delta, 100.0 + level + np.sin(40 * delta), np.minimum(delta * 10, 50),
                  np.full_like(delta, -1.0))
    more = study.timestep_check(tmp_path / "coarse", tmp_path / "fine", (2.0, 10.0),
                                [(tmp_path / "more" / "coarse", tmp_path / "more" / "fine")])
    assert more["runs"] == ["L10_r1", "L10_r2", "L10_r3"] and more["extra"] == [["more/coarse", "more/fine"]]
    assert more["statistics"]["mean_F_per_L"]["dt/2"]["mean"] == pytest.approx(101.0, abs=0.02)
    assert more["statistics"]["mean_F_per_L"]["dt"]["spread"] == pytest.approx(1.0, rel=1e-3)
    with pytest.raises(ValueError, match="appears twice"):
        study.timestep_check(tmp_path / "coarse", tmp_path / "fine", (2.0, 10.0),
                             [(tmp_path / "coarse", tmp_path / "fine")])
    assert table["statistics"]["broken_bonds"]["dt"]["values"] == [51, 52]
    assert table["statistics"]["deepest_ice_m"]["dt/2"]["values"] == pytest.approx([-2.1, -3.1])
    write_run(tmp_path / "short", "L10_r1", delta[:500], np.ones(500), np.zeros(500), -np.ones(500))
    with pytest.raises(ValueError, match="short of the window"):
        study.window_statistics(tmp_path / "short" / "L10_r1", (2.0, 10.0))


def test_timestep_check_takes_dt_over_4_as_the_reference_on_its_realisations(tmp_path):
    """Three realisations at dt and dt/2 (means 99, 100, 104 N/m at dt; +1 at dt/2) and two of
    them at dt/4 (100 and 101): dt/4's mean, 100.5, is compared with the means of r1 and r2 only
    at dt (99.5) and dt/2 (100.5), the change set against the larger spread of all three; each
    step's cost is the mean CPU time (loop time x CPU use, 50 %) of its runs pushed to the
    window's end, without a run pushed beyond it or one with a sitting cut off."""
    from icedem.ridge import study

    delta = np.arange(0.0, 10.01, 0.01)
    walls = {"coarse": 100.0, "fine": 200.0, "quarter": 400.0}

    def write_log(rundir, loop, tasks=1):
        (rundir / "log.1.lammps").write_text(
            "Loop time of 2e-06 on 1 procs for 0 steps with 9 atoms\n\n90.0% CPU use with 1 MPI tasks x 1 OpenMP threads\n"
            f"Loop time of {loop / tasks} on {tasks} procs for 1000 steps with 9 atoms\n\n"
            f"50.0% CPU use with {tasks} MPI tasks x 1 OpenMP threads\n")
    for root, level in (("coarse", 0.0), ("fine", 1.0)):
        for r, shift in ((1, -1.0), (2, 0.0), (3, 4.0)):
            write_run(tmp_path / root, f"L10_r{r}", delta, 100.0 + level + shift + np.sin(40 * delta),
                      np.minimum(delta * 10, 50), np.full_like(delta, -1.0))
            (tmp_path / root / f"L10_r{r}" / "run.json").write_text(json.dumps(
                {"sittings": [{"wall_s": walls[root] * r}]}))
            write_log(tmp_path / root / f"L10_r{r}", walls[root] * r)
    for r, level in ((1, 100.0), (2, 101.0)):
        write_run(tmp_path / "quarter", f"L10_r{r}", delta, level + np.sin(40 * delta),
                  np.minimum(delta * 10, 50), np.full_like(delta, -1.0))
        (tmp_path / "quarter" / f"L10_r{r}" / "run.json").write_text(json.dumps(
            {"sittings": [{"wall_s": None}] if r == 2 else [{"wall_s": walls["quarter"]}]}))
        write_log(tmp_path / "quarter" / f"L10_r{r}", walls["quarter"], tasks=2)   # 2 ranks: the same CPU time
    table = study.timestep_check(tmp_path / "coarse", tmp_path / "fine", (2.0, 10.0), quarter=[tmp_path / "quarter"])
    mean = table["statistics"]["mean_F_per_L"]
    assert table["quarter_runs"] == ["L10_r1", "L10_r2"] and table["quarter"] == ["quarter"]
    assert mean["dt/4"]["mean"] == pytest.approx(100.5, abs=0.02)
    against = mean["dt/4"]["against"]
    assert against["dt"]["mean_same_runs"] == pytest.approx(99.5, abs=0.02)
    assert against["dt"]["change_from_dt/4"] == pytest.approx(-1.0, abs=0.03)
    assert against["dt/2"]["relative_change_from_dt/4"] == pytest.approx(0.0, abs=3e-4)
    spread = mean["dt"]["spread"]
    assert spread == pytest.approx(math.sqrt(7.0), rel=1e-3)          # values 99, 100, 104
    assert against["dt"]["change_from_dt/4_over_spread"] == pytest.approx(-1.0 / spread, rel=0.03)
    assert table["cpu_s_per_realisation"] == pytest.approx({"dt": 100.0, "dt/2": 200.0, "dt/4": 200.0}, rel=1e-6)
    assert table["cpu_s"]["dt/4"] == pytest.approx({"L10_r1": 200.0}, rel=1e-6)
    # dt is 1 % off dt/4 in the mean force, dt/2 not at all, the other statistics agree; the
    # mean's spread, sqrt(7) N/m, makes a change known to 2.6 % at best: finer targets are not resolved
    assert study.cheapest_steps(table, (0.05, 0.02)) == {"0.05": "dt", "0.02": "unresolved"}
    assert mean["dt/4"]["relative_uncertainty"] == pytest.approx(math.sqrt(7.0) / 100.5, rel=1e-3)
    assert study.plot_timestep_check(table, tmp_path / "check.png").stat().st_size > 0
    write_run(tmp_path / "longer", "L10_r3", np.arange(0.0, 20.01, 0.01), np.ones(2001), np.zeros(2001), -np.ones(2001))
    (tmp_path / "longer" / "L10_r3" / "run.json").write_text(json.dumps({"sittings": [{"wall_s": 9.0}]}))
    assert study.cpu_seconds_to(tmp_path / "longer" / "L10_r3", 10.0) is None
    write_run(tmp_path / "stranger", "L10_r7", delta, np.ones_like(delta), np.zeros_like(delta), -np.ones_like(delta))
    with pytest.raises(ValueError, match="distinct realisations among"):
        study.timestep_check(tmp_path / "coarse", tmp_path / "fine", (2.0, 10.0), quarter=[tmp_path / "stranger"])


def test_variant_check_against_the_realisations_of_the_same_length(tmp_path):
    """Baseline realisations r1, r2 at L = 10 m (means 99 and 101 N/m) and a partial L = 30 m run
    beside them; a variant of r1 with mean 103 N/m: its change is taken from r1 (+4) and set
    against the baseline's spread (sqrt 2); the L = 30 m run is not part of the baseline."""
    from icedem.ridge import study

    delta = np.arange(0.0, 10.01, 0.01)

    def run(root, name, length, level, upto=len(delta)):
        write_run(root, name, delta[:upto], level + np.sin(40 * delta[:upto]), np.full(upto, 7), np.full(upto, -2.0))
        (Path(root) / name / "log.1.lammps").write_text(f"ridge_3d: L = {length + 0.1:g} m, 12 rows\n")
        (Path(root) / name / "run.json").write_text(json.dumps({"L": length}))

    run(tmp_path / "base", "L10_r1", 10, 99.0)
    run(tmp_path / "base", "L10_r2", 10, 101.0)
    run(tmp_path / "base", "L30_r1", 30, 50.0, upto=300)
    run(tmp_path / "periodic", "L10_r1", 10, 103.0)
    table = study.variant_check(tmp_path / "base", {"periodic": tmp_path / "periodic" / "L10_r1"}, (2.0, 10.0))
    mean = table["statistics"]["mean_F_per_L"]
    assert table["baseline"] == ["L10_r1", "L10_r2"]
    assert mean["baseline_mean"] == pytest.approx(100.0, abs=0.02)
    assert mean["baseline_spread"] == pytest.approx(math.sqrt(2.0), rel=1e-3)
    assert mean["periodic"]["change_from_same_seed"] == pytest.approx(4.0, abs=1e-9)
    assert mean["periodic"]["change_over_spread"] == pytest.approx(4.0 / math.sqrt(2.0), rel=1e-3)
    text = study.variants_markdown(table)
    assert "| mean F/L (kN/m) | 0.099, 0.101 | 0.103 (+0.004, +2.8 spreads) |" in text
    assert "| broken bonds at the window's end | 7, 7 | 7 (+0) |" in text        # no spread: no ratio
    assert "geometry_keel_depth" not in table["statistics"]          # no dumps, no analysis
    # the baseline's dumps gone, its analysis kept: the snapshot nearest the window's end
    (tmp_path / "summary.json").write_text(json.dumps({"runs": [
        {"run": "L10_r1", "geometry": [{"delta": 5.0, "keel_depth": 1.0}, {"delta": 9.9, "keel_depth": 2.0}]},
        {"run": "L10_r2", "geometry": [{"delta": 10.0, "keel_depth": 3.0}]}]}))
    keel = study.variant_check(tmp_path / "base", {"periodic": tmp_path / "periodic" / "L10_r1"},
                               (2.0, 10.0))["statistics"]["geometry_keel_depth"]
    assert keel["baseline"] == {"L10_r1": 2.0, "L10_r2": 3.0}
    assert keel["periodic"]["value"] is None                         # a variant's own dumps only
    run(tmp_path / "other", "L30_r1", 30, 50.0)
    with pytest.raises(ValueError, match="no baseline run at L = 30"):
        study.variant_check(tmp_path / "periodic", {"x": tmp_path / "other" / "L30_r1"}, (2.0, 10.0))
    with pytest.raises(ValueError, match="not a ridge_3d run directory"):
        study.variant_check(tmp_path / "base", {"x": tmp_path / "nowhere"}, (2.0, 10.0))
    with pytest.raises(ValueError, match="share one ridge length"):
        study.variant_check(tmp_path / "base", {"a": tmp_path / "periodic" / "L10_r1",
                                                "b": tmp_path / "other" / "L30_r1"}, (2.0, 10.0))


def test_load_inclination_of_a_sliding_load_on_a_smooth_30_degree_face():
    mu = 0.6
    n, t = np.array([0.5, np.sqrt(3) / 2]), np.array([np.sqrt(3) / 2, -0.5])    # face normal into the floe, down-slope
    load = 1e3 * (n + mu * t)                                                   # normal load and friction on the floe
    rec = {"F_per_L": np.array([0.0, load[0], 2 * load[0]]), "Fz_per_L": np.array([5.0, load[1], 2 * load[1]])}
    assert records.load_inclination(rec) == pytest.approx((0.5 + mu * np.sqrt(3) / 2) / (np.sqrt(3) / 2 - mu * 0.5))
    assert records.load_inclination(rec) == pytest.approx(1.80, abs=0.005)
    assert np.isnan(records.load_inclination({"F_per_L": np.zeros(3), "Fz_per_L": np.zeros(3)}))


def test_resumed_record_supersedes_what_the_interrupted_sitting_wrote_past_its_checkpoint(tmp_path):
    """Sitting 1 wrote steps 0-6 and was killed; its checkpoint was at step 4; sitting 2 starts
    at 4: the record is 0-3 from sitting 1, then 4-8 from sitting 2."""
    title = "# " + " ".join(records.COLUMNS)
    one = [f"{s} {0.1 * s} {s} 0 0 0 0 0 0 0" for s in range(7)]
    two = [f"{s} {0.1 * s} {100 + s} 0 0 0 0 0 0 0" for s in range(4, 9)]
    (tmp_path / "ridge_force.txt").write_text("\n".join([title] + one + [title] + two) + "\n")
    rec = records.read_force(tmp_path)
    assert rec["step"].tolist() == list(range(9))
    assert rec["F_per_L"].tolist() == [0, 1, 2, 3, 104, 105, 106, 107, 108]


def test_a_parked_run_comes_back_byte_for_byte_and_parks_again_without_rewriting(tmp_path):
    """park compresses the newest restart file, the dumps and the deck copy into parked/*.xz and
    leaves the committed records alone; with the originals gone (a fresh checkout) unpark
    restores them byte for byte (an analysis's unpark not the restart file), and parking again
    rewrites nothing until a sitting changes a file. Parking in a checkout that lacks the
    originals keeps the parked restart file; a parked file newer than the original (another
    checkout's sitting) replaces it; once the run is finished its parked restart is dropped."""
    import os

    from icedem.ridge import runs

    d = tmp_path / "L30_r1"
    d.mkdir()
    rng = np.random.default_rng(1)
    files = {"ridge.restart.chunk": bytes(1_000_000) + rng.bytes(1000), "ridge.0.lammpstrj": b"ITEM: TIMESTEP\n0\n" * 500,
             "ridge_geo.0.lammpstrj": b"ITEM: TIMESTEP\n0\n", "in.ridge_3d": b"units si\n"}
    for name, data in files.items():
        (d / name).write_bytes(data)
    (d / "run.json").write_text(json.dumps({"variables": {"delta": 60.0}}))
    write_run(tmp_path, "records", np.array([0.0, 1.0]), np.zeros(2), np.zeros(2), np.zeros(2))
    (d / "ridge_force.txt").write_bytes((tmp_path / "records" / "ridge_force.txt").read_bytes())
    written = runs.park(d)
    assert sorted(p.name for p in written) == sorted(f"{name}.xz" for name in files)
    assert (d / "parked" / "ridge.restart.chunk.xz").stat().st_size < 20_000      # zeros compress
    for name in files:
        (d / name).unlink()
    assert sorted(p.name for p in runs.unpark(d, restart=False)) == sorted(set(files) - {"ridge.restart.chunk"})
    assert runs.park(d) == [] and (d / "ridge.restart.chunk").read_bytes() == files["ridge.restart.chunk"]
    for name in files:
        (d / name).unlink()
    assert sorted(p.name for p in runs.unpark(d)) == sorted(files)
    assert all((d / name).read_bytes() == data for name, data in files.items())
    assert runs.unpark(d) == [] and runs.park(d) == []
    later = d / "parked" / "ridge.restart.chunk.xz"
    (d / "ridge.restart.chunk").write_bytes(b"an older checkpoint")
    os.utime(d / "ridge.restart.chunk", ns=(0, later.stat().st_mtime_ns - 10**9))
    assert [p.name for p in runs.unpark(d)] == ["ridge.restart.chunk"]
    assert (d / "ridge.restart.chunk").read_bytes() == files["ridge.restart.chunk"]
    (d / "ridge.restart.final").write_bytes(b"final")
    os.utime(d / "ridge.restart.final", (2e9, 2e9))
    write_run(tmp_path, "done", np.array([0.0, 60.0]), np.zeros(2), np.zeros(2), np.zeros(2))
    (d / "ridge_force.txt").write_bytes((tmp_path / "done" / "ridge_force.txt").read_bytes())
    assert runs.park(d) == [] and not list((d / "parked").glob("ridge.restart.*"))


def write_dump(path, frames, box_y=5.0):
    """A LAMMPS text dump, wrapped x y z with image flags: frames [(step, [(id, x, y, z, iy, vx), ...])]."""
    lines = []
    for step, atoms in frames:
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(atoms)),
                  "ITEM: BOX BOUNDS ff pp ff", "-50 50", f"0 {box_y}", "-10 10",
                  "ITEM: ATOMS id type x y z ix iy iz vx vy vz"]
        lines += [f"{a[0]} 1 {a[1]} {a[2]} {a[3]} 0 {a[4]} 0 {a[5]} 0 0" for a in atoms]
    path.write_text("\n".join(lines) + "\n")


def test_wall_time_of_a_killed_sitting_is_that_of_its_last_progress_line(tmp_path):
    """A run of two sittings: the first killed (no timed wall) after progress lines at 3.5 and
    7.25 min, the second timed at 100 s; a third still running with no progress line yet."""
    from icedem.ridge import runs

    echo = '  print "ridge_3d: progress: step $(step) of ${nsteps}; $((v_wall-v_wall0)/60:%.1f) min so far"'
    lines = [echo, "ridge_3d: progress: step 10 of 40, delta = 1.0 of 4 m; 3.5 min so far, ETA 10.5 min",
             "ridge_3d: progress: step 20 of 40, delta = 2.0 of 4 m; 7.25 min so far, ETA 7.3 min"]
    (tmp_path / "log.1.lammps").write_text("\n".join(lines) + "\n")
    (tmp_path / "log.3.lammps").write_text(echo + "\n")
    meta = {"sittings": [{"log": "log.1.lammps", "wall_s": None}, {"log": "log.2.lammps", "wall_s": 100.0},
                         {"log": "log.3.lammps", "wall_s": None}]}
    assert runs.wall_time(tmp_path, meta) == pytest.approx(7.25 * 60 + 100.0, rel=1e-12)


def test_rest_and_reactivation_counted_exactly(tmp_path):
    """Four particles at the front, a 1 s frame at v = 0.16 m/s push (δ = 0.16 m a frame), 120
    frames (δ_max up to 19 m). Known histories:
    1 rests at frame 10, moves again at 40 and 80 (two cycles), crossing the periodic y boundary
       in between (wrapped y, image flag +1): its length displacement is the unwrapped one;
    2 rests at frame 20 for good (no cycle), creeping 0.1 m down below the rest speed;
    3 rests at frame 100: its trajectory is 3.2 m < 10 m, not counted;
    4 never rests; 5 starts 30 m behind the front: not tracked."""
    v, nframes, box_y = 0.16, 121, 5.0
    frames = []
    for k in range(nframes):
        moving1 = k < 10 or 40 <= k < 45 or 80 <= k < 82
        y1 = 4.9 + (0.2 if k >= 40 else 0.0)                      # unwrapped 5.1 after frame 40
        iy1 = 1 if y1 >= box_y else 0
        atoms = [
            (1, 0.0 + 0.5 * (k >= 40) + 0.3 * (k >= 80), y1 - iy1 * box_y, -1.0, iy1, v if moving1 else 0.0),
            (2, -1.0, 1.0, -2.0 - 0.1 * (k >= 50), 0, v if k < 20 else 0.0005),
            (3, -2.0, 2.0, -1.0, 0, v if k < 100 else 0.0),
            (4, -3.0, 3.0, -1.0, 0, v),
            (5, -30.0, 1.0, -0.4, 0, v),
        ]
        frames.append((k, atoms))
    write_dump(tmp_path / "ridge.0.lammpstrj", frames, box_y)
    steps, ids, pos, speed = rubble.read_tracked(tmp_path, timestep=1.0)
    assert ids.tolist() == [1, 2, 3, 4, 5]
    assert pos[-1, 0, 1] == pytest.approx(5.1)                    # unwrapped through the image flag
    delta = v * steps
    rest = rubble.rest_and_reactivation(delta, pos, speed, track_length=20.0)
    assert rest["tracked"] == 4
    assert rest["came_to_rest"] == 3
    assert rest["long_trajectories"] == 2
    assert rest["reactivated"] == 1
    assert rest["reactivated_fraction"] == pytest.approx(0.25)     # of the tracked, as the study's 642 of 1200
    table = {int(row[0]): row for row in rest["table"]}
    assert table[0][3] == 2 and table[1][3] == 0
    pushed = v * (120 - 10)
    assert table[0][4] == pytest.approx(0.8 / pushed)             # dW
    assert table[0][6] == pytest.approx(0.2 / pushed)             # dL, across the wrap
    assert table[1][5] == pytest.approx(0.1 / (v * 100))          # dD
    counts, edges = rest["histograms"]["W"]
    assert sum(counts) == 2 and edges[1] - edges[0] == pytest.approx(0.01)
    # restricted to rubble: particle 2 has a broken bond, none moved h/2 off its level, so of
    # the long trajectories only 2's counts, and it never moved again
    rubble_only = rubble.rubble_mask(pos, ids, broken_ids=[2, 77], h=0.95)
    assert rubble_only.tolist() == [False, True, False, False, False]
    rest = rubble.rest_and_reactivation(delta, pos, speed, track_length=20.0, among=rubble_only)
    assert (rest["tracked"], rest["came_to_rest"], rest["long_trajectories"], rest["reactivated"]) == (1, 1, 1, 0)


def test_persistent_rest_switches_only_after_n_snapshots():
    """A state holds from the first snapshot of a run of n; shorter runs are not a change."""
    slow = np.array([0, 1, 0, 1, 1, 1, 0, 0, 1, 0, 0, 0, 1], dtype=bool)
    assert rubble.persistent_rest(slow, 1).tolist() == slow.tolist()
    assert rubble.persistent_rest(slow, 3).astype(int).tolist() == [0, 0, 0, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0]
    assert not rubble.persistent_rest(slow, 4).any()


def test_rest_persistence_ignores_jostling():
    """Snapshots every 0.1 m of push. Particle 1 moves with a single slow snapshot every 5th
    (a jostling one passing near zero speed): with persistence 1 it rests and reactivates 40
    times, with 3 it never rests. Particle 2 rests from frame 10 and is kicked for 2 snapshots
    at frames 50 and 120, and moves for good from frame 160: with persistence 3 one cycle."""
    nframes = 201
    delta = 0.1 * np.arange(nframes)
    speed = np.full((nframes, 2), 0.16)
    speed[::5, 0] = 0.0
    speed[10:160, 1] = 0.0
    speed[[50, 51, 120, 121], 1] = 0.05
    pos = np.zeros((nframes, 2, 3))
    pos[:, 1, 0] = -1.0
    literal = rubble.rest_and_reactivation(delta, pos, speed, persist=1)
    assert literal["table"][0][3] == 40 and literal["table"][1][3] == 3
    held = rubble.rest_and_reactivation(delta, pos, speed, persist=3)
    assert np.isnan(held["table"][0][1])
    assert held["table"][1][1] == pytest.approx(1.0) and held["table"][1][3] == 1
    assert (held["came_to_rest"], held["reactivated"], held["persist"]) == (1, 1, 3)


def test_blunted_lip_is_where_a_sphere_touches_both_faces_of_the_wedge():
    """A sphere of radius r on the bisector of the floe's 30° lip, r / sin 15° from the edge,
    lies inside the wedge touching the top and the face (its centre r inside: the outline
    measure gives r + r); any nearer the edge, it would poke out of one face."""
    h, rho_i, rho_w, r = 0.95, 920.0, 1010.0, 0.1
    top = 2 * h * (1 - rho_i / rho_w)
    bisector = np.array([np.cos(np.pi / 12), -np.sin(np.pi / 12)])    # 15° below the top, into the floe
    for factor in (1.0, 0.9):
        dist = factor * rubble.blunted_lip(r)
        c = np.array([[dist * bisector[0], 0.0, top + dist * bisector[1]]])
        depth = rubble.floe_penetration(c, r, h, rho_i, rho_w)[0] - r    # centre's depth inside
        if factor == 1.0:
            assert depth == pytest.approx(r, abs=1e-12)
        else:
            assert depth < r
        assert rubble.lip_distance(c, h, rho_i, rho_w)[0] == pytest.approx(dist)


def test_rubble_is_what_broke_or_left_the_level_sheet():
    """Three particles over two frames: one stays level, one sinks 0.6 m (> h/2 = 0.475 m) into
    the keel, one sinks 0.4 m (level ice bending, not rubble): only the second is rubble."""
    pos = np.zeros((2, 3, 3))
    pos[:, :, 2] = -0.39
    pos[1, 1, 2] -= 0.6
    pos[1, 2, 2] -= 0.4
    mask = rubble.rubble_mask(pos, np.array([10, 11, 12]), broken_ids=[], h=0.95)
    assert mask.tolist() == [False, True, False]


def test_pile_geometry_and_potential_energy():
    """A pile across a 10 m ridge: level ice (columns at the floating height) from x = -10 to 0,
    and a block of rubble at x = 0-4 m reaching 1.5 m up (top) and 4 m down (bottom). Known sail
    height, keel depth and width, cross-sections, reach along x, packing porosity and ice volume
    fraction; the potential energy equals the
    integral of the net vertical force (weight minus column buoyancy) from floating."""
    h, rho_i, rho_w, a, L = 0.95, 920.0, 1010.0, 0.95, 10.0
    r = 0.4
    m = rho_i * h * a * a
    z_float = h * (0.5 - rho_i / rho_w)
    level = [(x, y, z_float) for x in np.arange(-10.0, 0.0, a) for y in np.arange(0.0, L, a)]
    rubble_z = np.arange(-4.0 + r, 1.5 - r + 1e-9, (5.5 - 2 * r) / 5)       # 6 layers, top 1.5, bottom -4
    block = [(x, y, z) for x in np.arange(0.2, 4.0, 1.0) for y in np.arange(0.0, L, a) for z in rubble_z]
    pos = np.array(level + block)
    radius = np.full(len(pos), r)
    mass = np.full(len(pos), m)
    geo = rubble.geometry(pos, radius, mass, L, h, rho_i, rho_w, bin_width=1.0)
    top_level, bottom_level = h * (1 - rho_i / rho_w), -h * rho_i / rho_w
    assert geo["sail_height"] == pytest.approx(1.5)
    assert geo["keel_depth"] == pytest.approx(4.0)
    assert geo["keel_width"] == pytest.approx(4.0)
    assert geo["sail_area"] == pytest.approx(4.0 * (1.5 - top_level))
    assert geo["keel_area"] == pytest.approx(4.0 * (bottom_level + 4.0))
    assert geo["reach_x"] == pytest.approx(3.2 + r)                       # the block's last column
    n_block = len(block)
    envelope = 4.0 * 5.5 * L
    assert geo["ice_volume_fraction"] == pytest.approx(n_block * m / rho_i / envelope)
    assert geo["packing_porosity"] == pytest.approx(1 - n_block * 4 / 3 * np.pi * r ** 3 / envelope)
    # potential energy: 0 at floating, and the integral of the net force elsewhere
    area = m / (rho_i * h)
    for z in (-3.0, -0.6, 0.2, 1.2):
        def net(zz):
            return m * 9.81 - rho_w * 9.81 * area * min(max(0.5 * h - zz, 0.0), h)
        expected = quad(net, z_float, z, points=[-0.5 * h, 0.5 * h])[0]
        assert rubble.column_potential(z, m, h, rho_i, rho_w) == pytest.approx(expected, rel=1e-9, abs=1e-6)
    assert rubble.column_potential(z_float, m, h, rho_i, rho_w) == pytest.approx(0.0, abs=1e-9)


def test_pile_geometry_in_slices_of_the_ridge_length():
    """A 10 m ridge whose rubble block reaches 1.5 m up over y < 5 m and 0.8 m over y > 5 m: the
    whole length's sail is the higher one, two 5 m slices average the two (1.15 m), each slice
    is the geometry of its own half, and a periodic ridge's unwrapped y (some particles one
    length on) gives the same slices. A slice of level ice only counts in the mean keel but not
    in the mean porosity. One slice is the whole length's geometry."""
    h, rho_i, rho_w, a, L, r = 0.95, 920.0, 1010.0, 0.95, 10.0, 0.4
    m = rho_i * h * a * a
    z_float = h * (0.5 - rho_i / rho_w)
    ys = np.arange(0.25, L, 0.5)
    level = [(x, y, z_float) for x in np.arange(-10.0, 0.0, a) for y in ys]
    block = [(x, y, z) for x in np.arange(0.2, 4.0, 1.0) for y in ys
             for z in np.arange(-4.0 + r, (1.5 if y < 5 else 0.8) - r + 1e-9, 0.5)]
    pos = np.array(level + block)
    radius, mass = np.full(len(pos), r), np.full(len(pos), m)
    args = (h, rho_i, rho_w)
    whole = rubble.geometry(pos, radius, mass, L, *args, bin_width=1.0)
    sliced = rubble.geometry_in_slices(pos, radius, mass, L, *args, bin_width=1.0, slice_length=5.0)
    halves = [rubble.geometry(pos[sel], radius[sel], mass[sel], L / 2, *args, bin_width=1.0)
              for sel in (pos[:, 1] < 5.0, pos[:, 1] >= 5.0)]
    for half in halves:
        half.pop("profile")
    assert rubble.geometry_of_slices(pos, radius, mass, L, *args, bin_width=1.0, slice_length=5.0) == halves
    top = max(np.arange(-4.0 + r, 0.8 - r + 1e-9, 0.5)) + r                # the lower half's top
    assert whole["sail_height"] == pytest.approx(max(np.arange(-4.0 + r, 1.5 - r + 1e-9, 0.5)) + r)
    assert sliced["slices"] == 2
    assert sliced["sail_height"] == pytest.approx(0.5 * (whole["sail_height"] + top))
    for key in ("keel_area", "sail_area", "ice_volume_fraction", "packing_porosity", "reach_x"):
        assert sliced[key] == pytest.approx(0.5 * (halves[0][key] + halves[1][key]), rel=1e-12)
    assert sliced["sail_area"] < whole["sail_area"]                        # the extremes over all of L
    wrapped = pos.copy()
    wrapped[::3, 1] += L
    again = rubble.geometry_in_slices(wrapped, radius, mass, L, *args, bin_width=1.0, slice_length=5.0)
    assert again == pytest.approx(sliced, rel=1e-12)
    # with rubble over y < 5 m only, the other slice is level ice: no keel, no porosity to count
    half_pile = np.array(level + [p for p in block if p[1] < 5.0])
    r2, m2 = radius[:len(half_pile)], mass[:len(half_pile)]
    lone = rubble.geometry_in_slices(half_pile, r2, m2, L, *args, bin_width=1.0, slice_length=5.0)
    assert lone["keel_area"] == pytest.approx(0.5 * halves[0]["keel_area"], rel=1e-12)
    assert lone["packing_porosity"] == pytest.approx(halves[0]["packing_porosity"], rel=1e-12)
    one = rubble.geometry_in_slices(pos, radius, mass, L, *args, bin_width=1.0, slice_length=10.0)
    assert one == pytest.approx({"slices": 1, **{k: v for k, v in whole.items() if k != "profile"}}, rel=1e-12)


def test_committed_statistics_are_those_of_the_committed_records():
    """results/summary.json against the committed force records: per-run mean and std of F/L
    over the stated window, the per-L spread, and the δ each run reached."""
    summary_file = RESULTS / "summary.json"
    summary = json.loads(summary_file.read_text())
    assert summary["runs"], "no committed runs"
    from icedem.ridge import study

    for run in summary["runs"]:
        rec = records.read_force(RESULTS / "runs" / run["run"])
        assert run["delta_reached"] == pytest.approx(rec["delta"][-1])
        # the closed-form bounds of the run's variables and its first failure from its records
        assert run["bounds"] == pytest.approx(study.closed_form_bounds(study._variables(RESULTS / "runs" / run["run"])), rel=1e-12)
        assert run["first_failure"] == study.first_failure(RESULTS / "runs" / run["run"])
        assert run["failure_coverage"] == study.failure_coverage(RESULTS / "runs" / run["run"])
        if run.get("mean_F_per_L") is not None:
            mean, std = records.force_statistics(rec["delta"], rec["F_per_L"], run["window"])
            assert run["mean_F_per_L"] == pytest.approx(mean, rel=1e-9)
            assert run["std_F_per_L"] == pytest.approx(std, rel=1e-9)
            assert run["std_F_per_L_smoothed_0.2m"] == pytest.approx(
                records.smoothed_std(rec["delta"], rec["F_per_L"], run["window"]), rel=1e-9)
        assert run["by_segment"] == study.segment_statistics(rec, run["window"])
        if "rest" in run:
            # the rest and reactivation counts from the committed per-particle table
            table = np.loadtxt(RESULTS / f"rest_{run['run']}.txt", ndmin=2)
            rested = np.isfinite(table[:, 1])
            long_enough = rested & (table[:, 2] >= 10.0)
            reactivated = long_enough & (table[:, 3] > 0)
            rest = run["rest"]
            assert (rest["tracked"], rest["came_to_rest"], rest["long_trajectories"], rest["reactivated"]) == (
                len(table), rested.sum(), long_enough.sum(), reactivated.sum())
            assert rest["reactivated_fraction"] == pytest.approx(reactivated.sum() / len(table), rel=1e-12)
            # none long enough yet (a run short of δ = 10 m after its rests): no mean, NaN
            cycles = table[long_enough, 3].mean() if long_enough.any() else math.nan
            assert rest["cycles_mean"] == pytest.approx(cycles, rel=1e-12, nan_ok=True)
    for entry in summary["per_L"]:
        done = [r for r in summary["runs"] if r["L"] == entry["L"] and r.get("mean_F_per_L") is not None]
        assert entry["complete"] == len(done)
        if done:
            means = [r["mean_F_per_L"] for r in done]
            assert entry["mean_F_per_L"] == pytest.approx(np.mean(means), rel=1e-9)
            assert entry["std_F_per_L"] == pytest.approx(np.mean([r["std_F_per_L"] for r in done]), rel=1e-9)
            if len(done) > 1:
                assert entry["spread_of_means"] == pytest.approx(np.std(means, ddof=1), rel=1e-9)
    assert summary["per_L"] == study.per_length(summary["runs"])
    assert summary["segment_std_ratios"] == study.segment_std_ratios(summary["per_L"])


def test_analysis_without_dumps_keeps_what_the_committed_dumps_gave(tmp_path):
    """The committed runs carry no dumps (a run finished before runs were parked left none):
    analysing them again beside the committed summary and rest tables gives the committed
    summary (rest, geometry and penetration from it, the rest from the records) and redraws the
    displacement histograms from the rest tables; a run whose record changed keeps nothing."""
    import shutil

    from icedem.ridge import study

    committed = json.loads((RESULTS / "summary.json").read_text())
    names = [run["run"] for run in committed["runs"]]
    figures = tmp_path / "figures"
    figures.mkdir()
    shutil.copy(RESULTS / "summary.json", figures)
    for name in names:
        shutil.copytree(RESULTS / "runs" / name, tmp_path / "runs" / name,
                        ignore=shutil.ignore_patterns("*.lammpstrj", "ridge.restart.*", "parked"))
        if (RESULTS / f"rest_{name}.txt").exists():
            shutil.copy(RESULTS / f"rest_{name}.txt", figures)
    again = json.loads(json.dumps(study.analyse(tmp_path / "runs", tuple(committed["window"]), figures)))
    assert [r["run"] for r in again["runs"]] == names
    for old, new in zip(committed["runs"], again["runs"]):
        carried = new.pop("from_previous_summary", [])
        assert set(carried) <= set(study.DUMP_RESULTS)
        assert carried or not any(k in old for k in study.DUMP_RESULTS)
        assert new == {k: v for k, v in old.items() if k != "from_previous_summary"}
    assert again["per_L"] == committed["per_L"]
    if any("rest" in run for run in committed["runs"]):
        assert (figures / "ridge_rest_displacement.png").stat().st_size > 0
    # one record cut short: its entry is of another record, so nothing is carried over
    force = tmp_path / "runs" / names[0] / "ridge_force.txt"
    lines = force.read_text().splitlines()
    force.write_text("\n".join(lines[: len(lines) // 2]) + "\n")
    cut = study.analyse(tmp_path / "runs", tuple(committed["window"]), figures)["runs"][0]
    assert "from_previous_summary" not in cut and "rest" not in cut and cut["geometry"] == []


def test_closed_form_bounds_of_a_plate_with_a_known_characteristic_length():
    """h = 1 m and E chosen for l = (D/(rho_w g))^(1/4) = 2 m: buckling 2 sqrt(rho_w g D) =
    8 rho_w g (N/m; a free edge half that), crushing sigma_p h, and the floating beam's edge
    load at flexural failure sigma_t h^2/6 over the largest moment per unit edge load. That
    moment is found here from the deflection w = (2 P lam/k) exp(-lam x) cos(lam x)
    (lam = 1/(sqrt(2) l)), checked on a grid to solve D w_xxxx + k w = 0 with no moment and the
    shear P at the edge, as M = D w_xx; frictionless sliding on the 30° face gives F/F_z =
    tan 30°, and friction beyond cot 30° stops the ice sliding."""
    from icedem.ridge import study

    rho_w, g, nu, ell = 1000.0, 10.0, 0.3, 2.0
    E = 12 * (1 - nu**2) * rho_w * g * ell**4
    var = {"h": 1.0, "E": E, "nu": nu, "rho_w": rho_w, "gravity": g, "sigma_p": 4e4, "sigma_t": 1.2e5, "mu": 0.0}
    out = study.closed_form_bounds(var)
    lam = 1 / (math.sqrt(2) * ell)
    D, k, P = E / (12 * (1 - nu**2)), rho_w * g, 1.0
    x = np.linspace(0.0, 10 * ell, 4001)
    dx = x[1] - x[0]
    w = 2 * P * lam / k * np.exp(-lam * x) * np.cos(lam * x)
    d2 = np.gradient(np.gradient(w, dx), dx)
    d4 = np.gradient(np.gradient(d2, dx), dx)
    inner = slice(10, -10)
    assert np.max(np.abs(D * d4[inner] + k * w[inner])) < 1e-4 * k * w[0]
    moment = D * d2 / P                                      # bending moment per unit edge load
    x_fine = np.linspace(0.0, 10 * ell, 400001)
    moment_fine = np.exp(-lam * x_fine) * np.sin(lam * x_fine) / lam    # D w_xx in closed form
    assert np.max(np.abs(moment[inner] - moment_fine[::100][inner])) < 1e-4 * moment_fine.max()
    assert moment_fine[0] == 0.0                                  # no moment at the free edge
    assert (moment_fine[1] - moment_fine[0]) / (x_fine[1] - x_fine[0]) == pytest.approx(P, rel=1e-4)   # shear P
    assert out["characteristic_length_m"] == pytest.approx(ell, rel=1e-12)
    assert out["buckling_N_per_m"] == pytest.approx(8 * rho_w * g, rel=1e-12)
    assert out["buckling_free_edge_N_per_m"] == pytest.approx(4 * rho_w * g, rel=1e-12)
    assert out["flexural_vertical_lattice_N_per_m"] == pytest.approx(out["flexural_vertical_N_per_m"] / (1 - nu**2), rel=1e-12)
    assert out["crushing_N_per_m"] == pytest.approx(4e4)
    assert out["flexural_vertical_N_per_m"] == pytest.approx(1.2e5 / 6 / moment_fine.max(), rel=1e-9)
    assert out["flexural_crack_distance_m"] == pytest.approx(x_fine[np.argmax(moment_fine)], abs=1e-4)
    assert out["flexural_horizontal_N_per_m"] == pytest.approx(out["flexural_vertical_N_per_m"] * math.tan(math.pi / 6), rel=1e-12)
    assert records.sliding_inclination(0.6) == pytest.approx(1.8014, abs=1e-4)
    assert records.sliding_inclination(2.0) == math.inf


def test_failure_coverage_of_known_breaks(tmp_path):
    """A ridge of 12 rows (a = 1 m, L = 12 sqrt(3)/2 m) pushed 20 m. In δ = 0-10 m: one bin of
    push with a break in every row (a failure across the ridge), one with 6 breaks in one row,
    one with 4 breaks (too few to count); none in δ = 10-20 m. Coverage: the mean of 1 and 1/12,
    half of the failures across; the second segment has no failure. With a bin of the whole
    segment the three groups are one failure across the ridge."""
    from icedem.ridge import study

    d = tmp_path / "L10_r1"
    d.mkdir()
    dy = math.sqrt(3) / 2
    (d / "log.1.lammps").write_text(f"ridge_3d: L = {12 * dy:.6g} m (side ice)\n")
    (d / "run.json").write_text(json.dumps({"variables": {"a": 1.0, "v": 0.16, "dt": 5e-5}}))
    delta = np.arange(0.0, 20.001, 0.01)
    rows = [f"{k} {x} 1 1 0 0 0.01 0 0 -1" for k, x in enumerate(delta)]
    (d / "ridge_force.txt").write_text("\n".join(["# " + " ".join(records.COLUMNS)] + rows) + "\n")
    per_step = 0.16 * 5e-5
    entries = []
    for row in range(12):                                     # across: δ = 1.2 m
        entries.append((1.2 + 0.001 * row, (row + 0.5) * dy))
    for k in range(6):                                        # one row: δ = 3.1 m
        entries.append((3.1 + 0.001 * k, 2.5 * dy))
    for k in range(4):                                        # too few: δ = 6.3 m
        entries.append((6.3 + 0.001 * k, 0.5 * dy))
    lines = ["ITEM: ENTRIES c1 c2 c3 c4 c5 c6 c7 c8"]
    for n, (x, y) in enumerate(entries):
        step = round(x / per_step)
        lines.append(f"{n + 1} {n + 100} {step} {step * 5e-5} -1.0 {y} -0.4 1.0")
    (d / "ridge_breaks.0.txt").write_text("\n".join(lines) + "\n")
    first, second = study.failure_coverage(d)
    assert first["delta"] == [0.0, 10.0] and first["failures"] == 2
    assert first["mean_coverage"] == pytest.approx((1 + 1 / 12) / 2, rel=1e-12)
    assert first["fraction_across"] == pytest.approx(0.5)
    assert second == {"delta": [10.0, 20.0], "failures": 0, "mean_coverage": None, "fraction_across": None}
    # one bin of the whole segment: the three groups are one failure across every row
    whole, _ = study.failure_coverage(d, bin_m=10.0)
    assert whole == {"delta": [0.0, 10.0], "failures": 1, "mean_coverage": 1.0, "fraction_across": 1.0}


def test_first_failure_before_any_contact_or_break_is_empty(tmp_path):
    """A run that has not reached the floe: no first peak and no first break, every key None
    (the analysis of a run in progress goes on)."""
    from icedem.ridge import study

    d = tmp_path / "L10_r1"
    d.mkdir()
    rows = [f"{k} {0.01 * k} 0 0 0 0 0.01 0 0 -1" for k in range(50)]
    (d / "ridge_force.txt").write_text("\n".join(["# " + " ".join(records.COLUMNS)] + rows) + "\n")
    (d / "run.json").write_text(json.dumps({"variables": {"v": 0.16, "dt": 5e-5}}))
    out = study.first_failure(d)
    assert set(out) >= {"first_peak_F_per_L", "first_break_delta", "first_burst_x_m"}
    assert all(v is None for v in out.values())


def test_committed_pass_beyond_the_lip_is_the_seat_in_a_flat_face_hollow():
    """No committed run passes the floe's outline beyond the lip deeper than the geometric seat
    of a sheet particle (radius R) in the square hollow of four flat-face spheres (radius r_f,
    spacing 2 r_f), r_f - (sqrt((R + r_f)^2 - 2 r_f^2) - R), plus a resting contact's overlap
    (under 1e-4 a), and the runs pushed the whole way reach it: the largest pass measures the
    face's bumps, not entry into the floe."""
    from icedem.ridge import study

    summary = json.loads((RESULTS / "summary.json").read_text())
    checked = 0
    for run in summary["runs"]:
        if run.get("max_floe_penetration_beyond_lip_a") is None:
            continue
        var = study._variables(RESULTS / "runs" / run["run"])
        R = 0.5 * (1 - 2 * math.sqrt(2) * float(var["jitter"]))
        r_f = 0.5 * float(var["flat_d"])
        seat = r_f - (math.sqrt((R + r_f) ** 2 - 2 * r_f**2) - R)
        assert run["max_floe_penetration_beyond_lip_a"] - seat < 1e-4
        if run["delta_reached"] >= 60.0 - 1e-9:
            assert run["max_floe_penetration_beyond_lip_a"] >= seat
            checked += 1
    assert checked


def test_thickness_series_fits_the_power_law_of_known_means(tmp_path):
    """Runs at three thicknesses whose F/L over the window is 2 kN/m (h/1 m)^1.5 (one run at two
    of them, two runs about that mean at the third): the per-h means and the fitted exponent and
    prefactor are those of the law."""
    from icedem.ridge import study

    delta = np.linspace(0.0, 20.0, 201)
    runs = {}
    for h in (0.5, 0.95, 1.5):
        mean = 2000.0 * h ** 1.5
        offsets = (-0.1, 0.1) if h == 0.95 else (0.0,)
        for k, off in enumerate(offsets):
            force = mean * (1 + off) + 100.0 * np.sin(2 * np.pi * delta)   # whole periods: no mean
            write_run(tmp_path / f"h{h}", f"L10_r{k + 1}", delta, force, np.zeros_like(delta), -np.ones_like(delta))
        runs[h] = sorted((tmp_path / f"h{h}").iterdir())
    series = study.thickness_series(runs, (10.0, 20.0))
    for row in series["thicknesses"]:
        assert row["mean_F_per_L"] == pytest.approx(2000.0 * row["h"] ** 1.5, rel=1e-9)
    assert series["exponent"] == pytest.approx(1.5, abs=1e-9)
    assert series["local_exponents"] == pytest.approx([1.5, 1.5], abs=1e-9)
    assert series["prefactor_N_per_m_at_1m"] == pytest.approx(2000.0, rel=1e-9)
    assert [len(r["runs"]) for r in series["thicknesses"]] == [1, 2, 1]
    assert not any("energy_per_metre_J_per_m" in r for r in series["thicknesses"])   # no energy records
    assert "energy_exponents" not in series
    assert series["deepest_ice_exponent"] == pytest.approx(0.0, abs=1e-9)            # all at -1 m
    assert series["L"] == 10.0

    # a run at another ridge length in the series is refused, naming it
    write_run(tmp_path / "h1.5", "L30_r1", delta, np.full_like(delta, 2000.0 * 1.5 ** 1.5), np.zeros_like(delta),
              -np.ones_like(delta), length=30.0)
    runs[1.5] = sorted((tmp_path / "h1.5").iterdir())
    with pytest.raises(ValueError, match=r"one ridge length.*L30_r1: L = 30\.0"):
        study.thickness_series(runs, (10.0, 20.0))


def test_thickness_command_takes_the_runs_at_its_ridge_length(tmp_path):
    """`python -m icedem.ridge thickness` reads only the runs at --length from each directory
    (the study's runs/ holds L = 10 and 30 m side by side): an L = 30 m run at 10 times the force
    beside the L = 10 m one leaves the series unchanged, and a directory with none at that L is
    a usage error."""
    from icedem.ridge.__main__ import main

    delta = np.linspace(0.0, 20.0, 201)
    for h in (0.5, 1.5):
        write_run(tmp_path / f"h{h}", "L10_r1", delta, np.full_like(delta, 2000.0 * h ** 1.5), np.zeros_like(delta),
                  -np.ones_like(delta))
    write_run(tmp_path / "h1.5", "L30_r1", delta, np.full_like(delta, 20000.0), np.zeros_like(delta),
              -np.ones_like(delta), length=30.0)
    out = tmp_path / "series.json"
    assert main(["thickness", f"0.5={tmp_path / 'h0.5'}", f"1.5={tmp_path / 'h1.5'}", "--out", str(out)]) == 0
    series = json.loads(out.read_text())
    assert [row["runs"] for row in series["thicknesses"]] == [["L10_r1"], ["L10_r1"]]
    assert series["exponent"] == pytest.approx(1.5, abs=1e-9) and series["L"] == 10.0
    with pytest.raises(SystemExit):
        main(["thickness", f"0.5={tmp_path / 'h0.5'}", "--length", "30", "--out", str(out)])


def test_committed_time_step_check_is_that_of_the_committed_records():
    """results/timestep_check.json (dt against dt/2) recomputed from the committed records."""
    from icedem.ridge import study

    path = RESULTS / "timestep_check.json"
    if not path.exists():
        pytest.skip("no committed time-step check")
    table = json.loads(path.read_text())
    extra = [(RESULTS / c, RESULTS / f) for c, f in table.get("extra", [])]
    quarter = [RESULTS / q for q in table.get("quarter", [])]
    again = study.timestep_check(RESULTS / "runs", RESULTS / "runs_half_dt", tuple(table["window"]), extra, quarter)
    assert again["runs"] == table["runs"] and again.get("quarter_runs") == table.get("quarter_runs")
    assert again["cpu_s_per_realisation"] == pytest.approx(table["cpu_s_per_realisation"], rel=1e-12)
    for key, row in table["statistics"].items():
        for label in [label for label in ("dt", "dt/2", "dt/4") if label in row]:
            assert again["statistics"][key][label]["values"] == pytest.approx(row[label]["values"], rel=1e-12)


def test_committed_energy_budgets_are_those_of_the_committed_records():
    """results/runs_half_dt/summary.json's energy budgets recomputed from the committed energy
    records, and each closes to 1e-4 of the energy put in (measured 7-8e-6)."""
    path = RESULTS / "runs_half_dt" / "summary.json"
    if not path.exists():
        pytest.skip("no committed dt/2 runs")
    runs = [r for r in json.loads(path.read_text())["runs"] if "energy" in r]
    assert runs, "the dt/2 runs have energy records"
    for run in runs:
        again = records.energy_budget(records.read_energy(RESULTS / "runs_half_dt" / run["run"]),
                                      run["energy"]["length_m"])
        assert again["max_residual_over_input"] <= 1e-4
        for term, value in run["energy"]["per_metre_J_per_m"].items():
            assert again["per_metre_J_per_m"][term] == pytest.approx(value, rel=1e-9, abs=1e-9)


def test_committed_thickness_series_is_that_of_the_committed_records():
    """results/thickness/thickness_series.json recomputed from the committed force records."""
    from icedem.ridge import study

    path = RESULTS / "thickness" / "thickness_series.json"
    if not path.exists():
        pytest.skip("no committed thickness series")
    table = json.loads(path.read_text())
    by_h = {row["h"]: [path.parent / d for d in row["dirs"]] for row in table["thicknesses"]}
    again = study.thickness_series(by_h, tuple(table["window"]), relative_to=path.parent)
    for mine, theirs in zip(again["thicknesses"], table["thicknesses"]):
        assert mine["dirs"] == theirs["dirs"]
        assert mine["mean_F_per_L"] == pytest.approx(theirs["mean_F_per_L"], rel=1e-12)
        assert mine.get("energy_max_residual_over_input", 0.0) <= 1e-4
        for term, value in theirs.get("energy_per_metre_J_per_m", {}).items():
            assert mine["energy_per_metre_J_per_m"][term] == pytest.approx(value, rel=1e-9, abs=1e-9)
    assert again["exponent"] == pytest.approx(table["exponent"], rel=1e-12)
    assert again["local_exponents"] == pytest.approx(table["local_exponents"], rel=1e-12)
    assert again["deepest_ice_exponent"] == pytest.approx(table["deepest_ice_exponent"], rel=1e-12)
    assert again.get("energy_exponents") == pytest.approx(table.get("energy_exponents"), rel=1e-12)


@pytest.mark.parametrize("name", ["variants.json", "rolling.json", "damping.json", "face.json"])
def test_committed_variant_check_is_that_of_the_committed_records(name):
    """Each committed variant check (results/variants.json: rolling resistance 0.3 and the
    periodic ridge; rolling.json: rolling resistance 0, and 0.3 on the second seed; damping.json:
    the damping ratios; face.json: the rigid face's particle size): its force statistics (and
    first loading, where the check has it) recomputed from the
    committed force records of the baseline runs and of each variant, and each variant's energy
    budget (closing to 1e-4 of the energy put in) from its committed energy record. The geometry
    comes from the dumps, which are not committed."""
    from icedem.ridge import study

    path = RESULTS / name
    if not path.exists():
        pytest.skip("no committed variant check")
    table = json.loads(path.read_text())
    window = tuple(table["window"])
    runs = {name: RESULTS / "runs" / name for name in table["baseline"]}

    def recomputed(rundir):
        stats = study.window_statistics(rundir, window)
        if "F_over_Fz" in table["statistics"]:      # checks made since the first loading is in the table
            stats |= study.first_loading_statistics(rundir, window[1])
        return stats

    for name, rundir in runs.items():
        for key, value in recomputed(rundir).items():
            assert table["statistics"][key]["baseline"][name] == pytest.approx(value, rel=1e-12)
    for name, rel in table["variants"].items():
        rundir = RESULTS / rel
        for key, value in recomputed(rundir).items():
            assert table["statistics"][key][name]["value"] == pytest.approx(value, rel=1e-12)
        again = records.energy_budget(records.read_energy(rundir), table["energy"][name]["length_m"])
        assert again["max_residual_over_input"] <= 1e-4
        for term, value in table["energy"][name]["per_metre_J_per_m"].items():
            assert again["per_metre_J_per_m"][term] == pytest.approx(value, rel=1e-9, abs=1e-9)
