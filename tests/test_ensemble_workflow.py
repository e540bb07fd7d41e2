"""The ensemble DAG on the CI profile: killed mid-run, rerun; one core against two.

The session build (``build`` fixture, ``--cores 2``, never interrupted) is the reference.
Every artifact of the other runs must equal it bit for bit in its data and attributes:
the shards do not depend on the order or the number of jobs, and an interrupted build
leaves no half-written file behind (artifacts are written to a temporary file, then
renamed).
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from fibrepro.artifacts import read_dataset
from tests.conftest import ROOT, WORKFLOW_TIMEOUT_S

pytestmark = pytest.mark.workflow


def _command(workdir: Path, cores: int, *targets: str) -> list[str]:
    exe = Path(sys.executable).with_name("snakemake")
    return [str(exe), "-s", str(ROOT / "Snakefile"), "--directory", str(workdir),
            "--cores", str(cores), *targets, "--configfile", str(ROOT / "config" / "ci.yaml")]


def _env() -> dict[str, str]:
    return {**os.environ, "MPLBACKEND": "Agg"}


def _run(workdir: Path, cores: int, *targets: str) -> subprocess.CompletedProcess:
    workdir.mkdir(parents=True, exist_ok=True)
    return subprocess.run(_command(workdir, cores, *targets), capture_output=True, text=True,
                          env=_env(), timeout=WORKFLOW_TIMEOUT_S, cwd=workdir)


def _ensemble_files(root: Path) -> list[Path]:
    return sorted(p.relative_to(root) for p in (root / "results" / "ensembles").rglob("*.nc"))


def _assert_identical(a: Path, b: Path) -> None:
    x, y = read_dataset(a), read_dataset(b)
    assert x.attrs == y.attrs, a
    assert set(x.variables) == set(y.variables), a
    for name in x.variables:
        np.testing.assert_array_equal(x[name].values, y[name].values, err_msg=f"{a}: {name}")
        assert x[name].attrs == y[name].attrs, (a, name)


def _assert_same_as_build(workdir: Path, build: Path) -> None:
    files = _ensemble_files(workdir)
    assert files == _ensemble_files(build)
    assert any("shard_" in str(f) for f in files)
    for rel in files:
        _assert_identical(workdir / rel, build / rel)
    assert not list((workdir / "results").rglob("*.tmp")), "temporary files left behind"


def test_one_core_gives_the_same_ensembles_as_two(build, tmp_path):
    run = _run(tmp_path, 1, "ensembles")
    assert run.returncode == 0, run.stderr[-3000:]
    _assert_same_as_build(tmp_path, build)


def test_a_build_killed_mid_ensemble_resumes_and_matches(build, tmp_path):
    proc = subprocess.Popen(_command(tmp_path, 2, "ensembles"), cwd=tmp_path, env=_env(),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)
    shards = tmp_path / "results" / "ensembles"
    deadline = time.monotonic() + 300
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if len(list(shards.rglob("shard_*.nc"))) >= 2:
                break
            time.sleep(0.05)
        assert proc.poll() is None, "the build finished before it could be killed"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # snakemake and every job it started
        proc.wait()
    survivors = {p: p.stat().st_mtime_ns for p in shards.rglob("shard_*.nc")}
    total = len(_ensemble_files(build))
    assert 2 <= len(survivors) < total
    for path in survivors:  # what survived the kill is complete
        read_dataset(path)
    unlock = _run(tmp_path, 1, "--unlock")
    assert unlock.returncode == 0, unlock.stderr[-2000:]
    # the jobs running at the kill may have renamed their output without Snakemake
    # recording it: it calls those incomplete, and --rerun-incomplete recomputes them
    rerun = _run(tmp_path, 2, "ensembles", "--rerun-incomplete")
    assert rerun.returncode == 0, rerun.stderr[-3000:]
    # the shards finished before the kill were not recomputed: all but the (at most two)
    # jobs that were running when it came
    kept = [p for p, mtime in survivors.items() if p.stat().st_mtime_ns == mtime]
    assert len(kept) >= len(survivors) - 2, (len(kept), len(survivors))
    _assert_same_as_build(tmp_path, build)


def test_a_truncated_shard_is_named_removed_and_regenerated(build, tmp_path):
    """Truncated and newer than its merge: the workflow names it and removes it before
    scheduling, and the ensembles come out with the build's data (the merge, already up to
    date, is kept; a shard is remade when an output that needs it is)."""
    work = tmp_path / "copy"
    shutil.copytree(build / "results" / "ensembles", work / "results" / "ensembles")
    shard = next((work / "results" / "ensembles" / "thesis").rglob("shard_0001.nc"))
    data = shard.read_bytes()
    shard.write_bytes(data[: len(data) // 2])
    run = _run(work, 2, "ensembles")
    assert run.returncode == 0, run.stderr[-3000:]
    assert f"removed the damaged artifact {shard.relative_to(work)}" in run.stderr + run.stdout
    assert not shard.exists()
    remade = _run(work, 2, str(shard.relative_to(work)))
    assert remade.returncode == 0, remade.stderr[-3000:]
    _assert_same_as_build(work, build)
