"""The SLURM profile, run for real: Snakemake's SLURM executor on a localhost cluster.

A copy of the working tree is built twice on the CI configuration: once locally (as the
CI profile does) and once with ``--profile workflow/profiles/slurm``, every job submitted
to a private one-node SLURM cluster (``tests/slurm_cluster.py``) that has no accounting
daemon, so job states come from ``squeue`` alone. The artifacts must be identical.

Skipped, with the reason, where SLURM cannot be run (not root, no slurmctld and no
apt-get to install it, a SLURM configuration of the machine's own, or
``FIBREPRO_SKIP_SLURM`` set).
"""

from __future__ import annotations

import importlib.util
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import xarray as xr

from fibrepro.artifacts import read_dataset
from tests.conftest import ROOT, snakemake
from tests.slurm_cluster import SlurmUnavailable, local_slurm, processes_using

pytestmark = pytest.mark.workflow

#: what the SLURM run builds (and the local reference run too); its artifacts are compared
SLURM_TARGETS = ["results/ensembles/thesis/2e3.nc", "results/ensembles/corrected/2e3.nc",
                 "fig_4_7", "fig_4_8"]
#: settings for a one-node cluster on localhost, on top of the profile: status checks
#: every few seconds instead of 40 s (MinJobAge stays 300 s, so squeue is still used),
#: no wait for a network file system, no resubmission of a failed job.
LOCALHOST = ["--slurm-init-seconds-before-status-checks", "2", "--latency-wait", "5",
             "--retries", "0"]
#: a hang detector (a status query that never learns a job ended waits for ever), not a
#: speed test: each of the 16 jobs starts Snakemake twice (about 10 s each to read the
#: workflow), so the run takes about 6 min on a loaded 2-core host and more on a slow one
TIMEOUT_S = 1500


@pytest.fixture(scope="module")
def cluster():
    try:
        with local_slurm() as running:
            yield running
    except SlurmUnavailable as why:
        pytest.skip(f"no SLURM cluster: {why}")
    else:
        left = processes_using(running.directory)
        assert not left, f"daemons left running: {left}"


@pytest.fixture(scope="module")
def tree(tmp_path_factory) -> Path:
    """The working tree as it is (tracked and untracked, not ignored files)."""
    tree = tmp_path_factory.mktemp("slurm") / "tree"
    files = subprocess.run(
        ["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others",
         "--exclude-standard"], capture_output=True, text=True, check=True).stdout
    for name in filter(None, files.split("\0")):
        if (ROOT / name).is_file():
            (tree / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, tree / name)
    return tree


def _tails(text: str, logs: Path, cluster) -> str:
    parts = [text[-4000:]]
    for log in sorted(logs.rglob("*.log"))[:6]:
        parts.append(f"--- {log}\n{log.read_text(errors='replace')[-1500:]}")
    return "\n".join([*parts, cluster.logs(20)])


def test_slurm_profile_builds_the_same_artifacts(cluster, tree, tmp_path):
    assert importlib.util.find_spec("snakemake_executor_plugin_slurm"), (
        "snakemake-executor-plugin-slurm is missing from the environment: it is listed in "
        "requirements.in, so environment.lock needs to be compiled again")
    # both runs import fibrepro from the copy (jobs too: sbatch exports the environment)
    env = {"PYTHONPATH": str(tree)}
    start = time.monotonic()
    local = snakemake(tmp_path / "local", *SLURM_TARGETS, snakefile=tree / "Snakefile",
                      env=env)
    local_s = time.monotonic() - start
    assert local.returncode == 0, local.stderr[-3000:]

    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--profile", "workflow/profiles/slurm", "--configfile", "config/ci.yaml",
           *LOCALHOST, *SLURM_TARGETS]
    start = time.monotonic()
    run = subprocess.run(cmd, cwd=tree, capture_output=True, text=True, timeout=TIMEOUT_S,
                         env={**os.environ, **cluster.env, **env, "MPLBACKEND": "Agg"})
    slurm_s = time.monotonic() - start
    out = run.stdout + run.stderr
    print(f"\nlocal CI run {local_s:.1f} s, SLURM run {slurm_s:.1f} s ({SLURM_TARGETS})")
    assert run.returncode == 0, _tails(out, tree / ".snakemake" / "slurm_logs", cluster)

    # every job that does work went through sbatch, and job states came from squeue
    submitted = re.findall(r"submitted with SLURM jobid (\d+)", out)
    assert submitted, out[-3000:]
    assert "Falling back to 'sacct'" not in out
    # slurmctld forgets a job MinJobAge (300 s) after it ended; those still known ended well
    states = cluster.run("squeue", "-h", "--states=all", "-o", "%i %T").stdout.split("\n")
    known = dict(line.split() for line in states if line.strip())
    assert all(known.get(job, "COMPLETED") == "COMPLETED" for job in submitted), known

    def files(results: Path) -> list[Path]:
        return sorted(p.relative_to(results) for p in results.rglob("*") if p.is_file())

    reference = files(tmp_path / "local" / "results")
    assert any(p.suffix == ".nc" for p in reference), reference
    assert files(tree / "results") == reference
    for path in reference:
        want, got = tmp_path / "local" / "results" / path, tree / "results" / path
        if path.suffix == ".nc":
            # data, coordinates, units and provenance alike: provenance has no time
            # stamp or path, and both runs record the same config and commit
            xr.testing.assert_identical(read_dataset(got), read_dataset(want))
        else:
            assert got.stat().st_size > 0, path
