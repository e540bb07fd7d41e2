"""Closed-form Eshelby tensor of a spheroid in an isotropic matrix, any aspect ratio.

The inclusion has semi-axes ``a1 = ar * a``, ``a2 = a3 = a`` with its symmetry axis along
x1: a prolate spheroid (fibre) for ``ar > 1``, the sphere at ``ar = 1``, an oblate one
(platelet) for ``ar < 1``. The components are those used by the Tandon-Weng model: thesis
Eq. 2.116-2.117, as in the thesis's listing (Appendix B 2.3) and Tucker & Liang (1999,
Appendix), which agree with each other. The printed text of Eq. 2.116-2.117 differs from
both in several places; those variants are kept, for the tests that reject them, in
:mod:`fibrepro.micromechanics.eshelby_alternatives`, and the decisions are recorded in
the book's errata page.

Every component is a rational function of ``q = ar^2 - 1`` and the shape function ``g``
(Eq. 2.117), analytic in ``ar`` across the sphere: for ``ar < 1`` the same expressions
hold with ``g`` continued to ``ar (arccos ar - ar sqrt(1 - ar^2)) / (1 - ar^2)^(3/2)``
(Mura 1987, Eq. 11.27 for the oblate spheroid). At the sphere each component is 0/0 in
floating point (``1/q`` and ``g/q`` cancel): the closed form loses about ``eps / q^2`` in
relative accuracy, 0.4 % at ``ar = 1 + 1e-7`` and all of it at ``1 + 1e-8``. Within
:data:`SERIES_BAND` of the sphere (``|q| < 0.05``) the components are therefore summed
from their Taylor series in ``q`` instead, whose coefficients are computed exactly (in
rationals) from those of ``sqrt(1 + q)`` and ``asinh(sqrt q) / sqrt q``; the series
truncated after :data:`SERIES_TERMS` terms is exact to round-off there, and the closed
form outside it loses at most 1e-13.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import comb

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _validate(ar: ArrayLike, nu_m: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    ar = np.asarray(ar, dtype=float)
    nu_m = np.asarray(nu_m, dtype=float)
    if not np.all(np.isfinite(ar)) or np.any(ar <= 0.0):
        raise ValueError(
            "aspect ratio ar must be finite and > 0 (ar > 1 a prolate spheroid, 1 the "
            f"sphere, < 1 an oblate one), got {ar}"
        )
    if not np.all(np.isfinite(nu_m)) or np.any((nu_m <= -1.0) | (nu_m >= 0.5)):
        raise ValueError(f"matrix Poisson ratio nu_m must lie in (-1, 0.5), got {nu_m}")
    return ar, nu_m


#: |ar^2 - 1| below which the components are summed from their Taylor series
SERIES_BAND = 0.05
#: terms of the series (truncation error below SERIES_BAND^SERIES_TERMS ~ 1e-26)
SERIES_TERMS = 20


def _series_sqrt1p(n: int) -> list[Fraction]:
    """Taylor coefficients of ``sqrt(1 + x)``."""
    out, c = [], Fraction(1)
    for k in range(n):
        out.append(c)
        c = c * (Fraction(1, 2) - k) / (k + 1)
    return out


def _series_asinh_ratio(n: int) -> list[Fraction]:
    """Taylor coefficients of ``asinh(sqrt x)/sqrt x = sum (-1)^k C(2k, k) x^k/(4^k (2k+1))``."""
    return [Fraction((-1) ** k * comb(2 * k, k), 4**k * (2 * k + 1)) for k in range(n)]


def _mul(a: list[Fraction], b: list[Fraction]) -> list[Fraction]:
    n = len(a)
    return [sum((a[i] * b[k - i] for i in range(k + 1)), Fraction(0)) for k in range(n)]


def _g_series(n: int) -> list[Fraction]:
    """Taylor coefficients in ``x = ar^2 - 1`` of ``g = ar (ar - F(x)) / x`` (module notes).

    ``ar sqrt(x) - asinh(sqrt x) = sqrt(x) (ar - F(x))`` with ``F = asinh(sqrt x)/sqrt x``,
    so ``g = sqrt(1 + x) * [(sqrt(1 + x) - F(x)) / x]``; the bracket has no cancellation.
    """
    s, f = _series_sqrt1p(n + 1), _series_asinh_ratio(n + 1)
    bracket = [s[k + 1] - f[k + 1] for k in range(n)]
    return _mul(s[:n], bracket)


def _series_of(u: tuple[int, int], p: tuple[Fraction, Fraction], r: tuple[Fraction, Fraction],
               n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Series of a component ``c U(x) + [p(x) + r(x) g(x)] / x`` (``p, r`` linear in x).

    ``U = u0 + u1 g`` (integers). Returns the float coefficients of ``U`` and of the
    bracket divided by ``x`` (whose constant term must vanish: checked).
    """
    g = _g_series(n + 1)
    U = [Fraction(u[1]) * gk for gk in g]
    U[0] += u[0]
    rg = [r[0] * g[k] + (r[1] * g[k - 1] if k else 0) for k in range(n + 1)]
    V = [rg[k] + (p[k] if k < 2 else 0) for k in range(n + 1)]
    if V[0] != 0:
        raise AssertionError("series of an Eshelby component: the 1/q term does not cancel")
    return (np.array([float(x) for x in U[:n]]), np.array([float(x) for x in V[1:n + 1]]))


