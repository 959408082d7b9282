r"""Root counts and the Hurwitz test: scalar and batch, exact and float — one kernel each.

The float rule
--------------
This docstring is the one place where the float rule is stated; every verdict function of the
library (:func:`root_counts`, :func:`count_rhp_roots`, :func:`count_imaginary_axis_roots`,
:func:`is_hurwitz`, :func:`root_counts_batch`, :func:`count_rhp_roots_batch`,
:func:`is_hurwitz_batch`, the sign of :func:`rootstab_lib.poly.spectral_abscissa`, and through
them ``regions``, ``rootlocus`` and ``abscissa``) follows it.

* **What is decided.**  A float coefficient is an exact dyadic rational; the verdict is the
  *exact* verdict for the polynomial whose coefficients are these binary values.  So a float
  verdict is never a guess: it is the same as the exact verdict on
  ``[Fraction(a) for a in coeffs]``.
* **Scale invariance.**  Multiplying the polynomial by a constant ``c`` or substituting
  ``s -> alpha s`` does not change the exact verdict; with ``c``, ``alpha`` powers of two the
  float coefficients are scaled without rounding and the verdict is identical; otherwise it can
  change only through the rounding of the scaled coefficients (relative ``2^-53``), i.e. only
  for a polynomial with a root that this rounding moves across the axis.
* **How (fast path).**  Each row is normalised without round-off: multiplied by ``2^-e0``
  (``e0`` the binary exponent of the leading coefficient) and ``s`` rescaled by ``2^k``, ``2^k``
  a power of two within a factor 2 of Fujiwara's root bound, so the roots have modulus
  ``<= 4``.  Hurwitz: a float Routh table with a running error bound on every entry
  (first-order error analysis of each operation plus the propagated bounds); every pivot whose
  sign is certain decides.  Counts: companion-matrix eigenvalues ``z_k`` and the inclusion
  discs of Braess & Hadeler (Numer. Math. 21, 1973; Smith, J. ACM 17, 1970)
  ``|z - z_k| <= n |f(z_k)| / |a_0 prod_{j != k}(z_k - z_j)|`` with the rounding error of the
  evaluation of ``f(z_k)`` added: their union contains every root and a connected component of
  ``m`` discs holds exactly ``m`` roots, so when no disc meets the imaginary axis the counts are
  proved.  The degree is the number of coefficients after the leading one: only an exactly zero
  leading coefficient is a degree drop (relative to nothing — a tiny leading coefficient is a
  large root, not a lost one).
* **Escalation.**  When a pivot or a disc is within its error bound of zero / of the axis, the
  decision is taken in exact rational arithmetic on the binary values (Routh in Fractions;
  in its singular cases ``gcd``/Sturm over QQ, :func:`rootstab_lib.poly.routh.exact_counts`).
  This never fails for finite floats, at any exponent (``[1e-10, 1e300]`` works), so no
  "undecided" is needed; roots exactly on the axis of the binary polynomial are counted as
  ``axis``.
* **A margin, if wanted.**  ``tol > 0`` asks for a safety strip: roots with
  ``|Re z| <= tol * R`` (``R`` = :func:`rootstab_lib.poly.root_scale`) count as ``axis``
  (``delta`` in :class:`RootCounts`), decided exactly from ``f(p -+ delta)``.  ``tol=None``
  and ``tol=0`` are the rule above.

Exact input (ints, Fractions, sympy Rationals) is decided exactly by the same kernels.

Examples
--------
>>> is_hurwitz([1e-12, 1.0, 1.0])            # roots -1 and -1e12
True
>>> count_rhp_roots(np.poly([0.005, -1, -1e8]))
1
>>> is_hurwitz([1e-10, 1e300])
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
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
_TINY = np.finfo(float).tiny


@dataclass(frozen=True)
class RootCounts:
    """Numbers of roots (with multiplicity) left of, on, and right of the imaginary axis.

    With a margin ``delta > 0`` (``tol > 0``): ``left`` counts ``Re z < -delta``, ``axis``
    counts ``|Re z| <= delta`` and ``right`` counts ``Re z > delta``.

    Attributes
    ----------
    left, axis, right : int
    delta : float
        The half-width of the strip counted as "axis" (0 without a margin).
    """

    left: int
    axis: int
    right: int
    delta: float = 0.0


@dataclass(frozen=True)
class RootCountsBatch:
    """Root counts of many polynomials (one entry per row), see :func:`root_counts_batch`.

    Attributes
    ----------
    left, axis, right : numpy.ndarray of int
        ``-1`` in every field for a row whose leading coefficient is zero (degree drop).
    escalated : numpy.ndarray of bool
        Rows decided in exact arithmetic (a root within its float error bound of the axis).
    """

    left: np.ndarray
    axis: np.ndarray
    right: np.ndarray
    escalated: np.ndarray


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


def _routh_certified(B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Float Routh test with running error bounds.  Returns (hurwitz, certain) per row."""
    N, L = B.shape
    w = (L + 1) // 2 + 1
    r0 = np.zeros((N, w))
    r1 = np.zeros((N, w))
    r0[:, : len(range(0, L, 2))] = B[:, 0::2]
    r1[:, : len(range(1, L, 2))] = B[:, 1::2]
    e0 = np.zeros((N, w))
    e1 = np.zeros((N, w))
    sgn = np.sign(B[:, 0])
    decided = np.zeros(N, dtype=bool)
    result = np.zeros(N, dtype=bool)
    unsure = np.zeros(N, dtype=bool)
    with np.errstate(all="ignore"):
        for _ in range(L - 1):
            piv, ep = r1[:, 0], e1[:, 0]
            bad = ~(np.abs(piv) > ep) | ~np.isfinite(piv)
            live = ~decided
            unsure |= live & bad
            wrong = live & ~bad & (np.sign(piv) != sgn)
            result[wrong] = False
            decided |= wrong | (live & bad)
            safe = np.where(bad, 1.0, piv)
            f = r0[:, 0] / safe
            af = np.abs(f)
            ef = (e0[:, 0] + af * ep) / np.where(bad, 1.0, np.abs(piv) - ep) + _U * af
            r2 = np.zeros_like(r0)
            e2 = np.zeros_like(r0)
            prod = f[:, None] * r1[:, 1:]
            r2[:, :-1] = r0[:, 1:] - prod
            e2[:, :-1] = (e0[:, 1:] + af[:, None] * e1[:, 1:]
                          + ef[:, None] * (np.abs(r1[:, 1:]) + e1[:, 1:])
                          + 2 * _U * (np.abs(r0[:, 1:]) + np.abs(prod))) * (1 + 16 * _U)
            r0, r1, e0, e1 = r1, r2, e1, e2
    result[~decided] = True
    return result, ~unsure


