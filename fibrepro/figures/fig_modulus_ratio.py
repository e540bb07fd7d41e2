"""Not a thesis figure: does waviness (and aspect ratio) matter more as Ef/Em grows?

Sec. 4.4.1 of the thesis closes its discussion of Figs. 4.7 and 4.8 with "the influence
of the fiber aspect ratio and waviness will come into play more when the ratio Ef/Em
becomes larger", shown for one ratio only (Ef/Em = 100). This sweep measures both
influences over a log grid of Ef/Em with the other phase properties of ``materials``:

* waviness: the relative loss of the lamina's modulus along the end-to-end direction,
  ``1 - E_x'(A/L) / E_x'(0)`` (Hsiao-Daniel, Eqs. 4.8-4.9, on the Tandon-Weng lamina of
  Eqs. 2.106-2.117 at ``aspect_ratio``), at each configured ``A/L``;
* aspect ratio: the relative gain of the straight lamina's ``E11`` from the shortest to
  the longest configured aspect ratio, ``E11(ar_max) / E11(ar_min) - 1`` (Tandon-Weng).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.figures.common import Finding, Measured, Quantity, log_grid, materials
from fibrepro.micromechanics import (
    Constituents,
    hsiao_daniel_constants,
    tandon_weng_constants,
    transversely_isotropic_compliance,
)
from fibrepro.provenance import figure_attrs

NAME = "fig_modulus_ratio"
SECTIONS = ("materials", NAME)
TITLE = "influence of waviness and aspect ratio against the modulus ratio Ef/Em"


def lamina_compliance(mat: Mapping[str, float], ratio: float, ar: float) -> np.ndarray:
    """Voigt compliance of the straight Tandon-Weng lamina at ``Ef = ratio * Em``."""
    return transversely_isotropic_compliance(
        tandon_weng_constants(Constituents(ar=ar, **{**mat, "Ef": ratio * mat["Em"]})))


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Waviness loss (ratio x A/L) and aspect-ratio gain (ratio) over the Ef/Em grid."""
    sec = config[NAME]
    mat = materials(config)
    ratios = log_grid(sec["Ef_over_Em"])
    waves = np.array([float(x) for x in sec["A_over_L"]])
    ar = float(sec["aspect_ratio"])
    ar_lo, ar_hi = (float(x) for x in sec["aspect_ratio_range"])
    loss = np.empty((ratios.size, waves.size))
    gain = np.empty(ratios.size)
    for i, r in enumerate(ratios):
        S = lamina_compliance(mat, r, ar)
        straight = float(hsiao_daniel_constants(S, 0.0).E_x)
        loss[i] = [1.0 - float(hsiao_daniel_constants(S, w).E_x) / straight for w in waves]
        E = [float(tandon_weng_constants(Constituents(ar=a, **{**mat, "Ef": r * mat["Em"]})).E11)
             for a in (ar_lo, ar_hi)]
        gain[i] = E[1] / E[0] - 1.0
    unit = {"units": "1"}
    return xr.Dataset(
        {"waviness_loss": (("Ef_over_Em", "A_over_L"), loss, {
            "long_name": "relative loss of E_x' by waviness, 1 - E_x'(A/L)/E_x'(0) "
                         "(Hsiao-Daniel on the Tandon-Weng lamina)", **unit}),
         "aspect_ratio_gain": (("Ef_over_Em",), gain, {
             "long_name": f"relative gain of E11 from aspect ratio {ar_lo:g} to {ar_hi:g}, "
                          "E11(ar_max)/E11(ar_min) - 1 (Tandon-Weng)", **unit})},
        coords={"Ef_over_Em": ("Ef_over_Em", ratios,
                               {"long_name": "fibre/matrix modulus ratio Ef/Em", **unit}),
                "A_over_L": ("A_over_L", waves,
                             {"long_name": "waviness amplitude / wavelength A/L", **unit})},
        attrs={"figure": NAME, "aspect_ratio": ar,
               "aspect_ratio_range": [ar_lo, ar_hi],
               **figure_attrs(f"Not in the thesis: {TITLE}", config, SECTIONS)})


def smallest_step(x: np.ndarray) -> float:
    """The smallest increase between neighbouring grid points (NaN anywhere: NaN)."""
    return float(np.min(np.diff(x))) if np.all(np.isfinite(x)) else float("nan")


