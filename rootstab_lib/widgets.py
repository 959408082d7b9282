"""Widgets: one pattern for the whole book.

Every widget of the book has three parts:

1. a **pure function** ``compute(**params) -> Frame`` in the library, which computes the data of
   the figure (plotly trace dicts) and a short message (the verdict, a warning) from the
   parameters.  It is unit tested like any other library function;
2. a **live front end**, :func:`live`, that wires ipywidgets sliders to ``compute`` in Jupyter
   (it needs a kernel);
3. a **static twin**, :func:`static_slider`, that evaluates ``compute`` on a grid of values of
   one parameter *when the notebook is executed* and stores every frame in a single plotly
   figure with a slider; moving that slider in the built HTML page switches frames in the
   browser, with no kernel.

Bad parameters never show a traceback: :func:`safe_compute` turns a ``ValueError``,
``ZeroDivisionError``, ``ArithmeticError`` or ``numpy.linalg.LinAlgError`` raised by ``compute``
into an empty frame whose message explains the problem.  Any other exception is a bug and
propagates (so nbval fails).

Messages, trace names and axis titles are plain text (use unicode: ω, ρ, ², ₖ, ≤), never
LaTeX: the book's MathJax (CHTML) does not typeset inside plotly figures, so plotly's math
typesetting is switched off.

Figures are displayed through :func:`show`, which emits the plotly JSON (rendered by JupyterLab)
*and* an HTML ``<div>`` that uses the ``Plotly`` object the book serves once from its own static
files (plotly.js is never inlined per figure and never loaded from a CDN).

Examples
--------
>>> def compute(a: float) -> Frame:
...     if a == 0:
...         raise ValueError("a must be nonzero")
...     return Frame([line([0, 1], [0, a], name="y = a x")], message=f"slope {a:g}")
>>> safe_compute(compute, a=2.0).message
'slope 2'
>>> safe_compute(compute, a=0.0).message
'⚠ a must be nonzero'
>>> fig = static_slider(compute, "a", [-1.0, 0.0, 1.0, 2.0], initial=1.0)
>>> len(fig.layout.sliders[0].steps)
4
>>> [t.visible for t in fig.data]  # a = 0 gave an empty frame with a message
[False, True, False]
>>> fig.layout.sliders[0].steps[1].args[1]["title.text"]
'⚠ a must be nonzero'
"""

from __future__ import annotations

import hashlib
import html
import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import plotly.graph_objects as go
import plotly.io as pio

__all__ = [
    "Frame",
    "line",
    "markers",
    "safe_compute",
    "figure",
    "static_slider",
    "live",
    "show",
    "animation_html",
    "locus_traces",
    "root_locus_frame",
    "HTML_NOTE_LIVE",
]

#: Errors that mean "these parameters are invalid or singular", not "the code is wrong".
PARAMETER_ERRORS: tuple[type[BaseException], ...] = (
    ValueError,
    ArithmeticError,
    np.linalg.LinAlgError,
)

HTML_NOTE_LIVE = (
    "Live widget (needs a running Jupyter kernel; in the static page only its initial state is "
    "shown — use the kernel-free twin below it)."
)

_BASE_LAYOUT: dict[str, Any] = {
    "template": "plotly_white",
    "margin": {"l": 60, "r": 20, "t": 60, "b": 50},
    "height": 460,
    "legend": {"orientation": "h", "y": -0.18},
}


@dataclass
class Frame:
    """Data of one state of a widget figure.

    Parameters
    ----------
    traces : list of dict
        Plotly trace dicts (``{"type": "scatter", "x": [...], "y": [...], ...}``).
    message : str
        Shown as the figure title: the verdict for these parameters or a warning.
    layout : dict
        Extra layout entries for this frame (axis ranges, annotations) — applied by the live
        front end; the static twin uses the layout of the initial frame plus ``layout_fixed``.
    data : dict
        Numbers behind the figure (for tests and for the text under the figure).
    """

    traces: list[dict[str, Any]] = field(default_factory=list)
    message: str = ""
    layout: dict[str, Any] = field(default_factory=dict)
    data: dict[str, Any] = field(default_factory=dict)


