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

from fibrepro.figures.common import Finding, log_grid, materials, save, subsample
from fibrepro.micromechanics import (
    mori_tanaka_constants,
    tandon_weng_constants,
)
from fibrepro.provenance import provenance_attrs

NAME = "fig_4_7"
SECTIONS = ("materials", "fig_4_7")
TITLE = "Tandon-Weng constants against fibre aspect ratio"

#: "hardly changes" is read against the rise of E11 that the same sentence describes: a
#: constant hardly changes when its relative variation over the plotted range is below
#: this fraction of E11's relative variation
HARDLY_CHANGES = 0.1
#: fraction of the long-fibre limit that counts as "on the plateau"
PLATEAU_FRACTION = 0.95
#: aspect ratio standing in for an infinitely long fibre
LONG_FIBRE_AR = 1.0e6


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The data behind Fig. 4.7 on the configured aspect-ratio grid."""
    mat = materials(config)
    ar = log_grid(config["fig_4_7"]["aspect_ratio"])
    tw = [tandon_weng_constants(ar=a, **mat) for a in ar]
    listing = [tandon_weng_constants(ar=a, nu12_form="thesis_listing", **mat) for a in ar]
    mt = [mori_tanaka_constants(ar=a, **mat) for a in ar]
    long_fibre = tandon_weng_constants(ar=LONG_FIBRE_AR, **mat)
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
        attrs={
            "title": f"Thesis Fig. 4.7: {TITLE}",
            **provenance_attrs({s: config[s] for s in SECTIONS},
                               method="closed form (no numerical approximation)"),
        },
    )
    return ds


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Three panels: E11/Em, E22/Em and nu12 against aspect ratio (log axis)."""
    import matplotlib.pyplot as plt

    ar = ds["aspect_ratio"].values
    every = subsample(ar.size)
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), layout="constrained")
    panels = [
        ("E11_over_Em", "mt_E11_over_Em", r"$E_{11}/E_m$"),
        ("E22_over_Em", "mt_E22_over_Em", r"$E_{22}/E_m$"),
        ("nu12", "mt_nu12", r"$\nu_{12}$"),
    ]
    for ax, (name, check, label) in zip(axes, panels, strict=True):
        ax.plot(ar, ds[name], color="C0", label="Tandon-Weng")
        ax.plot(ar[every], ds[check].values[every], "o", mfc="none", color="C1",
                label="Mori-Tanaka (tensors)")
        ax.set_xscale("log")
        ax.set_xlabel(r"aspect ratio $a_r$")
        ax.set_ylabel(label)
    axes[0].axhline(float(ds["E11_over_Em_long_fibre"]), color="0.5", lw=0.8, ls=":",
                    label="long-fibre limit")
    axes[2].plot(ar, ds["nu12_thesis_listing"], color="C3", ls="--",
                 label=r"App. B listing ($\nu_f$ for $V_f$)")
    # the listing's nu12 has a pole at small aspect ratio: keep the axis on the physics
    nu = ds["nu12"].values
    axes[2].set_ylim(nu.min() - 0.1, nu.max() + 0.1)
    for ax in (axes[0], axes[2]):
        ax.legend(fontsize=8, frameon=False)
    fig.suptitle(f"Fig. 4.7 replicated: {TITLE}", fontsize=10)
    save(fig, paths)
    plt.close(fig)


def _relative_range(values: np.ndarray) -> float:
    return float((values.max() - values.min()) / abs(values).min())


def findings(ds: xr.Dataset) -> list[Finding]:
    """Measure the thesis's three statements about Fig. 4.7 on the artifact."""
    ar = ds["aspect_ratio"].values
    e11 = ds["E11_over_Em"].values
    limit = float(ds["E11_over_Em_long_fibre"])
    rising = bool(np.all(np.diff(e11) > 0))
    reach = (e11 - 1.0) >= PLATEAU_FRACTION * (limit - 1.0)
    ar_plateau = float(ar[np.argmax(reach)]) if reach.any() else float("nan")
    e11_range = _relative_range(e11)
    e22_range = _relative_range(ds["E22_over_Em"].values)
    nu_range = _relative_range(ds["nu12"].values)
    listing = ds["nu12_thesis_listing"].values
    nu12 = ds["nu12"].values
    i_pole = int(np.argmax(np.abs(listing)))
    has_pole = bool(np.abs(listing[i_pole]) > 1.0)  # |nu12| <= 1/2 for any admissible solid
    beyond = ar > (ar[i_pole] * 2 if has_pole else ar[0])
    listing_error = float(np.max(np.abs(listing[beyond] / nu12[beyond] - 1)))
    return [
        Finding(
            claim="E11 increases with the aspect ratio and then levels off (Sec. 4.4.1).",
            measured=(f"E11/Em rises monotonically: {rising}; from {e11[0]:.3f} at "
                      f"a_r = {ar[0]:g} to {e11[-1]:.3f} at a_r = {ar[-1]:g}; the long-fibre "
                      f"limit is {limit:.3f}; {PLATEAU_FRACTION:.0%} of the stiffening is "
                      f"reached at a_r = {ar_plateau:.3g}."),
            criterion=(f"monotonic rise, and {PLATEAU_FRACTION:.0%} of the long-fibre "
                       "stiffening reached inside the plotted range"),
            verdict="holds" if rising and reach.any() else "does not hold",
        ),
        Finding(
            claim="E22 hardly changes with the aspect ratio (Sec. 4.4.1).",
            measured=(f"E22/Em varies by {e22_range:.2%} over the plotted range, against "
                      f"{e11_range:.0%} for E11/Em (ratio {e22_range / e11_range:.3f})."),
            criterion=(f"relative variation below {HARDLY_CHANGES:g} times that of E11, the "
                       "contrast the thesis draws"),
            verdict="holds" if e22_range < HARDLY_CHANGES * e11_range else "does not hold",
        ),
        Finding(
            claim="nu12 hardly changes with the aspect ratio (Sec. 4.4.1).",
            measured=(f"nu12 varies by {nu_range:.2%} (Tucker-Liang form, which equals "
                      f"Mori-Tanaka), against {e11_range:.0%} for E11/Em. As the Appendix B "
                      "listing computes it, nu12 "
                      + (f"has a pole near a_r = {ar[i_pole]:.3g} (|nu12| reaches "
                         f"{abs(listing[i_pole]):.3g}); above a_r = {2 * ar[i_pole]:.3g} "
                         if has_pole else "")
                      + f"it differs from the Tucker-Liang form by up to "
                        f"{listing_error:.2%}."),
            criterion=(f"relative variation below {HARDLY_CHANGES:g} times that of E11, the "
                       "contrast the thesis draws"),
            verdict="holds" if nu_range < HARDLY_CHANGES * e11_range else "does not hold",
        ),
    ]
