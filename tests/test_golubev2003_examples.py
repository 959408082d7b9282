"""Golubev 2003 (robot-equilibrist on a cylinder): every printed §7 number and every erratum.

Each test is named after the paper item it re-does; the errata of
``rootstab_lib.papers.golubev2003`` name these tests.
"""

from __future__ import annotations

import math
import sys
from decimal import ROUND_DOWN, Decimal

import control
import numpy as np
import pytest
import sympy as sp

from rootstab_lib import placement
from rootstab_lib.checks import golubev2003 as gc
from rootstab_lib.models import balancing_robot as br
from rootstab_lib.papers import assert_printed, compare
from rootstab_lib.papers import golubev2003 as gp

P = br.RobotParams()          # g = 9.8
REC = gp.PRINTED


def _set1(p=P):
    return br.gains_k4_zero(p, gp.POLES_SET1_BAR)


# --- bookkeeping ----------------------------------------------------------------------------

def test_golubev_errata_name_existing_tests():
    here = sys.modules[__name__]
    keys = {e.key for e in gp.ERRATA}
    assert len(keys) == len(gp.ERRATA) >= 20
    for e in gp.ERRATA:
        path, name = e.test.split("::")
        assert path == gp.TEST_FILE
        assert callable(getattr(here, name, None)), e.test
    for r in REC.values():
        if r.expected == "differs":
            assert r.erratum in keys


# --- §7 numbers -----------------------------------------------------------------------------

def test_golubev_section7_mu_roots():
    mu1, mu2 = br.mu_roots(P)
    assert_printed(REC["mu1"], mu1)
    assert_printed(REC["mu2"], mu2)
    # cross-check: roots of (2.3) by numpy
    co = br.coefficients(P)
    q = [P.Delta0, P.g * P.a_pp / P.R * (2 * co.c * P.a_ab - co.b * P.a_bb),
         -(P.g * co.c) ** 2 * P.a_pp / P.R ** 2]
    np.testing.assert_allclose(np.sort(np.roots(q)), [mu1, mu2], rtol=1e-12)


def test_golubev_section7_criterion_4_6():
    assert P.zc == pytest.approx(0.82, rel=1e-12)
    assert P.zc > P.zc_bar
    assert br.coefficients(P).d45 > 0


def test_golubev_section7_chi():
    assert_printed(REC["chi"], br.chi(P, gp.POLES_SET1_BAR))


def test_golubev_section7_gains_set1():
    x, poles, k = _set1()
    for i in range(5):
        assert_printed(REC[f"set1_k{i + 1}"], k[i])
    # python-control: Ackermann on the 5-state voltage model puts exactly these poles
    A, B = br.linear_model(P, "voltage")
    Ka = np.ravel(control.place_acker(A, B, poles))
    np.testing.assert_allclose(-Ka, k, rtol=1e-7, atol=1e-9 * np.abs(k).max())
    r = placement.closed_loop_check(A, B, -k.reshape(1, 5), poles)
    assert r.poly_rel_err < 1e-9
    # the eigenvalues of A + Bk with |k| ~ 1e5 and cond(U) ~ 3e7 are found only to ~1e-5
    # relative (measured 3.6e-6): a property of the numerical eigenproblem, not of the gains
    ev = placement.closed_loop_eigenvalues(A, B, -k.reshape(1, 5))
    np.testing.assert_allclose(np.sort(ev.real), np.sort(poles), rtol=2e-5)
    assert np.max(np.abs(ev.imag)) < 1e-6


