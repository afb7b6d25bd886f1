"""Rubble of a ridge_3d run from its unwrapped dumps (MDAnalysis): rest and reactivation as the
companion study defines them, the ridge's geometry, and the rubble's potential energy.

Rest and reactivation (the study, §3): the particles "located within the first 20 m of the
deformable floe" are followed; a particle comes to rest when its speed v_p <= 0.001 m/s; from
that moment its displacement d against the ice pushed after rest is its trajectory; only
trajectories with δ >= 10 m of ice pushed after rest count. It is reactivated when it moves
faster than 0.001 m/s again after its first rest; every such start after a rest is one
rest/reactivation cycle. d/δ_max is taken in the ridge's width (x, W), depth (z, D) and length
(y, L) directions, δ_max the ice pushed from the first rest to the end.

Sampled snapshots need a persistence: rubble that jostles passes near zero speed between
snapshots, so a single snapshot at v_p <= 0.001 m/s makes nearly every particle "rest" and
"reactivate" many times. With ``persist`` = n a particle's state changes only after n
consecutive snapshots of the other kind (n snapshots at or below the rest speed to come to
rest, n above it to move again); n = 1 is the study's criterion applied to each snapshot.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np

REST_SPEED = 0.001        # m/s (the study)
TRACK_LENGTH = 20.0       # m of the sheet's front that is followed (the study)
MIN_TRAJECTORY = 10.0     # m of ice pushed after rest for a trajectory to count (the study)


def dump_step(path: Path) -> int:
    """The step in a dump's name, <prefix>.<step>.lammpstrj."""
    return int(path.name.split(".")[-2])


def _segments(rundir: Path, pattern: str):
    files = sorted(Path(rundir).glob(pattern), key=dump_step)
    if not files:
        raise FileNotFoundError(f"no dumps {pattern} in {rundir}")
    return files


def read_tracked(rundir: Path, timestep: float):
    """Steps, IDs, unwrapped positions [frames, atoms, 3] and speeds of the tracked particles,
    over every sitting's dump (ridge.<first step>.lammpstrj); a later sitting supersedes the
    frames an interrupted one wrote past its checkpoint. Image flags (ix iy iz), where a dump
    has them with wrapped x y z, are applied."""
    from icedem.analysis.readers import universe

    steps, positions, speeds, ids = [], [], [], None
    for dump in _segments(rundir, "ridge.*.lammpstrj"):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            u = universe(dump, timestep=timestep)
        order = np.argsort(u.atoms.ids)
        if ids is None:
            ids = u.atoms.ids[order]
        elif not np.array_equal(ids, u.atoms.ids[order]):
            raise ValueError(f"{dump}: other particles than the first sitting's dump")
        seg_steps, seg_pos, seg_speed = [], [], []
        for ts in u.trajectory:
            pos = ts.positions.astype(float)
            if "ix" in ts.data:
                lengths = ts.dimensions[:3]
                pos = pos + np.stack([ts.data[k] for k in ("ix", "iy", "iz")], axis=1) * lengths
            vel = ts.velocities if ts.has_velocities else np.stack([ts.data[k] for k in ("vx", "vy", "vz")], 1)
            seg_steps.append(round(ts.time / timestep))
            seg_pos.append(pos[order])
            seg_speed.append(np.linalg.norm(vel, axis=1)[order])
        keep = [k for k, s in enumerate(steps) if s < seg_steps[0]]
        steps = [steps[k] for k in keep] + seg_steps
        positions = [positions[k] for k in keep] + seg_pos
        speeds = [speeds[k] for k in keep] + seg_speed
    return np.array(steps), ids, np.array(positions), np.array(speeds)


def rubble_mask(positions, ids, broken_ids, h):
    """Which particles are rubble: those with a broken bond, or displaced from the level sheet
    (their height at some frame more than h/2 from their initial one). The rest of the tracked
    particles are intact level ice, which also comes to rest when the sheet stalls."""
    moved = np.abs(positions[:, :, 2] - positions[0, :, 2]).max(axis=0) > 0.5 * h
    return moved | np.isin(ids, np.asarray(broken_ids, dtype=ids.dtype))


