"""A closure against a finite sample's ``a4``, measured against the sample's own noise.

A closure ``C`` claims ``a4 = C(a2)`` for a population of directions. On a finite sample
even an exact closure misses the sampled ``a4`` (thesis Eq. 2.6) by a sampling
fluctuation, and a normal-theory test of that residual is unreliable here: the ``a4``
components of a nearly aligned state (``a_3333`` in shear) are carried by the few fibres
in mid-flip, so their sampling distribution is strongly skewed and a standard error from
the same sample understates it in most samples. This module measures the noise instead:
the sample's independent units (fibres, or mirror pairs averaged,
:func:`fibrepro.orientation.pair_means`) are split into two halves ``A`` and ``B``, and

* the closure error is ``max_ijkl |C(a2_A) - a4_B|`` (the closure of one half predicts
  the other half's ``a4``),
* the twin error is ``max_ijkl |a4_A - a4_B|`` (the other half's own ``a4`` predicts it),

each averaged over the two directions ``A -> B`` and ``B -> A``. The two halves are
independent samples of one population, so for an exact closure the closure error is at
most the twin error (``C(a2_A)`` is ``a4`` of the population plus a noise smaller than
``a4_A``'s), whatever the shape of the sampling distribution; a closure with a systematic
error larger than the noise exceeds it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from fibrepro.orientation import pair_means

from .closures import closure as closure_by_name

__all__ = ["half_sample_errors", "half_sample_moments"]


def half_sample_moments(p: NDArray[np.float64], paired: bool
                        ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``a2`` (2, time, 3, 3) and ``a4`` (2, time, 3, 3, 3, 3) of the two halves of the
    sample ``p`` (time, fibre, 3): the first and the second half of its independent units
    (mirror pairs when ``paired``); an odd last unit is left out."""
    p = np.asarray(p, dtype=float)
    if p.ndim != 3 or p.shape[-1] != 3:
        raise ValueError(f"p must have shape (time, fibre, 3), got {p.shape}")
    f2 = np.einsum("tni,tnj->tnij", p, p)
    f4 = np.einsum("tnij,tnkl->tnijkl", f2, f2)
    if paired:
        f2, f4 = pair_means(f2, axis=1), pair_means(f4, axis=1)
    half = f2.shape[1] // 2
    if half < 1:
        raise ValueError(f"the sample needs at least 2 independent units, got {f2.shape[1]}")
    a2 = np.stack([f2[:, :half].mean(axis=1), f2[:, half:2 * half].mean(axis=1)])
    a4 = np.stack([f4[:, :half].mean(axis=1), f4[:, half:2 * half].mean(axis=1)])
    return a2, a4


def half_sample_errors(a2: NDArray[np.float64], a4: NDArray[np.float64], name: str
                       ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The closure error and the twin error (both (time,)) of closure ``name`` on the
    half-sample moments of :func:`half_sample_moments`."""
    clos = closure_by_name(name)
    predicted = clos(a2)
    axes = (1, 2, 3, 4)
    closure_error = 0.5 * (np.abs(predicted[0] - a4[1]).max(axis=axes)
                           + np.abs(predicted[1] - a4[0]).max(axis=axes))
    twin_error = np.abs(a4[0] - a4[1]).max(axis=axes)
    return closure_error, twin_error
