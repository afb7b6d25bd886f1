"""The floe-scale deck (input_decks/floe_scale_2d), its field generator and its driver."""

import json

import numpy as np
import pytest

from decks_util import FLOE_SCALE_STYLES, require_styles, run_deck_file
from icedem import env, floe_scale
from icedem import floe_scale_field as fsf
from icedem.analysis import fit as fitmod

TINY_FIELD = {"Lx": 500.0, "Ly": 500.0, "concentration": 0.7}
TINY = {"strain": 0.15, "nout": 100, "ndump": 1000}


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory):
    return fsf.write_data(fsf.make_field(fsf.FieldSpec(seed=3, **TINY_FIELD)),
                          tmp_path_factory.mktemp("field") / "field.data")


@pytest.mark.parametrize("name,value,text", [
    ("K_Ic", -1.0, "K_Ic must be > 0"), ("rate", 0.0, "strain rate must be > 0"),
    ("width", 0.0, "contact width must be > 0 m"), ("failure", "soft", "failure must be weaken, cap or none")])
def test_bad_deck_variable_stops_before_the_run(tmp_path, name, value, text):
    proc, log = run_deck_file(floe_scale.DECK, tmp_path, {name: value})
    assert proc.returncode != 0
    assert f"ERROR: floe_scale_2d: {text}" in log
    assert "Created" not in log and "Reading data file" not in log


def test_missing_or_malformed_parameter_file_stops(tmp_path, capsys):
    assert floe_scale.main(["--params", str(tmp_path / "nope.json"), "--out", str(tmp_path)]) == 2
    assert "does not exist" in capsys.readouterr().err
    (tmp_path / "bad.json").write_text('{"format": "icedem-kic-1", "K_Ic": "big"}')
    assert floe_scale.main(["--params", str(tmp_path / "bad.json"), "--out", str(tmp_path)]) == 2
    assert "K_Ic must be a number > 0" in capsys.readouterr().err
    assert not any(tmp_path.glob("seed*"))  # no run started


def test_parameter_file_feeds_kic(tmp_path):
    path = fitmod.write_params(tmp_path / "k.json", fitmod.fit_kic([1.0, 2.0], [3e5, 3e5 * 2 ** 1.5]))
    assert floe_scale.resolve_kic(path) == pytest.approx(3e5)
    assert floe_scale.resolve_kic(None, kic=1.5e5) == 1.5e5


def test_chord_width_is_self_consistent():
    """W0 is the lens chord 2 sqrt(2 R* delta_f) at the failure overlap delta_f = K W0 sqrt(h)/E."""
    spec = fsf.FieldSpec()
    kic, E = 8.9e5, 5e7
    w = floe_scale.chord_width(kic, E, spec)
    rstar = 0.25 * (spec.rmin + spec.rmax)
    h = spec.hmin + (spec.hmax - spec.hmin) / 3
    assert w == pytest.approx(2 * np.sqrt(2 * rstar * kic * w * np.sqrt(h) / E), rel=1e-12)
    # another exponent n: delta_f = K W h^(n-1)/E
    w = floe_scale.chord_width(kic, E, spec, 1.15)
    assert w == pytest.approx(2 * np.sqrt(2 * rstar * kic * w * h ** 0.15 / E), rel=1e-12)


def test_field_is_irregular_and_does_not_overlap():
    f = fsf.make_field(fsf.FieldSpec(seed=5, Lx=1200.0, Ly=1200.0))
    floes = f.floes
    xy, r = f.xy[floes], f.radius[floes]
    d = xy[:, None, :] - xy[None, :, :]
    d[..., 0] -= 1200.0 * np.round(d[..., 0] / 1200.0)
    dist = np.hypot(d[..., 0], d[..., 1]) + np.eye(len(r)) * 1e9
    gap = (dist - r[:, None] - r[None, :]) / np.minimum(r[:, None], r[None, :])
    assert gap.min() > -1e-3    # the generator's tolerance: overlaps below 1e-3 of the smaller radius
    assert 0.7 < fsf.concentration(f) < 0.82
    # no lattice: the nearest-neighbour directions spread over all angles (a hexagonal packing
    # would put them at 60 degree multiples, with 6-fold order |<exp(6 i theta)>| near 1); for
    # random directions the order is of size 1/sqrt(N): below 4/sqrt(N)
    k = np.argmin(dist, axis=1)
    theta = np.arctan2(d[np.arange(len(r)), k, 1], d[np.arange(len(r)), k, 0])
    assert abs(np.mean(np.exp(6j * theta))) < 4 / np.sqrt(len(r))
    # one seed, one field
    g = fsf.make_field(fsf.FieldSpec(seed=5, Lx=1200.0, Ly=1200.0))
    assert np.array_equal(f.xy, g.xy) and np.array_equal(f.radius, g.radius)


