"""Snakemake script: the thesis scheme at the thesis's own fibres (its claim on dt)."""

from fibrepro.artifacts import write_dataset
from fibrepro.numerics.stability_findings import thesis_cases

s = snakemake.params.sections
write_dataset(thesis_cases(s["settings"], s["rod_chain"]), snakemake.output[0])
