"""Orientation averaging: sample mean stiffness (Eq. 4.12) against Advani-Tucker (Eq. 2.118).

Measured with the seeds below (recorded in book/errata_ensembles.md):

* the identity sample mean == Advani-Tucker with the sample's own ``a2``, ``a4`` holds to
  at most 4.4e-16 relative (max entry error over max entry) for 5, 50 and 500 straight
  fibres with random ``beta``; with the printed ``b2 = C12 + C22`` the same comparison is
  off by 87-121 %;
* isotropic ensembles: the RMS (over 20 seeds) Frobenius error of the sample mean against
  the exact isotropic average is 0.117, 0.0355, 0.0108 for Nf = 100, 1000, 10000, a
  log-log slope of -0.52; the CLT standard errors predict it to within 5 % (ratio
  1.03, 1.00, 0.96) and 95.2 % of the 1260 component z-scores are within 2.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from fibrepro.micromechanics import (
    Constituents,
    averaging,
    rotate_voigt,
    tandon_weng_constants,
    tensor_to_voigt,
    transversely_isotropic_compliance,
    transversely_isotropic_stiffness,
    voigt_to_tensor,
    wavy_stiffness,
)
from fibrepro.micromechanics.averaging import (
    advani_tucker_coefficients,
    advani_tucker_stiffness,
    engineering_constants,
    global_stiffness,
    listing_accumulated_means,
    sample_mean_stiffness,
)
from fibrepro.orientation import orientation_tensor2, orientation_tensor4
from fibrepro.sampling import isotropic_orientations, mirror_angles, mirror_pairs
from fibrepro.shapes import angles_from_direction, rotation_matrix

LAMINA = tandon_weng_constants(
    Constituents(Ef=100.0, nu_f=0.30, Em=1.0, nu_m=0.35, Vf=0.03, ar=30.0))
S_LAMINA = transversely_isotropic_compliance(LAMINA)
C_LAMINA = transversely_isotropic_stiffness(LAMINA)
D = np.eye(3)
ISO4 = (np.einsum("ij,kl->ijkl", D, D) + np.einsum("ik,jl->ijkl", D, D)
        + np.einsum("il,jk->ijkl", D, D)) / 15.0
UPPER6 = np.triu_indices(6)
#: Voigt entries with an odd number of tensor indices equal to 2 (x2), odd under the
#: mirror: slots 23 and 12 carry one such index (22 carries two), so exactly one of the
#: entry's two slots must be 23 or 12
ODD_IN_X2 = np.array([[((i in (3, 5)) + (j in (3, 5))) % 2 == 1 for j in range(6)]
                      for i in range(6)])


def relative(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


def straight_ensemble(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Isotropic directions p and Q(theta, phi, random beta)."""
    rng = np.random.default_rng(seed)
    p = isotropic_orientations(n, rng)
    theta, phi = angles_from_direction(p)
    return p, rotation_matrix(theta, phi, 2 * np.pi * rng.random(n))


def wavy_ensemble(n: int, seed: int, max_waviness: float = 0.1):
    """Random angles, waviness and the aggregates' wavy (orthotropic) stiffnesses."""
    rng = np.random.default_rng(seed)
    theta = np.arccos(1 - 2 * rng.random(n))
    phi, beta = 2 * np.pi * rng.random((2, n))
    a_over_l = max_waviness * rng.random(n)
    return theta, phi, beta, wavy_stiffness(S_LAMINA, a_over_l)


# ------------------------------------------------------------ the rotation convention


def test_aligned_aggregate_is_unchanged():
    C_wavy = wavy_stiffness(S_LAMINA, 0.05)
    r = sample_mean_stiffness(C_wavy, np.eye(3)[None])
    np.testing.assert_allclose(r.mean, C_wavy, rtol=0, atol=1e-15 * np.abs(C_wavy).max())
    assert r.n_aggregates == 1 and np.all(np.isnan(r.standard_error))


