"""Snakemake script: the long rechecks of one fixed-step integrator."""

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.numerics.stability_map import long_recheck

s = snakemake.params.sections
block = read_dataset(snakemake.input.block)
write_dataset(long_recheck(s["settings"], s["rod_chain"], snakemake.wildcards.integrator,
                           block), snakemake.output[0])
