r"""Polynomials: coefficients, the Routh table, the Hurwitz test, the spectral abscissa.

Generic methods used by every chapter.  **Coefficients are given highest power first**, as
the papers write them: ``[a0, a1, ..., an]`` is

.. math:: f(p) = a_0 p^n + a_1 p^{n-1} + \dots + a_n .

Representation
--------------
:func:`as_coeffs` turns every accepted input into a frozen :class:`Coeffs` with one of three
*kinds*:

``"rational"``
    ints, :class:`fractions.Fraction`, numpy integer arrays, sympy ``Integer``/``Rational``.
    ``values`` is a tuple of sympy ``Rational``; every decision (Routh, Hurwitz, root counts)
    is **exact**.
``"float"``
    at least one float (python, numpy or sympy ``Float``) and no free symbols.  ``values`` is a
    read-only ``numpy.float64`` array.  Decisions are taken *exactly on the binary values of
    the floats* (each float is an exact dyadic rational, :class:`fractions.Fraction` converts it
    without error) **with a safety margin** ``delta = tol * R`` (see :func:`is_hurwitz`), so a
    root that the rounding of the coefficients may have pushed across the imaginary axis is
    reported as marginal, not as stable.
``"symbolic"``
    sympy expressions with free symbols (or exact irrational numbers such as ``sqrt(2)``).
    ``values`` is a tuple of sympy expressions.  :func:`routh_table`, :func:`hurwitz_matrix`,
    :func:`hurwitz_determinants`, :func:`polyval`, :func:`polyadd`, :func:`polymul` work
    symbolically (for the chapters that derive stability conditions by hand); the numerical
    decisions (:func:`is_hurwitz`, root counts, :func:`spectral_abscissa`) need numbers and raise
    ``TypeError``.

Nothing is stripped silently: a zero leading coefficient is an error, not a lower degree.

Public API
----------
=========================================================  =====================================
``as_coeffs(coeffs, *, name="coeffs", var=None)``           validate -> :class:`Coeffs`
``routh_table(coeffs)``                                     :class:`RouthTable` (exact, singular
                                                            cases handled, symbolic allowed)
``is_hurwitz(coeffs, *, tol=None)``                         all roots in ``Re z < 0``
``root_counts(coeffs, *, tol=None)``                        :class:`RootCounts` (left, axis, right)
``count_rhp_roots(coeffs, *, tol=None)``                    roots with ``Re z > 0``
``count_imaginary_axis_roots(coeffs, *, tol=None)``         roots with ``Re z = 0``
``hurwitz_matrix(coeffs)``, ``hurwitz_determinants(coeffs)``  ``H`` and ``Delta_1..Delta_n``
``spectral_abscissa(coeffs, *, mp_dps=None)``               ``max Re z`` (float)
``poly_from_roots(roots, *, tol=1e-9)``                     monic real coefficients
``polyval(coeffs, x)``, ``polyadd(a, b, *, trim=True)``,    exactness-preserving helpers
``polymul(a, b)``, ``pad(*coeffs, length=None)``,
``to_sympy_poly(coeffs, var=None)``, ``root_scale(coeffs)``
=========================================================  =====================================

Why exact arithmetic: Bendrikov & Fonseca Araujo (1971, introduction) note that the
Routh–Hurwitz route is "practically of little use" for high-order systems; in floating point
the Routh table of, e.g., the class [12; 0] example loses many digits to cancellation and its
singular cases cannot be recognised.  In rational arithmetic the table is exact, the singular
cases are detected exactly, and a degree-12 table costs well under a millisecond.

References: E. J. Routh, *A Treatise on the Stability of a Given State of Motion* (1877);
A. Hurwitz, Math. Ann. 46 (1895); A. Liénard & M. H. Chipart, J. Math. Pures Appl. (1914);
F. R. Gantmacher, *The Theory of Matrices*, vol. 2, ch. XV (Routh–Hurwitz, Cauchy indices,
Orlando's formula); M. Fujiwara, Tôhoku Math. J. 10 (1916) (root bound).

Examples
--------
>>> from fractions import Fraction
>>> c = as_coeffs([1, Fraction(1, 2), 3])
>>> c.kind, c.degree, c.values
('rational', 2, (1, 1/2, 3))
>>> as_coeffs([1.0, 2, 3]).values
array([1., 2., 3.])
>>> is_hurwitz([1, 2, 3]), is_hurwitz([1, 1, 2, 24])
(True, False)
>>> count_rhp_roots([1, 1, 2, 24])
2
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Literal

import mpmath
import numpy as np
import sympy
from sympy.polys.fields import field as sympy_field

__all__ = [
    "Coeffs",
    "RootCounts",
    "RouthTable",
    "DEFAULT_FLOAT_TOL",
    "as_coeffs",
    "routh_table",
    "is_hurwitz",
    "count_rhp_roots",
    "count_imaginary_axis_roots",
    "root_counts",
    "hurwitz_matrix",
    "hurwitz_determinants",
    "spectral_abscissa",
    "poly_from_roots",
    "polyval",
    "polyadd",
    "polymul",
    "pad",
    "to_sympy_poly",
    "root_scale",
    "batch_companion_roots",
]

#: Default relative margin for float input (see :func:`is_hurwitz`).
DEFAULT_FLOAT_TOL = 1e-10

#: The default polynomial variable (the papers write polynomials in ``p``).
P = sympy.Symbol("p")

#: The positive infinitesimal of the epsilon method in :func:`routh_table`.
EPS = sympy.Symbol("epsilon", positive=True)

#: The field QQ(epsilon) in which numeric Routh tables are computed (fast exact arithmetic).
_EPS_FIELD = sympy_field([EPS], sympy.QQ)

Kind = Literal["rational", "float", "symbolic"]


# --------------------------------------------------------------------------------------------
# Coefficients
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Coeffs:
    """Validated polynomial coefficients, highest power first.

    Attributes
    ----------
    values : tuple of sympy.Expr or numpy.ndarray
        Tuple of sympy ``Rational`` (kind ``"rational"``), tuple of sympy expressions
        (kind ``"symbolic"``) or a read-only ``float64`` array (kind ``"float"``).
    kind : {"rational", "float", "symbolic"}
    name : str
        The argument name used in error messages.
    """

    values: Any
    kind: Kind
    name: str = "coeffs"

    @property
    def exact(self) -> bool:
        """True for rational and symbolic coefficients (no rounding anywhere)."""
        return self.kind != "float"

    @property
    def degree(self) -> int:
        """Degree n (the leading coefficient is nonzero by construction)."""
        return len(self.values) - 1

    def __len__(self) -> int:
        return len(self.values)

    def __iter__(self):
        return iter(self.values)

    def __repr__(self) -> str:
        vals = [float(v) for v in self.values] if self.kind == "float" else list(self.values)
        return f"Coeffs({vals}, kind={self.kind!r})"

    def to_float(self) -> np.ndarray:
        """Coefficients as a ``float64`` array (``TypeError`` for free symbols)."""
        if self.kind == "float":
            return np.array(self.values, dtype=float)
        _require_numeric(self, "to_float")
        return np.array([float(v) for v in self.values], dtype=float)

    def to_fractions(self) -> list[Fraction]:
        """Exact rational values (floats converted exactly: a float is a dyadic rational)."""
        if self.kind == "float":
            return [Fraction(float(v)) for v in self.values]
        if self.kind == "rational":
            return [Fraction(int(v.p), int(v.q)) for v in self.values]
        raise TypeError(f"{self.name}: symbolic/irrational coefficients have no exact fraction")

    def to_sympy(self, var: sympy.Symbol | None = None) -> sympy.Expr:
        """The polynomial as a sympy expression in ``var`` (default symbol ``p``)."""
        var = P if var is None else var
        n = self.degree
        vals = self.values
        if self.kind == "float":
            vals = [sympy.Float(float(v)) for v in vals]
        return sympy.Add(*[c * var ** (n - i) for i, c in enumerate(vals)])


def _is_bool(x: Any) -> bool:
    return isinstance(x, (bool, np.bool_)) or (isinstance(x, sympy.Basic) and x.is_Boolean)


_BAD_SYMPY = (sympy.nan, sympy.oo, -sympy.oo, sympy.zoo)


def _convert_scalar(x: Any, name: str, i: int) -> tuple[Any, Kind]:
    """One coefficient -> (value, kind); value is sympy for exact kinds, float for floats."""
    where = f"{name}[{i}]"
    if _is_bool(x):
        raise TypeError(f"{where}: bool is not a coefficient (got {x!r})")
    if isinstance(x, (str, bytes)):
        raise TypeError(f"{where}: strings are not coefficients (got {x!r})")
    if isinstance(x, (int, np.integer)):
        return sympy.Integer(int(x)), "rational"
    if isinstance(x, Fraction):
        return sympy.Rational(x.numerator, x.denominator), "rational"
    if isinstance(x, (float, np.floating)):
        xf = float(x)
        if not math.isfinite(xf):
            raise ValueError(f"{where}: coefficients must be finite (got {xf})")
        return xf, "float"
    if isinstance(x, (complex, np.complexfloating)):
        raise TypeError(f"{where}: coefficients must be real (got complex {x!r})")
    if isinstance(x, sympy.Basic):
        if not isinstance(x, sympy.Expr):
            raise TypeError(f"{where}: not a sympy expression (got {type(x).__name__})")
        if x.has(*_BAD_SYMPY):
            raise ValueError(f"{where}: coefficients must be finite (got {x})")
        if x.is_Rational:
            return sympy.Rational(x), "rational"
        if x.is_Float:
            return float(x), "float"
        if x.has(sympy.I) or x.is_real is False:
            raise TypeError(f"{where}: coefficients must be real (got {x})")
        if x.is_number:
            # exact irrational constant (sqrt(2), pi): exact but not rational
            return x, "symbolic"
        return x, "symbolic"
    if isinstance(x, numbers.Rational):  # other rational types
        return sympy.Rational(int(x.numerator), int(x.denominator)), "rational"
    if isinstance(x, numbers.Real):
        return _convert_scalar(float(x), name, i)
    raise TypeError(f"{where}: unsupported coefficient type {type(x).__name__}")


def _from_sympy_expr(expr: sympy.Expr, var: sympy.Symbol | None, name: str) -> list:
    free = expr.free_symbols
    if var is None:
        if len(free) != 1:
            raise ValueError(
                f"{name}: a sympy expression must be in exactly one symbol, or pass var= "
                f"(free symbols: {sorted(map(str, free))})"
            )
        var = next(iter(free))
    try:
        poly = sympy.Poly(expr, var)
    except sympy.PolynomialError as err:
        raise ValueError(f"{name}: not a polynomial in {var}: {err}") from None
    return poly.all_coeffs()


def _parse(
    coeffs: Any, name: str, var: sympy.Symbol | None, strict_leading: bool
) -> Coeffs:
    if not isinstance(name, str):
        raise TypeError("name: must be a string")
    if isinstance(coeffs, Coeffs):
        if coeffs.name == name:
            return coeffs
        return Coeffs(coeffs.values, coeffs.kind, name)
    if coeffs is None:
        raise TypeError(f"{name}: expected a sequence of coefficients, got None")
    if isinstance(coeffs, sympy.Poly):
        if var is not None:
            items = sympy.Poly(coeffs.as_expr(), var).all_coeffs()
        elif len(coeffs.gens) != 1:
            raise ValueError(f"{name}: multivariate Poly; pass var= (gens {coeffs.gens})")
        else:
            items = coeffs.all_coeffs()
    elif isinstance(coeffs, sympy.Expr):
        items = _from_sympy_expr(coeffs, var, name)
    elif isinstance(coeffs, (str, bytes)):
        raise TypeError(f"{name}: expected a sequence of coefficients, got a string")
    elif isinstance(coeffs, np.ndarray):
        if coeffs.ndim != 1:
            raise ValueError(f"{name}: must be a 1-D array (got shape {coeffs.shape})")
        k = coeffs.dtype.kind
        if k == "b":
            raise TypeError(f"{name}: boolean arrays are not coefficients")
        if k == "c":
            raise TypeError(f"{name}: coefficients must be real (got a complex array)")
        if k not in "iufO":
            raise TypeError(f"{name}: unsupported array dtype {coeffs.dtype}")
        items = list(coeffs)
    elif isinstance(coeffs, (Sequence, Iterable)) and not isinstance(coeffs, (dict, set)):
        items = list(coeffs)
    else:
        raise TypeError(
            f"{name}: expected a list/tuple/1-D array of coefficients, a sympy Poly or "
            f"expression, got {type(coeffs).__name__}"
        )
    if len(items) == 0:
        raise ValueError(f"{name}: empty coefficient list")
    conv = [_convert_scalar(x, name, i) for i, x in enumerate(items)]
    kinds = {k for _, k in conv}
    if "symbolic" in kinds:
        vals = tuple(sympy.Float(v) if k == "float" else v for v, k in conv)
        kind: Kind = "symbolic"
        lead_zero = sympy.simplify(vals[0]) == 0
    elif "float" in kinds:
        arr = np.array([float(v) for v, _ in conv], dtype=float)
        arr.setflags(write=False)
        vals = arr
        kind = "float"
        lead_zero = arr[0] == 0.0
    else:
        vals = tuple(v for v, _ in conv)
        kind = "rational"
        lead_zero = vals[0] == 0
    if strict_leading and lead_zero:
        raise ValueError(f"{name}: leading coefficient must be nonzero")
    return Coeffs(vals, kind, name)


def as_coeffs(
    coeffs: Any, *, name: str = "coeffs", var: sympy.Symbol | None = None
) -> Coeffs:
    """Validate polynomial coefficients (highest power first) and fix their exactness.

    Parameters
    ----------
    coeffs : list, tuple, 1-D numpy array, sympy.Poly, sympy expression or Coeffs
        ``[a0, ..., an]`` for ``a0 p^n + ... + an``.  A sympy expression must contain exactly
        one symbol, unless ``var`` names the polynomial variable (other symbols then become
        symbolic coefficients); a multivariate ``Poly`` also needs ``var``.
    name : str
        Argument name used in error messages.
    var : sympy.Symbol, optional
        Polynomial variable of a sympy input.

    Returns
    -------
    Coeffs
        ``kind == "rational"`` (ints, Fractions, sympy Rationals: exact),
        ``"float"`` (any float present) or ``"symbolic"`` (free symbols / irrational constants).

    Raises
    ------
    ValueError
        empty input, NaN/inf, 2-D arrays, zero leading coefficient, sympy input that is not a
        polynomial in one variable.
    TypeError
        bool, complex, strings, None and other types.

    Examples
    --------
    >>> as_coeffs((1, 3, 2)).values
    (1, 3, 2)
    >>> p, k = sympy.symbols("p k")
    >>> as_coeffs(k * p**2 + p + 1, var=p).kind
    'symbolic'
    >>> as_coeffs(sympy.Poly(p**2 + sympy.Rational(1, 3), p)).values
    (1, 0, 1/3)
    >>> as_coeffs([0, 1, 2], name="phi")
    Traceback (most recent call last):
    ...
    ValueError: phi: leading coefficient must be nonzero
    """
    return _parse(coeffs, name, var, strict_leading=True)


def _loose(coeffs: Any, name: str) -> Coeffs:
    """Like :func:`as_coeffs` but leading zeros are allowed (helpers: polyadd, pad, ...)."""
    return _parse(coeffs, name, None, strict_leading=False)


def _require_numeric(c: Coeffs, func: str) -> None:
    if c.kind == "symbolic":
        syms = set().union(*[sympy.sympify(v).free_symbols for v in c.values])
        what = f"free symbols {sorted(map(str, syms))}" if syms else "irrational constants"
        raise TypeError(
            f"{c.name}: {func} needs numeric (rational or float) coefficients; got {what}"
        )


# --------------------------------------------------------------------------------------------
# Exact rational machinery (python Fractions: fast, exact)
# --------------------------------------------------------------------------------------------
def _routh_regular_fractions(a: list[Fraction]) -> list[Fraction] | None:
    """First column of the Routh table if it is regular (no zero pivot), else None."""
    n = len(a) - 1
    prev = a[0::2]
    cur = a[1::2]
    col = [prev[0]]
    if n == 0:
        return col
    if cur[0] == 0:
        return None
    col.append(cur[0])
    for _ in range(n - 1):
        b0 = cur[0]
        nxt = []
        for k in range(len(prev) - 1):
            ak1 = prev[k + 1]
            bk1 = cur[k + 1] if k + 1 < len(cur) else 0
            nxt.append((b0 * ak1 - prev[0] * bk1) / b0)
        if not nxt or nxt[0] == 0:
            return None
        col.append(nxt[0])
        prev, cur = cur, nxt
    return col


def _routh_rows_fractions(a: list[Fraction]) -> list[list[Fraction]] | None:
    """All rows of a regular Routh table in Fractions, or None at the first zero pivot."""
    n = len(a) - 1
    rows = [a[0::2]]
    if n >= 1:
        rows.append(a[1::2])
        if rows[1][0] == 0:
            return None
    for i in range(2, n + 1):
        p2, p1 = rows[i - 2], rows[i - 1]
        b0 = p1[0]
        new = []
        for k in range((n - i) // 2 + 1):
            ak1 = p2[k + 1] if k + 1 < len(p2) else 0
            bk1 = p1[k + 1] if k + 1 < len(p1) else 0
            new.append((b0 * ak1 - p2[0] * bk1) / b0)
        if new[0] == 0:
            return None
        rows.append(new)
    return rows


def _hurwitz_exact(a: list[Fraction]) -> bool:
    """Exact Hurwitz test: the Routh table is regular and its first column has one sign.

    Why it is correct: a Hurwitz polynomial has a regular Routh table with a first column of
    constant sign (Routh 1877; Gantmacher, ch. XV); conversely a regular table with no sign
    change has ``n`` roots in the open left half-plane.  A zero pivot or a zero row can only
    occur if the polynomial is *not* Hurwitz, so stopping there with ``False`` is exact.
    """
    col = _routh_regular_fractions(a)
    if col is None:
        return False
    s = col[0] > 0
    return all((x > 0) == s for x in col)


def _taylor_shift(a: list[Fraction], h: Fraction) -> list[Fraction]:
    """Coefficients of f(p + h) (highest first), exact (repeated synthetic division)."""
    b = list(a)
    n = len(b) - 1
    for i in range(n):
        for j in range(1, n - i + 1):
            b[j] += h * b[j - 1]
    return b


def _to_qq_poly(a: list[Fraction]) -> sympy.Poly:
    return sympy.Poly([sympy.Rational(x.numerator, x.denominator) for x in a], P, domain="QQ")


def _sign_variations(chain: list[sympy.Poly], at_plus_inf: bool) -> int:
    signs = []
    for q in chain:
        if q.is_zero:
            continue
        s = 1 if q.LC() > 0 else -1
        if not at_plus_inf and q.degree() % 2 == 1:
            s = -s
        signs.append(s)
    return sum(1 for x, y in zip(signs, signs[1:], strict=False) if x != y)


def _cauchy_index(num: sympy.Poly, den: sympy.Poly) -> int:
    """Cauchy index of num/den over the whole real line, by Sturm's theorem.

    ``Ind = V(-inf) - V(+inf)`` for the chain ``den, num, -rem(den, num), ...``; requires
    ``deg num < deg den``.  Common factors do not matter (they have a fixed sign at +-inf).
    """
    chain = [den, num]
    while not chain[-1].is_zero:
        chain.append(-chain[-2].rem(chain[-1]))
    return _sign_variations(chain, False) - _sign_variations(chain, True)


def _exact_counts(a: list[Fraction]) -> tuple[int, int, int]:
    """(left, axis, right) root counts with multiplicity, exact, for rational coefficients.

    Method (each step exact over QQ):

    1. ``D = gcd(f(p), f(-p))`` collects every root ``z`` for which ``-z`` is also a root
       (multiplicity ``min``), i.e. all imaginary-axis roots and all root pairs symmetric about
       the origin.  ``D(-p) = +-D(p)``, so ``D(p) = p^z h(p^2)`` with ``h(0) != 0``; its
       imaginary-axis roots are ``p = 0`` (``z`` times) and ``p = +-j sqrt(-w)`` for every
       negative real root ``w`` of ``h`` (counted with multiplicity by real-root isolation of
       the square-free factors).  The other roots of ``D`` come in pairs ``z, -z``: half of
       them lie in the right half-plane.
    2. ``Q = f / D`` has no root on the imaginary axis, so by the argument principle
       ``Delta arg Q(j w) = pi (n_L - n_R)`` for ``w`` from ``-inf`` to ``+inf``.  Writing
       ``Q(j w) = A(w) + j B(w)`` gives ``n_L - n_R = -Ind(B/A)`` (even degree) or
       ``Ind(A/B)`` (odd degree), Cauchy indices computed exactly by Sturm's theorem.
    """
    f = _to_qq_poly(a)
    n = f.degree()
    if n <= 0:
        return (0, 0, 0)
    fm = sympy.Poly([c * (-1) ** (n - i) for i, c in enumerate(f.all_coeffs())], P, domain="QQ")
    d = sympy.gcd(f, fm)
    dd = d.degree()
    axis = 0
    if dd > 0:
        dc = d.all_coeffs()[::-1]  # ascending
        z = next(i for i, c in enumerate(dc) if c != 0)
        rest = dc[z:]
        # rest has only even powers (D(-p) = +-D(p))
        h_asc = rest[0::2]
        h = sympy.Poly(h_asc[::-1], P, domain="QQ")
        axis = z
        if h.degree() > 0:
            _, factors = h.sqf_list()
            for fac, mult in factors:
                axis += 2 * mult * fac.count_roots(-sympy.oo, 0)
    right_d = (dd - axis) // 2
    q, r = f.div(d)
    if not r.is_zero:  # cannot happen: d = gcd(f, .) divides f
        raise ArithmeticError("internal error: gcd does not divide f")
    nq = q.degree()
    if nq <= 0:
        return (n - axis - right_d, axis, right_d)
    qc = q.all_coeffs()[::-1]  # ascending powers
    a_w = [0] * (nq + 1)
    b_w = [0] * (nq + 1)
    for k, c in enumerate(qc):
        if k % 2 == 0:
            a_w[k] = c * (-1) ** (k // 2)
        else:
            b_w[k] = c * (-1) ** ((k - 1) // 2)
    W = sympy.Symbol("w")
    A = sympy.Poly(a_w[::-1], W, domain="QQ")
    B = sympy.Poly(b_w[::-1], W, domain="QQ")
    if nq % 2 == 0:
        diff = -_cauchy_index(B, A)
    else:
        diff = _cauchy_index(A, B)
    right_q = (nq - diff) // 2
    right = right_d + right_q
    return (n - axis - right, axis, right)


def root_scale(coeffs: Any) -> float:
    r"""Fujiwara's bound ``R = 2 max_i |a_i / a_0|^{1/i}`` on the moduli of the roots.

    Every root ``z`` of ``a0 p^n + ... + an`` satisfies ``|z| <= R`` (Fujiwara 1916; his bound
    halves ``a_n`` in the last term, so this ``R`` is slightly larger, still a bound).  It is the
    scale of the float tolerance of :func:`is_hurwitz` (computed from the coefficients only,
    so the margin does not depend on an eigenvalue computation).

    >>> root_scale([1, -3, 2])    # roots 1, 2
    6.0
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "root_scale")
    a = c.to_float() if c.kind == "float" else [float(x) for x in c.values]
    if len(a) == 1:
        return 0.0
    a0 = abs(a[0])
    return 2.0 * max(abs(a[i] / a0) ** (1.0 / i) if a[i] != 0 else 0.0 for i in range(1, len(a)))


