"""rootstab_lib.abscissa: spectral abscissa, affine families, the direct minimiser (a check).

Tolerances: simple roots in double precision are accurate to ~1e-13 relative for the modest
coefficients used here (backward-stable QR, condition numbers ≤ 1e3); an m-fold root is
accurate only to ~eps^(1/m) (so multiple roots are tested in high precision or by their
coefficients).
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given
from hypothesis import strategies as st

from rootstab_lib import abscissa as A
from rootstab_lib.poly import is_hurwitz, spectral_abscissa_batch, taylor_shift

roots_st = st.lists(
    st.tuples(st.floats(-3, 3), st.floats(0, 3)), min_size=1, max_size=4)


def _poly_from_pairs(pairs: list[tuple[float, float]]) -> tuple[np.ndarray, float]:
    """Real polynomial with roots re ± i·im (im = 0: one real root) and its abscissa."""
    c = np.array([1.0])
    for re, im in pairs:
        if im == 0:
            c = np.polymul(c, [1.0, -re])
        else:
            c = np.polymul(c, [1.0, -2 * re, re * re + im * im])
    return c, max(re for re, _ in pairs)


def test_abscissa_simple_cases() -> None:
    assert A.abscissa([1, 3, 2]) == pytest.approx(-1.0, abs=1e-14)
    assert A.abscissa([1, 2, 5]) == pytest.approx(-1.0, abs=1e-14)
    assert A.abscissa([1, 0, 1]) == pytest.approx(0.0, abs=1e-14)
    assert A.abscissa([2, -2]) == pytest.approx(1.0)


def test_abscissa_high_precision_at_a_quadruple_pair() -> None:
    # (s + 2)(s^2 + 2s + 2)^4: integer coefficients, quadruple pair -1 ± i
    c = np.polymul([1, 2], np.polynomial.polynomial.polypow([2, 2, 1], 4)[::-1]).astype(int)
    x40 = A.abscissa([int(v) for v in c], dps=40)
    assert abs(x40 + 1) < mp.mpf(10) ** -9  # 40 digits / multiplicity 4
    x_double = A.abscissa(c.tolist())
    assert abs(x_double + 1) < 1e-3  # eps^(1/4) ~ 1e-4 in double precision
    assert isinstance(x40, mp.mpf)


def test_abscissa_fractions_are_exact_in_high_precision() -> None:
    x = A.abscissa([Fraction(1), Fraction(1, 3)], dps=30)
    with mp.workdps(30):
        assert abs(x + mp.mpf(1) / 3) < mp.mpf(10) ** -29


@given(roots_st)
def test_abscissa_matches_constructed_roots(pairs: list[tuple[float, float]]) -> None:
    """Well-separated roots (≥ 0.05 apart): the computed abscissa is within 1e-9 of the
    constructed one (condition numbers ≤ ~1e4 here, times eps ≈ 2e-16, with margin);
    clustered roots are covered by the multiple-root tests."""
    allr = [complex(re, s * im) for re, im in pairs for s in ((1,) if im == 0 else (1, -1))]
    assume(all(abs(u - v) >= 0.05 for i, u in enumerate(allr) for v in allr[i + 1:]))
    c, alpha = _poly_from_pairs(pairs)
    assert abs(A.abscissa(c) - alpha) < 1e-9
    assert abs(float(A.abscissa(c.tolist(), dps=40)) - alpha) < 1e-9


@given(st.lists(st.lists(st.floats(-5, 5), min_size=5, max_size=5), min_size=1, max_size=6))
def test_abscissa_batch_matches_numpy_roots(rows: list[list[float]]) -> None:
    C = np.array([[1.0, *r] for r in rows])
    want = np.array([np.roots(r).real.max() for r in C])
    got = spectral_abscissa_batch(C)
    assert np.allclose(got, want, atol=1e-6 * (1 + np.abs(C).max()))


@given(st.lists(st.integers(-6, 6), min_size=2, max_size=7).filter(lambda c: c[0] != 0),
       st.integers(-3, 3))
def test_taylor_shift_against_sympy(c: list[int], h: int) -> None:
    s = sp.Symbol("s")
    p = sum(ci * s ** (len(c) - 1 - i) for i, ci in enumerate(c))
    want = [float(v) for v in sp.Poly(sp.expand(p.subs(s, s + h)), s).all_coeffs()]
    got = taylor_shift(c, float(h))
    assert np.allclose(got, want, atol=1e-9)


def test_taylor_shift_turns_an_abscissa_bound_into_hurwitz() -> None:
    c = [1, 6, 11, 6]  # roots -1, -2, -3
    assert is_hurwitz(taylor_shift(c, -0.9).tolist())  # all roots < -0.9
    assert not is_hurwitz(taylor_shift(c, -1.1).tolist())


def test_affine_family_coeffs_and_abscissa() -> None:
    fam = A.AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]], names=("c1",))
    assert fam.n_params == 1 and fam.degree == 2 and fam.names == ("c1",)
    assert fam.coeffs([2.0]).tolist() == [1.0, 2.0, 1.0]
    ths = np.array([[0.5], [1.0], [4.0]])
    got = fam.abscissa(ths)
    assert got.shape == (3,)
    assert np.allclose(got, [-0.25, -0.5, -2 + math.sqrt(3)], atol=1e-12)


@given(st.integers(3, 9), st.integers(1, 2), st.integers(0, 10_000))
def test_from_constraints_parametrises_the_constraint_set(n: int, m: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    Am = rng.normal(size=(m, n))
    r = rng.normal(size=m)
    fam = A.AffinePolynomialFamily.from_constraints(n, Am, r)
    assert fam.n_params == n - m
    th = rng.normal(size=(5, n - m))
    c = fam.coeffs(th)
    assert np.allclose(c[:, 0], 1.0)
    assert np.allclose(c[:, 1:] @ Am.T, r, atol=1e-10)
    # the basis is orthonormal: the parametrisation is one-to-one
    assert np.allclose(fam.basis[1:].T @ fam.basis[1:], np.eye(n - m), atol=1e-12)


@given(st.integers(0, 10_000))
def test_abscissa_gradient_matches_finite_differences(seed: int) -> None:
    rng = np.random.default_rng(seed)
    fam = A.AffinePolynomialFamily(np.r_[1.0, rng.normal(size=5)],
                                   np.vstack([np.zeros((1, 3)), rng.normal(size=(5, 3))]))
    th = rng.normal(size=3)
    roots = np.roots(fam.coeffs(th))
    re = np.sort(roots.real)[::-1]
    # skip (rare) near-ties of the rightmost real parts, where α is not differentiable
    gap = re[0] - re[re < re[0] - 1e-12][0] if np.any(re < re[0] - 1e-12) else 0
    if gap < 1e-3 or np.min(np.abs(np.diff(np.sort_complex(roots)))) < 1e-3:
        return
    f, g = A.abscissa_and_gradient(fam, th)
    h = 1e-6
    fd = np.array([(fam.abscissa(th + h * e) - fam.abscissa(th - h * e)) / (2 * h)
                   for e in np.eye(3)])
    assert f == pytest.approx(fam.abscissa(th), abs=1e-12)
    assert np.allclose(g, fd, rtol=1e-4, atol=1e-5)


def test_abscissa_gradient_is_nan_at_a_double_root() -> None:
    fam = A.AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])
    f, g = A.abscissa_and_gradient(fam, [2.0])  # (s+1)^2
    assert f == pytest.approx(-1.0, abs=1e-7)
    assert np.all(np.isnan(g)) or np.all(np.abs(g) > 1e3)


@pytest.mark.parametrize("method", ["bfgs", "nelder-mead"])
def test_minimize_abscissa_finds_the_double_root(method: str) -> None:
    """min over θ of α(s² + θ s + 1) is −1, at θ = 2 (double root): the classic
    non-smooth minimiser (α = −θ/2 for θ < 2, −θ/2 + √(θ²/4 − 1) after)."""
    fam = A.AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])
    res = A.minimize_abscissa(fam, n_starts=4, seed=3, method=method)
    assert res.abscissa == pytest.approx(-1.0, abs=1e-4)
    assert res.theta[0] == pytest.approx(2.0, abs=1e-3)
    assert res.runs.shape == (4,) and res.evaluations > 0
    assert res.abscissa >= -1.0 - 1e-7  # never below the true minimum


def test_minimize_abscissa_is_reproducible_and_accepts_starts() -> None:
    fam = A.AffinePolynomialFamily([1, 0, 1], [[0], [1], [0]])
    r1 = A.minimize_abscissa(fam, n_starts=2, seed=7)
    r2 = A.minimize_abscissa(fam, n_starts=2, seed=7)
    assert r1.abscissa == r2.abscissa
    r3 = A.minimize_abscissa(fam, starts=[[0.5], [3.0]], polish=True)
    assert r3.runs.shape == (2,) and r3.abscissa == pytest.approx(-1.0, abs=1e-4)


def test_minimize_abscissa_never_beats_the_known_minimum_of_a_cubic_family() -> None:
    """s³ + θ1 s² + θ2 s + 1: the minimum of α is at a triple root (s + 1)³ (α = −1):
    α ≥ −(θ1/3) … by the AM-GM bound on the roots' product −1 = r1 r2 r3 one gets α ≥ −1."""
    fam = A.AffinePolynomialFamily([1, 0, 0, 1], [[0, 0], [1, 0], [0, 1], [0, 0]])
    res = A.minimize_abscissa(fam, n_starts=6, seed=0, spread=2.0)
    assert res.abscissa >= -1.0 - 1e-6
    assert res.abscissa < -0.95


