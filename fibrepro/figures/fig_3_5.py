"""Thesis Fig. 3.5: orientation tensor of 1000 flexible fibres against Jeffery's equation.

An initially isotropic ensemble (``a_ij = delta_ij / 3``) of rod chains with ``Nr = 30``
rods (aspect ratio 30) at ``E / (eta gamma_dot) = 2e3`` in simple shear, against Jeffery's
rigid fibres started from the same directions. The thesis (Sec. 3.3) says that the rod
chains

* move with a shorter period than Jeffery's fibres;
* drift: ``a22`` falls toward 0 while ``a11``, ``a33``, ``a13`` keep oscillating (the
  fibres leave the vorticity axis);
* show "double peaks" in ``a_ij``, which it explains by the ends of strongly bent fibres
  springing back.

Measured here with Monte Carlo standard errors (``+-2 SE`` bands) for both model variants.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.design import case_id
from fibrepro.figures.common import Finding, Measured, Quantity

NAME = "fig_3_5"
SECTIONS = ("rod_chain", "ensembles", "fig_3_5")
TITLE = "orientation tensor of a flexible-fibre ensemble against Jeffery"

#: "shorter period": the rod chains' flip spacing (a11 minima) at least this fraction
#: shorter than Jeffery's. The value of Fig. 3.2's SHORTER, for its reasons: five times
#: the converged fraction and five times the inertial error of a rigid chain's path, so
#: that neither numerical error nor inertia makes the spacing shorter by this much
PERIOD_STEP = 0.05
#: "double peaks": two significant extrema of one component (a11 minima, a22 and a33
#: maxima) closer than this fraction of the flip spacing of Jeffery's fibres (chain
#: shape factor), where Jeffery's curves have none. Jeffery's extrema are a whole flip
#: spacing apart, so two extrema within a quarter of it belong to one flip split in two,
#: not to two flips
DOUBLE_FRACTION = 0.25
#: the components searched for double peaks, and the sign that makes their extrema maxima
DOUBLE_COMPONENTS = {"11": -1.0, "22": 1.0, "33": 1.0}


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(config["fig_3_5"]["stiffness"])])


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    """``a_ij`` of both variants with standard errors and Jeffery's from the same sample."""
    case = case_id(float(config["fig_3_5"]["stiffness"]))
    ds = ec.orientation_block(ensembles, [case], fc.variants(config), config).isel(case=0)
    first = ensembles[(fc.variants(config)[0], case)]
    ds.attrs.update(ec.figure_attrs(TITLE, config, SECTIONS, ensembles), figure=NAME,
                    **ec.sample_attrs(config), paired=int(first.attrs["paired"]))
    return ds


def double_peaks(t: np.ndarray, a: np.ndarray, se: np.ndarray | None, spacing: float
                 ) -> dict[str, list[float]]:
    """Per component, the times of extrema that follow the previous one within
    ``DOUBLE_FRACTION * spacing`` (``a``, ``se``: time x component)."""
    out = {}
    for name, sign in DOUBLE_COMPONENTS.items():
        k = ec.COMPONENTS.index(name)
        idx = ec.peaks(sign * a[:, k], None if se is None else se[:, k])
        close = np.flatnonzero(np.diff(t[idx]) < DOUBLE_FRACTION * spacing)
        out[name] = [float(t[idx][j + 1]) for j in close]
    return out


def _count(doubles: dict[str, list[float]]) -> int:
    return sum(len(v) for v in doubles.values())


def measure(ds: xr.Dataset) -> Measured:
    """Jeffery's flip spacing and double peaks, per variant the chains' flip spacing and
    its shortening against each reference, the orbit drift, the late a22 and the double
    peaks."""
    t = ds.time.values
    jef = {m: ds.a_jeffery.sel(jeffery=m).values for m in fc.REFERENCES}
    t_j = {m: ec.flip_period(t, a[:, 0]) for m, a in jef.items()}
    out: Measured = {
        "bent": Quantity(ec.bends(ds, float(ds.stiffness))),
        "jeffery_doubles": Quantity(float(_count(double_peaks(t, jef["chain"], None,
                                                              t_j["chain"])))),
        "jeffery_a22": Quantity(float(np.mean(jef["chain"][:, 1]))),
        "jeffery_drift": Quantity(float(ds.orbit_drift_jeffery.sel(jeffery="chain")[0])),
        **{f"jeffery_spacing_{m}": Quantity(x) for m, x in t_j.items()}}
    for v in fc.variant_names(ds):
        a, se = ds.a.sel(variant=v).values, ds.a_se.sel(variant=v).values
        tp = ec.flip_period(t, a[:, 0], se[:, 0], DOUBLE_FRACTION * t_j["chain"])
        out[f"{v}/spacing"] = Quantity(tp)
        for m in fc.REFERENCES:
            out[f"{v}/shortening_{m}"] = Quantity(1.0 - tp / t_j[m])
        out[f"{v}/drift"] = Quantity(*map(float, ds.orbit_drift.sel(variant=v).values))
        out[f"{v}/late_a22"] = ec.late_mean(t, a[:, 1], se[:, 1])
        out[f"{v}/doubles"] = Quantity(float(_count(double_peaks(t, a, se, t_j["chain"]))))
    return out


