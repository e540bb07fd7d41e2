"""The stability map over a grid of fibres, as xarray Datasets (config ``numerics.stability_map``).

One block is one method at one ``Nr`` over every stiffness and orientation
(:func:`map_block`: one Snakemake job); :func:`long_recheck` reruns the fixed-step methods
at ``long_Nr`` for ``long_t_end`` flow units at the largest step found for the worst
orientation, walking further down the ladder if that step fails over the longer span.
:mod:`.stability_tables` turns the merged map into the tables of the book's Numerics page.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.artifacts import NAN_MEANS
from fibrepro.provenance import provenance_attrs

from .stability import (
    Fibre,
    MapIntegrator,
    cell_record,
    largest_stable_step,
    map_integrator,
    rod_steps,
    run_once,
    step_ladder,
)

#: the map's variables: (long_name, units)
FIELDS: dict[str, tuple[str, str]] = {
    "step": ("largest stable step on the ladder (adaptive: mean step of the run)",
             "1/gamma_dot"),
    "smallest_unstable_step": ("smallest ladder step that went unstable", "1/gamma_dot"),
    "earliest_blow_up": ("earliest time an unstable run stopped", "1/gamma_dot"),
    "budget_step": ("largest ladder step not run for its cost (NaN if none)", "1/gamma_dot"),
    "t_reached": ("time reached by the stable run", "1/gamma_dot"),
    "n_steps": ("accepted steps of the stable run", "1"),
    "n_rhs": ("right-hand-side evaluations of the stable run", "1"),
    "unit_error": ("max | |p_i| - 1 | (adaptive: before each projection)", "1"),
    "joint_gap": ("max gap between neighbouring rod ends at the end", "fibre radii"),
    "centre_drift": ("drift of the centre of mass from the origin", "fibre radii"),
    "rungs_tried": ("runs made for the cell", "1"),
    "wall_s": ("wall time of all the cell's runs (indicative)", "s"),
}
#: what a NaN means in the fields that have none in some cells (a whole block may have none)
NAN_MEANING = {
    "step": "no ladder step was stable",
    "smallest_unstable_step": "no ladder step went unstable",
    "earliest_blow_up": "no run went unstable",
    "budget_step": "every ladder step was run",
    "t_reached": "no stable run",
    "n_steps": "no stable run",
    "n_rhs": "no stable run",
    "unit_error": "no stable run",
    "joint_gap": "no stable run",
    "centre_drift": "no stable run",
}
STATUS = {"long_name": "outcome: stable, unstable (every rung), budget (cost bound hit)",
          "units": "1"}


def _fibre(rod_chain: Mapping[str, Any], Nr: int, stiffness: float, orientation: str) -> Fibre:
    return Fibre(Nr=int(Nr), stiffness=float(stiffness), orientation=orientation,
                 N=int(rod_chain["N"]), Re=float(rod_chain["Re"]), nu=float(rod_chain["nu"]))


def _cell(settings: Mapping[str, Any], fibre: Fibre, chosen: MapIntegrator, t_end: float,
          ladder: Sequence[float], max_cost: float) -> dict[str, object]:
    if not chosen.fixed_step:
        run = run_once(fibre, chosen, t_end, max_steps=int(settings["max_steps"]))
        return cell_record(run if run.status == "stable" else None, [run])
    stable, tried = largest_stable_step(
        lambda dt: run_once(fibre, chosen, t_end, dt=dt), ladder,
        lambda dt: rod_steps(chosen, fibre.Nr, dt, t_end), max_cost)
    return cell_record(stable, tried)


def _block_dataset(rows: dict[tuple[float, str], dict[str, object]],
                   stiffness: Sequence[float], orientations: Sequence[str]) -> xr.Dataset:
    shape = (len(stiffness), len(orientations))
    data: dict[str, Any] = {}
    for name, (long_name, units) in FIELDS.items():
        values = np.full(shape, np.nan)
        for i, E in enumerate(stiffness):
            for j, o in enumerate(orientations):
                values[i, j] = float(rows[(float(E), o)][name])  # type: ignore[arg-type]
        data[name] = (("stiffness", "orientation"), values,
                      {"long_name": long_name, "units": units}
                      | ({NAN_MEANS: NAN_MEANING[name]} if name in NAN_MEANING else {}))
    status = np.array([[str(rows[(float(E), o)]["status"]) for o in orientations]
                       for E in stiffness])
    data["status"] = (("stiffness", "orientation"), status, STATUS)
    coords = {
        "stiffness": ("stiffness", np.asarray(stiffness, dtype=float),
                      {"long_name": "E / (eta gamma_dot)", "units": "1"}),
        "orientation": ("orientation", list(orientations),
                        {"long_name": "initial direction of the straight fibre", "units": "1"}),
    }
    return xr.Dataset(data, coords=coords)


def map_block(settings: Mapping[str, Any], rod_chain: Mapping[str, Any], method: str,
              Nr: int) -> xr.Dataset:
    """The map of one ``method`` at one ``Nr`` over every stiffness and orientation."""
    ladder = step_ladder(float(settings["largest_step"]), float(settings["smallest_step"]))
    stiffness = [float(E) for E in settings["stiffness"]]
    orientations = list(settings["orientations"])
    t_end = float(settings["t_end"])
    chosen = map_integrator(settings, method)
    rows = {(E, o): _cell(settings, _fibre(rod_chain, Nr, E, o), chosen, t_end, ladder,
                          float(settings["max_rod_steps"]))
            for E in stiffness for o in orientations}
    ds = _block_dataset(rows, stiffness, orientations)
    ds = ds.expand_dims(integrator=[method], Nr=[int(Nr)])
    ds["integrator"].attrs = {"long_name": "integrator", "units": "1"}
    ds["Nr"].attrs = {"long_name": "rods per fibre", "units": "1"}
    ds.attrs.update(block_attrs(settings, rod_chain, method))
    return ds


def block_attrs(settings: Mapping[str, Any], rod_chain: Mapping[str, Any], method: str
                ) -> dict[str, str]:
    numerics: dict[str, Any] = {"method": method,
                                "ladder": "1-2-5 steps from largest_step to smallest_step"}
    chosen = [map_integrator(settings, label) for label in method.split(",")]
    numerics["integrators"] = {c.label: {"variant": c.variant, **c.integrator.settings()}
                               for c in chosen}
    if not all(c.fixed_step for c in chosen):
        numerics["max_steps"] = settings["max_steps"]
    return provenance_attrs({"numerics": {"stability_map": dict(settings)},
                             "rod_chain": {k: rod_chain[k] for k in ("N", "Re", "nu")}},
                            **numerics)


def long_recheck(settings: Mapping[str, Any], rod_chain: Mapping[str, Any], method: str,
                 block: xr.Dataset) -> xr.Dataset:
    """Rerun ``method`` (fixed step) at ``long_Nr`` over ``long_t_end`` flow units.

    ``block`` is the method's map at ``long_Nr``; for each stiffness the orientation with
    the smallest stable step is rerun from that step down the ladder.
    """
    chosen = map_integrator(settings, method)
    if not chosen.fixed_step:
        raise ValueError(f"long rechecks are for the fixed-step integrators, not {method!r}")
    Nr = int(settings["long_Nr"])
    t_end = float(settings["long_t_end"])
    ladder = step_ladder(float(settings["largest_step"]), float(settings["smallest_step"]))
    sub = block.sel(integrator=method, Nr=Nr)
    rows, worst = {}, []
    for E in sub["stiffness"].values:
        steps = sub["step"].sel(stiffness=E)
        if bool(np.all(np.isnan(steps.values))):
            orientation = str(sub["orientation"].values[0])
            start = math.inf
        else:
            orientation = str(steps.idxmin("orientation").values)
            start = float(steps.min())
        worst.append(orientation)
        fibre = _fibre(rod_chain, Nr, float(E), orientation)
        rungs = [dt for dt in ladder if dt <= start * (1 + 1e-12)]
        stable, tried = largest_stable_step(
            lambda dt, f=fibre: run_once(f, chosen, t_end, dt=dt), rungs,
            lambda dt: rod_steps(chosen, Nr, dt, t_end), float(settings["long_max_rod_steps"]))
        rows[(float(E), "worst")] = cell_record(stable, tried)
    ds = _block_dataset(rows, [float(E) for E in sub["stiffness"].values], ["worst"])
    ds = ds.isel(orientation=0, drop=True)
    ds["worst_orientation"] = ("stiffness", worst,
                               {"long_name": "orientation rerun (smallest stable step)",
                                "units": "1"})
    ds["short_step"] = ("stiffness", sub["step"].min("orientation").values,
                        {"long_name": f"largest stable step over {settings['t_end']} units",
                         "units": "1/gamma_dot", NAN_MEANS: NAN_MEANING["step"]})
    ds = ds.expand_dims(integrator=[method])
    ds["integrator"].attrs = {"long_name": "integrator", "units": "1"}
    ds.attrs.update(block_attrs(settings, rod_chain, method))
    ds.attrs["long_t_end"] = str(t_end)
    ds.attrs["long_Nr"] = str(Nr)
    return ds


def merge_blocks(blocks: Sequence[xr.Dataset], settings: Mapping[str, Any],
                 rod_chain: Mapping[str, Any]) -> xr.Dataset:
    """The blocks (of :func:`map_block` or :func:`long_recheck`) as one Dataset, with the
    provenance of the whole map."""
    merged = xr.combine_by_coords(list(blocks), combine_attrs="override")
    merged.attrs = {}
    for variable in merged.variables.values():
        # a block read from disk carries its own string width (say '<U6' for "radau"),
        # which would truncate the other blocks' longer names when written
        variable.encoding = {}
    merged.attrs.update(block_attrs(settings, rod_chain, ",".join(
        str(m) for m in merged["integrator"].values)))
    for key in ("long_t_end", "long_Nr"):
        if key in blocks[0].attrs:
            merged.attrs[key] = blocks[0].attrs[key]
    return merged
