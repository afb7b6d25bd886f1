"""docs/performance.md from the results of one invocation (nothing else goes in as a figure)."""

from pathlib import Path

FINDINGS = Path(__file__).with_name("findings.md")
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Modify", "Other")


def g(x, digits=3):
    """A number with ``digits`` significant figures, and k/M/G for big ones."""
    if x is None:
        return "–"
    if isinstance(x, str):
        return x
    if isinstance(x, int) and abs(x) < 100000:
        return str(x)
    ax = abs(x)
    if ax >= 1e12:
        return f"{x:.2e}"
    for div, suf in ((1e9, " G"), (1e6, " M"), (1e3, " k")):
        if ax >= div:
            return _sig(x / div, digits) + suf
    return _sig(x, digits)


def _sig(x, digits):
    if x == 0:
        return "0"
    text = f"{x:.{digits}g}"
    if "e" in text:  # 100..999 with 3 digits never gets here; small numbers may
        text = f"{x:.{digits - 1}e}"
    return text


def short_function(name):
    """``file:function [library]`` from callgrind_annotate, without the file and the library."""
    name = name.split(" [", 1)[0]
    if ":" in name and not name.startswith(("LAMMPS_NS", "icedem")):
        head, _, tail = name.partition(":")
        if "/" in head or head == "???" or head.endswith((".c", ".cpp", ".h", ".S")):
            name = tail
    return name


def pct(x):
    return "–" if x is None else f"{100 * x:.0f} %"


def markdown(res, json_name="performance.json"):
    """docs/performance.md from the results of one invocation, section by section."""
    out = []
    _header(res, out.append, json_name)
    for section in (_targets, _scenes, _parallel, _features, _time_to_solution, _callgrind,
                    _configuration, _findings):
        section(res, out.append)
    return "\n".join(out) + "\n"


def _header(res, w, json_name):
    """Title, the run's metadata table, how to read the figures, and any failures."""
    meta = res["meta"]
    o = meta["options"]
    w("# IceDEM performance\n")
    w("Written by `make bench` (`python -m icedem.bench`, scripts/icedem/bench/). Every figure on "
      "this page comes from runs made by that one invocation; the raw numbers, every repeat and "
      f"every parsed LAMMPS timing line are in `{json_name}`.\n")
    w("| | |\n|---|---|")
    w(f"| date | {meta['date_utc']} |")
    w(f"| command | `{meta['command'].strip()}` |")
    w(f"| machine | {meta.get('Model name', '?')}, {meta.get('CPU(s)', '?')} CPUs "
      f"({meta.get('Core(s) per socket', '?')} cores/socket x {meta.get('Socket(s)', '?')} "
      f"socket, {meta.get('Thread(s) per core', '?')} thread/core), hypervisor "
      f"{meta.get('Hypervisor vendor', 'none')} |")
    w(f"| engine | LAMMPS Python module {meta.get('lammps_python_module', '?')} (PyPI wheel, MPICH), "
      f"IceDEM plugin from commit `{meta.get('git_commit', '?')[:10]}`"
      f"{' (with uncommitted changes)' if meta.get('git_dirty') else ''} |")
    w(f"| options | scale {o['scale']}, steps {o['steps'] or 'per-scene default'}, warmup "
      f"{o['warmup']}, ranks {o['ranks']}, repeat {o['repeat']} (fastest kept), nice {o['nice']} |")
    la0, la1 = meta.get("load_average_start"), meta.get("load_average_end")
    fmt_la = lambda la: " / ".join(f"{x:.1f}" for x in la) if la else "?"
    w(f"| load average (1/5/15 min) | start {fmt_la(la0)}, end {fmt_la(la1)} (2 cores) |")
    w(f"| wall time of the benchmark | {meta.get('bench_wall_s', 0):.0f} s |")
    w("| IceDEM styles present | " + ", ".join(
        f"{k}: {'yes' if v else 'no'}" for k, v in meta["styles_present"].items()) + " |\n")
    w("**Read the ratios, not the absolute times.** The machine is shared (see the load average "
      "and the `CPU use` column: LAMMPS's own report of how much of the wall time its processes "
      "got), so absolute rates here are noisy and low. Ratios between runs of the same invocation, "
      "made back to back on the same configuration, are the figures that count. Parallel "
      "efficiency is the most exposed to other load: a second rank competes with every other "
      "process on a 2-core machine. Four measures of each ratio are given: wall time (the "
      "fastest of the interleaved repeats), the same scaled by each run's CPU share, and, from "
      "callgrind on a small copy of the scene, instructions and a cycle estimate, which no "
      "other load can disturb.\n")

    if res.get("failures"):
        w("## Failures\n")
        w("These runs stopped with an error; the figures that need them are missing below.\n")
        for f in res["failures"]:
            w(f"- {f['case']} on {f['ranks']} rank(s): `{f['error']}`")
        w("")


