"""Private helpers of :mod:`rootstab_lib.rootlocus`: coefficient parsing, even/odd parts,
exact/float conversions and the working precision of the exact path."""


from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from rootstab_lib.poly import (
    as_coeffs,
    batch_companion_roots,
    polymul,
    polysub,
)

_X = sp.Symbol("x")
_Y = sp.Symbol("y")
_P = sp.Symbol("p")
#: Working precision (decimal digits) for evaluating exact algebraic numbers.
_DPS = 60




# --------------------------------------------------------------------------------------------
# coefficient handling
# --------------------------------------------------------------------------------------------
def _scalar(v: Any, name: str) -> tuple[Any, bool]:
    """Normalise one coefficient; return (value, is_exact).

    Exact values are returned as ``sympy.Rational``; inexact ones as Python ``float``.
    """
    if isinstance(v, bool | np.bool_):
        raise TypeError(f"{name}: coefficients must be real numbers, got a bool")
    if isinstance(v, sp.Basic):
        if not v.is_number:
            raise TypeError(f"{name}: coefficients must be numbers, got the expression {v}")
        if v.is_Rational:
            return sp.Rational(v), True
        if v.is_Float:
            f = float(v)
        elif v.is_real:
            raise TypeError(
                f"{name}: exact irrational coefficient {v} is not supported; "
                "pass rationals (exact) or floats"
            )
        else:
            raise TypeError(f"{name}: coefficients must be real, got {v}")
    elif isinstance(v, numbers.Integral):
        return sp.Integer(int(v)), True
    elif isinstance(v, Fraction):
        return sp.Rational(v.numerator, v.denominator), True
    elif isinstance(v, numbers.Real):
        f = float(v)
    elif isinstance(v, numbers.Complex):
        raise TypeError(f"{name}: coefficients must be real, got the complex number {v!r}")
    else:
        raise TypeError(f"{name}: coefficients must be real numbers, got {type(v).__name__}")
    if not math.isfinite(f):
        raise ValueError(f"{name}: coefficients must be finite, got {v!r}")
    return f, False


def _coeff_list(c: Any, name: str) -> tuple[list[Any], bool]:
    """Validated coefficients (highest power first) and whether they are exact.

    Validation is :func:`rootstab_lib.poly.as_coeffs` (NaN/inf, empty, zero leading
    coefficient, wrong types); exact irrational or symbolic coefficients are refused here,
    because the critical points need numbers.
    """
    if isinstance(c, np.ndarray) and c.dtype == object:
        c = list(c)
    if isinstance(c, np.ndarray) and c.dtype.kind == "f" and c.ndim == 1 and c.size:
        # fast path (same rules as as_coeffs) for float arrays
        if not np.all(np.isfinite(c)):
            raise ValueError(f"{name}: coefficients must be finite")
        if c[0] == 0:
            raise ValueError(f"{name}: leading coefficient must be nonzero")
        return c.astype(float).tolist(), False
    co = as_coeffs(c, name=name)
    if co.kind == "symbolic":
        raise TypeError(
            f"{name}: symbolic or exact irrational coefficients are not supported; "
            "pass rationals (exact) or floats"
        )
    if all(v == 0 for v in co.values):  # pragma: no cover - as_coeffs rejects a zero lead
        raise ValueError(f"{name}: the polynomial is identically zero")
    if co.kind == "float":
        return [float(v) for v in co.values], False
    return list(co.values), True


