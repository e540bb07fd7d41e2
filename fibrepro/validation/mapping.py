"""The rod chain as a slender elastica: drag per length, bending stiffness, ``mu``.

In the units of :mod:`fibrepro.rodchain.parameters` (lengths ``a``, times
``1 / gamma_dot``, forces ``pi eta a^2 gamma_dot``), a chain of ``Nr`` rods of ``N``
beads has contour length ``L = 2 N Nr`` and:

* drag per length. Rod ``i`` feels ``6 N (kappa . r_i - v_i)`` (Eq. 2.73): ``N`` beads of
  Stokes drag ``6 pi eta a`` each, no hydrodynamic interaction, whichever way the rod
  moves. Over the rod's length ``2 N`` that is ``zeta_perp = zeta_par = 3`` (``3 pi
  eta``): isotropic, drag ratio ``r = 1``. A slender cylinder's is about ``1/2``.
* rotational drag. ``-2 N^3 (omega_i - omega_inf)`` (Eq. 2.74) is exactly the second
  moment of that line drag over one rod, ``3 (2 N)^3 / 12``: the rods' own rotation is
  resisted as a continuous line of drag would resist it. What the chain lacks is the
  torque that the straining part of the flow puts on each rod, ``2 N^3 p x (D p)`` for a
  line of drag; that missing strain torque is why the rigid chain's Jeffery factor is
  ``1 - 1/Nr^2`` rather than 1 (:mod:`fibrepro.rodchain.rigid_limit`), and in planar
  extension it slows the rigid rotation from ``2 eps_dot`` to ``2 (1 - 1/Nr^2) eps_dot``.
  It is an ``O(1/Nr^2)`` error of the chain's strain coupling, bending modes included.
* bending stiffness. The joint torque is ``k_b`` times the joint angle (Eq. 2.75) and the
  joints are ``2 N`` apart, so the moment per curvature is ``B = 2 N k_b``; with
  ``k_b = E / (eta gamma_dot) / (8 N)`` (:attr:`RodChainParameters.bending_constant`)
  ``B = E / (4 eta gamma_dot)``, i.e. ``E pi a^4 / 4 = E I``, in units of
  ``pi eta gamma_dot a^4``.

So ``mu = zeta_perp eps_dot L^4 / B = 3 eps_dot (2 N Nr)^4 / (E / 4) = 192 eps_dot
(N Nr)^4 / E``, with ``E`` the dimensionless stiffness and ``eps_dot`` the compression
rate in units of the time scale's rate. On the compressional axis of simple shear
``eps_dot = 1/2`` and ``mu = 96 ar^4 / E`` (``ar = N Nr``).

Under the slender-body drag law of the corrected variant (:mod:`fibrepro.rodchain.drag`)
the drag per length is ``zeta_perp = 4 / (ln 2ar + 1/2)`` across and ``zeta_par =
2 / (ln 2ar - 1/2)`` along, drag ratio ``r(ar)`` (0.70 at ``ar = 10``, tending to 1/2),
and ``mu = 4 zeta_perp eps_dot L^4 / E`` (:func:`drag_per_length`, ``drag_law=``
arguments below). Each rod then feels the strain torque, so the chain's rigid rotation
in planar extension is ``2 lambda`` with the Jeffery factor of
:func:`fibrepro.rodchain.rigid_limit.slender_chain_shape_factor`, short of 2 only by the
rods' thickness resistance ``c_t``.
"""

from __future__ import annotations

import math

from fibrepro.rodchain.drag import check_drag_law, slender_body_coefficients
from fibrepro.rodchain.parameters import RodChainParameters

#: the chain's drag per length across and along, in units of ``pi eta`` (Eq. 2.73)
DRAG_PER_LENGTH: float = 3.0
#: its drag ratio ``zeta_par / zeta_perp``
DRAG_RATIO: float = 1.0


def _positive(name: str, value: float) -> float:
    x = float(value)
    if not (math.isfinite(x) and x > 0.0):
        raise ValueError(f"{name} must be finite and > 0, got {value!r}")
    return x


def contour_length(params: RodChainParameters) -> float:
    """``L = 2 N Nr`` fibre radii."""
    return 2.0 * params.N * params.Nr


def bending_stiffness(params: RodChainParameters) -> float:
    """``B = 2 N k_b = E / (4 eta gamma_dot)`` in ``pi eta gamma_dot a^4`` (module docstring)."""
    return 2.0 * params.N * params.bending_constant


def rod_rotational_drag(N: int) -> float:
    """``2 N^3`` (Eq. 2.74), equal to ``DRAG_PER_LENGTH (2 N)^3 / 12``."""
    return 2.0 * N**3


def drag_per_length(aspect_ratio: float, drag_law: str = "beads") -> tuple[float, float]:
    """``(zeta_par, zeta_perp)`` of the chain in ``pi eta``, by drag law (module docstring)."""
    if check_drag_law(drag_law) == "beads":
        return DRAG_PER_LENGTH, DRAG_PER_LENGTH
    return slender_body_coefficients(aspect_ratio)


def drag_ratio(aspect_ratio: float, drag_law: str = "beads") -> float:
    """``zeta_par / zeta_perp`` of the chain: 1 for the beads, ``r(ar)`` for slender-body drag."""
    par, perp = drag_per_length(aspect_ratio, drag_law)
    return par / perp


def chain_mu(params: RodChainParameters, strain_rate: float = 1.0) -> float:
    """``mu = zeta_perp eps_dot L^4 / B`` of the chain, ``eps_dot = strain_rate`` in flow units.

    ``zeta_perp`` that of ``params.drag_law`` (:func:`drag_per_length`).
    """
    eps = _positive("strain_rate", strain_rate)
    _, perp = drag_per_length(params.aspect_ratio, params.drag_law)
    return perp * eps * contour_length(params) ** 4 / bending_stiffness(params)


def stiffness_for_mu(mu: float, Nr: int, N: int = 1, strain_rate: float = 1.0,
                     drag_law: str = "beads") -> float:
    """The dimensionless stiffness ``E / (eta gamma_dot)`` that gives the chain ``mu``.

    ``E = 4 zeta_perp eps_dot (2 N Nr)^4 / mu`` (``192 eps_dot (N Nr)^4 / mu`` for the
    beads), the inverse of :func:`chain_mu`.
    """
    mu = _positive("mu", mu)
    eps = _positive("strain_rate", strain_rate)
    if isinstance(Nr, bool) or not isinstance(Nr, int) or Nr < 1:
        raise ValueError(f"Nr must be an integer >= 1, got {Nr!r}")
    if isinstance(N, bool) or not isinstance(N, int) or N < 1:
        raise ValueError(f"N must be an integer >= 1, got {N!r}")
    _, perp = drag_per_length(float(N * Nr), drag_law)
    return 4.0 * perp * eps * (2.0 * N * Nr) ** 4 / mu


def rigid_rotation_rate(Nr: int) -> float:
    """Rate of the straight chain's rigid rotation off the compressional axis, ``2 (1 - 1/Nr^2)``.

    In units of ``eps_dot`` (module docstring); the continuum's is 2.
    """
    if isinstance(Nr, bool) or not isinstance(Nr, int) or Nr < 1:
        raise ValueError(f"Nr must be an integer >= 1, got {Nr!r}")
    return 2.0 * (1.0 - 1.0 / Nr**2)
