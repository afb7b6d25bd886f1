"""Smoke run of the benchmark harness (docs/performance.md): ``python -m icedem.bench`` at a tiny size.

It checks that the harness runs every scene it knows, on 1 and 2 ranks, parses LAMMPS's
timing output and writes a well-formed report. It asserts no time and no speed ratio.
"""

import json
import math
import subprocess
import sys

import pytest

from conftest import ROOT

PYTHON_ICE = ROOT / "scripts" / "python-ice"


@pytest.fixture(scope="module")
def bench(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("bench")
    md, js = tmp / "performance.md", tmp / "performance.json"
    cmd = [str(PYTHON_ICE), "-m", "icedem.bench", "--scale", "0.01", "--steps", "5",
           "--warmup", "2", "--ranks", "1,2", "--floe-steps", "5", "--floe-fraction", "0.002",
           "--ridge-steps", "3", "--ridge-warmup", "1",
           "--callgrind", "yes", "--callgrind-scale", "0.01", "--callgrind-steps", "2",
           "--callgrind-only", "sheet3d/bpm-rotational-nobreak",
           "--workdir", str(tmp / "work"), "--md", str(md), "--json", str(js)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return json.loads(js.read_text()), md.read_text()


def test_every_case_has_a_parsed_timed_run(bench):
    results, _ = bench
    assert {"sheet3d", "sheet2d", "pile"} <= set(results["scenes"])
    assert results["cases"], "no case ran"
    for cid, case in results["cases"].items():
        assert "1" in case["best"], cid
        for ranks, d in case["best"].items():
            assert d["ranks"] == int(ranks)
            assert d["steps"] == 5
            # the breakdown LAMMPS prints after every timed run: these sections always appear
            assert {"Pair", "Neigh", "Comm", "Modify", "Other"} <= set(d["shares_percent"]), cid
            assert d["kernel_section"] in d["shares_percent"]
            assert d["memory_bytes_per_atom"] > 0
            for key in ("atom_steps_per_s_per_core", "evals_per_s_per_core"):
                assert math.isfinite(d[key]) and d[key] > 0, (cid, key)


def test_the_main_cases_run_on_two_ranks(bench):
    results, _ = bench
    for cid in ("sheet3d/bpm-rotational", "pile/granular"):
        assert "2" in results["cases"][cid]["best"], cid
    assert any(p["case"] == "sheet3d/bpm-rotational" for p in results["parallel"])


def test_interaction_counts_come_from_the_engine(bench):
    """A periodic triangular sheet with six-neighbour bonds has exactly 3 bonds per particle; the
    harness must read that count back from compute nbond/atom, and it must not change (the
    strengths are set at 20 % strain, far above what the small random velocities reach)."""
    results, _ = bench
    for scene in ("sheet3d", "sheet2d"):
        natoms = results["scenes"][scene]["natoms"]
        for cid in results["scenes"][scene]["cases"]:
            for d in results["cases"][cid]["best"].values():
                assert d["atoms"] == natoms
                assert d["items_start"] == d["items_end"] == 3 * natoms, cid
    for cid in results["scenes"]["pile"]["cases"]:
        for d in results["cases"][cid]["best"].values():
            # a settled pile: every particle touches something, and a sphere has at most
            # 12 touching equal-or-larger neighbours, so contacts per atom lie in (0, 6]
            assert 0 < d["items_mean"] <= 6 * d["atoms"], cid


def test_ratios_are_computed(bench):
    results, _ = bench
    names = [c["name"] for c in results["comparisons"]]
    assert any("friction" in n for n in names)
    for comp in results["comparisons"]:
        if comp["value"] is not None:
            assert math.isfinite(comp["value"]) and comp["value"] > 0, comp


def test_callgrind_counts_instructions_per_evaluation(bench):
    results, _ = bench
    if results.get("callgrind_note"):
        pytest.skip(results["callgrind_note"])
    assert results["callgrind"], "no callgrind profile"
    for c in results["callgrind"]:
        assert c["ir_per_eval"] > 0 and c["top_self"], c["case"]


def test_report_is_written(bench):
    results, md = bench
    for heading in ("# IceDEM performance", "## Targets", "## Scenes", "## Parallel efficiency",
                    "## What each optional feature costs", "## Time to solution",
                    "## Instruction counts", "## How each comparison is configured"):
        assert heading in md, heading
    assert results["meta"]["date_utc"] in md
    assert results["meta"]["Model name"] in md
    tts = results["time_to_solution"]
    ridge = tts["ridge_3d"]
    assert ridge["status"] in ("missing", "measured"), ridge
    if ridge["status"] == "measured":
        # one full-size run per ridge length, each timed over exactly the steps asked for
        assert [r["L"] for r in ridge["runs"]] == [10.0, 30.0, 60.0]
        assert all(r["steps"] == 3 and r["core_hours_full"] > 0 for r in ridge["runs"])
        # the published time step is shorter than the deck's, so it must cost more
        assert ridge["published_dt_steps"] > ridge["full_push_steps"]
    floe = tts["two_floe_2d"]
    assert floe["status"] in ("missing", "measured"), floe
    if floe["status"] == "measured":
        # the deck ran: its push is long, the timed window is ours, and the estimate is positive
        assert floe["measured_steps"] == 5
        assert floe["push_steps_per_thickness"] > floe["shortened_push_steps"]
        assert floe["sweep"]["core_hours_total"] > 0
