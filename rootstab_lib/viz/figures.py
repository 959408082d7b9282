"""Static matplotlib figures of the book (generic: they know no paper).

:func:`root_locus_figure` draws the root locus of a :class:`~rootstab_lib.rootlocus.RootLocus`
for both signs of ρ, in the book's style (:mod:`rootstab_lib.viz.style`);
:func:`root_locus_gains` is the gain grid it uses.

Examples
--------
>>> from rootstab_lib.rootlocus import RootLocus
>>> fig, ax = root_locus_figure(RootLocus([1, 3, 2, 0], [1, 5]), n_points=40)
>>> ax.get_title()
'Root locus, class [3; 1]'
>>> import matplotlib.pyplot as plt; plt.close(fig)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rootstab_lib.viz.style import COLORS

__all__ = ["root_locus_figure", "root_locus_gains"]


# --------------------------------------------------------------------------------------------
# Root-locus figure (Bendrikov 1971, chapter 1)
# --------------------------------------------------------------------------------------------
def root_locus_gains(rl: Any, rho_max: float | None = None, n_points: int = 300) -> np.ndarray:
    r"""Sorted gains ρ ≥ 0 for plotting a root locus: 0, log-spaced values and every ρ_k > 0.

    The range is automatic: from :math:`10^{-4}` of the smallest nonzero :math:`|\rho_k|` (or
    of ``rho_max``) up to ``rho_max``, by default ten times the largest :math:`|\rho|` of the
    critical points and of the degree-drop value (:meth:`RootLocus.infinity_crossing`); if
    there is none, ten times :math:`\max|a_i| / \max|b_i|`.  The positive critical values
    are inserted so that the plotted branches pass exactly through their axis crossings.
    Negative gains are ``-root_locus_gains(...)`` of the same magnitudes (see
    :func:`root_locus_figure`).

    Parameters
    ----------
    rl : RootLocus
        The family :math:`\Phi + \rho\Psi`.
    rho_max : float, optional
        Largest gain (finite, > 0); automatic by default (see above).
    n_points : int, default 300
        Number of log-spaced gains (>= 2), before ρ = 0 and the critical values are added.

    Returns
    -------
    numpy.ndarray
        Sorted, unique gains in :math:`[0, \rho_{max}]`, starting with 0.

    Raises
    ------
    TypeError
        If ``rl`` is not a ``RootLocus``, ``n_points`` not an integer or ``rho_max`` not a real
        number.
    ValueError
        If ``n_points < 2`` or ``rho_max`` is not finite and positive.

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> g = root_locus_gains(RootLocus([1, 3, 2, 0], [1, 5]), n_points=50)
    >>> float(g[0]), bool(3.0 in g), float(g[-1])
    (0.0, True, 30.0)
    """
    from rootstab_lib.rootlocus import RootLocus

    if not isinstance(rl, RootLocus):
        raise TypeError(f"rl: expected a RootLocus, got {type(rl).__name__}")
    if isinstance(n_points, bool) or not isinstance(n_points, int | np.integer):
        raise TypeError(f"n_points: must be an integer, got {type(n_points).__name__}")
    if n_points < 2:
        raise ValueError(f"n_points: must be >= 2, got {n_points}")
    rhos = [abs(v) for v in _critical_rhos(rl)]
    nonzero = [v for v in rhos if v > 0]
    if rho_max is None:
        if nonzero:
            rho_max = 10.0 * max(nonzero)
        else:
            a, b = np.abs(np.array(rl.phi, float)), np.abs(np.array(rl.psi, float))
            rho_max = 10.0 * float(np.max(a) / np.max(b))
    else:
        if isinstance(rho_max, bool) or not isinstance(rho_max, int | float | np.floating):
            raise TypeError(f"rho_max: must be a real number, got {type(rho_max).__name__}")
        rho_max = float(rho_max)
        if not math.isfinite(rho_max) or rho_max <= 0:
            raise ValueError(f"rho_max: must be finite and > 0, got {rho_max}")
    lo = 1e-4 * (min(nonzero) if nonzero else rho_max)
    lo = min(lo, 1e-4 * rho_max)
    g = np.geomspace(lo, rho_max, n_points)
    extra = [v for v in rhos if 0 < v <= rho_max]
    return np.unique(np.concatenate([[0.0], g, extra]))


def _critical_rhos(rl: Any) -> list[float]:
    vals = [pt.rho for pt in _critical_points_or_empty(rl)]
    inf = rl.infinity_crossing()
    if inf is not None:
        vals.append(inf.rho)
    return vals


def _critical_points_or_empty(rl: Any) -> list[Any]:
    try:
        return rl.critical_points()
    except ValueError:  # T ≡ 0: a continuum of crossings, nothing isolated to annotate
        return []


def root_locus_figure(
    rl: Any,
    rho_max: float | None = None,
    ax: Any = None,
    *,
    n_points: int = 300,
    annotate: bool = True,
    asymptotes: bool = True,
    xlim: tuple[float, float] | None = None,
    ylim: tuple[float, float] | None = None,
    title: str | None = None,
) -> tuple[Any, Any]:
    r"""Root locus of :math:`F = \Phi + \rho\Psi` for both signs of ρ (Bendrikov 1971, Fig. 1-4).

    Draws the branches for ρ > 0 (solid, first colour; negative feedback) and ρ < 0 (dashed,
    second colour), the poles (roots of Φ, the paper's initial points, ×) and zeros (roots of
    Ψ, limit points, ○), the asymptotes for
    both signs from the centre :math:`a^*` (eqs. (3), (4); thin lines), and the critical points
    :math:`\pm j\omega_k` annotated with :math:`\omega_k` and :math:`\rho_k` (eqs. (5)-(9)).
    The branches are :meth:`RootLocus.branches` on :func:`root_locus_gains`.

    Parameters
    ----------
    rl : RootLocus
        The family :math:`\Phi + \rho\Psi`.
    rho_max : float, optional
        Largest :math:`|\rho|` drawn (default: automatic, see :func:`root_locus_gains`).
    ax : matplotlib Axes, optional
        Axes to draw on; a new figure is made otherwise.
    n_points : int
        Number of log-spaced gains per sign.
    annotate : bool
        Label the critical points with ω and ρ: next to each point if there are at most four,
        otherwise with their index *k* and a table of :math:`\omega_k, \rho_k` beside the
        axes.
    asymptotes : bool
        Draw the asymptotes.
    xlim, ylim : (float, float), optional
        Axis limits; by default a box around poles, zeros, centre and critical points.
    title : str, optional
        Axes title (default ``"Root locus, class [n; m]"``).

    Returns
    -------
    (Figure, Axes)
        The critical points drawn are stored, as :class:`CriticalPoint` records, in
        ``ax.rootstab_critical_points`` (the scatter labelled ``"critical points"`` holds
        their positions).

    Raises
    ------
    TypeError
        If ``rl`` is not a ``RootLocus`` (and as :func:`root_locus_gains`).
    ValueError
        If ``xlim``/``ylim`` is not a finite (low, high) pair with low < high (and as
        :func:`root_locus_gains`).

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> fig, ax = root_locus_figure(RootLocus([1, 3, 2, 0], [1, 5]), n_points=40)
    >>> [round(pt.rho, 6) for pt in ax.rootstab_critical_points]
    [0.0, 3.0]
    >>> import matplotlib.pyplot as plt; plt.close(fig)
    """
    import matplotlib.pyplot as plt

    from rootstab_lib.rootlocus import RootLocus

    if not isinstance(rl, RootLocus):
        raise TypeError(f"rl: expected a RootLocus, got {type(rl).__name__}")
    for name, lim in (("xlim", xlim), ("ylim", ylim)):
        if lim is not None:
            if len(lim) != 2 or not all(math.isfinite(float(v)) for v in lim) or lim[0] >= lim[1]:
                raise ValueError(f"{name}: must be (low, high) with finite low < high")
    gains = root_locus_gains(rl, rho_max, n_points)
    if ax is None:
        fig, ax = plt.subplots()
    else:
        fig = ax.figure
    n, m = rl.degrees
    poles = np.roots(np.array(rl.phi, dtype=float))
    zeros = np.roots(np.array(rl.psi, dtype=float)) if m >= 1 else np.array([], dtype=complex)
    pts = _critical_points_or_empty(rl)
    c_pos, c_neg = COLORS[0], COLORS[1]
    for sign, colour, style, label in ((1, c_pos, "-", "ρ > 0"), (-1, c_neg, "--", "ρ < 0")):
        br = rl.branches(sign * gains)
        for k in range(br.shape[1]):
            ax.plot(br[:, k].real, br[:, k].imag, style, color=colour, lw=1.3,
                    label=label if k == 0 else None)
    ax.plot(poles.real, poles.imag, "x", color="black", ms=8, mew=2, ls="none",
            label="initial points (Φ = 0)")
    if zeros.size:
        ax.plot(zeros.real, zeros.imag, "o", mfc="none", mec="black", ms=8, mew=1.5, ls="none",
                label="limit points (Ψ = 0)")
    axis_pts = [1j * pt.omega for pt in pts] + [-1j * pt.omega for pt in pts]
    feats = np.concatenate([poles, zeros, np.array(axis_pts, dtype=complex)])
    asy = rl.asymptotes()
    if asy.centre is not None:
        feats = np.concatenate([feats, [asy.centre]])
    re, im = feats.real, feats.imag
    span = max(float(np.ptp(re)), float(np.max(np.abs(im))), 1e-9)
    x0 = float(np.min(re)) - 0.35 * span - 0.5 if xlim is None else xlim[0]
    x1 = float(np.max(re)) + 0.35 * span + 0.5 if xlim is None else xlim[1]
    ymax = max(float(np.max(np.abs(im))) * 1.35 + 0.5, 0.5 * (x1 - x0))
    y0, y1 = (-ymax, ymax) if ylim is None else ylim
    if asymptotes and asy.centre is not None:
        L = 4.0 * max(x1 - x0, y1 - y0)
        for angles, colour, style in ((asy.angles_positive, c_pos, "-"),
                                      (asy.angles_negative, c_neg, "--")):
            for th in angles:
                ax.plot([asy.centre, asy.centre + L * math.cos(th)],
                        [0.0, L * math.sin(th)], style, color=colour, lw=0.6, alpha=0.6)
        ax.plot([asy.centre], [0.0], "+", color="gray", ms=9,
                label=f"centre a* = {asy.centre:.4g}")
    if pts:
        w = np.array([pt.omega for pt in pts])
        xs = np.zeros(2 * len(pts))
        ys = np.concatenate([w, -w])
        ax.scatter(xs, ys, marker="D", s=30, color=COLORS[2], zorder=5, label="critical points")
        if annotate:
            _annotate_critical(ax, pts, (x0, x1, y0, y1), inline=len(pts) <= 4)
    ax.axvline(0.0, color="gray", lw=0.8)
    ax.axhline(0.0, color="gray", lw=0.5)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_xlabel("Re p (δ)")
    ax.set_ylabel("Im p (ω)")
    ax.set_title(title if title is not None else f"Root locus, class [{n}; {m}]")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.rootstab_critical_points = list(pts)
    return fig, ax


def _annotate_critical(ax: Any, pts: list[Any], box: tuple[float, ...], inline: bool) -> None:
    x0, x1, y0, y1 = box
    if inline:
        last = {1: -math.inf, -1: -math.inf}
        gap = 0.09 * (y1 - y0)
        for pt in pts:
            if not y0 <= pt.omega <= y1:
                continue  # outside the visible window (user limits)
            side = 1 if pt.omega - last[1] >= gap else -1
            y_text = max(pt.omega, last[side] + gap)
            last[side] = y_text
            ax.annotate(f"ω={pt.omega:.4g}\nρ={pt.rho:.4g}", (0.0, pt.omega),
                        xytext=(side * 0.02 * (x1 - x0), y_text), textcoords="data",
                        ha="left" if side == 1 else "right", va="bottom", fontsize=8,
                        color=COLORS[2])
        return
    for k, pt in enumerate(pts):
        ax.annotate(str(k), (0.0, pt.omega), xytext=(4, 2), textcoords="offset points",
                    fontsize=7, color=COLORS[2])
    rows = "\n".join(f"{k}: ω={pt.omega:.4g}, ρ={pt.rho:.4g}" for k, pt in enumerate(pts))
    ax.text(1.03, 0.0, "critical points\n" + rows, transform=ax.transAxes, fontsize=8,
            va="bottom", ha="left", color=COLORS[2])
