"""Tests of rootstab_lib.rootlocus (Bendrikov & Fonseca Araujo 1971, eqs. (1)-(11)).

Every value is checked against an independent route: exact rational/sympy computation,
50-digit mpmath on the *product* form of the polynomials, brute-force eigenvalue scans with
numpy, and python-control's ``stability_margins``.  The paper's printed numbers are not used
here (they are records in ``rootstab_lib.papers.bendrikov1971``; see
``tests/test_bendrikov1971_examples.py``).
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import control
import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, event, given
from hypothesis import strategies as st

from rootstab_lib.poly import is_hurwitz
from rootstab_lib.rootlocus import (
    Asymptotes,
    CriticalPoint,
    RootLocus,
    StabilityInterval,
    critical_frequency_coefficients,
    critical_frequency_degree,
    critical_parameter_ratios,
)

# --------------------------------------------------------------------------------------------
# helpers (independent of the module under test)
# --------------------------------------------------------------------------------------------


def expand_roots(roots: list[int]) -> list[int]:
    """Coefficients (highest first) of prod (p - r), by repeated multiplication."""
    c = [1]
    for r in roots:
        c = [x - r * y for x, y in zip(c + [0], [0] + c, strict=True)]
    return c


PHI_12 = expand_roots([-k for k in range(12)])  # p (p+1) ... (p+11), eq. (15)


def mp_reference_12_0(dps: int = 50) -> list[tuple[mpmath.mpf, mpmath.mpf]]:
    """(ω_k, ρ_k) of [12; 0] from the product form, 50 digits.

    F(jω) = Φ(jω) + ρ = 0 with Φ(jω) = ∏ (jω + k): ω_k are the zeros of Im Φ(jω) (ω > 0),
    bracketed by a sign scan and refined by the Illinois method; ρ_k = −Re Φ(jω_k).
    """
    with mpmath.workdps(dps):

        def phi(w: mpmath.mpf) -> mpmath.mpc:
            return mpmath.fprod(mpmath.mpc(k, w) for k in range(12))

        grid = [mpmath.mpf(i) / 200 for i in range(1, 200 * 25)]
        vals = [phi(w).imag for w in grid]
        out = []
        for w0, w1, v0, v1 in zip(grid, grid[1:], vals, vals[1:], strict=False):
            if v0 == 0 or v0 * v1 < 0:
                w = mpmath.findroot(lambda w: phi(w).imag, (w0, w1), solver="illinois")
                out.append((w, -phi(w).real))
        return out


def F_abs_and_scale(phi, psi, omega: float, rho: float) -> tuple[float, float]:
    """|F(jω)| and the size of its terms, in 30-digit arithmetic."""
    with mpmath.workdps(30):
        jw = mpmath.mpc(0, omega)
        r = mpmath.mpf(rho)
        n, m = len(phi) - 1, len(psi) - 1
        val = sum(mpmath.mpf(float(a)) * jw ** (n - i) for i, a in enumerate(phi))
        val += r * sum(mpmath.mpf(float(b)) * jw ** (m - i) for i, b in enumerate(psi))
        scale = sum(abs(float(a)) * omega ** (n - i) for i, a in enumerate(phi))
        scale += abs(rho) * sum(abs(float(b)) * omega ** (m - i) for i, b in enumerate(psi))
        return float(abs(val)), float(scale)


def family_coeffs_fraction(phi, psi, rho: Fraction) -> list[Fraction]:
    n, m = len(phi) - 1, len(psi) - 1
    b = [0] * (n - m) + list(psi)
    return [Fraction(x) + rho * Fraction(y) for x, y in zip(phi, b, strict=True)]


def in_any(intervals: list[StabilityInterval], rho: float) -> bool:
    return any(iv.lower_float < rho < iv.upper_float for iv in intervals)


def split_values(rl: RootLocus, exact: bool) -> list[float]:
    vals = [pt.rho for pt in rl.critical_points(exact=exact)]
    inf = rl.infinity_crossing()
    if inf is not None:
        vals.append(inf.rho)
    return sorted(vals)


def check_intervals_by_exact_routh(phi, psi, intervals, rel_outside: float) -> None:
    """Rational points inside each interval are Hurwitz; points just outside (and in no other
    interval) are not — decided by the exact Routh test of rootstab_lib.poly."""
    for iv in intervals:
        lo, hi = iv.lower_float, iv.upper_float
        assert lo < hi
        if math.isinf(lo) and math.isinf(hi):
            inside = [-1e3, -1.0, 0.0, 1.0, 1e3]
        elif math.isinf(lo):
            inside = [hi - max(1.0, abs(hi)) * t for t in (1e-3, 1.0, 1e3)]
        elif math.isinf(hi):
            inside = [lo + max(1.0, abs(lo)) * t for t in (1e-3, 1.0, 1e3)]
        else:
            inside = [lo + (hi - lo) * t for t in (1e-3, 0.5, 1 - 1e-3)]
        for r in inside:
            assert is_hurwitz(family_coeffs_fraction(phi, psi, Fraction(r))), (iv, r)
        for end, side in ((lo, -1), (hi, 1)):
            if math.isinf(end):
                continue
            r = end + side * rel_outside * max(1.0, abs(end))
            if not in_any(intervals, r):
                assert not is_hurwitz(family_coeffs_fraction(phi, psi, Fraction(r))), (iv, r)


def check_intervals_by_eigen_scan(phi, psi, intervals, splits: list[float]) -> None:
    """Dense brute-force scan: numpy eigenvalues of F on a grid of ρ over the whole line."""
    big = 2.0 * max([1.0] + [abs(s) for s in splits])
    grid = np.concatenate(
        [
            np.linspace(-big, big, 201),
            np.geomspace(1e-3, big, 60),
            -np.geomspace(1e-3, big, 60),
            [s + d * max(1.0, abs(s)) for s in splits for d in (-1e-3, 1e-3)],
            [-10 * big, 10 * big],
        ]
    )
    n, m = len(phi) - 1, len(psi) - 1
    a = np.array([float(v) for v in phi])
    b = np.concatenate([np.zeros(n - m), [float(v) for v in psi]])
    for r in grid:
        if any(abs(r - s) <= 1e-6 * max(1.0, abs(s)) for s in splits):
            continue
        c = a + r * b
        if c[0] == 0:
            continue
        z = np.roots(c)
        scale = 1.0 + np.max(np.abs(z))
        top = np.max(z.real)
        if abs(top) <= 1e-6 * scale:
            continue  # marginal for eigenvalues: not decidable this way
        assert (top < 0) == in_any(intervals, r), (r, top, intervals)


# --------------------------------------------------------------------------------------------
# the paper's examples
# --------------------------------------------------------------------------------------------


def test_bendrikov_3_1_case_a_critical_point() -> None:
    """Case а): p^3 + 6p^2 + 11p + 6 + ρp. Centre −3; ω_k = 1, ρ_k = −10 (positive feedback);
    stable for every ρ > 0.  By hand: T(x) = U_a V_b − U_b V_a = (6 − 6x)·1 − 0 ⇒ x = 1;
    ρ = −V_a/V_b at x = 1: V_a = 11 − x = 10, V_b = 1 ⇒ ρ = −10."""
    rl = RootLocus([1, 6, 11, 6], [1, 0])
    assert rl.degrees == (3, 1)
    assert rl.critical_frequency_polynomial() == [-6, 6]
    pts = rl.critical_points()
    assert [(pt.omega_exact, pt.rho_exact) for pt in pts] == [(1, -10)]
    assert rl.stability_intervals() == [StabilityInterval(sp.Integer(-10), sp.oo)]
    asy = rl.asymptotes()
    assert asy.centre_exact == -3 and asy.centre == -3.0
    assert asy.degrees(1) == pytest.approx((90.0, 270.0))
    # at ρ = −10 the roots are ±j and −6: F = p^3 + 6p^2 + p + 6 = (p + 6)(p^2 + 1)
    assert rl.coefficients(-10) == [1, 6, 1, 6]
    assert rl.rhp_count(-10) == 0 and not rl.is_stable(-10)
    assert rl.rhp_count(-11) == 2 and rl.is_stable(-9)


@pytest.mark.parametrize(
    ("psi", "centre"),
    [([1, 1], -2), ([1, 2], -1), ([1, 3], 0)],
    ids=["case_b", "case_v", "case_g"],
)
def test_bendrikov_3_1_cases_b_v_g(psi, centre) -> None:
    """Cases б), в), г): the vertical asymptote at δ = −2, −1, 0; stable for all ρ > 0 and
    (aperiodically, Φ(0) = 0) unstable for ρ < 0."""
    phi = {-2: [1, 5, 6, 0], -1: [1, 4, 3, 0], 0: [1, 3, 2, 0]}[centre]
    rl = RootLocus(phi, psi)
    assert rl.asymptotes().centre_exact == centre
    assert rl.stability_intervals() == [StabilityInterval(sp.Integer(0), sp.oo)]


def test_bendrikov_3_1_case_d_critical_point() -> None:
    """Case д): p^3 + 3p^2 + 2p + ρ(p + 5): a* = +1, ω_k = √5, ρ_k = 3; stable for 0 < ρ < 3.
    By hand: T = (−3x)(1) − 5(2 − x) = 2x − 10; ρ = −U_a/U_b = 3x/5 = 3."""
    rl = RootLocus([1, 3, 2, 0], [1, 5])
    assert rl.asymptotes().centre_exact == 1
    pts = rl.critical_points()
    assert [(pt.omega_exact, pt.rho_exact) for pt in pts] == [(0, 0), (sp.sqrt(5), 3)]
    assert pts[1].omega == pytest.approx(math.sqrt(5), rel=1e-15)
    assert rl.stability_intervals() == [StabilityInterval(sp.Integer(0), sp.Integer(3))]
    # at ρ = 3: F = p^3 + 3p^2 + 5p + 15 = (p + 3)(p^2 + 5): two roots on the axis, none right
    assert rl.rhp_count(3) == 0 and rl.rhp_count(4) == 2 and rl.rhp_count(-1) == 1


def test_bendrikov_12_0_critical_frequencies() -> None:
    """[12; 0], Φ = p(p+1)…(p+11), Ψ = 1 (eq. (15)): the five critical frequencies and
    parameters against a 50-digit mpmath reference computed on the product form."""
    ref = mp_reference_12_0()
    assert len(ref) == 5 == critical_frequency_degree(12, 0)
    for exact in (True, False):
        rl = RootLocus(PHI_12, [1])
        pts = rl.critical_points(exact=exact)
        assert pts[0].omega == 0 and pts[0].rho == 0  # ρ = −a_n/b_m = 0, eq. (7)
        assert len(pts) == 6
        for pt, (w, r) in zip(pts[1:], ref, strict=True):
            # float views: 1e-12 relative (exact path: correctly rounded; float path: one
            # Newton step after numpy.roots, measured ~1e-15)
            assert abs(pt.omega - float(w)) <= 1e-12 * float(w)
            assert abs(pt.rho - float(r)) <= 1e-12 * abs(float(r))
            if exact:  # exact algebraic numbers: agree with the reference to ~45 digits
                with mpmath.workdps(50):
                    assert abs(mpmath.mpf(str(sp.N(pt.omega_exact, 50))) - w) < 1e-44 * w
                    assert abs(mpmath.mpf(str(sp.N(pt.rho_exact, 50))) - r) < 1e-44 * abs(r)
    # alternating signs: crossings for negative and positive feedback alternate
    assert [pt.rho > 0 for pt in pts[1:]] == [True, False, True, False, True]


def test_bendrikov_12_0_eq16_and_stability() -> None:
    """eq. (16): the monic T(x) of [12; 0] has the coefficients e_{2i+1}/e_1 of the
    elementary symmetric functions e_k of 0..11 (a_k = e_k; T = −V_a); its
    constant term is 11!/66.  Stable exactly for 0 < ρ < ρ_k1."""
    rl = RootLocus(PHI_12, [1])
    e = [sum(math.prod(c) for c in itertools.combinations(range(12), k)) for k in range(13)]
    # T = −V_a = Σ (−1)^{i+1} e_{11−2i} x^i; monic: divide by e_1; highest power first
    expected = [Fraction((-1) ** (i + 1) * e[11 - 2 * i], e[1]) for i in range(5, -1, -1)]
    assert rl.critical_frequency_polynomial(monic=True) == expected
    assert expected[-1] == Fraction(-math.factorial(11), 66)
    iv = rl.stability_intervals()
    ref = mp_reference_12_0()
    assert len(iv) == 1 and iv[0].lower == 0
    assert iv[0].upper == rl.critical_points()[1].rho_exact
    assert abs(iv[0].upper_float - float(ref[0][1])) <= 1e-12 * float(ref[0][1])
    fl = rl.stability_intervals(exact=False)
    assert len(fl) == 1 and fl[0].lower_float == 0
    assert abs(fl[0].upper_float - float(ref[0][1])) <= 1e-12 * float(ref[0][1])


def test_bendrikov_12_0_asymptotes() -> None:
    """eqs. (3), (4): a* = −66/12 = −5.5; angles (2k+1)·15° for ρ > 0 and 2k·15° for ρ < 0."""
    asy = RootLocus(PHI_12, [1]).asymptotes()
    assert asy.centre_exact == sp.Rational(-11, 2) and asy.centre == -5.5
    assert asy.degrees(1) == pytest.approx([15.0 + 30 * k for k in range(12)])
    assert asy.degrees(-1) == pytest.approx([30.0 * k for k in range(12)])


def test_bendrikov_4_1_conditionally_stable() -> None:
    """[4; 1]: p(p − 1)(p + 10)^2 + ρ(p + 1): T = x^2 − 61x + 100 (by hand: U_a = 80x,
    V_a = −100 − 19x, U_b = 1, V_b = 1); ρ = −V_a/V_b = 100 + 19x; stable between the two
    crossings (conditionally stable)."""
    rl = RootLocus(expand_roots([0, 1, -10, -10]), [1, 1])
    assert rl.critical_frequency_polynomial(monic=True) == [1, -61, 100]
    pts = rl.critical_points()
    xs = sorted(sp.Poly(sp.Symbol("x") ** 2 - 61 * sp.Symbol("x") + 100).real_roots())
    assert [pt.omega_exact**2 for pt in pts[1:]] == xs
    assert [sp.simplify(pt.rho_exact - (100 + 19 * x)) for pt, x in zip(pts[1:], xs, strict=True)] \
        == [0, 0]
    iv = rl.stability_intervals()
    assert len(iv) == 1
    assert (iv[0].lower, iv[0].upper) == (pts[1].rho_exact, pts[2].rho_exact)


# --------------------------------------------------------------------------------------------
# symbolic formulas: eqs. (5), (8), (9), (11)
# --------------------------------------------------------------------------------------------


def test_critical_frequency_coefficients_closed_form() -> None:
    """The expansion of U_aV_b − U_bV_a equals the corrected closed form
    c_i = (−1)^i Σ_{j=0}^{2i+1} (−1)^j a_{n−j} b_{m−2i−1+j}, for every class n ≤ 8."""
    for n in range(1, 9):
        a = sp.symbols(f"a0:{n + 1}")
        for m in range(0, n + 1):
            b = sp.symbols(f"b0:{m + 1}")

            def A(k: int, a=a, n=n):
                return a[k] if 0 <= k <= n else 0

            def B(k: int, b=b, m=m):
                return b[k] if 0 <= k <= m else 0

            c = critical_frequency_coefficients(n, m)
            assert len(c) == critical_frequency_degree(n, m) + 1
            for i, ci in enumerate(c):
                closed = (-1) ** i * sum((-1) ** j * A(n - j) * B(m - 2 * i - 1 + j)
                                         for j in range(2 * i + 2))
                assert sp.expand(ci - closed) == 0, (n, m, i)


def test_critical_frequency_coefficients_by_elimination() -> None:
    """Independent route: T(ω^2) ∝ Im[Φ(jω) conj Ψ(jω)]/ω from sympy's complex expansion."""
    w = sp.Symbol("omega", positive=True)
    for n, m in [(3, 1), (4, 4), (5, 2), (6, 3), (7, 0)]:
        a, b = sp.symbols(f"a0:{n + 1}", real=True), sp.symbols(f"b0:{m + 1}", real=True)
        Phi = sum(a[i] * (sp.I * w) ** (n - i) for i in range(n + 1))
        Psi = sum(b[i] * (sp.I * w) ** (m - i) for i in range(m + 1))
        im = sp.expand(sp.im(sp.expand(Phi * sp.conjugate(Psi))) / w)
        c = critical_frequency_coefficients(n, m)
        to_real = {sp.Symbol(s.name): s for s in a + b}  # the library's symbols are plain
        T = sum(ci.subs(to_real) * w ** (2 * i) for i, ci in enumerate(c))
        assert sp.expand(T + im) == 0  # T = −Im(Φ Ψ̄)/ω


