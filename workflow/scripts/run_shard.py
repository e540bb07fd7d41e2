"""Snakemake script: run one ensemble shard (thin wrapper over fibrepro.ensemble.run)."""

from fibrepro.artifacts import write_dataset
from fibrepro.ensemble.design import case_for
from fibrepro.ensemble.run import run_shard

sections = snakemake.params.sections
case = case_for(sections, snakemake.wildcards.case)
write_dataset(run_shard(sections, snakemake.wildcards.variant, case,
                        int(snakemake.wildcards.shard), threads=snakemake.threads),
              snakemake.output[0])
