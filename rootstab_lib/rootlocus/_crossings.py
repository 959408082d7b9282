r"""The two paths (exact sympy, float numpy) of :meth:`RootLocus.critical_points`.

Private: the points where a root of :math:`\Phi + \rho\Psi` crosses the imaginary axis, by
eqs. (6)-(9) of Bendrikov & Fonseca Araujo 1971; the method's docstring says why they are
complete.  The functions take the :class:`~rootstab_lib.rootlocus.RootLocus` and use its cache.
"""

from __future__ import annotations

from typing import Any

import mpmath
import numpy as np
import sympy as sp

from rootstab_lib.rootlocus._common import (
    _DPS,
    _X,
    _Y,
    _even_odd,
    _identify,
    _mp,
    _t_ascending,
)
from rootstab_lib.rootlocus.results import CriticalPoint


def critical_exact(rl: Any) -> list[CriticalPoint]:
    """Exact critical points of the family ``rl`` (see :meth:`RootLocus.critical_points`)."""
    a, b = rl._a, rl._b
    n, m = rl.degrees
    pts: list[CriticalPoint] = []
    numeric: dict[Any, mpmath.mpf] = rl._cache.setdefault("numeric", {})
    if b[-1] != 0:
        r0 = -a[-1] / b[-1]
        pts.append(CriticalPoint(0.0, float(r0), sp.Integer(0), r0))
    t = _t_ascending(a, b)
    if not t:
        raise ValueError(
            "phi, psi: T(x) vanishes identically (Phi/Psi is an even function of p); the "
            "crossings of the imaginary axis form a continuum"
        )
    T = sp.Poly(t[::-1], _X, domain=sp.QQ)
    Ua, Va = _even_odd(a)
    Ub, Vb = _even_odd(b)
    PUa, PVa, PUb, PVb = (
        sp.Poly(c[::-1] if c else [0], _X, domain=sp.QQ) for c in (Ua, Va, Ub, Vb)
    )
    for q, _mult in T.factor_list()[1]:
        if q.degree() < 1 or q.count_roots(0, None) - (1 if q.eval(0) == 0 else 0) == 0:
            continue
        if not PUb.rem(q).is_zero:
            A, B = PUa, PUb
        elif not PVb.rem(q).is_zero:
            A, B = PVa, PVb
        else:  # Ψ(jω) = 0 on the roots of q: no finite ρ (or a root common to all ρ,
            continue  # see fixed_axis_frequencies)
        xs = [r for r in q.real_roots() if r.is_positive]
        if not xs:
            continue
        if q.degree() == 1:
            for r in xs:
                rho = -A.eval(r) / B.eval(r)
                pts.append(CriticalPoint(float(mpmath.sqrt(mpmath.mpf(r.p) / r.q)), float(rho),
                                         sp.sqrt(r), rho))
            continue
        # minimal polynomial of rho = -A(x)/B(x) over the roots x of q
        R = sp.Poly(sp.resultant(q.as_expr(), A.as_expr() + _Y * B.as_expr(), _X), _Y)
        M = sp.Poly(sp.sqf_part(R), _Y)
        if M.degree() == 1:
            rho_vals = [(-M.nth(0) / M.nth(1), None)]
        else:
            mroots = M.real_roots()
            rho_vals = [(c, mpmath.mpf(str(sp.N(c, 20)))) for c in mroots]
        with mpmath.workdps(_DPS):
            for r in xs:
                xv = mpmath.mpf(str(sp.N(r, _DPS)))
                Av = mpmath.polyval([_mp(c) for c in A.all_coeffs()], xv)
                Bv = mpmath.polyval([_mp(c) for c in B.all_coeffs()], xv)
                rv = -Av / Bv
                rho_exact = rho_vals[0][0] if len(rho_vals) == 1 else _identify(rho_vals, rv)
                numeric[rho_exact] = rv
                # a rational ρ (0 included: Φ(jω) = 0) is converted exactly; the 60-digit
                # value of an exact 0 is ~1e-62, not 0
                rho_f = float(rho_exact) if rho_exact.is_Rational else float(rv)
                pts.append(
                    CriticalPoint(float(mpmath.sqrt(xv)), rho_f, sp.sqrt(r), rho_exact)
                )
    pts.sort(key=lambda pt: pt.omega)
    return pts


