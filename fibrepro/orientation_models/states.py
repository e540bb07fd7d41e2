"""Reference orientation states and the checks every orientation-model function shares.

The isotropic (3-D random), planar-random and perfectly aligned distributions have closed
-form moments (Advani & Tucker 1987, J. Rheol. 31:751, Sec. 2): with ``P = I - n n`` the
projector onto the plane of normal ``n``,

* isotropic: ``a_ij = d_ij / 3``, ``a_ijkl = (d_ij d_kl + d_ik d_jl + d_il d_jk) / 15``;
* planar random: ``a_ij = P_ij / 2``, ``a_ijkl = (P_ij P_kl + P_ik P_jl + P_il P_jk) / 8``;
* aligned with ``p``: ``a_ij = p_i p_j``, ``a_ijkl = p_i p_j p_k p_l``.
"""

from __future__ import annotations

from itertools import permutations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array

__all__ = ["A2_TOLERANCE", "aligned_a2", "aligned_a4", "check_a2", "finite_array", "isotropic_a2",
           "isotropic_a4", "planar_random_a2", "planar_random_a4", "symmetrize4"]

#: tolerance of the symmetry, unit-trace and eigenvalue checks of an a2
A2_TOLERANCE = 1e-8


def check_a2(a2: ArrayLike, name: str = "a2") -> NDArray[np.float64]:
    """``a2`` as a float array (..., 3, 3); ValueError unless it is an orientation tensor.

    An orientation tensor is finite, symmetric, of unit trace, with eigenvalues in [0, 1]
    (each to :data:`A2_TOLERANCE`).
    """
    a = real_array(a2, name)
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise ValueError(f"{name} must have shape (..., 3, 3), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    if np.any(np.abs(a - np.swapaxes(a, -1, -2)) > A2_TOLERANCE):
        raise ValueError(f"{name} must be symmetric (to {A2_TOLERANCE:g})")
    if np.any(np.abs(np.trace(a, axis1=-2, axis2=-1) - 1.0) > A2_TOLERANCE):
        raise ValueError(f"{name} must have unit trace (to {A2_TOLERANCE:g})")
    w = np.linalg.eigvalsh(a)
    if np.any(w < -A2_TOLERANCE) or np.any(w > 1.0 + A2_TOLERANCE):
        raise ValueError(f"{name} must have eigenvalues in [0, 1] (to {A2_TOLERANCE:g}), "
                         f"got {w.min():.3g} .. {w.max():.3g}")
    return a


def finite_array(x: ArrayLike, name: str, trailing: tuple[int, ...]) -> NDArray[np.float64]:
    """``x`` as a float array of shape ``(..., *trailing)``; ValueError naming ``name``
    unless it is real, of that trailing shape and finite."""
    a = real_array(x, name)
    if a.ndim < len(trailing) or a.shape[a.ndim - len(trailing):] != trailing:
        want = ", ".join(["...", *map(str, trailing)])
        raise ValueError(f"{name} must have shape ({want}), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return a


def _unit(n: ArrayLike, name: str) -> NDArray[np.float64]:
    v = real_array(n, name)
    if v.shape != (3,) or not np.all(np.isfinite(v)) or np.linalg.norm(v) == 0.0:
        raise ValueError(f"{name} must be a finite non-zero 3-vector, got {n!r}")
    return v / np.linalg.norm(v)


def _symmetrizer() -> NDArray[np.float64]:
    """The (81, 81) matrix of the full symmetric part on flattened ``ijkl``: the mean of
    the 24 index permutations, applied as one product (:func:`symmetrize4`)."""
    idx = np.arange(81).reshape(3, 3, 3, 3)
    matrix = np.zeros((81, 81))
    for perm in permutations(range(4)):
        matrix[idx.ravel(), np.transpose(idx, perm).ravel()] += 1.0 / 24.0
    return matrix


_SYMMETRIZER_T = _symmetrizer().T


def symmetrize4(t: ArrayLike) -> NDArray[np.float64]:
    """Full symmetric part of a fourth-order tensor: the mean over the 24 index orders.

    ``t``: real, shape (..., 3, 3, 3, 3) (ValueError otherwise).
    """
    t = real_array(t, "fourth-order tensor")
    if t.ndim < 4 or t.shape[-4:] != (3, 3, 3, 3):
        raise ValueError(f"fourth-order tensor must have shape (..., 3, 3, 3, 3), got "
                         f"{t.shape}")
    return _symmetrize4(t)


def _symmetrize4(t: NDArray[np.float64]) -> NDArray[np.float64]:
    """:func:`symmetrize4` without the input check."""
    return (t.reshape(*t.shape[:-4], 81) @ _SYMMETRIZER_T).reshape(t.shape)


def _three_pairings(P: NDArray[np.float64]) -> NDArray[np.float64]:
    return (np.einsum("ij,kl->ijkl", P, P) + np.einsum("ik,jl->ijkl", P, P)
            + np.einsum("il,jk->ijkl", P, P))


def isotropic_a2() -> NDArray[np.float64]:
    """``a_ij = d_ij / 3`` of the 3-D random distribution."""
    return np.eye(3) / 3.0


def isotropic_a4() -> NDArray[np.float64]:
    """``a_ijkl = (d_ij d_kl + d_ik d_jl + d_il d_jk) / 15`` of the 3-D random distribution."""
    return _three_pairings(np.eye(3)) / 15.0


def planar_random_a2(normal: ArrayLike = (0.0, 0.0, 1.0)) -> NDArray[np.float64]:
    """``a_ij = (d_ij - n_i n_j) / 2``: directions uniform in the plane of normal ``n``."""
    n = _unit(normal, "normal")
    return 0.5 * (np.eye(3) - np.outer(n, n))


def planar_random_a4(normal: ArrayLike = (0.0, 0.0, 1.0)) -> NDArray[np.float64]:
    """``a_ijkl = (P_ij P_kl + P_ik P_jl + P_il P_jk) / 8`` with ``P = I - n n``."""
    n = _unit(normal, "normal")
    return _three_pairings(np.eye(3) - np.outer(n, n)) / 8.0


def aligned_a2(direction: ArrayLike = (1.0, 0.0, 0.0)) -> NDArray[np.float64]:
    """``a_ij = p_i p_j``: every fibre along ``p``."""
    p = _unit(direction, "direction")
    return np.outer(p, p)


def aligned_a4(direction: ArrayLike = (1.0, 0.0, 0.0)) -> NDArray[np.float64]:
    """``a_ijkl = p_i p_j p_k p_l``: every fibre along ``p``."""
    p = _unit(direction, "direction")
    return np.einsum("i,j,k,l->ijkl", p, p, p, p)
