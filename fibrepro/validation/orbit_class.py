"""Orbit classes of a chain in simple shear: rigid, springy, S-turn, folded or coiled.

A chain starts straight at ``theta0`` in the compressional quarter of simple shear
(:mod:`fibrepro.validation.onset`), bent in the shear plane by a small seed and tilted
slightly out of it, and runs for one flip. Three numbers of its frames
(:func:`orbit_numbers`):

* the smallest end-to-end ratio ``R/L`` over the run (:func:`end_to_end_ratio`);
* the curvature sign changes at the frame of smallest ``R/L``: the signed joint angles
  about the shear plane's normal ``e2`` (:func:`joint_angles`), those above
  :data:`ANGLE_FRACTION` of the largest counted, and the sign changes between consecutive
  counted joints (:func:`sign_changes`);
* the out-of-plane excursion: the largest spread over the run of the joints' x2 less its
  straight line (out-of-plane bending, not tilt), in ``L``.

The rule (:func:`classify`, applied in this order): *folded or coiled* when the smallest
``R/L`` is below :data:`FOLDED_RATIO` or the excursion exceeds :data:`COILED_EXCURSION`;
*rigid* when ``1 - R/L`` stays below :data:`RIGID_SHORTENING`; *S-turn* when the most bent
frame changes curvature sign; otherwise *springy* (a C-shaped bend that does not fold).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

#: the classes, in the order of the integer codes the artifacts store
CLASSES: tuple[str, ...] = ("rigid", "springy", "S-turn", "folded or coiled")
#: rigid: the end-to-end ratio never falls by more than this
RIGID_SHORTENING: float = 1e-3
#: folded: the end-to-end ratio falls below this
FOLDED_RATIO: float = 0.5
#: coiled: the joints spread out of the shear plane by more than this (units of L)
COILED_EXCURSION: float = 0.1
#: joint angles below this fraction of the largest are not counted in the sign changes
ANGLE_FRACTION: float = 0.05


def end_to_end_ratio(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """``R/L = |sum_i p_i| / Nr`` per frame, ``p`` of shape ``(..., Nr, 3)``."""
    p = np.asarray(p, dtype=float)
    return np.linalg.norm(p.sum(axis=-2), axis=-1) / p.shape[-2]


def joint_angles(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Signed turning angles ``(..., Nr - 1)`` from rod ``i`` to ``i + 1`` about ``e2``
    (``atan2`` of the ``e2`` component of ``p_i x p_{i+1}`` and ``p_i . p_{i+1}``)."""
    p = np.asarray(p, dtype=float)
    a, b = p[..., :-1, :], p[..., 1:, :]
    cross2 = a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2]
    return np.arctan2(cross2, np.sum(a * b, axis=-1))


def sign_changes(angles: NDArray[np.float64], fraction: float = ANGLE_FRACTION) -> int:
    """Sign changes between consecutive joint angles above ``fraction`` of the largest."""
    a = np.asarray(angles, dtype=float)
    big = np.abs(a) > fraction * np.max(np.abs(a)) if a.size else np.zeros(0, bool)
    s = np.sign(a[big])
    return int(np.count_nonzero(s[1:] != s[:-1]))


def out_of_plane_excursion(p: NDArray[np.float64]) -> float:
    """Largest spread ``max_j - min_j`` over the frames of the joints' x2 less its
    least-squares line in the joint index (a straight chain tilted out of the plane has
    none), in ``L``."""
    p = np.asarray(p, dtype=float)
    zero = np.zeros((*p.shape[:-2], 1))
    x2 = np.concatenate([zero, np.cumsum(p[..., 1], axis=-1)], axis=-1) / p.shape[-2]
    j = np.arange(x2.shape[-1], dtype=float)
    A = np.stack([np.ones_like(j), j], axis=1)
    flat = x2.reshape(-1, j.size)
    coef, *_ = np.linalg.lstsq(A, flat.T, rcond=None)
    r = flat - (A @ coef).T
    return float(np.max(r.max(axis=-1) - r.min(axis=-1)))


def orbit_numbers(p: NDArray[np.float64]) -> tuple[float, int, float]:
    """Smallest ``R/L``, sign changes at that frame, out-of-plane excursion, of frames
    ``(time, Nr, 3)``."""
    ratio = end_to_end_ratio(p)
    k = int(np.argmin(ratio))
    return float(ratio[k]), sign_changes(joint_angles(p[k])), out_of_plane_excursion(p)


def classify(min_ratio: float, changes: int, excursion: float) -> int:
    """The class code (index into :data:`CLASSES`) by the module's rule; ValueError on a
    non-finite number."""
    if not (np.isfinite(min_ratio) and np.isfinite(excursion)):
        raise ValueError(f"min_ratio and excursion must be finite, got {min_ratio!r}, "
                         f"{excursion!r}")
    if min_ratio < FOLDED_RATIO or excursion > COILED_EXCURSION:
        return 3
    if 1.0 - min_ratio < RIGID_SHORTENING:
        return 0
    return 2 if changes > 0 else 1
