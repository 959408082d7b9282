r"""The Routh table, the Hurwitz matrix and its determinants; exact root counts (Sturm).

References: E. J. Routh, *A Treatise on the Stability of a Given State of Motion* (1877);
A. Hurwitz, Math. Ann. 46 (1895); A. Liénard & M. H. Chipart, J. Math. Pures Appl. (1914);
F. R. Gantmacher, *The Theory of Matrices*, vol. 2, ch. XV (Routh–Hurwitz, Cauchy indices,
Orlando's formula).

Why exact arithmetic: Bendrikov & Fonseca Araujo (1971, introduction) note that the
Routh–Hurwitz route is "practically of little use" for high-order systems; in floating point
the Routh table of, e.g., the class [12; 0] example loses many digits to cancellation and its
singular cases cannot be recognised.  In rational arithmetic the table is exact, the singular
cases are detected exactly, and a degree-12 table costs well under a millisecond.

Examples
--------
>>> routh_table([1, 1, 2, 24]).sign_changes
2
>>> hurwitz_determinants([1, 3, 3, 1])
[3, 8, 8]
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np
import sympy
from sympy.polys.fields import field as sympy_field

from rootstab_lib.poly.coeffs import P, _is_zero, as_coeffs

__all__ = [
    "EPS",
    "RouthTable",
    "routh_table",
    "hurwitz_matrix",
    "hurwitz_determinants",
]

#: The positive infinitesimal of the epsilon method in :func:`routh_table`.
EPS = sympy.Symbol("epsilon", positive=True)

#: The field QQ(epsilon) in which numeric Routh tables are computed (fast exact arithmetic).
_EPS_FIELD = sympy_field([EPS], sympy.QQ)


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


def exact_counts(a: list[Fraction]) -> tuple[int, int, int]:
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


@dataclass(frozen=True)
class RouthTable:
    """The Routh array of ``a0 p^n + … + an`` (the result of :func:`routh_table`).

    Parameters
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

    Examples
    --------
    >>> t = routh_table([1, 3, 2])
    >>> t.first_column, t.sign_changes, t.regular, t.singular
    ([1, 3, 2], 0, True, False)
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
        """True if a zero pivot or a zero row occurred (the epsilon / auxiliary cases).

        Examples
        --------
        >>> routh_table([1, 1, 1, 1]).singular, routh_table([1, 3, 2]).singular
        (True, False)
        """
        return bool(self.zero_pivots or self.zero_rows or self.limit_zero_rows)

    @property
    def symmetric_roots(self) -> bool:
        """True if a zero row occurred: roots symmetric about the origin (possibly on jR).

        Examples
        --------
        >>> routh_table([1, 1, 1, 1]).symmetric_roots       # (p + 1)(p^2 + 1)
        True
        """
        return bool(self.zero_rows or self.limit_zero_rows)

    @property
    def regular(self) -> bool:
        """True if no zero pivot and no zero row occurred.

        Examples
        --------
        >>> routh_table([1, 2, 2, 4, 11, 10]).regular       # a zero pivot
        False
        """
        return not self.singular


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

    Parameters
    ----------
    coeffs : coefficient sequence, sympy.Poly or expression
        ``[a0, ..., an]``, highest power first, validated by :func:`as_coeffs`.

    Returns
    -------
    RouthTable
        Rows, first column, its signs and sign changes, and the singular cases met.

    Raises
    ------
    ValueError
        Empty input, NaN/inf, zero leading coefficient.
    TypeError
        Wrong coefficient types (None, str, bool, complex).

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
        axis = exact_counts(c.to_fractions())[1] if (zero_rows or limit_zero_rows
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

    Parameters
    ----------
    coeffs : coefficient sequence, sympy.Poly or expression
        ``[a0, ..., an]`` with ``n >= 1``, highest power first.

    Returns
    -------
    sympy.Matrix or numpy.ndarray
        The ``n x n`` Hurwitz matrix.

    Raises
    ------
    ValueError
        Degree 0, empty input, NaN/inf, zero leading coefficient.
    TypeError
        Wrong coefficient types.

    Examples
    --------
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

    Parameters
    ----------
    coeffs : coefficient sequence, sympy.Poly or expression
        ``[a0, ..., an]`` with ``n >= 1``, highest power first.

    Returns
    -------
    list or numpy.ndarray
        ``[Delta_1, ..., Delta_n]`` (exact sympy values, or floats).

    Raises
    ------
    ValueError
        Degree 0, empty input, NaN/inf, zero leading coefficient.
    TypeError
        Wrong coefficient types.

    Examples
    --------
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


