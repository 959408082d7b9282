"""Parameters of the manipulator and its reduced constants (Borovoy 1990, §1).

The physical parameters of eq. (1.1), the reduced constants :math:`J_1, J_2, \\sigma,
\\beta` of eq. (1.4), the gains <-> :math:`\\gamma_i` map of eq. (1.5) and
:math:`K = \\nu J_1/(mJ_2)` of eq. (1.8).
"""

from __future__ import annotations

import numbers
from dataclasses import dataclass, fields
from fractions import Fraction
from typing import Any

from rootstab_lib.validation import (
    in_supported_range,
    instance,
    physical_fields,
    positive,
    real_array,
    real_scalar,
    tolerance,
)

__all__ = [
    "ManipulatorParams",
    "Plant",
    "gains_to_gammas",
    "gammas_to_gains",
    "K_from_nu",
    "nu_from_K",
]



# --------------------------------------------------------------------------------------------
# parameters
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ManipulatorParams:
    r"""Physical parameters of the manipulator of Borovoy 1990 (eq. (1.1)), SI units.

    Parameters
    ----------
    M : float
        Mass of the rod, kg (> 0).
    m : float
        Mass of the end effector, kg (> 0; it makes :math:`J_1 > J_2`, condition (1.6)).
    J : float
        Moment of inertia of the motor shaft (rotor), kg·m² (> 0).
    rho : float
        Gear constant :math:`\rho = r/Z`, m/rad (> 0): :math:`x = \rho\varphi`.
    theta : float
        Viscous friction coefficient of the rod, N·s/m (>= 0).
    c1 : float
        Motor constant: torque per volt of winding voltage, N·m/V (> 0).
    c2 : float
        Motor constant: back-EMF and friction damping, N·m·s/rad (>= 0).
    tau : float
        Amplifier time constant, s (> 0).
    k : float
        Amplifier gain, V/V (> 0).

    Raises
    ------
    TypeError
        If a parameter is not a real number.
    ValueError
        If a parameter is not finite or out of its range, or :math:`\sigma = 0`.

    Notes
    -----
    :math:`\sigma = c_2 + \rho^2\theta` must be positive (some damping), otherwise
    :math:`A = a_1 - b_1 = \sigma(J_1-J_2)/(J_1J_2)` vanishes and the crossing equation (3.2)
    degenerates.

    Examples
    --------
    >>> ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1).J1
    3
    >>> ManipulatorParams(M=1, m=0, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    Traceback (most recent call last):
    ...
    ValueError: m: must be finite and > 0 (got 0.0)
    """

    M: float
    m: float
    J: float
    rho: float
    theta: float
    c1: float
    c2: float
    tau: float
    k: float

    def __post_init__(self) -> None:
        physical_fields(self, positive=("M", "m", "J", "rho", "c1", "tau", "k"),
                        nonnegative=("theta", "c2"), exact=True)
        if self.sigma == 0:
            raise ValueError("c2, theta: sigma = c2 + rho^2 theta must be > 0 (no damping at all)")
        if not self.J2 < self.J1:  # m > 0, so only float rounding can make J1 = J2
            raise ValueError("m, M, J, rho: rho^2 m is below the rounding of J + rho^2 M (J1 = J2 "
                             "in float arithmetic): out of the supported range")
        for name, v in (("J1", self.J1), ("J2", self.J2), ("sigma", self.sigma),
                        ("beta", self.beta)):
            try:
                in_supported_range(v, name)
            except ValueError as exc:
                raise ValueError(f"params: the reduced constant of eq. (1.4) {exc}") from None

    @property
    def J1(self) -> Any:
        """:math:`J_1 = J + \\rho^2(M+m)`, kg·m² (eq. (1.4))."""
        return self.J + self.rho**2 * (self.M + self.m)

    @property
    def J2(self) -> Any:
        """:math:`J_2 = J + \\rho^2 M`, kg·m² (eq. (1.4))."""
        return self.J + self.rho**2 * self.M

    @property
    def sigma(self) -> Any:
        """:math:`\\sigma = c_2 + \\rho^2\\theta`, N·m·s (eq. (1.4))."""
        return self.c2 + self.rho**2 * self.theta

    @property
    def beta(self) -> Any:
        """:math:`\\beta = \\rho c_1`, N·m²/V (eq. (1.8))."""
        return self.rho * self.c1

    def plant(self) -> Plant:
        """The reduced constants (J1, J2, sigma, beta, tau) that the stability problem uses.

        Returns
        -------
        Plant
            ``Plant(J1, J2, sigma, beta, tau)`` (eqs. (1.4), (1.8)).

        Examples
        --------
        >>> ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1).plant()
        Plant(J1=3, J2=2, sigma=1, beta=1, tau=1)
        """
        return Plant(self.J1, self.J2, self.sigma, self.beta, self.tau)


