r"""What Golubev (2003) prints — the robot-equilibrist on a cylinder.

Yu. F. Golubev, *Робот-эквилибрист на цилиндре* [Robot-equilibrist on a cylinder], 2003
(``../shared/papers/002_…``).  Chapter 3 of the book (``notebooks/03_balancing_robot.ipynb``);
the mechanism is :mod:`rootstab_lib.models.balancing_robot`.

* :data:`PRINTED` — every number of §7 computed from the parameters (μ1, μ2, a_α, a_β, χ, both
  gain sets, the claimed range of α), one :class:`~rootstab_lib.papers.Printed` record each.
  §7 does not say which g it uses; all records are computed with g = 9.8 m/s², the only one of
  9.8, 9.80665, 9.807, 9.81 that reproduces every printed digit.
* :data:`DERIVATION_TEXT` — the printed formulas of §1 ((1.1)–(1.5), with the abbreviations
  (1.3)), OCR damage repaired, as sympy text in the paper's notation; :data:`FORMULAS` — one
  :class:`~rootstab_lib.papers.PrintedFormula` per printed formula and design step of §§1–6,
  re-derived by :mod:`rootstab_lib.checks.golubev2003`.
* :data:`ERRATA` — the misprints and errors, each with the test that proves it
  (``tests/test_golubev2003_examples.py``); :data:`ERRATUM_KINDS` says which are the paper's
  own errors and which are transcription damage (the first three: κ printed as k, lost dots,
  ū printed as y, recorded because each changes a formula's meaning), omissions or unstated
  conventions.

Examples
--------
>>> PRINTED["chi"].value
'0.834'
>>> len(ERRATA) >= 20
True
"""

from __future__ import annotations

from rootstab_lib.papers import Erratum, Printed, PrintedFormula

__all__ = ["PRINTED", "FORMULAS", "DERIVATION_TEXT", "ERRATA", "ERRATUM_KINDS", "TEST_FILE",
           "G_PRINTED_DIGITS", "POLES_SET1_BAR", "POLES_SET2"]

TEST_FILE = "tests/test_golubev2003_examples.py"

#: What kind each erratum of :data:`ERRATA` is, for an honest count (the errata page lists OCR
#: damage only where it changes a formula's meaning, and these three do: κ printed as k
#: collides with the gains k_i, φ for φ̇ changes the state, y for ū is undefined):
#:
#: * ``"paper"`` — the paper's own error or misprint (a wrong formula, value, sign or claim);
#: * ``"transcription"`` — damage done by the OCR of the transcription, not the paper's;
#: * ``"omission"`` — something the paper leaves out (a value, a case);
#: * ``"convention"`` — right under a convention the paper does not state.
ERRATUM_KINDS: dict[str, str] = {
    "golubev-ocr-kappa": "transcription", "golubev-ocr-phidot": "transcription",
    "golubev-ocr-ubar": "transcription",
    "golubev-1deg-sign": "paper", "golubev-discriminant-quarter": "convention",
    "golubev-A-positive": "paper", "golubev-c1-sign": "paper", "golubev-k4-beta-dot": "paper",
    "golubev-5-14-a-beta": "paper", "golubev-s7-a-alpha": "paper",
    "golubev-s7-region-claim": "paper", "golubev-5-back-emf": "paper",
    "golubev-relay-xi0": "paper", "golubev-relay-cases": "omission",
    "golubev-6-2-rotation": "convention", "golubev-6-3-expansion": "paper",
    "golubev-6-4-both-points": "paper", "golubev-6-offset-pairing": "paper",
    "golubev-6-5-offset": "paper", "golubev-s7-g": "omission",
    "golubev-s7-k2-last-digit": "paper", "golubev-s7-rounded-k5": "paper",
}

#: The value of g (m/s²) with which every printed §7 digit is reproduced.
G_PRINTED_DIGITS = 9.8

#: §7: the constants (4.7) of the k4 = 0 design and the poles of the second design (printed).
POLES_SET1_BAR = (-15.0, -16.0, -17.0, -18.0, -19.0)
POLES_SET2 = (-1.0, -1.01, -1.02, -1.03, -1.04)

_S7 = "§7"

