"""rootstab_lib.papers: printed-value records, the comparison verdicts, the errata records."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from rootstab_lib.checks import errata_report
from rootstab_lib.papers import (
    PAPERS,
    Erratum,
    Printed,
    assert_printed,
    compare,
    comparison_table,
    errata_markdown,
    load_paper,
)

TESTS = Path(__file__).resolve().parent


@pytest.mark.parametrize(
    ("printed", "computed", "verdict"),
    [
        ("0.538", 0.53849, "reproduced"),   # rounds to the printed digits
        ("0.538", 0.5385, "reproduced"),    # half-up
        ("0.538", 0.53851, "truncated"),    # rounds to 0.539, chops to 0.538
        ("0.538", 0.5389, "truncated"),
        ("0.538", 0.5371, "differs"),
        ("26.4e6", 26.44e6, "reproduced"),
        ("26.4e6", 26.46e6, "truncated"),
        ("26.4e6", 264e6, "differs"),       # a factor-of-ten misprint
        ("-10", -10.0, "reproduced"),
        ("-10", -10.6, "truncated"),        # chopped towards zero
        ("-10", -11.2, "differs"),
    ],
)
def test_compare_verdicts(printed: str, computed: float, verdict: str) -> None:
    assert compare(Printed("x", "q", printed), computed).verdict == verdict


def test_compare_truncation_of_negative_numbers_is_towards_zero() -> None:
    assert compare(Printed("x", "q", "-0.05"), -0.0559).verdict == "truncated"
    assert compare(Printed("x", "q", "-0.06"), -0.0559).verdict == "reproduced"


def test_printed_record_validation() -> None:
    with pytest.raises(ValueError, match="value"):
        Printed("x", "q", "1,5")
    with pytest.raises(ValueError, match="expected"):
        Printed("x", "q", "1.5", expected="close")
    with pytest.raises(ValueError, match="erratum"):
        Printed("x", "q", "1.5", expected="differs")
    with pytest.raises(ValueError, match="finite"):
        compare(Printed("x", "q", "1.5"), float("nan"))
    with pytest.raises(TypeError, match="real"):
        compare(Printed("x", "q", "1.5"), 1.5 + 1j)


def test_assert_printed_raises_with_both_values() -> None:
    rec = Printed("eq. (16)", "omega_1", "0.538")
    assert assert_printed(rec, 0.5381).verdict == "reproduced"
    with pytest.raises(AssertionError, match=r"printed 0.538, computed 0.6"):
        assert_printed(rec, 0.6)
    rec_bad = Printed("eq. (16)", "rho_1", "264e6", expected="differs", erratum="k")
    assert assert_printed(rec_bad, 26.4e6).verdict == "differs"
    with pytest.raises(AssertionError):
        assert_printed(rec_bad, 264e6)


def test_comparison_table_and_errata_markdown() -> None:
    c = compare(Printed("eq. (16)", "ω", "0.538"), 0.53849)
    table = comparison_table([c])
    assert "| eq. (16) | ω | 0.538 | 0.53849 | reproduced |" in table
    e = Erratum("k1", "eq. (9)", "$|a|$", "$a$", "computed\n on two lines", "none", test="t::x")
    md = errata_markdown([e])
    assert md.splitlines() == ["**1. eq. (9)**", "", "- *printed:* $|a|$", "- *correct:* $a$",
                               "- *proof:* computed on two lines", "- *effect:* none",
                               "- *test:* `t::x`"]
    with pytest.raises(ValueError, match="duplicate"):
        errata_markdown([e, e])
    assert "No errata" in errata_markdown([])


def test_load_paper_rejects_unknown_names() -> None:
    with pytest.raises(ValueError, match="paper must be one of"):
        load_paper("nosuchpaper")


def _test_names() -> set[str]:
    names = set()
    for f in TESTS.glob("test_*.py"):
        names |= set(re.findall(r"^\s*def (test_\w+)", f.read_text(), flags=re.M))
    return names


@pytest.mark.parametrize("paper", sorted(PAPERS))
def test_every_erratum_names_an_existing_test(paper: str) -> None:
    """Each erratum's proof is re-done by a test of the suite; that test must exist."""
    module = load_paper(paper)
    if module is None:
        pytest.skip(f"{paper}: chapter not written yet")
    errata = list(module.ERRATA)
    names = _test_names()
    keys = [e.key for e in errata]
    assert len(keys) == len(set(keys)), "duplicate erratum keys"
    for e in errata:
        if e.bibliographic:  # a name or a reference: nothing to compute, no test claimed
            assert not e.test
            continue
        assert e.test, f"{e.key}: no test named"
        test = e.test.split("::")[-1]
        assert test in names, f"{e.key}: test {e.test} does not exist"
    # every 'differs' record points at an existing erratum
    printed = module.PRINTED.values() if isinstance(module.PRINTED, dict) else module.PRINTED
    for rec in printed:
        if rec.expected == "differs":
            assert rec.erratum in keys, f"{rec.where} {rec.quantity}: unknown erratum {rec.erratum}"
    assert "Traceback" not in errata_report(paper)


def test_bibliographic_erratum_names_no_test_and_says_so() -> None:
    from rootstab_lib.papers import Erratum, errata_markdown

    e = Erratum("ref-x", "References, [4]", "В. В.", "Б. В.", "the book's title page", "none",
                bibliographic=True)
    text = errata_markdown([e])
    assert "bibliographic" in text and "*test:*" not in text
    with pytest.raises(ValueError, match="ref-y"):
        Erratum("ref-y", "[4]", "a", "b", "c", "none", test="t::x", bibliographic=True)
