"""Beyond the thesis: the orientation-tensor models and closures of industry, against the
ensembles, and the part's stiffness predicted from ``a2`` alone.

For every ensemble (each stiffness of ``ensembles.cases``, each variant):

* the closure error on the ensemble's own moments: ``max_ijkl |closure(a2) - a4|`` at
  every frame, ``a2`` and ``a4`` both sampled (thesis Eq. 3.3; Eq. 2.6 for ``a4``);
* Jeffery's tensor equation with each closure from the ensemble's first ``a2``, beside
  the ``a2`` of Jeffery's exact fibres from the same initial directions (the closure
  error alone) and the ensemble's (closure plus flexibility), with the chain's own shape
  factor ``1 - 1/Nr^2`` (:mod:`fibrepro.rodchain.rigid_limit`);
* each closure on the sampled ``a4`` of those Jeffery fibres, against the sample's own
  noise by a split into two halves (:mod:`fibrepro.orientation_models.closure_test`);
* Folgar-Tucker (``C_I``), RSC (``C_I``, ``kappa``) and Strautins-Latz (``k``) fitted to
  the ensemble's ``a2`` (:mod:`fibrepro.orientation_models.fitting`), with linearised
  jackknife errors and the residual;
* the straight-fibre part stiffness: the sample mean of Eq. 4.12 (the Voigt, iso-strain
  average), the Reuss (iso-stress) average of the same aggregates, and Advani-Tucker
  averaging (Eqs. 2.118-2.119) with each closure's ``a4`` of the sample's ``a2``; with the
  sample's own ``a4`` Advani-Tucker equals the sample mean exactly, so its difference
  from the sample mean is the closure's alone.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import NDArray

import fibrepro.figures.common as fc
import fibrepro.figures.ensemble_common as ec
import fibrepro.figures.style as st
from fibrepro.ensemble.design import case_id
from fibrepro.ensemble.statistics import group_indices, orientation_moments
from fibrepro.figures.common import Finding, Measured, Quantity, materials
from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import exact_orientation
from fibrepro.micromechanics import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_stiffness,
)
from fibrepro.micromechanics.averaging import (
    advani_tucker_stiffness,
    engineering_constants,
    global_stiffness,
)
from fibrepro.micromechanics.voigt import mandel_to_voigt, voigt_to_mandel
from fibrepro.orientation import pair_means
from fibrepro.orientation_models.closure_test import half_sample_errors, half_sample_moments
from fibrepro.orientation_models.closures import closure as closure_by_name
from fibrepro.orientation_models.fitting import fit_model
from fibrepro.orientation_models.tensor_models import integrate
from fibrepro.rodchain.rigid_limit import chain_shape_factor
from fibrepro.shapes import angles_from_direction, rotation_matrix

NAME = "fig_tensor_models"
SECTIONS = ("materials", "rod_chain", "ensembles", "processed_part", "tensor_models")
TITLE = "orientation-tensor models and closures against the ensembles"
FITTED = {"folgar_tucker": ("C_I",), "rsc": ("C_I", "kappa_rsc"),
          "strautins_latz": ("k_bend",)}
PARAMETERS = ("C_I", "kappa_rsc", "k_bend")
BOUND = ("voigt", "reuss")
#: a closure "cannot be told from exact" on a sample when its error on one half-sample's
#: a4 is below this many times the twin error, the other half's own a4's
#: (:mod:`fibrepro.orientation_models.closure_test`): on Jeffery's fibres over 300 flow
#: units the exact closure scores 1.1-1.2 from 40 to 4000 fibres (its a4 carries a2's
#: noise, and the ratio falls towards 1 as the sample grows), ORF 1.3-2.1 and hybrid
#: 1.8-4.4, rising with the sample (``tests/orientation_models/test_closure_test.py``)
HALF_RATIO = 1.5
#: a fitted model "reproduces" the ensemble when its rms residual is below this many rms
#: SE. A model whose residual is sampling noise alone scores about 1; below 2 its
#: systematic part is at most about 1.7 SE (sqrt(2^2 - 1)), within the curves' own bands
REPRODUCES_SE = 2.0
#: "within 1 %": the largest relative error of E11, E22 from a2 alone; the number the
#: claim itself states (the stiffness predicted from a2 with the IBOF closure is within
#: 1 % of Eq. 4.12's sample mean), not a tuned value
STIFFNESS_TOL = 0.01


def ensembles_needed(config: Mapping[str, Any]) -> list[tuple[str, str]]:
    return ec.needed(config, [float(c["stiffness"]) for c in config["ensembles"]["cases"]])


def _groups(ds: xr.Dataset, wanted: int) -> NDArray[np.int64]:
    paired = bool(ds.attrs["paired"])
    units = ds.sizes["fibre"] // (2 if paired else 1)
    g = min(wanted, units)
    while units % g:
        g -= 1
    return group_indices(ds.sizes["fibre"], g, paired)


def leave_out_a2(p: NDArray[np.float64], idx: NDArray[np.int64]) -> NDArray[np.float64]:
    """``a2`` (G, time, 3, 3) of the sample ``p`` (time, fibre, 3) without each group."""
    f = np.einsum("tni,tnj->tnij", p, p)
    total = f.sum(axis=1)
    n = p.shape[1]
    return np.stack([(total - f[:, g].sum(axis=1)) / (n - g.size) for g in idx])


def a4_standard_error(p: NDArray[np.float64], paired: bool) -> NDArray[np.float64]:
    """Largest Monte Carlo standard error over the components of the sampled ``a4`` (time)."""
    f = np.einsum("tni,tnj,tnk,tnl->tnijkl", p, p, p, p)
    if paired:
        f = pair_means(f, axis=1)
    return (f.std(axis=1, ddof=1) / np.sqrt(f.shape[1])).max(axis=(1, 2, 3, 4))


def _part_stiffness(p: NDArray[np.float64], beta: NDArray[np.float64], C_local: NDArray,
                    a2: NDArray, closures: list[str]) -> dict[str, NDArray[np.float64]]:
    """E11, E22 (time, estimate) of the Voigt and Reuss averages and Advani-Tucker per closure."""
    theta, phi = angles_from_direction(p)
    Cg = global_stiffness(C_local, rotation_matrix(theta, phi, beta))   # (time, fibre, 6, 6)
    voigt = Cg.mean(axis=1)
    reuss = mandel_to_voigt(np.linalg.inv(np.linalg.inv(voigt_to_mandel(Cg)).mean(axis=1)))
    out = {"voigt": voigt, "reuss": reuss}
    for name in closures:
        out[name] = advani_tucker_stiffness(C_local, a2, closure_by_name(name)(a2))
    return {k: np.stack([engineering_constants(v).E11, engineering_constants(v).E22], -1)
            for k, v in out.items()}


def compute(config: Mapping[str, Any], ensembles: ec.Ensembles) -> xr.Dataset:
    tmc = config["tensor_models"]
    closures = [str(c) for c in tmc["closures"]]
    fit_closure, rtol = str(tmc["fit_closure"]), float(tmc["rtol"])
    cases = [case_id(float(c["stiffness"])) for c in config["ensembles"]["cases"]]
    variants = fc.variants(config)
    Nr = int(config["ensembles"]["Nr"])
    lam = float(chain_shape_factor(Nr))
    kappa = simple_shear_gradient(1.0)
    t = ensembles[(variants[0], cases[0])].time.values
    shape = (len(cases), len(variants))
    a = np.full((*shape, t.size, 6), np.nan)
    se, a_jf = np.full_like(a, np.nan), np.full_like(a, np.nan)
    a_tensor = np.full((*shape, len(closures), t.size, 6), np.nan)
    a4_err = np.full((*shape, len(closures), t.size), np.nan)
    a4_se = np.full((*shape, t.size), np.nan)
    half_err = np.full((*shape, len(closures), t.size), np.nan)
    twin_err = np.full((*shape, t.size), np.nan)
    a_fit = np.full((*shape, len(FITTED), t.size, 6), np.nan)
    params = np.full((*shape, len(FITTED), len(PARAMETERS), 2), np.nan)
    rms = np.full((*shape, len(FITTED)), np.nan)
    stiff_names = [*BOUND, *closures]
    stiff = np.full((*shape, len(stiff_names), t.size, 2), np.nan)
    mat = materials(config)
    lamina = tandon_weng_constants(
        Constituents(ar=float(config["processed_part"]["aspect_ratio"]), **mat))
    C_local = transversely_isotropic_stiffness(lamina) / mat["Em"]
    wanted_groups = int(config["processed_part"]["jackknife_groups"])
    for i, case in enumerate(cases):
        for j, v in enumerate(variants):
            ds = ensembles[(v, case)]
            m = orientation_moments(ds)
            a2, a4 = m["a2"], m["a4"]
            a[i, j], se[i, j] = ec.component(a2), ec.component(m["a2_se"])
            pj = exact_orientation(ds.p0.values, t, kappa, lam)
            a_jf[i, j] = ec.component(np.einsum("tni,tnj->tij", pj, pj) / pj.shape[1])
            half_a2, half_a4 = half_sample_moments(pj, bool(ds.attrs["paired"]))
            for k, name in enumerate(closures):
                a4_err[i, j, k] = np.abs(closure_by_name(name)(a2) - a4).max(axis=(1, 2, 3, 4))
                half_err[i, j, k], twin_err[i, j] = half_sample_errors(half_a2, half_a4, name)
                a_tensor[i, j, k] = ec.component(integrate("jeffery", a2[0], t, kappa, lam,
                                                           name, rtol=rtol, atol=rtol * 1e-2))
            p = ds.p_end_to_end.transpose("time", "fibre", "xyz").values
            a4_se[i, j] = a4_standard_error(p, bool(ds.attrs["paired"]))
            loo = leave_out_a2(p, _groups(ds, wanted_groups))
            for k, model in enumerate(FITTED):
                fit = fit_model(model, t, a2, loo, kappa, lam, fit_closure, rtol=rtol,
                                names=FITTED[model])
                a_fit[i, j, k] = ec.component(fit.a2)
                rms[i, j, k] = fit.rms
                for name, value, err in zip(fit.names, fit.values, fit.errors, strict=True):
                    params[i, j, k, PARAMETERS.index(name)] = (value, err)
            beta = ds.beta.transpose("time", "fibre").values
            s = _part_stiffness(p, beta, C_local, a2, closures)
            stiff[i, j] = np.stack([s[n] for n in stiff_names])
    unit = {"units": "1"}
    comp = ("case", "variant", "time", "component")
    out = xr.Dataset(
        {"a": (comp, a, {"long_name": "a_ij of the rod chains (Eq. 3.3)", **unit}),
         "a_se": (comp, se, {"long_name": "Monte Carlo standard error of a_ij", **unit}),
         "a_jeffery_fibres": (comp, a_jf, {"long_name": "a_ij of Jeffery's exact fibres "
                                           "from the same directions (chain's lambda)",
                                           **unit}),
         "a_tensor": (("case", "variant", "closure", "time", "component"), a_tensor,
                      {"long_name": "Jeffery's tensor equation with the closure, from the "
                                    "ensemble's first a_ij", **unit}),
         "a4_closure_error": (("case", "variant", "closure", "time"), a4_err,
                              {"long_name": "max_ijkl |closure(a2) - a4| on the ensemble's "
                                            "own a2, a4", **unit}),
         "a4_se": (("case", "variant", "time"), a4_se,
                   {"long_name": "largest Monte Carlo standard error of the sampled a4's "
                                 "components", **unit}),
         "a4_half_error": (("case", "variant", "closure", "time"), half_err,
                           {"long_name": "Jeffery's fibres: max_ijkl |closure(a2 of one "
                                         "half) - a4 of the other half|, both ways averaged",
                            **unit}),
         "a4_twin_error": (("case", "variant", "time"), twin_err,
                           {"long_name": "Jeffery's fibres: max_ijkl |a4 of one half - a4 "
                                         "of the other half| (the sampling noise)", **unit}),
         "a_fit": (("case", "variant", "model", "time", "component"), a_fit,
                   {"long_name": "a_ij of the fitted model", **unit}),
         "fit_parameter": (("case", "variant", "model", "parameter", "estimate"), params,
                       {"long_name": "fitted parameter and its linearised jackknife "
                                     "standard error (NaN: not a parameter of the model)",
                        **unit}),
         "fit_rms": (("case", "variant", "model"), rms,
                     {"long_name": "rms residual of the fit over frames and components",
                      **unit}),
         "stiffness": (("case", "variant", "average", "time", "modulus"), stiff,
                       {"long_name": "modulus / Em of the straight-fibre part: Voigt "
                                     "(sample mean, Eq. 4.12), Reuss, Advani-Tucker with "
                                     "each closure", **unit})},
        coords={"case": ("case", cases, {"long_name": "stiffness label", **unit}),
                "fibre_stiffness": ("case", [float(ensembles[(variants[0], c)].attrs[
                    "stiffness"]) for c in cases],
                    {"long_name": "fibre stiffness E/(eta gamma_dot)", **unit}),
                "variant": ("variant", variants, fc.VARIANT),
                "time": ("time", t, fc.TIME),
                "component": ("component", list(ec.COMPONENTS),
                              {"long_name": "tensor component ij", **unit}),
                "closure": ("closure", closures, {"long_name": "closure of a4", **unit}),
                "model": ("model", list(FITTED), {"long_name": "fitted tensor model", **unit}),
                "parameter": ("parameter", list(PARAMETERS),
                              {"long_name": "model parameter (C_I: Folgar-Tucker "
                                            "interaction, kappa_rsc: RSC strain reduction, "
                                            "k_bend: Strautins-Latz bending resistance / "
                                            "gamma_dot)", **unit}),
                "estimate": ("estimate", ["value", "se"], {"long_name": "value, standard "
                                                          "error", **unit}),
                "average": ("average", stiff_names,
                            {"long_name": "orientation average: voigt (sample mean of the "
                                          "stiffnesses), reuss (of the compliances), or "
                                          "Advani-Tucker with the named closure", **unit}),
                "modulus": ("modulus", ["E11", "E22"], {"long_name": "modulus", **unit})})
    out.attrs.update(ec.figure_attrs(TITLE, config, SECTIONS, ensembles,
                                   standard_errors="linearised delete-one-group jackknife "
                                                   "(fits)"),
                     figure=NAME, shape_factor=lam, fit_closure=fit_closure)
    return out


def measure(ds: xr.Dataset) -> Measured:
    """Per variant, over every ensemble: each closure's largest half-sample ratio on
    Jeffery's fibres (closure error over twin error, time-averaged), the largest gap
    between Jeffery's tensor equation closed by IBOF and by the exact closure (rms over
    frames and components, in rms standard errors of the ensemble's a_ij), each
    closure's mean error on the sampled ``a4`` and IBOF's margin over the best other
    approximate closure, each fitted model's largest rms residual in rms standard errors
    and its parameters per case, the fitted Folgar-Tucker C_I of the softest ensemble
    minus the stiffest's, and the largest relative error of E11, E22 from ``a2`` with
    each closure against the sample mean."""
    closures = [str(c) for c in ds.closure.values]
    out: Measured = {}
    for v in fc.variant_names(ds):
        d = ds.sel(variant=v)
        ratio = d.a4_half_error.mean("time") / d.a4_twin_error.mean("time")
        for c in closures:
            out[f"{v}/half_ratio_{c}"] = Quantity(float(ratio.sel(closure=c).max()))
        if "exact" in closures and "ibof" in closures:
            diff = d.a_tensor.sel(closure="ibof") - d.a_tensor.sel(closure="exact")
            over = ("time", "component")
            out[f"{v}/ibof_gap_se"] = Quantity(float(
                (np.sqrt((diff**2).mean(over)) / np.sqrt((d.a_se**2).mean(over))).max()))
            out[f"{v}/ibof_gap"] = Quantity(float(np.abs(diff).max()))
        err = {c: float(d.a4_closure_error.sel(closure=c).mean()) for c in closures}
        for c in closures:
            out[f"{v}/a4_error_{c}"] = Quantity(err[c])
        others = [err[c] for c in closures if c not in ("ibof", "exact")]
        if "ibof" in closures and others:
            out[f"{v}/ibof_margin"] = Quantity(min(others) - err["ibof"])
        out[f"{v}/a4_se"] = Quantity(float(d.a4_se.mean()))
        rms_se = np.sqrt((d.a_se**2).mean(dim=("time", "component")))
        for m in d.model.values:
            out[f"{v}/fit_ratio_{m}"] = Quantity(float((d.fit_rms.sel(model=m) / rms_se).max()))
            par = d.fit_parameter.sel(model=m)
            for p in PARAMETERS:
                for c in d.case.values:
                    value = float(par.sel(parameter=p, estimate="value", case=c))
                    if np.isfinite(value):
                        out[f"{v}/{m}_{p}_{c}"] = Quantity(
                            value, float(par.sel(parameter=p, estimate="se", case=c)))
        if d.sizes["case"] >= 2 and "folgar_tucker" in d.model.values:
            ci = d.fit_parameter.sel(model="folgar_tucker", parameter="C_I")
            order = np.argsort(d.fibre_stiffness.values)
            soft, stiff = d.case.values[order[0]], d.case.values[order[-1]]
            gap = ci.sel(case=soft) - ci.sel(case=stiff)
            se = np.hypot(float(ci.sel(case=soft, estimate="se")),
                          float(ci.sel(case=stiff, estimate="se")))
            out[f"{v}/ci_flexible_minus_rigid"] = Quantity(float(gap.sel(estimate="value")),
                                                           se)
        s = d.stiffness
        ref = s.sel(average="voigt")
        for c in closures:
            out[f"{v}/stiffness_error_{c}"] = Quantity(
                float((np.abs(s.sel(average=c) - ref) / ref).max()))
        out[f"{v}/voigt_reuss_gap"] = Quantity(
            float(((ref - s.sel(average="reuss")) / ref).max()))
    return out


def _fit_text(q: Mapping[str, Quantity]) -> str:
    parts = []
    for m in FITTED:
        if f"fit_ratio_{m}" not in q:
            continue
        vals = ", ".join(f"{k.removeprefix(m + '_')} {x.value:.3g} +- {x.se:.2g}"
                         for k, x in q.items() if k.startswith(m + "_"))
        parts.append(f"{m}: rms / rms SE {q[f'fit_ratio_{m}'].value:.2g} ({vals})")
    return "; ".join(parts)


def judge(m: Measured) -> list[Finding]:
    """The exact closure on Jeffery's fibres; IBOF's tensor equation against the exact
    closure's; IBOF the best approximate closure; the
    fitted models within the noise; flexibility read as interaction (C_I); the stiffness
    from a2 with IBOF within 1 %."""
    out = []
    for v, q in fc.by_variant(m).items():
        closures = [k.removeprefix("a4_error_") for k in q if k.startswith("a4_error_")]
        if "half_ratio_exact" in q:
            out.append(_below(
                "The exact closure of Montgomery-Smith et al. (2011) gives the a4 of Jeffery's "
                "fibres from their a2, to within the samples' own noise.", v,
                q["half_ratio_exact"], HALF_RATIO,
                f"Jeffery's exact fibres from each ensemble's start split into two halves: "
                f"the closure of one half's a2 misses the other half's a4 by less than "
                f"{HALF_RATIO:g} x the first half's own a4 does (time-averaged max |error|, "
                "largest over ensembles)",
                "the same ratio for every closure: " + ", ".join(
                    f"{c} {q[f'half_ratio_{c}'].value:.3g}" for c in closures)))
        if "ibof_gap_se" in q:
            out.append(_below(
                "Jeffery's tensor equation closed by IBOF, the closest fitted closure, "
                "follows the same equation with the exact closure within the ensembles' "
                "resolution.", v, q["ibof_gap_se"], REPRODUCES_SE,
                f"rms a_ij difference over frames and components, both from the ensemble's "
                f"first a_ij, below {REPRODUCES_SE:g} x the ensemble's rms Monte Carlo SE "
                "(the fits' criterion), largest over ensembles",
                f"largest |a_ij difference| {q['ibof_gap'].value:.3g}"))
        out.append(Finding(
            claim="Of the approximate closures, IBOF (Chung & Kwon 2002) is the closest to "
                  "the ensembles' own a4.",
            variant=v, verdict=fc.above(q.get("ibof_margin", Quantity(float("nan"))), 0.0),
            estimate=q.get("ibof_margin", Quantity(float("nan"))),
            criterion="mean error of the best other approximate closure minus IBOF's, "
                      "above 0",
            measured="mean over frames and ensembles of max |closure(a2) - a4|: "
                     + ", ".join(f"{c} {q[f'a4_error_{c}'].value:.3g}" for c in closures)
                     + f" (sampling error of a4: {q['a4_se'].value:.2g})"))
        worst = fc.largest(q[k].value for k in q if k.startswith("fit_ratio_"))
        out.append(_below(
            "A fitted Folgar-Tucker, RSC or Strautins-Latz model reproduces the flexible "
            "fibres' a_ij.", v, worst, REPRODUCES_SE,
            f"largest rms residual over models and ensembles below {REPRODUCES_SE:g} x the "
            "rms Monte Carlo SE", _fit_text(q)))
        if "ci_flexible_minus_rigid" in q:
            gap = q["ci_flexible_minus_rigid"]
            out.append(Finding(
                claim="To Folgar-Tucker, flexibility looks like fibre interaction: the C_I "
                      "fitted to the most flexible ensemble exceeds the stiffest one's.",
                variant=v, verdict=fc.above(gap, 0.0), estimate=gap,
                criterion="fitted C_I of the softest minus the stiffest ensemble, its "
                          "interval (jackknife SEs combined) above 0",
                measured=f"difference {gap.value:.3g} +- {gap.se:.2g}"))
        out.append(_below(
            "The part's stiffness predicted from a2 with the IBOF closure (Advani-Tucker) "
            "is within 1 % of the sample mean of Eq. 4.12.", v,
            q.get("stiffness_error_ibof", Quantity(float("nan"))), STIFFNESS_TOL,
            f"largest relative error of E11 and E22 over frames and ensembles below "
            f"{STIFFNESS_TOL:g} (straight fibres)",
            "largest relative error from a2 alone: " + ", ".join(
                f"{c} {q[f'stiffness_error_{c}'].value:.2%}" for c in closures)
            + f"; Voigt - Reuss gap up to {q['voigt_reuss_gap'].value:.1%}"))
    return out


def _below(claim: str, variant: str, estimate: Quantity, tol: float, criterion: str,
           measured: str) -> Finding:
    """A finding that holds when ``estimate`` lies below ``tol``."""
    return Finding(claim=claim, variant=variant, verdict=fc.below(estimate, tol),
                   estimate=estimate, criterion=criterion, measured=measured)


def _per_ensemble(ds: xr.Dataset) -> list[tuple[str, str, xr.Dataset]]:
    return [(str(v), f"{float(ds.fibre_stiffness.sel(case=c)):g}", ds.sel(variant=v, case=c))
            for v in ds.variant.values for c in ds.case.values]


def closing(ds: xr.Dataset) -> str:
    """The closing note: per ensemble, each closure's error on the sampled ``a4`` and the
    error of the ``a2``-based stiffness against the sample mean; each fitted model's
    parameters with their jackknife errors and its residual; each closure's half-sample
    ratio on Jeffery's fibres."""
    closures = [str(c) for c in ds.closure.values]
    head = ("| variant | E/(eta gamma_dot) | " + " | ".join(f"a4 error {c}" for c in closures)
            + " | a4 SE | " + " | ".join(f"stiffness error {c}" for c in closures)
            + " |\n|" + "---|" * (3 + 2 * len(closures)) + "\n")
    rows = []
    for v, e, d in _per_ensemble(ds):
        err = d.a4_closure_error.mean("time")
        ref = d.stiffness.sel(average="voigt")
        rel = (np.abs(d.stiffness - ref) / ref).max(dim=("time", "modulus"))
        rows.append(f"| {v} | {e} | " + " | ".join(f"{float(err.sel(closure=c)):.2g}"
                                                  for c in closures)
                    + f" | {float(d.a4_se.mean()):.2g} | "
                    + " | ".join(f"{float(rel.sel(average=c)):.2%}" for c in closures) + " |")
    fits = ("| variant | E/(eta gamma_dot) | " + " | ".join(ds.model.values)
            + " |\n|" + "---|" * (2 + ds.sizes["model"]) + "\n")
    frows = []
    for v, e, d in _per_ensemble(ds):
        rms_se = float(np.sqrt((d.a_se**2).mean()))
        cells = []
        for m in d.model.values:
            par = d.fit_parameter.sel(model=m)
            vals = [f"{p} = {float(par.sel(parameter=p, estimate='value')):.3g} +- "
                    f"{float(par.sel(parameter=p, estimate='se')):.2g}"
                    for p in PARAMETERS
                    if np.isfinite(float(par.sel(parameter=p, estimate="value")))]
            cells.append(", ".join(vals) + f"; rms {float(d.fit_rms.sel(model=m)) / rms_se:.2g}"
                         " SE")
        frows.append(f"| {v} | {e} | " + " | ".join(cells) + " |")
    half = ("| variant | E/(eta gamma_dot) | " + " | ".join(closures) + " | twin error |\n|"
            + "---|" * (3 + len(closures)) + "\n")
    hrows = []
    for v, e, d in _per_ensemble(ds):
        twin = d.a4_twin_error.mean("time")
        hrows.append(f"| {v} | {e} | " + " | ".join(
            f"{float(d.a4_half_error.sel(closure=c).mean('time') / twin):.3g}"
            for c in closures) + f" | {float(twin):.2g} |")
    return ("Closure error: the mean over frames of max |closure(a2) - a4| on the ensemble's "
            "own moments, beside the sampled a4's standard error; stiffness error: the "
            "largest relative error of E11 and E22 over frames, Advani-Tucker with the "
            "closure against the sample mean of Eq. 4.12.\n\n" + head + "\n".join(rows)
            + "\n\nFitted parameters (linearised jackknife standard errors) and the rms "
            "residual in rms Monte Carlo standard errors of a_ij:\n\n" + fits
            + "\n".join(frows) + "\n\nEach closure on Jeffery's exact fibres from the "
            "ensemble's start, split into two halves: the mean over frames of max |closure("
            "a2 of one half) - a4 of the other|, over the mean twin error max |a4 of one half "
            "- a4 of the other| (given beside):\n\n" + half + "\n".join(hrows) + "\n")


