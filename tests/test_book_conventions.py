"""Static checks of the course conventions (DEVELOPING.md, "Chapter skeleton"), on notebook sources.

Nothing is executed: the notebooks' markdown and code sources are read with nbformat. For every
chapter listed in ``COURSE_STANDARD`` (notebook stems; a chapter is added by the issue that
brings it to the standard) :func:`chapter_problems` must find nothing:

* every labelled display carries a ``\\tag{}``, and every tagged display a label;
* labels and tags are unique within the chapter; a label matches its tag
  (``ch1-eq-16`` <-> ``16``, ``ch3-eq-5-14`` <-> ``5.14``, ``ch1-eq-A`` <-> ``1.A``; the rule is
  ``label_for_tag`` of book/_ext/rootstab_eqnum.py, the extension that numbers them);
* every ``{eq}`` reference targets a label that exists somewhere in the book;
* learning objectives and prerequisites near the top, a "the method in N steps" admonition and a
  summary section;
* at least 6 exercises (``chN-ex-K`` labels), each with a collapsed (``:class: dropdown``)
  solution, at least one of them computational (a gated solution with code), and every gated
  solution with code asserts its answer.

The checker itself is tested on small synthetic notebooks: one that follows every rule, and one
bad variant per rule, each of which must be caught with a message naming what is missing.
"""

from __future__ import annotations

import ast
import functools
import re
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import nbformat
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))

from rootstab_eqnum import LABEL_RE, find_tags, label_for_tag  # noqa: E402

# Chapters (notebook stems in notebooks/) held to the course standard. Chapter 1 is added when
# its rewrite (issue 11) is merged, chapters 2-4 by their own issues.
COURSE_STANDARD: list[str] = ["01_root_trajectories", "02_manipulator", "03_balancing_robot",
                              "04_three_mass"]

MIN_EXERCISES = 6
TOP_CELLS = 5  # "near the top": learning objectives and prerequisites within the first cells

DISPLAY_RE = re.compile(r"\$\$(?P<body>.+?)\$\$(?:[ \t]*\((?P<label>[^)\s]+)\))?", re.S)
EQREF_RE = re.compile(r"\{eq\}`(?:[^`<]*<)?(?P<label>[^`<>]+?)>?`")
DIRECTIVE_RE = re.compile(
    r"^(?P<fence>:{3,}|`{3,})\{(?P<name>exercise|exercise-start|exercise-end|solution|"
    r"solution-start|solution-end)\}[ \t]*(?P<arg>[^\n]*)$", re.M)
OPTION_RE = re.compile(r"^:(?P<key>[\w-]+):[ \t]*(?P<value>[^\n]*)$")
TITLE = r"^(?:#{1,4}[ \t]+|[:`]{3,}\{admonition\}[ \t]+)[^\n]*"
OBJECTIVES_RE = re.compile(TITLE + r"\blearning objectives\b", re.I | re.M)
PREREQ_RE = re.compile(TITLE + r"\bprerequisites\b", re.I | re.M)
METHOD_RE = re.compile(r"^[:`]{3,}\{admonition\}[ \t]+[^\n]*\bmethod in \w+ steps\b",
                       re.I | re.M)
SUMMARY_RE = re.compile(r"^#{2,3}[ \t]+Summary\b", re.M)


@dataclass
class Directive:
    name: str
    arg: str
    options: dict[str, str]
    cell: int


def _directives(cells: list) -> list[Directive]:
    found = []
    for i, cell in enumerate(cells):
        if cell.cell_type != "markdown":
            continue
        for m in DIRECTIVE_RE.finditer(cell.source):
            options = {}
            for line in cell.source[m.end():].lstrip("\n").splitlines():
                om = OPTION_RE.match(line.strip())
                if not om:
                    break
                options[om.group("key")] = om.group("value").strip()
            found.append(Directive(m.group("name"), m.group("arg").strip(), options, i))
    return found


