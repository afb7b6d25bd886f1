"""Thickness sweep of the two-floe deck: compressive strength against thickness, K_Ic fit.

``python -m icedem.sweep --help``; ``make demo`` runs ``main()`` at its demo size.

For each thickness h the deck ``input_decks/two_floe_2d/in.two_floe_2d`` runs in its own
directory (side by side with ``--jobs``, each on ``--np`` MPI ranks). From every record this
extracts the peak force per metre of width, the force after failure and the failure stages
(:mod:`icedem.analysis.record`), fits F_peak = K_Ic h^(3/2) with its standard error
(:mod:`icedem.analysis.fit`), and writes into ``--out``:

* ``sweep.csv``                 one row per thickness;
* ``kic_params.json``           the fitted K_Ic, read by the floe-scale deck;
* ``force_displacement.png``    pusher force against push displacement, every h;
* ``strength_thickness.png``    peak force against h with the K_Ic h^(3/2) fit;
* ``broken_bonds.png``          broken-bond count against displacement, every h;
* ``energy_budget.png``         work in, elastic, potential, kinetic, dissipated (thickest h);
* ``stages_h<h>.png``           a snapshot of each failure stage (when dumps are written).
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

import numpy as np

from icedem import two_floe
from icedem.plotting import pyplot, save_figure
from icedem.analysis import fit as fitmod
from icedem.analysis import record as recmod

#: Demo size (make demo): 3 rows through the thickness (the deck: 4; the resolution study,
#: icedem.two_floe_study, 4 to 8), floes 3 flexural lengths long and pushed 0.3 h at 0.1 m/s
#: as in the deck, no dumps. Coarse: its numbers are not converged (README.md).
DEMO = {"nlayers": 3, "dpush": 0.3, "nout": 50, "ndump": 0}
DEMO_THICKNESSES = [0.5, 1.0, 1.5, 2.0, 3.0]
#: Full (publication-like) size: the deck's defaults, with dumps for the stage pictures.
FULL_THICKNESSES = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]


def run_dir(out: Path, h: float) -> Path:
    return Path(out) / f"h{h:g}"


def run_one(h: float, params: dict, out: Path, nprocs: int = 1, deck=two_floe.DECK) -> dict:
    p = dict(params, h=h)
    t0 = time.time()
    wd = two_floe.run_deck(p, run_dir(out, h), nprocs=nprocs, deck_file=deck)
    res = recmod.analyse(two_floe.read_record(wd / "record.dat"))
    res.update(two_floe.read_summary(wd / "summary.txt"))
    res.update(h=h, wall_s=time.time() - t0)
    (wd / "result.json").write_text(json.dumps(res, indent=2) + "\n")
    return res


def run_sweep(thicknesses, params: dict, out, jobs: int = 1, nprocs: int = 1,
              progress=print, deck=two_floe.DECK) -> list:
    """Run every thickness; return the per-run results sorted by h."""
    for h in thicknesses:
        two_floe.check_params(dict(params, h=h))  # stop before any run on a bad variable
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    t0 = time.time()
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_one, h, params, out, nprocs, deck): h for h in thicknesses}
        for fut in as_completed(futures):
            res = fut.result()
            results.append(res)
            progress(f"  [{len(results)}/{len(thicknesses)}] h = {res['h']:g} m: "
                     f"peak {res['F_peak'] / 1e3:.4g} kN/m at {res['d_peak']:.3g} m, "
                     f"post-failure {res['F_post'] / 1e3:.4g} kN/m, "
                     f"{res['nbroken_end']} bonds broken ({res['wall_s']:.0f} s; "
                     f"{time.time() - t0:.0f} s total)")
    return sorted(results, key=lambda r: r["h"])


TABLE_KEYS = ["h", "F_peak", "F_first", "F_post", "d_contact", "d_first_break", "d_peak", "d_rubble",
              "d_end", "nbroken_end", "nbonds", "W_in", "E_dissipated", "steps", "wall_s"]


def write_table(results, path) -> Path:
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(TABLE_KEYS)
        for r in results:
            w.writerow(["" if r.get(k) is None else r.get(k) for k in TABLE_KEYS])
    return Path(path)


# ------------------------------------------------------------------------- plots
def plot_force_displacement(results, out, path):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for r in results:
        rec = two_floe.read_record(run_dir(out, r["h"]) / "record.dat")
        line, = ax.plot(rec["disp_m"], rec["Fpush_N_per_m"] / 1e3, lw=1, label=f"h = {r['h']:g} m")
        ax.plot([r["d_peak"]], [r["F_peak"] / 1e3], "o", color=line.get_color(), ms=4)
    ax.set_xlabel("push displacement (m)")
    ax.set_ylabel("force on the pusher (kN per m width)")
    ax.set_title("Two floes in compression: force against displacement (dots: peak)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, path, dpi=130)
    return path


def plot_broken_bonds(results, out, path):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4))
    for r in results:
        rec = two_floe.read_record(run_dir(out, r["h"]) / "record.dat")
        ax.plot(rec["disp_m"], rec["nbroken"], lw=1, label=f"h = {r['h']:g} m")
    ax.set_xlabel("push displacement (m)")
    ax.set_ylabel("broken bonds")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, path, dpi=130)
    return path


def plot_strength(results, fit, path):
    plt = pyplot()
    h = np.array([r["h"] for r in results])
    fpk = np.array([r["F_peak"] for r in results])
    fpost = np.array([r["F_post"] for r in results])
    hh = np.linspace(0, h.max() * 1.05, 200)
    k, dk = fit["K_Ic"], fit["K_Ic_stderr"]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(h, fpk / 1e3, "o", label="peak force (compressive strength)")
    ffirst = np.array([r.get("F_first", r["F_peak"]) for r in results])
    ax.plot(h, ffirst / 1e3, "^", mfc="none", label="force at the first broken bond (max before it)")
    ax.plot(h, fpost / 1e3, "s", mfc="none", label="mean force after failure")
    ax.plot(hh, k * hh ** 1.5 / 1e3, "-",
            label=f"$K_{{Ic}} h^{{3/2}}$, $K_{{Ic}}$ = {k / 1e3:.3g} ± {dk / 1e3:.2g} kN m$^{{-5/2}}$")
    ax.fill_between(hh, (k - dk) * hh ** 1.5 / 1e3, (k + dk) * hh ** 1.5 / 1e3, alpha=0.2)
    ax.plot(hh, fit["free_prefactor"] * hh ** fit["free_exponent"] / 1e3, "--", lw=1,
            label=f"free power law, exponent {fit['free_exponent']:.2f}")
    ax.set_xlabel("ice thickness h (m)")
    ax.set_ylabel("force (kN per m width)")
    ax.set_title("Compressive strength of two floes against thickness")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, path, dpi=130)
    return path


def plot_energy(result, out, path):
    plt = pyplot()
    rec = two_floe.read_record(run_dir(out, result["h"]) / "record.dat")
    d = rec["disp_m"]
    fig, ax = plt.subplots(figsize=(7, 4))
    for key, label in [("Win_J_per_m", "work in"), ("Eelastic_J_per_m", "elastic (bonds+contacts)"),
                       ("dEpot_J_per_m", "potential (gravity+buoyancy), change"),
                       ("Ekin_J_per_m", "kinetic"), ("Ediss_J_per_m", "dissipated (balance)")]:
        ax.plot(d, rec[key] / 1e3, lw=1, label=label)
    ax.set_xlabel("push displacement (m)")
    ax.set_ylabel("energy (kJ per m width)")
    ax.set_title(f"Energy budget, h = {result['h']:g} m")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, path, dpi=130)
    return path


def stamp(png: Path, label: str) -> None:
    """Write ``label`` across the top of a saved figure (so a coarse run is never taken for a
    converged one)."""
    plt = pyplot()
    img = plt.imread(png)
    fig = plt.figure(figsize=(img.shape[1] / 100, img.shape[0] / 100 + 0.35), dpi=100)
    fig.figimage(img, 0, 0)
    fig.text(0.5, 1.0 - 0.15 / (img.shape[0] / 100 + 0.35), label, ha="center", va="center",
             color="firebrick", fontsize=10)
    fig.savefig(png, dpi=100)
    plt.close(fig)


def classify_post_failure(frame, h: float) -> str:
    """What the floes did after failure, from one frame (the last is clearest).

    'rafting': particles of the pushed floe (mol 1) lie beyond the front of the other floe's
    intact part and above or below it, and are still mostly bonded (< 1 broken bond each);
    'ridging': otherwise, when the ice around the meeting point is piled up to more than
    1.5 h (a sail and keel of broken blocks); 'crushing': neither (failure stayed at the edge).
    """
    xy, mol, brk = frame["xy"], frame.get("mol"), frame.get("v_brk")
    if mol is None or brk is None:
        return "rafting or ridging"
    right_intact = (mol == 2) & (brk < 1)
    if right_intact.sum() < 2:
        right_intact = mol == 2
    front = np.percentile(xy[right_intact, 0], 5)
    lo, hi = np.percentile(xy[right_intact, 1], [5, 95])
    rad = float(np.median(frame.get("radius", np.full(len(xy), h / 8))))
    moved = (mol == 1) & (xy[:, 0] > front + 2 * rad) & ((xy[:, 1] > hi + rad) | (xy[:, 1] < lo - rad))
    if moved.sum() >= 3 and np.mean(brk[moved]) < 1.0:
        return "rafting"
    xm = 0.5 * (xy[mol == 1, 0].max() + xy[mol == 2, 0].min())
    near = np.abs(xy[:, 0] - xm) < 2 * h
    if near.any() and (xy[near, 1].max() - xy[near, 1].min() + 2 * rad) > 1.5 * h:
        return "ridging"
    return "crushing"


def plot_stages(result, out, path):
    """A snapshot of each failure stage, coloured by broken bonds per particle."""
    from icedem.analysis import snapshots

    wd = run_dir(out, result["h"])
    dump = wd / "dump.lammpstrj"
    if not dump.exists():
        return None
    rec = two_floe.read_record(wd / "record.dat")
    pts = recmod.stage_points(result)
    if result["d_first_break"] is not None and result["d_first_break"] > result["d_peak"]:
        # the force peaked before the first bond broke (interface crushing or slip): picture
        # first failure where the first bond has gone
        pts["first failure"] = result["d_first_break"]
    steps, titles = [], []
    frames = snapshots.load_frames(wd / "initial.data", dump)
    have = np.array([f["step"] for f in frames])
    for name, d in pts.items():
        i = int(np.argmin(np.abs(rec["disp_m"] - d)))
        # the first frame at or after the stage point (the last frame if none)
        later = np.nonzero(have >= rec["step"][i])[0]
        k = int(later[0]) if len(later) else len(have) - 1
        steps.append(int(have[k]))
        j = int(np.argmin(np.abs(rec["step"] - have[k])))
        titles.append(f"{name}: push {rec['disp_m'][j]:.3g} m")
    # the outcome (rafting or ridging) is clearest in the last frame
    titles[2] = titles[2].replace("rafting or ridging", classify_post_failure(frames[-1], result["h"]))
    # each panel centred on its damage zone (particles with >= 2 broken bonds), else on the
    # initial meeting point of the floes
    xc0 = result["ncol"] * result["d"]
    half = 4.0 * result["h"]
    wins = []
    for f in snapshots.nearest_frames(frames, steps):
        damaged = f["v_brk"] >= 2 if "v_brk" in f else np.zeros(len(f["xy"]), bool)
        xc = float(np.median(f["xy"][damaged, 0])) if damaged.sum() >= 3 else xc0
        wins.append((xc - half, xc + half))
    snapshots.render(wd / "initial.data", dump, path, steps=steps, titles=titles, xwindow=wins)
    return path


def postprocess(results, out, params, progress=print, label=None) -> dict:
    """Table, fit and figures of a sweep; ``label`` (e.g. the demo's "coarse, not converged")
    is written on every figure."""
    out = Path(out)
    fit = fitmod.fit_kic([r["h"] for r in results], [r["F_peak"] for r in results])
    fit_first = fitmod.fit_kic([r["h"] for r in results], [r.get("F_first", r["F_peak"]) for r in results])
    write_table(results, out / "sweep.csv")
    fitmod.write_params(out / "kic_params.json", fit,
                        extra={"thicknesses": [r["h"] for r in results],
                               "fit_first_failure": fit_first,
                               "deck_variables": {k: v for k, v in params.items()}})
    files = [out / "sweep.csv", out / "kic_params.json",
             plot_force_displacement(results, out, out / "force_displacement.png"),
             plot_strength(results, fit, out / "strength_thickness.png"),
             plot_broken_bonds(results, out, out / "broken_bonds.png"),
             plot_energy(results[-1], out, out / "energy_budget.png")]
    for r in results:
        pic = plot_stages(r, out, out / f"stages_h{r['h']:g}.png")
        if pic:
            files.append(pic)
    if label:
        for f in files:
            if f.suffix == ".png":
                stamp(f, label)
    progress(f"K_Ic = {fit['K_Ic'] / 1e3:.4g} ± {fit['K_Ic_stderr'] / 1e3:.2g} kN m^-5/2 "
             f"(free power-law exponent {fit['free_exponent']:.3f} ± {fit['free_exponent_stderr']:.2g})")
    for f in files:
        progress(f"  wrote {f}")
    return fit


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m icedem.sweep", description=__doc__.split("\n\n")[0],
        epilog="Default: the demo size (make demo). --full: the deck's default resolution.")
    parser.add_argument("--out", default="demo_output/two_floe_sweep", help="output directory")
    parser.add_argument("--thicknesses", type=float, nargs="+", help="ice thicknesses (m)")
    parser.add_argument("--full", action="store_true",
                        help="the deck's default (publication-like) resolution, with dumps")
    parser.add_argument("--jobs", type=int, default=2, help="runs side by side (count, default 2)")
    parser.add_argument("--np", type=int, default=1, dest="nprocs", help="MPI ranks per run (count, default 1)")
    parser.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                        help="any deck variable, e.g. --var nlayers=5 (repeatable)")
    parser.add_argument("--replot", action="store_true",
                        help="no runs: redo the table, fit and figures from the runs in --out")
    args = parser.parse_args(argv)
    if args.replot:
        found = sorted(Path(args.out).glob("h*/result.json"))
        if len(found) < 2:
            parser.error(f"--replot needs >= 2 runs (h*/result.json) in {args.out}")
        results = sorted((json.loads(f.read_text()) for f in found), key=lambda r: r["h"])
        old = Path(args.out) / "kic_params.json"
        used = json.loads(old.read_text()).get("deck_variables", {}) if old.exists() else {}
        postprocess(results, args.out, used)
        return 0
    params = {} if args.full else dict(DEMO)
    if args.full:
        params["nframes"] = 120
    for item in args.var:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--var wants NAME=VALUE, got {item!r}")
        params[key] = value
    hs = args.thicknesses or (FULL_THICKNESSES if args.full else DEMO_THICKNESSES)
    if len(hs) < 2:
        parser.error("the fit needs at least 2 thicknesses")
    try:
        for h in hs:
            two_floe.check_params(dict(params, h=h))
    except two_floe.DeckError as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    print(f"IceDEM two-floe sweep: h = {hs} m, {args.jobs} side by side, {args.nprocs} rank(s) "
          f"each, output in {args.out}")
    t0 = time.time()
    results = run_sweep(hs, params, args.out, jobs=args.jobs, nprocs=args.nprocs)
    label = None if args.full or args.var else ("make demo: coarse (3 rows through the thickness), "
                                                "not resolution-converged; see the two-floe README")
    postprocess(results, args.out, params, label=label)
    print(f"done in {time.time() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
