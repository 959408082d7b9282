r"""Borovoy 1990, "Stability of a manipulator with force feedback": what it prints, and its errata.

The paper (Izv. AN SSSR, MTT, 1990; received 22.04.1986) prints **no numerical values** — only
formulas and orderings of slopes — so :data:`PRINTED` is empty and the printed formulas are
kept in :data:`FORMULAS`, one :class:`~rootstab_lib.papers.PrintedFormula` per formula or claim
of §§1–9, each with the verdict our check is expected to give.
:func:`rootstab_lib.checks.borovoy1990.formula_outcomes` re-does every check (sympy; exact);
``tests/test_checks.py`` asserts each verdict.

Notation of the checks: :math:`d = J_1 - J_2 > 0`, :math:`E = d + J_1\gamma_3`,
:math:`D_1 = \sigma\gamma_3(\sigma\gamma_3 + E/\tau)`, :math:`q = \sqrt{D_1}`; all of
:math:`J_2, d, \sigma, \tau, \beta, \gamma_1, \gamma_2, \gamma_3` positive.

Examples
--------
>>> len(ERRATA) >= 9
True
>>> FORMULAS["3.2-B"].expected
'misprint'
"""

from __future__ import annotations

from rootstab_lib.papers import Erratum, Printed, PrintedFormula

__all__ = ["PRINTED", "FORMULAS", "ERRATA"]

#: The paper prints no numbers (only formulas); see :data:`FORMULAS`.
PRINTED: dict[str, Printed] = {}

_T = "tests/test_borovoy1990_examples.py::"


def _r(key: str, where: str, printed: str, verdict: str = "verified", erratum: str = "",
       expr: str = "") -> tuple[str, PrintedFormula]:
    return key, PrintedFormula(key, where, printed, expr=expr, expected=verdict, erratum=erratum)


