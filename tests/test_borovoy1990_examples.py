"""Borovoy 1990: every formula of §§1–7, the conclusions of §§8–9, the errata.

Each test is named after the place of the paper it re-does.  The formula checks are exact
(sympy); the stability conclusions are checked with exact rational Hurwitz tests in K and with
RootLocus's exact intervals.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp

from rootstab_lib.checks import CheckResult, check_paper, parse
from rootstab_lib.models import manipulator as M
from rootstab_lib.models.manipulator import (
    Plant,
    atlas_table,
    characteristic_coefficients,
    classify,
    crossings,
    phi_psi,
    slopes,
    stable_K_intervals,
    thresholds,
)
from rootstab_lib.papers import borovoy1990 as B
from rootstab_lib.poly import count_rhp_roots, is_hurwitz
from rootstab_lib.rootlocus import RootLocus

PLANTS = [Plant(2, 1, 1, 1, 1), Plant.dimensionless(0.5, 1.0), Plant(1, 0.9, 0.1, 1, 1),
          Plant(1, 0.2, 5, 1, 1), Plant(1, 0.3, 0.2, 1, 1)]


@pytest.fixture(scope="module")
def checks() -> dict[str, CheckResult]:
    """The registry's results for every Borovoy formula record (each asserted in
    tests/test_checks.py), keyed by the record key."""
    return {r.key.split("/", 1)[1]: r for r in check_paper("borovoy1990")}


# ------------------------------------------------------------------ the formula table
def test_borovoy_errata_are_referenced_and_unique() -> None:
    keys = [e.key for e in B.ERRATA]
    assert len(keys) == len(set(keys)) >= 9
    for rec in B.FORMULAS.values():
        if rec.expected == "misprint":
            assert rec.erratum in keys
    assert B.PRINTED == {}


# ------------------------------------------------------------------ §1
def test_borovoy_section1_stationary_solution_needs_constant_velocity(checks: dict) -> None:
    d = M.derive_characteristic_equation()
    st = {str(k): v for k, v in d.stationary.items()}
    V = d.symbols["V"]
    assert st["e_0"] == 0
    assert sp.simplify(st["u_0"] - d.sigma * V / d.beta) == 0
    # with x_* = const (V = 0) the stationary voltage is 0, not sigma x_*/beta
    assert st["u_0"].subs(V, 0) == 0
    assert checks["1-program"].verdict == "misprint" and checks["1-stationary"].verdict == \
        "misprint"


def test_borovoy_eq1_7_characteristic_equation(checks: dict) -> None:
    assert M.derive_characteristic_equation().residual == 0
    assert checks["1.7"].verdict == "verified"


# ------------------------------------------------------------------ §2
def test_borovoy_section2_vyshnegradsky_initial_and_limit_points() -> None:
    """(2.1) is Hurwitz iff 0 < gamma2 < l1 gamma1; Psi3 iff 0 < gamma2 < l2 gamma1 (exact
    Routh at rational points on both sides of the lines)."""
    pl = Plant(2, 1, 1, 1, 1)
    g3 = Fraction(1, 10)
    l1, l2 = Fraction(2), Fraction(11, 10) * Fraction(3, 2)      # l2 = 1.65 < l1 = 2
    for g1 in (Fraction(1, 3), 1, 5):
        for r, in1, in2 in ((Fraction(1, 10), True, True), (l2 * Fraction(99, 100), True, True),
                            (l2 * Fraction(101, 100), True, False),
                            (l1 * Fraction(101, 100), False, False),
                            (Fraction(-1, 2), False, False)):
            phi, psi = phi_psi(pl, g1, r * g1, g3)
            assert is_hurwitz(phi[:4]) == in1
            assert is_hurwitz(psi) == in2


def test_borovoy_section2_roots_leave_zero_along_the_imaginary_axis() -> None:
    """Small K: the two roots near 0 are ±i sqrt(K b3/a3) to first order, any sign of gamma2."""
    pl = Plant(2, 1, 1, 1, 1)
    for g2 in (1.0, -1.0, 3.0):
        K = 1e-8
        r = np.roots(characteristic_coefficients(pl, 1.0, g2, 0.5, K))
        near = r[np.argsort(np.abs(r))[:2]]
        w = math.sqrt(K * (1 / (2 * 1.5)))       # b3/a3 = J2/(J1(1+gamma3))
        assert np.allclose(np.sort(near.imag), [-w, w], rtol=1e-3)
        assert np.all(np.abs(near.real) < 1e-3 * w)


# ------------------------------------------------------------------ §3–§5
def test_borovoy_eq3_2_crossing_equation_B_misprint(checks: dict) -> None:
    """Numerically too: at a crossing (root i w at K), w^2 solves A z^2 - B z + C with the
    corrected B and not with the printed one."""
    pl = Plant(2, 1, 1, 1, 1)
    c = crossings(pl, 1.0, 2.05, 0.1)
    K = float(c.K_minus)
    r = np.roots(characteristic_coefficients(pl, 1.0, 2.05, 0.1, K))
    w2 = float(np.max(np.abs(r[np.argsort(np.abs(r.real))[:2]].imag))) ** 2
    A, Bc, C = float(c.A), float(c.B), float(c.C)
    Bp = float(c.a2 + c.a1 * c.b2 - c.a2 * c.b1 - c.b3)
    assert abs(A * w2**2 - Bc * w2 + C) < 1e-9 * (A * w2**2 + abs(Bc) * w2 + C)
    assert abs(A * w2**2 - Bp * w2 + C) > 1e-2 * (A * w2**2 + abs(Bp) * w2 + C)
    assert checks["3.2-B"].verdict == "misprint"


def test_borovoy_eq4_2_direction_of_crossing_numeric() -> None:
    """The z- pair crosses to the right, the z+ pair to the left as K grows."""
    pl = Plant(2, 1, 1, 1, 1)
    g = (1.0, 2.05, 0.1)
    c = crossings(pl, *g)
    for key, sign in (("K_minus", +1), ("K_plus", -1)):
        K = float(getattr(c, key))
        before = count_rhp_roots(characteristic_coefficients(pl, *g, K * (1 - 1e-6)))
        after = count_rhp_roots(characteristic_coefficients(pl, *g, K * (1 + 1e-6)))
        assert after - before == 2 * sign


def test_borovoy_eq5_5_difference_of_crossings_slope_is_l8(checks: dict) -> None:
    rng = np.random.default_rng(5)
    for _ in range(50):
        pl = PLANTS[int(rng.integers(len(PLANTS)))]
        g3 = float(rng.uniform(0.05, 5))
        s = slopes(pl, g3)
        r = float(rng.uniform(float(s.l5) * 1.01, 2 * float(s.l8)))
        c = crossings(pl, 1.0, r, g3)
        lhs = float(c.K_plus - c.K_minus)
        rhs = math.sqrt(float(c.D)) * (r - float(s.l8)) / (float(c.A) *
                                                                (r - float(s.l2)))
        assert lhs == pytest.approx(rhs, rel=1e-7, abs=1e-9 * abs(float(c.K_plus)))
    assert checks["5.5"].verdict == "verified" and checks["5.5-name"].verdict == "misprint"


# ------------------------------------------------------------------ §6
def _root_near_zero(pl: Plant, g: tuple, K: float) -> complex:
    mpmath.mp.dps = 40
    c = [mpmath.mpf(v) for v in characteristic_coefficients(pl, *g, K)]
    r = mpmath.polyroots(c, maxsteps=200, extraprec=200)
    up = [x for x in r if mpmath.im(x) > 0]
    return complex(min(up, key=lambda x: abs(x)))


def test_borovoy_eq6_2_departure_angle_numeric() -> None:
    """Δφ = arg λ − π/2 of the root leaving 0 tends to Δρ γ1γ3/(2γ2) (ratio → 1 as K → 0)."""
    pl = Plant(2, 1, 1, 1, 1)
    g = (1.0, 1.5, 0.5)
    ratios = []
    for K in (1e-6, 1e-8):
        lam = _root_near_zero(pl, g, K)
        dphi = math.atan2(lam.imag, lam.real) - math.pi / 2
        ratios.append(dphi / (abs(lam) * g[0] * g[2] / (2 * g[1])))
    assert abs(ratios[1] - 1) < 1e-3 and abs(ratios[1] - 1) < abs(ratios[0] - 1)


def test_borovoy_eq6_3_departure_gamma1_zero_numeric() -> None:
    """γ1 = 0: Δφ ≈ −Δρ³ τ(J1 − J2 + J1γ3)/(2βγ2) (the pair moves right)."""
    pl = Plant(2, 1, 1, 1, 1)
    g = (0.0, 1.5, 0.5)
    lam = _root_near_zero(pl, g, 1e-8)
    dphi = math.atan2(lam.imag, lam.real) - math.pi / 2
    pred = -abs(lam) ** 3 * 1 * (1 + 2 * 0.5) / (2 * 1 * 1.5)
    assert dphi < 0 and dphi == pytest.approx(pred, rel=1e-3)


def test_borovoy_section6_double_root_needs_l8_and_D_zero() -> None:
    """§8: a double root on the axis needs gamma2 = l8 gamma1 and D = 0; l8 > l5 > l4."""
    for pl in PLANTS:
        g3 = np.geomspace(1e-3, 1e3, 200)
        s = slopes(pl, g3)
        assert np.all(s.l8 > s.l5) and np.all(s.l5 > s.l4)
        D = crossings(pl, 1.0, s.l8, g3).D
        assert np.all(D > 0)


# ------------------------------------------------------------------ §7
def test_borovoy_section7_threshold_L2_misprint(checks: dict) -> None:
    pl = Plant(2, 1, 1, 1, 1)
    L2 = thresholds(pl).L2
    assert L2 == Fraction(1, 3)
    J1, J2, sig, tau = sp.symbols("J1 J2 sigma tau")
    L2_printed = parse(B.FORMULAS["7-L2"], {"J1": J1, "J2": J2, "sigma": sig, "tau": tau})
    assert L2_printed.subs({J1: 2, J2: 1, sig: 1, tau: 1}) == sp.Rational(1, 4)
    s = slopes(pl, float(L2))
    assert float(s.l1) == pytest.approx(float(s.l2), rel=1e-14)
    s = slopes(pl, 0.25)
    assert float(s.l1) > float(s.l2)            # the printed L2 is not the crossing
    assert checks["7-L2"].verdict == "misprint"


def test_borovoy_eq7_5_ordering_of_thresholds() -> None:
    rng = np.random.default_rng(7)
    n = 0
    for _ in range(200):
        J1 = rng.uniform(0.5, 2)
        pl = Plant(J1, J1 * rng.uniform(0.05, 0.95), rng.uniform(0.01, 10), 1.0,
                   rng.uniform(0.1, 10))
        th = thresholds(pl)
        if th.T > 0:
            n += 1
            assert 0 < th.L1 < th.L2 < th.L3
    assert n > 20


# ------------------------------------------------------------------ §8–§9
def test_borovoy_section8_unstable_if_gamma1_or_gamma2_nonpositive() -> None:
    pl = Plant(2, 1, 1, 1, 1)
    rng = np.random.default_rng(8)
    for _ in range(60):
        g1 = Fraction(int(rng.integers(-30, 31)), 10)
        g2 = Fraction(int(rng.integers(-30, 31)), 10)
        if g1 > 0 and g2 > 0:
            continue
        g3 = Fraction(int(rng.integers(1, 40)), 10)
        for K in (Fraction(1, 1000), Fraction(1), Fraction(1000)):
            assert not is_hurwitz(characteristic_coefficients(pl, g1, g2, g3, K))
        assert stable_K_intervals(pl, g1, g2, g3) == []


@pytest.mark.parametrize("pl", PLANTS)
def test_borovoy_section9_stable_below_l5_unstable_above_l8(pl: Plant) -> None:
    for g3 in (0.01, 0.1, 1.0, 10.0):
        s = slopes(pl, g3)
        r = np.linspace(1e-3, 0.999, 30) * float(s.l5)
        assert np.all(classify(pl, 1.0, r, g3).code == 1)
        r = np.linspace(1.0001, 5, 30) * float(s.l8)
        assert np.all(classify(pl, 1.0, r, g3).code == 0)


def test_borovoy_section9_case_l5_to_l2_two_intervals() -> None:
    """0 < gamma3 < L1, l5 < r < l2: stable for K in (0, K-) u (K+, inf), checked with exact
    Hurwitz at rational K inside and between the intervals."""
    for pl in PLANTS:
        L1 = float(thresholds(pl).L1)
        plx = Plant(*(Fraction(float(getattr(pl, f))) for f in ("J1", "J2", "sigma", "beta",
                                                                  "tau")))
        for g3 in (0.2 * L1, 0.7 * L1):
            s = slopes(pl, g3)
            for u in (0.2, 0.8):
                r = float(s.l5) + u * (float(s.l2) - float(s.l5))
                iv = stable_K_intervals(pl, 1.0, r, g3)
                assert len(iv) == 2 and iv[0].lower == 0 and iv[1].upper == math.inf
                Km, Kp = iv[0].upper, iv[1].lower
                g = (Fraction(1), Fraction(r), Fraction(g3))
                for K, ok in ((Km / 2, True), (math.sqrt(Km * Kp), False), (2 * Kp, True)):
                    assert is_hurwitz(characteristic_coefficients(plx, *g, Fraction(K))) == ok


def test_borovoy_section9_case_gamma2_equals_l2_and_l2_to_l1() -> None:
    """gamma2 = l2 gamma1 (exact): (0, K-); l2 < r < l1: (0, K-) with K+ < 0 (gamma3 < L1)."""
    pl = Plant(2, 1, 1, 1, 1)                        # L1 = 1/6
    g3 = Fraction(1, 10)
    l2 = (1 + g3) * Fraction(3, 2)
    iv = stable_K_intervals(pl, 1, l2, g3)
    assert len(iv) == 1 and iv[0].lower == 0 and iv[0].upper.is_finite
    r = Fraction(19, 10)                               # between l2 = 1.65 and l1 = 2
    c = crossings(pl, 1.0, float(r), float(g3))
    assert float(c.K_plus) < 0 < float(c.K_minus)
    iv = stable_K_intervals(pl, 1, r, g3)
    assert len(iv) == 1 and iv[0].lower == 0


def test_borovoy_section9_K_minus_positive_below_L1() -> None:
    for pl in PLANTS:
        L1 = float(thresholds(pl).L1)
        g3 = np.linspace(0.02, 0.98, 20)[:, None] * L1
        s = slopes(pl, g3)
        r = s.l5 + np.linspace(0.01, 0.99, 30)[None, :] * (s.l8 - s.l5)
        c = crossings(pl, 1.0, r, g3)
        assert np.all(c.K_minus > 0)
        assert np.all(c.z_minus < c.b2)


def test_borovoy_section9_band_beyond_the_paper() -> None:
    """Not in the paper: for max(l1, l2) < r < l8 the loop is stable only for K+ < K < K-
    (a window of sensor stiffness), for every gamma3 — checked exactly at rational K."""
    pl = Plant(2, 1, 1, 1, 1)
    for g3 in (Fraction(1, 10), Fraction(1, 2), Fraction(3)):
        s = slopes(pl, float(g3))
        r = Fraction(0.5 * (max(float(s.l1), float(s.l2)) + float(s.l8)))
        iv = stable_K_intervals(pl, 1, r, g3)
        assert len(iv) == 1 and 0 < iv[0].lower < iv[0].upper < sp.oo
        lo, hi = float(iv[0].lower), float(iv[0].upper)
        for K, ok in ((lo / 2, False), (math.sqrt(lo * hi), True), (2 * hi, False)):
            assert is_hurwitz(characteristic_coefficients(pl, 1, r, g3, Fraction(K))) == ok


def test_borovoy_atlas_thresholds_are_L1_L2_L3() -> None:
    """The gamma3-ranges of the complete classification are exactly the paper's L1, L2, L3."""
    for pl in PLANTS:
        th = thresholds(pl)
        rows = atlas_table(pl, 1e-4, 1e4)
        cuts = [r.gamma3[1] for r in rows[:-1]]
        expect = [float(th.L1), float(th.L2)] + ([float(th.L3)] if th.T > 0
                                                        else [])
        # found by bisection on float kinds: near L1 (l5 -> l2) and L3 (l1 - l5 ~ (g3 - L3)^2)
        # a segment shrinks to zero width, so the cut is located to ~sqrt(eps) only
        assert cuts == pytest.approx(expect, rel=1e-6)
        kinds = [[k for _, _, k in r.segments] for r in rows]
        assert kinds[0] == ["all", "two", "low", "band", "none"]
        assert kinds[1] == ["all", "all", "low", "band", "none"]
        assert kinds[2] == ["all", "all", "high", "band", "none"]
        if th.T > 0:
            assert kinds[3] == ["all", "two", "high", "band", "none"]


