"""Make the chapters read in JupyterLab (with jupyterlab_myst) as they read in the book.

Idempotent: run it as often as you like; a notebook already fixed is not rewritten.

    .venv/bin/python tools/fix_myst_for_lab.py                 # every notebooks/0*.ipynb
    .venv/bin/python tools/fix_myst_for_lab.py notebooks/02_manipulator.ipynb
    .venv/bin/python tools/fix_myst_for_lab.py --check         # exit 1 if anything is left

What it changes (cell metadata and Markdown only, so the stored outputs stay valid and no
notebook needs re-executing):

1. **Folded code.** The book folds the code of cells tagged ``hide-input`` / ``hide-cell`` and
   the output of cells tagged ``hide-output`` / ``hide-cell``; JupyterLab ignores these tags but
   honours the standard ``metadata.jupyter.source_hidden`` / ``outputs_hidden``, so those are set
   to match (a student clicks the fold bar to see the code).
2. **Backtick directives** (```` ```{admonition} ```` … ```` ``` ````) become colon fences
   (``:::{admonition}`` … ``:::``), the form the book's conventions use (DEVELOPING.md) and the
   one JupyterLab's editor and the test's raw-MyST check treat as Markdown, not code.
3. **Displays inside list items.** A ``$$ … $$ (label)`` display indented under a list item is
   moved to the left margin (with blank lines around it). jupyterlab_myst draws an indented
   labelled display as text, so its label shows raw (``(ch2-eq-3-1)``); at the margin it is a
   numbered equation as in the book. An ordered list that continues after it keeps its numbers
   (CommonMark starts the next item's list at its own number).

Cells are edited with nbformat and written back only if something changed; untouched cells stay
byte-identical.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
HIDE_INPUT = {"hide-input", "hide-cell"}
HIDE_OUTPUT = {"hide-output", "hide-cell"}
_BACKTICK_OPEN = re.compile(r"^(?P<fence>`{3,})\{(?P<name>[A-Za-z][\w-]*)\}(?P<rest>.*)$")
_INDENTED_DISPLAY_OPEN = re.compile(r"^(?P<indent>[ \t]+)\$\$\s*$")
_DISPLAY_CLOSE = re.compile(r"^[ \t]*\$\$(\s*\([^)]*\))?\s*$")


def backtick_to_colon(src: str) -> str:
    """```` ```{name} ```` … ```` ``` ```` → ``:::{name}`` … ``:::`` (nested fences too)."""
    lines = src.split("\n")
    out: list[str] = []
    stack: list[str] = []  # the open backtick directive fences
    for line in lines:
        m = _BACKTICK_OPEN.match(line)
        if m:
            stack.append(m["fence"])
            out.append(":" * len(m["fence"]) + "{" + m["name"] + "}" + m["rest"])
        elif stack and line.strip() == stack[-1]:
            out.append(":" * len(stack.pop()))
        else:
            out.append(line)
    return "\n".join(out)


def outdent_displays(src: str) -> str:
    """Move every indented ``$$`` display (and its label line) to the left margin."""
    lines = src.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        m = _INDENTED_DISPLAY_OPEN.match(lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        j = i + 1
        while j < len(lines) and not _DISPLAY_CLOSE.match(lines[j]):
            j += 1
        if j == len(lines):  # no closing $$: leave it alone
            out.append(lines[i])
            i += 1
            continue
        block = [ln[len(m["indent"]):] if ln.startswith(m["indent"]) else ln.lstrip()
                 for ln in lines[i:j + 1]]
        if out and out[-1].strip():
            out.append("")
        out.extend(block)
        if j + 1 < len(lines) and lines[j + 1].strip():
            out.append("")
        i = j + 1
    return "\n".join(out)


def fix_cell(cell: nbformat.NotebookNode) -> bool:
    """Fix one cell in place; True if it changed."""
    changed = False
    if cell.cell_type == "markdown":
        new = outdent_displays(backtick_to_colon(cell.source))
        if new != cell.source:
            cell.source = new
            changed = True
        return changed
    tags = set(cell.metadata.get("tags", []))
    want = {}
    if tags & HIDE_INPUT:
        want["source_hidden"] = True
    if cell.cell_type == "code" and tags & HIDE_OUTPUT:
        want["outputs_hidden"] = True
    if want:
        jup = cell.metadata.setdefault("jupyter", {})
        for k, v in want.items():
            if jup.get(k) is not v:
                jup[k] = v
                changed = True
    return changed


def fix_notebook(path: Path, *, write: bool = True) -> int:
    """Fix a notebook; returns the number of cells changed (written only if > 0)."""
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    n = sum(fix_cell(c) for c in nb.cells)
    if n and write:
        nbformat.write(nb, path)
    return n


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("notebooks", nargs="*", type=Path)
    ap.add_argument("--check", action="store_true", help="change nothing; exit 1 if needed")
    args = ap.parse_args(argv)
    paths = args.notebooks or sorted((ROOT / "notebooks").glob("0*.ipynb"))
    todo = 0
    for p in paths:
        n = fix_notebook(p, write=not args.check)
        todo += n
        print(f"{p.name}: {n} cell(s) {'to fix' if args.check else 'fixed'}")
    return 1 if args.check and todo else 0


if __name__ == "__main__":
    sys.exit(main())
