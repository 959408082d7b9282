r"""One registry that re-checks every record of :mod:`rootstab_lib.papers` with the library.

:mod:`rootstab_lib.papers` holds what the four papers *print* (data only): numbers as
:class:`~rootstab_lib.papers.Printed` records, formulas and claims as
:class:`~rootstab_lib.papers.PrintedFormula` records, misprints as
:class:`~rootstab_lib.papers.Erratum` records.  This package recomputes every one of them
with the library (:mod:`rootstab_lib.models` and the generic modules) and returns a typed
:class:`CheckResult`:

* a :class:`~rootstab_lib.papers.Printed` number is recomputed and compared at the printed
  precision (:func:`rootstab_lib.papers.compare`): verdict ``"reproduced"``, ``"truncated"``
  or ``"differs"``;
* a :class:`~rootstab_lib.papers.PrintedFormula` is re-derived (sympy, exact) and compared
  with the printed expression: verdict ``"verified"``, ``"misprint"`` or ``"incomplete"``.

A record is *right* when the computed verdict is the one the record expects
(:attr:`CheckResult.ok`); a printed formula known to be a misprint must be found *wrong* by
its check, and its erratum is linked (:attr:`CheckResult.erratum`).  The keys of the registry
are ``"<paper>/<record key>"``.  One module per paper, ``rootstab_lib.checks.<paper>``, does
the recomputation; each provides ``printed_values()`` (record key → computed number) and
``formula_outcomes()`` (record key → :class:`Outcome`), both cached.  The registry feeds the
book's errata appendix (:func:`errata_report`) and ``tests/test_checks.py`` (one test per
record).

Imports flow one way: ``papers ← checks → models → generic``.

Examples
--------
>>> r = check("borovoy1990/3.2-B")
>>> r.verdict, r.ok, r.erratum
('misprint', True, 'borovoy-eq3.2-B')
>>> check("bendrikov1971/ex12_0.rho_k3").verdict
'differs'
"""

from __future__ import annotations

import functools
import importlib
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from rootstab_lib.papers import (
    PAPERS,
    Printed,
    PrintedFormula,
    compare,
    errata_markdown,
    load_paper,
)

__all__ = [
    "Outcome",
    "CheckResult",
    "records",
    "record",
    "check",
    "check_paper",
    "results_table",
    "parse",
    "errata_records",
    "errata_report",
]

Record = Printed | PrintedFormula

#: Function names a printed ``expr`` may use besides the given symbols.
_SYMPY_NAMES = frozenset({"Sum", "Matrix", "exp", "log"})


@dataclass(frozen=True)
class Outcome:
    """What a paper's formula check finds for one :class:`~rootstab_lib.papers.PrintedFormula`.

    Parameters
    ----------
    verdict : str
        ``"verified"``, ``"misprint"`` or ``"incomplete"``.
    computed : object
        The derived value the printed formula is compared with (a sympy expression, a number,
        or ``None`` for a claim).
    residual : object
        Derived minus printed (exactly 0 for a verified identity), or ``None``.
    note : str
        One line saying what was computed.

    Examples
    --------
    >>> Outcome("verified", note="B(l3 γ1) = 0").verdict
    'verified'
    """

    verdict: str
    computed: Any = None
    residual: Any = None
    note: str = ""


@dataclass(frozen=True)
class CheckResult:
    """The result of re-checking one record of the registry.

    Parameters
    ----------
    key : str
        Registry key ``"<paper>/<record key>"``.
    kind : str
        ``"printed"`` (a number) or ``"formula"``.
    verdict : str
        The verdict the check computed.
    expected : str
        The verdict the record expects.
    computed : object
        The recomputed value (float for a number; sympy expression or ``None`` for a formula).
    residual : object
        Computed minus printed (float, sympy expression, or ``None``).
    note : str
        What was computed (one line).
    erratum : str
        The erratum the record links (``""`` if none).

    Examples
    --------
    >>> r = check("koryukin2014/link1_normalised_printed")
    >>> r.kind, r.verdict, r.ok
    ('formula', 'misprint', True)
    """

    key: str
    kind: str
    verdict: str
    expected: str
    computed: Any
    residual: Any
    note: str
    erratum: str

    @property
    def ok(self) -> bool:
        """Whether the computed verdict is the one the record expects."""
        return self.verdict == self.expected


