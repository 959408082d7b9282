r"""§1 of Golubev 2003: the derivation and the equations of motion (1.1)–(1.5), and f(γ).

* :func:`derivation` — the sympy derivation from the rolling constraints: geometry (1.1),
  kinetic energy (1.2)–(1.3), force function (1.4), Lagrange equations (1.5) (compared with
  the printed formulas by :mod:`rootstab_lib.checks.golubev2003`); :func:`reduce_trig`, the
  exact normal form used to compare trigonometric polynomials;
* the numerical equations of motion, *generated* from the derivation (lambdified on first use
  and cached, so importing is fast): :func:`mass_matrix`, :func:`accelerations`,
  :func:`energy`;
* :func:`f_gamma`, :func:`f_gamma_extrema` — the influence :math:`f(\gamma) =
  a_{\alpha\varphi}/a_{\varphi\varphi}` of the flywheel discussed after (1.5).

Examples
--------
>>> D = derivation()
>>> D.mass.shape
(3, 3)
>>> f_gamma_extrema(300.0).gamma_star
-300.0
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import sympy as sp

from rootstab_lib.models.balancing_robot.params import RobotParams
from rootstab_lib.validation import instance, positive, real_array, real_scalar

__all__ = ["Derivation", "FGammaExtrema", "accelerations", "derivation", "energy", "f_gamma",
           "f_gamma_extrema", "mass_matrix", "reduce_trig"]


_PARAM_NAMES = ("R", "m0", "J_0", "l", "m", "J_m", "J_u", "gamma", "a", "M", "J", "g")


@dataclass(frozen=True)
class Derivation:
    r"""The objects of the derivation (sympy) of §1, eqs. (1.1)–(1.5); see :func:`derivation`.

    Parameters
    ----------
    sym : dict of str to sympy.Symbol
        The parameter symbols by name (``"R"``, ``"m0"``, …, ``"g"``; the field names of
        :class:`RobotParams`).
    q, qd, qdd : tuple of 3 sympy.Symbol
        :math:`(\alpha, \beta, \varphi)`, their velocities and accelerations.
    Q : sympy.Symbol
        The generalised force on :math:`\varphi`.
    points : dict of str to sympy.Matrix
        The points ``"G"``, ``"P"``, ``"O'"``, ``"C"``, ``"B"`` of (1.1) (floor frame).
    T, U : sympy.Expr
        Kinetic energy (1.2) and force function (1.4).
    mass, forcing : sympy.Matrix
        ``mass · q̈ = forcing + (0, 0, Q)`` — the Lagrange equations (1.5).
    lagrange : list of 3 sympy.Expr
        The three equations (1.5) as ``lhs - rhs`` (zero on motions).

    Examples
    --------
    >>> D = derivation()
    >>> sorted(D.points)
    ['B', 'C', 'G', "O'", 'P']
    """

    sym: dict[str, sp.Symbol]
    q: tuple[sp.Symbol, sp.Symbol, sp.Symbol]
    qd: tuple[sp.Symbol, sp.Symbol, sp.Symbol]
    qdd: tuple[sp.Symbol, sp.Symbol, sp.Symbol]
    Q: sp.Symbol
    points: dict[str, sp.Matrix]
    T: sp.Expr
    U: sp.Expr
    mass: sp.Matrix
    forcing: sp.Matrix
    lagrange: list[sp.Expr]


def reduce_trig(expr: sp.Expr, x: sp.Symbol) -> sp.Expr:
    """Exact normal form of a polynomial in sin x, cos x: replace sin² by 1 − cos².

    Two polynomials in sin x, cos x are equal as functions iff their normal forms are
    identical: the remainder modulo S² + C² − 1 (as a polynomial in S = sin x) is unique and
    at most linear in S.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``sin(x)``, ``cos(x)`` (other symbols allowed).
    x : sympy.Symbol
        The angle.

    Returns
    -------
    sympy.Expr
        The remainder, at most linear in ``sin(x)``.

    Raises
    ------
    TypeError
        ``expr`` is not a sympy expression or ``x`` is not a sympy symbol.

    Examples
    --------
    >>> a = sp.Symbol("alpha")
    >>> reduce_trig(sp.sin(a) ** 2 + sp.cos(a) ** 2, a)
    1
    """
    if isinstance(expr, bool) or not isinstance(expr, (sp.Basic, int, float)):
        raise TypeError(f"expr: must be a sympy expression, got {type(expr).__name__}")
    expr = sp.sympify(expr)
    if not isinstance(x, sp.Symbol):
        raise TypeError(f"x: must be a sympy Symbol, got {type(x).__name__}")
    S, C = sp.symbols("S_, C_")
    e = sp.expand(expr.subs({sp.sin(x): S, sp.cos(x): C}))
    r = sp.rem(sp.Poly(e, S), sp.Poly(S ** 2 + C ** 2 - 1, S)).as_expr()
    return sp.expand(r).subs({S: sp.sin(x), C: sp.cos(x)})


@functools.cache
def derivation() -> Derivation:
    r"""Derive the mechanics of the robot with sympy, from the rolling constraints.

    Construction (no formula of the paper is used): the cylinder centre is
    :math:`G = (-R\psi, R)` with :math:`\psi = \alpha - \beta` (rolling on the floor); the
    contact point with the board is :math:`P = G + R(-\sin\alpha, \cos\alpha)` (the board is
    tangent, its normal :math:`(-\sin\alpha, \cos\alpha)`); the board has rolled by the arc
    :math:`R\beta`, so :math:`O' = P + R\beta(\cos\alpha, \sin\alpha)`;
    :math:`C = O' + a\,n`, :math:`B = O' + l\,n`.  The kinetic energy is the sum for the board
    and rod (:math:`M, J`, angular velocity :math:`\dot\alpha`), the flywheel (:math:`m` at
    :math:`B`, :math:`J_m`, angular velocity :math:`\dot\alpha+\dot\varphi`), the rotor
    (:math:`J_u`, :math:`\dot\alpha+\gamma\dot\varphi`; its mass is part of :math:`M`) and the
    cylinder (:math:`m_0` at :math:`G`, :math:`J_0`, :math:`\dot\psi`); the force function is
    :math:`-g(Mz_C + mz_B)` (constant :math:`-gm_0R` dropped).  Lagrange's equations
    :math:`\frac{d}{dt}\partial_{\dot q}T - \partial_q T = \partial_q \bar U + Q_q` with
    :math:`Q_\varphi = Q` are formed as ``mass · q̈ = forcing + (0, 0, Q)``.

    The paper's printed (reconstructed) formulas are data in
    :mod:`rootstab_lib.papers.golubev2003`; the comparison is
    :func:`rootstab_lib.checks.golubev2003.derivation_residuals`.  Cached: the derivation runs
    once per process (~1 s).

    Correct because it is Lagrange's method applied literally: the positions are built from
    the two rolling constraints (no slipping on the floor and on the board), velocities are
    their exact Jacobians, and :func:`reduce_trig` brings every coefficient to a unique normal
    form, so the result is exact (no series truncation).

    Returns
    -------
    Derivation

    Examples
    --------
    >>> D = derivation()
    >>> D.mass.shape, D.mass[1, 2]
    ((3, 3), 0)
    """
    s = {n: sp.Symbol(n, positive=True) for n in _PARAM_NAMES if n != "gamma"}
    s["gamma"] = sp.Symbol("gamma", real=True)
    R, m0, J0, l, m, Jm, Ju, gam, a, M, J, g = (s[n] for n in _PARAM_NAMES)
    al, be, ph = sp.symbols("alpha beta varphi", real=True)
    ad, bd, pd = sp.symbols("alpha_d beta_d varphi_d", real=True)
    add, bdd, pdd = sp.symbols("alpha_dd beta_dd varphi_dd", real=True)
    Q = sp.Symbol("Q", real=True)
    q, qd = (al, be, ph), (ad, bd, pd)

    def vel(r: sp.Matrix) -> sp.Matrix:
        return r.jacobian(sp.Matrix(q)) * sp.Matrix(qd)

    psi = al - be
    G = sp.Matrix([-R * psi, R])
    n = sp.Matrix([-sp.sin(al), sp.cos(al)])
    P = G + R * n
    O = P + R * be * sp.Matrix([sp.cos(al), sp.sin(al)])
    C = O + a * n
    B = O + l * n
    psid = ad - bd
    vG, vC, vB = vel(G), vel(C), vel(B)
    T = (M * vC.dot(vC) + J * ad ** 2 + m * vB.dot(vB) + Jm * (ad + pd) ** 2
         + Ju * (ad + gam * pd) ** 2 + m0 * vG.dot(vG) + J0 * psid ** 2) / 2
    T = reduce_trig(T, al)
    U = sp.expand(-g * (M * C[1] + m * B[1]))
    L = T + U
    mass = sp.zeros(3, 3)
    forcing = sp.zeros(3, 1)
    lagrange = []
    for i in range(3):
        p_i = sp.diff(L, qd[i])
        for k in range(3):
            mass[i, k] = reduce_trig(sp.diff(p_i, qd[k]), al)
        rest = sum(sp.diff(p_i, q[k]) * qd[k] for k in range(3)) - sp.diff(L, q[i])
        forcing[i] = reduce_trig(-rest, al)
        lagrange.append(sum(mass[i, k] * (add, bdd, pdd)[k] for k in range(3)) - forcing[i]
                        - (Q if i == 2 else 0))

    return Derivation(sym=s, q=q, qd=qd, qdd=(add, bdd, pdd), Q=Q,
                      points={"G": G, "P": P, "O'": O, "C": C, "B": B}, T=T, U=U, mass=mass,
                      forcing=forcing, lagrange=lagrange)


class _Numeric(NamedTuple):
    mf: Callable[..., Any]   # (alpha, beta, alpha_d, beta_d, phi_d, *params) -> 6 mass + 3 forcing
    E: Callable[..., Any]    # same arguments -> T - U


@functools.cache
def _numeric() -> _Numeric:
    """Lambdified mass matrix, forcing and energy (scalar ``math`` code, common subexpressions)."""
    D = derivation()
    al, be, _ = D.q
    ad, bd, pd = D.qd
    args = [al, be, ad, bd, pd] + [D.sym[n] for n in _PARAM_NAMES]
    Mq = D.mass
    entries = [Mq[0, 0], Mq[0, 1], Mq[0, 2], Mq[1, 1], Mq[1, 2], Mq[2, 2],
               D.forcing[0], D.forcing[1], D.forcing[2]]
    f_mf = sp.lambdify(args, entries, modules="math", cse=True)
    f_E = sp.lambdify(args, D.T - D.U, modules="numpy", cse=True)
    return _Numeric(mf=f_mf, E=f_E)


@functools.lru_cache(maxsize=16)
def _numeric_np(pv: tuple[float, ...]) -> Callable[..., Any]:
    """:func:`_numeric`'s ``mf`` for the parameter values ``pv`` as numpy code.

    The values are substituted before the code is generated, so the parameter-only
    subexpressions are folded into numbers and one call evaluates a batch of states cheaply.
    """
    D = derivation()
    al, be, _ = D.q
    ad, bd, pd = D.qd
    sub = {D.sym[n]: v for n, v in zip(_PARAM_NAMES, pv, strict=True)}
    Mq = D.mass
    entries = [Mq[0, 0], Mq[0, 1], Mq[0, 2], Mq[1, 1], Mq[1, 2], Mq[2, 2],
               D.forcing[0], D.forcing[1], D.forcing[2]]
    entries = [sp.expand(sp.sympify(e).subs(sub)) for e in entries]
    return sp.lambdify([al, be, ad, bd, pd], entries, modules="numpy", cse=True)


def _pvals(p: RobotParams) -> tuple[float, ...]:
    """The parameter values in the argument order of :func:`_numeric`."""
    return (p.R, p.m0, p.J_0, p.l, p.m, p.J_m, p.J_u, p.gamma, p.a, p.M, p.J, p.g)


def mass_matrix(params: RobotParams, alpha: float, beta: float) -> np.ndarray:
    r"""The kinetic-energy matrix of (1.2) at (α, β) (generated from the derivation).

    ``D.mass`` of :func:`derivation` evaluated numerically: :math:`T = \frac12\dot q^{\mathsf T}
    M(\alpha,\beta)\dot q` with :math:`q = (\alpha, \beta, \varphi)`.

    Parameters
    ----------
    params : RobotParams
    alpha, beta : float
        The tilt and the rolling angle (rad).

    Returns
    -------
    numpy.ndarray
        Symmetric positive definite, shape (3, 3).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`, or an angle is not a real number.
    ValueError
        An angle is not finite.

    Examples
    --------
    >>> Mq = mass_matrix(RobotParams(), 0.0, 0.0)
    >>> bool(np.isclose(np.linalg.det(Mq), RobotParams().Delta0))     # Δ0 of §2
    True
    """
    p = instance(params, RobotParams, "params")
    m11, m12, m13, m22, m23, m33, *_ = _numeric().mf(
        real_scalar(alpha, "alpha"), real_scalar(beta, "beta"), 0.0, 0.0, 0.0, *_pvals(p))
    return np.array([[m11, m12, m13], [m12, m22, m23], [m13, m23, m33]])


def energy(params: RobotParams, alpha: Any, beta: Any, alpha_dot: Any, beta_dot: Any,
           phi_dot: Any) -> Any:
    r"""Total energy :math:`T - \bar U` of (1.2), (1.4) (the force function without its constant).

    Conserved when :math:`Q = 0`; in general :math:`\dot E = Q\dot\varphi` (the only
    non-potential force is :math:`Q` on :math:`\varphi`; the rolling constraints do no work).

    Parameters
    ----------
    params : RobotParams
    alpha, beta, alpha_dot, beta_dot, phi_dot : float or array_like
        The state (arrays broadcast, e.g. a trajectory of :func:`simulate`).

    Returns
    -------
    float or numpy.ndarray
        The energy (J).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.
    ValueError
        A state value is not finite.

    Examples
    --------
    >>> p = RobotParams()
    >>> round(float(energy(p, 0.0, 0.0, 0.0, 0.0, 0.0)), 4)    # (g/R)(b + c) at rest upright
    45.08
    """
    p = instance(params, RobotParams, "params")
    vals = []
    for name, v in (("alpha", alpha), ("beta", beta), ("alpha_dot", alpha_dot),
                    ("beta_dot", beta_dot), ("phi_dot", phi_dot)):
        arr = real_array(v, name, nonempty=False)
        vals.append(arr if arr.ndim else float(arr))
    return _numeric().E(*vals, *_pvals(p))


def accelerations(params: RobotParams, state: Any, Q: float = 0.0) -> np.ndarray:
    r"""The accelerations :math:`(\ddot\alpha, \ddot\beta, \ddot\varphi)` of (1.5).

    Solves ``mass · q̈ = forcing + (0, 0, Q)`` (the generated Lagrange equations) by Cramer's
    rule for the symmetric 3×3 mass matrix — exact algebra, well conditioned since the
    matrix is positive definite (its determinant is :math:`\Delta_0 > 0` at
    :math:`\alpha = \beta = 0`).  The same kernel is the right-hand side of :func:`simulate`.

    Parameters
    ----------
    params : RobotParams
    state : array_like of 6 floats
        ``(α, β, φ, α̇, β̇, φ̇)`` (φ does not enter: the equations are invariant under
        turning the flywheel).
    Q : float, optional
        The generalised force on :math:`\varphi` (N·m); with the motor law (4.1)
        :math:`Q = c_1u - c_2\dot\varphi`.

    Returns
    -------
    numpy.ndarray
        Shape (3,).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`, ``Q`` is not a real number.
    ValueError
        ``state`` does not have 6 finite values, ``Q`` is not finite.

    Examples
    --------
    >>> p = RobotParams()
    >>> accelerations(p, [0, 0, 0, 0, 0, 0])             # the upright rest is an equilibrium
    array([0., 0., 0.])
    >>> bool(accelerations(p, [0.01, 0, 0, 0, 0, 0])[0] > 0)     # and an unstable one
    True
    """
    p = instance(params, RobotParams, "params")
    y = real_array(state, "state", nonempty=False).ravel()
    if y.shape != (6,):
        raise ValueError(f"state: need 6 values (alpha, beta, phi, alpha_dot, beta_dot, "
                         f"phi_dot), got {y.size}")
    Q = real_scalar(Q, "Q")
    return np.array(_accel(_numeric().mf, _pvals(p), y[0], y[1], y[3], y[4], y[5], Q))


def _accel(mf: Callable[..., Any], pv: tuple[float, ...], al: float, be: float, ad: float,
           bd: float, pd: float, Q: float) -> tuple[float, float, float]:
    """Cramer's rule for ``mass · q̈ = forcing + (0, 0, Q)`` (the kernel of :func:`simulate`)."""
    m11, m12, m13, m22, m23, m33, f1, f2, f3 = mf(al, be, ad, bd, pd, *pv)
    f3 = f3 + Q
    # m23 == 0 identically, kept for generality
    c11 = m22 * m33 - m23 * m23
    c12 = m13 * m23 - m12 * m33
    c13 = m12 * m23 - m13 * m22
    det = m11 * c11 + m12 * c12 + m13 * c13
    c22 = m11 * m33 - m13 * m13
    c23 = m12 * m13 - m11 * m23
    c33 = m11 * m22 - m12 * m12
    return ((c11 * f1 + c12 * f2 + c13 * f3) / det, (c12 * f1 + c22 * f2 + c23 * f3) / det,
            (c13 * f1 + c23 * f2 + c33 * f3) / det)


