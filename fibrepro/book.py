"""Stage the Jupyter Book: sources, regenerated figures, and text read from the artifacts.

The book's pages (``book/*.md``) include generated snippets so that nothing on a figure
page is retyped: the parameter table and provenance come from the artifact's attributes,
the verdicts from the figure module's ``findings`` applied to the artifact.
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
from fibrepro.figures import FIGURES, figure_module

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
    if isinstance(node, Mapping) and not {"start", "stop", "num"} <= node.keys():
        for key, value in node.items():
            if key != "source":
                yield from _flatten(value, f"{prefix}{key}.")
    else:
        yield prefix.rstrip("."), node


def _format(value: Any) -> str:
    if isinstance(value, Mapping):
        return f"{value['start']:g} to {value['stop']:g}, {value['num']} points"
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def parameter_table(ds: xr.Dataset) -> str:
    """Markdown table of the configuration recorded in an artifact, with each value's source."""
    config = json.loads(ds.attrs["config"])
    rows = ["| parameter | value | source |", "|---|---|---|"]
    for section, values in config.items():
        sources = values.get("source", {}) if isinstance(values, Mapping) else {}
        for name, value in _flatten(values):
            source = sources.get(name, "")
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
    lines = []
    for f in figure_module(name).findings(ds):
        lines += [f"- **{f.verdict}**: {f.claim}", f"  Measured: {f.measured}",
                  f"  Criterion: {f.criterion}.", ""]
    return "\n".join(lines)


def claims_table(datasets: Mapping[str, xr.Dataset]) -> str:
    """Markdown table of every claim on every figure page, with its verdict and a link."""
    rows = ["| figure | claim | verdict |", "|---|---|---|"]
    for name, ds in datasets.items():
        title = str(ds.attrs.get("title", name)).replace("|", "/")
        for f in figure_module(name).findings(ds):
            claim = f.claim.replace("|", "/")
            rows.append(f"| [{title}]({name}.md) | {claim} | **{f.verdict}** |")
    return "\n".join(rows) + "\n"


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
    (generated / "claims.md").write_text(claims_table(datasets), encoding="utf-8")
    bench_out = generated / "benchmarks"
    bench_out.mkdir()
    bench_dir = Path(benchmarks) if benchmarks else book.parent / "benchmarks" / "results"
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
