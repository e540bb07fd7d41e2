"""Thesis Fig. 4.5: orientation tensors of 1000-fibre ensembles of several stiffnesses.

Initially isotropic ensembles of rod chains (``Nr = 30``, aspect ratio 30, ``Re = 0.1``)
at ``E / (eta gamma_dot) = 2e5`` (the rigid fibre), ``1e4`` and ``5e3``, and Jeffery's
fibres from the same directions. The thesis (Sec. 4.3) says

* the rigid rod chains and Jeffery's fibres follow the same pattern, not overlapping
  perfectly only because the sample is finite;
* at ``1e4`` the orbits drift toward ``C = 0``: ``a33`` and ``a13`` fall toward 0, ``a22``
  rises slowly (the fibres turn toward the vorticity axis x2);
* at ``5e3`` they drift toward ``C = infinity``: ``a22`` falls toward 0 (the fibres leave
  the vorticity axis for the shear plane).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.design import case_id
from fibrepro.figures.common import Finding, Measured, Quantity

NAME = "fig_4_5"
SECTIONS = ("rod_chain", "ensembles", "fig_4_5")
TITLE = "orientation tensors of ensembles of several stiffnesses"

#: "the same pattern": largest |a_ij(rod chain) - a_ij(Jeffery)| over the run below
#: this. Chosen: a tenth of a11's swing from 1 to 0 in a flip and several Monte Carlo
#: standard errors of the curves (of order 0.01 for 1000 fibres, the bands), so that
#: sampling noise alone does not fail it, while a flip displaced by a tenth of a period
#: moves a_ij by more
SAME_TOL = 0.1
#: the thesis's reading (Sec. 4.3): stiffness -> drift
THESIS_DRIFT = {1.0e4: "C = 0", 5.0e3: "C = infinity"}


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(s) for s in config["fig_4_5"]["stiffness"]])


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    cases = [case_id(float(s)) for s in config["fig_4_5"]["stiffness"]]
    ds = ec.orientation_block(ensembles, cases, fc.variants(config), config)
    ds.attrs.update(ec.figure_attrs(TITLE, config, SECTIONS, ensembles), figure=NAME,
                    **ec.sample_attrs(config))
    return ds


def measure(ds: xr.Dataset) -> Measured:
    """Per case: the stiffness and whether the fibres bend; per case and variant the flip
    spacing, the orbit drift with its SE, the late a22 and a33, and the largest gap to
    Jeffery's fibres (same directions) under each reference."""
    t = ds.time.values
    out: Measured = {}
    for case in map(str, ds.case.values):
        c = ds.sel(case=case)
        E = float(c.stiffness)
        out[f"stiffness_{case}"] = Quantity(E)
        out[f"bent_{case}"] = Quantity(ec.bends(ds, E))
        out[f"jeffery_drift_{case}"] = Quantity(float(
            c.orbit_drift_jeffery.sel(jeffery="chain")[0]))
        for v in fc.variant_names(ds):
            a, se = c.a.sel(variant=v).values, c.a_se.sel(variant=v).values
            out[f"{v}/{case}_spacing"] = Quantity(ec.flip_period(t, a[:, 0], se[:, 0]))
            out[f"{v}/{case}_drift"] = Quantity(*map(float, c.orbit_drift.sel(variant=v)))
            out[f"{v}/{case}_late_a22"] = ec.late_mean(t, a[:, 1], se[:, 1])
            out[f"{v}/{case}_late_a33"] = ec.late_mean(t, a[:, 2], se[:, 2])
            same = c.a_jeffery_same_fibres.sel(variant=v)
            for ref in fc.REFERENCES:
                out[f"{v}/{case}_gap_{ref}"] = Quantity(float(np.nanmax(np.abs(
                    a - same.sel(jeffery=ref).values))))
    return out


