"""Benchmark: the thesis variant's lockstep kernel against the one-fibre kernel; not a test.

Runs the same fibres (Nr = 30, 40 isotropic directions, 5 flow units at the thesis's
dt = 1e-3) through :func:`fibrepro.rodchain.kernels.simulate_many` (one fibre at a time)
and :func:`fibrepro.rodchain.lockstep.simulate_lockstep` (batches of
:data:`~fibrepro.rodchain.lockstep.BATCH` fibres, one SIMD lane each), both on one numba
thread, side by side in one run, medians of three repeats after a warm-up that compiles
both. Checks that the saved frames are bit-identical and reports fibre-steps per second
and the ratio, also as multiples of the reference speed (:mod:`benchmarks.reference`,
measured in the same run). Writes ``benchmarks/results/lockstep.md`` with ``--out``.

What bounds the lockstep kernel, measured in the same run: the two libm ``acos`` calls
per joint and step (scalar: no vector form rounds as libm does), timed on the cosines of
the run's own frames, and the divisions (:func:`divisions_per_step`, each lane's quotient
correctly rounded, so none may become a multiplication), timed at the divider's vector
throughput (a lower bound: independent quotients). Both as shares of the lockstep
kernel's time per fibre-step. ``--widths`` also runs the kernel in fresh processes
(a temporary numba cache) with AVX-512 allowed (LLVM's ``prefer-256-bit`` tuning off, so
8 fibres per instruction) at several batch sizes, reporting each one's speed-up over the
one-fibre kernel in that process, its bit identity, and the 512-bit instructions in the
compiled batch loop.

Usage: ``python -m benchmarks.lockstep [--out] [--widths]``
"""

from __future__ import annotations

import argparse
import datetime
import functools
import importlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np
from numba import njit

from benchmarks import reference
from benchmarks.machine import cpu_model, report, timed
from fibrepro.rodchain import RodChainParameters, kernels, lockstep

sim = importlib.import_module("fibrepro.rodchain.simulate")
RESULT = Path(__file__).resolve().parent / "results" / "lockstep.md"
STIFFNESS = (2.0e3, 1.0e4, 2.0e5)
#: (AVX-512 allowed, batch) of the ``--widths`` runs; the first is the default build
WIDTHS = ((False, 20), (True, 16), (True, 24), (True, 32))


def divisions_per_step(Nr: int) -> int:
    """Divisions of one lane's step of :mod:`fibrepro.rodchain.lockstep` at ``Nr`` rods.

    Per rod: two rotations (``_turn``: three quotients and two in ``norm3_lanes``) and
    the velocity's three ``/ dt``; per joint: the twist cosine (one, and two in its norm),
    the bending axis (three, and two in its norm) and the elimination's ``1 / det``; and
    the centre's three ``/ Nr``.
    """
    return 13 * Nr + 9 * (Nr - 1) + 3


def acos_per_step(Nr: int) -> int:
    """libm ``acos`` calls of one lane's step: bending and twist at every joint."""
    return 2 * (Nr - 1)


@njit(cache=True)
def _acos_loop(cosine: np.ndarray, out: np.ndarray, repeats: int) -> None:
    for _ in range(repeats):
        for k in range(cosine.size):
            out[k] = math.acos(cosine[k])


@njit(cache=True, error_model="numpy")
def _divide_loop(a: np.ndarray, b: np.ndarray, out: np.ndarray, repeats: int) -> None:
    for _ in range(repeats):
        for k in range(a.size):
            out[k] = a[k] / b[k]