#: Significant digits kept in figure data: 7 is far below what a screen resolves (a plot
#: is ~1000 px wide, 1e-3 relative) and keeps the static twins' pages small.
FIGURE_DIGITS = 7


def _clean(values: Any) -> list[float | None]:
    """Float list for JSON, rounded to :data:`FIGURE_DIGITS` significant digits; NaN/inf
    become ``None`` (a gap in a plotly line)."""
    arr = np.asarray(values, dtype=float).ravel()
    return [float(f"{v:.{FIGURE_DIGITS}g}") if math.isfinite(v) else None for v in arr]


def line(x: Any, y: Any, *, name: str = "", **kw: Any) -> dict[str, Any]:
    """A plotly line trace dict (NaN breaks the line)."""
    return {"type": "scatter", "mode": "lines", "x": _clean(x), "y": _clean(y), "name": name,
            **kw}


def markers(x: Any, y: Any, *, name: str = "", **kw: Any) -> dict[str, Any]:
    """A plotly marker trace dict."""
    return {"type": "scatter", "mode": "markers", "x": _clean(x), "y": _clean(y), "name": name,
            **kw}


def safe_compute(compute: Callable[..., Frame], /, **params: Any) -> Frame:
    """Call ``compute(**params)``; turn a parameter error into a frame with a message.

    Only the errors in :data:`PARAMETER_ERRORS` are caught: they mean the parameters are
    invalid, singular or at an extreme where the quantity does not exist.  The message starts
    with "⚠" and repeats the error text, which by the library's convention names the argument.
    """
    try:
        frame = compute(**params)
    except PARAMETER_ERRORS as exc:
        return Frame([], message=f"⚠ {exc}")
    if not isinstance(frame, Frame):
        raise TypeError(f"compute must return a Frame, got {type(frame).__name__}")
    return frame


def figure(frame: Frame, layout: Mapping[str, Any] | None = None) -> go.Figure:
    """A plotly figure of one frame."""
    fig = go.Figure(data=frame.traces)
    fig.update_layout(_BASE_LAYOUT)
    if layout:
        fig.update_layout(dict(layout))
    if frame.layout:
        fig.update_layout(frame.layout)
    fig.update_layout(title={"text": html.escape(frame.message) if frame.message else ""})
    return fig


