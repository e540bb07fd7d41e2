"""Thesis Fig. 4.12: mean waviness of the fibres of the processed-part ensemble.

The mean over the fibres of the sine-fit waviness ``A/L`` (Eqs. 4.1-4.4) at every frame,
with its standard error. The thesis (Sec. 4.4.3) ties the times of large mean waviness to
the largest gap between the straight- and wavy-fibre moduli of Fig. 4.11 (checked there).
Measured here: where the waviness peaks, and whether the fibres straighten again between
flips (the thesis's curve rises and falls).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.statistics import waviness_mean
from fibrepro.figures.common import Finding, Measured, Quantity

NAME = "fig_4_12"
#: a processed-part figure: its sections, and its ensembles (one per variant)
SECTIONS, ensembles_needed = ec.PART_SECTIONS, ec.part_needed
TITLE = "mean fibre waviness of the processed-part ensemble"

#: "rises and falls": the mean waviness has at least two maxima whose prominence exceeds
#: this many standard errors; three, as ensemble_common.PEAK_PROMINENCE, so that
#: sampling noise alone makes such a maximum with a one-sided normal probability of
#: about 0.1 %
PROMINENCE_SE = 3.0


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    case = ec.part_case(config)
    variants = fc.variants(config)
    t = ensembles[(variants[0], case)].time.values
    mean = np.empty((len(variants), t.size))
    se = np.empty_like(mean)
    for i, v in enumerate(variants):
        mean[i], se[i] = waviness_mean(ensembles[(v, case)])
    ds = xr.Dataset(
        {"mean_A_over_L": (("variant", "time"), mean,
                           {"long_name": "mean waviness A/L over the fibres", "units": "1"}),
         "mean_A_over_L_se": (("variant", "time"), se,
                              {"long_name": "standard error of the mean A/L", "units": "1"})},
        coords={"variant": ("variant", variants, fc.VARIANT), "time": ("time", t, fc.TIME)})
    ds.attrs.update(ec.figure_attrs(TITLE, config, SECTIONS, ensembles), figure=NAME,
                    stiffness=float(config["processed_part"]["stiffness"]))
    return ds


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the number of significant maxima of the mean A/L, the largest mean
    A/L with its SE and its time."""
    from scipy.signal import find_peaks  # not at the top: the Snakefile imports this

    out: Measured = {}
    for v in fc.variant_names(ds):
        w = ds.mean_A_over_L.sel(variant=v).values
        se = ds.mean_A_over_L_se.sel(variant=v).values
        k = int(np.argmax(w))
        peaks = find_peaks(w, prominence=PROMINENCE_SE * float(np.max(se)))[0]
        out[f"{v}/maxima"] = Quantity(float(peaks.size))
        out[f"{v}/largest"] = Quantity(float(w[k]), float(se[k]))
        out[f"{v}/t_largest"] = Quantity(float(ds.time[k]))
    out["bent"] = Quantity(ec.bends(ds, float(ds.attrs["stiffness"])))
    return out


def judge(m: Measured) -> list[Finding]:
    """The mean waviness rises and falls."""
    return [Finding(claim="The mean waviness rises and falls as the fibres flip and "
                          "straighten (Fig. 4.12, Sec. 4.4.3).",
                    variant=v, verdict=fc.above(q["maxima"], 1.5), estimate=q["maxima"],
                    criterion=f"at least two maxima of prominence above {PROMINENCE_SE:g} "
                              "times the largest standard error",
                    measured=f"largest mean A/L {q['largest'].value:.4f} +- "
                             f"{q['largest'].se:.4f} at t = {q['t_largest'].value:g}",
                    converged=fc.converged(v, m["bent"].value))
            for v, q in fc.by_variant(m).items()]

def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Mean A/L against time, every variant in its colour and line style, +-2 SE band."""
    t = ds.time.values
    with st.rc():
        fig, axes = st.figure(1, 1, height=3.2)
        ax = axes[0, 0]
        for v in ds.variant.values:
            st.variant_band(ax, t, ds.mean_A_over_L.sel(variant=v).values,
                            ds.mean_A_over_L_se.sel(variant=v).values, str(v),
                            label=f"{v} variant")
        ax.set_xlabel(st.TIME)
        ax.set_ylabel(r"mean waviness $\langle A/L \rangle$")
        st.legend_below(fig, ncol=2)
        fig.suptitle(f"{TITLE} ({st.stiffness_label(ds.attrs['stiffness'])}; "
                     r"bands $\pm 2$ SE)")
        st.save(fig, paths)
