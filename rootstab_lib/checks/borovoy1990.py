r"""Checks of every formula Borovoy 1990 prints (:mod:`rootstab_lib.papers.borovoy1990`).

Each record of :data:`rootstab_lib.papers.borovoy1990.FORMULAS` is re-derived with sympy,
exactly, from the characteristic equation that
:func:`rootstab_lib.models.manipulator.derive_characteristic_equation` derives from the
equations of motion (1.1)–(1.2); :func:`formula_outcomes` returns one
:class:`~rootstab_lib.checks.Outcome` per record (a few seconds, cached).  The paper prints
no numbers, so :func:`printed_values` is empty.

Notation of the checks: :math:`d = J_1 - J_2 > 0`, :math:`E = d + J_1\gamma_3`,
:math:`D_1 = \sigma\gamma_3(\sigma\gamma_3 + E/\tau)`, :math:`q = \sqrt{D_1}`; all of
:math:`J_2, d, \sigma, \tau, \beta, \gamma_1, \gamma_2, \gamma_3` positive.

Examples
--------
>>> formula_outcomes()["3.2-B"].verdict
'misprint'
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

import sympy as sp

from rootstab_lib.checks import Outcome, _Steps, parse
from rootstab_lib.papers.borovoy1990 import FORMULAS

__all__ = ["symbols", "formula_outcomes", "printed_values"]


def _tex(expr: Any) -> str:
    """LaTeX of a sympy result for a note (rendered inside ``$…$`` in Markdown tables)."""
    return sp.latex(expr).replace("|", r"\vert ")


@lru_cache(maxsize=1)
def symbols() -> dict[str, Any]:
    """Symbols and the (correct) expressions of (1.8), (3.2), (3.4), l1..l8 used by the checks.

    Returns
    -------
    dict
        Name → sympy object: ``J1, J2, d, sigma, tau, beta, g1, g2, g3, omega, K, z, q, lam,
        E, a1..a3, b1..b3, A, B, C, D, D1, Phi, Psi, l1..l8``.

    Examples
    --------
    >>> S = symbols()
    >>> sp.simplify(S["l8"] - (1 + S["g3"]) * S["a1"])
    0
    """
    J2, d, s, t, b, g1, g2, g3 = sp.symbols(
        "J_2 d sigma tau beta gamma_1 gamma_2 gamma_3", positive=True)
    w, K, z, q, lam = sp.symbols("omega K z q lambda", positive=True)
    J1 = J2 + d
    E = d + J1 * g3
    a1, a2, a3 = s / J2 + 1 / t, b * g1 / (J2 * t), b * g2 / (J2 * t)
    b1, b2, b3 = s / J1 + 1 / t, b * g1 / (J1 * t), b * g2 / (J1 * t * (1 + g3))
    A = a1 - b1
    B = a3 + a1 * b2 - a2 * b1 - b3
    C = a3 * b2 - a2 * b3
    D = sp.expand(B**2 - 4 * A * C)
    D1 = s * g3 * (s * g3 + E / t)
    sl = {
        "l1": a1, "l2": (1 + g3) * b1, "l3": (1 + g3) * d / (E * t),
        "l4": (1 + g3) * d * (E / t + 2 * s * g3 - 2 * q) / E**2,
        "l5": (1 + g3) * d * (E / t + 2 * s * g3 + 2 * q) / E**2,
        "l6": (1 + g3) * d * (2 * s / J2 + 1 / t) / E,
        "l7": (1 + g3) * d * (2 * s / J1 + 1 / t) / E,
        "l8": (1 + g3) * (s / J2 + 1 / t),
    }
    Phi = lam**5 + a1 * lam**4 + a2 * lam**3 + a3 * lam**2
    Psi = lam**3 + b1 * lam**2 + b2 * lam + b3
    return dict(J1=J1, J2=J2, d=d, sigma=s, tau=t, beta=b, g1=g1, g2=g2, g3=g3, omega=w, K=K,
                z=z, q=q, lam=lam, E=E, a1=a1, a2=a2, a3=a3, b1=b1, b2=b2, b3=b3, A=A, B=B,
                C=C, D=D, D1=D1, Phi=Phi, Psi=Psi, **sl)


def _zero(e: Any) -> bool:
    """Exact test e == 0 for a rational function of the symbols.

    The expression is mapped into the field of rational functions over QQ in its own free
    symbols (sympy's sparse ``field``; exact and canonical, so "== 0" is decided), which is
    orders of magnitude faster than expanding the numerator as an expression tree; anything
    that is not a rational function of its symbols (a surd, ``I``) falls back to expanding
    the numerator.
    """
    e = sp.sympify(e)
    gens = sorted(e.free_symbols, key=str)
    if gens:
        try:
            field = sp.field(gens, sp.QQ)[0]
            return field.from_expr(e) == 0
        except (sp.polys.polyerrors.PolynomialError, sp.polys.polyerrors.CoercionFailed,
                ValueError):
            pass
    return sp.expand(sp.numer(sp.together(sp.expand(e)))) == 0


def _factor(e: Any) -> Any:
    """``factor(together(e))`` for a rational function of its symbols, computed fast.

    The expression is brought to one canonical fraction in sympy's sparse field of rational
    functions over QQ (see :func:`_zero`), and only its numerator and denominator are
    factored (as polynomials); surds and ``I`` fall back to ``sp.factor(sp.together(e))``.
    """
    e = sp.sympify(e)
    gens = sorted(e.free_symbols, key=str)
    if gens:
        try:
            v = sp.field(gens, sp.QQ)[0].from_expr(e)
            return sp.factor(v.numer.as_expr()) / sp.factor(v.denom.as_expr())
        except (sp.polys.polyerrors.PolynomialError, sp.polys.polyerrors.CoercionFailed,
                ValueError):
            pass
    return sp.factor(sp.together(e))


def _mod_q(e: Any, S: dict[str, Any]) -> Any:
    """Numerator of e reduced modulo q^2 = D1 (q = sqrt(D1)), factored; and the denominator."""
    n, dn = sp.fraction(sp.together(e))
    n = sp.rem(sp.expand(n), S["q"] ** 2 - S["D1"], S["q"])
    return sp.factor(n), sp.factor(dn)


def _paper_symbols(S: dict[str, Any]) -> dict[str, Any]:
    """The paper's names for the symbols (for parsing the printed ``expr`` texts)."""
    return {"J1": S["J1"], "J2": S["J2"], "sigma": S["sigma"], "tau": S["tau"],
            "beta": S["beta"], "gamma1": S["g1"], "gamma2": S["g2"], "gamma3": S["g3"],
            **{k: S[k] for k in ("a1", "a2", "a3", "b1", "b2", "b3")}}


def _check_all(progress: Callable[[int, int], object] | None = None,  # noqa: C901
               ) -> dict[str, tuple[str, str]]:  # (one check per formula)
    from rootstab_lib.models.manipulator import derive_characteristic_equation

    S = symbols()
    J1, J2, d, s, t, b = S["J1"], S["J2"], S["d"], S["sigma"], S["tau"], S["beta"]
    g1, g2, g3, w, K, z, q = S["g1"], S["g2"], S["g3"], S["omega"], S["K"], S["z"], S["q"]
    a1, a2, a3, b1, b2, b3 = (S[k] for k in ("a1", "a2", "a3", "b1", "b2", "b3"))
    A, B, C, D, D1, E = S["A"], S["B"], S["C"], S["D"], S["D1"], S["E"]
    lam, Phi, Psi = S["lam"], S["Phi"], S["Psi"]
    out: dict[str, tuple[str, str]] = _Steps(progress, len(FORMULAS))
    V, M = "verified", "misprint"

    # §1 ----------------------------------------------------------------------------------
    der = derive_characteristic_equation()
    st = der.stationary
    sy = der.symbols
    e0 = [v for k, v in st.items() if str(k) == "e_0"][0]
    u0 = [v for k, v in st.items() if str(k) == "u_0"][0]
    u_ok = _zero(u0 - der.sigma * sy["V"] / der.beta) and e0 == 0
    out["1-program"] = (M if u_ok else V,
                        r"a stationary solution $x = Vt + x_0$ exists for every constant "
                        r"$V = \dot x_*$; with $x_* = \mathrm{const}$ it has $u = 0$")
    out["1-stationary"] = (M if u_ok else V, f"solve(): $u_0 = {_tex(sp.simplify(u0))}$, "
                                             f"$e_0 = {_tex(e0)}$")
    out["1.6"] = (V if _zero(der.J1 - der.J2 - sy["rho"] ** 2 * sy["m"]) else M,
                  "J1 − J2 = ρ²m > 0")
    out["1.7"] = (V if der.residual == 0 else M,
                  "det of the deviation system / (mτJ2) − (1.7) = 0")
    # §2 ----------------------------------------------------------------------------------
    h1 = a1 * a2 - a3
    out["2-l1"] = (V if _zero(h1 - b / (J2 * t) * (S["l1"] * g1 - g2)) else M,
                   "Hurwitz Δ2 of (2.1) = a1a2 − a3 = β(l1γ1 − γ2)/(J2τ)")
    h2 = b1 * b2 - b3
    out["2-l2"] = (V if _zero(h2 - b / (J1 * t * (1 + g3)) * (S["l2"] * g1 - g2)) else M,
                   "Δ2 of Ψ3 = b1b2 − b3 = β(l2γ1 − γ2)/(J1τ(1+γ3))")
    ratio = sp.simplify(b3 / a3)
    out["2-psi"] = (V if (ratio.is_positive and _zero(ratio - J2 / (J1 * (1 + g3)))) else M,
                    f"near 0: a3λ² + Kb3 ≈ 0, λ² = −K·b3/a3, $b_3/a_3 = {_tex(ratio)} > 0$")
    # §3 ----------------------------------------------------------------------------------
    F = Phi + K * Psi
    Fw = sp.expand(F.subs(lam, sp.I * w))
    re_p = -a3 * w**2 + a1 * w**4 + K * (b3 - b1 * w**2)
    im_p = -a2 * w**3 + w**5 + K * (b2 * w - w**3)
    out["3.1"] = (V if _zero(sp.re(Fw) - re_p) and _zero(sp.im(Fw) - im_p) else M,
                  "Re, Im of F(iω)")
    Q = sp.expand((a3 - a1 * z) * (b2 - z) - (a2 - z) * (b3 - b1 * z))
    out["3.2-A"] = (V if _zero(sp.Poly(Q, z).coeff_monomial(z**2) - (a1 - b1)) else M,
                    "z² coefficient of the eliminant")
    B_printed = parse(FORMULAS["3.2-B"], _paper_symbols(S))
    resid = _factor(Q - (A * z**2 - B_printed * z + C))
    okB = _zero(Q - (A * z**2 - B * z + C)) and not _zero(resid)
    out["3.2-B"] = (M if okB else V, f"with printed B the eliminant has residual ${_tex(resid)}$; "
                    "with a3 in place of a2 it is exact")
    out["3.2-C"] = (V if _zero(Q.subs(z, 0) - C) else M, "constant term of the eliminant")
    sD = sp.Symbol("sD", positive=True)
    zz = [(B - sD) / (2 * A), (B + sD) / (2 * A)]
    # the quadratic formula, generically: A z² − B z + C at (B ± s)/2A is (s² − D)/4A
    gA, gB, gC = sp.symbols("A B C", positive=True)
    okz = all(_zero(gA * x**2 - gB * x + gC - (sD**2 - (gB**2 - 4 * gA * gC)) / (4 * gA))
              for x in ((gB - sD) / (2 * gA), (gB + sD) / (2 * gA)))
    out["3.2-z"] = (V if okz else M, "A z² − B z + C at z = (B ± s)/2A equals (s² − D)/4A")
    Bsub = _factor(B.subs(g2, S["l3"] * g1))
    lin = sp.Poly(sp.expand(B * J1 * J2 * t / b), g2).coeff_monomial(g2)
    out["3.3"] = (V if Bsub == 0 and sp.simplify(lin).is_positive else M,
                  "B(l3γ1) = 0, B increasing in γ2")
    # D on gamma2 = l gamma1 is gamma1^2 (a l^2 + b l + c): Vieta for l4, l5
    ell = sp.Symbol("ell")
    Dl = _factor(D.subs(g2, ell * g1) / g1**2)        # one canonical fraction, quadratic in l
    qa, qb, qc = (cf / sp.denom(Dl) for cf in sp.Poly(sp.expand(sp.numer(Dl)), ell).all_coeffs())
    X4 = E / t + 2 * s * g3
    s45 = 2 * (1 + g3) * d * X4 / E**2
    p45 = (1 + g3) ** 2 * d**2 * (X4**2 - 4 * D1) / E**4
    okD = _zero(s45 + qb / qa) and _zero(p45 - qc / qa) and sp.factor(qa).is_positive
    out["3.4"] = (V if okD else M, "D/γ1² = a·l² + b·l + c on γ2 = lγ1, a > 0; l4 + l5 = −b/a,"
                  " l4·l5 = c/a (Vieta): D ≤ 0 exactly between the two lines")
    X = E / t + 2 * s * g3
    okc = _zero(X**2 - 4 * D1 - (E / t) ** 2) and _zero(D1 - s**2 * g3**2 - s * g3 * E / t)
    out["3.5"] = (V if okc else M, "(E/τ + 2σγ3)² − 4D1 = (E/τ)² > 0 ⇒ l4 > 0; "
                  "D1 > σ²γ3² ⇒ l4 < l3 < l5")
    # §4 ----------------------------------------------------------------------------------
    # (4.1) is an identity in the coefficients: check it with generic real a_i, b_i
    ga = sp.symbols("alpha1:4", real=True)
    gb = sp.symbols("beta1:4", real=True)
    gPhi = lam**5 + ga[0] * lam**4 + ga[1] * lam**3 + ga[2] * lam**2
    gPsi = lam**3 + gb[0] * lam**2 + gb[1] * lam + gb[2]
    gA_ = ga[0] - gb[0]
    gB_ = ga[2] + ga[0] * gb[1] - ga[1] * gb[0] - gb[2]
    gQ = sp.expand((ga[2] - ga[0] * z) * (gb[1] - z) - (ga[1] - z) * (gb[2] - gb[0] * z))
    gFp = sp.expand((sp.diff(gPhi, lam) + K * sp.diff(gPsi, lam)).subs(lam, sp.I * w))
    gPs = sp.expand(gPsi.subs(lam, sp.I * w))
    num = sp.expand(-(sp.re(gPs) * sp.re(gFp) + sp.im(gPs) * sp.im(gFp))).subs(w, sp.sqrt(z))
    num = sp.together(sp.expand(num.subs(K, z * (ga[1] - z) / (gb[1] - z))))
    rem = sp.rem(sp.numer(sp.together(num - 2 * z**2 * (gB_ - 2 * gA_ * z))).expand(), gQ, z)
    dF = sp.diff(Phi, lam) + K * sp.diff(Psi, lam)
    Fp = sp.expand(dF.subs(lam, sp.I * w))
    D0p = ((-3 * a2 * w**2 + 5 * w**4 + K * (b2 - 3 * w**2)) ** 2
           + (-2 * a3 * w + 4 * a1 * w**3 - 2 * K * b1 * w) ** 2)
    okD0 = _zero(sp.expand(sp.re(Fp) ** 2 + sp.im(Fp) ** 2) - sp.expand(D0p))
    out["4.1"] = (V if sp.simplify(rem) == 0 and okD0 else M,
                  r"$\operatorname{Re} d\lambda/dK = "
                  r"-\operatorname{Re}(\Psi\bar F')/\lvert F'\rvert^2$ equals"
                  r" (4.1) on $Q(\omega^2) = 0$; $\Delta_0 = \lvert F'(i\omega)\rvert^2$")
    okd = all(_zero((B - 2 * A * x) - sg * sD) for x, sg in zip(zz, (1, -1), strict=True))
    out["4.2"] = (V if okd else M, "B − 2Az∓ = ±√D")
    # §5 ----------------------------------------------------------------------------------
    e5a = _factor(2 * A * a2 - B - b / (J1 * J2 * t) * E / (1 + g3)
                                * (S["l6"] * g1 - g2))
    Qa2 = sp.factor(Q.subs(z, a2) - (a3 - a1 * a2) * (b2 - a2))
    f1 = _factor((a3 - a1 * a2) / (g2 - S["l1"] * g1))
    ok51 = e5a == 0 and Qa2 == 0 and f1.is_positive and sp.factor(b2 - a2).is_negative
    out["5.1"] = (V if ok51 else M, "2Aa2 − B = β E (l6γ1 − γ2)/(J1J2τ(1+γ3)); "
                  "A(a2 − z+)(a2 − z−) = Q(a2) = (a3 − a1a2)(b2 − a2), sign of (l1γ1 − γ2)")
    e5b = _factor(2 * A * b2 - B - b / (J1 * J2 * t) * E / (1 + g3)
                                * (S["l7"] * g1 - g2))
    Qb2 = sp.factor(Q.subs(z, b2) + (a2 - b2) * (b3 - b1 * b2))
    f2 = _factor((b3 - b1 * b2) / (g2 - S["l2"] * g1))
    ok52 = e5b == 0 and Qb2 == 0 and f2.is_positive
    out["5.2"] = (V if ok52 else M, "2Ab2 − B ∝ (l7γ1 − γ2); Q(b2) ∝ (l2γ1 − γ2)")
    out["5.3"] = (V if ok51 and ok52 else M,
                  "a2 < z− ⟺ 2Aa2 − B < 0 and Q(a2) > 0 (same identities as (5.1), (5.2))")
    # K(z) = z(a2 − z)/(b2 − z) on Q(z) = 0 (second equation of (3.1)).  K(z1) − K(z2) is
    # (z1 − z2) times a symmetric rational function R(z1 + z2, z1 z2); with z± of (3.2),
    # z+ − z− = √D/A and (Vieta) z+ + z− = B/A, z+ z− = C/A, so (5.5) holds iff
    # R(B/A, C/A) = (γ2 − l8γ1)/(γ2 − l2γ1).  Working with R keeps the expressions small.
    z1, z2, e1, e2, ga2, gb2 = sp.symbols("z_1 z_2 e_1 e_2 a_2 b_2")
    Kf = lambda x: x * (ga2 - x) / (gb2 - x)  # noqa: E731
    Rnum = sp.cancel(sp.numer(sp.together(Kf(z1) - Kf(z2))) / (z1 - z2))
    sym_n, rest, defs = sp.polys.polyfuncs.symmetrize(sp.expand(Rnum), z1, z2, formal=True)
    Rn = sym_n.subs({defs[0][0]: e1, defs[1][0]: e2}) if rest == 0 else sp.nan
    Rd = gb2**2 - gb2 * e1 + e2                            # (b2 − z1)(b2 − z2)
    hom = lambda x: sp.expand(A * x.subs({e1: B / A, e2: C / A}))  # noqa: E731
    Rn_, Rd_ = (hom(x.subs({ga2: a2, gb2: b2})) for x in (Rn, Rd))
    ok55 = _zero(Rn_ * (g2 - S["l2"] * g1) - Rd_ * (g2 - S["l8"] * g1))
    out["5.5"] = (V if ok55 else M,
                  "K(z+) − K(z−) = (z+ − z−)·R(z+ + z−, z+z−) with z+ − z− = √D/A and "
                  "R(B/A, C/A) = (γ2 − l8γ1)/(γ2 − l2γ1) (Vieta), with l = l8")
    out["5.5-name"] = (M if not _zero(S["l8"] - S["l3"]) else V,
                       "l8 − l3 ≠ 0: the name l3 is taken by (3.3)")
    # §6 ----------------------------------------------------------------------------------
    r61 = -3 * a2 * w**2 + 5 * w**4 + K * (b2 - 3 * w**2)
    i61 = -2 * a3 * w + 4 * a1 * w**3 - 2 * K * b1 * w
    out["6.1"] = (V if _zero(sp.re(Fp) - r61) and _zero(sp.im(Fp) + i61) else M,
                  "(6.1) = Re F'(iω), −Im F'(iω)")
    rr, eps = sp.symbols("Delta_rho epsilon", positive=True)
    ph = sp.Symbol("Delta_varphi", real=True)
    kap = sp.Symbol("kappa", positive=True)
    k2 = sp.Symbol("kappa_2", real=True)

    def orders(expr: Any) -> Any:
        P = sp.Poly(sp.expand(expr), eps)
        return lambda k: sp.expand(P.coeff_monomial(eps**k))

    # The expansions are done with generic coefficients α1..α3, β1..β3 of (1.8) (small
    # expressions) and the actual a1..b3 substituted into the result only.
    al, be = sp.symbols("alpha_1:4", positive=True), sp.symbols("beta_1:4", positive=True)
    Fg = (lam**5 + al[0] * lam**4 + al[1] * lam**3 + al[2] * lam**2
          + K * (lam**3 + be[0] * lam**2 + be[1] * lam + be[2]))
    actual = dict(zip(al + be, (a1, a2, a3, b1, b2, b3), strict=True))
    # lambda = i Δρ e^{iΔφ} with Δρ -> ε Δρ, Δφ -> ε Δφ, K -> ε² κ (e^{iεΔφ} to first order
    # suffices up to ε³)
    c = orders(Fg.subs({lam: sp.I * eps * rr * (1 + sp.I * eps * ph), K: kap * eps**2}))
    kap_s = sp.solve(sp.re(c(2)), kap)[0]
    i3 = sp.expand(sp.im(c(3)).subs(kap, kap_s) * be[2])
    printed62 = (al[2] * be[1] - al[1] * be[2]) * rr**3 - 2 * al[2] * be[2] * rr**2 * ph
    dphi = sp.factor(sp.solve(i3, ph)[0].subs(actual))
    ok62 = _zero(i3 - printed62) and _zero(dphi - rr * g1 * g3 / (2 * g2))
    out["6.2"] = (V if ok62 else M, "F(iΔρe^{iΔφ}) with K = O(Δρ²): the order-2 real part "
                  "gives K, the order-3 imaginary part is the printed equation; "
                  f"$\\Delta\\varphi = {_tex(dphi)}$")
    # gamma1 = 0 (a2 = b2 = 0): Δφ = O(Δρ³): Δφ -> ε³Δφ, K -> ε²κ + ε⁴κ2, orders up to ε⁵
    c = orders(Fg.subs({al[1]: 0, be[1]: 0}).subs(
        {lam: sp.I * eps * rr * (1 + sp.I * eps**3 * ph), K: kap * eps**2 + k2 * eps**4}))
    kap0 = sp.solve(sp.re(c(2)), kap)[0]
    i5 = sp.expand(sp.im(c(5)).subs(kap, kap0))
    dphi3 = sp.factor(sp.solve(i5, ph)[0].subs(actual).subs(g1, 0))
    ok63 = _zero(dphi3 + rr**3 * t * E / (2 * b * g2))
    out["6.3"] = (V if ok63 else M, f"γ1 = 0: the order-5 imaginary part gives "
                  f"$\\Delta\\varphi = {_tex(dphi3)}$")
    dl, ww = sp.symbols("delta W", positive=True)
    prod = sp.Poly(sp.expand((lam - dl) * (lam**2 + ww**2) ** 2), lam).all_coeffs()
    fam = sp.Poly(sp.expand(F), lam).all_coeffs()
    eqs = [sp.expand(fam[i] - prod[i]) for i in range(6)]
    sub = {dl: -a1}
    e65 = [a2 - 2 * ww**2 + K, a3 - 2 * a1 * ww**2 + K * b1, -ww**4 + K * b2,
           -a1 * ww**4 + K * b3]
    ok65 = (_zero(eqs[1].subs(sub)) and all(_zero(eqs[i].subs(sub) - e65[i - 2])
                                            for i in range(2, 6)))
    out["6.5"] = (V if ok65 else M, "coefficients of (1.7) − (λ − δ)(λ² + ω²)², δ = −a1")
    Ks = sp.solve(e65[0], K)[0]
    om2 = sp.solve(e65[1].subs(K, Ks), ww**2)
    Kb = sp.solve(e65[2], K)[0]
    c68 = sp.factor(e65[3].subs(K, Kb))
    ok67 = (any(_zero(o - (a3 - a2 * b1) / (2 * (a1 - b1))) for o in om2)
            and _zero(c68 / ww**4 - (b3 / b2 - a1) * 1) and
            _zero((B / (2 * A)).subs(b3, a1 * b2) - (a3 - a2 * b1) / (2 * (a1 - b1))))
    out["6.7"] = (V if ok67 else M, "elimination of K; with b3 = a1b2, B/2A equals (6.7)")
    # §7 ----------------------------------------------------------------------------------
    n, dn = _mod_q(S["l2"] - S["l5"], S)
    sq1 = sp.rem(sp.expand((J1 * q - d * s) ** 2), q**2 - D1, q)
    ok71 = _zero(n / dn - (1 + g3) * sq1 / (s * J1 * E**2))
    gg = sp.Symbol("g")                 # gamma3 without the positivity assumption
    r71 = sp.solve(sp.expand((J1**2 * D1 - d**2 * s**2).subs(g3, gg)), gg)
    L0, L1 = -(d / J1), (d / J1) / (1 + J1 / (s * t))
    ok72 = len(r71) == 2 and all(any(_zero(r - L) for r in r71) for L in (L0, L1))
    out["7.1"] = (V if ok71 and ok72 else M,
                  "l2 − l5 = (1+γ3)[J1√D1 − dσ]²/(σJ1E²); roots of J1²D1 = d²σ² are L0, L1")
    n, dn = _mod_q(S["l5"] - S["l7"], S)
    ok57 = _zero(n / dn - 2 * d * (1 + g3) * (J1 * q - d * s) / (J1 * E**2))
    out["7-l5l7"] = (V if ok57 else M, "l5 − l7 = 2d(1+γ3)(J1√D1 − dσ)/(J1E²); √D1 "
                     "increases with γ3, vanishing difference at L1")
    f72 = _factor((S["l7"] - S["l2"]) / (L1 - g3))
    out["7-l7l2"] = (V if f72.is_positive else M,
                     f"$l_7 - l_2 = (L_1 - \\gamma_3)\\cdot {_tex(f72)}$")
    L2c = (J1 / J2 - 1) / (1 + J1 / (s * t))
    L2p = parse(FORMULAS["7-L2"], _paper_symbols(S))
    f12 = _factor((S["l1"] - S["l2"]) / (L2c - g3))
    okL2 = f12.is_positive and not _zero(L2p - L2c)
    out["7-L2"] = (M if okL2 else V, f"$l_1 - l_2 = (L_2 - \\gamma_3)\\cdot {_tex(f12)}$ "
                   f"with L2 = (J1/J2 − 1)/"
                   f"(1 + J1/(στ)); printed − correct = ${_tex(sp.factor(L2p - L2c))}$")
    n, dn = _mod_q(S["l1"] - S["l5"], S)
    sq3 = sp.rem(sp.expand((J2 * q - (1 + g3) * d * s) ** 2), q**2 - D1, q)
    ok73 = _zero(n / dn - sq3 / (s * J2 * E**2))
    Tt = 1 / t + (2 - J1 / J2) * s / J2
    L3 = (d / J1) * J1 * s / (J2**2 * Tt)
    r73 = sp.solve(sp.expand((J2**2 * D1 - (1 + g3) ** 2 * d**2 * s**2).subs(g3, gg)), gg)
    ok74 = len(r73) == 2 and all(any(_zero(r - L) for r in r73) for L in (L0, L3))
    out["7.3"] = (V if ok73 and ok74 else M, "l1 − l5 = [J2√D1 − (1+γ3)dσ]²/(σJ2E²); "
                  "roots L0 and L3 (T ≠ 0)")
    n, dn = _mod_q(S["l5"] - S["l6"], S)
    ok56 = _zero(n / dn - 2 * d * (1 + g3) * (J2 * q - (1 + g3) * d * s) / (J2 * E**2))
    out["7-l5l6"] = (V if ok56 else M, "l5 − l6 = 2d(1+γ3)(J2√D1 − (1+γ3)dσ)/(J2E²): "
                     "negative at γ3 = 0, zero only at L3 (T > 0)")
    f16 = _factor((S["l1"] - S["l6"]) * J2 * t * E)
    ok16 = _zero(f16 - (g3 * J2**2 * t * Tt - d * s * t))
    out["7-l1l6"] = (V if ok16 else M, "(l1 − l6)J2τE = γ3J2²τT − dστ: sign of γ3 − L3 "
                     "for T > 0, negative for T ≤ 0")
    okr = _zero(L2c / L1 - J1 / J2) and _zero(1 / L2c - 1 / L3 - (J2 / (s * t) + 1))
    out["7.5"] = (V if okr else M, "L2/L1 = J1/J2 > 1; 1/L2 − 1/L3 = J2/(στ) + 1 > 0 "
                  "(with the corrected L2)")
    # §§2–5 with gamma1 < 0 (second pass): the lines are half-lines, (3.4), (5.1)-(5.4) flip
    cub = lam**3 + a1 * lam**2 + a2 * lam + a3
    fac = _zero(cub.subs(g2, S["l1"] * g1) - (lam + a1) * (lam**2 + a2))
    Dhom = _zero(D.subs({g1: -g1, g2: -g2}, simultaneous=True) - D)
    mid = _factor(qa * ((S["l4"] + S["l5"]) / 2) ** 2
                                + qb * (S["l4"] + S["l5"]) / 2 + qc)
    mid = sp.factor(sp.rem(sp.expand(sp.numer(mid)), q**2 - D1, q)) / sp.denom(mid)
    ab = sp.factor(a2 - b2)
    okg = (fac and Dhom and _zero(ab - b * g1 * d / (t * J1 * J2))
           and _zero(Q.subs(z, a2) + (a1 * a2 - a3) * (b2 - a2)) and mid.is_negative)
    out["2-5-gamma1"] = (M if okg else V, "on γ2 = l1γ1 (2.1) = (λ + a1)(λ² + a2), a2 ∝ γ1; "
                         "D(−γ1, −γ2) = D(γ1, γ2) and D < 0 on γ2 = ½(l4 + l5)γ1 for either "
                         "sign of γ1; a2 − b2 = βdγ1/(τJ1J2) changes sign with γ1")
    Cf = b**2 * g1 * g2 * g3 / (J1 * J2 * t**2 * (1 + g3))
    Bl3 = _factor(D.subs(g2, S["l3"] * g1))
    ok2x = _zero(C - Cf) and Bl3.is_negative
    out["4-twice"] = (M if ok2x else V, "C = β²γ1γ2γ3/(J1J2τ²(1+γ3)): C < 0 (one positive "
                      f"root of (3.2)) when γ1γ2 < 0; "
                      f"$D(\\gamma_2 = l_3\\gamma_1) = {_tex(Bl3)} < 0$ (no root)")
    # (9.1): all are consequences of §7 at 0 < γ3 < L1 (< L2 < L3)
    out["9.1"] = (V if ok72 and f12.is_positive and f72.is_positive and ok16 else M,
                  "γ3 < L1 < L2 < L3: l1 > l2 (L2), l7 > l2 (L1), l6 > l1 (L3), l2 ≥ l5 (7.1)")
    return out


#: The result of :func:`formula_outcomes` once computed (the checks run once).
_OUTCOMES: dict[str, Outcome] = {}


def formula_outcomes(progress: Callable[[int, int], object] | None = None,
                     ) -> dict[str, Outcome]:
    """Re-do the check of every record of :data:`~rootstab_lib.papers.borovoy1990.FORMULAS`.

    Sympy, exact; a few seconds, kept once computed.  Each check derives the quantity the
    formula states (from the characteristic equation (1.7)–(1.8) of
    :func:`rootstab_lib.models.manipulator.derive_characteristic_equation`) and compares;
    ``progress`` follows them, one step per record, §1 to §9.

    Parameters
    ----------
    progress : callable, optional
        Called as ``progress(done, total)`` after each record's check (``total`` = the number
        of records); when the checks are already done, once with ``done = total``.  E.g. the
        bar of :func:`rootstab_lib.viz.progress`.

    Returns
    -------
    dict
        Record key → :class:`~rootstab_lib.checks.Outcome` (verdict and the one-line reason).

    Raises
    ------
    TypeError
        If ``progress`` is neither callable nor None.
    RuntimeError
        If a record of ``FORMULAS`` has no check.

    Examples
    --------
    >>> formula_outcomes()["7-L2"].verdict
    'misprint'
    >>> steps = []
    >>> _ = formula_outcomes(progress=lambda done, total: steps.append((done, total)))
    >>> steps == [(len(FORMULAS), len(FORMULAS))]     # checked already: the bar full at once
    True
    """
    from rootstab_lib.validation import callback

    progress = callback(progress, "progress")
    if _OUTCOMES:
        if progress is not None:
            progress(len(FORMULAS), len(FORMULAS))
        return _OUTCOMES
    res = _check_all(progress)
    missing = set(FORMULAS) - set(res)
    if missing:
        raise RuntimeError(f"no check for {sorted(missing)}")
    _OUTCOMES.update({k: Outcome(res[k][0], note=res[k][1]) for k in FORMULAS})
    return _OUTCOMES


def printed_values() -> dict[str, float]:
    """The paper prints no numbers: an empty dict.

    Returns
    -------
    dict
        Empty.

    Examples
    --------
    >>> printed_values()
    {}
    """
    return {}
