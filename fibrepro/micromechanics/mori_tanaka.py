"""Mori-Tanaka stiffness of aligned spheroids (fibres, spheres, platelets), from tensors.

The second, independent route to the Tandon-Weng lamina (thesis Section 2.4.1.2 and
2.4.1.5): it builds the strain-concentration tensors from the Eshelby tensor and the phase
stiffnesses by matrix algebra in Mandel form, sharing nothing with
:mod:`fibrepro.micromechanics.tandon_weng` but the Eshelby tensor itself.

* Eq. 2.95: ``C = Cm + Vf (Cf - Cm) A``
* Eq. 2.99: ``A_dil = [I + E Sm (Cf - Cm)]^-1`` (``E`` Eshelby, ``Sm = Cm^-1``)
* Eq. 2.105: ``A_MT = A_dil [(1 - Vf) I + Vf A_dil]^-1``
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .eshelby import eshelby_tensor
from .tandon_weng import Constituents, LaminaConstants
from .voigt import isotropic_stiffness, mandel_to_voigt, tensor_to_mandel, voigt_to_mandel


def dilute_concentration(
    eshelby_mandel: ArrayLike, Cm_mandel: ArrayLike, Cf_mandel: ArrayLike
) -> NDArray[np.float64]:
    """Dilute (Eshelby) strain concentration ``[I + E Sm (Cf - Cm)]^-1`` (thesis Eq. 2.99).

    All arguments and the result are Mandel 6x6 matrices (stacks allowed).
    """
    E = np.asarray(eshelby_mandel, dtype=float)
    Cm = np.asarray(Cm_mandel, dtype=float)
    Cf = np.asarray(Cf_mandel, dtype=float)
    Sm = np.linalg.inv(Cm)
    return np.linalg.inv(np.eye(6) + E @ Sm @ (Cf - Cm))


def mori_tanaka_concentration(A_dilute: ArrayLike, Vf: ArrayLike) -> NDArray[np.float64]:
    """Mori-Tanaka strain concentration ``A_dil [(1 - Vf) I + Vf A_dil]^-1`` (Eq. 2.105)."""
    A = np.asarray(A_dilute, dtype=float)
    v = np.asarray(Vf, dtype=float)[..., None, None]
    return A @ np.linalg.inv((1.0 - v) * np.eye(6) + v * A)


def mori_tanaka_stiffness_mandel(
    Cm_mandel: ArrayLike, Cf_mandel: ArrayLike, eshelby_mandel: ArrayLike, Vf: ArrayLike
) -> NDArray[np.float64]:
    """Mori-Tanaka stiffness ``Cm + Vf (Cf - Cm) A_MT`` (thesis Eq. 2.95), Mandel form.

    Valid for any phase stiffnesses and Eshelby tensor given in Mandel form; the Eshelby
    tensor must belong to the matrix ``Cm``.
    """
    Cm = np.asarray(Cm_mandel, dtype=float)
    Cf = np.asarray(Cf_mandel, dtype=float)
    A_mt = mori_tanaka_concentration(dilute_concentration(eshelby_mandel, Cm, Cf), Vf)
    v = np.asarray(Vf, dtype=float)[..., None, None]
    return Cm + v * (Cf - Cm) @ A_mt


def mori_tanaka_stiffness(phases: Constituents) -> NDArray[np.float64]:
    """Voigt 6x6 Mori-Tanaka stiffness of isotropic spheroids aligned with x1 (any ``ar > 0``).

    Parameters
    ----------
    phases : Constituents
        The phases, volume fraction in [0, 1] (``0`` gives the matrix, ``1`` the fibre)
        and aspect ratio (Eshelby tensor of
        :func:`fibrepro.micromechanics.eshelby.eshelby_tensor`).

    Returns
    -------
    ndarray, shape (..., 6, 6)
        Symmetric, acting on engineering strains (module conventions of
        :mod:`fibrepro.micromechanics.voigt`).
    """
    Ef, nu_f, Em, nu_m, Vf, ar = phases.checked(upper_closed=True)
    Cm = voigt_to_mandel(isotropic_stiffness(Em, nu_m))
    Cf = voigt_to_mandel(isotropic_stiffness(Ef, nu_f))
    E = tensor_to_mandel(eshelby_tensor(ar, nu_m))
    C = mori_tanaka_stiffness_mandel(Cm, Cf, E, Vf)
    return mandel_to_voigt(C)


def engineering_constants_transverse(S_voigt: ArrayLike) -> LaminaConstants:
    """Lamina constants read from a Voigt compliance with fibre axis x1.

    ``E11 = 1/S11``, ``E22 = 1/S22``, ``G12 = 1/S66``, ``G23 = 1/S44``,
    ``nu12 = -S12/S11``, ``nu23 = -S23/S22``.
    """
    S = np.asarray(S_voigt, dtype=float)
    return LaminaConstants(
        E11=1.0 / S[..., 0, 0],
        E22=1.0 / S[..., 1, 1],
        G12=1.0 / S[..., 5, 5],
        G23=1.0 / S[..., 3, 3],
        nu12=-S[..., 0, 1] / S[..., 0, 0],
        nu23=-S[..., 1, 2] / S[..., 1, 1],
    )


def mori_tanaka_constants(phases: Constituents) -> LaminaConstants:
    """Lamina constants of the Mori-Tanaka compliance (independent of Eq. 2.106-2.114)."""
    C = mori_tanaka_stiffness(phases)
    return engineering_constants_transverse(np.linalg.inv(C))
