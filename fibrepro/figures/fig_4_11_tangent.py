"""Fig. 4.11 with the waviness measured on the fibres' own shape, not on a sine fit.

Fig. 4.11's wavy lamina takes each fibre's waviness from the full-wave sine fit of Eqs.
4.1-4.4 and puts it into the closed forms of Eq. 4.9. A sine of one wavelength over the
end-to-end length is odd about the midpoint, so a C-shaped bow (the commonest shape of a
fibre bending in shear) has almost no component along it. Here the same fibres' wavy
lamina comes from Hsiao-Daniel's integrals of Eq. 4.8 measured on the rod tangents
(:mod:`fibrepro.tangent_waviness`), the rest of Fig. 4.11 unchanged
(:func:`fibrepro.figures.fig_4_11.part_dataset`, every ensemble case). The artifact holds
both wavy-fibre results and the jackknife standard error of their difference (the same
fibres and groups).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.common as fc
import fibrepro.figures.fig_4_11 as fig_4_11
import fibrepro.figures.style as st
from fibrepro.ensemble.statistics import CONSTANTS, jackknife_se, part_stiffness
from fibrepro.figures.common import Finding, Measured, Quantity, Z, materials

NAME = "fig_4_11_tangent"
SECTIONS = fig_4_11.SECTIONS
TITLE = "stiffness of the processed part, waviness from the rod tangents"
#: the sine fit "captures" the waviness where the wavy moduli of the two measures differ
#: by less than this fraction of the straight-wavy gap of the sine model, at every
#: frame. Chosen: a tenth of the effect Fig. 4.11 is about, so that the choice of
#: waviness measure changes none of its readings (which model predicts more, and by how
#: much to a tenth)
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
    """Fig. 4.11's layout (every case) with the tangent-measured wavy lamina, plus the sine
    model's wavy constants and the jackknife error of tangent minus sine."""
    out = fig_4_11.part_dataset(config, ensembles, "tangent")
    part = config["processed_part"]
    mat = materials(config)
    variants = fc.variants(config)
    shape = (out.sizes["case"], len(variants), out.sizes["time"])
    sine = {c: np.empty(shape) for c in CONSTANTS}
    se = {c: np.empty(shape) for c in CONSTANTS}
    for k, case in enumerate(map(str, out.case.values)):
        for i, v in enumerate(variants):
            ds = ensembles[(v, case)]
            groups = _groups(ds, int(part["jackknife_groups"]))
            res = {how: part_stiffness(ds, mat, float(part["aspect_ratio"]), groups, how)
                   for how in ("sine", "tangent")}
            for c in CONSTANTS:
                scale = 1.0 / mat["Em"] if c != "nu12" else 1.0
                sine[c][k, i] = res["sine"]["wavy"][0][c] * scale
                se[c][k, i] = jackknife_se(res["tangent"]["wavy_leave_out"][c]
                                           - res["sine"]["wavy_leave_out"][c]) * scale
    dims = ("case", "variant", "time")
    for c in CONSTANTS:
        label = f"{c} / Em" if c != "nu12" else c
        out[f"{c}_wavy_sine"] = (dims, sine[c], {
            "long_name": f"{label} of the wavy-fibre part, waviness from the sine fit "
                         "(Fig. 4.11)", "units": "1"})
        out[f"{c}_tangent_minus_sine_se"] = (dims, se[c], {
            "long_name": f"jackknife standard error of {c} (tangent) - {c} (sine)",
            "units": "1"})
    out.attrs.update(figure=NAME, title=TITLE)
    return out


def measure(ds: xr.Dataset) -> Measured:
    """Fig. 4.11's numbers on the tangent-measured lamina (``fig_4_11.measure``), and per
    case, variant and modulus the tangent - sine difference at its two worst frames (where
    ``|difference| + Z SE`` and where ``|difference| - Z SE`` is largest) and the largest
    straight - wavy gap of the sine model."""
    out = fig_4_11.measure(ds)
    for case in map(str, ds.case.values):
        for v in fc.variant_names(ds):
            d = ds.sel(case=case, variant=v)
            for c in ("E11", "E22"):
                diff = np.abs(d[c].sel(model="wavy").values - d[f"{c}_wavy_sine"].values)
                se = d[f"{c}_tangent_minus_sine_se"].values
                gap = d[c].sel(model="straight").values - d[f"{c}_wavy_sine"].values
                key = f"{v}/{case}_{c}"
                hi, lo = int(np.argmax(diff + Z * se)), int(np.argmax(diff - Z * se))
                out[f"{key}_worst_upper"] = Quantity(float(diff[hi]), float(se[hi]))
                out[f"{key}_worst_lower"] = Quantity(float(diff[lo]), float(se[lo]))
                out[f"{key}_sine_gap"] = Quantity(float(np.max(np.abs(gap))))
    return out


