"""What Koryukin & Voevoda (2014) print — the three-mass system with a 3/3 controller.

A. N. Koryukin, A. A. Voevoda, *Наибольшая степень устойчивости трёхмассовой системы с
регулятором пониженного порядка* [Maximum stability degree of a three-mass system with a
lower-order controller], Izvestiya TPU, 2014 (``../shared/papers/003_…``).  Chapter 4 of the
book (``notebooks/04_three_mass.ipynb``); the mechanism is
:mod:`rootstab_lib.models.three_mass`.

* :data:`PRINTED` — every number of the worked example ("Пример вычислений", items 2–4.21) and
  the threshold t0, one :class:`~rootstab_lib.papers.Printed` record each, keyed by a short
  name.  Printed values are typed as the paper prints them (decimal comma → point).  Where the
  OCR of the paper writes ``1,3441^9`` the printed value is ``1,344·10^9`` (the OCR turned
  "·10" into "1"); such records carry a note.  Numbers printed with 4 significant digits in a
  long integer (``45620``) are typed in exponent form (``4.562e4``) so that the record keeps
  the printed precision.
* :data:`FORMULAS` — the printed formulas (2)–(16) and the example's r1, e2, one
  :class:`~rootstab_lib.papers.PrintedFormula` each (sympy-readable text), re-derived by
  :mod:`rootstab_lib.checks.koryukin2014`.
* :data:`ERRATA` — the misprints, each with the test that proves it
  (``tests/test_koryukin2014_examples.py``).

Examples
--------
>>> PRINTED["X"].value
'0.0232'
>>> len(ERRATA) >= 12
True
"""

from __future__ import annotations

from rootstab_lib.papers import Erratum, Printed, PrintedFormula

__all__ = ["PRINTED", "FORMULAS", "ERRATA", "TEST_FILE"]

TEST_FILE = "tests/test_koryukin2014_examples.py"

_OCR10 = "OCR prints '·10^k' as '1^k'"


def _p(where: str, quantity: str, value: str, **kw: str) -> Printed:
    return Printed(where, quantity, value, **kw)


