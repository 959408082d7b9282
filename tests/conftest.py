"""Shared test settings.

Hypothesis: ONE profile governs every property test (no test sets its own ``max_examples``):

* ``dev`` (``make test`` on a developer's machine): 40 examples per test, random seeds, so
  that repeated local runs explore new cases;
* ``ci`` (set by ``.ci/run``): the same count, **derandomized**, so that a red CI reproduces
  byte for byte with ``HYPOTHESIS_PROFILE=ci make test``;
* ``thorough``: 400 examples, for a long local search.

``deadline=None`` because exact sympy arithmetic has a variable cost; the two health checks are
suppressed because several strategies filter (``assume``) on exact predicates by design.
Select a profile with ``HYPOTHESIS_PROFILE=<name> make test``.
"""

import os

from hypothesis import HealthCheck, settings

_COMMON = dict(deadline=None, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.register_profile("dev", max_examples=40, **_COMMON)
settings.register_profile("ci", max_examples=40, derandomize=True, **_COMMON)
settings.register_profile("thorough", max_examples=400, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))


# ----------------------------------------------------------------------------- the book build
# One build per test session, shared by tests/test_book.py (HTML, browser) and
# tests/test_notebooks.py (the executed notebooks compared with the stored ones): `make test`
# executes each notebook once. Under xdist the build is shared by the workers: the first worker
# that needs it builds it under a file lock in the session's common temporary folder; a worker
# that comes later waits for the lock and reuses the result (or its failure).
import fcntl  # noqa: E402

import pytest  # noqa: E402


def _build_book(out):
    from bookbuild import build

    res = build(out, execute="force")
    log = res.stdout + res.stderr
    problems = []
    if res.returncode != 0 or "build succeeded" not in log:
        problems.append(f"jupyter-book build -W failed:\n{log[-8000:]}")
    # Sphinx warnings ("file: WARNING: ..."); -W already makes them fatal. The kernel's own
    # "[IPKernelApp] WARNING | ..." notices on stderr are not Sphinx warnings.
    sphinx_warnings = [ln for ln in log.splitlines()
                       if "WARNING:" in ln and not ln.startswith("[IPKernelApp]")]
    if sphinx_warnings:
        problems.append("Sphinx warnings:\n" + "\n".join(sphinx_warnings[:20]))
    return "\n".join(problems)


@pytest.fixture(scope="session")
def book_build(tmp_path_factory: pytest.TempPathFactory, request: pytest.FixtureRequest):
    """The test book, built with every notebook executed afresh; returns its output folder.

    ``<out>/_build/html`` holds the pages, ``<out>/_build/jupyter_execute/notebooks`` the
    executed notebooks (written by myst-nb). Built once per session, also under xdist.
    """
    base = tmp_path_factory.getbasetemp()
    if hasattr(request.config, "workerinput"):  # an xdist worker: share with the others
        base = base.parent
    out = base / "shared-book"
    with open(base / "shared-book.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        status = base / "shared-book.status"
        if not status.exists():
            out.mkdir(exist_ok=True)
            status.write_text(_build_book(out) or "ok")
    result = status.read_text()
    assert result == "ok", result
    return out


# ----------------------------------------------------------------------------- scheduling
# `make test` runs on 2 workers (`-n 2 --dist loadgroup`), which take tests from the front of
# one queue. The queue is ordered so that the two workers stay busy until the end: first the
# test that starts the book build (one worker builds for ~2-3 min), then the JupyterLab runs
# (tests/test_jupyterlab.py, one per chapter, 0.3-1 min each, the perturbed-numerics pass: they
# need no book, so the other worker runs them meanwhile), then the short tests, and last the
# tests that read the built book (browser checks), which both workers then share.
_BUILD_STARTER = "test_book_lists_every_page_of_the_toc"
_EARLY = ("test_chapter_runs_in_jupyterlab", "test_an_error_inside_a_widget_callback")
_LONGEST_OF_THE_BOOK = ("test_a_fresh_venv", "test_static_widget_twin")  # then the many short


def _rank(item: pytest.Item) -> int:
    if item.name == _BUILD_STARTER:
        return 0
    if item.name.startswith(_EARLY):
        return 1
    if {"book_build", "built_book"} & set(getattr(item, "fixturenames", ())):
        return 3 if item.name.startswith(_LONGEST_OF_THE_BOOK) else 4
    return 2


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    items.sort(key=_rank)


# ----------------------------------------------------------------------------- the browser
# Debian's chromium, driven by Playwright with executable_path (never `playwright install`);
# shared by tests/test_book.py (the built pages) and tests/test_jupyterlab.py (JupyterLab).
import shutil  # noqa: E402
from pathlib import Path  # noqa: E402

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync"]


@pytest.fixture(scope="module")
def browser():
    """A headless Chromium for the module's tests (fails, naming the fix, if it is missing)."""
    if not Path(CHROMIUM).exists():
        pytest.fail(f"Debian chromium not found at {CHROMIUM} (.ci/run installs it with apt-get)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True)
        yield b
        b.close()