@dataclass(frozen=True)
class Plant:
    r"""The reduced constants of (1.7)–(1.8): :math:`J_1 > J_2 > 0` and :math:`\sigma, \beta, \tau`.

    Every stability statement of Borovoy 1990 depends on the physical parameters only through
    these five numbers (and on the gains through :math:`\gamma_1, \gamma_2, \gamma_3`).  In time
    units of :math:`\tau` and with :math:`J_1 = \beta = 1` only :math:`J_2/J_1` and
    :math:`\sigma\tau/J_1` remain: :meth:`dimensionless`.

    Parameters
    ----------
    J1 : float
        :math:`J_1 = J + \rho^2(M+m)`, kg·m² (eq. (1.4)); > 0.
    J2 : float
        :math:`J_2 = J + \rho^2 M`, kg·m² (eq. (1.4)); :math:`0 < J_2 < J_1` (condition (1.6)).
    sigma : float
        :math:`\sigma = c_2 + \rho^2\theta`, N·m·s (eq. (1.4)); > 0.
    beta : float
        :math:`\beta = \rho c_1`, N·m²/V (eq. (1.8)); > 0.
    tau : float
        Amplifier time constant, s; > 0.

    Raises
    ------
    TypeError
        If a constant is not a real number.
    ValueError
        If a constant is not finite and positive, or :math:`J_2 \ge J_1`.

    Examples
    --------
    >>> Plant.dimensionless(0.5, 2)
    Plant(J1=1, J2=0.5, sigma=2, beta=1, tau=1)
    >>> Plant(1, 2, 1, 1, 1)
    Traceback (most recent call last):
    ...
    ValueError: J2: must satisfy 0 < J2 < J1 (condition (1.6)), got J2=2, J1=1
    """

    J1: float
    J2: float
    sigma: float
    beta: float
    tau: float

    def __post_init__(self) -> None:
        physical_fields(self, positive=[f.name for f in fields(self)], exact=True)
        if not self.J2 < self.J1:
            raise ValueError(f"J2: must satisfy 0 < J2 < J1 (condition (1.6)), got "
                             f"J2={self.J2!r}, J1={self.J1!r}")

    @classmethod
    def dimensionless(cls, j2_over_j1: float, sigma_tau_over_j1: float) -> Plant:
        """The plant with :math:`J_1 = \\beta = \\tau = 1` and the two given ratios.

        Parameters
        ----------
        j2_over_j1 : float
            :math:`J_2/J_1`, in (0, 1) (condition (1.6)).
        sigma_tau_over_j1 : float
            :math:`\\sigma\\tau/J_1` (> 0).

        Returns
        -------
        Plant
            ``Plant(1, j2_over_j1, sigma_tau_over_j1, 1, 1)``.

        Raises
        ------
        TypeError
            If a ratio is not a real number.
        ValueError
            If a ratio is not finite and positive, or ``j2_over_j1 >= 1``.

        Examples
        --------
        >>> Plant.dimensionless(Fraction(1, 2), 3)
        Plant(J1=1, J2=Fraction(1, 2), sigma=3, beta=1, tau=1)
        """
        tolerance(j2_over_j1, "j2_over_j1")  # the open interval (0, 1)
        j2_over_j1 = real_scalar(j2_over_j1, "j2_over_j1", exact=True)
        sigma_tau_over_j1 = _bounded_exact(sigma_tau_over_j1, "sigma_tau_over_j1")
        return cls(1, j2_over_j1, sigma_tau_over_j1, 1, 1)

    @property
    def exact(self) -> bool:
        """Whether every constant is exact (int or Fraction, no float): exact arithmetic applies."""
        return all(not isinstance(getattr(self, f.name), float) for f in fields(self))


def _plant(p: Any) -> Plant:
    if isinstance(p, Plant):
        return p
    if isinstance(p, ManipulatorParams):
        return p.plant()
    return instance(p, (ManipulatorParams, Plant), "params")


