"""Does the thesis variant's larger step change a verdict? Its ensembles again at dt = 1e-3.

The ensembles run the thesis variant with the explicit scheme of Appendix A at each case's
``ensembles.cases[*].thesis_dt`` (the thesis's own dt = 1e-3 of Sec. 3.1 by default; larger
steps, which save time, in the CI profile or an overlay). The check reruns the thesis
variant's ensembles of every case whose ``thesis_dt`` differs from
``numerics.dt_check.thesis_dt`` at that step, from the same sample and with everything else
unchanged (:func:`check_config`), then recomputes each ensemble figure of the registry with
the thesis variant's ensembles replaced by the check ones (the corrected variant's are the
normal ones) and compares:

* the verdicts, finding by finding (:func:`compare_findings`);
* the numbers each figure's verdicts rest on, its ``measure(ds)`` for the thesis variant
  (:func:`measured_differences`), with their standard errors, the cases and steps each
  rests on and whether it was refined (the published artifact gives the ensemble
  figures their numerical errors, :mod:`fibrepro.figures.step_error`);
* the curves of the thesis variant, variable by variable (:func:`curve_differences`): the
  largest paired difference over time between the two steps (same fibres, so sampling
  noise cancels) against the curve's Monte Carlo (or jackknife) standard error there. A
  ratio well below 1 means the step moves the curve by much less than the sampling error
  the figure shows.

A case already at the check's step is not rerun: its normal ensemble stands for both.
"""

from __future__ import annotations

import copy
import filecmp
import json
import shutil
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

import fibrepro.figures.ensemble_common as ec
from fibrepro.ensemble.design import cases
from fibrepro.figures.common import Finding, Measured, findings
from fibrepro.figures.registry import ensemble_figures, figure_module
from fibrepro.provenance import provenance_attrs

__all__ = [
    "FIGURES",
    "STEPS",
    "check_config",
    "check_dt",
    "compare",
    "compare_findings",
    "config_sections",
    "curve_differences",
    "fibre_differences",
    "markdown",
    "measured_differences",
    "publish",
    "quantity_cases",
    "rerun_cases",
    "thesis_cases",
    "thesis_steps",
]

#: the ensemble figures whose verdicts are checked: every one of the registry
FIGURES = {name: figure_module(name) for name in ensemble_figures()}
#: the two runs compared: the ensembles' steps and the check's step
STEPS = ("ensembles", "check")
#: the variant whose step is checked
VARIANT = "thesis"
#: the "figure" of the fibre-by-fibre rows of the key numbers
FIBRES = "fibres"


def check_dt(config: Mapping[str, Any]) -> float:
    """The thesis variant's step in the check (``numerics.dt_check.thesis_dt``)."""
    return float(config["numerics"]["dt_check"]["thesis_dt"])


def check_config(config: Mapping[str, Any], dt: float | None = None) -> dict[str, Any]:
    """A copy of ``config`` whose every ``ensembles.cases[*].thesis_dt`` is ``dt``.

    ``dt`` defaults to :func:`check_dt` of ``config``; ``config`` may also be a part of the
    configuration holding ``ensembles`` (the sections of one shard) when ``dt`` is given.
    Nothing else changes, so the check ensembles have the same sample, fibres and shards.
    """
    dt = check_dt(config) if dt is None else float(dt)
    out = copy.deepcopy(dict(config))
    out["ensembles"]["cases"] = [{**c, "thesis_dt": dt} for c in out["ensembles"]["cases"]]
    return out


def thesis_cases(config: Mapping[str, Any], figures: Iterable[str] = tuple(FIGURES)
                 ) -> list[str]:
    """The cases whose thesis-variant ensembles ``figures`` read, in config order."""
    needed = {c for name in figures for v, c in FIGURES[name].ensembles_needed(config)
              if v == VARIANT}
    return [c.name for c in cases(config) if c.name in needed]


