"""Closed formulas of the class-[n; m] method (Bendrikov & Fonseca Araujo 1971, eqs. (5), (8),
(9), (11)): the degree and the coefficients of the critical-frequency polynomial T(x) and the
critical parameter ρ(x) as ratios of the even/odd parts."""


from __future__ import annotations

import numbers
from typing import Any

import sympy as sp

from rootstab_lib.rootlocus._common import _X, _even_odd, _t_ascending


# --------------------------------------------------------------------------------------------
# symbolic formulas (the paper's eqs. (5), (8), (9), (11); Tables 1-4)
# --------------------------------------------------------------------------------------------
def _check_class(n: Any, m: Any) -> tuple[int, int]:
    for name, v in (("n", n), ("m", m)):
        if isinstance(v, bool) or not isinstance(v, numbers.Integral):
            raise TypeError(f"{name}: must be an integer, got {type(v).__name__}")
    n, m = int(n), int(m)
    if n < 1:
        raise ValueError(f"n: degree of Phi must be >= 1, got {n}")
    if m < 0:
        raise ValueError(f"m: degree of Psi must be >= 0, got {m}")
    if m > n:
        raise ValueError(f"m: class [n; m] needs m <= n, got n={n}, m={m}")
    return n, m


def critical_frequency_degree(n: int, m: int) -> int:
    r"""Degree *f* in :math:`x=\omega^2` of the critical-frequency polynomial of class [n; m].

    The paper's eq. (11): :math:`f = (n+m-2)/2` for even :math:`n+m`, :math:`(n+m-1)/2` for
    odd :math:`n+m`, i.e. :math:`f = \lfloor (n+m-1)/2 \rfloor`.

    Derivation (why it is right): from :math:`\Phi(p)\Psi(-p) - \Phi(-p)\Psi(p) = -2pT(-p^2)`,
    an odd polynomial of degree at most :math:`n+m`.  For odd :math:`n+m` its
    :math:`p^{n+m}` coefficient is :math:`a_0b_0((-1)^m - (-1)^n) = \pm 2a_0b_0 \ne 0`, so
    :math:`\deg T = (n+m-1)/2` always.  For even :math:`n+m` the top term cancels and the
    :math:`p^{n+m-1}` coefficient is :math:`2(-1)^m(a_1b_0 - a_0b_1)`, so
    :math:`c_f = (-1)^{m+f}(a_0b_1 - a_1b_0)` and the degree is :math:`(n+m-2)/2` *unless*
    :math:`a_1/a_0 = b_1/b_0` (for m = n: equal sums of poles and zeros; for m = 0 and even n:
    :math:`a_1 = 0`), when it is lower.  The value returned is the generic degree.

    Parameters
    ----------
    n, m : int
        The class [n; m], :math:`1 \le n`, :math:`0 \le m \le n`.

    Returns
    -------
    int

    Examples
    --------
    >>> critical_frequency_degree(12, 0), critical_frequency_degree(3, 1)
    (5, 1)
    >>> [critical_frequency_degree(k, k) for k in range(1, 5)]  # Table 1, first row: n - 1
    [0, 1, 2, 3]
    """
    n, m = _check_class(n, m)
    return (n + m - 1) // 2


def _symbols(n: int, m: int) -> tuple[list[sp.Symbol], list[sp.Symbol]]:
    return list(sp.symbols(f"a0:{n + 1}")), list(sp.symbols(f"b0:{m + 1}"))


def critical_frequency_coefficients(n: int, m: int) -> tuple[sp.Expr, ...]:
    r"""Coefficients :math:`c_0, \dots, c_f` of :math:`T(x)` for class [n; m], symbolically.

    :math:`T(x) = \sum_{i=0}^f c_i x^i` (the paper's eq. (8)), **ascending**: entry *i* is the
    coefficient of :math:`x^i`, as a sympy expression in the symbols ``a0..an``, ``b0..bm``.
    Derived by expanding :math:`U_a V_b - U_b V_a` (module docstring), not from a printed
    formula (the paper's own is checked against this one in :mod:`rootstab_lib.checks`); the
    closed form is

    .. math:: c_i = (-1)^i \sum_{j=0}^{2i+1} (-1)^j a_{n-j}\, b_{m-2i-1+j}.

    This regenerates the paper's Tables 2-4 (up to the overall sign the tables use) for any
    class.

    Parameters
    ----------
    n, m : int
        The class [n; m].

    Returns
    -------
    tuple of sympy.Expr
        :math:`(c_0, \dots, c_f)`, ``f = critical_frequency_degree(n, m)``.

    Examples
    --------
    >>> critical_frequency_coefficients(3, 1)   # Table 2 [3; 1]: x = (a3b0 - a2b1)/(a1b0 - a0b1)
    (-a2*b1 + a3*b0, a0*b1 - a1*b0)
    >>> critical_frequency_coefficients(3, 0)   # Table 2, [3; 0]: x = a2/a0
    (-a2*b0, a0*b0)
    """
    n, m = _check_class(n, m)
    a, b = _symbols(n, m)
    t = _t_ascending(a, b)
    f = critical_frequency_degree(n, m)
    t = [sp.expand(c) for c in t] + [sp.Integer(0)] * (f + 1 - len(t))
    return tuple(t[: f + 1])


def critical_parameter_ratios(n: int, m: int) -> tuple[sp.Expr, sp.Expr]:
    r"""The two expressions of :math:`-\rho_k` of the paper's eq. (9), in :math:`x = \omega^2`.

    :math:`-\rho_k = U_a(x)/U_b(x) = V_a(x)/V_b(x)`: the real and the imaginary part of
    :math:`\Phi(j\omega) + \rho\Psi(j\omega) = 0` (the second divided by ω).  At a root of
    :math:`T` the two agree wherever both denominators are nonzero.  For m = 0, :math:`V_b
    \equiv 0` and only the first is defined; the second is then returned as ``sympy.zoo``.

    Parameters
    ----------
    n, m : int
        The class [n; m] of the family: degrees of Φ and Ψ, ``n >= m >= 0``, ``n >= 1``.

    Returns
    -------
    tuple of sympy.Expr
        ``(U_a/U_b, V_a/V_b)`` in the symbols ``a0..an``, ``b0..bm`` and ``x``.

    Raises
    ------
    ValueError
        ``n``, ``m`` not a valid class (negative, ``m > n``).
    TypeError
        ``n`` or ``m`` not an integer.

    Examples
    --------
    >>> critical_parameter_ratios(3, 1)
    ((-a1*x + a3)/b1, (-a0*x + a2)/b0)
    """
    n, m = _check_class(n, m)
    a, b = _symbols(n, m)
    Ua, Va = _even_odd(a)
    Ub, Vb = _even_odd(b)

    def ev(c: list[Any]) -> sp.Expr:
        return sp.Add(*[ci * _X**i for i, ci in enumerate(c)])

    second = ev(Va) / ev(Vb) if Vb else sp.zoo
    return ev(Ua) / ev(Ub), second


