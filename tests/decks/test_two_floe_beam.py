"""The two-floe lattice as a floating beam (``-var load beam``): mass per metre rho_i h and the
bending stiffness D = E h^3/(12(1 - nu^2)) that its point-load deflection measures."""

import pytest

from decks_util import TWO_FLOE_STYLES, require_styles
from icedem import two_floe, two_floe_study


def test_floating_beam_mass_and_bending_stiffness(tmp_path):
    """One floe of 4 rows, 6 flexural lengths long, under a central line load that bends it by
    0.02 h: the static centre deflection, inverted through Hetenyi's finite free floating beam,
    gives the lattice's D. The lattice's rows are point masses at the mid-planes of n strips,
    whose second moment is (1 - 1/n^2) of the continuum's, and the slender bonds (Hb = 0.1 a)
    add almost none of their own: D/D_target = 1 - 1/n^2 = 0.9375 for n = 4, within 2 % (the
    settling residue, the shear and indentation under the load, and the load's 2 % deflection
    beyond linear buoyancy are each below 1 %)."""
    require_styles(*TWO_FLOE_STYLES)
    n = 4
    params = dict(two_floe_study.BEAM, nlayers=n)
    wd = two_floe.run_deck(params, tmp_path / "beam")
    res = two_floe.beam_stiffness(wd)
    h, rho_i = params["h"], two_floe.DEFAULTS["rho_i"]
    assert res["mass_per_length"] == pytest.approx(rho_i * h, rel=1e-9)
    assert res["D_target"] == pytest.approx(two_floe.plate_stiffness(2.0e9, 0.3, h), rel=1e-9)
    assert res["D_ratio"] == pytest.approx(1.0 - 1.0 / n ** 2, rel=0.02)
    # the load bends it by the infinite beam's P beta/(2 rho_w g) = 0.02 h, times the finite
    # beam's factor (7 % at 6 flexural lengths): the deflection is the one the test meant
    assert res["w0"] == pytest.approx(0.02 * h * 1.07 / res["D_ratio"] ** 0.25, rel=0.02)


def test_finite_floating_beam_tends_to_the_infinite_one():
    """Hetenyi's finite free beam: the deflection exceeds the infinite beam's P beta/(2 k) and
    tends to it as the beam grows (within 1e-5 at 20 flexural lengths)."""
    D, P, k = 1.0e8, 1.0e4, 1025.0 * 9.81
    beta = (k / (4 * D)) ** 0.25
    inf = P * beta / (2 * k)
    ell = two_floe.flexural_length(D, 1025.0, 9.81)
    assert two_floe.beam_deflection(D, P, 6 * ell, 1025.0, 9.81) > 1.05 * inf
    assert two_floe.beam_deflection(D, P, 20 * ell, 1025.0, 9.81) == pytest.approx(inf, rel=1e-5)
