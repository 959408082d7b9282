"""Benchmark: `max_stability_degree` (the algebraic method of chapter 4) vs the root search and
the direct minimiser.

Run:  .venv/bin/python benchmarks/bench_three_mass.py [--starts 16] [--refine 8] [--random 5]

For each plant (the paper's unit plant, plants on both sides of t0 and seeded random plants)
it reports
* the time of `max_stability_degree(masses, stiffnesses)` (target: <= 1 s per plant; the
  first call also pays the one-off sympy derivation, reported separately);
* the time and result of the direct numerical minimisation of the closed-loop spectral
  abscissa over the 7 controller parameters (`direct_minimisation`: non-smooth BFGS from
  `--starts` random starts + `--refine` restarts from the best point);
* the ratio of the two times, and the gap between the direct result (re-evaluated with
  40-digit roots) and the quadruple-pair optimum — which must never be negative;
* the time and gap of the root-parameterised search (`root_search`, every root structure,
  4 starts each; exact abscissae): it must reach the optimum to 1e-10 and never beat it.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from rootstab_lib.abscissa import abscissa
from rootstab_lib.models import three_mass as tm


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--starts", type=int, default=16)
    ap.add_argument("--refine", type=int, default=8)
    ap.add_argument("--random", type=int, default=5)
    ap.add_argument("--seed", type=int, default=2014)
    args = ap.parse_args()

    t_first = time.perf_counter()
    tm.max_stability_degree([1, 1, 1], [1, 1, 1])
    t_first = time.perf_counter() - t_first

    plants = [("paper (all 1)", [1, 1, 1], [1, 1, 1]),
              ("stiff base k1=10", [1, 1, 1], [10, 1, 1]),
              ("k1=30", [1, 1, 1], [30, 1, 1]),
              ("mixed", [2, 1, 0.5], [1, 3, 1])]
    rng = np.random.default_rng(args.seed)
    for i in range(args.random):
        m = np.round(np.exp(rng.uniform(-1.5, 1.5, 3)), 3).tolist()
        k = np.round(np.exp(rng.uniform(-1.5, 1.5, 3)), 3).tolist()
        plants.append((f"random {i}", m, k))

    print(f"first call (one-off sympy derivation + lambdify): {t_first:.2f} s")
    head = (f"{'plant':18s} {'t':>7s} {'case':>4s} {'optimum':>10s} {'t_alg [ms]':>10s} "
            f"{'direct':>10s} {'gap':>9s} {'t_direct [s]':>12s} {'ratio':>8s} "
            f"{'root gap':>9s} {'t_root [s]':>10s}")
    print(head)
    print("-" * len(head))
    ratios, worst_alg, never_beaten, root_ok = [], 0.0, True, True
    for name, m, k in plants:
        reps = 5
        t0 = time.perf_counter()
        for _ in range(reps):
            r = tm.max_stability_degree(m, k)
        t_alg = (time.perf_counter() - t0) / reps
        worst_alg = max(worst_alg, t_alg)
        t1 = time.perf_counter()
        res = tm.direct_minimisation(r.plant, n_starts=args.starts, refine=args.refine,
                                     seed=args.seed)
        t_dir = time.perf_counter() - t1
        exact = float(abscissa(res.coeffs.tolist(), dps=40))
        gap = exact - r.abscissa
        never_beaten &= gap >= -1e-6
        ratios.append(t_dir / t_alg)
        t2 = time.perf_counter()
        rs = tm.root_search(r.t)
        t_root = time.perf_counter() - t2
        root_gap = rs.abscissa * r.sqrt_a - r.abscissa
        root_ok &= abs(root_gap) <= 1e-10 * r.sqrt_a
        print(f"{name:18s} {r.t:7.4f} {r.case:4d} {r.abscissa:10.5f} {1e3 * t_alg:10.2f} "
              f"{exact:10.5f} {gap:+9.1e} {t_dir:12.2f} {t_dir / t_alg:8.0f} "
              f"{root_gap:+9.1e} {t_root:10.2f}")
    print()
    print(f"max_stability_degree: worst {1e3 * worst_alg:.1f} ms per plant "
          f"(target <= 1000 ms: {'met' if worst_alg <= 1.0 else 'NOT met'})")
    print(f"direct minimiser / algebraic method time ratio: median {np.median(ratios):.0f}x, "
          f"min {min(ratios):.0f}x, max {max(ratios):.0f}x")
    print(f"direct minimiser never beats the quadruple pair: {never_beaten}")
    print(f"root search reaches the quadruple pair to 1e-10 and never beats it: {root_ok}")
    return 0 if never_beaten and root_ok and worst_alg <= 1.0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
