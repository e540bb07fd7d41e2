"""Snakemake script: publish the dt check's table and artifact to benchmarks/results/
(each only if it changed)."""

from fibrepro.numerics.dt_check import publish

publish(snakemake.input.md, snakemake.params.md)
publish(snakemake.input.nc, snakemake.params.nc)
