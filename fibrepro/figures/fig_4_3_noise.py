"""The noise on Fig. 4.3's curves (Sec. 4.3), measured on Fig. 4.3's own runs.

Sec. 4.3 says the curves of the less flexible fibre (``E / (eta gamma_dot) = 1e4``) carry
a "disturbance or noise", and explains it by the bending of the fibre's ends, which moves
the end-to-end vector faster than the fibre turns. The noise is measured here as the
part of the end-to-end vector that a smooth curve does not follow: the residual of a
Savitzky-Golay fit (cubic, over :data:`WINDOW` flow units, a few per cent of an orbit)
to each component, its root mean square over time and components. A flip is smooth, but
fast: the cubic leaves a residual there too, so the rigid fibre (the stiffest run), whose
motion has no noise, is the reference. The residual's RMS over blocks of :data:`BLOCK`
flow units shows where the noise is; the measure is the share of the run's blocks above
:data:`NOISE_FLOOR`, which flips enter only for a few blocks each.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import NDArray

import fibrepro.figures.common as fc
import fibrepro.figures.fig_4_3 as fig_4_3
import fibrepro.figures.style as st
from fibrepro.figures.common import Finding, Measured, Quantity

NAME = "fig_4_3_noise"
SECTIONS = fig_4_3.SECTIONS
DERIVED_FROM = fig_4_3.NAME
TITLE = "noise on the end-to-end vector of Fig. 4.3's fibres"

#: the smoothing window [flow units]: long against the saved frames (0.1), short
#: against a flip of the rigid fibre (about 10 flow units)
WINDOW = 2.0
#: blocks over which the residual's RMS is taken [flow units]: about as long as a flip
#: of the rigid fibre (WINDOW), so that its flips, the only rough parts of a smooth run,
#: fill few blocks, and a hundred saved frames each
BLOCK = 10.0
#: a block of time is noisy when its RMS residual exceeds this: between flips the smooth
#: runs stay below 1e-6 (the rigid fibre's residual reaches ~2e-3 only at its flips)
NOISE_FLOOR = 1.0e-3
#: "noise": the share of noisy blocks exceeds the rigid fibre's (its flips) by this.
#: Chosen: a quarter of the run noisy beyond what flips make, several BLOCKs, so that a
#: single fold or flip cannot pass for noise
NOISE_SHARE = 0.25
#: the fibre the thesis names as noisy (Sec. 4.3: the less flexible of its two flexible
#: fibres): its stiffness, not a choice
NOISY = 1.0e4


def residual(t: NDArray[np.float64], p: NDArray[np.float64]) -> NDArray[np.float64]:
    """``p`` (time x 3) minus its cubic Savitzky-Golay fit over :data:`WINDOW`."""
    from scipy.signal import savgol_filter  # not at the top: the Snakefile imports this

    n = max(5, round(WINDOW / float(t[1] - t[0])) | 1)
    return p - savgol_filter(p, n, 3, axis=0, mode="interp")


def derive(runs: xr.Dataset) -> xr.Dataset:
    """RMS residual per (variant, stiffness), overall and per block of time."""
    t = runs["time"].values
    edges = np.arange(t[0], t[-1] + 1e-9, BLOCK)
    mids = 0.5 * (edges[:-1] + edges[1:])
    rms = np.empty((runs.sizes["variant"], runs.sizes["stiffness"]))
    blocks = np.empty((*rms.shape, mids.size))
    for i, v in enumerate(runs["variant"].values):
        for j, E in enumerate(runs["stiffness"].values):
            r2 = np.sum(residual(t, runs["p_end_to_end"].sel(variant=v, stiffness=E).values)
                        ** 2, axis=-1)
            rms[i, j] = float(np.sqrt(np.mean(r2) / 3.0))
            idx = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, mids.size - 1)
            blocks[i, j] = [np.sqrt(np.mean(r2[idx == k]) / 3.0) for k in range(mids.size)]
    return xr.Dataset(
        {"noise_share": (("variant", "stiffness"), (blocks > NOISE_FLOOR).mean(axis=-1), {
            "long_name": f"share of the {BLOCK:g}-unit blocks whose RMS residual exceeds "
                         f"{NOISE_FLOOR:g}", "units": "1"}),
         "noise_rms": (("variant", "stiffness"), rms, {
            "long_name": f"RMS residual of p about its cubic Savitzky-Golay fit over "
                         f"{WINDOW:g} flow units", "units": "1"}),
         "noise_rms_block": (("variant", "stiffness", "block"), blocks, {
             "long_name": f"the same over blocks of {BLOCK:g} flow units", "units": "1"})},
        coords={"variant": runs["variant"], "stiffness": runs["stiffness"],
                "block": ("block", mids, {"long_name": "block centre time",
                                          "units": "1/gamma_dot (flow-time units)"})},
        attrs={**runs.attrs, "title": f"Sec. 4.3: {TITLE}",
               "derived_from": "fig_4_3 (the same runs)", "window": WINDOW, "block": BLOCK,
               "noise_floor": NOISE_FLOOR})


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The artifact from the configuration (runs Fig. 4.3's simulations)."""
    return derive(fig_4_3.compute(config))


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the share of noisy blocks at each stiffness and the excess of the
    noisy fibre's share over the rigid fibre's; whether the noisy fibre bends."""
    stiff = [float(E) for E in ds["stiffness"].values]
    out: Measured = {"bent": Quantity(fc.bends(NOISY, float(ds.attrs.get("aspect_ratio",
                                                                            30))))}
    if NOISY not in stiff:
        return out
    rigid = max(stiff)
    for v in fc.variant_names(ds):
        share = {E: float(ds.noise_share.sel(variant=v, stiffness=E)) for E in stiff}
        for E, x in share.items():
            out[f"{v}/share_{E:.0e}"] = Quantity(x)
        out[f"{v}/excess"] = Quantity(share[NOISY] - share[rigid])
        out[f"{v}/rms"] = Quantity(float(ds.noise_rms.sel(variant=v, stiffness=NOISY)))
    return out


def judge(m: Measured) -> list[Finding]:
    """The 1e4 fibre's curves are noisy: more of its run is noisy than the rigid fibre's."""
    out = []
    for v, q in fc.by_variant(m).items():
        shares = ", ".join(f"{x.value:.2f} at {k.removeprefix('share_')}" for k, x in q.items()
                           if k.startswith("share_"))
        out.append(Finding(
            claim=(f"The end-to-end vector of the fibre with E/(eta gamma_dot) = {NOISY:.0e} "
                   "carries noise (Sec. 4.3, Fig. 4.3)."),
            variant=v, verdict=fc.above(q["excess"], NOISE_SHARE), estimate=q["excess"],
            criterion=(f"the share of {BLOCK:g}-unit blocks whose RMS residual about a cubic "
                       f"Savitzky-Golay fit over {WINDOW:g} flow units exceeds {NOISE_FLOOR:g}, "
                       f"minus the rigid fibre's (its flips), above {NOISE_SHARE:g}"),
            measured=f"share of noisy blocks {shares}; RMS residual over the run "
                     f"{q['rms'].value:.1e}",
            converged=fc.converged(v, m["bent"].value)))
    return out


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """The residual's RMS per block of time, one panel per variant."""
    variants = [str(v) for v in ds["variant"].values]
    with st.rc():
        fig, axes = st.figure(1, len(variants), height=3.4, sharey=True)
        for ax, v in zip(axes[0], variants, strict=True):
            for k, E in enumerate(ds["stiffness"].values):
                ax.semilogy(ds.block.values, ds.noise_rms_block.sel(variant=v, stiffness=E),
                            **{**st.variant(v), "color": st.series(k)},
                            label=st.stiffness_label(E))
            ax.axhline(ds.attrs["noise_floor"], color="0.5", lw=0.7, ls=":",
                       label="noise floor")
            ax.set_title(f"{v} variant")
            ax.set_xlabel(st.TIME)
        axes[0, 0].set_ylabel(f"RMS residual per {ds.attrs['block']:g} flow units")
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} (residual about a cubic fit over {ds.attrs['window']:g} "
                     "flow units)")
        st.save(fig, paths)
