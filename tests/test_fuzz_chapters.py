"""Fuzz test: the chapters' widget frame functions (chapters 2-4) and the checks registry.

The same guarantee as ``tests/test_fuzz.py``: each argument in turn is replaced by a bad value
and the only allowed outcome is ``ValueError``/``TypeError`` whose message names the argument.
Only bad input is fuzzed here (the valid calls are the examples of
``tests/test_chapters_ch*.py`` and ``tests/test_checks.py``); bad input is rejected before any
heavy work, so each call is cheap.
"""

from __future__ import annotations

import inspect
import math

import pytest
from test_fuzz import BAD_NUM, BAD_POS, check_bad_call, fuzz_params

from rootstab_lib import checks, papers
from rootstab_lib.chapters import ch2_manipulator as c2
from rootstab_lib.chapters import ch3_balancing_robot as c3
from rootstab_lib.chapters import ch4_three_mass as c4
from rootstab_lib.checks import bendrikov1971 as ck_bendrikov
from rootstab_lib.checks import borovoy1990 as ck_borovoy
from rootstab_lib.checks import golubev2003 as ck_golubev
from rootstab_lib.checks import koryukin2014 as ck_koryukin
from rootstab_lib.models.balancing_robot import RobotParams
from rootstab_lib.models.manipulator import ManipulatorParams

BAD_OBJ = [None, "abc", object(), 1.0]
BAD_OPT_OBJ = ["abc", object(), 1.0]            # None is valid (the default record)
BAD_COUNT = [1, 1.5, None, "x", 10**9]
BAD_GAMMA3 = BAD_NUM + [0.0, -1.0]
BAD_RATIO = [0.0, 1.0, -0.5, math.nan, "x", None]
BAD_OPT_POS = [0.0, -1.0, math.nan, math.inf, "abc", object()]   # None valid
BAD_T = BAD_NUM + [-1.0, 0.5]
BAD_PAPER = ["nope", None, 1, object()]
BAD_KEY = [None, 1, "nope", "borovoy1990/nope", object()]
BAD_CALLBACK = [1, "x", object(), 1.5]            # None: no progress (valid)

RP = RobotParams()
MP1 = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
D2_FACES = c2.d_decomposition(MP1.plant(), 0.1, 1.0, (0.01, 3.0), (0.01, 7.0), n=8)
FORMULA = next(r for r in papers.borovoy1990.FORMULAS.values() if r.expr)

