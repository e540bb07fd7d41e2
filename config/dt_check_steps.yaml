# Overlay for the dt check at thesis resolution (book page "Numerics and performance"):
# the ensembles' thesis variant at the largest step stable for each stiffness, so that
# `snakemake --cores 2 dt_check --configfile config/dt_check_steps.yaml` reruns it at
# numerics.dt_check.thesis_dt (the thesis's 1e-3, the default build's step) and publishes
# benchmarks/results/dt_check.{md,nc}; the ensemble figures of the default build read
# that dt_check.nc for the thesis variant's numerical errors (fibrepro.figures.step_error).
# Only thesis_dt differs from config/config.yaml (the cases list is replaced whole).
ensembles:
  cases:
    - {stiffness: 2.0e+3, thesis_dt: 1.0e-2}
    - {stiffness: 5.0e+3, thesis_dt: 5.0e-3}
    - {stiffness: 1.0e+4, thesis_dt: 2.0e-3}
    - {stiffness: 2.0e+5, thesis_dt: 1.0e-3, thesis_fibres: 100}
