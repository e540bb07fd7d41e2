"""Input checks shared by the public functions: named errors instead of numpy's."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def real_array(x: ArrayLike, name: str) -> NDArray[np.float64]:
    """``x`` as a float array; ValueError naming ``name`` for bools, complex numbers (whose
    imaginary part a float conversion would drop) and non-numbers."""
    try:
        a = np.asarray(x)
        if a.dtype == np.bool_:
            raise TypeError("a bool is not a number here")
        if np.iscomplexobj(a):
            raise TypeError("a complex number is not accepted (its imaginary part would be "
                            "dropped)")
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be real number(s), got {x!r} ({error})") from None


def unit_tolerance(x: ArrayLike, floor: float) -> float:
    """Tolerance on ``| |x| - 1 |`` for a unit vector given in ``x``'s precision.

    ``floor`` for float64 input; for a less precise float (float32: eps = 1.2e-7) four of
    its ulps, the rounding of a normalised vector stored in that type.
    """
    dtype = np.asarray(x).dtype
    eps = float(np.finfo(dtype).eps) if np.issubdtype(dtype, np.floating) else 0.0
    return max(floor, 4.0 * eps)


def finite_result(x: ArrayLike, what: str, accepted: str) -> NDArray[np.float64]:
    """``x`` unchanged when finite; ValueError ``what overflows ... (accepted: ...)``
    when a computation from finite inputs gave an infinity or NaN."""
    a = np.asarray(x)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{what} is not representable in floating point (overflow) "
                         f"(accepted: {accepted})")
    return a
