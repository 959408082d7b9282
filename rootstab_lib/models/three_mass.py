r"""The three-mass system with a 3/3 controller (Koryukin & Voevoda 2014).

Three masses :math:`m_1, m_2, m_3` (numbered from the fixed base) on springs
:math:`k_1, k_2, k_3` (``k1`` ties mass 1 to the base), no friction; the force acts on mass 1
and the output is the displacement of mass 3 (eqs. (1)–(2) of Koryukin & Voevoda 2014).  With
:math:`n_i = 1/m_i`, :math:`p_0 = n_2k_2,\ p_1 = n_1k_1,\ p_2 = n_3k_3,\ p_3 = n_2k_3,\
p_4 = n_1k_2` the plant is

.. math::

    G(s) = \frac{N_{ob}}{D_{ob}(s)} = \frac{p_2p_0n_1}{s^6 + a s^4 + b s^2 + p_0p_1p_2},\qquad
    a = \textstyle\sum p_i,\ b = p_0p_1 + p_0p_2 + p_2p_4 + p_3p_1 + p_3p_4 + p_2p_1 .

A 3/3 controller :math:`C = N_c/D_c` (eq. (4), :math:`D_c` monic) in the loop gives the
closed-loop polynomial :math:`f = D_{ob}D_c + N_{ob}N_c` (the characteristic polynomial of
:math:`1 + GC = 0`, i.e. of **negative** feedback :math:`u = -C\,y`).  Its coefficients
:math:`K_8,\dots,K_0` are affine in the 7 controller parameters and satisfy two linear links;
after :math:`S = s/\sqrt a` the links become (6),
:math:`T - C_7 + C_5 = 0,\ TC_8 - C_6 + C_4 = 0` with :math:`T = 1 - t,\ t = b/a^2`, so the
optimum depends on the plant only through :math:`t \in (0, 1/3)` and the scale :math:`\sqrt a`.

The best controllers put a quadruple complex pair :math:`x \pm iy` on the rightmost vertical
(Theorem 1, quoted by the paper from Koryukin 2013), :math:`F(S) = (S-z)(S^2-2xS+q)^4`,
:math:`q = x^2+y^2`.  :func:`quadruple_pair_derivation` derives (7)–(16) with sympy;
:func:`optimal_normalised` finds the rightmost feasible point of the oval :math:`O(X, q) = 0`
(:math:`X = x^2`), and :func:`max_stability_degree` goes back to the controller by (5).

Examples
--------
>>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
>>> round(r.t, 6), r.case
(0.24, 2)
>>> round(r.abscissa, 4)
-0.3402
>>> [round(float(v), 3) for v in r.controller_num]
[8.067, -0.1, 12.578, 0.667]
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.validation import real_scalar

__all__ = [
    "ThreeMassPlant",
    "MaxStabilityResult",
    "NormalisedOptimum",
    "Candidate",
    "symbolic_plant",
    "quadruple_pair_derivation",
    "oval_functions",
    "candidates",
    "optimal_normalised",
    "threshold_t0",
    "max_stability_degree",
    "recover_controller",
    "links_residual",
    "t_range_identity",
    "controller_scales",
    "direct_minimisation",
    "worked_example",
    "refine_optimum",
    "abscissa_curve",
]


def _check_triple(value: Any, name: str) -> tuple[float, float, float]:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence | np.ndarray):
        raise TypeError(f"{name}: must be a sequence of 3 positive numbers, got "
                        f"{type(value).__name__}")
    vals = list(value)
    if len(vals) != 3:
        raise ValueError(f"{name}: must have exactly 3 entries (mass 1 nearest the base), "
                         f"got {len(vals)}")
    out = []
    for v in vals:
        if isinstance(v, bool) or not isinstance(v, int | float | np.integer | np.floating):
            raise TypeError(f"{name}: entries must be real numbers, got {type(v).__name__}")
        fv = float(v)
        if not math.isfinite(fv):
            raise ValueError(f"{name}: entries must be finite, got {v!r}")
        if fv <= 0:
            raise ValueError(f"{name}: entries must be positive (physical), got {v!r}")
        out.append(fv)
    return out[0], out[1], out[2]


@dataclass(frozen=True)
class ThreeMassPlant:
    """A three-mass plant, force on mass 1, output mass 3 (eqs. (1)–(3) of the paper).

    Parameters
    ----------
    masses, stiffnesses : sequence of 3 positive floats
        :math:`m_1, m_2, m_3` and :math:`k_1, k_2, k_3`, mass 1 nearest the base.

    Examples
    --------
    >>> pl = ThreeMassPlant([1, 1, 1], [1, 1, 1])
    >>> pl.p, pl.a, pl.b, pl.t
    ((1.0, 1.0, 1.0, 1.0, 1.0), 5.0, 6.0, 0.24)
    >>> pl.denominator.tolist(), pl.gain
    ([1.0, 0.0, 5.0, 0.0, 6.0, 0.0, 1.0], 1.0)
    """

    masses: tuple[float, float, float]
    stiffnesses: tuple[float, float, float]

    def __init__(self, masses: Sequence[float], stiffnesses: Sequence[float]) -> None:
        object.__setattr__(self, "masses", _check_triple(masses, "masses"))
        object.__setattr__(self, "stiffnesses", _check_triple(stiffnesses, "stiffnesses"))

    @property
    def n(self) -> tuple[float, float, float]:
        """Inverse masses :math:`n_i = 1/m_i`."""
        m1, m2, m3 = self.masses
        return 1 / m1, 1 / m2, 1 / m3

    @property
    def p(self) -> tuple[float, float, float, float, float]:
        """:math:`(p_0, \\dots, p_4) = (n_2k_2, n_1k_1, n_3k_3, n_2k_3, n_1k_2)`."""
        n1, n2, n3 = self.n
        k1, k2, k3 = self.stiffnesses
        return n2 * k2, n1 * k1, n3 * k3, n2 * k3, n1 * k2

    @property
    def a(self) -> float:
        return float(sum(self.p))

    @property
    def b(self) -> float:
        p0, p1, p2, p3, p4 = self.p
        return p0 * p1 + p0 * p2 + p2 * p4 + p3 * p1 + p3 * p4 + p2 * p1

    @property
    def t(self) -> float:
        """The one shape parameter :math:`t = b/a^2 \\in (0, 1/3)`."""
        return self.b / self.a**2

    @property
    def gain(self) -> float:
        """:math:`N_{ob} = p_2p_0n_1`."""
        p0, _, p2, _, _ = self.p
        return p2 * p0 * self.n[0]

    @property
    def denominator(self) -> np.ndarray:
        """:math:`D_{ob} = s^6 + as^4 + bs^2 + p_0p_1p_2` (highest power first)."""
        p0, p1, p2, _, _ = self.p
        return np.array([1.0, 0.0, self.a, 0.0, self.b, 0.0, p0 * p1 * p2])

    @property
    def numerator(self) -> np.ndarray:
        return np.array([self.gain])

    @classmethod
    def from_p(cls, p: Sequence[float], n1: float) -> ThreeMassPlant:
        """The plant with given :math:`p_0, \\dots, p_4` and :math:`n_1`, by eq. (3)."""
        p0, p1, p2, p3, p4 = (float(v) for v in p)
        if not all(math.isfinite(v) and v > 0 for v in (p0, p1, p2, p3, p4, n1)):
            raise ValueError("p, n1: must be finite positive numbers")
        k1, k2, k3 = p1 / n1, p4 / n1, p3 * p4 / (p0 * n1)
        n2, n3 = p0 * n1 / p4, p2 * p0 * n1 / (p3 * p4)
        return cls([1 / n1, 1 / n2, 1 / n3], [k1, k2, k3])

    def closed_loop(self, controller_num: Sequence[float],
                    controller_den: Sequence[float]) -> np.ndarray:
        """:math:`f = D_{ob}D_c + N_{ob}N_c` for :math:`N_c = [b_3, b_2, b_1, b_0]`,
        :math:`D_c = [1, c_2, c_1, c_0]` (the polynomial printed before (5)).
        """
        num = np.asarray(controller_num, dtype=float)
        den = np.asarray(controller_den, dtype=float)
        if num.shape != (4,) or den.shape != (4,):
            raise ValueError("controller_num, controller_den: need 4 coefficients each "
                             "(b3, b2, b1, b0) and (1, c2, c1, c0)")
        if not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
            raise ValueError("controller_num, controller_den: coefficients must be finite")
        if den[0] != 1.0:
            raise ValueError("controller_den: must be monic (c3 = 1)")
        return np.polyadd(np.polymul(self.denominator, den), self.gain * num)

    def family(self) -> Any:
        """The closed-loop polynomials as an affine family of the controller parameters
        :math:`\\theta = (b_3, b_2, b_1, b_0, c_2, c_1, c_0)`
        (:class:`rootstab_lib.abscissa.AffinePolynomialFamily`)."""
        from rootstab_lib.abscissa import AffinePolynomialFamily

        offset = self.closed_loop([0, 0, 0, 0], [1, 0, 0, 0])
        cols = []
        for k in range(4):
            e = np.zeros(4)
            e[k] = 1.0
            cols.append(self.closed_loop(e, [1, 0, 0, 0]) - offset)
        for k in range(1, 4):
            e = np.zeros(4)
            e[0] = 1.0
            e[k] = 1.0
            cols.append(self.closed_loop([0, 0, 0, 0], e) - offset)
        return AffinePolynomialFamily(offset, np.column_stack(cols),
                                      names=("b3", "b2", "b1", "b0", "c2", "c1", "c0"))


def recover_controller(plant: ThreeMassPlant, f: Sequence[float]
                       ) -> tuple[np.ndarray, np.ndarray]:
    """The controller whose closed loop with ``plant`` is ``f``: formulas (5) of the paper.

    ``f = [1, K8, ..., K0]``.  Returns ``(num, den)`` = ``([b3, b2, b1, b0], [1, c2, c1, c0])``.
    Correct because the 9 coefficient equations are linear and triangular in
    :math:`c_2, c_1, c_0, b_3, \\dots, b_0`; the two remaining equations are the links
    (:func:`links_residual`), which ``f`` must satisfy for the controller to reproduce it.
    """
    f = np.asarray(f, dtype=float)
    if f.shape != (10,) or not np.all(np.isfinite(f)):
        raise ValueError("f: need 10 finite coefficients [1, K8, ..., K0]")
    if f[0] != 1.0:
        raise ValueError("f: must be monic")
    K = f[::-1]  # K[m] is the coefficient of s^m
    a, b = plant.a, plant.b
    p0, p1, p2, _, _ = plant.p
    P, N = p0 * p1 * p2, plant.gain
    c2 = K[8]
    c1 = -a + K[7]
    c0 = -a * K[8] + K[6]
    b3 = (-P + a * b - b * K[7] + K[3]) / N
    b2 = (-K[8] * P + a * b * K[8] - b * K[6] + K[2]) / N
    b1 = (a * P - K[7] * P + K[1]) / N
    b0 = (a * K[8] * P - K[6] * P + K[0]) / N
    return np.array([b3, b2, b1, b0]), np.array([1.0, c2, c1, c0])


def links_residual(plant: ThreeMassPlant, f: Sequence[float]) -> tuple[float, float]:
    """The two links of the paper, :math:`a^2-b-aK_7+K_5` and :math:`(a^2-b)K_8-aK_6+K_4`."""
    K = np.asarray(f, dtype=float)[::-1]
    a, b = plant.a, plant.b
    return (a * a - b - a * K[7] + K[5], (a * a - b) * K[8] - a * K[6] + K[4])


# ---------------------------------------------------------------------------- symbolic part


@functools.lru_cache(maxsize=1)
def symbolic_plant() -> dict[str, Any]:
    """Sympy derivation of the plant, the closed loop, formulas (5), the links and (6).

    Returns a dict of sympy objects: ``"G13"`` (:math:`x_3/u_1`), ``"G31"`` (:math:`x_1/u_3`,
    Remark 1), ``"G12"`` (:math:`x_2/u_1`), ``"D"`` (the determinant of (2)), ``"a"``, ``"b"``,
    ``"f"`` (closed loop), ``"K"`` (its coefficients, ``K[m]`` of :math:`s^m`),
    ``"controller"`` (the solution of the 7 linear equations: formulas (5)), ``"links"`` (the
    two remaining equations), ``"links_C"`` (the links after :math:`K_m = C_ma^{(9-m)/2}`,
    divided by :math:`a^2` and :math:`a^{5/2}`), and the symbols.

    The transfer functions are computed by Cramer's rule on the matrix of (2), with the
    masses and stiffnesses as positive symbols; nothing of the paper's result is assumed.
    """
    s = sp.Symbol("s")
    m1, m2, m3, k1, k2, k3 = sp.symbols("m1 m2 m3 k1 k2 k3", positive=True)
    n1, n2, n3 = 1 / m1, 1 / m2, 1 / m3
    M = sp.Matrix([
        [s**2 + n1 * k1 + n1 * k2, -n1 * k2, 0],
        [-n2 * k2, s**2 + n2 * k2 + n2 * k3, -n2 * k3],
        [0, -n3 * k3, s**2 + n3 * k3],
    ])
    Minv_adj = M.adjugate()
    D = sp.expand(M.det())
    G13 = sp.simplify(Minv_adj[2, 0] * n1 / D)
    G31 = sp.simplify(Minv_adj[0, 2] * n3 / D)
    G12 = sp.simplify(Minv_adj[1, 0] * n1 / D)
    P = sp.symbols("p0:5", positive=True)
    p_of_mk = {P[0]: n2 * k2, P[1]: n1 * k1, P[2]: n3 * k3, P[3]: n2 * k3, P[4]: n1 * k2}
    a_p = sum(P)
    b_p = P[0] * P[1] + P[0] * P[2] + P[2] * P[4] + P[3] * P[1] + P[3] * P[4] + P[2] * P[1]
    a_s, b_s, N1 = sp.symbols("a b n1", positive=True)
    bs = sp.symbols("b0:4")
    cs = sp.symbols("c0:3")
    Dob = s**6 + a_s * s**4 + b_s * s**2 + P[0] * P[1] * P[2]
    Nob = P[2] * P[0] * N1
    Nc = bs[0] + bs[1] * s + bs[2] * s**2 + bs[3] * s**3
    Dc = cs[0] + cs[1] * s + cs[2] * s**2 + s**3
    f = sp.expand(Dob * Dc + Nob * Nc)
    fpoly = sp.Poly(f, s)
    Ks = sp.symbols("K0:9")
    eqs = [sp.Eq(fpoly.coeff_monomial(s**m), Ks[m]) for m in range(9)]
    unknowns = [*cs, *bs]
    # the 7 equations that contain a b_j or c2 / the ones solvable for the unknowns:
    sol = sp.solve([eqs[m] for m in (8, 7, 6, 3, 2, 1, 0)], unknowns, dict=True)[0]
    links = [sp.expand(eqs[m].lhs.subs(sol) - Ks[m]) for m in (5, 4)]
    Cs = sp.symbols("C0:9")
    to_C = {Ks[m]: Cs[m] * sp.sqrt(a_s) ** (9 - m) for m in range(9)}
    links_C = [sp.simplify(-links[0].subs(to_C) / a_s**2),
               sp.simplify(-links[1].subs(to_C) / a_s ** sp.Rational(5, 2))]
    return {
        "s": s, "masses": (m1, m2, m3), "stiffnesses": (k1, k2, k3), "p": P, "a_sym": a_s,
        "b_sym": b_s, "n1": N1, "b_coeffs": bs, "c_coeffs": cs, "K_sym": Ks, "C_sym": Cs,
        "M": M, "D": D, "G13": G13, "G31": G31, "G12": G12, "p_of_mk": p_of_mk,
        "a": a_p, "b": b_p, "f": f, "K": [fpoly.coeff_monomial(s**m) for m in range(10)],
        "controller": sol, "links": links, "links_C": links_C,
    }


def t_range_identity() -> sp.Expr:
    r"""The identity behind :math:`0 < t < 1/3`: with :math:`\lambda = s^2`,
    :math:`D_{ob} = (\lambda+\omega_1^2)(\lambda+\omega_2^2)(\lambda+\omega_3^2)`, so
    :math:`a^2 - 3b = \tfrac12\sum_{i<j}(\omega_i^2-\omega_j^2)^2`.

    Returns :math:`a^2 - 3b - \tfrac12\sum(\omega_i^2-\omega_j^2)^2` in terms of the
    :math:`\omega_i^2` — identically zero (tested).  The :math:`\omega_i` are the natural
    frequencies: the eigenvalues of :math:`N^{1/2}KN^{1/2}` (symmetric positive definite,
    tridiagonal with nonzero off-diagonal entries, hence with *distinct* eigenvalues), so
    :math:`a^2 > 3b`, i.e. :math:`t < 1/3`; and :math:`a, b > 0` give :math:`t > 0`.
    """
    w = sp.symbols("w1:4", positive=True)
    lam = sp.Symbol("lam")
    poly = sp.Poly(sp.expand((lam + w[0]) * (lam + w[1]) * (lam + w[2])), lam)
    a = poly.coeff_monomial(lam**2)
    b = poly.coeff_monomial(lam)
    half = sp.Rational(1, 2) * sum((w[i] - w[j]) ** 2 for i in range(3) for j in range(i + 1, 3))
    return sp.expand(a**2 - 3 * b - half)


@functools.lru_cache(maxsize=1)
def quadruple_pair_derivation() -> dict[str, Any]:
    r"""Sympy derivation of (7)–(16), r1, e2 and the two eliminants.

    From :math:`F(S) = (S-z)(S^2-2xS+q)^4` and the links (6): ``"eq7"``, ``"eq8"`` (the links
    as polynomials in x, q, z, t), ``"eq9"`` (z from (7)), ``"eq10"`` (the determinant of the
    system (7)–(8), linear in (z, 1)), ``"O"`` (= (11), x = −√X), ``"h1"``, ``"g1"``
    (the factors of (12)), ``"g2"`` ((14): :math:`z - x \le 0`), ``"Oq"`` (= (16),
    :math:`\tfrac18\partial O/\partial q`), ``"r1"`` (remainder of O by Oq in q), ``"e"``
    (remainder of Oq by r1), ``"e2"`` (e without the factor 48X/(240X²+24X−3t+1)²),
    ``"RA"`` (the degree-10 factor of :math:`\operatorname{res}_q(O, O_q)`: X of the
    vertical tangents of the oval), ``"RB"`` (the quartic factor of
    :math:`\operatorname{res}_q(O, g_2)`: X of the points where all 9 roots are on one
    vertical), ``"RB_spurious"`` (the other factor, on which :math:`h_1 = 0`, z infinite).
    """
    S, x, q, z, t, X = sp.symbols("S x q z t X", real=True)
    F = sp.Poly(sp.expand((S - z) * (S**2 - 2 * x * S + q) ** 4), S)
    C = [F.coeff_monomial(S**k) for k in range(10)]
    T = 1 - t
    eq7 = sp.expand(T - C[7] + C[5])
    eq8 = sp.expand(T * C[8] - C[6] + C[4])
    A7, B7 = eq7.coeff(z, 1), eq7.coeff(z, 0)
    A8, B8 = eq8.coeff(z, 1), eq8.coeff(z, 0)
    eq9 = -B7 / A7
    eq10 = sp.expand(A7 * B8 - B7 * A8)
    O = sp.expand(eq10.subs(x, -sp.sqrt(X)))
    h1 = 4 * X - 1 + 3 * q
    g1 = 48 * X**2 + 4 * X * q - 3 * q**2 + 4 * X + q
    # z - x <= 0 with z = -B7/A7 and A7 = 8x*h1 < 0 (x < 0, h1 > 0)  <=>  B7 + x*A7 <= 0
    g2_x = sp.expand(B7 + x * A7)
    g2 = sp.expand(g2_x.subs(x**2, X).subs(x, -sp.sqrt(X)))
    Oq = sp.expand(sp.diff(O, q) / 8)
    r1 = sp.rem(sp.Poly(O, q), sp.Poly(Oq, q)).as_expr()
    e = sp.rem(sp.Poly(Oq, q), sp.Poly(r1, q)).as_expr()
    e_factor = 48 * X / (240 * X**2 + 24 * X - 3 * t + 1) ** 2
    e2 = sp.expand(sp.cancel(e / e_factor))
    RA_full = sp.factor_list(sp.resultant(O, Oq, q))
    RA = [fa for fa, _ in RA_full[1] if sp.degree(fa, X) == 10][0]
    RB_full = sp.factor_list(sp.resultant(O, g2, q))
    RB = [fa for fa, _ in RB_full[1] if sp.degree(fa, X) == 4][0]
    RBs = [fa for fa, _ in RB_full[1] if sp.degree(fa, X) == 2][0]
    return {
        "symbols": (S, x, q, z, t, X), "F": F.as_expr(), "C": C, "eq7": eq7, "eq8": eq8,
        "eq9": eq9, "eq10": eq10, "O": O, "h1": h1, "g1": g1, "g2_x": g2_x, "g2": g2,
        "Oq": Oq, "r1": r1, "e": e, "e_factor": e_factor, "e2": e2, "RA": RA, "RB": RB,
        "RB_spurious": RBs, "RA_factors": RA_full, "RB_factors": RB_full,
    }


def _poly2(expr: sp.Expr, X: sp.Symbol, t: sp.Symbol) -> np.ndarray:
    """Coefficients c[i, j] of X^i t^j (float)."""
    P = sp.Poly(expr, X, t)
    dx, dt = P.degree(X), P.degree(t)
    out = np.zeros((dx + 1, dt + 1))
    for (i, j), c in P.terms():
        out[i, j] = float(c)
    return out


@functools.lru_cache(maxsize=1)
def oval_functions() -> dict[str, Any]:
    """Vectorised numpy versions of O, Oq, g2, h1, z(9) and their derivatives (cached).

    Keys: ``"O", "Oq", "g2", "h1", "g1", "z"`` — callables ``f(X, q, t)`` (broadcasting);
    ``"jac_A"`` / ``"jac_B"`` — the Jacobians of (O, Oq) and (O, g2) with respect to (X, q);
    ``"RA", "RB"`` — coefficient arrays ``c[i, j]`` of :math:`X^i t^j` of the eliminants.
    """
    d = quadruple_pair_derivation()
    _, x, q, z, t, X = d["symbols"]
    z_X = d["eq9"].subs(x, -sp.sqrt(X))
    fns: dict[str, Any] = {}
    for name, ex in (("O", d["O"]), ("Oq", d["Oq"]), ("g2", d["g2"]), ("h1", d["h1"]),
                     ("g1", d["g1"]), ("z", z_X)):
        fns[name] = sp.lambdify((X, q, t), ex, "numpy")
    for name, (e1, e2) in (("jac_A", (d["O"], d["Oq"])), ("jac_B", (d["O"], d["g2"]))):
        J = sp.Matrix([[sp.diff(e1, X), sp.diff(e1, q)], [sp.diff(e2, X), sp.diff(e2, q)]])
        fns[name] = sp.lambdify((X, q, t), J, "numpy")
    fns["RA"] = _poly2(d["RA"], X, t)
    fns["RB"] = _poly2(d["RB"], X, t)
    fns["q_polys"] = {
        "A": _poly_q(d["Oq"], X, q, t),
        "B": _poly_q(d["g2"], X, q, t),
    }
    return fns


def _poly_q(expr: sp.Expr, X: sp.Symbol, q: sp.Symbol, t: sp.Symbol) -> list[np.ndarray]:
    """[c_k[i, j]] with expr = sum_k q^k sum_{ij} c_k[i,j] X^i t^j (k descending)."""
    P = sp.Poly(expr, q)
    return [_poly2(c, X, t) if c.free_symbols else np.array([[float(c)]])
            for c in P.all_coeffs()]


def _eval2(c: np.ndarray, Xv: float, tv: float) -> float:
    return float(np.polynomial.polynomial.polyval2d(Xv, tv, c))


@dataclass(frozen=True)
class Candidate:
    """A point of the oval O(X, q) = 0 that may be the optimum.

    ``kind`` is ``"A"`` (vertical tangent, O = Oq = 0: the paper's (16), case 2) or ``"B"``
    (O = g2 = 0: all 9 roots on one vertical, (15), case 1).  ``feasible`` says whether it
    is an admissible quadruple pair: q > X > 0 (a complex pair with x < 0), h1 > 0 and
    z ≤ x (the ninth root not to the right).
    """

    kind: str
    X: float
    q: float
    z: float
    g2: float
    h1: float
    feasible: bool


def _check_t(t: Any) -> float:
    if isinstance(t, bool) or not isinstance(t, int | float | np.integer | np.floating):
        raise TypeError(f"t: must be a real number, got {type(t).__name__}")
    tv = float(t)
    if not math.isfinite(tv):
        raise ValueError(f"t: must be finite, got {t!r}")
    if not 0 <= tv < 1 / 3:
        raise ValueError(f"t: a three-mass system has 0 < t < 1/3, got {t!r}")
    return tv


def _newton(kind: str, Xv: float, qv: float, tv: float, fns: dict[str, Any]
            ) -> tuple[float, float]:
    g = fns["Oq"] if kind == "A" else fns["g2"]
    jac = fns["jac_A"] if kind == "A" else fns["jac_B"]
    for _ in range(8):
        r = np.array([fns["O"](Xv, qv, tv), g(Xv, qv, tv)], dtype=float)
        J = np.array(jac(Xv, qv, tv), dtype=float)
        try:
            step = np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            break
        Xv, qv = Xv - step[0], qv - step[1]
        if abs(step[0]) + abs(step[1]) < 1e-15 * (1 + abs(Xv) + abs(qv)):
            break
    return float(Xv), float(qv)


def candidates(t: float) -> list[Candidate]:
    """All candidate optima of the normalised problem for this t (both kinds).

    X runs over the real positive roots of the eliminants RA (kind A) and RB (kind B); for
    each, q is the common real root in q of O and Oq (resp. g2), found among the roots of
    the lower-degree polynomial as the one where |O| is smallest, then both are polished by
    Newton's method on the 2×2 system.  Correct because every point with O = Oq = 0
    (resp. O = g2 = 0) has X a root of the resultant in q.

    Examples
    --------
    >>> [(c.kind, round(c.X, 5)) for c in candidates(0.24) if c.feasible]
    [('A', 0.02315), ('B', 0.02285)]
    """
    tv = _check_t(t)
    if 1 / 3 - tv < 1e-3:
        return _candidates_mp(tv)
    fns = oval_functions()
    out: list[Candidate] = []
    for kind, RX in (("A", fns["RA"]), ("B", fns["RB"])):
        cX = np.polynomial.polynomial.polyval(tv, RX.T)  # coefficient of X^i
        roots = np.roots(cX[::-1]) if np.any(cX[1:] != 0) else np.array([])
        # Close real roots (near t = 1/3 the two vertical tangents merge) may come out as a
        # complex pair with a small imaginary part: start Newton from re ± |im| as well.
        starts: list[float] = []
        for r in roots:
            if r.real <= 0 or abs(r.imag) > 0.5 * abs(r.real):
                continue
            starts += [r.real] if abs(r.imag) < 1e-12 * abs(r.real) else [
                r.real - abs(r.imag), r.real, r.real + abs(r.imag)]
        found: list[tuple[float, float]] = []
        for X0 in starts:
            qc = [_eval2(c, X0, tv) for c in fns["q_polys"][kind]]
            qs = [w.real for w in np.roots(qc) if abs(w.imag) < 1e-3 * max(1.0, abs(w))]
            if not qs:
                continue
            q0 = min(qs, key=lambda w: abs(fns["O"](X0, w, tv)))
            Xv, qv = _newton(kind, X0, q0, tv, fns)
            g = fns["Oq"] if kind == "A" else fns["g2"]
            res = abs(float(fns["O"](Xv, qv, tv))) + abs(float(g(Xv, qv, tv)))
            if not (Xv > 0 and res < 1e-11):
                continue
            if any(abs(Xv - X1) <= 1e-12 * max(Xv, 1e-300) + 1e-15 and abs(qv - q1) < 1e-9
                   for X1, q1 in found):
                continue
            found.append((Xv, qv))
            h1 = float(fns["h1"](Xv, qv, tv))
            g2 = float(fns["g2"](Xv, qv, tv))
            zv = float(fns["z"](Xv, qv, tv)) if abs(h1) > 1e-300 else -math.inf
            tol = 1e-13
            feasible = qv > Xv and h1 > 0 and (g2 <= tol if kind == "A" else True)
            out.append(Candidate(kind, Xv, qv, zv, g2, h1, bool(feasible)))
    return out


@functools.lru_cache(maxsize=1)
def _mp_functions() -> dict[str, Any]:
    d = quadruple_pair_derivation()
    _, x, q, z, t, X = d["symbols"]
    out: dict[str, Any] = {}
    for name in ("O", "Oq", "g2", "h1"):
        out[name] = sp.lambdify((X, q, t), d[name], "mpmath")
    out["z"] = sp.lambdify((X, q, t), d["eq9"].subs(x, -sp.sqrt(X)), "mpmath")
    return out


def _candidates_mp(tv: float) -> list[Candidate]:
    """:func:`candidates` in 60-digit arithmetic, for t close to 1/3.

    There the optimum has X = O(1/3 − t) and the two vertical tangents of the shrinking
    oval nearly coincide, so evaluating the eliminants' coefficients at t in double
    precision loses all digits to cancellation.  Here t is taken as the exact rational
    value of the double, the eliminants are specialised exactly (sympy), their roots found
    by ``mpmath.polyroots`` and each point polished by ``mpmath.findroot``.
    """
    import mpmath as mp

    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d["symbols"]
    tr = sp.Rational(tv)
    f = _mp_functions()
    out: list[Candidate] = []
    with mp.workdps(60):
        tm_ = mp.mpf(tr.p) / tr.q
        for kind, R, G in (("A", d["RA"], "Oq"), ("B", d["RB"], "g2")):
            coeffs = [mp.mpf(c.p) / c.q for c in sp.Poly(R.subs(t, tr), X).all_coeffs()]
            try:
                roots = mp.polyroots(coeffs, maxsteps=400, extraprec=400)
            except mp.libmp.NoConvergence:  # pragma: no cover - not seen in practice
                continue
            found: list[Any] = []
            for r in roots:
                if mp.re(r) <= 0 or abs(mp.im(r)) > mp.mpf(10) ** -30 * abs(r):
                    continue
                Xr = mp.re(r)
                qpoly = sp.Poly(d[G].subs({t: tr}), q)
                qc = [sp.lambdify(X, c, "mpmath")(Xr) if c.free_symbols else mp.mpf(
                    sp.Rational(c).p) / sp.Rational(c).q for c in qpoly.all_coeffs()]
                qs = [mp.re(w) for w in mp.polyroots(qc, maxsteps=200, extraprec=200)
                      if abs(mp.im(w)) < mp.mpf(10) ** -20]
                if not qs:
                    continue
                q0 = min(qs, key=lambda w: abs(f["O"](Xr, w, tm_)))
                try:
                    gG = f[G]
                    Xs, qs_ = mp.findroot(
                        lambda a, b, gG=gG: (f["O"](a, b, tm_), gG(a, b, tm_)), (Xr, q0))
                except (ValueError, ZeroDivisionError):
                    Xs, qs_ = Xr, q0
                if any(abs(Xs - X1) < mp.mpf(10) ** -40 for X1 in found):
                    continue
                found.append(Xs)
                h1 = f["h1"](Xs, qs_, tm_)
                g2 = f["g2"](Xs, qs_, tm_)
                zv = f["z"](Xs, qs_, tm_) if h1 != 0 else -mp.inf
                feasible = qs_ > Xs and h1 > 0 and (g2 <= 0 if kind == "A" else True)
                out.append(Candidate(kind, float(Xs), float(qs_), float(zv), float(g2),
                                     float(h1), bool(feasible)))
    return out


@dataclass(frozen=True)
class NormalisedOptimum:
    """The optimal quadruple-pair polynomial :math:`F(S) = (S-z)(S^2-2xS+q)^4` for one t."""

    t: float
    case: int
    X: float
    q: float
    x: float
    y: float
    z: float
    F: np.ndarray = field(repr=False)
    candidates: tuple[Candidate, ...] = field(repr=False, default=())


def _F_coeffs(x: float, q: float, z: float) -> np.ndarray:
    quad = np.array([1.0, -2 * x, q])
    F = np.array([1.0, -z])
    for _ in range(4):
        F = np.polymul(F, quad)
    return F


def optimal_normalised(t: float) -> NormalisedOptimum:
    """The most stable polynomial with the links (6) and a quadruple pair (Theorem 2).

    The admissible set is the part of the oval O(X, q) = 0 with q > X, h1 > 0, g2 ≤ 0; the
    degree of stability is :math:`-x = \\sqrt X`, so we want its largest X.  A maximum of X
    on this piece of curve is either a vertical tangent (O = Oq = 0, kind A) satisfying
    g2 ≤ 0, or an end point on g2 = 0 (kind B, where z = x).  Both sets are computed by
    :func:`candidates` and the admissible point with the largest X is taken — without
    assuming which case of Theorem 2 applies (so the theorem is checked, not used).
    ``case`` is 1 for kind B, 2 for kind A.

    Examples
    --------
    >>> o = optimal_normalised(0.24)
    >>> o.case, round(o.X, 5), round(o.q, 4), round(o.z, 4)
    (2, 0.02315, 0.3591, -0.2453)
    >>> optimal_normalised(0.1).case
    1
    """
    tv = _check_t(t)
    cands = candidates(tv)
    feas = [c for c in cands if c.feasible]
    if not feas:
        raise ArithmeticError(f"t: no admissible quadruple-pair point found for t={tv!r}")
    best = max(feas, key=lambda c: c.X)
    x = -math.sqrt(best.X)
    y = math.sqrt(best.q - best.X)
    z = x if best.kind == "B" else best.z
    return NormalisedOptimum(tv, 1 if best.kind == "B" else 2, best.X, best.q, x, y, z,
                             _F_coeffs(x, best.q, z), tuple(cands))


def refine_optimum(t: Any, dps: int = 50) -> dict[str, Any]:
    """The optimum of :func:`optimal_normalised` to ``dps`` digits (mpmath).

    ``t`` may be a float or an exact rational (``sympy.Rational``/``Fraction``).  Newton's
    method (``mpmath.findroot``) on O = Oq = 0 (case 2) or O = g2 = 0 (case 1) from the
    double-precision point; returns mpf values ``X, q, x, y, z`` and the coefficient list
    ``F`` of :math:`(S-z)(S^2-2xS+q)^4` (highest first), and ``case``.

    Examples
    --------
    >>> r = refine_optimum(sp.Rational(6, 25), dps=30)
    >>> r["case"], str(r["x"])[:14]
    (2, '-0.15215812773')
    """
    import mpmath as mp

    if not isinstance(dps, int) or dps < 15:
        raise ValueError("dps: must be an integer >= 15")
    if isinstance(t, (float, np.floating)):
        real_scalar(t, "t")
    tr = sp.Rational(t)
    if not tr.is_finite:
        raise ValueError(f"t: must be finite (got {t!r})")
    opt = optimal_normalised(float(tr))
    f = _mp_functions()
    G = f["Oq"] if opt.case == 2 else f["g2"]
    with mp.workdps(dps + 10):
        tm_ = mp.mpf(tr.p) / tr.q
        Xs, qs = mp.findroot(lambda a, b: (f["O"](a, b, tm_), G(a, b, tm_)), (opt.X, opt.q))
        x = -mp.sqrt(Xs)
        y = mp.sqrt(qs - Xs)
        z = x if opt.case == 1 else f["z"](Xs, qs, tm_)
        F = [mp.mpf(1), -z]
        quad = [mp.mpf(1), -2 * x, qs]
        for _ in range(4):
            F = [sum(F[i] * quad[k - i] for i in range(len(F)) if 0 <= k - i < 3)
                 for k in range(len(F) + 2)]
    with mp.workdps(dps):
        return {"case": opt.case, "X": +Xs, "q": +qs, "x": +x, "y": +y, "z": +z,
                "F": [+c for c in F], "t": tr}


@functools.lru_cache(maxsize=4)
def threshold_t0(dps: int = 30) -> Any:
    """The threshold t0 of Theorem 2 (≈ 0.201), as an ``mpmath.mpf`` with ``dps`` digits.

    At t0 the hyperbola g2 = 0 passes through the vertical-tangent point of the oval: the
    solution of O = Oq = g2 = 0 in (X, q, t), found by ``mpmath.findroot`` (Newton) from the
    double-precision crossing of the two candidates; its quadratic convergence gives the
    requested digits.

    Examples
    --------
    >>> print(str(threshold_t0())[:12])
    0.2012637170
    """
    import mpmath as mp

    if not isinstance(dps, int) or dps < 15:
        raise ValueError("dps: must be an integer >= 15")
    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d["symbols"]
    fs = sp.lambdify((X, q, t), [d["O"], d["Oq"], d["g2"]], "mpmath")
    # start: the kind-A point at t = 0.2 (close to the crossing)
    A = [c for c in candidates(0.2) if c.kind == "A" and c.feasible]
    start = max(A, key=lambda c: c.X) if A else Candidate("A", 0.0366, 0.367, 0, 0, 0, True)
    with mp.workdps(dps + 10):
        sol = mp.findroot(lambda a, b, c: fs(a, b, c), (start.X, start.q, 0.2))
        t0 = sol[2]
    with mp.workdps(dps):
        return +t0


@dataclass(frozen=True)
class MaxStabilityResult:
    """The maximum stability degree of a three-mass plant with a 3/3 controller.

    Attributes
    ----------
    abscissa : float
        The optimal spectral abscissa :math:`x\\sqrt a` (s units; the degree of stability is
        its negative).
    t, case : float, int
        :math:`t = b/a^2`; the case of Theorem 2 (1: all roots on one vertical, 2: the ninth
        root strictly to the left).
    poles : ndarray (9,)
        The closed-loop poles :math:`\\sqrt a\\,(x\\pm iy)` (4 times each) and :math:`\\sqrt a z`.
    controller_num, controller_den : ndarray
        :math:`(b_3, b_2, b_1, b_0)` and :math:`(1, c_2, c_1, c_0)`, highest power first.
    closed_loop : ndarray (10,)
        :math:`f(s) = F(s/\\sqrt a)\\,a^{9/2}` = ``[1, K8, ..., K0]``.
    normalised : NormalisedOptimum
        The optimum in S = s/√a (X, q, x, y, z, F).
    """

    plant: ThreeMassPlant
    t: float
    case: int
    abscissa: float
    poles: np.ndarray = field(repr=False)
    controller_num: np.ndarray = field(repr=False)
    controller_den: np.ndarray = field(repr=False)
    closed_loop: np.ndarray = field(repr=False)
    normalised: NormalisedOptimum = field(repr=False)

    @property
    def sqrt_a(self) -> float:
        return math.sqrt(self.plant.a)


def max_stability_degree(masses: Sequence[float], stiffnesses: Sequence[float]
                         ) -> MaxStabilityResult:
    """The paper's procedure, automated for any masses and stiffnesses (both cases).

    1. plant parameters p, a, b, t (items 2–3 of the paper's example);
    2. the normalised optimum (:func:`optimal_normalised`: items 4.1–4.14, or (15) in case 1);
    3. :math:`K_m = C_m a^{(9-m)/2}` (item 4.19) and the controller by (5) (item 4.20).

    Parameters
    ----------
    masses, stiffnesses : sequence of 3 positive numbers
        :math:`m_1, m_2, m_3`, :math:`k_1, k_2, k_3` (mass 1 nearest the base).

    Examples
    --------
    >>> r = max_stability_degree([1, 2, 1], [3, 1, 1])
    >>> r.case in (1, 2), r.poles.shape
    (True, (9,))
    >>> bool(np.allclose(r.plant.closed_loop(r.controller_num, r.controller_den),
    ...                  r.closed_loop, rtol=1e-12, atol=1e-12))
    True
    """
    plant = ThreeMassPlant(masses, stiffnesses)
    opt = optimal_normalised(plant.t)
    a = plant.a
    ra = math.sqrt(a)
    scale = ra ** np.arange(10)  # C_m * a^{(9-m)/2}, coefficient list highest power first
    f = opt.F * scale
    f[0] = 1.0
    num, den = recover_controller(plant, f)
    pair = ra * complex(opt.x, opt.y)
    poles = np.array([pair, pair.conjugate()] * 4 + [complex(ra * opt.z)])
    return MaxStabilityResult(plant, plant.t, opt.case, ra * opt.x, poles, num, den, f, opt)


def controller_scales(plant: ThreeMassPlant) -> np.ndarray:
    r"""Natural sizes of :math:`(b_3, b_2, b_1, b_0, c_2, c_1, c_0)` for this plant.

    Roots scale like :math:`\sqrt a`, so :math:`K_m \sim a^{(9-m)/2}`; by (5)
    :math:`c_2 \sim a^{1/2}, c_1 \sim a, c_0 \sim a^{3/2}` and
    :math:`b_j \sim a^{(9-j)/2}/N_{ob}` … scaled down by :math:`a^{3/2}` (the :math:`s^3`
    of :math:`D_c`), i.e. :math:`b_3 \sim a^{3}/N_{ob}, \dots, b_0 \sim a^{9/2}/N_{ob}`.
    Used only to put the random starts of the direct minimiser on the right scale.
    """
    a, N = plant.a, plant.gain
    return np.array([a**3 / N, a**3.5 / N, a**4 / N, a**4.5 / N, a**0.5, a, a**1.5])


def direct_minimisation(plant: ThreeMassPlant, *, n_starts: int = 8, seed: int = 0,
                        spread: float = 0.3, refine: int = 4, **kw: Any) -> Any:
    """Minimise the closed-loop spectral abscissa directly over the 7 controller parameters.

    A numerical **check** of :func:`max_stability_degree`, not the method
    (:func:`rootstab_lib.abscissa.minimize_abscissa`: many seeded random starts around the
    zero controller on the scale of :func:`controller_scales`, non-smooth BFGS, then
    ``refine`` restarts from perturbations of the best point).  The result's ``abscissa`` is
    an upper bound of the true minimum.

    Examples
    --------
    >>> pl = ThreeMassPlant([1, 1, 1], [1, 1, 1])
    >>> res = direct_minimisation(pl, n_starts=2, seed=0)
    >>> bool(res.abscissa > max_stability_degree([1, 1, 1], [1, 1, 1]).abscissa - 1e-3)
    True
    """
    from rootstab_lib.abscissa import minimize_abscissa

    if not isinstance(plant, ThreeMassPlant):
        raise TypeError(f"plant: must be a ThreeMassPlant, got {type(plant).__name__}")
    return minimize_abscissa(plant.family(), n_starts=n_starts, seed=seed,
                             scale=controller_scales(plant), spread=spread, refine=refine,
                             **kw)


def worked_example(masses: Sequence[Any] = (1, 1, 1), stiffnesses: Sequence[Any] = (1, 1, 1)
                   ) -> dict[str, Any]:
    """The paper's "Пример вычислений", items 2–4.21, step by step (case 2 of Theorem 2).

    Exact (sympy, rational t) up to the choice of the root X, then floats:

    * ``"p", "a", "b", "t"`` — item 2 (exact rationals for rational input);
    * ``"e2_t"`` — e2(q) at this t (item 4.4) as ``(coeffs of q·X^k, coeffs of X^k)``,
      highest power first; ``"q17"`` — (17): ``(factor, numerator, denominator)`` scaled as
      the paper does (denominator constant term 49·A(0)/A(0)…, see below);
    * ``"P10"`` — the degree-10 polynomial of item 4.6: :math:`A^2 r_1(-B/A)` after
      removing the square of the leading coefficient of r1 (which the paper drops silently),
      made primitive with integer coefficients; ``"P10_removed"`` — that square factor;
      ``"real_roots"`` — its real roots (item 4.7);
    * ``"X", "q", "y", "x", "z"`` — items 4.8–4.13 (double precision from 30-digit values);
    * ``"F"`` — item 4.14; ``"sqrt_a"``, ``"x_s", "y_s", "z_s"`` — items 4.15–4.17;
    * ``"f"`` — item 4.19; ``"controller_num"``, ``"controller_den"`` — items 4.20–4.21.

    The scaling of (17): the paper writes :math:`q = -0.02\\,n(X)/d(X)` with :math:`d` the
    q-coefficient A(X) of e2 scaled so that its constant term is 49, and :math:`n` the
    remaining part B(X) scaled by the same factor times 50; this is reproduced so that every
    printed coefficient can be compared.

    Examples
    --------
    >>> ex = worked_example()
    >>> ex["t"], [round(r, 4) for r in ex["real_roots"]]
    (6/25, [-2.1959, -0.1388, 0.007, 0.0232])
    """
    import mpmath as mp

    plant = ThreeMassPlant([float(m) for m in masses], [float(k) for k in stiffnesses])
    ms = [sp.nsimplify(m) for m in masses]
    ks = [sp.nsimplify(k) for k in stiffnesses]
    n = [1 / m for m in ms]
    p = (n[1] * ks[1], n[0] * ks[0], n[2] * ks[2], n[1] * ks[2], n[0] * ks[1])
    a = sum(p)
    b = p[0] * p[1] + p[0] * p[2] + p[2] * p[4] + p[3] * p[1] + p[3] * p[4] + p[2] * p[1]
    tv = sp.nsimplify(b / a**2)
    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d["symbols"]
    e2t = sp.expand(d["e2"].subs(t, tv))
    A = sp.Poly(e2t.coeff(q, 1), X)
    B = sp.Poly(e2t.coeff(q, 0), X)
    sc = sp.Integer(49) / A.coeff_monomial(1)
    q17 = (sp.Rational(-1, 50), [c * sc * 50 for c in B.all_coeffs()],
           [c * sc for c in A.all_coeffs()])
    r1p = sp.Poly(d["r1"].subs(t, tv), q)
    L, M, N = (r1p.coeff_monomial(q**k) for k in (2, 1, 0))
    # r1(q(X)) with q = -B/A, times A^2 (A > 0 for X > 0: item 4.5)
    num = sp.Poly(sp.expand(L * B.as_expr()**2 - M * A.as_expr() * B.as_expr()
                            + N * A.as_expr()**2), X)
    lead_p = sp.Poly(L, X)
    quo, rem = sp.div(num, lead_p**2)
    if not rem.is_zero:  # pragma: no cover - an identity (tested)
        raise ArithmeticError("r1(q(X)) is not divisible by the squared leading coefficient")
    P10 = quo.primitive()[1]
    if P10.LC() < 0:
        P10 = -P10
    real_roots = sorted(float(r) for r in sp.Poly(P10, X).real_roots())
    with mp.workdps(30):
        X0 = max(real_roots)
        P10c = [mp.mpf(int(c)) for c in P10.all_coeffs()]
        Xm = mp.findroot(lambda v: mp.polyval(P10c, v), X0)
        qm = -mp.polyval([mp.mpf(sp.Rational(c).p) / sp.Rational(c).q
                          for c in B.all_coeffs()], Xm) / mp.polyval(
            [mp.mpf(sp.Rational(c).p) / sp.Rational(c).q for c in A.all_coeffs()], Xm)
        xm = -mp.sqrt(Xm)
        ym = mp.sqrt(qm - Xm)
        tm = mp.mpf(tv.p) / tv.q
        zm = -(16 * xm**4 + 48 * qm * xm**2 + 6 * qm**2 - 24 * xm**2 - 4 * qm - tm + 1) / (
            8 * xm * (4 * xm**2 + 3 * qm - 1))
        ra = mp.sqrt(mp.mpf(float(a)))
    x, y, z, Xf, qf = float(xm), float(ym), float(zm), float(Xm), float(qm)
    if not (qf > Xf and z <= x):
        raise ValueError(f"masses, stiffnesses: t = {float(tv):.6g} <= t0; the paper's example "
                         "procedure (the rightmost point of the oval, case 2 of Theorem 2) does "
                         "not apply — use max_stability_degree")
    F = _F_coeffs(x, qf, z)
    f = F * float(ra) ** np.arange(10)
    f[0] = 1.0
    num_c, den_c = recover_controller(plant, f)
    return {
        "plant": plant, "p": p, "a": a, "b": b, "t": tv,
        "e2_t": ([float(c) for c in A.all_coeffs()], [float(c) for c in B.all_coeffs()]),
        "q17": (float(q17[0]), [float(c) for c in q17[1]], [float(c) for c in q17[2]]),
        "P10": [int(c) for c in P10.all_coeffs()], "P10_removed": lead_p**2,
        "r1_of_qX_numerator": num, "real_roots": real_roots,
        "X": Xf, "q": qf, "x": x, "y": y, "z": z, "F": F, "sqrt_a": float(ra),
        "x_s": float(ra * xm), "y_s": float(ra * ym), "z_s": float(ra * zm),
        "f": f, "controller_num": num_c, "controller_den": den_c,
    }


# ------------------------------------------------------------------ the optimum over t


@functools.lru_cache(maxsize=8)
def abscissa_curve(n: int = 121) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t, x_opt(t), case(t)) on a grid of n points of (0, 1/3): the optimal normalised
    abscissa :math:`x = -\\sqrt X` (multiply by :math:`\\sqrt a` for s units)."""
    if not isinstance(n, int) or n < 3:
        raise ValueError("n: must be an integer >= 3")
    ts = np.linspace(1e-4, 1 / 3 - 1e-4, n)
    xs = np.empty(n)
    cs = np.empty(n, dtype=int)
    for i, tv in enumerate(ts):
        o = optimal_normalised(float(tv))
        xs[i], cs[i] = o.x, o.case
    return ts, xs, cs
