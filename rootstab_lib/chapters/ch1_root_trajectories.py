r"""Chapter 1 (Bendrikov & Fonseca Araujo 1971): the widget frame functions.

Each function maps the widget's parameters to a :class:`~rootstab_lib.viz.frame.Frame` (pure
data: plotly trace dicts, the verdict as a message, the numbers behind the figure); the
notebook shows it with :func:`rootstab_lib.viz.live` and :func:`rootstab_lib.viz.static_slider`.
The mathematics is in :mod:`rootstab_lib.rootlocus` and the paper's systems and printed rows in
:mod:`rootstab_lib.models.bendrikov1971`.

* :func:`cases31_frame` — the paper's five [3; 1] systems а)–д) of Fig. 1, one per frame;
* :func:`family31_frame` — the one-parameter family p(p+1)(p+2) + ρ(p − z) with a movable
  zero z, against Table 2's closed forms (it contains the paper's г) at z = −3 and д) at
  z = −5, not а)–в), whose Φ differ);
* :func:`rho_slider_frame` — the paper's systems ``ex32``, ``ex41`` at a chosen ρ (slider
  ranges per system in :data:`RHO_SLIDER`);
* :func:`table_checker_frame` — a printed row of Tables 2–4 tested on a concrete system.

Examples
--------
>>> fr = rho_slider_frame("ex32", 3.0)
>>> fr.data["rhp"], fr.message.startswith("[3;2]")
(0, True)
"""

from __future__ import annotations

import functools
import math
from fractions import Fraction
from typing import Any

import numpy as np

from rootstab_lib.chapters._common import fmt, intervals_text
from rootstab_lib.checks.bendrikov1971 import (
    COUNTEREXAMPLES,
    axis_distance,
    false_crossings,
    rho_formula_check,
)
from rootstab_lib.models.bendrikov1971 import SYSTEMS, root_locus
from rootstab_lib.papers.bendrikov1971 import PRINTED_ROWS
from rootstab_lib.rootlocus import RootLocus
from rootstab_lib.validation import real_scalar
from rootstab_lib.viz.frame import Frame, line, locus_traces, markers, root_locus_frame

__all__ = ["CASES31", "cases31_frame", "family31_frame", "RHO_SLIDER", "rho_slider_frame",
           "table_checker_frame"]

#: The paper's five [3; 1] systems of Fig. 1: case letter → key of
#: :data:`rootstab_lib.models.bendrikov1971.SYSTEMS`.
CASES31: dict[str, str] = {"а": "ex31a", "б": "ex31b", "в": "ex31c", "г": "ex31d",
                           "д": "ex31e"}


def _family31_traces(rl: RootLocus, z: float, a_star: float,
                     omega_k: float | None) -> list[dict[str, Any]]:
    """Locus, poles, zero, asymptotes and crossings of a [3; 1] system with zero z."""
    traces = locus_traces(rl, 60.0, n_pts=80)
    poles = np.roots(np.array(rl.phi, dtype=float)).real
    traces.append(markers(list(np.sort(poles)), [0.0] * len(poles), name="poles (ρ = 0)",
                          marker={"symbol": "x", "size": 10, "color": "black"}))
    traces.append(markers([z], [0], name="zero", marker={"symbol": "circle-open", "size": 11,
                                                          "color": "black"}))
    ys = np.array([-6.0, 6.0])
    traces.append(line([a_star, a_star], ys, name="asymptotes ρ > 0",
                       line={"dash": "dot", "color": "#009E73"}))
    traces.append(line([a_star - 6, a_star + 6], [0, 0], name="asymptotes ρ < 0",
                       line={"dash": "dot", "color": "#CC79A7"}))
    if omega_k is not None:
        traces.append(markers([0, 0], [omega_k, -omega_k], name="critical points",
                              marker={"size": 10, "color": "#E69F00"}))
    return traces