# ----------------------------------------------------------------------------------------------
# f(gamma)
# ----------------------------------------------------------------------------------------------

def f_gamma(gamma: Any, j: float) -> Any:
    r""":math:`f(\gamma) = a_{\alpha\varphi}/a_{\varphi\varphi} = (j+\gamma)/(j+\gamma^2)`,
    :math:`j = J_m/J_u` (§1 of Golubev 2003, after (1.5)).

    Parameters
    ----------
    gamma : float or array_like
        Gear ratio(s).
    j : float
        :math:`J_m/J_u > 0`.

    Returns
    -------
    float or numpy.ndarray
        A float for a scalar ``gamma``, else an array of its shape.

    Raises
    ------
    TypeError
        ``j`` is not a real number, or ``gamma`` is not numeric.
    ValueError
        ``j <= 0`` or not finite; ``gamma`` not finite.

    Examples
    --------
    >>> f_gamma(-10.0, 300.0)
    0.725
    """
    j = positive(j, "j")
    g = real_array(gamma, "gamma", nonempty=False)
    return (j + g) / (j + g ** 2) if g.ndim else float((j + g) / (j + g ** 2))


class FGammaExtrema(NamedTuple):
    r"""The zero and the extrema of :math:`f(\gamma)` (§1 of Golubev 2003); see
    :func:`f_gamma_extrema`.

    Parameters
    ----------
    gamma_star : float
        The zero :math:`\gamma^* = -j`.
    gamma1, gamma2 : float
        The minimiser :math:`\gamma_1 < \gamma^*` and the maximiser :math:`0 < \gamma_2`.
    fmin, fmax : float
        :math:`f(\gamma_1) = 1/(2\gamma_1) < 0` and :math:`f(\gamma_2) = 1/(2\gamma_2) > 1`.

    Examples
    --------
    >>> f_gamma_extrema(1.0).gamma_star
    -1.0
    """

    gamma_star: float
    gamma1: float
    gamma2: float
    fmin: float
    fmax: float