def _targets(res, w):
    """The targets against the engine's built-in styles, by four measures."""
    w("## Targets\n")
    w("| target | measured (wall time) | CPU-normalised | by instruction count | by cycle "
      "estimate | goal | verdict (wall time) | time and cycle estimate agree (within 25 %) |\n"
      "|---|---|---|---|---|---|---|---|")
    for comp in res["comparisons"]:
        if comp["group"] != "target":
            continue
        v = comp["value"]
        ok = "–" if v is None else ("met" if v >= comp["target"] else
                                    f"missed by {100 * (1 - v / comp['target']):.0f} %")
        w(f"| {comp['name']} | {g(v)} | {g(comp.get('value_cpu'))} | {g(comp.get('ir_ratio'))} | "
          f"{g(comp.get('cest_ratio'))} | ≥ {comp['target']:g} | {ok} | "
          f"{_agree(v, comp.get('cest_ratio'))} |")
    if not any(c["group"] == "target" for c in res["comparisons"]):
        w("| ice/beam and ice/contact against the built-ins | not measured | | the IceDEM styles "
          "are not in this build |")
    for p in res["parallel"]:
        if p["target"] is None:
            continue
        v = p["efficiency"]
        ok = "met" if v >= p["target"] else f"missed by {100 * (p['target'] - v):.0f} points"
        w(f"| parallel efficiency, {p['case']} on {p['ranks']} ranks | {pct(v)} | "
          f"{pct(p.get('efficiency_cpu'))} | | | ≥ "
          f"{pct(p['target'])} | {ok} | |")
    w("")
    w("The cycle estimate is callgrind's instruction count plus its simulated cache misses and "
      "mispredicted branches, weighted as KCachegrind does (Ir + 10 × (L1 misses + mispredicts) "
      "+ 100 × LL misses): like the instruction count it is free of the machine's load, and it "
      "also sees what a style loses to data-dependent branches and scattered memory. Where wall "
      "time and cycle estimate disagree, either the load on the machine moved the timing "
      "(compare the CPU-use column of the two runs) or the small callgrind scene (it fits in "
      "the caches) misses memory traffic that the full-size scene pays for.\n")
    w("The ratios of evaluations/s use the kernel's own section of LAMMPS's timing breakdown "
      "(Bond for bonds, Pair for contacts): integration, communication and neighbour lists are "
      "the same for both styles and would only dilute the ratio towards 1. The whole-loop "
      "rates are in the scene tables.\n")


def _scenes(res, w):
    """One table per scene: every case's rates and LAMMPS's timing breakdown."""
    cases = res["cases"]
    w("## Scenes\n")
    for name, sc in res["scenes"].items():
        kind = cases[sc["cases"][0]]["kind"] if sc["cases"] else "bond"
        item = "bonds" if kind == "bond" else "contacts"
        w(f"### {name}: {sc['title']}\n")
        w(f"Neighbour lists: {sc['neighbour']}. Preparation (untimed): {sc['prep_wall_s']:.1f} s "
          "wall.\n")
        w(f"| case | ranks | atoms | steps | loop (s) | CPU use | atom-steps/s per core | {item} "
          f"(mean) | {item[:-1]} evals/s per core, loop | ... in {('Bond' if kind == 'bond' else 'Pair')} "
          f"section | ns per eval | " + " | ".join(f"{s} %" for s in SECTIONS)
          + " | memory (bytes/atom) |")
        w("|" + "---|" * (12 + len(SECTIONS)))
        for cid in sc["cases"]:
            c = cases[cid]
            for r, d in c["best"].items():
                shares = " | ".join(g(d["shares_percent"].get(s), 2) for s in SECTIONS)
                w(f"| {c['label']} | {r} | {d['atoms']} | {d['steps']} | {d['loop_time_s']:.3g} | "
                  f"{g(d['cpu_use_percent'])} % | {g(d['atom_steps_per_s_per_core'])} | "
                  f"{g(d['items_mean'])} | {g(d['evals_per_s_per_core'])} | "
                  f"{g(d['kernel_evals_per_s_per_core'])} | {g(d['kernel_ns_per_eval'])} | "
                  f"{shares} | {g(d.get('memory_bytes_per_atom'))} |")
        w("")
        nb = [(cases[cid]["label"], r, d) for cid in sc["cases"]
              for r, d in cases[cid]["best"].items() if d.get("neighbors_total")]
        if nb:
            w("Neighbour-list statistics of the timed runs (LAMMPS's own, after the run): "
              + "; ".join(f"{lab} np{r}: {g(d['neighbors_total'])} pairs in the list, "
                          f"{d['neighbor_builds']} builds ({d['dangerous_builds']} dangerous)"
                          for lab, r, d in nb) + ".\n")


