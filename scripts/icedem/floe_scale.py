"""Floe-scale study: does weakening after compressive failure localise ridging?

``python -m icedem.floe_scale [--params kic_params.json | --kic K] [--seeds 1 2 3 4 5]
[--widths 0.3 1 3 10] [--out DIR] [--field KEY=VALUE] [--var NAME=VALUE]``
``python -m icedem.floe_scale --overlaps RUNDIR ...`` (intact-contact overlaps of finished runs)

Per seed: one irregular field (``icedem.floe_scale_field``, the same on any number of ranks);
the no-failure control once, and at each contact width W = factor x W0 the run with weakening
and the control with failure but no softening. Per run the intact contacts' overlaps (a
control above the bound is not valid) and the localisation measures of
``icedem.analysis.localisation``; over the seeds the decision rule of the deck's README.
Writes ``runs.csv`` (one row per run and strain window), ``decision.json`` and the figures.
A run whose ``summary.txt`` exists is not run again (resume after an interruption).
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
import zlib
from pathlib import Path

import numpy as np

from icedem import deck, env
from icedem import floe_scale_field as fsf
from icedem.analysis import fit as fitmod
from icedem.analysis import localisation as loc

DECK = deck.path("floe_scale_2d")
DEFAULT_PARAMS = env.ROOT / "input_decks" / "two_floe_2d" / "results" / "full" / "kic_params.json"
DEFAULT_KIC = 8.9e5
#: Wall stress (N/m) taken as the onset of jamming of the no-failure control: 10 kN/m, above
#: the loose field's rattling (~1-4 kN/m) and far below the jammed elastic field (~MN/m).
JAM_STRESS = 1.0e4
#: Largest overlap of an intact contact, over the smaller radius, of a valid run.
OVERLAP_BOUND = 0.05
FAILURES = ("weaken", "cap", "none")
MEASURES = tuple(loc.DIRECTION)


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


def chord_width(kic, E, spec: fsf.FieldSpec, exponent: float = 1.5) -> float:
    """W0 = 8 R* K_Ic h^(n-1)/E: the chord 2 sqrt(2 R* delta_f) of the contact lens at failure,
    delta_f = F_c/(E h) with F_c = K_Ic W0 h^n (W0 the chord itself), for the mean pair:
    R* = r_mean/2, h = E[min(h_i, h_j)] = h_min + (h_max - h_min)/3 (two uniform thicknesses)."""
    r_mean = 0.5 * (spec.rmin + spec.rmax)
    h = spec.hmin + (spec.hmax - spec.hmin) / 3.0
    return 8.0 * (0.5 * r_mean) * kic * h ** (exponent - 1.0) / E


def read_record(path) -> dict:
    from icedem.two_floe import read_record as rr

    return rr(path)


def run(out, variables: dict, nprocs: int = 1) -> Path:
    return deck.run(DECK, out, variables, nprocs).workdir


def run_once(wd: Path, variables: dict, nprocs: int) -> float:
    """Run the deck in ``wd`` unless its summary exists; the wall time (0 when skipped)."""
    if (wd / "summary.txt").exists():
        return 0.0
    t0 = time.time()
    run(wd, variables, nprocs)
    return time.time() - t0


def jamming_step(record, level: float = JAM_STRESS) -> int:
    """First step at which the wall stress exceeds ``level`` (N/m): the field has jammed."""
    above = np.nonzero(record["stress_N_per_m"] > level)[0]
    return int(record["step"][above[0]]) if len(above) else int(record["step"][-1])


def overlap_history(frames, contacts) -> np.ndarray:
    """Per dump frame: step, mean and largest overlap of intact contacts over the smaller radius."""
    rows = []
    for fm in frames:
        rad = dict(zip(fm["id"].tolist(), fm["radius"].tolist()))
        ov = loc.intact_overlaps(contacts.get(fm["step"]), np.vectorize(lambda t: rad[int(t)]))
        rows.append((fm["step"], ov.mean() if len(ov) else 0.0, ov.max() if len(ov) else 0.0))
    return np.array(rows)


def valid_end(overlap, jam: int) -> int:
    """Window A's end: the last frame before the first one (after jamming) whose largest intact
    overlap exceeds OVERLAP_BOUND; at least the jamming frame."""
    after = overlap[overlap[:, 0] >= jam]
    bad = np.nonzero(after[:, 2] > OVERLAP_BOUND)[0]
    if len(bad) == 0:
        return int(after[-1, 0]) if len(after) else jam
    return int(after[bad[0] - 1, 0]) if bad[0] > 0 else int(after[0, 0])


def frame_at(frames, step):
    k = int(np.searchsorted([f["step"] for f in frames], step))
    return frames[min(k, len(frames) - 1)]


def analyse_seed(sdir: Path, widths) -> list:
    """Rows of runs.csv for one seed: each run over window B (jamming to the end) and window A
    (jamming to the last frame where the no-failure control is valid). The clustering nulls of
    each run and window draw from their own generator, seeded by (seed, run name, window), so a
    row does not depend on which other runs exist."""
    data = {}
    for wd in sorted(sdir.glob("*/summary.txt")):
        wd = wd.parent
        data[wd.name] = {"frames": loc.read_dump(wd / "dump.lammpstrj"),
                         "contacts": loc.read_contacts(wd / "contacts.dump"),
                         "record": read_record(wd / "record.dat")}
        data[wd.name]["overlap"] = overlap_history(data[wd.name]["frames"], data[wd.name]["contacts"])
    none = data["none"]
    jam = int(frame_at(none["frames"], jamming_step(none["record"]))["step"])
    end_a = valid_end(none["overlap"], jam)
    rows = []
    for name, d in data.items():
        failure, _, wf = name.partition("_w")
        frames, rec = d["frames"], d["record"]
        for window, end in (("A", end_a), ("B", int(frames[-1]["step"]))):
            ref, last = frame_at(frames, jam), frame_at(frames, end)
            if last["step"] <= ref["step"]:
                continue
            rng = np.random.default_rng([int(sdir.name[4:]), zlib.crc32(name.encode()), ord(window)])
            m = loc.measures(ref, last, frames[0], d["contacts"].get(last["step"]), rng)
            o = d["overlap"][(d["overlap"][:, 0] >= 0) & (d["overlap"][:, 0] <= last["step"])]
            k = int(np.searchsorted(rec["step"], last["step"]))
            row = {"seed": int(sdir.name[4:]), "failure": failure,
                   "width_factor": float(wf) if wf else float("nan"), "window": window,
                   "strain_from": float(np.interp(ref["step"], rec["step"], rec["strain"])),
                   "strain_to": float(np.interp(last["step"], rec["step"], rec["strain"])),
                   "intact_overlap_mean": float(o[:, 1].max()), "intact_overlap_max": float(o[:, 2].max()),
                   "stress_N_per_m": float(rec["stress_N_per_m"][min(k, len(rec["step"]) - 1)]),
                   "max_abs_dvol_rel": float(np.max(np.abs(rec["dvol_rel"])))}
            row["valid"] = int(row["intact_overlap_max"] <= OVERLAP_BOUND)
            row.update({k2: v for k2, v in m.items() if not k2.startswith("_")})
            rows.append(row)
    # the no-failure control does not depend on the width: one row per window, at every width
    # of this seed that has runs (all of them, unless --no-run analyses a part of the study)
    ran = [w for w in widths if any((sdir / f"{f}_w{w:g}" / "summary.txt").exists() for f in ("weaken", "cap"))]
    out = []
    for r in rows:
        if r["failure"] == "none":
            out += [dict(r, width_factor=w) for w in ran]
        else:
            out.append(r)
    return out


COLUMNS = ("seed", "failure", "width_factor", "window", "strain_from", "strain_to",
           "intact_overlap_mean", "intact_overlap_max", "valid", "stress_N_per_m",
           "max_abs_dvol_rel", "nfailed", "ridged_volume_m3") + \
    tuple(c for m in MEASURES for c in (m, m + "_z") if not m.endswith("share")) + \
    ("d2min_top10_share", "ridge_top10_share")


def write_csv(rows, path):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in COLUMNS})


def read_csv(path) -> list:
    rows = []
    with open(path) as fh:
        for r in csv.DictReader(fh):
            row = {}
            for k, v in r.items():
                if k in ("failure", "window"):
                    row[k] = v
                elif v == "":
                    row[k] = None
                else:
                    row[k] = float(v)
            rows.append(row)
    return rows


#: The decision rule needs at least this many seeds at a width; with fewer it is not decided.
MIN_SEEDS = 5


def decision(rows) -> dict:
    """The README's rule at each width: weakening against the capped control over window B
    and against the no-failure control over window A, each control valid in its window;
    localisation shown at a width where both comparisons pass on at least two measures, over
    at least MIN_SEEDS seeds (``decided`` is false with fewer: the measures are still listed)."""
    out = {}
    for wf in sorted({r["width_factor"] for r in rows}):
        res = {}
        for control, window in (("cap", "B"), ("none", "A")):
            sel = [r for r in rows if r["width_factor"] == wf and r["window"] == window]
            per_seed = {}
            for r in sel:
                per_seed.setdefault(int(r["seed"]), {})[r["failure"]] = r
            per_seed = {s: v for s, v in per_seed.items() if "weaken" in v and control in v}
            d = loc.decide(per_seed, control)
            d["window"] = window
            d["control_valid"] = all(v[control]["valid"] for v in per_seed.values())
            d["weaken_valid"] = all(v["weaken"]["valid"] for v in per_seed.values())
            d["seeds"] = sorted(per_seed)
            res[control] = d
        res["decided"] = all(len(res[c]["seeds"]) >= MIN_SEEDS for c in ("cap", "none"))
        res["shown"] = res["decided"] and all(res[c]["shown"] and res[c]["control_valid"] for c in ("cap", "none"))
        out[f"{wf:g}"] = res
    return out


def verdict(d) -> str:
    """A width's outcome in words: shown, not shown, or not decided (fewer than MIN_SEEDS seeds)."""
    if not d["decided"]:
        return f"not decided ({min(len(d[c]['seeds']) for c in ('cap', 'none'))} < {MIN_SEEDS} seeds)"
    return "shown" if d["shown"] else "not shown"


