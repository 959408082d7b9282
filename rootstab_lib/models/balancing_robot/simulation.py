r"""The nonlinear robot (1.5) under the saturated voltage law (4.1), (4.5) of Golubev 2003.

* :func:`simulate` → :class:`SimResult` — ``scipy.integrate.solve_ivp`` on the generated
  equations (1.5) with the motor law (4.1) and the voltage limit (4.5);
* :func:`recovers`, :func:`max_recoverable_tilt`, :func:`recoverable_tilt_scan` — the largest
  tilt a linear design of §4 brings back under the voltage limit (the question of §7, to be
  compared with the strip of §5), for the pole family :func:`design_poles`.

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
from typing import Any

import numpy as np

from rootstab_lib.models.balancing_robot.mechanics import _accel, _numeric, _pvals
from rootstab_lib.models.balancing_robot.motor import voltage_gains
from rootstab_lib.models.balancing_robot.params import RobotParams, _gains
from rootstab_lib.validation import (
    instance,
    nonnegative,
    positive,
    real_array,
    real_scalar,
    tolerance,
)

__all__ = ["SimResult", "design_poles", "max_recoverable_tilt", "recoverable_tilt_scan",
           "recovers", "simulate"]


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
                          t_final: float = 20.0, rel_tol: float = 1e-2) -> np.ndarray:
    r"""Largest recoverable tilt (rad) for the poles :math:`-s(1 + \delta i)`, i = 0…4, per
    scale ``s`` in ``scales`` (``spacing`` = δ), by :func:`max_recoverable_tilt`.

    Compares how well linear pole-placement designs use the voltage limit with the bound
    ``stabilisable_strip(params).max_tilt`` that no controller can beat.

    Parameters
    ----------
    params : RobotParams
    scales : sequence of float
        The pole scales :math:`s > 0`.
    spacing : float
        :math:`\delta \ge 0` of :func:`design_poles`.
    t_final, rel_tol : float, optional
        As :func:`max_recoverable_tilt` (searched on ``hi = 0.05`` rad).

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
    out = []
    for sc in scales:
        k = voltage_gains(p, design_poles(sc, spacing))
        out.append(max_recoverable_tilt(p, k, hi=0.05, t_final=t_final, rel_tol=rel_tol))
    return np.array(out)