_records: list[tuple[str, Printed]] = [
    # --- item 2: plant parameters of the example (unit masses and stiffnesses)
    ("a", _p("example, item 2", "a", "5")),
    ("b", _p("example, item 2", "b", "6")),
    ("t", _p("example, item 2", "t = b/a^2", "0.24")),
    ("t0", _p("text before Theorem 2; Theorem 2", "t0", "0.201")),
    # --- item 4.4: e2(q) at t = 6/25 (printed under the name e1)
    ("e2_q5", _p("example, item 4.4", "e2: coeff. of q X^5", "2.903e5", note=_OCR10)),
    ("e2_q4", _p("example, item 4.4", "e2: coeff. of q X^4", "6.605e4",
                 note="printed 66050 (4 significant digits)")),
    ("e2_q3", _p("example, item 4.4", "e2: coeff. of q X^3", "5292")),
    ("e2_q2", _p("example, item 4.4", "e2: coeff. of q X^2", "340.5")),
    ("e2_q1", _p("example, item 4.4", "e2: coeff. of q X", "19.56")),
    ("e2_q0", _p("example, item 4.4", "e2: coeff. of q", "0.1568")),
    ("e2_6", _p("example, item 4.4", "e2: coeff. of X^6", "8602", expected="differs",
                erratum="koryukin-4.4-e2-X6")),
    ("e2_5", _p("example, item 4.4", "e2: coeff. of X^5", "-6.605e4",
                note="printed -66050 (4 significant digits)")),
    ("e2_4", _p("example, item 4.4", "e2: coeff. of X^4", "-2.102e4",
                note="printed -21020 (4 significant digits)")),
    ("e2_3", _p("example, item 4.4", "e2: coeff. of X^3", "-2337")),
    ("e2_2", _p("example, item 4.4", "e2: coeff. of X^2", "-156.8")),
    ("e2_1", _p("example, item 4.4", "e2: coeff. of X", "-5.891")),
    ("e2_0", _p("example, item 4.4", "e2: constant", "-0.05958")),
    # --- (17): q = -0.02 * num(X) / den(X)
    ("q17_factor", _p("eq. (17)", "factor", "-0.02")),
    ("q17_num6", _p("eq. (17)", "numerator X^6", "1.344e9", note=_OCR10)),
    ("q17_num5", _p("eq. (17)", "numerator X^5", "-1.032e9", note=_OCR10)),
    ("q17_num4", _p("eq. (17)", "numerator X^4", "-3.285e8", note=_OCR10)),
    ("q17_num3", _p("eq. (17)", "numerator X^3", "-3.652e7", note=_OCR10)),
    ("q17_num2", _p("eq. (17)", "numerator X^2", "-2.45e6", note=_OCR10)),
    ("q17_num1", _p("eq. (17)", "numerator X", "-92050.0")),
    ("q17_num0", _p("eq. (17)", "numerator constant", "-931.0")),
    ("q17_den5", _p("eq. (17)", "denominator X^5", "9.072e7", note=_OCR10)),
    ("q17_den4", _p("eq. (17)", "denominator X^4", "2.064e7", note=_OCR10)),
    ("q17_den3", _p("eq. (17)", "denominator X^3", "1.654e6", note=_OCR10)),
    ("q17_den2", _p("eq. (17)", "denominator X^2", "1.064e5", note=_OCR10)),
    ("q17_den1", _p("eq. (17)", "denominator X", "6111")),
    ("q17_den0", _p("eq. (17)", "denominator constant", "49")),
    # --- item 4.6: the degree-10 polynomial in X
    ("P10_10", _p("example, item 4.6", "X^10", "3.951e15")),
    ("P10_9", _p("example, item 4.6", "X^9", "1.016e16")),
    ("P10_8", _p("example, item 4.6", "X^8", "3.461e15")),
    ("P10_7", _p("example, item 4.6", "X^7", "4.607e14")),
    ("P10_6", _p("example, item 4.6", "X^6", "3.526e13")),
    ("P10_5", _p("example, item 4.6", "X^5", "2.747e12")),
    ("P10_4", _p("example, item 4.6", "X^4", "1.690e11")),
    ("P10_3", _p("example, item 4.6", "X^3", "3.63e9")),
    ("P10_2", _p("example, item 4.6", "X^2", "-2.168e7")),
    ("P10_1", _p("example, item 4.6", "X", "-6.62e6")),
    ("P10_0", _p("example, item 4.6", "constant", "4.562e4",
                 note="printed 45620 (4 significant digits)")),
    # --- item 4.7: its real roots (ascending)
    ("root1", _p("example, item 4.7", "real root 1", "-2.1959")),
    ("root2", _p("example, item 4.7", "real root 2", "-0.1388")),
    ("root3", _p("example, item 4.7", "real root 3", "0.007")),
    ("root4", _p("example, item 4.7", "real root 4", "0.232", expected="differs",
                 erratum="koryukin-4.7-root")),
    # --- items 4.8-4.13
    ("X", _p("example, item 4.8", "X", "0.0232")),
    ("q", _p("example, item 4.9", "q", "0.359")),
    ("y", _p("example, item 4.11", "y", "0.5796")),
    ("x", _p("example, item 4.12", "x", "-0.1522")),
    ("z", _p("example, item 4.13", "z", "-0.2453")),
    # --- item 4.14: F(S), coefficients C8 ... C0
    *[(f"C{k}", _p("example, item 4.14", f"C{k}", v)) for k, v in zip(
        range(8, -1, -1),
        ["1.463", "2.291", "1.913", "1.531", "0.801", "0.382", "0.119", "0.03", "0.004"],
        strict=True)],
    # --- items 4.15, 4.17
    ("sqrt_a", _p("example, item 4.15", "sqrt(a)", "2.236")),
    ("x_s", _p("example, item 4.17", "x sqrt(a) (max. stability degree)", "-0.34")),
    ("y_s", _p("example, item 4.17", "y sqrt(a)", "1.3296", expected="differs",
               erratum="koryukin-4.17-y")),
    ("z_s", _p("example, item 4.17", "z sqrt(a)", "-0.548")),
    # --- item 4.19: f(s), coefficients K8 ... K0
    ("K8", _p("example, item 4.19", "K8", "3.271", expected="differs",
              erratum="koryukin-4.19-K8")),
    ("K7", _p("example, item 4.19", "K7", "11.45")),
    ("K6", _p("example, item 4.19", "K6", "21.38")),
    ("K5", _p("example, item 4.19", "K5", "38.26")),
    ("K4", _p("example, item 4.19", "K4", "44.79", expected="differs",
              erratum="koryukin-4.19-K4")),
    ("K3", _p("example, item 4.19", "K3", "47.78")),
    ("K2", _p("example, item 4.19", "K2", "33.36")),
    ("K1", _p("example, item 4.19", "K1", "19.03")),
    ("K0", _p("example, item 4.19", "K0", "5.7")),
    # --- items 4.20-4.21: the controller
    ("b0", _p("example, items 4.20-4.21", "b0", "0.667")),
    ("b1", _p("example, items 4.20-4.21", "b1", "12.58")),
    ("b2", _p("example, items 4.20-4.21", "b2", "-0.1002")),
    ("b3", _p("example, items 4.20-4.21", "b3", "8.067")),
    ("c0", _p("example, items 4.20-4.21", "c0", "5.031", expected="differs",
              erratum="koryukin-4.20-c0")),
    ("c1", _p("example, items 4.20-4.21", "c1", "6.453")),
    ("c2", _p("example, items 4.20-4.21", "c2", "3.271", expected="differs",
              erratum="koryukin-4.19-K8")),
]

