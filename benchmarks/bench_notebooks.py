"""Budget: each chapter notebook executes top to bottom in <= 25 s on 2 cores (DEVELOPING.md).

Times are not asserted in notebooks or tests (a loaded machine took 68 s for a 25 s budget);
they live here. Executes every notebook of notebooks/ once with nbclient (the executor of the
book build and of nbval) in a fresh kernel, and prints its wall time against the budget.

    .venv/bin/python benchmarks/bench_notebooks.py [notebooks/01_….ipynb ...]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
BUDGET_S = 25.0


def run(path: Path) -> float:
    nb = nbformat.read(path, as_version=4)
    t0 = time.perf_counter()
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    return time.perf_counter() - t0


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] or sorted((ROOT / "notebooks").glob("*.ipynb"))
    worst = 0.0
    print(f"{'notebook':32s} {'time (s)':>9s} {'budget':>7s} {'ratio':>6s}")
    for p in paths:
        t = run(p)
        worst = max(worst, t / BUDGET_S)
        print(f"{p.stem:32s} {t:9.1f} {BUDGET_S:7.0f} {t / BUDGET_S:6.2f}")
    print(f"worst ratio to the budget: {worst:.2f} ({'within' if worst <= 1 else 'OVER'} budget)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
