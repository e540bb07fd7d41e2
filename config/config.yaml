# fibrepro: the thesis parameters.
#
# Every value is either stated by the thesis or chosen here because the thesis does not
# state it. `source` beside each section says which, and why; the artifacts carry this
# file's values and the book's parameter tables are read back from the artifacts.
# Validated against fibrepro/schema/config.schema.yaml before anything is computed.

results: results            # folder (relative to the working directory) for all outputs

# Constituents of the composite (thesis Sec. 4.4.3, Fig. 4.11 caption).
materials:
  Em: 1.0                   # matrix Young's modulus [GPa]
  Ef_over_Em: 100.0         # fibre/matrix modulus ratio [-]
  nu_f: 0.30                # fibre Poisson ratio [-]
  nu_m: 0.35                # matrix Poisson ratio [-]
  Vf: 0.03                  # fibre volume fraction [-]
  source:
    Em: "chosen: the figures plot moduli divided by Em, so its value only sets units"
    Ef_over_Em: "stated: captions of Figs. 4.7, 4.8 and 4.11"
    nu_f: "stated for Fig. 4.11; chosen for Figs. 4.7 and 4.8, which state only Ef/Em"
    nu_m: "stated for Fig. 4.11; chosen for Figs. 4.7 and 4.8, which state only Ef/Em"
    Vf: "stated for Fig. 4.11 (the Appendix B listing uses 0.001); chosen for Figs. 4.7 and 4.8"

# Fig. 4.7: Tandon-Weng constants of the aligned lamina against fibre aspect ratio.
fig_4_7:
  aspect_ratio:             # log-spaced grid of fibre aspect ratios l/d (> 1)
    start: 1.1
    stop: 1000.0
    num: 121
  source:
    aspect_ratio: "chosen: the thesis does not give the plotted range"

# Fig. 4.8: Hsiao-Daniel constants of the wavy lamina against waviness A/L.
fig_4_8:
  aspect_ratio: 30.0        # fibre aspect ratio of the straight-fibre lamina (Tandon-Weng)
  A_over_L:                 # linear grid of waviness amplitude / wavelength (>= 0)
    start: 0.0
    stop: 0.3
    num: 121
  source:
    aspect_ratio: "chosen: the value of Fig. 4.11; Fig. 4.8 does not state it"
    A_over_L: "chosen: the thesis does not give the plotted range"

# Not in the thesis: the influence of waviness and aspect ratio against Ef/Em.
fig_modulus_ratio:
  Ef_over_Em:               # log grid of the fibre/matrix modulus ratio
    start: 2.0
    stop: 1.0e+4
    num: 15
  A_over_L: [0.02, 0.05, 0.1]
  aspect_ratio: 30.0
  aspect_ratio_range: [5.0, 1000.0]
  source:
    Ef_over_Em: "chosen: from nearly matched phases to stiffer than carbon in epoxy, around the thesis's 100"
    A_over_L: "chosen: slight, moderate and strong waviness within the range of Fig. 4.8"
    aspect_ratio: "chosen: the value of Figs. 4.8 and 4.11"
    aspect_ratio_range: "chosen: short to long fibres within the range of Fig. 4.7"

# ---------------------------------------------------------------------------------------
# Single fibres (thesis Secs. 3.2 and 4.3): the rod chain model of Sec. 2.3.4.
# Shared by Figs. 3.1-3.6 and 4.3-4.4. Lengths are in fibre radii, times in 1/gamma_dot.
rod_chain:
  N: 1                      # beads per rod (rod half-length in fibre radii)
  Re: 0.1                   # particle Reynolds number pi a^2 rho gamma_dot / eta
  nu: 0.3                   # fibre Poisson ratio (sets the torsion constant)
  dt: 1.0e-3                # time step [1/gamma_dot]
  variants: [thesis, corrected]  # rod-chain model variants to run and compare (fibrepro.rodchain)
  drag_law: beads           # the corrected variant's drag: beads (Eqs. 2.73-2.74) or slender_body (fibrepro.rodchain.drag)
  corrected_integrator:     # how the single-fibre figures integrate the corrected variant
    method: radau           # radau or dopri5 (fibrepro.rodchain.integrate), or scheme (explicit scheme at dt)
    rtol: 1.0e-6
    atol: 1.0e-6
  source:
    N: "stated: every rod-chain result of the thesis (Sec. 3.2, Figs. 3.1-4.4) uses N = 1"
    Re: "stated: captions of Figs. 4.3-4.5 and the Appendix A listing"
    nu: "stated: the Appendix A listing; the text gives no value"
    dt: "stated: Sec. 3.1, the largest stable step for runs up to 1000 flow units"
    variants: "chosen: 'thesis' is Appendix A as printed, 'corrected' fixes its twist, centre, angles and body vector (see the errata); each figure plots every variant listed"
    drag_law: "stated: the thesis's bead drag (Eqs. 2.73-2.74); slender_body is this package's option for the corrected variant (Keller & Rubinow 1976 coefficients, book Validation page), the thesis variant always keeps the beads"
    corrected_integrator: "chosen: Radau IIA (numba) at rtol = atol = 1e-6, the loosest tolerance that keeps the error in R/L (end-to-end vector over contour length) under 1e-4 on every run of the single-fibre figures against Radau at 1e-10 (tests/test_single_fibre_integrator.py checks Figs. 3.1, 3.2a and 3.6, benchmarks/work_precision_figures.py Figs. 4.3-4.4); method: scheme runs the explicit scheme at dt instead, as the thesis variant always does"