def test_critical_frequency_degree_eq11() -> None:
    """f of eq. (11) equals the degree of the symbolic T for every class n ≤ 10; for n + m
    even the leading coefficient is ±(a_0 b_1 − a_1 b_0) and can vanish (m = n with equal
    sums of poles and zeros), for n + m odd it is ±a_0 b_0 and cannot.  Also Table 1's
    relation f = h + g with h = f[n−m; 0] and g = m (m < n) or g = m − 1 (m = n)."""
    for n in range(1, 11):
        for m in range(0, n + 1):
            f = critical_frequency_degree(n, m)
            assert f == ((n + m - 2) // 2 if (n + m) % 2 == 0 else (n + m - 1) // 2)
            c = critical_frequency_coefficients(n, m)
            lead = c[f]
            a0, a1 = sp.Symbol("a0"), sp.Symbol("a1")
            b0 = sp.Symbol("b0")
            b1 = sp.Symbol("b1") if m >= 1 else 0
            if (n + m) % 2:
                assert sp.expand(lead**2 - (a0 * b0) ** 2) == 0
            else:
                assert sp.expand(lead**2 - (a0 * b1 - a1 * b0) ** 2) == 0
            h = 0 if n == m else critical_frequency_degree(n - m, 0)
            g = m if m < n else m - 1
            assert f == h + g
    # the m = n cancellation, numerically: Φ = p^2 + 3p + 2, Ψ = p^2 + 3p + 1 (equal a1/a0)
    assert len(RootLocus([1, 3, 2], [1, 3, 1]).critical_frequency_polynomial()) == 1


def test_critical_parameter_ratios_agree_at_a_critical_point() -> None:
    """eq. (9): both expressions of −ρ_k coincide at the critical frequency (case д))."""
    r1, r2 = critical_parameter_ratios(3, 1)
    vals = dict(zip(sp.symbols("a0:4"), [1, 3, 2, 0], strict=True))
    vals |= dict(zip(sp.symbols("b0:2"), [1, 5], strict=True))
    x = sp.Symbol("x")
    assert r1.subs(vals).subs(x, 5) == r2.subs(vals).subs(x, 5) == -3
    assert critical_parameter_ratios(4, 0)[1] is sp.zoo


# --------------------------------------------------------------------------------------------
# properties on random families (hypothesis)
# --------------------------------------------------------------------------------------------

coef_int = st.integers(-9, 9)
coef_int_nz = st.sampled_from([k for k in range(-9, 10) if k])


@st.composite
def int_family(draw, max_n: int = 8):
    n = draw(st.integers(1, max_n))
    m = draw(st.integers(0, n))
    phi = [draw(coef_int_nz)] + draw(st.lists(coef_int, min_size=n, max_size=n))
    psi = [draw(coef_int_nz)] + draw(st.lists(coef_int, min_size=m, max_size=m))
    return phi, psi


coef_float = st.floats(-10, 10, allow_nan=False, allow_infinity=False).map(lambda v: round(v, 3))


@st.composite
def float_family(draw, max_n: int = 8):
    n = draw(st.integers(1, max_n))
    m = draw(st.integers(0, n))
    mag = st.floats(0.1, 10).map(lambda v: round(v, 3))
    nz = st.builds(lambda s, v: s * v, st.sampled_from([-1.0, 1.0]), mag)
    phi = [draw(nz)] + draw(st.lists(coef_float, min_size=n, max_size=n))
    psi = [draw(nz)] + draw(st.lists(coef_float, min_size=m, max_size=m))
    return phi, psi


def _critical_or_skip(rl: RootLocus, exact: bool | None = None):
    try:
        return rl.critical_points(exact=exact)
    except ValueError:  # T ≡ 0: a continuum of crossings, tested separately
        assume(False)




@given(int_family())
def test_property_exact_intervals_integer_families(fam) -> None:
    """Exact path, integer coefficients: intervals agree with exact Routh inside and just
    outside (1e-9 relative: the endpoints are exact, so any positive offset works), and with
    a dense eigenvalue scan; critical points put a root on the axis (|F(jω)| ≤ 1e-9 × scale)."""
    phi, psi = fam
    event(f"class [{len(phi) - 1}; {len(psi) - 1}]")
    rl = RootLocus(phi, psi)
    pts = _critical_or_skip(rl)
    event(f"{len(pts)} critical points")
    for pt in pts:
        val, scale = F_abs_and_scale(phi, psi, pt.omega, pt.rho)
        assert val <= 1e-9 * scale, pt
        assert float(sp.N(pt.rho_exact, 30)) == pytest.approx(pt.rho, rel=1e-14, abs=1e-300)
        assert float(sp.N(pt.omega_exact, 30)) == pytest.approx(pt.omega, rel=1e-14)
    assert [pt.omega for pt in pts] == sorted(pt.omega for pt in pts)
    iv = rl.stability_intervals()
    check_intervals_by_exact_routh(phi, psi, iv, rel_outside=1e-9)
    check_intervals_by_eigen_scan(phi, psi, iv, split_values(rl, True))


@given(float_family())
def test_property_float_intervals_float_families(fam) -> None:
    """Float path, float coefficients (3 decimals): the same checks; "just outside" is 1e-6
    relative, well above the float error of the endpoints (1e-12 for simple crossings,
    ~1e-8 near a double root of T)."""
    phi, psi = fam
    rl = RootLocus(phi, psi)
    assert not rl.exact
    pts = _critical_or_skip(rl)
    for pt in pts:
        val, scale = F_abs_and_scale(phi, psi, pt.omega, pt.rho)
        assert val <= 1e-9 * scale, pt
    iv = rl.stability_intervals()
    assert all(isinstance(v.lower, float) for v in iv)
    check_intervals_by_exact_routh(phi, psi, iv, rel_outside=1e-6)
    check_intervals_by_eigen_scan(phi, psi, iv, split_values(rl, False))


@given(int_family(max_n=7))
def test_property_float_path_agrees_with_exact_path(fam) -> None:
    """On exact families the fast float path finds the same critical points (to 1e-9) and the
    same intervals, unless T has a multiple positive root (tangency; float roots then split)."""
    phi, psi = fam
    rl = RootLocus(phi, psi)
    pts = _critical_or_skip(rl)
    T = sp.Poly(rl.critical_frequency_polynomial(), sp.Symbol("x"))
    assume(sp.degree(sp.gcd(T, T.diff())) < 1)
    fpts = rl.critical_points(exact=False)
    assert len(fpts) == len(pts)
    for p1, p2 in zip(pts, fpts, strict=True):
        assert p2.omega == pytest.approx(p1.omega, rel=1e-9, abs=1e-12)
        assert p2.rho == pytest.approx(p1.rho, rel=1e-9, abs=1e-9)
    ex = rl.stability_intervals()
    fl = rl.stability_intervals(exact=False)
    assert len(ex) == len(fl)
    for a, b in zip(ex, fl, strict=True):
        for u, v in ((a.lower_float, b.lower_float), (a.upper_float, b.upper_float)):
            assert v == pytest.approx(u, rel=1e-9, abs=1e-9)


@given(int_family(), st.lists(st.fractions(-20, 20, max_denominator=50), min_size=1, max_size=4))
def test_property_branches_and_rhp_count_match_numpy(fam, rhos) -> None:
    """branches() rows are the roots of F (as multisets, vs numpy.roots per ρ), and the exact
    rhp_count/is_stable agree with the eigenvalues wherever no root is within 1e-6 of the axis."""
    phi, psi = fam
    rl = RootLocus(phi, psi)
    n, m = rl.degrees
    grid = np.array(sorted(float(r) for r in rhos))
    br = rl.branches(grid)
    b = np.concatenate([np.zeros(n - m), np.array(psi, float)])
    for r, row, r_exact in zip(grid, br, sorted(rhos), strict=True):
        c = np.array(phi, float) + r * b
        if c[0] == 0:  # degree drop: one root gone to infinity
            assert np.isnan(row).sum() >= 1
            continue
        z = np.roots(c)
        scale = 1.0 + np.max(np.abs(z))
        # multiple roots are ill-conditioned (error ~ eps^(1/k)): every root of one set is
        # within 1e-4 of the root scale of a root of the other
        d = np.abs(np.sort_complex(row)[:, None] - z[None, :])
        assert np.all(d.min(axis=1) <= 1e-4 * scale), (r, row, z)
        assert np.all(d.min(axis=0) <= 1e-4 * scale), (r, row, z)
        if np.min(np.abs(z.real)) > 1e-6 * scale:
            assert rl.rhp_count(r_exact) == int(np.sum(z.real > 0))
            assert rl.is_stable(r_exact) == bool(np.all(z.real < 0))


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # raised inside control.margins
@given(int_family(max_n=6))
def test_property_positive_critical_rho_match_control_stability_margins(fam) -> None:
    """F = den + ρ num: every phase crossover of python-control (G(jω) real negative,
    gain margin gm) is a critical point with ρ_k = gm, and every critical point with ρ > 0,
    ω > 0 is one of control's crossovers (to 1e-6: control finds them in floats).  Control's
    entries at a zero of num on the axis (G = 0, "gm = ∞" returned as ~1e15) are skipped."""
    den, num = fam
    G = control.tf(num, den)
    rl = RootLocus.from_transfer_function(G, exact=True)
    pts = [pt for pt in _critical_or_skip(rl) if pt.omega > 0]
    gm, _pm, _sm, wpc, _wgc, _wms = control.stability_margins(G, returnall=True)
    def num_vanishes(w: float) -> bool:  # a zero of G on the axis: control's gm ≈ 1e15 (= ∞)
        return abs(np.polyval(num, 1j * w)) <= 1e-8 * np.polyval(np.abs(num), w)

    theirs = [(float(w), float(g)) for g, w in zip(np.atleast_1d(gm), np.atleast_1d(wpc),
                                                   strict=True)
              if np.isfinite(g) and g > 0 and w > 1e-9 and not num_vanishes(w)]
    for w, g in theirs:
        # (an absolute 1e-12 too: a pole of G on the axis gives gm ≈ 1e-17 for our ρ_k = 0)
        assert any(abs(pt.omega - w) <= 1e-6 * max(1, w)
                   and abs(pt.rho - g) <= 1e-6 * abs(g) + 1e-12 for pt in pts), (w, g, pts)
    # the converse, skipping crossings at a zero of num on the axis
    for pt in pts:
        if pt.rho > 0:
            assert any(abs(pt.omega - w) <= 1e-6 * max(1, w) and abs(pt.rho - g) <= 1e-6 * pt.rho
                       for w, g in theirs), (pt, theirs)


def test_control_stability_margins_on_paper_examples() -> None:
    """Fixed cases: д) (gm = 3 at ω = √5) and [12; 0] (gm = ρ_k1 at ω_k1)."""
    G = control.tf([1, 5], [1, 3, 2, 0])
    gm, _, _, wpc, _, _ = control.stability_margins(G)
    pt = RootLocus.from_transfer_function(G).critical_points()[1]
    assert pt.rho == pytest.approx(gm, rel=1e-9) and pt.omega == pytest.approx(wpc, rel=1e-9)
    G = control.tf([1], PHI_12)
    gm, _, _, wpc, _, _ = control.stability_margins(G)
    pt = RootLocus(PHI_12, [1]).critical_points()[1]
    assert pt.rho == pytest.approx(gm, rel=1e-7) and pt.omega == pytest.approx(wpc, rel=1e-7)


# --------------------------------------------------------------------------------------------
# special and degenerate families
# --------------------------------------------------------------------------------------------


def test_infinity_crossing_class_n_n() -> None:
    """[1; 1]: p − 1 + ρ(p + 1); root (1 − ρ)/(1 + ρ) passes through ∞ at ρ = −1."""
    rl = RootLocus([1, -1], [1, 1])
    inf = rl.infinity_crossing()
    assert inf.rho == -1.0 and inf.rho_exact == -1
    assert rl.stability_intervals() == [StabilityInterval(-sp.oo, sp.Integer(-1)),
                                        StabilityInterval(sp.Integer(1), sp.oo)]
    assert rl.rhp_count(Fraction(-99, 100)) == 1 and rl.rhp_count(Fraction(-101, 100)) == 0
    assert not rl.is_stable(-1)
    assert RootLocus([1, 2, 3], [1]).infinity_crossing() is None
    br = rl.branches([-1.0])
    assert np.isnan(br).all()


def test_T_identically_zero() -> None:
    """Φ/Ψ even in p: T ≡ 0; the locus runs along the axis (p^2 + 1 + ρ) or Φ ∝ Ψ."""
    rl = RootLocus([1, 0, 1], [1])
    assert rl.critical_frequency_polynomial() == []
    with pytest.raises(ValueError, match="phi, psi: T"):
        rl.critical_points()
    with pytest.raises(ValueError, match="phi, psi: T"):
        rl.critical_points(exact=False)
    assert rl.stability_intervals() == []  # never Hurwitz (even polynomial)
    rl = RootLocus([1, 1], [2, 2])  # F = (1 + 2ρ)(p + 1)
    assert rl.stability_intervals() == [
        StabilityInterval(-sp.oo, sp.Rational(-1, 2)), StabilityInterval(sp.Rational(-1, 2), sp.oo)
    ]


def test_common_root_on_the_axis() -> None:
    """Φ = (p^2 + 1)(p + 1), Ψ = p^2 + 1: ±j is a root for every ρ: never Hurwitz."""
    rl = RootLocus([1, 1, 1, 1], [1, 0, 1])
    assert rl.fixed_axis_frequencies == [1.0]
    assert rl.stability_intervals() == []
    rl0 = RootLocus([1, 2, 0], [1, 0])  # common root p = 0
    assert rl0.fixed_axis_frequencies == [0.0]
    assert rl0.stability_intervals() == []
    assert rl0.stability_intervals(exact=False) == []
    # T ≡ 0 and Φ ∝ Ψ with roots ±j: F = (1 + 2ρ)(p^2 + 1), never Hurwitz
    rl2 = RootLocus([1, 0, 1], [2, 0, 2])
    assert rl2.fixed_axis_frequencies == [1.0] and rl2.stability_intervals() == []
    # p^2 (p + 1) and p^2: the common root p = 0 (double), no ω > 0
    assert RootLocus([1, 1, 0, 0], [1, 0, 0]).fixed_axis_frequencies == [0.0]
    assert RootLocus([1, 3, 2], [1, 1]).fixed_axis_frequencies == []  # common root −1 only
    assert RootLocus([1.0, 1.0, 1.0, 1.0], [1.0, 0.0, 1.0]).fixed_axis_frequencies == []


def test_tangency_is_a_critical_point_and_splits_intervals() -> None:
    """A branch touching the axis without crossing: Φ = (p^2 + 1)(p + 1), Ψ = p^2 + 2p + 3.
    At ρ = 0 the roots ±j move with dp/dρ = −Ψ(j)/Φ'(j) = −(2 + 2j)/(−2 + 2j) = j, purely
    imaginary, so Re p changes only at second order: ρ = 0 is a critical point, and it is
    never inside a stability interval although ρ slightly below and above 0 may be stable."""
    phi, psi = [1, 1, 1, 1], [1, 2, 3]
    rl = RootLocus(phi, psi)
    pts = rl.critical_points()
    assert any(pt.rho_exact == 0 and pt.omega_exact == 1 for pt in pts)
    iv = rl.stability_intervals()
    assert not any(v.lower < 0 < v.upper for v in iv)
    eps = Fraction(1, 10**6)
    left = is_hurwitz(family_coeffs_fraction(phi, psi, -eps))
    right = is_hurwitz(family_coeffs_fraction(phi, psi, eps))
    assert left == right  # same side of the axis on both sides of ρ = 0: a tangency
    assert left == in_any(iv, -1e-6) == in_any(iv, 1e-6)
    check_intervals_by_exact_routh(phi, psi, iv, rel_outside=1e-9)


def test_exactness_is_kept() -> None:
    r = RootLocus([Fraction(1, 2), 3, 2], [sp.Rational(1, 3), 1])
    assert r.exact and all(isinstance(v, sp.Rational) for v in r.phi + r.psi)
    assert RootLocus(sp.Poly(sp.Symbol("p") ** 2 + 3, sp.Symbol("p")), [1]).exact
    assert RootLocus(np.array([1, 2, 3]), np.array([1])).exact
    p = sp.Symbol("p")
    rl = RootLocus(p**3 + 6 * p**2 + 11 * p + 6, p)  # sympy expressions, case а)
    assert rl.degrees == (3, 1) and rl.critical_points()[0].rho_exact == -10
    f = RootLocus([1.0, 2, 3], [1])
    assert not f.exact and all(isinstance(v, float) for v in f.phi)
    e = RootLocus([1.0, 0.5, 3], [1], exact=True)  # floats as exact binary rationals
    assert e.exact and e.phi[1] == sp.Rational(1, 2)
    assert RootLocus([1, 2, 3], [1], exact=False).exact is False
    assert "class [2; 0]" in repr(f)


def test_transfer_function_interop() -> None:
    G = control.tf([2, 1], [1, 4, 5, 0])
    a = RootLocus(G)
    b = RootLocus.from_transfer_function(G)
    assert a.phi == b.phi == (1.0, 4.0, 5.0, 0.0) and b.psi == (2.0, 1.0)
    c = RootLocus.from_transfer_function(G, exact=True)
    assert c.exact and c.psi == (2, 1)


def test_branches_continuous_and_correct() -> None:
    """Rows are the roots of F (same multiset as numpy.roots); columns move continuously."""
    rl = RootLocus([1, 3, 2, 0], [1, 5])
    rho = np.linspace(0, 6, 601)
    br = rl.branches(rho)
    assert br.shape == (601, 3)
    for k in (0, 137, 300, 600):
        ref = np.sort_complex(np.roots(np.polyadd([1, 3, 2, 0], rho[k] * np.array([1, 5]))))
        assert np.allclose(np.sort_complex(br[k]), ref, atol=1e-9)
    # the branch from the pole −2 stays on the real segment (−5, −2) and moves left
    col = int(np.argmin(np.abs(br[0] - (-2))))
    assert np.all(np.abs(br[:, col].imag) < 1e-9)
    assert np.all(np.diff(br[:, col].real) < 0) and -5 < br[-1, col].real < -2
    # the continuation does not depend on the step: a 10x finer path gives the same columns
    fine = rl.branches(np.linspace(0, 6, 6001))[::10]
    assert np.allclose(fine, br, atol=1e-9)
    # away from the breakaway point (ρ ≈ 0.4) the steps are small (no jumps between branches)
    assert np.abs(np.diff(br[100:], axis=0)).max() < 0.05
    at3 = rl.branches([3.0])[0]
    assert np.sort(np.abs(at3.imag))[-1] == pytest.approx(math.sqrt(5), rel=1e-12)
    assert rl.branches(2.0).shape == (1, 3)


def test_asymptotes_signs_and_class_n_n() -> None:
    assert RootLocus([1, 2], [1, 0]).asymptotes() == Asymptotes(None, None, (), ())
    # b0/a0 < 0: the angle sets for ρ > 0 and ρ < 0 swap
    pos = RootLocus([1, 6, 11, 6], [-1, 0]).asymptotes()
    assert pos.degrees(1) == pytest.approx((0.0, 180.0))
    assert pos.degrees(-1) == pytest.approx((90.0, 270.0))
    # centre of [n; 0] = −a1/(n a0): the mean of the poles
    asy = RootLocus(expand_roots([-1, -2, -6]), [3]).asymptotes()
    assert asy.centre_exact == -3


def test_critical_point_record() -> None:
    pt = CriticalPoint(2.0, -1.0)
    assert pt.x == 4.0 and "omega=2.0" in repr(pt)


# --------------------------------------------------------------------------------------------
# bad input
# --------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("phi", "psi", "exc", "name"),
    [
        ([1, float("nan"), 2], [1], ValueError, "phi"),
        ([1, 2], [float("inf")], ValueError, "psi"),
        ([], [1], ValueError, "phi"),
        ([1, 2], [], ValueError, "psi"),
        ([0, 1, 2], [1], ValueError, "phi"),
        ([1, 2], [0, 1], ValueError, "psi"),
        ([1, 2], [0], ValueError, "psi"),  # Ψ ≡ 0
        ([1, 2], [0, 0, 0], ValueError, "psi"),
        ([1, 2], [1, 2, 3], ValueError, "psi"),  # deg Ψ > deg Φ
        ([5], [1], ValueError, "phi"),  # deg Φ = 0
        ("p+1", [1], TypeError, "phi"),
        ([1, 2], "1", TypeError, "psi"),
        ({1: 2}, [1], TypeError, "phi"),
        ([1, 2], None, TypeError, "psi"),
        (None, [1], TypeError, "phi"),
        ([1, 1j], [1], TypeError, "phi"),
        ([1, True], [1], TypeError, "phi"),
        ([1, "a"], [1], TypeError, "phi"),
        ([1, sp.sqrt(2)], [1], TypeError, "phi"),
        ([1, sp.Symbol("k")], [1], TypeError, "phi"),
        (np.array([[1, 2]]), [1], ValueError, "phi"),
        (np.array([1, 2j]), [1], TypeError, "phi"),
        (np.array([1.0, np.nan]), [1], ValueError, "phi"),
        (np.array([0.0, 1.0]), [1], ValueError, "phi"),
    ],
)
def test_bad_input_rootlocus(phi, psi, exc, name) -> None:
    with pytest.raises(exc, match=name):
        RootLocus(phi, psi)


