"""rootstab_lib.chapters.ch2_manipulator: the chapter-2 widget frames (Borovoy 1990).

Tested at their slider extremes and at the singular gains (γ1 = 0, γ2 on l1, l2, l5, l8);
K8 of Fig. 3 is checked against the critical points of ``RootLocus``.
"""

from __future__ import annotations

import numpy as np
import pytest

from rootstab_lib.chapters import ch2_manipulator as ch2
from rootstab_lib.models import manipulator as M
from rootstab_lib.models.manipulator import (
    ManipulatorParams,
    Plant,
    phi_psi,
    slopes,
    thresholds,
)
from rootstab_lib.rootlocus import RootLocus
from rootstab_lib.viz import Frame, safe_compute


# ------------------------------------------------------------------ widgets
@pytest.mark.parametrize("g3", [1e-3, 0.05, 0.25, 0.5, 2.0, 10.0, 100.0])
@pytest.mark.parametrize("j,s", [(0.05, 0.05), (0.5, 1.0), (0.95, 20.0)])
def test_stability_map_frame_extremes(g3: float, j: float, s: float) -> None:
    fr = ch2.stability_map_frame(g3, j, s)
    assert isinstance(fr, Frame) and fr.traces
    assert fr.data["kinds"][0] == "all" and fr.data["kinds"][-1] == "none"


def test_stability_map_frame_bad_input_gives_message() -> None:
    fr = safe_compute(ch2.stability_map_frame, gamma3=0.0)
    assert fr.message.startswith("⚠") and "gamma3" in fr.message
    assert "j2_over_j1" in safe_compute(ch2.stability_map_frame, gamma3=1.0,
                                        j2_over_j1=1.0).message
    assert "sigma_tau" in safe_compute(ch2.stability_map_frame, gamma3=1.0,
                                       sigma_tau_over_j1=0.0).message


# for J2/J1 = 0.5, sigma tau/J1 = 1: L1 = 0.25, L2 = 0.5, L3 = 2 (singular gamma3 values)
@pytest.mark.parametrize("g3", [1e-3, 0.25, 0.5, 1.0, 2.0, 50.0])
def test_fig3_frame_extremes_and_singular(g3: float) -> None:
    fr = ch2.fig3_frame(g3, 0.5, 1.0)
    assert isinstance(fr, Frame) and len(fr.traces) == 8
    Kp = np.asarray(fr.data["K_plus"])
    assert np.any(np.isfinite(Kp))
    assert "gamma3" in safe_compute(ch2.fig3_frame, gamma3=-1.0).message
    # K8 (K+ = K- on l8, eq. (5.5)) is the common rho of two critical points of RootLocus
    pl = Plant.dimensionless(0.5, 1.0)
    s = slopes(pl, g3)
    phi, psi = phi_psi(pl, 1.0, float(s.l8), g3)
    crit = [pt for pt in RootLocus(phi, psi, exact=False).critical_points() if pt.omega > 0]
    assert len(crit) == 2 and crit[0].omega != pytest.approx(crit[1].omega)
    for pt in crit:
        assert pt.rho == pytest.approx(fr.data["K8"], rel=1e-9)
    raw = ch2.fig3_frame(g3, 0.5, 1.0, normalised=False)
    assert raw.layout["yaxis"]["title"] == "K"


def test_root_locus_frame_crossings_on_axis() -> None:
    p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    # choose gains with a "two" stable set: gamma3 < L1, r between l5 and l2
    pl = p.plant()
    g3 = float(thresholds(pl).L1) / 2
    s = slopes(pl, g3)
    r = 0.5 * (s.l5 + s.l2)
    g1 = 2.0
    k1, k2, k3 = M.gammas_to_gains(p, g1, r * g1, g3)
    fr = ch2.root_locus_frame(p, k1, k2, k3)
    assert len(fr.data["intervals"]) == 2
    assert "∪" in fr.message
    for bad, name in (({"kappa3": 0.0}, "kappa3"), ({"kappa1": 0.0}, "kappa1")):
        kw = {**dict(params=p, kappa1=k1, kappa2=k2, kappa3=k3), **bad}
        assert name in safe_compute(ch2.root_locus_frame, **kw).message


