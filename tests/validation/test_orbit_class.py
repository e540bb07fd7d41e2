"""The orbit-class rule (fibrepro.validation.orbit_class) on hand-made chains."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.validation import orbit_class as oc


def _arc(Nr: int, total_angle: float, turns: int = 1) -> np.ndarray:
    """Rods in the x1-x3 plane turning by ``total_angle`` in all, the turning angle's sign
    flipping ``turns - 1`` times along the chain (equal pieces)."""
    per = total_angle / (Nr - 1)
    signs = np.repeat(np.resize([1.0, -1.0], turns), math.ceil((Nr - 1) / turns))[: Nr - 1]
    angles = np.concatenate([[0.0], np.cumsum(per * signs)])
    return np.stack([np.cos(angles), np.zeros(Nr), np.sin(angles)], axis=1)


def test_end_to_end_ratio_of_straight_and_folded_chains() -> None:
    straight = np.tile([0.0, 0.0, 1.0], (10, 1))
    assert oc.end_to_end_ratio(straight) == pytest.approx(1.0)
    hairpin = np.concatenate([np.tile([1.0, 0, 0], (5, 1)), np.tile([-1.0, 0, 0], (5, 1))])
    assert oc.end_to_end_ratio(hairpin) == pytest.approx(0.0, abs=1e-15)
    # a semicircle of Nr equal chords: |sum p| / Nr = (2 / Nr) / (2 sin(pi / (2 Nr))) ... ~ 2/pi
    semi = _arc(200, math.pi)
    assert oc.end_to_end_ratio(semi) == pytest.approx(2.0 / math.pi, rel=1e-2)


def test_joint_angles_and_sign_changes() -> None:
    c = _arc(21, 0.4)
    angles = oc.joint_angles(c)
    # turning from x1 towards x3 is a negative rotation about e2 (e2 x e3 = e1)
    np.testing.assert_allclose(angles, -0.4 / 20)
    assert oc.sign_changes(angles) == 0
    s = _arc(21, 0.4, turns=2)
    assert oc.sign_changes(oc.joint_angles(s)) == 1
    # tiny angles (below the fraction of the largest) do not count
    noisy = np.array([1.0, 1e-4, -1e-4, 1.0])
    assert oc.sign_changes(noisy) == 0


def test_out_of_plane_excursion_ignores_tilt() -> None:
    tilt = np.tile([math.cos(0.1), math.sin(0.1), 0.0], (10, 1))
    assert oc.out_of_plane_excursion(tilt[None]) < 1e-15
    bent = np.zeros((10, 3))
    bent[:, 0] = 1.0
    bent[:5, 1], bent[5:, 1] = 0.2, -0.2  # a roof out of the plane
    bent /= np.linalg.norm(bent, axis=1, keepdims=True)
    assert oc.out_of_plane_excursion(bent[None]) > 0.02


def test_classify_in_rule_order() -> None:
    assert oc.CLASSES[oc.classify(0.9999, 0, 0.0)] == "rigid"
    assert oc.CLASSES[oc.classify(0.99, 0, 0.0)] == "springy"
    assert oc.CLASSES[oc.classify(0.8, 2, 0.0)] == "S-turn"
    assert oc.CLASSES[oc.classify(0.3, 0, 0.0)] == "folded or coiled"
    assert oc.CLASSES[oc.classify(0.9999, 0, 0.2)] == "folded or coiled"
    with pytest.raises(ValueError, match="finite"):
        oc.classify(float("nan"), 0, 0.0)
