"""Verdicts from intervals, for the figures that judge an estimate with its interval.

An estimate's interval ``[low, high]`` (``estimate +- z SE``, ``z`` stated by each figure)
decides a claim only when it lies wholly on one side: inside the region where the claim
holds, or inside the region where it fails; otherwise the verdict is ``undecided``.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from fibrepro.figures.common import Verdict
from fibrepro.figures.single_fibre import over_variants


def interval_verdict(low: float, high: float, holds_if: tuple[float, float],
                     fails_if: tuple[float, float]) -> Verdict:
    """``holds`` if ``[low, high]`` lies inside ``holds_if``, ``does not hold`` if inside
    ``fails_if``, else (or with a NaN bound) ``undecided``."""
    if not (np.isfinite(low) and np.isfinite(high)):
        return "undecided"
    if holds_if[0] <= low and high <= holds_if[1]:
        return "holds"
    if fails_if[0] <= low and high <= fails_if[1]:
        return "does not hold"
    return "undecided"


def combine(verdicts: Mapping[str, Verdict]) -> Verdict:
    """One verdict over the variants: the common one, a one-variant verdict, or
    ``undecided``."""
    values = set(verdicts.values())
    if len(values) == 1:
        return next(iter(values))
    if "undecided" in values:
        return "undecided"
    return over_variants({v: x == "holds" for v, x in verdicts.items()})
