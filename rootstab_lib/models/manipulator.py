r"""Manipulator with force feedback (Borovoy 1990): model, slopes, stable sets of K.

The mechanism (fig. 1 of Borovoy 1990): a rod of mass :math:`M` moves along :math:`x`, driven by
a DC motor (rotor inertia :math:`J`) through an ideal gear (:math:`x = \rho\varphi`); the end
effector of mass :math:`m` hangs on an elastic force sensor of stiffness :math:`\nu` (deformation
:math:`\varepsilon`).  Equations of motion, eq. (1.1) of Borovoy 1990,

.. math::

   M\ddot x = -\theta\dot x + \nu\varepsilon + F,\quad
   J\ddot\varphi = -c_2\dot\varphi + c_1u - \rho F,\quad
   m(\ddot x + \ddot\varepsilon) = -\nu\varepsilon,\quad x = \rho\varphi,

and the control law with amplifier lag :math:`\tau`, eq. (1.2),

.. math::

   \tau\dot u = -u - kv,\qquad
   v = \kappa_1[(x - x_*) - \kappa_3(\varepsilon - \varepsilon_*)] + \kappa_2(\dot x - \dot x_*).

With :math:`J_1 = J + \rho^2(M+m)`, :math:`J_2 = J + \rho^2M`, :math:`\sigma = c_2 + \rho^2\theta`
(eq. (1.4)), :math:`\beta = \rho c_1`, :math:`\gamma_1 = \sigma/\beta + k\kappa_2`,
:math:`\gamma_2 = k\kappa_1(1+\kappa_3)`, :math:`\gamma_3 = \kappa_3` (eq. (1.5)) and
:math:`K = \nu J_1/(mJ_2)`, the characteristic equation of the motion in deviations is, eqs.
(1.7)–(1.8),

.. math::

   \Phi_5(\lambda) + K\Psi_3(\lambda) = 0,\quad
   \Phi_5 = \lambda^5 + a_1\lambda^4 + a_2\lambda^3 + a_3\lambda^2,\quad
   \Psi_3 = \lambda^3 + b_1\lambda^2 + b_2\lambda + b_3,

   a_1 = \frac{\sigma}{J_2} + \frac1\tau,\ a_2 = \frac{\beta\gamma_1}{J_2\tau},\
   a_3 = \frac{\beta\gamma_2}{J_2\tau},\
   b_1 = \frac{\sigma}{J_1} + \frac1\tau,\ b_2 = \frac{\beta\gamma_1}{J_1\tau},\
   b_3 = \frac{\beta\gamma_2}{J_1\tau(1+\gamma_3)}.

The stable set in :math:`K > 0` follows from the crossing equation (3.2), corrected (see
``rootstab_lib.papers.borovoy1990``): :math:`Az^2 - Bz + C = 0`, :math:`z = \omega^2`,
:math:`A = a_1 - b_1`, :math:`B = a_3 + a_1b_2 - a_2b_1 - b_3`, :math:`C = a_3b_2 - a_2b_3`; the
pair at :math:`z_-` crosses to the right, the pair at :math:`z_+` to the left (eq. (4.2)), at
:math:`K(z) = z(a_2 - z)/(b_2 - z)` (second equation of (3.1)).

Examples
--------
>>> p = ManipulatorParams(M=2.0, m=0.5, J=1e-5, rho=5e-4, theta=10.0, c1=0.025, c2=1.25e-3,
...                       tau=2e-3, k=10.0)
>>> round(p.J1 / p.J2, 6)
1.011905
>>> plant = Plant.dimensionless(Fraction(1, 2), 1)   # J2/J1 = 1/2, sigma tau/J1 = 1
>>> stable_K_intervals(plant, 1, 1, Fraction(1, 10))   # exact input: exact answer
[StabilityInterval(lower=0, upper=oo)]
>>> stable_K_intervals(plant, 1, Fraction(11, 5), Fraction(1, 10))   # gamma2 = l2 gamma1
[StabilityInterval(lower=0, upper=16/15)]
>>> [(round(iv.lower_float, 4), round(iv.upper_float, 4))
...  for iv in stable_K_intervals(plant, 1.0, 2.05, 0.1)]
[(0.0, 1.6093), (3.2271, inf)]
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, fields
from fractions import Fraction
from functools import lru_cache
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.rootlocus import StabilityInterval

__all__ = [
    "ManipulatorParams",
    "Plant",
    "gains_to_gammas",
    "gammas_to_gains",
    "K_from_nu",
    "nu_from_K",
    "phi_psi",
    "characteristic_coefficients",
    "derive_characteristic_equation",
    "slopes",
    "thresholds",
    "crossings",
    "classify",
    "stable_K_intervals",
    "ray_kinds",
    "atlas_table",
    "LABELS",
    "LABEL_TEXT",
    "state_matrix",
    "time_response",
]


# --------------------------------------------------------------------------------------------
# parameters
# --------------------------------------------------------------------------------------------
def _check_real(name: str, v: Any, *, positive: bool = True, allow_zero: bool = False) -> Any:
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name}: must be a real number, got {type(v).__name__}")
    if isinstance(v, float) and not math.isfinite(v):
        raise ValueError(f"{name}: must be finite, got {v!r}")
    if positive and (v < 0 or (v == 0 and not allow_zero)):
        raise ValueError(f"{name}: must be {'>= 0' if allow_zero else '> 0'}, got {v!r}")
    return v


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
    ValueError: m: must be > 0, got 0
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
        for f in fields(self):
            zero_ok = f.name in ("theta", "c2")
            _check_real(f.name, getattr(self, f.name), allow_zero=zero_ok)
        if self.sigma == 0:
            raise ValueError("c2, theta: sigma = c2 + rho^2 theta must be > 0 (no damping at all)")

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
        """The reduced constants (J1, J2, sigma, beta, tau) that the stability problem uses."""
        return Plant(self.J1, self.J2, self.sigma, self.beta, self.tau)


@dataclass(frozen=True)
class Plant:
    r"""The reduced constants of (1.7)–(1.8): :math:`J_1 > J_2 > 0` and :math:`\sigma, \beta, \tau`.

    Every stability statement of Borovoy 1990 depends on the physical parameters only through
    these five numbers (and on the gains through :math:`\gamma_1, \gamma_2, \gamma_3`).  In time
    units of :math:`\tau` and with :math:`J_1 = \beta = 1` only :math:`J_2/J_1` and
    :math:`\sigma\tau/J_1` remain: :meth:`dimensionless`.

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
        for f in fields(self):
            _check_real(f.name, getattr(self, f.name))
        if not self.J2 < self.J1:
            raise ValueError(f"J2: must satisfy 0 < J2 < J1 (condition (1.6)), got "
                             f"J2={self.J2!r}, J1={self.J1!r}")

    @classmethod
    def dimensionless(cls, j2_over_j1: float, sigma_tau_over_j1: float) -> Plant:
        """The plant with :math:`J_1 = \\beta = \\tau = 1` and the two given ratios."""
        _check_real("j2_over_j1", j2_over_j1)
        if not j2_over_j1 < 1:
            raise ValueError(f"j2_over_j1: must be in (0, 1), got {j2_over_j1!r}")
        _check_real("sigma_tau_over_j1", sigma_tau_over_j1)
        return cls(1, j2_over_j1, sigma_tau_over_j1, 1, 1)

    @property
    def exact(self) -> bool:
        return all(not isinstance(getattr(self, f.name), float) for f in fields(self))


