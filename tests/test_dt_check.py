"""The dt check (fibrepro.numerics.dt_check, target dt_check) on the CI profile.

The check reruns the thesis variant's ensembles at numerics.dt_check.thesis_dt and
compares every ensemble figure's verdicts. Tested here: the check's configuration, which
cases it reruns, the comparison on synthetic findings and curves, and the wiring of the
target in a copy of the tree (the target publishes its table into the tree it runs from).
"""

from __future__ import annotations

import copy
import json
import os
import subprocess

import numpy as np
import pytest
import xarray as xr

from fibrepro.artifacts import read_dataset, write_dataset
from fibrepro.figures.common import Finding, Quantity
from fibrepro.numerics import dt_check as dc
from tests.conftest import snakemake


def _without_thesis_dt(config: dict) -> dict:
    out = copy.deepcopy(config)
    for case in out["ensembles"]["cases"]:
        del case["thesis_dt"]
    return out


@pytest.mark.parametrize("profile", ["thesis_config", "ci_config"])
def test_check_config_differs_only_in_thesis_dt(profile, request):
    config = request.getfixturevalue(profile)
    before = copy.deepcopy(config)
    checked = dc.check_config(config)
    assert config == before, "check_config changed its argument"
    assert [c["thesis_dt"] for c in checked["ensembles"]["cases"]] == \
        [1e-3] * len(config["ensembles"]["cases"])
    assert _without_thesis_dt(checked) == _without_thesis_dt(config)
    # the sections of one shard (no numerics section) with an explicit step
    part = {"ensembles": config["ensembles"], "rod_chain": config["rod_chain"]}
    assert dc.check_config(part, 2e-3)["ensembles"]["cases"][0]["thesis_dt"] == 2e-3


def test_a_case_already_at_the_check_step_is_not_rerun(thesis_config, ci_config):
    config = copy.deepcopy(thesis_config)  # whatever steps config.yaml has now
    steps = {2.0e3: 1e-2, 5.0e3: 5e-3, 1.0e4: 1e-3, 2.0e5: 1e-3}
    for case in config["ensembles"]["cases"]:
        case["thesis_dt"] = steps[float(case["stiffness"])]
    assert dc.thesis_cases(config) == ["2e3", "5e3", "1e4", "2e5"]
    assert dc.rerun_cases(config) == ["2e3", "5e3"]
    assert dc.rerun_cases(ci_config) == ["2e3", "5e3"]  # 2e5 runs at 1e-3 already
    assert dc.rerun_cases(dc.check_config(config)) == []
    # only the cases the given figures read
    assert dc.rerun_cases(config, ["fig_3_5"]) == ["2e3"]
    assert dc.rerun_cases(config, ["fig_4_12"]) == ["5e3"]


def test_compare_needs_a_check_ensemble_for_every_rerun_case(ci_config):
    with pytest.raises(ValueError, match=r"missing for cases \['2e3', '5e3'\]"):
        dc.compare(ci_config, {}, {})


def _ensemble(case: str, dt: float) -> xr.Dataset:
    return xr.Dataset(attrs={"variant": "thesis", "case": case,
                             "numerical_settings": json.dumps({"dt": dt})})


def test_compare_refuses_ensembles_at_other_steps(ci_config):
    """Each run must be at its step: the ensembles at thesis_dt, the check at the check's."""
    right = {c: _ensemble(c, dt) for c, dt in (("2e3", 1e-2), ("5e3", 5e-3))}
    check = {c: _ensemble(c, 1e-3) for c in ("2e3", "5e3")}
    ensembles = {("thesis", c): ds for c, ds in right.items()}
    with pytest.raises(ValueError, match=r"ensembles ensemble given for thesis 2e3 .* at dt "
                                         r"= 0.001, expected dt = 0.01"):
        dc.compare(ci_config, {**ensembles, ("thesis", "2e3"): check["2e3"]}, check)
    with pytest.raises(ValueError, match="check ensemble given for thesis 5e3"):
        dc.compare(ci_config, ensembles, {**check, "5e3": right["5e3"]})


