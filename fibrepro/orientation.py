"""Orientation tensors of a fibre sample and their Monte Carlo standard errors.

Thesis Eq. 2.6 defines ``a_ij`` and ``a_ijkl`` as moments of the orientation distribution;
Sec. 3.2 (Eqs. 3.2-3.3) estimates them from an ensemble of ``Nf`` simulated fibres by the
sample means

    a_ij = (1/Nf) sum_n p_i^n p_j^n,        a_ijkl = (1/Nf) sum_n p_i^n p_j^n p_k^n p_l^n,

with ``p^n`` the (end-to-end) unit vector of fibre ``n``. Samples are arrays of shape
``(..., n, 3)``: the fibre axis is the second to last and any leading axes (frames,
ensembles) are carried through, so ``p`` of shape ``(n_frames, n_fibres, 3)`` gives
``a2`` of shape ``(n_frames, 3, 3)``.

Standard errors (Sec. 4.4.2.3, the central limit theorem)
--------------------------------------------------------
For independent fibres the sample mean of ``f = p_i p_j`` has standard error
``s_f / sqrt(n)`` with ``s_f`` the sample standard deviation (``ddof = 1``) of ``f`` over
the fibres. A mirror-paired sample (:func:`fibrepro.sampling.mirror_pairs`: fibre ``k``
and fibre ``k + n/2`` mirror images) is *not* ``n`` independent fibres: the estimator is the
mean of the ``n/2`` independent pair means ``(f(p_k) + f(M p_k))/2``, and its standard
error is the standard deviation of those over ``sqrt(n/2)`` (``paired=True``). For
``a12`` and ``a23`` (odd in x2) the pair means are exactly 0, and so is their standard
error. For the components even in x2 (``a11``, ``a22``, ``a33``, ``a13``) ``f(M p) = f(p)``:
a mirror image duplicates its partner, so these are exactly as accurate as from the
``n/2`` simulated fibres, and the plain formula applied to the ``n`` fibres would
understate their error by about ``sqrt(2)``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "UNIT_TOLERANCE",
    "orientation_tensor2",
    "orientation_tensor4",
    "pair_means",
    "standard_error2",
]

#: largest accepted | |p| - 1 | of a fibre direction
UNIT_TOLERANCE = 1e-8


def _directions(p: ArrayLike, name: str = "p") -> NDArray[np.float64]:
    """Check a sample of unit vectors of shape (..., n, 3) with n >= 1."""
    try:
        x = np.asarray(p, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be an array of unit vectors, got {p!r} ({error})"
                         ) from None
    if x.ndim < 2 or x.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., n, 3), got {x.shape}")
    if x.shape[-2] == 0:
        raise ValueError(f"{name} is an empty sample (n = 0 fibres)")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} must be finite")
    err = np.abs(np.linalg.norm(x, axis=-1) - 1.0)
    if np.any(err > UNIT_TOLERANCE):
        raise ValueError(f"{name} must hold unit vectors (| |{name}| - 1 | <= "
                         f"{UNIT_TOLERANCE:g}); worst deviation {err.max():.3g}")
    return x


def _weights(weights: ArrayLike, shape: tuple[int, ...]) -> NDArray[np.float64]:
    try:
        w = np.asarray(weights, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"weights must be non-negative numbers, got {weights!r} ({error})"
                         ) from None
    try:
        w = np.broadcast_to(w, shape)
    except ValueError:
        raise ValueError(f"weights must broadcast to the sample shape {shape}, got {w.shape}"
                         ) from None
    if not np.all(np.isfinite(w)):
        raise ValueError("weights must be finite")
    if np.any(w < 0.0):
        raise ValueError("weights must be non-negative")
    if np.any(w.sum(axis=-1) <= 0.0):
        raise ValueError("weights must have a positive sum over the fibres")
    return w


def _check_pairing(paired: bool, weights: ArrayLike | None) -> None:
    if not isinstance(paired, bool | np.bool_):
        raise ValueError(f"paired must be a bool, got {paired!r}")
    if paired and weights is not None:
        raise ValueError("weights cannot be combined with paired=True")


def orientation_tensor2(
    p: ArrayLike, weights: ArrayLike | None = None, paired: bool = False
) -> NDArray[np.float64]:
    """Second-order orientation tensor ``a_ij = <p_i p_j>`` of a sample (Eq. 3.3).

    Parameters
    ----------
    p : array_like, shape (..., n, 3)
        Unit vectors (to ``UNIT_TOLERANCE``), ``n >= 1``.
    weights : array_like, optional
        Non-negative weights broadcastable to ``p.shape[:-1]`` (positive sum over the
        fibres); the result is ``sum w p_i p_j / sum w``. Default: equal weights.
    paired : bool
        Mirror-paired sample (fibres ``k`` and ``k + n/2``): the same mean, summed pair by
        pair, so that for mirror images ``a12`` and ``a23`` are exactly 0 (each pair
        cancels before any rounding).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Symmetric with unit trace (to round-off).
    """
    x = _directions(p)
    _check_pairing(paired, weights)
    if paired:
        return pair_means(x[..., :, None] * x[..., None, :], axis=-3).mean(axis=-3)
    if weights is None:
        return np.einsum("...ni,...nj->...ij", x, x) / x.shape[-2]
    w = _weights(weights, x.shape[:-1])
    return np.einsum("...n,...ni,...nj->...ij", w, x, x) / w.sum(axis=-1)[..., None, None]


def orientation_tensor4(
    p: ArrayLike, weights: ArrayLike | None = None, paired: bool = False
) -> NDArray[np.float64]:
    """Fourth-order orientation tensor ``a_ijkl = <p_i p_j p_k p_l>`` (Eq. 2.6, sampled).

    Fully symmetric; ``a_ijkk = a_ij``.

    Parameters
    ----------
    p : array_like, shape (..., n, 3)
    weights : array_like, optional
        As in :func:`orientation_tensor2`.
    paired : bool
        As in :func:`orientation_tensor2` (components with an odd number of indices 2
        vanish exactly for mirror pairs).

    Returns
    -------
    ndarray, shape (..., 3, 3, 3, 3)
    """
    x = _directions(p)
    _check_pairing(paired, weights)
    if paired:
        f = np.einsum("...ni,...nj,...nk,...nl->...nijkl", x, x, x, x)
        return pair_means(f, axis=-5).mean(axis=-5)
    if weights is None:
        return np.einsum("...ni,...nj,...nk,...nl->...ijkl", x, x, x, x) / x.shape[-2]
    w = _weights(weights, x.shape[:-1])
    return (np.einsum("...n,...ni,...nj,...nk,...nl->...ijkl", w, x, x, x, x)
            / w.sum(axis=-1)[..., None, None, None, None])


def pair_means(f: NDArray[np.float64], axis: int) -> NDArray[np.float64]:
    """Means of the pairs ``(k, k + n/2)`` along ``axis`` (the mirror-pair layout).

    Parameters
    ----------
    f : ndarray
        Per-fibre values; ``f.shape[axis]`` must be even and >= 2.
    axis : int

    Returns
    -------
    ndarray
        ``f`` with ``axis`` halved.
    """
    n = f.shape[axis]
    if n % 2 or n == 0:
        raise ValueError(f"a paired sample needs an even number of fibres >= 2, got {n}")
    first, second = np.split(f, 2, axis=axis)
    return 0.5 * (first + second)


def _standard_error(f: NDArray[np.float64], axis: int, paired: bool) -> NDArray[np.float64]:
    """Standard error of the mean of ``f`` over ``axis`` (CLT, Eq. 4.11)."""
    if paired:
        f = pair_means(f, axis)
    n = f.shape[axis]
    if n < 2:
        raise ValueError(f"a standard error needs at least 2 independent "
                         f"{'pairs' if paired else 'fibres'}, got {n}")
    return np.std(f, axis=axis, ddof=1) / np.sqrt(n)


def standard_error2(p: ArrayLike, paired: bool = False) -> NDArray[np.float64]:
    """Monte Carlo standard error of each component of :func:`orientation_tensor2`.

    ``s(p_i p_j) / sqrt(n)`` over independent fibres (Sec. 4.4.2.3), or, with
    ``paired=True``, over the ``n/2`` independent pair means of a mirror-paired sample
    (fibres ``k`` and ``k + n/2``, :func:`fibrepro.sampling.mirror_pairs`); see the module
    notes.

    Parameters
    ----------
    p : array_like, shape (..., n, 3)
        Unit vectors; ``n >= 2`` (plain) or even and ``>= 4`` (paired).
    paired : bool
        Whether the sample is mirror-paired.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Symmetric, non-negative.
    """
    x = _directions(p)
    _check_pairing(paired, None)
    f = x[..., :, None] * x[..., None, :]
    return _standard_error(f, axis=-3, paired=paired)
