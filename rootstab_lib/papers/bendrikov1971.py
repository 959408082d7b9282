"""What Bendrikov & Fonseca Araujo (1971) *print*, as data, and the paper's errata.

G. A. Bendrikov, U. Fonseca Araujo, «Исследование области устойчивости линейных и
линеаризованных систем с помощью аналитического метода траекторий корней» (Investigation of
the stability region of linear and linearised systems by the analytic method of root
trajectories), Vestnik Moskovskogo Universiteta, Fizika, Astronomiya, 1971 (received
8.11.1971).  Transcript: ``../shared/papers/001_fe8e86606ba49f16.txt``.

* :data:`PRINTED` — one :class:`~rootstab_lib.papers.Printed` record per number the paper
  prints in its worked examples (keys ``"<example>.<quantity>"``); the printed digits are kept
  as strings so the printed precision is known.
* :data:`TABLE1` — Table 1 as printed (the degree ``f`` of T(x) per class, ``h`` for [n; 0]).
* :data:`STABILITY_CLAIMS` — the stability statements of the examples, as printed
  (:class:`StabilityClaim` records).
* :data:`ERRATA` — every misprint found: the 18 substantive ones, then one OCR/typesetting
  confusion of p and ρ that changes the meaning of two printed equations; each with the test
  that re-does the computation.  Garbled symbols any reader corrects (α_n for a_n in (5),
  the header a_k² for ω_k² in Table 2, ω_h for ω_k) are not listed.

* :data:`PRINTED_ROWS` — every row of Tables 2–4 as printed (sympy-readable strings, misprints
  included) and :data:`FORMULAS` — one :class:`~rootstab_lib.papers.PrintedFormula` per entry
  of those rows, eq. (9)'s general coefficient and each row of Table 1; all re-checked by
  :mod:`rootstab_lib.checks.bendrikov1971`.

Examples
--------
>>> PRINTED["ex12_0.rho_k1"].value
'26.4e6'
>>> from rootstab_lib.papers import compare
>>> compare(PRINTED["ex12_0.rho_k1"], 26405544.16).verdict
'reproduced'
>>> len([e for e in ERRATA if not e.effect.startswith("Typographical")])
18
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from rootstab_lib.papers import Erratum, Printed, PrintedFormula

__all__ = ["PAPER", "PRINTED", "TABLE1", "StabilityClaim", "STABILITY_CLAIMS", "ERRATA",
           "records", "PrintedRow", "PRINTED_ROWS", "FORMULAS", "formula_key"]

PAPER = "bendrikov_1971"
_T = "tests/test_bendrikov1971_examples.py::"


def _p(where: str, quantity: str, value: str, expected: str = "reproduced", erratum: str = "",
       note: str = "") -> Printed:
    return Printed(where, quantity, value, expected=expected, erratum=erratum, note=note)


#: Every number printed in the worked examples.  Keys: ``<example>.<quantity>``.
#: Examples: ``ex31a`` … ``ex31e`` are the five [3; 1] systems а)–д) (Fig. 1); ``ex12_0`` the
#: [12; 0] system (15)–(16) (Fig. 2); ``ex41`` the conditionally stable [4; 1] system (Fig. 3);
#: ``ex32`` the [3; 2] system (Fig. 4).
PRINTED: dict[str, Printed] = {
    # ---- the five [3;1] systems, printed expanded (a_1, a_2, a_3 of Φ; b_1 of Ψ = p + b_1) ----
    **{f"{key}.{q}": _p(f"[3;1] case {case}), expanded", q.replace("a", "a_").replace("b", "b_"),
                         v)
       for key, case, coeffs in (("ex31a", "а", ("6", "11", "6", "0")),
                                 ("ex31b", "б", ("5", "6", "0", "1")),
                                 ("ex31c", "в", ("4", "3", "0", "2")),
                                 ("ex31d", "г", ("3", "2", "0", "3")),
                                 ("ex31e", "д", ("3", "2", "0", "5")))
       for q, v in zip(("a1", "a2", "a3", "b1"), coeffs, strict=True)},
    # ---- the five [3;1] systems, text after eq. (9) and Fig. 1 ----
    "ex31a.a_star": _p("[3;1] case а)", "a* (centre of asymptotes)", "-3"),
    "ex31a.omega_k": _p("[3;1] case а)", "omega_k", "1"),
    "ex31a.rho_k": _p("[3;1] case а)", "rho_k", "-10"),
    "ex31b.a_star": _p("[3;1] case б)", "a* (vertical asymptote delta)", "-2"),
    "ex31c.a_star": _p("[3;1] case в)", "a* (vertical asymptote delta)", "-1"),
    "ex31d.a_star": _p("[3;1] case г)", "a* (vertical asymptote delta)", "0"),
    "ex31e.a_star": _p("[3;1] case д)", "a*", "1"),
    "ex31e.omega_k2": _p("[3;1] case д)", "omega_k^2", "5", note="printed as ω_k = ±√5"),
    "ex31e.rho_k": _p("[3;1] case д)", "rho_k", "3"),
    # ---- [12;0], eqs. (15), (16), Fig. 2 ----
    "ex12_0.eq16_den": _p("eq. (16)", "common denominator (= a_1)", "66"),
    "ex12_0.eq16_c4": _p("eq. (16)", "66 × coefficient of ω^8", "-32670"),
    "ex12_0.eq16_c3": _p("eq. (16)", "66 × coefficient of ω^6", "2637558"),
    "ex12_0.eq16_c2": _p("eq. (16)", "66 × coefficient of ω^4", "-45995730"),
    "ex12_0.eq16_c1": _p("eq. (16)", "66 × coefficient of ω^2", "150917976"),
    "ex12_0.eq16_c0": _p("eq. (16)", "66 × constant term", "-39816800", "differs",
                         "bendrikov-eq16-constant"),
    "ex12_0.a_star": _p("[12;0] text after (16)", "a*", "-5.5"),
    "ex12_0.phi_1": _p("[12;0] text after (16)", "asymptote angle 1 (deg)", "15"),
    "ex12_0.phi_2": _p("[12;0] text after (16)", "asymptote angle 2 (deg)", "30"),
    "ex12_0.phi_3": _p("[12;0] text after (16)", "asymptote angle 3 (deg)", "45"),
    "ex12_0.phi_4": _p("[12;0] text after (16)", "asymptote angle 4 (deg)", "60"),
    "ex12_0.phi_5": _p("[12;0] text after (16)", "asymptote angle 5 (deg)", "75"),
    "ex12_0.omega_k1": _p("[12;0] text after (16)", "omega_k1", "0.538"),
    "ex12_0.omega_k2": _p("[12;0] text after (16)", "omega_k2", "1.969", "truncated"),
    "ex12_0.omega_k3": _p("[12;0] text after (16)", "omega_k3", "4.293"),
    "ex12_0.omega_k4": _p("[12;0] text after (16)", "omega_k4", "8.553", "truncated"),
    "ex12_0.omega_k5": _p("[12;0] text after (16)", "omega_k5", "19.976", "differs",
                          "bendrikov-12-0-omega5"),
    "ex12_0.rho_k1": _p("[12;0] text after (16)", "rho_k1", "26.4e6",
                        note="printed 26,4·10^6"),
    "ex12_0.rho_k2": _p("[12;0] text after (16)", "rho_k2", "-4.17e8"),
    "ex12_0.rho_k3": _p("[12;0] text after (16)", "rho_k3", "1.27e9", "differs",
                        "bendrikov-12-0-rho3"),
    "ex12_0.rho_k4": _p("[12;0] text after (16)", "rho_k4", "-1.68e12", "truncated"),
    "ex12_0.rho_k5": _p("[12;0] text after (16)", "rho_k5", "7.22e15", "truncated"),
    # ---- conditionally stable [4;1] (Cannon's example), Fig. 3 ----
    "ex41.a1": _p("[4;1] example, expanded Φ", "a_1", "19"),
    "ex41.a2": _p("[4;1] example, expanded Φ", "a_2", "80"),
    "ex41.a3": _p("[4;1] example, expanded Φ", "a_3", "-100"),
    "ex41.T_B": _p("[4;1] example, T(x)", "coefficient of x", "-61"),
    "ex41.T_C": _p("[4;1] example, T(x)", "constant term", "100"),
    "ex41.rho_c0": _p("[4;1] example, ρ_k = c0 + c1 ω_k²", "c0", "-100", "differs",
                      "bendrikov-4-1-rho-formula"),
    "ex41.rho_c1": _p("[4;1] example, ρ_k = c0 + c1 ω_k²", "c1", "-19", "differs",
                      "bendrikov-4-1-rho-formula"),
    "ex41.omega_k1": _p("[4;1] example", "omega_k1", "1.3"),
    "ex41.omega_k2": _p("[4;1] example", "omega_k2", "7.7"),
    "ex41.rho_k1": _p("[4;1] example", "rho_k1", "132"),
    "ex41.rho_k2": _p("[4;1] example", "rho_k2", "1222", "differs", "bendrikov-4-1-rho2"),
    # ---- [3;2] with the double crossing, Fig. 4 ----
    "ex32.a1": _p("[3;2] example, expanded Φ", "a_1", "-0.4"),
    "ex32.a2": _p("[3;2] example, expanded Φ", "a_2", "0.72"),
    "ex32.a3": _p("[3;2] example, expanded Φ", "a_3", "-0.832"),
    "ex32.b1": _p("[3;2] example, expanded Ψ", "b_1", "2.4"),
    "ex32.b2": _p("[3;2] example, expanded Ψ", "b_2", "5.44"),
    "ex32.T_B": _p("[3;2] example, T", "coefficient of ω²", "-7.12"),
    "ex32.T_C": _p("[3;2] example, T", "constant term", "5.9936", "differs",
                   "bendrikov-3-2-C"),
    "ex32.omega_k1": _p("[3;2] example", "omega_k1", "0.979", "truncated"),
    "ex32.omega_k2": _p("[3;2] example", "omega_k2", "2.481", "truncated"),
    "ex32.rho_k1": _p("[3;2] example", "rho_k1", "0.1"),
    "ex32.rho_k2": _p("[3;2] example", "rho_k2", "2.666", "differs", "bendrikov-3-2-rho2"),
    "ex32.rho_omega0": _p("[3;2] example, by (7)", "rho(omega=0)", "0.152", "truncated"),
}


def records(prefix: str) -> dict[str, Printed]:
    """The printed records of one worked example, keyed without the example prefix.

    Parameters
    ----------
    prefix : str
        Key of the example (``"ex32"``): the part of the :data:`PRINTED` keys before the dot.

    Returns
    -------
    dict of str to Printed
        ``records("ex32")`` → ``{"a1": ..., "T_B": ..., ...}`` (keys of :data:`PRINTED` without
        ``"ex32."``), in the order of :data:`PRINTED`.

    Raises
    ------
    TypeError
        If ``prefix`` is not a non-empty string.
    ValueError
        If no record has that prefix.

    Examples
    --------
    >>> records("ex32")["a1"].value
    '-0.4'
    """
    if not isinstance(prefix, str) or not prefix:
        raise TypeError("prefix must be a non-empty string")
    out = {k.split(".", 1)[1]: v for k, v in PRINTED.items() if k.split(".", 1)[0] == prefix}
    if not out:
        raise ValueError(f"prefix: no records for example {prefix!r}")
    return out


#: Table 1 as printed: for each row ``n - m`` (0…12) the printed number in the cells of the
#: columns [n; 0] (that is h), [n; 1] … [n; 7] (that is f); ``None`` for the empty cell
#: ([0; 0]); then the last two columns: f as a function of n (printed string) and h.
TABLE1: dict[int, tuple[tuple[int | None, ...], str, int]] = {
    0: ((None, 0, 1, 2, 3, 4, 5, 6), "n-1", 0),
    1: ((0, 1, 2, 3, 4, 5, 6, 7), "n-1", 0),
    2: ((0, 1, 2, 3, 4, 5, 6, 7), "n-2", 0),
    3: ((1, 2, 3, 4, 5, 6, 7, 8), "n-2", 1),
    4: ((1, 2, 3, 4, 5, 6, 7, 8), "n-3", 1),
    5: ((2, 3, 4, 5, 6, 7, 8, 9), "n-3", 2),
    6: ((2, 3, 4, 5, 6, 7, 8, 9), "n-4", 2),
    7: ((3, 4, 5, 6, 7, 8, 9, 10), "n-4", 3),
    8: ((3, 4, 5, 6, 7, 8, 9, 10), "n-5", 3),
    9: ((4, 5, 6, 7, 8, 9, 10, 11), "n-5", 4),
    10: ((4, 5, 6, 7, 8, 9, 10, 11), "n-6", 4),
    11: ((5, 6, 7, 8, 9, 10, 11, 12), "n-6", 5),
    12: ((5, 6, 7, 8, 9, 10, 11, 12), "n-7", 5),
}

#: A bound of a printed stable range: a number, a printed record's key, or None (unbounded).
Bound = int | str | None


@dataclass(frozen=True)
class StabilityClaim:
    """One stability statement of a worked example, as printed.

    A bound is a number, the key of a printed record of the same example (``"rho_k1"``: the
    bound is that printed ρ) or ``None`` (unbounded).

    Parameters
    ----------
    text : str
        The printed words.
    interval : tuple of (Bound, Bound), optional
        ``(lower, upper)`` of the printed stable range of ρ; ``None`` where the paper states
        no interval.
    contains : tuple of (Bound, Bound), optional
        A range the paper says is stable, where the stable interval extends beyond it.
    boundary : str
        For a ``contains`` claim: the printed record at which the stable interval ends.

    Examples
    --------
    >>> STABILITY_CLAIMS["ex31e"].interval
    (0, 'rho_k')
    >>> STABILITY_CLAIMS["ex31a"].interval is None, STABILITY_CLAIMS["ex31a"].boundary
    (True, 'rho_k')
    """

    text: str
    interval: tuple[Bound, Bound] | None = None
    contains: tuple[Bound, Bound] | None = None
    boundary: str = ""


#: Stability statements as printed, one :class:`StabilityClaim` per example.
STABILITY_CLAIMS: dict[str, StabilityClaim] = {
    "ex31a": StabilityClaim("unstable oscillatorily for positive feedback (ω_k = ±1, "
                            "ρ_k = −10); absolutely stable for all 0 < ρ < ∞",
                            contains=(0, None), boundary="rho_k"),
    "ex31b": StabilityClaim("absolutely stable for ρ > 0, unstable for ρ < 0", (0, None)),
    "ex31c": StabilityClaim("absolutely stable for ρ > 0, unstable for ρ < 0", (0, None)),
    "ex31d": StabilityClaim("absolutely stable for ρ > 0, unstable for ρ < 0", (0, None)),
    "ex31e": StabilityClaim("oscillatory loss of stability for ρ > 0 (ω_k = ±√5, ρ_k = 3)",
                            (0, "rho_k")),
    "ex12_0": StabilityClaim("stable for 0 < ρ < ρ_k1", (0, "rho_k1")),
    "ex41": StabilityClaim("conditionally stable (ρ_k1, ρ_k2 of the same sign)",
                           ("rho_k1", "rho_k2")),
    "ex32": StabilityClaim("stable with negative feedback only for +∞ > ρ > ρ_k2",
                           ("rho_k2", None)),
}

@dataclass(frozen=True)
class PrintedRow:
    """One row of Tables 2–4 as printed.

    ``coeffs`` are the printed coefficients of T, highest power first (Table 3: A, B, C;
    Table 4: D, E, F, G).  Table 2 prints the root instead: ``omega2`` is the printed
    :math:`\\omega_k^2`.  ``rho`` are the printed expressions of :math:`-\\rho_k` (in ``w`` =
    ω_k; the [n; 0] rows take Ψ = 1, i.e. b0 = 1).  Strings are sympy syntax, typed from the
    paper with its misprints (parsed by :mod:`rootstab_lib.checks.bendrikov1971`).

    Parameters
    ----------
    table : int
        2, 3 or 4.
    n, m : int
        The class [n; m].
    coeffs : tuple of str
        Printed T coefficients (Tables 3–4).
    omega2 : str
        Printed ω_k² (Table 2).
    rho : tuple of str
        Printed −ρ_k expressions.

    Examples
    --------
    >>> PRINTED_ROWS[(5, 3)].entry_names
    ('D', 'E', 'F', 'G', 'rho1', 'rho2')
    """

    table: int
    n: int
    m: int
    coeffs: tuple[str, ...] = ()
    omega2: str = ""
    rho: tuple[str, ...] = ()

    @property
    def entry_names(self) -> tuple[str, ...]:
        """Record names of the row's entries: the T coefficients (``omega_k2`` for Table 2;
        A, B, C; D, E, F, G), then ``rho1``, ``rho2``… for the printed −ρ_k."""
        if self.omega2:
            head: tuple[str, ...] = ("omega_k2",)
        else:
            head = ("D", "E", "F", "G") if self.table == 4 else ("A", "B", "C")
        return head + tuple(f"rho{k + 1}" for k in range(len(self.rho)))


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


#: The wrong entries of Tables 2–4 (row, entry) → erratum.
_ROW_ERRATA: dict[tuple[tuple[int, int], str], str] = {
    ((4, 4), "rho2"): "bendrikov-t4-44-rho",
    ((5, 2), "rho2"): "bendrikov-t4-52-rho",
    ((5, 3), "E"): "bendrikov-t4-53-E",
    ((6, 1), "F"): "bendrikov-t4-61-F",
    ((6, 1), "G"): "bendrikov-t4-61-G",
    ((7, 1), "F"): "bendrikov-t4-71-F",
    ((7, 1), "G"): "bendrikov-t4-71-G",
    ((7, 1), "rho1"): "bendrikov-t4-71-rho",
}


def formula_key(n: int, m: int, entry: str) -> str:
    """Key of the :data:`FORMULAS` record of one entry of Tables 2–4 (``"table4.5;3.E"``).

    Parameters
    ----------
    n, m : int
        The class of a row of :data:`PRINTED_ROWS`.
    entry : str
        One of the row's :attr:`PrintedRow.entry_names`.

    Returns
    -------
    str

    Raises
    ------
    ValueError
        If the row or the entry does not exist.

    Examples
    --------
    >>> formula_key(5, 3, "E")
    'table4.5;3.E'
    """
    if (n, m) not in PRINTED_ROWS:
        raise ValueError(f"n, m: class [{n};{m}] is not in Tables 2–4")
    row = PRINTED_ROWS[(n, m)]
    if entry not in row.entry_names:
        raise ValueError(f"entry: must be one of {row.entry_names}, got {entry!r}")
    return f"table{row.table}.{n};{m}.{entry}"


def _row_formulas() -> dict[str, PrintedFormula]:
    out: dict[str, PrintedFormula] = {}
    for (n, m), row in PRINTED_ROWS.items():
        texts = ((row.omega2,) if row.omega2 else row.coeffs) + row.rho
        for name, text in zip(row.entry_names, texts, strict=True):
            err = _ROW_ERRATA.get(((n, m), name), "")
            what = ("−ρ_k" if name.startswith("rho") else
                    "ω_k²" if name == "omega_k2" else f"coefficient {name} of T")
            out[formula_key(n, m, name)] = PrintedFormula(
                formula_key(n, m, name), f"Table {row.table}, row [{n};{m}], {what}",
                printed=f"`{text}`", expr=text,
                equals="U_Φ/U_Ψ or V_Φ/V_Ψ (eq. (6))" if name.startswith("rho") else
                       "λ × the coefficient of the eliminant T = U_Φ V_Ψ − U_Ψ V_Φ",
                expected="misprint" if err else "verified", erratum=err)
    return out


#: Every printed formula: each entry of Tables 2–4 (keys :func:`formula_key`), eq. (9)'s
#: general coefficient (``"eq9.c_i"``; sympy text with ``a(k)``, ``b(k)`` the coefficients,
#: zero for an index out of range) and each row of Table 1 (``"table1.row<n-m>"``).
FORMULAS: dict[str, PrintedFormula] = {
    **_row_formulas(),
    "eq9.c_i": PrintedFormula(
        "eq9.c_i", "unnumbered formula for c_i under eqs. (8)–(9)",
        r"$c_i=(-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+i)-(2i+1)}$",
        expr="(-1)**i * Sum((-1)**j * a(n - j) * b((m + i) - (2*i + 1)), (j, 0, 2*i + 1))",
        equals="the coefficient of x^i of T = U_Φ V_Ψ − U_Ψ V_Φ, every class n ≤ 8",
        expected="misprint", erratum="bendrikov-eq9-ci-index"),
    **{f"table1.row{k}": PrintedFormula(
        f"table1.row{k}", f"Table 1, row n − m = {k}",
        printed=", ".join("—" if v is None else str(v) for v in cells) + f"; f = {f_of_n}; h = {h}",
        equals="degree of T for each class of the row (f), and h", expected="verified")
       for k, (cells, f_of_n, h) in TABLE1.items()},
}


ERRATA: list[Erratum] = [
    Erratum(
        key="bendrikov-eq9-ci-index",
        where="general coefficient $c_i$ of $T(x)$ (the unnumbered formula under eqs. (8)–(9))",
        printed=r"$c_i=(-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+i)-(2i+1)}$",
        correct=r"$c_i=(-1)^i\sum_{j=0}^{2i+1}(-1)^j a_{n-j}\,b_{(m+j)-(2i+1)}$ "
                r"(index of $b$ runs with $j$, not $i$)",
        proof="Elimination of ρ from Re F(jω) = Im F(jω) = 0 in sympy gives "
              "T = U_Φ V_Ψ − U_Ψ V_Φ; its coefficients equal the corrected c_i for every class "
              "n ≤ 8, m ≤ n; the printed c_i already fail for [2;1] (c_0 = (a_2 − a_1) b_0 "
              "instead of a_2 b_0 − a_1 b_1). "
              "Chapter 1, “The general coefficient c_i (under the paper's (8)–(9))”.",
        effect="The general formula (8)–(9) is unusable as printed; the paper's own (5) and "
               "Tables 2–4 use the correct indices.",
        test=_T + "test_bendrikov_eq9_ci_misprint",
    ),
    Erratum(
        key="bendrikov-negative-indices",
        where="sentence after eqs. (8)–(9) and the definitions of f, r, l, s, t",
        printed="«для заданных n и m все индексы коэффициентов уравнений (5)–(9) отрицательны» "
                "(all indices of the coefficients of (5)–(9) are negative)",
        correct="coefficients whose index is negative (or exceeds n, resp. m) are zero",
        proof="With that rule the sums (5), (9) reproduce the sympy elimination for every "
              "class (same test as the c_i check); read literally the sentence is false "
              "(a_n, b_m have nonnegative indices). "
              "Chapter 1, “The general coefficient c_i (under the paper's (8)–(9))”.",
        effect="Needed to apply (5)/(9) at all; no numerical effect.",
        test=_T + "test_bendrikov_eq9_ci_misprint",
    ),
    Erratum(
        key="bendrikov-t4-44-rho",
        where="Table 4, row [4;4], column $-\\rho_k$, second fraction",
        printed=r"$\dfrac{a_3-a_1\omega_k^2}{b_3-a_1\omega_k^2}$",
        correct=r"$\dfrac{a_3-a_1\omega_k^2}{b_3-b_1\omega_k^2}$",
        proof="Im F(jω)/ω = (a_3 − a_1ω²) + ρ(b_3 − b_1ω²); the printed fraction differs from "
              "the first one at the critical frequencies of a concrete [4;4] system. "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Wrong ρ_k if the second fraction is used.",
        test=_T + "test_bendrikov_table4_rho_misprints",
    ),
    Erratum(
        key="bendrikov-t4-52-rho",
        where="Table 4, row [5;2], column $-\\rho_k$, second fraction",
        printed=r"$\dfrac{a_4-a_2\omega_k^2+a_0\omega_k^{2}}{b_1}$",
        correct=r"$\dfrac{a_4-a_2\omega_k^2+a_0\omega_k^{4}}{b_1}$",
        proof="Im F(jω)/ω = a_4 − a_2ω² + a_0ω⁴ + ρ b_1 (sympy); the printed fraction "
              "disagrees with the first at the critical frequencies of a concrete system. "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Wrong ρ_k if the second fraction is used.",
        test=_T + "test_bendrikov_table4_rho_misprints",
    ),
    Erratum(
        key="bendrikov-t4-53-E",
        where="Table 4, row [5;3], coefficient $E$",
        printed=r"$a_0b_3+a_1b_2-a_2b_1+a_3b_0$",
        correct=r"$-a_0b_3+a_1b_2-a_2b_1+a_3b_0$",
        proof="Coefficient of x² of the eliminant (sympy, row factor +1); on a concrete [5;3] "
              "system the printed cubic has a positive root at which no root of F lies on the "
              "imaginary axis. "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Spurious/missed critical frequencies for [5;3] systems.",
        test=_T + "test_bendrikov_table4_row_misprints_give_false_crossings",
    ),
    Erratum(
        key="bendrikov-t4-61-F",
        where="Table 4, row [6;1], coefficient $F$",
        printed=r"$a_3b_1-a_4b_0$",
        correct=r"$a_4b_0-a_3b_1$ (the row is $-1$ times the eliminant)",
        proof="Row factor −1 fixed by D = a_0b_0 and E; coefficient of x of the eliminant is "
              "a_3b_1 − a_4b_0, so F must be its negative; concrete counter-example system. "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Wrong critical frequencies for [6;1] systems.",
        test=_T + "test_bendrikov_table4_row_misprints_give_false_crossings",
    ),
    Erratum(
        key="bendrikov-t4-61-G",
        where="Table 4, row [6;1], coefficient $G$",
        printed=r"$-a_6b_6+a_5b_1$",
        correct=r"$-a_6b_0+a_5b_1$ (a [6;1] system has no $b_6$)",
        proof="Constant term of the eliminant a_6b_0 − a_5b_1, times the row factor −1. "
              "Chapter 1, “Tables 2–4 regenerated”.",
        effect="Formula undefined as printed.",
        test=_T + "test_bendrikov_table4_row_misprints_give_false_crossings",
    ),
    Erratum(
        key="bendrikov-t4-71-F",
        where="Table 4, row [7;1], coefficient $F$",
        printed=r"$a_3b_0-a_4b_1$",
        correct=r"$a_5b_0-a_4b_1$",
        proof="Coefficient of x of the eliminant is a_4b_1 − a_5b_0 (sympy); row factor −1. "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Wrong critical frequencies for [7;1] systems.",
        test=_T + "test_bendrikov_table4_row_misprints_give_false_crossings",
    ),
    Erratum(
        key="bendrikov-t4-71-G",
        where="Table 4, row [7;1], coefficient $G$",
        printed=r"$a_7b_0-a_6b_1$",
        correct=r"$a_6b_1-a_7b_0$",
        proof="Constant term of the eliminant a_7b_0 − a_6b_1 times the row factor −1 "
              "(fixed by D = a_1b_0 − a_0b_1 and E). "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Wrong critical frequencies for [7;1] systems.",
        test=_T + "test_bendrikov_table4_row_misprints_give_false_crossings",
    ),
    Erratum(
        key="bendrikov-t4-71-rho",
        where="Table 4, row [7;1], column $-\\rho_k$, first numerator",
        printed=r"$a_7-a_5\omega_k^2-a_3\omega_k^4-a_1\omega_k^6$",
        correct=r"$a_7-a_5\omega_k^2+a_3\omega_k^4-a_1\omega_k^6$",
        proof="Re Φ(jω) = a_7 − a_5ω² + a_3ω⁴ − a_1ω⁶ (sympy); the two printed fractions "
              "disagree at the critical frequencies of a concrete system. "
              "Chapter 1, “Tables 2–4 regenerated” and “The wrong rows on concrete systems”.",
        effect="Wrong ρ_k if the first fraction is used.",
        test=_T + "test_bendrikov_table4_rho_misprints",
    ),
    Erratum(
        key="bendrikov-eq16-constant",
        where="eq. (16), constant term",
        printed=r"$-\dfrac{39816800}{66}$",
        correct=r"$-\dfrac{39916800}{66}$ ($39916800 = 11!$ = coefficient of p in "
                r"$p(p+1)\cdots(p+11)$)",
        proof="Exact expansion of p(p+1)…(p+11); the printed ω_k were computed with the "
              "correct constant (with the misprinted one ω_k1 would be 0.5374, printed 0.538). "
              "Chapter 1, “The [12; 0] system”.",
        effect="None on the results — a typesetting slip.",
        test=_T + "test_bendrikov_12_0_eq16",
    ),
    Erratum(
        key="bendrikov-12-0-omega5",
        where="[12;0] example, $\\omega_{k5}$",
        printed="$\\omega_{k5} = 19{,}976$",
        correct="$\\omega_{k5} = 19.981$ (19.98095)",
        proof="Largest root of (16) with the correct constant, float64 and 50-digit mpmath "
              "agree to 1e-12; neither constant gives 19.976. "
              "Chapter 1, “The [12; 0] system” and “float64 against a 50-digit reference”.",
        effect="None on the stability range (ω_k5 is a crossing at a much larger ρ).",
        test=_T + "test_bendrikov_12_0_critical_points",
    ),
    Erratum(
        key="bendrikov-12-0-rho3",
        where="[12;0] example, $\\rho_{k3}$",
        printed="$\\rho_{k3} = 1{,}27\\cdot10^9$",
        correct="$\\rho_{k3} = 1.28\\cdot10^{10}$ (1.27886·10¹⁰) — **a factor of ten**",
        proof="ρ_k = −Re Φ(jω_k)/Ψ at ω_k3 = 4.2928 (exact polynomial, 50 digits); a root of "
              "F sits on the imaginary axis at the corrected ρ and not at the printed one. "
              "Chapter 1, “The [12; 0] system”.",
        effect="Misstates the third crossing by 10×; no effect on the stability range "
               "0 < ρ < ρ_k1.",
        test=_T + "test_bendrikov_12_0_critical_points",
    ),
    Erratum(
        key="bendrikov-4-1-rho-formula",
        where="[4;1] example, formula for $\\rho_k$",
        printed="$\\rho_k = -100 - 19\\omega_k^2$",
        correct="$\\rho_k = 100 + 19\\omega_k^2$ (the printed right side is $-\\rho_k$)",
        proof="(6): −ρ_k = (a_3 − a_1ω²)/b_0 = −100 − 19ω²; the printed formula would give "
              "ρ_k1 = −132, contradicting the printed ρ_k1 = 132. "
              "Chapter 1, “A conditionally stable system of class [4; 1]”.",
        effect="Sign only; the printed ρ_k values use the correct sign.",
        test=_T + "test_bendrikov_4_1_conditionally_stable",
    ),
    Erratum(
        key="bendrikov-4-1-rho2",
        where="[4;1] example, $\\rho_{k2}$",
        printed="$\\rho_{k2} = 1222$",
        correct="$\\rho_{k2} = (1359 + 19\\sqrt{3321})/2 = 1226.97$",
        proof="ρ_k2 = 100 + 19 x_2 with x_2 = (61 + √3321)/2; exact Routh: F is Hurwitz "
              "exactly for (1359 − 19√3321)/2 < ρ < (1359 + 19√3321)/2. "
              "Chapter 1, “A conditionally stable system of class [4; 1]”.",
        effect="Upper end of the conditional-stability interval understated by 5.",
        test=_T + "test_bendrikov_4_1_conditionally_stable",
    ),
    Erratum(
        key="bendrikov-3-2-table-ref",
        where="[3;2] example, «Согласно табл. 2»",
        printed="according to Table 2",
        correct="according to Table 3 (the [3;2] row; Table 2 holds only first-degree T)",
        proof="Table 2 lists [2;1], [2;2], [3;0], [3;1], [4;0]; the quadratic of the example is "
              "Table 3's [3;2] row evaluated on the system (computed). "
              "Chapter 1, “A [3; 2] system with a double crossing”.",
        effect="Cross-reference only.",
        test=_T + "test_bendrikov_3_2_double_crossing",
    ),
    Erratum(
        key="bendrikov-3-2-C",
        where="[3;2] example, critical-frequency equation",
        printed="$\\omega_k^4 - 7{,}12\\omega_k^2 + 5{,}9936 = 0$",
        correct="$\\omega_k^4 - 7.12\\omega_k^2 + 5.9136 = 0$ "
                "($C = a_2b_2 - a_3b_1 = 0.72\\cdot5.44 + 0.832\\cdot2.4$)",
        proof="Exact rationals: C = 3.9168 + 1.9968 = 5.9136; roots x = 0.96 and 6.16 "
              "(discriminant 27.04 = 5.2²). The printed ω_k (0.979, 2.481) are the truncated "
              "roots of the corrected equation; 5.9936 would give 0.9876, 2.4788. "
              "Chapter 1, “A [3; 2] system with a double crossing”.",
        effect="None on the printed frequencies (computed with the right C).",
        test=_T + "test_bendrikov_3_2_double_crossing",
    ),
    Erratum(
        key="bendrikov-3-2-rho2",
        where="[3;2] example, $\\rho_{k2}$ and the stability range",
        printed="$\\rho_{k2} = 2{,}666$; stable only for $+\\infty>\\rho>\\rho_{k2}$",
        correct="$\\rho_{k2} = 34/15 = 2.2667$; stable exactly for $\\rho > 34/15$",
        proof="−ρ_k = (a_2 − a_0ω²)/b_1 = (0.72 − 6.16)/2.4 = −34/15; exact Routh: Hurwitz iff "
              "2.4ρ² − 5.68ρ + 0.544 > 0, ρ > 0.4, i.e. ρ > 34/15; brute-force root scan agrees. "
              "Chapter 1, “A [3; 2] system with a double crossing”.",
        effect="The printed stability range is too small: 34/15 < ρ ≤ 2.666 (e.g. ρ = 2.5) is "
               "stable but excluded.",
        test=_T + "test_bendrikov_3_2_double_crossing",
    ),
    Erratum(
        key="bendrikov-typo-p-rho",
        where="[4;1] and [3;2] examples, characteristic equations",
        printed="$\\rho(\\rho-1)(\\rho+10)^2+\\rho(\\rho+1)$, "
                "$(\\rho-0{,}8)[(\\rho+0{,}2)^2+1]+\\rho[\\ldots]$",
        correct="$p(p-1)(p+10)^2+\\rho(p+1)$, $(p-0.8)[(p+0.2)^2+1]+\\rho[(p+1.2)^2+4]$",
        proof="Expanding the corrected products gives the printed expanded coefficients "
              "(19, 80, −100; −0.4, 0.72, −0.832; 2.4, 5.44). "
              "Chapter 1, the [4; 1] and [3; 2] examples.",
        effect="Typographical (p and ρ confused), but it makes the printed equations "
               "meaningless; not counted among the 18 substantive misprints.",
        test=_T + "test_bendrikov_examples_expand_as_printed",
    ),
]
