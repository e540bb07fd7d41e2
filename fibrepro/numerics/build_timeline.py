"""The Performance page's build timeline: which job ran on which core, and when.

``python -m benchmarks.ensemble_build`` records every job of a timed build (its rule, its
kind of :data:`benchmarks.breakdown.KINDS`, its start and end in seconds after the build
started) in ``benchmarks/results/ensemble_build.json``. :func:`lanes` puts the jobs on
the build's cores and :func:`render_build_timeline` draws them, one row per core, coloured
by kind: the gaps are the cores' idle time, which the page's breakdown table sums.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

import fibrepro.figures.style as st
from fibrepro.artifacts import ArtifactError

__all__ = ["lanes", "read_timeline", "render_build_timeline"]


def lanes(starts: Sequence[float], ends: Sequence[float], cores: int) -> list[int]:
    """The core (``0 .. cores - 1``) of each job: in order of start, each job goes to the
    core that has been free longest (whose last job ended first). Jobs that a scheduler
    ran on ``cores`` cores, one at a time on each, land on cores without overlapping (the
    greedy colouring of intervals); where records overlap (more jobs than cores at
    once), a job still goes to the core that frees first."""
    if len(starts) != len(ends):
        raise ValueError(f"starts and ends differ in length: {len(starts)} and {len(ends)}")
    if cores < 1:
        raise ValueError(f"cores must be at least 1, got {cores}")
    if any(e < s for s, e in zip(starts, ends, strict=True)):
        raise ValueError("every job must end at or after its start")
    free_at = [-np.inf] * cores  # per core, when its last job ended
    out = [0] * len(starts)
    for i in sorted(range(len(starts)), key=lambda i: (starts[i], ends[i])):
        core = int(np.argmin(free_at))
        free_at[core] = ends[i]
        out[i] = core
    return out


def read_timeline(path: str | Path) -> dict[str, Any]:
    """A build record written by ``benchmarks.ensemble_build``; :class:`ArtifactError`
    names the file and the missing or invalid field."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise ArtifactError(f"build timeline {path}: cannot be read ({err})") from err
    for field, kind in (("cores", int), ("wall_s", (int, float)), ("jobs", list),
                        ("kinds", list), ("host", str), ("reference_speed", (int, float))):
        if not isinstance(data.get(field) if isinstance(data, dict) else None, kind):
            raise ArtifactError(f"build timeline {path}: field {field!r} is missing or "
                                f"not a {getattr(kind, '__name__', 'number')}")
    for k, job in enumerate(data["jobs"]):
        if not (isinstance(job, dict) and {"rule", "kind", "start", "end"} <= job.keys()):
            raise ArtifactError(f"build timeline {path}: jobs[{k}] lacks rule, kind, "
                                "start or end")
    return data


def render_build_timeline(timeline: Mapping[str, Any], paths: Sequence[str | Path]) -> None:
    """One row per core, a bar per job from its start to its end, coloured by its kind
    (the record's ``kinds`` in legend order); time in minutes after the build started."""
    import matplotlib.pyplot as plt

    jobs = timeline["jobs"]
    n_cores = int(timeline["cores"])
    core = lanes([float(j["start"]) for j in jobs], [float(j["end"]) for j in jobs], n_cores)
    starts = [float(j["start"]) / 60 for j in jobs]
    ends = [float(j["end"]) / 60 for j in jobs]
    with st.rc():
        fig, ax = plt.subplots(figsize=(st.WIDTH_IN, 1.6 + 0.4 * n_cores),
                               layout="constrained")
        for colour, kind in enumerate(timeline["kinds"]):
            mine = [i for i, j in enumerate(jobs) if j["kind"] == kind]
            if mine:
                ax.barh([core[i] for i in mine], [ends[i] - starts[i] for i in mine],
                        left=[starts[i] for i in mine], height=0.8, color=f"C{colour}",
                        edgecolor="white", linewidth=0.3, label=kind)
        wall = float(timeline["wall_s"]) / 60
        ax.axvline(wall, color="0.3", lw=0.8, ls=":", label="build ends")
        ax.set_xlim(0, wall * 1.01)
        ax.set_yticks(range(n_cores), [f"core {c + 1}" for c in range(n_cores)])
        ax.invert_yaxis()
        ax.set_xlabel("minutes after the build started")
        ax.set_title(f"{timeline['host']}, {timeline['cores']} cores; reference speed "
                     f"{float(timeline['reference_speed']):.3g} fibre-steps/s")
        st.legend_below(fig, [ax], ncol=4)
        for path in paths:
            Path(path).parent.mkdir(parents=True, exist_ok=True)
        st.save(fig, [str(p) for p in paths])
