"""Initial fibre orientations for the ensembles (thesis Sec. 4.4.2, App. B 2.1-2.2).

Directions follow Eq. 2.1, ``p = [sin(theta) cos(phi), sin(theta) sin(phi), cos(theta)]``
(:func:`fibrepro.jeffery.unit_vector`); a distribution ``psi(theta, phi)`` is a density
on the unit sphere (isotropic: ``psi = 1/(4 pi)``).

:func:`accept_reject_orientations`, :func:`choose_fibres`
    the thesis's grid generator (Sec. 4.4.2.2, App. B 2.2 ``ARGA_3D``): one uniform draw
    per node of a ``theta x phi`` grid, a node kept with probability proportional to
    ``psi sin(theta)`` (``normalisation`` picks the listing's or the text's test); then a
    random subset of the accepted nodes (App. B 2.1). The sample lives on the grid.
:func:`grid_orientation_tensor2`
    the exact orientation tensor of that grid distribution, the expectation the
    accept-reject sample estimates (its bias against the continuous one: the duplicated
    ``phi = 0, 2 pi`` column, first order, and the trapezoidal theta weights, second order).
:func:`isotropic_orientations`
    the exact isotropic sampler, ``theta = arccos(1 - 2 u)``, ``phi = 2 pi v``.
:func:`mirror_pairs`, :func:`mirror_image`, :func:`mirror_angles`
    the x2-mirror ``M = diag(1, -1, 1)`` of directions, body vectors and positions
    (``(theta, phi, beta) -> (theta, -phi, -beta)``): a sample completed by its images is
    mirror symmetric (``a12 = a23 = 0`` exactly); valid only for a mirror-covariant model
    (the rod chain's ``corrected`` variant), with standard errors from pair means.

Every random function takes a :class:`numpy.random.Generator`: the same seed gives the
same sample. The derivations, the measured biases and why the thesis variant is not
mirrored are on the book's Ensembles page and its errata (``book/ensembles.md``,
``book/errata_ensembles.md``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array as _real_array
from fibrepro.jeffery import unit_vector

__all__ = [
    "MIRROR",
    "accept_reject_orientations",
    "choose_fibres",
    "grid_nodes",
    "grid_orientation_tensor2",
    "isotropic_density",
    "isotropic_orientations",
    "mirror_angles",
    "mirror_image",
    "mirror_pairs",
]

#: the mirror x2 -> -x2, a symmetry of simple shear v1 = gamma_dot x3
MIRROR: NDArray[np.float64] = np.diag([1.0, -1.0, 1.0])

Density = Callable[[NDArray[np.float64], NDArray[np.float64]], ArrayLike]
Normalisation = Literal["listing", "text"]


def isotropic_density(theta: NDArray[np.float64], phi: NDArray[np.float64]) -> NDArray[np.float64]:
    """The isotropic orientation density ``psi = 1/(4 pi)`` (App. B 2.2's ``dist``)."""
    return np.full(np.broadcast_shapes(np.shape(theta), np.shape(phi)), 1.0 / (4.0 * np.pi))


def _check_rng(rng: object) -> np.random.Generator:
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    return rng


def _positive_int(n: object, name: str, minimum: int = 1) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer):
        raise ValueError(f"{name} must be an integer >= {minimum}, got {n!r}")
    if n < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {n!r}")
    return int(n)


