"""Koryukin & Voevoda 2014: every printed formula and number of the worked example, and the
errata.  Each test is named after the item of the paper it reproduces; the printed values
come from :mod:`rootstab_lib.papers.koryukin2014` only.

Tolerances: printed numbers are compared at their printed precision by
:func:`rootstab_lib.papers.assert_printed`; exact identities are compared exactly (sympy);
double-precision quantities computed from a closed form are compared to 1e-12 relative
(a few hundred ulps of the ~10 arithmetic operations involved).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from rootstab_lib.abscissa import abscissa
from rootstab_lib.checks import parse
from rootstab_lib.models import three_mass as tm
from rootstab_lib.papers import assert_printed, compare, errata_by_key
from rootstab_lib.papers.koryukin2014 import ERRATA, FORMULAS, PRINTED


@pytest.fixture(scope="module")
def ex() -> dict:
    return tm.worked_example([1, 1, 1], [1, 1, 1])


@pytest.fixture(scope="module")
def der() -> dict:
    return tm.quadruple_pair_derivation()


def _formula(name: str, **extra: sp.Symbol) -> sp.Expr:
    d = tm.quadruple_pair_derivation()
    _, x, q, z, t, X = d.symbols
    loc = {"x": x, "q": q, "z": z, "t": t, "X": X, **extra}
    return parse(FORMULAS[name], loc)


# ------------------------------------------------------------------ plant and formulas (5)


def test_koryukin_plant_transfer_function_eq_1_to_3() -> None:
    sym = tm.symbolic_plant()
    s = sym.s
    P = sym.p
    sub = sym.p_of_mk
    a_p = parse(FORMULAS["plant_a"], {f"p{i}": P[i] for i in range(5)})
    b_p = parse(FORMULAS["plant_b"], {f"p{i}": P[i] for i in range(5)})
    n1 = 1 / sym.masses[0]
    D_printed = s**6 + a_p * s**4 + b_p * s**2 + P[0] * P[2] * P[1]
    G_printed = (P[2] * P[0] * n1 / D_printed).subs(sub)
    assert sp.simplify(sym.G13 - G_printed) == 0
    assert sp.expand(sym.D - D_printed.subs(sub)) == 0


def test_koryukin_remark1_swapping_masses_keeps_transfer_function() -> None:
    sym = tm.symbolic_plant()
    assert sp.simplify(sym.G13 - sym.G31) == 0


def test_koryukin_plant_is_u1_to_x3_not_x2() -> None:
    """Erratum 'conclusion-second-mass': x2/u1 is not the paper's plant."""
    sym = tm.symbolic_plant()
    s = sym.s
    num12 = sp.Poly(sp.numer(sp.together(sym.G12)), s)
    num13 = sp.Poly(sp.numer(sp.together(sym.G13)), s)
    assert num12.degree() == 2 and num13.degree() == 0


def test_koryukin_closed_loop_polynomial_and_formulas_5() -> None:
    sym = tm.symbolic_plant()
    loc = {str(v): v for v in (*sym.p, *sym.b_coeffs, *sym.c_coeffs, *sym.K_sym,
                               sym.a_sym, sym.b_sym, sym.n1, sym.s)}
    loc.update(a=sym.a_sym, b=sym.b_sym)
    f_printed = parse(FORMULAS["eq5_f"], loc)
    assert sp.expand(f_printed - sym.f) == 0
    for name in ("b0", "b1", "b2", "b3", "c0", "c1", "c2"):
        var = loc[name]
        assert sp.simplify(sym.controller[var] - parse(FORMULAS[f"eq5_{name}"], loc)) == 0, \
            name
    links = [parse(FORMULAS["link1"], loc), parse(FORMULAS["link2"], loc)]
    for mine, printed in zip(sym.links, links, strict=True):
        assert sp.simplify(mine + printed) == 0 or sp.simplify(mine - printed) == 0


def test_koryukin_feedback_sign_is_negative() -> None:
    """f = D_ob D_c + N_ob N_c is the numerator of 1 + G C: negative feedback u = -C y."""
    sym = tm.symbolic_plant()
    s = sym.s
    Dob = s**6 + sym.a_sym * s**4 + sym.b_sym * s**2 + sym.p[0] * sym.p[1] * sym.p[2]
    Nob = sym.p[2] * sym.p[0] * sym.n1
    b, c = sym.b_coeffs, sym.c_coeffs
    Nc = b[0] + b[1] * s + b[2] * s**2 + b[3] * s**3
    Dc = c[0] + c[1] * s + c[2] * s**2 + s**3
    one_plus_GC = sp.together(1 + (Nob / Dob) * (Nc / Dc))
    assert sp.expand(sp.numer(one_plus_GC) - sym.f) == 0