def cases31_frame(case: str) -> Frame:
    """Widget: one of the paper's five [3; 1] systems а)–д) (Fig. 1 of Bendrikov 1971).

    The root locus for both signs of ρ, the poles, the zero, the two asymptotes from the
    centre :math:`a^*` (eq. (3)) and the crossings of the imaginary axis at ω > 0
    (eqs. (5)–(6)); the message states :math:`a^*`, the crossings and the exact stable set.

    Parameters
    ----------
    case : {"а", "б", "в", "г", "д"}
        The case letter (Cyrillic, as printed).

    Returns
    -------
    Frame
        ``data``: ``"a_star"``, ``"crossings"`` (list of (ω, ρ) with ω > 0) and
        ``"intervals"`` (exact stability intervals).

    Raises
    ------
    ValueError
        If ``case`` is not one of the five letters.

    Examples
    --------
    >>> fr = cases31_frame("а")
    >>> fr.data["a_star"], fr.data["crossings"]
    (-3.0, [(1.0, -10.0)])
    """
    if case not in CASES31:
        raise ValueError(f"case: must be one of {list(CASES31)}, got {case!r}")
    key = CASES31[case]
    rl = root_locus(key)
    a_star = float(rl.asymptotes().centre) + 0.0          # + 0.0: never print "−0"
    z = float(-Fraction(rl.psi[1]) / Fraction(rl.psi[0]))
    crossings = [(pt.omega, pt.rho) for pt in rl.critical_points() if pt.omega > 0]
    intervals = rl.stability_intervals()
    traces = _family31_traces(rl, z, a_star, crossings[0][0] if crossings else None)
    crit = ("; ".join(f"crossing at ω_k = {fmt(w)}, ρ_k = {fmt(r)}" for w, r in crossings)
            or "no crossing at ω > 0")
    msg = f"{SYSTEMS[key].label}: a* = {fmt(a_star)}; {crit}; {intervals_text(intervals)}"
    return Frame(traces, message=msg,
                 layout={"xaxis": {"range": [-8, 3], "title": "Re p"},
                         "yaxis": {"range": [-6, 6], "title": "Im p"}},
                 data={"a_star": a_star, "crossings": crossings, "intervals": intervals})


