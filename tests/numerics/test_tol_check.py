"""The tolerance check (fibrepro.numerics.tol_check): the corrected variant's error."""

from __future__ import annotations

import json
import math
import types

import numpy as np
import pytest
import xarray as xr

from fibrepro.figures.common import Quantity
from fibrepro.numerics import tol_check as tc

NAN = float("nan")


def _ensemble(k_total: int, paired: bool, rtol: float, a_over_l: np.ndarray,
              first: int = 0) -> xr.Dataset:
    """A merged-ensemble stand-in: fibres ``first ..`` (and their images at n/2 ..)."""
    n_sim = a_over_l.size
    fibres = np.arange(first, first + n_sim)
    p0 = np.stack([np.cos(fibres), np.sin(fibres), np.zeros(n_sim)], axis=1)
    ds = xr.Dataset({"A_over_L": (("fibre", "time"), a_over_l[:, None] * np.ones((1, 2))),
                     "p_end_to_end": (("fibre", "time", "xyz"),
                                      np.repeat(p0[:, None, :], 2, axis=1)),
                     "beta": (("fibre", "time"), np.zeros((n_sim, 2))),
                     "p0": (("fibre", "xyz"), p0)},
                    coords={"fibre": fibres, "time": [0.0, 1.0], "xyz": ["x1", "x2", "x3"]},
                    attrs={"numerical_settings": json.dumps({"rtol": rtol, "atol": rtol}),
                           "paired": int(paired), "n_fibres": k_total, "case": "2e3",
                           "variant": "corrected"})
    return ds


def _merged(a_over_l: np.ndarray, n: int, rtol: float = 1e-4) -> xr.Dataset:
    """A paired ensemble of ``n`` fibres whose first n/2 carry ``a_over_l``."""
    from fibrepro.ensemble.merge import mirror_completion

    half = _ensemble(n, True, rtol, a_over_l)
    out = mirror_completion(half, n)
    out.attrs = half.attrs
    return out


def test_the_check_sections_refine_the_tolerance_and_take_the_first_fibres():
    sections = {"ensembles": {"n_fibres": 1000, "mirror_pairs": True, "shard_size": 100,
                              "corrected": {"method": "radau", "rtol": 1e-4, "atol": 2e-4}}}
    out = tc.check_sections(sections, {"fibres": 50, "ratio": 10})
    assert out["ensembles"]["shard_size"] == 50
    assert out["ensembles"]["corrected"] == {"method": "radau", "rtol": 1e-5,
                                             "atol": pytest.approx(2e-5)}
    assert sections["ensembles"]["shard_size"] == 100  # the build's sections untouched
    # an ensemble that simulates fewer fibres than asked: all of them
    small = {"ensembles": {**sections["ensembles"], "n_fibres": 8}}
    assert tc.check_sections(small, {"fibres": 50, "ratio": 10})["ensembles"]["shard_size"] == 4
    with pytest.raises(ValueError, match="ratio must be > 1"):
        tc.check_sections(sections, {"fibres": 50, "ratio": 1.0})


#: (case, values (subset x run), ratio, expected num): the largest change over the
#: subsets, x 1 / (1 - 1/ratio); NaN where the whole subsample lacks the number
NUM = [
    ("no change", [[1.0, 1.0], [2.0, 2.0], [0.5, 0.5]], 10, 0.0),
    ("the whole subsample's change", [[1.0, 1.09], [1.0, 1.0], [1.0, 1.0]], 10, 0.1),
    ("a half changes more", [[1.0, 1.09], [1.0, 1.18], [1.0, 1.0]], 10, 0.2),
    ("opposite halves", [[1.0, 1.0], [1.0, 0.82], [1.0, 1.18]], 10, 0.2),
    ("ratio 2: twice the change", [[1.0, 1.1], [1.0, 1.1], [1.0, 1.1]], 2, 0.2),
    ("a half without the number", [[1.0, 1.09], [NAN, NAN], [1.0, 1.0]], 10, 0.1),
    ("not measured on the subsample", [[NAN, 1.0], [1.0, 1.0], [1.0, 1.0]], 10, NAN),
]


@pytest.mark.parametrize(("case", "values", "ratio", "want"), NUM, ids=[r[0] for r in NUM])
def test_num_is_the_largest_change_with_richardsons_factor(case, values, ratio, want):
    got = tc.num(np.array(values), ratio)
    assert (math.isnan(got) and math.isnan(want)) or got == pytest.approx(want), case


