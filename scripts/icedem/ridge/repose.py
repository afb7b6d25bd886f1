"""The slope angles ridge_3d's rubble stands at: input_decks/ridge_3d/in.repose, the tilting-bed
test (a random bed of the sheet's spheres, gravity tilted slowly until the bed flows, then back
until it stops), run for each rolling resistance.

``python -m icedem.ridge repose --mu-r 0 0.1 0.3`` runs the deck once per value and seed, and
writes ``repose.json`` (the angles of every run, and their means per mu_r) and
``repose_angles.png`` (the bed's downslope speed against the tilt). theta_start, where the bed
avalanches, is the angle of maximum stability of a bed at rest; theta_stop the angle at which
the flowing bed comes to rest again; a pile's angle of repose lies between them. Before the
avalanche the bed slips and re-arrests: the first slip is the tilt at which it first moves
faster than v_stop; its creep is its mean downslope speed over 6-9 degrees of tilt.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np

from icedem import deck

DECK = deck.path("ridge_3d").with_name("in.repose")
_DONE = re.compile(r"^repose: done, theta_start (\S+) theta_stop (\S+) degrees, "
                   r"largest overlap (\S+) of the smaller radius, plastic contacts (\S+)", re.M)
_NO_FLOW = re.compile(r"^repose: done, no flow up to theta_max = (\S+) degrees", re.M)
_WALL = re.compile(r"^Total wall time: (\d+):(\d+):(\d+)", re.M)


def parse_log(text: str) -> dict:
    """The angles and checks of one run from its log: theta_start and theta_stop (degrees), the
    largest overlap (fraction of the smaller radius), the plastic contacts at the end and
    LAMMPS's total wall time (s); theta_start is None when the bed never flowed."""
    done = _DONE.search(text)
    wall = _WALL.search(text)
    wall_s = {"wall_s": float(int(wall[1]) * 3600 + int(wall[2]) * 60 + int(wall[3]))} if wall else {}
    if done:
        start, stop, overlap, plastic = (float(g) for g in done.groups())
        return {"theta_start": start, "theta_stop": stop, "overlap": overlap,
                "plastic_contacts": plastic, **wall_s}
    no_flow = _NO_FLOW.search(text)
    if no_flow:
        return {"theta_start": None, "theta_stop": None, "theta_max": float(no_flow.group(1)), **wall_s}
    raise ValueError("in.repose's log has no 'repose: done' line: the run did not finish")


def read_tilt(path: Path) -> np.ndarray:
    """repose_tilt.txt: rows of time (s), tilt (degrees), mean downslope speed (m/s), kinetic
    energy (J). fix print also writes at each run's setup, so a step can repeat; the last row
    of each time is kept."""
    rows = np.loadtxt(path, comments="#", ndmin=2)
    _, last = np.unique(rows[::-1, 0], return_index=True)
    return rows[len(rows) - 1 - last]


def first_slip(tilt: np.ndarray, v_stop: float) -> float | None:
    """The tilt (degrees) at which the bed first moves faster than v_stop on the way up: its
    first slip, which may re-arrest before the avalanche (None if it never does)."""
    rising = np.concatenate([[True], np.diff(tilt[:, 1]) > 0])
    moving = np.flatnonzero(rising & (tilt[:, 2] > v_stop))
    return float(tilt[moving[0], 1]) if len(moving) else None


#: the tilt range over which the creep below the avalanche is averaged (degrees)
CREEP_RANGE = (6.0, 9.0)


def creep_speed(tilt: np.ndarray, lo: float = CREEP_RANGE[0], hi: float = CREEP_RANGE[1]) -> float:
    """The bed's mean downslope speed (m/s) while the tilt rises from ``lo`` to ``hi`` degrees:
    its creep well below the avalanche."""
    rising = np.concatenate([[True], np.diff(tilt[:, 1]) > 0])
    inside = rising & (tilt[:, 1] >= lo) & (tilt[:, 1] <= hi)
    if not inside.any():
        raise ValueError(f"the tilt record never rises through {lo:g}-{hi:g} degrees")
    return float(tilt[inside, 2].mean())


