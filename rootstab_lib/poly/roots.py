r"""Roots: float (batched companion matrices), multiprecision, and the spectral abscissa.

The float roots are the eigenvalues of companion matrices after the exact power-of-two
normalisation of :mod:`rootstab_lib.poly.counts` (so their accuracy does not depend on the
scale of the polynomial); multiprecision roots use ``mpmath.polyroots`` with a companion-matrix
fallback in the same precision (one routine, :func:`mp_roots`).  The sign of
:func:`spectral_abscissa` follows the float rule (certified; exact input exact).

Examples
--------
>>> spectral_abscissa([1, 3, 2])
-1.0
>>> np.sort(batch_companion_roots([[1.0, -3.0, 2.0]])[0].real).tolist()
[1.0, 2.0]
"""

from __future__ import annotations

import numbers
from collections.abc import Iterable
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np
import sympy

from rootstab_lib.poly.coeffs import _BAD_SYMPY, P, _is_bool, _require_numeric, as_coeffs
from rootstab_lib.validation import integer, real_array

__all__ = [
    "batch_companion_roots",
    "mp_roots",
    "spectral_abscissa",
    "spectral_abscissa_batch",
    "poly_from_roots",
]


def batch_companion_roots(C: Any, *, name: str = "C") -> np.ndarray:
    """Roots of many polynomials of one degree at once: rows of ``C`` → array ``(N, n)``.

    Builds all companion matrices in one array and calls ``numpy.linalg.eigvals`` once: the
    eigenvalues of the companion matrix of a monic polynomial are exactly its roots, and one
    batched LAPACK call avoids a Python loop over the rows.  Each row is first normalised by
    the exact power-of-two scaling of :mod:`rootstab_lib.poly.counts` (leading coefficient in
    [1/2, 1), roots of modulus <= 4), and the roots are scaled back exactly; so the computed
    roots do not depend on the scale of the row.

    Parameters
    ----------
    C : array_like, shape (N, n+1)
        Highest power first, nonzero leading coefficients, finite.
    name : str
        Argument name used in error messages.

    Returns
    -------
    numpy.ndarray of complex, shape (N, n)

    Raises
    ------
    ValueError
        not 2-D, fewer than 2 columns, NaN/inf, a zero leading coefficient.
    TypeError
        non-numeric entries.

    Examples
    --------
    >>> np.sort_complex(batch_companion_roots([[2.0, 0.0, 2.0]])[0]).imag.tolist()
    [-1.0, 1.0]
    """
    from rootstab_lib.poly.counts import _prescale

    A = real_array(C, name, ndim=2)
    N, L = A.shape
    if L < 2:
        raise ValueError(f"{name}: need at least two columns (degree >= 1), got shape {A.shape}")
    if np.any(A[:, 0] == 0):
        raise ValueError(f"{name}: leading coefficients must be nonzero")
    B, k, ok = _prescale(A)
    B = np.where(ok[:, None], B, A)
    k = np.where(ok, k, 0)
    Z = _companion_eigvals(B)
    if np.any(k):
        kk = k[:, None]
        with np.errstate(over="ignore"):
            Z = np.ldexp(Z.real, kk) + 1j * np.ldexp(Z.imag, kk)
    return Z


def _companion_eigvals(B: np.ndarray) -> np.ndarray:
    """Eigenvalues of the companion matrices of the rows of ``B`` (one batched LAPACK call)."""
    N, L = B.shape
    n = L - 1
    comp = np.zeros((N, n, n))
    comp[:, 0, :] = -B[:, 1:] / B[:, :1]
    if n > 1:
        idx = np.arange(n - 1)
        comp[:, idx + 1, idx] = 1.0
    return np.linalg.eigvals(comp)