def _plant(p: Any) -> Plant:
    if isinstance(p, Plant):
        return p
    if isinstance(p, ManipulatorParams):
        return p.plant()
    raise TypeError(f"params: must be ManipulatorParams or Plant, got {type(p).__name__}")


def gains_to_gammas(params: ManipulatorParams, kappa1: float, kappa2: float,
                    kappa3: float) -> tuple[Any, Any, Any]:
    r"""The parameters :math:`(\gamma_1, \gamma_2, \gamma_3)` of eq. (1.5) from the gains.

    :math:`\gamma_1 = \sigma/(\rho c_1) + k\kappa_2`, :math:`\gamma_2 = k\kappa_1(1+\kappa_3)`,
    :math:`\gamma_3 = \kappa_3` (units V·s/m, V/m, 1).

    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=2, c2=1, tau=1, k=3)
    >>> gains_to_gammas(p, 1, 1, 1)
    (Fraction(7, 2), 6, 1)
    """
    if not isinstance(params, ManipulatorParams):
        raise TypeError(f"params: must be ManipulatorParams, got {type(params).__name__}")
    for n, v in (("kappa1", kappa1), ("kappa2", kappa2), ("kappa3", kappa3)):
        _check_real(n, v, positive=False)
    s, b = params.sigma, params.beta
    sb = Fraction(s) / Fraction(b) if _all_exact(s, b) else s / b
    return sb + params.k * kappa2, params.k * kappa1 * (1 + kappa3), kappa3


def gammas_to_gains(params: ManipulatorParams, gamma1: float, gamma2: float,
                    gamma3: float) -> tuple[Any, Any, Any]:
    r"""Inverse of :func:`gains_to_gammas`: :math:`(\kappa_1, \kappa_2, \kappa_3)`.

    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=2, c2=1, tau=1, k=3)
    >>> gammas_to_gains(p, Fraction(7, 2), 6, 1)
    (Fraction(1, 1), Fraction(1, 1), 1)
    """
    if not isinstance(params, ManipulatorParams):
        raise TypeError(f"params: must be ManipulatorParams, got {type(params).__name__}")
    for n, v in (("gamma1", gamma1), ("gamma2", gamma2), ("gamma3", gamma3)):
        _check_real(n, v, positive=False)
    if gamma3 == -1:
        raise ValueError("gamma3: must differ from -1")
    ex = _all_exact(params.sigma, params.beta, params.k, gamma1, gamma2, gamma3)
    F = Fraction if ex else float
    k = F(params.k)
    return (F(gamma2) / (k * (1 + F(gamma3))),
            (F(gamma1) - F(params.sigma) / F(params.beta)) / k, gamma3)


def K_from_nu(params: ManipulatorParams, nu: Any) -> Any:
    r""":math:`K = \nu J_1/(m J_2)` (eq. (1.8)); ``nu`` in N/m, K in 1/s².  Vectorised."""
    if not isinstance(params, ManipulatorParams):
        raise TypeError(f"params: must be ManipulatorParams, got {type(params).__name__}")
    return nu * params.J1 / (params.m * params.J2)


def nu_from_K(params: ManipulatorParams, K: Any) -> Any:
    r""":math:`\nu = K m J_2/J_1` (inverse of :func:`K_from_nu`), N/m.  Vectorised."""
    if not isinstance(params, ManipulatorParams):
        raise TypeError(f"params: must be ManipulatorParams, got {type(params).__name__}")
    return K * params.m * params.J2 / params.J1


def _all_exact(*vals: Any) -> bool:
    return all(isinstance(v, numbers.Rational) and not isinstance(v, bool) for v in vals)


# --------------------------------------------------------------------------------------------
# characteristic polynomial
# --------------------------------------------------------------------------------------------
def _ab(pl: Plant, g1: Any, g2: Any, g3: Any) -> tuple[Any, ...]:
    """a1, a2, a3, b1, b2, b3 of (1.8) (exact Fractions for exact input; numpy otherwise)."""
    if _all_exact(pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau, g1, g2, g3):
        J1, J2, s, b, t = (Fraction(v) for v in (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau))
        g1, g2, g3 = Fraction(g1), Fraction(g2), Fraction(g3)
    else:
        J1, J2, s, b, t = (float(v) for v in (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau))
        g1, g2, g3 = (np.asarray(g, dtype=float) for g in (g1, g2, g3))
    a1 = s / J2 + 1 / t
    a2 = b * g1 / (J2 * t)
    a3 = b * g2 / (J2 * t)
    b1 = s / J1 + 1 / t
    b2 = b * g1 / (J1 * t)
    b3 = b * g2 / (J1 * t * (1 + g3))
    return a1, a2, a3, b1, b2, b3


def _check_gammas(g1: Any, g2: Any, g3: Any) -> None:
    for n, v in (("gamma1", g1), ("gamma2", g2), ("gamma3", g3)):
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            raise TypeError(f"{n}: must be a real number, got {type(v).__name__}")
        if isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"{n}: must be finite, got {v!r}")
    if not g3 > 0:
        raise ValueError(f"gamma3: must be > 0 (gamma3 = kappa3 > 0, condition (1.3)), got {g3!r}")