def persistent_rest(slow, persist=1):
    """Rest state of one particle per snapshot from ``slow`` [frames] (speed at or below the rest
    speed), switching only after ``persist`` consecutive snapshots of the other kind; the state
    holds from the first snapshot of that run (so ``persist`` = 1 returns ``slow``). A particle
    starts moving."""
    state = np.zeros(len(slow), dtype=bool)
    current, run_start, run = False, 0, 0
    for k, is_slow in enumerate(slow):
        if is_slow != current:
            if run == 0:
                run_start = k
            run += 1
            if run >= persist:
                current, run = is_slow, 0
                state[run_start:k + 1] = current
                continue
        else:
            run = 0
        state[k] = current
    return state


def rest_and_reactivation(delta, positions, speeds, track_length=TRACK_LENGTH,
                          rest_speed=REST_SPEED, min_trajectory=MIN_TRAJECTORY, bin_width=0.01,
                          among=None, persist=1):
    """The study's rest and reactivation statistics from frames at ice pushed ``delta`` [frames]
    of the tracked particles' unwrapped ``positions`` [frames, atoms, 3] and ``speeds``;
    ``among`` (a mask over the atoms, e.g. :func:`rubble_mask`) restricts them to those atoms.

    Returns counts (tracked, came to rest, with a long enough trajectory, reactivated), the
    reactivated fraction (:func:`reactivated_fraction`), cycles per particle, d/δ_max per direction and their
    histograms (bin ``bin_width``), and a per-particle table. ``persist``: snapshots a state
    must last before it counts (:func:`persistent_rest`)."""
    x0 = positions[0, :, 0]
    front = x0 >= x0.max() - track_length
    tracked = np.nonzero(front if among is None else front & among)[0]
    at_rest = speeds[:, tracked] <= rest_speed
    table = []
    for col, atom in enumerate(tracked):
        rest = persistent_rest(at_rest[:, col], persist)
        if not rest.any():
            table.append((atom, np.nan, 0.0, 0, np.nan, np.nan, np.nan))
            continue
        first = int(np.argmax(rest))
        after = rest[first:]
        cycles = int(np.count_nonzero(after[:-1] & ~after[1:]))        # rest -> moving transitions
        pushed = float(delta[-1] - delta[first])
        d = np.abs(positions[-1, atom] - positions[first, atom]) / pushed if pushed > 0 else np.full(3, np.nan)
        table.append((atom, float(delta[first]), pushed, cycles, d[0], d[2], d[1]))
    table = np.array(table, dtype=float).reshape(-1, 7)
    rested = np.isfinite(table[:, 1])
    long_enough = rested & (table[:, 2] >= min_trajectory)
    reactivated = long_enough & (table[:, 3] > 0)
    counted = table[long_enough]
    return {
        "tracked": int(len(tracked)),
        "came_to_rest": int(rested.sum()),
        "long_trajectories": int(long_enough.sum()),
        "reactivated": int(reactivated.sum()),
        "reactivated_fraction": reactivated_fraction({"tracked": len(tracked), "reactivated": reactivated.sum()}),
        "cycles_mean": float(counted[:, 3].mean()) if len(counted) else float("nan"),
        "persist": int(persist),
        "histograms": displacement_histograms(table, min_trajectory, bin_width),
        "table_columns": ["index", "delta_rest", "pushed_after_rest", "cycles", "dW", "dD", "dL"],
        "table": table,
    }


def reactivated_fraction(counts: dict) -> float:
    """Of the tracked particles, those that came to rest, moved again and had a trajectory long
    enough after the rest (the study's 642 of 1200, "about 50 %"); NaN with none tracked."""
    return float(counts["reactivated"] / counts["tracked"]) if counts["tracked"] else float("nan")


def displacement_histograms(table, min_trajectory=MIN_TRAJECTORY, bin_width=0.01) -> dict:
    """Histograms (bin ``bin_width``) of d/δ_max in W, D and L over the particles of a rest
    table (the columns of :func:`rest_and_reactivation`'s) that came to rest with a trajectory
    of at least ``min_trajectory`` (m) after it: {direction: (counts, bin edges)}."""
    table = np.asarray(table, dtype=float).reshape(-1, 7)
    counted = table[np.isfinite(table[:, 1]) & (table[:, 2] >= min_trajectory)]
    hist = {}
    for key, k in (("W", 4), ("D", 5), ("L", 6)):
        values = counted[:, k]
        edges = np.arange(0.0, max(bin_width, values.max() if len(values) else 0.0) + 2 * bin_width, bin_width)
        hist[key] = (np.histogram(values, bins=edges)[0].tolist(), edges.tolist())
    return hist


