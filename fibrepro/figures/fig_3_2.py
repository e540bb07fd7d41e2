"""Thesis Fig. 3.2: the end-to-end vector against time, rod chain against Jeffery.

Both panels start along the flow, ``p0 = [1, 0, 0]``, and plot p1 and p3 of the unit
end-to-end vector (Fig. 2.6). (a) A rigid chain, ``Nr = 10`` at ``E / (eta gamma_dot) =
2e5``; (b) a flexible one, ``Nr = 30`` at ``2e3``. The thesis (Sec. 3.2) says that in (a)
the rod chain and Jeffery's equation predict the same orientation, and that in (b) the
motion is still periodic with a period considerably shorter than Jeffery's.

Jeffery's equation is drawn twice: with Eq. 2.8's equivalent ellipsoid of a cylinder of
aspect ratio ``N Nr``, the thesis's rigid fibre, and with the straight chain's own shape
factor ``1 - 1/Nr^2`` (:mod:`fibrepro.rodchain.rigid_limit`). Periods are measured from
the zero crossings of p1 and p3 (:func:`fibrepro.figures.single_fibre.orientation_period`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.single_fibre as sf
import fibrepro.figures.style as st
from fibrepro.buckling import critical_aspect_ratio
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs

NAME = "fig_3_2"
SECTIONS = ("rod_chain", "fig_3_2")
TITLE = "end-to-end vector of a rigid and a flexible fibre against Jeffery"

PANELS = ("a", "b")
#: the same orientation: largest |p - p_Jeffery| over the run below this. Particle inertia
#: makes the rigid chain lag Jeffery's solution by about 0.06 flow units at Re = 0.1 (the
#: lag falls in proportion to Re), which moves p by up to 0.065 during the fast flip from
#: p0 = [1, 0, 0]; a wrong period moves it by O(1)
SAME_TOL = 0.1
#: "periodic": every full-period estimate within this fraction of their mean. Chosen
#: equal to SHORTER: a motion whose period varies from one orbit to the next by as much
#: as the shortening the claim credits it with has no single period to be shorter; the
#: crossing times themselves are far more accurate (the period figure's
#: PERIOD_RESOLUTION)
PERIODIC_TOL = 0.05
#: "considerably shorter": at least this fraction below the Jeffery period. The thesis
#: gives no number; chosen at five times the fraction within which a number counts as
#: converged (common.CONVERGED_FRACTION) and five times the inertial error of a rigid
#: chain's path (common.INERTIA_ERROR), so that neither can make a period "considerably"
#: shorter; moving it changes the verdict only where the measured shortening (the
#: finding's estimate and interval) lies near the new value
SHORTER = 0.05
#: the thesis prints rc to two decimals (Sec. 3.2): 21.13 for 2e5 and 4.75 for 2e3
THESIS_RC = {"a": 21.13, "b": 4.75}
#: agreement with a value printed to two decimals: within half the last digit
RC_DIGITS = 0.005


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Both panels: the rod chain (every variant) and the two Jeffery references."""
    sec = config["fig_3_2"]
    N = int(config["rod_chain"]["N"])
    p0 = sf.unit(sec["p0"])
    data: dict[str, Any] = {}
    coords: dict[str, Any] = {
        "variant": ("variant", fc.variants(config), fc.VARIANT),
        "panel": ("panel", list(PANELS), {"long_name": "panel of Fig. 3.2", "units": "1"}),
        "xyz": ("xyz", ["x1", "x2", "x3"], fc.XYZ),
    }
    scalars: dict[str, list[float]] = {k: [] for k in (
        "Nr", "aspect_ratio", "stiffness", "critical_aspect_ratio", "lambda_chain",
        "period_chain", "lambda_eq_2_8", "period_eq_2_8")}
    for panel in PANELS:
        ps = sec[f"panel_{panel}"]
        Nr, stiffness = int(ps["Nr"]), float(ps["stiffness"])
        run = {"Nr": Nr, "stiffness": stiffness, "t_end": ps["t_end"],
               "save_interval": sec["save_interval"]}
        runs, finer = sf.run_variants(config, p0, **run)
        time = runs[0]["time"].values
        refs = sf.reference_attrs(Nr, N * Nr)
        tdim = f"time_{panel}"
        coords[tdim] = (tdim, time, {**fc.TIME, "long_name": f"time, panel ({panel})"})
        data[f"p_{panel}"] = (("variant", tdim, "xyz"),
                              np.stack([r["p_end_to_end"].values for r in runs]),
                              {"long_name": f"unit end-to-end vector, panel ({panel})",
                               "units": "1"})
        data[f"p_{panel}_refined"] = (("variant", tdim, "xyz"),
                                      np.stack([r["p_end_to_end"].values for r in finer]),
                                      {"long_name": f"p_{panel} at the refined step or "
                                                    "tolerances", "units": "1"})
        data[f"jeffery_chain_{panel}"] = ((tdim, "xyz"),
                                          sf.jeffery(p0, time, refs["lambda_chain"]),
                                          {"long_name": "Jeffery with the chain's shape "
                                           f"factor 1 - 1/Nr^2, panel ({panel})",
                                           "units": "1"})
        data[f"jeffery_eq_2_8_{panel}"] = ((tdim, "xyz"),
                                           sf.jeffery(p0, time, refs["lambda_eq_2_8"]),
                                           {"long_name": "Jeffery with Eq. 2.8's ae of a "
                                            f"cylinder of aspect ratio N Nr, panel ({panel})",
                                            "units": "1"})
        for key, value in (("Nr", Nr), ("aspect_ratio", N * Nr), ("stiffness", stiffness),
                           ("critical_aspect_ratio", critical_aspect_ratio(stiffness))):
            scalars[key].append(float(value))
        for key in ("lambda_chain", "period_chain", "lambda_eq_2_8", "period_eq_2_8"):
            scalars[key].append(refs[key])
    long_names = {
        "Nr": "rods per fibre", "aspect_ratio": "fibre aspect ratio N Nr",
        "stiffness": "fibre stiffness E / (eta gamma_dot)",
        "critical_aspect_ratio": "critical buckle aspect ratio rc of Eq. 3.1",
        "lambda_chain": "shape factor of the straight chain, 1 - 1/Nr^2",
        "period_chain": "Jeffery period with the chain's shape factor",
        "lambda_eq_2_8": "shape factor at Eq. 2.8's ae",
        "period_eq_2_8": "Jeffery period at Eq. 2.8's ae (Eq. 2.10)",
    }
    for key, values in scalars.items():
        units = "1/gamma_dot" if key.startswith("period") else "1"
        data[key] = ("panel", np.asarray(values), {"long_name": long_names[key],
                                                   "units": units})
    data["refinement_ratio"] = ("variant", [sf.refined_config(config, v)[1]
                                            for v in fc.variants(config)], {
        "long_name": "how much finer the refined run is: step / 2 or tolerances / 10",
        "units": "1"})
    return xr.Dataset(data, coords=coords, attrs={
        **figure_attrs(f"Thesis Fig. 3.2: {TITLE}", config, SECTIONS,
                       **sf.numerical_settings(config)),
    })


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Two rows (panels a, b), two columns (p1, p3)."""
    with st.rc():
        fig, axes = st.figure(2, 2, height=5.6)
        for row, panel in enumerate(PANELS):
            t = ds[f"time_{panel}"].values
            sel = {"panel": panel}
            for col, comp in enumerate((0, 2)):
                ax = axes[row, col]
                for v in ds["variant"].values:
                    ax.plot(t, ds[f"p_{panel}"].sel(variant=v).values[:, comp],
                            **st.variant(str(v)), label=f"rod chain, {v} variant")
                for ref in fc.REFERENCES:
                    ax.plot(t, ds[f"jeffery_{ref}_{panel}"].values[:, comp],
                            **st.jeffery(ref))
                ax.set_ylabel(f"$p_{comp + 1}$")
                ax.set_ylim(-1.08, 1.08)
                ax.set_xlim(t[0], t[-1])
                if row == 1:
                    ax.set_xlabel(st.TIME)
            axes[row, 0].set_title(
                f"({panel}) $N_r = {int(ds['Nr'].sel(sel))}$, "
                f"$E/\\eta\\dot\\gamma = {st.sci(float(ds['stiffness'].sel(sel)))}$, "
                f"$r_c = {float(ds['critical_aspect_ratio'].sel(sel)):.2f}$; "
                f"$\\lambda = {float(ds['lambda_chain'].sel(sel)):.4f}$ (chain), "
                f"${float(ds['lambda_eq_2_8'].sel(sel)):.4f}$ (Eq. 2.8)", loc="left")
        st.legend_below(fig, ncol=2)
        fig.suptitle(TITLE)
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """Per panel and variant: the largest distance from each Jeffery solution, the
    period, its estimates' count and spread, and the shortening against each reference;
    per panel Eq. 3.1's rc and whether the fibre bends (:func:`fc.bends`)."""
    out: Measured = {}
    for panel in PANELS:
        rc = float(ds["critical_aspect_ratio"].sel(panel=panel))
        out[f"{panel}_rc"] = Quantity(rc)
        out[f"{panel}_bent"] = Quantity(fc.bends(float(ds["stiffness"].sel(panel=panel)),
                                                 float(ds["aspect_ratio"].sel(panel=panel))))
        for iv, v in enumerate(fc.variant_names(ds)):
            ratio = float(ds["refinement_ratio"].values[iv])
            base, finer = (_numbers(ds, panel, v, suffix) for suffix in ("", "_refined"))
            out[f"{v}/{panel}_estimates"] = Quantity(base.pop("estimates"))
            finer.pop("estimates")
            for key, x in base.items():
                out[f"{v}/{panel}_{key}"] = fc.refined(x, finer[key], ratio)
    return out


