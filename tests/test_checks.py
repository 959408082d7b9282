"""rootstab_lib.checks: the registry re-checks every record of rootstab_lib.papers.

One test per record (ids = registry keys ``<paper>/<record>``): the verdict the library
computes must be the verdict the record expects — a printed number ``reproduced`` /
``truncated`` / ``differs`` at the printed precision, a printed formula ``verified`` or, for a
known misprint, ``misprint`` (found *wrong* by its check) with its erratum linked.  Exact
formula checks compare sympy residuals with 0 exactly; no tolerance is involved.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
import sympy as sp

from rootstab_lib import checks
from rootstab_lib.checks import CheckResult, Outcome, check, check_paper, parse, record, records
from rootstab_lib.checks import golubev2003 as gc
from rootstab_lib.papers import PAPERS, Printed, PrintedFormula, load_paper

# One xdist worker computes each paper's registry once (it is cached per process): spread over
# two workers, each would recompute the four registries (about 30 s of CPU).
pytestmark = pytest.mark.xdist_group("checks")

LIB = Path(__file__).resolve().parent.parent / "rootstab_lib"
KEYS = list(records())


@pytest.mark.parametrize("key", KEYS, ids=KEYS)
def test_record(key: str) -> None:
    r = check(key)
    assert isinstance(r, CheckResult) and r.key == key
    assert r.ok, f"{key}: expected {r.expected}, computed {r.verdict} ({r.note}; {r.computed!r})"
    if r.verdict in ("differs", "misprint"):
        paper = key.split("/", 1)[0]
        keys = {e.key for e in load_paper(paper).ERRATA}
        assert r.erratum in keys, f"{key}: erratum {r.erratum!r} is not an erratum of {paper}"


def test_registry_covers_every_record_of_every_paper() -> None:
    """Every Printed and PrintedFormula record of papers/ is in the registry, once."""
    n = 0
    for paper in PAPERS:
        module = load_paper(paper)
        n += len(module.PRINTED) + len(getattr(module, "FORMULAS", {}))
        assert all(isinstance(r, Printed) for r in module.PRINTED.values())
        assert all(isinstance(r, PrintedFormula) for r in getattr(module, "FORMULAS", {}).values())
    assert len(KEYS) == len(set(KEYS)) == n
    # every paper has formula records, and misprints among them
    for paper in PAPERS:
        formulas = load_paper(paper).FORMULAS.values()
        assert any(f.expected == "misprint" for f in formulas), paper


def test_misprints_are_checked_wrong_and_linked() -> None:
    """A printed formula known to be a misprint is found wrong by its check (not skipped)."""
    for key in ("borovoy1990/3.2-B", "bendrikov1971/table4.5;3.E", "bendrikov1971/eq9.c_i",
                "golubev2003/6.3-printed", "koryukin2014/link1_normalised_printed"):
        r = check(key)
        assert (r.verdict, r.expected) == ("misprint", "misprint") and r.erratum, key
    # the residual of the misprinted B of (3.2) is not zero; with a3 it is
    assert check("koryukin2014/link1_normalised_printed").residual != 0
    assert check("koryukin2014/link2_normalised_printed").residual == 0


def test_printed_results_carry_the_difference() -> None:
    r = check("bendrikov1971/ex12_0.rho_k3")
    assert r.kind == "printed" and r.verdict == "differs"
    assert r.residual == pytest.approx(r.computed - 1.27e9, rel=1e-15)
    assert r.computed / 1.27e9 > 9  # the factor of ten of the erratum


def test_errata_report_lists_the_records() -> None:
    md = checks.errata_report("bendrikov1971")
    assert "`bendrikov1971/table4.5;3.E`" in md and "Traceback" not in md
    assert md.startswith(f"{len(load_paper('bendrikov1971').ERRATA)} errata recorded.")
    assert checks.errata_records("koryukin2014")["koryukin-4.19-K8"] == [
        "koryukin2014/K8", "koryukin2014/c2"]


def test_results_table() -> None:
    t = checks.results_table(check_paper("golubev2003")[:2])
    assert t.splitlines()[0] == "| where | printed | verdict | check |"
    assert len(t.splitlines()) == 4
    with pytest.raises(TypeError, match="results"):
        checks.results_table(["x"])  # type: ignore[list-item]


def test_parse() -> None:
    x = sp.Symbol("x")
    f = PrintedFormula("k", "(1)", "$x^2$", expr="x**2 + Rational(1, 3)")
    assert parse(f, {"x": x}) == x**2 + sp.Rational(1, 3)
    with pytest.raises(ValueError, match="symbols"):
        parse(f, {})
    with pytest.raises(ValueError, match="rec"):
        parse(PrintedFormula("k", "(1)", "claim"), {})
    with pytest.raises(TypeError, match="rec"):
        parse("x**2", {"x": x})  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="symbols"):
        parse(f, [x])  # type: ignore[arg-type]


@pytest.mark.parametrize(("bad", "exc"), [
    (None, TypeError), (3, TypeError), ("borovoy1990", ValueError), ("nosuch/x", ValueError),
    ("borovoy1990/nosuchkey", ValueError)])
def test_bad_keys(bad: object, exc: type) -> None:
    with pytest.raises(exc, match="key"):
        check(bad)  # type: ignore[arg-type]
    with pytest.raises(exc, match="key"):
        record(bad)  # type: ignore[arg-type]


@pytest.mark.parametrize(("bad", "exc"), [(None, TypeError), ("nosuch", ValueError)])
def test_bad_paper(bad: object, exc: type) -> None:
    fns = (check_paper, checks.errata_report, checks.errata_records)
    for fn in fns + ((records,) if bad is not None else ()):  # records(None): every paper
        with pytest.raises(exc, match="paper"):
            fn(bad)  # type: ignore[arg-type]


def test_printed_formula_validation() -> None:
    with pytest.raises(ValueError, match="expected"):
        PrintedFormula("k", "(1)", "x", expected="wrong")
    with pytest.raises(ValueError, match="erratum"):
        PrintedFormula("k", "(1)", "x", expected="misprint")
    with pytest.raises(ValueError, match="key"):
        PrintedFormula("", "(1)", "x")
    assert Outcome("verified").residual is None


# ----------------------------------------------------------------------- Golubev §1–§6
def test_derivation_residuals_zero():
    r = gc.derivation_residuals()
    assert len(r) == 10
    assert all(v == 0 for v in r.values()), {k: v for k, v in r.items() if v != 0}


def test_check_paper_reports_borovoys_formula_checks_step_by_step():
    from rootstab_lib.checks import borovoy1990 as cb

    fresh = not cb._OUTCOMES           # checked in this call, or kept from an earlier one
    steps: list[tuple[int, int]] = []
    res = check_paper("borovoy1990", progress=lambda done, total: steps.append((done, total)))
    n = len(records("borovoy1990"))
    assert n == len(load_paper("borovoy1990").FORMULAS)   # formulas only: one step each
    assert steps == ([(i, n) for i in range(1, n + 1)] if fresh else [(n, n)])
    assert res == check_paper("borovoy1990")               # the callback changes nothing


def test_check_paper_reports_after_each_record_when_the_module_does_not(monkeypatch):
    monkeypatch.setattr(checks, "check", lambda key: key)  # only the reporting is under test
    steps: list[tuple[int, int]] = []
    out = check_paper("koryukin2014", progress=lambda done, total: steps.append((done, total)))
    n = len(records("koryukin2014"))
    assert out == list(records("koryukin2014")) and steps == [(i, n) for i in range(1, n + 1)]
    with pytest.raises(TypeError, match="progress"):
        check_paper("koryukin2014", progress=3)


def test_residual_zero_tests_agree_with_simplify():
    """``_residual``'s exact zero tests (rational-function field, expand/cancel, sin = tan cos)
    decide what ``sp.simplify`` decides: 0 for identities, simplify's result otherwise."""
    x, y = sp.symbols("x y", positive=True)
    assert gc._residual((x**2 - y**2) / (x - y) - (x + y)) == 0          # the field
    assert gc._residual(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1) == 0        # not rational
    assert gc._residual(sp.sqrt(x) ** 2 - x) == 0
    for e in (x / (x + 1) - 1, sp.sin(x) - x):
        assert gc._residual(e) == sp.simplify(e) != 0


