"""rootstab_lib.models.three_mass: plant, controller recovery, the optimum.

Tolerances: closed-loop coefficients are compared to 1e-12 relative (a handful of float
operations on O(1..1e4) numbers); poles are never compared at the quadruple pair (an m-fold
root of a double-precision polynomial is only defined to ~eps^(1/m) ≈ 1e-4), coefficients
are.  The direct minimiser may come within ~1e-3 of the optimum but, evaluated at its own
coefficients to 40 digits, must not go below it by more than 1e-6 (the ε^(1/4) effect of
rounding θ to double precision is ≲ 1e-4·|α| on the *exact* family only at the optimum,
which the minimiser does not reach).  The widget frames and the oval curves:
tests/test_chapters_ch4_three_mass.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.abscissa import abscissa
from rootstab_lib.models import three_mass as tm
from rootstab_lib.poly import spectral_abscissa_batch

pos = st.floats(0.05, 20.0, allow_nan=False, allow_infinity=False)
triple = st.tuples(pos, pos, pos)


# ------------------------------------------------------------------------------- the plant


def test_plant_parameters_unit_example() -> None:
    pl = tm.ThreeMassPlant([1, 1, 1], [1, 1, 1])
    assert pl.p == (1.0,) * 5 and pl.a == 5.0 and pl.b == 6.0 and pl.t == 0.24
    assert pl.gain == 1.0


@given(triple, triple)
def test_plant_denominator_matches_the_mass_spring_matrix(m: tuple, k: tuple) -> None:
    """D_ob(s) = det(s² I + N K) and N_ob = n1 n2 n3 k2 k3 (numerical route)."""
    pl = tm.ThreeMassPlant(m, k)
    n = 1 / np.array(m)
    K = np.array([[k[0] + k[1], -k[1], 0], [-k[1], k[1] + k[2], -k[2]], [0, -k[2], k[2]]])
    lam = np.linalg.eigvals(np.diag(n) @ K)  # s^2 = -lam
    assert np.allclose(np.poly(-lam), pl.denominator[::2], rtol=1e-9)
    assert math.isclose(pl.gain, n[0] * n[1] * n[2] * k[1] * k[2], rel_tol=1e-12)
    assert 0 < pl.t < 1 / 3
    assert np.all(lam.real > 0)


@given(triple, triple)
def test_from_p_inverts_eq3(m: tuple, k: tuple) -> None:
    pl = tm.ThreeMassPlant(m, k)
    back = tm.ThreeMassPlant.from_p(pl.p, pl.n[0])
    assert np.allclose(back.masses, pl.masses, rtol=1e-12)
    assert np.allclose(back.stiffnesses, pl.stiffnesses, rtol=1e-12)


def test_symbolic_plant_and_remark1() -> None:
    sym = tm.symbolic_plant()
    assert sp.simplify(sym.G13 - sym.G31) == 0
    m, k = sym.masses, sym.stiffnesses
    vals = {m[0]: 2, m[1]: 3, m[2]: 5, k[0]: 7, k[1]: 11, k[2]: 13}
    pl = tm.ThreeMassPlant([2, 3, 5], [7, 11, 13])
    s = sym.s
    G = sp.lambdify(s, sym.G13.subs(vals))
    for sv in (0.3j, 1 + 2j):
        assert complex(G(sv)) == pytest.approx(pl.gain / np.polyval(pl.denominator, sv))


def test_t_range_identity_is_zero() -> None:
    assert tm.t_range_identity() == 0


@pytest.mark.parametrize("bad, exc, word", [
    ([1, 1], ValueError, "exactly 3"),
    ([1, 1, 0], ValueError, "positive"),
    ([1, 1, -2], ValueError, "positive"),
    ([1, 1, math.nan], ValueError, "finite"),
    ([1, 1, math.inf], ValueError, "finite"),
    ("abc", TypeError, "sequence"),
    (5, TypeError, "sequence"),
    ([1, 1, "x"], TypeError, "real"),
    ([1, 1, True], TypeError, "real"),
])
def test_plant_rejects_bad_input(bad: object, exc: type, word: str) -> None:
    with pytest.raises(exc, match=f"masses: .*{word}|masses: {word}"):
        tm.ThreeMassPlant(bad, [1, 1, 1])  # type: ignore[arg-type]
    with pytest.raises(exc, match="stiffnesses"):
        tm.ThreeMassPlant([1, 1, 1], bad)  # type: ignore[arg-type]
    with pytest.raises(exc, match="masses"):
        tm.max_stability_degree(bad, [1, 1, 1])  # type: ignore[arg-type]


def test_closed_loop_and_recovery_reject_bad_input() -> None:
    pl = tm.ThreeMassPlant([1, 1, 1], [1, 1, 1])
    with pytest.raises(ValueError, match="controller_num"):
        pl.closed_loop([1, 2], [1, 0, 0, 0])
    with pytest.raises(ValueError, match="monic"):
        pl.closed_loop([1, 2, 3, 4], [2, 0, 0, 0])
    with pytest.raises(ValueError, match="finite"):
        pl.closed_loop([1, 2, 3, math.nan], [1, 0, 0, 0])
    with pytest.raises(ValueError, match="f:"):
        tm.recover_controller(pl, [1, 2, 3])
    with pytest.raises(ValueError, match="monic"):
        tm.recover_controller(pl, [2] + [0] * 9)
    with pytest.raises(ValueError, match="p, n1"):
        tm.ThreeMassPlant.from_p([1, 1, 1, 1, -1], 1.0)
    with pytest.raises(TypeError, match="plant"):
        tm.direct_minimisation("plant")  # type: ignore[arg-type]


@given(triple, triple, st.lists(st.floats(-50, 50), min_size=7, max_size=7))
def test_recover_controller_inverts_the_closed_loop(m: tuple, k: tuple, th: list) -> None:
    """Formulas (5) recover any controller from its closed loop, which obeys the links."""
    pl = tm.ThreeMassPlant(m, k)
    num, den = np.array(th[:4]), np.r_[1.0, th[4:]]
    f = pl.closed_loop(num, den)
    n2, d2 = tm.recover_controller(pl, f)
    scale = 1 + np.abs(f).max() / min(pl.gain, 1.0)
    assert np.allclose(n2, num, atol=1e-9 * scale)
    assert np.allclose(d2, den, atol=1e-9 * scale)
    r1, r2 = tm.links_residual(pl, f)
    assert abs(r1) < 1e-9 * (1 + np.abs(f).max()) and abs(r2) < 1e-9 * (1 + np.abs(f).max())
    fam = pl.family()
    assert np.allclose(fam.coeffs(np.r_[num, den[1:]]), f, rtol=1e-12, atol=1e-9)


# --------------------------------------------------------------------------- the optimum


def test_t0_to_ten_digits() -> None:
    assert f"{float(tm.threshold_t0()):.10f}" == "0.2012637171"
    with pytest.raises(ValueError, match="dps"):
        tm.threshold_t0(5)


@pytest.mark.parametrize("t", [0.0, 1e-6, 0.1, 0.2012, 0.2013, 0.24, 0.3, 1 / 3 - 1e-4])
def test_optimal_normalised_satisfies_links_6_and_constraints(t: float) -> None:
    o = tm.optimal_normalised(t)
    C = o.F[::-1]
    T = 1 - t
    assert abs(T - C[7] + C[5]) < 1e-12 and abs(T * C[8] - C[6] + C[4]) < 1e-12
    assert o.q > o.X > 0 and o.x < 0 and o.z <= o.x
    fns = tm.oval_functions()
    assert abs(float(fns.O(o.X, o.q, t))) < 1e-11
    assert float(fns.h1(o.X, o.q, t)) > 0


def test_optimal_abscissa_is_monotone_in_t_and_tends_to_zero() -> None:
    ts, xs, cases = tm.abscissa_curve(61)
    assert np.all(np.diff(xs) > 0)  # less stable as t grows
    assert xs[-1] > -0.02 and xs[0] < -0.32
    t0 = float(tm.threshold_t0())
    assert np.all(cases[ts <= t0] == 1) and np.all(cases[ts > t0] == 2)


@pytest.mark.parametrize("bad, exc", [(-0.1, ValueError), (1 / 3, ValueError),
                                      (math.nan, ValueError), ("0.2", TypeError)])
def test_optimal_normalised_rejects_bad_t(bad: object, exc: type) -> None:
    with pytest.raises(exc, match="t:"):
        tm.optimal_normalised(bad)  # type: ignore[arg-type]


@given(triple, triple)
def test_max_stability_degree_closed_loop_equals_returned_F(m: tuple, k: tuple) -> None:
    """Plant + returned controller = returned f (coefficients, not roots)."""
    r = tm.max_stability_degree(m, k)
    f = r.plant.closed_loop(r.controller_num, r.controller_den)
    assert np.allclose(f, r.closed_loop, rtol=1e-9, atol=1e-9 * np.abs(r.closed_loop).max())
    # and the returned poles generate the same polynomial (exact construction)
    ref = np.real(np.poly(r.poles))
    assert np.allclose(ref, r.closed_loop, rtol=1e-9, atol=1e-9 * np.abs(r.closed_loop).max())
    assert r.case == (1 if r.t <= float(tm.threshold_t0()) else 2)
    assert r.abscissa == pytest.approx(r.poles.real.max(), rel=1e-12)
    assert r.abscissa < 0
    assert r.controller_den[0] == 1.0 and r.controller_num.shape == (4,)


def test_local_perturbations_of_the_optimal_controller_do_not_improve_it() -> None:
    """α(θ* + δd) ≥ α(θ*) for 300 random directions d (|δd| = 1e-3 relative): perturbing
    a quadruple pair splits it by ~δ^(1/4) ≈ 0.18·scale, far above rounding errors."""
    pl = tm.ThreeMassPlant([1, 1, 1], [1, 1, 1])
    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    fam = pl.family()
    th = np.r_[r.controller_num, r.controller_den[1:]]
    rng = np.random.default_rng(0)
    D = rng.normal(size=(300, 7))
    D /= np.linalg.norm(D, axis=1, keepdims=True)
    vals = spectral_abscissa_batch(fam.coeffs(th + 1e-3 * np.abs(th).max() * D))
    assert np.all(vals > r.abscissa - 1e-6)


@pytest.mark.parametrize("m, k", [
    ([1, 1, 1], [1, 1, 1]),      # the paper's plant, t = 0.24 > t0
    ([1, 1, 1], [10, 1, 1]),     # t = 0.168 < t0 (case 1)
    ([2, 1, 0.5], [1, 3, 1]),    # t = 0.211 > t0 (case 2)
])
def test_direct_minimiser_never_beats_the_quadruple_pair(m: list, k: list) -> None:
    pl = tm.ThreeMassPlant(m, k)
    r = tm.max_stability_degree(m, k)
    res = tm.direct_minimisation(pl, n_starts=4, seed=1, maxiter=400)
    exact = float(abscissa(res.coeffs.tolist(), dps=40))
    assert exact >= r.abscissa - 1e-6
    assert res.abscissa <= 0.5 * r.abscissa  # and it does reach the neighbourhood


@given(triple, triple, st.integers(0, 1000))
def test_random_plants_direct_minimiser_never_beats(m: tuple, k: tuple, seed: int) -> None:
    # one short start per example (the profile sets how many plants): "never beats" must hold
    # for any run, and a short run is the cheapest way to try many plants
    pl = tm.ThreeMassPlant(m, k)
    r = tm.max_stability_degree(m, k)
    res = tm.direct_minimisation(pl, n_starts=1, seed=seed, maxiter=40)
    assert float(abscissa(res.coeffs.tolist(), dps=40)) >= r.abscissa - 1e-6


def test_candidates_and_derivation_consistency() -> None:
    d = tm.quadruple_pair_derivation()
    _, _, q, _, t, X = d.symbols
    # RB_spurious is where h1 = 0 on O = g2 = 0 (z infinite): at t = 0, X = 1/28, q = 2/7
    assert d.RB_spurious.subs({t: 0, X: sp.Rational(1, 28)}) == 0
    assert d.h1.subs({X: sp.Rational(1, 28), q: sp.Rational(2, 7)}) == 0
    assert d.O.subs({t: 0, X: sp.Rational(1, 28), q: sp.Rational(2, 7)}) == 0
    kinds = {c.kind for c in tm.candidates(0.15)}
    assert kinds == {"A", "B"}


def test_worked_example_procedure_other_plants() -> None:
    """The example's steps (case 2) agree with max_stability_degree on another case-2 plant
    and refuse a case-1 plant with a message naming the arguments."""
    ex = tm.worked_example([2, 1, 0.5], [1, 3, 1])
    r = tm.max_stability_degree([2, 1, 0.5], [1, 3, 1])
    assert r.case == 2
    assert np.allclose(ex.f, r.closed_loop, rtol=1e-10)
    assert np.allclose(ex.controller_num, r.controller_num, rtol=1e-8, atol=1e-10)
    with pytest.raises(ValueError, match="masses, stiffnesses"):
        tm.worked_example([1, 1, 1], [10, 1, 1])



# ------------------------------------------------------- the root-parameterised optimality check
#: max_stability_degree's ideal abscissa is accurate to ~1e-15 for t <= 0.3 and to ~1e-11
#: (S units) just below t = 1/3 - 1e-3 (refine_optimum); the root search's candidates have an
#: exact abscissa, so "never beats" is checked to this tolerance.
NEVER_BEATS_TOL = 1e-10

logpos = st.floats(-2.5, 2.5).map(lambda e: 10.0**e)
plants = st.one_of(
    st.tuples(st.tuples(logpos, logpos, logpos), st.tuples(logpos, logpos, logpos)),
    # masses = stiffnesses = (c, 1, 1/c): t from 0.24 (c = 1) to 0.3311 (c = 100)
    st.floats(1.0, 100.0).map(lambda c: ((c, 1.0, 1 / c), (c, 1.0, 1 / c))))


def test_root_search_reaches_the_paper_optimum_to_1e10() -> None:
    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    res = tm.root_search(r.t, n_starts=2)          # every structure, 2 starts each
    assert abs(res.abscissa * r.sqrt_a - r.abscissa) <= 1e-10
    assert res.structure == 3                      # three chosen pairs: the quadruple pair
    assert all(v >= res.abscissa - 1e-12 for v in res.by_structure.values())
    A, rhs = tm.links_constraints(r.t)
    assert np.allclose(A @ res.coeffs[1:], rhs, atol=1e-12)          # a closed loop
    assert np.allclose(res.coeffs, r.normalised.F, atol=1e-6)        # the same polynomial


@given(plants)
def test_root_search_never_beats_max_stability_degree(mk: tuple) -> None:
    """On plants with t in [1e-4, 0.33]: the root search (exact abscissae) never goes below
    the algebraic optimum, and for t <= 0.3 it reaches it (to 1e-9)."""
    from hypothesis import assume

    m, k = mk
    pl = tm.ThreeMassPlant(m, k)
    assume(1e-4 <= pl.t <= 0.33)
    r = tm.max_stability_degree(m, k)
    res = tm.root_search(pl.t, n_starts=2, structures=(3,))
    found = res.abscissa * r.sqrt_a
    assert found >= r.abscissa - NEVER_BEATS_TOL * r.sqrt_a
    if pl.t <= 0.3:
        assert found <= r.abscissa + 1e-9 * r.sqrt_a


@pytest.mark.parametrize("t", [1e-4, 0.1, 0.2, 0.3])
def test_root_search_every_structure_never_beats(t: float) -> None:
    """Structures with fewer complex pairs (k < 3) are searched as well: none beats the
    quadruple pair (Theorem 1, checked)."""
    res = tm.root_search(t, n_starts=2, seed=1)
    x = tm.optimal_normalised(t).x
    assert min(res.by_structure.values()) >= x - NEVER_BEATS_TOL
    assert res.abscissa <= x + 1e-9 and res.structure == 3


def test_root_search_is_sharper_than_the_coefficient_minimiser() -> None:
    """The naive baseline (BFGS over the 7 controller coefficients) stops short of the optimum
    on the paper's plant; the root search does not."""
    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    direct = tm.direct_minimisation(r.plant, n_starts=1, refine=1, seed=0, maxiter=150)
    short = float(abscissa(direct.coeffs.tolist(), dps=40)) - r.abscissa
    res = tm.root_search(r.t, n_starts=2, structures=(3,))
    assert short > 1e-4                             # the baseline stalls
    assert abs(res.abscissa * r.sqrt_a - r.abscissa) < 1e-3 * short


