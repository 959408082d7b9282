"""The data of a widget figure: :class:`Frame` and plotly trace builders (pure data).

A widget's ``compute(**params) -> Frame`` (see :mod:`rootstab_lib.viz.frontends` and the
chapter modules :mod:`rootstab_lib.chapters`) builds plotly *trace dicts* with :func:`line`
and :func:`markers`; nothing here imports plotly, matplotlib or ipywidgets, so frames are
computed and unit tested with the core dependencies only.

:func:`locus_traces` and :func:`root_locus_frame` are the generic root-locus widget: the
branches of a :class:`~rootstab_lib.rootlocus.RootLocus` and the roots, the right-half-plane
count and the verdict at one ρ.

Examples
--------
>>> fr = Frame([line([0, 1], [0, float("nan")], name="y")], message="one line")
>>> fr.traces[0]["y"], fr.message
([0.0, None], 'one line')
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from rootstab_lib.rootlocus import RootLocus

__all__ = ["FIGURE_DIGITS", "Frame", "line", "locus_traces", "markers", "root_locus_frame"]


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
        front end; the static twin uses the layout of the initial frame plus its ``layout``
        argument.
    data : dict
        Numbers behind the figure (for tests and for the text under the figure).
    title : str
        A short fixed title (what the figure shows); the message carries the verdict.

    Examples
    --------
    >>> Frame().traces, Frame(message="stable").message
    ([], 'stable')
    """

    traces: list[dict[str, Any]] = field(default_factory=list)
    message: str = ""
    layout: dict[str, Any] = field(default_factory=dict)
    data: dict[str, Any] = field(default_factory=dict)
    title: str = ""


#: Significant digits kept in figure data: 7 is far below what a screen resolves (a plot
#: is ~1000 px wide, 1e-3 relative) and keeps the static twins' pages small.
FIGURE_DIGITS = 7


def _clean(values: Any) -> list[float | None]:
    """Float list for JSON, rounded to :data:`FIGURE_DIGITS` significant digits; NaN/inf
    become ``None`` (a gap in a plotly line)."""
    arr = np.asarray(values, dtype=float).ravel()
    return [float(f"{v:.{FIGURE_DIGITS}g}") if math.isfinite(v) else None for v in arr]


def _real(name: str, v: Any) -> float:
    """``v`` as a finite float; ``TypeError``/``ValueError`` naming ``name`` otherwise."""
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name}: must be a real number, got {type(v).__name__}")
    f = float(v)
    if not math.isfinite(f):
        raise ValueError(f"{name}: must be finite, got {v!r}")
    return f


def line(x: Any, y: Any, *, name: str = "", **kw: Any) -> dict[str, Any]:
    """A plotly line trace dict (NaN and inf break the line).

    Parameters
    ----------
    x, y : array_like
        Coordinates, flattened to floats rounded to :data:`FIGURE_DIGITS` significant digits;
        NaN/inf become ``None`` (a gap).
    name : str, optional
        Legend entry.
    **kw
        Further plotly trace attributes (``line``, ``xaxis``, ``showlegend``...).

    Returns
    -------
    dict
        ``{"type": "scatter", "mode": "lines", "x": [...], "y": [...], "name": name, **kw}``.

    Raises
    ------
    ValueError
        If ``x`` or ``y`` cannot be converted to floats.

    Examples
    --------
    >>> line([0, 1, 2], [1.0, float("nan"), 2.0], name="y")["y"]
    [1.0, None, 2.0]
    """
    return {"type": "scatter", "mode": "lines", "x": _clean(x), "y": _clean(y), "name": name,
            **kw}


def markers(x: Any, y: Any, *, name: str = "", **kw: Any) -> dict[str, Any]:
    """A plotly marker trace dict.

    Parameters
    ----------
    x, y : array_like
        Coordinates (as in :func:`line`).
    name : str, optional
        Legend entry.
    **kw
        Further plotly trace attributes (``marker``...).

    Returns
    -------
    dict
        ``{"type": "scatter", "mode": "markers", "x": [...], "y": [...], "name": name, **kw}``.

    Raises
    ------
    ValueError
        If ``x`` or ``y`` cannot be converted to floats.

    Examples
    --------
    >>> markers([1], [2], marker={"size": 9})["mode"]
    'markers'
    """
    return {"type": "scatter", "mode": "markers", "x": _clean(x), "y": _clean(y), "name": name,
            **kw}


def locus_traces(rl: Any, rho_max: float, *, n_pts: int = 120) -> list[dict[str, Any]]:
    """Root-locus branches of ``rl`` (a :class:`~rootstab_lib.rootlocus.RootLocus`) as traces.

    ρ runs over ``[0, rho_max]`` (solid, blue) and ``[-rho_max, 0]`` (dashed, orange) on a
    geometric grid (dense near ρ = 0, where the roots move fastest), continued smoothly by
    :meth:`RootLocus.branches`.

    Parameters
    ----------
    rl : RootLocus
        The family :math:`\\Phi + \\rho\\Psi`.
    rho_max : float
        Largest :math:`|\\rho|` (finite, > 0).
    n_pts : int, default 120
        Gains per sign (besides ρ = 0).

    Returns
    -------
    list of dict
        One line trace per branch and sign; the first of each sign carries the legend entry.

    Raises
    ------
    TypeError
        If ``rl`` is not a ``RootLocus``.
    ValueError
        If ``rho_max`` is not a positive finite number.

    Examples
    --------
    >>> from rootstab_lib.rootlocus import RootLocus
    >>> tr = locus_traces(RootLocus([1, 3, 2, 0], [1, 5]), 10.0, n_pts=20)
    >>> len(tr), tr[0]["name"], tr[3]["name"]
    (6, 'ρ > 0', 'ρ < 0')
    """
    if not isinstance(rl, RootLocus):
        raise TypeError(f"rl: expected a RootLocus, got {type(rl).__name__}")
    rho_max = _real("rho_max", rho_max)
    if not rho_max > 0:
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
    """Widget frame: the root locus of ``rl``, the roots at ``rho`` and the stability verdict.

    Shows the number of roots in the right half-plane and on the imaginary axis — exact for an
    exact family: ρ is turned into a nearby rational (denominator ≤ 10⁹) and the counts come
    from the exact Routh test — and the exact stability intervals in ρ, so a reader sees where
    the current ρ sits.

    Parameters
    ----------
    rl : RootLocus
        The family :math:`F = \\Phi + \\rho\\Psi`.
    rho : float
        The current gain (finite).
    rho_max : float
        Largest :math:`|\\rho|` of the drawn branches (see :func:`locus_traces`).
    xrange, yrange : (float, float), optional
        Axis ranges of the figure.

    Returns
    -------
    Frame
        ``data`` holds ``"rhp"`` and ``"axis"`` (root counts, int), ``"roots"`` (complex
        array), ``"verdict"`` (str) and ``"intervals"`` (the
        :meth:`RootLocus.stability_intervals`).

    Raises
    ------
    TypeError
        If ``rl`` is not a ``RootLocus`` or ``rho``, ``rho_max`` is not a real number.
    ValueError
        If ``rho`` is not finite, if the leading coefficient of F vanishes at ``rho`` (a root
        at infinity) or ``rho_max`` is not positive and finite.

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
    from rootstab_lib.poly import count_imaginary_axis_roots, count_rhp_roots

    if not isinstance(rl, RootLocus):
        raise TypeError(f"rl: expected a RootLocus, got {type(rl).__name__}")
    rho_f = _real("rho", rho)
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
