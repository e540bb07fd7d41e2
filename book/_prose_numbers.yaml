# Numbers typed into the prose of the pages that tests/test_prose_numbers.py checks, each
# with why it cannot go stale. A reason that starts with benchmarks/results/<file>: names
# the committed result the number is read from; the test checks it is still there.
claims.md:
  "95": "definition: two standard errors make a 95 % interval for a normal estimate"
  "0.01": "code: fibrepro.figures.common.INERTIA_ERROR, the inertial error of a rigid chain's path at Re = 0.1"
  "1": "code: fibrepro.figures.common.CONVERGED_FRACTION, the fraction of the estimate a converged number's error stays under"
errata_ensembles.md:
  "81": "definition: a fourth-order tensor in three dimensions has 3^4 components"
  "2.57": "the thesis's printed value of b_2, a statement of the thesis"
  "93.3": "stated in tests/test_orientation.py's docstring and asserted there (fixed seeds, no build input)"
  "94.2": "stated in tests/test_orientation.py's docstring and asserted there (fixed seeds, no build input)"
fig_4_10.md: &ensemble_error
  "400": "benchmarks/results/ensemble_integrators.md: the span of that benchmark's fibres"
  "14": "benchmarks/results/dt_check.md: the largest curve difference over its SE, rounded (tests/test_dt_check_prose.py)"
fig_4_11.md:
  <<: *ensemble_error
  "25": "definition: 20 jackknife groups of the 500 mirror pairs (config) hold 25 pairs each"
fig_4_12.md: *ensemble_error
fig_3_5.md: *ensemble_error
fig_4_5.md: *ensemble_error
numerics.md:
  "5.9": "ratio of two times of benchmarks/results/ensemble_integrators.md, which the page includes (explicit scheme over Radau 1e-5 at 1e4)"
  "8.2": "ratio of two times of benchmarks/results/ensemble_integrators.md, which the page includes (explicit scheme over Radau 1e-4 at 1e4)"
  "15.5": "benchmarks/results/work_precision.json: the speed-up at equal error at 2e5"
  "106": "the blow-up time of the thesis variant at Nr = 100 in the committed stability map (benchmarks/results/stability_map.nc)"
  "307": "the blow-up time of the thesis variant at Nr = 100 in the committed stability map (benchmarks/results/stability_map.nc)"
# A reason that starts with "one-off:" quotes a measurement of a run or a formula
# variant the build does not make (a diagnostic experiment described in the sentence):
# no artifact or test holds it, so it is not checked; the test caps how many there are.
ensembles.md:
  "14": "benchmarks/results/dt_check.md: the largest curve difference over its SE, rounded (tests/test_dt_check_prose.py)"
  "25": "definition: 20 jackknife groups of the 500 mirror pairs (config) hold 25 pairs each"
errata.md:
  "4.75": "the thesis's printed critical aspect ratio (captions of Figs. 3.2b and 3.5), a statement of the thesis"
  "0.577": "test: tests/test_shapes.py computes A/L of the listing's formula on its hooked fibre (test_the_errata_page_quotes_the_hooked_fibres_waviness)"
  "0.192": "test: tests/test_shapes.py computes A/L of the sine fit on its hooked fibre (test_the_errata_page_quotes_the_hooked_fibres_waviness)"
errata_micromechanics.md:
  "0.38": &microtest "test: tests/micromechanics/test_errata_numbers.py computes it from fibrepro.micromechanics (the printed-text variant, or the listing's form, against the listing or the Mori-Tanaka referee at the page's lamina) and checks the printed digits"
  "2.7": *microtest
  "12": *microtest
  "67": *microtest
  "95": *microtest
  "1.8": *microtest
  "18": *microtest
  "13": *microtest
  "49": *microtest
  "32": *microtest
  "44": *microtest
  "63": *microtest
  "81": *microtest
  "62": *microtest
  "5": *microtest
  "15": *microtest
  "0.0518": *microtest
  "0.0442": *microtest
  "0.438": *microtest
  "0.243": *microtest
  "0.2480": *microtest
  "0.2518": *microtest
  "0.084": *microtest
  "0.304": *microtest
  "4.3": *microtest
  "36": *microtest
  "0.368": *microtest
  "0.338": *microtest
  "1.5": *microtest
errata_rodchain.md:
  "12": &rodtest "test: tests/rodchain/test_errata_numbers.py reruns the diagnostic (the listing's equations or one fix, in the sentence's setting) and checks the printed digits"
  "106": "the blow-up time of the thesis variant at Nr = 100 in the committed stability map (benchmarks/results/stability_map.nc)"
  "1.1": *rodtest
  "2.2": *rodtest
  "0.49": *rodtest
  "3.84": *rodtest
  "7.67": *rodtest
  "0.021": *rodtest
  "0.28": *rodtest
  "0.996": *rodtest
  "0.999": *rodtest
  "1.9": *rodtest
  "0.11": *rodtest
  "0.76": *rodtest
  "0.03": *rodtest
  "28.5": *rodtest
  "39.8": *rodtest
  "0.19": *rodtest
fig_drift_orientation.md:
  "2.6": &classes "test: tests/test_drift_controls.py computes the share of an isotropic sample in each orbit class over 400 000 seeded directions, and the fibres of a 1000-fibre ensemble it gives"
  "88": *classes
  "26": *classes
  "13": *classes
fig_period_vs_stiffness.md:
  "27": "definition: the thesis-resolution grid, 3 aspect ratios by 9 stiffnesses (config) of one variant"
fig_validation_continuum.md:
  "48": "code: fibrepro.elastica.chebyshev.DEFAULT_N, the collocation's default resolution"
  "87": "citation: the volume of Phys. Rev. Lett. of Becker & Shelley (2001)"
  "198301": "citation: the article number of Becker & Shelley (2001) in Phys. Rev. Lett."
  "115": "citation: the volume of PNAS of Liu et al. (2018)"
  "9438": "citation: the first page of Liu et al. (2018) in PNAS"
fig_validation_growth.md:
  "0.9": "code: fibrepro.figures.fig_validation_growth.SHAPE_CORRELATION, the criterion's threshold"
howto_cluster.md:
  "120": "definition: three times the profile's 40 s (the plugin's rule, stated in the sentence)"
  "180": "the SLURM plugin's longest wait between status checks, a property of the plugin"
  "51": "definition: 4 x 5 + 3 x 10 + 1 shard jobs of the default configuration (stated in the sentence)"
  "8": "definition: one merge per (variant, case), 2 x 4 in the default configuration"
  "22.05": "the version of Debian's SLURM package the test ran with"
  "920": "benchmarks/results/ensemble_build.md: the peak memory of one process of the build"
  "3813": "benchmarks/results/ensemble_build.md: the shard jobs' busy core-seconds"
  "23": &shards "test: tests/test_cluster_prose.py computes the range of the mean shard times of benchmarks/results/ensemble_build.md"
  "104": *shards
intro.md:
  "3.11": "the oldest Python the project supports (pyproject.toml's requires-python)"
performance.md:
  "22": "a count of the operations in the thesis variant's step (fibrepro.rodchain.kernels), not a timing"
rodchain.md:
  "0.99996": *rodtest
fig_tensor_models.md:
  "1.5": "code: fibrepro.figures.fig_tensor_models.HALF_RATIO, the exact-closure criterion's threshold"
  "1.25": "asserted in tests/orientation_models/test_closure_test.py (fixed seeds, no build input): the exact closure's half-sample ratio stays below it"
  "1.75": "asserted in tests/orientation_models/test_closure_test.py (fixed seeds, no build input): the hybrid closure's half-sample ratio exceeds it"
