"""Input checks shared by the public functions: named errors instead of numpy's."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def real_array(x: ArrayLike, name: str) -> NDArray[np.float64]:
    """``x`` as a float array; ValueError naming ``name`` for bools and non-numbers."""
    try:
        a = np.asarray(x)
        if a.dtype == np.bool_:
            raise TypeError("a bool is not a number here")
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"{name} must be real number(s), got {x!r} ({error})") from None
