"""Force records of ridge_3d runs and their statistics.

``ridge_force.txt`` holds one line every ``thermo_every`` steps: step, δ (m), F/L and F_z/L
(N/m, on the rigid floe over the ridge length), broken bonds, the mean height of the free sheet
(m), the largest overlaps (spacings a: ice-ice; ice with the rigid floe and the ice; ice with
the side ice and the ice) and the deepest ice particle (m). A resumed run appends a new segment
(a new title line); lines an interrupted sitting wrote after its checkpoint are superseded by
the next segment, which starts at that checkpoint's step.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

COLUMNS = ("step", "delta", "F_per_L", "Fz_per_L", "broken", "z_mobile", "overlap_ice",
           "overlap_floe", "overlap_side", "z_min")


def read_force(rundir: Path) -> dict:
    """The force record of a run directory (or a ridge_force.txt path) as named columns."""
    path = Path(rundir)
    path = path / "ridge_force.txt" if path.is_dir() else path
    segments, current = [], None
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            current = []
            segments.append(current)
        elif line.strip():
            if current is None:
                current = []
                segments.append(current)
            current.append([float(v) for v in line.split()])
    rows = []
    for segment in segments:
        if not segment:
            continue
        first = segment[0][0]
        rows = [r for r in rows if r[0] < first] + segment
    if not rows:
        raise ValueError(f"{path}: no force records")
    data = np.array(rows)
    return {name: data[:, k] for k, name in enumerate(COLUMNS)}


def _in_window(delta, force_per_length, window):
    """The records (δ, F/L) within the pushed-ice window [lo, hi]; at least two, or ValueError."""
    lo, hi = window
    inside = (delta >= lo) & (delta <= hi)
    if inside.sum() < 2:
        raise ValueError(f"fewer than two force records in the window delta = {lo}..{hi} m")
    return delta[inside], force_per_length[inside]


def force_statistics(delta, force_per_length, window):
    """Mean and standard deviation of F/L over the pushed-ice window [lo, hi] (the study: 30-60 m)."""
    _, values = _in_window(delta, force_per_length, window)
    return float(values.mean()), float(values.std(ddof=1))


def smoothed_std(delta, force_per_length, window, width: float = 0.2):
    """Standard deviation over ``window`` of F/L averaged over ``width`` m of push (a running mean
    over the records within ±width/2): the fluctuation slower than the contacts' own, which
    averages over contacts as L^-1/2 on its own (results/README.md)."""
    d, f = _in_window(delta, force_per_length, window)
    csum = np.concatenate([[0.0], np.cumsum(f)])
    left = np.searchsorted(d, d - 0.5 * width, side="left")
    right = np.searchsorted(d, d + 0.5 * width, side="right")
    means = (csum[right] - csum[left]) / (right - left)
    return float(means.std(ddof=1))


def first_contact(record: dict) -> float:
    """δ of the first record with a force on the rigid floe (m); NaN if none."""
    loaded = np.nonzero(record["F_per_L"] != 0.0)[0]
    return float(record["delta"][loaded[0]]) if len(loaded) else float("nan")


def load_inclination(record: dict) -> float:
    """Sum of F/L over sum of Fz/L over the records with a force on the floe: the load's mean
    inclination. Ice sliding down a smooth 30° face with friction mu loads it with
    F/Fz = (sin 30° + mu cos 30°)/(cos 30° - mu sin 30°), 1.80 at mu = 0.6; NaN before contact."""
    loaded = record["F_per_L"] > 0.0
    vertical = record["Fz_per_L"][loaded].sum()
    return float(record["F_per_L"][loaded].sum() / vertical) if loaded.any() and vertical != 0.0 else float("nan")


def first_peak_ratio(record: dict, span: float = 2.0, later=None):
    """Largest F/L within ``span`` m of ice pushed after first contact, over the mean F/L of the
    ``later`` window (default: from first contact + span to the end). With a true slope the
    study expects no initial peak: a ratio near or below the later peaks' ratio."""
    delta, force = record["delta"], record["F_per_L"]
    start = first_contact(record)
    if not np.isfinite(start):
        return float("nan")
    first = force[(delta >= start) & (delta <= start + span)].max()
    lo, hi = later or (start + span, delta[-1])
    rest = force[(delta > lo) & (delta <= hi)]
    return float(first / rest.mean()) if len(rest) and rest.mean() > 0 else float("nan")