def test_bad_input_other_arguments() -> None:
    with pytest.raises(TypeError, match="exact"):
        RootLocus([1, 2], [1], exact="yes")
    f = RootLocus([1.0, 2.0], [1.0])
    with pytest.raises(TypeError, match="exact"):
        f.critical_points(exact="no")
    with pytest.raises(TypeError, match="exact"):
        f.stability_intervals(exact=1)
    with pytest.raises(ValueError, match="exact"):
        f.critical_points(exact=True)
    with pytest.raises(ValueError, match="exact"):
        f.stability_intervals(exact=True)
    rl = RootLocus([1, 2], [1])
    for bad, exc in [("a", TypeError), (1j, TypeError), (float("nan"), ValueError),
                     (True, TypeError), (None, TypeError)]:
        for meth in (rl.rhp_count, rl.is_stable, rl.coefficients):
            with pytest.raises(exc, match="rho"):
                meth(bad)
    for bad, exc in [([np.nan], ValueError), ([[1.0, 2.0]], ValueError), ([], ValueError),
                     (["a"], TypeError), ([np.inf], ValueError)]:
        with pytest.raises(exc, match="rho_values"):
            rl.branches(bad)
    with pytest.raises(TypeError, match="monic"):
        rl.critical_frequency_polynomial(monic="yes")
    with pytest.raises(ValueError, match="sign"):
        rl.asymptotes().degrees(0)
    with pytest.raises(TypeError, match="TransferFunction"):
        RootLocus(control.tf([1], [1, 1]), [1])


