"""input_decks/ridge_3d/in.repose, the tilting-bed test of the ridge rubble's slope angles, and
its reader icedem.ridge.repose: the log and record parsers on known text, a small bed at two
rolling resistances, and the deck's input checks."""

import pytest

from icedem import deck
from icedem.ridge import repose

SMALL_BED = {"nx": 4, "ny": 3, "layers": 3, "tilt_rate": 2.0}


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