# ------------------------------------------------------------------------------ bad input


@pytest.mark.parametrize("bad, exc, word", [
    ([], ValueError, "empty"),
    ([0, 1, 2], ValueError, "leading"),
    ([1, math.nan], ValueError, "finite"),
    ([1, math.inf], ValueError, "finite"),
    ("12", TypeError, "coeffs"),
    ([3.0], ValueError, "degree"),
    ([[1, 2], [3, 4]], ValueError, "one-dimensional"),
    ([1, "a"], TypeError, "coeffs"),
])
def test_abscissa_rejects_bad_input(bad: object, exc: type, word: str) -> None:
    with pytest.raises(exc, match=word):
        A.abscissa(bad)  # type: ignore[arg-type]


@pytest.mark.parametrize("bad, word", [([], "empty"), ([0, 1], "leading"),
                                       ([1, math.nan], "finite"), ([2], "degree")])
def test_abscissa_high_precision_rejects_bad_input(bad: list, word: str) -> None:
    with pytest.raises(ValueError, match=word):
        A.abscissa(bad, dps=30)
    with pytest.raises(ValueError, match="dps"):
        A.abscissa([1, 2], dps=5)


def test_batch_shift_family_minimiser_reject_bad_input() -> None:
    with pytest.raises(ValueError, match="coeff_rows"):
        spectral_abscissa_batch([1, 2, 3], name="coeff_rows")
    with pytest.raises(ValueError, match="coeff_rows"):
        spectral_abscissa_batch([[0, 1, 2]], name="coeff_rows")
    with pytest.raises(ValueError, match="coeff_rows"):
        spectral_abscissa_batch([[1, math.nan]], name="coeff_rows")
    with pytest.raises(ValueError, match="h"):
        taylor_shift([1, 2], math.inf)
    with pytest.raises(ValueError, match="basis"):
        A.AffinePolynomialFamily([1, 0], [[1.0], [0.0]])
    with pytest.raises(ValueError, match="basis"):
        A.AffinePolynomialFamily([1, 0], [[0.0, 1.0]])
    with pytest.raises(ValueError, match="names"):
        A.AffinePolynomialFamily([1, 0], [[0.0], [1.0]], names=("a", "b"))
    fam = A.AffinePolynomialFamily([1, 0], [[0.0], [1.0]])
    with pytest.raises(ValueError, match="theta"):
        fam.coeffs([1.0, 2.0])
    with pytest.raises(ValueError, match="theta"):
        fam.coeffs([math.nan])
    with pytest.raises(ValueError, match="degree"):
        A.AffinePolynomialFamily.from_constraints(0, [[1.0]], [1.0])
    with pytest.raises(ValueError, match="A"):
        A.AffinePolynomialFamily.from_constraints(2, [[1.0]], [1.0])
    with pytest.raises(ValueError, match="inconsistent"):
        A.AffinePolynomialFamily.from_constraints(2, [[1.0, 0.0], [1.0, 0.0]], [1.0, 2.0])
    with pytest.raises(TypeError, match="family"):
        A.minimize_abscissa("not a family")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="method"):
        A.minimize_abscissa(fam, method="newton")
    with pytest.raises(ValueError, match="n_starts"):
        A.minimize_abscissa(fam, n_starts=0)
    with pytest.raises(ValueError, match="scale"):
        A.minimize_abscissa(fam, scale=-1.0)
    with pytest.raises(ValueError, match="spread"):
        A.minimize_abscissa(fam, spread=math.nan)
    with pytest.raises(ValueError, match="starts"):
        A.minimize_abscissa(fam, starts=[[1.0, 2.0]])


