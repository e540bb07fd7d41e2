"""The single-fibre rules: what reruns when a parameter changes, and shared runs."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import pytest

from tests.conftest import snakemake

pytestmark = pytest.mark.workflow

SINGLE = ("fig_3_1", "fig_3_2", "fig_3_3", "fig_3_4", "fig_3_6", "fig_4_3", "fig_4_4")


def _dry_run(build, tmp_path, override: str, *args: str) -> str:
    here = Path(tempfile.mkdtemp(dir=tmp_path))
    work = here / "w"
    shutil.copytree(build, work, symlinks=True)
    extra = here / "override.yaml"
    extra.write_text(override)
    run = snakemake(work, "--dry-run", *args, extra_config=extra)
    assert run.returncode == 0, run.stderr[-2000:]
    return run.stdout


def test_a_figure_parameter_reruns_that_figure_only(build, tmp_path):
    out = _dry_run(build, tmp_path, "fig_3_3:\n  times: [0.0, 30.0]\n")
    assert "fig_3_3_artifact" in out
    assert not any(f"{n}_artifact" in out for n in SINGLE if n != "fig_3_3"), out


def test_the_shared_section_reruns_every_single_fibre_figure(build, tmp_path):
    out = _dry_run(build, tmp_path, "rod_chain:\n  dt: 5.0e-4\n")
    assert all(f"{n}_artifact" in out for n in SINGLE), out
    assert "fig_4_7_artifact" not in out and "fig_4_8_artifact" not in out


def test_fig_4_4_reuses_the_runs_of_fig_4_3(build, tmp_path):
    """Fig. 4.4's artifact is derived from Fig. 4.3's: a change of the runs reruns both,
    and forcing Fig. 4.4 does not simulate again."""
    out = _dry_run(build, tmp_path, "fig_4_3:\n  t_end: 300.0\n")
    assert "fig_4_3_artifact" in out and "fig_4_4_artifact" in out
    out = _dry_run(build, tmp_path, "{}\n", "--forcerun", "fig_4_4_artifact")
    assert "fig_4_4_artifact" in out and "fig_4_3_artifact" not in out, out
