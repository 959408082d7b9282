"""Widget front ends: one pattern for the whole book.

Every widget of the book has three parts:

1. a **pure function** ``compute(**params) -> Frame`` in the library (the chapters' frame
   functions live in :mod:`rootstab_lib.chapters`; :class:`~rootstab_lib.viz.frame.Frame` and
   its trace builders in :mod:`rootstab_lib.viz.frame`), which computes the data of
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
>>> from rootstab_lib.viz.frame import Frame, line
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

import contextlib
import copy
import functools
import hashlib
import html
import json
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go
import plotly.io as pio

from rootstab_lib.viz.frame import Frame

__all__ = [
    "HTML_NOTE_LIVE",
    "NOTATION",
    "PARAMETER_ERRORS",
    "animation_html",
    "busy",
    "figure",
    "live",
    "progress",
    "safe_compute",
    "show",
    "static_slider",
]

#: Errors that mean "these parameters are invalid or singular", not "the code is wrong".
PARAMETER_ERRORS: tuple[type[BaseException], ...] = (
    ValueError,
    ArithmeticError,
    np.linalg.LinAlgError,
)

#: The note shown under every live widget.
HTML_NOTE_LIVE = (
    "Live widget (needs a running Jupyter kernel; in the static page only its initial state is "
    "shown — use the kernel-free twin below it)."
)

#: Parameter names in the book's notation: the default label of a slider or control.
NOTATION: dict[str, str] = {
    "rho": "ρ", "gamma": "γ", "gamma1": "γ₁", "gamma2": "γ₂", "gamma3": "γ₃",
    "sigma_tau": "σ·τ", "sigma_tau_over_j1": "σ·τ/J₁", "j2_over_j1": "J₂/J₁",
    "kappa1": "κ₁", "kappa2": "κ₂", "k1": "k₁", "c2": "c₂", "cls": "class [n; m]",
}

# The legend sits above the plot area (outside it, so it never covers the plot or the slider
# below it); the book's page script moves the title (the message) into a caption that wraps.
_BASE_LAYOUT: dict[str, Any] = {
    "template": "plotly_white",
    "margin": {"l": 60, "r": 20, "t": 70, "b": 50},
    "height": 460,
    "legend": {"orientation": "h", "x": 0, "xanchor": "left", "y": 1.02, "yanchor": "bottom"},
    "title": {"y": 0.99, "yanchor": "top", "font": {"size": 13}},
}


def _notation(name: str) -> str:
    return NOTATION.get(name, name)


def safe_compute(compute: Callable[..., Frame], /, **params: Any) -> Frame:
    """Call ``compute(**params)``; turn a parameter error into a frame with a message.

    Only the errors in :data:`PARAMETER_ERRORS` are caught: they mean the parameters are
    invalid, singular or at an extreme where the quantity does not exist.  The message starts
    with "⚠" and repeats the error text, which by the library's convention names the argument.
    Any other exception is a bug and propagates.

    Parameters
    ----------
    compute : callable
        The widget's pure function, returning a :class:`Frame`.
    **params
        Its keyword arguments.

    Returns
    -------
    Frame
        ``compute``'s frame, or an empty frame whose message is ``"⚠ <error text>"``.

    Raises
    ------
    TypeError
        If ``compute`` returns something other than a :class:`Frame`.

    Examples
    --------
    >>> def compute(a):
    ...     if a < 0:
    ...         raise ValueError("a: must be >= 0")
    ...     return Frame(message=f"a = {a}")
    >>> safe_compute(compute, a=1).message, safe_compute(compute, a=-1).message
    ('a = 1', '⚠ a: must be >= 0')
    """
    try:
        frame = compute(**params)
    except PARAMETER_ERRORS as exc:
        return Frame([], message=f"⚠ {exc}")
    if not isinstance(frame, Frame):
        raise TypeError(f"compute: must return a Frame, got {type(frame).__name__}")
    return frame


def figure(frame: Frame, layout: Mapping[str, Any] | None = None) -> go.Figure:
    """A plotly figure of one frame, in the widgets' base layout.

    Parameters
    ----------
    frame : Frame
        Traces, message (the title, HTML-escaped) and the frame's own layout entries.
    layout : mapping, optional
        Layout entries applied before the frame's own.

    Returns
    -------
    plotly.graph_objects.Figure
        Display it with :func:`show`.

    Raises
    ------
    ValueError
        If a trace or layout entry is not valid plotly (raised by plotly).

    Examples
    --------
    >>> from rootstab_lib.viz.frame import line
    >>> fig = figure(Frame([line([0, 1], [0, 1])], message="a < b"), {"height": 300})
    >>> fig.layout.title.text, fig.layout.height
    ('a &lt; b', 300)
    """
    fig = go.Figure(data=frame.traces)
    fig.update_layout(_BASE_LAYOUT)
    if layout:
        fig.update_layout(dict(layout))
    if frame.layout:
        fig.update_layout(frame.layout)
    fig.update_layout(title={"text": html.escape(frame.message) if frame.message else ""})
    if frame.title:
        fig.update_layout(meta={"rootstab": {"title": html.escape(frame.title)}})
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
    title: str | None = None,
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
        Slider label (default: ``param`` in the book's notation, :data:`NOTATION`).
    title : str, optional
        A short fixed title (default: the initial frame's ``title``); the frames' messages, the
        verdicts, are the figure's title in Jupyter and a caption under it in the book.

    Returns
    -------
    plotly.graph_objects.Figure
        Display it with :func:`show`.

    Raises
    ------
    TypeError
        If ``param`` is not a non-empty string.
    ValueError
        If ``values`` is empty, ``param`` is also in ``fixed`` or ``initial`` is not one of
        ``values``.

    Notes
    -----
    All frames' traces are stored in one figure; a slider step sets the ``visible`` mask and
    the title (the frame's message).  This uses only plotly.js's built-in ``update`` method,
    so it works in a static page.

    Examples
    --------
    >>> from rootstab_lib.viz.frame import line
    >>> fig = static_slider(lambda a: Frame([line([0, 1], [0, a])], f"a = {a}"), "a", [1, 2])
    >>> [s.label for s in fig.layout.sliders[0].steps], fig.layout.title.text
    (['1', '2'], 'a = 2')
    """
    if not isinstance(param, str) or not param:
        raise TypeError(f"param: must be a non-empty string, got {param!r}")
    values = list(values)
    if not values:
        raise ValueError("values: must not be empty")
    fixed = dict(fixed or {})
    if param in fixed:
        raise ValueError(f"fixed: holds the slider parameter {param!r}")
    if initial is None:
        i0 = len(values) // 2
    else:
        try:
            i0 = values.index(initial)
        except ValueError:
            raise ValueError(f"initial: {initial!r} is not one of values") from None
    frames = [safe_compute(compute, **fixed, **{param: v}) for v in values]
    short = title if title is not None else frames[i0].title
    fig = figure(Frame([], frames[i0].message, frames[i0].layout, title=short), layout)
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
        "currentvalue": {"prefix": f"{label or _notation(param)} = "},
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
        / ``(min, max, step, value)`` tuple for a float slider (an integer slider if all are
        ``int``), or a list of options.
    fixed : mapping, optional
        Parameters passed unchanged.
    layout : mapping, optional
        Figure layout shared by all states.

    Returns
    -------
    ipywidgets.VBox
        The controls, a note, and an output area showing the figure and the message.

    Raises
    ------
    TypeError
        If a control is neither a widget, a 3- or 4-tuple nor a list of options.

    Examples
    --------
    >>> import contextlib, io
    >>> from rootstab_lib.viz.frame import line
    >>> with contextlib.redirect_stdout(io.StringIO()):  # no kernel here: drop the terminal echo
    ...     box = live(lambda a: Frame([line([0, 1], [0, a])], f"a = {a:g}"),
    ...                {"a": (0.0, 2.0, 0.1)})
    >>> type(box).__name__, box.children[0].value
    ('VBox', 1.0)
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
            if all(isinstance(v, int) and not isinstance(v, bool) for v in spec):
                # an integer parameter gets an IntSlider: a FloatSlider's keyboard steps
                # accumulate round-off (6.000000000000001 seen in JupyterLab for step 1)
                ctrl[name] = W.IntSlider(value=value, min=lo, max=hi, step=step,
                                         description=_notation(name), continuous_update=False)
            else:
                ctrl[name] = W.FloatSlider(value=value, min=lo, max=hi, step=step,
                                           description=_notation(name),
                                           continuous_update=False, readout_format=".4g")
        elif isinstance(spec, list):
            ctrl[name] = W.Dropdown(options=spec, description=_notation(name))
        else:
            raise TypeError(f"controls[{name!r}]: must be a widget, a (min, max, step) tuple or a "
                            f"list of options, got {spec!r}")
    # The figure is drawn twice over: an Output holding the figure's mime bundle (what a
    # kernel-less client stores: nbclient, nbval, the stored widget state of a trusted notebook)
    # and a small anywidget view that, once it has drawn in a browser, takes over — its updates
    # are a ``Plotly.react`` of the existing plot, which redraws only what changed, instead of
    # a new plot built from scratch for every move of a control.
    out = W.Output()
    out.add_class("rootstab-live-initial")
    note = W.HTML(f"<small>{html.escape(HTML_NOTE_LIVE)}</small>")
    plot = _live_plot_class()()
    box = W.VBox([*ctrl.values(), note, plot, out])
    box.add_class("rootstab-live")
    view = {"plot": plot, "restarts": 0}

    def update(moved: bool, **params: Any) -> None:
        # Replace the Output widget's outputs directly rather than `with out: clear_output(
        # wait=True); display(...)`: under a headless client (nbclient, nbval, jupyter-book)
        # that capture path intermittently left the client waiting forever for the cell to
        # finish (measured: 3 hangs in 4 runs of chapter 2's third widget, 0 in 4 this way).
        frame = safe_compute(compute, **fixed, **params)
        p = view["plot"]
        if p.drawn:  # a browser shows the plot view: update it only
            p.figure_json = _figure_json(frame, layout)
            return
        if moved and view["restarts"] < _PLOT_VIEW_RESTARTS:
            # A control moved (so a browser shows the widget) but the plot view never drew:
            # in a page busy with Run All, anywidget gives up on a model whose view code has
            # not started within 2 s ("[anywidget] Failed to initialize model", seen for one
            # widget of chapter 1 in two of three loaded runs), and every move would then
            # redraw the Output's figure from scratch (0.4-1 s instead of ~0.15 s). A fresh
            # plot view starts in the now idle page and takes over once it has drawn.
            view["restarts"] += 1
            p = view["plot"] = _live_plot_class()()
            box.children = (*ctrl.values(), note, p, out)
        p.pending = (frame, layout)
        out.outputs = ()
        out.append_display_data(show(figure(frame, layout)))

    # each control calls update directly (not through ipywidgets.interactive_output, whose
    # per-move capture, clear_output and matplotlib flush add to every move's latency)
    def on_move(_change: Any) -> None:
        update(True, **{k: c.value for k, c in ctrl.items()})

    for c in ctrl.values():
        c.observe(on_move, names="value")
    update(False, **{k: c.value for k, c in ctrl.items()})
    return box