class _Steps(dict):
    """A dict of check results that reports ``progress(len(self), total)`` on each new key.

    The long sympy checks (``design_residuals``, Borovoy's formula checks) fill one of these
    key by key, so that a progress bar (:func:`rootstab_lib.viz.progress`) grows with them.
    """

    def __init__(self, progress: Callable[[int, int], object] | None, total: int) -> None:
        super().__init__()
        self.progress, self.total = progress, total

    def __setitem__(self, key: Any, value: Any) -> None:
        new = key not in self
        super().__setitem__(key, value)
        if new and self.progress is not None:
            self.progress(min(len(self), self.total), self.total)


def _paper_records(paper: str) -> dict[str, Record]:
    module = load_paper(paper)
    out: dict[str, Record] = {}
    for k, r in getattr(module, "PRINTED", {}).items():
        out[f"{paper}/{k}"] = r
    for k, r in getattr(module, "FORMULAS", {}).items():
        key = f"{paper}/{k}"
        if key in out:
            raise RuntimeError(f"{paper}: key {k!r} is both a Printed and a PrintedFormula")
        out[key] = r
    return out


def _check_paper_name(paper: Any) -> str:
    if not isinstance(paper, str):
        raise TypeError(f"paper: must be a string, got {type(paper).__name__}")
    if paper not in PAPERS:
        raise ValueError(f"paper: must be one of {sorted(PAPERS)}, got {paper!r}")
    return paper


def records(paper: str | None = None) -> dict[str, Record]:
    """Every record of the registry (or of one paper), keyed ``"<paper>/<record key>"``.

    Parameters
    ----------
    paper : str, optional
        One of :data:`rootstab_lib.papers.PAPERS`; all papers if omitted.

    Returns
    -------
    dict
        Registry key → :class:`~rootstab_lib.papers.Printed` or
        :class:`~rootstab_lib.papers.PrintedFormula`, in paper order.

    Raises
    ------
    TypeError, ValueError
        If ``paper`` is not a string naming a paper.

    Examples
    --------
    >>> "borovoy1990/3.2-B" in records("borovoy1990")
    True
    >>> len(records()) > 300
    True
    """
    papers = PAPERS if paper is None else [_check_paper_name(paper)]
    out: dict[str, Record] = {}
    for p in papers:
        out.update(_paper_records(p))
    return out


def record(key: str) -> Record:
    """The record of registry key ``key`` (``"<paper>/<record key>"``).

    Parameters
    ----------
    key : str
        Registry key.

    Returns
    -------
    Printed or PrintedFormula

    Raises
    ------
    TypeError, ValueError
        If ``key`` is not a string or names no record.

    Examples
    --------
    >>> record("golubev2003/chi").value
    '0.834'
    """
    paper, rec_key = _split(key)
    recs = _paper_records(paper)
    if key not in recs:
        raise ValueError(f"key: no record {rec_key!r} in {paper}")
    return recs[key]


def _split(key: Any) -> tuple[str, str]:
    if not isinstance(key, str):
        raise TypeError(f"key: must be a string '<paper>/<record>', got {type(key).__name__}")
    paper, sep, rec_key = key.partition("/")
    if not sep or paper not in PAPERS:
        raise ValueError(f"key: must be '<paper>/<record>' with paper one of {sorted(PAPERS)}, "
                         f"got {key!r}")
    return paper, rec_key


@functools.cache
def _module(paper: str):  # noqa: ANN202 - a module
    return importlib.import_module(f"{__name__}.{paper}")


