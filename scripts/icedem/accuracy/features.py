"""What a scene leaves out: the cost of each optional term of the model, and what leaving it out
changes, on one real scene (the 3D ridge at its tiny size).

    python -m icedem.accuracy.features                 (docs/accuracy/features.md, ~10 runs)
    python -m icedem.accuracy.features --delta-stop 0.4   (a shorter push)

The full model is the deck with every optional term on: its own (breaking, bond and contact
damping, friction, rolling resistance, the plastic limit, form drag, buoyancy of the true column
shape) and the ones it leaves off (Timoshenko shear flexibility, skin and rotational drag).
Each variant leaves one term out. For each: the wall time against the full model's, and the
change of the scene's headline outputs (mean and largest F/L, broken bonds, keel depth). The
ridge is chaotic once ice breaks, so the full model is also run at a second seed (another
realisation of its uneven edge and jitter): a change smaller than that one is not resolved.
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
SECOND_SEED = 7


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
    Term("buoyancy shape", "spheres' buoyancy instead of the true column's",
         edits=[(FLOAT_FIX, r"\1 shape sphere"), (DRAG_SHAPE, r"\1")]),
]


def _apply(text: str, edits: list, term: str) -> str:
    for pattern, repl in edits:
        text, n = re.subn(pattern, repl, text, count=1, flags=re.M)
        if n != 1:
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
    result = deck.run(DECK, workdir, settings, text=text, nice=5)
    out = headline(workdir / "ridge_force.txt", delta_stop / 2)
    out["wall (s)"] = result.wall_s
    print(f"features: {name}: {out}", flush=True)
    return out


def study(workdir: Path, delta_stop: float) -> dict:
    rows = {"full model": run_variant("full model", full_text(), {}, workdir / "full", delta_stop),
            f"full model, seed {SECOND_SEED}": run_variant(
                "second seed", full_text(), {"seed": SECOND_SEED}, workdir / "seed", delta_stop)}
    for term in TERMS:
        rows[term.name] = run_variant(term.name, variant_text(term), term.variables,
                                      workdir / re.sub(r"\W+", "_", term.name), delta_stop)
    return rows


def markdown(rows: dict, command: str, delta_stop: float) -> str:
    full = rows["full model"]
    keys = [k for k in full if k != "wall (s)"]
    lines = ["# What a scene leaves out", "",
             f"Written by `{command}`: {DECK} at its tiny size ({SCENE['L']:g} m ridge, "
             f"{SCENE['sheet_len']:g} m sheet), pushed {delta_stop:g} m; means over the second "
             "half of the push. Each row leaves one term out of the full model "
             "(icedem.accuracy.features); 'time' is its wall time over the full model's, the "
             "other columns the change of each output against the full model. The second row "
             "is the full model at another seed: changes of that size are the scene's "
             "realisation-to-realisation spread, not the term's effect.", "",
             "| left out | what | time / full | " + " | ".join(f"Δ {k}" for k in keys) + " |",
             "|---|---|---|" + "---|" * len(keys),
             f"| (none: full model) | – | 1 ({full['wall (s)']:.0f} s) | " +
             " | ".join(f"{full[k]:.3g}" for k in keys) + " |"]
    what = {t.name: t.what for t in TERMS}
    for name, row in rows.items():
        if name == "full model":
            continue
        cells = []
        for k in keys:
            change = row[k] - full[k]
            rel = f" ({change / full[k]:+.0%})" if full[k] else ""
            cells.append(f"{change:+.3g}{rel}")
        lines.append(f"| {name} | {what.get(name, 'another realisation')} | "
                     f"{row['wall (s)'] / full['wall (s)']:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.accuracy.features", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--delta-stop", type=float, default=1.6,
                        help="ice pushed (m) before each run stops (default 1.6)")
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