def uv_float(rl: Any) -> tuple[np.ndarray, ...]:
    """Ascending float coefficients of U_a, V_a, U_b, V_b (module docstring), cached."""
    if "uv" not in rl._cache:

        def uv(c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            r = c[::-1]  # ascending powers of p
            u = r[0::2].copy()
            u[1::2] *= -1
            v = r[1::2].copy()
            v[1::2] *= -1
            return u, (v if v.size else np.zeros(1))

        rl._cache["uv"] = (*uv(rl._af), *uv(rl._bf))
    return rl._cache["uv"]


def t_float(rl: Any) -> np.ndarray:
    """Ascending float coefficients of T (from the exact T if the family is exact)."""
    if rl._exact:
        return np.array([float(v) for v in _t_ascending(rl._a, rl._b)], dtype=float)
    Ua, Va, Ub, Vb = uv_float(rl)
    t1, t2 = np.convolve(Ua, Vb), np.convolve(Ub, Va)
    L = max(t1.size, t2.size)
    t = np.zeros(L)
    t[: t1.size] += t1
    t[: t2.size] -= t2
    nz = np.nonzero(t)[0]
    return t[: nz[-1] + 1] if nz.size else t[:0]


def critical_float(rl: Any) -> list[CriticalPoint]:
    """Float critical points of the family ``rl`` (see :meth:`RootLocus.critical_points`)."""
    a, b = rl._af, rl._bf
    pts: list[CriticalPoint] = []
    if b[-1] != 0:
        pts.append(CriticalPoint(0.0, float(-a[-1] / b[-1]) + 0.0))
    t = t_float(rl)
    if t.size == 0:
        raise ValueError(
            "phi, psi: T(x) vanishes identically (Phi/Psi is an even function of p); the "
            "crossings of the imaginary axis form a continuum"
        )
    if t.size < 2:
        return pts
    f = t.size - 1
    comp = np.zeros((f, f))
    comp[0, :] = -t[-2::-1] / t[-1]
    comp[np.arange(1, f), np.arange(f - 1)] = 1.0
    z = np.linalg.eigvals(comp)
    x = z.real[(np.abs(z.imag) <= 1e-7 * np.abs(z)) & (z.real > 0)]
    if not x.size:
        return pts
    Ua, Va, Ub, Vb = uv_float(rl)
    K = max(t.size, Ua.size, Va.size, Ub.size, Vb.size)
    # one Newton step on T polishes the eigenvalue roots (quadratic convergence)
    P = x[:, None] ** np.arange(K)
    dt = t[1:] * np.arange(1, t.size)
    with np.errstate(divide="ignore", invalid="ignore"):
        xn = x - (P[:, : t.size] @ t) / (P[:, : dt.size] @ dt)
    x = np.where((xn > 0) & np.isfinite(xn), xn, x)
    x.sort()
    # a double root of T (a tangency) comes out as two nearly equal roots
    x = x[np.concatenate(([True], np.diff(x) > 1e-9 * x[1:]))]
    P = x[:, None] ** np.arange(K)
    w = np.sqrt(x)
    ua, va = P[:, : Ua.size] @ Ua, P[:, : Va.size] @ Va
    ub, vb = P[:, : Ub.size] @ Ub, P[:, : Vb.size] @ Vb
    psi2 = ub * ub + x * vb * vb  # |Ψ(jω)|²
    sa = P[:, : Ua.size] @ np.abs(Ua) + w * (P[:, : Va.size] @ np.abs(Va))
    sb = P[:, : Ub.size] @ np.abs(Ub) + w * (P[:, : Vb.size] @ np.abs(Vb))
    phi_abs = np.sqrt(ua * ua + x * va * va)
    psi_abs = np.sqrt(psi2)
    ok = psi_abs > 1e-13 * sb
    # Φ(jω) ≈ Ψ(jω) ≈ 0: a root common to the whole family (a double root of T,
    # found only to ~sqrt(eps)); it belongs to no particular ρ
    ok &= ~((psi_abs <= 1e-6 * sb) & (phi_abs <= 1e-6 * sa))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        rho = -(ua * ub + x * va * vb) / psi2  # −Re(Φ conj Ψ)/|Ψ|²
        # safety net: F(jω) must vanish to rounding (real and imaginary part)
        resid = np.hypot(ua + rho * ub, w * (va + rho * vb))
        ok &= np.isfinite(rho) & (resid <= 1e-8 * (sa + np.abs(rho) * sb))
    pts.extend(
        CriticalPoint(wi, ri)
        for wi, ri, oi in zip(w.tolist(), rho.tolist(), ok.tolist(), strict=True)
        if oi
    )
    return pts
