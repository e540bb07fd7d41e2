"""The rod chain's own buckling threshold: the ``mu`` where its bending rate crosses zero.

The continuum's first threshold (:func:`fibrepro.elastica.thresholds.threshold`) is where
the growth rate of its first even bending mode changes sign. The chain's is found the
same way on the chain's own rate, a function of ``mu`` supplied by the caller (the
corrected chain's Jacobian eigenvalue, or the rate fitted to a seeded run of either
variant): Brent's method in ``log mu`` on a bracket whose ends the rate must straddle.

The threshold does not depend on the chain's inertia to first order: a rate ``sigma``
moved by inertia to about ``sigma (1 - 4 Re sigma / (3 pi))`` keeps its zero.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence


def check_bracket(bracket: Sequence[float]) -> tuple[float, float]:
    """``(low, high)`` of a ``mu`` bracket: two finite numbers with ``0 < low < high``."""
    try:
        low, high = (float(b) for b in bracket)
    except (TypeError, ValueError):
        raise ValueError(f"threshold_bracket must be two numbers [low, high] with "
                         f"0 < low < high, got {bracket!r}") from None
    if not (math.isfinite(low) and math.isfinite(high) and 0.0 < low < high):
        raise ValueError(f"threshold_bracket must be two numbers [low, high] with "
                         f"0 < low < high, got {bracket!r}")
    return low, high


def zero_crossing(rate: Callable[[float], float], bracket: Sequence[float],
                  xtol: float = 1e-9) -> float:
    """The ``mu`` in ``bracket`` at which ``rate(mu)`` changes sign from negative to positive.

    Brent's method in ``log mu``, ``xtol`` the tolerance on ``log mu`` (so the relative
    tolerance on ``mu``). ``rate(low) < 0 < rate(high)`` is required: a ValueError names
    both rates otherwise, or the ``mu`` at which a rate is not finite.
    """
    from scipy.optimize import brentq  # not at the top: the Snakefile imports this

    low, high = check_bracket(bracket)
    if not (math.isfinite(xtol) and xtol > 0.0):
        raise ValueError(f"xtol must be finite and > 0, got {xtol!r}")
    f_low, f_high = float(rate(low)), float(rate(high))
    if not (f_low < 0.0 < f_high):
        raise ValueError(f"the bending rate does not change sign from negative to positive "
                         f"on mu in [{low:g}, {high:g}]: rates {f_low:.4g} and {f_high:.4g}")

    def f(log_mu: float) -> float:
        value = float(rate(math.exp(log_mu)))
        if not math.isfinite(value):
            raise ValueError(f"the bending rate is not finite at mu = {math.exp(log_mu):g}")
        return value

    return math.exp(brentq(f, math.log(low), math.log(high), xtol=xtol, rtol=4 * 2.0**-52))
