"""Snakemake script: publish the dt check's table to benchmarks/results/ (if it changed)."""

from fibrepro.numerics.dt_check import publish

publish(snakemake.input[0], snakemake.params.dest)
