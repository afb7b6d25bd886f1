"""Helpers for the deck tests: the IceDEM styles the decks need, and running a deck file."""

from icedem import deck, env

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
    """Fail (naming the style) when a style the deck uses is not registered: a broken build."""
    missing = [f"{k} {n}" for k, n in styles if not have_style(k, n)]
    assert not missing, f"IceDEM style(s) missing from this build: {', '.join(missing)}"


TWO_FLOE_STYLES = [("bond", "ice/beam"), ("pair", "ice/contact"), ("fix", "ice/buoyancy"),
                   ("fix", "ice/drag")]
FLOE_SCALE_STYLES = [("pair", "ice/floe"), ("fix", "ice/drag")]


def run_deck_file(deck_file, workdir, variables, nprocs=1):
    """Run a deck file with ``-var`` settings in ``workdir``, failing or not; returns
    (icedem.deck.Result, log text)."""
    result = deck.run(deck_file, workdir, variables, nprocs, timeout=120, check=False)
    return result, result.log
