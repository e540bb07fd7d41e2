"""Wall time of the CI ensembles through SLURM against the number of concurrent jobs.

Starts the private localhost cluster of ``tests/slurm_cluster.py`` (needs root and
Debian's slurm-wlm and munge; it stops every daemon on exit), then builds the
``ensembles`` target of ``config/ci.yaml`` through ``workflow/profiles/slurm`` in a fresh
copy of the working tree once per ``--jobs`` value, and reports the wall time, the
number of SLURM jobs. Not a test; writes a markdown table to ``--markdown``.
"""

from __future__ import annotations

import argparse
import datetime
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks import reference
from benchmarks.machine import cpu_model, report
from tests.slurm_cluster import local_slurm

ROOT = Path(__file__).resolve().parent.parent
LOCALHOST = ["--slurm-init-seconds-before-status-checks", "2", "--latency-wait", "5",
             "--retries", "0"]


def _copy_tree(target: Path) -> None:
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others",
                            "--exclude-standard"], capture_output=True, text=True,
                           check=True).stdout
    for name in filter(None, files.split("\0")):
        if (ROOT / name).is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, target / name)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args()
    exe = Path(sys.executable).with_name("snakemake")
    rows = []
    with local_slurm() as cluster:
        for jobs in args.jobs:
            tree = Path(tempfile.mkdtemp(prefix="fibrepro_slurm_scaling_"))
            _copy_tree(tree)
            env = {**os.environ, **cluster.env, "PYTHONPATH": str(tree), "MPLBACKEND": "Agg"}
            cmd = [str(exe), "--profile", "workflow/profiles/slurm", "--configfile",
                   "config/ci.yaml", *LOCALHOST, "--jobs", str(jobs), "ensembles"]
            start = time.perf_counter()
            run = subprocess.run(cmd, cwd=tree, capture_output=True, text=True, env=env,
                                 timeout=1800)
            wall = time.perf_counter() - start
            if run.returncode:
                sys.exit(run.stderr[-4000:])
            out = run.stdout + run.stderr
            submitted = len(re.findall(r"submitted with SLURM jobid", out))
            rows.append((jobs, wall, submitted))
            print(jobs, wall, submitted, flush=True)
            shutil.rmtree(tree, ignore_errors=True)
    ref = reference.measure()  # after the builds: before, it would fill their numba cache
    lines = [f"Measured {datetime.date.today()} with `python -m benchmarks.slurm_scaling` on a "
             f"one-node localhost SLURM ({cpu_model()}, {os.cpu_count()} CPUs): the "
             "`ensembles` target of `config/ci.yaml` through `workflow/profiles/slurm`. "
             f"{ref.sentence()}", "",
             "| concurrent jobs | wall time | SLURM jobs | speed-up |",
             "|---|---|---|---|"]
    for jobs, wall, submitted in rows:
        lines.append(f"| {jobs} | {ref.both(wall)} | {submitted} | {rows[0][1] / wall:.2f} |")
    report(lines, args.markdown)


if __name__ == "__main__":
    main()
