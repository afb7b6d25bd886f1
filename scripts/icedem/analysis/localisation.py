"""Direction-independent measures of localisation in a plan-view floe field, each with a null
distribution drawn from the same field (input_decks/floe_scale_2d/README.md states the decision rule).

* **D²_min** (Falk & Langer 1998): per floe, the mean squared non-affine displacement of its
  neighbours (within ``cutoff`` in the reference frame) after the best local affine map, over
  a strain window. Reported as the share held by the top 10 % of floes, and as the clustering
  of those floes: their mean nearest-neighbour distance over that of random 10 % subsets of
  the same floes (ratio 1: placed at random; < 1: gathered into bands or patches).
* **Ridged volume**: per floe V (1 − h₀/h), the ice now above its initial thickness (ridging
  conserves each floe's volume). Share of the top 10 % of floes, and their clustering as above.
* **Failed contacts**: mean nearest-neighbour distance between failed contacts over that of
  random subsets of the same size drawn from all contacts of the frame.

Every distance is periodic in x (the field's period ``Lx``).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

TOP = 0.1          # the top 10 %
NULL_DRAWS = 200   # random subsets in each null distribution


# ---------------------------------------------------------------- readers of the deck's dumps
def read_dump(path) -> list:
    """Frames of ``dump custom ... id type x y radius d_thickness`` (sorted by id): dicts with
    step, Lx, id, type, xy, radius, thickness."""
    frames = []
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(lines))
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                n = int(next(lines))
            elif line.startswith("ITEM: BOX BOUNDS"):
                xlo, xhi = map(float, next(lines).split()[:2])
                next(lines)
                next(lines)
            elif line.startswith("ITEM: ATOMS"):
                a = np.array([next(lines).split() for _ in range(n)], dtype=float).reshape(n, -1)
                a = a[np.argsort(a[:, 0])]
                frames.append({"step": step, "Lx": xhi - xlo, "id": a[:, 0].astype(int),
                               "type": a[:, 1].astype(int), "xy": a[:, 2:4], "radius": a[:, 4],
                               "thickness": a[:, 5]})
    return frames


def read_contacts(path) -> dict:
    """Frames of ``dump local ... patom1 patom2 failed fn overlap``: step -> array [n, 5]."""
    out = {}
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(lines))
            elif line.startswith("ITEM: NUMBER OF ENTRIES"):
                n = int(next(lines))
            elif line.startswith("ITEM: ENTRIES"):
                rows = [next(lines).split() for _ in range(n)]
                out[step] = np.array(rows, dtype=float).reshape(n, 5)
    return out


# ---------------------------------------------------------------- geometry
def _wrap(d, Lx):
    d = np.array(d, dtype=float)
    d[..., 0] -= Lx * np.round(d[..., 0] / Lx)
    return d


def _periodic(xy, Lx):
    """Points for a tree periodic in x (y shifted to be >= 0; its period is far beyond the field)."""
    return np.column_stack([np.mod(xy[:, 0], Lx), xy[:, 1] - xy[:, 1].min()])


def _tree(xy, Lx):
    return cKDTree(_periodic(xy, Lx), boxsize=[Lx, 1e12])


def mean_nn_distance(xy, Lx) -> float:
    """Mean distance from each point to its nearest other point (x periodic)."""
    if len(xy) < 2:
        return float("nan")
    d, _ = _tree(xy, Lx).query(_periodic(xy, Lx), k=2)
    return float(np.mean(d[:, 1]))


def clustering(points, pool, Lx, rng, draws: int = NULL_DRAWS) -> dict:
    """Mean nearest-neighbour distance of ``points`` over that of random subsets of the same
    size from ``pool`` (the null): ratio (1: random; < 1: clustered), null mean and std, and
    z = (observed − null mean)/null std (negative: clustered)."""
    points, pool = np.asarray(points, float), np.asarray(pool, float)
    m = len(points)
    if m < 3 or len(pool) <= m:
        return {"ratio": None, "z": None, "n": int(m)}
    obs = mean_nn_distance(points, Lx)
    null = np.array([mean_nn_distance(pool[rng.choice(len(pool), m, replace=False)], Lx)
                     for _ in range(draws)])
    mu, sd = float(null.mean()), float(null.std(ddof=1))
    return {"ratio": obs / mu, "z": (obs - mu) / sd if sd > 0 else None, "n": int(m),
            "null_ratio_std": sd / mu}


def top_share(q, frac: float = TOP):
    """Share of sum(q) held by the largest ``frac`` of the values (None when sum(q) = 0)."""
    q = np.sort(np.asarray(q, float))[::-1]
    total = q.sum()
    if not total > 0:
        return None
    return float(q[:max(1, int(round(frac * len(q))))].sum() / total)


def top_indices(q, frac: float = TOP):
    k = max(1, int(round(frac * len(q))))
    return np.argsort(np.asarray(q, float))[::-1][:k]


def d2min(xy0, xy1, Lx, cutoff):
    """Per-point D²_min: for each point i, with neighbours j within ``cutoff`` in the reference
    positions xy0, min over affine J of sum_j |d1_ij − J d0_ij|² / n_i, where d0, d1 are the
    neighbour vectors before and after (Falk & Langer 1998). Points with < 3 neighbours: NaN."""
    n = len(xy0)
    pairs = _tree(xy0, Lx).query_pairs(cutoff, output_type="ndarray")
    i = np.concatenate([pairs[:, 0], pairs[:, 1]])
    j = np.concatenate([pairs[:, 1], pairs[:, 0]])
    d0 = _wrap(xy0[j] - xy0[i], Lx)
    d1 = _wrap(xy1[j] - xy1[i], Lx)
    X = np.zeros((n, 2, 2))
    Y = np.zeros((n, 2, 2))
    np.add.at(X, i, d1[:, :, None] * d0[:, None, :])
    np.add.at(Y, i, d0[:, :, None] * d0[:, None, :])
    count = np.bincount(i, minlength=n)
    ok = count >= 3
    J = np.zeros((n, 2, 2))
    J[ok] = X[ok] @ np.linalg.inv(Y[ok])
    res = d1 - np.einsum("kab,kb->ka", J[i], d0)
    out = np.bincount(i, weights=np.sum(res * res, axis=1), minlength=n)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = out / count
    out[~ok] = np.nan
    return out


def ridged_volume(radius, thickness, thickness0):
    """Ice above each floe's initial thickness, V (1 − h₀/h), V = π r² h (conserved per floe)."""
    v = np.pi * np.asarray(radius) ** 2 * np.asarray(thickness)
    return v * (1.0 - np.asarray(thickness0) / np.asarray(thickness))


