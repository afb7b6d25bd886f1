"""Each style adds the papers it implements to LAMMPS's log.cite (citeme), as LAMMPS's own
styles do."""

import pytest

import golden
from icedem import deck

CASES = {
    "contact_3d_friction_plastic_rolling": ["Hopkins1999", "CundallStrack1979"],
    "floe_intact_and_failing": ["Damsgaard2021", "Damsgaard2018"],
    "beam_3d_euler_bernoulli": ["Crisfield1991", "Przemieniecki1968"],
    "water_3d_all_drag_terms": ["MuchowPolojarvi2024"],
}


@pytest.mark.parametrize("case", list(CASES))
def test_log_cite_lists_the_papers(case, tmp_path):
    deck.run("cite", tmp_path, text=golden.deck_text(case), cite="log.cite")
    text = (tmp_path / "log.cite").read_text()
    for key in CASES[case]:
        assert key in text, f"{case}: {key} not in log.cite"
    others = {k for keys in CASES.values() for k in keys} - set(CASES[case])
    assert not [k for k in others if k in text], "a style cited papers it does not use"
