"""Soak runs: 1e4 flow units per stiffness on the default integrator; not a test.

One fibre of ``Nr = 30`` rods per stiffness, integrated by the ensembles' default for the
corrected variant (numba Radau IIA, ``rtol = atol = 1e-4``) over ``--t-end`` flow units
(default 1e4), from two starts: in the shear plane (``p0 = (1, 0, 1)/sqrt 2``), where
mirror symmetry keeps ``p2 = 0`` exactly, and the tilted start of Sec. 4.3. Reported, with
the run time:

* the largest ``| |p_i| - 1 |`` before the step's projection (the integrator's drift off
  the unit sphere, of the order of the local error);
* the largest ``|p_2|`` of any rod for the in-plane start (0 if the symmetry holds);
* the largest slip of the centre of mass through the fluid, ``|v_cm - kappa . x_cm|``
  (radii per flow unit), and the centre's distance from the origin at the end (the fibre
  starts there, where the flow is at rest, and its drag is symmetric on average);
* the end-to-end length over the contour length at the end, and its minimum.

Writes a markdown table to ``--markdown``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import datetime
import time
from pathlib import Path

import numba
import numpy as np

from benchmarks import reference
from benchmarks.machine import cpu_model, report
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.ode import Layout
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.rodchain.simulate import RodChainUnstable

NR = 30
STARTS = {"in plane": np.array([1.0, 0.0, 1.0]) / np.sqrt(2.0),
          "tilted": np.array([0.5, 0.5, 2**-0.5])}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stiffness", type=float, nargs="+",
                    default=[2.0e3, 1.0e4, 2.0e5, 2.0e6])
    ap.add_argument("--t-end", type=float, default=1.0e4)
    ap.add_argument("--rtol", type=float, default=1e-4)
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args()
    numba.set_num_threads(1)
    ref = reference.measure()
    layout = Layout(NR)
    t = np.arange(0.0, args.t_end + 0.5, 10.0)
    rows = []
    for E in args.stiffness:
        params = RodChainParameters(Nr=NR, stiffness=E, variant="corrected")
        integrate(params, STARTS["tilted"], "radau", t_eval=t[:3], rtol=args.rtol,
                  atol=args.rtol)  # compile
        for name, p0 in STARTS.items():
            start = time.perf_counter()
            try:
                Y, stats = integrate(params, p0, "radau", t_eval=t, rtol=args.rtol,
                                     atol=args.rtol)
            except RodChainUnstable as error:
                rows.append((E, name, f"unstable: {error}"))
                continue
            wall = time.perf_counter() - start
            s = layout.unpack(Y)
            kappa = params.kappa_hat
            slip = np.linalg.norm(s["v_cm"] - s["x_cm"] @ kappa.T, axis=-1)
            ratio = np.linalg.norm(s["p"].mean(axis=1), axis=-1)
            rows.append((E, name, wall, stats.n_steps, stats.max_unit_error,
                         float(np.abs(s["p"][..., 1]).max()), float(slip.max()),
                         float(np.linalg.norm(s["x_cm"][-1])), float(ratio[-1]),
                         float(ratio.min())))
            print(*rows[-1], flush=True)
    lines = [f"Measured {datetime.date.today()} with `python -m benchmarks.soak` on "
             f"{cpu_model()} ({os.cpu_count()} cores), one thread: Nr = {NR}, Radau IIA at "
             f"rtol = atol = {args.rtol:g}, {args.t_end:g} flow units per run. "
             f"{ref.sentence()}", "",
             "| E/(eta gamma_dot) | start | run time | steps | max \\| \\|p_i\\| - 1 \\| "
             "| max \\|p_2\\| | max centre slip | \\|x_cm\\| at the end | R/L at the end "
             "| min R/L |", "|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        if isinstance(row[2], str):
            lines.append(f"| {row[0]:g} | {row[1]} | {row[2]} |" + " |" * 7)
            continue
        E, name, wall, steps, unit, p2, slip, xcm, end, low = row
        lines.append(f"| {E:g} | {name} | {ref.both(wall)} | {steps} | {unit:.1e} | {p2:.1e} | "
                     f"{slip:.1e} | {xcm:.2g} | {end:.4f} | {low:.4f} |")
    report(lines, args.markdown)


if __name__ == "__main__":
    main()