def test_golubev_section7_gains_set2():
    k = br.voltage_gains(P, gp.POLES_SET2)
    for i in range(5):
        assert_printed(REC[f"set2_k{i + 1}"], k[i])
    assert compare(REC["set2_k2"], k[1]).verdict == "truncated"
    # ... but the paper rounds: k3 (set 2), k1 and k5 (set 1) are rounded, their chopped digits
    # are not what is printed, so 4.49 for 4.496 is a last-digit slip, not a chopping rule
    _, _, k1 = _set1()
    for rec, v in (("set2_k3", k[2]), ("set1_k1", k1[0]), ("set1_k5", k1[4])):
        assert compare(REC[rec], v).verdict == "reproduced"
        q = REC[rec].quantum
        chopped = (Decimal(repr(float(v))) / q).to_integral_value(rounding=ROUND_DOWN) * q
        assert chopped != REC[rec].decimal, rec
    A, B = br.linear_model(P, "voltage")
    Ka = np.ravel(control.place_acker(A, B, gp.POLES_SET2))
    np.testing.assert_allclose(-Ka, k, rtol=1e-7)
    # control.place (eigenvector method) agrees to ~6 digits on these clustered poles
    Kp = np.ravel(control.place(A, B, gp.POLES_SET2))
    np.testing.assert_allclose(-Kp, k, rtol=1e-4)
    r = placement.closed_loop_check(A, B, -k.reshape(1, 5), gp.POLES_SET2)
    assert r.poly_rel_err < 1e-9 and r.eig_max_err < 1e-4


def test_golubev_section7_which_g():
    ok = {}
    for g in (9.8, 9.80665, 9.807, 9.81):
        p = P.replace(g=g)
        x, _, k1 = _set1(p)
        k2 = br.voltage_gains(p, gp.POLES_SET2)
        vals = {"mu1": br.mu_roots(p)[0], "mu2": br.mu_roots(p)[1], "chi": x,
                "a_beta": br.region_coefficients_paper(p)[1]}
        vals.update({f"set1_k{i + 1}": k1[i] for i in range(5)})
        vals.update({f"set2_k{i + 1}": k2[i] for i in range(5)})
        ok[g] = all(compare(REC[n], v).ok for n, v in vals.items())
    assert ok == {9.8: True, 9.80665: False, 9.807: False, 9.81: False}
    assert gp.G_PRINTED_DIGITS == 9.8


def test_golubev_section7_c1_sign():
    k_neg = br.voltage_gains(P, gp.POLES_SET2)
    k_pos = br.voltage_gains(P.replace(c1=0.8), gp.POLES_SET2)
    np.testing.assert_allclose(k_pos, -k_neg, rtol=1e-12)
    assert not compare(REC["set2_k1"], k_pos[0]).ok
    # the sign rules of §4 (k1c1 > 0, k2c1 < 0, k3c1 > 0, k5c1 > 0) hold with c1 = -0.8
    _, _, k = _set1()
    c1 = P.c1
    assert k[0] * c1 > 0 and k[1] * c1 < 0 and k[2] * c1 > 0 and k[4] * c1 > 0


def test_golubev_section7_a_alpha():
    aa_paper, ab_paper = br.region_coefficients_paper(P)
    aa, ab = br.region_coefficients(P)
    assert_printed(REC["a_beta"], ab_paper)
    assert_printed(REC["a_alpha"], aa_paper)   # 'differs'
    assert_printed(REC["a_alpha"], aa)         # 'differs' too
    assert aa_paper == pytest.approx(-58.7, abs=0.05)
    # the printed -3.6: the paper's formula with its factor 1/a_bb dropped
    assert compare(REC["a_alpha"], aa_paper * P.a_bb).verdict == "reproduced"
    assert aa_paper * P.a_bb == pytest.approx(-3.595, abs=5e-4)
    assert aa == pytest.approx(-55.7, abs=0.05)


def test_golubev_section7_stabilisable_region_claim():
    st = br.stabilisable_strip(P)
    aa, _ = br.region_coefficients(P)
    assert_printed(REC["alpha_range"], st.max_tilt)          # 'differs': pi claimed
    assert P.u0 / abs(aa) == pytest.approx(0.2156, abs=1e-4)  # corrected (5.14), no back-EMF
    assert st.max_tilt == pytest.approx(0.0325, abs=1e-4)     # exact, with back-EMF
    # the claim read with the printed a_alpha: 12/3.6 > pi; the corrected strip excludes 0.05 rad
    assert P.u0 / 3.6 > math.pi
    assert br.min_control_amplitude(P, [0.05, 0, 0, 0, 0]) > P.u0


