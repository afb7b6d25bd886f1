"""The localisation measures of icedem.analysis.localisation give the known answer on synthetic
fields: one oblique shear band (localised, in any direction) and random failures (not)."""

import numpy as np
import pytest

from icedem import floe_scale_field as fsf
from icedem.analysis import localisation as loc

L = 1500.0
NOPERIOD = 1e9    # a period far beyond the field: plain distances


@pytest.fixture(scope="module")
def field():
    f = fsf.make_field(fsf.FieldSpec(seed=11, Lx=L, Ly=L))
    return f.xy[f.floes], f.radius[f.floes]


def _band(xy, angle_deg, width=150.0):
    """Distance to a straight band through the field centre at angle_deg to x (not wrapped)."""
    t = np.radians(angle_deg)
    nrm = np.array([-np.sin(t), np.cos(t)])
    return (xy - [L / 2, L / 2]) @ nrm, nrm, width


@pytest.mark.parametrize("angle", [0.0, 35.0, 120.0])
def test_one_shear_band_is_localised_in_any_direction(field, angle):
    """Uniform compression plus a slip of 20 m across a 150 m band at the given angle: the
    D2min of the band's floes is large, so the top 10 % hold most of it and sit in the band:
    clustered far beyond the null (ratio < 0.75, z < -3). The synthetic motion is not periodic
    in x, so the measures run without a period (NOPERIOD)."""
    xy0, _ = field
    s, nrm, w = _band(xy0, angle)
    tang = np.array([nrm[1], -nrm[0]])
    slip = 20.0 * np.clip(s / w + 0.5, 0.0, 1.0)    # ramps from 0 to 20 m across the band
    xy1 = xy0 * [1.0, 0.95] + slip[:, None] * tang
    d2 = loc.d2min(xy0, xy1, NOPERIOD, 2.6 * 47.5)
    good = np.isfinite(d2)
    assert good.mean() > 0.95
    assert loc.top_share(d2[good]) > 0.5
    top = loc.top_indices(d2[good])
    # the top floes are in the band or its neighbours
    assert np.mean(np.abs(s[good][top]) < w / 2 + 2.6 * 47.5) > 0.9
    c = loc.clustering(xy1[good][top], xy1[good], NOPERIOD, np.random.default_rng(0))
    assert c["ratio"] < 0.75 and c["z"] < -3


def test_affine_motion_has_no_d2min(field):
    xy0, _ = field
    J = np.array([[1.01, 0.02], [-0.01, 0.93]])
    d2 = loc.d2min(xy0, xy0 @ J.T + [3.0, -2.0], NOPERIOD, 2.6 * 47.5)    # a true affine map
    assert np.nanmax(d2) < 1e-16 * np.max(xy0) ** 2


def test_random_failures_are_not_clustered(field):
    """Contacts failing at random (a random half of the pairs closer than 2.2 r_mean, several
    draws): the nearest-neighbour ratio stays within 3 null std of 1."""
    xy, _ = field
    from scipy.spatial import cKDTree

    pairs = cKDTree(xy).query_pairs(2.2 * 47.5, output_type="ndarray")
    mids = 0.5 * (xy[pairs[:, 0]] + xy[pairs[:, 1]])
    rng = np.random.default_rng(4)
    zs = []
    for _ in range(5):
        failed = rng.random(len(mids)) < 0.2
        c = loc.clustering(mids[failed], mids, NOPERIOD, rng)
        zs.append(c["z"])
        assert abs(c["ratio"] - 1.0) < 3 * c["null_ratio_std"]
    assert abs(np.mean(zs)) < 3 / np.sqrt(5)
    # failures confined to one oblique band of the same contacts: clustered
    s, _, w = _band(mids, 35.0)
    band = np.abs(s) < w / 2
    c = loc.clustering(mids[band], mids, NOPERIOD, rng)
    assert c["ratio"] < 0.8 and c["z"] < -5


def test_ridged_volume_and_top_share_closed_forms():
    # a floe that ridged from h0 = 1 to h = 2 at constant volume holds half its volume above h0
    assert loc.ridged_volume([10.0], [2.0], [1.0])[0] == pytest.approx(np.pi * 100 * 2 * 0.5)
    q = np.r_[np.full(90, 1.0), np.full(10, 11.0)]    # top 10 of 100 hold 110 of 200
    assert loc.top_share(q) == pytest.approx(110 / 200)
    assert loc.top_share(np.ones(50)) == pytest.approx(0.1)
    assert loc.top_share(np.zeros(5)) is None


def test_decision_rule():
    """Two measures beyond twice the pooled seed std: shown; within the spread: not."""
    rng = np.random.default_rng(1)

    def seeds(shift):
        out = {}
        for s in range(5):
            base = {m: 0.5 + 0.01 * rng.standard_normal() for m in loc.DIRECTION}
            test = {m: v + loc.DIRECTION[m] * shift + 0.01 * rng.standard_normal() for m, v in base.items()}
            out[s] = {"weaken": test, "cap": base}
        return out

    assert loc.decide(seeds(0.1), "cap")["shown"]
    res = loc.decide(seeds(0.0), "cap")
    assert not res["shown"] and res["passed"] <= 1
    # a shift in the de-localising direction never passes
    assert loc.decide(seeds(-0.1), "cap")["passed"] == 0
