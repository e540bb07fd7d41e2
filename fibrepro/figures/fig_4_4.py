"""Thesis Fig. 4.4: waviness of the single fibres of Fig. 4.3 against time.

The runs are those of Fig. 4.3 (``Nr = 30``, ``p0 = [1/2, 1/2, 1/sqrt(2)]``, stiffnesses
2e5, 1e4 and 5e3): the workflow derives this artifact from Fig. 4.3's
(:func:`derive`), so the fibres are simulated once. Two waviness measures are plotted:
the sine fit of Eqs. 4.1-4.4 to the fibre's shape (:func:`fibrepro.shapes.waviness`) and
the same fit as the Appendix B listing computes it, which signs each joint's distance by
the rod's body-fixed vector ``u`` (:func:`fibrepro.shapes.listing_waviness`). The ODE of
the corrected variant does not carry ``u`` (only the twist enters its loads): on an
adaptive integrator its body vectors are rebuilt from the twist and rod 1's carried over
the dense output (:func:`fibrepro.rodchain.frames.body_vectors`), to 6e-5 on these runs,
which leaves the listing's waviness unchanged.

The thesis (Sec. 4.3) says the rigid fibre's waviness stays zero, the largest waviness
grows as the stiffness falls, and the semi-rigid fibre (1e4) spends more time in flexure
than the soft one (5e3), although the soft one reaches the highest peak.
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import pairwise
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.fig_4_3 as fig_4_3
import fibrepro.figures.single_fibre as sf
from fibrepro.figures.common import Finding, save

NAME = "fig_4_4"
SECTIONS = fig_4_3.SECTIONS
#: the figure whose artifact this one is derived from
DERIVED_FROM = fig_4_3.NAME
TITLE = "waviness of single fibres of several stiffnesses"

#: "the waviness remains zero": below this A/L (a sine of amplitude 1 % of the length)
STRAIGHT = 0.01
#: "in flexure": a waviness above this (as Fig. 3.3's "bent significantly")
FLEXED = 0.05
#: the two fibres the thesis compares for the time spent in flexure (Sec. 4.3)
SEMI_RIGID, SOFT = 1.0e4, 5.0e3
VARIABLES = ("A_over_L", "A_over_L_listing", "end_to_end_length", "critical_aspect_ratio")


def derive(runs: xr.Dataset) -> xr.Dataset:
    """This figure's artifact from Fig. 4.3's: the waviness and the same provenance."""
    ds = runs[list(VARIABLES)].copy()
    ds.attrs = {**runs.attrs, "title": f"Thesis Fig. 4.4: {TITLE}",
                "derived_from": "fig_4_3 (the same runs)"}
    return ds


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The figure's data from the configuration (runs Fig. 4.3's simulations)."""
    return derive(fig_4_3.compute(config))


COLOURS = ("C2", "C0", "C1", "C4", "C5")


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """A/L against time, one panel per waviness measure."""
    import matplotlib.pyplot as plt

    t = ds["time"].values
    fig, axes = plt.subplots(2, 1, figsize=(11, 6), layout="constrained", sharex=True,
                             sharey=True)
    panels = (("A_over_L", "sine fit to the shape (Eqs. 4.1-4.4)"),
              ("A_over_L_listing", "as the Appendix B listing computes it (signs from u)"))
    for ax, (name, title) in zip(axes, panels, strict=True):
        for k, E in enumerate(ds["stiffness"].values):
            for v in ds["variant"].values:
                tag = f"$E/\\eta\\dot\\gamma$ = {E:.0e}"
                if ds.sizes["variant"] > 1:
                    tag += f" ({v})"
                ax.plot(t, ds[name].sel(variant=v, stiffness=E), color=COLOURS[k % 5],
                        ls=sf.variant_style(str(v)), lw=1.0, label=tag)
        ax.axhline(FLEXED, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel("waviness $A/L$")
        ax.set_title(title, fontsize=9, loc="left")
    axes[0].legend(fontsize=8, frameon=False, loc="upper left")
    axes[-1].set_xlabel(r"time $\dot\gamma t$")
    axes[-1].set_xlim(t[0], t[-1])
    fig.suptitle(f"Fig. 4.4 replicated: {TITLE} ($N_r$ = {ds.attrs['Nr']}; dotted: "
                 f"A/L = {FLEXED})", fontsize=10)
    save(fig, paths)
    plt.close(fig)


def findings(ds: xr.Dataset) -> list[Finding]:
    """Rigid stays straight; the peak grows as stiffness falls; time spent in flexure."""
    stiff = sorted((float(E) for E in ds["stiffness"].values), reverse=True)
    rigid = stiff[0]
    peak, peak_l, frac = {}, {}, {}
    for v in ds["variant"].values:
        key = str(v)
        peak[key] = {E: float(ds["A_over_L"].sel(variant=v, stiffness=E).max()) for E in stiff}
        peak_l[key] = {E: float(ds["A_over_L_listing"].sel(variant=v, stiffness=E).max())
                       for E in stiff}
        frac[key] = {E: float(np.mean(ds["A_over_L"].sel(variant=v, stiffness=E).values
                                      > FLEXED)) for E in stiff}

    def rising(values: dict[float, float]) -> bool:
        seq = [values[E] for E in stiff]
        return all(b > a for a, b in pairwise(seq))

    span = float(ds["time"].values[-1])
    out = [
        Finding(
            claim=(f"The waviness of the relatively rigid fibre ({rigid:.0e}) remains zero "
                   "(Sec. 4.3)."),
            measured=sf.per_variant({
                v: (f"largest A/L over {span:g} flow units: {peak[v][rigid]:.1e} (shape), "
                    f"{peak_l[v][rigid]:.1e} (listing).") for v in peak}),
            criterion=f"largest A/L (both measures) below {STRAIGHT}",
            verdict=sf.over_variants({v: max(peak[v][rigid], peak_l[v][rigid]) < STRAIGHT
                                      for v in peak}),
        ),
        Finding(
            claim=("As the stiffness is reduced, the largest waviness a fibre reaches "
                   "increases (Sec. 4.3)."),
            measured=sf.per_variant({
                v: ("largest A/L " + ", ".join(
                    f"{peak[v][E]:.3g} (listing {peak_l[v][E]:.3g}) at {E:.0e}"
                    for E in stiff) + ".") for v in peak}),
            criterion="the largest A/L rises strictly as the stiffness falls, in both measures",
            verdict=sf.over_variants({v: rising(peak[v]) and rising(peak_l[v])
                                      for v in peak}),
        ),
    ]
    if SEMI_RIGID in stiff and SOFT in stiff:
        out.append(Finding(
            claim=("The semi-rigid fibre (1e4) spends more time in flexure than the flexible "
                   "one (5e3) (Sec. 4.3)."),
            measured=sf.per_variant({
                v: (f"fraction of the {span:g} flow units with A/L > {FLEXED}: "
                    f"{frac[v][SEMI_RIGID]:.1%} at 1e4, {frac[v][SOFT]:.1%} at 5e3.")
                for v in frac}),
            criterion=f"a larger fraction of time with A/L above {FLEXED} at 1e4 than at 5e3",
            verdict=sf.over_variants({v: frac[v][SEMI_RIGID] > frac[v][SOFT] for v in frac}),
        ))
    return out
