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
import sympy as sp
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

X_SYM = sp.Symbol("x")
RP = br.RobotParams()
K5 = br.voltage_gains(RP, [-1.0, -1.01, -1.02, -1.03, -1.04])
# parameter-record fields: non-physical, non-finite, wrong type, out of the supported range
BAD_FIELD_POS = [0.0, -1.0, math.nan, math.inf, None, "x", True, 1j, 1e300, 1e-300]
BAD_FIELD_NONNEG = [-1.0, math.nan, math.inf, None, "x", True, 1e300, 1e-300]
BAD_FIELD_REAL = [math.nan, math.inf, None, "x", True, 1e300, 1e-300]
BAD_TOL = [0.0, -1.0, math.nan, math.inf, 1.0, None, "x"]
BAD_CALLBACK = [1, "x", object(), 1.5]            # None: no progress (valid)
BAD_COUNT = [1, 1.5, None, "x", 10**9]
BAD_GAINS = [[1.0] * 4, [math.nan] * 5, "abc", object()]   # gains=None: no control (valid)
ROBOT_POSITIVE = ("l", "m0", "J_m", "R", "M", "J", "a", "m", "J_u", "J_0", "u0", "g")
MANIP_POSITIVE = ("M", "m", "J", "rho", "c1", "tau", "k")
AXIS = mp.ManipulatorParams(M=2.0, m=0.5, J=1e-5, rho=5e-4, theta=10.0, c1=0.025, c2=1.25e-3,
                            tau=2e-3, k=10.0)
PL = mp.Plant(2, 1, 1, 1, 1)
TMP = tm.ThreeMassPlant([1, 1, 1], [1, 1, 1])
TMR = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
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
    (br.energy_balance, [RP, br.simulate(RP, None, {"alpha": 0.01}, 0.1)], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_OBJ + [[0.0] * 6], "run")}),
    (br.phi_ddot_consistency, [RP, 0.1, 0.2, 0.3], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha"), 2: (BAD_NUM, "beta"),
      3: (BAD_NUM, "beta_ddot")}),
    (br.RobotParams, [], {},
     {**{f: (BAD_FIELD_POS, f) for f in ROBOT_POSITIVE}, "c2": (BAD_FIELD_NONNEG, "c2"),
      "c1": ([0.0] + BAD_FIELD_REAL, "c1"), "gamma": (BAD_FIELD_REAL + [-300.0], "gamma")}),
    (br.reduce_trig, [sp.sin(X_SYM) ** 2 + sp.cos(X_SYM) ** 2, X_SYM], {},
     {0: ([None, "abc", object(), True], "expr"), 1: ([None, 1.0, "x", object()], "x")}),
    (br.maneuver_increment, [RP, 0.1, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha0"), 2: (BAD_NUM, "omega"),
      "beta_dot0": (BAD_NUM, "beta_dot0")}),
    # ------------------------------------------------------------- manipulator
    (mp.ManipulatorParams, [], dict(AXIS.__dict__),
     {**{f: (BAD_FIELD_POS, f) for f in MANIP_POSITIVE},
      "theta": (BAD_FIELD_NONNEG, "theta"), "c2": (BAD_FIELD_NONNEG, "c2")}),
    (mp.Plant, [2, 1, 1, 1, 1], {}, {i: (BAD_FIELD_POS, f) for i, f in
                                      enumerate(("J1", "J2", "sigma", "beta", "tau"))}),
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
     {0: (BAD_SEQ + [[1, 1, -1], [1e-300, 1, 1], [1, True, 1], [1, 1]], "masses"),
      1: (BAD_SEQ + [[1, 0, 1], [1, 1, 1e300]], "stiffnesses")}),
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


F10 = [1.0, 2.2, 7.2, 11.0, 16.6, 13.4, 11.0, 5.0, 1.6, 0.2]   # a monic degree-9 polynomial
MP_F = [1, -4, 6, -4, 1]                                       # (s - 1)^4

