"""Validation, simple shear: the stiffness at which a seeded chain starts to buckle.

Not a thesis figure. For each aspect ratio and rod-chain variant, a straight chain in the
compressional quarter of simple shear, seeded with a small bend, is run through the quarter
(:mod:`fibrepro.validation.onset`); the onset is the stiffness at which the seeded bend's
growth factor crosses ``growth_factor``, bracketed by bisection in ``log E`` (the bracket is
the numerical error). Compared with:

* the steady threshold: ``E = 96 ar^4 / mu1``, the continuum's first threshold ``mu1`` held
  at shear's peak compression ``eps_dot = 1/2`` (:mod:`fibrepro.validation.mapping`);
* the quasi-static continuum: the elastica's growth rate integrated along the rigid orbit
  (:func:`fibrepro.validation.onset.quasi_static_onset`), the same rule and start angle;
* thesis Eq. 3.1 (Forgacs & Mason; :func:`fibrepro.buckling.critical_stiffness`).

Variants are the ``variant`` coordinate; another drag law of the chain is one more entry of
it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.style as st
from fibrepro.buckling import critical_stiffness
from fibrepro.elastica import thresholds
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import provenance_attrs
from fibrepro.validation import mapping, onset

NAME = "fig_validation_shear"
SECTIONS = (NAME, "rod_chain")
TITLE = "onset of buckling in simple shear against the elastica and Eq. 3.1"

#: the corrected chain's onset must lie within this relative distance of the quasi-static
#: continuum's (chosen: the quasi-static rate ignores the mode's own adjustment time, of
#: order 1/sigma against a growth window of a few flow units)
QUASI_STATIC_TOLERANCE = 0.25


#: the thesis variant's onset counts as converged in the step when halving it moves the
#: growth factor at the onset by less than this (relative)
DT_TOLERANCE = 1e-2


def _dt_check(run: onset.ShearRun, variants: list[str], ars: np.ndarray, low: np.ndarray,
              high: np.ndarray, phi: Any) -> float:
    """Relative change of the thesis variant's growth factor at its onset (largest aspect
    ratio, bracket's geometric mean) when its step is halved; NaN if not computed."""
    if "thesis" not in variants:
        return float("nan")
    v = variants.index("thesis")
    E = math.sqrt(low[v, -1] * high[v, -1])
    if not math.isfinite(E):
        return float("nan")
    f1, dt = onset.growth_factor(run, int(ars[-1]), E, "thesis", phi)
    f2, _ = onset.growth_factor(run._replace(thesis_dt=0.5 * dt), int(ars[-1]), E, "thesis",
                                phi)
    return abs(f2 / f1 - 1.0)


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """Onset brackets per (variant, aspect ratio); the three references per aspect ratio."""
    section = config[NAME]
    run = onset.shear_run(section, config["rod_chain"])
    variants = fc.variants(config)
    ars = np.array(section["aspect_ratios"], dtype=int)
    G = float(section["growth_factor"])
    lo_f, hi_f = (float(x) for x in section["bracket"])
    n_bis = int(section["bisections"])
    mu1 = thresholds.threshold(mapping.DRAG_RATIO, "even", 1)
    table = onset.rate_table(mu1, 40.0 * mu1)
    m0_star = onset.quasi_static_onset(G, run.theta0, mu1, table)
    steady = np.array([onset.stiffness_at_peak_mu(mu1, a) for a in ars])
    phi = onset.seed_mode()
    n_eval = 2 + n_bis
    low = np.full((len(variants), ars.size), np.nan)
    high = np.full_like(low, np.nan)
    e_stiff = np.full((len(variants), ars.size, n_eval), np.nan)
    e_factor = np.full_like(e_stiff, np.nan)
    for v, variant in enumerate(variants):
        for i, ar in enumerate(ars):
            def factor(E: float, ar: int = int(ar), variant: str = variant) -> float:
                return onset.growth_factor(run, ar, E, variant, phi)[0]
            b = onset.bisect_onset(factor, lo_f * steady[i], hi_f * steady[i], G, n_bis)
            low[v, i], high[v, i] = b.low, b.high
            for k, (E, f) in enumerate(b.evaluated):
                e_stiff[v, i, k], e_factor[v, i, k] = E, f
    dt_check = _dt_check(run, variants, ars, low, high, phi)
    stiff = {"units": "E / (eta gamma_dot)"}
    per_ar = ("aspect_ratio",)
    return xr.Dataset(
        {
            "onset_low": (("variant", "aspect_ratio"), low, {
                **stiff, "long_name": "softer end of the onset bracket (buckles)",
                "nan_means": "the starting bracket did not straddle the onset"}),
            "onset_high": (("variant", "aspect_ratio"), high, {
                **stiff, "long_name": "stiffer end of the onset bracket (does not buckle)",
                "nan_means": "the starting bracket did not straddle the onset"}),
            "evaluated_stiffness": (("variant", "aspect_ratio", "evaluation"), e_stiff, {
                **stiff, "long_name": "stiffness of each bisection run",
                "nan_means": "not evaluated (bisection stopped)"}),
            "evaluated_factor": (("variant", "aspect_ratio", "evaluation"), e_factor, {
                "units": "1", "long_name": "growth factor of the seeded bend at that stiffness",
                "nan_means": "not evaluated, or every step halving was unstable"}),
            "steady": (per_ar, steady, {**stiff, "long_name": "96 ar^4 / mu1: continuum "
                                        "threshold at shear's peak compression held steady"}),
            "quasi_static": (per_ar, [onset.stiffness_at_peak_mu(m0_star, a) for a in ars], {
                **stiff, "long_name": "96 ar^4 / m0*: quasi-static continuum onset"}),
            "eq_3_1": (per_ar, critical_stiffness(ars.astype(float)), {
                **stiff, "long_name": "thesis Eq. 3.1: stiffness whose critical buckle "
                                      "aspect ratio is ar"}),
        },
        coords={
            "variant": ("variant", variants, fc.VARIANT),
            "aspect_ratio": ("aspect_ratio", ars, {"long_name": "aspect ratio N Nr",
                                                   "units": "1"}),
            "evaluation": ("evaluation", np.arange(n_eval), {
                "long_name": "run number: the bracket's two ends, then the bisections",
                "units": "1"}),
        },
        attrs={
            "title": f"{TITLE} (not in the thesis)",
            "growth_factor": G,
            "mu1": mu1,
            "m0_star": m0_star,
            "thesis_dt_change": dt_check,
            "Nr": run.Nr,
            **provenance_attrs({s: config[s] for s in SECTIONS},
                               corrected="Radau IIA (fibrepro.rodchain.integrators)",
                               thesis="explicit scheme at rod_chain.dt, halved up to "
                                      f"{run.max_halvings} times on instability"),
        },
    )


