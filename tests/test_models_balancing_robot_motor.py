"""Tests of rootstab_lib.models.balancing_robot.motor (Golubev 2003): §4: the voltage gains (4.4) (vs python-control and generic placement) and the k4 = 0 design.

Moved from tests/test_models_balancing_robot.py (assertions unchanged), plus the typed results
and the input validation of the package's split.  Paper-named checks of the printed values:
tests/test_golubev2003_examples.py; the widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import control
import numpy as np
import pytest

from rootstab_lib import placement
from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()
SET2 = [-1.0, -1.01, -1.02, -1.03, -1.04]
BAR1 = [-15.0, -16.0, -17.0, -18.0, -19.0]


@pytest.mark.parametrize("poles", [SET2, [-2.0] * 5, [-3.0, -3.0, -4.0, -4.0, -5.0]])
def test_voltage_gains_place_the_poles(poles):
    A, B = br.linear_model(P, "voltage")
    k = br.voltage_gains(P, poles)
    r = placement.closed_loop_check(A, B, -k.reshape(1, 5), poles)
    assert r.poly_rel_err < 1e-8
    Ka = np.ravel(control.place_acker(A, B, poles))
    np.testing.assert_allclose(-Ka, k, rtol=1e-7)


def test_chi_makes_k4_zero_and_requires_criterion_4_6():
    x, poles, k = br.gains_k4_zero(P, BAR1)
    assert abs(k[3]) < 1e-9 * np.abs(k).max()
    np.testing.assert_allclose(poles, x * np.array(BAR1))
    low = P.replace(l=0.1, a=0.1)  # a short robot: z'_c < bar z'_c
    assert low.zc < low.zc_bar
    with pytest.raises(ValueError, match="4.6"):
        br.chi(low, BAR1)


@pytest.mark.parametrize("poles, exc", [
    ([-1.0] * 4, ValueError), ([-1.0, -2.0, -3.0, -4.0, float("nan")], ValueError),
    ("poles", TypeError), (None, TypeError),
])
def test_gains_bad_poles(poles, exc):
    with pytest.raises(exc, match="poles"):
        br.voltage_gains(P, poles)


def test_chi_rejects_unstable_bar_poles():
    with pytest.raises(ValueError, match="poles_bar"):
        br.chi(P, [1.0, 2.0, 3.0, 4.0, 5.0])


def test_k4_zero_poles_do_not_depend_on_the_scale_of_bar_lambda():
    # a_k(s*lam) = s^k a_k(lam) => chi ~ 1/s: the k4 = 0 design depends only on the shape
    shape = np.array([-1.0, -1.1, -1.2, -1.3, -1.4])
    _, p1, k1 = br.gains_k4_zero(P, shape)
    _, p7, k7 = br.gains_k4_zero(P, 7.0 * shape)
    np.testing.assert_allclose(p1, p7, rtol=1e-12)
    np.testing.assert_allclose(k1, k7, rtol=1e-9, atol=1e-9 * np.abs(k1).max())


def test_voltage_gains_complex_pair_and_bad_pairs():
    poles = [-1 + 1j, -1 - 1j, -2.0, -3.0, -4.0]
    A, B = br.linear_model(P, "voltage")
    k = br.voltage_gains(P, poles)
    assert np.isrealobj(k)
    r = placement.closed_loop_check(A, B, -k.reshape(1, 5), poles)
    assert r.poly_rel_err < 1e-10 and r.eig_max_err < 1e-8
    with pytest.raises(ValueError, match="poles"):
        br.voltage_gains(P, [-1 + 1j, -1 + 1j, -2.0, -3.0, -4.0])
    with pytest.raises(TypeError, match="poles"):
        br.voltage_gains(P, [True, -1.0, -2.0, -3.0, -4.0])
    with pytest.raises(TypeError, match="poles"):
        br.voltage_gains(P, 5.0)


# --- added with the split: the typed k4 = 0 design, poles_bar validation ---------------------

def test_gains_k4_zero_is_a_named_tuple():
    d = br.gains_k4_zero(P, BAR1)
    assert isinstance(d, br.K4ZeroDesign)
    x, poles, k = d
    assert (d.chi, d.poles is poles, d.gains is k) == (x, True, True)
    assert d.chi == br.chi(P, BAR1)
    np.testing.assert_array_equal(d.gains, br.voltage_gains(P, d.poles))


@pytest.mark.parametrize("poles_bar, exc", [
    ([-1.0] * 4, ValueError), ("bar", TypeError), ([-1.0, -2.0, -3.0, -4.0, np.inf], ValueError),
])
def test_chi_bad_poles_bar_names_poles_bar(poles_bar, exc):
    with pytest.raises(exc, match="poles_bar"):
        br.chi(P, poles_bar)
    with pytest.raises(exc, match="poles_bar"):
        br.gains_k4_zero(P, poles_bar)


def test_parameter_error_abscissa_c1_error_is_a_gain_scale_and_zero_error_is_nominal():
    """An error e of c1 multiplies B, i.e. the gains, by (1 + e); no error: the design poles."""
    p = br.RobotParams()
    k = br.voltage_gains(p, [-2.0, -2.5, -3.0, -3.5, -4.0])
    e = np.array([-0.3, -0.01, 0.0, 0.02, 0.5])
    got = br.parameter_error_abscissa(p, k, "c1", e)
    A, B = br.linear_model(p, "voltage")
    want = [np.max(np.linalg.eigvals(A + B @ ((1 + x) * k).reshape(1, 5)).real) for x in e]
    np.testing.assert_allclose(got, want, rtol=1e-9)
    assert got[2] == pytest.approx(-2.0, rel=1e-6)
    with pytest.raises(ValueError, match="name"):
        br.parameter_error_abscissa(p, k, "u0", 0.0)
    with pytest.raises(ValueError, match="errors"):
        br.parameter_error_abscissa(p, k, "c1", -1.0)
