"""Homogeneous flows in the thesis's conventions: the velocity gradient and its parts.

Conventions (pinned by ``tests/test_jeffery.py``)
-------------------------------------------------
* The velocity gradient is ``kappa[i, j] = d v_i / d x_j``, so the fluid velocity at ``x`` is
  ``v = kappa @ x``. This is the reading of the thesis's listing (Appendix A 1.1 sets
  ``kappa = [0 0 1; 0 0 0; 0 0 0]`` and the drag in Appendix A 1.2 uses ``kappa * r`` as the
  fluid velocity at ``r``) and of thesis Sec. 3.2, which states the flow as
  ``v1 = gamma_dot * x3, v2 = v3 = 0``.
* Every result of the thesis uses that simple shear: flow along x1, velocity gradient along
  x3, vorticity along x2 (thesis Sec. 3.2 and Sec. 4.3, which name x2 the vorticity
  direction; Eq. 2.9's text calls the same axis "y").
* ``D = (kappa + kappa^T) / 2`` and ``W = (kappa - kappa^T) / 2``. The text after thesis
  Eq. 2.8 prints both without the factor 1/2; the listing (Appendix A 1.1) has it, and only
  with it does ``sqrt(2 tr D^2)`` (the shear rate under Eq. 2.10) return ``gamma_dot`` for
  the simple shear above. The project uses the factor 1/2 (see the book's errata page).
* The fluid's angular velocity is ``omega = curl(v) / 2``, and ``W @ p == cross(omega, p)``.
  For the simple shear above ``omega = [0, +gamma_dot / 2, 0]`` (the listing's
  ``omega_inf``, Appendix A 1.1, is the same formula).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _as_gradient(kappa: ArrayLike) -> NDArray[np.float64]:
    """Return ``kappa`` as a finite float (3, 3) array or raise ValueError."""
    kappa = np.asarray(kappa, dtype=float)
    if kappa.shape != (3, 3):
        raise ValueError(f"velocity gradient kappa must have shape (3, 3), got {kappa.shape}")
    if not np.all(np.isfinite(kappa)):
        raise ValueError(f"velocity gradient kappa must be finite, got {kappa.tolist()}")
    return kappa


def simple_shear_gradient(shear_rate: float = 1.0) -> NDArray[np.float64]:
    """Velocity gradient of the thesis's simple shear ``v1 = gamma_dot * x3, v2 = v3 = 0``.

    Thesis Sec. 3.2 (flow of every result) and Eq. 4.5 / Appendix A 1.1 (``kappa``).

    Parameters
    ----------
    shear_rate : float
        ``gamma_dot``; any finite real (a negative value reverses the flow direction).

    Returns
    -------
    ndarray, shape (3, 3)
        ``kappa`` with ``kappa[0, 2] = gamma_dot`` and all other entries zero.
    """
    gamma_dot = float(shear_rate)
    if not np.isfinite(gamma_dot):
        raise ValueError(f"shear_rate must be a finite real number, got {shear_rate!r}")
    kappa = np.zeros((3, 3))
    kappa[0, 2] = gamma_dot
    return kappa


def planar_extension_gradient(strain_rate: float = 1.0) -> NDArray[np.float64]:
    """Velocity gradient of planar extension ``v = eps_dot (-x1, x2, 0)``.

    Compression along x1, extension along x2, nothing along x3; irrotational, with
    ``shear_rate(kappa) = 2 |eps_dot|``. The flow of the buckling problem of
    :mod:`fibrepro.elastica` (a fibre along x1 is compressed). Not used by the thesis.

    Parameters
    ----------
    strain_rate : float
        ``eps_dot``; any finite real (negative: extension along x1).
    """
    eps = float(strain_rate)
    if not np.isfinite(eps):
        raise ValueError(f"strain_rate must be a finite real number, got {strain_rate!r}")
    return eps * np.diag([-1.0, 1.0, 0.0])


def rate_of_strain(kappa: ArrayLike) -> NDArray[np.float64]:
    """Rate-of-deformation tensor ``D = (kappa + kappa^T) / 2``.

    Thesis text after Eq. 2.8 (printed without the 1/2; the listing, Appendix A 1.1, has it).

    Parameters
    ----------
    kappa : array_like, shape (3, 3)
        Velocity gradient, ``kappa[i, j] = d v_i / d x_j``; finite.
    """
    kappa = _as_gradient(kappa)
    return 0.5 * (kappa + kappa.T)


def vorticity_tensor(kappa: ArrayLike) -> NDArray[np.float64]:
    """Vorticity (spin) tensor ``W = (kappa - kappa^T) / 2``.

    Thesis text after Eq. 2.8 (where it is called Omega, printed without the 1/2; the
    listing, Appendix A 1.1, has it). ``W @ p == cross(vorticity_vector(kappa), p)``.

    Parameters
    ----------
    kappa : array_like, shape (3, 3)
        Velocity gradient, ``kappa[i, j] = d v_i / d x_j``; finite.
    """
    kappa = _as_gradient(kappa)
    return 0.5 * (kappa - kappa.T)


def vorticity_vector(kappa: ArrayLike) -> NDArray[np.float64]:
    """Angular velocity of the fluid, ``omega = curl(v) / 2``.

    ``omega = [k32 - k23, k13 - k31, k21 - k12] / 2`` in terms of ``kappa[i, j] = d v_i/d x_j``
    (the listing's ``omega_inf``, Appendix A 1.1). For :func:`simple_shear_gradient`
    ``omega = [0, +gamma_dot / 2, 0]``: the fluid turns about +x2, carrying x3 towards x1.

    Parameters
    ----------
    kappa : array_like, shape (3, 3)
        Velocity gradient; finite.

    Returns
    -------
    ndarray, shape (3,)
    """
    kappa = _as_gradient(kappa)
    return 0.5 * np.array(
        [kappa[2, 1] - kappa[1, 2], kappa[0, 2] - kappa[2, 0], kappa[1, 0] - kappa[0, 1]]
    )


def shear_rate(kappa: ArrayLike) -> float:
    """Scalar shear rate ``gamma_dot = sqrt(2 D:D)`` (thesis, under Eq. 2.10).

    ``D:D = tr(D^2)`` because ``D`` is symmetric. Equals ``|gamma_dot|`` for
    :func:`simple_shear_gradient`.

    Parameters
    ----------
    kappa : array_like, shape (3, 3)
        Velocity gradient; finite.
    """
    d = rate_of_strain(kappa)
    return float(np.sqrt(2.0 * np.sum(d * d)))
