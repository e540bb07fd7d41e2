"""Single-fibre figures of the CI build against references that do not use the rod chain.

The rigid rod chain must move as Jeffery's equation with its own shape factor
``lambda = 1 - 1/Nr^2`` (the rigid limit derived in fibrepro.rodchain.rigid_limit from the
drag laws alone). Jeffery's exact solution is recomputed here from the artifact's initial
directions and times, not read from the artifact. Tolerances: particle inertia at
Re = 0.1 makes the chain lag Jeffery's solution by about 0.06 flow units (the lag falls in
proportion to Re, tests/rodchain/test_rigid_limit.py), which moves p by up to 0.065
during a fast flip and by ~1e-2 elsewhere; every bound below sits above the measured
gap and far below what a wrong shape factor gives (Eq. 2.8's cylinder: O(1) within one
period).
"""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.artifacts import read_dataset
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import exact_orientation
from fibrepro.rodchain.rigid_limit import chain_period, chain_shape_factor

pytestmark = pytest.mark.workflow


def _artifact(build, name):
    return read_dataset(build / "results" / name / f"{name}.nc")


def _jeffery(p0, t, Nr):
    return exact_orientation(p0, t, simple_shear_gradient(1.0), chain_shape_factor(Nr))


def test_fig_3_1_orbits_are_the_chains_jeffery_orbits(build):
    """Measured: 1e-2 at most (the lag; the orbit constant itself varies by 0.35 %)."""
    ds = _artifact(build, "fig_3_1")
    t = ds["time"].values
    for v in ds["variant"].values:
        for k in ds["orbit"].values:
            p = ds["p_end_to_end"].sel(variant=v, orbit=k).values
            ref = _jeffery(ds["p0"].values[k], t, ds.attrs["Nr"])
            assert np.max(np.linalg.norm(p - ref, axis=-1)) < 0.03, (v, k)


def test_fig_3_2a_is_jeffery_with_the_chains_shape_factor(build):
    """Measured: 0.065 (during the flips; the chain lags by ~0.06 flow units) and the
    period to 1e-4."""
    ds = _artifact(build, "fig_3_2")
    t = ds["time_a"].values
    ref = _jeffery([1.0, 0.0, 0.0], t, int(ds["Nr"].sel(panel="a")))
    for v in ds["variant"].values:
        p = ds["p_a"].sel(variant=v).values
        assert np.max(np.linalg.norm(p - ref, axis=-1)) < 0.1
        down = np.flatnonzero((p[:-1, 0] > 0) & (p[1:, 0] <= 0))
        assert np.diff(t[down]).mean() == pytest.approx(chain_period(10), rel=2e-3)


def test_fig_3_4_one_rod_spins_like_a_sphere_for_every_N(build):
    """lambda = 0: p(t) is the rigid rotation exp(W t) p0 with period 4 pi; the runs for
    different N are the same to round-off (measured 4e-16)."""
    ds = _artifact(build, "fig_3_4")
    t = ds["time"].values
    p = ds["p_end_to_end"].values  # variant, beads, time, xyz
    assert np.max(np.abs(p - p[:, :1])) < 1e-12
    ref = exact_orientation(p[0, 0, 0], t, simple_shear_gradient(1.0), 0.0)
    assert np.max(np.linalg.norm(p - ref, axis=-1)) < 0.03  # spin-up lag, measured 1.8e-2
    x = p[0, 0, :, 0]
    down = np.flatnonzero((x[:-1] > 0) & (x[1:] <= 0))
    frac = x[down] / (x[down] - x[down + 1])
    crossings = t[down] + frac * (t[down + 1] - t[down])
    assert np.diff(crossings).mean() == pytest.approx(4 * np.pi, rel=1e-4)


def test_fig_4_3_rigid_fibre_is_jeffery_and_fig_4_4_keeps_it_straight(build):
    """Measured: |p - p_Jeffery| = 8e-3 (this start has no flip as fast as p0 = e1's);
    waviness 1e-4."""
    ds = _artifact(build, "fig_4_3")
    rigid = float(ds["stiffness"].max())
    ref = _jeffery(ds["p0"].values, ds["time"].values, ds.attrs["Nr"])
    for v in ds["variant"].values:
        p = ds["p_end_to_end"].sel(variant=v, stiffness=rigid).values
        assert np.max(np.linalg.norm(p - ref, axis=-1)) < 0.05
    waviness = _artifact(build, "fig_4_4")
    assert float(waviness["A_over_L"].sel(stiffness=rigid).max()) < 1e-3
    np.testing.assert_array_equal(waviness["A_over_L"].values, ds["A_over_L"].values)
