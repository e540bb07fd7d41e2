"""Thesis Fig. 3.4: with one rod (Nr = 1) the number of beads N does not change the motion.

The thesis (Sec. 3.2) shows that a "fibre" of a single rod moves the same whatever its
number of beads ``N``, explains it (the hydrodynamic torque of Eq. 2.74 and the angular
inertia of Eq. 2.78 both scale with ``N^3``), and calls it a deficiency of the model,
since ``N Nr`` is the aspect ratio that sets Jeffery's period (Eq. 2.10).

The rigid-limit analysis of :mod:`fibrepro.rodchain.rigid_limit` says more: a lone rod
feels no torque from the rate of strain at all (Eq. 2.74 resists only rotation relative
to the fluid), so its shape factor is ``lambda = 0`` and it spins with the vorticity like
a sphere, period ``4 pi / gamma_dot``, whatever ``N``. The artifact holds the runs for
every configured ``N`` and variant, Jeffery's solution for ``lambda = 0``, and, for
contrast, Jeffery's solution for a rigid rod of aspect ratio ``max(N)`` (Eq. 2.8).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.single_fibre as sf
import fibrepro.figures.style as st
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain.rigid_limit import chain_period, chain_shape_factor

NAME = "fig_3_4"
SECTIONS = ("rod_chain", "fig_3_4")
TITLE = "one rod: the number of beads N does not change the motion"

#: "does not change the motion": runs for different N agree to this (largest |p - p_N1|);
#: far below the 1e-2 effect of particle inertia, far above round-off
SAME_TOL = 1.0e-3
#: the measured spin period matches 4 pi (one rod turns with the fluid's angular
#: velocity, half the shear rate) to this relative tolerance: SAME_TOL's tolerance on
#: the motion, far above the error of a zero crossing interpolated between the frames of
#: a uniform rotation and a hundred times below EQ_2_10_GAP, the gap the Eq. 2.10
#: finding reads
PERIOD_RTOL = 1.0e-3
#: Eq. 2.10 "says otherwise" when its period differs from the model's by more than this:
#: ten times the inertia error at Re = 0.1, far below the factor Eq. 2.10 predicts
EQ_2_10_GAP = 0.1


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Runs for every N (and variant), the sphere's spin, a rigid rod of aspect ratio max N."""
    sec = config["fig_3_4"]
    Nr, stiffness = int(sec["Nr"]), float(sec["stiffness"])
    beads = [int(n) for n in sec["beads"]]
    p0 = sf.unit(sec["p0"])
    p = np.stack([
        np.stack([sf.run(config, p0, Nr=Nr, N=n, stiffness=stiffness, t_end=sec["t_end"],
                         save_interval=sec["save_interval"], variant=v)["p_end_to_end"].values
                  for n in beads])
        for v in fc.variants(config)])
    dt, interval = float(config["rod_chain"]["dt"]), float(sec["save_interval"])
    time = np.arange(p.shape[2]) * sf.steps_per_save(interval, dt) * dt
    long_rod = max(beads) * Nr
    lam_rod = sf.lambda_cylinder(long_rod) if long_rod > 1 else 0.0
    return xr.Dataset(
        {
            "p_end_to_end": (("variant", "beads", "time", "xyz"), p, {
                "long_name": "unit end-to-end vector (the rod's direction)", "units": "1"}),
            "p_jeffery_chain": (("time", "xyz"), sf.jeffery(p0, time, chain_shape_factor(Nr)),
                                {"long_name": "Jeffery with the chain's shape factor "
                                              "1 - 1/Nr^2 (0 for one rod: a sphere's spin)",
                                 "units": "1"}),
            "p_jeffery_rod": (("time", "xyz"), sf.jeffery(p0, time, lam_rod), {
                "long_name": "Jeffery for a rigid rod of aspect ratio max(N) Nr (Eq. 2.8)",
                "units": "1"}),
            "period_jeffery_rod": (("beads",), np.array(
                [sf.period_cylinder(n * Nr) if n * Nr > 1 else np.nan for n in beads]), {
                "long_name": "Jeffery period (Eq. 2.10) of a rigid rod of aspect ratio N Nr "
                             "at Eq. 2.8's ae (NaN for aspect ratio 1)",
                "units": "1/gamma_dot"}),
        },
        coords={
            "variant": ("variant", fc.variants(config), fc.VARIANT),
            "beads": ("beads", np.asarray(beads), {"long_name": "beads per rod N",
                                                   "units": "1"}),
            "time": ("time", time, fc.TIME),
            "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ),
        },
        attrs={
            "Nr": Nr, "stiffness": stiffness,
            "lambda_chain": float(chain_shape_factor(Nr)),
            "period_chain": float(chain_period(Nr)), "lambda_rod": lam_rod,
            "rod_aspect_ratio": long_rod,
            **figure_attrs(f"Thesis Fig. 3.4: {TITLE}", config, SECTIONS,
                           **sf.numerical_settings(config)),
        },
    )


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """p1, p2, p3 against time for every N, with the two Jeffery references."""
    t = ds["time"].values
    with st.rc():
        fig, axes = st.figure(3, 1, height=6.4, sharex=True, sharey=True)
        widths = np.linspace(3.5, 1.0, ds.sizes["beads"])
        for c, ax in enumerate(axes[:, 0]):
            for v in ds["variant"].values:
                for k, n in enumerate(ds["beads"].values):
                    ax.plot(t, ds["p_end_to_end"].sel(variant=v, beads=n).values[:, c],
                            **{**st.variant(str(v)), "color": st.series(k)}, lw=widths[k],
                            label=f"$N = {n}$")
            ax.plot(t, ds["p_jeffery_chain"].values[:, c], **st.jeffery("chain", with_label=False),
                    label=r"Jeffery, $\lambda = 0$ (sphere; the chain's $1 - 1/N_r^2$)")
            ax.plot(t, ds["p_jeffery_rod"].values[:, c], **st.jeffery("eq_2_8", with_label=False),
                    label=(f"Jeffery, rigid rod of aspect ratio {ds.attrs['rod_aspect_ratio']} "
                           "(Eq. 2.8)"))
            ax.set_ylabel(f"$p_{c + 1}$")
            ax.set_xlim(t[0], t[-1])
        st.variant_key(axes[0, 0], ds["variant"].values)
        axes[-1, 0].set_xlabel(st.TIME)
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} ($N_r = {ds.attrs['Nr']}$)")
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the spread between the N runs, the spin periods' largest relative
    gap to 4 pi, the distance from Jeffery's lambda = 0; Eq. 2.10's smallest relative
    gap to the model's period."""
    t = ds["time"].values
    T = ds.attrs["period_chain"]
    rod = ds["period_jeffery_rod"].values
    finite = rod[np.isfinite(rod)]
    out: Measured = {"period": Quantity(T), "span": Quantity(float(t[-1])),
                     "eq_2_10_gap": Quantity(float(np.min(np.abs(finite / T - 1)))
                                             if finite.size else np.nan)}
    for v in fc.variant_names(ds):
        p = ds["p_end_to_end"].sel(variant=v).values
        periods = [sf.orientation_period(t, p[k])[0] for k in range(p.shape[0])]
        out[f"{v}/spread"] = Quantity(float(np.max(np.linalg.norm(p - p[:1], axis=-1))))
        out[f"{v}/period_gap"] = Quantity(float(np.max(np.abs(np.asarray(periods) / T - 1))))
        out[f"{v}/jeffery_distance"] = Quantity(float(np.max(np.linalg.norm(
            p - ds["p_jeffery_chain"].values, axis=-1))))
    return out