def test_bad_input_transfer_function() -> None:
    with pytest.raises(TypeError, match="G"):
        RootLocus.from_transfer_function([1, 2])
    with pytest.raises(ValueError, match="G"):
        RootLocus.from_transfer_function(control.tf([1, 2, 3], [1, 1]))  # improper
    with pytest.raises(ValueError, match="G"):
        RootLocus.from_transfer_function(control.tf([1], [1, 1], 0.1))  # discrete
    with pytest.raises(ValueError, match="G"):
        RootLocus.from_transfer_function(control.tf([[[1]], [[1]]], [[[1, 1]], [[1, 2]]]))
    with pytest.raises(ValueError, match="G"):
        RootLocus.from_transfer_function(control.tf([0], [1, 1]))


@pytest.mark.parametrize("func", [critical_frequency_coefficients, critical_frequency_degree,
                                  critical_parameter_ratios])
def test_bad_input_class_functions(func) -> None:
    with pytest.raises(ValueError, match="n"):
        func(0, 0)
    with pytest.raises(ValueError, match="m"):
        func(2, 3)
    with pytest.raises(ValueError, match="m"):
        func(2, -1)
    with pytest.raises(TypeError, match="n"):
        func(2.0, 1)
    with pytest.raises(TypeError, match="m"):
        func(2, True)
    with pytest.raises(TypeError, match="n"):
        func("3", 1)


