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
  number must be in that file to its printed digits; one that starts with
  ``code: <module>.<NAME>`` names a constant of the code, which must print as the number;
  one that starts with ``test: tests/<file>.py`` names the test that computes the number
  again and checks the page's digits (the file must quote it).

* a closed-form value of the thesis's own formulas at its parameters
  (:func:`derived_values`: Jeffery's periods of Eq. 2.10 with each shape factor), which
  the page must print to its digits.

Numbers measured on an artifact belong in a generated include (a figure's ``SNIPPETS``
or its findings), never in the prose. Every page of ``book/`` is held to this.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT

BOOK = ROOT / "book"
#: every page of the book: each one's prose numbers are accounted for
CHECKED = sorted(p.name for p in BOOK.glob("*.md"))

NUMBER = re.compile(r"(?<![\w.\-])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.]\d)")
REFERENCE = re.compile(
    r"\b(?:Eqs?|Secs?|Figs?|Tables?|Appendix|App|Chapter|Section|[Ii]ssue|Ref)\.?\s+"
    r"(?:[A-Z]\s+)?[\dA-Z][\d.]*[a-z]?(?:\s*\([a-z]\))?"
    r"(?:\s*(?:-|–|,|and|to|or)\s*\d[\d.]*[a-z]?(?:\s*\([a-z]\))?)*")


#: a year of a citation: "(2006)", "(2001, ...", "et al. 2006", "Tucker and Liang 1999"
CITATION = (r"\((?:19|20)\d\d[),]|\bal\. (?:19|20)\d\d\b"
            r"|\b[A-Z][a-z]+ (?:19|20)\d\d\b(?!\.\d)")


def prose(text: str) -> str:
    """The page without code, includes, math, inline code, link targets, roles and
    references to equations, sections, figures and tables."""
    for pattern in (r"```.*?```", r"\$\$.*?\$\$", r"\$(?:[^$\n]|\n(?!\n))*?\$",
                    r"\{[a-z]+\}`[^`]*`", r"`[^`\n]*`", r"\]\([^)]*\)", r"<[^>\n]*>",
                    CITATION):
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


#: the thesis's aspect ratios (= rods per fibre, N = 1) of its single-fibre figures
ASPECT_RATIOS = (10, 30)


def derived_values() -> list[float]:
    """Closed-form values of the thesis's formulas at its aspect ratios: Jeffery's period
    (Eq. 2.10) with Eq. 2.8's cylinder and with the rigid chain's own shape factor, and
    that chain's effective aspect ratio (both formulas are tested against independent
    solutions in ``tests/test_jeffery.py`` and ``tests/rodchain/test_rigid_limit.py``)."""
    from fibrepro.jeffery import effective_aspect_ratio, jeffery_period
    from fibrepro.rodchain.rigid_limit import chain_effective_aspect_ratio, chain_period

    return [float(x) for ar in ASPECT_RATIOS for x in (
        jeffery_period(effective_aspect_ratio(ar)), chain_period(ar),
        chain_effective_aspect_ratio(ar))]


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
    known = config_values() + derived_values() + table_values(text)
    out = []
    for t in numbers(text):
        if any(matches(t, v) for v in known):
            continue
        reason = listed.get(t)
        source = re.match(r"benchmarks/results/([\w.-]+):", reason or "")
        constant = re.match(r"code: ([\w.]+)\.(\w+)\b", reason or "")
        test = re.match(r"test: (tests/[\w/.-]+\.py)\b", reason or "")
        if reason is None or (source and not any(matches(t, v) for v in
                                                 file_values([source.group(1)]))) or (
                constant and not matches(t, code_value(*constant.groups()))) or (
                test and not checked_by(test.group(1), t)):
            out.append(t)
    return out


def checked_by(test_file: str, token: str) -> bool:
    """A reason ``test: tests/<file>.py ...``: that test file exists and quotes the
    number (``"<token>"``) as one it computes and checks against the page."""
    path = ROOT / test_file
    return path.is_file() and f'"{token}"' in path.read_text(encoding="utf-8")


def code_value(module: str, name: str) -> float:
    """The constant ``module.name`` of the code (a reason ``code: module.NAME ...``)."""
    import importlib

    return float(getattr(importlib.import_module(module), name))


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


#: (page, number on it, the number changed by hand): one of each kind of accounted
#: number, a configuration value, a closed-form period, a benchmark table the page
#: includes, an allowlisted result file, an allowlisted code constant and a number a
#: named test computes again
CHANGED_BY_HAND = [("fig_3_2.md", "500", "520"), ("jeffery.md", "89.1", "89.3"),
                   ("fig_3_2.md", "266.6", "266.9"), ("fig_4_10.md", "14", "19"),
                   ("numerics.md", "15.5", "15.8"), ("fig_validation_growth.md", "0.9", "0.8"),
                   ("errata_micromechanics.md", "0.0518", "0.0519")]


@pytest.mark.parametrize(("name", "number", "changed"), CHANGED_BY_HAND)
def test_a_number_changed_by_hand_fails(tmp_path, monkeypatch, name, number, changed):
    """Each kind of accounted number, changed by hand on a copy of its page, is named."""
    page = (BOOK / name).read_text(encoding="utf-8")
    assert number in numbers(page) and number not in unaccounted(name)
    token = rf"(?<![\w.\-]){re.escape(number)}(?![\w.]\d)"
    monkeypatch.setattr(f"{__name__}.BOOK", tmp_path)
    (tmp_path / "_prose_numbers.yaml").write_text(
        (ROOT / "book" / "_prose_numbers.yaml").read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / name).write_text(re.sub(token, changed, page), encoding="utf-8")
    assert changed in unaccounted(name)


#: the most "one-off:" reasons the allowlist may hold: measurements of runs the build does
#: not make, unchecked; a new measured number goes into an artifact and a snippet instead
MAX_ONE_OFF = 0


def test_one_off_numbers_do_not_grow():
    allow = yaml.safe_load((BOOK / "_prose_numbers.yaml").read_text(encoding="utf-8"))
    count = sum(str(r).startswith("one-off:") for entries in allow.values()
                for r in (entries or {}).values())
    assert count <= MAX_ONE_OFF, f"{count} one-off numbers; generate new ones instead"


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