def _even_odd(c: Sequence[Any]) -> tuple[list[Any], list[Any]]:
    r"""Ascending coefficients of U(x), V(x) with c(jω) = U(ω²) + jωV(ω²).

    For :math:`c(p) = \sum_k c_{N-k} p^k`, :math:`(j\omega)^{2i} = (-1)^i x^i` and
    :math:`(j\omega)^{2i+1} = j\omega (-1)^i x^i`, hence :math:`U_i = (-1)^i c_{N-2i}`,
    :math:`V_i = (-1)^i c_{N-2i-1}` — the sums of the paper's eq. (9).
    """
    N = len(c) - 1
    U = [(-1) ** i * c[N - 2 * i] for i in range(N // 2 + 1)]
    V = [(-1) ** i * c[N - 2 * i - 1] for i in range((N - 1) // 2 + 1)] if N >= 1 else []
    return U, V


def _mul_asc(u: Sequence[Any], v: Sequence[Any]) -> list[Any]:
    """Product of two ascending coefficient lists (via :func:`rootstab_lib.poly.polymul`)."""
    if not u or not v:
        return []
    return list(polymul(list(u)[::-1], list(v)[::-1]))[::-1]


def _t_ascending(a: Sequence[Any], b: Sequence[Any]) -> list[Any]:
    """Ascending coefficients of T = U_a V_b - U_b V_a, trailing zeros trimmed."""
    Ua, Va = _even_odd(a)
    Ub, Vb = _even_odd(b)
    x, y = _mul_asc(Ua, Vb), _mul_asc(Ub, Va)
    L = max(len(x), len(y))
    if L == 0:
        return []
    x, y = x + [0] * (L - len(x)), y + [0] * (L - len(y))
    t = list(polysub(x[::-1], y[::-1], trim=False))[::-1]
    while t and t[-1] == 0:
        t.pop()
    return t


def _to_fraction(v: Any) -> Fraction:
    if isinstance(v, float):
        return Fraction(v)
    return Fraction(int(v.p), int(v.q))


def _identify(candidates: list[tuple[Any, mpmath.mpf]], value: mpmath.mpf) -> Any:
    """The exact candidate (a root of ρ's minimal polynomial) equal to ``value``.

    ``value`` is accurate to ~60 digits and the candidates' 20-digit approximations come from
    exact isolating intervals; the nearest one is accepted if it is unambiguous (the runner-up
    is 1e6 times farther), otherwise the candidates are re-evaluated to 60 digits.
    """
    for digits in (20, _DPS):
        if digits == _DPS:
            candidates = [(c, mpmath.mpf(str(sp.N(c, _DPS)))) for c, _ in candidates]
        d = sorted((abs(v - value), i) for i, (_, v) in enumerate(candidates))
        if d[1][0] > 1e6 * d[0][0]:
            return candidates[d[0][1]][0]
    return candidates[d[0][1]][0]


def _mp(v: Any) -> mpmath.mpf:
    """An exact sympy Rational as an mpmath number at the working precision."""
    return mpmath.mpf(int(v.p)) / int(v.q)


def _mpf_to_fraction(v: mpmath.mpf) -> Fraction:
    sign, man, exp, _bc = v._mpf_
    return (-1) ** sign * Fraction(int(man)) * (Fraction(2) ** int(exp))


def _simplest_between(lo: Fraction, hi: Fraction) -> Fraction:
    """A rational with a small denominator in the open interval (lo, hi), lo < hi.

    Continued-fraction descent (Stern–Brocot): an integer if one lies inside, otherwise
    ``floor(lo) + 1/s`` with *s* the simplest rational of the reciprocal interval.  Used to pick
    short exact sample points.
    """
    fl = math.floor(lo)
    if fl + 1 < hi:
        return Fraction(fl + 1)
    lo_f, hi_f = lo - fl, hi - fl  # 0 <= lo_f < hi_f <= 1
    if lo_f == 0:
        return fl + Fraction(1, math.floor(1 / hi_f) + 1)
    return fl + 1 / _simplest_between(1 / hi_f, 1 / lo_f)


def _sort_nan_last(r: np.ndarray) -> np.ndarray:
    key = np.where(np.isnan(r), np.inf, r.real)
    return r[np.argsort(key, kind="stable")]


def _batch_roots(C: np.ndarray, n: int, lead_scale: np.ndarray) -> np.ndarray:
    """Roots of many degree-n polynomials (rows of C, highest first) via batched companions.

    A row whose leading coefficient is lost to cancellation (below 1e-13 of ``lead_scale``,
    the size of the terms it is the sum of) has dropped degree: the companion is built for
    the lower degree and the lost root(s), gone to infinity, are nan.
    """
    K = C.shape[0]
    out = np.full((K, n), np.nan + 1j * np.nan, dtype=complex)
    scale = np.max(np.abs(C), axis=1)
    lead_ok = np.abs(C[:, 0]) > 1e-13 * lead_scale
    if np.any(lead_ok):
        out[lead_ok] = batch_companion_roots(C[lead_ok])
    for i in np.nonzero(~lead_ok)[0]:
        c = np.trim_zeros(np.where(np.abs(C[i]) > 1e-13 * scale[i], C[i], 0.0), "f")
        r = np.roots(c) if c.size > 1 else np.array([])
        out[i, : r.size] = r
    return out
