r"""§6 of Golubev 2003: the influence of measurement errors (a fixed camera, (6.1)–(6.5)).

* :func:`camera_ratio` — the exact image slope (6.3) of the measured segment;
* :func:`flywheel_offset_speed` — the steady flywheel speed caused by a voltage offset,
  the corrected (6.5).

Examples
--------
>>> round(float(camera_ratio(0.0, 0.0)), 12)
0.0
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rootstab_lib.models.balancing_robot.params import RobotParams, _gains
from rootstab_lib.validation import instance, real_array, real_scalar

__all__ = ["camera_ratio", "flywheel_offset_speed"]


def camera_ratio(alpha: Any, delta2: float) -> Any:
    r"""Exact ratio (6.3) :math:`(y_2''-y_1'')/(z_2''-z_1'') = (-\sin\alpha + \delta_2\cos\alpha)
    /(\cos\alpha + \delta_2\sin\alpha) = -\tan(\alpha - \arctan\delta_2)`.

    The slope in the image of the measured segment :math:`O'B` when the picture plane of the
    camera is turned by the small angles :math:`\delta_1, \delta_2, \delta_3` (the matrix
    :math:`\Omega` before (6.2)): exact from (6.2), it depends only on :math:`\delta_2`, and
    :math:`\tan\alpha` is measured with the bias :math:`\arctan\delta_2` that the first-order
    form printed in (6.3) approximates.

    Parameters
    ----------
    alpha : float or array_like
        The tilt (rad).
    delta2 : float
        The camera's rotation error :math:`\delta_2` (rad).

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    TypeError
        A value is not numeric.
    ValueError
        A value is not finite.

    Examples
    --------
    >>> import math
    >>> round(float(camera_ratio(0.3, 0.01)), 6), round(-math.tan(0.3 - math.atan(0.01)), 6)
    (-0.298413, -0.298413)
    """
    al = real_array(alpha, "alpha", nonempty=False)
    delta2 = real_scalar(delta2, "delta2")
    return (-np.sin(al) + delta2 * np.cos(al)) / (np.cos(al) + delta2 * np.sin(al))


def flywheel_offset_speed(params: RobotParams, gains: Any, delta_u: float) -> float:
    r"""Steady flywheel speed caused by a constant measurement offset :math:`\delta u` (V).

    With :math:`u = V(x) + \delta u`, the equilibrium :math:`\alpha=\beta=0` has
    :math:`c_1(k_5\dot\varphi + \delta u) - c_2\dot\varphi = 0`, i.e.
    :math:`\dot\varphi = c_1\delta u/(c_2 - c_1k_5)` — not :math:`c_1\delta u/c_2` as (6.5)
    prints (it forgets that :math:`V` contains :math:`k_5\dot\varphi`).

    Parameters
    ----------
    params : RobotParams
    gains : array_like of 5 floats
        k1…k5 of (4.3).
    delta_u : float
        The constant voltage offset (V).

    Returns
    -------
    float
        :math:`\dot\varphi` at the equilibrium (rad/s).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; a value is not numeric.
    ValueError
        ``gains`` not 5 finite values; ``delta_u`` not finite; :math:`c_2 = c_1k_5` (no
        equilibrium).

    Examples
    --------
    >>> from rootstab_lib.models.balancing_robot import voltage_gains
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(flywheel_offset_speed(p, k, 0.01), 2), round(p.c1 * 0.01 / p.c2, 4)   # vs (6.5)
    (15.22, -0.0105)
    """
    p = instance(params, RobotParams, "params")
    k = _gains(gains)
    delta_u = real_scalar(delta_u, "delta_u")
    c1k5 = p.c1 * float(k[4])
    den = p.c2 - c1k5
    if abs(den) <= 4 * np.finfo(float).eps * max(p.c2, abs(c1k5)):   # zero up to round-off
        raise ValueError("gains: k5 = c2/c1 leaves no equilibrium of the flywheel speed")
    return p.c1 * delta_u / den
