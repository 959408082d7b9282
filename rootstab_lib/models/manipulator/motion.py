"""State space and free motion of the linear model in deviations (Borovoy 1990, eqs. (1.1)–(1.2)).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rootstab_lib.models.manipulator.params import ManipulatorParams
from rootstab_lib.validation import instance, nonnegative, real_array, real_scalar

__all__ = [
    "state_matrix",
    "time_response",
]



# --------------------------------------------------------------------------------------------
# state space and time responses (the linear model in deviations)
# --------------------------------------------------------------------------------------------
def state_matrix(params: ManipulatorParams, kappa1: float, kappa2: float, kappa3: float,
                 nu: float) -> np.ndarray:
    r"""State matrix of the motion in deviations, state :math:`(\xi, \dot\xi, \eta, \dot\eta, w)`.

    Written directly from (1.1)–(1.2) (an independent route to (1.7)):
    :math:`J_2\ddot\xi = -\sigma\dot\xi + \rho^2\nu\eta + \beta w`,
    :math:`\ddot\eta = -\ddot\xi - (\nu/m)\eta`,
    :math:`\tau\dot w = -w - k[\kappa_1(\xi - \kappa_3\eta) + \kappa_2\dot\xi]`.

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters.
    kappa1, kappa2, kappa3 : real
        The gains of (1.2).
    nu : real
        Sensor stiffness, N/m (>= 0).

    Returns
    -------
    ndarray, shape (5, 5)
        Its characteristic polynomial is (1.7) times :math:`\lambda^0` (checked in the tests).

    Raises
    ------
    TypeError
        If ``params`` is not ManipulatorParams or a gain is not real.
    ValueError
        If a gain is not finite or ``nu < 0``.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> state_matrix(p, 1, 1, 1, 1).shape
    (5, 5)
    """
    instance(params, ManipulatorParams, "params")
    for n, v in (("kappa1", kappa1), ("kappa2", kappa2), ("kappa3", kappa3)):
        real_scalar(v, n)
    nonnegative(nu, "nu")
    p = params
    J2, s, b = float(p.J2), float(p.sigma), float(p.beta)
    r2nu = float(p.rho) ** 2 * nu
    Ax = np.zeros((5, 5))
    Ax[0, 1] = 1
    Ax[1] = [0, -s / J2, r2nu / J2, 0, b / J2]
    Ax[2, 3] = 1
    Ax[3] = -Ax[1]
    Ax[3, 2] -= nu / float(p.m)
    Ax[4] = np.array([-p.k * kappa1, -p.k * kappa2, p.k * kappa1 * kappa3, 0, -1]) / p.tau
    return Ax


def time_response(params: ManipulatorParams, kappa1: float, kappa2: float, kappa3: float,
                  nu: float, t: Any, x0: Any = (1e-3, 0, 0, 0, 0)) -> np.ndarray:
    r"""Free motion of the linear model in deviations, :math:`x(t) = e^{At}x_0`.

    Returns an array of shape ``(len(t), 5)`` (columns ξ [m], ξ' [m/s], η [m], η' [m/s], w [V]).
    Computed by eigen-decomposition (with a matrix-exponential fallback for defective A).

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters.
    kappa1, kappa2, kappa3 : real
        The gains of (1.2).
    nu : real
        Sensor stiffness, N/m.
    t : array_like
        Non-empty 1-D array of times, s.
    x0 : array_like
        Initial state (5 numbers).

    Returns
    -------
    numpy.ndarray
        Shape ``(len(t), 5)``: columns ξ [m], ξ' [m/s], η [m], η' [m/s], w [V].

    Raises
    ------
    TypeError, ValueError
        As :func:`state_matrix`; ValueError for a bad ``t`` or ``x0``.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> time_response(p, 0, 0, 1, 1, [0.0, 1.0]).shape
    (2, 5)
    """
    from scipy.linalg import expm

    Ax = state_matrix(params, kappa1, kappa2, kappa3, nu)
    t = real_array(t, "t", ndim=1)
    x0 = real_array(x0, "x0", ndim=1)
    if x0.shape != (5,):
        raise ValueError(f"x0: must be 5 finite numbers (got {x0.size})")
    w, V = np.linalg.eig(Ax)
    if np.linalg.cond(V) < 1e10:
        c = np.linalg.solve(V, x0)
        return np.real((V[None, :, :] * (np.exp(np.outer(t, w)) * c)[:, None, :]).sum(axis=2))
    return np.array([expm(Ax * ti) @ x0 for ti in t])
