"""Benchmark: RootLocus critical points and stability intervals versus python-control.

System: the paper's [12; 0] example (Bendrikov 1971, eq. (15)), G = 1/(p(p+1)...(p+11)), the
family den + ρ num.  Run::

    .venv/bin/python benchmarks/bench_rootlocus.py

It prints a table of timings (best of several repeats, fresh ``RootLocus`` each call, so no
cached result is reused; construction from the TransferFunction included), the time ratios,
the accuracy of every path against a 50-digit mpmath reference computed on the *product*
form of Φ, and how closely ``control.root_locus_map``'s default gains bracket the first
crossing ρ_k1 (the upper end of the stability interval 0 < ρ < ρ_k1).

Targets (issue 2 §7): ≥ 100× faster than ``root_locus_map``, not slower than
``stability_margins``, relative error ≤ 1e-10.  The float path (numpy) is the fast path and
meets them; the exact path (sympy: factorisation, CRootOf, resultants, Routh at rationals)
gives exact algebraic endpoints and is reported for comparison (it is timed with sympy's
cache cleared before each call, and warm).
"""

from __future__ import annotations

import sys
import timeit

import control
import mpmath
import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

from rootstab_lib.rootlocus import RootLocus

N_POLES = 12


def transfer_function() -> control.TransferFunction:
    den = [1.0]
    for k in range(N_POLES):
        den = np.polymul(den, [1.0, float(k)])
    return control.tf([1.0], den)


def mp_reference(dps: int = 50) -> list[tuple[mpmath.mpf, mpmath.mpf]]:
    """(ω_k, ρ_k), ω_k > 0, from Im Φ(jω) = 0, Φ(jω) = ∏(jω + k); ρ_k = −Re Φ(jω_k)."""
    with mpmath.workdps(dps):

        def phi(w):
            return mpmath.fprod(mpmath.mpc(k, w) for k in range(N_POLES))

        grid = [mpmath.mpf(i) / 100 for i in range(1, 100 * 25)]
        vals = [phi(w).imag for w in grid]
        out = []
        for w0, w1, v0, v1 in zip(grid, grid[1:], vals, vals[1:], strict=False):
            if v0 * v1 < 0:
                w = mpmath.findroot(lambda w: phi(w).imag, (w0, w1), solver="illinois")
                out.append((w, -phi(w).real))
        return out


def best_time(fn, number: int, repeat: int = 7) -> float:
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number


def ours(G, exact: bool):
    rl = RootLocus.from_transfer_function(G, exact=exact)
    return rl.critical_points(), rl.stability_intervals()