PRINTED: dict[str, Printed] = {
    "mu1": Printed(_S7, "mu_1 (s^-2)", "-7.3"),
    "mu2": Printed(_S7, "mu_2 (s^-2)", "11.5"),
    "a_alpha": Printed(_S7, "a_alpha of (5.14) (V/rad)", "-3.6", expected="differs",
                       erratum="golubev-s7-a-alpha",
                       note="the paper's own formula gives -58.7, the corrected one -55.7; "
                            "the same formula without its factor 1/a_bb gives -3.595"),
    "a_beta": Printed(_S7, "a_beta of (5.14) (V/rad)", "-4.45",
                      note="reproduced by the paper's (wrong) formula; the correct value is "
                           "-4.22 (golubev-5-14-a-beta)"),
    "alpha_range": Printed(_S7, "largest |alpha| at rest in the stabilisable region (rad)",
                           "3.14", expected="differs", erratum="golubev-s7-region-claim",
                           note="printed as 'from -pi to pi'"),
    "chi": Printed(_S7, "chi of (4.8)", "0.834",
                   note="g = 9.8; with g = 9.81 chi = 0.8349 -> 0.835"),
    "set1_k1": Printed(_S7 + " set 1 (k4 = 0)", "k1 (V/rad)", "-0.816e5",
                       note="g = 9.8; with g = 9.81 k1 = -0.817e5"),
    "set1_k2": Printed(_S7 + " set 1 (k4 = 0)", "k2 (V/rad)", "0.101e5"),
    "set1_k3": Printed(_S7 + " set 1 (k4 = 0)", "k3 (V·s/rad)", "-0.139e5"),
    "set1_k4": Printed(_S7 + " set 1 (k4 = 0)", "k4 (V·s/rad)", "0"),
    "set1_k5": Printed(_S7 + " set 1 (k4 = 0)", "k5 (V·s/rad)", "-0.337e3"),
    "set2_k1": Printed(_S7 + " set 2", "k1 (V/rad)", "-0.64e2"),
    "set2_k2": Printed(_S7 + " set 2", "k2 (V/rad)", "0.449e1", expected="truncated",
                       erratum="golubev-s7-k2-last-digit",
                       note="computed 4.496, i.e. 0.450e1; 4.49 are the chopped digits, but the "
                            "paper rounds its other gains (k3 = -14.37 -> -0.144e2): a "
                            "last-digit slip"),
    "set2_k3": Printed(_S7 + " set 2", "k3 (V·s/rad)", "-0.144e2"),
    "set2_k4": Printed(_S7 + " set 2", "k4 (V·s/rad)", "0.53"),
    "set2_k5": Printed(_S7 + " set 2", "k5 (V·s/rad)", "-0.95"),
}

#: §1 as printed (reconstructed: κ for the OCR's k): name → sympy text.  Names: the parameters
#: R, m0, J_0, l, m, J_m, J_u, gamma, a, M, J, g; the coordinates alpha, beta (and varphi),
#: their rates alpha_d, beta_d, varphi_d and accelerations alpha_dd, beta_dd, varphi_dd; the
#: motor torque Q; and the names defined earlier in this table (zc, b, c, e, d, kappa, A_aa…).
DERIVATION_TEXT: dict[str, str] = {
    "zc": "(a*M + l*m)/(M + m)",
    "b": "R*(M + m)*(R + zc)",
    "c": "(M + m)*R**2",
    "e": "J_0 + m0*R**2",
    "d": "M*a**2 + m*l**2 + J + J_m + J_u + e",
    "kappa": "R*(M + m)*(2*R + zc)",
    "A_aa": "2*b*(1 + cos(alpha)) + c*(beta**2 + 2*beta*sin(alpha)) + d",
    "A_bb": "2*c*(1 + cos(alpha)) + e",
    "A_ab": "kappa*(1 + cos(alpha)) + c*beta*sin(alpha) + e",
    "a_pp": "J_m + gamma**2*J_u",
    "a_ap": "J_m + gamma*J_u",
    "y0": "-R*(alpha + sin(alpha) - beta*(1 + cos(alpha)))",
    "z0": "R*(1 + cos(alpha) + beta*sin(alpha))",
    "y_b": "y0 - l*sin(alpha)",
    "z_b": "z0 + l*cos(alpha)",
    "T": ("(A_aa*alpha_d**2 + A_bb*beta_d**2 + a_pp*varphi_d**2 - 2*A_ab*alpha_d*beta_d"
          " + 2*a_ap*alpha_d*varphi_d)/2"),
    "U": "-(g/R)*(b*cos(alpha) + c*(1 + beta*sin(alpha)))",
    "I": "b*sin(alpha) - c*beta*cos(alpha)",
    "eq1.5_1": ("A_aa*alpha_dd - A_ab*beta_dd - (-a_ap*varphi_dd + I*(alpha_d**2 + g/R)"
                " - 2*c*(beta + sin(alpha))*alpha_d*beta_d)"),
    "eq1.5_2": ("-A_ab*alpha_dd + A_bb*beta_dd - ((c*beta - I)*alpha_d**2"
                " + 2*c*alpha_d*beta_d*sin(alpha) - g*c/R*sin(alpha))"),
    "eq1.5_3": "a_ap*alpha_dd + a_pp*varphi_dd - Q",
}

