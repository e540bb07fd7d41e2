"""Thesis Fig. 4.10: orientation tensor of the ensemble behind the processed part (Fig. 4.11).

The ensemble of ``processed_part.stiffness``, initially isotropic: the thesis (Sec. 4.4.3)
notes ``a11 ~ 1/3`` at the start, and reads the rises of ``a11`` (fibres aligned with the
flow) as the times at which the cured part is stiffest along x1 (Fig. 4.11, checked there).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import xarray as xr

import fibrepro.figures.common as common
import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
from fibrepro.ensemble.design import case_id
from fibrepro.figures.common import Finding, Measured, Quantity, save
from fibrepro.provenance import provenance_attrs

NAME = "fig_4_10"
SECTIONS = ("rod_chain", "ensembles", "processed_part")
TITLE = "orientation tensor of the processed-part ensemble"
#: "isotropic": a11 at t = 0 within this of 1/3, a tenth of the 0 to 1 swing of a11 in
#: a flip, so that the curves start where an isotropic sample starts
ISOTROPIC_TOL = 0.05


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(config["processed_part"]["stiffness"])])


def compute(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset]
            ) -> xr.Dataset:
    case = case_id(float(config["processed_part"]["stiffness"]))
    ds = ec.orientation_block(ensembles, [case], common.variants(config), config).isel(case=0)
    ds.attrs.update(provenance_attrs({s: config[s] for s in SECTIONS},
                                     **ec.ensemble_settings(ensembles)),
                    figure=NAME, title=TITLE)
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
    import matplotlib.pyplot as plt

    t = ds.time.values
    fig, ax = plt.subplots(figsize=(7.5, 3.2))
    for i, v in enumerate(ds.variant.values):
        for name, style in (("11", "-"), ("22", "--")):
            k = list(ds.component.values).index(name)
            y = ds.a.sel(variant=v).values[:, k]
            se = ds.a_se.sel(variant=v).values[:, k]
            color = f"C{2 * i + (name == '22')}"
            ax.plot(t, y, style, color=color, lw=1.2, label=f"a{name}, {v} variant")
            ax.fill_between(t, y - 2 * se, y + 2 * se, color=color, alpha=0.2, lw=0)
    ax.axhline(1 / 3, color="0.6", lw=0.6)
    ax.set_xlabel("time [1/gamma_dot]")
    ax.set_ylabel("a_ij")
    ax.set_ylim(0, 1)
    ax.set_title(f"E/(eta gamma_dot) = {float(ds.stiffness):g} (bands +-2 SE)", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    save(fig, paths)
    plt.close(fig)
