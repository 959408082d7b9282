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

* :data:`SYSTEMS` — the paper's worked examples, built from the factored forms the paper
  gives (the expanded coefficients are *computed*, then compared with the printed ones);
* :data:`PRINTED_ROWS` — every row of Tables 2–4 **as printed** (sympy expressions, typed
  from the paper, misprints included), and :func:`printed_ci` — eq. (9)'s general coefficient
  as printed (and :func:`corrected_ci`);
* checks of the printed rows against the generic derivation in
  :mod:`rootstab_lib.rootlocus` (:func:`check_row`, :func:`check_table1`) and the concrete
  counter-example of each wrong row (:func:`false_crossings`);
* the chapter's widget compute functions (:func:`family31_frame`, :func:`rho_slider_frame`,
  :func:`table_checker_frame`), pure and returning :class:`rootstab_lib.widgets.Frame`.

Examples
--------
>>> SYSTEMS["ex31e"].phi, SYSTEMS["ex31e"].psi
((1, 3, 2, 0), (1, 5))
>>> printed_ci(2, 1, 0)          # eq. (9) as printed, class [2; 1]: wrong b index
-a1*b0 + a2*b0
>>> corrected_ci(2, 1, 0)
-a1*b1 + a2*b0
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.widgets import Frame, line, locus_traces, markers, root_locus_frame