def phi_psi(params: Any, gamma1: float, gamma2: float, gamma3: float
            ) -> tuple[list[Any], list[Any]]:
    r"""Coefficients of :math:`\Phi_5` and :math:`\Psi_3` of eq. (1.8), highest power first.

    Returns ``([1, a1, a2, a3, 0, 0], [1, b1, b2, b3])``; exact Fractions if every input is
    exact.  The two trailing zeros of :math:`\Phi_5` are its factor :math:`\lambda^2`: at
    :math:`\nu = 0` the end effector is a free mass.

    >>> phi, psi = phi_psi(Plant(2, 1, 1, 1, 1), 1, 1, 1)
    >>> [str(c) for c in phi], [str(c) for c in psi]
    (['1', '2', '1', '1', '0', '0'], ['1', '3/2', '1/2', '1/4'])
    """
    pl = _plant(params)
    _check_gammas(gamma1, gamma2, gamma3)
    a1, a2, a3, b1, b2, b3 = _ab(pl, gamma1, gamma2, gamma3)
    conv = (lambda v: v) if isinstance(a1, Fraction) else float
    return [1, conv(a1), conv(a2), conv(a3), 0, 0], [1, conv(b1), conv(b2), conv(b3)]


def characteristic_coefficients(params: Any, gamma1: float, gamma2: float, gamma3: float,
                                K: float) -> list[Any]:
    r"""Coefficients of :math:`\Phi_5 + K\Psi_3` (eq. (1.7)), highest power first.

    >>> characteristic_coefficients(Plant(2, 1, 1, 1, 1), 1, 1, 1, 4)
    [1, Fraction(2, 1), Fraction(5, 1), Fraction(7, 1), Fraction(2, 1), Fraction(1, 1)]
    """
    _check_real("K", K, positive=False)
    phi, psi = phi_psi(params, gamma1, gamma2, gamma3)
    return [phi[0], phi[1]] + [phi[i + 2] + K * psi[i] for i in range(4)]


@lru_cache(maxsize=1)
def derive_characteristic_equation() -> dict[str, Any]:
    r"""The sympy derivation of (1.7)–(1.8) from the equations of motion (1.1) and law (1.2).

    Steps (each returned, for display):

    1. eliminate the gear force :math:`F` with :math:`x = \rho\varphi` (solve the motor equation
       for F, substitute in the rod equation): ``rod`` is
       :math:`J_2\ddot x = -\sigma\dot x + \rho^2\nu\varepsilon + \beta u` (after
       multiplication by :math:`\rho^2`);
    2. stationary motion: with :math:`\dot x_* = V` constant, the ansatz :math:`x = Vt + x_0`,
       :math:`\varepsilon = e_0`, :math:`u = u_0` solves the equations iff :math:`e_0 = 0`,
       :math:`u_0 = \sigma V/\beta` and the lag :math:`x - x_*` is constant (``stationary``);
    3. deviations :math:`(\xi, \eta, w)` satisfy a linear system with the matrix ``matrix``
       in the Laplace variable :math:`\lambda`; its determinant divided by the leading
       coefficient :math:`m\tau J_2` is ``charpoly``;
    4. ``residual`` = ``charpoly`` minus (1.7) written with (1.4), (1.5), (1.8) — it is 0.

    The result is cached (sympy objects are immutable; do not modify the dict).

    Returns
    -------
    dict
        sympy objects: ``symbols``, ``F``, ``rod``, ``stationary``, ``matrix``, ``det``,
        ``leading``, ``charpoly``, ``paper``, ``residual``, ``K``, ``Phi5``, ``Psi3``.

    Examples
    --------
    >>> d = derive_characteristic_equation()
    >>> d["residual"]
    0
    >>> sp.factor(d["Phi5"].subs(d["symbols"]["lambda"], 0))
    0
    """
    t = sp.Symbol("t", real=True)
    M, m, J, rho, th, c1, c2, tau, k, nu = sp.symbols(
        "M m J rho theta c_1 c_2 tau k nu", positive=True)
    k1, k2, k3 = sp.symbols("kappa_1 kappa_2 kappa_3", real=True)
    lam = sp.Symbol("lambda")
    x, eps, u, Fg, xs = (sp.Function(n)(t) for n in ("x", "varepsilon", "u", "F", "x_*"))
    phi = x / rho
    # (1.1): rod, motor, end effector
    motor = sp.Eq(J * phi.diff(t, 2), -c2 * phi.diff(t) + c1 * u - rho * Fg)
    Fsol = sp.solve(motor, Fg)[0]
    rod = sp.expand(rho**2 * (-M * x.diff(t, 2) - th * x.diff(t) + nu * eps + Fsol))
    J1 = J + rho**2 * (M + m)
    J2 = J + rho**2 * M
    sigma = c2 + rho**2 * th
    beta = rho * c1
    # stationary motion under a constant programmed velocity V (and constant eps_*)
    V, x0, e0, u0, es = sp.symbols("V x_0 e_0 u_0 varepsilon_*", real=True)
    lag = sp.Symbol("delta", real=True)       # x - x_* (constant)
    ansatz = {x: V * t + x0, eps: e0, u: u0}
    eq_rod = sp.simplify(rod.subs(ansatz).doit())
    eq_eff = sp.simplify((-m * (x.diff(t, 2) + eps.diff(t, 2)) - nu * eps).subs(ansatz).doit())
    v_stat = k1 * (lag - k3 * (e0 - es))              # x' - x_*' = 0
    eq_amp = -u0 - k * v_stat                         # tau u' = 0
    stat = sp.solve([eq_rod, eq_eff, eq_amp], [e0, u0, lag], dict=True)[0]
    # deviations xi, eta, w: Laplace-domain matrix (rows: rod, end effector, amplifier)
    xi, eta, w = sp.symbols("xi eta w")
    rod_dev = (J2 * lam**2 + sigma * lam) * xi - rho**2 * nu * eta - beta * w
    rod_check = sp.expand(rod.subs({x.diff(t, 2): lam**2 * xi, x.diff(t): lam * xi,
                                    eps: eta, u: w}) + rod_dev)
    assert sp.simplify(rod_check) == 0
    eff_dev = m * lam**2 * xi + (m * lam**2 + nu) * eta
    amp_dev = k * (k1 + k2 * lam) * xi - k * k1 * k3 * eta + (tau * lam + 1) * w
    mat = sp.Matrix([[sp.diff(e, v) for v in (xi, eta, w)] for e in (rod_dev, eff_dev, amp_dev)])
    det = sp.expand(mat.det())
    lead = sp.Poly(det, lam).LC()
    charpoly = sp.expand(sp.simplify(det / lead))
    g1 = sigma / beta + k * k2
    g2 = k * k1 * (1 + k3)
    g3 = k3
    K = nu * J1 / (m * J2)
    a1, a2, a3 = sigma / J2 + 1 / tau, beta * g1 / (J2 * tau), beta * g2 / (J2 * tau)
    b1, b2, b3 = sigma / J1 + 1 / tau, beta * g1 / (J1 * tau), beta * g2 / (J1 * tau * (1 + g3))
    Phi5 = lam**5 + a1 * lam**4 + a2 * lam**3 + a3 * lam**2
    Psi3 = lam**3 + b1 * lam**2 + b2 * lam + b3
    paper = Phi5 + K * Psi3
    residual = sp.simplify(charpoly - sp.expand(paper))
    return {
        "symbols": {"t": t, "M": M, "m": m, "J": J, "rho": rho, "theta": th, "c1": c1, "c2": c2,
                    "tau": tau, "k": k, "nu": nu, "kappa1": k1, "kappa2": k2, "kappa3": k3,
                    "lambda": lam, "V": V, "varepsilon_*": es},
        "F": Fsol, "rod": sp.Eq(0, rod), "stationary": stat, "matrix": mat, "det": det,
        "leading": lead, "charpoly": charpoly, "paper": paper, "residual": residual, "K": K,
        "Phi5": Phi5, "Psi3": Psi3, "J1": J1, "J2": J2, "sigma": sigma, "beta": beta,
    }


