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
# executes each notebook once. Every test that starts kernels is in the xdist group "kernels",
# so this session fixture is built on that one worker only.
import pytest  # noqa: E402


@pytest.fixture(scope="session")
def book_build(tmp_path_factory: pytest.TempPathFactory):
    """The test book, built with every notebook executed afresh; returns its output folder.

    ``<out>/_build/html`` holds the pages, ``<out>/_build/jupyter_execute/notebooks`` the
    executed notebooks (written by myst-nb).
    """
    from bookbuild import build

    out = tmp_path_factory.mktemp("book")
    res = build(out, execute="force")
    log = res.stdout + res.stderr
    assert res.returncode == 0, f"jupyter-book build -W failed:\n{log[-8000:]}"
    assert "build succeeded" in log
    # Sphinx warnings ("file: WARNING: ..."); -W already makes them fatal. The kernel's own
    # "[IPKernelApp] WARNING | ..." notices on stderr are not Sphinx warnings.
    sphinx_warnings = [ln for ln in log.splitlines()
                       if "WARNING:" in ln and not ln.startswith("[IPKernelApp]")]
    assert not sphinx_warnings, sphinx_warnings[:20]
    return out


# ----------------------------------------------------------------------------- scheduling
# `make test` runs on 2 workers with `--dist loadgroup`: the group "kernels" (the book build
# and everything that reads it) goes to one worker as one unit. The longest ungrouped tests
# (the perturbed-numerics nbval runs, one per notebook) are moved to the front of the
# collection so that the other worker starts them at once, in parallel with the book build,
# instead of leaving them as a tail; the many short tests then fill both workers.
_FIRST = ("test_notebook_nbval_perturbed_numerics",)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    items.sort(key=lambda item: not item.name.startswith(_FIRST))