def book_cells(nb: nbformat.NotebookNode) -> list:
    """The cells the book shows: all but those tagged ``remove-cell`` (myst-nb drops them; the
    chapters' first cell is such a JupyterLab-only cell, written by tools/fix_myst_for_lab.py)."""
    return [c for c in nb.cells if "remove-cell" not in c.metadata.get("tags", [])]


def displays(markdown: str) -> list[tuple[str | None, str]]:
    """The ``(label or None, LaTeX)`` of every ``$$ … $$`` display of a markdown text."""
    return [(m.group("label"), m.group("body")) for m in DISPLAY_RE.finditer(markdown)]


def book_labels() -> set[str]:
    """Every equation label of the book: the notebooks' and the markdown pages' displays."""
    labels = set()
    for nb_path in (ROOT / "notebooks").glob("*.ipynb"):
        nb = nbformat.read(nb_path, as_version=4)
        for cell in nb.cells:
            if cell.cell_type == "markdown":
                labels |= {lab for lab, _ in displays(cell.source) if lab}
    for md in (ROOT / "book").glob("*.md"):
        labels |= {lab for lab, _ in displays(md.read_text()) if lab}
    return labels


def _asserts(code: str) -> bool:
    """Whether a code cell asserts: an ``assert`` statement or a call of ``assert…`` /
    ``….assert_…`` (``assert_printed``, ``np.testing.assert_allclose``)."""
    try:
        tree = ast.parse(code)
    except SyntaxError:  # IPython magics: fall back to the words
        return re.search(r"\bassert", code) is not None
    for node in ast.walk(tree):
        if isinstance(node, ast.Assert):
            return True
        if isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name.startswith("assert"):
                return True
    return False


def equation_problems(nb: nbformat.NotebookNode, chapter: int,
                      other_labels: set[str] = frozenset()) -> list[str]:
    """What chapter ``chapter``'s notebook ``nb`` gets wrong in its equation numbers.

    ``other_labels``: equation labels defined elsewhere in the book (targets of ``{eq}``).
    Returns one message per problem, empty if every rule holds.
    """
    problems: list[str] = []
    text = "\n\n".join(c.source for c in nb.cells if c.cell_type == "markdown")

    # --- equation numbers
    labels: list[str] = []
    tags: list[str] = []
    for label, body in displays(text):
        found = find_tags(body)
        short = " ".join(body.split())[:60]
        if label is None:
            if found:
                problems.append(f"display '{short}' has a \\tag but no label: write "
                                f"'$$ … \\tag{{X}} $$ (chN-eq-X)'")
            continue
        labels.append(label)
        if not found:
            problems.append(f"labelled display {label!r} has no \\tag{{}} (the paper's number, "
                            f"or the book's own {chapter}.A, {chapter}.B, …)")
            continue
        if len(found) > 1 or found[0][0]:
            problems.append(f"display {label!r}: exactly one \\tag{{X}} (not \\tag*, not several)")
            continue
        tag = found[0][1]
        tags.append(tag)
        m = LABEL_RE.fullmatch(label)
        expected = label_for_tag(chapter, tag)
        if not m or int(m.group(1)) != chapter or label != expected:
            problems.append(f"display {label!r}: label does not match \\tag{{{tag}}} "
                            f"(expected {expected!r})")
    for label, n in Counter(labels).items():
        if n > 1:
            problems.append(f"label {label!r} is used by {n} displays")
    for tag, n in Counter(tags).items():
        if n > 1:
            problems.append(f"\\tag{{{tag}}} is used by {n} displays")
    known = set(labels) | set(other_labels)
    for m in EQREF_RE.finditer(text):
        if m.group("label") not in known:
            problems.append(f"{{eq}} reference to {m.group('label')!r}: no display has this label")
    return problems


