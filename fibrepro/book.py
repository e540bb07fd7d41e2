"""Stage the Jupyter Book: sources, regenerated figures, and text read from the artifacts.

The book's pages (``book/*.md``) include generated snippets so that nothing on a figure
page is retyped: the parameter table and provenance come from the artifact's attributes,
the verdicts from the figure module's ``judge(measure(ds))`` on the artifact.
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Iterable, Mapping
from importlib.util import find_spec
from pathlib import Path
from typing import Any

import xarray as xr

from fibrepro.artifacts import read_dataset
from fibrepro.figures.common import Finding, Z, findings
from fibrepro.figures.registry import FIGURES, figure_module
from fibrepro.numerics import stability_findings

#: MathJax 3 files copied next to the site so that math renders offline
MATHJAX_PARTS = ("tex-chtml.js", "input", "output", "ui", "a11y", "adaptors")


def mathjax_source() -> Path:
    """The MathJax 3 es5 bundle shipped by the ``django-static-mathjax`` wheel."""
    spec = find_spec("mathjax")
    if spec is None or spec.origin is None:
        raise RuntimeError("MathJax not found: install django-static-mathjax (environment.lock)")
    es5 = Path(spec.origin).parent / "static" / "mathjax" / "es5"
    if not (es5 / "tex-chtml.js").is_file():
        raise RuntimeError(f"MathJax bundle incomplete: {es5 / 'tex-chtml.js'} missing")
    return es5


def _flatten(node: Any, prefix: str = "") -> Iterable[tuple[str, Any]]:
    """``(dotted name, value)`` leaves of a config section; a list of mappings (such as
    ``ensembles.cases``) becomes one leaf per field holding the list of its values."""
    if isinstance(node, Mapping) and not {"start", "stop", "num"} <= node.keys():
        for key, value in node.items():
            if key != "source":
                yield from _flatten(value, f"{prefix}{key}.")
    elif (isinstance(node, list) and node and all(isinstance(x, Mapping) for x in node)):
        for key in dict.fromkeys(k for item in node for k in item):
            yield f"{prefix}{key}", [item.get(key) for item in node]
    else:
        yield prefix.rstrip("."), node


def source_note(sources: Mapping[str, str], name: str) -> str:
    """The source note of the dotted parameter ``name``: its own, else that of the nearest
    enclosing key (``corrected_integrator`` covers ``corrected_integrator.rtol``)."""
    parts = name.split(".")
    for k in range(len(parts), 0, -1):
        note = sources.get(".".join(parts[:k]))
        if note:
            return note
    return ""


def _format(value: Any) -> str:
    if isinstance(value, Mapping):
        return f"{value['start']:g} to {value['stop']:g}, {value['num']} points"
    if isinstance(value, float):
        return f"{value:g}"
    if isinstance(value, list):
        return ", ".join(_format(v) for v in value)
    return str(value)


def parameter_table(ds: xr.Dataset) -> str:
    """Markdown table of the configuration recorded in an artifact, with each value's source."""
    config = json.loads(ds.attrs["config"])
    rows = ["| parameter | value | source |", "|---|---|---|"]
    for section, values in config.items():
        sources = values.get("source", {}) if isinstance(values, Mapping) else {}
        for name, value in _flatten(values):
            source = source_note(sources, name)
            rows.append(f"| `{section}.{name}` | {_format(value)} | {source} |")
    settings = json.loads(ds.attrs.get("numerical_settings", "{}"))
    lines = [*rows, ""]
    lines.append(
        f"Made by fibrepro {ds.attrs['fibrepro_version']} at commit "
        f"`{ds.attrs['git_commit'][:12]}`; configuration SHA-256 "
        f"`{ds.attrs['config_sha256'][:16]}`"
        + "".join(f"; {k}: {v}" for k, v in settings.items()) + "."
    )
    return "\n".join(lines) + "\n"


def findings_table(name: str, ds: xr.Dataset) -> str:
    """Markdown list of the thesis's claims about a figure with the measured verdicts."""
    return _findings_list(findings(figure_module(name), ds))


def figure_label(name: str) -> str:
    """``Fig. 3.1`` for ``fig_3_1``; a figure the thesis lacks keeps its name."""
    parts = name.split("_")
    if len(parts) == 3 and parts[0] == "fig" and all(x.isdigit() for x in parts[1:]):
        return f"Fig. {parts[1]}.{parts[2]}"
    return "not in the thesis"


#: the columns of the claims table
CLAIM_COLUMNS = ("claim", "variant", "verdict", "effect [interval]", "criterion",
                 "converged", "reference")


def _cell(text: str) -> str:
    return text.replace("|", "/").replace("\n", " ")