def measure(ds: xr.Dataset) -> Measured:
    """The smallest step of the waviness loss along the Ef/Em grid, per A/L, and of the
    aspect-ratio gain, with the values at both ends (exact: no error)."""
    out: Measured = {}
    for k, w in enumerate(ds.A_over_L.values):
        x = ds.waviness_loss.values[:, k]
        out[f"loss_step_{w:g}"] = Quantity(smallest_step(x))
        out[f"loss_first_{w:g}"], out[f"loss_last_{w:g}"] = Quantity(x[0]), Quantity(x[-1])
    g = ds.aspect_ratio_gain.values
    out["gain_step"] = Quantity(smallest_step(g))
    out["gain_first"], out["gain_last"] = Quantity(g[0]), Quantity(g[-1])
    r = ds.Ef_over_Em.values
    out["ratio_first"], out["ratio_last"] = Quantity(r[0]), Quantity(r[-1])
    lo, hi = ds.attrs["aspect_ratio_range"]
    out["ar_low"], out["ar_high"] = Quantity(lo), Quantity(hi)
    return out


def judge(m: Measured) -> list[Finding]:
    """The waviness loss (every A/L) and the aspect-ratio gain grow at every step."""
    ends = f"Ef/Em = {m['ratio_first'].value:g} to {m['ratio_last'].value:g}"
    waves = [k.removeprefix("loss_step_") for k in m if k.startswith("loss_step_")]
    steps = [m[f"loss_step_{w}"] for w in waves]
    verdict = fc.all_of(*(fc.above(q, 0.0) for q in steps))
    worst = min(steps, key=lambda q: q.value if np.isfinite(q.value) else -np.inf)
    return [
        Finding(claim="The influence of the fibre waviness grows as Ef/Em grows (Sec. 4.4.1).",
                variant="-", verdict=verdict, estimate=worst,
                criterion=("the smallest step of the relative loss 1 - E_x'(A/L)/E_x'(0) "
                           "along the Ef/Em grid above 0, for every A/L"),
                measured="; ".join(f"A/L = {w}: loss {m[f'loss_first_{w}'].value:.3f} to "
                                   f"{m[f'loss_last_{w}'].value:.3f} over {ends}"
                                   for w in waves)),
        Finding(claim="The influence of the fibre aspect ratio grows as Ef/Em grows "
                      "(Sec. 4.4.1).",
                variant="-", verdict=fc.above(m["gain_step"], 0.0), estimate=m["gain_step"],
                criterion="the smallest step of E11(ar_max)/E11(ar_min) - 1 along the Ef/Em "
                          "grid above 0",
                measured=f"E11(ar = {m['ar_high'].value:g}) / E11(ar = {m['ar_low'].value:g}) "
                         f"- 1: {m['gain_first'].value:.3f} to {m['gain_last'].value:.3f} over "
                         f"{ends}"),
    ]


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Two panels against Ef/Em: the waviness loss per A/L, the aspect-ratio gain."""
    r = ds.Ef_over_Em.values
    lo, hi = ds.attrs["aspect_ratio_range"]
    with st.rc():
        fig, axes = st.figure(1, 2, height=3.4)
        ax_w, ax_a = axes[0]
        for k, w in enumerate(ds.A_over_L.values):
            ax_w.plot(r, ds.waviness_loss.values[:, k], "-o", ms=3, color=st.series(k),
                      label=f"$A/L = {w:g}$")
        ax_a.plot(r, ds.aspect_ratio_gain.values, "-o", ms=3, color=st.series(len(ds.A_over_L)))
        ax_w.set_ylabel(r"$1 - E_{x'}(A/L)/E_{x'}(0)$")
        ax_w.set_title(f"waviness (Hsiao-Daniel, $a_r = {ds.attrs['aspect_ratio']:g}$)")
        ax_a.set_ylabel(f"$E_{{11}}(a_r = {hi:g}) / E_{{11}}(a_r = {lo:g}) - 1$")
        ax_a.set_title("aspect ratio (Tandon-Weng, straight)")
        for ax in (ax_w, ax_a):
            ax.set_xscale("log")
            ax.set_xlabel(r"$E_f/E_m$")
        st.legend_below(fig, ncol=4)
        fig.suptitle(f"Not in the thesis: {TITLE}")
        st.save(fig, paths)