def chapter_problems(nb: nbformat.NotebookNode, chapter: int,
                     other_labels: set[str] = frozenset()) -> list[str]:
    """Everything chapter ``chapter``'s notebook ``nb`` lacks of the course standard.

    The equation numbers (:func:`equation_problems`) and the skeleton. Returns one message per
    problem, empty if the chapter follows every rule.
    """
    problems = equation_problems(nb, chapter, other_labels)
    cells = book_cells(nb)
    text = "\n\n".join(c.source for c in cells if c.cell_type == "markdown")

    # --- skeleton
    top = "\n\n".join(c.source for c in cells[:TOP_CELLS] if c.cell_type == "markdown")
    if not OBJECTIVES_RE.search(top):
        problems.append(f"no 'Learning objectives' (heading or admonition title) in the first "
                        f"{TOP_CELLS} cells")
    if not PREREQ_RE.search(top):
        problems.append(f"no 'Prerequisites' (heading or admonition title) in the first "
                        f"{TOP_CELLS} cells")
    if not METHOD_RE.search(text):
        problems.append("no ':::{admonition} The method in N steps' admonition")
    if not SUMMARY_RE.search(text):
        problems.append("no '## Summary' section")

    # --- exercises and solutions
    directives = _directives(cells)
    exercises = [d.options.get("label", "") for d in directives
                 if d.name in ("exercise", "exercise-start")]
    for label in exercises:
        if not re.fullmatch(rf"ch{chapter}-ex-\d+", label):
            problems.append(f"exercise label {label or '(none)'!r}: expected 'ch{chapter}-ex-K'")
    if len(exercises) < MIN_EXERCISES:
        problems.append(f"{len(exercises)} exercises, at least {MIN_EXERCISES} wanted")
    solutions = [d for d in directives if d.name in ("solution", "solution-start")]
    solved = {d.arg for d in solutions}
    for label in exercises:
        if label and label not in solved:
            problems.append(f"exercise {label!r} has no solution")
    for d in solutions:
        if d.arg not in exercises:
            problems.append(f"solution of {d.arg or '(none)'!r}: no such exercise")
        if "dropdown" not in d.options.get("class", "").split():
            problems.append(f"solution of {d.arg!r} is not collapsed (add ':class: dropdown')")
    computational = 0
    for d in solutions:
        if d.name != "solution-start":
            continue
        end = next((e.cell for e in directives if e.name == "solution-end" and e.cell > d.cell),
                   None)
        if end is None:
            problems.append(f"gated solution of {d.arg!r} has no {{solution-end}}")
            continue
        code = [c.source for c in cells[d.cell + 1:end] if c.cell_type == "code"]
        if code:
            computational += 1
            if not any(_asserts(src) for src in code):
                problems.append(f"gated solution of {d.arg!r}: its code asserts nothing "
                                f"(assert the answer, so the tests check it)")
    if exercises and not computational:
        problems.append("no computational exercise (a gated solution with a code cell)")
    return problems


# ----------------------------------------------------------------------------- the chapters
@pytest.mark.parametrize("stem", COURSE_STANDARD)
def test_chapter_follows_the_course_standard(stem: str) -> None:
    nb = nbformat.read(ROOT / "notebooks" / f"{stem}.ipynb", as_version=4)
    chapter = int(stem.split("_", 1)[0])
    problems = chapter_problems(nb, chapter, book_labels())
    assert not problems, f"{stem}:\n  " + "\n  ".join(problems)


def _tagged_chapters() -> list[str]:
    config = yaml.safe_load((ROOT / "book" / "_config.yml").read_text())
    return list(config["sphinx"]["config"]["rootstab_tagged_chapters"])


@pytest.mark.parametrize("docname", _tagged_chapters())
def test_tagged_chapter_equation_numbers(docname: str) -> None:
    """The chapters whose equations carry the papers' numbers (``rootstab_tagged_chapters``,
    enforced in the build by book/_ext/rootstab_eqnum.py) keep them right: checked here too,
    without a build."""
    path = ROOT / "book" / f"{docname}.ipynb"
    nb = nbformat.read(path, as_version=4)
    chapter = int(Path(docname).name.split("_", 1)[0])
    problems = equation_problems(nb, chapter, book_labels())
    assert not problems, f"{docname}:\n  " + "\n  ".join(problems)