def rerun_cases(config: Mapping[str, Any], figures: Iterable[str] = tuple(FIGURES)
                ) -> list[str]:
    """The cases the check reruns: read by ``figures``, ``thesis_dt`` not the check's."""
    dt = check_dt(config)
    steps = thesis_steps(config)
    return [c for c in thesis_cases(config, figures) if not np.isclose(steps[c], dt,
                                                                       rtol=1e-12, atol=0)]


def thesis_steps(config: Mapping[str, Any]) -> dict[str, float]:
    """``{case: thesis_dt}`` of the configured cases."""
    return {c.name: c.thesis_dt for c in cases(config)}


def config_sections(config: Mapping[str, Any], figures: Iterable[str] = tuple(FIGURES)
                    ) -> dict[str, Any]:
    """The configuration the check depends on: the figures' sections and the check's step.

    Enough to run :func:`compare` on (``numerics`` holds only ``dt_check``), so that editing
    another numerical study does not rerun the check.
    """
    names = ["rod_chain", "ensembles"] + [s for f in figures for s in FIGURES[f].SECTIONS]
    out = {s: config[s] for s in dict.fromkeys(names)}
    out["numerics"] = {"dt_check": config["numerics"]["dt_check"]}
    return out


# ------------------------------------------------------------------ comparison
def compare_findings(base: Sequence[Finding], check: Sequence[Finding]) -> list[dict[str, Any]]:
    """Finding by finding: the claim and variant, both verdicts and whether it changed.

    Both lists come from one figure's ``judge``; they must make the same claims for the
    same variants in the same order (a figure's claims do not depend on the data), else
    ValueError.
    """
    keys = [(f.claim, f.variant) for f in base]
    if keys != [(f.claim, f.variant) for f in check]:
        raise ValueError("the two runs make different claims: "
                         f"{keys} against {[(f.claim, f.variant) for f in check]}")
    return [{"claim": b.claim, "variant": b.variant, "verdict_ensembles": b.reading,
             "verdict_check": c.reading, "changed": b.verdict != c.verdict,
             "measured_ensembles": b.effect, "measured_check": c.effect}
            for b, c in zip(base, check, strict=True)]


def quantity_cases(name: str, cases: Sequence[str]) -> list[str]:
    """The thesis cases a figure's number ``name`` (without ``thesis/``) rests on: the case
    its name starts with (``"5e3_drift"``), else every case of ``cases`` (those the figure
    reads for the thesis variant)."""
    own = [c for c in cases if name.startswith(f"{c}_")]
    return own[:1] or list(cases)


def measured_differences(base: Measured, check: Measured, cases: Sequence[str] = (),
                         steps: Mapping[str, float] | None = None, dt: float = float("nan"),
                         rerun: Iterable[str] = ()) -> list[dict[str, Any]]:
    """The thesis variant's measured numbers of one figure in both runs, by name: value
    and standard error per run (``measure``'s ``thesis/...`` entries); the cases each
    rests on (:func:`quantity_cases` of the figure's thesis ``cases``), its step in each
    run (``steps[case]`` and ``dt``; NaN for several cases at different steps) and
    whether all of its cases are in ``rerun`` (else the two runs share its ensembles
    and their difference is no refinement)."""
    prefix = f"{VARIANT}/"
    steps, rerun = steps or {}, set(rerun)
    rows = []
    for name, q in base.items():
        if not name.startswith(prefix):
            continue
        short = name.removeprefix(prefix)
        own = quantity_cases(short, cases)
        first = {steps[c] for c in own if c in steps}
        rows.append({"quantity": short, "ensembles": q.value, "check": check[name].value,
                     "se_ensembles": q.se, "se_check": check[name].se,
                     "cases": ",".join(own), "refined": bool(own) and set(own) <= rerun,
                     "steps": (first.pop() if len(first) == 1 else float("nan"), dt)})
    return rows


