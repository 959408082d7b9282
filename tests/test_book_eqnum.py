"""The book's equation numbers and exercises, on a throwaway two-page book built in tmp.

One build (about 15 s). The tiny book uses the book's own ``_config.yml`` (extensions, MathJax, numbering), with
execution off (the notebook holds its outputs). It checks that

* a labelled display tagged ``\\tag{16}`` shows exactly one number, "(16)" (Sphinx's number
  replaced by the tag: book/_ext/rootstab_eqnum.py), and ``{eq}`` references to it read "(16)"
  and link to it, from the same page and from another page; the book's own ``\\tag{1.A}``
  likewise, also for a multi-line display;
* an untagged labelled display keeps Sphinx's numbering;
* sphinx-exercise renders an exercise, a collapsed solution and a gated solution holding a code
  cell and its output;
* in a chapter listed in ``rootstab_tagged_chapters`` (the second chapter), an untagged labelled display, a label that
  does not match its tag, a repeated tag and a ``\\tag`` in an unlabelled display are warnings,
  so ``-W`` fails, with messages that say what is wrong.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import nbformat
import pytest
import yaml
from bs4 import BeautifulSoup

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
BIN = Path(sys.executable).parent
sys.path.insert(0, str(BOOK / "_ext"))

from rootstab_eqnum import label_for_tag, label_matches_tag, strip_tag  # noqa: E402

pytestmark = pytest.mark.book

GOOD_MD = [
    "# A chapter",
    "The paper's first equation:\n\n$$\nT(x) = x^2 - 1 \\tag{16}\n$$ (ch1-eq-16)\n\n"
    "and the book's own, on two lines:\n\n"
    "$$\na &= b + c \\\\\nd &= e \\tag{1.A}\n$$ (ch1-eq-A)\n\n"
    "An untagged labelled display keeps Sphinx's number:\n\n$$\ng = h\n$$ (ch1-eq-plain)\n\n"
    "By {eq}`ch1-eq-16` and {eq}`ch1-eq-A`, see also {eq}`ch1-eq-plain`.",
    "## Exercises\n\n:::{exercise}\n:label: ch1-ex-1\n\nShow that {eq}`ch1-eq-16` has the "
    "root $x = 1$.\n:::\n\n:::{solution} ch1-ex-1\n:class: dropdown\n\n"
    "$T(1) = 1 - 1 = 0$.\n:::\n\n:::{exercise}\n:label: ch1-ex-2\n\nCompute $2 + 2$.\n:::",
    ":::{solution-start} ch1-ex-2\n:class: dropdown\n:::",
    "CODE",
    ":::{solution-end}\n:::",
]


def _notebook(md_cells: list[str]) -> nbformat.NotebookNode:
    nb = nbformat.v4.new_notebook()
    for src in md_cells:
        if src == "CODE":
            cell = nbformat.v4.new_code_cell("answer = 2 + 2\nassert answer == 4\nprint(answer)")
            cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="4\n")]
            cell.execution_count = 1
            nb.cells.append(cell)
        else:
            nb.cells.append(nbformat.v4.new_markdown_cell(src))
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    return nb


BAD_MD = [
    "# A chapter that breaks the rules",
    "$$\na = b\n$$ (ch9-eq-3)\n\n"                   # labelled, untagged
    "$$\nc = d \\tag{17}\n$$ (ch9-eq-16)\n\n"        # label does not match the tag
    "$$\ne = f \\tag{17}\n$$ (ch9-eq-17)\n\n"        # tag repeated
    "$$\ng = h \\tag{18}\n$$\n\n"                     # tag without label
    "$$\ni = j \\tag{19} \\tag{20}\n$$ (ch9-eq-19)\n",  # two tags
]


def _build(tmp: Path) -> tuple[int, str, Path]:
    """Build the tiny book: chapter ``ch`` follows the rules, ``bad`` (strict) breaks them."""
    book = tmp / "book"
    book.mkdir()
    (book / "_toc.yml").write_text("format: jb-book\nroot: intro\nparts:\n  - caption: C\n"
                                  "    numbered: true\n    chapters:\n      - file: ch\n      - file: bad\n")
    (book / "intro.md").write_text("# Intro\n\nThe chapter's {eq}`ch1-eq-16` and "
                                   "{eq}`ch1-eq-A`.\n")
    (book / "references.bib").write_text((BOOK / "references.bib").read_text())
    (book / "vendor").symlink_to(BOOK / "vendor")
    nbformat.write(_notebook(GOOD_MD), book / "ch.ipynb")
    nbformat.write(_notebook(BAD_MD), book / "bad.ipynb")
    config = yaml.safe_load((BOOK / "_config.yml").read_text())
    config["execute"]["execute_notebooks"] = "off"
    sphinx = config["sphinx"]
    sphinx["local_extensions"] = {k: str(BOOK / v) for k, v in sphinx["local_extensions"].items()}
    sphinx["config"]["rootstab_tagged_chapters"] = ["bad"]
    cfg = tmp / "_config.yml"
    cfg.write_text(yaml.safe_dump(config, sort_keys=False))
    out = tmp / "out"
    cmd = [str(BIN / "jupyter-book"), "build", str(book), "--config", str(cfg),
           "--path-output", str(out), "-W", "-n", "--keep-going"]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp,
                         env=dict(os.environ, PYDEVD_DISABLE_FILE_VALIDATION="1"))
    return res.returncode, res.stdout + res.stderr, out / "_build" / "html"


def test_label_rule() -> None:
    assert label_for_tag(1, "16") == "ch1-eq-16"
    assert label_for_tag(3, "5.14") == "ch3-eq-5-14"
    assert label_for_tag(1, "1.A") == "ch1-eq-A"
    assert label_for_tag(1, "1.AB") == "ch1-eq-AB"
    assert label_for_tag(2, "1.A") == "ch2-eq-1-A"  # not chapter 2's own letter: a paper's
    assert label_for_tag(1, "9'") == "ch1-eq-9p"
    assert label_matches_tag("ch1-eq-16", "16")
    assert not label_matches_tag("ch1-eq-16", "17")
    assert not label_matches_tag("eq-16", "16")
    assert strip_tag("a = b \\tag{16}\n") == "a = b"
    assert strip_tag("a \\\\\nb \\tag{1.A}") == "a \\\\\nb"


@pytest.fixture(scope="module")
def tiny_book(tmp_path_factory: pytest.TempPathFactory) -> tuple[int, str, Path]:
    return _build(tmp_path_factory.mktemp("eqnum"))


def test_tagged_displays_show_the_tag_once_and_references_read_it(tiny_book) -> None:
    code, log, html = tiny_book
    warnings = [ln for ln in log.splitlines() if "WARNING" in ln and "bad.ipynb" not in ln]
    assert not warnings, warnings  # the good chapter and the intro build -W clean
    page = (html / "ch.html").read_text()
    eqnos = re.findall(r'<span class="eqno">\(([^)<]*)\)', page)
    assert eqnos.count("16") == 1 and eqnos.count("1.A") == 1, eqnos
    # the untagged display keeps a Sphinx number (chapter.running number)
    plain = re.search(r'id="equation-ch1-eq-plain">\s*<span class="eqno">\(([^)<]*)\)', page)
    assert plain and re.fullmatch(r"\d+\.\d+", plain.group(1)), eqnos
    assert len(eqnos) == 3, eqnos  # one number per display, none twice
    assert "\\tag" not in page  # MathJax does not number them again
    # (Sphinx ids are lower case: label ch1-eq-A -> id equation-ch1-eq-a)
    assert 'id="equation-ch1-eq-16"' in page and 'id="equation-ch1-eq-a"' in page
    # references: the tag as link text, linking to the display (same page and another page)
    refs = re.findall(r'<a class="reference internal" href="([^"]*)">\(([^)<]*)\)</a>', page)
    assert ("#equation-ch1-eq-16", "16") in refs, refs
    assert ("#equation-ch1-eq-a", "1.A") in refs, refs
    assert ("#equation-ch1-eq-plain", plain.group(1)) in refs, refs
    intro = re.findall(r'<a class="reference internal" href="([^"]*)">\(([^)<]*)\)</a>',
                       (html / "intro.html").read_text())
    assert ("ch.html#equation-ch1-eq-16", "16") in intro, intro
    assert ("ch.html#equation-ch1-eq-a", "1.A") in intro, intro
    # exercises: sphinx-exercise's directives, the solutions collapsed (togglebutton dropdown)
    soup = BeautifulSoup(page, "html.parser")
    exercises = soup.select("div.exercise.admonition")
    assert [e.get("id") for e in exercises] == ["ch1-ex-1", "ch1-ex-2"], exercises
    solutions = soup.select("div.solution.admonition")
    assert len(solutions) == 2, "two solutions expected"
    assert all("dropdown" in s["class"] for s in solutions), [s["class"] for s in solutions]
    assert [s.select_one("a")["href"] for s in solutions] == ["#ch1-ex-1", "#ch1-ex-2"]
    gated = solutions[1]
    code = gated.select_one("div.cell_input").get_text()
    assert "answer = 2 + 2" in code and "assert answer == 4" in code, code
    assert gated.select_one("div.cell_output").get_text().strip() == "4"
    assert ".admonition.dropdown" in page and "togglebutton.js" in page  # collapses them


def test_convention_violations_fail_the_build(tiny_book) -> None:
    code, log, _ = tiny_book
    assert code != 0
    assert "labelled display 'ch9-eq-3' has no \\tag{}" in log, log[-4000:]
    assert "display 'ch9-eq-16': label does not match \\tag{17} (expected 'ch9-eq-17')" in log
    assert "display 'ch9-eq-17': \\tag{17} is already used by 'ch9-eq-16'" in log
    assert "\\tag in an unlabelled display" in log
    assert "display 'ch9-eq-19': exactly one \\tag{X}" in log
