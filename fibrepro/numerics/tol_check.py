"""The corrected variant's numerical error: a subsample of its ensembles at a finer tolerance.

The corrected variant's ensembles run adaptive Radau IIA at ``ensembles.corrected``'s
``rtol`` and ``atol``. Every ensemble build also reruns a seeded subsample of them, the
first ``numerics.tolerance_check.fibres`` simulated fibres of each case (the same initial
directions, the first shard of :func:`check_sections`), at both tolerances divided by
``numerics.tolerance_check.ratio`` (rule ``tol_check_shard``). Each ensemble figure then
computes its ``measure(ds)`` on that subsample twice, once with the build's own runs of
those fibres and once with the refined runs (:func:`differences`), and the change of each
corrected number is its numerical error (:func:`num`):

``num = max_s |q_s(tol / r) - q_s(tol)| / (1 - 1/r)``

over three subsets ``s`` of the subsample (:data:`SUBSETS`: all of it and each half of
its fibres, mirror images with their originals), with Richardson's factor for an error
proportional to the tolerance (:class:`fibrepro.figures.common.Quantity`).

Why a subsample suffices: the two runs hold the same fibres, so their difference carries
none of the sample's own Monte Carlo noise; for a number that averages over fibres, its
change over the whole ensemble is the mean of the fibres' changes, which the subsample's
mean estimates without bias. Its spread from subsample to subsample is what the two
halves show: for a mean, the whole subsample's change is the mean of the halves' and so
at most the larger of them; taking the largest of the three covers a subsample whose
fibres happen to change less than the rest, within that spread. A number that is not a
mean (an extreme over time, a count, a fitted slope, a jackknifed constant) is measured
by the same ``measure`` on fewer fibres; its change is a first-order estimate of the
whole ensemble's (the delta method), not a bound.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Mapping, Sequence
from types import ModuleType
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.ensemble.merge import mirror_completion
from fibrepro.figures.common import Measured, Quantity
from fibrepro.figures.step_error import FROM_TOLERANCE

__all__ = ["FROM_TOLERANCE", "RUNS", "SUBSETS", "attach", "check_sections",
           "differences", "num", "quantity", "refined_ensemble", "skip_errors",
           "subsample", "subset_fibres"]

#: the variant whose tolerance is refined
VARIANT = "corrected"
#: the subsets of the subsample each number is measured on
SUBSETS = ("all", "first half", "second half")
#: the two runs of the subsample: the build's tolerance and the refined one
RUNS = ("build", "refined")
#: the artifact attribute that says why the check does not apply ("": it applies)
STATUS = "tolerance_status"


def skip_errors(skip: Sequence[str], ensemble_figures: Sequence[str]) -> list[str]:
    """One message per name in ``numerics.tolerance_check.skip`` that is not one of
    ``ensemble_figures`` (the figures computed from merged ensembles, which alone have a
    check to skip): such a name would skip nothing, and a misspelt figure would keep its
    check."""
    return [f"numerics.tolerance_check.skip: {name!r} is invalid: it is not a figure "
            f"computed from ensembles (accepted: {', '.join(ensemble_figures)})"
            for name in skip if name not in ensemble_figures]


def check_sections(sections: Mapping[str, Any], tolerance: Mapping[str, Any]
                   ) -> dict[str, Any]:
    """One ensemble's sections (:func:`fibrepro.ensemble.design.ensemble_sections`) for
    the refined subsample: ``shard_size`` the subsample's ``fibres``, or all the corrected
    variant's simulated fibres where it has fewer (so that shard 0 holds the first
    simulated fibres), and the corrected variant's ``rtol`` and ``atol`` divided by
    ``ratio`` (``tolerance`` = ``numerics.tolerance_check``)."""
    ratio = float(tolerance["ratio"])
    if not ratio > 1.0:
        raise ValueError(f"numerics.tolerance_check.ratio must be > 1, got {ratio}")
    out = copy.deepcopy(dict(sections))
    ens = out["ensembles"]
    simulated = int(ens["n_fibres"]) // (2 if ens["mirror_pairs"] else 1)
    ens["shard_size"] = min(int(tolerance["fibres"]), simulated)
    ens["corrected"] = {**ens["corrected"], "rtol": float(ens["corrected"]["rtol"]) / ratio,
                        "atol": float(ens["corrected"]["atol"]) / ratio}
    return out


def _labels(build: xr.Dataset, k: int) -> np.ndarray:
    """The build ensemble's fibre labels of the subsample of ``k`` simulated fibres:
    ``0 .. k-1`` and, for mirror pairs, their images ``n/2 .. n/2 + k - 1``."""
    first = np.arange(k)
    if not bool(build.attrs["paired"]):
        return first
    return np.r_[first, first + int(build.attrs["n_fibres"]) // 2]


def subsample(build: xr.Dataset, k: int) -> xr.Dataset:
    """The build's merged ensemble restricted to its first ``k`` simulated fibres (and
    their mirror images), pairs kept in the ensemble's order (originals, then images)."""
    want = _labels(build, k)
    missing = np.setdiff1d(want, build.fibre.values)
    if missing.size:
        raise ValueError(f"the {build.attrs.get('case')} ensemble lacks fibres "
                         f"{missing[:5]} of the tolerance subsample (k = {k})")
    return build.sel(fibre=want)