def test_borovoy_atlas_cells_against_rootlocus_exact() -> None:
    """One rational point in every cell of the atlas: analytic kind == RootLocus exact."""
    pl = Plant(2, 1, 1, 1, 1)
    for row in atlas_table(pl):
        lo, hi = row.gamma3
        g3 = Fraction(math.sqrt(lo * hi)).limit_denominator(1000)
        s = {k: float(v) for k, v in slopes(pl, float(g3)).as_dict().items()}
        s["0"], s["inf"] = 0.0, 3 * s["l8"]
        for a, b, kind in row.segments:
            r = Fraction(0.5 * (s[a] + s[b])).limit_denominator(10**6)
            phi, psi = phi_psi(pl, 1, r, g3)
            ref = [i for i in RootLocus(phi, psi).stability_intervals() if i.upper > 0]
            got = stable_K_intervals(pl, 1, r, g3)
            assert len(got) == len(ref)
            assert M.LABELS[int(classify(pl, 1.0, float(r), float(g3)).code)] == kind


def test_borovoy_atlas_crossings_at_negative_K_between_L1_and_L3() -> None:
    """L1 < gamma3 < L3, l5 < r < min(l1, l2): (3.2) has positive roots, but both crossings
    are at K < 0 — stable for every K > 0 (a case the paper does not treat)."""
    for pl in PLANTS:
        th = thresholds(pl)
        hi = float(th.L3) if th.T > 0 else 10 * float(th.L2)
        for g3 in np.geomspace(float(th.L1) * 1.01, hi * 0.99, 6):
            s = slopes(pl, g3)
            lo, up = float(s.l5), float(min(s.l1, s.l2))
            r = lo + np.linspace(0.05, 0.95, 7) * (up - lo)
            c = crossings(pl, 1.0, r, g3)
            assert np.all(c.D > 0) and np.all(c.z_minus > 0)
            assert np.all(c.K_minus < 0) and np.all(c.K_plus < 0)


