# Draw any figure from its artifact alone: restyling a plot never recomputes its data.


rule render_figure:
    input:
        artifact=f"{RESULTS}/{{fig}}/{{fig}}.nc",
        code=lambda w: figure_code(w.fig),
    output:
        [f"{RESULTS}/{{fig}}/{{fig}}.{ext}" for ext in IMAGE_FORMATS],
    wildcard_constraints:
        fig=r"fig_[0-9a-z_]+",
    script:
        "../scripts/render_figure.py"