def _variant(da: xr.DataArray) -> xr.DataArray:
    return da.sel(variant=VARIANT) if "variant" in da.dims else da


def _case_label(ds: xr.Dataset) -> str:
    return str(ds.case.values) if "case" in ds.coords and ds.case.ndim == 0 else ""


def curve_differences(base: xr.Dataset, check: xr.Dataset, case: str = ""
                      ) -> list[dict[str, Any]]:
    """Per curve of the thesis variant with a standard error: the paired difference.

    For every variable ``x`` of a figure artifact that has a ``variant`` and a ``time``
    dimension and a companion ``x_se`` (Monte Carlo or jackknife standard error), per case
    where there is a ``case`` dimension: the largest ``|x_check - x_ensembles|`` over time
    and the other dimensions (the same fibres, so this is the effect of the step alone);
    the standard error of ``x`` (the larger of the two runs') where that difference is
    largest, and the ratio of the two; and, for scale, the largest standard error of ``x``.
    ``case`` labels the rows of an artifact of one case without a ``case`` coordinate.
    """
    rows = []
    for name, da in base.data_vars.items():
        se_name = f"{name}_se"
        if "variant" not in da.dims or "time" not in da.dims or se_name not in base:
            continue
        labels = list(base.case.values) if "case" in da.dims else [None]
        for label in labels:
            sel = {} if label is None else {"case": label}
            x0, x1 = _variant(da.sel(sel)).values, _variant(check[name].sel(sel)).values
            se = np.fmax(_variant(base[se_name].sel(sel)).values,
                         _variant(check[se_name].sel(sel)).values)
            diff = np.abs(x1 - x0)
            if np.all(np.isnan(diff)):
                continue
            k = int(np.nanargmax(diff))
            at = float(se.flat[k])
            rows.append({"variable": name, "case": (_case_label(base) or case)
                         if label is None else str(label), "max_difference": float(diff.flat[k]),
                         "se_there": at, "max_se": float(np.nanmax(se)),
                         "ratio": float(diff.flat[k]) / at if at > 0 else float("nan")})
    return rows


