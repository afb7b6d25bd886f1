"""Time to solution: the two-floe thickness sweep (input_decks/two_floe_2d) and the 3D ridge.

The two-floe deck runs here at its own default size, with its push shortened to ``fraction`` of
the full push distance (``-var dpush``; everything else at the deck's defaults), and the last
``steps`` steps of that push are timed (the deck's final ``run ${npush}`` is split in two, the
first part untimed): so the rate is measured with the floes in contact and breaking, not on the
approach. Its measured seconds per step then give the cost of the whole sweep: the deck's step count for each thickness (computed
with the deck's own formulas, npush = dpush h / vpush / dt with dt = dtfactor d / sqrt(E/rho_i)
and d = h / nlayers) times the thicknesses of the sweep driver (icedem.sweep), in core-hours:
core-hours = steps x ranks x (seconds per step) / 3600.
"""

import math
import re
from pathlib import Path

from icedem import deck as icedem_deck

from . import logparse, runner

DECK_NAME = "two_floe_2d"
# the deck's defaults that set its step count (checked against the deck text at run time)
_KEYS = ("h", "nlayers", "Lratio", "vpush", "dpush", "E", "rho_i", "dtfactor")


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


def push_steps(p):
    """The deck's step count of the push, from its own formulas."""
    d = p["h"] / p["nlayers"]
    dt = p["dtfactor"] * d / math.sqrt(p["E"] / p["rho_i"])
    return round(p["dpush"] * p["h"] / p["vpush"] / dt), dt


def sweep_thicknesses():
    try:
        from icedem import sweep
        return {"full": list(sweep.FULL_THICKNESSES), "demo": list(sweep.DEMO_THICKNESSES),
                "demo_params": dict(sweep.DEMO), "source": "icedem.sweep.FULL_THICKNESSES"}
    except Exception:  # the driver is not there (yet): fall back to the deck's own thickness
        return {"full": None, "demo": [], "demo_params": {},
                "source": "icedem.sweep not found: the deck's default thickness only"}


