"""Hsiao-Daniel elastic constants of a lamina with uniformly wavy fibres.

Thesis Section 4.4.1, Eq. 4.8-4.10 (Hsiao & Daniel 1996); listing App. B 2.4-2.5.

Geometry (thesis Eq. 4.1-4.2): every fibre is the planar sine ``z' = A sin(2 pi x'/L)``;
``x'`` is the end-to-end (and load) direction, ``z'`` the direction of the waviness in the
fibre plane and ``y'`` the normal to that plane. The waviness is ``alpha = 2 pi A / L``.
The volume is cut into slices normal to ``x'``; each slice is the straight lamina
rotated about ``y'`` by the local fibre angle ``theta = arctan(alpha cos(2 pi x'/L))``,
and the slices carry the same stress (iso-stress, Reuss average over one wavelength).
The result is orthotropic in the axes ``x', y', z'`` (Voigt slots 1, 2, 3 = x', y', z';
4 = y'z', 5 = x'z', 6 = x'y').

The straight lamina must be transversely isotropic about its fibre axis (slot 1), as
the Tandon-Weng lamina is; only ``S11, S12, S22, S23, S44, S66`` enter (with
``S13 = S12``, ``S33 = S22``, ``S55 = S66``, ``S44 = 2 (S22 - S23)``; this is checked).

Where the text of Eq. 4.8 and the listing differ this module follows the listing, which
the numerical slice average of :mod:`fibrepro.micromechanics.hsiao_daniel_alternatives`
confirms: ``nu_x'z'`` has ``(S11 + S22 - S66) I3`` (the text prints a product
``S11 S22``), ``S11`` carries ``I1`` in the ``E_x'`` denominator, and of the two lines the
text labels ``nu_z'y'`` the first is ``nu_z'x'``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array as _real_array


@dataclass(frozen=True)
class WavinessIntegrals:
    """Averages over one wavelength of powers of the local ``c = cos theta``, ``s = sin theta``.

    ``I1 = <c^4>``, ``I3 = <c^2 s^2>``, ``I5 = <s^4>``, ``I6 = <c^2>``, ``I8 = <s^2>``,
    so ``I1 + 2 I3 + I5 = 1`` and ``I6 + I8 = 1``.
    """

    I1: NDArray[np.float64]
    I3: NDArray[np.float64]
    I5: NDArray[np.float64]
    I6: NDArray[np.float64]
    I8: NDArray[np.float64]


@dataclass(frozen=True)
class WavyConstants:
    """Engineering constants of the wavy lamina in the axes x', y', z' (thesis Eq. 4.8).

    ``nu_ab`` is the contraction along ``b`` under uniaxial stress along ``a``
    (``nu_ab = -S_ba / S_aa``), so ``nu_ab / E_a = nu_ba / E_b``.
    """

    E_x: NDArray[np.float64]
    E_y: NDArray[np.float64]
    E_z: NDArray[np.float64]
    nu_xy: NDArray[np.float64]
    nu_xz: NDArray[np.float64]
    nu_yx: NDArray[np.float64]
    nu_yz: NDArray[np.float64]
    nu_zx: NDArray[np.float64]
    nu_zy: NDArray[np.float64]
    G_xy: NDArray[np.float64]
    G_yz: NDArray[np.float64]
    G_xz: NDArray[np.float64]


#: largest waviness of :func:`waviness_integrals` (``(1 + alpha^2)^(3/2)`` overflows near
#: 5.6e102)
MAX_WAVINESS = 1e100


def waviness_from_amplitude(A_over_L: ArrayLike) -> NDArray[np.float64]:
    """Fibre waviness ``alpha = 2 pi A / L`` (thesis Eq. 4.2), validating ``A / L``
    (finite, >= 0 and at most ``MAX_WAVINESS / (2 pi)``)."""
    r = _real_array(A_over_L, "waviness amplitude ratio A_over_L")
    limit = MAX_WAVINESS / (2.0 * np.pi)
    if not np.all(np.isfinite(r)) or np.any(r < 0.0) or np.any(r > limit):
        raise ValueError(f"waviness amplitude ratio A_over_L must be finite and >= 0, got {r} "
                         f"(accepted: 0 to {limit:.3g}; above, the integrals of Eq. 4.9 "
                         "overflow)")
    return 2.0 * np.pi * r


def waviness_integrals(alpha: ArrayLike) -> WavinessIntegrals:
    """Closed-form waviness integrals ``I1, I3, I5, I6, I8`` (thesis Eq. 4.9).

    With ``r = sqrt(1 + alpha^2)``: ``I1 = (1 + alpha^2/2) / r^3``, ``I3 = (alpha^2/2) / r^3``,
    ``I5 = 1 - (1 + 3 alpha^2 / 2) / r^3``, ``I6 = 1 / r``, ``I8 = 1 - 1 / r``.

    Parameters
    ----------
    alpha : array_like
        Waviness ``2 pi A / L``, in ``[0, MAX_WAVINESS]``.
    """
    a = _real_array(alpha, "waviness alpha")
    if not np.all(np.isfinite(a)) or np.any(a < 0.0) or np.any(a > MAX_WAVINESS):
        raise ValueError(f"waviness alpha must be finite and >= 0, got {a} (accepted: 0 to "
                         f"{MAX_WAVINESS:g}; above, (1 + alpha^2)^(3/2) overflows)")
    a2 = a * a
    r = np.sqrt(1.0 + a2)
    r3 = r**3
    return WavinessIntegrals(
        I1=(1.0 + 0.5 * a2) / r3,
        I3=0.5 * a2 / r3,
        I5=1.0 - (1.0 + 1.5 * a2) / r3,
        I6=1.0 / r,
        I8=1.0 - 1.0 / r,
    )


def check_transversely_isotropic(S_lamina: ArrayLike, rtol: float = 1e-8) -> NDArray[np.float64]:
    """Return ``S_lamina`` as an array after checking its transverse isotropy about slot 1.

    Raises ``ValueError`` unless the trailing shape is (6, 6), the entries are finite, the
    matrix is symmetric, ``S13 = S12``, ``S33 = S22``, ``S55 = S66``,
    ``S44 = 2 (S22 - S23)``, every other off-diagonal entry vanishes (relative to
    ``max |S|``, within ``rtol``) and it is positive definite (a compliance).
    """
    S = _real_array(S_lamina, "S_lamina")
    if S.shape[-2:] != (6, 6):
        raise ValueError(f"S_lamina must have trailing shape (6, 6), got {S.shape}")
    if not np.all(np.isfinite(S)):
        raise ValueError("S_lamina must be finite")
    scale = np.max(np.abs(S), axis=(-2, -1))
    expected = np.zeros_like(S)
    idx = np.arange(6)
    expected[..., idx, idx] = S[..., idx, idx]
    s12, s22, s23, s66 = (S[..., i, j] for i, j in ((0, 1), (1, 1), (1, 2), (5, 5)))
    for (i, j), v in {
        (0, 1): s12,
        (0, 2): s12,
        (1, 2): s23,
        (2, 2): s22,
        (3, 3): 2.0 * (s22 - s23),
        (4, 4): s66,
    }.items():
        expected[..., i, j] = expected[..., j, i] = v
    if np.any(np.max(np.abs(S - expected), axis=(-2, -1)) > rtol * scale):
        raise ValueError(
            "S_lamina must be the Voigt compliance of a lamina transversely isotropic about "
            "axis 1 (S13 = S12, S33 = S22, S55 = S66, S44 = 2 (S22 - S23), no coupling)"
        )
    if np.any(np.linalg.eigvalsh(S) <= 0.0):
        raise ValueError("S_lamina must be positive definite (the compliance of a stable "
                         "solid: positive moduli, Poisson ratios in range)")
    return S


def averaged_compliance_entries(
    S_lamina: ArrayLike, A_over_L: ArrayLike
) -> dict[str, NDArray[np.float64]]:
    """Non-zero entries of the slice-averaged Voigt compliance in x', y', z'.

    These are the averages behind thesis Eq. 4.8 (Hsiao & Daniel 1996); with
    ``I1 ... I8`` from :func:`waviness_integrals`:

    * ``S_x'x' = S11 I1 + (2 S12 + S66) I3 + S22 I5``, ``S_y'y' = S22``,
      ``S_z'z' = S11 I5 + (2 S12 + S66) I3 + S22 I1``;
    * ``S_x'y' = S12 I6 + S23 I8``, ``S_y'z' = S23 I6 + S12 I8``,
      ``S_x'z' = (S11 + S22 - S66) I3 + S12 (I1 + I5)``;
    * ``S_y'z'y'z' = S44 I6 + S66 I8``, ``S_x'y'x'y' = S66 I6 + S44 I8``,
      ``S_x'z'x'z' = 4 (S11 + S22 - 2 S12) I3 + S66 (I1 - 2 I3 + I5)``

    (Voigt shear slots 4, 6, 5 respectively). Eq. 4.8 writes ``S44`` as ``2 (S22 - S23)``,
    equal for a transversely isotropic lamina; ``S44`` is used directly so that straight
    fibres (``A / L = 0``) return the lamina bit for bit.

    Returns
    -------
    dict
        Keys ``"xx", "yy", "zz", "xy", "yz", "xz", "yzyz", "xzxz", "xyxy"``, each
        broadcast over ``S_lamina[..., 0, 0]`` and ``A_over_L``.
    """
    return compliance_entries_from_integrals(
        S_lamina, waviness_integrals(waviness_from_amplitude(A_over_L)))


def compliance_entries_from_integrals(S_lamina: ArrayLike, w: WavinessIntegrals
                                      ) -> dict[str, NDArray[np.float64]]:
    """The entries of :func:`averaged_compliance_entries` from the waviness integrals
    ``I1 ... I8`` themselves (Eq. 4.8 before Eq. 4.9 puts in the sine's closed forms):
    for integrals measured on any fibre shape, e.g. from its rod tangents
    (:func:`fibrepro.shapes.tangent_waviness_integrals`)."""
    S = check_transversely_isotropic(S_lamina)
    s11, s12, s22, s23, s44, s66 = (
        S[..., i, j] for i, j in ((0, 0), (0, 1), (1, 1), (1, 2), (3, 3), (5, 5))
    )
    mixed = (2.0 * s12 + s66) * w.I3
    entries = {
        "xx": s11 * w.I1 + mixed + s22 * w.I5,
        "yy": s22,
        "zz": s11 * w.I5 + mixed + s22 * w.I1,
        "xy": s12 * w.I6 + s23 * w.I8,
        "yz": s23 * w.I6 + s12 * w.I8,
        "xz": (s11 + s22 - s66) * w.I3 + s12 * (w.I1 + w.I5),
        "yzyz": s44 * w.I6 + s66 * w.I8,
        "xzxz": 4.0 * (s11 + s22 - 2.0 * s12) * w.I3 + s66 * (w.I1 - 2.0 * w.I3 + w.I5),
        "xyxy": s66 * w.I6 + s44 * w.I8,
    }
    shape = np.broadcast_shapes(*(np.shape(v) for v in entries.values()))
    return {k: np.broadcast_to(v, shape) for k, v in entries.items()}


def hsiao_daniel_constants(S_lamina: ArrayLike, A_over_L: ArrayLike) -> WavyConstants:
    """Hsiao-Daniel constants of a uniformly wavy lamina (thesis Eq. 4.8, listing form).

    With ``D_x = S11 I1 + (2 S12 + S66) I3 + S22 I5`` and
    ``D_z = S11 I5 + (2 S12 + S66) I3 + S22 I1``:

    * ``E_x = 1/D_x``, ``E_y = 1/S22``, ``E_z = 1/D_z``;
    * ``nu_xy = -(S12 I6 + S23 I8)/D_x``,
      ``nu_xz = -((S11 + S22 - S66) I3 + S12 (I1 + I5))/D_x``;
    * ``nu_yx = -(S12 I6 + S23 I8)/S22``, ``nu_yz = -(S23 I6 + S12 I8)/S22``;
    * ``nu_zx = -((S11 + S22 - S66) I3 + S12 (I1 + I5))/D_z``,
      ``nu_zy = -(S23 I6 + S12 I8)/D_z``;
    * ``G_xy = 1/(2 (S22 - S23) I8 + S66 I6)``, ``G_yz = 1/(2 (S22 - S23) I6 + S66 I8)``,
      ``G_xz = 1/(4 (S11 + S22 - 2 S12) I3 + S66 (I1 - 2 I3 + I5))``

    (``2 (S22 - S23)`` is evaluated as the equal ``S44``).

    Parameters
    ----------
    S_lamina : array_like, shape (..., 6, 6)
        Voigt compliance of the straight lamina, fibre along slot 1, transversely isotropic
        (e.g. :func:`~fibrepro.micromechanics.tandon_weng.transversely_isotropic_compliance`).
    A_over_L : array_like
        Amplitude over wavelength of the sine, ``>= 0``; broadcast with
        ``S_lamina[..., 0, 0]``.

    Returns
    -------
    WavyConstants
        The ratios of the entries of :func:`averaged_compliance_entries`.
    """
    s = averaged_compliance_entries(S_lamina, A_over_L)
    return WavyConstants(
        E_x=1.0 / s["xx"],
        E_y=1.0 / s["yy"],
        E_z=1.0 / s["zz"],
        nu_xy=-s["xy"] / s["xx"],
        nu_xz=-s["xz"] / s["xx"],
        nu_yx=-s["xy"] / s["yy"],
        nu_yz=-s["yz"] / s["yy"],
        nu_zx=-s["xz"] / s["zz"],
        nu_zy=-s["yz"] / s["zz"],
        G_xy=1.0 / s["xyxy"],
        G_yz=1.0 / s["yzyz"],
        G_xz=1.0 / s["xzxz"],
    )


def orthotropic_compliance(c: WavyConstants) -> NDArray[np.float64]:
    """Voigt 6x6 compliance of an orthotropic solid from its constants (thesis Eq. 4.10).

    Column ``b`` of the normal block holds the strains under unit stress along ``b``:
    ``S_ab = -nu_ba / E_b`` for ``a != b``, as laid out in listing App. B 2.5.
    """
    f = {k: np.asarray(v, dtype=float) for k, v in vars(c).items()}
    shape = np.broadcast_shapes(*(v.shape for v in f.values()))
    S = np.zeros((*shape, 6, 6))
    S[..., 0, 0] = 1.0 / f["E_x"]
    S[..., 1, 1] = 1.0 / f["E_y"]
    S[..., 2, 2] = 1.0 / f["E_z"]
    S[..., 0, 1] = -f["nu_yx"] / f["E_y"]
    S[..., 0, 2] = -f["nu_zx"] / f["E_z"]
    S[..., 1, 0] = -f["nu_xy"] / f["E_x"]
    S[..., 1, 2] = -f["nu_zy"] / f["E_z"]
    S[..., 2, 0] = -f["nu_xz"] / f["E_x"]
    S[..., 2, 1] = -f["nu_yz"] / f["E_y"]
    S[..., 3, 3] = 1.0 / f["G_yz"]
    S[..., 4, 4] = 1.0 / f["G_xz"]
    S[..., 5, 5] = 1.0 / f["G_xy"]
    return S


def orthotropic_constants(S: ArrayLike) -> WavyConstants:
    """Engineering constants of an orthotropic Voigt compliance in x', y', z'.

    The inverse of :func:`orthotropic_compliance`: ``E_a = 1 / S_aa``,
    ``nu_ab = -S_ba / S_aa``, ``G_yz = 1/S44``, ``G_xz = 1/S55``, ``G_xy = 1/S66``. Any
    coupling entries of ``S`` are ignored.
    """
    S = np.asarray(S, dtype=float)
    axes = "xyz"
    nu = {
        f"nu_{axes[i]}{axes[j]}": -S[..., j, i] / S[..., i, i]
        for i in range(3)
        for j in range(3)
        if i != j
    }
    return WavyConstants(
        E_x=1.0 / S[..., 0, 0],
        E_y=1.0 / S[..., 1, 1],
        E_z=1.0 / S[..., 2, 2],
        G_yz=1.0 / S[..., 3, 3],
        G_xz=1.0 / S[..., 4, 4],
        G_xy=1.0 / S[..., 5, 5],
        **nu,
    )


def wavy_compliance(S_lamina: ArrayLike, A_over_L: ArrayLike) -> NDArray[np.float64]:
    """Voigt compliance of the wavy lamina in x', y', z' (thesis Eq. 4.10 before inversion).

    Assembled from :func:`averaged_compliance_entries` directly; it equals
    ``orthotropic_compliance(hsiao_daniel_constants(...))`` up to round-off and is the
    lamina itself, exactly, at ``A_over_L = 0``.
    """
    return _assemble(averaged_compliance_entries(S_lamina, A_over_L))


def wavy_stiffness_from_integrals(S_lamina: ArrayLike, w: WavinessIntegrals
                                  ) -> NDArray[np.float64]:
    """Voigt stiffness of the wavy lamina from measured waviness integrals
    (:func:`compliance_entries_from_integrals`, inverted as in Eq. 4.10)."""
    return np.linalg.inv(_assemble(compliance_entries_from_integrals(S_lamina, w)))


def _assemble(s: dict[str, NDArray[np.float64]]) -> NDArray[np.float64]:
    """The 6x6 Voigt compliance from the entries of :func:`averaged_compliance_entries`."""
    S = np.zeros((*s["xx"].shape, 6, 6))
    S[..., 0, 0], S[..., 1, 1], S[..., 2, 2] = s["xx"], s["yy"], s["zz"]
    S[..., 0, 1] = S[..., 1, 0] = s["xy"]
    S[..., 1, 2] = S[..., 2, 1] = s["yz"]
    S[..., 0, 2] = S[..., 2, 0] = s["xz"]
    S[..., 3, 3], S[..., 4, 4], S[..., 5, 5] = s["yzyz"], s["xzxz"], s["xyxy"]
    return S


def wavy_stiffness(S_lamina: ArrayLike, A_over_L: ArrayLike) -> NDArray[np.float64]:
    """Voigt stiffness of the wavy lamina in x', y', z' (thesis Eq. 4.10)."""
    return np.linalg.inv(wavy_compliance(S_lamina, A_over_L))
