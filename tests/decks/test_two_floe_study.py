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
    assert doc["fits"] and doc["fits_first"], "no resolution has three thicknesses"
    fits = [(n, fit, "F_peak") for n, fit in doc["fits"].items()]
    fits += [(n, fit, "F_first") for n, fit in doc["fits_first"].items()]
    for n, fit, force in fits:
        at = [r for r in rows if int(r["nlayers"]) == int(n)]
        x = np.log([float(r["h"]) for r in at])
        y = np.log([float(r[force]) for r in at])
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


def test_accuracy_table_recomputed_from_the_committed_curves():
    """accuracy.csv: each run's peak-force error and the L2 error of its force-displacement
    curve against the series' finest run, recomputed from the curves kept in result.json;
    the reference's own errors are zero, and each row carries its run's wall time. The damping
    series is against the deck's damping ratios (its last row, the 4-row run at dt)."""
    with open(STUDY / "accuracy.csv") as fh:
        rows = list(csv.DictReader(fh))
    tags = {"dt": "", "dt/2": "_dt2", "dt/4": "_dt4", "deck's": "",
            **{name: "_" + name.replace("/", "").replace(" ", "") for name in two_floe_study.DAMPING}}
    assert {r["series"] for r in rows} <= {"time step", "resolution", "damping"}
    for r in rows:
        n = int(r["nlayers"])
        if r["series"] == "resolution":
            tag, ref_n, ref_tag = "", int(r["reference"].split()[0]), ""
        else:
            # "dt/2 (4 rows)", "zeta_b x2 (4 rows)", "deck's damping (4 rows)": the setting before " ("
            setting, ref_setting = r["setting"].split(" (")[0], r["reference"].split(" (")[0]
            tag = tags[setting] if setting in tags else tags[setting.split()[0]]
            ref_tag = tags[ref_setting] if ref_setting in tags else tags[ref_setting.split()[0]]
            ref_n = int(r["reference"].split(" (")[1].split()[0])
        ref = r["reference"]
        run = json.loads((two_floe_study.case_dir(STUDY, float(r["h"]), n, tag) / "result.json").read_text())
        refrun = json.loads((two_floe_study.case_dir(STUDY, float(r["h"]), ref_n, ref_tag)
                             / "result.json").read_text())
        f, fr = np.asarray(run["curve_F"]), np.asarray(refrun["curve_F"])
        assert float(r["err_L2"]) == pytest.approx(math.sqrt(np.mean((f - fr) ** 2) / np.mean(fr ** 2)),
                                                   rel=1e-9, abs=1e-15)
        assert float(r["err_peak"]) == pytest.approx(abs(run["F_peak"] / refrun["F_peak"] - 1),
                                                     rel=1e-9, abs=1e-15)
        assert float(r["err_first"]) == pytest.approx(abs(run["F_first"] / refrun["F_first"] - 1),
                                                      rel=1e-9, abs=1e-15)
        assert float(r["wall_s"]) == pytest.approx(run["wall_s"]) and float(r["wall_s"]) > 0
        if r["setting"] == ref:
            assert float(r["err_L2"]) == 0.0 and float(r["err_peak"]) == 0.0
    # every series has its reference and at least one coarser setting
    for series in {r["series"] for r in rows}:
        at = [r for r in rows if r["series"] == series]
        assert len(at) >= 2 and at[-1]["setting"] == at[-1]["reference"]


def test_fixed_size_series_groups_by_particle_size_and_fits_known_laws(tmp_path):
    """Runs whose forces follow F_first = 100 h^1.5 and F_peak = 200 h at every particle size:
    grouped by the row spacing h / rows (four sizes, two with fewer than three thicknesses and so no fit), with
    the exponents recovered exactly; a check's run (h1.5_dt2) stays out."""
    cases = [(0.5, 4), (1.0, 8), (0.75, 6), (1.0, 4), (1.5, 6), (2.0, 8), (2.0, 4), (3.0, 6)]
    for h, n in cases + [(1.5, 4)]:
        d = two_floe_study.case_dir(tmp_path, h, n)
        d.mkdir(parents=True)
        (d / "result.json").write_text(json.dumps({"F_first": 100 * h ** 1.5, "F_peak": 200 * h}))
    check = two_floe_study.case_dir(tmp_path, 1.5, 6, "_dt2")
    check.mkdir(parents=True)
    (check / "result.json").write_text(json.dumps({"F_first": 1e9, "F_peak": 1e9}))
    series = two_floe_study.fixed_size_series(tmp_path)
    assert [s["row_spacing"] for s in series] == [0.125, 0.25]          # 0.375 and 0.5 have fewer than three
    assert [p["h"] for p in series[1]["runs"]] == [1.0, 1.5, 2.0]
    for s in series:
        assert s["fit_first"]["exponent"] == pytest.approx(1.5, abs=1e-12)
        assert s["fit_peak"]["exponent"] == pytest.approx(1.0, abs=1e-12)


def test_committed_fixed_size_fits_are_those_of_the_committed_runs():
    """fixed_size.json recomputed from the committed result.json files."""
    committed = json.loads((STUDY / "fixed_size.json").read_text())
    again = two_floe_study.fixed_size_series(STUDY)
    assert [s["row_spacing"] for s in again] == [s["row_spacing"] for s in committed]
    for c, a in zip(committed, again):
        for key in ("fit_first", "fit_peak"):
            for field in ("exponent", "exponent_lo", "exponent_hi", "prefactor"):
                assert a[key][field] == pytest.approx(c[key][field], rel=1e-12)
