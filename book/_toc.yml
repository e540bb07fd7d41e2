format: jb-book
root: intro
parts:
  - caption: Models
    chapters:
      - file: jeffery
      - file: rodchain
  - caption: Single fibres
    chapters:
      - file: fig_3_1
      - file: fig_3_2
      - file: fig_3_3
      - file: fig_3_4
      - file: fig_3_6
      - file: fig_4_3
      - file: fig_4_3_noise
      - file: fig_4_4
      - file: fig_period_vs_stiffness
      - file: fig_beads_per_rod
  - caption: Ensembles
    chapters:
      - file: ensembles
      - file: fig_3_5
      - file: fig_4_5
      - file: fig_drift_orientation
      - file: fig_drift_reynolds
  - caption: Micromechanics and the processed part
    chapters:
      - file: fig_4_7
      - file: fig_4_8
      - file: fig_modulus_ratio
      - file: fig_4_10
      - file: fig_4_11
      - file: fig_4_11_tangent
      - file: fig_4_12
  - caption: Macroscopic models
    chapters:
      - file: fig_tensor_models
  - caption: Validation
    chapters:
      - file: validation
      - file: fig_validation_continuum
      - file: fig_validation_growth
      - file: fig_validation_shear
      - file: fig_validation_orbits
      - file: fig_validation_drag
  - caption: How to
    chapters:
      - file: howto
      - file: howto_cluster
  - caption: Reference
    chapters:
      - file: claims
      - file: errata
      - file: numerics
      - file: performance
      - file: references
