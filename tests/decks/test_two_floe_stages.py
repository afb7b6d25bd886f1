"""The failure-stage classifier on synthetic frames of the two-floe lattice."""

import numpy as np

from icedem import two_floe, two_floe_stages

PARAMS = {"h": 1.0, "nlayers": 3, "Lell": 0.5}


def frame_and_bonds():
    xy, mol, a, bonds = two_floe.lattice(PARAMS)
    ids = np.arange(1, len(xy) + 1)
    return {"xy": xy.copy(), "mol": mol, "v_brk": np.zeros(len(xy)), "ids": ids}, bonds + 1


def test_intact_floes_are_elastic():
    f, bonds = frame_and_bonds()
    labels = two_floe_stages.blocks(len(f["ids"]), f["ids"], bonds)
    assert len(np.unique(labels)) == 2  # one block per floe
    assert two_floe_stages.classify(f, labels, 1.0, 3) == "elastic"


def test_all_bonds_gone_is_rubble_and_one_crack_is_cracking():
    f, bonds = frame_and_bonds()
    f["v_brk"][:] = 1
    labels = two_floe_stages.blocks(len(f["ids"]), f["ids"], bonds[:0])
    assert two_floe_stages.classify(f, labels, 1.0, 3) == "rubble"
    # cut the left floe across at mid-length: two big blocks, cracks, no rubble
    f, bonds = frame_and_bonds()
    x = f["xy"][:, 0]
    xm = 0.5 * x[f["mol"] == 1].max()
    cut = (f["mol"][bonds[:, 0] - 1] == 1) & ((x[bonds[:, 0] - 1] - xm) * (x[bonds[:, 1] - 1] - xm) < 0)
    f["v_brk"][bonds[cut] - 1] = 1
    labels = two_floe_stages.blocks(len(f["ids"]), f["ids"], bonds[~cut])
    assert len(np.unique(labels)) == 3
    assert two_floe_stages.classify(f, labels, 1.0, 3) == "flexural cracking"


def test_a_block_pushed_over_the_other_floe_is_rafting():
    f, bonds = frame_and_bonds()
    left = f["mol"] == 1
    width = f["xy"][left, 0].max() - f["xy"][left, 0].min()
    # the left floe lifted by 1.2 h and moved 60 % of its length over the right one
    f["xy"][left, 1] += 1.2
    f["xy"][left, 0] += 0.6 * width
    labels = two_floe_stages.blocks(len(f["ids"]), f["ids"], bonds)
    assert two_floe_stages.classify(f, labels, 1.0, 3) == "rafting"


def test_a_thickness_square_holds_the_same_ice_at_every_resolution():
    """The rubble and rafting threshold is an area: the lattice of n rows holds
    square_particles(n) particles in h × h, so a block of that many has the area h² at 3, 4 and
    8 rows (counted on the deck's own lattice, a window h long through the thickness)."""
    for n in (3, 4, 8):
        xy, mol, _, _ = two_floe.lattice({"h": 1.0, "nlayers": n, "Lell": 2.0})
        x = xy[mol == 1, 0]
        lo = x.min() + 0.3 * (x.max() - x.min())
        inside = ((x >= lo) & (x < lo + 1.0)).sum()
        assert abs(inside - two_floe_stages.square_particles(n)) <= 0.5 * n   # a window cuts rows
