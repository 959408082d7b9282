"""rootstab_lib.models.manipulator: parameters, the model, slopes, stable K sets.

The analytic classification (Borovoy 1990 §§3–9, completed) is checked against independent
routes: exact rational Hurwitz tests in K (``rootstab_lib.poly.is_hurwitz``), the exact
root-trajectory intervals of ``RootLocus``, the state matrix written from (1.1)–(1.2) and
brute-force eigenvalue scans.  The widget frames: tests/test_chapters_ch2_manipulator.py.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from rootstab_lib.models import manipulator as M
from rootstab_lib.models.manipulator import (
    LABELS,
    ManipulatorParams,
    Plant,
    characteristic_coefficients,
    classify,
    crossings,
    phi_psi,
    slopes,
    stable_K_intervals,
    thresholds,
)
from rootstab_lib.poly import is_hurwitz
from rootstab_lib.rootlocus import RootLocus

AXIS = dict(M=2.0, m=0.5, J=1e-5, rho=5e-4, theta=10.0, c1=0.025, c2=1.25e-3, tau=2e-3, k=10.0)


# ------------------------------------------------------------------ parameters, validation
def test_params_derived_constants() -> None:
    p = ManipulatorParams(**AXIS)
    assert p.J1 == pytest.approx(1e-5 + 0.25e-6 * 2.5)
    assert p.J2 == pytest.approx(1e-5 + 0.25e-6 * 2.0)
    assert p.sigma == pytest.approx(1.25e-3 + 0.25e-6 * 10)
    assert p.beta == pytest.approx(1.25e-5)
    pl = p.plant()
    assert (pl.J1, pl.J2, pl.sigma, pl.beta, pl.tau) == (p.J1, p.J2, p.sigma, p.beta, p.tau)


@pytest.mark.parametrize("name", ["M", "m", "J", "rho", "c1", "tau", "k"])
@pytest.mark.parametrize("bad,exc", [(0.0, ValueError), (-1.0, ValueError),
                                     (math.nan, ValueError), (math.inf, ValueError),
                                     ("1", TypeError), (True, TypeError), (None, TypeError)])
def test_params_reject_bad_values(name: str, bad: object, exc: type) -> None:
    kw = dict(AXIS, **{name: bad})
    with pytest.raises(exc, match=name):
        ManipulatorParams(**kw)


def test_params_allow_zero_friction_but_not_zero_sigma() -> None:
    ManipulatorParams(**dict(AXIS, theta=0.0))
    ManipulatorParams(**dict(AXIS, c2=0.0))
    with pytest.raises(ValueError, match="sigma"):
        ManipulatorParams(**dict(AXIS, theta=0.0, c2=0.0))
    with pytest.raises(ValueError, match="theta"):
        ManipulatorParams(**dict(AXIS, theta=-1.0))


def test_plant_validation() -> None:
    with pytest.raises(ValueError, match="J2"):
        Plant(1, 1, 1, 1, 1)
    with pytest.raises(ValueError, match="sigma"):
        Plant(2, 1, 0, 1, 1)
    with pytest.raises(TypeError, match="beta"):
        Plant(2, 1, 1, "x", 1)
    with pytest.raises(ValueError, match="j2_over_j1"):
        Plant.dimensionless(1.0, 1.0)
    with pytest.raises(ValueError, match="sigma_tau_over_j1"):
        Plant.dimensionless(0.5, -1.0)
    with pytest.raises(TypeError, match="params"):
        slopes("plant", 1.0)


def test_gains_gammas_roundtrip_and_K_nu() -> None:
    p = ManipulatorParams(**AXIS)
    g = M.gains_to_gammas(p, 50.0, 2.0, 0.3)
    k = M.gammas_to_gains(p, *g)
    assert np.allclose(k, (50.0, 2.0, 0.3), rtol=1e-12)
    assert g[0] == pytest.approx(p.sigma / p.beta + p.k * 2.0)
    assert g[1] == pytest.approx(p.k * 50.0 * 1.3)
    assert M.nu_from_K(p, M.K_from_nu(p, 1e5)) == pytest.approx(1e5)
    assert M.K_from_nu(p, 1e5) == pytest.approx(1e5 * p.J1 / (p.m * p.J2))
    with pytest.raises(ValueError, match="gamma3"):
        M.gammas_to_gains(p, 1.0, 1.0, -1)
    with pytest.raises(ValueError, match="kappa2"):
        M.gains_to_gammas(p, 1.0, math.nan, 0.3)
    with pytest.raises(TypeError, match="params"):
        M.K_from_nu(p.plant(), 1.0)


def test_gamma_validation() -> None:
    pl = Plant(2, 1, 1, 1, 1)
    with pytest.raises(ValueError, match="gamma3"):
        stable_K_intervals(pl, 1.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="gamma1"):
        stable_K_intervals(pl, math.nan, 1.0, 1.0)
    with pytest.raises(TypeError, match="gamma2"):
        stable_K_intervals(pl, 1.0, "1", 1.0)
    with pytest.raises(ValueError, match="gamma3"):
        classify(pl, 1.0, 1.0, [1.0, -1.0])
    with pytest.raises(ValueError, match="K"):
        characteristic_coefficients(pl, 1.0, 1.0, 1.0, math.inf)


# ------------------------------------------------------------------ the model
def test_symbolic_derivation_equals_eq_1_7() -> None:
    d = M.derive_characteristic_equation()
    assert d.residual == 0
    lam = d.symbols["lambda"]
    # the leading coefficient of the determinant is m tau J2, and Phi5 has the factor lambda^2
    assert sp.simplify(d.leading - d.symbols["m"] * d.symbols["tau"] * d.J2) == 0
    assert sp.simplify(d.Phi5 / lam**2).is_polynomial(lam)


def test_state_matrix_charpoly_equals_eq_1_7_numerically() -> None:
    """Independent route: eigenvalues of the state matrix written from (1.1)–(1.2)."""
    rng = np.random.default_rng(1)
    for _ in range(20):
        p = ManipulatorParams(*(float(v) for v in rng.uniform(0.2, 3.0, 9)))
        k1, k2, k3 = rng.uniform(-2, 3), rng.uniform(-1, 2), rng.uniform(0.05, 3)
        nu = rng.uniform(0.1, 10)
        A = M.state_matrix(p, k1, k2, k3, nu)
        g = M.gains_to_gammas(p, k1, k2, k3)
        c = np.array(characteristic_coefficients(p.plant(), *g, M.K_from_nu(p, nu)),
                     dtype=float)
        assert np.allclose(np.poly(A), c, rtol=1e-9, atol=1e-9 * np.max(np.abs(c)))


def test_time_response_decays_iff_stable() -> None:
    p = ManipulatorParams(M=1, m=1, J=1, rho=1, theta=0, c1=1, c2=1, tau=1, k=1)
    t = np.linspace(0, 200, 50)
    x = M.time_response(p, 0.2, 0.5, 0.5, 1.0, t)
    g = M.gains_to_gammas(p, 0.2, 0.5, 0.5)
    stable = is_hurwitz(characteristic_coefficients(p.plant(), *g, M.K_from_nu(p, 1.0)))
    assert stable == (np.max(np.abs(x[-5:])) < 1e-3 * np.max(np.abs(x)))
    with pytest.raises(ValueError, match="x0"):
        M.time_response(p, 0.2, 0.5, 0.5, 1.0, t, x0=(1, 2))
    with pytest.raises(ValueError, match="t"):
        M.time_response(p, 0.2, 0.5, 0.5, 1.0, [])


# ------------------------------------------------------------------ slopes and thresholds
def _rand_plant(rng: np.random.Generator) -> Plant:
    J1 = float(rng.uniform(0.5, 3))
    return Plant(J1, float(J1 * rng.uniform(0.05, 0.95)), float(rng.uniform(0.05, 5)),
                 float(rng.uniform(0.2, 3)), float(rng.uniform(0.2, 3)))


def test_slopes_are_the_loci_they_name() -> None:
    """Each l_i is checked on the quantity that defines it (float, rtol 1e-9)."""
    rng = np.random.default_rng(2)
    for _ in range(30):
        pl = _rand_plant(rng)
        g3 = float(rng.uniform(0.01, 10))
        s = slopes(pl, g3)
        c = {k: crossings(pl, 1.0, float(v), g3) for k, v in s.as_dict().items()}
        sc = max(abs(float(c["l5"].B)) ** 2, 1e-300)
        assert abs(float(c["l3"].B)) < 1e-9 * abs(float(c["l5"].B))       # B = 0
        assert abs(float(c["l4"].D)) < 1e-8 * sc and abs(float(c["l5"].D)) < 1e-8 * sc
        x = c["l1"]
        assert float(x.a3) == pytest.approx(float(x.a1 * x.a2), rel=1e-12)
        x = c["l2"]
        assert float(x.b3) == pytest.approx(float(x.b1 * x.b2), rel=1e-12)
        x = c["l6"]
        assert float(2 * x.A * x.a2) == pytest.approx(float(x.B), rel=1e-9)
        x = c["l7"]
        assert float(2 * x.A * x.b2) == pytest.approx(float(x.B), rel=1e-9)
        x = c["l8"]
        assert float(x.b3) == pytest.approx(float(x.a1 * x.b2), rel=1e-12)
        # (3.5), (7.1), (7.3), §8: 0 < l4 < l3 < l5 <= min(l1, l2), l8 > max(l1, l2)
        assert 0 < s.l4 < s.l3 < s.l5 <= min(s.l1, s.l2) * (1 + 1e-12)
        assert s.l8 > max(s.l1, s.l2)


def test_thresholds_are_where_slopes_meet() -> None:
    rng = np.random.default_rng(3)
    n_T = 0
    for _ in range(40):
        pl = _rand_plant(rng)
        th = thresholds(pl)
        s1 = slopes(pl, th.L1)
        assert s1.l2 == pytest.approx(s1.l5, rel=1e-9)
        assert s1.l7 == pytest.approx(s1.l5, rel=1e-9)
        s2 = slopes(pl, th.L2)
        assert s2.l1 == pytest.approx(s2.l2, rel=1e-12)
        assert th.L0 < 0 < th.L1 < th.L2
        if th.T > 0:
            n_T += 1
            s3 = slopes(pl, th.L3)
            assert s3.l1 == pytest.approx(s3.l5, rel=1e-7)
            assert s3.l1 == pytest.approx(s3.l6, rel=1e-9)
            assert th.L2 < th.L3
        else:
            assert th.L3 == math.inf
    assert 0 < n_T < 40      # both signs of T were exercised


def test_thresholds_exact() -> None:
    th = thresholds(Plant(2, 1, 1, 1, 1))
    assert th.as_dict() == {"L0": Fraction(-1, 2), "L1": Fraction(1, 6), "L2": Fraction(1, 3),
                  "L3": Fraction(1), "T": Fraction(1)}


# ------------------------------------------------------------------ stable K sets
def _exact_hurwitz_mask(pl_exact: Plant, g: tuple, Ks: list[float]) -> list[bool]:
    return [is_hurwitz(characteristic_coefficients(pl_exact, *g, Fraction(K))) for K in Ks]


def _rand_rational(rng: np.random.Generator, lo: float, hi: float, den: int = 97) -> Fraction:
    a = math.ceil(lo * den) if lo > 0 else math.floor(lo * den)
    v = Fraction(int(rng.integers(a, int(hi * den) + 1)), den)
    return v if (v != 0 or lo <= 0) else Fraction(1, den)


def _check_points(pl: Plant, triples: list[tuple], rng: np.random.Generator) -> tuple[int, int]:
    """Float vectorised classification vs exact Hurwitz at K near every endpoint + random."""
    g1 = np.array([float(t[0]) for t in triples])
    g2 = np.array([float(t[1]) for t in triples])
    g3 = np.array([float(t[2]) for t in triples])
    plf = Plant(*(float(getattr(pl, f)) for f in ("J1", "J2", "sigma", "beta", "tau")))
    c = classify(plf, g1, g2, g3)
    n = bad = 0
    for i, tr in enumerate(triples):
        lab = LABELS[int(c.code[i])]
        ends = [float(v) for v in (c.K_minus[i], c.K_plus[i]) if np.isfinite(v)]
        Ks = [float(10 ** rng.uniform(-3, 3)) * max(ends + [1.0])]
        for e in ends:
            Ks += [e * (1 - 1e-4), e * (1 + 1e-4)]
        ivs = {"none": [], "all": [(0, math.inf)], "low": [(0, c.K_minus[i])],
               "all_but_point": [(0, c.K_minus[i]), (c.K_minus[i], math.inf)],
               "two": [(0, c.K_minus[i]), (c.K_plus[i], math.inf)],
               "high": [(c.K_plus[i], math.inf)],
               "band": [(c.K_plus[i], c.K_minus[i])]}[lab]
        pred = [any(lo < K < hi for lo, hi in ivs) for K in Ks]
        ex = _exact_hurwitz_mask(pl, tr, Ks)
        n += len(Ks)
        bad += sum(p != e for p, e in zip(pred, ex, strict=True))
    return n, bad


def _triples(pl: Plant, rng: np.random.Generator, count: int) -> list[tuple]:
    out = []
    for _ in range(count):
        g3 = _rand_rational(rng, 0.01, 6.0)
        s = slopes(Plant(*(float(getattr(pl, f)) for f in ("J1", "J2", "sigma", "beta",
                                                           "tau"))), float(g3))
        top = 1.3 * float(s.l8)
        g1 = _rand_rational(rng, 0.05, 3.0)
        if rng.random() < 0.1:                 # some points with gamma1 <= 0 or gamma2 <= 0
            g1 = -g1 if rng.random() < 0.5 else g1
            g2 = _rand_rational(rng, -top, top)
        else:
            g2 = g1 * _rand_rational(rng, 0.01, top, den=997)
        out.append((g1, g2, g3))
    return out


def test_analytic_classification_agrees_with_exact_hurwitz_on_10000_points() -> None:
    """0 disagreements on >= 10 000 (plant, gammas, K) points, K near every endpoint."""
    rng = np.random.default_rng(2024)
    total = bad = 0
    while total < 10_000:
        J1 = _rand_rational(rng, 0.5, 3.0, 13)
        pl = Plant(J1, J1 * _rand_rational(rng, 0.05, 0.95, 19), _rand_rational(rng, 0.05, 5, 7),
                   _rand_rational(rng, 0.2, 3, 5), _rand_rational(rng, 0.2, 3, 5))
        n, b = _check_points(pl, _triples(pl, rng, 60), rng)
        total += n
        bad += b
    assert total >= 10_000
    assert bad == 0


@given(j=st.fractions(Fraction(1, 20), Fraction(19, 20), max_denominator=50),
       s=st.fractions(Fraction(1, 20), 20, max_denominator=50),
       seed=st.integers(0, 2**32 - 1))
def test_property_classification_vs_exact_hurwitz(j: Fraction, s: Fraction, seed: int) -> None:
    pl = Plant(1, j, s, 1, 1)
    rng = np.random.default_rng(seed)
    n, bad = _check_points(pl, _triples(pl, rng, 12), rng)
    assert n > 0 and bad == 0


def test_exact_path_matches_rootlocus_exact_intervals() -> None:
    """Exact endpoints (quadratic field) vs RootLocus's exact intervals, on rational points
    including the singular lines gamma2 = l1, l2, l6, l7, l8 times gamma1."""
    pl = Plant(2, 1, 1, 1, 1)
    pts = []
    for g3 in (Fraction(1, 10), Fraction(1, 4), Fraction(1, 2), Fraction(2), Fraction(5)):
        sl = {k: sp.nsimplify(float(v)) for k, v in slopes(pl, float(g3)).as_dict().items()}
        for key in ("l1", "l2", "l6", "l7", "l8"):
            r = Fraction(str(sl[key])) if sl[key].is_Rational else None
            if r is not None:
                pts.append((1, r, g3))
        for r in (Fraction(1, 2), Fraction(19, 10), Fraction(21, 10), Fraction(5, 2),
                  Fraction(3), Fraction(7, 2)):
            pts.append((1, r, g3))
    assert len(pts) > 40
    for g in pts:
        phi, psi = phi_psi(pl, *g)
        ref = [iv for iv in RootLocus(phi, psi).stability_intervals() if iv.upper > 0]
        ref = [(max(iv.lower, 0), iv.upper) for iv in ref]
        got = stable_K_intervals(pl, *g)
        assert len(got) == len(ref), (g, got, ref)
        for a, (lo, hi) in zip(got, ref, strict=True):
            assert sp.simplify(a.lower - lo) == 0 or abs(float(a.lower - lo)) < 1e-40
            assert a.upper == hi or abs(float(a.upper - hi)) < 1e-40


def test_exact_tangency_on_l5_is_a_removed_point() -> None:
    """gamma3 = 1/13 for Plant(2,1,1,1,1): D1 = 16/169 is a square, l5 rational; on
    gamma2 = l5 gamma1 the pair touches the axis at one K* (not Hurwitz there only)."""
    pl = Plant(2, 1, 1, 1, 1)
    g3 = Fraction(1, 13)
    sl = slopes(pl, float(g3))
    l5 = Fraction(str(sp.nsimplify(float(sl.l5))))
    c = crossings(pl, 1.0, float(l5), float(g3))
    assert abs(float(c.D)) < 1e-12
    iv = stable_K_intervals(pl, 1, l5, g3)
    assert len(iv) == 2 and iv[0].lower == 0 and iv[1].upper == sp.oo
    Kstar = iv[0].upper
    assert iv[1].lower == Kstar and Kstar.is_Rational
    Kf = Fraction(int(Kstar.p), int(Kstar.q))
    coeffs = characteristic_coefficients(pl, 1, l5, g3, Kf)
    assert not is_hurwitz(coeffs)
    assert is_hurwitz(characteristic_coefficients(pl, 1, l5, g3, Kf * Fraction(99, 100)))
    assert is_hurwitz(characteristic_coefficients(pl, 1, l5, g3, Kf * Fraction(101, 100)))


def test_classification_matches_brute_force_eigenvalue_scan() -> None:
    """Grid over (gamma3, r) x 200 values of K: eigenvalues vs analytic membership, except
    K within 1e-3 (relative) of an endpoint."""
    pl = Plant.dimensionless(0.5, 1.0)
    g3 = np.geomspace(0.02, 20, 25)
    G3, R = np.meshgrid(g3, np.linspace(0.02, 1.0, 25))
    R = R * 1.3 * slopes(pl, G3).l8
    c = classify(pl, np.ones_like(R), R, G3)
    Ks = np.geomspace(1e-3, 1e3, 200)
    a1, a2, a3, b1, b2, b3 = M.ab_coefficients(pl, np.ones(R.size), R.ravel(), G3.ravel())
    C = np.zeros((R.size, Ks.size, 6))
    C[..., 0] = 1
    C[..., 1] = a1
    C[..., 2] = a2[:, None] + Ks
    C[..., 3] = a3[:, None] + Ks * b1
    C[..., 4] = Ks * b2[:, None]
    C[..., 5] = Ks * b3[:, None]
    from rootstab_lib.poly import count_rhp_roots_batch
    stable = (count_rhp_roots_batch(C.reshape(-1, 6)) == 0).reshape(R.size, Ks.size)
    code = c.code.ravel()
    Km, Kp = c.K_minus.ravel(), c.K_plus.ravel()
    bad = 0
    for i in range(R.size):
        lab = LABELS[int(code[i])]
        ivs = {"none": [], "all": [(0, np.inf)], "low": [(0, Km[i])],
               "two": [(0, Km[i]), (Kp[i], np.inf)], "high": [(Kp[i], np.inf)],
               "band": [(Kp[i], Km[i])], "all_but_point": [(0, np.inf)]}[lab]
        pred = np.zeros(Ks.size, bool)
        near = np.zeros(Ks.size, bool)
        for lo, hi in ivs:
            pred |= (Ks > lo) & (Ks < hi)
        for e in (Km[i], Kp[i]):
            if np.isfinite(e):
                near |= np.abs(Ks / e - 1) < 1e-3
        bad += int(np.sum((pred != stable[i]) & ~near))
    assert bad == 0
    assert set(np.unique(code)) >= {0, 1, 3, 4, 5, 6}


def test_n0_on_l1_exact() -> None:
    """gamma2 = l1 gamma1: the initial pair sits on the axis at K = 0 and leaves as z+ (left)
    for gamma3 < L3, as z- (right) for gamma3 > L3 (exact)."""
    pl = Plant(2, 1, 1, 1, 1)      # l1 = 2, L3 = 1
    for g3 in (Fraction(1, 10), Fraction(1, 2), Fraction(3), Fraction(10)):
        iv = stable_K_intervals(pl, 1, 2, g3)
        phi, psi = phi_psi(pl, 1, 2, g3)
        ref = [(max(i.lower, 0), i.upper) for i in RootLocus(phi, psi).stability_intervals()
               if i.upper > 0]
        assert [(i.lower, i.upper) for i in iv] == [(sp.sympify(a), sp.sympify(b))
                                                    for a, b in ref]
        if g3 < 1:
            assert iv and iv[0].lower == 0
        else:
            assert not iv or iv[0].lower > 0


def test_nonpositive_gammas_are_never_stable() -> None:
    pl = Plant(2, 1, 1, 1, 1)
    for g in ((0, 1, 1), (1, 0, 1), (-1, 1, 1), (1, -1, 1), (-1, -1, 1)):
        assert stable_K_intervals(pl, *g) == []
        assert not any(is_hurwitz(characteristic_coefficients(pl, *g, K))
                       for K in (Fraction(1, 100), 1, 100))


def test_named_quantities_are_the_library_slopes_and_thresholds() -> None:
    """The sympy block of named quantities (formula and dimensionless form) evaluates to
    slopes() and thresholds() on several plants; the dimensionless form equals scale·formula."""
    import sympy as sp

    from rootstab_lib.models.manipulator import named_quantities

    nq = named_quantities()
    assert list(nq) == [f"l{i}" for i in range(1, 9)] + ["D1", "L0", "L1", "L2", "L3", "T"]
    for J1, J2, sig, tau, g3 in ((2.0, 1.0, 1.0, 1.0, 0.1), (1.0, 0.2, 5.0, 0.5, 2.0),
                                 (3.0, 2.5, 0.3, 2.0, 0.7)):
        pl = Plant(J1, J2, sig, 1.0, tau)
        lib = {**M.slopes(pl, g3).as_dict(), **M.thresholds(pl).as_dict()}
        E = J1 - J2 + J1 * g3
        lib["D1"] = sig * g3 * (sig * g3 + E / tau)
        for name, q in nq.items():
            env = {str(v): val for v, val in zip(
                ("J_1", "J_2", "sigma", "tau", "gamma_3"), (J1, J2, sig, tau, g3), strict=True)}
            val = float(q.expr.subs({sp.Symbol(k, positive=True): v for k, v in env.items()}))
            if name == "L3" and not math.isfinite(float(lib["L3"])):
                assert float(lib["T"]) <= 0
                continue
            assert math.isclose(val, float(lib[name]), rel_tol=1e-12), name
            dl = q.dimensionless.subs({sp.Symbol("j", positive=True): J2 / J1,
                                       sp.Symbol("s", positive=True): sig * tau / J1,
                                       sp.Symbol("gamma_3", positive=True): g3})
            sc = float(q.scale.subs({sp.Symbol("tau", positive=True): tau,
                                     sp.Symbol("J_1", positive=True): J1}))
            assert math.isclose(float(dl), sc * val, rel_tol=1e-12), name


def test_equations_of_motion_derived_from_free_bodies_are_eq_1_1() -> None:
    """Newton for rod, effector and shaft (ideal gear) plus the armature circuit with L = 0
    give the paper's (1.1) exactly, with c1 = k_t/R and c2 = b + k_t k_e/R."""
    import sympy as sp

    d = M.derive_equations_of_motion()
    assert d.residuals == [0, 0, 0]
    kt, ke, R, b = sp.symbols("k_t k_e R b", positive=True)
    assert sp.simplify(d.motor_constants["c1"] - kt / R) == 0
    assert sp.simplify(d.motor_constants["c2"] - (b + kt * ke / R)) == 0
    assert len(d.free_body) == 3 and len(d.neglected) >= 5
