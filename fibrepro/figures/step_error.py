"""The numerical error of an ensemble figure's numbers, from the published dt check.

The dt check (:mod:`fibrepro.numerics.dt_check`, target ``dt_check``) measures every
number of an ensemble figure's ``measure(ds)`` for the thesis variant at two steps, the
ensembles' ``thesis_dt`` and ``numerics.dt_check.thesis_dt``, from the same fibres.
Its published artifact (``benchmarks/results/dt_check.nc``, committed: a rerun of the
thesis-resolution ensembles at a second step is too slow for every build) is an input of
every ensemble figure's rule; :func:`attach` copies the figure's rows into the figure's
artifact, :func:`apply` turns them into each number's numerical error
``num = |q(dt_1) - q(dt_2)|``, the measured difference itself (no Richardson factor: the
thesis variant's folding fibres are not in the range where its first order holds, so no
order can shrink it), and :func:`settle` takes each finding's *converged* from the error
of its estimate (:func:`fibrepro.figures.common.converged_from`).

A number gets an error only where the check applies to it: the check was made with this
build's ``rod_chain`` and ``ensembles`` sections (the steps apart), one of its two steps
is this build's step for the number's case, that case was rerun, and the check's value at
that step is this build's value (else the published check is stale). Everywhere else
``num`` stays 0 and ``num_from`` says why it is not estimated. The corrected variant's
numbers take theirs from the tolerance check (:mod:`fibrepro.numerics.tol_check`, the
build's own subsample rerun at a finer tolerance; :func:`attach_tolerance`), where the
figure's rule has it.
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Mapping, Sequence
from types import ModuleType
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.figures.common import Finding, Measured, Quantity, converged_from

#: the start of ``num_from`` for a corrected number whose error the tolerance check
#: measured (:func:`fibrepro.numerics.tol_check.quantity` writes it; defined here, where
#: :func:`settle` reads it, so that reading an artifact does not import the shard runner)
FROM_TOLERANCE = "tolerance check"

__all__ = ["FROM_CHECK", "PUBLISHED", "apply", "attach", "attach_tolerance", "settle"]

#: the published dt check, relative to the repository root
PUBLISHED = "benchmarks/results/dt_check.nc"
#: the start of ``num_from`` for a number whose error the dt check measured
FROM_CHECK = "dt check"
#: the artifact attribute that holds why the check does not apply (empty: it applies)
STATUS = "step_error_status"
#: which of the check's two runs is at this build's steps ("ensembles" or "check")
COLUMN = "step_error_column"
#: what a corrected-variant number of a figure without the tolerance check says
CORRECTED = ("not estimated: this figure has no tolerance check of the corrected variant "
             "(numerics.tolerance_check.skip)")
#: relative agreement of this build's number with the check's at the same step
SAME = 1.0e-9


def _ensembles_without_steps(ensembles: Mapping[str, Any]) -> dict[str, Any]:
    out = json.loads(json.dumps(ensembles))
    out["cases"] = [{k: v for k, v in c.items() if k != "thesis_dt"} for c in out["cases"]]
    return out


def _status(check: xr.Dataset | None, config: Mapping[str, Any]) -> str:
    """Why the published check does not apply to a build of ``config`` ("" if it does)."""
    if check is None:
        return f"not estimated: no published dt check ({PUBLISHED})"
    if "refined" not in check or "step_of_quantity" not in check:
        return ("not estimated: the published dt check predates its per-number rows "
                "(rerun the check)")
    made = json.loads(check.attrs["config"])
    if made["rod_chain"] != json.loads(json.dumps(config["rod_chain"])) or \
            _ensembles_without_steps(made["ensembles"]) != \
            _ensembles_without_steps(config["ensembles"]):
        return ("not estimated: the published dt check was made with other rod_chain or "
                "ensembles settings than this build's")
    return ""


def _column(check: xr.Dataset, config: Mapping[str, Any], cases: Sequence[str]) -> str:
    """The check's run at this build's thesis steps for ``cases``, or "" if neither."""
    build = {_case_label(c): float(c["thesis_dt"]) for c in config["ensembles"]["cases"]}
    made = dict(zip(map(str, check.case.values), map(float, check.thesis_dt.values),
                    strict=True))
    dt = float(check.attrs["check_dt"])
    if all(np.isclose(build[c], made[c], rtol=1e-12, atol=0) for c in cases):
        return "ensembles"
    if all(np.isclose(build[c], dt, rtol=1e-12, atol=0) for c in cases):
        return "check"
    return ""


def _case_label(case: Mapping[str, Any]) -> str:
    """A configured case's label (:func:`fibrepro.ensemble.design.case_id`)."""
    from fibrepro.ensemble.design import case_id

    return case_id(float(case["stiffness"]))


