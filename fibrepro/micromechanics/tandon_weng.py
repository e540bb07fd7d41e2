"""Tandon-Weng elastic constants of a unidirectional short-fibre lamina.

Thesis Section 2.4.1.5, Eq. 2.106-2.117 (Tandon & Weng 1984, in the closed form of Tucker
& Liang 1999); the thesis's own implementation is listing App. B 2.3. The inclusions are
aligned spheroids with axis x1, so the lamina is transversely isotropic about x1: fibres
(prolate, ``ar > 1``) as in the thesis, and also spheres (``ar = 1``) and platelets
(oblate, ``ar < 1``), for which the same Mori-Tanaka algebra holds with the Eshelby tensor
of :mod:`fibrepro.micromechanics.eshelby` (exact at and near the sphere).

Where the printed equations and the listing disagree this module follows the listing,
each choice being checked against the independent Mori-Tanaka computation of
:mod:`fibrepro.micromechanics.mori_tanaka`:

* Eq. 2.106: ``E11`` divides ``A1 + 2 nu_m A2`` by ``A``;
* Eq. 2.107: the ``A5`` term of ``E22`` carries ``(1 + nu_m)``;
* Eq. 2.109: ``G23`` uses the Eshelby component ``S2323``;
* Eq. 2.113: ``B1`` carries ``(1 - Vf)``;
* Eq. 2.114: ``D1`` has ``mu_f - mu_m`` (Lamé shear moduli);
* Eq. 2.116-2.117: the Eshelby components of :mod:`fibrepro.micromechanics.eshelby`.

For ``nu12`` (Eq. 2.110) the listing has the *fibre Poisson ratio* ``nu_f`` where Tucker
& Liang (1999) have the *volume fraction* ``Vf``. The volume-fraction form reproduces the
Mori-Tanaka ``nu12`` and the matrix value as ``Vf -> 0``; the listing's does neither. The
default is therefore ``nu12_form="tucker_liang"``; ``"thesis_listing"`` reproduces the
thesis's numbers.

Numerical note: the ``D_i`` of Eq. 2.114 divide by ``lam_f - lam_m``, a removable
singularity (e.g. for equal phases). Here every ``D_i`` and ``B_i`` is multiplied by
``lam_f - lam_m`` and every ``A_i`` and ``A`` by its square; only ratios in which these
factors cancel enter the constants, so the results are those of the thesis's equations,
without the division by zero.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array as _real_array

from .eshelby import eshelby_components
from .voigt import lame

Nu12Form = Literal["tucker_liang", "thesis_listing"]


@dataclass(frozen=True)
class LaminaConstants:
    """Engineering constants of a transversely isotropic lamina, fibre axis x1.

    Attributes
    ----------
    E11, E22 : longitudinal and transverse Young's moduli.
    G12 : shear modulus in the planes containing x1 (``G12 = G13``).
    G23 : transverse shear modulus (plane x2-x3).
    nu12 : Poisson ratio, contraction along x2 under tension along x1 (``-S21 / S11``).
    nu23 : transverse Poisson ratio (``-S32 / S22``), ``nu23 = E22 / (2 G23) - 1``.
    """

    E11: NDArray[np.float64]
    E22: NDArray[np.float64]
    G12: NDArray[np.float64]
    G23: NDArray[np.float64]
    nu12: NDArray[np.float64]
    nu23: NDArray[np.float64]


def _require(ok: NDArray[np.bool_] | bool, message: str) -> None:
    if not np.all(ok):
        raise ValueError(message)


def validate_phase(E: NDArray[np.float64], nu: NDArray[np.float64], phase: str) -> None:
    """Raise ``ValueError`` unless ``E > 0`` (finite) and ``nu`` lies in (-1, 0.5).

    The messages name the symbols ``E<x>``, ``nu_<x>`` with ``x`` the first letter of
    ``phase`` (``Ef``, ``nu_f`` for the fibre, ``Em``, ``nu_m`` for the matrix).
    """
    x = phase[:1]
    _require(np.isfinite(E) & (E > 0.0),
             f"{phase} Young's modulus E{x} must be finite and > 0, got {E}")
    _require(
        np.isfinite(nu) & (nu > -1.0) & (nu < 0.5),
        f"{phase} Poisson ratio nu_{x} must lie in (-1, 0.5), got {nu}",
    )


def validate_volume_fraction(Vf: NDArray[np.float64], upper_closed: bool = False) -> None:
    """Raise ``ValueError`` unless ``Vf`` lies in [0, 1) (or [0, 1] if ``upper_closed``)."""
    upper = (Vf <= 1.0) if upper_closed else (Vf < 1.0)
    rng = "[0, 1]" if upper_closed else "[0, 1)"
    _require(np.isfinite(Vf) & (Vf >= 0.0) & upper,
             f"volume fraction Vf must lie in {rng}, got {Vf}")


def validate_inputs(
    values: tuple[ArrayLike, ...], upper_closed: bool = False
) -> tuple[NDArray[np.float64], ...]:
    """``(Ef, nu_f, Em, nu_m, Vf, ar)`` as float arrays, checked: real numbers (not bools)
    that broadcast together, the phases by :func:`validate_phase`, ``Vf`` by
    :func:`validate_volume_fraction` (``upper_closed`` as there), ``ar`` finite and > 0.

    Raises ``ValueError`` naming the first argument out of range.
    """
    names = ("Ef", "nu_f", "Em", "nu_m", "Vf", "ar")
    Ef, nu_f, Em, nu_m, Vf, ar = arrays = tuple(
        _real_array(x, name) for x, name in zip(values, names, strict=True))
    try:
        np.broadcast_shapes(*(np.shape(x) for x in arrays))
    except ValueError:
        raise ValueError(f"{', '.join(names)} must broadcast together, got shapes "
                         f"{[np.shape(x) for x in arrays]}") from None
    validate_phase(Ef, nu_f, "fibre")
    validate_phase(Em, nu_m, "matrix")
    validate_volume_fraction(Vf, upper_closed)
    _require(np.isfinite(ar) & (ar > 0.0), f"aspect ratio ar must be finite and > 0, got {ar}")
    return arrays


@dataclass(frozen=True)
class Constituents:
    """The phases and the inclusion shape of a unidirectional lamina (thesis Sec. 2.4.1).

    Attributes (array_like, broadcasting together; real numbers, not bools)
    ----------
    Ef, nu_f : fibre Young's modulus (> 0) and Poisson ratio (in (-1, 0.5)).
    Em, nu_m : matrix Young's modulus (> 0) and Poisson ratio (in (-1, 0.5)).
    Vf : fibre volume fraction, in [0, 1) (Mori-Tanaka also takes 1); 0 gives the matrix.
    ar : aspect ratio (length along x1 / diameter), finite and > 0: > 1 fibres, 1 spheres,
        < 1 platelets.

    Nothing is checked on construction; :meth:`checked` checks and converts.
    """

    Ef: ArrayLike
    nu_f: ArrayLike
    Em: ArrayLike
    nu_m: ArrayLike
    Vf: ArrayLike
    ar: ArrayLike

    def checked(self, upper_closed: bool = False) -> tuple[NDArray[np.float64], ...]:
        """``(Ef, nu_f, Em, nu_m, Vf, ar)`` as float arrays, by :func:`validate_inputs`."""
        return validate_inputs((self.Ef, self.nu_f, self.Em, self.nu_m, self.Vf, self.ar),
                               upper_closed)


def tandon_weng_constants(phases: Constituents, nu12_form: Nu12Form = "tucker_liang"
                          ) -> LaminaConstants:
    """Tandon-Weng constants of aligned spheroidal fibres (thesis Eq. 2.106-2.117).

    Parameters
    ----------
    phases : Constituents
        The fibre and matrix properties, volume fraction and aspect ratio (``Vf`` in
        [0, 1); ``Vf = 0`` returns the matrix).
    nu12_form : {"tucker_liang", "thesis_listing"}
        ``"tucker_liang"`` (default): ``nu12 = (nu_m A - Vf (A3 - nu_m A4)) /
        (A + Vf (A1 + 2 nu_m A2))``. ``"thesis_listing"``: the same with ``nu_f`` in place
        of ``Vf``, as in App. B 2.3 (and Eq. 2.110) - not Mori-Tanaka, kept for
        reproducing the thesis.

    Returns
    -------
    LaminaConstants
        ``E11`` (Eq. 2.106), ``E22`` (2.107), ``G12`` (2.108), ``G23`` (2.109, with
        ``S2323``), ``nu12`` (2.110) and ``nu23 = E22 / (2 G23) - 1`` (2.111).
    """
    Ef, nu_f, Em, nu_m, Vf, ar = phases.checked()
    if nu12_form not in ("tucker_liang", "thesis_listing"):
        raise ValueError(f"nu12_form must be 'tucker_liang' or 'thesis_listing', got {nu12_form!r}")

    lam_m, mu_m = lame(Em, nu_m)
    lam_f, mu_f = lame(Ef, nu_f)
    S = eshelby_components(ar, nu_m)

    # Eq. 2.114 times (lam_f - lam_m) =: dl
    dl = lam_f - lam_m
    D1 = dl + 2.0 * (mu_f - mu_m)
    D2 = lam_m + 2.0 * mu_m
    D3 = lam_m
    # Eq. 2.113 times dl (D_i / dl are the thesis's D_i; "1" becomes dl)
    w = 1.0 - Vf
    B1 = Vf * D1 + D2 + w * (D1 * S.s1111 + 2.0 * dl * S.s2211)
    B2 = Vf * dl + D3 + w * (D1 * S.s1122 + dl * (S.s2222 + S.s2233))
    B3 = Vf * dl + D3 + w * (dl * S.s1111 + (dl + D1) * S.s2211)
    B4 = Vf * D1 + D2 + w * (dl * (S.s1122 + S.s2233) + D1 * S.s2222)
    B5 = Vf * dl + D3 + w * (dl * (S.s1122 + S.s2222) + D1 * S.s2233)
    # Eq. 2.112 times dl^2 (A5 is scale free: (1 - D1)/(B4 - B5) = -2 (mu_f - mu_m)/(B4 - B5))
    A1 = D1 * (B4 + B5) - 2.0 * dl * B2
    A2 = (dl + D1) * B2 - dl * (B4 + B5)
    A3 = dl * B1 - D1 * B3
    A4 = (dl + D1) * B1 - 2.0 * dl * B3
    A5 = -2.0 * (mu_f - mu_m) / (B4 - B5)
    A = 2.0 * B2 * B3 - B1 * (B4 + B5)

    E11 = Em / (1.0 + Vf * (A1 + 2.0 * nu_m * A2) / A)
    E22 = Em / (
        1.0 + Vf * (-2.0 * nu_m * A3 + (1.0 - nu_m) * A4 + (1.0 + nu_m) * A5 * A) / (2.0 * A)
    )
    # Eq. 2.108-2.109, written as Vf (Gf - Gm) / (Gm + 2 (1 - Vf) S (Gf - Gm)) so that
    # Gf = Gm needs no division by zero.
    dmu = mu_f - mu_m
    G12 = mu_m * (1.0 + Vf * dmu / (mu_m + 2.0 * w * S.s1212 * dmu))
    G23 = mu_m * (1.0 + Vf * dmu / (mu_m + 2.0 * w * S.s2323 * dmu))
    weight = Vf if nu12_form == "tucker_liang" else nu_f
    nu12 = (nu_m * A - weight * (A3 - nu_m * A4)) / (A + weight * (A1 + 2.0 * nu_m * A2))
    nu23 = E22 / (2.0 * G23) - 1.0
    shape = np.broadcast_shapes(*(np.shape(x) for x in (Ef, nu_f, Em, nu_m, Vf, ar)))
    out = (np.broadcast_to(x, shape)[()] for x in (E11, E22, G12, G23, nu12, nu23))
    return LaminaConstants(*out)


def transversely_isotropic_compliance(c: LaminaConstants) -> NDArray[np.float64]:
    """Voigt 6x6 compliance of a transversely isotropic lamina (fibre axis x1).

    ``S11 = 1/E11``, ``S22 = S33 = 1/E22``, ``S12 = S13 = -nu12/E11``,
    ``S23 = -nu23/E22``, ``S44 = 1/G23``, ``S55 = S66 = 1/G12`` (engineering shear
    strains), as assembled at the end of listing App. B 2.3.

    Returns
    -------
    ndarray, shape (..., 6, 6)
    """
    E11, E22, G12, G23, nu12, nu23 = np.broadcast_arrays(
        *(np.asarray(x, dtype=float) for x in (c.E11, c.E22, c.G12, c.G23, c.nu12, c.nu23))
    )
    S = np.zeros((*E11.shape, 6, 6))
    S[..., 0, 0] = 1.0 / E11
    S[..., 1, 1] = S[..., 2, 2] = 1.0 / E22
    S[..., 0, 1] = S[..., 1, 0] = S[..., 0, 2] = S[..., 2, 0] = -nu12 / E11
    S[..., 1, 2] = S[..., 2, 1] = -nu23 / E22
    S[..., 3, 3] = 1.0 / G23
    S[..., 4, 4] = S[..., 5, 5] = 1.0 / G12
    return S


def transversely_isotropic_stiffness(c: LaminaConstants) -> NDArray[np.float64]:
    """Voigt 6x6 stiffness ``inv(S)`` of a transversely isotropic lamina (fibre axis x1)."""
    return np.linalg.inv(transversely_isotropic_compliance(c))
