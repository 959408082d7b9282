"""rootstab_lib.chapters.ch1_root_trajectories: the chapter-1 widget frames.

Tested at their slider extremes and singular settings (zero on a pole, the degenerate zero at
−3, ρ exactly at a crossing); bad input raises ValueError/TypeError naming the argument, and
``safe_compute`` turns it into a message.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.chapters import ch1_root_trajectories as ch1
from rootstab_lib.papers import bendrikov1971 as B
from rootstab_lib.poly import is_hurwitz
from rootstab_lib.rootlocus import RootLocus
from rootstab_lib.viz import Frame, safe_compute


# ------------------------------------------------------------------------------ widget 1
def test_family31_frame_closed_forms_match_library() -> None:
    for z in (-8.0, -5.0, -4.0, -3.5):
        fr = ch1.family31_frame(z)
        rl = RootLocus([1, 3, 2, 0], [1, -Fraction(z)])
        pts = [pt for pt in rl.critical_points() if pt.omega > 0]
        assert fr.data["omega_k"] == pytest.approx(pts[0].omega, rel=1e-12)
        assert fr.data["rho_k"] == pytest.approx(pts[0].rho, rel=1e-12)
        assert fr.data["a_star"] == pytest.approx(rl.asymptotes().centre, rel=1e-12)
        assert [iv.upper_float for iv in fr.data["intervals"]] == pytest.approx([pts[0].rho])


@given(st.floats(-50.0, -3.001))
def test_family31_frame_property(z: float) -> None:
    """ρ_k = −6/(3+z) is the exact upper stability bound (exact Routh just inside/outside)."""
    fr = ch1.family31_frame(z)
    zq = Fraction(z).limit_denominator(10**6)
    rk = Fraction(-6) / (3 + zq)
    inside, outside = rk * Fraction(999, 1000), rk * Fraction(1001, 1000)
    assert is_hurwitz([1, 3, 2 + inside, -inside * zq])
    assert not is_hurwitz([1, 3, 2 + outside, -outside * zq])
    assert fr.data["rho_k"] == pytest.approx(float(rk), rel=1e-9)


def test_family31_frame_slider_extremes_and_singular_points() -> None:
    lo, hi = ch1.family31_frame(-8.0), ch1.family31_frame(0.0)
    assert lo.data["rho_k"] == pytest.approx(1.2) and lo.traces
    # z = 0: the zero sits on the pole at the origin — a root fixed at 0, never stable
    assert hi.data["omega_k"] is None and hi.data["intervals"] == []
    assert "zero on the pole" in hi.message
    # z = −3: T degenerates to a constant; stable for every ρ > 0
    d = ch1.family31_frame(-3.0)
    assert d.data["omega_k"] is None and "degenerate" in d.message
    assert [(iv.lower_float, iv.upper_float) for iv in d.data["intervals"]] == [(0.0, math.inf)]
    # zero on the poles −1, −2
    for z in (-1.0, -2.0):
        assert "zero on the pole" in ch1.family31_frame(z).message
    # just either side of −3: the crossing runs off to infinity
    assert ch1.family31_frame(-3.001).data["rho_k"] > 5000
    assert ch1.family31_frame(-2.999).data["omega_k"] is None


def test_family31_frame_bad_input() -> None:
    with pytest.raises(ValueError, match="z"):
        ch1.family31_frame(1.0)
    with pytest.raises(ValueError, match="z"):
        ch1.family31_frame(float("nan"))
    with pytest.raises(TypeError, match="z"):
        ch1.family31_frame("a")  # type: ignore[arg-type]
    fr = safe_compute(ch1.family31_frame, z=0.5)
    assert isinstance(fr, Frame) and fr.message.startswith("⚠") and "z" in fr.message


# ------------------------------------------------------------------------------ widget 2
@pytest.mark.parametrize(("system", "rho", "rhp", "axis"), [
    ("ex32", -1.0, 1, 0), ("ex32", 0.0, 1, 0), ("ex32", 0.05, 1, 0), ("ex32", 0.12, 3, 0),
    ("ex32", 1.0, 2, 0), ("ex32", 2.5, 0, 0), ("ex32", 6.0, 0, 0),
    ("ex32", 0.1, 1, 2), ("ex32", 34 / 15, 0, 2), ("ex32", 13 / 85, 2, 1),
    ("ex41", -100.0, 1, 0), ("ex41", 0.0, 1, 1), ("ex41", 50.0, 2, 0), ("ex41", 120.0, 2, 0),
    ("ex41", 500.0, 0, 0), ("ex41", 1300.0, 2, 0), ("ex41", 3000.0, 2, 0),
])
def test_rho_slider_frame_counts(system: str, rho: float, rhp: int, axis: int) -> None:
    fr = ch1.rho_slider_frame(system, rho)
    assert (fr.data["rhp"], fr.data["axis"]) == (rhp, axis)
    # cross-check with a brute-force eigenvalue count away from the boundary
    if axis == 0:
        assert int(np.sum(fr.data["roots"].real > 0)) == rhp
    if rhp == 0 and axis == 0:
        assert "stable" in fr.message and "unstable" not in fr.message.split(".")[0]
    if axis and not rhp:
        assert "boundary" in fr.message


def test_rho_slider_frame_bad_input() -> None:
    with pytest.raises(ValueError, match="system"):
        ch1.rho_slider_frame("ex12_0", 1.0)
    with pytest.raises(ValueError, match="rho"):
        ch1.rho_slider_frame("ex32", float("inf"))
    with pytest.raises(TypeError, match="rho"):
        ch1.rho_slider_frame("ex32", None)  # type: ignore[arg-type]
    assert safe_compute(ch1.rho_slider_frame, system="ex32", rho=float("nan")).message.startswith(
        "⚠")


# ------------------------------------------------------------------------------ widget 3
@pytest.mark.parametrize("key", sorted(B.PRINTED_ROWS))
def test_table_checker_frame_every_class(key: tuple[int, int]) -> None:
    fr = ch1.table_checker_frame(f"{key[0]};{key[1]}")
    assert fr.data["derived_ok"]
    wrong_coeffs = {(5, 3), (6, 1), (7, 1)}
    assert fr.data["printed_ok"] is (key not in wrong_coeffs)
    if key in {(4, 4), (5, 2)}:
        assert fr.data["rho_ok"] == [True, False]
    if key == (7, 1):
        assert fr.data["rho_ok"] == [False, True]


def test_table_checker_frame_user_coefficients() -> None:
    fr = ch1.table_checker_frame("3;1", "1, 3, 2, 0", "1, 5")  # case д)
    assert [w for w, _, _ in fr.data["derived"]] == pytest.approx([math.sqrt(5)])
    assert fr.data["printed_ok"] and fr.data["derived_ok"]
    fr = ch1.table_checker_frame("3;1", "1, 3, 2, 0", "1, 3")  # case г): no crossing at all
    assert fr.data["printed"] == [] and fr.data["derived"] == []
    # empty strings select the default system of the class
    assert ch1.table_checker_frame("5;3", "", " ").data == ch1.table_checker_frame("5;3").data


@pytest.mark.parametrize(("kw", "exc", "word"), [
    ({"cls": "9;0"}, ValueError, "cls"), ({"cls": "x"}, ValueError, "cls"),
    ({"cls": 53}, TypeError, "cls"), ({"cls": "3;1", "phi": "1, a", "psi": "1, 2"},
                                      ValueError, "phi"),
    ({"cls": "3;1", "phi": "1, 2", "psi": "1, 2"}, ValueError, "phi"),
    ({"cls": "3;1", "phi": "0, 1, 2, 3", "psi": "1, 2"}, ValueError, "phi"),
])
def test_table_checker_frame_bad_input(kw, exc, word) -> None:
    with pytest.raises(exc, match=word):
        ch1.table_checker_frame(**kw)
    if exc is ValueError:
        assert safe_compute(ch1.table_checker_frame, **kw).message.startswith("⚠")


def test_widget_frames_are_json_clean() -> None:
    """Frames feed plotly: no NaN/inf in the traces (they become None)."""
    import json

    for fr in (ch1.family31_frame(-5.0), ch1.rho_slider_frame("ex41", 500.0),
               ch1.table_checker_frame("6;1")):
        json.dumps(fr.traces, allow_nan=False)


# ------------------------------------------------------------------------------ the five [3;1]
@pytest.mark.parametrize("case", list(ch1.CASES31))
def test_cases31_frame_matches_library(case: str) -> None:
    """Each of а)–д): centre, crossings and stable set are the library's, the message says so."""
    from rootstab_lib.models import bendrikov1971 as M

    fr = ch1.cases31_frame(case)
    rl = M.root_locus(ch1.CASES31[case])
    assert fr.data["a_star"] == rl.asymptotes().centre
    assert fr.data["crossings"] == [(pt.omega, pt.rho) for pt in rl.critical_points()
                                    if pt.omega > 0]
    assert fr.data["intervals"] == rl.stability_intervals()
    assert fr.message.startswith(M.SYSTEMS[ch1.CASES31[case]].label)
    assert "−0" not in fr.message


