"""The period-vs-stiffness figure's measurement on small, independently known cases."""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.figures import fig_period_vs_stiffness as fig
from fibrepro.figures.single_fibre import downward_crossings
from fibrepro.rodchain.rigid_limit import chain_period


def test_downward_crossings_of_a_cosine():
    t = np.linspace(0.0, 20.0, 2001)
    crossings = downward_crossings(t, np.cos(t))
    np.testing.assert_allclose(crossings, [np.pi / 2, np.pi / 2 + 2 * np.pi,
                                           np.pi / 2 + 4 * np.pi], atol=1e-5)


def _config(Nr: int, start: float, stop: float) -> dict:
    """The thesis variant, ``Nr`` rods, the two stiffnesses ``start`` and ``stop``."""
    return {
        "rod_chain": {"N": 1, "Re": 0.1, "nu": 0.3, "dt": 1e-3, "variants": ["thesis"]},
        fig.NAME: {"Nr": [Nr], "stiffness": {"start": start, "stop": stop, "num": 2},
                   "p0": [0.5, 0.5, 0.5**0.5], "periods": 2.3, "save_interval": 0.05},
    }


def test_step_size_shrinks_only_above_the_reference_stiffness():
    assert fig.step_size(1e-3, 2e3) == 1e-3
    assert fig.step_size(1e-3, 2e5) == 1e-3
    assert fig.step_size(1e-3, 2e7) == pytest.approx(1e-4)


def test_stiff_and_flexible_chains():
    ds = fig.compute(_config(10, 1e2, 1e5))
    flexible, stiff = ds["period"].values[0, 0]
    assert stiff == pytest.approx(chain_period(10), rel=2e-4)  # the derived rigid limit
    assert flexible < 0.99 * stiff
    assert ds["period_rigid_chain"].values[0] == pytest.approx(chain_period(10))


def test_refinement_leaves_a_rigid_chain_in_place_and_marks_only_moving_points():
    ds = fig.compute(_config(4, 1e5, 2e5))
    # the explicit scheme is first order: halving dt moves a rigid period by ~dt
    np.testing.assert_allclose(ds["period_refined"].values, ds["period"].values, rtol=1e-3)
    assert not fig.step_moves(ds).any()
    moved = ds.copy(deep=True)
    moved["period_refined"].values[0, 0, 0] *= 1.0 + 2 * fig.STEP_MOVE
    moved["period_refined"].values[0, 0, 1] = np.nan   # the refined run lost its period
    assert fig.step_moves(moved)[0, 0].tolist() == [True, True]
    moved["period"].values[0, 0, 1] = np.nan           # no period at all: not marked
    assert fig.step_moves(moved)[0, 0].tolist() == [True, False]


def _grid(period, refined, dt):
    """A one-aspect-ratio artifact of the figure with the given periods (by hand)."""
    import xarray as xr

    dims = ("variant", "aspect_ratio", "stiffness")
    shape = (1, 1, len(period))
    return xr.Dataset(
        {"period": (dims, np.reshape(period, shape)),
         "period_refined": (dims, np.reshape(refined, shape)),
         "dt": (dims, np.full(shape, dt)),
         "period_rigid_chain": ("aspect_ratio", [100.0]),
         "buckling_stiffness": ("aspect_ratio", [1e3])},
        coords={"variant": ["thesis"], "aspect_ratio": [10], "stiffness": [1e2, 1e3, 1e4]})


def test_the_numerical_error_is_the_refined_change_times_richardsons_factor():
    # changes from one stiffness to the next: (80 - 50) / 80 = 0.375 and 0.2; refined
    # (80 - 60) / 80 = 0.25 and 0.2. Halved step, first order: num = 2 |difference|.
    m = fig.measure(_grid([50.0, 80.0, 100.0], [60.0, 80.0, 100.0], 1e-3))
    assert m["thesis/smallest_change"][:3] == pytest.approx((0.2, 0.0, 0.0))
    assert m["thesis/largest_change"][:3] == pytest.approx((0.375, 0.0, 2 * 0.125))
    found = {f.claim[:20]: f for f in fig.judge(m)}
    assert found["The period falls as "].converged == "yes"
    assert found["The period is invers"].converged == "no"
    # an adaptive integrator (no step) refined by TOL_REFINE: num = |d| / (1 - 1/10)
    m = fig.measure(_grid([50.0, 80.0, 100.0], [60.0, 80.0, 100.0], np.nan))
    assert m["thesis/largest_change"].num == pytest.approx(0.125 / 0.9)
    # a refined run without a period leaves the error unknown: not converged
    m = fig.measure(_grid([50.0, 80.0, 100.0], [np.nan, np.nan, np.nan], 1e-3))
    assert np.isnan(m["thesis/largest_change"].num)
    assert "refinement" in fig.refinement(_grid([50.0, 80.0, 100.0],
                                                [60.0, 80.0, 100.0], 1e-3)).lower()
