"""Geometry of a rod-chain fibre for the single-fibre figures: contact, bending, planarity.

A fibre is ``Nr`` rods with centres ``r`` and unit directions ``p`` (shape ``(..., Nr, 3)``,
leading axes carried through); rod ``i`` is the segment from ``r_i - N p_i`` to
``r_i + N p_i`` (``N`` the rod half-length in fibre radii, the number of beads per rod).

Self-contact (thesis Sec. 3.2, Fig. 3.6)
    The rods are solid cylinders of radius 1 (the bead radius), so two rods overlap when the
    distance between their axes is below the fibre diameter 2. Neighbouring rods share a
    joint (distance 0), so only rods at least two apart in the chain are compared; for a
    straight fibre rods ``i`` and ``i + 2`` are exactly 2 apart (rod ``i + 1`` lies between
    them), and rods bent by less than 90 degrees at each joint never come closer.
    :func:`segment_distance` is the closest distance between two segments, vectorised:
    the common perpendicular where it falls inside both, else an end-point distance.

Passing through
    Overlap alone does not tell whether one part of the fibre went *through* another. Two
    segments pass through each other when the signed separation of their closest points
    along ``d1 x d2`` (the common normal) changes sign between two frames while the closest
    points stay inside both segments: :func:`pass_through_events`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: fibre diameter in fibre radii: axes closer than this mean the solid fibre overlaps itself
DIAMETER = 2.0
#: relative tolerance on the diameter (a straight fibre's rods i, i+2 are exactly 2 apart)
CONTACT_RTOL = 1.0e-6


def _point_segment(x: NDArray[np.float64], a: NDArray[np.float64], d: NDArray[np.float64],
                   dd: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Distance from points ``x`` to segments ``a + u d`` (``dd = d . d``) and the ``u``."""
    u = np.clip(np.sum((x - a) * d, axis=-1) / dd, 0.0, 1.0)
    return np.linalg.norm(x - a - u[..., None] * d, axis=-1), u


