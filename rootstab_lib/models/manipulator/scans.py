"""Checks of the analytic classification on grids (Borovoy 1990, §§3–9, eqs. (1.7), (3.1)–(4.2)).

The classification of :func:`~rootstab_lib.models.manipulator.crossings.classify` is derived
from the crossing equation (3.2); these functions compare it, point by point on a grid, with
independent root counts of (1.7): exact Routh–Hurwitz tests, float eigenvalue counts, and the
number of changes of the root count along a line of K.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, NamedTuple

import numpy as np

from rootstab_lib.models.manipulator.crossings import Classification, classify
from rootstab_lib.models.manipulator.equation import (
    characteristic_coefficients,
    characteristic_coefficients_batch,
)
from rootstab_lib.models.manipulator.params import ManipulatorParams, Plant, _plant
from rootstab_lib.poly import count_rhp_roots_batch, is_hurwitz
from rootstab_lib.validation import positive, real_array

__all__ = [
    "ClassificationCheck",
    "check_classification_exact",
    "check_classification_eig",
    "rhp_count_changes",
]


class ClassificationCheck(NamedTuple):
    """The outcome of a grid check of the classification.

    Parameters
    ----------
    points : int
        Number of (point, K) pairs compared.
    disagreements : int
        How many of them the classification got wrong.

    Examples
    --------
    >>> ClassificationCheck(points=9, disagreements=0).disagreements
    0
    """

    points: int
    disagreements: int


def _arrays(gamma1: Any, gamma2: Any, gamma3: Any) -> tuple[np.ndarray, ...]:
    out = [real_array(g, name) for name, g in
           (("gamma1", gamma1), ("gamma2", gamma2), ("gamma3", gamma3))]
    return tuple(np.broadcast_arrays(*out))


def check_classification_exact(params: ManipulatorParams | Plant, gamma1: Any, gamma2: Any,
                               gamma3: Any, K_samples: Any,
                               factors: tuple[float, ...] = (0.999, 1.001)
                               ) -> ClassificationCheck:
    r"""Compare the float classification with exact Routh–Hurwitz tests of (1.7) on a grid.

    At every point i (in ``np.ndindex`` order) the values ``K_samples[i]`` and
    ``K_- * f``, ``K_+ * f`` for each f in ``factors`` (the finite endpoints only) are tested:
    the prediction :meth:`Classification.contains` against
    :func:`~rootstab_lib.poly.is_hurwitz` of the exact coefficients of (1.7), with the
    plant, the gammas and K converted exactly (``Fraction(float(v))``).

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant (its constants are converted to the exact values of their doubles).
    gamma1, gamma2, gamma3 : array_like
        The points (broadcast together to a shape S), ``gamma3 > 0``.
    K_samples : array_like
        One extra value of K > 0 per point, shape S.
    factors : tuple of float
        Multipliers of the endpoints: values just inside and outside the stable set.

    Returns
    -------
    ClassificationCheck
        Number of tests and of disagreements (0 when the classification is right).

    Raises
    ------
    TypeError
        If an argument is not numeric or ``params`` is not a plant.
    ValueError
        If an argument is not finite, ``gamma3 <= 0``, or ``K_samples`` has the wrong shape.

    Notes
    -----
    Why it is a valid check: the exact test decides Hurwitz stability of the exact polynomial
    without rounding, independently of (3.1)–(4.2); the classification is exact up to the
    rounding of the endpoints, which the factors 0.999/1.001 stay clear of.

    Examples
    --------
    >>> pl = Plant(2.0, 1.0, 1.0, 1.0, 1.0)
    >>> check_classification_exact(pl, 1.0, [0.5, 2.75, 5.0], 1.0, [0.3, 1.0, 3.0])
    ClassificationCheck(points=9, disagreements=0)
    """
    pl = _plant(params)
    g1, g2, g3 = _arrays(gamma1, gamma2, gamma3)
    Ks_ = real_array(K_samples, "K_samples")
    if Ks_.shape != g1.shape:
        raise ValueError(f"K_samples: must have the points' shape {g1.shape}, got {Ks_.shape}")
    factors = tuple(positive(f, "factors") for f in real_array(factors, "factors", ndim=1))
    cl = classify(pl, g1, g2, g3)
    plx = Plant(*(Fraction(float(getattr(pl, f))) for f in ("J1", "J2", "sigma", "beta", "tau")))
    n = bad = 0
    for i in np.ndindex(g1.shape):
        Km, Kp = float(cl.K_minus[i]), float(cl.K_plus[i])
        Ks = [float(Ks_[i])] + [e * f for e in (Km, Kp) if math.isfinite(e) for f in factors]
        g = (Fraction(float(g1[i])), Fraction(float(g2[i])), Fraction(float(g3[i])))
        here = _point(cl, i)
        for K in Ks:
            pred = bool(here.contains(K))
            n += 1
            bad += pred != is_hurwitz(characteristic_coefficients(plx, *g, Fraction(K)))
    return ClassificationCheck(n, bad)


def _point(cl: Classification, i: tuple[int, ...]) -> Classification:
    return Classification(cl.code[i], cl.K_minus[i], cl.K_plus[i], cl.N0[i], cl.D[i], cl.B[i])


def check_classification_eig(params: ManipulatorParams | Plant, gamma1: Any, gamma2: Any,
                             gamma3: Any, K: Any, near_rtol: float = 1e-3
                             ) -> ClassificationCheck:
    r"""Compare the classification with float root counts of (1.7) on a grid of points × K.

    For every point (shape S) and every value of the 1-D array ``K`` the prediction
    :meth:`Classification.contains` is compared with ``count_rhp_roots_batch(...) == 0`` of the
    coefficients :func:`characteristic_coefficients_batch`; pairs within ``near_rtol`` of an
    endpoint (:meth:`Classification.near_endpoint`) are skipped, because there a float root
    count cannot decide.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3 : array_like
        The points (broadcast together), ``gamma3 > 0``.
    K : array_like
        1-D array of K > 0.
    near_rtol : float
        Relative distance from an endpoint below which a pair is not compared.

    Returns
    -------
    ClassificationCheck
        Number of compared pairs and of disagreements.

    Raises
    ------
    TypeError
        If an argument is not numeric or ``params`` is not a plant.
    ValueError
        If an argument is not finite, ``gamma3 <= 0``, ``K`` is not 1-D or ``near_rtol <= 0``.

    Notes
    -----
    Why it is a valid check: the eigenvalue count is an independent route to the number of
    right-half-plane roots; away from the endpoints the roots are a finite distance from the
    axis, so rounding cannot flip the count.

    Examples
    --------
    >>> pl = Plant(2.0, 1.0, 1.0, 1.0, 1.0)
    >>> check_classification_eig(pl, 1.0, [0.5, 2.75, 5.0], 1.0, np.geomspace(0.01, 100, 50))
    ClassificationCheck(points=150, disagreements=0)
    """
    pl = _plant(params)
    g1, g2, g3 = _arrays(gamma1, gamma2, gamma3)
    Ka = real_array(K, "K", ndim=1)
    near_rtol = positive(near_rtol, "near_rtol")
    cl = classify(pl, g1, g2, g3)
    pred = cl.contains(Ka).reshape(g1.size, Ka.size)
    near = cl.near_endpoint(Ka, near_rtol).reshape(g1.size, Ka.size)
    C = characteristic_coefficients_batch(pl, g1.reshape(-1, 1), g2.reshape(-1, 1),
                                          g3.reshape(-1, 1), Ka[None, :])
    eig_stable = (count_rhp_roots_batch(C.reshape(-1, 6)) == 0).reshape(g1.size, Ka.size)
    return ClassificationCheck(int(np.sum(~near)), int(np.sum((pred != eig_stable) & ~near)))


def rhp_count_changes(params: ManipulatorParams | Plant, gamma1: float, gamma2: float,
                      gamma3: float, K: Any) -> int:
    r"""How many times the number of right-half-plane roots of (1.7) changes along ``K``.

    Parameters
    ----------
    params : ManipulatorParams or Plant
        The plant.
    gamma1, gamma2, gamma3 : float
        One point of eq. (1.5), ``gamma3 > 0``.
    K : array_like
        1-D sequence of K values (in the order of the walk; of either sign).

    Returns
    -------
    int
        The number of consecutive pairs of ``K`` with different root counts
        (:func:`~rootstab_lib.poly.count_rhp_roots`).

    Raises
    ------
    TypeError, ValueError
        For bad gammas (as :func:`phi_psi`) or a ``K`` that is not a finite 1-D array.

    Notes
    -----
    Why it is useful: roots cross the axis only at the K of (3.1) (§3), so along a fine walk
    in K the count changes once per crossing — §4's count of crossings (at most two for
    K > 0) can be checked directly.

    Examples
    --------
    >>> rhp_count_changes(Plant(2, 1, 1, 1, 1), 1.0, 2.75, 1.0, np.geomspace(1e-3, 1e3, 200))
    1
    """
    Ka = real_array(K, "K", ndim=1)
    characteristic_coefficients(params, gamma1, gamma2, gamma3, float(Ka[0]))   # validates
    C = characteristic_coefficients_batch(params, float(gamma1), float(gamma2),
                                          float(gamma3), Ka)
    n = count_rhp_roots_batch(C)          # the one float rule, vectorised over the walk
    return int(np.count_nonzero(n[:-1] != n[1:]))
