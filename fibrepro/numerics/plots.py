"""Figures of the Numerics page: the stability map and the work-precision diagram.

Both are drawn from committed results (``benchmarks/results/``), so the book shows the
latest measurement without rerunning it; ``snakemake --cores 2 numerics`` remeasures.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import xarray as xr

import fibrepro.figures.style as st

#: labels of the integrators (stability map and work-precision CSV)
LABELS = {
    "scheme-thesis": "thesis scheme, thesis variant",
    "thesis-scheme": "thesis scheme, thesis variant",
    "scheme-corrected": "thesis scheme, corrected variant",
    "corrected-scheme": "thesis scheme, corrected variant",
    "rk4": "RK4", "dopri5": "DOPRI5 (adaptive)", "radau": "Radau IIA (numba, adaptive)",
    "scipy-radau": "scipy Radau", "scipy-bdf": "scipy BDF", "scipy-lsoda": "scipy LSODA",
}


def _save(fig: plt.Figure, paths: Sequence[str | Path]) -> None:
    for path in paths:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    st.save(fig, [str(p) for p in paths])


def _panels(n: int, height: float) -> tuple[plt.Figure, list]:
    """``n`` panels in rows of at most three at the book's width (shared y axis)."""
    cols = min(n, 3)
    rows = -(-n // cols)
    fig, axes = st.figure(rows, cols, height=height * rows + 0.9, sharey=True)
    flat = list(axes.ravel())
    for ax in flat[n:]:
        ax.set_axis_off()
    return fig, flat[:n]


def render_stability_map(ds: xr.Dataset, paths: Sequence[str | Path]) -> None:
    """One panel per integrator: the largest stable step (smallest over the orientations)
    against stiffness, one line per ``Nr``; open triangles mark upper bounds (a step that
    was not run for its cost after every larger one failed)."""
    methods = [str(m) for m in ds["integrator"].values]
    with st.rc():
        fig, axes = _panels(len(methods), 2.4)
        _stability_panels(ds, methods, axes)
        axes[0].set_ylabel("largest stable step")
        st.legend_below(fig, ncol=4)
        fig.suptitle("largest stable step (adaptive methods: mean step); open triangles: "
                     "upper bounds")
        _save(fig, paths)


def _stability_panels(ds: xr.Dataset, methods: list[str], axes: list) -> None:
    E = ds["stiffness"].values
    colours = [st.series(k) for k in range(ds.sizes["Nr"])]
    for ax, method in zip(axes, methods, strict=True):
        for colour, Nr in zip(colours, ds["Nr"].values, strict=True):
            cell = ds.sel(integrator=method, Nr=Nr)
            stable = (cell["status"] == "stable").all("orientation").values
            step = cell["step"].min("orientation").values
            ax.loglog(E[stable], step[stable], "o-", color=colour, ms=4, label=f"$N_r = {Nr}$")
            bound = cell["budget_step"].min("orientation").values
            upper = ~stable & np.isfinite(bound)
            ax.loglog(E[upper], bound[upper], "v", color=colour, mfc="none", ms=6)
        ax.set_title(LABELS.get(method, method))
        ax.set_xlabel(st.STIFFNESS)
        ax.grid(True, which="major", alpha=0.3)


def read_work_precision(path: str | Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def render_work_precision(rows: Sequence[dict[str, str]], paths: Sequence[str | Path],
                          reference_dt: float = 1e-3) -> None:
    """Error in R/L against run time, one panel per stiffness, one line per integrator over
    its step sizes or tolerances (successful runs); a star marks the thesis scheme at
    ``reference_dt``."""
    stiffnesses = sorted({float(r["stiffness"]) for r in rows})
    with st.rc():
        fig, axes = _panels(len(stiffnesses), 2.8)
        _work_precision_panels(rows, stiffnesses, axes, reference_dt)
        axes[0].set_ylabel(r"max error in $R/L$")
        st.legend_below(fig, ncol=3)
        _save(fig, paths)


def _work_precision_panels(rows: Sequence[dict[str, str]], stiffnesses: list[float],
                           axes: list, reference_dt: float) -> None:
    methods = list(dict.fromkeys(r["method"] for r in rows))
    colours = {m: st.series(k) for k, m in enumerate(methods)}
    for ax, E in zip(axes, stiffnesses, strict=True):
        for method in methods:
            runs = [r for r in rows if float(r["stiffness"]) == E and r["method"] == method
                    and r["status"] == "ok" and float(r["error"]) > 0]
            if not runs:
                continue
            runs.sort(key=lambda r: float(r["seconds"]))
            ax.loglog([float(r["seconds"]) for r in runs], [float(r["error"]) for r in runs],
                      "o-", ms=3, color=colours[method], label=LABELS.get(method, method))
            for r in runs:
                if method == "thesis-scheme" and float(r["value"]) == reference_dt:
                    ax.loglog(float(r["seconds"]), float(r["error"]), "*", ms=12,
                              color=colours[method])
        ax.set_title(st.stiffness_label(E))
        ax.set_xlabel("run time [s]")
        ax.grid(True, which="major", alpha=0.3)
