"""The half-sample comparison of a closure with a sample's own noise
(:mod:`fibrepro.orientation_models.closure_test`), on Jeffery's exact fibres.

Jeffery's equation maps an isotropic sample to an angular central Gaussian, for which the
exact closure is exact (Montgomery-Smith et al. 2011) and the hybrid closure is not: the
calibration behind ``fig_tensor_models.HALF_RATIO``.
"""

import numpy as np
import pytest

import fibrepro.figures.fig_tensor_models as fig
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import exact_orientation
from fibrepro.orientation_models.closure_test import half_sample_errors, half_sample_moments
from fibrepro.rodchain.rigid_limit import chain_shape_factor
from fibrepro.sampling import isotropic_orientations, mirror_pairs

T = np.linspace(0.0, 300.0, 301)


def _jeffery_fibres(n: int, seed: int = 5) -> np.ndarray:
    p0 = mirror_pairs(isotropic_orientations(n // 2, np.random.default_rng(seed)))
    return exact_orientation(p0, T, simple_shear_gradient(1.0), float(chain_shape_factor(30)))


def _ratio(p: np.ndarray, name: str) -> float:
    closure_error, twin_error = half_sample_errors(*half_sample_moments(p, True), name)
    return float(closure_error.mean() / twin_error.mean())


@pytest.mark.parametrize("n", [40, 1000])
def test_exact_closure_within_the_noise_hybrid_not(n):
    p = _jeffery_fibres(n)
    exact, orf, hybrid = (_ratio(p, c) for c in ("exact", "orf", "hybrid"))
    assert 1.0 < exact < 1.25 < fig.HALF_RATIO
    assert orf > exact
    assert hybrid > 1.75 > fig.HALF_RATIO


def test_a_systematic_closure_error_grows_against_the_noise():
    """The hybrid closure's error is systematic: its ratio rises with the sample size,
    while the exact closure's does not."""
    small, large = _jeffery_fibres(40), _jeffery_fibres(1000)
    assert _ratio(large, "hybrid") > _ratio(small, "hybrid") + 0.5
    assert _ratio(large, "exact") < _ratio(small, "exact") + 0.05


def test_identical_halves_have_no_twin_error():
    p = _jeffery_fibres(40)[:5]
    units = p.shape[1] // 2                                    # 20 mirror pairs
    first = np.concatenate([p[:, : units // 2], p[:, units: units + units // 2]], axis=1)
    doubled = np.concatenate([first[:, :10], first[:, :10], first[:, 10:], first[:, 10:]],
                             axis=1)
    a2, a4 = half_sample_moments(doubled, True)
    np.testing.assert_allclose(a2[0], a2[1], atol=1e-15)
    _, twin = half_sample_errors(a2, a4, "exact")
    assert twin.max() < 1e-15


def test_bad_samples_are_refused():
    with pytest.raises(ValueError, match="shape"):
        half_sample_moments(np.zeros((3, 4)), False)
    with pytest.raises(ValueError, match="at least 2"):
        half_sample_moments(np.ones((2, 1, 3)) / np.sqrt(3), False)
