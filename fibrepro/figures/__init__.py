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
``findings(ds) -> list[Finding]``
    the thesis's claims about the figure, measured on the artifact.
"""

from __future__ import annotations

from types import ModuleType

from fibrepro.figures import fig_4_7, fig_4_8

FIGURES: dict[str, ModuleType] = {m.NAME: m for m in (fig_4_7, fig_4_8)}


def figure_module(name: str) -> ModuleType:
    """The module of figure ``name``; a clear error for an unknown one."""
    try:
        return FIGURES[name]
    except KeyError:
        raise ValueError(f"unknown figure {name!r}; known: {', '.join(FIGURES)}") from None
