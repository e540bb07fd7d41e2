"""The one list of figures: every ``fig_*`` module of :mod:`fibrepro.figures`, checked.

A module named ``fig_*.py`` in this package is a figure; nothing else registers it. The
Snakefile, the rule files, the book, the dt check and the tests read :data:`FIGURES`.
What a figure's rule needs comes from the module's own declarations (see the package
docstring): ``SECTIONS``, and either ``DERIVED_FROM`` or ``ensembles_needed``.
:func:`artifact` computes a figure's artifact from only its declared sections
(:class:`DeclaredSections`), so a read of any other section fails.
"""

from __future__ import annotations

import importlib
import pkgutil
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from types import ModuleType
from typing import Any

import xarray as xr

PACKAGE = "fibrepro.figures"
#: what every figure module defines
REQUIRED = ("NAME", "SECTIONS", "TITLE", "compute", "render", "measure", "judge")
_THESIS_NUMBER = re.compile(r"fig_(\d+)_(\d+)")


class UndeclaredSectionError(LookupError):
    """A figure read a configuration section its ``SECTIONS`` does not name."""


class DeclaredSections(Mapping[str, Any]):
    """The sections ``declared`` of ``config``; reading any other one raises
    :class:`UndeclaredSectionError` naming the figure, the section and what it declared
    (not a KeyError, so that ``get`` or ``in`` cannot hide it)."""

    def __init__(self, config: Mapping[str, Any], declared: tuple[str, ...], figure: str):
        missing = [s for s in declared if s not in config]
        if missing:
            raise ValueError(f"figure {figure}: the configuration has no section(s) "
                             f"{', '.join(missing)} (declared in its SECTIONS)")
        self._sections = {s: config[s] for s in declared}
        self._figure = figure

    def __getitem__(self, section: str) -> Any:
        try:
            return self._sections[section]
        except KeyError:
            raise UndeclaredSectionError(
                f"figure {self._figure} read configuration section {section!r}, which its "
                f"SECTIONS {tuple(self._sections)} do not declare: add it there") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._sections)

    def __len__(self) -> int:
        return len(self._sections)


def _order(name: str) -> tuple[int, int, int, str]:
    """Thesis figures by chapter and number first, then the others by name."""
    m = _THESIS_NUMBER.fullmatch(name)
    return (0, int(m[1]), int(m[2]), "") if m else (1, 0, 0, name)


def _check(module: ModuleType, stem: str, names: set[str]) -> ModuleType:
    """``module`` if it keeps the figure contract, else ValueError saying what is wrong."""
    problems = [f"lacks {a}" for a in REQUIRED if not hasattr(module, a)]
    if getattr(module, "NAME", stem) != stem:
        problems.append(f"NAME is {module.NAME!r}, not its file name {stem!r}")
    sections = getattr(module, "SECTIONS", ())
    if not (isinstance(sections, tuple) and sections and all(isinstance(s, str) for s in sections)):
        problems.append("SECTIONS must be a non-empty tuple of configuration section names")
    source = getattr(module, "DERIVED_FROM", None)
    if source is not None and (source not in names or not hasattr(module, "derive")):
        problems.append(f"DERIVED_FROM {source!r} needs a figure of that name and derive(ds)")
    if source is not None and hasattr(module, "ensembles_needed"):
        problems.append("declares both DERIVED_FROM and ensembles_needed")
    if problems:
        raise ValueError(f"figure module {module.__name__}: {'; '.join(problems)}")
    return module


def _discover() -> dict[str, ModuleType]:
    package = importlib.import_module(PACKAGE)
    stems = sorted((m.name for m in pkgutil.iter_modules(package.__path__)
                    if m.name.startswith("fig_")), key=_order)
    modules = {s: importlib.import_module(f"{PACKAGE}.{s}") for s in stems}
    return {s: _check(m, s, set(stems)) for s, m in modules.items()}


#: every figure, thesis figures in the thesis's order, then the others by name
FIGURES: dict[str, ModuleType] = _discover()


def figure_module(name: str) -> ModuleType:
    """The module of figure ``name``; a clear error for an unknown one."""
    try:
        return FIGURES[name]
    except KeyError:
        raise ValueError(f"unknown figure {name!r}; known: {', '.join(FIGURES)}") from None


def derived_from(name: str) -> str | None:
    """The figure whose artifact ``name``'s is made from, or None."""
    return getattr(figure_module(name), "DERIVED_FROM", None)


def reads_ensembles(name: str) -> bool:
    """Whether figure ``name`` is computed from merged ensembles."""
    return hasattr(figure_module(name), "ensembles_needed")


def ensemble_figures() -> list[str]:
    """The figures computed from merged ensembles, in registry order."""
    return [name for name in FIGURES if reads_ensembles(name)]


def declared_sections(name: str, config: Mapping[str, Any]) -> DeclaredSections:
    """Figure ``name``'s declared sections of ``config``, guarded (:class:`DeclaredSections`)."""
    return DeclaredSections(config, figure_module(name).SECTIONS, name)


def ensembles_needed(name: str, config: Mapping[str, Any]) -> list[tuple[str, str]]:
    """``(variant, case)`` of the merged ensembles figure ``name`` reads (none for others)."""
    if not reads_ensembles(name):
        return []
    return list(figure_module(name).ensembles_needed(declared_sections(name, config)))


def ensemble_key(path: str | Path) -> tuple[str, str]:
    """``(variant, case)`` of a merged ensemble stored at ``.../<variant>/<case>.nc``."""
    path = Path(path)
    return path.parent.name, path.stem


def artifact(name: str, config: Mapping[str, Any], *,
             ensembles: Mapping[tuple[str, str], xr.Dataset] | None = None,
             runs: xr.Dataset | None = None,
             dt_check: xr.Dataset | None = None,
             refined: Mapping[str, xr.Dataset] | None = None) -> xr.Dataset:
    """Figure ``name``'s artifact from its declared sections of ``config`` and its inputs.

    ``runs``: the artifact of ``DERIVED_FROM`` (then ``derive(runs)``; computed from
    ``config`` when not given); ``ensembles``: the merged ensembles
    ``{(variant, case): Dataset}`` an ensemble figure reads; neither for a figure that
    computes from the configuration alone. An ensemble figure's artifact also carries
    its rows of ``dt_check`` (the published dt check, or None:
    :func:`fibrepro.figures.step_error.attach`) and, where ``refined`` gives the
    corrected variant's refined subsample shards ``{case: Dataset}``, the tolerance
    check's rows (:mod:`fibrepro.numerics.tol_check`).
    """
    module = figure_module(name)
    if (source := derived_from(name)) is not None:
        return module.derive(artifact(source, config) if runs is None else runs)
    sections = declared_sections(name, config)
    if reads_ensembles(name):
        if ensembles is None:
            raise ValueError(f"figure {name} reads merged ensembles: give ensembles")
        from fibrepro.figures import step_error

        cases = sorted({c for v, c in ensembles_needed(name, config) if v == "thesis"})
        out = step_error.attach(module.compute(sections, ensembles), dt_check, sections,
                                name, cases)
        return step_error.attach_tolerance(out, module, sections, ensembles, refined)
    return module.compute(sections)