def family31_frame(z: float) -> Frame:
    r"""Widget: the [3; 1] family F = p(p+1)(p+2) + ρ(p − z) with the zero at ``z``.

    The poles stay at 0, −1, −2; only the zero moves.  Of the paper's five systems of Fig. 1
    this family contains г) (z = −3) and д) (z = −5); at z = 0, −1, −2 the zero cancels a
    pole (the paper's а)–в) have other poles: :func:`cases31_frame` shows them).

    Closed forms (Table 2, row [3; 1], with a = (1, 3, 2, 0), b = (1, −z)):
    centre of asymptotes :math:`a^* = -(3 + z)/2`,
    :math:`\omega_k^2 = 2z/(3 + z)`, :math:`\rho_k = -6/(3 + z)` (a crossing exists iff
    z < −3).  z = −3 is the degenerate case: T(x) = −6 is a nonzero constant, the vertical
    asymptotes *are* the imaginary axis and no root crosses; z ∈ {0, −1, −2} puts the zero on a
    pole (a root fixed for every ρ).

    Parameters
    ----------
    z : float
        The zero of Ψ = p − z (finite, ≤ 0); turned into a rational (denominator ≤ 10⁶) so
        that the stability intervals are exact.

    Returns
    -------
    Frame
        ``data``: ``"a_star"`` (float), ``"omega_k"``, ``"rho_k"`` (float, or ``None`` when
        no root crosses the axis at ω > 0) and ``"intervals"`` (the exact
        :meth:`~rootstab_lib.rootlocus.RootLocus.stability_intervals`).

    Raises
    ------
    TypeError
        If ``z`` is not a real number.
    ValueError
        If ``z`` is not finite or ``z > 0``.

    Examples
    --------
    >>> f = family31_frame(-5.0)
    >>> round(f.data["omega_k"] ** 2, 12), round(f.data["rho_k"], 12), f.data["a_star"]
    (5.0, 3.0, 1.0)
    >>> family31_frame(-3.0).data["omega_k"] is None
    True
    """
    z = real_scalar(z, "z")
    if z > 0:
        raise ValueError(f"z: the zero must lie in the left half-plane or at 0 (z ≤ 0), got {z}")
    zq = Fraction(z).limit_denominator(10 ** 6)
    rl = RootLocus([1, 3, 2, 0], [1, -zq])
    a_star = -(3 + z) / 2 + 0.0            # + 0.0: z = −3 gives 0, not −0
    notes = []
    if z in (0.0, -1.0, -2.0):
        notes.append(f"zero on the pole p = {fmt(z)}: that root stays there for every ρ")
    if z < -3:
        x = 2 * z / (3 + z)
        omega_k, rho_k = math.sqrt(x), -6 / (3 + z)
        crit = f"ω_k = √(2z/(3+z)) = {fmt(omega_k)}, ρ_k = −6/(3+z) = {fmt(rho_k)}"
    elif z == -3:
        omega_k = rho_k = None
        crit = "T(x) ≡ −6 (degenerate: vertical asymptotes on the jω axis), no crossing"
    else:
        omega_k = rho_k = None
        crit = f"ω_k² = 2z/(3+z) = {fmt(2 * z / (3 + z))} ≤ 0: no crossing for ω > 0"
    intervals = rl.stability_intervals()
    traces = _family31_traces(rl, z, a_star, omega_k)
    msg = f"z = {z:.6g}: a* = −(3+z)/2 = {fmt(a_star)}; {crit}; " \
          f"{intervals_text(intervals)}"
    if notes:
        msg += "; " + "; ".join(notes)
    return Frame(traces, message=msg,
                 layout={"xaxis": {"range": [-8, 3], "title": "Re p"},
                         "yaxis": {"range": [-6, 6], "title": "Im p"}},
                 data={"a_star": a_star, "omega_k": omega_k, "rho_k": rho_k,
                       "intervals": intervals})


_SLIDER_SYSTEMS = ("ex32", "ex41")


_SLIDER_VIEW = {"ex32": (6.0, [-4, 2], [-4, 4]), "ex41": (3000.0, [-30, 8], [-15, 15])}

#: The ρ slider of each system: (min, max, step, initial value).  Each range holds every
#: critical ρ of the system with some room on both sides ([3; 2]: 1/10, 13/85, 34/15;
#: [4; 1]: 0, 132.03, 1226.97).
RHO_SLIDER: dict[str, tuple[float, float, float, float]] = {
    "ex32": (-0.5, 3.5, 0.01, 2.5),
    "ex41": (-50.0, 1500.0, 1.0, 600.0),
}


def rho_slider_frame(system: str, rho: float) -> Frame:
    """Widget: the root locus of ``system`` ("ex32" or "ex41") with the roots at ``rho``.

    Shows the number of right-half-plane roots (exact count, rational ρ) and the verdict —
    the generic :func:`rootstab_lib.viz.frame.root_locus_frame` on the paper's system, with a
    view fitted to each system.

    Parameters
    ----------
    system : {"ex32", "ex41"}
        Key of :data:`rootstab_lib.models.bendrikov1971.SYSTEMS`.
    rho : float
        The gain (finite).

    Returns
    -------
    Frame
        As :func:`~rootstab_lib.viz.frame.root_locus_frame` (``data["rhp"]``,
        ``data["axis"]``, ``data["roots"]``, ``data["verdict"]``, ``data["intervals"]``); the
        message starts with the system's label.

    Raises
    ------
    TypeError
        If ``rho`` is not a real number.
    ValueError
        If ``system`` is not one of the two, ``rho`` is not finite, or the leading coefficient
        of F vanishes at ``rho``.

    Examples
    --------
    >>> rho_slider_frame("ex32", 3.0).data["rhp"]
    0
    >>> rho_slider_frame("ex32", 0.15).data["rhp"], rho_slider_frame("ex32", 1.0).data["rhp"]
    (3, 2)
    """
    if system not in _SLIDER_SYSTEMS:
        raise ValueError(f"system: must be one of {_SLIDER_SYSTEMS}, got {system!r}")
    rho = real_scalar(rho, "rho")
    rho_max, xr, yr = _SLIDER_VIEW[system]
    fr = root_locus_frame(root_locus(system), rho, rho_max=rho_max, xrange=xr, yrange=yr)
    fr.message = f"{SYSTEMS[system].label}, {fr.message}"
    return fr


