r"""Chapter 4 (Koryukin 2014): the widget frame functions and the oval figures.

Each ``*_frame`` function maps the widget's parameters to a
:class:`~rootstab_lib.viz.frame.Frame` (pure data); the optimum and the plant are in
:mod:`rootstab_lib.models.three_mass`.

* :func:`oval_curves` — the curves of the (X, q) plane (the paper's Figs. 1–3);
* :func:`t_widget_frame` — a t slider → the oval picture and the optimal abscissa curve;
* :func:`plant_widget_frame` — masses and stiffnesses → the optimal controller and its poles.
* :func:`digits_widget_frame` — digits kept in the optimal controller → its closed-loop poles
  and step response (the fragility of the quadruple pair);
* :func:`chain_schematic` — the labelled schematic of the chain (matplotlib);
* :func:`oval_figure` — the (X, q) plane of the paper's Figs. 2–3 with the candidates
  (matplotlib).

Examples
--------
>>> fr = t_widget_frame(0.24)
>>> fr.data["case"], round(fr.data["x"], 4)
(2, -0.1522)
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from rootstab_lib.chapters._common import axes_or_none
from rootstab_lib.models.three_mass import (
    MaxStabilityResult,
    NormalisedOptimum,
    abscissa_curve,
    check_t,
    max_stability_degree,
    optimal_normalised,
    oval_functions,
    rounded_controller,
    step_response,
    threshold_t0,
)
from rootstab_lib.validation import in_supported_range, integer, positive
from rootstab_lib.viz.frame import Frame, line, markers

__all__ = ["OvalCurves", "WIDGET_LAYOUT", "DIGITS_LAYOUT", "chain_schematic", "digits_widget_frame",
           "oval_curves", "oval_figure", "plant_widget_frame", "t_widget_frame"]


@dataclass(frozen=True)
class OvalCurves:
    """The zero sets of the (X, q) plane for one t (the result of :func:`oval_curves`).

    Each is a list of polylines, (m, 2) arrays of (X, q) points.

    Parameters
    ----------
    O : list of numpy.ndarray
        The oval O(X, q) = 0 (eq. (11) of Koryukin 2014).
    g2 : list of numpy.ndarray
        The hyperbola g₂ = 0 of (14)/(15) (z = x: the ninth root on the vertical).
    g1 : list of numpy.ndarray
        The hyperbola g₁ = 0 of (12).
    h1 : list of numpy.ndarray
        The line h₁ = 4X + 3q − 1 = 0 (z = ∞).

    Examples
    --------
    >>> cur = oval_curves(0.24, n=60)
    >>> line = cur.h1[0]                       # points of 4X + 3q = 1
    >>> bool(abs(4 * line[:, 0] + 3 * line[:, 1] - 1).max() < 1e-12)
    True
    """

    O: list[np.ndarray]
    g2: list[np.ndarray]
    g1: list[np.ndarray]
    h1: list[np.ndarray]


def oval_curves(t: float, *, X_max: float = 0.2, q_max: float = 0.6, n: int = 240
                ) -> OvalCurves:
    r"""Curves of the (X, q) plane for one t (the paper's Figs. 1–3), as lists of polylines.

    Traced by ``contourpy`` (a matplotlib dependency: the ``book`` extra) on an n×n grid of
    the vectorised polynomials of
    :func:`~rootstab_lib.models.three_mass.oval_functions`; linear interpolation between
    grid points, so a curve point is off by about the squared grid step.

    Parameters
    ----------
    t : float
        :math:`t = b/a^2 \in [0, 1/3)`.
    X_max, q_max : float, optional
        The window :math:`[0, X_{max}] \times [0, q_{max}]` (both > 0).
    n : int, default 240
        Grid points per axis (>= 10).

    Returns
    -------
    OvalCurves
        The oval, the two hyperbolas and the line.

    Raises
    ------
    TypeError
        If ``t`` is not a real number.
    ValueError
        If ``t`` is outside [0, 1/3) or not finite, or the window or ``n`` is not positive.

    Examples
    --------
    >>> cur = oval_curves(0.24, n=60)
    >>> len(cur.O) >= 1, cur.O[0].shape[1]
    (True, 2)
    """
    import contourpy

    tv = check_t(t)
    X_max, q_max = positive(X_max, "X_max"), positive(q_max, "q_max")
    n = integer(n, "n", minimum=10, maximum=5000)
    fns = oval_functions()
    Xg, qg = np.meshgrid(np.linspace(0, X_max, n), np.linspace(0, q_max, n))
    out: dict[str, list[np.ndarray]] = {}
    for name in ("O", "g2", "g1", "h1"):
        Z = np.asarray(getattr(fns, name)(Xg, qg, tv), dtype=float) * np.ones_like(Xg)
        gen = contourpy.contour_generator(Xg, qg, Z)
        out[name] = [np.asarray(seg) for seg in gen.lines(0) if len(seg) > 1]
    return OvalCurves(**out)


#: Layout shared by the two chapter-4 widgets: two panels side by side.
WIDGET_LAYOUT: dict[str, Any] = {
    "xaxis": {"domain": [0.0, 0.46], "title": {"text": "X = x²"}, "range": [0, 0.16]},
    "yaxis": {"title": {"text": "q = x² + y²"}, "range": [0.2, 0.5]},
    "xaxis2": {"domain": [0.56, 1.0], "anchor": "y2"},
    "yaxis2": {"anchor": "x2"},
    "height": 480,
}


def _oval_traces(tv: float, opt: NormalisedOptimum | None) -> list[dict[str, Any]]:
    cur = oval_curves(tv, X_max=0.16, q_max=0.5, n=120)
    traces: list[dict[str, Any]] = []
    styles = {"O": ("oval O(X, q) = 0", "#0072B2"), "g2": ("hyperbola g₂ = 0 (z = x)", "#D55E00"),
              "h1": ("line 4X + 3q − 1 = 0", "#009E73")}
    for key, (nm, col) in styles.items():
        xs: list[float] = []
        ys: list[float] = []
        for seg in getattr(cur, key):
            seg = np.round(seg[:: 2 if len(seg) > 40 else 1], 5)  # keep the static twin small
            xs += [*seg[:, 0].tolist(), math.nan]
            ys += [*seg[:, 1].tolist(), math.nan]
        traces.append(line(xs, ys, name=nm, line={"color": col}))
    traces.append(line([0, 0.5], [0, 0.5], name="q = X", line={"color": "#999", "dash": "dot"}))
    if opt is not None:
        traces.append(markers([opt.X], [opt.q], name=f"optimum (case {opt.case})",
                              marker={"size": 11, "color": "black", "symbol": "x"}))
    return traces


def t_widget_frame(t: float) -> Frame:
    r"""Widget: a t slider → the oval picture and the optimal abscissa curve x_opt(t).

    Left: the (X, q) plane (Figs. 2–3) at this t with the optimum; right: the optimal
    normalised abscissa over (0, 1/3), the switch t0 (Theorem 2) and the current t.  The
    optimum is :func:`~rootstab_lib.models.three_mass.optimal_normalised`.

    Parameters
    ----------
    t : float
        :math:`t = b/a^2 \in [0, 1/3)`.

    Returns
    -------
    Frame
        ``data``: ``"t"``, ``"case"`` (1: all nine roots on one vertical, 2: the ninth to the
        left) and the optimum's ``"x"``, ``"y"``, ``"z"``, ``"X"``, ``"q"`` (normalised S
        units).

    Raises
    ------
    TypeError
        If ``t`` is not a real number.
    ValueError
        If ``t`` is outside [0, 1/3) or not finite.

    Examples
    --------
    >>> t_widget_frame(0.1).data["case"]
    1
    """
    tv = check_t(t)
    opt = optimal_normalised(tv)
    ts, xs, _ = abscissa_curve()
    t0 = float(threshold_t0())
    traces = _oval_traces(tv, opt)
    traces.append(line(ts, np.round(xs, 5), name="optimal x(t)", xaxis="x2", yaxis="y2",
                       line={"color": "#0072B2"}))
    traces.append(line([t0, t0], [-0.35, 0.0], name=f"t0 = {t0:.6f}", xaxis="x2", yaxis="y2",
                       line={"color": "#CC79A7", "dash": "dash"}))
    traces.append(markers([tv], [opt.x], name="this t", xaxis="x2", yaxis="y2",
                          marker={"size": 10, "color": "black"}))
    where = "all 9 roots on one vertical" if opt.case == 1 else "ninth root to the left"
    msg = (f"t = {tv:.4f}: case {opt.case} ({where}); x = {opt.x:.4f}, y = {opt.y:.4f}, "
           f"z = {opt.z:.4f}")
    layout = {"xaxis2": {"title": {"text": "t = b/a²"}, "range": [0, 1 / 3]},
              "yaxis2": {"title": {"text": "optimal x (S units)"}, "range": [-0.35, 0.0]}}
    return Frame(traces, msg, layout, data={"t": tv, "case": opt.case, "x": opt.x,
                                            "y": opt.y, "z": opt.z, "X": opt.X, "q": opt.q},
                 title="The oval and the optimal abscissa")


def plant_widget_frame(m1: float = 1.0, m2: float = 1.0, m3: float = 1.0, k1: float = 1.0,
                       k2: float = 1.0, k3: float = 1.0) -> Frame:
    """Widget: masses and stiffnesses → t, the oval and hyperbola, the optimal controller and
    the closed-loop pole map (s-plane: the quadruple pair, the ninth root, the plant's
    open-loop poles ±iω).  The design is
    :func:`~rootstab_lib.models.three_mass.max_stability_degree`.

    Parameters
    ----------
    m1, m2, m3 : float, default 1.0
        Masses (> 0), mass 1 nearest the base.
    k1, k2, k3 : float, default 1.0
        Stiffnesses (> 0); ``k1`` ties mass 1 to the base.

    Returns
    -------
    Frame
        ``data``: ``"t"``, ``"case"``, ``"abscissa"`` (the optimal spectral abscissa, s units)
        and the controller's ``"controller_num"``, ``"controller_den"`` (lists, highest power
        first).

    Raises
    ------
    TypeError
        If a mass or stiffness is not a real number.
    ValueError
        If a mass or stiffness is not finite and positive.

    Examples
    --------
    >>> round(plant_widget_frame().data["abscissa"], 4)
    -0.3402
    """
    m1, m2, m3, k1, k2, k3 = (in_supported_range(positive(v, name), name) for name, v in
                              (("m1", m1), ("m2", m2), ("m3", m3), ("k1", k1), ("k2", k2),
                               ("k3", k3)))
    res = max_stability_degree([m1, m2, m3], [k1, k2, k3])
    opt = res.normalised
    traces = _oval_traces(res.t, opt)
    ol = np.roots(res.plant.denominator)
    traces.append(markers(ol.real, ol.imag, name="plant poles ±iω", xaxis="x2", yaxis="y2",
                          marker={"symbol": "x", "size": 9, "color": "#999"}))
    pr = res.poles
    traces.append(markers(pr[:2].real, pr[:2].imag, name="quadruple pair", xaxis="x2",
                          yaxis="y2", marker={"size": 13, "color": "#D55E00"}))
    traces.append(markers([pr[8].real], [0.0], name="ninth root", xaxis="x2", yaxis="y2",
                          marker={"size": 10, "color": "#009E73"}))
    ymax = float(max(np.abs(ol.imag).max(), abs(pr[0].imag))) * 1.15
    traces.append(line([res.abscissa, res.abscissa], [-ymax, ymax],
                       name="rightmost vertical", xaxis="x2", yaxis="y2",
                       line={"color": "#D55E00", "dash": "dot"}))
    num = ", ".join(f"{v:.4g}" for v in res.controller_num)
    den = ", ".join(f"{v:.4g}" for v in res.controller_den)
    msg = (f"t = {res.t:.4f}, case {res.case}: abscissa {res.abscissa:.4f}; "
           f"C(s) = [{num}] / [{den}]")
    xmin = float(min(pr.real.min(), -0.1)) * 1.3
    layout = {"xaxis2": {"title": {"text": "Re s"}, "range": [xmin, 0.2]},
              "yaxis2": {"title": {"text": "Im s"}, "range": [-ymax, ymax]}}
    return Frame(traces, msg, layout, data={"t": res.t, "case": res.case,
                                            "abscissa": res.abscissa,
                                            "controller_num": res.controller_num.tolist(),
                                            "controller_den": res.controller_den.tolist()},
                 title="Optimal controller and closed-loop poles")


# ----------------------------------------------------------------------------- the schematic
def _spring(ax: Any, x0: float, x1: float, y: float, *, coils: int = 6, amp: float = 0.12,
            color: str = "k") -> Any:
    """A zig-zag spring from (x0, y) to (x1, y); returns its Line2D."""
    lead = 0.15 * (x1 - x0)
    xs = np.linspace(x0 + lead, x1 - lead, 2 * coils + 1)
    ys = y + amp * np.array([0.0] + [(-1) ** k for k in range(2 * coils - 1)] + [0.0])
    (ln,) = ax.plot([x0, *xs, x1], [y, *ys, y], color=color, lw=1.4)
    return ln


def chain_schematic(ax: Any = None) -> tuple[Any, Any]:
    r"""A labelled schematic of the three-mass chain of Koryukin 2014 (eqs. (1)–(2)).

    The fixed base (hatched wall), the springs :math:`k_1` (base–mass 1), :math:`k_2`,
    :math:`k_3`, the masses :math:`m_1, m_2, m_3` (no friction), the **actuator** force
    :math:`u_1` on mass 1, the **sensor** measuring the displacement :math:`x_3` of mass 3
    (the output of :math:`G(s) = x_3/u_1`), and the 3/3 controller :math:`C(s)` of eq. (4)
    closing the loop :math:`u_1 = -C(s)\,x_3` (negative feedback).

    Parameters
    ----------
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure (7.2 × 3.0 in) is made otherwise.

    Returns
    -------
    (Figure, Axes)
        The drawn parts are stored in ``ax.rootstab_parts``, a dict from the part's name
        (``"base"``, ``"k1"``, ``"k2"``, ``"k3"``, ``"m1"``, ``"m2"``, ``"m3"``, ``"actuator"``,
        ``"sensor"``, ``"controller"``) to its label text.

    Raises
    ------
    TypeError
        If ``ax`` is given and is not a matplotlib Axes.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, ax = chain_schematic()
    >>> sorted(ax.rootstab_parts)[:4]
    ['actuator', 'base', 'controller', 'k1']
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch, Rectangle

    if axes_or_none(ax) is None:
        fig, ax = plt.subplots(figsize=(7.2, 3.0))
    else:
        fig = ax.figure
    parts: dict[str, str] = {}
    blue, red, green = "#0072B2", "#D55E00", "#009E73"
    y, w, h = 0.0, 0.9, 0.8          # axis of the chain, mass width and height
    # the base: a hatched wall
    ax.add_patch(Rectangle((-0.35, -0.7), 0.35, 1.4, facecolor="none", edgecolor="k",
                           hatch="///", lw=0))
    ax.plot([0, 0], [-0.7, 0.7], color="k", lw=2)
    ax.text(-0.18, -0.95, "base", ha="center", va="top", fontsize=10)
    parts["base"] = "base"
    x_left = 0.0
    centres = []
    for i in range(3):
        x_mass = x_left + 1.3
        _spring(ax, x_left, x_mass, y)
        label = f"$k_{i + 1}$"
        ax.text((x_left + x_mass) / 2, y + 0.28, label, ha="center", va="bottom", fontsize=12)
        parts[f"k{i + 1}"] = label
        ax.add_patch(FancyBboxPatch((x_mass, y - h / 2), w, h, boxstyle="round,pad=0.02",
                                    facecolor="#DCE9F5", edgecolor=blue, lw=1.5))
        label = f"$m_{i + 1}$"
        ax.text(x_mass + w / 2, y, label, ha="center", va="center", fontsize=13)
        parts[f"m{i + 1}"] = label
        ax.plot([x_mass + 0.1, x_mass + w - 0.1], [y - h / 2 - 0.06] * 2, "o", color="grey",
                ms=5)        # wheels: no friction
        centres.append(x_mass + w / 2)
        x_left = x_mass + w
    ax.plot([-0.35, x_left + 0.9], [y - h / 2 - 0.11] * 2, color="grey", lw=0.8)
    # the actuator: a force u1 on mass 1, from above
    xa = centres[0]
    ax.annotate("", xy=(xa - 0.05, y + h / 2 + 0.05), xytext=(xa - 0.75, y + h / 2 + 0.05),
                arrowprops={"arrowstyle": "-|>", "color": red, "lw": 2.2})
    label = "actuator: force $u_1$"
    ax.text(xa - 0.65, y + h / 2 + 0.2, label, ha="left", va="bottom", color=red,
            fontsize=10)
    parts["actuator"] = label
    # the sensor: the displacement x3 of mass 3
    xs_ = centres[2]
    ax.annotate("", xy=(xs_ + 0.75, y - h / 2 - 0.45), xytext=(xs_, y - h / 2 - 0.45),
                arrowprops={"arrowstyle": "-|>", "color": green, "lw": 1.8})
    ax.plot([xs_, xs_], [y - h / 2 - 0.3, y - h / 2 - 0.6], color=green, lw=1.2)
    label = "sensor: displacement $x_3$"
    ax.text(xs_ + 0.1, y - h / 2 - 0.6, label, ha="center", va="top", color=green,
            fontsize=10)
    parts["sensor"] = label
    # the controller closes the loop u1 = -C(s) x3 (above the chain)
    yc = y + h / 2 + 1.05
    xc = (centres[0] + centres[2]) / 2
    ax.add_patch(FancyBboxPatch((xc - 1.5, yc - 0.25), 3.0, 0.5, boxstyle="round,pad=0.03",
                                facecolor="white", edgecolor="k", lw=1.2, zorder=3))
    label = "3/3 controller $-C(s)$ (4)"
    ax.text(xc, yc, label, ha="center", va="center", fontsize=10, zorder=4)
    parts["controller"] = label
    ax.plot([centres[2] + 0.3, centres[2] + 0.3, xc + 1.32], [y + h / 2, yc, yc],
            color=green, lw=1.2, ls="--")
    ax.annotate("", xy=(xa - 0.75, y + h / 2 + 0.05), xytext=(xc - 1.32, yc),
                arrowprops={"arrowstyle": "-|>", "color": red, "lw": 1.2, "ls": "--",
                            "connectionstyle": "angle,angleA=180,angleB=90,rad=0"})
    ax.set_xlim(-0.5, x_left + 1.0)
    ax.set_ylim(-1.75, yc + 0.45)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.set_title("The three-mass chain: force on mass 1, output the displacement of mass 3",
                 fontsize=11)
    ax.rootstab_parts = parts
    return fig, ax



