"""Floe-scale deck driver: K_Ic from the sweep's parameter file, weakening on and off.

``python -m icedem.floe_scale [--params kic_params.json] [--out DIR] [--var NAME=VALUE]``

Reads K_Ic from the parameter file written by ``python -m icedem.sweep`` (default: the
committed input_decks/two_floe_2d/results/full/kic_params.json; ``--kic`` overrides, and
without either the deck's documented default 1.0e6 N m^-5/2 is used), checks it, then runs
input_decks/floe_scale_2d/in.floe_scale_2d twice, with weakening on and off, and writes
stress_strain.png and localisation.json. A missing or malformed parameter file stops with a
clear message before any run.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from icedem import deck, env
from icedem.analysis import field
from icedem.analysis import fit as fitmod
from icedem.plotting import pyplot, save_figure

DECK = deck.path("floe_scale_2d")
DEFAULT_PARAMS = env.ROOT / "input_decks" / "two_floe_2d" / "results" / "full" / "kic_params.json"
DEFAULT_KIC = 1.0e6
#: Wall stress (N/m) taken as the onset of jamming: 10 kN/m, above the rattling of a loose
#: field (~1 kN/m, the weakened slip stress) and far below the jammed elastic field (~MN/m).
JAM_STRESS = 1.0e4


def total_volume(radius, thickness) -> float:
    """Ice volume of a plan-view field of disc floes: sum pi r^2 h."""
    return float(np.sum(np.pi * np.asarray(radius) ** 2 * np.asarray(thickness)))


def resolve_kic(params_path=None, kic=None) -> float:
    if kic is not None:
        if not kic > 0:
            raise fitmod.ParamsError(f"floe_scale: --kic must be > 0, got {kic}")
        return float(kic)
    if params_path is not None:
        return float(fitmod.read_params(params_path)["K_Ic"])
    if DEFAULT_PARAMS.exists():
        return float(fitmod.read_params(DEFAULT_PARAMS)["K_Ic"])
    return DEFAULT_KIC


def run(out, variables: dict, nprocs: int = 1) -> Path:
    return deck.run(DECK, out, variables, nprocs).workdir


def read_record(path) -> dict:
    from icedem.two_floe import read_record as rr

    return rr(path)


def read_local_dump(path):
    """Frames of the contacts dump: list of (step, array [n, 4] of tag_i tag_j failed fn)."""
    frames = []
    with open(path) as fh:
        lines = iter(fh)
        for line in lines:
            if line.startswith("ITEM: TIMESTEP"):
                step = int(next(lines))
            elif line.startswith("ITEM: NUMBER OF ENTRIES"):
                n = int(next(lines))
            elif line.startswith("ITEM: ENTRIES"):
                rows = [next(lines).split() for _ in range(n)]
                frames.append((step, np.array(rows, dtype=float).reshape(n, 4)))
    return frames


def jamming_step(record, level: float = JAM_STRESS) -> int:
    """First step at which the wall stress exceeds ``level`` (N/m): the field has jammed."""
    above = np.nonzero(record["stress_N_per_m"] > level)[0]
    return int(record["step"][above[0]]) if len(above) else int(record["step"][-1])


def analyse_run(wd: Path, bands: int = 10, from_step: int = 0) -> dict:
    """Localisation, failed contacts and thickness change of one floe-scale run.

    The strain is that of the displacement from the frame at ``from_step`` (e.g. the jamming
    step, so the loose packing's compaction does not count) to the last frame.
    """
    from icedem.analysis import readers

    frames = list(readers.frames(readers.universe(wd / "dump.lammpstrj", wd / "initial.data")))
    steps = np.array([f["step"] for f in frames])
    k0 = int(np.nonzero(steps >= from_step)[0][0]) if np.any(steps >= from_step) else 0
    k0 = min(k0, len(frames) - 2)
    first, last = frames[k0], frames[-1]
    initial = frames[0]
    floes = first["type"] == 1 if "type" in first else np.ones(len(first["xy"]), bool)
    y0 = first["xy"][floes, 1]
    dy = last["xy"][floes, 1] - y0
    failed_xy = np.zeros((0, 2))
    contacts = read_local_dump(wd / "contacts.dump")
    if contacts:
        ids = last["ids"]
        pos = {int(t): k for k, t in enumerate(ids)}
        arr = contacts[-1][1]
        fail = arr[arr[:, 2] > 0.5]
        xy = last["xy"]
        span = xy[:, 0].max() - xy[:, 0].min()
        pts = [0.5 * (xy[pos[int(a)]] + xy[pos[int(b)]]) for a, b in fail[:, :2]
               if int(a) in pos and int(b) in pos
               and abs(xy[pos[int(a)], 0] - xy[pos[int(b)], 0]) < 0.5 * span]  # not across x
        failed_xy = np.array(pts).reshape(-1, 2)
    res = field.localisation(y0, dy, bands)
    centres, strain, idx = field.band_strain(y0, dy, bands)
    k = int(np.nanargmax(strain))
    edges = np.linspace(y0.min(), y0.max(), bands + 1)
    if len(failed_xy):
        # the band in its final position: the most deformed band's floes, where they are now
        yk = last["xy"][floes, 1][idx == k]
        inband = (failed_xy[:, 1] >= yk.min()) & (failed_xy[:, 1] <= yk.max())
        res["failed_fraction_in_band"] = float(inband.mean())
    res["band_fraction"] = 1.0 / bands
    res["nfailed_final"] = int(len(failed_xy))
    res["from_step"] = int(first["step"])
    th0, th1 = initial.get("d_thickness"), last.get("d_thickness")
    if th0 is not None:
        res["thickness_mean_before"] = float(np.mean(th0[floes]))
        res["thickness_mean_after"] = float(np.mean(th1[floes]))
        r0, r1 = initial["radius"][floes], last["radius"][floes]
        v0, v1 = total_volume(r0, th0[floes]), total_volume(r1, th1[floes])
        res["volume_rel_change_from_dump"] = float(v1 / v0 - 1.0)
    res["_frames"] = (first, last, floes, failed_xy, initial)
    return res


def plot_field(results: dict, out: Path) -> list:
    plt = pyplot()

    files = []
    fig, axes = plt.subplots(1, len(results), figsize=(5.5 * len(results), 6), squeeze=False)
    for ax, (weak, res) in zip(axes[0], sorted(results.items(), reverse=True)):
        first, last, floes, failed_xy, _ = res["_frames"]
        y0 = first["xy"][floes, 1]
        dy = last["xy"][floes, 1] - y0
        # displacement minus the uniform (affine) part: where the deformation concentrates
        A = np.vstack([y0, np.ones_like(y0)]).T
        coef = np.linalg.lstsq(A, dy, rcond=None)[0]
        from matplotlib.collections import PatchCollection
        from matplotlib.patches import Circle

        xy1 = last["xy"][floes]
        coll = PatchCollection([Circle(p, r) for p, r in zip(xy1, last["radius"][floes])],
                               cmap="coolwarm", linewidths=0)
        coll.set_array(dy - A @ coef)
        ax.add_collection(coll)
        ax.set_xlim(xy1[:, 0].min() - 60, xy1[:, 0].max() + 60)
        ax.set_ylim(xy1[:, 1].min() - 60, xy1[:, 1].max() + 60)
        sc = coll
        if len(failed_xy):
            ax.plot(failed_xy[:, 0], failed_xy[:, 1], "k.", ms=3, label="failed contacts")
            ax.legend(loc="upper right", fontsize=8)
        ax.set_title(f"weakening {'on' if weak else 'off'}: localisation index "
                     f"{res['localisation_index']:.2f}", fontsize=10)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m), final positions")
        fig.colorbar(sc, ax=ax, shrink=0.7, label="non-affine y displacement (m)")
    axes[0, 0].set_ylabel("y (m)")
    save_figure(fig, out / "localisation.png", dpi=120)
    files.append(out / "localisation.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    for weak, res in sorted(results.items(), reverse=True):
        ax.plot(np.arange(res["bands"]) + 0.5, res["band_strain"], "o-",
                label=f"weakening {'on' if weak else 'off'}")
    ax.set_xlabel("band across the compression axis (bottom to top), strain after jamming")
    ax.set_ylabel("band strain")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, out / "strain_profile.png", dpi=120)
    files.append(out / "strain_profile.png")

    res = results.get(1)
    if res is not None and "thickness_mean_before" in res:
        _, last, floes, _, first = res["_frames"]
        fig, ax = plt.subplots(figsize=(6, 4))
        bins = np.linspace(0, max(first["d_thickness"][floes].max(), last["d_thickness"][floes].max()) * 1.05, 25)
        ax.hist(first["d_thickness"][floes], bins=bins, alpha=0.6, label="before")
        ax.hist(last["d_thickness"][floes], bins=bins, alpha=0.6, label="after (ridging on)")
        ax.set_xlabel("floe thickness (m)")
        ax.set_ylabel("floes")
        ax.legend()
        save_figure(fig, out / "thickness_distribution.png", dpi=120)
        files.append(out / "thickness_distribution.png")
    return files


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.floe_scale",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("--params", help="K_Ic parameter file (JSON from icedem.sweep)")
    parser.add_argument("--kic", type=float,
                        help="K_Ic instead of a parameter file (N m^-5/2, i.e. N/m per m^1.5)")
    parser.add_argument("--out", default="demo_output/floe_scale",
                        help="output directory (default demo_output/floe_scale)")
    parser.add_argument("--np", type=int, default=1, dest="nprocs",
                        help="MPI ranks per run (count, default 1)")
    parser.add_argument("--bands", type=int, default=10,
                        help="bands across the compression axis for the band index (count, default 10)")
    parser.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                        help="any deck variable, e.g. --var nx=12 (repeatable)")
    parser.add_argument("--seeds", type=int, nargs="*",
                        help="repeat the runs for these random seeds (seeds; metrics per seed and "
                             "their mean, figures from the first)")
    args = parser.parse_args(argv)
    try:
        kic = resolve_kic(args.params, args.kic)
    except fitmod.ParamsError as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    variables = {"ndump": 500}
    for item in args.var:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--var wants NAME=VALUE, got {item!r}")
        variables[key] = value
    variables["K_Ic"] = kic
    print(f"floe_scale_2d: K_Ic = {kic:.4g} N m^-5/2; runs with weakening on and off")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.seeds:
        per_seed = {}
        for seed in args.seeds:
            sub = ["--kic", str(kic), "--out", str(out / f"seed{seed}"), "--np", str(args.nprocs),
                   "--bands", str(args.bands), "--var", f"seed={seed}"] + \
                  [a for item in args.var if not item.startswith("seed=") for a in ("--var", item)]
            if main(sub) != 0:
                return 1
            per_seed[seed] = json.loads((out / f"seed{seed}" / "localisation.json").read_text())
        keys = ("localisation_index", "failed_fraction_in_band", "stress_final_N_per_m")
        summary = {"K_Ic": kic, "seeds": args.seeds, "per_seed": per_seed}
        for run_name in ("weakening_on", "weakening_off"):
            summary[run_name] = {}
            for key in keys:
                vals = [d[run_name].get(key) for d in per_seed.values() if d[run_name].get(key) is not None]
                if vals:
                    summary[run_name][key + "_mean"] = float(np.mean(vals))
                    summary[run_name][key + "_min"] = float(np.min(vals))
                    summary[run_name][key + "_max"] = float(np.max(vals))
        (out / "localisation_seeds.json").write_text(json.dumps(summary, indent=2) + "\n")
        print(f"  wrote {out / 'localisation_seeds.json'}")
        return 0
    records, results, walls = {}, {}, {}
    for weak in (0, 1):
        t0 = time.time()
        wd = run(out / f"weakening{weak}", dict(variables, weakening=weak), args.nprocs)
        records[weak] = read_record(wd / "record.dat")
        walls[weak] = time.time() - t0
    # both runs measured from the step where the run without weakening jams (same strain)
    jam = jamming_step(records[0])
    for weak in (1, 0):
        results[weak] = analyse_run(out / f"weakening{weak}", args.bands, from_step=jam)
        results[weak]["wall_s"] = walls[weak]
        results[weak]["jamming_strain"] = float(
            records[0]["strain"][np.searchsorted(records[0]["step"], jam)])
        print(f"  weakening {weak}: localisation index {results[weak]['localisation_index']:.3g}, "
              f"{results[weak]['nfailed_final']} failed contacts ({results[weak]['wall_s']:.0f} s)")
    plt = pyplot()

    fig, ax = plt.subplots(figsize=(6, 4))
    for weak, rec in sorted(records.items(), reverse=True):
        ax.plot(rec["strain"], rec["stress_N_per_m"] / 1e3, lw=1,
                label=f"weakening {'on' if weak else 'off'}")
    ax.set_xlabel("uniaxial strain")
    ax.set_ylabel("wall stress (kN per m)")
    ax.set_yscale("symlog", linthresh=1.0)
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, out / "stress_strain.png", dpi=130)
    files = [out / "stress_strain.png"] + plot_field(results, out)
    summary = {}
    for weak, res in results.items():
        doc = {k: v for k, v in res.items() if not k.startswith("_")}
        doc["max_abs_dvol_rel"] = float(np.max(np.abs(records[weak]["dvol_rel"])))
        doc["stress_final_N_per_m"] = float(records[weak]["stress_N_per_m"][-1])
        summary["weakening_on" if weak else "weakening_off"] = doc
    summary["K_Ic"] = kic
    (out / "localisation.json").write_text(json.dumps(summary, indent=2) + "\n")
    for f in files + [out / "localisation.json"]:
        print(f"  wrote {f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