# Callables whose valid calls are slow (simulation, optimisation, scans, high-precision
# symbolics): only bad input is fuzzed (it must be rejected up front, before the heavy work).
BAD_ONLY = [
    (br.simulate, [RP, K5, {"alpha": 0.002}, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS, "gains"),
      2: ([[1.0] * 5, {"zz": 1.0}, "abc", [math.nan] * 6, object()], "x0"),
      3: (BAD_POS + [1e300], "t_final"), "rtol": (BAD_POS, "rtol"), "atol": (BAD_POS, "atol"),
      "fall_angle": (BAD_POS, "fall_angle"), "max_step": ([0.0, -1.0, math.nan, "x", 1e-300],
                                                          "max_step"),
      "method": ([None, 1], "method"), "torque": (["abc", 1.0], "torque")}),
    (br.beta_prescribed_alpha, [RP, 0.1, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha0"), 2: (BAD_POS + [1e-300], "omega"),
      "beta0": (BAD_NUM, "beta0"), "beta_dot0": (BAD_NUM, "beta_dot0"),
      "t_final": ([0.0, -1.0, math.nan, math.inf, "abc", 1e300], "t_final"),
      "n": (BAD_COUNT, "n")}),
    (br.max_recoverable_tilt, [RP, K5], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS, "gains"), "hi": (BAD_POS, "hi"),
      "t_final": (BAD_POS + [1e300], "t_final"), "rel_tol": (BAD_TOL, "rel_tol")}),
    (br.max_recoverable_tilts, [RP, K5], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS, "gains"), "hi": (BAD_POS + [1e-7], "hi"),
      "t_final": (BAD_POS + [1e300], "t_final"), "rel_tol": (BAD_TOL, "rel_tol"),
      "points": ([0] + BAD_COUNT[1:], "points"), "progress": (BAD_CALLBACK, "progress")}),
    (br.k_section_rounds, [], {},
     {"hi": (BAD_POS + [1e-7], "hi"), "rel_tol": (BAD_TOL, "rel_tol"),
      "points": ([0] + BAD_COUNT[1:], "points")}),
    (br.parameter_error_abscissa, [RP, K5, "c2", [0.0, 0.01]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS, "gains"), 2: (["u0", "x", None, 1.0], "name"),
      3: (BAD_VEC + [[-1.0], -2.0], "errors")}),
    (br.recovers_batch, [RP, K5, [0.002, 0.004]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS + [[[1.0] * 5] * 3], "gains"),
      2: (BAD_VEC + [[]], "alpha0"), "t_final": (BAD_POS + [1e300], "t_final"),
      "tol": (BAD_POS, "tol")}),
    (br.min_control_amplitude, [RP, [0.01, 0.0, 0.0, 0.0, 0.0]], {},
     {0: (BAD_OBJ, "params"), 1: ([[1.0] * 4, [math.nan] * 5, "abc", None], "x0"),
      "horizon": (BAD_POS, "horizon"), "n_steps": ([4] + BAD_COUNT[1:], "n_steps")}),
    (br.recoverable_tilt_scan, [RP, [1.0], 0.01], {},
     {0: (BAD_OBJ, "params"),
      1: ([[1.0, math.nan], [0.0], [1.0, -1.0], "abc", None, 1.0, [[1.0]], []], "scales"),
      2: (BAD_NUM + [-1.0], "spacing"), "t_final": (BAD_POS, "t_final"),
      "rel_tol": (BAD_TOL, "rel_tol"), "progress": (BAD_CALLBACK, "progress")}),
    (br.recovers, [RP, K5, 0.002], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS, "gains"), 2: (BAD_NUM, "alpha0"),
      "t_final": (BAD_POS, "t_final"), "tol": (BAD_POS, "tol")}),
    (br.relay_trajectory, [11.5, -2.0, 3.0, 0.1, -0.3], {},
     {0: (BAD_POS, "mu2"), 1: ([0.0, 1.0, math.nan, None, "x"], "u_minus"),
      2: (BAD_POS, "u_plus"), 3: (BAD_NUM, "xi0"), 4: (BAD_NUM, "xi_dot0"),
      "t_final": (BAD_POS, "t_final"), "dt": (BAD_POS + [1e-300, 100.0], "dt"),
      "stop": (BAD_POS, "stop")}),
    (br.flywheel_offset_speed, [RP, K5, 0.1], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_GAINS, "gains"), 2: (BAD_NUM, "delta_u")}),
    (br.chi, [RP, [-15, -16, -17, -18, -19]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_SEQ + [[-1.0] * 4], "poles_bar")}),
    (br.gains_k4_zero, [RP, [-15, -16, -17, -18, -19]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_SEQ + [[-1.0] * 4], "poles_bar")}),
    (mp.atlas_table, [PL], {},
     {0: (BAD_OBJ, "params"), "gamma3_min": (BAD_POS + [1e-300], "gamma3_min"),
      "gamma3_max": (BAD_POS + [1e300, 1e-5], "gamma3_max"), "n": (BAD_COUNT, "n")}),
    (mp.check_classification_exact, [PL, 1.0, 2.0, 3.0, 1.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma1"), 2: (BAD_VEC, "gamma2"),
      3: (BAD_VEC, "gamma3"), 4: ([math.nan, None, "abc", [1.0, 2.0]], "K_samples"),
      "factors": ([None, "abc", [math.nan], [], [0.0]], "factors")}),
    (mp.check_classification_eig, [PL, 1.0, 2.0, 3.0, [0.5, 1.0]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_VEC, "gamma1"), 2: (BAD_VEC, "gamma2"),
      3: (BAD_VEC, "gamma3"), 4: (BAD_SEQ[:6], "K"), "near_rtol": (BAD_POS, "near_rtol")}),
    (mp.time_response, [AXIS, 1.0, 2.0, 3.0, 1.0, [0.0, 1.0]], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "kappa1"), 2: (BAD_NUM, "kappa2"),
      3: (BAD_NUM, "kappa3"), 4: ([-1.0, math.nan, None, "x"], "nu"),
      5: ([[math.nan], [], None, "x", [[1.0]]], "t"),
      "x0": ([[1.0] * 4, [math.nan] * 5, None, "x"], "x0")}),
    (tm.max_stability_degree, [[1, 1, 1], [1, 1, 1]], {},
     {0: (BAD_SEQ + [[1, 1, -1], [1e-300, 1, 1]], "masses"),
      1: (BAD_SEQ + [[1, 1, 0], [1, 1e300, 1]], "stiffnesses")}),
    (tm.direct_minimisation, [TMP], {},
     {0: (BAD_OBJ, "plant"), "n_starts": ([0, -1, 1.5, None], "n_starts"),
      "spread": (BAD_POS, "spread"), "refine": ([-1, 1.5, "x"], "refine")}),
    (tm.root_search, [0.24], {"n_starts": 1, "structures": (3,), "draws": 8, "maxiter": 5},
     {0: (BAD_NUM + [-1.0, 0.5], "t"), "n_starts": ([0, -1, 1.5, None], "n_starts"),
      "seed": ([-1, 1.5, None], "seed"), "draws": ([0, 1.5, None], "draws"),
      "maxiter": ([0, 1.5, None], "maxiter"),
      "structures": ([[4], [-1], ["x"], [], "abc", 3], "structures")}),
    (tm.links_constraints, [0.24], {}, {0: (BAD_NUM + [-1.0, 0.5], "t")}),
    (tm.rounded_controller, [TMR, 4], {},
     {0: (BAD_OBJ + [TMP], "result"), 1: ([0, 18, 1.5, "x", math.nan], "digits")}),
    (tm.closed_loop_poles, [TMP, [0.0, 0.0, 1.0, 1.0], [1.0, 3.0, 3.0, 1.0]], {},
     {0: (BAD_OBJ, "plant"), 1: ([[1.0], [math.nan] * 4, None, "x"], "controller_num"),
      2: ([[1.0], [2.0, 0, 0, 0], [math.nan] * 4, None, "x"], "controller_den")}),
    (tm.step_response, [TMP, [0.0, 0.0, 1.0, 1.0], [1.0, 3.0, 3.0, 1.0], [0.0, 1.0]], {},
     {0: (BAD_OBJ, "plant"), 1: ([[1.0], [math.nan] * 4, None, "x"], "controller_num"),
      2: ([[1.0], [2.0, 0, 0, 0], [math.nan] * 4, None, "x"], "controller_den"),
      3: ([[1.0, 2.0], [0.0, 0.0], [0.0, math.nan], None, "x", [[0.0, 1.0]]], "t")}),
    (tm.line_contact, [0.24], {}, {0: (BAD_NUM + [-1.0, 0.5, 0.333], "t"),
                                   "rel": (BAD_POS + [0.5], "rel")}),
    (tm.optimum_curve, [[0.1, 0.2]], {},
     {0: ([[math.nan], None, "x", [[0.1]], [0.5], [-0.1]], "t")}),
    (tm.cluster_spread, [MP_F, 1.0, [1e-8], [1.0, 0.0, 0.0, 0.0]], {"cluster": 4},
     {0: ([None, "abc", [1.0], [0, 1.0], [math.nan, 1.0]], "coeffs"),
      1: ([None, "x", math.nan], "root"), 2: ([None, "x", [math.nan], [[1e-8]]], "eps"),
      3: ([None, [1.0], [math.nan] * 4], "direction"), "cluster": ([0, 5, 1.5, None], "cluster"),
      "dps": ([5, 1.5, None, 10**9], "dps")}),
    (tm.abscissa_curve, [], {}, {"n": (BAD_COUNT, "n")}),
    (tm.cluster_radius, [[1.0, 2.0], 1.0], {"cluster": 1},
     {0: ([[], None, "x", [math.nan], [[1.0]]], "roots"), 1: ([None, "x", math.nan], "root"),
      "cluster": ([0, 3, 1.5, None], "cluster")}),
    (tm.worked_example, [], {},
     {"masses": (BAD_SEQ + [[1, 1, -1]], "masses"),
      "stiffnesses": (BAD_SEQ + [[1, 1, -1]], "stiffnesses")}),
    (tm.candidates, [0.1], {}, {0: (BAD_NUM + [-1.0, 0.5], "t")}),
    (tm.refine_optimum, [0.1], {},
     {0: (BAD_NUM + [-1.0, 0.5], "t"), "dps": ([5, 1.5, None, 10**9], "dps")}),
    (tm.threshold_t0, [], {}, {"dps": ([5, 1.5, None, "x", 10**9], "dps")}),
    (tm.candidate_curves, [[0.1, 0.2]], {},
     {0: ([[math.nan], None, "x", [[0.1]], [0.5], [-0.1]], "t")}),
    (tm.recover_controller, [TMP, F10], {},
     {0: (BAD_OBJ, "plant"), 1: ([[1.0, 2.0], [math.nan] * 10, None, "x", [2.0] + [0.0] * 9],
                                 "f")}),
    (tm.links_residual, [TMP, F10], {},
     {0: (BAD_OBJ, "plant"), 1: ([[1.0, 2.0], [math.nan] * 10, None, "x"], "f")}),
]


