"""Snakemake script: merge the shards of one ensemble (fibrepro.ensemble.merge)."""

from fibrepro.artifacts import write_dataset
from fibrepro.ensemble.design import case_for
from fibrepro.ensemble.merge import merge_shards

sections = snakemake.params.sections
case = case_for(sections, snakemake.wildcards.case)
write_dataset(merge_shards(list(snakemake.input.shards), sections,
                           snakemake.wildcards.variant, case), snakemake.output[0])
