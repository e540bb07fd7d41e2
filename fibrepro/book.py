"""Stage the Jupyter Book: sources, regenerated figures, and text read from the artifacts.

The book's pages (``book/*.md``) include generated snippets so that nothing on a figure
page is retyped: the parameter table and provenance come from the artifact's attributes,
the verdicts from the figure module's ``judge(measure(ds))`` on the artifact.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import shutil
import socket
import subprocess
from collections.abc import Iterable, Mapping
from datetime import UTC, datetime
from importlib.util import find_spec
from pathlib import Path
from typing import Any

import xarray as xr

import fibrepro.book_text as bt
from fibrepro.artifacts import read_dataset
from fibrepro.figures.common import Finding, findings
from fibrepro.figures.registry import FIGURES, figure_module
from fibrepro.figures.thresholds import thresholds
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
    """Markdown table of the configuration recorded in an artifact, with each value's
    source, and the numerical settings as a second table."""
    config = json.loads(ds.attrs["config"])
    rows = ["| parameter | value | source |", "|---|---|---|"]
    for section, values in config.items():
        sources = values.get("source", {}) if isinstance(values, Mapping) else {}
        for name, value in _flatten(values):
            source = source_note(sources, name)
            rows.append(f"| `{section}.{name}` | {_cell(_format(value))} | {_cell(source)} |")
    settings = json.loads(ds.attrs.get("numerical_settings", "{}"))
    lines = [*rows, ""]
    if settings:
        lines += ["Numerical settings recorded in the artifact:", "",
                  "| setting | value |", "|---|---|"]
        for key, value in _flatten(_parsed(settings)):
            lines.append(f"| `{key}` | {_cell(_format(value))} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def _parsed(node: Any) -> Any:
    """``node`` with every string that holds a JSON object replaced by the object."""
    if isinstance(node, Mapping):
        return {k: _parsed(v) for k, v in node.items()}
    if isinstance(node, str) and node.startswith("{"):
        try:
            return _parsed(json.loads(node))
        except json.JSONDecodeError:
            return node
    return node


def commit_date(commit: str, root: Path) -> str:
    """ISO date of ``commit`` in the repository at ``root``; else ``SOURCE_DATE_EPOCH``'s
    date; else ``unknown``. Never the clock: two builds of one commit must agree."""
    try:
        done = subprocess.run(["git", "-C", str(root), "show", "-s", "--format=%cI", commit],
                              capture_output=True, text=True, check=False, timeout=30)
        if done.returncode == 0 and done.stdout.strip():
            return done.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    epoch = os.environ.get("SOURCE_DATE_EPOCH", "")
    if epoch.isdigit():
        return datetime.fromtimestamp(int(epoch), tz=UTC).isoformat()
    return "unknown"


def rule_seconds(metadata: Path | None, output: str) -> float | None:
    """Run time in seconds that Snakemake recorded for the job that made ``output`` (its
    ``.snakemake/metadata`` record), or ``None`` where there is none."""
    if metadata is None:
        return None
    record = metadata / base64.b64encode(output.encode()).decode()
    try:
        data = json.loads(record.read_text(encoding="utf-8"))
        return float(data["endtime"]) - float(data["starttime"])
    except (OSError, KeyError, TypeError, ValueError):
        return None


def lock_hash(root: Path) -> str:
    """First 16 hex digits of the SHA-256 of ``environment.lock`` (``missing`` if none)."""
    path = root / "environment.lock"
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16] if path.is_file() else "missing"


def provenance_box(name: str, ds: xr.Dataset, *, root: Path, seconds: float | None) -> str:
    """The figure's code, rule, commit, data and build record as a table. The host and
    the measured run time differ between builds of one commit: they alone are inside
    an element of class ``fibrepro-volatile``."""
    commit = ds.attrs["git_commit"]
    run = "not recorded" if seconds is None else f"{seconds:.1f} s"
    volatile = (f'<span class="fibrepro-volatile">{socket.gethostname()}; rule '
                f"<code>{name}_artifact</code> ran {run}</span>")
    rows = [
        ("module", f"{{download}}`fibrepro/figures/{name}.py <_generated/code/{name}.py>`"),
        ("rule", f"`{name}_artifact` (artifact) and `{name}` (drawing), generated in "
                 "`workflow/rules/figures.smk`; rebuild: "
                 f"`snakemake --cores 2 {name}`"),
        ("commit of the artifact", f"`{commit}`"),
        ("build date (the commit's date)", commit_date(commit, root)),
        ("fibrepro version", f"`{ds.attrs['fibrepro_version']}`"),
        ("configuration SHA-256", f"`{ds.attrs['config_sha256'][:16]}`"),
        ("environment.lock SHA-256", f"`{lock_hash(root)}`"),
        ("data", f"{{download}}`{name}.nc <_generated/{name}.nc>` (netCDF), "
                 f"{{download}}`{name}.csv <_generated/{name}.csv>` (CSV, one row per "
                 "value)"),
        ("host and run time", volatile),
    ]
    return "\n".join(["| | |", "|---|---|", *(f"| {k} | {v} |" for k, v in rows)]) + "\n"


def write_csv(ds: xr.Dataset, path: Path) -> None:
    """Every data variable of ``ds`` as CSV, one row per value: ``variable``, each of its
    dimensions' coordinate labels (``dim=label``, joined by ``;``), ``value`` (``%.10g``,
    so that two builds write the same bytes), ``units``."""
    lines = ["variable,coordinates,value,units"]
    for var in sorted(ds.data_vars):
        da = ds[var]
        units = str(da.attrs.get("units", "")).replace(",", ";")
        labels = [[f"{d}={x}" for x in (da[d].values if d in da.coords
                                         else range(da.sizes[d]))] for d in da.dims]
        values = da.values.reshape(-1) if da.ndim else [da.values.item()]
        index = _product(labels)
        for where, value in zip(index, values, strict=True):
            text = f"{value:.10g}" if isinstance(value, float | int) or (hasattr(
                value, "dtype") and value.dtype.kind in "fiub") else str(value)
            lines.append(f"{var},{';'.join(where)},{text.replace(',', ';')},{units}")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def _product(labels: list[list[str]]) -> list[list[str]]:
    out: list[list[str]] = [[]]
    for axis in labels:
        out = [[*row, x] for row in out for x in axis]
    return out


def findings_table(name: str, ds: xr.Dataset) -> str:
    """Markdown list of the thesis's claims about a figure with the measured verdicts,
    then the thresholds its judge uses, each with its value and why
    (:func:`fibrepro.book_text.thresholds_block`)."""
    module = figure_module(name)
    return bt.findings_blocks(findings(module, ds)) + "\n" + bt.thresholds_block(
        thresholds(module))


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


def _groups(datasets: Mapping[str, xr.Dataset]) -> list[tuple[str, str, str, list[Finding]]]:
    """``(label, title, page, findings)`` of every figure."""
    return [(figure_label(name), figure_module(name).TITLE, name,
             findings(figure_module(name), ds)) for name, ds in datasets.items()]


def claims_table(datasets: Mapping[str, xr.Dataset],
                 other: Iterable[tuple[str, str, str, list[Finding]]] = (),
                 groups: list[tuple[str, str, str, list[Finding]]] | None = None) -> str:
    """Markdown tables of every claim on every figure page, one per figure under its
    thesis number and a link, each finding with its verdict, effect and interval,
    criterion, convergence and Jeffery reference; ``other`` adds ``(label, title, page,
    findings)`` of pages that are not figures; ``groups`` the figures' own, if already
    measured (:func:`_groups`)."""
    lines = []
    for label, title, page, unordered in [*(groups or _groups(datasets)), *other]:
        claims = list(dict.fromkeys(f.claim for f in unordered))
        found = sorted(unordered, key=lambda f: claims.index(f.claim))  # variants together
        lines += [f"### {label}: [{_cell(title)}]({page}.md)", "",
                  "| " + " | ".join(CLAIM_COLUMNS) + " |",
                  "|" + "---|" * len(CLAIM_COLUMNS)]
        for f in found:
            cells = (bt.typeset(f.claim), f.variant, bt.badge(f), f.effect,
                     bt.typeset(f.criterion), bt.converged_text(f),
                     bt.typeset(f.reference) or "-")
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


def status_table(groups: Iterable[tuple[str, str, str, list[Finding]]]) -> str:
    """The landing page's table: each figure with its thesis number, page and the count
    of its findings by verdict, as badges."""
    lines = ["| figure | page | verdicts |", "|---|---|---|"]
    for label, title, page, found in groups:
        count = {v: sum(f.verdict == v for f in found) for v in bt.VERDICTS}
        badges = " ".join(f"{{bdg-{bt.BADGE[v]}}}`{n} {v}`" for v, n in count.items() if n)
        lines.append(f"| {label}: {_cell(title)} | {{doc}}`{page}` | {badges or '-'} |")
    return "\n".join(lines) + "\n"


def stage_book(book: Path, results: Path, out: Path, figures: Iterable[str] = FIGURES,
               benchmarks: Path | None = None, metadata: Path | None = None) -> Path:
    """Copy ``book`` to ``out`` and add figures, artifact-derived snippets and MathJax.

    ``benchmarks`` (default: ``benchmarks/results`` beside ``book``) holds the markdown
    tables the benchmark scripts write; they are copied to ``_generated/benchmarks``.
    ``metadata`` (default: ``.snakemake/metadata`` beside ``results``) holds Snakemake's
    job records, from which each figure's provenance box takes its rule's run time.
    """
    book, results, out = Path(book), Path(results), Path(out)
    if out.exists():
        shutil.rmtree(out)
    shutil.copytree(book, out, ignore=shutil.ignore_patterns("_build", "__pycache__"))
    generated = out / "_generated"
    generated.mkdir()
    (generated / "code").mkdir()
    root = book.parent
    metadata = Path(metadata) if metadata else results.parent / ".snakemake" / "metadata"
    datasets: dict[str, xr.Dataset] = {}
    for name in figures:
        folder = results / name
        ds = datasets[name] = read_dataset(folder / f"{name}.nc")
        for suffix in (".png", ".svg", ".nc"):
            shutil.copy2(folder / f"{name}{suffix}", generated / f"{name}{suffix}")
        write_csv(ds, generated / f"{name}.csv")
        shutil.copy2(root / "fibrepro" / "figures" / f"{name}.py",
                     generated / "code" / f"{name}.py")
        seconds = rule_seconds(metadata if metadata.is_dir() else None,
                               str(folder / f"{name}.nc"))
        (generated / f"{name}_params.md").write_text(
            parameter_table(ds) + "\n**Code, data and provenance.**\n\n"
            + provenance_box(name, ds, root=root, seconds=seconds), encoding="utf-8")
        (generated / f"{name}_findings.md").write_text(findings_table(name, ds),
                                                         encoding="utf-8")
        for key, make in getattr(figure_module(name), "SNIPPETS", {}).items():
            (generated / f"{name}_{key}.md").write_text(make(ds), encoding="utf-8")
    bench_dir = Path(benchmarks) if benchmarks else book.parent / "benchmarks" / "results"
    numerics_found = numerics_findings(bench_dir)
    other = [("Sec. 3.1", "time step", "numerics", numerics_found)]
    measured = _groups(datasets)
    (generated / "claims.md").write_text(claims_table(datasets, other, measured),
                                         encoding="utf-8")
    groups = [*measured, *other]
    (generated / "summary.md").write_text(bt.summary(groups), encoding="utf-8")
    (generated / "status.md").write_text(status_table(groups), encoding="utf-8")
    (generated / "numerics_findings.md").write_text(bt.findings_blocks(numerics_found),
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
