"""The pieces of the shear onset (fibrepro.validation.onset) against hand-derived answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.elastica import thresholds
from fibrepro.validation import mapping, onset


def test_jeffery_time_in_closed_form() -> None:
    # lambda = 1: theta' = -sin^2 theta, so cot(theta) grows at rate 1
    t0, t1 = math.radians(-30.0), math.radians(-60.0)
    assert onset.jeffery_time(t0, t1, 1.0) == pytest.approx(
        1.0 / math.tan(t1) - 1.0 / math.tan(t0), rel=1e-10)
    # lambda = 0: the vorticity alone, theta' = -1/2
    assert onset.jeffery_time(t0, t1, 0.0) == pytest.approx(2.0 * (t0 - t1), rel=1e-12)
    with pytest.raises(ValueError, match="theta1 must be below theta0"):
        onset.jeffery_time(t1, t0, 1.0)


def test_largest_rise_counts_from_the_running_minimum_above_the_floor() -> None:
    assert onset.largest_rise(np.array([1.0, 0.5, 2.0, 1.0]), 1e-3) == pytest.approx(4.0)
    assert onset.largest_rise(np.array([1.0, 0.9, 0.8]), 1e-3) == 1.0
    # a seed decayed to round-off: the rise is counted from the floor only
    assert onset.largest_rise(np.array([1.0, 1e-12, 1e-6]), 1e-3) == pytest.approx(1.0)
    assert onset.largest_rise(np.array([1.0, 1e-12, 1e-2]), 1e-3) == pytest.approx(10.0)
    assert math.isnan(onset.largest_rise(np.array([0.0, 1.0]), 1e-3))
    assert math.isnan(onset.largest_rise(np.array([1.0, np.nan]), 1e-3))


def _chain(theta: float, Nr: int, bend=None) -> np.ndarray:
    """Rod directions of a chain along theta whose joints are moved normal to it by
    ``bend(s)`` (in units of L), s = j / Nr - 1/2."""
    R = onset.shear_frame(theta)
    s = np.linspace(-0.5, 0.5, Nr + 1)
    y = np.zeros_like(s) if bend is None else bend(s)
    joints = np.stack([s, y, np.zeros_like(s)], axis=1) @ R.T
    d = np.diff(joints, axis=0)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def test_perturbation_amplitude_of_a_parabolic_bend() -> None:
    Nr, eps, theta = 40, 1e-5, math.radians(-30.0)
    base = _chain(theta, Nr)[None]
    bent = _chain(theta, Nr, lambda s: eps * s**2)[None]
    # s^2 less its least-squares line on the joints (the line of an even function is its
    # mean), root mean square; the joints move by O(eps^2) along the axis, neglected
    s = np.linspace(-0.5, 0.5, Nr + 1)
    r = eps * (s**2 - np.mean(s**2))
    expected = math.sqrt(np.mean(r**2))
    assert onset.perturbation_amplitude(bent, base)[0] == pytest.approx(expected, rel=1e-3)
    # a rigid turn of the perturbed chain is no bending
    turned = _chain(theta + 1e-6, Nr)[None]
    assert onset.perturbation_amplitude(turned, base)[0] < 1e-3 * expected


def test_the_seeded_start_lies_in_the_shear_plane() -> None:
    phi = onset.seed_mode()
    d, body = onset.shear_start(20, phi, 0.0, math.radians(-5.0))
    np.testing.assert_allclose(d, np.tile([math.cos(math.radians(-5.0)), 0.0,
                                           math.sin(math.radians(-5.0))], (20, 1)), atol=1e-15)
    np.testing.assert_allclose(body, [0.0, -1.0, 0.0], atol=1e-15)
    bent, _ = onset.shear_start(20, phi, 1e-3, math.radians(-5.0))
    assert np.all(bent[:, 1] == 0.0) and np.allclose(np.linalg.norm(bent, axis=1), 1.0)


def test_bisection_brackets_a_known_onset() -> None:
    E0, G = 1000.0, 10.0  # factor (E0 / E)^2 crosses G at E0 / sqrt(G)

    def factor(E: float) -> float:
        return (E0 / E) ** 2

    b = onset.bisect_onset(factor, 10.0, 1000.0, G, 8)
    assert b.low < E0 / math.sqrt(G) <= b.high
    assert b.high / b.low == pytest.approx(100.0 ** (1.0 / 2**8), rel=1e-9)
    assert len(b.evaluated) == 10
    # a bracket that does not straddle the onset is refused
    assert math.isnan(onset.bisect_onset(factor, 500.0, 1000.0, G, 4).low)


def test_continuum_rate_vanishes_at_the_threshold() -> None:
    mu1 = thresholds.threshold(mapping.DRAG_RATIO, "even", 1)
    assert abs(onset.continuum_rate(mu1)) < 1e-6
    assert onset.continuum_rate(0.5 * mu1) < 0.0 < onset.continuum_rate(2.0 * mu1)


def test_quasi_static_growth_with_a_constant_rate() -> None:
    # rate c above the threshold: the window m0 sin 2u > mu1 gives
    # c [ln sin u]_{start}^{end}, start = max(-theta0, asin(mu1/m0)/2), end = pi/2 - that
    mu1, m0, c = 100.0, 300.0, 2.5
    table = (np.array([mu1, 1e4]), np.array([c, c]))
    half = 0.5 * math.asin(mu1 / m0)
    expected = c * (math.log(math.sin(0.5 * math.pi - half)) - math.log(math.sin(half)))
    got = onset.quasi_static_log_growth(m0, math.radians(-1.0), mu1, table)
    assert got == pytest.approx(expected, rel=1e-8)
    # a start inside the window cuts it
    start = math.radians(30.0)
    cut = c * (math.log(math.sin(0.5 * math.pi - half)) - math.log(math.sin(start)))
    assert onset.quasi_static_log_growth(m0, -start, mu1, table) == pytest.approx(cut, rel=1e-8)
    assert onset.quasi_static_log_growth(0.9 * mu1, -0.01, mu1, table) == 0.0
    m_star = onset.quasi_static_onset(math.exp(expected), math.radians(-1.0), mu1, table)
    assert m_star == pytest.approx(m0, rel=1e-6)


def test_stiffness_at_peak_mu_inverts_the_mapping() -> None:
    # 96 ar^4 / m0, the chain's mu at eps_dot = 1/2 (mapping.stiffness_for_mu)
    assert onset.stiffness_at_peak_mu(123.5, 30) == pytest.approx(
        mapping.stiffness_for_mu(123.5, 30, strain_rate=0.5), rel=1e-14)
    assert onset.stiffness_at_peak_mu(96.0, 10) == pytest.approx(1.0e4, rel=1e-14)


def test_stiffness_at_peak_mu_with_slender_body_drag() -> None:
    # 4 zeta_perp eps_dot (2 ar)^4 / m0 at eps_dot = 1/2, zeta_perp = 4 / (ln 2ar + 1/2)
    # (Keller & Rubinow, written out here)
    ar, m0 = 20, 140.0
    zeta = 4.0 / (math.log(2.0 * ar) + 0.5)
    assert onset.stiffness_at_peak_mu(m0, ar, "slender_body") == pytest.approx(
        2.0 * zeta * (2.0 * ar) ** 4 / m0, rel=1e-14)


def test_chain_models_name_the_corrected_variant_once_per_drag_law() -> None:
    models = onset.chain_models(["thesis", "corrected"], ["beads", "slender_body"])
    assert [(m.name, m.variant, m.drag_law) for m in models] == [
        ("thesis", "thesis", "beads"), ("corrected", "corrected", "beads"),
        ("corrected, slender-body", "corrected", "slender_body")]
    # the thesis variant keeps the beads whatever is asked for
    assert [m.name for m in onset.chain_models(["thesis"], ["slender_body"])] == ["thesis"]
    with pytest.raises(ValueError, match="drag_law must be one of"):
        onset.chain_models(["corrected"], ["stokeslet"])
    with pytest.raises(ValueError, match="at least one"):
        onset.chain_models(["corrected"], [])


def test_rigid_shape_factor_by_drag_law() -> None:
    assert onset.rigid_shape_factor(10, 30, "beads") == pytest.approx(0.99, rel=1e-15)
    # 1 / (1 + 3 c_t (ln 2ar + 1/2) / (4 ar^2)), c_t = 8 / (3 1.24^2)
    c_t = 8.0 / (3.0 * 1.24**2)
    expected = 1.0 / (1.0 + 0.75 * c_t * (math.log(60.0) + 0.5) / 900.0)
    assert onset.rigid_shape_factor(10, 30, "slender_body") == pytest.approx(expected, rel=1e-12)


def test_references_at_the_slender_chains_drag_ratio() -> None:
    theta0 = math.radians(-5.0)
    beads = onset.references(20, "beads", 10.0, theta0)
    assert beads.drag_ratio == 1.0
    assert beads.mu1 == pytest.approx(thresholds.threshold(1.0, "even", 1), rel=1e-12)
    assert beads.steady == pytest.approx(96.0 * 20**4 / beads.mu1, rel=1e-12)
    slender = onset.references(20, "slender_body", 10.0, theta0)
    log = math.log(40.0)
    assert slender.drag_ratio == pytest.approx((log + 0.5) / (2.0 * (log - 0.5)), rel=1e-12)
    # a smaller drag ratio raises the first threshold (the continuum page's 123.5 at
    # ratio 1, more at 1/2), and the transient onset needs a larger peak mu than the steady
    assert beads.mu1 < slender.mu1 < thresholds.threshold(0.5, "even", 1)
    assert slender.m0_star > slender.mu1
    assert slender.quasi_static == pytest.approx(
        onset.stiffness_at_peak_mu(slender.m0_star, 20, "slender_body"), rel=1e-14)


def test_continuum_rate_where_a_bending_rate_crosses_the_rigid_one() -> None:
    # at drag ratio 0.62 (slender-body drag at ar = 50) the fastest C mode's rate passes
    # the rigid rate 1 near mu = 205, where the discretised rigid rate moves by ~1e-6: the
    # rigid one is still told apart and the bending rate, just above 1, returned
    rate = onset.continuum_rate(204.56, 0.6217976)
    assert 1.0 < rate < 1.02