def test_minimize_abscissa_rejects_bad_refine() -> None:
    fam = A.AffinePolynomialFamily([1, 0], [[0.0], [1.0]])
    with pytest.raises(ValueError, match="refine"):
        A.minimize_abscissa(fam, refine=-1)
    with pytest.raises(ValueError, match="refine_spread"):
        A.minimize_abscissa(fam, refine=1, refine_spread=0.0)


# ------------------------------------------------------------- the root-parameterised search
def test_root_search_reaches_a_fourfold_root_exactly() -> None:
    """Monic quartics with c3 = 4 and c2 = 6: the mean of the real parts is -c3/4 = -1, so
    α ≥ -1 (a proof), with equality only for (s + 1)^4 — a 4-fold root, the hardest case for
    a coefficient search.  The root search reaches it, from clustered starts, to 1e-9 and
    never goes below the bound."""
    res = A.minimize_abscissa_by_roots(4, [[1.0, 0, 0, 0], [0, 1.0, 0, 0]], [4.0, 6.0],
                                       n_starts=2, seed=0)
    assert -1.0 - 1e-12 <= res.abscissa <= -1.0 + 1e-9
    assert np.allclose(res.coeffs, [1, 4, 6, 4, 1], atol=1e-6)


@given(st.integers(3, 7), st.floats(-5.0, 5.0), st.floats(-5.0, 5.0), st.integers(0, 50))
def test_root_search_candidates_are_members_with_exact_abscissa(n: int, c1: float, c2: float,
                                                                 seed: int) -> None:
    """Every result is a member of the family (the constraints hold), its roots are the roots
    of its coefficients, and it never beats the proven bound α ≥ -c_{n-1}/n (the mean of the
    real parts)."""
    Am = np.zeros((2, n))
    Am[0, 0], Am[1, 1] = 1.0, 1.0                   # c_{n-1} = c1, c_{n-2} = c2
    res = A.minimize_abscissa_by_roots(n, Am, [c1, c2], n_starts=1, seed=seed, draws=32,
                                       maxiter=50)
    assert np.allclose(Am @ res.coeffs[1:], [c1, c2], rtol=1e-9, atol=1e-9)
    assert np.allclose(np.poly(res.roots).real, res.coeffs, rtol=1e-8, atol=1e-8)
    assert res.abscissa == pytest.approx(res.roots.real.max(), abs=1e-15)
    assert res.abscissa >= -c1 / n - 1e-9 * (1 + abs(c1))
    assert set(res.by_structure) == set(range((n - 2) // 2 + 1))


def test_root_search_one_constraint_and_structures() -> None:
    # c2 = 3 for cubics: α ≥ -1, reached (e.g. by -1 and -1 ± iy); one structure only
    res = A.minimize_abscissa_by_roots(3, [[1.0, 0.0, 0.0]], [3.0], n_starts=2, seed=0,
                                       structures=[1])
    assert res.abscissa == pytest.approx(-1.0, abs=1e-9)
    assert res.structure == 1 and list(res.by_structure) == [1]
    assert res.runs.shape == res.run_structures.shape == (2,)