#: how often :func:`live` starts a fresh plot view for a widget whose view never drew
_PLOT_VIEW_RESTARTS = 2


def _merge(dst: dict[str, Any], src: Mapping[str, Any], *, free: bool = False,
           ) -> dict[str, Any]:
    """Merge ``src`` into ``dst`` key by key, as ``update_layout`` does (a copy, not a view).

    A string ``title`` is plotly's shorthand for ``{"text": ...}`` (as go.Figure reads it),
    except under ``meta`` (``free``: free-form data that plotly passes through).
    """
    for k, v in src.items():
        if k == "title" and isinstance(v, str) and not free:
            v = {"text": v}
        if isinstance(v, Mapping):
            if not isinstance(dst.get(k), dict):
                dst[k] = {}
            _merge(dst[k], v, free=free or k == "meta")
        else:
            dst[k] = copy.deepcopy(v)
    return dst


@functools.cache
def _template_json() -> str:
    return pio.json.to_json_plotly(pio.templates[_BASE_LAYOUT["template"]].to_plotly_json())


def _figure_json(frame: Frame, layout: Mapping[str, Any] | None = None) -> str:
    """The JSON of ``figure(frame, layout)``, built without plotly's validation (~6x faster).

    A live widget's update runs this on every move of a control: building and validating a
    ``go.Figure`` cost ~70 ms of the ≤150 ms budget. The layouts are merged key by key as
    ``update_layout`` merges them, and the named template is expanded once;
    ``tests/test_viz_frontends.py`` checks the result equals ``figure``'s JSON for the chapters'
    frames.
    """
    lay = _merge({}, _BASE_LAYOUT)
    lay["template"] = json.loads(_template_json())
    if layout:
        _merge(lay, layout)
    if frame.layout:
        _merge(lay, frame.layout)
    _merge(lay, {"title": {"text": html.escape(frame.message) if frame.message else ""}})
    if frame.title:
        _merge(lay, {"meta": {"rootstab": {"title": html.escape(frame.title)}}})
    traces = [_merge({}, tr) if _has_title(tr) else tr for tr in frame.traces]
    return pio.json.to_json_plotly({"data": traces, "layout": lay})


