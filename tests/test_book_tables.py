"""The generated parameter tables: every row names its source."""

from __future__ import annotations

import json

import pytest
import xarray as xr

from fibrepro.book import parameter_table, source_note
from fibrepro.config import load_config


def test_source_note_falls_back_to_the_enclosing_key():
    sources = {"corrected_integrator": "chosen: Radau", "a.b": "note of a.b"}
    assert source_note(sources, "corrected_integrator.rtol") == "chosen: Radau"
    assert source_note(sources, "a.b.c") == "note of a.b"
    assert source_note(sources, "a.c") == ""


@pytest.mark.parametrize("overlay", [None, "ci.yaml"])
def test_no_parameter_row_has_an_empty_source(root, overlay):
    files = [root / "config" / "config.yaml"] + ([root / "config" / overlay] if overlay else [])
    # an artifact records its figure's sections, each a mapping
    config = {k: v for k, v in load_config(*files).items() if isinstance(v, dict)}
    ds = xr.Dataset(attrs={"config": json.dumps(config), "fibrepro_version": "0",
                           "git_commit": "0" * 40, "config_sha256": "0" * 64})
    rows = [line for line in parameter_table(ds).splitlines() if line.startswith("| `")]
    assert rows
    empty = [row for row in rows if row.rstrip().endswith("|  |")]
    assert not empty, "\n".join(empty)


def test_a_list_of_cases_becomes_one_row_per_field():
    config = {"ensembles": {"cases": [{"stiffness": 2e3}, {"stiffness": 1e4}],
                            "source": {"cases.stiffness": "stated"}}}
    ds = xr.Dataset(attrs={"config": json.dumps(config), "fibrepro_version": "0",
                           "git_commit": "0" * 40, "config_sha256": "0" * 64})
    assert "| `ensembles.cases.stiffness` | 2000, 10000 | stated |" in parameter_table(ds)


def test_numerical_settings_are_a_table_not_a_dict():
    settings = {"integrators": json.dumps({"corrected": {"rtol": 1e-6}, "thesis": {"dt": 1e-3}})}
    ds = xr.Dataset(attrs={"config": "{}", "numerical_settings": json.dumps(settings)})
    table = parameter_table(ds)
    assert "| `integrators.corrected.rtol` | 1e-06 |" in table
    assert "{" not in table


def _finding(verdict, variant="thesis", claim="The period falls (Sec. 4.3).", measured=""):
    from fibrepro.figures.common import Finding, Quantity

    return Finding(claim=claim, variant=variant, verdict=verdict,
                   estimate=Quantity(1.0, 0.1), criterion="below 2", measured=measured)


def test_claims_are_typeset_with_math():
    from fibrepro.book_text import typeset

    assert typeset("E/(eta gamma_dot) = 2e+05 and 1 - 1/Nr^2") == \
        r"$E/(\eta\dot\gamma) = 2\times10^{5}$ and $1 - 1/N_r^2$"
    assert typeset("a11 rises, nu12 at Nr = 10.") == r"$a_{11}$ rises, $\nu_{12}$ at $N_r = 10$."
    assert typeset("already $a11$") == "already $a11$"


def test_finding_block_badge_and_long_measured_collapsed():
    from fibrepro.book_text import LONG_MEASURED, finding_block

    short = finding_block(_finding("does not hold", measured="three numbers"))
    assert "{bdg-danger}`does not hold` thesis variant" in short
    assert "**Measured.** three numbers" in short and "dropdown" not in short
    long = finding_block(_finding("holds", measured="1.0, " * LONG_MEASURED))
    assert "{bdg-success}`holds`" in long and "::::{dropdown}" in long


def test_totals_and_summary_count_by_verdict_and_variant():
    from fibrepro.book_text import summary, totals

    found = [_finding("holds"), _finding("does not hold", "corrected"),
             _finding("does not hold", "thesis", claim="B"),
             _finding("does not hold", "corrected", claim="B")]
    table = totals(found)
    assert "| {bdg-success}`holds` | 1 | 0 | 1 |" in table
    assert "| {bdg-danger}`does not hold` | 1 | 2 | 3 |" in table
    assert "| all | 2 | 2 | 4 |" in table
    text = summary([("Fig. 4.3", "t", "fig_4_3", found)])
    assert "**Does not hold** (1 claims" in text and "[Fig. 4.3](fig_4_3.md): B" in text
    assert "holds for the thesis variant only" in text


def test_csv_is_deterministic_with_fixed_float_format(tmp_path):
    from fibrepro.book import write_csv

    ds = xr.Dataset({"p": (("variant", "t"), [[1 / 3, 2.0], [3.0, float("nan")]],
                           {"units": "1"})},
                    coords={"variant": ["thesis", "corrected"], "t": [0.0, 0.5]})
    write_csv(ds, tmp_path / "a.csv")
    write_csv(ds, tmp_path / "b.csv")
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    lines = (tmp_path / "a.csv").read_text().splitlines()
    assert lines[0] == "variable,coordinates,value,units"
    assert lines[1] == "p,variant=thesis;t=0.0,0.3333333333,1"
    assert lines[4] == "p,variant=corrected;t=0.5,nan,1"


def test_provenance_box_marks_only_host_and_run_time_volatile(root):
    from fibrepro.book import provenance_box

    ds = xr.Dataset(attrs={"git_commit": "0" * 40, "fibrepro_version": "0",
                           "config_sha256": "1" * 64})
    box = provenance_box("fig_3_1", ds, root=root, seconds=12.34)
    assert box.count('class="fibrepro-volatile"') == 1
    volatile = box.split('class="fibrepro-volatile">')[1].split("</span>")[0]
    assert "12.3 s" in volatile
    rest = box.replace(volatile, "")
    assert "12.3" not in rest and "fig_3_1.csv" in rest and "code/fig_3_1.py" in rest


def test_the_claims_table_states_each_numerical_error_or_that_it_is_not_estimated():
    import dataclasses

    from fibrepro.book import claims_table
    from fibrepro.book_text import finding_block
    from fibrepro.figures.common import Quantity

    measured = dataclasses.replace(
        _finding("undecided"), converged="no",
        estimate=Quantity(0.114, 0.019, 0.038,
                          "dt check: the difference between dt = 0.01 and dt = 0.001"))
    missing = dataclasses.replace(
        _finding("holds", "corrected"), converged="yes",
        estimate=Quantity(1.0, 0.1, 0.0, "not estimated: no tolerance refinement"))
    silent = _finding("holds", claim="Another claim (Sec. 3.3).")  # no statement: as before
    table = claims_table({}, groups=[("Fig. 3.5", "t", "fig_3_5", [measured, missing, silent])])
    rows = [r for r in table.splitlines() if r.startswith("| The") or r.startswith("| Another")]
    assert len(rows) == 3 and all(r.count("|") == 8 for r in rows)  # 7 cells: no stray |
    assert "| no; $e_{num}$ = 0.038 (dt check: the difference between dt = 0.01 and dt = " \
           "0.001) |" in rows[0]
    assert "| yes; $e_{num}$ not estimated: no tolerance refinement |" in rows[1]
    assert "| n/a | - |" in rows[2]
    assert "**Converged.** no; $e_{num}$ = 0.038 (dt check" in finding_block(measured)