def _finding(claim: str, verdict: str, variant: str = "thesis") -> Finding:
    return Finding(claim=claim, variant=variant, verdict=verdict, estimate=Quantity(1.0),
                   criterion="c")


def test_compare_findings_flags_exactly_the_changed_verdicts():
    base = [_finding("A", "holds"), _finding("B", "does not hold"), _finding("C", "undecided")]
    check = [_finding("A", "holds"), _finding("B", "reference-dependent"),
             _finding("C", "undecided")]
    rows = dc.compare_findings(base, check)
    assert [r["changed"] for r in rows] == [False, True, False]
    assert rows[1]["verdict_ensembles"] == "does not hold"
    assert rows[1]["verdict_check"] == "reference-dependent"
    assert all(r["changed"] is False for r in dc.compare_findings(base, base))
    with pytest.raises(ValueError, match="different claims"):
        dc.compare_findings(base, check[:2])
    with pytest.raises(ValueError, match="different claims"):
        dc.compare_findings(base, [_finding("X", "holds"), *check[1:]])
    with pytest.raises(ValueError, match="different claims"):
        dc.compare_findings(base, [_finding("A", "holds", "corrected"), *check[1:]])


def test_measured_differences_pair_the_thesis_variant_by_name():
    base = {"thesis/drift": Quantity(0.1, 0.02), "corrected/drift": Quantity(0.3, 0.01),
            "stiffness_2e3": Quantity(2e3)}
    check = {"thesis/drift": Quantity(0.2, 0.03), "corrected/drift": Quantity(0.3, 0.01),
             "stiffness_2e3": Quantity(2e3)}
    assert dc.measured_differences(base, check, ["2e3"], {"2e3": 1e-2}, 1e-3, ["2e3"]) == [
        {"quantity": "drift", "ensembles": 0.1, "check": 0.2, "se_ensembles": 0.02,
         "se_check": 0.03, "cases": "2e3", "refined": True, "steps": (1e-2, 1e-3)}]
    # a number of a case the check did not rerun: no refinement
    assert dc.measured_differences(base, check, ["2e5"], {"2e5": 1e-3}, 1e-3)[0][
        "refined"] is False


def test_a_number_rests_on_the_case_its_name_starts_with():
    assert dc.quantity_cases("5e3_drift", ["1e4", "2e5", "5e3"]) == ["5e3"]
    assert dc.quantity_cases("drift", ["2e3"]) == ["2e3"]
    assert dc.quantity_cases("largest", ["2e3", "5e3"]) == ["2e3", "5e3"]
    # several cases at different steps: the number has no one step
    rows = dc.measured_differences({"thesis/x": Quantity(1.0)}, {"thesis/x": Quantity(2.0)},
                                   ["2e3", "5e3"], {"2e3": 1e-2, "5e3": 5e-3}, 1e-3,
                                   ["2e3"])
    assert np.isnan(rows[0]["steps"][0]) and rows[0]["refined"] is False


def _curves(shift: float) -> xr.Dataset:
    t = np.arange(5.0)
    a = np.zeros((2, 2, 5))  # case, variant, time
    a[:, 0] += shift * np.array([[0.0], [1.0]]) * t / 4  # the thesis variant of case 1e4
    return xr.Dataset({"a": (("case", "variant", "time"), a),
                       "a_se": (("case", "variant", "time"), np.full_like(a, 0.02)),
                       "n": (("case", "variant"), np.ones((2, 2)))},  # no SE: not compared
                      coords={"case": ["2e3", "1e4"], "variant": ["thesis", "corrected"],
                              "time": t})


def test_curve_differences_pair_the_thesis_variant_per_case():
    rows = dc.curve_differences(_curves(0.0), _curves(0.01))
    assert [(r["variable"], r["case"]) for r in rows] == [("a", "2e3"), ("a", "1e4")]
    assert rows[0]["max_difference"] == 0.0
    assert rows[1]["max_difference"] == pytest.approx(0.01)
    assert rows[1]["max_se"] == 0.02 and rows[1]["ratio"] == pytest.approx(0.5)