def grid_nodes(n_theta: int, n_phi: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Node angles of the accept-reject grid (Sec. 4.4.2.2; App. B 2.2).

    ``theta_i = (i-1) pi/(N_theta - 1)``, ``phi_j = (j-1) 2 pi/(N_phi - 1)``, ``i = 1 ..
    N_theta``, ``j = 1 .. N_phi``: both ends of both ranges are nodes, so the last column
    (``phi = 2 pi``) repeats the first and the first and last rows are the poles.

    Parameters
    ----------
    n_theta, n_phi : int
        Numbers of nodes, each >= 2.

    Returns
    -------
    theta, phi : ndarray, shape (n_theta, n_phi)
        The grid (``theta`` varies along axis 0).
    """
    n_theta = _positive_int(n_theta, "n_theta", 2)
    n_phi = _positive_int(n_phi, "n_phi", 2)
    theta = np.arange(n_theta) / (n_theta - 1) * np.pi
    phi = np.arange(n_phi) / (n_phi - 1) * 2.0 * np.pi
    return np.meshgrid(theta, phi, indexing="ij")


def _density_on_grid(distribution: Density | None, theta: NDArray[np.float64],
                     phi: NDArray[np.float64]) -> NDArray[np.float64]:
    psi_fn = isotropic_density if distribution is None else distribution
    if not callable(psi_fn):
        raise ValueError("distribution must be a callable psi(theta, phi) or None")
    value = psi_fn(theta, phi)
    try:
        psi = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"distribution(theta, phi) must return numbers, got {value!r} "
                         f"({error})") from None
    try:
        psi = np.broadcast_to(psi, theta.shape)
    except ValueError:
        raise ValueError(f"distribution(theta, phi) must broadcast to the grid shape "
                         f"{theta.shape}, got {psi.shape}") from None
    if not np.all(np.isfinite(psi)):
        raise ValueError("distribution(theta, phi) must be finite on the grid")
    if np.any(psi < 0.0):
        raise ValueError("distribution(theta, phi) must be non-negative on the grid")
    if not np.any(psi > 0.0):
        raise ValueError("distribution(theta, phi) must be positive somewhere on the grid")
    return psi


def accept_reject_orientations(
    n_theta: int,
    n_phi: int,
    rng: np.random.Generator,
    distribution: Density | None = None,
    *,
    normalisation: Normalisation = "listing",
    epsilon: float = 1e-2,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Accept-reject grid sample of orientations (Sec. 4.4.2.2; App. B 2.2, ``ARGA_3D``).

    One uniform draw ``U_ij`` on ``[0, 1)`` per node of :func:`grid_nodes`; node
    ``(theta_i, phi_j)`` is accepted when

    * ``normalisation="listing"`` (App. B 2.2): ``U_ij max(psi) / mean(U) <= psi_ij
      sin(theta_i)``, ``mean(U)`` the mean of all ``N_theta N_phi`` draws;
    * ``normalisation="text"`` (Sec. 4.4.2.2, steps 1-5): ``K U_ij < psi_ij sin(theta_i)``
      with ``K = max(psi) (1 + epsilon)``.

    Either way a node is kept with probability proportional to ``psi sin(theta)`` (the
    listing's ``mean(U) <= 1`` keeps the probability below 1), so the accepted nodes sample
    the *grid* distribution whose moments :func:`grid_orientation_tensor2` gives, not
    ``psi`` itself (see the module notes for the resulting bias). The nodes are returned in
    the listing's order (theta outer, phi inner).

    Parameters
    ----------
    n_theta, n_phi : int
        Grid sizes, each >= 2 (the listing uses 2000 and 2000).
    rng : numpy.random.Generator
        Source of the draws (seeded by the caller).
    distribution : callable, optional
        ``psi(theta, phi)`` evaluated on the grid arrays (shape ``(n_theta, n_phi)``):
        finite, non-negative, positive somewhere. Default: isotropic, ``1/(4 pi)``.
    normalisation : {"listing", "text"}
        Which acceptance test (above).
    epsilon : float
        The text's ``epsilon`` (``~1e-2``), > 0; unused by the listing's test.

    Returns
    -------
    theta, phi : ndarray, shape (k,)
        Accepted node angles; ``k`` is random (``~ n_theta n_phi / pi`` when isotropic with
        the listing's test, ``~ 2 n_theta n_phi / (pi (1 + epsilon))`` with the text's).
    """
    rng = _check_rng(rng)
    theta, phi = grid_nodes(n_theta, n_phi)
    psi = _density_on_grid(distribution, theta, phi)
    target = psi * np.sin(theta)
    draws = rng.random(theta.shape)
    psi_max = psi.max()
    if normalisation == "listing":
        accepted = draws * psi_max / draws.mean() <= target
    elif normalisation == "text":
        if not (np.isfinite(_real_array(epsilon, "epsilon")) and epsilon > 0.0):
            raise ValueError(f"epsilon must be finite and > 0, got {epsilon!r}")
        accepted = psi_max * (1.0 + epsilon) * draws < target
    else:
        raise ValueError(f"normalisation must be 'listing' or 'text', got {normalisation!r}")
    return theta[accepted], phi[accepted]


def grid_orientation_tensor2(
    n_theta: int, n_phi: int, distribution: Density | None = None
) -> NDArray[np.float64]:
    """Exact ``a_ij`` (Eq. 2.6) of the distribution the accept-reject grid samples.

    The node weights are ``psi(theta_i, phi_j) sin(theta_i)`` (both acceptance tests of
    :func:`accept_reject_orientations` keep a node with probability proportional to them);
    this returns ``sum w p_i p_j / sum w``. Its difference from the orientation tensor of
    the continuous ``psi`` is the sampler's bias (``delta_ij/3`` for the isotropic
    ``psi``; see the module notes for its leading terms).

    Parameters
    ----------
    n_theta, n_phi : int
        Grid sizes, each >= 2.
    distribution : callable, optional
        As in :func:`accept_reject_orientations`.

    Returns
    -------
    ndarray, shape (3, 3)
    """
    theta, phi = grid_nodes(n_theta, n_phi)
    w = _density_on_grid(distribution, theta, phi) * np.sin(theta)
    total = w.sum()
    if not total > 0.0:
        raise ValueError("distribution(theta, phi) sin(theta) must be positive somewhere "
                         "on the grid (it vanishes on the poles)")
    p = unit_vector(theta, phi)
    return np.einsum("ab,abi,abj->ij", w, p, p) / total


def choose_fibres(
    theta: ArrayLike, phi: ArrayLike, n_fibres: int, rng: np.random.Generator
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """A random subset of ``n_fibres`` accepted nodes, without replacement (App. B 2.1).

    The listing sorts one uniform draw per accepted node and keeps the nodes of the
    ``N_fiber`` smallest (``N_fiber = 100`` there; the text's Fig. 4.11 says 1000); this
    does the same, so every subset of that size is equally likely.

    Parameters
    ----------
    theta, phi : array_like, shape (k,)
        Accepted angles (:func:`accept_reject_orientations`); finite.
    n_fibres : int
        Ensemble size, ``1 <= n_fibres <= k``.
    rng : numpy.random.Generator

    Returns
    -------
    theta, phi : ndarray, shape (n_fibres,)
    """
    rng = _check_rng(rng)
    th = _real_array(theta, "theta")
    ph = _real_array(phi, "phi")
    if th.ndim != 1 or th.shape != ph.shape:
        raise ValueError(f"theta and phi must be 1-D of one length, got {th.shape} and "
                         f"{ph.shape}")
    if not (np.all(np.isfinite(th)) and np.all(np.isfinite(ph))):
        raise ValueError("angles theta and phi must be finite")
    n_fibres = _positive_int(n_fibres, "n_fibres")
    if n_fibres > th.size:
        raise ValueError(f"n_fibres = {n_fibres} exceeds the {th.size} accepted nodes")
    order = np.argsort(rng.random(th.size), kind="stable")[:n_fibres]
    return th[order], ph[order]


def isotropic_orientations(n: int, rng: np.random.Generator) -> NDArray[np.float64]:
    """``n`` independent isotropic unit vectors (exact sampler).

    ``theta = arccos(1 - 2 u)``, ``phi = 2 pi v`` with ``u``, ``v`` uniform on ``[0, 1)``,
    and ``p`` from Eq. 2.1 (:func:`fibrepro.jeffery.unit_vector`). Then ``cos(theta)`` is
    uniform on ``(-1, 1]``, ``phi`` on ``[0, 2 pi)``, and ``E[p_i p_j] = delta_ij / 3``.

    Parameters
    ----------
    n : int
        Sample size, >= 1.
    rng : numpy.random.Generator

    Returns
    -------
    ndarray, shape (n, 3)
    """
    rng = _check_rng(rng)
    n = _positive_int(n, "n")
    u = rng.random(n)
    v = rng.random(n)
    return unit_vector(np.arccos(1.0 - 2.0 * u), 2.0 * np.pi * v)


def _vectors(v: ArrayLike, name: str) -> NDArray[np.float64]:
    x = _real_array(v, name)
    if x.ndim == 0 or x.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., 3), got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} must be finite")
    return x