#: One record per printed number, keyed by a short name.
PRINTED: dict[str, Printed] = dict(_records)
if len(PRINTED) != len(_records):  # pragma: no cover - guards against a duplicated key
    raise RuntimeError("duplicate key in koryukin2014 PRINTED records")

#: The printed formulas, as typed from the paper (sympy syntax; symbols x, q, z, t, X, a, b,
#: K0..K8, C0..C8, p0..p4, n1, s, T).
_FORMULA_TEXT: dict[str, str] = {
    "plant_b": "p0*p1 + p0*p2 + p2*p4 + p3*p1 + p3*p4 + p2*p1",
    "plant_a": "p0 + p1 + p2 + p3 + p4",
    "eq5_f": ("s**9 + c2*s**8 + (a + c1)*s**7 + (a*c2 + c0)*s**6 + (b + a*c1)*s**5"
          " + (b*c2 + a*c0)*s**4 + (p2*p0*n1*b3 + p0*p2*p1 + b*c1)*s**3"
          " + (p2*p0*n1*b2 + p0*p2*p1*c2 + b*c0)*s**2 + (p0*p2*p1*c1 + p2*p0*n1*b1)*s"
          " + p0*p2*p1*c0 + p2*p0*n1*b0"),
    "eq5_b0": "(a*K8*p0*p1*p2 - K6*p0*p1*p2 + K0)/(n1*p0*p2)",
    "eq5_b1": "(a*p0*p1*p2 - K7*p0*p1*p2 + K1)/(n1*p0*p2)",
    "eq5_b2": "(-K8*p0*p1*p2 + a*b*K8 - b*K6 + K2)/(n1*p0*p2)",
    "eq5_b3": "(-p0*p1*p2 + a*b - b*K7 + K3)/(n1*p0*p2)",
    "eq5_c0": "-a*K8 + K6",
    "eq5_c1": "-a + K7",
    "eq5_c2": "K8",
    "link1": "a**2 - b - a*K7 + K5",
    "link2": "(a**2 - b)*K8 - a*K6 + K4",
    # the intermediate normalised links as printed (the first has lost a minus sign)
    "link1_normalised_printed": "(a**2 - b)/a**2*C7 + C5",
    "link2_normalised_printed": "(a**2 - b)/a**2*C8 - C6 + C4",
    "link1_6": "T - C7 + C5",
    "link2_6": "T*C8 - C6 + C4",
    "eq7": ("-t + (-8*x + 32*x**3 + 24*x*q)*z + 1 + 48*x**2*q - 24*x**2 - 4*q + 16*x**4"
            " + 6*q**2"),
    "eq8": ("(t + 24*x**2 - 1 - 6*q**2 + 4*q - 16*x**4 - 48*x**2*q)*z + 8*t*x - 32*x**3*q"
            " + 24*x*q + 32*x**3 - 8*x - 24*x*q**2"),
    "eq9": ("-Rational(1, 8)*(16*x**4 + 48*q*x**2 + 6*q**2 - 24*x**2 - 4*q - t + 1)"
            "/(x*(4*x**2 + 3*q - 1))"),
    "eq10": ("t**2 + (224*x**4 + 96*q*x**2 - 12*q**2 - 16*x**2 + 8*q - 2)*t + 256*x**8"
             " + 512*q*x**6 + 960*q**2*x**4 + 256*x**6 - 640*q*x**4 + 36*q**4 + 96*q**2*x**2"
             " + 96*x**4 - 48*q**3 - 96*q*x**2 + 28*q**2 + 16*x**2 - 8*q + 1"),
    "eq11": ("t**2 + (224*X**2 + 96*X*q - 12*q**2 - 16*X + 8*q - 2)*t + 256*X**4"
             " + 512*q*X**3 + 960*q**2*X**2 + 36*q**4 + 256*X**3 - 640*q*X**2 + 96*q**2*X"
             " - 48*q**3 + 96*X**2 - 96*q*X + 28*q**2 + 16*X - 8*q + 1"),
    "eq12_lhs": "(112*X**2 + 48*X*q - 6*q**2 - 8*X + 4*q + t - 1)**2",
    "eq12_rhs": "64*X*(4*X - 1 + 3*q)*(48*X**2 + 4*X*q - 3*q**2 + 4*X + q)",
    "h1": "4*X - 1 + 3*q",
    "g1": "48*X**2 + 4*X*q - 3*q**2 + 4*X + q",
    "eq14_x": "48*x**4 + 72*q*x**2 + 6*q**2 - 32*x**2 - 4*q - t + 1",
    "eq14": "48*X**2 + 72*X*q + 6*q**2 - 32*X - 4*q - t + 1",
    "eq15": "48*X**2 + 72*X*q + 6*q**2 - 32*X - 4*q - t + 1",
    "eq16": ("18*q**3 - 18*q**2 + (240*X**2 + 24*X - 3*t + 7)*q + 64*X**3 - 80*X**2"
             " + 12*X*t - 12*X + t - 1"),
    "r1": ("(480*X**2 + 48*X - 6*t + 2)*q**2 + (-Rational(4, 3) - 56*X + 72*X*t + 4*t"
           " + 384*X**3 - 320*X**2)*q + 256*X**4 + t**2 + 8*X + Rational(896, 3)*X**3"
           " - Rational(4, 3)*t + 224*X**2*t + Rational(1, 3) - 8*X*t + Rational(128, 3)*X**2"),
    "e_factor": "48*X/(240*X**2 + 24*X - 3*t + 1)**2",
    "e2": ("(290304*X**5 + 66048*X**4 + (-15552*t + 9024)*X**3 + (-3648*t + 1216)*X**2"
           " + (702*t**2 - 612*t + 126)*X + 18*t**2 - 12*t + 2)*q + 86016*X**6 - 66048*X**5"
           " + (22272*t - 26368)*X**4 + (11328*t - 5056)*X**3 + (1200*t**2 + 992*t - 464)*X**2"
           " + (-162*t**2 + 156*t - 34)*X + 9*t**3 - 15*t**2 + 7*t - 1"),
}

