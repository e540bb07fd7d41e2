"""Critical buckle aspect ratio of a fibre in shear (thesis Sec. 3.2, Eq. 3.1).

Forgacs & Mason (1959) relate the relative fibre stiffness to the aspect ratio ``rc`` above
which the axial compression of a fibre in shear buckles it:

    eta gamma_dot / E = (ln(2 rc) - 1.75) / (2 rc^4)                 (thesis Eq. 3.1)

The right-hand side is negative below ``rc = exp(1.75) / 2 ~ 2.88``, rises to its maximum
``2 exp(-8) ~ 6.71e-4`` at ``rc = exp(2) / 2 ~ 3.69`` (where ``4 (ln 2rc - 1.75) = 1``) and
then decreases to zero. So Eq. 3.1 has no solution for ``E / (eta gamma_dot)`` below
``exp(8) / 2 ~ 1490``; above it, the critical aspect ratio is the root on the decreasing
(right) branch, where ``rc`` grows with the stiffness.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array

__all__ = [
    "MAX_ASPECT_RATIO",
    "MAX_STIFFNESS_RATIO",
    "MIN_ASPECT_RATIO",
    "MIN_STIFFNESS_RATIO",
    "PEAK_ASPECT_RATIO",
    "buckling_rhs",
    "critical_aspect_ratio",
    "critical_stiffness",
]

#: aspect ratio at which the right-hand side of Eq. 3.1 peaks, ``exp(2) / 2``
PEAK_ASPECT_RATIO: float = math.exp(2.0) / 2.0
#: smallest ``E / (eta gamma_dot)`` for which Eq. 3.1 has a solution, ``exp(8) / 2``
MIN_STIFFNESS_RATIO: float = math.exp(8.0) / 2.0
#: largest ``rc`` of :func:`critical_stiffness` (``2 rc^4`` overflows near 5e76)
MAX_ASPECT_RATIO: float = 1e76
#: smallest ``rc`` of :func:`buckling_rhs` (``rc^4`` underflows near 1e-77)
MIN_ASPECT_RATIO: float = 1e-75
#: largest ``E / (eta gamma_dot)`` of :func:`critical_aspect_ratio` (its ``rc`` ~ 3e75)
MAX_STIFFNESS_RATIO: float = 1e300


def _scalar_or_array(x: NDArray[np.float64]) -> float | NDArray[np.float64]:
    return float(x) if x.ndim == 0 else x


def buckling_rhs(rc: ArrayLike) -> float | NDArray[np.float64]:
    """Right-hand side of thesis Eq. 3.1, ``(ln(2 rc) - 1.75) / (2 rc^4)``.

    Equals ``eta gamma_dot / E`` at the critical buckle aspect ratio.

    Parameters
    ----------
    rc : array_like
        Aspect ratio; finite and >= ``MIN_ASPECT_RATIO = 1e-75``.
    """
    rc = real_array(rc, "aspect ratio rc")
    if not np.all(np.isfinite(rc)) or np.any(rc < MIN_ASPECT_RATIO):
        raise ValueError(f"aspect ratio rc must be finite and >= {MIN_ASPECT_RATIO:g} (below, "
                         f"2 rc^4 underflows), got {rc}")
    return _scalar_or_array((np.log(2.0 * rc) - 1.75) / (2.0 * rc**4))


def _critical_aspect_ratio(x: float) -> float:
    if not (math.isfinite(x) and MIN_STIFFNESS_RATIO <= x <= MAX_STIFFNESS_RATIO):
        raise ValueError(
            "E_over_eta_gamma (E / (eta gamma_dot)) must be finite, >= "
            f"exp(8)/2 = {MIN_STIFFNESS_RATIO:.6g}, where thesis Eq. 3.1 starts to have a "
            f"solution (its right-hand side peaks at {2.0 / MIN_STIFFNESS_RATIO:.6g}), and <= "
            f"{MAX_STIFFNESS_RATIO:g} (above, rc^4 overflows), got {x!r}"
        )
    from scipy.optimize import brentq  # not at the top: the Snakefile imports this

    target = 1.0 / x

    def f(r: float) -> float:
        return (math.log(2.0 * r) - 1.75) / (2.0 * r**4) - target

    lo = PEAK_ASPECT_RATIO
    if f(lo) <= 0.0:  # at the threshold, to rounding
        return lo
    hi = 2.0 * lo
    while f(hi) > 0.0:
        hi *= 2.0
    return brentq(f, lo, hi, xtol=1e-14, rtol=4.0 * np.finfo(float).eps, maxiter=200)


def critical_aspect_ratio(E_over_eta_gamma: ArrayLike) -> float | NDArray[np.float64]:
    """Critical buckle aspect ratio ``rc`` for a relative stiffness (thesis Eq. 3.1).

    Solves ``buckling_rhs(rc) = eta gamma_dot / E`` with :func:`scipy.optimize.brentq` on the
    right branch ``rc >= exp(2)/2``. The thesis quotes ``rc = 21.13`` for
    ``E / (eta gamma_dot) = 2e5`` and ``rc = 4.75`` for ``2e3`` (Sec. 3.2, Figs. 3.1-3.2).

    Parameters
    ----------
    E_over_eta_gamma : array_like
        ``E / (eta gamma_dot)``; finite, >= ``MIN_STIFFNESS_RATIO = exp(8)/2 ~ 1490`` and
        <= ``MAX_STIFFNESS_RATIO = 1e300``.

    Returns
    -------
    float or ndarray
    """
    x = real_array(E_over_eta_gamma, "E_over_eta_gamma")
    out = np.array([_critical_aspect_ratio(float(v)) for v in x.reshape(-1)])
    return _scalar_or_array(out.reshape(x.shape))


def critical_stiffness(rc: ArrayLike) -> float | NDArray[np.float64]:
    """Relative stiffness ``E / (eta gamma_dot)`` whose critical aspect ratio is ``rc``.

    The inverse of :func:`critical_aspect_ratio`: ``2 rc^4 / (ln(2 rc) - 1.75)`` (thesis
    Eq. 3.1), on the right branch only.

    Parameters
    ----------
    rc : array_like
        Critical aspect ratio; finite, >= ``PEAK_ASPECT_RATIO = exp(2)/2 ~ 3.69`` and
        <= ``MAX_ASPECT_RATIO = 1e76``.
    """
    rc = real_array(rc, "critical aspect ratio rc")
    if not np.all(np.isfinite(rc)) or np.any(rc < PEAK_ASPECT_RATIO) or np.any(
            rc > MAX_ASPECT_RATIO):
        raise ValueError(
            f"critical aspect ratio rc must be finite and >= exp(2)/2 = {PEAK_ASPECT_RATIO:.6g} "
            f"(the branch of thesis Eq. 3.1 where rc increases with stiffness) and <= "
            f"{MAX_ASPECT_RATIO:g} (above, 2 rc^4 overflows), got {rc}"
        )
    return _scalar_or_array(2.0 * rc**4 / (np.log(2.0 * rc) - 1.75))
