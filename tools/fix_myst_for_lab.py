"""Make the chapters read in JupyterLab (with jupyterlab_myst) as they read in the book.

Idempotent: run it as often as you like; a notebook already fixed is not rewritten.

    .venv/bin/python tools/fix_myst_for_lab.py                 # every notebooks/0*.ipynb
    .venv/bin/python tools/fix_myst_for_lab.py notebooks/02_manipulator.ipynb
    .venv/bin/python tools/fix_myst_for_lab.py --check         # exit 1 if anything is left

What it changes (cell metadata only, so the stored outputs stay valid and no
notebook needs re-executing):

1. **Folded code.** The book folds the code of cells tagged ``hide-input`` / ``hide-cell`` and
   the output of cells tagged ``hide-output`` / ``hide-cell``; JupyterLab ignores these tags but
   honours the standard ``metadata.jupyter.source_hidden`` / ``outputs_hidden``, so those are set
   to match (a student clicks the fold bar to see the code).

Checked and left alone, because jupyterlab_myst 2.7 renders them as the book does: labelled
``$$ … $$ (label)`` displays with ``\tag`` (also indented under a list item), ``{eq}``
references, colon- and backtick-fenced admonitions and dropdowns, ``exercise`` / ``solution``
and the gated ``solution-start`` / ``solution-end``, ``{ref}``. ``{cite:p}`` shows the key
marked unresolved (the bibliography is the book's); nothing in a notebook can change that.

Cells are edited with nbformat and written back only if something changed; untouched cells stay
byte-identical.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
HIDE_INPUT = {"hide-input", "hide-cell"}
HIDE_OUTPUT = {"hide-output", "hide-cell"}


def fix_cell(cell: nbformat.NotebookNode) -> bool:
    """Fix one cell in place; True if it changed."""
    changed = False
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