def mirror_image(v: ArrayLike) -> NDArray[np.float64]:
    """``M v = (v1, -v2, v3)`` for polar vectors: directions ``p``, body vectors ``u``, positions.

    Parameters
    ----------
    v : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., 3)
    """
    return _vectors(v, "v") * np.array([1.0, -1.0, 1.0])


def mirror_pairs(p: ArrayLike) -> NDArray[np.float64]:
    """The sample ``p`` followed by its x2-mirror images ``(p1, -p2, p3)``.

    Fibre ``k`` and fibre ``k + n`` of the result are a mirror pair, so the result is
    symmetric in x2 and its ``a12`` and ``a23`` vanish exactly. Pass the same layout to
    the ``paired=True`` standard errors. Valid for a simulated ensemble only when the model
    is mirror symmetric (rod chain variant ``"corrected"``) and the mirrored fibres start
    from mirrored body vectors ``M u`` (see the module notes).

    Parameters
    ----------
    p : array_like, shape (..., n, 3)
        Directions (or any polar vectors); leading axes (frames, ...) are kept.

    Returns
    -------
    ndarray, shape (..., 2 n, 3)
    """
    x = _vectors(p, "p")
    if x.ndim < 2 or x.shape[-2] == 0:
        raise ValueError(f"p must have shape (..., n, 3) with n >= 1, got {x.shape}")
    return np.concatenate([x, mirror_image(x)], axis=-2)


