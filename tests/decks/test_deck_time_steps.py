"""Each deck's default time step is at or below the recommended factor of its critical steps
(docs/accuracy.md, "Recommended settings"; icedem.accuracy.recommend).

Every deck runs at its defaults up to its last ``timestep`` command, where a probe is put in:
``compute ice/timestep all`` and a ``run 0`` report the step and the critical steps of its
bonds, contacts and heave as the styles check them, and the run stops. The deck's step must be
within the recommended factor of each limit of a mode it uses, and every mode it uses must have
a recommendation.
"""

import json
import re

import pytest

from icedem import deck, env
from icedem import floe_scale_field as fsf
from icedem.accuracy import recommend

MODES = ("bonds", "contacts", "heave")
ABSENT = 1e300    # compute ice/timestep all: the limit of a mode no style has

PROBE = """
compute icedem_dtall all ice/timestep all
run 0
print "ICEDEM-DT $(dt:%.17g) $(c_icedem_dtall[1]:%.17g) $(c_icedem_dtall[2]:%.17g) $(c_icedem_dtall[3]:%.17g)"
quit
"""


def prepare(name: str, workdir):
    """What a deck reads that its driver makes: floe_scale_2d's field (its default spec, seed 1)."""
    if name == "floe_scale_2d":
        fsf.write_data(fsf.make_field(fsf.FieldSpec()), workdir / "field.data")


def probed(name: str) -> str:
    """The deck's text with the probe after its last timestep command."""
    text = deck.path(name).read_text()
    last = list(re.finditer(r"^\s*timestep\s.*$", text, flags=re.M))
    assert last, f"{name} sets no time step"
    end = last[-1].end()
    return text[:end] + "\n" + PROBE + text[end:]


@pytest.fixture(scope="module")
def factors(tmp_path_factory):
    results = json.loads((env.ROOT / "docs" / "accuracy" / "accuracy.json").read_text())
    work = tmp_path_factory.mktemp("limits")
    return {name: recommend.factors(results, advice, work) for name, advice in recommend.DECKS.items()}


def test_every_deck_has_a_recommendation():
    decks = sorted(p.name for p in (env.ROOT / "input_decks").iterdir() if (p / f"in.{p.name}").is_file())
    assert decks == sorted(recommend.DECKS)


@pytest.mark.parametrize("name", sorted(recommend.DECKS))
def test_default_step_is_within_the_recommended_factor(tmp_path, factors, name):
    prepare(name, tmp_path)
    log = deck.run(name, tmp_path, text=probed(name), timeout=300).log
    found = re.findall(r"^ICEDEM-DT (\S+) (\S+) (\S+) (\S+)$", log, flags=re.M)
    assert found, log[-2000:]
    dt, *limits = (float(v) for v in found[-1])
    limits = dict(zip(MODES, limits))
    used = {m for m, v in limits.items() if v < ABSENT}
    advice = recommend.DECKS[name]
    assert used == set(advice.modes), f"{name} uses {sorted(used)}, advised on {advice.modes}"
    for mode in advice.modes:
        factor, case = factors[name][mode]
        assert factor is not None, f"{name}: no step meets {advice.target:g} in {mode} ({case})"
        assert dt <= factor * limits[mode] * (1 + 1e-12), (
            f"{name}: dt {dt:.4g} s is {dt / limits[mode]:.3f} of the {mode} limit "
            f"{limits[mode]:.4g} s, above the recommended {factor:.3g} ({case})")