# --------------------------------------------------------------------------------------------
# slopes l1..l8 and thresholds L0..L3
# --------------------------------------------------------------------------------------------
def slopes(params: Any, gamma3: Any) -> dict[str, Any]:
    r"""The slopes :math:`l_1, \dots, l_8` of the boundary lines :math:`\gamma_2 = l_i\gamma_1`.

    With :math:`E = J_1 - J_2 + J_1\gamma_3`, :math:`d = J_1 - J_2` (Borovoy 1990):

    * :math:`l_1 = \sigma/J_2 + 1/\tau` — (2.1) has an imaginary pair (initial points);
    * :math:`l_2 = (1+\gamma_3)(\sigma/J_1 + 1/\tau)` — :math:`\Psi_3` has an imaginary pair;
    * :math:`l_3 = (1+\gamma_3)d/(E\tau)` — :math:`B = 0`, eq. (3.3);
    * :math:`l_{4,5} = (1+\gamma_3)d[E/\tau + 2\sigma\gamma_3 \mp 2\sqrt{D_1}]/E^2`,
      :math:`D_1 = \sigma\gamma_3(\sigma\gamma_3 + E/\tau)` — :math:`D = 0`, eq. (3.4);
    * :math:`l_6 = (1+\gamma_3)d(2\sigma/J_2 + 1/\tau)/E` — :math:`2Aa_2 = B`, eq. (5.1);
    * :math:`l_7 = (1+\gamma_3)d(2\sigma/J_1 + 1/\tau)/E` — :math:`2Ab_2 = B`, eq. (5.2);
    * :math:`l_8 = (1+\gamma_3)(\sigma/J_2 + 1/\tau)` — :math:`K_+ = K_-`, eq. (5.5) (printed
      there under the name :math:`l_3`), equivalently :math:`b_3 = a_1b_2`, eq. (6.8).

    Vectorised over ``gamma3``; units 1/s.  ``gamma3`` must be > 0.

    >>> s = slopes(Plant(2, 1, 1, 1, 1), 1.0)
    >>> [round(float(s[f"l{i}"]), 4) for i in range(1, 9)]
    [2.0, 3.0, 0.6667, 0.2222, 2.0, 2.0, 1.3333, 4.0]
    """
    pl = _plant(params)
    g3 = np.asarray(gamma3, dtype=float)
    if not np.all(np.isfinite(g3)) or np.any(g3 <= 0):
        raise ValueError("gamma3: must be finite and > 0")
    J1, J2, s, t = float(pl.J1), float(pl.J2), float(pl.sigma), float(pl.tau)
    d = J1 - J2
    E = d + J1 * g3
    D1 = s * g3 * (s * g3 + E / t)
    q = np.sqrt(D1)
    return {
        "l1": np.broadcast_to(s / J2 + 1 / t, g3.shape) * 1.0,
        "l2": (1 + g3) * (s / J1 + 1 / t),
        "l3": (1 + g3) * d / (E * t),
        "l4": (1 + g3) * d * (E / t + 2 * s * g3 - 2 * q) / E**2,
        "l5": (1 + g3) * d * (E / t + 2 * s * g3 + 2 * q) / E**2,
        "l6": (1 + g3) * d * (2 * s / J2 + 1 / t) / E,
        "l7": (1 + g3) * d * (2 * s / J1 + 1 / t) / E,
        "l8": (1 + g3) * (s / J2 + 1 / t),
    }


def thresholds(params: Any) -> dict[str, Any]:
    r"""The thresholds :math:`L_0, \dots, L_3` of :math:`\gamma_3` and the number :math:`T` (§7).

    * :math:`L_0 = -(1 - J_2/J_1)` and :math:`L_1 = (1 - J_2/J_1)/(1 + J_1/(\sigma\tau))`:
      :math:`l_2 = l_5 = l_7` (eq. (7.2));
    * :math:`L_2 = (J_1/J_2 - 1)/(1 + J_1/(\sigma\tau))`: :math:`l_1 = l_2` (**corrected**; the
      paper prints :math:`(1 - J_2/J_1)/(1 + J_2/(\sigma\tau))`);
    * :math:`L_3 = (1 - J_2/J_1)J_1\sigma/(J_2^2T)`, :math:`T = 1/\tau + (2 - J_1/J_2)\sigma/J_2`:
      :math:`l_1 = l_5 = l_6` (eq. (7.4)); only for :math:`T > 0` (else ``L3`` is ``inf``).

    Exact (Fractions) for an exact plant.

    >>> {k: str(v) for k, v in thresholds(Plant(2, 1, 1, 1, 1)).items()}
    {'L0': '-1/2', 'L1': '1/6', 'L2': '1/3', 'L3': '1', 'T': '1'}
    """
    pl = _plant(params)
    F = Fraction if pl.exact else float
    J1, J2, s, t = F(pl.J1), F(pl.J2), F(pl.sigma), F(pl.tau)
    L0 = -(1 - J2 / J1)
    L1 = (1 - J2 / J1) / (1 + J1 / (s * t))
    L2 = (J1 / J2 - 1) / (1 + J1 / (s * t))
    T = 1 / t + (2 - J1 / J2) * s / J2
    L3 = (1 - J2 / J1) * J1 * s / (J2**2 * T) if T > 0 else math.inf
    return {"L0": L0, "L1": L1, "L2": L2, "L3": L3, "T": T}


