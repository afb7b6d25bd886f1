"""The size limits of docs/design.md ("Size"): no source file of src_ice over 500 lines, and no
function of src_ice/lammps that loops over atoms, contacts or bonds over 60 lines.

A function's length is the count of lines from the one holding its opening brace to the one
holding its closing brace, found by a scan of brace depth over the text with comments, strings
and character literals blanked; a function is a brace block whose head ends in a parameter list
(not if/for/while/switch/catch) and that is at namespace or class level. It loops over atoms,
contacts or bonds when its body holds a for loop bounded by nlocal, nall, inum, jnum or nb
(or list->inum, atom->nlocal)."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "src_ice"
MAX_FILE_LINES = 500
MAX_LOOP_FUNCTION_LINES = 60
LOOP = re.compile(r"for \(int \w+ = \w+; \w+ < (nlocal|nall|inum|jnum|nb|list->inum|atom->nlocal)\b")
KEYWORD_HEAD = re.compile(r"\b(if|for|while|switch|catch)\s*\($")


def blank(text):
    """Comments, strings and character literals replaced by blanks, newlines kept."""
    def keep_lines(m):
        return re.sub(r"[^\n]", " ", m.group(0))
    return re.sub(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', keep_lines, text, flags=re.S)


def functions(text):
    """(name, first line, last line, body) of each function defined at namespace or class level."""
    code = blank(text)
    out, stack = [], []    # stack: (line, is_function, is_scope, head)
    head_start, line = 0, 1
    for pos, ch in enumerate(code):
        if ch == "\n":
            line += 1
        elif ch == "{":
            head = " ".join(code[head_start:pos].split())
            in_function = any(f for _, f, _, _ in stack)
            params = re.search(r"\)\s*(const)?\s*(override|final|noexcept)*\s*(->\s*[\w:<>*& ]+)?\s*(:\s*.*)?$", head)
            is_function = bool(params) and not in_function and not KEYWORD_HEAD.search(head.split(")")[0] + "(")
            is_function = is_function and not re.match(r"^(if|for|while|switch|catch|else|do)\b", head)
            stack.append((line, is_function, pos, head))
            head_start = pos + 1
        elif ch == "}":
            start, is_function, opened, head = stack.pop()
            if is_function:
                name = re.sub(r"\(.*", "", head).split()[-1] if head.split() else "?"
                out.append((name, start, line, code[opened:pos]))
            head_start = pos + 1
        elif ch == ";":
            head_start = pos + 1
    return out


def sources():
    return sorted(p for p in SRC.rglob("*") if p.suffix in (".h", ".cpp"))


def test_no_source_file_over_500_lines():
    long = {str(p.relative_to(ROOT)): n for p in sources()
            if (n := len(p.read_text().splitlines())) > MAX_FILE_LINES}
    assert not long, long


def test_no_loop_function_over_60_lines():
    long = {}
    for p in sources():
        if "lammps" not in p.parts:
            continue
        for name, first, last, body in functions(p.read_text()):
            if LOOP.search(body) and last - first + 1 > MAX_LOOP_FUNCTION_LINES:
                long[f"{p.relative_to(ROOT)}:{first} {name}"] = last - first + 1
    assert not long, long


def test_the_scan_finds_functions_and_their_lengths():
    """The scanner on a known text: two functions (one a member with an initializer list), braces in
    comments and strings ignored, an if block inside not counted as a function."""
    text = 'int f(int a)\n{\n  if (a) {\n    return 1;  // }\n  }\n  return "}" [0];\n}\n' \
           'S::S(int x) : y(x)\n{\n  for (int i = 0; i < nlocal; i++) {}\n}\n'
    got = [(name, first, last) for name, first, last, _ in functions(text)]
    assert got == [("f", 2, 7), ("S::S", 9, 11)]
