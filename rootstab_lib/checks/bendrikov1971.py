r"""Checks of every number and formula Bendrikov & Fonseca Araujo (1971) print.

The records are :mod:`rootstab_lib.papers.bendrikov1971`; the systems and the derivation of
the eliminant are :mod:`rootstab_lib.models.bendrikov1971` and :mod:`rootstab_lib.rootlocus`.

* :func:`printed_values` — every printed number recomputed
  (:func:`rootstab_lib.models.bendrikov1971.reproduce_printed`);
* :func:`check_row` — a printed row of Tables 2–4, parsed from its sympy text
  (:func:`row_exprs`), entry by entry against the generic eliminant; :func:`check_table1` —
  Table 1 cell by cell; :func:`printed_ci` — eq. (9) as printed;
* :func:`false_crossings`, :func:`rho_formula_check` — the printed rows evaluated on the
  concrete counter-example systems :data:`COUNTEREXAMPLES`;
* Tables 2–4 as a whole and the printed stability statements are checked in
  :mod:`rootstab_lib.checks.bendrikov1971_tables`;
* :func:`formula_outcomes` — one :class:`~rootstab_lib.checks.Outcome` per
  :data:`rootstab_lib.papers.bendrikov1971.FORMULAS` record, for the registry.

Examples
--------
>>> check_row(5, 3).wrong
['E']
>>> formula_outcomes()["table4.5;3.E"].verdict
'misprint'
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.checks import Outcome, parse
from rootstab_lib.models import bendrikov1971 as M
from rootstab_lib.models.bendrikov1971 import W, X
from rootstab_lib.papers import bendrikov1971 as P

__all__ = [
    "row_exprs",
    "EntryCheck",
    "RowCheck",
    "check_row",
    "printed_ci",
    "Eq9Check",
    "eq9_check",
    "Table1Cell",
    "check_table1",
    "evaluate_row",
    "axis_distance",
    "FalseCrossings",
    "false_crossings",
    "RhoFormulaCheck",
    "rho_formula_check",
    "COUNTEREXAMPLES",
    "printed_values",
    "formula_outcomes",
]

_A = sp.symbols("a0:9")
_B = sp.symbols("b0:9")


def _class(n: Any, m: Any) -> tuple[int, int]:
    for name, v in (("n", n), ("m", m)):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)):
            raise TypeError(f"{name}: must be an integer, got {type(v).__name__}")
    n, m = int(n), int(m)
    if (n, m) not in P.PRINTED_ROWS:
        raise ValueError(f"n, m: class [{n};{m}] is not in Tables 2–4")
    return n, m


def row_exprs(n: int, m: int) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """The printed row [n; m] of Tables 2–4 parsed: (T coefficients, −ρ_k expressions).

    The T coefficients are highest power first; Table 2 prints the root ω_k² instead, returned
    as ``[den, −num]`` of the printed fraction.  The −ρ_k are functions of ``w`` = ω_k.  All
    of a0…a8, b0…b8 are known names (a misprint may name a coefficient the class lacks: [6;1]
    G has b6).

    Parameters
    ----------
    n, m : int
        A class of :data:`rootstab_lib.papers.bendrikov1971.PRINTED_ROWS`.

    Returns
    -------
    tuple of two lists of sympy.Expr

    Raises
    ------
    TypeError, ValueError
        If ``n``, ``m`` are not integers or not a row of Tables 2–4.

    Examples
    --------
    >>> row_exprs(3, 1)[0]
    [-a0*b1 + a1*b0, a2*b1 - a3*b0]
    """
    n, m = _class(n, m)
    row = P.PRINTED_ROWS[(n, m)]
    names = {str(v): v for v in (*_A, *_B)}
    names["w"] = W

    def sym(text: str) -> sp.Expr:
        return sp.sympify(text, locals=names)

    if row.omega2:
        num, den = sp.fraction(sp.together(sym(row.omega2)))
        coeffs = [den, -num]
    else:
        coeffs = [sym(t) for t in row.coeffs]
    return coeffs, [sym(t) for t in row.rho]


@dataclass(frozen=True)
class EntryCheck:
    """One printed entry against λ × the derived one.

    Parameters
    ----------
    name : str
        ``"ω_k²"``, ``"A"``…``"G"`` or ``"−ρ_k (k)"``.
    printed, derived : sympy.Expr
        The printed entry and λ × the derived one.
    ok : bool
        Whether they are identical.

    Examples
    --------
    >>> e = [e for e in check_row(5, 3).entries if e.name == "E"][0]   # Table 4, row [5; 3]
    >>> e.printed, e.ok
    (a0*b3 + a1*b2 - a2*b1 + a3*b0, False)
    """

    name: str
    printed: sp.Expr
    derived: sp.Expr  # already multiplied by the row factor
    ok: bool


@dataclass(frozen=True)
class RowCheck:
    """A printed row of Tables 2–4 checked entry by entry.

    ``factor`` λ is the normalisation the row uses: printed = λ × derived coefficient of T.
    ``entries`` are in the order of
    :attr:`rootstab_lib.papers.bendrikov1971.PrintedRow.entry_names`.

    Parameters
    ----------
    n, m : int
        The class.
    table : int
        The table (2, 3 or 4).
    factor : sympy.Expr
        The row factor λ.
    entries : tuple of EntryCheck
        One per printed entry.

    Examples
    --------
    >>> r = check_row(5, 3)
    >>> r.table, r.factor, r.ok, r.wrong
    (4, 1, False, ['E'])
    """

    n: int
    m: int
    table: int
    factor: sp.Expr
    entries: tuple[EntryCheck, ...]

    @property
    def ok(self) -> bool:
        """Whether every entry is right."""
        return all(e.ok for e in self.entries)

    @property
    def wrong(self) -> list[str]:
        """Names of the wrong entries."""
        return [e.name for e in self.entries if not e.ok]


def _is_zero(e: sp.Expr) -> bool:
    return sp.cancel(sp.together(sp.expand(e))) == 0


def check_row(n: int, m: int) -> RowCheck:
    """Check the printed row [n; m] of Tables 2–4 entry by entry against the derivation.

    Derived coefficients: :func:`rootstab_lib.models.bendrikov1971.derived_T_coeffs` (the
    generic eliminant); printed ones: :func:`row_exprs`.  The row factor λ
    is the ratio printed/derived shared by most coefficient entries (so one misprinted entry
    cannot change λ); an entry is right iff printed − λ·derived = 0 identically.  Table 2
    prints the root ω_k² instead, compared with −c_0/c_1.  Each printed −ρ_k expression must
    equal ``U_Φ/U_Ψ`` or ``V_Φ/V_Ψ`` (:func:`rootstab_lib.rootlocus.critical_parameter_ratios`)
    identically, or — a closed form of Table 2 — at ω_k² = the root of T.  The [n; 0] rows are
    printed for Ψ = 1 and are checked with b0 = 1.

    Parameters
    ----------
    n, m : int
        A class of Tables 2–4.

    Returns
    -------
    RowCheck

    Raises
    ------
    TypeError, ValueError
        If ``n``, ``m`` are not integers or not a row of Tables 2–4.

    Examples
    --------
    >>> check_row(3, 2).factor
    -1
    >>> check_row(5, 3).wrong
    ['E']
    """
    from rootstab_lib.rootlocus import critical_parameter_ratios

    n, m = _class(n, m)
    row = P.PRINTED_ROWS[(n, m)]
    printed, printed_rho = row_exprs(n, m)
    b0_one = {_B[0]: 1} if m == 0 else {}
    derived = [sp.expand(c.subs(b0_one)) for c in M.derived_T_coeffs(n, m)]
    entries: list[EntryCheck] = []
    if row.table == 2:
        x_root = sp.cancel(-derived[1] / derived[0])
        pe = sp.sympify(row.omega2, locals={str(v): v for v in (*_A, *_B)})
        factor = sp.Integer(1)
        entries.append(EntryCheck("ω_k²", pe, x_root, _is_zero(pe - x_root)))
    else:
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
    for k, pe in enumerate(printed_rho):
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


def printed_ci(n: int, m: int, i: int) -> sp.Expr:
    r"""Eq. (9)'s general coefficient **as printed**, parsed from its record:
    :math:`c_i = (-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+i)-(2i+1)}`.

    Coefficients with an index out of range are taken as zero.  The printed b index does not
    depend on j — a misprint (erratum ``bendrikov-eq9-ci-index``); compare
    :func:`rootstab_lib.models.bendrikov1971.corrected_ci`.

    Parameters
    ----------
    n, m : int
        The class [n; m].
    i : int
        Index of the coefficient (power of x), ``>= 0``.

    Returns
    -------
    sympy.Expr
        In the symbols of :func:`rootstab_lib.models.bendrikov1971.coefficient_symbols`.

    Raises
    ------
    TypeError, ValueError
        For a bad class or a negative / non-integer ``i``.

    Examples
    --------
    >>> printed_ci(2, 1, 0)          # class [2; 1]: wrong b index
    -a1*b0 + a2*b0
    """
    a, b = M.coefficient_symbols(n, m)
    if isinstance(i, bool) or not isinstance(i, int) or i < 0:
        raise ValueError(f"i: must be a nonnegative integer, got {i!r}")
    fa, fb = sp.Function("a"), sp.Function("b")
    nn, mm, ii, jj = sp.symbols("n m i j", integer=True)
    e = parse(P.FORMULAS["eq9.c_i"], {"a": fa, "b": fb, "n": nn, "m": mm, "i": ii, "j": jj})
    e = e.subs({nn: n, mm: m, ii: i}).doit()

    def coef(seq: Sequence[sp.Expr], k: Any) -> sp.Expr:
        k = int(k)
        return seq[k] if 0 <= k < len(seq) else sp.Integer(0)

    e = e.replace(fa, lambda k: coef(a, k)).replace(fb, lambda k: coef(b, k))
    return sp.expand(e)


@dataclass(frozen=True)
class Table1Cell:
    """One cell of Table 1 against the computation.

    Parameters
    ----------
    n, m : int or str
        The class (for the last two columns: a label).
    printed : int or str
        The printed entry.
    derived : int or str
        Degree of the symbolic eliminant
        (:func:`rootstab_lib.models.bendrikov1971.eliminant_degree`).
    library : int or str
        The library's closed formula.
    ok : bool
        ``printed == derived == library``.
    row : int
        The row n − m of Table 1.

    Examples
    --------
    >>> check_table1()[0]
    Table1Cell(n=1, m=1, printed=0, derived=0, library=0, ok=True, row=0)
    """

    n: int | str
    m: int | str
    printed: int | str
    derived: int | str
    library: int | str
    ok: bool
    row: int = 0


@functools.cache
def check_table1(progress: Callable[[int, int], object] | None = None,
                 ) -> tuple[Table1Cell, ...]:
    """Table 1 cell by cell: the printed f (or h for [n; 0]) against the computed degree.

    Each cell is a :class:`Table1Cell`; ``derived`` is
    :func:`eliminant_degree` (degree of the symbolic eliminant), ``library`` is
    :func:`rootstab_lib.rootlocus.critical_frequency_degree` (the closed formula (11)); ``ok``
    needs all three equal.  The last two columns are checked too: the "f" column (f = n − c on
    the whole row) and the "h" column (h = degree of T for [n − m; 0] = the number of
    asymptote pairs that can cross the axis, :func:`asymptote_pairs_h`).

    The symbolic eliminants (the degree of T, eq. (8) of Bendrikov & Fonseca Araujo 1971, of
    each of the 103 classes the table needs) are the slow part: they are computed first, one
    class per step, reporting to ``progress``.

    Parameters
    ----------
    progress : callable, optional
        Called as ``progress(done, total)`` after each class's eliminant (``total`` = the
        number of classes), e.g. the bar of :func:`rootstab_lib.viz.progress`.

    Returns
    -------
    tuple of Table1Cell

    Raises
    ------
    TypeError
        If ``progress`` is neither callable nor None.

    Examples
    --------
    >>> cells = check_table1()
    >>> len(cells), all(c.ok for c in cells)
    (129, True)
    >>> steps = []
    >>> _ = check_table1(progress=lambda done, total: steps.append((done, total)))
    >>> steps[0], steps[-1]
    ((1, 103), (103, 103))
    """
    from rootstab_lib.rootlocus import critical_frequency_degree
    from rootstab_lib.validation import callback

    progress = callback(progress, "progress")
    TABLE1 = P.TABLE1  # noqa: N806
    eliminant_degree, asymptote_pairs_h = M.eliminant_degree, M.asymptote_pairs_h

    # every class of the table's rows (the f column needs all eight; [k; 0] is the h column)
    needed = sorted((m + k, m) for k in TABLE1 for m in range(8) if m + k >= 1)
    for i, (n, m) in enumerate(needed):
        eliminant_degree(n, m)   # cached: the loop below reads them
        if progress is not None:
            progress(i + 1, len(needed))

    cells = []
    for k, (row, f_of_n, h) in TABLE1.items():
        for m, printed in enumerate(row):
            n = m + k
            if printed is None:
                continue
            derived = eliminant_degree(n, m)
            library = int(critical_frequency_degree(n, m))
            cells.append(Table1Cell(n, m, printed, derived, library,
                                    printed == derived == library, k))
        c = int(f_of_n.split("-")[1])
        ok_f = all(eliminant_degree(m + k, m) == m + k - c for m in range(8) if m + k >= 1)
        h_derived = eliminant_degree(k, 0) if k >= 1 else 0
        h_asy = asymptote_pairs_h(k + 1, 1) if k >= 1 else 0
        cells.append(Table1Cell(f"{f_of_n}", f"row n−m={k}: f column", f_of_n,
                                f_of_n if ok_f else "≠", f_of_n, ok_f, k))
        cells.append(Table1Cell(k, "h column", h, h_derived, h_asy, h == h_derived == h_asy, k))
    return tuple(cells)


def evaluate_row(n: int, m: int, phi: Sequence[Any], psi: Sequence[Any], *,
                 printed: bool = True) -> list[sp.Expr]:
    """The printed (or derived) T coefficients of row [n; m] evaluated on concrete Φ, Ψ.

    Exact for exact input.  [n; 0] rows are evaluated with Ψ scaled to b0 = 1 as printed.

    Parameters
    ----------
    n, m : int
        A class of Tables 2–4.
    phi, psi : sequence
        Coefficients of Φ and Ψ (highest power first), of degrees n and m.
    printed : bool
        The printed row (default) or the derived eliminant.

    Returns
    -------
    list of sympy numbers
        The T coefficients, highest power first.

    Raises
    ------
    TypeError, ValueError
        For a class not in Tables 2–4 or coefficients of the wrong degrees.

    Examples
    --------
    >>> evaluate_row(3, 1, [1, 3, 2, 0], [1, 5])          # case д): Table 2 gives [den, −num]
    [-2, 10]
    """
    from rootstab_lib.poly import as_coeffs

    n, m = _class(n, m)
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
    exprs = row_exprs(n, m)[0] if printed else M.derived_T_coeffs(n, m)
    return [sp.nsimplify(e.subs(sub)) if cphi.exact and cpsi.exact else sp.Float(e.subs(sub))
            for e in exprs]


def axis_distance(phi: Sequence[Any], psi: Sequence[Any], omega: float) -> tuple[float, float]:
    """For a trial critical frequency ω: the least-squares ρ and the distance of F's nearest
    root to the point jω (relative to ω) — zero iff a root really sits at jω.

    Parameters
    ----------
    phi, psi : sequence of float
        Coefficients of Φ and Ψ, highest power first.
    omega : float
        The trial frequency, > 0.

    Returns
    -------
    tuple of float
        ``(rho, distance)``; ``(inf, inf)`` if Ψ(jω) = 0 ≠ Φ(jω) (no ρ puts a root at jω).

    Raises
    ------
    TypeError, ValueError
        If ``omega`` is not a finite positive real number.

    Examples
    --------
    >>> rho, d = axis_distance([1, 3, 2, 0], [1, 5], 5 ** 0.5)   # case д): ω_k = √5, ρ_k = 3
    >>> round(rho, 12), d < 1e-12
    (3.0, True)
    """
    if isinstance(omega, bool) or not isinstance(omega, (int, float, np.integer, np.floating)):
        raise TypeError(f"omega: must be a real number, got {type(omega).__name__}")
    if not (math.isfinite(omega) and omega > 0):
        raise ValueError(f"omega: must be finite and > 0, got {omega!r}")
    ph = np.polyval(np.asarray(phi, float), 1j * omega)
    ps = np.polyval(np.asarray(psi, float), 1j * omega)
    if ps == 0:  # Ψ(jω) = 0: jω is a root for every ρ (Φ(jω) = 0 too) or for none
        return (0.0, 0.0) if ph == 0 else (math.inf, math.inf)
    rho = -float(np.real(ph * np.conj(ps)) / abs(ps) ** 2)
    f = np.polyadd(np.asarray(phi, float), rho * np.asarray(psi, float))
    r = np.roots(f)
    d = float(np.min(np.abs(r - 1j * omega)))
    return rho, d / max(omega, 1e-300)


@dataclass(frozen=True)
class FalseCrossings:
    """The printed row's "critical frequencies" on a concrete system (see :func:`false_crossings`).

    Parameters
    ----------
    printed_x, derived_x : list of float
        Positive roots x = ω² of the printed and of the derived T.
    checks : list of tuple
        ``(ω*, ρ*, d)`` for every printed root.

    Examples
    --------
    >>> r = false_crossings(5, 3, *COUNTEREXAMPLES[(5, 3)])
    >>> [round(x, 6) for x in r.printed_x], [round(x, 6) for x in r.derived_x]
    ([1.0], [0.650165])
    """

    printed_x: list[float]
    derived_x: list[float]
    checks: list[tuple[float, float, float]]


def false_crossings(n: int, m: int, phi: Sequence[Any], psi: Sequence[Any]) -> FalseCrossings:
    """Evaluate printed row [n; m] on a concrete system and test its "critical frequencies".

    Returns a :class:`FalseCrossings` whose ``checks`` list, for every
    positive root x* of the *printed* T, ``(ω*, ρ*, d)`` with ρ* the least-squares ρ at jω*
    and d the relative distance of the nearest root of F(·, ρ*) from jω*.  A correct row gives
    d ≈ 0 (≤ 1e-8) for every root; a misprinted row gives d clearly > 0.

    Why this is a proof: a root of F sits at jω* for some real ρ iff T(ω*²) = 0; the nearest
    root's distance from jω* at the best ρ is therefore zero exactly for genuine crossings.

    Parameters
    ----------
    n, m : int
        A class of Tables 2–4.
    phi, psi : sequence
        Coefficients of the concrete Φ, Ψ (degrees n, m).

    Returns
    -------
    FalseCrossings

    Raises
    ------
    TypeError, ValueError
        As :func:`evaluate_row`.

    Examples
    --------
    >>> r = false_crossings(5, 3, *COUNTEREXAMPLES[(5, 3)])
    >>> [round(w, 6) for w, _, _ in r.checks], r.checks[0][2] > 0.1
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
        rho, d = axis_distance(phi, psi, w)
        checks.append((w, rho, d))
    return FalseCrossings(px, dx, checks)