def _format_value(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def static_slider(
    compute: Callable[..., Frame],
    param: str,
    values: Sequence[Any],
    *,
    fixed: Mapping[str, Any] | None = None,
    initial: Any = None,
    layout: Mapping[str, Any] | None = None,
    label: str | None = None,
) -> go.Figure:
    """The kernel-free twin: every frame precomputed, a plotly slider switches between them.

    Parameters
    ----------
    compute : callable
        The widget's pure function, called as ``compute(**fixed, **{param: v})``.
    param : str
        The parameter the slider moves.
    values : sequence
        The slider positions (the frames).  Keep the total data small: the page budget is 5 MB.
    fixed : mapping, optional
        The other parameters, held fixed.
    initial : optional
        The initially shown value (default: the middle one); must be one of ``values``.
    layout : mapping, optional
        Layout shared by all frames (axis ranges: fix them, so frames are comparable).
    label : str, optional
        Slider label (default: ``param``).

    Returns
    -------
    plotly.graph_objects.Figure
        Display it with :func:`show`.

    Notes
    -----
    All frames' traces are stored in one figure; a slider step sets the ``visible`` mask and
    the title (the frame's message).  This uses only plotly.js's built-in ``update`` method,
    so it works in a static page.
    """
    if not isinstance(param, str) or not param:
        raise TypeError("param must be a non-empty string")
    values = list(values)
    if not values:
        raise ValueError("values must not be empty")
    fixed = dict(fixed or {})
    if param in fixed:
        raise ValueError(f"param {param!r} is also in fixed")
    if initial is None:
        i0 = len(values) // 2
    else:
        try:
            i0 = values.index(initial)
        except ValueError:
            raise ValueError(f"initial={initial!r} is not one of values") from None
    frames = [safe_compute(compute, **fixed, **{param: v}) for v in values]
    fig = figure(Frame([], frames[i0].message, frames[i0].layout), layout)
    owner: list[int] = []
    for k, fr in enumerate(frames):
        for tr in fr.traces:
            fig.add_trace(dict(tr, visible=(k == i0)))
            owner.append(k)
    steps = []
    for k, (v, fr) in enumerate(zip(values, frames, strict=True)):
        steps.append({
            "method": "update",
            "label": _format_value(v),
            "args": [{"visible": [o == k for o in owner]},
                     {"title.text": html.escape(fr.message) if fr.message else ""}],
        })
    fig.update_layout(sliders=[{
        "active": i0,
        "currentvalue": {"prefix": f"{label or param} = "},
        "pad": {"t": 40},
        "steps": steps,
    }])
    return fig


def live(
    compute: Callable[..., Frame],
    controls: Mapping[str, Any],
    *,
    fixed: Mapping[str, Any] | None = None,
    layout: Mapping[str, Any] | None = None,
) -> Any:
    """The live front end: ipywidgets controls wired to ``compute`` (needs a kernel).

    Parameters
    ----------
    compute : callable
        The widget's pure function.
    controls : mapping
        Parameter name → an ipywidgets control (``FloatSlider``...), or a ``(min, max, step)``
        / ``(min, max, step, value)`` tuple for a float slider, or a list of options.
    fixed : mapping, optional
        Parameters passed unchanged.
    layout : mapping, optional
        Figure layout shared by all states.

    Returns
    -------
    ipywidgets.VBox
        The controls, a note, and an output area showing the figure and the message.
    """
    import ipywidgets as W

    fixed = dict(fixed or {})
    ctrl: dict[str, Any] = {}
    for name, spec in controls.items():
        if isinstance(spec, W.ValueWidget):
            ctrl[name] = spec
        elif isinstance(spec, tuple) and len(spec) in (3, 4):
            lo, hi, step = spec[:3]
            value = spec[3] if len(spec) == 4 else (lo + hi) / 2
            ctrl[name] = W.FloatSlider(value=value, min=lo, max=hi, step=step, description=name,
                                       continuous_update=False, readout_format=".4g")
        elif isinstance(spec, list):
            ctrl[name] = W.Dropdown(options=spec, description=name)
        else:
            raise TypeError(f"controls[{name!r}] must be a widget, a (min, max, step) tuple or a "
                            f"list of options, got {spec!r}")
    out = W.Output()

    def update(**params: Any) -> None:
        # Replace the Output widget's outputs directly rather than `with out: clear_output(
        # wait=True); display(...)`: under a headless client (nbclient, nbval, jupyter-book)
        # that capture path intermittently left the client waiting forever for the cell to
        # finish (measured: 3 hangs in 4 runs of chapter 2's third widget, 0 in 4 this way).
        frame = safe_compute(compute, **fixed, **params)
        out.outputs = ()
        out.append_display_data(show(figure(frame, layout)))

    W.interactive_output(update, ctrl)
    note = W.HTML(f"<small>{html.escape(HTML_NOTE_LIVE)}</small>")
    return W.VBox([*ctrl.values(), note, out])


class _PlotlyDisplay:
    """Displays a plotly figure as plotly JSON (JupyterLab) and as a plain ``<div>`` (HTML)."""

    def __init__(self, fig: go.Figure) -> None:
        self.fig = fig

    def _repr_mimebundle_(self, include: Any = None, exclude: Any = None) -> dict[str, Any]:
        fig_json = pio.to_json(self.fig, validate=False)
        # a deterministic id (hash of the figure), so re-executed notebooks do not change
        div_id = "rs-" + hashlib.sha1(fig_json.encode()).hexdigest()[:12]
        html_div = (
            f'<div id="{div_id}" class="rootstab-plotly" style="width:100%;"></div>\n'
            "<script type=\"text/javascript\">(function(){"
            f"var fig = {fig_json};"
            f"var el = document.getElementById('{div_id}');"
            "function draw(){ if (window.Plotly) { window.Plotly.newPlot(el, fig.data, fig.layout,"
            " {responsive: true, displaylogo: false, typesetMath: false}); }"
            " else { setTimeout(draw, 50); } }"
            "draw();})();</script>"
        )
        return {
            "application/vnd.plotly.v1+json": json.loads(fig_json),
            "text/html": html_div,
            "text/plain": f"<plotly figure: {len(self.fig.data)} traces>",
        }


def show(fig: go.Figure) -> _PlotlyDisplay:
    """Wrap a plotly figure for display in Jupyter *and* in the static book (no CDN)."""
    if not isinstance(fig, go.Figure):
        raise TypeError(f"fig must be a plotly Figure, got {type(fig).__name__}")
    return _PlotlyDisplay(fig)


# --------------------------------------------------------------------------------------------
# Animations for the static page
# --------------------------------------------------------------------------------------------
#: matplotlib's jshtml player draws its buttons with Font Awesome 4 icons from a CDN; the book
#: loads nothing from the network, so the icons are replaced by plain unicode symbols.
_FA_ICONS = {  # symbols present in the common sans fonts (⏮/⏸/⏭ are often missing)
    "fa fa-fast-backward": "«", "fa fa-step-backward": "‹", "fa fa-play fa-flip-horizontal": "◀",
    "fa fa-pause": "‖", "fa fa-play": "▶", "fa fa-step-forward": "›",
    "fa fa-fast-forward": "»", "fa fa-minus": "−", "fa fa-plus": "+",
}


def animation_html(anim: Any, **kwargs: Any) -> Any:
    """A matplotlib animation as a self-contained, CDN-free HTML player (``to_jshtml``).

    The frames are embedded (base64 PNG), the player's JavaScript is inline, and its
    Font Awesome stylesheet link (``maxcdn.bootstrapcdn.com``) is removed, the icons being
    replaced by unicode symbols — so the animation plays in the static page with no kernel and
    no network.  Returns an ``IPython.display.HTML`` object; keyword arguments go to
    ``to_jshtml`` (``fps``, ``default_mode``...).
    """
    import re

    from IPython.display import HTML

    if not hasattr(anim, "to_jshtml"):
        raise TypeError(f"anim must be a matplotlib Animation, got {type(anim).__name__}")
    html_text = anim.to_jshtml(**kwargs)
    html_text = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html_text)
    for cls, symbol in _FA_ICONS.items():
        html_text = html_text.replace(f'<i class="{cls}"></i>', f"<span>{symbol}</span>")
    if re.search(r"https?://", html_text):
        raise RuntimeError("animation_html: the player still names a network address")
    return HTML(html_text)