def test_publish_copies_only_a_changed_table(tmp_path):
    source, dest = tmp_path / "dt_check.md", tmp_path / "benchmarks" / "dt_check.md"
    source.write_text("| a |\n", encoding="utf-8")
    assert dc.publish(source, dest) is True
    assert dest.read_text(encoding="utf-8") == "| a |\n"
    stamp = os.stat(dest).st_mtime_ns
    assert dc.publish(source, dest) is False  # unchanged: the book is not rebuilt
    assert os.stat(dest).st_mtime_ns == stamp
    source.write_text("| b |\n", encoding="utf-8")
    assert dc.publish(source, dest) is True
    assert dest.read_text(encoding="utf-8") == "| b |\n"


#: the CI profile made smaller still: two shards per thesis ensemble, 20 flow units
SMALL = """
ensembles:
  n_fibres: 16
  shard_size: 8
  t_end: 20.0
"""


@pytest.mark.workflow
def test_dt_check_target_on_the_ci_profile(tmp_path):
    """The check's DAG on the CI profile, run up to its table (publishing is dry-run only:
    the target copies the table into this checkout's benchmarks/results/)."""
    small = tmp_path / "small.yaml"
    small.write_text(SMALL, encoding="utf-8")
    results = tmp_path / "results"
    check = results / "numerics" / "dt_check"

    def run_snakemake(*args: str) -> subprocess.CompletedProcess:
        return snakemake(tmp_path / "work", *args, "--config", f"results={results}",
                         extra_config=small)

    # not part of the default target
    dry = run_snakemake("--dry-run")
    assert dry.returncode == 0, dry.stderr[-3000:]
    assert "rule dt_check" not in dry.stdout  # nor dt_check_shard, _merge, _compare
    run = run_snakemake(str(check / "dt_check.md"))
    assert run.returncode == 0, run.stderr[-4000:]
    # the CI profile's 2e5 case runs at 1e-3 already: only 2e3 and 5e3 are rerun, sharded
    assert sorted(p.name for p in (check / "ensembles" / "thesis").glob("*.nc")) == \
        ["2e3.nc", "5e3.nc"]
    assert len(list((check / "ensembles" / "thesis" / "2e3").glob("shard_*.nc"))) == 2
    merged = read_dataset(check / "ensembles" / "thesis" / "2e3.nc")
    assert '"dt": 0.001' in merged.attrs["numerical_settings"]
    normal = read_dataset(results / "ensembles" / "thesis" / "2e3.nc")
    assert '"dt": 0.01' in normal.attrs["numerical_settings"]
    np.testing.assert_array_equal(merged.p0.values, normal.p0.values)  # the same fibres
    ds = read_dataset(check / "dt_check.nc")
    assert set(ds.figure_of_finding.values) == set(dc.FIGURES)
    assert list(ds.case.values) == ["2e3", "5e3", "2e5"]
    assert list(ds.rerun.values) == [1, 1, 0]
    assert ds.attrs["check_dt"] == 1e-3
    assert ds.sizes["finding"] > 0 and ds.sizes["quantity"] > 0 and ds.sizes["curve"] > 0
    table = (check / "dt_check.md").read_text(encoding="utf-8")
    assert "| fig_4_11 |" in table and "verdicts change" in table
    # the target: only the publishing job is left, into this checkout's benchmarks/results
    dry = run_snakemake("--dry-run", "dt_check")
    assert dry.returncode == 0, dry.stderr[-3000:]
    assert "dt_check_compare" not in dry.stdout and "rule dt_check:" in dry.stdout
    _the_check_gives_the_figures_numerical_errors(small, results, ds, merged)


