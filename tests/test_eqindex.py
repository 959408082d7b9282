"""The equation index generator (``book/_ext/rootstab_eqindex.py``, issue 11 item 6).

On the real tree: known rows are found (Bendrikov 1971's (16) → its display ``ch1-eq-16`` → the
T(x) method of :class:`~rootstab_lib.rootlocus.RootLocus` → a test), and every library name the
index lists exists.  On a synthetic tree: each citation form, ranges, the tag-or-label rule,
the book's own displays, private names and generic modules, tests, and the documentation check.
"""

from __future__ import annotations

import importlib
import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import rootstab_eqindex as eqi  # noqa: E402


@pytest.fixture(scope="module")
def index() -> eqi.Index:
    return eqi.collect(ROOT)


def _row(index: eqi.Index, paper: str, number: str) -> dict:
    rows = {r["number"]: r for r in index.rows(paper)}
    assert number in rows, f"{paper} ({number}) not in the index"
    return rows[number]


def test_real_tree_bendrikov_16_display_T_function_and_tests(index: eqi.Index) -> None:
    row = _row(index, "bendrikov1971", "16")
    assert "ch1-eq-16" in {d.label for d in row["displays"]}
    assert "rootstab_lib.rootlocus.family.RootLocus.critical_frequency_polynomial" in row[
        "objects"]
    assert any(t.startswith("tests/") and "::test" in t for t in row["tests"])


def test_real_tree_known_rows_of_the_other_papers(index: eqi.Index) -> None:
    row = _row(index, "borovoy1990", "3.2")  # the crossing equation
    assert "ch2-eq-3-2" in {d.label for d in row["displays"]}
    assert any(o.startswith("rootstab_lib.models.manipulator") for o in row["objects"])
    row = _row(index, "golubev2003", "3.1")  # eq. (3.1) of Golubev 2003, cited by placement
    assert any(o.startswith("rootstab_lib.placement") for o in row["objects"])
    row = _row(index, "koryukin2014", "6")  # the links (6), cited by abscissa
    assert "ch4-eq-6" in {d.label for d in row["displays"]}
    assert any(o.startswith("rootstab_lib.abscissa") for o in row["objects"])
    # (9) as printed is displayed under the paper's number; the library's printed and corrected
    # c_i (the misprint is proved by the checks registry) are both listed against it
    # (printed-vs-corrected label variants are tested on the synthetic tree below)
    row = _row(index, "bendrikov1971", "9")
    assert "ch1-eq-9" in {d.label for d in row["displays"]}
    assert {"rootstab_lib.checks.bendrikov1971.printed_ci",
            "rootstab_lib.models.bendrikov1971.corrected_ci"} <= set(row["objects"])


def test_real_tree_every_listed_name_exists_and_every_display_label_is_in_a_notebook(
        index: eqi.Index) -> None:
    for obj in {c.obj for c in index.citations}:
        parts = obj.split(".")
        for i in range(len(parts), 0, -1):
            try:
                value = importlib.import_module(".".join(parts[:i]))
            except ModuleNotFoundError:
                continue
            for attr in parts[i:]:
                value = getattr(value, attr)  # AttributeError = a wrong name in the index
            break
    texts = {p.stem: p.read_text() for p in (ROOT / "notebooks").glob("*.ipynb")}
    for d in index.displays:
        assert f"({d.label})" in texts[d.notebook.split("/")[1]], d
    # the papers' numbering: every indexed number is one of the paper's equations
    for c in index.citations:
        assert c.number in eqi.PAPERS[c.paper]["equations"], c


def test_real_tree_documentation_check_partitions_each_paper(index: eqi.Index) -> None:
    for paper, meta in eqi.PAPERS.items():
        gaps = index.gaps(paper)
        shown = {r["number"] for r in index.rows(paper)}
        both = shown - set(gaps["function_no_display"]) - set(gaps["display_no_function"])
        assert set(gaps["neither"]).isdisjoint(shown)
        assert both | set(gaps["function_no_display"]) | set(gaps["display_no_function"]) | set(
            gaps["neither"]) == set(meta["equations"])
    text = eqi.gaps_markdown(index)
    assert text.count("- **") == 4