def captures(upper: Quantity, lower: Quantity, limit: float) -> fc.Verdict:
    """``holds`` when even the worst frame's interval lies below ``limit``, ``does not
    hold`` when some frame's lies above it, else (or without a limit) ``undecided``."""
    if not limit > 0:
        return "undecided"
    if fc.below(upper, limit) == "holds":
        return "holds"
    if fc.above(lower, limit) == "holds":
        return "does not hold"
    return "undecided"


def judge(m: Measured) -> list[Finding]:
    """Fig. 4.11's claims judged with the tangent-measured lamina, and whether the sine
    fit's waviness gives the same wavy moduli."""
    out = [replace(f, claim=f"{f.claim} [wavy lamina from the rod tangents, not the sine "
                            "fit]") for f in fig_4_11.judge(m)]
    cases = {k.removeprefix("stiffness_"): q.value for k, q in m.items()
             if k.startswith("stiffness_")}
    for case, E in cases.items():
        for v, q in fc.by_variant(m).items():
            verdicts, parts = [], []
            for c in ("E11", "E22"):
                gap = q[f"{case}_{c}_sine_gap"].value
                upper, lower = q[f"{case}_{c}_worst_upper"], q[f"{case}_{c}_worst_lower"]
                verdicts.append(captures(upper, lower, CAPTURES * gap))
                parts.append(f"{c}: largest |tangent - sine| {upper.value:.3g} +- "
                             f"{Z * upper.se:.2g}, largest straight - wavy gap {gap:.3g}")
            out.append(Finding(
                claim=("The sine fit of Eqs. 4.1-4.4 measures the waviness that matters for "
                       "the part's stiffness (the assumption behind Fig. 4.11) "
                       f"[ensemble E/(eta gamma_dot) = {E:g}]."),
                variant=v, verdict=fc.all_of(*verdicts),
                estimate=q[f"{case}_E11_worst_upper"],
                criterion=(f"|wavy (tangents) - wavy (sine fit)| +- {Z:g} jackknife SE of the "
                           f"difference against {CAPTURES:g} x the largest straight - wavy gap "
                           "of the sine model, E11 and E22: below it at every frame (holds), "
                           "above it at some frame (does not hold)"),
                measured="; ".join(parts),
                converged=fc.converged(v, m[f"bent_{case}"].value)))
    return out


def _shown_case(ds: xr.Dataset) -> str:
    """The case the figure draws: the processed part's stiffness (as Fig. 4.11)."""
    return str(ds.case.values[int(np.argmin(np.abs(ds.stiffness.values
                                                    - ds.attrs["stiffness"])))])


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """E11 and E22 against cure time: straight, wavy (sine fit), wavy (rod tangents)."""
    t = ds.time.values
    shown = _shown_case(ds)
    with st.rc():
        fig, axes = st.figure(2, ds.sizes["variant"], height=5.0, sharex=True)
        for j, v in enumerate(ds.variant.values):
            d = ds.sel(case=shown, variant=v)
            ls = st.variant(str(v))["ls"]
            for i, c in enumerate(("E11", "E22")):
                ax = axes[i, j]
                ax.plot(t, d[c].sel(model="straight"), color=st.series(0), ls=ls, lw=1.1,
                        label=fig_4_11.MODEL["straight"])
                ax.plot(t, d[f"{c}_wavy_sine"], color=st.series(1), ls=ls, lw=1.1,
                        label="Hsiao-Daniel, $A/L$ of the sine fit (Fig. 4.11)")
                ax.plot(t, d[c].sel(model="wavy"), color=st.series(2), ls=ls, lw=1.1,
                        label="Hsiao-Daniel, integrals of the rod tangents")
                ax.set_ylabel(st.label(f"{c[0]}_{{{c[1:]}}}/E_m"))
                ax.set_title(f"{v} variant")
        for ax in axes[-1]:
            ax.set_xlabel(r"cure time $t\,\dot\gamma$")
        st.legend_below(fig, ncol=2)
        fig.suptitle(f"{TITLE} ({st.stiffness_label(ds.attrs['stiffness'])})")
        st.save(fig, paths)
