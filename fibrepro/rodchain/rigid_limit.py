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

Slender-body drag (:mod:`fibrepro.rodchain.drag`, drag law ``"slender_body"``). Rod ``i``
now also feels the strain torque ``R_line p x (D p)`` with ``R_line = zeta_perp l^3 / 12``
(``l = 2 N``), and resists rotation across its axis with ``R_line + c_t l``. The centre
drags, ``l zeta_perp (I - p p)(kappa . r_i - v_i)``, act through ``l zeta_perp sum s_i^2``
on rotation and strain alike (the axial drag exerts no torque on a straight chain). The
strain is resisted through ``l zeta_perp sum s_i^2 + Nr R_line = zeta_perp L^3 / 12``,
the second moment of the line drag over the whole fibre (``L = 2 N Nr``), and rotation
through that plus ``Nr c_t l = c_t L``, so

    lambda = 1 / (1 + 12 c_t / (zeta_perp L^2)),
    ae^2 = (1 + lambda) / (1 - lambda) = 1 + (8 / (3 c_t)) ar^2 / (ln(2 ar) + 1/2),

with ``zeta_perp = 4 / (ln(2 ar) + 1/2)`` and ``ar = N Nr``: it depends on the aspect
ratio only, not on how the fibre is cut into rods. With ``c_t = 8 / (3 * 1.24^2)``,
``ae^2 = 1 + 1.24^2 ar^2 / (ln(2 ar) + 1/2)``, against Eq. 2.8's ``1.24^2 ar^2 / ln ar``:
the ratio of the two tends to 1 as ``ar`` grows, as ``ln ar / (ln ar + ln 2 + 1/2)``,
slowly (at ``ar = 10`` the chain's ``ae`` is 0.81 of Eq. 2.8's).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .drag import THICKNESS_ROTATION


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


def _aspect(aspect_ratio: ArrayLike) -> NDArray[np.float64]:
    ar = np.asarray(aspect_ratio, dtype=float)
    if not np.all(np.isfinite(ar)) or np.any(ar < 1):
        raise ValueError(f"aspect_ratio must be finite and >= 1, got {aspect_ratio!r}")
    return ar


def slender_chain_shape_factor(aspect_ratio: ArrayLike) -> float | NDArray[np.float64]:
    """Jeffery factor of the rigid straight chain under slender-body drag (module docstring).

    ``1 / (1 + 12 c_t / (zeta_perp L^2)) = 1 / (1 + 3 c_t (ln(2 ar) + 1/2) / (4 ar^2))``.
    """
    ar = _aspect(aspect_ratio)
    out = 1.0 / (1.0 + 0.75 * THICKNESS_ROTATION * (np.log(2.0 * ar) + 0.5) / ar**2)
    return float(out) if out.ndim == 0 else out


def slender_chain_effective_aspect_ratio(aspect_ratio: ArrayLike
                                         ) -> float | NDArray[np.float64]:
    """``sqrt(1 + (8 / (3 c_t)) ar^2 / (ln(2 ar) + 1/2))``, the rigid chain's ``ae``."""
    ar = _aspect(aspect_ratio)
    out = np.sqrt(1.0 + 8.0 / (3.0 * THICKNESS_ROTATION) * ar**2 / (np.log(2.0 * ar) + 0.5))
    return float(out) if out.ndim == 0 else out


def slender_chain_period(aspect_ratio: ArrayLike, shear_rate: float = 1.0
                         ) -> float | NDArray[np.float64]:
    """Jeffery period (thesis Eq. 2.10) of the rigid chain under slender-body drag."""
    ae = np.asarray(slender_chain_effective_aspect_ratio(aspect_ratio))
    if not (math.isfinite(shear_rate) and shear_rate > 0):
        raise ValueError(f"shear_rate must be finite and > 0, got {shear_rate!r}")
    out = 2.0 * np.pi * (ae + 1.0 / ae) / shear_rate
    return float(out) if out.ndim == 0 else out
