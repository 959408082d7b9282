"""Notebooks that the guards of the notebook passes run (not a test module: no ``test_`` prefix).

Imported by ``tests/test_notebooks.py`` (the book build's pass) and ``tests/test_jupyterlab.py``
(the JupyterLab pass), so that both guards prove their check on the same failure.
"""

from __future__ import annotations

import nbformat


def raising_widget_notebook() -> nbformat.NotebookNode:
    """One cell whose ``interact`` callback raises: the cell itself succeeds and the traceback
    is shown inside the widget (tagged ``nbval-ignore-output``, as a widget cell is)."""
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
    return nb
