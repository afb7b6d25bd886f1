"""Tables, figures and the Markdown page of the accuracy study."""

from __future__ import annotations

import csv
from pathlib import Path

from icedem.plotting import pyplot, save_figure


def write_csv(path: Path, result: dict) -> Path:
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([result["variable"], "dt_s", "value", "analytic", "relative_error", "wall_s"])
        for p in result["points"]:
            w.writerow([f"{p['setting']:g}", f"{p['setting'] * result['critical_s']:.6g}",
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
    ax.set_ylabel(f"relative error of the {result['quantity'].split(' (')[0]}")
    order = result["observed_order"]
    ax.set_title(f"{result['case']}: labels = {result['variable']}\n"
                 f"order observed {order:.2f}" if order is not None else
                 f"{result['case']}: labels = {result['variable']}\nerror at round-off",
                 fontsize=9)
    ax.grid(alpha=0.3, which="both")
    save_figure(fig, path, dpi=100)
    return path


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
                   f"{r['max_error']:.2e} | {ch['0.1']} | {ch['0.05']} | {ch['0.01']} |")
    out += ["", "The cheapest setting is the largest step factor whose error is within the "
            "target (— if none is); an error target is met at every stable step where the "
            "column shows the coarsest setting.", ""]
    for r in results:
        out += [f"## {r['case']}: {r['title']}", "",
                f"Analytic {r['quantity']}: {r['analytic']:.10g}. Reference step: "
                f"{r['critical_s']:.6g} s. Expected order: {_order(r['expected_order'])} "
                f"({r['derivation']}). Observed: {_order(r['observed_order'])}.", "",
                f"![{r['case']}](accuracy/{r['case']}.png)", "",
                f"| {r['variable']} | value | relative error | wall (s) |", "|---|---|---|---|"]
        for p in r["points"]:
            out.append(f"| {p['setting']:g} | {p['value']:.10g} | {p['error']:.3e} | "
                       f"{p['wall_s']:.2f} |")
        out.append("")
    return "\n".join(out) + "\n"