#: Derivation steps of §1 checked against :data:`DERIVATION_TEXT` (key → (where, what)).
_DERIVATION_STEPS: dict[str, tuple[str, str]] = {
    "(1.1) y0": ("(1.1)", "y0 (board point O')"),
    "(1.1) z0": ("(1.1)", "z0 (board point O')"),
    "(1.1) y_b, z_b": ("(1.1)", "y_b, z_b (flywheel centre B)"),
    "rolling: board on cylinder": ("§1", "the board rolls on the cylinder without slipping"),
    "rolling: cylinder on floor": ("§1", "the cylinder rolls on the floor without slipping"),
    "(1.2)-(1.3) T": ("(1.2)–(1.3)", "kinetic energy T with a'_αα, a'_ββ, a'_αβ, a_φφ, a_αφ"),
    "(1.4) U": ("(1.4)", "force function U (up to the constant −g m0 R)"),
    "(1.5) eq. 1": ("(1.5)", "first Lagrange equation"),
    "(1.5) eq. 2": ("(1.5)", "second Lagrange equation"),
    "(1.5) eq. 3": ("(1.5)", "third Lagrange equation"),
}

#: The abbreviations (1.2)–(1.3): definitions, checked through T (1.2)–(1.3).
_ABBREVIATIONS = ("zc", "b", "c", "e", "d", "kappa", "A_aa", "A_bb", "A_ab", "a_pp", "a_ap")

#: The design steps of §§1–6 re-derived by :func:`rootstab_lib.checks.golubev2003.design_residuals`
#: (each printed formula, OCR damage repaired, is the one named by the key).
_DESIGN_STEPS: tuple[str, ...] = (
    "(2.2) a_aa", "(2.2) a_ab", "(2.2) a_bb", "(2.2) a_ab = 2 kappa + e", "(2.1) forces, eq. 1",
    "(2.1) forces, eq. 2", "(2.1) no linear velocity terms", "§2 Delta",
    "§2 Delta0 = det of the kinetic matrix", "§2 Delta0 quadratic in gamma",
    "§2 discriminant = 4 x printed D", "(2.3)", "(2.4) alpha_dd", "(2.4) beta_dd",
    "(3.1) row 5 (phi_dd)", "(3.1) det U", "(3.1) b3 a41 - b4 a31",
    *(f"(3.5)-(3.6) a{i}" for i in range(1, 6)),
    *(f"(3.7)-(3.8) a{i} with kappa of (3.7)" for i in range(1, 6)),
    *(f"(3.10) a{i}" for i in range(1, 6)),
    "(4.2)", "§4 B - A d10", "§4 k3 = k4 = 0 combination", "(4.6) d45 ∝ z'_c - bar z'_c",
    "(4.8) chi", "(5.1)", "§5 char. eq. of (5.1) = (2.3)/a_phi_phi", "§5 eigenvector, eq. 2",
    "§5 eigenvector, eq. 1 ∝ (2.3)", "§5 (5.4): input of eta = v^T K2 q is mu a_bb",
    "(6.3) exact = -tan(alpha - atan delta2)", "(6.3) first order", "(6.4)", "(1.6)", "(1.8)",
    "(1.9) solves (1.8)", "(1.10)", "f(gamma): f' = 0 <=> gamma^2 + 2 j gamma - j = 0",
    "f(gamma): f(gamma1) = 1/(2 gamma1)", "f(gamma): f(gamma2) = 1/(2 gamma2)",
)


def _where(step: str) -> str:
    if step.startswith("("):
        return step[:step.index(")") + 1]
    if step.startswith("f(gamma)"):
        return "§1, f(γ)"
    return step.split(" ", 1)[0]