def test_golubev_back_emf_strip_vs_lp():
    st = br.stabilisable_strip(P)
    e = np.array([1.0, 0, 0, 0, 0])
    assert br.min_control_amplitude(P, 0.99 * st.max_tilt * e) < P.u0
    assert br.min_control_amplitude(P, 1.01 * st.max_tilt * e) > P.u0
    # a state with flywheel speed: the strip is tilted in phi_dot
    x = np.array([0.0, 0.0, 0.0, 0.0, 5.0])
    amp = br.min_control_amplitude(P, x)
    assert amp == pytest.approx(abs(st.w @ x), rel=1e-4)
    ratio = st.max_tilt / (P.u0 / abs(br.region_coefficients(P)[0]))
    assert 0.14 < ratio < 0.16  # 6.6 times narrower


def test_golubev_eq_5_14_coefficients_corrected():
    p0 = P.replace(c2=0.0)
    st0 = br.stabilisable_strip(p0)
    aa, ab = br.region_coefficients(p0)
    assert st0.w[0] == pytest.approx(aa, rel=1e-10) and st0.w[1] == pytest.approx(-ab, rel=1e-10)
    aap, abp = br.region_coefficients_paper(p0)
    assert abs(abp / ab - 1) > 0.05
    assert aap / abp == pytest.approx(aa / ab, rel=1e-10)  # the ratio formula is right
    # dimension check: a coefficient in V/rad must not change with the unit of time.  With
    # the new unit 1/2 s: g -> 4g, c1 (N·m/V ~ 1/s^2) -> 4 c1, c2 (N·m·s ~ 1/s) -> 2 c2
    q = P.replace(g=P.g * 4, c1=P.c1 * 4, c2=P.c2 * 2)
    assert br.region_coefficients(q)[1] == pytest.approx(br.region_coefficients(P)[1],
                                                         rel=1e-12)
    assert br.region_coefficients_paper(q)[1] != pytest.approx(
        br.region_coefficients_paper(P)[1], rel=1e-3)


def test_golubev_eq_1_5_derivation_residuals_zero():
    r = gc.derivation_residuals()
    assert all(v == 0 for v in r.values())
    assert P.kappa == pytest.approx(P.b + P.c, rel=1e-14)
    d = gc.design_residuals()
    for key in ("(1.6)", "(1.8)", "(1.9) solves (1.8)", "(1.10)", "(4.2)"):
        assert d[key] == 0


def test_golubev_eq_3_1_state_is_phi_dot():
    D = br.derivation()
    phi = D.q[2]
    assert not D.mass.has(phi) and not D.forcing.has(phi)   # phi is cyclic
    A, B = br.linear_model(P, "voltage")
    # the back-EMF acts through the fifth state: column 5 is proportional to c2
    A0, _ = br.linear_model(P.replace(c2=0.0), "voltage")
    assert np.allclose(A0[:, 4], 0)
    np.testing.assert_allclose(A[:, 4] / P.c2, -B[:, 0] / P.c1, rtol=1e-12)
    assert gc.design_residuals()["(3.1) row 5 (phi_dd)"] == 0


def test_golubev_eq_4_2_identity():
    assert gc.design_residuals()["(4.2)"] == 0
    co = br.coefficients(P)
    rng = np.random.default_rng(1)
    Au, Bu = br.linear_model(P, "voltage")
    Ab, Bb = br.linear_model(P, "ubar")
    for _ in range(5):
        x = rng.normal(size=5)
        u = rng.normal()
        xd = Au @ x + Bu[:, 0] * u
        ubar = P.a_ap * xd[4] - P.g * P.b / P.R * x[0] + P.g * P.c / P.R * x[1]  # (2.5)
        lhs = co.A * ubar + co.B * x[0] - co.C * x[1]
        assert lhs == pytest.approx(P.c1 * u - P.c2 * x[4], rel=1e-9, abs=1e-9)
        np.testing.assert_allclose(Ab @ x + Bb[:, 0] * ubar, xd, rtol=1e-9, atol=1e-9)


def test_golubev_special_motion_1_constant_tilt():
    for a in (0.2, -0.2):
        r = br.simulate(P, None, {"alpha": a, "beta": 0.0}, 0.5, torque=br.hold_tilt_torque(P),
                        rtol=1e-11, atol=1e-13)
        bdd = 2 * r.beta[-1] / r.t[-1] ** 2        # beta = bdd t^2 / 2 from rest
        corrected = br.beta_ddot_constant_tilt(P, a)
        printed = P.g * P.c * math.sin(a) / (P.R * (2 * P.c * (1 + math.cos(a)) + P.e))
        assert bdd == pytest.approx(corrected, rel=1e-7)
        assert bdd == pytest.approx(-printed, rel=1e-7)
        assert np.sign(bdd) == -np.sign(a)


