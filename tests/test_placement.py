"""Tests of rootstab_lib.placement: controllability and Ackermann pole placement.

Independent routes: python-control (``place_acker``; ``place`` for distinct poles), exact sympy
arithmetic, and the eigenvalues / characteristic polynomial of the closed loop.
"""

from __future__ import annotations

import warnings

import control
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.placement import (
    PlacementConditioningWarning,
    closed_loop_check,
    closed_loop_eigenvalues,
    controllability_matrix,
    is_controllable,
    place,
)


def test_controllability_matrix_double_integrator():
    U = controllability_matrix([[0, 1], [0, 0]], [0, 1])
    assert np.array_equal(U, [[0.0, 1.0], [1.0, 0.0]])


def test_controllability_matrix_matches_control_ctrb():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(5, 5))
    B = rng.normal(size=(5, 1))
    np.testing.assert_allclose(controllability_matrix(A, B), control.ctrb(A, B), rtol=1e-12)


def test_controllability_exact_sympy():
    A = sp.Matrix([[0, 1], [2, 0]])
    assert controllability_matrix(A, sp.Matrix([0, 1])) == sp.Matrix([[0, 1], [1, 0]])
    assert is_controllable(A, sp.Matrix([0, 1]))
    assert not is_controllable(sp.eye(2), sp.Matrix([1, 1]))


def test_is_controllable_cases():
    assert is_controllable([[0, 1], [-2, -3]], [0, 1])
    assert not is_controllable([[1, 0], [0, 1]], [1, 1])      # one input, two equal modes
    assert not is_controllable([[1, 0], [0, 2]], [1, 0])      # second mode untouched
    # badly scaled but controllable: column scaling keeps it controllable
    assert is_controllable([[0, 1e6], [0, 0]], [0, 1e-6])


