"""Initial-orientation samplers (thesis Sec. 4.4.2.2, App. B 2.2) and the mirror pairs.

Measured with the seeds below (recorded in book/errata_ensembles.md):

* the exact grid expectation of the listing's accept-reject sampler
  (:func:`grid_orientation_tensor2`) has ``a11 - 1/3 = +1.67e-4``,
  ``a22 - 1/3 = -1.67e-4``, ``a33 - 1/3 = -1.4e-7`` on the listing's 2000 x 2000 grid,
  and ``+1.75e-2, -1.59e-2, -1.5e-3`` on a 20 x 20 grid; the leading terms are
  ``+-1/(3 N_phi) + h^2/36`` and ``-h^2/18`` (``h = pi/(N_theta - 1)``), so the bias is
  first order in ``1/N_phi`` (the duplicated column phi = 2 pi) and second order in ``h``;
* averaged over 200 seeds on the 20 x 20 grid the sampled ``a2`` agrees with that grid
  expectation (max |z| 2.2 with the listing's test, 1.0 with the text's) and differs from
  ``delta/3`` in ``a11`` and ``a22`` by ``+0.0170, -0.0141`` (z = +11.4, -10.1; listing)
  and ``+0.0175, -0.0162`` (z = +30, -28; text: more nodes are kept, and a sample that
  keeps most nodes of a finite grid varies less than an independent one).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from fibrepro.jeffery import unit_vector
from fibrepro.orientation import orientation_tensor2, standard_error2
from fibrepro.sampling import (
    MIRROR,
    accept_reject_orientations,
    choose_fibres,
    grid_nodes,
    grid_orientation_tensor2,
    isotropic_orientations,
    mirror_angles,
    mirror_image,
    mirror_pairs,
)
from fibrepro.shapes import rotation_matrix
from tests.conftest import THIRD, UPPER


def grid_a2(n_theta: int, n_phi: int, seed: int, **kw) -> np.ndarray:
    """a2 of one accept-reject sample."""
    th, ph = accept_reject_orientations(n_theta, n_phi, np.random.default_rng(seed), **kw)
    return orientation_tensor2(unit_vector(th, ph))


def leading_bias(n_theta: int, n_phi: int) -> np.ndarray:
    """Leading-order diagonal bias of the isotropic grid distribution (module notes)."""
    h = np.pi / (n_theta - 1)
    return np.array([1.0 / (3 * n_phi) + h**2 / 36, -1.0 / (3 * n_phi) + h**2 / 36,
                     -(h**2) / 18])


# ----------------------------------------------------------------- exact isotropic sampler


def test_isotropic_second_moments_within_five_sigma():
    n = 200_000
    p = isotropic_orientations(n, np.random.default_rng(20240601))
    assert p.shape == (n, 3)
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), 1.0, atol=1e-14)
    a = orientation_tensor2(p)
    se = standard_error2(p)
    # exact standard deviations: var(p1^2) = 1/5 - 1/9 = 4/45, var(p1 p2) = 1/15
    exact_se = np.where(np.eye(3) == 1, np.sqrt(4 / 45), np.sqrt(1 / 15)) / np.sqrt(n)
    np.testing.assert_allclose(se, exact_se, rtol=0.02)
    z = (a - THIRD) / se
    assert np.abs(z).max() < 5.0, z


def test_isotropic_angles_are_uniform_ks():
    p = isotropic_orientations(50_000, np.random.default_rng(7))
    cos_theta = p[:, 2]
    phi = np.mod(np.arctan2(p[:, 1], p[:, 0]), 2 * np.pi)
    assert stats.kstest(cos_theta, stats.uniform(loc=-1, scale=2).cdf).pvalue > 1e-3
    assert stats.kstest(phi, stats.uniform(loc=0, scale=2 * np.pi).cdf).pvalue > 1e-3
    # and the octants are equally populated (chi-square, 7 degrees of freedom)
    octant = (p[:, 0] > 0) * 4 + (p[:, 1] > 0) * 2 + (p[:, 2] > 0)
    counts = np.bincount(octant, minlength=8)
    assert stats.chisquare(counts).pvalue > 1e-3


def test_same_seed_same_sample():
    for sampler in (lambda r: isotropic_orientations(100, r),
                    lambda r: np.stack(accept_reject_orientations(30, 40, r)),
                    lambda r: np.stack(accept_reject_orientations(30, 40, r,
                                                                  normalisation="text"))):
        a = sampler(np.random.default_rng(3))
        b = sampler(np.random.default_rng(3))
        c = sampler(np.random.default_rng(4))
        np.testing.assert_array_equal(a, b)
        assert a.shape != c.shape or not np.array_equal(a, c)
    th, ph = accept_reject_orientations(50, 50, np.random.default_rng(0))
    s1 = choose_fibres(th, ph, 100, np.random.default_rng(9))
    s2 = choose_fibres(th, ph, 100, np.random.default_rng(9))
    np.testing.assert_array_equal(s1, s2)


# ------------------------------------------------------------ accept-reject grid sampler


def test_grid_nodes_quirks():
    theta, phi = grid_nodes(5, 9)
    assert theta.shape == phi.shape == (5, 9)
    assert theta[0, 0] == 0.0 and theta[-1, 0] == np.pi  # pole rows
    assert phi[0, 0] == 0.0 and phi[0, -1] == 2 * np.pi  # duplicated column
    p = unit_vector(theta, phi)
    np.testing.assert_allclose(p[:, 0], p[:, -1], atol=1e-15)  # same directions
    np.testing.assert_allclose(p[0], np.tile([0, 0, 1.0], (9, 1)), atol=1e-15)


def test_accepted_nodes_lie_on_the_grid_and_avoid_the_poles():
    n_theta, n_phi = 200, 300
    th, ph = accept_reject_orientations(n_theta, n_phi, np.random.default_rng(11))
    i = th / np.pi * (n_theta - 1)
    j = ph / (2 * np.pi) * (n_phi - 1)
    np.testing.assert_allclose(i, np.round(i), atol=1e-9)
    np.testing.assert_allclose(j, np.round(j), atol=1e-9)
    assert th.min() > 0 and th.max() < np.pi  # weight sin(theta) = 0 (or 1e-16) on the poles
    # the size is random, about N_theta N_phi / pi for the listing's test
    assert abs(th.size - n_theta * n_phi / np.pi) < 5 * np.sqrt(n_theta * n_phi / np.pi)
    # both copies of the meridian phi = 0 = 2 pi are sampled: twice the share of any other
    share = np.mean((j < 0.5) | (j > n_phi - 1.5))
    assert abs(share - 2 / n_phi) < 0.3 * 2 / n_phi


def test_grid_tensor_bias_leading_terms_and_vanishing():
    sizes = [20, 40, 80, 160, 320]
    bias = []
    for n in sizes:
        g = grid_orientation_tensor2(n, n)
        off = g - np.diag(np.diag(g))
        assert np.abs(off).max() < 1e-15  # off-diagonals unbiased by the grid's symmetry
        d = np.diag(g) - 1 / 3
        np.testing.assert_allclose(d, leading_bias(n, n), rtol=0.02)
        bias.append(d)
    bias = np.abs(np.array(bias))
    slope = np.polyfit(np.log(sizes), np.log(bias), 1)[0]
    np.testing.assert_allclose(slope[:2], -1.0, atol=0.02)  # a11, a22: first order, 1/N_phi
    np.testing.assert_allclose(slope[2], -2.0, atol=0.05)  # a33: second order, h^2


def test_grid_tensor_bias_on_the_listing_grid():
    g = grid_orientation_tensor2(2000, 2000)
    d = np.diag(g) - 1 / 3
    np.testing.assert_allclose(d, [1.667e-4, -1.666e-4, -1.372e-7], rtol=2e-3)
    # the phi column is removed by a grid that drops the duplicate: a11 = a22 exactly then
    def no_duplicate(theta, phi):
        return np.where(phi == 2 * np.pi, 0.0, 1 / (4 * np.pi))
    g2 = grid_orientation_tensor2(2000, 2001, no_duplicate)
    assert abs(g2[0, 0] - g2[1, 1]) < 1e-12


@pytest.mark.parametrize("normalisation", ["listing", "text"])
def test_sampled_a2_follows_the_grid_and_is_biased(normalisation):
    n, seeds = 20, 200
    a2 = np.array([grid_a2(n, n, seed, normalisation=normalisation) for seed in range(seeds)])
    mean = a2.mean(axis=0)
    se = a2.std(axis=0, ddof=1) / np.sqrt(seeds)
    g = grid_orientation_tensor2(n, n)
    z_grid = ((mean - g) / se)[UPPER]
    assert np.abs(z_grid).max() < 4.0, z_grid
    z_true = np.diag((mean - THIRD) / se)
    assert z_true[0] > 5.0 and z_true[1] < -5.0, z_true


def test_text_normalisation_keeps_more_nodes():
    n_theta = n_phi = 100
    eps = 1e-2
    k_listing = accept_reject_orientations(n_theta, n_phi, np.random.default_rng(1))[0].size
    k_text = accept_reject_orientations(n_theta, n_phi, np.random.default_rng(1),
                                        normalisation="text", epsilon=eps)[0].size
    w = np.sin(grid_nodes(n_theta, n_phi)[0]).sum()
    assert abs(k_text - w / (1 + eps)) < 5 * np.sqrt(w)
    assert abs(k_listing - w / 2) < 5 * np.sqrt(w)


def test_non_uniform_distribution():
    """A distribution concentrated near x3 is sampled with its grid weights."""
    def psi(theta, phi):
        return np.cos(theta) ** 2
    n, seeds = 30, 50
    a2 = np.mean([grid_a2(n, n, s, distribution=psi) for s in range(seeds)], axis=0)
    g = grid_orientation_tensor2(n, n, psi)
    assert g[2, 2] > 0.55  # continuous value 3/5
    np.testing.assert_allclose(a2, g, atol=0.01)


def test_choose_fibres_is_a_subset_without_replacement():
    th, ph = accept_reject_orientations(40, 40, np.random.default_rng(5))
    sub_th, sub_ph = choose_fibres(th, ph, 100, np.random.default_rng(6))
    assert sub_th.shape == sub_ph.shape == (100,)
    nodes = set(zip(th.tolist(), ph.tolist(), strict=True))
    picked = list(zip(sub_th.tolist(), sub_ph.tolist(), strict=True))
    assert set(picked) <= nodes
    assert len(set(picked)) == 100  # grid nodes are distinct, so no node twice


# ------------------------------------------------------------------------ mirror pairs


def test_mirror_pairs_layout_and_exact_symmetry():
    p = isotropic_orientations(51, np.random.default_rng(2))
    q = mirror_pairs(p)
    assert q.shape == (102, 3)
    np.testing.assert_array_equal(q[:51], p)
    np.testing.assert_array_equal(q[51:], p @ MIRROR)
    a = orientation_tensor2(q, paired=True)
    assert a[0, 1] == a[1, 0] == a[1, 2] == a[2, 1] == 0.0
    np.testing.assert_allclose(a, orientation_tensor2(q), atol=1e-15)
    # leading axes (frames) are kept
    frames = np.stack([p, p[::-1]])
    assert mirror_pairs(frames).shape == (2, 102, 3)
    np.testing.assert_array_equal(mirror_image(frames), frames * [1, -1, 1])


def test_mirror_angles_give_the_mirrored_frame():
    rng = np.random.default_rng(8)
    theta = np.arccos(1 - 2 * rng.random(20))
    phi, beta = 2 * np.pi * rng.random((2, 20))
    Q = rotation_matrix(theta, phi, beta)
    D = np.diag([1.0, -1.0, 1.0])
    Qm = rotation_matrix(*mirror_angles(theta, phi, beta))
    np.testing.assert_array_equal(Qm, D @ Q @ MIRROR)  # bit for bit unwrapped
    th_w, ph_w, be_w = mirror_angles(theta, phi, beta, wrap=True)
    assert np.all((ph_w >= 0) & (ph_w < 2 * np.pi) & (be_w >= 0) & (be_w < 2 * np.pi))
    np.testing.assert_allclose(rotation_matrix(th_w, ph_w, be_w), D @ Q @ MIRROR, atol=1e-14)
    np.testing.assert_allclose(Qm[:, 0], mirror_image(Q[:, 0]), atol=0)


# ----------------------------------------------------------------------------- errors


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: isotropic_orientations(0, np.random.default_rng()), "n must"),
        (lambda: isotropic_orientations(5, 42), "rng"),
        (lambda: accept_reject_orientations(1, 10, np.random.default_rng()), "n_theta"),
        (lambda: accept_reject_orientations(10, 1, np.random.default_rng()), "n_phi"),
        (lambda: accept_reject_orientations(10, 2.5, np.random.default_rng()), "n_phi"),
        (lambda: accept_reject_orientations(10, 10, np.random.default_rng(),
                                            lambda t, f: -np.ones_like(t)), "non-negative"),
        (lambda: accept_reject_orientations(10, 10, np.random.default_rng(),
                                            lambda t, f: np.full_like(t, np.nan)), "finite"),
        (lambda: accept_reject_orientations(10, 10, np.random.default_rng(),
                                            normalisation="other"), "normalisation"),
        (lambda: accept_reject_orientations(10, 10, np.random.default_rng(),
                                            normalisation="text", epsilon=0.0), "epsilon"),
        (lambda: grid_orientation_tensor2(10, 10, lambda t, f: np.ones((2, 2))), "broadcast"),
        (lambda: choose_fibres(np.zeros(3), np.zeros(3), 4, np.random.default_rng()),
         "n_fibres"),
        (lambda: choose_fibres(np.zeros(3), np.zeros(2), 1, np.random.default_rng()), "theta"),
        (lambda: mirror_pairs(np.zeros((0, 3))), "n >= 1"),
        (lambda: mirror_pairs(np.zeros((4, 2))), "shape"),
        (lambda: mirror_image([np.inf, 0, 0]), "finite"),
        (lambda: mirror_angles(0.0, np.nan, 0.0), "finite"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()
