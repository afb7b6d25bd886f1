"""Tables, figures and the Markdown page of the accuracy study."""

from __future__ import annotations

import csv
from pathlib import Path

from icedem.plotting import pyplot, save_figure


def write_csv(path: Path, result: dict) -> Path:
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([result["variable"], "dt_s", "value", "analytic",
                    "absolute_error" if result["absolute"] else "relative_error", "wall_s"])
        for p in result["points"]:
            dt = p["setting"] * result["critical_s"]
            w.writerow([f"{p['setting']:g}", f"{dt:.6g}" if dt > 0 else "",
                        f"{p['value']:.15g}", f"{result['analytic']:.15g}", f"{p['error']:.6e}",
                        f"{p['wall_s']:.4f}"])
    return path


def figure(path: Path, result: dict) -> Path:
    """Error against wall time, log-log, each point labelled with its setting."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 4.2))
    pts = result["points"]
    floor = 1e-16
    errs = [max(p["error"], floor) for p in pts]
    walls = [p["wall_s"] for p in pts]
    ax.loglog(walls, errs, "o-")
    for p, e, t in zip(pts, errs, walls):
        ax.annotate(f"{p['setting']:g}", (t, e), textcoords="offset points", xytext=(4, 4),
                    fontsize=8)
    ax.set_xlabel("wall time of the run (s)")
    kind = "absolute" if result["absolute"] else "relative"
    ax.set_ylabel(f"{kind} error of the {result['quantity'].split(' (')[0]}")
    order = result["observed_order"]
    ax.set_title(f"{result['case']}: labels = {result['variable']}\n"
                 f"order observed {order:.2f}" if order is not None else
                 f"{result['case']}: labels = {result['variable']}\nerror at round-off",
                 fontsize=9)
    ax.grid(alpha=0.3, which="both")
    save_figure(fig, path, dpi=100)
    return path


def _disagreement(r):
    return ("the error has not reached its asymptotic range at the finest setting run, so the "
            f"fitted slope (over settings at most {r['asymptotic']:g}) mixes regimes; the table "
            "shows where it starts to fall at the expected rate.")


def _reference(r):
    if r["critical_s"] > 0:
        return f"Reference step: {r['critical_s']:.6g} s."
    return f"Static: the time step does not enter; varied: the resolution ({r['variable']})."


def _setting(x):
    return "None" if x is None else f"{x:.3g}"


def _order(x):
    return "exact" if x is None else f"{x:.2f}"


def markdown(results: list, command: str, size: str) -> str:
    out = ["# Error against run time", "",
           f"Written by `{command}` (`--size {size}`). Each case runs at time steps from the "
           "critical step (or the natural time scale) down by 30x or more; its error is "
           "against the analytic value, its time the wall time of the run (engine start "
           "included). The figures plot error against that time, each point labelled with its "
           "setting; the CSV beside each figure holds the numbers.", "",
           "## Summary", "",
           "| case | varied | expected order | observed order | agrees | largest error | "
           "cheapest for 10 % | for 5 % | for 1 % |",
           "|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        ch = r["cheapest"]
        out.append(f"| {r['case']} | {r['variable']} | {_order(r['expected_order'])} | "
                   f"{_order(r['observed_order'])} | {'yes' if r['agrees'] else 'no'} | "
                   f"{r['max_error']:.2e} | {_setting(ch['0.1'])} | {_setting(ch['0.05'])} | "
                   f"{_setting(ch['0.01'])} |")
    out += ["", "The cheapest setting is the coarsest step factor or resolution whose error, and "
            "that of every finer one, is within the target (None if none is). Restitution errors are absolute "
            "(e is a number in [0, 1]), the others relative. These are steps of the cases' own "
            "reference (the critical step ice/timestep reports, 2/omega of the heave or of the "
            "undamped contact); the styles' own checks refuse steps beyond theirs, which for "
            "damped contacts lie well below 2/omega_n (docs/pair_ice_contact.md).", ""]
    for r in results:
        out += [f"## {r['case']}: {r['title']}", "",
                f"Analytic {r['quantity']}: {r['analytic']:.10g}. {_reference(r)} "
                f"Expected order: {_order(r['expected_order'])} "
                f"({r['derivation']}). Observed: {_order(r['observed_order'])}. Error: "
                f"{'absolute (e is a number in [0, 1])' if r['absolute'] else 'relative'}.", "",
                *([f"The observed order differs from the expected one: {_disagreement(r)}", ""]
                  if not r["agrees"] else []),
                f"![{r['case']}](accuracy/{r['case']}.png)", "",
                f"| {r['variable']} | value | {'absolute' if r['absolute'] else 'relative'} error "
                "| wall (s) |", "|---|---|---|---|"]
        for p in r["points"]:
            out.append(f"| {p['setting']:g} | {p['value']:.10g} | {p['error']:.3e} | "
                       f"{p['wall_s']:.2f} |")
        out.append("")
    return "\n".join(out) + "\n"