@pytest.fixture(scope="module")
def tiny_runs(tiny_data, tmp_path_factory):
    require_styles(*FLOE_SCALE_STYLES)
    out = tmp_path_factory.mktemp("runs")
    runs = {np_: floe_scale.run(out / f"np{np_}", dict(TINY, data=tiny_data), nprocs=np_) for np_ in (1, 2)}
    runs["cap"] = floe_scale.run(out / "cap", dict(TINY, data=tiny_data, failure="cap"))
    return runs


def _atoms(data_file):
    """id -> (type, diameter-free radius from the Atoms section, thickness) of a write_data file."""
    text = data_file.read_text().splitlines()
    k = next(i for i, line in enumerate(text) if line.startswith("Atoms"))
    rows = []
    for line in text[k + 2:]:
        if not line.strip():
            break
        rows.append([float(v) for v in line.split()[:7]])
    rows = np.array(sorted(rows))
    return rows[:, 0], rows[:, 1], rows[:, 2]


def test_floe_sizes_are_the_same_on_one_and_two_ranks(tiny_runs):
    a = _atoms(tiny_runs[1] / "initial.data")
    b = _atoms(tiny_runs[2] / "initial.data")
    assert len(a[0]) > 30
    for x, y in zip(a, b):
        assert np.array_equal(x, y)    # ids, types and diameters, bit for bit
    ra = floe_scale.read_record(tiny_runs[1] / "record.dat")
    rb = floe_scale.read_record(tiny_runs[2] / "record.dat")
    assert len(ra["step"]) == len(rb["step"]) > 3
    assert ra["strain"][-1] == pytest.approx(TINY["strain"], rel=0.02)


def test_wall_contacts_never_fail_and_walls_keep_their_size(tiny_runs):
    from icedem.analysis import localisation as loc

    for key in (1, "cap"):
        frames = loc.read_dump(tiny_runs[key] / "dump.lammpstrj")
        contacts = loc.read_contacts(tiny_runs[key] / "contacts.dump")
        walls = set(frames[0]["id"][frames[0]["type"] == 2].tolist())
        on_wall = np.concatenate([c[np.isin(c[:, 0], list(walls)) | np.isin(c[:, 1], list(walls))]
                                  for c in contacts.values()])
        floe_floe = np.concatenate([c[~(np.isin(c[:, 0], list(walls)) | np.isin(c[:, 1], list(walls)))]
                                    for c in contacts.values()])
        assert len(on_wall) > 20 and np.all(on_wall[:, 2] == 0), "a wall contact failed"
        assert np.any(floe_floe[:, 2] > 0), "no floe contact failed: the test shows nothing"
        w0, w1 = frames[0]["type"] == 2, frames[-1]["type"] == 2
        assert np.array_equal(frames[0]["radius"][w0], frames[-1]["radius"][w1])
        assert np.array_equal(frames[0]["thickness"][w0], frames[-1]["thickness"][w1])


def test_volume_conserved_with_ridging(tiny_runs):
    for key in (1, 2, "cap"):
        rec = floe_scale.read_record(tiny_runs[key] / "record.dat")
        assert rec["nfailed"][-1] > 0
        # volume-conserving ridging moves plan area into thickness: sum(pi r^2 h) changes by
        # round-off only (1e-10 relative)
        assert np.max(np.abs(rec["dvol_rel"])) < 1e-10


