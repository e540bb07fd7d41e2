"""Snakemake script: draw the Numerics page's figures from the published results."""

from fibrepro.artifacts import read_dataset
from fibrepro.numerics.plots import (
    read_work_precision,
    render_stability_map,
    render_work_precision,
)

out = list(snakemake.output)
render_stability_map(read_dataset(snakemake.input.stability),
                     [p for p in out if "stability_map" in p])
render_work_precision(read_work_precision(snakemake.input.work_precision),
                      [p for p in out if "work_precision" in p])