def _onset(ds: xr.Dataset) -> tuple[np.ndarray, np.ndarray]:
    """Geometric mean of each bracket and its half-width (variant, aspect_ratio)."""
    lo, hi = ds["onset_low"].values, ds["onset_high"].values
    return np.sqrt(lo * hi), 0.5 * (hi - lo)


def reference_lines(ax: Any, ds: xr.Dataset) -> None:
    """The steady and quasi-static elastica lines (both ``~ ar^4``) and Eq. 3.1 on log axes,
    over the artifact's aspect ratios."""
    ars = ds["aspect_ratio"].values
    grid = np.linspace(ars.min(), ars.max(), 100)
    for key, style, label in (("steady", "k-", r"elastica, steady ($\mu_1$)"),
                              ("quasi_static", "k--", "elastica, quasi-static in shear")):
        ax.plot(grid, ds[key].values[0] / ars[0] ** 4 * grid**4, style, lw=1.0, label=label)
    ax.plot(grid, critical_stiffness(grid), "r-.", lw=1.0, label="thesis Eq. 3.1")
    ax.set(xscale="log", yscale="log")


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """(a) growth factor against stiffness per run; (b) onset stiffness against ar."""
    ars = ds["aspect_ratio"].values
    marks = {"corrected": "o", "thesis": "x"}
    with st.rc():
        fig, axes = st.figure(2, 1, height=8.5)
        ax = axes[0, 0]
        for v, variant in enumerate(fc.variant_names(ds)):
            for i, ar in enumerate(ars):
                E = ds["evaluated_stiffness"].values[v, i] / ds["steady"].values[i]
                f = ds["evaluated_factor"].values[v, i]
                order = np.argsort(E)
                ax.loglog(E[order], f[order], marker=marks.get(variant, "s"), mfc="none",
                          color=st.series(i), ls=st.variant(variant)["ls"], lw=0.8,
                          label=f"{variant}, $a_r = {ar}$")
        ax.axhline(float(ds.attrs["growth_factor"]), color="k", ls=":", lw=1.0,
                   label="onset factor $G$")
        ax.set(xlabel=r"$E / E_{steady}$,  $E_{steady} = 96\,a_r^4/\mu_1$",
               ylabel="growth factor of the seeded bend")
        ax.set_title("(a) seeded runs through the compressional quarter", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), ncol=2)
        ax = axes[1, 0]
        est, half = _onset(ds)
        for v, variant in enumerate(fc.variant_names(ds)):
            ax.errorbar(ars * (1.0 + 0.02 * v), est[v], yerr=half[v],
                        fmt=marks.get(variant, "s"), capsize=3,
                        color=st.variant(variant)["color"], label=f"rod chain, {variant}")
        reference_lines(ax, ds)
        ax.set(xlabel="aspect ratio $a_r$", ylabel=r"onset stiffness $E / \eta\dot\gamma$")
        ax.set_title("(b) onset of buckling in simple shear", loc="left")
        ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        st.save(fig, paths)