def judge(m: Measured) -> list[Finding]:
    """Shorter period (against either reference), drift of C, a22 falling, double peaks."""
    out = []
    bent = bool(m["bent"].value)
    jd = m["jeffery_doubles"].value
    for v, q in fc.by_variant(m).items():
        ok = fc.converged(v, bent)
        verdict, reference = fc.by_reference({r: fc.above(q[f"shortening_{r}"], PERIOD_STEP)
                                              for r in fc.REFERENCES})
        out += [
            Finding(claim="The flexible fibres' orientation tensor oscillates with a shorter "
                          "period than Jeffery's (Sec. 3.3).",
                    variant=v, verdict=verdict, estimate=q["shortening_eq_2_8"],
                    criterion=f"relative shortening 1 - T / T_Jeffery of the mean spacing of "
                              f"the flips (a11 minima of prominence > {ec.PEAK_PROMINENCE:g} "
                              f"SE; the second dip of a double flip, within "
                              f"{DOUBLE_FRACTION:g} x Jeffery's chain spacing, not counted) "
                              f"above {PERIOD_STEP:.0%}",
                    measured=f"flip spacing {q['spacing'].value:.1f} against Jeffery's "
                             f"{m['jeffery_spacing_eq_2_8'].value:.1f} (Eq. 2.8) and "
                             f"{m['jeffery_spacing_chain'].value:.1f} (chain's lambda)",
                    converged=ok, reference=reference),
            Finding(claim="The orbits drift toward the shear plane (C = infinity) "
                          "(Sec. 3.3).",
                    variant=v, verdict=ec.drift_verdict(q["drift"], "C = infinity"),
                    estimate=q["drift"], criterion=ec.DRIFT_CRITERION,
                    measured=f"Jeffery's fibres: {m['jeffery_drift'].value:+.3f} rad",
                    converged=ok),
            Finding(claim="a22 falls toward 0 while a11, a33 and a13 keep oscillating "
                          "(Sec. 3.3).",
                    variant=v, verdict=fc.below(q["late_a22"], m["jeffery_a22"].value),
                    estimate=q["late_a22"],
                    criterion=f"the mean a22 over the last {ec.DRIFT_WINDOW:g} flow units "
                              f"below the mean a22 of Jeffery's fibres over the run "
                              f"({m['jeffery_a22'].value:.3f}), which do not drift",
                    converged=ok, reference=fc.REFERENCES["chain"]),
            Finding(claim="The rod chains' a_ij show 'double peaks' (Sec. 3.3).",
                    variant=v, verdict=fc.above(q["doubles"], jd + 0.5),
                    estimate=q["doubles"],
                    criterion=f"number of significant extrema of a11 (minima), a22 or a33 "
                              f"(maxima) closer than {DOUBLE_FRACTION:g} x Jeffery's flip "
                              f"spacing, above Jeffery's curves' {jd:.0f}",
                    converged=ok)]
    return out

def summary(ds: xr.Dataset) -> str:
    """The page's numbers on period and drift, from :func:`measure`."""
    m = measure(ds)
    names = fc.variant_names(ds)
    spacing = ", ".join(f"{m[f'{v}/spacing'].value:.0f} ({v} variant)" for v in names)
    drift = ", ".join(f"{m[f'{v}/drift'].value:+.3f} +- {m[f'{v}/drift'].se:.3f} rad, "
                      f"{m[f'{v}/drift'].value / m[f'{v}/drift'].se:.0f} standard errors "
                      f"({v} variant)" for v in names)
    return (f"Flip spacing: {spacing}; Jeffery's fibres with the chain's own shape factor "
            f"(the rigid rod chain, half its orbit): "
            f"{m['jeffery_spacing_chain'].value:.0f}; with Eq. 2.8's cylinder: "
            f"{m['jeffery_spacing_eq_2_8'].value:.0f} flow units. Mean change of the orbit "
            f"angle: {drift}; Jeffery's fibres {m['jeffery_drift'].value:+.3f} rad.\n")


#: book snippets made from the artifact: ``_generated/fig_3_5_<key>.md``
SNIPPETS = {"summary": summary}


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """One panel per variant: a11, a22, a33, a13 with +-2 SE bands and both Jeffery
    references; the legend below the panels."""
    t = ds.time.values
    variants = [str(v) for v in ds.variant.values]
    shown = ("11", "22", "33", "13")
    with st.rc():
        fig, axes = st.figure(len(variants), 1, height=2.4 * len(variants) + 1.0,
                              sharex=True)
        for ax, v in zip(axes[:, 0], variants, strict=True):
            ec.draw_components(ax, t, ds.a.sel(variant=v).values,
                               ds.a_se.sel(variant=v).values, shown, variant=v)
            ec.draw_jeffery(ax, t, ds.a_jeffery, shown)
            ax.set_ylabel("$a_{ij}$")
            ax.set_title(f"{v} variant, {int(ds.n_fibres.sel(variant=v))} fibres", loc="left")
            ax.set_ylim(-0.4, 1.0)
        axes[-1, 0].set_xlabel(st.TIME)
        st.legend_below(fig, ncol=3)
        fig.suptitle(f"{TITLE} ({st.stiffness_label(float(ds.stiffness))}; "
                     r"bands $\pm 2$ SE)")
        st.save(fig, paths)
