"""Recommended time steps per deck, from the closed-form studies.

A deck's step must be accurate for every mode it uses: its bonds (bending, torsion and breaking
cases), its contacts (the restitution case at the deck's contact damping ratio) and its heave
(the heave case). For each mode the recommendation is the factor, over the critical step that
mode's style itself checks (``compute ice/timestep all``, docs/compute_ice_timestep.md), at
which the mode's cases meet the deck's error target. A deck's default step is accurate enough
when ``dt <= factor x limit`` holds for every mode it uses.

The bond and heave cases already step in fractions of their styles' limits. The restitution
cases step in fractions of 2/omega_n of the undamped contact, which is longer than the style's
limit (its damped normal and tangential modes, docs/pair_ice_contact.md), so their factors are
converted with the ratio of the two, measured on the same impact by the style itself.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from icedem import deck, env

from . import cases

#: the closed-form cases that stand for each mode of a deck
MODE_CASES = {"bonds": ("bending_period", "torsion_period", "breaking_stretch"),
              "heave": ("heave_period",)}
RESTITUTION = "restitution_zeta"


@dataclass
class DeckAdvice:
    """What a deck uses, the accuracy it needs, and why."""
    modes: tuple        # of "bonds", "contacts", "heave"
    zeta_c: float       # its contact damping ratio (contacts only)
    target: float       # the error its headline outputs can bear in each mode
    why: str            # why that target
    resolution: str     # the resolution it should use, and the study behind it
    damping: str        # the damping it should use, and why


DECKS = {
    "drop_drift": DeckAdvice(
        ("heave",), 0.0, 0.01,
        "a closed-form deck: its draft and drift are checked to 1 %",
        "one sphere: none", "none: fix ice/drag dissipates the heave"),
    "two_floe_2d": DeckAdvice(
        ("bonds", "contacts", "heave"), 0.3, 0.05,
        "its peak force is quoted to 5 % between resolutions and steps",
        "6 rows through the thickness for the force at first failure (within 2.9 % of 8 rows; "
        "4 rows: 12 %); the peak force is not converged at any affordable resolution "
        "(input_decks/two_floe_2d/README.md, error against run time)",
        "bonds 0.1, contacts 0.3: numerical, to damp lattice ringing without changing the "
        "quasi-static push; halving or doubling either moves the force at first failure by "
        "at most 0.4 % (the peak by 6-21 %, as any perturbation of its break sequence does)"),
    "ridge_3d": DeckAdvice(
        ("bonds", "contacts", "heave"), 0.3, 0.05,
        "its force statistics are compared between ridge lengths to a few per cent",
        "one particle layer through the 0.95 m sheet, a = h, the study's mean beam length h "
        "(its Table 1; the plate's D matched by the beam width, input_decks/ridge_3d/README.md): "
        "the spacing sets the size of the rubble's blocks, so it is part of the study's model, "
        "not a refinement of it, and is not varied (a finer sheet would also need a layered "
        "lattice the deck does not build); the rigid face's particles 0.25 a: at 0.125 a the mean "
        "and std of F/L move by at most 0.9 spreads between realisations and the first loading by "
        "at most 1.5, but the sail height by 2.0-2.6 and the keel cross-section by 2.3-2.8 "
        "(spreads of two values; the face table below)",
        "contacts 0.3 (numerical: the paper gives no contact damping); bonds 0.75 (its Table 1): "
        "both halved, or raised to 0.6 and 1.0, the mean and std of F/L stay within the two "
        "realisations' range, while the one halved run broke 2.7 spreads more bonds (the damping "
        "table below)"),
    "floe_scale_2d": DeckAdvice(
        ("contacts",), 0.3, 0.10,
        "its localisation measures are compared between runs at 2 seed-to-seed standard "
        "deviations, far above 10 % errors of a contact's restitution",
        "whole floes as particles: no resolution parameter",
        "contacts 0.3: numerical"),
}


def restitution_case(zeta: float, names) -> str:
    """Of the case ``names``, the restitution case that stands for contacts of damping ratio
    ``zeta``: the one at the nearest ratio at or above it (more damping needs the smaller
    factor)."""
    above = [float(n[len(RESTITUTION):]) for n in names if n.startswith(RESTITUTION)]
    above = [z for z in above if z >= zeta - 1e-12]
    if not above:
        raise ValueError(f"no restitution case at or above zeta = {zeta}")
    return f"{RESTITUTION}{min(above):g}"


def contact_limit_ratio(zeta: float, workdir: Path) -> float:
    """The contact style's critical step over 2/omega_n of the undamped contact, on the
    restitution case's own impact, as the style reports it (compute ice/timestep all)."""
    text = (cases.impact_deck(0.5, zeta, 1e-9) + "compute dtall all ice/timestep all\n"
            "run 0\nprint \"limit $(c_dtall[2]:%.17g)\"\n")
    log = deck.run("impact_limit", Path(workdir) / f"zeta{zeta:g}", text=text).log
    return float(re.findall(r"^limit (\S+)$", log, flags=re.M)[-1]) * cases.contact_omega() / 2


