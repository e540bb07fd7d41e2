# Configuration files as users write them, each with what tests/test_config_yaml.py
# checks: under `refused`, the words of the message the file gets (`what`: "load" =
# load_config refuses it; "config" = it loads and validate_config refuses it; "warn"
# = it is valid and config_warnings warns); under `accepted`, the value a field is read
# as. A file's text is an overlay on config/config.yaml. The inputs built by code (alias
# bombs, deep nesting, oversized files) are in the test module.

refused:
  - id: duplicated-leaf
    what: load
    text: "materials:\n  Vf: 0.1\n  Vf: 0.2\n"
    words: "line 3: duplicated key 'Vf' (first at line 2)"
  - id: duplicated-section
    what: load
    text: "fig_4_8:\n  aspect_ratio: 50.0\nfig_4_8: {}\n"
    words: "line 3: duplicated key 'fig_4_8' (first at line 1)"
  - id: duplicated-json
    what: load
    text: "{\"materials\": {\"Vf\": 0.1, \"Vf\": 0.2}}"
    words: "duplicated key 'Vf'"
  - id: duplicated-flow
    what: load
    text: "materials: {Vf: 0.1, Vf: 0.2}\n"
    words: "duplicated key 'Vf'"
  - id: duplicated-in-list
    what: load
    text: "ensembles:\n  cases:\n    - {stiffness: 1, stiffness: 2}\n"
    words: "line 3: duplicated key 'stiffness'"
  - id: recursive-alias
    what: load
    text: "a: &a [1, *a]\n"
    words: "recursive document"
  - id: empty
    what: load
    text: ""
    words: "line 1: the file is empty"
  - id: comments-only
    what: load
    text: "# nothing here\n\n"
    words: "the file is empty"
  - id: list-top-level
    what: load
    text: "- materials\n- fig_4_7\n"
    words: "must be a mapping of sections"
  - id: scalar-top-level
    what: load
    text: "3\n"
    words: "not the scalar '3'"
  - id: null-top-level
    what: load
    text: "~\n"
    words: "not the scalar '~'"
  - id: integer-key
    what: load
    text: "materials:\n  1: 0.1\n"
    words: "line 2: key 1 is not a string"
  - id: null-key
    what: load
    text: "~: 1\n"
    words: "key None is not a string"
  - id: boolean-key
    what: load
    text: "true: 1\n"
    words: "key True is not a string"
  - id: two-documents
    what: load
    text: "materials: {}\n---\nfig_4_8: {}\n"
    words: "line 2: not valid YAML: expected a single document"
  - id: python-tag
    what: load
    text: "materials: !!python/object:os.system {}\n"
    words: "line 1: not valid YAML: could not determine a constructor"
  - id: syntax
    what: load
    text: "materials: [0.1, 0.2\n"
    words: "line 2: not valid YAML"
  - id: tab-indent
    what: load
    text: "materials:\n\tVf: 0.1\n"
    words: "line 2: not valid YAML"
  - id: yes-is-not-boolean
    what: config
    text: "ensembles:\n  mirror_pairs: yes\n"
    words: "ensembles.mirror_pairs: 'yes' is invalid: 'yes' is not of type 'boolean'"
  - id: date-is-a-string
    what: config
    text: "materials:\n  Vf: 2001-01-01\n"
    words: "materials.Vf: '2001-01-01' is invalid"
  - id: inf
    what: config
    text: "materials:\n  Em: .inf\n"
    words: "materials.Em: inf is not a finite number"
  - id: nan
    what: config
    text: "materials:\n  Vf: .NaN\n"
    words: "materials.Vf: nan is not a finite number"
  - id: merge-key
    what: config
    text: "base: &b {Vf: 0.1}\nmaterials:\n  <<: *b\n"
    words: "unknown key(s) '<<'"
  - id: results-braces
    what: config
    text: "results: out/{variant}\n"
    words: "results: 'out/{variant}' is invalid"
  - id: case-labels-collide
    what: config
    text: "ensembles:\n  cases:\n    - {stiffness: 2000, thesis_dt: 1e-3}\n    - {stiffness: 2000.0001, thesis_dt: 1e-3}\nfig_4_5: {stiffness: [2000]}\nfig_3_5: {stiffness: 2000}\nprocessed_part: {stiffness: 2000}\n"
    words: "share a file label"
  - id: too-many-shards
    what: config
    text: "ensembles:\n  n_fibres: 20002\n  shard_size: 1\nprocessed_part: {jackknife_groups: 73}\n"
    words: "shards (accepted: at most 10000, the four digits of shard_NNNN.nc)"
  - id: dt-above-stability
    what: warn
    text: "ensembles:\n  cases:\n    - {stiffness: 2e3, thesis_dt: 1e-3}\n    - {stiffness: 5e3, thesis_dt: 1e-3}\n    - {stiffness: 1e4, thesis_dt: 1e-3}\n    - {stiffness: 2e5, thesis_dt: 1e-2, thesis_fibres: 100}\n"
    words: "ensembles.cases[3].thesis_dt: 0.01 is above the largest stable step of the thesis scheme, 0.002 at stiffness 100000 and Nr = 30"
  - id: rod-chain-dt-above-stability
    what: warn
    text: "rod_chain:\n  dt: 5e-3\n"
    words: "rod_chain.dt (for fig_3_1): 0.005 is above the largest stable step"
  - id: softer-than-map
    what: warn
    text: "fig_3_1:\n  stiffness: 10.0\n"
    words: "stiffness 10, Nr = 10 is outside the stability map (not checked)"
  - id: days-of-ensembles
    what: warn
    text: "ensembles:\n  n_fibres: 100000\n  t_end: 3000.0\n"
    words: "core-days"
  - id: nul-byte
    what: load
    text: "rod_chain:\n  dt: 1e-3\u0000\n"
    words: "line 2: not valid YAML: the character #x0000 is not allowed"
  - id: tagged-int-not-integer
    what: load
    text: "ensembles:\n  n_fibres: !!int abc\n"
    words: "line 2: 'abc' tagged !!int is not an integer"
  - id: tagged-float-not-number
    what: load
    text: "rod_chain:\n  dt: !!float abc\n"
    words: "line 2: 'abc' tagged !!float is not a number"
  - id: unknown-tag
    what: load
    text: "rod_chain:\n  dt: !mytag 1\n"
    words: "line 2: not valid YAML: could not determine a constructor for the tag '!mytag'"
  - id: list-key
    what: load
    text: "[a, b]: 1\n"
    words: "line 1: a key is a list, not a string"
  - id: mapping-key
    what: load
    text: "{a: 1}: 1\n"
    words: "line 1: a key is a mapping, not a string"
  - id: explicit-complex-key
    what: load
    text: "? - a\n  - b\n: 1\n"
    words: "a key is a list, not a string"
  - id: flow-list-top-level
    what: load
    text: "[materials]\n"
    words: "top level must be a mapping of sections"
  - id: no-break-space-indent
    what: config
    text: "rod_chain:\n\u00a0 dt: 1e-3\n"
    words: "<top level>: unknown key(s) '\\xa0 dt'"
  - id: quoted-number
    what: config
    text: "materials:\n  Vf: '0.1'\n"
    words: "materials.Vf: '0.1' is invalid: '0.1' is not of type 'number' (accepted: number > 0 < 1)"
  - id: str-tag-number
    what: config
    text: "materials:\n  Vf: !!str 0.1\n"
    words: "materials.Vf: '0.1' is invalid"
  - id: underscore-digits
    what: config
    text: "materials:\n  Vf: 1_000\n"
    words: "'1_000' is not of type 'number'"
  - id: boolean-for-number
    what: config
    text: "materials:\n  Vf: true\n"
    words: "materials.Vf: True is invalid: True is not of type 'number'"
  - id: fraction-for-integer
    what: config
    text: "ensembles:\n  n_fibres: 100.5\n"
    words: "ensembles.n_fibres: 100.5 is invalid: 100.5 is not of type 'integer'"
  - id: negative-zero-step
    what: config
    text: "rod_chain:\n  dt: -0.0\n"
    words: "rod_chain.dt: -0.0 is invalid: -0.0 is less than or equal to the minimum of 0"
  - id: subnormal-step
    what: config
    text: "rod_chain:\n  dt: 5e-324\n"
    words: "rod_chain.dt: 5e-324 is invalid: fig_3_1.save_interval (0.1) would be more than 9007199254740992 steps"
  - id: subnormal-ensemble-step
    what: config
    text: "ensembles:\n  cases:\n    - {stiffness: 2e3, thesis_dt: 5e-324}\n    - {stiffness: 5e3, thesis_dt: 1e-3}\n    - {stiffness: 1e4, thesis_dt: 1e-3}\n    - {stiffness: 2e5, thesis_dt: 1e-3}\n"
    words: "ensembles.cases[0].thesis_dt: 5e-324 is invalid: save_interval (1.0) must be a whole number of steps, at most 9007199254740992"
  - id: hex-step
    what: config
    text: "rod_chain:\n  dt: 0x10\n"
    words: "rod_chain.dt: 16 is invalid: 16 is greater than the maximum of 0.1"
  - id: step-with-unit
    what: config
    text: "rod_chain:\n  dt: 1e-3 s\n"
    words: "rod_chain.dt: '1e-3 s' is invalid: '1e-3 s' is not of type 'number'"
  - id: nan-word
    what: config
    text: "materials:\n  Vf: NaN\n"
    words: "materials.Vf: 'NaN' is invalid"
  - id: json-nan
    what: config
    text: "{\"materials\": {\"Vf\": NaN}}"
    words: "materials.Vf: 'NaN' is invalid"
  - id: infinity-word
    what: config
    text: "materials:\n  Em: Infinity\n"
    words: "materials.Em: 'Infinity' is invalid"
  - id: null-tag
    what: config
    text: "rod_chain:\n  dt: !!null ''\n"
    words: "rod_chain.dt: None is invalid: None is not of type 'number'"
  - id: set-tag
    what: config
    text: "rod_chain:\n  variants: !!set {thesis, corrected}\n"
    words: "is not of type 'array'"
  - id: omap-tag
    what: config
    text: "materials: !!omap [{Vf: 0.1}]\n"
    words: "materials: [('Vf', 0.1)] is invalid: [('Vf', 0.1)] is not of type 'object'"
  - id: binary-tag
    what: config
    text: "results: !!binary aGVsbG8=\n"
    words: "results: b'hello' is invalid"
  - id: timestamp-tag
    what: config
    text: "results: !!timestamp 2001-01-01\n"
    words: "results: datetime.date(2001, 1, 1) is invalid"
  - id: no-variant
    what: config
    text: "rod_chain:\n  variants: []\n"
    words: "rod_chain.variants: [] is invalid: [] should be non-empty"
  - id: variant-twice
    what: config
    text: "rod_chain:\n  variants: [thesis, thesis]\n"
    words: "has non-unique elements"
  - id: variant-capitalised
    what: config
    text: "rod_chain:\n  variants: [Thesis]\n"
    words: "rod_chain.variants.0: 'Thesis' is invalid: 'Thesis' is not one of ['thesis', 'corrected']"
  - id: results-empty
    what: config
    text: "results: ''\n"
    words: "results: '' is invalid: '' should be non-empty"
  - id: results-null
    what: config
    text: "results:\n"
    words: "results: None is invalid"
  - id: results-line-break
    what: config
    text: "results: \"out\\nput\"\n"
    words: "results: 'out\\nput' is invalid: it holds the control character(s) #x0a"
  - id: results-tab
    what: config
    text: "results: \"out\\tput\"\n"
    words: "control character(s) #x09"
  - id: section-null
    what: config
    text: "materials:\n"
    words: "materials: None is invalid: None is not of type 'object'"
  - id: section-list
    what: config
    text: "materials: [1, 2]\n"
    words: "materials: [1, 2] is invalid"
  - id: section-capitalised
    what: config
    text: "Materials: {Vf: 0.1}\n"
    words: "<top level>: unknown key(s) 'Materials'"
  - id: unknown-figure-section
    what: config
    text: "fig_4_99: {aspect_ratio: 10}\n"
    words: "<top level>: unknown key(s) 'fig_4_99'"
  - id: key-with-trailing-space
    what: config
    text: "materials: {'Vf ': 0.1}\n"
    words: "materials: unknown key(s) 'Vf '"
  - id: anchor-holder-key
    what: config
    text: "base: &x 0.1\nmaterials: {Vf: *x}\n"
    words: "<top level>: unknown key(s) 'base'"
  - id: section-aliased-elsewhere
    what: config
    text: "materials: &m {Vf: 0.1}\nfig_4_8: *m\n"
    words: "fig_4_8: unknown key(s) 'Vf'"
  - id: no-ensemble-case
    what: config
    text: "ensembles:\n  cases: []\n"
    words: "ensembles.cases: [] is invalid: [] should be non-empty"
  - id: case-without-step
    what: config
    text: "ensembles:\n  cases:\n    - {stiffness: 2e3}\n"
    words: "ensembles.cases.0: 'thesis_dt' is a required property"
  - id: case-as-number
    what: config
    text: "ensembles:\n  cases: [2e3]\n"
    words: "ensembles.cases.0: 2000.0 is invalid: 2000.0 is not of type 'object'"
  - id: exponent-fibre-count
    what: config
    text: "ensembles:\n  n_fibres: 3.1e3\n"
    words: "processed_part.jackknife_groups: 20 is invalid: it must divide the 1550 independent pairs"

