"""Not a thesis figure: is the orbit drift inertial or elastic? A smaller-Reynolds control.

Sec. 4.3 of the thesis attributes the drift of the flexible fibres' orbits to their
flexibility. The rod chain carries particle inertia (``Re = 0.1``: the prefactors
``3 pi / (8 Re N^3)`` and ``pi / (2 N Re)`` of the angular and translational momentum
balances, Eqs. 2.77-2.78 in the listing's form), and inertia alone makes a rigid fibre's
orbit drift. This control runs the same sampled fibres at smaller ``Re`` for a flexible
and a rigid stiffness: a drift that stays as ``Re`` falls while the rigid fibres' vanishes
is elastic; one that falls with ``Re`` is inertial.

Only the corrected variant runs here: its ODE form is integrated by the implicit Radau
IIA of ``ensembles.corrected``, which takes the inertial relaxation (time scale ~ ``Re``)
in its stride. The thesis variant's explicit scheme is stable only for steps proportional
to ``Re`` (``dt = 1e-3`` at ``Re = 0.1``, Sec. 3.1), so each decade of ``Re`` costs ten
times its run time; it is not run. The fibres are the first ``n_fibres / 2`` directions of
the ensembles' seeded sample with ``drift_reynolds.n_fibres`` (independent draws: the
mirror images are not needed, ``C`` is even in ``p2``), run as one shard of
:func:`fibrepro.ensemble.run.run_shard`; the drift is that of
:func:`fibrepro.figures.ensemble_common.orbit_drift`.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.design import EnsembleCase
from fibrepro.ensemble.run import run_shard
from fibrepro.figures.common import Finding, Measured, Quantity, Z
from fibrepro.provenance import figure_attrs

NAME = "fig_drift_reynolds"
SECTIONS = ("rod_chain", "ensembles", NAME)
TITLE = "orbit drift against the particle Reynolds number"
VARIANT = "corrected"


def control_config(config: Mapping[str, Any], Re: float, stiffness: float
                   ) -> tuple[dict[str, Any], EnsembleCase]:
    """The ensemble configuration of one control run: ``Re``, this section's fibre count
    and span, one shard holding every simulated fibre."""
    sec = config[NAME]
    cfg = {s: copy.deepcopy(config[s]) for s in ("rod_chain", "ensembles")}
    cfg["rod_chain"]["Re"] = float(Re)
    n = int(sec["n_fibres"])
    cfg["ensembles"].update(n_fibres=n, shard_size=n, t_end=float(sec["t_end"]),
                            cases=[{"stiffness": float(stiffness), "thesis_dt": 1.0e-3}])
    return cfg, EnsembleCase(float(stiffness), 1.0e-3)


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Per (Re, stiffness): each fibre's end-to-end vector, and the mean drift of arctan C
    with its standard error (fibres independent)."""
    sec = config[NAME]
    Re = [float(x) for x in sec["Re"]]
    stiffness = [float(x) for x in sec["stiffness"]]
    Nr = int(config["ensembles"]["Nr"])
    drift = np.empty((len(Re), len(stiffness), 2))
    per_fibre = []
    work = np.empty((len(Re), len(stiffness)))
    t = p0 = None
    for i, r in enumerate(Re):
        row = []
        for j, E in enumerate(stiffness):
            cfg, case = control_config(config, r, E)
            ds = run_shard(cfg, VARIANT, case, 0, progress=False)
            t, p0 = ds.time.values, ds.p0.values
            p = ds.p_end_to_end.transpose("time", "fibre", "xyz").values
            drift[i, j] = ec.orbit_drift(t, p, Nr, paired=False)
            psi = ec.orbit_angle(p, Nr)
            row.append(np.median(psi[t >= t[-1] - ec.DRIFT_WINDOW], axis=0) - psi[0])
            work[i, j] = float(ds.total_rhs.values.sum())
        per_fibre.append(row)
    unit = {"units": "1"}
    return xr.Dataset(
        {"orbit_drift": (("Re", "stiffness", "estimate"), drift, {
            "long_name": "mean drift of the orbit angle arctan C (Eq. 2.9, the chain's ae) "
                         "over the last window, and its standard error", "units": "rad"}),
         "fibre_drift": (("Re", "stiffness", "fibre"), np.array(per_fibre), {
             "long_name": "each fibre's drift of arctan C", "units": "rad"}),
         "total_rhs": (("Re", "stiffness"), work, {
             "long_name": "right-hand side evaluations of the run (its cost)", **unit}),
         "p0": (("fibre", "xyz"), p0, {"long_name": "initial directions", **unit})},
        coords={"Re": ("Re", Re, {"long_name": "particle Reynolds number", **unit}),
                "stiffness": ("stiffness", stiffness,
                              {"long_name": "fibre stiffness E/(eta gamma_dot)", **unit}),
                "estimate": ("estimate", ["mean", "se"],
                             {"long_name": "value, standard error", **unit}),
                "fibre": ("fibre", np.arange(p0.shape[0]), {"long_name": "fibre", **unit}),
                "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ)},
        attrs={"figure": NAME, "variant": VARIANT,
               "Nr": Nr, "t_end": float(t[-1]), "drift_window": ec.DRIFT_WINDOW,
               **figure_attrs(f"Not in the thesis: {TITLE}", config, SECTIONS,
                              corrected=dict(config["ensembles"]["corrected"]))})


#: the drift "comes from flexibility" when at least this fraction of it is left at the
#: smallest Re (inertia gone by two decades) and the rigid fibres' stays below
#: DRIFT_MIN. Half is where the larger share of the drift changes sides: above it
#: flexibility carries most of it, below it inertia does
RETAINED = 0.5


def _interval(ds: xr.Dataset, Re: float, E: float) -> tuple[float, float, float]:
    mean, se = (float(x) for x in ds.orbit_drift.sel(Re=Re, stiffness=E).values)
    return mean, mean - Z * se, mean + Z * se


def retained(ds: xr.Dataset, E: float) -> tuple[float, float, float]:
    """The share of the drift at the largest Re left at the smallest, with an interval
    from the paired per-fibre change (the same fibres at each Re): ``1 + change / drift``."""
    hi, lo = max(ds.Re.values), min(ds.Re.values)
    first = ds.fibre_drift.sel(Re=hi, stiffness=E).values
    change = ds.fibre_drift.sel(Re=lo, stiffness=E).values - first
    ref = float(first.mean())
    se = float(change.std(ddof=1) / np.sqrt(change.size)) if change.size > 1 else np.nan
    m = float(change.mean())
    return 1 + m / ref, 1 + (m - Z * se) / ref, 1 + (m + Z * se) / ref


def measure(ds: xr.Dataset) -> Measured:
    """Per stiffness: the share of the drift kept at the smallest Re (paired interval) and
    the mean drift at each Re; the stiffest is the rigid control."""
    out: Measured = {}
    for E in map(float, ds.stiffness.values):
        kept = retained(ds, E)
        out[f"{E:g}_kept"] = Quantity(kept[0], (kept[2] - kept[1]) / (2 * Z))
        for r in map(float, ds.Re.values):
            mean, se = (float(x) for x in ds.orbit_drift.sel(Re=r, stiffness=E).values)
            out[f"{E:g}_drift_Re{r:g}"] = Quantity(mean, se)
    out["fibres"] = Quantity(float(ds.sizes["fibre"]))
    return out


def judge(m: Measured) -> list[Finding]:
    """The drift of each flexible stiffness is elastic (against the stiffest as control)."""
    stiff = sorted({float(k.split("_")[0]) for k in m if k.endswith("_kept")})
    Re = sorted({float(k.split("_Re")[1]) for k in m if "_drift_Re" in k}, reverse=True)
    rigid = max(stiff)

    def series(E: float) -> str:
        return ", ".join(f"{m[f'{E:g}_drift_Re{r:g}'].value:+.3f} +- "
                         f"{Z * m[f'{E:g}_drift_Re{r:g}'].se:.3f} at Re = {r:g}" for r in Re)

    out = []
    for E in stiff:
        if E == rigid:
            continue
        kept = m[f"{E:g}_kept"]
        control = m[f"{rigid:g}_drift_Re{Re[-1]:g}"]
        verdict = fc.all_of(fc.above(kept, RETAINED), fc.below(control, ec.DRIFT_MIN),
                            fc.above(control, -ec.DRIFT_MIN))
        if fc.below(kept, RETAINED) == "holds":
            verdict = "does not hold"
        elif verdict == "does not hold":   # only the control failed: no decision
            verdict = "undecided"
        out.append(Finding(
            claim=(f"The orbit drift of the flexible fibres (E/(eta gamma_dot) = {E:g}) comes "
                   "from their flexibility (Sec. 4.3), not from particle inertia."),
            variant=VARIANT, verdict=verdict, estimate=kept,
            criterion=(f"the share of the drift kept at Re = {Re[-1]:g} (paired over the same "
                       f"fibres) above {RETAINED:g} and the rigid fibres' drift there within "
                       f"+-{ec.DRIFT_MIN:g} rad (holds); the share kept below {RETAINED:g} "
                       "(does not hold)"),
            measured=(f"{int(m['fibres'].value)} fibres, mean drift of arctan C: {series(E)}; "
                      f"rigid control ({rigid:g}): {series(rigid)}"),
            converged="yes"))
    return out


def rhs_growth(ds: xr.Dataset) -> dict[float, float]:
    """Per stiffness: how much more a run costs at the smallest Re than at the largest,
    ``total_rhs(Re_min) / total_rhs(Re_max) - 1`` (right-hand sides, Jacobians included)."""
    hi, lo = max(ds.Re.values), min(ds.Re.values)
    return {float(E): float(ds.total_rhs.sel(Re=lo, stiffness=E)
                            / ds.total_rhs.sel(Re=hi, stiffness=E)) - 1.0
            for E in ds.stiffness.values}


def cost(ds: xr.Dataset) -> str:
    """The page's sentence on the cost of smaller Re, from the runs' solver counts."""
    hi, lo = max(ds.Re.values), min(ds.Re.values)
    growth = ", ".join(f"{100 * g:+.1f} % at E/(eta gamma_dot) = {E:g}"
                       for E, g in rhs_growth(ds).items())
    return (f"Right-hand sides per run from Re = {hi:g} to {lo:g}: {growth} "
            f"({ds.sizes['fibre']} fibres per run over {ds.attrs['t_end']:g} flow units).\n")


#: book snippets made from the artifact: ``_generated/fig_drift_reynolds_<key>.md``
SNIPPETS = {"cost": cost}


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Mean drift of arctan C (+-2 SE) against Re, one line per stiffness; each fibre's
    drift as faint points."""
    Re = ds.Re.values
    with st.rc():
        fig, axes = st.figure(1, 1, height=4.0)
        ax = axes[0, 0]
        for j, E in enumerate(ds.stiffness.values):
            mean, se = ds.orbit_drift.sel(stiffness=E).values.T
            ax.errorbar(Re, mean, yerr=Z * se, fmt="-o", color=st.series(j), capsize=3, ms=4,
                        label=st.stiffness_label(E))
            for i, r in enumerate(Re):
                y = ds.fibre_drift.values[i, j]
                ax.plot(np.full(y.size, r) * (1.0 + 0.04 * (j - 0.5)), y, ".", ms=2,
                        color=st.series(j), alpha=0.3)
        for m in (-ec.DRIFT_MIN, ec.DRIFT_MIN):
            ax.axhline(m, color="0.5", lw=0.7, ls=":")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xscale("log")
        ax.set_xlabel(r"particle Reynolds number $\mathrm{Re}$")
        ax.set_ylabel(r"drift of $\arctan C$ [rad]")
        ax.set_title(f"{ds.attrs['variant']} variant, {ds.sizes['fibre']} fibres, "
                     f"{ds.attrs['t_end']:g} flow units; dotted: $\\pm{ec.DRIFT_MIN:g}$ rad")
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"Not in the thesis: {TITLE}")
        st.save(fig, paths)
