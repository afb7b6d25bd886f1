"""compute ice/timestep all (docs/compute_ice_timestep.md): the smallest of the limits the styles
check themselves (bonds, contacts, heave), so a deck can state its step as one factor of it.

Each limit the compute reports is held against the style's own check: the style accepts a step
just under it and refuses one just over it, naming the same number.
"""

import math
import re

import pytest

from beam_util import RHO_CHAIN, chain_deck
from conftest import lammps_error

RHO_W, G = 1025.0, 9.81


def scene(dt, contacts=True, floats=True, bonds=True):
    """A 3-sphere ice/beam chain (d = 1 m) with ice/contact between its atoms' neighbours and the
    chain floating in water: one limit of each kind."""
    text = chain_deck(3, 3).replace("newton on off", "newton off off")
    text = text if bonds else text.split("bond_style")[0] + \
        "fix integrate all nve/sphere\n"
    if contacts:
        text = text.replace("pair_style zero 1.5\npair_coeff * *",
                            "pair_style ice/contact\npair_coeff 1 1 1e7 0.3 0.3 0 0.3\nneighbor 0.3 bin")
    if floats:
        text += f"fix float all ice/buoyancy {RHO_W} 0.0 g {G}\n"
    return text + f"timestep {dt}\ncompute dtall all ice/timestep all\n"


def limits(make_lmp, **kw):
    lmp = make_lmp()
    lmp.commands_string(scene(1e-9, **kw) + "run 0\n")
    return lmp.extract_compute("dtall", 0, 0), [lmp.extract_compute("dtall", 0, 1)[k] for k in range(3)]


def test_all_is_the_smallest_of_the_three_and_the_bond_part_is_the_plain_compute(make_lmp):
    smallest, (bonds, contacts, heave) = limits(make_lmp)
    assert smallest == min(bonds, contacts, heave)
    lmp = make_lmp()
    lmp.commands_string(scene(1e-9) + "compute dtc all ice/timestep\nrun 0\n")
    assert lmp.extract_compute("dtc", 0, 0) == bonds
    # the heave of the floating 1 m sphere: 2/omega, omega^2 = rho_w g pi r^2 / m (its largest
    # water-plane area; docs/fix_ice_buoyancy.md)
    mass = RHO_CHAIN * math.pi / 6
    assert heave == pytest.approx(2 / math.sqrt(RHO_W * G * math.pi * 0.25 / mass), rel=1e-12)


@pytest.mark.parametrize("mode,message", [(1, "critical contact step"), (2, "critical heave step")])
def test_each_reported_limit_is_the_one_its_style_enforces(make_lmp, mode, message):
    """Just under the reported limit the run goes; just over it the style stops and names it."""
    kw = {"bonds": False, "contacts": mode == 1, "floats": mode == 2}
    _, vec = limits(make_lmp, **kw)
    dtc = vec[mode]
    assert dtc < 1e300 and all(v == 1e300 for k, v in enumerate(vec) if k != mode)
    lmp = make_lmp()
    lmp.commands_string(scene(dtc * (1 - 1e-9), **kw) + "run 1\n")
    msg = lammps_error(make_lmp(), scene(dtc * (1 + 1e-9), **kw) + "run 1\n")
    found = re.search(message + r" ([0-9.eE+-]+) \(ratio", msg)
    assert found, msg
    assert float(found.group(1)) == pytest.approx(dtc, rel=1e-9)


def test_without_any_ice_style_every_limit_is_absent(make_lmp):
    smallest, vec = limits(make_lmp, bonds=False, contacts=False, floats=False)
    assert smallest == 1e300 and vec == [1e300] * 3


def test_bad_keyword_is_refused(make_lmp):
    msg = lammps_error(make_lmp(), scene(1e-3) + "compute bad all ice/timestep everything\n")
    assert "takes no argument but the keyword 'all'" in msg
