"""Sympy derivations: the plant, formulas (5), the links (6) and the quadruple pair (7)–(16)
(Koryukin & Voevoda 2014).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import sympy as sp

__all__ = [
    "SymbolicPlant",
    "QuadruplePairDerivation",
    "symbolic_plant",
    "t_range_identity",
    "quadruple_pair_derivation",
]


@dataclass(frozen=True)
class SymbolicPlant:
    r"""The sympy derivation of :func:`symbolic_plant` (eqs. (1)–(6) of Koryukin & Voevoda 2014).

    Parameters
    ----------
    s : sympy.Symbol
        The Laplace variable.
    masses, stiffnesses, p : tuple of sympy.Symbol
        :math:`m_1, m_2, m_3`, :math:`k_1, k_2, k_3` and :math:`p_0, \dots, p_4`.
    a_sym, b_sym, n1 : sympy.Symbol
        The symbols a, b, :math:`n_1` used in the closed loop.
    b_coeffs, c_coeffs, K_sym, C_sym : tuple of sympy.Symbol
        :math:`b_0..b_3`, :math:`c_0..c_2`, :math:`K_0..K_8`, :math:`C_0..C_8`.
    M, D : sympy objects
        The matrix of (2) and its determinant.
    G13, G31, G12 : sympy.Expr
        :math:`x_3/u_1`, :math:`x_1/u_3` (Remark 1), :math:`x_2/u_1`.
    p_of_mk : dict
        :math:`p_i` in terms of the masses and stiffnesses (eq. (3)).
    a, b : sympy.Expr
        a and b in terms of the :math:`p_i`.
    f, K : sympy.Expr, list
        The closed-loop polynomial and its coefficients (``K[m]`` of :math:`s^m`).
    controller : dict
        The solution of the 7 linear equations: formulas (5).
    links, links_C : list of sympy.Expr
        The two remaining equations, and the links (6) after :math:`K_m = C_ma^{(9-m)/2}`.

    Examples
    --------
    >>> from dataclasses import fields
    >>> [f.name for f in fields(SymbolicPlant)][:4]
    ['s', 'masses', 'stiffnesses', 'p']
    """

    s: Any
    masses: Any
    stiffnesses: Any
    p: Any
    a_sym: Any
    b_sym: Any
    n1: Any
    b_coeffs: Any
    c_coeffs: Any
    K_sym: Any
    C_sym: Any
    M: Any
    D: Any
    G13: Any
    G31: Any
    G12: Any
    p_of_mk: Any
    a: Any
    b: Any
    f: Any
    K: Any
    controller: Any
    links: Any
    links_C: Any


@dataclass(frozen=True)
class QuadruplePairDerivation:
    r"""The sympy derivation of (7)–(16) returned by :func:`quadruple_pair_derivation`.

    Parameters
    ----------
    symbols : tuple of sympy.Symbol
        ``(S, x, q, z, t, X)``.
    F, C : sympy.Expr, list
        :math:`F(S) = (S-z)(S^2-2xS+q)^4` and its coefficients ``C[k]`` of :math:`S^k`.
    eq7, eq8, eq9, eq10 : sympy.Expr
        The links (7), (8) in x, q, z, t; z from (7) (eq. (9)); the determinant (10).
    O : sympy.Expr
        (11) (x = −√X).
    h1, g1, g2_x, g2 : sympy.Expr
        The factors of (12); (14) in x and in X (:math:`z - x \le 0`).
    Oq : sympy.Expr
        (16) (:math:`\tfrac18\partial O/\partial q`).
    r1, e, e_factor, e2 : sympy.Expr
        Items 4.1–4.2: remainders and the cofactor of e.
    RA, RB, RB_spurious : sympy.Expr
        Eliminants: X of the vertical tangents; X where all 9 roots share a vertical; the
        spurious factor (h1 = 0).
    RA_factors, RB_factors : tuple
        The full ``sympy.factor_list`` of the two resultants.

    Examples
    --------
    >>> len(quadruple_pair_derivation().symbols)
    6
    """

    symbols: Any
    F: Any
    C: Any
    eq7: Any
    eq8: Any
    eq9: Any
    eq10: Any
    O: Any
    h1: Any
    g1: Any
    g2_x: Any
    g2: Any
    Oq: Any
    r1: Any
    e: Any
    e_factor: Any
    e2: Any
    RA: Any
    RB: Any
    RB_spurious: Any
    RA_factors: Any
    RB_factors: Any



# ---------------------------------------------------------------------------- symbolic part


@functools.lru_cache(maxsize=1)
def symbolic_plant() -> SymbolicPlant:
    """Sympy derivation of the plant, the closed loop, formulas (5), the links and (6).

    Returns a dict of sympy objects: ``"G13"`` (:math:`x_3/u_1`), ``"G31"`` (:math:`x_1/u_3`,
    Remark 1), ``"G12"`` (:math:`x_2/u_1`), ``"D"`` (the determinant of (2)), ``"a"``, ``"b"``,
    ``"f"`` (closed loop), ``"K"`` (its coefficients, ``K[m]`` of :math:`s^m`),
    ``"controller"`` (the solution of the 7 linear equations: formulas (5)), ``"links"`` (the
    two remaining equations), ``"links_C"`` (the links after :math:`K_m = C_ma^{(9-m)/2}`,
    divided by :math:`a^2` and :math:`a^{5/2}`), and the symbols.

    The transfer functions are computed by Cramer's rule on the matrix of (2), with the
    masses and stiffnesses as positive symbols; nothing of the paper's result is assumed.

    Returns
    -------
    SymbolicPlant
        The sympy objects of every step.

    Raises
    ------
    None

    Examples
    --------
    >>> sym = symbolic_plant()
    >>> sp.simplify(sym.G31 - sym.G13)
    0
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
    return SymbolicPlant(
        s=s, masses=(m1, m2, m3), stiffnesses=(k1, k2, k3), p=P, a_sym=a_s,
        b_sym=b_s, n1=N1, b_coeffs=bs, c_coeffs=cs, K_sym=Ks, C_sym=Cs,
        M=M, D=D, G13=G13, G31=G31, G12=G12, p_of_mk=p_of_mk,
        a=a_p, b=b_p, f=f, K=[fpoly.coeff_monomial(s**m) for m in range(10)],
        controller=sol, links=links, links_C=links_C,
    )


