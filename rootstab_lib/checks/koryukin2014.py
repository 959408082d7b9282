r"""Checks of every number and formula Koryukin & Voevoda 2014 print.

The records are :mod:`rootstab_lib.papers.koryukin2014`; the mechanism is
:mod:`rootstab_lib.models.three_mass`.  :func:`printed_values` recomputes every printed number
of the worked example (:func:`rootstab_lib.models.three_mass.worked_example`, unit masses and
stiffnesses) and the threshold :math:`t_0` (:func:`rootstab_lib.models.three_mass.threshold_t0`);
:func:`formula_outcomes` compares every printed formula, parsed from its sympy text, with the
derivation (:func:`~rootstab_lib.models.three_mass.symbolic_plant`,
:func:`~rootstab_lib.models.three_mass.quadruple_pair_derivation`) — exactly, with sympy.

Examples
--------
>>> formula_outcomes()["eq7"].verdict
'verified'
>>> round(printed_values()["X"], 4)
0.0232
"""

from __future__ import annotations

from functools import cache
from typing import Any

import sympy as sp

from rootstab_lib.checks import Outcome, parse
from rootstab_lib.papers.koryukin2014 import FORMULAS

__all__ = ["printed_values", "formula_outcomes"]

_V, _M = "verified", "misprint"


@cache
def printed_values() -> dict[str, float]:
    """Recompute every printed number of the paper (record key → value).

    Returns
    -------
    dict
        Keys of :data:`rootstab_lib.papers.koryukin2014.PRINTED`.  Polynomial coefficients are
        in the paper's normalisation (``e2`` at t = 6/25, (17), the degree-10 polynomial of
        item 4.6, F(S) of item 4.14, f(s) of item 4.19).

    Examples
    --------
    >>> v = printed_values()
    >>> v["a"], v["b"]
    (5.0, 6.0)
    """
    from rootstab_lib.models import three_mass as tm

    ex = tm.worked_example([1, 1, 1], [1, 1, 1])
    out: dict[str, float] = {"a": float(ex.a), "b": float(ex.b), "t": float(ex.t),
                             "t0": float(tm.threshold_t0(30))}
    qc, c = ex.e2_t
    out.update({f"e2_q{k}": float(v) for k, v in zip(range(5, -1, -1), qc, strict=True)})
    out.update({f"e2_{k}": float(v) for k, v in zip(range(6, -1, -1), c, strict=True)})
    factor, num, den = ex.q17
    out["q17_factor"] = float(factor)
    out.update({f"q17_num{k}": float(v) for k, v in zip(range(6, -1, -1), num, strict=True)})
    out.update({f"q17_den{k}": float(v) for k, v in zip(range(5, -1, -1), den, strict=True)})
    out.update({f"P10_{k}": float(v) for k, v in zip(range(10, -1, -1), ex.P10, strict=True)})
    out.update({f"root{i}": float(v) for i, v in enumerate(ex.real_roots, 1)})
    for key in ("X", "q", "y", "x", "z", "sqrt_a", "x_s", "y_s", "z_s"):
        out[key] = float(getattr(ex, key))
    out.update({f"C{k}": float(ex.F[9 - k]) for k in range(8, -1, -1)})
    out.update({f"K{k}": float(ex.f[9 - k]) for k in range(8, -1, -1)})
    b3, b2, b1, b0 = ex.controller_num
    _, c2, c1, c0 = ex.controller_den
    out.update(b0=float(b0), b1=float(b1), b2=float(b2), b3=float(b3), c0=float(c0),
               c1=float(c1), c2=float(c2))
    return out


def _zero(e: Any) -> bool:
    return sp.simplify(sp.expand(e)) == 0


def _identity(mine: Any, printed: Any, note: str) -> Outcome:
    r = sp.expand(mine - printed)
    if r != 0:
        r = sp.simplify(r)
    return Outcome(_V if r == 0 else _M, computed=mine, residual=r, note=note)