def test_borovoy_atlas_line_l5_exact_kinds() -> None:
    """On gamma2 = l5 gamma1 (D = 0, exact with D1 a square): a removed point K* below L1,
    stable for all K > 0 between L1 and L2 (the tangency is at K* < 0)."""
    pl = Plant(2, 1, 1, 1, 1)                      # L1 = 1/6, L2 = 1/3
    for g3, kinds in ((Fraction(1, 13), 2), (Fraction(4, 13), 1)):
        l5 = Fraction(str(sp.nsimplify(float(slopes(pl, float(g3)).l5))))
        a1, a2, a3, b1, b2, b3 = M.ab_coefficients(pl, Fraction(1), l5, g3)
        A, Bq = a1 - b1, a3 + a1 * b2 - a2 * b1 - b3
        assert Bq * Bq == 4 * A * (a3 * b2 - a2 * b3)          # exactly D = 0
        iv = stable_K_intervals(pl, 1, l5, g3)
        assert len(iv) == kinds and iv[0].lower == 0 and iv[-1].upper == sp.oo


# ------------------------------------------------------------------ second pass (§§2–5)
def _rhp_changes(pl: Plant, g: tuple, Ks: np.ndarray) -> int:
    """Number of changes of the right-root count of (1.7) along the grid Ks (brute force)."""
    n = [count_rhp_roots(characteristic_coefficients(pl, *g, float(K))) for K in Ks]
    return int(sum(a != b for a, b in zip(n[:-1], n[1:], strict=True)))


