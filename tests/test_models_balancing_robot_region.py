"""Tests of rootstab_lib.models.balancing_robot.region (Golubev 2003): §5: the null-controllable strip vs a linear program; the corrected (5.14); the relay law.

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

from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()


def test_strip_at_zero_back_emf_equals_corrected_5_14():
    p0 = P.replace(c2=0.0)
    st0 = br.stabilisable_strip(p0)
    aa, ab = br.region_coefficients(p0)
    mu2 = br.mu_roots(p0)[1]
    want = np.array([aa, -ab, aa / math.sqrt(mu2), -ab / math.sqrt(mu2), 0.0])
    np.testing.assert_allclose(st0.w, want, rtol=1e-9, atol=1e-12)
    assert np.isclose(st0.s_plus, math.sqrt(mu2), rtol=1e-12)


@pytest.mark.parametrize("c2", [0.0, 0.76])
def test_strip_boundary_against_linear_program(c2):
    p = P.replace(c2=c2)
    st_ = br.stabilisable_strip(p)
    x0 = np.array([st_.max_tilt, 0, 0, 0, 0])
    # ZOH on 800 steps over 16 s: the LP amplitude is an upper bound converging to u0 (at
    # c2 = 0 the undamped oscillation and the flywheel integrator need the longer horizon);
    # measured within 3e-9 relative, so 1e-6 is a safe margin
    amp = br.min_control_amplitude(p, x0, horizon=16.0, n_steps=800)
    assert amp == pytest.approx(p.u0, rel=1e-6)
    x1 = np.array([0.01, -0.02, 0.05, 0.1, 3.0])
    amp1 = br.min_control_amplitude(p, x1)
    assert amp1 >= abs(st_.w @ x1) * (1 - 1e-6)   # never below the strip bound


def test_min_control_amplitude_bad_input():
    with pytest.raises(ValueError, match="x0"):
        br.min_control_amplitude(P, [np.nan, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="horizon"):
        br.min_control_amplitude(P, [0.01, 0, 0, 0, 0], horizon=-1)


@given(seed=st.integers(0, 10_000), c2=st.sampled_from([0.0, 0.76, 1.5]))
def test_strip_is_exact_null_controllable_set_random_states(seed, c2):
    # the least max|u| bringing x to 0 is |w·x| (the strip is exact): LP on a 16 s horizon,
    # 800 ZOH steps, measured within 1e-5 relative on such states; 1e-3 is the stated margin
    p = P.replace(c2=c2)
    w = br.stabilisable_strip(p).w
    x = np.random.default_rng(seed).normal(size=5) * np.array([0.01, 0.02, 0.05, 0.1, 2.0])
    amp = br.min_control_amplitude(p, x)
    assert amp == pytest.approx(abs(w @ x), rel=1e-3)


# --- added with the split: typed results, validation -----------------------------------------

def test_region_coefficients_are_named_tuples():
    for f in (br.region_coefficients, br.region_coefficients_paper):
        rc = f(P)
        assert isinstance(rc, br.RegionCoefficients)
        aa, ab = rc
        assert (rc.a_alpha, rc.a_beta) == (aa, ab) == (rc[0], rc[1])


def test_relay_trajectory_is_a_named_tuple():
    r = br.relay_trajectory(11.5, -2.0, 3.0, 0.1, -0.3)
    assert isinstance(r, br.RelayTrajectory) and r.reached is True
    assert r.xi.shape == r.xi_dot.shape and r[2] is r.reached
    assert abs(r.xi[-1]) < 2e-3 and abs(r.xi_dot[-1]) < 2e-2


@pytest.mark.parametrize("kw, exc, name", [
    ({"mu2": 0.0}, ValueError, "mu2"), ({"u_minus": 1.0}, ValueError, "u_minus"),
    ({"u_plus": -1.0}, ValueError, "u_plus"), ({"xi0": np.nan}, ValueError, "xi0"),
    ({"xi_dot0": "0"}, TypeError, "xi_dot0"), ({"t_final": 0.0}, ValueError, "t_final"),
    ({"dt": 0.0}, ValueError, "dt"), ({"dt": 10.0}, ValueError, "dt"),
    ({"stop": -1.0}, ValueError, "stop"),
])
def test_relay_trajectory_bad_input(kw, exc, name):
    args = {"mu2": 11.5, "u_minus": -2.0, "u_plus": 3.0, "xi0": 0.1, "xi_dot0": -0.3, **kw}
    with pytest.raises(exc, match=name):
        br.relay_trajectory(**args)


def test_strip_contains_batch_and_bad_input():
    st_ = br.stabilisable_strip(P)
    x = np.zeros((4, 5))
    x[:, 0] = [0.0, 0.5, 0.99, 1.01]
    x[:, 0] *= st_.max_tilt
    np.testing.assert_array_equal(st_.contains(x), [True, True, True, False])
    with pytest.raises(ValueError, match="x"):
        st_.contains([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="x"):
        st_.contains([np.nan] * 5)
    with pytest.raises(TypeError, match="x"):
        st_.contains("x")


@pytest.mark.parametrize("kw, exc, name", [
    ({"x0": [0.01, 0, 0, 0]}, ValueError, "x0"), ({"x0": "x0"}, TypeError, "x0"),
    ({"horizon": "16"}, TypeError, "horizon"), ({"horizon": np.inf}, ValueError, "horizon"),
    ({"n_steps": 4}, ValueError, "n_steps"), ({"n_steps": 800.0}, TypeError, "n_steps"),
    ({"n_steps": True}, TypeError, "n_steps"),
])
def test_min_control_amplitude_names_the_bad_argument(kw, exc, name):
    args = {"x0": [0.01, 0, 0, 0, 0], **kw}
    with pytest.raises(exc, match=name):
        br.min_control_amplitude(P, **args)
