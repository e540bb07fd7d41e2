"""Validation, simple shear: the orbit class of a chain over stiffness and aspect ratio.

Not a thesis figure. Each chain (both variants) starts straight at ``start_angle_deg`` in
the compressional quarter of simple shear, bent in the shear plane by ``amplitude`` times
the elastica's first C mode and tilted ``tilt_deg`` out of the plane, and runs for one
flip, until the rigid chain would lie along the flow again (``end_angle_deg``). Its class
comes from the rule of :mod:`fibrepro.validation.orbit_class`. The stiffness grid is
relative to each aspect ratio's steady elastica threshold ``96 ar^4 / mu1``; the class
boundaries are drawn against that line, the quasi-static elastica onset
(:mod:`fibrepro.validation.onset`) and thesis Eq. 3.1. The chain models are those of
:func:`fibrepro.figures.fig_validation_shear.models` (the ``variant`` coordinate: the
corrected variant once per drag law of ``drag_laws``); every model runs on the same grid
of stiffnesses, so that a drag law's effect is read at the same fibre.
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
from fibrepro.elastica import thresholds
from fibrepro.figures.common import Finding, Measured, Quantity
from fibrepro.provenance import figure_attrs
from fibrepro.rodchain.simulate import RodChainUnstable
from fibrepro.validation import mapping, onset, orbit_class

NAME = "fig_validation_orbits"
SECTIONS = (NAME, "rod_chain")
TITLE = "orbit classes of the rod chain in simple shear against the elastica and Eq. 3.1"
#: "keeps a rigid orbit", for every run: a fraction of the runs is 0 or at least one over
#: their number, so any bound below that reads "none"; this one stays clear of round-off
NONE = 1e-9


def tilted(d: np.ndarray, theta: float, tilt: float) -> np.ndarray:
    """The rod directions ``d`` turned by ``tilt`` about the in-plane normal of the axis at
    ``theta``, out of the shear plane towards ``+x2``."""
    n = onset.shear_frame(theta)[:, 1]
    K = np.array([[0.0, -n[2], n[1]], [n[2], 0.0, -n[0]], [-n[1], n[0], 0.0]])
    R = np.eye(3) + math.sin(tilt) * K + (1.0 - math.cos(tilt)) * (K @ K)
    return d @ R.T


def compute(config: Mapping[str, Any]) -> xr.Dataset:
    """The three orbit numbers and the class of every (model, aspect ratio, stiffness)."""
    section = config[NAME]
    run = onset.shear_run(section, config["rod_chain"])
    chain = shear.models(config, section)
    laws = list(dict.fromkeys(m.drag_law for m in chain))
    ars = np.array(section["aspect_ratios"], dtype=int)
    rel = fc.log_grid(section["stiffness"])
    mu1 = thresholds.threshold(mapping.DRAG_RATIO, "even", 1)
    unit = np.array([onset.stiffness_at_peak_mu(mu1, a) for a in ars])
    refs = shear.reference_table(ars, laws, float(section["onset_factor"]), run.theta0)
    d, body = onset.shear_start(run.Nr, onset.seed_mode(), run.amplitude, run.theta0)
    d = tilted(d, run.theta0, math.radians(float(section["tilt_deg"])))
    shape = (len(chain), ars.size, rel.size)
    ratio, changes, excursion = np.full(shape, np.nan), np.full(shape, -1), np.full(shape, np.nan)
    code, final = np.full(shape, -1), np.full(shape, np.nan)
    for v, model in enumerate(chain):
        for i, ar in enumerate(ars):
            for j, f in enumerate(rel):
                try:
                    p, _ = onset.simulate(run, int(ar), float(f * unit[i]), model.variant, d,
                                          body, model.drag_law)
                except RodChainUnstable:
                    continue
                ratio[v, i, j], changes[v, i, j], excursion[v, i, j] = \
                    orbit_class.orbit_numbers(p)
                final[v, i, j] = float(orbit_class.end_to_end_ratio(p[-1]))
                code[v, i, j] = orbit_class.classify(ratio[v, i, j], int(changes[v, i, j]),
                                                     excursion[v, i, j])
    dims = ("variant", "aspect_ratio", "stiffness")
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
            "stiffness_unit": ("aspect_ratio", unit, {
                "units": "E / (eta gamma_dot)", "long_name": "96 ar^4 / mu1: the bead chain's "
                "steady threshold, the unit of the stiffness grid of every model"}),
            **shear.reference_variables(refs, "quasi-static elastica onset"),
        },
        coords={
            **shear.model_coords(chain, laws),
            "aspect_ratio": ("aspect_ratio", ars, {"long_name": "aspect ratio N Nr",
                                                   "units": "1"}),
            "stiffness": ("stiffness", rel, {"long_name": "stiffness over 96 ar^4 / mu1",
                                             "units": "1"}),
        },
        attrs=figure_attrs(f"{TITLE} (not in the thesis)", config, SECTIONS,
                           corrected="Radau IIA (fibrepro.rodchain.integrators)",
                           thesis="explicit scheme at rod_chain.dt, halved up to "
                                  f"{run.max_halvings} times on instability",
                           rule="fibrepro.validation.orbit_class"),
    )


def stiffnesses(ds: xr.Dataset) -> np.ndarray:
    """``E / (eta gamma_dot)`` of every run, ``(aspect_ratio, stiffness)``."""
    return ds["stiffness"].values[None, :] * ds["stiffness_unit"].values[:, None]


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """One panel per model: the class of every run over (aspect ratio, stiffness), with
    the references of every drag law."""
    names = fc.variant_names(ds)
    ars = ds["aspect_ratio"].values
    E = stiffnesses(ds)
    marks = ("o", "s", "^", "*")
    with st.rc():
        fig, axes = st.figure(len(names), 1, height=3.6 * len(names))
        for v, variant in enumerate(names):
            ax = axes[v, 0]
            for i, ar in enumerate(ars):
                for k, label in enumerate(orbit_class.CLASSES):
                    hit = ds["orbit_class"].values[v, i] == k
                    ax.scatter(np.full(hit.sum(), ar), E[i][hit], marker=marks[k],
                               color=st.series(k), label=label if i == 0 else None, s=40)
            shear.reference_lines(ax, ds)
            ax.set(xlabel="aspect ratio $a_r$",
                   ylabel=r"$E / \eta\dot\gamma$")
            ax.set_title(f"{variant}: orbit class over one flip", loc="left")
            ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
        st.save(fig, paths)


def _shortening_ratio(ds: xr.Dataset, v: int, c: int) -> tuple[Quantity, int]:
    """Largest ``(1 - R/L)`` of model ``v`` over that of model ``c`` (smallest ``R/L`` over
    the flip) over the runs where both ran and ``c`` leaves the rigid class, and the number
    of runs whose class differs."""
    codes = ds["orbit_class"].values
    both = (codes[v] >= 0) & (codes[c] >= 0)
    bent = both & (codes[c] > 0)
    short = 1.0 - ds["min_end_to_end"].values
    q = (Quantity(float(np.max(short[v][bent] / short[c][bent]))) if bent.any()
         else Quantity(float("nan")))
    return q, int(np.sum(both & (codes[v] != codes[c])))


def measure(ds: xr.Dataset) -> Measured:
    """Per model: the fraction of the runs stiffer than Eq. 3.1's line that are not rigid,
    and how many runs were unstable; for a drag law other than the beads, its largest
    shortening over the bead chain's (corrected variant) and how many classes differ."""
    out: Measured = {}
    stiff_eq = stiffnesses(ds) > ds["eq_3_1"].values[:, None]
    names = fc.variant_names(ds)
    for v, variant in enumerate(names):
        c = ds["orbit_class"].values[v]
        ran = c >= 0
        n = int(np.sum(stiff_eq & ran))
        out[f"{variant}/bent_above_eq_3_1"] = Quantity(
            float(np.sum(stiff_eq & ran & (c != 0)) / n) if n else float("nan"))
        out[f"{variant}/not_run"] = Quantity(float(np.sum(~ran)))
        if ", " in variant and "corrected" in names:
            q, changed = _shortening_ratio(ds, v, names.index("corrected"))
            out[f"{variant}/shortening_over_beads"] = q
            out[f"{variant}/classes_changed"] = Quantity(float(changed))
    out["runs"] = Quantity(float(ds.sizes["aspect_ratio"] * ds.sizes["stiffness"]))
    return out