def _numbers(ds: xr.Dataset, panel: str, v: str, suffix: str = "") -> dict[str, float]:
    """One panel's run of variant ``v`` (``suffix="_refined"``: its refined run): period,
    count and spread of its estimates, distance from and shortening against each Jeffery
    reference."""
    t = ds[f"time_{panel}"].values
    p = ds[f"p_{panel}{suffix}"].sel(variant=v).values
    T, estimates = sf.orientation_period(t, p)
    out = {"period": T, "estimates": float(estimates.size),
           "spread": float(np.max(np.abs(estimates / T - 1.0))) if estimates.size else np.nan}
    for ref in fc.REFERENCES:
        out[f"distance_{ref}"] = float(np.max(np.linalg.norm(
            p - ds[f"jeffery_{ref}_{panel}"].values, axis=-1)))
        out[f"shortening_{ref}"] = 1.0 - T / float(ds[f"period_{ref}"].sel(panel=panel))
    return out


def refinement(ds: xr.Dataset) -> str:
    """The page's sentence on the refined runs: per panel and variant the period and the
    distance from the chain's Jeffery solution at the refined step against the figure's."""
    parts = []
    for panel in PANELS:
        for v in fc.variant_names(ds):
            a, b = _numbers(ds, panel, v), _numbers(ds, panel, v, "_refined")
            parts.append(f"({panel}) {v} variant: period {b['period']:.1f} instead of "
                         f"{a['period']:.1f}, largest distance from the chain's Jeffery "
                         f"solution {b['distance_chain']:.3g} instead of "
                         f"{a['distance_chain']:.3g}")
    return "At the refined step or tolerance: " + "; ".join(parts) + ".\n"