# (callable, valid positional args, valid kwargs, {arg: (bad values, name in message)})
CASES = [
    (c2.stability_map_frame, [0.2], {},
     {0: (BAD_GAMMA3, "gamma3"), "j2_over_j1": (BAD_RATIO, "j2_over_j1"),
      "sigma_tau_over_j1": ([0.0, -1.0, math.nan, "x", None], "sigma_tau_over_j1"),
      "ratio_max": (BAD_OPT_POS, "ratio_max")}),
    (c2.fig3_frame, [0.1], {},
     {0: (BAD_GAMMA3, "gamma3"), "j2_over_j1": (BAD_RATIO, "j2_over_j1"),
      "sigma_tau_over_j1": ([0.0, -1.0, math.nan, "x", None], "sigma_tau_over_j1"),
      "gamma1": (BAD_NUM + [0.0, -1.0], "gamma1"), "n": (BAD_COUNT, "n"),
      "normalised": ([None, 1, "x"], "normalised")}),
    (c2.root_locus_frame, [MP1, 1.0, 1.0, 0.5], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM + [0.0], "kappa1"), 2: (BAD_NUM, "kappa2"),
      3: (BAD_NUM + [0.0, -2.0], "kappa3"), "K_max": (BAD_OPT_POS, "K_max"),
      "n": (BAD_COUNT, "n")}),
    (c2.mechanism_schematic, [MP1], {},
     {0: (BAD_OBJ, "params"), "ax": (BAD_OPT_OBJ, "ax")}),
    (c2.d_decomposition, [MP1.plant(), 0.1, 1.0, (0.01, 3.0), (0.01, 7.0)], {"n": 8},
     {0: (BAD_OBJ, "plant"), 1: (BAD_GAMMA3, "gamma3"), 2: (BAD_POS, "K"),
      3: ([None, (1.0, 0.0), (math.nan, 1.0), ("x", 1.0)], "gamma1_range"),
      4: ([None, (2.0, 2.0), (0.0, math.inf)], "gamma2_range"), "n": (BAD_COUNT, "n")}),
    (c2.draw_d_decomposition, [D2_FACES], {},
     {0: (BAD_OBJ, "faces"), "ax": (BAD_OPT_OBJ, "ax"),
      "min_label_cells": ([0, -1, 1.5, None, "x"], "min_label_cells")}),
    (c2.k_plane_figure, [MP1.plant(), 1.0, 2.0, 0.1], {},
     {0: (BAD_OBJ, "plant"), 1: (BAD_NUM, "gamma1"), 2: (BAD_NUM + [0.0], "gamma2"),
      3: (BAD_GAMMA3, "gamma3"), "ax": (BAD_OPT_OBJ, "ax")}),
    (c3.robot_schematic, [], {},
     {"params": (BAD_OPT_OBJ, "params"), "alpha": (BAD_NUM, "alpha"),
      "beta": (BAD_NUM, "beta"), "phi": (BAD_NUM, "phi"), "ax": (BAD_OPT_OBJ, "ax")}),
    (c4.chain_schematic, [], {}, {"ax": (BAD_OPT_OBJ, "ax")}),
    (c3.f_gamma_frame, [], {}, {"j": (BAD_POS, "j"), "gamma": (BAD_NUM, "gamma")}),
    (c3.gains_frame, [], {},
     {"scale": (BAD_POS, "scale"), "spacing": (BAD_NUM + [-1.0], "spacing"),
      "k4_zero": ([None, 1, "x"], "k4_zero"), "tilt_deg": (BAD_POS, "tilt_deg"),
      "params": (BAD_OPT_OBJ, "params")}),
    (c3.robot_drawing, [RP, 0.0, 0.0, 0.0], {},
     {0: (BAD_OBJ, "params"), 1: (BAD_NUM, "alpha"), 2: (BAD_NUM, "beta"),
      3: (BAD_NUM, "phi"), "board_length": (BAD_POS, "board_length"),
      "wheel_radius": (BAD_OPT_POS, "wheel_radius")}),
    (c3.robustness_frame, [], {},
     {"name": (["u0", "x", None, 1.0], "name"), "error_pct": (BAD_NUM + [60.0], "error_pct"),
      "params": (BAD_OPT_OBJ, "params")}),
    (c3.strip_frame, [], {},
     {"c2": (BAD_NUM + [-1.0], "c2"), "params": (BAD_OPT_OBJ, "params")}),
    (c4.oval_curves, [0.24], {"n": 60},
     {0: (BAD_T, "t"), "X_max": (BAD_POS, "X_max"), "q_max": (BAD_POS, "q_max"),
      "n": ([9] + BAD_COUNT[1:], "n")}),
    (c4.t_widget_frame, [0.1], {}, {0: (BAD_T, "t")}),
    (c4.digits_widget_frame, [4], {}, {0: ([0, 17, 1.5, None, "x", math.nan], "digits")}),
    (c4.oval_figure, [0.24], {}, {0: (BAD_T, "t"), "ax": (BAD_OPT_OBJ, "ax")}),
    (c4.plant_widget_frame, [], {},
     {k: (BAD_POS + [1e300], k) for k in ("m1", "m2", "m3", "k1", "k2", "k3")}),
    (checks.records, [], {}, {"paper": (["nope", 1, object()], "paper")}),
    (checks.record, ["borovoy1990/1.8"], {}, {0: (BAD_KEY, "key")}),
    (checks.check, ["borovoy1990/1.8"], {}, {0: (BAD_KEY, "key")}),
    (checks.check_paper, ["borovoy1990"], {},
     {0: (BAD_PAPER, "paper"), "progress": (BAD_CALLBACK, "progress")}),
    (ck_borovoy.formula_outcomes, [], {}, {"progress": (BAD_CALLBACK, "progress")}),
    (ck_golubev.design_residuals, [], {}, {"progress": (BAD_CALLBACK, "progress")}),
    (ck_bendrikov.check_table1, [], {}, {"progress": (BAD_CALLBACK, "progress")}),
    (checks.results_table, [[]], {},
     {0: ([None, "abc", [1, 2], [object()], 1.0], "results"),
      "printed": ([None, "x", 1.5], "printed")}),
    (checks.parse, [FORMULA, {}], {},
     {0: ([None, "abc", 1.0, object()], "rec"), 1: ([None, "abc", 1.0, [1, 2]], "symbols")}),
    (checks.errata_records, ["borovoy1990"], {}, {0: (BAD_PAPER, "paper")}),
    (checks.errata_report, ["borovoy1990"], {}, {0: (BAD_PAPER, "paper")}),
]


def _label(f):
    return f"{f.__module__.rsplit('.', 1)[-1]}.{f.__name__}"


@pytest.mark.parametrize(("func", "args", "kwargs", "where", "value", "name"),
                         list(fuzz_params(CASES, _label)))
def test_bad_input_raises_value_or_type_error_naming_the_argument(func, args, kwargs, where,
                                                                   value, name):
    check_bad_call(func, args, kwargs, where, value, name)


RECORDS = {"RobotDrawing", "OvalCurves", "Outcome", "CheckResult", "PrintedDerivation",
           "GAINS_LAYOUT"}


def test_every_public_callable_with_arguments_is_fuzzed():
    covered = {f.__name__ for f, *_ in CASES}
    for mod in (c2, c3, c4, checks, ck_borovoy, ck_golubev, ck_koryukin):
        for n in mod.__all__:
            obj = getattr(mod, n)
            if not callable(obj) or n in RECORDS:
                continue
            if inspect.signature(obj).parameters:      # argument-free checks: nothing to fuzz
                assert n in covered, f"{mod.__name__}.{n} is not fuzzed"