def test_borovoy_section4_roots_cross_at_most_twice(checks: dict) -> None:
    """§4 prints "exactly twice"; the true count of crossings (ω ≠ 0, D ≠ 0) is 0, 1 or 2.

    Brute force: right-root counts of (1.7) on a log grid of K in ±[1e-4, 1e4] (K = 0 — the
    double zero root — excluded), against the positive roots of (3.2) with the corrected B.
    """
    pl = Plant(2, 1, 1, 1, 1)
    g3 = 0.1
    s = {k: float(v) for k, v in slopes(pl, g3).as_dict().items()}
    Kpos = np.geomspace(1e-4, 1e4, 1500)
    for g2, n_cross in ((0.5 * s["l4"], 0), (s["l3"], 0), (-1.0, 1), (0.5 * (s["l5"] + s["l2"]),
                                                                   2)):
        g = (1.0, g2, g3)
        c = crossings(pl, *g)
        A, Bc, C = float(c.A), float(c.B), float(c.C)
        z = np.roots([A, -Bc, C])
        zpos = [x.real for x in z if abs(x.imag) < 1e-12 and x.real > 0]
        assert len(zpos) == n_cross
        changes = _rhp_changes(pl, g, Kpos) + _rhp_changes(pl, g, -Kpos)
        assert changes == n_cross
        # C has the sign of gamma1*gamma2 (one positive root of (3.2) when it is negative)
        assert np.sign(C) == np.sign(g2)
    # the printed "exactly two" is contradicted by the cases with 0 and 1 crossing above
    assert checks["4-twice"].verdict == "misprint"
    # "twice iff D, B, C > 0" counts K of both signs; in the K > 0 problem both crossing
    # values must be positive too: at gamma3 = 0.25, gamma2 = (l5 + l2)/2, D, B, C > 0 but
    # K+ ~ -1.02, K- ~ -8.79 (the counterexample) and nothing crosses for K > 0
    g3c = 0.25
    s25 = slopes(pl, g3c)
    g2c = 0.5 * (float(s25.l5) + float(s25.l2))
    c = crossings(pl, 1.0, g2c, g3c)
    assert c.D > 0 and c.B > 0 and c.C > 0
    assert round(float(c.K_plus), 2) == -1.02 and round(float(c.K_minus), 2) == -8.79
    assert _rhp_changes(pl, (1.0, g2c, g3c), Kpos) == 0
    assert _rhp_changes(pl, (1.0, g2c, g3c), -Kpos) == 2


