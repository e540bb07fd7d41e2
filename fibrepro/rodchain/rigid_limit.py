"""The rigid limit of the rod chain: the Jeffery orbit of a straight chain of rods.

A straight rod chain that cannot bend turns as one rigid body. Its Jeffery shape factor
follows from the two resistances the model gives it (thesis Eqs. 2.73-2.74), with no
hydrodynamic interaction between beads or rods:

* each rod's centre, at distance ``s_i = 2 N (i - (Nr + 1)/2)`` from the fibre centre,
  feels the translational drag ``6 N (kappa . r_i - v_i)`` (Eq. 2.73);
* each rod resists rotation relative to the fluid with ``-2 N^3 (omega_i - omega_inf)``
  (Eq. 2.74), but has no term coupling it to the rate of strain.

Balancing the torques about the centre in the overdamped limit, the straining flow acts
only through the centre drags, ``6 N sum s_i^2 = 2 N^3 Nr (Nr^2 - 1)``, while rotation is
resisted by those plus the rods' own ``2 N^3 Nr``, a total of ``2 N^3 Nr^3``. The ratio is
the shape factor of Jeffery's equation,

    lambda = (Nr^2 - 1) / Nr^2,

so the straight chain moves on Jeffery orbits with the effective aspect ratio
``ae = sqrt((1 + lambda) / (1 - lambda)) = sqrt(2 Nr^2 - 1)``, whatever the number of
beads per rod ``N``. The thesis compares the chain with Eq. 2.10 evaluated at
``ae = 1.24 ar / sqrt(ln ar)`` (Eq. 2.8), the equivalent ellipsoid of a *cylinder*; the
chain is not that cylinder, and its period is longer (for Nr = 10: 89.1 against 52.1).
A single rod (Nr = 1) has lambda = 0 and simply spins with the vorticity, like a sphere.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _rods(Nr: ArrayLike) -> NDArray[np.float64]:
    n = np.asarray(Nr, dtype=float)
    if not np.all(np.isfinite(n)) or np.any(n < 1) or np.any(n != np.round(n)):
        raise ValueError(f"Nr (number of rods) must be an integer >= 1, got {Nr!r}")
    return n


def chain_shape_factor(Nr: ArrayLike) -> float | NDArray[np.float64]:
    """Jeffery shape factor of a rigid straight rod chain, ``(Nr^2 - 1) / Nr^2``."""
    n = _rods(Nr)
    out = (n**2 - 1.0) / n**2
    return float(out) if out.ndim == 0 else out


def chain_effective_aspect_ratio(Nr: ArrayLike) -> float | NDArray[np.float64]:
    """Effective aspect ratio of a rigid straight rod chain, ``sqrt(2 Nr^2 - 1)``."""
    n = _rods(Nr)
    out = np.sqrt(2.0 * n**2 - 1.0)
    return float(out) if out.ndim == 0 else out


def chain_period(Nr: ArrayLike, shear_rate: float = 1.0) -> float | NDArray[np.float64]:
    """Jeffery period (thesis Eq. 2.10) of the rigid chain; for Nr = 1, the spin period."""
    ae = np.asarray(chain_effective_aspect_ratio(Nr))
    if not (math.isfinite(shear_rate) and shear_rate > 0):
        raise ValueError(f"shear_rate must be finite and > 0, got {shear_rate!r}")
    out = 2.0 * np.pi * (ae + 1.0 / ae) / shear_rate
    return float(out) if out.ndim == 0 else out
