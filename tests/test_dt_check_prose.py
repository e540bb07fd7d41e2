"""The prose that summarises the published dt check states what its table says.

The committed check (``benchmarks/results/dt_check.md``, target ``dt_check``; at the
thesis's resolution with ``config/dt_check_steps.yaml``) is summarised in words on the
README's Numerics section, the book's Numerics page and the ensemble pages. Each number
of those sentences is read here from the row of the committed table it summarises, so
that committing a table with other numbers fails until the sentences are true again.
``tests/test_prose_numbers.py`` only asks that a prose number appear somewhere in an
included table, and it does not see numbers inside math (``$0.16 \\pm 0.02$``) or the
README.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from tests.conftest import ROOT

TABLE = ROOT / "benchmarks" / "results" / "dt_check.md"
#: the pages that state the largest curve difference of the check, in words
LARGEST = ["ensembles.md", "fig_3_5.md", "fig_4_5.md", "fig_4_10.md", "fig_4_11.md",
           "fig_4_12.md"]
#: the Numerics page's section on the dt check
NUMERICS = "## Does the thesis's step change the conclusions?"
NUM = r"[-+−]?\d+(?:\.\d+)?(?:e[-+]?\d+)?"
#: the fibre-by-fibre rows of one case: the change of the orbit drift and its paired SE
DRIFT_CHANGE = ("change of the mean orbit drift, all fibres [rad]", "its paired SE [rad]")


def rows(md: str, header: str) -> list[list[str]]:
    """The cells of the rows of the table of ``md`` whose header line starts ``header``."""
    lines = md.splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith(header))
    out = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        out.append([c.strip() for c in line.strip().strip("|").split("|")])
    return out


def cell(text: str) -> tuple[float, float | None]:
    """A number of the table, ``v`` or ``v +- se`` (``n/a``: NaN)."""
    value, _, se = text.partition(" +- ")
    return (float("nan") if value == "n/a" else float(value), float(se) if se else None)


class Check:
    """The numbers the prose summarises, read from the committed table."""

    def __init__(self, path: Path = TABLE):
        md = path.read_text(encoding="utf-8")
        m = re.search(r"\*\*(\d+) of (\d+) verdicts change\.\*\*", md)
        assert m, f"{path}: no verdict count"
        self.changed, self.findings = int(m[1]), int(m[2])
        steps = re.search(r"against the steps the ensembles use \((.*?)\); the corrected", md)
        self.rerun = {c for c, _, note in re.findall(r"(\w+): ([\d.e+-]+)( \([^)]*\))?",
                                                     steps[1]) if not note}
        curves = rows(md, "| figure | variable | case |")
        #: largest difference over its SE, per curve of a rerun case (the others share
        #: their ensembles between the runs: 0 by construction)
        self.ratios = [float(r[5]) for r in curves if r[2] in self.rerun]
        fibres = {r[0]: r[1:] for r in rows(md, "| case and quantity |")}
        self.fractions = [float(v[-1]) for name, v in fibres.items()
                          if name.endswith("fraction of fibres with max_t abs(dp) > 0.1")]
        self.pairs = _pairs(rows(md, "| figure | quantity |"), fibres, self.rerun)


def _pairs(numbers: list[list[str]], fibres: dict[str, list[str]], cases: set[str]
           ) -> list[tuple[float, float]]:
    """Every (number, its standard error) of the table: a measured number at each step
    with its Monte Carlo error (``v +- se``, or a row ``... SE`` beside its number), and
    each rerun case's fibre-by-fibre change of the orbit drift with its paired error."""
    by_name = {r[1]: r[2:4] for r in numbers}
    out = []
    for name, cells in by_name.items():
        base = name.replace(" SE", "", 1) if " SE" in name else None
        for k, text in enumerate(cells):
            value, se = cell(text)
            if se is not None:
                out.append((value, se))
            elif base in by_name:
                out.append((cell(by_name[base][k])[0], value))
    for case in cases:
        change, se = (fibres.get(f"{case} {q}") for q in DRIFT_CHANGE)
        if change and se:
            out.append((float(change[-1]), float(se[-1])))
    return out


@pytest.fixture(scope="module")
def check() -> Check:
    return Check()


def printed(token: str, value: float) -> bool:
    """``token`` is ``value`` printed to the digits ``token`` has, signs aside (the prose
    says "toward C = 0 by 0.16" of a drift of -0.16)."""
    token = token.replace("−", "-")
    decimals = len(token.split(".")[1]) if "." in token else 0
    return abs(abs(float(token)) - abs(value)) <= 0.5 * 10.0 ** -decimals * (1 + 1e-9)


def passage(text: str, heading: str) -> str:
    """The part of a page from ``heading`` to the next heading or top-level bold bullet
    (``- **``), or to the end of the page."""
    start = text.index(heading)
    rest = text[start + len(heading):]
    end = re.search(r"^(?:#+ |- \*\*)", rest, re.M)
    return text[start:start + len(heading) + (end.start() if end else len(rest))]


