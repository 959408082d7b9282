"""The paper's worked example, items 2–4.21 (Koryukin & Voevoda 2014, "Пример вычислений").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.models.three_mass.oval import _F_coeffs
from rootstab_lib.models.three_mass.plant import ThreeMassPlant, _check_triple, recover_controller
from rootstab_lib.models.three_mass.symbolic import quadruple_pair_derivation

__all__ = [
    "WorkedExample",
    "worked_example",
]


@dataclass(frozen=True)
class WorkedExample:
    """The paper's worked example, item by item (:func:`worked_example`).

    Parameters
    ----------
    plant : ThreeMassPlant
        The plant.
    p, a, b, t : sympy numbers
        Item 2 (exact rationals for rational input).
    e2_t : tuple of list
        e2(q) at this t (item 4.4): ``(coeffs of q·X^k, coeffs of X^k)``, highest first.
    q17 : tuple
        (17): ``(factor, numerator, denominator)`` scaled as the paper does.
    P10, P10_removed, r1_of_qX_numerator : list, sympy.Poly, sympy.Poly
        Item 4.6: the degree-10 polynomial (integer, primitive), the removed square factor,
        and :math:`A^2 r_1(-B/A)` before the division.
    real_roots : list of float
        Its real roots (item 4.7).
    X, q, x, y, z : float
        Items 4.8–4.13.
    F : ndarray
        Item 4.14, :math:`F(S)` highest first.
    sqrt_a, x_s, y_s, z_s : float
        Items 4.15–4.17.
    f : ndarray
        Item 4.19, ``[1, K8, ..., K0]``.
    controller_num, controller_den : ndarray
        Items 4.20–4.21.

    Examples
    --------
    >>> from dataclasses import fields
    >>> [f.name for f in fields(WorkedExample)][:5]
    ['plant', 'p', 'a', 'b', 't']
    """

    plant: Any
    p: Any
    a: Any
    b: Any
    t: Any
    e2_t: Any
    q17: Any
    P10: Any
    P10_removed: Any
    r1_of_qX_numerator: Any
    real_roots: Any
    X: Any
    q: Any
    x: Any
    y: Any
    z: Any
    F: Any
    sqrt_a: Any
    x_s: Any
    y_s: Any
    z_s: Any
    f: Any
    controller_num: Any
    controller_den: Any



def worked_example(masses: Sequence[Any] = (1, 1, 1), stiffnesses: Sequence[Any] = (1, 1, 1)
                   ) -> WorkedExample:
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

    Parameters
    ----------
    masses, stiffnesses : sequence of 3 positive numbers
        Rational input gives exact t (sympy).

    Returns
    -------
    WorkedExample
        Every item of the example.

    Raises
    ------
    ValueError
        If t <= t0 (case 1: the example's procedure does not apply) or the input is invalid.

    Examples
    --------
    >>> ex = worked_example()
    >>> ex.t, [round(r, 4) for r in ex.real_roots]
    (6/25, [-2.1959, -0.1388, 0.007, 0.0232])
    """
    import mpmath as mp

    _check_triple(masses, "masses")  # validation up front (exact values are kept below)
    _check_triple(stiffnesses, "stiffnesses")
    plant = ThreeMassPlant([float(m) for m in masses], [float(k) for k in stiffnesses])
    ms = [sp.nsimplify(m) for m in masses]
    ks = [sp.nsimplify(k) for k in stiffnesses]
    n = [1 / m for m in ms]
    p = (n[1] * ks[1], n[0] * ks[0], n[2] * ks[2], n[1] * ks[2], n[0] * ks[1])
    a = sum(p)
    b = p[0] * p[1] + p[0] * p[2] + p[2] * p[4] + p[3] * p[1] + p[3] * p[4] + p[2] * p[1]
    tv = sp.nsimplify(b / a**2)
    d = quadruple_pair_derivation()
    _, _, q, _, t, X = d.symbols
    e2t = sp.expand(d.e2.subs(t, tv))
    A = sp.Poly(e2t.coeff(q, 1), X)
    B = sp.Poly(e2t.coeff(q, 0), X)
    sc = sp.Integer(49) / A.coeff_monomial(1)
    q17 = (sp.Rational(-1, 50), [c * sc * 50 for c in B.all_coeffs()],
           [c * sc for c in A.all_coeffs()])
    r1p = sp.Poly(d.r1.subs(t, tv), q)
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
    return WorkedExample(
        plant=plant, p=p, a=a, b=b, t=tv,
        e2_t=([float(c) for c in A.all_coeffs()], [float(c) for c in B.all_coeffs()]),
        q17=(float(q17[0]), [float(c) for c in q17[1]], [float(c) for c in q17[2]]),
        P10=[int(c) for c in P10.all_coeffs()], P10_removed=lead_p**2,
        r1_of_qX_numerator=num, real_roots=real_roots,
        X=Xf, q=qf, x=x, y=y, z=z, F=F, sqrt_a=float(ra),
        x_s=float(ra * xm), y_s=float(ra * ym), z_s=float(ra * zm),
        f=f, controller_num=num_c, controller_den=den_c,
    )