# ------------------------------------------------------------------ the digits-kept widget
#: Layout of :func:`digits_widget_frame`: the s-plane (left) and the step responses (right).
DIGITS_LAYOUT: dict[str, Any] = {
    "xaxis": {"domain": [0.0, 0.44], "title": {"text": "Re s"}, "range": [-0.7, 0.2]},
    "yaxis": {"title": {"text": "Im s"}, "range": [-1.8, 1.8]},
    "xaxis2": {"domain": [0.56, 1.0], "anchor": "y2", "title": {"text": "time"},
               "range": [0, 100]},
    "yaxis2": {"anchor": "x2", "type": "log", "range": [-12, 1], "exponentformat": "power",
               "title": {"text": "|x₃ − x₃(∞)| after a unit reference step"}},
    "height": 440,
}


@functools.lru_cache(maxsize=1)
def _paper_optimum() -> tuple[MaxStabilityResult, Any]:
    r = max_stability_degree([1, 1, 1], [1, 1, 1])
    ts = np.linspace(0.0, 100.0, 201)
    return r, step_response(r.plant, r.controller_num, r.controller_den, ts)


@functools.lru_cache(maxsize=16)
def _rounded_state(d: int) -> tuple[Any, Any]:
    """The paper's optimal controller rounded to ``d`` digits and its step response: one of
    16 states, cached (the 40-digit closed-loop roots cost ~35 ms, most of a move's time)."""
    r, sr_opt = _paper_optimum()
    rc = rounded_controller(r, d)
    return rc, step_response(r.plant, rc.controller_num, rc.controller_den, sr_opt.t)