@dataclass(frozen=True)
class RhoFormulaCheck:
    """The printed −ρ_k expressions at one true critical point (see :func:`rho_formula_check`).

    Parameters
    ----------
    omega, rho : float
        The true critical point.
    printed_rho : list of float
        ρ given by each printed expression.
    distance : list of float
        For each, the relative distance of F's nearest root from jω at that ρ.

    Examples
    --------
    >>> c = rho_formula_check(4, 4, *COUNTEREXAMPLES[(4, 4)])[0]
    >>> round(c.omega, 6), [round(r, 6) for r in c.printed_rho]
    (0.643942, [1.36922, 0.767208])
    """

    omega: float
    rho: float
    printed_rho: list[float]
    distance: list[float]


def rho_formula_check(n: int, m: int, phi: Sequence[Any],
                      psi: Sequence[Any]) -> list[RhoFormulaCheck]:
    """Evaluate each printed −ρ_k expression of row [n; m] at the true critical frequencies.

    For every critical point ω_k > 0 of the concrete family (generic library), a
    :class:`RhoFormulaCheck`: the true ρ_k, the ρ given by each printed expression (−value),
    and for each the relative distance of the nearest root of F at that ρ from jω_k (≈ 0 iff
    the printed expression is right there).

    Parameters
    ----------
    n, m : int
        A class of Tables 2–4.
    phi, psi : sequence
        Coefficients of the concrete Φ, Ψ (degrees n, m).

    Returns
    -------
    list of RhoFormulaCheck

    Raises
    ------
    TypeError, ValueError
        For a class not in Tables 2–4 or coefficients of another class.

    Examples
    --------
    >>> c = rho_formula_check(4, 4, *COUNTEREXAMPLES[(4, 4)])
    >>> [d < 1e-9 for d in c[0].distance]      # the second printed fraction is wrong
    [True, False]
    """
    from rootstab_lib.rootlocus import RootLocus

    n, m = _class(n, m)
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
        for e in row_exprs(n, m)[1]:
            r = -float(e.subs(sub).subs(W, pt.omega))
            f = np.polyadd(np.asarray(phi, float), r * np.asarray(psi, float))
            d = float(np.min(np.abs(np.roots(f) - 1j * pt.omega))) / pt.omega
            vals.append(r)
            dist.append(d)
        out.append(RhoFormulaCheck(pt.omega, pt.rho, vals, dist))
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