def _has_title(obj: Any) -> bool:
    return isinstance(obj, Mapping) and any(
        k == "title" or _has_title(v) for k, v in obj.items() if isinstance(v, Mapping)
        or k == "title")


@functools.cache
def _plotly_js() -> str:
    """plotly.js as shipped by the installed plotly package (the version JupyterLab draws)."""
    from importlib.resources import files

    return (files("plotly") / "package_data" / "plotly.min.js").read_text(encoding="utf-8")


#: The live plot's browser side (anywidget ESM). plotly.js is not a global in JupyterLab, and
#: sending it in a synced trait would store 4.8 MB in every notebook's widget state: so the
#: first view of a page asks its kernel for it with a custom message (never stored) and
#: evaluates it once per page; later views reuse ``window.Plotly``. A view rendered from stored
#: state (no kernel object behind it) gets no answer and stays empty, leaving the Output's
#: stored figure visible.
_LIVE_PLOT_ESM = r"""
const CONFIG = {responsive: true, displaylogo: false, typesetMath: false};
function ensurePlotly(model) {
  const g = window;
  if (g.Plotly) return Promise.resolve(g.Plotly);
  return new Promise((resolve) => {
    const onMsg = (msg) => {
      if (msg && msg.type === 'plotly-js' && !g.Plotly) {
        const define = g.define;  // a UMD bundle must not see an AMD loader: it sets g.Plotly
        g.define = undefined;
        try { (0, eval)(msg.source); } finally { g.define = define; }
      }
      if (g.Plotly) { model.off('msg:custom', onMsg); clearInterval(timer); resolve(g.Plotly); }
    };
    model.on('msg:custom', onMsg);
    const ask = () => {
      if (g.Plotly) return onMsg(null);
      const now = Date.now();
      if (!g.__rootstabPlotlyAsked || now - g.__rootstabPlotlyAsked > 4000) {
        g.__rootstabPlotlyAsked = now;
        model.send({type: 'plotly?'});
      }
    };
    const timer = setInterval(ask, 500);
    ask();
  });
}
export default {
  async render({model, el}) {
    const div = document.createElement('div');
    div.style.width = '100%';
    el.appendChild(div);
    let queue = Promise.resolve(), drawn = false, prev = null;
    // Plotly.react compares data arrays by reference: give it the previous trace objects (and
    // template) where the new state's are equal, so that it recomputes only the changed traces
    const reuse = (f) => {
      const texts = f.data.map(t => JSON.stringify(t));
      const lay = f.layout || {};
      const tpl = JSON.stringify(lay.template);
      if (prev) {
        f.data = f.data.map((t, i) => (prev.texts[i] === texts[i] ? prev.data[i] : t));
        if (prev.tpl === tpl) lay.template = prev.template;
      }
      prev = {texts, data: f.data, tpl, template: lay.template};
      return f;
    };
    const hideInitial = () => {  // the plot view shows the figure now: hide the Output's copy
      const box = el.closest('.rootstab-live');
      const copies = box ? box.querySelectorAll('.rootstab-live-initial') : [];
      for (const e of copies) e.style.display = 'none';
      model.set('drawn', true);
      model.save_changes();
    };
    // performance marks (the JupyterLab test reads them to split a move's latency into the
    // round trip to the kernel and the redraw)
    const mark = (name) => { try { performance.mark(name); } catch (e) { /* no marks */ } };
    const draw = () => {
      mark('rootstab-figure-received');
      queue = queue.then(() => {
        const text = model.get('figure_json');  // the newest state: a burst of moves draws once
        if (!window.Plotly || !text) return;
        const f = reuse(JSON.parse(text));
        return window.Plotly.react(div, f.data, f.layout || {}, CONFIG).then(() => {
          mark('rootstab-figure-drawn');
          if (!drawn) { drawn = true; hideInitial(); }
        });
      }).catch((e) => {
        // one failed draw must not stop the next ones (a rejected queue would skip them all)
        prev = null;
        console.error('rootstab live plot: draw failed', e);
      });
    };
    model.on('change:figure_json', draw);
    await ensurePlotly(model);
    model.send({type: 'figure?'});
    draw();
    return () => {
      model.off('change:figure_json', draw);
      if (window.Plotly) window.Plotly.purge(div);
    };
  }
};
"""


