"""Time to solution: the two-floe thickness sweep (input_decks/two_floe_2d) and the 3D ridge.

The two-floe deck runs here at its own default resolution at every thickness of the sweep
driver (icedem.sweep), through the one deck runner (icedem.deck.run) with only ``-var``
settings: a first run with a push of ``fraction`` of the full distance and no ramp
(``-var dpush``, ``-var tramp 0``) prints the deck's own time step dt, and a second run pushes
exactly ``steps`` steps (dpush = steps dt vpush / h), whose LAMMPS loop time is the measured
rate. The full push is the deck's npush = (dpush h / vpush + tramp/2) / dt steps, and
core-hours = steps x ranks x (seconds per step) / 3600, summed over the thicknesses.
"""

import re
from pathlib import Path

from icedem import deck as icedem_deck

from . import logparse, runner

DECK_NAME = "two_floe_2d"
# the deck's defaults that set its step count (checked against the deck text at run time)
_KEYS = ("h", "nlayers", "Lell", "vpush", "dpush", "tramp")


RIDGE_LENGTHS = (10.0, 30.0, 60.0)      # the study's ridge lengths L (m)
RIDGE_DT_PUBLISHED = 6e-6                # the study's time step (s)


def ridge(decks: Path, workdir: Path, steps, warm, nice, log):
    """The 3D ridge deck at the study's full size (icedem.ridge.runs.SIZES["full"]: a 100 m floe
    fed in 30 m at a time) for each ridge length L, through the one deck runner: a first sitting
    pushes ``warm`` steps and writes its restart file, a second resumes from it for ``steps``
    timed steps (its own "Loop time"); the measured seconds per step give the core-hours of the
    full push (delta = 60 m at the deck's speed), with the deck's time step and the published one."""
    deck = decks / "ridge_3d" / "in.ridge_3d"
    if not deck.exists():
        found = sorted(p.name for p in decks.glob("*ridge*")) if decks.exists() else []
        note = ("no 3D ridge deck in input_decks/ yet, so its time to solution (delta = 60 m at "
                "0.16 m/s with the deck's time step, and against the published time step of "
                "6e-6 s) is not measured")
        if found:
            note += f" (found {', '.join(found)}, but not ridge_3d/in.ridge_3d)"
        return {"status": "missing", "note": note}
    from icedem.ridge import runs as ridge_runs

    defaults = icedem_deck.defaults(deck)
    v, dt = defaults["v"], ridge_runs.DeckParams().dt
    full = ridge_runs.SIZES["full"]
    full_steps = round(full["delta"] / (v * dt))
    pub_steps = round(full["delta"] / (v * RIDGE_DT_PUBLISHED))
    res = {"status": "measured", "deck": "input_decks/ridge_3d/in.ridge_3d", "v": v, "dt": dt,
           "full_push_steps": full_steps, "published_dt_steps": pub_steps, "runs": []}
    lines = []
    for L in RIDGE_LENGTHS:
        wd = workdir / f"L{L:g}"
        variables = dict(ridge_runs.variables_for(L, "full"), dump_every=0, geo_every=0,
                         thermo_every=steps, delta_stop=v * dt * warm)
        log(f"  ridge_3d at full size, L = {L:g} m: {warm} + {steps} steps from the start of the push")
        icedem_deck.run(deck, wd, variables, nice=nice, timeout=1800, log="log.warm.lammps")
        variables.update(delta_stop=v * dt * (warm + steps), resume=1, restart_file="ridge.restart.final")
        timed = icedem_deck.run(deck, wd, variables, nice=nice, timeout=1800, log="log.timed.lammps")
        runs = [r for r in logparse.run_summaries(timed.log) if "sections" in r]
        if not runs:
            raise runner.RunFailed(f"ridge_3d L = {L:g}: no timed run in the log")
        run = runs[-1]
        sps = run["loop_time_s"] / run["steps"]
        cpu = run.get("cpu_use_percent")
        ch = full_steps * sps / 3600
        ch_pub = pub_steps * sps / 3600
        entry = {"L": L, "atoms": run["atoms"], "steps": run["steps"],
                 "loop_time_s": run["loop_time_s"], "cpu_use_percent": cpu,
                 "seconds_per_step": sps, "core_hours_full": ch,
                 "core_hours_full_cpu_normalised": ch * cpu / 100 if cpu else None,
                 "core_hours_published_dt": ch_pub,
                 "shares_percent": {k: x["total_percent"] for k, x in run["sections"].items()}}
        res["runs"].append(entry)
        lines.append(
            f"- L = {L:g} m: {run['atoms']} particles, {run['steps']} steps in "
            f"{run['loop_time_s']:.3g} s on 1 rank (CPU use {cpu} %), {sps * 1e3:.3g} ms per "
            f"step; the full push is {ch:.3g} core-hours with the deck's dt = {dt:g} s"
            + (f" ({ch * cpu / 100:.3g} scaled by the CPU share)" if cpu else "")
            + f", {ch_pub:.3g} core-hours with the published dt = {RIDGE_DT_PUBLISHED:g} s")
    lines.insert(0, f"- the full push, delta = {full['delta']:g} m at v = {v:g} m/s, is "
                    f"{full_steps} steps of the deck's dt = {dt:g} s, or {pub_steps} steps of "
                    f"the published dt = {RIDGE_DT_PUBLISHED:g} s; a {full['sheet_len']:g} m floe "
                    f"fed in {full['active_len']:g} m at a time (icedem.ridge's full size)")
    lines.append("- the rate is measured at the start of the push, before the ridge has "
                 "formed; mid-ridging there are more contacts and broken bonds, so these are "
                 "lower bounds")
    total = sum(r["core_hours_full"] for r in res["runs"])
    res["summary"] = (f"{total:.3g} core-hours for the three full-size ridge runs (L = "
                      f"{', '.join(f'{L:g}' for L in RIDGE_LENGTHS)} m) with the deck's time "
                      f"step; {sum(r['core_hours_published_dt'] for r in res['runs']):.3g} "
                      "with the published one; extrapolated from measured step rates")
    res["lines"] = lines
    return res


