"""Ensemble statistics on synthetic ensembles, against independent repetitions."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from fibrepro.ensemble.statistics import (
    group_indices,
    orientation_moments,
    part_stiffness,
    waviness_mean,
)
from fibrepro.sampling import MIRROR, isotropic_orientations

MATERIALS = {"Em": 1.0, "Ef": 100.0, "nu_f": 0.3, "nu_m": 0.35, "Vf": 0.03}


def _ensemble(rng, n, frames=2, paired=False, wavy=0.05):
    """Isotropic directions, random waviness and plane angles; mirror-paired if asked."""
    m = n // 2 if paired else n
    p = np.stack([isotropic_orientations(m, rng) for _ in range(frames)])
    a = wavy * rng.random((frames, m))
    beta = 2 * np.pi * rng.random((frames, m))
    if paired:
        p = np.concatenate([p, p @ MIRROR], axis=1)
        a = np.concatenate([a, a], axis=1)
        beta = np.concatenate([beta, np.where(beta > 0, 2 * np.pi - beta, 0.0)], axis=1)
    return xr.Dataset({"p_end_to_end": (("time", "fibre", "xyz"), p),
                       "A_over_L": (("time", "fibre"), a), "beta": (("time", "fibre"), beta)},
                      attrs={"paired": int(paired)})


def test_group_indices_keep_pairs_together():
    idx = group_indices(12, 3, paired=True)
    assert idx.shape == (3, 4)
    np.testing.assert_array_equal(idx[0], [0, 1, 6, 7])
    assert sorted(idx.ravel().tolist()) == list(range(12))
    with pytest.raises(ValueError, match="divide the 6 independent units"):
        group_indices(12, 4, paired=True)


def test_straight_sample_mean_is_the_advani_tucker_form():
    """Eq. 4.12 on straight fibres equals Eq. 2.118 with the sample's a2, a4 (identity)."""
    ds = _ensemble(np.random.default_rng(1), 200, frames=3, paired=True)
    res = part_stiffness(ds, MATERIALS, 30.0, 10)
    assert res["advani_tucker_gap"] < 1e-13


def test_paired_ensembles_have_no_odd_components_and_honest_errors():
    ds = _ensemble(np.random.default_rng(2), 400, paired=True)
    m = orientation_moments(ds)
    assert np.max(np.abs(m["a2"][..., 0, 1])) < 1e-15
    assert np.max(np.abs(m["a2"][..., 1, 2])) < 1e-15
    assert np.max(m["a2_se"][..., 0, 1]) < 1e-15


def test_jackknife_errors_match_the_spread_of_independent_ensembles():
    """SE of E11, E22, nu12 (straight and wavy) against 200 independent repetitions."""
    rng = np.random.default_rng(3)
    reps = [part_stiffness(_ensemble(rng, 100, frames=1), MATERIALS, 30.0, 10)
            for _ in range(200)]
    for model in ("straight", "wavy"):
        for c in ("E11", "E22", "nu12"):
            values = np.array([r[model][0][c][0] for r in reps])
            errors = np.array([r[model][1][c][0] for r in reps])
            # the spread of 200 values is known to ~5 %; the jackknife is biased a little high
            assert 0.85 < np.median(errors) / values.std(ddof=1) < 1.3, (model, c)


def test_difference_errors_are_smaller_than_either_error():
    ds = _ensemble(np.random.default_rng(4), 200, paired=True, wavy=0.1)
    res = part_stiffness(ds, MATERIALS, 30.0, 10)
    for c in ("E11", "E22"):
        assert np.all(res["difference_se"][c] < 0.5 * res["straight"][1][c])
        assert np.all(res["straight"][0][c] > res["wavy"][0][c])


def test_waviness_mean_and_error():
    rng = np.random.default_rng(5)
    ds = _ensemble(rng, 2000, frames=1, wavy=0.2)
    mean, se = waviness_mean(ds)
    assert abs(mean[0] - 0.1) < 4 * se[0]
    np.testing.assert_allclose(se[0], 0.2 / np.sqrt(12) / np.sqrt(2000), rtol=0.1)