#: The printed formulas and claims of §§1–9.  ``expr`` (sympy text) is given where the check
#: parses the printed expression itself; symbols: J1, J2, sigma, tau, beta, gamma1..3, a1..a3,
#: b1..b3 as in the paper.
FORMULAS: dict[str, PrintedFormula] = dict([
    _r("1-program", "§1, programmed motion", r"$x_* = \mathrm{const}$, $\varepsilon_* = "
       r"\mathrm{const}$", "misprint", "borovoy-program-velocity"),
    _r("1-stationary", "§1, stationary solution",
       r"$\dot x = \dot x_*$, $\varepsilon = 0$, $u = (c_2 + \rho^2\theta)x_*/(\rho c_1)$",
       "misprint", "borovoy-stationary-u"),
    _r("1.6", "(1.6)", r"$J_1 > J_2$", "verified"),
    _r("1.7", "(1.7)–(1.8)", r"$\Phi_5 + K\Psi_3 = 0$ with $a_i, b_i$, $K = \nu J_1/(mJ_2)$"),
    _r("2-l1", "§2, initial points", r"$\gamma_2 = l_1\gamma_1$, $l_1 = \sigma/J_2 + 1/\tau$"),
    _r("2-l2", "§2, limit points", r"$\gamma_2 = l_2\gamma_1$, "
       r"$l_2 = (1+\gamma_3)(\sigma/J_1 + 1/\tau)$"),
    _r("2-psi", "§2, departure from the double zero", r"roots leave $\lambda = 0$ along the "
       r"imaginary axis ($\psi = \frac12(n_1 - n_2)\pi$)"),
    _r("3.1", "(3.1)", r"$-a_3\omega^2 + a_1\omega^4 + K(b_3 - b_1\omega^2) = 0$, "
       r"$-a_2\omega^3 + \omega^5 + K(b_2\omega - \omega^3) = 0$"),
    _r("3.2-A", "(3.2)", r"$A = a_1 - b_1$"),
    _r("3.2-B", "(3.2)", r"$B = a_2 + a_1b_2 - a_2b_1 - b_3$", "misprint", "borovoy-eq3.2-B",
       expr="a2 + a1*b2 - a2*b1 - b3"),
    _r("3.2-C", "(3.2)", r"$C = a_3b_2 - a_2b_3$"),
    _r("3.2-z", "§3, roots of (3.2)", r"$z_\mp = (B \mp \sqrt D)/2A$, $D = B^2 - 4AC$"),
    _r("3.3", "(3.3)", r"$B \le 0 \iff \gamma_2 \le l_3\gamma_1$, "
       r"$l_3 = (1+\gamma_3)(J_1-J_2)/[(J_1-J_2+J_1\gamma_3)\tau]$"),
    _r("3.4", "(3.4)", r"$D \le 0 \iff l_4\gamma_1 \le \gamma_2 \le l_5\gamma_1$, $l_{4,5}$, "
       r"$D_1$"),
    _r("3.5", "(3.5)", r"$0 < l_4 < l_3 < l_5$"),
    _r("4.1", "(4.1)", r"$\Delta\delta = 2\omega^4\Delta K(B - 2A\omega^2)/\Delta_0$, $\Delta_0$"),
    _r("4.2", "(4.2)", r"$\Delta\delta(z_\mp) = \pm 2z_\mp^2\Delta K\sqrt D/\Delta_0$"),
    _r("5.1", "(5.1)", r"$a_2 > z_+ \iff \gamma_2 < l_1\gamma_1,\ \gamma_2 < l_6\gamma_1$, $l_6$"),
    _r("5.2", "(5.2)", r"$b_2 > z_+ \iff \gamma_2 < l_2\gamma_1,\ \gamma_2 < l_7\gamma_1$, $l_7$"),
    _r("5.3", "(5.3)–(5.4)", r"$a_2 < z_- \iff \gamma_2 < l_1\gamma_1,\ \gamma_2 > l_6\gamma_1$;"
       r" $b_2 < z_- \iff \gamma_2 < l_2\gamma_1,\ \gamma_2 > l_7\gamma_1$"),
    _r("5.5", "(5.5)", r"$K_+ - K_- = \sqrt D(\gamma_2 - l\gamma_1)/[A(\gamma_2 - l_2\gamma_1)]$"
       r", $l = (1+\gamma_3)(\sigma/J_2 + 1/\tau)$"),
    _r("5.5-name", "(5.5)", r"the slope of (5.5) is named $l_3$", "misprint",
       "borovoy-eq5.5-name-l8"),
    _r("6.1", "(6.1)", r"$-3a_2\omega^2 + 5\omega^4 + K(b_2 - 3\omega^2) = 0$, "
       r"$-2a_3\omega + 4a_1\omega^3 - 2Kb_1\omega = 0$"),
    _r("6.2", "§6, (6.2)", r"$(a_3b_2 - a_2b_3)\Delta\rho^3 - 2a_3b_3\Delta\rho^2\Delta\varphi = 0$"
       r", $\Delta\varphi = \Delta\rho\gamma_1\gamma_3/(2\gamma_2)$"),
    _r("6.3", "(6.3)", r"$\gamma_1 = 0$: $\Delta\varphi = -\Delta\rho^3\tau(J_1 - J_2 + J_1"
       r"\gamma_3)/(2\beta\gamma_2)$"),
    _r("6.5", "(6.4)–(6.6)", r"$a_2 - 2\omega^2 + K = 0$, $a_3 - 2a_1\omega^2 + Kb_1 = 0$, "
       r"$-\omega^4 + Kb_2 = 0$, $-a_1\omega^4 + Kb_3 = 0$"),
    _r("6.7", "(6.7)–(6.8)", r"$\omega^2 = (a_3 - a_2b_1)/2(a_1 - b_1)$, $b_3 = a_1b_2$, "
       r"$B/2A = (a_3 + a_1b_2 - a_2b_1 - b_3)/2(a_1 - b_1)$"),
    _r("7.1", "(7.1)–(7.2)", r"$l_2 \ge l_5 \iff [J_1\sqrt{D_1} - (J_1-J_2)\sigma]^2 \ge 0$; "
       r"$L_0 = -(1 - J_2/J_1)$, $L_1 = (1 - J_2/J_1)/(1 + J_1/(\sigma\tau))$"),
    _r("7-l5l7", "§7", r"$l_5 \gtrless l_7 \iff J_1\sqrt{D_1} - (J_1-J_2)\sigma \gtrless 0$: "
       r"$l_5 < l_7$ on $(0, L_1)$"),
    _r("7-l7l2", "§7", r"$l_7 > l_2$ on $(0, L_1)$, $l_7 < l_2$ on $(L_1, \infty)$"),
    _r("7-L2", "§7", r"$l_1 > l_2$ on $(0, L_2)$, $L_2 = (1 - J_2/J_1)/(1 + J_2/(\sigma\tau))$",
       "misprint", "borovoy-L2", expr="(1 - J2/J1)/(1 + J2/(sigma*tau))"),
    _r("7.3", "(7.3)–(7.4)", r"$l_1 \ge l_5 \iff [J_2\sqrt{D_1} - (1+\gamma_3)(J_1-J_2)\sigma]^2"
       r" \ge 0$; $L_3 = (1 - J_2/J_1)J_1\sigma/(J_2^2T)$, $T = 1/\tau + (2 - J_1/J_2)\sigma/J_2$"),
    _r("7-l5l6", "§7", r"$l_5 < l_6$ on $(0, L_3)$, $l_5 > l_6$ on $(L_3, \infty)$ ($T>0$); "
       r"$l_5 < l_6$ for $T \le 0$"),
    _r("7-l1l6", "§7", r"$l_1 < l_6$ on $(0, L_3)$, $l_1 > l_6$ on $(L_3, \infty)$ ($T>0$); "
       r"$l_1 < l_6$ for $T \le 0$"),
    _r("7.5", "(7.5)", r"$T > 0 \Rightarrow 0 < L_1 < L_2 < L_3$"),
    _r("2-5-gamma1", "§§2–5, lines and regions in the (γ1, γ2) plane",
       r"$\gamma_2 = l_1\gamma_1$ (and $l_2$): the *line* of imaginary roots; (3.4) "
       r"$D \le 0 \iff l_4\gamma_1 \le \gamma_2 \le l_5\gamma_1$; (5.1)–(5.4) — "
       r"no condition on the sign of $\gamma_1$", "misprint", "borovoy-sec2-5-gamma1-positive"),
    _r("4-twice", "§4, after (4.2)", r"при $\omega \neq 0$, $\Delta_0 \neq 0$, "
       r"$D \neq 0$ корни (1.7) пересекают мнимую ось ровно два раза", "misprint",
       "borovoy-sec4-at-most-twice"),
    _r("9.1", "(9.1)", r"$0 < \gamma_3 < L_1 \Rightarrow l_6 > l_1 > l_2 > l_5,\ l_7 > l_2$"),
])

