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
