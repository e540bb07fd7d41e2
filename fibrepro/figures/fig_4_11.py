"""Thesis Fig. 4.11: stiffness of the part cured at each moment, straight against wavy fibres.

Each fibre of one ensemble (``processed_part.stiffness``) stands for an aggregate: a
unidirectional lamina of aspect ratio ``processed_part.aspect_ratio`` (Tandon-Weng,
Eqs. 2.106-2.117), straight, or wavy with the fibre's own ``A/L`` (Hsiao-Daniel,
Eqs. 4.8-4.10), turned to the fibre's end-to-end direction and plane of the wave
(``Q(theta, phi, beta)``, Eq. 4.7). The part cured at time ``t`` has the sample-mean
stiffness of Eq. 4.12 (reset at every frame, unlike the listing's accumulator, errata)
and the engineering constants ``E11, E22, nu12`` of its compliance (Eq. 4.14). Standard
errors: delete-one-group jackknife (:mod:`fibrepro.ensemble.statistics`).

The thesis (Sec. 4.4.3) says

* ``E11`` follows ``a11`` (Fig. 4.10) and ``E22`` follows ``a22``;
* the straight-fibre model over-predicts ``E11``, the more so the larger the mean
  waviness (Fig. 4.12);
* it over-predicts ``E22`` as well;
* ``nu12`` is only slightly affected by the waviness.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.single_fibre as sf
from fibrepro.ensemble.design import case_id
from fibrepro.ensemble.statistics import (
    CONSTANTS,
    orientation_moments,
    part_stiffness,
    waviness_mean,
)
from fibrepro.figures.common import Finding, materials, save
from fibrepro.provenance import provenance_attrs

NAME = "fig_4_11"
SECTIONS = ("materials", "rod_chain", "ensembles", "processed_part")
TITLE = "stiffness of the processed part, straight against wavy fibres"

#: "follows": Pearson correlation over the frames above this
FOLLOWS = 0.9
#: "over-predicts": of the frames where straight - wavy differs from 0 by more than
#: SIGNIFICANT jackknife SE of the difference, at least MOSTLY of them positive; "the more
#: so": correlation of the difference with the mean waviness above FOLLOWS
SIGNIFICANT, MOSTLY = 3.0, 0.9
#: "slightly": the largest relative straight-wavy difference in nu12 below this fraction
#: of that in E11
SLIGHTLY = 0.2
MODEL = {"straight": "Tandon-Weng (straight fibres)", "wavy": "Hsiao-Daniel (wavy fibres)"}


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(config["processed_part"]["stiffness"])])


def compute(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset]
            ) -> xr.Dataset:
    part = config["processed_part"]
    case = case_id(float(part["stiffness"]))
    variants = sf.variants(config)
    mat = materials(config)
    t = ensembles[(variants[0], case)].time.values
    shape = (len(variants), len(MODEL), t.size)
    values = {c: np.empty(shape) for c in CONSTANTS}
    errors = {c: np.empty(shape) for c in CONSTANTS}
    diff_se = {c: np.empty((len(variants), t.size)) for c in CONSTANTS}
    a11, a22, wav, wav_se = (np.empty((len(variants), t.size)) for _ in range(4))
    gap = np.empty(len(variants))
    n_fib = np.empty(len(variants), dtype=np.int64)
    for i, v in enumerate(variants):
        ds = ensembles[(v, case)]
        n_fib[i] = ds.sizes["fibre"]
        groups = int(part["jackknife_groups"])
        units = ds.sizes["fibre"] // (2 if ds.attrs["paired"] else 1)
        while units % groups:  # a thesis-variant subsample may not divide: fewer groups
            groups -= 1
        res = part_stiffness(ds, mat, float(part["aspect_ratio"]), groups)
        for j, model in enumerate(MODEL):
            for c in CONSTANTS:
                values[c][i, j] = res[model][0][c] / (mat["Em"] if c != "nu12" else 1.0)
                errors[c][i, j] = res[model][1][c] / (mat["Em"] if c != "nu12" else 1.0)
        for c in CONSTANTS:
            diff_se[c][i] = res["difference_se"][c] / (mat["Em"] if c != "nu12" else 1.0)
        m = orientation_moments(ds)
        a11[i], a22[i] = m["a2"][:, 0, 0], m["a2"][:, 1, 1]
        wav[i], wav_se[i] = waviness_mean(ds)
        gap[i] = res["advani_tucker_gap"]
    dims = ("variant", "model", "time")
    data: dict[str, Any] = {}
    for c in CONSTANTS:
        label = f"{c} / Em" if c != "nu12" else c
        data[c] = (dims, values[c], {"long_name": f"{label} of the cured part", "units": "1"})
        data[f"{c}_se"] = (dims, errors[c], {"long_name": f"jackknife standard error of {c}",
                                             "units": "1"})
        data[f"{c}_difference_se"] = (("variant", "time"), diff_se[c], {
            "long_name": f"jackknife standard error of {c} (straight) - {c} (wavy)",
            "units": "1"})
    data.update(
        a11=(("variant", "time"), a11, {"long_name": "orientation tensor a11", "units": "1"}),
        a22=(("variant", "time"), a22, {"long_name": "orientation tensor a22", "units": "1"}),
        mean_A_over_L=(("variant", "time"), wav, {"long_name": "mean waviness A/L",
                                                  "units": "1"}),
        mean_A_over_L_se=(("variant", "time"), wav_se, {
            "long_name": "standard error of the mean waviness", "units": "1"}),
        advani_tucker_gap=("variant", gap, {
            "long_name": "max |m - m_AT| / max |m|: straight-fibre sample mean against Eq. "
                         "2.118 with the same sample's a2, a4", "units": "1"}),
        n_fibres=("variant", n_fib, {"long_name": "fibres averaged", "units": "1"}))
    out = xr.Dataset(data, coords={
        "variant": ("variant", variants, sf.VARIANT),
        "model": ("model", list(MODEL), {"long_name": "lamina model: " + "; ".join(
            f"{k}: {v}" for k, v in MODEL.items()), "units": "1"}),
        "time": ("time", t, {"long_name": "time at which the part is cured",
                             "units": "1/gamma_dot (flow-time units)"})})
    sections = {s: config[s] for s in SECTIONS}
    out.attrs.update(provenance_attrs(sections, **ec.ensemble_settings(ensembles),
                                      standard_errors="delete-one-group jackknife"),
                     figure=NAME, title=TITLE, stiffness=float(part["stiffness"]),
                     aspect_ratio=float(part["aspect_ratio"]))
    return out


def _corr(x: np.ndarray, y: np.ndarray) -> float:
    if np.std(x) == 0 or np.std(y) == 0:
        return float("nan")
    return float(np.corrcoef(x, y)[0, 1])


def findings(ds: xr.Dataset) -> list[Finding]:
    follows, f_text = {}, {}
    over11, o11_text, over22, o22_text = {}, {}, {}, {}
    grows, g_text = {}, {}
    slight, s_text = {}, {}
    for v in ds.variant.values:
        d = ds.sel(variant=v)
        r11 = _corr(d.E11.sel(model="straight").values, d.a11.values)
        r22 = _corr(d.E22.sel(model="straight").values, d.a22.values)
        follows[v] = r11 > FOLLOWS and r22 > FOLLOWS
        f_text[v] = f"correlation E11-a11 {r11:.3f}, E22-a22 {r22:.3f}"
        w = d.mean_A_over_L.values
        k = int(np.argmax(w))
        rel = {}
        for c, holds, text in (("E11", over11, o11_text), ("E22", over22, o22_text)):
            diff = d[c].sel(model="straight").values - d[c].sel(model="wavy").values
            se = d[f"{c}_difference_se"].values
            r = _corr(diff, w)
            up, down = int(np.sum(diff > SIGNIFICANT * se)), int(np.sum(diff < -SIGNIFICANT * se))
            holds[v] = bool(up >= MOSTLY * (up + down) and up > 0)
            text[v] = (f"straight - wavy significant at {up + down} of {diff.size} frames: "
                       f"positive at {up}, negative at {down}")
            if c == "E11":
                grows[v] = r > FOLLOWS
                g_text[v] = (f"correlation of E11 (straight) - E11 (wavy) with the mean A/L "
                             f"{r:.2f}; at the largest mean A/L ({w[k]:.3f}, t = "
                             f"{float(d.time[k]):g}) the difference is {diff[k]:+.3g} +- "
                             f"{se[k]:.2g}")
            rel[c] = float(np.max(np.abs(diff) / d[c].sel(model="straight").values))
        nu = d.nu12.values
        rel_nu = float(np.max(np.abs(nu[0] - nu[1]) / nu[0]))
        slight[v] = rel_nu < SLIGHTLY * rel["E11"]
        s_text[v] = (f"largest relative straight-wavy difference: nu12 {rel_nu:.2%}, E11 "
                     f"{rel['E11']:.2%}, E22 {rel['E22']:.2%}")
    return [
        Finding(claim="E11 of the cured part follows a11 and E22 follows a22 (Sec. 4.4.3).",
                measured=sf.per_variant(f_text),
                criterion=f"Pearson correlation over the frames above {FOLLOWS:g} "
                          "(straight fibres)",
                verdict=sf.over_variants(follows)),
        Finding(claim="Ignoring the waviness (straight fibres) over-predicts E11 "
                      "(Sec. 4.4.3).",
                measured=sf.per_variant(o11_text),
                criterion=f"of the frames where straight - wavy differs from 0 by more than "
                          f"{SIGNIFICANT:g} jackknife SE of the difference, at least "
                          f"{MOSTLY:.0%} positive",
                verdict=sf.over_variants(over11)),
        Finding(claim="The over-prediction of E11 is largest where the mean waviness "
                      "(Fig. 4.12) is large (Sec. 4.4.3).",
                measured=sf.per_variant(g_text),
                criterion=f"Pearson correlation of the difference with the mean A/L over the "
                          f"frames above {FOLLOWS:g}",
                verdict=sf.over_variants(grows)),
        Finding(claim="Ignoring the waviness over-predicts E22 as well (Sec. 4.4.3).",
                measured=sf.per_variant(o22_text),
                criterion="as for E11",
                verdict=sf.over_variants(over22)),
        Finding(claim="nu12 is only slightly affected by the waviness (Sec. 4.4.3).",
                measured=sf.per_variant(s_text),
                criterion=f"largest relative difference in nu12 below {SLIGHTLY:g} x that in "
                          "E11",
                verdict=sf.over_variants(slight)),
    ]


def render(ds: xr.Dataset, paths: list[str]) -> None:
    import matplotlib.pyplot as plt

    t = ds.time.values
    labels = {"E11": "E11 / Em", "E22": "E22 / Em", "nu12": "nu12"}
    fig, axes = plt.subplots(len(CONSTANTS), 1, figsize=(7.5, 2.6 * len(CONSTANTS)),
                             sharex=True)
    for ax, c in zip(axes, CONSTANTS, strict=True):
        for i, v in enumerate(ds.variant.values):
            for model, style in (("straight", "-"), ("wavy", "--")):
                y = ds[c].sel(variant=v, model=model).values
                se = ds[f"{c}_se"].sel(variant=v, model=model).values
                color = f"C{2 * i + (model == 'wavy')}"
                ax.plot(t, y, style, color=color, lw=1.2, label=f"{v}: {MODEL[model]}")
                ax.fill_between(t, y - 2 * se, y + 2 * se, color=color, alpha=0.2, lw=0)
        ax.set_ylabel(labels[c])
    axes[0].set_title(f"part cured at time t: ensemble at E/(eta gamma_dot) = "
                      f"{ds.attrs['stiffness']:g}, ar = {ds.attrs['aspect_ratio']:g} "
                      "(bands +-2 SE)", fontsize=9)
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("cure time [1/gamma_dot]")
    fig.tight_layout()
    save(fig, paths)
    plt.close(fig)
