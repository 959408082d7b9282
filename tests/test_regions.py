"""rootstab_lib.regions: D-decomposition boundaries, region counts, batched tests, K sets.

Independent routes: exact Routh counts (``rootstab_lib.poly.count_rhp_roots``) at
rational points, ``numpy.roots``, and RootLocus's exact stability intervals.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.poly import count_rhp_roots, is_hurwitz
from rootstab_lib.poly import count_rhp_roots_batch as rhp_count_batch
from rootstab_lib.poly import is_hurwitz_batch as hurwitz_batch
from rootstab_lib.regions import (
    DDecomposition,
    Line,
    hurwitz_scan,
    k_plane_curve,
    stable_parameter_set,
)
from rootstab_lib.rootlocus import RootLocus

VYSH = DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], names=("a", "b"))


def test_vyshnegradsky_hyperbola_and_regions() -> None:
    """s^3 + a s^2 + b s + 1: boundary ab = 1 (a = 1/w^2, b = w^2); stable iff a, b > 0, ab > 1."""
    w = np.geomspace(0.1, 10, 50)
    a, b = VYSH.complex_boundary(w)
    assert np.allclose(a, 1 / w**2) and np.allclose(b, w**2)
    assert VYSH.real_root_boundary() is None and VYSH.infinity_boundary() is None
    xs = np.linspace(-3, 3, 61)
    reg = VYSH.regions(xs, xs)
    X, Y = np.meshgrid(xs, xs)
    expect = (X > 0) & (Y > 0) & (X * Y > 1)
    off = np.abs(X * Y - 1) > 1e-9
    assert np.array_equal(reg.stable[off], expect[off])
    # exact counts at a few rational points agree with the batched count
    for xa, yb in [(2, 2), (Fraction(1, 2), Fraction(1, 2)), (-1, 1), (-2, -2), (3, Fraction(1, 5))]:
        assert int(VYSH.rhp_count(float(xa), float(yb))) == count_rhp_roots([1, xa, yb, 1])
    assert set(reg.region_count.values()) == {0, 2}


def test_crossing_gradient_points_to_more_rhp_roots() -> None:
    """Moving along the gradient from a boundary point adds two RHP roots (hatching rule)."""
    dd = DDecomposition([1, 2, 3, 0, 1], [0, 1, 0, 1, 0], [0, 0, 1, 0, 1])
    w = np.array([0.4, 0.9, 1.7, 3.0])
    x, y = dd.complex_boundary(w)
    g = dd.crossing_gradient(w)
    for i in range(w.size):
        if not np.isfinite(x[i]):
            continue
        u = g[i] / np.linalg.norm(g[i])
        h = 1e-5 * (1 + abs(x[i]) + abs(y[i]))
        plus = int(dd.rhp_count(x[i] + h * u[0], y[i] + h * u[1]))
        minus = int(dd.rhp_count(x[i] - h * u[0], y[i] - h * u[1]))
        assert plus - minus == 2


def test_real_root_and_infinity_lines() -> None:
    # F = (1 + y) s^2 + s + x: real root through 0 on x = 0, through infinity on y = -1
    dd = DDecomposition([1, 1, 0], [0, 0, 1], [1, 0, 0])
    assert dd.real_root_boundary() == Line(1.0, 0.0, 0.0)
    assert dd.infinity_boundary() == Line(0.0, 1.0, 1.0)
    assert int(dd.rhp_count(1.0, 0.0)) == 0 and int(dd.rhp_count(-1.0, 0.0)) == 1
    assert int(dd.rhp_count(1.0, -1.0)) == -1          # the degree drops: flagged
    assert float(Line(1.0, 2.0, 3.0).y(1.0)) == -2.0
    with pytest.raises(ValueError, match="vertical"):
        Line(1.0, 0.0, 0.0).y(1.0)


def test_singular_frequency_and_line() -> None:
    """F = (s^2 + 1)(s + 1) + x (s^2 + 1) + y s: at w = 1 the system (2) is singular and
    consistent; the line y = 0 is a boundary (F has the roots ±j for every x when y = 0)."""
    dd = DDecomposition([1, 1, 1, 1], [0, 1, 0, 1], [0, 0, 1, 0])
    assert dd.singular_frequencies() == pytest.approx([1.0])
    (w, ln), = dd.singular_lines()
    assert w == pytest.approx(1.0)
    assert ln.a == pytest.approx(0.0, abs=1e-12) and ln.c == pytest.approx(0.0, abs=1e-12)
    assert abs(ln.b) > 0
    assert np.isnan(dd.complex_boundary([1.0])[0][0])
    r = np.roots(dd.coefficients(0.7, 0.0))
    assert np.min(np.abs(r - 1j)) < 1e-9
    # an inconsistent singular frequency gives no line: F = s^2 + x s + y (s^2 + 1)
    dd2 = DDecomposition([1, 0, 0], [0, 1, 0], [1, 0, 1])
    assert dd2.singular_frequencies() == pytest.approx([1.0])
    assert dd2.singular_lines() == []


@pytest.mark.parametrize("args,exc,name", [
    (([], [1], [1, 0]), ValueError, "p0"),
    (([1, math.nan], [1], [1, 0]), ValueError, "p0"),
    (([1, 1], "ab", [1, 0]), TypeError, "px"),
    (([1, 1], [0, 0], [1, 0]), ValueError, "px"),
    (([1, 1], [1, 0], [2, 0]), ValueError, "py"),
    (([1, 1], [1, 0], [True, 0]), TypeError, "py"),
    (([1, 1], [1, 0], [0, 1, math.inf]), ValueError, "py"),
])
def test_bad_input(args: tuple, exc: type, name: str) -> None:
    with pytest.raises(exc, match=name):
        DDecomposition(*args)


def test_bad_input_methods() -> None:
    with pytest.raises(ValueError, match="omega"):
        VYSH.complex_boundary([0.0, 1.0])
    with pytest.raises(ValueError, match="omega"):
        VYSH.crossing_gradient([])
    with pytest.raises(ValueError, match="xs"):
        VYSH.regions([], [1.0])
    with pytest.raises(ValueError, match="C"):
        hurwitz_batch([1, 2, 3])
    with pytest.raises(ValueError, match="C"):
        rhp_count_batch([[1, math.nan]])
    with pytest.raises(ValueError, match="psi"):
        hurwitz_scan([1, 2], [1, 2, 3], [1.0])
    with pytest.raises(ValueError, match="lower"):
        stable_parameter_set([1, 3, 2, 0], [1, 5], lower=2, upper=1)
    with pytest.raises(TypeError, match="names"):
        DDecomposition([1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], names="ab")


@given(st.lists(st.integers(-6, 6), min_size=2, max_size=8).filter(lambda c: c[0] != 0))
def test_hurwitz_batch_matches_exact_routh(c: list[int]) -> None:
    assert bool(hurwitz_batch([c])[0]) == is_hurwitz(c)
    cnt = int(rhp_count_batch([c])[0])
    r = np.roots(c)
    if np.all(np.abs(r.real) > 1e-6 * (1 + np.abs(r))):        # no root near the axis
        assert cnt == count_rhp_roots(c)


@given(phi=st.lists(st.integers(0, 9), min_size=3, max_size=6).filter(lambda c: c[0] != 0),
       psi=st.lists(st.integers(-5, 9), min_size=1, max_size=3).filter(lambda c: c[0] != 0))
def test_stable_parameter_set_matches_scan(phi: list[int], psi: list[int]) -> None:
    """Exact intervals (RootLocus) vs the brute-force vectorised Routh scan over K."""
    ivs = stable_parameter_set(phi, psi)
    K = np.geomspace(1e-3, 1e3, 400)
    scan = hurwitz_scan(phi, psi, K)[0]
    inside = np.zeros(K.size, bool)
    near = np.zeros(K.size, bool)
    for lo, hi in ivs:
        inside |= (K > float(lo)) & (K < float(hi))
        for e in (lo, hi):
            if 0 < float(e) < math.inf:
                near |= np.abs(K / float(e) - 1) < 1e-6
    assert np.array_equal(scan[~near], inside[~near])


def test_stable_parameter_set_clips_to_positive_K() -> None:
    # p^3 + 6p^2 + 11p + 6 + K p: stable for K > -10 -> (0, inf) on K > 0
    assert stable_parameter_set([1, 6, 11, 6], [1, 0]) == [(0, math.inf)]
    full = RootLocus([1, 6, 11, 6], [1, 0]).stability_intervals()
    assert full[0].lower == -10


def test_hurwitz_scan_shapes_and_stack() -> None:
    phi = np.array([[1, 3, 2, 0], [1, 3, 2, 0]], float)
    psi = np.array([[1, 5], [1, 3]], float)
    out = hurwitz_scan(phi, psi, [1.0, 4.0])
    assert out.tolist() == [[True, False], [True, True]]


def test_d_decomposition_of_a_cubic_family_at_fixed_K() -> None:
    """(x, y) plane of s^3 + 2 s^2 + x s + y: complex boundary y = 2x, real-root line y = 0."""
    dd = DDecomposition([1, 2, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1])
    x, y = dd.complex_boundary([0.5, 1.0, 3.0])
    assert np.allclose(y, 2 * x) and np.allclose(x, [0.25, 1.0, 9.0])
    assert dd.real_root_boundary() == Line(0.0, 1.0, 0.0)
    reg = dd.regions(np.linspace(-1, 3, 41), np.linspace(-1, 5, 41))
    X, Y = np.meshgrid(np.linspace(-1, 3, 41), np.linspace(-1, 5, 41))
    ok = (np.abs(Y) > 1e-9) & (np.abs(Y - 2 * X) > 1e-9)
    assert np.array_equal(reg.stable[ok], ((Y > 0) & (Y < 2 * X))[ok])


# ---------------------------------------------------------------------- faces and hatching
def _far_from_walls(wall: np.ndarray, d: float) -> np.ndarray:
    from scipy import ndimage

    return ndimage.distance_transform_edt(~wall) >= d if wall.any() else np.ones_like(wall)


@given(p0=st.lists(st.integers(-4, 4), min_size=4, max_size=4),
       px=st.lists(st.integers(-3, 3), min_size=4, max_size=4),
       py=st.lists(st.integers(-3, 3), min_size=4, max_size=4))
def test_face_labels_match_pixel_counts(p0: list[int], px: list[int], py: list[int]) -> None:
    """One count per face (from the boundaries) = the root count at every pixel of the face
    (an independent, per-pixel route), away from the walls; families of degree 3."""
    p0 = [1, *p0]                                  # monic: the degree never drops
    px, py = [0, *px], [0, *py]
    M = np.array([px, py], float)
    if not np.any(px) or not np.any(py) or np.linalg.matrix_rank(M) < 2:
        return
    dd = DDecomposition(p0, px, py)
    if not np.any(dd.determinant(np.linspace(0.3, 3.0, 7))):
        with pytest.raises(ValueError, match="px, py"):
            dd.faces(np.linspace(-3, 3, 41), np.linspace(-3, 3, 41))
        return
    xs = np.linspace(-3, 3, 41)
    ys = np.linspace(-2.5, 3.5, 41)
    f = dd.faces(xs, ys)
    X, Y = np.meshgrid(xs, ys)
    pix = dd.rhp_count(X, Y)
    far = _far_from_walls(f.wall, 2.0)
    assert np.array_equal(f.count[far], pix[far])
    assert set(np.unique(f.label[~f.wall])) == set(f.face_count)
    for k, (x, y) in f.face_point.items():
        assert int(dd.rhp_count(x, y)) == f.face_count[k]


def test_faces_of_vyshnegradsky_and_hatch_sides() -> None:
    """xy = 1 splits the quadrant into two faces (0 and 2 RHP roots); the hatch vectors of the
    complex boundary point to the side with two more RHP roots, at every sampled point."""
    xs = np.linspace(0.1, 3, 60)
    f = VYSH.faces(xs, xs)
    assert sorted(f.face_count.values()) == [0, 2]
    (cb,) = f.boundaries
    ok = np.isfinite(cb.x) & (cb.x > 0.2) & (cb.x < 2.9) & (cb.y > 0.2) & (cb.y < 2.9)
    h = cb.hatch[ok] / np.linalg.norm(cb.hatch[ok], axis=1)[:, None]
    step = 0.02
    plus = VYSH.rhp_count(cb.x[ok] + step * h[:, 0], cb.y[ok] + step * h[:, 1])
    minus = VYSH.rhp_count(cb.x[ok] - step * h[:, 0], cb.y[ok] - step * h[:, 1])
    assert ok.sum() > 50 and np.all(plus - minus == 2)


def test_hatch_of_real_and_infinity_lines() -> None:
    """s² + (1 + y)s + x: the real-root line x = 0 is hatched towards x < 0 (one root in the
    RHP there); x s² + (1 + y)s + 1: the infinity line x = 0 towards x < 0 (the large root
    ≈ −(1 + y)/x > 0)."""
    dd = DDecomposition([1, 1, 0], [0, 0, 1], [0, 1, 0])
    real = [c for c in dd.boundaries((-1, 1), (-0.5, 1), resolution=20) if c.kind == "real"][0]
    assert real.roots_crossing == 1 and np.all(real.hatch[:, 0] < 0)
    inf = DDecomposition([0, 1, 1], [1, 0, 0], [0, 1, 0])
    line = [c for c in inf.boundaries((-1, 1), (0.5, 1), resolution=20)
            if c.kind == "infinity"][0]
    assert np.all(line.hatch[:, 0] < 0)


def test_frequency_range_contains_the_boundary_in_the_window() -> None:
    lo, hi = VYSH.frequency_range((0.5, 2.0), (0.5, 2.0))
    assert lo <= 1 / math.sqrt(2) and hi >= math.sqrt(2)          # x = 1/ω², y = ω²


@given(phi=st.lists(st.integers(1, 9), min_size=4, max_size=6),
       psi=st.lists(st.integers(-5, 9), min_size=2, max_size=3).filter(lambda c: c[0] != 0))
def test_k_plane_crossings_are_the_critical_values(phi: list[int], psi: list[int]) -> None:
    """The real-axis crossings of K(jω) = −Φ(jω)/Ψ(jω) put a root of Φ + KΨ at jω, and they
    are the critical points of the root locus (exact, RootLocus) on the imaginary axis."""
    if np.polymul(phi, psi[::-1]).size and not np.any(
            np.polymul([c * 1j ** (len(phi) - 1 - i) for i, c in enumerate(phi)],
                       np.conj([c * 1j ** (len(psi) - 1 - i) for i, c in enumerate(psi)])).imag):
        with pytest.raises(ValueError, match="phi, psi"):
            k_plane_curve(phi, psi)
        return
    c = k_plane_curve(phi, psi)
    for w, K in c.crossings:
        F = np.polyadd(np.array(phi, float), K * np.array(psi, float))
        assert abs(np.polyval(F, 1j * w)) <= 1e-7 * np.polyval(np.abs(F), max(w, 1.0))
    rl = RootLocus(phi, psi)
    crit = sorted(float(cp.rho) for cp in rl.critical_points(exact=False) if cp.omega > 0)
    mine = sorted(K for w, K in c.crossings if w > 0)
    assert len(crit) == len(mine) and np.allclose(crit, mine, rtol=1e-6, atol=1e-9)



def test_bad_input_of_the_face_methods() -> None:
    for call, name in ((lambda: VYSH.faces([0, 1, 2], [0, 1, 2, 3]), "xs"),
                       (lambda: VYSH.faces([0, 1, 2, 3], [0, 1, 3, 2]), "ys"),
                       (lambda: VYSH.boundaries((1, 0), (0, 1)), "xlim"),
                       (lambda: VYSH.boundaries((0, 1), (0, math.nan)), "ylim"),
                       (lambda: VYSH.boundaries((0, 1), (0, 1), resolution=2), "resolution"),
                       (lambda: VYSH.boundaries((0, 1), (0, 1), omega=(-1, 1)), "omega"),
                       (lambda: VYSH.frequency_range("ab", (0, 1)), "xlim")):
        with pytest.raises((ValueError, TypeError), match=name):
            call()
