# Small profile for CI and the workflow tests: the same physics on coarser grids.
# Used with `snakemake --configfile config/ci.yaml` (or --profile workflow/profiles/ci);
# values given here replace those of config/config.yaml, the rest are kept.
fig_4_7:
  aspect_ratio:
    start: 1.1
    stop: 1000.0
    num: 13
fig_4_8:
  A_over_L:
    start: 0.0
    stop: 0.3
    num: 13