def judge(m: Measured) -> list[Finding]:
    """N changes nothing; the period is the sphere's 4 pi; Eq. 2.10 would say otherwise."""
    out = []
    for v, q in fc.by_variant(m).items():
        out.append(Finding(
            claim=("With a single rod (Nr = 1) the number of beads N does not change the "
                   "motion (Sec. 3.2, Fig. 3.4)."),
            variant=v, verdict=fc.below(q["spread"], SAME_TOL), estimate=q["spread"],
            criterion=f"largest difference between the end-to-end vectors below {SAME_TOL:g}",
            measured=f"over {m['span'].value:g} flow units", converged="yes"))
        out.append(Finding(
            claim=("(Replication check, not a thesis claim.) The lone rod has the rigid-limit "
                   "shape factor lambda = 1 - 1/Nr^2 = 0: it spins with the vorticity like a "
                   "sphere, period 4 pi, whatever N."),
            variant=v, verdict=fc.below(q["period_gap"], PERIOD_RTOL),
            estimate=q["period_gap"],
            criterion=f"every period's relative difference from 4 pi below {PERIOD_RTOL:.1%}",
            measured=(f"largest distance from Jeffery's lambda = 0 solution "
                      f"{q['jeffery_distance'].value:.1e}"), converged="yes"))
    out.append(Finding(
        claim=("This contradicts Eq. 2.10, by which a rigid fibre's period grows with its "
               "aspect ratio N Nr (Sec. 3.2, the thesis's own reading of Fig. 3.4)."),
        variant="-", verdict=fc.above(m["eq_2_10_gap"], EQ_2_10_GAP),
        estimate=m["eq_2_10_gap"],
        criterion=(f"every period of Eq. 2.10 at Eq. 2.8's ae differs from the model's "
                   f"{m['period'].value:.2f} by more than {EQ_2_10_GAP:.0%} (relative)"),
        measured="the smallest relative difference over N"))
    return out