def main() -> int:
    G = transfer_function()
    ref = mp_reference()
    w_ref = [float(w) for w, _ in ref]
    r_ref = [float(r) for _, r in ref]
    rho_k1 = r_ref[0]

    # ---- timings
    t_float = best_time(lambda: ours(G, False), number=200)
    ours(G, True)  # warm-up (imports, sympy's one-time set-up)
    t_exact = best_time(lambda: ours(G, True), number=3, repeat=3)  # sympy cache warm
    t_exact_cold = best_time(lambda: (clear_cache(), ours(G, True)), number=1, repeat=5)
    control.root_locus_map(G)  # warm-up
    t_rlm = best_time(lambda: control.root_locus_map(G), number=5)
    t_sm = best_time(lambda: control.stability_margins(G), number=100)

    # ---- accuracy
    pts_f, iv_f = ours(G, False)
    pts_e, iv_e = ours(G, True)

    def rel_errors(pts):
        pos = [pt for pt in pts if pt.omega > 0]
        assert len(pos) == len(ref), (len(pos), len(ref))
        ew = max(abs(pt.omega - w) / w for pt, w in zip(pos, w_ref, strict=True))
        er = max(abs(pt.rho - r) / abs(r) for pt, r in zip(pos, r_ref, strict=True))
        return ew, er

    ew_f, er_f = rel_errors(pts_f)
    ew_e, er_e = rel_errors(pts_e)
    with mpmath.workdps(50):
        exact_err = max(
            abs(mpmath.mpf(str(sp.N(pt.rho_exact, 50))) - r) / abs(r)
            for pt, (_, r) in zip([p for p in pts_e if p.omega > 0], ref, strict=True)
        )
    assert len(iv_f) == 1 and len(iv_e) == 1
    e_iv_f = abs(iv_f[0].upper_float - rho_k1) / rho_k1
    e_iv_e = abs(iv_e[0].upper_float - rho_k1) / rho_k1
    gm, _pm, _sm, wpc, _wgc, _wms = control.stability_margins(G)
    e_gm = abs(gm - rho_k1) / rho_k1
    e_wpc = abs(wpc - w_ref[0]) / w_ref[0]

    # ---- root_locus_map's default gains around the first crossing
    rlm = control.root_locus_map(G)
    gains = np.asarray(rlm.gains, dtype=float)
    i = int(np.searchsorted(gains, rho_k1))
    g_lo, g_hi = gains[i - 1], gains[i]
    nearest = float(np.min(np.abs(gains - rho_k1)) / rho_k1)
    loci = np.asarray(rlm.loci)
    re_lo, re_hi = np.max(loci[i - 1].real), np.max(loci[i].real)

    # ---- report
    rows = [
        ("RootLocus float path (critical_points + stability_intervals)", t_float),
        ("RootLocus exact path, sympy cache cleared before each call", t_exact_cold),
        ("RootLocus exact path, sympy cache warm (same polynomial again)", t_exact),
        ("control.root_locus_map(G) (default gains)", t_rlm),
        ("control.stability_margins(G)", t_sm),
    ]
    print(f"G = 1/(p(p+1)...(p+{N_POLES - 1})), class [{N_POLES}; 0]; python-control "
          f"{control.__version__}, numpy {np.__version__}, sympy {sp.__version__}")
    print()
    print(f"{'timing (best of repeats, per call)':<64}{'time':>12}")
    for name, t in rows:
        print(f"{name:<64}{t * 1e3:>10.3f} ms")
    print()
    print(f"{'ratio':<64}{'×':>12}")
    ratios = [
        ("root_locus_map / RootLocus float", t_rlm / t_float),
        ("root_locus_map / RootLocus exact (cold)", t_rlm / t_exact_cold),
        ("stability_margins / RootLocus float", t_sm / t_float),
        ("stability_margins / RootLocus exact (cold)", t_sm / t_exact_cold),
    ]
    for name, r in ratios:
        print(f"{name:<64}{r:>12.2f}")
    print()
    print(f"{'accuracy vs 50-digit mpmath (max relative error)':<64}{'error':>12}")
    acc = [
        ("float path: omega_k (5 crossings)", ew_f),
        ("float path: rho_k", er_f),
        ("float path: interval end rho_k1", e_iv_f),
        ("exact path, float views: omega_k", ew_e),
        ("exact path, float views: rho_k", er_e),
        ("exact path, float view: interval end rho_k1", e_iv_e),
        ("exact path, exact rho_k evaluated to 50 digits", float(exact_err)),
        ("stability_margins: gain margin vs rho_k1", e_gm),
        ("stability_margins: phase crossover vs omega_k1", e_wpc),
    ]
    for name, e in acc:
        print(f"{name:<64}{e:>12.2e}")
    print()
    print(f"root_locus_map default gains: {gains.size} values; rho_k1 = {rho_k1:.10g} lies "
          f"between gains {g_lo:.6g} and {g_hi:.6g}")
    print(f"  bracket width {(g_hi - g_lo) / rho_k1:.3g} × rho_k1; nearest gain "
          f"{nearest:.3g} × rho_k1 away; max Re(root) {re_lo:+.3g} -> {re_hi:+.3g}")
    print()
    targets = [
        ("float path ≥ 100× faster than root_locus_map", t_rlm / t_float >= 100),
        ("float path not slower than stability_margins", t_float <= t_sm),
        ("relative error ≤ 1e-10 (float path)", max(ew_f, er_f, e_iv_f) <= 1e-10),
        ("relative error ≤ 1e-10 (exact path)", max(ew_e, er_e, e_iv_e) <= 1e-10),
        ("exact path (cold) ≥ 100× faster than root_locus_map", t_rlm / t_exact_cold >= 100),
        ("exact path (cold) not slower than stability_margins", t_exact_cold <= t_sm),
    ]
    for name, ok in targets:
        print(f"{'PASS' if ok else 'miss'}  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