def test_exact_critical_point_with_rho_exactly_zero_has_float_zero() -> None:
    """Found by the property test above with a random seed: at a crossing where Φ(jω) = 0 the
    exact ρ is 0 and its float must be 0.0, not the 60-digit residue 8.6e-62."""
    rl = RootLocus([1, 1, -1, -1, -1, -1], [-9])
    zero = [pt for pt in rl.critical_points() if pt.rho_exact == 0]
    assert len(zero) == 1 and zero[0].rho == 0.0 and zero[0].omega > 0


# --------------------------------------------------------------------------------------------
# RootLocus.from_tf: the loop 1 + K num/den = 0, num and den as control.tf takes them
# --------------------------------------------------------------------------------------------
# (num, den) loops: a DC-motor position servo with a lead compensator (s + 2)/(s + 10),
# example д) of the paper as a loop, and a third-order plant with a zero.
LOOPS = [
    ([1, 2], expand_roots([0, -1, -5, -10])),
    ([1, 5], [1, 3, 2, 0]),
    ([-1, 3], expand_roots([-1, -2, -4])),   # a right-half-plane zero (a Padé delay)
]


@pytest.mark.parametrize(("num", "den"), LOOPS)
def test_from_tf_is_den_plus_K_num(num, den) -> None:
    """Φ = den, Ψ = num, exactly as RootLocus(den, num); the control.tf object gives the same
    family in floats (and the same exact one with exact=True)."""
    rl = RootLocus.from_tf(num, den)
    ref = RootLocus(den, num)
    assert rl.phi == ref.phi and rl.psi == ref.psi and rl.exact
    assert rl.stability_intervals() == ref.stability_intervals()
    G = control.tf(num, den)
    fl = RootLocus.from_tf(G)
    assert not fl.exact and fl.phi == tuple(float(v) for v in den)
    assert fl.psi == tuple(float(v) for v in num)
    assert RootLocus.from_tf(G, exact=True).stability_intervals() == rl.stability_intervals()


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # raised inside control.margins
@pytest.mark.parametrize(("num", "den"), LOOPS)
def test_from_tf_gain_margin_is_the_first_positive_crossing_control_margin(num, den) -> None:
    """The gain margin of control.margin is the upper end of the stable K-interval that holds
    K -> 0+ (the first positive crossing ρ) and its phase-crossover ω is that crossing's ω; at that
    gain control.root_locus_map puts a pair on the axis at ±jω, and control.feedback's poles are
    stable just below it and not just above.  Tolerance 1e-8 relative: control finds the
    crossover by a float root search of the phase, to about 1e-10 on these small problems."""
    rl = RootLocus.from_tf(num, den)
    (iv,) = [iv for iv in rl.stability_intervals() if iv.lower <= 0 < iv.upper]
    assert 0 < iv.upper_float < math.inf
    K = iv.upper_float
    pt = min((p for p in rl.critical_points() if p.rho > 0), key=lambda p: p.rho)
    assert pt.rho_exact == iv.upper
    G = control.tf(num, den)
    gm, _pm, wpc, _wgc = control.margin(G)
    assert K == pytest.approx(gm, rel=1e-8) and pt.omega == pytest.approx(wpc, rel=1e-8)
    loci = control.root_locus_map(G, gains=[K]).loci[0]
    assert np.min(np.abs(loci - 1j * pt.omega)) <= 1e-6 * pt.omega
    assert np.min(np.abs(loci + 1j * pt.omega)) <= 1e-6 * pt.omega
    for k, stable in ((0.99 * K, True), (1.01 * K, False)):
        assert bool(np.all(control.feedback(k * G).poles().real < 0)) is stable
        assert rl.is_stable(k) is stable