def test_root_locus_frame_singular_gains() -> None:
    """gamma1 = 0 (kappa2 = -sigma/(beta k)), gamma2 on l1 and on l2, extreme kappa3."""
    p = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1)
    pl = p.plant()
    k2_zero = -float(p.sigma) / (float(p.beta) * p.k)
    fr = ch2.root_locus_frame(p, 1.0, k2_zero, 0.1)
    assert fr.data["intervals"] == [] and "∅" in fr.message
    for g3 in (0.02, 0.1, 3.0):
        s = slopes(pl, g3)
        for key in ("l1", "l2", "l5", "l8"):
            k1, k2, k3 = M.gammas_to_gains(p, 1.0, float(getattr(s, key)), g3)
            fr = safe_compute(ch2.root_locus_frame, params=p, kappa1=k1, kappa2=k2, kappa3=k3)
            assert fr.traces and not fr.message.startswith("⚠")
    fr = ch2.root_locus_frame(p, -1.0, 0.5, 0.1)            # kappa1 < 0: gamma2 < 0, unstable
    assert fr.data["intervals"] == []


# ------------------------------------------------------------------ the mechanism drawn
def _schematic(**kw: float):
    base = dict(M=3.0, m=1.0, J=0.5, rho=1.0, theta=1.0, c1=1.0, c2=1.0, tau=1.0, k=1.0)
    base.update(kw)
    return ManipulatorParams(**base), ch2.mechanism_schematic(ManipulatorParams(**base))


def _patch(fig, gid: str):
    (pa,) = [p for p in fig.axes[0].patches if p.get_gid() == gid]
    return pa


def test_mechanism_schematic_labels_the_symbols_of_eqs_1_1_and_1_2() -> None:
    from matplotlib.figure import Figure

    p, fig = _schematic()
    assert isinstance(fig, Figure)
    gids = {pa.get_gid() for pa in fig.axes[0].patches} - {None}
    assert gids == {"rod", "effector", "rotor", "gear", "motor", "amplifier"}
    text = " ".join(t.get_text() for t in fig.axes[0].texts)
    for sym in ("$M$", "$m$", "$J$", r"\rho", "$F$", r"\theta", r"\nu", r"\varepsilon",
                "c_1", "c_2", r"\tau", "$k$", r"\kappa_1", r"\kappa_2", r"\kappa_3", "$u$",
                r"\varphi", "J_1", "J_2"):
        assert sym in text, sym
    for name in ("M", "m", "J", "rho", "theta", "c1", "c2", "tau", "k"):
        assert f"{getattr(p, name):.3g}" in text, name     # the numbers beside their symbols
    assert f"{float(p.J1):.3g}" in text and f"{float(p.J2):.3g}" in text


def test_mechanism_schematic_is_drawn_from_the_parameters() -> None:
    p, fig = _schematic(M=3.0, m=1.0)
    rod, eff = _patch(fig, "rod"), _patch(fig, "effector")
    ratio = rod.get_width() * rod.get_height() / (eff.get_width() * eff.get_height())
    assert ratio == pytest.approx(p.M / p.m, rel=1e-12)          # block areas ~ M : m
    p2, fig2 = _schematic(J=2.0)
    r1, r2 = _patch(fig, "rotor").get_radius(), _patch(fig2, "rotor").get_radius()
    assert (r2 / r1) ** 2 == pytest.approx((p2.J / p2.J1) / (p.J / p.J1), rel=1e-12)
    # a heavier end effector moves the feedback line and the effector, not the rod's origin
    _, fig3 = _schematic(M=1.0, m=3.0)
    assert _patch(fig3, "rod").get_x() == rod.get_x()
    assert _patch(fig3, "effector").get_width() > eff.get_width()


@pytest.mark.parametrize("kw", [dict(), dict(M=5.0, m=1.0, J=1e-5, rho=1e-3, theta=20.0,
                                              c1=0.05, c2=2.5e-3, tau=1e-3, k=5.0),
                                dict(M=1.0, m=2.0, J=1.0), dict(M=1e3, m=1e-3, J=1e-9)])