def test_koryukin_links_6() -> None:
    sym = tm.symbolic_plant()
    a, b = sym.a_sym, sym.b_sym
    C = sym.C_sym
    T = 1 - b / a**2
    assert sp.simplify(sym.links_C[0] - (T - C[7] + C[5])) == 0
    assert sp.simplify(sym.links_C[1] - (T * C[8] - C[6] + C[4])) == 0


def test_koryukin_normalised_links_erratum() -> None:
    sym = tm.symbolic_plant()
    a, b = sym.a_sym, sym.b_sym
    loc = {f"C{i}": sym.C_sym[i] for i in range(9)}
    loc.update(a=a, b=b)
    printed1 = parse(FORMULAS["link1_normalised_printed"], loc)
    printed2 = parse(FORMULAS["link2_normalised_printed"], loc)
    assert sp.simplify(sym.links_C[0] - printed1) != 0  # the printed first one is wrong
    assert sp.simplify(sym.links_C[1] - printed2) == 0  # the second is right


def test_koryukin_K_from_C_erratum(ex: dict) -> None:
    K_correct = ex.F * math.sqrt(5) ** np.arange(10)
    K_printed_formula = ex.F / math.sqrt(5) ** np.arange(10)
    assert np.allclose(K_correct[1:], ex.f[1:], rtol=1e-13)
    # the printed formula K_i = C_i / a^((9-i)/2) does not reproduce item 4.19
    assert compare(PRINTED["K7"], K_printed_formula[2]).verdict == "differs"
    assert_printed(PRINTED["K7"], K_correct[2])


@pytest.mark.parametrize("t", [1e-6, 0.05, 0.2, 0.3, 1 / 3 - 1e-6])
def test_koryukin_t_between_0_and_one_third_for_sampled_plants(t: float) -> None:
    """0 < t < 1/3 (the paper's claim, [17, p. 16]) on random plants; the identity
    a² − 3b = ½Σ(ω_i² − ω_j²)² is exact (tm.t_range_identity)."""
    assert tm.t_range_identity() == 0
    rng = np.random.default_rng(int(t * 1e6))
    m = np.exp(rng.uniform(-3, 3, (200, 3)))
    k = np.exp(rng.uniform(-3, 3, (200, 3)))
    ts = np.array([tm.ThreeMassPlant(mi, ki).t for mi, ki in zip(m, k, strict=True)])
    assert np.all(ts > 0) and np.all(ts < 1 / 3)


# ------------------------------------------------------------------------ (7) ... (16)


def test_koryukin_eq7_eq8_links_of_the_quadruple_pair(der: dict) -> None:
    assert sp.expand(der.eq7 - _formula("eq7")) == 0
    assert sp.expand(der.eq8 - _formula("eq8")) == 0


def test_koryukin_eq9_z(der: dict) -> None:
    assert sp.simplify(der.eq9 - _formula("eq9")) == 0
    _, x, q, z, t, X = der.symbols
    assert sp.factor(der.eq7.coeff(z, 1)) == sp.factor(8 * x * (4 * x**2 - 1 + 3 * q))


def test_koryukin_eq10_eq11_determinant(der: dict) -> None:
    assert sp.expand(der.eq10 - _formula("eq10")) == 0
    assert sp.expand(der.O - _formula("eq11")) == 0


def test_koryukin_eq12_complete_square_in_t(der: dict) -> None:
    _, x, q, z, t, X = der.symbols
    O = der.O
    assert sp.degree(O, t) == 2 and sp.degree(O, X) == 4  # erratum: "second degree in X"
    assert sp.expand(O - (_formula("eq12_lhs") - _formula("eq12_rhs"))) == 0
    assert sp.expand(_formula("h1") - der.h1) == 0
    assert sp.expand(_formula("g1") - der.g1) == 0


def test_koryukin_eq14_ninth_root_not_to_the_right(der: dict) -> None:
    _, x, q, z, t, X = der.symbols
    assert sp.expand(der.g2_x - _formula("eq14_x")) == 0
    assert sp.expand(der.g2 - _formula("eq14")) == 0
    assert sp.expand(der.g2 - _formula("eq15")) == 0
    # z - x = -g2 / (8 x h1): with x < 0, h1 > 0, z <= x  <=>  g2 <= 0
    assert sp.simplify(der.eq9 - x + der.g2_x / (8 * x * (4 * x**2 + 3 * q - 1))) == 0


