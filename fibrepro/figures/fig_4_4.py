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

import fibrepro.figures.common as fc
import fibrepro.figures.fig_4_3 as fig_4_3
import fibrepro.figures.single_fibre as sf
import fibrepro.figures.style as st
from fibrepro.figures.common import Finding, Measured, Quantity

NAME = "fig_4_4"
SECTIONS = fig_4_3.SECTIONS
#: the figure whose artifact this one is derived from
DERIVED_FROM = fig_4_3.NAME
TITLE = "waviness of single fibres of several stiffnesses"

#: "the waviness remains zero": below this A/L (a sine of amplitude 1 % of the length).
#: Chosen: a fifth of FLEXED, the bar of "in flexure", so that a fibre that "remains
#: straight" is far from flexed, not just below its bar
STRAIGHT = 0.01
#: "in flexure": a waviness above this, the bar of Fig. 3.3's "bent significantly" (its
#: BENT, whose reason is on that page), so that the two pages read flexure alike
FLEXED = 0.05
#: the two fibres the thesis compares for the time spent in flexure (Sec. 4.3): its
#: stiffnesses, not a choice
SEMI_RIGID, SOFT = 1.0e4, 5.0e3
VARIABLES = ("A_over_L", "A_over_L_listing", "end_to_end_length", "critical_aspect_ratio",
             "A_over_L_refined", "A_over_L_listing_refined", "refinement_ratio")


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
    t = ds["time"].values
    with st.rc():
        fig, axes = st.figure(2, 1, height=5.6, sharex=True, sharey=True)
        panels = (("A_over_L", "sine fit to the shape (Eqs. 4.1-4.4)"),
                  ("A_over_L_listing", "as the Appendix B listing computes it (signs from u)"))
        for ax, (name, title) in zip(axes[:, 0], panels, strict=True):
            for k, E in enumerate(ds["stiffness"].values):
                for v in ds["variant"].values:
                    ax.plot(t, ds[name].sel(variant=v, stiffness=E), lw=1.0,
                            **{**st.variant(str(v)), "color": st.series(k)},
                            label=st.stiffness_label(E))
            ax.axhline(FLEXED, color="0.5", lw=0.8, ls=":", label=f"$A/L = {FLEXED}$")
            ax.set_ylabel("waviness $A/L$")
            ax.set_title(title, loc="left")
        st.variant_key(axes[0, 0], ds["variant"].values)
        axes[-1, 0].set_xlabel(st.TIME)
        axes[-1, 0].set_xlim(t[0], t[-1])
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} ($N_r = {ds.attrs['Nr']}$)")
        st.save(fig, paths)


def _numbers(ds: xr.Dataset, v: str, E: float, suffix: str = "") -> tuple[float, ...]:
    """The largest A/L (shape, listing) and the fraction of the time above
    :data:`FLEXED` of one run (``suffix="_refined"``: of its refined run)."""
    w = ds[f"A_over_L{suffix}"].sel(variant=v, stiffness=E).values
    return (float(w.max()), float(ds[f"A_over_L_listing{suffix}"].sel(
        variant=v, stiffness=E).max()), float(np.mean(w > FLEXED)))


def measure(ds: xr.Dataset) -> Measured:
    """Per variant and stiffness: the largest A/L (shape and listing measures) and the
    fraction of the time above :data:`FLEXED`, each with its numerical error from the
    refined run of Fig. 4.3 (:func:`fibrepro.figures.common.refined`); per stiffness
    whether the fibre bends."""
    stiff, out = fig_4_3.stiffness_entries(ds)
    for iv, v in enumerate(fc.variant_names(ds)):
        ratio = float(ds["refinement_ratio"].values[iv])
        for E in stiff:
            for key, a, b in zip(("peak", "peak_listing", "flexed"), _numbers(ds, v, E),
                                 _numbers(ds, v, E, "_refined"), strict=True):
                out[f"{v}/{key}_{E:g}"] = fc.refined(a, b, ratio)
    return out


def _rise(a: Quantity, b: Quantity) -> Quantity:
    """``b / a - 1`` with the numerical errors carried to first order and added."""
    return Quantity(b.value / a.value - 1.0, 0.0,
                    abs(b.num / a.value) + abs(b.value * a.num / a.value**2))


