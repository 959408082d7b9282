r"""§4 of Golubev 2003: the electric drive — the voltage law (4.1)–(4.5) and the k4 = 0 design.

* :func:`voltage_gains` — the gains (4.4) of the voltage law (4.3), through the identity
  (4.2) between :math:`\bar u` and the voltage;
* :func:`chi`, :func:`gains_k4_zero` — the design (4.7)–(4.8) without feedback on
  :math:`\dot\beta` (:math:`k_4 = 0`), possible under criterion (4.6);
* :func:`parameter_error_abscissa` — the closed-loop spectral abscissa when one plant
  parameter is off and the gains are kept (the robustness the paper does not examine).

The OCR of the paper prints :math:`\kappa` as ``k`` in (4.4) and :math:`\bar u` as ``y`` in
(4.2); this module uses the reconstructed forms (see :mod:`rootstab_lib.papers.golubev2003`).

Examples
--------
>>> k = voltage_gains(RobotParams(), [-1.0, -1.01, -1.02, -1.03, -1.04])
>>> np.round(k, 3)                             # §7 prints -64, 4.49, -14.4, 0.53, -0.95
array([-64.018,   4.496, -14.368,   0.531,  -0.951])
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from rootstab_lib.models.balancing_robot.linear import (
    _poles,
    char_poly_coeffs,
    coefficients,
    kappa_gains,
    linear_model,
)
from rootstab_lib.models.balancing_robot.params import RobotParams
from rootstab_lib.validation import instance, real_array

__all__ = ["K4ZeroDesign", "chi", "gains_k4_zero", "parameter_error_abscissa", "voltage_gains"]


def voltage_gains(params: RobotParams, poles: Any) -> np.ndarray:
    r"""Gains k1…k5 of the voltage law (4.3),
    :math:`V = k\cdot(\alpha,\beta,\dot\alpha,\dot\beta,\dot\varphi)`.

    From (4.4) (with :math:`\kappa_i`, printed ``k_i`` by the OCR):
    :math:`k_1 = (A\kappa_1 + B)/c_1,\ k_2 = (A\kappa_2 - C)/c_1,\ k_{3,4} = A\kappa_{3,4}/c_1,\
    k_5 = (A\kappa_5 + c_2)/c_1`.  Correct because (4.2), :math:`A\bar u + B\alpha - C\beta =
    c_1u - c_2\dot\varphi`, is an identity of the linear model: :math:`u = V` gives exactly
    :math:`\bar u = \kappa\cdot x`, so the closed loop has the chosen poles.

    Parameters
    ----------
    params : RobotParams
    poles : sequence of 5 numbers
        The closed-loop poles λ1…λ5 (real, or complex in conjugate pairs).

    Returns
    -------
    numpy.ndarray
        k1…k5 (V per rad, rad/s), shape (5,).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; ``poles`` not numbers.
    ValueError
        As :func:`char_poly_coeffs`.

    Examples
    --------
    >>> k = voltage_gains(RobotParams(), [-1.0, -1.01, -1.02, -1.03, -1.04])
    >>> round(float(k[3]), 2)
    0.53
    """
    p = instance(params, RobotParams, "params")
    co = coefficients(p)
    kap = kappa_gains(p, poles)
    A = co.A
    return np.array([(A * kap[0] + co.B) / p.c1, (A * kap[1] - co.C) / p.c1,
                     A * kap[2] / p.c1, A * kap[3] / p.c1, (A * kap[4] + p.c2) / p.c1])


def chi(params: RobotParams, poles_bar: Any) -> float:
    r"""The scale factor χ of (4.8): the poles :math:`\chi\bar\lambda_i` give :math:`k_4 = 0`.

    :math:`\kappa_4 = -d_{43}a_3 + d_{45}a_5` and :math:`a_k(\chi\bar\lambda) =
    \chi^k\bar a_k`, so :math:`\kappa_4 = 0 \iff \chi^2 = d_{43}\bar a_3/(d_{45}\bar a_5)`.
    Requires criterion (4.6) (:math:`d_{45} > 0`), else ``ValueError``.

    Parameters
    ----------
    params : RobotParams
    poles_bar : sequence of 5 numbers
        The shape :math:`\bar\lambda_1…\bar\lambda_5` of the poles (stable: :math:`\bar a_3,
        \bar a_5 > 0`).

    Returns
    -------
    float
        :math:`\chi > 0`.

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; ``poles_bar`` not numbers.
    ValueError
        Criterion (4.6) fails for ``params``; ``poles_bar`` invalid (as
        :func:`char_poly_coeffs`) or not stable enough for :math:`\chi^2 > 0`.

    Examples
    --------
    >>> round(chi(RobotParams(), [-15, -16, -17, -18, -19]), 4)
    0.8344
    """
    p = instance(params, RobotParams, "params")
    co = coefficients(p)
    if not co.d45 > 0:
        raise ValueError(f"params: criterion (4.6) fails (z'_c = {p.zc:.4g} <= bar z'_c = "
                         f"{p.zc_bar:.4g}, d45 <= 0): k4 = 0 is impossible")
    try:
        ab = char_poly_coeffs(poles_bar)
    except (TypeError, ValueError) as exc:
        raise type(exc)(str(exc).replace("poles:", "poles_bar:", 1)) from None
    if not (ab[2] > 0 and ab[4] > 0):
        raise ValueError("poles_bar: need stable poles (bar a3 > 0, bar a5 > 0)")
    return math.sqrt(co.d24 * ab[2] / (co.d45 * ab[4]))


class K4ZeroDesign(NamedTuple):
    r"""The :math:`k_4 = 0` design of §4 of Golubev 2003, (4.7)–(4.8); see
    :func:`gains_k4_zero`.  A tuple: ``chi, poles, gains = gains_k4_zero(...)`` works.

    Parameters
    ----------
    chi : float
        The scale factor χ of (4.8).
    poles : numpy.ndarray
        The placed poles :math:`\chi\bar\lambda_i`, shape (5,).
    gains : numpy.ndarray
        The voltage gains k1…k5 of (4.4) for these poles (:math:`k_4 = 0` up to round-off).

    Examples
    --------
    >>> d = gains_k4_zero(RobotParams(), [-15, -16, -17, -18, -19])
    >>> round(d.chi, 4), bool(abs(d.gains[3]) < 1e-9)
    (0.8344, True)
    """

    chi: float
    poles: np.ndarray
    gains: np.ndarray


def gains_k4_zero(params: RobotParams, poles_bar: Any) -> K4ZeroDesign:
    r"""(χ, poles χ·λ̄, voltage gains) of the k4 = 0 design of §4, (4.7)–(4.8) of Golubev 2003.

    The design removes the feedback on :math:`\dot\beta` (:math:`k_4 = 0`): by :func:`chi` the
    poles :math:`\chi\bar\lambda_i` make :math:`\kappa_4 = 0`, hence :math:`k_4 =
    A\kappa_4/c_1 = 0` by (4.4).

    Parameters
    ----------
    params : RobotParams
    poles_bar : sequence of 5 numbers
        The shape of the poles (see :func:`chi`).

    Returns
    -------
    K4ZeroDesign

    Raises
    ------
    TypeError, ValueError
        As :func:`chi`.

    Examples
    --------
    >>> x, poles, k = gains_k4_zero(RobotParams(), [-15, -16, -17, -18, -19])
    >>> round(x, 4), np.round(poles, 2), bool(abs(k[3]) < 1e-9)
    (0.8344, array([-12.52, -13.35, -14.19, -15.02, -15.85]), True)
    """
    x = chi(params, poles_bar)
    poles = x * _poles(poles_bar)
    return K4ZeroDesign(chi=x, poles=poles, gains=voltage_gains(params, poles))


#: The fields of :class:`RobotParams` that enter the linear voltage model (not ``u0``).
_PLANT_FIELDS = ("l", "m0", "c1", "J_m", "R", "M", "c2", "J", "a", "m", "J_u", "J_0", "gamma",
                 "g")


def parameter_error_abscissa(params: RobotParams, gains: Any, name: str,
                             errors: Any) -> np.ndarray:
    r"""Closed-loop spectral abscissa when the plant parameter ``name`` is off by ``errors``.

    The gains k1…k5 of the voltage law (4.3) are kept (designed for ``params``) while the
    robot has ``name`` multiplied by :math:`1 + e` for each relative error :math:`e`; the
    result is :math:`\max\operatorname{Re}\lambda` of :math:`A + Bk` of the five-state
    voltage model (:func:`linear_model`, (2.1) with (4.1)) of that robot — positive: the
    designed loop is unstable on the real robot.  The eigenvalues are numpy's (a 5 × 5
    eigenproblem per error; the fuzzy last digits of a clustered design do not matter for
    the sign of a clear abscissa).

    Parameters
    ----------
    params : RobotParams
        The nominal robot.
    gains : array_like of 5 floats
        k1…k5 of (4.3).
    name : str
        One of the plant fields ``l, m0, c1, J_m, R, M, c2, J, a, m, J_u, J_0, gamma, g``.
    errors : float or array_like
        Relative errors :math:`e` (``0.01`` = +1 %), each ``> -1``.

    Returns
    -------
    numpy.ndarray
        The abscissa (1/s) per error, shape of ``np.atleast_1d(errors)``.

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams` or ``name`` not a str.
    ValueError
        ``name`` is not a plant field, ``gains`` not 5 finite values, an error not finite or
        ``<= -1``.

    Examples
    --------
    >>> p = RobotParams()
    >>> k = voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])       # §7 set 2
    >>> np.round(parameter_error_abscissa(p, k, "c2", [0.0, 0.01]), 2)  # c2 +1 %: unstable
    array([-1.  ,  0.73])
    """
    from rootstab_lib.models.balancing_robot.params import _gains
    from rootstab_lib.placement import closed_loop_eigenvalues

    p = instance(params, RobotParams, "params")
    k = _gains(gains).reshape(1, 5)
    if not isinstance(name, str):
        raise TypeError(f"name: must be a str, got {type(name).__name__}")
    if name not in _PLANT_FIELDS:
        raise ValueError(f"name: {name!r} is not one of the plant parameters {_PLANT_FIELDS}")
    e = np.atleast_1d(real_array(errors, "errors"))
    if np.any(e <= -1):
        raise ValueError("errors: every relative error must be > -1")
    out = np.empty(e.shape)
    base = getattr(p, name)
    for i, ei in np.ndenumerate(e):
        A, B = linear_model(p.replace(**{name: base * (1 + float(ei))}), "voltage")
        out[i] = float(np.max(closed_loop_eigenvalues(A, B, -k).real))
    return out