def segment_distance(a0: ArrayLike, a1: ArrayLike, b0: ArrayLike, b1: ArrayLike
                     ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Closest distance between segments ``[a0, a1]`` and ``[b0, b1]`` (shape ``(..., 3)``).

    Returns ``(distance, s, t)``: the closest points are ``a0 + s (a1 - a0)`` and
    ``b0 + t (b1 - b0)`` with ``s, t`` in ``[0, 1]``. The closest pair either lies inside
    both segments, where it is the unique common perpendicular of the two lines (when they
    are not parallel), or has an end point of one of them; the smallest of those five
    candidates is returned, which is exact for parallel and nearly parallel segments too.
    Segments of zero length are rejected.
    """
    a0, a1, b0, b1 = (np.asarray(x, dtype=float) for x in (a0, a1, b0, b1))
    d1, d2, w = a1 - a0, b1 - b0, a0 - b0
    a = np.sum(d1 * d1, axis=-1)
    e = np.sum(d2 * d2, axis=-1)
    if np.any(a <= 0.0) or np.any(e <= 0.0):
        raise ValueError("segments must have non-zero length")
    b = np.sum(d1 * d2, axis=-1)
    c = np.sum(d1 * w, axis=-1)
    f = np.sum(d2 * w, axis=-1)
    denom = a * e - b * b
    regular = denom > 1.0e-12 * a * e
    safe = np.where(regular, denom, 1.0)
    s_in = (b * f - c * e) / safe
    t_in = (a * f - b * c) / safe
    inside = regular & (s_in > 0.0) & (s_in < 1.0) & (t_in > 0.0) & (t_in < 1.0)
    gap = w + d1 * s_in[..., None] - d2 * t_in[..., None]
    d_in = np.where(inside, np.linalg.norm(gap, axis=-1), np.inf)
    zeros, ones = np.zeros_like(a), np.ones_like(a)
    d_a0, t_a0 = _point_segment(a0, b0, d2, e)
    d_a1, t_a1 = _point_segment(a1, b0, d2, e)
    d_b0, s_b0 = _point_segment(b0, a0, d1, a)
    d_b1, s_b1 = _point_segment(b1, a0, d1, a)
    dist = np.stack([d_in, d_a0, d_a1, d_b0, d_b1])
    s_all = np.stack([s_in, zeros, ones, s_b0, s_b1])
    t_all = np.stack([t_in, t_a0, t_a1, zeros, ones])
    k = np.argmin(dist, axis=0)[None]
    pick = (lambda x: np.take_along_axis(x, k, axis=0)[0])  # noqa: E731
    return pick(dist), pick(s_all), pick(t_all)


def _rod_ends(r: ArrayLike, p: ArrayLike, N: float
              ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r = np.asarray(r, dtype=float)
    p = np.asarray(p, dtype=float)
    if r.shape != p.shape or r.ndim < 2 or r.shape[-1] != 3:
        raise ValueError(f"r and p must have the same shape (..., Nr, 3), got {r.shape}, "
                         f"{p.shape}")
    if not (np.isfinite(N) and N > 0):
        raise ValueError(f"N (rod half-length) must be finite and > 0, got {N!r}")
    return r - N * p, r + N * p


def _pairs(Nr: int, gap: int) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    if gap < 2:
        raise ValueError(f"gap must be >= 2 (neighbouring rods share a joint), got {gap}")
    return np.triu_indices(Nr, k=gap)


@dataclass(frozen=True)
class SelfContact:
    """Closest approach of non-adjacent rods, per frame.

    Attributes
    ----------
    distance : ndarray, shape (...)
        Smallest axis-to-axis distance between rods ``i, j`` with ``j - i >= gap``
        (fibre radii); ``inf`` when the fibre has fewer than ``gap + 1`` rods.
    rod_i, rod_j : ndarray of int, shape (...)
        The closest pair (0-based rod indices); ``-1`` when there is none.
    """

    distance: NDArray[np.float64]
    rod_i: NDArray[np.int64]
    rod_j: NDArray[np.int64]


def self_contact(r: ArrayLike, p: ArrayLike, N: float, *, gap: int = 2) -> SelfContact:
    """Closest approach of rods at least ``gap`` apart in the chain (default 2)."""
    a0, a1 = _rod_ends(r, p, N)
    i, j = _pairs(a0.shape[-2], gap)
    lead = a0.shape[:-2]
    if i.size == 0:
        return SelfContact(np.full(lead, np.inf), np.full(lead, -1), np.full(lead, -1))
    d, _, _ = segment_distance(a0[..., i, :], a1[..., i, :], a0[..., j, :], a1[..., j, :])
    k = np.argmin(d, axis=-1)
    return SelfContact(np.take_along_axis(d, k[..., None], axis=-1)[..., 0], i[k], j[k])


def overlaps(distance: ArrayLike) -> NDArray[np.bool_]:
    """Whether an axis-to-axis distance means the solid fibre overlaps itself (< 2 radii)."""
    return np.asarray(distance) < DIAMETER * (1.0 - CONTACT_RTOL)


def signed_separation(r: ArrayLike, p: ArrayLike, N: float, *, gap: int = 2
                      ) -> NDArray[np.float64]:
    """Signed separation of every rod pair ``j - i >= gap`` along their common normal.

    ``(c_a - c_b) . (d_a x d_b) / |d_a x d_b|`` for the closest points ``c_a, c_b`` when
    both lie strictly inside their rods and the rods are not parallel; NaN otherwise
    (closest points at an end cannot cross through each other). Shape ``(..., n_pairs)``
    in the order of ``numpy.triu_indices(Nr, k=gap)``.
    """
    a0, a1 = _rod_ends(r, p, N)
    i, j = _pairs(a0.shape[-2], gap)
    A0, A1, B0, B1 = a0[..., i, :], a1[..., i, :], a0[..., j, :], a1[..., j, :]
    _, s, t = segment_distance(A0, A1, B0, B1)
    d1, d2 = A1 - A0, B1 - B0
    normal = np.cross(d1, d2)
    size = np.linalg.norm(normal, axis=-1)
    ca = A0 + d1 * s[..., None]
    cb = B0 + d2 * t[..., None]
    inside = (s > 0.0) & (s < 1.0) & (t > 0.0) & (t < 1.0)
    ok = inside & (size > 1.0e-9 * np.linalg.norm(d1, axis=-1) * np.linalg.norm(d2, axis=-1))
    with np.errstate(invalid="ignore", divide="ignore"):
        sep = np.sum((ca - cb) * normal, axis=-1) / size
    return np.where(ok, sep, np.nan)


def pass_through_events(time: ArrayLike, r: ArrayLike, p: ArrayLike, N: float, *,
                        gap: int = 2) -> list[tuple[float, int, int]]:
    """Times at which one rod of the fibre passes through another (frames ``(time, Nr, 3)``).

    An event is a pair whose :func:`signed_separation` changes sign between consecutive
    frames, both values finite and below the fibre diameter in magnitude (so that the
    rods were in contact on both sides of the crossing, not merely rearranged far apart);
    a separation of exactly 0 counts as the side the pair came from.
    Returns ``(time, rod_i, rod_j)`` with the time interpolated linearly to the sign change
    and 0-based rod indices.
    """
    t = np.asarray(time, dtype=float)
    sep = signed_separation(r, p, N, gap=gap)
    if sep.ndim != 2 or sep.shape[0] != t.size:
        raise ValueError("r and p must hold one frame per time, shape (time, Nr, 3)")
    i, j = _pairs(np.asarray(r).shape[-2], gap)
    # an exact touch (separation 0) stays on the side it came from: touching and leaving
    # on the same side is no crossing, touching and going on through is one
    zero = sep == 0.0
    if zero.any():
        last = np.where(zero, 0, np.arange(sep.shape[0])[:, None])
        np.maximum.accumulate(last, axis=0, out=last)
        came_from = np.take_along_axis(sep, last, axis=0)
        sep = np.where(zero, np.sign(came_from) * np.finfo(float).tiny, sep)
    before, after = sep[:-1], sep[1:]
    with np.errstate(invalid="ignore"):
        flip = ((before * after < 0.0) & (np.abs(before) < DIAMETER)
                & (np.abs(after) < DIAMETER))
    events = []
    for k, m in zip(*np.nonzero(flip), strict=True):
        frac = before[k, m] / (before[k, m] - after[k, m])
        events.append((float(t[k] + frac * (t[k + 1] - t[k])), int(i[m]), int(j[m])))
    return sorted(events)


def joints(r: ArrayLike, p: ArrayLike, N: float) -> NDArray[np.float64]:
    """The ``Nr + 1`` points of the fibre's centreline: tail, the joints, head.

    ``r_1 - N p_1``, then ``r_i + N p_i`` for every rod (the last is the head); shape
    ``(..., Nr + 1, 3)``. The chain's constraint makes ``r_i + N p_i = r_{i+1} - N p_{i+1}``.
    """
    a0, a1 = _rod_ends(r, p, N)
    return np.concatenate([a0[..., :1, :], a1], axis=-2)


def bending_angles(p: ArrayLike) -> NDArray[np.float64]:
    """Angle (radians) between neighbouring rods, ``acos(p_i . p_{i+1})``: ``(..., Nr - 1)``."""
    p = np.asarray(p, dtype=float)
    return np.arccos(np.clip(np.sum(p[..., :-1, :] * p[..., 1:, :], axis=-1), -1.0, 1.0))


def out_of_plane(r: ArrayLike, p: ArrayLike, N: float) -> NDArray[np.float64]:
    """Largest distance of a centreline point from the fibre's best-fit plane (radii).

    The plane through the mean of :func:`joints` normal to their direction of least
    spread (smallest singular vector). Zero for any planar shape, however bent; it measures
    how far the fibre is twisted out of a plane.
    """
    pts = joints(r, p, N)
    centred = pts - pts.mean(axis=-2, keepdims=True)
    _, _, vt = np.linalg.svd(centred, full_matrices=False)
    normal = vt[..., -1, :]
    return np.max(np.abs(np.einsum("...mk,...k->...m", centred, normal)), axis=-1)