def test_the_subsample_and_its_refined_twin_hold_the_same_fibres():
    build = _merged(np.linspace(0.1, 0.8, 10), 20)
    sub = tc.subsample(build, 3)
    assert list(sub.fibre.values) == [0, 1, 2, 10, 11, 12]
    shard = _ensemble(20, True, 1e-5, np.array([0.2, 0.3, 0.4]))
    ref = tc.refined_ensemble(shard, build)
    assert list(ref.fibre.values) == [0, 1, 2, 10, 11, 12]
    np.testing.assert_array_equal(ref.p0.values, sub.p0.values)  # images where the build's are
    assert json.loads(ref.attrs["numerical_settings"])["rtol"] == 1e-5
    assert ref.attrs["paired"] == 1 and ref.attrs["n_subsample"] == 3
    with pytest.raises(ValueError, match="other directions"):
        tc.refined_ensemble(shard.assign(p0=shard.p0 * -1.0), build)
    with pytest.raises(ValueError, match=r"expected 0\.\.2"):
        tc.refined_ensemble(_ensemble(20, True, 1e-5, np.ones(3), first=1), build)
    with pytest.raises(ValueError, match="lacks fibres"):
        tc.subsample(build, 11)
    assert {k: list(v) for k, v in tc.subset_fibres(3, True).items()} == \
        {"all": [0, 1, 2, 3, 4, 5], "first half": [0, 3], "second half": [1, 2, 4, 5]}


def _mean_figure() -> types.ModuleType:
    """A figure whose one corrected number is the mean A/L of its corrected ensemble."""
    def compute(sections, ensembles):
        ds = ensembles[("corrected", "2e3")]
        return xr.Dataset({"m": ((), float(ds.A_over_L.isel(time=-1).mean()))})

    def measure(ds):
        return {"corrected/mean_AL": Quantity(float(ds.m), 0.01), "bent": Quantity(1.0)}

    return types.SimpleNamespace(compute=compute, measure=measure)


def test_a_mean_changes_by_the_mean_of_its_fibres_changes():
    """Independent arithmetic: the build's first 4 fibres carry A/L = 0.1, 0.2, 0.3, 0.4,
    the refined runs 0.1, 0.2, 0.3, 0.6 (mirror images alike): the mean changes by 0.05
    over the subsample, by 0 over its first half (fibres 0, 1) and by 0.1 over the second
    (2, 3); num = 0.1 / 0.9."""
    build = _merged(np.array([0.1, 0.2, 0.3, 0.4, 0.9, 0.9]), 12)
    shard = _ensemble(12, True, 1e-5, np.array([0.1, 0.2, 0.3, 0.6]))
    names, values, ratio, k = tc.differences(_mean_figure(), {}, {("corrected", "2e3"): build},
                                             {"2e3": shard})
    assert (names, ratio, k) == (["mean_AL"], pytest.approx(10.0), 4)
    np.testing.assert_allclose(values[0], [[0.25, 0.3], [0.15, 0.15], [0.35, 0.45]])
    art = tc.attach(xr.Dataset(), names, values, ratio, k)
    q = tc.quantity(Quantity(0.5, 0.01), "mean_AL", art)
    assert q.num == pytest.approx(0.1 / 0.9)
    assert q.num_from.startswith(tc.FROM_TOLERANCE) and "4 simulated fibres" in q.num_from
    assert tc.quantity(Quantity(0.5), "other", art).num_from.startswith(
        "not estimated: the tolerance check has no such")
    with pytest.raises(ValueError, match="refined shards for cases"):
        tc.differences(_mean_figure(), {}, {("corrected", "2e3"): build}, {})
    with pytest.raises(ValueError, match="one smaller multiple"):
        tc.differences(_mean_figure(), {}, {("corrected", "2e3"): build},
                       {"2e3": _ensemble(12, True, 1e-3, np.ones(4))})


