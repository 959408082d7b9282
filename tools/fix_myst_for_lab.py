"""Make the chapters read in JupyterLab (with jupyterlab_myst) as they read in the book.

Idempotent: run it as often as you like; a notebook already fixed is not rewritten.

    .venv/bin/python tools/fix_myst_for_lab.py                 # every notebooks/0*.ipynb
    .venv/bin/python tools/fix_myst_for_lab.py notebooks/02_manipulator.ipynb
    .venv/bin/python tools/fix_myst_for_lab.py --check         # exit 1 if anything is left

What it changes (Markdown sources and cell metadata only, so the stored outputs stay valid and
no notebook needs re-executing):

1. **Folded code.** The book folds the code of cells tagged ``hide-input`` / ``hide-cell`` and
   the output of cells tagged ``hide-output`` / ``hide-cell``; JupyterLab ignores these tags but
   honours the standard ``metadata.jupyter.source_hidden`` / ``outputs_hidden`` (and writes the
   legacy ``collapsed`` beside ``outputs_hidden`` when it opens a notebook, so that is set too),
   so those are set to match (a student clicks the fold bar to see the code). The code cells of
   a gated solution (``solution-start`` … ``solution-end``), which the book collapses with the
   solution, are folded the same way. (Not its Markdown cells: JupyterLab shows a folded
   Markdown cell as the first line of its raw source.)
2. **One equation number, the paper's.** jupyterlab-myst numbers every display itself ((1),
   (2), … beside the ``\tag`` that KaTeX draws) and an ``{eq}`` reference shows that running
   number. The notebook's first cell becomes a JupyterLab-only cell (id
   ``jupyterlab-frontmatter``, tagged ``remove-cell``, so myst-nb leaves it out of the book)
   whose MyST frontmatter turns that numbering off (``numbering: equation: false``;
   jupyterlab-myst reads the frontmatter of the first Markdown cell only, not the notebook
   metadata); a display then shows its ``\tag`` alone. The same frontmatter numbers
   exercises and sections as the book does (``Exercise 1.2``; ``1.2.``, ``1.2.1.``).
3. **References read the tag.** Every ``{eq}`label``` becomes ``{eq}`(TAG) <label>``` with the
   ``\tag`` of the display that carries the label (in any chapter). Sphinx's math domain
   ignores an explicit title (the book still prints the number rootstab_eqnum gives it, the
   same tag), jupyterlab-myst prints the title and links it to the display (a display of
   another chapter: the title, without a target). References to untagged displays (the
   notation page) are left alone. Likewise ``{doc}`target``` gets the target's title (what
   Sphinx prints; jupyterlab-myst would print the bare name).
4. **Citations.** jupyterlab-myst 2.7 resolves no citation: it gives the notebook an empty
   citation table (``cite: {order: [], data: {}}``) and marks every ``{cite:p}`` without
   rendered text "Citation Not Found", showing the key. It cannot read ``book/references.bib``
   (the mystmd command line does that, the browser extension does not). So the
   JupyterLab-only cell lists the keys this chapter cites with the book's author-year text and
   title (from ``book/references.bib``): the reader sees ``bendrikov_1971`` flagged, and its
   reference at the top of the chapter.

The built book is unchanged: its HTML pages are byte-identical before and after (checked by
building both; only the downloadable ``.ipynb`` sources differ).

Checked and left alone, because jupyterlab_myst 2.7 renders them as the book does: labelled
``$$ … $$ (label)`` displays, colon-fenced admonitions, ``exercise`` / ``solution`` (a
dropdown) and ``{ref}`` to an exercise ("Exercise 1.2"). Not as the book: the chapter title
has no number ("1."), a gated solution's "Start of Solution" bar opens on nothing (the
solution's cells follow it) and its ``{solution-end}`` draws an empty box.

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
sys.path.insert(0, str(ROOT / "book" / "_ext"))
from rootstab_eqnum import find_tags  # noqa: E402  (the book's own \tag reader)

HIDE_INPUT = {"hide-input", "hide-cell"}
HIDE_OUTPUT = {"hide-output", "hide-cell"}
BIB = ROOT / "book" / "references.bib"
#: the id and tag of the JupyterLab-only first cell (myst-nb drops ``remove-cell`` cells)
LAB_CELL_ID = "jupyterlab-frontmatter"
LAB_CELL_TAG = "remove-cell"
FRONTMATTER_START = "---\nnumbering:\n"
DISPLAY_RE = re.compile(r"\$\$(?P<body>.+?)\$\$(?:[ \t]*\((?P<label>[^)\s]+)\))?", re.S)
EQREF_RE = re.compile(r"\{eq\}`(?:(?P<text>[^`<]*?)\s*<)?(?P<label>[^`<>]+?)>?`")
CITE_RE = re.compile(r"\{cite(?::\w+)?\}`(?P<keys>[^`]+)`")
DOCREF_RE = re.compile(r"\{doc\}`(?P<target>[^`<>]+)`")
SOLUTION_START_RE = re.compile(r"^[:`]{3,}\{solution-start\}", re.M)
SOLUTION_END_RE = re.compile(r"^[:`]{3,}\{solution-end\}", re.M)


def frontmatter(chapter: int) -> str:
    """The MyST frontmatter jupyterlab-myst reads from the first Markdown cell of a notebook.

    ``equation: false``: no running numbers beside the displays (each shows its ``\\tag``);
    exercises and sections numbered as in the book (Exercise 1.2; sections 1.1., 1.2.1.):
    jupyterlab-myst counts a notebook's ``##`` headings as level 1 (no title numbering).
    """
    n = chapter
    lines = ["---", "numbering:", "  equation: false", "  exercise:", f'    enumerator: "{n}.%s"']
    for level in (1, 2, 3):
        lines += [f"  heading_{level}:", "    enabled: true", f'    enumerator: "{n}.%s."']
    return "\n".join(lines + ["---", ""])


def chapter_number(path: Path) -> int:
    """The book's number of a chapter notebook: its place in the numbered part of _toc.yml."""
    import yaml

    toc = yaml.safe_load((ROOT / "book" / "_toc.yml").read_text())
    for part in toc.get("parts", []):
        if part.get("numbered"):
            files = [c["file"] for c in part.get("chapters", [])]
            if f"notebooks/{path.stem}" in files:
                return files.index(f"notebooks/{path.stem}") + 1
    return int(path.stem.split("_", 1)[0])