# --------------------------------------------------------------------------------------------
# A generic widget: a root locus with the roots at the current ρ and the stability verdict
# --------------------------------------------------------------------------------------------
def locus_traces(rl: Any, rho_max: float, *, n_pts: int = 120) -> list[dict[str, Any]]:
    """Root-locus branches of ``rl`` (a :class:`~rootstab_lib.rootlocus.RootLocus`) as traces.

    ρ runs over ``[0, rho_max]`` (solid, blue) and ``[-rho_max, 0]`` (dashed, orange) on a
    geometric grid (dense near ρ = 0, where the roots move fastest), continued smoothly by
    :meth:`RootLocus.branches`.
    """
    rho_max = float(rho_max)
    if not (math.isfinite(rho_max) and rho_max > 0):
        raise ValueError(f"rho_max: must be a positive finite number, got {rho_max!r}")
    traces: list[dict[str, Any]] = []
    for sign, dash, colour, name in ((1.0, "solid", "#0072B2", "ρ > 0"),
                                     (-1.0, "dash", "#D55E00", "ρ < 0")):
        rhos = np.concatenate([[0.0], sign * rho_max * np.geomspace(1e-4, 1.0, n_pts)])
        br = np.asarray(rl.branches(rhos))
        for k in range(br.shape[1]):
            traces.append(line(br[:, k].real, br[:, k].imag, name=name if k == 0 else "",
                               showlegend=k == 0, line={"dash": dash, "color": colour},
                               hoverinfo="skip"))
    return traces