def test_a_figure_artifact_carries_the_refined_subsample(tmp_path):
    """Fig. 3.5 on a tiny ensemble (4 simulated fibres, 10 flow units) whose subsample is
    every simulated fibre: the check's "all" row at the refined tolerance must be the
    figure measured on the ensemble built the ordinary way (shards and merge) at that
    tolerance, its "build" row the figure's own numbers; each corrected number's num and
    *converged* follow (converged_from), and the artifact reads back the same."""
    from fibrepro.artifacts import read_dataset, write_dataset
    from fibrepro.config import deep_merge
    from fibrepro.ensemble.design import case_for, ensemble_sections, shard_count
    from fibrepro.ensemble.merge import merge_shards
    from fibrepro.ensemble.run import run_shard
    from fibrepro.figures import registry
    from fibrepro.figures import step_error as se
    from fibrepro.figures.common import converged_from, findings
    from tests.ensemble.conftest import make_small_config

    config = make_small_config()

    def merged(sections, variant):
        case = case_for(sections, "2e3")
        paths = [write_dataset(run_shard(sections, variant, case, k, progress=False),
                               tmp_path / f"{variant}_{id(sections)}_{k}.nc")
                 for k in range(shard_count(sections, variant, case))]
        return merge_shards(paths, sections, variant, case)

    sections = ensemble_sections(config, "2e3")
    ens = {(v, "2e3"): merged(sections, v) for v in ("thesis", "corrected")}
    tol = config["numerics"]["tolerance_check"]
    check = tc.check_sections(sections, tol)
    shard = run_shard(check, "corrected", case_for(check, "2e3"), 0, progress=False)
    assert shard.sizes["fibre"] == 4  # CI asks for 10: all 4 simulated fibres
    finer = deep_merge(sections, {"ensembles": {"corrected": check["ensembles"]["corrected"]}})
    module = registry.figure_module("fig_3_5")
    plain = module.measure(registry.artifact("fig_3_5", config, ensembles=ens))
    ordinary = module.measure(registry.artifact(
        "fig_3_5", config, ensembles={**ens, ("corrected", "2e3"): merged(finer, "corrected")}))
    art = registry.artifact("fig_3_5", config, ensembles=ens, refined={"2e3": shard})
    names = list(art.tolerance_quantity.values)
    assert names and names == [k.removeprefix("corrected/") for k in plain
                               if k.startswith("corrected/")]
    for k, name in enumerate(names):
        row = art.tolerance_value.values[k]
        np.testing.assert_allclose(row[0, 0], plain[f"corrected/{name}"].value, equal_nan=True)
        np.testing.assert_allclose(row[0, 1], ordinary[f"corrected/{name}"].value,
                                   rtol=1e-12, equal_nan=True)
    got = se.apply(module.measure(art), art)
    for name in names:
        q = got[f"corrected/{name}"]
        want = tc.num(art.tolerance_value.values[names.index(name)], tol["ratio"])
        if math.isnan(want):  # not given by the subsample: stated, num stays 0
            assert q.num == 0 and q.num_from.startswith("not estimated"), name
        else:
            assert q.num == pytest.approx(want) and q.num_from.startswith(tc.FROM_TOLERANCE)
    assert any(got[f"corrected/{n}"].num > 0 for n in names)  # the tolerance moves some
    for f in findings(module, art):
        if f.variant == "corrected" and f.estimate.num_from.startswith(tc.FROM_TOLERANCE) \
                and f.converged != "n/a":
            assert f.converged == converged_from(f.estimate), f.claim
    # the claims page's rows of the corrected variant state the error and its source
    from fibrepro.book import claims_table

    rows = [r for r in claims_table({"fig_3_5": art}).splitlines() if "| corrected |" in r]
    assert rows and any("tolerance check: 4 simulated fibres" in r for r in rows)
    assert all(r.split(" | ")[5].split(";")[0] in ("yes", "no", "n/a") for r in rows)
    write_dataset(art, tmp_path / "fig_3_5.nc")
    back = read_dataset(tmp_path / "fig_3_5.nc")
    assert [(f.verdict, f.converged, f.estimate.num_from) for f in findings(module, back)] \
        == [(f.verdict, f.converged, f.estimate.num_from) for f in findings(module, art)]
    # without the refined shards (a skipped figure): stated, num stays 0
    bare = registry.artifact("fig_3_5", config, ensembles=ens)
    assert se.apply(module.measure(bare), bare)["corrected/drift"].num_from == se.CORRECTED


def test_skip_errors_name_each_unknown_figure_and_the_accepted_ones():
    figures = ["fig_3_5", "fig_tensor_models"]
    assert tc.skip_errors(["fig_tensor_models"], figures) == []
    assert tc.skip_errors([], figures) == []
    errors = tc.skip_errors(["fig_3_5", "fig_tensor_model", "fig_4_3"], figures)
    assert len(errors) == 2
    assert all(e.startswith("numerics.tolerance_check.skip: ") for e in errors)
    assert "'fig_tensor_model'" in errors[0] and "'fig_4_3'" in errors[1]
    assert all("accepted: fig_3_5, fig_tensor_models" in e for e in errors)
