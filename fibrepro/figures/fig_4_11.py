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

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.design import case_id, cases
from fibrepro.ensemble.statistics import (
    CONSTANTS,
    orientation_moments,
    part_stiffness,
    waviness_mean,
)
from fibrepro.figures.common import Finding, Measured, Quantity, materials

NAME = "fig_4_11"
SECTIONS = ("materials", "rod_chain", "ensembles", "processed_part")
TITLE = "stiffness of the processed part, straight against wavy fibres"

#: "follows": Pearson correlation over the frames above this. Chosen: r = 0.9 means the
#: waviness accounts for r^2 = 81 % of the variance of the other curve over time, so
#: that the two move together rather than merely trend the same way
FOLLOWS = 0.9
#: "over-predicts": of the frames where straight - wavy differs from 0 by more than
#: SIGNIFICANT jackknife SE of the difference, at least MOSTLY of them positive; "the
#: more so": correlation of the difference with the mean waviness above FOLLOWS. Three
#: SE make a frame's sign significant at a two-sided normal probability of 0.3 %, so
#: that over a few hundred frames noise alone marks about one; nine in ten tolerates
#: that one and the frames at a sign change while still reading a systematic sign
SIGNIFICANT, MOSTLY = 3.0, 0.9
#: "slightly": the largest relative straight-wavy difference in nu12 below this fraction
#: of that in E11. The thesis gives no number; nu12 is read against E11, the constant
#: waviness changes most, and below a fifth E11's effect is at least five times nu12's
#: (a stated choice)
SLIGHTLY = 0.2
MODEL = {"straight": "Tandon-Weng (straight fibres)", "wavy": "Hsiao-Daniel (wavy fibres)"}


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    """Every configured ensemble: the figure is the ``processed_part.stiffness`` one, the
    claims are judged on each."""
    return ec.needed(config, [c.stiffness for c in cases(config)])


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    """The part's constants for every ensemble case (dimension ``case``), the wavy lamina
    at the sine fit's waviness."""
    return part_dataset(config, ensembles, "sine")


def part_dataset(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset],
                 wavy_from: str) -> xr.Dataset:
    """This figure's artifact with the wavy lamina's waviness from ``wavy_from``
    (``"sine"``: Eq. 4.9 at the sine fit's A/L; ``"tangent"``: Eq. 4.8 with the integrals
    of the rod tangents, :func:`fibrepro.ensemble.statistics.part_stiffness`)."""
    labels = [c.name for c in cases(config)]
    out = xr.concat([_part(config, ensembles, case, wavy_from) for case in labels], dim="case",
                    data_vars="all", coords="minimal", compat="override", join="override")
    out = out.assign_coords(
        case=("case", labels, {"long_name": "ensemble case (stiffness label)", "units": "1"}),
        stiffness=("case", [c.stiffness for c in cases(config)],
                   {"long_name": "E / (eta gamma_dot) of the ensemble", "units": "1"}))
    part = config["processed_part"]
    out.attrs.update(ec.figure_attrs(TITLE, config, SECTIONS, ensembles,
                                   standard_errors="delete-one-group jackknife"),
                     figure=NAME, stiffness=float(part["stiffness"]),
                     aspect_ratio=float(part["aspect_ratio"]), wavy_from=wavy_from)
    return out


def _part(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset],
          case: str, wavy_from: str) -> xr.Dataset:
    """The part cured from the ensembles of ``case`` (every variant), without provenance."""
    part = config["processed_part"]
    variants = fc.variants(config)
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
        res = part_stiffness(ds, mat, float(part["aspect_ratio"]), groups, wavy_from)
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
    return xr.Dataset(data, coords={
        "variant": ("variant", variants, fc.VARIANT),
        "model": ("model", list(MODEL), {"long_name": "lamina model: " + "; ".join(
            f"{k}: {v}" for k, v in MODEL.items()), "units": "1"}),
        "time": ("time", t, {"long_name": "time at which the part is cured",
                             "units": "1/gamma_dot (flow-time units)"})})


def _corr(x: np.ndarray, y: np.ndarray) -> float:
    if np.std(x) == 0 or np.std(y) == 0:
        return float("nan")
    return float(np.corrcoef(x, y)[0, 1])


def _figure_case(ds: xr.Dataset) -> int:
    """Index in :func:`_cases` of the thesis's figure, ``processed_part.stiffness``."""
    labels = [label for label, _ in _cases(ds)]
    return labels.index(case_id(float(ds.attrs["stiffness"])))


