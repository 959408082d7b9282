r"""Root counts and the Hurwitz test: scalar and batch, exact and float — one kernel each.

The float rule
--------------
This docstring is the one place where the float rule is stated; every verdict function of the
library (:func:`root_counts`, :func:`count_rhp_roots`, :func:`count_imaginary_axis_roots`,
:func:`is_hurwitz`, :func:`root_counts_batch`, :func:`count_rhp_roots_batch`,
:func:`is_hurwitz_batch`, and through them ``regions``, ``rootlocus`` and ``abscissa``)
follows it.

* **What is decided.**  Float coefficients are data known to a relative precision: a float
  verdict is one that holds for *every* polynomial whose coefficients differ from the given
  ones by at most the relative amount :data:`FLOAT_RTOL` (``2^-50``, eight units in the last
  place) each.  ``left`` and ``right`` count roots proved to stay in the open left / right
  half-plane for all of them; ``axis`` counts the roots that cannot be separated from the
  imaginary axis at that precision (roots on the axis, and roots within their error bound of
  it) and :attr:`RootCounts.certified` is then ``False``: an explicit "undecided", never a
  confident wrong answer.  :func:`is_hurwitz` is ``True`` only when all ``n`` roots are proved
  to lie left.  An exactly zero coefficient stays zero (a trailing zero is a root exactly at 0).
* **Scale invariance.**  Multiplying the polynomial by a constant or substituting
  ``s -> alpha s`` maps this set of polynomials onto the set belonging to the scaled
  coefficients (up to one rounding of the scaled coefficients, ``2^-53``, well inside
  :data:`FLOAT_RTOL`), so a proved verdict of one is never contradicted by the other, and for
  powers of two the verdicts are identical (the scaling is exact, see below).
* **How.**  Each row is normalised without round-off: multiplied by ``2^-e0`` (``e0`` the binary
  exponent of the leading coefficient) and ``s`` rescaled by ``2^k``, ``2^k`` within a factor
  two of Fujiwara's root bound, so the roots have modulus ``<= 4``.  First a float Routh
  table with a rigorous running bound on every entry (interval-style: the data's
  ``FLOAT_RTOL`` plus the rounding of each operation): if every pivot is proved nonzero the
  table is regular for every polynomial of the set, so none has an imaginary-axis root and the
  sign changes are the RHP count (Routh's theorem).  Rows with an unproved pivot:
  companion-matrix eigenvalues ``z_k`` and the inclusion discs of Braess & Hadeler
  (Numer. Math. 21, 1973; after Smith, J. ACM 17, 1970)
  ``|z - z_k| <= n |g(z_k)| / |g_0 prod_{j != k}(z_k - z_j)|``: for every polynomial ``g`` of
  degree ``n`` their union contains all roots of ``g`` and a connected component of ``m``
  discs holds exactly ``m`` of them.  Bounding ``|g(z_k)|`` over the whole set (value of
  ``f``, its evaluation error and ``FLOAT_RTOL * sum |a_i| |z_k|^(n-i)``) gives discs valid
  for all of its polynomials at once; a component that does not meet the axis is decided.
  Rows that cannot be normalised within the float range (coefficients spanning more than
  ~600 decades) are handled the same way in multiprecision (mpmath), so extreme but finite
  coefficients (``[1e-10, 1e300]``) work.  The degree is the number of coefficients after the
  leading one: only an exactly zero leading coefficient is a degree drop.
* **Exact decisions on floats, if wanted.**  ``tol=0`` decides exactly on the binary values of
  the floats (each float is a dyadic rational; Routh in Fractions, gcd/Sturm over QQ in the
  singular cases), with no precision set; ``tol > 0`` asks for a safety strip: roots with
  ``|Re z| <= tol * R`` (``R`` = :func:`rootstab_lib.poly.root_scale`) count as ``axis``
  (``delta`` in :class:`RootCounts`), decided exactly from ``f(p -+ delta)``.

Exact input (ints, Fractions, sympy Rationals) is decided exactly by the same kernels.

Examples
--------
>>> is_hurwitz([1e-12, 1.0, 1.0])            # roots -1 and -1e12
True
>>> count_rhp_roots(np.poly([0.005, -1, -1e8]))
1
>>> is_hurwitz([1e-10, 1e300])
True
>>> rc = root_counts(np.poly([1j, -1j, -1.0]) * 3.1)   # +-j: undecided at float precision
>>> (rc.left, rc.axis, rc.right, rc.certified)
(1, 2, 0, False)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np

from rootstab_lib.poly.coeffs import (
    _require_numeric,
    _taylor_shift_fractions,
    as_coeffs,
    root_scale,
)
from rootstab_lib.poly.routh import _hurwitz_exact, _routh_regular_fractions, exact_counts
from rootstab_lib.validation import nonnegative, real_array

__all__ = [
    "FLOAT_RTOL",
    "RootCounts",
    "RootCountsBatch",
    "root_counts",
    "count_rhp_roots",
    "count_imaginary_axis_roots",
    "is_hurwitz",
    "root_counts_batch",
    "count_rhp_roots_batch",
    "is_hurwitz_batch",
]

_U = 2.0 ** -53
_ETA = 2.0 ** -1060  # absolute rounding error of an underflow

#: Relative precision of float coefficients assumed by the float rule (8 ulps).
FLOAT_RTOL = 2.0 ** -50
_TINY = np.finfo(float).tiny


@dataclass(frozen=True)
class RootCounts:
    """Numbers of roots (with multiplicity) left of, on, and right of the imaginary axis.

    With a margin ``delta > 0`` (``tol > 0``): ``left`` counts ``Re z < -delta``, ``axis``
    counts ``|Re z| <= delta`` and ``right`` counts ``Re z > delta``.

    Parameters
    ----------
    left, axis, right : int
        Root counts (with multiplicity); they add up to the degree.
    delta : float
        The half-width of the strip counted as "axis" (0 without a margin).
    certified : bool
        ``False`` if ``axis`` contains float roots that could not be separated from the axis
        at the float precision (see the float rule); not part of the comparison ``==``.

    Examples
    --------
    >>> root_counts([1, 1, 2, 24])
    RootCounts(left=1, axis=0, right=2, delta=0.0)
    >>> root_counts([1, 0, 1]).axis
    2
    """

    left: int
    axis: int
    right: int
    delta: float = 0.0
    certified: bool = field(default=True, compare=False, repr=False)


@dataclass(frozen=True)
class RootCountsBatch:
    """Root counts of many polynomials (one entry per row), see :func:`root_counts_batch`.

    Parameters
    ----------
    left, axis, right : numpy.ndarray of int
        ``-1`` in every field for a row whose leading coefficient is zero (degree drop).
    certified : numpy.ndarray of bool
        ``False`` for rows whose ``axis`` count holds undecided roots (see the float rule).

    Examples
    --------
    >>> b = root_counts_batch([[1.0, 3.0, 2.0], [1.0, -1.0, 2.0]])
    >>> b.right.tolist(), b.certified.tolist()
    ([0, 2], [True, True])
    """

    left: np.ndarray
    axis: np.ndarray
    right: np.ndarray
    certified: np.ndarray


# --------------------------------------------------------------------------------------------
# exact kernels on Fractions
# --------------------------------------------------------------------------------------------
def _counts_fractions(a: list[Fraction]) -> tuple[int, int, int]:
    """Exact (left, axis, right): trailing zeros are roots at 0; a regular Routh table gives
    the right count as its sign changes; singular tables go to gcd/Sturm."""
    z = 0
    while len(a) - z > 1 and a[len(a) - 1 - z] == 0:
        z += 1
    b = a[: len(a) - z]
    n = len(b) - 1
    if n == 0:
        return (0, z, 0)
    col = _routh_regular_fractions(b)
    if col is not None:
        right = sum(1 for x, y in zip(col, col[1:], strict=False) if (x > 0) != (y > 0))
        return (n - right, z, right)
    left, axis, right = exact_counts(b)
    return (left, axis + z, right)


# --------------------------------------------------------------------------------------------
# float kernels (batch)
# --------------------------------------------------------------------------------------------
def _prescale(C: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Exact power-of-two normalisation: ``B = 2^(-e0 - k i) a_i``; ``ok`` where no bit is lost.

    Returns (B, k, ok); the roots of row ``B`` are those of ``C`` divided by ``2^k``.
    """
    N, L = C.shape
    _, e = np.frexp(C)
    e = e.astype(np.int64)
    if L > 1:
        i = np.arange(1, L)
        with np.errstate(invalid="ignore"):
            r = np.where(C[:, 1:] != 0, (e[:, 1:] - e[:, :1]) / i, -np.inf)
        k = np.max(r, axis=1)
        k = np.where(np.isfinite(k), np.ceil(k), 0).astype(np.int64)
    else:
        k = np.zeros(N, dtype=np.int64)
    shift = -e[:, :1] - k[:, None] * np.arange(L)[None, :]
    shift = np.clip(shift, -4000, 4000)
    with np.errstate(over="ignore", under="ignore"):
        B = np.ldexp(C, shift)
        back = np.ldexp(B, -shift)
    ok = np.all(back == C, axis=1) & np.all(np.isfinite(B), axis=1)
    ok &= np.all((B == 0) | (np.abs(B) >= _TINY * 2.0 ** 60), axis=1)
    return B, k, ok


