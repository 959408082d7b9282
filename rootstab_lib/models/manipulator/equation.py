"""The characteristic equation (1.7)–(1.8) of Borovoy 1990 (§1): coefficients and derivation.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from typing import Any, NamedTuple

import numpy as np
import sympy as sp

from rootstab_lib.models.manipulator.params import (
    ManipulatorParams,
    Plant,
    _all_exact,
    _plant,
)
from rootstab_lib.validation import real_array, real_scalar

__all__ = [
    "ABCoefficients",
    "CharacteristicDerivation",
    "ab_coefficients",
    "characteristic_coefficients_batch",
    "check_gammas",
    "phi_psi",
    "characteristic_coefficients",
    "derive_characteristic_equation",
    "derive_equations_of_motion",
    "MechanicsDerivation",
]


class ABCoefficients(NamedTuple):
    r"""The coefficients :math:`a_1, a_2, a_3, b_1, b_2, b_3` of eq. (1.8) of Borovoy 1990.

    A NamedTuple: ``a1, a2, a3, b1, b2, b3 = ab_coefficients(...)`` unpacks it.

    Parameters
    ----------
    a1, a2, a3 : Fraction or ndarray
        :math:`\Phi_5 = \lambda^5 + a_1\lambda^4 + a_2\lambda^3 + a_3\lambda^2`.
    b1, b2, b3 : Fraction or ndarray
        :math:`\Psi_3 = \lambda^3 + b_1\lambda^2 + b_2\lambda + b_3`.

    Examples
    --------
    >>> ab_coefficients(Plant(2, 1, 1, 1, 1), 1, 1, 1)._fields
    ('a1', 'a2', 'a3', 'b1', 'b2', 'b3')
    """

    a1: Any
    a2: Any
    a3: Any
    b1: Any
    b2: Any
    b3: Any


# --------------------------------------------------------------------------------------------
# characteristic polynomial
# --------------------------------------------------------------------------------------------
def ab_coefficients(params: ManipulatorParams | Plant, gamma1: Any, gamma2: Any,
                    gamma3: Any) -> ABCoefficients:
    r"""The coefficients :math:`a_1, \dots, b_3` of eq. (1.8) (vectorised over the gammas).

    :math:`a_1 = \sigma/J_2 + 1/\tau`, :math:`a_2 = \beta\gamma_1/(J_2\tau)`,
    :math:`a_3 = \beta\gamma_2/(J_2\tau)`, :math:`b_1 = \sigma/J_1 + 1/\tau`,
    :math:`b_2 = \beta\gamma_1/(J_1\tau)`, :math:`b_3 = \beta\gamma_2/(J_1\tau(1+\gamma_3))`.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3 : real or array_like
        The parameters of eq. (1.5) (broadcast together).  If the plant and the three gammas are
        all ints/Fractions the result is exact (Fractions).

    Returns
    -------
    ABCoefficients
        ``(a1, a2, a3, b1, b2, b3)``: Fractions (exact input) or float arrays.

    Raises
    ------
    TypeError
        If ``params`` is not a plant.
    ValueError
        If a gamma is not finite or ``gamma3 == -1`` (b3 undefined).

    Examples
    --------
    >>> ab = ab_coefficients(Plant(2, 1, 1, 1, 1), 1, 1, 1)
    >>> [str(v) for v in ab]
    ['2', '1', '1', '3/2', '1/2', '1/4']
    >>> ab_coefficients(Plant(2, 1, 1, 1, 1), [1.0, 2.0], 1.0, 1.0).b2.tolist()
    [0.5, 1.0]
    """
    pl = _plant(params)
    g1, g2, g3 = gamma1, gamma2, gamma3
    if _all_exact(pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau, g1, g2, g3):
        J1, J2, s, b, t = (Fraction(v) for v in (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau))
        g1, g2, g3 = Fraction(g1), Fraction(g2), Fraction(g3)
        if g3 == -1:
            raise ValueError("gamma3: must differ from -1 (b3 of (1.8) is undefined)")
    else:
        J1, J2, s, b, t = (float(v) for v in (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau))
        g1, g2, g3 = (real_array(g, name) for name, g in
                      (("gamma1", g1), ("gamma2", g2), ("gamma3", g3)))
        if np.any(g3 == -1):
            raise ValueError("gamma3: must differ from -1 (b3 of (1.8) is undefined)")
    a1 = s / J2 + 1 / t
    a2 = b * g1 / (J2 * t)
    a3 = b * g2 / (J2 * t)
    b1 = s / J1 + 1 / t
    b2 = b * g1 / (J1 * t)
    b3 = b * g2 / (J1 * t * (1 + g3))
    return ABCoefficients(a1, a2, a3, b1, b2, b3)


def check_gammas(gamma1: Any, gamma2: Any, gamma3: Any) -> None:
    r"""Validate scalar gammas of eq. (1.5): real, finite, and :math:`\gamma_3 > 0` (1.3).

    Parameters
    ----------
    gamma1, gamma2, gamma3 : real
        The parameters of eq. (1.5).

    Returns
    -------
    None

    Raises
    ------
    TypeError
        If one is not a real number (bool included).
    ValueError
        If one is not finite, or ``gamma3 <= 0`` (condition (1.3): :math:`\kappa_3 > 0`).

    Examples
    --------
    >>> check_gammas(1, 2.0, Fraction(1, 10))
    >>> check_gammas(1, 2, 0)
    Traceback (most recent call last):
    ...
    ValueError: gamma3: must be > 0 (gamma3 = kappa3 > 0, condition (1.3)) (got 0)
    """
    for n, v in (("gamma1", gamma1), ("gamma2", gamma2)):
        real_scalar(v, n)
    if not real_scalar(gamma3, "gamma3") > 0:
        raise ValueError(f"gamma3: must be > 0 (gamma3 = kappa3 > 0, condition (1.3)) "
                         f"(got {gamma3!r})")


def characteristic_coefficients_batch(params: ManipulatorParams | Plant, gamma1: Any,
                                      gamma2: Any, gamma3: Any, K: Any) -> np.ndarray:
    r"""Coefficients of :math:`\Phi_5 + K\Psi_3` (eq. (1.7)) for arrays of points (float).

    The vectorised form of :func:`characteristic_coefficients`:
    ``[1, a1, a2 + K, a3 + K b1, K b2, K b3]`` (the constant :math:`\lambda^0` coefficient of
    (1.7) is :math:`Kb_3`; the factor :math:`\lambda^2` of :math:`\Phi_5` is absorbed).

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3, K : array_like
        Broadcast together to a shape ``S``.

    Returns
    -------
    ndarray, shape ``S + (6,)``
        Highest power first, float.

    Raises
    ------
    TypeError
        If ``params`` is not a plant or an argument is not numeric.
    ValueError
        If an argument is not finite.

    Examples
    --------
    >>> c = characteristic_coefficients_batch(Plant(2, 1, 1, 1, 1), 1.0, 1.0, 1.0, [4.0, 0.0])
    >>> c.tolist()
    [[1.0, 2.0, 5.0, 7.0, 2.0, 1.0], [1.0, 2.0, 1.0, 1.0, 0.0, 0.0]]
    """
    Ka = real_array(K, "K")
    a1, a2, a3, b1, b2, b3 = ab_coefficients(params, gamma1, gamma2, gamma3)
    a2, a3, b2, b3, Ka = np.broadcast_arrays(a2, a3, b2, b3, Ka)
    out = np.empty(Ka.shape + (6,))
    out[..., 0], out[..., 1] = 1.0, a1
    out[..., 2], out[..., 3] = a2 + Ka, a3 + Ka * b1
    out[..., 4], out[..., 5] = Ka * b2, Ka * b3
    return out


def phi_psi(params: ManipulatorParams | Plant, gamma1: float, gamma2: float, gamma3: float
            ) -> tuple[list[Any], list[Any]]:
    r"""Coefficients of :math:`\Phi_5` and :math:`\Psi_3` of eq. (1.8), highest power first.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3 : real
        The parameters of eq. (1.5), ``gamma3 > 0``.

    Returns
    -------
    phi, psi : list
        ``[1, a1, a2, a3, 0, 0]`` and ``[1, b1, b2, b3]``; exact Fractions if every input is
        exact.  The two trailing zeros of :math:`\Phi_5` are its factor :math:`\lambda^2`: at
        :math:`\nu = 0` the end effector is a free mass.

    Raises
    ------
    TypeError
        If ``params`` is not a plant or a gamma is not a real number.
    ValueError
        If a gamma is not finite or ``gamma3 <= 0``.

    Examples
    --------
    >>> phi, psi = phi_psi(Plant(2, 1, 1, 1, 1), 1, 1, 1)
    >>> [str(c) for c in phi], [str(c) for c in psi]
    (['1', '2', '1', '1', '0', '0'], ['1', '3/2', '1/2', '1/4'])
    """
    pl = _plant(params)
    check_gammas(gamma1, gamma2, gamma3)
    a1, a2, a3, b1, b2, b3 = ab_coefficients(pl, gamma1, gamma2, gamma3)
    conv = (lambda v: v) if isinstance(a1, Fraction) else float
    return [1, conv(a1), conv(a2), conv(a3), 0, 0], [1, conv(b1), conv(b2), conv(b3)]


def characteristic_coefficients(params: ManipulatorParams | Plant, gamma1: float,
                                gamma2: float, gamma3: float, K: float) -> list[Any]:
    r"""Coefficients of :math:`\Phi_5 + K\Psi_3` (eq. (1.7)), highest power first.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3 : real
        The parameters of eq. (1.5), ``gamma3 > 0``.
    K : real
        :math:`K = \nu J_1/(mJ_2)` (eq. (1.8)), 1/s²; any real value (K < 0 is allowed, for
        the locus of the whole real line).

    Returns
    -------
    list
        Six coefficients, exact if every input is exact
        (:func:`characteristic_coefficients_batch` is the vectorised float form).

    Raises
    ------
    TypeError, ValueError
        As :func:`phi_psi`, and for a non-real or non-finite ``K``.

    Examples
    --------
    >>> characteristic_coefficients(Plant(2, 1, 1, 1, 1), 1, 1, 1, 4)
    [1, Fraction(2, 1), Fraction(5, 1), Fraction(7, 1), Fraction(2, 1), Fraction(1, 1)]
    """
    real_scalar(K, "K")
    phi, psi = phi_psi(params, gamma1, gamma2, gamma3)
    return [phi[0], phi[1]] + [phi[i + 2] + K * psi[i] for i in range(4)]


@dataclass(frozen=True)
class CharacteristicDerivation:
    r"""The steps of :func:`derive_characteristic_equation` (sympy objects).

    Parameters
    ----------
    symbols : dict of str to sympy.Symbol
        The symbols by name: ``t M m J rho theta c1 c2 tau k nu kappa1 kappa2 kappa3 lambda V
        varepsilon_*``.
    F : sympy.Expr
        The gear force solved from the motor equation of (1.1).
    rod : sympy.Eq
        ``0 = rho^2 (rod equation)`` with F eliminated.
    stationary : dict
        The stationary motion ``{e_0, u_0, delta}``.
    matrix, det, leading, charpoly : sympy objects
        The Laplace-domain matrix of the deviations, its determinant, the leading coefficient
        and the monic characteristic polynomial.
    paper, residual : sympy.Expr
        (1.7) written with (1.4), (1.5), (1.8), and ``charpoly - paper`` (zero).
    K, Phi5, Psi3 : sympy.Expr
        :math:`K = \nu J_1/(mJ_2)`, :math:`\Phi_5`, :math:`\Psi_3` of (1.8).
    J1, J2, sigma, beta : sympy.Expr
        The reduced constants of (1.4) and :math:`\beta = \rho c_1`.

    Examples
    --------
    >>> from dataclasses import fields
    >>> [f.name for f in fields(CharacteristicDerivation)][:3]
    ['symbols', 'F', 'rod']
    """

    symbols: dict[str, Any]
    F: Any
    rod: Any
    stationary: dict[Any, Any]
    matrix: Any
    det: Any
    leading: Any
    charpoly: Any
    paper: Any
    residual: Any
    K: Any
    Phi5: Any
    Psi3: Any
    J1: Any
    J2: Any
    sigma: Any
    beta: Any


@lru_cache(maxsize=1)
def derive_characteristic_equation() -> CharacteristicDerivation:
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

    The result is cached (sympy objects are immutable; do not modify ``symbols``).  Why it is
    correct: every step is an exact sympy identity from (1.1)–(1.2); nothing of (1.7) is
    assumed, it is compared at the end (``residual``).

    Returns
    -------
    CharacteristicDerivation
        The sympy objects of every step.

    Raises
    ------
    ArithmeticError
        Never in practice: the elimination is an identity.

    Examples
    --------
    >>> d = derive_characteristic_equation()
    >>> d.residual
    0
    >>> sp.factor(d.Phi5.subs(d.symbols["lambda"], 0))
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
    return CharacteristicDerivation(
        symbols={"t": t, "M": M, "m": m, "J": J, "rho": rho, "theta": th, "c1": c1, "c2": c2,
                    "tau": tau, "k": k, "nu": nu, "kappa1": k1, "kappa2": k2, "kappa3": k3,
                    "lambda": lam, "V": V, "varepsilon_*": es},
        F=Fsol, rod=sp.Eq(0, rod), stationary=stat, matrix=mat, det=det,
        leading=lead, charpoly=charpoly, paper=paper, residual=residual, K=K,
        Phi5=Phi5, Psi3=Psi3, J1=J1, J2=J2, sigma=sigma, beta=beta,
    )




class MechanicsDerivation(NamedTuple):
    r"""The equations (1.1)–(1.2) of Borovoy 1990 from first principles
    (:func:`derive_equations_of_motion`).

    Parameters
    ----------
    free_body : list of sympy.Eq
        Newton for the rod, the end effector and the motor shaft, with the gear force
        F and its reaction torque ρF (virtual work through the ideal gear x = ρφ).
    armature : sympy.Eq
        The armature circuit :math:`L\,di/dt + Ri + k_e\dot\varphi = u` and the motor torque
        :math:`k_t i` (the shaft equation uses it).
    quasi_static : sympy.Eq
        The armature current with L = 0.
    motor_constants : dict
        ``{"c1": k_t/R, "c2": b + k_t k_e/R}`` — the paper's constants of (1.1).
    paper : list of sympy.Eq
        The paper's (1.1) in these symbols.
    residuals : list of sympy.Expr
        Derived minus printed, each exactly 0.
    neglected : list of str
        The effects the model leaves out.

    Examples
    --------
    >>> d = derive_equations_of_motion()
    >>> d.residuals
    [0, 0, 0]
    """

    free_body: list[Any]
    armature: Any
    quasi_static: Any
    motor_constants: dict[str, Any]
    paper: list[Any]
    residuals: list[Any]
    neglected: list[str]


def derive_equations_of_motion() -> MechanicsDerivation:
    r"""Derive (1.1) of Borovoy 1990 from free-body diagrams and the armature circuit.

    * Rod (mass M): viscous guide friction :math:`-\theta\dot x`, the sensor spring
      :math:`\nu\varepsilon` (stretched by ε, pulling the rod forward), the gear force F.
    * End effector (mass m, at :math:`x + \varepsilon`): only the spring, :math:`-\nu\varepsilon`.
    * Motor shaft (inertia J): motor torque :math:`k_t i`, bearing friction
      :math:`-b\dot\varphi`, and the reaction of the gear, :math:`-\rho F` — an ideal gear
      with :math:`x = \rho\varphi` transmits power without loss, :math:`F\dot x = (\rho F)
      \dot\varphi`.
    * Armature: :math:`L\,di/dt + Ri + k_e\dot\varphi = u`; with the electrical time constant
      L/R neglected against the mechanical ones, :math:`i = (u - k_e\dot\varphi)/R`, so the
      shaft equation is the paper's with :math:`c_1 = k_t/R`, :math:`c_2 = b + k_tk_e/R`.

    The amplifier law (1.2), :math:`\tau\dot u = -u - kv`, is a first-order lag (the paper's
    model of the amplifier delay) and is taken as stated.  Why this is the paper's (1.1): the
    residuals (derived − printed) are simplified to exactly 0 by sympy.

    Returns
    -------
    MechanicsDerivation
        The equations, the motor constants, the residuals and the neglected effects.

    Examples
    --------
    >>> d = derive_equations_of_motion()
    >>> sorted(d.motor_constants)
    ['c1', 'c2']
    """
    import sympy as sp

    t = sp.Symbol("t")
    M, m, J, th, nu, rho, kt, ke, R, L, b = sp.symbols(
        "M m J theta nu rho k_t k_e R L b", positive=True)
    x, e, ph, i, u, F = (sp.Function(n)(t) for n in ("x", "varepsilon", "varphi", "i", "u",
                                                     "F"))
    d = sp.diff
    rod = sp.Eq(M * d(x, t, 2), -th * d(x, t) + nu * e + F)
    eff = sp.Eq(m * d(x + e, t, 2), -nu * e)
    shaft = sp.Eq(J * d(ph, t, 2), kt * i - b * d(ph, t) - rho * F)
    arm = sp.Eq(L * d(i, t) + R * i + ke * d(ph, t), u)
    i_qs = sp.solve(arm.subs(L, 0), i)[0]
    c1, c2 = kt / R, b + kt * ke / R
    shaft_qs = sp.Eq(shaft.lhs, shaft.rhs.subs(i, i_qs))
    C1, C2 = sp.symbols("c_1 c_2", positive=True)
    paper = [sp.Eq(M * d(x, t, 2), -th * d(x, t) + nu * e + F),
             sp.Eq(J * d(ph, t, 2), -C2 * d(ph, t) + C1 * u - rho * F),
             sp.Eq(m * (d(x, t, 2) + d(e, t, 2)), -nu * e)]
    derived = [rod, shaft_qs, eff]
    res = [sp.simplify((dv.lhs - dv.rhs) - (pv.lhs - pv.rhs).subs({C1: c1, C2: c2}))
           for dv, pv in zip(derived, paper, strict=True)]
    neglected = [
        "armature inductance (L/R small against the mechanical time constants)",
        "backlash, friction and elasticity of the gear (ideal gear x = ρφ)",
        "elasticity of the rod and of the base (rigid bodies)",
        "Coulomb (dry) friction in the guide; only viscous friction θ and b",
        "damping of the force sensor (a pure spring ν)",
        "gravity (a horizontal axis) and saturation of the amplifier",
    ]
    return MechanicsDerivation([rod, eff, shaft], arm, sp.Eq(i, i_qs),
                               {"c1": c1, "c2": c2}, paper, res, neglected)
