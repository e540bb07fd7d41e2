"""Per-fibre drift against C0, and the Reynolds control's verdict, on synthetic data."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import fibrepro.figures.common as fc
from fibrepro.figures import fig_drift_orientation as orient
from fibrepro.figures import fig_drift_reynolds as reyn
from fibrepro.figures.common import Quantity


def test_direction_codes_use_the_factor_two_of_fig_4_3():
    C0 = np.array([1.0, 1.0, 1.0, 1.0, np.nan])
    late = np.array([2.0, 1.9, 0.5, 0.51, 1.0])
    np.testing.assert_array_equal(orient.direction_codes(C0, late),
                                  [1.0, 0.0, -1.0, 0.0, np.nan])


def test_classes_of_the_cited_rule():
    np.testing.assert_array_equal(orient.class_of(np.array([0.01, 0.05, 0.2, 0.3, np.nan])),
                                  [0, 1, 1, 2, -1])


def test_share_counts_mirror_pairs_once_and_ignores_padding():
    # 4 fibres = 2 mirror pairs (0, 2) and (1, 3), then 2 padding entries
    ind = np.array([1.0, 0.0, 1.0, 0.0, np.nan, np.nan])
    mean, lo, hi, n = orient.share(ind, 4, paired=True)
    assert (mean, n) == (0.5, 2)
    assert lo < 0.5 < hi
    assert orient.share(np.array([np.nan, np.nan]), 2, paired=False)[3] == 0


def test_wilson_interval_at_zero_and_newcombe_difference():
    # z = 2, no success in 10: upper bound (4/20 + 2 sqrt(4/400)) / 1.4 = 2/7
    lo, hi = orient.wilson(0.0, 10)
    assert lo == pytest.approx(0.0, abs=1e-15) and hi == pytest.approx(2 / 7)
    a = (1.0, *orient.wilson(1.0, 10), 10)
    b = (0.0, *orient.wilson(0.0, 10), 10)
    d, dlo, dhi = orient.difference(a, b)
    assert d == 1.0 and dhi == pytest.approx(1.0) and dlo == pytest.approx(1 - np.sqrt(2) * 2 / 7)


def _dataset(C0: np.ndarray, late: np.ndarray) -> xr.Dataset:
    dims = ("variant", "case", "fibre")
    return xr.Dataset(
        {"C0": (dims, C0[None, None]), "C_late": (dims, late[None, None]),
         "direction": (dims, orient.direction_codes(C0, late)[None, None]),
         "paired": (("variant", "case"), [[0]])},
        coords={"variant": ["corrected"], "case": ["5e3"], "stiffness": ("case", [5e3])},
        attrs={"Nr": 30, "aspect_ratio": 30})


def _verdicts(ds):
    return [f.verdict for f in fc.findings(orient, ds)]


def test_rule_and_independence_verdicts():
    n = 200
    C0 = np.r_[np.full(n, 0.01), np.full(n, 1.0)]
    # every fibre to C = infinity whatever C0: rule fails for small C, independence holds
    assert _verdicts(_dataset(C0, 10 * C0)) == ["does not hold", "holds"]
    # the cited rule exactly: small C0 to 0, large to infinity; clearly dependent
    late = np.where(C0 < orient.C_LOW, C0 / 10, C0 * 10)
    assert _verdicts(_dataset(C0, late)) == ["holds", "does not hold"]
    # no fibre in the small class: nothing to decide
    assert _verdicts(_dataset(np.full(n, 1.0), np.full(n, 10.0))) == ["undecided",
                                                                      "undecided"]
    # no fibre drifts at all: independence is moot
    assert _verdicts(_dataset(C0, C0))[1] == "undecided"


@pytest.mark.parametrize("kept, rigid, verdict", [
    ((1.0, 0.05), (0.0, 0.01), "holds"),
    ((0.6, 0.02), (0.01, 0.03), "holds"),
    ((1.0, 0.05), (0.2, 0.02), "undecided"),      # the rigid ones drift too
    ((0.1, 0.05), (0.0, 0.01), "does not hold"),  # the drift left with inertia
    ((0.5, 0.05), (0.0, 0.01), "undecided"),      # straddles the threshold
    ((np.nan, 0.0), (0.0, 0.01), "undecided"),
])
def test_reynolds_judge(kept, rigid, verdict):
    m = {"5000_kept": Quantity(*kept), "200000_kept": Quantity(1.0),
         "5000_drift_Re0.1": Quantity(0.2, 0.01), "5000_drift_Re0.001": Quantity(0.2, 0.01),
         "200000_drift_Re0.1": Quantity(*rigid), "200000_drift_Re0.001": Quantity(*rigid),
         "fibres": Quantity(20.0)}
    assert [f.verdict for f in reyn.judge(m)] == [verdict]


def test_retained_share_is_paired_over_the_same_fibres():
    drift = np.array([[[0.2, 0.3, 0.4], [0.0, 0.01, -0.01]],      # Re = 0.1
                      [[0.1, 0.15, 0.2], [0.0, 0.0, 0.0]]])       # Re = 0.001: half left
    ds = xr.Dataset({"fibre_drift": (("Re", "stiffness", "fibre"), drift)},
                    coords={"Re": [0.1, 0.001], "stiffness": [5e3, 2e5]})
    kept = reyn.retained(ds, 5e3)
    assert kept[0] == pytest.approx(0.5)
    assert kept[1] < 0.5 < kept[2]


def test_reynolds_control_runs_a_tiny_sample(thesis_config):
    c = thesis_config
    c[reyn.NAME] = {"Re": [0.1, 0.01], "stiffness": [5e3, 2e5], "n_fibres": 4,
                    "t_end": 101.0}
    c["ensembles"]["save_interval"] = 1.0
    cfg, case = reyn.control_config(c, 0.01, 5e3)
    assert cfg["rod_chain"]["Re"] == 0.01 and c["rod_chain"]["Re"] == 0.1
    assert cfg["ensembles"]["n_fibres"] == 4 and case.stiffness == 5e3
    ds = reyn.compute(c)
    assert ds.orbit_drift.shape == (2, 2, 2) and ds.sizes["fibre"] == 2
    assert np.all(np.isfinite(ds.orbit_drift.sel(estimate="mean").values))
    assert len(fc.findings(reyn, ds)) == 1


@pytest.mark.parametrize("upper, lower, limit, verdict", [
    ((0.2, 0.05), (0.2, 0.05), 1.0, "holds"),
    ((2.0, 0.05), (2.0, 0.05), 1.0, "does not hold"),
    ((0.95, 0.05), (0.95, 0.05), 1.0, "undecided"),
    ((np.nan, 0.05), (np.nan, 0.05), 1.0, "undecided"),
    ((0.2, 0.05), (0.2, 0.05), 0.0, "undecided"),
])
def test_tangent_against_sine_judge(upper, lower, limit, verdict):
    from fibrepro.figures import fig_4_11_tangent as tangent

    assert tangent.captures(Quantity(*upper), Quantity(*lower), limit) == verdict


def test_the_page_quotes_the_orbit_classes_of_an_isotropic_sample():
    """book/fig_drift_orientation.md: with the chain's a_e at Nr = 30, "2.6" % of an
    isotropic sample has C0 < 0.05 and "88" % C0 > 0.2 (400 000 seeded directions, Monte
    Carlo error about 0.03 and 0.05 points), so "26" fibres ("13" mirror pairs) of a
    1000-fibre ensemble are in the small class."""
    from fibrepro.jeffery import orbit_constant
    from fibrepro.rodchain.rigid_limit import chain_effective_aspect_ratio
    from fibrepro.sampling import isotropic_orientations
    from tests.conftest import ROOT
    from tests.test_prose_numbers import matches, numbers

    p = isotropic_orientations(400_000, np.random.default_rng(1))
    C0 = orbit_constant(p, float(chain_effective_aspect_ratio(30)))
    low, high = float(np.mean(C0 < orient.C_LOW)), float(np.mean(C0 > orient.C_HIGH))
    on_page = numbers((ROOT / "book" / "fig_drift_orientation.md").read_text(encoding="utf-8"))
    for printed, value in (("2.6", 100 * low), ("88", 100 * high), ("26", 1000 * low),
                           ("13", 500 * low)):
        assert printed in on_page and matches(printed, value), (printed, value)
