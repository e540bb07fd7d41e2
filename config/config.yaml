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
