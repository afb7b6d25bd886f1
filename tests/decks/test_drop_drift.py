"""input_decks/drop_drift at a tiny size (50 s instead of 300 s), with its post-processing (python -m icedem.drop_drift)."""

import math

import pytest
from scipy.optimize import brentq

from icedem import drop_drift


def test_drop_drift_small(tmp_path):
    assert drop_drift.main(["--steps", "5000", "--out", str(tmp_path)]) == 0
    for name in ("log.lammps", "drop_drift.dump", "drop_drift.png", "drop_drift.log"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert (tmp_path / "drop_drift.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    log = (tmp_path / "log.lammps").read_text()
    assert "ERROR" not in log

    _, _, _, want, rows = drop_drift.analyse(tmp_path, dict(drop_drift.DEFAULTS))
    assert [round(r["radius"], 6) for r in rows] == [0.5, 1.0, 1.5, 2.0]
    for row, h in zip(rows, want):
        r = row["radius"]
        # the post-processing's draft against an independent root of rho_w V_cap(h) = rho_i V
        cap = lambda x: math.pi * x * x * (3 * r - x) / 3 - 917 / 1025 * 4 / 3 * math.pi * r ** 3
        assert h == pytest.approx(brentq(cap, 0, 2 * r, xtol=1e-14), rel=1e-10)
        # after 50 s the heave still rings by a few % (quadratic drag damps small swings slowly,
        # see the full run in README.md), but its mean over the last 10 s sits within 1 % of the draft
        assert abs(row["draft_err_late_mean"]) < 0.01
        # carried up to the current, never past it
        assert 0.98 < row["drift_over_current"] and row["drift_max_over_current"] < 1.0
