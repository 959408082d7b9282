"""Typed results and the grid functions of rootstab_lib.models.manipulator, each against the
notebook loop it replaces (Borovoy 1990)."""

from __future__ import annotations

import dataclasses
import math
from fractions import Fraction

import numpy as np
import pytest

from rootstab_lib.models import manipulator as M
from rootstab_lib.models.manipulator import LABELS, Plant
from rootstab_lib.poly import count_rhp_roots, count_rhp_roots_batch, is_hurwitz

PL = Plant(2.0, 1.0, 1.0, 1.0, 1.0)


def _iv(lab: str, Km: float, Kp: float) -> list[tuple[float, float]]:
    # the notebook's table of stable intervals per kind
    return {"none": [], "all": [(0, np.inf)], "low": [(0, Km)], "two": [(0, Km), (Kp, np.inf)],
            "high": [(Kp, np.inf)], "band": [(Kp, Km)],
            "all_but_point": [(0, Km), (Km, np.inf)]}[lab]


def _grid() -> tuple[np.ndarray, np.ndarray]:
    g3s = np.geomspace(0.02, 20, 7)
    G3, U = np.meshgrid(g3s, np.linspace(0.02, 1.0, 7))
    return U * 1.25 * M.slopes(PL, G3).l8, G3


def test_typed_results_are_frozen_and_named() -> None:
    s = M.slopes(PL, 1.0)
    th = M.thresholds(Plant(2, 1, 1, 1, 1))
    c = M.crossings(PL, 1.0, 2.75, 1.0)
    cl = M.classify(PL, 1.0, 2.75, 1.0)
    d = M.derive_characteristic_equation()
    for obj, field in ((s, "l1"), (th, "L1"), (c, "K_plus"), (cl, "code"), (d, "residual")):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obj, field, 0)
    assert list(s.as_dict()) == [f"l{i}" for i in range(1, 9)]
    assert th.as_dict() == {"L0": Fraction(-1, 2), "L1": Fraction(1, 6), "L2": Fraction(1, 3),
                            "L3": Fraction(1), "T": Fraction(1)}
    assert d.residual == 0
    rows = M.atlas_table(Plant(2, 1, 1, 1, 1))
    assert isinstance(rows[0], M.AtlasRow) and isinstance(rows[0].segments[0], M.AtlasSegment)
    assert rows[0].segments[0].lower == "0" and rows[-1].segments[-1].upper == "inf"
    rk = M.ray_kinds(Plant(2, 1, 1, 1, 1), 0.1)
    assert isinstance(rk[0], M.RayKind) and rk[0].kind == "all" and rk[-1].r_hi == math.inf
    ab = M.ab_coefficients(Plant(2, 1, 1, 1, 1), 1, 1, 1)
    assert isinstance(ab, M.ABCoefficients) and ab.b3 == Fraction(1, 4)


def test_contains_matches_the_interval_loop() -> None:
    R, G3 = _grid()
    cl = M.classify(PL, np.ones_like(R), R, G3)
    Ks = np.geomspace(1e-3, 1e3, 41)
    got = cl.contains(Ks)
    assert got.shape == R.shape + Ks.shape
    for i in np.ndindex(R.shape):
        iv = _iv(LABELS[int(cl.code[i])], cl.K_minus[i], cl.K_plus[i])
        want = np.zeros(Ks.size, bool)
        for lo, hi in iv:
            want |= (Ks > lo) & (Ks < hi)
        assert np.array_equal(got[i], want), i
    assert cl.contains(1.0).shape == R.shape
    assert not np.any(cl.contains(-1.0))


def test_near_endpoint_matches_the_loop() -> None:
    R, G3 = _grid()
    cl = M.classify(PL, np.ones_like(R), R, G3)
    Ks = np.geomspace(1e-3, 1e3, 41)
    got = cl.near_endpoint(Ks, 1e-2)
    for i in np.ndindex(R.shape):
        want = np.zeros(Ks.size, bool)
        for e in (cl.K_minus[i], cl.K_plus[i]):
            if np.isfinite(e):
                want |= np.abs(Ks / e - 1) < 1e-2
        assert np.array_equal(got[i], want)
    with pytest.raises(ValueError, match="rtol"):
        cl.near_endpoint(Ks, 0.0)
    with pytest.raises(ValueError, match="K"):
        cl.contains([np.nan])


