"""Benchmark: the stability atlas of Borovoy 1990 at 400 x 400 points of the (gamma3, r) plane.

Analytic route (rootstab_lib.models.manipulator.classify: the crossing equation (3.2), the
crossing values K(z) of (3.1) and the directions (4.2) — closed formulas, vectorised) versus the
brute-force route (a vectorised Routh–Hurwitz test of (1.7) on a grid of K values at every point;
rootstab_lib.poly.is_hurwitz_batch), and, on a random subset, versus the generic root-locus
route (RootLocus.stability_intervals per point).

Classification compared:
* "grid labels": both routes sampled on the same K grid, each point labelled by the pattern of
  stable runs along the grid (none / all / (0,a) / (0,a)u(b,inf) / (b,inf) / (b,a)); the
  analytic intervals are evaluated on the grid.  Identical classification = equal labels;
* "exact labels": analytic kind vs the kind rebuilt from RootLocus's intervals (subset).

Run:  .venv/bin/python benchmarks/bench_manipulator_atlas.py [--n 400] [--nk 600]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rootstab_lib.models.manipulator import (
    LABELS,
    Plant,
    ab_coefficients,
    classify,
    classify_by_rootlocus,
    slopes,
)
from rootstab_lib.poly import is_hurwitz_batch


def grid(n: int, pl: Plant) -> tuple[np.ndarray, np.ndarray]:
    g3 = np.geomspace(1e-2, 1e2, n)
    G3, U = np.meshgrid(g3, np.linspace(0.005, 1.0, n))
    R = U * 1.25 * slopes(pl, G3).l8
    return G3, R


def analytic(pl: Plant, G3: np.ndarray, R: np.ndarray) -> dict:
    return classify(pl, np.ones_like(R), R, G3)


def run_labels(mask: np.ndarray) -> np.ndarray:
    """Label of each row's stable-run pattern on the K grid (codes of LABELS)."""
    P, N = mask.shape
    starts = mask & ~np.concatenate([np.zeros((P, 1), bool), mask[:, :-1]], axis=1)
    runs = starts.sum(axis=1)
    first, last = mask[:, 0], mask[:, -1]
    out = np.zeros(P, dtype=np.int8)                    # none
    one = runs == 1
    out[one & first & last] = LABELS.index("all")
    out[one & first & ~last] = LABELS.index("low")
    out[one & ~first & last] = LABELS.index("high")
    out[one & ~first & ~last] = LABELS.index("band")
    out[(runs == 2) & first & last] = LABELS.index("two")
    out[runs > 2] = -1
    out[(runs == 2) & ~(first & last)] = -1
    return out


def brute_force(pl: Plant, G3: np.ndarray, R: np.ndarray, Ks: np.ndarray,
                chunk: int = 2000) -> np.ndarray:
    g3, r = G3.ravel(), R.ravel()
    a1, a2, a3, b1, b2, b3 = ab_coefficients(pl, np.ones_like(r), r, g3)
    a1 = np.broadcast_to(a1, r.shape)
    mask = np.zeros((r.size, Ks.size), bool)
    for s in range(0, r.size, chunk):
        sl = slice(s, s + chunk)
        n = r[sl].size
        C = np.empty((n, Ks.size, 6))
        C[..., 0] = 1.0
        C[..., 1] = a1[sl, None]
        C[..., 2] = a2[sl, None] + Ks
        C[..., 3] = a3[sl, None] + Ks * b1
        C[..., 4] = Ks * b2[sl, None]
        C[..., 5] = Ks * b3[sl, None]
        mask[sl] = is_hurwitz_batch(C.reshape(-1, 6)).reshape(n, Ks.size)
    return mask


def analytic_on_grid(c: dict, Ks: np.ndarray) -> np.ndarray:
    code = c.code.ravel()
    Km, Kp = c.K_minus.ravel()[:, None], c.K_plus.ravel()[:, None]
    K = Ks[None, :]
    with np.errstate(invalid="ignore"):
        m = np.zeros((code.size, Ks.size), bool)
        for lab in ("all", "all_but_point"):
            m |= (code == LABELS.index(lab))[:, None] & np.ones_like(K, bool)
        m |= (code == LABELS.index("low"))[:, None] & (K < Km)
        m |= (code == LABELS.index("two"))[:, None] & ((K < Km) | (K > Kp))
        m |= (code == LABELS.index("high"))[:, None] & (K > Kp)
        m |= (code == LABELS.index("band"))[:, None] & (K > Kp) & (K < Km)
    return m


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=400)
    ap.add_argument("--nk", type=int, default=600)
    ap.add_argument("--subset", type=int, default=1500)
    args = ap.parse_args()
    pl = Plant.dimensionless(0.5, 1.0)
    G3, R = grid(args.n, pl)
    Ks = np.geomspace(1e-5, 1e5, args.nk)

    analytic(pl, G3[:5, :5], R[:5, :5])                 # warm-up
    reps = 5
    t0 = time.perf_counter()
    for _ in range(reps):
        c = analytic(pl, G3, R)
    ta = (time.perf_counter() - t0) / reps
    t0 = time.perf_counter()
    mask = brute_force(pl, G3, R, Ks)
    tb = time.perf_counter() - t0

    lab_b = run_labels(mask)
    lab_a = run_labels(analytic_on_grid(c, Ks))
    same_grid = int(np.sum(lab_a == lab_b))
    near = np.zeros(lab_a.size, bool)                   # an endpoint within 1e-9 of a grid K
    for key in ("K_minus", "K_plus"):
        e = getattr(c, key).ravel()
        ok = np.isfinite(e)
        near[ok] |= np.min(np.abs(np.log(Ks[None, :] / e[ok, None])), axis=1) < 1e-9
    direct = int(np.sum(c.code.ravel() == lab_b))
    print(f"atlas {args.n} x {args.n} = {R.size} points; brute force: {Ks.size} values of K "
          f"in [1e-5, 1e5] per point ({R.size * Ks.size:.3g} Routh tests)")
    print(f"analytic (closed-form crossings, vectorised): {ta * 1e3:8.1f} ms")
    print(f"brute-force Hurwitz scan over K:               {tb * 1e3:8.1f} ms")
    print(f"speed-up: {tb / ta:.0f}x")
    print(f"identical classification on the common K grid: {same_grid}/{R.size} points "
          f"(mismatches {R.size - same_grid}; of them with an endpoint within 1e-9 of a grid "
          f"value: {int(np.sum((lab_a != lab_b) & near))})")
    print(f"analytic kind == scan-pattern kind directly:   {direct}/{R.size} (differences are "
          f"points whose K_- or K_+ lies outside the scanned range, e.g. next to l1 and l2)")
    counts = {LABELS[k]: int(np.sum(c.code == k)) for k in range(len(LABELS))}
    print("kinds in the atlas:", counts)

    rng = np.random.default_rng(0)
    idx = rng.choice(R.size, size=min(args.subset, R.size), replace=False)
    t0 = time.perf_counter()
    ref = [classify_by_rootlocus(pl, 1.0, float(R.ravel()[i]), float(G3.ravel()[i]))[0]
           for i in idx]
    tr = (time.perf_counter() - t0) / idx.size
    agree = int(np.sum(np.array(ref) == c.code.ravel()[idx]))
    print(f"generic root-locus route on {idx.size} random points: {agree}/{idx.size} identical "
          f"kinds; {tr * 1e3:.2f} ms/point (~{tr * R.size:.0f} s for the whole atlas, "
          f"{tr * R.size / ta:.0f}x the analytic time)")


if __name__ == "__main__":
    main()