# ------------------------------------------------------- fragility, zeros and time responses
def test_paper_optimal_controller_is_non_minimum_phase() -> None:
    """The optimal controller of the paper's plant has a complex pair of zeros in Re s > 0
    (well conditioned: np.roots and 40-digit roots agree to 1e-10)."""
    import mpmath as mpm

    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    z = r.controller_zeros
    assert np.allclose(np.polyval(r.controller_num, z), 0, atol=1e-12)
    rhp = z[z.real > 0]
    assert rhp.size == 2 and np.all(np.abs(rhp.imag) > 0.5)         # a complex pair
    exact = sorted((complex(w) for w in mpm.polyroots(r.controller_num.tolist(), extraprec=100)),
                   key=lambda w: (w.real, w.imag))
    assert np.allclose(sorted(z, key=lambda w: (w.real, w.imag)), exact, atol=1e-10)
    assert np.all(r.controller_poles.real < 0)                      # the controller is stable


def test_rounded_controller_loses_stability_like_eps_to_the_quarter() -> None:
    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    losses = {d: tm.rounded_controller(r, d).loss for d in (4, 6, 8, 10, 12)}
    assert all(v > 0 for v in losses.values())
    slope = np.polyfit(list(losses), np.log10(list(losses.values())), 1)[0]
    assert -0.45 < slope < -0.15                                     # ~ -1/4 per digit
    full = tm.rounded_controller(r)
    assert 0 < full.loss < 0.025 and full.digits is None
    assert np.array_equal(full.controller_num, r.controller_num)
    assert np.allclose(full.closed_loop, r.closed_loop, rtol=1e-12, atol=1e-12)
    with pytest.raises(ValueError, match="digits"):
        tm.rounded_controller(r, 0)
    with pytest.raises(TypeError, match="result"):
        tm.rounded_controller(r.plant, 4)