@cache
def formula_outcomes() -> dict[str, Outcome]:  # noqa: C901 - one check per formula
    """Compare every printed formula with the derivation (sympy, exact).

    Each record's ``expr`` is parsed in the paper's notation (:func:`rootstab_lib.checks.parse`)
    and subtracted from the derived expression; a zero residual is ``"verified"``.  The links
    (5) are equations, compared up to sign.

    Returns
    -------
    dict
        Record key of :data:`rootstab_lib.papers.koryukin2014.FORMULAS` →
        :class:`~rootstab_lib.checks.Outcome`.

    Raises
    ------
    RuntimeError
        If a record has no check.

    Examples
    --------
    >>> o = formula_outcomes()
    >>> o["link1_normalised_printed"].verdict, o["link2_normalised_printed"].verdict
    ('misprint', 'verified')
    """
    from rootstab_lib.models import three_mass as tm

    sym = tm.symbolic_plant()
    s, P = sym.s, sym.p
    a, b = sym.a_sym, sym.b_sym
    C = sym.C_sym
    loc: dict[str, Any] = {str(v): v for v in (*P, *sym.b_coeffs, *sym.c_coeffs,
                                                 *sym.K_sym, sym.n1, s)}
    loc.update(a=a, b=b, T=1 - b / a**2, **{f"C{i}": C[i] for i in range(9)})
    out: dict[str, Outcome] = {}

    def pf(key: str, symbols: dict[str, Any] = loc) -> Any:
        return parse(FORMULAS[key], symbols)

    # (2): the plant x3/u1 = p2 p0 n1 / (s^6 + a s^4 + b s^2 + p0 p2 p1)
    D = sp.Poly(sp.expand(sym.D), s)
    sub = sym.p_of_mk
    p_loc = {f"p{i}": P[i] for i in range(5)}
    for key, power in (("plant_a", 4), ("plant_b", 2)):
        out[key] = _identity(D.coeff_monomial(s**power), pf(key, p_loc).subs(sub),
                             f"coefficient of s^{power} of the derived denominator of x3/u1")
    out["eq5_f"] = _identity(sym.f, pf("eq5_f"), "f = D_ob D_c + N_ob N_c, expanded")
    for name in ("b0", "b1", "b2", "b3", "c0", "c1", "c2"):
        out[f"eq5_{name}"] = _identity(sym.controller[loc[name]], pf(f"eq5_{name}"),
                                       f"{name} solved from the coefficients of f = K(s)")
    for key, mine in zip(("link1", "link2"), sym.links, strict=True):
        printed = pf(key)
        ok = _zero(mine - printed) or _zero(mine + printed)
        out[key] = Outcome(_V if ok else _M, computed=mine,
                           residual=0 if ok else sp.simplify(mine - printed),
                           note="the link equation of (5), up to sign")
    out["link1_normalised_printed"] = _identity(sym.links_C[0], pf("link1_normalised_printed"),
                                                "first link divided by a², in the C_i")
    out["link2_normalised_printed"] = _identity(sym.links_C[1], pf("link2_normalised_printed"),
                                                "second link divided by a^(5/2), in the C_i")
    out["link1_6"] = _identity(sym.links_C[0], pf("link1_6"), "first link in the C_i")
    out["link2_6"] = _identity(sym.links_C[1], pf("link2_6"), "second link in the C_i")
    # (7)-(16), items 4.1-4.2
    der = tm.quadruple_pair_derivation()
    _, x, q, z, t, X = der.symbols
    loc4 = {"x": x, "q": q, "z": z, "t": t, "X": X}
    for key, mine, note in (
            ("eq7", der.eq7, "first link of (6) with a quadruple pair and the ninth root z"),
            ("eq8", der.eq8, "second link of (6)"),
            ("eq9", der.eq9, "z solved from (7)"),
            ("eq10", der.eq10, "determinant of (7)–(8) in (z, 1)"),
            ("eq11", der.O, "(10) with x = −√X"),
            ("h1", der.h1, "h1 of (12)"), ("g1", der.g1, "g1 of (12)"),
            ("eq14_x", der.g2_x, "z − x = −g2/(8x h1): numerator g2 in x"),
            ("eq14", der.g2, "g2 in X"), ("eq15", der.g2, "g2 in X (repeated as (15))"),
            ("eq16", der.Oq, "(1/8) ∂O/∂q"),
            ("r1", der.r1, "r1 = rem(O, O_q) in q")):
        out[key] = _identity(mine, pf(key, loc4), note)
    o12 = _identity(der.O, pf("eq12_lhs", loc4) - pf("eq12_rhs", loc4),
                    "O = left side − right side of (12) (complete square in t)")
    out["eq12_lhs"] = out["eq12_rhs"] = o12
    o42 = _identity(der.e, pf("e_factor", loc4) * pf("e2", loc4),
                    "e = rem(O_q, r1) = 48X/(…)² · e2")
    out["e_factor"] = out["e2"] = o42
    missing = set(FORMULAS) - set(out)
    if missing:
        raise RuntimeError(f"no check for {sorted(missing)}")
    return out
