# JSON Schema (draft 2020-12) of config/config.yaml. fibrepro.config.validate_config checks a
# configuration against it before any computation and reports every violation by field path
# together with the accepted range.
$schema: "https://json-schema.org/draft/2020-12/schema"
title: fibrepro configuration
type: object
additionalProperties: false
required: [results, materials, fig_4_7, fig_4_8]

$defs:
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

properties:
  results:
    description: output folder
    type: string
    minLength: 1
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