def refined_ensemble(shard: xr.Dataset, build: xr.Dataset) -> xr.Dataset:
    """The refined shard (fibres ``0 .. k-1`` at the finer tolerance) as an ensemble
    laid out like :func:`subsample` of ``build``: mirror images appended under the
    build's labels, the build's attributes with the shard's numerical settings.
    ValueError if the shard's fibres are not the first ones or start elsewhere."""
    k = shard.sizes["fibre"]
    if not np.array_equal(shard.fibre.values, np.arange(k)):
        raise ValueError(f"the refined shard holds fibres {shard.fibre.values[:5]}..., "
                         f"expected 0..{k - 1}")
    base = subsample(build, k)
    if not np.array_equal(shard.p0.values, base.p0.values[:k]):
        raise ValueError("the refined shard starts from other directions than the build's "
                         "first fibres (another sample or seed)")
    out = shard
    if bool(build.attrs["paired"]):
        out = mirror_completion(shard, 2 * k).assign_coords(fibre=base.fibre.values)
    else:
        out = out.assign(simulated=("fibre", np.ones(k, bool)))
    out.attrs = {**build.attrs, "numerical_settings": shard.attrs["numerical_settings"],
                 "n_subsample": k}
    return out


def subset_fibres(k: int, paired: bool) -> dict[str, np.ndarray]:
    """Positions (into :func:`subsample`) of each of :data:`SUBSETS`: everything, the
    first ``k // 2`` simulated fibres and the rest, each with its mirror images."""
    first, second = np.arange(k // 2), np.arange(k // 2, k)
    if paired:
        first, second = np.r_[first, first + k], np.r_[second, second + k]
    return {"all": np.arange(2 * k if paired else k), "first half": first,
            "second half": second}


def _ratio(build: xr.Dataset, refined: xr.Dataset) -> float:
    a = json.loads(build.attrs["numerical_settings"])
    b = json.loads(refined.attrs["numerical_settings"])
    ratios = {a[key] / b[key] for key in ("rtol", "atol")}
    if len(ratios) != 1 or not min(ratios) > 1.0:
        raise ValueError(f"the refined runs are not at one smaller multiple of the build's "
                         f"tolerances: build {a}, refined {b}")
    return float(ratios.pop())


def _measure(module: ModuleType, sections: Mapping[str, Any],
             ensembles: Mapping[tuple[str, str], xr.Dataset], subset: str) -> Measured:
    """``measure(compute(...))`` of one subset, or nothing (its numbers NaN) where the
    figure refuses so few fibres (a jackknife whose groups do not divide them); the
    whole subsample must be measurable."""
    try:
        return module.measure(module.compute(sections, ensembles))
    except ValueError:
        if subset == SUBSETS[0]:
            raise
        return {}


def differences(module: ModuleType, sections: Mapping[str, Any],
                ensembles: Mapping[tuple[str, str], xr.Dataset],
                shards: Mapping[str, xr.Dataset]) -> tuple[list[str], np.ndarray, float, int]:
    """The corrected variant's numbers of one ensemble figure on the subsample.

    ``ensembles``: the figure's merged ensembles; ``shards``: the refined shard of each
    corrected case the figure reads. Returns the numbers' names (``measure``'s
    ``corrected/...`` keys without the prefix), their values ``(name, subset, run)``
    (:data:`SUBSETS`, :data:`RUNS`), the tolerance ratio and the subsample's ``k``.
    The thesis variant's ensembles are passed whole in every run (its numbers are not
    read here).
    """
    cases = sorted(c for v, c in ensembles if v == VARIANT)
    if sorted(shards) != cases:
        raise ValueError(f"refined shards for cases {sorted(shards)}, the figure reads "
                         f"the corrected variant's {cases}")
    sizes = {shards[c].sizes["fibre"] for c in cases}
    if len(sizes) != 1:
        raise ValueError(f"refined shards of different sizes {sorted(sizes)}")
    k = sizes.pop()
    runs = {"build": {c: subsample(ensembles[(VARIANT, c)], k) for c in cases},
            "refined": {c: refined_ensemble(shards[c], ensembles[(VARIANT, c)])
                        for c in cases}}
    ratios = {_ratio(ensembles[(VARIANT, c)], shards[c]) for c in cases}
    if len(ratios) != 1:
        raise ValueError(f"the refined shards use different tolerance ratios {ratios}")
    paired = bool(ensembles[(VARIANT, cases[0])].attrs["paired"])
    measured: dict[tuple[str, str], Measured] = {}
    for subset, pos in subset_fibres(k, paired).items():
        for run, subs in runs.items():
            given = {key: (subs[key[1]].isel(fibre=pos) if key[0] == VARIANT else ds)
                     for key, ds in ensembles.items()}
            measured[(subset, run)] = _measure(module, sections, given, subset)
    prefix = f"{VARIANT}/"
    names = [n for n in measured[(SUBSETS[0], RUNS[0])] if n.startswith(prefix)]
    nan = Quantity(float("nan"))
    values = np.array([[[measured[(s, r)].get(n, nan).value for r in RUNS] for s in SUBSETS]
                       for n in names], dtype=float).reshape(len(names), len(SUBSETS),
                                                             len(RUNS))
    return [n.removeprefix(prefix) for n in names], values, ratios.pop(), k


def attach(ds: xr.Dataset, names: Sequence[str], values: np.ndarray, ratio: float,
           k: int) -> xr.Dataset:
    """``ds`` (a figure artifact) with the tolerance check's rows: ``tolerance_quantity``
    (row), ``tolerance_value`` (row x subset x run) and the attributes :data:`STATUS`
    (""), ``tolerance_ratio`` and ``tolerance_fibres`` (simulated fibres of the
    subsample per case)."""
    ds = ds.copy()
    row = "tolerance_row"
    ds["tolerance_quantity"] = (row, np.array(names, dtype=str),
                                {"long_name": "tolerance check: measured number (corrected "
                                              "variant)", "units": "1 (text)"})
    ds["tolerance_value"] = ((row, "tolerance_subset", "tolerance_run"), values,
                             {"long_name": "tolerance check: the number on the subsample "
                                           "at the build's and the refined tolerance",
                              "units": "units of the number"})
    ds = ds.assign_coords(
        tolerance_row=(row, np.arange(len(names)), {"long_name": "tolerance check row",
                                                    "units": "1"}),
        tolerance_subset=("tolerance_subset", list(SUBSETS),
                          {"long_name": "fibres of the subsample", "units": "1 (text)"}),
        tolerance_run=("tolerance_run", list(RUNS), {"long_name": "tolerance of the run",
                                                     "units": "1 (text)"}))
    ds.attrs.update({STATUS: "", "tolerance_ratio": float(ratio), "tolerance_fibres": int(k)})
    return ds


def num(values: np.ndarray, ratio: float) -> float:
    """A number's numerical error from its ``(subset, run)`` values: the largest change
    over the subsets where it is measured at both tolerances, times ``1 / (1 - 1/ratio)``;
    NaN where the whole subsample does not give it at both."""
    values = np.asarray(values, dtype=float)
    change = np.abs(values[:, 1] - values[:, 0])
    if not np.isfinite(change[0]):
        return float("nan")
    return float(np.nanmax(change)) / (1.0 - 1.0 / float(ratio))


def quantity(q: Quantity, name: str, ds: xr.Dataset) -> Quantity:
    """``q`` (the corrected number ``name`` of figure artifact ``ds``) with its
    numerical error from the attached tolerance check, or ``num_from`` saying why not."""
    status = ds.attrs.get(STATUS)
    if status is None:
        return q._replace(num_from="not estimated: the artifact has no tolerance check")
    if status:
        return q._replace(num_from=str(status))
    names = list(ds.tolerance_quantity.values.astype(str))
    if name not in names:
        return q._replace(num_from="not estimated: the tolerance check has no such number")
    ratio, k = float(ds.attrs["tolerance_ratio"]), int(ds.attrs["tolerance_fibres"])
    err = num(ds.tolerance_value.values[names.index(name)], ratio)
    if not np.isfinite(err):
        return q._replace(num_from="not estimated: the tolerance check's subsample does "
                                   "not give this number at both tolerances")
    return q._replace(num=err, num_from=(
        f"{FROM_TOLERANCE}: {k} simulated fibres per case at tol/{ratio:g}, the largest "
        f"change over the subsample and its halves, x {1 / (1 - 1 / ratio):.3g}"))
