"""Snakemake script: one block of the stability map (fibrepro.numerics.stability_map)."""

from fibrepro.artifacts import write_dataset
from fibrepro.numerics.stability_map import map_block

s = snakemake.params.sections
write_dataset(map_block(s["settings"], s["rod_chain"], snakemake.wildcards.integrator,
                        int(snakemake.wildcards.Nr)), snakemake.output[0])
