"""Time a build from scratch, by default all of it (what ``./repro build`` runs); not a test.

Runs ``snakemake --cores N <targets>`` in an empty working directory (the repository's
Snakefile, ``config/config.yaml`` plus any ``--configfile``), and reports

* the wall time of the whole build;
* per (variant, stiffness): shard jobs, fibres, the summed time of its shard jobs (from
  Snakemake's job records, start-up included) and fibre-steps per second of the explicit
  scheme (``t_end / dt`` steps per fibre at the step each fibre used);
* the shard jobs' share of ``N x`` the wall time;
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
``--report-of RECORD.json --workdir W --peak-mb M`` writes the report again from a finished
build's records, without building. Usage:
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
from fibrepro.numerics.build_timeline import read_timeline

ROOT = Path(__file__).resolve().parent.parent
#: the output of an ensemble shard job: results/ensembles/<variant>/<case>/shard_NNNN.nc
SHARD_OUTPUT = re.compile(r"(?:^|/)ensembles/(?P<variant>\w+)/(?P<case>[^/]+)/shard_\d+\.nc$")
#: the default target: every figure and the book, as ``./repro build``
TARGETS = ["all"]


def _size(path: Path) -> int:
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


def shard_rows(jobs: list[breakdown.Job], ens: Path) -> list[tuple]:
    """Per (variant, stiffness) of the ``ensemble_shard`` jobs: shard jobs, simulated
    fibres, summed job seconds (Snakemake's records: start-up included) and the
    explicit scheme's fibre-steps per second or the Radau work per fibre."""
    shards: dict[tuple[str, str], list[float]] = defaultdict(list)
    for job in jobs:
        match = SHARD_OUTPUT.search(job.output)
        if job.rule == "ensemble_shard" and match:
            shards[(match["variant"], match["case"])].append(job.end - job.start)
    rows = []
    for (variant, case), times in sorted(shards.items()):
        seconds = sum(times)
        with xr.open_dataset(ens / variant / f"{case}.nc") as merged:
            simulated = int(merged.simulated.sum())
            t_end = float(merged.time[-1])
            rate = ""
            if "dt" in merged:
                steps = float(np.sum(t_end / merged.dt.values[merged.simulated.values]))
                rate = f"{steps / seconds:.3g}"
            elif "n_steps" in merged:
                rate = (f"Radau: {float(merged.n_steps[merged.simulated].mean()):.0f} "
                        f"steps, {float(merged.total_rhs[merged.simulated].mean()):.0f} "
                        "rhs per fibre")
        rows.append((variant, case, len(times), simulated, seconds, seconds / simulated,
                     rate))
    return rows


def summary(workdir: Path, started: float, wall: float, cores: int, command: str,
            ref: reference.Reference, peak_mb: float) -> tuple[list[str], dict]:
    """The markdown report of a finished build in ``workdir`` (started at epoch
    ``started``, ``wall`` seconds long) and its record for the timeline."""
    jobs = breakdown.read_jobs(workdir)
    ens = workdir / "results" / "ensembles"
    rows = shard_rows(jobs, ens)
    busy = sum(r[4] for r in rows)
    lines = [
        f"Measured {datetime.date.fromtimestamp(started)} with `python -m "
        f"benchmarks.ensemble_build` on {cpu_model()} ({os.cpu_count()} cores), "
        f"`{command}` from an empty results folder and an empty numba cache.", "",
        ref.sentence(), "",
        f"Wall time **{wall / 60:.1f} min** ({ref.both(wall)}); shard jobs busy "
        f"{ref.both(busy)} (core-s): {busy / (cores * wall):.0%} of {cores} cores x the "
        f"wall time; peak memory of one job {peak_mb:.0f} MB; ensemble artifacts "
        f"{_size(ens) / 1e6:.1f} MB.", "",
        "| variant | stiffness | shard jobs | simulated fibres | job time | s per fibre "
        "| ru per fibre | explicit fibre-steps/s |", "|---|---|---|---|---|---|---|---|"]
    for variant, case, n, fibres, seconds, per, rate in rows:
        lines.append(f"| {variant} | {case} | {n} | {fibres} | {ref.both(seconds)} | "
                     f"{per:.3f} | {ref.units(per):.3g} | {rate} |")
    parts = breakdown.breakdown(jobs, started, started + wall, cores)
    lines += ["", *breakdown.table(parts, cores, wall, ref)]
    return lines, breakdown.timeline(jobs, started, wall, cores, cpu_model(), ref)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--configfile", type=Path, nargs="*", default=[])
    ap.add_argument("--targets", nargs="+", default=TARGETS)
    ap.add_argument("--workdir", type=Path)
    ap.add_argument("--markdown", type=Path)
    ap.add_argument("--report-of", type=Path, metavar="RECORD.json",
                    help="no build: report again the build whose record this is (written "
                         "by an earlier run beside its markdown), from the records in "
                         "--workdir; --peak-mb gives that run's peak memory")
    ap.add_argument("--peak-mb", type=float)
    args = ap.parse_args()
    command = (f"snakemake --cores {args.cores} {' '.join(args.targets)}"
               + (f" --configfile {' '.join(map(str, args.configfile))}"
                  if args.configfile else ""))
    if args.report_of:
        if args.workdir is None or args.peak_mb is None:
            ap.error("--report-of needs the build's --workdir and its --peak-mb")
        old = read_timeline(args.report_of)
        first = min(j.start for j in breakdown.read_jobs(args.workdir))
        started = first - min(float(j["start"]) for j in old["jobs"])
        lines, record = summary(args.workdir, started, float(old["wall_s"]), args.cores,
                                command, reference.Reference(float(old["reference_speed"])),
                                args.peak_mb)
        _write(lines, record, args.markdown)
        return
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
    # an empty numba cache of the build's own, as on a fresh clone
    env = {**os.environ, "MPLBACKEND": "Agg", "NUMBA_CACHE_DIR": str(workdir / ".numba")}
    started = time.time()  # the clock of Snakemake's job records
    start = time.perf_counter()
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=workdir)
    wall = time.perf_counter() - start
    if run.returncode:
        sys.exit(run.stderr[-4000:])
    ref = reference.measure()
    peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
    lines, record = summary(workdir, started, wall, args.cores, command, ref, peak_mb)
    _write(lines, record, args.markdown)


def _write(lines: list[str], record: dict, markdown: Path | None) -> None:
    """Print and write the report, and the record beside it (the Performance page's
    timeline)."""
    report(lines, markdown)
    if markdown:
        markdown.with_suffix(".json").write_text(json.dumps(record, indent=1) + "\n",
                                                 encoding="utf-8")


if __name__ == "__main__":
    main()
