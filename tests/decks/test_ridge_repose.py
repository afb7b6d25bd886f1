"""input_decks/ridge_3d/in.repose, the tilting-bed test of the ridge rubble's slope angles, and
its reader icedem.ridge.repose: the log and record parsers on known text, a small bed at two
rolling resistances, and the deck's input checks."""

from pathlib import Path

import pytest

from icedem import deck
from icedem.ridge import repose

# a 3-diameter bed tilted fast, at 4x the deck's step (a quarter of the cost): that step moves
# the mean theta_start of three beds by at most 3 degrees (results/repose/check_dt_2e-4 against
# results/repose), small against the 21-degree rise between mu_r = 0 and 0.3 asserted below
SMALL_BED = {"nx": 4, "ny": 3, "layers": 3, "tilt_rate": 2.0, "dt": 2e-4}


def test_parse_log_reads_the_angles_and_the_wall_time():
    text = ("repose: avalanche at theta_start = 28.431 degrees\n"
            "repose: done, theta_start 28.431 theta_stop 22.083 degrees, "
            "largest overlap 0.114 of the smaller radius, plastic contacts 31\n"
            "Total wall time: 0:02:05\n")
    got = repose.parse_log(text)
    assert got == {"theta_start": 28.431, "theta_stop": 22.083, "overlap": 0.114,
                   "plastic_contacts": 31.0, "wall_s": 125.0}
    none = repose.parse_log("repose: done, no flow up to theta_max = 60.0 degrees\n")
    assert none["theta_start"] is None and none["theta_max"] == 60.0
    with pytest.raises(ValueError, match="did not finish"):
        repose.parse_log("repose: avalanche at theta_start = 21.2 degrees\n")


def test_read_tilt_keeps_the_last_row_of_a_repeated_time(tmp_path):
    """fix print writes again at the next run's setup: the later row of a time wins."""
    path = tmp_path / "repose_tilt.txt"
    path.write_text("# t theta v ke\n0.0 0.0 0.0 1.0\n0.5 0.25 0.001 2.0\n0.5 0.25 0.002 3.0\n1.0 0.5 0.003 4.0\n")
    rows = repose.read_tilt(path)
    assert rows[:, 0].tolist() == [0.0, 0.5, 1.0]
    assert rows[1, 2] == 0.002


def test_first_slip_is_the_first_motion_on_the_way_up(tmp_path):
    """A slip at 18 degrees that re-arrests comes before the avalanche; motion on the way back
    down does not count."""
    import numpy as np
    tilt = np.array([[0, 10, 0.001, 0], [1, 18, 0.05, 0], [2, 19, 0.001, 0], [3, 25, 0.5, 0],
                     [4, 24, 0.04, 0]], dtype=float)
    assert repose.first_slip(tilt, 0.03) == 18.0
    assert repose.first_slip(tilt[[0, 2]], 0.03) is None


def test_creep_is_the_mean_speed_while_tilting_up_through_its_range():
    import numpy as np
    tilt = np.array([[0, 5, 9.0, 0], [1, 6, 1.0, 0], [2, 8, 3.0, 0], [3, 10, 9.0, 0], [4, 7, 9.0, 0]],
                    dtype=float)
    assert repose.creep_speed(tilt) == 2.0          # the rows at 6 and 8 degrees on the way up
    with pytest.raises(ValueError, match="never rises through"):
        repose.creep_speed(tilt, 20.0, 30.0)


@pytest.fixture(scope="module")
def small_beds(tmp_path_factory):
    root = tmp_path_factory.mktemp("repose")
    return {mu_r: repose.run_tilt(root / f"mu_r{mu_r}", {**SMALL_BED, "mu_r": mu_r}) for mu_r in (0.0, 0.3)}


def test_rolling_resistance_steepens_the_bed(small_beds):
    """Rolling resistance raises the angle a sphere bed holds (Zhou et al. 1999, Physica A 269:
    the repose angle grows with mu_r). On this 3-diameter bed, tilted fast, the avalanche angle
    rises from 35 to 56 degrees between mu_r = 0 and 0.3 (a run read by hand): 5 degrees is far
    below that rise and above the spread between random beds (results/repose/repose.json)."""
    free, rolling = small_beds[0.0], small_beds[0.3]
    assert rolling["theta_start"] > free["theta_start"] + 5.0
    for bed in (free, rolling):
        # frictional spheres stand above 10 degrees and avalanche before 60; a flowing bed
        # stops below the angle at which it started (the hysteresis of granular slopes)
        assert 10.0 < bed["theta_start"] < 60.0
        assert bed["theta_stop"] < bed["theta_start"]
        assert bed["overlap"] < 0.2          # ice/contact's bound that fix ice/guard enforces


@pytest.mark.parametrize("bad, message", [
    ({"nx": 1}, "nx >= 2"),
    ({"tilt_rate": 0}, "tilt_rate, t_rain and dt must be positive"),
    ({"v_start": 0.01}, "v_start > v_stop > 0"),
    ({"theta0": 70, "theta_max": 60}, "theta0 < theta_max"),
])
def test_bad_input_gets_a_clear_error(tmp_path, bad, message):
    result = deck.run(repose.DECK, tmp_path, {**SMALL_BED, **bad}, check=False)
    # the printed error, not the deck's echo of its own check (which holds the same words)
    printed = [ln for ln in result.log.splitlines() if ln.startswith("ERROR: repose:")]
    assert result.returncode != 0
    assert printed and message in printed[0]
    assert not (tmp_path / "repose_tilt.txt").exists()


REPOSE_RESULTS = Path(__file__).resolve().parents[2] / "input_decks" / "ridge_3d" / "results" / "repose"


@pytest.mark.parametrize("table_path", sorted(REPOSE_RESULTS.glob("**/repose.json")),
                         ids=lambda p: str(p.parent.relative_to(REPOSE_RESULTS)))
def test_committed_angles_follow_from_the_committed_tilt_records(table_path):
    """Every committed repose.json (the study and its checks) against its committed tilt
    records: the record (every 0.05 s) reaches its highest tilt within one record interval
    (0.025 degrees at 0.5 degrees/s) before the avalanche halts the tilt, and ends within one
    interval of theta_stop; the first slip, the creep and the per-mu_r summary are recomputed
    exactly. A bed tilted only to theta_max without flowing has no angles, only its creep."""
    import json

    table = json.loads(table_path.read_text())
    rate = float(table["variables"].get("tilt_rate", deck.defaults(repose.DECK)["tilt_rate"]))
    step = rate * 0.05 + 1e-9
    for run in table["runs"]:
        tilt = repose.read_tilt(table_path.parent / f"mu_r{run['mu_r']:g}_s{run['seed']}" / "repose_tilt.txt")
        assert repose.creep_speed(tilt) == run["creep_m_per_s"]
        if run["theta_start"] is None:
            assert tilt[:, 2].max() < run["v_start"]
            continue
        assert 0.0 <= run["theta_start"] - tilt[:, 1].max() <= step
        assert abs(tilt[-1, 1] - run["theta_stop"]) <= step
        assert repose.first_slip(tilt, run["v_stop"]) == run["first_slip"]
    assert repose.summarise(table["runs"]) == table["per_mu_r"]
