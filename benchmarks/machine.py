"""What the benchmark scripts share: the machine they ran on, their timing, their report."""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any


def cpu_model() -> str:
    """The CPU model name from /proc/cpuinfo where there is one (Linux)."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def report(lines: list[str], markdown: Path | None) -> None:
    """Print a benchmark's markdown summary and write it to ``markdown`` when given."""
    text = "\n".join(lines) + "\n"
    print(text)
    if markdown:
        markdown.write_text(text, encoding="utf-8")


def timed(run: Callable[[], Any], single_above: float) -> tuple[Any, float, int]:
    """(result, median time, repeats) of ``run``: 3 repeats, or 1 if the first takes more
    than ``single_above`` seconds."""
    times, result = [], None
    for _ in range(3):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
        if times[0] > single_above:
            break
    return result, statistics.median(times), len(times)


def trees_to_time(description: str, root: Path, repeats: int
                  ) -> tuple[argparse.Namespace, dict[str, Path]]:
    """The command line of a benchmark that times this source tree ``root`` and, with
    ``--against DIR [--label TEXT]``, another one: (arguments, ``{label: tree}``)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--against", type=Path, help="another source tree to time too")
    parser.add_argument("--label", help="what --against is, e.g. 'commit 60907db'")
    parser.add_argument("--repeats", type=int, default=repeats)
    parser.add_argument("--out", action="store_true", help="write the result table")
    args = parser.parse_args()
    other = args.label or str(args.against)
    return args, {"this tree": root} | ({other: args.against} if args.against else {})
