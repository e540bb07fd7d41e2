"""Voigt and Mandel forms of fourth-order elasticity tensors, and their rotation.

Conventions used throughout :mod:`fibrepro.micromechanics`
----------------------------------------------------------
* Indices are zero-based in code; the docstrings use the usual one-based labels.
* Voigt order is 11, 22, 33, 23, 13, 12, so slots 4, 5, 6 hold the shears 23, 13, 12.
* A **stiffness** in Voigt form ``C`` acts on *engineering* strains
  (:math:`\\gamma_{ij} = 2\\varepsilon_{ij}`): ``C[I, J] = C_ijkl`` with no factors.
* A **compliance** in Voigt form ``S`` returns engineering strains, so
  ``S[I, J] = n_I n_J S_ijkl`` with ``n = 1`` for a normal slot and ``n = 2`` for a
  shear slot (factor 2 in a mixed normal-shear entry, 4 in a shear-shear entry).
* The **Mandel** form ``M[I, J] = w_I w_J T_ijkl`` with ``w = 1`` (normal) and
  ``w = sqrt(2)`` (shear) is the same for stiffness and compliance; in it the double
  contraction of tensors is the matrix product, the symmetric identity is ``eye(6)``,
  inversion is matrix inversion and a rotation is an orthogonal 6x6 similarity. This is
  the form in which the package inverts and rotates.

The conversions of this module accept stacks (``(..., 6, 6)`` and ``(..., 3, 3, 3, 3)``).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

Kind = Literal["stiffness", "compliance"]

#: Tensor index pair (i, j) of each Voigt slot, order 11, 22, 33, 23, 13, 12.
VOIGT_PAIRS: tuple[tuple[int, int], ...] = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))

_I = np.array([p[0] for p in VOIGT_PAIRS])
_J = np.array([p[1] for p in VOIGT_PAIRS])
_SHEAR = np.array([False, False, False, True, True, True])

#: Mandel weights w_I (1 for normal slots, sqrt(2) for shear slots).
MANDEL_WEIGHTS: NDArray[np.float64] = np.where(_SHEAR, np.sqrt(2.0), 1.0)
#: Engineering-strain factors n_I of the compliance Voigt form (1 normal, 2 shear).
COMPLIANCE_FACTORS: NDArray[np.float64] = np.where(_SHEAR, 2.0, 1.0)

# voigt_index[i, j] -> slot I of the symmetric pair (i, j)
VOIGT_INDEX: NDArray[np.int_] = np.empty((3, 3), dtype=int)
for _slot, (_a, _b) in enumerate(VOIGT_PAIRS):
    VOIGT_INDEX[_a, _b] = VOIGT_INDEX[_b, _a] = _slot


def _check_kind(kind: str) -> None:
    if kind not in ("stiffness", "compliance"):
        raise ValueError(f"kind must be 'stiffness' or 'compliance', got {kind!r}")


def _voigt_factors(kind: Kind) -> NDArray[np.float64]:
    """Outer product n_I n_J of the Voigt slot factors for ``kind``."""
    _check_kind(kind)
    n = COMPLIANCE_FACTORS if kind == "compliance" else np.ones(6)
    return np.outer(n, n)


def _check_shape(a: NDArray, tail: tuple[int, ...], name: str) -> None:
    if a.shape[a.ndim - len(tail) :] != tail:
        raise ValueError(f"{name} must have trailing shape {tail}, got {a.shape}")


def tensor_to_voigt(tensor: ArrayLike, kind: Kind = "stiffness") -> NDArray[np.float64]:
    """Voigt 6x6 form of a fourth-order tensor with minor symmetries.

    Parameters
    ----------
    tensor : array_like, shape (..., 3, 3, 3, 3)
        ``T_ijkl`` with ``T_ijkl = T_jikl = T_ijlk``.
    kind : {"stiffness", "compliance"}
        ``"compliance"`` multiplies the shear rows and columns by 2 (engineering strains).

    Returns
    -------
    ndarray, shape (..., 6, 6)
        ``V[I, J] = n_I n_J T[i_I, j_I, k_J, l_J]`` (see the module conventions).
    """
    t = np.asarray(tensor, dtype=float)
    _check_shape(t, (3, 3, 3, 3), "tensor")
    core = t[..., _I[:, None], _J[:, None], _I[None, :], _J[None, :]]
    return core * _voigt_factors(kind)


def voigt_to_tensor(voigt: ArrayLike, kind: Kind = "stiffness") -> NDArray[np.float64]:
    """Fourth-order tensor (with minor symmetries) from its Voigt 6x6 form.

    Inverse of :func:`tensor_to_voigt`.

    Parameters
    ----------
    voigt : array_like, shape (..., 6, 6)
    kind : {"stiffness", "compliance"}

    Returns
    -------
    ndarray, shape (..., 3, 3, 3, 3)
    """
    v = np.asarray(voigt, dtype=float)
    _check_shape(v, (6, 6), "voigt")
    core = v / _voigt_factors(kind)
    return core[..., VOIGT_INDEX[:, :, None, None], VOIGT_INDEX[None, None, :, :]]


def tensor_to_mandel(tensor: ArrayLike) -> NDArray[np.float64]:
    """Mandel 6x6 form ``M[I, J] = w_I w_J T_ijkl`` of a tensor with minor symmetries.

    Valid for any such tensor (stiffness, compliance, or a strain-to-strain map such as
    the Eshelby tensor, which has no major symmetry): double contraction of tensors
    becomes the matrix product of their Mandel forms.
    """
    t = np.asarray(tensor, dtype=float)
    _check_shape(t, (3, 3, 3, 3), "tensor")
    core = t[..., _I[:, None], _J[:, None], _I[None, :], _J[None, :]]
    return core * np.outer(MANDEL_WEIGHTS, MANDEL_WEIGHTS)


def mandel_to_tensor(mandel: ArrayLike) -> NDArray[np.float64]:
    """Fourth-order tensor from its Mandel 6x6 form (inverse of :func:`tensor_to_mandel`)."""
    m = np.asarray(mandel, dtype=float)
    _check_shape(m, (6, 6), "mandel")
    core = m / np.outer(MANDEL_WEIGHTS, MANDEL_WEIGHTS)
    return core[..., VOIGT_INDEX[:, :, None, None], VOIGT_INDEX[None, None, :, :]]


def voigt_to_mandel(voigt: ArrayLike, kind: Kind = "stiffness") -> NDArray[np.float64]:
    """Mandel form of a Voigt stiffness (``W C W``) or compliance (``W^-1 S W^-1``).

    ``W = diag(1, 1, 1, sqrt2, sqrt2, sqrt2)``.
    """
    v = np.asarray(voigt, dtype=float)
    _check_shape(v, (6, 6), "voigt")
    scale = MANDEL_WEIGHTS / np.sqrt(_voigt_factors(kind).diagonal())
    return v * np.outer(scale, scale)


def mandel_to_voigt(mandel: ArrayLike, kind: Kind = "stiffness") -> NDArray[np.float64]:
    """Voigt form (of the given ``kind``) of a Mandel 6x6 matrix."""
    m = np.asarray(mandel, dtype=float)
    _check_shape(m, (6, 6), "mandel")
    scale = np.sqrt(_voigt_factors(kind).diagonal()) / MANDEL_WEIGHTS
    return m * np.outer(scale, scale)


def rotate_tensor4(tensor: ArrayLike, Q: ArrayLike) -> NDArray[np.float64]:
    """Rotate a fourth-order tensor: ``T'_ijkl = Q_ip Q_jq Q_kr Q_ls T_pqrs``.

    Parameters
    ----------
    tensor : array_like, shape (..., 3, 3, 3, 3)
    Q : array_like, shape (..., 3, 3)
        Orthogonal matrix; a vector transforms as ``v'_i = Q_ip v_p``. Thesis App. C
        (Eq. C.1-C.3) writes the same operation in nested-product form.

    Returns
    -------
    ndarray, shape (..., 3, 3, 3, 3)
    """
    t = np.asarray(tensor, dtype=float)
    q = np.asarray(Q, dtype=float)
    return np.einsum("...ip,...jq,...kr,...ls,...pqrs->...ijkl", q, q, q, q, t)


def mandel_rotation(Q: ArrayLike) -> NDArray[np.float64]:
    """Orthogonal 6x6 matrix ``R`` with ``M' = R M R^T`` for any Mandel form ``M``.

    Built entry by entry from ``Q`` (the Mandel counterpart of the Bond matrix): for
    slots ``I = (i, j)``, ``J = (k, l)``

    * both normal: ``Q_ik^2``;
    * ``I`` normal, ``J`` shear: ``sqrt2 Q_ik Q_il``;
    * ``I`` shear, ``J`` normal: ``sqrt2 Q_ik Q_jk``;
    * both shear: ``Q_ik Q_jl + Q_il Q_jk``.

    Parameters
    ----------
    Q : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 6, 6)
    """
    q = np.asarray(Q, dtype=float)
    i, j = _I[:, None], _J[:, None]
    k, l_ = _I[None, :], _J[None, :]
    direct = q[..., i, k] * q[..., j, l_]
    crossed = q[..., i, l_] * q[..., j, k]
    row_shear, col_shear = _SHEAR[:, None], _SHEAR[None, :]
    both_normal = ~row_shear & ~col_shear
    one_shear = row_shear ^ col_shear
    # normal-normal: Q_ik Q_ik (direct == crossed); one shear: sqrt2 * direct (== crossed);
    # shear-shear: direct + crossed.
    return np.where(
        both_normal, direct, np.where(one_shear, np.sqrt(2.0) * direct, direct + crossed)
    )


def rotate_voigt(
    voigt: ArrayLike,
    Q: ArrayLike,
    kind: Kind = "stiffness",
    method: Literal["mandel", "tensor"] = "mandel",
) -> NDArray[np.float64]:
    """Rotate a Voigt stiffness or compliance by the orthogonal matrix ``Q``.

    Parameters
    ----------
    voigt : array_like, shape (..., 6, 6)
    Q : array_like, shape (..., 3, 3)
        As in :func:`rotate_tensor4`.
    kind : {"stiffness", "compliance"}
    method : {"mandel", "tensor"}
        ``"mandel"``: ``R M R^T`` with :func:`mandel_rotation`; ``"tensor"``: through the
        full tensor and :func:`rotate_tensor4`. Both give the same result (tested).

    Returns
    -------
    ndarray, shape (..., 6, 6)
        Same ``kind`` as the input, so ``inv(rotate_voigt(C, Q)) ==
        rotate_voigt(inv(C), Q, kind="compliance")``.
    """
    if method == "tensor":
        return tensor_to_voigt(rotate_tensor4(voigt_to_tensor(voigt, kind), Q), kind)
    if method != "mandel":
        raise ValueError(f"method must be 'mandel' or 'tensor', got {method!r}")
    R = mandel_rotation(Q)
    M = voigt_to_mandel(voigt, kind)
    return mandel_to_voigt(R @ M @ np.swapaxes(R, -1, -2), kind)


def lame(E: ArrayLike, nu: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Lamé constants of an isotropic solid (thesis Eq. 2.115).

    Returns
    -------
    lam, mu : ndarray
        ``lam = E nu / ((1 + nu)(1 - 2 nu))`` and ``mu = E / (2 (1 + nu))`` (shear modulus).
    """
    E = np.asarray(E, dtype=float)
    nu = np.asarray(nu, dtype=float)
    return E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E / (2.0 * (1.0 + nu))


def isotropic_stiffness(E: ArrayLike, nu: ArrayLike) -> NDArray[np.float64]:
    """Voigt 6x6 stiffness of an isotropic solid, ``C_ijkl = lam d_ij d_kl + 2 mu I_ijkl``.

    Parameters
    ----------
    E, nu : array_like
        Young's modulus and Poisson's ratio (broadcast together).

    Returns
    -------
    ndarray, shape (..., 6, 6)
        ``C11 = lam + 2 mu``, ``C12 = lam``, ``C44 = C55 = C66 = mu``.
    """
    lam, mu = lame(E, nu)
    lam, mu = np.broadcast_arrays(lam, mu)
    normal = np.zeros((6, 6))
    normal[:3, :3] = 1.0
    shear_diag = np.diag([2.0, 2.0, 2.0, 1.0, 1.0, 1.0])
    return lam[..., None, None] * normal + mu[..., None, None] * shear_diag
