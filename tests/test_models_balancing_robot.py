"""Tests of rootstab_lib.models.balancing_robot (Golubev 2003 mechanism).

Independent routes: the sympy derivation vs the paper's printed formulas; the linear model
from the paper's coefficients vs a finite-difference Jacobian of the generated nonlinear
equations; the paper's gain formulas (3.7)-(4.4) vs generic Ackermann placement and
python-control; the null-controllable strip vs a linear program; energy conservation.
The widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import math

import control
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib import placement
from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()
SET2 = [-1.0, -1.01, -1.02, -1.03, -1.04]
BAR1 = [-15.0, -16.0, -17.0, -18.0, -19.0]


# --- parameters ------------------------------------------------------------------------------

def test_params_defaults_are_section7():
    assert (P.l, P.m0, P.c1, P.J_m, P.R, P.M, P.c2, P.J, P.a, P.m, P.J_u, P.J_0, P.gamma,
            P.u0) == (1.0, 3.0, -0.8, 0.03, 0.05, 2.0, 0.76, 0.297, 0.55, 3.0, 1e-4, 3.75e-3,
                      -10.0, 12.0)
    assert P.g == 9.8


@pytest.mark.parametrize("kw, exc, name", [
    ({"R": 0.0}, ValueError, "R"), ({"M": -1.0}, ValueError, "M"),
    ({"J_u": float("nan")}, ValueError, "J_u"), ({"g": float("inf")}, ValueError, "g"),
    ({"c2": -0.1}, ValueError, "c2"), ({"c1": 0.0}, ValueError, "c1"),
    ({"u0": 0.0}, ValueError, "u0"), ({"gamma": -300.0}, ValueError, "gamma"),
    ({"l": "1"}, TypeError, "l"), ({"m": True}, TypeError, "m"),
])
def test_params_bad_input(kw, exc, name):
    with pytest.raises(exc, match=name):
        br.RobotParams(**kw)


def test_params_functions_reject_non_params():
    with pytest.raises(TypeError, match="params"):
        br.coefficients({"R": 0.05})


# --- derivation ------------------------------------------------------------------------------

def test_mass_matrix_at_rest_is_linear_kinetic_matrix():
    Mq = br.mass_matrix(P, 0.0, 0.0)
    K = np.array([[P.a_aa, -P.a_ab, P.a_ap], [-P.a_ab, P.a_bb, 0], [P.a_ap, 0, P.a_pp]])
    np.testing.assert_allclose(Mq, K, rtol=1e-14)
    assert np.isclose(np.linalg.det(Mq), P.Delta0, rtol=1e-10)


@given(al=st.floats(-1.5, 1.5), be=st.floats(-2.0, 2.0))
def test_mass_matrix_positive_definite(al, be):
    assert np.all(np.linalg.eigvalsh(br.mass_matrix(P, al, be)) > 0)


def _rhs_numeric(p, y, u):
    """Accelerations of the generated equations at state y with voltage u (for Jacobians)."""
    Mq = br.mass_matrix(p, y[0], y[1])
    mf = br._numeric()["mf"]
    *_, f1, f2, f3 = mf(y[0], y[1], y[3], y[4], y[5], *br._pvals(p))
    return np.linalg.solve(Mq, [f1, f2, f3 + p.c1 * u - p.c2 * y[5]])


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
    assert np.isclose(A[2, 0], co["a31"]) and np.isclose(A[3, 0], co["a41"])
    assert np.isclose(A[4, 0], co["a51"]) and np.isclose(A[4, 1], co["a52"])
    np.testing.assert_allclose(B[2:, 0], [co["b3"], co["b4"], co["b5"]], rtol=1e-12)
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


# --- gains -----------------------------------------------------------------------------------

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


# --- f(gamma) -------------------------------------------------------------------------------

@pytest.mark.parametrize("j", [0.01, 1.0, 300.0, 1e6])
def test_f_gamma_extrema_against_brute_scan(j):
    ex = br.f_gamma_extrema(j)
    g = np.concatenate([-np.logspace(-6, 8, 200001), np.logspace(-6, 8, 200001)])
    f = br.f_gamma(g, j)
    assert np.isclose(f.max(), ex["fmax"], rtol=1e-6)
    assert np.isclose(f.min(), ex["fmin"], rtol=1e-6)
    assert ex["gamma1"] < ex["gamma_star"] < 0 < ex["gamma2"] < 0.5
    assert ex["fmax"] > 1


def test_f_gamma_bad_j():
    with pytest.raises(ValueError, match="j"):
        br.f_gamma(1.0, 0.0)
    with pytest.raises(ValueError, match="j"):
        br.f_gamma_extrema(-1.0)


# --- strip -----------------------------------------------------------------------------------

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


# --- simulation ------------------------------------------------------------------------------

def test_energy_conserved_uncontrolled_unforced():
    r = br.simulate(P, None, {"alpha": 0.3, "beta": 0.1, "phi_dot": 2.0}, 2.0, rtol=1e-11,
                    atol=1e-12, fall_angle=10.0)
    E = br.energy(P, r.alpha, r.beta, r.alpha_dot, r.beta_dot, r.phi_dot)
    # the robot falls over (alpha grows to > 1 rad) while E stays constant to the integrator
    # tolerance: rtol 1e-11 over ~1e3 steps -> drift below 1e-8 relative
    assert np.max(np.abs(r.alpha)) > 1.0
    assert np.ptp(E) < 1e-8 * abs(E[0])


def test_energy_balance_with_motor():
    k = br.voltage_gains(P, SET2)
    r = br.simulate(P, k, {"alpha": 0.002}, 3.0, rtol=1e-10, atol=1e-12,
                    t_eval=np.linspace(0, 3, 3001))
    E = br.energy(P, r.alpha, r.beta, r.alpha_dot, r.beta_dot, r.phi_dot)
    power = r.Q * r.phi_dot
    work = np.concatenate([[0], np.cumsum((power[1:] + power[:-1]) / 2 * np.diff(r.t))])
    # trapezoid on 1 ms steps of a smooth power: error << 1e-6 of the energy scale
    np.testing.assert_allclose(E - E[0], work, atol=1e-6 * max(1.0, np.ptp(E)))


def test_small_tilt_nonlinear_matches_linear():
    from scipy.linalg import expm
    k = br.voltage_gains(P, SET2)
    a0 = 1e-4
    t = np.linspace(0, 5, 51)
    r = br.simulate(P, k, {"alpha": a0}, 5.0, rtol=1e-10, atol=1e-14, t_eval=t)
    A, B = br.linear_model(P, "voltage")
    Acl = A + B @ k.reshape(1, 5)
    xl = np.array([expm(Acl * ti) @ np.array([a0, 0, 0, 0, 0]) for ti in t])
    assert np.max(np.abs(r.V)) < P.u0  # unsaturated
    # nonlinear terms are O(a0^2): relative deviation ~ a0
    np.testing.assert_allclose(r.alpha, xl[:, 0], atol=5e-3 * a0)


def test_saturation_respected():
    x, poles, k = br.gains_k4_zero(P, BAR1)
    r = br.simulate(P, k, {"alpha": 0.001}, 2.0)
    assert np.max(np.abs(r.u)) <= P.u0 and np.max(np.abs(r.V)) > P.u0


def test_recovers_and_max_tilt_within_strip():
    k = br.voltage_gains(P, SET2)
    amax = br.max_recoverable_tilt(P, k, hi=0.05, rel_tol=1e-2)
    assert 0 < amax < br.stabilisable_strip(P).max_tilt
    assert br.recovers(P, k, 0.9 * amax) and not br.recovers(P, k, 1.1 * amax)


@pytest.mark.parametrize("kw, exc, name", [
    ({"x0": [0, 0, 0]}, ValueError, "x0"), ({"x0": {"gamma": 1}}, ValueError, "x0"),
    ({"x0": [np.nan] * 6}, ValueError, "x0"), ({"t_final": -1.0}, ValueError, "t_final"),
    ({"gains": [1, 2, 3]}, ValueError, "gains"),
    ({"gains": [1, 2, 3, 4, 5], "torque": lambda t, y: 0.0}, ValueError, "torque"),
])
def test_simulate_bad_input(kw, exc, name):
    kw = dict(kw)
    gains = kw.pop("gains", None)
    with pytest.raises(exc, match=name):
        br.simulate(P, gains, **kw)


# --- special motions and manoeuvre ------------------------------------------------------------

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


def test_recoverable_tilt_scan_has_interior_optimum_below_strip():
    sc = [1.0, 3.0, 10.0]
    a = br.recoverable_tilt_scan(P, sc, 0.3, rel_tol=2e-2)
    bound = br.stabilisable_strip(P).max_tilt
    assert np.all(a < bound)
    assert a[1] > a[0] and a[1] > a[2]
    assert a[1] > 0.8 * bound      # a good pole choice uses > 80 % of what the voltage allows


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


@given(seed=st.integers(0, 10_000), c2=st.sampled_from([0.0, 0.76, 1.5]))
def test_strip_is_exact_null_controllable_set_random_states(seed, c2):
    # the least max|u| bringing x to 0 is |w·x| (the strip is exact): LP on a 16 s horizon,
    # 800 ZOH steps, measured within 1e-5 relative on such states; 1e-3 is the stated margin
    p = P.replace(c2=c2)
    w = br.stabilisable_strip(p).w
    x = np.random.default_rng(seed).normal(size=5) * np.array([0.01, 0.02, 0.05, 0.1, 2.0])
    amp = br.min_control_amplitude(p, x)
    assert amp == pytest.approx(abs(w @ x), rel=1e-3)
