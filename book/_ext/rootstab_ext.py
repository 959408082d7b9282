"""Sphinx extension of the rootstab book.

Adds the vendored plotly.js (``_static/plotly.min.js``, from the npm package
``plotly.js-dist-min``) to exactly the pages that contain a plotly figure written by
:func:`rootstab_lib.widgets.show`, once per page, *before* require.js: loaded after require.js,
plotly's UMD wrapper would register an AMD module instead of ``window.Plotly``.
"""

from __future__ import annotations

from typing import Any

from sphinx.application import Sphinx

MARKER = 'class="rootstab-plotly"'


def _add_plotly(app: Sphinx, pagename: str, templatename: str, context: dict[str, Any],
                doctree: Any) -> None:
    body = context.get("body", "")
    if MARKER in body:
        app.add_js_file("plotly.min.js", priority=100)


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("html-page-context", _add_plotly)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "0.1"}
