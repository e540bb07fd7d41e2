# Every judge pushed across each of its thresholds (tests/test_judges.py): per figure, rows
# [part of the claim, measured key, boundary, verdict just above, just below, at NaN].
# The boundaries are the thresholds the figure modules state, worked out by hand from
# each criterion (not read from the modules), so that a changed threshold fails the test.
fig_3_1:
  - [closed, thesis/closure, 0.05, does not hold, holds, undecided]
  - [closed, thesis/C_variation, 0.05, does not hold, holds, undecided]
  - [Jeffery's orbits, thesis/distance_eq_2_8, 0.05, reference-dependent, holds, undecided]
  - [Jeffery's orbits, thesis/distance_chain, 0.05, reference-dependent, holds, undecided]
fig_3_2:
  - [(a), thesis/a_distance_eq_2_8, 0.1, reference-dependent, holds, undecided]
  - [(b), thesis/b_shortening_chain, 0.05, holds, reference-dependent, undecided]
  - [(b), thesis/b_spread, 0.05, does not hold, holds, undecided]
  - [(b), thesis/b_estimates, 1.5, holds, does not hold, undecided]
  - [rc = 21.13, b_rc, 4.755, does not hold, holds, undecided]
  - [rc = 21.13, a_rc, 21.125, holds, does not hold, undecided]
fig_3_3:
  - [bent significantly, thesis/max_A_over_L, 0.05, holds, does not hold, undecided]
  - [twisted, thesis/max_out_of_plane, 2.0, holds, does not hold, undecided]
fig_3_4:
  - [beads N, thesis/spread, 0.001, does not hold, holds, undecided]
  - [lone rod, thesis/period_gap, 0.001, does not hold, holds, undecided]
  - [contradicts, eq_2_10_gap, 0.1, holds, does not hold, undecided]
fig_3_5:
  - [shorter period, thesis/shortening_eq_2_8, 0.05, holds, reference-dependent, undecided]
  - [shear plane, thesis/drift, 0.1, holds, does not hold, undecided]
  - [a22 falls, thesis/late_a22, 0.06, does not hold, holds, undecided]
  - [double peaks, thesis/doubles, 0.5, holds, does not hold, undecided]
fig_3_6:
  - [bounce back, thesis/min_length, 0.5, does not hold, holds, undecided]
  - [bounce back, thesis/rebound, 0.1, holds, does not hold, undecided]
  - [passes through, thesis/pass_throughs, 0.5, holds, does not hold, undecided]
fig_4_3:
  - [visually identically, thesis/distance_eq_2_8, 0.1, reference-dependent, holds, undecided]
  - [period that decreases, thesis/first_period_5000, 247.5, does not hold, holds, undecided]
  - [1e+04 drifts toward C = 0, thesis/C_ratio_10000, 0.5, does not hold, holds, undecided]
  - [5e+03 drifts toward C = infinity, thesis/C_ratio_5000, 2.0, holds, does not hold, undecided]
  - [different directions, thesis/C_ratio_5000, 2.0, holds, does not hold, undecided]
fig_4_4:
  - [remains zero, thesis/peak_200000, 0.01, does not hold, holds, undecided]
  - [remains zero, thesis/peak_listing_200000, 0.01, does not hold, holds, undecided]
  - [largest waviness, thesis/peak_5000, 0.1, holds, does not hold, undecided]
  - [largest waviness, thesis/peak_listing_10000, 0.2, does not hold, holds, undecided]
  - [more time in flexure, thesis/flexed_10000, 0.2, holds, does not hold, undecided]
fig_4_5:
  - [rigid rod chains, thesis/2e5_gap_eq_2_8, 0.1, reference-dependent, holds, undecided]
  - [= 10000 the orbits, thesis/1e4_drift, -0.1, does not hold, holds, undecided]
  - [= 5000 the orbits, thesis/5e3_drift, 0.1, holds, does not hold, undecided]
fig_4_7:
  - [E11 increases, E11_smallest_rise, 0.0, holds, does not hold, undecided]
  - [E11 increases, E11_reached, 0.95, holds, does not hold, undecided]
  - [E22 hardly, E22_range_ratio, 0.1, does not hold, holds, undecided]
  - [nu12 hardly, nu12_range_ratio, 0.1, does not hold, holds, undecided]
fig_4_8:
  - [E11 decreases, E11_largest_step, 0.0, does not hold, holds, undecided]
  - [E11 decreases, E11_loss, 0.5, holds, does not hold, undecided]
  - [E22 is hardly, E22_range_ratio, 0.1, does not hold, holds, undecided]
  - [nu12 first, nu12_min_inside, 0.5, holds, does not hold, undecided]
fig_4_10:
  - [isotropic, thesis/departure, 0.05, does not hold, holds, undecided]
fig_4_11:
  - [follows a11, thesis/5e3_corr_E22_a22, 0.9, holds, does not hold, undecided]
  - [follows a11, thesis/5e3_corr_E11_a11, 0.9, holds, does not hold, undecided]
  - [over-predicts E11, thesis/5e3_E11_share_up, 0.9, holds, does not hold, undecided]
  - [over-predicts E11, thesis/5e3_E11_up, 0.5, holds, does not hold, undecided]
  - [largest where, thesis/5e3_corr_E11_gap_waviness, 0.9, holds, does not hold, undecided]
  - [E22 as well, thesis/5e3_E22_share_up, 0.9, holds, does not hold, undecided]
  - [slightly, thesis/5e3_nu12_largest_relative, 0.04, does not hold, holds, undecided]
fig_4_12:
  - [rises and falls, thesis/maxima, 1.5, holds, does not hold, undecided]
fig_tensor_models:
  - [exact closure, thesis/half_ratio_exact, 1.5, does not hold, holds, undecided]
  - [exact closure, corrected/half_ratio_exact, 1.5, does not hold, holds, undecided]
  - [IBOF (Chung, thesis/ibof_margin, 0.0, holds, does not hold, undecided]
  - [closed by IBOF, thesis/ibof_gap_se, 2.0, does not hold, holds, undecided]
  - [fitted Folgar, corrected/fit_ratio_rsc, 2.0, does not hold, holds, undecided]
  - [stiffness predicted, thesis/stiffness_error_ibof, 0.01, does not hold, holds, undecided]
  - [flexibility looks like, thesis/ci_flexible_minus_rigid, 0.0, holds, does not hold, undecided]
fig_period_vs_stiffness:
  - [more flexible, thesis/smallest_change, -0.0001, holds, does not hold, undecided]
  - [inversely, thesis/largest_change, 0.0, does not hold, holds, undecided]
  - [Eq. 3.1, thesis/onset_gap, 0.0, does not hold, holds, undecided]
fig_validation_continuum:
  - [four digits, rate_difference, 0.0001, does not hold, holds, undecided]
  - [four digits, threshold_difference, 0.0001, does not hold, holds, undecided]
  - [C-shaped, first_is_even, 0.5, holds, does not hold, undecided]
fig_validation_growth:
  - [converges, corrected/error, 0.002, does not hold, holds, undecided]
  - [second order, corrected/order_min, 1.5, holds, does not hold, undecided]
  - [second order, corrected/order_max, 2.5, does not hold, holds, undecided]
  - [seeded run is, corrected/fit_deviation, 0.001, does not hold, holds, undecided]
  - [(same Re, thesis/fit_deviation, 0.01, does not hold, holds, undecided]
  - [1e-6 of the length, thesis/small_seed_deviation, 0.01, does not hold, holds, undecided]
  - [atan2, thesis/small_seed_atan2_deviation, 0.01, does not hold, holds, undecided]
  - [inertia, corrected/inertia_excess, 0.0, holds, does not hold, undecided]
  - [converges to the elastica's mu1, corrected/threshold_error, 0.001, does not hold, holds, undecided]
  - [seeded fits is its Jacobian, corrected/threshold_fit_deviation, 0.001, does not hold, holds, undecided]
  - [at the corrected chain's threshold, thesis/threshold_deviation, 0.001, does not hold, holds, undecided]
  - [half its planar-extension, corrected/held_deviation, 0.005, does not hold, holds, undecided]
  - [the elastica's at eps_dot, corrected/held_error, 0.01, does not hold, holds, undecided]
fig_validation_shear:
  - [critical buckle, thesis/over_eq_3_1, 1.0, does not hold, holds, undecided]
  - [critical buckle, corrected/over_eq_3_1, 1.0, does not hold, holds, undecided]
  - [softer fibre, thesis/over_steady, 1.0, does not hold, holds, undecided]
  - [softer fibre, corrected/over_steady, 1.0, does not hold, holds, undecided]
  - [quasi-static, corrected/from_quasi_static, 0.25, does not hold, holds, undecided]
  - [critical buckle, 'corrected, slender-body/over_eq_3_1', 1.0, does not hold, holds, undecided]
  - [softer fibre, 'corrected, slender-body/over_steady', 1.0, does not hold, holds, undecided]
  - [quasi-static, 'corrected, slender-body/from_quasi_static', 0.25, does not hold, holds, undecided]
  - [than the bead drag, 'corrected, slender-body/over_beads', 1.0, does not hold, holds, undecided]
fig_validation_orbits:
  - [rigid orbit, thesis/bent_above_eq_3_1, 1.0e-09, does not hold, holds, undecided]
  - [rigid orbit, corrected/bent_above_eq_3_1, 1.0e-09, does not hold, holds, undecided]
  - [rigid orbit, 'corrected, slender-body/bent_above_eq_3_1', 1.0e-09, does not hold, holds, undecided]
  - [bends less, 'corrected, slender-body/shortening_over_beads', 1.0, does not hold, holds, undecided]
fig_validation_drag:
  - [derived Jeffery, corrected/rigid_deviation, 0.001, does not hold, holds, undecided]
  - [nearer as Nr, corrected/eq_2_8_gap, 0.2, does not hold, holds, undecided]
  - [nearer as Nr, corrected/eq_2_8_gap_falls, 0.5, holds, does not hold, undecided]
  - [at its drag ratio, corrected/growth_error, 0.01, does not hold, holds, undecided]
  - [at its drag ratio, corrected/growth_order, 1.5, holds, does not hold, undecided]
  - [changes the flexible, corrected/period_ratio_max, 0.9, does not hold, holds, undecided]
numerics:
  - [largest time step, thesis/unstable, 0.5, does not hold, holds, undecided]
  - [largest time step, thesis/smallest_stable_step, 0.0010717734625362932, does not hold, holds, undecided]  # 1e-3 * 2**0.1
  - [largest time step, thesis/smallest_stable_step, 0.0009330329915368074, holds, does not hold, undecided]  # 1e-3 * 2**-0.1