__all__ = [
    "ExampleSystem",
    "SYSTEMS",
    "system",
    "root_locus",
    "coefficient_symbols",
    "X",
    "W",
    "PrintedRow",
    "PRINTED_ROWS",
    "printed_ci",
    "corrected_ci",
    "printed_degree_f",
    "printed_h",
    "jomega_parts",
    "derived_T_coeffs",
    "EntryCheck",
    "RowCheck",
    "check_row",
    "check_table1",
    "eliminant_degree",
    "asymptote_pairs_h",
    "evaluate_row",
    "false_crossings",
    "COUNTEREXAMPLES",
    "family31_frame",
    "rho_slider_frame",
    "table_checker_frame",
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
    """One worked example of the paper: F(p) = Φ(p) + ρΨ(p).

    ``phi``/``psi`` are exact coefficients (ints or Fractions, highest power first) obtained by
    expanding ``phi_factored``/``psi_factored`` (sympy strings in ``p``, the form the paper
    writes the system in).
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
        """F(p) as the paper writes it (factored), in LaTeX."""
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
    """The example ``key`` (``ValueError`` naming the known keys otherwise)."""
    if not isinstance(key, str):
        raise TypeError(f"system: expected a string key, got {type(key).__name__}")
    if key not in SYSTEMS:
        raise ValueError(f"system: unknown example {key!r}; one of {sorted(SYSTEMS)}")
    return SYSTEMS[key]


@functools.lru_cache(maxsize=64)
def root_locus(key: str):  # noqa: ANN201 - returns rootstab_lib.rootlocus.RootLocus
    """The generic :class:`rootstab_lib.rootlocus.RootLocus` of example ``key`` (cached).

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
    for name, v in (("n", n), ("m", m)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise TypeError(f"{name}: must be an integer, got {type(v).__name__}")
    n, m = int(n), int(m)
    if m < 0:
        raise ValueError(f"m: must be >= 0, got {m}")
    if n < 1:
        raise ValueError(f"n: must be >= 1, got {n}")
    if m > n:
        raise ValueError(f"m: deg Ψ = {m} exceeds deg Φ = n = {n}")
    return n, m


def coefficient_symbols(n: int, m: int) -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """Symbols ``(a0, …, an), (b0, …, bm)`` of class [n; m] (plain sympy symbols).

    >>> coefficient_symbols(2, 1)
    ((a0, a1, a2), (b0, b1))
    """
    n, m = _check_class(n, m)
    return tuple(sp.symbols(f"a0:{n + 1}")), tuple(sp.symbols(f"b0:{m + 1}"))


def _coef(seq: Sequence[sp.Expr], k: int) -> sp.Expr:
    """``seq[k]``, zero outside ``0 <= k < len(seq)`` (the rule the paper forgot to print)."""
    return seq[k] if 0 <= k < len(seq) else sp.Integer(0)


def printed_ci(n: int, m: int, i: int) -> sp.Expr:
    r"""Eq. (9)'s general coefficient **as printed**:
    :math:`c_i = (-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+i)-(2i+1)}`.

    Coefficients with an index out of range are taken as zero.  The printed b index does not
    depend on j — a misprint (erratum ``bendrikov-eq9-ci-index``); compare
    :func:`corrected_ci`.
    """
    a, b = coefficient_symbols(n, m)
    if isinstance(i, bool) or not isinstance(i, int) or i < 0:
        raise ValueError(f"i: must be a nonnegative integer, got {i!r}")
    s = sum((-1) ** j * _coef(a, n - j) * _coef(b, (m + i) - (2 * i + 1))
            for j in range(2 * i + 2))
    return sp.expand((-1) ** i * s)


def corrected_ci(n: int, m: int, i: int) -> sp.Expr:
    r"""Eq. (9)'s coefficient with the b index corrected:
    :math:`c_i = (-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+j)-(2i+1)}`.

    This is the coefficient of :math:`x^i` in :math:`U_\Phi V_\Psi - U_\Psi V_\Phi`: the
    product of the :math:`x^k` term of :math:`U_\Phi` (:math:`(-1)^k a_{n-2k}`) and the
    :math:`x^{i-k}` term of :math:`V_\Psi` (:math:`(-1)^{i-k} b_{m-2(i-k)-1}`) is the
    even-:math:`j` term (:math:`j = 2k`), the other product gives the odd-:math:`j` terms.
    """
    a, b = coefficient_symbols(n, m)
    if isinstance(i, bool) or not isinstance(i, int) or i < 0:
        raise ValueError(f"i: must be a nonnegative integer, got {i!r}")
    s = sum((-1) ** j * _coef(a, n - j) * _coef(b, (m + j) - (2 * i + 1))
            for j in range(2 * i + 2))
    return sp.expand((-1) ** i * s)


def printed_degree_f(n: int, m: int) -> int:
    """Degree f of T(x) by eqs. (9)/(11) as printed: (n+m−2)/2 (n+m even), (n+m−1)/2 (odd)."""
    n, m = _check_class(n, m)
    return (n + m - 2) // 2 if (n + m) % 2 == 0 else (n + m - 1) // 2


def printed_h(n: int, m: int) -> int:
    """h of Table 1 (last column) — pairs of asymptotes that can cross the jω axis.

    The paper defines h as the degree f of T for the class [n − m; 0] (its remark before
    eq. (10)), so ``printed_h(n, m) = printed_degree_f(n - m, 0)`` (0 for n = m).
    """
    n, m = _check_class(n, m)
    return 0 if n == m else printed_degree_f(n - m, 0)


@dataclass(frozen=True)
class PrintedRow:
    """One row of Tables 2–4 as printed.

    ``coeffs`` are the printed coefficients of T, highest power first (Table 3: A, B, C;
    Table 4: D, E, F, G).  Table 2 prints the root instead: ``omega2`` is the printed
    :math:`\\omega_k^2`.  ``rho`` are the printed expressions of :math:`-\\rho_k` (in ``w`` =
    ω_k; the [n; 0] rows take Ψ = 1, i.e. b0 = 1).  Strings are sympy syntax, typed from the
    paper with its misprints.
    """

    table: int
    n: int
    m: int
    coeffs: tuple[str, ...] = ()
    omega2: str = ""
    rho: tuple[str, ...] = ()

    def _sym(self, s: str) -> sp.Expr:
        # all of a0…a8, b0…b8: a misprint may name a coefficient the class lacks ([6;1] G: b6)
        names = {str(v): v for v in (*_A, *_B)}
        names["w"] = W
        return sp.sympify(s, locals=names)

    def coeff_exprs(self) -> list[sp.Expr]:
        """Printed T coefficients (highest power first) as sympy; Table 2: [den, −num]."""
        if self.omega2:
            num, den = sp.fraction(sp.together(self._sym(self.omega2)))
            return [den, -num]
        return [self._sym(s) for s in self.coeffs]

    def rho_exprs(self) -> list[sp.Expr]:
        """Printed expressions of −ρ_k (functions of w = ω_k)."""
        return [self._sym(s) for s in self.rho]


def _row(table: int, cls: str, coeffs: Sequence[str] = (), omega2: str = "",
         rho: Sequence[str] = ()) -> PrintedRow:
    n, m = (int(v) for v in cls.split(";"))
    return PrintedRow(table, n, m, tuple(coeffs), omega2, tuple(rho))


#: Tables 2–4, every row as printed (keys (n, m)).
PRINTED_ROWS: dict[tuple[int, int], PrintedRow] = {(r.n, r.m): r for r in [
    # Table 2: ω_k² and −ρ_k
    _row(2, "2;1", omega2="(a2*b0 - a1*b1)/(a0*b0)",
         rho=["(a2 - a0*w**2)/b1", "a1/b0"]),
    _row(2, "2;2", omega2="(a1*b2 - a2*b1)/(a1*b0 - a0*b1)",
         rho=["(a2 - a0*w**2)/(b2 - b0*w**2)", "a1/b1"]),
    _row(2, "3;0", omega2="a2/a0", rho=["a3 - a1*w**2", "(a3*a0 - a1*a2)/a0"]),
    _row(2, "3;1", omega2="(a3*b0 - a2*b1)/(a1*b0 - a0*b1)",
         rho=["(a3 - a1*w**2)/b1", "(a2 - a0*w**2)/b0", "(a1*a2 - a0*a3)/(a1*b0 - a0*b1)"]),
    _row(2, "4;0", omega2="a3/a1",
         rho=["a4 - a2*w**2 + a0*w**4", "(a1**2*a4 - a1*a2*a3 + a0*a3**2)/a1**2"]),
    # Table 3: A x² + B x + C
    _row(3, "3;2", ["a0*b0", "-a0*b2 + a1*b1 - a2*b0", "a2*b2 - a3*b1"],
         rho=["(a3 - a1*w**2)/(b2 - b0*w**2)", "(a2 - a0*w**2)/b1"]),
    _row(3, "3;3", ["a1*b0 - a0*b1", "a0*b3 - a1*b2 + a2*b1 - a3*b0", "a3*b2 - a2*b3"],
         rho=["(a3 - a1*w**2)/(b3 - b1*w**2)", "(a2 - a0*w**2)/(b2 - b0*w**2)"]),
    _row(3, "4;1", ["a0*b0", "a1*b1 - a2*b0", "a4*b0 - a3*b1"],
         rho=["(a4 - a2*w**2 + a0*w**4)/b1", "(a3 - a1*w**2)/b0"]),
    _row(3, "4;2", ["a0*b1 - a1*b0", "a1*b2 - a2*b1 + a3*b0", "a4*b1 - a3*b2"],
         rho=["(a4 - a2*w**2 + a0*w**4)/(b2 - b0*w**2)", "(a3 - a1*w**2)/b1"]),
    _row(3, "5;0", ["a0", "-a2", "a4"], rho=["a5 - a3*w**2 + a1*w**4"]),
    _row(3, "5;1", ["a1*b0 - a0*b1", "a2*b1 - a3*b0", "a5*b0 - a4*b1"],
         rho=["(a5 - a3*w**2 + a1*w**4)/b1", "(a4 - a2*w**2 + a0*w**4)/b0"]),
    _row(3, "6;0", ["a1", "-a3", "a5"], rho=["a6 - a4*w**2 + a2*w**4 - a0*w**6"]),
    # Table 4: D x³ + E x² + F x + G
    _row(4, "4;3", ["a0*b0", "a1*b1 - a0*b2 - a2*b0", "a2*b2 + a4*b0 - a1*b3 - a3*b1",
                    "-a4*b2 + a3*b3"],
         rho=["(a4 - a2*w**2 + a0*w**4)/(b3 - b1*w**2)", "(a3 - a1*w**2)/(b2 - b0*w**2)"]),
    _row(4, "4;4", ["a1*b0 - a0*b1", "a0*b3 - a1*b2 + a2*b1 - a3*b0",
                    "a1*b4 - a2*b3 + a3*b2 - a4*b1", "-a3*b4 + a4*b3"],
         rho=["(a4 - a2*w**2 + a0*w**4)/(b4 - b2*w**2 + b0*w**4)",
              "(a3 - a1*w**2)/(b3 - a1*w**2)"]),
    _row(4, "5;2", ["a0*b0", "-a0*b2 + a1*b1 - a2*b0", "a2*b2 - a3*b1 + a4*b0",
                    "-a4*b2 + a5*b1"],
         rho=["(a5 - a3*w**2 + a1*w**4)/(b2 - b0*w**2)", "(a4 - a2*w**2 + a0*w**2)/b1"]),
    _row(4, "5;3", ["a0*b1 - a1*b0", "a0*b3 + a1*b2 - a2*b1 + a3*b0",
                    "a2*b3 - a3*b2 + a4*b1 - a5*b0", "a5*b2 - a4*b3"],
         rho=["(a5 - a3*w**2 + a1*w**4)/(b3 - b1*w**2)",
              "(a4 - a2*w**2 + a0*w**4)/(b2 - b0*w**2)"]),
    _row(4, "6;1", ["a0*b0", "a1*b1 - a2*b0", "a3*b1 - a4*b0", "-a6*b6 + a5*b1"],
         rho=["(a6 - a4*w**2 + a2*w**4 - a0*w**6)/b1", "(a5 - a3*w**2 + a1*w**4)/b0"]),
    _row(4, "6;2", ["a1*b0 - a0*b1", "-a1*b2 + a2*b1 - a3*b0", "a3*b2 - a4*b1 + a5*b0",
                    "a6*b1 - a5*b2"],
         rho=["(a6 - a4*w**2 + a2*w**4 - a0*w**6)/(b2 - b0*w**2)",
              "(a5 - a3*w**2 + a1*w**4)/b1"]),
    _row(4, "7;0", ["a0", "-a2", "a4", "-a6"], rho=["a7 - a5*w**2 + a3*w**4 - a1*w**6"]),
    _row(4, "7;1", ["a1*b0 - a0*b1", "a2*b1 - a3*b0", "a3*b0 - a4*b1", "a7*b0 - a6*b1"],
         rho=["(a7 - a5*w**2 - a3*w**4 - a1*w**6)/b1",
              "(a6 - a4*w**2 + a2*w**4 - a0*w**6)/b0"]),
    _row(4, "8;0", ["a1", "-a3", "a5", "-a7"],
         rho=["a8 - a6*w**2 + a4*w**4 - a2*w**6 + a0*w**8"]),
]}


# ------------------------------------------------------------------------------------------
# Derived (generic) quantities and the row checks
# ------------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=512)
def jomega_parts(n: int, m: int) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    r"""``(U_Φ, V_Φ, U_Ψ, V_Ψ)`` in ``x`` for class [n; m], from :math:`\Phi(j\omega)` by sympy.

    :math:`\Phi(j\omega)` is expanded with a real symbol ω and split with ``re``/``im``;
    ``V = Im/ω``; then ω² → x.  (The derivation of eq. (6), done by the computer.)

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
        re_, im_ = sp.re(val), sp.im(val)
        u = sp.expand(re_).subs(w ** 2, X)
        v = sp.expand(sp.cancel(im_ / w)).subs(w ** 2, X)
        out += [sp.expand(u.subs(back)), sp.expand(v.subs(back))]
    return out[0], out[1], out[2], out[3]


def derived_T_coeffs(n: int, m: int) -> list[sp.Expr]:
    """Coefficients of T(x) (highest power first) for class [n; m], from the generic library.

    Calls :func:`rootstab_lib.rootlocus.critical_frequency_coefficients` and brings its
    symbols to the plain ``a0…``, ``b0…`` of :func:`coefficient_symbols`.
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


@dataclass(frozen=True)
class EntryCheck:
    """One printed entry against λ × the derived one."""

    name: str
    printed: sp.Expr
    derived: sp.Expr  # already multiplied by the row factor
    ok: bool


@dataclass(frozen=True)
class RowCheck:
    """A printed row of Tables 2–4 checked entry by entry.

    ``factor`` λ is the normalisation the row uses: printed = λ × derived coefficient of T.
    """

    n: int
    m: int
    table: int
    factor: sp.Expr
    entries: tuple[EntryCheck, ...]

    @property
    def ok(self) -> bool:
        return all(e.ok for e in self.entries)

    @property
    def wrong(self) -> list[str]:
        return [e.name for e in self.entries if not e.ok]


def _is_zero(e: sp.Expr) -> bool:
    return sp.cancel(sp.together(sp.expand(e))) == 0


def check_row(n: int, m: int) -> RowCheck:
    """Check the printed row [n; m] of Tables 2–4 entry by entry against the derivation.

    Derived coefficients: :func:`derived_T_coeffs` (the generic eliminant).  The row factor λ
    is the ratio printed/derived shared by most coefficient entries (so one misprinted entry
    cannot change λ); an entry is right iff printed − λ·derived = 0 identically.  Table 2
    prints the root ω_k² instead, compared with −c_0/c_1.  Each printed −ρ_k expression must
    equal ``U_Φ/U_Ψ`` or ``V_Φ/V_Ψ`` (:func:`rootstab_lib.rootlocus.critical_parameter_ratios`)
    identically, or — a closed form of Table 2 — at ω_k² = the root of T.  The [n; 0] rows are
    printed for Ψ = 1 and are checked with b0 = 1.

    >>> check_row(3, 2).factor
    -1
    >>> check_row(5, 3).wrong
    ['E']
    """
    from rootstab_lib.rootlocus import critical_parameter_ratios

    n, m = _check_class(n, m)
    if (n, m) not in PRINTED_ROWS:
        raise ValueError(f"n, m: class [{n};{m}] is not in Tables 2–4")
    row = PRINTED_ROWS[(n, m)]
    b0_one = {_B[0]: 1} if m == 0 else {}
    derived = [sp.expand(c.subs(b0_one)) for c in derived_T_coeffs(n, m)]
    entries: list[EntryCheck] = []
    if row.table == 2:
        x_root = sp.cancel(-derived[1] / derived[0])
        pe = row._sym(row.omega2)
        factor = sp.Integer(1)
        entries.append(EntryCheck("ω_k²", pe, x_root, _is_zero(pe - x_root)))
    else:
        printed = row.coeff_exprs()
        names = ("D", "E", "F", "G") if row.table == 4 else ("A", "B", "C")
        if len(derived) != len(printed):
            raise AssertionError(f"[{n};{m}]: derived degree {len(derived) - 1}, printed "
                                 f"{len(printed) - 1}")
        ratios = [sp.cancel(pe / de) for pe, de in zip(printed, derived, strict=True)
                  if de != 0]
        factor = max(ratios, key=lambda r: (ratios.count(r), -ratios.index(r)))
        for nm, pe, de in zip(names, printed, derived, strict=True):
            d = sp.expand(factor * de)
            entries.append(EntryCheck(nm, pe, d, _is_zero(pe - d)))
        x_root = None
    u_ratio, v_ratio = (r.subs(b0_one) for r in critical_parameter_ratios(n, m))
    candidates = [u_ratio] + ([v_ratio] if v_ratio.is_finite is not False and
                              v_ratio != sp.zoo else [])
    for k, pe in enumerate(row.rho_exprs()):
        pe_x = sp.expand(pe.subs(W, sp.sqrt(X)))
        target = candidates[min(k, len(candidates) - 1)]
        ok = any(_is_zero(pe_x - c) for c in candidates)
        if not ok and x_root is not None:
            at = [c for c in candidates if _is_zero((pe_x - c).subs(X, x_root))]
            ok = bool(at)
            target = (at[0] if at else target).subs(X, x_root)
        entries.append(EntryCheck(f"−ρ_k ({k + 1})", pe, sp.simplify(target.subs(X, W ** 2)),
                                  ok))
    return RowCheck(n, m, row.table, sp.simplify(factor), tuple(entries))


@functools.lru_cache(maxsize=512)
def eliminant_degree(n: int, m: int) -> int:
    """Degree in x of U_Φ V_Ψ − U_Ψ V_Φ for generic (symbolic) coefficients of class [n; m].

    Computed from :func:`jomega_parts` (sympy's re/im split of Φ(jω), Ψ(jω)), independently of
    the library's closed formula :func:`rootstab_lib.rootlocus.critical_frequency_degree`.

    >>> eliminant_degree(12, 0), eliminant_degree(4, 4)
    (5, 3)
    """
    u_phi, v_phi, u_psi, v_psi = jomega_parts(n, m)
    t = sp.expand(u_phi * v_psi - u_psi * v_phi)
    return int(sp.Poly(t, X).degree()) if t != 0 else -1


def asymptote_pairs_h(n: int, m: int) -> int:
    """h counted from the asymptotes: directions strictly inside (0°, 90°), both signs of ρ.

    Each such direction, with its mirror image, is a pair of asymptotes that crosses the
    imaginary axis when the centre lies on the other side; uses
    :meth:`rootstab_lib.rootlocus.RootLocus.asymptotes` on a class-[n; m] family.

    >>> asymptote_pairs_h(12, 0), asymptote_pairs_h(4, 2)
    (5, 0)
    """
    from rootstab_lib.rootlocus import RootLocus

    n, m = _check_class(n, m)
    if n == m:
        return 0
    asy = RootLocus([1] * (n + 1), [1] * (m + 1)).asymptotes()
    return sum(1 for sgn in (1, -1) for d in asy.degrees(sgn) if 1e-9 < d < 90 - 1e-9)


def check_table1() -> list[dict[str, Any]]:
    """Table 1 cell by cell: the printed f (or h for [n; 0]) against the computed degree.

    Each cell: ``{"n", "m", "printed", "derived", "library", "ok"}``; ``derived`` is
    :func:`eliminant_degree` (degree of the symbolic eliminant), ``library`` is
    :func:`rootstab_lib.rootlocus.critical_frequency_degree` (the closed formula (11)); ``ok``
    needs all three equal.  The last two columns are checked too: the "f" column (f = n − c on
    the whole row) and the "h" column (h = degree of T for [n − m; 0] = the number of
    asymptote pairs that can cross the axis, :func:`asymptote_pairs_h`).

    >>> cells = check_table1()
    >>> len(cells), all(c["ok"] for c in cells)
    (129, True)
    """
    from rootstab_lib.papers.bendrikov1971 import TABLE1
    from rootstab_lib.rootlocus import critical_frequency_degree

    cells = []
    for k, (row, f_of_n, h) in TABLE1.items():
        for m, printed in enumerate(row):
            n = m + k
            if printed is None:
                continue
            derived = eliminant_degree(n, m)
            library = int(critical_frequency_degree(n, m))
            cells.append({"n": n, "m": m, "printed": printed, "derived": derived,
                          "library": library, "ok": printed == derived == library})
        c = int(f_of_n.split("-")[1])
        ok_f = all(eliminant_degree(m + k, m) == m + k - c for m in range(8) if m + k >= 1)
        h_derived = eliminant_degree(k, 0) if k >= 1 else 0
        h_asy = asymptote_pairs_h(k + 1, 1) if k >= 1 else 0
        cells.append({"n": f"{f_of_n}", "m": f"row n−m={k}: f column", "printed": f_of_n,
                      "derived": f_of_n if ok_f else "≠", "library": f_of_n, "ok": ok_f})
        cells.append({"n": k, "m": "h column", "printed": h, "derived": h_derived,
                      "library": h_asy, "ok": h == h_derived == h_asy})
    return cells


def evaluate_row(n: int, m: int, phi: Sequence[Any], psi: Sequence[Any], *,
                 printed: bool = True) -> list[sp.Expr]:
    """The printed (or derived) T coefficients of row [n; m] evaluated on concrete Φ, Ψ.

    Exact for exact input.  [n; 0] rows are evaluated with Ψ scaled to b0 = 1 as printed.

    >>> evaluate_row(3, 1, [1, 3, 2, 0], [1, 5])          # case д): Table 2 gives [den, −num]
    [-2, 10]
    """
    from rootstab_lib.poly import as_coeffs

    n, m = _check_class(n, m)
    cphi = as_coeffs(phi, name="phi")
    cpsi = as_coeffs(psi, name="psi")
    if (cphi.degree, cpsi.degree) != (n, m):
        raise ValueError(f"phi, psi: degrees ({cphi.degree}, {cpsi.degree}) do not match "
                         f"class [{n};{m}]")
    a, b = _A, _B
    bvals = list(cpsi.values)
    if m == 0 and printed:
        bvals = [1]
    sub = {a[i]: sp.nsimplify(v) if cphi.exact else float(v) for i, v in enumerate(cphi.values)}
    sub.update({b[i]: 0 for i in range(9)})
    sub.update({b[i]: sp.nsimplify(v) if cpsi.exact else float(v) for i, v in enumerate(bvals)})
    exprs = PRINTED_ROWS[(n, m)].coeff_exprs() if printed else derived_T_coeffs(n, m)
    return [sp.nsimplify(e.subs(sub)) if cphi.exact and cpsi.exact else sp.Float(e.subs(sub))
            for e in exprs]


def _axis_distance(phi: Sequence[Any], psi: Sequence[Any], omega: float) -> tuple[float, float]:
    """For a trial critical frequency ω: the least-squares ρ and the distance of F's nearest
    root to the point jω (relative to ω) — zero iff a root really sits at jω."""
    ph = np.polyval(np.asarray(phi, float), 1j * omega)
    ps = np.polyval(np.asarray(psi, float), 1j * omega)
    rho = -float(np.real(ph * np.conj(ps)) / abs(ps) ** 2)
    f = np.polyadd(np.asarray(phi, float), rho * np.asarray(psi, float))
    r = np.roots(f)
    d = float(np.min(np.abs(r - 1j * omega)))
    return rho, d / max(omega, 1e-300)


def false_crossings(n: int, m: int, phi: Sequence[Any], psi: Sequence[Any]) -> dict[str, Any]:
    """Evaluate printed row [n; m] on a concrete system and test its "critical frequencies".

    Returns ``{"printed_x", "derived_x", "checks"}`` where ``checks`` lists, for every
    positive root x* of the *printed* T, ``(ω*, ρ*, d)`` with ρ* the least-squares ρ at jω*
    and d the relative distance of the nearest root of F(·, ρ*) from jω*.  A correct row gives
    d ≈ 0 (≤ 1e-8) for every root; a misprinted row gives d clearly > 0.

    Why this is a proof: a root of F sits at jω* for some real ρ iff T(ω*²) = 0; the nearest
    root's distance from jω* at the best ρ is therefore zero exactly for genuine crossings.

    >>> r = false_crossings(5, 3, *COUNTEREXAMPLES[(5, 3)])
    >>> [round(w, 6) for w, _, _ in r["checks"]], r["checks"][0][2] > 0.1
    ([1.0], True)
    """
    pc = [complex(c).real for c in evaluate_row(n, m, phi, psi, printed=True)]
    dc = [complex(c).real for c in evaluate_row(n, m, phi, psi, printed=False)]

    def pos_roots(c: list[float]) -> list[float]:
        c = np.trim_zeros(np.asarray(c, float), "f")
        if len(c) <= 1:
            return []
        r = np.roots(c)
        return sorted(float(v.real) for v in r
                      if abs(v.imag) <= 1e-9 * max(1.0, abs(v)) and v.real > 0)

    px, dx = pos_roots(pc), pos_roots(dc)
    checks = []
    for xs in px:
        w = math.sqrt(xs)
        rho, d = _axis_distance(phi, psi, w)
        checks.append((w, rho, d))
    return {"printed_x": px, "derived_x": dx, "checks": checks}


def rho_formula_check(n: int, m: int, phi: Sequence[Any],
                      psi: Sequence[Any]) -> list[dict[str, Any]]:
    """Evaluate each printed −ρ_k expression of row [n; m] at the true critical frequencies.

    For every critical point ω_k > 0 of the concrete family (generic library), returns
    ``{"omega", "rho", "printed_rho": [...], "distance": [...]}``: the true ρ_k, the ρ given by
    each printed expression (−value), and for each the relative distance of the nearest root
    of F at that ρ from jω_k (≈ 0 iff the printed expression is right there).

    >>> c = rho_formula_check(4, 4, *COUNTEREXAMPLES[(4, 4)])
    >>> [d < 1e-9 for d in c[0]["distance"]]      # the second printed fraction is wrong
    [True, False]
    """
    from rootstab_lib.rootlocus import RootLocus

    n, m = _check_class(n, m)
    row = PRINTED_ROWS[(n, m)]
    rl = RootLocus(list(phi), list(psi))
    if rl.degrees != (n, m):
        raise ValueError(f"phi, psi: class {rl.degrees} is not [{n};{m}]")
    sub = {_A[i]: sp.nsimplify(v) for i, v in enumerate(phi)}
    sub.update({_B[i]: sp.nsimplify(v) for i, v in enumerate(psi)})
    out = []
    for pt in rl.critical_points(exact=False):
        if pt.omega <= 0:
            continue
        vals, dist = [], []
        for e in row.rho_exprs():
            r = -float(e.subs(sub).subs(W, pt.omega))
            f = np.polyadd(np.asarray(phi, float), r * np.asarray(psi, float))
            d = float(np.min(np.abs(np.roots(f) - 1j * pt.omega))) / pt.omega
            vals.append(r)
            dist.append(d)
        out.append({"omega": pt.omega, "rho": pt.rho, "printed_rho": vals, "distance": dist})
    return out


#: Concrete systems exhibiting each misprinted row of Table 4 (chosen by hand: simple
#: integer polynomials for which the printed row has a positive root; the tests verify that
#: no root of F sits on the imaginary axis there, while the derived row's roots are genuine).
COUNTEREXAMPLES: dict[tuple[int, int], tuple[tuple[int, ...], tuple[int, ...]]] = {
    (5, 3): ((1, 2, 3, 4, 5, 6), (1, -1, 2, 1)),
    (6, 1): ((1, 1, 2, 1, 6, 2, 6), (1, 1)),
    (7, 1): ((1, 6, 4, 6, 5, 2, 2, 1), (1, 1)),
    (4, 4): ((1, 2, 5, 3, 2), (1, -1, 3, -2, 1)),
    (5, 2): ((1, 2, 4, 3, 2, 1), (1, -1, 2)),
}


# ------------------------------------------------------------------------------------------
# Widgets (pure compute functions → Frame)
# ------------------------------------------------------------------------------------------
def _finite_real(name: str, v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating,
                                                  Fraction)):
        raise TypeError(f"{name}: must be a real number, got {type(v).__name__}")
    f = float(v)
    if not math.isfinite(f):
        raise ValueError(f"{name}: must be finite, got {v!r}")
    return f


def _fmt(v: float) -> str:
    if v == math.inf:
        return "∞"
    if v == -math.inf:
        return "−∞"
    return f"{v:.4g}".replace("-", "−")


def _intervals_text(intervals: Sequence[Any]) -> str:
    if not intervals:
        return "stable for no ρ"
    parts = [f"{_fmt(iv.lower_float)} < ρ < {_fmt(iv.upper_float)}" for iv in intervals]
    return "stable for " + " or ".join(parts)


def _locus_traces(rl: Any, rho_max: float, n_pts: int = 80) -> list[dict[str, Any]]:
    """Branches for ρ ≥ 0 (solid) and ρ ≤ 0 (dashed): :func:`rootstab_lib.widgets.locus_traces`."""
    return locus_traces(rl, rho_max, n_pts=n_pts)


def family31_frame(z: float) -> Frame:
    r"""Widget: the [3; 1] family F = p(p+1)(p+2) + ρ(p − z) with the zero at ``z``.

    Closed forms (Table 2, row [3; 1], with a = (1, 3, 2, 0), b = (1, −z)):
    centre of asymptotes :math:`a^* = -(3 + z)/2`,
    :math:`\omega_k^2 = 2z/(3 + z)`, :math:`\rho_k = -6/(3 + z)` (a crossing exists iff
    z < −3).  z = −3 is the degenerate case: T(x) = −6 is a nonzero constant, the vertical
    asymptotes *are* the imaginary axis and no root crosses; z ∈ {0, −1, −2} puts the zero on a
    pole (a root fixed for every ρ).

    >>> f = family31_frame(-5.0)
    >>> round(f.data["omega_k"] ** 2, 12), round(f.data["rho_k"], 12), f.data["a_star"]
    (5.0, 3.0, 1.0)
    >>> family31_frame(-3.0).data["omega_k"] is None
    True
    """
    z = _finite_real("z", z)
    if z > 0:
        raise ValueError(f"z: the zero must lie in the left half-plane or at 0 (z ≤ 0), got {z}")
    from rootstab_lib.rootlocus import RootLocus

    zq = Fraction(z).limit_denominator(10 ** 6)
    rl = RootLocus([1, 3, 2, 0], [1, -zq])
    a_star = -(3 + z) / 2
    notes = []
    if z in (0.0, -1.0, -2.0):
        notes.append(f"zero on the pole p = {_fmt(z)}: that root stays there for every ρ")
    if z < -3:
        x = 2 * z / (3 + z)
        omega_k, rho_k = math.sqrt(x), -6 / (3 + z)
        crit = f"ω_k = √(2z/(3+z)) = {_fmt(omega_k)}, ρ_k = −6/(3+z) = {_fmt(rho_k)}"
    elif z == -3:
        omega_k = rho_k = None
        crit = "T(x) ≡ −6 (degenerate: vertical asymptotes on the jω axis), no crossing"
    else:
        omega_k = rho_k = None
        crit = f"ω_k² = 2z/(3+z) = {_fmt(2 * z / (3 + z))} ≤ 0: no crossing for ω > 0"
    intervals = rl.stability_intervals()
    rho_max = 60.0
    traces = _locus_traces(rl, rho_max)
    traces.append(markers([0, -1, -2], [0, 0, 0], name="poles (ρ = 0)",
                          marker={"symbol": "x", "size": 10, "color": "black"}))
    traces.append(markers([z], [0], name="zero", marker={"symbol": "circle-open", "size": 11,
                                                          "color": "black"}))
    ys = np.array([-6.0, 6.0])
    traces.append(line([a_star, a_star], ys, name="asymptotes ρ > 0",
                       line={"dash": "dot", "color": "#009E73"}))
    traces.append(line([a_star - 6, a_star + 6], [0, 0], name="asymptotes ρ < 0",
                       line={"dash": "dot", "color": "#CC79A7"}))
    if omega_k is not None:
        traces.append(markers([0, 0], [omega_k, -omega_k], name="critical points",
                              marker={"size": 10, "color": "#E69F00"}))
    msg = f"z = {z:.6g}: a* = −(3+z)/2 = {_fmt(a_star)}; {crit}; " \
          f"{_intervals_text(intervals)}"
    if notes:
        msg += "; " + "; ".join(notes)
    return Frame(traces, message=msg,
                 layout={"xaxis": {"range": [-8, 3], "title": "Re p"},
                         "yaxis": {"range": [-6, 6], "title": "Im p"}},
                 data={"a_star": a_star, "omega_k": omega_k, "rho_k": rho_k,
                       "intervals": intervals})


_SLIDER_SYSTEMS = ("ex32", "ex41")


_SLIDER_VIEW = {"ex32": (6.0, [-4, 2], [-4, 4]), "ex41": (3000.0, [-30, 8], [-15, 15])}


def rho_slider_frame(system: str, rho: float) -> Frame:
    """Widget: the root locus of ``system`` ("ex32" or "ex41") with the roots at ``rho``.

    Shows the number of right-half-plane roots (exact count, rational ρ) and the verdict —
    the generic :func:`rootstab_lib.widgets.root_locus_frame` on the paper's system.

    >>> rho_slider_frame("ex32", 3.0).data["rhp"]
    0
    >>> rho_slider_frame("ex32", 0.15).data["rhp"], rho_slider_frame("ex32", 1.0).data["rhp"]
    (3, 2)
    """
    if system not in _SLIDER_SYSTEMS:
        raise ValueError(f"system: must be one of {_SLIDER_SYSTEMS}, got {system!r}")
    rho = _finite_real("rho", rho)
    rho_max, xr, yr = _SLIDER_VIEW[system]
    fr = root_locus_frame(root_locus(system), rho, rho_max=rho_max, xrange=xr, yrange=yr)
    fr.message = f"{SYSTEMS[system].label}, {fr.message}"
    return fr


def _parse_coeffs(name: str, v: Any) -> list[Any]:
    if isinstance(v, str):
        try:
            out = [Fraction(t.strip()) for t in v.replace(";", ",").split(",") if t.strip()]
        except (ValueError, ZeroDivisionError) as exc:
            raise ValueError(f"{name}: cannot read coefficients from {v!r}") from exc
        return [int(c) if c.denominator == 1 else c for c in out]
    return list(v)


def table_checker_frame(cls: str, phi: Any = None, psi: Any = None) -> Frame:
    """Widget: evaluate the printed row of class ``cls`` ("5;3") on Φ, Ψ and test it.

    ``phi``/``psi``: coefficient lists or comma-separated strings ("1, 2, 3"); ``None`` or an
    empty string selects the default: the counter-example of the row (misprinted rows) or a
    fixed example.  Shows
    the critical frequencies from the printed row next to the derived ones, and for each
    printed one whether a root of F really sits on the imaginary axis there.

    >>> fr = table_checker_frame("5;3")
    >>> fr.data["printed_ok"], fr.data["derived_ok"]
    (False, True)
    """
    if not isinstance(cls, str):
        raise TypeError(f"cls: expected a string like '5;3', got {type(cls).__name__}")
    try:
        n, m = (int(t) for t in cls.replace(" ", "").split(";"))
    except ValueError as exc:
        raise ValueError(f"cls: expected 'n;m', got {cls!r}") from exc
    if (n, m) not in PRINTED_ROWS:
        raise ValueError(f"cls: class [{n};{m}] is not in Tables 2–4")
    phi = None if isinstance(phi, str) and not phi.strip() else phi
    psi = None if isinstance(psi, str) and not psi.strip() else psi
    if phi is None or psi is None:
        dphi, dpsi = COUNTEREXAMPLES.get((n, m), _default_system(n, m))
        phi = dphi if phi is None else phi
        psi = dpsi if psi is None else psi
    phi, psi = _parse_coeffs("phi", phi), _parse_coeffs("psi", psi)
    res = false_crossings(n, m, phi, psi)
    derived_checks = [(math.sqrt(x), *_axis_distance(phi, psi, math.sqrt(x)))
                      for x in res["derived_x"]]
    tol = 1e-7
    printed_ok = all(d <= tol for _, _, d in res["checks"])
    derived_ok = all(d <= tol for _, _, d in derived_checks)
    traces = []
    for label, checks, color, y in (("printed row", res["checks"], "#D55E00", 1.0),
                                    ("derived T", derived_checks, "#0072B2", 0.0)):
        xs = [c[0] for c in checks]
        ds = [max(c[2], 1e-17) for c in checks]
        traces.append(markers(xs, ds, name=f"{label}: ω_k", marker={"size": 12,
                                                                  "color": color,
                                                                  "symbol": "diamond"
                                                                  if y else "circle"}))
    traces.append(line([0, max([c[0] for c in res["checks"] + derived_checks] + [1]) * 1.2],
                       [tol, tol], name="on the axis below this line",
                       line={"dash": "dot", "color": "gray"}))

    def lst(ch: list[tuple[float, float, float]]) -> str:
        return ", ".join(f"ω={_fmt(w)} (ρ={_fmt(r)}, {'on axis' if d <= tol else 'NO root'})"
                         for w, r, d in ch) or "none"

    rho_checks = rho_formula_check(n, m, phi, psi) if derived_checks else []
    rho_ok = [all(d <= tol for d in [c["distance"][k] for c in rho_checks])
              for k in range(len(PRINTED_ROWS[(n, m)].rho))]
    rho_txt = ", ".join(f"({k + 1}) {'right' if ok else 'WRONG'}" for k, ok in enumerate(rho_ok))
    msg = (f"[{n};{m}] Φ={phi}, Ψ={psi}. Printed row: {lst(res['checks'])}. "
           f"Derived: {lst(derived_checks)}. Printed −ρ_k formulas at the true ω_k: "
           f"{rho_txt or '—'}")
    return Frame(traces, message=msg,
                 layout={"xaxis": {"title": "critical frequency ω"},
                         "yaxis": {"type": "log", "title": "distance of nearest root from jω",
                                   "range": [-17, 1]}},
                 data={"printed": res["checks"], "derived": derived_checks,
                       "printed_ok": printed_ok, "derived_ok": derived_ok, "rho_ok": rho_ok})


def _default_system(n: int, m: int) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """A fixed concrete system for a correct row: Φ with a small RHP-crossing family."""
    phi = tuple([1] + [((3 * k + 1) % 7) + 1 for k in range(n)])
    psi = tuple([1] + [((2 * k + 3) % 5) - 1 for k in range(m)])
    return phi, psi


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

    >>> v = reproduce_printed()
    >>> round(v["ex31e.rho_k"], 12), round(v["ex32.rho_k2"], 6)
    (3.0, 2.266667)
    """
    out: dict[str, float] = {}
    # [3;1] cases
    for k in ("ex31a", "ex31b", "ex31c", "ex31d", "ex31e"):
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
