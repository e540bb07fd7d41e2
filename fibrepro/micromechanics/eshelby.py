"""Closed-form Eshelby tensor of a prolate spheroid in an isotropic matrix.

The inclusion has semi-axes ``a1 = ar * a > a2 = a3 = a`` with its long axis along x1.
The components are those used by the Tandon-Weng model: thesis Eq. 2.116-2.117, as in the
thesis's listing (Appendix B 2.3) and Tucker & Liang (1999, Appendix), which agree with
each other. The printed text of Eq. 2.116-2.117 differs from both in several places;
those variants are kept, for the tests that reject them, in
:mod:`fibrepro.micromechanics.eshelby_alternatives`, and the decisions are recorded in
the book's errata page.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _validate(ar: ArrayLike, nu_m: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    ar = np.asarray(ar, dtype=float)
    nu_m = np.asarray(nu_m, dtype=float)
    if not np.all(np.isfinite(ar)) or np.any(ar <= 1.0):
        raise ValueError(
            "aspect ratio ar must be finite and > 1 (prolate spheroid; the closed form is "
            f"singular at the sphere ar = 1), got {ar}"
        )
    if not np.all(np.isfinite(nu_m)) or np.any((nu_m <= -1.0) | (nu_m >= 0.5)):
        raise ValueError(f"matrix Poisson ratio nu_m must lie in (-1, 0.5), got {nu_m}")
    return ar, nu_m


def spheroid_g(ar: ArrayLike) -> NDArray[np.float64]:
    """The shape function ``g`` of a prolate spheroid (thesis Eq. 2.117, as in the listing).

    ``g = ar / (ar^2 - 1)^(3/2) * (ar sqrt(ar^2 - 1) - arccosh(ar))``; ``g -> 2/3`` at the
    sphere and ``g -> 1`` for a long fibre.

    Parameters
    ----------
    ar : array_like
        Aspect ratio ``a1 / a2 > 1``.
    """
    ar = np.asarray(ar, dtype=float)
    if not np.all(np.isfinite(ar)) or np.any(ar <= 1.0):
        raise ValueError(f"aspect ratio ar must be finite and > 1, got {ar}")
    q2 = (ar - 1.0) * (ar + 1.0)  # ar^2 - 1 without cancellation near 1
    q = np.sqrt(q2)
    return ar / (q2 * q) * (ar * q - np.arcsinh(q))  # arccosh(ar) == arcsinh(sqrt(ar^2-1))


@dataclass(frozen=True)
class EshelbyComponents:
    """Independent components of the prolate-spheroid Eshelby tensor (axis x1).

    Field ``s2211`` is ``S_2211`` (= ``S_3311``), i.e. the response in 22 to an
    eigenstrain in 11; in general ``S_ijkl != S_klij`` (no major symmetry).
    """

    s1111: NDArray[np.float64]
    s2222: NDArray[np.float64]  # = S3333
    s2233: NDArray[np.float64]  # = S3322
    s2211: NDArray[np.float64]  # = S3311
    s1122: NDArray[np.float64]  # = S1133
    s2323: NDArray[np.float64]  # = S3232 (= S2332 = S3223)
    s1212: NDArray[np.float64]  # = S1313 (and minor-symmetric partners)


def eshelby_components(ar: ArrayLike, nu_m: ArrayLike) -> EshelbyComponents:
    """Closed-form Eshelby components of a prolate spheroid (thesis Eq. 2.116, listing form).

    With ``q = ar^2 - 1``, ``d = 1 - nu_m`` and ``g`` from :func:`spheroid_g`
    (Tucker & Liang 1999, Appendix; thesis App. B 2.3):

    * ``S1111 = [1 - 2nu + (3ar^2 - 1)/q - (1 - 2nu + 3ar^2/q) g] / (2d)``
    * ``S2222 = 3 ar^2 / (8 d q) + (1 - 2nu - 9/(4q)) g / (4d)``
    * ``S2233 = [ar^2/(2q) - (1 - 2nu + 3/(4q)) g] / (4d)``
    * ``S2211 = -ar^2/(2 d q) + (3ar^2/q - (1 - 2nu)) g / (4d)``
    * ``S1122 = -(1 - 2nu + 1/q)/(2d) + (1 - 2nu + 3/(2q)) g / (2d)``
    * ``S2323 = [ar^2/(2q) + (1 - 2nu - 3/(4q)) g] / (4d)``
    * ``S1212 = [1 - 2nu - (ar^2 + 1)/q - (1 - 2nu - 3(ar^2 + 1)/q) g / 2] / (4d)``

    Parameters
    ----------
    ar : array_like
        Aspect ratio ``> 1`` (the closed form is singular at the sphere ``ar = 1``).
    nu_m : array_like
        Matrix Poisson ratio in (-1, 0.5). Broadcast with ``ar``.

    Returns
    -------
    EshelbyComponents
    """
    ar, nu = _validate(ar, nu_m)
    g = spheroid_g(ar)
    q = (ar - 1.0) * (ar + 1.0)
    a2 = ar * ar
    d = 1.0 - nu
    c = 1.0 - 2.0 * nu
    return EshelbyComponents(
        s1111=(c + (3.0 * a2 - 1.0) / q - (c + 3.0 * a2 / q) * g) / (2.0 * d),
        s2222=3.0 * a2 / (8.0 * d * q) + (c - 9.0 / (4.0 * q)) * g / (4.0 * d),
        s2233=(a2 / (2.0 * q) - (c + 3.0 / (4.0 * q)) * g) / (4.0 * d),
        s2211=-a2 / (2.0 * d * q) + (3.0 * a2 / q - c) * g / (4.0 * d),
        s1122=-(c + 1.0 / q) / (2.0 * d) + (c + 3.0 / (2.0 * q)) * g / (2.0 * d),
        s2323=(a2 / (2.0 * q) + (c - 3.0 / (4.0 * q)) * g) / (4.0 * d),
        s1212=(c - (a2 + 1.0) / q - 0.5 * (c - 3.0 * (a2 + 1.0) / q) * g) / (4.0 * d),
    )


def eshelby_tensor_from_components(comp: EshelbyComponents) -> NDArray[np.float64]:
    """Assemble the full ``(..., 3, 3, 3, 3)`` tensor of a spheroid with axis x1.

    Fills ``S_iijj`` and the shear entries ``S_ijij = S_ijji = S_jiij = S_jiji``; every
    other entry is zero. Minor symmetries hold, major symmetry in general does not.
    """
    shape = np.broadcast_shapes(*(np.shape(v) for v in vars(comp).values()))
    S = np.zeros((*shape, 3, 3, 3, 3))
    normal = {
        (0, 0): comp.s1111,
        (1, 1): comp.s2222,
        (2, 2): comp.s2222,
        (1, 2): comp.s2233,
        (2, 1): comp.s2233,
        (1, 0): comp.s2211,
        (2, 0): comp.s2211,
        (0, 1): comp.s1122,
        (0, 2): comp.s1122,
    }
    for (i, k), value in normal.items():
        S[..., i, i, k, k] = value
    shear = {(1, 2): comp.s2323, (0, 1): comp.s1212, (0, 2): comp.s1212}
    for (i, j), value in shear.items():
        for a, b in ((i, j), (j, i)):
            for c, e in ((i, j), (j, i)):
                S[..., a, b, c, e] = value
    return S


def eshelby_tensor(ar: ArrayLike, nu_m: ArrayLike) -> NDArray[np.float64]:
    """Eshelby tensor ``S_ijkl`` of a prolate spheroid along x1 (thesis Eq. 2.116-2.117).

    Parameters
    ----------
    ar : array_like
        Aspect ratio ``> 1``.
    nu_m : array_like
        Matrix Poisson ratio in (-1, 0.5).

    Returns
    -------
    ndarray, shape (..., 3, 3, 3, 3)
        Maps an eigenstrain tensor to the constrained strain tensor (thesis Eq. 2.94).
    """
    return eshelby_tensor_from_components(eshelby_components(ar, nu_m))