#: Every printed formula of §§1–6: the derivation steps (1.1)–(1.5), the abbreviations
#: (``"(1.3) b"``…), the design steps, and the printed formulas known to be wrong.
FORMULAS: dict[str, PrintedFormula] = {
    **{k: PrintedFormula(k, w, printed=what, equals="the sympy derivation from the rolling "
                         "constraints (derived − printed = 0)")
       for k, (w, what) in _DERIVATION_STEPS.items()},
    **{f"(1.3) {n}": PrintedFormula(f"(1.3) {n}", "(1.2)–(1.3)", printed=f"`{n} = "
                                    f"{DERIVATION_TEXT[n]}`", expr=DERIVATION_TEXT[n],
                                    equals="a definition, checked through T (1.2)–(1.3)")
       for n in _ABBREVIATIONS},
    **{k: PrintedFormula(k, _where(k), printed=k, equals="re-derived with sympy "
                         "(derived − printed = 0)") for k in _DESIGN_STEPS},
    "1-special-1-printed": PrintedFormula(
        "1-special-1-printed", "§1, special motion 1°",
        printed=r"$\ddot\beta = gc\sin\alpha/(Ra'_{\beta\beta})$",
        expr="g*c*sin(alpha)/(R*A_bb)",
        equals="β̈ from the second equation (1.5) at constant tilt, α̇ = β̇ = 0",
        expected="misprint", erratum="golubev-1deg-sign"),
    "6.2-printed": PrintedFormula(
        "6.2-printed", "(6.2)", printed=r"$y_n'' = k[y_n + \delta_3h + \delta_2z_n]$, "
        r"$z_n'' = k[-\delta_2y_n - \delta_1h + z_n]$",
        expr="Matrix([y + delta3*h + delta2*z, -delta2*y - delta1*h + z])",
        equals="the image Ω(−h, y, z)ᵀ of the rotated camera, divided by k",
        expected="misprint", erratum="golubev-6-2-rotation"),
    "6.3-printed": PrintedFormula(
        "6.3-printed", "(6.3)",
        printed=r"$\approx -\operatorname{tg}\alpha + \delta_2(1-\operatorname{tg}\alpha)$",
        expr="-tan(alpha) + delta2*(1 - tan(alpha))",
        equals="the first-order expansion in δ2 of (−sin α + δ2 cos α)/(cos α + δ2 sin α)",
        expected="misprint", erratum="golubev-6-3-expansion"),
}


_T = TEST_FILE + "::"

