"""Hsiao-Daniel's waviness integrals measured on a fibre's own rod tangents.

Hsiao and Daniel (thesis Sec. 4.4.1, Eqs. 4.8-4.9) cut the lamina into slices normal to
the end-to-end direction ``x'`` and average powers of the local fibre angle ``theta``
over one wavelength in ``x'``: ``I1 = <c^4>``, ``I3 = <c^2 s^2>``, ``I5 = <s^4>``,
``I6 = <c^2>``, ``I8 = <s^2>`` with ``c = cos theta``, ``s = sin theta``. Eq. 4.9 has
them in closed form for the sine ``z' = A sin(2 pi x'/L)``. A rod chain is a polygon:
rod ``k`` makes the angle ``cos theta_k = p_k . x'`` with the end-to-end direction, and it
spans ``|cos theta_k|`` times its length along ``x'``, so the average over ``x'`` weights
each rod by ``|cos theta_k|``. No sine is fitted: a C-shaped bow, which the full-wave
sine of Eqs. 4.1-4.4 cannot see (it is odd about the midpoint), counts as much as an
S-shape of the same tangent angles.

Two approximations stay those of the model: each slice is the lamina rotated by
``theta_k`` (the direction of the tilt about ``x'`` is taken from the plane of the sine
fit, ``beta``, for the orientation average), and a fold that sends rods backward along
``x'`` is counted by ``|cos theta_k|`` as if its slices lay side by side.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array
from fibrepro.micromechanics.hsiao_daniel import WavinessIntegrals

#: a fibre whose rods all lie within this of normal to x' has no slice average
_DEGENERATE = 1.0e-12


def tangent_waviness_integrals(p: ArrayLike, direction: ArrayLike) -> WavinessIntegrals:
    """``I1 ... I8`` of Eq. 4.8 from rod directions ``p`` (``(..., Nr, 3)``, unit) and the
    unit end-to-end direction ``direction`` (``(..., 3)``), weighted by ``|cos theta_k|``.

    ``I1 + 2 I3 + I5 = 1`` and ``I6 + I8 = 1`` hold by construction; a straight fibre along
    ``direction`` gives ``I1 = I6 = 1``, the others 0. ValueError for shapes that do not
    match or non-finite input; NaN where every rod is normal to ``direction``.
    """
    rods = real_array(p, "rod directions p")
    axis = real_array(direction, "end-to-end direction")
    if rods.ndim < 2 or rods.shape[-1] != 3 or axis.shape != (*rods.shape[:-2], 3):
        raise ValueError(f"rod directions p must have shape (..., Nr, 3) and the end-to-end "
                         f"direction (..., 3) with the same leading axes, got {rods.shape} "
                         f"and {axis.shape}")
    if not (np.all(np.isfinite(rods)) and np.all(np.isfinite(axis))):
        raise ValueError("rod directions p and the end-to-end direction must be finite")
    c = np.clip(np.einsum("...ki,...i->...k", rods, axis), -1.0, 1.0)
    c2 = c * c
    s2 = 1.0 - c2
    w = np.abs(c)
    total = w.sum(axis=-1)
    ok = total > _DEGENERATE
    safe = np.where(ok, total, 1.0)

    def mean(x: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.where(ok, np.sum(w * x, axis=-1) / safe, np.nan)

    I6 = mean(c2)
    I1, I3 = mean(c2 * c2), mean(c2 * s2)
    return WavinessIntegrals(I1=I1, I3=I3, I5=1.0 - I1 - 2.0 * I3, I6=I6, I8=1.0 - I6)
