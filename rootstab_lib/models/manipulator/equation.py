"""The characteristic equation (1.7)–(1.8) of Borovoy 1990 (§1): coefficients and derivation.
"""

from __future__ import annotations

import math
import numbers
from fractions import Fraction
from functools import lru_cache
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.models.manipulator.params import Plant, _all_exact, _check_real, _plant

__all__ = [
    "ab_coefficients",
    "check_gammas",
    "phi_psi",
    "characteristic_coefficients",
    "derive_characteristic_equation",
]



# --------------------------------------------------------------------------------------------
# characteristic polynomial
# --------------------------------------------------------------------------------------------
def ab_coefficients(pl: Plant, g1: Any, g2: Any, g3: Any) -> tuple[Any, ...]:
    """a1, a2, a3, b1, b2, b3 of (1.8) (exact Fractions for exact input; numpy otherwise)."""
    if _all_exact(pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau, g1, g2, g3):
        J1, J2, s, b, t = (Fraction(v) for v in (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau))
        g1, g2, g3 = Fraction(g1), Fraction(g2), Fraction(g3)
    else:
        J1, J2, s, b, t = (float(v) for v in (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau))
        g1, g2, g3 = (np.asarray(g, dtype=float) for g in (g1, g2, g3))
    a1 = s / J2 + 1 / t
    a2 = b * g1 / (J2 * t)
    a3 = b * g2 / (J2 * t)
    b1 = s / J1 + 1 / t
    b2 = b * g1 / (J1 * t)
    b3 = b * g2 / (J1 * t * (1 + g3))
    return a1, a2, a3, b1, b2, b3


def check_gammas(g1: Any, g2: Any, g3: Any) -> None:
    for n, v in (("gamma1", g1), ("gamma2", g2), ("gamma3", g3)):
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            raise TypeError(f"{n}: must be a real number, got {type(v).__name__}")
        if isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"{n}: must be finite, got {v!r}")
    if not g3 > 0:
        raise ValueError(f"gamma3: must be > 0 (gamma3 = kappa3 > 0, condition (1.3)), got {g3!r}")


def phi_psi(params: Any, gamma1: float, gamma2: float, gamma3: float
            ) -> tuple[list[Any], list[Any]]:
    r"""Coefficients of :math:`\Phi_5` and :math:`\Psi_3` of eq. (1.8), highest power first.

    Returns ``([1, a1, a2, a3, 0, 0], [1, b1, b2, b3])``; exact Fractions if every input is
    exact.  The two trailing zeros of :math:`\Phi_5` are its factor :math:`\lambda^2`: at
    :math:`\nu = 0` the end effector is a free mass.

    >>> phi, psi = phi_psi(Plant(2, 1, 1, 1, 1), 1, 1, 1)
    >>> [str(c) for c in phi], [str(c) for c in psi]
    (['1', '2', '1', '1', '0', '0'], ['1', '3/2', '1/2', '1/4'])
    """
    pl = _plant(params)
    check_gammas(gamma1, gamma2, gamma3)
    a1, a2, a3, b1, b2, b3 = ab_coefficients(pl, gamma1, gamma2, gamma3)
    conv = (lambda v: v) if isinstance(a1, Fraction) else float
    return [1, conv(a1), conv(a2), conv(a3), 0, 0], [1, conv(b1), conv(b2), conv(b3)]


def characteristic_coefficients(params: Any, gamma1: float, gamma2: float, gamma3: float,
                                K: float) -> list[Any]:
    r"""Coefficients of :math:`\Phi_5 + K\Psi_3` (eq. (1.7)), highest power first.

    >>> characteristic_coefficients(Plant(2, 1, 1, 1, 1), 1, 1, 1, 4)
    [1, Fraction(2, 1), Fraction(5, 1), Fraction(7, 1), Fraction(2, 1), Fraction(1, 1)]
    """
    _check_real("K", K, positive=False)
    phi, psi = phi_psi(params, gamma1, gamma2, gamma3)
    return [phi[0], phi[1]] + [phi[i + 2] + K * psi[i] for i in range(4)]


@lru_cache(maxsize=1)
def derive_characteristic_equation() -> dict[str, Any]:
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

    The result is cached (sympy objects are immutable; do not modify the dict).

    Returns
    -------
    dict
        sympy objects: ``symbols``, ``F``, ``rod``, ``stationary``, ``matrix``, ``det``,
        ``leading``, ``charpoly``, ``paper``, ``residual``, ``K``, ``Phi5``, ``Psi3``.

    Examples
    --------
    >>> d = derive_characteristic_equation()
    >>> d["residual"]
    0
    >>> sp.factor(d["Phi5"].subs(d["symbols"]["lambda"], 0))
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
    return {
        "symbols": {"t": t, "M": M, "m": m, "J": J, "rho": rho, "theta": th, "c1": c1, "c2": c2,
                    "tau": tau, "k": k, "nu": nu, "kappa1": k1, "kappa2": k2, "kappa3": k3,
                    "lambda": lam, "V": V, "varepsilon_*": es},
        "F": Fsol, "rod": sp.Eq(0, rod), "stationary": stat, "matrix": mat, "det": det,
        "leading": lead, "charpoly": charpoly, "paper": paper, "residual": residual, "K": K,
        "Phi5": Phi5, "Psi3": Psi3, "J1": J1, "J2": J2, "sigma": sigma, "beta": beta,
    }


