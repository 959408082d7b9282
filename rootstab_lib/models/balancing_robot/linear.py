r"""§2–§3 of Golubev 2003: the linear system, controllability and the gains κ.

* :func:`coefficients` — the abbreviations (2.2), (3.1), (3.6), (3.8), (4.2) as a typed
  :class:`Coefficients`;
* :func:`mu_roots` — the roots of the quadratic (2.3);
* :func:`linear_model` — the 5-state linear model (3.1) (input :math:`\bar u`) or with the
  voltage input of (4.1);
* :func:`char_poly_coeffs`, :func:`kappa_gains` — pole placement by (3.7)–(3.8), (3.10).

The OCR of the paper drops the dot of :math:`\dot\varphi` in (3.1)–(3.3); this module uses
the reconstructed forms.

Examples
--------
>>> mu1, mu2 = mu_roots(RobotParams())
>>> round(mu1, 2), round(mu2, 2)              # §7 prints -7.3 and 11.5
(-7.29, 11.52)
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from rootstab_lib.models.balancing_robot.params import RobotParams
from rootstab_lib.poly import poly_from_roots
from rootstab_lib.validation import complex_array, instance

__all__ = ["Coefficients", "char_poly_coeffs", "coefficients", "kappa_gains", "linear_model",
           "mu_roots"]


@dataclass(frozen=True)
class Coefficients:
    r"""The abbreviations of §2–§4 of Golubev 2003 (floats), in the paper's notation.

    Parameters
    ----------
    b, c, d, e, kappa, a_aa, a_ab, a_bb, a_pp, a_ap, Delta, Delta0, zc, zc_bar : float
        (1.3), (2.2) and (4.6) (as the properties of :class:`RobotParams`).
    a31, a41, a51, a52, b3, b4, b5 : float
        The entries of :math:`\mathcal A, \mathcal B` in (3.1).
    c13, c14, c15, c20, c34, c35, c55 : float
        The coefficients of the controllability matrix's inverse rows, (3.6).
    d10, d12, d14, d24, d35, d45, d55 : float
        The coefficients of the gain formulas (3.7)–(3.8).
    A, B, C : float
        The coefficients of the identity (4.2), :math:`A\bar u + B\alpha - C\beta =
        c_1u - c_2\dot\varphi`.

    Examples
    --------
    >>> co = coefficients(RobotParams())
    >>> round(co.b5, 4) == round(1 / RobotParams().a_ap, 4)
    True
    """

    # (1.3), (2.2)
    b: float
    c: float
    d: float
    e: float
    kappa: float
    a_aa: float
    a_ab: float
    a_bb: float
    a_pp: float
    a_ap: float
    Delta: float
    Delta0: float
    zc: float
    zc_bar: float
    # (3.1)
    a31: float
    a41: float
    a51: float
    a52: float
    b3: float
    b4: float
    b5: float
    # (3.6)
    c13: float
    c14: float
    c15: float
    c20: float
    c34: float
    c35: float
    c55: float
    # (3.8)
    d10: float
    d12: float
    d14: float
    d24: float
    d35: float
    d45: float
    d55: float
    # (4.2)
    A: float
    B: float
    C: float


def coefficients(params: RobotParams) -> Coefficients:
    r"""All the abbreviations of §2–§4 of Golubev 2003, in the paper's notation.

    (1.3), (2.2) (copied from :class:`RobotParams`), :math:`a_{ij}, b_i` of (3.1),
    :math:`c_{ij}` of (3.6), :math:`d_{ij}` of (3.8) and :math:`A, B, C` of (4.2), evaluated
    from the paper's closed forms (:func:`linear_model` derives :math:`a_{ij}, b_i`
    independently, and the tests compare the two; the closed forms themselves are checked
    symbolically by :func:`rootstab_lib.checks.golubev2003.design_residuals`).

    Parameters
    ----------
    params : RobotParams

    Returns
    -------
    Coefficients

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.

    Examples
    --------
    >>> co = coefficients(RobotParams())
    >>> co.A > 0, co.d45 > 0                    # A > 0 as a_αφ > 0; (4.6) holds
    (True, True)
    """
    p = instance(params, RobotParams, "params")
    g, R = p.g, p.R
    b, c, e = p.b, p.c, p.e
    D, aab, aaa, abb, aap = p.Delta, p.a_ab, p.a_aa, p.a_bb, p.a_ap
    E = b * e - 2 * c * e - 4 * c ** 2
    return Coefficients(
        **{n: getattr(p, n) for n in ("b", "c", "d", "e", "kappa", "a_aa", "a_ab", "a_bb",
                                      "a_pp", "a_ap", "Delta", "Delta0", "zc", "zc_bar")},
        a31=-g * c * aab / (R * D), a41=-g * c * aaa / (R * D), a51=g * b / (R * aap),
        a52=-g * c / (R * aap), b3=-abb / D, b4=-aab / D, b5=1 / aap,
        c13=abb / D, c14=aab / D, c15=-1 / aap, c20=g * c * aab / (R * D),
        c34=-g * c / (R * D), c35=g * E / (R * D * aap), c55=g ** 2 * c ** 2 / (R ** 2 * D * aap),
        d12=D / abb, d14=R * aab * D / (g * c * abb), d10=g * c * aab / (R * abb),
        d24=R * D / (g * c), d35=R ** 2 * D / (g ** 2 * c ** 2 * abb) * (D - E * aab / c),
        d45=E * R ** 2 * D / (g ** 2 * c ** 3), d55=R ** 2 * aap * D / (g ** 2 * c ** 2),
        A=p.Delta0 / (aap * D),
        B=g / R * (b * p.a_pp / aap - c * aab * aap / D),
        C=g * c * p.a_pp / (R * aap),
    )


def mu_roots(params: RobotParams) -> tuple[float, float]:
    r"""The roots :math:`\mu_1 < 0 < \mu_2` (s⁻²) of the quadratic (2.3) in :math:`\lambda = s^2`.

    :math:`\Delta_0\lambda^2 + \frac{g a_{\varphi\varphi}}{R}(2ca_{\alpha\beta} -
    ba_{\beta\beta})\lambda - \frac{g^2c^2a_{\varphi\varphi}}{R^2} = 0`; the product of the
    roots is negative (Δ0 > 0), so they are real and of opposite signs.  Computed in the
    cancellation-free form (the larger-magnitude root from the quadratic formula with the
    sign of the linear coefficient, the other from Vieta's product), so both are accurate
    to a few ulps.

    Parameters
    ----------
    params : RobotParams

    Returns
    -------
    tuple of 2 floats
        ``(mu1, mu2)``; the open-loop exponents are :math:`\pm i\sqrt{-\mu_1}`,
        :math:`\pm\sqrt{\mu_2}` and 0 (§2).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.

    Examples
    --------
    >>> [round(m, 3) for m in mu_roots(RobotParams())]      # §7: -7.3 and 11.5
    [-7.293, 11.519]
    """
    p = instance(params, RobotParams, "params")
    g, R, b, c = p.g, p.R, p.b, p.c
    A2 = p.Delta0
    B1 = g * p.a_pp / R * (2 * c * p.a_ab - b * p.a_bb)
    C0 = -(g * c) ** 2 * p.a_pp / R ** 2
    disc = math.sqrt(B1 * B1 - 4 * A2 * C0)
    q = -0.5 * (B1 + math.copysign(disc, B1))
    r1, r2 = q / A2, C0 / q
    return (min(r1, r2), max(r1, r2))


def linear_model(params: RobotParams, input: str = "voltage") -> tuple[np.ndarray, np.ndarray]:
    r"""The 5-state linear model, :math:`x = (\alpha, \beta, \dot\alpha, \dot\beta, \dot\varphi)`.

    ``input="ubar"``: the paper's (3.1), :math:`\dot x = \mathcal A x + \mathcal B\bar u`
    (the fifth state is :math:`\dot\varphi`; the OCR dropped its dot).
    ``input="voltage"``: input the voltage :math:`u`, from (2.1) with the motor law (4.1)
    :math:`Q = c_1u - c_2\dot\varphi` — the back-EMF term makes the matrix differ from
    :math:`\mathcal A`.  Derived here by solving the linearised (2.1) with numpy (an
    independent route to the printed :math:`a_{ij}, b_i`).

    Parameters
    ----------
    params : RobotParams
    input : {"voltage", "ubar"}, optional
        The input of the model.

    Returns
    -------
    A : numpy.ndarray
        Shape (5, 5).
    B : numpy.ndarray
        Shape (5, 1).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`.
    ValueError
        ``input`` is not one of the two names.

    Examples
    --------
    >>> A, B = linear_model(RobotParams(), "ubar")
    >>> co = coefficients(RobotParams())
    >>> bool(np.isclose(A[2, 0], co.a31) and np.isclose(B[4, 0], co.b5))
    True
    """
    p = instance(params, RobotParams, "params")
    if input not in ("voltage", "ubar"):
        raise ValueError(f"input: must be 'voltage' or 'ubar', got {input!r}")
    g, R, b, c = p.g, p.R, p.b, p.c
    K = np.array([[p.a_aa, -p.a_ab, p.a_ap], [-p.a_ab, p.a_bb, 0.0], [p.a_ap, 0.0, p.a_pp]])
    # linearised forces: K qdd = P q + Fv qd + G u
    Pq = g / R * np.array([[b, -c, 0.0], [-c, 0.0, 0.0], [0.0, 0.0, 0.0]])
    A = np.zeros((5, 5))
    A[0, 2] = A[1, 3] = 1.0
    if input == "voltage":
        Fv = np.zeros((3, 3))
        Fv[2, 2] = -p.c2
        Gu = np.array([0.0, 0.0, p.c1])
        Ki = np.linalg.inv(K)
        acc_q, acc_v, acc_u = Ki @ Pq, Ki @ Fv, Ki @ Gu
        A[2:5, 0:2] = acc_q[:, 0:2]
        A[2:5, 2:5] = acc_v
        return A, np.concatenate([[0.0, 0.0], acc_u]).reshape(5, 1)
    # ubar = a_ap phidd - g b/R alpha + g c/R beta ; first two rows of (2.1) give (2.4)
    K2 = K[:2, :2]
    rhs_alpha = np.linalg.solve(K2, np.array([0.0, -g * c / R]))   # coefficient of alpha
    rhs_u = np.linalg.solve(K2, np.array([-1.0, 0.0]))            # coefficient of ubar
    A[2, 0], A[3, 0] = rhs_alpha
    A[4, 0], A[4, 1] = g * b / (R * p.a_ap), -g * c / (R * p.a_ap)
    Bm = np.array([0.0, 0.0, rhs_u[0], rhs_u[1], 1.0 / p.a_ap]).reshape(5, 1)
    return A, Bm


def char_poly_coeffs(poles: Any) -> np.ndarray:
    r"""(a1, …, a5) of (3.10): :math:`\prod(\lambda-\lambda_i) = \lambda^5 + a_1\lambda^4 + \dots`.

    Uses :func:`rootstab_lib.poly.poly_from_roots` (Vieta; the paper calls it "Newton's
    binomial rule").  Complex poles must come in conjugate pairs.

    Parameters
    ----------
    poles : sequence of 5 numbers
        Real, or complex in conjugate pairs.

    Returns
    -------
    numpy.ndarray
        ``(a1, …, a5)``, real, shape (5,).

    Raises
    ------
    TypeError
        ``poles`` is not a sequence of numbers (``bool`` and ``str`` refused).
    ValueError
        Not exactly 5 poles, a pole not finite, or complex poles not in conjugate pairs.

    Examples
    --------
    >>> char_poly_coeffs([-1, -1, -1, -1, -1])          # (λ + 1)^5
    array([ 5., 10., 10.,  5.,  1.])
    >>> round(float(char_poly_coeffs([-1 + 1j, -1 - 1j, -2, -3, -4])[-1]), 12)
    48.0
    """
    arr = _poles(poles)
    try:
        c = np.asarray(poly_from_roots(arr))
    except ValueError as exc:
        raise ValueError(f"poles: {exc}") from None
    return np.real(c).astype(float)[1:]


def _poles(poles: Any) -> np.ndarray:
    """The validator of every ``poles`` argument: 5 finite poles as a float or complex array."""
    if isinstance(poles, Iterator):
        poles = list(poles)
    if isinstance(poles, (str, bytes)) or np.ndim(poles) == 0:
        raise TypeError(f"poles: expected 5 numbers (got {type(poles).__name__})")
    arr = complex_array(poles, "poles", ndim=1)
    if arr.shape != (5,):
        raise ValueError(f"poles: need exactly 5 poles (got {arr.size})")
    if np.all(arr.imag == 0):
        return arr.real.copy()
    return arr


def kappa_gains(params: RobotParams, poles: Any) -> np.ndarray:
    r"""Gains κ1…κ5 of the law (3.2) :math:`\bar u = \kappa\cdot x`, by (3.7)–(3.8), (3.10).

    Correct because (3.1) is controllable (det of the controllability matrix
    :math:`-b_3^2a_{52}(b_3a_{41}-b_4a_{31})^3 \ne 0`) and (3.7)–(3.8) are Ackermann's formula
    written out in the coordinates of (3.6): the closed loop :math:`\mathcal A + \mathcal B
    \kappa` has the characteristic polynomial :math:`\lambda^5 + a_1\lambda^4 + \dots + a_5`
    of (3.10) (checked against :func:`rootstab_lib.placement.place` below and in the tests).

    Parameters
    ----------
    params : RobotParams
    poles : sequence of 5 numbers
        The closed-loop poles λ1…λ5 (real, or complex in conjugate pairs).

    Returns
    -------
    numpy.ndarray
        κ1…κ5, shape (5,).

    Raises
    ------
    TypeError
        ``params`` is not a :class:`RobotParams`; ``poles`` not numbers.
    ValueError
        As :func:`char_poly_coeffs`.

    Examples
    --------
    >>> from rootstab_lib.placement import place
    >>> p = RobotParams(); poles = [-1.0, -2.0, -3.0, -4.0, -5.0]
    >>> A, B = linear_model(p, "ubar")
    >>> bool(np.allclose(kappa_gains(p, poles), -place(A, B, poles)[0]))
    True
    """
    co = coefficients(params)
    a1, a2, a3, a4, a5 = char_poly_coeffs(poles)
    return np.array([
        co.d12 * a2 + co.d14 * a4 - co.d10,
        -co.d24 * a4,
        co.d12 * a1 + co.d14 * a3 + co.d35 * a5,
        -co.d24 * a3 + co.d45 * a5,
        co.d55 * a5,
    ])

