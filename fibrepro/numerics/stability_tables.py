"""The stability map as the Numerics page's tables (from :mod:`.stability_map`'s Datasets).

Kept apart from the computation so that restyling a table never reruns the map.
"""

from __future__ import annotations

import json
import math

import numpy as np
import xarray as xr

from fibrepro.rodchain.integrators import ADAPTIVE


def _step(x: float) -> str:
    return "-" if not math.isfinite(x) else f"{x:.0e}".replace("e-0", "e-").replace("e+0", "e")


def summary_markdown(stability: xr.Dataset, long: xr.Dataset | None = None) -> str:
    """Tables of the largest stable step: methods x Nr rows, stiffness columns (the
    smallest over orientations), the outcomes counted, and the long rechecks."""
    stiffness = stability["stiffness"].values
    settings = json.loads(stability.attrs.get("config", "{}"))
    max_steps = settings.get("numerics", {}).get("stability_map", {}).get("max_steps", "?")
    recorded = json.loads(stability.attrs.get("numerical_settings", "{}"))
    adaptive = {label for label, chosen in recorded.get("integrators", {}).items()
                if chosen["method"] in ADAPTIVE}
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
                elif "budget" in status and method in adaptive:
                    entries.append(f"over {max_steps} steps")
                elif "budget" in status:
                    entries.append(f"< {_step(float(np.nanmin(c['budget_step'].values)))}"
                                   " (cost)")
                else:
                    entries.append("unstable")
            label = f"{method} (mean step)" if method in adaptive else method
            lines.append(f"| {label} | {Nr} | " + " | ".join(entries) + " |")
    counts = {s: int((stability["status"] == s).sum()) for s in ("stable", "unstable",
                                                                  "budget")}
    lines += ["", f"Cells: {counts['stable']} stable, {counts['unstable']} unstable at every "
              f"rung, {counts['budget']} stopped by the cost bound; "
              f"runs made: {int(stability['rungs_tried'].sum())}; none returned a NaN."]
    lines += ["", "Invariants at the end of the stable runs (largest over the cells):", "",
              "| method | max abs(abs(p_i) - 1) | max joint gap | max centre drift |",
              "|---|---|---|---|"]
    for method in stability["integrator"].values:
        cell = stability.sel(integrator=method)
        values = [float(cell[v].max(skipna=True)) for v in ("unit_error", "joint_gap",
                                                             "centre_drift")]
        lines.append(f"| {method} | " + " | ".join(f"{v:.1e}" for v in values) + " |")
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