def doc_titles() -> dict[str, str]:
    """``{doc}`` target (as the chapters write it) -> the document's title, as Sphinx prints it."""
    titles = {}
    for path in sorted((ROOT / "notebooks").glob("0*.ipynb")):
        nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
        first = next(c for c in nb.cells if not is_lab_cell(c))
        titles[path.stem] = first.source.split("\n", 1)[0].lstrip("#").strip()
    for md in sorted((ROOT / "book").glob("*.md")):
        head = next((ln for ln in md.read_text().splitlines() if ln.startswith("# ")), None)
        if head:
            titles[f"../{md.stem}"] = head[2:].strip()
    return titles


def doc_references(source: str, titles: dict[str, str]) -> str:
    """``source`` with every ``{doc}`target``` written ``{doc}`Title <target>```: Sphinx prints
    the same title, jupyterlab-myst would print the bare target."""
    def sub(m: re.Match) -> str:
        title = titles.get(m.group("target").strip())
        return m.group(0) if title is None else f"{{doc}}`{title} <{m.group('target').strip()}>`"
    return DOCREF_RE.sub(sub, source)


def equation_tags_of(nb: nbformat.NotebookNode) -> dict[str, str]:
    """label -> ``\\tag`` of every labelled display with one ``\\tag`` in a notebook."""
    tags: dict[str, str] = {}
    for c in nb.cells:
        if c.cell_type != "markdown":
            continue
        for m in DISPLAY_RE.finditer(c.source):
            found = find_tags(m.group("body"))
            if m.group("label") and len(found) == 1 and not found[0][0]:
                tags[m.group("label")] = found[0][1]
    return tags


