"""The thesis's claim on its time step (Sec. 3.1), decided on the stability map.

Sec. 3.1 chose ``dt = 1e-3`` as the largest step that kept the explicit scheme stable for
up to 1000 flow units. :func:`thesis_cases` maps the scheme of both variants at the
thesis's own fibres (config ``numerics.stability_map.thesis_cases``) and runs each at the
thesis's step; :func:`measure` and :func:`judge` state the verdict.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.figures.common import Finding, Measured, Quantity, all_of, below, by_variant

from .stability import Fibre, map_integrator, run_once
from .stability_map import map_block, merge_blocks

#: the thesis's step (Sec. 3.1 and Appendix A)
THESIS_DT = 1.0e-3
SCHEMES = {"thesis": "scheme-thesis", "corrected": "scheme-corrected"}
#: "equal to THESIS_DT" on the ladder: |log2(step / THESIS_DT)| below this
RUNG = 0.1


def thesis_cases(settings: Mapping[str, Any], rod_chain: Mapping[str, Any]) -> xr.Dataset:
    """The map of both variants' scheme at the thesis's fibres, plus a run of each at
    ``THESIS_DT`` (variable ``thesis_dt_status``)."""
    cases = settings["thesis_cases"]
    sub = {**settings, "stiffness": list(cases["stiffness"])}
    blocks = []
    for method in SCHEMES.values():
        for Nr in cases["Nr"]:
            block = map_block(sub, rod_chain, method, int(Nr))
            status = np.empty(block["status"].shape, dtype=object)
            for i, E in enumerate(block["stiffness"].values):
                for j, o in enumerate(block["orientation"].values):
                    fibre = Fibre(Nr=int(Nr), stiffness=float(E), orientation=str(o),
                                  N=int(rod_chain["N"]), Re=float(rod_chain["Re"]),
                                  nu=float(rod_chain["nu"]))
                    status[0, 0, i, j] = run_once(fibre, map_integrator(settings, method),
                                                  float(settings["t_end"]),
                                                  dt=THESIS_DT).status
            block["thesis_dt_status"] = (block["status"].dims, status.astype(str), {
                "long_name": f"outcome of a run at the thesis's dt = {THESIS_DT:g}",
                "units": "1"})
            blocks.append(block)
    return merge_blocks(blocks, sub, rod_chain)


def measure(ds: xr.Dataset) -> Measured:
    """Per variant: the runs at ``THESIS_DT`` and how many were unstable, and the smallest
    over the thesis's fibres and starts of the largest stable step on the ladder."""
    out: Measured = {"t_end": Quantity(float(ds["t_reached"].max()))}
    for variant, method in SCHEMES.items():
        if method not in ds["integrator"].values:
            continue
        cell = ds.sel(integrator=method)
        status = cell["thesis_dt_status"]
        out[f"{variant}/runs"] = Quantity(float(status.size))
        out[f"{variant}/unstable"] = Quantity(float((status != "stable").sum()))
        out[f"{variant}/smallest_stable_step"] = Quantity(float(
            cell["step"].where(cell["status"] == "stable").min()))
    return out


def judge(m: Measured) -> list[Finding]:
    """Sec. 3.1's claim, per variant: dt = 1e-3 is stable for every thesis fibre over the
    span, and the next larger rung (2e-3) is not stable for at least one."""
    out = []
    for v, q in by_variant(m).items():
        step = q["smallest_stable_step"]
        off = Quantity(abs(np.log2(step.value / THESIS_DT)))
        out.append(Finding(
            claim=(f"dt = {THESIS_DT:g} is the largest time step with stable solutions of "
                   f"the thesis's fibres for up to {m['t_end'].value:g} flow units "
                   "(Sec. 3.1)"),
            variant=v,
            verdict=all_of(below(q["unstable"], 0.5), below(off, RUNG)), estimate=step,
            criterion=(f"the explicit scheme at dt = {THESIS_DT:g} stable for every thesis "
                       f"fibre and start, and the smallest over them of the largest stable "
                       f"step on the 1-2-5 ladder equal to {THESIS_DT:g} (within "
                       f"{RUNG:g} of a factor 2 of it: the ladder's rungs are a factor 2 or "
                       "more apart)"),
            measured=(f"{q['unstable'].value:.0f} of {q['runs'].value:.0f} runs at "
                      f"dt = {THESIS_DT:g} unstable"),
            converged="n/a"))
    return out
