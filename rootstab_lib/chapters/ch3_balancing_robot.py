r"""Chapter 3 (Golubev 2003): the widget frame functions and the drawing of the robot.

Each ``*_frame`` function maps the widget's parameters to a
:class:`~rootstab_lib.viz.frame.Frame` (pure data); the mechanics and the design are in
:mod:`rootstab_lib.models.balancing_robot`.

* :func:`gains_frame` — chosen poles → gains (4.4), closed-loop eigenvalues, a nonlinear run;
* :func:`f_gamma_frame` — the gear function :math:`f(\gamma)` of §1 and its extrema;
* :func:`strip_frame` — the back-EMF coefficient :math:`c_2` → the stabilisable strip (5.14);
* :func:`robustness_frame` — an error in one plant parameter → the closed-loop abscissa of
  both §7 designs (the robustness the paper does not examine);
* :func:`robot_drawing` — coordinates of the robot's parts for the animation (geometry (1.1)).
* :func:`robot_schematic` — the labelled picture of the robot and its coordinates (§1).

Examples
--------
>>> fr = f_gamma_frame(300.0, -10.0)
>>> fr.data["f"], fr.message.startswith("j = 300")
(0.725, True)
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from rootstab_lib.chapters._common import axes_or_none
from rootstab_lib.models.balancing_robot import (
    RobotParams,
    design_poles,
    f_gamma,
    f_gamma_extrema,
    gains_k4_zero,
    linear_model,
    mu_roots,
    parameter_error_abscissa,
    region_coefficients,
    simulate,
    stabilisable_strip,
    voltage_gains,
)
from rootstab_lib.papers.golubev2003 import POLES_SET1_BAR, POLES_SET2
from rootstab_lib.placement import closed_loop_eigenvalues
from rootstab_lib.validation import instance, nonnegative, positive, real_scalar
from rootstab_lib.viz.frame import Frame, line, markers

__all__ = ["GAINS_LAYOUT", "PLANT_PARAMETERS", "ROBUSTNESS_LAYOUT", "RobotDrawing",
           "f_gamma_frame", "gains_frame", "robot_drawing", "robot_schematic",
           "robustness_frame", "strip_frame"]


def _params(params: Any) -> RobotParams:
    return instance(params, RobotParams, "params")


def gains_frame(scale: float = 1.0, spacing: float = 0.01, k4_zero: bool = False,
                tilt_deg: float = 0.1, params: RobotParams | None = None) -> Frame:
    r"""Widget: poles :math:`-s(1 + \delta i)`, i = 0…4 (or their χ-scaled k4 = 0 version) →
    gains, closed-loop eigenvalues of the voltage model, the voltage demand and a nonlinear run.

    ``spacing = 0`` is a 5-fold pole: the Ackermann/companion route of the paper works there.
    The gains are :func:`~rootstab_lib.models.balancing_robot.voltage_gains` (eq. (4.4)) or,
    with ``k4_zero``, :func:`~rootstab_lib.models.balancing_robot.gains_k4_zero` (χ of
    eq. (4.8)); the run is :func:`~rootstab_lib.models.balancing_robot.simulate` (the nonlinear
    (1.5) with the saturated voltage (4.5)) over 15 s from the tilt ``tilt_deg`` at rest,
    plotted as :math:`\alpha/\alpha_0` and :math:`\beta/\alpha_0` (β on its own axis, right),
    so that runs from different tilts share the axes.  The voltage is reported as the demand
    per degree of tilt at rest, :math:`|k_1|\pi/180` V/°, for every design, and as the peak
    :math:`|V|` of the run only when the run recovers (a falling run's :math:`V` grows without
    bound and says nothing about the design).

    Parameters
    ----------
    scale : float, default 1.0
        s > 0, the pole scale (1/s).
    spacing : float, default 0.01
        δ ≥ 0, the relative spacing of the five poles.
    k4_zero : bool, default False
        Rescale the poles by χ so that :math:`k_4 = 0` (no :math:`\dot\beta` feedback).
    tilt_deg : float, default 0.1
        Initial tilt :math:`\alpha_0` of the run (degrees), ``> 0``.
    params : RobotParams, optional
        The robot (default: §7).

    Returns
    -------
    Frame
        ``data``: ``"poles"``, ``"gains"`` (k of (4.4)), ``"eig"`` (closed-loop eigenvalues),
        ``"demand"`` (:math:`|k_1|\pi/180`, V per degree), ``"V_peak"`` (V, the run's peak
        :math:`|V|`; ``None`` unless it recovers), ``"ok"`` (recovered: did not fall,
        :math:`|\alpha|, |\beta| < 0.01` at the end) and ``"chi"`` (float or ``None``).

    Raises
    ------
    TypeError
        If a number is not real, ``k4_zero`` is not a bool or ``params`` not a RobotParams.
    ValueError
        If ``scale <= 0``, ``spacing < 0``, ``tilt_deg <= 0``, a number is not finite, or χ
        does not exist for these poles (criterion (4.6)).

    Examples
    --------
    >>> fr = gains_frame(1.0, 0.01)                        # §7 set 2, from 0.1°
    >>> bool(fr.data["ok"]), np.round(fr.data["gains"], 2), round(fr.data["demand"], 2)
    (True, array([-64.02,   4.5 , -14.37,   0.53,  -0.95]), 1.12)
    >>> gains_frame(1.0, 0.01, tilt_deg=0.5).data["V_peak"] is None     # falls
    True
    """
    p = RobotParams() if params is None else _params(params)
    poles = design_poles(scale, spacing)
    if not isinstance(k4_zero, (bool, np.bool_)):
        raise TypeError("k4_zero: must be a bool")
    tilt_deg = positive(tilt_deg, "tilt_deg")
    alpha0 = math.radians(tilt_deg)
    x = None
    if k4_zero:
        x, poles, k = gains_k4_zero(p, poles)
    else:
        k = voltage_gains(p, poles)
    A, B = linear_model(p, "voltage")
    ev = closed_loop_eigenvalues(A, B, -k.reshape(1, 5))
    r = simulate(p, k, {"alpha": alpha0}, 15.0, rtol=1e-6, atol=1e-8)
    ok = bool((not r.fell) and max(abs(r.alpha[-1]), abs(r.beta[-1])) < 1e-2)
    demand = abs(float(k[0])) * math.pi / 180
    Vpeak = float(np.max(np.abs(r.V))) if ok else None
    traces = [
        markers(poles, np.zeros(5), name="chosen poles",
                marker={"size": 12, "symbol": "circle-open"}),
        markers(ev.real, ev.imag, name="eig(A + B k)", marker={"size": 6}),
        line(r.t, r.alpha / alpha0, name="α/α0 (left)", xaxis="x2", yaxis="y2"),
        line(r.t, r.beta / alpha0, name="β/α0 (right)", xaxis="x2", yaxis="y3",
             line={"dash": "dot"}),
    ]
    verdict = (f"recovers; peak |V| = {Vpeak:.3g} V" if ok else
               f"FALLS at t = {r.t[-1]:.2g} s" if r.fell else "does not settle in 15 s")
    kshow = np.where(np.abs(k) < 1e-9 * np.max(np.abs(k)), 0.0, k)   # k4 = 0 up to round-off
    msg = (f"k = ({kshow[0]:.3g}, {kshow[1]:.3g}, {kshow[2]:.3g}, {kshow[3]:.3g}, "
           f"{kshow[4]:.3g})"
           + (f", χ = {x:.3f}" if x is not None else "")
           + f"; demand {demand:.3g} V per degree of tilt (u0 = {p.u0:g} V); "
           + f"α0 = {tilt_deg:.3g}°: " + verdict)
    return Frame(traces=traces, message=msg, title="Poles, gains and the motion",
                 data={"poles": poles, "gains": k, "eig": ev, "demand": demand,
                       "V_peak": Vpeak, "ok": ok, "chi": x})


#: Layout of :func:`gains_frame`: poles (left) and the nonlinear run (right), α/α0 on the
#: left axis, β/α0 on the right one, the legend above the plots (clear of the slider).
GAINS_LAYOUT: dict[str, Any] = {
    "xaxis": {"domain": [0, 0.38], "title": {"text": "Re λ"}},
    "yaxis": {"title": {"text": "Im λ"}, "range": [-1, 1]},
    "xaxis2": {"domain": [0.52, 0.88], "title": {"text": "t, s"}, "anchor": "y2"},
    "yaxis2": {"anchor": "x2", "title": {"text": "α/α0"}, "range": [-3, 1.5]},
    "yaxis3": {"anchor": "x2", "overlaying": "y2", "side": "right", "showgrid": False,
               "title": {"text": "β/α0"}, "range": [-40, 20], "dtick": 10},
    "legend": {"orientation": "h", "x": 0, "y": 1.02, "xanchor": "left", "yanchor": "bottom",
               "font": {"size": 10}},
    "title": {"font": {"size": 12}},
}


def f_gamma_frame(j: float = 300.0, gamma: float = -10.0) -> Frame:
    r"""Widget: :math:`f(\gamma)` for :math:`j = J_m/J_u`, its zero, extrema and the chosen γ.

    The abscissa is :math:`\operatorname{asinh}\gamma` (linear near 0, logarithmic far out),
    labelled in γ.  The extrema are
    :func:`~rootstab_lib.models.balancing_robot.f_gamma_extrema` (§1 of Golubev 2003).

    Parameters
    ----------
    j : float, default 300.0
        :math:`j = J_m/J_u > 0`.
    gamma : float, default -10.0
        The chosen gear ratio γ.

    Returns
    -------
    Frame
        ``data``: the extrema (``"gamma_star"``, ``"gamma1"``, ``"gamma2"``, ``"fmin"``,
        ``"fmax"``) and ``"f"`` = f(γ).

    Raises
    ------
    TypeError
        If ``j`` or ``gamma`` is not a real number.
    ValueError
        If ``j <= 0`` or a value is not finite.

    Examples
    --------
    >>> f_gamma_frame(300.0, -10.0).data["f"]
    0.725
    """
    j = real_scalar(j, "j")
    gamma = real_scalar(gamma, "gamma")
    j = positive(j, "j")  # J_m / J_u
    ex = f_gamma_extrema(j)
    span = max(10 * abs(ex.gamma1), 10.0)
    xs = np.linspace(-math.asinh(span), math.asinh(span), 301)
    gs = np.sinh(xs)
    fs = f_gamma(gs, j)
    pts = [("γ*", ex.gamma_star, 0.0), ("γ1 (min)", ex.gamma1, ex.fmin),
           ("γ2 (max)", ex.gamma2, ex.fmax)]
    traces = [line(xs, fs, name="f(γ)")]
    for name, gv, fv in pts:
        traces.append(markers([math.asinh(gv)], [fv], name=f"{name} = {gv:.4g}"))
    fg = f_gamma(gamma, j)
    traces.append(markers([math.asinh(gamma)], [fg], name=f"γ = {gamma:g}",
                          marker={"size": 12, "symbol": "x"}))
    ticks = [v for v in (-1e4, -1e3, -100, -10, -1, 0, 1, 10, 100, 1e3, 1e4) if abs(v) <= span]
    msg = (f"j = {j:.4g}: f(γ) = {fg:.4g}; min f = {ex.fmin:.4g} at γ1 = {ex.gamma1:.4g}, "
           f"max f = {ex.fmax:.4g} at γ2 = {ex.gamma2:.4g}")
    if abs(j + gamma) < 1e-12 * max(1.0, j):
        msg += " — γ = γ*: the flywheel has no effect on α, β"
    layout = {"xaxis": {"tickvals": [math.asinh(v) for v in ticks],
                        "ticktext": [f"{v:g}" for v in ticks],
                        "title": {"text": "γ (asinh scale)"}},
              "yaxis": {"title": {"text": "f(γ)"}}}
    return Frame(traces=traces, message=msg, layout=layout, data={**ex._asdict(), "f": fg},
                 title="f(γ) and its extrema")


def strip_frame(c2: float = 0.76, params: RobotParams | None = None) -> Frame:
    r"""Widget: the back-EMF coefficient :math:`c_2` → the stabilisable strip in the
    :math:`(\alpha, \dot\alpha)` plane at :math:`\beta = \dot\beta = \dot\varphi = 0`.

    Shows the exact strip of the voltage model (:func:`stabilisable_strip`), the corrected
    (5.14) (:func:`region_coefficients`, exact at :math:`c_2 = 0`) and the paper's printed
    §7 values :math:`a_\alpha \approx -3.6` (whose strip does not fit in the window).

    Parameters
    ----------
    c2 : float, default 0.76
        Back-EMF coefficient :math:`c_2 \ge 0` (N·m·s).
    params : RobotParams, optional
        The other parameters (default: §7).

    Returns
    -------
    Frame
        ``data``: ``"w"`` (the strip's normal), ``"s_plus"`` (1/s), ``"max_tilt"`` (rad) of
        :class:`~rootstab_lib.models.balancing_robot.Strip`, and ``"a_alpha"``, ``"a_beta"``
        of the corrected (5.14).

    Raises
    ------
    TypeError
        If ``c2`` is not a real number or ``params`` not a RobotParams.
    ValueError
        If ``c2 < 0`` or not finite.

    Examples
    --------
    >>> round(float(np.degrees(strip_frame(0.0).data["max_tilt"])), 2)   # no back-EMF
    12.35
    """
    base = RobotParams() if params is None else _params(params)
    c2 = real_scalar(c2, "c2")
    c2 = nonnegative(c2, "c2")
    p = base.replace(c2=c2)
    st = stabilisable_strip(p)
    aa, ab = region_coefficients(p)
    _, mu2 = mu_roots(p)
    sq = math.sqrt(mu2)
    al = np.linspace(-0.5, 0.5, 3)
    traces = []
    for sgn in (1, -1):
        # exact: w0 alpha + w2 alpha_dot = ±u0
        ad = (sgn * p.u0 - st.w[0] * al) / st.w[2]
        traces.append(line(al, ad, name="exact strip (with back-EMF)" if sgn > 0 else "",
                           line={"color": "#0072B2"}, showlegend=sgn > 0))
        # corrected (5.14): -aa (alpha + alpha_dot/sqrt mu2) = ±u0
        ad2 = (sgn * p.u0 / (-aa) - al) * sq
        traces.append(line(al, ad2, name="corrected (5.14), no back-EMF" if sgn > 0 else "",
                           line={"color": "#D55E00", "dash": "dash"}, showlegend=sgn > 0))
    msg = (f"c2 = {c2:.3g} N·m·s: s+ = {st.s_plus:.4g} 1/s, largest tilt at rest "
           f"|α| < {np.degrees(st.max_tilt):.3g}° (corrected (5.14): "
           f"{np.degrees(p.u0 / abs(aa)):.3g}°; paper's claim: 180°)")
    layout = {"xaxis": {"title": {"text": "α, rad"}, "range": [-0.5, 0.5]},
              "yaxis": {"title": {"text": "α̇, rad/s"}, "range": [-2.0, 2.0]}}
    return Frame(traces=traces, message=msg, layout=layout, title="Stabilisable strip",
                 data={"w": st.w, "s_plus": st.s_plus, "max_tilt": st.max_tilt,
                       "a_alpha": aa, "a_beta": ab})


#: The plant parameters of :func:`robustness_frame` (the fields of the linear voltage model).
PLANT_PARAMETERS: tuple[str, ...] = ("l", "m0", "c1", "J_m", "R", "M", "c2", "J", "a", "m",
                                     "J_u", "J_0", "gamma", "g")


def _stable_interval(p: RobotParams, k: np.ndarray, name: str, span: float
                     ) -> tuple[float, float]:
    """The relative errors (lo, hi) around 0 inside which the loop stays stable (±span max)."""
    from scipy.optimize import brentq

    def f(e: float) -> float:
        return float(parameter_error_abscissa(p, k, name, e)[0])

    out = []
    for sgn in (-1.0, 1.0):
        grid = sgn * span * np.linspace(0, 1, 41)[1:]
        vals = parameter_error_abscissa(p, k, name, grid)
        bad = np.flatnonzero(vals >= 0)
        if bad.size == 0:
            out.append(sgn * span)
            continue
        i = bad[0]
        a = 0.0 if i == 0 else float(grid[i - 1])
        out.append(brentq(f, a, float(grid[i]), xtol=1e-7))
    return out[0], out[1]


@functools.lru_cache(maxsize=64)
def _robustness_curves(p: RobotParams, name: str) -> tuple[np.ndarray, tuple]:
    """What :func:`robustness_frame` draws that does not depend on the error: the errors (%)
    of the curves, and for each §7 design its gains, its abscissa on those errors and its
    stable interval (lo, hi) in per cent. Cached: the live widget's moves change only the
    error, so they reuse the curves and the two Brent searches (~100 ms a move before)."""
    ks = (gains_k4_zero(p, POLES_SET1_BAR)[2], voltage_gains(p, POLES_SET2))
    # 21 points keep the static twin light; four more near 0, where set 2's window is narrow
    errs = np.unique(np.r_[np.linspace(-2.0, 2.0, 21), -0.1, -0.05, 0.05, 0.1])
    designs = []
    for k in ks:
        curve = parameter_error_abscissa(p, k, name, errs / 100)
        lo, hi = _stable_interval(p, k, name, 0.02)
        for arr in (k, curve):
            arr.setflags(write=False)  # shared by every later call
        designs.append((k, curve, (100 * lo, 100 * hi)))
    errs.setflags(write=False)
    return errs, tuple(designs)


def robustness_frame(name: str = "c2", error_pct: float = 1.0,
                     params: RobotParams | None = None) -> Frame:
    r"""Widget: the error of one plant parameter → the closed-loop spectral abscissa of the
    two §7 designs, the gains kept (beyond Golubev 2003).

    The designs are §7's set 1 (:func:`~rootstab_lib.models.balancing_robot.gains_k4_zero`
    on :math:`\bar\lambda = -15,\dots,-19`, eq. (4.8)) and set 2
    (:func:`~rootstab_lib.models.balancing_robot.voltage_gains` on :math:`-1,\dots,-1.04`,
    eq. (4.4)), computed for ``params``; the robot has ``name`` off by ``error_pct`` per cent.
    Drawn: :func:`~rootstab_lib.models.balancing_robot.parameter_error_abscissa` for errors
    of −2 … +2 % (set 1 above, set 2 below; positive: unstable; the dashed zero lines are in
    :data:`ROBUSTNESS_LAYOUT`) and the chosen error; the
    message gives both abscissae and the interval of errors that keeps each loop stable
    (its ends found by Brent's method on the abscissa).

    Parameters
    ----------
    name : str, default "c2"
        One of :data:`PLANT_PARAMETERS`.
    error_pct : float, default 1.0
        The relative error of ``name`` (per cent), ``-50 <= error_pct <= 50``.
    params : RobotParams, optional
        The nominal robot (default: §7).

    Returns
    -------
    Frame
        ``data``: ``"abscissa"`` (set 1, set 2 at ``error_pct``), ``"stable_pct"`` (for
        each set the interval (lo, hi) of errors in per cent, within ±2 %, that keep the loop
        stable).

    Raises
    ------
    TypeError
        If ``name`` is not a str, ``error_pct`` not a real number or ``params`` not a
        RobotParams.
    ValueError
        If ``name`` is not a plant parameter or ``error_pct`` is outside [-50, 50].

    Examples
    --------
    >>> fr = robustness_frame("c2", 1.0)                     # set 2 fails with c2 + 1 %
    >>> [bool(a > 0) for a in fr.data["abscissa"]]
    [False, True]
    """
    p = RobotParams() if params is None else _params(params)
    if not isinstance(name, str):
        raise TypeError(f"name: must be a str, got {type(name).__name__}")
    if name not in PLANT_PARAMETERS:
        raise ValueError(f"name: {name!r} is not one of {PLANT_PARAMETERS}")
    error_pct = real_scalar(error_pct, "error_pct")
    if not -50 <= error_pct <= 50:
        raise ValueError(f"error_pct: must be in [-50, 50] %, got {error_pct:g}")
    errs, designs = _robustness_curves(p, name)
    traces, ab, stab = [], [], []
    for j, ((k, curve, lo_hi), col) in enumerate(zip(designs, ("#0072B2", "#D55E00"),
                                                      strict=True)):
        ax = {"xaxis": "x" if j == 0 else "x2", "yaxis": "y" if j == 0 else "y2"}
        a = float(parameter_error_abscissa(p, k, name, error_pct / 100)[0])
        ab.append(a)
        stab.append(lo_hi)
        traces.append(line(errs, curve, name=f"set {j + 1}", line={"color": col}, **ax))
        traces.append(markers([error_pct], [a], name=f"set {j + 1} at {error_pct:+.3g} %",
                              marker={"size": 10, "color": col}, showlegend=False, **ax))

    def verdict(a: float) -> str:
        return "UNSTABLE" if a > 0 else "stable"

    def window(lo: float, hi: float) -> str:
        if lo <= -2 and hi >= 2:
            return "the whole ±2 %"
        return f"{lo:+.2g} … {hi:+.2g} %"

    msg = (f"{name} off by {error_pct:+.3g} %: abscissa set 1 {ab[0]:+.3g} ({verdict(ab[0])}), "
           f"set 2 {ab[1]:+.3g} ({verdict(ab[1])}) 1/s; stable for errors in "
           f"{window(*stab[0])} (set 1), {window(*stab[1])} (set 2)")
    return Frame(traces=traces, message=msg, title="Parameter error → closed-loop abscissa",
                 data={"abscissa": tuple(ab), "stable_pct": tuple(stab)})


#: Layout of :func:`robustness_frame`: set 1 above, set 2 below, fixed ranges, the stability
#: boundary max Re λ = 0 dashed in both.
ROBUSTNESS_LAYOUT: dict[str, Any] = {
    "shapes": [{"type": "line", "xref": xr, "yref": yr, "x0": -2, "x1": 2, "y0": 0, "y1": 0,
                "line": {"color": "#888888", "dash": "dash", "width": 1}}
               for xr, yr in (("x", "y"), ("x2", "y2"))],
    "xaxis": {"domain": [0, 1], "anchor": "y", "range": [-2, 2], "showticklabels": False},
    "yaxis": {"domain": [0.56, 1], "title": {"text": "set 1: max Re λ"}, "range": [-16, 8]},
    "xaxis2": {"domain": [0, 1], "anchor": "y2", "range": [-2, 2],
               "title": {"text": "error of the parameter, %"}},
    "yaxis2": {"domain": [0, 0.44], "title": {"text": "set 2: max Re λ"}, "range": [-1.2, 1.2]},
    "showlegend": False,
    "title": {"font": {"size": 12}},
}


@dataclass(frozen=True)
class RobotDrawing:
    r"""Coordinates (y, z) of the parts of the robot, from the geometry (1.1) of Golubev 2003.

    The result of :func:`robot_drawing`.

    Parameters
    ----------
    G : numpy.ndarray
        Centre of the cylinder, shape (2,).
    R : float
        Radius of the cylinder.
    mark : numpy.ndarray
        A material point of the cylinder's rim (turns with :math:`\psi = \alpha-\beta`).
    board : numpy.ndarray
        End points of the board, shape (2, 2).
    rod : numpy.ndarray
        O' (on the board) and B (the flywheel's axis), shape (2, 2).
    wheel_r : float
        Drawn radius of the flywheel.
    spoke : numpy.ndarray
        B and a point of the flywheel turning with :math:`\alpha+\varphi`, shape (2, 2).

    Examples
    --------
    >>> d = robot_drawing(RobotParams(), 0.0, 0.0, 0.0)
    >>> d.G, d.R
    (array([0. , 0.1]), 0.1)
    """

    G: np.ndarray
    R: float
    mark: np.ndarray
    board: np.ndarray
    rod: np.ndarray
    wheel_r: float
    spoke: np.ndarray


def robot_drawing(params: RobotParams, alpha: float, beta: float, phi: float,
                  board_length: float = 0.6, wheel_radius: float | None = None) -> RobotDrawing:
    r"""Coordinates (y, z) of the parts of the robot for a drawing, from the geometry (1.1).

    The paper gives no board length; ``board_length`` (m) is for the picture only.  The
    flywheel is drawn with its radius of gyration :math:`\sqrt{J_m/m}` (0.1 m in §7) unless
    ``wheel_radius`` is given.  The board touches the cylinder at P; O' is P moved along the
    board by the rolled arc :math:`R\beta` (rolling without slipping), B is at height
    :math:`l` on the normal through O'.

    Parameters
    ----------
    params : RobotParams
        The robot (uses ``R``, ``l``, ``J_m``, ``m``).
    alpha, beta, phi : float
        Tilt of the board, rolling angle of the board on the cylinder, flywheel angle (rad).
    board_length : float, default 0.6
        Drawn length of the board (m).
    wheel_radius : float, optional
        Drawn radius of the flywheel (m).

    Returns
    -------
    RobotDrawing
        The parts' coordinates.

    Raises
    ------
    TypeError
        If ``params`` is not a :class:`~rootstab_lib.models.balancing_robot.RobotParams`, an
        angle is not a real number, or ``ax`` is neither None nor a matplotlib Axes.
    ValueError
        If an angle is not finite.

    Examples
    --------
    >>> robot_drawing(RobotParams(), 0.0, 0.0, 0.0).rod     # O' on top of the cylinder
    array([[0. , 0.1],
           [0. , 1.1]])
    """
    p = _params(params)
    alpha, beta, phi = (real_scalar(v, n) for n, v in (("alpha", alpha), ("beta", beta),
                                                          ("phi", phi)))
    board_length = positive(board_length, "board_length")
    if wheel_radius is not None:
        wheel_radius = positive(wheel_radius, "wheel_radius")
    R = p.R
    psi = alpha - beta
    G = np.array([-R * psi, R])
    nrm = np.array([-math.sin(alpha), math.cos(alpha)])
    tng = np.array([math.cos(alpha), math.sin(alpha)])
    Pc = G + R * nrm
    O = Pc + R * beta * tng
    B = O + p.l * nrm
    r = math.sqrt(p.J_m / p.m) if wheel_radius is None else float(wheel_radius)
    th = alpha + phi
    return RobotDrawing(G=G, R=R, mark=G + R * np.array([-math.sin(psi), math.cos(psi)]),
                        board=np.array([O - board_length / 2 * tng, O + board_length / 2 * tng]),
                        rod=np.array([O, B]), wheel_r=r,
                        spoke=np.array([B, B + r * np.array([-math.sin(th), math.cos(th)])]))


def robot_schematic(params: RobotParams | None = None, alpha: float = 0.2, beta: float = 0.6,
                    phi: float = 0.9, ax: Any = None) -> Any:
    r"""A labelled matplotlib schematic of the robot-equilibrist of Golubev 2003, §1.

    The parts are placed by :func:`robot_drawing` (the geometry (1.1) of Golubev 2003) for the
    robot ``params`` in the configuration ``(alpha, beta, phi)``; the default angles are
    exaggerated so that they can be seen (the §7 motions are a fraction of a degree).  Drawn
    and labelled: the floor, the cylinder (centre G, radius :math:`R`, :math:`m_0, J_0`) with a
    mark of its rotation :math:`\psi = \alpha - \beta`, the board DE with the contact point P
    and the rolled arc :math:`R\beta` from P to O′, the rod O′B normal to the board with the
    centre of mass C of board and rod (:math:`M, J`, height :math:`a`) and the flywheel
    (:math:`m, J_m`, height :math:`l`; the motor rotor :math:`J_u` geared by :math:`\gamma`),
    and the angles: :math:`\alpha` (tilt of the board and rod), :math:`\beta` (rolling of the
    board on the cylinder, seen as the arc PO′ :math:`= R\beta`) and :math:`\varphi` (the
    flywheel's turn relative to the rod).

    Parameters
    ----------
    params : RobotParams, optional
        The robot (default: the §7 parameters, ``RobotParams()``).
    alpha, beta, phi : float, default 0.2, 0.6, 0.9
        The configuration drawn (rad).
    ax : matplotlib.axes.Axes, optional
        Axes to draw into; a new figure is made if omitted.

    Returns
    -------
    matplotlib.axes.Axes
        The axes with the drawing; its ``texts`` are the labels.

    Raises
    ------
    TypeError
        If ``params`` is not a :class:`~rootstab_lib.models.balancing_robot.RobotParams` or an
        angle is not a real number.
    ValueError
        If an angle is not finite.

    Examples
    --------
    >>> ax = robot_schematic()
    >>> labels = {t.get_text().split()[0] for a in (ax, *ax.child_axes) for t in a.texts}
    >>> {"O′", "B", "α", "β", "φ", "P", "G"} <= labels   # β, P, G: in the contact inset
    True
    >>> import matplotlib.pyplot as plt; plt.close(ax.figure)
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Arc, Circle

    axes_or_none(ax)
    p = RobotParams() if params is None else _params(params)
    d = robot_drawing(p, alpha, beta, phi)
    alpha, beta, phi = float(alpha), float(beta), float(phi)
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 5.6))
    R = d.R
    ink, blue, red, green = "#222222", "#0072B2", "#D55E00", "#009E73"
    nrm = np.array([-math.sin(alpha), math.cos(alpha)])
    O, B = d.rod
    G = d.G
    Pc = G + R * nrm
    C = O + p.a * nrm
    span = max(p.l + 2 * d.wheel_r, 1.0)

    def geometry(a):
        a.plot([G[0] - 0.7 * span, G[0] + 0.7 * span], [0, 0], color=ink, lw=1.5)
        a.add_patch(Circle(tuple(G), R, fill=False, color=ink, lw=1.5))
        a.plot(*np.array([G, d.mark]).T, color=ink, lw=1)
        a.plot(*d.board.T, color=blue, lw=3, solid_capstyle="butt")
        a.plot(*d.rod.T, color=ink, lw=2)
        a.plot(*O, "o", color=ink, ms=4)

    def label(a, xy, text, offset=(0.0, 0.0), **kw):
        kw.setdefault("fontsize", 10)
        a.annotate(text, xy=tuple(xy), xytext=offset, textcoords="offset points", **kw)

    geometry(ax)
    # the whole robot
    label(ax, d.board[0], "D", (-12, -4), color=blue)
    label(ax, d.board[1], "E", (4, -4), color=blue)
    label(ax, d.board[1], "board DE", (-40, 8), color=blue)
    ax.plot(*C, "s", color=ink, ms=5)
    label(ax, C, "C: $M$, $J$, height $a$", (8, -2))
    ax.add_patch(Circle(tuple(B), d.wheel_r, fill=False, color=red, lw=2))
    ax.plot(*d.spoke.T, color=red, lw=1.5)
    ax.plot(*B, "o", color=red, ms=4)
    label(ax, B, "B", (8, 6), color=red)
    label(ax, B + d.wheel_r * np.array([0.9, -0.9]),
          "flywheel $m$, $J_m$\nmotor $J_u$, gear $\\gamma$", (6, -14), color=red)
    label(ax, O + 0.3 * p.l * nrm, "rod O′B, $l$", (-62, 0))
    label(ax, O, "O′", (6, -4))
    ra = 0.3 * p.l
    ax.plot([O[0], O[0]], [O[1], O[1] + 1.1 * ra], color="#888888", lw=0.8, ls="--")
    ax.add_patch(Arc(tuple(O), 2 * ra, 2 * ra, theta1=90, theta2=90 + math.degrees(alpha),
                     color=green, lw=1.2))
    label(ax, O + ra * np.array([-math.sin(alpha / 2), math.cos(alpha / 2)]), "α", (-6, 4),
          color=green, fontsize=12)
    rp = 0.6 * d.wheel_r
    ax.plot(*np.array([B, B + 1.3 * d.wheel_r * nrm]).T, color="#888888", lw=0.8, ls="--")
    ax.add_patch(Arc(tuple(B), 2 * rp, 2 * rp, theta1=90 + math.degrees(alpha),
                     theta2=90 + math.degrees(alpha + phi), color=green, lw=1.2))
    tp = alpha + phi / 2
    label(ax, B + rp * np.array([-math.sin(tp), math.cos(tp)]), "φ", (-12, 2), color=green,
          fontsize=12)
    label(ax, G, "cylinder (magnified in the inset)", (14, -24))
    ax.set_aspect("equal")
    ax.set_xlim(G[0] - 0.75 * span, G[0] + 0.75 * span)
    ax.set_ylim(-0.15 * span, max(B[1], O[1]) + d.wheel_r + 0.1 * span)
    ax.set_xlabel("y, m")
    ax.set_ylabel("z, m")
    ax.set_title("The robot-equilibrist (angles exaggerated)")
    # the contact region, magnified
    w = 2.6 * R
    ins = ax.inset_axes([0.02, 0.44, 0.30, 0.50])
    geometry(ins)
    ins.plot(*Pc, "o", color=ink, ms=3)
    label(ins, Pc, "P", (-12, 4), fontsize=9)
    label(ins, O, "O′", (4, 6), fontsize=9)
    label(ins, G, "G", (-12, -4), fontsize=9)
    label(ins, G + R * np.array([0.75, -0.75]), "$R$, $m_0$, $J_0$", (4, -4), fontsize=9)
    mid = (Pc + O) / 2
    label(ins, mid, "$R\\beta$", (-8, 8), color=green, fontsize=9)
    rb = 0.65 * R
    ins.add_patch(Arc(tuple(G), 2 * rb, 2 * rb,
                      theta1=90 + math.degrees(alpha) - math.degrees(beta),
                      theta2=90 + math.degrees(alpha), color=green, lw=1.2))
    tb = alpha - beta / 2
    label(ins, G + rb * np.array([-math.sin(tb), math.cos(tb)]), "β", (-3, -12), color=green,
          fontsize=11)
    ins.set_aspect("equal")
    ins.set_xlim(G[0] - w, G[0] + w)
    ins.set_ylim(-0.3 * R, 5.0 * R)
    ins.set_xticks([])
    ins.set_yticks([])
    ins.set_title("the contact, magnified", fontsize=8)
    return ax
