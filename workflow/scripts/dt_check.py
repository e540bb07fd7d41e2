"""Snakemake script: the dt check's artifact and table (fibrepro.numerics.dt_check)."""

from pathlib import Path

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.numerics.dt_check import compare, markdown

ensembles = {(Path(p).parent.name, Path(p).stem): read_dataset(p)
             for p in snakemake.input.ensembles}
check = {Path(p).stem: read_dataset(p) for p in snakemake.input.check}
ds = compare(snakemake.params.sections, ensembles, check, snakemake.params.figures)
write_dataset(ds, snakemake.output.nc)
Path(snakemake.output.md).write_text(markdown(read_dataset(snakemake.output.nc)),
                                     encoding="utf-8")