def test_borovoy_sections2_to_5_slope_conditions_need_gamma1_positive(checks: dict) -> None:
    """For γ1 < 0 the slope conditions of §2, (3.4), (5.1) as printed are false."""
    pl = Plant(2, 1, 1, 1, 1)
    g3 = 0.1
    s = {k: float(v) for k, v in slopes(pl, g3).as_dict().items()}
    # §2: on gamma2 = l1 gamma1 with gamma1 = -1 the roots of (2.1) are real (not imaginary)
    phi, _ = phi_psi(pl, -1.0, -s["l1"], g3)
    r = np.roots([float(x) for x in phi[:4]])
    assert np.all(np.abs(r.imag) < 1e-9)
    a2 = 1.0 * 1.0 / (1.0 * 1.0)                      # |a2| = beta|gamma1|/(J2 tau) = 1
    assert sorted(r.real) == pytest.approx(sorted([-s["l1"], -math.sqrt(a2), math.sqrt(a2)]))
    # ... and the count of right roots of (2.1) is 1 on both sides of that half-line
    for f in (0.9, 1.1):
        phi, _ = phi_psi(pl, -1.0, -f * s["l1"], g3)
        assert count_rhp_roots([float(x) for x in phi[:4]]) == 1
    # (3.4): D < 0 at gamma2 = (l4 + l5)/2 * gamma1 for gamma1 = -1, where the printed
    # l4 gamma1 <= gamma2 <= l5 gamma1 is empty
    g1 = -1.0
    g2 = 0.5 * (s["l4"] + s["l5"]) * g1
    assert float(crossings(pl, g1, g2, g3).D) < 0
    assert not (s["l4"] * g1 <= g2 <= s["l5"] * g1)
    assert float(crossings(pl, 1.0, -g2, g3).D) < 0          # D is a quadratic form
    # (5.1): at (gamma1, gamma2) = (-1, -3) printed (5.1) holds, but a2 = -1 < z+ = -0.127
    g1, g2 = -1.0, -3.0
    c = crossings(pl, g1, g2, g3)
    assert g2 < s["l1"] * g1 and g2 < s["l6"] * g1
    assert float(c.D) > 0 and float(c.a2) < float(c.z_plus)
    # for gamma1 > 0 the printed (5.1) is right on a grid
    for rr in np.linspace(0.05, 4, 80):
        c = crossings(pl, 1.0, rr, g3)
        if float(c.D) > 0:
            assert (float(c.a2) > float(c.z_plus)) == (rr < s["l1"] and rr < s["l6"])
    assert checks["2-5-gamma1"].verdict == "misprint"