#: the lags tried by :func:`inertial_lag`: every 0.001 flow units up to 0.2 either way
LAGS = np.linspace(-0.2, 0.2, 401)


def inertial_lag(ds: xr.Dataset, v: str) -> tuple[float, float, float]:
    """Panel (a)'s rigid chain of variant ``v`` against the chain's own Jeffery solution
    (Eq. 2.8 with lam = 1 - 1/Nr^2) delayed by a lag ``tau``: the ``tau`` of ``LAGS`` that
    makes the largest distance ``max_t |p(t) - p_J(t - tau)|`` smallest, that distance,
    and the distance without the delay. ``p_J(t - tau)`` is Jeffery's solution from
    ``p_J(-tau)``, so every lag is one batched exact solution."""
    t = ds["time_a"].values
    p = ds["p_a"].sel(variant=v).values
    lam = float(ds["lambda_chain"].sel(panel="a"))
    start = ds["jeffery_chain_a"].values[0]
    delayed = sf.jeffery(sf.jeffery(start, -LAGS, lam), t, lam)
    distance = np.max(np.linalg.norm(p[:, None, :] - delayed, axis=-1), axis=0)
    best = int(np.argmin(distance))
    undelayed = float(np.max(np.linalg.norm(p - ds["jeffery_chain_a"].values, axis=-1)))
    return float(LAGS[best]), float(distance[best]), undelayed


