"""Thesis Fig. 4.7: Tandon-Weng constants of an aligned lamina against fibre aspect ratio.

The thesis (Sec. 4.4.1, discussion of Fig. 4.7) says that E11 rises with the aspect ratio
and levels off, while E22 and nu12 hardly change. The artifact holds the Tandon-Weng
constants (Eqs. 2.106-2.117, with the corrections recorded on the errata page), the same
constants from a Mori-Tanaka computation with full tensors (Eqs. 2.95, 2.99, 2.105) as an
independent check, and nu12 as the Appendix B listing computes it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.figures.common import (
    Finding,
    Measured,
    Quantity,
    log_grid,
    materials,
)
from fibrepro.micromechanics import (
    Constituents,
    mori_tanaka_constants,
    tandon_weng_constants,
)
from fibrepro.provenance import figure_attrs

NAME = "fig_4_7"
SECTIONS = ("materials", "fig_4_7")
TITLE = "Tandon-Weng constants against fibre aspect ratio"

#: "hardly changes" is read against the rise of E11 that the same sentence describes: a
#: constant hardly changes when its relative variation over the plotted range is below
#: this fraction of E11's relative variation. A stated choice: E11 then changes at least
#: ten times as much as the constant
HARDLY_CHANGES = 0.1
#: "levels off": by the largest plotted aspect ratio E11 has reached this share of the
#: stiffening an infinitely long fibre gives (E11 - Em at LONG_FIBRE_AR). Chosen: the
#: curve can then gain at most the last twentieth of its rise beyond the plot, which
#: reads as flat; the aspect ratio where the share is first reached is reported with it
PLATEAU_FRACTION = 0.95
#: aspect ratio standing in for an infinitely long fibre
LONG_FIBRE_AR = 1.0e6


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The data behind Fig. 4.7 on the configured aspect-ratio grid."""
    mat = materials(config)
    ar = log_grid(config["fig_4_7"]["aspect_ratio"])
    phases = [Constituents(ar=a, **mat) for a in ar]
    tw = [tandon_weng_constants(c) for c in phases]
    listing = [tandon_weng_constants(c, nu12_form="thesis_listing") for c in phases]
    mt = [mori_tanaka_constants(c) for c in phases]
    long_fibre = tandon_weng_constants(Constituents(ar=LONG_FIBRE_AR, **mat))
    Em = mat["Em"]

    def var(values: list[float], long_name: str, units: str = "1") -> tuple:
        return ("aspect_ratio", np.asarray(values, dtype=float),
                {"long_name": long_name, "units": units})

    ds = xr.Dataset(
        {
            "E11_over_Em": var([c.E11 / Em for c in tw], "longitudinal modulus E11 / Em"),
            "E22_over_Em": var([c.E22 / Em for c in tw], "transverse modulus E22 / Em"),
            "G12_over_Em": var([c.G12 / Em for c in tw], "axial shear modulus G12 / Em"),
            "G23_over_Em": var([c.G23 / Em for c in tw], "transverse shear modulus G23 / Em"),
            "nu12": var([c.nu12 for c in tw], "major Poisson ratio nu12 (Tucker-Liang form)"),
            "nu23": var([c.nu23 for c in tw], "transverse Poisson ratio nu23"),
            "nu12_thesis_listing": var(
                [c.nu12 for c in listing],
                "major Poisson ratio nu12 as the Appendix B listing computes it"),
            "mt_E11_over_Em": var([c.E11 / Em for c in mt],
                                  "E11 / Em from Mori-Tanaka with full tensors"),
            "mt_E22_over_Em": var([c.E22 / Em for c in mt],
                                  "E22 / Em from Mori-Tanaka with full tensors"),
            "mt_nu12": var([c.nu12 for c in mt], "nu12 from Mori-Tanaka with full tensors"),
            "E11_over_Em_long_fibre": ((), long_fibre.E11 / Em, {
                "long_name": f"E11 / Em at aspect ratio {LONG_FIBRE_AR:g} (long-fibre limit)",
                "units": "1"}),
        },
        coords={"aspect_ratio": ("aspect_ratio", ar,
                                 {"long_name": "fibre aspect ratio l/d", "units": "1"})},
        attrs=figure_attrs(f"Thesis Fig. 4.7: {TITLE}", config, SECTIONS,
                           method="closed form (no numerical approximation)"),
    )
    return ds


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Three panels: E11/Em, E22/Em and nu12 against aspect ratio (log axis)."""
    ar = ds["aspect_ratio"].values
    with st.rc():
        fig, axes = st.lamina_panels(ds, "aspect_ratio", "mt_", line_label="Tandon-Weng",
                                     check_label="Mori-Tanaka (tensors)",
                                     xlabel=st.ASPECT_RATIO)
        for ax in axes[0]:
            ax.set_xscale("log")
        axes[0, 0].axhline(float(ds["E11_over_Em_long_fibre"]), color="0.5", lw=0.8, ls=":",
                           label="long-fibre limit")
        axes[0, 2].plot(ar, ds["nu12_thesis_listing"], color=st.SERIES[2], ls="--",
                        label=r"App. B listing ($\nu_f$ for $V_f$)")
        # the listing's nu12 has a pole at small aspect ratio: keep the axis on the physics
        nu = ds["nu12"].values
        axes[0, 2].set_ylim(nu.min() - 0.1, nu.max() + 0.1)
        st.legend_below(fig, ncol=4)
        fig.suptitle(TITLE)
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """E11's smallest rise between grid points and the share of the long-fibre
    stiffening reached at the largest aspect ratio; the relative ranges of E22 and nu12
    over that of E11; where the Appendix B listing's nu12 has its pole and how far it is
    off the Tucker-Liang form beyond it."""
    ar = ds["aspect_ratio"].values
    e11 = ds["E11_over_Em"].values
    limit = float(ds["E11_over_Em_long_fibre"])
    reach = (e11 - 1.0) >= PLATEAU_FRACTION * (limit - 1.0)
    e11_range = fc.relative_range(e11)
    listing = ds["nu12_thesis_listing"].values
    nu12 = ds["nu12"].values
    i_pole = int(np.argmax(np.abs(listing)))
    has_pole = bool(np.abs(listing[i_pole]) > 1.0)  # |nu12| <= 1/2 for any admissible solid
    beyond = ar > (ar[i_pole] * 2 if has_pole else ar[0])
    return {
        "E11_smallest_rise": Quantity(float(np.min(np.diff(e11)))),
        "E11_reached": Quantity(float((e11[-1] - 1.0) / (limit - 1.0))),
        "ar_plateau": Quantity(float(ar[np.argmax(reach)]) if reach.any() else np.nan),
        "E11_range": Quantity(e11_range),
        "E22_range_ratio": Quantity(fc.relative_range(ds["E22_over_Em"]) / e11_range),
        "nu12_range_ratio": Quantity(fc.relative_range(nu12) / e11_range),
        "listing_pole_ar": Quantity(float(ar[i_pole]) if has_pole else np.nan),
        "listing_error": Quantity(float(np.max(np.abs(listing[beyond] / nu12[beyond] - 1)))),
    }


def judge(m: Measured) -> list[Finding]:
    """The thesis's three statements about Fig. 4.7."""
    return [
        fc.two_part(
            fc.above(m["E11_smallest_rise"], 0.0), m["E11_reached"], PLATEAU_FRACTION,
            claim="E11 increases with the aspect ratio and then levels off (Sec. 4.4.1).",
            criterion=(f"a rise between every two grid points, and the share of the "
                       f"long-fibre stiffening reached at the largest aspect ratio above "
                       f"{PLATEAU_FRACTION:.0%}"),
            measured=(f"smallest rise {m['E11_smallest_rise'].value:.3g}; "
                      f"{PLATEAU_FRACTION:.0%} reached at a_r = "
                      f"{m['ar_plateau'].value:.3g}")),
        fc.hardly_changes(m, "E22_range_ratio", HARDLY_CHANGES,
                          claim="E22 hardly changes with the aspect ratio (Sec. 4.4.1)."),
        fc.hardly_changes(
            m, "nu12_range_ratio", HARDLY_CHANGES,
            claim="nu12 hardly changes with the aspect ratio (Sec. 4.4.1).",
            measured=("Tucker-Liang form, which equals Mori-Tanaka; as the Appendix B "
                      "listing computes it, nu12 "
                      + (f"has a pole near a_r = {m['listing_pole_ar'].value:.3g} and "
                         if np.isfinite(m["listing_pole_ar"].value) else "")
                      + f"differs from that form by up to {m['listing_error'].value:.2%}")),
    ]

