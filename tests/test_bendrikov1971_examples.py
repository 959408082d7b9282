"""Bendrikov & Fonseca Araujo (1971): every worked example, every printed number, every erratum.

Each test is named after the example or the erratum it reproduces.  Printed numbers come only
from ``rootstab_lib.papers.bendrikov1971.PRINTED``; computed ones from the generic library;
independent references are exact sympy/rational computations, 50-digit mpmath root finding and
brute-force numpy root scans.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp

from rootstab_lib.checks import bendrikov1971 as C
from rootstab_lib.checks import bendrikov1971_tables as CT
from rootstab_lib.models import bendrikov1971 as M
from rootstab_lib.papers import assert_printed, compare, errata_by_key
from rootstab_lib.papers import bendrikov1971 as B
from rootstab_lib.poly import count_rhp_roots, is_hurwitz
from rootstab_lib.rootlocus import RootLocus, critical_frequency_coefficients

COMPUTED = M.reproduce_printed()


def _F(key: str, rho: Fraction | int) -> list[Fraction]:
    s = M.SYSTEMS[key]
    f = [Fraction(c) for c in s.phi]
    off = len(s.phi) - len(s.psi)
    for i, c in enumerate(s.psi):
        f[off + i] += Fraction(rho) * Fraction(c)
    return f


def _assert_records(prefix: str) -> None:
    for q, rec in B.records(prefix).items():
        assert_printed(rec, COMPUTED[f"{prefix}.{q}"])


def _brute_force_stable(key: str, rhos: np.ndarray) -> np.ndarray:
    """Max real part of the roots of F at each ρ (numpy eigenvalues), < 0 means stable."""
    s = M.SYSTEMS[key]
    phi = np.array([float(c) for c in s.phi])
    psi = np.concatenate([np.zeros(len(s.phi) - len(s.psi)), [float(c) for c in s.psi]])
    return np.array([np.roots(phi + r * psi).real.max() for r in rhos])


def _axis_gap(key: str, rho: float, omega: float) -> float:
    """Relative distance of the root of F(·, ρ) nearest to jω (0 iff jω is a root)."""
    s = M.SYSTEMS[key]
    phi = np.array([float(c) for c in s.phi])
    psi = np.concatenate([np.zeros(len(s.phi) - len(s.psi)), [float(c) for c in s.psi]])
    return float(np.min(np.abs(np.roots(phi + rho * psi) - 1j * omega))) / omega


def _check_intervals_by_scan(key: str, exact_intervals: list[tuple[float, float]],
                             lo: float, hi: float, n: int = 1500, guard: float = 1e-3) -> None:
    """Brute-force scan: stable exactly inside the intervals (points within ``guard``
    relative distance of an endpoint are skipped — there the max real part is ~0)."""
    rhos = np.linspace(lo, hi, n)
    mx = _brute_force_stable(key, rhos)
    ends = [e for iv in exact_intervals for e in iv if math.isfinite(e)]
    for r, m in zip(rhos, mx, strict=True):
        if any(abs(r - e) <= guard * max(1.0, abs(e)) for e in ends):
            continue
        inside = any(a < r < b for a, b in exact_intervals)
        assert (m < 0) == inside, (key, r, m)


# ------------------------------------------------------------------------------ formulas
def test_bendrikov_eq5_matches_elimination() -> None:
    """Eq. (5)'s first three brackets (with a_n for the printed α_n) are the eliminant's c_0,
    c_1, c_2; the eliminant is computed here independently by sympy from Re/Im of F(jω)."""
    for n, m in [(3, 1), (5, 3), (6, 4), (8, 5)]:
        u_phi, v_phi, u_psi, v_psi = M.jomega_parts(n, m)
        t = sp.Poly(sp.expand(u_phi * v_psi - u_psi * v_phi), M.X).all_coeffs()[::-1]
        a, b = M.coefficient_symbols(n, m)

        def A(k: int, a=a) -> sp.Expr:
            return a[k] if 0 <= k < len(a) else 0

        def Bc(k: int, b=b) -> sp.Expr:
            return b[k] if 0 <= k < len(b) else 0

        eq5 = [A(n) * Bc(m - 1) - A(n - 1) * Bc(m),
               -(A(n) * Bc(m - 3) - A(n - 1) * Bc(m - 2) + A(n - 2) * Bc(m - 1)
                 - A(n - 3) * Bc(m)),
               A(n) * Bc(m - 5) - A(n - 1) * Bc(m - 4) + A(n - 2) * Bc(m - 3)
               - A(n - 3) * Bc(m - 2) + A(n - 4) * Bc(m - 1) - A(n - 5) * Bc(m)]
        padded = [*t, 0, 0, 0]
        for i in range(3):
            assert sp.expand(padded[i] - eq5[i]) == 0
        lib = critical_frequency_coefficients(n, m)
        assert [sp.expand(c - d) for c, d in zip(lib, t, strict=True)] == [0] * len(t)


def test_bendrikov_eq9_ci_misprint() -> None:
    """Eq. (9): the corrected c_i equal the eliminant for every class n ≤ 8; the printed ones
    (b index (m+i)−(2i+1)) do not — already for [2;1]."""
    for n in range(1, 9):
        for m in range(0, n + 1):
            lib = critical_frequency_coefficients(n, m)
            for i, c in enumerate(lib):
                assert sp.expand(M.corrected_ci(n, m, i) - c) == 0, (n, m, i)
            # beyond the degree f the corrected formula gives zero (coefficients out of range)
            assert M.corrected_ci(n, m, len(lib)) == 0
    wrong = {(n, m) for n in range(1, 9) for m in range(0, n + 1)
             if any(sp.expand(C.printed_ci(n, m, i) - c) != 0
                    for i, c in enumerate(critical_frequency_coefficients(n, m)))}
    # the printed formula fails for every one of the 44 classes with n ≤ 8 (for m = 0 its b
    # index is always negative, so it gives T ≡ 0)
    assert len(wrong) == 44
    assert all(C.printed_ci(n, 0, i) == 0 for n in range(1, 9) for i in range(4))
    a, b = M.coefficient_symbols(2, 1)
    assert C.printed_ci(2, 1, 0) == sp.expand((a[2] - a[1]) * b[0])


def test_bendrikov_table1() -> None:
    """Table 1 regenerated: every printed f (and h for [n; 0]), the f(n) and h columns; g = m."""
    steps: list[tuple[int, int]] = []
    cells = C.check_table1(progress=lambda done, total: steps.append((done, total)))
    assert steps == [(i, 103) for i in range(1, 104)]   # one step per class of the table
    assert C.check_table1() == cells                       # the callback changes nothing
    assert len(cells) == 103 + 2 * 13
    bad = [c for c in cells if not c.ok]
    assert bad == []
    for n in range(1, 20):
        for m in range(0, min(n, 7) + 1):
            f = M.printed_degree_f(n, m)
            h = M.printed_h(n, m)
            g = f - h
            assert g == (m if m != n else m - 1), (n, m)
            # h = pairs of asymptote directions strictly inside (0°, 90°), both signs of ρ
            if n > m:
                rl = RootLocus([1] * (n + 1), [1] * (m + 1))
                asy = rl.asymptotes()
                first_q = [d for s in (1, -1) for d in asy.degrees(s) if 1e-9 < d < 90 - 1e-9]
                assert len(first_q) == h, (n, m)
    # "for eleven classes an equation of degree 4 is needed, for thirteen of degree 5"
    classes = [(m + k, m) for k in B.TABLE1 for m in range(8) if m + k >= 1
               and not (k == 0 and m == 0)]
    degs = [M.printed_degree_f(n, m) for n, m in classes]
    assert degs.count(4) == 11 and degs.count(5) == 13
    # "five classes with n + m = 3 or 4 have a first-degree T" (Table 2)
    assert sorted(c for c, d in zip(classes, degs, strict=True) if d == 1) == sorted(
        k for k, r in B.PRINTED_ROWS.items() if r.table == 2)


def test_bendrikov_table2_rows() -> None:
    """Table 2: all five rows right (ω_k² and the three kinds of −ρ_k expression)."""
    for key, row in B.PRINTED_ROWS.items():
        if row.table == 2:
            rc = C.check_row(*key)
            assert rc.ok, (key, rc.wrong)


def test_bendrikov_table3_rows() -> None:
    """Table 3: all seven rows right; the row factors (normalisations) as stated."""
    factors = {}
    for key, row in B.PRINTED_ROWS.items():
        if row.table == 3:
            rc = C.check_row(*key)
            assert rc.ok, (key, rc.wrong)
            factors[key] = rc.factor
    # [n; 0] rows are printed for Ψ = 1 (b0 = 1): factor −1/b0 there
    assert factors == {(3, 2): -1, (3, 3): 1, (4, 1): 1, (4, 2): 1, (5, 0): -1, (5, 1): 1,
                       (6, 0): -1}


def test_bendrikov_table4_wrong_entries() -> None:
    """Table 4: exactly the misprinted entries are flagged; the other 5 rows are right."""
    wrong = {key: C.check_row(*key).wrong for key, r in B.PRINTED_ROWS.items() if r.table == 4}
    assert wrong == {(4, 3): [], (4, 4): ["−ρ_k (2)"], (5, 2): ["−ρ_k (2)"], (5, 3): ["E"],
                     (6, 1): ["F", "G"], (6, 2): [], (7, 0): [], (7, 1): ["F", "G", "−ρ_k (1)"],
                     (8, 0): []}


def test_bendrikov_table4_row_misprints_give_false_crossings() -> None:
    """On a concrete system each misprinted coefficient row ([5;3] E, [6;1] F and G, [7;1] F
    and G) gives a "critical frequency" at which no root of F is on the imaginary axis, while
    every root of the derived T is a genuine crossing (nearest root at jω to 1e-9)."""
    for key in [(5, 3), (6, 1), (7, 1)]:
        phi, psi = C.COUNTEREXAMPLES[key]
        res = C.false_crossings(*key, phi, psi)
        assert res.checks, key
        assert all(d > 1e-3 for _, _, d in res.checks), key
        assert res.derived_x
        for x in res.derived_x:
            w = math.sqrt(x)
            _, d = C.axis_distance(phi, psi, w)
            assert d < 1e-9, (key, x, d)
        # and no printed root coincides with a derived one
        for xp in res.printed_x:
            assert all(abs(xp - xd) > 1e-6 for xd in res.derived_x)


def test_bendrikov_table4_rho_misprints() -> None:
    """[4;4] and [5;2] (second fraction) and [7;1] (first fraction): at the true critical
    frequencies the misprinted −ρ_k expression gives a ρ at which no root sits at jω_k; the
    other fraction gives the true ρ_k (root at jω_k to 1e-9)."""
    expect_wrong = {(4, 4): 1, (5, 2): 1, (7, 1): 0}
    for key, bad in expect_wrong.items():
        phi, psi = C.COUNTEREXAMPLES[key]
        checks = C.rho_formula_check(*key, phi, psi)
        assert checks
        for c in checks:
            assert c.distance[bad] > 1e-3
            assert c.distance[1 - bad] < 1e-9
            assert c.printed_rho[1 - bad] == pytest.approx(c.rho, rel=1e-9)


# ------------------------------------------------------------------------------ examples
def test_bendrikov_examples_expand_as_printed() -> None:
    """The factored forms (with p for the OCR's ρ) expand to the printed coefficients."""
    _ = [assert_printed(B.PRINTED[f"ex41.{q}"], COMPUTED[f"ex41.{q}"]) for q in ("a1", "a2", "a3")]
    for q in ("a1", "a2", "a3", "b1", "b2"):
        assert_printed(B.PRINTED[f"ex32.{q}"], COMPUTED[f"ex32.{q}"])
    assert M.SYSTEMS["ex41"].phi == (1, 19, 80, -100, 0)
    assert M.SYSTEMS["ex32"].phi == (1, Fraction(-2, 5), Fraction(18, 25), Fraction(-104, 125))
    assert M.SYSTEMS["ex32"].psi == (1, Fraction(12, 5), Fraction(136, 25))


def test_bendrikov_3_1_expanded_as_printed() -> None:
    """The paper prints the five [3;1] systems only expanded: the 15 coefficients a_1, a_2, a_3
    of Φ (and b_1 of Ψ) of а)–д), computed from the factored forms, equal the printed ones."""
    keys = ("ex31a", "ex31b", "ex31c", "ex31d", "ex31e")
    recs = [(k, q) for k in keys for q in ("a1", "a2", "a3")]
    assert len(recs) == 15
    for k, q in recs + [(k, "b1") for k in keys]:
        assert assert_printed(B.PRINTED[f"{k}.{q}"], COMPUTED[f"{k}.{q}"]).verdict == "reproduced"
        i = int(q[1])
        coeffs = M.SYSTEMS[k].phi if q[0] == "a" else M.SYSTEMS[k].psi
        assert Fraction(B.PRINTED[f"{k}.{q}"].value) == coeffs[i]
    # a corrupted printed value would be caught
    bad = B.PRINTED["ex31a.a2"]
    assert compare(bad, COMPUTED["ex31a.a2"] + 1).verdict == "differs"


@pytest.mark.parametrize("key", sorted(B.STABILITY_CLAIMS))
def test_bendrikov_stability_claims(key: str) -> None:
    """Every printed stability statement against the exact stable set: right for а)–д) and
    [12;0] ("stable for 0 < ρ < ρ_k1"); for [4;1] the printed bound ρ_k2 = 1222 and for [3;2]
    the printed ρ_k2 = 2.666 differ (errata bendrikov-4-1-rho2, bendrikov-3-2-rho2)."""
    c = CT.check_stability_claim(key)
    assert c.ok, c
    assert c.right is (key not in ("ex41", "ex32"))
    if key in ("ex41", "ex32"):
        wrong = [b for b, _, v in c.verdicts if v == "differs"]
        assert wrong == (["upper"] if key == "ex41" else ["lower"])
        errs = {B.PRINTED[f"{key}.rho_k2"].erratum}
        assert errs <= set(errata_by_key(B.ERRATA))


def test_bendrikov_stability_claims_bad_key() -> None:
    with pytest.raises(ValueError, match="key"):
        CT.check_stability_claim("ex99")
    with pytest.raises(TypeError, match="key"):
        CT.check_stability_claim(3)  # type: ignore[arg-type]


def test_bendrikov_tables_2_4_list_every_class_of_their_degree() -> None:
    """Table 2 holds every class with f = 1, Table 3 every class with f = 2 (eq. (12)), Table 4
    every class with f = 3 (eq. (13)) — independently of the closed formula, by the degree of
    the symbolic eliminant."""
    cov = CT.table_coverage()
    assert [cov[t].f for t in (2, 3, 4)] == [1, 2, 3]
    for t in (2, 3, 4):
        assert cov[t].complete, cov[t]
        assert all(M.eliminant_degree(n, m) == cov[t].f for n, m in cov[t].printed)
    assert len(cov[2].printed) == 5          # "systems of five classes, (n + m) = 3 or 4"
    assert {n + m for n, m in cov[3].printed} == {5, 6}
    assert {n + m for n, m in cov[4].printed} == {7, 8}


@pytest.mark.parametrize(("key", "lo", "hi"), [
    ("ex31a", -15, 10), ("ex31e", -5, 8), ("ex12_0", -1e6, 4e7), ("ex41", -300, 2500),
    ("ex32", -2, 8)])
def test_bendrikov_interval_checks(key: str, lo: float, hi: float) -> None:
    """The exact intervals survive exact Routh at ± 1e-6 of each bound and a root scan."""
    c = CT.interval_checks(key, lo, hi, num=600)
    assert c.routh_ok and c.scan_mismatches == 0 and c.ok


def test_bendrikov_interval_checks_detect_a_wrong_interval(monkeypatch: pytest.MonkeyPatch) -> None:
    """If the library's interval were wrong, both checks would say so (the checks can fail)."""
    from rootstab_lib.rootlocus import StabilityInterval

    rl = M.root_locus("ex32")
    monkeypatch.setattr(type(rl), "stability_intervals",
                        lambda self, exact=None: [StabilityInterval(sp.Rational(8, 3), sp.oo)])
    c = CT.interval_checks("ex32", -2, 8, num=400)
    assert not c.routh_ok and c.scan_mismatches > 0
    with pytest.raises(ValueError, match="lo, hi"):
        CT.interval_checks("ex32", 1, 1)
    with pytest.raises(ValueError, match="num"):
        CT.interval_checks("ex32", 0, 1, num=1)


@pytest.mark.parametrize(
    ("key", "interval"),
    [("ex31a", (-10, sp.oo)), ("ex31b", (0, sp.oo)), ("ex31c", (0, sp.oo)),
     ("ex31d", (0, sp.oo)), ("ex31e", (0, 3))],
)
def test_bendrikov_3_1_cases(key: str, interval: tuple) -> None:
    """The five [3;1] systems а)–д): centre of asymptotes, ω_k, ρ_k, stability statements.

    Exact stability interval (by hand: Routh's a1 a2 > a0 a3 is linear in ρ) checked against
    the library, exact Routh at rationals inside/outside, and a brute-force root scan."""
    _assert_records(key)
    iv = M.root_locus(key).stability_intervals()
    assert len(iv) == 1
    assert sp.simplify(iv[0].lower - interval[0]) == 0 and (
        iv[0].upper == interval[1] or sp.simplify(iv[0].upper - interval[1]) == 0)
    lo, hi = Fraction(int(interval[0])), interval[1]
    assert is_hurwitz(_F(key, lo + Fraction(1, 10**6)))
    assert not is_hurwitz(_F(key, lo - Fraction(1, 10**6)))
    assert not is_hurwitz(_F(key, lo))
    if hi != sp.oo:
        assert is_hurwitz(_F(key, int(hi) - Fraction(1, 10**6)))
        assert not is_hurwitz(_F(key, int(hi)))
        assert not is_hurwitz(_F(key, int(hi) + Fraction(1, 10**6)))
    else:
        assert is_hurwitz(_F(key, 10**9))
    # the printed statements: stable for all ρ > 0 (а–г), 0 < ρ < ρ_k (д)
    claim = B.STABILITY_CLAIMS[key]
    if claim.interval is not None:
        c_lo, c_hi = claim.interval
        assert float(iv[0].lower) == c_lo
        if c_hi is None:
            assert iv[0].upper == sp.oo
        else:
            assert_printed(B.PRINTED[f"{key}.{c_hi}"], iv[0].upper_float)
    else:  # а): contains (0, ∞), boundary at the printed ρ_k
        assert iv[0].upper == sp.oo and iv[0].lower < 0
        assert_printed(B.PRINTED[f"{key}.{claim.boundary}"], iv[0].lower_float)
    f_lo = float(interval[0])
    f_hi = 10.0 if interval[1] == sp.oo else float(interval[1])
    _check_intervals_by_scan(key, [(f_lo, math.inf if interval[1] == sp.oo else f_hi)],
                             f_lo - 5, f_hi + 5, n=400)


def test_bendrikov_3_1_zero_at_minus_3_degenerate() -> None:
    """Case г) (zero at −3): T(x) is the nonzero constant −6 — no crossing at all; the
    vertical asymptotes lie on the imaginary axis (centre 0)."""
    rl = M.root_locus("ex31d")
    assert rl.critical_frequency_polynomial() == [-6]
    assert [pt.omega for pt in rl.critical_points()] == [0.0]
    assert rl.asymptotes().centre == 0.0


def test_bendrikov_12_0_eq16() -> None:
    """Eq. (16): 66·T/66 with the exact coefficients of p(p+1)…(p+11); the printed constant
    39816800 is a misprint for 11! = 39916800, and the printed ω_k come from the right one."""
    _ = [assert_printed(B.PRINTED[f"ex12_0.eq16_{q}"], COMPUTED[f"ex12_0.eq16_{q}"])
         for q in ("den", "c4", "c3", "c2", "c1", "c0")]
    assert COMPUTED["ex12_0.eq16_c0"] == -math.factorial(11)
    printed = [66] + [int(B.PRINTED[f"ex12_0.eq16_{q}"].value) for q in ("c4", "c3", "c2", "c1",
                                                                            "c0")]
    w_misprint = np.sqrt(np.sort(np.roots(printed).real))
    # with the misprinted constant ω_k1 would not round to the printed 0.538
    assert compare(B.PRINTED["ex12_0.omega_k1"], float(w_misprint[0])).verdict == "differs"
    assert compare(B.PRINTED["ex12_0.omega_k1"], COMPUTED["ex12_0.omega_k1"]).verdict == \
        "reproduced"


def _mp_reference_12_0() -> list[tuple[mpmath.mpf, mpmath.mpf]]:
    """50-digit reference (independent of the library): V_Φ(x) = 0, ρ = −U_Φ(x)."""
    phi = list(M.SYSTEMS["ex12_0"].phi)
    n = 12
    with mpmath.workdps(50):
        u = [(-1) ** i * phi[n - 2 * i] for i in range(n // 2 + 1)]
        v = [(-1) ** i * phi[n - 2 * i - 1] for i in range((n - 1) // 2 + 1)]
        xs = sorted(r.real for r in mpmath.polyroots(v[::-1], maxsteps=200, extraprec=200))
        return [(mpmath.sqrt(x), -mpmath.polyval(u[::-1], x)) for x in xs]


def test_bendrikov_12_0_critical_points() -> None:
    """[12;0]: the five ω_k and ρ_k (printed 1.969, 8.553 and ρ_k4, ρ_k5 truncated; ω_k5 and
    ρ_k3 — the factor of ten — misprinted), against a 50-digit mpmath reference to 1e-10."""
    _assert_records("ex12_0")
    ref = _mp_reference_12_0()
    pts = [pt for pt in M.root_locus("ex12_0").critical_points() if pt.omega > 0]
    assert len(pts) == 5
    for pt, (w, r) in zip(pts, ref, strict=True):
        assert abs(pt.omega - float(w)) <= 1e-12 * float(w)
        assert abs(pt.rho - float(r)) <= 1e-10 * abs(float(r))
    # the printed ρ_k3 is 10× too small: at the printed value no root is on the axis
    rho3 = float(B.PRINTED["ex12_0.rho_k3"].decimal)
    assert 9.9 < pts[2].rho / rho3 < 10.1
    assert _axis_gap("ex12_0", rho3, pts[2].omega) > 1e-2
    assert _axis_gap("ex12_0", pts[2].rho, pts[2].omega) < 1e-9
    # the printed ω_k5 = 19.976 is not a crossing: T(19.976²) ≠ 0 by far more than round-off
    w5 = float(B.PRINTED["ex12_0.omega_k5"].decimal)
    _, d5 = C.axis_distance(list(M.SYSTEMS["ex12_0"].phi), [1], w5)
    assert d5 > 1e-5
    # signs alternate: ρ > 0 for the 1st, 3rd, 5th crossing (negative feedback)
    assert [pt.rho > 0 for pt in pts] == [True, False, True, False, True]


def test_bendrikov_12_0_asymptotes_and_bracketing() -> None:
    """Fig. 2's bracketing: the asymptotes from a* = −5.5 at 15°, 30°, …, 75° cut the jω axis
    at 5.5 tan φ; the i-th critical frequency lies between the (i−1)-th and i-th cut, and T
    changes sign on each bracket (so each bracket holds exactly one root of the quintic)."""
    _assert_records("ex12_0")
    rl = M.root_locus("ex12_0")
    asy = rl.asymptotes()
    cuts = sorted(abs(asy.centre) * math.tan(math.radians(d))
                  for s in (1, -1) for d in asy.degrees(s) if 0 < d < 89.999)
    edges = [0.0, *cuts]
    t = [float(c) for c in rl.critical_frequency_polynomial()]
    pts = [pt for pt in rl.critical_points() if pt.omega > 0]
    for i, pt in enumerate(pts):
        assert edges[i] < pt.omega < edges[i + 1]
        assert np.polyval(t, edges[i] ** 2) * np.polyval(t, edges[i + 1] ** 2) < 0


def test_bendrikov_12_0_stability_range() -> None:
    """Stable exactly for 0 < ρ < ρ_k1 = 26405544.158…: exact Routh at integers around the
    bounds; the exact bound is an algebraic number matching the 50-digit reference."""
    iv = M.root_locus("ex12_0").stability_intervals()
    assert len(iv) == 1 and iv[0].lower == 0
    ref = _mp_reference_12_0()[0][1]
    with mpmath.workdps(50):
        assert abs(mpmath.mpf(str(sp.N(iv[0].upper, 50))) - ref) < mpmath.mpf(10) ** -35
    k = int(ref)
    assert is_hurwitz(_F("ex12_0", k)) and not is_hurwitz(_F("ex12_0", k + 1))
    assert is_hurwitz(_F("ex12_0", Fraction(1, 10**6)))
    assert not is_hurwitz(_F("ex12_0", Fraction(-1, 10**6)))
    assert count_rhp_roots(_F("ex12_0", k + 1)) == 2
    assert_printed(B.PRINTED["ex12_0.rho_k1"], iv[0].upper_float)


def test_bendrikov_4_1_conditionally_stable() -> None:
    """[4;1] p(p−1)(p+10)² + ρ(p+1): T = x² − 61x + 100, ρ_k = 100 + 19ω_k² (the printed
    formula has the wrong sign), ρ_k2 = 1226.97 (printed 1222); stable exactly for
    (1359 − 19√3321)/2 < ρ < (1359 + 19√3321)/2 — by exact Routh and a root scan."""
    _assert_records("ex41")
    iv = M.root_locus("ex41").stability_intervals()
    lo = (1359 - 19 * sp.sqrt(3321)) / 2
    hi = (1359 + 19 * sp.sqrt(3321)) / 2
    assert len(iv) == 1
    assert abs(sp.N(iv[0].lower - lo, 40)) < 1e-30 and abs(sp.N(iv[0].upper - hi, 40)) < 1e-30
    # Routh by hand: Hurwitz iff ρ > 100 and −ρ² + 1359ρ − 162000 > 0 (and 1620 − ρ > 0)
    r = sp.Symbol("r")
    assert sp.expand((r - 100) * (1620 - r) - 361 * r) == -r ** 2 + 1359 * r - 162000
    assert set(sp.solve(-r ** 2 + 1359 * r - 162000, r)) == {lo, hi}
    for q, expect in [(132, False), (Fraction(13204, 100), True), (1226, True), (1227, False),
                      (500, True), (0, False), (-5, False), (2000, False)]:
        assert is_hurwitz(_F("ex41", q)) is expect, q
    # sign of the printed formula: it gives −ρ_k
    pts = [pt for pt in M.root_locus("ex41").critical_points() if pt.omega > 0]
    for pt in pts:
        assert pt.rho == pytest.approx(100 + 19 * pt.x, rel=1e-12)
        c0 = float(B.PRINTED["ex41.rho_c0"].decimal)
        c1 = float(B.PRINTED["ex41.rho_c1"].decimal)
        assert c0 + c1 * pt.x == pytest.approx(-pt.rho, rel=1e-12)
    # at the printed ρ_k2 = 1222 no root is on the axis (F is still Hurwitz there)
    rho2 = B.PRINTED["ex41.rho_k2"].decimal
    assert is_hurwitz(_F("ex41", Fraction(str(rho2))))
    assert _axis_gap("ex41", float(rho2), pts[1].omega) > 1e-3
    assert _axis_gap("ex41", pts[1].rho, pts[1].omega) < 1e-9
    # both crossings at positive ρ ("ρ_k1, ρ_k2 do not change sign"): conditional stability
    assert all(pt.rho > 0 for pt in pts)
    _check_intervals_by_scan("ex41", [(float(lo), float(hi))], -200, 2000, n=1100)


def test_bendrikov_3_2_double_crossing() -> None:
    """[3;2]: T = x² − 7.12x + 5.9136 (printed 5.9936), roots exactly 0.96 and 6.16, ρ_k1 =
    1/10, ρ_k2 = 34/15 (printed 2.666), ρ(ω=0) = 13/85 (printed 0.152, truncated); stable
    exactly for ρ > 34/15 (exact Routh, root scan).  The row used is Table 3's [3;2] (the paper
    says Table 2)."""
    _assert_records("ex32")
    s = M.SYSTEMS["ex32"]
    rl = M.root_locus("ex32")
    t = rl.critical_frequency_polynomial(monic=True)
    assert t == [1, sp.Rational(-178, 25), sp.Rational(3696, 625)]
    assert sp.Rational(3696, 625) == sp.Rational(59136, 10000)
    # the printed T equals Table 3's row [3;2] evaluated on the system, times −1
    row = C.evaluate_row(3, 2, s.phi, s.psi)
    assert [sp.nsimplify(c) for c in row] == [-c for c in rl.critical_frequency_polynomial()]
    assert B.PRINTED_ROWS[(3, 2)].table == 3 and (3, 2) not in {
        k for k, r in B.PRINTED_ROWS.items() if r.table == 2}
    pts = rl.critical_points()
    assert [pt.omega_exact ** 2 for pt in pts] == [0, sp.Rational(24, 25), sp.Rational(154, 25)]
    assert [pt.rho_exact for pt in pts] == [sp.Rational(13, 85), sp.Rational(1, 10),
                                            sp.Rational(34, 15)]
    iv = rl.stability_intervals()
    assert len(iv) == 1 and iv[0].lower == sp.Rational(34, 15) and iv[0].upper == sp.oo
    assert is_hurwitz(_F("ex32", Fraction(34, 15) + Fraction(1, 10**9)))
    assert not is_hurwitz(_F("ex32", Fraction(34, 15)))
    assert is_hurwitz(_F("ex32", Fraction(5, 2)))  # excluded by the printed ρ_k2 = 2.666
    printed_rho2 = Fraction(B.PRINTED["ex32.rho_k2"].value)
    assert is_hurwitz(_F("ex32", printed_rho2))       # no root on the axis at the printed value
    # the printed constant 5.9936 gives frequencies that are not crossings
    bad_c = float(B.PRINTED["ex32.T_C"].decimal)
    for x_bad in np.roots([1.0, float(t[1]), bad_c]).real:
        # ≥ 1e-4 relative (the misprint moves ω_k2 by ~0.1 %); round-off would give ~1e-15
        assert _axis_gap("ex32", C.axis_distance(s.phi, s.psi, math.sqrt(x_bad))[0],
                         math.sqrt(x_bad)) > 1e-4
    assert count_rhp_roots(_F("ex32", Fraction(12, 100))) == 3
    # the erratum states what the printed constant would give, at 4 decimals: check the text
    w_bad = sorted(math.sqrt(v) for v in np.roots([1.0, float(t[1]), bad_c]).real)
    proof = errata_by_key(B.ERRATA)["bendrikov-3-2-C"].proof
    assert f"would give {w_bad[0]:.4f}, {w_bad[1]:.4f}." in proof
    _check_intervals_by_scan("ex32", [(34 / 15, math.inf)], -2, 8, n=1000)


def test_bendrikov_every_printed_record_is_reproduced() -> None:
    """Every record of PRINTED is computed and has the expected verdict; every 'differs'
    record has an erratum; every erratum names a test of this file that exists."""
    assert set(COMPUTED) == set(B.PRINTED)
    keys = errata_by_key(B.ERRATA)
    for k, rec in B.PRINTED.items():
        assert_printed(rec, COMPUTED[k])
        if rec.expected == "differs":
            assert rec.erratum in keys, k
    here = globals()
    for e in B.ERRATA:
        path, name = e.test.split("::")
        assert path == "tests/test_bendrikov1971_examples.py"
        assert callable(here.get(name)), name
    substantive = [e for e in B.ERRATA if not e.effect.startswith("Typographical")]
    assert len(substantive) == 18
