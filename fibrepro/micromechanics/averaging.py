"""Orientation averaging of lamina stiffnesses: the stiffness of the processed part.

Thesis Sec. 4.4.3 (Eqs. 4.6, 4.12-4.14) and Sec. 2.4.2 (Eqs. 2.118-2.119); listing
App. B 2.1 (the loop that builds ``m``).

Sample mean (Eq. 4.12)
----------------------
Each fibre ``n`` of the ensemble stands for an aggregate of unidirectional (straight or
wavy) lamina with stiffness ``C_bar^n`` in its material axes ``x', y', z'`` (Voigt,
Eq. 4.14) and orientation ``Q^n = Q(theta_n, phi_n, beta_n)`` of Eq. 4.7, whose rows are
``x', y', z'`` in global components (:func:`fibrepro.shapes.rotation_matrix`). Under the
iso-strain assumption of Sec. 4.4.3 the part's stiffness is estimated by

    m_ijkl = (1/N) sum_n Q^n_qi Q^n_rj Q^n_sk Q^n_tl C_bar^n_qrst.

The summand is the aggregate's stiffness in global axes (Eq. 4.6). As a global vector
``v`` has local components ``Q v``, the local-to-global map is ``Q^T``, so the summand is
``rotate_voigt(C_bar, Q.T)`` of :mod:`fibrepro.micromechanics.voigt` (which maps with
``v'_i = R_ip v_p``). Here it is computed as ``R M R^T`` with ``M`` the Mandel form of
``C_bar`` and ``R = mandel_rotation(Q^T)`` (one 6x6 product per aggregate, not a 3^8 loop),
and the standard error of every Voigt component is the sample standard deviation of the
summands over ``sqrt(N)`` (central limit theorem, Sec. 4.4.2.3), or over the pair means of
a mirror-paired ensemble.

Closed form for straight fibres (Eqs. 2.118-2.119)
--------------------------------------------------
A lamina transversely isotropic about ``x'`` (Voigt ``C11, C22 = C33, C12 = C13, C23,
C44 = (C22 - C23)/2, C55 = C66``) rotated so that ``x' = p`` is, in global axes,

    C_ijkl(p) = b1 p_i p_j p_k p_l + b2 (p_i p_j d_kl + p_k p_l d_ij)
                + b3 (p_i p_k d_jl + p_i p_l d_jk + p_j p_l d_ik + p_j p_k d_il)
                + b4 d_ij d_kl + b5 (d_ik d_jl + d_il d_jk),

whatever the rotation about ``p``. Setting ``p = e1`` and matching components gives

    b1 = C11 + C22 - 2 C12 - 4 C66,   b2 = C12 - C23,   b3 = C66 + (C23 - C22)/2,
    b4 = C23,                          b5 = (C22 - C23)/2,

which are Advani & Tucker's (1987) ``B_i``. ``C66`` is the *Voigt* stiffness entry, equal
to the tensor component ``C_1212 = G12`` (in the Mandel form the entry would be ``2 G12``,
and using it would double every shear term). Since ``C_ijkl(p)`` is linear in ``p p`` and
``p p p p``, its sample mean over any ensemble is the same expression with ``a_ij`` and
``a_ijkl`` of that ensemble (Eq. 2.118): the identity :func:`sample_mean_stiffness` ==
:func:`advani_tucker_stiffness` holds *exactly* for straight fibres, sample by sample, and
is the test that pins both the rotation convention and the ``b_i``.

The printed Eq. 2.119 has ``b2 = C12 + C22``; that does not reproduce ``C_1122 = C12`` at
``p = e1`` (it gives ``C12 + C22 + C23``) and fails the identity (tested). The other four
coefficients are as printed. ``coefficients="thesis_text"`` evaluates the printed form.

The listing's accumulator
-------------------------
App. B 2.1 initialises the sample mean ``m`` once, before the loop over saved frames,
and never resets it: at every frame each component is the previous frame's value plus the
sum over the fibres, then divided by ``N_fiber``. So frame ``i`` reports not the sample
mean ``m_bar_i`` but ``m_i = m_bar_i + m_{i-1}/N_fiber`` (``m_1 = m_bar_1``): a geometric
leak of the earlier frames rather than a running sum, since the division is also repeated
at every frame. For a steady ensemble the reported stiffness creeps up to
``m_bar N_fiber/(N_fiber - 1)``, 1 % too stiff for the listing's 100 fibres and 0.1 % for
the text's 1000, and after a change it lags by about one frame. :func:`listing_accumulated_means`
reproduces the leak for comparison; fibrepro resets the mean at every frame (each frame of
:func:`sample_mean_stiffness` is an independent average).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import finite_result
from fibrepro.checks import real_array as _real_array

from .voigt import (
    mandel_rotation,
    mandel_to_voigt,
    tensor_to_voigt,
    voigt_to_mandel,
)

__all__ = [
    "EngineeringConstants",
    "SampleMeanStiffness",
    "advani_tucker_coefficients",
    "advani_tucker_stiffness",
    "engineering_constants",
    "global_stiffness",
    "listing_accumulated_means",
    "sample_mean_stiffness",
]

#: largest accepted max |Q Q^T - I| of a rotation matrix
ORTHOGONALITY_TOLERANCE = 1e-8
#: relative tolerance of the symmetry and transverse-isotropy checks of a stiffness
STIFFNESS_RTOL = 1e-8
#: fibres per block in the sample mean (bounds the memory of the per-aggregate stiffnesses)
_BLOCK_ENTRIES = 1 << 21


@dataclass(frozen=True)
class SampleMeanStiffness:
    """Sample mean stiffness of an ensemble (Eq. 4.12) and its standard error.

    Attributes
    ----------
    mean : ndarray, shape (..., 6, 6)
        Voigt stiffness ``m`` in global axes.
    standard_error : ndarray, shape (..., 6, 6)
        Monte Carlo standard error of each Voigt component (NaN with fewer than two
        independent aggregates or pairs).
    n_aggregates : int
        Number of aggregates (fibres) averaged.
    """

    mean: NDArray[np.float64]
    standard_error: NDArray[np.float64]
    n_aggregates: int


@dataclass(frozen=True)
class EngineeringConstants:
    """Apparent engineering constants of an (anisotropic) Voigt stiffness, from its compliance.

    With ``S = inv(C)`` (engineering shear strains): ``Eii = 1/S_ii``,
    ``nu_ij = -S_ji / S_ii`` (contraction along ``j`` under tension along ``i``, the
    convention of Eq. 4.14), ``G23 = 1/S44``, ``G13 = 1/S55``, ``G12 = 1/S66``. For an
    averaged stiffness the normal-shear couplings of ``S`` need not vanish; these are then
    the apparent moduli of uniaxial stress and of pure shear stress.
    """

    E11: NDArray[np.float64]
    E22: NDArray[np.float64]
    E33: NDArray[np.float64]
    nu12: NDArray[np.float64]
    nu13: NDArray[np.float64]
    nu23: NDArray[np.float64]
    G23: NDArray[np.float64]
    G13: NDArray[np.float64]
    G12: NDArray[np.float64]


def _finite_array(x: ArrayLike, name: str, tail: tuple[int, ...]) -> NDArray[np.float64]:
    a = _real_array(x, name)
    if a.shape[a.ndim - len(tail):] != tail or a.ndim < len(tail):
        raise ValueError(f"{name} must have trailing shape {tail}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite")
    return a


def _symmetric_stiffness(C: ArrayLike, name: str) -> NDArray[np.float64]:
    c = _finite_array(C, name, (6, 6))
    scale = np.max(np.abs(c), axis=(-2, -1), keepdims=True)
    if np.any(scale == 0.0):
        raise ValueError(f"{name} must not be zero")
    if np.any(np.abs(c - np.swapaxes(c, -1, -2)) > STIFFNESS_RTOL * scale):
        raise ValueError(f"{name} must be a symmetric Voigt stiffness")
    return c


def _rotations(Q: ArrayLike) -> NDArray[np.float64]:
    q = _finite_array(Q, "Q", (3, 3))
    if q.ndim < 3 or q.shape[-3] == 0:
        raise ValueError(f"Q must have shape (..., n, 3, 3) with n >= 1, got {q.shape}")
    err = np.abs(q @ np.swapaxes(q, -1, -2) - np.eye(3)).max()
    if err > ORTHOGONALITY_TOLERANCE:
        raise ValueError(f"Q must hold orthogonal matrices (max |Q Q^T - I| = {err:.3g} > "
                         f"{ORTHOGONALITY_TOLERANCE:g})")
    return q


def global_stiffness(C_local: ArrayLike, Q: ArrayLike) -> NDArray[np.float64]:
    """Stiffness of each aggregate in global axes, ``Q_pi Q_qj Q_rk Q_sl C_bar_pqrs`` (Eq. 4.6).

    Parameters
    ----------
    C_local : array_like, shape (6, 6) or broadcastable to (..., n, 6, 6)
        Voigt stiffness of each aggregate in its material axes ``x', y', z'``.
    Q : array_like, shape (..., n, 3, 3)
        Orthogonal matrices whose rows are ``x', y', z'`` in global components (Eq. 4.7).

    Returns
    -------
    ndarray, shape broadcast(...) + (n, 6, 6)
        ``rotate_voigt(C_local, Q^T)``, aggregate by aggregate.
    """
    c = _symmetric_stiffness(C_local, "C_local")
    q = _rotations(Q)
    R = mandel_rotation(np.swapaxes(q, -1, -2))
    with np.errstate(over="ignore", invalid="ignore"):
        out = mandel_to_voigt(R @ voigt_to_mandel(c) @ np.swapaxes(R, -1, -2))
    return finite_result(out, "the rotated stiffness", "C_local entries below about 1e307")


def _mean_and_se(f: NDArray[np.float64], paired: bool
                 ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Mean and standard error over axis 1 of ``f`` (shape (blocks, n, 6, 6))."""
    if paired:
        half = f.shape[1] // 2
        f = 0.5 * (f[:, :half] + f[:, half:])
    mean = f.mean(axis=1)
    m = f.shape[1]
    if m < 2:
        return mean, np.full_like(mean, np.nan)
    return mean, f.std(axis=1, ddof=1) / np.sqrt(m)


