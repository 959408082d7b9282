"""Tests of rootstab_lib.models.balancing_robot.params (Golubev 2003): RobotParams: the §7 defaults, the abbreviations, validation.

Moved from tests/test_models_balancing_robot.py (assertions unchanged), plus the typed results
and the input validation of the package's split.  Paper-named checks of the printed values:
tests/test_golubev2003_examples.py; the widget frames: tests/test_chapters_ch3_balancing_robot.py.
"""

from __future__ import annotations

import pytest

from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()


def test_params_defaults_are_section7():
    assert (P.l, P.m0, P.c1, P.J_m, P.R, P.M, P.c2, P.J, P.a, P.m, P.J_u, P.J_0, P.gamma,
            P.u0) == (1.0, 3.0, -0.8, 0.03, 0.05, 2.0, 0.76, 0.297, 0.55, 3.0, 1e-4, 3.75e-3,
                      -10.0, 12.0)
    assert P.g == 9.8


@pytest.mark.parametrize("kw, exc, name", [
    ({"R": 0.0}, ValueError, "R"), ({"M": -1.0}, ValueError, "M"),
    ({"J_u": float("nan")}, ValueError, "J_u"), ({"g": float("inf")}, ValueError, "g"),
    ({"c2": -0.1}, ValueError, "c2"), ({"c1": 0.0}, ValueError, "c1"),
    ({"u0": 0.0}, ValueError, "u0"), ({"gamma": -300.0}, ValueError, "gamma"),
    ({"l": "1"}, TypeError, "l"), ({"m": True}, TypeError, "m"),
])
def test_params_bad_input(kw, exc, name):
    with pytest.raises(exc, match=name):
        br.RobotParams(**kw)


def test_params_functions_reject_non_params():
    with pytest.raises(TypeError, match="params"):
        br.coefficients({"R": 0.05})


# --- added with the split: validation of replace ----------------------------------------------

@pytest.mark.parametrize("kw, exc, name", [
    ({"R": 0.0}, ValueError, "R"), ({"c1": "x"}, TypeError, "c1"),
    ({"u0": float("inf")}, ValueError, "u0"),
])
def test_params_replace_validates(kw, exc, name):
    with pytest.raises(exc, match=name):
        br.RobotParams().replace(**kw)


def test_params_is_frozen():
    import dataclasses
    with pytest.raises(dataclasses.FrozenInstanceError):
        P.R = 1.0  # type: ignore[misc]