# Fig. 3.1: orbits of an effectively rigid fibre for several initial angles.
fig_3_1:
  Nr: 10                    # rods per fibre (aspect ratio N Nr = 10)
  stiffness: 2.0e+5         # E / (eta gamma_dot)
  alpha_deg: [15.0, 30.0, 45.0, 60.0, 75.0]   # initial angle from the vorticity axis x2
  t_end: 90.0               # simulated time [1/gamma_dot]
  save_interval: 0.1        # time between saved frames [1/gamma_dot]
  source:
    Nr: "stated: caption of Fig. 3.1 (Nr = 10, ar = 10)"
    stiffness: "stated: caption of Fig. 3.1"
    alpha_deg: "chosen: the thesis gives no angles; five starts in the x2-x3 plane, C = tan(alpha) from 0.27 to 3.7"
    t_end: "chosen: one orbit, just over the rigid chain's period 89.08"
    save_interval: "chosen: smooth curves; not a model parameter"

# Fig. 3.2: end-to-end vector against time, rod chain against Jeffery.
fig_3_2:
  p0: [1.0, 0.0, 0.0]       # initial direction (normalised before use)
  save_interval: 0.1        # time between saved frames [1/gamma_dot]
  panel_a:                  # (a) the rigid fibre
    Nr: 10
    stiffness: 2.0e+5
    t_end: 200.0
  panel_b:                  # (b) the flexible fibre
    Nr: 30
    stiffness: 2.0e+3
    t_end: 500.0
  source:
    p0: "stated: caption of Fig. 3.2"
    save_interval: "chosen: smooth curves; not a model parameter"
    panel_a.Nr: "stated: caption of Fig. 3.2 (a)"
    panel_a.stiffness: "stated: caption of Fig. 3.2 (a)"
    panel_a.t_end: "chosen: two periods of the rigid chain (89.1), four of Eq. 2.10 at Eq. 2.8's ae (52.1)"
    panel_b.Nr: "stated: caption of Fig. 3.2 (b)"
    panel_b.stiffness: "stated: caption of Fig. 3.2 (b)"
    panel_b.t_end: "chosen: at least two periods of the flexible fibre (117 in the thesis variant, 194 in the corrected one)"

# Fig. 3.3: snapshots of the flexible fibre of Fig. 3.2 (b).
fig_3_3:
  Nr: 30
  stiffness: 2.0e+3
  p0: [1.0, 0.0, 0.0]
  t_end: 70.0
  save_interval: 0.1
  times: [0.0, 28.0, 31.0, 34.0, 37.0, 45.0, 57.0, 62.0]   # snapshot times [1/gamma_dot]
  source:
    Nr: "stated: caption of Fig. 3.3"
    stiffness: "stated: caption of Fig. 3.3"
    p0: "stated: caption of Fig. 3.3"
    t_end: "chosen: the first flip of the fibre, both folds, and its straightening (about 65)"
    save_interval: "chosen: resolves the folds (about 5 flow units); not a model parameter"
    times: "chosen: the thesis does not give them; straight start, first fold, second fold"

# Fig. 3.4: with one rod (Nr = 1) the number of beads N does not change the motion.
fig_3_4:
  Nr: 1
  beads: [1, 2, 5, 10]      # values of N compared (replace rod_chain.N)
  stiffness: 2.0e+5
  p0: [0.5, 0.5, 0.7071067811865476]
  t_end: 30.0
  save_interval: 0.05
  source:
    Nr: "stated: caption of Fig. 3.4"
    beads: "chosen: the thesis shows several N without listing them"
    stiffness: "stated: caption of Fig. 3.4 (it plays no part with one rod)"
    p0: "chosen: the orientation of Sec. 4.3, off the shear plane so that all three components move"
    t_end: "chosen: more than two spin periods 4 pi"
    save_interval: "chosen: smooth curves; not a model parameter"