def test_koryukin_eq16_is_one_eighth_of_dO_dq(der: dict) -> None:
    _, x, q, z, t, X = der.symbols
    assert sp.expand(der.Oq - _formula("eq16")) == 0
    assert sp.expand(8 * der.Oq - sp.diff(der.O, q)) == 0


def test_koryukin_item_4_1_r1_and_4_2_e2(der: dict) -> None:
    assert sp.expand(der.r1 - _formula("r1")) == 0
    assert sp.simplify(der.e - _formula("e_factor") * _formula("e2")) == 0


def test_koryukin_item_4_3_denominator_positive() -> None:
    X = np.linspace(1e-6, 1, 50)[:, None]
    t = np.linspace(0, 1 / 3 - 1e-9, 50)[None, :]
    assert np.all(240 * X**2 + 24 * X - 3 * t + 1 > 0)


# ------------------------------------------------------------------------ the worked example


def test_koryukin_example_item2_plant_parameters(ex: dict) -> None:
    assert ex.p == (1, 1, 1, 1, 1)
    assert_printed(PRINTED["a"], ex.a)
    assert_printed(PRINTED["b"], ex.b)
    assert ex.t == sp.Rational(6, 25)
    assert_printed(PRINTED["t"], float(ex.t))


def test_koryukin_item_4_4_e2_at_t_6_25(ex: dict) -> None:
    qc, c = ex.e2_t
    for k, v in zip(range(5, -1, -1), qc, strict=True):
        assert_printed(PRINTED[f"e2_q{k}"], v)
    for k, v in zip(range(6, -1, -1), c, strict=True):
        assert_printed(PRINTED[f"e2_{k}"], v)  # e2_6: 'differs' (erratum 8602 → 86020)
    assert c[0] == 86016.0 and compare(PRINTED["e2_6"], c[0] / 10).verdict != "differs"


def test_koryukin_item_4_5_eq17_q_of_X(ex: dict) -> None:
    factor, num, den = ex.q17
    assert_printed(PRINTED["q17_factor"], factor)
    for k, v in zip(range(6, -1, -1), num, strict=True):
        assert_printed(PRINTED[f"q17_num{k}"], v)
    for k, v in zip(range(5, -1, -1), den, strict=True):
        assert_printed(PRINTED[f"q17_den{k}"], v)
    # (17) gives the same q as e2 = 0
    Xv = ex.X
    assert math.isclose(factor * np.polyval(num, Xv) / np.polyval(den, Xv), ex.q,
                        rel_tol=1e-12)


def test_koryukin_item_4_6_degree_10_polynomial(ex: dict) -> None:
    P = ex.P10
    assert len(P) == 11
    for k, v in zip(range(10, -1, -1), P, strict=True):
        assert_printed(PRINTED[f"P10_{k}"], float(v))
    # the same polynomial is the degree-10 factor of res_q(O, O_q) at t = 6/25
    der = tm.quadruple_pair_derivation()
    _, _, _, _, t, X = der.symbols
    RA = sp.Poly(der.RA.subs(t, sp.Rational(6, 25)), X).primitive()[1]
    assert [abs(int(c)) for c in RA.all_coeffs()] == [abs(c) for c in P]


def test_koryukin_item_4_7_real_roots(ex: dict) -> None:
    r = ex.real_roots
    assert len(r) == 4
    for key, v in zip(("root1", "root2", "root3", "root4"), r, strict=True):
        assert_printed(PRINTED[key], v)  # root4: printed 0.232, 'differs'
    assert_printed(PRINTED["X"], r[3])  # item 4.8 has the right value, 0.0232
    rn = np.sort(np.roots(np.array(ex.P10, dtype=float)))
    real = np.sort(rn[np.abs(rn.imag) < 1e-9].real)
    assert np.allclose(real, r, rtol=1e-9)


def test_koryukin_items_4_8_to_4_13_X_q_y_x_z(ex: dict) -> None:
    for key in ("X", "q", "y", "x", "z"):
        assert_printed(PRINTED[key], getattr(ex, key))
    assert ex.q > ex.X  # item 4.10
    # independent route: Newton on O = O_q = 0 (tm.optimal_normalised)
    o = tm.optimal_normalised(0.24)
    for key in ("X", "q", "x", "y", "z"):
        assert math.isclose(getattr(o, key), getattr(ex, key), rel_tol=1e-10), key
    assert o.case == 2


def test_koryukin_item_4_14_F(ex: dict) -> None:
    F = ex.F
    for k in range(8, -1, -1):
        assert_printed(PRINTED[f"C{k}"], F[9 - k])
    T = 1 - 0.24
    C = F[::-1]
    assert abs(T - C[7] + C[5]) < 1e-14 and abs(T * C[8] - C[6] + C[4]) < 1e-14


