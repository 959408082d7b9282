"""Tests of rootstab_lib.models.balancing_robot.mechanics (Golubev 2003): §1: the generated equations of motion (mass matrix, accelerations, energy) and f(γ).

Moved from tests/test_models_balancing_robot.py (assertions unchanged), plus the typed results
and the input validation of the package's split.  Paper-named checks of the printed values:
tests/test_golubev2003_examples.py; the widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()


def test_mass_matrix_at_rest_is_linear_kinetic_matrix():
    Mq = br.mass_matrix(P, 0.0, 0.0)
    K = np.array([[P.a_aa, -P.a_ab, P.a_ap], [-P.a_ab, P.a_bb, 0], [P.a_ap, 0, P.a_pp]])
    np.testing.assert_allclose(Mq, K, rtol=1e-14)
    assert np.isclose(np.linalg.det(Mq), P.Delta0, rtol=1e-10)


@given(al=st.floats(-1.5, 1.5), be=st.floats(-2.0, 2.0))
def test_mass_matrix_positive_definite(al, be):
    assert np.all(np.linalg.eigvalsh(br.mass_matrix(P, al, be)) > 0)


@pytest.mark.parametrize("j", [0.01, 1.0, 300.0, 1e6])
def test_f_gamma_extrema_against_brute_scan(j):
    ex = br.f_gamma_extrema(j)
    g = np.concatenate([-np.logspace(-6, 8, 200001), np.logspace(-6, 8, 200001)])
    f = br.f_gamma(g, j)
    assert np.isclose(f.max(), ex.fmax, rtol=1e-6)
    assert np.isclose(f.min(), ex.fmin, rtol=1e-6)
    assert ex.gamma1 < ex.gamma_star < 0 < ex.gamma2 < 0.5
    assert ex.fmax > 1


def test_f_gamma_bad_j():
    with pytest.raises(ValueError, match="j"):
        br.f_gamma(1.0, 0.0)
    with pytest.raises(ValueError, match="j"):
        br.f_gamma_extrema(-1.0)


# --- added with the split: accelerations, typed f(gamma) extrema, validation -------------------

@pytest.mark.parametrize("y, Q", [
    ([0.3, -0.2, 1.0, 0.5, -0.4, 2.0], 0.7), ([0.0, 0.0, 0.0, 0.0, 0.0, 0.0], 0.0),
    ([-1.2, 0.8, 0.0, -2.0, 1.0, -30.0], -3.0),
])
def test_accelerations_solve_the_symbolic_lagrange_equations(y, Q):
    # independent of the lambdified code and of Cramer's rule: the sympy mass matrix and
    # forcing of derivation() at the same point, solved by numpy
    D = br.derivation()
    sub = {D.sym[n]: getattr(P, n) for n in D.sym}
    sub.update(dict(zip(D.q, (y[0], y[1], y[2]), strict=True)))
    sub.update(dict(zip(D.qd, (y[3], y[4], y[5]), strict=True)))
    Mq = np.array(D.mass.subs(sub).evalf(), dtype=float)
    F = np.array(D.forcing.subs(sub).evalf(), dtype=float).ravel() + [0.0, 0.0, Q]
    want = np.linalg.solve(Mq, F)
    # both are double-precision solutions of a well conditioned 3x3 system (cond < 1e4)
    np.testing.assert_allclose(br.accelerations(P, y, Q), want, rtol=1e-10,
                               atol=1e-12 * max(1.0, np.abs(want).max()))


@pytest.mark.parametrize("args, exc, name", [
    ((P, [0.0] * 5), ValueError, "state"), ((P, [np.nan] * 6), ValueError, "state"),
    ((P, "state"), TypeError, "state"), ((P, [0.0] * 6, "1"), TypeError, "Q"),
    ((P, [0.0] * 6, np.inf), ValueError, "Q"), (({"R": 0.05}, [0.0] * 6), TypeError, "params"),
])
def test_accelerations_bad_input(args, exc, name):
    with pytest.raises(exc, match=name):
        br.accelerations(*args)


def test_f_gamma_extrema_is_typed():
    ex = br.f_gamma_extrema(300.0)
    assert isinstance(ex, br.FGammaExtrema)
    assert ex._fields == ("gamma_star", "gamma1", "gamma2", "fmin", "fmax")
    assert ex.gamma_star == -300.0
    # f = 1/(2 gamma) at the extrema, and they are the values of f there
    assert ex.fmin == pytest.approx(br.f_gamma(ex.gamma1, 300.0), rel=1e-12)
    assert ex.fmax == pytest.approx(br.f_gamma(ex.gamma2, 300.0), rel=1e-12)
    with pytest.raises(AttributeError):
        ex.gamma1 = 0.0  # type: ignore[misc]


@pytest.mark.parametrize("func, args, exc, name", [
    (br.f_gamma, (np.nan, 300.0), ValueError, "gamma"),
    (br.f_gamma, ("g", 300.0), TypeError, "gamma"),
    (br.f_gamma_extrema, ("300",), TypeError, "j"),
    (br.f_gamma_extrema, (np.inf,), ValueError, "j"),
    (br.energy, (P, np.nan, 0.0, 0.0, 0.0, 0.0), ValueError, "alpha"),
    (br.energy, (P, 0.0, 0.0, 0.0, 0.0, "x"), TypeError, "phi_dot"),
    (br.mass_matrix, (P, 0.0, None), TypeError, "beta"),
    (br.reduce_trig, ("sin(x)", None), TypeError, "expr"),
    (br.reduce_trig, (1, "x"), TypeError, "x"),
])
def test_mechanics_bad_input(func, args, exc, name):
    with pytest.raises(exc, match=name):
        func(*args)


def test_energy_accepts_arrays():
    E = br.energy(P, np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), np.array([0, 1, 2]))
    assert E.shape == (3,) and E[0] < E[1] < E[2]
