"""Tests of rootstab_lib.models.balancing_robot.motions (Golubev 2003): §1, 1°–4°: the special motions and the manoeuvre (1.6)–(1.10).

Moved from tests/test_models_balancing_robot.py (assertions unchanged), plus the typed results
and the input validation of the package's split.  Paper-named checks of the printed values:
tests/test_golubev2003_examples.py; the widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()


def test_hold_tilt_torque_keeps_alpha_constant():
    r = br.simulate(P, None, {"alpha": 0.1, "beta": 0.05}, 1.0, torque=br.hold_tilt_torque(P),
                    rtol=1e-11, atol=1e-13)
    assert np.max(np.abs(r.alpha - 0.1)) < 1e-9
    bdd = br.beta_ddot_constant_tilt(P, 0.1)
    np.testing.assert_allclose(r.beta, 0.05 + 0.5 * bdd * r.t ** 2, atol=1e-9)


def test_maneuver_formula_against_full_equation():
    for a0 in (0.01, 0.001):
        t, beta = br.beta_prescribed_alpha(P, a0, omega=5.0, beta_dot0=0.0)
        approx = br.maneuver_increment(P, a0, 5.0)
        # (1.10) neglects O(alpha^2) terms: relative error O(alpha0)
        assert abs(beta[-1] - approx) < 2 * a0 * abs(approx)


# --- added with the split: validation ---------------------------------------------------------

@pytest.mark.parametrize("func, args, kw, exc, name", [
    (br.beta_prescribed_alpha, (P, 0.01, 0.0), {}, ValueError, "omega"),
    (br.beta_prescribed_alpha, (P, np.nan, 5.0), {}, ValueError, "alpha0"),
    (br.beta_prescribed_alpha, (P, 0.01, 5.0), {"n": 1}, ValueError, "n"),
    (br.beta_prescribed_alpha, (P, 0.01, 5.0), {"n": 2.5}, TypeError, "n"),
    (br.beta_prescribed_alpha, (P, 0.01, 5.0), {"t_final": -1.0}, ValueError, "t_final"),
    (br.maneuver_increment, (P, 0.01, 0.0), {}, ValueError, "omega"),
    (br.maneuver_increment, (P, "0.01", 5.0), {}, TypeError, "alpha0"),
    (br.phi_ddot_consistency, (P, np.nan, 0.1, 0.0), {}, ValueError, "alpha"),
    (br.phi_ddot_consistency, (P, 0.0, 0.1, None), {}, TypeError, "beta_ddot"),
    (br.beta_ddot_constant_tilt, (P, "x"), {}, TypeError, "alpha"),
    (br.hold_tilt_torque, ({"R": 0.05},), {}, TypeError, "params"),
])
def test_motions_bad_input(func, args, kw, exc, name):
    with pytest.raises(exc, match=name):
        func(*args, **kw)


def test_beta_ddot_constant_tilt_scalar_and_array():
    a = np.array([0.0, 0.1, -0.1])
    v = br.beta_ddot_constant_tilt(P, a)
    assert v.shape == (3,) and v[0] == 0.0 and v[1] == pytest.approx(-v[2], rel=1e-15)
    assert float(br.beta_ddot_constant_tilt(P, 0.1)) == v[1]