def _pm(vals, fmt: str = ".3f") -> str:
    vals = [v for v in vals if v is not None]
    if not vals:
        return "—"
    if len(vals) == 1:
        return format(vals[0], fmt)
    return f"{format(np.mean(vals), fmt)} ± {format(np.std(vals, ddof=1), fmt)}"


def results_markdown(rows, dec) -> str:
    """The README's result tables, from runs.csv and the decision (mean ± seed std)."""
    lines = ["| width | localisation | against capped (window B): measures passed | "
             "against no failure (window A): measures passed |", "|---|---|---|---|"]
    for w, d in dec.items():
        lines.append(f"| x{w} | {verdict(d)} | {d['cap']['passed']} of "
                     f"{len(d['cap']['measures'])} | {d['none']['passed']} of {len(d['none']['measures'])} |")
    lines += ["", "| width | run | window | strain | largest / mean intact overlap (r) | failed contacts | "
              + " | ".join(MEASURES) + " |", "|---" * (6 + len(MEASURES)) + "|"]
    for w in sorted({r["width_factor"] for r in rows}):
        for f, window in (("weaken", "B"), ("cap", "B"), ("weaken", "A"), ("cap", "A"), ("none", "A"), ("none", "B")):
            sel = [r for r in rows if r["width_factor"] == w and r["failure"] == f and r["window"] == window]
            if not sel or (f == "none" and w != sorted({r["width_factor"] for r in rows})[0] and window == "B"):
                continue
            strain = f"{np.mean([r['strain_from'] for r in sel]):.3f}–{np.mean([r['strain_to'] for r in sel]):.3f}"
            ov = f"{max(r['intact_overlap_max'] for r in sel):.4f} / {max(r['intact_overlap_mean'] for r in sel):.4f}"
            lines.append(f"| x{w:g} | {f} | {window} | {strain} | {ov} | {_pm([r['nfailed'] for r in sel], '.0f')} | "
                         + " | ".join(_pm([r.get(m) for r in sel]) for m in MEASURES) + " |")
    return "\n".join(lines) + "\n"


