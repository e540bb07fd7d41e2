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
