format: jb-book
root: intro
parts:
  - caption: Micromechanics
    chapters:
      - file: fig_4_7
      - file: fig_4_8
  - caption: Reference
    chapters:
      - file: errata