@given(int_family(max_n=5))
def test_property_from_tf_matches_control_closed_loop_poles(fam) -> None:
    """For random integer loops, from_tf(num, den) decides stability at sample gains K as the
    poles of control.feedback(K G) do (gains where a pole is within 1e-6 of the axis are
    skipped: there control's float poles cannot decide)."""
    den, num = fam
    rl = RootLocus.from_tf(num, den)
    assert rl.phi == RootLocus(den, num).phi and rl.psi == RootLocus(den, num).psi
    G = control.tf(num, den)
    for K in (Fraction(1, 3), Fraction(7, 2), Fraction(40)):
        if rl.coefficients(K)[0] == 0:
            continue
        poles = control.feedback(float(K) * G).poles()
        if poles.size != rl.degrees[0] or np.min(np.abs(poles.real)) <= 1e-6 * max(
                1.0, float(np.max(np.abs(poles)))):
            continue
        assert rl.is_stable(K) == bool(np.all(poles.real < 0)), (num, den, K, poles)


def test_from_tf_scipy_transfer_function() -> None:
    """Duck typing: scipy.signal's TransferFunction (1-D num/den) is accepted too."""
    from scipy import signal

    rl = RootLocus.from_tf(signal.TransferFunction([1, 5], [1, 3, 2, 0]), exact=True)
    assert rl.stability_intervals() == [StabilityInterval(0, 3)]


