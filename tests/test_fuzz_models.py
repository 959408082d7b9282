"""Fuzz test: every public numeric callable of the paper models rejects bad input cleanly.

Same guarantee as ``tests/test_fuzz.py`` for the generic modules, extended to
``models.balancing_robot``, ``models.manipulator``, ``models.three_mass`` and
``models.bendrikov1971``: for each callable a cheap valid call is given; each argument in turn is
replaced by a bad value and the only allowed outcome is ``ValueError``/``TypeError`` whose message
names the argument.
"""

from __future__ import annotations

import math

import pytest
from test_fuzz import BAD_NUM, BAD_POS, BAD_SEQ, check_bad_call, fuzz_params

from rootstab_lib.models import balancing_robot as br
from rootstab_lib.models import bendrikov1971 as bk
from rootstab_lib.models import manipulator as mp
from rootstab_lib.models import three_mass as tm

BAD_OBJ = [None, "abc", object(), 1.0]
BAD_INT = [-1, 1.5, None, "x"]
# for vectorised arguments (a list of numbers is valid there)
BAD_VEC = [math.nan, math.inf, None, "abc", object(), 1j, [1.0, math.nan]]
BAD_UNIT = [None, "abc", object(), 1j, [], [1.0, "x"]]

RP = br.RobotParams()
AXIS = mp.ManipulatorParams(M=2.0, m=0.5, J=1e-5, rho=5e-4, theta=10.0, c1=0.025, c2=1.25e-3,
                            tau=2e-3, k=10.0)
PL = mp.Plant(2, 1, 1, 1, 1)
TMP = tm.ThreeMassPlant([1, 1, 1], [1, 1, 1])
POLES5 = [-1.0, -2.0, -3.0, -4.0, -5.0]

