"""make accuracy at its smoke size: every table and figure is produced, and the observed orders
match the ones the schemes predict (velocity Verlet 2, the drag update's full-step velocity 2,
an undamped impact 2, a damped one 1, the lumped weight of a cantilever 1, the square lattice's
plate bias 0) within 0.5, the hexagonal plate's (a/l)^2 ln(l/a) within 1 of 2, and the two
fixed points of the scheme (a floating sphere, terminal velocity) are exact at every step."""

import json

import pytest

from icedem import env

from icedem.accuracy import __main__ as accuracy
from icedem.accuracy import recommend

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
    # the closing section: a row per deck
    assert "## Recommended settings" in page
    for name in recommend.DECKS:
        assert f"| {name} |" in page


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


def test_contact_factor_conversion_is_the_styles_own_limit(tmp_path):
    """Without damping the contact style's limit is its tangential mode's, 2/omega_t with
    omega_t^2 = 3.5 (k_t/k_n) omega_n^2 (docs/pair_ice_contact.md), so the ratio to 2/omega_n
    is 1/sqrt(3.5 k_t/k_n), k_t/k_n = 2(1 - nu)/(2 - nu); damping only shortens it."""
    nu = 0.3
    assert recommend.contact_limit_ratio(0.0, tmp_path) == pytest.approx(
        1 / (3.5 * 2 * (1 - nu) / (2 - nu)) ** 0.5, rel=1e-12)
    assert recommend.contact_limit_ratio(0.3, tmp_path) < recommend.contact_limit_ratio(0.0, tmp_path)
    names = ["restitution_zeta0", "restitution_zeta0.3", "restitution_zeta0.6", "heave_period"]
    assert recommend.restitution_case(0.3, names) == "restitution_zeta0.3"
    assert recommend.restitution_case(0.25, names) == "restitution_zeta0.3"
    assert recommend.restitution_case(0.0, names) == "restitution_zeta0"
    with pytest.raises(ValueError):
        recommend.restitution_case(0.7, names)


def test_every_left_out_term_edits_the_deck():
    """Each variant of the feature table (icedem.accuracy.features) changes the ridge deck's
    text or variables, and the full model switches on the terms the deck leaves off: a deck
    edit that stopped matching would make a variant the full model in silence (it raises)."""
    from icedem.accuracy import features
    full = features.full_text()
    assert full != (env.ROOT / "input_decks" / "ridge_3d" / "in.ridge_3d").read_text()
    for term in features.TERMS:
        variant = features.variant_text(term)
        assert variant != full or term.variables, term.name


def test_the_ridge_time_step_table_is_rendered_from_its_check(tmp_path):
    """docs/accuracy.md's ridge rows come from timestep_check.json: each statistic's means, its
    relative change and its change over the spread; without the file it says so. With a dt/4
    reference: each step's mean on its realisations, its change from dt/4 and over the spread,
    the steps' costs and the cheapest step per target."""
    missing = recommend.ridge_timestep_lines(tmp_path / "none.json")
    assert len(missing) == 1 and "not measured" in missing[0]
    check = {"window": [5.0, 20.0], "runs": ["L10_r1", "L10_r2"], "statistics": {
        "mean_F_per_L": {"dt": {"mean": 4000.0}, "dt/2": {"mean": 4200.0}, "change": 200.0,
                         "relative_change": 0.05, "change_over_spread": 0.4},
        "broken_bonds": {"dt": {"mean": 800.0}, "dt/2": {"mean": 800.0}, "change": 0.0,
                         "relative_change": 0.0, "change_over_spread": None}}}
    path = tmp_path / "timestep_check.json"
    path.write_text(json.dumps(check))
    lines = recommend.ridge_timestep_lines(path)
    assert "δ = 5–20 m" in lines[0] and "L10_r1, L10_r2" in lines[0]
    assert "| mean_F_per_L | 4000 | 4200 | +5.0% | +0.40 |" in lines
    assert "| broken_bonds | 800 | 800 | +0.0% | – |" in lines
    assert not any("dt/4" in line for line in lines)
    # r1 at dt/4 too: 4100 N/m, against 4050 at dt and 4150 at dt/2 on r1, over a spread of 250
    check["quarter_runs"], check["cpu_s"] = ["L10_r1"], {"dt": {"L10_r3": 1000.0}, "dt/2": {}, "dt/4": {"L10_r1": 4000.0}}
    check["cheapest_step_per_target"] = {"0.1": "dt", "0.05": None, "0.01": "unresolved"}
    for key, reference in (("mean_F_per_L", 4100.0), ("broken_bonds", 800.0)):
        check["statistics"][key]["dt/4"] = {"mean": reference, "relative_uncertainty": 0.02 if reference > 1000 else None, "against": {
            label: {"mean_same_runs": reference + shift, "relative_change_from_dt/4": shift / reference,
                    "change_from_dt/4_over_spread": shift / 250.0 if shift else None}
            for label, shift in (("dt", -50.0 if key == "mean_F_per_L" else 0.0),
                                 ("dt/2", 50.0 if key == "mean_F_per_L" else 0.0))}}
    path.write_text(json.dumps(check))
    lines = recommend.ridge_timestep_lines(path)
    assert "| mean_F_per_L | 4100 | 4050 | 4150 | -1.2% (-0.20 spreads) | +1.2% (+0.20 spreads) | 2.0% |" in lines
    assert "| broken_bonds | 800 | 800 | 800 | +0.0% (– spreads) | +0.0% (– spreads) | – |" in lines
    assert any("dt 1000 (L10_r3); dt/2 not timed; dt/4 4000 (L10_r1)" in line for line in lines)
    assert any("10 %: dt; 5 %: neither dt nor dt/2; 1 %: unresolved." in line for line in lines)


def test_the_ridge_variant_tables_are_rendered_from_their_checks(tmp_path):
    """docs/accuracy.md's ridge variant rows (damping, the face's resolution) are the variant
    table of their check (a change of +500 N/m over a spread of 250 N/m reads +2.0 spreads);
    without the file it says so."""
    missing = recommend.ridge_variant_lines(tmp_path / "none.json", "The ridge's damping", "Damping")
    assert len(missing) == 1 and "not measured" in missing[0]
    check = {"window": [5.0, 20.0], "baseline": {"L10_r1": {}, "L10_r2": {}}, "variants": {"half": "d/half"},
             "statistics": {"mean_F_per_L": {"baseline": {"L10_r1": 4000.0, "L10_r2": 4250.0},
                                             "half": {"value": 4500.0, "change_from_same_seed": 500.0,
                                                      "change_over_spread": 2.0}}}}
    path = tmp_path / "damping.json"
    path.write_text(json.dumps(check))
    lines = recommend.ridge_variant_lines(path, "The ridge's damping", "Damping")
    assert lines[0].startswith("The ridge's damping (") and '"Damping"' in lines[0]
    assert "| statistic (δ = 5–20 m) | L10_r1, L10_r2 | half |" in lines
    assert "| mean F/L (kN/m) | 4, 4.25 | 4.5 (+0.5, +2.0 spreads) |" in lines
