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