def factors(results: list, advice: DeckAdvice, workdir: Path) -> dict:
    """mode -> the largest step factor over that mode's style limit that meets the target
    (capped at 1: the styles refuse steps beyond their limits), with the case that sets it."""
    by_case = {r["case"]: r for r in results}
    key = f"{advice.target:g}"
    out = {}
    for mode in advice.modes:
        if mode == "contacts":
            name = restitution_case(advice.zeta_c, by_case)
            setting = by_case[name]["cheapest"][key]
            ratio = contact_limit_ratio(advice.zeta_c, workdir)
            out[mode] = (None if setting is None else min(1.0, setting / ratio), name)
        else:
            picks = [(by_case[c]["cheapest"][key], c) for c in MODE_CASES[mode]]
            if any(s is None for s, _ in picks):
                out[mode] = (None, next(c for s, c in picks if s is None))
            else:
                out[mode] = min(picks)
    return out


#: the ridge's statistics at dt and dt/2 (``python -m icedem.ridge timestep``), when committed
RIDGE_TIMESTEP = env.ROOT / "input_decks" / "ridge_3d" / "results" / "timestep_check.json"


def ridge_timestep_lines(path: Path = RIDGE_TIMESTEP) -> list:
    """The ridge's time-step check as a table (mean over realisations at dt and dt/2, the change
    and the change over the larger spread between realisations), or a line saying it is missing;
    where some realisations ran at dt/4 too, a second table against dt/4 on them, the cost of
    each step, its figure and the cheapest step per error target."""
    import json

    if not path.exists():
        return ["The 3D ridge's statistics over realisations at dt and dt/2 are not measured "
                "yet (`python -m icedem.ridge timestep`)."]
    table = json.loads(path.read_text())
    lo, hi = table["window"]
    lines = [f"The 3D ridge at L = 10 m, realisations {', '.join(table['runs'])}, over δ = {lo:g}–{hi:g} m, "
             "at the deck's dt and at dt/2 (`python -m icedem.ridge timestep`, "
             "[input_decks/ridge_3d/results/README.md](../input_decks/ridge_3d/results/README.md), "
             "\"The time step\"); the runs differ step by step once ice breaks, so the means "
             "over realisations are compared against the spread between them:", "",
             "| statistic | dt | dt/2 | change | change / spread |", "|---|---|---|---|---|"]
    for key, row in table["statistics"].items():
        ratio = row["change_over_spread"]
        lines.append(f"| {key} | {row['dt']['mean']:.4g} | {row['dt/2']['mean']:.4g} | "
                     f"{row['relative_change']:+.1%} | {'–' if ratio is None else f'{ratio:+.2f}'} |")
    if "quarter_runs" not in table:
        return lines
    runs = ", ".join(table["quarter_runs"])

    def cost(label):
        timed = table["cpu_s"][label]
        return (f"{label} " + ", ".join(f"{t:.0f}" for t in timed.values()) + f" ({', '.join(timed)})"
                if timed else f"{label} not timed")
    lines += ["", f"Against dt/4, the reference step, on the realisations run at it ({runs}). CPU "
              f"seconds of each run timed to δ = {hi:g} m: {'; '.join(cost(k) for k in ('dt', 'dt/2', 'dt/4'))} "
              "(loop time x CPU use x ranks, from the logs; they vary by tens of per cent with what "
              "else shares the machine's two cores). The runs differ step by step once ice breaks, "
              "so a change is known only to about the spread between realisations, and no "
              "convergence order can be fitted to it (velocity Verlet's is 2 for a trajectory, "
              "which these statistics are not):", "",
              "| statistic | dt/4 | dt | dt/2 | dt against dt/4 | dt/2 against dt/4 | known to |",
              "|---|---|---|---|---|---|---|"]
    for key, row in table["statistics"].items():
        against = row["dt/4"]["against"]

        def cell(label):
            ratio, relative = against[label]["change_from_dt/4_over_spread"], against[label]["relative_change_from_dt/4"]
            return (f"{'–' if relative is None else f'{relative:+.1%}'}"
                    f" ({'–' if ratio is None else f'{ratio:+.2f}'} spreads)")
        known = row["dt/4"]["relative_uncertainty"]
        lines.append(f"| {key} | {row['dt/4']['mean']:.4g} | {against['dt']['mean_same_runs']:.4g} | "
                     f"{against['dt/2']['mean_same_runs']:.4g} | {cell('dt')} | {cell('dt/2')} | "
                     f"{'–' if known is None else f'{known:.1%}'} |")
    cheapest = table["cheapest_step_per_target"]
    lines += ["", "The cheapest step whose mean and std of F/L, broken bonds and deepest ice all "
              "lie within the target of dt/4's (unresolved: a target finer than one of these "
              "changes is known): " + "; ".join(
                  f"{float(t) * 100:g} %: {step or 'neither dt nor dt/2'}" for t, step in cheapest.items()) + ".",
              "", "![ridge time step](../input_decks/ridge_3d/results/timestep_check.png)"]
    return lines