def _label(f):
    return f"{f.__module__.rsplit('.', 1)[-1]}.{f.__name__}"


@pytest.mark.parametrize(("func", "args", "kwargs", "where", "value", "name"),
                         list(fuzz_params(BAD_ONLY, _label)))
def test_slow_callables_reject_bad_input_up_front(func, args, kwargs, where, value, name):
    check_bad_call(func, args, kwargs, where, value, name)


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
    "RelayTrajectory", "SimResult", "EnergyBalance", "Strip", "RayKind", "AtlasSegment", "AtlasRow",
    "Crossings", "Classification", "ABCoefficients", "CharacteristicDerivation",
    "ClassificationCheck", "Slopes", "Thresholds", "NamedQuantity", "MechanicsDerivation",
    "MaxStabilityResult", "OptimumCurve", "WorkedExample", "OvalFunctions", "RefinedOptimum",
    "Candidate", "NormalisedOptimum", "CandidateCurves", "SymbolicPlant", "LineContact",
    "RoundedController", "StepResponse", "ThresholdClosedForm",
    "QuadruplePairDerivation", "ExampleSystem",
    # pure symbolic derivations without arguments (cached)
    "derivation", "derive_characteristic_equation", "named_quantities",
    "derive_equations_of_motion", "oval_functions", "symbolic_plant",
    "t_range_identity", "quadruple_pair_derivation", "threshold_t0_closed_form",
    "reproduce_printed",
}