def printed_values() -> dict[str, float]:
    """Every printed number recomputed (record key → value).

    Returns
    -------
    dict
        :func:`rootstab_lib.models.bendrikov1971.reproduce_printed` (cached here).

    Examples
    --------
    >>> printed_values()["ex31e.rho_k"]
    3.0
    """
    return dict(_reproduced())


@functools.cache
def _reproduced() -> tuple[tuple[str, float], ...]:
    return tuple(M.reproduce_printed().items())


@dataclass(frozen=True)
class Eq9Check:
    """Eq. (9) of Bendrikov & Fonseca Araujo 1971 against the generic eliminant, n ≤ 8, m ≤ n.

    The result of :func:`eq9_check`.

    Parameters
    ----------
    classes : int
        Number of classes checked (44).
    corrected_right : int
        Classes on which the corrected c_i equal every coefficient of the eliminant.
    printed_wrong : tuple of (int, int)
        Classes on which some printed c_i differs.

    Examples
    --------
    >>> e = eq9_check()
    >>> e.corrected_right == e.classes, (2, 1) in e.printed_wrong
    (True, True)
    """

    classes: int
    corrected_right: int
    printed_wrong: tuple[tuple[int, int], ...]


@functools.cache
def eq9_check() -> Eq9Check:
    """Eq. (9) as printed (:func:`printed_ci`) and corrected
    (:func:`rootstab_lib.models.bendrikov1971.corrected_ci`) against the eliminant.

    The eliminant's coefficients are :func:`rootstab_lib.rootlocus.critical_frequency_coefficients`
    (the generic library), on every class n ≤ 8, 0 ≤ m ≤ n.

    Returns
    -------
    Eq9Check

    Examples
    --------
    >>> e = eq9_check()
    >>> e.classes, e.corrected_right, len(e.printed_wrong)
    (44, 44, 44)
    """
    from rootstab_lib.rootlocus import critical_frequency_coefficients

    good, bad, classes = 0, [], 0
    for n in range(1, 9):
        for m in range(n + 1):
            classes += 1
            lib = critical_frequency_coefficients(n, m)
            good += all(sp.expand(M.corrected_ci(n, m, i) - c) == 0 for i, c in enumerate(lib))
            if any(sp.expand(printed_ci(n, m, i) - c) != 0 for i, c in enumerate(lib)):
                bad.append((n, m))
    return Eq9Check(classes, good, tuple(bad))