def column_potential(z, mass, h, rho_i, rho_w, g=9.81):
    """Gravity plus buoyancy potential (J) of ice columns of height h centred at z (water at
    z = 0), relative to floating freely: U(z) = m g z - rho_w g A ∫ s dz, s(z) = submerged
    length clip(h/2 - z, 0, h), A = m/(rho_i h) (the fix ice/buoyancy column shape)."""
    z = np.asarray(z, dtype=float)
    area = np.asarray(mass) / (rho_i * h)

    def submerged_integral(zz):          # ∫_0^z s(z') dz', piecewise in the three regimes
        lo, hi = -0.5 * h, 0.5 * h
        zc = np.clip(zz, lo, hi)
        part = 0.5 * h * zc - 0.5 * zc * zc                     # ∫_0^zc (h/2 - z') dz'
        return part + h * np.minimum(zz - lo, 0.0)              # below -h/2: s = h
    z_float = h * (0.5 - rho_i / rho_w)
    u = mass * g * (z - z_float) - rho_w * g * area * (submerged_integral(z) - submerged_integral(z_float))
    return u


def geometry(positions, radius, mass, length, h, rho_i, rho_w, bin_width):
    """Ridge geometry from particle positions against the water line (z = 0), per metre of ridge.

    In bins of x (width ``bin_width``) across the whole length: the top (max z + r) and bottom
    (min z - r) of the ice. Level ice has its top at the freeboard h (1 - rho_i/rho_w) and its
    bottom at the draft -h rho_i/rho_w. The sail is where the top is above the level top by more
    than h/2, the keel where the bottom is below the level bottom by more than h/2. Returns the
    sail height (highest top), keel depth (deepest bottom), keel width (x extent of keel bins),
    sail and keel cross-sections (m²: the area above the level top and below the level bottom),
    how far the ice reaches along x (the largest x + r; the deck's rigid floe starts at x = 0),
    and two measures of how densely the ridge bins hold ice. The packing porosity is
    1 - (volume of the particles' spheres) / (envelope volume). The ice volume fraction is the ice
    the particles carry, m/rho_i each (a plate cell a² √3/2 × h of the sheet), over the envelope.
    A sphere of diameter ~a holds π a/(3√3 h) of its cell's ice (0.60 at a = h), so the rubble
    packs more ice into its envelope than blocks of that ice could: the ice volume fraction can
    exceed 1, and 1 minus it, the macro-porosity as a ridge survey defines it, is not a property
    of this model's rubble.
    """
    x, z = positions[:, 0], positions[:, 2]
    top_level = h * (1.0 - rho_i / rho_w)
    bottom_level = -h * rho_i / rho_w
    edges = np.arange(x.min(), x.max() + bin_width, bin_width)
    index = np.clip(np.digitize(x, edges) - 1, 0, len(edges) - 2)
    nb = len(edges) - 1
    top = np.full(nb, -np.inf)
    bottom = np.full(nb, np.inf)
    np.maximum.at(top, index, z + radius)
    np.minimum.at(bottom, index, z - radius)
    filled = np.isfinite(top)
    sail = filled & (top > top_level + 0.5 * h)
    keel = filled & (bottom < bottom_level - 0.5 * h)
    ridge = sail | keel
    ice_volume = np.bincount(index, weights=mass / rho_i, minlength=nb)
    sphere_volume = np.bincount(index, weights=4.0 / 3.0 * np.pi * radius ** 3, minlength=nb)
    envelope = (top - bottom) * bin_width * length
    return {
        "sail_height": float((z + radius).max()),
        "keel_depth": float(-(z - radius).min()),
        "keel_width": float(keel.sum() * bin_width),
        "sail_area": float(((top - top_level)[sail]).sum() * bin_width),
        "keel_area": float(((bottom_level - bottom)[keel]).sum() * bin_width),
        "reach_x": float((x + radius).max()),
        "packing_porosity": float(1.0 - sphere_volume[ridge].sum() / envelope[ridge].sum()) if ridge.any() else float("nan"),
        "ice_volume_fraction": float(ice_volume[ridge].sum() / envelope[ridge].sum()) if ridge.any() else float("nan"),
        "profile": {"x": (0.5 * (edges[1:] + edges[:-1]))[filled].tolist(),
                    "top": top[filled].tolist(), "bottom": bottom[filled].tolist()},
    }


