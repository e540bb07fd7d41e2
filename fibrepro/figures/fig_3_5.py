"""Thesis Fig. 3.5: orientation tensor of 1000 flexible fibres against Jeffery's equation.

An initially isotropic ensemble (``a_ij = delta_ij / 3``) of rod chains with ``Nr = 30``
rods (aspect ratio 30) at ``E / (eta gamma_dot) = 2e3`` in simple shear, against Jeffery's
rigid fibres started from the same directions. The thesis (Sec. 3.3) says that the rod
chains

* move with a shorter period than Jeffery's fibres;
* drift: ``a22`` falls toward 0 while ``a11``, ``a33``, ``a13`` keep oscillating (the
  fibres leave the vorticity axis);
* show "double peaks" in ``a_ij``, which it explains by the ends of strongly bent fibres
  springing back.

Measured here with Monte Carlo standard errors (``+-2 SE`` bands) for both model variants.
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

NAME = "fig_3_5"
SECTIONS = ("rod_chain", "ensembles", "fig_3_5")
TITLE = "orientation tensor of a flexible-fibre ensemble against Jeffery"

#: "shorter period": the rod chains' flip spacing (a11 minima) at least this fraction
#: shorter than Jeffery's
PERIOD_STEP = 0.05
#: "double peaks": two significant extrema of one component (a11 minima, a22 and a33
#: maxima) closer than this fraction of the flip spacing of Jeffery's fibres (chain shape
#: factor), where Jeffery's curves have none
DOUBLE_FRACTION = 0.25
#: the components searched for double peaks, and the sign that makes their extrema maxima
DOUBLE_COMPONENTS = {"11": -1.0, "22": 1.0, "33": 1.0}


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(config["fig_3_5"]["stiffness"])])


def compute(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset]
            ) -> xr.Dataset:
    """``a_ij`` of both variants with standard errors and Jeffery's from the same sample."""
    case = case_id(float(config["fig_3_5"]["stiffness"]))
    ds = ec.orientation_block(ensembles, [case], sf.variants(config), config).isel(case=0)
    sections = {s: config[s] for s in SECTIONS}
    first = ensembles[(sf.variants(config)[0], case)]
    ds.attrs.update(provenance_attrs(sections, **ec.ensemble_settings(ensembles)),
                    figure=NAME, title=TITLE, Nr=int(config["ensembles"]["Nr"]),
                    n_sample=int(config["ensembles"]["n_fibres"]),
                    seed=int(config["ensembles"]["seed"]), paired=int(first.attrs["paired"]))
    return ds


def double_peaks(t: np.ndarray, a: np.ndarray, se: np.ndarray | None, spacing: float
                 ) -> dict[str, list[float]]:
    """Per component, the times of extrema that follow the previous one within
    ``DOUBLE_FRACTION * spacing`` (``a``, ``se``: time x component)."""
    out = {}
    for name, sign in DOUBLE_COMPONENTS.items():
        k = ec.COMPONENTS.index(name)
        idx = ec.peaks(sign * a[:, k], None if se is None else se[:, k])
        close = np.flatnonzero(np.diff(t[idx]) < DOUBLE_FRACTION * spacing)
        out[name] = [float(t[idx][j + 1]) for j in close]
    return out


def _count(doubles: dict[str, list[float]]) -> int:
    return sum(len(v) for v in doubles.values())


