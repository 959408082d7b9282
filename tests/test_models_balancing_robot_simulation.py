"""Tests of rootstab_lib.models.balancing_robot.simulation (Golubev 2003): the nonlinear simulation: energy conservation and balance, the linear limit, saturation, recoverable tilt.

Moved from tests/test_models_balancing_robot.py (assertions unchanged), plus the typed results
and the input validation of the package's split.  Paper-named checks of the printed values:
tests/test_golubev2003_examples.py; the widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()
SET2 = [-1.0, -1.01, -1.02, -1.03, -1.04]
BAR1 = [-15.0, -16.0, -17.0, -18.0, -19.0]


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


def test_energy_balance_is_the_energy_against_the_motor_work():
    k = br.voltage_gains(P, SET2)
    r = br.simulate(P, k, {"alpha": 0.002}, 3.0, rtol=1e-10, atol=1e-12,
                    t_eval=np.linspace(0, 3, 3001))
    eb = br.energy_balance(P, r)
    assert isinstance(eb, br.EnergyBalance)
    np.testing.assert_array_equal(eb.energy, br.energy(P, r.alpha, r.beta, r.alpha_dot,
                                                       r.beta_dot, r.phi_dot))
    np.testing.assert_array_equal(eb.power, r.Q * r.phi_dot)
    assert np.ptp(eb.work) > 1e-4                          # the motor does work ...
    np.testing.assert_allclose(eb.energy - eb.energy[0], eb.work, atol=1e-6)   # ... = ΔE
    free = br.energy_balance(P, br.simulate(P, None, {"alpha": 0.01}, 1.0, rtol=1e-10,
                                            atol=1e-12))
    assert np.all(free.work == 0) and np.ptp(free.energy) < 1e-8 * abs(free.energy[0])
    with pytest.raises(TypeError, match="run"):
        br.energy_balance(P, r.y)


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


def test_recoverable_tilt_scan_has_interior_optimum_below_strip():
    sc = [1.0, 3.0, 10.0]
    a = br.recoverable_tilt_scan(P, sc, 0.3, rel_tol=2e-2)
    bound = br.stabilisable_strip(P).max_tilt
    assert np.all(a < bound)
    assert a[1] > a[0] and a[1] > a[2]
    assert a[1] > 0.8 * bound      # a good pole choice uses > 80 % of what the voltage allows


# --- added with the split: typed result, design_poles, validation ----------------------------

def test_sim_result_is_frozen_and_its_properties_are_the_rows():
    import dataclasses
    r = br.simulate(P, None, {"alpha": 0.01, "phi_dot": 1.0}, 0.2)
    for i, n in enumerate(("alpha", "beta", "phi", "alpha_dot", "beta_dot", "phi_dot")):
        np.testing.assert_array_equal(getattr(r, n), r.y[i])
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.fell = True  # type: ignore[misc]


def test_design_poles():
    np.testing.assert_allclose(br.design_poles(2.0, 0.5), [-2.0, -3.0, -4.0, -5.0, -6.0])
    np.testing.assert_array_equal(br.design_poles(1.0, 0.0), [-1.0] * 5)
    for kw, exc, name in (({"scale": 0.0}, ValueError, "scale"),
                          ({"spacing": -0.1}, ValueError, "spacing"),
                          ({"scale": "1"}, TypeError, "scale")):
        args = {"scale": 1.0, "spacing": 0.1, **kw}
        with pytest.raises(exc, match=name):
            br.design_poles(**args)


@pytest.mark.parametrize("kw, exc, name", [
    ({"rtol": 0.0}, ValueError, "rtol"), ({"atol": -1.0}, ValueError, "atol"),
    ({"fall_angle": 0.0}, ValueError, "fall_angle"), ({"max_step": 0.0}, ValueError, "max_step"),
    ({"torque": "Q"}, TypeError, "torque"), ({"method": 45}, TypeError, "method"),
    ({"gains": [1, 2, 3, 4, np.nan]}, ValueError, "gains"), ({"gains": "k"}, TypeError, "gains"),
    ({"t_final": "10"}, TypeError, "t_final"),
])
def test_simulate_names_the_bad_argument(kw, exc, name):
    kw = dict(kw)
    gains = kw.pop("gains", None)
    with pytest.raises(exc, match=name):
        br.simulate(P, gains, **kw)


@pytest.mark.parametrize("kw, exc, name", [
    ({"rel_tol": 0.0}, ValueError, "rel_tol"), ({"rel_tol": np.nan}, ValueError, "rel_tol"),
    ({"rel_tol": 1.0}, ValueError, "rel_tol"), ({"hi": 0.0}, ValueError, "hi"),
    ({"gains": [1.0, 2.0]}, ValueError, "gains"),
])
def test_max_recoverable_tilt_rejects_non_terminating_or_bad_input(kw, exc, name):
    # rel_tol = 0 never terminated before; now it is refused before any simulation
    args = {"gains": br.voltage_gains(P, SET2), **kw}
    with pytest.raises(exc, match=name):
        br.max_recoverable_tilt(P, **args)


def test_recovers_and_scan_bad_input():
    k = br.voltage_gains(P, SET2)
    with pytest.raises(ValueError, match="tol"):
        br.recovers(P, k, 0.001, tol=0.0)
    with pytest.raises(TypeError, match="alpha0"):
        br.recovers(P, k, "0.001")
    with pytest.raises(TypeError, match="scales"):
        br.recoverable_tilt_scan(P, 1.0, 0.01)
    with pytest.raises(ValueError, match="scale"):
        br.recoverable_tilt_scan(P, [-1.0], 0.01)


# --- the batched integration (recovers_batch, max_recoverable_tilts) -------------------------

def test_recovers_batch_agrees_with_recovers_run_by_run():
    K = np.array([br.voltage_gains(P, br.design_poles(s, 0.3)) for s in (1.0, 3.0, 10.0)])
    rows = np.repeat(K, 4, axis=0)
    a0 = np.tile([1e-6, 0.01, 0.02, 0.03], 3)
    got = br.recovers_batch(P, rows, a0)
    want = [br.recovers(P, k, a) for k, a in zip(rows, a0, strict=True)]
    assert got.tolist() == want
    assert got.any() and not got.all()          # both verdicts occur


def test_max_recoverable_tilts_brackets_the_scalar_search():
    k = br.voltage_gains(P, SET2)
    steps: list[tuple[int, int]] = []
    a = br.max_recoverable_tilts(P, np.vstack([k, k]), rel_tol=1e-2,
                                 progress=lambda done, total: steps.append((done, total)))
    total = br.k_section_rounds(0.05, 1e-2, 11)
    # one call per round (a batched integration), never past the bound, ending full
    assert 2 <= len(steps) <= total and steps[-1] == (total, total)
    assert [d for d, _ in steps[:-1]] == list(range(1, len(steps))) and {t for _, t in steps} == {total}
    assert a[0] == a[1]
    assert br.recovers(P, k, a[0]) and not br.recovers(P, k, 1.02 * a[0])
    ref = br.max_recoverable_tilt(P, k, hi=0.05, rel_tol=1e-2)
    assert abs(a[0] - ref) <= 1e-2 * ref


def test_k_section_rounds_bounds_the_rounds_of_the_search():
    """The bound of the progress total: round counts by hand for the notebook's settings, and
    a k-section with few points (more rounds) stays within it on a cheap one-row search."""
    assert br.k_section_rounds(0.05, 1e-2, 11) == 2 + 2     # 12² > ln(5e4)/ln 2; 12² > 100
    assert br.k_section_rounds(0.05, 1e-3, 11) == 2 + 3     # 12³ > 1000
    assert br.k_section_rounds(0.05, 1e-2, 1) == 4 + 7      # 2⁴ ≥ 15.6; 2⁷ ≥ 100
    steps: list[int] = []
    k = br.voltage_gains(P, SET2)
    br.max_recoverable_tilts(P, k, rel_tol=1e-2, points=1, t_final=5.0,
                             progress=lambda done, total: steps.append(done))
    assert len(steps) <= br.k_section_rounds(0.05, 1e-2, 1) and steps[-1] == 11


@pytest.mark.parametrize("args, kw, name", [
    ([[1, 2, 3], 0.01], {}, "gains"), ([np.ones((2, 5)), [0.1, 0.2, 0.3]], {}, "gains, alpha0"),
    ([np.ones(5), [np.nan]], {}, "alpha0"), ([np.ones(5), 0.01], {"t_final": -1.0}, "t_final"),
    ([np.ones(5), 0.01], {"tol": 0.0}, "tol"),
])
def test_recovers_batch_bad_input(args, kw, name):
    with pytest.raises(ValueError, match=name):
        br.recovers_batch(P, *args, **kw)


@pytest.mark.parametrize("kw, exc, name", [
    ({"hi": 1e-7}, ValueError, "hi"), ({"rel_tol": 1.5}, ValueError, "rel_tol"),
    ({"points": 0}, ValueError, "points"), ({"points": 1.5}, TypeError, "points"),
])
def test_max_recoverable_tilts_bad_input(kw, exc, name):
    with pytest.raises(exc, match=name):
        br.max_recoverable_tilts(P, np.ones(5), **kw)
