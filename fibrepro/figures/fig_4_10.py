"""Thesis Fig. 4.10: orientation tensor of the ensemble behind the processed part (Fig. 4.11).

The ensemble of ``processed_part.stiffness``, initially isotropic: the thesis (Sec. 4.4.3)
notes ``a11 ~ 1/3`` at the start, and reads the rises of ``a11`` (fibres aligned with the
flow) as the times at which the cured part is stiffest along x1 (Fig. 4.11, checked there).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.figures.common import Finding, Measured, Quantity

NAME = "fig_4_10"
#: a processed-part figure: its sections, and its ensembles (one per variant)
SECTIONS, ensembles_needed = ec.PART_SECTIONS, ec.part_needed
TITLE = "orientation tensor of the processed-part ensemble"
#: "isotropic": a11 at t = 0 within this of 1/3, a tenth of the 0 to 1 swing of a11 in
#: a flip, so that the curves start where an isotropic sample starts
ISOTROPIC_TOL = 0.05


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    ds = ec.orientation_block(ensembles, [ec.part_case(config)], fc.variants(config),
                              config).isel(case=0)
    ds.attrs.update(ec.figure_attrs(TITLE, config, SECTIONS, ensembles), figure=NAME)
    return ds


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: a11 at t = 0 and its departure from 1/3, with the Monte Carlo SE."""
    out: Measured = {}
    for v in fc.variant_names(ds):
        a11 = float(ds.a.sel(variant=v, component="11")[0])
        se = float(ds.a_se.sel(variant=v, component="11")[0])
        out[f"{v}/a11_0"] = Quantity(a11, se)
        out[f"{v}/departure"] = Quantity(abs(a11 - 1 / 3), se)
    return out


def judge(m: Measured) -> list[Finding]:
    """The ensemble starts isotropic."""
    return [Finding(claim="The ensemble starts isotropic, a11 ~ 1/3 (Sec. 4.4.3).",
                    variant=v, verdict=fc.below(q["departure"], ISOTROPIC_TOL),
                    estimate=q["departure"],
                    criterion=f"|a11(0) - 1/3| below {ISOTROPIC_TOL:g}",
                    measured=f"a11(0) = {q['a11_0'].value:.4f} +- {q['a11_0'].se:.4f}",
                    converged="n/a")
            for v, q in fc.by_variant(m).items()]

def render(ds: xr.Dataset, paths: list[str]) -> None:
    """a11 and a22 (a panel each) against time, every variant in its colour and line
    style with a +-2 SE band."""
    t = ds.time.values
    with st.rc():
        fig, axes = st.figure(1, 2, height=3.2, sharey=True)
        for ax, name in zip(axes[0], ("11", "22"), strict=True):
            k = list(ds.component.values).index(name)
            for v in ds.variant.values:
                st.variant_band(ax, t, ds.a.sel(variant=v).values[:, k],
                                ds.a_se.sel(variant=v).values[:, k], str(v),
                                label=f"{v} variant")
            ax.axhline(1 / 3, color="0.6", lw=0.6, label="isotropic, $1/3$")
            ax.set_xlabel(st.TIME)
            ax.set_title(st.component(name), loc="left")
        axes[0, 0].set_ylabel("$a_{ij}$")
        axes[0, 0].set_ylim(0, 1)
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} ({st.stiffness_label(float(ds.stiffness))}; "
                     r"bands $\pm 2$ SE)")
        st.save(fig, paths)