def test_every_public_callable_is_fuzzed():
    covered = {f.__name__ for f, *_ in CASES + BAD_ONLY}
    for mod in (br, mp, tm, bk):
        for n in mod.__all__:
            obj = getattr(mod, n)
            if callable(obj) and not isinstance(obj, type(bk.X)) and n not in EXCLUDED:
                assert n in covered, f"{mod.__name__}.{n} is not fuzzed"


# --- extreme but valid values: they work, or a ValueError says "out of the supported range"
def _robot_calls(p):
    return [br.coefficients(p), br.linear_model(p), br.mu_roots(p), br.region_coefficients(p),
            br.stabilisable_strip(p), br.kappa_gains(p, POLES5), br.voltage_gains(p, POLES5)]


def _manipulator_calls(p):
    return [mp.classify(p, 1.0, 2.0, 3.0), mp.stable_K_intervals(p, 1.0, 2.0, 3.0),
            mp.classify_by_rootlocus(p, 1.0, 2.0, 3.0), mp.gains_to_gammas(p, 1.0, 2.0, 3.0)]


def _three_mass_calls(m, k):
    return [tm.controller_scales(tm.ThreeMassPlant(m, k)), tm.shape_parameter_t(m, k)]


EXTREME = [1e-300, 1e-20, 1e20, 1e300]
EXTREME_CASES = (
    [pytest.param(lambda f=f, v=v: _robot_calls(RP.replace(**{f: v})), f, id=f"robot-{f}-{v:g}")
     for f in ROBOT_POSITIVE + ("c1", "c2", "gamma") for v in EXTREME]
    + [pytest.param(lambda f=f, v=v: _manipulator_calls(mp.ManipulatorParams(
        **dict(AXIS.__dict__, **{f: v}))), f, id=f"manipulator-{f}-{v:g}")
       for f in MANIP_POSITIVE + ("theta", "c2") for v in EXTREME]
    + [pytest.param(lambda i=i, v=v, w=w: _three_mass_calls(
        *([[v if j == i else 1.0 for j in range(3)], [1.0] * 3][::1 if w == "masses" else -1])),
        w, id=f"three_mass-{w}{i}-{v:g}")
       for w in ("masses", "stiffnesses") for i in range(3) for v in EXTREME]
)


@pytest.mark.filterwarnings("error::RuntimeWarning")   # no silent overflow to inf/NaN either
@pytest.mark.parametrize(("calls", "name"), EXTREME_CASES)
def test_extreme_parameter_values_work_or_are_out_of_the_supported_range(calls, name):
    try:
        calls()
    except ValueError as exc:  # a clear error naming the field or the record, never a crash
        named = str(exc).split(":")[0].split(", ")
        assert name in named or named == ["params"], str(exc)