def _certified_roots(B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Companion roots ``Z`` of the rows of ``B`` and their inclusion radii (Braess–Hadeler)."""
    from rootstab_lib.poly.roots import batch_companion_roots

    N, L = B.shape
    n = L - 1
    Z = batch_companion_roots(B)
    az = np.abs(Z)
    v = np.zeros_like(Z) + B[:, :1]
    s = np.abs(B[:, :1]) * np.ones_like(az)
    for j in range(1, L):
        v = v * Z + B[:, j:j + 1]
        s = s * az + np.abs(B[:, j:j + 1])
    num = np.abs(v) + 8 * (n + 1) * _U * s
    D = np.abs(Z[:, :, None] - Z[:, None, :])
    idx = np.arange(n)
    D[:, idx, idx] = 1.0
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        logden = np.sum(np.log(D), axis=2)
        R = n * num / np.abs(B[:, :1]) * np.exp(-logden) * (1 + 1e-9)
    R = np.where(np.isfinite(R), R, np.inf)
    return Z, R


def _rows(C: Any, name: str) -> np.ndarray:
    A = real_array(C, name, ndim=2)
    if A.shape[1] < 2:
        raise ValueError(f"{name}: need at least two columns (degree >= 1), got shape {A.shape}")
    return A


def root_counts_batch(C: Any, *, name: str = "C") -> RootCountsBatch:
    """Root counts (left, axis, right) of many polynomials of one degree, by the float rule.

    Parameters
    ----------
    C : array_like, shape (N, n+1)
        One polynomial per row, highest power first (floats; the float rule of this module).
    name : str
        Argument name used in error messages.

    Returns
    -------
    RootCountsBatch
        Counts per row; ``-1`` for rows whose leading coefficient is exactly zero.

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
    esc = np.zeros(N, dtype=bool)
    lead = A[:, 0] != 0
    if not np.any(lead):
        return RootCountsBatch(left, axis, right, esc)
    B, _, ok = _prescale(A)
    ok &= lead & (A[:, -1] != 0)
    fast = np.nonzero(ok)[0]
    if fast.size:
        Z, R = _certified_roots(B[fast])
        sure = np.all(np.abs(Z.real) > R, axis=1)
        rr = np.sum(Z.real > 0, axis=1)
        good = fast[sure]
        right[good] = rr[sure]
        axis[good] = 0
        left[good] = n - rr[sure]
        ok[fast[~sure]] = False
    for i in np.nonzero(lead & ~ok)[0].tolist():
        esc[i] = True
        left[i], axis[i], right[i] = _counts_fractions([Fraction(x) for x in A[i].tolist()])
    return RootCountsBatch(left, axis, right, esc)


def count_rhp_roots_batch(C: Any, *, name: str = "C") -> np.ndarray:
    """Numbers of roots with ``Re z > 0`` of many polynomials (rows), by the float rule.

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
    within its error bound of zero are decided exactly (Routh in Fractions on the binary
    values).  A zero leading coefficient gives ``False`` (degree drop).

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
    out = np.zeros(N, dtype=bool)
    lead = A[:, 0] != 0
    B, _, ok = _prescale(A)
    ok &= lead
    idx = np.nonzero(ok)[0]
    if idx.size:
        res, sure = _routh_certified(B[idx])
        out[idx[sure]] = res[sure]
        ok[idx[~sure]] = False
    for i in np.nonzero(lead & ~ok)[0].tolist():
        out[i] = _hurwitz_exact([Fraction(x) for x in A[i].tolist()])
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

    Exact for rational input; float input follows the float rule of this module (exact on the
    binary values, certified float fast path); ``tol > 0`` counts the strip
    ``|Re z| <= tol * R`` as "axis" (see the module docstring).

    Method (exact, over the rationals): a regular Routh table gives the RHP count as its sign
    changes (Routh's theorem); otherwise ``D = gcd(f(p), f(-p))`` gathers the roots symmetric
    about the origin, and a Cauchy index by Sturm's theorem counts the rest
    (:func:`rootstab_lib.poly.routh.exact_counts`).  Counts in a strip are obtained exactly
    from the counts of the shifted polynomials ``f(p + delta)`` and ``f(p - delta)``.

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first (see :func:`rootstab_lib.poly.as_coeffs`).
    tol : float, optional
        Relative half-width of a safety strip (``>= 0``).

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
    if delta == 0:
        if c.kind == "float" and n >= 1:
            r = root_counts_batch(c.to_float()[None, :], name=c.name)
            return RootCounts(int(r.left[0]), int(r.axis[0]), int(r.right[0]), 0.0)
        left, axis, right = _counts_fractions(c.to_fractions())
        return RootCounts(left, axis, right, 0.0)
    a = c.to_fractions()
    right = _counts_fractions(_taylor_shift_fractions(a, delta))[2]
    left = _counts_fractions(_taylor_shift_fractions(a, -delta))[0]
    return RootCounts(left, n - left - right, right, float(delta))


def count_rhp_roots(coeffs: Any, *, tol: float | None = None) -> int:
    """Number of roots with ``Re z > 0`` (``> delta`` with a margin), with multiplicity.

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
    Hurwitz").  Float input: the float rule of this module (exact on the binary values, a
    certified float Routh table as fast path).  ``tol > 0``: every root must satisfy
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
    >>> is_hurwitz([1.0, 1e-13, 1.0])         # Re z = -5e-14: Hurwitz on the binary values
    True
    >>> is_hurwitz([1.0, 1e-13, 1.0], tol=1e-10)  # with a margin of 2e-10: marginal
    False
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "is_hurwitz")
    delta = _margin(c, tol)
    if delta == 0 and c.kind == "float" and c.degree >= 1:
        return bool(is_hurwitz_batch(c.to_float()[None, :], name=c.name)[0])
    a = c.to_fractions()
    if delta:
        a = _taylor_shift_fractions(a, -delta)
    return _hurwitz_exact(a)