def test_bad_input_from_tf() -> None:
    bad = [
        (([1, 2, 3], [1, 1]), ValueError, "num: improper"),
        (([[1], [1]], [1, 1]), ValueError, "num: must be one coefficient list"),
        (([1], [[1, 1], [1, 2]]), ValueError, "den: must be one coefficient list"),
        (([1, math.nan], [1, 2]), ValueError, "num"),
        (([1], [1, math.inf]), ValueError, "den"),
        (([], [1, 2]), ValueError, "num"),
        (([1], []), ValueError, "den"),
        (([1], None), TypeError, "den: missing"),
        (([1], [5]), ValueError, "den: degree"),
        (([1], [0, 1]), ValueError, "den: leading"),
        (([1], control.tf([1], [1, 1])), TypeError, "den: a transfer function"),
        ((control.tf([[[1]], [[1]]], [[[1, 1]], [[1, 2]]]),), ValueError, "num: only SISO"),
        ((control.tf([1], [1, 1], 0.1),), ValueError, "num: must be continuous-time"),
        ((control.tf([1, 2, 3], [1, 1]),), ValueError, "num: improper"),
        ((control.tf([1], [1, 1]), [1, 1]), TypeError, "num: a transfer function"),
        (("abc", [1, 2]), TypeError, "num"),
        (([1, 2], "x"), TypeError, "den"),
        (([1, 1j], [1, 2]), TypeError, "num"),
    ]
    for args, exc, msg in bad:
        with pytest.raises(exc, match=msg):
            RootLocus.from_tf(*args)