def sample_mean_stiffness(
    C_local: ArrayLike, Q: ArrayLike, paired: bool = False
) -> SampleMeanStiffness:
    """Sample mean stiffness of an ensemble of aggregates (Eq. 4.12) with standard errors.

    Parameters
    ----------
    C_local : array_like, shape (6, 6) or broadcastable to (..., n, 6, 6)
        Symmetric, positive definite Voigt stiffness of each aggregate in its material
        axes (Eq. 4.14), e.g.
        :func:`fibrepro.micromechanics.wavy_stiffness` of each fibre's ``A/L``; one
        ``(6, 6)`` is shared by all aggregates (straight fibres).
    Q : array_like, shape (..., n, 3, 3)
        Orientation of each aggregate, rows ``x', y', z'`` in global components
        (:func:`fibrepro.shapes.rotation_matrix`); leading axes (frames, ...) are kept.
    paired : bool
        The ensemble is mirror-paired (aggregates ``k`` and ``k + n/2``,
        :func:`fibrepro.sampling.mirror_pairs`): the mean is summed pair by pair (so
        components odd in x2 cancel exactly when the pairs are exact mirror images) and
        the standard errors come from the pair means.

    Returns
    -------
    SampleMeanStiffness
        ``mean`` and ``standard_error`` of shape ``(..., 6, 6)`` (Voigt).
    """
    c = _symmetric_stiffness(C_local, "C_local")
    try:
        np.linalg.cholesky(c)  # batched; cheaper than eigenvalues
    except np.linalg.LinAlgError:
        raise ValueError("C_local must be positive definite (the stiffness of a stable solid)"
                         ) from None
    q = _rotations(Q)
    if not isinstance(paired, bool | np.bool_):
        raise ValueError(f"paired must be a bool, got {paired!r}")
    shared = c.ndim == 2
    try:
        lead = q.shape[:-2] if shared else np.broadcast_shapes(q.shape[:-2], c.shape[:-2])
    except ValueError:
        raise ValueError(f"C_local {c.shape} and Q {q.shape} do not broadcast over the "
                         f"aggregates") from None
    n = lead[-1]
    if paired and n % 2:
        raise ValueError(f"a paired ensemble needs an even number of aggregates, got {n}")
    q_flat = np.broadcast_to(q, (*lead, 3, 3)).reshape(-1, n, 3, 3)
    c_flat = voigt_to_mandel(c) if shared else voigt_to_mandel(
        np.broadcast_to(c, (*lead, 6, 6))).reshape(-1, n, 6, 6)
    n_blocks = q_flat.shape[0]
    per_block = max(1, _BLOCK_ENTRIES // (36 * n))
    means, errors = [], []
    for start in range(0, n_blocks, per_block):
        stop = min(start + per_block, n_blocks)
        R = mandel_rotation(np.swapaxes(q_flat[start:stop], -1, -2))
        M = c_flat if shared else c_flat[start:stop]
        mean, se = _mean_and_se(R @ M @ np.swapaxes(R, -1, -2), paired)
        means.append(mean)
        errors.append(se)
    mean = np.concatenate(means).reshape(*lead[:-1], 6, 6)
    se = np.concatenate(errors).reshape(*lead[:-1], 6, 6)
    return SampleMeanStiffness(mean=mandel_to_voigt(mean), standard_error=mandel_to_voigt(se),
                               n_aggregates=int(n))


def engineering_constants(C_mean: ArrayLike) -> EngineeringConstants:
    """Engineering constants of a Voigt stiffness, e.g. the averaged one (Eq. 4.14 inverted).

    Parameters
    ----------
    C_mean : array_like, shape (..., 6, 6)
        Symmetric, invertible Voigt stiffness (engineering shear strains).

    Returns
    -------
    EngineeringConstants
        See the class for the definitions.
    """
    c = _symmetric_stiffness(C_mean, "C_mean")
    try:
        S = np.linalg.inv(c)
    except np.linalg.LinAlgError:
        raise ValueError("C_mean must be invertible") from None
    d = np.diagonal(S, axis1=-2, axis2=-1)
    if np.any(d <= 0.0):
        raise ValueError("C_mean must have a compliance with positive diagonal")
    return EngineeringConstants(
        E11=1.0 / d[..., 0], E22=1.0 / d[..., 1], E33=1.0 / d[..., 2],
        nu12=-S[..., 1, 0] / d[..., 0], nu13=-S[..., 2, 0] / d[..., 0],
        nu23=-S[..., 2, 1] / d[..., 1],
        G23=1.0 / d[..., 3], G13=1.0 / d[..., 4], G12=1.0 / d[..., 5],
    )


def _transversely_isotropic(C: ArrayLike, name: str) -> NDArray[np.float64]:
    c = _symmetric_stiffness(C, name)
    scale = np.max(np.abs(c), axis=(-2, -1))
    expected = np.zeros_like(c)
    idx = [(0, 0), (1, 1), (0, 1), (1, 2), (5, 5)]
    for i, j in idx:
        expected[..., i, j] = expected[..., j, i] = c[..., i, j]
    expected[..., 2, 2] = c[..., 1, 1]
    expected[..., 0, 2] = expected[..., 2, 0] = c[..., 0, 1]
    expected[..., 3, 3] = 0.5 * (c[..., 1, 1] - c[..., 1, 2])
    expected[..., 4, 4] = c[..., 5, 5]
    err = np.max(np.abs(c - expected), axis=(-2, -1))
    if np.any(err > STIFFNESS_RTOL * scale):
        raise ValueError(f"{name} must be transversely isotropic about x1 (C22 = C33, "
                         f"C12 = C13, C55 = C66, C44 = (C22 - C23)/2, no other entries)")
    return c


#: the coefficients of Eq. 2.119: Advani & Tucker's ``B_i``, or the printed text's (``b2``
#: differs; module docstring)
Coefficients = Literal["advani_tucker", "thesis_text"]


def advani_tucker_coefficients(
    C_local_ti: ArrayLike, coefficients: Coefficients = "advani_tucker"
) -> tuple[NDArray[np.float64], ...]:
    """``b1 .. b5`` of Eq. 2.119 from a transversely isotropic Voigt stiffness (axis x1).

    Parameters
    ----------
    C_local_ti : array_like, shape (..., 6, 6)
        Voigt stiffness, transversely isotropic about x1 (checked).
    coefficients : {"advani_tucker", "thesis_text"}
        ``"advani_tucker"`` (default, Advani & Tucker 1987; derived in the module notes):
        ``b2 = C12 - C23``. ``"thesis_text"``: Eq. 2.119 as printed, ``b2 = C12 + C22``.

    Returns
    -------
    b1, b2, b3, b4, b5 : ndarray, shape (...)
    """
    c = _transversely_isotropic(C_local_ti, "C_local_ti")
    C11, C22, C12, C23, C66 = (c[..., i, j] for i, j in ((0, 0), (1, 1), (0, 1), (1, 2),
                                                          (5, 5)))
    if coefficients == "advani_tucker":
        b2 = C12 - C23
    elif coefficients == "thesis_text":
        b2 = C12 + C22
    else:
        raise ValueError(f"coefficients must be 'advani_tucker' or 'thesis_text', "
                         f"got {coefficients!r}")
    return (C11 + C22 - 2.0 * C12 - 4.0 * C66, b2, C66 + 0.5 * (C23 - C22), C23,
            0.5 * (C22 - C23))


def advani_tucker_stiffness(
    C_local_ti: ArrayLike,
    a2: ArrayLike,
    a4: ArrayLike,
    coefficients: Coefficients = "advani_tucker",
) -> NDArray[np.float64]:
    """Orientation-averaged stiffness of straight fibres, Eq. 2.118, as Voigt 6x6.

    Parameters
    ----------
    C_local_ti : array_like, shape (6, 6) (or (..., 6, 6), broadcast with ``a2``)
        Voigt stiffness of the unidirectional lamina, transversely isotropic about x1.
    a2 : array_like, shape (..., 3, 3)
        Second-order orientation tensor (symmetric, unit trace).
    a4 : array_like, shape (..., 3, 3, 3, 3)
        Fourth-order orientation tensor (from the sample, or a closure) with
        ``a4_ijkk = a2_ij`` (to 1e-8).
    coefficients : {"advani_tucker", "thesis_text"}
        Which ``b_i`` (:func:`advani_tucker_coefficients`).

    Returns
    -------
    ndarray, shape (..., 6, 6)
        ``<C>`` in Voigt stiffness form.
    """
    b1, b2, b3, b4, b5 = (np.asarray(b)[..., None, None, None, None]
                          for b in advani_tucker_coefficients(C_local_ti, coefficients))
    A2 = _finite_array(a2, "a2", (3, 3))
    A4 = _finite_array(a4, "a4", (3, 3, 3, 3))
    if np.any(np.abs(A2 - np.swapaxes(A2, -1, -2)) > 1e-10):
        raise ValueError("a2 must be symmetric")
    if np.any(np.abs(np.trace(A2, axis1=-2, axis2=-1) - 1.0) > 1e-8):
        raise ValueError("a2 must have unit trace")
    contraction = np.abs(np.trace(A4, axis1=-2, axis2=-1) - A2).max(initial=0.0)
    if contraction > 1e-8:
        raise ValueError("a4 must be consistent with a2: a4_ijkk = a2_ij (max deviation "
                         f"{contraction:.3g} > 1e-8)")
    d = np.eye(3)
    term2 = (np.einsum("...ij,kl->...ijkl", A2, d) + np.einsum("ij,...kl->...ijkl", d, A2))
    term3 = (np.einsum("...ik,jl->...ijkl", A2, d) + np.einsum("...il,jk->...ijkl", A2, d)
             + np.einsum("...jl,ik->...ijkl", A2, d) + np.einsum("...jk,il->...ijkl", A2, d))
    dd = np.einsum("ij,kl->ijkl", d, d)
    sym = np.einsum("ik,jl->ijkl", d, d) + np.einsum("il,jk->ijkl", d, d)
    tensor = b1 * A4 + b2 * term2 + b3 * term3 + b4 * dd + b5 * sym
    return tensor_to_voigt(tensor)


def listing_accumulated_means(frame_means: ArrayLike, n_fibres: int) -> NDArray[np.float64]:
    """What App. B 2.1 reports per frame: ``m_i = m_bar_i + m_{i-1} / N_fiber``, ``m_0 = 0``.

    The listing never resets its accumulator between frames (module notes); this applies
    that recursion to the correct per-frame sample means.

    Parameters
    ----------
    frame_means : array_like, shape (n_frames, ...)
        Correct sample means ``m_bar_i`` (e.g. ``sample_mean_stiffness(...).mean``), frames
        along axis 0.
    n_fibres : int
        ``N_fiber`` of the listing, >= 1.

    Returns
    -------
    ndarray, same shape as ``frame_means``
    """
    m_bar = np.asarray(frame_means, dtype=float)
    if m_bar.ndim == 0 or m_bar.shape[0] == 0:
        raise ValueError("frame_means must have at least one frame along axis 0")
    if not np.all(np.isfinite(m_bar)):
        raise ValueError("frame_means must be finite")
    if isinstance(n_fibres, bool) or not isinstance(n_fibres, int | np.integer) or n_fibres < 1:
        raise ValueError(f"n_fibres must be an integer >= 1, got {n_fibres!r}")
    out = np.empty_like(m_bar)
    previous = np.zeros_like(m_bar[0])
    for i, frame in enumerate(m_bar):
        previous = frame + previous / n_fibres
        out[i] = previous
    return out
