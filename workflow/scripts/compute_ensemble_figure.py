"""Snakemake script: an ensemble figure's artifact from the merged ensembles it reads."""

from pathlib import Path

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.figures import figure_module

ensembles = {(Path(p).parent.name, Path(p).stem): read_dataset(p)
             for p in snakemake.input.ensembles}
write_dataset(figure_module(snakemake.params.figure).compute(snakemake.config, ensembles),
              snakemake.output[0])
