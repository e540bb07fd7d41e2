"""Sample orientation tensors (thesis Eqs. 2.6, 3.3) and their Monte Carlo standard errors.

Measured (fixed seeds below): the 2-sigma intervals ``a_ij +- 2 SE`` of 200 isotropic
samples of 30 fibres contain ``delta_ij/3`` for 93.3 % of the 1200 component-intervals
(plain estimator; 94.2 % over 5000 seeds, against 95.4 % for a known sigma: the SE of 30
fibres is itself uncertain), and for 93.1 % of the 800 diagonal and ``a13`` intervals of
200 mirror-paired samples (15 pairs) with the paired standard error.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from fibrepro.orientation import (
    orientation_tensor2,
    orientation_tensor4,
    pair_means,
    standard_error2,
)
from fibrepro.sampling import isotropic_orientations, mirror_pairs
from tests.conftest import THIRD, UPPER

D = np.eye(3)
ISO4 = (np.einsum("ij,kl->ijkl", D, D) + np.einsum("ik,jl->ijkl", D, D)
        + np.einsum("il,jk->ijkl", D, D)) / 15.0


def sample(n: int, seed: int) -> np.ndarray:
    return isotropic_orientations(n, np.random.default_rng(seed))


def coverage(estimates: np.ndarray, errors: np.ndarray, exact: np.ndarray) -> float:
    return float(np.mean(np.abs(estimates - exact) <= 2.0 * errors))


def test_trace_symmetry_and_contraction():
    p = sample(37, 0)
    a2 = orientation_tensor2(p)
    a4 = orientation_tensor4(p)
    assert a2.shape == (3, 3) and a4.shape == (3, 3, 3, 3)
    assert abs(np.trace(a2) - 1.0) < 1e-14
    np.testing.assert_allclose(a2, a2.T, atol=0)
    np.testing.assert_allclose(np.einsum("ijkk->ij", a4), a2, atol=1e-15)
    for perm in itertools.permutations(range(4)):
        np.testing.assert_allclose(np.transpose(a4, perm), a4, atol=1e-16)
    assert np.all(np.linalg.eigvalsh(a2) >= -1e-15)


def test_vectorised_over_frames():
    frames = np.stack([sample(20, s) for s in range(4)]).reshape(2, 2, 20, 3)
    a2 = orientation_tensor2(frames)
    a4 = orientation_tensor4(frames)
    se = standard_error2(frames)
    assert a2.shape == (2, 2, 3, 3) and a4.shape == (2, 2, 3, 3, 3, 3)
    for i, j in itertools.product(range(2), range(2)):
        np.testing.assert_allclose(a2[i, j], orientation_tensor2(frames[i, j]), atol=1e-16)
        np.testing.assert_allclose(a4[i, j], orientation_tensor4(frames[i, j]), atol=1e-16)
        np.testing.assert_allclose(se[i, j], standard_error2(frames[i, j]), atol=1e-16)


def test_integer_weights_repeat_fibres():
    p = sample(6, 3)
    w = np.array([1, 2, 0, 3, 1, 1])
    repeated = np.repeat(p, w, axis=0)
    np.testing.assert_allclose(orientation_tensor2(p, w), orientation_tensor2(repeated),
                               atol=1e-15)
    np.testing.assert_allclose(orientation_tensor4(p, w), orientation_tensor4(repeated),
                               atol=1e-15)
    # frame-wise weights broadcast
    frames = np.stack([p, p[::-1]])
    a = orientation_tensor2(frames, np.stack([w, w[::-1]]))
    np.testing.assert_allclose(a[1], a[0], atol=1e-15)


def test_isotropic_limits():
    n = 100_000
    p = sample(n, 12)
    a2 = orientation_tensor2(p)
    se = standard_error2(p)
    assert np.abs((a2 - THIRD) / se).max() < 5.0
    # var(p_i p_j p_k p_l) <= E[p1^8] = 1/9, so the SE of a4 is below 1/(3 sqrt(n))
    assert np.abs(orientation_tensor4(p) - ISO4).max() < 5.0 / (3.0 * np.sqrt(n))


def test_standard_error_coverage_over_seeds():
    n, seeds = 30, 200
    samples = np.stack([sample(n, 1000 + s) for s in range(seeds)])
    a2 = orientation_tensor2(samples)
    se = standard_error2(samples)
    cov = coverage(a2[:, UPPER[0], UPPER[1]], se[:, UPPER[0], UPPER[1]], THIRD[UPPER])
    assert 0.90 <= cov <= 0.99, cov
    # the SE matches the empirical spread of the estimates over the seeds
    spread = a2.std(axis=0, ddof=1)
    np.testing.assert_allclose(se.mean(axis=0), spread, rtol=0.15)


def test_mirror_estimator():
    half, seeds = 15, 200
    plain = np.stack([sample(2 * half, 5000 + s) for s in range(seeds)])
    mirrored = mirror_pairs(np.stack([sample(half, 5000 + s) for s in range(seeds)]))
    a_m = orientation_tensor2(mirrored, paired=True)
    se_m = standard_error2(mirrored, paired=True)
    se_p = standard_error2(plain)
    for i, j in ((0, 1), (1, 2)):
        assert np.all(a_m[:, i, j] == 0.0) and np.all(se_m[:, i, j] == 0.0)
        assert np.all(se_p[:, i, j] > 0.0)  # the plain estimator of the same size has error
    # diagonal: pair means are the originals, so the paired SE is that of the n/2 originals,
    # sqrt(2) more than the naive (independent) formula applied to the mirrored sample
    originals = mirrored[:, :half]
    np.testing.assert_allclose(np.diagonal(se_m, axis1=1, axis2=2),
                               np.diagonal(standard_error2(originals), axis1=1, axis2=2),
                               rtol=1e-12)
    naive = standard_error2(mirrored)
    ratio = np.diagonal(se_m, axis1=1, axis2=2) / np.diagonal(naive, axis1=1, axis2=2)
    np.testing.assert_allclose(ratio, np.sqrt((2 * half - 1) / (half - 1)), rtol=1e-12)
    # coverage of the paired intervals for the components that vary (11, 22, 33, 13)
    comps = ([0, 1, 2, 0], [0, 1, 2, 2])
    cov = coverage(a_m[:, comps[0], comps[1]], se_m[:, comps[0], comps[1]], THIRD[comps])
    assert 0.90 <= cov <= 0.99, cov
    # a4 components odd in x2 vanish exactly when summed pair by pair
    a4 = orientation_tensor4(mirrored, paired=True)
    odd = np.array([[[[(i == 1) + (j == 1) + (k == 1) + (m == 1) for m in range(3)]
                      for k in range(3)] for j in range(3)] for i in range(3)]) % 2 == 1
    assert np.all(a4[:, odd] == 0.0)
    np.testing.assert_allclose(a4, orientation_tensor4(mirrored), atol=1e-15)


def test_pair_means_layout():
    f = np.arange(8.0).reshape(4, 2)
    np.testing.assert_array_equal(pair_means(f, axis=0), [[2, 3], [4, 5]])


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: orientation_tensor2(np.zeros((0, 3))), "empty"),
        (lambda: orientation_tensor2(np.ones(3)), "shape"),
        (lambda: orientation_tensor2(np.ones((2, 2))), "shape"),
        (lambda: orientation_tensor2([[1.0, 1.0, 0.0]]), "unit"),
        (lambda: orientation_tensor2([[np.nan, 0.0, 0.0]]), "finite"),
        (lambda: orientation_tensor2([[1.0, 0, 0]], weights=[-1.0]), "non-negative"),
        (lambda: orientation_tensor2([[1.0, 0, 0]], weights=[0.0]), "positive sum"),
        (lambda: orientation_tensor2([[1.0, 0, 0]], weights=[1.0, 2.0]), "broadcast"),
        (lambda: orientation_tensor2([[1.0, 0, 0]] * 2, weights=[1, 1], paired=True),
         "weights"),
        (lambda: orientation_tensor4(np.zeros((0, 3))), "empty"),
        (lambda: standard_error2([[1.0, 0, 0]]), "at least 2"),
        (lambda: standard_error2([[1.0, 0, 0]] * 3, paired=True), "even"),
        (lambda: standard_error2([[1.0, 0, 0]] * 2, paired=True), "at least 2"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()