def test_the_readme_states_the_published_check(check):
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    m = re.search(r"by\s+up\s+to\s+(\d+)\s+Monte\s+Carlo\s+standard\s+errors\s+and\s+"
                  r"change[sd]?\s+(\d+)\s+of\s+(\d+)\s+verdicts", text)
    assert m, "README: the dt check's sentence is gone or reworded (update this test)"
    assert printed(m[1], max(check.ratios))
    assert (int(m[2]), int(m[3])) == (check.changed, check.findings)


def test_the_numerics_page_states_the_published_check(check):
    text = passage((ROOT / "book" / "numerics.md").read_text(encoding="utf-8"), NUMERICS)
    m = re.search(r"curves\s+move\s+by\s+(\d+)\s+to\s+(\d+)\s+Monte\s+Carlo\s+standard\s+"
                  r"errors", text)
    assert m and printed(m[1], min(check.ratios)) and printed(m[2], max(check.ratios))
    m = re.search(r"(\d+)-(\d+)\s+%\s+of\s+the\s+fibres", text)
    assert m and printed(m[1], 100 * min(check.fractions)) and \
        printed(m[2], 100 * max(check.fractions))
    m = re.search(r"(\d+)\s+of\s+the\s+(\d+)\s+verdicts\s+change", text)
    assert m and (int(m[1]), int(m[2])) == (check.changed, check.findings)


@pytest.mark.parametrize("page", LARGEST)
def test_the_ensemble_pages_state_the_largest_curve_difference(check, page):
    text = (ROOT / "book" / page).read_text(encoding="utf-8")
    m = re.search(r"by\s+up\s+to\s+(\d+)\s+(?:Monte\s+Carlo\s+)?standard\s+errors", text)
    assert m, f"{page}: the dt check's sentence is gone or reworded (update this test)"
    assert printed(m[1], max(check.ratios)), (m[1], max(check.ratios))


@pytest.mark.parametrize(("page", "heading"), [
    ("numerics.md", NUMERICS), ("fig_4_5.md", "- **Drift at $10^4$ and $5\\times10^3$.**")])
def test_every_value_with_its_error_is_a_number_of_the_check(check, page, heading):
    """Each ``$x \\pm s$`` of the page's dt-check text is a number of the committed check
    at one of its steps with its standard error, to the printed digits."""
    part = passage((ROOT / "book" / page).read_text(encoding="utf-8"), heading)
    stated = re.findall(rf"\$({NUM}) \\pm ({NUM})\$", part)
    assert stated, f"{page}: no value with its error after {heading!r}"
    wrong = [(x, s) for x, s in stated
             if not any(printed(x, v) and printed(s, e) for v, e in check.pairs)]
    assert wrong == [], f"{page}: not numbers of {TABLE.name} with their errors: {wrong}"


OLD_FORMAT = """\
The thesis variant's ensembles rerun at dt = 0.001 (the thesis's own step) against the steps \
the ensembles use (2e3: 0.01, 2e5: 0.001 (already at the check's step, not rerun)); the \
corrected variant's ensembles are the same in both.

**1 of 2 verdicts change.**

| figure | quantity | ensembles' steps | dt = 0.001 | difference |
|---|---|---|---|---|
| fig_3_5 | 2e3 orbit drift [rad] | 0.07599 | 0.1141 | 0.03808 |
| fig_3_5 | 2e3 orbit drift SE [rad] | 0.01891 | 0.01906 | 0.0001524 |

| case and quantity | ensembles' steps | dt = 0.001 |
|---|---|---|
| 2e3 change of the mean orbit drift, all fibres [rad] |  | 0.02684 |
| 2e3 its paired SE [rad] |  | 0.0106 |
| 2e3 fraction of fibres with max_t abs(dp) > 0.1 |  | 0.969 |

| figure | variable | case | largest difference | SE there | ratio | largest SE |
|---|---|---|---|---|---|---|
| fig_3_5 | a | 2e3 | 0.115 | 0.00873 | 13.21 | 0.014 |
| fig_4_5 | a | 2e5 | 0 | 0.0422 | 0.00 | 0.0466 |
"""


@pytest.mark.parametrize("drift", ["| 0.07599 | 0.1141 |",
                                   "| 0.07599 +- 0.01891 | 0.1141 +- 0.01906 |"])
def test_the_table_is_read_in_both_formats(tmp_path, drift):
    """The committed table's key numbers carry their SE in a row of their own (older
    tables) or in the cell, ``v +- se`` (:func:`fibrepro.numerics.dt_check.markdown`)."""
    text = OLD_FORMAT.replace("| 0.07599 | 0.1141 |", drift)
    if "+-" in drift:
        text = "\n".join(line for line in text.splitlines() if "drift SE" not in line)
    (tmp_path / "dt_check.md").write_text(text, encoding="utf-8")
    got = Check(tmp_path / "dt_check.md")
    assert (got.changed, got.findings, got.rerun) == (1, 2, {"2e3"})
    assert got.ratios == [13.21] and got.fractions == [0.969]  # the 2e5 curve is no rerun
    assert sorted(got.pairs) == [(0.02684, 0.0106), (0.07599, 0.01891), (0.1141, 0.01906)]


def test_printed_reads_the_digits_written():
    assert printed("0.16", -0.1614) and printed("-0.16", -0.1614)
    assert not printed("0.16", 0.1651) and printed("13", 12.6) and not printed("13", 13.6)
    assert printed("89", 88.5) and not printed("88", 88.51)
