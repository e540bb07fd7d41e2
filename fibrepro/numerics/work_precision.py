"""The work-precision benchmark's summary (``benchmarks/results/work_precision.json``) as
the Numerics page's table: per stiffness, the thesis scheme at its step against the
fastest run of each integrator that is at least as accurate."""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any


def read_summary(path: str | Path) -> dict[str, Any]:
    with open(path, encoding="utf-8") as handle:
        return json.load(handle)


def speed_up_markdown(summary: Mapping[str, Any], against: str = "thesis-scheme") -> str:
    """Markdown: one row per stiffness and integrator, the speed-up at equal error."""
    machine = summary["machine"]
    lines = [
        f"Nr = {summary['Nr']}, {summary['t_end']:g} flow units, start p0 = "
        f"({', '.join(f'{x:.3g}' for x in summary['p0'])}); error = max over the outputs of "
        f"|R/L - reference|; reference: scipy DOP853 at rtol = atol = 1e-12.",
        "",
        "| E/(eta gamma_dot) | integrator | setting | error | time (s) | speed-up |",
        "|---|---|---|---|---|---|",
    ]
    for E, block in summary["stiffness"].items():
        versus = block[f"vs_{against}"]
        lines.append(f"| {float(E):.0e} | {against} | dt = 1e-3 | "
                     f"{versus['target_error']:.1e} | {versus['seconds']:.3f} | 1 |")
        for method, best in sorted(versus["per_method"].items(),
                                   key=lambda kv: -kv[1]["speed_up"]):
            lines.append(f"| | {method} | {best['parameter']} | {best['error']:.1e} | "
                         f"{best['seconds']:.3f} | {best['speed_up']:.1f} |")
    lines += ["", "Reference checks: " + "; ".join(
        f"{float(E):.0e}: RK4 at dt = 2.5e-4 within {b['reference']['rk4_dt_2.5e-4_agreement']:.0e}"
        f", Radau at 1e-12 within {b['reference']['radau_1e-12_agreement']:.0e}"
        for E, b in summary["stiffness"].items()) + ".",
        "", f"Machine: {machine.get('processor', '?')}, {machine.get('cpu_count', '?')} cores, "
        f"numba {machine.get('numba', '?')}, measured {machine.get('date', '?')}; times are "
        "medians of 3 repeats after compilation."]
    return "\n".join(lines) + "\n"