def test_design_residuals_zero():
    fresh = not gc._DESIGN             # derived in this call, or kept from an earlier one
    steps: list[tuple[int, int]] = []
    r = gc.design_residuals(progress=lambda done, total: steps.append((done, total)))
    n = len(load_paper("golubev2003")._DESIGN_STEPS)
    assert list(r) == list(load_paper("golubev2003")._DESIGN_STEPS)   # the progress total
    # one call per design step while they are derived; once, full, when they are kept
    assert steps == ([(i, n) for i in range(1, n + 1)] if fresh else [(n, n)])
    assert gc.design_residuals() is r
    assert len(r) >= 50
    assert all(v == 0 for v in r.values()), [k for k, v in r.items() if v != 0]


# ----------------------------------------------------------------------- import direction
def _imports(path: Path) -> set[str]:
    """Every rootstab_lib module imported anywhere in a file (top level or in functions)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return {m for m in out if m.startswith("rootstab_lib")}


def test_papers_import_nothing_from_the_library() -> None:
    """papers/ is data: it imports only the standard library and papers/ itself."""
    for f in (LIB / "papers").glob("*.py"):
        assert all(m.startswith("rootstab_lib.papers") for m in _imports(f)), f.name
        text = f.read_text()
        assert "import sympy" not in text and "import numpy" not in text, f.name


def test_models_do_not_import_papers_or_checks() -> None:
    """models → generic only.  The one exception, models.bendrikov1971.table_checker_frame (a
    widget frame, which moves to chapters/), imports them inside the function."""
    for f in (LIB / "models").glob("*.py"):
        tree = ast.parse(f.read_text())
        for node in tree.body:  # module level
            if isinstance(node, ast.ImportFrom) and node.module:
                assert not node.module.startswith(("rootstab_lib.papers", "rootstab_lib.checks")), \
                    f.name
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef) and node.name != "table_checker_frame":
                for sub in ast.walk(node):
                    if isinstance(sub, ast.ImportFrom) and sub.module:
                        assert not sub.module.startswith(("rootstab_lib.papers",
                                                          "rootstab_lib.checks")), \
                            (f.name, node.name)


# ----------------------------------------------------------------------- Bendrikov helpers
def test_axis_distance_validation_and_zero_of_psi() -> None:
    from rootstab_lib.checks import bendrikov1971 as C

    with pytest.raises(ValueError, match="omega"):
        C.axis_distance([1, 3, 2, 0], [1, 5], 0.0)
    with pytest.raises(ValueError, match="omega"):
        C.axis_distance([1, 3, 2, 0], [1, 5], float("nan"))
    with pytest.raises(TypeError, match="omega"):
        C.axis_distance([1, 3, 2, 0], [1, 5], "1")  # type: ignore[arg-type]
    # Ψ = p² + 1 vanishes at j: no ρ puts a root of p³ + 1 + ρ(p² + 1) there ...
    assert C.axis_distance([1, 0, 0, 1], [1, 0, 1], 1.0) == (float("inf"), float("inf"))
    # ... but every ρ does for Φ = p³ + p (Φ(j) = 0 too)
    assert C.axis_distance([1, 0, 1, 0], [1, 0, 1], 1.0) == (0.0, 0.0)
