"""Property tests of the float rule (rootstab_lib.poly.counts): verdicts are scale invariant and
never confidently wrong on ill-conditioned polynomials.

Polynomials are built from *exact rational roots* (so the truth is known): real roots spanning
ten decades (1e-5 .. 1e5), clusters of multiplicity up to 8, complex pairs 1e-6 .. 1e-9
(relative) from the imaginary axis, degree up to 30.  Their exact coefficients are scaled
exactly (by 10^k, and s -> 10^j s applied to the roots) and rounded to float once, which moves
each coefficient by at most 2^-53 relative — inside the float rule's precision FLOAT_RTOL
(2^-50) — so every *certified* float verdict must equal the exact one, whatever the scale; an
uncertified one may only move roots into ``axis``.  A second test compares with 60-digit
mpmath roots of the float coefficients themselves (small degree: mpmath is slow at clusters).
"""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as st

from rootstab_lib.poly import (
    count_rhp_roots,
    count_rhp_roots_batch,
    is_hurwitz,
    is_hurwitz_batch,
    mp_roots,
    root_counts,
    root_counts_batch,
    spectral_abscissa,
)

TEN = Fraction(10)

# (kind, decade, multiplicity, sign, axis distance exponent)
factor = st.tuples(
    st.sampled_from(["real", "pair", "near_axis_pair"]),
    st.integers(-5, 5),
    st.sampled_from([1, 1, 1, 2, 3, 8]),
    st.sampled_from([1, -1]),
    st.integers(6, 9),
)


def _build(factors, root_scale_exp=0):
    """Exact coefficients (Fractions, highest first) and the exact (left, axis, right)."""
    c = [Fraction(1)]
    left = right = 0
    alpha = TEN ** root_scale_exp
    for kind, d, m, sgn, e in factors:
        mag = TEN ** d * alpha
        if kind == "real":
            f = [Fraction(1), -sgn * mag]
            deg = 1
        else:
            re = sgn * mag * (TEN ** -e if kind == "near_axis_pair" else Fraction(1, 3))
            f = [Fraction(1), -2 * re, re * re + mag * mag]
            deg = 2
        for _ in range(m):
            c = _mul(c, f)
        if sgn > 0:
            right += deg * m
        else:
            left += deg * m
    return c, (left, 0, right)


def _mul(a, b):
    out = [Fraction(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def _consistent(rc, truth):
    left, _, right = truth
    if rc.certified:
        return (rc.left, rc.axis, rc.right) == truth
    return rc.left <= left and rc.right <= right and rc.axis > 0


@given(st.lists(factor, min_size=1, max_size=6), st.integers(-6, 6), st.integers(-6, 6))
def test_property_float_verdicts_are_scale_invariant_and_never_wrong(factors, j, k):
    c, truth = _build(factors)
    assume(len(c) - 1 <= 30)
    cs, truth_s = _build(factors, root_scale_exp=j)      # s -> 10^j s (roots scaled exactly)
    assert truth_s == truth
    verdicts = []
    for exact in (c, cs, [x * TEN ** k for x in cs]):
        with np.errstate(over="ignore"):
            f = [float(x) for x in exact]
        assume(all(np.isfinite(f)) and all(x != 0 for x, y in zip(f, exact, strict=True) if y != 0))
        rc = root_counts(f)
        assert _consistent(rc, truth), (rc, truth)
        assert is_hurwitz(f) <= (truth[2] == 0)  # never a confident "Hurwitz" that is wrong
        verdicts.append(rc)
        # the batch kernels follow the same rule
        rb = root_counts_batch([f])
        assert _consistent(type(rc)(int(rb.left[0]), int(rb.axis[0]), int(rb.right[0]), 0.0,
                                    bool(rb.certified[0])), truth)
        assert bool(is_hurwitz_batch([f])[0]) <= (truth[2] == 0)
        if rc.certified:
            assert count_rhp_roots_batch([f])[0] == truth[2] == count_rhp_roots(f)
    certified = [v for v in verdicts if v.certified]
    assert all(v == certified[0] for v in certified)
    # exact input: exact verdicts, identical at every scale
    assert root_counts(c) == root_counts(cs) == root_counts([x * TEN ** k for x in c])
    assert (root_counts(c).left, root_counts(c).axis, root_counts(c).right) == truth


@given(st.lists(factor.filter(lambda t: t[2] <= 3), min_size=1, max_size=3),
       st.integers(-6, 6))
def test_property_float_verdicts_agree_with_60_digit_mpmath_roots(factors, j):
    c, truth = _build(factors, root_scale_exp=j)
    assume(len(c) - 1 <= 8)
    f = [float(x) for x in c]
    rc = root_counts(f)
    with mpmath.workdps(60):
        zs = mp_roots(f, dps=60)
        # roots decided by mpmath: farther from the axis than its accuracy (60/3 digits,
        # relative to the root's modulus)
        thr = mpmath.mpf(10) ** -15
        mp_right = sum(1 for z in zs if mpmath.re(z) > thr * abs(z))
        mp_left = sum(1 for z in zs if mpmath.re(z) < -thr * abs(z))
    assert rc.right <= mp_right + (len(zs) - mp_left - mp_right)
    assert rc.left <= mp_left + (len(zs) - mp_left - mp_right)
    if rc.certified:
        assert (rc.left, rc.right) == (mp_left, mp_right)
    # the sign of the spectral abscissa follows the counts
    a = spectral_abscissa(f)
    if rc.certified:
        assert (a > 0) == (rc.right > 0) and (a < 0) == (rc.right == 0)


@given(st.lists(st.tuples(st.integers(-5, 5), st.integers(1, 8)), min_size=1, max_size=4),
       st.integers(-6, 6))
def test_property_exact_spectral_abscissa_sign_is_certified(roots, j):
    """Exact input with multiple roots: sign of alpha equals the exact count's verdict."""
    fs = [(Fraction(r, 10 ** 6) * TEN ** j, m) for r, m in roots]
    c = [Fraction(1)]
    for r, m in fs:
        for _ in range(m):
            c = _mul(c, [Fraction(1), -2 * r, r * r + TEN ** (2 * j)])  # pair r +- i 10^j
    assume(len(c) - 1 <= 30)
    a = spectral_abscissa(c)
    top = max(r for r, _ in fs)
    assert (a > 0) == (top > 0) and (a == 0) == (top == 0)
