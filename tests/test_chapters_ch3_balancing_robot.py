"""rootstab_lib.chapters.ch3_balancing_robot: the chapter-3 widget frames and the drawing.

The frames are tested at their slider extremes (5-fold pole, k4 = 0 scaling, γ = γ*, no
back-EMF) with independent checks (closed-loop placement, the corrected (5.14)); the drawing
against the geometry (1.1) of Golubev 2003.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rootstab_lib import placement
from rootstab_lib.chapters import ch3_balancing_robot as ch3
from rootstab_lib.models import balancing_robot as br
from rootstab_lib.viz import Frame, safe_compute

P = br.RobotParams()


# --- widgets ---------------------------------------------------------------------------------

@pytest.mark.parametrize("kw", [
    {"scale": 0.3, "spacing": 0.0}, {"scale": 3.0, "spacing": 0.5}, {"scale": 1.0},
    {"scale": 0.8, "spacing": 0.0, "k4_zero": True}, {"scale": 20.0, "spacing": 0.07,
                                                      "k4_zero": True},
])
def test_gains_frame_extremes(kw):
    fr = ch3.gains_frame(**kw)
    assert isinstance(fr, Frame) and fr.traces
    A, B = br.linear_model(P, "voltage")
    r = placement.closed_loop_check(A, B, -fr.data["gains"].reshape(1, 5), fr.data["poles"])
    assert r.poly_rel_err < 1e-6
    if kw.get("k4_zero"):
        assert abs(fr.data["gains"][3]) < 1e-8 * np.abs(fr.data["gains"]).max()


def test_gains_frame_singular_and_bad():
    assert safe_compute(ch3.gains_frame, scale=0.0).message.startswith("⚠ scale")
    assert safe_compute(ch3.gains_frame, scale=1.0, spacing=-1).message.startswith("⚠ spacing")
    fr = safe_compute(ch3.gains_frame, scale=1.0, k4_zero=True,
                      params=P.replace(l=0.1, a=0.1))
    assert "4.6" in fr.message


def test_gains_frame_reports_peak_voltage_only_for_recovering_runs():
    """Issue 13 item 6: a falling run's |V| grows without bound (1.5e5 V shown before); the
    demand per degree |k1| π/180 is reported for every design, the peak only if it recovers."""
    ok = ch3.gains_frame(1.0, 0.01, tilt_deg=0.1)          # §7 set 2 recovers from 0.1°
    falls = ch3.gains_frame(1.0, 0.01, tilt_deg=0.5)       # ... not from 0.5°
    assert ok.data["ok"] and not falls.data["ok"]
    assert ok.data["V_peak"] is not None and falls.data["V_peak"] is None
    assert "peak" in ok.message and "peak" not in falls.message and "FALLS" in falls.message
    for fr in (ok, falls):
        assert np.isclose(fr.data["demand"], abs(fr.data["gains"][0]) * math.pi / 180)
    k = br.voltage_gains(P, br.design_poles(1.0, 0.01))
    r = br.simulate(P, k, {"alpha": math.radians(0.1)}, 15.0, rtol=1e-6, atol=1e-8)
    assert np.isclose(ok.data["V_peak"], np.max(np.abs(r.V)))


def test_gains_frame_plots_the_run_relative_to_the_initial_tilt():
    fr = ch3.gains_frame(2.0, 0.01, tilt_deg=0.3)
    alpha, beta = (np.asarray(fr.traces[i]["y"]) for i in (2, 3))
    assert alpha[0] == pytest.approx(1.0) and beta[0] == 0.0
    assert fr.traces[3]["yaxis"] == "y3"
    # the fixed axis ranges of GAINS_LAYOUT hold the recovering runs of the static twin
    lo2, hi2 = ch3.GAINS_LAYOUT["yaxis2"]["range"]
    lo3, hi3 = ch3.GAINS_LAYOUT["yaxis3"]["range"]
    for s in (0.9, 1.0, 2.0, 5.0):
        f = ch3.gains_frame(s, 0.01)
        assert f.data["ok"]
        a, b = (np.asarray(f.traces[i]["y"]) for i in (2, 3))
        assert lo2 <= a.min() and a.max() <= hi2 and lo3 <= b.min() and b.max() <= hi3
    assert safe_compute(ch3.gains_frame, tilt_deg=0.0).message.startswith("⚠ tilt_deg")


def test_robustness_frame_matches_the_abscissa_and_the_k5_lesson():
    """Issue 13 item 3: set 2 fails with c2 or c1 off by 1 %, set 1 with l +1 % / J_m −1 %;
    set 2 keeps its c1 window exactly while c1 (k5 − c2/c1) keeps the sign of c1 k5 − c2 (the
    net flywheel feedback): its lower end is the relative error (k5 − c2/c1)/(c2/c1)."""
    for name, want in (("c2", (False, True)), ("c1", (False, True)), ("l", (True, False)),
                       ("m0", (False, False))):
        fr = ch3.robustness_frame(name, 1.0)
        assert tuple(a > 0 for a in fr.data["abscissa"]) == want, name
    fr = ch3.robustness_frame("J_m", -1.0)
    assert fr.data["abscissa"][0] > 0 and fr.data["abscissa"][1] < 0
    k2 = br.voltage_gains(P, (-1.0, -1.01, -1.02, -1.03, -1.04))
    lo, hi = ch3.robustness_frame("c1", 0.0).data["stable_pct"][1]
    e_net = (k2[4] - P.c2 / P.c1) / (P.c2 / P.c1)          # c1 (1 + e) k5 = c2  <=>  e = ...
    assert lo == pytest.approx(-100 * e_net / (1 + e_net), rel=1e-4)
    assert 0 < hi < 1
    # the drawn curve is parameter_error_abscissa
    fr = ch3.robustness_frame("c2", 0.5)
    assert [t["name"] for t in fr.traces[::2]] == ["set 1", "set 2"]
    curve = np.asarray(fr.traces[2]["y"])
    np.testing.assert_allclose(curve, br.parameter_error_abscissa(
        P, k2, "c2", np.asarray(fr.traces[2]["x"]) / 100), rtol=1e-6)   # traces keep 7 digits


def test_robustness_frame_bad():
    assert safe_compute(ch3.robustness_frame, name="u0").message.startswith("⚠ name")
    assert safe_compute(ch3.robustness_frame, error_pct=80.0).message.startswith("⚠ error_pct")


@pytest.mark.parametrize("j, gamma", [(1e-3, -10.0), (1e4, 1e3), (300.0, -300.0), (300.0, 0.0)])
def test_f_gamma_frame_extremes(j, gamma):
    fr = ch3.f_gamma_frame(j, gamma)
    assert fr.data["fmax"] > 1 and fr.traces
    if j == -gamma:
        assert "γ*" in fr.message and fr.data["f"] == 0


def test_f_gamma_frame_bad():
    assert safe_compute(ch3.f_gamma_frame, j=0.0).message.startswith("⚠ j")


@pytest.mark.parametrize("c2", [0.0, 0.76, 2.0])
def test_strip_frame_extremes(c2):
    fr = ch3.strip_frame(c2)
    assert fr.traces and fr.data["max_tilt"] > 0
    if c2 == 0.0:
        assert np.isclose(fr.data["max_tilt"], P.u0 / abs(fr.data["a_alpha"]))


def test_strip_frame_bad():
    assert safe_compute(ch3.strip_frame, c2=-1.0).message.startswith("⚠ c2")


# --- drawing ---------------------------------------------------------------------------------
@pytest.mark.parametrize("alpha, beta, phi", [(0.0, 0.0, 0.0), (0.3, -0.2, 1.0), (-0.5, 0.4, -2.0)])
def test_robot_drawing_follows_the_rolling_geometry(alpha, beta, phi):
    """Geometry (1.1): the board is tangent to the cylinder and the rod normal to the board;
    O' sits on the board at the rolled arc Rβ from the contact point; the rim mark turns with
    ψ = α − β about G = (−Rψ, R) (rolling on the floor)."""
    d = ch3.robot_drawing(P, alpha, beta, phi)
    assert isinstance(d, ch3.RobotDrawing)
    tng = np.array([math.cos(alpha), math.sin(alpha)])
    nrm = np.array([-math.sin(alpha), math.cos(alpha)])
    psi = alpha - beta
    assert np.allclose(d.G, [-P.R * psi, P.R], atol=1e-15)
    board = d.board[1] - d.board[0]
    assert np.isclose(np.linalg.norm(board), 0.6) and np.isclose(board @ nrm, 0.0, atol=1e-15)
    O, B = d.rod
    assert np.isclose(np.linalg.norm(B - O), P.l) and np.allclose((B - O) / P.l, nrm)
    contact = d.G + P.R * nrm                 # the board's line touches the cylinder here
    assert np.isclose((O - contact) @ tng, P.R * beta) and np.isclose((O - contact) @ nrm, 0.0,
                                                                       atol=1e-15)
    assert np.allclose(0.5 * (d.board[0] + d.board[1]), O)
    assert np.isclose(np.linalg.norm(d.mark - d.G), P.R) and np.isclose(d.R, P.R)
    assert np.isclose(d.wheel_r, math.sqrt(P.J_m / P.m))
    spoke = d.spoke[1] - d.spoke[0]
    assert np.allclose(d.spoke[0], B) and np.isclose(np.linalg.norm(spoke), d.wheel_r)
    th = alpha + phi
    assert np.allclose(spoke / d.wheel_r, [-math.sin(th), math.cos(th)])


def test_robot_drawing_bad_input():
    with pytest.raises(TypeError, match="params"):
        ch3.robot_drawing({"R": 0.1}, 0.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="alpha"):
        ch3.robot_drawing(P, math.nan, 0.0, 0.0)
    with pytest.raises(TypeError, match="phi"):
        ch3.robot_drawing(P, 0.0, 0.0, "0")
    assert ch3.robot_drawing(P, 0.0, 0.0, 0.0, wheel_radius=0.2).wheel_r == 0.2


# --- the schematic ---------------------------------------------------------------------------

def test_robot_schematic_labels_and_geometry():
    import matplotlib.pyplot as plt

    alpha, beta, phi = 0.25, 0.5, 1.0
    ax = ch3.robot_schematic(P, alpha, beta, phi)
    try:
        texts = {t.get_text(): np.asarray(t.xy, dtype=float) for t in ax.texts}
        inset = ax.child_axes[0]                  # the contact region, magnified
        it = {t.get_text(): np.asarray(t.xy, dtype=float) for t in inset.texts}
        every = set(texts) | set(it)
        for sym in ("α", "β", "φ", "O′", "B", "P", "G", "D", "E", "$R\\beta$"):
            assert sym in every, sym
        for words in ("board", "flywheel", "rod O′B", "cylinder", "$J_m$", "$m_0$", "$J_u$",
                      "$\\gamma$", "$M$", "$a$"):
            assert any(words in t for t in every), words
        d = ch3.robot_drawing(P, alpha, beta, phi)
        np.testing.assert_allclose(texts["B"], d.rod[1])
        # O' and P: the rolled arc R*beta along the board (geometry (1.1))
        np.testing.assert_allclose(np.linalg.norm(it["O′"] - it["P"]), P.R * beta, rtol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(it["P"] - d.G), P.R, rtol=1e-12)
        np.testing.assert_allclose(np.linalg.norm(texts["B"] - texts["O′"]), P.l, rtol=1e-12)
    finally:
        plt.close(ax.figure)


def test_robot_schematic_uses_the_params_and_given_axes():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    try:
        q = P.replace(l=0.6)
        assert ch3.robot_schematic(q, ax=ax) is ax
        pos = {t.get_text(): np.asarray(t.xy, dtype=float) for t in ax.texts}
        np.testing.assert_allclose(np.linalg.norm(pos["B"] - pos["O′"]), 0.6, rtol=1e-12)
    finally:
        plt.close(fig)


@pytest.mark.parametrize(("kw", "exc", "name"), [
    ({"params": "robot"}, TypeError, "params"), ({"alpha": float("nan")}, ValueError, "alpha"),
    ({"beta": "x"}, TypeError, "beta"), ({"phi": float("inf")}, ValueError, "phi"),
])
def test_robot_schematic_bad_input(kw, exc, name):
    with pytest.raises(exc, match=name):
        ch3.robot_schematic(**kw)
