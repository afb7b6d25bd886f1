"""make accuracy at its smoke size: every table and figure is produced, and the observed orders
match the ones the schemes predict (velocity Verlet 2, the drag update's full-step velocity 2,
an undamped impact 2, a damped one 1) within 0.5."""

import json

import pytest

from icedem.accuracy import __main__ as accuracy

PREDICTED = {"bending_period": 2.0, "torsion_period": 2.0, "heave_period": 2.0,
             "coast_down": 2.0, "restitution_zeta0": 2.0, "restitution_zeta0.6": 1.0,
             "breaking_stretch": 1.0}


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    out = tmp_path_factory.mktemp("accuracy")
    code = accuracy.main(["--size", "smoke", "--out", str(out), "--work", str(out / "runs")])
    return code, out


def test_smoke_writes_every_table_and_figure(smoke):
    code, out = smoke
    results = json.loads((out / "accuracy" / "accuracy.json").read_text())
    assert {r["case"] for r in results} == set(PREDICTED)
    page = (out / "accuracy.md").read_text()
    for r in results:
        assert (out / "accuracy" / f"{r['case']}.png").read_bytes()[:4] == b"\x89PNG"
        rows = (out / "accuracy" / f"{r['case']}.csv").read_text().splitlines()
        assert len(rows) == len(r["points"]) + 1 >= 5
        assert f"## {r['case']}" in page
    # the time steps span 30x or more
    assert all(max(p["setting"] for p in r["points"]) / min(p["setting"] for p in r["points"])
               >= 30 for r in results)
    assert code == 0


@pytest.mark.parametrize("case", list(PREDICTED))
def test_observed_order_matches_the_scheme(smoke, case):
    _, out = smoke
    r = {r["case"]: r for r in json.loads((out / "accuracy" / "accuracy.json").read_text())}[case]
    assert r["expected_order"] == PREDICTED[case]
    assert r["observed_order"] == pytest.approx(PREDICTED[case], abs=0.5)