# Fig. 3.6: nine consecutive frames of a strongly flexing fibre.
fig_3_6:
  Nr: 30
  stiffness: 1.0e+4
  p0: [1.0, 0.0, 0.0]
  t_end: 80.0
  save_interval: 0.05
  frames: 9                 # number of consecutive frames
  frame_interval: 1.0       # time between frames [1/gamma_dot]
  lead_time: 2.0            # the first frame is this long before the first fold
  source:
    Nr: "stated: caption of Fig. 3.6"
    stiffness: "stated: caption of Fig. 3.6"
    p0: "chosen: not stated; the orientation of Figs. 3.2-3.3, whose first flip folds the fibre at once"
    t_end: "chosen: the first flip and its rebound"
    save_interval: "chosen: resolves contact between rods (a rod moves less than a radius per frame)"
    frames: "stated: Sec. 3.2 and Fig. 3.6 (9 consecutive frames)"
    frame_interval: "chosen: not stated; nine frames then span the fold and the rebound"
    lead_time: "chosen: the fold is the first minimum of the end-to-end length below half the fibre length"

# Figs. 4.3 and 4.4: single fibres of several stiffnesses from the same start. One set of
# runs serves both figures (4.3: end-to-end vector, 4.4: waviness).
fig_4_3:
  Nr: 30
  stiffness: [2.0e+5, 1.0e+4, 5.0e+3]
  p0: [0.5, 0.5, 0.7071067811865476]
  t_end: 800.0
  save_interval: 0.1
  source:
    Nr: "stated: captions of Figs. 4.3 and 4.4 (Nr = 30, ar = 30)"
    stiffness: "stated: Sec. 4.3 (2e5 the rigid fibre, 1e4 and 5e3 the flexible ones)"
    p0: "stated: Sec. 4.3, theta = phi = pi/4, i.e. [1/2, 1/2, 1/sqrt(2)]"
    t_end: "chosen: the thesis gives no span; long enough for the 1e4 fibre's drift (it sets in after about 330)"
    save_interval: "chosen: resolves the waviness peaks of the folds; not a model parameter"

# Not in the thesis: first-orbit period against fibre stiffness (target fig_period_vs_stiffness).
fig_period_vs_stiffness:
  Nr: [10, 20, 30]          # rods per fibre (aspect ratio N Nr)
  stiffness:                # log-spaced grid of E / (eta gamma_dot)
    start: 1.0e+2
    stop: 1.0e+6
    num: 9
  p0: [0.5, 0.5, 0.7071067811865476]
  periods: 2.3              # simulated span, in periods of the rigid chain
  save_interval: 0.05       # time between saved frames [1/gamma_dot]
  source:
    Nr: "chosen: the aspect ratios 10, 20, 30 named by the issue that asked for this figure"
    stiffness: "chosen: four decades around the thesis's stiffnesses (2e3 to 2e5)"
    p0: "chosen: the initial direction of Figs. 4.3-4.5"
    periods: "chosen: enough for two downward zero crossings of p1 at the rigid period"
    save_interval: "chosen: resolves the zero crossings; not a model parameter"

# Not in the thesis: validation against the linearised elastica (targets fig_validation_continuum,
# fig_validation_growth; `snakemake --cores 2 validation`). Book chapter "Validation against
# elastica theory".
fig_validation_continuum:
  drag_ratios: [1.0, 0.5]   # zeta_par / zeta_perp
  mu:                       # log-spaced grid of mu = zeta_perp eps_dot L^4 / B
    start: 1.0e+1
    stop: 1.0e+4
    num: 16
  rates: 4                  # leading rates kept per parity
  thresholds: 4             # thresholds kept (both parities together)
  fd_intervals: 200         # coarser finite-difference grid (Richardson with twice as many)
  source:
    drag_ratios: "chosen: 1 is the rod chain's bead drag (Eq. 2.73); 1/2 local slender-body theory, as in Becker & Shelley (2001)"
    mu: "chosen: three decades around the first thresholds (123.5 and 153.2)"
    rates: "chosen: the rigid motion and the first bending modes of each parity"
    thresholds: "chosen: the first two C-shaped and two S-shaped modes"
    fd_intervals: "chosen: measured to agree with the Chebyshev rates to 1e-6 on this grid"
