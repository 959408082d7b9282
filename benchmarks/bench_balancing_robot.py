"""Benchmark: chapter 3 (Golubev 2003) — saturated simulation and widget updates.

Run: ``.venv/bin/python benchmarks/bench_balancing_robot.py``

Targets (issue 5): one 10-second simulation of the nonlinear robot with the saturated voltage
(4.5) in ≤ 0.2 s; every widget update (compute through ``safe_compute`` + plotly figure +
JSON serialisation, as the live front end does) with a median ≤ 100 ms.  The first call (sympy
derivation and lambdify, ~1 s, cached per process) is excluded.  Exit status 1 if a target is
missed.
"""

from __future__ import annotations

import math
import statistics
import sys
import time

import numpy as np
import plotly.io as pio

from rootstab_lib.chapters import ch3_balancing_robot as ch3
from rootstab_lib.models import balancing_robot as br
from rootstab_lib.papers import golubev2003 as gp
from rootstab_lib.viz import figure, safe_compute

SIM_TARGET_S = 0.2
WIDGET_TARGET_MS = 100.0


def bench_simulation() -> list[tuple[str, float, int]]:
    p = br.RobotParams()
    _, _, k1 = br.gains_k4_zero(p, gp.POLES_SET1_BAR)
    k2 = br.voltage_gains(p, gp.POLES_SET2)
    br.simulate(p, k2, {"alpha": 1e-3}, 1.0)  # warm-up: derivation + lambdify
    cases = [("set 1, α0 = 0.0010 rad", k1, 1e-3), ("set 2, α0 = 0.0029 rad", k2, 2.9e-3),
             ("set 2, α0 = 0.0040 rad (falls)", k2, 4e-3)]
    out = []
    for name, k, a0 in cases:
        times = []
        for _ in range(7):
            t0 = time.perf_counter()
            r = br.simulate(p, k, {"alpha": a0}, 10.0)
            times.append(time.perf_counter() - t0)
        sat = float(np.mean(np.abs(r.V) > p.u0))
        out.append((f"{name}: {'falls' if r.fell else 'recovers'}, saturated at "
                    f"{100 * sat:.0f}% of the steps", statistics.median(times), r.nfev))
    return out


def bench_widgets() -> list[tuple[str, float, float]]:
    sweeps = {
        "gains_frame": (ch3.gains_frame, ch3.GAINS_LAYOUT,
                        [{"scale": s, "spacing": d, "k4_zero": z, "alpha0": math.radians(0.1)}
                         for s in (0.2, 0.5, 1.0, 2.0, 5.0) for d in (0.0, 0.01, 0.3)
                         for z in (False, True)]),
        "f_gamma_frame": (ch3.f_gamma_frame, None,
                          [{"j": j, "gamma": g} for j in (0.1, 3.0, 300.0, 1000.0)
                           for g in (-1000.0, -10.0, 0.0, 50.0)]),
        "strip_frame": (ch3.strip_frame, None, [{"c2": c} for c in np.linspace(0, 2, 21)]),
    }
    out = []
    for name, (compute, layout, params) in sweeps.items():
        safe_compute(compute, **params[0])
        times = []
        for kw in params:
            t0 = time.perf_counter()
            fr = safe_compute(compute, **kw)
            pio.to_json(figure(fr, layout), validate=False)
            times.append(1e3 * (time.perf_counter() - t0))
        out.append((name, statistics.median(times), max(times)))
    return out


def main() -> int:
    ok = True
    print("10-second saturated simulations (median of 7 runs; target ≤ 0.2 s):")
    for name, t, nfev in bench_simulation():
        flag = "OK " if t <= SIM_TARGET_S else "SLOW"
        ok &= t <= SIM_TARGET_S
        print(f"  {flag} {name:62s} {t * 1e3:7.1f} ms  ({nfev} RHS evaluations)")
    print("widget updates (compute + figure + JSON; target median ≤ 100 ms):")
    for name, med, mx in bench_widgets():
        flag = "OK " if med <= WIDGET_TARGET_MS else "SLOW"
        ok &= med <= WIDGET_TARGET_MS
        print(f"  {flag} {name:16s} median {med:7.1f} ms   max {mx:7.1f} ms")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