def test_borovoy_section9_no_touching_on_l5_between_L1_and_L3() -> None:
    """§9: "on γ2 = l5γ1 the roots touch the axis without crossing".  True for γ3 < L1 and
    γ3 > L3 (the double crossing value K5 = K± is positive), false for L1 < γ3 < L3: there K5
    < 0, so for K > 0 no root reaches the axis at all (stable for every K > 0, exact intervals
    of RootLocus)."""
    pl = Plant(2, 1, 1, 1, 1)                     # L1 = 1/6, L3 = 1
    th = thresholds(pl)
    L1, L3 = float(th.L1), float(th.L3)
    for g3, touches in ((0.5 * L1, True), (0.3, False), (0.5, False), (0.9, False),
                        (2.0 * L3, True)):
        s = slopes(pl, g3)
        c = crossings(pl, 1.0, float(s.l5) * (1 + 1e-9), g3)
        K5 = 0.5 * (float(c.K_plus) + float(c.K_minus))
        assert (K5 > 0) == touches, g3
        # just above l5: a tiny forbidden band around K5 where it touches, none where not
        iv = stable_K_intervals(pl, 1.0, float(s.l5) * (1 + 1e-6), g3)
        assert (len(iv) == 2) == touches and iv[-1].upper == math.inf
        if touches:
            assert iv[0].upper < K5 < iv[1].lower
        else:
            assert [(i.lower, i.upper) for i in iv] == [(0, math.inf)]