def onsets(ds: xr.Dataset) -> str:
    """The onset brackets by variant beside the three references, per aspect ratio
    (markdown table for the page)."""
    names = fc.variant_names(ds)
    head = ("| ar | " + " | ".join(f"onset, {v}" for v in names)
            + " | steady elastica | quasi-static elastica | Eq. 3.1 |")
    rows = [head, "|" + "---|" * (len(names) + 4)]
    for i, ar in enumerate(ds["aspect_ratio"].values):
        cells = [f"[{ds['onset_low'].values[v, i]:.4g}, {ds['onset_high'].values[v, i]:.4g}]"
                 for v in range(len(names))]
        refs = [f"{ds[k].values[i]:.4g}" for k in ("steady", "quasi_static", "eq_3_1")]
        rows.append(f"| {ar} | " + " | ".join(cells + refs) + " |")
    mu1, m0 = float(ds.attrs["mu1"]), float(ds.attrs["m0_star"])
    return ("\n".join(rows) + f"\n\nStiffnesses $E/\\eta\\dot\\gamma$; $\\mu_1 = {mu1:.2f}$, "
            f"quasi-static onset at peak $\\mu = m_0^* = {m0:.1f} = {m0 / mu1:.2f}\\,\\mu_1$ "
            f"for a growth factor of {float(ds.attrs['growth_factor']):g}.\n")


#: markdown the book includes as ``_generated/fig_validation_shear_<key>.md``
SNIPPETS = {"onsets": onsets}


def _ratio(ds: xr.Dataset, v: int, reference: np.ndarray, pick: Any) -> Quantity:
    """``pick`` (largest or smallest) over aspect ratios of onset / reference; num: the
    bracket's half-width over the reference, divided by Z so that the interval is the
    bracket (a bound, not a standard error)."""
    est, half = _onset(ds)
    r, w = est[v] / reference, half[v] / reference
    if not np.all(np.isfinite(r)):
        return Quantity(float("nan"))
    k = int(pick(r))
    return Quantity(float(r[k]), 0.0, float(w[k]) / fc.Z)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant, over aspect ratios: the largest onset over Eq. 3.1's stiffness, the
    largest onset over the steady threshold, the largest relative distance from the
    quasi-static continuum."""
    out: Measured = {}
    for v, variant in enumerate(fc.variant_names(ds)):
        out[f"{variant}/over_eq_3_1"] = _ratio(ds, v, ds["eq_3_1"].values, np.argmax)
        out[f"{variant}/over_steady"] = _ratio(ds, v, ds["steady"].values, np.argmax)
        q = ds["quasi_static"].values
        est, half = _onset(ds)
        d = np.abs(est[v] / q - 1.0)
        if np.all(np.isfinite(d)):
            k = int(np.argmax(d))
            out[f"{variant}/from_quasi_static"] = Quantity(float(d[k]), 0.0,
                                                           float(half[v, k] / q[k]) / fc.Z)
        else:
            out[f"{variant}/from_quasi_static"] = Quantity(float("nan"))
    out["growth_factor"] = Quantity(float(ds.attrs["growth_factor"]))
    out["thesis_dt_change"] = Quantity(float(ds.attrs["thesis_dt_change"]))
    return out


def judge(m: Measured) -> list[Finding]:
    """Per variant: below Eq. 3.1 (the thesis's rigid-fibre statement); softer than the
    steady threshold; the corrected chain at the quasi-static continuum."""
    G = f"{m['growth_factor'].value:g}"
    change = m["thesis_dt_change"].value
    out: list[Finding] = []
    for variant, q in fc.by_variant(m).items():
        converged: fc.Converged = ("yes" if variant == "corrected" or change < DT_TOLERANCE
                                   else "no")
        out += [
            Finding(claim="Sec. 3.2: a fibre below the critical buckle aspect ratio (Eq. 3.1) "
                          "is effectively rigid and moves as Jeffery's fibre",
                    variant=variant, verdict=fc.below(q["over_eq_3_1"], 1.0),
                    estimate=q["over_eq_3_1"],
                    criterion="largest onset stiffness over Eq. 3.1's, over ar, below 1 (no "
                              "chain stiffer than Eq. 3.1's buckles)",
                    measured=f"onset: a 1e-4 seeded bend grows by more than {G} through the "
                             "compressional quarter", converged=converged),
            Finding(claim="Validation (not in the thesis): transient compression in shear "
                          "needs a softer fibre than the steady threshold",
                    variant=variant, verdict=fc.below(q["over_steady"], 1.0),
                    estimate=q["over_steady"],
                    criterion="largest onset over 96 ar^4 / mu1, over ar, below 1",
                    converged=converged),
        ]
        if variant == "corrected":
            out.append(Finding(
                claim="Validation: the corrected chain's onset in shear is the quasi-static "
                      "elastica's",
                variant=variant,
                verdict=fc.below(q["from_quasi_static"], QUASI_STATIC_TOLERANCE),
                estimate=q["from_quasi_static"],
                criterion=f"largest relative distance over ar below "
                          f"{QUASI_STATIC_TOLERANCE:g}"))
    return out