def test_course_standard_chapters_are_tagged_chapters() -> None:
    for stem in COURSE_STANDARD:
        assert f"notebooks/{stem}" in _tagged_chapters(), (
            f"{stem}: add 'notebooks/{stem}' to rootstab_tagged_chapters in book/_config.yml")


def test_course_standard_names_existing_chapters() -> None:
    for stem in COURSE_STANDARD:
        assert (ROOT / "notebooks" / f"{stem}.ipynb").is_file(), stem


def test_book_labels_finds_the_notation_page() -> None:
    assert {"notation-phi-psi", "notation-family"} <= book_labels()


# ----------------------------------------------------------------------------- the checker
def _exercise(k: int, code: str | None = None, cls: str = "dropdown") -> list:
    md, cc = nbformat.v4.new_markdown_cell, nbformat.v4.new_code_cell
    ex = md(f":::{{exercise}}\n:label: ch7-ex-{k}\n\nShow that (16) holds for k = {k}.\n:::")
    if code is None:
        return [ex, md(f":::{{solution}} ch7-ex-{k}\n:class: {cls}\n\nBy {{eq}}`ch7-eq-16`.\n:::")]
    return [ex, md(f":::{{solution-start}} ch7-ex-{k}\n:class: {cls}\n:::"), cc(code),
            md(":::{solution-end}\n:::")]


def good_chapter() -> nbformat.NotebookNode:
    """A chapter 7 that follows every rule."""
    md, cc = nbformat.v4.new_markdown_cell, nbformat.v4.new_code_cell
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        md("# Chapter seven\n\n:::{admonition} Learning objectives\n:class: tip\n- one\n:::\n\n"
           ":::{admonition} Prerequisites\n:class: note\nChapter 1.\n:::"),
        cc("import numpy as np"),
        md("## The method\n\n:::{admonition} The method in 3 steps\n1. a\n2. b\n3. c\n:::\n\n"
           "The paper's (16):\n\n$$\nT(x) = x^2 - 1 \\tag{16}\n$$ (ch7-eq-16)\n\n"
           "and the book's own\n\n$$\nS = T + 1 \\tag{7.A}\n$$ (ch7-eq-A)\n\n"
           "and the paper's (5.14)\n\n$$\nU = 0 \\tag{5.14}\n$$ (ch7-eq-5-14)\n\n"
           "By {eq}`ch7-eq-16`, {eq}`ch7-eq-A`, {eq}`see <ch7-eq-5-14>` and "
           "{eq}`notation-family`. Inline $$x$$ is no display."),
        md("## Summary\n\nDone."),
        md("## Exercises"),
    ]
    for k in range(1, 5):
        nb.cells += _exercise(k)
    nb.cells += _exercise(5, code="x = 2 + 2\nassert x == 4")
    nb.cells += _exercise(6, code="import numpy as np\nnp.testing.assert_allclose(1.0, 1.0)")
    return nb


OTHER = {"notation-family"}


def _replace(nb: nbformat.NotebookNode, old: str, new: str) -> nbformat.NotebookNode:
    """``nb`` with the first occurrence of ``old`` (in any cell) replaced by ``new``."""
    for cell in nb.cells:
        if old in cell.source:
            cell.source = cell.source.replace(old, new, 1)
            return nb
    raise AssertionError(f"synthetic notebook lacks {old!r}")


def test_checker_accepts_a_good_chapter() -> None:
    assert chapter_problems(good_chapter(), 7, OTHER) == []