def plot(rows, dec, out: Path, field_dir: Path | None = None) -> list:
    from icedem.plotting import pyplot, save_figure

    plt = pyplot()
    files = []
    widths = sorted({r["width_factor"] for r in rows})
    fig, axes = plt.subplots(2, 3, figsize=(14, 8))
    colours = {"weaken": "C3", "cap": "C0", "none": "C7"}
    for ax, m in zip(axes.flat, MEASURES + ("intact_overlap_max",)):
        for f in FAILURES:
            for window, mk in (("B", "o"), ("A", "s")):
                if f == "none" and window == "B" and m != "intact_overlap_max":
                    continue    # no-failure control: only its valid window A
                sel = [r for r in rows if r["failure"] == f and r["window"] == window and r.get(m) is not None]
                if not sel:
                    continue
                x = np.array([r["width_factor"] for r in sel]) * (1 + 0.04 * (FAILURES.index(f) - 1))
                y = np.array([r[m] for r in sel])
                ax.plot(x, y, mk, color=colours[f], alpha=0.35, ms=4)
                mean = [np.mean(y[np.isclose(x / (1 + 0.04 * (FAILURES.index(f) - 1)), w)]) for w in widths]
                ax.plot(np.array(widths) * (1 + 0.04 * (FAILURES.index(f) - 1)), mean, "-" + mk,
                        color=colours[f], label=f"{f}, window {window}")
        if m.endswith("cluster"):
            ax.axhline(1.0, color="k", lw=0.8, ls=":")
        if m == "intact_overlap_max":
            ax.axhline(OVERLAP_BOUND, color="k", lw=0.8, ls="--")
            ax.set_yscale("log")
        ax.set_xscale("log")
        ax.set_xlabel("contact width / W0")
        ax.set_title(m.replace("_", " "), fontsize=10)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("localisation measures per seed (dots) and mean (lines); decision per width "
                 + ", ".join(f"x{w}: {verdict(d)}" for w, d in dec.items()), fontsize=10)
    save_figure(fig, out / "measures.png", dpi=110)
    files.append(out / "measures.png")
    if field_dir is not None:
        files += plot_field(field_dir, out)
    return files