def _parallel(res, w):
    """Parallel efficiency of each case on N ranks."""
    cases = res["cases"]

    def best(cid, r=1):
        return cases.get(cid, {}).get("best", {}).get(str(r))

    w("## Parallel efficiency\n")
    w("Efficiency = T(1 rank) / (N · T(N ranks)), whole-loop wall time of the same case.\n")
    w("CPU-normalised: each loop time scaled by the CPU share LAMMPS reports for that run, which "
      "takes out most of the time the ranks were waiting for a core (on a loaded 2-core machine "
      "a 2-rank run cannot get both cores).\n")
    w("| case | ranks | efficiency | CPU-normalised | CPU use, 1 rank | CPU use, N ranks |\n"
      "|---|---|---|---|---|---|")
    for p in res["parallel"]:
        d1, d = best(p["case"], 1), best(p["case"], p["ranks"])
        w(f"| {p['case']} | {p['ranks']} | {pct(p['efficiency'])} | "
          f"{pct(p.get('efficiency_cpu'))} | {g(d1['cpu_use_percent']) if d1 else '–'} % | "
          f"{g(d['cpu_use_percent']) if d else '–'} % |")
    w("")


def _features(res, w):
    """What each optional feature costs, and the built-ins' own feature costs."""
    w("## What each optional feature costs\n")
    w("A ratio above 1 is what the feature costs: kernel time per evaluation (for the bond and "
      "contact laws) or loop time per atom-step (for fixes), with the feature on over off, on "
      "one rank. The built-in styles' own feature costs are given for reference.\n")
    w("| feature | ratio (wall time) | CPU-normalised | by instruction count | by cycle estimate "
      "| measured as |\n|---|---|---|---|---|---|")
    for group in ("feature", "reference"):
        for comp in res["comparisons"]:
            if comp["group"] != group:
                continue
            how = {"cost": "kernel time (instructions) per evaluation",
                   "loop": "loop time per atom-step (instructions in kernel + fixes)",
                   "kernel": "kernel evaluations/s"}[comp["metric"]]
            ref = " (built-in, reference)" if group == "reference" else ""
            w(f"| {comp['name']}{ref} | {g(comp['value'])} | {g(comp.get('value_cpu'))} | "
              f"{g(comp.get('ir_ratio'))} | {g(comp.get('cest_ratio'))} | {how} |")
    w("")


def _time_to_solution(res, w):
    """Time to solution of the decks' studies."""
    w("## Time to solution\n")
    tts = res.get("time_to_solution", {})
    for key, val in tts.items():
        if val.get("status") == "measured":
            w(f"**{key}**: {val['summary']}\n")
            for line in val.get("lines", []):
                w(line)
            w("")
        else:
            w(f"**{key}**: {val.get('note', val.get('status'))}\n")


def _callgrind(res, w):
    """Instruction counts and cycle estimates per evaluation (callgrind)."""
    w("## Instruction counts and cycle estimates (callgrind)\n")
    if res.get("callgrind_note"):
        w(res["callgrind_note"] + "\n")
    cg = res.get("callgrind", [])
    if cg:
        w(f"`valgrind --tool=callgrind --branch-sim=yes --cache-sim=yes --collect-atstart=no "
          f"--toggle-collect='*::compute(int, int)' "
          f"--toggle-collect='LAMMPS_NS::Modify::*'` on a small copy of each scene (scale {cg[0]['scale']}, {res['meta']['options']['callgrind_steps']} steps, "
          "1 rank): instructions in the kernel and everything it calls, divided by the "
          "evaluations (the kernel calls include the set-up force computation of each `run`, "
          "where a style may also set up its reference state). These counts do not depend on "
          "the machine's load and repeat exactly; they do not see cache misses or the cost of "
          "each instruction, so they complement the timed ratios rather than replace them.\n")
        w("| case | atoms | interactions | kernel calls | instructions per evaluation | "
          "mispredicted branches per evaluation | L1 misses per evaluation | cycle estimate per "
          "evaluation | instructions in fixes (Modify) per atom-step |")
        w("|---|---|---|---|---|---|---|---|---|")
        for c in cg:
            w(f"| {c['case']}: {c['label']} | {c['atoms']} | {g(c['items'])} | {c['kernel_calls']} | "
              f"{g(c['ir_per_eval'])} | {g(c.get('mispredicts_per_eval'))} | "
              f"{g(c.get('l1_misses_per_eval'))} | {g(c.get('cest_per_eval'))} | "
              f"{g(c.get('modify_ir_per_atom_step'))} |")
        w("")
        by_id = {c["case"]: c for c in cg}
        for a, b in (("sheet3d/ice-beam", "sheet3d/bpm-rotational"),
                     ("pile/ice-contact", "pile/granular")):
            if a in by_id and b in by_id and by_id[a]["ir_per_eval"]:
                w(f"- {a} / {b}: {g(by_id[a]['ir_per_eval'] / by_id[b]['ir_per_eval'])} "
                  f"instructions, {g(by_id[a]['cest_per_eval'] / by_id[b]['cest_per_eval'])} "
                  "estimated cycles per evaluation.")
        w("")
        for c in cg:
            if not c["top_self"]:
                continue
            w(f"<details><summary>{c['label']}: where the kernel's instructions go (self cost)"
              f"</summary>\n\n| instructions | share | mispredicted branches | L1 data misses | "
              f"function |\n|---|---|---|---|---|")
            for f in c["top_self"]:
                w(f"| {g(f['ir'])} | {f['percent']:.1f} % | {g(f.get('mispredicts'))} | "
                  f"{g(f.get('l1_misses'))} | `{short_function(f['function'])[:160]}` |")
            w("\n</details>\n")