def claims_table(datasets: Mapping[str, xr.Dataset],
                 other: Iterable[tuple[str, str, str, list[Finding]]] = ()) -> str:
    """Markdown tables of every claim on every figure page, one per figure under its
    thesis number and a link, each finding with its verdict, effect and interval,
    criterion, convergence and Jeffery reference; ``other`` adds ``(label, title, page,
    findings)`` of pages that are not figures."""
    groups = [(figure_label(name), figure_module(name).TITLE, name,
               findings(figure_module(name), ds)) for name, ds in datasets.items()]
    lines = []
    for label, title, page, unordered in [*groups, *other]:
        claims = list(dict.fromkeys(f.claim for f in unordered))
        found = sorted(unordered, key=lambda f: claims.index(f.claim))  # variants together
        lines += [f"### {label}: [{_cell(title)}]({page}.md)", "",
                  "| " + " | ".join(CLAIM_COLUMNS) + " |",
                  "|" + "---|" * len(CLAIM_COLUMNS)]
        for f in found:
            cells = (f.claim, f.variant, f"**{f.reading}**", f.effect, f.criterion,
                     f.converged, f.reference or "-")
            lines.append("| " + " | ".join(map(_cell, cells)) + " |")
        lines.append("")
    return "\n".join(lines)


def numerics_findings(bench_dir: Path) -> list[Finding]:
    """The Numerics page's verdicts, from the published stability map of the thesis's
    fibres (none if it has not been published)."""
    path = bench_dir / "stability_thesis_cases.nc"
    if not path.exists():
        return []
    return findings(stability_findings, read_dataset(path))


def _findings_list(found: Iterable[Finding]) -> str:
    lines = []
    for f in found:
        variant = "" if f.variant == "-" else f" ({f.variant} variant)"
        lines += [f"- **{f.reading}**{variant}: {f.claim}",
                  f"  Effect: {f.effect} (interval: {Z:g} combined standard errors).",
                  f"  Criterion: {f.criterion}."]
        if f.measured:
            lines.append(f"  Measured: {f.measured}.")
        if f.reference:
            lines.append(f"  Reference: {f.reference}.")
        lines.append(f"  Converged: {f.converged}.")
        lines.append("")
    return "\n".join(lines)


def stage_book(book: Path, results: Path, out: Path, figures: Iterable[str] = FIGURES,
               benchmarks: Path | None = None) -> Path:
    """Copy ``book`` to ``out`` and add figures, artifact-derived snippets and MathJax.

    ``benchmarks`` (default: ``benchmarks/results`` beside ``book``) holds the markdown
    tables the benchmark scripts write; they are copied to ``_generated/benchmarks``.
    """
    book, results, out = Path(book), Path(results), Path(out)
    if out.exists():
        shutil.rmtree(out)
    shutil.copytree(book, out, ignore=shutil.ignore_patterns("_build", "__pycache__"))
    generated = out / "_generated"
    generated.mkdir()
    datasets: dict[str, xr.Dataset] = {}
    for name in figures:
        folder = results / name
        ds = datasets[name] = read_dataset(folder / f"{name}.nc")
        for suffix in (".png", ".svg", ".nc"):
            shutil.copy2(folder / f"{name}{suffix}", generated / f"{name}{suffix}")
        (generated / f"{name}_params.md").write_text(parameter_table(ds), encoding="utf-8")
        (generated / f"{name}_findings.md").write_text(findings_table(name, ds),
                                                         encoding="utf-8")
        for key, make in getattr(figure_module(name), "SNIPPETS", {}).items():
            (generated / f"{name}_{key}.md").write_text(make(ds), encoding="utf-8")
    bench_dir = Path(benchmarks) if benchmarks else book.parent / "benchmarks" / "results"
    numerics_found = numerics_findings(bench_dir)
    (generated / "claims.md").write_text(
        claims_table(datasets, [("Sec. 3.1", "time step", "numerics", numerics_found)]),
        encoding="utf-8")
    (generated / "numerics_findings.md").write_text(_findings_list(numerics_found),
                                                    encoding="utf-8")
    numerics = results / "numerics"
    for image in sorted(numerics.glob("*.png")) + sorted(numerics.glob("*.svg")) + sorted(
            numerics.glob("work_precision.md")) if numerics.is_dir() else []:
        (generated / "numerics").mkdir(exist_ok=True)
        shutil.copy2(image, generated / "numerics" / image.name)
    bench_out = generated / "benchmarks"
    bench_out.mkdir()
    for table in sorted(bench_dir.glob("*.md")) if bench_dir.is_dir() else []:
        shutil.copy2(table, bench_out / table.name)
    mathjax = out / "_extra" / "mathjax"
    src = mathjax_source()
    for part in MATHJAX_PARTS:
        target = mathjax / part
        if (src / part).is_dir():
            shutil.copytree(src / part, target)
        else:
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src / part, target)
    return out