BAD_VARIANTS = {
    # name: (old text, new text, words the message must contain)
    "untagged labelled display": ("U = 0 \\tag{5.14}", "U = 0",
                                  "labelled display 'ch7-eq-5-14' has no \\tag{}"),
    "tag without label": ("$$ (ch7-eq-A)", "$$", "has a \\tag but no label"),
    "two tags": ("\\tag{7.A}", "\\tag{7.A} \\tag{7.B}", "exactly one \\tag{X}"),
    "label does not match tag": ("(ch7-eq-5-14)", "(ch7-eq-5-15)",
                                 "label does not match \\tag{5.14} (expected 'ch7-eq-5-14')"),
    "own equation label": ("(ch7-eq-A)", "(ch7-eq-7-A)",
                           "label does not match \\tag{7.A} (expected 'ch7-eq-A')"),
    "other chapter's label": ("(ch7-eq-16)", "(ch1-eq-16)", "expected 'ch7-eq-16'"),
    "duplicate tag": ("\\tag{5.14}", "\\tag{16}", "\\tag{16} is used by 2 displays"),
    "duplicate label": ("U = 0 \\tag{5.14}\n$$ (ch7-eq-5-14)", "U = 0 \\tag{16}\n$$ (ch7-eq-16)",
                        "label 'ch7-eq-16' is used by 2 displays"),
    "dangling reference": ("{eq}`ch7-eq-A`", "{eq}`ch7-eq-B`",
                           "{eq} reference to 'ch7-eq-B': no display has this label"),
    "dangling reference with text": ("<ch7-eq-5-14>", "<ch7-eq-5-13>",
                                     "{eq} reference to 'ch7-eq-5-13'"),
    "no learning objectives": ("Learning objectives", "Goals", "no 'Learning objectives'"),
    "no prerequisites": ("Prerequisites", "Background", "no 'Prerequisites'"),
    "no method admonition": ("The method in 3 steps", "The method", "The method in N steps"),
    "no summary": ("## Summary", "## Conclusion", "no '## Summary' section"),
    "exercise without solution": (":::{solution} ch7-ex-2\n", ":::{solution} ch7-ex-1\n",
                                  "exercise 'ch7-ex-2' has no solution"),
    "solution of no exercise": (":::{solution} ch7-ex-3\n", ":::{solution} ch7-ex-9\n",
                                "solution of 'ch7-ex-9': no such exercise"),
    "solution not collapsed": (":::{solution} ch7-ex-4\n:class: dropdown",
                               ":::{solution} ch7-ex-4", "'ch7-ex-4' is not collapsed"),
    "gated solution not collapsed": (":::{solution-start} ch7-ex-5\n:class: dropdown",
                                     ":::{solution-start} ch7-ex-5\n:class: note",
                                     "'ch7-ex-5' is not collapsed"),
    "exercise label": (":label: ch7-ex-3\n", ":label: ex-3\n",
                       "exercise label 'ex-3': expected 'ch7-ex-K'"),
    "solution code asserts nothing": ("x = 2 + 2\nassert x == 4", "x = 2 + 2\nprint(x)",
                                      "gated solution of 'ch7-ex-5': its code asserts nothing"),
    "assert only in a comment": ("np.testing.assert_allclose(1.0, 1.0)",
                                 "print(1.0)  # assert_allclose",
                                 "gated solution of 'ch7-ex-6': its code asserts nothing"),
}


@pytest.mark.parametrize("name", sorted(BAD_VARIANTS))
def test_checker_catches(name: str) -> None:
    old, new, words = BAD_VARIANTS[name]
    problems = chapter_problems(_replace(good_chapter(), old, new), 7, OTHER)
    assert any(words in p for p in problems), problems


def test_checker_counts_exercises_and_wants_a_computational_one() -> None:
    nb = good_chapter()
    nb.cells = nb.cells[:-8]  # drop exercises 5 and 6 (each four cells)
    problems = chapter_problems(nb, 7, OTHER)
    assert "4 exercises, at least 6 wanted" in problems, problems
    assert "no computational exercise (a gated solution with a code cell)" in problems


def test_checker_wants_a_solution_end() -> None:
    nb = good_chapter()
    del nb.cells[-1]  # the last {solution-end}
    assert "gated solution of 'ch7-ex-6' has no {solution-end}" in chapter_problems(nb, 7, OTHER)