# ---------------------------------------------------------------------------- synthetic tree
def _notebook(cells: list[str]) -> str:
    return json.dumps({"cells": [{"cell_type": "markdown", "metadata": {}, "source": c}
                                 for c in cells] + [
        {"cell_type": "code", "metadata": {}, "source": "x = '$$ y $$ (ch1-eq-2)'",
         "outputs": [], "execution_count": None}],
        "metadata": {}, "nbformat": 4, "nbformat_minor": 5})


@pytest.fixture()
def tree(tmp_path: Path) -> Path:
    (tmp_path / "notebooks").mkdir()
    (tmp_path / "notebooks" / "01_rt.ipynb").write_text(_notebook([
        "# Chapter\n\n## The critical frequencies\n\n"
        "$$\nT(x) = 0 \\tag{16}\n$$ (ch1-eq-16)\n\n"
        "$$\nc_i = \\dots\n$$ (ch1-eq-9-printed)\n",
        "## Own work\n\n$$\nz = 1 \\tag{1.A}\n$$ (ch1-eq-A)\n\n"
        "A paragraph goes on\n$$\nv = 0 \\tag{5}\n$$ (ch1-eq-5)\n\n"
        "$$\nw = 2\n$$ (ch1-eq-31)\n\n"
        "```{math}\n:label: ch1-eq-3\nq = 3\n```\n",
    ]))
    (tmp_path / "notebooks" / "02_m.ipynb").write_text(_notebook([
        "## Crossings\n\n$$\nA z^2 - B z + C = 0\n$$ (ch2-eq-3-2)\n",
    ]))
    lib = tmp_path / "rootstab_lib"
    (lib / "rootlocus").mkdir(parents=True)
    (lib / "models" / "manipulator").mkdir(parents=True)
    (lib / "__init__.py").write_text('"""Top."""\n')
    (lib / "rootlocus" / "__init__.py").write_text('"""Families (the paper\'s eq. (1))."""\n')
    (lib / "rootlocus" / "family.py").write_text(
        '"""Family."""\n\n\n'
        'def tee():\n    """T(x), normalised as in the paper\'s\n    eq. (16)."""\n\n\n'
        'def crossings():\n    """Crossings, eqs. (6)–(9) of Bendrikov\n    1971."""\n\n\n'
        'def _private():\n    """Eq. (12)."""\n\n\n'
        'class Locus:\n    """A class."""\n\n    def asym(self):\n'
        '        """Asymptotes (eqs. (3), (4))."""\n')
    (lib / "rootlocus" / "_hidden.py").write_text('"""Eq. (13)."""\n')
    (lib / "poly.py").write_text(
        '"""Polynomials."""\n\n\n'
        'def generic():\n    """The family F (eq. (1)); the crossing equation (3.2) of\n'
        '    Borovoy 1990."""\n')
    (lib / "models" / "__init__.py").write_text('"""Models."""\n')
    (lib / "models" / "manipulator" / "__init__.py").write_text(
        '"""Manipulator (Borovoy 1990)."""\n')
    (lib / "models" / "manipulator" / "params.py").write_text(
        '"""Params."""\n\n\n'
        'def J1():\n    """J1 of (1.4) and the conditions (1.3)–(1.6); not (3) or (0.5)."""\n')
    (tmp_path / "tests").mkdir()
    (tmp_path / "tests" / "test_a.py").write_text(
        "from rootstab_lib.rootlocus.family import tee, Locus\n\n\n"
        "def test_tee():\n    assert tee() is None\n\n\n"
        "def test_asym():\n    Locus().asym()\n\n\n"
        "def helper():\n    tee()\n")
    (tmp_path / "tests" / "test_b.py").write_text(
        "import numpy\n\n\ndef test_unrelated():\n    tee = 1\n    assert tee\n")
    return tmp_path