def equation_tags(paths: list[Path] | None = None) -> dict[str, str]:
    """label -> ``\\tag`` of every labelled, tagged display of the chapters."""
    tags: dict[str, str] = {}
    for path in paths or sorted((ROOT / "notebooks").glob("0*.ipynb")):
        tags.update(equation_tags_of(nbformat.read(path, as_version=nbformat.NO_CONVERT)))
    return tags


def eq_references(source: str, tags: dict[str, str]) -> str:
    """``source`` with every ``{eq}`` reference to a tagged display written ``(TAG) <label>``."""
    def sub(m: re.Match) -> str:
        tag = tags.get(m.group("label"))
        return m.group(0) if tag is None else f"{{eq}}`({tag}) <{m.group('label')}>`"
    return EQREF_RE.sub(sub, source)


def cited_keys(nb: nbformat.NotebookNode) -> list[str]:
    """The bibliography keys the notebook's Markdown cites, in order of first citation."""
    keys: list[str] = []
    for c in nb.cells:
        if c.cell_type == "markdown" and not is_lab_cell(c):
            for m in CITE_RE.finditer(c.source):
                for k in m.group("keys").split(","):
                    k = re.sub(r"\{[^{}]*\}", "", k).strip()  # {pre}key{post}
                    if k and k not in keys:
                        keys.append(k)
    return keys


def author_year(key: str, bib: Path = BIB) -> tuple[str, str]:
    """The book's author-year text of a key (``"Bendrikov and Fonseca Araujo, 1971"``, as
    sphinxcontrib-bibtex's ``author_year`` style prints it) and the entry's title."""
    entry = _bib(bib)[key]
    names = [" ".join(p.prelast_names + p.last_names) for p in entry.persons.get("author", [])]
    who = (names[0] if len(names) == 1 else " and ".join(names) if len(names) == 2
           else f"{names[0]} et al.")
    title = re.sub(r"[{}]", "", entry.fields.get("title", "")).replace("--", "–")
    # a Russian title is stored "Transliteration [Кириллица; English]": the English reads best
    m = re.fullmatch(r".*\[[^;\]]*;\s*([^\]]+)\]", title)
    title = m.group(1).strip() if m else title
    return f"{who}, {entry.fields.get('year', 'n.d.')}", title


_BIBS: dict[Path, dict] = {}


def _bib(bib: Path) -> dict:
    if bib not in _BIBS:
        from pybtex.database import parse_file

        _BIBS[bib] = dict(parse_file(str(bib)).entries)
    return _BIBS[bib]


def lab_cell_source(keys: list[str], chapter: int, bib: Path = BIB) -> str:
    """The JupyterLab-only first cell: the frontmatter and a note on what differs."""
    text = (frontmatter(chapter) + "*Reading in JupyterLab* (this cell is not in the book): the "
            "equation, exercise and section numbers are the book's (equations: a paper's own "
            f"numbers, and lettered ones such as ({chapter}.A) for the book's own).")
    if keys:
        text += (" A citation shows its key, flagged *Citation Not Found*: jupyterlab-myst "
                 "cannot read the book's bibliography (`book/references.bib`). This chapter "
                 "cites:\n")
        for k in keys:
            who, title = author_year(k, bib)
            text += f"\n- `{k}`: ({who}) *{title}*"
    return text


def is_lab_cell(cell: nbformat.NotebookNode) -> bool:
    return cell.get("id") == LAB_CELL_ID or (
        cell.cell_type == "markdown" and cell.source.startswith(FRONTMATTER_START)
        and LAB_CELL_TAG in cell.metadata.get("tags", []))


