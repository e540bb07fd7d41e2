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
from collections.abc import Iterable, Sequence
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
    URL-safe base64, long ones split into ``@``-prefixed folders). A job with several
    outputs has a record per output, with the same ``job_hash`` and end but starts that
    differ by a fraction of a millisecond: it counts once, from its earliest start."""
    root = workdir / ".snakemake" / "metadata"
    seen: dict[tuple[str, object], Job] = {}
    for record in sorted(p for p in root.rglob("*") if p.is_file()):
        name = "".join(part.lstrip("@") for part in record.relative_to(root).parts)
        try:
            output = base64.urlsafe_b64decode(name).decode()
            data = json.loads(record.read_text(encoding="utf-8"))
            job = Job(str(data["rule"]), output, float(data["starttime"]),
                      float(data["endtime"]))
        except (ValueError, KeyError, TypeError, UnicodeDecodeError):
            continue  # not a job record
        key = (job.rule, data.get("job_hash") or job.end)
        if key not in seen or job.start < seen[key].start:
            seen[key] = job
    return sorted(seen.values(), key=lambda j: (j.start, j.output))


def breakdown(jobs: Iterable[Job], started: float, ended: float, cores: int
              ) -> dict[str, float]:
    """Core-seconds per kind of :data:`KINDS` of ``jobs`` and the rest of
    ``cores x (ended - started)`` (:func:`breakdown_of_kinds`)."""
    return breakdown_of_kinds([(kind(j), j.start, j.end) for j in jobs], started, ended,
                              cores)


def breakdown_of_kinds(jobs: Sequence[tuple[str, float, float]], started: float,
                       ended: float, cores: int) -> dict[str, float]:
    """Core-seconds per kind (``(kind, start, end)`` per job; the kinds of :data:`KINDS`
    that occur, in its order) and what no job used of ``cores x (ended - started)``:
    ``"before the first job"`` and ``"after the last job"`` (both times ``cores``), and
    ``"idle between jobs"``, the integral of ``max(cores - running, 0)`` from the first
    job's start to the last one's end. Where more jobs than cores are recorded at once
    (records that overlap, or one job counted twice), the integral of
    ``max(running - cores, 0)`` is given, negated, as ``"overlap of job records"``, so
    that the parts add up to ``cores x (ended - started)``."""
    if not jobs:
        raise ValueError("no job records: was the build run in this working directory?")
    if cores < 1 or ended < started:
        raise ValueError(f"cores must be >= 1 and ended >= started, got {cores}, "
                         f"{started}, {ended}")
    out: dict[str, float] = {}
    for name, start, end in jobs:
        out[name] = out.get(name, 0.0) + (end - start)
    out = {k: out[k] for k in (*KINDS, *sorted(set(out) - set(KINDS))) if k in out}
    first, last = min(j[1] for j in jobs), max(j[2] for j in jobs)
    events = sorted([(j[1], 1) for j in jobs] + [(j[2], -1) for j in jobs])
    idle = overlap = 0.0
    running, t = 0, first
    for when, change in events:
        idle += max(cores - running, 0) * (when - t)
        overlap += max(running - cores, 0) * (when - t)
        running, t = running + change, when
    out["before the first job"] = cores * max(first - started, 0.0)
    out["idle between jobs"] = idle
    out["after the last job"] = cores * max(ended - last, 0.0)
    if overlap > 0:
        out["overlap of job records"] = -overlap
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


def main() -> None:
    """``python -m benchmarks.breakdown RECORD.json``: the breakdown table of a recorded
    build (:func:`timeline`), from its jobs' kinds and times alone."""
    import argparse

    from fibrepro.numerics.build_timeline import read_timeline

    ap = argparse.ArgumentParser(description=main.__doc__.splitlines()[0])
    ap.add_argument("record", type=Path)
    args = ap.parse_args()
    rec = read_timeline(args.record)
    jobs = [(j["kind"], float(j["start"]), float(j["end"])) for j in rec["jobs"]]
    parts = breakdown_of_kinds(jobs, 0.0, float(rec["wall_s"]), rec["cores"])
    print("\n".join(table(parts, rec["cores"], float(rec["wall_s"]),
                          Reference(float(rec["reference_speed"])))))


if __name__ == "__main__":
    main()