@functools.cache
def _live_plot_class() -> type:
    """The anywidget class of :func:`live`'s plot view (anywidget is imported on first use)."""
    import anywidget
    import traitlets

    class LivePlot(anywidget.AnyWidget):
        _esm = _LIVE_PLOT_ESM
        figure_json = traitlets.Unicode("").tag(sync=True)
        drawn = traitlets.Bool(False).tag(sync=True)

        def __init__(self) -> None:
            super().__init__()
            self.pending: tuple[Frame, Mapping[str, Any] | None] | None = None
            self.on_msg(self._on_msg)

        def _on_msg(self, _widget: Any, content: Any, _buffers: Any) -> None:
            kind = content.get("type") if isinstance(content, dict) else None
            if kind == "plotly?":
                self.send({"type": "plotly-js", "source": _plotly_js()})
            elif kind == "figure?" and self.pending is not None:
                self.figure_json = _figure_json(*self.pending)

    return LivePlot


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
    """Wrap a plotly figure for display in Jupyter *and* in the static book (no CDN).

    The returned object's mime bundle holds the plotly JSON (rendered by JupyterLab) and an
    HTML ``<div>`` with a deterministic id (a hash of the figure) drawn by the ``Plotly``
    object the book serves once from its static files.

    Parameters
    ----------
    fig : plotly.graph_objects.Figure
        The figure (:func:`figure`, :func:`static_slider`).

    Returns
    -------
    object
        Displayable (``_repr_mimebundle_``); the last expression of a cell.

    Raises
    ------
    TypeError
        If ``fig`` is not a plotly Figure.

    Examples
    --------
    >>> bundle = show(figure(Frame(message="empty")))._repr_mimebundle_()
    >>> sorted(bundle)
    ['application/vnd.plotly.v1+json', 'text/html', 'text/plain']
    """
    if not isinstance(fig, go.Figure):
        raise TypeError(f"fig: must be a plotly Figure, got {type(fig).__name__}")
    return _PlotlyDisplay(fig)


