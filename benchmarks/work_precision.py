"""Work-precision of the rod-chain integrators against the thesis scheme; not a test.

For ``Nr = 30`` rods (``N = 1``, ``Re = 0.1``), ``E/(eta gamma_dot) = 2e3, 1e4, 2e5``, a
straight fibre at rest along ``p0 = (1/2, 1/2, 1/sqrt 2)`` in simple shear, over
``--t-end`` flow units (default 50), this measures the error in the end-to-end vector over
the contour length, ``R/L = mean_i p_i`` (:func:`fibrepro.rodchain.ode.end_to_end_ratio`;
the max over the outputs, every 0.5 flow units, of the Euclidean norm of the difference),
against the run time of:

* the thesis scheme (Appendix A), variant "thesis", at ``dt = 1e-2 .. 1e-4``, against its
  own ``dt -> 0`` limit (Richardson extrapolation of ``dt = 1e-4`` and ``5e-5``: the
  scheme is first order, so ``2 R(5e-5) - R(1e-4)``);
* the same scheme, variant "corrected", against the ODE reference below;
* RK4 over ``dt``, DOPRI5 and Radau (numba) over ``rtol = atol``, and scipy's Radau, BDF
  and LSODA on the numba right-hand side (:mod:`fibrepro.rodchain.integrators`).

The reference solution of the ODE is scipy's DOP853 at ``rtol = atol = 1e-12``, a method
not among those measured; it is cross-checked by RK4 at ``dt = 2.5e-4`` and by the numba
Radau at ``rtol = 1e-12`` (their agreements are printed and stored).

Times are medians of 3 repeats after compilation (a single run where the first one takes
more than ``--single-above`` seconds; the CSV says which), from the call to the
integrator or kernel to its outputs (the schemes: the kernels' ``initialise`` and ``run``,
without the xarray Dataset). OpenBLAS is limited to one thread (set before numpy is
imported): with the default thread pool a 215 x 215 LU took 80 ms instead of 0.35 ms on
the 2-core machine this was written on, which would penalise scipy's Radau.

The speed-up at equal error is the scheme's time at ``dt = 1e-3`` over the time of the
fastest run of a method whose error is no larger than the scheme's (no interpolation).
Two caveats on reading it. Radau spends most of its steps on the first few flow units
(the fibre starts at rest in a moving fluid: an inertial transient at rates up to
``3 pi / Re`` with bending oscillations), after which it takes steps of several flow
units, so its advantage grows with the window (``--t-end``). And in the default start the
fibre rotates to alignment almost straight (``|R/L| > 0.9998``); a fibre that buckles
(``--p0 1 0 0`` at ``2e3``: ``|R/L|`` down to 0.2 by t = 40) needs many more Jacobians.

The reference workload (:mod:`benchmarks.reference`) runs in the same process after the
warm-up: the CSV's ``ru`` is ``seconds`` in its units, the JSON's machine block has its
speed. Writes ``benchmarks/results/work_precision.csv`` (one row per run) and
``work_precision.json`` (machine, references, speed-ups). Usage:
``python -m benchmarks.work_precision [--quick] [--t-end 50] [--stiffness 2e3 ...]
[--p0 x y z] [--out DIR]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import csv
import dataclasses
import json
import platform
import time
from collections.abc import Callable
from pathlib import Path

import numba
import numpy as np
import scipy
from scipy.integrate import solve_ivp

from benchmarks import reference
from benchmarks.machine import cpu_model, timed
from fibrepro.rodchain import RodChainParameters, RodChainUnstable, kernels, ode
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.simulate import initial_vectors, initialise

ROOT = Path(__file__).resolve().parent.parent
P0 = [0.5, 0.5, 2**-0.5]
NR = 30
OUTPUT_EVERY = 0.5

SCHEME_DT = (1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4)
RK4_DT = (5e-3, 2.5e-3, 1e-3, 5e-4)
GRIDS: dict[str, tuple[float, ...]] = {
    "dopri5": (1e-3, 1e-5, 1e-7, 1e-9),
    "radau": (1e-2, 3e-3, 1e-3, 1e-4, 1e-5, 1e-6, 1e-8),
    "scipy-radau": (3e-3, 1e-4, 1e-6, 1e-8),
    "scipy-lsoda": (1e-3, 1e-4, 1e-6, 1e-8),
    "scipy-bdf": (1e-4,),
}
BDF_MAX_STEPS = 5000




def machine() -> dict[str, object]:
    return {"platform": platform.platform(), "processor": cpu_model(),
            "cpu_count": os.cpu_count(), "python": platform.python_version(),
            "numpy": np.__version__, "numba": numba.__version__, "scipy": scipy.__version__,
            "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS"),
            "date": time.strftime("%Y-%m-%d %H:%M")}


def error(a: np.ndarray, b: np.ndarray) -> float:
    """max over the outputs of |R/L(a) - R/L(b)| (Euclidean)."""
    return float(np.linalg.norm(a - b, axis=-1).max())


def scheme(params: RodChainParameters, p0: list[float]) -> np.ndarray:
    """R/L of the kernels' scheme (params.variant) at the outputs, from initialise + run."""
    p0, u0 = initial_vectors(p0, symmetric_u0="u0" in params.fixes)
    arrays, constants = initialise(params, p0, u0)
    every = round(OUTPUT_EVERY / params.dt)
    saves = np.arange(0, params.n_steps + 1, every, dtype=np.int64)
    p_out, u_out, r_out = (np.empty((saves.size, params.Nr, 3)) for _ in range(3))
    rm_out = np.empty((saves.size, 3))
    failed = kernels.run(arrays.state, params.kappa_hat, params.omega_inf, constants, 1,
                         params.n_steps, saves, (p_out, u_out, r_out, rm_out), arrays.r_old,
                         arrays.work)
    if failed >= 0 or not np.all(np.isfinite(p_out)):
        raise RodChainUnstable(failed * params.dt, params.dt, int(failed), 1e3)
    return ode.end_to_end_ratio(p_out)


