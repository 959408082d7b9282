"""nbval's comparison, applied to a notebook that was executed elsewhere (by the book build).

Not a test module (no ``test_`` prefix): imported by ``tests/test_notebooks.py``.

``make test`` executes every notebook once, inside the test book build (myst-nb runs nbclient,
the same executor that stored the notebooks, and writes the executed copies to
``_build/jupyter_execute``). Instead of executing each notebook a second time under nbval, the
executed copy is compared with the stored notebook by **nbval's own comparison code**
(``nbval.plugin.IPyNbCell.compare_outputs`` with the same sanitizers, the same skipped MIME
types, the same cell tags and comment markers), and two kinds of error are caught:

* an error output in a cell (the build fails on those already: ``nb_execution_raise_on_error``);
* an error inside an ipywidgets callback. ``interact`` catches the exception and shows its
  traceback *in its Output widget*: the cell itself succeeds, and nbclient files the traceback
  in the notebook's widget state (``metadata.widgets``), not in the cell. nbval fails on such a
  traceback because it reads every kernel message; here the widget state is searched for it.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import nbformat
from nbval.plugin import (
    IPyNbCell,
    coalesce_streams,
    find_comment_markers,
    find_metadata_tags,
    get_sanitize_patterns,
    nocolors,
)

WIDGET_STATE = "application/vnd.jupyter.widget-state+json"

# nbval's defaults (IPyNbFile.__init__, without --nbdime): keys never compared
SKIP_COMPARE = ("metadata", "traceback", "prompt_number", "output_type", "name",
                "execution_count", "application/vnd.jupyter.widget-view+json",
                "image/png", "image/jpeg")


class _Comparer:
    """nbval's comparison (``compare_outputs``, ``sanitize``) on a minimal host.

    nbval's own ``format_output_compare`` needs a pytest item (it asks pytest's hooks for the
    diff); the report here is a plain unified diff of the same two values.
    """

    compare_outputs = IPyNbCell.compare_outputs
    sanitize = IPyNbCell.sanitize

    def format_output_compare(self, key: str, left: object, right: object) -> None:
        self.comparison_traceback.append(f"mismatch {key!r} (- stored, + executed):")
        if isinstance(left, str) and isinstance(right, str):
            diff = difflib.unified_diff(left.splitlines(), right.splitlines(), lineterm="", n=1)
            self.comparison_traceback.extend(list(diff)[2:])
        else:
            self.comparison_traceback += [f"- {left!r}"[:2000], f"+ {right!r}"[:2000]]

    def __init__(self, patterns: dict[str, str]) -> None:
        self.parent = SimpleNamespace(skip_compare=SKIP_COMPARE, sanitize_patterns=patterns)
        self.colors = nocolors
        self.comparison_traceback: list[str] = []


@dataclass(frozen=True)
class CellProblem:
    """One disagreement between a stored and an executed notebook."""

    cell: int  # nbval's numbering: the index among the notebook's code cells
    kind: str  # "differs" | "error" | "widget-error" | "source" | "unrun"
    detail: str

    def __str__(self) -> str:
        return f"Cell {self.cell} [{self.kind}]: {self.detail}"


def _options(cell: nbformat.NotebookNode) -> dict[str, bool]:
    opts = {"check": True, "check_exception": False, "skip": False}
    opts.update(find_comment_markers(cell.source))
    opts.update(find_metadata_tags(cell.metadata))
    return opts


def widget_errors(nb: nbformat.NotebookNode) -> list[str]:
    """Tracebacks filed in the notebook's widget state (Output widgets' ``outputs``)."""
    state = nb.metadata.get("widgets", {}).get(WIDGET_STATE, {}).get("state", {})
    found = []
    for model_id, model in state.items():
        for out in model.get("state", {}).get("outputs", []) or []:
            if out.get("output_type") == "error":
                found.append(f"{model_id}: {out.get('ename')}: {out.get('evalue')}")
    return found


def compare(stored: Path, executed: Path, sanitize_cfg: Path) -> list[CellProblem]:
    """Every way in which ``executed`` fails nbval against ``stored`` (empty: it passes)."""
    ref = nbformat.read(stored, as_version=4)
    new = nbformat.read(executed, as_version=4)
    cmp = _Comparer(dict(get_sanitize_patterns(sanitize_cfg.read_text())))
    problems: list[CellProblem] = []
    if len(ref.cells) != len(new.cells):
        return [CellProblem(-1, "source", f"{len(ref.cells)} cells stored, "
                                          f"{len(new.cells)} executed")]
    pairs = [(rc, nc) for rc, nc in zip(ref.cells, new.cells, strict=True)
             if rc.cell_type == "code"]
    for i, (rc, nc) in enumerate(pairs):
        if rc.source != nc.source:
            problems.append(CellProblem(i, "source", "the executed copy has other code"))
            continue
        opts = _options(rc)
        if opts["skip"]:
            continue
        errors = [o for o in nc.get("outputs", []) if o.get("output_type") == "error"]
        if errors and not opts["check_exception"]:
            e = errors[0]
            problems.append(CellProblem(i, "error", f"{e.get('ename')}: {e.get('evalue')}"))
            continue
        if rc.execution_count is None:
            if rc.outputs:
                problems.append(CellProblem(i, "unrun", "unrun reference cell has outputs"))
            continue
        if opts["check"]:
            cmp.comparison_traceback = []
            test_out = coalesce_streams([nbformat.from_dict(o) for o in nc.outputs])
            ref_out = coalesce_streams([nbformat.from_dict(o) for o in rc.outputs])
            if not cmp.compare_outputs(test_out, ref_out):
                problems.append(CellProblem(i, "differs", "\n".join(cmp.comparison_traceback)))
    problems += [CellProblem(-1, "widget-error", e) for e in widget_errors(new)]
    return problems
