"""Second opinions on the Hsiao-Daniel wavy lamina: the slice average done numerically,
and the variants of thesis Eq. 4.8 as printed in the text.

:func:`wavy_compliance_numerical` performs the averaging that Hsiao & Daniel (1996) carry
out in closed form: slices normal to ``x'`` are the straight lamina rotated about ``y'`` by
the local fibre angle ``theta(x') = arctan(alpha cos(2 pi x'/L))`` (thesis Eq. 4.1-4.2),
and under a uniform stress their compliances average over one wavelength (Reuss). It
uses the full 6x6 rotation of :mod:`fibrepro.micromechanics.voigt` and adaptive
quadrature, and nothing of Eq. 4.8-4.9; it works for any lamina compliance, not only a
transversely isotropic one.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .hsiao_daniel import waviness_from_amplitude, waviness_integrals
from .voigt import rotate_voigt


def rotation_about_y(theta: ArrayLike) -> NDArray[np.float64]:
    """Rotation taking the lamina axes to x', y', z' with the fibre at angle ``theta``.

    The columns are the material axes in ``(x', y', z')``: ``e1 = (cos, 0, sin)``,
    ``e2 = y'``, ``e3 = (-sin, 0, cos)``, so the fibre (axis 1) lies in the x'z' plane at
    angle ``theta`` from x'. Use with :func:`~fibrepro.micromechanics.voigt.rotate_voigt`.
    """
    t = np.asarray(theta, dtype=float)
    c, s = np.cos(t), np.sin(t)
    Q = np.zeros((*t.shape, 3, 3))
    Q[..., 0, 0] = c
    Q[..., 0, 2] = -s
    Q[..., 2, 0] = s
    Q[..., 2, 2] = c
    Q[..., 1, 1] = 1.0
    return Q


def local_fibre_angle(alpha: float, t: ArrayLike) -> NDArray[np.float64]:
    """``theta = arctan(alpha cos(2 pi t))``, slope angle of the sine at ``t = x'/L``."""
    return np.arctan(alpha * np.cos(2.0 * np.pi * np.asarray(t, dtype=float)))


def wavy_compliance_numerical(
    S_lamina: ArrayLike, A_over_L: float, epsrel: float = 1e-13
) -> NDArray[np.float64]:
    """Iso-stress average of the rotated lamina compliance over one wavelength.

    ``S_bar = int_0^1 R(theta(t)) S R(theta(t))^T dt`` (rotation in Mandel form, via
    :func:`~fibrepro.micromechanics.voigt.rotate_voigt` with ``kind="compliance"``),
    integrated with :func:`scipy.integrate.quad_vec`.

    Parameters
    ----------
    S_lamina : array_like, shape (6, 6)
        Voigt compliance of the straight lamina, fibre along slot 1.
    A_over_L : float
        Amplitude over wavelength, ``>= 0``.
    epsrel : float
        Relative tolerance passed to ``quad_vec``.

    Returns
    -------
    ndarray, shape (6, 6)
        Full averaged Voigt compliance in ``x', y', z'``, including any coupling terms
        (which vanish by the symmetry ``theta -> -theta`` of the sine).
    """
    from scipy.integrate import quad_vec  # not at the top: the Snakefile imports this

    S = np.asarray(S_lamina, dtype=float)
    if S.shape != (6, 6):
        raise ValueError(f"S_lamina must have shape (6, 6), got {S.shape}")
    alpha = float(waviness_from_amplitude(A_over_L))

    def slice_compliance(t: float) -> NDArray[np.float64]:
        Q = rotation_about_y(local_fibre_angle(alpha, t))
        return rotate_voigt(S, Q, kind="compliance")

    # symmetric breakpoints at the quarter wavelengths, where theta changes sign
    value, _ = quad_vec(
        slice_compliance, 0.0, 1.0, epsabs=0.0, epsrel=epsrel, points=(0.25, 0.5, 0.75)
    )
    return value


def nu_xz_text(S_lamina: ArrayLike, A_over_L: ArrayLike) -> NDArray[np.float64]:
    """``nu_x'z'`` as the text of Eq. 4.8 prints it: a *product* ``S11 S22`` in place of the
    sum ``S11 + S22``, over the listing's denominator. Kept only to be rejected by tests."""
    S = np.asarray(S_lamina, dtype=float)
    w = waviness_integrals(waviness_from_amplitude(A_over_L))
    s11, s12, s22, s66 = S[..., 0, 0], S[..., 0, 1], S[..., 1, 1], S[..., 5, 5]
    d_x = s11 * w.I1 + (2.0 * s12 + s66) * w.I3 + s22 * w.I5
    return -((s11 * s22 - s66) * w.I3 + s12 * (w.I1 + w.I5)) / d_x


def E_x_text(S_lamina: ArrayLike, A_over_L: ArrayLike) -> NDArray[np.float64]:
    """``E_x'`` as the text of Eq. 4.8 prints it, with ``S11`` lacking its factor ``I1``
    (the listing has ``S11 I1``). Kept only to be rejected by tests."""
    S = np.asarray(S_lamina, dtype=float)
    w = waviness_integrals(waviness_from_amplitude(A_over_L))
    s11, s12, s22, s66 = S[..., 0, 0], S[..., 0, 1], S[..., 1, 1], S[..., 5, 5]
    return 1.0 / (s11 + (2.0 * s12 + s66) * w.I3 + s22 * w.I5)