def test_cases31_frame_bad_input() -> None:
    with pytest.raises(ValueError, match="case"):
        ch1.cases31_frame("a")   # Latin a, not the Cyrillic а
    assert safe_compute(ch1.cases31_frame, case="е").message.startswith("⚠")


def test_family31_frame_no_negative_zero() -> None:
    """z = −3 puts the centre at the origin: the message says a* = 0, never "−0"."""
    fr = ch1.family31_frame(-3.0)
    assert fr.data["a_star"] == 0.0 and math.copysign(1.0, fr.data["a_star"]) == 1.0
    assert "a* = −(3+z)/2 = 0;" in fr.message and "−0" not in fr.message


def test_table_checker_frame_nothing_to_test() -> None:
    """No crossing at ω > 0 (case б)): no ρ_k formula can be tested — the message says so
    instead of calling every formula right."""
    fr = ch1.table_checker_frame("3;1", "1, 5, 6, 0", "1, 1")
    assert fr.data["derived"] == [] and fr.data["rho_ok"] == []
    assert "nothing to test" in fr.message and "right" not in fr.message


@pytest.mark.parametrize("system", sorted(ch1.RHO_SLIDER))
def test_rho_slider_ranges_hold_every_critical_rho(system: str) -> None:
    """Per-system slider: every critical ρ lies strictly inside it, and the range is at most
    twice the span of the critical ρ plus the margin (not −1 … 3000 for every system)."""
    from rootstab_lib.models import bendrikov1971 as M

    lo, hi, step, init = ch1.RHO_SLIDER[system]
    rhos = [pt.rho for pt in M.root_locus(system).critical_points()]
    assert lo < min(rhos) and max(rhos) < hi and lo <= init <= hi and 0 < step < (hi - lo) / 100
    assert hi - lo <= 2 * (max(rhos) - min(rhos)) + 2
    for rho in (lo, hi):   # the slider extremes compute
        assert ch1.rho_slider_frame(system, rho).traces


def test_cases31_frames_are_json_clean() -> None:
    import json

    for case in ch1.CASES31:
        json.dumps(ch1.cases31_frame(case).traces, allow_nan=False)
