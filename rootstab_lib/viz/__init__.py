"""Figures and widgets of the book: style, figure builders, widget front ends.

Needs the ``book`` extra (``pip install rootstab_lib[book]``: matplotlib, plotly, ipywidgets)
for its front ends and figures; the frame data does not.

* :mod:`rootstab_lib.viz.style` — one matplotlib style (:func:`use_style`, :data:`COLORS`);
* :mod:`rootstab_lib.viz.figures` — static matplotlib figures (:func:`root_locus_figure`);
* :mod:`rootstab_lib.viz.frame` — pure data: :class:`Frame`, the trace builders :func:`line`,
  :func:`markers`, :func:`locus_traces` and the generic widget :func:`root_locus_frame`
  (imports no plotting library);
* :mod:`rootstab_lib.viz.frontends` — :func:`live` (ipywidgets, needs a kernel),
  :func:`static_slider` (the kernel-free twin), :func:`show`, :func:`safe_compute`,
  :func:`figure`, :func:`animation_html` (plotly, ipywidgets, IPython).

Every name is importable from ``rootstab_lib.viz``; a submodule is imported only when one of
its names is first used, so ``from rootstab_lib.viz import Frame, line`` does not import plotly
or matplotlib (the chapter modules :mod:`rootstab_lib.chapters` rely on this).

Examples
--------
>>> import sys
>>> from rootstab_lib.viz import Frame, line
>>> Frame([line([0, 1], [1, 2])]).traces[0]["y"]
[1.0, 2.0]
>>> from rootstab_lib.viz import show, static_slider
>>> "plotly" in sys.modules
True
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # for type checkers and linters; at run time names load on first use
    from rootstab_lib.viz.figures import root_locus_figure, root_locus_gains
    from rootstab_lib.viz.frame import (
        FIGURE_DIGITS,
        Frame,
        line,
        locus_traces,
        markers,
        root_locus_frame,
    )
    from rootstab_lib.viz.frontends import (
        HTML_NOTE_LIVE,
        PARAMETER_ERRORS,
        animation_html,
        busy,
        figure,
        live,
        progress,
        safe_compute,
        show,
        static_slider,
    )
    from rootstab_lib.viz.style import COLORS, STYLE, use_style

#: Public name → the submodule defining it.
_WHERE: dict[str, str] = {
    **dict.fromkeys(("COLORS", "STYLE", "use_style"), "style"),
    **dict.fromkeys(("root_locus_figure", "root_locus_gains"), "figures"),
    **dict.fromkeys(("FIGURE_DIGITS", "Frame", "line", "markers", "locus_traces",
                     "root_locus_frame"), "frame"),
    **dict.fromkeys(("HTML_NOTE_LIVE", "PARAMETER_ERRORS", "animation_html", "busy", "figure",
                     "live", "progress", "safe_compute", "show", "static_slider"), "frontends"),
}

__all__ = [
    "COLORS",
    "FIGURE_DIGITS",
    "Frame",
    "HTML_NOTE_LIVE",
    "PARAMETER_ERRORS",
    "STYLE",
    "animation_html",
    "busy",
    "figure",
    "line",
    "live",
    "locus_traces",
    "markers",
    "progress",
    "root_locus_figure",
    "root_locus_frame",
    "root_locus_gains",
    "safe_compute",
    "show",
    "static_slider",
    "use_style",
]


def __getattr__(name: str) -> Any:
    """Load a public name from its submodule on first use (PEP 562)."""
    mod = _WHERE.get(name)
    if mod is None:
        raise AttributeError(f"module 'rootstab_lib.viz' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"rootstab_lib.viz.{mod}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
