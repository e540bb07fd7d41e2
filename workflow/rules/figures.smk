# Figure artifacts: one rule pair per figure of the registry (fibrepro.figures.registry),
# made from what the figure module declares, nothing typed here per figure:
#
#   <fig>_artifact   results/<fig>/<fig>.nc from the module's SECTIONS of the configuration
#                    and, where it declares them, the artifact it is DERIVED_FROM or the
#                    merged ensembles of its ensembles_needed (and then the published dt
#                    check, benchmarks/results/dt_check.nc, where it exists: the thesis
#                    variant's numerical errors, fibrepro.figures.step_error) and the
#                    refined subsample shards of tol_check.smk (the corrected variant's
#                    numerical errors, fibrepro.numerics.tol_check); its code
#                    inputs are every
#                    fibrepro module it imports, so editing one reruns only its figures
#   <fig>            the artifact drawn (render.smk)

from fibrepro.figures.step_error import PUBLISHED as STEP_ERROR_PUBLISHED


def figure_inputs(name):
    """The inputs of a figure's artifact rule, from its module's declarations."""
    inputs = {"code": figure_code(name)}
    inputs["compiled"] = compiled_kernels(inputs["code"])
    if (source := REGISTRY.derived_from(name)) is not None:
        inputs["runs"] = f"{RESULTS}/{source}/{source}.nc"
    if REGISTRY.reads_ensembles(name):
        inputs["ensembles"] = ensemble_paths(name)
        if (ROOT / STEP_ERROR_PUBLISHED).exists():  # committed: its numerical errors
            inputs["dt_check"] = ROOT / STEP_ERROR_PUBLISHED
        if refined := tol_check_shards(name):  # the corrected variant's numerical errors
            inputs["refined"] = refined
            inputs["tolerance_code"] = source_files("fibrepro.numerics.tol_check")
    return inputs


for _name in FIGURES:
    rule:
        name: f"{_name}_artifact"
        input:
            **figure_inputs(_name),
        output:
            f"{RESULTS}/{_name}/{_name}.nc",
        params:
            figure=_name,
            sections=lambda w, name=_name: dict(REGISTRY.declared_sections(name, config)),
        script:
            "../scripts/compute_figure.py"

    rule:
        name: _name
        input:
            figure_files(_name),