fig_validation_growth:
  mu: [40.0, 80.0, 110.0, 140.0, 250.0, 500.0, 1000.0]
  Nr: [10, 20, 40, 80]      # linear rates (Jacobian) of the corrected chain
  fit_Nr: [10, 20]          # seeded runs, both variants
  Re: 1.0e-5                # the convergence study's Reynolds number (corrected chain)
  thesis_Re: 1.0e-3         # the thesis variant's seeded runs
  thesis_dt: 5.0e-5         # the thesis variant's explicit step (halved on instability)
  amplitude: 1.0e-6         # seeded joint displacement, in units of L (corrected)
  thesis_amplitude: 1.0e-4  # the same for the thesis variant
  e_folds: 5.0              # run length in e-folds of the continuum rate
  max_time: 6.0             # longest run [1/eps_dot]
  frames: 41                # saved frames per run
  rtol: 1.0e-8              # Radau tolerances of the corrected runs
  atol: 1.0e-13
  Re_sweep: [1.0e-1, 1.0e-2, 1.0e-3, 1.0e-4, 1.0e-5]
  sweep_Nr: 40
  sweep_mu: 250.0
  threshold_bracket: [60.0, 250.0]  # mu bracket of the chain's own threshold (root-finding)
  held_mu: [80.0, 250.0, 1000.0]  # mu = 96 ar^4 / E of the chain held at 45 deg in shear
  held_Nr: 20               # its rods
  held_ar: 40               # its aspect ratio (N = held_ar / held_Nr beads per rod)
  held_amplitude: 1.0e-4    # its seeded joint displacement, in units of L
  held_atol: 1.0e-10        # its Radau absolute tolerance
  source:
    mu: "chosen: seven values from a third of the first threshold (123.5) to eight times it"
    Nr: "chosen: the issue's 10, 20, 40, 80"
    fit_Nr: "chosen: the explicit scheme's cost grows like Nr^5 at fixed mu (stiffness ~ Nr^4)"
    Re: "chosen: a rod's rotation relaxes in 4 Re / (3 pi) = 4e-6, negligible against the rates"
    thesis_Re: "chosen: lets the explicit scheme take steps of 5e-5; compared with the corrected chain at the same Re"
    thesis_dt: "chosen: stable for the thesis variant at thesis_Re for these stiffnesses"
    amplitude: "chosen: the issue's 1e-6 of the length"
    thesis_amplitude: "chosen: at 1e-6 the listing's acos bending angle (with its 10 eps guard) loses the bend once joint angles fall below ~1e-7 rad (see the book)"
    e_folds: "chosen: growth by e^5 keeps a 1e-4 seed linear"
    max_time: "chosen: bounds the runs near the threshold, where the rate is small"
    frames: "chosen: enough points for the least-squares fit"
    rtol: "chosen: resolves a 1e-6 bend on a unit direction"
    atol: "chosen: as rtol"
    Re_sweep: "chosen: from the thesis's 0.1 (Sec. 2.3.4) down to the convergence study's"
    sweep_Nr: "chosen: a resolved chain"
    sweep_mu: "chosen: twice the first threshold"
    threshold_bracket: "chosen: about half and twice the continuum's mu1 (123.5); the chain's rate must change sign inside (checked)"
    held_mu: "chosen: below, above and well above the first threshold"
    held_Nr: "chosen: a resolved chain at which the shear figures' N > 1 is tested"
    held_ar: "chosen: two beads per rod, the mapping at N > 1"
    held_amplitude: "chosen: as thesis_amplitude, resolved at held_atol and still linear after e^5"
    held_atol: "chosen: 1e-13 costs Radau about 1/Re on this oblique axis (DEVELOPMENT); 1e-10 is 1e-6 of the seed"