_DECK_STEP = re.compile(r"two_floe_2d: critical step .* dt ([-+.0-9eE]+) s, (\d+) steps")


def full_push_steps(p, h, dt):
    """The deck's own count of push steps (its ``npush`` line) at thickness h and step dt."""
    return round((p["dpush"] * h / p["vpush"] + 0.5 * p["tramp"]) / dt)


def sweep_thicknesses():
    try:
        from icedem import sweep
        return {"full": list(sweep.FULL_THICKNESSES), "source": "icedem.sweep.FULL_THICKNESSES"}
    except Exception:  # the driver is not there (yet): fall back to the deck's own thickness
        return {"full": None, "source": "icedem.sweep not found: the deck's default thickness only"}


def _two_floe_at(deck, p, h, workdir, steps, fraction, nice, log):
    """Two runs of the deck at thickness h (no ramp): one with its push cut to ``fraction`` of
    the full distance gives the deck's time step; the other pushes exactly ``steps`` steps, the
    timed ones. The deck's log gives its time step, particle count and rate."""
    def push(wd, dpush):
        res = icedem_deck.run(deck, wd, {"h": h, "dpush": f"{dpush:.17g}", "tramp": 0,
                                         "nout": max(steps, 1)}, nice=nice, timeout=1800)
        found = _DECK_STEP.search(res.log)
        runs = [r for r in logparse.run_summaries(res.log) if "sections" in r]
        if not runs or not found:
            raise ValueError(f"the two-floe run at h = {h:g} m printed no timed run or step line")
        return float(found.group(1)), int(found.group(2)), runs[-1]

    log(f"  two-floe deck at h = {h:g} m, push shortened to {fraction:g} of its distance "
        f"(its time step), then {steps} timed steps")
    dt, short, _ = push(workdir / "dt", fraction * p["dpush"])
    dt_timed, nsteps, run = push(workdir / "timed", steps * dt * p["vpush"] / h)
    if nsteps != steps or run["steps"] != steps or dt_timed != dt:
        raise ValueError(f"the two-floe run at h = {h:g} m pushed {run['steps']} steps of "
                         f"{dt_timed:g} s, not {steps} of {dt:g} s")
    full = full_push_steps(p, h, dt)
    sps = run["loop_time_s"] / run["steps"]
    return {"h": h, "dt": dt, "atoms": run["atoms"], "measured_steps": run["steps"],
            "shortened_push_steps": short, "push_steps": full,
            "loop_time_s": run["loop_time_s"], "cpu_use_percent": run.get("cpu_use_percent"),
            "seconds_per_step": sps, "core_hours": full * sps / 3600,
            "core_hours_cpu_normalised": (full * sps / 3600 * run["cpu_use_percent"] / 100
                                          if run.get("cpu_use_percent") else None),
            "shares_percent": {k: v["total_percent"] for k, v in run["sections"].items()}}