def _margin(c: Coeffs, tol: float | None) -> Fraction:
    if tol is None:
        tol = DEFAULT_FLOAT_TOL if c.kind == "float" else 0.0
    if isinstance(tol, bool) or not isinstance(tol, numbers.Real):
        raise TypeError(f"tol: must be a real number (got {type(tol).__name__})")
    tol = float(tol)
    if not math.isfinite(tol) or tol < 0:
        raise ValueError(f"tol: must be finite and >= 0 (got {tol})")
    if tol == 0.0:
        return Fraction(0)
    return Fraction(tol * root_scale(c))


# --------------------------------------------------------------------------------------------
# Root counts and the Hurwitz test
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RootCounts:
    """Numbers of roots (with multiplicity) left of, on, and right of the imaginary axis.

    With a margin ``delta > 0`` (float input): ``left`` counts ``Re z < -delta``, ``axis``
    counts ``|Re z| <= delta`` and ``right`` counts ``Re z > delta``.
    """

    left: int
    axis: int
    right: int
    delta: float = 0.0


def root_counts(coeffs: Any, *, tol: float | None = None) -> RootCounts:
    """Count the roots in the open left half-plane, on the imaginary axis, in the open RHP.

    Exact for rational input (see the method below).  Float input is decided exactly on the
    binary values of the floats with the strip ``|Re z| <= delta``, ``delta = tol * R``
    (``R`` = :func:`root_scale`, default ``tol`` = :data:`DEFAULT_FLOAT_TOL`), counted as
    "on the axis" (marginal).  Counts in a strip are obtained exactly from the counts of the
    shifted polynomials ``f(p + delta)`` (roots ``z - delta``) and ``f(p - delta)``.

    Method (exact, over the rationals): ``D = gcd(f(p), f(-p))`` gathers the roots symmetric
    about the origin (all imaginary-axis roots among them); ``D(p) = p^z h(p^2)``, and its
    imaginary-axis roots are ``0`` and ``+-j sqrt(-w)`` for the negative real roots ``w`` of ``h``
    (real-root isolation).  ``Q = f/D`` has no imaginary-axis root, and the argument principle
    gives ``n_L - n_R`` of ``Q`` as a Cauchy index of ``Im Q(jw) / Re Q(jw)``, computed by
    Sturm's theorem.  This is the same quantity that the Routh table computes (Routh's
    algorithm is Euclid's algorithm on the even and odd parts), but without its singular cases.

    Examples
    --------
    >>> root_counts([1, 1, 1, 1])         # (p + 1)(p^2 + 1)
    RootCounts(left=1, axis=2, right=0, delta=0.0)
    >>> root_counts([1, 1, 2, 24])        # p^3 + p^2 + 2p + 24
    RootCounts(left=1, axis=0, right=2, delta=0.0)
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "root_counts")
    delta = _margin(c, tol)
    a = c.to_fractions()
    n = c.degree
    if delta == 0:
        left, axis, right = _exact_counts(a)
        return RootCounts(left, axis, right, 0.0)
    right = _exact_counts(_taylor_shift(a, delta))[2]
    left = _exact_counts(_taylor_shift(a, -delta))[0]
    return RootCounts(left, n - left - right, right, float(delta))


def count_rhp_roots(coeffs: Any, *, tol: float | None = None) -> int:
    """Number of roots with ``Re z > 0`` (``> delta`` for float input), with multiplicity.

    Exact for rational input; see :func:`root_counts` for the method and the float margin.

    >>> count_rhp_roots([1, 1, 2, 24])
    2
    >>> count_rhp_roots([1, 2, 2, 4, 11, 10])   # zero pivot in the Routh table
    2
    """
    return root_counts(coeffs, tol=tol).right


def count_imaginary_axis_roots(coeffs: Any, *, tol: float | None = None) -> int:
    """Number of roots on the imaginary axis (``|Re z| <= delta`` for floats), with multiplicity.

    >>> count_imaginary_axis_roots([1, 1, 1, 1])          # roots -1, +-j
    2
    >>> count_imaginary_axis_roots([1, 0, 2, 0, 1, 0])    # p (p^2 + 1)^2
    5
    """
    return root_counts(coeffs, tol=tol).axis


def is_hurwitz(coeffs: Any, *, tol: float | None = None) -> bool:
    r"""True iff every root lies in the open left half-plane ``Re z < 0``.

    Rule
    ----
    * **Rational input** (ints, Fractions, sympy Rationals): decided exactly by the Routh
      test in rational arithmetic.  A Hurwitz polynomial has a *regular* Routh table whose first
      column has one sign, so a zero pivot or a zero row (roots symmetric about the origin,
      e.g. on the imaginary axis) means "not Hurwitz" — no epsilon is needed.
    * **Float input**: every float is an exact dyadic rational, and the same exact test is
      applied to ``f(p - delta)`` (roots ``z + delta``), ``delta = tol * R`` with
      ``R = 2 max |a_i/a_0|^{1/i}`` (Fujiwara's bound on ``|z|``, :func:`root_scale`) and
      ``tol = 1e-10`` by default.  So float input is declared Hurwitz iff every root satisfies
      ``Re z < -tol * R``.  Why: float coefficients carry rounding errors of relative size
      ``~1e-16``, which move a simple root by that amount times its condition number (a
      double root by ``~1e-8``); a root closer than ``tol * R`` to the axis cannot be certified
      on either side, and is reported as *not* Hurwitz (marginal).  The margin is computed from
      the coefficients alone, and the decision for a given ``delta`` is exact, so the rule is
      deterministic (no eigenvalue solver decides).  ``tol=0`` gives the exact decision on the
      binary values.  A ``tol`` given with rational input applies the same margin.

    Symbolic coefficients raise ``TypeError`` (use :func:`hurwitz_determinants` or
    :func:`routh_table` to derive conditions).

    Examples
    --------
    >>> is_hurwitz([1, 6, 11, 6])             # (p+1)(p+2)(p+3)
    True
    >>> is_hurwitz([1, 1, 1, 1])              # roots on the imaginary axis: not Hurwitz
    False
    >>> is_hurwitz([1.0, 1e-13, 1.0])         # Re z = -5e-14: marginal at the default tol
    False
    >>> is_hurwitz([1.0, 1e-13, 1.0], tol=0)  # exact decision on the binary values
    True
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "is_hurwitz")
    delta = _margin(c, tol)
    a = c.to_fractions()
    if delta:
        a = _taylor_shift(a, -delta)
    return _hurwitz_exact(a)


