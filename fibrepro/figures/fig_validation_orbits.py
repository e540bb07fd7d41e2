"""Validation, simple shear: the orbit class of a chain over stiffness and aspect ratio.

Not a thesis figure. Each chain (both variants) starts straight at ``start_angle_deg`` in
the compressional quarter of simple shear, bent in the shear plane by ``amplitude`` times
the elastica's first C mode and tilted ``tilt_deg`` out of the plane, and runs for one
flip, until the rigid chain would lie along the flow again (``end_angle_deg``). Its class
comes from the rule of :mod:`fibrepro.validation.orbit_class`. The stiffness grid is
relative to each aspect ratio's steady elastica threshold ``96 ar^4 / mu1``; the class
boundaries are drawn against that line, the quasi-static elastica onset
(:mod:`fibrepro.validation.onset`) and thesis Eq. 3.1. Another drag law of the chain is one
more entry of the ``variant`` coordinate.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.fig_validation_shear as shear
import fibrepro.figures.style as st
from fibrepro.buckling import critical_stiffness
from fibrepro.elastica import thresholds
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import provenance_attrs
from fibrepro.rodchain.simulate import RodChainUnstable
from fibrepro.validation import mapping, onset, orbit_class

NAME = "fig_validation_orbits"
SECTIONS = (NAME, "rod_chain")
TITLE = "orbit classes of the rod chain in simple shear against the elastica and Eq. 3.1"


def tilted(d: np.ndarray, theta: float, tilt: float) -> np.ndarray:
    """The rod directions ``d`` turned by ``tilt`` about the in-plane normal of the axis at
    ``theta``, out of the shear plane towards ``+x2``."""
    n = onset.shear_frame(theta)[:, 1]
    K = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    R = np.eye(3) + math.sin(tilt) * K + (1.0 - math.cos(tilt)) * (K @ K)
    return d @ R.T


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The three orbit numbers and the class of every (variant, aspect ratio, stiffness)."""
    section = config[NAME]
    run = onset.shear_run(section, config["rod_chain"])
    variants = fc.variants(config)
    ars = np.array(section["aspect_ratios"], dtype=int)
    rel = fc.log_grid(section["stiffness"])
    mu1 = thresholds.threshold(mapping.DRAG_RATIO, "even", 1)
    steady = np.array([onset.stiffness_at_peak_mu(mu1, a) for a in ars])
    m0_star = onset.quasi_static_onset(float(section["onset_factor"]), run.theta0, mu1,
                                       onset.rate_table(mu1, 40.0 * mu1))
    d, body = onset.shear_start(run.Nr, onset.seed_mode(), run.amplitude, run.theta0)
    d = tilted(d, run.theta0, math.radians(float(section["tilt_deg"])))
    shape = (len(variants), ars.size, rel.size)
    ratio, changes, excursion = np.full(shape, np.nan), np.full(shape, -1), np.full(shape, np.nan)
    code, final = np.full(shape, -1), np.full(shape, np.nan)
    for v, variant in enumerate(variants):
        for i, ar in enumerate(ars):
            for j, f in enumerate(rel):
                try:
                    p, _ = onset.simulate(run, int(ar), float(f * steady[i]), variant, d, body)
                except RodChainUnstable:
                    continue
                ratio[v, i, j], changes[v, i, j], excursion[v, i, j] = \
                    orbit_class.orbit_numbers(p)
                final[v, i, j] = float(orbit_class.end_to_end_ratio(p[-1]))
                code[v, i, j] = orbit_class.classify(ratio[v, i, j], int(changes[v, i, j]),
                                                     excursion[v, i, j])
    dims = ("variant", "aspect_ratio", "stiffness")
    stiff = {"units": "E / (eta gamma_dot)"}
    unstable = "every halving of the explicit step was unstable"
    return xr.Dataset(
        {
            "min_end_to_end": (dims, ratio, {"units": "1", "long_name": "smallest R/L over "
                                             "the flip", "nan_means": unstable}),
            "final_end_to_end": (dims, final, {"units": "1", "long_name": "R/L at the end",
                                               "nan_means": unstable}),
            "sign_changes": (dims, changes, {"units": "1", "long_name": "curvature sign "
                                             "changes at the most bent frame (-1: not run)"}),
            "excursion": (dims, excursion, {"units": "L", "long_name": "largest out-of-plane "
                                            "spread of the joints", "nan_means": unstable}),
            "orbit_class": (dims, code, {"units": "1", "long_name": "orbit class: "
                                         + ", ".join(f"{k} {c}" for k, c in
                                                     enumerate(orbit_class.CLASSES))
                                         + " (-1: not run)"}),
            "steady": ("aspect_ratio", steady, {**stiff, "long_name": "96 ar^4 / mu1"}),
            "quasi_static": ("aspect_ratio", [onset.stiffness_at_peak_mu(m0_star, a)
                                              for a in ars],
                             {**stiff, "long_name": "quasi-static elastica onset"}),
            "eq_3_1": ("aspect_ratio", critical_stiffness(ars.astype(float)), {
                **stiff, "long_name": "thesis Eq. 3.1"}),
        },
        coords={
            "variant": ("variant", variants, fc.VARIANT),
            "aspect_ratio": ("aspect_ratio", ars, {"long_name": "aspect ratio N Nr",
                                                   "units": "1"}),
            "stiffness": ("stiffness", rel, {"long_name": "stiffness over 96 ar^4 / mu1",
                                             "units": "1"}),
        },
        attrs={"title": f"{TITLE} (not in the thesis)", "mu1": mu1, "m0_star": m0_star,
               **provenance_attrs({s: config[s] for s in SECTIONS},
                                  corrected="Radau IIA (fibrepro.rodchain.integrators)",
                                  thesis="explicit scheme at rod_chain.dt, halved up to "
                                         f"{run.max_halvings} times on instability",
                                  rule="fibrepro.validation.orbit_class")},
    )


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """One panel per variant: the class of every run over (aspect ratio, stiffness), with
    the three lines."""
    names = fc.variant_names(ds)
    ars = ds["aspect_ratio"].values
    marks = ("o", "s", "^", "*")
    with st.rc():
        fig, axes = st.figure(len(names), 1, height=3.6 * len(names))
        for v, variant in enumerate(names):
            ax = axes[v, 0]
            for i, ar in enumerate(ars):
                E = ds["stiffness"].values * ds["steady"].values[i]
                for k, label in enumerate(orbit_class.CLASSES):
                    hit = ds["orbit_class"].values[v, i] == k
                    ax.scatter(np.full(hit.sum(), ar), E[hit], marker=marks[k],
                               color=st.series(k), label=label if i == 0 else None, s=40)
            shear.reference_lines(ax, ds)
            ax.set(xlabel="aspect ratio $a_r$",
                   ylabel=r"$E / \eta\dot\gamma$")
            ax.set_title(f"{variant}: orbit class over one flip", loc="left")
            ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        st.save(fig, paths)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the fraction of the runs stiffer than Eq. 3.1's line that are not rigid,
    and how many runs were unstable."""
    out: Measured = {}
    E = ds["stiffness"].values[None, :] * ds["steady"].values[:, None]
    stiff_eq = E > ds["eq_3_1"].values[:, None]
    for v, variant in enumerate(fc.variant_names(ds)):
        c = ds["orbit_class"].values[v]
        ran = c >= 0
        n = int(np.sum(stiff_eq & ran))
        out[f"{variant}/bent_above_eq_3_1"] = Quantity(
            float(np.sum(stiff_eq & ran & (c != 0)) / n) if n else float("nan"))
        out[f"{variant}/not_run"] = Quantity(float(np.sum(~ran)))
    return out


def judge(m: Measured) -> list[Finding]:
    """Per variant: no chain stiffer than Eq. 3.1's line leaves the rigid class."""
    return [
        Finding(claim="Sec. 3.2: a fibre below the critical buckle aspect ratio (Eq. 3.1) "
                      "keeps a rigid orbit over a flip",
                variant=variant, verdict=fc.below(q["bent_above_eq_3_1"], 1e-9),
                estimate=q["bent_above_eq_3_1"],
                criterion="fraction of the runs stiffer than Eq. 3.1's line that are not rigid "
                          "(R/L falls by 1e-3 or more): zero",
                measured=f"{q['not_run'].value:.0f} runs unstable, not classed")
        for variant, q in fc.by_variant(m).items()]