def plot_field(sdir: Path, out: Path) -> list:
    """D2_min maps and failed contacts of one seed at W0 (window B; the no-failure control in
    its valid window A), and the stress and intact-overlap histories of the three runs."""
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle

    from icedem.plotting import pyplot, save_figure

    plt = pyplot()
    rng = np.random.default_rng(0)
    names = [("weaken_w1", "weakening"), ("cap_w1", "failure, no softening"), ("none", "no failure")]
    runs = {n: (loc.read_dump(sdir / n / "dump.lammpstrj"), loc.read_contacts(sdir / n / "contacts.dump"),
                read_record(sdir / n / "record.dat")) for n, _ in names}
    jam = int(frame_at(runs["none"][0], jamming_step(runs["none"][2]))["step"])
    end_a = valid_end(overlap_history(runs["none"][0], runs["none"][1]), jam)
    fig, axes = plt.subplots(1, 3, figsize=(16, 5.8))
    for ax, (n, label) in zip(axes, names):
        frames, contacts, _ = runs[n]
        end = end_a if n == "none" else frames[-1]["step"]
        ref, last = frame_at(frames, jam), frame_at(frames, end)
        m = loc.measures(ref, last, frames[0], contacts.get(last["step"]), rng)
        xy, d2 = m["_d2min"]
        floes = last["type"] == 1
        good = np.isfinite(loc.d2min(ref["xy"][floes], last["xy"][floes], ref["Lx"],
                                     2.6 * np.mean(ref["radius"][floes])))
        coll = PatchCollection([Circle(p, r) for p, r in zip(xy, last["radius"][floes][good])],
                               cmap="magma_r", linewidths=0)
        coll.set_array(np.log10(np.maximum(d2, 1e-6)))
        ax.add_collection(coll)
        walls = last["xy"][~floes]
        ax.plot(walls[:, 0], walls[:, 1], "s", color="0.5", ms=2)
        if "_failed_xy" in m and len(m["_failed_xy"]):
            ax.plot(m["_failed_xy"][:, 0], m["_failed_xy"][:, 1], ".", color="C2", ms=3, label="failed contacts")
            ax.legend(loc="upper right", fontsize=7)
        ax.set_xlim(0, ref["Lx"])
        ax.set_ylim(last["xy"][:, 1].min() - 80, last["xy"][:, 1].max() + 80)
        ax.set_aspect("equal")
        ax.set_title(f"{label}: D2min top-10% share {m['d2min_top10_share']:.2f}", fontsize=9)
        fig.colorbar(coll, ax=ax, shrink=0.7, label="log10 D2min (m^2)")
    save_figure(fig, out / "field.png", dpi=110)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for n, label in names:
        frames, contacts, rec = runs[n]
        a1.plot(rec["strain"], rec["stress_N_per_m"] / 1e3, lw=1, label=label)
        o = overlap_history(frames, contacts)
        a2.plot(np.interp(o[:, 0], rec["step"], rec["strain"]), o[:, 2], lw=1, label=label + ", largest")
        a2.plot(np.interp(o[:, 0], rec["step"], rec["strain"]), o[:, 1], lw=1, ls=":", label=label + ", mean")
    a1.set_yscale("symlog", linthresh=1.0)
    a1.set_xlabel("uniaxial strain")
    a1.set_ylabel("wall stress (kN per m)")
    a2.axhline(OVERLAP_BOUND, color="k", ls="--", lw=0.8)
    a2.set_yscale("log")
    a2.set_xlabel("uniaxial strain")
    a2.set_ylabel("intact-contact overlap / smaller radius")
    for a in (a1, a2):
        a.legend(fontsize=7)
        a.grid(alpha=0.3)
    save_figure(fig, out / "stress_overlap.png", dpi=110)
    return [out / "field.png", out / "stress_overlap.png"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.floe_scale", description=__doc__.split("\n\n")[0])
    parser.add_argument("--params", help="K_Ic parameter file (JSON from icedem.sweep)")
    parser.add_argument("--kic", type=float, help="K_Ic per metre of contact width instead of a file (N m^-5/2)")
    parser.add_argument("--out", default="demo_output/floe_scale", help="output directory (default demo_output/floe_scale)")
    parser.add_argument("--np", type=int, default=1, dest="nprocs", help="MPI ranks per run (count, default 1)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5], help="field seeds (seeds, default 1 2 3 4 5)")
    parser.add_argument("--widths", type=float, nargs="+", default=[0.3, 1.0, 3.0, 10.0],
                        help="contact widths as factors of W0 (-, default 0.3 1 3 10)")
    parser.add_argument("--field", action="append", default=[], metavar="KEY=VALUE",
                        help="field generator setting, e.g. --field Lx=1000 (m or -, as the generator's --help; repeatable)")
    parser.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                        help="any deck variable, e.g. --var strain=0.1 (units as the deck; repeatable)")
    parser.add_argument("--no-run", action="store_true",
                        help="run nothing: analyse the runs that exist (a part of the study; a width with runs "
                             "of fewer than 5 seeds is not decided)")
    parser.add_argument("--overlaps", nargs="+", metavar="RUNDIR",
                        help="only print the intact-contact overlap history of these run directories (-, overlap / smaller radius)")
    args = parser.parse_args(argv)
    if args.overlaps:
        for wd in map(Path, args.overlaps):
            rec = read_record(wd / "record.dat")
            o = overlap_history(loc.read_dump(wd / "dump.lammpstrj"), loc.read_contacts(wd / "contacts.dump"))
            print(f"{wd}: strain, mean and largest intact overlap / smaller radius")
            for step, mean, top in o:
                print(f"  {np.interp(step, rec['step'], rec['strain']):.4f} {mean:.4f} {top:.4f}")
        return 0
    try:
        kic = resolve_kic(args.params, args.kic)
    except fitmod.ParamsError as exc:
        print(f"ERROR: {exc}", file=sys.stderr)
        return 2
    variables = {"ndump": 2000, "K_Ic": kic}
    for item in args.var:
        key, sep, value = item.partition("=")
        if not sep:
            parser.error(f"--var wants NAME=VALUE, got {item!r}")
        variables[key] = value
    spec_kw = {}
    for item in args.field:
        key, sep, value = item.partition("=")
        if not sep or key not in fsf.FieldSpec.__dataclass_fields__:
            parser.error(f"--field wants KEY=VALUE with KEY one of {list(fsf.FieldSpec.__dataclass_fields__)}, got {item!r}")
        spec_kw[key] = type(getattr(fsf.FieldSpec(), key))(value)
    E = float(variables.get("E", deck.defaults("floe_scale_2d")["E"]))
    n = float(variables.get("exponent", deck.defaults("floe_scale_2d")["exponent"]))
    W0 = chord_width(kic, E, fsf.FieldSpec(**spec_kw), n)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print(f"floe_scale_2d: K_Ic = {kic:.4g} N m^-{1 + n:g}, exponent {n:g}, W0 = {W0:.3g} m (chord at failure), E = {E:.3g} Pa; "
          f"seeds {args.seeds}, widths x{args.widths}")
    rows, walls = [], {}
    for seed in args.seeds:
        sdir = out / f"seed{seed}"
        sdir.mkdir(exist_ok=True)
        spec = fsf.FieldSpec(**dict(spec_kw, seed=seed))
        if not (sdir / "field.data").exists():
            fsf.write_data(fsf.make_field(spec), sdir / "field.data")
        data = str((sdir / "field.data").resolve())
        plan = [("none", dict(variables, failure="none", width=W0, data=data))]
        plan += [(f"{f}_w{w:g}", dict(variables, failure=f, width=w * W0, data=data))
                 for w in args.widths for f in ("weaken", "cap")]
        for name, v in plan:
            if args.no_run:
                continue
            walls[f"seed{seed}/{name}"] = wall = run_once(sdir / name, v, args.nprocs)
            print(f"  seed {seed} {name}: {'done' if wall == 0 else f'{wall:.0f} s'}", flush=True)
        if (sdir / "none" / "summary.txt").exists():
            rows += analyse_seed(sdir, args.widths)
    write_csv(rows, out / "runs.csv")
    dec = decision(read_csv(out / "runs.csv"))
    doc = {"K_Ic": kic, "exponent": n, "E": E, "W0": W0, "seeds": args.seeds, "widths": args.widths,
           "overlap_bound": OVERLAP_BOUND, "decision": dec, "wall_s": walls}
    (out / "decision.json").write_text(json.dumps(doc, indent=2) + "\n")
    (out / "results.md").write_text(results_markdown(read_csv(out / "runs.csv"), dec))
    first = out / f"seed{args.seeds[0]}"
    files = plot(read_csv(out / "runs.csv"), dec, out, first if 1.0 in args.widths else None)
    for wf, d in dec.items():
        print(f"  width x{wf}: localisation {verdict(d)} "
              f"(against cap: {d['cap']['passed']} measures, against none: {d['none']['passed']})")
    for f in files + [out / "runs.csv", out / "decision.json", out / "results.md"]:
        print(f"  wrote {f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