def root_locus_frame(rl: Any, rho: float, *, rho_max: float,
                     xrange: Sequence[float] | None = None,
                     yrange: Sequence[float] | None = None) -> Frame:
    """Widget frame: the root locus of ``rl``, the roots at ``rho``, the number of roots in
    the right half-plane and the stability verdict (exact for an exact family: ρ is turned
    into a nearby rational, and the count comes from the exact Routh test).

    The verdict text also gives the exact stability intervals in ρ, so a reader sees where the
    current ρ sits.

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> rl = RootLocus([1, 3, 2, 0], [1, 5])      # Bendrikov's [3;1] case д): ρ_k = 3
    >>> root_locus_frame(rl, 1.0, rho_max=20).data["rhp"]
    0
    >>> root_locus_frame(rl, 4.0, rho_max=20).data["rhp"]
    2
    >>> root_locus_frame(rl, 3.0, rho_max=20).data["verdict"]
    'on the stability boundary (2 roots on the jω axis)'
    """
    from fractions import Fraction

    from rootstab_lib.poly import count_imaginary_axis_roots, count_rhp_roots

    rho_f = float(rho)
    if not math.isfinite(rho_f):
        raise ValueError(f"rho: must be finite, got {rho!r}")
    rho_q: Any = Fraction(rho_f).limit_denominator(10**9) if rl.exact else rho_f
    c = rl.coefficients(rho_q)
    if c[0] == 0:
        raise ValueError(f"rho: at ρ = {rho_f:g} the leading coefficient of F vanishes "
                         "(a root passes through infinity)")
    rhp, axis = int(count_rhp_roots(c)), int(count_imaginary_axis_roots(c))
    roots = np.roots(np.asarray([float(v) for v in c]))
    if rhp == 0 and axis == 0:
        verdict = "stable"
    elif rhp == 0:
        verdict = f"on the stability boundary ({axis} root{'s' if axis > 1 else ''} on the jω axis)"
    else:
        verdict = f"unstable: {rhp} root{'s' if rhp > 1 else ''} in the right half-plane"
    intervals = rl.stability_intervals()
    ivs = ", ".join(f"({iv.lower_float:.6g}, {iv.upper_float:.6g})" for iv in intervals)
    traces = locus_traces(rl, rho_max)
    traces.append(markers(roots.real, roots.imag, name=f"roots at ρ = {rho_f:.4g}",
                          marker={"size": 11, "color": "black"}))
    layout: dict[str, Any] = {"xaxis": {"title": {"text": "Re p"}},
                              "yaxis": {"title": {"text": "Im p"}}}
    if xrange is not None:
        layout["xaxis"]["range"] = list(xrange)
    if yrange is not None:
        layout["yaxis"]["range"] = list(yrange)
    msg = (f"ρ = {rho_f:.4g}: {verdict}. Stable for ρ in " + (ivs or "no interval"))
    return Frame(traces, message=msg, layout=layout,
                 data={"rhp": rhp, "axis": axis, "roots": roots, "verdict": verdict,
                       "intervals": intervals})