fig_validation_shear:
  aspect_ratios: [10, 20, 30, 50]
  Nr: 10                    # rods per fibre; N = ar / Nr beads per rod
  drag_laws: [beads, slender_body]  # the corrected variant's drag laws, each a model of its own
  start_angle_deg: -5.0     # start angle from x1 towards x3 (negative: the compressional quarter)
  end_angle_deg: -120.0     # run until the rigid chain would reach this angle
  amplitude: 1.0e-4         # seeded joint displacement, in units of L
  growth_factor: 10.0       # onset: the seeded bend grows by more than this over the run
  noise_floor: 1.0e-3       # the running minimum of the bend is held at this fraction of the seed
  bracket: [0.05, 2.0]      # starting bracket of the bisection, in units of each model's steady threshold (96 ar^4 / mu1 with the beads)
  bisections: 6
  frames: 201               # saved frames per run
  rtol: 1.0e-8              # Radau tolerances of the corrected runs
  atol: 1.0e-13
  source:
    aspect_ratios: "chosen: the issue's 10, 20, 30, 50"
    Nr: "chosen: the thesis uses N = 1 (Nr = ar); at ar = 50 that costs about 160 s per corrected run and the explicit scheme is unstable at dt = 1e-3, so every chain has 10 rods and the aspect ratio comes from the beads per rod"
    drag_laws: "chosen: the thesis's beads and the slender-body drag of fibrepro.rodchain.drag (issue 14, item 6), to show what the drag law changes in the onset"
    start_angle_deg: "chosen: the compression rate there is 0.09, below every onset's threshold, so the growth window lies inside the run"
    end_angle_deg: "chosen: 30 degrees into the extensional quarter, where every seeded bend has peaked and decays"
    amplitude: "chosen: small against the length, large against the straight chain's own bend subtracted from it (the difference is linear in the seed)"
    growth_factor: "chosen: one decade of growth of a small seed, far from round-off and still linear"
    noise_floor: "chosen: a seed decayed below 1e-7 of the length is round-off, not a perturbation to grow from; near every onset the seed decays far less"
    bracket: "chosen: from a twentieth of the steady threshold to twice it; each end is checked to straddle the onset"
    bisections: "chosen: brackets the onset to 6 % in stiffness"
    frames: "chosen: resolves the rise and fall of the bend (about a flow unit each)"
    rtol: "chosen: resolves a 1e-4 bend on unit directions"
    atol: "chosen: as rtol"
fig_validation_orbits:
  aspect_ratios: [10, 20, 30, 50]
  Nr: 10                    # rods per fibre; N = ar / Nr beads per rod
  drag_laws: [beads, slender_body]  # the corrected variant's drag laws, each a model of its own
  stiffness:                # E in units of 96 ar^4 / mu1 (the bead chain's steady elastica threshold), for every model
    start: 0.02
    stop: 3.0
    num: 8
  start_angle_deg: -5.0     # start angle from x1 towards x3
  end_angle_deg: -175.0     # run until the rigid chain would reach this angle
  amplitude: 1.0e-3         # seeded in-plane joint displacement, in units of L
  tilt_deg: 1.0             # start tilted out of the shear plane by this angle
  onset_factor: 10.0        # growth factor of the quasi-static elastica line drawn
  frames: 301               # saved frames per run
  rtol: 1.0e-6              # Radau tolerances of the corrected runs
  atol: 1.0e-9
  source:
    aspect_ratios: "chosen: those of fig_validation_shear"
    Nr: "chosen: as fig_validation_shear (cost; the thesis uses N = 1)"
    drag_laws: "chosen: as fig_validation_shear, every model on the same stiffness grid so that a class change is read at the same fibre"
    stiffness: "chosen: from far below every onset to beyond the steady threshold, eight runs per aspect ratio"
    start_angle_deg: "chosen: as fig_validation_shear, before the compression grows"
    end_angle_deg: "chosen: one flip, nearly back along the flow"
    amplitude: "chosen: small against the length, large enough to show whether a bend grows within the flip"
    tilt_deg: "chosen: a small out-of-plane start, so that a chain can leave the plane (coil)"
    onset_factor: "chosen: the growth factor of fig_validation_shear's onset rule"
    frames: "chosen: resolves the most bent frame"
    rtol: "chosen: the single-fibre figures' tolerance (R/L error under 1e-4)"
    atol: "chosen: small against the 1e-3 seed"

# Not in the thesis: the corrected chain with slender-body drag against the bead drag
# (target fig_validation_drag; rod_chain.drag_law switches the other figures).
fig_validation_drag:
  rigid_Nr: [2, 5, 10, 20]  # stiff chains simulated in simple shear (aspect ratio Nr)
  rigid_stiffness: 2.0e+5   # E / (eta gamma_dot) of the stiff chains
  growth_Nr: [10, 20, 40, 80]   # linear rates (Jacobian), slender-body drag
  growth_mu: [80.0, 250.0, 1000.0]
  growth_Re: 1.0e-5
  period_Nr: 30             # flexible periods at the thesis's stiffnesses
  period_stiffness: [2.0e+3, 2.0e+5, 1.0e+4, 5.0e+3]
  period_p0: [[1.0, 0.0, 0.0], [0.5, 0.5, 0.7071067811865476], [0.5, 0.5, 0.7071067811865476], [0.5, 0.5, 0.7071067811865476]]
  period_figure: ["Fig. 3.2b", "Fig. 4.3", "Fig. 4.3", "Fig. 4.3"]
  periods: 2.3              # simulated span, in rigid periods of the chain's drag law
  save_interval: 0.05       # time between saved frames [1/gamma_dot]
  source:
    rigid_Nr: "chosen: from a two-rod chain to the aspect ratio of Fig. 3.1 and twice it"
    rigid_stiffness: "stated: the thesis's rigid fibre (Sec. 3.2)"
    growth_Nr: "chosen: the Nr of fig_validation_growth"
    growth_mu: "chosen: below, near and well above the first thresholds (123.5 to 153.2)"
    growth_Re: "chosen: as fig_validation_growth's Re, so that inertia is negligible"
    period_Nr: "stated: captions of Figs. 3.2b and 4.3 (Nr = 30)"
    period_stiffness: "stated: Fig. 3.2b (2e3) and Sec. 4.3 (2e5, 1e4, 5e3)"
    period_p0: "stated: caption of Fig. 3.2 (e1) and Sec. 4.3 (theta = phi = pi/4)"
    period_figure: "stated: the figure each case comes from"
    periods: "chosen: enough for two downward zero crossings of p1 at the rigid period"
    save_interval: "chosen: resolves the zero crossings; not a model parameter"

