"""Snakemake script: merge the stability map's blocks and write its tables."""

from pathlib import Path

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.numerics.stability_map import merge_blocks
from fibrepro.numerics.stability_tables import summary_markdown

s = snakemake.params.sections
stability = merge_blocks([read_dataset(p) for p in snakemake.input.blocks], s["settings"],
                         s["rod_chain"])
if snakemake.input.long:
    long = merge_blocks([read_dataset(p) for p in snakemake.input.long], s["settings"],
                        s["rod_chain"])
else:  # no fixed-step scheme in the map: an empty record with its provenance
    long = stability.drop_vars(list(stability.data_vars)).drop_dims(list(stability.dims))
    long.attrs = dict(stability.attrs)
write_dataset(stability, snakemake.output.nc)
write_dataset(long, snakemake.output.long)
if not snakemake.input.long:
    long = None
Path(snakemake.output.md).write_text(summary_markdown(stability, long), encoding="utf-8")
