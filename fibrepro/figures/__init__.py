"""One module per figure: every ``fig_*.py`` here is one (:mod:`fibrepro.figures.registry`).

Each module exposes the same small contract:

``NAME``
    the Snakemake target and file stem, e.g. ``"fig_4_7"``;
``SECTIONS``
    the configuration sections the figure reads (recorded in the artifact); ``compute``
    gets only these, any other read fails (:class:`~fibrepro.figures.registry.DeclaredSections`);
``TITLE``
    what the figure shows, in a line;
``compute(config) -> xarray.Dataset``
    the data behind the figure, with units, long names and provenance;
``render(ds, paths)``
    draws the figure from the artifact alone, into each of ``paths`` (PNG, SVG);
``measure(ds) -> Measured``
    the numbers the thesis's claims about the figure rest on, read from the artifact,
    each a :class:`~fibrepro.figures.common.Quantity` with its errors;
``judge(measured) -> list[Finding]``
    the claims decided from those numbers alone, one finding per claim and variant
    (:func:`fibrepro.figures.common.findings` applies both).
``SNIPPETS`` (optional)
    ``{key: make(ds) -> str}``: markdown the book includes as
    ``_generated/<NAME>_<key>.md``, so that numbers in prose come from the artifact.

A figure whose data are another figure's runs (Fig. 4.4 uses Fig. 4.3's) also has
``derive(ds) -> xarray.Dataset``, which makes its artifact from the other artifact, and
``DERIVED_FROM``, the other figure's name; the workflow then simulates only once.

An ensemble figure (3.5, 4.5, 4.10-4.12) reads merged ensembles instead
(:mod:`fibrepro.figures.ensemble_common`): ``ensembles_needed(config)`` lists them as
``(variant, case)`` pairs and ``compute(config, ensembles)`` takes them.

The workflow makes each figure's rule from these declarations alone
(``workflow/rules/figures.smk``).
"""
