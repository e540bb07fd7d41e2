"""Fig. 3.2's lag snippet finds a delay it is given.

The page's sentence on panel (a) (``_generated/fig_3_2_lag.md``) states the lag of the
rigid chain behind the chain's own Jeffery solution and the distance left after it. Here
the "chain" is Jeffery's exact solution itself, delayed by a known time: the search must
return that delay, no distance after it, and the delay's own distance before.
"""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import fibrepro.figures.single_fibre as sf
from fibrepro.figures.fig_3_2 import inertial_lag, lag

LAM = 1 - 1 / 10**2
P0 = sf.unit([1.0, 0.0, 0.0])


def _artifact(delays: dict[str, float]) -> xr.Dataset:
    t = np.linspace(0.0, 60.0, 121)
    p = np.stack([sf.jeffery(P0, t - d, LAM) for d in delays.values()])
    return xr.Dataset(
        {"p_a": (("variant", "time_a", "xyz"), p),
         "jeffery_chain_a": (("time_a", "xyz"), sf.jeffery(P0, t, LAM)),
         "lambda_chain": ("panel", [LAM, LAM])},
        coords={"variant": list(delays), "time_a": t, "panel": ["a", "b"]})


def test_a_known_delay_is_found_and_removes_the_gap():
    ds = _artifact({"thesis": 0.05, "corrected": -0.12})
    tau, shifted, unshifted = inertial_lag(ds, "corrected")
    assert tau == pytest.approx(-0.12, abs=1e-9)
    assert shifted < 1e-9 < 1e-2 < unshifted
    text = lag(ds)
    assert "thesis variant: lag 0.050 flow units, largest distance " in text
    assert "corrected variant: lag -0.120 flow units" in text


def test_a_delay_between_grid_points_leaves_a_small_distance():
    tau, shifted, unshifted = inertial_lag(_artifact({"thesis": 0.0305}), "thesis")
    assert tau in (pytest.approx(0.030), pytest.approx(0.031))
    assert shifted < 0.02 * unshifted