def judge(m: Measured) -> list[Finding]:
    """Rigid chains follow Jeffery's fibres (either reference); the thesis's drifts."""
    cases = {k.removeprefix("stiffness_"): q.value for k, q in m.items()
             if k.startswith("stiffness_")}
    rigid = max(cases, key=cases.get)
    out = []
    for v, q in fc.by_variant(m).items():
        verdict, reference = fc.close_to_jeffery(q, f"{rigid}_gap_", SAME_TOL)
        out.append(Finding(
            claim=f"The rigid rod chains (E/(eta gamma_dot) = {cases[rigid]:g}) and "
                  "Jeffery's fibres follow the same pattern, apart from finite-sample noise "
                  "(Sec. 4.3).",
            variant=v, verdict=verdict, estimate=q[f"{rigid}_gap_eq_2_8"],
            criterion=f"largest difference in any a_ij below {SAME_TOL:g}; both use the same "
                      "fibres, so the difference is not sampling noise",
            measured=f"{q[f'{rigid}_gap_eq_2_8'].value:.3f} against Eq. 2.8's cylinder, "
                     f"{q[f'{rigid}_gap_chain'].value:.3f} against the chain's lambda",
            converged=fc.converged(v, m[f"bent_{rigid}"].value), reference=reference))
        for case, E in cases.items():
            if E not in THESIS_DRIFT:
                continue
            drift = q[f"{case}_drift"]
            out.append(Finding(
                claim=f"At E/(eta gamma_dot) = {E:g} the orbits drift toward "
                      f"{THESIS_DRIFT[E]} (Sec. 4.3).",
                variant=v, verdict=ec.drift_verdict(drift, THESIS_DRIFT[E]), estimate=drift,
                criterion=ec.DRIFT_CRITERION,
                measured=f"Jeffery's fibres (chain lambda): "
                         f"{m[f'jeffery_drift_{case}'].value:+.3f} rad; late a22 "
                         f"{q[f'{case}_late_a22'].value:.3f}, a33 "
                         f"{q[f'{case}_late_a33'].value:.3f}",
                converged=fc.converged(v, m[f"bent_{case}"].value)))
    return out

def drifts(ds: xr.Dataset) -> str:
    """The measured drift of every case the thesis gives a direction for, per variant,
    with its verdict: a markdown list for the pages (errata) that discuss it."""
    found = [f for f in fc.findings(sys.modules[__name__], ds) if "drift toward" in f.claim]
    return "\n".join(f"- {f.claim.split(' (Sec.')[0]}, {f.variant} variant: mean change of "
                     f"arctan C {f.estimate.value:+.3f} +- {f.estimate.se:.3f} rad "
                     f"(interval {f.effect.split(' ', 1)[1]}): **{f.reading}**"
                     for f in found) + "\n"


def rigid(ds: xr.Dataset) -> str:
    """The rigid chains' largest a_ij gap to Jeffery's fibres, per variant and reference."""
    m = measure(ds)
    case = max((k.removeprefix("stiffness_") for k in m if k.startswith("stiffness_")),
               key=lambda c: m[f"stiffness_{c}"].value)
    return "; ".join(
        f"{v} variant: {m[f'{v}/{case}_gap_chain'].value:.3f} against the chain's own shape "
        f"factor, {m[f'{v}/{case}_gap_eq_2_8'].value:.2f} against Eq. 2.8's cylinder"
        for v in fc.variant_names(ds)) + ".\n"


#: book snippets made from the artifact: ``_generated/fig_4_5_<key>.md``
SNIPPETS = {"drifts": drifts, "rigid": rigid}


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """One row per stiffness, one column per variant: the rod chains with +-2 SE bands and
    both Jeffery references from the same directions (thin lines), one legend below."""
    t = ds.time.values
    variants = [str(v) for v in ds.variant.values]
    shown = ("11", "22", "33", "13")
    n = ds.sizes["case"]
    with st.rc():
        fig, axes = st.figure(n, len(variants), height=2.1 * n + 1.0, sharex=True,
                              sharey=True)
        for j, v in enumerate(variants):
            for i, case in enumerate(ds.case.values):
                c, ax = ds.sel(case=case), axes[i, j]
                ec.draw_components(ax, t, c.a.sel(variant=v).values,
                                   c.a_se.sel(variant=v).values, shown, variant=v)
                ec.draw_jeffery(ax, t, c.a_jeffery, shown)
                ax.set_title(f"{v}: {st.stiffness_label(float(c.stiffness))}, "
                             f"{int(c.n_fibres.sel(variant=v))} fibres", loc="left")
        for ax in axes[:, 0]:
            ax.set_ylabel("$a_{ij}$")
        for ax in axes[-1]:
            ax.set_xlabel(st.TIME)
        axes[0, 0].set_ylim(-0.4, 1.0)
        st.legend_below(fig, ncol=3)
        fig.suptitle(rf"{TITLE} (bands $\pm 2$ SE)")
        st.save(fig, paths)
