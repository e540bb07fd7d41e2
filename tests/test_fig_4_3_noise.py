"""The noise measure of Fig. 4.3's curves on synthetic runs: smooth orbits, added noise."""

from __future__ import annotations

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
from fibrepro.figures import fig_4_3_noise as fig


def _runs(noise: dict[float, float]) -> xr.Dataset:
    t = np.arange(0.0, 400.0 + 1e-9, 0.1)
    rng = np.random.default_rng(7)
    rows = []
    for sigma in noise.values():
        w = 2 * np.pi / 130.0
        # a fast flip every half period, as Jeffery's orbits at a large aspect ratio
        ang = w * t + 0.9 * np.sin(2 * w * t)
        p = np.stack([np.cos(ang), np.zeros_like(t), np.sin(ang)], axis=-1)
        p[t > 200] += sigma * rng.normal(size=p[t > 200].shape)   # noise on half the run
        rows.append(p)
    return xr.Dataset({"p_end_to_end": (("variant", "stiffness", "time", "xyz"),
                                        np.array([rows]))},
                      coords={"variant": ["thesis"], "stiffness": list(noise), "time": t})


def test_noise_on_half_the_run_is_found_and_smooth_curves_are_not_noisy():
    ds = fig.derive(_runs({2e5: 0.0, 1e4: 0.01, 5e3: 0.0}))
    share = ds.noise_share.sel(variant="thesis").values
    assert share[0] < 0.05 and share[2] < 0.05      # smooth: below the floor everywhere
    assert 0.45 < share[1] <= 0.55                   # the noisy half
    assert fc.findings(fig, ds)[0].verdict == "holds"
    quiet = fig.derive(_runs({2e5: 0.0, 1e4: 1e-5, 5e3: 0.0}))
    assert fc.findings(fig, quiet)[0].verdict == "does not hold"