# ---------------------------------------------------------------------------------------
# Ensembles (thesis Secs. 3.3, 4.3 and 4.4.2; Figs. 3.5, 4.5, 4.10-4.12): initially
# isotropic fibres, each run as a single rod chain, split into shards (one Snakemake job
# each). One ensemble per stiffness and variant; figures pick the stiffnesses they plot.
ensembles:
  n_fibres: 1000            # fibres per ensemble (even: mirror pairs)
  Nr: 30                    # rods per fibre (aspect ratio N Nr)
  seed: 20061               # seed of the initial directions (numpy PCG64)
  sampler: exact            # exact: theta = arccos(1 - 2u), phi = 2 pi v; accept_reject: Sec. 4.4.2's grid
  mirror_pairs: true        # fibres n/2.. are the mirror images (x2 -> -x2) of the first n/2
  shard_size: 100           # simulated fibres per shard (one job)
  t_end: 300.0              # simulated time [1/gamma_dot]
  save_interval: 1.0        # time between saved frames [1/gamma_dot]
  cases:                    # one ensemble per stiffness
    - {stiffness: 2.0e+3, thesis_dt: 1.0e-3}
    - {stiffness: 5.0e+3, thesis_dt: 1.0e-3}
    - {stiffness: 1.0e+4, thesis_dt: 1.0e-3}
    - {stiffness: 2.0e+5, thesis_dt: 1.0e-3, thesis_fibres: 100}
  corrected:                # integrator of the corrected variant (fibrepro.rodchain.integrate)
    method: radau
    rtol: 1.0e-4
    atol: 1.0e-4
  source:
    n_fibres: "stated: Secs. 3.3 and 4.3 and Fig. 4.11 (1000 fibres)"
    Nr: "stated: captions of Figs. 3.5 and 4.5 (Nr = 30, ar = 30)"
    seed: "chosen: any fixed seed; the listing seeds from the clock, so its samples cannot be regenerated"
    sampler: "chosen: the exact isotropic sampler; the thesis's accept-reject grid (Sec. 4.4.2) biases a11 by +1/(3 N_phi) (errata)"
    mirror_pairs: "chosen: exact variance reduction for simple shear; the corrected variant simulates only the first half and mirrors it, the thesis variant (not mirror symmetric) simulates every fibre of the same sample"
    shard_size: "chosen: a shard of 100 fibres runs for 10-45 s on one core (benchmarks/ensemble_build.py), long against the 1 s start of a job, and is a multiple of the thesis variant's lockstep batch (20)"
    t_end: "chosen: the thesis gives no span; 300 flow units are 2.4 Jeffery periods with Eq. 2.8's ae and 1.1 rigid-chain periods, two flips of every ensemble"
    save_interval: "chosen: resolves the flips (about 10 flow units); not a model parameter"
    cases.stiffness: "stated: Fig. 3.5 (2e3), Sec. 4.3 and Fig. 4.5 (2e5 rigid, 1e4, 5e3)"
    cases.thesis_dt: "stated: the thesis's dt = 1e-3 (Sec. 3.1), because the thesis variant's equations do not converge as dt falls once fibres fold, so larger steps move its curves by many Monte Carlo standard errors (target dt_check, book Numerics page)"
    cases.thesis_fibres: "chosen: the rigid case costs 10x the flexible ones in the explicit scheme and its two variants agree to 5e-3 per fibre over 400 units, so the thesis variant runs 100 of its 1000 fibres (the first 50 and their mirror images)"
    corrected: "chosen: the numba Radau IIA at rtol = atol = 1e-4 (error in R/L about 1e-5 over 50 units, 10x faster than the thesis scheme at equal error; benchmarks/work_precision.py)"

