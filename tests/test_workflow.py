"""End to end: Snakemake on the CI profile builds artifacts, figures and the book.

One Snakemake run (session fixture) in a temporary working directory serves every test
here; each test then inspects what a user would look at.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import pytest

from fibrepro.artifacts import read_dataset
from fibrepro.book_text import BADGE, VERDICTS
from fibrepro.figures.registry import figure_module
from tests.conftest import FIGURES, ROOT, snakemake

pytestmark = pytest.mark.workflow


def test_every_figure_has_artifact_and_images(build):
    for name in FIGURES:
        folder = build / "results" / name
        for suffix in (".nc", ".png", ".svg"):
            path = folder / f"{name}{suffix}"
            assert path.is_file() and path.stat().st_size > 1000, path


def test_artifacts_carry_provenance_and_units(build, ci_config):
    for name in FIGURES:
        ds = read_dataset(build / "results" / name / f"{name}.nc")
        assert ds.attrs["fibrepro_version"]
        assert re.fullmatch(r"[0-9a-f]{40}(-dirty)?|unknown", ds.attrs["git_commit"])
        recorded = json.loads(ds.attrs["config"])
        assert set(recorded) == set(figure_module(name).SECTIONS)
        for section, values in recorded.items():
            assert values == ci_config[section], (name, section)
        for var in ds.variables.values():
            assert var.attrs["units"] and var.attrs["long_name"]


def test_rerun_has_nothing_to_do(build):
    run = snakemake(build, "--dry-run")
    assert run.returncode == 0, run.stderr[-2000:]
    assert "Nothing to be done" in run.stdout + run.stderr


def test_book_pages_show_their_figures(build):
    html = build / "results" / "book" / "_build" / "html"
    for name in FIGURES:
        page = (html / f"{name}.html").read_text(encoding="utf-8")
        images = re.findall(r'<img[^>]+src="([^"]+)"', page)
        assert any(name in src and src.endswith(".png") for src in images), images
        for src in images:
            assert (html / src).is_file() and (html / src).stat().st_size > 1000, src
        # parameters come from the artifact, verdicts from the findings
        for section in figure_module(name).SECTIONS:
            assert f"{section}." in page, (name, section)
        assert "chosen" in page
        assert re.search(r'sd-badge[^"]*">(holds|does not hold|undecided|reference-dependent)',
                         page)
    assert (html / "errata.html").is_file()
    assert "Eshelby" in (html / "errata.html").read_text(encoding="utf-8")


def test_book_needs_no_network(build):
    html = build / "results" / "book" / "_build" / "html"
    assert (html / "mathjax" / "tex-chtml.js").is_file()
    remote = re.compile(r'<(?:script|link|img)[^>]+(?:src|href)="(?:https?:)?//', re.I)
    for page in html.glob("*.html"):
        text = page.read_text(encoding="utf-8")
        assert not remote.search(text), (page.name, remote.search(text).group(0))
        if 'class="math' in text:  # every page with math loads the local MathJax
            assert 'src="_static/../mathjax/tex-chtml.js' in text, page.name
    for name in FIGURES:
        assert 'class="math' in (html / f"{name}.html").read_text(encoding="utf-8")


@pytest.mark.parametrize("override, named", [
    ("materials:\n  Vf: 1.5\n", ["materials.Vf", "< 1"]),
    # a misspelt figure in the skip list would silently keep that figure's check
    ("numerics:\n  tolerance_check:\n    skip: [fig_tensor_model]\n",
     ["numerics.tolerance_check.skip: 'fig_tensor_model' is invalid", "fig_tensor_models"]),
], ids=["schema", "tolerance-check-skip"])
def test_bad_config_stops_before_any_work(tmp_path, override, named):
    bad = tmp_path / "bad.yaml"
    bad.write_text(override)
    run = snakemake(tmp_path, extra_config=bad)
    assert run.returncode != 0
    assert all(text in run.stderr for text in named), run.stderr[-2000:]
    assert "Traceback" not in run.stderr
    assert not (tmp_path / "results").exists()


def test_changing_a_parameter_reruns_only_what_depends_on_it(build, tmp_path):
    work = tmp_path / "w"
    shutil.copytree(build, work, symlinks=True)
    override = tmp_path / "override.yaml"
    override.write_text("fig_4_8:\n  aspect_ratio: 50.0\n")
    run = snakemake(work, "--dry-run", extra_config=override)
    assert run.returncode == 0, run.stderr[-2000:]
    out = run.stdout
    assert "fig_4_8_artifact" in out and "fig_4_7_artifact" not in out, out


def test_editing_a_figure_module_reruns_that_figure_only(tmp_path):
    """Figure code lives in the package; the rules list it as input (fibrepro.sources).

    A copy of the tracked tree is built, one figure module of the copy is edited, and a
    dry run must schedule that figure (and the book) but not the other figure.
    """
    tree = tmp_path / "tree"
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files"], capture_output=True,
                           text=True, check=True).stdout.split()
    for name in files:
        (tree / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, tree / name)
    env = {"PYTHONPATH": str(tree)}  # the copy's fibrepro shadows the installed one
    probe = subprocess.run(
        [sys.executable, "-c", "import fibrepro.sources as s, fibrepro.figures.fig_4_8 as f;"
         "print(s.__file__); print(f.__file__)"],
        capture_output=True, text=True, check=True, env={**os.environ, **env}, cwd=tmp_path)
    assert all(line.startswith(str(tree)) for line in probe.stdout.split()), probe.stdout
    work = tmp_path / "work"
    run = snakemake(work, snakefile=tree / "Snakefile", env=env)
    assert run.returncode == 0, run.stderr[-3000:]
    module = tree / "fibrepro" / "figures" / "fig_4_8.py"
    module.write_text(module.read_text(encoding="utf-8") + "\n# an edit\n", encoding="utf-8")
    run = snakemake(work, "--dry-run", snakefile=tree / "Snakefile", env=env)
    assert run.returncode == 0, run.stderr[-3000:]
    assert "fig_4_8_artifact" in run.stdout and "fig_4_7_artifact" not in run.stdout, run.stdout


def test_claims_page_lists_every_finding_with_its_verdict(build):
    """One table per figure; per finding its verdict, effect, convergence and reference."""
    from fibrepro.book import numerics_findings
    from fibrepro.figures.common import findings
    from fibrepro.figures.registry import figure_module

    html = (build / "results" / "book" / "_build" / "html" / "claims.html").read_text(
        encoding="utf-8").replace("\u2019", "'")  # Sphinx's smart apostrophes
    bodies = [b[:b.index("</tbody>")] for b in html.split("<tbody")[1:]]
    # the first table is the totals (fibrepro.book_text.totals): a row per verdict and
    # "all"; one table per figure follows
    totals, bodies = bodies[0], bodies[1:]
    assert totals.count("<tr") == len(VERDICTS) + 1
    last_cell = re.findall(r"<td[^>]*>(.*?)</td>", totals.split("<tr")[-1], re.S)[-1]
    rows = sum(b.count("<tr") for b in bodies)
    expected = 0
    for name in FIGURES:
        found = findings(figure_module(name),
                         read_dataset(build / "results" / name / f"{name}.nc"))
        expected += len(found)
        assert f'href="{name}.html"' in html, name
        for f in found:
            assert _badge(f) in html
    # the Numerics page's verdicts, from the committed stability map
    numerics = numerics_findings(ROOT / "benchmarks" / "results")
    assert numerics, "benchmarks/results/stability_thesis_cases.nc is committed"
    assert 'href="numerics.html"' in html
    for f in numerics:
        assert _badge(f) in html
    assert rows == expected + len(numerics)
    assert re.sub(r"<[^>]+>", "", last_cell).strip() == str(rows)
    for column in ("effect [interval]", "converged", "reference"):
        assert f">{column}<" in html


def _badge(f) -> str:
    """A finding's verdict badge as the book renders it (sphinx-design), apostrophes
    straight: the page read is normalised from Sphinx's smart ones."""
    colour = BADGE[f.verdict]
    return f'sd-badge sd-bg-{colour} sd-bg-text-{colour}">{f.reading}<'
