"""Tests of rootstab_lib.viz.style and rootstab_lib.viz.figures: the book style and the
root-locus figure."""

from __future__ import annotations

import math
import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from rootstab_lib.rootlocus import RootLocus  # noqa: E402
from rootstab_lib.viz import (  # noqa: E402
    COLORS,
    STYLE,
    root_locus_figure,
    root_locus_gains,
    use_style,
)

PHI_12 = [1]
for _k in range(12):
    PHI_12 = [c + _k * d for c, d in zip(PHI_12 + [0], [0] + PHI_12, strict=True)]


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _scatter_points(ax) -> set[tuple[float, float]]:
    sc = [c for c in ax.collections if c.get_label() == "critical points"]
    assert len(sc) == 1
    return {(round(float(x), 12), round(float(y), 12)) for x, y in sc[0].get_offsets()}


def test_use_style_sets_rcparams() -> None:
    use_style()
    assert plt.rcParams["axes.grid"] is True
    assert plt.rcParams["figure.figsize"] == list(STYLE["figure.figsize"])


def test_root_locus_figure_case_d_annotations_equal_critical_points() -> None:
    """Bendrikov 1971 case д): the annotated points are exactly ``critical_points()``."""
    rl = RootLocus([1, 3, 2, 0], [1, 5])
    fig, ax = root_locus_figure(rl, n_points=60)
    pts = rl.critical_points()
    assert ax.rootstab_critical_points == pts
    expected = {(0.0, round(s * pt.omega, 12)) for pt in pts for s in (1, -1)}
    assert _scatter_points(ax) == expected
    texts = [t.get_text() for t in ax.texts]
    for pt in pts:
        assert f"ω={pt.omega:.4g}\nρ={pt.rho:.4g}" in texts
    # branches: n solid lines in the first colour (ρ > 0), n dashed in the second (ρ < 0)
    solid = [ln for ln in ax.lines if ln.get_linestyle() == "-" and ln.get_color() == COLORS[0]
             and len(ln.get_xdata()) > 2]
    dashed = [ln for ln in ax.lines if ln.get_linestyle() == "--" and ln.get_color() == COLORS[1]
              and len(ln.get_xdata()) > 2]
    assert len(solid) == 3 and len(dashed) == 3
    # a branch passes through the crossing ±j√5 (the gains include ρ_k = 3)
    ys = np.concatenate([ln.get_ydata() for ln in solid])
    xs = np.concatenate([ln.get_xdata() for ln in solid])
    assert np.min(np.hypot(xs, ys - math.sqrt(5))) < 1e-9
    # asymptotes from the centre a* = 1: vertical for ρ > 0
    asy = [ln for ln in ax.lines if ln.get_linewidth() == pytest.approx(0.6)]
    assert len(asy) == 4 and all(ln.get_xdata()[0] == 1.0 for ln in asy)
    assert fig is ax.figure


def test_root_locus_figure_12_0_table_annotation() -> None:
    """[12; 0]: six critical points, listed in a table whose values equal critical_points()."""
    rl = RootLocus(PHI_12, [1])
    _fig, ax = root_locus_figure(rl, n_points=80)
    pts = rl.critical_points()
    assert ax.rootstab_critical_points == pts
    table = next(t.get_text() for t in ax.texts if t.get_text().startswith("critical points"))
    rows = table.splitlines()[1:]
    assert len(rows) == len(pts) == 6
    for row, pt in zip(rows, pts, strict=True):
        w, r = map(float, re.findall(r"=([-+0-9.e]+)", row))
        assert w == pytest.approx(pt.omega, rel=5e-4, abs=1e-12)
        assert r == pytest.approx(pt.rho, rel=5e-4, abs=1e-12)


def test_root_locus_figure_on_given_axes_and_degenerate_family() -> None:
    fig, ax0 = plt.subplots()
    fig2, ax = root_locus_figure(RootLocus([1, 0, 1], [1]), ax=ax0, n_points=20)  # T ≡ 0
    assert ax is ax0 and fig2 is fig
    assert ax.rootstab_critical_points == []
    _, ax = root_locus_figure(RootLocus([1, -1], [1, 1]), n_points=20, annotate=False,
                              asymptotes=False, xlim=(-3, 3), ylim=(-1, 1), title="x")
    assert ax.get_xlim() == (-3, 3) and ax.get_title() == "x"
    assert not any(t.get_text().startswith("ω=") for t in ax.texts)


def test_root_locus_gains() -> None:
    rl = RootLocus([1, 3, 2, 0], [1, 5])
    g = root_locus_gains(rl, n_points=50)
    assert g[0] == 0 and 3.0 in g and g[-1] == pytest.approx(30.0)
    assert np.all(np.diff(g) > 0)
    g = root_locus_gains(rl, rho_max=2.0, n_points=10)
    assert g[-1] == 2.0 and 3.0 not in g
    # no nonzero critical ρ: scale from the coefficients
    g = root_locus_gains(RootLocus([1, 2, 0], [1, 0]), n_points=10)
    assert g[-1] == pytest.approx(20.0)


@pytest.mark.parametrize(
    ("kwargs", "exc", "name"),
    [
        ({"rho_max": -1.0}, ValueError, "rho_max"),
        ({"rho_max": float("nan")}, ValueError, "rho_max"),
        ({"rho_max": "big"}, TypeError, "rho_max"),
        ({"n_points": 1}, ValueError, "n_points"),
        ({"n_points": 2.5}, TypeError, "n_points"),
        ({"xlim": (1, 0)}, ValueError, "xlim"),
        ({"ylim": (0, float("inf"))}, ValueError, "ylim"),
    ],
)
def test_root_locus_figure_bad_input(kwargs, exc, name) -> None:
    with pytest.raises(exc, match=name):
        root_locus_figure(RootLocus([1, 3, 2, 0], [1, 5]), **kwargs)


def test_root_locus_figure_bad_family() -> None:
    with pytest.raises(TypeError, match="rl"):
        root_locus_figure([1, 2, 3])
    with pytest.raises(TypeError, match="rl"):
        root_locus_gains(None)