def intact_overlaps(contacts, radius_of):
    """Overlap of each intact contact over the smaller radius of the pair: array (may be empty)."""
    if contacts is None or len(contacts) == 0:
        return np.zeros(0)
    intact = contacts[contacts[:, 2] < 0.5]
    rmin = np.minimum(radius_of(intact[:, 0]), radius_of(intact[:, 1]))
    return intact[:, 4] / rmin


# ---------------------------------------------------------------- measures of one window
def measures(ref, last, initial, contacts_last, rng, cutoff_factor: float = 2.6) -> dict:
    """The localisation measures of a run between frames ``ref`` and ``last`` (floes only;
    ``initial`` for the initial thicknesses; ``contacts_last``: the contacts of ``last``)."""
    Lx = ref["Lx"]
    floes = ref["type"] == 1
    xy0, xy1 = ref["xy"][floes], last["xy"][floes]
    cutoff = cutoff_factor * float(np.mean(ref["radius"][floes]))
    d2 = d2min(xy0, xy1, Lx, cutoff)
    good = np.isfinite(d2)
    top = top_indices(d2[good])
    out = {"d2min_top10_share": top_share(d2[good])}
    c = clustering(xy1[good][top], xy1[good], Lx, rng)
    out["d2min_cluster"], out["d2min_cluster_z"] = c["ratio"], c["z"]
    out["_d2min"] = (xy1[good], d2[good])
    rv = np.maximum(ridged_volume(last["radius"][floes], last["thickness"][floes],
                                  initial["thickness"][floes]), 0.0)
    out["ridged_volume_m3"] = float(rv.sum())
    out["ridge_top10_share"] = top_share(rv) if rv.sum() > 1e-9 * np.sum(np.pi * last["radius"][floes] ** 2) else None
    if out["ridge_top10_share"] is not None:
        c = clustering(xy1[top_indices(rv)], xy1, Lx, rng)
        out["ridge_cluster"], out["ridge_cluster_z"] = c["ratio"], c["z"]
    else:
        out["ridge_cluster"] = out["ridge_cluster_z"] = None
    out["failed_cluster"] = out["failed_cluster_z"] = None
    out["nfailed"] = 0
    if contacts_last is not None and len(contacts_last):
        pos = {int(t): k for k, t in enumerate(last["id"])}
        xy = last["xy"]
        mids = np.array([xy[pos[int(a)]] + 0.5 * _wrap(xy[pos[int(b)]] - xy[pos[int(a)]], Lx)
                         for a, b in contacts_last[:, :2]])
        failed = contacts_last[:, 2] > 0.5
        out["nfailed"] = int(failed.sum())
        c = clustering(mids[failed], mids, Lx, rng)
        out["failed_cluster"], out["failed_cluster_z"] = c["ratio"], c["z"]
        out["_failed_xy"] = mids[failed]
    return out


#: measure -> +1 where larger means more localised, -1 where smaller does
DIRECTION = {"d2min_top10_share": +1, "d2min_cluster": -1, "ridge_top10_share": +1,
             "ridge_cluster": -1, "failed_cluster": -1}


def decide(per_seed: dict, control: str, test: str = "weaken", factor: float = 2.0) -> dict:
    """The README's decision rule for one control: per measure defined in both runs of every
    seed, the mean localising difference (test − control, signed by DIRECTION) against
    ``factor`` × the pooled seed-to-seed std sqrt((s_test² + s_control²)/2). Localisation is
    shown against this control where at least two measures pass."""
    rows = {}
    for m, sign in DIRECTION.items():
        a = [s[test].get(m) for s in per_seed.values()]
        b = [s[control].get(m) for s in per_seed.values()]
        if any(v is None for v in a + b) or len(a) < 2:
            continue
        a, b = np.array(a, float), np.array(b, float)
        diff = sign * (a.mean() - b.mean())
        pooled = float(np.sqrt(0.5 * (a.std(ddof=1) ** 2 + b.std(ddof=1) ** 2)))
        rows[m] = {"test_mean": float(a.mean()), "test_std": float(a.std(ddof=1)),
                   "control_mean": float(b.mean()), "control_std": float(b.std(ddof=1)),
                   "localising_difference": float(diff), "pooled_std": pooled,
                   "passes": bool(diff > factor * pooled)}
    return {"measures": rows, "passed": sum(r["passes"] for r in rows.values()),
            "shown": sum(r["passes"] for r in rows.values()) >= 2}
