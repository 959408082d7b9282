"""Axis crossings and the stable sets of K (Borovoy 1990, §§3–6 and 9, eqs. (3.1)–(4.2)).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.models.manipulator.equation import ab_coefficients, check_gammas, phi_psi
from rootstab_lib.models.manipulator.params import ManipulatorParams, Plant, _all_exact, _plant
from rootstab_lib.rootlocus import StabilityInterval
from rootstab_lib.validation import positive, real_array

__all__ = [
    "Crossings",
    "Classification",
    "LABELS",
    "LABEL_TEXT",
    "crossings",
    "classify",
    "stable_K_intervals",
    "classify_by_rootlocus",
]



@dataclass(frozen=True)
class Crossings:
    r"""The quantities of §§3–5 of Borovoy 1990 returned by :func:`crossings` (float arrays).

    Parameters
    ----------
    a1, a2, a3, b1, b2, b3 : ndarray
        The coefficients of eq. (1.8).
    A, B, C, D : ndarray
        The coefficients of the crossing equation (3.2) :math:`Az^2 - Bz + C = 0` (corrected
        B) and its discriminant :math:`D = B^2 - 4AC`.
    z_plus, z_minus : ndarray
        Its roots :math:`z_\pm = \omega^2` (NaN where D < 0).
    K_plus, K_minus : ndarray
        :math:`K_\pm = z_\pm(a_2 - z_\pm)/(b_2 - z_\pm)` (second equation of (3.1)).

    Examples
    --------
    >>> c = crossings(Plant(2, 1, 1, 1, 1), 1.0, 2.75, 1.0)
    >>> round(float(c.A), 4), round(float(c.K_minus), 4)
    (0.5, -8.3508)
    """

    a1: Any
    a2: Any
    a3: Any
    b1: Any
    b2: Any
    b3: Any
    A: Any
    B: Any
    C: Any
    D: Any
    z_plus: Any
    z_minus: Any
    K_plus: Any
    K_minus: Any


@dataclass(frozen=True)
class Classification:
    r"""The kind of stable set of K > 0 at each point, returned by :func:`classify`.

    Parameters
    ----------
    code : ndarray of int8
        Index into :data:`LABELS`.
    K_minus, K_plus : ndarray
        The endpoints :math:`K_-` (loss of stability, eq. (4.2)) and :math:`K_+` (regain); NaN
        when the kind does not use them.  For ``"all_but_point"`` ``K_minus`` is the tangency.
    N0 : ndarray
        Number of right-half-plane roots for small K > 0 (0 or 2, §2).
    D, B : ndarray
        Discriminant and middle coefficient of (3.2).

    Examples
    --------
    >>> c = classify(Plant(2, 1, 1, 1, 1), 1.0, 2.75, 1.0)
    >>> LABELS[int(c.code)], round(float(c.K_plus), 4)
    ('high', 1.9758)
    """

    code: Any
    K_minus: Any
    K_plus: Any
    N0: Any
    D: Any
    B: Any

    def _expand(self, K: Any) -> tuple[np.ndarray, ...]:
        Ka = real_array(K, "K", finite=False)  # K = inf is the limit ``K -> infinity``
        if np.any(np.isnan(Ka)):
            raise ValueError("K: must not be NaN")
        shape = np.shape(self.code) + (1,) * Ka.ndim
        return (Ka, np.reshape(self.code, shape), np.reshape(self.K_minus, shape),
                np.reshape(self.K_plus, shape))

    def contains(self, K: Any) -> np.ndarray:
        r"""Whether each K lies in the stable set of each point (vectorised, float).

        The stable sets are the open intervals of the kinds of :data:`LABEL_TEXT`:
        ``none`` ∅, ``all`` (0, ∞), ``all_but_point`` K ≠ K*, ``low`` (0, K₋),
        ``two`` (0, K₋) ∪ (K₊, ∞), ``high`` (K₊, ∞), ``band`` (K₊, K₋).

        Parameters
        ----------
        K : float or array_like
            Values of :math:`K = \nu J_1/(mJ_2)` (eq. (1.8)); K ≤ 0 is never stable here.

        Returns
        -------
        ndarray of bool
            Shape ``code.shape + np.shape(K)``: entry ``[i, j]`` says whether (1.7) is Hurwitz
            at point i for ``K[j]`` by this classification.

        Raises
        ------
        TypeError
            If ``K`` is not numeric.
        ValueError
            If ``K`` contains NaN.

        Examples
        --------
        >>> c = classify(Plant(2, 1, 1, 1, 1), [1.0, 1.0], [0.5, 2.75], 1.0)
        >>> c.contains([1.0, 3.0]).tolist()
        [[True, True], [False, True]]
        """
        Ka, code, Km, Kp = self._expand(K)
        with np.errstate(invalid="ignore"):
            kinds = {
                "none": np.zeros(np.broadcast(code, Ka).shape, bool),
                "all": np.ones(np.broadcast(code, Ka).shape, bool),
                "all_but_point": Ka != Km,
                "low": Ka < Km,
                "two": (Ka < Km) | (Ka > Kp),
                "high": Ka > Kp,
                "band": (Kp < Ka) & (Ka < Km),
            }
            out = np.zeros(np.broadcast(code, Ka).shape, bool)
            for i, lab in enumerate(LABELS):
                out |= (code == i) & kinds[lab]
            return out & (Ka > 0)

    def near_endpoint(self, K: Any, rtol: float = 1e-3) -> np.ndarray:
        """Whether each K is within relative distance ``rtol`` of a finite K₋ or K₊.

        Parameters
        ----------
        K : float or array_like
            Values of K.
        rtol : float
            Relative distance, > 0.

        Returns
        -------
        ndarray of bool
            Shape ``code.shape + np.shape(K)``.

        Raises
        ------
        TypeError
            If ``K`` or ``rtol`` is not numeric.
        ValueError
            If ``K`` contains NaN or ``rtol`` is not finite and > 0.

        Examples
        --------
        >>> c = classify(Plant(2, 1, 1, 1, 1), 1.0, 2.75, 1.0)
        >>> K = float(c.K_plus)
        >>> c.near_endpoint([K * 1.0001, 2 * K]).tolist()
        [True, False]
        """
        rtol = positive(rtol, "rtol")
        Ka, code, Km, Kp = self._expand(K)
        out = np.zeros(np.broadcast(code, Ka).shape, bool)
        with np.errstate(invalid="ignore", divide="ignore"):
            for e in (Km, Kp):
                out |= np.isfinite(e) & (np.abs(Ka / e - 1) < rtol)
        return out


# --------------------------------------------------------------------------------------------
# crossings, classification
# --------------------------------------------------------------------------------------------
#: Kinds of stable set of K in (0, inf) (γ1 > 0 normalised away).  Codes are the indices.
LABELS = ("none", "all", "all_but_point", "low", "two", "high", "band")
#: Human-readable form of each kind (K₋, K₊: crossing values of z₋, z₊; K*: tangency).
LABEL_TEXT = {
    "none": "∅ (unstable for all K > 0)",
    "all": "(0, ∞)",
    "all_but_point": "(0, K*) ∪ (K*, ∞) (tangency at K*)",
    "low": "(0, K₋)",
    "two": "(0, K₋) ∪ (K₊, ∞)",
    "high": "(K₊, ∞)",
    "band": "(K₊, K₋)",
}


def crossings(params: Any, gamma1: Any, gamma2: Any, gamma3: Any) -> Crossings:
    r"""The quantities of §§3–5 (float, vectorised over the gammas).

    :math:`A, B, C` of eq. (3.2) (corrected B), :math:`D = B^2 - 4AC`, the roots
    :math:`z_\mp` (computed without cancellation: :math:`z_- = 2C/(B + \sqrt D)`), and
    :math:`K_\mp = z_\mp(a_2 - z_\mp)/(b_2 - z_\mp)` (NaN where :math:`D < 0`).

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant (only the reduced constants of eq. (1.4) matter).
    gamma1, gamma2, gamma3 : float or array_like
        The parameters of eq. (1.5) (broadcast together); ``gamma3 > 0``.

    Returns
    -------
    Crossings
        The arrays A, B, C, D, z±, K± (and a1..b3), shaped like the broadcast gammas.

    Raises
    ------
    TypeError
        If ``params`` is not a plant.
    ValueError
        If a gamma is not finite or ``gamma3 == -1``.

    Examples
    --------
    >>> c = crossings(Plant(2, 1, 1, 1, 1), 1.0, 2.75, 1.0)
    >>> round(float(c.z_minus), 4), round(float(c.K_plus), 4)
    (0.5298, 1.9758)
    """
    pl = _plant(params)
    g1, g2, g3 = (real_array(v, n) for n, v in
                  (("gamma1", gamma1), ("gamma2", gamma2), ("gamma3", gamma3)))
    plf = Plant(*(float(getattr(pl, f.name)) for f in fields(pl)))
    a1, a2, a3, b1, b2, b3 = ab_coefficients(plf, g1, g2, g3)
    A = a1 - b1
    B = a3 + a1 * b2 - a2 * b1 - b3
    C = a3 * b2 - a2 * b3
    D = B * B - 4 * A * C
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.sqrt(np.where(D >= 0, D, np.nan))
        qq = B + np.where(B >= 0, r, -r)
        zp = np.where(B >= 0, qq / (2 * A), 2 * C / qq)
        zm = np.where(B >= 0, 2 * C / qq, qq / (2 * A))
        Kp = zp * (a2 - zp) / (b2 - zp)
        Km = zm * (a2 - zm) / (b2 - zm)
    return Crossings(a1, a2, a3, b1, b2, b3, A, B, C, D, zp, zm, Kp, Km)


def classify(params: Any, gamma1: Any, gamma2: Any, gamma3: Any) -> Classification:
    r"""Vectorised analytic classification of the stable set of K > 0 (float).

    For each point returns ``code`` (index into :data:`LABELS`) and the endpoints ``K_minus``,
    ``K_plus`` (NaN when not used).  Rules (Borovoy 1990 §§3–9, completed):

    * :math:`\gamma_1 \le 0` or :math:`\gamma_2 \le 0`: a coefficient :math:`Kb_2` or
      :math:`Kb_3` of (1.7) is :math:`\le 0` — never Hurwitz (§8);
    * :math:`N_0` = RHP roots for small K > 0: the double zero root moves left (eq. (6.2)), so
      :math:`N_0 = 2` iff :math:`\gamma_2 > l_1\gamma_1` (Vyshnegradsky, §2), else 0;
    * roots cross the axis only at :math:`z_\mp > 0` (:math:`D > 0`, :math:`B > 0`) with
      :math:`0 < K_\mp < \infty`: +2 at :math:`K_-`, −2 at :math:`K_+` (eq. (4.2)); a double
      root of (3.2) (:math:`D = 0`) is a tangency (§9).

    Why it is correct: the number of RHP roots is constant in K except where a root crosses
    the axis; at :math:`K > 0` a root on the axis is never 0 (§3) and :math:`\pm i\omega` forces
    :math:`\omega^2` to be a root of (3.2) with K given by (3.1); the direction of crossing is
    the sign of (4.1).  Exact-boundary cases (measure zero) are decided exactly by
    :func:`stable_K_intervals` with rational input.  A point whose float bookkeeping is
    inconsistent (it would need a negative number of RHP roots — possible only within rounding
    of a boundary line) is decided by the generic root-locus route
    (``RootLocus.stability_intervals``).

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant (only the reduced constants of eq. (1.4) matter).
    gamma1, gamma2, gamma3 : float or array_like
        The parameters of eq. (1.5) (broadcast together); ``gamma3 > 0``.

    Returns
    -------
    Classification
        ``code`` (index into :data:`LABELS`), ``K_minus``, ``K_plus``, ``N0``, ``D``, ``B``.

    Raises
    ------
    TypeError
        If ``params`` is not a plant.
    ValueError
        If a gamma is not finite or ``gamma3 <= 0``.

    Examples
    --------
    >>> c = classify(Plant(2, 1, 1, 1, 1), [1.0, 1.0, 1.0], [0.5, 2.75, 5.0], 1.0)
    >>> [LABELS[i] for i in c.code]
    ['all', 'high', 'none']
    """
    pl = _plant(params)
    g1, g2, g3 = np.broadcast_arrays(*(real_array(v, n) for n, v in
                                       (("gamma1", gamma1), ("gamma2", gamma2),
                                        ("gamma3", gamma3))))
    if np.any(g3 <= 0):
        raise ValueError("gamma3: must be > 0 (condition (1.3))")
    c = crossings(pl, g1, g2, g3)
    ok = (g1 > 0) & (g2 > 0)
    N0 = np.where(c.a3 > c.a1 * c.a2, 2, 0)
    cross = (c.D > 0) & (c.B > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        vr = cross & np.isfinite(c.K_minus) & (c.K_minus > 0)
        vl = cross & np.isfinite(c.K_plus) & (c.K_plus > 0)
        tang = (c.D == 0) & (c.B > 0)
        Kt = np.where(tang, c.z_plus * (c.a2 - c.z_plus) / (c.b2 - c.z_plus),
                      np.nan)
    code = np.zeros(g1.shape, dtype=np.int8)
    n0 = ok & (N0 == 0)
    n2 = ok & (N0 == 2)
    code[n0 & ~vr & ~vl] = LABELS.index("all")
    code[n0 & ~vr & ~vl & tang & (Kt > 0) & np.isfinite(Kt)] = LABELS.index("all_but_point")
    code[n0 & vr & ~vl] = LABELS.index("low")
    with np.errstate(invalid="ignore"):
        code[n0 & vr & vl & (c.K_minus <= c.K_plus)] = LABELS.index("two")
        code[n2 & vl & ~vr] = LABELS.index("high")
        code[n2 & vl & vr & (c.K_plus < c.K_minus)] = LABELS.index("band")
    with np.errstate(invalid="ignore"):
        bad = n0 & ((vl & ~vr) | (vl & vr & (c.K_minus > c.K_plus)))
    Km = np.where(vr, c.K_minus, np.where(code == 2, Kt, np.nan))
    Kp = np.where(vl, c.K_plus, np.nan)
    # Inconsistent bookkeeping (it would mean a negative RHP count) happens only within
    # rounding of a boundary line; such points are decided by the root-locus route.
    for i in np.ndindex(bad.shape):
        if not bad[i]:
            continue
        code[i], Km[i], Kp[i] = classify_by_rootlocus(pl, float(g1[i]), float(g2[i]),
                                                       float(g3[i]))
    return Classification(code, Km, Kp, N0, c.D, c.B)


def classify_by_rootlocus(params: ManipulatorParams | Plant, gamma1: float, gamma2: float,
                          gamma3: float) -> tuple[int, float, float]:
    r"""(code, K_minus, K_plus) from RootLocus's float stability intervals (fallback).

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3 : float
        One point :math:`(\gamma_1, \gamma_2, \gamma_3)` of eq. (1.5).

    Returns
    -------
    tuple of (int, float, float)
        ``(code, K_minus, K_plus)`` as in :class:`Classification` (NaN when unused).

    Raises
    ------
    TypeError, ValueError
        As :func:`phi_psi`.

    Examples
    --------
    >>> code, Km, Kp = classify_by_rootlocus(Plant(2.0, 1.0, 1.0, 1.0, 1.0), 1.0, 2.75, 1.0)
    >>> LABELS[code], round(Kp, 4)
    ('high', 1.9758)
    """
    from rootstab_lib.rootlocus import RootLocus

    phi, psi = phi_psi(params, gamma1, gamma2, gamma3)
    iv = [(max(i.lower_float, 0.0), i.upper_float)
          for i in RootLocus(phi, psi, exact=False).stability_intervals() if i.upper_float > 0]
    nan = math.nan
    if not iv:
        return LABELS.index("none"), nan, nan
    if len(iv) == 1:
        lo, hi = iv[0]
        if lo == 0 and hi == math.inf:
            return LABELS.index("all"), nan, nan
        if lo == 0:
            return LABELS.index("low"), hi, nan
        if hi == math.inf:
            return LABELS.index("high"), nan, lo
        return LABELS.index("band"), hi, lo
    (_, a), (b, _) = iv[0], iv[-1]
    if a == b:
        return LABELS.index("all_but_point"), a, nan
    return LABELS.index("two"), a, b


class _QS:
    """An exact number p + q sqrt(r) of the quadratic field Q(sqrt r) (r >= 0 rational)."""

    __slots__ = ("p", "q", "r")

    def __init__(self, p: Fraction, q: Fraction, r: Fraction) -> None:
        self.p, self.q, self.r = Fraction(p), Fraction(q), Fraction(r)
        if self.q and self.r >= 0:                 # a rational sqrt folds into p
            n, d = self.r.numerator, self.r.denominator
            sn, sd = math.isqrt(n), math.isqrt(d)
            if sn * sn == n and sd * sd == d:
                self.p, self.q = self.p + self.q * Fraction(sn, sd), Fraction(0)

    def _c(self, o: Any) -> _QS:
        return o if isinstance(o, _QS) else _QS(Fraction(o), Fraction(0), self.r)

    def __add__(self, o: Any) -> _QS:
        o = self._c(o)
        return _QS(self.p + o.p, self.q + o.q, self.r)

    __radd__ = __add__

    def __neg__(self) -> _QS:
        return _QS(-self.p, -self.q, self.r)

    def __sub__(self, o: Any) -> _QS:
        return self + (-self._c(o))

    def __rsub__(self, o: Any) -> _QS:
        return self._c(o) - self

    def __mul__(self, o: Any) -> _QS:
        o = self._c(o)
        return _QS(self.p * o.p + self.q * o.q * self.r, self.p * o.q + self.q * o.p, self.r)

    __rmul__ = __mul__

    def inv(self) -> _QS:
        n = self.p * self.p - self.q * self.q * self.r
        if n == 0:
            raise ZeroDivisionError("_QS: division by zero")
        return _QS(self.p / n, -self.q / n, self.r)

    def __truediv__(self, o: Any) -> _QS:
        return self * self._c(o).inv()

    def sign(self) -> int:
        sp_, sq = (self.p > 0) - (self.p < 0), (self.q > 0) - (self.q < 0)
        if sq == 0 or self.r == 0:
            return sp_
        if sp_ == 0 or sp_ == sq:
            return sq
        d = self.p * self.p - self.q * self.q * self.r        # opposite signs
        return sp_ if d > 0 else (-sp_ if d < 0 else 0)

    def is_zero(self) -> bool:
        return self.sign() == 0

    def sympy(self) -> sp.Expr:
        return sp.Rational(self.p.numerator, self.p.denominator) + sp.Rational(
            self.q.numerator, self.q.denominator) * sp.sqrt(sp.Rational(self.r.numerator,
                                                                        self.r.denominator))


def _sweep(N0: int, events: list[tuple[Any, int]], key: Any) -> list[tuple[Any, Any]]:
    """Stable open intervals of (0, inf) from N0 and events (K, dN) (dN = 0: a touch)."""
    events = sorted(events, key=key)
    pts: list[tuple[Any, int]] = []
    for K, dN in events:                        # merge simultaneous events
        if pts and key((pts[-1][0], 0)) == key((K, 0)):
            pts[-1] = (pts[-1][0], pts[-1][1] + dN)
        else:
            pts.append((K, dN))
    bounds: list[Any] = [0] + [p[0] for p in pts] + [math.inf]
    N = [N0]
    for _, dN in pts:
        N.append(N[-1] + dN)
    if min(N) < 0:
        raise ArithmeticError("stable_K_intervals: inconsistent crossing bookkeeping")
    return [(bounds[i], bounds[i + 1]) for i in range(len(N)) if N[i] == 0]


def stable_K_intervals(params: Any, gamma1: float, gamma2: float, gamma3: float
                       ) -> list[StabilityInterval]:
    r"""The open intervals of K in (0, ∞) on which (1.7) is Hurwitz (Borovoy 1990 §§3–9).

    Parameters
    ----------
    params : ManipulatorParams or Plant
    gamma1, gamma2, gamma3 : real
        The parameters of eq. (1.5); ``gamma3 > 0``.  If every input (plant and gammas) is an
        int or Fraction, the computation is **exact** in the quadratic field
        :math:`\mathbb Q(\sqrt D)` and the endpoints are exact sympy numbers; otherwise floats.

    Returns
    -------
    list of StabilityInterval
        Sorted, disjoint; ``[]`` if (1.7) is unstable for every K > 0; the upper end may be
        ``inf`` (``sympy.oo`` on the exact path).

    Raises
    ------
    TypeError
        If ``params`` is not a plant or a gamma is not a real number.
    ValueError
        If a gamma is not finite or ``gamma3 <= 0``.

    Notes
    -----
    The count of right-half-plane roots for small K > 0 is :math:`N_0 = 2` if
    :math:`\gamma_2 > l_1\gamma_1` (initial points, §2), else 0 — the double root at zero moves
    left for :math:`\gamma_1, \gamma_2 > 0` (eq. (6.2)).  On :math:`\gamma_2 = l_1\gamma_1`
    the initial pair :math:`\pm i\sqrt{a_2}` sits on the axis at K = 0 and leaves it as the
    :math:`z_+` pair (to the left) or the :math:`z_-` pair (to the right).  Then the count
    changes by +2 at :math:`K_-`, −2 at :math:`K_+` when these are in (0, ∞) (eqs. (3.1), (4.2)),
    and a double root of (3.2) (D = 0) touches the axis (the point is excluded).

    Examples
    --------
    >>> pl = Plant(2, 1, 1, 1, 1)
    >>> stable_K_intervals(pl, 1, 3, 1)            # gamma2 = l2 gamma1: here K_- = inf
    [StabilityInterval(lower=12/5, upper=oo)]
    >>> stable_K_intervals(pl, 1, 2, Fraction(1, 10))
    [StabilityInterval(lower=0, upper=36/77)]
    >>> stable_K_intervals(pl, -1.0, 1.0, 1.0)     # gamma1 < 0: the coefficient K b2 < 0
    []
    """
    pl = _plant(params)
    check_gammas(gamma1, gamma2, gamma3)
    exact = pl.exact and _all_exact(gamma1, gamma2, gamma3)
    if not (gamma1 > 0 and gamma2 > 0):
        return []
    if not exact:
        c = classify(pl, float(gamma1), float(gamma2), float(gamma3))
        lab = LABELS[int(c.code)]
        Km, Kp = float(c.K_minus), float(c.K_plus)
        iv = {"none": [], "all": [(0.0, math.inf)], "all_but_point": [(0.0, Km), (Km, math.inf)],
              "low": [(0.0, Km)], "two": [(0.0, Km), (Kp, math.inf)], "high": [(Kp, math.inf)],
              "band": [(Kp, Km)]}[lab]
        return [StabilityInterval(lo, hi) for lo, hi in iv]
    a1, a2, a3, b1, b2, b3 = ab_coefficients(pl, gamma1, gamma2, gamma3)
    A = a1 - b1
    B = a3 + a1 * b2 - a2 * b1 - b3
    C = a3 * b2 - a2 * b3
    D = B * B - 4 * A * C
    r = D if D > 0 else Fraction(0)
    s = _QS(0, 1, r)                                   # sqrt(D) (0 if D <= 0)
    zp, zm = (B + s) / (2 * A), (B - s) / (2 * A)
    events: list[tuple[Any, int]] = []
    # N0: initial points; on gamma2 = l1 gamma1 the axis pair leaves as z+ (left) or z- (right)
    if a3 > a1 * a2:
        N0 = 2
    elif a3 < a1 * a2:
        N0 = 0
    else:
        N0 = 2 if (D > 0 and (zm - a2).is_zero()) else 0
    if D >= 0 and B > 0:
        for z, dN in ((zm, 2), (zp, -2)) if D > 0 else ((zp, 0),):
            den = b2 - z
            if den.is_zero():
                continue                               # K = inf: no finite crossing
            K = z * (a2 - z) / den
            if K.sign() > 0:
                events.append((K, dN))
    iv = _sweep(N0, events, lambda e: _Key(e[0]))
    out = []
    for lo, hi in iv:
        lo_s = sp.Integer(0) if lo == 0 else lo.sympy()
        hi_s = sp.oo if hi == math.inf else hi.sympy()
        out.append(StabilityInterval(lo_s, hi_s))
    return out


class _Key:
    """Exact ordering key for _QS numbers of the same field."""

    def __init__(self, v: _QS) -> None:
        self.v = v

    def __lt__(self, o: _Key) -> bool:
        return (self.v - o.v).sign() < 0

    def __eq__(self, o: object) -> bool:
        return isinstance(o, _Key) and (self.v - o.v).is_zero()

    __hash__ = None  # type: ignore[assignment]


