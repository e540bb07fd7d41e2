# Single-fibre figures (thesis Secs. 3.2 and 4.3): rod-chain runs against Jeffery's equation.
# Every rule reads the shared rod_chain section (N, Re, nu, dt, variants) and its own.


# Fig. 3.1: orbits of a rigid rod chain for several initial angles.
rule fig_3_1_artifact:
    input:
        code=figure_code("fig_3_1"),
    output:
        f"{RESULTS}/fig_3_1/fig_3_1.nc",
    params:
        figure="fig_3_1",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_3_1")},
    script:
        "../scripts/compute_figure.py"


rule fig_3_1:
    input:
        figure_files("fig_3_1"),


# Fig. 3.2: end-to-end vector of a rigid (a) and a flexible (b) fibre against Jeffery.
rule fig_3_2_artifact:
    input:
        code=figure_code("fig_3_2"),
    output:
        f"{RESULTS}/fig_3_2/fig_3_2.nc",
    params:
        figure="fig_3_2",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_3_2")},
    script:
        "../scripts/compute_figure.py"


rule fig_3_2:
    input:
        figure_files("fig_3_2"),


# Fig. 3.3: snapshots of a flexible fibre bending and twisting.
rule fig_3_3_artifact:
    input:
        code=figure_code("fig_3_3"),
    output:
        f"{RESULTS}/fig_3_3/fig_3_3.nc",
    params:
        figure="fig_3_3",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_3_3")},
    script:
        "../scripts/compute_figure.py"


rule fig_3_3:
    input:
        figure_files("fig_3_3"),


# Fig. 3.4: one rod (Nr = 1), several numbers of beads N.
rule fig_3_4_artifact:
    input:
        code=figure_code("fig_3_4"),
    output:
        f"{RESULTS}/fig_3_4/fig_3_4.nc",
    params:
        figure="fig_3_4",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_3_4")},
    script:
        "../scripts/compute_figure.py"


rule fig_3_4:
    input:
        figure_files("fig_3_4"),


# Fig. 3.6: nine consecutive frames of a strongly flexing fibre.
rule fig_3_6_artifact:
    input:
        code=figure_code("fig_3_6"),
    output:
        f"{RESULTS}/fig_3_6/fig_3_6.nc",
    params:
        figure="fig_3_6",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_3_6")},
    script:
        "../scripts/compute_figure.py"


rule fig_3_6:
    input:
        figure_files("fig_3_6"),


# Fig. 4.3: end-to-end vector of single fibres of several stiffnesses. The artifact
# also holds the waviness of the same runs, from which Fig. 4.4's artifact is derived.
rule fig_4_3_artifact:
    input:
        code=figure_code("fig_4_3"),
    output:
        f"{RESULTS}/fig_4_3/fig_4_3.nc",
    params:
        figure="fig_4_3",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_4_3")},
    script:
        "../scripts/compute_figure.py"


rule fig_4_3:
    input:
        figure_files("fig_4_3"),


# Fig. 4.4: waviness of the runs of Fig. 4.3, derived from its artifact (no new runs).
rule fig_4_4_artifact:
    input:
        runs=f"{RESULTS}/fig_4_3/fig_4_3.nc",
        code=figure_code("fig_4_4"),
    output:
        f"{RESULTS}/fig_4_4/fig_4_4.nc",
    params:
        figure="fig_4_4",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_4_3")},
    script:
        "../scripts/derive_figure.py"


rule fig_4_4:
    input:
        figure_files("fig_4_4"),


# Not in the thesis: first-orbit period against stiffness for three aspect ratios.
rule fig_period_vs_stiffness_artifact:
    input:
        code=figure_code("fig_period_vs_stiffness"),
    output:
        f"{RESULTS}/fig_period_vs_stiffness/fig_period_vs_stiffness.nc",
    params:
        figure="fig_period_vs_stiffness",
        sections=lambda w: {s: config[s] for s in ("rod_chain", "fig_period_vs_stiffness")},
    script:
        "../scripts/compute_figure.py"


rule fig_period_vs_stiffness:
    input:
        figure_files("fig_period_vs_stiffness"),