def test_fibre_along_x2_swaps_axes_1_and_2():
    C_wavy = wavy_stiffness(S_LAMINA, 0.05)  # orthotropic: C11, C22, C33 all different
    Q = rotation_matrix(np.pi / 2, np.pi / 2, 0.0)  # x' = e2, y' = -e1, z' = e3
    np.testing.assert_allclose(Q, [[0, 1, 0], [-1, 0, 0], [0, 0, 1]], atol=1e-16)
    perm = [1, 0, 2, 4, 3, 5]  # 11 <-> 22, 23 <-> 13
    expected = C_wavy[np.ix_(perm, perm)]
    got = sample_mean_stiffness(C_wavy, Q[None]).mean
    np.testing.assert_allclose(got, expected, atol=1e-14 * np.abs(C_wavy).max())
    # and it is rotate_voigt(C, Q^T), not rotate_voigt(C, Q), for a non-symmetric Q
    Q2 = rotation_matrix(0.7, 1.9, 2.3)
    np.testing.assert_allclose(global_stiffness(C_wavy, Q2[None])[0],
                               rotate_voigt(C_wavy, Q2.T, method="tensor"), atol=1e-13)
    assert relative(rotate_voigt(C_wavy, Q2), rotate_voigt(C_wavy, Q2.T)) > 0.01


def test_identical_aligned_fibres_give_back_the_lamina():
    C_wavy = wavy_stiffness(S_LAMINA, 0.08)
    Q = rotation_matrix(np.full(10, np.pi / 2), 0.0, 0.0)  # x' = e1, y' = e2: Q = I
    np.testing.assert_allclose(Q, np.broadcast_to(np.eye(3), (10, 3, 3)), atol=1e-16)
    r = sample_mean_stiffness(np.broadcast_to(C_wavy, (10, 6, 6)), Q)
    np.testing.assert_allclose(r.mean, C_wavy, atol=1e-14 * np.abs(C_wavy).max())
    np.testing.assert_allclose(r.standard_error, 0.0, atol=1e-15)
    r1 = sample_mean_stiffness(C_LAMINA, np.broadcast_to(np.eye(3), (7, 3, 3)))
    np.testing.assert_allclose(r1.mean, C_LAMINA, atol=1e-15)


# ------------------------------------------------------------------------ THE IDENTITY


@pytest.mark.parametrize("n", [5, 50, 500])
def test_sample_mean_equals_advani_tucker_for_straight_fibres(n):
    p, Q = straight_ensemble(n, seed=n)
    np.testing.assert_allclose(Q[:, 0], p, atol=1e-15)
    mean = sample_mean_stiffness(C_LAMINA, Q).mean
    closed = advani_tucker_stiffness(C_LAMINA, orientation_tensor2(p), orientation_tensor4(p))
    assert relative(mean, closed) < 1e-12
    printed = advani_tucker_stiffness(C_LAMINA, orientation_tensor2(p), orientation_tensor4(p),
                                      coefficients="thesis_text")
    assert relative(printed, closed) > 0.5  # Eq. 2.119 as printed (b2 = C12 + C22) fails


def test_coefficients_reproduce_the_lamina_on_its_axis():
    e1 = np.array([[1.0, 0.0, 0.0]])
    got = advani_tucker_stiffness(C_LAMINA, orientation_tensor2(e1), orientation_tensor4(e1))
    np.testing.assert_allclose(got, C_LAMINA, atol=1e-14)
    b1, b2, b3, b4, b5 = advani_tucker_coefficients(C_LAMINA)
    C = C_LAMINA
    assert b1 == C[0, 0] + C[1, 1] - 2 * C[0, 1] - 4 * C[5, 5]
    assert b2 == C[0, 1] - C[1, 2] and b4 == C[1, 2] and b5 == 0.5 * (C[1, 1] - C[1, 2])
    # the shear constant is the Voigt C66 = tensor C_1212 = G12, not the Mandel 2 G12
    np.testing.assert_allclose(C[5, 5], LAMINA.G12, rtol=1e-12)
    np.testing.assert_allclose(b3 + b5, voigt_to_tensor(C)[0, 1, 0, 1], rtol=1e-12)