def test_golubev_special_motion_2_horizontal_board():
    r = br.simulate(P, None, {"alpha": 0.0, "beta": 0.1, "beta_dot": 0.2}, 1.0,
                    torque=br.hold_tilt_torque(P), rtol=1e-11, atol=1e-13)
    np.testing.assert_allclose(r.beta, 0.1 + 0.2 * r.t, atol=1e-9)  # uniform motion
    pdd = np.gradient(r.phi_dot, r.t)
    want = -P.g * P.c * r.beta / (P.R * P.a_ap)
    np.testing.assert_allclose(pdd[5:-5], want[5:-5], rtol=1e-3)
    assert br.phi_ddot_consistency(P, 0.0, 0.1, 0.0) == pytest.approx(want[0], rel=1e-12)


def test_golubev_maneuver_1_10_against_full_equation():
    for a0 in (0.02, 0.002):
        _, beta = br.beta_prescribed_alpha(P, a0, omega=6.0, beta_dot0=0.05)
        approx = br.maneuver_increment(P, a0, 6.0, beta_dot0=0.05)
        assert abs(beta[-1] - approx) < 3 * a0 * abs(approx)


def test_golubev_discriminant_D():
    assert gc.design_residuals()["§2 discriminant = 4 x printed D"] == 0
    # with numbers: the printed D is a quarter of the discriminant of Delta0(gamma)
    co = br.coefficients(P)
    Dq, Jm, Ju, abb = P.Delta, P.J_m, P.J_u, P.a_bb
    disc = (2 * Jm * Ju * abb) ** 2 - 4 * Ju * (Dq - Ju * abb) * Jm * (Dq - Jm * abb)
    rest = 4 * P.R ** 2 * (P.M * P.m * (P.l - P.a) ** 2 + (P.M + P.m) * P.J) + \
        (P.M * P.a ** 2 + P.m * P.l ** 2 + P.J) * co.e
    printed = -Jm * Ju * Dq * rest
    assert disc == pytest.approx(4 * printed, rel=1e-10) and printed < 0


def test_golubev_A_sign_for_gamma_below_gamma_star():
    q = P.replace(gamma=-2 * P.j)
    co = br.coefficients(q)
    assert q.Delta0 > 0 and q.a_ap < 0 and co.A < 0
    assert co.B - co.A * co.d10 < 0           # '> 0' of §4 fails too
    assert br.coefficients(P).A > 0                  # fine in §7 (gamma = -10 > -300)


def test_golubev_k4_zero_removes_beta_dot():
    _, _, k = _set1()
    assert k[3] == pytest.approx(0, abs=1e-9 * abs(k[0]))
    assert_printed(REC["set1_k2"], k[1])
    assert abs(k[1]) > 1e4  # beta must be measured


def _relay_run(mu2, um, up, xi, xid, T=6.0, dt=2e-4):
    """Integrate xi'' = mu2 xi + u with the relay law after (5.13), using the *current* xi."""
    s = math.sqrt(mu2)
    ubm, ubp = -um / mu2, -up / mu2

    def sigma(x, ub):
        return math.sqrt(max(mu2 * ((x - ub) ** 2 - ub ** 2), 0.0))

    for _ in range(int(T / dt)):
        xs = sigma(xi, ubm) if xi < 0 else -sigma(xi, ubp)
        if -s * (xi - ubp) < xid < xs or (xid == xs and xs < 0):
            u = up
        else:
            u = um
        # semi-implicit Euler (symplectic): adequate at dt = 2e-4 for this check
        xid += (mu2 * xi + u) * dt
        xi += xid * dt
        if abs(xi) < 2e-3 and abs(xid) < 2e-2:
            return True
    return False