def test_place_double_pole_exact_and_float():
    A = np.array([[0.0, 1.0], [2.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    K = place(A, B, [-1.0, -1.0])
    np.testing.assert_allclose(K, [[3.0, 2.0]], rtol=1e-14)
    Ke = place(sp.Matrix(A.astype(int)), sp.Matrix([0, 1]), [-1, -1])
    assert Ke == sp.Matrix([[3, 2]])
    # closed-loop characteristic polynomial is exactly (s+1)^2
    Acl = sp.Matrix([[0, 1], [2, 0]]) - sp.Matrix([0, 1]) * Ke
    s = sp.Symbol("s")
    assert sp.expand(Acl.charpoly(s).as_expr() - (s + 1) ** 2) == 0


def test_place_repeated_poles_where_control_place_refuses():
    A = np.array([[0, 1, 0], [0, 0, 1], [1, -2, 3.0]])
    B = np.array([[0.0], [0.0], [1.0]])
    poles = [-2.0, -2.0, -2.0]
    with pytest.raises(ValueError):
        control.place(A, B, poles)
    K = place(A, B, poles)
    np.testing.assert_allclose(K[0], np.ravel(control.place_acker(A, B, poles)), rtol=1e-12)
    r = closed_loop_check(A, B, K, poles)
    assert r.poly_rel_err < 1e-12
    # a triple pole is only found to ~eps^(1/3) by an eigenvalue solver
    assert r.eig_max_err < 1e-4


def test_place_complex_pair():
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B = np.array([[0.0], [1.0]])
    K = place(A, B, [-1 + 2j, -1 - 2j])
    np.testing.assert_allclose(K, [[5.0, 2.0]], rtol=1e-14)
    with pytest.raises(ValueError, match="conjugate"):
        place(A, B, [-1 + 2j, -1 + 2j])


@given(n=st.integers(2, 6), seed=st.integers(0, 10_000),
       mult=st.integers(1, 3))
def test_place_random_systems_against_control_and_eigenvalues(n, seed, mult):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(n, n))
    B = rng.normal(size=(n, 1))
    base = -rng.uniform(0.5, 3.0, size=n)
    base[:min(mult, n)] = base[0]                       # a pole of multiplicity `mult`
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PlacementConditioningWarning)
        K = place(A, B, base)
    Ka = np.ravel(control.place_acker(A, B, base))
    scale = np.linalg.norm(Ka)
    cond = np.linalg.cond(controllability_matrix(A, B))
    # both are Ackermann; they differ only by round-off, amplified by cond(U)
    assert np.linalg.norm(K[0] - Ka) <= 1e-12 * cond * max(scale, 1.0)
    r = closed_loop_check(A, B, K, base)
    # the closed-loop coefficients inherit K's error (eps·cond(U)·|K|) through B: relative to
    # the polynomial, eps·cond(U)·max(1, |K||B|/|A|); the worst factor over 4,300 random
    # systems (n ≤ 6, multiplicity ≤ 3) was 90, so 1e3 leaves an order of magnitude
    bound = 1e3 * np.finfo(float).eps * cond * max(
        1.0, np.linalg.norm(K) * np.linalg.norm(B) / max(np.linalg.norm(A), 1.0))
    assert r.poly_rel_err <= bound, (r.poly_rel_err, bound)


def test_place_distinct_poles_match_control_place():
    rng = np.random.default_rng(3)
    A = rng.normal(size=(4, 4))
    B = rng.normal(size=(4, 1))
    poles = [-1.0, -2.0, -3.0, -4.0]
    np.testing.assert_allclose(place(A, B, poles), control.place(A, B, poles), rtol=1e-8)
    ev = closed_loop_eigenvalues(A, B, place(A, B, poles))
    np.testing.assert_allclose(ev.real, [-4, -3, -2, -1], atol=1e-9)


def test_place_conditioning_warning():
    # a chain of integrators with a tiny coupling: the controllability matrix is near-singular
    eps = 1e-6
    A = np.diag([eps, eps], k=1)
    B = np.array([[0.0], [0.0], [1.0]])
    with pytest.warns(PlacementConditioningWarning, match="condition number"):
        place(A, B, [-1.0, -1.0, -1.0])


def test_place_not_controllable():
    with pytest.raises(ValueError, match="not controllable"):
        place(np.eye(2), [1.0, 1.0], [-1.0, -2.0])
    with pytest.raises(ValueError, match="not controllable"):
        place(sp.eye(2), sp.Matrix([1, 1]), [-1, -2])


@pytest.mark.parametrize("A, B, poles, exc, msg", [
    ([[0, 1], [0, 0]], [0, 1], [-1.0], ValueError, "poles"),
    ([[0, 1], [0, 0]], [0, 1], [-1.0, np.nan], ValueError, "poles"),
    ([[0, 1], [0, np.inf]], [0, 1], [-1.0, -2.0], ValueError, "A"),
    ([[0, 1], [0, 0]], [0, np.nan], [-1.0, -2.0], ValueError, "B"),
    ([[0, 1, 2]], [0, 1], [-1.0, -2.0], ValueError, "A"),
    ([[0, 1], [0, 0]], [[0, 1], [1, 0]], [-1.0, -2.0], ValueError, "B"),
    ([], [0, 1], [-1.0, -2.0], ValueError, "A"),
    ("A", [0, 1], [-1.0, -2.0], TypeError, "A"),
    ([[0, 1], [0, 0]], [0, 1], "poles", TypeError, "poles"),
    ([[0, 1], [0, 0]], [0, 1], 3.0, TypeError, "poles"),
])
def test_place_bad_input(A, B, poles, exc, msg):
    with pytest.raises(exc, match=msg):
        place(A, B, poles)


def test_place_bad_cond_warn_and_rtol():
    with pytest.raises(ValueError, match="cond_warn"):
        place([[0, 1], [0, 0]], [0, 1], [-1.0, -2.0], cond_warn=0.5)
    with pytest.raises(ValueError, match="rtol"):
        is_controllable([[0, 1], [0, 0]], [0, 1], rtol=2.0)


def test_closed_loop_eigenvalues_bad_K():
    with pytest.raises(ValueError, match="K"):
        closed_loop_eigenvalues([[0, 1], [0, 0]], [0, 1], [[1.0, 2.0, 3.0]])
    with pytest.raises(ValueError, match="K"):
        closed_loop_eigenvalues([[0, 1], [0, 0]], [0, 1], [[1.0, np.nan]])
    with pytest.raises(ValueError, match="poles"):
        closed_loop_check([[0, 1], [0, 0]], [0, 1], [[1.0, 2.0]], [-1.0])