def test_koryukin_item_4_17_poles(ex: dict) -> None:
    assert_printed(PRINTED["sqrt_a"], ex.sqrt_a)
    assert_printed(PRINTED["x_s"], ex.x_s)
    assert_printed(PRINTED["y_s"], ex.y_s)  # printed 1.3296: 'differs'
    assert_printed(PRINTED["z_s"], ex.z_s)
    assert abs(ex.y_s - 1.2960) < 5e-5
    assert ex.z_s < ex.x_s  # item 4.18


def test_koryukin_item_4_19_closed_loop_polynomial(ex: dict) -> None:
    f = ex.f
    for m in range(8, -1, -1):
        assert_printed(PRINTED[f"K{m}"], f[9 - m])  # K8, K4: 'differs'
    # the paper's K8 = 3.271 is the rounded C8 times sqrt(5)
    assert compare(PRINTED["K8"], float(PRINTED["C8"].value) * math.sqrt(5)).verdict == \
        "reproduced"
    assert compare(PRINTED["K4"], float(PRINTED["C4"].value) * 5**2.5).verdict == "differs"


def test_koryukin_item_4_20_controller(ex: dict) -> None:
    b3, b2, b1, b0 = ex.controller_num
    one, c2, c1, c0 = ex.controller_den
    for key, v in (("b0", b0), ("b1", b1), ("b2", b2), ("b3", b3), ("c0", c0), ("c1", c1),
                   ("c2", c2)):
        assert_printed(PRINTED[key], v)


def test_koryukin_item_4_21_closed_loop_from_plant_and_controller(ex: dict) -> None:
    """Plant + recovered controller give f (coefficients, not roots: a quadruple pair)."""
    pl = ex.plant
    f = pl.closed_loop(ex.controller_num, ex.controller_den)
    assert np.allclose(f, ex.f, rtol=1e-13, atol=1e-13)
    assert max(abs(v) for v in tm.links_residual(pl, f)) < 1e-12
    # exact reference: the polynomial from the 30-digit roots
    S = sp.Symbol("S")
    x, y, z = (sp.Float(getattr(ex, k), 30) for k in ("x", "y", "z"))
    ref = sp.Poly(sp.expand((S - z) * (S**2 - 2 * x * S + x**2 + y**2) ** 4), S).all_coeffs()
    assert np.allclose([float(c) for c in ref], ex.F, rtol=1e-12, atol=1e-15)


def test_koryukin_printed_4_digit_controller_loses_the_quadruple_pair() -> None:
    """With the printed (rounded) controller the quadruple pair splits ~ eps^(1/4)."""
    pl = tm.ThreeMassPlant([1, 1, 1], [1, 1, 1])
    num = [float(PRINTED[k].value) for k in ("b3", "b2", "b1", "b0")]
    den = [1.0] + [float(PRINTED[k].value) for k in ("c2", "c1", "c0")]
    f = pl.closed_loop(num, den)
    a_printed = float(abscissa(f.tolist(), dps=40))
    a_opt = tm.max_stability_degree([1, 1, 1], [1, 1, 1]).abscissa
    assert a_printed > a_opt + 1e-3  # worse than the optimum by more than 1e-3
    assert a_printed < 0  # but still stable


# ------------------------------------------------------------------ figures and Theorem 2


def test_koryukin_ninth_root_left_below_hyperbola() -> None:
    o = tm.optimal_normalised(0.24)
    fns = tm.oval_functions()
    g2 = float(fns.g2(o.X, o.q, 0.24))
    assert g2 < -0.01 and o.z < o.x
    assert abs(float(fns.O(o.X, o.q, 0.24))) < 1e-12
    assert abs(float(fns.Oq(o.X, o.q, 0.24))) < 1e-12
    # on the oval above the hyperbola (g2 > 0) z > x: the other vertical tangent of the oval
    other = [c for c in tm.candidates(0.24) if c.kind == "A" and c.g2 > 0]
    assert other and all(c.z > -math.sqrt(c.X) for c in other)


def test_koryukin_t0_threshold() -> None:
    t0 = tm.threshold_t0(30)
    assert_printed(PRINTED["t0"], float(t0))
    assert abs(float(t0) - 0.2012637170533) < 1e-12
    # more digits agree (Newton converged): 40-digit and 30-digit values agree to 1e-28
    import mpmath as mp
    with mp.workdps(40):
        assert abs(tm.threshold_t0(40) - t0) < mp.mpf(10) ** -28
    # at t0 the kind-A and kind-B optima coincide
    eps = 1e-7
    lo, hi = tm.optimal_normalised(float(t0) - eps), tm.optimal_normalised(float(t0) + eps)
    assert lo.case == 1 and hi.case == 2 and abs(lo.X - hi.X) < 1e-5


