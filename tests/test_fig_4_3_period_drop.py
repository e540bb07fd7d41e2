"""Fig. 4.3's period-drop headline on synthetic runs of known periods."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from fibrepro.figures import fig_4_3


def _orbit(t: np.ndarray, period: float) -> np.ndarray:
    """A unit vector turning in the x1-x3 plane with the given period (p2 = 0)."""
    w = 2 * np.pi / period
    return np.stack([np.cos(w * t), np.zeros_like(t), np.sin(w * t)], axis=-1)


def _runs(periods: dict[str, list[float]], fixed: list[float]) -> xr.Dataset:
    t = np.linspace(0.0, 1000.0, 20001)
    stiffness = [2e5, 1e4, 5e3]
    p = np.array([[_orbit(t, T) for T in periods[v]] for v in periods])
    return xr.Dataset(
        {"p_end_to_end": (("variant", "stiffness", "time", "xyz"), p),
         "p_end_to_end_twist_fixed": (("stiffness", "time", "xyz"),
                                      np.array([_orbit(t, T) for T in fixed]))},
        coords={"variant": list(periods), "stiffness": stiffness, "time": t},
        attrs={"period_chain": 267.0, "period_eq_2_8": 127.0})


def test_first_period_of_a_cosine():
    t = np.linspace(0.0, 500.0, 50001)
    assert fig_4_3.first_period(t, _orbit(t, 123.0)) == pytest.approx(123.0, rel=1e-4)
    assert np.isnan(fig_4_3.first_period(t[:100], _orbit(t[:100], 123.0)))


def test_twist_share_is_the_fraction_of_the_drop_the_ablation_removes():
    # rigid 260; thesis variant 130 at both; the twist-only run recovers 234 and 195:
    # shares (234 - 130) / (260 - 130) = 0.8 and (195 - 130) / 130 = 0.5
    ds = _runs({"thesis": [260.0, 130.0, 130.0], "corrected": [260.0, 234.0, 195.0]},
               fixed=[260.0, 234.0, 195.0])
    d = fig_4_3.period_drop(ds)
    assert d["rigid"] == pytest.approx(260.0, rel=1e-4)
    assert d["twist_share"][1e4] == pytest.approx(0.8, abs=2e-3)
    assert d["twist_share"][5e3] == pytest.approx(0.5, abs=2e-3)
    text = fig_4_3.headline(ds)
    assert "less than half" in text  # 0.5 is not most
    ds2 = _runs({"thesis": [260.0, 130.0, 130.0], "corrected": [260.0, 234.0, 234.0]},
                fixed=[260.0, 234.0, 234.0])
    assert "Most of the period drop" in fig_4_3.headline(ds2)


def test_the_refined_runs_give_each_number_its_numerical_error():
    """Periods 260/200/150 at the figure's step and 260/210/150 at half of it (thesis
    variant): first order, so the error of the 1e4 period is 2 x 10 = 20, and the
    shortening 1e4 -> 5e3, 1 - 150/200 = 0.25, carries 150 x 20 / 200^2 = 0.075."""
    ds = _runs({"thesis": [260.0, 200.0, 150.0]}, fixed=[260.0, 200.0, 150.0])
    t = ds["time"].values
    refined = np.array([[_orbit(t, T) for T in (260.0, 210.0, 150.0)]])
    ds["p_end_to_end_refined"] = (("variant", "stiffness", "time", "xyz"), refined)
    ds["refinement_ratio"] = ("variant", [2.0])
    ds["p0"] = ("xyz", _orbit(t[:1], 260.0)[0])
    ds["p_jeffery_eq_2_8"] = (("time", "xyz"), _orbit(t, 127.0))
    ds["p_jeffery_chain"] = (("time", "xyz"), _orbit(t, 267.0))
    ds.attrs.update(aspect_ratio=30, ae_chain=42.4)
    m = fig_4_3.measure(ds)
    assert m["thesis/first_period_10000"].num == pytest.approx(20.0, rel=1e-3)
    assert m["thesis/first_period_5000"].num == pytest.approx(0.0, abs=0.05)
    period = next(f for f in fig_4_3.judge(m) if "period that decreases" in f.claim)
    # the smallest shortening is 2e5 -> 1e4: 1 - 200/260, its error 20 / 260
    assert period.estimate.value == pytest.approx(1 - 200 / 260, rel=1e-3)
    assert period.estimate.num == pytest.approx(20.0 / 260.0, rel=1e-2)
    assert period.converged == "no"
    assert "210.0 instead of 200.0" in fig_4_3.refinement(ds)
