"""The oval O(X, q) = 0 and its rightmost admissible point (Koryukin & Voevoda 2014, (11)–(16),
Theorem 2).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.models.three_mass.symbolic import quadruple_pair_derivation
from rootstab_lib.validation import integer, real_array, real_scalar

__all__ = [
    "CandidateCurves",
    "candidate_curves",
    "OvalFunctions",
    "RefinedOptimum",
    "oval_functions",
    "Candidate",
    "check_t",
    "candidates",
    "NormalisedOptimum",
    "optimal_normalised",
    "refine_optimum",
    "threshold_t0",
    "LineContact",
    "line_contact",
    "ThresholdClosedForm",
    "threshold_t0_closed_form",
]


@dataclass(frozen=True)
class OvalFunctions:
    """Vectorised numpy versions of O, Oq, g2, h1, g1 and z (eq. (9)), from :func:`oval_functions`.

    Parameters
    ----------
    O, Oq, g2, h1, g1, z : callable
        ``f(X, q, t)`` (broadcasting): (11), (16), (14), the factors of (12), and z of (9).
    jac_A, jac_B : callable
        ``J(X, q, t)``: the Jacobians of (O, Oq) and (O, g2) with respect to (X, q).
    RA, RB : ndarray
        Coefficient arrays ``c[i, j]`` of :math:`X^i t^j` of the eliminants.
    q_polys : dict
        ``{"A": [...], "B": [...]}``: Oq and g2 as polynomials in q (coefficient arrays of
        :math:`X^i t^j`, highest power of q first).

    Examples
    --------
    >>> sorted(oval_functions().q_polys)
    ['A', 'B']
    """

    O: Any
    Oq: Any
    g2: Any
    h1: Any
    g1: Any
    z: Any
    jac_A: Any
    jac_B: Any
    RA: Any
    RB: Any
    q_polys: Any


@dataclass(frozen=True)
class RefinedOptimum:
    """The optimum of :func:`optimal_normalised` to many digits (:func:`refine_optimum`).

    Parameters
    ----------
    case : int
        The case of Theorem 2.
    X, q, x, y, z : mpmath.mpf
        The optimum (X = x², q = x² + y²) and the ninth root z.
    F : tuple of mpmath.mpf
        Coefficients of :math:`(S-z)(S^2-2xS+q)^4`, highest first.
    t : sympy.Rational
        The exact t used.

    Examples
    --------
    >>> refine_optimum(sp.Rational(6, 25), dps=30).case
    2
    """

    case: Any
    X: Any
    q: Any
    x: Any
    y: Any
    z: Any
    F: Any
    t: Any



def _poly2(expr: sp.Expr, X: sp.Symbol, t: sp.Symbol) -> np.ndarray:
    """Coefficients c[i, j] of X^i t^j (float)."""
    P = sp.Poly(expr, X, t)
    dx, dt = P.degree(X), P.degree(t)
    out = np.zeros((dx + 1, dt + 1))
    for (i, j), c in P.terms():
        out[i, j] = float(c)
    return out


@functools.lru_cache(maxsize=1)
def oval_functions() -> OvalFunctions:
    """Vectorised numpy versions of O, Oq, g2, h1, z(9) and their derivatives (cached).

    Keys: ``"O", "Oq", "g2", "h1", "g1", "z"`` — callables ``f(X, q, t)`` (broadcasting);
    ``"jac_A"`` / ``"jac_B"`` — the Jacobians of (O, Oq) and (O, g2) with respect to (X, q);
    ``"RA", "RB"`` — coefficient arrays ``c[i, j]`` of :math:`X^i t^j` of the eliminants.

    Returns
    -------
    OvalFunctions
        The callables and coefficient arrays.

    Raises
    ------
    None

    Examples
    --------
    >>> f = oval_functions()
    >>> round(float(f.h1(0.0, 1 / 3, 0.0)), 12)
    0.0
    """
    d = quadruple_pair_derivation()
    _, x, q, z, t, X = d.symbols
    z_X = d.eq9.subs(x, -sp.sqrt(X))
    fns: dict[str, Any] = {}
    for name, ex in (("O", d.O), ("Oq", d.Oq), ("g2", d.g2), ("h1", d.h1),
                     ("g1", d.g1), ("z", z_X)):
        fns[name] = sp.lambdify((X, q, t), ex, "numpy")
    for name, (e1, e2) in (("jac_A", (d.O, d.Oq)), ("jac_B", (d.O, d.g2))):
        J = sp.Matrix([[sp.diff(e1, X), sp.diff(e1, q)], [sp.diff(e2, X), sp.diff(e2, q)]])
        fns[name] = sp.lambdify((X, q, t), J, "numpy")
    fns["RA"] = _poly2(d.RA, X, t)
    fns["RB"] = _poly2(d.RB, X, t)
    fns["q_polys"] = {
        "A": _poly_q(d.Oq, X, q, t),
        "B": _poly_q(d.g2, X, q, t),
    }
    return OvalFunctions(**fns)


def _poly_q(expr: sp.Expr, X: sp.Symbol, q: sp.Symbol, t: sp.Symbol) -> list[np.ndarray]:
    """[c_k[i, j]] with expr = sum_k q^k sum_{ij} c_k[i,j] X^i t^j (k descending)."""
    P = sp.Poly(expr, q)
    return [_poly2(c, X, t) if c.free_symbols else np.array([[float(c)]])
            for c in P.all_coeffs()]


def _eval2(c: np.ndarray, Xv: float, tv: float) -> float:
    return float(np.polynomial.polynomial.polyval2d(Xv, tv, c))


@dataclass(frozen=True)
class Candidate:
    """A point of the oval O(X, q) = 0 that may be the optimum.

    ``kind`` is ``"A"`` (vertical tangent, O = Oq = 0: the paper's (16), case 2) or ``"B"``
    (O = g2 = 0: all 9 roots on one vertical, (15), case 1).  ``feasible`` says whether it
    is an admissible quadruple pair: q > X > 0 (a complex pair with x < 0), h1 > 0 and
    z ≤ x (the ninth root not to the right).

    Parameters
    ----------
    kind : str
        ``"A"`` (O = Oq = 0, (16)) or ``"B"`` (O = g2 = 0, (15)).
    X, q : float
        The point of the oval: :math:`X = x^2`, :math:`q = x^2 + y^2` (eq. (11)).
    z : float
        The ninth root, z of (9).
    g2, h1 : float
        The values of g2 ((14): admissible if :math:`g_2 \\le 0`) and of the factor h1 of (12).
    feasible : bool
        Whether the point is an admissible quadruple pair.

    Examples
    --------
    >>> Candidate("B", 0.02, 0.1, -0.2, 0.0, 1.0, True).feasible
    True
    """

    kind: str
    X: float
    q: float
    z: float
    g2: float
    h1: float
    feasible: bool


def check_t(t: Any) -> float:
    """Validate the parameter :math:`t = b/a^2` of a three-mass plant: real, finite, in [0, 1/3).

    Parameters
    ----------
    t : real
        :math:`t = b/a^2` (Koryukin & Voevoda 2014: :math:`0 < t < 1/3`; 0 is allowed as a limit).

    Returns
    -------
    float
        ``float(t)``.

    Raises
    ------
    TypeError
        If ``t`` is not a real number (bool included).
    ValueError
        If ``t`` is not finite or not in [0, 1/3).

    Examples
    --------
    >>> check_t(0.1)
    0.1
    >>> check_t(0.5)
    Traceback (most recent call last):
    ...
    ValueError: t: a three-mass system has 0 < t < 1/3 (got 0.5)
    """
    tv = real_scalar(t, "t")
    if not 0 <= tv < 1 / 3:
        raise ValueError(f"t: a three-mass system has 0 < t < 1/3 (got {t!r})")
    return tv


def _newton(kind: str, Xv: float, qv: float, tv: float, fns: OvalFunctions
            ) -> tuple[float, float]:
    g = fns.Oq if kind == "A" else fns.g2
    jac = fns.jac_A if kind == "A" else fns.jac_B
    for _ in range(8):
        r = np.array([fns.O(Xv, qv, tv), g(Xv, qv, tv)], dtype=float)
        J = np.array(jac(Xv, qv, tv), dtype=float)
        try:
            step = np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            break
        Xv, qv = Xv - step[0], qv - step[1]
        if abs(step[0]) + abs(step[1]) < 1e-15 * (1 + abs(Xv) + abs(qv)):
            break
    return float(Xv), float(qv)


def candidates(t: float) -> list[Candidate]:
    """All candidate optima of the normalised problem for this t (both kinds).

    X runs over the real positive roots of the eliminants RA (kind A) and RB (kind B); for
    each, q is the common real root in q of O and Oq (resp. g2), found among the roots of
    the lower-degree polynomial as the one where :math:`|O|` is smallest, then both are polished by
    Newton's method on the 2×2 system.  Correct because every point with O = Oq = 0
    (resp. O = g2 = 0) has X a root of the resultant in q.

    Parameters
    ----------
    t : real
        The shape parameter :math:`t = b/a^2`.

    Returns
    -------
    float
        ``float(t)``.

    Raises
    ------
    TypeError
        If ``t`` is not a real number.
    ValueError
        If ``t`` is not finite or outside [0, 1/3) (t = 0 is the limit case of Fig. 2).

    Examples
    --------
    >>> [(c.kind, round(c.X, 5)) for c in candidates(0.24) if c.feasible]
    [('A', 0.02315), ('B', 0.02285)]
    """
    tv = check_t(t)
    if 1 / 3 - tv < 1e-3:
        return _candidates_mp(tv)
    fns = oval_functions()
    out: list[Candidate] = []
    for kind, RX in (("A", fns.RA), ("B", fns.RB)):
        cX = np.polynomial.polynomial.polyval(tv, RX.T)  # coefficient of X^i
        roots = np.roots(cX[::-1]) if np.any(cX[1:] != 0) else np.array([])
        # Close real roots (near t = 1/3 the two vertical tangents merge) may come out as a
        # complex pair with a small imaginary part: start Newton from re ± |im| as well.
        starts: list[float] = []
        for r in roots:
            if r.real <= 0 or abs(r.imag) > 0.5 * abs(r.real):
                continue
            starts += [r.real] if abs(r.imag) < 1e-12 * abs(r.real) else [
                r.real - abs(r.imag), r.real, r.real + abs(r.imag)]
        found: list[tuple[float, float]] = []
        for X0 in starts:
            qc = [_eval2(c, X0, tv) for c in fns.q_polys[kind]]
            qs = [w.real for w in np.roots(qc) if abs(w.imag) < 1e-3 * max(1.0, abs(w))]
            if not qs:
                continue
            q0 = min(qs, key=lambda w: abs(fns.O(X0, w, tv)))
            Xv, qv = _newton(kind, X0, q0, tv, fns)
            g = fns.Oq if kind == "A" else fns.g2
            res = abs(float(fns.O(Xv, qv, tv))) + abs(float(g(Xv, qv, tv)))
            if not (Xv > 0 and res < 1e-11):
                continue
            if any(abs(Xv - X1) <= 1e-12 * max(Xv, 1e-300) + 1e-15 and abs(qv - q1) < 1e-9
                   for X1, q1 in found):
                continue
            found.append((Xv, qv))
            h1 = float(fns.h1(Xv, qv, tv))
            g2 = float(fns.g2(Xv, qv, tv))
            zv = float(fns.z(Xv, qv, tv)) if abs(h1) > 1e-300 else -math.inf
            tol = 1e-13
            feasible = qv > Xv and h1 > 0 and (g2 <= tol if kind == "A" else True)
            out.append(Candidate(kind, Xv, qv, zv, g2, h1, bool(feasible)))
    return out


@functools.lru_cache(maxsize=1)
def _mp_functions() -> dict[str, Any]:
    d = quadruple_pair_derivation()
    _, x, q, z, t, X = d.symbols
    out: dict[str, Any] = {}
    for name in ("O", "Oq", "g2", "h1"):
        out[name] = sp.lambdify((X, q, t), getattr(d, name), "mpmath")
    out["z"] = sp.lambdify((X, q, t), d.eq9.subs(x, -sp.sqrt(X)), "mpmath")
    return out


def _candidates_mp(tv: float) -> list[Candidate]:
    """:func:`candidates` in 60-digit arithmetic, for t close to 1/3.

    There the optimum has X = O(1/3 − t) and the two vertical tangents of the shrinking
    oval nearly coincide, so evaluating the eliminants' coefficients at t in double
    precision loses all digits to cancellation.  Here t is taken as the exact rational
    value of the double, the eliminants are specialised exactly (sympy), their roots found
    by ``mpmath.polyroots`` and each point polished by ``mpmath.findroot``.
    """
    import mpmath as mp

    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d.symbols
    tr = sp.Rational(tv)
    f = _mp_functions()
    out: list[Candidate] = []
    with mp.workdps(60):
        tm_ = mp.mpf(tr.p) / tr.q
        for kind, R, G in (("A", d.RA, "Oq"), ("B", d.RB, "g2")):
            coeffs = [mp.mpf(c.p) / c.q for c in sp.Poly(R.subs(t, tr), X).all_coeffs()]
            try:
                roots = mp.polyroots(coeffs, maxsteps=400, extraprec=400)
            except mp.libmp.NoConvergence:  # pragma: no cover - not seen in practice
                continue
            found: list[Any] = []
            for r in roots:
                if mp.re(r) <= 0 or abs(mp.im(r)) > mp.mpf(10) ** -30 * abs(r):
                    continue
                Xr = mp.re(r)
                qpoly = sp.Poly(getattr(d, G).subs({t: tr}), q)
                qc = [sp.lambdify(X, c, "mpmath")(Xr) if c.free_symbols else mp.mpf(
                    sp.Rational(c).p) / sp.Rational(c).q for c in qpoly.all_coeffs()]
                qs = [mp.re(w) for w in mp.polyroots(qc, maxsteps=200, extraprec=200)
                      if abs(mp.im(w)) < mp.mpf(10) ** -20]
                if not qs:
                    continue
                q0 = min(qs, key=lambda w: abs(f["O"](Xr, w, tm_)))
                try:
                    gG = f[G]
                    Xs, qs_ = mp.findroot(
                        lambda a, b, gG=gG: (f["O"](a, b, tm_), gG(a, b, tm_)), (Xr, q0))
                except (ValueError, ZeroDivisionError):
                    Xs, qs_ = Xr, q0
                if any(abs(Xs - X1) < mp.mpf(10) ** -40 for X1 in found):
                    continue
                found.append(Xs)
                h1 = f["h1"](Xs, qs_, tm_)
                g2 = f["g2"](Xs, qs_, tm_)
                zv = f["z"](Xs, qs_, tm_) if h1 != 0 else -mp.inf
                feasible = qs_ > Xs and h1 > 0 and (g2 <= 0 if kind == "A" else True)
                out.append(Candidate(kind, float(Xs), float(qs_), float(zv), float(g2),
                                     float(h1), bool(feasible)))
    return out


@dataclass(frozen=True)
class NormalisedOptimum:
    """The optimal quadruple-pair polynomial :math:`F(S) = (S-z)(S^2-2xS+q)^4` for one t.

    Parameters
    ----------
    t : float
        :math:`t = b/a^2`.
    case : int
        The case of Theorem 2 (1: all roots on one vertical, 2: the ninth root to the left).
    X, q, x, y, z : float
        The optimum: :math:`X = x^2`, :math:`q = x^2 + y^2`, the pair :math:`x \\pm iy` and the
        ninth root z (S = s/√a).
    F : ndarray
        Coefficients of F(S), highest power first.
    candidates : tuple of Candidate
        All candidates of :func:`candidates` (default empty).

    Examples
    --------
    >>> optimal_normalised(0.1).case
    1
    """

    t: float
    case: int
    X: float
    q: float
    x: float
    y: float
    z: float
    F: np.ndarray = field(repr=False)
    candidates: tuple[Candidate, ...] = field(repr=False, default=())


def _F_coeffs(x: float, q: float, z: float) -> np.ndarray:
    quad = np.array([1.0, -2 * x, q])
    F = np.array([1.0, -z])
    for _ in range(4):
        F = np.polymul(F, quad)
    return F


def optimal_normalised(t: float) -> NormalisedOptimum:
    """The most stable polynomial with the links (6) and a quadruple pair (Theorem 2).

    The admissible set is the part of the oval O(X, q) = 0 with q > X, h1 > 0, g2 ≤ 0; the
    degree of stability is :math:`-x = \\sqrt X`, so we want its largest X.  A maximum of X
    on this piece of curve is either a vertical tangent (O = Oq = 0, kind A) satisfying
    g2 ≤ 0, or an end point on g2 = 0 (kind B, where z = x).  Both sets are computed by
    :func:`candidates` and the admissible point with the largest X is taken — without
    assuming which case of Theorem 2 applies (so the theorem is checked, not used).
    ``case`` is 1 for kind B, 2 for kind A.

    Parameters
    ----------
    t : float
        In [0, 1/3).

    Returns
    -------
    NormalisedOptimum
        The optimum and all candidates.

    Raises
    ------
    TypeError, ValueError
        As :func:`check_t`.
    ArithmeticError
        If no admissible point is found (not seen for t in [0, 1/3)).

    Examples
    --------
    >>> o = optimal_normalised(0.24)
    >>> o.case, round(o.X, 5), round(o.q, 4), round(o.z, 4)
    (2, 0.02315, 0.3591, -0.2453)
    >>> optimal_normalised(0.1).case
    1
    """
    tv = check_t(t)
    cands = candidates(tv)
    feas = [c for c in cands if c.feasible]
    if not feas:
        raise ArithmeticError(f"t: no admissible quadruple-pair point found for t={tv!r}")
    best = max(feas, key=lambda c: c.X)
    x = -math.sqrt(best.X)
    y = math.sqrt(best.q - best.X)
    z = x if best.kind == "B" else best.z
    return NormalisedOptimum(tv, 1 if best.kind == "B" else 2, best.X, best.q, x, y, z,
                             _F_coeffs(x, best.q, z), tuple(cands))


def refine_optimum(t: Any, dps: int = 50) -> RefinedOptimum:
    """The optimum of :func:`optimal_normalised` to ``dps`` digits (mpmath).

    ``t`` may be a float or an exact rational (``sympy.Rational``/``Fraction``).  Newton's
    method (``mpmath.findroot``) on O = Oq = 0 (case 2) or O = g2 = 0 (case 1) from the
    double-precision point; returns mpf values ``X, q, x, y, z`` and the coefficient list
    ``F`` of :math:`(S-z)(S^2-2xS+q)^4` (highest first), and ``case``.

    Parameters
    ----------
    t : float, Fraction or sympy.Rational
        In [0, 1/3).
    dps : int
        Digits (>= 15).

    Returns
    -------
    RefinedOptimum
        mpf values at ``dps`` digits.

    Raises
    ------
    TypeError
        If ``t`` is not a real number.
    ValueError
        If ``t`` is not finite or out of range, or ``dps < 15``.

    Examples
    --------
    >>> r = refine_optimum(sp.Rational(6, 25), dps=30)
    >>> r.case, str(r.x)[:14]
    (2, '-0.15215812773')
    """
    import mpmath as mp

    dps = integer(dps, "dps", minimum=15, maximum=10_000)
    check_t(real_scalar(t, "t"))           # NaN, inf and t outside [0, 1/3) are rejected
    tr = sp.Rational(t)
    opt = optimal_normalised(float(tr))
    f = _mp_functions()
    G = f["Oq"] if opt.case == 2 else f["g2"]
    with mp.workdps(dps + 10):
        tm_ = mp.mpf(tr.p) / tr.q
        Xs, qs = mp.findroot(lambda a, b: (f["O"](a, b, tm_), G(a, b, tm_)), (opt.X, opt.q))
        x = -mp.sqrt(Xs)
        y = mp.sqrt(qs - Xs)
        z = x if opt.case == 1 else f["z"](Xs, qs, tm_)
        F = [mp.mpf(1), -z]
        quad = [mp.mpf(1), -2 * x, qs]
        for _ in range(4):
            F = [sum(F[i] * quad[k - i] for i in range(len(F)) if 0 <= k - i < 3)
                 for k in range(len(F) + 2)]
    with mp.workdps(dps):
        return RefinedOptimum(case=opt.case, X=+Xs, q=+qs, x=+x, y=+y, z=+z,
                              F=tuple(+c for c in F), t=tr)


@functools.lru_cache(maxsize=4)
def threshold_t0(dps: int = 30) -> Any:
    """The threshold t0 of Theorem 2 (≈ 0.201), as an ``mpmath.mpf`` with ``dps`` digits.

    At t0 the hyperbola g2 = 0 passes through the vertical-tangent point of the oval: the
    solution of O = Oq = g2 = 0 in (X, q, t), found by ``mpmath.findroot`` (Newton) from the
    double-precision crossing of the two candidates; its quadratic convergence gives the
    requested digits.

    Parameters
    ----------
    dps : int
        Digits (>= 15).

    Returns
    -------
    mpmath.mpf
        t0.

    Raises
    ------
    ValueError
        If ``dps`` is not an integer >= 15.

    Examples
    --------
    >>> print(str(threshold_t0())[:12])
    0.2012637170
    """
    import mpmath as mp

    dps = integer(dps, "dps", minimum=15, maximum=10_000)
    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d.symbols
    fs = sp.lambdify((X, q, t), [d.O, d.Oq, d.g2], "mpmath")
    # start: the kind-A point at t = 0.2 (close to the crossing)
    A = [c for c in candidates(0.2) if c.kind == "A" and c.feasible]
    start = max(A, key=lambda c: c.X) if A else Candidate("A", 0.0366, 0.367, 0, 0, 0, True)
    with mp.workdps(dps + 10):
        sol = mp.findroot(lambda a, b, c: fs(a, b, c), (start.X, start.q, 0.2))
        t0 = sol[2]
    with mp.workdps(dps):
        return +t0



@dataclass(frozen=True)
class CandidateCurves:
    """The two kinds of candidate optima as functions of t (:func:`candidate_curves`).

    Parameters
    ----------
    t : ndarray
        The values of t.
    x_A : ndarray
        :math:`x = -\\sqrt X` of the rightmost vertical tangent of the oval (kind A, (16)) that
        is a complex pair with h1 > 0 — *whatever the sign of g2* (NaN if none).
    g2_A : ndarray
        g2 at that point: > 0 means the ninth root is to the right (inadmissible, (14)).
    x_B : ndarray
        x of the rightmost admissible kind-B point (O = g2 = 0, (15); NaN if none).

    Examples
    --------
    >>> candidate_curves([0.24]).t.tolist()
    [0.24]
    """

    t: np.ndarray
    x_A: np.ndarray
    g2_A: np.ndarray
    x_B: np.ndarray


def candidate_curves(t: Any) -> CandidateCurves:
    r"""The rightmost kind-A and kind-B candidates of :func:`candidates` for each t.

    The curves behind Theorem 2: for t > t0 the optimum is the vertical tangent (kind A), for
    t < t0 that point has g2 > 0 (the ninth root would be to the right of the pair, (14)), and
    the optimum moves to the intersection with g2 = 0 (kind B).  Kind A is filtered by the
    admissibility conditions q > X (a complex pair) and h1 > 0 only, so that ``g2_A`` shows
    where the third condition g2 ≤ 0 fails.

    Parameters
    ----------
    t : array_like
        1-D values of t in [0, 1/3).

    Returns
    -------
    CandidateCurves
        ``x_A``, ``g2_A``, ``x_B`` (NaN where no candidate of that kind exists).

    Raises
    ------
    TypeError
        If ``t`` is not numeric.
    ValueError
        If ``t`` is not 1-D or an entry is outside [0, 1/3) (as :func:`check_t`).

    Examples
    --------
    >>> c = candidate_curves([0.1, 0.24])
    >>> bool(c.g2_A[0] > 0), bool(c.g2_A[1] <= 0), round(float(c.x_A[1]), 5)
    (True, True, -0.15216)
    """
    ts = real_array(t, "t", ndim=1)
    xA, g2A, xB = (np.full(ts.shape, np.nan) for _ in range(3))
    for i, tv in enumerate(ts):
        cands = candidates(check_t(float(tv)))
        A = [c for c in cands if c.kind == "A" and c.q > c.X and c.h1 > 0]
        B = [c.X for c in cands if c.kind == "B" and c.feasible]
        if A:
            cA = max(A, key=lambda c: c.X)
            xA[i], g2A[i] = -math.sqrt(cA.X), cA.g2
        if B:
            xB[i] = -math.sqrt(max(B))
    return CandidateCurves(ts, xA, g2A, xB)


@dataclass(frozen=True)
class LineContact:
    """Where the oval touches the line h1 = 4X + 3q − 1 = 0, and z of (9) on its two arcs
    (:func:`line_contact`).

    Parameters
    ----------
    t : float
        :math:`t = b/a^2`.
    X, q : float
        The contact point (h1 = 0 and the square of (12) vanish there, and so does the
        numerator of (9): z is 0/0).
    rel : float
        The relative step along X to the two arcs.
    z_right, g2_right : float
        z of (9) and g2 of (14) on the arc at ``X (1 + rel)`` (g2 < 0: admissible).
    z_left, g2_left : float
        The same on the arc at ``X (1 - rel)`` (g2 > 0: the ninth root to the right).

    Examples
    --------
    >>> c = line_contact(0.0)
    >>> round(c.X * 28, 9), round(c.q * 7, 9)          # X = 1/28, q = 2/7 at t = 0
    (1.0, 2.0)
    """

    t: float
    X: float
    q: float
    rel: float
    z_right: float
    g2_right: float
    z_left: float
    g2_left: float


@functools.lru_cache(maxsize=1)
def _contact_polys() -> tuple[Any, Any]:
    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d.symbols
    square = 112 * X**2 + 48 * X * q - 6 * q**2 - 8 * X + 4 * q + t - 1    # (12), left
    on_line = sp.Poly(sp.expand(square.subs(q, (1 - 4 * X) / 3)), X)
    cX = sp.lambdify(t, on_line.all_coeffs(), "numpy")
    cq = sp.lambdify((X, t), sp.Poly(d.O, q).all_coeffs(), "numpy")
    return cX, cq


def line_contact(t: Any, rel: Any = 1e-4) -> LineContact:
    r"""The point where the oval O = 0 touches the line :math:`h_1 = 4X + 3q - 1 = 0`, and the
    ninth root z of (9) on the oval just right and just left of it.

    On the line, (12) reads :math:`S^2 = 0` (S the bracket of (12)), so the oval meets the
    line only where S = 0 too, and touches it there (:math:`O = S^2 - 64Xh_1g_1` with
    :math:`g_1 > 0`).  The numerator of (9) is :math:`N = 32Xh_1 - S` (sympy:
    :math:`N + S = 32Xh_1`), so z is 0/0 at the contact point, and on the oval
    :math:`S = \pm 8\sqrt{Xh_1g_1}` gives :math:`z = N/(8|x|h_1) 	o \mp\infty` on the two arcs:
    **−∞ on the admissible arc** (g2 < 0, larger X) and **+∞ on the other** (g2 > 0) — the
    paper's "z → −∞ as the oval approaches the line" holds on one side only (Koryukin &
    Voevoda 2014, text after Fig. 2).

    Parameters
    ----------
    t : float
        :math:`t = b/a^2 \in [0, 0.33]` (closer to 1/3 the oval is too small for double
        precision).
    rel : float, default 1e-4
        The relative step along X from the contact point to the two arcs (in (0, 1e-2]).

    Returns
    -------
    LineContact
        The contact point and z, g2 on both arcs.

    Raises
    ------
    TypeError
        If ``t`` or ``rel`` is not a real number.
    ValueError
        If ``t`` is outside [0, 0.33], ``rel`` is not in (0, 1e-2], or no contact point with
        q > X > 0 exists (not seen).

    Examples
    --------
    >>> c = line_contact(0.24)
    >>> c.z_right < -1e3 < 1e3 < c.z_left, c.g2_right < 0 < c.g2_left
    (True, True)
    """
    from rootstab_lib.validation import positive

    tv = check_t(t)
    if tv > 0.33:
        raise ValueError(f"t: line_contact works in double precision, for t <= 0.33 (got {t!r})")
    step = positive(rel, "rel")
    if step > 1e-2:
        raise ValueError(f"rel: must be small, in (0, 1e-2] (got {rel!r})")
    cX, cq = _contact_polys()
    roots = np.roots(np.array(cX(tv), dtype=float))
    pts = [(r.real, (1 - 4 * r.real) / 3) for r in roots
           if abs(r.imag) < 1e-12 and r.real > 0 and (1 - 4 * r.real) / 3 > r.real]
    if not pts:
        raise ValueError(f"t: no contact point of the oval and the line for t={tv!r}")
    Xc, qc = pts[0]
    fns = oval_functions()
    vals = []
    for Xv in (Xc * (1 + step), Xc * (1 - step)):
        qs = [w.real for w in np.roots(np.array(cq(Xv, tv), dtype=float))
              if abs(w.imag) <= 1e-6 * abs(w)]
        if not qs:
            raise ValueError(f"t: the oval has no point at X = {Xv!r} near the line")
        qv = min(qs, key=lambda w: abs(w - qc))
        vals += [float(fns.z(Xv, qv, tv)), float(fns.g2(Xv, qv, tv))]
    return LineContact(tv, float(Xc), float(qc), step, *vals)


@dataclass(frozen=True)
class ThresholdClosedForm:
    """The threshold t0 of Theorem 2 as an algebraic number (:func:`threshold_t0_closed_form`).

    Parameters
    ----------
    polynomial : sympy.Poly
        The irreducible integer polynomial in t with root t0.
    value : sympy.Expr
        t0 in radicals (exact).

    Examples
    --------
    >>> threshold_t0_closed_form().polynomial.degree()
    2
    """

    polynomial: Any
    value: Any


@functools.lru_cache(maxsize=1)
def threshold_t0_closed_form() -> ThresholdClosedForm:
    r"""The threshold :math:`t_0 \approx 0.201` of Theorem 2 in closed form.

    :math:`t_0` is where O = O_q = g_2 = 0 ((11), (16), (15)) has a common solution.
    Eliminating q by the resultants :math:`\operatorname{res}_q(O, g_2)` and
    :math:`\operatorname{res}_q(O_q, g_2)` and then X by the resultant of their factors gives
    polynomials in t alone (exact, sympy); the irreducible factor with the Newton solution
    :func:`threshold_t0` as a root is a **quadratic**, so t0 is a quadratic surd.  Correct
    because a common zero of the three polynomials is a common zero of the resultants (which
    lie in the ideal they generate); the factor is picked by its root, not assumed.

    Returns
    -------
    ThresholdClosedForm
        The polynomial and the exact value.

    Raises
    ------
    ArithmeticError
        If no factor has the numerical t0 as a root (not seen).

    Examples
    --------
    >>> cf = threshold_t0_closed_form()
    >>> cf.value
    52634/185983 - 473*sqrt(1033)/185983
    >>> abs(float(cf.value) - float(threshold_t0())) < 1e-15
    True
    """
    import mpmath as mp

    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d.symbols
    t0 = threshold_t0(30)
    factors_1 = [f for f, _ in sp.factor_list(sp.resultant(d.O, d.g2, q))[1] if f.has(X, t)]
    factors_2 = [f for f, _ in sp.factor_list(sp.resultant(d.Oq, d.g2, q))[1] if f.has(X, t)]
    for f1 in factors_1:
        for f2 in factors_2:
            if not (f1.has(X) and f2.has(X)):
                continue
            for g, _ in sp.factor_list(sp.resultant(f1, f2, X))[1]:
                if not g.has(t):
                    continue
                P = sp.Poly(g, t)
                for root in sp.solve(P.as_expr(), t):
                    val = sp.N(root, 40)
                    with mp.workdps(30):
                        if (abs(sp.im(val)) < 1e-25
                                and abs(mp.mpf(str(sp.re(val))) - t0) < mp.mpf(10) ** -20):
                            return ThresholdClosedForm(P, sp.radsimp(root))
    raise ArithmeticError("no factor of the eliminant has t0 as a root")