def test_straight_average_is_beta_invariant():
    p, Q = straight_ensemble(200, seed=3)
    theta, phi = angles_from_direction(p)
    Q0 = rotation_matrix(theta, phi, 0.0)
    a = sample_mean_stiffness(C_LAMINA, Q).mean
    b = sample_mean_stiffness(C_LAMINA, Q0).mean
    assert relative(a, b) < 1e-13
    # aggregate by aggregate, too
    assert relative(global_stiffness(C_LAMINA, Q), global_stiffness(C_LAMINA, Q0)) < 1e-13


# ------------------------------------------------------------- isotropic convergence


def isotropic_average() -> np.ndarray:
    return advani_tucker_stiffness(C_LAMINA, D / 3, ISO4)


def test_exact_isotropic_average_from_invariants():
    """Independent check: the isotropic projection keeps C_iijj and C_ijij."""
    T = voigt_to_tensor(C_LAMINA)
    alpha = np.einsum("iijj->", T)
    beta = np.einsum("ijij->", T)
    K, G = alpha / 9.0, (3.0 * beta - alpha) / 30.0
    lam = K - 2.0 * G / 3.0
    iso = tensor_to_voigt(lam * np.einsum("ij,kl->ijkl", D, D) + G * (
        np.einsum("ik,jl->ijkl", D, D) + np.einsum("il,jk->ijkl", D, D)))
    np.testing.assert_allclose(isotropic_average(), iso, atol=1e-14)
    c = engineering_constants(iso)
    np.testing.assert_allclose([c.E22, c.E33], [c.E11, c.E11], rtol=1e-12)
    np.testing.assert_allclose([c.nu13, c.nu23], [c.nu12, c.nu12], rtol=1e-12)
    np.testing.assert_allclose([c.G12, c.G13, c.G23], [G] * 3, rtol=1e-12)
    np.testing.assert_allclose(c.G12, c.E11 / (2 * (1 + c.nu12)), rtol=1e-12)


def test_isotropic_sample_converges_as_one_over_sqrt_n():
    exact = isotropic_average()
    sizes, seeds = [100, 1000, 10000], 20
    rms_error, rms_predicted, z = [], [], []
    for nf in sizes:
        err, pred = [], []
        for seed in range(seeds):
            _, Q = straight_ensemble(nf, seed=7 * seed + nf)
            r = sample_mean_stiffness(C_LAMINA, Q)
            err.append(np.linalg.norm(r.mean - exact))
            pred.append(np.sqrt(np.sum(r.standard_error**2)))
            z.append(((r.mean - exact) / r.standard_error)[UPPER6])
        rms_error.append(np.sqrt(np.mean(np.square(err))))
        rms_predicted.append(np.sqrt(np.mean(np.square(pred))))
    slope = np.polyfit(np.log(sizes), np.log(rms_error), 1)[0]
    assert -0.65 < slope < -0.35, slope
    ratio = np.array(rms_error) / np.array(rms_predicted)
    assert np.all((ratio > 0.75) & (ratio < 1.33)), ratio
    within = np.mean(np.abs(np.concatenate(z)) <= 2.0)
    assert 0.9 <= within <= 0.99, within


# --------------------------------------------------------------- wavy (orthotropic) lamina


def test_wavy_sample_mean_is_symmetric_positive_definite():
    theta, phi, beta, C_local = wavy_ensemble(300, seed=21, max_waviness=0.3)
    r = sample_mean_stiffness(C_local, rotation_matrix(theta, phi, beta))
    np.testing.assert_allclose(r.mean, r.mean.T, atol=1e-15 * np.abs(r.mean).max())
    assert np.linalg.eigvalsh(r.mean).min() > 0
    assert np.all(r.standard_error >= 0) and np.all(np.isfinite(r.standard_error))
    c = engineering_constants(r.mean)
    assert all(np.all(getattr(c, k) > 0) for k in ("E11", "E22", "E33", "G12", "G13", "G23"))
    # waviness lowers the averaged stiffness: against the same ensemble with A/L = 0
    straight = sample_mean_stiffness(C_LAMINA, rotation_matrix(theta, phi, beta)).mean
    assert np.linalg.eigvalsh(straight - r.mean).min() > -1e-12


