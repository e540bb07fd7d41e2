"""Thesis Fig. 4.8: Hsiao-Daniel constants of a wavy aligned lamina against waviness A/L.

The straight-fibre lamina comes from Tandon-Weng (Eqs. 2.106-2.117); Hsiao and Daniel's
slice average (Eqs. 4.8-4.9, alpha = 2 pi A/L) gives the wavy lamina in the frame x'
(end-to-end direction), y' (normal to the plane of the wave), z' (in the plane of the
wave). The thesis's E11, E22 and nu12 are E_x', E_y' and nu_x'y'. The artifact also holds
the same constants from a direct numerical average of the rotated compliance over one
wavelength, the independent check of the closed form.

The thesis (Sec. 4.4.1) says E11 falls quickly as the waviness grows, E22 is hardly
affected, and nu12 first falls and then rises.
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
    linear_grid,
    materials,
)
from fibrepro.micromechanics import (
    Constituents,
    hsiao_daniel_constants,
    orthotropic_constants,
    tandon_weng_constants,
    transversely_isotropic_compliance,
    wavy_compliance_numerical,
)
from fibrepro.provenance import figure_attrs

NAME = "fig_4_8"
SECTIONS = ("materials", "fig_4_8")
TITLE = "Hsiao-Daniel constants against fibre waviness"

#: "hardly influenced", read against the fall of E11 that the same sentence describes:
#: relative variation below this fraction of E11's relative variation. A stated choice,
#: as Fig. 4.7's: E11 then changes at least ten times as much
HARDLY_CHANGES = 0.1
#: "decreases rapidly" is read as: half of the stiffening E11 - Em that straight fibres give
#: is lost before the waviness reaches A/L = RAPID_AT (a largest fibre tilt of 32 degrees)
RAPID_LOSS, RAPID_AT = 0.5, 0.1

#: the wavy-lamina constants in the artifact: variable -> (attribute, long name)
CONSTANTS = {
    "E11_over_Em": ("E_x", "modulus along the end-to-end direction E_x' / Em"),
    "E22_over_Em": ("E_y", "modulus normal to the plane of the wave E_y' / Em"),
    "E33_over_Em": ("E_z", "modulus in the plane of the wave, across the fibre E_z' / Em"),
    "nu12": ("nu_xy", "Poisson ratio nu_x'y'"), "nu13": ("nu_xz", "Poisson ratio nu_x'z'"),
    "G13_over_Em": ("G_xz", "shear modulus G_x'z' / Em"),
}
MODULI = {"E11_over_Em", "E22_over_Em", "E33_over_Em", "G13_over_Em"}


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The data behind Fig. 4.8 on the configured waviness grid."""
    mat = materials(config)
    section = config["fig_4_8"]
    a_over_l = linear_grid(section["A_over_L"])
    lamina = tandon_weng_constants(Constituents(ar=float(section["aspect_ratio"]), **mat))
    S = transversely_isotropic_compliance(lamina)
    closed = [hsiao_daniel_constants(S, w) for w in a_over_l]
    numeric = [orthotropic_constants(wavy_compliance_numerical(S, w)) for w in a_over_l]
    Em = mat["Em"]
    data = {}
    for name, (attr, long_name) in CONSTANTS.items():
        scale = 1.0 / Em if name in MODULI else 1.0
        for prefix, rows, how in (("", closed, "Hsiao-Daniel closed form"),
                                  ("num_", numeric, "numerical average over one wavelength")):
            data[prefix + name] = ("A_over_L",
                                   np.array([getattr(r, attr) * scale for r in rows]),
                                   {"long_name": f"{long_name} ({how})", "units": "1"})
    ds = xr.Dataset(
        data,
        coords={
            "A_over_L": ("A_over_L", a_over_l,
                         {"long_name": "waviness: amplitude / wavelength A/L", "units": "1"}),
            "alpha": ("A_over_L", 2 * np.pi * a_over_l,
                      {"long_name": "waviness alpha = 2 pi A/L (Eq. 4.2)", "units": "1"}),
        },
        attrs=figure_attrs(f"Thesis Fig. 4.8: {TITLE}", config, SECTIONS,
                           method="closed form; check by adaptive quadrature"),
    )
    return ds


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Three panels: E11/Em, E22/Em and nu12 against A/L."""
    with st.rc():
        fig, axes = st.lamina_panels(ds, "A_over_L", "num_", line_label="Hsiao-Daniel",
                                     check_label="numerical slice average",
                                     xlabel="waviness $A/L$")
        axes[0, 1].plot(ds["A_over_L"], ds["E33_over_Em"], color=st.SERIES[2], ls="--",
                        label=r"$E_{33}/E_m$ (in-plane)")
        st.legend_below(fig, ncol=3)
        fig.suptitle(TITLE)
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """E11's largest step between grid points, the share of its stiffening lost by
    :data:`RAPID_AT`; the relative range of E22 over that of E11; where nu12 has its
    minimum (grid points from the nearer end)."""
    x = ds["A_over_L"].values
    e11 = ds["E11_over_Em"].values
    nu12 = ds["nu12"].values
    i_min = int(np.argmin(nu12))
    e11_range = fc.relative_range(e11)
    return {
        "E11_largest_step": Quantity(float(np.max(np.diff(e11)))),
        "E11_loss": Quantity(1.0 - (float(np.interp(RAPID_AT, x, e11)) - 1.0)
                             / (e11[0] - 1.0)),
        "E11_loss_0.05": Quantity(1.0 - float(np.interp(0.05, x, e11)) / e11[0]),
        "E11_range": Quantity(e11_range),
        "E22_range_ratio": Quantity(fc.relative_range(ds["E22_over_Em"]) / e11_range),
        "nu12_min_inside": Quantity(float(min(i_min, x.size - 1 - i_min))),
        "nu12_min": Quantity(float(nu12[i_min])), "A_over_L_nu12_min": Quantity(x[i_min]),
    }


def judge(m: Measured) -> list[Finding]:
    """The thesis's three statements about Fig. 4.8: E11 falls fast, E22 hardly changes,
    nu12 has a minimum inside the plotted waviness (thresholds: the module constants)."""
    return [
        fc.two_part(
            fc.below(m["E11_largest_step"], 0.0), m["E11_loss"], RAPID_LOSS,
            claim="E11 decreases rapidly as the fibre waviness grows (Sec. 4.4.1).",
            criterion=(f"a fall between every two grid points, and the share of the "
                       f"stiffening E11 - Em lost by A/L = {RAPID_AT} above {RAPID_LOSS:.0%}"),
            measured=f"E11 {m['E11_loss_0.05'].value:.1%} lower at A/L = 0.05"),
        fc.hardly_changes(m, "E22_range_ratio", HARDLY_CHANGES,
                          claim="E22 is hardly influenced by the waviness (Sec. 4.4.1)."),
        Finding(
            claim="nu12 first decreases and then increases with the waviness (Sec. 4.4.1).",
            variant="-", verdict=fc.above(m["nu12_min_inside"], 0.5),
            estimate=m["nu12_min_inside"],
            criterion=("a minimum strictly inside the plotted range: grid points between it "
                       "and the nearer end above 0"),
            measured=(f"minimum {m['nu12_min'].value:.4f} at A/L = "
                      f"{m['A_over_L_nu12_min'].value:.3g}")),
    ]

