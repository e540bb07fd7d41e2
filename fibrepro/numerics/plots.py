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

from fibrepro.savefig import save_figure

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
    save_figure(fig, paths, dpi=110)
    plt.close(fig)


def render_stability_map(ds: xr.Dataset, paths: Sequence[str | Path]) -> None:
    """One panel per integrator: the largest stable step (smallest over the orientations)
    against stiffness, one line per ``Nr``; open triangles mark upper bounds (a step that
    was not run for its cost after every larger one failed)."""
    methods = [str(m) for m in ds["integrator"].values]
    fig, axes = plt.subplots(1, len(methods), figsize=(3.2 * len(methods), 3.2),
                             sharey=True, squeeze=False)
    E = ds["stiffness"].values
    colours = plt.cm.viridis(np.linspace(0, 0.85, ds.sizes["Nr"]))
    for ax, method in zip(axes[0], methods, strict=True):
        for colour, Nr in zip(colours, ds["Nr"].values, strict=True):
            cell = ds.sel(integrator=method, Nr=Nr)
            stable = (cell["status"] == "stable").all("orientation").values
            step = cell["step"].min("orientation").values
            ax.loglog(E[stable], step[stable], "o-", color=colour, ms=4, label=f"Nr = {Nr}")
            bound = cell["budget_step"].min("orientation").values
            upper = ~stable & np.isfinite(bound)
            ax.loglog(E[upper], bound[upper], "v", color=colour, mfc="none", ms=6)
        ax.set_title(LABELS.get(method, method), fontsize=9)
        ax.set_xlabel(r"$E/(\eta\dot\gamma)$")
        ax.grid(True, which="major", alpha=0.3)
    axes[0][0].set_ylabel("largest stable step (adaptive: mean step)")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="center left", bbox_to_anchor=(1.0, 0.5))
    _save(fig, paths)


def read_work_precision(path: str | Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def render_work_precision(rows: Sequence[dict[str, str]], paths: Sequence[str | Path],
                          reference_dt: float = 1e-3) -> None:
    """Error in R/L against run time, one panel per stiffness, one line per integrator over
    its step sizes or tolerances (successful runs); a star marks the thesis scheme at
    ``reference_dt``."""
    stiffnesses = sorted({float(r["stiffness"]) for r in rows})
    fig, axes = plt.subplots(1, len(stiffnesses), figsize=(4.0 * len(stiffnesses), 3.6),
                             sharey=True, squeeze=False)
    methods = list(dict.fromkeys(r["method"] for r in rows))
    colours = dict(zip(methods, plt.cm.tab10(np.arange(len(methods))), strict=True))
    for ax, E in zip(axes[0], stiffnesses, strict=True):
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
        ax.set_title(rf"$E/(\eta\dot\gamma) = {E:.0e}$".replace("e+0", r"\times10^"), fontsize=9)
        ax.set_xlabel("run time (s)")
        ax.grid(True, which="major", alpha=0.3)
    axes[0][0].set_ylabel(r"max error in $R/L$")
    handles: dict[str, object] = {}
    for ax in axes[0]:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    fig.legend(list(handles.values()), list(handles), fontsize=8, loc="center left",
               bbox_to_anchor=(1.0, 0.5))
    _save(fig, paths)