#: the claim on the drag law's effect, and its criterion
BENDS_LESS = ("Validation: with slender-body drag a chain bends less over a flip than with "
              "the bead drag at the same stiffness and aspect ratio")
BENDS_LESS_CRITERION = ("largest shortening 1 - R/L over the bead chain's, over the runs where "
                        "the bead chain is not rigid, below 1")


def judge(m: Measured) -> list[Finding]:
    """Per model: no chain stiffer than Eq. 3.1's line leaves the rigid class; another drag
    law bends the chain less than the beads at the same stiffness and aspect ratio."""
    out: list[Finding] = []
    for variant, q in fc.by_variant(m).items():
        out.append(Finding(
            claim="Sec. 3.2: a fibre below the critical buckle aspect ratio (Eq. 3.1) keeps a "
                  "rigid orbit over a flip",
            variant=variant, verdict=fc.below(q["bent_above_eq_3_1"], NONE),
            estimate=q["bent_above_eq_3_1"],
            criterion="fraction of the runs stiffer than Eq. 3.1's line that are not rigid "
                      "(R/L falls by 1e-3 or more): zero",
            measured=f"{q['not_run'].value:.0f} runs unstable, not classed"))
        if "shortening_over_beads" in q:
            short, changed = q["shortening_over_beads"], q["classes_changed"].value
            out.append(Finding(claim=BENDS_LESS, variant=variant, estimate=short,
                               verdict=fc.below(short, 1.0), criterion=BENDS_LESS_CRITERION,
                               measured=f"orbit class changed in {changed:.0f} of "
                                        f"{m['runs'].value:.0f} runs"))
    return out


