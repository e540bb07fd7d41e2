"""Second opinions on the Eshelby tensor: Mura's quadrature, and the thesis text as printed.

* :func:`eshelby_tensor_mura` evaluates the Eshelby tensor of a general ellipsoid from
  the potential integrals ``I_i``, ``I_ij`` (Mura, *Micromechanics of Defects in Solids*,
  2nd ed., Eq. 11.16-11.22) by adaptive quadrature. It shares no formula with the closed
  form of :mod:`fibrepro.micromechanics.eshelby` and serves as its independent check.
* :func:`eshelby_components_text` and :func:`spheroid_g_text` transcribe the components
  of thesis Eq. 2.116-2.117 as they are printed in the text (not the listing), read from
  the extracted text. They exist only so the tests can show these variants are wrong.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .eshelby import eshelby_components, spheroid_g


def _potential_integral(semi_axes: NDArray[np.float64], extra: tuple[int, ...]) -> float:
    """``2 pi a1 a2 a3 * int_0^inf du / (prod_{i in extra} (a_i^2 + u) * Delta(u))``.

    Integrated in ``t = ln u`` (``du = u dt``), which resolves both length scales of a
    slender ellipsoid; the integrand decays like ``e^t`` as ``t -> -inf`` and at least
    like ``e^(-3t/2)`` as ``t -> inf``, so the finite window below loses < 1e-20.
    """
    from scipy.integrate import quad  # not at the top: the Snakefile imports this

    sq = semi_axes**2

    def integrand(t: float) -> float:
        u = np.exp(t)
        delta = np.sqrt(np.prod(sq + u))
        return u / (np.prod(sq[list(extra)] + u) * delta)

    logs = np.log(sq)
    lo, hi = logs.min() - 50.0, logs.max() + 40.0
    value, _ = quad(
        integrand,
        lo,
        hi,
        points=sorted(set(logs.tolist())),
        epsabs=0.0,
        epsrel=1e-13,
        limit=500,
    )
    return 2.0 * np.pi * np.prod(semi_axes) * value


def mura_integrals(
    semi_axes: ArrayLike,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Potential integrals ``I_i`` and ``I_ij`` of an ellipsoid (Mura 1987, Sec. 11).

    ``I_i = 2 pi a1 a2 a3 int_0^inf du / ((a_i^2 + u) Delta(u))`` and
    ``I_ij = 2 pi a1 a2 a3 int_0^inf du / ((a_i^2 + u)(a_j^2 + u) Delta(u))`` with
    ``Delta(u) = sqrt((a1^2 + u)(a2^2 + u)(a3^2 + u))``.

    Parameters
    ----------
    semi_axes : array_like, shape (3,)
        ``(a1, a2, a3)``, all positive (any order).

    Returns
    -------
    Ii : ndarray, shape (3,)
    Iij : ndarray, shape (3, 3), symmetric
        They satisfy ``I1 + I2 + I3 = 4 pi`` and ``3 I_ii + sum_{j != i} I_ij = 4 pi / a_i^2``.
    """
    a = np.asarray(semi_axes, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or np.any(a <= 0.0):
        raise ValueError(f"semi_axes must be three positive finite lengths, got {semi_axes}")
    Ii = np.array([_potential_integral(a, (i,)) for i in range(3)])
    Iij = np.empty((3, 3))
    for i in range(3):
        for j in range(i, 3):
            Iij[i, j] = Iij[j, i] = _potential_integral(a, (i, j))
    return Ii, Iij


def eshelby_tensor_mura(semi_axes: ArrayLike, nu_m: float) -> NDArray[np.float64]:
    """Eshelby tensor of an ellipsoid in an isotropic matrix by quadrature (Mura Sec. 11).

    With ``k = 8 pi (1 - nu)`` and no sum on repeated indices:

    * ``S_iiii = 3 a_i^2 I_ii / k + (1 - 2nu) I_i / k``
    * ``S_iijj = a_j^2 I_ij / k - (1 - 2nu) I_i / k``  (``i != j``)
    * ``S_ijij = (a_i^2 + a_j^2) I_ij / (2k) + (1 - 2nu)(I_i + I_j) / (2k)``  (``i != j``)

    and the minor-symmetric partners ``S_ijji = S_jiij = S_jiji = S_ijij``; all others
    vanish.

    Parameters
    ----------
    semi_axes : array_like, shape (3,)
        ``(a1, a2, a3)``.
    nu_m : float
        Matrix Poisson ratio in (-1, 0.5).

    Returns
    -------
    ndarray, shape (3, 3, 3, 3)
    """
    if not -1.0 < nu_m < 0.5:
        raise ValueError(f"matrix Poisson ratio nu_m must lie in (-1, 0.5), got {nu_m}")
    a = np.asarray(semi_axes, dtype=float)
    Ii, Iij = mura_integrals(a)
    k = 8.0 * np.pi * (1.0 - nu_m)
    c = 1.0 - 2.0 * nu_m
    S = np.zeros((3, 3, 3, 3))
    for i in range(3):
        S[i, i, i, i] = (3.0 * a[i] ** 2 * Iij[i, i] + c * Ii[i]) / k
        for j in range(3):
            if j == i:
                continue
            S[i, i, j, j] = (a[j] ** 2 * Iij[i, j] - c * Ii[i]) / k
            shear = ((a[i] ** 2 + a[j] ** 2) * Iij[i, j] + c * (Ii[i] + Ii[j])) / (2.0 * k)
            S[i, j, i, j] = S[i, j, j, i] = shear
    return S


def spheroid_g_text(ar: ArrayLike) -> NDArray[np.float64]:
    """``g`` as printed in the text of thesis Eq. 2.117: ``(ar - 1)^(3/2)`` in the denominator.

    The listing (and Tucker & Liang 1999) have ``(ar^2 - 1)^(3/2)``; see
    :func:`fibrepro.micromechanics.eshelby.spheroid_g`. Kept only to be rejected by tests.
    """
    ar = np.asarray(ar, dtype=float)
    return ar / (ar - 1.0) ** 1.5 * (ar * np.sqrt(ar * ar - 1.0) - np.arccosh(ar))


def eshelby_components_text(ar: ArrayLike, nu_m: ArrayLike) -> dict[str, NDArray[np.float64]]:
    """The components of thesis Eq. 2.116 whose printed text differs from the listing.

    Returned with the listing's ``g`` (so only the bracket of each component differs),
    keyed like :class:`~fibrepro.micromechanics.eshelby.EshelbyComponents`:

    * ``s1111``: the ``g`` bracket carries ``(3 ar^2 - 1)/q`` instead of ``3 ar^2/q``;
    * ``s1122``: the first term is ``+(1 - 2nu - 1/q)/(2d)`` instead of
      ``-(1 - 2nu + 1/q)/(2d)``, and the ``g`` bracket has ``-3/(2q)`` instead of ``+3/(2q)``;
    * ``s1212``: ``+(ar^2 + 1)/q`` and ``+3(ar^2 + 1)/q`` instead of minus signs;
    * ``s2211``: the ``g`` bracket carries ``(3 ar^2 - 1)/q`` instead of ``3 ar^2/q``;
    * ``s2323``: the ``g`` bracket is subtracted instead of added.

    (``q = ar^2 - 1``. ``S2222`` agrees with the listing; ``S2233`` agrees once a stray
    character in the extracted text is disregarded, see the errata page.)
    """
    eshelby_components(ar, nu_m)  # validates the inputs
    ar = np.asarray(ar, dtype=float)
    nu = np.asarray(nu_m, dtype=float)
    g = spheroid_g(ar)
    q = (ar - 1.0) * (ar + 1.0)
    a2 = ar * ar
    d = 1.0 - nu
    c = 1.0 - 2.0 * nu
    return {
        "s1111": (c + (3.0 * a2 - 1.0) / q - (c + (3.0 * a2 - 1.0) / q) * g) / (2.0 * d),
        "s1122": (c - 1.0 / q) / (2.0 * d) + (c - 3.0 / (2.0 * q)) * g / (2.0 * d),
        "s1212": (c + (a2 + 1.0) / q - 0.5 * (c + 3.0 * (a2 + 1.0) / q) * g) / (4.0 * d),
        "s2211": -a2 / (2.0 * d * q) + ((3.0 * a2 - 1.0) / q - c) * g / (4.0 * d),
        "s2323": (a2 / (2.0 * q) - (c - 3.0 / (4.0 * q)) * g) / (4.0 * d),
    }
