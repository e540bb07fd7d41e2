"""No stale numbers in the book's prose.

A number typed into a page goes stale when the build changes. On the pages checked here
every number outside math, code, includes and references (Eq., Sec., Fig., ...) must be

* a value of ``config/config.yaml`` (a thesis parameter or a stated choice, each with
  its source note there);
* a number of a committed benchmark table the page itself includes
  (``_generated/benchmarks/X.md`` is ``benchmarks/results/X.md``), to the digits the
  prose prints: the test fails when the table is remeasured and the prose is not; or
* on the page's allowlist in ``book/_prose_numbers.yaml`` with the reason it cannot go
  stale (a count of the thesis's, a definition, an example); a reason that starts with
  ``benchmarks/results/<file>:`` names the committed result it is read from, and the
  number must be in that file to its printed digits.

Numbers measured on an artifact belong in a generated include (a figure's ``SNIPPETS``
or its findings), never in the prose. ``CHECKED`` names the pages held to this; the
others are not yet.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT

BOOK = ROOT / "book"
#: the pages whose prose numbers are all accounted for
CHECKED = ["claims.md", "errata_ensembles.md", "fig_3_5.md", "fig_4_5.md", "fig_4_10.md",
           "fig_4_11.md", "fig_4_12.md", "numerics.md"]

NUMBER = re.compile(r"(?<![\w.\-])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.]\d)")
REFERENCE = re.compile(
    r"\b(?:Eqs?|Secs?|Figs?|Tables?|Appendix|App|Chapter|Section|[Ii]ssue|Ref)\.?\s+"
    r"(?:[A-Z]\s+)?[\dA-Z][\d.]*[a-z]?(?:\s*(?:-|–|,|and|to|or)\s*\d[\d.]*[a-z]?)*")


def prose(text: str) -> str:
    """The page without code, includes, math, inline code, link targets, roles and
    references to equations, sections, figures and tables."""
    for pattern in (r"```.*?```", r"\$\$.*?\$\$", r"\$[^$\n]*\$", r"\{[a-z]+\}`[^`]*`",
                    r"`[^`\n]*`", r"\]\([^)]*\)", r"<[^>\n]*>", r"\((?:19|20)\d\d\)"):
        text = re.sub(pattern, " ", text, flags=re.S)
    return REFERENCE.sub(" ", text)


def numbers(text: str) -> list[str]:
    return NUMBER.findall(prose(text))


def _values(node: object) -> list[float]:
    if isinstance(node, dict):
        return [x for k, v in node.items() if k != "source" for x in _values(v)]
    if isinstance(node, list):
        return [x for v in node for x in _values(v)]
    if isinstance(node, bool):
        return []
    if isinstance(node, int | float):
        return [float(node)]
    return []


def config_values() -> list[float]:
    return _values(yaml.safe_load((ROOT / "config" / "config.yaml").read_text()))


def file_values(names: list[str]) -> list[float]:
    """Every number written in the committed results ``benchmarks/results/<name>``."""
    text = " ".join((ROOT / "benchmarks" / "results" / n).read_text(encoding="utf-8")
                    for n in names)
    return [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", text)]


def table_values(page: str) -> list[float]:
    """Every number of the committed benchmark tables ``page`` includes."""
    return file_values(re.findall(r"_generated/benchmarks/([\w.-]+\.md)", page))


def matches(token: str, value: float) -> bool:
    """``token`` is ``value`` printed to the digits ``token`` has (or ``value`` as a
    percentage)."""
    x = float(token)
    mantissa = token.split("e")[0]
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    half = 0.5 * 10.0 ** (-decimals) * (10.0 ** int(token.split("e")[1]) if "e" in token
                                        else 1.0)
    return any(abs(abs(v) - abs(x)) <= half * (1 + 1e-9) for v in (value, 100 * value))


def unaccounted(name: str) -> list[str]:
    text = (BOOK / name).read_text(encoding="utf-8")
    allow = yaml.safe_load((BOOK / "_prose_numbers.yaml").read_text(encoding="utf-8"))
    listed = {str(k): v for k, v in (allow.get(name) or {}).items()}
    known = config_values() + table_values(text)
    out = []
    for t in numbers(text):
        if any(matches(t, v) for v in known):
            continue
        reason = listed.get(t)
        source = re.match(r"benchmarks/results/([\w.-]+):", reason or "")
        if reason is None or (source and not any(matches(t, v) for v in
                                                 file_values([source.group(1)]))):
            out.append(t)
    return out


@pytest.mark.parametrize("name", CHECKED)
def test_every_prose_number_is_generated_configured_or_listed(name):
    assert unaccounted(name) == [], (
        f"{name}: numbers typed into the prose that are neither configuration values nor "
        "in an included benchmark table nor listed with a reason in "
        "book/_prose_numbers.yaml; generate them from the artifact (SNIPPETS) instead")


def test_every_allowlisted_number_has_a_reason_and_is_still_on_its_page():
    allow = yaml.safe_load((BOOK / "_prose_numbers.yaml").read_text(encoding="utf-8"))
    for name, entries in allow.items():
        assert name in CHECKED, name
        on_page = set(numbers((BOOK / name).read_text(encoding="utf-8")))
        for number, reason in (entries or {}).items():
            assert isinstance(reason, str) and len(reason) > 10, (name, number)
            assert str(number) in on_page, (name, number)
            assert isinstance(number, str), f"{name}: quote {number} (digits matter)"


def test_a_number_typed_by_hand_fails(tmp_path, monkeypatch):
    """A measured number typed into a checked page is caught; the same number inside
    math, code or an include is not."""
    page = (BOOK / "fig_4_11.md").read_text(encoding="utf-8")
    allow = (BOOK / "_prose_numbers.yaml").read_text(encoding="utf-8")
    monkeypatch.setattr(f"{__name__}.BOOK", tmp_path)
    (tmp_path / "_prose_numbers.yaml").write_text(allow, encoding="utf-8")
    (tmp_path / "fig_4_11.md").write_text(page + "\nThe gap is 0.1234 here.\n",
                                          encoding="utf-8")
    assert unaccounted("fig_4_11.md") == ["0.1234"]
    (tmp_path / "fig_4_11.md").write_text(
        page + "\n$0.1234$ and `0.1234` and Eq. 4.12 and Figs. 4.10-4.12.\n",
        encoding="utf-8")
    assert unaccounted("fig_4_11.md") == []


def test_a_remeasured_benchmark_table_makes_its_prose_stale():
    assert matches("0.076", 0.07599) and matches("0.114", 0.1141)
    assert not matches("0.076", 0.0801)
    assert matches("97", 0.97) and matches("13", 13.2) and not matches("13", 14.1)


def test_references_math_and_code_are_not_prose():
    text = ("Eq. 2.8 and Eqs. 4.8-4.10, Sec. 4.4.3, Figs. 4.10-4.12, Appendix A, $x = 3$, "
            "`a = 5`, [link](fig_4_11.md) and 7 fibres.")
    assert numbers(text) == ["7"]


def test_the_checked_pages_exist():
    assert all((BOOK / name).is_file() for name in CHECKED)
    assert Path(BOOK / "_prose_numbers.yaml").is_file()