def test_borovoy_section9_remaining_cases_not_analogous_between_L1_and_L3() -> None:
    """§9 ends "the remaining cases are analogous".  For L1 < γ3 < L3 they are not: (9.1) fails
    and the points just above l5 are stable for every K > 0 (K± < 0), where below L1 they have
    the two-interval set (0, K-) ∪ (K+, ∞); the all-K wedge reaches up to l2 (L1 < γ3 < L2) or
    l1 (L2 < γ3 < L3) instead of l5."""
    pl = Plant(2, 1, 1, 1, 1)
    th = thresholds(pl)
    below = slopes(pl, 0.5 * float(th.L1))
    iv = stable_K_intervals(pl, 1.0, 0.5 * (float(below.l5) + float(below.l2)), 0.5 * float(th.L1))
    assert len(iv) == 2                                            # (0, K-) ∪ (K+, ∞)
    for g3, top in ((0.5 * (float(th.L1) + float(th.L2)), "l2"),
                    (0.5 * (float(th.L2) + float(th.L3)), "l1")):
        s = slopes(pl, g3).as_dict()
        assert float(s[top]) > float(s["l5"])
        for r in np.linspace(float(s["l5"]), float(s[top]), 7)[1:-1]:
            assert [(i.lower, i.upper) for i in stable_K_intervals(pl, 1.0, r, g3)] == \
                [(0, math.inf)]
        ivt = stable_K_intervals(pl, 1.0, float(s[top]) * 1.02, g3)
        assert ivt[-1].upper < math.inf or ivt[0].lower > 0          # not all K above it


