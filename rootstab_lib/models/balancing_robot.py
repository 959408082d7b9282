r"""The robot-equilibrist on a cylinder (Golubev 2003): mechanics, linear design, saturation.

A board DE rolls without slipping on a homogeneous cylinder (radius :math:`R`, mass
:math:`m_0`, central moment :math:`J_0`) that rolls without slipping on the floor; a rod
:math:`O'B` normal to the board carries at :math:`B` (height :math:`l`) a flywheel (mass
:math:`m`, moment :math:`J_m`) driven through a gear of ratio :math:`\gamma` by a motor whose
rotor has moment :math:`J_u`.  Board, rod and fixed parts: mass :math:`M`, centre of mass
:math:`C` at height :math:`a`, central moment :math:`J`.  Coordinates: the tilt :math:`\alpha`
of the board, the rolling angle :math:`\beta` of the board on the cylinder, the flywheel angle
:math:`\varphi` (the cylinder turns by :math:`\psi = \alpha-\beta`).

What is here (equation numbers of Golubev 2003):

* :class:`RobotParams` — the parameters with units, defaults = §7, ``g`` a field;
* :func:`derivation` — the sympy derivation from the rolling constraints: geometry (1.1),
  kinetic energy (1.2)–(1.3), force function (1.4), Lagrange equations (1.5) (compared with
  the printed formulas by :mod:`rootstab_lib.checks.golubev2003`); the numerical
  equations of motion are *generated* from it (lambdified on first use and cached, so importing
  this module is fast);
* the linear design: :func:`coefficients` ((2.2)–(2.3), (3.1), (3.6), (3.8), (4.2)),
  :func:`linear_model`, :func:`kappa_gains` ((3.7)), :func:`voltage_gains` ((4.4)),
  :func:`chi` ((4.8));
* the stabilisable region: the paper's (5.14) (:func:`region_coefficients_paper`), its
  correction (:func:`region_coefficients`), and the exact null-controllable strip of the
  5-state model with the motor's back-EMF (:func:`stabilisable_strip`), checked by linear
  programming (:func:`min_control_amplitude`);
* :func:`simulate` — the nonlinear robot (1.5) with the motor law (4.1) and the saturated
  voltage (4.5) (``scipy.integrate.solve_ivp``); :func:`max_recoverable_tilt`;
* the special motions 1°–2° and the manoeuvre (1.6)–(1.10).

The chapter's widget frames and the robot drawing are in
:mod:`rootstab_lib.chapters.ch3_balancing_robot`.

The OCR of the paper prints :math:`\kappa` as ``k`` (in (1.3), (1.6), (1.8), (4.4)), drops the
dot of :math:`\dot\varphi` (in (3.1)–(3.3), (4.1)) and prints :math:`\bar u` as ``y`` (in
(4.2)); this module uses the reconstructed forms (see the chapter and
:mod:`rootstab_lib.papers.golubev2003`).

Examples
--------
>>> p = RobotParams()
>>> round(p.zc, 6), round(p.zc_bar, 6)        # criterion (4.6): z'_c > bar z'_c
(0.82, 0.272222)
>>> mu1, mu2 = mu_roots(p)
>>> round(mu1, 2), round(mu2, 2)              # §7 prints -7.3 and 11.5
(-7.29, 11.52)
>>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
>>> np.round(k, 3)                             # §7 prints -64, 4.49, -14.4, 0.53, -0.95
array([-64.018,   4.496, -14.368,   0.531,  -0.951])
"""

from __future__ import annotations

import functools
import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields, replace
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.poly import poly_from_roots
from rootstab_lib.validation import positive

__all__ = [
    "RobotParams",
    "derivation",
    "reduce_trig",
    "mass_matrix",
    "energy",
    "f_gamma",
    "f_gamma_extrema",
    "coefficients",
    "mu_roots",
    "linear_model",
    "char_poly_coeffs",
    "kappa_gains",
    "voltage_gains",
    "chi",
    "gains_k4_zero",
    "region_coefficients_paper",
    "region_coefficients",
    "stabilisable_strip",
    "Strip",
    "min_control_amplitude",
    "SimResult",
    "simulate",
    "recovers",
    "max_recoverable_tilt",
    "recoverable_tilt_scan",
    "hold_tilt_torque",
    "beta_ddot_constant_tilt",
    "phi_ddot_consistency",
    "beta_prescribed_alpha",
    "maneuver_increment",
    "relay_trajectory",
    "camera_ratio",
    "flywheel_offset_speed",
]


# ----------------------------------------------------------------------------------------------
# parameters
# ----------------------------------------------------------------------------------------------