def check(key: str) -> CheckResult:
    """Re-check one record with the library.

    A :class:`~rootstab_lib.papers.Printed` number is recomputed by the paper's check module
    and compared at the printed precision (:func:`rootstab_lib.papers.compare`); a
    :class:`~rootstab_lib.papers.PrintedFormula` is re-derived and compared exactly.  The
    paper's computations are cached, so checking all records of a paper costs one
    computation.

    Parameters
    ----------
    key : str
        Registry key ``"<paper>/<record key>"`` (see :func:`records`).

    Returns
    -------
    CheckResult

    Raises
    ------
    TypeError, ValueError
        If ``key`` is not a string or names no record.
    RuntimeError
        If the paper's check module has no computation for the record.

    Examples
    --------
    >>> r = check("golubev2003/set2_k2")
    >>> r.verdict, r.ok
    ('truncated', True)
    """
    rec = record(key)
    paper, rec_key = _split(key)
    mod = _module(paper)
    if isinstance(rec, Printed):
        values = mod.printed_values()
        if rec_key not in values:
            raise RuntimeError(f"{key}: the check module computes no value for this record")
        value = values[rec_key]
        cmp = compare(rec, value)
        residual = cmp.computed - float(rec.decimal)
        return CheckResult(key, "printed", cmp.verdict, rec.expected, cmp.computed, residual,
                           rec.note, rec.erratum)
    outcomes = mod.formula_outcomes()
    if rec_key not in outcomes:
        raise RuntimeError(f"{key}: the check module has no check for this formula")
    o = outcomes[rec_key]
    return CheckResult(key, "formula", o.verdict, rec.expected, o.computed, o.residual, o.note,
                       rec.erratum)


def check_paper(paper: str, *, progress: Callable[[int, int], object] | None = None,
                ) -> list[CheckResult]:
    """Re-check every record of one paper (in record order).

    Parameters
    ----------
    paper : str
        One of :data:`rootstab_lib.papers.PAPERS`.
    progress : callable, optional
        Called as ``progress(done, total)``, ``total`` = the number of records: while the
        paper's formula checks run, if its check module reports them (Borovoy 1990's
        :func:`~rootstab_lib.checks.borovoy1990.formula_outcomes`, one step per record),
        else after each record; it ends with ``done = total``.  E.g. the bar of
        :func:`rootstab_lib.viz.progress`.

    Returns
    -------
    list of CheckResult

    Raises
    ------
    TypeError, ValueError
        If ``paper`` is not a string naming a paper, or ``progress`` is neither callable
        nor None.

    Examples
    --------
    >>> res = check_paper("golubev2003")
    >>> all(r.ok for r in res)
    True
    >>> steps = []
    >>> _ = check_paper("borovoy1990", progress=lambda done, total: steps.append(done))
    >>> steps[-1] == len(records("borovoy1990"))
    True
    """
    import inspect

    from rootstab_lib.validation import callback

    name = _check_paper_name(paper)
    progress = callback(progress, "progress")
    keys = records(name)
    if progress is None:
        return [check(k) for k in keys]
    shown = 0

    def report(done: int) -> None:
        nonlocal shown
        if done > shown:
            shown = done
            progress(done, len(keys))

    outcomes = _module(name).formula_outcomes
    if "progress" in inspect.signature(outcomes).parameters:   # the slow part, step by step
        outcomes(progress=lambda done, _total: report(min(done, len(keys))))
    out = []
    for i, k in enumerate(keys):
        out.append(check(k))
        report(i + 1)
    return out


def _fmt(v: Any) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.10g}" if math.isfinite(v) else str(v)
    text = str(v)
    return text if len(text) <= 60 else text[:57] + "…"


