"""The 3x3 adjugate inverse, a leaf module (numba; imports nothing of the package).

Shared by the Radau integrator's structured LU (:mod:`.integrators.linalg`) and the
analytic Jacobian's block factorisation (:mod:`.omega_rows`); a leaf so that
:mod:`.omega_rows` can use it without importing the integrators package, which imports
:mod:`.ode`, which imports :mod:`.omega_rows`.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def inv3(a00, a01, a02, a10, a11, a12, a20, a21, a22, out: np.ndarray) -> None:
    """``out = A^{-1}`` of a 3x3 matrix (real or complex) by the adjugate."""
    # Deliberate twin of the adjugate inverse written out in kernels._block_thomas and
    # lockstep._eliminate_row: those keep every entry in registers and must stay
    # bit-identical to each other; this one serves the Radau LU and the analytic
    # Jacobian's factorisation. Edit the three together.
    i00 = a11 * a22 - a12 * a21
    i01 = a02 * a21 - a01 * a22
    i02 = a01 * a12 - a02 * a11
    i10 = a12 * a20 - a10 * a22
    i11 = a00 * a22 - a02 * a20
    i12 = a02 * a10 - a00 * a12
    i20 = a10 * a21 - a11 * a20
    i21 = a01 * a20 - a00 * a21
    i22 = a00 * a11 - a01 * a10
    inv_det = 1.0 / (a00 * i00 + a01 * i10 + a02 * i20)
    out[0, 0], out[0, 1], out[0, 2] = i00 * inv_det, i01 * inv_det, i02 * inv_det
    out[1, 0], out[1, 1], out[1, 2] = i10 * inv_det, i11 * inv_det, i12 * inv_det
    out[2, 0], out[2, 1], out[2, 2] = i20 * inv_det, i21 * inv_det, i22 * inv_det
