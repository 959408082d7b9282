r"""The nonlinear robot (1.5) under the saturated voltage law (4.1), (4.5) of Golubev 2003.

* :func:`simulate` → :class:`SimResult` — ``scipy.integrate.solve_ivp`` on the generated
  equations (1.5) with the motor law (4.1) and the voltage limit (4.5);
* :func:`energy_balance` → :class:`EnergyBalance` — the energy of a run against the work of
  the motor torque (:math:`\dot E = Q\dot\varphi`);
* :func:`recovers`, :func:`max_recoverable_tilt`, :func:`recoverable_tilt_scan` — the largest
  tilt a linear design of §4 brings back under the voltage limit (the question of §7, to be
  compared with the strip of §5), for the pole family :func:`design_poles`;
  :func:`recovers_batch` and :func:`max_recoverable_tilts` do the same for many runs at once
  (one vectorised Dormand–Prince integration of all runs, each with its own step size).

Examples
--------
>>> p = RobotParams()
>>> r = simulate(p, voltage_gains(p, design_poles(1.0, 0.01)), {"alpha": 0.002}, 5.0)
>>> r.fell
False
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from rootstab_lib.models.balancing_robot.mechanics import (
    _accel,
    _numeric,
    _numeric_np,
    _pvals,
    energy,
)
from rootstab_lib.models.balancing_robot.motor import voltage_gains
from rootstab_lib.models.balancing_robot.params import RobotParams, _gains
from rootstab_lib.validation import (
    callback,
    instance,
    integer,
    nonnegative,
    positive,
    real_array,
    real_scalar,
    tolerance,
)

__all__ = ["EnergyBalance", "SimResult", "design_poles", "energy_balance", "max_recoverable_tilt",
           "max_recoverable_tilts", "k_section_rounds", "recoverable_tilt_scan", "recovers",
           "recovers_batch",
           "simulate"]


@dataclass(frozen=True)
class SimResult:
    """Trajectory of :func:`simulate` (the nonlinear (1.5) with the motor law (4.1), (4.5)).

    Parameters
    ----------
    t : numpy.ndarray
        The times (s), shape (n,).
    y : numpy.ndarray
        The states, shape (6, n): rows α, β, φ, α̇, β̇, φ̇ (also the properties ``alpha``,
        ``beta``, ``phi``, ``alpha_dot``, ``beta_dot``, ``phi_dot``).
    u : numpy.ndarray
        The applied voltage (V) (0 without ``gains``).
    V : numpy.ndarray
        The unsaturated law (4.3) (V).
    Q : numpy.ndarray
        The torque on the flywheel (N·m).
    fell : bool
        Whether :math:`|\\alpha|` reached the fall angle (the run stops there).
    nfev : int
        Right-hand-side evaluations.

    Examples
    --------
    >>> r = simulate(RobotParams(), None, {"phi_dot": 1.0}, 1.0)
    >>> r.fell, float(r.phi_dot[-1])                   # 3°: a stationary motion
    (False, 1.0)
    """

    t: np.ndarray
    y: np.ndarray  # rows: alpha, beta, phi, alpha_dot, beta_dot, phi_dot
    u: np.ndarray
    V: np.ndarray
    Q: np.ndarray
    fell: bool
    nfev: int

    @property
    def alpha(self) -> np.ndarray:
        """Tilt α (rad) over ``t``."""
        return self.y[0]

    @property
    def beta(self) -> np.ndarray:
        """Board angle β (rad) over ``t``."""
        return self.y[1]

    @property
    def phi(self) -> np.ndarray:
        """Flywheel angle φ (rad) over ``t``."""
        return self.y[2]

    @property
    def alpha_dot(self) -> np.ndarray:
        """Rate α̇ (rad/s) over ``t``."""
        return self.y[3]

    @property
    def beta_dot(self) -> np.ndarray:
        """Rate β̇ (rad/s) over ``t``."""
        return self.y[4]

    @property
    def phi_dot(self) -> np.ndarray:
        """Flywheel speed φ̇ (rad/s) over ``t``."""
        return self.y[5]



class EnergyBalance(NamedTuple):
    r"""The energy balance of a run, from :func:`energy_balance`.

    Parameters
    ----------
    t : numpy.ndarray
        The run's times (s).
    energy : numpy.ndarray
        :math:`E = T - \bar U` (J) of (1.2), (1.4) along the run.
    power : numpy.ndarray
        :math:`Q\dot\varphi` (W), the power of the motor torque.
    work : numpy.ndarray
        :math:`W(t) = \int_0^t Q\dot\varphi\,dt` (J), by the trapezoid rule on ``t``.

    Examples
    --------
    >>> eb = energy_balance(RobotParams(), simulate(RobotParams(), None, {"alpha": 0.01}, 0.1))
    >>> eb._fields
    ('t', 'energy', 'power', 'work')
    """

    t: np.ndarray
    energy: np.ndarray
    power: np.ndarray
    work: np.ndarray


def energy_balance(params: RobotParams, run: SimResult) -> EnergyBalance:
    r"""Energy :math:`E(t)` of a run of :func:`simulate` and the work :math:`W(t)` of the motor.

    The only non-potential generalised force of (1.5) is the torque :math:`Q` on
    :math:`\varphi` (the rolling constraints do no work), so :math:`\dot E = Q\dot\varphi`
    and :math:`E(t) - E(0) = W(t)`: with no input the energy is conserved, with the motor it
    changes by the motor's work.  The difference :math:`E - E(0) - W` measures the integration
    error (and the trapezoid rule's: give the run a dense ``t_eval``).

    Parameters
    ----------
    params : RobotParams
        The robot of the run.
    run : SimResult
        A run of :func:`simulate` with these parameters.

    Returns
    -------
    EnergyBalance

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams` or ``run`` not a :class:`SimResult`.

    Examples
    --------
    >>> p = RobotParams()
    >>> r = simulate(p, None, {"alpha": 0.05, "phi_dot": 1.0}, 1.0, rtol=1e-10, atol=1e-12)
    >>> eb = energy_balance(p, r)                      # no input: E conserved, W = 0
    >>> bool(np.ptp(eb.energy) < 1e-8), float(eb.work[-1])
    (True, 0.0)
    """
    p = instance(params, RobotParams, "params")
    r = instance(run, SimResult, "run")
    E = np.asarray(energy(p, r.alpha, r.beta, r.alpha_dot, r.beta_dot, r.phi_dot), dtype=float)
    power = r.Q * r.phi_dot
    work = np.concatenate([[0.0], np.cumsum((power[1:] + power[:-1]) / 2 * np.diff(r.t))])
    return EnergyBalance(t=r.t, energy=E, power=power, work=work)

#: Longest horizon (s) and most steps of one simulation: larger values would not terminate
#: in reasonable time, so they are rejected up front (a ``ValueError``, never a hang).
_MAX_T_FINAL = 1e4
_MAX_STEPS = 1e7


def _state0(x0: Any) -> np.ndarray:
    """The validator of ``x0``: a dict of named state values or 6 finite numbers."""
    if isinstance(x0, dict):
        keys = ("alpha", "beta", "phi", "alpha_dot", "beta_dot", "phi_dot")
        bad = set(x0) - set(keys)
        if bad:
            raise ValueError(f"x0: unknown keys {sorted(bad)}")
        x0 = [x0.get(k, 0.0) for k in keys]
    arr = real_array(x0, "x0", nonempty=False).ravel()
    if arr.shape != (6,):
        raise ValueError("x0: need 6 values (alpha, beta, phi, alpha_dot, beta_dot, phi_dot)")
    return arr


def simulate(params: RobotParams, gains: Any = None, x0: Any = None, t_final: float = 10.0,
             *, saturate: bool = True, torque: Callable[[float, np.ndarray], float] | None = None,
             rtol: float = 1e-7, atol: float = 1e-9, fall_angle: float = math.pi / 2,
             t_eval: Any = None, method: str = "RK45", max_step: float = math.inf) -> SimResult:
    r"""Integrate the nonlinear equations (1.5) (generated from :func:`derivation`).

    Generalised force on :math:`\varphi`: with ``gains`` (k1…k5) the motor law (4.1)
    :math:`Q = c_1u - c_2\dot\varphi` with :math:`u = \operatorname{sat}_{u_0}(V)` (4.5)
    (``saturate=False``: :math:`u = V`); with ``torque`` a function :math:`Q(t, y)` applied
    directly; with neither, :math:`Q = 0` (free robot, energy conserved).  State
    ``y = (α, β, φ, α̇, β̇, φ̇)``; the run stops when :math:`|\alpha|` reaches ``fall_angle``.
    The right-hand side is the Cramer-rule kernel of :func:`accelerations`.

    Parameters
    ----------
    params : RobotParams
    gains : array_like of 5 floats, optional
        k1…k5 of the voltage law (4.3) (e.g. :func:`voltage_gains`).
    x0 : dict or array_like of 6 floats, optional
        The initial state: a dict with any of the keys ``alpha``, ``beta``, ``phi``,
        ``alpha_dot``, ``beta_dot``, ``phi_dot`` (others 0), or 6 values; default rest.
    t_final : float, optional
        Horizon (s), ``> 0``.
    saturate : bool, optional
        Apply the limit (4.5) :math:`|u| \le u_0`.
    torque : callable ``(t, y) -> float``, optional
        A prescribed torque instead of the motor.
    rtol, atol : float, optional
        Tolerances of ``scipy.integrate.solve_ivp``, ``> 0``.
    fall_angle : float, optional
        :math:`|\alpha|` (rad) at which the run stops, ``> 0``.
    t_eval : array_like, optional
        Output times (as ``solve_ivp``).
    method : str, optional
        The ``solve_ivp`` method.
    max_step : float, optional
        Largest step (s), ``> 0``.

    Returns
    -------
    SimResult

    Raises
    ------
    TypeError
        ``params`` not a :class:`RobotParams`; ``torque`` not callable; a number not real.
    ValueError
        Both ``gains`` and ``torque``; ``gains`` not 5 finite values; ``x0`` invalid; a
        tolerance, ``t_final``, ``fall_angle`` or ``max_step`` not positive.
    ArithmeticError
        The integrator fails.

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> simulate(p, k, {"alpha": 0.002}, 20.0).fell      # 0.11°: recovers
    False
    >>> simulate(p, k, {"alpha": 0.004}, 20.0).fell      # 0.23°: the voltage limit is too low
    True
    """
    p = instance(params, RobotParams, "params")
    if gains is not None and torque is not None:
        raise ValueError("gains, torque: give at most one")
    y0 = _state0(np.zeros(6) if x0 is None else x0)
    t_final = positive(t_final, "t_final")
    if t_final > _MAX_T_FINAL:
        raise ValueError(f"t_final: {t_final:g} s is out of the supported range (<= "
                         f"{_MAX_T_FINAL:g} s)")
    k = None if gains is None else _gains(gains)
    if torque is not None and not callable(torque):
        raise TypeError(f"torque: must be callable (t, y) -> float, got {type(torque).__name__}")
    rtol, atol = positive(rtol, "rtol"), positive(atol, "atol")
    fall_angle = positive(fall_angle, "fall_angle")
    if not (isinstance(max_step, numbers.Real) and max_step == math.inf):
        max_step = positive(max_step, "max_step")
        if t_final / max_step > _MAX_STEPS:
            raise ValueError(f"max_step: t_final / max_step must be <= {_MAX_STEPS:g} steps "
                             f"(got {t_final / max_step:g})")
    if not isinstance(method, str):
        raise TypeError(f"method: must be a str, got {type(method).__name__}")
    from scipy.integrate import solve_ivp

    mf = _numeric().mf
    pv = _pvals(p)
    c1, c2, u0 = p.c1, p.c2, p.u0
    k1, k2, k3, k4, k5 = (float(v) for v in k) if k is not None else (0.0,) * 5
    sat = bool(saturate)

    def control(t: float, y: Any) -> tuple[float, float, float]:
        if k is not None:
            V = k1 * y[0] + k2 * y[1] + k3 * y[3] + k4 * y[4] + k5 * y[5]
            u = (u0 if V > u0 else (-u0 if V < -u0 else V)) if sat else V
            return c1 * u - c2 * y[5], u, V
        if torque is not None:
            return float(torque(t, y)), 0.0, 0.0
        return 0.0, 0.0, 0.0

    def rhs(t: float, y: Any) -> list[float]:
        al, be, _, ad, bd, pd = y
        add, bdd, pdd = _accel(mf, pv, al, be, ad, bd, pd, control(t, y)[0])
        return [ad, bd, pd, add, bdd, pdd]

    def fall(t: float, y: Any) -> float:
        return fall_angle - abs(y[0])

    fall.terminal = True  # type: ignore[attr-defined]
    sol = solve_ivp(rhs, (0.0, t_final), y0, method=method, rtol=rtol, atol=atol,
                    events=fall, t_eval=t_eval, max_step=max_step)
    if sol.status == -1:
        raise ArithmeticError(f"solve_ivp failed: {sol.message}")
    Y = sol.y
    ctrl = np.array([control(t, Y[:, i]) for i, t in enumerate(sol.t)]).reshape(-1, 3)
    return SimResult(t=sol.t, y=Y, Q=ctrl[:, 0], u=ctrl[:, 1], V=ctrl[:, 2],
                     fell=bool(sol.status == 1), nfev=int(sol.nfev))


def recovers(params: RobotParams, gains: Any, alpha0: float, t_final: float = 20.0,
             tol: float = 1e-2) -> bool:
    r"""Whether the saturated controller brings the robot from tilt ``alpha0`` (at rest) back.

    Criterion: no fall, and at ``t_final`` :math:`\max(|\alpha|,|\beta|) <` ``tol`` rad and
    :math:`\max(|\dot\alpha|, |\dot\beta|) <` ``tol`` rad/s.

    Parameters
    ----------
    params : RobotParams
    gains : array_like of 5 floats
        k1…k5 of (4.3).
    alpha0 : float
        The initial tilt (rad); the other states start at 0.
    t_final : float, optional
        Horizon (s), ``> 0``.
    tol : float, optional
        Threshold of the criterion, ``> 0``.

    Returns
    -------
    bool

    Raises
    ------
    TypeError, ValueError
        As :func:`simulate`; ``tol`` not a positive real number.

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> recovers(p, k, 0.002), recovers(p, k, 0.004)
    (True, False)
    """
    tol = positive(tol, "tol")
    r = simulate(params, gains, {"alpha": real_scalar(alpha0, "alpha0")}, t_final)
    if r.fell or r.t[-1] < t_final:
        return False
    y = r.y[:, -1]
    return bool(max(abs(y[0]), abs(y[1]), abs(y[3]), abs(y[4])) < tol)


def max_recoverable_tilt(params: RobotParams, gains: Any, hi: float = 0.6, t_final: float = 20.0,
                         rel_tol: float = 1e-3) -> float:
    r"""Largest initial tilt (rad, robot at rest) the saturated controller recovers from.

    Bisection on :math:`\alpha_0\in(0,` ``hi``) of :func:`recovers`, assuming the recovered set
    is an interval :math:`[0, \alpha_{\max})` along this ray (checked in the chapter by a scan).
    Bisection is correct under that assumption: the invariant "``lo`` recovers (or is 0),
    ``hi`` does not" holds at every step and the bracket halves; since 1e-6 rad recovers,
    ``hi`` stays above :math:`\alpha_{\max} \ge 10^{-6}`, so it stops after at most
    :math:`\log_2(\text{hi}/(\text{rel\_tol}\cdot 10^{-6}))` simulations (about
    :math:`\log_2(\text{hi}/(\text{rel\_tol}\,\alpha_{\max}))` in practice).

    Parameters
    ----------
    params : RobotParams
    gains : array_like of 5 floats
        k1…k5 of (4.3).
    hi : float, optional
        Upper end of the search (rad), ``> 0``; returned if it recovers.
    t_final : float, optional
        Horizon of each run (s).
    rel_tol : float, optional
        Stop when the bracket is below ``rel_tol * hi``; ``0 < rel_tol < 1``.

    Returns
    -------
    float
        The largest recovering tilt found (0 if even 1e-6 rad is not recovered).

    Raises
    ------
    TypeError, ValueError
        As :func:`recovers`; ``hi`` not positive; ``rel_tol`` not in (0, 1).

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(max_recoverable_tilt(p, k, hi=0.05, rel_tol=1e-2), 4)     # §7 set 2: 0.17°
    0.003
    """
    p = instance(params, RobotParams, "params")
    gains = _gains(gains)
    hi = positive(hi, "hi")
    t_final = positive(t_final, "t_final")
    rel_tol = tolerance(rel_tol, "rel_tol")
    lo = 0.0
    if not recovers(p, gains, 1e-6, t_final):
        return 0.0
    if recovers(p, gains, hi, t_final):
        return hi
    while hi - lo > rel_tol * hi:
        mid = 0.5 * (lo + hi)
        if recovers(p, gains, mid, t_final):
            lo = mid
        else:
            hi = mid
    return lo


# Dormand–Prince 5(4): the tableau and step control of scipy's RK45 (``solve_ivp``).
_DP_A = [np.array([]), np.array([1 / 5]), np.array([3 / 40, 9 / 40]),
         np.array([44 / 45, -56 / 15, 32 / 9]),
         np.array([19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729]),
         np.array([9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656])]
_DP_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_DP_E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40])
_MAX_ITER = 200_000


def _final_states_batch(p: RobotParams, K: np.ndarray, Y0: np.ndarray, t_final: float,
                        rtol: float, atol: float, fall_angle: float
                        ) -> tuple[np.ndarray, np.ndarray]:
    r"""Integrate N saturated runs (gains ``K`` (N, 5), starts ``Y0`` (6, N)) to ``t_final``.

    Each run is the integration :func:`simulate` does (the same equations, the same
    Dormand–Prince pair, error norm, step-size control and initial step as scipy's RK45), but
    every run keeps its own time and step size, so the N runs advance together with one numpy
    evaluation per stage; a run stops when it falls (:math:`|\alpha| \ge` ``fall_angle``).
    Returns the final states (6, N) and the fell flags (N,).
    """
    mf = _numeric_np(_pvals(p))
    c1, c2, u0 = p.c1, p.c2, p.u0

    def f(Y: np.ndarray, Kc: np.ndarray) -> np.ndarray:
        al, be, _, ad, bd, pd = Y
        V = Kc[:, 0] * al + Kc[:, 1] * be + Kc[:, 2] * ad + Kc[:, 3] * bd + Kc[:, 4] * pd
        Q = c1 * np.clip(V, -u0, u0) - c2 * pd
        acc = _accel(mf, (), al, be, ad, bd, pd, Q)
        return np.array([ad, bd, pd, *acc])   # arrays: m11, m12, m22 vary with α, β

    def rms(x: np.ndarray) -> np.ndarray:
        return np.sqrt(np.mean(x * x, axis=0))

    n = Y0.shape[1]
    Y = Y0.astype(float).copy()
    t = np.zeros(n)
    F = f(Y, K)
    # the initial step of scipy's select_initial_step (error estimator of order 4)
    sc = atol + np.abs(Y) * rtol
    d0, d1 = rms(Y / sc), rms(F / sc)
    h0 = np.where((d0 < 1e-5) | (d1 < 1e-5), 1e-6, 0.01 * d0 / np.maximum(d1, 1e-300))
    h0 = np.minimum(h0, t_final)
    F1 = f(Y + h0 * F, K)
    d2 = rms((F1 - F) / sc) / h0
    dm = np.maximum(d1, d2)
    h1 = np.where(dm <= 1e-15, np.maximum(1e-6, h0 * 1e-3),
                  (0.01 / np.maximum(dm, 1e-300)) ** (1 / 5))
    h = np.minimum(100 * h0, h1)
    rejected = np.zeros(n, dtype=bool)
    active = np.ones(n, dtype=bool)
    fell = np.zeros(n, dtype=bool)
    for _ in range(_MAX_ITER):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        y, tt, hh, Kc = Y[:, idx], t[idx], np.minimum(h[idx], t_final - t[idx]), K[idx]
        stages = [F[:, idx]]
        for a in _DP_A[1:]:
            stages.append(f(y + hh * sum(ai * kk for ai, kk in zip(a, stages, strict=True)),
                            Kc))
        y_new = y + hh * sum(bi * kk for bi, kk in zip(_DP_B, stages, strict=True))
        f_new = f(y_new, Kc)
        stages.append(f_new)
        err = hh * sum(ei * kk for ei, kk in zip(_DP_E, stages, strict=True))
        en = rms(err / (atol + np.maximum(np.abs(y), np.abs(y_new)) * rtol))
        ok = en < 1.0
        with np.errstate(divide="ignore"):
            grow = np.where(en == 0, 10.0, np.minimum(10.0, 0.9 * en ** -0.2))
            shrink = np.maximum(0.2, 0.9 * en ** -0.2)
        grow = np.where(rejected[idx], np.minimum(1.0, grow), grow)
        acc_i = idx[ok]
        Y[:, acc_i] = y_new[:, ok]
        F[:, acc_i] = f_new[:, ok]
        t[acc_i] = tt[ok] + hh[ok]
        h[idx] = np.where(ok, hh * grow, hh * shrink)
        rejected[idx] = ~ok
        down = np.abs(Y[0, acc_i]) >= fall_angle
        fell[acc_i[down]] = True
        active[acc_i[down | (t[acc_i] >= t_final)]] = False
        if np.any(h[idx] < 1e-14 * np.maximum(1.0, t[idx])):
            raise ArithmeticError("the batched integration's step size underflowed")
    else:  # pragma: no cover - bounded by _MAX_ITER
        raise ArithmeticError("the batched integration did not finish")
    return Y, fell


def _gain_rows(gains: Any) -> np.ndarray:
    K = real_array(gains, "gains")
    if K.ndim == 1:
        K = K.reshape(1, -1)
    if K.ndim != 2 or K.shape[1] != 5:
        raise ValueError(f"gains: need 5 values per row, got shape {K.shape}")
    return K


def recovers_batch(params: RobotParams, gains: Any, alpha0: Any, t_final: float = 20.0,
                   tol: float = 1e-2) -> np.ndarray:
    r""":func:`recovers` for many runs at once: gains row ``i`` from the tilt ``alpha0[i]``.

    The N runs of the nonlinear (1.5) with the saturated law (4.1), (4.5) are integrated
    together: one vectorised Dormand–Prince integration with the tableau, error norm and
    step-size control of scipy's RK45 and :func:`recovers`'s tolerances, each run with its own
    time and step size (so each run is the integration :func:`simulate` does, up to
    round-off), and a scan costs a few numpy evaluations per step instead of one ``solve_ivp``
    call per run.  Same criterion as :func:`recovers`.

    Parameters
    ----------
    params : RobotParams
    gains : array_like, shape (5,) or (N, 5)
        k1…k5 of (4.3), one row per run (a single row is used for every run).
    alpha0 : float or array_like, shape (N,)
        The initial tilts (rad); the other states start at 0.
    t_final : float, optional
        Horizon (s), ``> 0``.
    tol : float, optional
        Threshold of the criterion, ``> 0``.

    Returns
    -------
    numpy.ndarray of bool, shape (N,)

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; a number is not real.
    ValueError
        ``gains`` not finite or not 5 per row, the numbers of rows of ``gains`` and of tilts
        differ, ``t_final`` or ``tol`` not positive.
    ArithmeticError
        The integration fails.

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> recovers_batch(p, k, [0.002, 0.004])             # as recovers(): 0.11° yes, 0.23° no
    array([ True, False])
    """
    p = instance(params, RobotParams, "params")
    K = _gain_rows(gains)
    a0 = np.atleast_1d(real_array(alpha0, "alpha0", nonempty=False)).astype(float)
    if a0.ndim != 1 or a0.size == 0:
        raise ValueError("alpha0: need a number or a 1-D array of numbers")
    if K.shape[0] == 1:
        K = np.repeat(K, a0.size, axis=0)
    if K.shape[0] != a0.size:
        raise ValueError(f"gains, alpha0: {K.shape[0]} gain rows for {a0.size} tilts")
    t_final = positive(t_final, "t_final")
    if t_final > _MAX_T_FINAL:
        raise ValueError(f"t_final: {t_final:g} s is out of the supported range (<= "
                         f"{_MAX_T_FINAL:g} s)")
    tol = positive(tol, "tol")
    Y0 = np.zeros((6, a0.size))
    Y0[0] = a0
    Y, fell = _final_states_batch(p, K, Y0, t_final, 1e-7, 1e-9, math.pi / 2)
    small = np.max(np.abs(Y[[0, 1, 3, 4]]), axis=0) < tol
    return ~fell & small


def max_recoverable_tilts(params: RobotParams, gains: Any, hi: float = 0.05,
                          t_final: float = 20.0, rel_tol: float = 1e-2,
                          points: int = 11,
                          progress: Callable[[int, int], object] | None = None) -> np.ndarray:
    r""":func:`max_recoverable_tilt` for each row of ``gains``, all searched at once.

    A k-section instead of a bisection: each round tries ``points`` tilts inside every open
    bracket (the first round 1e-6, ``hi`` and ``points`` tilts between, evenly spaced in
    :math:`\log\alpha_0`; later rounds evenly spaced in :math:`\log\alpha_0` while the
    bracket spans more than a factor 2, in :math:`\alpha_0` after that), all rows' runs in one
    :func:`recovers_batch` integration, and keeps the sub-bracket where "recovers" turns into
    "does not".  Under the assumption of :func:`max_recoverable_tilt` (the recovered tilts are
    an interval :math:`[0,\alpha_{\max})` along this ray) the invariant "``lo`` recovers (or
    is 0), ``up`` does not" holds and each bracket shrinks by a factor ``points + 1`` (in
    length or in log-length) per round, so a handful of rounds reach ``rel_tol``.

    Parameters
    ----------
    params : RobotParams
    gains : array_like, shape (N, 5) or (5,)
        k1…k5 of (4.3), one design per row.
    hi : float, optional
        Upper end of the search (rad), ``> 1e-6``; returned for a row that recovers from it.
    t_final : float, optional
        Horizon of each run (s).
    rel_tol : float, optional
        Stop when a bracket is below ``rel_tol`` times its upper end; ``0 < rel_tol < 1``.
    points : int, optional
        Tilts tried per bracket and round, ``1 <= points <= 64``.
    progress : callable, optional
        Called as ``progress(done, total)`` after each round (one batched integration of the
        saturated equations (1.5), (4.3)); ``total`` is the bound on the rounds that
        ``hi``, ``rel_tol`` and ``points`` imply (:func:`k_section_rounds`), and a search
        that converges sooner ends with ``progress(total, total)``.  E.g. the bar of
        :func:`rootstab_lib.viz.progress`.

    Returns
    -------
    numpy.ndarray
        The largest recovering tilt found per row (0 if even 1e-6 rad is not recovered).

    Raises
    ------
    TypeError, ValueError
        As :func:`recovers_batch`; ``hi`` not above 1e-6; ``rel_tol`` not in (0, 1);
        ``points`` not an integer in [1, 64]; ``progress`` neither callable nor None.

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(float(max_recoverable_tilts(p, k)[0]), 4)     # §7 set 2: 0.17°
    0.003
    """
    p = instance(params, RobotParams, "params")
    K = _gain_rows(gains)
    hi = positive(hi, "hi")
    if hi <= 1e-6:
        raise ValueError(f"hi: must be > 1e-6 rad, got {hi:g}")
    t_final = positive(t_final, "t_final")
    rel_tol = tolerance(rel_tol, "rel_tol")
    points = integer(points, "points", minimum=1, maximum=64)
    progress = callback(progress, "progress")
    total = k_section_rounds(hi, rel_tol, points)
    done = 0
    n = K.shape[0]
    frac = np.arange(1, points + 1) / (points + 1)
    # round 0: 1e-6, ``points`` tilts evenly spaced in log(alpha0), and hi
    tries = np.hstack([np.full((n, 1), 1e-6), np.tile(1e-6 * (hi / 1e-6) ** frac, (n, 1)),
                       np.full((n, 1), hi)])
    lo, up = np.zeros(n), np.full(n, hi)
    open_ = np.ones(n, dtype=bool)
    rows = np.arange(n)
    while rows.size:
        m = tries.shape[1]
        ok = recovers_batch(p, np.repeat(K[rows], m, axis=0), tries.ravel(),
                            t_final).reshape(rows.size, m)
        for j, r in enumerate(rows):
            bad = np.flatnonzero(~ok[j])
            first_bad = bad[0] if bad.size else m   # the interval assumption
            if first_bad > 0:
                lo[r] = tries[j, first_bad - 1]
            if first_bad < m:
                up[r] = tries[j, first_bad]
            if lo[r] == 0.0 or up[r] - lo[r] <= rel_tol * up[r]:
                open_[r] = False       # 1e-6 fails, hi recovers (lo = up = hi) or converged
        rows = np.flatnonzero(open_)
        done = min(done + 1, total)
        if progress is not None:
            progress(total if not rows.size else done, total)
        base = lo[rows]
        wide = (up[rows] / base > 2.0)[:, None]
        tries = np.where(wide, base[:, None] * (up[rows] / base)[:, None] ** frac,
                         base[:, None] + (up[rows] - base)[:, None] * frac)
    return lo


def k_section_rounds(hi: float = 0.05, rel_tol: float = 1e-2, points: int = 11) -> int:
    r"""An upper bound on the rounds of :func:`max_recoverable_tilts` (its progress total).

    Round 0 tries ``points`` tilts in :math:`[10^{-6}, hi]` evenly spaced in
    :math:`\log\alpha_0`, and every round divides the log-length of a bracket by ``points + 1``
    until its ratio is at most 2: :math:`R = \lceil \log(\ln(hi/10^{-6})/\ln 2) /
    \log(points + 1)\rceil` rounds. From then on each round divides the bracket's length by
    ``points + 1`` while its lower end does not decrease, so :math:`(up - lo)/lo`, at most 1,
    shrinks by that factor per round until it is below ``rel_tol`` (which stops the search):
    :math:`\lceil \log(1/rel\_tol) / \log(points + 1)\rceil` more rounds.

    Parameters
    ----------
    hi : float, optional
        Upper end of the search (rad), ``> 1e-6``.
    rel_tol : float, optional
        Relative bracket width at which a search stops, ``0 < rel_tol < 1``.
    points : int, optional
        Tilts per bracket and round, ``1 <= points <= 64``.

    Returns
    -------
    int
        The bound (at least 1).

    Raises
    ------
    TypeError, ValueError
        As :func:`max_recoverable_tilts`.

    Examples
    --------
    >>> k_section_rounds(), k_section_rounds(rel_tol=1e-3)
    (4, 5)
    """
    hi = positive(hi, "hi")
    if hi <= 1e-6:
        raise ValueError(f"hi: must be > 1e-6 rad, got {hi:g}")
    rel_tol = tolerance(rel_tol, "rel_tol")
    points = integer(points, "points", minimum=1, maximum=64)
    log_rounds = max(1, math.ceil(math.log(max(math.log(hi / 1e-6) / math.log(2), 1.0))
                                  / math.log(points + 1)))
    lin_rounds = math.ceil(math.log(1 / rel_tol) / math.log(points + 1))
    return log_rounds + lin_rounds


def design_poles(scale: float, spacing: float) -> np.ndarray:
    r"""The pole family :math:`-s(1 + \delta i)`, i = 0…4, of the chapter's design scans.

    Parameters
    ----------
    scale : float
        :math:`s > 0` (1/s).
    spacing : float
        :math:`\delta \ge 0` (``0``: a 5-fold pole).

    Returns
    -------
    numpy.ndarray
        Shape (5,), real, negative.

    Raises
    ------
    TypeError
        An argument is not a real number.
    ValueError
        ``scale <= 0``, ``spacing < 0``, or not finite.

    Examples
    --------
    >>> design_poles(1.0, 0.01)
    array([-1.  , -1.01, -1.02, -1.03, -1.04])
    """
    scale = positive(scale, "scale")
    spacing = nonnegative(spacing, "spacing")
    return -scale * (1.0 + spacing * np.arange(5))


def recoverable_tilt_scan(params: RobotParams, scales: Sequence[float], spacing: float,
                          t_final: float = 20.0, rel_tol: float = 1e-2,
                          progress: Callable[[int, int], object] | None = None) -> np.ndarray:
    r"""Largest recoverable tilt (rad) for the poles :math:`-s(1 + \delta i)`, i = 0…4, per
    scale ``s`` in ``scales`` (``spacing`` = δ), by :func:`max_recoverable_tilt`.

    Compares how well linear pole-placement designs use the voltage limit with the bound
    ``stabilisable_strip(params).max_tilt`` that no controller can beat.  All scales are
    searched at once by :func:`max_recoverable_tilts` (one batched integration per round).

    Parameters
    ----------
    params : RobotParams
    scales : sequence of float
        The pole scales :math:`s > 0`.
    spacing : float
        :math:`\delta \ge 0` of :func:`design_poles`.
    t_final, rel_tol : float, optional
        As :func:`max_recoverable_tilt` (searched on ``hi = 0.05`` rad).
    progress : callable, optional
        As :func:`max_recoverable_tilts`: ``progress(done, total)`` after each round.

    Returns
    -------
    numpy.ndarray
        One tilt (rad) per scale.

    Raises
    ------
    TypeError
        ``scales`` not a sequence of real numbers; as :func:`max_recoverable_tilt`.
    ValueError
        As :func:`design_poles`, :func:`max_recoverable_tilt`.

    Examples
    --------
    >>> a = recoverable_tilt_scan(RobotParams(), [1.0], 0.01)
    >>> round(float(a[0]), 4)
    0.003
    """
    p = instance(params, RobotParams, "params")
    if isinstance(scales, (str, bytes)) or not hasattr(scales, "__iter__"):
        raise TypeError(f"scales: must be a sequence of numbers (got {type(scales).__name__})")
    scales = real_array(list(scales), "scales", ndim=1)
    for sc in scales:  # every argument is checked before the first (slow) bisection
        positive(sc, "scales")
    spacing = nonnegative(spacing, "spacing")
    t_final = positive(t_final, "t_final")
    rel_tol = tolerance(rel_tol, "rel_tol")
    progress = callback(progress, "progress")
    K = np.array([voltage_gains(p, design_poles(sc, spacing)) for sc in scales])
    return max_recoverable_tilts(p, K, hi=0.05, t_final=t_final, rel_tol=rel_tol,
                                 progress=progress)

