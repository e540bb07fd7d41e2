"""The figure registry: one list of figures, rules made from the modules' declarations."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import types

import pytest

from fibrepro.figures import registry
from fibrepro.figures.registry import (
    FIGURES,
    DeclaredSections,
    UndeclaredSectionError,
    artifact,
    ensemble_figures,
    ensembles_needed,
)
from tests.conftest import ROOT, snakemake

#: the thesis's figures that average over a fibre ensemble (Secs. 3.3, 4.3, 4.4)
THESIS_ENSEMBLE_FIGURES = ["fig_3_5", "fig_4_5", "fig_4_10", "fig_4_11", "fig_4_12"]


def test_every_fig_module_is_registered_in_thesis_order():
    on_disk = {p.stem for p in (ROOT / "fibrepro" / "figures").glob("fig_*.py")}
    assert set(FIGURES) == on_disk
    numbered = [n for n in FIGURES if re.fullmatch(r"fig_\d+_\d+", n)]
    keys = [tuple(int(x) for x in n.split("_")[1:]) for n in numbered]
    assert keys == sorted(keys)  # numerically: fig_4_8 before fig_4_10
    assert list(FIGURES)[:len(numbered)] == numbered  # figures the thesis lacks come last
    assert {"fig_4_8", "fig_4_10", "fig_period_vs_stiffness"} <= set(FIGURES)


def test_the_thesis_ensemble_figures_read_ensembles():
    # in registry order; figures the thesis lacks may read ensembles too
    assert ensemble_figures()[:len(THESIS_ENSEMBLE_FIGURES)] == THESIS_ENSEMBLE_FIGURES
    assert not {"fig_3_1", "fig_4_3", "fig_4_4", "fig_4_7"} & set(ensemble_figures())


def test_derived_figure_declares_its_source():
    assert registry.derived_from("fig_4_4") == "fig_4_3"
    assert registry.derived_from("fig_4_3") is None


def test_undeclared_section_read_fails_naming_it():
    sections = DeclaredSections({"rod_chain": {"N": 5}, "materials": {}}, ("rod_chain",),
                                "fig_x")
    assert sections["rod_chain"] == {"N": 5}
    assert list(sections) == ["rod_chain"]
    for read in (lambda: sections["materials"], lambda: sections.get("materials"),
                 lambda: "materials" in sections):
        with pytest.raises(UndeclaredSectionError, match=r"fig_x.*'materials'.*rod_chain"):
            read()


def test_declared_section_missing_from_config_is_an_error():
    with pytest.raises(ValueError, match=r"fig_x.*no section.*ensembles"):
        DeclaredSections({"rod_chain": {}}, ("rod_chain", "ensembles"), "fig_x")


def test_compute_gets_only_its_declared_sections(monkeypatch, ci_config):
    seen = {}
    module = FIGURES["fig_4_7"]
    monkeypatch.setattr(module, "compute", lambda config: seen.setdefault("c", config))
    artifact("fig_4_7", ci_config)
    assert set(seen["c"]) == set(module.SECTIONS) and "rod_chain" in ci_config
    with pytest.raises(UndeclaredSectionError, match=r"fig_4_7.*rod_chain"):
        seen["c"]["rod_chain"]


def test_artifact_asks_an_ensemble_figure_for_its_ensembles(ci_config):
    with pytest.raises(ValueError, match="fig_4_11 reads merged ensembles"):
        artifact("fig_4_11", ci_config)


def test_ensembles_needed_reads_only_declared_sections(ci_config):
    known = {c["stiffness"] for c in ci_config["ensembles"]["cases"]}
    for name in FIGURES:
        pairs = ensembles_needed(name, ci_config)
        assert bool(pairs) == (name in ensemble_figures()), name
        for variant, case in pairs:
            assert variant in ci_config["rod_chain"]["variants"]
            assert float(case) in known


def _module(**attrs):
    base = {"NAME": "fig_9_9", "SECTIONS": ("rod_chain",), "TITLE": "t",
            "compute": print, "render": print, "measure": print, "judge": print}
    module = types.ModuleType("fibrepro.figures.fig_9_9")
    module.__dict__.update({**base, **attrs})
    return module


@pytest.mark.parametrize(("attrs", "message"), [
    ({"NAME": "fig_9_8"}, "NAME is 'fig_9_8'"),
    ({"SECTIONS": "rod_chain"}, "SECTIONS must be a non-empty tuple"),
    ({"SECTIONS": ()}, "SECTIONS must be a non-empty tuple"),
    ({"DERIVED_FROM": "fig_0_0", "derive": print}, "DERIVED_FROM 'fig_0_0'"),
    ({"DERIVED_FROM": "fig_4_3"}, "needs a figure of that name and derive"),
    ({"DERIVED_FROM": "fig_4_3", "derive": print, "ensembles_needed": print},
     "both DERIVED_FROM and ensembles_needed"),
])
def test_a_module_breaking_the_contract_is_refused(attrs, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        registry._check(_module(**attrs), "fig_9_9", set(FIGURES))
    registry._check(_module(), "fig_9_9", set(FIGURES))  # the base keeps it


def test_a_module_lacking_a_function_is_refused():
    module = _module()
    del module.judge
    with pytest.raises(ValueError, match="lacks judge"):
        registry._check(module, "fig_9_9", set(FIGURES))


@pytest.mark.workflow
def test_the_workflow_has_a_rule_pair_per_figure_wired_as_declared(tmp_path, ci_config):
    run = snakemake(tmp_path, "--list-rules")
    assert run.returncode == 0, run.stderr[-2000:]
    rules = set(run.stdout.split())
    for name in FIGURES:
        assert {name, f"{name}_artifact"} <= rules, name
    # the derived figure runs its source's rule, the ensemble figure the ensembles it reads
    run = snakemake(tmp_path, "fig_4_4", "fig_3_5", "--dry-run", "--quiet", "rules")
    assert run.returncode == 0, run.stderr[-2000:]
    jobs = dict(re.findall(r"^(\w+)\s+(\d+)$", run.stdout, re.M))
    assert jobs["fig_4_3_artifact"] == "1" and jobs["fig_4_4_artifact"] == "1"
    assert int(jobs["ensemble_merge"]) == len(ensembles_needed("fig_3_5", ci_config))
    assert "fig_3_1_artifact" not in jobs



#: SciPy submodules that every Snakemake process would otherwise import through the
#: registry (each figure module's imports): imported inside the functions that use them
LAZY_SCIPY = ("scipy.signal", "scipy.stats", "scipy.optimize", "scipy.integrate",
              "scipy.interpolate", "scipy.linalg")


def test_importing_the_registry_loads_no_heavy_scipy_module():
    code = ("import sys, fibrepro.figures.registry; "
            f"print(' '.join(m for m in {LAZY_SCIPY!r} if m in sys.modules))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert run.stdout.split() == []
