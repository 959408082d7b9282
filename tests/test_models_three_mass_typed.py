"""Typed results and the grid functions of rootstab_lib.models.three_mass, each against the
notebook loop it replaces (Koryukin & Voevoda 2014)."""

from __future__ import annotations

import dataclasses
import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from rootstab_lib.models import three_mass as tm


def test_typed_results_are_frozen_and_named() -> None:
    sym = tm.symbolic_plant()
    der = tm.quadruple_pair_derivation()
    fns = tm.oval_functions()
    hi = tm.refine_optimum(sp.Rational(6, 25), dps=30)
    ex = tm.worked_example()
    for obj, field in ((sym, "f"), (der, "O"), (fns, "O"), (hi, "x"), (ex, "X")):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obj, field, 0)
    assert isinstance(sym, tm.SymbolicPlant) and isinstance(der, tm.QuadruplePairDerivation)
    assert isinstance(fns, tm.OvalFunctions) and isinstance(hi, tm.RefinedOptimum)
    assert isinstance(ex, tm.WorkedExample) and ex.t == sp.Rational(6, 25)
    assert hi.case == 2 and len(hi.F) == 10 and hi.t == sp.Rational(6, 25)
    assert math.isclose(float(hi.x), ex.x, rel_tol=1e-12)


def test_shape_parameter_t_is_bitwise_the_plant_t() -> None:
    rng = np.random.default_rng(4)
    mk = np.exp(rng.uniform(-7, 7, size=(300, 6)))
    want = np.array([tm.ThreeMassPlant(r[:3], r[3:]).t for r in mk])
    assert np.array_equal(tm.shape_parameter_t(mk[:, :3], mk[:, 3:]), want)
    with pytest.raises(ValueError, match="masses"):
        tm.shape_parameter_t([[1, 1]], [[1, 1]])
    with pytest.raises(ValueError, match="stiffnesses"):
        tm.shape_parameter_t([[1, 1, 1]], [[1, -1, 1]])
    with pytest.raises(ValueError, match="stiffnesses"):
        tm.shape_parameter_t([[1, 1, 1]], [[1, 1, 1], [1, 1, 1]])
    with pytest.raises(TypeError, match="masses"):
        tm.shape_parameter_t("abc", [[1, 1, 1]])


def test_optimum_curve_matches_the_loop() -> None:
    grid = np.linspace(1e-3, 1 / 3 - 1e-3, 9)
    c = tm.optimum_curve(grid)
    assert c.case.tolist() == [tm.optimal_normalised(float(v)).case for v in grid]
    assert c.x.tolist() == [tm.optimal_normalised(float(v)).x for v in grid]
    ts, xs, cs = tm.abscissa_curve(5)
    assert np.array_equal(cs, tm.optimum_curve(ts).case)
    with pytest.raises(ValueError, match="t"):
        tm.optimum_curve([[0.1]])
    with pytest.raises(ValueError, match="t"):
        tm.optimum_curve([0.5])


def test_candidate_curves_matches_the_notebook_loop() -> None:
    ts = np.linspace(1e-4, 1 / 3 - 1e-4, 7)
    candA, candB, g2A = [], [], []
    for tv in ts:
        cands = tm.candidates(float(tv))
        A = [c for c in cands if c.kind == "A" and c.q > c.X and c.h1 > 0]
        B = [c.X for c in cands if c.kind == "B" and c.feasible]
        cA = max(A, key=lambda c: c.X) if A else None
        candA.append(-math.sqrt(cA.X) if cA else np.nan)
        g2A.append(cA.g2 if cA else np.nan)
        candB.append(-math.sqrt(max(B)) if B else np.nan)
    c = tm.candidate_curves(ts)
    for got, want in ((c.x_A, candA), (c.x_B, candB), (c.g2_A, g2A)):
        assert np.array_equal(got, np.array(want), equal_nan=True)
    # Theorem 2: g2 > 0 at the rightmost vertical tangent exactly for t < t0
    t0 = float(tm.threshold_t0())
    ok = ~np.isnan(c.g2_A)
    assert np.array_equal((c.g2_A[ok] > 0), ts[ok] < t0)
    with pytest.raises(TypeError, match="t"):
        tm.candidate_curves(["x"])


def test_cluster_spread_matches_the_notebook_loop() -> None:
    hi = tm.refine_optimum(sp.Rational(6, 25), dps=40)
    epss = 10.0 ** np.array([-12.0, -8.0])
    d = np.random.default_rng(1).normal(size=9)
    with mp.workdps(40):
        ra = mp.sqrt(5)
        f_exact = [c * ra**k for k, c in enumerate(hi.F)]
        pair = ra * mp.mpc(hi.x, hi.y)
        want = []
        for e in epss:
            fp = [f_exact[0]] + [c * (1 + mp.mpf(e) * float(di)) for c, di in zip(f_exact[1:], d, strict=True)]
            rr = mp.polyroots(fp, maxsteps=200, extraprec=200)
            near = sorted(rr, key=lambda w: min(abs(w - pair), abs(w - mp.conj(pair))))[:8]
            want.append(float(max(min(abs(w - pair), abs(w - mp.conj(pair))) for w in near)))
        got = tm.cluster_spread(f_exact, pair, epss, d, cluster=8, dps=40)
    assert np.allclose(got, want, rtol=1e-10)
    # the quarter-power law of a quadruple pair (Puiseux): 4 decades of eps -> 1 decade
    assert 0.2 < math.log10(got[1] / got[0]) / 4 < 0.3
    with pytest.raises(ValueError, match="direction"):
        tm.cluster_spread(f_exact, pair, epss, d[:3])
    with pytest.raises(ValueError, match="cluster"):
        tm.cluster_spread(f_exact, pair, epss, d, cluster=20)


def test_refine_optimum_rejects_bad_t() -> None:
    """issue 10: refine_optimum(float('nan')) used to give t = 0."""
    with pytest.raises(ValueError, match="t"):
        tm.refine_optimum(float("nan"))
    with pytest.raises(ValueError, match="t"):
        tm.refine_optimum(0.5)
    with pytest.raises(TypeError, match="t"):
        tm.refine_optimum("0.24")
    with pytest.raises(ValueError, match="dps"):
        tm.refine_optimum(0.24, dps=5)
