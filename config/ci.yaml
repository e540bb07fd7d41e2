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
# Figs. 4.3/4.4: half the span (the three runs take ~10 s at 800 flow units); the other
# single-fibre figures take a few seconds each and keep the thesis values.
fig_4_3:
  t_end: 400.0
fig_period_vs_stiffness:
  Nr: [10]
  stiffness:
    start: 1.0e+2
    stop: 1.0e+6
    num: 3
fig_validation_continuum:
  mu:
    start: 1.0e+1
    stop: 1.0e+4
    num: 4
  fd_intervals: 200
  thresholds: 1
fig_validation_growth:
  mu: [60.0, 250.0]
  Nr: [8, 16]
  fit_Nr: [8]
  Re_sweep: [1.0e-1, 1.0e-5]
  sweep_Nr: 8
  held_mu: [250.0]
  held_Nr: 8
  held_ar: 16
fig_validation_shear:
  aspect_ratios: [10, 20]
  bisections: 1
  frames: 61
fig_validation_orbits:
  aspect_ratios: [10]
  stiffness: {start: 0.05, stop: 2.0, num: 3}
  frames: 81
fig_validation_drag:
  rigid_Nr: [2, 5]
  growth_Nr: [8, 16]
  growth_mu: [250.0]
  period_Nr: 10
  period_stiffness: [2.0e+3]
  period_p0: [[1.0, 0.0, 0.0]]
  period_figure: ["Fig. 3.2b"]
# Ensembles: 40 fibres over 60 flow units, two shards per ensemble; two stiffnesses of
# Fig. 4.5 only. Checks the wiring and the statistics, not the physics.
ensembles:
  n_fibres: 40
  shard_size: 10
  t_end: 60.0
  cases:
    - {stiffness: 2.0e+3, thesis_dt: 1.0e-2}
    - {stiffness: 5.0e+3, thesis_dt: 5.0e-3}
    - {stiffness: 2.0e+5, thesis_dt: 1.0e-3, thesis_fibres: 8}
fig_4_5:
  stiffness: [2.0e+5, 5.0e+3]
processed_part:
  jackknife_groups: 4
# Numerics: a 2 x 2 x 2 stability map over 50 flow units (the wiring, not the limits).
numerics:
  publish: results/numerics-published   # never over the committed thesis-resolution results
  tolerance_check:
    fibres: 8
  stability_map:
    methods: [scheme-corrected, radau]
    stiffness: [1.0e+2, 1.0e+4]
    Nr: [2, 10]
    orientations: [flow, oblique]
    t_end: 50.0
    long_t_end: 100.0
    long_Nr: 10
    thesis_cases:
      stiffness: [2.0e+5]
      Nr: [10]
# Drift controls: the CI ensembles; a 4-fibre Reynolds control over 120 flow units.
fig_drift_orientation:
  stiffness: [2.0e+3, 5.0e+3, 2.0e+5]
fig_drift_reynolds:
  Re: [0.1, 0.001]
  stiffness: [5.0e+3, 2.0e+5]
  n_fibres: 8
  t_end: 120.0