def class_table(ds: xr.Dataset) -> str:
    """Markdown: how many runs of each model fall in each class, and the runs whose class
    the drag law changes (for the page)."""
    names = fc.variant_names(ds)
    codes = ds["orbit_class"].values
    head = "| model | " + " | ".join(orbit_class.CLASSES) + " | not run |"
    rows = [head, "|" + "---|" * (len(orbit_class.CLASSES) + 2)]
    for v, name in enumerate(names):
        counts = [int(np.sum(codes[v] == k)) for k in range(len(orbit_class.CLASSES))]
        rows.append(f"| {name} | " + " | ".join(map(str, counts))
                    + f" | {int(np.sum(codes[v] < 0))} |")
    out = "\n".join(rows) + "\n"
    if "corrected" not in names:
        return out
    c = names.index("corrected")
    E = stiffnesses(ds)
    for v, name in enumerate(names):
        if ", " not in name:
            continue
        moved = [f"$a_r = {ds['aspect_ratio'].values[i]}$, $E/\\eta\\dot\\gamma = "
                 f"{E[i, j]:.3g}$: {orbit_class.CLASSES[codes[c, i, j]]} to "
                 f"{orbit_class.CLASSES[codes[v, i, j]]}"
                 for i, j in zip(*np.nonzero((codes[v] != codes[c]) & (codes[v] >= 0)
                                             & (codes[c] >= 0)), strict=True)]
        out += (f"\nRuns whose class changes from the corrected bead chain to {name}: "
                + ("; ".join(moved) if moved else "none") + ".\n")
    return out


#: markdown the book includes as ``_generated/fig_validation_orbits_<key>.md``
SNIPPETS = {"classes": class_table}
