"""Fuzz test: every public callable of the generic modules rejects bad input cleanly.

For each callable a valid call is given; each argument in turn is replaced by a bad value
(NaN, inf, empty, None, str, object(), wrong shape, non-physical numbers).  The only allowed
outcome is ``ValueError``/``TypeError`` whose message names the argument (issue 10, item 4) —
never another exception, a hang, or a silent result.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rootstab_lib import abscissa, placement, poly, regions, rootlocus

BAD_SEQ = [[math.nan, 1.0], [1.0, math.inf], [], None, "abc", object(), [[1.0, 2.0], [3.0, 4.0]],
           [1.0, "x"], [1.0, None]]
BAD_ROWS = [[[math.nan, 1.0]], [], None, "abc", object(), [1.0, 2.0], [[[1.0]]], [[1.0]]]
BAD_NUM = [math.nan, math.inf, None, "abc", object(), [1.0], 1j]
BAD_POS = [0.0, -1.0, math.nan, math.inf, None, "abc", object()]
BAD_MAT = [None, "abc", object(), [[math.nan, 0.0], [0.0, 1.0]], [1.0, 2.0, 3.0], [[1.0, 2.0]]]

FAM = abscissa.AffinePolynomialFamily([1.0, 0.0, 0.0], [[0.0], [1.0], [0.0]])
A2 = [[0.0, 1.0], [-2.0, -3.0]]
B2 = [0.0, 1.0]

# (callable, valid positional args, valid kwargs, {arg: (bad values, name in message)})
CASES = [
    (poly.as_coeffs, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs")}),
    (poly.pad, [[1, 2], [1]], {}, {0: (BAD_SEQ, "coeffs"), "length": ([math.nan, "abc", object(), [1.0], 1j, -1, 1], "length")}),
    (poly.polyadd, [[1, 2], [1]], {}, {0: (BAD_SEQ, "a"), 1: (BAD_SEQ, "b")}),
    (poly.polysub, [[1, 2], [1]], {}, {0: (BAD_SEQ, "a"), 1: (BAD_SEQ, "b")}),
    (poly.polymul, [[1, 2], [1]], {}, {0: (BAD_SEQ, "a"), 1: (BAD_SEQ, "b")}),
    (poly.polyval, [[1, 2], 1.0], {}, {0: (BAD_SEQ, "coeffs"), 1: (BAD_NUM[:-2] + [[math.nan]], "x")}),
    (poly.to_sympy_poly, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs"), "var": (["p", object()], "var")}),
    (poly.root_scale, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs")}),
    (poly.taylor_shift, [[1, 2], 1.0], {}, {0: (BAD_SEQ, "coeffs"), 1: (BAD_NUM, "h")}),
    (poly.routh_table, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs")}),
    (poly.hurwitz_matrix, [[1, 2]], {}, {0: (BAD_SEQ + [[1.0]], "coeffs")}),
    (poly.hurwitz_determinants, [[1, 2]], {}, {0: (BAD_SEQ + [[1.0]], "coeffs")}),
    (poly.root_counts, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs"), "tol": ([math.nan, math.inf, "abc", object(), [1.0], 1j, -1.0], "tol")}),
    (poly.count_rhp_roots, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs"), "tol": ([-1.0, math.nan], "tol")}),
    (poly.count_imaginary_axis_roots, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs")}),
    (poly.is_hurwitz, [[1, 2]], {}, {0: (BAD_SEQ, "coeffs"), "tol": ([-1.0, "x"], "tol")}),
    (poly.root_counts_batch, [[[1.0, 2.0]]], {}, {0: (BAD_ROWS, "C")}),
    (poly.count_rhp_roots_batch, [[[1.0, 2.0]]], {}, {0: (BAD_ROWS, "C")}),
    (poly.is_hurwitz_batch, [[[1.0, 2.0]]], {}, {0: (BAD_ROWS, "C")}),
    (poly.batch_companion_roots, [[[1.0, 2.0]]], {}, {0: (BAD_ROWS + [[[0.0, 1.0]]], "C")}),
    (poly.spectral_abscissa_batch, [[[1.0, 2.0]]], {}, {0: (BAD_ROWS, "C")}),
    (poly.mp_roots, [[1, 2]], {}, {0: (BAD_SEQ + [[1.0], [0.0, 1.0]], "coeffs"),
                                   "dps": ([5, None, "x", 1.5], "dps")}),
    (poly.spectral_abscissa, [[1, 2]], {}, {0: (BAD_SEQ + [[1.0]], "coeffs"),
                                            "mp_dps": ([5, "x", 1.5], "mp_dps")}),
    (poly.poly_from_roots, [[-1.0]], {}, {0: ([[math.nan], None, "abc", object(), [[1.0]]], "roots"),
                                          "tol": ([-1.0, math.nan, "x"], "tol")}),
    (regions.DDecomposition, [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]], {},
     {0: (BAD_SEQ, "p0"), 1: (BAD_SEQ, "px"), 2: (BAD_SEQ, "py")}),
    (regions.stable_parameter_set, [[1, 3, 2, 0], [1, 5]], {},
     {0: (BAD_SEQ, "phi"), 1: (BAD_SEQ, "psi"), "lower": ([math.nan, "x", None], "lower")}),
    (regions.hurwitz_scan, [[1, 3, 2, 0], [1, 5], [1.0]], {},
     {0: (BAD_SEQ[:6], "phi"), 1: (BAD_SEQ[:6], "psi"), 2: (BAD_SEQ[:6], "K")}),
    (regions.k_plane_curve, [[1, 3, 2, 0], [1, 5]], {},
     {0: (BAD_SEQ, "phi"), 1: (BAD_SEQ + [[1, 2, 3, 4, 5]], "psi"),
      "omega": ([[math.nan], "abc", object(), [-1.0], [[1.0]]], "omega")}),
    (abscissa.abscissa, [[1, 2]], {}, {0: (BAD_SEQ + [[1.0]], "coeffs"), "dps": ([5, "x"], "dps")}),
    (abscissa.AffinePolynomialFamily, [[1.0, 0.0, 0.0], [[0.0], [1.0], [0.0]]], {},
     {0: (BAD_SEQ, "offset"), 1: (BAD_MAT, "basis")}),
    (abscissa.abscissa_and_gradient, [FAM, [1.0]], {},
     {0: ([None, "abc", object()], "family"), 1: (BAD_SEQ, "theta")}),
    (abscissa.minimize_abscissa, [FAM], {"n_starts": 1, "maxiter": 5},
     {0: ([None, "abc", object()], "family"), "spread": (BAD_POS, "spread"),
      "n_starts": ([0, -1, "x", None, 10**9], "n_starts"),
      "maxiter": ([-1, 1.5, None, 10**9], "maxiter"), "seed": ([-1, 1.5, None], "seed"),
      "refine": ([-1, 1.5, 10**9], "refine"), "refine_spread": (BAD_POS, "refine_spread"),
      "scale": (BAD_POS, "scale"), "center": ([v for v in BAD_SEQ if v is not None], "center")}),
    (abscissa.minimize_abscissa_by_roots, [3, [[1.0, 0.0, 0.0]], [3.0]],
     {"n_starts": 1, "draws": 4, "maxiter": 5},
     {0: ([1, 1.5, None, "x", math.nan, 10**9], "degree"),
      1: (BAD_MAT + [[[1.0, 0.0]], [[1.0, 0.0, 0.0]] * 3], "A"),
      2: ([[math.nan], None, "abc", [1.0, 2.0], [[3.0]]], "rhs"),
      "n_starts": ([0, -1, 1.5, None, 10**9], "n_starts"), "seed": ([-1, 1.5, None], "seed"),
      "scale": (BAD_POS, "scale"), "maxiter": ([0, 1.5, None, 10**9], "maxiter"),
      "draws": ([0, 1.5, None, 10**9], "draws"),
      "structures": ([[2], [-1], ["x"], [1.5], [], "abc", 3, [None]], "structures")}),
    (placement.controllability_matrix, [A2, B2], {}, {0: (BAD_MAT, "A"), 1: (BAD_MAT, "B")}),
    (placement.is_controllable, [A2, B2], {}, {0: (BAD_MAT, "A"), 1: (BAD_MAT, "B"),
                                               "rtol": ([0.0, -1.0, math.nan, "x"], "rtol")}),
    (placement.place, [A2, B2, [-1.0, -2.0]], {}, {0: (BAD_MAT, "A"), 1: (BAD_MAT, "B"),
                                                   2: (BAD_SEQ, "poles")}),
    (placement.closed_loop_eigenvalues, [A2, B2, [1.0, 1.0]], {},
     {0: (BAD_MAT, "A"), 1: (BAD_MAT, "B"), 2: (BAD_SEQ[:6], "K")}),
    (rootlocus.RootLocus, [[1, 3, 2, 0], [1, 5]], {}, {0: (BAD_SEQ, "phi"), 1: (BAD_SEQ, "psi")}),
    (rootlocus.RootLocus.from_tf, [[1, 5], [1, 3, 2, 0]], {},
     {0: (BAD_SEQ + [[1, 2, 3, 4, 5]], "num"), 1: (BAD_SEQ + [[1]], "den")}),
    (rootlocus.critical_frequency_coefficients, [3, 1], {},
     {0: ([-1, 1.5, None, "x"], "n"), 1: ([-1, 1.5, None, "x"], "m")}),
    (rootlocus.critical_frequency_degree, [3, 1], {},
     {0: ([-1, 1.5, None, "x"], "n"), 1: ([-1, 1.5, None, "x"], "m")}),
    (rootlocus.critical_parameter_ratios, [3, 1], {},
     {0: ([-1, 1.5, None, "x"], "n"), 1: ([-1, 1.5, None, "x"], "m")}),
]


def fuzz_params(cases, label=lambda f: f.__name__):
    """One pytest param per (callable, argument, bad value) of a fuzz table (shared with
    tests/test_fuzz_models.py)."""
    for func, args, kwargs, bad in cases:
        for where, (values, name) in bad.items():
            for i, v in enumerate(values):
                yield pytest.param(func, args, kwargs, where, v, name,
                                   id=f"{label(func)}-{where}-{i}")


def check_bad_call(func, args, kwargs, where, value, name) -> None:
    """Call ``func`` with argument ``where`` replaced by ``value``: it must raise
    ValueError/TypeError whose message names ``name``."""
    args, kwargs = list(args), dict(kwargs)
    if isinstance(where, int):
        args[where] = value
    else:
        kwargs[where] = value
    with pytest.raises((ValueError, TypeError)) as exc:
        func(*args, **kwargs)
    assert name in str(exc.value), str(exc.value)


@pytest.mark.parametrize(("func", "args", "kwargs", "where", "value", "name"),
                         list(fuzz_params(CASES)))
def test_bad_input_raises_value_or_type_error_naming_the_argument(func, args, kwargs, where,
                                                                   value, name):
    check_bad_call(func, args, kwargs, where, value, name)


@pytest.mark.parametrize(("func", "args", "kwargs"), [(f, a, k) for f, a, k, _ in CASES],
                         ids=lambda x: getattr(x, "__name__", ""))
def test_valid_calls_of_the_fuzz_table_work(func, args, kwargs):
    func(*args, **kwargs)


def test_every_public_callable_is_fuzzed():
    records = {"Coeffs", "RootCounts", "RootCountsBatch", "RouthTable", "Line",
               "MinimizationResult", "RootSearchResult", "PlacementConditioningWarning", "CriticalPoint",
               "InfinityCrossing", "Asymptotes", "StabilityInterval", "closed_loop_check",
               "ClosedLoopCheck", "DRegions", "BoundaryCurve", "DFaces", "KPlaneCurve"}
    covered = {f.__name__ for f, *_ in CASES}
    for mod in (poly, regions, abscissa, placement, rootlocus):
        for n in mod.__all__:
            if callable(getattr(mod, n)) and n not in records:
                assert n in covered, f"{mod.__name__}.{n} is not fuzzed"
    assert np.isfinite(1.0)
