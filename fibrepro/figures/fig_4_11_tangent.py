"""Fig. 4.11 with the waviness measured on the fibres' own shape, not on a sine fit.

Fig. 4.11's wavy lamina takes each fibre's waviness from the full-wave sine fit of Eqs.
4.1-4.4 and puts it into the closed forms of Eq. 4.9. A sine of one wavelength over the
end-to-end length is odd about the midpoint, so a C-shaped bow (the commonest shape of a
fibre bending in shear) has almost no component along it. Here the same fibres' wavy
lamina comes from Hsiao-Daniel's integrals of Eq. 4.8 measured on the rod tangents
(:mod:`fibrepro.tangent_waviness`), the rest of Fig. 4.11 unchanged
(:func:`fibrepro.figures.fig_4_11.part_dataset`). The artifact holds both wavy-fibre
results and the jackknife standard error of their difference (the same fibres and groups).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.fig_4_11 as fig_4_11
import fibrepro.figures.single_fibre as sf
from fibrepro.ensemble.design import case_id
from fibrepro.ensemble.statistics import CONSTANTS, jackknife_se, part_stiffness
from fibrepro.figures.common import Finding, Verdict, materials, save
from fibrepro.figures.interval_verdicts import combine

NAME = "fig_4_11_tangent"
SECTIONS = fig_4_11.SECTIONS
TITLE = "stiffness of the processed part, waviness from the rod tangents"
#: confidence multiplier of the intervals (about 95 %)
Z = 2.0
#: the sine fit "captures" the waviness where the wavy moduli of the two measures differ
#: by less than this fraction of the straight-wavy gap of the sine model, at every frame
CAPTURES = 0.1


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return fig_4_11.ensembles_needed(config)


def _groups(ds: xr.Dataset, wanted: int) -> int:
    units = ds.sizes["fibre"] // (2 if ds.attrs["paired"] else 1)
    while units % wanted:  # as Fig. 4.11: a subsample may not divide
        wanted -= 1
    return wanted


def compute(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset]
            ) -> xr.Dataset:
    """Fig. 4.11's layout with the tangent-measured wavy lamina, plus the sine model's
    wavy constants and the jackknife error of tangent minus sine."""
    out = fig_4_11.part_dataset(config, ensembles, "tangent")
    part = config["processed_part"]
    mat = materials(config)
    case = case_id(float(part["stiffness"]))
    variants = sf.variants(config)
    sine = {c: np.empty((len(variants), out.sizes["time"])) for c in CONSTANTS}
    se = {c: np.empty_like(sine[c]) for c in CONSTANTS}
    for i, v in enumerate(variants):
        ds = ensembles[(v, case)]
        groups = _groups(ds, int(part["jackknife_groups"]))
        res = {how: part_stiffness(ds, mat, float(part["aspect_ratio"]), groups, how)
               for how in ("sine", "tangent")}
        for c in CONSTANTS:
            scale = 1.0 / mat["Em"] if c != "nu12" else 1.0
            sine[c][i] = res["sine"]["wavy"][0][c] * scale
            se[c][i] = jackknife_se(res["tangent"]["wavy_leave_out"][c]
                                    - res["sine"]["wavy_leave_out"][c]) * scale
    for c in CONSTANTS:
        label = f"{c} / Em" if c != "nu12" else c
        out[f"{c}_wavy_sine"] = (("variant", "time"), sine[c], {
            "long_name": f"{label} of the wavy-fibre part, waviness from the sine fit "
                         "(Fig. 4.11)", "units": "1"})
        out[f"{c}_tangent_minus_sine_se"] = (("variant", "time"), se[c], {
            "long_name": f"jackknife standard error of {c} (tangent) - {c} (sine)",
            "units": "1"})
    out.attrs.update(figure=NAME, title=TITLE)
    return out


def judge(diff: np.ndarray, err: np.ndarray, limit: float) -> Verdict:
    """``holds`` if ``diff + err < limit`` at every frame, ``does not hold`` if
    ``diff - err > limit`` at some frame, else (or without a limit) ``undecided``."""
    if not (limit > 0 and np.all(np.isfinite(diff)) and np.all(np.isfinite(err))):
        return "undecided"
    if np.all(diff + err < limit):
        return "holds"
    if np.any(diff - err > limit):
        return "does not hold"
    return "undecided"


def findings(ds: xr.Dataset) -> list[Finding]:
    """Fig. 4.11's claims judged with the tangent-measured lamina, and whether the sine
    fit's waviness gives the same wavy moduli."""
    rejudged = [replace(f, claim=f"{f.claim} [wavy lamina from the rod tangents, not the "
                                 "sine fit]") for f in fig_4_11.findings(ds)]
    text, holds = {}, {}
    for v in map(str, ds.variant.values):
        d = ds.sel(variant=v)
        parts, verdicts = [], []
        for c in ("E11", "E22"):
            diff = d[c].sel(model="wavy").values - d[f"{c}_wavy_sine"].values
            gap = d[c].sel(model="straight").values - d[f"{c}_wavy_sine"].values
            errs = Z * d[f"{c}_tangent_minus_sine_se"].values
            scale = float(np.max(np.abs(gap)))
            k = int(np.argmax(np.abs(diff)))
            err = float(errs[k])
            verdicts.append(judge(np.abs(diff), errs, CAPTURES * scale))
            parts.append(f"{c}: largest tangent - sine difference {diff[k]:+.3g} +- {err:.2g} "
                         f"at t = {float(d.time[k]):g}, against a largest straight - wavy "
                         f"gap (sine) of {scale:.3g}")
        text[v] = "; ".join(parts)
        holds[v] = ("holds" if all(x == "holds" for x in verdicts) else
                    "does not hold" if "does not hold" in verdicts else "undecided")
    rejudged.append(Finding(
        claim=("The sine fit of Eqs. 4.1-4.4 measures the waviness that matters for the "
               "part's stiffness (the assumption behind Fig. 4.11)."),
        measured=sf.per_variant(text) + ".",
        criterion=(f"|wavy (tangents) - wavy (sine fit)| +- {Z:g} jackknife SE of the "
                   f"difference against {CAPTURES:g} x the largest straight - wavy gap of the "
                   "sine model, for E11 and E22: below it at every frame (holds), above it "
                   "at some frame (does not hold), else undecided"),
        verdict=combine(holds)))
    return rejudged


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """E11 and E22 against cure time: straight, wavy (sine fit), wavy (rod tangents)."""
    import matplotlib.pyplot as plt

    t = ds.time.values
    fig, axes = plt.subplots(2, ds.sizes["variant"], figsize=(5.5 * ds.sizes["variant"], 5.2),
                             sharex=True, squeeze=False)
    for j, v in enumerate(ds.variant.values):
        d = ds.sel(variant=v)
        for i, c in enumerate(("E11", "E22")):
            ax = axes[i, j]
            ax.plot(t, d[c].sel(model="straight"), color="C0", lw=1.1,
                    label=fig_4_11.MODEL["straight"])
            ax.plot(t, d[f"{c}_wavy_sine"], color="C1", ls="--", lw=1.1,
                    label="Hsiao-Daniel, A/L of the sine fit (Fig. 4.11)")
            ax.plot(t, d[c].sel(model="wavy"), color="C3", lw=1.1,
                    label="Hsiao-Daniel, integrals of the rod tangents")
            ax.set_ylabel(f"{c} / Em")
            ax.set_title(f"{v} variant", fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("cure time [1/gamma_dot]")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(f"{TITLE} (E/(eta gamma_dot) = {ds.attrs['stiffness']:g})", fontsize=10)
    fig.tight_layout()
    save(fig, paths)
    plt.close(fig)
