r"""Bendrikov & Fonseca Araujo (1971): Tables 2–4 as a whole and the printed stability statements.

The row-by-row checks of the tables are :mod:`rootstab_lib.checks.bendrikov1971`; this module
looks at what the paper states about the tables and the examples as a whole:

* :func:`table_coverage` — Tables 2–4 list every class ``[n; m]`` of their degree f of T(x)
  (eq. (11));
* :func:`row_table_markdown` — a table's rows, printed next to derived, as markdown;
* :func:`check_stability_claim` — a printed stability statement
  (:data:`rootstab_lib.papers.bendrikov1971.STABILITY_CLAIMS`) against the exact stability
  intervals of :class:`rootstab_lib.rootlocus.RootLocus`;
* :func:`interval_checks` — those intervals re-checked independently: exact Routh next to each
  bound and a brute-force root scan.

Examples
--------
>>> table_coverage()[3].complete
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from rootstab_lib.checks.bendrikov1971 import check_row
from rootstab_lib.models import bendrikov1971 as M
from rootstab_lib.papers import bendrikov1971 as P

__all__ = [
    "row_table_markdown",
    "TableCoverage",
    "table_coverage",
    "ClaimCheck",
    "check_stability_claim",
    "IntervalCheck",
    "interval_checks",
]


def row_table_markdown(table: int) -> tuple[str, dict[tuple[int, int], list[str]]]:
    """Every row of Table ``table`` (2, 3 or 4) as printed next to λ × derived, as markdown.

    One line per entry: class, the row factor λ (:func:`check_row`), the entry's name, the
    printed expression, λ × the derived one and ✓ / "✗ misprint".

    Parameters
    ----------
    table : int
        2, 3 or 4.

    Returns
    -------
    str
        A markdown table.
    dict
        Class (n, m) → names of its wrong entries (:attr:`RowCheck.wrong`).

    Raises
    ------
    ValueError
        If ``table`` is not 2, 3 or 4.

    Examples
    --------
    >>> md, wrong = row_table_markdown(4)
    >>> wrong[(5, 3)], md.splitlines()[0].startswith("| class")
    (['E'], True)
    """
    if isinstance(table, bool) or table not in (2, 3, 4):
        raise ValueError(f"table: must be 2, 3 or 4, got {table!r}")
    lines = ["| class | λ | entry | printed | derived (× λ) | |", "|---|---|---|---|---|---|"]
    wrong: dict[tuple[int, int], list[str]] = {}
    for key, row in P.PRINTED_ROWS.items():
        if row.table != table:
            continue
        rc = check_row(*key)
        wrong[key] = rc.wrong
        for i, e in enumerate(rc.entries):
            cls = f"[{key[0]};{key[1]}]" if i == 0 else ""
            lam = f"${sp.latex(rc.factor)}$" if i == 0 else ""
            lines.append(f"| {cls} | {lam} | {e.name} | ${sp.latex(e.printed)}$ | "
                         f"${sp.latex(e.derived)}$ | {'✓' if e.ok else '**✗ misprint**'} |")
    return "\n".join(lines), wrong


@dataclass(frozen=True)
class TableCoverage:
    """Which classes a table of Bendrikov 1971 lists, against every class with its degree f.

    Table 2 holds the classes with f = 1 (eq. (8) linear), Table 3 those with f = 2 (eq. (12)),
    Table 4 those with f = 3 (eq. (13)); f is eq. (11),
    :func:`rootstab_lib.rootlocus.critical_frequency_degree`.

    Parameters
    ----------
    table : int
        2, 3 or 4.
    f : int
        The degree of T the table is for (``table − 1``).
    printed : tuple of (int, int)
        The classes the table prints, in its order.
    expected : tuple of (int, int)
        Every class [n; m] (n ≥ 1, 0 ≤ m ≤ n) with that degree f, sorted by n + m, then n.

    Examples
    --------
    >>> c = table_coverage()[3]
    >>> c.f, len(c.expected), c.complete
    (2, 7, True)
    """

    table: int
    f: int
    printed: tuple[tuple[int, int], ...]
    expected: tuple[tuple[int, int], ...]

    @property
    def complete(self) -> bool:
        """Whether the table lists exactly the classes of its degree."""
        return set(self.printed) == set(self.expected) and len(self.printed) == len(
            self.expected)


def table_coverage() -> dict[int, TableCoverage]:
    """Tables 2, 3, 4 against every class whose critical-frequency equation has degree 1, 2, 3.

    f = ⌊(n + m − 1)/2⌋ (eq. (11) of Bendrikov 1971) can equal f only for
    n + m ≤ 2f + 2, so the classes with n ≤ 2f + 2 are all there are.

    Returns
    -------
    dict of int to TableCoverage
        Keys 2, 3, 4.

    Examples
    --------
    >>> cov = table_coverage()
    >>> [(t, c.f, len(c.printed), c.complete) for t, c in cov.items()]
    [(2, 1, 5, True), (3, 2, 7, True), (4, 3, 9, True)]
    """
    from rootstab_lib.rootlocus import critical_frequency_degree

    out: dict[int, TableCoverage] = {}
    for table in (2, 3, 4):
        f = table - 1
        expected = sorted(((n, m) for n in range(1, 2 * f + 3) for m in range(n + 1)
                           if critical_frequency_degree(n, m) == f),
                          key=lambda nm: (nm[0] + nm[1], nm[0]))
        printed = tuple(k for k, r in P.PRINTED_ROWS.items() if r.table == table)
        out[table] = TableCoverage(table, f, printed, tuple(expected))
    return out


@dataclass(frozen=True)
class ClaimCheck:
    """A printed stability statement of Bendrikov 1971 against the exact stability intervals.

    The result of :func:`check_stability_claim`.

    Parameters
    ----------
    key : str
        The example (a key of :data:`rootstab_lib.papers.bendrikov1971.STABILITY_CLAIMS`).
    text : str
        The printed words.
    intervals : tuple of StabilityInterval
        :meth:`rootstab_lib.rootlocus.RootLocus.stability_intervals` of the example (exact).
    verdicts : tuple of (str, str, str)
        For each printed bound: (which bound, printed, verdict) — the verdict of
        :func:`rootstab_lib.papers.compare` for a printed record, ``"reproduced"`` /
        ``"differs"`` for an exact number or ∞.
    expected : tuple of str
        The verdict each bound should have (a record's ``expected``; ``"reproduced"`` for
        numbers and ∞).

    Examples
    --------
    >>> c = check_stability_claim("ex32")
    >>> c.verdicts[0], c.ok
    (('lower', 'rho_k2', 'differs'), True)
    """

    key: str
    text: str
    intervals: tuple[Any, ...]
    verdicts: tuple[tuple[str, str, str], ...]
    expected: tuple[str, ...]

    @property
    def ok(self) -> bool:
        """Whether every bound has the verdict it should have (a misprinted bound: 'differs')."""
        return [v for _, _, v in self.verdicts] == list(self.expected)

    @property
    def right(self) -> bool:
        """Whether the printed statement is right as printed (every bound reproduced)."""
        return all(v in ("reproduced", "truncated") for _, _, v in self.verdicts)


def check_stability_claim(key: str) -> ClaimCheck:
    """Check one printed stability statement against the example's exact stable set.

    The example must have exactly one stable interval (all of the paper's examples have).  An
    ``interval`` claim compares both printed bounds with that interval's ends; a ``contains``
    claim (case а): "absolutely stable for 0 < ρ < ∞") requires the printed range to lie inside
    the interval and compares the ``boundary`` record with the interval end outside it.

    Parameters
    ----------
    key : str
        A key of :data:`rootstab_lib.papers.bendrikov1971.STABILITY_CLAIMS`.

    Returns
    -------
    ClaimCheck

    Raises
    ------
    TypeError
        If ``key`` is not a string.
    ValueError
        If ``key`` has no printed claim.

    Examples
    --------
    >>> check_stability_claim("ex12_0").right, check_stability_claim("ex41").right
    (True, False)
    """
    from rootstab_lib.papers import compare

    if not isinstance(key, str):
        raise TypeError(f"key: expected a string, got {type(key).__name__}")
    if key not in P.STABILITY_CLAIMS:
        raise ValueError(f"key: no printed stability claim for {key!r}; one of "
                         f"{sorted(P.STABILITY_CLAIMS)}")
    claim = P.STABILITY_CLAIMS[key]
    ivs = tuple(M.root_locus(key).stability_intervals())
    verdicts: list[tuple[str, str, str]] = []
    expected: list[str] = []
    if len(ivs) != 1:
        return ClaimCheck(key, claim.text, ivs, (("intervals", "1", "differs"),), ("reproduced",))
    iv = ivs[0]

    def bound(which: str, printed: Any, exact: Any, flt: float) -> None:
        if printed is None:
            verdicts.append((which, "∞", "reproduced" if exact in (sp.oo, -sp.oo) else "differs"))
            expected.append("reproduced")
        elif isinstance(printed, str):
            rec = P.PRINTED[f"{key}.{printed}"]
            verdicts.append((which, printed, compare(rec, flt).verdict))
            expected.append(rec.expected)
        else:
            verdicts.append((which, str(printed), "reproduced" if exact == printed else "differs"))
            expected.append("reproduced")

    if claim.interval is not None:
        lo, hi = claim.interval
        bound("lower", lo, iv.lower, iv.lower_float)
        bound("upper", hi, iv.upper, iv.upper_float)
    else:
        lo, hi = claim.contains if claim.contains is not None else (None, None)
        inside = (lo is None or iv.lower_float <= lo) and (hi is None or iv.upper_float >= hi)
        verdicts.append(("contains", f"({lo}, {'∞' if hi is None else hi})",
                         "reproduced" if inside else "differs"))
        expected.append("reproduced")
        outside_lower = lo is not None and iv.lower_float < lo
        end, end_f = (iv.lower, iv.lower_float) if outside_lower else (iv.upper, iv.upper_float)
        bound("boundary", claim.boundary, end, end_f)
    return ClaimCheck(key, claim.text, ivs, tuple(verdicts), tuple(expected))


@dataclass(frozen=True)
class IntervalCheck:
    """The exact stability intervals of an example re-checked two independent ways.

    The result of :func:`interval_checks`.

    Parameters
    ----------
    key : str
        The example.
    bounds : tuple of (sympy.Expr, sympy.Expr)
        The exact intervals.
    routh_ok : bool
        Exact Routh (rational arithmetic) says Hurwitz just inside and not Hurwitz just outside
        every finite bound (at ± ``eps``).
    scan_points : int
        Number of ρ of the brute-force scan.
    scan_mismatches : int
        Scan points (farther than 1e-3 relative from a bound) where "all eigenvalues of the
        companion matrix have Re < 0" disagrees with membership in an interval.

    Examples
    --------
    >>> c = interval_checks("ex31e", -5, 8)
    >>> c.routh_ok, c.scan_mismatches
    (True, 0)
    """

    key: str
    bounds: tuple[tuple[Any, Any], ...]
    routh_ok: bool
    scan_points: int
    scan_mismatches: int

    @property
    def ok(self) -> bool:
        """Both checks agree with the intervals."""
        return self.routh_ok and self.scan_mismatches == 0


def _rational_near(v: Any) -> sp.Rational:
    v = sp.sympify(v)
    return v if v.is_Rational else sp.Rational(str(sp.N(v, 40)))   # 40 digits of a surd


def interval_checks(key: str, lo: float, hi: float, num: int = 2000,
                    eps: Any = None) -> IntervalCheck:
    """Re-check the stability intervals of example ``key`` by exact Routh and a root scan.

    Exact Routh: :meth:`~rootstab_lib.rootlocus.RootLocus.is_stable` at the rationals
    bound ± ``eps`` (a bound that is a surd is replaced by its 40-digit rational, far closer
    to it than ``eps``).  Root scan: the eigenvalues of the companion matrix
    (:meth:`~rootstab_lib.rootlocus.RootLocus.branches`) on ``num`` points of [lo, hi] — a
    brute-force method that shares nothing with the critical-point computation.

    Parameters
    ----------
    key : str
        A key of :data:`rootstab_lib.models.bendrikov1971.SYSTEMS`.
    lo, hi : float
        The scanned range of ρ (lo < hi).
    num : int
        Number of scan points.
    eps : rational, optional
        Distance from a bound b of the Routh tests (default 10⁻⁶ relative to
        max(1, :math:`|b|`)).

    Returns
    -------
    IntervalCheck

    Raises
    ------
    ValueError
        If ``lo >= hi`` or ``num < 2`` (and as :func:`rootstab_lib.models.bendrikov1971.system`).

    Examples
    --------
    >>> interval_checks("ex32", -2, 8, num=400).ok
    True
    """
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise ValueError(f"lo, hi: need finite lo < hi, got {lo!r}, {hi!r}")
    if isinstance(num, bool) or not isinstance(num, int) or num < 2:
        raise ValueError(f"num: must be an integer >= 2, got {num!r}")
    rl = M.root_locus(key)
    ivs = rl.stability_intervals()
    routh = True
    for iv in ivs:
        for b, inside in ((iv.lower, 1), (iv.upper, -1)):
            if b in (sp.oo, -sp.oo):
                continue
            q = _rational_near(b)
            e = sp.Rational(1, 10**6) * max(1, abs(q)) if eps is None else sp.sympify(eps)
            routh &= rl.is_stable(q + inside * e) and not rl.is_stable(q - inside * e)
    rr = np.linspace(lo, hi, num)
    stable = rl.branches(rr).real.max(axis=1) < 0
    inside_iv = np.array([any(iv.lower_float < r < iv.upper_float for iv in ivs) for r in rr])
    ends = [e for iv in ivs for e in (iv.lower_float, iv.upper_float) if math.isfinite(e)]
    near = np.array([any(abs(r - e) < 1e-3 * max(1.0, abs(e)) for e in ends) for r in rr])
    mism = int(np.sum((stable != inside_iv) & ~near))
    return IntervalCheck(key, tuple((iv.lower, iv.upper) for iv in ivs), bool(routh), num, mism)
