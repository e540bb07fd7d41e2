"""Benchmark: what Snakemake and the Snakefile cost before any job runs; not a test.

Times, as fresh processes (one warm-up, then the median of ``--repeats`` runs, wall clock
and the process's CPU time, user + system): importing Snakemake's API, importing the
figure registry (:mod:`fibrepro.figures.registry`, which the Snakefile imports and which
imports every figure module), dry runs (``snakemake -n``) of the whole CI profile and of
the whole thesis profile, and a dry run of one job's target (the CI profile's
``compile_kernels`` stamp). A job that Snakemake's SLURM executor submits runs Snakemake
again, which parses the Snakefile twice, so each SLURM job pays about twice the one-job
dry run before its own work. With ``--against DIR`` the same commands of another source
tree (e.g. an older commit unpacked with ``git archive``) are timed too. Times are also
given in the units of the reference workload (:mod:`benchmarks.reference`, run in this
process). Writes ``benchmarks/results/snakemake_overhead.md`` with ``--out``.

Usage: ``python -m benchmarks.snakemake_overhead [--against DIR [--label TEXT]]
[--repeats N] [--out]``
"""

from __future__ import annotations

import datetime
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

from benchmarks import reference
from benchmarks.machine import cpu_model, report, trees_to_time

ROOT = Path(__file__).resolve().parent.parent
RESULT = ROOT / "benchmarks" / "results" / "snakemake_overhead.md"
_CI = ["--configfile", "config/ci.yaml"]
COMMANDS = {
    "import snakemake.api": [sys.executable, "-c", "import snakemake.api"],
    "import fibrepro.figures.registry": [sys.executable, "-c",
                                         "import fibrepro.figures.registry"],
    "snakemake -n, CI profile": ["snakemake", "-n", *_CI],
    "snakemake -n, thesis profile": ["snakemake", "-n"],
    "snakemake -n, one job (CI profile)": ["snakemake", "-n", "results/kernels/thesis.txt",
                                          *_CI],  # the target first: --configfile takes many
}


def _run(tree: Path, command: list[str]) -> tuple[float, float]:
    """(wall seconds, CPU seconds) of ``command`` run in ``tree`` with its package."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, cwd=tree, env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True)
    if done.returncode:
        raise RuntimeError(f"{' '.join(command)} failed in {tree}:\n{done.stderr[-2000:]}")
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def measure(tree: Path, repeats: int) -> dict[str, tuple[float, float]]:
    """``{command: (median wall seconds, median CPU seconds)}`` for one source tree."""
    out = {}
    for name, command in COMMANDS.items():
        if command[0] == "snakemake":
            command = [shutil.which("snakemake") or "snakemake", *command[1:]]
        _run(tree, command)  # warm: the page cache and the .pyc files
        runs = [_run(tree, command) for _ in range(repeats)]
        out[name] = (statistics.median(w for w, _ in runs), statistics.median(c for _, c in runs))
    return out


def main() -> None:
    args, trees = trees_to_time(__doc__.splitlines()[0], ROOT, repeats=3)
    load = os.getloadavg()[0]
    ref = reference.measure()
    rows = ["| tree | command | median wall time | median CPU time |", "|---|---|---|---|"]
    for label, tree in trees.items():
        times = measure(tree.resolve(), args.repeats)
        for name, (wall, cpu) in times.items():
            rows.append(f"| {label} | `{name}` | {ref.both(wall)} | {ref.both(cpu)} |")
        wall, cpu = times["snakemake -n, one job (CI profile)"]
        rows.append(f"| {label} | per SLURM job: two Snakefile parses (2 x the one-job dry "
                    f"run) | {ref.both(2 * wall)} | {ref.both(2 * cpu)} |")
    head = (f"Measured {datetime.date.today()} with `python -m benchmarks.snakemake_overhead` "
            f"on {cpu_model()} ({os.cpu_count()} cores, load average {load:.1f} at the "
            f"start), median of {args.repeats} warm runs, each a fresh process; CPU time is "
            f"user + system. {ref.sentence()}")
    report([head, "", *rows], RESULT if args.out else None)


if __name__ == "__main__":
    main()
