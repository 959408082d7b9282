"""rootstab_lib.chapters.ch4_three_mass: the chapter-4 widget frames and the oval curves.

The frames are tested over the whole range of t (including t0 and the ends of (0, 1/3)) and on
bad parameters; the oval curves independently check the algebraic optimum of
``models.three_mass`` (a brute-force scan of the traced oval).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rootstab_lib.chapters import ch4_three_mass as ch4
from rootstab_lib.models import three_mass as tm
from rootstab_lib.viz import safe_compute

# ----------------------------------------------------------------------------- widgets


@pytest.mark.parametrize("t", [0.0, 1e-9, 0.1, float(tm.threshold_t0()), 0.24, 0.3,
                               1 / 3 - 1e-6, 1 / 3 - 1e-12])
def test_t_widget_frame_extremes(t: float) -> None:
    fr = safe_compute(ch4.t_widget_frame, t=t)
    assert fr.message and not fr.message.startswith("⚠")
    assert fr.traces and fr.data["case"] in (1, 2)


@pytest.mark.parametrize("t", [1 / 3, 0.5, -0.01])
def test_t_widget_frame_outside_the_range_gives_a_message(t: float) -> None:
    fr = safe_compute(ch4.t_widget_frame, t=t)
    assert fr.message.startswith("⚠") and "t:" in fr.message


@pytest.mark.parametrize("params", [
    {}, {"k1": 30.0}, {"m3": 0.05}, {"m1": 20.0, "k3": 0.05}, {"k2": 0.05, "k3": 20.0},
])
def test_plant_widget_frame(params: dict) -> None:
    fr = safe_compute(ch4.plant_widget_frame, **params)
    assert not fr.message.startswith("⚠")
    assert fr.data["abscissa"] < 0 and fr.data["case"] in (1, 2)


@pytest.mark.parametrize("params", [{"m1": 0.0}, {"k2": -1.0}, {"m3": math.nan}])
def test_plant_widget_frame_bad_parameters_give_a_message(params: dict) -> None:
    fr = safe_compute(ch4.plant_widget_frame, **params)
    assert fr.message.startswith("⚠") and fr.traces == []


def test_oval_curves_fig2_fig3() -> None:
    for t in (0.0, 0.24):
        cur = ch4.oval_curves(t)
        assert cur.O and cur.g2 and cur.h1 and cur.g1
        fns = tm.oval_functions()
        pts = np.vstack(cur.O)
        vals = np.asarray(fns.O(pts[:, 0], pts[:, 1], t))
        assert np.max(np.abs(vals)) < 1e-2  # linear interpolation on a 240×240 grid
    with pytest.raises(ValueError, match="X_max"):
        ch4.oval_curves(0.1, X_max=-1)


@pytest.mark.parametrize("t", [0.02, 0.12, 0.19, 0.21, 0.24, 0.3])
def test_optimum_agrees_with_a_brute_force_scan_of_the_oval(t: float) -> None:
    """Independent route: trace O = 0 on a fine grid (contourpy), keep the admissible points
    (q > X, h1 > 0, g2 <= 0) and take the largest X; it must match the algebraic optimum to
    the grid's resolution (linear interpolation on a 1500² grid: ~1e-4 in X)."""
    o = tm.optimal_normalised(t)
    cur = ch4.oval_curves(t, X_max=0.16, q_max=0.6, n=1500)
    fns = tm.oval_functions()
    pts = np.vstack(cur.O)
    Xp, qp = pts[:, 0], pts[:, 1]
    ok = (qp > Xp) & (np.asarray(fns.h1(Xp, qp, t)) > 0) & (
        np.asarray(fns.g2(Xp, qp, t)) <= 0)
    assert ok.any()
    assert abs(Xp[ok].max() - o.X) < 2e-4


# ----------------------------------------------------------------------------- the schematic
def test_chain_schematic_labels_every_part() -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = ch4.chain_schematic()
    try:
        parts = ax.rootstab_parts
        assert set(parts) == {"base", "k1", "k2", "k3", "m1", "m2", "m3", "actuator", "sensor",
                              "controller"}
        drawn = {t.get_text() for t in ax.texts}
        assert set(parts.values()) <= drawn          # every part's label is on the figure
        assert "u_1" in parts["actuator"] and "x_3" in parts["sensor"]
        # the three masses left to right, each with a spring on its left
        xs = {name: next(t.get_position()[0] for t in ax.texts if t.get_text() == parts[name])
              for name in ("k1", "m1", "k2", "m2", "k3", "m3")}
        order = sorted(xs, key=xs.get)
        assert order == ["k1", "m1", "k2", "m2", "k3", "m3"]
    finally:
        plt.close(fig)


def test_chain_schematic_draws_on_given_axes_and_rejects_others() -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    try:
        assert ch4.chain_schematic(ax) == (fig, ax)
        with pytest.raises(TypeError, match="ax"):
            ch4.chain_schematic("not axes")
    finally:
        plt.close(fig)


# ----------------------------------------------------------------- the digits-kept widget
@pytest.mark.parametrize("digits", [1, 2, 4, 8, 16])
def test_digits_widget_frame_extremes(digits: int) -> None:
    fr = safe_compute(ch4.digits_widget_frame, digits=digits)
    assert fr.message and not fr.message.startswith("⚠")
    assert fr.data["abscissa"] > fr.data["ideal"]          # rounding never helps here
    assert len(fr.traces) == 6
    if digits == 1:
        assert fr.data["abscissa"] > 0 and "unstable" in fr.message


def test_digits_widget_frame_loss_shrinks_with_digits() -> None:
    losses = [ch4.digits_widget_frame(d).data["loss"] for d in (2, 4, 6, 8, 10)]
    assert all(a > b for a, b in zip(losses, losses[1:], strict=False))


@pytest.mark.parametrize("bad", [0, 17, -3])
def test_digits_widget_frame_rejects_bad_digits(bad: int) -> None:
    with pytest.raises(ValueError, match="digits"):
        ch4.digits_widget_frame(bad)
    assert safe_compute(ch4.digits_widget_frame, digits=bad).message.startswith("⚠")


# ----------------------------------------------------------------------- the oval figure
@pytest.mark.parametrize("t", [0.0, 0.24])
def test_oval_figure_marks_admissible_candidates_filled(t: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_rgba

    fig, ax, o = ch4.oval_figure(t)
    marks = [ln for ln in ax.lines if ln.get_marker() in ("o", "s") and len(ln.get_xdata())]
    assert len(marks) == len(o.candidates)
    for ln, c in zip(marks, o.candidates, strict=True):
        face = ln.get_markerfacecolor()
        filled = face != "none" and to_rgba(face)[3] > 0 and to_rgba(face)[:3] != (1, 1, 1)
        assert filled == c.feasible               # filled = admissible, open = not
    assert any(c.feasible for c in o.candidates) and any(not c.feasible for c in o.candidates)
    labels = ax.get_legend_handles_labels()[1]
    assert any("not admissible" in lab for lab in labels)
    plt.close(fig)


def test_digits_widget_frame_accepts_a_sliders_integral_float() -> None:
    assert ch4.digits_widget_frame(4.0).data == ch4.digits_widget_frame(4).data