def test_golubev_relay_law_reaches_origin():
    mu2, um, up = 11.5, -2.0, 3.0
    s = math.sqrt(mu2)
    ubm, ubp = -um / mu2, -up / mu2
    for xi0, frac in [(0.0, 0.5), (0.1, 0.2), (-0.1, 0.8), (0.05, 0.95), (-0.2, 0.05)]:
        # a point of (5.12): z = xi + xi'/sqrt(mu2) strictly between ubp and ubm
        z = ubp + frac * (ubm - ubp)
        assert _relay_run(mu2, um, up, xi0, (z - xi0) * s)
        assert br.relay_trajectory(mu2, um, up, xi0, (z - xi0) * s)[2]
    # just outside (5.12) the same law fails
    assert not br.relay_trajectory(mu2, um, up, 0.0, (ubm + 0.01) * s)[2]


def test_golubev_relay_nonstabilisable_cases():
    mu2, um, up = 11.5, -2.0, 3.0
    s = math.sqrt(mu2)
    ubm, ubp = -um / mu2, -up / mu2
    xi0, xid0 = -0.5, 5.0
    assert xid0 >= 0 and xi0 < 0                     # in neither printed set (5.10), 'xi0 >= 0'
    z0 = xi0 + xid0 / s
    assert z0 > ubm                                  # but outside (5.12)
    for u in (um, up, 0.5 * (um + up)):
        # z' = sqrt(mu2) (z + u/mu2) = sqrt(mu2)(z - ubar), ubar <= ubm < z: z grows for ever
        t = 3.0
        z = (-u / mu2) + (z0 + u / mu2) * math.exp(s * t)
        assert z > z0
    # (5.11) xi_+ >= xi_- on random points of (5.10)
    rng = np.random.default_rng(0)
    for _ in range(200):
        x0 = ubm + rng.uniform(0, 2)
        xd = -rng.uniform(0, 1) * s * (x0 - ubm)
        xm = math.sqrt((x0 - ubm) ** 2 - xd ** 2 / mu2) + ubm
        xp = math.sqrt((x0 - ubp) ** 2 - xd ** 2 / mu2) + ubp
        assert xp >= xm - 1e-12


def test_golubev_eq_6_2_camera_rotation():
    d1, d2, d3, h, y, z = sp.symbols("delta1 delta2 delta3 h y z")
    Om = sp.Matrix([[1, -d3, d2], [d3, 1, -d1], [-d2, d1, 1]])
    printed = sp.Matrix([y + d3 * h + d2 * z, -d2 * y - d1 * h + z])
    img = Om * sp.Matrix([-h, y, z])
    imgT = Om.T * sp.Matrix([-h, y, z])
    assert sp.expand(img[1:, 0] - sp.Matrix([y - d3 * h - d1 * z, z + d1 * y + d2 * h])) == \
        sp.zeros(2, 1)
    assert sp.expand(img[1:, 0] - printed) != sp.zeros(2, 1)
    assert sp.expand(imgT[1:, 0] - printed) != sp.zeros(2, 1)
    swapped = imgT[1:, 0].subs({d1: d2, d2: d1}, simultaneous=True)
    assert sp.expand(swapped - printed) == sp.zeros(2, 1)
    # the paper is self-consistent with Ω acting on (y, x, z): rows 1 and 3 of Ω (y, -h, z)
    yxz = Om * sp.Matrix([y, -h, z])
    assert sp.expand(sp.Matrix([yxz[0], yxz[2]]) - printed) == sp.zeros(2, 1)


def test_golubev_s6_offset_pairing():
    """δu pairs k2 with the offset of β and k3 with that of α̇ (the law (4.3)): the loop that
    measures β + δβ settles at α = β = 0 with the flywheel speed of (6.5) for δu = k2 δβ."""
    A, B = br.linear_model(P, "voltage")
    for k in (_set1()[2], br.voltage_gains(P, gp.POLES_SET2)):
        d = np.array([0.0, 0.01, 0.0, 0.0, 0.0])            # an offset of β only
        x = np.linalg.solve(A + B @ k.reshape(1, 5), -B[:, 0] * (k @ d))
        np.testing.assert_allclose(x[:4], 0.0, atol=1e-9)
        assert x[4] == pytest.approx(br.flywheel_offset_speed(P, k, k[1] * 0.01), rel=1e-9)
        assert x[4] != pytest.approx(br.flywheel_offset_speed(P, k, k[2] * 0.01), rel=1e-2)


