"""Where the corrected variant's Radau work goes, with either Jacobian; not a test.

Runs the first ``--fibres`` fibres of the ensembles' sample (``config/config.yaml``:
``Nr``, ``t_end``, the frames, ``ensembles.corrected``) at each stiffness of
``ensembles.cases`` through :func:`fibrepro.rodchain.integrators.integrate`, the
integration a corrected shard runs (:func:`fibrepro.rodchain.solve` without body vectors
is this one call), once with the Jacobian's ``omega`` rows by forward differences
(``jacobian="differences"``, ``7 Nr - 1`` right-hand sides each) and once analytic (the
default, :mod:`fibrepro.rodchain.omega_rows`), fibre by fibre side by side.

Reports per fibre and Jacobian: accepted and rejected steps, right-hand sides outside the
Jacobians (``nfev``), Jacobians (``njev``), the right-hand sides the Jacobians take
(``njev * rhs_per_jacobian``), their share of all, Jacobians per accepted step and LU
factorisations (counts: independent of the machine and its load); the wall time (median of
``--repeats`` runs of each fibre, the two Jacobians alternating, summed over the fibres,
in seconds and reference units, :mod:`benchmarks.reference`, measured before and after);
and the error: the largest difference in the end-to-end vector over the contour length
``R/L`` at the frames against Radau at ``rtol = atol = --reference-tol`` (the first
``--error-fibres`` fibres).

``--drag-law slender_body`` runs the same fibres under the slender-body drag
(:mod:`fibrepro.rodchain.drag`) instead of the configured ``rod_chain.drag_law``.

Usage: ``python -m benchmarks.radau_jacobian [--fibres 8] [--repeats 3] [--drag-law LAW]
[--markdown FILE]``
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime
import os
import statistics
import time
from pathlib import Path

import numpy as np

from benchmarks.machine import report
from benchmarks.reference import measure
from fibrepro.config import load_config
from fibrepro.ensemble.design import case_for, cases, ensemble_sections, initial_directions
from fibrepro.ensemble.run import _parameters, corrected_integrator, frame_times
from fibrepro.rodchain import ode
from fibrepro.rodchain.integrators import integrate

ROOT = Path(__file__).resolve().parent.parent
JACOBIANS = ("differences", "analytic")


def _r_over_l(states: np.ndarray, Nr: int) -> np.ndarray:
    return ode.end_to_end_ratio(ode.Layout(Nr).unpack(states)["p"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fibres", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--error-fibres", type=int, default=2)
    ap.add_argument("--reference-tol", type=float, default=1e-9)
    ap.add_argument("--config", type=Path, nargs="+", default=[ROOT / "config" / "config.yaml"])
    ap.add_argument("--drag-law", choices=("beads", "slender_body"))
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args()
    config = load_config(*args.config)
    load_before = os.getloadavg()[0]
    ref_before = measure()
    rows, ratios = [], []
    for case_entry in cases(config):
        name = case_entry.name
        sections = ensemble_sections(config, name)
        case = case_for(sections, name)
        params = _parameters(sections, "corrected", case, float(sections["rod_chain"]["dt"]))
        if args.drag_law:
            params = dataclasses.replace(params, drag_law=args.drag_law)
        integrator = corrected_integrator(sections)
        t = frame_times(sections)
        Nr = params.Nr

        def run(p0, jacobian, tol=(integrator.rtol, integrator.atol), params=params, t=t):
            return integrate(params, p0, "radau", t_eval=t, rtol=tol[0], atol=tol[1],
                             jacobian=jacobian)

        for jac in JACOBIANS:  # compiled and warm before the clock
            integrate(params, initial_directions(sections)[0], "radau", t_eval=t[:3],
                      rtol=integrator.rtol, atol=integrator.atol, jacobian=jac)
        counts = {jac: [] for jac in JACOBIANS}
        wall = dict.fromkeys(JACOBIANS, 0.0)
        errors = {jac: [] for jac in JACOBIANS}
        for f, p0 in enumerate(initial_directions(sections)[:args.fibres]):
            times = {jac: [] for jac in JACOBIANS}
            states, stats = {}, {}
            for _ in range(args.repeats):
                for jac in JACOBIANS:
                    start = time.perf_counter()
                    states[jac], stats[jac] = run(p0, jac)
                    times[jac].append(time.perf_counter() - start)
            for jac in JACOBIANS:
                wall[jac] += statistics.median(times[jac])
                st = stats[jac]
                counts[jac].append((st.n_steps, st.n_rejected or 0, st.nfev, st.njev,
                                    st.njev * st.rhs_per_jacobian, st.total_rhs,
                                    st.nlu or 0))
            if f < args.error_fibres:
                tight, _ = run(p0, "analytic", (args.reference_tol, args.reference_tol))
                exact = _r_over_l(tight, Nr)
                for jac in JACOBIANS:
                    errors[jac].append(float(np.abs(_r_over_l(states[jac], Nr) - exact).max()))
        n = args.fibres
        for jac in JACOBIANS:
            c = np.mean(np.array(counts[jac], dtype=float), axis=0)
            rows.append(f"| {name} | {jac} | {c[0]:.0f} | {c[1]:.1f} | {c[2]:.0f} | "
                        f"{c[3]:.0f} | {c[4]:.0f} | {c[5]:.0f} | {c[4] / c[5]:.0%} | "
                        f"{c[3] / c[0]:.2f} | {c[6]:.0f} | {ref_before.both(wall[jac] / n)} | "
                        f"{max(errors[jac]):.2g} |")
            print(rows[-1], flush=True)
        old, new = (np.sum(np.array(counts[j])[:, 5]) for j in JACOBIANS)
        speed_up = wall["differences"] / wall["analytic"]
        ratios.append(f"| {name} | {old / new:.1f} | {speed_up:.2f} |")
    ref_after = measure()
    load_after = os.getloadavg()[0]
    ens = config["ensembles"]
    lines = [f"Measured {datetime.date.today()} with `python -m benchmarks.radau_jacobian`: "
             f"the first {args.fibres} fibres of the ensembles' sample, corrected variant, "
             f"Nr = {ens['Nr']}, {float(ens['t_end']):g} flow units, "
             f"{ens['corrected']['method']} at rtol = {ens['corrected']['rtol']:g}, "
             f"atol = {ens['corrected']['atol']:g}, {params.drag_law} drag, "
             "the Jacobian's omega rows by forward "
             "differences or analytic; counts and times are means per fibre (a time: the "
             f"median of {args.repeats} runs, the two Jacobians alternating); error: the "
             f"largest error in R/L at the frames against Radau at "
             f"{args.reference_tol:g} over the first {args.error_fibres} fibres. "
             f"{ref_before.sentence()} After the runs: "
             f"{ref_after.steps_per_second:.3g} fibre-steps/s; load average "
             f"{load_before:.1f} before, {load_after:.1f} after (the times are upper "
             "bounds where it exceeds the cores; the ratios are measured side by side).", "",
             "| stiffness | Jacobian | steps | rejected | rhs outside Jacobians | Jacobians "
             "| rhs in Jacobians | all rhs | share in Jacobians | Jacobians per step | LU "
             "| time per fibre | error in R/L |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|", *rows, "",
             "| stiffness | rhs: differences / analytic | time: differences / analytic |",
             "|---|---|---|", *ratios]
    report(lines, args.markdown)


if __name__ == "__main__":
    main()