def two_floe(decks: Path, workdir: Path, steps, fraction, nice, log):
    """The two-floe sweep's core-hours: the deck run at every thickness of the sweep driver
    (atoms and time step change with h), each for a short push whose last steps are timed."""
    deck = decks / DECK_NAME / f"in.{DECK_NAME}"
    if not deck.exists():
        return {"status": "missing",
                "note": f"input_decks/{DECK_NAME}/in.{DECK_NAME} does not exist yet: the thickness "
                        "sweep is not measured"}
    p = {k: v for k, v in icedem_deck.defaults(deck).items() if k in _KEYS}
    if set(p) != set(_KEYS):
        return {"status": "unreadable",
                "note": f"the deck's defaults of {sorted(set(_KEYS) - set(p))} could not be read"}
    th = sweep_thicknesses()
    hs = th["full"] or [p["h"]]
    per_h = [_two_floe_at(deck, p, h, workdir / f"h{h:g}", steps, fraction, nice, log) for h in hs]
    first = per_h[0]
    total = sum(r["core_hours"] for r in per_h)
    res = {"status": "measured", "deck": f"input_decks/{DECK_NAME}/in.{DECK_NAME}",
           "defaults": p, "thickness_source": th["source"], "per_thickness": per_h,
           "measured_steps": first["measured_steps"],
           "shortened_push_steps": first["shortened_push_steps"],
           "push_steps_per_thickness": first["push_steps"],
           "sweep": {"thicknesses": hs, "runs": len(hs), "core_hours_total": total}}
    lines = [f"- the deck at its defaults ({p['nlayers']:g} rows, floes {p['Lell']:g} flexural "
             f"lengths long, pushed {p['dpush']:g} h at {p['vpush']:g} m/s after a {p['tramp']:g} s "
             "ramp), run at each thickness of the sweep for a push (no ramp) of exactly "
             f"{steps} steps, timed on 1 rank:"]
    for r in per_h:
        lines.append(f"  - h = {r['h']:g} m: {r['atoms']} particles, dt {r['dt']:.3g} s, "
                     f"{r['seconds_per_step'] * 1e3:.3g} ms per step (CPU use "
                     f"{r['cpu_use_percent']} %); the full push is {r['push_steps']} steps, "
                     f"{r['core_hours'] * 60:.3g} core-minutes"
                     + (f" ({r['core_hours_cpu_normalised'] * 60:.3g} scaled by the CPU share)"
                        if r["core_hours_cpu_normalised"] else ""))
    lines.append("- the timed steps are the first of the push, before any bond has broken; with "
                 "broken bonds there are more contacts, so these are lower bounds")
    res["summary"] = (f"{total:.3g} core-hours for the thickness sweep at the deck's default "
                      "resolution, extrapolated from measured step rates")
    res["lines"] = lines
    return res
