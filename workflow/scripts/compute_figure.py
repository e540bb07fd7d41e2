"""Snakemake script: one figure's artifact from its declared inputs (fibrepro.figures.registry)."""

from pathlib import Path

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.figures.registry import artifact, ensemble_key

inputs = snakemake.input
runs = read_dataset(inputs.runs) if hasattr(inputs, "runs") else None
ensembles = ({ensemble_key(p): read_dataset(p) for p in inputs.ensembles}
             if hasattr(inputs, "ensembles") else None)
dt_check = read_dataset(inputs.dt_check) if hasattr(inputs, "dt_check") else None
refined = ({Path(p).parent.name: read_dataset(p) for p in inputs.refined}  # by case
           if hasattr(inputs, "refined") else None)
write_dataset(artifact(snakemake.params.figure, snakemake.params.sections, runs=runs,
                       ensembles=ensembles, dt_check=dt_check, refined=refined),
              snakemake.output[0])
