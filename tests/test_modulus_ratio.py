"""The Ef/Em sweep against cases known without it."""

from __future__ import annotations

import copy

import numpy as np
import pytest

import fibrepro.figures.common as fc
from fibrepro.figures import fig_modulus_ratio as fig


def _config(thesis_config, start: float, stop: float) -> dict:
    c = copy.deepcopy(thesis_config)
    c[fig.NAME]["Ef_over_Em"] = {"start": start, "stop": stop, "num": 3}
    return c


def test_matched_phases_feel_neither_waviness_nor_aspect_ratio(thesis_config):
    # Ef = Em and nu_f = nu_m: the composite is the matrix, whatever the fibres' shape
    c = _config(thesis_config, 1.0 + 1e-9, 1.0 + 2e-9)
    c["materials"]["nu_f"] = c["materials"]["nu_m"]
    ds = fig.compute(c)
    np.testing.assert_allclose(ds.waviness_loss.values, 0.0, atol=1e-7)
    np.testing.assert_allclose(ds.aspect_ratio_gain.values, 0.0, atol=1e-7)


def test_sweep_renders_and_judges(thesis_config, tmp_path):
    ds = fig.compute(_config(thesis_config, 2.0, 1e4))
    for var in ds.variables.values():
        assert var.attrs["units"] and var.attrs["long_name"], var.name
    fig.render(ds, [str(tmp_path / "a.png")])
    found = fc.findings(fig, ds)
    assert [f.verdict for f in found] == ["holds", "holds"]
    flat = ds.copy(deep=True)
    flat["waviness_loss"].values[2, 0] = flat["waviness_loss"].values[1, 0]
    assert fc.findings(fig, flat)[0].verdict == "undecided"      # a flat step: no growth
    flat["waviness_loss"].values[2, 0] = 0.0
    assert fc.findings(fig, flat)[0].verdict == "does not hold"
    flat["aspect_ratio_gain"].values[1] = np.nan
    assert fc.findings(fig, flat)[1].verdict == "undecided"


@pytest.mark.parametrize("x, expected", [([1, 2, 4], 1.0), ([1, 1, 2], 0.0),
                                         ([3, 2], -1.0)])
def test_smallest_step(x, expected):
    assert fig.smallest_step(np.asarray(x, dtype=float)) == expected
    assert np.isnan(fig.smallest_step(np.array([1.0, np.nan])))
