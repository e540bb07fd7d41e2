# JSON Schema (draft 2020-12) of config/config.yaml. fibrepro.config.validate_config checks a
# configuration against it before any computation and reports every violation by field path
# together with the accepted range.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: fibrepro configuration
type: object
additionalProperties: false
required: [results, materials, fig_4_7, fig_4_8, rod_chain, fig_3_1, fig_3_2, fig_3_3, fig_3_4,
           fig_3_6, fig_4_3, fig_period_vs_stiffness, ensembles, fig_3_5, fig_4_5,
           processed_part, numerics, fig_drift_orientation, fig_drift_reynolds,
           fig_modulus_ratio, fig_beads_per_rod, tensor_models, fig_validation_continuum,
           fig_validation_growth, fig_validation_shear,
           fig_validation_orbits]

$defs:
  tolerance:
    description: relative or absolute tolerance of an adaptive integrator
    type: number
    minimum: 1.0e-13
    maximum: 0.1
  integrator:
    description: >-
      how a rod chain is integrated (fibrepro.rodchain.Integrator): an adaptive method of
      fibrepro.rodchain.integrate with both tolerances, or a fixed-step one (the explicit
      scheme of Appendix A, RK4) at the step its section sets (no tolerances; checked in
      fibrepro.config)
    type: object
    additionalProperties: false
    required: [method]
    properties:
      method: {enum: [radau, dopri5, scheme, rk4]}
      rtol: {$ref: "#/$defs/tolerance"}
      atol: {$ref: "#/$defs/tolerance"}
  drag_laws:
    description: the corrected variant's drag laws (fibrepro.rodchain.drag), each one chain model of the figure
    type: array
    items: {enum: [beads, slender_body]}
    minItems: 1
    uniqueItems: true
  source:
    description: where each value of the section comes from (stated by the thesis, or chosen)
    type: object
    additionalProperties: {type: string}
  positive:
    type: number
    exclusiveMinimum: 0
  poisson:
    description: Poisson ratio of an isotropic solid
    type: number
    exclusiveMinimum: -1
    exclusiveMaximum: 0.5
  aspect_ratio:
    description: fibre aspect ratio l/d of a prolate spheroid
    type: number
    exclusiveMinimum: 1
    maximum: 1000000
  log_grid:
    type: object
    additionalProperties: false
    required: [start, stop, num]
    properties:
      start: {$ref: "#/$defs/aspect_ratio"}
      stop: {$ref: "#/$defs/aspect_ratio"}
      num: {type: integer, minimum: 2, maximum: 100000}
  rods:
    description: number of rods Nr in the fibre
    type: integer
    minimum: 1
    maximum: 1000
  beads:
    description: beads per rod N (rod half-length in fibre radii)
    type: integer
    minimum: 1
    maximum: 100
  stiffness:
    description: dimensionless fibre stiffness E / (eta gamma_dot)
    type: number
    exclusiveMinimum: 0
    maximum: 1.0e+12
  t_end:
    description: simulated time in flow units 1/gamma_dot (at least one save interval)
    type: number
    exclusiveMinimum: 0
    maximum: 100000
  save_interval:
    description: time between saved frames in flow units; a whole number of steps rod_chain.dt
    type: number
    exclusiveMinimum: 0
    maximum: 1000
  direction:
    description: initial direction of the straight fibre (any non-zero vector; normalised)
    type: array
    items: {type: number, minimum: -1.0e+6, maximum: 1.0e+6}
    minItems: 3
    maxItems: 3
  panel:
    description: one panel of Fig. 3.2
    type: object
    additionalProperties: false
    required: [Nr, stiffness, t_end]
    properties:
      Nr: {$ref: "#/$defs/rods"}
      stiffness: {$ref: "#/$defs/stiffness"}
      t_end: {$ref: "#/$defs/t_end"}
  time:
    description: a time in flow units 1/gamma_dot
    type: number
    minimum: 0
    maximum: 100000