def _routh_certified(B: np.ndarray, hurwitz_only: bool = False
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Float Routh table with a rigorous running bound on every entry (interval-style: the
    data's :data:`FLOAT_RTOL`, the rounding of each operation and an absolute ``2^-1060`` for
    underflow; an overflow makes a pivot unproved).

    Returns per row ``(changes, regular, not_hurwitz)``: the sign changes of the first column,
    whether every pivot is proved nonzero (then, for every polynomial of the float rule's set,
    the table is regular: no root on the axis and ``changes`` roots in the RHP — Routh's
    theorem), and whether a pivot of the wrong sign is proved before any unproved one (then
    no polynomial of the set is Hurwitz; with ``hurwitz_only`` a few-row table stops there).
    The table is homogeneous in the coefficients and
    in ``s -> alpha s``, so no normalisation is needed; columns are contiguous 1-D arrays.
    """
    N, L = B.shape
    if N <= 16:  # a few rows: the same operations on Python floats (no numpy call overhead)
        out = [_routh_certified_row(row, hurwitz_only) for row in B.tolist()]
        return (np.array([o[0] for o in out], dtype=int), np.array([o[1] for o in out]),
                np.array([o[2] for o in out]))
    r0 = [np.ascontiguousarray(B[:, k]) for k in range(0, L, 2)]
    r1 = [np.ascontiguousarray(B[:, k]) for k in range(1, L, 2)]
    e0 = [FLOAT_RTOL * np.abs(x) for x in r0]
    e1 = [FLOAT_RTOL * np.abs(x) for x in r1]
    prev = np.sign(B[:, 0])
    sgn = prev.copy()
    changes = np.zeros(N, dtype=int)
    regular = np.ones(N, dtype=bool)
    not_hurwitz = np.zeros(N, dtype=bool)
    with np.errstate(all="ignore"):
        for _ in range(L - 1):
            piv, ep = r1[0], e1[0]
            apiv = np.abs(piv)
            bad = ~(apiv > ep) | ~np.isfinite(apiv)
            cur = np.sign(piv)
            not_hurwitz |= regular & ~bad & (cur != sgn)
            regular &= ~bad
            changes += (cur != prev) & regular
            prev = cur
            new, enew = _routh_step(r0, r1, e0, e1, np.where(bad, 1.0, piv), ep,
                                    np.where(bad, 1.0, apiv - ep))
            if not new:
                break
            r0, r1, e0, e1 = r1, new, e1, enew
    return changes, regular, not_hurwitz


_U2 = 2 * _U
_GROW = 1 + 16 * _U


def _routh_step(r0: list[Any], r1: list[Any], e0: list[Any], e1: list[Any], piv: Any, ep: Any,
                den: Any, u: float = _U, u2: float = _U2, grow: float = _GROW,
                eta: float = _ETA) -> tuple[list[Any], list[Any]]:
    """One elimination step of the certified Routh table: the next row and its error bounds.

    The one kernel of :func:`_routh_certified` (entries are columns: numpy arrays, one value
    per polynomial) and :func:`_routh_certified_row` (entries are Python floats): the same
    IEEE operations in the same order, so both give the same verdicts.  ``r0, r1`` are the
    two rows above (entries and bounds ``e0, e1``), ``piv = r1[0]`` with bound ``ep``,
    ``den = |piv| - ep > 0`` (proved nonzero pivot).  New entry ``r0[k] - f r1[k]`` with
    ``f = r0[0]/piv``; its bound adds the propagated data bounds (first order in the bounds
    of ``r0[k]``, ``r1[k]`` and of ``f``) and the rounding of the product and the
    difference, inflated by ``_GROW`` for the neglected higher-order terms, plus ``_ETA``
    for underflow.  (The constants are default arguments: local names, fast in the row loop.)
    """
    f = r0[0] / piv
    af = abs(f)
    ef = (e0[0] + af * ep) / den + u * af
    n1 = len(r1)
    new = []
    enew = []
    for k in range(1, len(r0)):
        if k < n1:
            x1 = r1[k]
            ex1 = e1[k]
            prod = f * x1
            y = r0[k]
            new.append(y - prod)
            enew.append((e0[k] + af * ex1 + ef * (abs(x1) + ex1)
                         + u2 * (abs(y) + abs(prod))) * grow + eta)
        else:
            new.append(r0[k])
            enew.append(e0[k])
    return new, enew


def _routh_certified_row(c: list[float], hurwitz_only: bool = False) -> tuple[int, bool, bool]:
    """:func:`_routh_certified` for one row, with the same IEEE operations on Python floats."""
    r0, r1 = c[0::2], c[1::2]
    rt = FLOAT_RTOL
    e0 = [rt * abs(x) for x in r0]
    e1 = [rt * abs(x) for x in r1]
    sgn = prev = 1.0 if c[0] > 0 else -1.0
    changes, not_hurwitz = 0, False
    isfinite = math.isfinite
    for _ in range(len(c) - 1):
        piv, ep = r1[0], e1[0]
        apiv = abs(piv)
        if not (apiv > ep) or not isfinite(apiv):
            return changes, False, not_hurwitz
        cur = 1.0 if piv > 0 else -1.0
        if cur != prev:
            changes += 1
        if cur != sgn:
            not_hurwitz = True
            if hurwitz_only:
                return changes, False, True
        prev = cur
        new, enew = _routh_step(r0, r1, e0, e1, piv, ep, apiv - ep)
        if not new:
            break
        r0, r1, e0, e1 = r1, new, e1, enew
    return changes, True, not_hurwitz


def _certified_roots(B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Companion roots ``Z`` of the rows of ``B`` and inclusion radii valid for every
    polynomial within :data:`FLOAT_RTOL` of the row (Braess–Hadeler discs)."""
    from rootstab_lib.poly.roots import _companion_eigvals

    N, L = B.shape
    n = L - 1
    Z = _companion_eigvals(B)
    az = np.abs(Z)
    v = np.zeros_like(Z) + B[:, :1]
    s = np.abs(B[:, :1]) * np.ones_like(az)
    for j in range(1, L):
        v = v * Z + B[:, j:j + 1]
        s = s * az + np.abs(B[:, j:j + 1])
    num = np.abs(v) + (FLOAT_RTOL + 8 * (n + 1) * _U) * s
    D = np.abs(Z[:, :, None] - Z[:, None, :])
    idx = np.arange(n)
    D[:, idx, idx] = 1.0
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        logden = np.sum(np.log(D), axis=2)
        R = (n * num / ((1 - FLOAT_RTOL) * np.abs(B[:, :1])) * np.exp(-logden)
             * (1 + 1e-9))
    R = np.where(np.isfinite(R), R, np.inf)
    return Z, R


def _components(z: Any, r: Any) -> tuple[int, int, int]:
    """(left, axis, right) from inclusion discs: a connected component of m discs holds m
    roots; it is left/right if it does not meet the axis, else its roots are undecided."""
    n = len(z)
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i in range(n):
        for j in range(i + 1, n):
            if abs(z[i] - z[j]) <= r[i] + r[j]:
                parent[find(i)] = find(j)
    groups: dict[int, list[int]] = {}
    for i in range(n):
        groups.setdefault(find(i), []).append(i)
    left = axis = right = 0
    for members in groups.values():
        lo = min(z[i].real - r[i] for i in members)
        hi = max(z[i].real + r[i] for i in members)
        if hi < 0:
            left += len(members)
        elif lo > 0:
            right += len(members)
        else:
            axis += len(members)
    return left, axis, right


def _counts_mp(a: list[float]) -> tuple[int, int, int]:
    """The float rule in multiprecision, for rows outside the float range (any exponent)."""
    import mpmath

    from rootstab_lib.poly.roots import mp_roots

    with mpmath.workdps(30):
        c = [mpmath.mpf(x) for x in a]
        n = len(c) - 1
        zs = mp_roots(c, dps=30)
        rs = []
        for k, zk in enumerate(zs):
            v = mpmath.polyval(c, zk)
            sabs = mpmath.polyval([abs(x) for x in c], abs(zk))
            den = abs(c[0]) * (1 - FLOAT_RTOL)
            for j, zj in enumerate(zs):
                if j != k:
                    den *= abs(zk - zj)
            rs.append(n * (abs(v) + (FLOAT_RTOL + mpmath.mpf(10) ** -25) * sabs) / den
                      if den else mpmath.inf)
        return _components(zs, rs)


def _counts_row(a: list[float]) -> tuple[int, int, int, bool]:
    """The float rule for one row (nonzero leading coefficient): (left, axis, right, certified)."""
    z = 0
    while len(a) - z > 1 and a[len(a) - 1 - z] == 0.0:
        z += 1
    b = a[: len(a) - z]
    if len(b) == 1:
        return (0, z, 0, True)
    A = np.array([b])
    B, _, ok = _prescale(A)
    if ok[0]:
        ch, reg, _ = _routh_certified(B)
        if reg[0]:
            return (len(b) - 1 - int(ch[0]), z, int(ch[0]), True)
        Z, R = _certified_roots(B)
        left, axis, right = _components(Z[0].tolist(), R[0].tolist())
    else:
        left, axis, right = _counts_mp(b)
    return (left, axis + z, right, axis == 0)


def _hurwitz_row(c: list[float]) -> bool:
    """:func:`is_hurwitz_batch` for one row (Stodola, certified Routh, inclusion discs)."""
    if c[0] > 0:
        if not all(x > 0 for x in c):
            return False
    elif c[0] < 0:
        if not all(x < 0 for x in c):
            return False
    else:
        return False
    ch, reg, nh = _routh_certified_row(c, True)
    if reg or nh:
        return reg and ch == 0
    return _counts_row(c)[0] == len(c) - 1


def _rows(C: Any, name: str) -> np.ndarray:
    if (isinstance(C, np.ndarray) and C.dtype == np.float64 and C.ndim == 2 and C.size
            and C.shape[1] >= 2 and np.isfinite(C).all()):
        return C

    A = real_array(C, name, ndim=2)
    if A.shape[1] < 2:
        raise ValueError(f"{name}: need at least two columns (degree >= 1), got shape {A.shape}")
    return A


def root_counts_batch(C: Any, *, name: str = "C") -> RootCountsBatch:
    """Root counts (left, axis, right) of many polynomials of one degree, by the float rule.

    The same decision as :func:`root_counts` for every row (one kernel, the float rule of
    the module docstring): a float Routh table with rigorous running error bounds decides
    the rows whose pivots are all proved nonzero (Routh's theorem); the others are decided
    by inclusion discs around exactly scaled companion eigenvalues, and roots whose disc
    component meets the axis are counted as ``axis`` with ``certified`` False.

    Parameters
    ----------
    C : array_like, shape (N, n+1)
        One polynomial per row, highest power first (floats; the float rule of this module).
    name : str
        Argument name used in error messages.

    Returns
    -------
    RootCountsBatch
        Counts per row (``certified`` marks undecided rows); ``-1`` for rows whose leading
        coefficient is exactly zero.

    Raises
    ------
    ValueError
        not 2-D, fewer than two columns, empty, NaN/inf.
    TypeError
        non-numeric or complex entries.

    Examples
    --------
    >>> r = root_counts_batch([[1, -1, 1.25], [1, 3, 2], [1, 0, 1]])
    >>> r.right.tolist(), r.axis.tolist()
    ([2, 0, 0], [0, 0, 2])
    """
    A = _rows(C, name)
    N, L = A.shape
    n = L - 1
    left = np.full(N, -1, dtype=int)
    axis = np.full(N, -1, dtype=int)
    right = np.full(N, -1, dtype=int)
    cert = np.ones(N, dtype=bool)
    lead = A[:, 0] != 0
    if not np.any(lead):
        return RootCountsBatch(left, axis, right, cert)
    ok = lead & (A[:, -1] != 0)
    done = np.zeros(N, dtype=bool)
    idx = np.nonzero(ok)[0]
    if idx.size:
        ch, reg, _ = _routh_certified(A[idx])
        good = idx[reg]
        right[good] = ch[reg]
        axis[good] = 0
        left[good] = n - ch[reg]
        done[good] = True
        ok[good] = False
    fast = np.nonzero(ok)[0]
    if fast.size:
        B, _, sc = _prescale(A[fast])
        fast, B = fast[sc], B[sc]
    if fast.size:
        Z, R = _certified_roots(B)
        sure = np.all(np.abs(Z.real) > R, axis=1)
        rr = np.sum(Z.real > 0, axis=1)
        good = fast[sure]
        right[good] = rr[sure]
        axis[good] = 0
        left[good] = n - rr[sure]
        done[fast[sure]] = True
    for i in np.nonzero(lead & ~done)[0].tolist():
        left[i], axis[i], right[i], cert[i] = _counts_row(A[i].tolist())
    return RootCountsBatch(left, axis, right, cert)


def count_rhp_roots_batch(C: Any, *, name: str = "C") -> np.ndarray:
    """Numbers of roots with ``Re z > 0`` of many polynomials (rows), by the float rule.

    The ``right`` field of :func:`root_counts_batch` (the same kernel, the same verdicts as
    :func:`count_rhp_roots` row by row).

    Parameters
    ----------
    C : array_like, shape (N, n+1)
        One polynomial per row, highest power first.
    name : str
        Argument name used in error messages.

    Returns
    -------
    numpy.ndarray of int
        ``-1`` for a row with a zero leading coefficient (degree drop).

    Raises
    ------
    ValueError, TypeError
        as :func:`root_counts_batch`.

    Examples
    --------
    >>> count_rhp_roots_batch([[1, -1, 1.25], [1, 3, 2], [0, 1, 1]]).tolist()
    [2, 0, -1]
    >>> count_rhp_roots_batch([np.poly([-10.0] * 14)]).tolist()
    [0]
    """
    return root_counts_batch(C, name=name).right


def is_hurwitz_batch(C: Any, *, name: str = "C") -> np.ndarray:
    """Hurwitz test of many polynomials of one degree (rows of ``C``), by the float rule.

    A float Routh table with running error bounds for all rows at once; rows with a pivot
    within its error bound of zero go to the inclusion discs of the float rule (module
    docstring).  ``True`` only if every root is proved to lie in the left half-plane; a zero
    leading coefficient gives ``False`` (degree drop).  Why it is correct: by Routh's theorem
    a row is Hurwitz iff its regular table's first column has one sign; a pivot whose
    running error bound excludes zero has a proved sign, and rows where some bound does not
    are decided by the proved root inclusion discs instead of the rounded pivots.

    Parameters
    ----------
    C : array_like, shape (N, n+1)
        One polynomial per row, highest power first.
    name : str
        Argument name used in error messages.

    Returns
    -------
    numpy.ndarray of bool

    Raises
    ------
    ValueError, TypeError
        as :func:`root_counts_batch`.

    Examples
    --------
    >>> is_hurwitz_batch([[1, 6, 11, 6], [1, 1, 1, 1], [1, 1, 2, 24]]).tolist()
    [True, False, False]
    """
    A = _rows(C, name)
    N = A.shape[0]
    if N <= 16:  # a few rows: the same decisions without numpy call overhead
        return np.array([_hurwitz_row(row) for row in A.tolist()], dtype=bool)
    out = np.zeros(N, dtype=bool)
    lead = A[:, 0] != 0
    # Stodola: a Hurwitz polynomial has all coefficients nonzero and of one sign; an exact zero
    # or an opposite sign stays so for every polynomial of the float rule's set
    ok = lead & np.all(A * np.sign(A[:, :1]) > 0, axis=1)
    lead = ok.copy()
    idx = np.nonzero(ok)[0]
    if idx.size:
        ch, reg, nh = _routh_certified(A[idx] if idx.size < N else A, hurwitz_only=True)
        sure = reg | nh
        out[idx[sure]] = reg[sure] & (ch[sure] == 0)
        ok[idx[~sure]] = False
    for i in np.nonzero(lead & ~ok)[0].tolist():
        lft = _counts_row(A[i].tolist())[0]
        out[i] = lft == A.shape[1] - 1
    return out


# --------------------------------------------------------------------------------------------
# scalar API
# --------------------------------------------------------------------------------------------
def _margin(c: Any, tol: Any) -> Fraction:
    if tol is None:
        return Fraction(0)
    tol = nonnegative(tol, "tol")
    if tol == 0.0:
        return Fraction(0)
    R = root_scale(c)
    if not math.isfinite(R):
        raise ValueError("tol: the margin tol * root_scale is out of the supported float range")
    return Fraction(tol * R)


def root_counts(coeffs: Any, *, tol: float | None = None) -> RootCounts:
    """Count the roots in the open left half-plane, on the imaginary axis, in the open RHP.

    Exact for rational input; float input follows the float rule of this module (proved
    counts, undecided roots counted as ``axis`` with ``certified=False``); ``tol=0`` decides
    exactly on the binary values of floats; ``tol > 0`` counts the strip
    ``|Re z| <= tol * R`` as "axis" (see the module docstring).

    Method (exact, over the rationals): a regular Routh table gives the RHP count as its sign
    changes (Routh's theorem); otherwise ``D = gcd(f(p), f(-p))`` gathers the roots symmetric
    about the origin, and a Cauchy index by Sturm's theorem counts the rest
    (``rootstab_lib.poly.routh.exact_counts``).  Counts in a strip are obtained exactly
    from the counts of the shifted polynomials ``f(p + delta)`` and ``f(p - delta)``.

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first (see :func:`rootstab_lib.poly.as_coeffs`).
    tol : float, optional
        ``None``: the float rule; ``0``: exact on the binary values; ``> 0``: relative
        half-width of a safety strip.

    Returns
    -------
    RootCounts

    Raises
    ------
    ValueError
        invalid coefficients (see ``as_coeffs``), negative/NaN ``tol``.
    TypeError
        symbolic coefficients, non-numeric ``tol``.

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
    n = c.degree
    if tol is None and c.kind == "float" and n >= 1:
        r = root_counts_batch(c.to_float()[None, :], name=c.name)
        return RootCounts(int(r.left[0]), int(r.axis[0]), int(r.right[0]), 0.0,
                          bool(r.certified[0]))
    if delta == 0:
        left, axis, right = _counts_fractions(c.to_fractions())
        return RootCounts(left, axis, right, 0.0)
    a = c.to_fractions()
    right = _counts_fractions(_taylor_shift_fractions(a, delta))[2]
    left = _counts_fractions(_taylor_shift_fractions(a, -delta))[0]
    return RootCounts(left, n - left - right, right, float(delta))


def count_rhp_roots(coeffs: Any, *, tol: float | None = None) -> int:
    """Number of roots with ``Re z > 0`` (``> delta`` with a margin), with multiplicity.

    The ``right`` field of :func:`root_counts`, hence correct for the same reasons: Routh's
    theorem for a regular table, otherwise the gcd of ``f(p)`` and ``f(-p)`` and a Sturm
    count of the rest (exact for rational input; the float rule for floats).

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first.
    tol : float, optional
        Margin, see :func:`root_counts`.

    Returns
    -------
    int

    Raises
    ------
    ValueError, TypeError
        as :func:`root_counts`.

    Examples
    --------
    >>> count_rhp_roots([1, 1, 2, 24])
    2
    >>> count_rhp_roots([1, 2, 2, 4, 11, 10])   # zero pivot in the Routh table
    2
    """
    return root_counts(coeffs, tol=tol).right


def count_imaginary_axis_roots(coeffs: Any, *, tol: float | None = None) -> int:
    """Number of roots on the imaginary axis (``|Re z| <= delta`` with a margin).

    The ``axis`` field of :func:`root_counts`: every imaginary-axis root ``jw`` is also a
    root of ``f(-p)``, so they all lie among the roots of ``gcd(f(p), f(-p))``, where they
    are separated from the pairs ``+-x`` exactly (Sturm).  For float input undecided roots
    near the axis are included (``root_counts(...).certified`` tells them apart).

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first.
    tol : float, optional
        Margin, see :func:`root_counts`.

    Returns
    -------
    int

    Raises
    ------
    ValueError, TypeError
        as :func:`root_counts`.

    Examples
    --------
    >>> count_imaginary_axis_roots([1, 1, 1, 1])          # roots -1, +-j
    2
    >>> count_imaginary_axis_roots([1, 0, 2, 0, 1, 0])    # p (p^2 + 1)^2
    5
    """
    return root_counts(coeffs, tol=tol).axis


def is_hurwitz(coeffs: Any, *, tol: float | None = None) -> bool:
    r"""True iff every root lies in the open left half-plane ``Re z < 0``.

    Rational input: the Routh test in rational arithmetic (a Hurwitz polynomial has a regular
    Routh table whose first column has one sign, so a zero pivot or zero row means "not
    Hurwitz").  Float input: the float rule of this module (``True`` only if every root is
    proved to lie left at the float precision).  ``tol=0``: exact on the binary values of
    the floats.  ``tol > 0``: every root must satisfy
    ``Re z < -tol * R`` (decided exactly on ``f(p - delta)``).

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first.
    tol : float, optional
        Relative safety margin (``>= 0``), see the module docstring.

    Returns
    -------
    bool

    Raises
    ------
    ValueError
        invalid coefficients, negative/NaN ``tol``.
    TypeError
        symbolic coefficients (use :func:`rootstab_lib.poly.hurwitz_determinants` or
        :func:`rootstab_lib.poly.routh_table` to derive conditions).

    Examples
    --------
    >>> is_hurwitz([1, 6, 11, 6])             # (p+1)(p+2)(p+3)
    True
    >>> is_hurwitz([1, 1, 1, 1])              # roots on the imaginary axis: not Hurwitz
    False
    >>> is_hurwitz([1.0, 1e-13, 1.0])         # Re z = -5e-14, far beyond the float error
    True
    >>> is_hurwitz([1.0, 1e-13, 1.0], tol=1e-10)  # with a margin of 2e-10: marginal
    False
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "is_hurwitz")
    delta = _margin(c, tol)
    if tol is None and c.kind == "float" and c.degree >= 1:
        return bool(is_hurwitz_batch(c.to_float()[None, :], name=c.name)[0])
    a = c.to_fractions()
    if delta:
        a = _taylor_shift_fractions(a, -delta)
    return _hurwitz_exact(a)