@contextlib.contextmanager
def busy(message: str) -> Iterator[None]:
    """Tell the reader what a long cell computes, before it computes it.

    A cell that runs for seconds shows its reader a busy kernel and nothing else. Inside
    ``with busy("Checking Table 1 …"):`` the cell shows "⏳ Checking Table 1 …" at once, before
    the block runs. The line stays (a deterministic text output, so the stored and the fresh
    outputs agree: nbval does not apply ``clear_output``, so the message is not cleared).

    Parameters
    ----------
    message : str
        What is being computed, plain text (e.g. "Checking Table 1: 103 eliminants …").

    Yields
    ------
    None
        The block runs after the message is shown.

    Raises
    ------
    TypeError
        If ``message`` is not a non-empty string.

    Examples
    --------
    >>> import contextlib, io
    >>> with contextlib.redirect_stdout(io.StringIO()) as shown:  # no notebook: plain print
    ...     with busy("summing"):
    ...         total = sum(range(10))
    >>> total, shown.getvalue().strip()
    (45, '⏳ summing')
    """
    from IPython import get_ipython
    from IPython.display import display

    if not isinstance(message, str) or not message:
        raise TypeError(f"message: must be a non-empty string, got {message!r}")
    if get_ipython() is None:  # a plain Python process (IPython's display would print a dict)
        print(f"⏳ {message}", flush=True)
    else:
        display({"text/plain": f"⏳ {message}"}, raw=True)
    yield


