"""What each paper *prints*, kept as data — one source of truth for notebooks, tests and errata.

Every number a paper prints is a :class:`Printed` record (where it is printed, the printed
digits as a string, and what kind of value it is).  A computed value is compared with a record
by :func:`compare`, which decides — from the printed digits alone — whether the computation

* ``"reproduced"``: rounds to the printed digits (``round(computed, d) == printed``);
* ``"truncated"``: does not round to them but truncates (chops) to them, i.e. the author
  truncated instead of rounding;
* ``"differs"``: neither — a misprint or an error, which must then have an :class:`Erratum`.

Every formula a paper prints is a :class:`PrintedFormula` record (where, the printed text,
the expression as sympy-parsable text in the paper's notation, what it should equal, and the
verdict our check is expected to give).  This package is *data only*: it imports nothing from
the rest of :mod:`rootstab_lib` (the checks that recompute every record live in
:mod:`rootstab_lib.checks`).

Every misprint is an :class:`Erratum` record.  The book's errata appendix is generated from
these records (:func:`errata_markdown`, called by :func:`rootstab_lib.checks.errata_report`),
so an erratum is written exactly once; the proof of each one is a computation in the chapter
notebook and a test named in ``Erratum.test``.

Examples
--------
>>> r = Printed("eq. (16)", "omega_1", "1.234")
>>> compare(r, 1.23449).verdict
'reproduced'
>>> compare(r, 1.2349).verdict
'truncated'
>>> compare(r, 1.3).verdict
'differs'
>>> compare(Printed("Table 1", "x", "-0.05"), -0.0559).verdict
'truncated'
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from decimal import ROUND_DOWN, ROUND_HALF_EVEN, ROUND_HALF_UP, Decimal, InvalidOperation

__all__ = [
    "Printed",
    "PrintedFormula",
    "Erratum",
    "Comparison",
    "compare",
    "assert_printed",
    "comparison_table",
    "errata_markdown",
    "errata_by_key",
    "PAPERS",
    "load_paper",
]

#: The papers of the book: module name → (short citation, chapter number).
PAPERS: dict[str, tuple[str, int]] = {
    "bendrikov1971": ("Bendrikov & Fonseca Araujo 1971", 1),
    "borovoy1990": ("Borovoy 1990", 2),
    "golubev2003": ("Golubev 2003", 3),
    "koryukin2014": ("Koryukin & Voevoda 2014", 4),
}

_VERDICTS = ("reproduced", "truncated", "differs")
_FORMULA_VERDICTS = ("verified", "misprint", "incomplete")


@dataclass(frozen=True)
class Printed:
    """One number as a paper prints it.

    Parameters
    ----------
    where : str
        Location in the paper, e.g. ``"eq. (16)"``, ``"Table 4 [6;1] G"``, ``"§7, k3"``.
    quantity : str
        What it is (``"omega_1"``, ``"rho_k"``...), in the paper's notation.
    value : str
        The printed digits, **as a string** (``"0.0348"``; ``"1.2e-3"``), so that the printed
        precision is kept.  Use a decimal point, not a comma.
    expected : str
        What our computation is expected to give against it: ``"reproduced"`` (default),
        ``"truncated"`` or ``"differs"`` (then ``erratum`` must name the :class:`Erratum`).
    erratum : str
        Key of the erratum that explains a ``"differs"`` record.
    note : str
        Free text (e.g. which normalisation a table row uses).

    Raises
    ------
    ValueError
        If ``expected`` is not a known verdict, a ``"differs"`` record names no erratum, or
        ``value`` is not a decimal string.

    Examples
    --------
    >>> r = Printed("eq. (16)", "omega_1", "0.0348")
    >>> r.decimal, r.quantum
    (Decimal('0.0348'), Decimal('0.0001'))
    """

    where: str
    quantity: str
    value: str
    expected: str = "reproduced"
    erratum: str = ""
    note: str = ""

    def __post_init__(self) -> None:
        if self.expected not in _VERDICTS:
            raise ValueError(f"expected must be one of {_VERDICTS}, got {self.expected!r}")
        if self.expected == "differs" and not self.erratum:
            raise ValueError(f"record {self.where} {self.quantity}: 'differs' needs an erratum key")
        try:
            Decimal(self.value)
        except InvalidOperation as exc:
            raise ValueError(f"value must be a printed decimal string, got {self.value!r}") from exc

    @property
    def decimal(self) -> Decimal:
        """The printed value as an exact :class:`~decimal.Decimal` (``"0.0348"``)."""
        return Decimal(self.value)

    @property
    def quantum(self) -> Decimal:
        """The unit of the last printed digit (``"0.0348"`` → ``0.0001``)."""
        return Decimal(1).scaleb(self.decimal.as_tuple().exponent)


@dataclass(frozen=True)
class PrintedFormula:
    r"""One formula (or claim) as a paper prints it.

    Parameters
    ----------
    key : str
        Unique key within the paper (``"3.2-B"``, ``"table4.5;3.E"``).
    where : str
        Location in the paper (``"(3.2)"``, ``"Table 4, row [5;3]"``).
    printed : str
        The formula as printed, for display (MyST markdown, ``$...$`` math allowed).
    expr : str
        The printed expression as sympy-parsable text in the paper's notation (``""`` for a
        claim that is not a single expression); parsed only by :mod:`rootstab_lib.checks`.
    equals : str
        What it should equal (in words or as sympy text), e.g. ``"the z coefficient of the
        eliminant of (3.1)"``.
    expected : str
        The verdict our check is expected to give: ``"verified"`` (default; right as
        printed), ``"misprint"`` (wrong as printed; ``erratum`` names the correction) or
        ``"incomplete"`` (right, but the conclusion needs more cases).
    erratum : str
        Key of the :class:`Erratum` explaining a ``"misprint"``.
    note : str
        Free text.

    Raises
    ------
    ValueError
        If ``expected`` is not a known verdict, a misprint names no erratum, or ``key`` is
        empty.

    Examples
    --------
    >>> f = PrintedFormula("3.2-B", "(3.2)", "$B = a_2 + a_1b_2 - a_2b_1 - b_3$",
    ...                    expr="a2 + a1*b2 - a2*b1 - b3", expected="misprint",
    ...                    erratum="borovoy-eq3.2-B")
    >>> f.expected, f.erratum
    ('misprint', 'borovoy-eq3.2-B')
    """

    key: str
    where: str
    printed: str
    expr: str = ""
    equals: str = ""
    expected: str = "verified"
    erratum: str = ""
    note: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.key, str) or not self.key:
            raise ValueError(f"key: must be a non-empty string, got {self.key!r}")
        if self.expected not in _FORMULA_VERDICTS:
            raise ValueError(f"expected must be one of {_FORMULA_VERDICTS}, "
                             f"got {self.expected!r}")
        if self.expected == "misprint" and not self.erratum:
            raise ValueError(f"record {self.key}: 'misprint' needs an erratum key")


@dataclass(frozen=True)
class Erratum:
    """One misprint or error of a paper, with its correction and its proof.

    Parameters
    ----------
    key : str
        Short unique identifier, e.g. ``"bendrikov-eq9-ci-index"``.
    where : str
        Location in the paper.
    printed : str
        What the paper prints (MyST markdown, ``$...$`` math allowed).
    correct : str
        The corrected form or value.
    proof : str
        The computation that proves it (one or two sentences; where in the chapter it is done).
    effect : str
        Its effect on the paper's conclusions ("none — typographical", "changes ρ_k by 10×"...).
    test : str
        Name of the test that re-does the computation (``tests/...::test_name``). Empty for a
        bibliographic erratum.
    bibliographic : bool
        A name or a reference, checked by reading the source, not by a computation: the
        appendix says so instead of naming a test (default ``False``).

    Raises
    ------
    ValueError
        If a bibliographic erratum names a test (nothing is computed for it).

    Examples
    --------
    >>> e = Erratum("paper-eq9", "eq. (9)", "$b_{m-j}$", "$b_{m+j-2i-1}$",
    ...             "sympy expansion of (8)", "none: typographical")
    >>> e.key, e.test
    ('paper-eq9', '')
    """

    key: str
    where: str
    printed: str
    correct: str
    proof: str
    effect: str
    test: str = ""
    bibliographic: bool = False

    def __post_init__(self) -> None:
        if self.bibliographic and self.test:
            raise ValueError(f"erratum {self.key}: a bibliographic erratum names no test "
                             "(nothing is computed)")


@dataclass(frozen=True)
class Comparison:
    """The outcome of :func:`compare`: a printed record, the computed value and the verdict.

    Parameters
    ----------
    record : Printed
        The printed record compared with.
    computed : float
        The computed value (real).
    verdict : str
        ``"reproduced"``, ``"truncated"`` or ``"differs"`` (see :func:`compare`).

    Examples
    --------
    >>> c = compare(Printed("eq. (16)", "omega_1", "1.234"), 1.2349)
    >>> c.verdict, c.ok
    ('truncated', False)
    """

    record: Printed
    computed: float
    verdict: str

    @property
    def ok(self) -> bool:
        """Whether the verdict is the one the record expects."""
        return self.verdict == self.record.expected


def _round(x: Decimal, q: Decimal, mode: str) -> Decimal:
    return x.quantize(q, rounding=mode)


def compare(record: Printed, computed: float | complex) -> Comparison:
    """Compare a computed value with a printed record, at the printed precision.

    The verdict is ``"reproduced"`` if the computed value, rounded (half-up or half-even) to
    the last printed digit, equals the printed value; ``"truncated"`` if it does not but
    chopping it there does; ``"differs"`` otherwise.  Deciding from the printed digits alone
    is right because a printed value carries no other statement of its precision.

    Parameters
    ----------
    record : Printed
        The printed record.
    computed : float or complex
        The computed value; a complex value must have a zero imaginary part.

    Returns
    -------
    Comparison
        The record, ``float(computed)`` and the verdict.

    Raises
    ------
    TypeError
        If ``computed`` is complex with a nonzero imaginary part.
    ValueError
        If ``computed`` is not finite.

    Examples
    --------
    >>> compare(Printed("Table 1", "x", "-0.05"), -0.0559).verdict
    'truncated'
    """
    if isinstance(computed, complex):
        if computed.imag != 0:
            raise TypeError("computed must be real; compare real and imaginary parts separately")
        computed = computed.real
    c = float(computed)
    if not math.isfinite(c):
        raise ValueError(f"computed must be finite, got {computed!r}")
    printed, q = record.decimal, record.quantum
    x = Decimal(repr(c))
    if printed in (_round(x, q, ROUND_HALF_UP), _round(x, q, ROUND_HALF_EVEN)):
        verdict = "reproduced"
    elif _round(x, q, ROUND_DOWN) == printed:
        verdict = "truncated"
    else:
        verdict = "differs"
    return Comparison(record, c, verdict)


def assert_printed(record: Printed, computed: float) -> Comparison:
    """Assert that ``computed`` compares with ``record`` as the record expects.

    Parameters
    ----------
    record : Printed
        The printed record.
    computed : float
        The computed value.

    Returns
    -------
    Comparison
        The comparison (its verdict is ``record.expected``).

    Raises
    ------
    AssertionError
        With both values, if the verdict is not ``record.expected``.
    TypeError, ValueError
        As :func:`compare`.

    Examples
    --------
    >>> assert_printed(Printed("eq. (16)", "omega_1", "1.234"), 1.2341).verdict
    'reproduced'
    """
    cmp = compare(record, computed)
    if not cmp.ok:
        raise AssertionError(
            f"{record.where} {record.quantity}: printed {record.value}, computed {cmp.computed!r}"
            f" -> {cmp.verdict}, expected {record.expected}"
        )
    return cmp


def comparison_table(comparisons: list[Comparison]) -> str:
    """A MyST/markdown table of comparisons (where, quantity, printed, computed, verdict).

    Parameters
    ----------
    comparisons : list of Comparison
        Results of :func:`compare`.

    Returns
    -------
    str
        The table; a record's erratum key follows its verdict.

    Examples
    --------
    >>> print(comparison_table([compare(Printed("eq. (16)", "w", "1.23"), 1.2301)]))
    | where | quantity | printed | computed | verdict |
    |---|---|---|---|---|
    | eq. (16) | w | 1.23 | 1.2301 | reproduced |
    """
    lines = ["| where | quantity | printed | computed | verdict |", "|---|---|---|---|---|"]
    for c in comparisons:
        verdict = c.verdict + (f" ({c.record.erratum})" if c.record.erratum else "")
        lines.append(
            f"| {c.record.where} | {c.record.quantity} | {c.record.value} | {c.computed:.10g} "
            f"| {verdict} |"
        )
    return "\n".join(lines)


@dataclass
class _ErrataSection:
    title: str
    errata: list[Erratum] = field(default_factory=list)


def errata_by_key(errata: list[Erratum]) -> dict[str, Erratum]:
    """Errata keyed by :attr:`Erratum.key`.

    Parameters
    ----------
    errata : list of Erratum
        The records.

    Returns
    -------
    dict of str to Erratum
        Key → record, in the order given.

    Raises
    ------
    ValueError
        On a duplicate key.

    Examples
    --------
    >>> e = Erratum("k", "eq. (9)", "$a$", "$b$", "sympy", "none")
    >>> list(errata_by_key([e]))
    ['k']
    """
    out: dict[str, Erratum] = {}
    for e in errata:
        if e.key in out:
            raise ValueError(f"duplicate erratum key {e.key!r}")
        out[e.key] = e
    return out


def errata_markdown(errata: list[Erratum], records: dict[str, list[str]] | None = None) -> str:
    """Render errata records as MyST markdown for the errata appendix.

    One numbered block per erratum (where; printed; correct; proof; effect; the test that
    re-does the proof) — a six-column table is too wide to read next to formulas.

    Parameters
    ----------
    errata : list of Erratum
        The records, in the order to print them.
    records : dict, optional
        Erratum key → keys of the check-registry records that show it (a ``*records:*`` line
        is added to the erratum's block); see :func:`rootstab_lib.checks.errata_report`.

    Returns
    -------
    str
        MyST markdown.

    Raises
    ------
    ValueError
        On a duplicate erratum key.

    Examples
    --------
    >>> e = Erratum("k", "eq. (9)", "$a$", "$b$", "sympy", "none", test="t::x")
    >>> print(errata_markdown([e], {"k": ["paper/9"]}).splitlines()[-1])
    - *records:* `paper/9`
    """
    errata_by_key(errata)  # rejects duplicate keys
    if not errata:
        return "_No errata recorded yet._"

    def one_line(text: str) -> str:
        return " ".join(text.split())

    blocks = []
    for i, e in enumerate(errata, 1):
        lines = [f"**{i}. {one_line(e.where)}**", "",
                 f"- *printed:* {one_line(e.printed)}",
                 f"- *correct:* {one_line(e.correct)}",
                 f"- *proof:* {one_line(e.proof)}",
                 f"- *effect:* {one_line(e.effect)}"]
        if e.bibliographic:
            lines.append("- *check:* bibliographic: checked against the cited source by "
                         "reading, not by a computation")
        elif e.test:
            lines.append(f"- *test:* `{e.test}`")
        if records and records.get(e.key):
            lines.append("- *records:* " + ", ".join(f"`{k}`" for k in records[e.key]))
        blocks.append("\n".join(lines))
    return "\n\n".join(blocks)


def load_paper(paper: str):  # noqa: ANN201 - returns a module
    """Import ``rootstab_lib.papers.<paper>``, the records of one paper.

    Parameters
    ----------
    paper : str
        One of the keys of :data:`PAPERS` (``"borovoy1990"``).

    Returns
    -------
    module or None
        The module; ``None`` if that chapter's records do not exist yet.

    Raises
    ------
    ValueError
        If ``paper`` is not one of :data:`PAPERS`.

    Examples
    --------
    >>> load_paper("borovoy1990").__name__
    'rootstab_lib.papers.borovoy1990'
    """
    import importlib
    import importlib.util

    if paper not in PAPERS:
        raise ValueError(f"paper must be one of {sorted(PAPERS)}, got {paper!r}")
    name = f"{__name__}.{paper}"
    if importlib.util.find_spec(name) is None:
        return None
    return importlib.import_module(name)
