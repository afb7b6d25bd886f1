"""icedem.deck: the one deck runner of the drivers, the benchmark and the tests."""

import os
from pathlib import Path

import pytest

from icedem import deck


def test_defaults_are_the_decks_index_variables():
    d = deck.defaults("two_floe_2d")
    text = deck.path("two_floe_2d").read_text()
    assert "variable h        index 1.0" in text and d["h"] == 1.0
    assert d["prefix"] == "./"                    # strings stay strings
    assert deck.defaults("drop_drift")["dt"] == 0.01


def test_unknown_deck_names_the_known_ones():
    with pytest.raises(FileNotFoundError, match="two_floe_2d"):
        deck.path("no_such_deck")


SCENE = """
units si
atom_style sphere
atom_modify map array
region box block 0 1 0 1 0 1
create_box 1 box
create_atoms 1 single 0.5 0.5 0.5
set atom 1 diameter 0.1 density 900
fix 1 all nve/sphere
timestep ${dt}
run 10
print "x_end $(x[1]:%.6f)"
"""


@pytest.mark.parametrize("nprocs", [1, 2])
def test_run_text_with_variables(tmp_path, nprocs):
    result = deck.run("scene", tmp_path, {"dt": 0.01}, nprocs, text=SCENE)
    assert not result.failed and "x_end 0.500000" in result.log
    assert (tmp_path / "in.scene").read_text() == SCENE
    assert result.wall_s > 0


def test_failed_run_raises_with_the_error_or_reports_it(tmp_path):
    bad = SCENE.replace("fix 1 all nve/sphere", "fix 1 all nve/bogus")
    with pytest.raises(deck.RunFailed, match="nve/bogus"):
        deck.run("scene", tmp_path / "a", {"dt": 0.01}, text=bad)
    result = deck.run("scene", tmp_path / "b", {"dt": 0.01}, text=bad, check=False)
    assert result.failed and result.returncode != 0


def test_each_run_has_its_own_mpi_session_directory(tmp_path):
    """Open MPI's session directory per run (two mpiruns started at once race for the shared
    one): the run sees a fresh directory, which is gone after it; a caller's choice is kept."""
    text = "variable d getenv OMPI_MCA_orte_tmpdir_base\nprint \"session ${d}\"\n"
    seen = []
    for _ in range(2):
        result = deck.run("session", tmp_path, text=text)
        line = next(x for x in result.log.splitlines() if x.startswith("session "))
        seen.append(Path(line.split(maxsplit=1)[1]))
    assert seen[0] != seen[1] and all(p.name.startswith("icedem-mpi-") for p in seen)
    assert not any(p.exists() for p in seen)
    mine = tmp_path / "chosen"
    mine.mkdir()
    result = deck.run("session", tmp_path, text=text, env=dict(os.environ, OMPI_MCA_orte_tmpdir_base=str(mine)))
    assert f"session {mine}" in result.log and mine.exists()
