"""rootstab_lib.models.bendrikov1971: data, row checks, counter-examples and widget callbacks.

Widget callbacks are tested at their slider extremes and singular settings (zero on a pole,
the degenerate zero at −3, ρ exactly at a crossing); bad input raises ValueError/TypeError
naming the argument, and ``safe_compute`` turns it into a message.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from rootstab_lib.models import bendrikov1971 as M
from rootstab_lib.poly import is_hurwitz
from rootstab_lib.rootlocus import RootLocus, critical_frequency_coefficients
from rootstab_lib.widgets import Frame, safe_compute

# ------------------------------------------------------------------------------ data


def test_systems_have_the_paper_classes() -> None:
    classes = {k: s.cls for k, s in M.SYSTEMS.items()}
    assert classes == {"ex31a": (3, 1), "ex31b": (3, 1), "ex31c": (3, 1), "ex31d": (3, 1),
                       "ex31e": (3, 1), "ex12_0": (12, 0), "ex41": (4, 1), "ex32": (3, 2)}
    # the [12;0] Φ is p(p+1)…(p+11): roots 0…−11 exactly
    phi = np.array([float(c) for c in M.SYSTEMS["ex12_0"].phi])
    assert np.allclose(np.sort(np.roots(phi).real), -np.arange(11, -1, -1), atol=1e-6)
    assert "\\rho" in M.SYSTEMS["ex32"].latex()


def test_system_lookup_errors() -> None:
    with pytest.raises(ValueError, match="system"):
        M.system("nope")
    with pytest.raises(TypeError, match="system"):
        M.system(3)  # type: ignore[arg-type]


@pytest.mark.parametrize(("n", "m", "exc", "word"), [
    (2, 3, ValueError, "m"), (0, 0, ValueError, "n"), (3, -1, ValueError, "m"),
    (2.0, 1, TypeError, "n"), (True, 0, TypeError, "n"),
])
def test_class_validation(n, m, exc, word) -> None:
    with pytest.raises(exc, match=word):
        M.coefficient_symbols(n, m)


def test_printed_ci_index_validation() -> None:
    with pytest.raises(ValueError, match="i"):
        M.printed_ci(3, 1, -1)
    with pytest.raises(ValueError, match="i"):
        M.corrected_ci(3, 1, 1.5)  # type: ignore[arg-type]


def test_jomega_parts_against_library_ratios() -> None:
    """The sympy re/im split equals the library's U/V ratios (two independent routes)."""
    from rootstab_lib.rootlocus import critical_parameter_ratios

    for n, m in [(3, 1), (4, 4), (7, 2), (6, 0)]:
        u_phi, v_phi, u_psi, v_psi = M.jomega_parts(n, m)
        r1, r2 = critical_parameter_ratios(n, m)
        assert sp.cancel(r1 - u_phi / u_psi) == 0
        if m >= 1:
            assert sp.cancel(r2 - v_phi / v_psi) == 0


def test_check_row_detects_a_corrupted_entry(monkeypatch: pytest.MonkeyPatch) -> None:
    """Mutation test: flip one sign in a correct row of Table 3 / Table 2 and the check flags
    exactly that entry (so the 'all right' verdicts of Tables 1–3 are not vacuous)."""
    import dataclasses

    rows = dict(M.PRINTED_ROWS)
    r = rows[(4, 2)]
    rows[(4, 2)] = dataclasses.replace(r, coeffs=(r.coeffs[0], r.coeffs[1].replace("+ a3*b0",
                                                                                   "- a3*b0"),
                                                  r.coeffs[2]))
    r2 = rows[(3, 1)]
    rows[(3, 1)] = dataclasses.replace(r2, rho=(r2.rho[0], "(a2 + a0*w**2)/b0", r2.rho[2]))
    monkeypatch.setattr(M, "PRINTED_ROWS", rows)
    assert M.check_row(4, 2).wrong == ["B"]
    assert M.check_row(3, 1).wrong == ["−ρ_k (2)"]


def test_check_row_rejects_classes_not_in_tables() -> None:
    with pytest.raises(ValueError, match="Tables"):
        M.check_row(9, 0)