def _cases(ds: xr.Dataset) -> list[tuple[str, xr.Dataset]]:
    """``(case label, artifact of that case)``; one case without a ``case`` dimension."""
    if "case" in ds.dims:
        return [(str(c), ds.sel(case=c)) for c in ds.case.values]
    return [(case_id(float(ds.attrs["stiffness"])), ds)]


def measure(ds: xr.Dataset) -> Measured:
    """Per case and variant: the correlations of E11 with a11 and E22 with a22
    (straight fibres); for E11 and E22 the frames where straight - wavy is significantly
    positive or negative and the positive share of them; the correlation of the E11
    difference with the mean A/L; the largest relative differences of E11, E22, nu12."""
    out: Measured = {}
    for case, c in _cases(ds):
        E = float(c.stiffness) if "stiffness" in c.coords else float(ds.attrs["stiffness"])
        out[f"stiffness_{case}"] = Quantity(E)
        out[f"bent_{case}"] = Quantity(ec.bends(ds, E))
        for v in fc.variant_names(ds):
            d = c.sel(variant=v)
            w = d.mean_A_over_L.values
            key = f"{v}/{case}"
            for k in ("11", "22"):
                straight = d[f"E{k}"].sel(model="straight").values
                diff = straight - d[f"E{k}"].sel(model="wavy").values
                se = d[f"E{k}_difference_se"].values
                up = int(np.sum(diff > SIGNIFICANT * se))
                down = int(np.sum(diff < -SIGNIFICANT * se))
                out[f"{key}_corr_E{k}_a{k}"] = Quantity(_corr(straight, d[f"a{k}"].values))
                out[f"{key}_E{k}_up"] = Quantity(float(up))
                out[f"{key}_E{k}_down"] = Quantity(float(down))
                out[f"{key}_E{k}_share_up"] = Quantity(up / (up + down) if up + down
                                                       else np.nan)
                out[f"{key}_E{k}_largest_relative"] = Quantity(float(np.max(
                    np.abs(diff) / straight)))
                if k == "11":
                    out[f"{key}_corr_E11_gap_waviness"] = Quantity(_corr(diff, w))
            nu = d.nu12.values
            out[f"{key}_nu12_largest_relative"] = Quantity(float(np.max(np.abs(nu[0] - nu[1])
                                                                        / nu[0])))
            out[f"{key}_frames"] = Quantity(float(w.size))
    return out


def judge(m: Measured) -> list[Finding]:
    """The thesis's four statements about Fig. 4.11, per case and variant."""
    cases = {k.removeprefix("stiffness_"): q.value for k, q in m.items()
             if k.startswith("stiffness_")}
    out = []
    for case, E in cases.items():
        at = f" [ensemble E/(eta gamma_dot) = {E:g}]" if len(cases) > 1 else ""
        for v, q in fc.by_variant(m).items():
            g = {k.removeprefix(f"{case}_"): x for k, x in q.items()
                 if k.startswith(f"{case}_")}
            ok = fc.converged(v, m[f"bent_{case}"].value)
            follows = fc.smallest((g["corr_E11_a11"], g["corr_E22_a22"]))

            def over(k: str, g: dict[str, Quantity] = g) -> tuple[fc.Verdict, str]:
                up, down = g[f"E{k}_up"].value, g[f"E{k}_down"].value
                return (fc.all_of(fc.above(g[f"E{k}_share_up"], MOSTLY),
                                  fc.above(Quantity(up), 0.5)),
                        f"significant at {up + down:.0f} of {g['frames'].value:.0f} frames: "
                        f"positive at {up:.0f}, negative at {down:.0f}")

            slight = Quantity(g["nu12_largest_relative"].value
                              / g["E11_largest_relative"].value)
            over11, over22 = over("11"), over("22")
            out += [
                Finding(claim="E11 of the cured part follows a11 and E22 follows a22 "
                              f"(Sec. 4.4.3){at}.",
                        variant=v, verdict=fc.above(follows, FOLLOWS), estimate=follows,
                        criterion=f"the smaller Pearson correlation over the frames "
                                  f"(straight fibres) above {FOLLOWS:g}",
                        measured=f"E11-a11 {g['corr_E11_a11'].value:.3f}, E22-a22 "
                                 f"{g['corr_E22_a22'].value:.3f}", converged=ok),
                Finding(claim="Ignoring the waviness (straight fibres) over-predicts E11 "
                              f"(Sec. 4.4.3){at}.",
                        variant=v, verdict=over11[0], estimate=g["E11_share_up"],
                        criterion=f"of the frames where straight - wavy differs from 0 by "
                                  f"more than {SIGNIFICANT:g} jackknife SE of the "
                                  f"difference, the positive share above {MOSTLY:.0%}",
                        measured=over11[1], converged=ok),
                Finding(claim="The over-prediction of E11 is largest where the mean "
                              f"waviness (Fig. 4.12) is large (Sec. 4.4.3){at}.",
                        variant=v, verdict=fc.above(g["corr_E11_gap_waviness"], FOLLOWS),
                        estimate=g["corr_E11_gap_waviness"],
                        criterion=f"Pearson correlation of the difference with the mean "
                                  f"A/L over the frames above {FOLLOWS:g}", converged=ok),
                Finding(claim=f"Ignoring the waviness over-predicts E22 as well "
                              f"(Sec. 4.4.3){at}.",
                        variant=v, verdict=over22[0], estimate=g["E22_share_up"],
                        criterion="as for E11", measured=over22[1], converged=ok),
                Finding(claim=f"nu12 is only slightly affected by the waviness "
                              f"(Sec. 4.4.3){at}.",
                        variant=v, verdict=fc.below(slight, SLIGHTLY), estimate=slight,
                        criterion=f"largest relative straight - wavy difference in nu12 "
                                  f"over that in E11 below {SLIGHTLY:g}",
                        measured=f"nu12 {g['nu12_largest_relative'].value:.2%}, E11 "
                                 f"{g['E11_largest_relative'].value:.2%}, E22 "
                                 f"{g['E22_largest_relative'].value:.2%}", converged=ok)]
    return out


