"""One module per thesis figure.

Each module exposes the same small contract:

``NAME``
    the Snakemake target and file stem, e.g. ``"fig_4_7"``;
``SECTIONS``
    the configuration sections the figure reads (recorded in the artifact);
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
(:mod:`fibrepro.figures.ensemble_common`): ``ensembles_needed(config)`` lists them and
``compute(config, ensembles)`` takes them.
"""

from __future__ import annotations

from types import ModuleType

from fibrepro.figures import (
    fig_3_1,
    fig_3_2,
    fig_3_3,
    fig_3_4,
    fig_3_5,
    fig_3_6,
    fig_4_3,
    fig_4_4,
    fig_4_5,
    fig_4_7,
    fig_4_8,
    fig_4_10,
    fig_4_11,
    fig_4_12,
    fig_period_vs_stiffness,
)

#: every figure, in the thesis's order
FIGURES: dict[str, ModuleType] = {m.NAME: m for m in (
    fig_3_1, fig_3_2, fig_3_3, fig_3_4, fig_3_5, fig_3_6, fig_4_3, fig_4_4, fig_4_5, fig_4_7,
    fig_4_8, fig_4_10, fig_4_11, fig_4_12, fig_period_vs_stiffness)}


def figure_module(name: str) -> ModuleType:
    """The module of figure ``name``; a clear error for an unknown one."""
    try:
        return FIGURES[name]
    except KeyError:
        raise ValueError(f"unknown figure {name!r}; known: {', '.join(FIGURES)}") from None
