"""Every threshold a figure's judge uses is named, has its reason, and reaches the page.

:mod:`fibrepro.figures.thresholds` reads the judges' source; these tests check it on a
module written here (what it must find and what it must leave out), then hold every
registered figure to it: no number of a judge without a ``#:`` reason, no unnamed
number written inline, and the page's findings include lists them all.
"""

from __future__ import annotations

import importlib
import sys
import textwrap

import pytest

import fibrepro.book as book
import fibrepro.book_text as bt
from fibrepro.figures import thresholds as th
from fibrepro.figures.registry import FIGURES, figure_module

HELPER = '''
#: the helper's own bar, with
#: a reason on two lines
HELPER_BAR = 0.3
UNUSED = 7.0
'''

JUDGE = '''
import fibrepro_threshold_helper as hp
from fibrepro_threshold_helper import UNUSED

#: why 0.05
BENT = 0.05
#: used only by compute
ONLY_COMPUTE = 4.0
NO_REASON = 2.5
FLAG = True
NAMES = ("a", "b")


def compute():
    return ONLY_COMPUTE


def _helper(x):
    return x > NO_REASON and x > 1.25


def judge(m):
    count_ok = m["n"] > 0.5
    return [m["a"] > BENT, _helper(m["b"]), m["c"] < hp.HELPER_BAR, FLAG, NAMES,
            m["d"] < 0.02, count_ok]
'''


@pytest.fixture
def fake(tmp_path, monkeypatch):
    (tmp_path / "fibrepro_threshold_helper.py").write_text(textwrap.dedent(HELPER))
    (tmp_path / "fibrepro_threshold_judge.py").write_text(textwrap.dedent(JUDGE))
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.setattr(th, "FOLLOWED", ("fibrepro_threshold",))
    yield importlib.import_module("fibrepro_threshold_judge")
    for name in ("fibrepro_threshold_judge", "fibrepro_threshold_helper"):
        sys.modules.pop(name, None)
    th._tree.cache_clear()


def test_finds_the_judges_numbers_through_helpers_and_other_modules(fake):
    found = {t.name: t for t in th.thresholds(fake)}
    # BENT directly, NO_REASON through _helper, HELPER_BAR through the module alias;
    # not compute's constant, not a bool, not a tuple, not a constant imported unused
    assert list(found) == ["BENT", "NO_REASON", "fibrepro_threshold_helper.HELPER_BAR"]
    assert found["BENT"].value == 0.05 and found["BENT"].reason == "why 0.05"
    assert found["NO_REASON"].reason == ""
    assert found["fibrepro_threshold_helper.HELPER_BAR"].reason == (
        "the helper's own bar, with a reason on two lines")


def test_an_unnamed_number_in_a_judge_is_reported_but_not_a_count_boundary(fake):
    # 0.02 and 1.25 have no name; 0.5 (more than none: a count's boundary) is left out
    assert [(f, v) for f, _, v in th.inline_numbers(fake)] == [("_helper", 1.25),
                                                               ("judge", 0.02)]


def test_the_page_block_lists_each_number_with_its_reason():
    found = [th.Threshold("A", "m", 0.1, "shared reason on a11"),
             th.Threshold("B", "m", 2.0, "shared reason on a11"),
             th.Threshold("C", "m", 1e-3, "see :mod:`fibrepro.jeffery`")]
    block = bt.thresholds_block(found)
    assert "- `A` = 0.1, `B` = 2: shared reason on $a_{11}$" in block
    assert "- `C` = 0.001: see `fibrepro.jeffery`" in block
    assert block.startswith("::::{dropdown}") and block.rstrip().endswith("::::")
    assert bt.thresholds_block([]) == ""


@pytest.mark.parametrize("name", FIGURES)
def test_every_threshold_of_every_judge_is_named_and_has_its_reason(name):
    module = figure_module(name)
    assert th.inline_numbers(module) == [], (
        f"{name}: numbers written inline in judge; name them as module constants with a "
        "#: comment that says why that value")
    missing = [t.name for t in th.thresholds(module) if len(t.reason) < 20]
    assert missing == [], (
        f"{name}: thresholds of judge without a #: reason above their assignment")


@pytest.mark.parametrize("name", FIGURES)
def test_the_findings_include_lists_every_threshold(name, monkeypatch):
    monkeypatch.setattr(book, "findings", lambda module, ds: [])
    text = book.findings_table(name, None)
    for t in th.thresholds(figure_module(name)):
        assert f"`{t.name}` = {t.value:g}" in text
