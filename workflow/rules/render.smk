# Draw any figure from its artifact alone: restyling a plot never recomputes its data.


rule render_figure:
    input:
        f"{RESULTS}/{{fig}}/{{fig}}.nc",
    output:
        [f"{RESULTS}/{{fig}}/{{fig}}.{ext}" for ext in IMAGE_FORMATS],
    wildcard_constraints:
        fig=r"fig_[0-9a-z_]+",
    script:
        "../scripts/render_figure.py"
