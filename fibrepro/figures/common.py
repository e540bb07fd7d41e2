"""Shared pieces of the figure modules: claims, grids, plot style."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from fibrepro.savefig import save_figure

Verdict = Literal["holds", "does not hold", "holds only for the thesis variant",
                  "holds only for the corrected variant", "undecided"]


@dataclass(frozen=True)
class Finding:
    """One claim of the thesis about a figure and what the artifact shows.

    ``claim`` paraphrases the thesis (with its section), ``measured`` states the numbers
    the verdict rests on, ``criterion`` the threshold used to decide.
    """

    claim: str
    measured: str
    criterion: str
    verdict: Verdict


def materials(config: Mapping[str, Any]) -> dict[str, float]:
    """Phase properties of the ``materials`` section, as keyword arguments of the models."""
    m = config["materials"]
    return {
        "Em": float(m["Em"]),
        "Ef": float(m["Ef_over_Em"]) * float(m["Em"]),
        "nu_f": float(m["nu_f"]),
        "nu_m": float(m["nu_m"]),
        "Vf": float(m["Vf"]),
    }


def log_grid(spec: Mapping[str, Any]) -> np.ndarray:
    """``num`` points from ``start`` to ``stop``, evenly spaced in log10."""
    return np.geomspace(float(spec["start"]), float(spec["stop"]), int(spec["num"]))


def linear_grid(spec: Mapping[str, Any]) -> np.ndarray:
    """``num`` points from ``start`` to ``stop``, evenly spaced."""
    return np.linspace(float(spec["start"]), float(spec["stop"]), int(spec["num"]))


def save(fig: Any, paths: list[str]) -> None:
    """Save a matplotlib figure to every path (format from the suffix), byte-reproducibly
    (:func:`fibrepro.savefig.save_figure`)."""
    save_figure(fig, paths, dpi=150)


def subsample(n: int, target: int = 15) -> slice:
    """A slice picking about ``target`` of ``n`` points, for marker overlays."""
    return slice(None, None, max(1, n // target))
