"""Tests of rootstab_lib.models.balancing_robot.camera (Golubev 2003, §6): validation.

The values of (6.3) and the corrected (6.5) are checked against the paper in
tests/test_golubev2003_examples.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rootstab_lib.models import balancing_robot as br

P = br.RobotParams()
SET2 = [-1.0, -1.01, -1.02, -1.03, -1.04]


def test_camera_ratio_is_minus_tan_of_the_biased_angle():
    al = np.linspace(-1.0, 1.0, 21)
    # the identity (sin-cos addition formulas) holds to round-off
    np.testing.assert_allclose(br.camera_ratio(al, 0.02), -np.tan(al - math.atan(0.02)),
                               rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("func, args, exc, name", [
    (br.camera_ratio, (np.nan, 0.01), ValueError, "alpha"),
    (br.camera_ratio, (0.1, "0.01"), TypeError, "delta2"),
    (br.flywheel_offset_speed, (P, [1.0, 2.0], 0.01), ValueError, "gains"),
    (br.flywheel_offset_speed, (P, None, 0.01), TypeError, "gains"),
    (br.flywheel_offset_speed, (P, [0, 0, 0, 0, P.c2 / P.c1], 0.01), ValueError, "gains"),
    (br.flywheel_offset_speed, (P, [0.0] * 5, np.inf), ValueError, "delta_u"),
])
def test_camera_bad_input(func, args, exc, name):
    with pytest.raises(exc, match=name):
        func(*args)


def test_flywheel_offset_speed_is_linear_in_the_offset():
    k = br.voltage_gains(P, SET2)
    v1, v2 = br.flywheel_offset_speed(P, k, 0.01), br.flywheel_offset_speed(P, k, 0.02)
    assert v2 == pytest.approx(2 * v1, rel=1e-15)
