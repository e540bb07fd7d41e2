# Numbers typed into the prose of the pages that tests/test_prose_numbers.py checks, each
# with why it cannot go stale. A reason that starts with benchmarks/results/<file>: names
# the committed result the number is read from; the test checks it is still there.
claims.md:
  "95": "definition: two standard errors make a 95 % interval for a normal estimate"
errata_ensembles.md:
  "81": "definition: a fourth-order tensor in three dimensions has 3^4 components"
  "2.57": "the thesis's printed value of b_2, a statement of the thesis"
  "93.3": "stated in tests/test_orientation.py's docstring and asserted there (fixed seeds, no build input)"
  "94.2": "stated in tests/test_orientation.py's docstring and asserted there (fixed seeds, no build input)"
fig_4_10.md: &ensemble_error
  "400": "benchmarks/results/ensemble_integrators.md: the span of that benchmark's fibres"
  "13": "benchmarks/results/dt_check.md: the largest curve difference over its SE, rounded"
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
