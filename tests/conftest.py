"""Shared fixtures: the repository root and the thesis / CI configurations."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

from fibrepro.config import load_config
from fibrepro.figures.registry import FIGURES as REGISTRY_FIGURES

ROOT = Path(__file__).resolve().parent.parent
#: wall-clock bound of one workflow run in a test: the whole CI profile builds in minutes
#: on a 2-core host; hosts up to 5x slower (README, Performance) must still finish
WORKFLOW_TIMEOUT_S = 2700
#: the figures the CI profile builds: every figure of the registry
FIGURES = list(REGISTRY_FIGURES)

#: the isotropic orientation tensor a2 = I / 3 and the indices of a 3x3 tensor's upper
#: triangle (its six independent components), for the orientation and sampling tests
THIRD = np.eye(3) / 3.0
UPPER = np.triu_indices(3)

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


def snakemake(workdir: Path, *args: str, extra_config: Path | None = None,
              snakefile: Path = ROOT / "Snakefile", env: dict[str, str] | None = None
              ) -> subprocess.CompletedProcess:
    """Run the workflow on the CI profile (plus ``extra_config``) in ``workdir``."""
    exe = Path(sys.executable).with_name("snakemake")
    configs = [str(ROOT / "config" / "ci.yaml")] + ([str(extra_config)] if extra_config else [])
    cmd = [str(exe), "-s", str(snakefile), "--directory", str(workdir),
           "--cores", "2", *args, "--configfile", *configs]
    env = {**os.environ, "MPLBACKEND": "Agg", **(env or {})}
    workdir.mkdir(parents=True, exist_ok=True)
    return subprocess.run(cmd, capture_output=True, text=True, env=env,
                          timeout=WORKFLOW_TIMEOUT_S, cwd=workdir)


@pytest.fixture(scope="session")
def build(tmp_path_factory) -> Path:
    workdir = tmp_path_factory.mktemp("ci_build")
    run = snakemake(workdir)
    assert run.returncode == 0, run.stderr[-4000:]
    return workdir