#: Where each formula is printed.
_WHERE: dict[str, str] = {
    "plant_b": "(2), b", "plant_a": "(2), a", "eq5_f": "(4), f(s)",
    **{f"eq5_{k}": f"(5), {k}" for k in ("b0", "b1", "b2", "b3", "c0", "c1", "c2")},
    "link1": "(5), first link", "link2": "(5), second link",
    "link1_normalised_printed": "text before (6), first normalised link",
    "link2_normalised_printed": "text before (6), second normalised link",
    "link1_6": "(6), first link", "link2_6": "(6), second link",
    "eq7": "(7)", "eq8": "(8)", "eq9": "(9)", "eq10": "(10)", "eq11": "(11)",
    "eq12_lhs": "(12), left side", "eq12_rhs": "(12), right side", "h1": "(12), h1",
    "g1": "(12), g1", "eq14_x": "(14), in x", "eq14": "(14), in X", "eq15": "(15)",
    "eq16": "(16)", "r1": "example, item 4.1", "e_factor": "example, item 4.2, factor",
    "e2": "example, item 4.2, e2",
}

#: The printed formulas known to be wrong, with their errata.
_MISPRINTS: dict[str, str] = {"link1_normalised_printed": "koryukin-links-normalised-sign"}

#: Every printed formula of (2)–(17) and items 4.1–4.2, one
#: :class:`~rootstab_lib.papers.PrintedFormula` each (``expr``: sympy text as typed).
FORMULAS: dict[str, PrintedFormula] = {
    k: PrintedFormula(k, _WHERE[k], printed=f"`{v}`", expr=v,
                      expected="misprint" if k in _MISPRINTS else "verified",
                      erratum=_MISPRINTS.get(k, ""))
    for k, v in _FORMULA_TEXT.items()}