def test_step_response_matches_python_control() -> None:
    import control

    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    ts = np.linspace(0, 40, 401)
    sr = tm.step_response(r.plant, r.controller_num, r.controller_den, ts)
    f = r.plant.closed_loop(r.controller_num, r.controller_den)
    ref = control.step_response(control.tf(r.plant.gain * r.controller_num, f), ts)
    assert np.allclose(sr.y, np.ravel(ref.outputs), atol=1e-8)
    ref_u = control.step_response(
        control.tf(np.polymul(r.plant.denominator, r.controller_num), f), ts)
    assert np.allclose(sr.u, np.ravel(ref_u.outputs), atol=1e-7)
    long = tm.step_response(r.plant, r.controller_num, r.controller_den, np.linspace(0, 150, 301))
    assert abs(long.y[-1] - long.final_value) < 1e-8
    assert sr.u[0] == pytest.approx(r.controller_num[0], rel=1e-9)  # u(0+) = b3 (feedthrough)
    with pytest.raises(ValueError, match="t"):
        tm.step_response(r.plant, r.controller_num, r.controller_den, [1.0, 2.0])


def test_cluster_radius_of_the_double_precision_quadruple_pair() -> None:
    """np.roots splits the paper's quadruple pair by ~eps^(1/4): between 1e-8 and 1e-3."""
    r = tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    rad = tm.cluster_radius(np.roots(r.closed_loop), r.poles[0], cluster=8)
    assert 1e-8 < rad <= 1e-3
    assert tm.cluster_radius(r.poles, r.poles[0], cluster=8) == 0.0      # the ideal poles
    assert tm.cluster_radius(r.poles, r.poles[0], cluster=9) > 0.1       # plus the ninth root
