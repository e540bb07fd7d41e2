"""Integrators for the ensembles: error against run time on random fibres; not a test.

The single-fibre work-precision benchmark (``work_precision.py``) follows one fibre that
rotates almost straight. An ensemble is mostly fibres that buckle, so this measures the
corrected variant on ``--fibres`` isotropic directions (seeded) at each ``--stiffness``
over ``--t-end`` flow units (default 400, the ensembles' span), output every flow unit:

* the numba Radau IIA at ``rtol = atol = 1e-3, 1e-4, 1e-5`` (the ensembles use 1e-4);
* the explicit scheme of Appendix A (variant "corrected") at the thesis variant's
  ensemble steps and below.

Error: per fibre the largest difference in ``R/L = mean_i p_i`` over the span and over
its first 100 flow units, against Radau at ``rtol = atol = 1e-8`` (checked against
``1e-9``: their difference is printed); the median over the fibres is reported. Time:
seconds per fibre, the minimum of ``--repeats`` runs after compilation. Writes a markdown
table to ``--markdown`` (the book's Performance page includes it).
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
from benchmarks.machine import cpu_model
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.ode import Layout
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.rodchain.simulate import RodChainUnstable, simulate
from fibrepro.sampling import isotropic_orientations

NR = 30


def _ratio_radau(params, p0, t, tol):
    Y, _ = integrate(params, p0, "radau", t_eval=t, rtol=tol, atol=tol)
    return Layout(NR).unpack(Y)["p"].mean(axis=1)


def _ratio_explicit(params, p0):
    return simulate(params, p0).p.values.mean(axis=1)


def _timed(fn, repeats):
    best, out = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - start)
    return best, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stiffness", type=float, nargs="+", default=[2.0e3, 1.0e4])
    ap.add_argument("--fibres", type=int, default=6)
    ap.add_argument("--t-end", type=float, default=400.0)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--markdown", type=Path)
    args = ap.parse_args()
    numba.set_num_threads(1)
    t = np.arange(0.0, args.t_end + 0.5, 1.0)
    early = t <= 100.0
    ref = reference.measure()
    P = isotropic_orientations(args.fibres, np.random.default_rng(args.seed))
    rows = []
    for E in args.stiffness:
        ode = RodChainParameters(Nr=NR, stiffness=E, variant="corrected")
        _ratio_radau(ode, P[0], t[:3], 1e-4)  # compile
        ref = [_ratio_radau(ode, p, t, 1e-8) for p in P]
        check = max(float(np.abs(_ratio_radau(ode, p, t, 1e-9) - r).max())
                    for p, r in zip(P[:2], ref, strict=False))
        print(f"E = {E:g}: reference 1e-8 vs 1e-9: {check:.2g}", flush=True)
        cases = [("Radau IIA", f"rtol = atol = {tol:g}",
                  lambda p, tol=tol, ode=ode: _ratio_radau(ode, p, t, tol))
                 for tol in (1e-3, 1e-4, 1e-5)]
        for dt in (1e-2, 5e-3, 2e-3, 1e-3):
            explicit = RodChainParameters(Nr=NR, stiffness=E, variant="corrected", dt=dt,
                                          t_end=args.t_end, save_every=round(1.0 / dt))
            cases.append(("explicit (App. A)", f"dt = {dt:g}",
                          lambda p, explicit=explicit: _ratio_explicit(explicit, p)))
        for method, setting, fn in cases:
            try:
                seconds, errors, early_errors = 0.0, [], []
                for p, r in zip(P, ref, strict=True):
                    s, ratio = _timed(lambda p=p, fn=fn: fn(p), args.repeats)
                    seconds += s
                    d = np.linalg.norm(ratio - r, axis=-1)
                    errors.append(d.max())
                    early_errors.append(d[early].max())
                row = (E, method, setting, float(np.median(early_errors)),
                       float(np.median(errors)), seconds / len(P))
            except RodChainUnstable:
                row = (E, method, setting, np.nan, np.nan, np.nan)
            rows.append(row)
            print(*row, flush=True)
    if args.markdown:
        lines = [f"Measured {datetime.date.today()} with "
                 "`python -m benchmarks.ensemble_integrators` "
                 f"on {cpu_model()} ({os.cpu_count()} cores), one thread; {args.fibres} "
                 f"isotropic fibres (seed {args.seed}), Nr = {NR}, {args.t_end:g} flow units; "
                 "error = median over the fibres of the largest |R/L - R/L_ref| (reference: "
                 "Radau at 1e-8); "
                 f"time = seconds per fibre. {ref.sentence()}", "",
                 "| E/(eta gamma_dot) | method | setting | error, t <= 100 | error, whole span "
                 "| s per fibre | ru per fibre |", "|---|---|---|---|---|---|---|"]
        for E, method, setting, e100, e, s in rows:
            lines.append(f"| {E:g} | {method} | {setting} | "
                         + (f"{e100:.2g} | {e:.2g} | {s:.3f} | {ref.units(s):.3g} |"
                            if np.isfinite(s) else "unstable | unstable | - | - |"))
        args.markdown.write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
