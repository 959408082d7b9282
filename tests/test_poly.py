"""Tests of rootstab_lib.poly (moved from tests/test_polynomials.py).

Independent routes used as references:

* ``numpy.roots`` (companion-matrix eigenvalues) for root counts of random integer
  polynomials, skipping polynomials with a root within 1e-6 of the imaginary axis (there the
  float route cannot decide the side);
* polynomials *built from known roots* (exact sympy products), whose counts are known by
  construction, including imaginary-axis roots, pairs +-x, quadruples and multiple roots —
  the singular Routh tables;
* the Liénard–Chipart criterion and Orlando's formula for the Hurwitz determinants;
* mpmath at 50 digits for the spectral abscissa.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy
from hypothesis import assume, given
from hypothesis import strategies as st
from scipy.optimize import linear_sum_assignment

from rootstab_lib import poly as P
from rootstab_lib.poly import (
    EPS,
    Coeffs,
    as_coeffs,
    count_imaginary_axis_roots,
    count_rhp_roots,
    hurwitz_determinants,
    hurwitz_matrix,
    is_hurwitz,
    pad,
    poly_from_roots,
    polyadd,
    polymul,
    polyval,
    root_counts,
    root_scale,
    routh_table,
    spectral_abscissa,
    to_sympy_poly,
)

p = sympy.Symbol("p")
k = sympy.Symbol("k")


def coeffs_of(expr) -> list:
    return sympy.Poly(sympy.expand(expr), p).all_coeffs()


def numpy_counts(a) -> tuple[int, int, float]:
    """(rhp count, lhp count, min |Re z|) from numpy.roots."""
    r = np.roots(np.array([float(x) for x in a]))
    return int(np.sum(r.real > 0)), int(np.sum(r.real < 0)), float(np.min(np.abs(r.real)))


# ---------------------------------------------------------------------------------------------
# as_coeffs
# ---------------------------------------------------------------------------------------------
def test_as_coeffs_exact_kinds_stay_exact():
    c = as_coeffs([1, Fraction(1, 3), sympy.Rational(2, 7), np.int64(4)])
    assert c.kind == "rational" and c.exact
    assert c.values == (1, sympy.Rational(1, 3), sympy.Rational(2, 7), 4)
    assert all(isinstance(v, sympy.Rational) for v in c.values)
    assert c.degree == 3
    assert c.to_fractions() == [1, Fraction(1, 3), Fraction(2, 7), 4]
    # numpy integer arrays are exact too
    assert as_coeffs(np.array([1, 2, 3])).kind == "rational"
    # huge integers are not rounded
    big = 10**30 + 1
    assert as_coeffs([1, big]).values[1] == big


def test_as_coeffs_floats_are_floats():
    c = as_coeffs([1, 2.5, 3])
    assert c.kind == "float" and not c.exact
    assert isinstance(c.values, np.ndarray) and c.values.dtype == np.float64
    np.testing.assert_array_equal(c.values, [1.0, 2.5, 3.0])
    assert not c.values.flags.writeable
    assert as_coeffs(np.array([1.0, 2.0], dtype=np.float32)).kind == "float"
    assert as_coeffs([1, sympy.Float(0.5)]).kind == "float"
    # the exact binary value of a float is kept
    assert as_coeffs([1.0, 0.1]).to_fractions()[1] == Fraction(0.1)


def test_as_coeffs_sympy_inputs():
    assert as_coeffs(p**2 + 3 * p + 2).values == (1, 3, 2)
    assert as_coeffs(sympy.Poly(2 * p**3 - 1, p)).values == (2, 0, 0, -1)
    c = as_coeffs(k * p**2 + p + 1, var=p)
    assert c.kind == "symbolic" and c.values == (k, 1, 1)
    c = as_coeffs(sympy.Poly(k * p**2 + p + 1, p, k), var=p)
    assert c.values == (k, 1, 1)
    assert as_coeffs([1, sympy.sqrt(2)]).kind == "symbolic"  # exact irrational
    assert as_coeffs([1, 2 * k, k**2]).kind == "symbolic"
    assert as_coeffs(np.array([1, sympy.Rational(1, 2)], dtype=object)).kind == "rational"


def test_as_coeffs_round_trips():
    c = as_coeffs([2, -3, Fraction(1, 2)])
    assert sympy.expand(c.to_sympy(p) - (2 * p**2 - 3 * p + sympy.Rational(1, 2))) == 0
    np.testing.assert_array_equal(c.to_float(), [2.0, -3.0, 0.5])
    assert as_coeffs(c) is c
    assert as_coeffs(c, name="phi").name == "phi"
    assert to_sympy_poly([1, 0, 2]) == sympy.Poly(p**2 + 2, p, domain="QQ")
    assert to_sympy_poly([1, 2], var=k).gens == (k,)
    assert to_sympy_poly([1.5, 2]).all_coeffs() == [sympy.Float(1.5), sympy.Float(2.0)]
    with pytest.raises(TypeError, match="coeffs: .*needs numeric"):
        as_coeffs([k, 1]).to_float()


BAD_VALUE = [
    ([], "empty"),
    ([0, 1, 2], "leading coefficient must be nonzero"),
    ([0.0, 1.0], "leading coefficient must be nonzero"),
    ([1, float("nan")], "finite"),
    ([1, float("inf")], "finite"),
    ([1.0, -np.inf], "finite"),
    ([1, sympy.nan], "finite"),
    ([1, sympy.oo], "finite"),
    (np.zeros((2, 2)) + 1, "1-D"),
    (np.array(3.0), "1-D"),
    ([0 * k, 1], "leading coefficient must be nonzero"),
    (p**2 + k, "exactly one symbol"),
    (1 / p, "not a polynomial"),
]
BAD_TYPE = [
    ([1, 1 + 2j], "real"),
    (np.array([1, 2j]), "real"),
    ([1, sympy.I], "real"),
    ([True, 1], "bool"),
    (np.array([True, False]), "bool"),
    ("123", "string"),
    ([1, "2"], "string"),
    (None, "None"),
    (5, "expected"),
    ({1, 2}, "expected"),
    ([1, None], "unsupported"),
    (np.array(["a"]), "dtype"),
]


@pytest.mark.parametrize(("bad", "msg"), BAD_VALUE)
def test_as_coeffs_bad_values_name_the_argument(bad, msg):
    with pytest.raises(ValueError, match=rf"^phi(\[\d+\])?: .*{msg}"):
        as_coeffs(bad, name="phi")


@pytest.mark.parametrize(("bad", "msg"), BAD_TYPE)
def test_as_coeffs_bad_types_name_the_argument(bad, msg):
    with pytest.raises(TypeError, match=rf"^phi(\[\d+\])?: .*{msg}"):
        as_coeffs(bad, name="phi")


NUMERIC_FUNCS = [
    is_hurwitz,
    count_rhp_roots,
    count_imaginary_axis_roots,
    root_counts,
    routh_table,
    hurwitz_matrix,
    hurwitz_determinants,
    spectral_abscissa,
    root_scale,
    to_sympy_poly,
]


@pytest.mark.parametrize("func", NUMERIC_FUNCS, ids=lambda f: f.__name__)
@pytest.mark.parametrize(
    ("bad", "exc"),
    [([], ValueError), ([0, 1], ValueError), ([1, math.nan], ValueError),
     ([1, math.inf], ValueError), ("12", TypeError), ([1, 2j], TypeError),
     ([False, 1], TypeError), (None, TypeError), (np.ones((2, 2)), ValueError)],
)
def test_every_public_function_rejects_bad_coeffs(func, bad, exc):
    with pytest.raises(exc, match=r"^coeffs"):
        func(bad)


@pytest.mark.parametrize(
    "func", [is_hurwitz, count_rhp_roots, count_imaginary_axis_roots, root_counts,
             spectral_abscissa, root_scale], ids=lambda f: f.__name__)
def test_numeric_decisions_reject_symbolic_coefficients(func):
    with pytest.raises(TypeError, match=r"^coeffs: .*needs numeric.*\['k'\]"):
        func([1, k, 1])
    with pytest.raises(TypeError, match=r"^coeffs: .*irrational"):
        func([1, sympy.sqrt(2), 1])


@pytest.mark.parametrize("func", [is_hurwitz, count_rhp_roots, root_counts])
@pytest.mark.parametrize(("tol", "exc"), [(-1e-3, ValueError), (math.nan, ValueError),
                                          (math.inf, ValueError), ("1e-9", TypeError),
                                          (True, TypeError)])
def test_bad_tol(func, tol, exc):
    with pytest.raises(exc, match=r"^tol"):
        func([1.0, 2.0, 1.0], tol=tol)


# ---------------------------------------------------------------------------------------------
# Routh table: textbook cases
# ---------------------------------------------------------------------------------------------
def test_routh_textbook_p3_p2_2p_24_two_rhp_roots():
    """p^3 + p^2 + 2p + 24 (the classic example): first column 1, 1, -22, 24."""
    t = routh_table([1, 1, 2, 24])
    assert t.rows == [[1, 2], [1, 24], [-22], [24]]
    assert t.first_column == [1, 1, -22, 24]
    assert t.sign_changes == 2 and t.regular and t.imaginary_axis_roots == 0
    assert count_rhp_roots([1, 1, 2, 24]) == 2
    assert not is_hurwitz([1, 1, 2, 24])
    assert numpy_counts([1, 1, 2, 24])[0] == 2


def test_routh_textbook_zero_pivot_p5_2p4_2p3_4p2_11p_10():
    """p^5+2p^4+2p^3+4p^2+11p+10: zero first element in row p^3 (epsilon method), 2 RHP roots."""
    a = [1, 2, 2, 4, 11, 10]
    t = routh_table(a)
    assert t.zero_pivots == [2] and not t.zero_rows and t.singular
    assert t.rows[2] == [EPS, 6]
    # row p^2: (4 eps - 12)/eps -> -inf, row p^1: 6 - 10 eps/(4 eps - 12) -> 6
    assert sympy.simplify(t.rows[3][0] - (4 * EPS - 12) / EPS) == 0
    assert sympy.limit(t.rows[4][0], EPS, 0, "+") == 6
    assert t.first_column_signs == [1, 1, 1, -1, 1, 1]
    assert t.sign_changes == 2
    assert count_rhp_roots(a) == 2 == numpy_counts(a)[0]
    assert not is_hurwitz(a)


def test_routh_textbook_zero_row_p4_2p3_3p2_2p_2():
    """p^4+2p^3+3p^2+2p+2 = (p^2+1)(p^2+2p+2): row p^1 vanishes, auxiliary 2p^2+2."""
    a = [1, 2, 3, 2, 2]
    t = routh_table(a)
    assert t.zero_rows == [3] and t.symmetric_roots
    assert t.auxiliary == [2 * p**2 + 2]
    assert t.rows[3] == [4]  # d/dp (2p^2 + 2) = 4p
    assert t.sign_changes == 0 and t.imaginary_axis_roots == 2
    assert root_counts(a) == P.RootCounts(left=2, axis=2, right=0)
    assert not is_hurwitz(a)


def test_routh_textbook_p3_p2_p_1_roots_on_imaginary_axis():
    t = routh_table([1, 1, 1, 1])
    assert t.zero_rows == [2] and t.auxiliary == [p**2 + 1]
    assert t.sign_changes == 0 and t.imaginary_axis_roots == 2
    assert count_imaginary_axis_roots([1, 1, 1, 1]) == 2
    assert count_rhp_roots([1, 1, 1, 1]) == 0
    assert not is_hurwitz([1, 1, 1, 1])


def test_routh_nise_example_zero_row_p5_7p4_6p3_42p2_8p_56():
    """p^5+7p^4+6p^3+42p^2+8p+56 = (p+7)(p^2+2)(p^2+4): zero row p^3, four jw roots."""
    a = [1, 7, 6, 42, 8, 56]
    assert sympy.factor(sympy.Poly(a, p).as_expr()) == (p + 7) * (p**2 + 2) * (p**2 + 4)
    t = routh_table(a)
    assert t.zero_rows == [2]
    assert t.auxiliary == [7 * p**4 + 42 * p**2 + 56]
    assert t.sign_changes == 0 and t.imaginary_axis_roots == 4
    assert root_counts(a) == P.RootCounts(left=1, axis=4, right=0)


def test_routh_zero_row_with_pairs_off_the_axis():
    """(p+1)(p^2-4): the auxiliary polynomial p^2-4 has roots +-2: one RHP root, none on jR."""
    a = coeffs_of((p + 1) * (p**2 - 4))
    t = routh_table(a)
    assert t.zero_rows and t.sign_changes == 1 and t.imaginary_axis_roots == 0
    assert root_counts(a) == P.RootCounts(left=2, axis=0, right=1)


def test_routh_repeated_imaginary_roots_two_zero_rows():
    """(p^2+1)^2: two successive zero rows (auxiliaries (p^2+1)^2 and p^2+1)."""
    t = routh_table([1, 0, 2, 0, 1])
    assert t.zero_rows == [1, 3]
    assert t.auxiliary == [p**4 + 2 * p**2 + 1, p**2 + 1]
    assert t.sign_changes == 0 and t.imaginary_axis_roots == 4


@pytest.mark.parametrize(
    ("expr", "right", "axis"),
    [
        # epsilon in the part of the table that belongs to the auxiliary polynomial
        ((p + 1) * (p + 3) * (p**2 - 2) * (p**2 + 1) ** 2, 1, 4),
        # epsilon hides the zero row completely (no exact zero row occurs)
        ((p - 2) ** 2 * (p**2 + 4) * (p**2 - 4 * p + 1) * (p**2 + p + 4) * (p**2 + 4 * p + 1), 4, 2),
        ((p + 3) * (p**2 - 3) ** 2 * (p**2 + 3) ** 2 * (p**2 + 3 * p + 4), 2, 4),
    ],
)
def test_routh_zero_row_hidden_by_epsilon(expr, right, axis):
    """The classical epsilon method miscounts these; the limit-zero-row rule gets them right."""
    a = coeffs_of(expr)
    t = routh_table(a)
    assert t.zero_pivots and t.limit_zero_rows
    assert t.sign_changes == right
    assert t.imaginary_axis_roots == axis
    assert root_counts(a).right == right and root_counts(a).axis == axis


def test_routh_root_at_origin():
    t = routh_table([1, 3, 2, 0])  # p (p+1)(p+2)
    assert t.sign_changes == 0 and t.imaginary_axis_roots == 1
    assert root_counts([1, 3, 2, 0]) == P.RootCounts(left=2, axis=1, right=0)
    assert not is_hurwitz([1, 3, 2, 0])


def test_routh_degree_zero_and_one():
    assert routh_table([5]).rows == [[5]]
    assert is_hurwitz([5]) and root_counts([5]) == P.RootCounts(0, 0, 0)
    assert routh_table([2, 3]).first_column == [2, 3]
    assert is_hurwitz([2, 3]) and not is_hurwitz([2, -3]) and not is_hurwitz([2, 0])
    assert is_hurwitz([-2, -3])  # the overall sign does not matter


def test_routh_float_input_is_computed_on_binary_values():
    t = routh_table([1.0, 1.0, 2.0, 24.0])
    assert t.kind == "float"
    assert t.first_column == [1.0, 1.0, -22.0, 24.0]
    assert all(isinstance(x, float) for x in t.first_column)
    assert t.sign_changes == 2


def test_routh_symbolic_third_order_gain_condition():
    """p^3 + 3p^2 + 3p + 1 + k = (p+1)^3 + k: Hurwitz iff -1 < k < 8."""
    t = routh_table([1, 3, 3, 1 + k])
    assert t.first_column_signs is None and t.sign_changes is None
    assert sympy.simplify(t.first_column[2] - (8 - k) / 3) == 0
    region = sympy.Intersection(
        sympy.solveset(t.first_column[2] > 0, k, sympy.S.Reals),
        sympy.solveset(t.first_column[3] > 0, k, sympy.S.Reals),
    )
    assert region == sympy.Interval.open(-1, 8)
    for kv in [sympy.Rational(-1), sympy.Rational(-99, 100), 0, sympy.Rational(799, 100), 8, 9]:
        assert is_hurwitz([1, 3, 3, 1 + kv]) == (-1 < kv < 8)
    dets = hurwitz_determinants([1, 3, 3, 1 + k])
    assert [sympy.expand(d - e) for d, e in zip(dets, [3, 8 - k, (8 - k) * (k + 1)], strict=True)] == [0, 0, 0]


def test_routh_symbolic_zero_row_detected():
    t = routh_table([1, k, 1, k])  # (p + k)(p^2 + 1): identically zero row p^1
    assert t.zero_rows == [2]
    assert sympy.expand(t.auxiliary[0] - (k * p**2 + k)) == 0


# ---------------------------------------------------------------------------------------------
# Hurwitz determinants
# ---------------------------------------------------------------------------------------------
def test_hurwitz_matrix_layout_and_types():
    H = hurwitz_matrix([1, 2, 3, 4, 5])
    assert H == sympy.Matrix([[2, 4, 0, 0], [1, 3, 5, 0], [0, 2, 4, 0], [0, 1, 3, 5]])
    Hf = hurwitz_matrix([1.0, 2, 3, 4, 5])
    assert isinstance(Hf, np.ndarray)
    np.testing.assert_array_equal(Hf, np.array(H, dtype=float))
    with pytest.raises(ValueError, match="^coeffs: .*degree >= 1"):
        hurwitz_matrix([3])


def test_hurwitz_determinants_relation_to_routh_first_column_textbook():
    a = [1, 1, 2, 24]
    d = hurwitz_determinants(a)
    col = routh_table(a).first_column
    assert d == [1, -22, -528]
    assert col == [1, d[0], d[1] / d[0], d[2] / d[1]]


def test_hurwitz_determinants_float():
    d = hurwitz_determinants([1.0, 1.0, 2.0, 24.0])
    np.testing.assert_allclose(d, [1.0, -22.0, -528.0], rtol=1e-12)  # LU rounding only


def _orlando(roots, a0=1):
    """Orlando's formula: Delta_{n-1} = (-1)^(n(n-1)/2) a0^(n-1) prod_{i<k} (z_i + z_k)."""
    n = len(roots)
    prod = 1
    for i in range(n):
        for j in range(i + 1, n):
            prod *= roots[i] + roots[j]
    return (-1) ** (n * (n - 1) // 2) * a0 ** (n - 1) * prod


# ---------------------------------------------------------------------------------------------
# Float tolerance rule of is_hurwitz
# ---------------------------------------------------------------------------------------------
def test_is_hurwitz_float_tolerance_rule_near_the_boundary():
    """p^2 + d p + 1: roots Re = -d/2, R = root_scale = 2, margin tol*R = 2e-10.

    Declared Hurwitz iff d/2 > 2e-10, i.e. d > 4e-10."""
    assert root_scale([1.0, 1e-9, 1.0]) == 2.0
    # the margin is opt-in since issue 10 (the old default tol = 1e-10 passed explicitly)
    assert is_hurwitz([1.0, 4.2e-10, 1.0], tol=1e-10)
    assert not is_hurwitz([1.0, 3.8e-10, 1.0], tol=1e-10)
    assert is_hurwitz([1.0, 3.8e-10, 1.0])  # default: the binary values decide
    assert is_hurwitz([1.0, 3.8e-10, 1.0], tol=0)  # exact on the binary values
    assert not is_hurwitz([1.0, -1e-300, 1.0], tol=0)
    assert not is_hurwitz([1.0, 0.0, 1.0], tol=0)
    assert is_hurwitz([1.0, 3.8e-10, 1.0], tol=1e-11)
    # rational input with the same margin
    assert not is_hurwitz([1, Fraction(38, 10**11), 1], tol=1e-10)
    assert is_hurwitz([1, Fraction(38, 10**11), 1])


def test_float_coefficients_with_rounded_imaginary_roots_are_marginal():
    """(p+1)(p^2+1) built from float roots: rounding may put +-j on either side; tol says axis."""
    c = poly_from_roots(np.array([-1.0, 1j * 0.3, -1j * 0.3]) * 7.1)
    tol = 1e-10  # the old default margin, opt-in since issue 10
    assert not is_hurwitz(c, tol=tol)
    rc = root_counts(c, tol=tol)
    assert rc.axis == 2 and rc.left == 1 and rc.right == 0 and rc.delta > 0
    assert count_imaginary_axis_roots(c, tol=tol) == 2 and count_rhp_roots(c, tol=tol) == 0
    # the float rule without a margin: +-j cannot be separated from the axis either
    rc0 = root_counts(c)
    assert (rc0.left, rc0.axis, rc0.right, rc0.certified) == (1, 2, 0, False)
    assert not is_hurwitz(c)


def test_root_counts_strip_with_tol():
    # roots -1e-3, +1e-3 (pair), -1, 2 ; R = root_scale
    a = coeffs_of((p**2 - sympy.Rational(1, 10**6)) * (p + 1) * (p - 2))
    assert root_counts(a) == P.RootCounts(2, 0, 2)
    R = root_scale(a)
    wide = root_counts(a, tol=2e-3 / R)  # strip |Re z| <= 2e-3 contains +-1e-3
    assert (wide.left, wide.axis, wide.right) == (1, 2, 1)
    assert math.isclose(wide.delta, 2e-3, rel_tol=1e-12)


# ---------------------------------------------------------------------------------------------
# Spectral abscissa
# ---------------------------------------------------------------------------------------------
def test_spectral_abscissa_simple_and_multiple_roots():
    assert spectral_abscissa([1, 3, 2]) == pytest.approx(-1.0, abs=1e-14)
    assert spectral_abscissa([1, 0, 1]) == pytest.approx(0.0, abs=1e-14)
    # triple root -1: double precision gives eps^(1/3) ~ 6e-6 accuracy (documented)
    a3 = [1, 3, 3, 1]
    assert abs(spectral_abscissa(a3) + 1) < 1e-4
    # with mp_dps and exact input the square-free part is used: full accuracy
    assert spectral_abscissa(a3, mp_dps=30) == -1.0
    assert spectral_abscissa([1, 2, 1, 0, 0], mp_dps=20) == 0.0
    # float input through mpmath
    assert spectral_abscissa([1.0, 3.0, 2.0], mp_dps=30) == pytest.approx(-1.0, abs=1e-15)


def test_spectral_abscissa_against_mpmath_50_digits():
    """G = 1/(p(p+1)...(p+11)) family at a gain: numpy vs 50-digit mpmath reference."""
    den = [1]
    for i in range(12):
        den = polymul(den, [1, i])
    fam = polyadd(den, [10**6])
    with_mp = spectral_abscissa(fam, mp_dps=50)
    import mpmath

    with mpmath.workdps(50):
        ref = max(mpmath.re(r) for r in mpmath.polyroots(
            [mpmath.mpf(int(x)) for x in fam], maxsteps=400, extraprec=200))
    assert abs(with_mp - float(ref)) <= 1e-15 * max(1.0, abs(float(ref)))
    assert abs(spectral_abscissa(fam) - float(ref)) < 1e-9 * 12


def test_spectral_abscissa_bad_input():
    with pytest.raises(ValueError, match="^coeffs: degree must be >= 1"):
        spectral_abscissa([2])
    for bad in [5, 0, 15.5, True, "30"]:
        with pytest.raises(ValueError, match="^mp_dps"):
            spectral_abscissa([1, 2], mp_dps=bad)


# ---------------------------------------------------------------------------------------------
# poly_from_roots
# ---------------------------------------------------------------------------------------------
def test_poly_from_roots_exact_and_float():
    assert poly_from_roots([-1, -2, -3]) == [1, 6, 11, 6]
    assert poly_from_roots([Fraction(1, 2), Fraction(-1, 2)]) == [1, 0, sympy.Rational(-1, 4)]
    I = sympy.I
    assert poly_from_roots([-1 + 2 * I, -1 - 2 * I, 0]) == [1, 2, 5, 0]
    assert poly_from_roots([sympy.sqrt(2), -sympy.sqrt(2)]) == [1, 0, -2]
    assert poly_from_roots([]) == [1]
    f = poly_from_roots(np.array([-1 + 2j, -0.5, -1 - 2j]))
    assert isinstance(f, np.ndarray) and f.dtype == np.float64
    np.testing.assert_allclose(f, [1, 2.5, 6, 2.5], rtol=1e-15)
    # conjugates within tolerance are accepted, result is real
    f = poly_from_roots([1 + 1j, 1 - 1j + 1e-12])
    np.testing.assert_allclose(f, [1, -2, 2], rtol=1e-11)


def test_poly_from_roots_bad_input_names_roots():
    with pytest.raises(ValueError, match="^roots: complex root .* no conjugate"):
        poly_from_roots([1 + 1j, 2])
    with pytest.raises(ValueError, match="^roots: complex roots must come in conjugate pairs"):
        poly_from_roots([1 + sympy.I])
    with pytest.raises(ValueError, match=r"^roots\[1\]: must be finite"):
        poly_from_roots([1.0, math.nan])
    with pytest.raises(ValueError, match=r"^roots\[0\]: must be finite"):
        poly_from_roots([complex(math.inf, 0)])
    with pytest.raises(TypeError, match="^roots"):
        poly_from_roots("12")
    with pytest.raises(TypeError, match="^roots"):
        poly_from_roots(None)
    with pytest.raises(TypeError, match=r"^roots\[0\]"):
        poly_from_roots([True])
    with pytest.raises(TypeError, match=r"^roots\[0\]"):
        poly_from_roots([k])
    with pytest.raises(ValueError, match="^roots: must be 1-D"):
        poly_from_roots(np.ones((2, 2)))
    with pytest.raises(ValueError, match="^tol"):
        poly_from_roots([1.0], tol=-1)


# ---------------------------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------------------------
def test_helpers_keep_exactness():
    assert polymul([1, Fraction(1, 2)], [2, 1]) == [2, 2, sympy.Rational(1, 2)]
    assert polyadd([1, 2, 3], [Fraction(1, 3), 1]) == [1, sympy.Rational(7, 3), 4]
    assert polyadd([1, 2], [-1, -2]) == [0]
    assert polyadd([1, 2], [-1, 0], trim=False) == [0, 2]
    out = polyadd([1.0, 2.0], [1, 1])
    assert isinstance(out, np.ndarray)
    np.testing.assert_array_equal(out, [2.0, 3.0])
    assert polymul([1, k], [1, -k]) == [1, 0, -(k**2)]
    assert pad([1, 2, 3], [Fraction(1, 2)], [1.0])[1] == [0, 0, sympy.Rational(1, 2)]
    np.testing.assert_array_equal(pad([1.0], length=3)[0], [0.0, 0.0, 1.0])
    assert polyval([1, 0, -2], Fraction(3, 2)) == sympy.Rational(1, 4)
    assert polyval([1, k], 2) == 2 + k
    assert polyval([1, 0, 1], 1j) == 0
    np.testing.assert_array_equal(polyval([1, 2], np.array([0.0, 1.0, 2.0])), [2.0, 3.0, 4.0])
    assert polyval([1, 2], 0.5) == 2.5


def test_helpers_bad_input():
    with pytest.raises(ValueError, match=r"^a: empty"):
        polyadd([], [1])
    with pytest.raises(ValueError, match=r"^b\[0\]: .*finite"):
        polymul([1], [math.nan])
    with pytest.raises(TypeError, match=r"^b"):
        polymul([1], "1")
    with pytest.raises(ValueError, match="^length"):
        pad([1, 2, 3], length=2)
    with pytest.raises(ValueError, match="^coeffs"):
        pad()
    with pytest.raises(TypeError, match="^x"):
        polyval([1, 2], "3")
    with pytest.raises(ValueError, match="^x"):
        polyval([1, 2], math.nan)
    with pytest.raises(TypeError, match=r"^coeffs\[1\]"):
        polyval([1, 2j], 1.0)
    with pytest.raises(TypeError, match="^var"):
        to_sympy_poly([1, 2], var="p")


# ---------------------------------------------------------------------------------------------
# Property tests (hypothesis)
# ---------------------------------------------------------------------------------------------
int_polys = st.integers(1, 8).flatmap(
    lambda n: st.tuples(
        st.integers(-6, 6).filter(lambda x: x != 0),
        st.lists(st.integers(-6, 6), min_size=n, max_size=n),
    )
).map(lambda t: [t[0], *t[1]])

# sparse integer polynomials: zero pivots and zero rows are frequent
sparse_polys = st.integers(2, 8).flatmap(
    lambda n: st.tuples(
        st.sampled_from([1, -1, 2]),
        st.lists(st.sampled_from([0, 0, 0, 1, -1, 2, -2]), min_size=n, max_size=n),
    )
).map(lambda t: [t[0], *t[1]])


@given(int_polys)
def test_property_exact_counts_match_numpy_roots(a):
    rhp, lhp, dist = numpy_counts(a)
    assume(dist > 1e-6)
    rc = root_counts(a)
    assert (rc.left, rc.axis, rc.right) == (lhp, 0, rhp)
    t = routh_table(a)
    assert t.sign_changes == rhp
    assert is_hurwitz(a) == (rhp == 0)
    # the float route decides the same (roots are >1e-6 from the axis, margin 1e-10 R)
    af = [float(x) for x in a]
    assert is_hurwitz(af) == (rhp == 0)
    assert count_rhp_roots(af) == rhp


@given(sparse_polys)
def test_property_singular_tables_sign_changes_equal_exact_count(a):
    rc = root_counts(a)
    assert rc.left + rc.axis + rc.right == len(a) - 1
    t = routh_table(a)
    assert t.sign_changes == rc.right
    assert t.imaginary_axis_roots == rc.axis
    assert is_hurwitz(a) == (rc.right == 0 and rc.axis == 0)
    rhp, lhp, dist = numpy_counts(a)
    if dist > 1e-6:
        assert rc.right == rhp and rc.left == lhp and rc.axis == 0


def _factor(kind: int, x: int, y: int):
    """A real factor and its (left, axis, right) counts; x, y in 1..3."""
    return [
        (p, (0, 1, 0)),
        (p + x, (1, 0, 0)),
        (p - x, (0, 0, 1)),
        (p**2 + x, (0, 2, 0)),  # +-j sqrt(x)
        (p**2 - x, (1, 0, 1)),  # +-sqrt(x): symmetric pair off the axis
        (p**2 + y * p + x, (2, 0, 0)),
        (p**2 - y * p + x, (0, 0, 2)),
        ((p**2 + y * p + x) * (p**2 - y * p + x), (2, 0, 2)),  # quadruple +-a +- jb
    ][kind]


factor_lists = st.lists(
    st.tuples(st.integers(0, 7), st.integers(1, 3), st.integers(1, 3), st.sampled_from([1, 1, 2])),
    min_size=1,
    max_size=4,
)


@given(factor_lists, st.sampled_from([1, -1, 3]))
def test_property_polynomials_from_known_roots(factors, scale):
    expr = sympy.Integer(scale)
    left = axis = right = 0
    for kind, x, y, mult in factors:
        f, (l_, a_, r_) = _factor(kind, x, y)
        expr *= f**mult
        left, axis, right = left + l_ * mult, axis + a_ * mult, right + r_ * mult
    a = coeffs_of(expr)
    assume(len(a) - 1 <= 12)
    assert root_counts(a) == P.RootCounts(left, axis, right)
    t = routh_table(a)
    assert t.sign_changes == right
    assert t.imaginary_axis_roots == axis
    assert is_hurwitz(a) == (axis == 0 and right == 0)


@given(int_polys)
def test_property_hurwitz_determinants_and_routh_column(a):
    n = len(a) - 1
    s = 1 if a[0] > 0 else -1
    b = [s * x for x in a]  # a0 > 0 normalisation of the Hurwitz criterion
    d = hurwitz_determinants(b)
    hur = is_hurwitz(a)
    assert hur == all(x > 0 for x in d)
    # Liénard–Chipart: positive coefficients and Delta_{n-1}, Delta_{n-3}, ... > 0
    lc = all(x > 0 for x in b) and all(d[i - 1] > 0 for i in range(n - 1, 0, -2))
    assert hur == lc
    t = routh_table(b)
    if t.regular:
        expected = [b[0], d[0]] + [d[i] / d[i - 1] for i in range(1, n)]
        assert t.first_column == expected[: n + 1]
    assert d[-1] == b[-1] * (d[-2] if n >= 2 else 1)


@given(
    st.lists(
        st.tuples(st.integers(-5, 5), st.integers(0, 4)), min_size=1, max_size=4
    )
)
def test_property_orlando_formula(pairs):
    roots = []
    for re, im in pairs:
        if im == 0:
            roots.append(sympy.Rational(re, 2))
        else:
            roots += [sympy.Rational(re, 2) + im * sympy.I, sympy.Rational(re, 2) - im * sympy.I]
    a = poly_from_roots(roots)
    n = len(a) - 1
    assume(n >= 2)
    d = hurwitz_determinants(a)
    assert sympy.simplify(d[n - 2] - _orlando(roots)) == 0


finite_re = st.floats(-4, 4).filter(lambda x: abs(x) > 0.05)


@given(
    st.lists(finite_re, min_size=0, max_size=4),
    st.lists(st.tuples(finite_re, st.floats(0.1, 4)), min_size=0, max_size=2),
)
def test_property_float_polynomials_from_random_roots(real_roots, pairs):
    roots = [complex(r) for r in real_roots]
    for re, im in pairs:
        roots += [complex(re, im), complex(re, -im)]
    assume(roots)
    c = poly_from_roots(np.array(roots))
    assert isinstance(c, np.ndarray) and c[0] == 1.0
    rhp = sum(1 for z in roots if z.real > 0)
    assert is_hurwitz(c) == (rhp == 0)
    assert count_rhp_roots(c) == rhp
    assert count_imaginary_axis_roots(c) == 0
    alpha = max(z.real for z in roots)
    # simple or near-multiple roots: eps^(1/m) with m <= 6 and |z| <= 6
    assert abs(spectral_abscissa(c) - alpha) < 0.05
    # reconstruct: numpy's roots of c reproduce the given roots as a multiset (to rounding)
    computed, given_ = np.roots(c), np.array(roots)
    cost = np.abs(computed[:, None] - given_[None, :])
    rows, cols = linear_sum_assignment(cost)
    assert cost[rows, cols].max() < 0.05


@given(int_polys, int_polys, st.fractions(-5, 5, max_denominator=7))
def test_property_helpers_exact_identities(a, b, x):
    assert polyval(polymul(a, b), x) == polyval(a, x) * polyval(b, x)
    assert polyval(polyadd(a, b), x) == polyval(a, x) + polyval(b, x)
    fa = as_coeffs(a).to_sympy(p)
    assert polyval(a, x) == fa.subs(p, sympy.Rational(x.numerator, x.denominator))
    pa, pb = pad(a, b)
    assert len(pa) == len(pb) == max(len(a), len(b))


@given(int_polys, st.fractions(-3, 3, max_denominator=5))
def test_property_taylor_shift_moves_roots(a, h):
    """f(p + h) has the roots z - h (exact check through the counts of a shifted root set)."""
    shifted = P.coeffs._taylor_shift_fractions([Fraction(x) for x in a], h)
    ps = sympy.Poly(a, p).as_expr().subs(p, p + sympy.Rational(h.numerator, h.denominator))
    assert [sympy.Rational(s.numerator, s.denominator) for s in shifted] == coeffs_of(ps)


def test_coeffs_dataclass_is_frozen():
    c = as_coeffs([1, 2])
    with pytest.raises(AttributeError):
        c.kind = "float"  # type: ignore[misc]
    assert isinstance(c, Coeffs) and len(c) == 2 and list(c) == [1, 2]
    assert "rational" in repr(c)


@given(int_polys)
def test_property_hurwitz_determinants_fast_path_equals_sympy_det(a):
    H = sympy.Matrix(hurwitz_matrix(a))
    n = len(a) - 1
    assert hurwitz_determinants(a) == [H[:i, :i].det(method="berkowitz") for i in range(1, n + 1)]


def test_routh_float_input_with_zero_pivot_keeps_epsilon_rows_exact():
    t = routh_table([1.0, 2.0, 2.0, 4.0, 11.0, 10.0])
    assert t.kind == "float" and t.zero_pivots == [2] and t.sign_changes == 2
    assert t.rows[0] == [1.0, 2.0, 11.0] and isinstance(t.rows[0][0], float)
    assert t.rows[3][0].free_symbols == {EPS}


def test_module_doctests_pass():
    """The docstring examples are part of the documentation; run them here too."""
    import doctest

    attempted = 0
    for mod in (P, P.coeffs, P.routh, P.counts, P.roots):
        res = doctest.testmod(mod, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        assert res.failed == 0
        attempted += res.attempted
    assert attempted > 30


@given(int_polys, st.fractions(Fraction(1, 5), 5, max_denominator=6), st.sampled_from([1, -2, 3]))
def test_property_counts_are_invariant_under_scalings_and_swap_under_reflection(a, lam, c):
    """f(lam p) (roots z/lam, lam > 0) and c f(p) keep the counts; f(-p) swaps left and right."""
    n = len(a) - 1
    rc = root_counts(a)
    lam_q = sympy.Rational(lam.numerator, lam.denominator)
    scaled = [c * x * lam_q ** (n - i) for i, x in enumerate(a)]
    assert root_counts(scaled) == rc
    assert is_hurwitz(scaled) == is_hurwitz(a)
    reflected = [x * (-1) ** (n - i) for i, x in enumerate(a)]
    rr = root_counts(reflected)
    assert (rr.left, rr.axis, rr.right) == (rc.right, rc.axis, rc.left)
    assert routh_table(reflected).sign_changes == rc.left


def test_hurwitz_determinants_third_order_vyshnegradsky():
    """a0 p^3 + a1 p^2 + a2 p + a3: Delta_2 = a1 a2 - a0 a3 (Vyshnegradsky's condition)."""
    a0, a1, a2, a3 = sympy.symbols("a0:4", positive=True)
    d = hurwitz_determinants([a0, a1, a2, a3])
    assert d[0] == a1
    assert sympy.expand(d[1] - (a1 * a2 - a0 * a3)) == 0
    assert sympy.expand(d[2] - a3 * (a1 * a2 - a0 * a3)) == 0
    col = routh_table([a0, a1, a2, a3]).first_column
    assert sympy.simplify(col[2] - d[1] / d[0]) == 0


def test_routh_symbolic_zero_pivot_uses_epsilon():
    t = routh_table([1, 0, k, 1])  # p^3 + k p + 1: a1 = 0
    assert t.zero_pivots == [1]
    assert t.rows[1][0] == EPS
    assert sympy.limit(t.rows[2][0], EPS, 0, "+") == -sympy.oo
    # at a numeric k the numeric table agrees with the symbolic one
    tk = routh_table([1, 0, 2, 1])
    assert [sympy.simplify(x.subs(k, 2) - y) for x, y in
            zip(t.first_column, tk.first_column, strict=True)] == [0, 0, 0, 0]