def test_borovoy_fig2_caption_count_jumps_by_two_across_l1() -> None:
    """Fig. 2's caption: crossing a hatched boundary changes the number of right roots of
    (2.1) "by one".  Across γ2 = 0 (a real root through 0) it does; across γ2 = l1γ1 (a pair
    ±iω) it jumps by two, 0 ↔ 2 (exact Routh counts on both sides)."""
    pl = Plant(2, 1, 1, 1, 1)
    g3 = Fraction(1, 10)
    l1 = Fraction(2)
    for g1 in (Fraction(1, 2), 1, 3):
        n = [count_rhp_roots(phi_psi(pl, g1, r * g1, g3)[0][:4])
             for r in (l1 * Fraction(99, 100), l1 * Fraction(101, 100))]
        assert n == [0, 2]
        n0 = [count_rhp_roots(phi_psi(pl, g1, r, g3)[0][:4])
              for r in (Fraction(1, 100), Fraction(-1, 100))]
        assert n0 == [0, 1]


def test_borovoy_section5_a2_above_z_plus_is_two_conditions() -> None:
    """§5: "a2 > z+, тогда 2Aa2 − B > 0 [и] (2Aa2 − B)² > D" — two conditions joined by "and"
    (the «и» is missing in the text); with γ1 > 0 they are γ2 < l1γ1 and γ2 < l6γ1 (5.1)."""
    pl = Plant(2, 1, 1, 1, 1)
    g3 = 0.1
    s = slopes(pl, g3)
    J1, J2, sig, tau, beta = 2.0, 1.0, 1.0, 1.0, 1.0
    for r in np.linspace(0.5 * float(s.l5), 1.5 * float(s.l8), 41):
        c = crossings(pl, 1.0, r, g3)
        if not c.D > 0:
            continue
        a2 = beta * 1.0 / (J2 * tau)
        X = 2 * float(c.A) * a2 - float(c.B)
        both = X > 0 and X**2 > float(c.D)
        assert (a2 > float(c.z_plus)) == both
        assert both == (r < float(s.l1) and r < float(s.l6))
    assert sig == 1.0 and J1 == 2.0
