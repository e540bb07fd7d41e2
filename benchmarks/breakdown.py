"""Where a Snakemake build's time went, per kind of job, from its ``.snakemake/metadata``.

Snakemake records for every output the rule and the start and end of the job that made
it. :func:`read_jobs` turns the records of a working directory into jobs (one per job,
however many outputs it has), :func:`breakdown` sums their run times per kind
(:data:`KINDS`) and sets them against ``cores x wall``: what no job used is the
scheduler's overhead and idle cores, split into the time before the first job starts
(Snakemake reading the workflow and building the DAG), between jobs, and after the last
one ends. :func:`table` writes it as markdown, in seconds and in reference units, and
:func:`timeline` the jobs themselves for the Performance page's figure
(:mod:`fibrepro.numerics.build_timeline`).
"""

from __future__ import annotations

import base64
import dataclasses
import json
import re
from collections.abc import Iterable
from pathlib import Path

from benchmarks.reference import Reference

#: the kinds of job, in the order of the table
KINDS = ("compile kernels", "thesis shards", "corrected shards", "tolerance-check shards",
         "merges", "figure artifacts", "renders", "book", "other")
_SHARD = re.compile(r"ensembles/(thesis|corrected)/")


@dataclasses.dataclass(frozen=True)
class Job:
    """One job: its rule, one of its outputs, start and end (seconds since the epoch)."""

    rule: str
    output: str
    start: float
    end: float


def kind(job: Job) -> str:
    """The row of :data:`KINDS` a job counts in."""
    if job.rule == "compile_kernels":
        return "compile kernels"
    if job.rule == "ensemble_shard":
        match = _SHARD.search(job.output)
        return f"{match.group(1)} shards" if match else "other"
    if job.rule == "tol_check_shard":
        return "tolerance-check shards"
    if job.rule == "ensemble_merge":
        return "merges"
    if job.rule.endswith("_artifact"):
        return "figure artifacts"
    if job.rule.startswith("render"):
        return "renders"
    if job.rule == "book":
        return "book"
    return "other"


def read_jobs(workdir: Path) -> list[Job]:
    """The jobs recorded in ``workdir/.snakemake/metadata`` (file names: the output path in
    URL-safe base64, long ones split into ``@``-prefixed folders)."""
    root = workdir / ".snakemake" / "metadata"
    seen: dict[tuple[str, float, float], Job] = {}
    for record in sorted(p for p in root.rglob("*") if p.is_file()):
        name = "".join(part.lstrip("@") for part in record.relative_to(root).parts)
        try:
            output = base64.urlsafe_b64decode(name).decode()
            data = json.loads(record.read_text(encoding="utf-8"))
            job = Job(str(data["rule"]), output, float(data["starttime"]),
                      float(data["endtime"]))
        except (ValueError, KeyError, TypeError, UnicodeDecodeError):
            continue  # not a job record
        seen.setdefault((job.rule, job.start, job.end), job)
    return sorted(seen.values(), key=lambda j: (j.start, j.output))


def breakdown(jobs: Iterable[Job], started: float, ended: float, cores: int
              ) -> dict[str, float]:
    """Core-seconds per kind of :data:`KINDS` (only the kinds that occur) and the rest of
    ``cores x (ended - started)``: ``"before the first job"``, ``"after the last job"``
    (both times ``cores``) and ``"idle between jobs"``."""
    jobs = list(jobs)
    if not jobs:
        raise ValueError("no job records: was the build run in this working directory?")
    if cores < 1 or ended < started:
        raise ValueError(f"cores must be >= 1 and ended >= started, got {cores}, "
                         f"{started}, {ended}")
    out: dict[str, float] = {}
    for job in jobs:
        out[kind(job)] = out.get(kind(job), 0.0) + (job.end - job.start)
    out = {k: out[k] for k in KINDS if k in out}
    first, last = min(j.start for j in jobs), max(j.end for j in jobs)
    before = cores * max(first - started, 0.0)
    after = cores * max(ended - last, 0.0)
    busy = sum(out.values())
    out["before the first job"] = before
    out["idle between jobs"] = cores * (ended - started) - busy - before - after
    out["after the last job"] = after
    return out


def table(parts: dict[str, float], cores: int, wall: float, ref: Reference) -> list[str]:
    """Markdown rows of :func:`breakdown`: core-seconds, ru and share of ``cores x wall``."""
    total = cores * wall
    lines = [f"Per kind of job, core-seconds of the {cores} x {wall:.0f} s = {total:.0f} "
             "core-s of the build (Snakemake's `.snakemake/metadata` records):", "",
             "| part | core time | share |", "|---|---|---|"]
    for name, seconds in parts.items():
        lines.append(f"| {name} | {ref.both(seconds)} | {seconds / total:.0%} |")
    return lines


def timeline(jobs: Iterable[Job], started: float, wall: float, cores: int, host: str,
             ref: Reference) -> dict[str, object]:
    """The build record :func:`fibrepro.numerics.build_timeline.read_timeline` reads:
    the host, cores, wall time and reference speed, the kinds of job in the table's
    order (:data:`KINDS`), and per job its rule, kind and start and end in seconds after
    ``started``."""
    return {"host": host, "cores": cores, "wall_s": round(wall, 3),
            "reference_speed": ref.steps_per_second, "kinds": list(KINDS),
            "jobs": [{"rule": j.rule, "kind": kind(j), "start": round(j.start - started, 3),
                      "end": round(j.end - started, 3)} for j in jobs]}