# --------------------------------------------------------------------------------------------
# The Routh table
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class RouthTable:
    """The Routh array of ``a0 p^n + ... + an``.

    Attributes
    ----------
    rows : list of list
        ``rows[i]`` belongs to the power ``p^(n-i)`` and has ``(n-i)//2 + 1`` entries.  Exact
        (sympy) for rational/symbolic input; floats for float input (rows that depend on the
        epsilon of the epsilon method stay sympy expressions in ``epsilon``).
    first_column : list
        ``rows[i][0]``.
    first_column_signs : list of int or None
        Sign of each first-column entry, for entries depending on ``epsilon`` the sign of the
        limit ``epsilon -> 0+``; ``None`` for symbolic input.
    sign_changes : int or None
        Sign changes in ``first_column_signs`` (``None`` for symbolic input).  Routh's theorem:
        the number of roots with ``Re z > 0``.
    zero_pivots : list of int
        Rows whose first entry was zero (row not zero) and was replaced by ``epsilon``.
    zero_rows : list of int
        Rows that were identically zero and were replaced by the derivative of the auxiliary
        polynomial.
    auxiliary : list of sympy.Expr
        The auxiliary polynomials (in ``p``), one per zero row: each divides ``f`` and has roots
        symmetric about the origin (``z`` and ``-z``), e.g. on the imaginary axis.
    kind : str
        Kind of the input coefficients.
    limit_zero_rows : list of int
        Rows that were not zero but tended to zero as ``epsilon -> 0+`` (a zero row hidden by
        the epsilon perturbation); replaced like zero rows.
    imaginary_axis_roots : int or None
        Number of roots on the imaginary axis, with multiplicity (exact, from
        ``gcd(f(p), f(-p))``, see :func:`root_counts`); 0 for a regular table, because then
        ``f`` has no pair of roots ``z, -z``; ``None`` for symbolic input.  With
        ``sign_changes`` it gives the full picture: ``n - sign_changes - imaginary_axis_roots``
        roots lie in the open left half-plane.
    """

    rows: list[list[Any]]
    first_column: list[Any]
    first_column_signs: list[int] | None
    sign_changes: int | None
    zero_pivots: list[int] = field(default_factory=list)
    zero_rows: list[int] = field(default_factory=list)
    auxiliary: list[sympy.Expr] = field(default_factory=list)
    kind: str = "rational"
    limit_zero_rows: list[int] = field(default_factory=list)
    imaginary_axis_roots: int | None = None

    @property
    def singular(self) -> bool:
        """True if a zero pivot or a zero row occurred."""
        return bool(self.zero_pivots or self.zero_rows or self.limit_zero_rows)

    @property
    def symmetric_roots(self) -> bool:
        """True if a zero row occurred: roots symmetric about the origin (possibly on jR)."""
        return bool(self.zero_rows or self.limit_zero_rows)

    @property
    def regular(self) -> bool:
        """True if no zero pivot and no zero row occurred."""
        return not self.singular


