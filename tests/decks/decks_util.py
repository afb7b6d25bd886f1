"""Helpers for the deck tests: which IceDEM styles this build registers, and running a deck
file through scripts/lmp-ice."""

import subprocess

import pytest

from icedem import env

LMP_ICE = env.ROOT / "scripts" / "lmp-ice"

_CACHE = {}


def have_style(kind: str, name: str) -> bool:
    key = (kind, name)
    if key not in _CACHE:
        lmp = env.lammps(quiet=True)
        try:
            _CACHE[key] = bool(lmp.has_style(kind, name))
        finally:
            lmp.close()
    return _CACHE[key]


def require_styles(*styles):
    """Skip (naming the style) while a style the deck uses is not registered yet."""
    missing = [f"{k} {n}" for k, n in styles if not have_style(k, n)]
    if missing:
        pytest.skip(f"IceDEM style(s) not in this build yet: {', '.join(missing)}")


TWO_FLOE_STYLES = [("bond", "ice/beam"), ("pair", "ice/contact"), ("fix", "ice/buoyancy"),
                   ("fix", "ice/drag")]
FLOE_SCALE_STYLES = [("pair", "ice/floe"), ("fix", "ice/drag")]


def run_deck_file(deck, workdir, variables, nprocs=1):
    """Run a deck file with ``-var`` settings in ``workdir``; returns (process, log text)."""
    cmd = [str(LMP_ICE), "-np", str(nprocs), "-nocite", "-in", str(deck), "-log", "log.lammps",
           "-screen", "none"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=120)
    log = (workdir / "log.lammps").read_text() if (workdir / "log.lammps").exists() else ""
    return proc, log