def _parse_coeffs(name: str, v: Any) -> list[Any]:
    if isinstance(v, str):
        try:
            out = [Fraction(t.strip()) for t in v.replace(";", ",").split(",") if t.strip()]
        except (ValueError, ZeroDivisionError) as exc:
            raise ValueError(f"{name}: cannot read coefficients from {v!r}") from exc
        return [int(c) if c.denominator == 1 else c for c in out]
    return list(v)


# numpydoc takes a first argument named ``cls`` for a classmethod's and drops it (PR02)
def table_checker_frame(cls: str, phi: Any = None, psi: Any = None,
                        ) -> Frame:  # numpydoc ignore=PR02
    """Widget: evaluate the printed row of class ``cls`` ("5;3") on Φ, Ψ and test it.

    ``phi``/``psi``: coefficient lists or comma-separated strings ("1, 2, 3"); ``None`` or an
    empty string selects the default: the counter-example of the row (misprinted rows) or a
    fixed example.  Shows
    the critical frequencies from the printed row next to the derived ones, and for each
    printed one whether a root of F really sits on the imaginary axis there (the test of
    :func:`rootstab_lib.checks.bendrikov1971.false_crossings`), and whether each printed
    −ρ_k formula is right at the true ω_k
    (:func:`rootstab_lib.checks.bendrikov1971.rho_formula_check`).

    Parameters
    ----------
    cls : str
        The class ``"n;m"`` of a row of Tables 2–4.
    phi, psi : sequence or str, optional
        Coefficients of Φ (degree n) and Ψ (degree m), highest power first, or comma-separated
        strings (integers or fractions ``"1/2"``); ``None``/empty: the default system.

    Returns
    -------
    Frame
        ``data``: ``"printed"`` and ``"derived"`` (lists of (ω, ρ, d): trial frequency, its
        least-squares ρ and the relative distance of F's nearest root from jω),
        ``"printed_ok"``, ``"derived_ok"`` (bool: every d ≤ 1e-7) and ``"rho_ok"`` (one bool
        per printed −ρ_k formula; empty when the system has no crossing at ω > 0, so there is
        nothing to test).

    Raises
    ------
    TypeError
        If ``cls`` is not a string.
    ValueError
        If ``cls`` is not ``"n;m"`` of a tabulated class, the coefficients cannot be read, or
        their degrees do not match the class.

    Examples
    --------
    >>> fr = table_checker_frame("5;3")
    >>> fr.data["printed_ok"], fr.data["derived_ok"]
    (False, True)
    """
    if not isinstance(cls, str):
        raise TypeError(f"cls: expected a string like '5;3', got {type(cls).__name__}")
    try:
        n, m = (int(t) for t in cls.replace(" ", "").split(";"))
    except ValueError as exc:
        raise ValueError(f"cls: expected 'n;m', got {cls!r}") from exc
    if (n, m) not in PRINTED_ROWS:
        raise ValueError(f"cls: class [{n};{m}] is not in Tables 2–4")
    phi = None if isinstance(phi, str) and not phi.strip() else phi
    psi = None if isinstance(psi, str) and not psi.strip() else psi
    if phi is None or psi is None:
        dphi, dpsi = COUNTEREXAMPLES.get((n, m), _default_system(n, m))
        phi = dphi if phi is None else phi
        psi = dpsi if psi is None else psi
    phi, psi = _parse_coeffs("phi", phi), _parse_coeffs("psi", psi)
    key = (n, m, tuple(phi), tuple(psi))
    try:
        hash(key)
    except TypeError:  # odd coefficients (lists...): checked, and refused, uncached
        return _table_checker(n, m, phi, psi)
    return _table_checker_cached(*key)