def test_zero_waviness_reduces_to_the_straight_case():
    theta, phi, beta, _ = wavy_ensemble(100, seed=4)
    Q = rotation_matrix(theta, phi, beta)
    C0 = wavy_stiffness(S_LAMINA, np.zeros(100))
    a = sample_mean_stiffness(C0, Q)
    b = sample_mean_stiffness(C_LAMINA, Q)
    assert relative(a.mean, b.mean) < 1e-12
    np.testing.assert_allclose(a.standard_error, b.standard_error,
                               atol=1e-12 * np.abs(b.mean).max())
    p = Q[:, 0]
    closed = advani_tucker_stiffness(C_LAMINA, orientation_tensor2(p), orientation_tensor4(p))
    assert relative(a.mean, closed) < 1e-12


def test_mirror_paired_ensemble_is_mirror_symmetric():
    theta, phi, beta, C_half = wavy_ensemble(40, seed=9)
    th_m, ph_m, be_m = mirror_angles(theta, phi, beta)
    Q = rotation_matrix(np.concatenate([theta, th_m]), np.concatenate([phi, ph_m]),
                        np.concatenate([beta, be_m]))
    np.testing.assert_array_equal(Q[40:, 0], mirror_pairs(Q[:40, 0])[40:])
    C_local = np.concatenate([C_half, C_half])
    paired = sample_mean_stiffness(C_local, Q, paired=True)
    plain = sample_mean_stiffness(C_local, Q)
    assert np.all(paired.mean[ODD_IN_X2] == 0.0)
    assert np.all(paired.standard_error[ODD_IN_X2] == 0.0)
    assert np.all(plain.standard_error[ODD_IN_X2] > 0.0)
    np.testing.assert_allclose(paired.mean, plain.mean, atol=1e-15 * np.abs(plain.mean).max())
    # each mirrored aggregate is the mirror image of its partner
    G = global_stiffness(C_local, Q)
    sign = np.where(ODD_IN_X2, -1.0, 1.0)
    np.testing.assert_allclose(G[40:], G[:40] * sign, atol=1e-14)


# ------------------------------------------------------------------ vectorisation, blocks


def test_frames_and_blocks(monkeypatch):
    frames = [wavy_ensemble(30, seed=s) for s in range(6)]
    Q = np.stack([rotation_matrix(t, f, b) for t, f, b, _ in frames]).reshape(2, 3, 30, 3, 3)
    C = np.stack([c for *_, c in frames]).reshape(2, 3, 30, 6, 6)
    r = sample_mean_stiffness(C, Q)
    assert r.mean.shape == r.standard_error.shape == (2, 3, 6, 6)
    for i, j in itertools.product(range(2), range(3)):
        one = sample_mean_stiffness(C[i, j], Q[i, j])
        np.testing.assert_allclose(r.mean[i, j], one.mean, atol=1e-15)
        np.testing.assert_allclose(r.standard_error[i, j], one.standard_error, atol=1e-15)
    monkeypatch.setattr(averaging, "_BLOCK_ENTRIES", 1)  # one frame per block
    blocked = sample_mean_stiffness(C, Q)
    np.testing.assert_array_equal(blocked.mean, r.mean)
    # a shared lamina broadcast over frames, and one per-aggregate C for all frames
    shared = sample_mean_stiffness(C_LAMINA, Q)
    per_fibre = sample_mean_stiffness(np.broadcast_to(C_LAMINA, (30, 6, 6)), Q)
    np.testing.assert_allclose(shared.mean, per_fibre.mean, atol=1e-15)


def test_engineering_constants_of_the_lamina():
    c = engineering_constants(C_LAMINA)
    np.testing.assert_allclose([c.E11, c.E22, c.E33], [LAMINA.E11, LAMINA.E22, LAMINA.E22],
                               rtol=1e-12)
    np.testing.assert_allclose([c.nu12, c.nu13, c.nu23], [LAMINA.nu12, LAMINA.nu12,
                                                          LAMINA.nu23], rtol=1e-12)
    np.testing.assert_allclose([c.G12, c.G13, c.G23], [LAMINA.G12, LAMINA.G12, LAMINA.G23],
                               rtol=1e-12)
    stack = engineering_constants(np.stack([C_LAMINA, 2 * C_LAMINA]))
    np.testing.assert_allclose(stack.E11, [LAMINA.E11, 2 * LAMINA.E11], rtol=1e-12)


