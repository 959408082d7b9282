"""rootstab_lib.models.bendrikov1971 and rootstab_lib.checks.bendrikov1971: data, row checks
and counter-examples (the widget callbacks: tests/test_chapters_ch1_root_trajectories.py).

The chapter's widget frames are tested in tests/test_chapters_ch1_root_trajectories.py.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.checks import bendrikov1971 as C
from rootstab_lib.models import bendrikov1971 as M
from rootstab_lib.papers import bendrikov1971 as B
from rootstab_lib.rootlocus import critical_frequency_coefficients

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
    with pytest.raises(ValueError, match="^key: unknown example system"):
        M.system("nope")
    with pytest.raises(TypeError, match="^key: must be a string"):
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
        C.printed_ci(3, 1, -1)
    with pytest.raises(TypeError, match="^i: "):  # a wrong type is a TypeError (validation.integer)
        M.corrected_ci(3, 1, 1.5)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="^i: "):
        M.corrected_ci(3, 1, -1)


def test_jomega_parts_against_library_ratios() -> None:
    """The sympy re/im split equals the library's U/V ratios (two independent routes)."""
    from rootstab_lib.rootlocus import critical_parameter_ratios

    for n, m in [(3, 1), (4, 4), (7, 2), (6, 0)]:
        u_phi, v_phi, u_psi, v_psi = M.jomega_parts(n, m)
        r1, r2 = critical_parameter_ratios(n, m)
        assert sp.cancel(r1 - u_phi / u_psi) == 0
        if m >= 1:
            assert sp.cancel(r2 - v_phi / v_psi) == 0


def _jomega_parts_old_route(n: int, m: int) -> tuple[sp.Expr, ...]:
    """The former route of ``jomega_parts``: re/im of Φ(jω), ``cancel(Im/ω)``, ``ω² → x``."""
    a, b = M.coefficient_symbols(n, m)
    w = sp.Symbol("omega", real=True)
    ar = [sp.Symbol(s.name, real=True) for s in a]
    br = [sp.Symbol(s.name, real=True) for s in b]
    back = {**dict(zip(ar, a, strict=True)), **dict(zip(br, b, strict=True))}
    out = []
    for c in (ar, br):
        val = sp.expand(sum(ci * (sp.I * w) ** (len(c) - 1 - k) for k, ci in enumerate(c)))
        u = sp.expand(sp.re(val)).subs(w ** 2, M.X)
        v = sp.expand(sp.cancel(sp.im(val) / w)).subs(w ** 2, M.X)
        out += [sp.expand(u.subs(back)), sp.expand(v.subs(back))]
    return tuple(out)


def test_jomega_parts_and_eliminant_degree_equal_the_former_expand_route() -> None:
    """The fast routes (coefficients of the even/odd powers of ω; Poly arithmetic for the
    eliminant U_Φ V_Ψ − U_Ψ V_Φ of eq. (8)) give the same expressions and degrees as the former
    re/im + cancel + subs and expand routes, on every class with n ≤ 6 (and two of Table 1's
    largest, [12; 0] and [9; 7])."""
    classes = [(n, m) for n in range(1, 7) for m in range(n + 1)] + [(12, 0), (9, 7)]
    for n, m in classes:
        old = _jomega_parts_old_route(n, m)
        assert M.jomega_parts(n, m) == old, (n, m)
        t = sp.expand(old[0] * old[3] - old[2] * old[1])
        assert M.eliminant_degree(n, m) == (sp.Poly(t, M.X).degree() if t != 0 else -1), (n, m)


def test_check_row_detects_a_corrupted_entry(monkeypatch: pytest.MonkeyPatch) -> None:
    """Mutation test: flip one sign in a correct row of Table 3 / Table 2 and the check flags
    exactly that entry (so the 'all right' verdicts of Tables 1–3 are not vacuous)."""
    import dataclasses

    rows = dict(B.PRINTED_ROWS)
    r = rows[(4, 2)]
    rows[(4, 2)] = dataclasses.replace(r, coeffs=(r.coeffs[0], r.coeffs[1].replace("+ a3*b0",
                                                                                   "- a3*b0"),
                                                  r.coeffs[2]))
    r2 = rows[(3, 1)]
    rows[(3, 1)] = dataclasses.replace(r2, rho=(r2.rho[0], "(a2 + a0*w**2)/b0", r2.rho[2]))
    monkeypatch.setattr(B, "PRINTED_ROWS", rows)
    assert C.check_row(4, 2).wrong == ["B"]
    assert C.check_row(3, 1).wrong == ["−ρ_k (2)"]


def test_check_row_rejects_classes_not_in_tables() -> None:
    with pytest.raises(ValueError, match="Tables"):
        C.check_row(9, 0)


def test_evaluate_row_degree_mismatch() -> None:
    with pytest.raises(ValueError, match="phi, psi"):
        C.evaluate_row(5, 3, [1, 2, 3], [1, 2])


@given(st.integers(1, 8).flatmap(lambda n: st.tuples(st.just(n), st.integers(0, n))))
def test_corrected_ci_property(nm: tuple[int, int]) -> None:
    """Random class: the corrected eq. (9) reproduces the library's eliminant."""
    n, m = nm
    for i, c in enumerate(critical_frequency_coefficients(n, m)):
        assert sp.expand(M.corrected_ci(n, m, i) - c) == 0


_CORRECT_ROWS = [k for k in B.PRINTED_ROWS if k not in {(5, 3), (6, 1), (7, 1)}]


@given(st.sampled_from(_CORRECT_ROWS), st.integers(0, 10**6))
def test_correct_rows_give_genuine_crossings(key: tuple[int, int], seed: int) -> None:
    """On random integer systems every positive root of a *correct* printed row is a real
    crossing (a root of F at jω to 1e-7) — the property the misprinted rows lack."""
    n, m = key
    rng = np.random.default_rng(seed)
    phi = [1] + [int(v) for v in rng.integers(-5, 6, n)]
    psi = [int(rng.choice([-3, -2, -1, 1, 2, 3]))] + [int(v) for v in rng.integers(-5, 6, m)]
    res = C.false_crossings(n, m, phi, psi)
    for w, _rho, d in res.checks:
        ps = np.polyval(np.array(psi, float), 1j * w)
        if abs(ps) < 1e-6 * max(1.0, w) ** m:  # Ψ(jω) ≈ 0: no finite ρ
            continue
        assert d < 1e-6, (phi, psi, w, d)
    if m == 0:
        return
    # the printed roots are the derived roots (same polynomial up to the row factor)
    assert len(res.printed_x) == len(res.derived_x)
    for a, b in zip(res.printed_x, res.derived_x, strict=True):
        assert a == pytest.approx(b, rel=1e-6, abs=1e-9)
