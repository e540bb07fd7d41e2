"""Ensembles of rod-chain fibres: sample -> shards -> merge -> averages (thesis Secs. 3.3, 4.4).

:mod:`.design` lays out the sample and the shards, :mod:`.run` runs one shard,
:mod:`.merge` joins the shards (and appends mirror images), :mod:`.statistics` averages
with Monte Carlo standard errors. The Snakemake rules of ``workflow/rules/ensembles.smk``
call them in that order.
"""
