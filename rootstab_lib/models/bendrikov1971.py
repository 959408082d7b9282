r"""Bendrikov & Fonseca Araujo (1971): the example systems and the printed formulas, as data.

The paper studies the characteristic equation of class :math:`[n; m]` (its eq. (1))

.. math:: F(p) = \Phi_n(p) + \rho\,\Psi_m(p) = 0,\qquad
          \Phi_n = a_0p^n + \dots + a_n,\quad \Psi_m = b_0p^m + \dots + b_m .

On the imaginary axis, :math:`p = j\omega`, :math:`x = \omega^2`, write
:math:`\Phi(j\omega) = U_\Phi(x) + j\omega V_\Phi(x)` with
:math:`U_\Phi = a_n - a_{n-2}x + a_{n-4}x^2 - \dots`,
:math:`V_\Phi = a_{n-1} - a_{n-3}x + \dots` (and the same for :math:`\Psi`).  A root sits at
:math:`j\omega` iff :math:`U_\Phi + \rho U_\Psi = 0` and :math:`V_\Phi + \rho V_\Psi = 0`
(for :math:`\omega \ne 0`), i.e. iff :math:`-\rho = U_\Phi/U_\Psi = V_\Phi/V_\Psi`
(the paper's (6)) and the eliminant vanishes:

.. math:: T(x) = U_\Phi V_\Psi - U_\Psi V_\Phi = \sum_{i=0}^{f} c_i x^i = 0

(the paper's (5), (8)).  This module holds

* :data:`SYSTEMS` — the paper's worked examples, built from factored forms (the expanded
  coefficients are *computed*, then compared with the printed ones: for the [3; 1] systems the
  paper prints only the expanded form, so the factored form is checked against it);
* the derivation the printed formulas are checked against: :func:`jomega_parts`,
  :func:`derived_T_coeffs` (the generic eliminant of :mod:`rootstab_lib.rootlocus`),
  :func:`corrected_ci` (eq. (9) corrected), :func:`eliminant_degree`,
  :func:`asymptote_pairs_h`, :func:`printed_degree_f`, :func:`printed_h`, and every printed
  number recomputed (:func:`reproduce_printed`).  What the paper prints (Tables 2–4 as
  printed, eq. (9) as printed) is data in :mod:`rootstab_lib.papers.bendrikov1971`; the
  comparisons are in :mod:`rootstab_lib.checks.bendrikov1971`;

The chapter's widget frames are in :mod:`rootstab_lib.chapters.ch1_root_trajectories`.

Examples
--------
>>> SYSTEMS["ex31e"].phi, SYSTEMS["ex31e"].psi
((1, 3, 2, 0), (1, 5))
>>> corrected_ci(2, 1, 0)          # eq. (9) corrected, class [2; 1]
-a1*b1 + a2*b0
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import sympy as sp

from rootstab_lib.validation import integer

__all__ = [
    "ExampleSystem",
    "SYSTEMS",
    "system",
    "root_locus",
    "coefficient_symbols",
    "X",
    "W",
    "corrected_ci",
    "printed_degree_f",
    "printed_h",
    "jomega_parts",
    "derived_T_coeffs",
    "eliminant_degree",
    "asymptote_pairs_h",
    "reproduce_printed",
]

P = sp.Symbol("p")
#: x = ω² (the paper's variable of T).
X = sp.Symbol("x")
#: ω (the printed ρ_k formulas are written in ω_k).
W = sp.Symbol("w")
_A = sp.symbols("a0:9")
_B = sp.symbols("b0:9")


# ------------------------------------------------------------------------------------------
# The worked examples
# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ExampleSystem:
    """One worked example of the paper: F(p) = Φ(p) + ρΨ(p) (eq. (1) of Bendrikov 1971).

    ``phi``/``psi`` are exact coefficients (ints or Fractions, highest power first) obtained by
    expanding ``phi_factored``/``psi_factored`` (sympy strings in ``p``, the form the paper
    writes the system in).

    Parameters
    ----------
    key : str
        Key of the example (``"ex31e"``), as in :mod:`rootstab_lib.papers.bendrikov1971`.
    label : str
        Short label for tables and widgets.
    where : str
        Where the paper gives the example (``"[3;1] case д), Fig. 1"``).
    phi_factored : str
        Φ(p) as the paper writes it, sympy text in ``p`` (``"p*(p+1)*(p+2)"``).
    psi_factored : str
        Ψ(p) as the paper writes it, sympy text in ``p``.

    Attributes
    ----------
    phi, psi : tuple of int or Fraction
        The expanded coefficients of Φ and Ψ, highest power first (computed, exact).

    Examples
    --------
    >>> s = ExampleSystem("k", "label", "here", "p*(p+1)", "p+1/2")
    >>> s.phi, s.psi, s.cls
    ((1, 1, 0), (1, Fraction(1, 2)), (2, 1))
    """

    key: str
    label: str
    where: str
    phi_factored: str
    psi_factored: str
    phi: tuple[Any, ...] = field(init=False)
    psi: tuple[Any, ...] = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "phi", _expand(self.phi_factored))
        object.__setattr__(self, "psi", _expand(self.psi_factored))

    @property
    def cls(self) -> tuple[int, int]:
        """The class [n; m]."""
        return len(self.phi) - 1, len(self.psi) - 1

    def latex(self) -> str:
        r"""F(p) as the paper writes it (factored), in LaTeX.

        Returns
        -------
        str
            LaTeX of ``Φ(p) + ρ(Ψ(p))`` with Φ, Ψ in the paper's factored form.

        Examples
        --------
        >>> print(SYSTEMS["ex31e"].latex())
        p \left(p + 1\right) \left(p + 2\right) + \rho\left(p + 5\right)
        """
        phi = sp.latex(sp.sympify(self.phi_factored, locals={"p": P}, rational=True))
        psi = sp.latex(sp.sympify(self.psi_factored, locals={"p": P}, rational=True))
        return rf"{phi} + \rho\left({psi}\right)"


def _exact(c: Any) -> int | Fraction:
    c = sp.nsimplify(c, rational=True)
    if c.q == 1:
        return int(c.p)
    return Fraction(int(c.p), int(c.q))


def _expand(expr: str) -> tuple[Any, ...]:
    e = sp.sympify(expr, locals={"p": P}, rational=True)
    return tuple(_exact(c) for c in sp.Poly(sp.expand(e), P).all_coeffs())


_FACT12 = "*".join(f"(p+{k})" for k in range(1, 12))

#: The paper's worked examples (keys as in :mod:`rootstab_lib.papers.bendrikov1971`).
SYSTEMS: dict[str, ExampleSystem] = {s.key: s for s in [
    ExampleSystem("ex31a", "а) [3;1], zero at 0", "[3;1] case а), Fig. 1",
                  "(p+1)*(p+2)*(p+3)", "p"),
    ExampleSystem("ex31b", "б) [3;1], zero at −1", "[3;1] case б), Fig. 1",
                  "p*(p+2)*(p+3)", "p+1"),
    ExampleSystem("ex31c", "в) [3;1], zero at −2", "[3;1] case в), Fig. 1",
                  "p*(p+1)*(p+3)", "p+2"),
    ExampleSystem("ex31d", "г) [3;1], zero at −3", "[3;1] case г), Fig. 1",
                  "p*(p+1)*(p+2)", "p+3"),
    ExampleSystem("ex31e", "д) [3;1], zero at −5", "[3;1] case д), Fig. 1",
                  "p*(p+1)*(p+2)", "p+5"),
    ExampleSystem("ex12_0", "[12;0], G0 = ρ/(p(p+1)…(p+11))", "eq. (15), Fig. 2",
                  "p*" + _FACT12, "1"),
    ExampleSystem("ex41", "[4;1], conditionally stable", "[4;1] example, Fig. 3",
                  "p*(p-1)*(p+10)**2", "p+1"),
    ExampleSystem("ex32", "[3;2], double crossing", "[3;2] example, Fig. 4",
                  "(p-8/10)*((p+2/10)**2+1)", "(p+12/10)**2+4"),
]}


def system(key: str) -> ExampleSystem:
    """The worked example ``key`` of :data:`SYSTEMS`.

    Parameters
    ----------
    key : str
        One of the keys of :data:`SYSTEMS` (``"ex31a"`` … ``"ex32"``).

    Returns
    -------
    ExampleSystem
        The example.

    Raises
    ------
    TypeError
        If ``key`` is not a string.
    ValueError
        If ``key`` names no example (the message lists the known keys).

    Examples
    --------
    >>> system("ex41").phi_factored
    'p*(p-1)*(p+10)**2'
    """
    if not isinstance(key, str):
        raise TypeError(f"key: must be a string naming an example system, got {type(key).__name__}")
    if key not in SYSTEMS:
        raise ValueError(f"key: unknown example system {key!r}; one of {sorted(SYSTEMS)}")
    return SYSTEMS[key]


@functools.lru_cache(maxsize=64)
def root_locus(key: str):  # noqa: ANN201 - returns rootstab_lib.rootlocus.RootLocus
    """The generic :class:`rootstab_lib.rootlocus.RootLocus` of example ``key`` (cached).

    Parameters
    ----------
    key : str
        One of the keys of :data:`SYSTEMS`.

    Returns
    -------
    rootstab_lib.rootlocus.RootLocus
        The family Φ + ρΨ of the example, with its exact coefficients.

    Raises
    ------
    TypeError, ValueError
        If ``key`` is not a string naming an example (see :func:`system`).

    Examples
    --------
    >>> root_locus("ex31e").stability_intervals()
    [StabilityInterval(lower=0, upper=3)]
    """
    from rootstab_lib.rootlocus import RootLocus

    s = system(key)
    return RootLocus(list(s.phi), list(s.psi))


# ------------------------------------------------------------------------------------------
# Symbols and the printed formulas
# ------------------------------------------------------------------------------------------
def _check_class(n: Any, m: Any) -> tuple[int, int]:
    n, m = integer(n, "n", minimum=1), integer(m, "m", minimum=0)
    if m > n:
        raise ValueError(f"m: deg Ψ = {m} exceeds deg Φ = n = {n}")
    return n, m


def coefficient_symbols(n: int, m: int) -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """Symbols ``(a0, …, an), (b0, …, bm)`` of class [n; m] (plain sympy symbols).

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    tuple of sympy.Symbol
        ``(a0, …, an)``, the coefficients of Φ (eq. (1) of Bendrikov 1971).
    tuple of sympy.Symbol
        ``(b0, …, bm)``, the coefficients of Ψ.

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> coefficient_symbols(2, 1)
    ((a0, a1, a2), (b0, b1))
    """
    n, m = _check_class(n, m)
    return tuple(sp.symbols(f"a0:{n + 1}")), tuple(sp.symbols(f"b0:{m + 1}"))


def _coef(seq: Sequence[sp.Expr], k: int) -> sp.Expr:
    """``seq[k]``, zero outside ``0 <= k < len(seq)`` (the rule the paper forgot to print)."""
    return seq[k] if 0 <= k < len(seq) else sp.Integer(0)


def corrected_ci(n: int, m: int, i: int) -> sp.Expr:
    r"""Coefficient :math:`c_i` of T(x), eq. (9) of Bendrikov & Fonseca Araujo 1971 corrected.

    With the b index corrected,
    :math:`c_i = (-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+j)-(2i+1)}`
    (coefficients with an index outside their range are zero).  This is the coefficient of
    :math:`x^i` in :math:`U_\Phi V_\Psi - U_\Psi V_\Phi`: the
    product of the :math:`x^k` term of :math:`U_\Phi` (:math:`(-1)^k a_{n-2k}`) and the
    :math:`x^{i-k}` term of :math:`V_\Psi` (:math:`(-1)^{i-k} b_{m-2(i-k)-1}`) is the
    even-:math:`j` term (:math:`j = 2k`), the other product gives the odd-:math:`j` terms.

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).
    i : int
        Power of x (``i >= 0``).

    Returns
    -------
    sympy.Expr
        :math:`c_i` in the symbols of :func:`coefficient_symbols` (0 beyond the degree of T).

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``, or ``i`` is not a nonnegative integer.

    Examples
    --------
    >>> corrected_ci(3, 1, 1)
    a0*b1 - a1*b0
    """
    a, b = coefficient_symbols(n, m)
    i = integer(i, "i", minimum=0)
    s = sum((-1) ** j * _coef(a, n - j) * _coef(b, (m + j) - (2 * i + 1))
            for j in range(2 * i + 2))
    return sp.expand((-1) ** i * s)


def printed_degree_f(n: int, m: int) -> int:
    """Degree f of T(x) by eqs. (9)/(11) of Bendrikov & Fonseca Araujo 1971, as printed.

    The paper prints f = (n + m − 2)/2 for n + m even and f = (n + m − 1)/2 for n + m odd
    (compare :func:`eliminant_degree`, the degree derived from Φ(jω), Ψ(jω)).

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    int
        The printed degree f.

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> printed_degree_f(12, 0), printed_degree_f(3, 2)
    (5, 2)
    """
    n, m = _check_class(n, m)
    return (n + m - 2) // 2 if (n + m) % 2 == 0 else (n + m - 1) // 2


def printed_h(n: int, m: int) -> int:
    """The h of Table 1 (last column): pairs of asymptotes that can cross the jω axis.

    The paper defines h as the degree f of T for the class [n − m; 0] (its remark before
    eq. (10)), so ``printed_h(n, m) = printed_degree_f(n - m, 0)`` (0 for n = m); compare
    :func:`asymptote_pairs_h`, the count from the asymptotes.

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    int
        The printed h.

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> printed_h(12, 0), printed_h(4, 2), printed_h(3, 3)
    (5, 0, 0)
    """
    n, m = _check_class(n, m)
    return 0 if n == m else printed_degree_f(n - m, 0)


# ------------------------------------------------------------------------------------------
# Derived (generic) quantities and the row checks
# ------------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=512)
def jomega_parts(n: int, m: int) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    r"""``(U_Φ, V_Φ, U_Ψ, V_Ψ)`` in ``x`` for class [n; m], from :math:`\Phi(j\omega)` by sympy.

    :math:`\Phi(j\omega)` is expanded with a real symbol ω and split by sympy into its real
    and imaginary parts (``as_real_imag``); the real part is even in ω and the imaginary part
    odd, so ``U`` takes the coefficient of :math:`\omega^{2i}` and ``V = Im/ω`` the
    coefficient of :math:`\omega^{2i+1}` as the coefficient of :math:`x^i` (ω² → x; a part
    that is not even or odd in ω is an error).  (The derivation of eq. (6) of Bendrikov &
    Fonseca Araujo 1971, done by the computer.)

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    tuple of sympy.Expr
        ``(U_Φ, V_Φ, U_Ψ, V_Ψ)``: Φ(jω) = U_Φ(x) + jω V_Φ(x), Ψ(jω) = U_Ψ(x) + jω V_Ψ(x),
        in ``x`` = :data:`X` and the symbols of :func:`coefficient_symbols`.

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> jomega_parts(3, 1)[:2]
    (-a1*x + a3, -a0*x + a2)
    """
    a, b = coefficient_symbols(n, m)
    w = sp.Symbol("omega", real=True)
    ar = [sp.Symbol(s.name, real=True) for s in a]
    br = [sp.Symbol(s.name, real=True) for s in b]
    back = {**dict(zip(ar, a, strict=True)), **dict(zip(br, b, strict=True))}
    out = []
    for c in (ar, br):
        val = sp.expand(sum(ci * (sp.I * w) ** (len(c) - 1 - k) for k, ci in enumerate(c)))
        for part, odd in zip(val.as_real_imag(), (0, 1), strict=True):
            poly = sp.Poly(part, w)   # Re: even in ω → U(x); Im: odd in ω → ω V(x)
            if not poly.is_zero and any((e - odd) % 2 for (e,) in poly.monoms()):
                raise AssertionError(f"part {odd} of Φ(jω) is not {'odd' if odd else 'even'}")
            x_poly = sum(co * X ** ((e - odd) // 2) for (e,), co in poly.terms())
            out.append(sp.expand(sp.sympify(x_poly).xreplace(back)))
    return out[0], out[1], out[2], out[3]


def derived_T_coeffs(n: int, m: int) -> list[sp.Expr]:
    """Coefficients of T(x) (highest power first) for class [n; m], from the generic library.

    Calls :func:`rootstab_lib.rootlocus.critical_frequency_coefficients` and brings its
    symbols to the plain ``a0…``, ``b0…`` of :func:`coefficient_symbols` (T is eq. (8) of
    Bendrikov & Fonseca Araujo 1971, its coefficients what eq. (9) prints).

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    list of sympy.Expr
        ``[c_f, …, c_0]``, leading zeros removed.

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> derived_T_coeffs(2, 1)
    [-a0*b0, -a1*b1 + a2*b0]
    """
    from rootstab_lib.rootlocus import critical_frequency_coefficients

    n, m = _check_class(n, m)
    cs = critical_frequency_coefficients(n, m)
    cs = [sp.sympify(c) for c in cs]
    ren = {s: sp.Symbol(s.name) for c in cs for s in c.free_symbols}
    cs = [sp.expand(c.xreplace(ren)) for c in cs]
    # the generic function returns c_0 … c_f (lowest power first): reverse
    out = list(reversed(cs))
    while len(out) > 1 and out[0] == 0:
        out.pop(0)
    return out


@functools.lru_cache(maxsize=512)
def eliminant_degree(n: int, m: int) -> int:
    """Degree in x of U_Φ V_Ψ − U_Ψ V_Φ for generic (symbolic) coefficients of class [n; m].

    Computed from :func:`jomega_parts` (sympy's re/im split of Φ(jω), Ψ(jω)), independently of
    the library's closed formula :func:`rootstab_lib.rootlocus.critical_frequency_degree`.

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    int
        The degree of T(x) (eq. (8) of Bendrikov & Fonseca Araujo 1971); −1 if T ≡ 0.

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> eliminant_degree(12, 0), eliminant_degree(4, 4)
    (5, 3)
    """
    a, b = coefficient_symbols(n, m)
    # exact polynomial arithmetic in x, a_i, b_i (sympy's Poly: much faster than expand)
    u_phi, v_phi, u_psi, v_psi = (sp.Poly(e, X, *a, *b) for e in jomega_parts(n, m))
    t = u_phi * v_psi - u_psi * v_phi
    return -1 if t.is_zero else int(t.degree(X))


def asymptote_pairs_h(n: int, m: int) -> int:
    """The h of Table 1 counted from the asymptotes: directions inside (0°, 90°), both ρ signs.

    Each such direction, with its mirror image, is a pair of asymptotes that crosses the
    imaginary axis when the centre lies on the other side; uses
    :meth:`rootstab_lib.rootlocus.RootLocus.asymptotes` on a class-[n; m] family.

    Parameters
    ----------
    n : int
        Degree of Φ (``n >= 1``).
    m : int
        Degree of Ψ (``0 <= m <= n``).

    Returns
    -------
    int
        The number of such pairs (0 for n = m).

    Raises
    ------
    TypeError
        If ``n`` or ``m`` is not an integer.
    ValueError
        If ``n < 1``, ``m < 0`` or ``m > n``.

    Examples
    --------
    >>> asymptote_pairs_h(12, 0), asymptote_pairs_h(4, 2)
    (5, 0)
    """
    from rootstab_lib.rootlocus import RootLocus

    n, m = _check_class(n, m)
    if n == m:
        return 0
    asy = RootLocus([1] * (n + 1), [1] * (m + 1)).asymptotes()
    return sum(1 for sgn in (1, -1) for d in asy.degrees(sgn) if 1e-9 < d < 90 - 1e-9)


# ------------------------------------------------------------------------------------------
# Every printed number, recomputed
# ------------------------------------------------------------------------------------------
def _crit(key: str) -> list[Any]:
    """Critical points with ω > 0 of example ``key`` (exact path), sorted by ω."""
    return [pt for pt in root_locus(key).critical_points() if pt.omega > 0]


def reproduce_printed() -> dict[str, float]:
    """Recompute every number of :data:`rootstab_lib.papers.bendrikov1971.PRINTED`.

    Each value comes from the generic library applied to :data:`SYSTEMS` (asymptotes, T(x),
    critical points), never from the printed digits; keys are those of ``PRINTED``.  The
    ``ex12_0.eq16_*`` values are 66 × the monic T (eq. (16)'s normalisation), the ``ex41``/
    ``ex32`` ``T_*`` values the coefficients of the monic T, ``ex41.rho_c*`` the coefficients of
    ρ_k = c0 + c1 ω_k² from eq. (6) (−ρ = (a3 − a1 ω²)/b0).

    Returns
    -------
    dict of str to float
        Key of :data:`rootstab_lib.papers.bendrikov1971.PRINTED` → the recomputed number.

    Examples
    --------
    >>> v = reproduce_printed()
    >>> round(v["ex31e.rho_k"], 12), round(v["ex32.rho_k2"], 6)
    (3.0, 2.266667)
    """
    out: dict[str, float] = {}
    # [3;1] cases: the expanded coefficients (from the factored forms), the centre
    for k in ("ex31a", "ex31b", "ex31c", "ex31d", "ex31e"):
        phi, psi = SYSTEMS[k].phi, SYSTEMS[k].psi
        out[f"{k}.a1"], out[f"{k}.a2"], out[f"{k}.a3"] = (float(c) for c in phi[1:4])
        out[f"{k}.b1"] = float(psi[1])
        out[f"{k}.a_star"] = float(root_locus(k).asymptotes().centre)
    pa = _crit("ex31a")
    out["ex31a.omega_k"], out["ex31a.rho_k"] = pa[0].omega, pa[0].rho
    pe = _crit("ex31e")
    out["ex31e.omega_k2"], out["ex31e.rho_k"] = pe[0].x, pe[0].rho
    # [12;0]
    rl = root_locus("ex12_0")
    t = rl.critical_frequency_polynomial(monic=True)
    a1 = SYSTEMS["ex12_0"].phi[1]
    out["ex12_0.eq16_den"] = float(a1)
    for i, name in enumerate(("c4", "c3", "c2", "c1", "c0")):
        out[f"ex12_0.eq16_{name}"] = float(t[i + 1] * a1)
    asy = rl.asymptotes()
    out["ex12_0.a_star"] = asy.centre
    first_quadrant = sorted(d for sgn in (1, -1) for d in asy.degrees(sgn) if 0 < d < 90)
    for i, d in enumerate(first_quadrant[:5], 1):
        out[f"ex12_0.phi_{i}"] = d
    for i, pt in enumerate(_crit("ex12_0"), 1):
        out[f"ex12_0.omega_k{i}"], out[f"ex12_0.rho_k{i}"] = pt.omega, pt.rho
    # [4;1]
    s41 = SYSTEMS["ex41"]
    out["ex41.a1"], out["ex41.a2"], out["ex41.a3"] = (float(c) for c in s41.phi[1:4])
    t41 = root_locus("ex41").critical_frequency_polynomial(monic=True)
    out["ex41.T_B"], out["ex41.T_C"] = float(t41[1]), float(t41[2])
    a, b = s41.phi, s41.psi
    # ρ_k = −(a3 − a1 ω²)/b0 (eq. (6), second fraction): c0 = −a3/b0, c1 = a1/b0
    out["ex41.rho_c0"], out["ex41.rho_c1"] = -float(a[3]) / float(b[0]), float(a[1]) / float(b[0])
    for i, pt in enumerate(_crit("ex41"), 1):
        out[f"ex41.omega_k{i}"], out[f"ex41.rho_k{i}"] = pt.omega, pt.rho
    # [3;2]
    s32 = SYSTEMS["ex32"]
    out["ex32.a1"], out["ex32.a2"], out["ex32.a3"] = (float(c) for c in s32.phi[1:4])
    out["ex32.b1"], out["ex32.b2"] = (float(c) for c in s32.psi[1:3])
    t32 = root_locus("ex32").critical_frequency_polynomial(monic=True)
    out["ex32.T_B"], out["ex32.T_C"] = float(t32[1]), float(t32[2])
    for i, pt in enumerate(_crit("ex32"), 1):
        out[f"ex32.omega_k{i}"], out[f"ex32.rho_k{i}"] = pt.omega, pt.rho
    zero = [pt for pt in root_locus("ex32").critical_points() if pt.omega == 0]
    out["ex32.rho_omega0"] = zero[0].rho
    return out