def mp_roots(coeffs: Any, *, dps: int = 30) -> list[Any]:
    """All roots of a polynomial in multiprecision (``mpmath.mpc``), at ``dps`` digits.

    ``mpmath.polyroots`` (Durand–Kerner) with extra precision; if it does not converge (it
    stalls at multiple roots) the eigenvalues of the companion matrix in the same precision
    (QR, backward stable).  Coefficients are taken exactly: floats as their binary values,
    Fractions/ints exactly, ``mpmath.mpf`` as is.

    Parameters
    ----------
    coeffs : sequence
        Highest power first, nonzero leading coefficient, degree >= 1.
    dps : int
        Decimal digits (>= 15).

    Returns
    -------
    list of mpmath.mpc

    Raises
    ------
    ValueError
        empty, NaN/inf, zero leading coefficient, degree 0, ``dps < 15``.
    TypeError
        non-numeric entries.

    Examples
    --------
    >>> [float(mpmath.re(r)) for r in mp_roots([1, 0, -2], dps=20)]
    [-1.4142135623730951, 1.4142135623730951]
    """
    dps = integer(dps, "dps", minimum=15)
    vals = coeffs.values if hasattr(coeffs, "values") and hasattr(coeffs, "kind") else coeffs
    if isinstance(vals, (str, bytes)) or not isinstance(vals, Iterable):
        raise TypeError(f"coeffs: must be a sequence of numbers (got {type(vals).__name__})")
    with mpmath.workdps(dps + 10):
        c = []
        for i, v in enumerate(list(vals)):
            if _is_bool(v) or isinstance(v, (str, bytes)):
                raise TypeError(f"coeffs[{i}]: not a number ({v!r})")
            if isinstance(v, sympy.Rational):
                c.append(mpmath.mpf(int(v.p)) / int(v.q))
            elif isinstance(v, (Fraction, numbers.Rational)) and not isinstance(v, int):
                c.append(mpmath.mpf(int(v.numerator)) / int(v.denominator))
            elif isinstance(v, (numbers.Real, mpmath.mpf)):
                c.append(mpmath.mpf(v))
            else:
                raise TypeError(f"coeffs[{i}]: not a real number ({type(v).__name__})")
        if not c:
            raise ValueError("coeffs: must not be empty")
        if any(not mpmath.isfinite(x) for x in c):
            raise ValueError("coeffs: coefficients must be finite (no NaN/inf)")
        if c[0] == 0:
            raise ValueError("coeffs: leading coefficient must be nonzero")
        if len(c) < 2:
            raise ValueError("coeffs: a constant has no roots (degree must be >= 1)")
        try:
            return list(mpmath.polyroots(c, maxsteps=100 + 30 * len(c), extraprec=2 * dps))
        except mpmath.libmp.NoConvergence:
            pass
        n = len(c) - 1
        A = mpmath.zeros(n)
        for j in range(n):
            A[0, j] = -c[j + 1] / c[0]
        for i in range(1, n):
            A[i, i - 1] = 1
        return list(mpmath.eig(A, left=False, right=False))


def _abscissa_exact(a: list[Fraction], dps: int) -> float:
    """max Re z of an exact rational polynomial: square-free factors (exact), mp roots, and
    the sign checked against the exact root counts (more digits until they agree)."""
    from rootstab_lib.poly.counts import _counts_fractions

    left, axis, right = _counts_fractions(a)
    poly = sympy.Poly([sympy.Rational(x.numerator, x.denominator) for x in a], P, domain="QQ")
    _, factors = poly.sqf_list()
    for attempt in range(3):
        best = None
        for fac, _m in factors:
            if fac.degree() < 1:
                continue
            m = max(mpmath.re(r) for r in mp_roots(list(fac.all_coeffs()), dps=dps))
            best = m if best is None else max(best, m)
        if right > 0 and best > 0:
            return float(best)
        if right == 0 and axis > 0:
            return 0.0
        if right == 0 and axis == 0 and best < 0:
            return float(best)
        if attempt == 2:
            # |alpha| is below the resolution 10^-dps |z| of the mp roots: keep the certified
            # sign with the smallest magnitude (error still below the resolution)
            return 5e-324 if right > 0 else -5e-324
        dps *= 2
    raise AssertionError("unreachable")  # pragma: no cover