# (callable, valid positional args, valid kwargs, {arg: (bad values, name in message)})
CASES = [
    # ------------------------------------------------------------- balancing robot
    (br.coefficients, [RP], {}, {0: (BAD_OBJ, "params")}),
    (br.linear_model, [RP], {}, {0: (BAD_OBJ, "params"), "input": (["abc", None, 1.0], "input")}),
    (br.mu_roots, [RP], {}, {0: (BAD_OBJ, "params")}),
    (br.region_coefficients, [RP], {}, {0: (BAD_OBJ, "params")}),
    (br.region_coefficients_paper, [RP], {}, {0: (BAD_OBJ, "params")}),
    (br.stabilisable_strip, [RP], {}, {0: (BAD_OBJ, "params")}),
    (br.hold_tilt_torque, [RP], {}, {0: (BAD_OBJ, "params")}),
    (br.mass_matrix, [RP, 0.1, 0.2], {}, {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha"),
                                         2: (BAD_NUM, "beta")}),
    (br.accelerations, [RP, [0.1, 0.0, 0.0, 0.0, 0.0, 0.0]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_SEQ, "state"), "Q": (BAD_NUM, "Q")}),
    (br.beta_ddot_constant_tilt, [RP, 0.1], {}, {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "alpha")}),
    (br.camera_ratio, [0.1, 0.2], {}, {0: (BAD_VEC, "alpha"), 1: (BAD_VEC, "delta2")}),
    (br.char_poly_coeffs, [POLES5], {}, {0: (BAD_SEQ, "poles")}),
    (br.design_poles, [1.0, 0.5], {}, {0: (BAD_POS, "scale"), 1: (BAD_NUM, "spacing")}),
    (br.f_gamma, [0.5, 0.3], {}, {0: (BAD_VEC, "gamma"), 1: (BAD_VEC, "j")}),
    (br.f_gamma_extrema, [0.3], {}, {0: (BAD_NUM, "j")}),
    (br.kappa_gains, [RP, POLES5], {}, {0: (BAD_OBJ, "params"), 1: (BAD_SEQ, "poles")}),
    (br.voltage_gains, [RP, POLES5], {}, {0: (BAD_OBJ, "params"), 1: (BAD_SEQ, "poles")}),
    (br.energy, [RP, 0.1, 0.2, 0.0, 0.0, 0.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "alpha"), 2: (BAD_VEC, "beta"),
      3: (BAD_VEC, "alpha_dot"), 4: (BAD_VEC, "beta_dot"), 5: (BAD_VEC, "phi_dot")}),
    (br.phi_ddot_consistency, [RP, 0.1, 0.2, 0.3], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha"), 2: (BAD_NUM, "beta"),
      3: (BAD_NUM, "beta_ddot")}),
    (br.maneuver_increment, [RP, 0.1, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha0"), 2: (BAD_NUM, "omega"),
      "beta_dot0": (BAD_NUM, "beta_dot0")}),
    # ------------------------------------------------------------- manipulator
    (mp.gains_to_gammas, [AXIS, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "kappa1"), 2: (BAD_NUM, "kappa2"),
      3: (BAD_NUM, "kappa3")}),
    (mp.gammas_to_gains, [AXIS, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM, "gamma2"),
      3: (BAD_NUM, "gamma3")}),
    # unit conversions: ±inf / NaN are valid (a crossing gain K± = inf or NaN means "none")
    (mp.K_from_nu, [AXIS, 1.0], {}, {0: (BAD_OBJ, "params"), 1: (BAD_UNIT, "nu")}),
    (mp.nu_from_K, [AXIS, 1.0], {}, {0: (BAD_OBJ, "params"), 1: (BAD_UNIT, "K")}),
    (mp.check_gammas, [1.0, 2.0, 3.0], {},
     {0: (BAD_NUM, "gamma1"), 1: (BAD_NUM, "gamma2"), 2: (BAD_NUM, "gamma3")}),
    (mp.ab_coefficients, [PL, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma1"), 2: (BAD_VEC, "gamma2"),
      3: (BAD_VEC, "gamma3")}),
    (mp.phi_psi, [PL, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM, "gamma2"),
      3: (BAD_NUM, "gamma3")}),
    (mp.characteristic_coefficients, [PL, 1.0, 2.0, 3.0, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM, "gamma2"),
      3: (BAD_NUM, "gamma3"), 4: (BAD_NUM, "K")}),
    (mp.characteristic_coefficients_batch, [PL, 1.0, 2.0, 3.0, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma1"), 2: (BAD_VEC, "gamma2"),
      3: (BAD_VEC, "gamma3"), 4: (BAD_VEC, "K")}),
    (mp.crossings, [PL, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma1"), 2: (BAD_VEC, "gamma2"),
      3: (BAD_VEC, "gamma3")}),
    (mp.classify, [PL, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma1"), 2: (BAD_VEC, "gamma2"),
      3: (BAD_VEC, "gamma3")}),
    (mp.stable_K_intervals, [PL, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM, "gamma2"),
      3: (BAD_NUM, "gamma3")}),
    (mp.classify_by_rootlocus, [PL, 1.0, 2.0, 3.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM, "gamma2"),
      3: (BAD_NUM, "gamma3")}),
    (mp.rhp_count_changes, [PL, 1.0, 2.0, 3.0, [0.5, 1.0]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM, "gamma2"),
      3: (BAD_NUM, "gamma3"), 4: (BAD_SEQ, "K")}),
    (mp.slopes, [PL, 1.0], {}, {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma3")}),
    (mp.thresholds, [PL], {}, {0: (BAD_OBJ, "params")}),
    (mp.ray_kinds, [PL, 1.0], {}, {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "gamma3")}),
    (mp.state_matrix, [AXIS, 1.0, 2.0, 3.0, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "kappa1"), 2: (BAD_NUM, "kappa2"),
      3: (BAD_NUM, "kappa3"), 4: (BAD_NUM, "nu")}),
    # ------------------------------------------------------------- three-mass
    (tm.check_t, [0.1], {}, {0: (BAD_NUM + [-1.0], "t")}),
    (tm.optimal_normalised, [0.1], {}, {0: (BAD_NUM + [-1.0, 0.5], "t")}),
    (tm.controller_scales, [TMP], {}, {0: (BAD_OBJ, "plant")}),
    (tm.shape_parameter_t, [[1, 1, 1], [1, 1, 1]], {},
     {0: (BAD_SEQ, "masses"), 1: (BAD_SEQ, "stiffnesses")}),
    (tm.ThreeMassPlant, [[1, 1, 1], [1, 1, 1]], {},
     {0: (BAD_SEQ, "masses"), 1: (BAD_SEQ, "stiffnesses")}),
    # ------------------------------------------------------------- Bendrikov & Teodorchik 1971
    (bk.system, ["ex31a"], {}, {0: (["nope", None, 1.0, object()], "key")}),
    (bk.coefficient_symbols, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
    (bk.corrected_ci, [3, 1, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m"), 2: (BAD_INT, "i")}),
    (bk.printed_degree_f, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
    (bk.printed_h, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
    (bk.jomega_parts, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
    (bk.eliminant_degree, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
    (bk.derived_T_coeffs, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
    (bk.root_locus, ["ex31a"], {}, {0: (["nope", None, 1.0, object()], "key")}),
    (bk.asymptote_pairs_h, [3, 1], {}, {0: (BAD_INT, "n"), 1: (BAD_INT, "m")}),
]


@pytest.mark.parametrize(("func", "args", "kwargs", "where", "value", "name"),
                         list(fuzz_params(CASES, lambda f: f"{f.__module__.rsplit('.', 1)[-1]}.{f.__name__}")))
def test_bad_input_raises_value_or_type_error_naming_the_argument(func, args, kwargs, where,
                                                                   value, name):
    check_bad_call(func, args, kwargs, where, value, name)


@pytest.mark.parametrize(("func", "args", "kwargs"), [(f, a, k) for f, a, k, _ in CASES],
                         ids=lambda x: getattr(x, "__name__", ""))
def test_valid_calls_of_the_fuzz_table_work(func, args, kwargs):
    func(*args, **kwargs)


# Public callables deliberately not in the table, with the reason.
EXCLUDED = {
    # records / result containers (constructed by the library, no validation contract)
    "Coefficients", "Derivation", "FGammaExtrema", "K4ZeroDesign", "RegionCoefficients",
    "RelayTrajectory", "RobotParams", "SimResult", "Strip", "RayKind", "AtlasSegment", "AtlasRow",
    "Crossings", "Classification", "ABCoefficients", "CharacteristicDerivation",
    "ManipulatorParams", "Plant", "ClassificationCheck", "Slopes", "Thresholds",
    "MaxStabilityResult", "OptimumCurve", "WorkedExample", "OvalFunctions", "RefinedOptimum",
    "Candidate", "NormalisedOptimum", "CandidateCurves", "SymbolicPlant",
    "QuadruplePairDerivation", "ExampleSystem",
    # pure symbolic derivations without arguments (cached)
    "derivation", "derive_characteristic_equation", "oval_functions", "symbolic_plant",
    "t_range_identity", "quadruple_pair_derivation", "reproduce_printed",
    # symbolic helper taking a sympy expression, not numeric input
    "reduce_trig",
    # too slow for a cheap valid call (simulation, optimisation, scans, high-precision symbolics)
    "simulate", "beta_prescribed_alpha", "max_recoverable_tilt", "min_control_amplitude",
    "recoverable_tilt_scan", "recovers", "relay_trajectory", "flywheel_offset_speed", "chi",
    "gains_k4_zero", "atlas_table", "check_classification_exact", "check_classification_eig",
    "time_response", "max_stability_degree", "direct_minimisation", "optimum_curve",
    "cluster_spread", "abscissa_curve", "worked_example", "candidates",
    "refine_optimum", "threshold_t0", "candidate_curves", "recover_controller",
    "links_residual",
}


def test_every_public_callable_is_fuzzed():
    covered = {f.__name__ for f, *_ in CASES}
    for mod in (br, mp, tm, bk):
        for n in mod.__all__:
            obj = getattr(mod, n)
            if callable(obj) and not isinstance(obj, type(bk.X)) and n not in EXCLUDED:
                assert n in covered, f"{mod.__name__}.{n} is not fuzzed"