def test_driver_runs_measures_and_decides(tmp_path, tiny_data):
    require_styles(*FLOE_SCALE_STYLES)
    args = ["--kic", "8.9e5", "--out", str(tmp_path), "--seeds", "1", "2", "--widths", "1"]
    for k, v in TINY_FIELD.items():
        args += ["--field", f"{k}={v}"]
    for k, v in TINY.items():
        args += ["--var", f"{k}={v}"]
    assert floe_scale.main(args) == 0
    for name in ("measures.png", "field.png", "stress_overlap.png", "runs.csv", "decision.json", "results.md"):
        assert (tmp_path / name).stat().st_size > 0, name
    rows = floe_scale.read_csv(tmp_path / "runs.csv")
    assert {(r["failure"], r["window"]) for r in rows} == {(f, w) for f in floe_scale.FAILURES for w in "AB"}
    none = [r for r in rows if r["failure"] == "none"]
    assert all(r["nfailed"] == 0 and r["ridge_top10_share"] is None for r in none)
    weak = [r for r in rows if r["failure"] == "weaken"]
    assert all(r["nfailed"] > 0 and r["max_abs_dvol_rel"] < 1e-10 for r in weak)
    # window A ends where the no-failure control is still valid
    assert all(r["valid"] == 1 for r in none if r["window"] == "A")
    doc = json.loads((tmp_path / "decision.json").read_text())
    assert set(doc["decision"]) == {"1"}
    # two seeds: below the rule's five, so the width is not decided and nothing is shown
    assert doc["decision"]["1"]["decided"] is False and doc["decision"]["1"]["shown"] is False
    assert "not decided (2 < 5 seeds)" in (tmp_path / "results.md").read_text()
    # rerunning resumes: every run is found done, and the decision is recomputed identically
    assert floe_scale.main(args) == 0
    assert json.loads((tmp_path / "decision.json").read_text())["decision"] == doc["decision"]
    # --no-run analyses what exists: a width never run gets no rows and starts no run
    more = list(args)
    more[more.index("--widths") + 1] += " 3"
    assert floe_scale.main(" ".join(more).split() + ["--no-run"]) == 0
    assert not any(tmp_path.glob("seed*/*_w3"))
    assert {r["width_factor"] for r in floe_scale.read_csv(tmp_path / "runs.csv")} == {1.0}
    assert json.loads((tmp_path / "decision.json").read_text())["decision"] == doc["decision"]


# ---------------------------------------------------------------- committed study
RESULTS = env.ROOT / "input_decks" / "floe_scale_2d" / "results"


@pytest.mark.skipif(not (RESULTS / "runs.csv").exists(), reason="no committed study")
def test_committed_decision_follows_from_committed_csv():
    rows = floe_scale.read_csv(RESULTS / "runs.csv")
    doc = json.loads((RESULTS / "decision.json").read_text())
    again = floe_scale.decision(rows)
    assert set(again) == set(doc["decision"])
    for w, d in again.items():
        ref = doc["decision"][w]
        assert d["shown"] == ref["shown"] and d["decided"] == ref["decided"]
        for control in ("cap", "none"):
            assert d[control]["passed"] == ref[control]["passed"]
            for m, r in d[control]["measures"].items():
                assert r["localising_difference"] == pytest.approx(
                    ref[control]["measures"][m]["localising_difference"], rel=1e-9, abs=1e-12)
    # the study's contact width W0 is decided (at least 5 seeds); other widths are a subset of
    # the README's 0.3, 3 and 10 (the README says which were run with how many seeds)
    assert again["1"]["decided"]
    assert {r["width_factor"] for r in rows} <= {0.3, 1.0, 3.0, 10.0}
    # every control used by the decision is valid in its window (largest intact overlap <= 5 % r)
    for r in rows:
        if (r["failure"], r["window"]) in (("cap", "B"), ("none", "A")):
            assert r["valid"] == 1 and r["intact_overlap_max"] <= floe_scale.OVERLAP_BOUND
    # the README quotes the decision of each width as the CSV gives it
    readme = (RESULTS.parent / "README.md").read_text()
    for w, d in again.items():
        line = f"| x{w} | {floe_scale.verdict(d)} | {d['cap']['passed']} of " \
               f"{len(d['cap']['measures'])} | {d['none']['passed']} of {len(d['none']['measures'])} |"
        assert line in readme, line


def test_window_a_ends_before_the_first_invalid_frame():
    ov = np.array([[0, 0, 0.001], [10, 0, 0.01], [20, 0, 0.04], [30, 0, 0.06], [40, 0, 0.03]])
    assert floe_scale.valid_end(ov, 10) == 20      # 30 is beyond 5 % of r; 40 does not count
    assert floe_scale.valid_end(ov[:3], 10) == 20  # valid to the end
    assert floe_scale.valid_end(ov, 30) == 30      # invalid at once: the window is empty


def test_readme_parameter_list_is_the_decks():
    """Every deck variable is listed in the README's parameter section with the deck's default."""
    import re

    from icedem import deck

    readme = (env.ROOT / "input_decks" / "floe_scale_2d" / "README.md").read_text()
    section = readme[readme.index("## Parameters"):readme.index("## How to run")]
    for name, value in deck.defaults("floe_scale_2d").items():
        if isinstance(value, float):
            m = re.search(rf"`{name}`\s+([-+0-9.e]+)", section)
            assert m, name
            assert float(m.group(1)) == pytest.approx(value, rel=1e-12), name
        else:
            assert re.search(rf"`{name}`\s+(\([^)]*default\s+)?`?{re.escape(value)}`?", section), name