def _log_distance(sr: Any) -> list[float]:
    """|y - y(inf)| for a log axis: 4 significant digits, floored at 1e-15, capped at 1e3."""
    dist = np.clip(np.abs(sr.y - sr.final_value), 1e-15, 1e3)
    return [float(f"{v:.4g}") for v in dist]


def digits_widget_frame(digits: int) -> Frame:
    r"""Widget: digits kept in the optimal controller of the paper's plant → what it achieves.

    The controller of :func:`~rootstab_lib.models.three_mass.max_stability_degree` for unit
    masses and stiffnesses, each coefficient rounded to ``digits`` significant digits
    (:func:`~rootstab_lib.models.three_mass.rounded_controller`, 40-digit closed-loop roots):
    left, its closed-loop poles beside the ideal quadruple pair and ninth root (Koryukin &
    Voevoda 2014, item 4.17); right, the distance :math:`|x_3(t) - x_3(\infty)|` after a unit
    reference step (log scale: the decay rate is the abscissa) with the rounded and the
    double-precision controller (:func:`~rootstab_lib.models.three_mass.step_response`).

    Parameters
    ----------
    digits : int
        Significant digits kept, 1 … 16 (a float with an integral value, as a slider gives
        it, is accepted).

    Returns
    -------
    Frame
        ``data``: ``"digits"``, ``"abscissa"`` (achieved), ``"ideal"``, ``"loss"`` (relative
        loss of the degree of stability).

    Raises
    ------
    TypeError
        If ``digits`` is not an integer (or an integral float).
    ValueError
        If ``digits`` is not in 1 … 16.

    Examples
    --------
    >>> fr = digits_widget_frame(4)
    >>> fr.data["abscissa"] > fr.data["ideal"], round(fr.data["ideal"], 4)
    (True, -0.3402)
    """
    if isinstance(digits, float) and digits.is_integer():   # a slider's 4.0
        digits = int(digits)
    d = integer(digits, "digits", minimum=1, maximum=16)
    r, sr_opt = _paper_optimum()
    rc, sr = _rounded_state(d)
    ideal = r.poles
    traces = [
        markers(np.round(ideal.real, 6), np.round(ideal.imag, 6), name="ideal poles",
                marker={"size": 14, "color": "rgba(0,0,0,0)",
                        "line": {"color": "black", "width": 2}}),
        markers(np.round(rc.poles.real, 6), np.round(rc.poles.imag, 6),
                name=f"poles, {d} digits", marker={"size": 8, "color": "#D55E00"}),
        line([rc.abscissa, rc.abscissa], [-1.8, 1.8], name="achieved abscissa",
             line={"color": "#D55E00", "dash": "dot"}),
        line([r.abscissa, r.abscissa], [-1.8, 1.8], name="ideal abscissa",
             line={"color": "black", "dash": "dash"}),
        line(sr_opt.t, _log_distance(sr_opt), name="optimal controller", xaxis="x2",
             yaxis="y2", line={"color": "black"}),
        line(sr.t, _log_distance(sr), name=f"{d} digits", xaxis="x2", yaxis="y2",
             line={"color": "#D55E00", "dash": "dash"}),
    ]
    verdict = "unstable" if rc.abscissa >= 0 else f"loses {100 * rc.loss:.1f} %"
    msg = (f"{d} digits: abscissa {rc.abscissa:.4f} vs ideal {r.abscissa:.4f} ({verdict} of "
           f"the degree of stability)")
    return Frame(traces, msg, {}, data={"digits": d, "abscissa": rc.abscissa,
                                        "ideal": r.abscissa, "loss": rc.loss},
                 title="Digits kept in the optimal controller")