def f_gamma_extrema(j: float) -> FGammaExtrema:
    r"""The zero :math:`\gamma^*=-j` and the extrema of :math:`f` (§1 of Golubev 2003).

    :math:`f'(\gamma) = 0 \iff \gamma^2 + 2j\gamma - j = 0`, so
    :math:`\gamma_{1,2} = -j \mp \sqrt{j(1+j)}`, and there :math:`f = 1/(2\gamma)` (from
    :math:`j+\gamma^2 = 2\gamma(j+\gamma)`).  :math:`\gamma_2` is computed as
    :math:`j/(j+\sqrt{j(1+j)})`, the same number without the cancellation of
    :math:`-j+\sqrt{j(1+j)}` for large :math:`j`.

    Parameters
    ----------
    j : float
        :math:`J_m/J_u > 0`.

    Returns
    -------
    FGammaExtrema

    Raises
    ------
    TypeError
        ``j`` is not a real number.
    ValueError
        ``j <= 0`` or not finite.

    Examples
    --------
    >>> ex = f_gamma_extrema(300.0)
    >>> round(ex.gamma2, 6), round(ex.fmax, 6)
    (0.499584, 1.000833)
    """
    j = positive(j, "j")
    r = math.sqrt(j * (1 + j))
    g1, g2 = -j - r, -j + r
    # g2 = j / (j + r) avoids cancellation for large j
    g2 = j / (j + r)
    return FGammaExtrema(gamma_star=-j, gamma1=g1, gamma2=g2, fmin=1 / (2 * g1),
                         fmax=1 / (2 * g2))