ERRATA: list[Erratum] = [
    Erratum(
        key="borovoy-program-velocity", where="§1, programmed motion",
        printed=r"$x_* = \mathrm{const}$, $\varepsilon_* = \mathrm{const}$",
        correct=r"$\dot x_* = \mathrm{const}$ (motion at constant velocity, as the abstract "
                r"says), $\varepsilon_* = \mathrm{const}$",
        proof=r"With $x_*$ constant the stationary solution is $\dot x = 0$, $u = 0$, which "
              r"contradicts the printed $u \neq 0$; substituting $x = Vt + x_0$, "
              r"$\varepsilon = e_0$, $u = u_0$ into (1.1)–(1.2) (sympy, chapter 2 §2.1) gives a "
              r"solution for every constant $V = \dot x_*$.",
        effect="none on the stability analysis (it is about deviations)",
        test=_T + "test_borovoy_section1_stationary_solution_needs_constant_velocity"),
    Erratum(
        key="borovoy-stationary-u", where="§1, stationary solution",
        printed=r"$u = (c_2 + \rho^2\theta)x_*/(\rho c_1)$",
        correct=r"$u = (c_2 + \rho^2\theta)\dot x_*/(\rho c_1) = \sigma\dot x_*/\beta$ "
                r"(and the constant lag $x - x_* = -\sigma\dot x_*/(\beta k\kappa_1) - "
                r"\kappa_3\varepsilon_*$)",
        proof=r"The rod equation $J_2\ddot x = -\sigma\dot x + \rho^2\nu\varepsilon + \beta u$ "
              r"with $\ddot x = 0$, $\varepsilon = 0$ gives $u = \sigma\dot x_*/\beta$ (sympy "
              r"solve, chapter 2 §2.1); a voltage proportional to a position is not stationary.",
        effect="none on the stability analysis",
        test=_T + "test_borovoy_section1_stationary_solution_needs_constant_velocity"),
    Erratum(
        key="borovoy-eq3.2-B", where="(3.2)",
        printed=r"$B = a_2 + a_1b_2 - a_2b_1 - b_3$",
        correct=r"$B = a_3 + a_1b_2 - a_2b_1 - b_3$",
        proof=r"Eliminating K from (3.1) gives $(a_3 - a_1z)(b_2 - z) - (a_2 - z)(b_3 - b_1z) = "
              r"Az^2 - Bz + C$ exactly with $a_3$; the printed $B$ leaves the residual "
              r"$\beta z(\gamma_1 - \gamma_2)/(J_2\tau)$. The paper itself uses the correct "
              r"form in §6 ($B/2A$) and in (3.3)–(3.5).",
        effect="typographical: (3.3)–(5.5) are right only with the corrected B",
        test=_T + "test_borovoy_eq3_2_crossing_equation_B_misprint"),
    Erratum(
        key="borovoy-eq5.5-name-l8", where="(5.5)",
        printed=r"$K_+ - K_- = \sqrt D(\gamma_2 - l_3\gamma_1)/A(\gamma_2 - l_2\gamma_1)$, "
                r"$l_3 = (1+\gamma_3)(\sigma/J_2 + 1/\tau)$",
        correct=r"the slope is $l_8 = (1+\gamma_3)(\sigma/J_2 + 1/\tau)$ (the name $l_3$ "
                r"is already the slope of (3.3)); §§8–9 use $l_8$",
        proof=r"The identity (5.5) holds exactly with $l_8$ (sympy, reduced modulo "
              r"$s^2 = D$); $l_8 - l_3 \neq 0$, and (6.8) $b_3 = a_1b_2$ is $\gamma_2 = "
              r"l_8\gamma_1$ as §8 states.",
        effect="a name clash only; the formula is right",
        test=_T + "test_borovoy_eq5_5_difference_of_crossings_slope_is_l8"),
    Erratum(
        key="borovoy-L2", where="§7, threshold $L_2$ ($l_1 = l_2$)",
        printed=r"$L_2 = (1 - J_2/J_1)/(1 + J_2/(\sigma\tau))$",
        correct=r"$L_2 = (J_1/J_2 - 1)/(1 + J_1/(\sigma\tau)) = (J_1/J_2)L_1$",
        proof=r"$l_1 - l_2 = [\,(J_1-J_2)\sigma\tau - J_2\gamma_3(J_1 + \sigma\tau)\,]/"
              r"(J_1J_2\tau)$ vanishes at the corrected value; at the printed value it does "
              r"not (e.g. $J_1 = 2$, $J_2 = \sigma = \tau = 1$: printed 1/4, correct 1/3).",
        effect="the ordering (7.5) still holds, but the γ3-range where $l_1 > l_2$ is misplaced "
               "by the printed value",
        test=_T + "test_borovoy_section7_threshold_L2_misprint"),
    Erratum(
        key="borovoy-sec9-interval-l5", where="§9, first case of Fig. 3",
        printed=r"при $l_2\gamma_1 < \gamma_2 < l_2\gamma_1$ … устойчиво для "
                r"$K \in (0, K_-) \cup (K_+, \infty)$",
        correct=r"$l_5\gamma_1 < \gamma_2 < l_2\gamma_1$",
        proof=r"The printed interval is empty; the next cases are $\gamma_2 = l_2\gamma_1$ and "
              r"$l_2\gamma_1 < \gamma_2 < l_1\gamma_1$, and crossings exist only above "
              r"$l_5\gamma_1$; the exact stable sets for $0 < \gamma_3 < L_1$ on a grid of "
              r"$(l_5, l_2)$ are $(0, K_-) \cup (K_+, \infty)$.",
        effect="typographical",
        test=_T + "test_borovoy_section9_case_l5_to_l2_two_intervals"),
    Erratum(
        key="borovoy-sec9-K-minus-positive", where="§9, after (9.1)",
        printed=r"следовательно здесь $K \rightarrow > 0$",
        correct=r"$K_- > 0$",
        proof=r"(5.3), (5.4) fail under (9.1), so $z_- < b_2 < a_2$ and "
              r"$K_- = z_-(a_2 - z_-)/(b_2 - z_-) > 0$; checked on a grid of "
              r"$(\gamma_3, \gamma_2/\gamma_1)$ with $\gamma_3 < L_1$, $\gamma_2 > l_5\gamma_1$.",
        effect="garbled symbol",
        test=_T + "test_borovoy_section9_K_minus_positive_below_L1"),
    Erratum(
        key="borovoy-sec8-vyshnegradsky", where="§8",
        printed="диаграммы Вышнегородского",
        correct="Вышнеградского (I. A. Vyshnegradsky), as in §2",
        proof="Spelling of the name; §2 spells it correctly.",
        effect="none", bibliographic=True),
    Erratum(
        key="borovoy-ref4-bulgakov", where="References, [4]",
        printed="Булгаков В. В. Колебания. М.: Гостехиздат, 1954",
        correct="Булгаков Б. В. (Boris V. Bulgakov)",
        proof="The author of 'Колебания' (Gostekhizdat, 1954, 892 pp.) is B. V. Bulgakov; "
              "the initial Б is printed as В.",
        effect="none", bibliographic=True),
    Erratum(
        key="borovoy-sec2-5-gamma1-positive",
        where="§2 (Vyshnegradsky lines), (3.4), (5.1)–(5.4)",
        printed=r"«уравнение $\gamma_2 = l_1\gamma_1$ определяет … прямую, точки которой "
                r"соответствуют чисто мнимым корням (2.1)» (likewise $l_2$); "
                r"$D \le 0 \iff l_4\gamma_1 \le \gamma_2 \le l_5\gamma_1$; (5.1)–(5.4) "
                r"stated for every $\gamma_1$",
        correct=r"only the half-lines $\gamma_1 > 0$ carry imaginary roots; (3.4) is "
                r"$l_4 \le \gamma_2/\gamma_1 \le l_5$ (for $\gamma_1 < 0$: "
                r"$l_5\gamma_1 \le \gamma_2 \le l_4\gamma_1$); (5.1)–(5.4) hold for "
                r"$\gamma_1 > 0$ (for $\gamma_1 < 0$ the $l_1$, $l_2$, $l_6$, $l_7$ "
                r"inequalities reverse). Only (3.3) holds for both signs",
        proof=r"On $\gamma_2 = l_1\gamma_1$, (2.1) factors as $(\lambda + a_1)(\lambda^2 + a_2)$ "
              r"with $a_2 = \beta\gamma_1/(J_2\tau)$: for $\gamma_1 < 0$ the roots "
              r"$\pm\sqrt{-a_2}$ are real and the count of right roots is 1 on both sides; "
              r"$D$ is a quadratic form in $(\gamma_1, \gamma_2)$, so $D < 0$ at "
              r"$\gamma_2 = \tfrac12(l_4 + l_5)\gamma_1$, $\gamma_1 = -1$, where the printed "
              r"interval is empty; $Q(a_2) = (a_1a_2 - a_3)(a_2 - b_2)$ and "
              r"$a_2 - b_2 \propto \gamma_1$. E.g. $J_1 = 2$, $J_2 = \sigma = \beta = \tau = 1$,"
              r" $\gamma_3 = 0.1$, $(\gamma_1, \gamma_2) = (-1, -3)$: printed (5.1) holds "
              r"but $a_2 = -1 < z_+ \approx -0.127$.",
        effect="overstatement, not a misprint: an unstated hypothesis γ1 > 0; none on §§8–9 "
               "(γ1 ≤ 0 is disposed of in §8 by the argument of §4 alone)",
        test=_T + "test_borovoy_sections2_to_5_slope_conditions_need_gamma1_positive"),
    Erratum(
        key="borovoy-sec4-at-most-twice", where="§4, after (4.2)",
        printed=r"при выполнении условий $\omega \neq 0$, $\Delta_0 \neq 0$, $D \neq 0$ "
                r"корни (1.7) пересекают мнимую ось ровно два раза с изменением $K$",
        correct=r"at most twice, counting real $K$ of both signs: twice iff $D > 0$, $B > 0$, "
                r"$C > 0$ (both $z_\mp > 0$); once iff $C < 0$, i.e. $\gamma_1\gamma_2 < 0$; "
                r"never if $D < 0$ or $B < 0 < C$. In the paper's problem ($K > 0$) a crossing "
                r"counts only if its $K_\mp > 0$: at $J_1 = 2$, $J_2 = \sigma = \beta = \tau = 1$"
                r", $\gamma_3 = 0.25$, $\gamma_2/\gamma_1 = \tfrac12(l_5 + l_2)$, $D, B, C > 0$ "
                r"but $K_+ \approx -1.02$, $K_- \approx -8.79$: no crossing for $K > 0$",
        proof=r"$C = \beta^2\gamma_1\gamma_2\gamma_3/(J_1J_2\tau^2(1+\gamma_3))$ (sympy); "
              r"a brute-force count of right roots over a grid of real $K \neq 0$ at "
              r"$J_1 = 2$, $J_2 = \sigma = \beta = \tau = 1$, $\gamma_3 = 0.1$, "
              r"$\gamma_1 = 1$ changes 0 times for $\gamma_2 = 0.5l_4$ ($D > 0$, "
              r"$z_\mp < 0$) and for $\gamma_2 = l_3$ ($D < 0$), and once for "
              r"$\gamma_2 = -1$ ($C < 0$).",
        effect="overstatement, not a misprint; §9 itself uses the correct count (no crossing for "
               "0 < γ2 < l5γ1)",
        test=_T + "test_borovoy_section4_roots_cross_at_most_twice"),
    Erratum(
        key="borovoy-sec5-missing-and", where="§5, before (5.1)",
        printed=r"«Пусть $a_2 > z_+$, тогда $2Aa_2 - B > 0$ $(2Aa_2 - B)^2 > D$»",
        correct=r"$2Aa_2 - B > 0$ **и** $(2Aa_2 - B)^2 > D$ (two conditions joined by «и»)",
        proof=r"On a grid of rays $\gamma_2 = r\gamma_1$ with $D > 0$ ($J_1 = 2$, "
              r"$J_2 = \sigma = \beta = \tau = 1$, $\gamma_3 = 0.1$) $a_2 > z_+$ holds exactly "
              r"when both inequalities hold, i.e. when $\gamma_2 < l_1\gamma_1$ and "
              r"$\gamma_2 < l_6\gamma_1$ (5.1).",
        effect="garbled symbol (a word lost in the OCR text, as «K → > 0» in §9)",
        test=_T + "test_borovoy_section5_a2_above_z_plus_is_two_conditions"),
    Erratum(
        key="borovoy-sec9-touch-on-l5", where=r"§9, the case $\gamma_2 = l_5\gamma_1$",
        printed=r"«здесь произойдет касание корнями мнимой оси без перехода в правую "
                r"полуплоскость»",
        correct=r"true for $\gamma_3 < L_1$ and $\gamma_3 > L_3$; for "
                r"$L_1 \le \gamma_3 \le L_3$ the double crossing value "
                r"$K_5 = K_+ = K_-$ on $l_5$ is $\le 0$ or infinite, so for $K > 0$ no root "
                r"touches the axis (stable for every $K > 0$)",
        proof=r"At $J_1 = 2$, $J_2 = \sigma = \beta = \tau = 1$ ($L_1 = 1/6$, $L_3 = 1$) "
              r"and $\gamma_1 = 1$: $K_5 > 0$ at $\gamma_3 = 1/12$ and $2$, $K_5 < 0$ at "
              r"$\gamma_3 = 0.3, 0.5, 0.9$; just above $l_5$ the exact stable set is "
              r"$(0, \infty)$ there, and has a small gap around $K_5$ where $K_5 > 0$.",
        effect="false claim (statement), not a misprint",
        test=_T + "test_borovoy_section9_no_touching_on_l5_between_L1_and_L3"),
    Erratum(
        key="borovoy-sec9-not-analogous", where="§9, last sentence",
        printed=r"«Все оставшиеся случаи для различных значений $\gamma_2$ рассматриваются "
                "аналогично.»",
        correct=r"for $L_1 < \gamma_3 < L_3$ they are not analogous: (9.1) fails, $K_\pm < 0$ "
                r"just above $l_5$, and the set stable for every $K > 0$ reaches up to $l_2$ "
                r"($L_1 < \gamma_3 < L_2$) or $l_1$ ($L_2 < \gamma_3 < L_3$), not $l_5$ "
                r"(chapter 2, the atlas)",
        proof=r"Exact stable sets (RootLocus) at $J_1 = 2$, $J_2 = \sigma = \beta = \tau = 1$: "
              r"below $L_1$ a point between $l_5$ and $l_2$ has $(0, K_-) \cup (K_+, \infty)$; "
              r"at $\gamma_3 = \tfrac12(L_1 + L_2)$ every ray between $l_5$ and $l_2$, at "
              r"$\gamma_3 = \tfrac12(L_2 + L_3)$ every ray between $l_5$ and $l_1$, has "
              r"$(0, \infty)$.",
        effect="false claim (statement), not a misprint",
        test=_T + "test_borovoy_section9_remaining_cases_not_analogous_between_L1_and_L3"),
    Erratum(
        key="borovoy-fig2-by-one", where="§2, caption of Fig. 2",
        printed="«Штриховкой выделена сторона границы области, при переходе на которую "
                "соответствующее число корней с положительной действительной частью "
                "уменьшается на единицу»",
        correct=r"by one across $\gamma_2 = 0$ (a real root through 0); by two across "
                r"$\gamma_2 = l_1\gamma_1$ (a pair $\pm i\omega$): the count jumps "
                r"$0 \leftrightarrow 2$ there",
        proof=r"Exact Routh counts of (2.1) at $J_1 = 2$, $J_2 = \sigma = \beta = \tau = 1$, "
              r"$\gamma_3 = 0.1$: 0 at $\gamma_2 = 0.99\,l_1\gamma_1$, 2 at "
              r"$1.01\,l_1\gamma_1$; 0 at $\gamma_2 = 0.01$, 1 at $-0.01$.",
        effect="overstatement in a caption",
        test=_T + "test_borovoy_fig2_caption_count_jumps_by_two_across_l1"),
]
