"""The committed two-floe resolution study (input_decks/two_floe_2d/results/study): its fits,
intervals, tolerance verdicts and overlaps, recomputed from the committed table."""

import csv
import json
import math

import numpy as np
import pytest
from scipy import stats

from icedem import env, two_floe, two_floe_study

STUDY = env.ROOT / "input_decks" / "two_floe_2d" / "results" / "study"


@pytest.fixture(scope="module")
def committed():
    with open(STUDY / "study.csv") as fh:
        rows = list(csv.DictReader(fh))
    return rows, json.loads((STUDY / "fits.json").read_text())


def test_fitted_exponents_and_intervals_from_the_committed_table(committed):
    """Least squares of log F on log h, by hand: slope b = Sxy/Sxx, s^2 = SSR/(n - 2),
    se(b) = s/sqrt(Sxx), se(log A) = s sqrt(1/n + mean^2/Sxx), 95 % = t(0.975, n - 2) se."""
    rows, doc = committed
    assert doc["fits"], "no resolution has three thicknesses"
    for n, fit in doc["fits"].items():
        at = [r for r in rows if int(r["nlayers"]) == int(n)]
        x = np.log([float(r["h"]) for r in at])
        y = np.log([float(r["F_peak"]) for r in at])
        m = len(x)
        sxx = np.sum((x - x.mean()) ** 2)
        b = np.sum((x - x.mean()) * (y - y.mean())) / sxx
        loga = y.mean() - b * x.mean()
        s = math.sqrt(np.sum((y - loga - b * x) ** 2) / (m - 2))
        t = stats.t.ppf(0.975, m - 2)
        assert fit["n"] == m
        assert fit["exponent"] == pytest.approx(b, rel=1e-9)
        assert fit["exponent_hi"] - fit["exponent"] == pytest.approx(t * s / math.sqrt(sxx), rel=1e-9)
        assert fit["prefactor"] == pytest.approx(math.exp(loga), rel=1e-9)
        half = t * s * math.sqrt(1.0 / m + x.mean() ** 2 / sxx)
        assert fit["prefactor_hi"] == pytest.approx(math.exp(loga + half), rel=1e-9)


def test_resolution_verdicts_from_the_committed_table(committed):
    rows, doc = committed
    tol = two_floe_study.TOLERANCE["resolution"]
    assert doc["tolerance"]["resolution"] == tol
    for v in doc["resolution"]:
        at = sorted((r for r in rows if float(r["h"]) == v["h"]), key=lambda r: int(r["nlayers"]))
        change = float(at[-1]["F_peak"]) / float(at[-2]["F_peak"]) - 1.0
        assert v["change"] == pytest.approx(change, rel=1e-9)
        assert v["holds"] == (abs(change) < tol)
    assert doc["converged"] == bool(doc["resolution"] and doc["checks"] and
                                    all(x["holds"] for x in doc["resolution"] + doc["checks"]))


def test_every_committed_run_stays_below_the_overlap_bound_and_is_long_enough(committed):
    rows, _ = committed
    for r in rows:
        assert 0 < float(r["overlap_max_r"]) < float(r["overlap_bound_r"]), r["h"]
        # floes at least 3 flexural lengths long, with the measured D (to the column rounding)
        assert float(r["Lf_over_ell"]) > 3.0 * (1 - 0.01), r["h"]
        D = float(r["D"])
        assert float(r["F_buckle"]) == pytest.approx(2 * math.sqrt(1025 * 9.81 * D), rel=1e-9)
        assert float(r["ell"]) == pytest.approx(two_floe.flexural_length(D, 1025, 9.81), rel=1e-9)