def test_evaluate_row_degree_mismatch() -> None:
    with pytest.raises(ValueError, match="phi, psi"):
        M.evaluate_row(5, 3, [1, 2, 3], [1, 2])


@settings(max_examples=25, deadline=None)
@given(st.integers(1, 8).flatmap(lambda n: st.tuples(st.just(n), st.integers(0, n))))
def test_corrected_ci_property(nm: tuple[int, int]) -> None:
    """Random class: the corrected eq. (9) reproduces the library's eliminant."""
    n, m = nm
    for i, c in enumerate(critical_frequency_coefficients(n, m)):
        assert sp.expand(M.corrected_ci(n, m, i) - c) == 0


_CORRECT_ROWS = [k for k in M.PRINTED_ROWS if k not in {(5, 3), (6, 1), (7, 1)}]


@settings(max_examples=30, deadline=None, derandomize=True)
@given(st.sampled_from(_CORRECT_ROWS), st.integers(0, 10**6))
def test_correct_rows_give_genuine_crossings(key: tuple[int, int], seed: int) -> None:
    """On random integer systems every positive root of a *correct* printed row is a real
    crossing (a root of F at jω to 1e-7) — the property the misprinted rows lack."""
    n, m = key
    rng = np.random.default_rng(seed)
    phi = [1] + [int(v) for v in rng.integers(-5, 6, n)]
    psi = [int(rng.choice([-3, -2, -1, 1, 2, 3]))] + [int(v) for v in rng.integers(-5, 6, m)]
    res = M.false_crossings(n, m, phi, psi)
    for w, _rho, d in res["checks"]:
        ps = np.polyval(np.array(psi, float), 1j * w)
        if abs(ps) < 1e-6 * max(1.0, w) ** m:  # Ψ(jω) ≈ 0: no finite ρ
            continue
        assert d < 1e-6, (phi, psi, w, d)
    if m == 0:
        return
    # the printed roots are the derived roots (same polynomial up to the row factor)
    assert len(res["printed_x"]) == len(res["derived_x"])
    for a, b in zip(res["printed_x"], res["derived_x"], strict=True):
        assert a == pytest.approx(b, rel=1e-6, abs=1e-9)


# ------------------------------------------------------------------------------ widget 1
def test_family31_frame_closed_forms_match_library() -> None:
    for z in (-8.0, -5.0, -4.0, -3.5):
        fr = M.family31_frame(z)
        rl = RootLocus([1, 3, 2, 0], [1, -Fraction(z)])
        pts = [pt for pt in rl.critical_points() if pt.omega > 0]
        assert fr.data["omega_k"] == pytest.approx(pts[0].omega, rel=1e-12)
        assert fr.data["rho_k"] == pytest.approx(pts[0].rho, rel=1e-12)
        assert fr.data["a_star"] == pytest.approx(rl.asymptotes().centre, rel=1e-12)
        assert [iv.upper_float for iv in fr.data["intervals"]] == pytest.approx([pts[0].rho])


@settings(max_examples=25, deadline=None)
@given(st.floats(-50.0, -3.001))
def test_family31_frame_property(z: float) -> None:
    """ρ_k = −6/(3+z) is the exact upper stability bound (exact Routh just inside/outside)."""
    fr = M.family31_frame(z)
    zq = Fraction(z).limit_denominator(10**6)
    rk = Fraction(-6) / (3 + zq)
    inside, outside = rk * Fraction(999, 1000), rk * Fraction(1001, 1000)
    assert is_hurwitz([1, 3, 2 + inside, -inside * zq])
    assert not is_hurwitz([1, 3, 2 + outside, -outside * zq])
    assert fr.data["rho_k"] == pytest.approx(float(rk), rel=1e-9)