# Figs. 3.5 and 4.5: orientation tensors of the ensembles against Jeffery's equation.
fig_3_5:
  stiffness: 2.0e+3
  source:
    stiffness: "stated: caption of Fig. 3.5 (rc = 4.75, E/(eta gamma_dot) = 2e3)"
fig_4_5:
  stiffness: [2.0e+5, 1.0e+4, 5.0e+3]
  source:
    stiffness: "stated: Sec. 4.3 (2e5 is the natural reading of the 'rigid' fibre)"

# Not in the thesis: beads per rod at a fixed aspect ratio (Sec. 3.2's "N = 1").
fig_beads_per_rod:
  aspect_ratio: 30          # N Nr, fixed; every N must divide it
  beads: [1, 2, 3, 5]
  stiffness: 2.0e+5
  p0: [0.5, 0.5, 0.7071067811865476]
  periods: 2.3              # simulated span, in periods of each rigid chain
  save_interval: 0.05
  source:
    aspect_ratio: "chosen: the aspect ratio of Figs. 3.2 (b)-4.5"
    beads: "chosen: divisors of 30 from one bead per rod (the thesis's) to rods of 5 beads"
    stiffness: "stated: the thesis's rigid fibre (Figs. 3.2 (a), 4.3)"
    p0: "chosen: the initial direction of Figs. 4.3-4.5"
    periods: "chosen: as the period figure, two crossings of p1 and p3 before the end"
    save_interval: "chosen: as the period figure; not a model parameter"

# Not in the thesis: the orbit drift fibre by fibre against C0, and at smaller Re.
fig_drift_orientation:
  stiffness: [2.0e+3, 5.0e+3, 1.0e+4, 2.0e+5]
  source:
    stiffness: "chosen: every stored ensemble (Figs. 3.5 and 4.5), so that each is tested"
fig_drift_reynolds:
  Re: [0.1, 0.01, 0.001]
  stiffness: [5.0e+3, 1.0e+4, 2.0e+5]
  n_fibres: 40
  t_end: 300.0
  source:
    Re: "chosen: the thesis's Re = 0.1 (captions of Figs. 4.3-4.5) and two decades below it, toward the Re -> 0 limit"
    stiffness: "chosen: the flexible stiffnesses of Sec. 4.3's drift claims and the rigid fibre (2e5) as the inertia-only control"
    n_fibres: "chosen: 20 independent fibres per run (the first half of a 40-fibre sample of the ensembles' seed): 180 fibre runs in all, a few minutes on two cores"
    t_end: "chosen: the ensembles' span (ensembles.t_end), so the drift window is the same"

# Figs. 4.10-4.12: the processed part cured at each moment of one ensemble.
processed_part:
  stiffness: 5.0e+3
  aspect_ratio: 30.0        # fibre aspect ratio of the Tandon-Weng lamina (N Nr)
  jackknife_groups: 20      # groups of the delete-one-group jackknife for the standard errors
  source:
    stiffness: "chosen: the thesis does not say which ensemble Figs. 4.10-4.12 use; 5e3, its most flexible fibre of Sec. 4.3, whose waviness matters most"
    aspect_ratio: "stated: caption of Fig. 4.11 (ar = 30)"
    jackknife_groups: "chosen: the engineering constants are non-linear in the mean stiffness; 20 groups of 50 fibres (25 mirror pairs)"

# Beyond the thesis: orientation-tensor models and closures against every ensemble.
tensor_models:
  closures: [linear, quadratic, hybrid, ibof, orf, exact]
  fit_closure: ibof         # closure of the fitted Folgar-Tucker, RSC and Strautins-Latz models
  rtol: 1.0e-6              # relative tolerance of the tensor-model integrations
  source:
    closures: "chosen: the closures industry uses (linear, quadratic, hybrid, IBOF, ORF) and the exact closure for Jeffery's equation"
    fit_closure: "chosen: IBOF, the closest of the approximate closures to the ensembles' a4 (measured on the page)"
    rtol: "chosen: far below the Monte Carlo error of a_ij (about 1e-2); the fits' finite-difference Jacobian uses a relative step of 1e-3"