_F = Fraction
#: (scale k, U, p, r) of each component ``[c U + (p + r g)/x] / (k d)``, from the closed
#: form of :func:`eshelby_components` with ``ar^2 = 1 + x``, ``c = 1 - 2 nu``, ``d = 1 - nu``
_COMPONENT_FORMS = {
    "s1111": (2, (1, -1), (_F(2), _F(3)), (_F(-3), _F(-3))),
    "s2222": (4, (0, 1), (_F(3, 2), _F(3, 2)), (_F(-9, 4), _F(0))),
    "s2233": (4, (0, -1), (_F(1, 2), _F(1, 2)), (_F(-3, 4), _F(0))),
    "s2211": (4, (0, -1), (_F(-2), _F(-2)), (_F(3), _F(3))),
    "s1122": (2, (-1, 1), (_F(-1), _F(0)), (_F(3, 2), _F(0))),
    "s2323": (4, (0, 1), (_F(1, 2), _F(1, 2)), (_F(-3, 4), _F(0))),
    "s1212": (8, (2, -1), (_F(-4), _F(-2)), (_F(6), _F(3))),   # doubled: integer U
}
_SERIES = {name: (k, *_series_of(u, p, r, SERIES_TERMS))
           for name, (k, u, p, r) in _COMPONENT_FORMS.items()}


def _polyval(coef: NDArray[np.float64], x: NDArray[np.float64]) -> NDArray[np.float64]:
    out = np.zeros_like(x)
    for c in coef[::-1]:
        out = out * x + c
    return out


def _g_closed(ar: NDArray[np.float64]) -> NDArray[np.float64]:
    """Closed form of ``g``: prolate (``arcsinh``) above 1, oblate (``arccos``) below."""
    q2 = (ar - 1.0) * (ar + 1.0)  # ar^2 - 1 without cancellation near 1
    q = np.sqrt(np.abs(q2))
    with np.errstate(divide="ignore", invalid="ignore"):
        prolate = ar / (q2 * q) * (ar * q - np.arcsinh(q))  # arccosh(ar) = arcsinh(q)
        oblate = ar / (q * q * q) * (np.arccos(np.minimum(ar, 1.0)) - ar * q)
    return np.where(q2 > 0.0, prolate, oblate)


def spheroid_g(ar: ArrayLike) -> NDArray[np.float64]:
    """The shape function ``g`` of a spheroid (thesis Eq. 2.117, as in the listing).

    ``g = ar / (ar^2 - 1)^(3/2) * (ar sqrt(ar^2 - 1) - arccosh(ar))`` for ``ar > 1``, its
    continuation ``ar (arccos ar - ar sqrt(1 - ar^2)) / (1 - ar^2)^(3/2)`` below 1, and the
    Taylor series within :data:`SERIES_BAND` of the sphere; ``g = 2/3`` at the sphere,
    ``-> 1`` for a long fibre and ``-> 0`` for a thin platelet.

    Parameters
    ----------
    ar : array_like
        Aspect ratio ``a1 / a2``, finite and > 0.
    """
    ar = np.asarray(ar, dtype=float)
    if not np.all(np.isfinite(ar)) or np.any(ar <= 0.0):
        raise ValueError(f"aspect ratio ar must be finite and > 0, got {ar}")
    x = (ar - 1.0) * (ar + 1.0)
    near = np.abs(x) < SERIES_BAND
    series = _polyval(np.array([float(c) for c in _g_series(SERIES_TERMS)]), x)
    return np.where(near, series, _g_closed(np.where(near, 2.0, ar)))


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
    """Eshelby components of a spheroid (thesis Eq. 2.116, listing form), any aspect ratio.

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
        Aspect ratio ``a1 / a2``, finite and > 0 (prolate above 1, sphere, oblate below).
    nu_m : array_like
        Matrix Poisson ratio in (-1, 0.5). Broadcast with ``ar``.

    Returns
    -------
    EshelbyComponents
    """
    ar, nu = _validate(ar, nu_m)
    ar, nu = np.broadcast_arrays(ar, nu)
    x = (ar - 1.0) * (ar + 1.0)
    near = np.abs(x) < SERIES_BAND
    safe = np.where(near, 2.0, ar)
    closed = _closed_components(safe, nu)
    d, c = 1.0 - nu, 1.0 - 2.0 * nu
    out = {}
    for name, (k, U, V) in _SERIES.items():
        series = (c * _polyval(U, x) + _polyval(V, x)) / (k * d)
        out[name] = np.where(near, series, closed[name])[()]
    return EshelbyComponents(**out)


def _closed_components(ar: NDArray[np.float64], nu: NDArray[np.float64]
                       ) -> dict[str, NDArray[np.float64]]:
    """The closed form of :func:`eshelby_components` (ill-conditioned near ``ar = 1``)."""
    g = _g_closed(ar)
    q = (ar - 1.0) * (ar + 1.0)
    a2 = ar * ar
    d = 1.0 - nu
    c = 1.0 - 2.0 * nu
    return dict(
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
    """Eshelby tensor ``S_ijkl`` of a spheroid with axis x1 (thesis Eq. 2.116-2.117).

    Parameters
    ----------
    ar : array_like
        Aspect ratio, finite and > 0 (module notes).
    nu_m : array_like
        Matrix Poisson ratio in (-1, 0.5).

    Returns
    -------
    ndarray, shape (..., 3, 3, 3, 3)
        Maps an eigenstrain tensor to the constrained strain tensor (thesis Eq. 2.94).
    """
    return eshelby_tensor_from_components(eshelby_components(ar, nu_m))
