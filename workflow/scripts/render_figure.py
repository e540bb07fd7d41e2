"""Snakemake script: draw one figure from its artifact (thin wrapper over fibrepro)."""

from fibrepro.artifacts import read_dataset
from fibrepro.figures.registry import figure_module

figure_module(snakemake.wildcards.fig).render(read_dataset(snakemake.input.artifact),
                                             list(snakemake.output))