def findings(ds: xr.Dataset) -> list[Finding]:
    t = ds.time.values
    jef = {m: ds.a_jeffery.sel(jeffery=m).values for m in ds.jeffery.values}
    t_j = {m: ec.flip_period(t, a[:, 0]) for m, a in jef.items()}
    jeffery_doubles = _count(double_peaks(t, jef["chain"], None, t_j["chain"]))
    period, drift, double = {}, {}, {}
    p_text, d_text, dp_text = {}, {}, {}
    start = t[-1] - ec.DRIFT_WINDOW
    control = ds.orbit_drift_jeffery.sel(jeffery="chain").values
    for v in ds.variant.values:
        a, se = ds.a.sel(variant=v).values, ds.a_se.sel(variant=v).values
        tp = ec.flip_period(t, a[:, 0], se[:, 0], DOUBLE_FRACTION * t_j["chain"])
        period[v] = bool(np.isfinite(tp) and tp < (1 - PERIOD_STEP) * t_j["eq_2_8"])
        p_text[v] = (f"flip spacing {tp:.1f} (flips at "
                     f"{', '.join(f'{x:g}' for x in ec.flips(t, a[:, 0], se[:, 0]))}) against "
                     f"Jeffery's {t_j['eq_2_8']:.1f} with Eq. 2.8's ae and {t_j['chain']:.1f} "
                     "with the chain's lambda (the rigid rod chain)")
        mean, err = ds.orbit_drift.sel(variant=v).values
        direction = ec.drift_direction(mean, err)
        drift[v] = direction == "C = infinity"
        a22 = ec.window_mean(t, a[:, 1], start)
        d_text[v] = (f"mean change of arctan C {mean:+.3f} +- {err:.3f} rad: drift "
                     f"{direction} (Jeffery's fibres: {control[0]:+.3f}); a22 over t >= "
                     f"{start:g}: {a22:.3f} against {float(np.mean(jef['chain'][:, 1])):.3f} "
                     "for Jeffery's over the run")
        found = double_peaks(t, a, se, t_j["chain"])
        double[v] = _count(found) > jeffery_doubles
        dp_text[v] = "; ".join(f"a{k}: {len(x)} ({', '.join(f'{y:g}' for y in x)})"
                               for k, x in found.items()) + f" (Jeffery: {jeffery_doubles})"
    return [
        Finding(claim="The flexible fibres' orientation tensor oscillates with a shorter "
                      "period than Jeffery's (Sec. 3.3).",
                measured=sf.per_variant(p_text),
                criterion=f"mean spacing of the flips (a11 minima of prominence > "
                          f"{ec.PEAK_PROMINENCE:g} SE; the second dip of a double flip, "
                          f"within {DOUBLE_FRACTION:g} x Jeffery's chain spacing, not "
                          f"counted) at least {PERIOD_STEP:.0%} shorter than Jeffery's with "
                          "Eq. 2.8's ae, the thesis's comparison",
                verdict=sf.over_variants(period)),
        Finding(claim="The orbits drift: a22 falls toward 0 while a11, a33 and a13 keep "
                      "oscillating (Sec. 3.3).",
                measured=sf.per_variant(d_text),
                criterion=f"a drift toward C = infinity (a22 -> 0): per fibre the median "
                          f"of arctan C over the last {ec.DRIFT_WINDOW:g} flow units minus "
                          f"its initial value, mean over the fibres above {ec.DRIFT_MIN:g} rad "
                          "and 3 SE",
                verdict=sf.over_variants(drift)),
        Finding(claim="The rod chains' a_ij show 'double peaks' (Sec. 3.3).",
                measured=sf.per_variant(dp_text),
                criterion=f"significant extrema of a11 (minima), a22 or a33 (maxima) closer "
                          f"than {DOUBLE_FRACTION:g} x Jeffery's flip spacing, more of them "
                          "than Jeffery's curves have",
                verdict=sf.over_variants(double)),
    ]


def render(ds: xr.Dataset, paths: list[str]) -> None:
    import matplotlib.pyplot as plt

    t = ds.time.values
    variants = list(ds.variant.values)
    fig, axes = plt.subplots(len(variants), 1, figsize=(7.5, 3.0 * len(variants)),
                             sharex=True, squeeze=False)
    shown = ("11", "22", "33", "13")
    for ax, v in zip(axes[:, 0], variants, strict=True):
        ec.draw_components(ax, t, ds.a.sel(variant=v).values, ds.a_se.sel(variant=v).values,
                           shown, label="rod chain")
        ec.draw_jeffery(ax, t, ds.a_jeffery, shown, label=v == variants[0])
        ax.set_ylabel("a_ij")
        ax.set_title(f"{v} variant, E/(eta gamma_dot) = {float(ds.stiffness):g}, "
                     f"{int(ds.n_fibres.sel(variant=v))} fibres (bands +-2 SE)", fontsize=9)
        ax.set_ylim(-0.4, 1.0)
    axes[0, 0].legend(ncol=3, fontsize=6, loc="upper right")
    axes[-1, 0].set_xlabel("time [1/gamma_dot]")
    fig.tight_layout()
    save(fig, paths)
    plt.close(fig)
