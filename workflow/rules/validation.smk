# Validation against the linearised elastica (book chapter "Validation against elastica
# theory"): the continuum's rates and thresholds, and the rod chain's bending growth rate.
# Their rule pairs come from the registry (figures.smk); this target builds both.

VALIDATION_FIGURES = [name for name in FIGURES if name.startswith("fig_validation_")]


rule validation:
    input:
        [figure_files(name) for name in VALIDATION_FIGURES],