def _num(name: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        raise TypeError(f"{name}: must be a real number, got {type(v).__name__}")
    v = float(v)
    if not math.isfinite(v):
        raise ValueError(f"{name}: must be finite, got {v}")
    return v


@dataclass(frozen=True)
class RobotParams:
    """Parameters of the robot; defaults are those of §7 of Golubev 2003 (SI units).

    Attributes (unit): ``l`` (m) height of the flywheel centre B above the board; ``m0`` (kg)
    cylinder mass; ``c1`` (N·m/V) motor torque constant of (4.1) (§7 prints −0.8); ``J_m``
    (kg·m²) flywheel central moment; ``R`` (m) cylinder radius; ``M`` (kg) board + rod mass;
    ``c2`` (N·m·s) back-EMF (damping) coefficient of (4.1); ``J`` (kg·m²) board + rod central
    moment; ``a`` (m) height of their centre of mass C; ``m`` (kg) flywheel mass; ``J_u``
    (kg·m²) rotor moment; ``J_0`` (kg·m²) cylinder central moment; ``gamma`` (1) gear ratio
    flywheel → rotor; ``u0`` (V) voltage limit of (4.5); ``g`` (m/s²) gravity (§7 does not say
    which value; 9.8 is the one that reproduces its printed digits, see the chapter).

    Raises ``ValueError`` for non-physical values (non-positive lengths, masses, moments,
    ``u0``, ``g``; negative ``c2``; ``c1 = 0``) and for ``gamma = -J_m/J_u`` (then
    :math:`a_{\\alpha\\varphi} = 0`: the flywheel has no influence on the tilt — the paper's
    :math:`\\gamma^*`).

    Examples
    --------
    >>> RobotParams().a_pp, RobotParams().a_ap
    (0.04, 0.029)
    >>> RobotParams(R=-1)
    Traceback (most recent call last):
    ...
    ValueError: R: must be > 0, got -1.0
    """

    l: float = 1.0
    m0: float = 3.0
    c1: float = -0.8
    J_m: float = 0.03
    R: float = 0.05
    M: float = 2.0
    c2: float = 0.76
    J: float = 0.297
    a: float = 0.55
    m: float = 3.0
    J_u: float = 1e-4
    J_0: float = 3.75e-3
    gamma: float = -10.0
    u0: float = 12.0
    g: float = 9.8

    def __post_init__(self) -> None:
        positive = ("l", "m0", "J_m", "R", "M", "J", "a", "m", "J_u", "J_0", "u0", "g")
        for f in fields(self):
            v = _num(f.name, getattr(self, f.name))
            object.__setattr__(self, f.name, v)
            if f.name in positive and not v > 0:
                raise ValueError(f"{f.name}: must be > 0, got {v}")
        if self.c2 < 0:
            raise ValueError(f"c2: back-EMF coefficient must be >= 0, got {self.c2}")
        if self.c1 == 0:
            raise ValueError("c1: must be nonzero (no control otherwise)")
        if abs(self.a_ap) <= 1e-12 * (self.J_m + abs(self.gamma) * self.J_u):
            raise ValueError(f"gamma: gamma = -J_m/J_u = {self.gamma} makes a_alpha_phi = 0 "
                             "(the flywheel loses its influence on alpha, beta)")

    def replace(self, **kw: Any) -> RobotParams:
        """A copy with some fields changed (validated)."""
        return replace(self, **kw)

    # --- the abbreviations of (1.3), (2.2)
    @property
    def zc(self) -> float:
        """z'_c = (aM + lm)/(M + m), height of the centre of mass above the board, (1.3)."""
        return (self.a * self.M + self.l * self.m) / (self.M + self.m)

    @property
    def b(self) -> float:
        return self.R * (self.M + self.m) * (self.R + self.zc)

    @property
    def c(self) -> float:
        return (self.M + self.m) * self.R ** 2

    @property
    def e(self) -> float:
        return self.J_0 + self.m0 * self.R ** 2

    @property
    def d(self) -> float:
        return (self.M * self.a ** 2 + self.m * self.l ** 2 + self.J + self.J_m + self.J_u
                + self.e)

    @property
    def kappa(self) -> float:
        """κ = R(M+m)(2R + z'_c) of (1.3) (printed ``k`` by the OCR); κ = b + c."""
        return self.R * (self.M + self.m) * (2 * self.R + self.zc)

    @property
    def a_aa(self) -> float:
        return 4 * self.b + self.d

    @property
    def a_ab(self) -> float:
        return 2 * (self.b + self.c) + self.e

    @property
    def a_bb(self) -> float:
        return 4 * self.c + self.e

    @property
    def a_pp(self) -> float:
        return self.J_m + self.gamma ** 2 * self.J_u

    @property
    def a_ap(self) -> float:
        return self.J_m + self.gamma * self.J_u

    @property
    def Delta(self) -> float:
        return self.a_aa * self.a_bb - self.a_ab ** 2

    @property
    def Delta0(self) -> float:
        return self.a_pp * self.Delta - self.a_ap ** 2 * self.a_bb

    @property
    def zc_bar(self) -> float:
        """bar z'_c = R[1 + 4R²(M+m)/(J_0 + m_0R²)] of criterion (4.6)."""
        return self.R * (1 + 4 * self.R ** 2 * (self.M + self.m) / self.e)

    @property
    def j(self) -> float:
        """j = J_m / J_u of f(γ)."""
        return self.J_m / self.J_u


def _check_params(params: Any) -> RobotParams:
    if not isinstance(params, RobotParams):
        raise TypeError(f"params: must be a RobotParams, got {type(params).__name__}")
    return params


# ----------------------------------------------------------------------------------------------
# symbolic derivation (1.1)-(1.5)
# ----------------------------------------------------------------------------------------------

_PARAM_NAMES = ("R", "m0", "J_0", "l", "m", "J_m", "J_u", "gamma", "a", "M", "J", "g")


@dataclass(frozen=True)
class Derivation:
    """The objects of the derivation (sympy); see :func:`derivation`."""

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

    Examples
    --------
    >>> a = sp.Symbol("alpha")
    >>> reduce_trig(sp.sin(a) ** 2 + sp.cos(a) ** 2, a)
    1
    """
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


@functools.cache
def _numeric() -> dict[str, Callable[..., Any]]:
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
    return {"mf": f_mf, "E": f_E}


def _pvals(p: RobotParams) -> tuple[float, ...]:
    return (p.R, p.m0, p.J_0, p.l, p.m, p.J_m, p.J_u, p.gamma, p.a, p.M, p.J, p.g)


def mass_matrix(params: RobotParams, alpha: float, beta: float) -> np.ndarray:
    r"""The kinetic-energy matrix of (1.2) at (α, β) (generated from the derivation).

    Examples
    --------
    >>> Mq = mass_matrix(RobotParams(), 0.0, 0.0)
    >>> bool(np.isclose(np.linalg.det(Mq), RobotParams().Delta0))     # Δ0 of §2
    True
    """
    p = _check_params(params)
    m11, m12, m13, m22, m23, m33, *_ = _numeric()["mf"](
        _num("alpha", alpha), _num("beta", beta), 0.0, 0.0, 0.0, *_pvals(p))
    return np.array([[m11, m12, m13], [m12, m22, m23], [m13, m23, m33]])


def energy(params: RobotParams, alpha: Any, beta: Any, alpha_dot: Any, beta_dot: Any,
           phi_dot: Any) -> Any:
    r"""Total energy :math:`T - \bar U` (the force function without its constant).

    Conserved when :math:`Q = 0`; in general :math:`\dot E = Q\dot\varphi`.

    Examples
    --------
    >>> p = RobotParams()
    >>> round(float(energy(p, 0.0, 0.0, 0.0, 0.0, 0.0)), 4)    # (g/R)(b + c) at rest upright
    45.08
    """
    p = _check_params(params)
    return _numeric()["E"](alpha, beta, alpha_dot, beta_dot, phi_dot, *_pvals(p))


# ----------------------------------------------------------------------------------------------
# f(gamma)
# ----------------------------------------------------------------------------------------------

def f_gamma(gamma: Any, j: float) -> Any:
    r""":math:`f(\gamma) = a_{\alpha\varphi}/a_{\varphi\varphi} = (j+\gamma)/(j+\gamma^2)`,
    :math:`j = J_m/J_u` (§1 of Golubev 2003).

    Examples
    --------
    >>> f_gamma(-10.0, 300.0)
    0.725
    """
    j = _num("j", j)
    if not j > 0:
        raise ValueError(f"j: J_m/J_u must be > 0, got {j}")
    g = np.asarray(gamma, dtype=float)
    return (j + g) / (j + g ** 2) if g.ndim else float((j + g) / (j + g ** 2))


def f_gamma_extrema(j: float) -> dict[str, float]:
    r"""The zero :math:`\gamma^*=-j` and the extrema of :math:`f`.

    :math:`f'(\gamma) = 0 \iff \gamma^2 + 2j\gamma - j = 0`, so
    :math:`\gamma_{1,2} = -j \mp \sqrt{j(1+j)}`, and there :math:`f = 1/(2\gamma)` (from
    :math:`j+\gamma^2 = 2\gamma(j+\gamma)`).

    Examples
    --------
    >>> ex = f_gamma_extrema(300.0)
    >>> round(ex["gamma2"], 6), round(ex["fmax"], 6)
    (0.499584, 1.000833)
    """
    j = _num("j", j)
    if not j > 0:
        raise ValueError(f"j: J_m/J_u must be > 0, got {j}")
    r = math.sqrt(j * (1 + j))
    g1, g2 = -j - r, -j + r
    # g2 = j / (j + r) avoids cancellation for large j
    g2 = j / (j + r)
    return {"gamma_star": -j, "gamma1": g1, "gamma2": g2, "fmin": 1 / (2 * g1),
            "fmax": 1 / (2 * g2)}


# ----------------------------------------------------------------------------------------------
# linear design §2-§4
# ----------------------------------------------------------------------------------------------

def coefficients(params: RobotParams) -> dict[str, float]:
    r"""All the abbreviations of §2–§4 (floats), in the paper's notation.

    Keys: ``b c d e kappa a_aa a_ab a_bb a_pp a_ap Delta Delta0 zc zc_bar`` ((1.3), (2.2));
    ``a31 a41 a51 a52 b3 b4 b5`` ((3.1)); ``c13 c14 c15 c20 c34 c35 c55`` ((3.6));
    ``d10 d12 d14 d24 d35 d45 d55`` ((3.8)); ``A B C`` ((4.2)).

    Examples
    --------
    >>> co = coefficients(RobotParams())
    >>> co["A"] > 0, co["d45"] > 0                    # A > 0 as a_αφ > 0; (4.6) holds
    (True, True)
    """
    p = _check_params(params)
    g, R = p.g, p.R
    b, c, e = p.b, p.c, p.e
    D, aab, aaa, abb, aap = p.Delta, p.a_ab, p.a_aa, p.a_bb, p.a_ap
    E = b * e - 2 * c * e - 4 * c ** 2
    out = {n: getattr(p, n) for n in ("b", "c", "d", "e", "kappa", "a_aa", "a_ab", "a_bb",
                                      "a_pp", "a_ap", "Delta", "Delta0", "zc", "zc_bar")}
    out.update(
        a31=-g * c * aab / (R * D), a41=-g * c * aaa / (R * D), a51=g * b / (R * aap),
        a52=-g * c / (R * aap), b3=-abb / D, b4=-aab / D, b5=1 / aap,
        c13=abb / D, c14=aab / D, c15=-1 / aap, c20=g * c * aab / (R * D),
        c34=-g * c / (R * D), c35=g * E / (R * D * aap), c55=g ** 2 * c ** 2 / (R ** 2 * D * aap),
        d12=D / abb, d14=R * aab * D / (g * c * abb), d10=g * c * aab / (R * abb),
        d24=R * D / (g * c), d35=R ** 2 * D / (g ** 2 * c ** 2 * abb) * (D - E * aab / c),
        d45=E * R ** 2 * D / (g ** 2 * c ** 3), d55=R ** 2 * aap * D / (g ** 2 * c ** 2),
        A=p.Delta0 / (aap * D),
        B=g / R * (b * p.a_pp / aap - c * aab * aap / D),
        C=g * c * p.a_pp / (R * aap),
    )
    return out


def mu_roots(params: RobotParams) -> tuple[float, float]:
    r"""The roots :math:`\mu_1 < 0 < \mu_2` (s⁻²) of the quadratic (2.3) in :math:`\lambda = s^2`.

    :math:`\Delta_0\lambda^2 + \frac{g a_{\varphi\varphi}}{R}(2ca_{\alpha\beta} -
    ba_{\beta\beta})\lambda - \frac{g^2c^2a_{\varphi\varphi}}{R^2} = 0`; the product of the
    roots is negative (Δ0 > 0), so they are real and of opposite signs.  Computed in the
    cancellation-free form.

    Examples
    --------
    >>> [round(m, 3) for m in mu_roots(RobotParams())]      # §7: -7.3 and 11.5
    [-7.293, 11.519]
    """
    p = _check_params(params)
    g, R, b, c = p.g, p.R, p.b, p.c
    A2 = p.Delta0
    B1 = g * p.a_pp / R * (2 * c * p.a_ab - b * p.a_bb)
    C0 = -(g * c) ** 2 * p.a_pp / R ** 2
    disc = math.sqrt(B1 * B1 - 4 * A2 * C0)
    q = -0.5 * (B1 + math.copysign(disc, B1))
    r1, r2 = q / A2, C0 / q
    return (min(r1, r2), max(r1, r2))


def linear_model(params: RobotParams, input: str = "voltage") -> tuple[np.ndarray, np.ndarray]:
    r"""The 5-state linear model, :math:`x = (\alpha, \beta, \dot\alpha, \dot\beta, \dot\varphi)`.

    ``input="ubar"``: the paper's (3.1), :math:`\dot x = \mathcal A x + \mathcal B\bar u`
    (the fifth state is :math:`\dot\varphi`; the OCR dropped its dot).
    ``input="voltage"``: input the voltage :math:`u`, from (2.1) with the motor law (4.1)
    :math:`Q = c_1u - c_2\dot\varphi` — the back-EMF term makes the matrix differ from
    :math:`\mathcal A`.  Derived here by solving the linearised (2.1) with numpy (an
    independent route to the printed :math:`a_{ij}, b_i`).

    Examples
    --------
    >>> A, B = linear_model(RobotParams(), "ubar")
    >>> co = coefficients(RobotParams())
    >>> bool(np.isclose(A[2, 0], co["a31"]) and np.isclose(B[4, 0], co["b5"]))
    True
    """
    p = _check_params(params)
    if input not in ("voltage", "ubar"):
        raise ValueError(f"input: must be 'voltage' or 'ubar', got {input!r}")
    g, R, b, c = p.g, p.R, p.b, p.c
    K = np.array([[p.a_aa, -p.a_ab, p.a_ap], [-p.a_ab, p.a_bb, 0.0], [p.a_ap, 0.0, p.a_pp]])
    # linearised forces: K qdd = P q + Fv qd + G u
    Pq = g / R * np.array([[b, -c, 0.0], [-c, 0.0, 0.0], [0.0, 0.0, 0.0]])
    A = np.zeros((5, 5))
    A[0, 2] = A[1, 3] = 1.0
    if input == "voltage":
        Fv = np.zeros((3, 3))
        Fv[2, 2] = -p.c2
        Gu = np.array([0.0, 0.0, p.c1])
        Ki = np.linalg.inv(K)
        acc_q, acc_v, acc_u = Ki @ Pq, Ki @ Fv, Ki @ Gu
        A[2:5, 0:2] = acc_q[:, 0:2]
        A[2:5, 2:5] = acc_v
        return A, np.concatenate([[0.0, 0.0], acc_u]).reshape(5, 1)
    # ubar = a_ap phidd - g b/R alpha + g c/R beta ; first two rows of (2.1) give (2.4)
    K2 = K[:2, :2]
    rhs_alpha = np.linalg.solve(K2, np.array([0.0, -g * c / R]))   # coefficient of alpha
    rhs_u = np.linalg.solve(K2, np.array([-1.0, 0.0]))            # coefficient of ubar
    A[2, 0], A[3, 0] = rhs_alpha
    A[4, 0], A[4, 1] = g * b / (R * p.a_ap), -g * c / (R * p.a_ap)
    Bm = np.array([0.0, 0.0, rhs_u[0], rhs_u[1], 1.0 / p.a_ap]).reshape(5, 1)
    return A, Bm


def char_poly_coeffs(poles: Any) -> np.ndarray:
    r"""(a1, …, a5) of (3.10): :math:`\prod(\lambda-\lambda_i) = \lambda^5 + a_1\lambda^4 + \dots`.

    Uses :func:`rootstab_lib.poly.poly_from_roots` (Vieta; the paper calls it "Newton's
    binomial rule").  Complex poles must come in conjugate pairs.

    Examples
    --------
    >>> char_poly_coeffs([-1, -1, -1, -1, -1])          # (λ + 1)^5
    array([ 5., 10., 10.,  5.,  1.])
    >>> round(float(char_poly_coeffs([-1 + 1j, -1 - 1j, -2, -3, -4])[-1]), 12)
    48.0
    """
    arr = _poles(poles)
    try:
        c = np.asarray(poly_from_roots(arr))
    except ValueError as exc:
        raise ValueError(f"poles: {exc}") from None
    return np.real(c).astype(float)[1:]


def _poles(poles: Any) -> np.ndarray:
    """5 finite poles (real, or complex in conjugate pairs) as a float or complex array."""
    if isinstance(poles, (str, bytes)) or poles is None or not hasattr(poles, "__iter__"):
        raise TypeError(f"poles: expected 5 numbers, got {type(poles).__name__}")
    vals = list(poles)
    for x in vals:
        if isinstance(x, (bool, np.bool_, str, bytes)) or not isinstance(x, numbers.Number):
            raise TypeError(f"poles: expected numbers, got {x!r}")
    arr = np.array([complex(x) for x in vals])
    if arr.shape != (5,):
        raise ValueError(f"poles: need exactly 5 poles, got {arr.size}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("poles: must be finite")
    if np.all(arr.imag == 0):
        return arr.real.copy()
    return arr


def kappa_gains(params: RobotParams, poles: Any) -> np.ndarray:
    r"""κ1…κ5 of the law (3.2) :math:`\bar u = \kappa\cdot x`, by the paper's (3.7)–(3.8), (3.10).

    Examples
    --------
    >>> from rootstab_lib.placement import place
    >>> p = RobotParams(); poles = [-1.0, -2.0, -3.0, -4.0, -5.0]
    >>> A, B = linear_model(p, "ubar")
    >>> bool(np.allclose(kappa_gains(p, poles), -place(A, B, poles)[0]))
    True
    """
    co = coefficients(params)
    a1, a2, a3, a4, a5 = char_poly_coeffs(poles)
    return np.array([
        co["d12"] * a2 + co["d14"] * a4 - co["d10"],
        -co["d24"] * a4,
        co["d12"] * a1 + co["d14"] * a3 + co["d35"] * a5,
        -co["d24"] * a3 + co["d45"] * a5,
        co["d55"] * a5,
    ])


def voltage_gains(params: RobotParams, poles: Any) -> np.ndarray:
    r"""k1…k5 of the voltage law (4.3),
    :math:`V = k\cdot(\alpha,\beta,\dot\alpha,\dot\beta,\dot\varphi)`.

    From (4.4) (with :math:`\kappa_i`, printed ``k_i`` by the OCR):
    :math:`k_1 = (A\kappa_1 + B)/c_1,\ k_2 = (A\kappa_2 - C)/c_1,\ k_{3,4} = A\kappa_{3,4}/c_1,\
    k_5 = (A\kappa_5 + c_2)/c_1`.  Correct because (4.2), :math:`A\bar u + B\alpha - C\beta =
    c_1u - c_2\dot\varphi`, is an identity of the linear model: :math:`u = V` gives exactly
    :math:`\bar u = \kappa\cdot x`, so the closed loop has the chosen poles.

    Parameters
    ----------
    params : RobotParams
    poles : sequence of 5 real numbers (the closed-loop poles λ1…λ5)

    Examples
    --------
    >>> k = voltage_gains(RobotParams(), [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(float(k[3]), 2)
    0.53
    """
    p = _check_params(params)
    co = coefficients(p)
    kap = kappa_gains(p, poles)
    A = co["A"]
    return np.array([(A * kap[0] + co["B"]) / p.c1, (A * kap[1] - co["C"]) / p.c1,
                     A * kap[2] / p.c1, A * kap[3] / p.c1, (A * kap[4] + p.c2) / p.c1])


def chi(params: RobotParams, poles_bar: Any) -> float:
    r"""The scale factor χ of (4.8): the poles :math:`\chi\bar\lambda_i` give :math:`k_4 = 0`.

    :math:`\kappa_4 = -d_{43}a_3 + d_{45}a_5` and :math:`a_k(\chi\bar\lambda) =
    \chi^k\bar a_k`, so :math:`\kappa_4 = 0 \iff \chi^2 = d_{43}\bar a_3/(d_{45}\bar a_5)`.
    Requires criterion (4.6) (:math:`d_{45} > 0`), else ``ValueError``.

    Examples
    --------
    >>> round(chi(RobotParams(), [-15, -16, -17, -18, -19]), 4)
    0.8344
    """
    p = _check_params(params)
    co = coefficients(p)
    if not co["d45"] > 0:
        raise ValueError(f"params: criterion (4.6) fails (z'_c = {p.zc:.4g} <= bar z'_c = "
                         f"{p.zc_bar:.4g}, d45 <= 0): k4 = 0 is impossible")
    ab = char_poly_coeffs(poles_bar)
    if not (ab[2] > 0 and ab[4] > 0):
        raise ValueError("poles_bar: need stable poles (bar a3 > 0, bar a5 > 0)")
    return math.sqrt(co["d24"] * ab[2] / (co["d45"] * ab[4]))


def gains_k4_zero(params: RobotParams, poles_bar: Any) -> tuple[float, np.ndarray, np.ndarray]:
    """(χ, poles χ·λ̄, voltage gains) of the k4 = 0 design of §4 (4.7)–(4.8).

    Examples
    --------
    >>> x, poles, k = gains_k4_zero(RobotParams(), [-15, -16, -17, -18, -19])
    >>> round(x, 4), np.round(poles, 2), bool(abs(k[3]) < 1e-9)
    (0.8344, array([-12.52, -13.35, -14.19, -15.02, -15.85]), True)
    """
    x = chi(params, poles_bar)
    poles = x * _poles(poles_bar)
    return x, poles, voltage_gains(params, poles)


# ----------------------------------------------------------------------------------------------
# stabilisable region §5
# ----------------------------------------------------------------------------------------------

def region_coefficients_paper(params: RobotParams) -> tuple[float, float]:
    r"""(a_α, a_β) by the paper's printed formulas after (5.14) (reproduces a_β ≈ −4.45 of §7).

    :math:`a_\beta = \mu_1Ra_{\varphi\varphi}/((\mu_2-\mu_1)gc|c_1|a_{\alpha\varphi}
    a_{\beta\beta})`, :math:`a_\alpha = (a_\beta/a_{\beta\beta})(a_{\alpha\beta} -
    gc/(\mu_1R))`.  These formulas are wrong (see :func:`region_coefficients`).

    Examples
    --------
    >>> [round(v, 2) for v in region_coefficients_paper(RobotParams())]  # §7 prints -3.6, -4.45
    [-58.7, -4.45]
    """
    p = _check_params(params)
    mu1, mu2 = mu_roots(p)
    ab = mu1 * p.R * p.a_pp / ((mu2 - mu1) * p.g * p.c * abs(p.c1) * p.a_ap * p.a_bb)
    aa = ab / p.a_bb * (p.a_ab - p.g * p.c / (mu1 * p.R))
    return aa, ab


def region_coefficients(params: RobotParams) -> tuple[float, float]:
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

    Examples
    --------
    >>> [round(v, 3) for v in region_coefficients(RobotParams())]
    [-55.669, -4.224]
    """
    p = _check_params(params)
    _, mu2 = mu_roots(p)
    ab = -p.g * p.c * p.a_pp / (p.R * abs(p.a_ap * p.c1))
    aa = ab * ((p.b * p.a_bb - p.c * p.a_ab) / (p.c * p.a_bb) + p.g * p.c / (p.R * mu2 * p.a_bb))
    return aa, ab


@dataclass(frozen=True)
class Strip:
    r"""The null-controllable set :math:`\{x: |w\cdot x| < u_0\}` of the 5-state linear model.

    ``w``: row over :math:`(\alpha,\beta,\dot\alpha,\dot\beta,\dot\varphi)` (V per unit);
    ``s_plus``: the unstable eigenvalue (1/s); ``u0``: the voltage limit.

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
        """Largest |α| (rad) of a stabilisable state at rest (β = α̇ = β̇ = φ̇ = 0)."""
        return self.u0 / abs(self.w[0])

    def contains(self, x: Any) -> Any:
        return np.abs(np.asarray(x, dtype=float) @ self.w) < self.u0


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

    Examples
    --------
    >>> st = stabilisable_strip(RobotParams())
    >>> round(float(st.max_tilt), 5)
    0.03246
    >>> bool(st.contains([0.03, 0, 0, 0, 0])), bool(st.contains([0.04, 0, 0, 0, 0]))
    (True, False)
    """
    p = _check_params(params)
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

    p = _check_params(params)
    x0 = np.asarray(x0, dtype=float).reshape(5)
    if not np.all(np.isfinite(x0)):
        raise ValueError("x0: must be finite")
    if not horizon > 0 or not isinstance(n_steps, int) or n_steps < 5:
        raise ValueError("horizon must be > 0 and n_steps an int >= 5")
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


# ----------------------------------------------------------------------------------------------
# nonlinear simulation
# ----------------------------------------------------------------------------------------------

@dataclass
class SimResult:
    """Trajectory of :func:`simulate`: arrays over ``t``; ``u`` the applied voltage, ``V`` the
    unsaturated law (4.3), ``Q`` the flywheel torque; ``fell`` whether |α| reached the fall
    angle; ``nfev`` right-hand-side evaluations.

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
        return self.y[0]

    @property
    def beta(self) -> np.ndarray:
        return self.y[1]

    @property
    def phi(self) -> np.ndarray:
        return self.y[2]

    @property
    def alpha_dot(self) -> np.ndarray:
        return self.y[3]

    @property
    def beta_dot(self) -> np.ndarray:
        return self.y[4]

    @property
    def phi_dot(self) -> np.ndarray:
        return self.y[5]


def _state0(x0: Any) -> np.ndarray:
    if isinstance(x0, dict):
        keys = ("alpha", "beta", "phi", "alpha_dot", "beta_dot", "phi_dot")
        bad = set(x0) - set(keys)
        if bad:
            raise ValueError(f"x0: unknown keys {sorted(bad)}")
        x0 = [x0.get(k, 0.0) for k in keys]
    arr = np.asarray(x0, dtype=float).ravel()
    if arr.shape != (6,):
        raise ValueError("x0: need 6 values (alpha, beta, phi, alpha_dot, beta_dot, phi_dot)")
    if not np.all(np.isfinite(arr)):
        raise ValueError("x0: must be finite")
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

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> simulate(p, k, {"alpha": 0.002}, 20.0).fell      # 0.11°: recovers
    False
    >>> simulate(p, k, {"alpha": 0.004}, 20.0).fell      # 0.23°: the voltage limit is too low
    True
    """
    p = _check_params(params)
    if gains is not None and torque is not None:
        raise ValueError("gains, torque: give at most one")
    y0 = _state0(np.zeros(6) if x0 is None else x0)
    t_final = _num("t_final", t_final)
    if not t_final > 0:
        raise ValueError(f"t_final: must be > 0, got {t_final}")
    k = None
    if gains is not None:
        k = np.asarray(gains, dtype=float).ravel()
        if k.shape != (5,) or not np.all(np.isfinite(k)):
            raise ValueError("gains: need 5 finite numbers k1..k5")
    from scipy.integrate import solve_ivp

    mf = _numeric()["mf"]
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
        m11, m12, m13, m22, m23, m33, f1, f2, f3 = mf(al, be, ad, bd, pd, *pv)
        Q = control(t, y)[0]
        f3 = f3 + Q
        # Cramer's rule for the symmetric 3x3 (m23 == 0 identically, kept for generality)
        c11 = m22 * m33 - m23 * m23
        c12 = m13 * m23 - m12 * m33
        c13 = m12 * m23 - m13 * m22
        det = m11 * c11 + m12 * c12 + m13 * c13
        c22 = m11 * m33 - m13 * m13
        c23 = m12 * m13 - m11 * m23
        c33 = m11 * m22 - m12 * m12
        add = (c11 * f1 + c12 * f2 + c13 * f3) / det
        bdd = (c12 * f1 + c22 * f2 + c23 * f3) / det
        pdd = (c13 * f1 + c23 * f2 + c33 * f3) / det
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

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> recovers(p, k, 0.002), recovers(p, k, 0.004)
    (True, False)
    """
    r = simulate(params, gains, {"alpha": _num("alpha0", alpha0)}, t_final)
    if r.fell or r.t[-1] < t_final:
        return False
    y = r.y[:, -1]
    return bool(max(abs(y[0]), abs(y[1]), abs(y[3]), abs(y[4])) < tol)


def max_recoverable_tilt(params: RobotParams, gains: Any, hi: float = 0.6, t_final: float = 20.0,
                         rel_tol: float = 1e-3) -> float:
    r"""Largest initial tilt (rad, robot at rest) the saturated controller recovers from.

    Bisection on :math:`\alpha_0\in(0,` ``hi``) of :func:`recovers`, assuming the recovered set
    is an interval :math:`[0, \alpha_{\max})` along this ray (checked in the chapter by a scan).

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(max_recoverable_tilt(p, k, hi=0.05, rel_tol=1e-2), 4)     # §7 set 2: 0.17°
    0.003
    """
    rel_tol = positive(rel_tol, "rel_tol")
    hi = positive(hi, "hi")
    lo = 0.0
    if not recovers(params, gains, 1e-6, t_final):
        return 0.0
    if recovers(params, gains, hi, t_final):
        return hi
    while hi - lo > rel_tol * hi:
        mid = 0.5 * (lo + hi)
        if recovers(params, gains, mid, t_final):
            lo = mid
        else:
            hi = mid
    return lo


def _design_poles(scale: float, spacing: float) -> np.ndarray:
    scale = _num("scale", scale)
    spacing = _num("spacing", spacing)
    if not scale > 0:
        raise ValueError(f"scale: must be > 0, got {scale}")
    if spacing < 0:
        raise ValueError(f"spacing: must be >= 0, got {spacing}")
    return -scale * (1.0 + spacing * np.arange(5))


def recoverable_tilt_scan(params: RobotParams, scales: Sequence[float], spacing: float,
                          t_final: float = 20.0, rel_tol: float = 1e-2) -> np.ndarray:
    r"""Largest recoverable tilt (rad) for the poles :math:`-s(1 + \delta i)`, i = 0…4, per
    scale ``s`` in ``scales`` (``spacing`` = δ), by :func:`max_recoverable_tilt`.

    Compares how well linear pole-placement designs use the voltage limit with the bound
    ``stabilisable_strip(params).max_tilt`` that no controller can beat.

    Examples
    --------
    >>> a = recoverable_tilt_scan(RobotParams(), [1.0], 0.01)
    >>> round(float(a[0]), 4)
    0.003
    """
    p = _check_params(params)
    out = []
    for sc in scales:
        k = voltage_gains(p, _design_poles(sc, spacing))
        out.append(max_recoverable_tilt(p, k, hi=0.05, t_final=t_final, rel_tol=rel_tol))
    return np.array(out)


# ----------------------------------------------------------------------------------------------
# special motions 1°-2° and the manoeuvre (1.6)-(1.10)
# ----------------------------------------------------------------------------------------------

def hold_tilt_torque(params: RobotParams) -> Callable[[float, np.ndarray], float]:
    r"""The torque :math:`Q(t, y)` that keeps :math:`\ddot\alpha = 0` (computed torque).

    From the full equations ``mass · q̈ = forcing + (0,0,Q)`` with :math:`\ddot\alpha = 0`: the
    second equation gives :math:`\ddot\beta`, the first :math:`\ddot\varphi` (the paper's
    "consistency condition" of 1°), the third then :math:`Q`.

    Examples
    --------
    >>> p = RobotParams()
    >>> r = simulate(p, None, {"alpha": 0.1}, 0.5, torque=hold_tilt_torque(p))
    >>> bool(abs(r.alpha[-1] - 0.1) < 1e-6)
    True
    """
    p = _check_params(params)
    mf = _numeric()["mf"]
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
    positively for α > 0 — needs the minus.)

    Examples
    --------
    >>> round(float(beta_ddot_constant_tilt(RobotParams(), 0.2)), 3)   # < 0 for alpha > 0
    -8.012
    """
    p = _check_params(params)
    al = np.asarray(alpha, dtype=float)
    return -p.g * p.c * np.sin(al) / (p.R * (2 * p.c * (1 + np.cos(al)) + p.e))


def phi_ddot_consistency(params: RobotParams, alpha: float, beta: float, beta_ddot: float) -> float:
    r"""1°: :math:`\ddot\varphi` from :math:`-a'_{\alpha\beta}\ddot\beta = -a_{\alpha\varphi}
    \ddot\varphi + (g/R)I` (for α = 0 it is 2°:
    :math:`\ddot\varphi = -gc\beta/(Ra_{\alpha\varphi})`).

    Examples
    --------
    >>> p = RobotParams()
    >>> round(phi_ddot_consistency(p, 0.0, 0.1, 0.0), 4)      # 2°: -g c beta / (R a_alpha_phi)
    -8.4483
    >>> round(-p.g * p.c * 0.1 / (p.R * p.a_ap), 4)
    -8.4483
    """
    p = _check_params(params)
    I = p.b * math.sin(alpha) - p.c * beta * math.cos(alpha)
    A_ab = p.kappa * (1 + math.cos(alpha)) + p.c * beta * math.sin(alpha) + p.e
    return (A_ab * beta_ddot + p.g / p.R * I) / p.a_ap


def beta_prescribed_alpha(params: RobotParams, alpha0: float, omega: float, beta0: float = 0.0,
                          beta_dot0: float = 0.0, t_final: float | None = None,
                          n: int = 201) -> tuple[np.ndarray, np.ndarray]:
    r"""Integrate the full (1.6) for β with the harmonic tilt (1.7) :math:`\alpha =
    \alpha_0\cos\omega t`; default horizon the manoeuvre time :math:`\pi/\omega`.

    (1.6) is the second Lagrange equation (generated), solved for :math:`\ddot\beta`.
    Returns ``(t, beta)``.

    Examples
    --------
    >>> p = RobotParams()
    >>> t, beta = beta_prescribed_alpha(p, 0.01, 5.0)
    >>> round(float(beta[-1]), 5), round(maneuver_increment(p, 0.01, 5.0), 5)
    (-0.18588, -0.18588)
    """
    from scipy.integrate import solve_ivp

    p = _check_params(params)
    omega = _num("omega", omega)
    if not omega > 0:
        raise ValueError("omega: must be > 0")
    T = math.pi / omega if t_final is None else _num("t_final", t_final)
    mf = _numeric()["mf"]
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

    Examples
    --------
    >>> round(maneuver_increment(RobotParams(), 0.01, 5.0, beta_dot0=0.1), 5)
    -0.12305
    """
    p = _check_params(params)
    return (-2 * alpha0 / (4 * p.c + p.e) * (p.g * p.c / (p.R * omega ** 2) + 2 * p.kappa + p.e)
            + math.pi * beta_dot0 / omega)


def relay_trajectory(mu2: float, u_minus: float, u_plus: float, xi0: float, xi_dot0: float,
                     t_final: float = 6.0, dt: float = 2e-4,
                     stop: float = 2e-3) -> tuple[np.ndarray, np.ndarray, bool]:
    r"""The relay law after (5.13) for :math:`\ddot\xi - \mu_2\xi = u`, :math:`u_-\le u\le u_+`.

    Switching line :math:`\dot\xi_s(\xi) = \sigma_-` for :math:`\xi<0`, :math:`-\sigma_+`
    for :math:`\xi\ge0`, :math:`\sigma_\pm = \{\mu_2[(\xi-\bar u_\pm)^2 - \bar
    u_\pm^2]\}^{1/2}`, :math:`\bar u_\pm = -u_\pm/\mu_2`; :math:`u = u_+` below it (and on
    its lower branch), :math:`u_-` above — with the *current* :math:`\xi` (the paper prints
    :math:`\xi_0`).  Semi-implicit Euler with step ``dt``; stops when
    :math:`|\xi| <` ``stop`` and :math:`|\dot\xi| < 10\,`\ ``stop``.
    Returns ``(xi, xi_dot, reached)``.

    Examples
    --------
    >>> xi, xi_dot, reached = relay_trajectory(11.5, -2.0, 3.0, 0.1, -0.3)
    >>> reached
    True
    """
    mu2, um, up = (_num(n, v) for n, v in (("mu2", mu2), ("u_minus", u_minus),
                                             ("u_plus", u_plus)))
    if not (mu2 > 0 and um < 0 < up):
        raise ValueError("mu2 > 0 and u_minus < 0 < u_plus required")
    ubm, ubp = -um / mu2, -up / mu2
    xi, xid = _num("xi0", xi0), _num("xi_dot0", xi_dot0)
    n = int(_num("t_final", t_final) / dt)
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
    return np.array(xs), np.array(xds), reached


# ----------------------------------------------------------------------------------------------
# §6 camera errors
# ----------------------------------------------------------------------------------------------

def camera_ratio(alpha: Any, delta2: float) -> Any:
    r"""Exact ratio (6.3) :math:`(y_2''-y_1'')/(z_2''-z_1'') = (-\sin\alpha + \delta_2\cos\alpha)
    /(\cos\alpha + \delta_2\sin\alpha) = -\tan(\alpha - \arctan\delta_2)`.

    Examples
    --------
    >>> round(float(camera_ratio(0.3, 0.01)), 6), round(-math.tan(0.3 - math.atan(0.01)), 6)
    (-0.298413, -0.298413)
    """
    al = np.asarray(alpha, dtype=float)
    return (-np.sin(al) + delta2 * np.cos(al)) / (np.cos(al) + delta2 * np.sin(al))


def flywheel_offset_speed(params: RobotParams, gains: Any, delta_u: float) -> float:
    r"""Steady flywheel speed caused by a constant measurement offset :math:`\delta u` (V).

    With :math:`u = V(x) + \delta u`, the equilibrium :math:`\alpha=\beta=0` has
    :math:`c_1(k_5\dot\varphi + \delta u) - c_2\dot\varphi = 0`, i.e.
    :math:`\dot\varphi = c_1\delta u/(c_2 - c_1k_5)` — not :math:`c_1\delta u/c_2` as (6.5)
    prints (it forgets that :math:`V` contains :math:`k_5\dot\varphi`).

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(flywheel_offset_speed(p, k, 0.01), 2), round(p.c1 * 0.01 / p.c2, 4)   # vs (6.5)
    (15.22, -0.0105)
    """
    p = _check_params(params)
    k = np.asarray(gains, dtype=float).ravel()
    return p.c1 * float(delta_u) / (p.c2 - p.c1 * float(k[4]))