def replication(ds: xr.Dataset) -> str:
    """The page's summary of the thesis's figure case, every number from :func:`measure`
    and the artifact."""
    label, c = _cases(ds)[_figure_case(ds)]
    m = measure(ds)
    names = fc.variant_names(ds)

    def each(text: Any) -> str:
        return "; ".join(f"{text(v)} ({v} variant)" for v in names)

    def q(v: str, key: str) -> float:
        return m[f"{v}/{label}_{key}"].value

    def at_peak(v: str) -> str:
        d = c.sel(variant=v)
        k = int(np.argmax(d.mean_A_over_L.values))
        gap = float(d.E11.sel(model="straight")[k] - d.E11.sel(model="wavy")[k])
        return f"mean A/L {float(d.mean_A_over_L[k]):.2f}, straight - wavy E11 {gap:+.2f} Em"

    return (
        "Where straight minus wavy differs significantly from zero, it is positive at "
        + each(lambda v: f"{q(v, 'E11_up'):.0f} of {q(v, 'E11_up') + q(v, 'E11_down'):.0f} "
                         "frames for E11")
        + "; and for E22 at "
        + each(lambda v: f"{q(v, 'E22_up'):.0f} of {q(v, 'E22_up') + q(v, 'E22_down'):.0f}")
        + ". Where the mean waviness peaks: " + each(at_peak)
        + ". Correlation of the E11 gap with the mean waviness: "
        + each(lambda v: f"{q(v, 'corr_E11_gap_waviness'):.2f}")
        + ". Largest relative change of nu12 by the waviness: "
        + each(lambda v: f"{q(v, 'nu12_largest_relative'):.0%}") + ".\n")


#: book snippets made from the artifact: ``_generated/fig_4_11_<key>.md``
SNIPPETS = {"replication": replication}


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """The thesis's figure: the ``processed_part.stiffness`` ensemble's part; a row per
    constant, a column per model, the variants in their colour and line style."""
    ds = _cases(ds)[_figure_case(ds)][1]
    t = ds.time.values
    labels = {"E11": r"$E_{11}/E_m$", "E22": r"$E_{22}/E_m$", "nu12": r"$\nu_{12}$"}
    models = ("straight", "wavy")
    with st.rc():
        fig, axes = st.figure(len(CONSTANTS), len(models), height=2.0 * len(CONSTANTS) + 1.0,
                              sharex=True, sharey="row")
        for i, c in enumerate(CONSTANTS):
            for j, model in enumerate(models):
                ax = axes[i, j]
                for v in ds.variant.values:
                    st.variant_band(ax, t, ds[c].sel(variant=v, model=model).values,
                                    ds[f"{c}_se"].sel(variant=v, model=model).values,
                                    str(v), label=f"{v} variant")
                if i == 0:
                    ax.set_title(MODEL[model])
            axes[i, 0].set_ylabel(labels[c])
        for ax in axes[-1]:
            ax.set_xlabel(r"cure time $t\,\dot\gamma$")
        st.legend_below(fig, ncol=2)
        fig.suptitle(f"part cured at time $t$: {st.stiffness_label(ds.attrs['stiffness'])}, "
                     f"$a_r = {ds.attrs['aspect_ratio']:g}$ (bands $\\pm 2$ SE)")
        st.save(fig, paths)