def test_synthetic_displays_tag_label_variant_and_own(tree: Path) -> None:
    unrendered: list[tuple[str, str]] = []
    displays, own = eqi.book_displays(tree, unrendered)
    got = {(d.paper, d.number, d.label, d.variant, d.section) for d in displays}
    assert got == {
        ("bendrikov1971", "16", "ch1-eq-16", "", "The critical frequencies"),
        ("bendrikov1971", "9", "ch1-eq-9-printed", "printed", "The critical frequencies"),
        ("bendrikov1971", "3", "ch1-eq-3", "", "Own work"),
        ("borovoy1990", "3.2", "ch2-eq-3-2", "", "Crossings"),
    }
    # the book's own displays ((1.A), and (31), which Bendrikov 1971 does not have); code
    # cells are not read
    assert own == [("ch1-eq-A", "notebooks/01_rt"), ("ch1-eq-31", "notebooks/01_rt")]
    # a $$ that continues a paragraph is inline math in MyST: not a display, reported
    assert unrendered == [("ch1-eq-5", "notebooks/01_rt")]


def test_synthetic_paper_number_rule() -> None:
    assert eqi.paper_number("ch1-eq-16", "16") == ("bendrikov1971", "16", "")
    assert eqi.paper_number("ch1-eq-x", "16") == ("bendrikov1971", "16", "")  # the tag wins
    assert eqi.paper_number("ch3-eq-5-14-corrected", None) == ("golubev2003", "5.14",
                                                               "corrected")
    assert eqi.paper_number("ch3-eq-5-14", "5.15") is None  # Golubev has no (5.15)
    assert eqi.paper_number("ch1-eq-A", "1.A") is None
    assert eqi.paper_number("ch9-eq-1", None) is None
    assert eqi.paper_number("fig-1", None) is None


def test_synthetic_citations(tree: Path) -> None:
    cites = eqi.library_citations(tree)
    got = {(c.paper, c.number, c.obj) for c in cites}
    assert got == {
        ("bendrikov1971", "1", "rootstab_lib.rootlocus"),
        ("bendrikov1971", "16", "rootstab_lib.rootlocus.family.tee"),
        *{("bendrikov1971", n, "rootstab_lib.rootlocus.family.crossings")
          for n in ("6", "7", "8", "9")},
        ("bendrikov1971", "3", "rootstab_lib.rootlocus.family.Locus.asym"),
        ("bendrikov1971", "4", "rootstab_lib.rootlocus.family.Locus.asym"),
        # a generic module: only the citation naming its paper
        ("borovoy1990", "3.2", "rootstab_lib.poly.generic"),
        # a one-paper module: bare dotted numbers and a dotted range; not (3), not (0.5)
        *{("borovoy1990", n, "rootstab_lib.models.manipulator.params.J1")
          for n in ("1.3", "1.4", "1.5", "1.6")},
    }
    kinds = {c.obj: c.kind for c in cites}
    assert kinds["rootstab_lib.rootlocus"] == "module"
    assert kinds["rootstab_lib.rootlocus.family.Locus.asym"] == "method"


def test_synthetic_rows_tests_and_gaps(tree: Path) -> None:
    idx = eqi.collect(tree)
    rows = {r["number"]: r for r in idx.rows("bendrikov1971")}
    assert rows["16"]["tests"] == ["tests/test_a.py::test_tee"]  # not helper, not test_b
    assert rows["3"]["tests"] == ["tests/test_a.py::test_asym"]
    assert [d.label for d in rows["16"]["displays"]] == ["ch1-eq-16"]
    assert rows["1"]["objects"] == ["rootstab_lib.rootlocus"]  # a module, as the fallback
    assert "12" not in rows and "13" not in rows  # private function, private module
    gaps = idx.gaps("bendrikov1971")
    assert gaps["function_no_display"] == ["1", "4", "6", "7", "8"]
    assert gaps["display_no_function"] == []
    assert gaps["neither"] == ["2", "5", "10", "11", "12", "13", "14", "15"]
    table = eqi.markdown_table(idx, "bendrikov1971")
    assert "| (16) | {eq}`ch1-eq-16`, *The critical frequencies* |" in table
    assert "{eq}`ch1-eq-9-printed` (printed)" in table
    assert "{py:obj}`tee <rootstab_lib.rootlocus.family.tee>`" in table
    assert "{py:obj}`Locus.asym <rootstab_lib.rootlocus.family.Locus.asym>`" in table
    assert "{py:mod}`rootlocus <rootstab_lib.rootlocus>`" in table
    assert "| `test_tee` |" in table
    assert table.count("\n| (") == len(idx.rows("bendrikov1971"))
    assert "`ch1-eq-5` (notebooks/01_rt)" in eqi.gaps_markdown(idx)