# --------------------------------------------------------------------------------------------
# crossings, classification
# --------------------------------------------------------------------------------------------
#: Kinds of stable set of K in (0, inf) (γ1 > 0 normalised away).  Codes are the indices.
LABELS = ("none", "all", "all_but_point", "low", "two", "high", "band")
#: Human-readable form of each kind (K₋, K₊: crossing values of z₋, z₊; K*: tangency).
LABEL_TEXT = {
    "none": "∅ (unstable for all K > 0)",
    "all": "(0, ∞)",
    "all_but_point": "(0, K*) ∪ (K*, ∞) (tangency at K*)",
    "low": "(0, K₋)",
    "two": "(0, K₋) ∪ (K₊, ∞)",
    "high": "(K₊, ∞)",
    "band": "(K₊, K₋)",
}


def crossings(params: Any, gamma1: Any, gamma2: Any, gamma3: Any) -> dict[str, np.ndarray]:
    r"""The quantities of §§3–5 (float, vectorised over the gammas).

    :math:`A, B, C` of eq. (3.2) (corrected B), :math:`D = B^2 - 4AC`, the roots
    :math:`z_\mp` (computed without cancellation: :math:`z_- = 2C/(B + \sqrt D)`), and
    :math:`K_\mp = z_\mp(a_2 - z_\mp)/(b_2 - z_\mp)` (NaN where :math:`D < 0`).

    >>> c = crossings(Plant(2, 1, 1, 1, 1), 1.0, 2.75, 1.0)
    >>> round(float(c["z_minus"]), 4), round(float(c["K_plus"]), 4)
    (0.5298, 1.9758)
    """
    pl = _plant(params)
    g1, g2, g3 = (np.asarray(v, dtype=float) for v in (gamma1, gamma2, gamma3))
    a1, a2, a3, b1, b2, b3 = _ab(Plant(*(float(getattr(pl, f.name)) for f in fields(pl))),
                                 g1, g2, g3)
    A = a1 - b1
    B = a3 + a1 * b2 - a2 * b1 - b3
    C = a3 * b2 - a2 * b3
    D = B * B - 4 * A * C
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.sqrt(np.where(D >= 0, D, np.nan))
        qq = B + np.where(B >= 0, r, -r)
        zp = np.where(B >= 0, qq / (2 * A), 2 * C / qq)
        zm = np.where(B >= 0, 2 * C / qq, qq / (2 * A))
        Kp = zp * (a2 - zp) / (b2 - zp)
        Km = zm * (a2 - zm) / (b2 - zm)
    return {"a1": a1, "a2": a2, "a3": a3, "b1": b1, "b2": b2, "b3": b3, "A": A, "B": B, "C": C,
            "D": D, "z_plus": zp, "z_minus": zm, "K_plus": Kp, "K_minus": Km}


