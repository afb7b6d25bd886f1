"""The style pages as reStructuredText for a LAMMPS documentation build (one source: docs/*.md).

    python -m icedem.docs_rst [--out build/docs-rst]     (make docs-rst)

Each ``docs/<kind>_ice_<name>.md`` becomes ``<kind>_ice_<name>.rst`` in the layout of LAMMPS's
own pages: the title underlined with ``=``, sections with ``-``, code as ``.. code-block::
LAMMPS``, tables as ``.. list-table::``. The converter knows the Markdown the pages use (headings,
paragraphs, fenced code, pipe tables, bullet and numbered lists, inline code, links); a test
checks that every page converts and parses without warnings.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

from icedem import env

UNDERLINE = {1: "=", 2: "-", 3: "^", 4: '"'}
LIST_ITEM = re.compile(r"^(\s*)([-*]|\d+\.)\s+(.*)$")


def inline(text: str) -> str:
    """Inline Markdown to RST: code spans, links (to .md pages: their .html), bold and italics
    are alike in both."""
    parts = re.split(r"(`[^`]+`)", text)
    out = []
    for part in parts:
        if part.startswith("`") and part.endswith("`") and len(part) > 1:
            out.append(f"``{part[1:-1]}``")
            continue
        part = part.replace("|", "\\|")    # |x| is a norm here, not an RST substitution
        part = re.sub(r"\[([^\]]+)\]\(([^)]+)\)",
                      lambda m: f"`{m.group(1)} <{re.sub(r'[.]md(#.*)?$', r'.html', m.group(2))}>`__",
                      part)
        out.append(part)
    text = "".join(out)
    # RST needs inline markup to end before a word character: add an escaped space where
    # Markdown put markup right against letters (e.g. ``k``s)
    return re.sub(r"(``[^`]+``)(?=\w)", r"\1\\ ", text)


def table(rows: list) -> list:
    cells = [[inline(c.strip().replace("\\|", "|")) for c in re.split(r"(?<!\\)\|", row.strip().strip("|"))]
             for row in rows]
    header, body = cells[0], [r for r in cells[2:]]
    out = [".. list-table::", "   :header-rows: 1", ""]
    for row in [header] + body:
        row = row + [""] * (len(header) - len(row))
        out.append(f"   * - {row[0] or ' '}")
        for cell in row[1:len(header)]:
            out.append(f"     - {cell or ' '}")
    return out + [""]


def join_split_code_spans(lines: list) -> list:
    """A code span that Markdown lets run across a line break is joined onto one line (outside
    fenced code), so that each line converts on its own."""
    out, fenced = [], False
    for line in lines:
        if line.startswith("```"):
            fenced = not fenced
        if not fenced and out and out[-1].count("`") % 2 == 1 and not out[-1].startswith("```"):
            out[-1] = out[-1] + " " + line.strip()
        else:
            out.append(line)
    return out


def convert(md: str) -> str:
    lines = join_split_code_spans(md.splitlines())
    out = []
    k = 0
    prev_list_indent = None
    item_text = 2    # where the text of the current list item starts, after its marker
    while k < len(lines):
        line = lines[k]
        if line.startswith("```"):
            lang = line[3:].strip()
            k += 1
            block = []
            while k < len(lines) and not lines[k].startswith("```"):
                block.append(lines[k])
                k += 1
            k += 1
            language = "python" if lang == "python" else "bash" if lang in ("bash", "sh") else "LAMMPS"
            out += ["", f".. code-block:: {language}", ""] + [f"   {b}" if b else "" for b in block] + [""]
            prev_list_indent = None
            continue
        if line.startswith("    ") and (not out or out[-1] == "") and prev_list_indent is None:
            block = []
            while k < len(lines) and (lines[k].startswith("    ") or not lines[k].strip()):
                block.append(lines[k][4:])
                k += 1
            while block and not block[-1].strip():
                block.pop()
            out += ["::", ""] + [f"   {b}" if b else "" for b in block] + [""]
            continue
        m = re.match(r"^(#{1,4}) (.*)$", line)
        if m:
            title = inline(m.group(2).strip())
            out += ["", title, UNDERLINE[len(m.group(1))] * len(title), ""]
            k += 1
            prev_list_indent = None
            continue
        if line.startswith("|") and k + 1 < len(lines) and re.match(r"^\|[\s|:-]+\|$", lines[k + 1]):
            rows = []
            while k < len(lines) and lines[k].startswith("|"):
                rows.append(lines[k])
                k += 1
            out += [""] + table(rows)
            prev_list_indent = None
            continue
        m = LIST_ITEM.match(line)
        if m:
            indent = len(m.group(1))
            if prev_list_indent is None or indent != prev_list_indent:
                out.append("")
            bullet = "*" if m.group(2) in "-*" else "#."
            out.append(" " * indent + f"{bullet} {inline(m.group(3))}")
            item_text = indent + len(bullet) + 1
            prev_list_indent = indent
            k += 1
            continue
        if prev_list_indent is not None and line.strip() and line.startswith(" "):
            out.append(" " * item_text + inline(line.strip()))    # the item continued
            k += 1
            continue
        if not line.strip():
            prev_list_indent = None
        elif prev_list_indent is not None:
            out.append("")
            prev_list_indent = None
        out.append(inline(line))
        k += 1
    text = "\n".join(out)
    return re.sub(r"\n{3,}", "\n\n", text).strip() + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m icedem.docs_rst",
                                     description="Write the style pages of docs/ as RST for a "
                                                 "LAMMPS documentation build.")
    parser.add_argument("--out", type=Path, default=env.ROOT / "build" / "docs-rst",
                        help="output directory (default build/docs-rst)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for page in sorted((env.ROOT / "docs").glob("*_ice_*.md")):
        (args.out / f"{page.stem}.rst").write_text(convert(page.read_text()))
        print(args.out / f"{page.stem}.rst")
    return 0


if __name__ == "__main__":
    sys.exit(main())