def fibre_differences(base: xr.Dataset, check: xr.Dataset
                      ) -> dict[str, tuple[float, float]]:
    """Fibre by fibre, one case: how far the two steps' trajectories move apart.

    ``{quantity: (ensembles' run, check run)}``. Per fibre the largest
    ``|p_check - p_ensembles|`` (unit end-to-end vectors, same fibre, same frames) over the
    run: its median and largest value over the fibres and the fraction of fibres above
    0.1; the change of ``a_ij`` (the mean over the fibres of the change of ``p_i p_j``)
    against its own standard error over the fibres (mirror-pair units where paired): the
    largest ratio over the frames and components, and the fraction above 3; the change of
    the orbit drift of Figs. 3.5 and 4.5 over all fibres with its paired standard error
    (these paired rows are NaN for the first run); and how many fibres of each run needed a smaller
    step than the case's (the scheme's instability halving, :mod:`fibrepro.ensemble.run`).
    """
    if not np.array_equal(base.fibre.values, check.fibre.values):
        raise ValueError("the two ensembles hold different fibres")
    gap = np.sqrt(((check.p_end_to_end - base.p_end_to_end) ** 2).sum("xyz")).max("time")
    first = json.loads(base.attrs["numerical_settings"])["dt"]
    second = json.loads(check.attrs["numerical_settings"])["dt"]
    # a_ij fibre by fibre: the paired difference of p_i p_j, its mean (the change of a_ij)
    # over the standard error of that mean (over mirror-pair units where paired)
    p0 = base.p_end_to_end.transpose("time", "fibre", "xyz").values
    p1 = check.p_end_to_end.transpose("time", "fibre", "xyz").values
    iu = np.triu_indices(3)
    d = (p1[..., :, None] * p1[..., None, :] - p0[..., :, None] * p0[..., None, :])[..., *iu]
    if bool(base.attrs.get("paired")):
        half = d.shape[1] // 2
        d = 0.5 * (d[:, :half] + d[:, half:])
    mean = d.mean(axis=1)
    se = d.std(axis=1, ddof=1) / np.sqrt(d.shape[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        z = np.where(se > 0, np.abs(mean) / se, 0.0)
    # the orbit drift of Figs. 3.5 and 4.5 fibre by fibre (ensemble_common.orbit_drift),
    # its change between the steps over all fibres (mirror-pair units where paired)
    t = base.time.values
    Nr = int(json.loads(base.attrs["config"])["ensembles"]["Nr"])
    late = [np.median(psi[t >= t[-1] - ec.DRIFT_WINDOW], axis=0) - psi[0]
            for psi in (ec.orbit_angle(p0, Nr), ec.orbit_angle(p1, Nr))]
    change = late[1] - late[0]
    if bool(base.attrs.get("paired")):
        change = 0.5 * (change[: change.size // 2] + change[change.size // 2:])
    nan = float("nan")
    return {"change of the mean orbit drift, all fibres [rad]": (nan, float(change.mean())),
            "its paired SE [rad]": (nan, float(change.std(ddof=1) / np.sqrt(change.size))),
            "largest abs(da_ij) / its paired SE": (nan, float(z.max())),
            "fraction of frames and components with abs(da_ij) > 3 paired SE":
                (nan, float((z > 3).mean())),
            "median over fibres of max_t abs(dp)": (nan, float(gap.median())),
            "largest max_t abs(dp)": (nan, float(gap.max())),
            "fraction of fibres with max_t abs(dp) > 0.1": (nan, float((gap > 0.1).mean())),
            "fibres run at a halved step": (float((base.dt.values < first).sum()),
                                            float((check.dt.values < second).sum()))}


def compare(config: Mapping[str, Any], ensembles: Mapping[tuple[str, str], xr.Dataset],
            check: Mapping[str, xr.Dataset], figures: Iterable[str] = tuple(FIGURES)
            ) -> xr.Dataset:
    """The dt check's artifact: verdicts, key numbers and curve differences per figure.

    ``ensembles``: the normal merged ensembles ``{(variant, case): Dataset}``; ``check``:
    the thesis variant's check ensembles ``{case: Dataset}`` of :func:`rerun_cases`. A
    thesis case without a check ensemble must already be at the check's step.
    """
    figures = list(figures)
    dt = check_dt(config)
    steps = thesis_steps(config)
    missing = [c for c in rerun_cases(config, figures) if c not in check]
    if missing:
        raise ValueError(f"check ensembles missing for cases {missing}")
    given = [("ensembles", case, ds, steps[case]) for (v, case), ds in ensembles.items()
             if v == VARIANT and case in steps]
    for label, case, ds, want in given + [("check", c, d, dt) for c, d in check.items()]:
        used = json.loads(ds.attrs["numerical_settings"]).get("dt")
        if ds.attrs.get("variant") != VARIANT or ds.attrs.get("case") != case or used != want:
            raise ValueError(f"the {label} ensemble given for {VARIANT} {case} is "
                             f"{ds.attrs.get('variant')} {ds.attrs.get('case')} at dt = "
                             f"{used}, expected dt = {want:g}")
    swapped = {k: (check[k[1]] if k[0] == VARIANT and k[1] in check else v)
               for k, v in ensembles.items()}
    verdicts, numbers, curves = [], [], []
    for name in figures:
        module = FIGURES[name]
        need = module.ensembles_needed(config)
        base = module.compute(config, {k: ensembles[k] for k in need})
        alt = module.compute(config, {k: swapped[k] for k in need})
        for k, row in enumerate(compare_findings(findings(module, base),
                                                 findings(module, alt))):
            verdicts.append({"figure": name, "finding": k, **row})
        own = sorted({c for v, c in need if v == VARIANT})
        numbers += [{"figure": name, **row} for row in
                    measured_differences(module.measure(base), module.measure(alt), own,
                                         steps, dt, check)]
        curves += [{"figure": name, **row}
                   for row in curve_differences(base, alt, own[0] if len(own) == 1 else "")]
    nan = float("nan")
    for case in sorted(check, key=list(steps).index):
        numbers += [{"figure": FIBRES, "quantity": f"{case} {q}", "ensembles": a,
                     "check": b, "se_ensembles": nan, "se_check": nan, "cases": case,
                     "refined": True, "steps": (steps[case], dt)} for q, (a, b) in
                    fibre_differences(ensembles[(VARIANT, case)], check[case]).items()]
    return _dataset(config, figures, verdicts, numbers, curves, steps, dt, check)


def _status(case: str, step: float, dt: float, check: Mapping[str, xr.Dataset],
            read: list[str]) -> str:
    if case in check:
        return "rerun"
    if case not in read:
        return "not checked in this run: no figure checked reads it"
    if np.isclose(step, dt, rtol=1e-12, atol=0):
        return "already at the check's step, not rerun"
    raise ValueError(f"case {case} is read at dt = {step:g} but has no check ensemble")


def _column(rows: list[dict[str, Any]], key: str, dims: str, attrs: dict[str, str]
            ) -> tuple[str, list[Any], dict[str, str]]:
    return (dims, [r[key] for r in rows], attrs)


def _dataset(config: Mapping[str, Any], figures: list[str], verdicts: list[dict[str, Any]],
             numbers: list[dict[str, Any]], curves: list[dict[str, Any]],
             steps: Mapping[str, float], dt: float, check: Mapping[str, xr.Dataset]
             ) -> xr.Dataset:
    one = {"units": "1"}
    text = {"units": "1 (text)"}
    case_names = list(steps)
    read = thesis_cases(config, figures)
    ds = xr.Dataset(
        {
            "figure_of_finding": _column(verdicts, "figure", "finding",
                                         {"long_name": "figure of the finding", **text}),
            "finding_index": _column(verdicts, "finding", "finding",
                                     {"long_name": "index of the finding in its figure",
                                      **one}),
            "claim": _column(verdicts, "claim", "finding",
                             {"long_name": "the thesis's claim", **text}),
            "variant_of_finding": _column(verdicts, "variant", "finding",
                                          {"long_name": "rod-chain variant of the finding",
                                           **text}),
            "verdict": (("finding", "step"),
                        [[r["verdict_ensembles"], r["verdict_check"]] for r in verdicts],
                        {"long_name": "verdict of the finding", **text}),
            "measured": (("finding", "step"),
                         [[r["measured_ensembles"], r["measured_check"]] for r in verdicts],
                         {"long_name": "the effect the verdict rests on, with its interval",
                          **text}),
            "verdict_changed": _column(verdicts, "changed", "finding",
                                       {"long_name": "the verdicts of the two steps differ",
                                        **one}),
            "figure_of_quantity": _column(numbers, "figure", "quantity",
                                          {"long_name": "figure of the key number", **text}),
            "quantity_name": _column(numbers, "quantity", "quantity",
                                     {"long_name": "measured number (thesis variant)",
                                      **text}),
            "value": (("quantity", "step"), [[r["ensembles"], r["check"]] for r in numbers],
                      {"long_name": "measured number of the thesis variant",
                       "units": "1/gamma_dot for times and spacings, rad for drifts, Em for "
                                "moduli, 1 otherwise (see quantity_name)"}),
            "value_se": (("quantity", "step"),
                         [[r["se_ensembles"], r["se_check"]] for r in numbers],
                         {"long_name": "Monte Carlo standard error of value (0: none, NaN: "
                                       "not measured)", "units": "units of value"}),
            "cases_of_quantity": _column(numbers, "cases", "quantity",
                                         {"long_name": "ensemble cases the number rests on "
                                                       "(comma-separated)", **text}),
            "refined": ("quantity", np.array([r["refined"] for r in numbers], dtype=np.int8),
                        {"long_name": "1: every case of the number was rerun at the check's "
                                      "step (the two values are a refinement); 0: the runs "
                                      "share its ensembles", **one}),
            "step_of_quantity": (("quantity", "step"), [list(r["steps"]) for r in numbers],
                                 {"long_name": "the thesis variant's step of the number's "
                                               "cases in each run (NaN: several steps)",
                                  "units": "1/gamma_dot"}),
            "figure_of_curve": _column(curves, "figure", "curve",
                                       {"long_name": "figure of the curve", **text}),
            "curve_variable": _column(curves, "variable", "curve",
                                      {"long_name": "variable of the figure artifact", **text}),
            "curve_case": _column(curves, "case", "curve",
                                  {"long_name": "ensemble case (stiffness label)", **text}),
            "max_difference": _column(curves, "max_difference", "curve",
                                      {"long_name": "largest |check - ensembles| over time of "
                                                    "the thesis variant, same fibres",
                                       "units": "units of the variable"}),
            "se_there": _column(curves, "se_there", "curve",
                                {"long_name": "standard error of the variable where the "
                                              "difference is largest (the larger of the two "
                                              "runs')", "units": "units of the variable"}),
            "max_se": _column(curves, "max_se", "curve",
                              {"long_name": "largest standard error of the variable over "
                                            "time, either run", "units": "units of the "
                                                                         "variable"}),
            "difference_over_se": _column(curves, "ratio", "curve",
                                          {"long_name": "max_difference / se_there", **one}),
            "thesis_dt": ("case", [steps[c] for c in case_names],
                          {"long_name": "the thesis variant's step in the ensembles",
                           "units": "1/gamma_dot"}),
            "rerun": ("case", [c in check for c in case_names],
                      {"long_name": "rerun at the check's step", **one}),
            "case_status": ("case", [_status(c, steps[c], dt, check, read) for c in case_names],
                            {"long_name": "rerun, already at the check's step, or not read "
                                          "by the figures checked", **text}),
        },
        coords={
            "step": ("step", list(STEPS), {"long_name": "ensembles: each case's thesis_dt; "
                                                        "check: numerics.dt_check.thesis_dt",
                                           **text}),
            "case": ("case", case_names, {"long_name": "ensemble case (stiffness label)",
                                          **text}),
            "finding": ("finding", np.arange(len(verdicts)),
                        {"long_name": "finding (row)", **one}),
            "quantity": ("quantity", np.arange(len(numbers)),
                         {"long_name": "key number (row)", **one}),
            "curve": ("curve", np.arange(len(curves)), {"long_name": "curve (row)", **one}),
        })
    for name in ("verdict_changed", "rerun"):
        ds[name] = ds[name].astype(np.int8)
    sections = config_sections(config, figures)
    settings = {f"check_{c}": ds_c.attrs["numerical_settings"] for c, ds_c in check.items()}
    ds.attrs.update(provenance_attrs(sections, check_dt=dt, **settings),
                    title="thesis variant's ensembles: their steps against the thesis's dt",
                    check_dt=dt, figures=",".join(figures),
                    verdicts_changed=int(sum(r["changed"] for r in verdicts)))
    return ds


# ------------------------------------------------------------------ report
def _g(x: float) -> str:
    return "n/a" if not np.isfinite(x) else f"{x:.4g}"


def _pm(x: float, se: float) -> str:
    return f"{_g(x)} +- {_g(se)}" if np.isfinite(se) and se > 0 else _g(x)


def markdown(ds: xr.Dataset) -> str:
    """The book's tables of the check (deterministic: no times, no paths)."""
    dt = float(ds.attrs["check_dt"])
    steps = ", ".join(f"{c}: {float(s):g}" + ("" if r == "rerun" else f" ({r})")
                      for c, s, r in zip(ds.case.values, ds.thesis_dt.values,
                                         ds.case_status.values, strict=True))
    n_changed = int(ds.verdict_changed.sum())
    lines = [
        f"The thesis variant's ensembles rerun at dt = {dt:g} (the thesis's own step) "
        f"against the steps the ensembles use ({steps}); the corrected variant's ensembles "
        f"are the same in both. Figures checked: {ds.attrs['figures'].replace(',', ', ')}. "
        "Target `snakemake --cores 2 dt_check` (`fibrepro.numerics.dt_check`).",
        "",
        f"**{n_changed} of {ds.sizes['finding']} verdicts change.**" if int(ds.rerun.sum()) else
        f"**No case runs the thesis variant at another step than dt = {dt:g}: there is "
        "nothing to compare, both columns are the ensembles' verdicts.**",
        "",
        "| figure | claim | variant | verdict at the ensembles' steps | verdict at dt = "
        f"{dt:g} | changed |",
        "|---|---|---|---|---|---|",
    ]
    for k in range(ds.sizes["finding"]):
        row = ds.isel(finding=k)
        v0, v1 = (str(x) for x in row.verdict.values)
        lines.append(f"| {row.figure_of_finding.item()} | {row.claim.item()} | "
                     f"{row.variant_of_finding.item()} | {v0} | {v1} | "
                     f"{'**yes**' if int(row.verdict_changed) else 'no'} |")
    lines += ["", "What the thesis variant's verdicts rest on (each figure's measure; "
              "+- its Monte Carlo standard error where it has one):", "",
              f"| figure | quantity | ensembles' steps | dt = {dt:g} | difference |",
              "|---|---|---|---|---|"]
    fibre_rows = []
    for k in range(ds.sizes["quantity"]):
        row = ds.isel(quantity=k)
        a, b = (float(x) for x in row.value.values)
        sa, sb = (float(x) for x in row.value_se.values)
        if row.figure_of_quantity.item() == FIBRES:
            fibre_rows.append((row.quantity_name.item(), a, b))
            continue
        lines.append(f"| {row.figure_of_quantity.item()} | {row.quantity_name.item()} | "
                     f"{_pm(a, sa)} | {_pm(b, sb)} | {_g(b - a)} |")
    lines += ["", "Fibre by fibre (dp: the change of a fibre's unit end-to-end vector between "
              "the two steps, same frame):", "",
              f"| case and quantity | ensembles' steps | dt = {dt:g} |", "|---|---|---|"]
    lines += [f"| {q} | {'' if np.isnan(a) else _g(a)} | {_g(b)} |" for q, a, b in fibre_rows]
    lines += ["", "Curves of the thesis variant: the largest paired difference over time "
              "(same fibres, the step's effect alone) against the standard error of the curve "
              "at that point (its Monte Carlo or jackknife error; the larger of the two runs'), "
              "and the curve's largest standard error for scale:", "",
              "| figure | variable | case | largest difference | SE there | ratio | "
              "largest SE |",
              "|---|---|---|---|---|---|---|"]
    for k in range(ds.sizes["curve"]):
        row = ds.isel(curve=k)
        lines.append(f"| {row.figure_of_curve.item()} | {row.curve_variable.item()} | "
                     f"{row.curve_case.item()} | {float(row.max_difference):.3g} | "
                     f"{float(row.se_there):.3g} | {float(row.difference_over_se):.2f} | "
                     f"{float(row.max_se):.3g} |")
    return "\n".join(lines) + "\n"


def publish(source: str | Path, dest: str | Path) -> bool:
    """Copy ``source`` to ``dest`` unless they are equal already (True when copied).

    An unchanged table keeps its time stamp, so the book is not rebuilt for nothing.
    """
    source, dest = Path(source), Path(dest)
    if dest.exists() and filecmp.cmp(source, dest, shallow=False):
        return False
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, dest)
    return True
