"""Where the corrected variant's Radau work goes: counts, not times; not a test.

Runs the first ``--fibres`` fibres of the ensembles' sample (``config/config.yaml``:
``Nr``, ``t_end``, the frames, ``ensembles.corrected``) at each stiffness of
``ensembles.cases`` through :func:`fibrepro.rodchain.solve`, the way a corrected shard
runs them, and reports from the integrator's counters per fibre: accepted and rejected
steps, right-hand sides outside the Jacobian (``nfev``), Jacobians (``njev``), the
right-hand sides the finite-difference Jacobians take (``njev * rhs_per_jacobian``), their
share of all, Jacobians per accepted step and LU factorisations. Counts do not depend on
the machine or its load.

Usage: ``python -m benchmarks.radau_jacobian [--fibres 8] [--markdown FILE]``
"""

from __future__ import annotations

import argparse
import datetime
from pathlib import Path

import numpy as np

from benchmarks.machine import report
from fibrepro.config import load_config
from fibrepro.ensemble.design import case_for, cases, ensemble_sections, initial_directions
from fibrepro.ensemble.run import _parameters, corrected_integrator, frame_times
from fibrepro.rodchain import solve

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fibres", type=int, default=8)
    ap.add_argument("--config", type=Path, nargs="+", default=[ROOT / "config" / "config.yaml"])
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args()
    config = load_config(*args.config)
    rows = []
    for case_entry in cases(config):
        name = case_entry.name
        sections = ensemble_sections(config, name)
        case = case_for(sections, name)
        params = _parameters(sections, "corrected", case, float(sections["rod_chain"]["dt"]))
        integrator = corrected_integrator(sections)
        t = frame_times(sections)
        counts = []
        for p0 in initial_directions(sections)[:args.fibres]:
            _, st = solve(params, p0, integrator, t_save=t, body_vectors=False)
            counts.append((st.n_steps, st.n_rejected or 0, st.nfev, st.njev,
                           st.njev * st.rhs_per_jacobian, st.total_rhs, st.nlu or 0))
        c = np.mean(np.array(counts, dtype=float), axis=0)
        rows.append(f"| {name} | {c[0]:.0f} | {c[1]:.1f} | {c[2]:.0f} | {c[3]:.0f} | "
                    f"{c[4]:.0f} | {c[4] / c[5]:.0%} | {c[3] / c[0]:.2f} | {c[6]:.0f} |")
        print(rows[-1], flush=True)
    ens = config["ensembles"]
    lines = [f"Counted {datetime.date.today()} with `python -m benchmarks.radau_jacobian`: "
             f"the first {args.fibres} fibres of the ensembles' sample, corrected variant, "
             f"Nr = {ens['Nr']}, {float(ens['t_end']):g} flow units, "
             f"{ens['corrected']['method']} at rtol = {ens['corrected']['rtol']:g}, "
             f"atol = {ens['corrected']['atol']:g}; means per fibre.", "",
             "| stiffness | steps | rejected | rhs outside Jacobians | Jacobians "
             "| rhs in Jacobians | share in Jacobians | Jacobians per step | LU |",
             "|---|---|---|---|---|---|---|---|---|", *rows]
    report(lines, args.markdown)


if __name__ == "__main__":
    main()
