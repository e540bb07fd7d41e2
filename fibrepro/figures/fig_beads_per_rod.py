"""Not a thesis figure: beads per rod at a fixed aspect ratio, "N = 1 for most accuracy"?

Sec. 3.2 says all its simulations use one bead per rod (``N = 1``) "in order to maintain
the most accuracy". At a fixed aspect ratio ``ar = N Nr`` a larger ``N`` means fewer,
longer rods. This figure runs rigid fibres (``stiffness``) of one aspect ratio with each
configured ``N`` (``Nr = ar / N``) and measures the period of the first orbit, against
the reference the thesis itself compares with, Jeffery's period (Eq. 2.10) at Eq. 2.8's
equivalent aspect ratio of a cylinder of aspect ratio ``ar``, and against the chain's own
rigid limit ``2 pi (ae + 1/ae)`` with ``ae = sqrt(2 Nr^2 - 1)``
(:mod:`fibrepro.rodchain.rigid_limit`), which depends on ``Nr`` alone. Only the rigid
orbit is measured here; how well a chain of ``Nr`` rods resolves bending is not.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.fig_4_3 as fig_4_3
import fibrepro.figures.single_fibre as sf
import fibrepro.figures.style as st
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain.rigid_limit import chain_period

NAME = "fig_beads_per_rod"
SECTIONS = ("rod_chain", NAME)
TITLE = "rigid-fibre period against beads per rod at a fixed aspect ratio"


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """First-orbit period per (variant, N) with Nr = ar / N; both references."""
    sec = config[NAME]
    ar = int(sec["aspect_ratio"])
    beads = [int(n) for n in sec["beads"]]
    p0 = sf.unit(sec["p0"])
    names = fc.variants(config)
    period = np.full((len(names), len(beads)), np.nan)
    for i, v in enumerate(names):
        for j, N in enumerate(beads):
            Nr = ar // N
            ds = sf.run(config, p0, Nr=Nr, N=N, stiffness=float(sec["stiffness"]),
                        t_end=float(sec["periods"]) * float(chain_period(Nr)),
                        save_interval=float(sec["save_interval"]), variant=v)
            period[i, j] = fig_4_3.first_period(ds["time"].values,
                                                ds["p_end_to_end"].values)
    rods = np.array([ar // N for N in beads])
    return xr.Dataset(
        {"period": (("variant", "N"), period, {
            "long_name": "period of the first orbit of the end-to-end vector",
            "units": "1/gamma_dot"}),
         "period_rigid_chain": (("N",), chain_period(rods), {
             "long_name": "rigid chain's own period (lambda = 1 - 1/Nr^2)",
             "units": "1/gamma_dot"})},
        coords={"variant": ("variant", names, fc.VARIANT),
                "N": ("N", beads, {"long_name": "beads per rod", "units": "1"}),
                "Nr": ("N", rods, {"long_name": "rods per fibre, ar / N", "units": "1"})},
        attrs={"figure": NAME, "aspect_ratio": ar,
               "period_eq_2_8": sf.period_cylinder(ar),
               **figure_attrs(f"Not in the thesis: {TITLE}", config, SECTIONS,
                              **sf.numerical_settings(config))})


def errors(ds: xr.Dataset) -> np.ndarray:
    """|T / T_Eq.2.8 - 1| per (variant, N)."""
    return np.abs(ds.period.values / ds.attrs["period_eq_2_8"] - 1.0)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant and N the relative period error against Eq. 2.8's cylinder, and N = 1's
    error minus the smallest of the others (negative: N = 1 is the closest)."""
    err = errors(ds)
    beads = [int(n) for n in ds.N.values]
    out: Measured = {"period_eq_2_8": Quantity(float(ds.attrs["period_eq_2_8"])),
                     "aspect_ratio": Quantity(float(ds.attrs["aspect_ratio"]))}
    for i, v in enumerate(fc.variant_names(ds)):
        for j, N in enumerate(beads):
            out[f"{v}/error_N{N}"] = Quantity(float(err[i, j]))
            out[f"{v}/period_N{N}"] = Quantity(float(ds.period.values[i, j]))
        others = [err[i, j] for j, N in enumerate(beads) if N != 1]
        out[f"{v}/N1_minus_best_other"] = Quantity(
            float(err[i, beads.index(1)] - np.min(others)) if 1 in beads and others
            else float("nan"))
    return out


def judge(m: Measured) -> list[Finding]:
    """N = 1 gives the period closest to Eq. 2.8's cylinder?"""
    out = []
    for v, q in fc.by_variant(m).items():
        beads = sorted(int(k.removeprefix("error_N")) for k in q if k.startswith("error_N"))
        out.append(Finding(
            claim=(f"One bead per rod (N = 1) gives the most accurate fibre (Sec. 3.2), here: "
                   f"the rigid fibre of aspect ratio {m['aspect_ratio'].value:g} turns closest "
                   "to Jeffery's period with N = 1."),
            variant=v, verdict=fc.below(q["N1_minus_best_other"], 0.0),
            estimate=q["N1_minus_best_other"],
            criterion=("|T / T_Eq.2.8 - 1| of N = 1 minus the smallest of the other N below 0 "
                       "(the rigid limit is exact: the periods agree with the chain's own "
                       "2 pi (ae + 1/ae) to the scheme's error); bending resolution is not "
                       "measured"),
            measured=(f"first periods against Eq. 2.8's cylinder "
                      f"({m['period_eq_2_8'].value:.1f}): " + ", ".join(
                          f"N = {N}: {q[f'period_N{N}'].value:.1f} "
                          f"({q[f'error_N{N}'].value:.0%} off)" for N in beads)),
            converged=fc.converged(v, 0.0), reference="Eq. 2.8's cylinder"))
    return out


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Period against N: each variant, the chain's own limit, Eq. 2.8's cylinder."""
    N = ds.N.values
    with st.rc():
        fig, axes = st.figure(1, 1, height=3.6)
        ax = axes[0, 0]
        for i, v in enumerate(ds.variant.values):
            ax.plot(N, ds.period.values[i], "o" if i == 0 else "x", ms=7,
                    color=st.variant(str(v))["color"], label=f"{v} variant")
        ax.plot(N, ds.period_rigid_chain.values, **st.jeffery("chain", with_label=False),
                label=r"rigid chain, $2\pi(a_e + 1/a_e)$")
        ax.axhline(ds.attrs["period_eq_2_8"], **st.jeffery("eq_2_8", with_label=False),
                   label="Jeffery, Eq. 2.8 (cylinder)")
        ax.set_xlabel(r"beads per rod $N$ ($N_r = a_r / N$)")
        ax.set_ylabel(r"period of the first orbit $[\dot\gamma^{-1}]$")
        ax.set_xticks(N)
        ax.set_title(f"aspect ratio $a_r = {ds.attrs['aspect_ratio']}$")
        st.legend_below(fig, ncol=2)
        fig.suptitle(f"Not in the thesis: {TITLE}")
        st.save(fig, paths)
