"""The linearised elastica in planar extension: base state, perturbation operator, groups.

Lengths are scaled with the fibre length ``L`` (arclength ``s`` in ``[-1/2, 1/2]``), times
with ``1 / eps_dot``. With the fibre along the compressional axis ``x1`` of
``u = eps_dot (-x1, x2, 0)`` and the local drag law
``f = [zeta_par t t + zeta_perp (I - t t)] (u - X_t)`` (force per length on the fibre):

* base state. The straight fibre does not move; the axial balance ``T_s + zeta_par u_par
  = 0`` with ``u_par = -eps_dot s`` and ``T = 0`` at both free ends gives the compressive
  tension ``T(s) = zeta_par eps_dot (s^2 - L^2 / 4) / 2``;
* perturbation. A small transverse displacement ``h(s, t)`` along ``x2`` obeys the
  transverse balance
  ``zeta_perp (h_t - eps_dot h) = -B h_ssss + (T h_s)_s + (zeta_perp - zeta_par) eps_dot s h_s``,
  where the last term is the axial drag ``T_s`` acting through the tilt ``h_s`` of the
  tangent with the anisotropic mobility (it vanishes for isotropic drag). Free ends:
  ``h_ss = h_sss = 0`` (no moment; no shear force, since ``T = 0`` there).

Dimensionless, with ``mu = zeta_perp eps_dot L^4 / B`` and ``r = zeta_par / zeta_perp``,
the growth rate ``sigma`` (in units of ``eps_dot``) of a mode ``h = exp(sigma t) phi(s)``
is an eigenvalue of

    sigma phi = phi + s phi' + (r / 2) (s^2 - 1/4) phi'' - phi'''' / mu,

``phi'' = phi''' = 0`` at ``s = +-1/2``. The coefficient of ``phi'`` is ``s`` whatever
``r`` is: ``T_s = r s`` from the tension and ``(1 - r) s`` from the anisotropy add up.
Rigid motions are exact eigenfunctions for every ``mu`` and ``r``: a translation
``phi = 1`` grows at ``sigma = 1`` (the fluid carries it off the axis) and a rotation
``phi = s`` at ``sigma = 2`` (Jeffery's ``2 lambda eps_dot`` with ``lambda = 1`` for a
slender body). Every other eigenfunction bends the fibre. As ``mu -> 0`` the bending
rates tend to ``-k_n^4 / mu`` with ``k_n`` the free-free beam wavenumbers
(``cos k cosh k = 1``).

The compressional quarter of simple shear. A straight fibre at angle ``theta`` to the
flow direction of ``v1 = gamma_dot x2`` feels the axial strain rate
``p . D p = (gamma_dot / 2) sin 2 theta``; the shear rate's other parts (vorticity and the
off-diagonal strain in the fibre's frame) only move the straight fibre rigidly at linear
order. Its bending modes at that instant are those above with
``eps_dot = -(gamma_dot / 2) sin 2 theta``, largest, ``gamma_dot / 2``, on the
compressional axis ``theta = 3 pi / 4``: there ``mu = zeta_perp gamma_dot L^4 / (2 B)``
(:func:`shear_mu`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: growth rates of the rigid motions, translation (phi = 1) and rotation (phi = s)
RIGID_RATES: tuple[float, float] = (1.0, 2.0)


def _positive(name: str, value: object, accepted: str = "finite and > 0") -> float:
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, {accepted}; got {value!r}") from None
    if not (math.isfinite(x) and x > 0.0):
        raise ValueError(f"{name} must be {accepted}, got {value!r}")
    return x


@dataclass(frozen=True)
class ElasticaProblem:
    """The dimensionless perturbation problem (module docstring).

    Parameters
    ----------
    mu : float
        ``zeta_perp eps_dot L^4 / B``; finite, > 0.
    drag_ratio : float
        ``r = zeta_par / zeta_perp``; finite, > 0 (1: isotropic bead drag; 1/2: local
        slender-body theory).
    """

    mu: float
    drag_ratio: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "mu", _positive("mu", self.mu))
        object.__setattr__(self, "drag_ratio", _positive("drag_ratio", self.drag_ratio))

    def coefficients(self, s: ArrayLike) -> tuple[NDArray[np.float64], ...]:
        """Coefficients ``(c0, c1, c2, c4)`` of the operator at the points ``s``.

        ``sigma phi = c0 phi + c1 phi' + c2 phi'' + c4 phi''''`` with ``c0 = 1``,
        ``c1 = s``, ``c2 = (r / 2)(s^2 - 1/4)`` (the tension, ``T / (zeta_perp eps_dot
        L^2)``) and ``c4 = -1 / mu``, each an array of the shape of ``s``.
        """
        s = np.asarray(s, dtype=np.float64)
        ones = np.ones_like(s)
        return (ones, s.copy(), tension(s, self.drag_ratio), -ones / self.mu)


#: the two parity classes of modes: ``phi(-s) = phi(s)`` (C, W, ... shapes and the
#: translation) and ``phi(-s) = -phi(s)`` (S shapes and the rotation)
PARITIES: tuple[str, ...] = ("even", "odd")


def parity_basis(m: int, parity: str) -> NDArray[np.float64]:
    """Columns ``e_j +- e_{m-1-j}`` spanning the ``parity`` vectors of length ``m``."""
    if parity not in PARITIES:
        raise ValueError(f"parity must be one of {PARITIES}, got {parity!r}")
    sign = 1.0 if parity == "even" else -1.0
    half = m // 2
    P = np.zeros((m, half + (m % 2 if parity == "even" else 0)))
    for j in range(half):
        P[j, j] = 1.0
        P[m - 1 - j, j] = sign
    if m % 2 == 1 and parity == "even":
        P[half, half] = 1.0
    return P


def parity_block(L: NDArray[np.float64], parity: str) -> NDArray[np.float64]:
    """The block of ``L`` acting on the ``parity`` subspace of a grid symmetric about ``s = 0``.

    ``L`` acts on values at points ``s_j`` with ``s_{m-1-j} = -s_j`` and commutes with
    that reflection (the operator is invariant under ``s -> -s``). With ``P`` of
    :func:`parity_basis`, the block is ``(P^T P)^{-1} P^T L P``; its eigenvalues are
    those of ``L`` whose eigenvectors have that parity.
    """
    P = parity_basis(L.shape[0], parity)
    return np.linalg.solve(P.T @ P, P.T @ (L @ P))


def sort_rates(sigma: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Growth rates ordered by real part, largest first."""
    return sigma[np.argsort(-sigma.real, kind="stable")]


def tension(s: ArrayLike, drag_ratio: float = 1.0) -> NDArray[np.float64]:
    """Base-state tension ``T / (zeta_perp eps_dot L^2) = (r / 2)(s^2 - 1/4)``.

    From ``T_s = zeta_par eps_dot s`` with ``T = 0`` at ``s = +-1/2``; negative
    (compressive) inside, most compressed at the middle, ``-r / 8``.
    """
    r = _positive("drag_ratio", drag_ratio)
    s = np.asarray(s, dtype=np.float64)
    return 0.5 * r * (s * s - 0.25)


def shear_mu(zeta_perp: float, shear_rate: float, length: float, bending_stiffness: float
             ) -> float:
    """``mu`` of a straight fibre on the compressional axis of simple shear.

    ``mu = zeta_perp (gamma_dot / 2) L^4 / B`` (module docstring): the axial strain rate
    there is half the shear rate.
    """
    for name, v in (("zeta_perp", zeta_perp), ("shear_rate", shear_rate), ("length", length),
                    ("bending_stiffness", bending_stiffness)):
        _positive(name, v)
    return zeta_perp * 0.5 * shear_rate * length**4 / bending_stiffness


def free_free_wavenumbers(n: int) -> NDArray[np.float64]:
    """The first ``n`` positive roots of ``cos k cosh k = 1`` (free-free beam, unit length).

    4.7300, 7.8532, 10.9956, ...; the ``n``-th lies within ``1e-3`` of ``(n + 1/2) pi``
    from the third on. Used for the ``mu -> 0`` limit ``sigma_n -> -k_n^4 / mu``.
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n (number of wavenumbers) must be an integer >= 1, got {n!r}")

    def f(k: float) -> float:
        # cos k - 1 / cosh k, which has the same roots and no overflow
        return math.cos(k) - 1.0 / math.cosh(k)

    from scipy.optimize import brentq  # not at the top: the Snakefile imports this

    roots = []
    for m in range(1, n + 1):
        centre = (m + 0.5) * math.pi
        roots.append(brentq(f, centre - 0.5, centre + 0.5, xtol=1e-15))
    return np.array(roots)
