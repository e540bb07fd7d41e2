"""A tiny ensemble configuration for the unit tests (CI profile, shorter still)."""

from __future__ import annotations

import pytest

from fibrepro.config import deep_merge, load_config, validate_config
from tests.conftest import ROOT


def make_small_config() -> dict:
    """CI profile with 8 fibres (4 mirror pairs) over 10 flow units, shards of 3."""
    config = load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml")
    config = deep_merge(config, {"ensembles": {"n_fibres": 8, "shard_size": 3, "t_end": 10.0},
                                 "processed_part": {"jackknife_groups": 2}})
    validate_config(config)
    return config


@pytest.fixture()
def small_config() -> dict:
    return make_small_config()
