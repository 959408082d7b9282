r"""§5 of Golubev 2003: the stabilisable region under the voltage limit (4.5).

* the paper's coefficients of the strip (5.14) (:func:`region_coefficients_paper`) and
  their correction (:func:`region_coefficients`), both as :class:`RegionCoefficients`;
* the exact null-controllable strip of the 5-state model with the motor's back-EMF
  (:func:`stabilisable_strip` → :class:`Strip`), checked by linear programming
  (:func:`min_control_amplitude`);
* the relay law after (5.13) for the unstable coordinate (:func:`relay_trajectory`).

Examples
--------
>>> st = stabilisable_strip(RobotParams())
>>> round(float(st.max_tilt), 5)                # rad; §7 claims the whole (-π/2, π/2)
0.03246
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from rootstab_lib.models.balancing_robot.linear import linear_model, mu_roots
from rootstab_lib.models.balancing_robot.params import RobotParams
from rootstab_lib.validation import instance, integer, positive, real_array, real_scalar

__all__ = ["RegionCoefficients", "RelayTrajectory", "Strip", "min_control_amplitude",
           "region_coefficients", "region_coefficients_paper", "relay_trajectory",
           "stabilisable_strip"]


class RegionCoefficients(NamedTuple):
    r"""The coefficients :math:`(a_\alpha, a_\beta)` (V/rad) of the strip (5.14) of Golubev
    2003.  A tuple: ``aa, ab = region_coefficients(...)`` works.

    Parameters
    ----------
    a_alpha, a_beta : float
        The weights of :math:`\alpha + \dot\alpha/\sqrt{\mu_2}` and
        :math:`\beta + \dot\beta/\sqrt{\mu_2}`.

    Examples
    --------
    >>> round(region_coefficients(RobotParams()).a_beta, 3)
    -4.224
    """

    a_alpha: float
    a_beta: float


def region_coefficients_paper(params: RobotParams) -> RegionCoefficients:
    r"""(a_α, a_β) by the paper's printed formulas after (5.14) (reproduces a_β ≈ −4.45 of §7).

    :math:`a_\beta = \mu_1Ra_{\varphi\varphi}/((\mu_2-\mu_1)gc|c_1|a_{\alpha\varphi}
    a_{\beta\beta})`, :math:`a_\alpha = (a_\beta/a_{\beta\beta})(a_{\alpha\beta} -
    gc/(\mu_1R))`.  These formulas are wrong (see :func:`region_coefficients`); kept to
    reproduce the printed numbers of §7.

    Parameters
    ----------
    params : RobotParams

    Returns
    -------
    RegionCoefficients

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.

    Examples
    --------
    >>> [round(v, 2) for v in region_coefficients_paper(RobotParams())]  # §7 prints -3.6, -4.45
    [-58.7, -4.45]
    """
    p = instance(params, RobotParams, "params")
    mu1, mu2 = mu_roots(p)
    ab = mu1 * p.R * p.a_pp / ((mu2 - mu1) * p.g * p.c * abs(p.c1) * p.a_ap * p.a_bb)
    aa = ab / p.a_bb * (p.a_ab - p.g * p.c / (mu1 * p.R))
    return RegionCoefficients(aa, ab)


def region_coefficients(params: RobotParams) -> RegionCoefficients:
    r"""Corrected (a_α, a_β) of (5.14): the strip :math:`|a_\beta(\beta+\dot\beta/\sqrt{\mu_2})
    - a_\alpha(\alpha+\dot\alpha/\sqrt{\mu_2})| < u_0` at :math:`\dot\varphi = 0`.

    The unstable principal coordinate of (5.1) is :math:`\eta = v_2^{\mathsf T}K_2q` with
    :math:`v_2 = (\mu_2a_{\beta\beta},\ \mu_2a_{\alpha\beta}-gc/R)` and :math:`K_2` the matrix
    of (5.1); it obeys :math:`\ddot\eta = \mu_2\eta + \mu_2a_{\beta\beta}U` exactly (the
    paper's (5.4)), and (5.12) gives :math:`|\eta+\dot\eta/\sqrt{\mu_2}| <
    a_{\beta\beta}|U|_{\max}`.  Since :math:`K_2v_2 = P_2v_2/\mu_2`,

    .. math:: a_\beta = -\frac{gca_{\varphi\varphi}}{R|a_{\alpha\varphi}c_1|},\qquad
              a_\alpha = a_\beta\Big(\frac{ba_{\beta\beta}-ca_{\alpha\beta}}{ca_{\beta\beta}}
              + \frac{gc}{R\mu_2a_{\beta\beta}}\Big)

    (sign chosen as the paper's).  This is exact for the 5-state voltage model when
    :math:`c_2 = 0`; :func:`stabilisable_strip` gives it with the back-EMF.

    Parameters
    ----------
    params : RobotParams

    Returns
    -------
    RegionCoefficients

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.

    Examples
    --------
    >>> [round(v, 3) for v in region_coefficients(RobotParams())]
    [-55.669, -4.224]
    """
    p = instance(params, RobotParams, "params")
    _, mu2 = mu_roots(p)
    ab = -p.g * p.c * p.a_pp / (p.R * abs(p.a_ap * p.c1))
    aa = ab * ((p.b * p.a_bb - p.c * p.a_ab) / (p.c * p.a_bb) + p.g * p.c / (p.R * mu2 * p.a_bb))
    return RegionCoefficients(aa, ab)


@dataclass(frozen=True)
class Strip:
    r"""The null-controllable set :math:`\{x: |w\cdot x| < u_0\}` of the 5-state linear model.

    Parameters
    ----------
    w : numpy.ndarray
        Row over :math:`(\alpha,\beta,\dot\alpha,\dot\beta,\dot\varphi)` (V per unit),
        shape (5,).
    s_plus : float
        The unstable eigenvalue (1/s).
    u0 : float
        The voltage limit (V).

    Examples
    --------
    >>> st = stabilisable_strip(RobotParams())
    >>> round(float(st.w[4]), 4)                        # the phi_dot weight is c2/c1
    -0.95
    """

    w: np.ndarray
    s_plus: float
    u0: float

    @property
    def max_tilt(self) -> float:
        """Largest :math:`|\\alpha|` (rad) of a stabilisable state at rest (β = α̇ = β̇ = φ̇ = 0)."""
        return self.u0 / abs(self.w[0])

    def contains(self, x: Any) -> Any:
        r"""Whether the state(s) ``x`` lie in the strip, :math:`|w\cdot x| < u_0`.

        Parameters
        ----------
        x : array_like
            A state (5 values) or an array of states (last axis of length 5).

        Returns
        -------
        bool or numpy.ndarray of bool

        Raises
        ------
        TypeError
            ``x`` is not numeric.
        ValueError
            ``x`` is not finite or its last axis is not of length 5.

        Examples
        --------
        >>> stabilisable_strip(RobotParams()).contains([[0.01, 0, 0, 0, 0], [0.1, 0, 0, 0, 0]])
        array([ True, False])
        """
        x = real_array(x, "x", nonempty=False)
        if x.ndim == 0 or x.shape[-1] != 5:
            raise ValueError(f"x: need 5 values (alpha, beta, alpha_dot, beta_dot, phi_dot) "
                             f"on the last axis, got shape {x.shape}")
        return np.abs(x @ self.w) < self.u0


def stabilisable_strip(params: RobotParams) -> Strip:
    r"""Exact null-controllable set of the 5-state linear voltage model with :math:`|u|\le u_0`.

    The open-loop matrix of :func:`linear_model` (``"voltage"``, back-EMF included) has exactly
    one eigenvalue :math:`s_+ > 0`; the others have :math:`\operatorname{Re} s \le 0`.  With
    :math:`\ell` its left eigenvector, :math:`z = \ell x` obeys
    :math:`\dot z = s_+z + (\ell B)u`, so :math:`|z| \ge |\ell B|u_0/s_+` can never be
    brought to 0 (:math:`|z|` does not decrease); conversely every state with
    :math:`|z| < |\ell B|u_0/s_+` is null controllable (a controllable system whose other
    eigenvalues lie in the closed left half-plane is null controllable with bounded controls —
    Hu & Lin's theorem for one unstable real pole), which :func:`min_control_amplitude`
    confirms numerically.  Normalised here as :math:`|w\cdot x| < u_0`,
    :math:`w = s_+\ell/(\ell B)`.

    Parameters
    ----------
    params : RobotParams

    Returns
    -------
    Strip

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.
    ValueError
        The open-loop model has no, or more than one, unstable eigenvalue, or its unstable
        mode is not controllable (then no strip describes the set).

    Examples
    --------
    >>> st = stabilisable_strip(RobotParams())
    >>> round(float(st.max_tilt), 5)
    0.03246
    >>> bool(st.contains([0.03, 0, 0, 0, 0])), bool(st.contains([0.04, 0, 0, 0, 0]))
    (True, False)
    """
    p = instance(params, RobotParams, "params")
    A, B = linear_model(p, "voltage")
    ev, W = np.linalg.eig(A.T)
    i = int(np.argmax(ev.real))
    s = float(ev[i].real)
    if not s > 0:
        raise ValueError("params: the open-loop model has no unstable eigenvalue")
    if np.sum(ev.real > 1e-9 * max(1.0, s)) != 1:
        raise ValueError("params: more than one unstable eigenvalue")
    ell = np.real(W[:, i])
    lb = float(ell @ B[:, 0])
    if abs(lb) < 1e-14 * np.linalg.norm(ell) * np.linalg.norm(B):
        raise ValueError("params: the unstable mode is not controllable")
    w = s * ell / lb
    if w[0] > 0:
        w = -w  # sign as the paper's a_alpha < 0 convention: w = (-a_alpha, a_beta, ...)
    return Strip(w=w, s_plus=s, u0=p.u0)


def min_control_amplitude(params: RobotParams, x0: Any, horizon: float = 16.0,
                          n_steps: int = 800) -> float:
    r"""Smallest :math:`\max|u|` of a piecewise-constant voltage that brings ``x0`` to 0 exactly.

    A linear program (``scipy.optimize.linprog``, HiGHS) on the zero-order-hold discretisation
    of the 5-state voltage model over ``horizon`` seconds: minimise :math:`t` subject to
    :math:`x_N = 0`, :math:`|u_k| \le t`.  ``x0`` is null controllable with :math:`|u|\le u_0`
    on this grid iff the result is :math:`\le u_0`; piecewise-constant controls are a subset of
    all controls, so the result is an upper bound of the true one and tends to it as the grid
    refines and the horizon grows.  An independent check of :func:`stabilisable_strip`.

    Parameters
    ----------
    params : RobotParams
    x0 : array_like of 5 floats
        The initial state :math:`(\alpha,\beta,\dot\alpha,\dot\beta,\dot\varphi)`.
    horizon : float, optional
        The time (s) allowed to reach 0; ``> 0``.
    n_steps : int, optional
        Number of constant pieces of the control; ``>= 5`` (the state dimension).

    Returns
    -------
    float
        The least :math:`\max_k|u_k|` (V).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; ``horizon`` not a real number; ``n_steps``
        not an int.
    ValueError
        ``x0`` not 5 finite values; ``horizon <= 0``; ``n_steps < 5``.
    ArithmeticError
        The linear program fails (it is always feasible, so this signals a numerical failure).

    Examples
    --------
    >>> p = RobotParams()
    >>> a = min_control_amplitude(p, [0.01, 0, 0, 0, 0])
    >>> w = stabilisable_strip(p).w
    >>> bool(abs(a - 0.01 * abs(w[0])) < 1e-6 * a)     # = |w·x|: the strip is exact
    True
    """
    from scipy.linalg import expm
    from scipy.optimize import linprog

    p = instance(params, RobotParams, "params")
    x0 = real_array(x0, "x0", nonempty=False).ravel()
    if x0.shape != (5,):
        raise ValueError(f"x0: need 5 values (alpha, beta, alpha_dot, beta_dot, phi_dot), "
                         f"got {x0.size}")
    horizon = positive(horizon, "horizon")
    n_steps = integer(n_steps, "n_steps", minimum=5, maximum=100_000)
    A, B = linear_model(p, "voltage")
    h = horizon / n_steps
    E = expm(np.block([[A, B], [np.zeros((1, 6))]]) * h)
    Ad, Bd = E[:5, :5], E[:5, 5]
    cols = np.empty((5, n_steps))
    v = Bd.copy()
    for k in range(n_steps - 1, -1, -1):
        cols[:, k] = v
        v = Ad @ v
    xN0 = np.linalg.matrix_power(Ad, n_steps) @ x0
    scale = np.linalg.norm(cols, axis=1)
    scale[scale == 0] = 1.0
    A_eq = np.hstack([cols / scale[:, None], np.zeros((5, 1))])
    b_eq = -xN0 / scale
    # |u_k| <= t  <=>  u_k - t <= 0, -u_k - t <= 0
    I = np.eye(n_steps)
    A_ub = np.block([[I, -np.ones((n_steps, 1))], [-I, -np.ones((n_steps, 1))]])
    b_ub = np.zeros(2 * n_steps)
    cost = np.zeros(n_steps + 1)
    cost[-1] = 1.0
    res = linprog(cost, A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq,
                  bounds=[(None, None)] * n_steps + [(0, None)], method="highs")
    if res.status != 0:
        raise ArithmeticError(f"linprog failed: {res.message}")
    return float(res.x[-1])



class RelayTrajectory(NamedTuple):
    """A run of the relay law of §5 (after (5.13) of Golubev 2003); see
    :func:`relay_trajectory`.  A tuple: ``xi, xi_dot, reached = relay_trajectory(...)``.

    Parameters
    ----------
    xi, xi_dot : numpy.ndarray
        The trajectory (every 10th step, and the last one).
    reached : bool
        Whether it reached the neighbourhood of 0 given by ``stop``.

    Examples
    --------
    >>> relay_trajectory(11.5, -2.0, 3.0, 0.1, -0.3).reached
    True
    """

    xi: np.ndarray
    xi_dot: np.ndarray
    reached: bool


def relay_trajectory(mu2: float, u_minus: float, u_plus: float, xi0: float, xi_dot0: float,
                     t_final: float = 6.0, dt: float = 2e-4,
                     stop: float = 2e-3) -> RelayTrajectory:
    r"""The relay law after (5.13) for :math:`\ddot\xi - \mu_2\xi = u`, :math:`u_-\le u\le u_+`.

    Switching line :math:`\dot\xi_s(\xi) = \sigma_-` for :math:`\xi<0`, :math:`-\sigma_+`
    for :math:`\xi\ge0`, :math:`\sigma_\pm = \{\mu_2[(\xi-\bar u_\pm)^2 - \bar
    u_\pm^2]\}^{1/2}`, :math:`\bar u_\pm = -u_\pm/\mu_2`; :math:`u = u_+` below it (and on
    its lower branch), :math:`u_-` above — with the *current* :math:`\xi` (the paper prints
    :math:`\xi_0`).  Semi-implicit Euler with step ``dt``; stops when
    :math:`|\xi| <` ``stop`` and :math:`|\dot\xi| < 10\,`\ ``stop``.
    Correct because each branch of the switching line is the trajectory of an extreme
    control that ends at the origin (:math:`\dot\xi^2 = \mu_2[(\xi-\bar u)^2 - \bar u^2]` is
    the energy integral of :math:`\ddot\xi = \mu_2(\xi - \bar u)` through 0): the relay
    brings the state onto a branch with one extreme control, then slides along it to 0 with
    the other — the bang-bang synthesis of the paper, which works from the region (5.12),
    :math:`\bar u_+ < \xi + \dot\xi/\sqrt{\mu_2} < \bar u_-` (confirmed by the tests from
    states inside and outside it).

    Parameters
    ----------
    mu2 : float
        :math:`\mu_2 > 0` of (2.3).
    u_minus, u_plus : float
        The control bounds, :math:`u_- < 0 < u_+`.
    xi0, xi_dot0 : float
        The initial state.
    t_final : float, optional
        Horizon (s), ``> 0``.
    dt : float, optional
        Step (s), ``0 < dt <= t_final``.
    stop : float, optional
        Radius of the target neighbourhood, ``> 0``.

    Returns
    -------
    RelayTrajectory

    Raises
    ------
    TypeError
        An argument is not a real number.
    ValueError
        An argument is not finite or violates the bounds above.

    Examples
    --------
    >>> xi, xi_dot, reached = relay_trajectory(11.5, -2.0, 3.0, 0.1, -0.3)
    >>> reached
    True
    """
    mu2, up = positive(mu2, "mu2"), positive(u_plus, "u_plus")
    um = real_scalar(u_minus, "u_minus")
    if not um < 0:
        raise ValueError(f"u_minus: must be < 0 (got {um})")
    ubm, ubp = -um / mu2, -up / mu2
    xi, xid = real_scalar(xi0, "xi0"), real_scalar(xi_dot0, "xi_dot0")
    t_final, dt, stop = positive(t_final, "t_final"), positive(dt, "dt"), positive(stop, "stop")
    if not dt <= t_final:
        raise ValueError(f"dt: must be in (0, t_final] (got {dt})")
    if t_final / dt > 1e7:
        raise ValueError(f"dt: t_final / dt must be <= 1e7 steps (got {t_final / dt:g})")
    n = int(t_final / dt)
    xs, xds = [xi], [xid]
    reached = False
    for i in range(n):
        if xi < 0:
            sw = math.sqrt(max(mu2 * ((xi - ubm) ** 2 - ubm ** 2), 0.0))
        else:
            sw = -math.sqrt(max(mu2 * ((xi - ubp) ** 2 - ubp ** 2), 0.0))
        u = up if (xid < sw or (xid == sw and sw < 0)) else um
        xid += (mu2 * xi + u) * dt
        xi += xid * dt
        if i % 10 == 0:
            xs.append(xi)
            xds.append(xid)
        if abs(xi) < stop and abs(xid) < 10 * stop:
            reached = True
            break
        if abs(xi) > 1e3:
            break
    xs.append(xi)
    xds.append(xid)
    return RelayTrajectory(np.array(xs), np.array(xds), reached)