def fix_cell(cell: nbformat.NotebookNode, tags: dict[str, str] | None = None,
             titles: dict[str, str] | None = None, in_solution: bool = False) -> bool:
    """Fix one cell in place; True if it changed.

    Folds (``hide-*`` tags; ``in_solution``: a code cell of a gated solution, folded with its
    output, as the book collapses the solution), ``{eq}`` texts from ``tags``, ``{doc}``
    titles from ``titles``."""
    changed = False
    meta_tags = set(cell.metadata.get("tags", []))
    want = {}
    if meta_tags & HIDE_INPUT or in_solution:
        want["source_hidden"] = True
    if cell.cell_type == "code" and (meta_tags & HIDE_OUTPUT or in_solution):
        want["outputs_hidden"] = True
    if want:
        jup = cell.metadata.setdefault("jupyter", {})
        for k, v in want.items():
            if jup.get(k) is not v:
                jup[k] = v
                changed = True
        # JupyterLab mirrors outputs_hidden in the legacy ``collapsed`` (and would write it on
        # opening, marking the notebook modified)
        if want.get("outputs_hidden") and cell.metadata.get("collapsed") is not True:
            cell.metadata["collapsed"] = True
            changed = True
    if cell.cell_type == "markdown" and (tags or titles):
        new = doc_references(eq_references(cell.source, tags or {}), titles or {})
        if new != cell.source:
            cell.source = new
            changed = True
    return changed


def fix_lab_cell(nb: nbformat.NotebookNode, chapter: int, bib: Path = BIB) -> bool:
    """Make the notebook's first cell the JupyterLab-only cell, up to date; True if changed."""
    source = lab_cell_source(cited_keys(nb), chapter, bib)
    old = [i for i, c in enumerate(nb.cells) if is_lab_cell(c)]
    if old == [0] and nb.cells[0].source == source:
        return False
    for i in reversed(old):
        del nb.cells[i]
    cell = nbformat.v4.new_markdown_cell(source, metadata={"tags": [LAB_CELL_TAG]})
    if (nb.nbformat, nb.nbformat_minor) >= (4, 5):
        cell["id"] = LAB_CELL_ID
    else:
        cell.pop("id", None)
    nb.cells.insert(0, cell)
    return True


def solution_cells(nb: nbformat.NotebookNode) -> set[int]:
    """Indices of the code cells inside gated solutions (between a ``{solution-start}`` and its
    ``{solution-end}``). Only code is folded: JupyterLab shows a folded Markdown cell as the
    first line of its source, raw MyST, so a solution's text stays rendered."""
    inside, found = False, set()
    for i, c in enumerate(nb.cells):
        if c.cell_type == "code":
            if inside:
                found.add(i)
            continue
        starts = [m.start() for m in SOLUTION_START_RE.finditer(c.source)]
        ends = [m.start() for m in SOLUTION_END_RE.finditer(c.source)]
        if inside and ends:
            inside = False
        if starts and (not ends or starts[-1] > ends[-1]):
            inside = True
    return found


def fix_nb(nb: nbformat.NotebookNode, tags: dict[str, str], chapter: int,
           titles: dict[str, str] | None = None, bib: Path = BIB) -> int:
    """Fix chapter ``chapter``'s notebook in memory; returns the number of cells changed."""
    solution = solution_cells(nb)
    n = sum(fix_cell(c, tags, titles, i in solution) for i, c in enumerate(nb.cells)
            if not is_lab_cell(c))
    return n + fix_lab_cell(nb, chapter, bib)


def fix_notebook(path: Path, *, write: bool = True, tags: dict[str, str] | None = None,
                 titles: dict[str, str] | None = None) -> int:
    """Fix a notebook; returns the number of cells changed (written only if > 0)."""
    nb = nbformat.read(path, as_version=nbformat.NO_CONVERT)
    n = fix_nb(nb, equation_tags() if tags is None else tags, chapter_number(path),
               doc_titles() if titles is None else titles)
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
    tags, titles = equation_tags(), doc_titles()
    for p in paths:
        n = fix_notebook(p, write=not args.check, tags=tags, titles=titles)
        todo += n
        print(f"{p.name}: {n} cell(s) {'to fix' if args.check else 'fixed'}")
    return 1 if args.check and todo else 0


if __name__ == "__main__":
    sys.exit(main())