def test_golubev_erratum_kinds_cover_every_erratum():
    assert set(gp.ERRATUM_KINDS) == {e.key for e in gp.ERRATA}
    assert set(gp.ERRATUM_KINDS.values()) <= {"paper", "transcription", "omission", "convention"}
    assert [e.key for e in gp.ERRATA if gp.ERRATUM_KINDS[e.key] == "transcription"] == \
        ["golubev-ocr-kappa", "golubev-ocr-phidot", "golubev-ocr-ubar"]


def test_golubev_eq_6_3_camera_ratio():
    d = gc.design_residuals()
    assert d["(6.3) exact = -tan(alpha - atan delta2)"] == 0
    assert d["(6.3) first order"] == 0
    al, dl = 0.5, 1e-3
    exact = br.camera_ratio(al, dl)
    printed = -math.tan(al) + dl * (1 - math.tan(al))
    corrected = -math.tan(al) + dl * (1 + math.tan(al) ** 2)
    assert abs(exact - corrected) < 5 * dl ** 2
    assert abs(exact - printed) > 0.5 * dl          # first-order error
    assert math.atan(-exact) == pytest.approx(al - math.atan(dl), rel=1e-12)


def test_golubev_eq_6_4():
    assert gc.design_residuals()["(6.4)"] == 0


def test_golubev_eq_6_5_flywheel_offset():
    A, B = br.linear_model(P, "voltage")
    for k in (_set1()[2], br.voltage_gains(P, gp.POLES_SET2)):
        du = 1e-3
        Acl = A + B @ k.reshape(1, 5)
        xeq = np.linalg.solve(Acl, -B[:, 0] * du)
        assert np.allclose(xeq[:4], 0, atol=1e-12)
        assert xeq[4] == pytest.approx(br.flywheel_offset_speed(P, k, du), rel=1e-9)
        assert xeq[4] != pytest.approx(P.c1 * du / P.c2, rel=0.5)


def test_golubev_section7_rounded_gains_set2_zero_eigenvalue():
    kr = np.array([float(REC[f"set2_k{i}"].value) for i in range(1, 6)])
    assert kr[4] == P.c2 / P.c1
    A, B = br.linear_model(P, "voltage")
    ev = placement.closed_loop_eigenvalues(A, B, -kr.reshape(1, 5))
    assert np.min(np.abs(ev)) < 1e-12
    kr1 = np.array([float(REC[f"set1_k{i}"].value) for i in range(1, 6)])
    ev1 = placement.closed_loop_eigenvalues(A, B, -kr1.reshape(1, 5))
    assert np.all(ev1.real < 0)                     # set 1 rounded: stable, poles moved
    assert np.max(np.abs(ev1.imag)) > 1.0


def test_golubev_section7_controllers_recover_only_small_tilts():
    _, _, k1 = _set1()
    k2 = br.voltage_gains(P, gp.POLES_SET2)
    st = br.stabilisable_strip(P)
    a1 = br.max_recoverable_tilt(P, k1, hi=0.05, rel_tol=2e-2)
    a2 = br.max_recoverable_tilt(P, k2, hi=0.05, rel_tol=2e-2)
    assert 0 < a1 < a2 < st.max_tilt
    assert a1 < 0.0015 and a2 < 0.0035


def test_chapter_intro_states_the_computed_errata_count():
    """The chapter's opening paragraph gives the same count, split by kind, as ERRATUM_KINDS."""
    import re
    from pathlib import Path

    import nbformat

    from rootstab_lib.papers import golubev2003 as gp

    nb = nbformat.read(Path(__file__).resolve().parents[1] / "notebooks/03_balancing_robot.ipynb",
                       as_version=4)
    intro = next(c for c in nb.cells if "remove-cell" not in c.metadata.get("tags", [])).source
    m = re.search(r"We found (\d+) errata \((\d+) errors of the paper itself, (\d+) transcription "
                  r"notes, (\d+) omissions and (\d+) unstated conventions", intro)
    assert m, "the opening paragraph no longer states the errata count"
    kinds = [sum(v == k for v in gp.ERRATUM_KINDS.values())
             for k in ("paper", "transcription", "omission", "convention")]
    assert [int(g) for g in m.groups()] == [len(gp.ERRATA), *kinds]
    assert set(gp.ERRATUM_KINDS) == {e.key for e in gp.ERRATA}
