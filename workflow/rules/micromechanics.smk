# Micromechanics figures (thesis Sec. 4.4.1): closed forms, no fibre simulation needed.


rule fig_4_7_artifact:
    input:
        code=figure_code("fig_4_7"),
    output:
        f"{RESULTS}/fig_4_7/fig_4_7.nc",
    params:
        figure="fig_4_7",
        sections=lambda w: {s: config[s] for s in ("materials", "fig_4_7")},
    script:
        "../scripts/compute_figure.py"


rule fig_4_7:
    input:
        figure_files("fig_4_7"),


rule fig_4_8_artifact:
    input:
        code=figure_code("fig_4_8"),
    output:
        f"{RESULTS}/fig_4_8/fig_4_8.nc",
    params:
        figure="fig_4_8",
        sections=lambda w: {s: config[s] for s in ("materials", "fig_4_8")},
    script:
        "../scripts/compute_figure.py"


rule fig_4_8:
    input:
        figure_files("fig_4_8"),
