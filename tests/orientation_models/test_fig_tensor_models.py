"""The tensor-model figure on a synthetic ensemble of rigid Jeffery fibres.

The fibres follow Jeffery's equation exactly with the chain's own shape factor, so every
model must fit with no interaction and no bending, the exact closure must reproduce them,
and the Voigt average must bound the Reuss average from above.
"""

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.fig_tensor_models as fig
from fibrepro.config import deep_merge, load_config
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import exact_orientation
from fibrepro.rodchain.rigid_limit import chain_shape_factor
from fibrepro.sampling import isotropic_orientations, mirror_pairs
from tests.conftest import ROOT


def _jeffery_ensemble(n: int, t: np.ndarray, Nr: int, stiffness: float) -> xr.Dataset:
    p0 = mirror_pairs(isotropic_orientations(n // 2, np.random.default_rng(5)))
    p = exact_orientation(p0, t, simple_shear_gradient(1.0), float(chain_shape_factor(Nr)))
    zeros = np.zeros((n, t.size))
    return xr.Dataset(
        {"p_end_to_end": (("fibre", "time", "xyz"), np.swapaxes(p, 0, 1)),
         "A_over_L": (("fibre", "time"), zeros), "beta": (("fibre", "time"), zeros),
         "p0": (("fibre", "xyz"), p0)},
        coords={"fibre": np.arange(n), "time": t, "xyz": ["x1", "x2", "x3"]},
        attrs={"paired": 1, "stiffness": stiffness, "numerical_settings": "{}"})


@pytest.fixture(scope="module")
def inputs():
    """The configuration and the one synthetic ensemble the figure is computed from."""
    config = load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml")
    config = deep_merge(config, {
        "rod_chain": {"variants": ["corrected"]},
        "ensembles": {"n_fibres": 400, "t_end": 30.0,
                      "cases": [{"stiffness": 2.0e5, "thesis_dt": 1.0e-3}]},
        "tensor_models": {"closures": ["hybrid", "ibof", "exact"]}})
    t = np.linspace(0.0, 30.0, 31)
    ens = {("corrected", "2e5"): _jeffery_ensemble(400, t, int(config["ensembles"]["Nr"]),
                                                   2.0e5)}
    return config, ens


@pytest.fixture(scope="module")
def artifact(inputs):
    return fig.compute(*inputs)


def test_jeffery_fibres_fit_with_no_interaction(artifact):
    par = artifact.fit_parameter.sel(case="2e5", variant="corrected")
    ci = par.sel(parameter="C_I", estimate="value").sel(model=["folgar_tucker", "rsc"])
    assert float(ci.max()) < 1e-3
    assert float(par.sel(model="strautins_latz", parameter="k_bend",
                         estimate="value")) < 1e-2
    assert np.all(np.isfinite(par.sel(model="folgar_tucker", parameter="C_I")))


def test_exact_closure_follows_the_fibres(artifact):
    d = artifact.sel(case="2e5", variant="corrected")
    # the ensemble *is* Jeffery's fibres here
    assert np.abs(d.a - d.a_jeffery_fibres).max() < 1e-12
    exact = np.abs(d.a_tensor.sel(closure="exact") - d.a).max()
    hybrid = np.abs(d.a_tensor.sel(closure="hybrid") - d.a).max()
    assert exact < 3 * float(d.a_se.max()) and exact < hybrid
    exact_finding = next(f for f in fc.findings(fig, artifact) if "exact closure" in f.claim)
    assert exact_finding.verdict == "holds"


def test_half_sample_ratios_and_the_ibof_gap_read_the_artifact(artifact):
    """The exact closure's half-sample ratio is the artifact's mean closure error over its
    mean twin error; the IBOF finding measures IBOF's tensor equation against the exact
    closure's (not against the sample), in the ensemble's standard errors."""
    d = artifact.sel(case="2e5", variant="corrected")
    m = fig.measure(artifact)
    ratio = float(d.a4_half_error.sel(closure="exact").mean() / d.a4_twin_error.mean())
    assert m["corrected/half_ratio_exact"].value == pytest.approx(ratio, rel=1e-12)
    assert 0.0 < float(d.a4_twin_error.min()) and ratio < fig.HALF_RATIO
    gap = np.abs(d.a_tensor.sel(closure="ibof") - d.a_tensor.sel(closure="exact"))
    assert m["corrected/ibof_gap"].value == pytest.approx(float(gap.max()), rel=1e-12)


def test_voigt_bounds_reuss_and_ibof_closure_error_is_small(artifact):
    s = artifact.stiffness.sel(case="2e5", variant="corrected")
    assert np.all(s.sel(average="voigt") >= s.sel(average="reuss"))
    rel = np.abs(s.sel(average="ibof") - s.sel(average="voigt")) / s.sel(average="voigt")
    assert 0.0 < float(rel.max()) < 0.1


def test_closing_note_reads_the_artifact(artifact):
    text = fig.closing(artifact)
    d = artifact.sel(case="2e5", variant="corrected")
    for c in artifact.closure.values:
        assert f"a4 error {c}" in text and f"stiffness error {c}" in text
    ci = float(d.fit_parameter.sel(model="folgar_tucker", parameter="C_I", estimate="value"))
    assert f"C_I = {ci:.3g}" in text
    ibof = float(d.a4_closure_error.sel(closure="ibof").mean())
    assert f"| {ibof:.2g} |" in text
    assert text.count("| corrected | 200000 |") == 3
    twin = float(d.a4_twin_error.mean())
    exact = float(d.a4_half_error.sel(closure="exact").mean()) / twin
    assert f"| {exact:.3g} | {twin:.2g} |" in text


def test_two_ensembles_are_measured_and_compared(artifact):
    """With a softer copy of the ensemble beside it, the C_I difference is measured (zero:
    the same fibres) and judged, and the closing note has a row per ensemble."""
    soft = artifact.assign_coords(case=["2e3"], fibre_stiffness=("case", [2.0e3]))
    two = xr.concat([soft, artifact], dim="case")
    m = fig.measure(two)
    gap = m["corrected/ci_flexible_minus_rigid"]
    assert gap.value == 0.0 and gap.se > 0.0
    finding = next(f for f in fig.judge(m) if "looks like fibre interaction" in f.claim)
    assert finding.verdict == "undecided"
    text = fig.closing(two)
    assert text.count("| corrected | 2000 |") == 3 and text.count("| corrected | 200000 |") == 3


def test_the_closure_tests_read_no_integrated_trajectory(inputs, artifact, monkeypatch):
    """Why part of the figure needs no tolerance check (Numerics page): the half-sample
    ratios are measured on Jeffery's exact fibres and the IBOF gap on tensor equations
    started from the ensemble's first frame, its initial sample. Another integration of
    the same fibres (here every later direction turned by up to about 1e-2) leaves them
    exactly as they were, while the numbers read from the trajectories move."""
    config, ens = inputs
    ds = ens[("corrected", "2e5")]
    p = ds.p_end_to_end.values.copy()
    noise = 1e-2 * np.random.default_rng(3).uniform(-1.0, 1.0, size=p[:, 1:].shape)
    moved = p[:, 1:] + noise
    p[:, 1:] = moved / np.linalg.norm(moved, axis=-1, keepdims=True)

    def no_fit(model, t, a2, loo, kappa, lam, closure, rtol, names):  # the costly part
        nan = np.full(len(names), np.nan)
        return SimpleNamespace(a2=a2, rms=np.nan, names=names, values=nan, errors=nan)

    monkeypatch.setattr(fig, "fit_model", no_fit)
    other = fig.compute(config, {("corrected", "2e5"): ds.copy(
        data={**{k: v.values for k, v in ds.data_vars.items()}, "p_end_to_end": p})})
    before, after = fig.measure(artifact), fig.measure(other)
    unmoved = [k for k in before if "half_ratio_" in k] + ["corrected/ibof_gap"]
    assert len(unmoved) == artifact.sizes["closure"] + 1
    for key in unmoved:
        assert after[key].value == before[key].value, key
    for key in ("corrected/a4_error_ibof", "corrected/stiffness_error_ibof"):
        assert after[key].value != before[key].value, key

