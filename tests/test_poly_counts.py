"""Regression tests for issue 10's "verdicts depend on scale" list, one test per example."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from rootstab_lib import placement, regions
from rootstab_lib.poly import (
    count_rhp_roots,
    count_rhp_roots_batch,
    is_hurwitz,
    is_hurwitz_batch,
    root_counts,
    root_counts_batch,
    spectral_abscissa,
)


def test_is_hurwitz_with_roots_minus_one_and_minus_1e12():
    assert is_hurwitz([1e-12, 1.0, 1.0])
    # the same polynomial scaled by 2^k, 10^k and with s -> alpha s
    for alpha in (1e-6, 1e-3, 1.0, 1e3, 1e6):
        assert is_hurwitz([1e-12 * alpha**2, alpha, 1.0])
        assert is_hurwitz([3e-12, 3.0, 3.0])


def test_count_rhp_roots_with_a_small_positive_root():
    assert count_rhp_roots(np.poly([0.005, -1, -1e8])) == 1
    assert count_rhp_roots_batch([np.poly([0.005, -1, -1e8])]).tolist() == [1]


@pytest.mark.parametrize("c", [np.poly([-10.0] * 14), np.poly([-1000.0] * 5)])
def test_batch_count_of_a_cluster_is_not_a_degree_drop(c):
    assert count_rhp_roots_batch([c]).tolist() == [0]
    assert is_hurwitz_batch([c]).tolist() == [True]
    assert regions.hurwitz_scan(c, [1.0], [0.0]).tolist() == [[True]]


def test_extreme_coefficients_work_or_say_out_of_range():
    assert is_hurwitz([1e-10, 1e300]) is True
    rc = root_counts([1e-300, 1.0, 1e300])   # roots ~ -1e300 +- ...: far outside float range
    assert (rc.left, rc.axis, rc.right) == (2, 0, 0)
    with pytest.raises(ValueError, match="out of the supported"):
        spectral_abscissa([1e-10, 1e300])


def test_exact_spectral_abscissa_of_a_triple_pair_near_the_axis():
    p = sp.Symbol("p")
    for sign in (1, -1):
        e = sp.expand(((p - sign * sp.Rational(1, 10**6)) ** 2 + 1) ** 3 * (p + 1))
        c = sp.Poly(e, p).all_coeffs()
        a = spectral_abscissa(c)
        assert math.isclose(a, sign * 1e-6, rel_tol=1e-9)
        # float coefficients: the triple pair cannot be separated from the axis: undecided
        rc = root_counts([float(x) for x in c])
        assert not rc.certified and rc.axis >= 2


def test_max_recoverable_tilt_rejects_nonterminating_tolerances():
    from rootstab_lib.models import balancing_robot as br

    p = br.RobotParams()
    k = br.voltage_gains(p, [-1.0, -1.01, -1.02, -1.03, -1.04])
    for bad in (0, -1e-3, math.nan, math.inf):
        with pytest.raises(ValueError, match="^rel_tol"):
            br.max_recoverable_tilt(p, k, rel_tol=bad)


def test_refine_optimum_rejects_nan():
    from rootstab_lib.models import three_mass as tm

    for bad in (math.nan, math.inf):
        with pytest.raises(ValueError, match="^t"):
            tm.refine_optimum(bad)


def test_batch_kernels_reject_nan_rows():
    for f in (is_hurwitz_batch, count_rhp_roots_batch, root_counts_batch):
        with pytest.raises(ValueError, match="^C"):
            f([[1.0, 2.0, 3.0], [1.0, math.nan, 1.0]])
    with pytest.raises(ValueError, match="^phi"):
        regions.hurwitz_scan([1.0, math.nan, 1.0], [1.0], [1.0])


def test_is_controllable_keeps_imaginary_parts_and_is_scale_invariant():
    A = np.array([[1j, 0], [0, -1j]])
    B = np.array([1.0, 1.0])
    assert placement.is_controllable(A, B)            # modes +j, -j: distinct, controllable
    assert not placement.is_controllable(A.real, B)   # dropping Im gives a double mode 0
    A2, B2 = np.diag([1.0, 2.0]), np.array([1.0, 1.0])
    for c in (1e-8, 1e-4, 1.0, 1e4, 1e8):
        for d in (1e-8, 1.0, 1e8):
            assert placement.is_controllable(c * A2, d * B2)
            assert not placement.is_controllable(c * np.eye(2), d * B2)


def test_exact_input_gets_exact_verdicts():
    assert is_hurwitz([1, Fraction(1, 10**30), 1])
    assert count_rhp_roots([1, -Fraction(1, 10**30), 1]) == 2
    assert root_counts([1, 0, 1]).certified