def classify(params: Any, gamma1: Any, gamma2: Any, gamma3: Any) -> dict[str, np.ndarray]:
    r"""Vectorised analytic classification of the stable set of K > 0 (float).

    For each point returns ``code`` (index into :data:`LABELS`) and the endpoints ``K_minus``,
    ``K_plus`` (NaN when not used).  Rules (Borovoy 1990 §§3–9, completed):

    * :math:`\gamma_1 \le 0` or :math:`\gamma_2 \le 0`: a coefficient :math:`Kb_2` or
      :math:`Kb_3` of (1.7) is :math:`\le 0` — never Hurwitz (§8);
    * :math:`N_0` = RHP roots for small K > 0: the double zero root moves left (eq. (6.2)), so
      :math:`N_0 = 2` iff :math:`\gamma_2 > l_1\gamma_1` (Vyshnegradsky, §2), else 0;
    * roots cross the axis only at :math:`z_\mp > 0` (:math:`D > 0`, :math:`B > 0`) with
      :math:`0 < K_\mp < \infty`: +2 at :math:`K_-`, −2 at :math:`K_+` (eq. (4.2)); a double
      root of (3.2) (:math:`D = 0`) is a tangency (§9).

    Why it is correct: the number of RHP roots is constant in K except where a root crosses
    the axis; at :math:`K > 0` a root on the axis is never 0 (§3) and :math:`\pm i\omega` forces
    :math:`\omega^2` to be a root of (3.2) with K given by (3.1); the direction of crossing is
    the sign of (4.1).  Exact-boundary cases (measure zero) are decided exactly by
    :func:`stable_K_intervals` with rational input.  A point whose float bookkeeping is
    inconsistent (it would need a negative number of RHP roots — possible only within rounding
    of a boundary line) is decided by the generic root-locus route
    (``RootLocus.stability_intervals``).

    >>> c = classify(Plant(2, 1, 1, 1, 1), [1.0, 1.0, 1.0], [0.5, 2.75, 5.0], 1.0)
    >>> [LABELS[i] for i in c["code"]]
    ['all', 'high', 'none']
    """
    pl = _plant(params)
    g1, g2, g3 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                       (gamma1, gamma2, gamma3)))
    if not (np.all(np.isfinite(g1)) and np.all(np.isfinite(g2)) and np.all(np.isfinite(g3))):
        raise ValueError("gamma1, gamma2, gamma3: must be finite")
    if np.any(g3 <= 0):
        raise ValueError("gamma3: must be > 0 (condition (1.3))")
    c = crossings(pl, g1, g2, g3)
    ok = (g1 > 0) & (g2 > 0)
    N0 = np.where(c["a3"] > c["a1"] * c["a2"], 2, 0)
    cross = (c["D"] > 0) & (c["B"] > 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        vr = cross & np.isfinite(c["K_minus"]) & (c["K_minus"] > 0)
        vl = cross & np.isfinite(c["K_plus"]) & (c["K_plus"] > 0)
        tang = (c["D"] == 0) & (c["B"] > 0)
        Kt = np.where(tang, c["z_plus"] * (c["a2"] - c["z_plus"]) / (c["b2"] - c["z_plus"]),
                      np.nan)
    code = np.zeros(g1.shape, dtype=np.int8)
    n0 = ok & (N0 == 0)
    n2 = ok & (N0 == 2)
    code[n0 & ~vr & ~vl] = LABELS.index("all")
    code[n0 & ~vr & ~vl & tang & (Kt > 0) & np.isfinite(Kt)] = LABELS.index("all_but_point")
    code[n0 & vr & ~vl] = LABELS.index("low")
    with np.errstate(invalid="ignore"):
        code[n0 & vr & vl & (c["K_minus"] <= c["K_plus"])] = LABELS.index("two")
        code[n2 & vl & ~vr] = LABELS.index("high")
        code[n2 & vl & vr & (c["K_plus"] < c["K_minus"])] = LABELS.index("band")
    with np.errstate(invalid="ignore"):
        bad = n0 & ((vl & ~vr) | (vl & vr & (c["K_minus"] > c["K_plus"])))
    Km = np.where(vr, c["K_minus"], np.where(code == 2, Kt, np.nan))
    Kp = np.where(vl, c["K_plus"], np.nan)
    # Inconsistent bookkeeping (it would mean a negative RHP count) happens only within
    # rounding of a boundary line; such points are decided by the root-locus route.
    for i in np.ndindex(bad.shape):
        if not bad[i]:
            continue
        code[i], Km[i], Kp[i] = _classify_by_rootlocus(pl, float(g1[i]), float(g2[i]),
                                                       float(g3[i]))
    return {"code": code, "K_minus": Km, "K_plus": Kp, "N0": N0, **{k: c[k] for k in ("D", "B")}}


def _classify_by_rootlocus(pl: Plant, g1: float, g2: float, g3: float
                           ) -> tuple[int, float, float]:
    """(code, K_minus, K_plus) from RootLocus's float stability intervals (fallback)."""
    from rootstab_lib.rootlocus import RootLocus

    phi, psi = phi_psi(pl, g1, g2, g3)
    iv = [(max(i.lower_float, 0.0), i.upper_float)
          for i in RootLocus(phi, psi, exact=False).stability_intervals() if i.upper_float > 0]
    nan = math.nan
    if not iv:
        return LABELS.index("none"), nan, nan
    if len(iv) == 1:
        lo, hi = iv[0]
        if lo == 0 and hi == math.inf:
            return LABELS.index("all"), nan, nan
        if lo == 0:
            return LABELS.index("low"), hi, nan
        if hi == math.inf:
            return LABELS.index("high"), nan, lo
        return LABELS.index("band"), hi, lo
    (_, a), (b, _) = iv[0], iv[-1]
    if a == b:
        return LABELS.index("all_but_point"), a, nan
    return LABELS.index("two"), a, b


class _QS:
    """An exact number p + q sqrt(r) of the quadratic field Q(sqrt r) (r >= 0 rational)."""

    __slots__ = ("p", "q", "r")

    def __init__(self, p: Fraction, q: Fraction, r: Fraction) -> None:
        self.p, self.q, self.r = Fraction(p), Fraction(q), Fraction(r)
        if self.q and self.r >= 0:                 # a rational sqrt folds into p
            n, d = self.r.numerator, self.r.denominator
            sn, sd = math.isqrt(n), math.isqrt(d)
            if sn * sn == n and sd * sd == d:
                self.p, self.q = self.p + self.q * Fraction(sn, sd), Fraction(0)

    def _c(self, o: Any) -> _QS:
        return o if isinstance(o, _QS) else _QS(Fraction(o), Fraction(0), self.r)

    def __add__(self, o: Any) -> _QS:
        o = self._c(o)
        return _QS(self.p + o.p, self.q + o.q, self.r)

    __radd__ = __add__

    def __neg__(self) -> _QS:
        return _QS(-self.p, -self.q, self.r)

    def __sub__(self, o: Any) -> _QS:
        return self + (-self._c(o))

    def __rsub__(self, o: Any) -> _QS:
        return self._c(o) - self

    def __mul__(self, o: Any) -> _QS:
        o = self._c(o)
        return _QS(self.p * o.p + self.q * o.q * self.r, self.p * o.q + self.q * o.p, self.r)

    __rmul__ = __mul__

    def inv(self) -> _QS:
        n = self.p * self.p - self.q * self.q * self.r
        if n == 0:
            raise ZeroDivisionError("_QS: division by zero")
        return _QS(self.p / n, -self.q / n, self.r)

    def __truediv__(self, o: Any) -> _QS:
        return self * self._c(o).inv()

    def sign(self) -> int:
        sp_, sq = (self.p > 0) - (self.p < 0), (self.q > 0) - (self.q < 0)
        if sq == 0 or self.r == 0:
            return sp_
        if sp_ == 0 or sp_ == sq:
            return sq
        d = self.p * self.p - self.q * self.q * self.r        # opposite signs
        return sp_ if d > 0 else (-sp_ if d < 0 else 0)

    def is_zero(self) -> bool:
        return self.sign() == 0

    def sympy(self) -> sp.Expr:
        return sp.Rational(self.p.numerator, self.p.denominator) + sp.Rational(
            self.q.numerator, self.q.denominator) * sp.sqrt(sp.Rational(self.r.numerator,
                                                                        self.r.denominator))


def _sweep(N0: int, events: list[tuple[Any, int]], key: Any) -> list[tuple[Any, Any]]:
    """Stable open intervals of (0, inf) from N0 and events (K, dN) (dN = 0: a touch)."""
    events = sorted(events, key=key)
    pts: list[tuple[Any, int]] = []
    for K, dN in events:                        # merge simultaneous events
        if pts and key((pts[-1][0], 0)) == key((K, 0)):
            pts[-1] = (pts[-1][0], pts[-1][1] + dN)
        else:
            pts.append((K, dN))
    bounds: list[Any] = [0] + [p[0] for p in pts] + [math.inf]
    N = [N0]
    for _, dN in pts:
        N.append(N[-1] + dN)
    if min(N) < 0:
        raise ArithmeticError("stable_K_intervals: inconsistent crossing bookkeeping")
    return [(bounds[i], bounds[i + 1]) for i in range(len(N)) if N[i] == 0]


def stable_K_intervals(params: Any, gamma1: float, gamma2: float, gamma3: float
                       ) -> list[StabilityInterval]:
    r"""The open intervals of K in (0, ∞) on which (1.7) is Hurwitz (Borovoy 1990 §§3–9).

    Parameters
    ----------
    params : ManipulatorParams or Plant
    gamma1, gamma2, gamma3 : real
        The parameters of eq. (1.5); ``gamma3 > 0``.  If every input (plant and gammas) is an
        int or Fraction, the computation is **exact** in the quadratic field
        :math:`\mathbb Q(\sqrt D)` and the endpoints are exact sympy numbers; otherwise floats.

    Returns
    -------
    list of StabilityInterval
        Sorted, disjoint; ``[]`` if (1.7) is unstable for every K > 0; the upper end may be
        ``inf`` (``sympy.oo`` on the exact path).

    Notes
    -----
    The count of right-half-plane roots for small K > 0 is :math:`N_0 = 2` if
    :math:`\gamma_2 > l_1\gamma_1` (initial points, §2), else 0 — the double root at zero moves
    left for :math:`\gamma_1, \gamma_2 > 0` (eq. (6.2)).  On :math:`\gamma_2 = l_1\gamma_1`
    the initial pair :math:`\pm i\sqrt{a_2}` sits on the axis at K = 0 and leaves it as the
    :math:`z_+` pair (to the left) or the :math:`z_-` pair (to the right).  Then the count
    changes by +2 at :math:`K_-`, −2 at :math:`K_+` when these are in (0, ∞) (eqs. (3.1), (4.2)),
    and a double root of (3.2) (D = 0) touches the axis (the point is excluded).

    Examples
    --------
    >>> pl = Plant(2, 1, 1, 1, 1)
    >>> stable_K_intervals(pl, 1, 3, 1)            # gamma2 = l2 gamma1: here K_- = inf
    [StabilityInterval(lower=12/5, upper=oo)]
    >>> stable_K_intervals(pl, 1, 2, Fraction(1, 10))
    [StabilityInterval(lower=0, upper=36/77)]
    >>> stable_K_intervals(pl, -1.0, 1.0, 1.0)     # gamma1 < 0: the coefficient K b2 < 0
    []
    """
    pl = _plant(params)
    _check_gammas(gamma1, gamma2, gamma3)
    exact = pl.exact and _all_exact(gamma1, gamma2, gamma3)
    if not (gamma1 > 0 and gamma2 > 0):
        return []
    if not exact:
        c = classify(pl, float(gamma1), float(gamma2), float(gamma3))
        lab = LABELS[int(c["code"])]
        Km, Kp = float(c["K_minus"]), float(c["K_plus"])
        iv = {"none": [], "all": [(0.0, math.inf)], "all_but_point": [(0.0, Km), (Km, math.inf)],
              "low": [(0.0, Km)], "two": [(0.0, Km), (Kp, math.inf)], "high": [(Kp, math.inf)],
              "band": [(Kp, Km)]}[lab]
        return [StabilityInterval(lo, hi) for lo, hi in iv]
    a1, a2, a3, b1, b2, b3 = _ab(pl, gamma1, gamma2, gamma3)
    A = a1 - b1
    B = a3 + a1 * b2 - a2 * b1 - b3
    C = a3 * b2 - a2 * b3
    D = B * B - 4 * A * C
    r = D if D > 0 else Fraction(0)
    s = _QS(0, 1, r)                                   # sqrt(D) (0 if D <= 0)
    zp, zm = (B + s) / (2 * A), (B - s) / (2 * A)
    events: list[tuple[Any, int]] = []
    # N0: initial points; on gamma2 = l1 gamma1 the axis pair leaves as z+ (left) or z- (right)
    if a3 > a1 * a2:
        N0 = 2
    elif a3 < a1 * a2:
        N0 = 0
    else:
        N0 = 2 if (D > 0 and (zm - a2).is_zero()) else 0
    if D >= 0 and B > 0:
        for z, dN in ((zm, 2), (zp, -2)) if D > 0 else ((zp, 0),):
            den = b2 - z
            if den.is_zero():
                continue                               # K = inf: no finite crossing
            K = z * (a2 - z) / den
            if K.sign() > 0:
                events.append((K, dN))
    iv = _sweep(N0, events, lambda e: _Key(e[0]))
    out = []
    for lo, hi in iv:
        lo_s = sp.Integer(0) if lo == 0 else lo.sympy()
        hi_s = sp.oo if hi == math.inf else hi.sympy()
        out.append(StabilityInterval(lo_s, hi_s))
    return out


class _Key:
    """Exact ordering key for _QS numbers of the same field."""

    def __init__(self, v: _QS) -> None:
        self.v = v

    def __lt__(self, o: _Key) -> bool:
        return (self.v - o.v).sign() < 0

    def __eq__(self, o: object) -> bool:
        return isinstance(o, _Key) and (self.v - o.v).is_zero()

    __hash__ = None  # type: ignore[assignment]


def ray_kinds(params: Any, gamma3: float) -> list[tuple[float, float, str]]:
    r"""The complete classification along the rays :math:`\gamma_2 = r\gamma_1` (γ1 > 0).

    The kind of stable set can change only on the lines :math:`l_5` (crossings appear,
    D = 0 with B > 0), :math:`l_1` (the initial pair crosses the axis, :math:`z_\pm = a_2`,
    :math:`K_\pm = 0`), :math:`l_2` (:math:`z_\pm = b_2`, :math:`K_\pm = \infty`) and
    :math:`l_8` (:math:`K_+ = K_-`): :math:`K(z)` vanishes only at z = 0, a2 and blows up only at
    z = b2, and :math:`z_\pm \ne 0` for γ1γ2γ3 ≠ 0.  So the kind is evaluated once between
    consecutive breakpoints :math:`0 < l_5 \le \min(l_1, l_2) \le \max(l_1, l_2) < l_8`
    (orderings (7.1), (7.3), §8) and equal neighbours are merged.

    Returns ``[(r_lo, r_hi, kind), ...]`` covering (0, ∞), r in the units of the slopes (1/s).

    >>> [(k, round(lo, 3)) for lo, hi, k in ray_kinds(Plant(2, 1, 1, 1, 1), 0.1)]
    [('all', 0.0), ('two', 1.62), ('low', 1.65), ('band', 2.0), ('none', 2.2)]
    """
    pl = _plant(params)
    sl = {k: float(v) for k, v in slopes(pl, gamma3).items()}
    br = sorted({sl["l5"], sl["l1"], sl["l2"], sl["l8"]})
    edges = [0.0, *br, math.inf]
    mids = [0.5 * br[0]] + [0.5 * (a + b) for a, b in zip(br, br[1:], strict=False)] + \
        [2 * br[-1]]
    code = classify(pl, np.ones(len(mids)), np.array(mids), gamma3)["code"]
    out: list[tuple[float, float, str]] = []
    for i, cd in enumerate(code):
        lab = LABELS[int(cd)]
        if out and out[-1][2] == lab:
            out[-1] = (out[-1][0], edges[i + 1], lab)
        else:
            out.append((edges[i], edges[i + 1], lab))
    return out


def _segment_kinds(pl: Plant, g3: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Kinds on the five r-segments cut by l5 <= min(l1,l2) <= max(l1,l2) < l8 (vectorised)."""
    sl = slopes(pl, g3)
    lo12 = np.minimum(sl["l1"], sl["l2"])
    hi12 = np.maximum(sl["l1"], sl["l2"])
    br = np.stack([sl["l5"], lo12, hi12, sl["l8"]], axis=-1)
    mids = np.stack([0.5 * br[..., 0], 0.5 * (br[..., 0] + br[..., 1]),
                     0.5 * (br[..., 1] + br[..., 2]), 0.5 * (br[..., 2] + br[..., 3]),
                     2 * br[..., 3]], axis=-1)
    G3 = np.broadcast_to(np.asarray(g3, dtype=float)[..., None], mids.shape)
    code = classify(pl, np.ones_like(mids), mids, G3)["code"]
    return code, sl["l1"] < sl["l2"]


def atlas_table(params: Any, gamma3_min: float = 1e-4, gamma3_max: float = 1e4,
                n: int = 4000) -> list[dict[str, Any]]:
    r"""The complete classification of the (γ3, γ2/γ1) plane (γ1 > 0): the stability atlas.

    For every range of γ3 on which the kinds do not change, the kind of stable set of K on each
    of the five segments of the ray slope r = γ2/γ1,
    :math:`(0, l_5)`, :math:`(l_5, \min(l_1,l_2))`, :math:`(\min, \max(l_1, l_2))`,
    :math:`(\max, l_8)`, :math:`(l_8, \infty)` (the only lines where the kind can change, see
    :func:`ray_kinds`).  The γ3-ranges are found by scanning a log grid of ``n`` values and
    bisecting every change of the kinds to 1e-12 relative; they come out as the thresholds
    :math:`L_1, L_2, L_3` of §7 (checked in the tests).

    Returns a list of dicts ``{"gamma3": (lo, hi), "segments": [(lower, upper, kind), ...]}``
    where ``lower``/``upper`` are slope names ("0", "l5", "l1", "l2", "l8", "inf").

    >>> rows = atlas_table(Plant(2, 1, 1, 1, 1))
    >>> [round(r["gamma3"][1], 6) for r in rows[:-1]]           # L1, L2, L3 = 1/6, 1/3, 1
    [0.166667, 0.333333, 1.0]
    >>> [k for _, _, k in rows[0]["segments"]]
    ['all', 'two', 'low', 'band', 'none']
    """
    pl = _plant(params)
    g = np.geomspace(gamma3_min, gamma3_max, n)
    code, l1_lt_l2 = _segment_kinds(pl, g)
    key = np.concatenate([code, l1_lt_l2[:, None]], axis=1)
    change = np.nonzero(np.any(key[1:] != key[:-1], axis=1))[0]
    cuts = []
    for i in change:
        a, b = g[i], g[i + 1]
        ka = key[i]
        for _ in range(60):
            mid = math.sqrt(a * b)
            c, lt = _segment_kinds(pl, np.array([mid]))
            km = np.concatenate([c[0], lt])
            if np.array_equal(km, ka):
                a = mid
            else:
                b = mid
            if b / a - 1 < 1e-12:
                break
        cuts.append(math.sqrt(a * b))
    edges = [gamma3_min, *cuts, gamma3_max]
    rows = []
    for j in range(len(edges) - 1):
        gm = math.sqrt(edges[j] * edges[j + 1])
        c, lt = _segment_kinds(pl, np.array([gm]))
        names = ["0", "l5", "l1" if lt[0] else "l2", "l2" if lt[0] else "l1", "l8", "inf"]
        segs = [(names[i], names[i + 1], LABELS[int(c[0, i])]) for i in range(5)]
        rows.append({"gamma3": (edges[j], edges[j + 1]), "segments": segs})
    return rows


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

    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> state_matrix(p, 1, 1, 1, 1).shape
    (5, 5)
    """
    if not isinstance(params, ManipulatorParams):
        raise TypeError(f"params: must be ManipulatorParams, got {type(params).__name__}")
    for n, v in (("kappa1", kappa1), ("kappa2", kappa2), ("kappa3", kappa3)):
        _check_real(n, v, positive=False)
    _check_real("nu", nu, allow_zero=True)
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

    >>> p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    >>> time_response(p, 0, 0, 1, 1, [0.0, 1.0]).shape
    (2, 5)
    """
    from scipy.linalg import expm

    Ax = state_matrix(params, kappa1, kappa2, kappa3, nu)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)):
        raise ValueError("t: must be a non-empty 1-D array of finite times")
    x0 = np.asarray(x0, dtype=float)
    if x0.shape != (5,) or not np.all(np.isfinite(x0)):
        raise ValueError("x0: must be 5 finite numbers")
    w, V = np.linalg.eig(Ax)
    if np.linalg.cond(V) < 1e10:
        c = np.linalg.solve(V, x0)
        return np.real((V[None, :, :] * (np.exp(np.outer(t, w)) * c)[:, None, :]).sum(axis=2))
    return np.array([expm(Ax * ti) @ x0 for ti in t])