def _configuration(res, w):
    """How each comparison is configured, and what is counted."""
    cases = res["cases"]
    w("## How each comparison is configured\n")
    for name, sc in res["scenes"].items():
        w(f"**{name}**: parameters {_params(sc['params'])}.\n")
        for cid in sc["cases"]:
            w(f"- *{cases[cid]['label']}*: {cases[cid]['how']}.")
        w("")
    w("All decks: `units si`, `newton off`, `comm_modify vel yes`, `special_bonds lj 1 1 1 coul "
      "1 1 1` for the bonded scenes (bonded pairs stay in the neighbour list; the "
      "sheets have no pair style except in the ice/contact variant, where ice/contact skips the "
      "bonded pairs), `atom_style bpm/sphere` "
      "with `fix nve/bpm/sphere` for the sheets, `atom_style sphere` with `fix nve/sphere` for the "
      "pile. Each variant of a scene reads the same data file, written once per invocation by the "
      "scene's preparation deck, runs the warm-up steps untimed, then the timed steps.\n")
    w("## What is counted\n")
    w("- **atom-steps/s per core** = atoms × steps / (loop time × ranks), from LAMMPS's "
      "`Loop time of T on N procs for S steps with A atoms` line. LAMMPS prints no "
      "`Performance:` line for `units si`; where it prints one, it is parsed and kept in the JSON.\n"
      "- **bond evaluations**: intact bonds (`compute nbond/atom`, summed, halved) at the start "
      "and the end of the timed run, mean × steps. With `newton_bond off` a bond between two "
      "ranks is computed on both; that duplicate is overhead, not counted as work.\n"
      "- **contact evaluations**: pairs in contact, r < r_i + r_j (`compute contact/atom`, "
      "summed, halved), at the start and the end of the timed run, mean × steps. The neighbour "
      "pairs the pair style visits are the \"pairs in the list\" statistic.\n"
      "- the counting computes run only in `run 0` before and after the timed run, so the timed "
      "run does not pay for them.\n"
      "- **section shares**: LAMMPS's MPI task timing breakdown (%total column); the kernel "
      "section's *avg time* over ranks gives the kernel rate.\n"
      "- **memory per atom** = LAMMPS's `Per MPI rank memory allocation` (avg) × ranks / atoms. "
      "It includes a fixed overhead of some MB per rank, so it overstates the cost per atom at "
      "small scale, and it counts the plugin's own arrays only where a style reports them "
      "through `memory_usage()`.\n")


def _findings(res, w):
    """The hand-written findings (findings.md beside this module)."""
    if FINDINGS.exists():
        w(FINDINGS.read_text())

def _agree(time_ratio, ir_ratio):
    if time_ratio is None or ir_ratio is None:
        return "–"
    import math
    return "yes" if abs(math.log(time_ratio / ir_ratio)) < math.log(1.25) else "no"


def _params(params):
    items = []
    for k, v in params.items():
        if isinstance(v, dict):
            items.append(f"{k} = {{" + ", ".join(f"{kk} {g(vv, 4)}" for kk, vv in v.items()) + "}")
        else:
            items.append(f"{k} = {g(v, 4)}")
    return ", ".join(items)
