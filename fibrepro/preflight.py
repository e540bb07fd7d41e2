"""Warnings before anything runs: the estimated ensemble cost and steps above the stability map.

A configuration can be valid field by field and still ask for days of computing or for a
time step that the explicit scheme cannot take. :func:`config_warnings` (on a configuration
that :func:`fibrepro.config.validate_config` accepted) returns one line per such problem:

- the ensembles' estimated core time when it is over :data:`COST_FACTOR` times that of the
  thesis configuration. The estimate uses the rates of ``benchmarks/results/ensemble_build.md``
  (thesis scheme: :data:`THESIS_STEPS_PER_S` fibre-steps per core-second at Nr = 30;
  corrected variant: :data:`CORRECTED_S_PER_UNIT` core-seconds per fibre and flow unit),
  scaled linearly in Nr: an order of magnitude, not a prediction;
- every thesis-variant run (the explicit scheme of Appendix A) whose step is above the
  largest stable step of the committed stability map (``benchmarks/results/stability_map.md``,
  rows ``scheme-thesis``) at a softer stiffness and fewer rods (:func:`step_limit`); runs
  softer than the map are named as unchecked.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from functools import cache
from pathlib import Path
from typing import Any

#: explicit-scheme fibre-steps per core-second at Nr = 30 (ensemble_build.md, thesis rows)
THESIS_STEPS_PER_S = 7.3e5
#: corrected variant (Radau IIA), core-seconds per fibre and flow unit at Nr = 30
CORRECTED_S_PER_UNIT = 0.19 / 300.0
#: warn when the ensembles cost more than this many times the thesis configuration's
COST_FACTOR = 10.0
#: the thesis configuration's estimate, core-seconds (3100 + 2000 fibres, 300 units)
DEFAULT_COST_S = 3100 * 300 / 1e-3 / THESIS_STEPS_PER_S + 2000 * 300 * CORRECTED_S_PER_UNIT

STABILITY_MAP = Path(__file__).resolve().parent.parent / "benchmarks" / "results" / \
    "stability_map.md"


def simulated_counts(ens: Mapping[str, Any], case: Mapping[str, Any]) -> dict[str, int]:
    """Fibres each variant simulates for one case (as :mod:`fibrepro.ensemble.design`)."""
    n, paired = int(ens["n_fibres"]), bool(ens["mirror_pairs"])
    thesis = case.get("thesis_fibres")
    return {"thesis": n if thesis is None else int(thesis),
            "corrected": n // 2 if paired else n}


def ensemble_cost_s(config: Mapping[str, Any]) -> float:
    """Estimated core-seconds of every ensemble of ``config`` (module docstring)."""
    ens = config["ensembles"]
    variants = set(config["rod_chain"]["variants"])
    scale = int(ens["Nr"]) / 30.0
    total = 0.0
    for case in ens["cases"]:
        counts = simulated_counts(ens, case)
        if "thesis" in variants:
            steps = counts["thesis"] * float(ens["t_end"]) / float(case["thesis_dt"])
            total += scale * steps / THESIS_STEPS_PER_S
        if "corrected" in variants:
            total += scale * counts["corrected"] * float(ens["t_end"]) * CORRECTED_S_PER_UNIT
    return total


@cache
def stability_limits(path: Path = STABILITY_MAP) -> dict[int, dict[float, float]]:
    """``{Nr: {stiffness: largest stable step}}`` of the ``scheme-thesis`` rows of the map.

    A cell ``< X (cost)`` (no stable step found above X) counts as X; an empty dict when
    the map is absent (a package installed without the repository's benchmarks).
    """
    if not path.is_file():
        return {}
    lines = path.read_text(encoding="utf-8").splitlines()
    header = next((line for line in lines if line.startswith("| method | Nr |")), None)
    if header is None:
        return {}
    stiffness = [float(c) for c in header.strip("| ").split(" | ")[2:]]
    limits: dict[int, dict[float, float]] = {}
    for line in lines:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != len(stiffness) + 2 or cells[0] != "scheme-thesis":
            continue
        row = {}
        for e, cell in zip(stiffness, cells[2:], strict=True):
            found = re.match(r"<?\s*([0-9.eE+-]+)", cell)
            if found:
                row[e] = float(found.group(1))
        limits[int(cells[1])] = row
    return limits


def step_limit(stiffness: float, nr: int, limits: Mapping[int, Mapping[float, float]]
               ) -> tuple[float, float, int] | None:
    """``(step, mapped stiffness, mapped Nr)``: the largest stable step of the nearest map
    cell at or below ``stiffness`` and ``nr`` (the smallest Nr row for fewer rods).

    A softer fibre with fewer rods takes at least as large a step (the map falls in both),
    so a step above this one is above the limit of the run itself. None below the map's
    softest stiffness.
    """
    rows = sorted(limits)
    if not rows:
        return None
    row_nr = max([n for n in rows if n <= nr] or [rows[0]])
    softer = [e for e in limits[row_nr] if e <= stiffness]
    if not softer:
        return None
    return limits[row_nr][max(softer)], max(softer), row_nr


def _thesis_runs(config: Mapping[str, Any]) -> Iterator[tuple[str, float, int, float]]:
    """``(field, stiffness, Nr, dt)`` of every thesis-variant run with a fixed stiffness."""
    if "thesis" not in config["rod_chain"]["variants"]:
        return
    ens = config["ensembles"]
    for k, case in enumerate(ens["cases"]):
        yield (f"ensembles.cases[{k}].thesis_dt", float(case["stiffness"]), int(ens["Nr"]),
               float(case["thesis_dt"]))
    dt = float(config["rod_chain"]["dt"])
    for name, section in config.items():
        panels = [(name, section)] if isinstance(section, Mapping) else []
        if name == "fig_3_2":
            panels = [(f"{name}.{p}", section[p]) for p in ("panel_a", "panel_b")]
        for field, sec in panels:
            stiff, nr = sec.get("stiffness"), sec.get("Nr")
            if isinstance(stiff, Mapping) or stiff is None or nr is None:
                continue
            for e in stiff if isinstance(stiff, list) else [stiff]:
                for n in nr if isinstance(nr, list) else [nr]:
                    yield f"rod_chain.dt (for {field})", float(e), int(n), dt


def config_warnings(config: Mapping[str, Any]) -> list[str]:
    """One line per costly or unstable choice of a valid configuration (module docstring)."""
    out = []
    cost = ensemble_cost_s(config)
    if cost > COST_FACTOR * DEFAULT_COST_S:
        out.append(f"ensembles: estimated {cost / 3600:.3g} core-hours ({cost / 86400:.3g} "
                   f"core-days), {cost / DEFAULT_COST_S:.0f}x the thesis configuration's "
                   f"{DEFAULT_COST_S / 3600:.2g} core-hours")
    limits = stability_limits()
    for field, stiffness, nr, dt in _thesis_runs(config):
        found = step_limit(stiffness, nr, limits)
        if found is None:
            out.append(f"{field}: {dt!r} at stiffness {stiffness:g}, Nr = {nr} is outside the "
                       "stability map (not checked)")
        elif dt > found[0] * (1 + 1e-9):
            out.append(f"{field}: {dt!r} is above the largest stable step of the thesis "
                       f"scheme, {found[0]:g} at stiffness {found[1]:g} and Nr = {found[2]} "
                       f"(benchmarks/results/stability_map.md), softer than this run's "
                       f"{stiffness:g} and Nr = {nr}: the run may blow up")
    return out
