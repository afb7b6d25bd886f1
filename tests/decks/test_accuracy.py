"""make accuracy at its smoke size: every table and figure is produced, and the observed orders
match the ones the schemes predict (velocity Verlet 2, the drag update's full-step velocity 2,
an undamped impact 2, a damped one 1, the lumped weight of a cantilever 1, the square lattice's
plate bias 0) within 0.5, the hexagonal plate's (a/l)^2 ln(l/a) within 1 of 2, and the two
fixed points of the scheme (a floating sphere, terminal velocity) are exact at every step."""

import json

import pytest

from icedem.accuracy import __main__ as accuracy

# case: (predicted order, tolerance); None: exact, no error above round-off
PREDICTED = {"bending_period": (2.0, 0.5), "torsion_period": (2.0, 0.5),
             "heave_period": (2.0, 0.5), "coast_down": (2.0, 0.5),
             "restitution_zeta0": (2.0, 0.5), "restitution_zeta0.6": (1.0, 0.5),
             "breaking_stretch": (1.0, 0.5), "cantilever_weight": (1.0, 0.5),
             "plate_hexagonal": (2.0, 1.0), "plate_square": (0.0, 0.5),
             "floating_draft": (None, 0.0), "terminal_velocity": (None, 0.0)}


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
        assert len(rows) == len(r["points"]) + 1 >= 4
        assert f"## {r['case']}" in page
    # the time steps span 30x or more; resolutions (static cases: no step) 2x or more
    for r in results:
        settings = [p["setting"] for p in r["points"]]
        assert max(settings) / min(settings) >= (30 if r["critical_s"] > 0 else 2), r["case"]
    assert code == 0


@pytest.mark.parametrize("case", list(PREDICTED))
def test_observed_order_matches_the_scheme(smoke, case):
    _, out = smoke
    r = {r["case"]: r for r in json.loads((out / "accuracy" / "accuracy.json").read_text())}[case]
    order, tolerance = PREDICTED[case]
    assert r["expected_order"] == order
    if order is None:
        assert r["observed_order"] is None and r["max_error"] < 1e-12
    else:
        assert r["observed_order"] == pytest.approx(order, abs=tolerance)


def _points(out, case):
    results = json.loads((out / "accuracy" / "accuracy.json").read_text())
    return {r["case"]: r for r in results}[case]["points"]


def test_cantilever_error_is_the_lumped_weight(smoke):
    """The beam elements are exact for nodal loads, so the cantilever's error is exactly that of
    lumping its weight on N particles: 4/(3N) + 1/(3N^2) (icedem.accuracy.static), to the
    relaxation residue (< 1e-3 of it)."""
    for p in _points(smoke[1], "cantilever_weight"):
        n = round(1 / p["setting"])
        assert p["error"] == pytest.approx(4 / (3 * n) + 1 / (3 * n * n), rel=1e-3)


def test_hexagonal_plate_converges_and_square_does_not(smoke):
    """The hexagonal lattice's point-load deflection approaches the thin plate's as a/l falls,
    within 0.3 % from a/l = 2/3; the square lattice's stays 4-5 % off (its twisting stiffness is
    not D's)."""
    hexagonal = sorted(_points(smoke[1], "plate_hexagonal"), key=lambda p: -p["setting"])
    errors = [p["error"] for p in hexagonal]
    assert errors == sorted(errors, reverse=True) and errors[0] < 3e-3
    square = [p["error"] for p in _points(smoke[1], "plate_square")]
    assert min(square) > 0.03 and max(square) < 0.06