#: book snippets made from the artifact: ``_generated/fig_tensor_models_<key>.md``
SNIPPETS = {"closing": closing}


def _stiffness_panel(ax: Any, t: NDArray[np.float64], d: xr.Dataset) -> None:
    """E11 (solid) and E22 (dotted) of the straight-fibre part: the Voigt and Reuss
    averages of the ensemble's aggregates (black and grey, the band between them shaded)
    and Advani-Tucker with each closure's a4 of the ensemble's a2 (a colour per closure)."""
    s = d.stiffness
    for modulus, ls in (("E11", "-"), ("E22", ":")):
        first = modulus == "E11"
        voigt = s.sel(average="voigt", modulus=modulus).values
        reuss = s.sel(average="reuss", modulus=modulus).values
        ax.fill_between(t, reuss, voigt, color="0.88", lw=0)
        ax.plot(t, voigt, color="k", ls=ls, lw=1.2,
                label="Voigt (Eq. 4.12)" if first else "E22 dotted, E11 solid")
        ax.plot(t, reuss, color="0.5", ls=ls, lw=1.2, label="Reuss" if first else "_")
        for k, c in enumerate(d.closure.values):
            ax.plot(t, s.sel(average=c, modulus=modulus), color=st.series(k), ls=ls,
                    lw=0.9, label=f"closure {c}" if first else "_")