def test_checker_reads_objectives_only_near_the_top() -> None:
    nb = good_chapter()
    top = nb.cells[0]
    nb.cells = [nb.cells[0].copy()] + nb.cells[1:]
    nb.cells[0].source = "# Chapter seven"
    for _ in range(TOP_CELLS):
        nb.cells.insert(1, nbformat.v4.new_markdown_cell("Some text."))
    nb.cells.append(top)  # objectives and prerequisites at the end: too late
    problems = chapter_problems(nb, 7, OTHER)
    assert any("no 'Learning objectives'" in p for p in problems), problems
    assert any("no 'Prerequisites'" in p for p in problems), problems


# ------------------------------------------------------------------ JupyterLab reads like the book
@functools.cache
def _lab_fixer():
    import importlib.util

    spec = importlib.util.spec_from_file_location("fix_myst_for_lab", ROOT / "tools/fix_myst_for_lab.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("path", sorted((ROOT / "notebooks").glob("0*.ipynb")), ids=lambda p: p.stem)
def test_notebook_reads_in_jupyterlab_as_in_the_book(path: Path) -> None:
    """tools/fix_myst_for_lab.py has nothing left to do: every hide-input / hide-output tag is
    mirrored in jupyter.source_hidden / outputs_hidden; the first cell is the JupyterLab-only
    cell (frontmatter ``numbering: equation: false``, the chapter's citations); every ``{eq}``
    reference to a tagged display reads ``(TAG) <label>``.

    (Run ``.venv/bin/python tools/fix_myst_for_lab.py`` to fix.) The full JupyterLab check is
    tests/test_jupyterlab.py; this one costs milliseconds.
    """
    fixer = _lab_fixer()
    tags, titles = _lab_book()
    assert fixer.fix_notebook(path, write=False, tags=tags, titles=titles) == 0
    nb = nbformat.read(path, as_version=4)
    first = nb.cells[0]
    assert first.id == fixer.LAB_CELL_ID and first.metadata["tags"] == ["remove-cell"]
    numbering = _frontmatter(first.source)["numbering"]
    n = fixer.chapter_number(path)
    assert numbering["equation"] is False and numbering["exercise"] == {"enumerator": f"{n}.%s"}


@pytest.mark.parametrize("path", sorted((ROOT / "notebooks").glob("0*.ipynb")), ids=lambda p: p.stem)
def test_no_equation_reference_in_parentheses(path: Path) -> None:
    """``{eq}`` already prints the parentheses, in the book "(7)" and in JupyterLab its title
    "(7)": a source written ``({eq}`…`)`` showed "((7))" (26 such references before)."""
    import re

    nb = nbformat.read(path, as_version=4)
    bad = [m.group(0) for c in nb.cells if c.cell_type == "markdown"
           for m in re.finditer(r"\(\{eq\}`[^`]*`\)", c.source)]
    assert not bad, f"write {{eq}}`…` without parentheses: {bad}"


def _frontmatter(source: str) -> dict:
    """The YAML between the ``---`` lines that open a Markdown cell (as jupyterlab-myst reads it)."""
    assert source.startswith("---\n"), source[:40]
    return yaml.safe_load(source[4:source.index("\n---\n", 4)])


@functools.cache
def _lab_book() -> tuple[dict, dict]:
    """The chapters' equation tags and the documents' titles (read once)."""
    return _lab_fixer().equation_tags(), _lab_fixer().doc_titles()


def test_lab_fixer_fixes_a_tagged_cell() -> None:
    fixer = _lab_fixer()
    cell = nbformat.v4.new_code_cell("1", metadata={"tags": ["hide-input", "hide-output"]})
    assert fixer.fix_cell(cell) is True
    assert cell.metadata["jupyter"] == {"source_hidden": True, "outputs_hidden": True}
    assert cell.metadata["collapsed"] is True  # as JupyterLab would write it on opening
    assert fixer.fix_cell(cell) is False  # idempotent
    md = nbformat.v4.new_markdown_cell("x", metadata={"tags": ["hide-output"]})
    assert fixer.fix_cell(md) is False  # a Markdown cell has no output to hide


def test_lab_fixer_writes_the_tag_into_eq_references() -> None:
    fixer = _lab_fixer()
    nb = good_chapter()
    tags = fixer.equation_tags_of(nb)
    assert tags == {"ch7-eq-16": "16", "ch7-eq-A": "7.A", "ch7-eq-5-14": "5.14"}
    assert fixer.fix_nb(nb, tags, 7) > 0
    text = "\n".join(c.source for c in nb.cells)
    assert ("By {eq}`(16) <ch7-eq-16>`, {eq}`(7.A) <ch7-eq-A>`, {eq}`(5.14) <ch7-eq-5-14>` and "
            "{eq}`notation-family`.") in text  # a stale text ('see') is replaced; untagged: kept
    assert fixer.fix_nb(nb, tags, 7) == 0  # idempotent
    assert chapter_problems(nb, 7, OTHER) == []  # still a good chapter


def test_lab_fixer_puts_the_lab_cell_first_once() -> None:
    fixer = _lab_fixer()
    nb = good_chapter()
    nb.cells[0].source += "\n\nAs {cite:p}`bendrikov_1971,{see}cannon_1967{p. 2}` show."
    assert fixer.fix_nb(nb, {}, 7) == 3  # the lab cell, and the two gated solutions' code folded
    first = nb.cells[0]
    assert first.id == "jupyterlab-frontmatter" and first.metadata.tags == ["remove-cell"]
    assert _frontmatter(first.source) == {"numbering": {
        "equation": False, "exercise": {"enumerator": "7.%s"},
        **{f"heading_{k}": {"enabled": True, "enumerator": "7.%s."} for k in (1, 2, 3)}}}
    assert "- `bendrikov_1971`: (Bendrikov and Fonseca Araujo, 1971) *Investigation" in first.source
    assert "- `cannon_1967`: (Cannon, 1967) *Dynamics of Physical Systems*" in first.source
    assert fixer.fix_nb(nb, {}, 7) == 0
    assert sum(fixer.is_lab_cell(c) for c in nb.cells) == 1
    nb.cells.append(nb.cells.pop(0))  # moved away: put back first, not duplicated
    assert fixer.fix_nb(nb, {}, 7) == 1 and fixer.is_lab_cell(nb.cells[0])
    assert sum(fixer.is_lab_cell(c) for c in nb.cells) == 1
    assert book_cells(nb)[0].source.startswith("# Chapter seven")


def test_lab_fixer_folds_gated_solutions_and_titles_doc_links() -> None:
    fixer = _lab_fixer()
    nb = good_chapter()
    md = nbformat.v4.new_markdown_cell
    # exercise 5's gated solution, with text after its code, in the cell of the end marker
    start = next(i for i, c in enumerate(nb.cells) if "{solution-start} ch7-ex-5" in c.source)
    nb.cells[start + 2].source = "So it is 4.\n\n" + nb.cells[start + 2].source
    nb.cells.insert(0, md("See {doc}`../notation` and {doc}`the notation <../notation>`."))
    # (cells shifted by one) the code of exercises 5 and 6
    assert fixer.solution_cells(nb) == {start + 2, start + 6}
    fixer.fix_nb(nb, {}, 7, {"../notation": "Notation and conventions"})
    nb.cells = nb.cells[1:]  # (the lab cell is now first)
    for i in (start + 2, start + 6):
        assert nb.cells[i].metadata.jupyter == {"source_hidden": True, "outputs_hidden": True}
        assert nb.cells[i].metadata.collapsed is True
    assert "jupyter" not in nb.cells[start + 3].metadata  # Markdown stays rendered
    assert nb.cells[0].source == ("See {doc}`Notation and conventions <../notation>` and "
                                  "{doc}`the notation <../notation>`.")