def _per_call(loop, arrays: tuple, count: int) -> float:
    """Median seconds per element of ``loop(*arrays, repeats)`` (about 0.2 s a run)."""
    loop(*arrays, 1)
    repeats = max(1, int(2e7 // count))
    times = []
    for _ in range(3):
        start = time.perf_counter()
        loop(*arrays, repeats)
        times.append(time.perf_counter() - start)
    return sorted(times)[1] / (repeats * count)


def frame_cosines(p: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The cosines the kernel's ``acos`` reads, at saved frames ``p``, ``u`` (..., Nr, 3):
    bending ``p[i-1] . p[i]`` and twist ``u[i-1] . w / |w|``, ``w`` = ``u[i-1]`` normal to
    ``p[i]``; those the ``10 eps`` guard skips in the one-fibre kernel left out."""
    dot = functools.partial(np.einsum, "...c,...c->...")
    q, b = u[..., :-1, :], p[..., 1:, :]
    w = q - dot(q, b)[..., None] * b
    c = np.concatenate([dot(p[..., :-1, :], b).ravel(),
                        (dot(q, w) / np.linalg.norm(w, axis=-1)).ravel()])
    return c[np.abs(1.0 - c) >= 10 * np.finfo(float).eps]


def acos_seconds(cosine: np.ndarray) -> float:
    """Median seconds of one libm ``acos`` call on ``cosine``'s values (not empty)."""
    return _per_call(_acos_loop, (cosine, np.empty_like(cosine)), cosine.size)


def division_seconds() -> float:
    """Seconds per quotient of a vectorised loop of independent divisions."""
    rng = np.random.default_rng(5)
    a, b = rng.uniform(1.0, 2.0, 4000), rng.uniform(1.0, 2.0, 4000)
    return _per_call(_divide_loop, (a, b, np.empty_like(a)), a.size)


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


def _params(stiffness: float, t_end: float, save_every: int) -> RodChainParameters:
    return RodChainParameters(Nr=30, N=1, Re=0.1, stiffness=stiffness, nu=0.3, dt=1e-3,
                              t_end=t_end, save_every=save_every, variant="thesis")


def _side_by_side(stiffness: float, n: int, t_end: float) -> dict:
    """Both kernels on the same fibres, after a warm-up: medians, frames, bit identity."""
    params = _params(stiffness, t_end, 100)  # frames for the cosines the acos reads
    warm = _params(stiffness, 0.01, 5)
    for many in (kernels.simulate_many, lockstep.simulate_lockstep):
        _run(many, _inputs(warm, n), warm, n)
    runs = {}
    for many in (kernels.simulate_many, lockstep.simulate_lockstep):
        runs[many] = timed(functools.partial(_run, many, _inputs(params, n), params, n), 60)
    (one, t_one, k_one), (batch, t_batch, k_batch) = runs.values()
    return {"fibre_steps": n * params.n_steps, "t_one": t_one, "t_batch": t_batch,
            "repeats": min(k_one, k_batch), "frames": batch,
            "identical": all(np.array_equal(a, b) for a, b in zip(one, batch, strict=True))}


def _variant(batch: int, n: int, t_end: float) -> None:
    """``--variant``: one side-by-side run at ``batch`` lanes in this (fresh) process."""
    lockstep.BATCH = batch  # read when the kernel compiles, which happens below
    numba.set_num_threads(1)
    run = _side_by_side(1.0e4, n, t_end)
    asm = "".join(lockstep._run_batch.inspect_asm().values())
    print(json.dumps({"speedup": run["t_one"] / run["t_batch"], "identical": run["identical"],
                      "zmm": sum("zmm" in line for line in asm.splitlines())}))


def _widths(n: int, t_end: float) -> list[str]:
    """The ``--widths`` table rows, each from its own process and numba cache."""
    import llvmlite.binding as llvm

    rows = []
    for wide, batch in WIDTHS:
        env = dict(os.environ)
        if wide:
            env["NUMBA_CPU_FEATURES"] = llvm.get_host_cpu_features().flatten() + ",-prefer-256-bit"
        with tempfile.TemporaryDirectory() as cache:
            env["NUMBA_CACHE_DIR"] = cache
            out = subprocess.run([sys.executable, "-m", "benchmarks.lockstep", "--variant",
                                  str(batch), "--fibres", str(n), "--t-end", str(t_end)],
                                 env=env, capture_output=True, text=True, check=True)
        got = json.loads(out.stdout.strip().splitlines()[-1])
        rows.append(f"| {'AVX-512 allowed' if wide else 'default (256-bit)'} | {batch} | "
                    f"{got['speedup']:.2f} | {'yes' if got['identical'] else 'NO'} | "
                    f"{got['zmm']} |")
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", action="store_true", help=f"write {RESULT}")
    parser.add_argument("--widths", action="store_true", help="also the AVX-512 batch sizes")
    parser.add_argument("--variant", type=int, help=argparse.SUPPRESS)
    parser.add_argument("--fibres", type=int, default=40)
    parser.add_argument("--t-end", type=float, default=5.0)
    args = parser.parse_args()
    n = args.fibres
    if args.variant:
        _variant(args.variant, n, args.t_end)
        return
    numba.set_num_threads(1)
    load = os.getloadavg()[0]
    ref = reference.measure()
    rows = []
    for stiffness in STIFFNESS:
        run = _side_by_side(stiffness, n, args.t_end)
        steps = run["fibre_steps"]
        per_step = run["t_batch"] / steps
        t_acos = acos_seconds(frame_cosines(*run["frames"][:2])) * acos_per_step(30)
        t_div = division_seconds() * divisions_per_step(30)
        rows.append(f"| {stiffness:.0e} | {steps / run['t_one']:.3g} "
                    f"({ref.relative(steps / run['t_one']):.2f}) | {steps / run['t_batch']:.3g} "
                    f"({ref.relative(steps / run['t_batch']):.2f}) | "
                    f"{run['t_one'] / run['t_batch']:.2f} | {t_acos / per_step:.0%} | "
                    f"{t_div / per_step:.0%} | {'yes' if run['identical'] else 'NO'} |"
                    f" {run['repeats']} |")
    lines = [
        f"Measured {datetime.date.today()} with `python -m benchmarks.lockstep"
        f"{' --widths' if args.widths else ''}` on {cpu_model()}, one numba thread, load "
        f"average {load:.1f} at the start: {n} fibres, Nr = 30, "
        f"{args.t_end:g} flow units at dt = 1e-3 (thesis variant), batches of "
        f"{lockstep.BATCH}; median of the repeats. {ref.sentence()} In brackets: the "
        "speed as a multiple of the reference speed. The last two time columns: the "
        f"{acos_per_step(30)} libm `acos` calls and the {divisions_per_step(30)} divisions "
        "(at the divider's throughput) of a fibre-step, as shares of the lockstep "
        "kernel's time.",
        "",
        "| stiffness | one-fibre kernel, fibre-steps/s | lockstep, fibre-steps/s | speed-up "
        "| `acos` | divisions | frames bit-identical | repeats |",
        "|---|---|---|---|---|---|---|---|",
        *rows,
    ]
    if args.widths:
        lines += ["", "Vector width and batch size (stiffness 1e4, each in its own process, "
                  "compiled afresh; speed-up over the one-fibre kernel in that process):", "",
                  "| instructions | batch | speed-up | frames bit-identical "
                  "| 512-bit instructions in the batch loop |", "|---|---|---|---|---|",
                  *_widths(n, args.t_end)]
    report(lines, RESULT if args.out else None)


if __name__ == "__main__":
    main()
