r"""Chapter 2 (Borovoy 1990): the widget frame functions of the manipulator.

Each function maps the widget's parameters to a :class:`~rootstab_lib.viz.frame.Frame` (pure
data); the mathematics is in :mod:`rootstab_lib.models.manipulator` (slopes
:math:`l_1 \dots l_8`, the crossing values :math:`K_\mp` of eq. (3.2), the stable sets of K).

* :func:`stability_map_frame` — the kind of stable K-set over the (γ1, γ2) plane at fixed γ3;
* :func:`fig3_frame` — Fig. 3 of the paper: :math:`K_+`, :math:`K_-` versus γ2;
* :func:`root_locus_frame` — the root locus of (1.7) as the sensor stiffness K grows.

Examples
--------
>>> stability_map_frame(0.2).data["kinds"][0]
'all'
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rootstab_lib.chapters._common import axes_or_none
from rootstab_lib.models.manipulator import (
    LABEL_TEXT,
    ManipulatorParams,
    Plant,
    characteristic_coefficients,
    classify,
    crossings,
    gains_to_gammas,
    phi_psi,
    ray_kinds,
    slopes,
    stable_K_intervals,
)
from rootstab_lib.rootlocus import RootLocus
from rootstab_lib.validation import integer, positive, real_scalar
from rootstab_lib.viz.frame import Frame, line, markers

__all__ = ["KIND_COLORS", "d_decomposition", "draw_d_decomposition", "fig3_frame",
           "k_plane_figure", "mechanism_schematic", "root_locus_frame", "stability_map_frame"]

#: Colour of each kind of stable set (:data:`rootstab_lib.models.manipulator.LABELS`).
KIND_COLORS = {"none": "#d9d9d9", "all": "#009E73", "all_but_point": "#009E73", "low": "#56B4E9",
           "two": "#0072B2", "high": "#E69F00", "band": "#CC79A7"}


def stability_map_frame(gamma3: float, j2_over_j1: float = 0.5,
                        sigma_tau_over_j1: float = 1.0, ratio_max: float | None = None) -> Frame:
    r"""Widget: the (γ1, γ2) plane (γ1 = 1 normalised, ratio r = τγ2/γ1 vertical) at fixed γ3.

    The stable-set kind is constant on every ray γ2 = rγ1 (all quantities are homogeneous in
    (γ1, γ2)), so the map is a strip of rays: the figure shows the kind as colored bands of
    r and the lines :math:`l_1, l_2, l_5, l_6, l_7, l_8` as rays in the (γ1, γ2) plane.

    Parameters
    ----------
    gamma3 : float
        :math:`\gamma_3 = \kappa_3 > 0` (condition (1.3)).
    j2_over_j1, sigma_tau_over_j1 : float, optional
        The dimensionless plant (:meth:`~rootstab_lib.models.manipulator.Plant.dimensionless`).
    ratio_max : float, optional
        Top of the drawn range of :math:`\tau\gamma_2/\gamma_1` (default 1.3 × the largest of
        :math:`l_5, l_6, l_8`).

    Returns
    -------
    Frame
        ``data``: ``"kinds"`` (labels of
        :data:`~rootstab_lib.models.manipulator.LABELS`, bottom to top), ``"starts"`` (the
        ratio where each band starts) and ``"slopes"`` (dict ``l1`` … ``l8`` → float).

    Raises
    ------
    TypeError
        If ``gamma3`` is not a real number.
    ValueError
        If ``gamma3`` is not finite and positive, or the plant ratios are out of range.

    Examples
    --------
    >>> fr = stability_map_frame(0.2)
    >>> fr.data["kinds"][0]
    'all'
    >>> stability_map_frame(0.0).message
    Traceback (most recent call last):
    ...
    ValueError: gamma3: must be > 0 (condition (1.3))
    """
    gamma3 = real_scalar(gamma3, "gamma3")
    if not gamma3 > 0:
        raise ValueError("gamma3: must be > 0 (condition (1.3))")
    pl = Plant.dimensionless(real_scalar(j2_over_j1, "j2_over_j1"),
                             real_scalar(sigma_tau_over_j1, "sigma_tau_over_j1"))
    if ratio_max is not None:
        ratio_max = positive(ratio_max, "ratio_max")
    sl = {k: float(v) for k, v in slopes(pl, gamma3).as_dict().items()}
    rmax = ratio_max or 1.3 * max(sl["l8"], sl["l6"], sl["l5"], 1e-9)
    traces: list[dict[str, Any]] = []
    kinds: list[str] = []
    starts: list[float] = []
    for lo, hi, lab in ray_kinds(pl, gamma3):     # bands of constant kind, as wedges
        hi = min(hi, rmax)
        if lo >= rmax:
            break
        traces.append({"type": "scatter", "mode": "lines", "x": [0, 1, 1, 0],
                       "y": [0, lo, hi, 0], "fill": "toself", "fillcolor": KIND_COLORS[lab],
                       "line": {"width": 0}, "opacity": 0.55, "name": LABEL_TEXT[lab],
                       "hoverinfo": "name"})
        kinds.append(lab)
        starts.append(lo)
    for name in ("l1", "l2", "l5", "l6", "l7", "l8"):
        traces.append(line([0, 1], [0, sl[name]], name=f"γ2 = {name} γ1",
                           line={"width": 1.5, "dash": "dot" if name in ("l6", "l7") else
                                 "solid"}))
    # the all-K wedge: the bands of kind "all" / "all_but_point" from the γ1 axis upwards
    # (up to l5 for γ3 < L1; up to l2 or l1 above L1, where l5 itself is stable)
    top = 0.0
    for lo, hi, lab in ray_kinds(pl, gamma3):
        if lab not in ("all", "all_but_point") or lo > top:
            break
        top = hi
    line_name = next((k for k, v in sl.items() if abs(v - top) <= 1e-9 * max(1.0, abs(top))),
                     None)
    where_ = f"{line_name}γ1 ({line_name}τ = {top:.3g})" if line_name else f"{top:.3g}γ1"
    msg = (f"γ3 = {gamma3:.3g}: stable for all K>0 below γ2 = {where_}; "
           f"never above l8τ = {sl['l8']:.3g}")
    return Frame(traces, msg, title="Stability map (γ₁, γ₂)",
                 layout={"xaxis": {"title": "γ1 (units with τ = β = J1 = 1)",
                                               "range": [0, 1]},
                                     "yaxis": {"title": "γ2", "range": [0, rmax]}},
                 data={"kinds": kinds, "starts": starts, "slopes": sl})


def fig3_frame(gamma3: float, j2_over_j1: float = 0.5, sigma_tau_over_j1: float = 1.0,
               gamma1: float = 1.0, n: int = 300, normalised: bool = True) -> Frame:
    r"""Widget: Fig. 3 of Borovoy 1990 — :math:`K_+` and :math:`K_-` versus :math:`\gamma_2`.

    Plotted only where the crossing exists (D > 0, B > 0), negative values included (they are
    "no crossing"); the vertical lines mark :math:`l_i\gamma_1`.  With ``normalised`` (the
    default) the axes are :math:`\gamma_2/(l_8\gamma_1)` and :math:`K/K_8`, where
    :math:`K_8 = K_+ = K_-` on :math:`\gamma_2 = l_8\gamma_1` (eq. (5.5)), so that frames for
    different γ3 share the same axes (the two curves always cross at (1, 1)).

    Parameters
    ----------
    gamma3 : float
        :math:`\gamma_3 > 0` (condition (1.3)).
    j2_over_j1, sigma_tau_over_j1 : float, optional
        The dimensionless plant.
    gamma1 : float, default 1.0
        :math:`\gamma_1 > 0`.
    n : int, default 300
        Number of γ2 samples.
    normalised : bool, default True
        Plot :math:`\gamma_2/(l_8\gamma_1)` and :math:`K/K_8` instead of γ2 and K.

    Returns
    -------
    Frame
        ``data``: ``"gamma2"``, ``"K_plus"``, ``"K_minus"`` (arrays; NaN where no crossing),
        ``"slopes"`` (dict) and ``"K8"`` (float).

    Raises
    ------
    TypeError
        If ``gamma3`` or ``gamma1`` is not a real number or ``normalised`` not a bool.
    ValueError
        If ``gamma3`` or ``gamma1`` is not finite and positive.

    Examples
    --------
    >>> fr = fig3_frame(0.1)
    >>> sorted(fr.data)[:3]
    ['K8', 'K_minus', 'K_plus']
    >>> round(fr.data["K8"], 12)
    0.6
    """
    gamma3 = real_scalar(gamma3, "gamma3")
    if not gamma3 > 0:
        raise ValueError("gamma3: must be > 0 (condition (1.3))")
    gamma1 = real_scalar(gamma1, "gamma1")
    if not gamma1 > 0:
        raise ValueError(f"gamma1: must be > 0, got {gamma1!r}")
    if not isinstance(normalised, bool):
        raise TypeError("normalised: must be a bool")
    n = integer(n, "n", minimum=2, maximum=100_000)
    pl = Plant.dimensionless(real_scalar(j2_over_j1, "j2_over_j1"),
                             real_scalar(sigma_tau_over_j1, "sigma_tau_over_j1"))
    sl = {k: float(v) for k, v in slopes(pl, gamma3).as_dict().items()}
    K8 = float(crossings(pl, gamma1, sl["l8"] * gamma1, gamma3).K_plus)
    g2max = 1.25 * max(sl["l8"], sl["l1"], sl["l2"]) * gamma1
    g2 = np.linspace(1e-6, g2max, n)
    c = crossings(pl, gamma1, g2, gamma3)
    ok = (c.D > 0) & (c.B > 0)
    Kp = np.where(ok, c.K_plus, np.nan)
    Km = np.where(ok, c.K_minus, np.nan)
    xs, ys = (1.0 / (sl["l8"] * gamma1), 1.0 / K8) if normalised else (1.0, 1.0)
    top = 3.0 / ys
    yp, ym = Kp.copy(), Km.copy()
    for arr in (yp, ym):                 # break the curves at the poles (z = b2: K -> +-inf)
        arr[np.abs(arr) > 5 * top] = np.nan
    traces = [line(g2 * xs, yp * ys, name="K₊ (z₊ pair crosses to the left)",
                   line={"width": 2}),
              line(g2 * xs, ym * ys, name="K₋ (z₋ pair crosses to the right)",
                   line={"width": 2, "dash": "dash"})]
    for name in ("l1", "l2", "l5", "l6", "l7", "l8"):
        x = sl[name] * gamma1 * xs
        traces.append(line([x, x], [-3, 3] if normalised else [-top, top], name=name,
                           line={"width": 1, "dash": "dot"}))
    msg = f"Fig. 3 at γ3 = {gamma3:.3g}: K± versus γ2 (γ1 = {gamma1:g}; K8 = {K8:.3g})"
    lay = ({"xaxis": {"title": "γ2 / (l8 γ1)", "range": [0, 1.25 * g2max * xs / 1.25]},
            "yaxis": {"title": "K / K8", "range": [-3, 3]}} if normalised else
           {"xaxis": {"title": "γ2", "range": [0, g2max]},
            "yaxis": {"title": "K", "range": [-top, top]}})
    return Frame(traces, msg, layout=lay, title="Fig. 3: K± versus γ₂",
                 data={"gamma2": g2, "K_plus": Kp, "K_minus": Km, "slopes": sl, "K8": K8})


def root_locus_frame(params: ManipulatorParams, kappa1: float, kappa2: float, kappa3: float,
                     K_max: float | None = None, n: int = 200) -> Frame:
    r"""Widget: the root locus of (1.7) as the sensor stiffness (K) grows, at given gains.

    The branches start at the initial points (roots of :math:`\Phi_5`: the double zero and
    (2.1)) and end at the roots of :math:`\Psi_3` or along the two vertical asymptotes; the
    crossings :math:`\pm i\omega` at :math:`K_\mp` are marked.

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters (eq. (1.1)).
    kappa1, kappa2, kappa3 : float
        The gains of the control law (1.2).
    K_max : float, optional
        Largest K drawn (default: 3 × the largest crossing value, at least 1).
    n : int, default 200
        Number of K samples.

    Returns
    -------
    Frame
        ``data``: ``"intervals"`` (list of (low, high) floats: the stable K-set of
        :func:`~rootstab_lib.models.manipulator.stable_K_intervals`) and ``"gammas"``
        (γ1, γ2, γ3) of eq. (1.5).

    Raises
    ------
    ValueError
        If ``kappa3`` gives :math:`\gamma_3 \le 0` or ``kappa1`` gives :math:`\gamma_2 = 0`
        (condition (1.3)), or a gain is not finite.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> fr = root_locus_frame(p, 1.0, 1.0, 0.5)
    >>> fr.data["intervals"]
    [(0.0, inf)]
    """
    g1, g2, g3 = gains_to_gammas(params, kappa1, kappa2, kappa3)
    if K_max is not None:
        K_max = positive(K_max, "K_max")
    n = integer(n, "n", minimum=2, maximum=100_000)
    if not g3 > 0:
        raise ValueError("kappa3: must be > 0 (condition (1.3))")
    if g2 == 0:
        raise ValueError("kappa1: must be nonzero (condition (1.3))")
    pl = params.plant()
    phi, psi = phi_psi(pl, float(g1), float(g2), float(g3))
    iv = stable_K_intervals(pl, float(g1), float(g2), float(g3))
    c = classify(pl, float(g1), float(g2), float(g3))
    ends = [float(v) for v in (c.K_minus, c.K_plus) if np.isfinite(v)]
    Kmax = K_max or 3 * max(ends + [float(np.max(np.abs(phi))) ** 0.5, 1.0])
    Ks = np.concatenate([[0.0], np.geomspace(Kmax * 1e-6, Kmax, n)])
    br = RootLocus(phi, psi, exact=False).branches(Ks)
    traces = [line(br[:, j].real, br[:, j].imag, name=f"branch {j + 1}") for j in
              range(br.shape[1])]
    traces.append(markers(np.real(br[0]), np.imag(br[0]), name="initial points (K=0)",
                          marker={"symbol": "x", "size": 9}))
    zr = np.roots(psi)
    traces.append(markers(zr.real, zr.imag, name="limit points (roots of Ψ3)",
                          marker={"symbol": "circle-open", "size": 9}))
    for lab, Kk in (("K₋", c.K_minus), ("K₊", c.K_plus)):
        if np.isfinite(Kk):
            rts = np.roots(characteristic_coefficients(pl, float(g1), float(g2), float(g3),
                                                       float(Kk)))
            on = rts[np.argsort(np.abs(rts.real))[:2]]
            traces.append(markers(on.real, on.imag, name=f"{lab} = {float(Kk):.4g}",
                                  marker={"size": 10}))
    txt = " ∪ ".join(f"({iv_.lower_float:.4g}, {iv_.upper_float:.4g})" for iv_ in iv) or "∅"
    msg = f"γ1={float(g1):.3g}, γ2={float(g2):.3g}, γ3={float(g3):.3g}: stable for K ∈ {txt}"
    return Frame(traces, msg, title="Root locus in the stiffness K",
                 layout={"xaxis": {"title": "Re λ"}, "yaxis": {"title": "Im λ"}},
                 data={"intervals": [(iv_.lower_float, iv_.upper_float) for iv_ in iv],
                       "gammas": (float(g1), float(g2), float(g3))})


def _spring(x0: float, x1: float, y: float, coils: int = 6, h: float = 0.16
            ) -> tuple[np.ndarray, np.ndarray]:
    """Zigzag polyline of a spring from (x0, y) to (x1, y)."""
    lead = 0.15 * (x1 - x0)
    xs = np.linspace(x0 + lead, x1 - lead, 2 * coils + 1)
    ys = y + h * np.array([0.0] + [(-1) ** i for i in range(2 * coils - 1)] + [0.0])
    return np.concatenate([[x0], xs, [x1]]), np.concatenate([[y], ys, [y]])


def mechanism_schematic(params: ManipulatorParams, ax: Any = None) -> Any:
    r"""The manipulator of Borovoy 1990 drawn: motor, gear, rod, force sensor, end effector.

    A labelled schematic of the mechanism of eqs. (1.1)–(1.2) of Borovoy 1990 with the
    symbols of the equations: the DC motor (rotor inertia :math:`J`, angle φ, torque
    :math:`c_1u`, damping :math:`c_2\dot\varphi`), the gear :math:`x = \rho\varphi`,
    :math:`\rho = r/Z`, with the gear force :math:`F`, the rod (mass :math:`M`, coordinate
    :math:`x`, friction :math:`\theta\dot x`), the force sensor (stiffness ν, deformation ε)
    carrying the end effector (mass :math:`m`), and the amplifier (τ, :math:`k`) closing the
    loop through the control signal :math:`v` of (1.2). The parameters set the drawing: the
    areas of the rod and end-effector blocks are proportional to :math:`M` and :math:`m`
    (their sum fixed), the rotor disc's area to :math:`J`'s share of :math:`J_1`
    (eq. (1.4)), and the numbers of ``params`` are printed beside their symbols.

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters (eq. (1.1)).
    ax : matplotlib.axes.Axes, optional
        Where to draw; default: a new figure of width 9.5 in.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn on. Its axes carry ``ax.texts`` with the labels and
        ``ax.patches`` with the blocks; the blocks are named by their ``gid`` (``"rod"``,
        ``"effector"``, ``"rotor"``, ``"gear"``, ``"motor"``, ``"amplifier"``).

    Raises
    ------
    TypeError
        If ``params`` is not a :class:`~rootstab_lib.models.manipulator.ManipulatorParams`, or
        ``ax`` is neither None nor a matplotlib Axes.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1)
    >>> fig = mechanism_schematic(p)
    >>> sorted(pa.get_gid() for pa in fig.axes[0].patches if pa.get_gid())[:3]
    ['amplifier', 'effector', 'gear']
    """
    if not isinstance(params, ManipulatorParams):
        raise TypeError(f"params: expected ManipulatorParams, got {type(params).__name__}")
    from matplotlib.figure import Figure
    from matplotlib.patches import Circle, FancyArrowPatch, Rectangle

    if axes_or_none(ax) is None:
        fig = Figure(figsize=(9.5, 3.3))
        ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    fig = ax.figure
    M, m, J1 = float(params.M), float(params.m), float(params.J1)
    share_M = M / (M + m)
    area = 4.0                                  # rod block + effector block, fixed total area
    rod_h = 0.7
    rod_w = max(area * share_M / rod_h, 1.6)
    eff_side = min(max(np.sqrt(area * (1 - share_M)), 0.45), 1.5)
    ink, blue, orange, grey = "#222222", "#0072B2", "#D55E00", "#666666"
    fs = 9

    def box(x: float, y: float, w: float, h: float, gid: str, **kw: Any) -> None:
        ax.add_patch(Rectangle((x, y), w, h, gid=gid, lw=1.4, ec=ink, **kw))

    def arrow(p0: tuple[float, float], p1: tuple[float, float], color: str = ink,
              **kw: Any) -> None:
        ax.add_patch(FancyArrowPatch(p0, p1, arrowstyle="-|>", mutation_scale=12, color=color,
                                     lw=1.3, **kw))

    def label(x: float, y: float, s: str, **kw: Any) -> None:
        kw.setdefault("fontsize", fs)
        kw.setdefault("ha", "center")
        kw.setdefault("va", "center")
        ax.text(x, y, s, **kw)

    # ground, rod (a rack) with its friction
    x_rod, y_rod = 3.2, 0.6
    top = y_rod + rod_h
    ax.add_patch(Rectangle((0.8, 0.22), 10.0, 0.1, hatch="////", fc="white", ec=grey, lw=0.6))
    box(x_rod, y_rod, rod_w, rod_h, "rod", fc="#dbe9f6")
    for tx in np.arange(x_rod + 0.08, x_rod + rod_w - 0.08, 0.14):
        ax.plot([tx, tx + 0.07], [top, top + 0.07], color=ink, lw=0.8)
    label(x_rod + rod_w / 2, y_rod + rod_h / 2, f"rod, position $x$\n$M$ = {M:.3g} kg",
          fontsize=fs - 0.5)
    label(x_rod + rod_w / 2, 0.45,
          rf"friction $\theta\dot x$, $\theta$ = {float(params.theta):.3g} N·s/m",
          fontsize=fs - 1.5, color=grey)

    # gear: the pinion on the motor shaft rolls on the rack
    g_r = 0.3
    gx, gy = x_rod + 0.55, top + 0.06 + g_r
    ax.add_patch(Circle((gx, gy), g_r, gid="gear", fc="#f2f2f2", ec=ink, lw=1.4))
    ax.add_patch(Circle((gx, gy), 0.045, fc=ink, ec=ink))
    label(gx + 0.2, gy + g_r + 0.22,
          rf"gear: $x = \rho\varphi$, $\rho = r/Z$ = {float(params.rho):.3g} m/rad", ha="left")
    arrow((gx + 0.02, top + 0.12), (gx + 0.55, top + 0.12), color=orange)
    label(gx + 0.62, top + 0.14, "$F$", color=orange, ha="left", fontsize=fs - 1)

    # motor: housing with the rotor disc (area ~ J / J1), shaft to the gear
    mx, mw, mh = 0.8, 1.9, 1.1
    my = gy - mh / 2
    box(mx, my, mw, mh, "motor", fc="#eeeeee")
    rc = (mx + 0.65, gy)
    r_rot = 0.42 * np.sqrt(max(float(params.J) / J1, 0.03))
    ax.add_patch(Circle(rc, r_rot, gid="rotor", fc="#bbbbbb", ec=ink, lw=1.0))
    ax.plot([rc[0], gx], [gy, gy], color=ink, lw=2.0, zorder=0.5)
    label(mx + 1.35, gy + 0.28, "DC motor", fontsize=fs - 0.5)
    label(mx + 1.35, gy - 0.05, r"$\varphi$", fontsize=fs)
    ax.add_patch(FancyArrowPatch((mx + 1.2, gy - 0.3), (mx + 1.5, gy - 0.3),
                                 connectionstyle="arc3,rad=0.6", arrowstyle="-|>",
                                 mutation_scale=9, color=ink, lw=1.0))
    label(mx + mw / 2, my - 0.2, rf"rotor $J$ = {float(params.J):.3g} kg·m²", fontsize=fs - 1)
    label(mx + mw / 2, my - 0.45, r"torque $c_1u - c_2\dot\varphi$", fontsize=fs - 1)

    # force sensor (stiffness nu, deformation eps) carrying the end effector m
    x_s0 = x_rod + rod_w
    x_s1 = x_s0 + 1.3
    y_s = y_rod + rod_h / 2
    sx, sy = _spring(x_s0, x_s1, y_s)
    ax.plot(sx, sy, color=blue, lw=1.4)
    label((x_s0 + x_s1) / 2, y_s + 0.42, "force sensor", color=blue, fontsize=fs - 0.5)
    label((x_s0 + x_s1) / 2, y_s - 0.4, r"$\nu$, $\varepsilon$", color=blue, fontsize=fs)
    ey = max(y_s, 0.4 + eff_side / 2)
    box(x_s1, ey - eff_side / 2, eff_side, eff_side, "effector", fc="#fde6d3")
    label(x_s1 + eff_side / 2, ey + eff_side / 2 + 0.2, f"end effector\n$m$ = {m:.3g} kg",
          va="bottom", fontsize=fs - 0.5)
    arrow((x_s1, ey + eff_side / 2 + 0.08), (x_s1 + 0.5, ey + eff_side / 2 + 0.08))
    label(x_s1 + 0.55, ey + eff_side / 2 + 0.08, r"$x + \varepsilon$", ha="left",
          fontsize=fs - 1)

    # amplifier and the feedback loop (1.2)
    ay, ah = 2.75, 0.6
    box(mx, ay, mw, ah, "amplifier", fc="#e8f4ea")
    label(mx + mw / 2, ay + ah / 2,
          f"amplifier\n$\\tau$ = {float(params.tau):.3g} s, $k$ = {float(params.k):.3g}",
          fontsize=fs - 1)
    arrow((mx + mw / 2, ay), (mx + mw / 2, my + mh))
    label(mx + mw / 2 + 0.1, (ay + my + mh) / 2, "$u$", ha="left")
    x_fb = x_s1 + eff_side + 0.35
    ax.plot([x_s1 + eff_side, x_fb, x_fb], [ey, ey, ay + ah / 2], color=grey, lw=1.0, ls="--")
    arrow((x_fb, ay + ah / 2), (mx + mw, ay + ah / 2), color=grey, ls="--")
    label((mx + mw + x_fb) / 2, ay + ah / 2 + 0.2,
          r"$v = \kappa_1[(x - x_*) - \kappa_3(\varepsilon - \varepsilon_*)]"
          r" + \kappa_2(\dot x - \dot x_*)$   (measured $x$, $\dot x$, $\varepsilon$)",
          fontsize=fs - 1)
    label(mx + mw + 0.3, ay - 0.1, rf"$c_1$ = {float(params.c1):.3g} N·m/V, "
          rf"$c_2$ = {float(params.c2):.3g} N·m·s/rad; (1.4): $J_1$ = {J1:.3g}, "
          rf"$J_2$ = {float(params.J2):.3g} kg·m²", color=grey, fontsize=fs - 1.5, ha="left")
    ax.set_xlim(0.6, max(10.9, x_fb + 0.3))
    ax.set_ylim(0.1, 3.65)
    ax.set_aspect("equal")
    ax.set_axis_off()
    return fig


def _axes(ax: Any, figsize: tuple[float, float]) -> Any:
    from matplotlib.figure import Figure

    if axes_or_none(ax) is None:
        fig = Figure(figsize=figsize)
        return fig.add_subplot(1, 1, 1)
    return ax


def d_decomposition(plant: Plant, gamma3: float, K: float, gamma1_range: tuple[float, float],
                    gamma2_range: tuple[float, float], n: int = 120) -> Any:
    r"""The D-decomposition of (1.7) in the (γ1, γ2) plane at fixed γ3 and K (its faces).

    The coefficients of (1.7)–(1.8) are affine in (γ1, γ2) (eq. (1.8): :math:`a_2, b_2
    \propto \gamma_1`, :math:`a_3, b_3 \propto \gamma_2`), so the generic
    :class:`rootstab_lib.regions.DDecomposition` applies; its faces carry one RHP count each.

    Parameters
    ----------
    plant : Plant
        The plant (eq. (1.4)).
    gamma3 : float
        γ3 > 0 (eq. (1.5)).
    K : float
        The stiffness parameter K > 0 of (1.8).
    gamma1_range, gamma2_range : (float, float)
        The window, ``lo < hi``.
    n : int, default 120
        Grid points per side (8 ≤ n ≤ 1000).

    Returns
    -------
    rootstab_lib.regions.DFaces
        The faces (``count``, ``label``, ``face_count``, ``boundaries`` with hatching).

    Raises
    ------
    ValueError
        Non-positive ``gamma3`` or ``K``, a bad window or ``n``.
    TypeError
        ``plant`` is not a Plant; non-numeric input.

    Examples
    --------
    >>> pl = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1).plant()
    >>> f = d_decomposition(pl, 0.1, 1.0, (0.01, 3.0), (0.01, 7.0), n=40)
    >>> sorted(set(f.face_count.values()))
    [0, 2, 4]
    """
    from rootstab_lib.regions import DDecomposition

    if not isinstance(plant, Plant):
        raise TypeError(f"plant: expected Plant, got {type(plant).__name__}")
    g3 = positive(gamma3, "gamma3")
    Kv = positive(K, "K")
    n = integer(n, "n", minimum=8, maximum=1000)
    lims = []
    for name, r in (("gamma1_range", gamma1_range), ("gamma2_range", gamma2_range)):
        if not isinstance(r, (tuple, list)) or len(r) != 2:
            raise TypeError(f"{name}: expected a pair (lo, hi)")
        lo, hi = real_scalar(r[0], name), real_scalar(r[1], name)
        if not lo < hi:
            raise ValueError(f"{name}: must have lo < hi")
        lims.append((float(lo), float(hi)))
    c = [np.array(characteristic_coefficients(plant, a, b, g3, Kv), float)
         for a, b in ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))]
    dd = DDecomposition(c[0], c[1] - c[0], c[2] - c[0], names=("γ1", "γ2"))
    return dd.faces(np.linspace(*lims[0], n), np.linspace(*lims[1], n))


def draw_d_decomposition(faces: Any, ax: Any = None, *, min_label_cells: int = 25) -> Any:
    r"""Draw a D-decomposition: faces shaded by their RHP count, boundaries hatched.

    The boundary curves of :meth:`rootstab_lib.regions.DDecomposition.boundaries` are drawn
    with short ticks on the side where the roots have entered the right half-plane (the
    crossing direction :math:`\nabla\,\mathrm{Re}\,s`; the classical hatching, as in the
    paper's Fig. 2), double ticks where a complex pair crosses; each face large enough gets its
    count, computed once for the face.

    Parameters
    ----------
    faces : rootstab_lib.regions.DFaces
        The faces (:meth:`~rootstab_lib.regions.DDecomposition.faces`, :func:`d_decomposition`).
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).
    min_label_cells : int, default 25
        Faces with fewer cells get no count label.

    Returns
    -------
    matplotlib.axes.Axes
        The axes; its ``texts`` hold the face labels (the counts).

    Raises
    ------
    TypeError
        ``faces`` is not a DFaces, ``ax`` not an Axes.
    ValueError
        ``min_label_cells`` < 1.

    Examples
    --------
    >>> from rootstab_lib.regions import DDecomposition
    >>> f = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]).faces(
    ...     np.linspace(0.1, 3, 40), np.linspace(0.1, 3, 40))
    >>> sorted(t.get_text() for t in draw_d_decomposition(f).texts)
    ['0', '2']
    """
    from matplotlib.colors import ListedColormap

    from rootstab_lib.regions import DFaces

    if not isinstance(faces, DFaces):
        raise TypeError(f"faces: expected DFaces, got {type(faces).__name__}")
    min_cells = integer(min_label_cells, "min_label_cells", minimum=1)
    ax = _axes(ax, (6.4, 4.2))
    xs, ys = faces.xs, faces.ys
    top = max(4, int(faces.count.max()))
    greys = ["#009E73"] + [str(0.93 - 0.5 * k / top) for k in range(1, top + 1)]
    ax.pcolormesh(xs, ys, np.clip(faces.count, 0, top), cmap=ListedColormap(greys),
                  vmin=-0.5, vmax=top + 0.5, shading="nearest", rasterized=True, alpha=0.55)
    ax.set_xlim(xs[0], xs[-1])
    ax.set_ylim(ys[0], ys[-1])
    sx, sy = xs[-1] - xs[0], ys[-1] - ys[0]
    style = {"complex": ("#D55E00", "-"), "real": ("k", "-"), "singular": ("#CC79A7", "--"),
             "infinity": ("#0072B2", "-.")}
    for c in faces.boundaries:
        col, ls = style[c.kind]
        ax.plot(c.x, c.y, ls, color=col, lw=1.4, zorder=3)
        ok = np.flatnonzero(np.isfinite(c.x) & np.all(np.isfinite(c.hatch), axis=1))
        if ok.size < 2:
            continue
        u, v = (c.x[ok] - xs[0]) / sx, (c.y[ok] - ys[0]) / sy       # axes fractions
        arc = np.concatenate([[0], np.cumsum(np.hypot(np.diff(u), np.diff(v)))])
        pick = ok[np.unique(np.searchsorted(arc, np.arange(0, arc[-1], 0.025)))]
        hu, hv = c.hatch[pick, 0] * sx, c.hatch[pick, 1] * sy  # the gradient in axes units
        nrm = np.hypot(hu, hv)
        nrm = np.where(nrm > 0, nrm, np.nan)
        tu, tv = hu / nrm, hv / nrm                                # unit normal, axes units
        for k in range(c.roots_crossing):                          # two ticks: a pair
            x0 = c.x[pick] - 0.007 * k * tv * sx
            y0 = c.y[pick] + 0.007 * k * tu * sy
            ax.plot(np.stack([x0, x0 + 0.018 * tu * sx]), np.stack([y0, y0 + 0.018 * tv * sy]),
                    "-", color=col, lw=0.8, zorder=3)
    for k, (x, y) in faces.face_point.items():
        if np.count_nonzero(faces.label == k) >= min_cells:
            ax.text(x, y, str(faces.face_count[k]), ha="center", va="center", fontsize=9,
                    bbox={"boxstyle": "circle,pad=0.2", "fc": "white", "ec": "0.4"}, zorder=4)
    return ax


def k_plane_figure(plant: Plant, gamma1: float, gamma2: float, gamma3: float,
                   ax: Any = None) -> Any:
    r"""The D-curve of (1.7) in the complex K-plane: :math:`K(i\omega) = -\Phi_5/\Psi_3`.

    Where the curve meets the real axis, K is a value at which a pair :math:`\pm i\omega`
    of (1.7) sits on the imaginary axis: exactly :math:`K_\pm` of eq. (3.2)
    (:func:`rootstab_lib.regions.k_plane_curve`; ω = 0 gives K = 0, the double zero).

    Parameters
    ----------
    plant : Plant
        The plant (eq. (1.4)).
    gamma1, gamma2, gamma3 : float
        The point of eq. (1.5) (γ3 > 0, γ2 ≠ 0).
    ax : matplotlib.axes.Axes, optional
        Where to draw (default: a new figure).

    Returns
    -------
    matplotlib.axes.Axes
        The axes; ``ax.texts`` label the real-axis crossings.

    Raises
    ------
    ValueError
        γ3 ≤ 0, γ2 = 0, non-finite input.
    TypeError
        ``plant`` not a Plant, ``ax`` not an Axes.

    Examples
    --------
    >>> pl = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1).plant()
    >>> ax = k_plane_figure(pl, 1.0, 2.5, 0.1)
    >>> sorted(t.get_text().split(" ")[0] for t in ax.texts)
    ['K₊', 'K₋']
    """
    from rootstab_lib.regions import k_plane_curve

    if not isinstance(plant, Plant):
        raise TypeError(f"plant: expected Plant, got {type(plant).__name__}")
    g1 = real_scalar(gamma1, "gamma1")
    g2 = real_scalar(gamma2, "gamma2")
    g3 = positive(gamma3, "gamma3")
    if g2 == 0:
        raise ValueError("gamma2: must be nonzero (condition (1.6))")
    ax = _axes(ax, (6.0, 4.0))
    phi, psi = phi_psi(plant, float(g1), float(g2), float(g3))
    kc = k_plane_curve([float(v) for v in phi], [float(v) for v in psi])
    cr = crossings(plant, float(g1), float(g2), float(g3))
    Ks = [float(cr.K_plus), float(cr.K_minus)]
    span = max([abs(k) for k in Ks if np.isfinite(k)] + [1.0]) * 1.6
    Kc = np.where(np.abs(kc.K.real) < 4 * span, kc.K, np.nan)
    inside = np.abs(Kc.real) <= span
    hmax = float(np.nanmax(np.abs(Kc.imag[inside]))) if np.any(inside) else span
    hmax = max(hmax, 1e-3 * span)
    ax.plot(Kc.real, Kc.imag, "-", color="#D55E00", lw=1.4, label="K(iω), ω > 0")
    ax.plot(Kc.real, -Kc.imag, ":", color="#D55E00", lw=1.0, label="ω < 0 (mirror image)")
    ax.axhline(0, color="0.3", lw=0.7)
    pos = [(w, k) for w, k in kc.crossings if w > 0]
    for i, (w, k) in enumerate(sorted(pos, key=lambda p: p[1])):
        name = "K₊" if abs(k - Ks[0]) <= 1e-6 * max(1, abs(k)) else "K₋"
        ax.plot([k], [0], "o", color="k", ms=5, zorder=4)
        ax.annotate(f"{name} = {k:.3g}\n(ω = {w:.3g})", (k, 0), xytext=(4, 10 if i % 2 else -24),
                    textcoords="offset points", fontsize=8)
    ax.axvspan(0, 4 * span, color="#009E73", alpha=0.06, lw=0)
    ax.set_xlim(-span, span)
    ax.set_ylim(-1.4 * hmax, 1.4 * hmax)
    ax.set_xlabel("Re K")
    ax.set_ylabel("Im K")
    ax.legend(loc="lower left", fontsize=8)
    return ax