#: the three panels of an ensemble: Jeffery's tensor equation with each closure, the fitted
#: models, the part's moduli from a2
KINDS = ("$a_{11}$: tensor eq.", "$a_{11}$: fitted", "modulus / $E_m$")
#: line styles of the fitted models (their colours repeat the closures', in another panel)
FIT_LINESTYLES = ("--", "-.", ":")


def render(ds: xr.Dataset, paths: list[str]) -> None:
    """Per ensemble (rows) and variant (columns, side by side): a11 against Jeffery's
    tensor equation with each closure, a11 against the fitted models, and the part's
    E11, E22 from a2 with each closure between the Voigt and Reuss averages."""
    t = ds.time.values
    cases, variants = list(ds.case.values), list(ds.variant.values)
    with st.rc():
        fig, axes = st.figure(len(cases) * len(KINDS), len(variants),
                              height=1.8 * len(cases) * len(KINDS) + 1.6, sharex=True,
                              sharey="row")
        for i, case in enumerate(cases):
            for j, v in enumerate(variants):
                d = ds.sel(case=case, variant=v)
                top, mid, low = (axes[len(KINDS) * i + r, j] for r in range(len(KINDS)))
                y, e = d.a.sel(component="11").values, d.a_se.sel(component="11").values
                for ax in (top, mid):
                    st.variant_band(ax, t, y, e, str(v), color="k",
                                    label="ensemble $a_{11}$")
                top.plot(t, d.a_jeffery_fibres.sel(component="11"),
                         **st.jeffery("eq_2_8", with_label=False), label="Jeffery's fibres")
                for k, c in enumerate(ds.closure.values):
                    top.plot(t, d.a_tensor.sel(closure=c, component="11"),
                             color=st.series(k), lw=0.9, label=f"closure {c}")
                for k, m in enumerate(ds.model.values):
                    mid.plot(t, d.a_fit.sel(model=m, component="11"), color=st.series(k),
                             ls=FIT_LINESTYLES[k % len(FIT_LINESTYLES)], lw=1.4,
                             label=f"fitted {m}")
                _stiffness_panel(low, t, d)
                top.set_title(f"{v}, {st.stiffness_label(float(d.fibre_stiffness))}",
                              loc="left")
                if j == 0:
                    for ax, kind in zip((top, mid, low), KINDS, strict=True):
                        ax.set_ylabel(kind)
        for ax in axes[-1]:
            ax.set_xlabel(st.TIME)
        st.legend_below(fig, ncol=3)
        st.save(fig, paths)
