"""Shared fixtures: the repository root and the thesis / CI configurations."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

from fibrepro.config import load_config

ROOT = Path(__file__).resolve().parent.parent

settings.register_profile("fibrepro", deadline=None, max_examples=60)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "fibrepro"))


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture()
def thesis_config() -> dict:
    return load_config(ROOT / "config" / "config.yaml")


@pytest.fixture()
def ci_config() -> dict:
    return load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml")
