r"""The special motions 1°–4° of §1 of Golubev 2003 and the manoeuvre (1.6)–(1.10).

* 1° constant tilt: :func:`hold_tilt_torque` (the computed torque), the corrected
  :func:`beta_ddot_constant_tilt` and the consistency condition :func:`phi_ddot_consistency`
  (2° is its case α = 0);
* 4° the manoeuvre with the harmonic tilt (1.7): the full equation (1.6) integrated by
  :func:`beta_prescribed_alpha`, the paper's approximation (1.10) :func:`maneuver_increment`.

Examples
--------
>>> round(maneuver_increment(RobotParams(), 0.01, 5.0), 5)
-0.18588
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from rootstab_lib.models.balancing_robot.mechanics import _numeric, _pvals
from rootstab_lib.models.balancing_robot.params import RobotParams
from rootstab_lib.validation import instance, integer, positive, real_array, real_scalar

__all__ = ["beta_ddot_constant_tilt", "beta_prescribed_alpha", "hold_tilt_torque",
           "maneuver_increment", "phi_ddot_consistency"]


def hold_tilt_torque(params: RobotParams) -> Callable[[float, np.ndarray], float]:
    r"""The torque :math:`Q(t, y)` that keeps :math:`\ddot\alpha = 0` (computed torque).

    From the full equations ``mass · q̈ = forcing + (0,0,Q)`` with :math:`\ddot\alpha = 0`: the
    second equation gives :math:`\ddot\beta`, the first :math:`\ddot\varphi` (the paper's
    "consistency condition" of 1°), the third then :math:`Q`.  Exact (no linearisation):
    the torque makes :math:`\ddot\alpha = 0` an identity of (1.5), so a motion started with
    :math:`\dot\alpha = 0` keeps α constant up to the integrator's error.

    Parameters
    ----------
    params : RobotParams

    Returns
    -------
    callable ``(t, y) -> float``
        The torque for :func:`simulate`'s ``torque`` argument (``y = (α, β, φ, α̇, β̇, φ̇)``).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.

    Examples
    --------
    >>> from rootstab_lib.models.balancing_robot import simulate
    >>> p = RobotParams()
    >>> r = simulate(p, None, {"alpha": 0.1}, 0.5, torque=hold_tilt_torque(p))
    >>> bool(abs(r.alpha[-1] - 0.1) < 1e-6)
    True
    """
    p = instance(params, RobotParams, "params")
    mf = _numeric().mf
    pv = _pvals(p)

    def Q(t: float, y: np.ndarray) -> float:
        m11, m12, m13, m22, m23, m33, f1, f2, f3 = mf(y[0], y[1], y[3], y[4], y[5], *pv)
        bdd = f2 / m22
        pdd = (f1 - m12 * bdd) / m13
        return m13 * 0.0 + m23 * bdd + m33 * pdd - f3

    return Q


def beta_ddot_constant_tilt(params: RobotParams, alpha: Any) -> Any:
    r"""1° corrected: :math:`\ddot\beta = -gc\sin\alpha/(Ra'_{\beta\beta})` at constant α.

    (The paper prints it without the minus sign; its own text — the cylinder accelerates
    positively for α > 0 — needs the minus.)  From the second equation of (1.5) with
    :math:`\dot\alpha = \ddot\alpha = 0`, where :math:`a'_{\beta\beta} =
    2c(1+\cos\alpha) + e`.

    Parameters
    ----------
    params : RobotParams
    alpha : float or array_like
        The constant tilt (rad).

    Returns
    -------
    float or numpy.ndarray
        :math:`\ddot\beta` (rad/s²).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; ``alpha`` not numeric.
    ValueError
        ``alpha`` not finite.

    Examples
    --------
    >>> round(float(beta_ddot_constant_tilt(RobotParams(), 0.2)), 3)   # < 0 for alpha > 0
    -8.012
    """
    p = instance(params, RobotParams, "params")
    al = real_array(alpha, "alpha", nonempty=False)
    return -p.g * p.c * np.sin(al) / (p.R * (2 * p.c * (1 + np.cos(al)) + p.e))


def phi_ddot_consistency(params: RobotParams, alpha: float, beta: float, beta_ddot: float) -> float:
    r"""1°: :math:`\ddot\varphi` from :math:`-a'_{\alpha\beta}\ddot\beta = -a_{\alpha\varphi}
    \ddot\varphi + (g/R)I` (for α = 0 it is 2°:
    :math:`\ddot\varphi = -gc\beta/(Ra_{\alpha\varphi})`), where :math:`I = b\sin\alpha -
    c\beta\cos\alpha` and :math:`a'_{\alpha\beta} = \kappa(1+\cos\alpha) +
    c\beta\sin\alpha + e` (the first equation of (1.5) at :math:`\dot\alpha = \ddot\alpha =
    0`, :math:`\dot\beta = 0`).

    Parameters
    ----------
    params : RobotParams
    alpha, beta : float
        The constant tilt and the rolling angle (rad).
    beta_ddot : float
        :math:`\ddot\beta` (rad/s²), e.g. :func:`beta_ddot_constant_tilt`.

    Returns
    -------
    float
        :math:`\ddot\varphi` (rad/s²).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; a value is not a real number.
    ValueError
        A value is not finite.

    Examples
    --------
    >>> p = RobotParams()
    >>> round(phi_ddot_consistency(p, 0.0, 0.1, 0.0), 4)      # 2°: -g c beta / (R a_alpha_phi)
    -8.4483
    >>> round(-p.g * p.c * 0.1 / (p.R * p.a_ap), 4)
    -8.4483
    """
    p = instance(params, RobotParams, "params")
    alpha, beta = real_scalar(alpha, "alpha"), real_scalar(beta, "beta")
    beta_ddot = real_scalar(beta_ddot, "beta_ddot")
    I = p.b * math.sin(alpha) - p.c * beta * math.cos(alpha)
    A_ab = p.kappa * (1 + math.cos(alpha)) + p.c * beta * math.sin(alpha) + p.e
    return (A_ab * beta_ddot + p.g / p.R * I) / p.a_ap


def beta_prescribed_alpha(params: RobotParams, alpha0: float, omega: float, beta0: float = 0.0,
                          beta_dot0: float = 0.0, t_final: float | None = None,
                          n: int = 201) -> tuple[np.ndarray, np.ndarray]:
    r"""Integrate the full (1.6) for β with the harmonic tilt (1.7) :math:`\alpha =
    \alpha_0\cos\omega t`; default horizon the manoeuvre time :math:`\pi/\omega`.

    (1.6) is the second Lagrange equation (generated), solved for :math:`\ddot\beta`.
    Integrated with ``solve_ivp`` at rtol 1e-10, so it is the reference for the approximate
    (1.10) (:func:`maneuver_increment`).

    Parameters
    ----------
    params : RobotParams
    alpha0 : float
        Amplitude of the tilt (rad).
    omega : float
        Frequency (1/s), ``> 0``.
    beta0, beta_dot0 : float, optional
        Initial β and β̇.
    t_final : float, optional
        Horizon (s), ``> 0``; default :math:`\pi/\omega`.
    n : int, optional
        Number of output times, ``>= 2``.

    Returns
    -------
    t, beta : numpy.ndarray
        Shape (n,).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; a value is not a real number; ``n`` not an
        int.
    ValueError
        A value is not finite; ``omega`` or ``t_final`` not positive; ``n < 2``.

    Examples
    --------
    >>> p = RobotParams()
    >>> t, beta = beta_prescribed_alpha(p, 0.01, 5.0)
    >>> round(float(beta[-1]), 5), round(maneuver_increment(p, 0.01, 5.0), 5)
    (-0.18588, -0.18588)
    """
    from scipy.integrate import solve_ivp

    p = instance(params, RobotParams, "params")
    alpha0, beta0, beta_dot0 = (real_scalar(alpha0, "alpha0"), real_scalar(beta0, "beta0"),
                                real_scalar(beta_dot0, "beta_dot0"))
    omega = positive(omega, "omega")
    T = math.pi / omega if t_final is None else positive(t_final, "t_final")
    if T > 1e4:  # would integrate (practically) forever at rtol 1e-10
        raise ValueError(f"omega, t_final: the horizon {T:g} s (t_final, default pi/omega) is "
                         "out of the supported range (<= 1e4 s)")
    n = integer(n, "n", minimum=2, maximum=1_000_000)
    mf = _numeric().mf
    pv = _pvals(p)

    def rhs(t: float, y: Any) -> list[float]:
        al = alpha0 * math.cos(omega * t)
        ad = -alpha0 * omega * math.sin(omega * t)
        add = -omega ** 2 * al
        m11, m12, m13, m22, m23, m33, f1, f2, f3 = mf(al, y[0], ad, y[1], 0.0, *pv)
        return [y[1], (f2 - m12 * add) / m22]

    t = np.linspace(0.0, T, n)
    sol = solve_ivp(rhs, (0.0, T), [beta0, beta_dot0], t_eval=t, rtol=1e-10, atol=1e-12)
    return sol.t, sol.y[0]


def maneuver_increment(params: RobotParams, alpha0: float, omega: float,
                       beta_dot0: float = 0.0) -> float:
    r"""(1.10): :math:`\beta(t_1)-\beta_0 = -\frac{2\alpha_0}{4c+e}\big(\frac{gc}{R\omega^2}
    + 2\kappa + e\big) + \frac{\pi\dot\beta_0}{\omega}`.

    The paper's approximation of the increment of β over the manoeuvre :math:`t_1 =
    \pi/\omega` (linear in :math:`\alpha_0`; its error is :math:`O(\alpha_0^2)`, compared
    with :func:`beta_prescribed_alpha` in the tests).

    Parameters
    ----------
    params : RobotParams
    alpha0 : float
        Amplitude of the tilt (rad).
    omega : float
        Frequency (1/s), ``> 0``.
    beta_dot0 : float, optional
        Initial β̇.

    Returns
    -------
    float
        :math:`\beta(t_1) - \beta_0` (rad).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; a value is not a real number.
    ValueError
        A value is not finite; ``omega <= 0``.

    Examples
    --------
    >>> round(maneuver_increment(RobotParams(), 0.01, 5.0, beta_dot0=0.1), 5)
    -0.12305
    """
    p = instance(params, RobotParams, "params")
    alpha0, beta_dot0 = real_scalar(alpha0, "alpha0"), real_scalar(beta_dot0, "beta_dot0")
    omega = positive(omega, "omega")
    return (-2 * alpha0 / (4 * p.c + p.e) * (p.g * p.c / (p.R * omega ** 2) + 2 * p.kappa + p.e)
            + math.pi * beta_dot0 / omega)

