"""Time a build from scratch, by default all of it (what ``./repro build`` runs); not a test.

Runs ``snakemake --cores N <targets>`` in an empty working directory (the repository's
Snakefile, ``config/config.yaml`` plus any ``--configfile``), and reports

* the wall time of the whole build;
* per (variant, stiffness): shards, fibres, the summed run time of its shards (from the
  line each shard logs) and fibre-steps per second of the explicit scheme (``t_end / dt``
  steps per fibre at the step each fibre used);
* the parallel efficiency: the summed shard times over ``N x`` the wall time (job start-up,
  merging and the figures count as lost time);
* the peak resident memory of any one job (``getrusage`` of the children) and the size of
  the artifacts;
* the per-kind breakdown of the build's core time from Snakemake's job records
  (:mod:`benchmarks.breakdown`: kernel compilation, thesis and corrected shards, merges,
  figure artifacts, renders, the book, and what no job used: before the first job, idle
  between jobs, after the last);
* the reference workload (:mod:`benchmarks.reference`), measured in this process after
  the build (before it, it would fill the numba cache the build's first jobs compile), and
  every time also in its reference units (ru), which transfer to a host of another speed.

Writes a markdown summary to ``--markdown`` and beside it (``.json``) every job's rule, kind,
start and end, which the Performance page draws (:mod:`fibrepro.numerics.build_timeline`).
Usage:
``python -m benchmarks.ensemble_build [--cores 2] [--configfile config/ci.yaml]
[--targets all] [--markdown benchmarks/results/ensemble_build.md]``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import numpy as np
import xarray as xr

from benchmarks import breakdown, reference
from benchmarks.machine import cpu_model, report

ROOT = Path(__file__).resolve().parent.parent
SHARD_LINE = re.compile(r"fibrepro: (\w+) (\S+) shard (\d+): (\d+) fibres in ([0-9.]+) s")
#: the default target: every figure and the book, as ``./repro build``
TARGETS = ["all"]


def _size(path: Path) -> int:
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--configfile", type=Path, nargs="*", default=[])
    ap.add_argument("--targets", nargs="+", default=TARGETS)
    ap.add_argument("--workdir", type=Path)
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args()
    workdir = args.workdir or Path(tempfile.mkdtemp(prefix="fibrepro_ensemble_build_"))
    workdir.mkdir(parents=True, exist_ok=True)
    if any(workdir.iterdir()):
        ap.error(f"--workdir {workdir}: not empty (the build is timed from scratch; "
                 "accepted: a new or empty folder)")
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "-s", str(ROOT / "Snakefile"), "--directory", str(workdir),
           "--cores", str(args.cores), *args.targets]
    if args.configfile:
        cmd += ["--configfile", *map(str, (p.resolve() for p in args.configfile))]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    started = time.time()  # the clock of Snakemake's job records
    start = time.perf_counter()
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=workdir)
    wall = time.perf_counter() - start
    ended = started + wall
    if run.returncode:
        sys.exit(run.stderr[-4000:])
    ref = reference.measure()
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    shards: dict[tuple[str, str], list[tuple[int, float]]] = defaultdict(list)
    for variant, case, _, n, seconds in SHARD_LINE.findall(run.stdout + run.stderr):
        shards[(variant, case)].append((int(n), float(seconds)))
    ens = workdir / "results" / "ensembles"
    rows, busy = [], 0.0
    for (variant, case), items in sorted(shards.items()):
        seconds = sum(s for _, s in items)
        busy += seconds
        merged = xr.open_dataset(ens / variant / f"{case}.nc")
        simulated = int(merged.simulated.sum())
        t_end = float(merged.time[-1])
        rate = ""
        if "dt" in merged:
            steps = float(np.sum(t_end / merged.dt.values[merged.simulated.values]))
            rate = f"{steps / seconds:.3g}"
        elif "n_steps" in merged:
            rate = (f"Radau: {float(merged.n_steps[merged.simulated].mean()):.0f} steps, "
                    f"{float(merged.total_rhs[merged.simulated].mean()):.0f} rhs per fibre")
        merged.close()
        rows.append((variant, case, len(items), simulated, seconds, seconds / simulated, rate))
    efficiency = busy / (args.cores * wall)
    lines = [
        f"Measured {datetime.date.today()} with `python -m benchmarks.ensemble_build` on "
        f"{cpu_model()} ({os.cpu_count()} cores), `snakemake --cores {args.cores} "
        f"{' '.join(args.targets)}` from an empty results folder"
        + (f" with `--configfile {' '.join(map(str, args.configfile))}`"
           if args.configfile else " (config/config.yaml)") + ".", "",
        ref.sentence(), "",
        f"Wall time **{wall / 60:.1f} min** ({ref.both(wall)}); shards busy "
        f"{ref.both(busy)} (core-s): "
        f"parallel efficiency {efficiency:.0%} of {args.cores} cores; peak memory of one job "
        f"{peak_mb:.0f} MB; ensemble artifacts {_size(ens) / 1e6:.1f} MB.", "",
        "| variant | stiffness | shards | simulated fibres | shard time | s per fibre "
        "| ru per fibre | explicit fibre-steps/s |", "|---|---|---|---|---|---|---|---|"]
    for variant, case, n, fibres, seconds, per, rate in rows:
        lines.append(f"| {variant} | {case} | {n} | {fibres} | {ref.both(seconds)} | "
                     f"{per:.3f} | {ref.units(per):.3g} | {rate} |")
    jobs = breakdown.read_jobs(workdir)
    parts = breakdown.breakdown(jobs, started, ended, args.cores)
    lines += ["", *breakdown.table(parts, args.cores, wall, ref)]
    report(lines, args.markdown)
    if args.markdown:  # the jobs, for the Performance page's timeline
        args.markdown.with_suffix(".json").write_text(json.dumps(
            breakdown.timeline(jobs, started, wall, args.cores, cpu_model(), ref), indent=1)
            + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
