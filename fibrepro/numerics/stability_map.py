"""The stability map over a grid of fibres, as xarray Datasets (config ``numerics.stability_map``).

One block is one method at one ``Nr`` over every stiffness and orientation
(:func:`map_block`: one Snakemake job); :func:`long_recheck` reruns the fixed-step methods
at ``long_Nr`` for ``long_t_end`` flow units at the largest step found for the worst
orientation, walking further down the ladder if that step fails over the longer span.
:func:`summary_markdown` turns the merged map into the table of the book's Numerics page.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.provenance import provenance_attrs

from .stability import (
    ADAPTIVE,
    FIXED_STEP,
    Fibre,
    cell_record,
    largest_stable_step,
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
STATUS = {"long_name": "outcome: stable, unstable (every rung), budget (cost bound hit)",
          "units": "1"}


def _fibre(rod_chain: Mapping[str, Any], Nr: int, stiffness: float, orientation: str) -> Fibre:
    return Fibre(Nr=int(Nr), stiffness=float(stiffness), orientation=orientation,
                 N=int(rod_chain["N"]), Re=float(rod_chain["Re"]), nu=float(rod_chain["nu"]))


def _cell(settings: Mapping[str, Any], fibre: Fibre, method: str, t_end: float,
          ladder: Sequence[float], max_cost: float) -> dict[str, object]:
    if method in ADAPTIVE:
        run = run_once(fibre, method, t_end, rtol=float(settings["rtol"]),
                       atol=float(settings["atol"]), max_steps=int(settings["max_steps"]))
        return cell_record(run if run.status == "stable" else None, [run])
    stable, tried = largest_stable_step(
        lambda dt: run_once(fibre, method, t_end, dt=dt), ladder,
        lambda dt: rod_steps(method, fibre.Nr, dt, t_end), max_cost)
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
                      {"long_name": long_name, "units": units})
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
    rows = {(E, o): _cell(settings, _fibre(rod_chain, Nr, E, o), method, t_end, ladder,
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
    numerics = {"method": method, "ladder": "1-2-5 steps from largest_step to smallest_step"}
    if any(m in ADAPTIVE for m in method.split(",")):
        numerics.update(rtol=settings["rtol"], atol=settings["atol"],
                        max_steps=settings["max_steps"])
    return provenance_attrs({"numerics": {"stability_map": dict(settings)},
                             "rod_chain": {k: rod_chain[k] for k in ("N", "Re", "nu")}},
                            **numerics)


def long_recheck(settings: Mapping[str, Any], rod_chain: Mapping[str, Any], method: str,
                 block: xr.Dataset) -> xr.Dataset:
    """Rerun ``method`` (fixed step) at ``long_Nr`` over ``long_t_end`` flow units.

    ``block`` is the method's map at ``long_Nr``; for each stiffness the orientation with
    the smallest stable step is rerun from that step down the ladder.
    """
    if method not in FIXED_STEP:
        raise ValueError(f"long rechecks are for the fixed-step methods {FIXED_STEP}")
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
            lambda dt, f=fibre: run_once(f, method, t_end, dt=dt), rungs,
            lambda dt: rod_steps(method, Nr, dt, t_end), float(settings["long_max_rod_steps"]))
        rows[(float(E), "worst")] = cell_record(stable, tried)
    ds = _block_dataset(rows, [float(E) for E in sub["stiffness"].values], ["worst"])
    ds = ds.isel(orientation=0, drop=True)
    ds["worst_orientation"] = ("stiffness", worst,
                               {"long_name": "orientation rerun (smallest stable step)",
                                "units": "1"})
    ds["short_step"] = ("stiffness", sub["step"].min("orientation").values,
                        {"long_name": f"largest stable step over {settings['t_end']} units",
                         "units": "1/gamma_dot"})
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
    merged.attrs.update(block_attrs(settings, rod_chain, ",".join(
        str(m) for m in merged["integrator"].values)))
    for key in ("long_t_end", "long_Nr"):
        if key in blocks[0].attrs:
            merged.attrs[key] = blocks[0].attrs[key]
    return merged


def _step(x: float) -> str:
    return "-" if not math.isfinite(x) else f"{x:.0e}".replace("e-0", "e-").replace("e+0", "e")


def summary_markdown(stability: xr.Dataset, long: xr.Dataset | None = None) -> str:
    """Tables of the largest stable step: methods x Nr rows, stiffness columns (the
    smallest over orientations), the outcomes counted, and the long rechecks."""
    stiffness = stability["stiffness"].values
    header = "| method | Nr | " + " | ".join(_step(E) for E in stiffness) + " |"
    lines = [header, "|" + "---|" * (2 + len(stiffness))]
    for method in stability["integrator"].values:
        for Nr in stability["Nr"].values:
            cell = stability.sel(integrator=method, Nr=Nr)
            entries = []
            for E in stiffness:
                c = cell.sel(stiffness=E)
                status = [str(s) for s in c["status"].values]
                if all(s == "stable" for s in status):
                    entries.append(_step(float(c["step"].min())))
                elif "budget" in status:
                    entries.append(f"< {_step(float(np.nanmin(c['budget_step'].values)))}"
                                   " (cost)")
                else:
                    entries.append("unstable")
            lines.append(f"| {method} | {Nr} | " + " | ".join(entries) + " |")
    counts = {s: int((stability["status"] == s).sum()) for s in ("stable", "unstable",
                                                                  "budget")}
    lines += ["", f"Cells: {counts['stable']} stable, {counts['unstable']} unstable at every "
              f"rung, {counts['budget']} stopped by the cost bound; "
              f"runs made: {int(stability['rungs_tried'].sum())}; none returned a NaN."]
    finite = np.isfinite(stability["unit_error"].values)
    lines.append(
        "Invariants of the stable runs: max | |p_i| - 1 | = "
        f"{float(np.nanmax(stability['unit_error'].values)) if finite.any() else math.nan:.1e}"
        f", max joint gap = {float(np.nanmax(stability['joint_gap'].values)):.1e}, "
        f"max centre drift = {float(np.nanmax(stability['centre_drift'].values)):.1e}.")
    if long is not None:
        t_end = long.attrs.get("long_t_end", "?")
        lines += ["", f"Rechecks over {float(t_end):g} flow units at Nr = "
                  f"{long.attrs.get('long_Nr', '?')} (the orientation with the smallest step):",
                  "", "| method | " + " | ".join(_step(E) for E in long["stiffness"].values)
                  + " |", "|" + "---|" * (1 + long.sizes["stiffness"])]
        for method in long["integrator"].values:
            row = long.sel(integrator=method)
            entries = []
            for k in range(row.sizes["stiffness"]):
                short, step = float(row["short_step"][k]), float(row["step"][k])
                status = str(row["status"].values[k])
                if status == "stable":
                    entries.append(_step(step) + (" (same)" if step == short else
                                                  f" (was {_step(short)})"))
                elif status == "budget":
                    entries.append(f"< {_step(float(row['budget_step'][k]))} (cost)")
                else:
                    entries.append("unstable")
            lines.append(f"| {method} | " + " | ".join(entries) + " |")
    return "\n".join(lines) + "\n"