ERRATA: list[Erratum] = [
    Erratum(
        key="koryukin-links-normalised-sign",
        where="§ 'Связи', the normalised links just before (6)",
        printed=r"$\frac{a^2-b}{a^2}C_7 + C_5 = 0$",
        correct=r"$\frac{a^2-b}{a^2} - C_7 + C_5 = 0$",
        proof=("Dividing the printed line above it, $a^2-b-a\\cdot a C_7 + a^2C_5=0$, by $a^2$ "
               "gives $T - C_7 + C_5$; sympy reproduces (6), not the printed line "
               "(chapter 4, normalisation)."),
        effect="none — (6) itself is printed correctly",
        test=f"{TEST_FILE}::test_koryukin_normalised_links_erratum",
    ),
    Erratum(
        key="koryukin-K-from-C",
        where="§ 'Связи', after (6)",
        printed=r"$K_i = C_i / a^{(9-i)/2}$",
        correct=r"$K_i = C_i\, a^{(9-i)/2}$",
        proof=("$F(S) = f(S\\sqrt a)/a^{9/2}$ gives $C_m = K_m/a^{(9-m)/2}$ (printed correctly "
               "two lines earlier), hence $K_m = C_m a^{(9-m)/2}$; the example's f(s) (item 4.19) "
               "is reproduced only with the corrected formula."),
        effect="none — the example uses the correct formula",
        test=f"{TEST_FILE}::test_koryukin_K_from_C_erratum",
    ),
    Erratum(
        key="koryukin-12-degree-variable",
        where="text before (12)",
        printed="'the polynomial on the left of (11) is of second degree in the variable X'",
        correct="… of second degree in the variable **t** (it is of degree 4 in X)",
        proof=("sympy: $\\deg_t O = 2$, $\\deg_X O = 4$; the square in (12) is completed in t "
               "(its t-coefficient is 2·(112X²+48Xq−6q²−8X+4q−1))."),
        effect="none — (12) itself is correct",
        test=f"{TEST_FILE}::test_koryukin_eq12_complete_square_in_t",
    ),
    Erratum(
        key="koryukin-12-h1-name",
        where="text after (12) and before (13)",
        printed=r"'Введём обозначения: $p_1 = 4X-1+3q$ … $h_1 = 0$ – прямая'; '$-p_1<0$'",
        correct=r"$h_1 = 4X-1+3q$ (one name; $p_1 = n_1k_1$ is already a plant parameter); "
                r"below the line $h_1 < 0$",
        proof="The same polynomial is called $p_1$ and $h_1$ in two consecutive sentences.",
        effect="none — notation",
        test=f"{TEST_FILE}::test_koryukin_eq12_complete_square_in_t",
    ),
    Erratum(
        key="koryukin-oval-parabola",
        where="text after Fig. 2",
        printed="'in the upper part of the oval (above the parabola) the ninth root lies to the "
                "left of the quadruple pair'",
        correct="… on the part of the oval **below the hyperbola** $g_2 = 0$ (where $g_2<0$) "
                "the ninth root lies to the left; **above** it ($g_2 > 0$) the ninth root lies "
                "to the **right** — both the curve and the direction are reversed",
        proof=("There is no parabola in Figs. 1–3; by (14) $z<x \\iff g_2<0$, and "
               "$g_2\\to+\\infty$ as $q\\to\\infty$, so $z<x$ holds below the hyperbola "
               "and $z > x$ above it (checked at the example's optimum, where $g_2<0$ and "
               "$z<x$, and at the oval's other vertical tangent, where $g_2>0$ and $z>x$)."),
        effect="none — wording",
        test=f"{TEST_FILE}::test_koryukin_ninth_root_left_below_hyperbola",
    ),
    Erratum(
        key="koryukin-z-infinity-one-side",
        where="text after Fig. 2",
        printed="'from (9): on the oval, approaching the line $4X+3q-1=0$, the ninth root tends "
                "to minus infinity'",
        correct="… tends to $-\\infty$ on the admissible arc (below the hyperbola $g_2 = 0$, "
                "larger X) and to $+\\infty$ on the other arc ($g_2 > 0$)",
        proof=("The oval touches the line where the bracket S of (12) vanishes too (at t = 0: "
               "X = 1/28, q = 2/7); the numerator of (9) is $32Xh_1 - S$, so z is 0/0 there, "
               "and on the oval $S = \\pm 8\\sqrt{Xh_1g_1}$ gives $z \\to \\mp\\infty$ on "
               "the two arcs: at t = 0.24, z = −6758 at $X_c(1+10^{-4})$ and +6758 at "
               "$X_c(1-10^{-4})$ (`line_contact`)."),
        effect="none for the optimum (only the admissible arc matters), but the claim as "
               "printed is false on half of the oval",
        test=f"{TEST_FILE}::test_koryukin_ninth_root_infinite_on_one_arc_only",
    ),
    Erratum(
        key="koryukin-thm1-thm2-same-source",
        where="Theorems 1 and 2 (their source references)",
        printed="Theorem 1: '[18. С. 48–49. Теорема 9]'; Theorem 2: '[18. С. 48–49. Теорема 9]' "
                "(verbatim the same)",
        correct="two different statements — Theorem 1 (a quadruple pair is optimal among all "
                "polynomials with the links (6)) and Theorem 2 (which point of the oval is "
                "optimal within that class) — are given the same source; at most one of them "
                "can be Theorem 9 of [18] as stated (reference [18] was not available to us)",
        proof=("The two statements are checked separately here: Theorem 2 by the candidates of "
               "the oval ($O = O_q = 0$ and $O = g_2 = 0$) on a grid of t, Theorem 1 by the "
               "root-parameterised search over every root structure, which finds nothing better "
               "than the quadruple pair."),
        effect="the citation of one theorem is probably copied from the other",
        test=f"{TEST_FILE}::test_koryukin_theorems_1_and_2_are_separate_claims",
    ),
    Erratum(
        key="koryukin-thm2-case2-inequality",
        where="Theorem 2, second case",
        printed=r"'При $t \le t_0 \approx 0{,}201$' (the same condition as the first case)",
        correct=r"При $t > t_0$",
        proof=("Both candidates are computed for t on a grid over (0, 1/3): the all-on-one-"
               "vertical point (15) is optimal exactly for t ≤ t0 = 0.2012637…, the vertical "
               "tangent point (16) for t > t0 (item 3 of the example also reads the theorem so)."),
        effect="the statement as printed is self-contradictory",
        test=f"{TEST_FILE}::test_koryukin_theorem2_cases_switch_at_t0",
    ),
    Erratum(
        key="koryukin-thm2-case2-point",
        where="Theorem 2, second case, last sentences",
        printed="'Это правая точка пересечения овала и гиперболы (15)' (copied from case 1)",
        correct="It is the rightmost point of the oval (vertical tangent, $O = O_q = 0$); "
                "there $g_2 < 0$, so it is not on the hyperbola (15)",
        proof="At the example's optimum (t = 0.24) $O = O_q = 0$ and $g_2 = -0.01926 \\neq 0$.",
        effect="none for the computation, which uses (16)",
        test=f"{TEST_FILE}::test_koryukin_ninth_root_left_below_hyperbola",
    ),
    Erratum(
        key="koryukin-4.4-e2-X6",
        where="example, item 4.4",
        printed="'e1(q)' … '+8602 X^6'",
        correct="e2(q) … +86020 X^6 (86016 exactly; 8.602·10⁴)",
        proof="e2 of item 4.2 at t = 6/25 has the X⁶ coefficient 86016 (sympy, exact).",
        effect="none — (17) uses the correct 1.344·10⁹ = 86016·15625",
        test=f"{TEST_FILE}::test_koryukin_item_4_4_e2_at_t_6_25",
    ),
    Erratum(
        key="koryukin-4.7-root",
        where="example, item 4.7",
        printed="real roots −2.1959, −0.1388, 0.007, 0.232",
        correct="the fourth root is 0.02315 (0.0232, as item 4.8 uses)",
        proof="np.roots and sympy's real_roots of the degree-10 polynomial of item 4.6.",
        effect="none — item 4.8 uses 0.0232",
        test=f"{TEST_FILE}::test_koryukin_item_4_7_real_roots",
    ),
    Erratum(
        key="koryukin-4.17-y",
        where="example, item 4.17 (a printed closed-loop pole)",
        printed=r"imaginary part of the quadruple pair $y\sqrt a = 1{,}3296$",
        correct=r"$y\sqrt a = 0.57959\cdot 2.23607 = 1.2960$ (a digit inserted: 1,296 → "
                r"1,3296, not transposed digits)",
        proof="From items 4.11 and 4.15; the closed loop of plant + recovered controller has "
              "its quadruple pair at −0.3402 ± 1.2960j.",
        effect="changes a printed pole: the oscillation frequency is 1.296 rad/s, not 1.330",
        test=f"{TEST_FILE}::test_koryukin_item_4_17_poles",
    ),
    Erratum(
        key="koryukin-4.19-K8",
        where="example, items 4.19–4.21",
        printed="$K_8 = c_2 = 3{,}271$",
        correct="3.270 ($C_8\\sqrt5 = 1.462556\\cdot 2.236068 = 3.27037$)",
        proof="The paper multiplied the rounded C8 = 1.463 by √5 (= 3.2713).",
        effect="rounding only (3·10⁻⁴ relative), but the multiple root is sensitive to it",
        test=f"{TEST_FILE}::test_koryukin_item_4_19_closed_loop_polynomial",
    ),
    Erratum(
        key="koryukin-4.19-K4",
        where="example, item 4.19",
        printed="$K_4 = 44{,}79$",
        correct="44.78 ($C_4\\,a^{5/2} = 0.801092\\cdot 55.9017 = 44.7824$)",
        proof=("Exact F(S) of item 4.14 scaled by $a^{(9-m)/2}$; even the rounded 0.801 gives "
               "44.777."),
        effect="rounding/typing error of one unit in the last digit",
        test=f"{TEST_FILE}::test_koryukin_item_4_19_closed_loop_polynomial",
    ),
    Erratum(
        key="koryukin-4.20-c0",
        where="example, items 4.20–4.21",
        printed="$c_0 = 5{,}031$",
        correct="5.032 ($K_6 - aK_8 = 21.38390 - 5\\cdot 3.27037 = 5.03203$)",
        proof="Formula (5) with the exact K; the closed loop with c0 = 5.031 does not have the "
              "quadruple pair (chapter 4, sensitivity).",
        effect="rounding/typing error in the last digit",
        test=f"{TEST_FILE}::test_koryukin_item_4_20_controller",
    ),
    Erratum(
        key="koryukin-conclusion-second-mass",
        where="Заключение (conclusion)",
        printed="'…в качестве регулируемой величины выбираем отклонение второй массы'",
        correct="… the displacement of the **third** mass (as in the abstract and (1)–(2))",
        proof=("The plant transfer function of the paper, $p_2p_0n_1/D_{ob}$, is $x_3/u_1$; "
               "$x_2/u_1$ has a numerator of degree 2 (sympy, chapter 4)."),
        effect="none — wording",
        test=f"{TEST_FILE}::test_koryukin_plant_is_u1_to_x3_not_x2",
    ),
]
