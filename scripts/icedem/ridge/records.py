"""Force records of ridge_3d runs and their statistics.

``ridge_force.txt`` holds one line every ``thermo_every`` steps: step, δ (m), F/L and F_z/L
(N/m, on the rigid floe over the ridge length), broken bonds, the mean height of the free sheet
(m), the largest overlaps (spacings a: ice-ice; ice with the rigid floe and the ice; ice with
the side ice and the ice) and the deepest ice particle (m). A resumed run appends a new segment
(a new title line); lines an interrupted sitting wrote after its checkpoint are superseded by
the next segment, which starts at that checkpoint's step.

``ridge_energy.txt`` holds the energy budget at the same steps, each sitting's values counted
from its own start (ENERGY_COLUMNS; the deck's comments say how each is formed):
W_push + E_fed = dE_kin + dE_elastic + dE_pot + D_total.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

COLUMNS = ("step", "delta", "F_per_L", "Fz_per_L", "broken", "z_mobile", "overlap_ice",
           "overlap_floe", "overlap_side", "z_min")


ENERGY_COLUMNS = ("step", "delta", "W_push", "E_fed", "dE_kin", "dE_elastic", "dE_pot",
                  "D_contact_damping", "D_contact_tangential", "D_crushing", "D_bond_damping",
                  "D_broken_bonds", "D_drag", "D_total")


def _sittings(path: Path, what: str, overlap: bool = False) -> list:
    """Rows of a record file, one list per sitting: each title line starts a sitting, and a
    sitting supersedes the rows an interrupted one wrote from its first step on (so each list
    ends before the next one starts, or, with ``overlap``, at its first step: values counted
    from each sitting's start chain there). A step printed again within a sitting (fix print
    also prints at a run's setup, so at every chunk boundary) keeps its last row, the state
    after the feed."""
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
    segments = [seg for seg in segments if seg]
    if not segments:
        raise ValueError(f"{path}: no {what}")
    out = []
    for k, seg in enumerate(segments):
        later = [other[0][0] for other in segments[k + 1:]]
        end = min(later) if later else np.inf
        last = {r[0]: j for j, r in enumerate(seg)}
        rows = [r for j, r in enumerate(seg) if last[r[0]] == j and (r[0] < end or (overlap and r[0] == end))]
        if rows:
            out.append(np.array(rows))
    return out


def read_force(rundir: Path) -> dict:
    """The force record of a run directory (or a ridge_force.txt path) as named columns."""
    path = Path(rundir)
    path = path / "ridge_force.txt" if path.is_dir() else path
    data = np.concatenate(_sittings(path, "force records"))
    return {name: data[:, k] for k, name in enumerate(COLUMNS)}


def read_energy(rundir: Path) -> list:
    """The energy record of a run directory (ridge_energy.txt), one dict of named columns per
    sitting (its values count from that sitting's start)."""
    return [{name: data[:, j] for j, name in enumerate(ENERGY_COLUMNS)}
            for data in _sittings(Path(rundir) / "ridge_energy.txt", "energy records", overlap=True)]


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


def sliding_inclination(mu: float, slope_deg: float = 30.0) -> float:
    """F/F_z of ice sliding down a smooth face at ``slope_deg`` with friction ``mu`` (the load
    normal to the face plus its friction): (sin a + mu cos a)/(cos a - mu sin a), 1.80 at
    mu = 0.6 on 30°."""
    a = np.radians(slope_deg)
    below = np.cos(a) - mu * np.sin(a)
    return float((np.sin(a) + mu * np.cos(a)) / below) if below > 0 else float("inf")   # ice cannot slide


def load_inclination(record: dict) -> float:
    """Sum of F/L over sum of Fz/L over the records with a force on the floe: the load's mean
    inclination, against :func:`sliding_inclination` for ice sliding on the face; NaN before
    contact."""
    loaded = record["F_per_L"] > 0.0
    vertical = record["Fz_per_L"][loaded].sum()
    return float(record["F_per_L"][loaded].sum() / vertical) if loaded.any() and vertical != 0.0 else float("nan")


def first_peak(record: dict, span: float = 2.0) -> int | None:
    """Index of the largest F/L within ``span`` m of ice pushed after first contact; None
    before contact."""
    start = first_contact(record)
    if not np.isfinite(start):
        return None
    window = np.nonzero((record["delta"] >= start) & (record["delta"] <= start + span))[0]
    return int(window[np.argmax(record["F_per_L"][window])])


def first_peak_ratio(record: dict, span: float = 2.0, later=None):
    """Largest F/L within ``span`` m of ice pushed after first contact, over the mean F/L of the
    ``later`` window (default: from first contact + span to the end). With a true slope the
    study expects no initial peak: a ratio near or below the later peaks' ratio."""
    delta, force = record["delta"], record["F_per_L"]
    peak = first_peak(record, span)
    if peak is None:
        return float("nan")
    first, start = force[peak], first_contact(record)
    lo, hi = later or (start + span, delta[-1])
    rest = force[(delta > lo) & (delta <= hi)]
    return float(first / rest.mean()) if len(rest) and rest.mean() > 0 else float("nan")


BUDGET_TERMS = ENERGY_COLUMNS[2:]      # every energy column after step and delta


def chained(sittings, column):
    """One energy column over a whole run (δ, values): each sitting's values from its start,
    offset by the previous sittings' totals at their ends (a sitting starts at the step its
    predecessor checkpointed, which the deck puts on a record step)."""
    deltas, values, offset = [], [], 0.0
    for k, sitting in enumerate(sittings):
        later = k + 1 < len(sittings)
        keep = slice(0, -1) if later and sitting["step"][-1] == sittings[k + 1]["step"][0] else slice(None)
        deltas.append(sitting["delta"][keep])
        values.append(offset + sitting[column][keep])
        offset += float(sitting[column][-1])
    return np.concatenate(deltas), np.concatenate(values)


def energy_budget(sittings, length) -> dict:
    """The energy budget of a run from its energy record (:func:`read_energy`): per sitting the
    largest residual W_push + E_fed - (dE_kin + dE_elastic + dE_pot + D_total) over its records,
    relative to the energy put in by then (W_push + E_fed at the sitting's end); and every term
    summed over the sittings, per metre of ridge (J/m). dE_pot is the gravity and buoyancy
    potential the ice gained: level ice pushed along keeps its own, so it is the rubble's. The
    rows fed at a checkpoint where one sitting ended and the next began are in neither
    sitting's E_fed nor its dE (so they cancel in the sums)."""
    residuals = []
    for s in sittings:
        res = s["W_push"] + s["E_fed"] - s["dE_kin"] - s["dE_elastic"] - s["dE_pot"] - s["D_total"]
        put_in = float(s["W_push"][-1] + s["E_fed"][-1])
        residuals.append(float(np.abs(res).max() / put_in) if put_in > 0 else float("nan"))
    totals = {term: sum(float(s[term][-1]) for s in sittings) / length for term in BUDGET_TERMS}
    stored = totals["dE_kin"] + totals["dE_elastic"] + totals["dE_pot"]
    totals["residual"] = totals["W_push"] + totals["E_fed"] - stored - totals["D_total"]
    return {"sittings": len(sittings), "max_residual_over_input": max(residuals),
            "per_sitting_max_residual_over_input": residuals, "length_m": float(length),
            "per_metre_J_per_m": totals,
            "delta_reached": float(sittings[-1]["delta"][-1])}