def test_characteristic_coefficients_batch_matches_scalar() -> None:
    rng = np.random.default_rng(3)
    g = rng.uniform(0.1, 3, size=(5, 3))
    K = rng.uniform(0, 10, size=5)
    C = M.characteristic_coefficients_batch(PL, g[:, 0], g[:, 1], g[:, 2], K)
    for j in range(5):
        want = M.characteristic_coefficients(PL, *map(float, g[j]), float(K[j]))
        assert C[j].tolist() == [float(v) for v in want]
    with pytest.raises(ValueError, match="K"):
        M.characteristic_coefficients_batch(PL, 1.0, 1.0, 1.0, np.inf)
    with pytest.raises(ValueError, match="gamma2"):
        M.ab_coefficients(PL, 1.0, np.nan, 1.0)
    with pytest.raises(TypeError, match="params"):
        M.ab_coefficients("plant", 1.0, 1.0, 1.0)


def test_check_classification_eig_matches_the_notebook_loop() -> None:
    R, G3 = _grid()
    Ks = np.geomspace(1e-3, 1e3, 60)
    cl = M.classify(PL, np.ones_like(R), R, G3)
    a1, a2, a3, b1, b2, b3 = M.ab_coefficients(PL, np.ones(R.size), R.ravel(), G3.ravel())
    C = np.zeros((R.size, Ks.size, 6))
    C[..., 0], C[..., 1] = 1.0, a1
    C[..., 2], C[..., 3] = a2[:, None] + Ks, a3[:, None] + Ks * b1
    C[..., 4], C[..., 5] = Ks * b2[:, None], Ks * b3[:, None]
    eig = (count_rhp_roots_batch(C.reshape(-1, 6)) == 0).reshape(R.size, Ks.size)
    n = bad = 0
    for j, i in enumerate(np.ndindex(R.shape)):
        pred = np.zeros(Ks.size, bool)
        near = np.zeros(Ks.size, bool)
        for lo, hi in _iv(LABELS[int(cl.code[i])], cl.K_minus[i], cl.K_plus[i]):
            pred |= (Ks > lo) & (Ks < hi)
        for e in (cl.K_minus[i], cl.K_plus[i]):
            if np.isfinite(e):
                near |= np.abs(Ks / e - 1) < 1e-3
        n += int(np.sum(~near))
        bad += int(np.sum((pred != eig[j]) & ~near))
    got = M.check_classification_eig(PL, 1.0, R, G3, Ks)
    assert got == (n, bad) and got.disagreements == 0 and got.points > 0.9 * R.size * Ks.size


def test_check_classification_exact_matches_the_notebook_loop() -> None:
    R, G3 = _grid()
    R, G3 = R[::3, ::3], G3[::3, ::3]
    Kr = 10 ** np.random.default_rng(11).uniform(-2, 2, R.shape)
    cl = M.classify(PL, np.ones_like(R), R, G3)
    plx = Plant(*(Fraction(float(getattr(PL, f))) for f in ("J1", "J2", "sigma", "beta", "tau")))
    n = bad = 0
    for i in np.ndindex(R.shape):
        Km, Kp = cl.K_minus[i], cl.K_plus[i]
        iv = _iv(LABELS[int(cl.code[i])], Km, Kp)
        Ks = [float(Kr[i])] + [e * f for e in (Km, Kp) if np.isfinite(e) for f in (0.999, 1.001)]
        g = (Fraction(1), Fraction(float(R[i])), Fraction(float(G3[i])))
        for K in Ks:
            n += 1
            bad += any(lo < K < hi for lo, hi in iv) != is_hurwitz(
                M.characteristic_coefficients(plx, *g, Fraction(K)))
    assert M.check_classification_exact(PL, 1.0, R, G3, Kr) == (n, bad) == (n, 0)
    with pytest.raises(ValueError, match="K_samples"):
        M.check_classification_exact(PL, 1.0, R, G3, [1.0])


def test_rhp_count_changes_matches_the_loop() -> None:
    Kg = np.geomspace(1e-4, 1e4, 120)
    for g2 in (0.5, 2.05, -1.0):
        for Ks in (Kg, -Kg):
            n = [count_rhp_roots(M.characteristic_coefficients(PL, 1.0, g2, 0.1, float(K)))
                 for K in Ks]
            want = sum(a != b for a, b in zip(n[:-1], n[1:], strict=True))
            assert M.rhp_count_changes(PL, 1.0, g2, 0.1, Ks) == want
    with pytest.raises(ValueError, match="K"):
        M.rhp_count_changes(PL, 1.0, 1.0, 0.1, [[1.0]])


def test_atlas_table_rejects_bad_ranges() -> None:
    with pytest.raises(ValueError, match="gamma3_max"):
        M.atlas_table(PL, 1.0, 0.5)
    with pytest.raises(ValueError, match="gamma3_min"):
        M.atlas_table(PL, 0.0, 1.0)
    with pytest.raises(TypeError, match="n"):
        M.atlas_table(PL, n=10.0)
    with pytest.raises(ValueError, match="n"):
        M.atlas_table(PL, n=1)