def results_table(results: list[CheckResult], *, printed: bool = True) -> str:
    """A markdown table of check results (where, printed, verdict, note).

    Parameters
    ----------
    results : list of CheckResult
        Results of :func:`check` / :func:`check_paper`.
    printed : bool
        Include the printed text column (default ``True``).

    Returns
    -------
    str
        A MyST/markdown table; misprints carry their erratum key.

    Raises
    ------
    TypeError
        If ``results`` is not a list of :class:`CheckResult` or ``printed`` not a bool.

    Examples
    --------
    >>> print(results_table([check("borovoy1990/3.2-A")], printed=False))
    | where | verdict | check |
    |---|---|---|
    | (3.2) | verified | z² coefficient of the eliminant |
    """
    if not isinstance(results, (list, tuple)):
        raise TypeError(f"results: must be a list of CheckResult (got {type(results).__name__})")
    if not isinstance(printed, bool):
        raise TypeError(f"printed: must be a bool (got {type(printed).__name__})")
    head = ["where"] + (["printed"] if printed else []) + ["verdict", "check"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in results:
        if not isinstance(r, CheckResult):
            raise TypeError(f"results: expected CheckResult items, got {type(r).__name__}")
        rec = record(r.key)
        text = rec.printed if isinstance(rec, PrintedFormula) else rec.value
        verdict = r.verdict + (f" ({r.erratum})" if r.erratum else "")
        cells = [rec.where] + ([text] if printed else []) + [verdict, r.note]
        lines.append("| " + " | ".join(c.replace("|", "/") for c in cells) + " |")
    return "\n".join(lines)


def parse(rec: PrintedFormula, symbols: Mapping[str, Any]) -> Any:
    """Parse the ``expr`` text of a printed formula with sympy, in the paper's notation.

    Parameters
    ----------
    rec : PrintedFormula
        The record; its ``expr`` must not be empty.
    symbols : mapping
        Name → sympy object for every name the text uses (``Rational`` is provided).

    Returns
    -------
    sympy.Expr

    Raises
    ------
    TypeError
        If ``rec`` is not a :class:`~rootstab_lib.papers.PrintedFormula`.
    ValueError
        If ``rec.expr`` is empty or names a symbol missing from ``symbols``.

    Examples
    --------
    >>> import sympy as sp
    >>> J1, J2, s, t = sp.symbols("J1 J2 sigma tau")
    >>> L2 = parse(record("borovoy1990/7-L2"), {"J1": J1, "J2": J2, "sigma": s, "tau": t})
    >>> L2.subs({J1: 2, J2: 1, s: 1, t: 1})
    1/4
    """
    import sympy as sp

    if not isinstance(rec, PrintedFormula):
        raise TypeError(f"rec: must be a PrintedFormula, got {type(rec).__name__}")
    if not rec.expr:
        raise ValueError(f"rec: formula {rec.key!r} has no expr text")
    if not isinstance(symbols, Mapping):
        raise TypeError(f"symbols: must be a mapping name -> sympy object, got "
                        f"{type(symbols).__name__}")
    loc = {"Rational": sp.Rational, "sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos,
           "tan": sp.tan, "atan": sp.atan, "pi": sp.pi, "Sum": sp.Sum, "Matrix": sp.Matrix,
           "exp": sp.exp, "log": sp.log, **dict(symbols)}
    # every identifier of the text must be given (or be one of the functions above)
    names = set(re.findall(r"[A-Za-z_][A-Za-z_0-9]*", rec.expr))
    unknown = names - set(loc) - _SYMPY_NAMES
    if unknown:
        raise ValueError(f"symbols: no symbol given for {sorted(unknown)} in {rec.key!r}")
    return sp.sympify(rec.expr, locals=loc)


def errata_records(paper: str) -> dict[str, list[str]]:
    """Erratum key → the registry keys of the records that link it (for one paper).

    Parameters
    ----------
    paper : str
        One of :data:`rootstab_lib.papers.PAPERS`.

    Returns
    -------
    dict
        Only errata linked by at least one record appear.

    Raises
    ------
    TypeError, ValueError
        If ``paper`` is not a string naming a paper.

    Examples
    --------
    >>> errata_records("borovoy1990")["borovoy-eq3.2-B"]
    ['borovoy1990/3.2-B']
    """
    out: dict[str, list[str]] = {}
    for k, r in records(_check_paper_name(paper)).items():
        if r.erratum:
            out.setdefault(r.erratum, []).append(k)
    return out


def errata_report(paper: str) -> str:
    """Markdown of a paper's errata section for the book's errata appendix.

    The errata of ``rootstab_lib.papers.<paper>`` rendered by
    :func:`rootstab_lib.papers.errata_markdown`, each with the registry records whose checks
    show it (``*records:*``; ``tests/test_checks.py`` re-checks each of them).

    Parameters
    ----------
    paper : str
        One of :data:`rootstab_lib.papers.PAPERS`.

    Returns
    -------
    str
        MyST markdown.

    Raises
    ------
    TypeError, ValueError
        If ``paper`` is not a string naming a paper.

    Examples
    --------
    >>> from rootstab_lib.papers import borovoy1990
    >>> first = errata_report("borovoy1990").splitlines()[0]
    >>> first == f"{len(borovoy1990.ERRATA)} errata recorded."
    True
    """
    module = load_paper(_check_paper_name(paper))
    errata = list(getattr(module, "ERRATA", []))
    head = f"{len(errata)} errata recorded.\n\n" if errata else ""
    return head + errata_markdown(errata, errata_records(paper))