ERRATA: list[Erratum] = [
    Erratum(
        key="golubev-ocr-kappa",
        where="(1.3), (1.6), (1.8), (4.4) (transcription)",
        printed=r"$k = R(M+m)(2R+z'_c)$, $a'_{\alpha\beta} = k(1+\cos\alpha)+\dots$, "
                r"$k_1 = (Ak_1+B)/c_1$, …",
        correct=r"$\kappa = R(M+m)(2R+z'_c)$ (so $\kappa = b + c$); in (4.4) the right-hand "
                r"sides contain the $\kappa_i$ of (3.2): $k_1 = (A\kappa_1+B)/c_1$, …",
        proof="The sympy derivation from the rolling constraints reproduces (1.2)–(1.5) term by "
              "term with κ = b + c, and (4.4) with κ_i gives exactly the chosen closed-loop "
              "poles (chapter 3, §1 and §4).",
        effect="none — OCR damage of the transcription",
        test=_T + "test_golubev_eq_1_5_derivation_residuals_zero",
    ),
    Erratum(
        key="golubev-ocr-phidot",
        where="(3.1)–(3.3), (4.1) (transcription)",
        printed=r"$x = (\alpha,\beta,\dot\alpha,\dot\beta,\varphi)$, "
                r"$\bar u = \dots + \kappa_5\varphi$, $Q = c_1u - c_2\varphi$",
        correct=r"the fifth state is $\dot\varphi$: $x = (\alpha,\beta,\dot\alpha,\dot\beta,"
                r"\dot\varphi)$, $\kappa_5\dot\varphi$, $Q = c_1u - c_2\dot\varphi$ "
                r"(and 'asymptotically stable in α, β, $\dot\varphi$')",
        proof="With (2.5) solved for $\\ddot\\varphi$ the row $(a_{51}, a_{52}, 0, 0, 0)$ of "
              "(3.1) is the derivative of $\\dot\\varphi$; (4.3) and (6.5) print $\\dot\\varphi$; "
              "the linearisation of the derived equations gives the same matrix.",
        effect="none — OCR damage",
        test=_T + "test_golubev_eq_3_1_state_is_phi_dot",
    ),
    Erratum(
        key="golubev-ocr-ubar",
        where="(4.2) and the line before (4.3) (transcription)",
        printed=r"'the relation between $u$ and $\ddot y$': $A\ddot y + B\alpha - C\beta = "
                r"c_1u - c_2\dot\varphi$",
        correct=r"$A\bar u + B\alpha - C\beta = c_1u - c_2\dot\varphi$",
        proof="Substituting $\\ddot\\alpha$ of (2.4) and $\\ddot\\varphi$ of (2.5) into the third "
              "equation of (2.1) gives this identity with the printed A, B, C (sympy).",
        effect="none — OCR damage",
        test=_T + "test_golubev_eq_4_2_identity",
    ),
    Erratum(
        key="golubev-1deg-sign",
        where="§1, special motion 1°",
        printed=r"$\ddot\beta = \dfrac{gc\sin\alpha}{Ra'_{\beta\beta}}$",
        correct=r"$\ddot\beta = -\dfrac{gc\sin\alpha}{Ra'_{\beta\beta}}$",
        proof="The second equation of (1.5) (verified) with $\\dot\\alpha = \\ddot\\alpha = 0$ is "
              "$a'_{\\beta\\beta}\\ddot\\beta = -(gc/R)\\sin\\alpha$; the paper's own text (for "
              "α > 0 the cylinder has a positive angular acceleration $\\ddot\\psi = "
              "-\\ddot\\beta$) needs the minus.  A simulation with the tilt held by computed "
              "torque gives $\\ddot\\beta < 0$ for α > 0.",
        effect="sign only; the qualitative text is right",
        test=_T + "test_golubev_special_motion_1_constant_tilt",
    ),
    Erratum(
        key="golubev-discriminant-quarter",
        where="§2, discriminant of Δ0(γ)",
        printed=r"$\mathcal D = -J_mJ_u\Delta\{4R^2[Mm(l-a)^2+(M+m)J]+(Ma^2+ml^2+J)e\}$",
        correct=r"this is the reduced discriminant $\mathcal D/4 = B'^2 - AC$; the discriminant "
                r"is $4\times$ it",
        proof="sympy: $(2J_mJ_ua_{\\beta\\beta})^2 - "
              "4J_u(\\Delta-J_ua_{\\beta\\beta})J_m(\\Delta - "
              "J_ma_{\\beta\\beta})$ equals 4 times the printed expression.",
        effect="none — the sign, hence Δ0 > 0, is unaffected",
        test=_T + "test_golubev_discriminant_D",
    ),
    Erratum(
        key="golubev-A-positive",
        where="§4, after (4.2)",
        printed="'Δ0 > 0 is the numerator of A, hence A > 0 for any parameters of the system'",
        correct=r"$A = \Delta_0/(a_{\alpha\varphi}\Delta)$ has the sign of $a_{\alpha\varphi} = "
                r"J_m+\gamma J_u$: $A < 0$ for $\gamma < \gamma^* = -J_m/J_u$; likewise "
                r"$B - Ad_{10} > 0$ and the sign rules $k_1c_1>0$, … need $a_{\alpha\varphi} > 0$",
        proof="Evaluate A for γ = −2j (a_αφ < 0): A < 0 while Δ0 > 0.",
        effect="the sign conclusions of §4 hold only for γ > γ* (true in §7, γ = −10 > −300)",
        test=_T + "test_golubev_A_sign_for_gamma_below_gamma_star",
    ),
    Erratum(
        key="golubev-c1-sign",
        where="§4 after (4.1) vs §7",
        printed=r"'the constants $c_1 > 0$, $c_2 > 0$' — and §7 takes $c_1 = -0.8$ N·m/V",
        correct=r"$c_1 \ne 0$ (its sign is the motor's polarity); §7's gains are computed "
                r"with $c_1 = -0.8$",
        proof="The printed §7 gains are reproduced only with c1 = −0.8; c1 = +0.8 gives all "
              "k_i with the opposite sign.",
        effect="none on the numbers; the stated hypothesis is inconsistent",
        test=_T + "test_golubev_section7_c1_sign",
    ),
    Erratum(
        key="golubev-k4-beta-dot",
        where="§4 after (4.6); §7 after χ",
        printed="'(4.6) makes it possible to do without measuring β'; 'the case when β need "
                "not be measured'",
        correct=r"… without measuring $\dot\beta$: $k_4$ multiplies $\dot\beta$ in (4.3); "
                r"$k_2$ (the gain of β) cannot vanish (§4) and is $\approx 10^4$ V/rad in §7",
        proof="The k4 = 0 design of §7 has k2 = 1.0·10⁴ ≠ 0.",
        effect="wording; β must be measured, β̇ need not",
        test=_T + "test_golubev_k4_zero_removes_beta_dot",
    ),
    Erratum(
        key="golubev-5-14-a-beta",
        where="§5, coefficients after (5.14)",
        printed=r"$a_\beta = \dfrac{\mu_1Ra_{\varphi\varphi}}{(\mu_2-\mu_1)gc|c_1|a_{\alpha\varphi}"
                r"a_{\beta\beta}}$",
        correct=r"$a_\beta = -\dfrac{gca_{\varphi\varphi}}{R|a_{\alpha\varphi}c_1|}$ "
                r"(−4.22 V/rad in §7, not −4.45); the printed one is not even dimensionally a "
                r"V/rad.  The formula for $a_\alpha/a_\beta$ is right, and so is (5.4) with "
                r"its inputs $u_i = \mu_ia_{\beta\beta}U$ (for the principal coordinates "
                r"$\xi_i = v_i^{\mathsf T}K_2q$): the slip is in the return from (5.12) to the "
                r"original coordinates.",
        proof="The unstable principal coordinate is $\\xi_2 = v_2^{\\mathsf T}K_2q$ with "
              "$\\ddot\\xi_2 = \\mu_2\\xi_2 + \\mu_2a_{\\beta\\beta}U$ exactly as (5.4) "
              "prints (sympy); (5.12) then gives the corrected strip, which coincides with the "
              "exact null-controllable strip of the 5-state model at $c_2 = 0$ (left "
              "eigenvector).",
        effect="the scale of the region (5.14) is off by 5 %",
        test=_T + "test_golubev_eq_5_14_coefficients_corrected",
    ),
    Erratum(
        key="golubev-s7-a-alpha",
        where="§7",
        printed=r"$a_\alpha \approx -3.6$ V",
        correct=r"$a_\alpha \approx -55.7$ V/rad (the paper's own formula gives −58.7).  The "
                r"printed −3.6 is that formula with its factor $1/a_{\beta\beta}$ dropped: "
                r"$a_\beta(a_{\alpha\beta} - gc/(\mu_1R)) = -3.595$ (with the printed "
                r"$a_\beta = -4.45$), a slip in the evaluation",
        proof="Evaluate both formulas with the §7 parameters (any g between 9.8 and 9.81), and "
              "the paper's formula times $a_{\\beta\\beta} = 0.06125$ kg·m².",
        effect="15× too small — the origin of the false claim golubev-s7-region-claim",
        test=_T + "test_golubev_section7_a_alpha",
    ),
    Erratum(
        key="golubev-s7-region-claim",
        where="§7 (headline claim on the size of the stabilisable region)",
        printed=r"'the region of controllability of the linear system is very large: if "
                r"$\beta = \dot\alpha = \ddot\beta = 0$, α can lie anywhere from −π to π'",
        correct=r"(read $\dot\beta$ for $\ddot\beta$) with the corrected (5.14), "
                r"$|\alpha| < u_0/|a_\alpha| = 0.216$ rad (12.4°); with the motor's back-EMF "
                r"($c_2 = 0.76$) the exact null-controllable set of the linear model gives "
                r"$|\alpha| < 0.0325$ rad (1.86°) — 100 times smaller than claimed",
        proof="Left eigenvector of the unstable eigenvalue of the 5-state voltage model "
              "(strip |w·x| < u0), confirmed by a linear program (the least max|u| that brings "
              "the state to 0 equals u0 on the strip boundary to 1e-7).",
        effect="invalidates the headline claim; the §7 controllers recover only from "
               "0.07° (set 1) and 0.17° (set 2), a better pole choice from 1.7°",
        test=_T + "test_golubev_section7_stabilisable_region_claim",
    ),
    Erratum(
        key="golubev-5-back-emf",
        where="§5, 'boundaries for the case when the flywheel does not rotate'",
        printed=r"the region (5.14) computed with $\dot\varphi = 0$ in the bounds (5.3)",
        correct=r"the bounds (5.3) move with $\dot\varphi$, which the control itself builds up; "
                r"the stabilisable set is the strip $|w\cdot x| < u_0$ in the 5-dimensional "
                r"space $(\alpha,\beta,\dot\alpha,\dot\beta,\dot\varphi)$; at $\dot\varphi=0$ "
                r"its α-width is 6.6× smaller than (5.14)'s",
        proof="stabilisable_strip vs region_coefficients for c2 = 0.76 and c2 = 0 (equal at "
              "c2 = 0), and the LP check.",
        effect="(5.14) overestimates the region whenever $c_2 > 0$",
        test=_T + "test_golubev_back_emf_strip_vs_lp",
    ),
    Erratum(
        key="golubev-relay-xi0",
        where="§5, the relay law after (5.13)",
        printed=r"$u = u_+$ for $-\sqrt{\mu_2}(\xi_0-\bar u_+) < \dot\xi < \dot\xi_s$, …",
        correct=r"the current $\xi$, not $\xi_0$: $-\sqrt{\mu_2}(\xi-\bar u_+) < \dot\xi < "
                r"\dot\xi_s(\xi)$, …",
        proof="The law with the current ξ brings every tested point of (5.12) to the origin "
              "(simulation).",
        effect="typographical",
        test=_T + "test_golubev_relay_law_reaches_origin",
    ),
    Erratum(
        key="golubev-relay-cases",
        where="§5, the non-stabilisable initial sets before (5.12)",
        printed=r"(5.10) and '$\dot\xi_0 \ge -\sqrt{\mu_2}(\xi_0-\bar u_-)$, $\xi_0 \ge 0$'",
        correct=r"all of $\xi_0 + \dot\xi_0/\sqrt{\mu_2} \ge \bar u_-$ (the condition "
                r"$\xi_0\ge 0$ leaves out e.g. $\xi_0<0$, $\dot\xi_0 \gg 0$, which also escape)",
        proof="$z = \\xi + \\dot\\xi/\\sqrt{\\mu_2}$ obeys "
              "$\\dot z = \\sqrt{\\mu_2}(z - \\bar u)$, "
              "$\\bar u\\le\\bar u_-$; a point with ξ0 < 0, ξ̇0 > 0, z0 > ū− is in neither printed "
              "set and diverges under both u− and u+.",
        effect="none on the final 'iff' statement",
        test=_T + "test_golubev_relay_nonstabilisable_cases",
    ),
    Erratum(
        key="golubev-6-2-rotation",
        where="§6, (6.2) vs the matrix Ω",
        printed=r"$y_n'' = k[y_n + \delta_3h + \delta_2z_n]$, $z_n'' = k[-\delta_2y_n - "
                r"\delta_1h + z_n]$",
        correct=r"(6.2) is right if Ω acts on the coordinates in the order $(y, x, z)$: "
                r"$\Omega\,(y_n, -h, z_n)^{\mathsf T}$ gives rows 1 and 3 of (6.2) exactly, "
                r"δ2 is then the rotation about the normal $Ox$ of the plane of motion and δ3 "
                r"the one about the vertical, as the text after (6.3) and (6.4) says.  The "
                r"order is not stated; in the order $(x, y, z)$ of the right-handed $Oxyz$ "
                r"just introduced, $\Omega\,(-h, y_n, z_n)^{\mathsf T}$ would give "
                r"$y_n'' = k[y_n - \delta_3h - \delta_1z_n]$, $z_n'' = k[z_n + \delta_1y_n + "
                r"\delta_2h]$",
        proof="sympy products Ω·(y, −h, z) (equals (6.2)) and Ω·(−h, y, z) (does not).",
        effect="none — an unstated convention (the axis order of Ω); §6 is self-consistent "
               "with it",
        test=_T + "test_golubev_eq_6_2_camera_rotation",
    ),
    Erratum(
        key="golubev-6-3-expansion",
        where="§6, (6.3)",
        printed=r"$\approx -\operatorname{tg}\alpha + \delta_2(1-\operatorname{tg}\alpha)$ "
                r"('a constant and a proportional error')",
        correct=r"$= -\operatorname{tg}(\alpha - \operatorname{arctg}\delta_2) \approx "
                r"-\operatorname{tg}\alpha + \delta_2(1+\operatorname{tg}^2\alpha)$: α is measured "
                r"with a purely constant error $\operatorname{arctg}\delta_2$",
        proof="Trigonometric identity; sympy series in δ2.",
        effect="the error in α is constant, not constant + proportional",
        test=_T + "test_golubev_eq_6_3_camera_ratio",
    ),
    Erratum(
        key="golubev-6-4-both-points",
        where="§6, before (6.4)",
        printed="'we use (6.2) with n = 2'",
        correct="with n = 1 and n = 2 (the formula combines both images)",
        proof="sympy: (6.4) follows from z'_2 y''_1 − z'_1 y''_2; one point alone cannot "
              "eliminate α.",
        effect="typographical",
        test=_T + "test_golubev_eq_6_4",
    ),
    Erratum(
        key="golubev-6-offset-pairing",
        where="§6, the offset δu before (6.5)",
        printed=r"$\delta u = k_1\delta_\alpha + k_2\bar\delta_\alpha + k_3\delta_\beta + "
                r"k_4\bar\delta_\beta + k_5\bar\delta_\varphi$",
        correct=r"$\delta u = k_1\delta_\alpha + k_2\delta_\beta + k_3\bar\delta_\alpha + "
                r"k_4\bar\delta_\beta + k_5\bar\delta_\varphi$: by (4.3) $k_2$ multiplies β "
                r"and $k_3$ multiplies $\dot\alpha$, so $k_2$ goes with the offset $\delta_\beta$ "
                r"of β and $k_3$ with the offset $\bar\delta_\alpha$ of $\dot\alpha$",
        proof="The linear closed loop measuring β + δβ settles at α = β = 0 with the flywheel "
              "speed of (6.5) (corrected) for δu = k2·δβ, not k3·δβ (equilibrium of A + Bk).",
        effect="the offset of a β error is weighted by the wrong gain (k3/k2 = −1.4 for set "
               "1, −3.2 for set 2)",
        test=_T + "test_golubev_s6_offset_pairing",
    ),
    Erratum(
        key="golubev-6-5-offset",
        where="§6, (6.5)",
        printed=r"$\dot\varphi = c_1\delta u/c_2$",
        correct=r"$\dot\varphi = c_1\delta u/(c_2 - c_1k_5) = -c_1\delta u/(A\kappa_5)$ "
                r"(the law (4.3) itself contains $k_5\dot\varphi$)",
        proof="The linear closed loop with a constant offset δu settles at this φ̇ (simulation "
              "and the equilibrium equation).",
        effect="the printed offset is wrong by the factor $c_2/(c_2-c_1k_5)$: −0.0028 for set 1 "
               "and −1.4·10³ for set 2 of §7 (k5 ≈ c2/c1 there), sign included",
        test=_T + "test_golubev_eq_6_5_flywheel_offset",
    ),
    Erratum(
        key="golubev-s7-g",
        where="§7",
        printed="no value of g is stated",
        correct="g = 9.8 m/s² reproduces every printed digit; with 9.81, χ = 0.835 and "
                "k1 = −0.817·10⁵",
        proof="All §7 records computed with g ∈ {9.8, 9.80665, 9.807, 9.81}.",
        effect="omission",
        test=_T + "test_golubev_section7_which_g",
    ),
    Erratum(
        key="golubev-s7-k2-last-digit",
        where="§7, second gain set",
        printed=r"$k_2 = 0.449\cdot10^1$",
        correct=r"$k_2 = 4.496 \approx 0.450\cdot10^1$: a slip in the last digit.  Not a "
                r"chopped value: the paper rounds its other gains ($k_3 = -14.37 \to "
                r"-0.144\cdot10^2$, set 1's $k_1 = -81594 \to -0.816\cdot10^5$, "
                r"$k_5 = -336.9 \to -0.337\cdot10^3$; chopping would print −0.143, −0.815, "
                r"−0.336)",
        proof="voltage_gains with the printed poles, g = 9.8 (9.81 gives 4.500); the other "
              "printed gains are the rounded, not the chopped, computed values.",
        effect="last digit",
        test=_T + "test_golubev_section7_gains_set2",
    ),
    Erratum(
        key="golubev-s7-rounded-k5",
        where="§7, second gain set, as printed",
        printed=r"$k_5 = -0.95$",
        correct=r"$k_5 = -0.9507$; the rounded value equals $c_2/c_1$ exactly, so "
                r"$\kappa_5 = (c_1k_5-c_2)/A = 0$, $a_5 = 0$: the printed gains leave a "
                r"closed-loop eigenvalue at 0 (the flywheel speed is not stabilised)",
        proof="Closed-loop eigenvalues of the voltage model with the printed (rounded) gains.",
        effect="with the printed digits the flywheel speed drifts; give k5 to ≥ 4 digits",
        test=_T + "test_golubev_section7_rounded_gains_set2_zero_eigenvalue",
    ),
]