def test_family31_frame_slider_extremes_and_singular_points() -> None:
    lo, hi = M.family31_frame(-8.0), M.family31_frame(0.0)
    assert lo.data["rho_k"] == pytest.approx(1.2) and lo.traces
    # z = 0: the zero sits on the pole at the origin — a root fixed at 0, never stable
    assert hi.data["omega_k"] is None and hi.data["intervals"] == []
    assert "zero on the pole" in hi.message
    # z = −3: T degenerates to a constant; stable for every ρ > 0
    d = M.family31_frame(-3.0)
    assert d.data["omega_k"] is None and "degenerate" in d.message
    assert [(iv.lower_float, iv.upper_float) for iv in d.data["intervals"]] == [(0.0, math.inf)]
    # zero on the poles −1, −2
    for z in (-1.0, -2.0):
        assert "zero on the pole" in M.family31_frame(z).message
    # just either side of −3: the crossing runs off to infinity
    assert M.family31_frame(-3.001).data["rho_k"] > 5000
    assert M.family31_frame(-2.999).data["omega_k"] is None


def test_family31_frame_bad_input() -> None:
    with pytest.raises(ValueError, match="z"):
        M.family31_frame(1.0)
    with pytest.raises(ValueError, match="z"):
        M.family31_frame(float("nan"))
    with pytest.raises(TypeError, match="z"):
        M.family31_frame("a")  # type: ignore[arg-type]
    fr = safe_compute(M.family31_frame, z=0.5)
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
    fr = M.rho_slider_frame(system, rho)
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
        M.rho_slider_frame("ex12_0", 1.0)
    with pytest.raises(ValueError, match="rho"):
        M.rho_slider_frame("ex32", float("inf"))
    with pytest.raises(TypeError, match="rho"):
        M.rho_slider_frame("ex32", None)  # type: ignore[arg-type]
    assert safe_compute(M.rho_slider_frame, system="ex32", rho=float("nan")).message.startswith(
        "⚠")


# ------------------------------------------------------------------------------ widget 3
@pytest.mark.parametrize("key", sorted(M.PRINTED_ROWS))
def test_table_checker_frame_every_class(key: tuple[int, int]) -> None:
    fr = M.table_checker_frame(f"{key[0]};{key[1]}")
    assert fr.data["derived_ok"]
    wrong_coeffs = {(5, 3), (6, 1), (7, 1)}
    assert fr.data["printed_ok"] is (key not in wrong_coeffs)
    if key in {(4, 4), (5, 2)}:
        assert fr.data["rho_ok"] == [True, False]
    if key == (7, 1):
        assert fr.data["rho_ok"] == [False, True]


def test_table_checker_frame_user_coefficients() -> None:
    fr = M.table_checker_frame("3;1", "1, 3, 2, 0", "1, 5")  # case д)
    assert [w for w, _, _ in fr.data["derived"]] == pytest.approx([math.sqrt(5)])
    assert fr.data["printed_ok"] and fr.data["derived_ok"]
    fr = M.table_checker_frame("3;1", "1, 3, 2, 0", "1, 3")  # case г): no crossing at all
    assert fr.data["printed"] == [] and fr.data["derived"] == []
    # empty strings select the default system of the class
    assert M.table_checker_frame("5;3", "", " ").data == M.table_checker_frame("5;3").data


@pytest.mark.parametrize(("kw", "exc", "word"), [
    ({"cls": "9;0"}, ValueError, "cls"), ({"cls": "x"}, ValueError, "cls"),
    ({"cls": 53}, TypeError, "cls"), ({"cls": "3;1", "phi": "1, a", "psi": "1, 2"},
                                      ValueError, "phi"),
    ({"cls": "3;1", "phi": "1, 2", "psi": "1, 2"}, ValueError, "phi"),
    ({"cls": "3;1", "phi": "0, 1, 2, 3", "psi": "1, 2"}, ValueError, "phi"),
])
def test_table_checker_frame_bad_input(kw, exc, word) -> None:
    with pytest.raises(exc, match=word):
        M.table_checker_frame(**kw)
    if exc is ValueError:
        assert safe_compute(M.table_checker_frame, **kw).message.startswith("⚠")


def test_widget_frames_are_json_clean() -> None:
    """Frames feed plotly: no NaN/inf in the traces (they become None)."""
    import json

    for fr in (M.family31_frame(-5.0), M.rho_slider_frame("ex41", 500.0),
               M.table_checker_frame("6;1")):
        json.dumps(fr.traces, allow_nan=False)