def two_floe(decks: Path, workdir: Path, steps, fraction, nice, log):
    deck = decks / DECK_NAME / f"in.{DECK_NAME}"
    if not deck.exists():
        return {"status": "missing",
                "note": f"input_decks/{DECK_NAME}/in.{DECK_NAME} does not exist yet: the thickness "
                        "sweep is not measured"}
    text = deck.read_text()
    p = {k: v for k, v in icedem_deck.defaults(deck).items() if k in _KEYS}
    if set(p) != set(_KEYS):
        return {"status": "unreadable",
                "note": f"the deck's defaults of {sorted(set(_KEYS) - set(p))} could not be read"}
    full_steps, dt = push_steps(p)
    short_steps = max(steps + 1, round(fraction * full_steps))
    dpush_short = p["dpush"] * short_steps / full_steps
    split = re.compile(r"^run\s+\$\{npush\}\s*$", flags=re.M)
    window = "the whole shortened push"
    if len(split.findall(text)) == 1:
        text = split.sub(f"run $(v_npush-{steps}) post no\nrun {steps}", text)
        window = (f"its last {steps} steps, ending {100 * short_steps / full_steps:.0f} % into "
                  "the push")
    # run the deck in its own directory, with its outputs there; one record row per window
    workdir.mkdir(parents=True, exist_ok=True)
    head = (f"variable dpush index {dpush_short:.10g}\nvariable prefix index {workdir}/\n"
            f"variable nout index {steps}\n")
    log(f"  two-floe deck at its defaults, push shortened to {short_steps} steps "
        f"(dpush {dpush_short:.3g}); timed: {window}")
    out_log, wall = runner.run_deck(head + text, workdir, nranks=1, nice=nice, timeout=1800)
    runs = [r for r in logparse.run_summaries(out_log) if "sections" in r]
    if not runs:
        return {"status": "failed", "note": "the two-floe run printed no timed run"}
    run = runs[-1]
    s_per_step = run["loop_time_s"] / run["steps"]
    res = {"status": "measured", "deck": f"input_decks/{DECK_NAME}/in.{DECK_NAME}",
           "window": window, "shortened_push_steps": short_steps,
           "defaults": p, "dt": dt, "push_steps_per_thickness": full_steps,
           "measured_steps": run["steps"], "atoms": run["atoms"],
           "loop_time_s": run["loop_time_s"], "cpu_use_percent": run.get("cpu_use_percent"),
           "seconds_per_step": s_per_step, "shares_percent":
               {k: v["total_percent"] for k, v in run["sections"].items()}}
    th = sweep_thicknesses()
    res["thickness_source"] = th["source"]
    # with nlayers and Lratio fixed, atoms and steps do not depend on h, so one rate serves all
    if th["full"] is None:
        th["full"] = [p["h"]]
    per_run_h = full_steps * s_per_step / 3600
    cpu = run.get("cpu_use_percent")
    cpu_total = per_run_h * len(th["full"]) * cpu / 100 if cpu else None
    res["sweep"] = {"thicknesses": th["full"], "runs": len(th["full"]),
                    "core_hours_per_thickness": per_run_h,
                    "core_hours_total": per_run_h * len(th["full"]),
                    "core_hours_total_cpu_normalised": cpu_total}
    lines = [
        f"- measured: {run['atoms']} particles, {run['steps']} steps ({window}) in "
        f"{run['loop_time_s']:.3g} s on 1 rank (CPU use {run.get('cpu_use_percent')} %): "
        f"{s_per_step * 1e3:.3g} ms per step, {run['atoms'] * run['steps'] / run['loop_time_s'] / 1e6:.3g} M "
        f"atom-steps/s; shares " + ", ".join(f"{k} {v['total_percent']:.0f} %"
                                             for k, v in run["sections"].items()
                                             if v["total_percent"] and v["total_percent"] >= 1),
        f"- the deck's push at its defaults (h = {p['h']:g} m, {p['nlayers']:g} layers, floes "
        f"{p['Lratio']:g} h long, pushed {p['dpush']:g} h at {p['vpush']:g} m/s, dt = {dt:.3g} s) "
        f"is {full_steps} steps for every h (dt scales with h like the push distance)",
        f"- the sweep over h = {', '.join(f'{h:g}' for h in th['full'])} m "
        f"({len(th['full'])} runs; {th['source']}): {per_run_h * 3600 / 60:.3g} min per thickness, "
        f"{res['sweep']['core_hours_total']:.3g} core-hours in all (1 rank each, the runs "
        f"side by side)" + (f"; scaled by the CPU share the measured run got ({cpu:g} %), "
                            f"{cpu_total:.3g} core-hours on an idle machine" if cpu_total else ""),
    ]
    if th["demo"]:
        dp = dict(p, **{k: float(v) for k, v in th["demo_params"].items() if k in p})
        demo_steps, _ = push_steps(dp)
        nl, lr = dp["nlayers"], dp["Lratio"]
        atoms_demo = int(2 * nl * round(lr * nl))
        # cost per atom-step taken from the measured run
        cps = run["loop_time_s"] / (run["steps"] * run["atoms"])
        demo_h = demo_steps * atoms_demo * cps / 3600
        res["demo"] = {"thicknesses": th["demo"], "steps_per_thickness": demo_steps,
                       "atoms": atoms_demo, "core_hours_total": demo_h * len(th["demo"])}
        lines.append(f"- `make demo` size ({nl:g} layers, {lr:g} h floes, {dp['dpush']:g} h push, "
                     f"{atoms_demo} particles, {demo_steps} steps per h, "
                     f"{len(th['demo'])} thicknesses): about {demo_h * len(th['demo']) * 60:.3g} "
                     f"core-minutes, scaled by atom-steps from the measured rate")
    res["summary"] = (f"{res['sweep']['core_hours_total']:.3g} core-hours for the full thickness "
                      f"sweep, extrapolated from a measured step rate")
    res["lines"] = lines
    return res
