"""The thesis's claim on its time step (Sec. 3.1), decided on the stability map.

Sec. 3.1 chose ``dt = 1e-3`` as the largest step that kept the explicit scheme stable for
up to 1000 flow units. :func:`thesis_cases` maps the scheme of both variants at the
thesis's own fibres (config ``numerics.stability_map.thesis_cases``) and runs each at the
thesis's step; :func:`findings` states the verdict.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import xarray as xr

from fibrepro.figures.common import Finding
from fibrepro.figures.single_fibre import over_variants, per_variant

from .stability import Fibre, run_once
from .stability_map import map_block, merge_blocks

#: the thesis's step (Sec. 3.1 and Appendix A)
THESIS_DT = 1.0e-3
SCHEMES = {"thesis": "scheme-thesis", "corrected": "scheme-corrected"}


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
                    status[0, 0, i, j] = run_once(fibre, method, float(settings["t_end"]),
                                                  dt=THESIS_DT).status
            block["thesis_dt_status"] = (block["status"].dims, status.astype(str), {
                "long_name": f"outcome of a run at the thesis's dt = {THESIS_DT:g}",
                "units": "1"})
            blocks.append(block)
    return merge_blocks(blocks, sub, rod_chain)


def findings(ds: xr.Dataset) -> list[Finding]:
    """Sec. 3.1's claim, per variant: dt = 1e-3 is stable for every thesis fibre over the
    span, and the next larger rung (2e-3) is not stable for at least one."""
    t_end = float(ds["t_reached"].max())
    holds, texts = {}, {}
    for variant, method in SCHEMES.items():
        if method not in ds["integrator"].values:
            continue
        cell = ds.sel(integrator=method)
        all_stable = bool((cell["thesis_dt_status"] == "stable").all())
        largest = cell["step"].where(cell["status"] == "stable")
        smallest = float(largest.min())
        at = largest.where(largest == smallest, drop=True)
        where = (f"E/(eta gamma_dot) = {float(at['stiffness'].values[0]):g}, "
                 f"Nr = {int(at['Nr'].values[0])}")
        per_stiffness = ", ".join(
            f"{float(E):g}: {float(largest.sel(stiffness=E).min()):g}"
            for E in cell["stiffness"].values)
        holds[variant] = all_stable and np.isclose(smallest, THESIS_DT)
        texts[variant] = (f"dt = {THESIS_DT:g} stable in "
                          f"{int((cell['thesis_dt_status'] == 'stable').sum())} of "
                          f"{cell['thesis_dt_status'].size} runs; largest stable step per "
                          f"stiffness (smallest over Nr and starts) {per_stiffness}; the "
                          f"smallest, {smallest:g}, at {where}.")
    return [Finding(
        claim=(f"dt = {THESIS_DT:g} is the largest time step with stable solutions of the "
               f"thesis's fibres for up to {t_end:g} flow units (Sec. 3.1)"),
        measured=per_variant(texts),
        criterion=(f"the explicit scheme at dt = {THESIS_DT:g} stays stable for every "
                   "thesis fibre and start, and the smallest over them of the largest "
                   "stable step on the 1-2-5 ladder is 1e-3 (2e-3 fails for one at least)"),
        verdict=over_variants(holds))]
