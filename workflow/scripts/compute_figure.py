"""Snakemake script: compute one figure's artifact (thin wrapper over fibrepro)."""

from fibrepro.artifacts import write_dataset
from fibrepro.figures import figure_module

write_dataset(figure_module(snakemake.params.figure).compute(snakemake.config),
              snakemake.output[0])