def _is_zero(x: Any) -> bool:
    if x == 0:
        return True
    if isinstance(x, (sympy.Rational, int, float)):
        return False
    return sympy.cancel(sympy.together(x)) == 0


def _ord0(q: Any) -> tuple[int, Any]:
    """(order, lowest coefficient) of a nonzero polynomial element in epsilon at 0."""
    mon, coef = min(q.terms())
    return mon[0], coef


def _frac_ord(x: Any) -> tuple[int, Any]:
    """Order at epsilon = 0 and leading (lowest-order) coefficient of a nonzero QQ(eps) element."""
    on, cn = _ord0(x.numer)
    od, cd = _ord0(x.denom)
    return on - od, cn / cd


def routh_table(coeffs: Any) -> RouthTable:
    r"""The Routh table, with the two singular cases handled explicitly and exactly.

    Rows ``r_0 = (a_0, a_2, ...)``, ``r_1 = (a_1, a_3, ...)`` and

    .. math:: r_{i+1,k} = \frac{r_{i,0}\, r_{i-1,k+1} - r_{i-1,0}\, r_{i,k+1}}{r_{i,0}} .

    Routh's theorem: for a regular table the number of sign changes in the first column is the
    number of roots with ``Re z > 0``; in particular ``f`` is Hurwitz iff the first column has
    one sign.  Why: the rows are the coefficients of the Euclidean remainder sequence of the
    even and odd parts of ``f`` (a Sturm chain), whose sign variations at ``+-inf`` give the
    Cauchy index of ``Im f(jw)/Re f(jw)`` and thus, by the argument principle, ``n_L - n_R``.

    Singular cases (rows are then exact rational functions of ``epsilon``):

    * **zero pivot** (first entry zero, row not zero): the entry is replaced by a positive
      infinitesimal ``epsilon`` and the table is continued in the field ``QQ(epsilon)``; signs
      are the signs of the limits ``epsilon -> 0+`` (signs of the lowest-order coefficients of
      numerator and denominator).  The epsilon step is a small perturbation of ``f``; it is
      sound when ``f`` has no imaginary-axis root, because then no root can cross the axis.
    * **zero row** (the row of ``p^(m-1)`` is identically zero): the row above is the auxiliary
      polynomial ``A(p) = r_{i,0} p^m + r_{i,1} p^(m-2) + ...``, the greatest common divisor of
      the even and odd parts of ``f``: a divisor of ``f`` whose roots are symmetric about the
      origin (imaginary-axis roots, pairs ``+-x``, quadruples ``+-x +- jy``).  The zero row is
      replaced by the coefficients of ``A'(p)``; the rest of the table counts the roots of ``A``
      with ``Re z > 0``; the imaginary-axis roots are not counted (they are reported by
      :attr:`RouthTable.imaginary_axis_roots`).
    * **zero row in the limit** (after an epsilon, every entry of a row tends to 0 as
      ``epsilon -> 0+``): the epsilon perturbation has hidden a zero row (the classical
      epsilon method miscounts here when ``f`` has imaginary-axis roots, e.g.
      ``(p+1)(p+3)(p^2-2)(p^2+1)^2``).  The row above is replaced by its limit (scaled by a
      positive power of ``epsilon`` so that the limit is finite and nonzero; signs are
      unchanged) and treated as the auxiliary polynomial, as for an exact zero row.

    The sign count is cross-checked in the tests against the exact count of
    :func:`count_rhp_roots` (a gcd/Sturm route with no singular cases) on thousands of random
    singular tables.  For float input the table is computed exactly on the binary values of the
    floats and the epsilon-free entries are returned as floats.  Symbolic coefficients give
    symbolic rows (entries treated as nonzero unless they simplify to zero identically; only
    exact zero rows are detected); signs are then ``None``.

    Examples
    --------
    >>> t = routh_table([1, 1, 2, 24])        # p^3 + p^2 + 2 p + 24
    >>> t.first_column, t.sign_changes
    ([1, 1, -22, 24], 2)
    >>> t = routh_table([1, 2, 2, 4, 11, 10])  # zero pivot in row p^3
    >>> t.zero_pivots, t.first_column_signs, t.sign_changes
    ([2], [1, 1, 1, -1, 1, 1], 2)
    >>> t.rows[3]
    [(4*epsilon - 12)/epsilon, 10]
    >>> t = routh_table([1, 1, 1, 1])         # (p + 1)(p^2 + 1): zero row p^1
    >>> t.zero_rows, t.auxiliary, t.sign_changes, t.imaginary_axis_roots
    ([2], [p**2 + 1], 0, 2)
    >>> k = sympy.Symbol("k")
    >>> routh_table([1, 3, 3, 1 + k]).first_column
    [1, 3, 8/3 - k/3, k + 1]
    """
    c = as_coeffs(coeffs)
    n = c.degree
    symbolic = c.kind == "symbolic"
    if not symbolic:
        fast = _routh_rows_fractions(c.to_fractions())
        if fast is not None:  # regular table: plain rational arithmetic
            signs = [1 if r[0] > 0 else -1 for r in fast]
            changes = sum(1 for x, y in zip(signs, signs[1:], strict=False) if x != y)
            if c.kind == "float":
                out = [[float(x) for x in r] for r in fast]
            else:
                out = [[sympy.Rational(x.numerator, x.denominator) for x in r] for r in fast]
            return RouthTable(out, [r[0] for r in out], signs, changes, kind=c.kind,
                              imaginary_axis_roots=0)
    if symbolic:
        vals: list[Any] = list(c.values)
        eps: Any = EPS

        def simp(x: Any) -> Any:
            return sympy.cancel(x)

        iszero = _is_zero
    else:
        K, eps = _EPS_FIELD
        vals = [K(sympy.QQ(x.numerator, x.denominator)) for x in c.to_fractions()]

        def simp(x: Any) -> Any:
            return x

        def iszero(x: Any) -> bool:
            return x == 0

    zero = vals[0] * 0
    rows: list[list[Any]] = [vals[0::2]]
    if n >= 1:
        rows.append(vals[1::2])
    zero_pivots: list[int] = []
    zero_rows: list[int] = []
    limit_zero_rows: list[int] = []
    aux_rows: list[tuple[int, list[Any]]] = []
    uses_eps = False

    def limit_row(row: list[Any]) -> list[Any]:
        """Limit of ``eps^(-v) * row`` as eps -> 0+, v = lowest order in the row."""
        ords = [_frac_ord(x) if x != 0 else None for x in row]
        v = min(o[0] for o in ords if o is not None)
        return [K(o[1]) if o is not None and o[0] == v else zero for o in ords]

    def replace_by_derivative(i: int) -> None:
        m = n - i + 1  # power of the row above
        if uses_eps and not symbolic:
            rows[i - 1] = limit_row(rows[i - 1])
        above = rows[i - 1]
        aux_rows.append((m, list(above)))
        rows[i] = [simp(x * (m - 2 * k)) for k, x in enumerate(above)][: len(rows[i])]

    def fix(i: int) -> None:
        nonlocal uses_eps
        row = rows[i]
        if all(iszero(x) for x in row):
            replace_by_derivative(i)
            zero_rows.append(i)
        elif uses_eps and not symbolic and all(x == 0 or _frac_ord(x)[0] > 0 for x in row):
            replace_by_derivative(i)
            limit_zero_rows.append(i)
        if iszero(rows[i][0]):
            rows[i] = [eps] + rows[i][1:]
            zero_pivots.append(i)
            uses_eps = True

    if n >= 1:
        fix(1)
    for i in range(2, n + 1):
        a, b = rows[i - 2], rows[i - 1]
        new = []
        for k in range((n - i) // 2 + 1):
            ak1 = a[k + 1] if k + 1 < len(a) else zero
            bk1 = b[k + 1] if k + 1 < len(b) else zero
            new.append(simp((b[0] * ak1 - a[0] * bk1) / b[0]))
        rows.append(new)
        fix(i)

    def to_expr(x: Any) -> Any:
        return x if symbolic else x.as_expr()

    out_rows = [[to_expr(x) for x in r] for r in rows]
    aux = [
        sympy.expand(sum(to_expr(x) * P ** (m - 2 * k) for k, x in enumerate(r)))
        for m, r in aux_rows
    ]
    first = [r[0] for r in out_rows]
    if symbolic:
        signs = None
        changes = None
        axis = None
    else:
        signs = [1 if _frac_ord(r[0])[1] > 0 else -1 for r in rows]
        changes = sum(1 for x, y in zip(signs, signs[1:], strict=False) if x != y)
        # a regular table means gcd(even part, odd part) = 1: no roots z, -z, none on jR
        axis = _exact_counts(c.to_fractions())[1] if (zero_rows or limit_zero_rows
                                                      or zero_pivots) else 0
    if c.kind == "float":
        out_rows = [[float(x) if x.is_number else x for x in r] for r in out_rows]
        first = [r[0] for r in out_rows]
    return RouthTable(
        out_rows, first, signs, changes, zero_pivots, zero_rows, aux, c.kind,
        limit_zero_rows, axis,
    )


# --------------------------------------------------------------------------------------------
# Hurwitz matrix and determinants
# --------------------------------------------------------------------------------------------
def hurwitz_matrix(coeffs: Any) -> sympy.Matrix | np.ndarray:
    r"""The n x n Hurwitz matrix ``H[i, j] = a_{2j - i + 1}`` (0-based; ``a_k = 0`` if k<0, k>n).

    .. math::
        H = \begin{pmatrix} a_1 & a_3 & a_5 & \cdots \\ a_0 & a_2 & a_4 & \cdots \\
        0 & a_1 & a_3 & \cdots \\ 0 & a_0 & a_2 & \cdots \\ \vdots &&& \ddots \end{pmatrix}

    A sympy ``Matrix`` for exact/symbolic input, a float array otherwise.

    >>> hurwitz_matrix([1, 2, 3, 4])
    Matrix([
    [2, 4, 0],
    [1, 3, 0],
    [0, 2, 4]])
    """
    c = as_coeffs(coeffs)
    n = c.degree
    if n < 1:
        raise ValueError(f"{c.name}: the Hurwitz matrix needs degree >= 1 (got degree 0)")
    a = list(c.values)

    def coef(k: int):
        return a[k] if 0 <= k <= n else 0

    entries = [[coef(2 * j - i + 1) for j in range(n)] for i in range(n)]
    if c.kind == "float":
        return np.array(entries, dtype=float)
    return sympy.Matrix(entries)


def _leading_minors_fractions(a: list[Fraction]) -> list[Fraction] | None:
    """Leading principal minors of the Hurwitz matrix by Gaussian elimination without pivoting
    (Delta_k = product of the first k pivots); None if a pivot vanishes (then use sympy)."""
    n = len(a) - 1

    def coef(k: int) -> Fraction:
        return a[k] if 0 <= k <= n else Fraction(0)

    M = [[coef(2 * j - i + 1) for j in range(n)] for i in range(n)]
    out = []
    det = Fraction(1)
    for k in range(n):
        piv = M[k][k]
        if piv == 0:
            return None
        det *= piv
        out.append(det)
        for i in range(k + 1, n):
            f = M[i][k] / piv
            if f:
                row_k, row_i = M[k], M[i]
                for j in range(k, n):
                    row_i[j] -= f * row_k[j]
    return out


def hurwitz_determinants(coeffs: Any) -> list[Any] | np.ndarray:
    r"""Leading principal minors ``Delta_1, ..., Delta_n`` of the Hurwitz matrix.

    Hurwitz criterion: for ``a_0 > 0``, ``f`` is Hurwitz iff ``Delta_1 > 0, ..., Delta_n > 0``.
    Liénard–Chipart criterion: iff all ``a_i > 0`` and ``Delta_{n-1} > 0, Delta_{n-3} > 0, ...``
    (half of the determinants suffice once the coefficients are positive).

    Relation to the Routh table (regular case): the first column is
    ``a_0, Delta_1, Delta_2/Delta_1, ..., Delta_n/Delta_{n-1}`` (Gantmacher, ch. XV §6), because
    Routh's elimination is Gaussian elimination on ``H``.  Note ``Delta_n = a_n Delta_{n-1}``.

    Exact (sympy, Bareiss/Berkowitz determinants) for rational and symbolic input; a float
    array (LU determinants) for float input.

    >>> hurwitz_determinants([1, 1, 2, 24])
    [1, -22, -528]
    >>> k = sympy.Symbol("k")
    >>> [sympy.factor(d) for d in hurwitz_determinants([1, 3, 3, 1 + k])]
    [3, 8 - k, -(k - 8)*(k + 1)]
    """
    c = as_coeffs(coeffs)
    H = hurwitz_matrix(c)
    n = c.degree
    if c.kind == "float":
        return np.array([np.linalg.det(H[:k, :k]) for k in range(1, n + 1)])
    if c.kind == "rational":
        fast = _leading_minors_fractions(c.to_fractions())
        if fast is not None:
            return [sympy.Rational(x.numerator, x.denominator) for x in fast]
    method = "bareiss" if c.kind == "rational" else "berkowitz"
    out = []
    for k in range(1, n + 1):
        d = H[:k, :k].det(method=method)
        out.append(sympy.expand(d) if c.kind == "symbolic" else d)
    return out


# --------------------------------------------------------------------------------------------
# Spectral abscissa and roots
# --------------------------------------------------------------------------------------------
def spectral_abscissa(coeffs: Any, *, mp_dps: int | None = None) -> float:
    r"""Spectral abscissa ``alpha(f) = max Re z`` over the roots of ``f``.

    Default: eigenvalues of the companion matrix in double precision (``numpy.roots``, LAPACK
    QR).  Accuracy: for a root of multiplicity ``m`` the computed roots are exact roots of a
    polynomial with coefficients perturbed by ``~ eps = 2.2e-16``, so the error is about
    ``eps^(1/m) * |z|`` (1e-16 for simple roots, 1.5e-8 for double roots, 6e-6 for triple
    roots).  With ``mp_dps`` the roots are computed by mpmath's ``polyroots`` with ``mp_dps``
    decimal digits; exact input is first split into square-free factors (exactly), so
    multiple roots cost no accuracy.

    >>> spectral_abscissa([1, 3, 2])           # roots -1, -2
    -1.0
    >>> spectral_abscissa([1, 3, 3, 1], mp_dps=30)   # triple root -1
    -1.0
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "spectral_abscissa")
    if c.degree < 1:
        raise ValueError(f"{c.name}: degree must be >= 1 for a spectral abscissa")
    if mp_dps is None:
        return float(np.max(np.roots(c.to_float()).real))
    if isinstance(mp_dps, bool) or not isinstance(mp_dps, numbers.Integral) or mp_dps < 15:
        raise ValueError(f"mp_dps: must be an integer >= 15 (got {mp_dps!r})")
    mp_dps = int(mp_dps)
    if c.kind == "rational":
        _, factors = _to_qq_poly(c.to_fractions()).sqf_list()
        polys = [[mpmath.mpf(int(x.p)) / int(x.q) for x in fac.all_coeffs()] for fac, _ in factors]
    else:
        polys = [[mpmath.mpf(float(x)) for x in c.values]]
    best = None
    with mpmath.workdps(mp_dps):
        for pc in polys:
            if len(pc) < 2:
                continue
            pc = [mpmath.mpf(x) for x in pc]
            roots = _polyroots(pc, mp_dps)
            m = max(mpmath.re(r) for r in roots)
            best = m if best is None else max(best, m)
        return float(best)


def _polyroots(pc: list[Any], dps: int) -> list[Any]:
    """mpmath.polyroots with more steps and precision on non-convergence (clustered roots)."""
    steps, extra = 50 + 20 * len(pc), 2 * dps
    for _ in range(4):
        try:
            return mpmath.polyroots(pc, maxsteps=steps, extraprec=extra)
        except mpmath.libmp.NoConvergence:
            steps, extra = 4 * steps, 2 * extra
    raise ArithmeticError(
        f"coeffs: mpmath.polyroots did not converge at {dps} digits (clustered roots?)"
    )


def _is_exact_number(x: Any) -> bool:
    if isinstance(x, (bool, np.bool_)):
        return False
    if isinstance(x, (int, np.integer, Fraction)):
        return True
    return isinstance(x, sympy.Expr) and x.is_number and not x.has(sympy.Float)


def poly_from_roots(roots: Any, *, tol: float = 1e-9) -> list[Any] | np.ndarray:
    r"""Monic real polynomial ``prod (p - z_k)`` from its roots, highest power first.

    Complex roots must come in conjugate pairs: for float input each root with
    ``|Im z| > tol * max(1, |z|)`` is paired with an unused root within ``tol * max(1, |z|)`` of
    ``conj(z)`` (else ``ValueError``); each pair contributes ``p^2 - 2 Re(z) p + |z|^2`` so the
    result is real by construction.  Exact input (ints, Fractions, exact sympy numbers such as
    ``1 + 2*I`` or ``sqrt(2)``) gives exact sympy coefficients; the product must then be real
    exactly.

    >>> poly_from_roots([-1, -2, -3])
    [1, 6, 11, 6]
    >>> I = sympy.I
    >>> poly_from_roots([-1 + 2 * I, -1 - 2 * I])
    [1, 2, 5]
    >>> poly_from_roots(np.array([-1 + 2j, -1 - 2j, -0.5]))
    array([1. , 2.5, 6. , 2.5])
    """
    if isinstance(roots, (str, bytes)) or roots is None:
        raise TypeError(f"roots: expected a sequence of numbers, got {type(roots).__name__}")
    if isinstance(roots, np.ndarray):
        if roots.ndim != 1:
            raise ValueError(f"roots: must be 1-D (got shape {roots.shape})")
        items = list(roots)
    elif isinstance(roots, Iterable) and not isinstance(roots, (dict, set)):
        items = list(roots)
    else:
        raise TypeError(f"roots: expected a sequence of numbers, got {type(roots).__name__}")
    if isinstance(tol, bool) or not isinstance(tol, numbers.Real) or not (0 <= tol < 1):
        raise ValueError(f"tol: must be a real number in [0, 1) (got {tol!r})")
    for i, r in enumerate(items):
        if _is_bool(r) or isinstance(r, (str, bytes)):
            raise TypeError(f"roots[{i}]: not a number ({r!r})")
        if isinstance(r, sympy.Basic):
            if not (isinstance(r, sympy.Expr) and r.is_number):
                raise TypeError(f"roots[{i}]: must be a number, got {r}")
            if r.has(*_BAD_SYMPY):
                raise ValueError(f"roots[{i}]: must be finite (got {r})")
        elif isinstance(r, numbers.Number):
            if not np.isfinite(complex(r)):
                raise ValueError(f"roots[{i}]: must be finite (got {r})")
        else:
            raise TypeError(f"roots[{i}]: not a number ({type(r).__name__})")
    if not items:
        return [sympy.Integer(1)]
    if all(_is_exact_number(r) for r in items):
        expr = sympy.expand(sympy.prod([P - sympy.sympify(r) for r in items]))
        coeffs = sympy.Poly(expr, P).all_coeffs()
        out = []
        for cf in coeffs:
            cf = sympy.nsimplify(sympy.expand(cf)) if cf.has(sympy.I) else cf
            re, im = cf.as_real_imag()
            if sympy.simplify(im) != 0:
                raise ValueError("roots: complex roots must come in conjugate pairs")
            out.append(sympy.simplify(re) if not re.is_Rational else re)
        return out
    z = np.array([complex(r) for r in items])
    used = np.zeros(len(z), dtype=bool)
    poly = np.array([1.0])
    for i, zi in enumerate(z):
        if used[i]:
            continue
        used[i] = True
        scale = tol * max(1.0, abs(zi))
        if abs(zi.imag) <= scale:
            poly = np.convolve(poly, [1.0, -zi.real])
            continue
        cand = [j for j in range(len(z)) if not used[j] and abs(z[j] - np.conj(zi)) <= scale]
        if not cand:
            raise ValueError(
                f"roots: complex root {zi} has no conjugate partner within tol={tol:g}"
            )
        j = min(cand, key=lambda j: abs(z[j] - np.conj(zi)))
        used[j] = True
        w = 0.5 * (zi + np.conj(z[j]))
        poly = np.convolve(poly, [1.0, -2.0 * w.real, abs(w) ** 2])
    return poly


# --------------------------------------------------------------------------------------------
# Small helpers
# --------------------------------------------------------------------------------------------
def _out(vals: list[Any], kind: Kind) -> list[Any] | np.ndarray:
    if kind == "float":
        return np.array([float(v) for v in vals], dtype=float)
    return list(vals)


def _common_kind(*cs: Coeffs) -> Kind:
    kinds = {c.kind for c in cs}
    if "symbolic" in kinds:
        return "symbolic"
    if "float" in kinds:
        return "float"
    return "rational"


def _as_kind(c: Coeffs, kind: Kind) -> list[Any]:
    if kind == "float":
        return [float(v) for v in c.values]
    if c.kind == "float":
        return [sympy.Float(float(v)) for v in c.values]
    return list(c.values)


def pad(*coeffs: Any, length: int | None = None) -> list[list[Any] | np.ndarray]:
    """Left-pad coefficient lists with zeros to a common length (highest power first).

    Each argument keeps its own kind (rational lists stay exact).  Leading zeros in the
    input are allowed here.

    >>> pad([1, 2, 3], [5])
    [[1, 2, 3], [0, 0, 5]]
    """
    if not coeffs:
        raise ValueError("coeffs: pad needs at least one coefficient list")
    cs = [_loose(c, f"coeffs[{i}]") for i, c in enumerate(coeffs)]
    longest = max(len(c) for c in cs)
    if length is None:
        length = longest
    if isinstance(length, bool) or not isinstance(length, numbers.Integral) or length < longest:
        raise ValueError(f"length: must be an integer >= {longest} (got {length!r})")
    out = []
    for c in cs:
        zero = 0.0 if c.kind == "float" else sympy.Integer(0)
        out.append(_out([zero] * (length - len(c)) + list(c.values), c.kind))
    return out


def _trim(vals: list[Any]) -> list[Any]:
    k = 0
    while k < len(vals) - 1 and _is_zero(sympy.sympify(vals[k])):
        k += 1
    return vals[k:]


def polyadd(a: Any, b: Any, *, trim: bool = True) -> list[Any] | np.ndarray:
    """Sum of two polynomials (highest power first), exact if both are exact.

    Leading zeros of the result are removed when ``trim`` (the zero polynomial is ``[0]``).

    >>> polyadd([1, 2, 3], [1, 1])
    [1, 3, 4]
    >>> polyadd([1, 2], [-1, 0])
    [2]
    """
    ca, cb = _loose(a, "a"), _loose(b, "b")
    kind = _common_kind(ca, cb)
    x, y = _as_kind(ca, kind), _as_kind(cb, kind)
    m = max(len(x), len(y))
    x = [0] * (m - len(x)) + x
    y = [0] * (m - len(y)) + y
    s = [u + v for u, v in zip(x, y, strict=True)]
    if kind == "symbolic":
        s = [sympy.expand(v) for v in s]
    if kind != "float":
        s = [sympy.sympify(v) for v in s]
    return _out(_trim(s) if trim else s, kind)


def polymul(a: Any, b: Any) -> list[Any] | np.ndarray:
    """Product of two polynomials (highest power first), exact if both are exact.

    >>> polymul([1, 1], [1, -1])
    [1, 0, -1]
    """
    ca, cb = _loose(a, "a"), _loose(b, "b")
    kind = _common_kind(ca, cb)
    x, y = _as_kind(ca, kind), _as_kind(cb, kind)
    if kind == "float":
        return np.convolve(np.array(x), np.array(y))
    out = [sympy.Integer(0)] * (len(x) + len(y) - 1)
    for i, u in enumerate(x):
        for j, v in enumerate(y):
            out[i + j] += u * v
    if kind == "symbolic":
        out = [sympy.expand(v) for v in out]
    return out


def polyval(coeffs: Any, x: Any) -> Any:
    """Evaluate a polynomial at ``x`` by Horner's rule.

    Exact (sympy result) if the coefficients are exact and ``x`` is exact (int, Fraction,
    sympy number or expression); otherwise float/complex, vectorised over numpy arrays ``x``.

    >>> from fractions import Fraction
    >>> polyval([1, 0, -2], Fraction(3, 2))
    1/4
    >>> polyval([1, 0, 1], 1j)
    0j
    >>> polyval([1.0, 2.0], np.array([0.0, 1.0]))
    array([2., 3.])
    """
    c = _loose(coeffs, "coeffs")
    if _is_bool(x) or isinstance(x, (str, bytes)) or x is None:
        raise TypeError(f"x: not a number ({x!r})")
    exact_x = isinstance(x, (int, np.integer, Fraction)) or (
        isinstance(x, sympy.Expr) and not x.has(sympy.Float)
    )
    if c.exact and exact_x:
        xs = sympy.Rational(x.numerator, x.denominator) if isinstance(x, Fraction) else x
        xs = sympy.sympify(xs)
        acc = sympy.Integer(0)
        for a in c.values:
            acc = acc * xs + a
        return sympy.expand(acc) if c.kind == "symbolic" else acc
    _require_numeric(c, "polyval with a float argument")
    if isinstance(x, sympy.Expr):
        if not x.is_number:
            raise TypeError(f"x: float coefficients need a numeric x (got {x})")
        x = complex(x) if x.has(sympy.I) else float(x)
    xa = np.asarray(x)
    if xa.dtype.kind not in "iufc":
        raise TypeError(f"x: not numeric (dtype {xa.dtype})")
    if not np.all(np.isfinite(xa)):
        raise ValueError("x: must be finite")
    acc = np.zeros_like(xa, dtype=complex if xa.dtype.kind == "c" else float)
    for a in c.to_float():
        acc = acc * xa + a
    return acc.item() if acc.ndim == 0 else acc


def to_sympy_poly(coeffs: Any, var: sympy.Symbol | None = None) -> sympy.Poly:
    """The coefficients as a sympy ``Poly`` in ``var`` (default ``p``).

    Rational input gives domain ``QQ``; float input uses sympy Floats (domain ``RR``).

    >>> to_sympy_poly([1, 0, 2])
    Poly(p**2 + 2, p, domain='QQ')
    """
    c = as_coeffs(coeffs)
    if var is None:
        var = P
    if not isinstance(var, sympy.Symbol):
        raise TypeError(f"var: must be a sympy Symbol (got {type(var).__name__})")
    if c.kind == "rational":
        return sympy.Poly(list(c.values), var, domain="QQ")
    if c.kind == "float":
        return sympy.Poly([sympy.Float(float(v)) for v in c.values], var)
    return sympy.Poly(list(c.values), var)


def batch_companion_roots(C: np.ndarray) -> np.ndarray:
    """Roots of many polynomials of one degree at once: rows of ``C`` (highest power first,
    nonzero leading coefficients), shape ``(N, n+1)`` → ``(N, n)``.

    Builds all companion matrices in one array and calls ``numpy.linalg.eigvals`` once: the
    eigenvalues of the companion matrix of a monic polynomial are exactly its roots, and one
    batched LAPACK call avoids a Python loop over the rows.  The caller screens out rows whose
    leading coefficient vanishes (a degree drop).

    >>> import numpy as np
    >>> np.sort(batch_companion_roots(np.array([[1.0, -3.0, 2.0]]))[0].real).tolist()
    [1.0, 2.0]
    """
    C = np.asarray(C, dtype=float)
    N, L = C.shape
    n = L - 1
    comp = np.zeros((N, n, n))
    comp[:, 0, :] = -C[:, 1:] / C[:, :1]
    if n > 1:
        idx = np.arange(n - 1)
        comp[:, idx + 1, idx] = 1.0
    return np.linalg.eigvals(comp)