def attach(ds: xr.Dataset, check: xr.Dataset | None, config: Mapping[str, Any],
           figure: str, cases: Sequence[str]) -> xr.Dataset:
    """``ds`` (figure ``figure``'s artifact, reading the thesis variant's ``cases``) with
    the dt check's rows of that figure: ``step_error_quantity`` (the ``measure`` name
    without ``thesis/``), ``step_error_value`` and ``step_error_step`` (row x run) and
    ``step_error_refined`` (1 where the number's case was rerun); the attributes
    :data:`STATUS` (why the check does not apply, "" if it does) and :data:`COLUMN`."""
    ds = ds.copy()
    status = _status(check, config)
    column = "" if status else _column(check, config, cases)
    if not status and not column:
        status = ("not estimated: neither step of the published dt check is this build's "
                  "step")
    ds.attrs.update({STATUS: status, COLUMN: column})
    if status:
        return ds
    rows = np.flatnonzero(check.figure_of_quantity.values == figure)
    sel = check.isel(quantity=rows)
    row = ("step_error_row", np.arange(rows.size))
    ds["step_error_quantity"] = (row[0], sel.quantity_name.values.astype(str),
                                 {"long_name": "dt check: measured number (thesis variant)",
                                  "units": "1 (text)"})
    ds["step_error_value"] = ((row[0], "step_error_run"), sel.value.values,
                              {"long_name": "dt check: the number at each run's step",
                               "units": "units of the number"})
    ds["step_error_step"] = ((row[0], "step_error_run"), sel.step_of_quantity.values,
                             {"long_name": "dt check: the thesis variant's step of each run "
                                           "(NaN: the number's cases have several)",
                              "units": "1/gamma_dot"})
    ds["step_error_refined"] = (row[0], sel.refined.values.astype(np.int8),
                                {"long_name": "dt check: the number's ensembles were rerun",
                                 "units": "1"})
    runs = list(check.step.values.astype(str))
    return ds.assign_coords(
        step_error_row=(*row, {"long_name": "dt check row", "units": "1"}),
        step_error_run=("step_error_run", runs, {"long_name": "dt check run",
                                                 "units": "1 (text)"}))


def attach_tolerance(ds: xr.Dataset, module: ModuleType, sections: Mapping[str, Any],
                     ensembles: Mapping[tuple[str, str], xr.Dataset],
                     refined: Mapping[str, xr.Dataset] | None) -> xr.Dataset:
    """``ds`` (figure ``module``'s artifact) with the tolerance check's rows of its
    corrected numbers (:func:`fibrepro.numerics.tol_check.differences`) when
    ``refined`` holds the refined subsample shards, else with the attribute saying
    there is none (:data:`CORRECTED`)."""
    from fibrepro.numerics import tol_check

    if refined is None:
        return ds.assign_attrs({tol_check.STATUS: CORRECTED})
    return tol_check.attach(ds, *tol_check.differences(module, sections, ensembles, refined))


def _has_tolerance(ds: xr.Dataset) -> bool:
    """Whether ``ds`` carries the tolerance check's rows."""
    return "tolerance_quantity" in ds


def _same(a: float, b: float) -> bool:
    return bool(np.isclose(a, b, rtol=SAME, atol=0.0, equal_nan=True))


def _one(q: Quantity, name: str, ds: xr.Dataset) -> Quantity:
    names = list(ds.step_error_quantity.values.astype(str))
    if name not in names:
        return q._replace(num_from="not estimated: the dt check has no such number")
    k = names.index(name)
    if not int(ds.step_error_refined.values[k]):
        return q._replace(num_from="not estimated: the dt check did not rerun this "
                                   "ensemble (already at the check's step)")
    runs = list(ds.step_error_run.values.astype(str))
    here = runs.index(ds.attrs[COLUMN])
    values = ds.step_error_value.values[k]
    if not _same(q.value, float(values[here])):
        return q._replace(num_from=f"not estimated: the published dt check is stale (its "
                                   f"value {float(values[here]):.6g} at this step, this "
                                   f"build's {q.value:.6g})")
    other = float(values[1 - here])
    steps = " and ".join(f"dt = {s:g}" for s in ds.step_error_step.values[k]
                         if np.isfinite(s)) or "the two steps"
    return q._replace(num=abs(other - q.value),
                      num_from=f"{FROM_CHECK}: the difference between {steps}")


def apply(measured: Measured, ds: xr.Dataset) -> Measured:
    """``measured`` with each rod-chain number's numerical error and its source.

    ``ds`` without :data:`STATUS` (not an ensemble figure's artifact) leaves ``measured``
    as it is. The thesis variant's numbers take ``num`` from the attached dt check where
    it applies (module docstring), else ``num_from`` says why not; the corrected
    variant's from the attached tolerance check
    (:func:`fibrepro.numerics.tol_check.quantity`); numbers of no variant are left alone.
    """
    from fibrepro.numerics import tol_check

    if STATUS not in ds.attrs:
        return measured
    status = str(ds.attrs[STATUS])
    out = {}
    for key, q in measured.items():
        variant, _, name = key.partition("/")
        if not name:
            out[key] = q
        elif variant == "thesis":
            out[key] = q._replace(num_from=status) if status else _one(q, name, ds)
        else:
            out[key] = (tol_check.quantity(q, name, ds) if tol_check.STATUS in ds.attrs
                        else q._replace(num_from=CORRECTED))
    return out


def settle(found: Sequence[Finding], ds: xr.Dataset) -> list[Finding]:
    """The findings of an ensemble figure with *converged* from their estimate's dt-check
    or tolerance-check error (``converged_from``; a finding the judge marks ``n/a``,
    with no integration behind it, stays so), and "not estimated" on a rod-chain estimate
    that carries no source (one ``judge`` combined from several numbers); others
    unchanged."""
    if STATUS not in ds.attrs:
        return list(found)
    out = []
    for f in found:
        q = f.estimate
        if q.num_from.startswith((FROM_CHECK, FROM_TOLERANCE)):
            if f.converged != "n/a":  # n/a: no integration behind it (a start value)
                f = dataclasses.replace(f, converged=converged_from(q))
        elif f.variant != "-" and not q.num_from:
            plain = f.variant != "thesis" and not _has_tolerance(ds)
            f = dataclasses.replace(f, estimate=q._replace(
                num_from=CORRECTED if plain else
                "not estimated: the estimate combines several measured numbers"))
        out.append(f)
    return out
