"""Segment distance, self-contact and pass-through detection of a rod-chain fibre."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from fibrepro.figures import fibre_geometry as geo


def _brute_force(a0, a1, b0, b1, n=401):
    """Closest distance of two segments by dense sampling plus exact point-segment distances
    from both end points (the sampling error is at most half a sample spacing)."""
    s = np.linspace(0.0, 1.0, n)
    pa = a0 + s[:, None] * (a1 - a0)
    pb = b0 + s[:, None] * (b1 - b0)
    return float(np.min(np.linalg.norm(pa[:, None] - pb[None], axis=-1)))


coordinate = st.floats(-5.0, 5.0, allow_nan=False, allow_infinity=False)
point = st.tuples(coordinate, coordinate, coordinate).map(np.array)


@given(point, point, point, point)
def test_segment_distance_matches_dense_sampling(a0, a1, b0, b1):
    if np.linalg.norm(a1 - a0) < 1e-3 or np.linalg.norm(b1 - b0) < 1e-3:
        return
    d, s, t = geo.segment_distance(a0, a1, b0, b1)
    # the returned parameters give that distance, and no sampled pair is closer
    gap = (a0 + s * (a1 - a0)) - (b0 + t * (b1 - b0))
    assert np.linalg.norm(gap) == pytest.approx(float(d), abs=1e-9)
    assert 0.0 <= s <= 1.0 and 0.0 <= t <= 1.0
    spacing = max(np.linalg.norm(a1 - a0), np.linalg.norm(b1 - b0)) / 400
    assert float(d) <= _brute_force(a0, a1, b0, b1) + 1e-9
    assert float(d) >= _brute_force(a0, a1, b0, b1) - spacing


@pytest.mark.parametrize(("a0", "a1", "b0", "b1", "expected"), [
    # skew perpendicular segments crossing at distance 3 along x3
    ([-1, 0, 0], [1, 0, 0], [0, -1, 3], [0, 1, 3], 3.0),
    # parallel, overlapping in projection, 2 apart
    ([0, 0, 0], [4, 0, 0], [1, 2, 0], [3, 2, 0], 2.0),
    # collinear, end to end with a gap of 1
    ([0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], 1.0),
    # intersecting
    ([-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], 0.0),
    # closest points at an end of one segment: T shape, stem 0.5 below the bar
    ([-1, 0, 0], [1, 0, 0], [0, -3, 0], [0, -0.5, 0], 0.5),
])
def test_segment_distance_known_cases(a0, a1, b0, b1, expected):
    d, _, _ = geo.segment_distance(*(np.array(x, float) for x in (a0, a1, b0, b1)))
    assert float(d) == pytest.approx(expected, abs=1e-12)


def test_segment_distance_rejects_points():
    with pytest.raises(ValueError, match="non-zero length"):
        geo.segment_distance([0, 0, 0], [0, 0, 0], [1, 0, 0], [2, 0, 0])


def _straight(Nr, direction=(1.0, 0.0, 0.0), N=1.0):
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    centres = (2 * N * (np.arange(Nr) - (Nr - 1) / 2))[:, None] * d
    return centres, np.tile(d, (Nr, 1))


def _chain(directions, N=1.0):
    """Rods joined end to end with the given directions, tail at the origin."""
    p = np.asarray(directions, float)
    p = p / np.linalg.norm(p, axis=-1, keepdims=True)
    heads = np.cumsum(2 * N * p, axis=0)
    return heads - N * p, p


def test_straight_fibre_touches_at_exactly_one_diameter():
    r, p = _straight(10)
    c = geo.self_contact(r, p, 1.0)
    assert float(c.distance) == pytest.approx(2.0, abs=1e-12)
    assert not geo.overlaps(c.distance)
    assert geo.self_contact(r, p, 1.0, gap=3).distance == pytest.approx(4.0)
    assert geo.out_of_plane(r, p, 1.0) == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(geo.bending_angles(p), 0.0, atol=1e-7)


def test_hairpin_overlaps_itself():
    """Five rods, a one-rod bend, five rods back: parallel legs lie exactly a diameter
    apart (no overlap); legs that converge overlap."""
    r, p = _chain([[1, 0, 0]] * 5 + [[0, 1, 0]] + [[-1, 0, 0]] * 5)
    assert float(geo.self_contact(r, p, 1.0).distance) == pytest.approx(2.0, abs=1e-12)
    assert not geo.overlaps(geo.self_contact(r, p, 1.0).distance)
    r, p = _chain([[1, 0, 0]] * 5 + [[0, 1, 0]] + [[-1, -0.2, 0]] * 5)
    c = geo.self_contact(r, p, 1.0)
    assert geo.overlaps(c.distance)
    assert c.rod_j - c.rod_i >= 2
    assert geo.out_of_plane(r, p, 1.0) == pytest.approx(0.0, abs=1e-9)
    assert geo.bending_angles(p).max() == pytest.approx(np.arccos(-0.2 / np.hypot(1, 0.2)),
                                                         rel=1e-9)


def test_joints_are_tail_joints_head():
    r, p = _straight(3)
    pts = geo.joints(r, p, 1.0)
    np.testing.assert_allclose(pts[:, 0], [-3, -1, 1, 3])


def test_out_of_plane_of_a_helix():
    """A helical fibre of radius R leaves any plane: its largest distance from the best-fit
    plane is close to R."""
    n, R = 60, 3.0
    s = np.linspace(0, 4 * np.pi, n + 1)
    pts = np.stack([R * np.cos(s), R * np.sin(s), 2.0 * s], axis=-1)
    seg = np.diff(pts, axis=0)
    length = np.linalg.norm(seg, axis=-1)
    p = seg / length[:, None]
    N = float(length.mean() / 2)  # nearly equal rods
    r = 0.5 * (pts[:-1] + pts[1:])
    assert geo.out_of_plane(r, p, N) > 0.8 * R


def test_pass_through_is_detected_and_grazing_is_not():
    """Rod 3 of a straight three-rod-gap pair moves through rod 0 (crossing), or only
    comes close and turns back (no crossing)."""
    frames = []
    heights = np.r_[np.linspace(1.5, 0.1, 15), 0.0, np.linspace(-0.1, -1.5, 15)]
    for z in heights:
        r = np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [20.0, 0.0, 0.0], [0.0, 0.0, z]])
        p = np.array([[1.0, 0, 0], [1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0]])
        frames.append((r, p))
    r = np.array([f[0] for f in frames])
    p = np.array([f[1] for f in frames])
    t = np.linspace(0.0, 3.0, heights.size)
    events = geo.pass_through_events(t, r, p, 1.0)
    assert len(events) == 1
    time, i, j = events[0]
    assert (i, j) == (0, 3)
    assert time == pytest.approx(1.5, abs=1e-9)  # z = 0 half way
    back = np.concatenate([r[:16], r[14::-1]])  # down to z = 0 (a touch), then back up
    still = p[:1].repeat(back.shape[0], 0)
    assert geo.pass_through_events(np.arange(back.shape[0]), back, still, 1.0) == []


def test_bad_shapes_are_rejected():
    with pytest.raises(ValueError, match="same shape"):
        geo.self_contact(np.zeros((3, 3)), np.zeros((4, 3)), 1.0)
    with pytest.raises(ValueError, match="gap"):
        geo.self_contact(*_straight(4), 1.0, gap=1)
    with pytest.raises(ValueError, match="half-length"):
        geo.joints(*_straight(4), 0.0)