def dop853_reference(params: RodChainParameters, t_eval: np.ndarray, p0: list[float]
                     ) -> tuple[np.ndarray, float, int]:
    n = ode.Layout(params.Nr).size
    ws, c = ode.workspace(params.Nr), ode.ode_constants(params)
    kappa, omega_inf = params.kappa_hat, params.omega_inf

    def fun(_t: float, y: np.ndarray) -> np.ndarray:
        out = np.empty(n)
        ode.rhs(y, kappa, omega_inf, c, ws, out)
        return out

    start = time.perf_counter()
    sol = solve_ivp(fun, (0.0, float(t_eval[-1])), ode.initial_state(params, p0),
                    method="DOP853", rtol=1e-12, atol=1e-12, t_eval=t_eval)
    assert sol.success, sol.message
    return (ode.end_to_end_ratio(ode.Layout(params.Nr).unpack(sol.y.T)["p"]),
            time.perf_counter() - start, int(sol.nfev))


def warm_up() -> None:
    """Compile everything on a small problem (numba caches, but loading takes time)."""
    prm = RodChainParameters(Nr=4, stiffness=1e4, variant="corrected", dt=1e-3, t_end=0.5)
    t = np.array([0.0, 0.5])
    integrate(prm, P0, "rk4", t_eval=t, dt=1e-3)
    for method in GRIDS:
        integrate(prm, P0, method, t_eval=t, rtol=1e-4, atol=1e-4)
    scheme(prm, P0)
    scheme(dataclasses.replace(prm, variant="thesis"), P0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--t-end", type=float, default=50.0, help="window, flow units")
    parser.add_argument("--quick", action="store_true",
                        help="20 flow units, coarser grids, no BDF (a smoke run)")
    parser.add_argument("--single-above", type=float, default=2.0,
                        help="time a run once if it takes longer than this (s)")
    parser.add_argument("--stiffness", type=float, nargs="*", default=[2e3, 1e4, 2e5])
    parser.add_argument("--p0", type=float, nargs=3, default=P0,
                        help="initial direction (default 1/2 1/2 1/sqrt2; 1 0 0 buckles at 2e3)")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = parser.parse_args()
    t_end = 20.0 if args.quick else args.t_end
    grids = dict(GRIDS)
    scheme_dt, rk4_dt = SCHEME_DT, RK4_DT
    if args.quick:
        grids = {"dopri5": (1e-5,), "radau": (3e-3, 1e-5), "scipy-radau": (1e-4,),
                 "scipy-lsoda": (1e-4,)}
        scheme_dt, rk4_dt = (1e-2, 2e-3, 1e-3, 5e-4, 1e-4), (2.5e-3, 1e-3)
    info = machine()
    print("machine: " + ", ".join(f"{k}={v}" for k, v in info.items()))
    p0 = [float(x) for x in np.asarray(args.p0) / np.linalg.norm(args.p0)]
    print(f"Nr = {NR}, N = 1, Re = 0.1, p0 = {p0}, window 0..{t_end:g} flow "
          f"units, outputs every {OUTPUT_EVERY}; error = max_t |R/L - R/L_ref|")
    warm_up()
    ref = reference.measure()
    info["reference_fibre_steps_per_s"] = ref.steps_per_second
    print(ref.sentence())
    t_eval = np.arange(0.0, t_end + 1e-9, OUTPUT_EVERY)
    rows: list[dict[str, object]] = []
    summary: dict[str, object] = {"machine": info, "t_end": t_end, "Nr": NR, "p0": p0,
                                  "stiffness": {}}
    for E in args.stiffness:
        mine, entry = measure(E, t_eval, p0, grids, scheme_dt, rk4_dt, args.single_above)
        rows.extend({**r, "ru": ref.units(r["seconds"])} if "seconds" in r else r
                    for r in mine)
        summary["stiffness"][str(E)] = entry  # type: ignore[index]

    args.out.mkdir(parents=True, exist_ok=True)
    keys = ["stiffness", "method", "parameter", "value", "status", "error", "seconds",
            "ru", "repeats", "nfev", "njev", "nlu", "steps", "rejected", "total_rhs"]
    with open(args.out / "work_precision.csv", "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row.get(k, "") for k in keys})
    (args.out / "work_precision.json").write_text(json.dumps(summary, indent=1) + "\n",
                                                  encoding="utf-8")
    print("\nspeed-up at equal error over the scheme at dt = 1e-3 (fastest run of each method"
          " whose error is at most the scheme's):")
    for E, entry in summary["stiffness"].items():  # type: ignore[union-attr]
        for baseline in ("thesis-scheme", "corrected-scheme"):
            s = entry[f"vs_{baseline}"]
            print(f"  E = {float(E):g}, {baseline} at dt = 1e-3: error {s['target_error']:.2e},"
                  f" {1e3 * s['seconds']:.0f} ms; best {s['best_method']} "
                  f"({s['best_parameter']}) {1e3 * s['best_seconds']:.1f} ms, error "
                  f"{s['best_error']:.2e}: {s['speed_up']:.1f}x")
            for method, m in s["per_method"].items():
                print(f"      {method:<17} " + (f"{m['speed_up']:6.1f}x  ({m['parameter']}, "
                                                f"error {m['error']:.2e})" if m else "none"))
    print(f"\nwrote {args.out / 'work_precision.csv'} and {args.out / 'work_precision.json'}")


def measure(E: float, t_eval: np.ndarray, p0: list[float], grids: dict[str, tuple[float, ...]],
            scheme_dt: tuple[float, ...], rk4_dt: tuple[float, ...], single_above: float
            ) -> tuple[list[dict[str, object]], dict[str, object]]:
    """All runs at one stiffness: (CSV rows, summary entry)."""
    rows: list[dict[str, object]] = []
    prm = RodChainParameters(Nr=NR, N=1, Re=0.1, stiffness=E, variant="corrected",
                             t_end=float(t_eval[-1]))
    print(f"\n=== E/(eta gamma_dot) = {E:g} ===")
    ref, ref_time, ref_nfev = dop853_reference(prm, t_eval, p0)
    rk4_fine, rk4_stats = integrate(prm, p0, "rk4", t_eval=t_eval, dt=2.5e-4)
    radau_fine, _ = integrate(prm, p0, "radau", t_eval=t_eval, rtol=1e-12, atol=1e-12)
    agree_rk4 = error(ode.end_to_end_ratio(ode.Layout(NR).unpack(rk4_fine)["p"]), ref)
    agree_radau = error(ode.end_to_end_ratio(ode.Layout(NR).unpack(radau_fine)["p"]), ref)
    print(f"reference DOP853 rtol=atol=1e-12 ({ref_time:.1f} s, {ref_nfev} rhs); "
          f"|RK4(dt=2.5e-4) - ref| = {agree_rk4:.2e}; |Radau(1e-12) - ref| = "
          f"{agree_radau:.2e}")
    # thesis variant: its own dt -> 0 limit by Richardson extrapolation
    thesis = dataclasses.replace(prm, variant="thesis")
    fine = {dt: scheme(dataclasses.replace(thesis, dt=dt), p0) for dt in (1e-4, 5e-5)}
    limit = 2.0 * fine[5e-5] - fine[1e-4]
    limit_uncertainty = error(fine[5e-5], fine[1e-4])
    corrected_vs_thesis_limit = error(limit, ref)
    print(f"thesis limit: Richardson(1e-4, 5e-5); |R(5e-5) - R(1e-4)| = "
          f"{limit_uncertainty:.2e}; |thesis limit - ODE reference| = "
          f"{corrected_vs_thesis_limit:.2e} (the two variants' physics differ)")

    def record(method: str, parameter: str, value: float, run: Callable[[], object],
               target: np.ndarray) -> None:
        row: dict[str, object] = {"stiffness": E, "method": method, "parameter": parameter,
                                  "value": value}
        try:
            (out, stats), seconds, repeats = timed(run, single_above)
            row.update(status="ok", error=error(out, target), seconds=seconds,
                       repeats=repeats)
            if stats is not None:
                row.update(nfev=stats.nfev, njev=stats.njev, nlu=stats.nlu,
                           steps=stats.n_steps, rejected=stats.n_rejected,
                           total_rhs=stats.total_rhs)
        except RodChainUnstable:
            row.update(status="unstable")
        except RuntimeError as exc:
            row.update(status="max_steps" if "max_steps" in str(exc) else f"failed: {exc}")
        rows.append(row)
        err = row.get("error")
        sec = row.get("seconds")
        print(f"  {method:<17} {parameter}={value:<8g} "
              + (f"error {err:9.2e}  time {1e3 * sec:9.1f} ms  x{row['repeats']}"
                 if row["status"] == "ok" else row["status"])
              + (f"  nfev {row['nfev']} njev {row['njev']} nlu {row['nlu']} steps "
                 f"{row['steps']} rejected {row['rejected']}" if "nfev" in row else ""))

    def ode_run(method: str, **kw: float) -> Callable[[], object]:
        def run() -> object:
            states, stats = integrate(prm, p0, method, t_eval=t_eval, **kw)
            return ode.end_to_end_ratio(ode.Layout(NR).unpack(states)["p"]), stats
        return run

    for dt in scheme_dt:
        record("thesis-scheme", "dt", dt,
               lambda dt=dt: (scheme(dataclasses.replace(thesis, dt=dt), p0), None), limit)
    for dt in scheme_dt:
        record("corrected-scheme", "dt", dt,
               lambda dt=dt: (scheme(dataclasses.replace(prm, dt=dt), p0), None), ref)
    for dt in rk4_dt:
        record("rk4", "dt", dt, ode_run("rk4", dt=dt), ref)
    for method, tols in grids.items():
        for tol in tols:
            kw = {"rtol": tol, "atol": tol}
            if method == "scipy-bdf":
                kw["max_steps"] = BDF_MAX_STEPS
            record(method, "rtol", tol, ode_run(method, **kw), ref)
    entry: dict[str, object] = {
        "reference": {"method": "scipy DOP853", "rtol": 1e-12, "seconds": ref_time,
                      "nfev": ref_nfev, "rk4_dt_2.5e-4_agreement": agree_rk4,
                      "radau_1e-12_agreement": agree_radau,
                      "rk4_fine_seconds": rk4_stats.wall_time},
        "thesis_limit": {"richardson": [1e-4, 5e-5],
                         "finest_difference": limit_uncertainty,
                         "distance_to_ode_reference": corrected_vs_thesis_limit},
    }
    entry.update(speed_ups(rows, E))
    return rows, entry


def speed_ups(rows: list[dict[str, object]], E: float) -> dict[str, object]:
    """Speed-up at equal error of each method over the schemes at dt = 1e-3.

    For a baseline (scheme at dt = 1e-3: its error ``e0`` and time ``t0``), each method's
    fastest run with error ``<= e0`` gives ``t0 / t``; no interpolation.
    """
    mine = [r for r in rows if r["stiffness"] == E and r["status"] == "ok"]
    out: dict[str, object] = {}
    for baseline in ("thesis-scheme", "corrected-scheme"):
        base = next(r for r in mine if r["method"] == baseline and r["value"] == 1e-3)
        e0, t0 = float(base["error"]), float(base["seconds"])
        per_method: dict[str, object] = {}
        best = None
        for method in sorted({str(r["method"]) for r in mine} - {"thesis-scheme",
                                                                 "corrected-scheme"}):
            ok = [r for r in mine if r["method"] == method and float(r["error"]) <= e0]
            if not ok:
                per_method[method] = None
                continue
            fastest = min(ok, key=lambda r: float(r["seconds"]))
            entry = {"parameter": f"{fastest['parameter']}={fastest['value']:g}",
                     "seconds": fastest["seconds"], "error": fastest["error"],
                     "speed_up": t0 / float(fastest["seconds"])}
            per_method[method] = entry
            if best is None or entry["speed_up"] > best[1]["speed_up"]:
                best = (method, entry)
        assert best is not None
        out[f"vs_{baseline}"] = {"target_error": e0, "seconds": t0, "best_method": best[0],
                                 "best_parameter": best[1]["parameter"],
                                 "best_seconds": best[1]["seconds"],
                                 "best_error": best[1]["error"],
                                 "speed_up": best[1]["speed_up"], "per_method": per_method}
    return out


if __name__ == "__main__":
    main()
