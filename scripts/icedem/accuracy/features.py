"""What a scene leaves out: the cost of each optional term of the model, and what leaving it out
changes, on one real scene (the 3D ridge at its tiny size).

    python -m icedem.accuracy.features                 (docs/accuracy/features.md, ~10 runs)
    python -m icedem.accuracy.features --delta-stop 1.6   (a shorter push)

The full model is the deck with every optional term on: its own (breaking, bond and contact
damping, friction, rolling resistance, the plastic limit, form drag, buoyancy of the true column
shape) and the ones it leaves off (Timoshenko shear flexibility, skin and rotational drag).
Each variant leaves one term out. For each: the wall time against the full model's, and the
change of the scene's headline outputs (mean and largest F/L, broken bonds, keel depth). The
ridge is chaotic once ice breaks, so the full model is also run at three more seeds (other
realisations of its uneven edge and jitter): a change within twice their standard deviation is
not resolved.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from icedem import deck, env

DECK = "ridge_3d"
#: the tiny scene of icedem.ridge: a 4 m ridge, a 14 m sheet (8 m of it simulated at a time)
SCENE = dict(L=4.0, sheet_len=14.0, active_len=8.0, delta=3.2, thermo_every=1000)
OTHER_SEEDS = (7, 11, 13)
FULL = "full model"


@dataclass
class Term:
    """One optional term: leaving it out is ``variables`` (deck -var settings) and ``edits``
    (regex, replacement) on the full model's text; ``full_edits`` switch it on in the full
    model where the deck leaves it off."""
    name: str
    what: str
    variables: dict = field(default_factory=dict)
    edits: list = field(default_factory=list)
    full_edits: list = field(default_factory=list)


BOND_STYLE = r"^(bond_style ice/beam)(.*)$"
DRAG_FIX = r"^(fix water sheet ice/drag \$\{rho_w\} \$\{Cd\} 0\.0)( shape column)"
DRAG_SHAPE = r"^(fix water sheet ice/drag .*?) shape column \$\{h\} \$\{rho_i\}"
FLOAT_FIX = r"^(fix float sheet ice/buoyancy \$\{rho_w\} 0\.0 g \$\{gravity\}) shape column \$\{h\} \$\{rho_i\}"

TERMS = [
    Term("breaking", "bonds never break (ice/beam break no)", edits=[(BOND_STYLE, r"\1\2 break no")]),
    Term("bond damping", "zeta_b = 0", variables={"zeta_b": 0.0}),
    Term("contact damping", "zeta_c = 0", variables={"zeta_c": 0.0}),
    Term("friction", "mu = 0 (sliding and on the rigid floe)", variables={"mu": 0.0}),
    Term("rolling resistance", "mu_r = 0", variables={"mu_r": 0.0}),
    Term("plastic limit", "sigma_p = 0 (no crushing limit on ice-ice contacts)",
         variables={"sigma_p": 0.0}),
    Term("Timoshenko", "Euler-Bernoulli beams (the deck's default; the full model adds shear "
         "flexibility)", full_edits=[(BOND_STYLE, r"\1\2 timoshenko yes")]),
    Term("skin and rotational drag", "form drag only (the deck's default; the full model adds "
         "skin 0.003 and rotational 0.1)",
         full_edits=[(DRAG_FIX, r"\1 skin 0.003 rotational 0.1\2")]),
    Term("form drag", "Cd = 0 (no water drag; skin and rotational drag are left on)",
         variables={"Cd": 0.0}),
    Term("buoyancy shape", "spheres' buoyancy instead of the true column's: a sphere of diameter "
         "a displaces (pi/6) a^3 rho_w = 453 kg, less than a sheet particle's column mass "
         "rho_i h (sqrt(3)/2) a^2 = 683 kg, so it cannot float the sheet",
         edits=[(FLOAT_FIX, r"\1 shape sphere"), (DRAG_SHAPE, r"\1")]),
]


def _apply(text: str, edits: list, term: str) -> str:
    """Each edit on every line it matches (the deck may set a style twice: before its bonds are
    made and for the run)."""
    for pattern, repl in edits:
        text, n = re.subn(pattern, repl, text, flags=re.M)
        if n == 0:
            raise ValueError(f"features: the deck {DECK} has no line for '{term}' ({pattern})")
    return text


def full_text(without: Term | None = None) -> str:
    """The full model: the deck with every term of TERMS on (but ``without``'s)."""
    text = deck.path(DECK).read_text()
    for term in TERMS:
        if term is not without:
            text = _apply(text, term.full_edits, term.name)
    return text


def variant_text(term: Term) -> str:
    """The full model with ``term`` left out."""
    return _apply(full_text(without=term), term.edits, term.name)


def headline(record: Path, delta_from: float) -> dict:
    """Mean and largest F/L over delta >= delta_from, broken bonds and keel depth at the end."""
    data = np.loadtxt(record, comments="#", ndmin=2)
    delta, f_per_l, broken, z_min = data[:, 1], data[:, 2], data[:, 4], data[:, 9]
    window = delta >= delta_from
    return {"mean F/L (kN/m)": float(f_per_l[window].mean() / 1e3),
            "max F/L (kN/m)": float(f_per_l.max() / 1e3),
            "broken bonds": float(broken[-1]),
            "keel depth (m)": float(-z_min.min())}


def run_variant(name: str, text: str, variables: dict, workdir: Path, delta_stop: float) -> dict:
    settings = {**SCENE, "delta_stop": delta_stop, **variables, "outdir": "."}
    result = deck.run(DECK, workdir, settings, text=text, nice=5, check=False)
    if result.failed:
        error = re.findall(r"^ERROR.*$", result.log, flags=re.M)
        out = {"failed": error[-1] if error else f"exit code {result.returncode}",
               "wall (s)": result.wall_s}
        print(f"features: {name}: the run fails: {out['failed']}", flush=True)
        return out
    out = headline(workdir / "ridge_force.txt", delta_stop / 2)
    out["wall (s)"] = result.wall_s
    print(f"features: {name}: {out}", flush=True)
    return out


def seed_row(seed: int) -> str:
    return f"{FULL}, seed {seed}"


def study(workdir: Path, delta_stop: float) -> dict:
    rows = {FULL: run_variant(FULL, full_text(), {}, workdir / "full", delta_stop)}
    for seed in OTHER_SEEDS:
        rows[seed_row(seed)] = run_variant(seed_row(seed), full_text(), {"seed": seed},
                                           workdir / f"seed{seed}", delta_stop)
    for term in TERMS:
        rows[term.name] = run_variant(term.name, variant_text(term), term.variables,
                                      workdir / re.sub(r"\W+", "_", term.name), delta_stop)
    return rows


def spread(rows: dict, key: str) -> float:
    """The standard deviation of an output over the full model's realisations."""
    return float(np.std([rows[FULL][key]] + [rows[seed_row(s)][key] for s in OTHER_SEEDS], ddof=1))


def markdown(rows: dict, command: str, delta_stop: float) -> str:
    full = rows[FULL]
    keys = [k for k in full if k != "wall (s)"]
    walls = [full["wall (s)"]] + [rows[seed_row(s)]["wall (s)"] for s in OTHER_SEEDS]
    wall_spread = float(np.std(walls, ddof=1) / np.mean(walls))
    sigma = {k: spread(rows, k) for k in keys}
    lines = ["# What a scene leaves out", "",
             f"Written by `{command}`: {DECK} at its tiny size ({SCENE['L']:g} m ridge, "
             f"{SCENE['sheet_len']:g} m sheet), pushed {delta_stop:g} m; means over the second "
             "half of the push. Each row leaves one term out of the full model "
             "(icedem.accuracy.features); 'time' is its wall time over the full model's at the "
             "same seed, the other columns the change of each output against that run. "
             f"The full model at {len(OTHER_SEEDS)} more seeds gives the "
             "scene's realisation-to-realisation standard deviation σ (its row); a change "
             "marked **bold** exceeds 2σ, the others are within the spread of realisations and "
             "not resolved at this size. The full model's wall time itself varies by "
             f"{wall_spread:.0%} (σ/mean) between seeds, as the rubble differs: time ratios "
             f"within 1 ± {2 * wall_spread:.2f} do not resolve a cost.", "",
             "| left out | what | time / full | " + " | ".join(f"Δ {k}" for k in keys) + " |",
             "|---|---|---|" + "---|" * len(keys),
             f"| (none: {FULL}) | seed of the deck | 1 ({full['wall (s)']:.0f} s) | " +
             " | ".join(f"{full[k]:.3g}" for k in keys) + " |",
             f"| (σ over {1 + len(OTHER_SEEDS)} seeds) | seeds {', '.join(str(s) for s in OTHER_SEEDS)} "
             f"and the deck's | σ/mean {wall_spread:.2f} | " + " | ".join(f"{sigma[k]:.3g}" for k in keys) + " |"]
    for term in TERMS:
        row = rows[term.name]
        if "failed" in row:
            lines.append(f"| {term.name} | {term.what} | – | the run fails: "
                         f"{row['failed'][:160]} |" + " |" * (len(keys) - 1))
            continue
        cells = []
        for k in keys:
            change = row[k] - full[k]
            text = f"{change:+.3g}" + (f" ({change / full[k]:+.0%})" if full[k] else "")
            cells.append(f"**{text}**" if abs(change) > 2 * sigma[k] else text)
        lines.append(f"| {term.name} | {term.what} | {row['wall (s)'] / full['wall (s)']:.2f} | " +
                     " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.accuracy.features", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--delta-stop", type=float, default=3.2,
                        help="ice pushed (m) before each run stops (default 3.2, the tiny "
                             "scene's whole push)")
    parser.add_argument("--out", type=Path, default=env.ROOT / "docs" / "accuracy",
                        help="where features.md and features.json go (default docs/accuracy)")
    parser.add_argument("--work", type=Path, default=env.ROOT / "build" / "accuracy-features",
                        help="scratch directory of the runs")
    args = parser.parse_args(argv)
    start = time.time()
    rows = study(args.work, args.delta_stop)
    args.out.mkdir(parents=True, exist_ok=True)
    command = "python -m icedem.accuracy.features " + " ".join(argv if argv is not None else sys.argv[1:])
    (args.out / "features.md").write_text(markdown(rows, command.strip(), args.delta_stop))
    (args.out / "features.json").write_text(json.dumps(rows, indent=1) + "\n")
    print(f"features: {len(rows)} runs in {time.time() - start:.0f} s -> {args.out / 'features.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
