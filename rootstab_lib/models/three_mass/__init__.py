r"""The three-mass system with a 3/3 controller (Koryukin & Voevoda 2014).

Three masses :math:`m_1, m_2, m_3` (numbered from the fixed base) on springs
:math:`k_1, k_2, k_3` (``k1`` ties mass 1 to the base), no friction; the force acts on mass 1
and the output is the displacement of mass 3 (eqs. (1)–(2) of Koryukin & Voevoda 2014).  With
:math:`n_i = 1/m_i`, :math:`p_0 = n_2k_2`, :math:`p_1 = n_1k_1`, :math:`p_2 = n_3k_3`,
:math:`p_3 = n_2k_3`, :math:`p_4 = n_1k_2` the plant is

.. math::

    G(s) = \frac{N_{ob}}{D_{ob}(s)} = \frac{p_2p_0n_1}{s^6 + a s^4 + b s^2 + p_0p_1p_2},\qquad
    a = \textstyle\sum p_i,\ b = p_0p_1 + p_0p_2 + p_2p_4 + p_3p_1 + p_3p_4 + p_2p_1 .

A 3/3 controller :math:`C = N_c/D_c` (eq. (4), :math:`D_c` monic) in the loop gives the
closed-loop polynomial :math:`f = D_{ob}D_c + N_{ob}N_c` (the characteristic polynomial of
:math:`1 + GC = 0`, i.e. of **negative** feedback :math:`u = -C\,y`).  Its coefficients
:math:`K_8,\dots,K_0` are affine in the 7 controller parameters and satisfy two linear links;
after :math:`S = s/\sqrt a` the links become (6),
:math:`T - C_7 + C_5 = 0,\ TC_8 - C_6 + C_4 = 0` with :math:`T = 1 - t,\ t = b/a^2`, so the
optimum depends on the plant only through :math:`t \in (0, 1/3)` and the scale :math:`\sqrt a`.

The best controllers put a quadruple complex pair :math:`x \pm iy` on the rightmost vertical
(Theorem 1, quoted by the paper from Koryukin 2013), :math:`F(S) = (S-z)(S^2-2xS+q)^4`,
:math:`q = x^2+y^2`.  :func:`quadruple_pair_derivation` derives (7)–(16) with sympy;
:func:`optimal_normalised` finds the rightmost feasible point of the oval :math:`O(X, q) = 0`
(:math:`X = x^2`), and :func:`max_stability_degree` goes back to the controller by (5).

The package follows the paper:

* :mod:`~rootstab_lib.models.three_mass.plant` — eqs. (1)–(5): the plant, formulas (5), links;
* :mod:`~rootstab_lib.models.three_mass.symbolic` — sympy derivations of (1)–(16);
* :mod:`~rootstab_lib.models.three_mass.oval` — the oval (11)–(16) and Theorem 2's optimum;
* :mod:`~rootstab_lib.models.three_mass.design` — the controller for any plant, checks, t-curves;
* :mod:`~rootstab_lib.models.three_mass.example` — the worked example, items 2–4.21;
* :mod:`~rootstab_lib.models.three_mass.response` — step responses of the closed loop.

Examples
--------
>>> r = max_stability_degree([1, 1, 1], [1, 1, 1])
>>> round(r.t, 6), r.case
(0.24, 2)
>>> round(r.abscissa, 4)
-0.3402
>>> [round(float(v), 3) for v in r.controller_num]
[8.067, -0.1, 12.578, 0.667]
"""

from __future__ import annotations

from rootstab_lib.models.three_mass.design import (
    MaxStabilityResult,
    OptimumCurve,
    RoundedController,
    abscissa_curve,
    closed_loop_poles,
    cluster_radius,
    cluster_spread,
    controller_scales,
    direct_minimisation,
    links_constraints,
    max_stability_degree,
    optimum_curve,
    root_search,
    rounded_controller,
)
from rootstab_lib.models.three_mass.example import (
    WorkedExample,
    worked_example,
)
from rootstab_lib.models.three_mass.oval import (
    Candidate,
    CandidateCurves,
    LineContact,
    NormalisedOptimum,
    OvalFunctions,
    RefinedOptimum,
    ThresholdClosedForm,
    candidate_curves,
    candidates,
    check_t,
    line_contact,
    optimal_normalised,
    oval_functions,
    refine_optimum,
    threshold_t0,
    threshold_t0_closed_form,
)
from rootstab_lib.models.three_mass.plant import (
    ThreeMassPlant,
    links_residual,
    recover_controller,
    shape_parameter_t,
)
from rootstab_lib.models.three_mass.response import StepResponse, step_response
from rootstab_lib.models.three_mass.symbolic import (
    QuadruplePairDerivation,
    SymbolicPlant,
    quadruple_pair_derivation,
    symbolic_plant,
    t_range_identity,
)

__all__ = [
    "MaxStabilityResult",
    "max_stability_degree",
    "controller_scales",
    "direct_minimisation",
    "links_constraints",
    "root_search",
    "RoundedController",
    "rounded_controller",
    "closed_loop_poles",
    "OptimumCurve",
    "optimum_curve",
    "cluster_spread",
    "cluster_radius",
    "abscissa_curve",
    "WorkedExample",
    "worked_example",
    "OvalFunctions",
    "RefinedOptimum",
    "oval_functions",
    "Candidate",
    "check_t",
    "candidates",
    "NormalisedOptimum",
    "optimal_normalised",
    "refine_optimum",
    "threshold_t0",
    "ThresholdClosedForm",
    "threshold_t0_closed_form",
    "CandidateCurves",
    "candidate_curves",
    "LineContact",
    "line_contact",
    "ThreeMassPlant",
    "recover_controller",
    "links_residual",
    "shape_parameter_t",
    "SymbolicPlant",
    "StepResponse",
    "step_response",
    "QuadruplePairDerivation",
    "symbolic_plant",
    "t_range_identity",
    "quadruple_pair_derivation",
]