@functools.lru_cache(maxsize=256)
def _table_checker_cached(n: int, m: int, phi: tuple, psi: tuple) -> Frame:
    """:func:`_table_checker`, cached: the live widget's dropdown and text boxes revisit
    states (a bad entry, then the original), and a row's check costs ~40 ms."""
    return _table_checker(n, m, list(phi), list(psi))


def _table_checker(n: int, m: int, phi: list, psi: list) -> Frame:
    """The body of :func:`table_checker_frame` for a parsed class and coefficients."""
    res = false_crossings(n, m, phi, psi)
    derived_checks = [(math.sqrt(x), *axis_distance(phi, psi, math.sqrt(x)))
                      for x in res.derived_x]
    tol = 1e-7
    printed_ok = all(d <= tol for _, _, d in res.checks)
    derived_ok = all(d <= tol for _, _, d in derived_checks)
    traces = []
    for label, checks, color, y in (("printed row", res.checks, "#D55E00", 1.0),
                                    ("derived T", derived_checks, "#0072B2", 0.0)):
        xs = [c[0] for c in checks]
        ds = [max(c[2], 1e-17) for c in checks]
        traces.append(markers(xs, ds, name=f"{label}: ω_k", marker={"size": 12,
                                                                  "color": color,
                                                                  "symbol": "diamond"
                                                                  if y else "circle"}))
    traces.append(line([0, max([c[0] for c in res.checks + derived_checks] + [1]) * 1.2],
                       [tol, tol], name="on the axis below this line",
                       line={"dash": "dot", "color": "gray"}))

    def lst(ch: list[tuple[float, float, float]]) -> str:
        return ", ".join(f"ω={fmt(w)} (ρ={fmt(r)}, {'on axis' if d <= tol else 'NO root'})"
                         for w, r, d in ch) or "none"

    rho_checks = rho_formula_check(n, m, phi, psi) if derived_checks else []
    # no crossing at ω > 0: nothing to test (all([]) would call every formula right)
    rho_ok = [all(d <= tol for d in [c.distance[k] for c in rho_checks])
              for k in range(len(PRINTED_ROWS[(n, m)].rho))] if rho_checks else []
    rho_txt = (", ".join(f"({k + 1}) {'right' if ok else 'WRONG'}"
                         for k, ok in enumerate(rho_ok))
               or "nothing to test (this system has no crossing at ω > 0)")
    msg = (f"[{n};{m}] Φ={phi}, Ψ={psi}. Printed row: {lst(res.checks)}. "
           f"Derived: {lst(derived_checks)}. Printed −ρ_k formulas at the true ω_k: "
           f"{rho_txt}")
    return Frame(traces, message=msg,
                 layout={"xaxis": {"title": "critical frequency ω"},
                         "yaxis": {"type": "log", "title": "distance of nearest root from jω",
                                   "range": [-17, 1]}},
                 data={"printed": res.checks, "derived": derived_checks,
                       "printed_ok": printed_ok, "derived_ok": derived_ok, "rho_ok": rho_ok})


def _default_system(n: int, m: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """A fixed concrete system for a correct row: Φ with a small RHP-crossing family."""
    phi = tuple([1] + [((3 * k + 1) % 7) + 1 for k in range(n)])
    psi = tuple([1] + [((2 * k + 3) % 5) - 1 for k in range(m)])
    return phi, psi
