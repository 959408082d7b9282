"""Every notebook, executed afresh by nbval: one test target per notebook.

nbval re-executes the notebook top to bottom in a fresh kernel and compares each cell's output
with the stored one (cells tagged ``nbval-ignore-output`` — figures, widgets — are executed but
not compared). A cell error fails, and so does an exception raised inside an ipywidgets
``interact`` callback (nbval sees the error message the kernel sends; nbclient, nbmake and
``jupyter-book build`` do not).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SANITIZE = ROOT / "tests" / "nbval_sanitize.cfg"

# Same xdist worker as the book build (tests/test_book.py): kernels start one at a time.
pytestmark = pytest.mark.xdist_group("kernels")


def _nbval(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-p", "no:randomly", "-q",
         "--nbval", str(path), "--nbval-sanitize-with", str(SANITIZE),
         "--nbval-cell-timeout", "600", "--override-ini", "addopts=", "--rootdir", str(ROOT)],
        capture_output=True, text=True, cwd=ROOT, timeout=1200,
    )


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_nbval(notebook: Path) -> None:
    res = _nbval(notebook)
    assert res.returncode == 0, res.stdout[-6000:] + res.stderr[-3000:]


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_stored_executed_in_order(notebook: Path) -> None:
    nb = json.loads(notebook.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]
    counts = [c.get("execution_count") for c in code]
    assert code and all(isinstance(n, int) for n in counts), "notebook not stored executed"
    assert counts == sorted(counts), "cells not executed top to bottom"
    for c in code:
        for out in c.get("outputs", []):
            assert out.get("output_type") != "error", "stored output holds an error"


def test_nbval_fails_on_an_exception_inside_a_widget_callback(tmp_path: Path) -> None:
    """The guard itself: a notebook whose interact callback raises must fail under nbval."""
    import nbformat
    from nbclient import NotebookClient

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(
        "import ipywidgets as W\n"
        "def f(x):\n"
        "    raise RuntimeError('boom in callback')\n"
        "W.interact(f, x=(0, 10));"
    )]
    nb.cells[0].metadata["tags"] = ["nbval-ignore-output"]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3",
                                 "language": "python"}
    NotebookClient(nb, timeout=120, kernel_name="python3").execute()
    path = tmp_path / "raises.ipynb"
    nbformat.write(nb, path)
    res = _nbval(path)
    assert res.returncode != 0, "nbval passed a notebook whose widget callback raises"
