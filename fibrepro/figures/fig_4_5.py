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

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.single_fibre as sf
from fibrepro.ensemble.design import case_id
from fibrepro.figures.common import Finding, save
from fibrepro.provenance import provenance_attrs

NAME = "fig_4_5"
SECTIONS = ("rod_chain", "ensembles", "fig_4_5")
TITLE = "orientation tensors of ensembles of several stiffnesses"

#: "the same pattern": largest |a_ij(rod chain) - a_ij(Jeffery)| over the run below this
SAME_TOL = 0.1
#: the thesis's reading (Sec. 4.3): stiffness -> drift
THESIS_DRIFT = {1.0e4: "C = 0", 5.0e3: "C = infinity"}


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(s) for s in config["fig_4_5"]["stiffness"]])


def compute(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset]
            ) -> xr.Dataset:
    cases = [case_id(float(s)) for s in config["fig_4_5"]["stiffness"]]
    ds = ec.orientation_block(ensembles, cases, sf.variants(config), config)
    sections = {s: config[s] for s in SECTIONS}
    ds.attrs.update(provenance_attrs(sections, **ec.ensemble_settings(ensembles)),
                    figure=NAME, title=TITLE, Nr=int(config["ensembles"]["Nr"]),
                    n_sample=int(config["ensembles"]["n_fibres"]),
                    seed=int(config["ensembles"]["seed"]))
    return ds


def findings(ds: xr.Dataset) -> list[Finding]:
    t = ds.time.values
    out: list[Finding] = []
    rigid = ds.stiffness.values.max()
    r = ds.sel(case=ds.case.values[int(np.argmax(ds.stiffness.values))])
    same, text = {}, {}
    for v in ds.variant.values:
        same_fibres = r.a_jeffery_same_fibres.sel(variant=v)
        gaps = {m: float(np.nanmax(np.abs(r.a.sel(variant=v).values -
                                          same_fibres.sel(jeffery=m).values)))
                for m in r.jeffery.values}
        same[v] = gaps["eq_2_8"] < SAME_TOL
        text[v] = (f"max |a_ij - a_ij(Jeffery)| = {gaps['eq_2_8']:.3f} with Eq. 2.8's ae, "
                   f"{gaps['chain']:.3f} with the chain's lambda ({int(r.n_fibres.sel(variant=v))} "
                   "fibres, the same directions)")
    out.append(Finding(
        claim=f"The rigid rod chains (E/(eta gamma_dot) = {rigid:g}) and Jeffery's fibres "
              "follow the same pattern, apart from finite-sample noise (Sec. 4.3).",
        measured=sf.per_variant(text),
        criterion=f"largest difference in any a_ij below {SAME_TOL:g} against the thesis's "
                  "Jeffery curve (Eq. 2.8's ae); both use the same fibres, so the difference "
                  "is not sampling noise",
        verdict=sf.over_variants(same)))
    for case in ds.case.values:
        c = ds.sel(case=case)
        stiffness = float(c.stiffness)
        if stiffness not in THESIS_DRIFT:
            continue
        holds, text = {}, {}
        control = c.orbit_drift_jeffery.sel(jeffery="chain").values
        for v in ds.variant.values:
            mean, se = c.orbit_drift.sel(variant=v).values
            drift = ec.drift_direction(mean, se)
            holds[v] = drift == THESIS_DRIFT[stiffness]
            start = t[-1] - ec.DRIFT_WINDOW
            a22 = ec.window_mean(t, c.a.sel(variant=v, component="22").values, start)
            a33 = ec.window_mean(t, c.a.sel(variant=v, component="33").values, start)
            text[v] = (f"mean change of arctan C {mean:+.3f} +- {se:.3f} rad: drift {drift} "
                       f"(Jeffery's fibres, chain lambda: {control[0]:+.3f}); a22 {a22:.3f}, "
                       f"a33 {a33:.3f} over t >= {start:g}")
        out.append(Finding(
            claim=f"At E/(eta gamma_dot) = {stiffness:g} the orbits drift toward "
                  f"{THESIS_DRIFT[stiffness]} (Sec. 4.3).",
            measured=sf.per_variant(text),
            criterion=f"per fibre, the median of arctan C (Eq. 2.9, the chain's ae) over the "
                      f"last {ec.DRIFT_WINDOW:g} flow units minus its initial value; its mean "
                      f"over the fibres beyond +-{ec.DRIFT_MIN:g} rad and 3 SE: positive is "
                      "C = infinity, negative C = 0",
            verdict=sf.over_variants(holds)))
    return out


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """One row per stiffness, one column per variant: the rod chains with +-2 SE bands and
    both Jeffery references from the same directions (thin lines)."""
    import matplotlib.pyplot as plt

    t = ds.time.values
    variants = list(ds.variant.values)
    shown = ("11", "22", "33", "13")
    n = ds.sizes["case"]
    fig, axes = plt.subplots(n, len(variants), figsize=(5.0 * len(variants), 2.8 * n),
                             sharex=True, sharey=True, squeeze=False)
    for j, v in enumerate(variants):
        for i, case in enumerate(ds.case.values):
            c, ax = ds.sel(case=case), axes[i, j]
            ec.draw_components(ax, t, c.a.sel(variant=v).values,
                               c.a_se.sel(variant=v).values, shown, label="rod chain")
            ec.draw_jeffery(ax, t, c.a_jeffery, shown)
            ax.set_title(f"{v}: E/(eta gamma_dot) = {float(c.stiffness):g}, "
                         f"{int(c.n_fibres.sel(variant=v))} fibres", fontsize=9)
    for ax in axes[:, 0]:
        ax.set_ylabel("a_ij")
    for ax in axes[-1]:
        ax.set_xlabel("time [1/gamma_dot]")
    axes[0, 0].set_ylim(-0.4, 1.0)
    axes[0, 0].legend(ncol=3, fontsize=6, loc="upper right")
    fig.tight_layout()
    save(fig, paths)
    plt.close(fig)
