"""Benchmark: the chapter-1 widgets stay interactive (median compute + redraw ≤ 100 ms).

Run: ``.venv/bin/python benchmarks/bench_bendrikov1971_widgets.py``

For each widget of chapter 1 (``rootstab_lib.chapters.ch1_root_trajectories``) we time, over a
sweep of slider positions, what one slider move costs in the live front end: the pure compute
function (through ``safe_compute``), building the plotly figure (``viz.figure``) and
serialising it to the JSON the browser redraws from (``plotly.io.to_json``).  The first call of
each widget (imports, caches) is excluded; the median over the sweep is compared with the 100 ms
target.  Exit status 1 if a median exceeds it.
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np
import plotly.io as pio

from rootstab_lib.chapters import ch1_root_trajectories as ch1
from rootstab_lib.papers.bendrikov1971 import PRINTED_ROWS
from rootstab_lib.viz import figure, safe_compute

TARGET_MS = 100.0


def _time(compute, params: list[dict]) -> list[float]:
    out = []
    safe_compute(compute, **params[0])  # warm-up: imports and caches
    for p in params:
        t0 = time.perf_counter()
        fr = safe_compute(compute, **p)
        pio.to_json(figure(fr), validate=False)
        out.append((time.perf_counter() - t0) * 1e3)
    return out


def main() -> int:
    cases = {
        "family31_frame (z slider)": (ch1.family31_frame,
                                      [{"z": float(z)} for z in np.linspace(-8, 0, 41)]),
        "rho_slider_frame ex32 (ρ slider)": (ch1.rho_slider_frame,
                                             [{"system": "ex32", "rho": float(r)}
                                              for r in np.linspace(-1, 6, 41)]),
        "rho_slider_frame ex41 (ρ slider)": (ch1.rho_slider_frame,
                                             [{"system": "ex41", "rho": float(r)}
                                              for r in np.linspace(-100, 3000, 41)]),
        "table_checker_frame (class menu)": (ch1.table_checker_frame,
                                             [{"cls": f"{k[0]};{k[1]}"} for k in PRINTED_ROWS]),
    }
    worst = 0.0
    print(f"{'widget':36s} {'median ms':>10s} {'max ms':>8s}  (target median ≤ {TARGET_MS:g} ms)")
    for name, (fn, params) in cases.items():
        ts = _time(fn, params)
        med = statistics.median(ts)
        worst = max(worst, med)
        print(f"{name:36s} {med:10.1f} {max(ts):8.1f}")
    ok = worst <= TARGET_MS
    print("PASS" if ok else "FAIL", f"(worst median {worst:.1f} ms)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