def test_mechanism_schematic_labels_do_not_overlap_and_stay_on_the_page(kw: dict) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    _, fig = _schematic(**kw)
    FigureCanvasAgg(fig)
    r = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in fig.axes[0].texts]
    page = fig.bbox
    for b in boxes:
        assert page.x0 <= b.x0 and b.x1 <= page.x1 and page.y0 <= b.y0 and b.y1 <= page.y1
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), (a, b)


def test_mechanism_schematic_draws_on_a_given_axes_and_rejects_bad_params() -> None:
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.add_subplot()
    p, _ = _schematic()
    assert ch2.mechanism_schematic(p, ax=ax) is fig and ax.texts
    with pytest.raises(TypeError, match="params"):
        ch2.mechanism_schematic(p.plant())
    with pytest.raises(TypeError, match="params"):
        ch2.mechanism_schematic({"M": 1.0})


# ------------------------------------------------------------------ D-decomposition
def test_d_decomposition_faces_agree_with_the_analytic_stable_sets() -> None:
    """At K = 1, γ3 = 0.1 (teaching plant) the faces' counts (one per face) agree with the
    analytic classification (K in the stable set of (γ1, γ2)) at every cell off the walls."""
    pl = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1).plant()
    f = ch2.d_decomposition(pl, 0.1, 1.0, (0.01, 3.0), (0.01, 7.0), n=60)
    X, Y = np.meshgrid(f.xs, f.ys)
    inK = M.classify(pl, X, Y, 0.1).contains(1.0)
    assert np.array_equal(f.stable[~f.wall], inK[~f.wall])
    assert sorted(set(f.face_count.values())) == [0, 2, 4]
    assert {c.kind for c in f.boundaries} >= {"complex"}


def test_k_plane_crossings_are_K_plus_and_K_minus() -> None:
    """The real-axis crossings of K(iω) = −Φ5/Ψ3 are exactly K± of (3.2) (and K = 0 at ω = 0)."""
    from rootstab_lib.regions import k_plane_curve

    pl = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1).plant()
    s = slopes(pl, 0.1)
    for g2 in (0.5 * (float(s.l5) + float(s.l2)), 0.5 * (float(s.l2) + float(s.l1)),
               1.1 * float(s.l8)):
        phi, psi = phi_psi(pl, 1.0, g2, 0.1)
        kc = k_plane_curve([float(v) for v in phi], [float(v) for v in psi])
        c = M.crossings(pl, 1.0, g2, 0.1)
        got = sorted(k for w, k in kc.crossings if w > 0)
        assert np.allclose(got, sorted([float(c.K_plus), float(c.K_minus)]), rtol=1e-9)
        assert [k for w, k in kc.crossings if w == 0] == [0.0]
    ax = ch2.k_plane_figure(pl, 1.0, 0.5 * (float(s.l5) + float(s.l2)), 0.1)
    assert sorted(t.get_text().split(" ")[0] for t in ax.texts) == ["K₊", "K₋"]


def test_draw_d_decomposition_labels_each_large_face_once() -> None:
    pl = ManipulatorParams(M=1, m=2, J=1, rho=1, theta=1, c1=1, c2=1, tau=1, k=1).plant()
    f = ch2.d_decomposition(pl, 0.1, 1.0, (0.01, 3.0), (0.01, 7.0), n=40)
    ax = ch2.draw_d_decomposition(f)
    assert sorted(t.get_text() for t in ax.texts) == ["0", "2", "4"]
    with pytest.raises(TypeError, match="faces"):
        ch2.draw_d_decomposition(None)


def test_stability_map_message_names_the_top_of_the_all_K_wedge() -> None:
    """Below L1 the all-K wedge ends at l5; for L1 < γ3 < L3 it reaches l2 (below L2) or l1
    (above L2), above l5 — the message must say so, not "below l5"."""
    th = thresholds(Plant.dimensionless(0.5, 1.0))
    L1, L2, L3 = float(th.L1), float(th.L2), float(th.L3)
    for g3, name in ((0.5 * L1, "l5"), (0.5 * (L1 + L2), "l2"), (0.5 * (L2 + L3), "l1")):
        msg = ch2.stability_map_frame(g3, 0.5, 1.0).message
        assert f"below γ2 = {name}γ1" in msg, msg