def lag(ds: xr.Dataset) -> str:
    """The page's sentence on panel (a)'s lag behind the chain's own Jeffery solution."""
    parts = []
    for v in fc.variant_names(ds):
        tau, shifted, unshifted = inertial_lag(ds, v)
        parts.append(f"{v} variant: lag {tau:.3f} flow units, largest distance "
                     f"{shifted:.2g} with it and {unshifted:.2g} without")
    return ("In (a), against the chain's own Jeffery solution delayed by the lag that "
            "brings them closest: " + "; ".join(parts) + ".\n")


#: book snippets made from the artifact: ``_generated/fig_3_2_<key>.md``
SNIPPETS = {"refinement": refinement, "lag": lag}


def judge(m: Measured) -> list[Finding]:
    """Same orientation as Jeffery in (a); periodic and shorter period in (b); rc."""
    out = []
    for v, q in fc.by_variant(m).items():
        out.append(fc.jeffery_finding(
            q, "a_distance_", SAME_TOL,
            claim="(a) For the rigid fibre (Nr = 10, 2e5) the rod chain and Jeffery's "
                  "equation predict the same orientation (Sec. 3.2).",
            variant=v, bent=m["a_bent"].value,
            criterion=(f"largest |p - p_Jeffery| over the plotted span below {SAME_TOL} "
                       "(particle inertia at Re = 0.1 delays the chain by about 0.06 flow "
                       "units, up to 0.065 in p during a flip)"),
            measured=(f"|p - p_Jeffery| reaches {q['a_distance_eq_2_8'].value:.3f} (Eq. "
                      f"2.8), {q['a_distance_chain'].value:.3f} (chain's lambda); period "
                      f"{q['a_period'].value:.2f}")))
        periodic = fc.all_of(fc.above(q["b_estimates"], 1.5),
                             fc.below(q["b_spread"], PERIODIC_TOL))
        verdict, reference = fc.by_reference({
            r: fc.all_of(periodic, fc.above(q[f"b_shortening_{r}"], SHORTER))
            for r in fc.REFERENCES})
        out.append(Finding(
            claim="(b) The flexible fibre (Nr = 30, 2e3) still moves periodically, with a "
                  "period considerably shorter than Jeffery's (Sec. 3.2).",
            variant=v, verdict=verdict, estimate=q["b_shortening_eq_2_8"],
            criterion=(f"periodic: at least two full-period estimates, all within "
                       f"{PERIODIC_TOL:.0%} of their mean; considerably shorter: the relative "
                       f"shortening 1 - T / T_Jeffery above {SHORTER:.0%}"),
            measured=(f"period {q['b_period'].value:.1f} from "
                      f"{q['b_estimates'].value:.0f} full-period estimate(s) within "
                      f"{q['b_spread'].value:.1%} of each other; shortening "
                      f"{q['b_shortening_eq_2_8'].value:.0%} against Eq. 2.8's cylinder, "
                      f"{q['b_shortening_chain'].value:.0%} against the chain's lambda"),
            converged=fc.least_converged(
                fc.converged(v, m["b_bent"].value),
                fc.converged_from(q["b_spread"], fc.CONVERGED_FRACTION * PERIODIC_TOL),
                *(fc.converged_from(q[f"b_shortening_{r}"]) for r in fc.REFERENCES)),
            reference=reference))
    out.append(Finding(
        claim=("The critical buckle aspect ratio of Eq. 3.1 is rc = 21.13 for "
               "E/(eta gamma_dot) = 2e5 and 4.75 for 2e3 (Sec. 3.2, caption of Fig. 3.2)."),
        variant="-",
        verdict=fc.all_of(*(fc.below(Quantity(abs(m[f"{p}_rc"].value - THESIS_RC[p])),
                                     RC_DIGITS) for p in PANELS)),
        estimate=m["b_rc"],
        criterion=f"both within {RC_DIGITS} of the thesis's value (its two printed decimals)",
        measured=f"Eq. 3.1 solved here gives rc = {m['a_rc'].value:.3f} for 2e5 and "
                 f"{m['b_rc'].value:.3f} for 2e3"))
    return out
