"""Benchmark: the thesis variant's lockstep kernel against the one-fibre kernel; not a test.

Runs the same fibres (Nr = 30, 40 isotropic directions, 5 flow units at the thesis's
dt = 1e-3) through :func:`fibrepro.rodchain.kernels.simulate_many` (one fibre at a time)
and :func:`fibrepro.rodchain.lockstep.simulate_lockstep` (batches of
:data:`~fibrepro.rodchain.lockstep.BATCH` fibres, one SIMD lane each), both on one numba
thread, side by side in one run, medians of three repeats after a warm-up that compiles
both. Checks that the saved frames are bit-identical and reports fibre-steps per second
and the ratio, also as multiples of the reference speed (:mod:`benchmarks.reference`,
measured in the same run). Writes ``benchmarks/results/lockstep.md`` with ``--out``.

Usage: ``python -m benchmarks.lockstep [--out]``
"""

from __future__ import annotations

import argparse
import datetime
import functools
import importlib
from pathlib import Path

import numba
import numpy as np

from benchmarks import reference
from benchmarks.machine import cpu_model, report, timed
from fibrepro.rodchain import RodChainParameters, kernels, lockstep

sim = importlib.import_module("fibrepro.rodchain.simulate")
RESULT = Path(__file__).resolve().parent / "results" / "lockstep.md"
STIFFNESS = (2.0e3, 1.0e4, 2.0e5)


def _inputs(params: RodChainParameters, n_fibres: int):
    v = np.random.default_rng(20061).normal(size=(n_fibres, 3))
    pairs = [sim.initial_vectors(p) for p in v / np.linalg.norm(v, axis=1)[:, None]]
    return (np.array([a for a, _ in pairs]), np.array([b for _, b in pairs]),
            np.zeros((n_fibres, 3)),
            kernels.Flow(params.kappa_hat, params.omega_inf, sim.kernel_constants(params)))


def _run(many, inputs, params: RodChainParameters, n_fibres: int):
    steps = sim.save_steps(params)
    p0, u0, centre0, flow = inputs
    fibres = kernels.Fibres.allocate(p0, u0, centre0, steps.size, params.Nr)
    many(fibres, flow, params.n_steps, steps)
    return list(fibres[3:])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", action="store_true", help=f"write {RESULT}")
    parser.add_argument("--fibres", type=int, default=40)
    parser.add_argument("--t-end", type=float, default=5.0)
    args = parser.parse_args()
    numba.set_num_threads(1)
    n = args.fibres
    ref = reference.measure()
    rows = []
    for stiffness in STIFFNESS:
        params = RodChainParameters(Nr=30, N=1, Re=0.1, stiffness=stiffness, nu=0.3,
                                    dt=1e-3, t_end=args.t_end, save_every=1000,
                                    variant="thesis")
        inputs = _inputs(params, n)
        warm = RodChainParameters(Nr=30, N=1, Re=0.1, stiffness=stiffness, nu=0.3, dt=1e-3,
                                  t_end=0.01, save_every=5, variant="thesis")
        for many in (kernels.simulate_many, lockstep.simulate_lockstep):
            _run(many, _inputs(warm, n), warm, n)
        one, t_one, k_one = timed(functools.partial(_run, kernels.simulate_many, inputs,
                                                    params, n), 60)
        batch, t_batch, k_batch = timed(functools.partial(_run, lockstep.simulate_lockstep,
                                                          inputs, params, n), 60)
        identical = all(np.array_equal(a, b) for a, b in zip(one, batch, strict=True))
        fibre_steps = n * params.n_steps
        rows.append(f"| {stiffness:.0e} | {fibre_steps / t_one:.3g} "
                    f"({ref.relative(fibre_steps / t_one):.2f}) | {fibre_steps / t_batch:.3g} "
                    f"({ref.relative(fibre_steps / t_batch):.2f}) | {t_one / t_batch:.2f} | "
                    f"{'yes' if identical else 'NO'} |"
                    f" {min(k_one, k_batch)} |")
    lines = [
        f"Measured {datetime.date.today()} with `python -m benchmarks.lockstep` on "
        f"{cpu_model()}, one numba thread, nothing else running: {n} fibres, Nr = 30, "
        f"{args.t_end:g} flow units at dt = 1e-3 (thesis variant), batches of "
        f"{lockstep.BATCH}; median of the repeats. {ref.sentence()} In brackets: the "
        "speed as a multiple of the reference speed.",
        "",
        "| stiffness | one-fibre kernel, fibre-steps/s | lockstep, fibre-steps/s | speed-up "
        "| frames bit-identical | repeats |",
        "|---|---|---|---|---|---|",
        *rows,
    ]
    report(lines, RESULT if args.out else None)


if __name__ == "__main__":
    main()
