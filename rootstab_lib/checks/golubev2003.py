r"""Checks of every number and formula Golubev 2003 prints (robot-equilibrist on a cylinder).

The records are :mod:`rootstab_lib.papers.golubev2003`; the mechanism is
:mod:`rootstab_lib.models.balancing_robot`.

* :func:`printed_derivation` — the printed formulas of §1 ((1.1)–(1.5)), parsed from
  :data:`rootstab_lib.papers.golubev2003.DERIVATION_TEXT` in the symbols of the derivation;
* :func:`derivation_residuals` — the sympy derivation from the rolling constraints
  (:func:`rootstab_lib.models.balancing_robot.derivation`) minus the printed (1.1)–(1.5);
* :func:`design_residuals` — every design step of §§1–6 re-derived;
* :func:`printed_values` — every printed number of §7 recomputed (g = 9.8);
* :func:`formula_outcomes` — one :class:`~rootstab_lib.checks.Outcome` per
  :data:`~rootstab_lib.papers.golubev2003.FORMULAS` record, for the registry.

Examples
--------
>>> all(v == 0 for v in derivation_residuals().values())
True
>>> formula_outcomes()["6.3-printed"].verdict
'misprint'
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from itertools import combinations
from typing import Any

import sympy as sp

from rootstab_lib.checks import Outcome, _Steps, parse
from rootstab_lib.models import balancing_robot as br
from rootstab_lib.papers import PrintedFormula
from rootstab_lib.papers import golubev2003 as gp

__all__ = ["PrintedDerivation", "printed_derivation", "derivation_residuals",
           "design_residuals", "printed_values", "formula_outcomes"]


@dataclass(frozen=True)
class PrintedDerivation:
    """The printed formulas of §1 of Golubev 2003 as sympy expressions.

    The result of :func:`printed_derivation`.

    Parameters
    ----------
    y0, z0 : sympy.Expr
        The board point O' (1.1).
    y_b, z_b : sympy.Expr
        The flywheel centre B (1.1).
    T, U : sympy.Expr
        Kinetic energy (1.2)–(1.3) and force function (1.4).
    eq15 : tuple of sympy.Expr
        The three equations (1.5), as ``lhs − rhs``.
    abbrev : dict
        The abbreviations b, c, d, e, kappa, zc of (1.3).
    coefficients : dict
        A_aa, A_bb, A_ab, a_pp, a_ap of (1.2).

    Examples
    --------
    >>> pd = printed_derivation()
    >>> sorted(pd.coefficients)
    ['A_aa', 'A_ab', 'A_bb', 'a_ap', 'a_pp']
    """

    y0: sp.Expr
    z0: sp.Expr
    y_b: sp.Expr
    z_b: sp.Expr
    T: sp.Expr
    U: sp.Expr
    eq15: tuple[sp.Expr, sp.Expr, sp.Expr]
    abbrev: dict[str, sp.Expr]
    coefficients: dict[str, sp.Expr]


def _symbols() -> dict[str, Any]:
    D = br.derivation()
    names: dict[str, Any] = dict(D.sym)
    for group in (D.q, D.qd, D.qdd):
        names.update({str(v): v for v in group})
    names["Q"] = D.Q
    return names


@functools.cache
def printed_derivation() -> PrintedDerivation:
    """Parse the printed formulas of §1 in the symbols of the derivation.

    Each entry of :data:`rootstab_lib.papers.golubev2003.DERIVATION_TEXT` is parsed in order,
    with the names defined before it (the abbreviations) substituted.

    Returns
    -------
    PrintedDerivation

    Examples
    --------
    >>> pd = printed_derivation()
    >>> pd.abbrev["c"]
    R**2*(M + m)
    """
    names = _symbols()
    parsed: dict[str, Any] = {}
    for key, text in gp.DERIVATION_TEXT.items():
        rec = PrintedFormula(key, "§1", printed=text, expr=text)
        parsed[key] = parse(rec, {**names, **parsed})
    return PrintedDerivation(
        y0=parsed["y0"], z0=parsed["z0"], y_b=parsed["y_b"], z_b=parsed["z_b"],
        T=parsed["T"], U=parsed["U"],
        eq15=(parsed["eq1.5_1"], parsed["eq1.5_2"], parsed["eq1.5_3"]),
        abbrev={k: parsed[k] for k in ("b", "c", "d", "e", "kappa", "zc")},
        coefficients={k: parsed[k] for k in ("A_aa", "A_bb", "A_ab", "a_pp", "a_ap")})


@functools.cache
def derivation_residuals() -> dict[str, sp.Expr]:
    r"""Derived minus printed, term by term; every entry is exactly 0 (paper correct there).

    Derived: :func:`rootstab_lib.models.balancing_robot.derivation`; printed:
    :func:`printed_derivation`.  Trigonometric polynomials are compared in the normal form of
    :func:`rootstab_lib.models.balancing_robot.reduce_trig` (equal as functions iff identical).

    Keys: ``"(1.1) y0"``, ``"(1.1) z0"``, ``"(1.1) y_b, z_b"``, ``"rolling: board on cylinder"``
    (velocity of the board's material point at the contact minus the cylinder's),
    ``"rolling: cylinder on floor"``, ``"(1.2)-(1.3) T"``, ``"(1.4) U"`` (up to the constant
    :math:`-gm_0R`, dropped by the paper too), ``"(1.5) eq. 1"``, ``"(1.5) eq. 2"``,
    ``"(1.5) eq. 3"``.

    Returns
    -------
    dict
        Step name → residual (sympy; 0 where the printed formula is right).

    Examples
    --------
    >>> all(v == 0 for v in derivation_residuals().values())
    True
    """
    D = br.derivation()
    pr = printed_derivation()
    al, be, _ = D.q
    ad, bd, _ = D.qd
    s = D.sym
    O, P, G = D.points["O'"], D.points["P"], D.points["G"]
    jac = sp.Matrix(D.q)
    qd = sp.Matrix(D.qd)

    def vel(r: sp.Matrix) -> sp.Matrix:
        return r.jacobian(jac) * qd

    def rot(w: sp.Expr, r: sp.Matrix) -> sp.Matrix:
        return sp.Matrix([-w * r[1], w * r[0]])

    Pc = P  # the material points of board and cylinder that coincide with P at this instant
    v_board = vel(O) + rot(ad, Pc - O)
    v_cyl = vel(G) + rot(ad - bd, Pc - G)
    floor = G + sp.Matrix([0, -s["R"]])
    v_floor = vel(G) + rot(ad - bd, floor - G)
    out: dict[str, sp.Expr] = {
        "(1.1) y0": br.reduce_trig(O[0] - pr.y0, al),
        "(1.1) z0": br.reduce_trig(O[1] - pr.z0, al),
        "(1.1) y_b, z_b": br.reduce_trig(
            (D.points["B"][0] - pr.y_b) ** 2 + (D.points["B"][1] - pr.z_b) ** 2, al),
        "rolling: board on cylinder": br.reduce_trig((v_board - v_cyl).dot(v_board - v_cyl), al),
        "rolling: cylinder on floor": br.reduce_trig(v_floor.dot(v_floor), al),
        "(1.2)-(1.3) T": br.reduce_trig(sp.together(D.T - pr.T), al),
        "(1.4) U": sp.simplify(br.reduce_trig(D.U - pr.U, al)),
    }
    for i in range(3):
        out[f"(1.5) eq. {i + 1}"] = br.reduce_trig(sp.together(D.lagrange[i] - pr.eq15[i]), al)
    return out


def _residual(expr: sp.Expr) -> sp.Expr:
    """``sp.simplify(expr)``, with the cheap zero tests (expand, cancel) tried first.

    A residual that expands or cancels to 0 is 0 (both are exact identities of rational
    functions), also after sin x = tan x cos x is substituted (an identity of functions), so
    the result equals ``sp.simplify``'s whenever the difference is such an identity;
    otherwise ``sp.simplify`` decides as before.  This makes :func:`design_residuals` about
    twice as fast.  Cheapest of all, tried first: a rational function of its symbols is mapped
    into sympy's sparse field of rational functions over QQ (exact and canonical, the test of
    :mod:`rootstab_lib.checks.borovoy1990`), where "== 0" is decided at once; an expression
    that is not one (a sine, a surd) goes on to the tests above.
    """
    gens = sorted(sp.sympify(expr).free_symbols, key=str)
    if gens:
        try:
            if sp.field(gens, sp.QQ)[0].from_expr(expr) == 0:
                return sp.Integer(0)
        except (sp.polys.polyerrors.PolynomialError, sp.polys.polyerrors.CoercionFailed,
                ValueError):
            pass
    if sp.expand(expr) == 0 or sp.cancel(sp.together(expr)) == 0:
        return sp.Integer(0)
    sines = {f for f in expr.atoms(sp.sin)}
    if sines:   # sin x = tan x cos x turns a trigonometric identity into a rational one
        e2 = sp.expand_trig(expr).subs({f: sp.tan(f.args[0]) * sp.cos(f.args[0]) for f in sines})
        if sp.cancel(sp.together(e2)) == 0:
            return sp.Integer(0)
    return sp.simplify(expr)


#: The result of :func:`design_residuals` once computed (the steps are derived once).
_DESIGN: dict[str, sp.Expr] = {}


def design_residuals(progress: Callable[[int, int], object] | None = None,
                     ) -> dict[str, sp.Expr]:
    r"""Each design step of the paper re-derived with sympy: name → (derived − printed).

    Every value is exactly 0 where the paper (with the OCR damage repaired) is right.  The steps
    are done in the paper's abbreviations (symbols :math:`b, c, d, e, g, R, a_{\alpha\varphi},
    a_{\varphi\varphi}`, …) so that the whole check runs in a few seconds; the abbreviations
    themselves ((1.3), (2.2), Δ) are checked against the physical parameters in the first
    entries.  The printed *wrong* formulas are separate records of
    :data:`rootstab_lib.papers.golubev2003.FORMULAS` (their residuals are not 0).

    The steps are derived once (a few seconds) and kept; ``progress`` follows them, one step
    per design step: (2.1)–(2.5), (3.1)–(3.10), (4.2)–(4.8), (5.1)–(5.4), (6.3)–(6.4),
    (1.6)–(1.10) and f(γ).

    Parameters
    ----------
    progress : callable, optional
        Called as ``progress(done, total)`` after each step (``total`` = the number of design
        steps); when the steps are already derived, once with ``done = total``.  E.g. the bar
        of :func:`rootstab_lib.viz.progress`.

    Returns
    -------
    dict
        Step name (the keys of the design steps of
        :data:`~rootstab_lib.papers.golubev2003.FORMULAS`) → residual (sympy).

    Raises
    ------
    TypeError
        If ``progress`` is neither callable nor None.

    Examples
    --------
    >>> r = design_residuals()
    >>> len(r) > 30 and all(v == 0 for v in r.values())
    True
    >>> steps = []
    >>> _ = design_residuals(progress=lambda done, total: steps.append((done, total)))
    >>> steps == [(len(r), len(r))]     # derived already: one call, the bar full
    True
    """
    from rootstab_lib.validation import callback

    progress = callback(progress, "progress")
    if not _DESIGN:
        _DESIGN.update(_derive_design_residuals(progress))
    elif progress is not None:
        progress(len(_DESIGN), len(_DESIGN))
    return _DESIGN


def _derive_design_residuals(progress: Callable[[int, int], object] | None,
                             ) -> dict[str, sp.Expr]:
    """The steps of :func:`design_residuals`, derived, reporting each to ``progress``."""
    D = br.derivation()
    s = D.sym
    al, be, ph = D.q
    ad, bd, pd = D.qd
    add, bdd, pdd = D.qdd
    R, g, Jm, Ju, gam = s["R"], s["g"], s["J_m"], s["J_u"], s["gamma"]
    ab_ = printed_derivation().abbrev
    out: dict[str, sp.Expr] = _Steps(progress, len(gp._DESIGN_STEPS))
    zero = {al: 0, be: 0, ad: 0, bd: 0, pd: 0}
    # (2.2): the kinetic matrix at 0
    a_aa, a_ab, a_bb = 4 * ab_["b"] + ab_["d"], 2 * (ab_["b"] + ab_["c"]) + ab_["e"], \
        4 * ab_["c"] + ab_["e"]
    K0 = D.mass.subs(zero)
    out["(2.2) a_aa"] = _residual(K0[0, 0] - a_aa)
    out["(2.2) a_ab"] = _residual(-K0[0, 1] - a_ab)
    out["(2.2) a_bb"] = _residual(K0[1, 1] - a_bb)
    out["(2.2) a_ab = 2 kappa + e"] = _residual(a_ab - 2 * ab_["kappa"] - ab_["e"])
    # (2.1): linearised forces
    Fq = D.forcing.jacobian(sp.Matrix(D.q)).subs(zero)
    Fv = D.forcing.jacobian(sp.Matrix(D.qd)).subs(zero)
    out["(2.1) forces, eq. 1"] = _residual(Fq[0, 0] * al + Fq[0, 1] * be
                                             - g / R * (ab_["b"] * al - ab_["c"] * be))
    out["(2.1) forces, eq. 2"] = _residual(Fq[1, 0] * al + Fq[1, 1] * be + g * ab_["c"] / R * al)
    out["(2.1) no linear velocity terms"] = _residual(Fv.norm() ** 2)
    # Delta printed
    M_, m_, l_, a_, J_, J0, m0 = s["M"], s["m"], s["l"], s["a"], s["J"], s["J_0"], s["m0"]
    Dl = sp.expand(a_aa * a_bb - a_ab ** 2)
    Dp = (4 * R ** 2 * (M_ * m_ * (l_ - a_) ** 2 + (M_ + m_) * (J_ + Jm + Ju))
          + (M_ * a_ ** 2 + m_ * l_ ** 2 + J_ + Jm + Ju) * (J0 + m0 * R ** 2))
    out["§2 Delta"] = _residual(Dl - sp.expand(Dp))
    out["§2 Delta0 = det of the kinetic matrix"] = _residual(
        K0.det(method="berkowitz") - ((Jm + gam ** 2 * Ju) * Dl - (Jm + gam * Ju) ** 2 * a_bb))

    # from here on: the paper's abbreviations as symbols
    b, c, d, e = sp.symbols("b c d e", positive=True)
    aap, app = sp.symbols("a_alpha_phi a_phi_phi", real=True)
    Dsym = sp.Symbol("Delta", positive=True)
    aaa_s, aab_s, abb_s = 4 * b + d, 2 * (b + c) + e, 4 * c + e
    Dexpr = sp.expand(aaa_s * abb_s - aab_s ** 2)
    jj, Dq = sp.symbols("j Delta_q", positive=True)
    # Delta0 as quadratic in gamma (with Delta a symbol: it contains J_m, J_u only through d)
    D0g = (Jm + gam ** 2 * Ju) * Dq - (Jm + gam * Ju) ** 2 * abb_s
    D0p = Ju * (Dq - Ju * abb_s) * gam ** 2 - 2 * Jm * Ju * abb_s * gam + Jm * (Dq - Jm * abb_s)
    out["§2 Delta0 quadratic in gamma"] = sp.expand(D0g - D0p)
    Dp_rest = Dq - (Jm + Ju) * abb_s  # = 4R^2[...J] + (...+J) e, the braces of the paper
    disc = sp.expand((2 * Jm * Ju * abb_s) ** 2
                     - 4 * Ju * (Dq - Ju * abb_s) * Jm * (Dq - Jm * abb_s))
    out["§2 discriminant = 4 x printed D"] = sp.expand(disc - 4 * (-Jm * Ju * Dq * Dp_rest))
    # (2.3)
    lam = sp.Symbol("lambda")
    K = sp.Matrix([[aaa_s, -aab_s, aap], [-aab_s, abb_s, 0], [aap, 0, app]])
    P = g / R * sp.Matrix([[b, -c, 0], [-c, 0, 0], [0, 0, 0]])
    D0s = app * Dexpr - aap ** 2 * abb_s
    p23 = (D0s * lam ** 2 + g * app / R * (2 * c * aab_s - b * abb_s) * lam
           - g ** 2 * c ** 2 * app / R ** 2)
    out["(2.3)"] = sp.expand((K * lam - P).det(method="berkowitz") - lam * p23)
    # (2.4), (2.5)
    x1, x2, ub = sp.symbols("x1 x2 ubar")
    A_, B_, P_ = sp.symbols("add_ bdd_ pdd_")
    sol = sp.solve([aaa_s * A_ - aab_s * B_ + aap * P_ - g / R * (b * x1 - c * x2),
                    -aab_s * A_ + abb_s * B_ + g * c / R * x1,
                    ub - (aap * P_ - g * b / R * x1 + g * c / R * x2)], [A_, B_, P_], dict=True)[0]
    a31 = -g * c * aab_s / (R * Dsym)
    a41 = -g * c * aaa_s / (R * Dsym)
    a51, a52 = g * b / (R * aap), -g * c / (R * aap)
    b3, b4, b5 = -abb_s / Dsym, -aab_s / Dsym, 1 / aap
    onD = {Dsym: Dexpr}
    out["(2.4) alpha_dd"] = _residual(sol[A_] - (a31 * x1 + b3 * ub).subs(onD))
    out["(2.4) beta_dd"] = _residual(sol[B_] - (a41 * x1 + b4 * ub).subs(onD))
    out["(3.1) row 5 (phi_dd)"] = _residual(sol[P_] - (a51 * x1 + a52 * x2 + b5 * ub))
    # (3.1) controllability determinant with the matrix entries as symbols
    s31, s41, s51, s52, t3, t4, t5 = sp.symbols("a31 a41 a51 a52 b3 b4 b5")
    Am = sp.zeros(5, 5)
    Am[0, 2] = Am[1, 3] = 1
    Am[2, 0], Am[3, 0], Am[4, 0], Am[4, 1] = s31, s41, s51, s52
    Bm = sp.Matrix([0, 0, t3, t4, t5])
    Uc = sp.Matrix.hstack(Bm, Am * Bm, Am ** 2 * Bm, Am ** 3 * Bm, Am ** 4 * Bm)
    out["(3.1) det U"] = sp.expand(Uc.det(method="berkowitz")
                                   + t3 ** 2 * s52 * (t3 * s41 - t4 * s31) ** 3)
    out["(3.1) b3 a41 - b4 a31"] = _residual(((b3 * a41 - b4 * a31) - g * c / (R * Dsym))
                                               .subs(onD))
    # (3.4)-(3.6)
    ks = sp.symbols("kappa1:6")
    cp = sp.Poly((lam * sp.eye(5) - Am - Bm * sp.Matrix([ks])).det(method="berkowitz"),
                 lam).all_coeffs()
    on = {s31: a31, s41: a41, s51: a51, s52: a52, t3: b3, t4: b4, t5: b5}
    E = b * e - 2 * c * e - 4 * c ** 2
    c13, c14, c15 = abb_s / Dsym, aab_s / Dsym, -1 / aap
    c20, c34 = g * c * aab_s / (R * Dsym), -g * c / (R * Dsym)
    c35, c55 = g * E / (R * Dsym * aap), g ** 2 * c ** 2 / (R ** 2 * Dsym * aap)
    pr = [c13 * ks[2] + c14 * ks[3] + c15 * ks[4], c13 * ks[0] + c14 * ks[1] + c20,
          c34 * ks[3] + c35 * ks[4], c34 * ks[1], c55 * ks[4]]
    for i in range(5):
        out[f"(3.5)-(3.6) a{i + 1}"] = _residual(sp.expand(cp[i + 1].subs(on) - pr[i]).subs(onD))
    # (3.7)-(3.8)
    As = sp.symbols("a1:6")
    d12, d14 = Dsym / abb_s, R * aab_s * Dsym / (g * c * abb_s)
    d10, d24 = g * c * aab_s / (R * abb_s), R * Dsym / (g * c)
    d35 = R ** 2 * Dsym / (g ** 2 * c ** 2 * abb_s) * (Dsym - E * aab_s / c)
    d45, d55 = E * R ** 2 * Dsym / (g ** 2 * c ** 3), R ** 2 * aap * Dsym / (g ** 2 * c ** 2)
    kp = [d12 * As[1] + d14 * As[3] - d10, -d24 * As[3], d12 * As[0] + d14 * As[2] + d35 * As[4],
          -d24 * As[2] + d45 * As[4], d55 * As[4]]
    subs_k = dict(zip(ks, kp, strict=True))
    for i in range(5):
        out[f"(3.7)-(3.8) a{i + 1} with kappa of (3.7)"] = _residual(
            sp.expand(pr[i].subs(subs_k) - As[i]).subs(onD))
    # (3.10) Vieta
    ls = sp.symbols("lambda1:6")
    vi = sp.Poly(sp.prod([lam - x for x in ls]), lam).all_coeffs()
    for kk in range(1, 6):
        ek = sum(sp.prod(cmb) for cmb in combinations(ls, kk))
        out[f"(3.10) a{kk}"] = sp.expand(vi[kk] - (-1) ** kk * ek)
    # (4.2)
    A4 = (app * Dsym - aap ** 2 * abb_s) / (aap * Dsym)
    B4 = g / R * (b * app / aap - c * aab_s * aap / Dsym)
    C4 = g * c * app / (R * aap)
    third = app * sol[P_] + aap * sol[A_]   # = Q
    out["(4.2)"] = _residual((third - (A4 * ub + B4 * x1 - C4 * x2)).subs(onD))
    out["§4 B - A d10"] = _residual(B4 - A4 * d10
                                       - g * app * (b - c) * (2 * c + e) / (R * aap * abb_s))
    out["§4 k3 = k4 = 0 combination"] = _residual(
        d45 * d14 / d24 + d35 - R ** 2 * Dsym ** 2 / (g ** 2 * c ** 2 * abb_s))
    # (4.6): d45 = 0 <=> z'_c = bar z'_c (physical parameters)
    Eph = ab_["b"] * ab_["e"] - 2 * ab_["c"] * ab_["e"] - 4 * ab_["c"] ** 2
    zcb = R * (1 + 4 * R ** 2 * (M_ + m_) / (J0 + m0 * R ** 2))
    out["(4.6) d45 ∝ z'_c - bar z'_c"] = _residual(
        Eph - R * (M_ + m_) * (J0 + m0 * R ** 2) * (ab_["zc"] - zcb))
    # (4.8): kappa4(chi*lambda_bar) = 0
    chi_s = sp.Symbol("chi", positive=True)
    a3b, a5b = sp.symbols("abar3 abar5", positive=True)
    k4chi = (-d24 * chi_s ** 3 * a3b + d45 * chi_s ** 5 * a5b).subs(
        chi_s, sp.sqrt(d24 * a3b / (d45 * a5b)))
    out["(4.8) chi"] = _residual(k4chi)
    # (5.1)-(5.2)
    c1s, c2s, us = sp.symbols("c1 c2 u")
    Pdd = (c1s * us - c2s * pd - aap * A_) / app
    first = aaa_s * A_ - aab_s * B_ + aap * Pdd - g / R * (b * x1 - c * x2)
    Uexpr = aap * (c2s * pd - c1s * us) / app
    out["(5.1)"] = sp.expand(first - ((aaa_s - aap ** 2 / app) * A_ - aab_s * B_
                                      - g / R * (b * x1 - c * x2) - Uexpr))
    K2 = sp.Matrix([[aaa_s - aap ** 2 / app, -aab_s], [-aab_s, abb_s]])
    P2 = g / R * sp.Matrix([[b, -c], [-c, 0]])
    out["§5 char. eq. of (5.1) = (2.3)/a_phi_phi"] = _residual(
        (K2 * lam - P2).det(method="berkowitz") - p23 / app)
    mu = sp.Symbol("mu")
    v = sp.Matrix([mu * abb_s, mu * aab_s - g * c / R])
    res = (K2 * mu - P2) * v
    # the second component vanishes identically, the first is a multiple of (2.3)
    out["§5 eigenvector, eq. 2"] = sp.expand(res[1])
    out["§5 eigenvector, eq. 1 ∝ (2.3)"] = _residual(
        sp.expand(res[0] * app) - sp.expand(p23.subs(lam, mu)))
    # the unstable principal coordinate eta = v^T K2 q: input coefficient v[0] = mu a_bb
    out["§5 (5.4): input of eta = v^T K2 q is mu a_bb"] = sp.expand(v[0] - mu * abb_s)
    # §6 camera
    d1, d2, d3, h, kk_, y, z = sp.symbols("delta1 delta2 delta3 h k y z")
    z1, z2, y0s, z0s = sp.symbols("z1p z2p y0 z0")
    ratio = ((-sp.sin(al) + d2 * sp.cos(al)) / (sp.cos(al) + d2 * sp.sin(al)))
    out["(6.3) exact = -tan(alpha - atan delta2)"] = _residual(
        sp.expand_trig(ratio + sp.tan(al - sp.atan(d2))))
    out["(6.3) first order"] = _residual(
        sp.series(ratio, d2, 0, 2).removeO() - (-sp.tan(al) + d2 * (1 + sp.tan(al) ** 2)))
    yn = [kk_ * (y0s - zn * sp.sin(al) + d3 * h + d2 * (z0s + zn * sp.cos(al))) for zn in (z1, z2)]
    out["(6.4)"] = _residual((yn[0] * z2 - yn[1] * z1) / (kk_ * (z2 - z1))
                               - (y0s + d3 * h + d2 * z0s))
    # (1.6), (1.8)-(1.10) from the derived second Lagrange equation
    kap = ab_["kappa"]
    eq2 = D.lagrange[1]
    bb_, cc_, ee_ = ab_["b"], ab_["c"], ab_["e"]
    A_bb_a = 2 * cc_ * (1 + sp.cos(al)) + ee_
    rhs16 = (cc_ * be * ((1 + sp.cos(al)) * ad ** 2 + add * sp.sin(al))
             + (2 * cc_ * ad * bd - bb_ * ad ** 2 - g * cc_ / R) * sp.sin(al)
             + (kap * (1 + sp.cos(al)) + ee_) * add)
    out["(1.6)"] = br.reduce_trig(sp.expand(eq2 - (A_bb_a * bdd - rhs16)), al)
    eps = sp.Symbol("epsilon")
    lin = sp.expand(eq2.subs({al: eps * al, ad: eps * ad, add: eps * add}))
    lin1 = sp.series(lin, eps, 0, 2).removeO().subs(eps, 1)
    # keep beta and its derivatives O(1); the first-order part in (alpha, alpha_d, alpha_dd)
    lin1 = sp.expand(lin1.subs({be: 0, bd: 0}))  # beta-terms are O(alpha * beta): 2nd order
    out["(1.8)"] = _residual(lin1 - ((4 * cc_ + ee_) * bdd + g * cc_ / R * al
                                       - (2 * kap + ee_) * add))
    t_, w_, a0, b0, bd0 = sp.symbols("t omega alpha0 beta0 betad0")
    alpha_t = a0 * sp.cos(w_ * t_)
    K19 = (g * cc_ / (R * w_ ** 2) + 2 * kap + ee_) / (4 * cc_ + ee_)
    beta_t = b0 + K19 * (alpha_t - a0) + t_ * bd0
    out["(1.9) solves (1.8)"] = _residual(
        (4 * cc_ + ee_) * beta_t.diff(t_, 2) + g * cc_ / R * alpha_t
        - (2 * kap + ee_) * alpha_t.diff(t_, 2))
    out["(1.10)"] = _residual(beta_t.subs(t_, sp.pi / w_) - b0
                                - (-2 * a0 * K19 + sp.pi * bd0 / w_))
    # f(gamma)
    gg = sp.Symbol("g_", real=True)
    f = (jj + gg) / (jj + gg ** 2)
    num = sp.numer(sp.together(sp.diff(f, gg)))
    out["f(gamma): f' = 0 <=> gamma^2 + 2 j gamma - j = 0"] = sp.expand(
        num + (gg ** 2 + 2 * jj * gg - jj))
    rt = sp.sqrt(jj * (1 + jj))
    for name, root in (("gamma1", -jj - rt), ("gamma2", -jj + rt)):
        out[f"f(gamma): f({name}) = 1/(2 {name})"] = _residual(
            f.subs(gg, root) - 1 / (2 * root))
    return dict(out)


def printed_values() -> dict[str, float]:
    """Every printed number of §7 recomputed with the §7 parameters (g = 9.8).

    Returns
    -------
    dict
        Keys of :data:`rootstab_lib.papers.golubev2003.PRINTED`: μ1, μ2 (roots of (2.3)),
        a_α, a_β by the paper's formula (5.14), the largest tilt of the stabilisable strip,
        χ (4.8) and the two gain sets (4.4).

    Examples
    --------
    >>> round(printed_values()["chi"], 4)
    0.8344
    """
    return dict(_printed_values())


@functools.cache
def _printed_values() -> tuple[tuple[str, float], ...]:
    P = br.RobotParams()
    mu1, mu2 = br.mu_roots(P)
    aa_paper, ab_paper = br.region_coefficients_paper(P)
    chi, _, k1 = br.gains_k4_zero(P, gp.POLES_SET1_BAR)
    k2 = br.voltage_gains(P, gp.POLES_SET2)
    out = {"mu1": mu1, "mu2": mu2, "a_alpha": aa_paper, "a_beta": ab_paper,
           "alpha_range": br.stabilisable_strip(P).max_tilt, "chi": chi}
    out.update({f"set1_k{i + 1}": float(k1[i]) for i in range(5)})
    out.update({f"set2_k{i + 1}": float(k2[i]) for i in range(5)})
    return tuple((k, float(v)) for k, v in out.items())


def _outcome(residual: Any, note: str) -> Outcome:
    return Outcome("verified" if residual == 0 else "misprint", residual=residual, note=note)


@functools.cache
def _misprint_outcomes() -> dict[str, Outcome]:
    """The printed formulas known to be wrong, each against the derivation."""
    D = br.derivation()
    al, be, _ = D.q
    ad, bd, _ = D.qd
    add, bdd, _ = D.qdd
    names = {**_symbols(), **printed_derivation().abbrev, **printed_derivation().coefficients}
    out: dict[str, Outcome] = {}
    # 1°: constant tilt, from rest: the second equation (1.5) gives beta_dd
    eq2 = D.lagrange[1].subs({ad: 0, bd: 0, add: 0})
    bdd_derived = sp.solve(eq2, bdd)[0]
    printed = parse(gp.FORMULAS["1-special-1-printed"], names)
    r = sp.simplify(br.reduce_trig(sp.together(bdd_derived - printed), al))
    out["1-special-1-printed"] = Outcome(
        "verified" if r == 0 else "misprint", computed=bdd_derived, residual=r,
        note="β̈ solved from the derived second equation at α̇ = β̇ = α̈ = 0: "
             "derived + printed = 0 (the sign)" if sp.simplify(bdd_derived + printed) == 0
        else "β̈ solved from the derived second equation at α̇ = β̇ = α̈ = 0")
    # (6.2): the image of the point (-h, y, z) under the small rotation Omega
    d1, d2, d3, h, y, z = sp.symbols("delta1 delta2 delta3 h y z")
    Om = sp.Matrix([[1, -d3, d2], [d3, 1, -d1], [-d2, d1, 1]])
    img = sp.expand(Om * sp.Matrix([-h, y, z]))[1:, 0]
    printed = parse(gp.FORMULAS["6.2-printed"], {"Matrix": sp.Matrix, "delta1": d1,
                                                  "delta2": d2, "delta3": d3, "h": h, "y": y,
                                                  "z": z})
    r = sp.expand(img - printed)
    out["6.2-printed"] = Outcome("verified" if r == sp.zeros(2, 1) else "misprint",
                                 computed=img, residual=r,
                                 note="Ω(−h, y, z)ᵀ, components 2–3, minus the printed (6.2)")
    # (6.3): first order in delta2
    ratio = (-sp.sin(al) + d2 * sp.cos(al)) / (sp.cos(al) + d2 * sp.sin(al))
    first = sp.series(ratio, d2, 0, 2).removeO()
    printed = parse(gp.FORMULAS["6.3-printed"], {"alpha": al, "delta2": d2})
    r = sp.simplify(first - printed)
    out["6.3-printed"] = Outcome("verified" if r == 0 else "misprint", computed=first,
                                 residual=r, note="first-order series in δ2 minus printed")
    return out


@functools.cache
def formula_outcomes() -> dict[str, Outcome]:
    """One outcome per record of :data:`rootstab_lib.papers.golubev2003.FORMULAS`.

    The derivation steps: :func:`derivation_residuals`; the abbreviations (1.3): the outcome
    of T (1.2)–(1.3), through which they are checked; the design steps:
    :func:`design_residuals`; the wrong printed formulas: each against the derivation.

    Returns
    -------
    dict
        Record key → :class:`~rootstab_lib.checks.Outcome`.

    Raises
    ------
    RuntimeError
        If a record has no check.

    Examples
    --------
    >>> formula_outcomes()["(1.5) eq. 2"].verdict
    'verified'
    """
    out: dict[str, Outcome] = {}
    for k, v in derivation_residuals().items():
        out[k] = _outcome(v, "derived − printed")
    t = out["(1.2)-(1.3) T"]
    for k in gp.FORMULAS:
        if k.startswith("(1.3) "):
            out[k] = Outcome(t.verdict, residual=t.residual,
                             note="a definition: checked through T (1.2)–(1.3)")
    for k, v in design_residuals().items():
        out[k] = _outcome(v, "derived − printed")
    out.update(_misprint_outcomes())
    missing = set(gp.FORMULAS) - set(out)
    if missing:
        raise RuntimeError(f"no check for {sorted(missing)}")
    return out
