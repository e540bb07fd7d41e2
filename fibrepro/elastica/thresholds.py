"""Thresholds of the compressional buckling problem: where bending modes become unstable.

In each parity class the rigid motion (translation, rate 1, even; rotation, rate 2, odd)
always grows; the ``k``-th bending mode of the class is unstable once ``k + 1`` rates of
the class have a positive real part. The ``k``-th threshold of a class is therefore the
``mu`` at which the ``(k + 1)``-th largest real part of that class's rates crosses zero,
found by Brent's method on a bracket in ``log mu``. Ordered rates are continuous in
``mu``, so the crossing is well defined even where two modes meet and turn into a
complex pair.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from . import chebyshev, finite_difference
from .problem import PARITIES, ElasticaProblem

#: the discretisations by name: each maps (problem, parity) to rates, largest first
Solver = Callable[[ElasticaProblem, str, int | None], NDArray[np.complex128]]
SOLVERS: dict[str, Solver] = {
    "chebyshev": lambda problem, parity, n: chebyshev.eigenvalues(
        problem, n=n or chebyshev.DEFAULT_N, parity=parity),
    "finite_difference": lambda problem, parity, n: finite_difference.eigenvalues(
        problem, n=n or finite_difference.DEFAULT_N, count=8, parity=parity),
}


def _solver(method: str) -> Solver:
    if method not in SOLVERS:
        raise ValueError(f"method must be one of {tuple(SOLVERS)}, got {method!r}")
    return SOLVERS[method]


def bending_rate(mu: float, drag_ratio: float, parity: str, k: int,
                 method: str = "chebyshev", n: int | None = None) -> float:
    """Real part of the ``(k + 1)``-th largest rate of the class: the ``k``-th bending mode.

    ``k >= 1``; positive exactly when at least ``k`` bending modes of that parity grow.
    ``n``: the discretisation's size (default its module's ``DEFAULT_N``).
    """
    if parity not in PARITIES:
        raise ValueError(f"parity must be one of {PARITIES}, got {parity!r}")
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise ValueError(f"k (bending mode number) must be an integer >= 1, got {k!r}")
    rates = _solver(method)(ElasticaProblem(mu, drag_ratio), parity, n)
    return float(rates[k].real)


def threshold(drag_ratio: float, parity: str, k: int, method: str = "chebyshev",
              bracket: tuple[float, float] = (1.0, 1.0e5), rtol: float = 1e-10,
              n: int | None = None) -> float:
    """The ``mu`` at which the ``k``-th bending mode of ``parity`` becomes unstable.

    Brent's method in ``log mu`` on ``bracket`` (the rate must change sign across it);
    ``rtol`` is the relative tolerance on ``mu``; ``n`` as in :func:`bending_rate`.
    """
    from scipy.optimize import brentq  # not at the top: the Snakefile imports this

    lo, hi = (math.log(b) for b in bracket)

    def f(log_mu: float) -> float:
        return bending_rate(math.exp(log_mu), drag_ratio, parity, k, method, n)

    f_lo, f_hi = f(lo), f(hi)
    if not (f_lo < 0.0 < f_hi):
        raise ValueError(f"bending mode {k} ({parity}) does not turn unstable inside mu in "
                         f"{bracket}: rates {f_lo:.4g} and {f_hi:.4g} at its ends")
    return math.exp(brentq(f, lo, hi, xtol=rtol, rtol=rtol))


def threshold_sequence(drag_ratio: float, count: int, method: str = "chebyshev",
                       bracket: tuple[float, float] = (1.0, 1.0e5), rtol: float = 1e-10
                       ) -> list[tuple[float, str, int]]:
    """The first ``count`` thresholds over both parities, ascending: ``(mu, parity, k)``.

    ``count`` thresholds of each parity are found, so the list is complete whatever the
    order of the parities.
    """
    found: list[tuple[float, str, int]] = []
    for parity in PARITIES:
        for k in range(1, count + 1):
            found.append((threshold(drag_ratio, parity, k, method, bracket, rtol), parity, k))
    return sorted(found)[:count]
