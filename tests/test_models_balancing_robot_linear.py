"""Tests of rootstab_lib.models.balancing_robot.linear (Golubev 2003): §2–§3: the linear model (vs a finite-difference Jacobian of the generated nonlinear equations), the paper's coefficients, the gains κ (vs Ackermann).

Moved from tests/test_models_balancing_robot.py (assertions unchanged), plus the typed results
and the input validation of the package's split.  Paper-named checks of the printed values:
tests/test_golubev2003_examples.py; the widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib import placement
from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()


def _rhs_numeric(p, y, u):
    """Accelerations of the generated equations at state y with voltage u (for Jacobians)."""
    return br.accelerations(p, y, p.c1 * u - p.c2 * y[5])


def test_linear_model_is_jacobian_of_nonlinear_equations():
    A, B = br.linear_model(P, "voltage")
    h = 1e-6
    idx = [0, 1, 3, 4, 5]  # alpha, beta, alpha_d, beta_d, phi_d in the 6-state vector
    J = np.zeros((5, 5))
    for j, i in enumerate(idx):
        e = np.zeros(6)
        e[i] = h
        J[2:, j] = (_rhs_numeric(P, e, 0.0) - _rhs_numeric(P, -e, 0.0)) / (2 * h)
    J[0, 2] = J[1, 3] = 1.0
    Bn = (_rhs_numeric(P, np.zeros(6), 1.0) - _rhs_numeric(P, np.zeros(6), -1.0)) / 2
    # central differences: error O(h^2) relative, far below 1e-6
    np.testing.assert_allclose(J, A, rtol=1e-6, atol=1e-6 * np.abs(A).max())
    np.testing.assert_allclose(Bn, B[2:, 0], rtol=1e-9)


def test_linear_model_ubar_matches_paper_coefficients():
    A, B = br.linear_model(P, "ubar")
    co = br.coefficients(P)
    assert np.isclose(A[2, 0], co.a31) and np.isclose(A[3, 0], co.a41)
    assert np.isclose(A[4, 0], co.a51) and np.isclose(A[4, 1], co.a52)
    np.testing.assert_allclose(B[2:, 0], [co.b3, co.b4, co.b5], rtol=1e-12)
    with pytest.raises(ValueError, match="input"):
        br.linear_model(P, "torque")


def test_open_loop_exponents():
    # Q = 0 (no voltage and no back-EMF): exponents 0, ±i sqrt(-mu1), ±sqrt(mu2) of §2.
    # (The matrix of (3.1) with ubar = 0 is *not* the free system: ubar = 0 is a control.)
    A, _ = br.linear_model(P.replace(c2=0.0), "voltage")
    ev = np.sort_complex(np.linalg.eigvals(A))
    mu1, mu2 = br.mu_roots(P)
    want = np.sort_complex(np.array([-math.sqrt(mu2), 0, 1j * math.sqrt(-mu1),
                                     -1j * math.sqrt(-mu1), math.sqrt(mu2)]))
    key = np.lexsort((np.round(ev.imag, 6), np.round(ev.real, 6)))
    keyw = np.lexsort((np.round(want.imag, 6), np.round(want.real, 6)))
    np.testing.assert_allclose(ev[key], want[keyw], atol=1e-9)


@given(base=st.floats(0.5, 20.0), spacing=st.floats(0.0, 0.5))
def test_kappa_gains_equal_ackermann(base, spacing):
    poles = -base * (1 + spacing * np.arange(5))
    A, B = br.linear_model(P, "ubar")
    with np.errstate(all="ignore"):
        import warnings
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", placement.PlacementConditioningWarning)
            K = placement.place(A, B, poles)
    kap = br.kappa_gains(P, poles)
    np.testing.assert_allclose(kap, -K[0], rtol=1e-6, atol=1e-9 * np.abs(kap).max())


# --- added with the split: the typed coefficients --------------------------------------------

def test_coefficients_are_a_frozen_dataclass_with_the_papers_names():
    import dataclasses
    co = br.coefficients(P)
    assert isinstance(co, br.Coefficients)
    names = [f.name for f in dataclasses.fields(co)]
    assert names == ("b c d e kappa a_aa a_ab a_bb a_pp a_ap Delta Delta0 zc zc_bar "
                     "a31 a41 a51 a52 b3 b4 b5 c13 c14 c15 c20 c34 c35 c55 "
                     "d10 d12 d14 d24 d35 d45 d55 A B C").split()
    for n in ("b", "c", "kappa", "Delta0", "zc_bar"):
        assert getattr(co, n) == getattr(P, n)
    with pytest.raises(dataclasses.FrozenInstanceError):
        co.A = 0.0  # type: ignore[misc]


def test_det_of_controllability_matrix_is_the_papers_formula():
    # the formula printed after (3.1) (the notebook prints both)
    co = br.coefficients(P)
    A, B = br.linear_model(P, "ubar")
    U = placement.controllability_matrix(A, B)
    want = -co.b3 ** 2 * co.a52 * (co.b3 * co.a41 - co.b4 * co.a31) ** 3
    # det of a 5x5 with entries spanning ~1e4: round-off ~1e-10 relative
    assert np.linalg.det(U) == pytest.approx(want, rel=1e-8)


@pytest.mark.parametrize("poles, exc", [
    ([-1.0] * 6, ValueError), ([1 + 1j, -1.0, -2.0, -3.0, -4.0], ValueError),
    ([None] * 5, TypeError), (iter([-1.0] * 5), None),
])
def test_char_poly_coeffs_validation(poles, exc):
    if exc is None:
        np.testing.assert_allclose(br.char_poly_coeffs(poles), [5, 10, 10, 5, 1])
        return
    with pytest.raises(exc, match="poles"):
        br.char_poly_coeffs(poles)