#: the ridge's variant checks (``python -m icedem.ridge variants``), when committed: per check
#: its table, what changed, and the section of the ridge's results page that explains it
RIDGE_RESULTS = env.ROOT / "input_decks" / "ridge_3d" / "results"
RIDGE_VARIANT_CHECKS = (
    (RIDGE_RESULTS / "damping.json", "The 3D ridge's damping ratios changed, realisation 1 at L = 10 m "
     "against the two realisations at the deck's", "Damping"),
    (RIDGE_RESULTS / "face.json", "The 3D ridge's resolution of the rigid floe's sloped face: its "
     "particles at 0.125 a instead of the deck's 0.25 a, both realisations at L = 10 m, each "
     "against the same realisation at the deck's", "The rigid face's particle size"),
)


def ridge_variant_lines(path: Path, what: str, section: str) -> list:
    """A ridge variant check as the variant table of icedem.ridge.study, introduced by ``what``
    and the results page's ``section``, or a line saying it is missing."""
    import json

    from icedem.ridge import study

    if not path.exists():
        return [f"{what}: not measured yet (`python -m icedem.ridge variants`)."]
    table = json.loads(path.read_text())
    return [f"{what} (`python -m icedem.ridge variants`, "
            "[input_decks/ridge_3d/results/README.md](../input_decks/ridge_3d/results/README.md), "
            f"\"{section}\"; each change is set against the spread between the realisations):", "",
            *study.variants_markdown(table).splitlines()]


def markdown(results: list, workdir: Path) -> list:
    """The page's closing section: the recommended settings per deck."""
    lines = ["## Recommended settings", "",
             "For each deck: the modes it uses, the error target of its headline outputs, and "
             "per mode the largest time step, as a factor of that mode's critical step "
             "(`compute ice/timestep all`: bonds, contacts, heave), at which the closed-form "
             "cases above meet the target; the case that sets it in brackets. A deck's default "
             "step must satisfy dt <= factor x limit in every mode it uses "
             "(tests/decks/test_deck_time_steps.py runs each deck and checks it). Contact "
             "factors are the restitution case's, converted from 2/omega_n to the style's "
             "damped limit; they are capped at 1, the largest step the styles accept.", "",
             "| deck | target | bonds | contacts | heave | why this target | resolution | damping |",
             "|---|---|---|---|---|---|---|---|"]
    for name, advice in DECKS.items():
        f = factors(results, advice, workdir)

        def cell(mode):
            if mode not in f:
                return "–"
            value, case = f[mode]
            return f"none meets it ({case})" if value is None else f"{value:.2g} ({case})"
        lines.append(f"| {name} | {advice.target * 100:g} % | {cell('bonds')} | {cell('contacts')} | "
                     f"{cell('heave')} | {advice.why} | {advice.resolution} | {advice.damping} |")
    lines += ["", "What each optional term of the model costs on a real scene, and what leaving it "
              "out changes beside the spread of realisations: [accuracy/features.md]"
              "(accuracy/features.md) (`python -m icedem.accuracy.features`, the ridge at its "
              "tiny size).", "",
              "The main scenes' error against run time: the two-floe run's peak force, force at "
              "first failure and force-displacement curve at dt, dt/2, dt/4, at 4, 6, 8 rows "
              "and with its damping ratios halved and doubled (h = 1.5 m) in [input_decks/two_floe_2d/README.md](../input_decks/two_floe_2d/README.md) "
              "(error against run time; its study's accuracy.csv).", ""]
    lines += ridge_timestep_lines() + [""]
    for check in RIDGE_VARIANT_CHECKS:
        lines += ridge_variant_lines(*check) + [""]
    lines += ["The restitution cases are head-on impacts: no contact slides in them, so the "
              "friction reset of a sliding contact ([pair_ice_contact.md](pair_ice_contact.md), "
              "\"Friction\") made after they were run does not change them.", ""]
    return lines