# -------------------------------------------------------------- the listing's accumulator


def listing_loop(C_frames: np.ndarray, Q_frames: np.ndarray) -> np.ndarray:
    """App. B 2.1's loop structure: ``m`` set to zero once, before the loop over frames."""
    n_frames, n_fibres = Q_frames.shape[:2]
    m = np.zeros((3, 3, 3, 3))
    out = []
    for i in range(n_frames):
        for ii, jj, kk, ll in itertools.product(range(3), repeat=4):
            for n in range(n_fibres):
                Q, Cbar = Q_frames[i, n], voigt_to_tensor(C_frames[i, n])
                m_temp = np.einsum("q,r,s,t,qrst->", Q[:, ii], Q[:, jj], Q[:, kk], Q[:, ll],
                                   Cbar)
                m[ii, jj, kk, ll] += m_temp
            m[ii, jj, kk, ll] /= n_fibres
        out.append(tensor_to_voigt(m))
    return np.array(out)


def test_listing_accumulator_leaks_the_previous_frame():
    n_frames, n_fibres = 3, 4
    frames = [wavy_ensemble(n_fibres, seed=30 + s) for s in range(n_frames)]
    Q = np.stack([rotation_matrix(t, f, b) for t, f, b, _ in frames])
    C = np.stack([c for *_, c in frames])
    correct = sample_mean_stiffness(C, Q).mean
    literal = listing_loop(C, Q)
    np.testing.assert_allclose(literal[0], correct[0], atol=1e-13)  # first frame is right
    assert relative(literal[1], correct[1]) > 0.05  # later frames are not
    np.testing.assert_allclose(literal, listing_accumulated_means(correct, n_fibres),
                               atol=1e-13)
    # a steady ensemble converges to N/(N-1) times the true mean
    steady = listing_accumulated_means(np.broadcast_to(C_LAMINA, (30, 6, 6)), 100)
    np.testing.assert_allclose(steady[-1], C_LAMINA * 100 / 99, rtol=1e-14)
    np.testing.assert_allclose(steady[0], C_LAMINA, rtol=0)


# ----------------------------------------------------------------------------- errors


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (lambda: sample_mean_stiffness(C_LAMINA, np.zeros((0, 3, 3))), "n >= 1"),
        (lambda: sample_mean_stiffness(C_LAMINA, np.eye(3)), "n >= 1"),
        (lambda: sample_mean_stiffness(C_LAMINA, 2 * np.eye(3)[None]), "orthogonal"),
        (lambda: sample_mean_stiffness(C_LAMINA, np.full((1, 3, 3), np.nan)), "finite"),
        (lambda: sample_mean_stiffness(C_LAMINA[:5, :5], np.eye(3)[None]), "C_local"),
        (lambda: sample_mean_stiffness(C_LAMINA + np.triu(np.ones((6, 6)), 1),
                                       np.eye(3)[None]), "symmetric"),
        (lambda: sample_mean_stiffness(np.broadcast_to(C_LAMINA, (3, 6, 6)),
                                       np.broadcast_to(np.eye(3), (4, 3, 3))), "broadcast"),
        (lambda: sample_mean_stiffness(C_LAMINA, np.broadcast_to(np.eye(3), (3, 3, 3)),
                                       paired=True), "even"),
        (lambda: advani_tucker_stiffness(wavy_stiffness(S_LAMINA, 0.1), D / 3, ISO4),
         "transversely isotropic"),
        (lambda: advani_tucker_stiffness(C_LAMINA, D / 2, ISO4), "unit trace"),
        (lambda: advani_tucker_stiffness(C_LAMINA, D / 3, ISO4[0]), "a4"),
        (lambda: advani_tucker_stiffness(C_LAMINA, D / 3, ISO4, coefficients="x"),
         "coefficients"),
        (lambda: engineering_constants(np.zeros((6, 6))), "C_mean"),
        (lambda: engineering_constants(np.diag([1.0, 1, 1, 1, 1, 0])), "invertible"),
        (lambda: listing_accumulated_means(np.zeros((2, 6, 6)), 0), "n_fibres"),
        (lambda: listing_accumulated_means(np.zeros((0, 6, 6)), 3), "frame"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()