def run_tilt(workdir: Path, variables: dict, nprocs: int = 1, nice: int = 0) -> dict:
    """Run in.repose in ``workdir`` with ``variables`` and return its angles (parse_log) and its
    wall time."""
    workdir = Path(workdir)
    result = deck.run(DECK, workdir, {**variables, "outdir": "."}, nprocs, check=False, nice=nice)
    if result.failed:
        errors = [ln for ln in (result.log + result.stdout).splitlines() if "ERROR" in ln]
        raise RuntimeError(f"in.repose failed in {workdir}: {errors[-1] if errors else result.stderr[-1000:]}")
    return {**parse_log(result.log), "wall_s": result.wall_s}


def summarise(rows: list) -> dict:
    """Per mu_r: the mean and the spread (max - min) over seeds of theta_start, theta_stop, the
    first slip and the creep, over the beds that flowed."""
    out = {}
    for mu_r in sorted({r["mu_r"] for r in rows}):
        group = [r for r in rows if r["mu_r"] == mu_r and r["theta_start"] is not None]
        if not group:
            out[f"{mu_r:g}"] = {"runs": 0}
            continue
        entry = {"runs": len(group)}
        for key in ("theta_start", "theta_stop", "first_slip", "creep_m_per_s"):
            values = np.array([r[key] for r in group])
            entry[key] = {"mean": float(values.mean()), "spread": float(values.max() - values.min())}
        out[f"{mu_r:g}"] = entry
    return out


def figure(rows: list, out: Path) -> None:
    """The bed's downslope speed against the tilt, one line per run, coloured by mu_r."""
    from icedem.plotting import pyplot, save_figure

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.2))
    values = sorted({r["mu_r"] for r in rows})
    colours = {m: plt.cm.viridis(i / max(1, len(values) - 1)) for i, m in enumerate(values)}
    labelled = set()
    for r in rows:
        tilt = read_tilt(Path(r["dir"]) / "repose_tilt.txt")
        label = None if r["mu_r"] in labelled else f"$\\mu_r$ = {r['mu_r']:g}"
        labelled.add(r["mu_r"])
        ax.semilogy(tilt[:, 1], np.maximum(np.abs(tilt[:, 2]), 1e-6), color=colours[r["mu_r"]], lw=0.8,
                    label=label)
    ax.axhline(rows[0]["v_start"], color="k", ls="--", lw=0.8, label="avalanche ($v_{start}$)")
    ax.axhline(rows[0]["v_stop"], color="k", ls=":", lw=0.8, label="stopped ($v_{stop}$)")
    ax.set_xlabel("tilt θ (degrees)")
    ax.set_ylabel("mean downslope speed (m/s)")
    ax.set_title("ridge_3d rubble: tilting bed, up until it flows, back until it stops")
    ax.legend(fontsize=8)
    save_figure(fig, out)


def study(out: Path, mu_r_values, seeds, variables: dict | None = None, nice: int = 10) -> dict:
    """Run the tilt for every mu_r and seed (a run already done is read back), write repose.json
    and the figure, and return the table."""
    out = Path(out)
    defaults = deck.defaults(DECK)
    v_start, v_stop = (float((variables or {}).get(k, defaults[k])) for k in ("v_start", "v_stop"))
    rows = []
    for mu_r in mu_r_values:
        for seed in seeds:
            rundir = out / f"mu_r{mu_r:g}_s{seed}"
            log = rundir / "log.lammps"
            if log.exists() and "repose: done" in log.read_text():
                result = parse_log(log.read_text())
            else:
                result = run_tilt(rundir, {**(variables or {}), "mu_r": mu_r, "seed": seed}, nice=nice)
            tilt = read_tilt(rundir / "repose_tilt.txt")
            slip = first_slip(tilt, v_stop) if result["theta_start"] else None
            rows.append({"mu_r": mu_r, "seed": seed, "dir": str(rundir), "v_start": v_start, "v_stop": v_stop,
                         "first_slip": slip, "creep_m_per_s": creep_speed(tilt), **result})
            print(f"repose: mu_r {mu_r:g}, seed {seed}: first slip {slip}, theta_start "
                  f"{result['theta_start']}, theta_stop {result['theta_stop']} degrees, creep "
                  f"{rows[-1]['creep_m_per_s']:.2g} m/s", flush=True)
    table = {"variables": variables or {}, "runs": [{k: v for k, v in r.items() if k != "dir"} for r in rows],
             "per_mu_r": summarise(rows)}
    (out / "repose.json").write_text(json.dumps(table, indent=1))
    figure(rows, out / "repose_angles.png")
    return table