def spectral_abscissa(coeffs: Any, *, mp_dps: int | None = None) -> float:
    r"""Spectral abscissa ``alpha(f) = max Re z`` over the roots of ``f``, with a certified sign.

    Float input: eigenvalues of the (exactly normalised) companion matrix in double precision;
    for a root of multiplicity ``m`` the error is about ``eps^(1/m) |z|`` (``eps = 2.2e-16``).
    If a root's inclusion disc (float rule of :mod:`rootstab_lib.poly.counts`) meets the
    imaginary axis, the value is recomputed from the exact binary values as for exact input,
    so its sign is that of the given binary polynomial (whether that sign is robust at the
    float precision is what :func:`rootstab_lib.poly.root_counts` reports).
    Exact input (and ``mp_dps``): the square-free factors are found exactly, their
    (simple) roots by :func:`mp_roots` with ``mp_dps`` digits (default 30), and the sign is
    checked against the exact root counts — more digits until they agree, so the sign is
    certified (0.0 exactly when the rightmost roots are on the axis).

    Parameters
    ----------
    coeffs : coefficient sequence
        Numeric coefficients, highest power first, degree >= 1.
    mp_dps : int, optional
        Decimal digits of the multiprecision route (>= 15); forces it for float input.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        invalid coefficients, degree 0, ``mp_dps < 15``, an abscissa outside the float range.
    TypeError
        symbolic coefficients.

    Examples
    --------
    >>> spectral_abscissa([1, 3, 2])           # roots -1, -2
    -1.0
    >>> spectral_abscissa([1, 3, 3, 1], mp_dps=30)   # triple root -1
    -1.0
    """
    c = as_coeffs(coeffs)
    _require_numeric(c, "spectral_abscissa")
    if c.degree < 1:
        raise ValueError(f"{c.name}: degree must be >= 1 for a spectral abscissa")
    if mp_dps is not None:
        if _is_bool(mp_dps) or not isinstance(mp_dps, numbers.Integral) or mp_dps < 15:
            raise ValueError(f"mp_dps: must be an integer >= 15 (got {mp_dps!r})")
    if c.kind == "float" and mp_dps is None:
        from rootstab_lib.poly.counts import _certified_roots, _prescale

        A = c.to_float()[None, :]
        B, k, ok = _prescale(A)
        if ok[0] and A[0, -1] != 0:
            Z, R = _certified_roots(B)
            if np.all(np.abs(Z.real) > R):
                with np.errstate(over="ignore"):
                    val = float(np.ldexp(np.max(Z.real), int(k[0])))
                if not np.isfinite(val):
                    raise ValueError(f"{c.name}: the spectral abscissa is out of the supported "
                                     "float range")
                return val
    val = _abscissa_exact(c.to_fractions(), int(mp_dps or 30))
    if not np.isfinite(val):
        raise ValueError(f"{c.name}: the spectral abscissa is out of the supported float range")
    return val


def spectral_abscissa_batch(C: Any, *, name: str = "C") -> np.ndarray:
    """Spectral abscissae of many polynomials of one degree (rows of ``C``), double precision.

    One batched companion-matrix eigenvalue call (:func:`batch_companion_roots`): fast, for
    grids and minimisers; the values have the double-precision accuracy of
    :func:`spectral_abscissa` (``eps^(1/m)`` at an m-fold root) but the sign is *not*
    certified (use :func:`spectral_abscissa` or :func:`rootstab_lib.poly.root_counts_batch`
    for a verdict).

    Parameters
    ----------
    C : array_like, shape (N, n+1)
        Highest power first, nonzero leading coefficients.
    name : str
        Argument name used in error messages.

    Returns
    -------
    numpy.ndarray of float, shape (N,)

    Raises
    ------
    ValueError, TypeError
        as :func:`batch_companion_roots`.

    Examples
    --------
    >>> spectral_abscissa_batch([[2.0, 6.0, 4.0], [1.0, -1.0, 0.0]]).round(12).tolist()
    [-1.0, 1.0]
    """
    return batch_companion_roots(C, name=name).real.max(axis=1)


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

    Parameters
    ----------
    roots : sequence or 1-D numpy array of numbers
        The roots, with multiplicity (ints, Fractions, floats, complex, exact sympy numbers).
    tol : float
        Relative tolerance in [0, 1) for pairing float complex roots with their conjugates.

    Returns
    -------
    list of sympy.Expr or numpy.ndarray
        ``[1, c1, ..., cn]``: exact for exact roots, a float array otherwise (``[1]`` for
        no roots).

    Raises
    ------
    ValueError
        NaN/inf, a complex root without a conjugate partner, ``tol`` outside [0, 1).
    TypeError
        None, str, bool or non-numeric roots.

    Examples
    --------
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