def test_koryukin_theorem2_cases_switch_at_t0() -> None:
    t0 = float(tm.threshold_t0())
    ts = np.concatenate([np.linspace(0.001, 0.333, 60), [t0 - 1e-6, t0 + 1e-6]])
    for tv in ts:
        o = tm.optimal_normalised(float(tv))
        assert o.case == (1 if tv <= t0 else 2), tv
        if o.case == 1:
            assert o.z == o.x
        else:
            assert o.z < o.x


def test_koryukin_fig2_t0_rightmost_point_is_intersection() -> None:
    o = tm.optimal_normalised(0.0)
    assert o.case == 1
    a_tan = [c for c in tm.candidates(0.0) if c.kind == "A"]
    assert all(not c.feasible or c.X < o.X for c in a_tan)


def test_koryukin_errata_are_complete() -> None:
    keys = errata_by_key(ERRATA)
    assert len(ERRATA) >= 12
    for rec in PRINTED.values():
        if rec.expected == "differs":
            assert rec.erratum in keys


def test_koryukin_ninth_root_infinite_on_one_arc_only(der: dict) -> None:
    """Erratum z-infinity-one-side: the oval touches the line h1 = 0 where the bracket S of
    (12) vanishes; there the numerator N of (9) vanishes too (N + S = 32 X h1), and z tends to
    −∞ on the admissible arc (g2 < 0) and to +∞ on the other (g2 > 0)."""
    _, x, q, z, t, X = der.symbols
    S = 112 * X**2 + 48 * X * q - 6 * q**2 - 8 * X + 4 * q + t - 1
    N = sp.cancel(-8 * x * (4 * x**2 + 3 * q - 1) * der.eq9)             # z = -N/(8 x h1)
    N = sp.expand(N.subs(x, -sp.sqrt(X)))
    assert sp.expand(N + S - 32 * X * der.h1) == 0
    pt = {t: 0, X: sp.Rational(1, 28), q: sp.Rational(2, 7)}             # t = 0, exactly
    assert der.h1.subs(pt) == 0 and S.subs(pt) == 0 and der.O.subs(pt) == 0
    for tv in (0.0, 0.1, 0.24, 0.33):
        c = tm.line_contact(tv)
        assert c.g2_right < 0 < c.g2_left
        assert c.z_right < -1e3 and c.z_left > 1e3
        finer = tm.line_contact(tv, rel=1e-6)                             # |z| ~ 1/sqrt(step)
        assert finer.z_right < 5 * c.z_right and finer.z_left > 5 * c.z_left
    assert abs(tm.line_contact(0.0).X - 1 / 28) < 1e-15


def test_koryukin_theorems_1_and_2_are_separate_claims() -> None:
    """Erratum thm1-thm2-same-source: both theorems cite '[18, pp. 48–49, Theorem 9]'; the two
    claims are different and are checked separately.  Theorem 2: the optimum is (15) for
    t <= t0 and (16) for t > t0.  Theorem 1: among all root structures of the links (6), none
    beats the quadruple pair (root-parameterised search, exact abscissae)."""
    t0 = float(tm.threshold_t0())
    assert [tm.optimal_normalised(tv).case for tv in (0.1, t0 - 1e-4, t0 + 1e-4, 0.3)] == \
        [1, 1, 2, 2]
    res = tm.root_search(0.24, n_starts=2, seed=2)
    x = tm.optimal_normalised(0.24).x
    assert min(res.by_structure.values()) >= x - 1e-10 and res.structure == 3
    assert abs(res.abscissa - x) < 1e-10


def test_koryukin_t0_closed_form() -> None:
    """t0 ≈ 0.201 (printed) is a quadratic surd: the root of an irreducible integer quadratic
    found by eliminating q and X from O = O_q = g2 = 0 (resultants), equal to the 30-digit
    Newton solution."""
    import mpmath as mp

    cf = tm.threshold_t0_closed_form()
    assert cf.polynomial.degree() == 2 and cf.polynomial.is_irreducible
    assert sp.simplify(cf.polynomial.as_expr().subs(cf.polynomial.gen, cf.value)) == 0
    with mp.workdps(30):
        assert abs(mp.mpf(str(sp.N(cf.value, 35))) - tm.threshold_t0(30)) < mp.mpf(10) ** -27
    assert_printed(PRINTED["t0"], float(cf.value))
