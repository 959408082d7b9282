"""Target (issue 16): a live widget redraws within 150 ms (median per chapter) in JupyterLab.

The latency is end to end, as a student sees it: from a control moved in the browser (a slider's
arrow key, a dropdown's choice, a text box's entry) to its figure redrawn with the new data
(the kernel's computation, the widget messages both ways and the browser's redraw).
``tests/test_jupyterlab.py`` measures it on every ``make test``, but there the two test workers
load both cores (a chapter's moves run while the other worker executes another chapter) and the
kernels run with perturbed numerics; this script runs the same test alone, one chapter after
the other (``-p no:xdist``), with the numerics a student has (``ROOTSTAB_LAB_NUMERICS=native``),
moving each control 3 times (``make test``: 2), and prints the table. Run it on an otherwise
idle machine (it prints the load average first). The latency is measured from the key press on
a control the reader has focused (clicking a control makes JupyterLab activate its cell, once,
~150 ms, not counted) to the frame painted after the redraw:

    .venv/bin/python benchmarks/bench_jupyterlab_latency.py [01_root_trajectories.ipynb ...]

The figures are written to ``benchmarks/results/jupyterlab_latency_bench.json``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results" / "jupyterlab_latency_bench.json"
TARGET_MS = 150.0
SLOW_CELL_S = 5.0


def main(argv: list[str]) -> int:
    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.unlink(missing_ok=True)
    env = dict(os.environ, ROOTSTAB_LAB_NUMERICS="native", ROOTSTAB_LAB_RESULTS=str(RESULTS),
               ROOTSTAB_LAB_MOVES="3",
               ROOTSTAB_LAB_CHAPTERS=",".join(argv) or "all")
    res = subprocess.run([sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-p",
                          "no:xdist", "-q", "-k", "test_chapter_runs_in_jupyterlab",
                          str(ROOT / "tests" / "test_jupyterlab.py")], cwd=ROOT, env=env)
    if not RESULTS.exists():
        print("no figures recorded")
        return 1
    data = json.loads(RESULTS.read_text())
    print(f"\n{'chapter':28s} {'moves':>5s} {'median ms':>9s} {'max ms':>7s} {'target':>6s}"
          f" {'Run All s':>9s} {'slowest cell s':>14s}")
    worst = 0.0
    for chapter, r in sorted(data.items()):
        worst = max(worst, r["median_latency_ms"] / TARGET_MS)
        slow = r["slowest_cells_s"][0] if r["slowest_cells_s"] else float("nan")
        print(f"{Path(chapter).stem:28s} {len(r['moves']):5d} {r['median_latency_ms']:9.1f}"
              f" {r['max_latency_ms']:7.1f} {TARGET_MS:6.0f} {r['run_all_s']:9.1f}"
              f" {slow:14.2f}{'  (over 5 s)' if slow > SLOW_CELL_S else ''}")
    print(f"worst median / target: {worst:.2f} ({'within' if worst <= 1 else 'OVER'} target)")
    print(f"load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    return res.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
