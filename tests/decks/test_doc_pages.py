"""The style pages follow LAMMPS's own structure, and no page names a path outside the
repository or an issue number."""

import re

import pytest

from icedem import env

DOCS = env.ROOT / "docs"
KIND_SECTION = {
    "pair": "Mixing, shift, table, tail correction, restart, rRESPA info",
    "fix": "Restart, fix_modify, output, run start/stop, and minimize info",
    "compute": "Output info",
    "bond": "Restart and other info",
}
ORDER = ["Syntax", "Examples", "Description", None, "Restrictions", "Related commands", "Default"]


@pytest.mark.parametrize("page", sorted(p.name for p in DOCS.glob("*_ice_*.md")))
def test_style_page_has_the_lammps_structure(page):
    text = (DOCS / page).read_text()
    kind = page.split("_")[0]
    style = page[len(kind) + 1:-3].replace("_", "/")
    lines = text.splitlines()
    assert lines[0] == f"# {kind}{'_style' if kind in ('pair', 'bond') else ''} {style} command"
    in_code = False
    heads = []
    for line in lines:
        if line.startswith("```"):
            in_code = not in_code
        elif not in_code and line.startswith("## "):
            heads.append(line[3:])
    want = [KIND_SECTION[kind] if h is None else h for h in ORDER]
    assert [h for h in heads if h in want] == want, heads


@pytest.mark.parametrize("page", sorted(str(p.relative_to(env.ROOT)) for p in
                                        list(DOCS.glob("*.md")) + list(env.ROOT.glob("input_decks/*/README.md"))
                                        + [env.ROOT / "README.md"]))
def test_no_outside_paths_or_issue_numbers(page):
    text = (env.ROOT / page).read_text()
    assert not re.search(r"/work/|shared/references|\.\./shared|DESIGN\.md", text)    # build machine
    assert not re.search(r"\bissue\s*#?\d+", text, flags=re.I)


@pytest.mark.parametrize("page", sorted(p.name for p in DOCS.glob("*_ice_*.md")))
def test_page_converts_to_rst_that_parses_cleanly(page):
    """make docs-rst: each page as RST for a LAMMPS doc build parses without a warning (docutils,
    with Sphinx's code-block directive taken as docutils' code directive)."""
    import io

    from docutils.core import publish_doctree
    from docutils.parsers.rst import directives
    from docutils.parsers.rst.directives.body import CodeBlock

    from icedem import docs_rst
    directives.register_directive("code-block", CodeBlock)
    rst = docs_rst.convert((DOCS / page).read_text())
    assert rst.splitlines()[0].endswith(" command") and set(rst.splitlines()[1]) == {"="}
    messages = io.StringIO()
    publish_doctree(rst, settings_overrides={"report_level": 2, "warning_stream": messages,
                                             "syntax_highlight": "none", "halt_level": 5})
    assert messages.getvalue() == ""
