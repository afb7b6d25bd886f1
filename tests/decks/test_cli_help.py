"""Every driver's command line: one program-name style, help for every argument, units for every
number, and no raw reStructuredText in what --help prints."""

import argparse
import importlib
import re

import pytest

DRIVERS = ["sweep", "floe_scale", "ridge", "drop_drift", "bench", "lattice", "ensemble", "two_floe",
           "analysis.readers", "analysis.fit", "analysis.snapshots",
           "analysis.record", "accuracy", "docs_rst"]

# a unit in parentheses: SI units, "-" for dimensionless, or what a count counts
UNIT = re.compile(r"\((?:[^()]*?[ ,;])?(m|s|min|m/s|Pa|N|N/m|N m\^-5/2|J|kg/m\^3|-|steps?|ranks?|"
                  r"runs?|particles?|spacings?|frames?|bands?|members?|seeds?|repeats?|count|x)"
                  r"[,;)]")


class Captured(Exception):
    pass


def parser_of(name):
    """The ArgumentParser that main() builds, caught at parse_args."""
    module = importlib.import_module(f"icedem.{name}")
    if not hasattr(module, "main"):                      # a package run as python -m
        module = importlib.import_module(f"icedem.{name}.__main__")
    seen = []

    def capture(self, *args, **kwargs):
        seen.append(self)
        raise Captured

    original = argparse.ArgumentParser.parse_args
    argparse.ArgumentParser.parse_args = capture
    try:
        with pytest.raises(Captured):
            module.main([])
    finally:
        argparse.ArgumentParser.parse_args = original
    return seen[0]


def all_parsers(parser):
    yield parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                yield from all_parsers(sub)


@pytest.mark.parametrize("name", DRIVERS)
def test_help_names_the_module_and_gives_units(name):
    top = parser_of(name)
    assert top.prog == f"python -m icedem.{name}"
    for parser in all_parsers(top):
        text = parser.format_help()
        assert "``" not in text and ":func:" not in text and ":mod:" not in text, text
        for action in parser._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            label = "/".join(action.option_strings) or action.dest
            assert action.help, f"{parser.prog} {label}: no help text"
            if action.type in (int, float):
                assert UNIT.search(action.help), f"{parser.prog} {label}: no unit in {action.help!r}"