def _difference(a: Quantity, b: Quantity) -> Quantity:
    """``a - b`` with the numerical errors added (they need not be independent)."""
    return Quantity(a.value - b.value, 0.0, a.num + b.num)


def judge(m: Measured) -> list[Finding]:
    """Rigid stays straight; the peak grows as stiffness falls; time spent in flexure."""
    stiff = fig_4_3.stiffnesses(m)
    rigid = stiff[0]
    span = m["span"].value
    bent = any(m[f"bent_{E:g}"].value for E in stiff[1:])
    out = []
    for v, q in fc.by_variant(m).items():
        peaks = (q[f"peak_{rigid:g}"], q[f"peak_listing_{rigid:g}"])
        straight = (max(peaks, key=lambda x: x.value) if all(np.isfinite(x.value)
                                                              for x in peaks)
                    else Quantity(np.nan))
        out.append(Finding(
            claim=(f"The waviness of the relatively rigid fibre ({rigid:.0e}) remains zero "
                   "(Sec. 4.3)."),
            variant=v, verdict=fc.below(straight, STRAIGHT), estimate=straight,
            criterion=f"largest A/L over {span:g} flow units (both measures) below {STRAIGHT}",
            converged=fc.converged_numbers(v, m[f"bent_{rigid:g}"].value, straight,
                                           resolution=fc.CONVERGED_FRACTION * STRAIGHT)))
        rises = [_rise(q[f"{kind}_{a:g}"], q[f"{kind}_{b:g}"])
                 for kind in ("peak", "peak_listing") for a, b in pairwise(stiff)]
        rise = (min(rises, key=lambda x: x.value) if all(np.isfinite(x.value) for x in rises)
                else Quantity(np.nan))
        out.append(Finding(
            claim=("As the stiffness is reduced, the largest waviness a fibre reaches "
                   "increases (Sec. 4.3)."),
            variant=v, verdict=fc.above(rise, 0.0), estimate=rise,
            criterion=("the smallest relative rise of the largest A/L from one stiffness to "
                       "the next softer one, in both measures, above 0"),
            measured="largest A/L " + ", ".join(
                f"{q[f'peak_{E:g}'].value:.3g} (listing {q[f'peak_listing_{E:g}'].value:.3g})"
                f" at {E:.0e}" for E in stiff),
            converged=fc.converged_numbers(v, bent, rise)))
        if SEMI_RIGID in stiff and SOFT in stiff:
            more = _difference(q[f"flexed_{SEMI_RIGID:g}"], q[f"flexed_{SOFT:g}"])
            out.append(Finding(
                claim=("The semi-rigid fibre (1e4) spends more time in flexure than the "
                       "flexible one (5e3) (Sec. 4.3)."),
                variant=v, verdict=fc.above(more, 0.0), estimate=more,
                criterion=(f"the fraction of the {span:g} flow units with A/L above "
                           f"{FLEXED} larger at 1e4 than at 5e3 (the estimate: the "
                           "difference)"),
                measured=(f"{q[f'flexed_{SEMI_RIGID:g}'].value:.1%} at 1e4, "
                          f"{q[f'flexed_{SOFT:g}'].value:.1%} at 5e3"),
                converged=fc.converged_numbers(v, m[f"bent_{SOFT:g}"].value, more)))
    return out


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the refined runs: per variant and flexible stiffness the
    largest waviness (listing's in brackets) and the time in flexure at the refined step
    against the figure's, every number from the artifact."""
    stiff = sorted((float(E) for E in ds["stiffness"].values), reverse=True)

    def cell(v: str, E: float) -> str:
        a, b = _numbers(ds, v, E), _numbers(ds, v, E, "_refined")
        return (f"{E:.0e}: largest A/L {b[0]:.3g} (listing {b[1]:.3g}) instead of "
                f"{a[0]:.3g} ({a[1]:.3g}), time in flexure {b[2]:.1%} instead of {a[2]:.1%}")

    return sf.refinement_by_stiffness(
        ds, stiff[1:], cell, "At the refined step or tolerance of Fig. 4.3's runs: ")


#: book snippets made from the artifact: ``_generated/fig_4_4_<key>.md``
SNIPPETS = {"refinement": refinement}