def mirror_angles(
    theta: ArrayLike, phi: ArrayLike, beta: ArrayLike, wrap: bool = False
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Angles ``(theta, -phi, -beta)`` of the x2-mirror image of a fibre.

    With ``Q`` of Eq. 4.7 (:func:`fibrepro.shapes.rotation_matrix`),
    ``Q(theta, -phi, -beta) = diag(1, -1, 1) Q(theta, phi, beta) M``: the first and third
    material axes are mirrored, the plane normal ``y'`` is mirrored and reversed (keeping
    the frame right-handed), which an orthotropic lamina stiffness does not see.

    Parameters
    ----------
    theta, phi, beta : array_like
        Finite angles in radians; broadcast together.
    wrap : bool
        Return ``phi`` and ``beta`` in ``[0, 2 pi)`` (the range of
        :func:`fibrepro.shapes.angles_from_direction`). Unwrapped (default) the sines
        change sign exactly, so ``Q`` at the mirrored angles is the exact mirror image, bit
        for bit; wrapping costs round-off (``2 pi - phi`` is rounded).

    Returns
    -------
    theta, phi, beta : ndarray
    """
    angles = [_real_array(x, name) for x, name in ((theta, "theta"), (phi, "phi"),
                                                   (beta, "beta"))]
    try:
        th, ph, be = np.broadcast_arrays(*angles)
    except ValueError:
        raise ValueError("angles theta, phi and beta must broadcast together, got shapes "
                         f"{[a.shape for a in angles]}") from None
    if not (np.all(np.isfinite(th)) and np.all(np.isfinite(ph)) and np.all(np.isfinite(be))):
        raise ValueError("angles theta, phi and beta must be finite")
    if not wrap:
        return th.copy(), -ph, -be
    two_pi = 2.0 * np.pi
    ph_m = np.mod(-ph, two_pi)
    be_m = np.mod(-be, two_pi)
    return th.copy(), np.where(ph_m >= two_pi, 0.0, ph_m), np.where(be_m >= two_pi, 0.0, be_m)
