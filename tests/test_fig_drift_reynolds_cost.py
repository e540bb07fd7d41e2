"""The drift-Reynolds page's cost sentence reads the runs' solver counts.

``_generated/fig_drift_reynolds_cost.md`` states how many more right-hand sides a run
needs at the smallest Re than at the largest; on a hand-made artifact with known counts
it must print those ratios, whatever order the Re coordinate is stored in.
"""

from __future__ import annotations

import pytest
import xarray as xr

from fibrepro.figures.fig_drift_reynolds import cost, rhs_growth


def _artifact(Re: list[float]) -> xr.Dataset:
    rhs = {0.1: [1000.0, 400.0], 0.01: [1010.0, 401.0], 0.001: [1060.0, 398.0]}
    return xr.Dataset(
        {"total_rhs": (("Re", "stiffness"), [rhs[r] for r in Re]),
         "fibre_drift": (("Re", "stiffness", "fibre"), [[[0.0] * 3] * 2] * len(Re))},
        coords={"Re": Re, "stiffness": [5e3, 2e5], "fibre": [0, 1, 2]},
        attrs={"t_end": 120.0})


@pytest.mark.parametrize("Re", [[0.1, 0.01, 0.001], [0.001, 0.1, 0.01]])
def test_growth_is_smallest_re_over_largest(Re):
    ds = _artifact(Re)
    assert rhs_growth(ds) == pytest.approx({5e3: 0.06, 2e5: -0.005})
    assert cost(ds) == ("Right-hand sides per run from Re = 0.1 to 0.001: +6.0 % at "
                        "E/(eta gamma_dot) = 5000, -0.5 % at E/(eta gamma_dot) = 200000 "
                        "(3 fibres per run over 120 flow units).\n")