accepted:
  - id: byte-order-mark
    text: "\ufeffrod_chain:\n  dt: 2e-3\nfig_3_1: {save_interval: 0.1}\n"
    field: rod_chain.dt
    value: 0.002
  - id: windows-line-ends
    text: "rod_chain:\r\n  dt: 2e-3\r\nfig_3_1: {save_interval: 0.1}\r\n"
    field: rod_chain.dt
    value: 0.002
  - id: yaml-1.1-directive
    text: "%YAML 1.1\n---\nrod_chain: {dt: 2e-3}\nfig_3_1: {save_interval: 0.1}\n"
    field: rod_chain.dt
    value: 0.002
  - id: document-end-marker
    text: "rod_chain: {dt: 2e-3}\nfig_3_1: {save_interval: 0.1}\n...\n"
    field: rod_chain.dt
    value: 0.002
  - id: float-tag-on-quoted
    text: "rod_chain:\n  dt: !!float '2e-3'\nfig_3_1: {save_interval: 0.1}\n"
    field: rod_chain.dt
    value: 0.002
  - id: json-trailing-comma
    text: "{\"materials\": {\"Vf\": 0.2,}}"
    field: materials.Vf
    value: 0.2
  - id: leading-zero-is-decimal
    text: "ensembles:\n  seed: 0042\n"
    field: ensembles.seed
    value: 42
  - id: whole-float-for-integer
    text: "ensembles:\n  shard_size: 100.0\n"
    field: ensembles.shard_size
    value: 100.0
