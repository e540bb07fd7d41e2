"""Snakemake script: draw the Numerics and Performance pages' figures from the published
results."""

from pathlib import Path

from fibrepro.artifacts import read_dataset
from fibrepro.numerics.build_timeline import read_timeline, render_build_timeline
from fibrepro.numerics.plots import (
    read_work_precision,
    render_stability_map,
    render_work_precision,
)
from fibrepro.numerics.work_precision import read_summary, speed_up_markdown

out = [p for p in snakemake.output if not p.endswith(".md")]
render_stability_map(read_dataset(snakemake.input.stability),
                     [p for p in out if "stability_map" in p])
render_work_precision(read_work_precision(snakemake.input.work_precision),
                      [p for p in out if "work_precision" in p])
render_build_timeline(read_timeline(snakemake.input.timeline),
                      [p for p in out if "build_timeline" in p])
Path(snakemake.output[-1]).write_text(
    speed_up_markdown(read_summary(snakemake.input.summary)), encoding="utf-8")
