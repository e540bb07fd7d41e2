"""Benchmark: how long the quick commands take, wall clock, warm; not a test.

Runs ``fibrepro --help`` and ``fibrepro validate-config config/config.yaml`` (and, with
``--against DIR``, the same commands of another source tree, e.g. an older commit
unpacked with ``git archive``) as fresh processes, one warm-up run then the median of
``--repeats`` runs, and the modules each imports (``python -X importtime``): validating a
YAML file must not load the figures or numba. Times are also given in the units of the
reference workload (:mod:`benchmarks.reference`, run in this process). Writes
``benchmarks/results/cli_latency.md`` with ``--out``.

Usage: ``python -m benchmarks.cli_latency [--against DIR [--label TEXT]] [--repeats N] [--out]``
"""

from __future__ import annotations

import datetime
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

from benchmarks import reference
from benchmarks.machine import cpu_model, report, trees_to_time

ROOT = Path(__file__).resolve().parent.parent
RESULT = ROOT / "benchmarks" / "results" / "cli_latency.md"
COMMANDS = {"--help": ["--help"], "validate-config": ["validate-config", "config/config.yaml"]}
HEAVY = ("numba", "matplotlib", "xarray", "fibrepro.figures")


def _run(tree: Path, args: list[str], importtime: bool = False) -> tuple[float, str]:
    env = {**os.environ, "PYTHONPATH": str(tree)}
    flags = ["-X", "importtime"] if importtime else []
    start = time.perf_counter()
    done = subprocess.run([sys.executable, *flags, "-m", "fibrepro.cli", *args], cwd=tree,
                          env=env, capture_output=True, text=True, check=True)
    return time.perf_counter() - start, done.stderr


def measure(tree: Path, repeats: int) -> dict[str, tuple[float, list[str]]]:
    """``{command: (median wall seconds, heavy modules imported)}`` for one source tree."""
    out = {}
    for name, args in COMMANDS.items():
        _run(tree, args)  # warm: the page cache and the .pyc files
        median = statistics.median(_run(tree, args)[0] for _ in range(repeats))
        imported = _run(tree, args, importtime=True)[1]
        heavy = sorted({m for m in HEAVY if f"| {m}\n" in imported or f" {m}\n" in imported})
        out[name] = (median, heavy)
    return out


def main() -> None:
    args, trees = trees_to_time(__doc__.splitlines()[0], ROOT, repeats=7)
    ref = reference.measure()
    rows = ["| tree | command | median wall time | heavy modules imported |",
            "|---|---|---|---|"]
    for label, tree in trees.items():
        for name, (median, heavy) in measure(tree.resolve(), args.repeats).items():
            rows.append(f"| {label} | `fibrepro {name}` | {ref.both(median)} | "
                        f"{', '.join(heavy) or 'none'} |")
    load = os.getloadavg()[0]
    head = (f"Measured {datetime.date.today()} with `python -m benchmarks.cli_latency` on "
            f"{cpu_model()} ({os.cpu_count()} cores, load average {load:.1f} at the end: "
            "the machine was shared), median of "
            f"{args.repeats} warm runs, each a fresh Python process. {ref.sentence()}")
    report([head, "", *rows], RESULT if args.out else None)


if __name__ == "__main__":
    main()