properties:
  results:
    description: output folder (no braces, which Snakemake reads as wildcards)
    type: string
    minLength: 1
    pattern: "^[^{}]*$"
  materials:
    type: object
    additionalProperties: false
    required: [Em, Ef_over_Em, nu_f, nu_m, Vf]
    properties:
      Em: {$ref: "#/$defs/positive", description: matrix Young's modulus in GPa}
      Ef_over_Em: {$ref: "#/$defs/positive", description: fibre/matrix modulus ratio}
      nu_f: {$ref: "#/$defs/poisson"}
      nu_m: {$ref: "#/$defs/poisson"}
      Vf:
        description: fibre volume fraction
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
      source: {$ref: "#/$defs/source"}
  fig_4_7:
    type: object
    additionalProperties: false
    required: [aspect_ratio]
    properties:
      aspect_ratio: {$ref: "#/$defs/log_grid"}
      source: {$ref: "#/$defs/source"}
  fig_4_8:
    type: object
    additionalProperties: false
    required: [aspect_ratio, A_over_L]
    properties:
      aspect_ratio: {$ref: "#/$defs/aspect_ratio"}
      A_over_L:
        type: object
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start: {type: number, minimum: 0, maximum: 10}
          stop: {type: number, minimum: 0, maximum: 10}
          num: {type: integer, minimum: 2, maximum: 100000}
      source: {$ref: "#/$defs/source"}
  rod_chain:
    description: settings shared by every rod-chain run (thesis Sec. 2.3.4, Appendix A)
    type: object
    additionalProperties: false
    required: [N, Re, nu, dt, variants, corrected_integrator]
    properties:
      N: {$ref: "#/$defs/beads"}
      Re:
        description: particle Reynolds number pi a^2 rho gamma_dot / eta
        type: number
        exclusiveMinimum: 0
        maximum: 1000
      nu:
        description: fibre Poisson ratio (torsion constant)
        type: number
        exclusiveMinimum: -1
        maximum: 0.5
      dt:
        description: time step in flow units 1/gamma_dot (explicit scheme, Sec. 3.1)
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
      variants:
        description: rod-chain model variants to run, in plotting order
        type: array
        items: {type: string, enum: [thesis, corrected]}
        minItems: 1
        uniqueItems: true
      drag_law:
        description: >-
          hydrodynamic loads of the corrected variant (fibrepro.rodchain.drag): beads, the
          thesis's Stokes beads (Eqs. 2.73-2.74), or slender_body, anisotropic slender-body
          drag with the strain torque; the thesis variant always has the beads. Default
          beads.
        type: string
        enum: [beads, slender_body]
      corrected_integrator:
        description: >-
          integrator of the corrected variant in the single-fibre figures (the explicit
          scheme's step is dt)
        allOf:
          - $ref: "#/$defs/integrator"
          - properties:
              method: {enum: [radau, dopri5, scheme]}
      source: {$ref: "#/$defs/source"}
  fig_3_1:
    type: object
    additionalProperties: false
    required: [Nr, stiffness, alpha_deg, t_end, save_interval]
    properties:
      Nr: {$ref: "#/$defs/rods"}
      stiffness: {$ref: "#/$defs/stiffness"}
      alpha_deg:
        description: initial angles from the vorticity axis x2 (start in the x2-x3 plane)
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
        minItems: 1
        maxItems: 20
        uniqueItems: true
      t_end: {$ref: "#/$defs/t_end"}
      save_interval: {$ref: "#/$defs/save_interval"}
      source: {$ref: "#/$defs/source"}
  fig_3_2:
    type: object
    additionalProperties: false
    required: [p0, save_interval, panel_a, panel_b]
    properties:
      p0: {$ref: "#/$defs/direction"}
      save_interval: {$ref: "#/$defs/save_interval"}
      panel_a: {$ref: "#/$defs/panel"}
      panel_b: {$ref: "#/$defs/panel"}
      source: {$ref: "#/$defs/source"}
  fig_3_3:
    type: object
    additionalProperties: false
    required: [Nr, stiffness, p0, t_end, save_interval, times]
    properties:
      Nr: {$ref: "#/$defs/rods"}
      stiffness: {$ref: "#/$defs/stiffness"}
      p0: {$ref: "#/$defs/direction"}
      t_end: {$ref: "#/$defs/t_end"}
      save_interval: {$ref: "#/$defs/save_interval"}
      times:
        description: snapshot times (at most t_end)
        type: array
        items: {$ref: "#/$defs/time"}
        minItems: 1
        maxItems: 20
      source: {$ref: "#/$defs/source"}
  fig_3_4:
    type: object
    additionalProperties: false
    required: [Nr, beads, stiffness, p0, t_end, save_interval]
    properties:
      Nr: {$ref: "#/$defs/rods"}
      beads:
        description: the numbers of beads per rod N compared (they replace rod_chain.N)
        type: array
        items: {$ref: "#/$defs/beads"}
        minItems: 2
        maxItems: 10
        uniqueItems: true
      stiffness: {$ref: "#/$defs/stiffness"}
      p0: {$ref: "#/$defs/direction"}
      t_end: {$ref: "#/$defs/t_end"}
      save_interval: {$ref: "#/$defs/save_interval"}
      source: {$ref: "#/$defs/source"}
  fig_3_6:
    type: object
    additionalProperties: false
    required: [Nr, stiffness, p0, t_end, save_interval, frames, frame_interval, lead_time]
    properties:
      Nr: {$ref: "#/$defs/rods"}
      stiffness: {$ref: "#/$defs/stiffness"}
      p0: {$ref: "#/$defs/direction"}
      t_end: {$ref: "#/$defs/t_end"}
      save_interval: {$ref: "#/$defs/save_interval"}
      frames:
        description: number of consecutive frames
        type: integer
        minimum: 2
        maximum: 30
      frame_interval:
        description: time between frames in flow units
        type: number
        exclusiveMinimum: 0
        maximum: 1000
      lead_time:
        description: time from the first frame to the first fold of the fibre
        type: number
        minimum: 0
        maximum: 1000
      source: {$ref: "#/$defs/source"}
  fig_4_3:
    description: the runs of Figs. 4.3 and 4.4
    type: object
    additionalProperties: false
    required: [Nr, stiffness, p0, t_end, save_interval]
    properties:
      Nr: {$ref: "#/$defs/rods"}
      stiffness:
        description: fibre stiffnesses E / (eta gamma_dot); the largest is the rigid fibre
        type: array
        items: {$ref: "#/$defs/stiffness"}
        minItems: 2
        maxItems: 10
        uniqueItems: true
      p0: {$ref: "#/$defs/direction"}
      t_end: {$ref: "#/$defs/t_end"}
      save_interval: {$ref: "#/$defs/save_interval"}
      source: {$ref: "#/$defs/source"}
  fig_validation_continuum:
    description: the linearised elastica's rates and thresholds (not in the thesis)
    type: object
    additionalProperties: false
    required: [drag_ratios, mu, rates, thresholds, fd_intervals]
    properties:
      drag_ratios:
        description: zeta_par / zeta_perp, one panel each
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 10}
        minItems: 1
        maxItems: 4
        uniqueItems: true
      mu: {$ref: "#/$defs/log_grid"}
      rates: {type: integer, minimum: 2, maximum: 8}
      thresholds: {type: integer, minimum: 1, maximum: 6}
      fd_intervals: {type: integer, minimum: 50, maximum: 1000}
      source: {$ref: "#/$defs/source"}
  fig_validation_growth:
    description: the rod chain's bending growth rate against the elastica (not in the thesis)
    type: object
    additionalProperties: false
    required: [mu, Nr, fit_Nr, Re, thesis_Re, thesis_dt, amplitude, thesis_amplitude, e_folds,
               max_time, frames, rtol, atol, Re_sweep, sweep_Nr, sweep_mu, threshold_bracket,
               held_mu, held_Nr, held_ar, held_amplitude, held_atol]
    properties:
      mu:
        description: values of mu = zeta_perp eps_dot L^4 / B
        type: array
        items: {type: number, minimum: 1.0, maximum: 1.0e+5}
        minItems: 1
        maxItems: 20
        uniqueItems: true
      Nr:
        description: rods per fibre of the linear rates, ascending
        type: array
        items: {type: integer, minimum: 4, maximum: 160}
        minItems: 2
        maxItems: 8
        uniqueItems: true
      fit_Nr:
        description: rods per fibre of the seeded runs (each also in Nr)
        type: array
        items: {type: integer, minimum: 4, maximum: 160}
        minItems: 1
        maxItems: 4
        uniqueItems: true
      Re: {type: number, minimum: 1.0e-8, maximum: 1.0}
      thesis_Re: {type: number, minimum: 1.0e-8, maximum: 1.0}
      thesis_dt: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
      amplitude: {type: number, minimum: 1.0e-9, maximum: 1.0e-2}
      thesis_amplitude: {type: number, minimum: 1.0e-9, maximum: 1.0e-2}
      e_folds: {type: number, minimum: 1.0, maximum: 10.0}
      max_time: {type: number, exclusiveMinimum: 0, maximum: 50.0}
      frames: {type: integer, minimum: 8, maximum: 1000}
      rtol: {$ref: "#/$defs/tolerance"}
      atol: {$ref: "#/$defs/tolerance"}
      Re_sweep:
        description: Reynolds numbers of the inertia sweep
        type: array
        items: {type: number, minimum: 1.0e-8, maximum: 1.0}
        minItems: 2
        maxItems: 10
        uniqueItems: true
      sweep_Nr: {type: integer, minimum: 4, maximum: 160}
      sweep_mu: {type: number, minimum: 1.0, maximum: 1.0e+5}
      threshold_bracket:
        description: >-
          [low, high] bracket of mu in which the chain's bending rate changes sign (its own
          buckling threshold, found by root-finding)
        type: array
        items: {type: number, minimum: 1.0, maximum: 1.0e+5}
        minItems: 2
        maxItems: 2
      held_mu:
        description: values of mu = 96 ar^4 / E of the chain held at 45 degrees in shear
        type: array
        items: {type: number, minimum: 1.0, maximum: 1.0e+5}
        minItems: 1
        maxItems: 10
        uniqueItems: true
      held_Nr: {type: integer, minimum: 4, maximum: 80}
      held_ar:
        description: aspect ratio of the held chain, a multiple of held_Nr
        type: integer
        minimum: 4
        maximum: 400
      held_amplitude: {type: number, exclusiveMinimum: 0, maximum: 1.0e-2}
      held_atol: {$ref: "#/$defs/tolerance"}
      source: {$ref: "#/$defs/source"}
  fig_validation_shear:
    description: onset of buckling in simple shear against the elastica and Eq. 3.1 (not in the thesis)
    type: object
    additionalProperties: false
    required: [aspect_ratios, Nr, drag_laws, start_angle_deg, end_angle_deg, amplitude,
               growth_factor, noise_floor, bracket, bisections, frames, rtol, atol]
    properties:
      aspect_ratios:
        description: aspect ratios N Nr, each a multiple of Nr (checked in fibrepro.config)
        type: array
        items: {type: integer, minimum: 4, maximum: 200}
        minItems: 1
        maxItems: 8
        uniqueItems: true
      Nr: {type: integer, minimum: 4, maximum: 50}
      drag_laws: {$ref: "#/$defs/drag_laws"}
      start_angle_deg: {type: number, exclusiveMinimum: -45, exclusiveMaximum: 0}
      end_angle_deg: {type: number, minimum: -180, maximum: -90}
      amplitude: {type: number, minimum: 1.0e-9, maximum: 1.0e-2}
      growth_factor: {type: number, exclusiveMinimum: 1, maximum: 1.0e+4}
      noise_floor: {type: number, exclusiveMinimum: 0, maximum: 1}
      bracket:
        description: starting bracket [low, high] in units of each model's steady threshold (96 ar^4 / mu1 with the beads), low < high
        type: array
        items: {type: number, minimum: 1.0e-3, maximum: 10.0}
        minItems: 2
        maxItems: 2
      bisections: {type: integer, minimum: 0, maximum: 20}
      frames: {type: integer, minimum: 8, maximum: 2000}
      rtol: {$ref: "#/$defs/tolerance"}
      atol: {$ref: "#/$defs/tolerance"}
      source: {$ref: "#/$defs/source"}
  fig_validation_orbits:
    description: orbit classes of the rod chain in simple shear (not in the thesis)
    type: object
    additionalProperties: false
    required: [aspect_ratios, Nr, drag_laws, stiffness, start_angle_deg, end_angle_deg,
               amplitude, tilt_deg, onset_factor, frames, rtol, atol]
    properties:
      aspect_ratios:
        description: aspect ratios N Nr, each a multiple of Nr (checked in fibrepro.config)
        type: array
        items: {type: integer, minimum: 4, maximum: 200}
        minItems: 1
        maxItems: 8
        uniqueItems: true
      Nr: {type: integer, minimum: 4, maximum: 50}
      drag_laws: {$ref: "#/$defs/drag_laws"}
      stiffness:
        description: log grid of E in units of 96 ar^4 / mu1
        type: object
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start: {type: number, minimum: 1.0e-3, maximum: 10.0}
          stop: {type: number, minimum: 1.0e-3, maximum: 10.0}
          num: {type: integer, minimum: 2, maximum: 40}
      start_angle_deg: {type: number, exclusiveMinimum: -45, exclusiveMaximum: 0}
      end_angle_deg: {type: number, minimum: -180, maximum: -90}
      amplitude: {type: number, minimum: 1.0e-9, maximum: 1.0e-1}
      tilt_deg: {type: number, minimum: 0, maximum: 10}
      onset_factor: {type: number, exclusiveMinimum: 1, maximum: 1.0e+4}
      frames: {type: integer, minimum: 8, maximum: 2000}
      rtol: {$ref: "#/$defs/tolerance"}
      atol: {$ref: "#/$defs/tolerance"}
      source: {$ref: "#/$defs/source"}
  fig_validation_drag:
    description: the corrected chain with slender-body drag against the beads (not in the thesis)
    type: object
    additionalProperties: false
    required: [rigid_Nr, rigid_stiffness, growth_Nr, growth_mu, growth_Re, period_Nr,
               period_stiffness, period_p0, period_figure, periods, save_interval]
    properties:
      rigid_Nr:
        description: rods of the stiff chains, ascending (aspect ratio Nr)
        type: array
        items: {type: integer, minimum: 2, maximum: 200}
        minItems: 2
        maxItems: 8
        uniqueItems: true
      rigid_stiffness: {$ref: "#/$defs/stiffness"}
      growth_Nr:
        description: rods per fibre of the linear rates, ascending
        type: array
        items: {type: integer, minimum: 4, maximum: 160}
        minItems: 1
        maxItems: 8
        uniqueItems: true
      growth_mu:
        description: values of mu = zeta_perp eps_dot L^4 / B
        type: array
        items: {type: number, minimum: 1.0, maximum: 1.0e+5}
        minItems: 1
        maxItems: 20
        uniqueItems: true
      growth_Re: {type: number, minimum: 1.0e-8, maximum: 1.0}
      period_Nr: {$ref: "#/$defs/rods"}
      period_stiffness:
        description: stiffnesses of the period cases
        type: array
        items: {$ref: "#/$defs/stiffness"}
        minItems: 1
        maxItems: 10
      period_p0:
        description: initial direction of each period case (as many as period_stiffness)
        type: array
        items: {$ref: "#/$defs/direction"}
        minItems: 1
        maxItems: 10
      period_figure:
        description: the thesis figure of each period case (as many as period_stiffness)
        type: array
        items: {type: string, minLength: 1, maxLength: 40}
        minItems: 1
        maxItems: 10
      periods: {type: number, minimum: 1.0, maximum: 20.0}
      save_interval: {$ref: "#/$defs/save_interval"}
      source: {$ref: "#/$defs/source"}
  fig_period_vs_stiffness:
    description: first-orbit period against stiffness (not in the thesis)
    type: object
    additionalProperties: false
    required: [Nr, stiffness, p0, periods, save_interval]
    properties:
      Nr:
        description: rods per fibre, one curve each
        type: array
        items: {$ref: "#/$defs/rods"}
        minItems: 1
        maxItems: 10
        uniqueItems: true
      stiffness:
        description: log-spaced grid of E / (eta gamma_dot)
        type: object
        additionalProperties: false
        required: [start, stop, num]
        properties:
          start: {$ref: "#/$defs/stiffness"}
          stop: {$ref: "#/$defs/stiffness"}
          num: {type: integer, minimum: 2, maximum: 50}
      p0: {$ref: "#/$defs/direction"}
      periods:
        description: simulated span in rigid-chain periods (two zero crossings are needed)
        type: number
        exclusiveMinimum: 1
        maximum: 10
      save_interval: {$ref: "#/$defs/save_interval"}
      source: {$ref: "#/$defs/source"}
  ensembles:
    description: the initially isotropic ensembles of Figs. 3.5, 4.5 and 4.10-4.12
    type: object
    additionalProperties: false
    required: [n_fibres, Nr, seed, sampler, mirror_pairs, shard_size, t_end, save_interval,
               cases, corrected]
    properties:
      n_fibres:
        description: fibres per ensemble (even when mirror_pairs is true)
        type: integer
        minimum: 4
        maximum: 1000000
      Nr: {$ref: "#/$defs/rods"}
      seed:
        description: seed of the initial directions
        type: integer
        minimum: 0
        maximum: 18446744073709551615
      sampler:
        description: how the initial directions are drawn
        enum: [exact, accept_reject]
      mirror_pairs:
        description: second half of the sample = mirror images of the first half
        type: boolean
      shard_size:
        description: simulated fibres per shard (one Snakemake job)
        type: integer
        minimum: 1
        maximum: 100000
      t_end: {$ref: "#/$defs/t_end"}
      save_interval: {$ref: "#/$defs/save_interval"}
      cases:
        description: one ensemble per stiffness
        type: array
        minItems: 1
        maxItems: 20
        items:
          type: object
          additionalProperties: false
          required: [stiffness, thesis_dt]
          properties:
            stiffness: {$ref: "#/$defs/stiffness"}
            thesis_dt:
              description: time step of the thesis variant's explicit scheme
              type: number
              exclusiveMinimum: 0
              maximum: 0.1
            thesis_fibres:
              description: fibres the thesis variant runs (the first half-pairs of the sample)
              type: integer
              minimum: 2
              maximum: 1000000
      corrected:
        description: integrator of the corrected variant, an adaptive method
        allOf:
          - $ref: "#/$defs/integrator"
          - properties:
              method: {enum: [radau, dopri5]}
      source: {$ref: "#/$defs/source"}
  fig_3_5:
    description: orientation tensor of one ensemble against Jeffery
    type: object
    additionalProperties: false
    required: [stiffness]
    properties:
      stiffness: {$ref: "#/$defs/stiffness"}
      source: {$ref: "#/$defs/source"}
  fig_4_5:
    description: orientation tensors of several ensembles against Jeffery
    type: object
    additionalProperties: false
    required: [stiffness]
    properties:
      stiffness:
        type: array
        items: {$ref: "#/$defs/stiffness"}
        minItems: 1
        maxItems: 10
        uniqueItems: true
      source: {$ref: "#/$defs/source"}
  fig_modulus_ratio:
    description: influence of waviness and aspect ratio against Ef/Em (Sec. 4.4.1's claim)
    type: object
    additionalProperties: false
    required: [Ef_over_Em, A_over_L, aspect_ratio, aspect_ratio_range]
    properties:
      Ef_over_Em:
        description: log grid of Ef/Em (start and stop above 1)
        $ref: "#/$defs/log_grid"
      A_over_L:
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        minItems: 1
        maxItems: 20
      aspect_ratio: {$ref: "#/$defs/aspect_ratio"}
      aspect_ratio_range:
        type: array
        items: {$ref: "#/$defs/aspect_ratio"}
        minItems: 2
        maxItems: 2
      source: {$ref: "#/$defs/source"}
  fig_beads_per_rod:
    description: rigid-fibre period against beads per rod at a fixed aspect ratio
    type: object
    additionalProperties: false
    required: [aspect_ratio, beads, stiffness, p0, periods, save_interval]
    properties:
      aspect_ratio:
        description: N Nr, the same for every N (each N must divide it)
        type: integer
        minimum: 2
        maximum: 1000
      beads:
        type: array
        items: {$ref: "#/$defs/beads"}
        minItems: 2
        maxItems: 20
        uniqueItems: true
      stiffness: {$ref: "#/$defs/stiffness"}
      p0: {$ref: "#/$defs/direction"}
      periods: {type: number, exclusiveMinimum: 1, maximum: 100}
      save_interval: {type: number, exclusiveMinimum: 0, maximum: 10}
      source: {$ref: "#/$defs/source"}
  fig_drift_orientation:
    description: per-fibre orbit drift against the initial orbit constant (Sec. 4.3's claims)
    type: object
    additionalProperties: false
    required: [stiffness]
    properties:
      stiffness:
        description: the ensembles read (each the stiffness of one of ensembles.cases)
        type: array
        items: {$ref: "#/$defs/stiffness"}
        minItems: 1
        maxItems: 10
        uniqueItems: true
      source: {$ref: "#/$defs/source"}
  fig_drift_reynolds:
    description: orbit drift of a small ensemble at smaller particle Reynolds numbers
    type: object
    additionalProperties: false
    required: [Re, stiffness, n_fibres, t_end]
    properties:
      Re:
        description: particle Reynolds numbers to run (the largest first is not required)
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1000}
        minItems: 2
        maxItems: 10
        uniqueItems: true
      stiffness:
        description: E/(eta gamma_dot) of the fibres; the largest is the rigid control
        type: array
        items: {$ref: "#/$defs/stiffness"}
        minItems: 2
        maxItems: 10
        uniqueItems: true
      n_fibres:
        description: size of the sample drawn (its first half is run; even)
        type: integer
        minimum: 4
        maximum: 100000
      t_end:
        description: simulated time [1/gamma_dot]; longer than the 100-unit drift window
        type: number
        exclusiveMinimum: 100
        maximum: 100000
      source: {$ref: "#/$defs/source"}
  processed_part:
    description: the part cured at each moment of one ensemble (Figs. 4.10-4.12)
    type: object
    additionalProperties: false
    required: [stiffness, aspect_ratio, jackknife_groups]
    properties:
      stiffness: {$ref: "#/$defs/stiffness"}
      aspect_ratio: {$ref: "#/$defs/aspect_ratio"}
      jackknife_groups:
        description: groups of the delete-one-group jackknife (standard errors)
        type: integer
        minimum: 2
        maximum: 1000
      source: {$ref: "#/$defs/source"}
  tensor_models:
    description: orientation-tensor models and closures against the ensembles (fig_tensor_models)
    type: object
    additionalProperties: false
    required: [closures, fit_closure, rtol]
    properties:
      closures:
        description: closures of a4 compared (fibrepro.orientation_models.closures)
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [linear, quadratic, hybrid, ibof, orf, exact]}
      fit_closure:
        description: closure of the fitted models
        enum: [linear, quadratic, hybrid, ibof, orf, exact]
      rtol:
        description: relative tolerance of the tensor-model integrations
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-3
      source: {$ref: "#/$defs/source"}
  numerics:
    description: numerical studies of the book's Numerics page (target numerics)
    type: object
    additionalProperties: false
    required: [publish, dt_check, tolerance_check, stability_map]
    properties:
      publish:
        description: folder where the numerics target copies its results
        type: string
        minLength: 1
      tolerance_check:
        description: the corrected variant's first simulated fibres of each ensemble rerun at a finer tolerance (fibrepro.numerics.tol_check)
        type: object
        additionalProperties: false
        required: [fibres, ratio, skip]
        properties:
          fibres:
            description: simulated fibres per case (all of them where the corrected variant simulates fewer)
            type: integer
            minimum: 2
          ratio:
            description: the build's rtol and atol divided by this
            type: number
            exclusiveMinimum: 1
            maximum: 1000
          skip:
            description: ensemble figures without the check
            type: array
            items: {type: string, pattern: "^fig_[a-z0-9_]+$"}
            uniqueItems: true
      dt_check:
        description: the thesis variant's ensembles rerun at one step
        type: object
        additionalProperties: false
        required: [thesis_dt]
        properties:
          thesis_dt:
            description: step of the thesis variant's explicit scheme in the check
            type: number
            exclusiveMinimum: 0
            maximum: 0.1
      stability_map:
        description: largest stable step of each integrator over a grid of fibres
        type: object
        additionalProperties: false
        required: [methods, integrators, stiffness, Nr, orientations, t_end, long_t_end,
                   long_Nr, largest_step, smallest_step, max_steps, max_rod_steps,
                   long_max_rod_steps, thesis_cases]
        properties:
          methods:
            description: the labels of integrators to map (keys of integrators)
            type: array
            items: {type: string, pattern: "^[a-z0-9][a-z0-9-]*$"}
            minItems: 1
            uniqueItems: true
          integrators:
            description: >-
              what each label runs: the model variant and its integrator (the thesis
              variant only the explicit scheme; checked in fibrepro.config)
            type: object
            minProperties: 1
            propertyNames: {pattern: "^[a-z0-9][a-z0-9-]*$"}
            additionalProperties:
              type: object
              additionalProperties: false
              required: [variant, integrator]
              properties:
                variant: {enum: [thesis, corrected]}
                integrator: {$ref: "#/$defs/integrator"}
          stiffness:
            type: array
            items: {$ref: "#/$defs/stiffness"}
            minItems: 1
            maxItems: 50
            uniqueItems: true
          Nr:
            type: array
            items: {type: integer, minimum: 2, maximum: 1000}
            minItems: 1
            maxItems: 50
            uniqueItems: true
          orientations:
            type: array
            items: {enum: [shear_plane, vorticity, flow, oblique]}
            minItems: 1
            uniqueItems: true
          t_end: {$ref: "#/$defs/t_end"}
          long_t_end: {$ref: "#/$defs/t_end"}
          long_Nr: {type: integer, minimum: 2, maximum: 1000}
          largest_step: {type: number, exclusiveMinimum: 0, maximum: 10}
          smallest_step: {type: number, exclusiveMinimum: 0, maximum: 10}
          max_steps: {type: integer, minimum: 1, maximum: 1000000000}
          max_rod_steps: {type: number, minimum: 1, maximum: 1.0e+15}
          long_max_rod_steps: {type: number, minimum: 1, maximum: 1.0e+15}
          thesis_cases:
            description: the thesis's fibres, mapped for its claim on the time step
            type: object
            additionalProperties: false
            required: [stiffness, Nr]
            properties:
              stiffness:
                type: array
                items: {$ref: "#/$defs/stiffness"}
                minItems: 1
                maxItems: 50
                uniqueItems: true
              Nr:
                type: array
                items: {type: integer, minimum: 2, maximum: 1000}
                minItems: 1
                maxItems: 50
                uniqueItems: true
      source: {$ref: "#/$defs/source"}