def _the_check_gives_the_figures_numerical_errors(small, results, check, merged):
    """Fig. 3.5 built with this check attached (as its rule does with the published one):
    each thesis-variant number's num is its change when the figure is measured again on
    the check's ensemble at dt = 1e-3 in place of the ensembles' dt = 1e-2, and
    *converged* follows from it; the corrected variant's say "not estimated"."""
    from fibrepro.config import load_config
    from fibrepro.figures import registry
    from fibrepro.figures import step_error as se
    from fibrepro.figures.common import converged_from, findings
    from tests.conftest import ROOT

    config = load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml", small)
    module = registry.figure_module("fig_3_5")
    ens = {k: read_dataset(results / "ensembles" / k[0] / f"{k[1]}.nc")
           for k in registry.ensembles_needed("fig_3_5", config)}
    plain = module.measure(registry.artifact("fig_3_5", config, ensembles=ens))
    finer = module.measure(registry.artifact(
        "fig_3_5", config, ensembles={**ens, ("thesis", "2e3"): merged}))
    art = registry.artifact("fig_3_5", config, ensembles=ens, dt_check=check)
    got = se.apply(module.measure(art), art)
    thesis = [k for k in plain if k.startswith("thesis/")]
    assert thesis
    for key in thesis:
        want = abs(finer[key].value - plain[key].value)
        assert got[key].num == pytest.approx(want, nan_ok=True), key
        assert got[key].num_from == "dt check: the difference between dt = 0.01 and dt = 0.001"
    assert any(got[k].num > 0 for k in thesis)  # the step moves some number here
    assert all(got[k].num_from == se.CORRECTED for k in plain if k.startswith("corrected/"))
    for f in findings(module, art):
        if f.variant == "thesis" and f.converged != "n/a":
            assert f.converged == converged_from(f.estimate), f.claim
    # the artifact with the check's rows is written as the rule writes it, and read back
    write_dataset(art, results / "fig_3_5_with_check.nc")
    back = read_dataset(results / "fig_3_5_with_check.nc")
    assert [(f.verdict, f.converged, f.estimate.num_from) for f in findings(module, back)] \
        == [(f.verdict, f.converged, f.estimate.num_from) for f in findings(module, art)]
    # a check made from another sample does not apply: stated, num stays 0
    other = load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml")
    bare = se.attach(xr.Dataset(), check, other, "fig_3_5", ["2e3"])
    assert bare.attrs[se.STATUS].startswith("not estimated: the published dt check was made")
    old = se.attach(xr.Dataset(), check.drop_vars("refined"), config, "fig_3_5", ["2e3"])
    assert old.attrs[se.STATUS].startswith("not estimated: the published dt check predates")
    assert se.attach(xr.Dataset(), None, config, "fig_3_5", ["2e3"]).attrs[se.STATUS] == \
        f"not estimated: no published dt check ({se.PUBLISHED})"


def test_the_thesis_resolution_overlay_changes_only_the_steps(thesis_config):
    """config/dt_check_steps.yaml: the default configuration at the largest stable steps;
    the check then reruns the three flexible cases at the default build's dt = 1e-3, and
    the published check applies to the default build (fibrepro.figures.step_error)."""
    from fibrepro.config import load_config, validate_config
    from fibrepro.figures import step_error as se
    from tests.conftest import ROOT

    overlay = load_config(ROOT / "config" / "config.yaml",
                          ROOT / "config" / "dt_check_steps.yaml")
    validate_config(overlay)
    assert dc.rerun_cases(overlay) == ["2e3", "5e3", "1e4"]
    assert _without_thesis_dt(overlay) == _without_thesis_dt(thesis_config)
    assert dc.check_config(overlay) == dc.check_config(thesis_config)
    check = xr.Dataset(
        {"figure_of_quantity": ("quantity", ["fig_3_5"]), "quantity_name": ("quantity", ["drift"]),
         "value": (("quantity", "step"), [[0.076, 0.114]]), "refined": ("quantity", [1]),
         "step_of_quantity": (("quantity", "step"), [[1e-2, 1e-3]]),
         "thesis_dt": ("case", [1e-2, 5e-3, 2e-3, 1e-3])},
        coords={"case": ["2e3", "5e3", "1e4", "2e5"], "step": list(dc.STEPS)},
        attrs={"config": json.dumps(dc.config_sections(overlay)), "check_dt": 1e-3})
    attached = se.attach(xr.Dataset(), check, thesis_config, "fig_3_5", ["2e3"])
    assert attached.attrs[se.STATUS] == "" and attached.attrs[se.COLUMN] == "check"
    got = se.apply({"thesis/drift": Quantity(0.114, 0.019)}, attached)["thesis/drift"]
    assert got.num == pytest.approx(0.038)
    assert got.num_from == "dt check: the difference between dt = 0.01 and dt = 0.001"