# ------------------------------------------------------------------ the oval figure
def oval_figure(t: float, ax: Any = None) -> tuple[Any, Any, NormalisedOptimum]:
    r"""The (X, q) plane of the paper's Figs. 2–3 for one t, with every candidate optimum.

    Draws the oval O(X, q) = 0 (11), the hyperbola g₂ = 0 (14)/(15), the line h₁ = 0 and the
    diagonal q = X, and marks the candidates of
    :func:`~rootstab_lib.models.three_mass.candidates`: circles for vertical tangents
    (O = O_q = 0, (16)), squares for intersections with the hyperbola (O = g₂ = 0, (15));
    **filled black** if admissible (q > X, h₁ > 0, g₂ ≤ 0), **open** if not; a cross on the
    optimum of :func:`~rootstab_lib.models.three_mass.optimal_normalised`.

    Parameters
    ----------
    t : float
        :math:`t = b/a^2 \in [0, 1/3)`.
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure (5.5 × 4.2 in) is made otherwise.

    Returns
    -------
    (Figure, Axes, NormalisedOptimum)
        The figure, the axes and the optimum drawn.

    Raises
    ------
    TypeError
        If ``t`` is not a real number or ``ax`` is not a matplotlib Axes.
    ValueError
        If ``t`` is outside [0, 1/3) or not finite.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, ax, o = oval_figure(0.24)
    >>> o.case, len(ax.get_legend_handles_labels()[1]) >= 6
    (2, True)
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    import matplotlib.pyplot as plt

    from rootstab_lib.viz import COLORS

    tv = check_t(t)
    if axes_or_none(ax) is None:
        fig, ax = plt.subplots(figsize=(5.5, 4.2))
    else:
        fig = ax.figure
    fns = oval_functions()
    Xg, qg = np.meshgrid(np.linspace(0, 0.16, 400), np.linspace(0.2, 0.56, 400))
    ax.contour(Xg, qg, fns.O(Xg, qg, tv), [0], colors=[COLORS[0]], linewidths=2)
    ax.contour(Xg, qg, fns.g2(Xg, qg, tv), [0], colors=[COLORS[1]])
    ax.contour(Xg, qg, fns.h1(Xg, qg, tv) * np.ones_like(Xg), [0], colors=[COLORS[2]])
    ax.plot([0, 0.5], [0, 0.5], ":", color="grey")
    o = optimal_normalised(tv)
    for c in o.candidates:
        ax.plot(c.X, c.q, "o" if c.kind == "A" else "s", ms=7, mec="k",
                mfc="k" if c.feasible else "none")
    ax.plot(o.X, o.q, "x", color=COLORS[3], ms=13, mew=2.5)
    for lab, col, ls in (("oval O = 0", COLORS[0], "-"),
                         ("hyperbola g₂ = 0 (z = x)", COLORS[1], "-"),
                         ("line h₁ = 0 (z = ∞)", COLORS[2], "-"), ("q = X", "grey", ":")):
        ax.plot([], [], ls, color=col, label=lab)
    ax.plot([], [], "o", mec="k", mfc="k", label="vertical tangent (16), admissible")
    ax.plot([], [], "o", mec="k", mfc="none", label="vertical tangent (16), not admissible")
    ax.plot([], [], "s", mec="k", mfc="k", label="on g₂ = 0 (15), admissible")
    ax.plot([], [], "s", mec="k", mfc="none", label="on g₂ = 0 (15), not admissible")
    ax.plot([], [], "x", color=COLORS[3], ms=10, mew=2, label=f"optimum (case {o.case})")
    ax.set_xlim(0, 0.16)
    ax.set_ylim(0.2, 0.56)
    ax.set_xlabel("X = x²")
    ax.set_ylabel("q = x² + y²")
    return fig, ax, o