def t_range_identity() -> sp.Expr:
    r"""The identity behind :math:`0 < t < 1/3`: with :math:`\lambda = s^2`,
    :math:`D_{ob} = (\lambda+\omega_1^2)(\lambda+\omega_2^2)(\lambda+\omega_3^2)`, so
    :math:`a^2 - 3b = \tfrac12\sum_{i<j}(\omega_i^2-\omega_j^2)^2`.

    Returns :math:`a^2 - 3b - \tfrac12\sum(\omega_i^2-\omega_j^2)^2` in terms of the
    :math:`\omega_i^2` — identically zero (tested).  The :math:`\omega_i` are the natural
    frequencies: the eigenvalues of :math:`N^{1/2}KN^{1/2}` (symmetric positive definite,
    tridiagonal with nonzero off-diagonal entries, hence with *distinct* eigenvalues), so
    :math:`a^2 > 3b`, i.e. :math:`t < 1/3`; and :math:`a, b > 0` give :math:`t > 0`.

    Returns
    -------
    sympy.Expr
        :math:`a^2 - 3b - \tfrac12\sum(\omega_i^2-\omega_j^2)^2`, identically 0.

    Raises
    ------
    None

    Examples
    --------
    >>> t_range_identity()
    0
    """
    w = sp.symbols("w1:4", positive=True)
    lam = sp.Symbol("lam")
    poly = sp.Poly(sp.expand((lam + w[0]) * (lam + w[1]) * (lam + w[2])), lam)
    a = poly.coeff_monomial(lam**2)
    b = poly.coeff_monomial(lam)
    half = sp.Rational(1, 2) * sum((w[i] - w[j]) ** 2 for i in range(3) for j in range(i + 1, 3))
    return sp.expand(a**2 - 3 * b - half)


@functools.lru_cache(maxsize=1)
def quadruple_pair_derivation() -> QuadruplePairDerivation:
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

    Returns
    -------
    QuadruplePairDerivation
        The sympy expressions of every step.

    Raises
    ------
    None

    Examples
    --------
    >>> d = quadruple_pair_derivation()
    >>> sp.degree(d.RA, d.symbols[5])
    10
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
    return QuadruplePairDerivation(
        symbols=(S, x, q, z, t, X), F=F.as_expr(), C=C, eq7=eq7, eq8=eq8,
        eq9=eq9, eq10=eq10, O=O, h1=h1, g1=g1, g2_x=g2_x, g2=g2,
        Oq=Oq, r1=r1, e=e, e_factor=e_factor, e2=e2, RA=RA, RB=RB,
        RB_spurious=RBs, RA_factors=RA_full, RB_factors=RB_full,
    )