# ---------------------------------------------------------------------------------------
# Numerics (book page "Numerics and performance"; not part of the default target: run
# `snakemake --cores 2 numerics`, which publishes its tables to benchmarks/results/).
numerics:
  publish: benchmarks/results  # where `numerics` copies its tables (the book reads them there)
  dt_check:                 # the thesis variant's ensembles again, at the thesis's own step
    thesis_dt: 1.0e-3       # replaces ensembles.cases[*].thesis_dt in the check ensembles
  tolerance_check:          # the corrected variant's first fibres again, at a finer tolerance
    fibres: 40              # simulated fibres per case (with their mirror images: 80)
    ratio: 10               # ensembles.corrected's rtol and atol divided by this
    skip: [fig_tensor_models]   # ensemble figures left out (their corrected numbers: not estimated)
  stability_map:            # the largest stable step of each integrator
    methods: [scheme-thesis, scheme-corrected, rk4, dopri5, radau]   # mapped, by label
    integrators:            # what each label runs: the model variant and its integrator
      scheme-thesis: {variant: thesis, integrator: {method: scheme}}
      scheme-corrected: {variant: corrected, integrator: {method: scheme}}
      rk4: {variant: corrected, integrator: {method: rk4}}
      dopri5: {variant: corrected, integrator: {method: dopri5, rtol: 1.0e-4, atol: 1.0e-4}}
      radau: {variant: corrected, integrator: {method: radau, rtol: 1.0e-4, atol: 1.0e-4}}
    stiffness: [1.0e+2, 1.0e+3, 1.0e+4, 1.0e+5, 1.0e+6, 1.0e+7]
    Nr: [2, 10, 30, 100]
    orientations: [shear_plane, vorticity, flow, oblique]
    t_end: 1000.0           # flow units of every run
    long_t_end: 1.0e+4      # flow units of the rechecks at Nr = long_Nr
    long_Nr: 30
    largest_step: 0.5       # top of the 1-2-5 ladder of fixed steps
    smallest_step: 1.0e-5   # bottom of the ladder
    max_steps: 200000       # step budget of the adaptive methods per run
    max_rod_steps: 5.0e+8   # cost bound of a fixed-step run: steps x stages x rods
    long_max_rod_steps: 1.5e+9  # the same for the long rechecks
    thesis_cases:           # the thesis's own fibres, for its claim on dt (Sec. 3.1)
      stiffness: [2.0e+3, 5.0e+3, 1.0e+4, 2.0e+5]
      Nr: [10, 30]
  source:
    publish: "chosen: the committed results folder, so the book shows the latest measurement with its machine and date"
    dt_check.thesis_dt: "stated: Sec. 3.1, the thesis's step for every run; checks that the larger steps of ensembles.cases[*].thesis_dt change no verdict"
    tolerance_check.fibres: "chosen: 40 of the 500 simulated fibres per case, 8 % of the corrected variant's cost, and a multiple of twice processed_part.jackknife_groups so that each half can be jackknifed; the difference of two runs of the same fibres has no Monte Carlo noise of its own, so the subsample estimates the mean change (book Numerics page)"
    tolerance_check.ratio: "chosen: a tenth of the tolerance; Radau's error is about proportional to it, so the change is 9/10 of the build's error (Richardson)"
    tolerance_check.skip: "chosen: fig_tensor_models integrates its closure models for about 40 s per compute whatever the fibre count, and the check computes each figure six times"
    stability_map.methods: "chosen: the explicit scheme of Appendix A for both variants, and three integrators of the corrected variant's ODE form (fibrepro.rodchain.integrators)"
    stability_map.integrators: "chosen: the fixed-step methods at the ladder's steps; the adaptive ones at rtol = atol = 1e-4, the ensembles' setting (ensembles.corrected)"
    stability_map.stiffness: "chosen: Issue 4's range, 1e2 to 1e7, one point per decade"
    stability_map.Nr: "chosen: from the shortest chain to 100 rods (the thesis uses 10 and 30)"
    stability_map.orientations: "chosen: a start in the shear plane at 45 degrees, along the vorticity, along the flow (buckles when flexible), and oblique (1/2, 1/2, 1/sqrt 2), the start of the work-precision benchmark"
    stability_map.t_end: "chosen: at least 1000 flow units (Issue 4; the thesis's longest runs)"
    stability_map.long_t_end: "chosen: 1e4 flow units at the thesis's Nr = 30 to check that a step stable for 1000 units stays stable"
    stability_map.largest_step: "chosen: above every stable step found"
    stability_map.smallest_step: "chosen: a run below it would take over 1e8 steps"
    stability_map.long_Nr: "stated: the thesis's Nr = 30 for its ensembles and Figs. 3.2-4.4"
    stability_map.max_steps: "chosen: bounds the cost of an adaptive explicit method forced to tiny steps; the run then stops with a named error"
    stability_map.max_rod_steps: "chosen: about a minute of one core (the explicit scheme does 7e6 rod-steps/s at Nr = 30); a step costing more is reported as an upper bound, not run"
    stability_map.long_max_rod_steps: "chosen: about 3.5 minutes of one core per recheck"
    stability_map.thesis_cases: "stated: the stiffnesses and rod counts of the thesis's single-fibre and ensemble runs (Secs. 3.2-4.3)"