def geometry_of_slices(positions, radius, mass, length, h, rho_i, rho_w, bin_width, slice_length):
    """The ridge geometry (:func:`geometry`, without its profile) of each slice of the ridge
    along y, round(length / slice_length) of them (at least one), in order along y; a slice
    without ice is left out. A periodic ridge's unwrapped y is taken modulo the length."""
    n = max(1, int(round(length / slice_length)))
    which = np.minimum((np.mod(positions[:, 1], length) / (length / n)).astype(int), n - 1)
    parts = []
    for k in range(n):
        sel = which == k
        if sel.any():
            part = geometry(positions[sel], radius[sel], mass[sel], length / n, h, rho_i, rho_w, bin_width)
            part.pop("profile")
            parts.append(part)
    return parts


def geometry_in_slices(positions, radius, mass, length, h, rho_i, rho_w, bin_width, slice_length):
    """The mean of :func:`geometry_of_slices` over the slices (a value undefined in a slice, a
    porosity without a ridge, is left out of its mean), with their count ("slices"). Over the
    whole length the sail and keel are the extremes over all of it and the cross-sections lie
    between the extreme top and bottom at each x, so for a ridge that varies along y they grow
    with L; ridges of different L compare on slices of one length."""
    parts = geometry_of_slices(positions, radius, mass, length, h, rho_i, rho_w, bin_width, slice_length)
    out = {"slices": len(parts)}
    for key in parts[0]:
        values = np.array([p[key] for p in parts])
        out[key] = float(values[np.isfinite(values)].mean()) if np.isfinite(values).any() else float("nan")
    return out


def lip_distance(positions, h, rho_i, rho_w):
    """Distance of each centre from the rigid floe's lip (x = 0, its top), in the x-z plane (m)."""
    top = 2 * h * (1 - rho_i / rho_w)
    return np.hypot(positions[..., 0], positions[..., 2] - top)


def blunted_lip(rigid_radius):
    """How far from its edge a 30° wedge built of spheres of radius r is blunted: no sphere inside
    the wedge can sit nearer the edge than the one touching both faces, whose centre is
    r / sin 15° = 3.86 r from it (m). A sphere riding over the lip passes the outline there
    without entering the floe's particles."""
    return rigid_radius / np.sin(np.pi / 12)


def floe_penetration(positions, radius, h, rho_i, rho_w):
    """How far each ice particle's surface passes into the rigid floe (m; negative: its gap),
    the floe as the deck builds it in the x-z plane: 2h thick, floating (top 2h(1 - rho_i/rho_w),
    bottom -2h rho_i/rho_w), its face the plane at 30° from the lip (x = 0, top) down to the
    foot on the bottom, and on to +x. The radius less the centre's distance to that outline
    (plus its depth inside). The floe's particles have their outer surface on the outline, so a
    sphere resting on them passes it by its contact overlap plus at most the bumps between them."""
    p = np.stack([positions[..., 0], positions[..., 2]], axis=-1)
    top, bottom = 2 * h * (1 - rho_i / rho_w), -2 * h * rho_i / rho_w
    lip, foot = np.array([0.0, top]), np.array([(top - bottom) * np.sqrt(3.0), bottom])

    def to_segment(a, b):            # distance to the segment a-b (b may lie at +inf in x)
        if np.isinf(b[0]):
            q = np.stack([np.maximum(p[..., 0], a[0]), np.full(p.shape[:-1], a[1])], axis=-1)
        else:
            t = np.clip(((p - a) @ (b - a)) / ((b - a) @ (b - a)), 0.0, 1.0)
            q = a + t[..., None] * (b - a)
        return np.linalg.norm(p - q, axis=-1)

    edges = [(lip, np.array([np.inf, top])), (lip, foot), (foot, np.array([np.inf, bottom]))]
    dist = np.min([to_segment(a, b) for a, b in edges], axis=0)
    inside = (p[..., 1] <= top) & (p[..., 1] >= bottom) & (p[..., 0] * 0.5 + (p[..., 1] - top) * np.sqrt(3.0) / 2 >= 0)
    return radius + np.where(inside, dist, -dist)