class _Bar:
    """The text bar of :func:`progress`: a callable ``bar(done, total)`` that prints blocks."""

    def __init__(self, width: int, write: Callable[[str], None]) -> None:
        self.width, self.write = width, write
        self.done, self.total, self.blocks = 0, None, 0

    def __call__(self, done: int, total: int) -> None:
        from rootstab_lib.validation import integer

        total = integer(total, "total", minimum=1)
        done = integer(done, "done", minimum=0)
        if self.total is not None and total != self.total:
            raise ValueError(f"total: changed from {self.total} to {total} during one bar")
        if not self.done <= done <= total:
            raise ValueError(f"done: must be in [{self.done}, {total}] (got {done})")
        self.done, self.total = done, total
        blocks = self.width * done // total
        if blocks > self.blocks:
            self.write("█" * (blocks - self.blocks))
            self.blocks = blocks

    def close(self) -> None:
        self.write("] " + (f"{self.done}/{self.total}" if self.total else "done") + "\n")


@contextlib.contextmanager
def progress(message: str, *, width: int = 30) -> Iterator[Callable[[int, int], None]]:
    """A text progress bar that grows while a long cell computes (deterministic output).

    ``with progress("Checking Table 1 …") as bar:`` prints "⏳ Checking Table 1 …" and the
    bar's opening ``[`` at once; the block passes ``bar`` as the ``progress`` callback of a
    library loop (e.g. :func:`rootstab_lib.checks.bendrikov1971.check_table1`), which calls
    ``bar(done, total)`` after each step; each call prints the blocks ``█`` gained since the
    last one (flushed, so the reader sees the bar grow); the end of the block prints
    ``] done/total``. The output is a plain text stream that depends only on the number of
    steps (no times, no rates, no ``\\r``, no cleared or updated display), so a fresh
    execution's output equals the stored one once the stream's pieces are joined (as nbval
    and the book's ``nb_merge_streams`` join them)::

        ⏳ Checking Table 1 …
        [██████████████████████████████] 103/103

    Parameters
    ----------
    message : str
        What is being computed, plain text.
    width : int
        Number of blocks of the full bar (1 to 200).

    Yields
    ------
    callable
        ``bar(done, total)``: ``done`` steps of ``total`` finished (``0 <= done <= total``,
        ``done`` never decreasing, ``total`` fixed for the bar; else ``ValueError`` naming
        the argument).

    Raises
    ------
    TypeError
        If ``message`` is not a non-empty string or ``width`` not an integer.
    ValueError
        If ``width`` is outside 1 to 200.

    Examples
    --------
    >>> import contextlib, io
    >>> with contextlib.redirect_stdout(io.StringIO()) as shown:
    ...     with progress("summing", width=4) as bar:
    ...         for i in range(8):
    ...             bar(i + 1, 8)
    >>> print(shown.getvalue(), end="")
    ⏳ summing
    [████] 8/8
    """
    import sys

    from rootstab_lib.validation import integer

    if not isinstance(message, str) or not message:
        raise TypeError(f"message: must be a non-empty string, got {message!r}")
    width = integer(width, "width", minimum=1, maximum=200)

    def write(text: str) -> None:
        sys.stdout.write(text)
        sys.stdout.flush()

    write(f"⏳ {message}\n[")
    bar = _Bar(width, write)
    try:
        yield bar
    finally:
        bar.close()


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
    no network.

    Parameters
    ----------
    anim : matplotlib.animation.Animation
        The animation (its frames are drawn now).
    **kwargs
        Passed to ``anim.to_jshtml`` (``fps``, ``default_mode``...).

    Returns
    -------
    IPython.display.HTML
        The player.

    Raises
    ------
    TypeError
        If ``anim`` has no ``to_jshtml`` method.
    RuntimeError
        If the player still names a network address (a matplotlib change to look at).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from matplotlib.animation import FuncAnimation
    >>> fig, ax = plt.subplots()
    >>> anim = FuncAnimation(fig, lambda i: ax.plot([0, i], [0, 1]), frames=2)
    >>> "maxcdn" in animation_html(anim).data
    False
    >>> plt.close(fig)
    """
    from IPython.display import HTML

    if not hasattr(anim, "to_jshtml"):
        raise TypeError(f"anim: must be a matplotlib Animation, got {type(anim).__name__}")
    html_text = anim.to_jshtml(**kwargs)
    html_text = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html_text)
    for cls, symbol in _FA_ICONS.items():
        html_text = html_text.replace(f'<i class="{cls}"></i>', f"<span>{symbol}</span>")
    if re.search(r"https?://", html_text):
        raise RuntimeError("animation_html: the player still names a network address")
    return HTML(html_text)