def gains_to_gammas(params: ManipulatorParams, kappa1: float, kappa2: float,
                    kappa3: float) -> tuple[Any, Any, Any]:
    r"""The parameters :math:`(\gamma_1, \gamma_2, \gamma_3)` of eq. (1.5) from the gains.

    :math:`\gamma_1 = \sigma/(\rho c_1) + k\kappa_2`, :math:`\gamma_2 = k\kappa_1(1+\kappa_3)`,
    :math:`\gamma_3 = \kappa_3` (units V·s/m, V/m, 1).

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters.
    kappa1, kappa2, kappa3 : real
        The gains of the control law (1.2).

    Returns
    -------
    tuple
        :math:`(\gamma_1, \gamma_2, \gamma_3)`; exact for exact input.

    Raises
    ------
    TypeError
        If ``params`` is not ManipulatorParams or a gain is not real.
    ValueError
        If a gain is not finite.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=2, c2=1, tau=1, k=3)
    >>> gains_to_gammas(p, 1, 1, 1)
    (Fraction(7, 2), 6, 1)
    """
    instance(params, ManipulatorParams, "params")
    for n, v in (("kappa1", kappa1), ("kappa2", kappa2), ("kappa3", kappa3)):
        real_scalar(v, n)
    s, b = params.sigma, params.beta
    sb = Fraction(s) / Fraction(b) if _all_exact(s, b) else s / b
    return sb + params.k * kappa2, params.k * kappa1 * (1 + kappa3), kappa3


def gammas_to_gains(params: ManipulatorParams, gamma1: float, gamma2: float,
                    gamma3: float) -> tuple[Any, Any, Any]:
    r"""Inverse of :func:`gains_to_gammas`: :math:`(\kappa_1, \kappa_2, \kappa_3)`.

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters.
    gamma1, gamma2, gamma3 : real
        The parameters of eq. (1.5).

    Returns
    -------
    tuple
        :math:`(\kappa_1, \kappa_2, \kappa_3)`; exact (Fractions) for exact input.

    Raises
    ------
    TypeError
        If ``params`` is not ManipulatorParams or a gamma is not real.
    ValueError
        If a gamma is not finite or ``gamma3 == -1``.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=2, c2=1, tau=1, k=3)
    >>> gammas_to_gains(p, Fraction(7, 2), 6, 1)
    (Fraction(1, 1), Fraction(1, 1), 1)
    """
    instance(params, ManipulatorParams, "params")
    for n, v in (("gamma1", gamma1), ("gamma2", gamma2), ("gamma3", gamma3)):
        real_scalar(v, n)
    if gamma3 == -1:
        raise ValueError("gamma3: must differ from -1")
    ex = _all_exact(params.sigma, params.beta, params.k, gamma1, gamma2, gamma3)
    F = Fraction if ex else float
    k = F(params.k)
    return (F(gamma2) / (k * (1 + F(gamma3))),
            (F(gamma1) - F(params.sigma) / F(params.beta)) / k, gamma3)


def K_from_nu(params: ManipulatorParams, nu: Any) -> Any:
    r""":math:`K = \nu J_1/(m J_2)` (eq. (1.8)); ``nu`` in N/m, K in 1/s².  Vectorised.

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters.
    nu : float or ndarray
        Sensor stiffness, N/m.

    Returns
    -------
    float or ndarray
        K, 1/s².

    Raises
    ------
    TypeError
        If ``params`` is not ManipulatorParams.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> K_from_nu(p, 2.0)
    3.0
    """
    instance(params, ManipulatorParams, "params")
    real_array(nu, "nu", finite=False)
    return nu * params.J1 / (params.m * params.J2)


def nu_from_K(params: ManipulatorParams, K: Any) -> Any:
    r""":math:`\nu = K m J_2/J_1` (inverse of :func:`K_from_nu`), N/m.  Vectorised.

    Parameters
    ----------
    params : ManipulatorParams
        The physical parameters.
    K : float or ndarray
        K of eq. (1.8), 1/s².

    Returns
    -------
    float or ndarray
        ν, N/m.

    Raises
    ------
    TypeError
        If ``params`` is not ManipulatorParams.

    Examples
    --------
    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> nu_from_K(p, 3.0)
    2.0
    """
    instance(params, ManipulatorParams, "params")
    real_array(K, "K", finite=False)
    return K * params.m * params.J2 / params.J1


def _bounded_exact(x: Any, name: str) -> Any:
    """``x`` finite, ``> 0`` and in the supported range; rational input stays exact."""
    positive(x, name)
    return in_supported_range(real_scalar(x, name, exact=True), name)


def _all_exact(*vals: Any) -> bool:
    return all(isinstance(v, numbers.Rational) and not isinstance(v, bool) for v in vals)