def _eq9_outcome() -> Outcome:
    e = eq9_check()
    residual = sp.expand(printed_ci(2, 1, 0) - M.corrected_ci(2, 1, 0))
    return Outcome("misprint" if e.printed_wrong else "verified",
                   computed=M.corrected_ci(2, 1, 0), residual=residual,
                   note=f"printed c_i differ from the eliminant for {len(e.printed_wrong)} of "
                        f"the {e.classes} classes n ≤ 8 (e.g. [2;1] c_0: printed − derived = "
                        f"{residual})")


@functools.cache
def formula_outcomes() -> dict[str, Outcome]:
    """One outcome per record of :data:`rootstab_lib.papers.bendrikov1971.FORMULAS`.

    Tables 2–4 entries: :func:`check_row`; eq. (9): :func:`printed_ci` against the derived
    eliminant for every class n ≤ 8; Table 1 rows: :func:`check_table1`.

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
    >>> o = formula_outcomes()
    >>> o["table4.7;1.F"].verdict, o["table3.3;2.B"].verdict
    ('misprint', 'verified')
    """
    out: dict[str, Outcome] = {}
    for (n, m), row in P.PRINTED_ROWS.items():
        rc = check_row(n, m)
        for name, entry in zip(row.entry_names, rc.entries, strict=True):
            out[P.formula_key(n, m, name)] = Outcome(
                "verified" if entry.ok else "misprint", computed=entry.derived,
                residual=sp.simplify(entry.printed - entry.derived),
                note=f"printed − λ·derived (λ = {rc.factor}) for {entry.name}")
    out["eq9.c_i"] = _eq9_outcome()
    cells = check_table1()
    for k in P.TABLE1:
        row_cells = [c for c in cells if c.row == k]
        wrong = [c for c in row_cells if not c.ok]
        out[f"table1.row{k}"] = Outcome(
            "verified" if not wrong else "misprint",
            note=f"{len(row_cells)} cells: printed = eliminant degree = closed formula (11)"
                 + (f"; wrong: {wrong}" if wrong else ""))
    missing = set(P.FORMULAS) - set(out)
    if missing:
        raise RuntimeError(f"no check for {sorted(missing)}")
    return out
