"""Every notebook: its stored outputs reproduce, here and under perturbed numerics.

Two passes, each executing every notebook once:

1. **The book build's execution.** The session's test book build (``book_build`` in
   conftest.py, ``execute_notebooks: force``) executes every notebook once; its executed copy is
   compared here with the stored notebook by nbval's comparison code (``tests/nbcompare.py``:
   same sanitizers, skipped MIME types, ``nbval-ignore-output`` tags), and an error inside an
   ipywidgets callback (filed by nbclient in the widget state) fails it.
2. **The JupyterLab run, under perturbed numerics** (``tests/test_jupyterlab.py``): each
   chapter is run in JupyterLab, as a student runs it, by a kernel whose round-off is perturbed
   (``tests/perturbed_numerics.py``: the oldest OpenBLAS kernels and numpy's SIMD features
   beyond its baseline disabled), and the notebook it holds after Run All is compared with the
   stored one by the same comparison, so that a cell printing floating-point noise fails there
   as it would on another CPU. An error shown inside a widget (``interact`` shows a callback's
   traceback in its Output widget) fails it too. (Before, this pass was a separate nbval run of
   each notebook, a third execution.)

Cells whose output is by nature machine-specific (figures, widgets, random-start optimiser
runs) are tagged ``nbval-ignore-output``; their assertions live in compared cells next to them.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import nbcompare
import pytest
from guard_notebooks import raising_widget_notebook
from perturbed_numerics import found_simd_features, perturbed_env

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SANITIZE = ROOT / "tests" / "nbval_sanitize.cfg"
IDS = [p.stem for p in NOTEBOOKS]

# The comparison reads the session's book build (conftest.py, shared by the xdist workers). The
# JupyterLab runs need no book: they are scheduled early (conftest.py), so that one worker runs
# them while the other builds the book.


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=IDS)
def test_notebook_outputs_match_stored(notebook: Path, book_build: Path) -> None:
    executed = book_build / "_build" / "jupyter_execute" / "notebooks" / notebook.name
    assert executed.is_file(), f"the book build wrote no executed copy of {notebook.name}"
    problems = nbcompare.compare(notebook, executed, SANITIZE)
    assert not problems, "\n\n".join(map(str, problems))[-8000:]


def test_perturbed_numerics_take_effect() -> None:
    """The perturbed settings reach numpy and both bundled OpenBLAS libraries (numpy's, scipy's):
    the SIMD features are off and OpenBLAS runs another kernel family than it picks itself."""
    code = (
        "import json, numpy, scipy.linalg, threadpoolctl\n"
        "from numpy._core import _multiarray_umath as m\n"
        "blas = [d for d in threadpoolctl.threadpool_info() if d['internal_api'] == 'openblas']\n"
        "print(json.dumps({'on': [f for f, v in m.__cpu_features__.items() if v],\n"
        "                  'cores': sorted(d.get('architecture') for d in blas)}))"
    )

    def probe(env: dict[str, str]) -> dict:
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                             text=True, check=True).stdout
        return json.loads(out)

    env = perturbed_env()
    plain = probe({k: v for k, v in env.items()
                   if k not in ("OPENBLAS_CORETYPE", "NPY_DISABLE_CPU_FEATURES")})
    got = probe(env)
    for feature in found_simd_features():
        assert feature in plain["on"] and feature not in got["on"], (feature, got["on"])
    if "OPENBLAS_CORETYPE" in env:
        assert len(got["cores"]) == 2, got  # numpy's and scipy's OpenBLAS
        assert all(c != d for c, d in zip(got["cores"], plain["cores"], strict=True)), \
            (plain["cores"], got["cores"])


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=IDS)
def test_notebook_stored_executed_in_order(notebook: Path) -> None:
    nb = json.loads(notebook.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]
    counts = [c.get("execution_count") for c in code]
    assert code and all(isinstance(n, int) for n in counts), "notebook not stored executed"
    assert counts == sorted(counts), "cells not executed top to bottom"
    for c in code:
        for out in c.get("outputs", []):
            assert out.get("output_type") != "error", "stored output holds an error"


def test_no_wall_clock_assertion_in_notebooks() -> None:
    """Times belong in benchmarks/: a notebook may print one, in an ignored cell only."""
    for nb_path in NOTEBOOKS:
        nb = json.loads(nb_path.read_text())
        for i, c in enumerate(c for c in nb["cells"] if c["cell_type"] == "code"):
            src = "".join(c["source"])
            if "perf_counter" in src or "time.time" in src or "timeit" in src:
                tags = c.get("metadata", {}).get("tags", [])
                assert "nbval-ignore-output" in tags, f"{nb_path.name} cell {i} prints a time"
                for line in src.splitlines():
                    assert not line.lstrip().startswith("assert"), \
                        f"{nb_path.name} cell {i}: assertion in a timed cell: {line}"


def test_comparison_fails_on_an_exception_inside_a_widget_callback(tmp_path: Path) -> None:
    """The guard of pass 1: executed as the book build executes (myst-nb's direct path), a
    notebook whose interact callback raises is reported by nbcompare."""
    import nbformat
    from jupyter_cache.executors.utils import single_nb_execution

    nb = raising_widget_notebook()
    stored = tmp_path / "stored.ipynb"
    nbformat.write(nb, stored)
    res = single_nb_execution(nb, cwd=str(tmp_path), timeout=120, allow_errors=False)
    assert res.err is None  # the cell itself succeeds: only the widget state knows
    executed = tmp_path / "executed.ipynb"
    nbformat.write(nb, executed)
    # the stored copy must look executed for the comparison to apply
    ref = nbformat.read(executed, as_version=4)
    nbformat.write(ref, stored)
    problems = nbcompare.compare(stored, executed, SANITIZE)
    assert any(p.kind == "widget-error" and "boom in callback" in p.detail for p in problems), \
        problems


def test_comparison_fails_when_an_output_changes(tmp_path: Path) -> None:
    """The guard of pass 1: a compared cell whose output differs is reported."""
    import nbformat

    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("print(1)", execution_count=1)
    cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="1\n")]
    nb.cells = [cell]
    stored, executed = tmp_path / "s.ipynb", tmp_path / "e.ipynb"
    nbformat.write(nb, stored)
    cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="2\n")]
    nbformat.write(nb, executed)
    problems = nbcompare.compare(stored, executed, SANITIZE)
    assert [p.kind for p in problems] == ["differs"], problems
    cell.metadata["tags"] = ["nbval-ignore-output"]
    nbformat.write(nb, stored)
    assert nbcompare.compare(stored, executed, SANITIZE) == []
