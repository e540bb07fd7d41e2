"""Benchmark of the rod-chain kernels (variants "thesis" and "corrected"); not a test.

Measures, in one run on one machine:

* steps per second of one fibre at ``Nr = 10, 30, 100`` for the numba kernel
  (:func:`fibrepro.rodchain.kernels.run`), variant "thesis" and variant "corrected", and
  for the plain-numpy reference step of the thesis variant
  (:func:`fibrepro.rodchain.reference_numpy.step`, dense constraint solve), side by side;
* fibre-steps per second of the many-fibre kernel
  (:func:`fibrepro.rodchain.kernels.simulate_many`) with 1 and 2 numba threads.

Timings are medians of repeats, after a warm-up that also compiles the kernels. The
fibre is flexible (``E/(eta gamma_dot) = 2e3``) and tilted, so that every joint has a
bending and a twisting angle to evaluate. The Octave figure printed at the end is the
one recorded when the reference data of ``tests/data/rodchain_listing`` were made (a
different run, same machine kind; see its README).

Usage: ``python benchmarks/rodchain_steps.py [--quick]``
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

import numba
import numpy as np
from machine import cpu_model  # benchmarks/machine.py (run from benchmarks/ or the root)
from reference import Reference, params_for
from reference import one_fibre_steps_per_second as numba_steps_per_second

from fibrepro.rodchain import kernels
from fibrepro.rodchain import reference_numpy as ref
from fibrepro.rodchain.simulate import initial_vectors, kernel_constants

ROOT = Path(__file__).resolve().parent.parent
P0 = [0.5, 0.5, 2**-0.5]


def numpy_steps_per_second(Nr: int, n_steps: int, repeats: int) -> float:
    prm = params_for(Nr)
    p0, u0 = initial_vectors(P0)
    rates = []
    for _ in range(repeats + 1):
        state = ref.initial_state(p0, u0, prm)
        start = time.perf_counter()
        for _ in range(n_steps):
            state = ref.step(state, prm)
        rates.append(n_steps / (time.perf_counter() - start))
    return statistics.median(rates[1:])


def many_fibre_steps_per_second(Nr: int, n_fibres: int, n_steps: int, threads: int,
                                repeats: int) -> float:
    prm = params_for(Nr)
    rng = np.random.default_rng(0)
    p0 = rng.normal(size=(n_fibres, 3))
    p0 /= np.linalg.norm(p0, axis=1, keepdims=True)
    pairs = [initial_vectors(p) for p in p0]
    p_init = np.array([a for a, _ in pairs])
    u_init = np.array([b for _, b in pairs])
    saves = np.array([0, n_steps], dtype=np.int64)
    constants = kernel_constants(prm)
    centres = np.zeros((n_fibres, 3))
    numba.set_num_threads(threads)
    rates = []
    for _ in range(repeats + 1):
        fibres = kernels.Fibres.allocate(p_init, u_init, centres, 2, Nr)
        failed = fibres.failed_at
        start = time.perf_counter()
        kernels.simulate_many(fibres, kernels.Flow(prm.kappa_hat, prm.omega_inf, constants),
                              n_steps, saves)
        rates.append(n_fibres * n_steps / (time.perf_counter() - start))
        assert (failed < 0).all()
    return statistics.median(rates[1:])




def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer steps and repeats")
    parser.add_argument("--markdown", type=Path, default=None,
                        help="also write the results as a markdown table (for the book)")
    args = parser.parse_args()
    table: list[str] = []
    scale = 0.1 if args.quick else 1.0
    repeats = 3 if args.quick else 7

    print(f"machine: processor={platform.processor()!r} ({cpu_model()}) "
          f"machine={platform.machine()!r} "
          f"cpu_count={os.cpu_count()} python={platform.python_version()} "
          f"numpy={np.__version__} numba={numba.__version__} "
          f"numba threading layer={numba.config.THREADING_LAYER!r}")
    print("\none fibre, steps/s (median of repeats; flexible fibre, tilted)")
    print(f"{'Nr':>5} {'thesis':>12} {'corrected':>12} {'numpy ref':>12} {'speed-up':>9}")
    for Nr in (10, 30, 100):
        n_fast = int(200_000 * scale * 10 / Nr) or 1000
        fast = numba_steps_per_second(Nr, n_fast, repeats)
        corrected = numba_steps_per_second(Nr, n_fast, repeats, "corrected")
        slow = numpy_steps_per_second(Nr, max(int(2000 * scale * 10 / Nr), 20), repeats)
        print(f"{Nr:>5} {fast:>12.4g} {corrected:>12.4g} {slow:>12.4g} {fast / slow:>9.0f}")
        table.append(f"| {Nr} | {fast:.3g} | {corrected:.3g} | {slow:.3g} | {fast / slow:.0f} |")
        if Nr == 30:
            reference = Reference(fast)  # the same workload as benchmarks/reference.py

    print("\nsimulate_many (Nr = 30), fibre-steps/s")
    n_fibres, n_steps = 32, max(int(4000 * scale), 200)
    rates = {}
    for threads in (1, 2):
        if threads > numba.config.NUMBA_NUM_THREADS:
            print(f"  {threads} threads: not available")
            continue
        rates[threads] = many_fibre_steps_per_second(30, n_fibres, n_steps, threads, repeats)
        print(f"  {threads} thread(s): {rates[threads]:.4g}")
    if 1 in rates and 2 in rates:
        print(f"  2-thread / 1-thread: {rates[2] / rates[1]:.2f}x")
    octave = None

    data = ROOT / "tests" / "data" / "rodchain_listing" / "a_rigid_nr10.npz"
    if data.exists():
        with np.load(data) as f:
            octave = (str(f["octave_version"]), float(f["octave_steps_per_second"]))
            print(f"\nOctave {octave[0]} running Appendix A (case a, Nr = 10), "
                  f"recorded with the reference data: {octave[1]:.4g} steps/s")
    if args.markdown:
        lines = [
            f"Measured {time.strftime('%Y-%m-%d')} with `python benchmarks/rodchain_steps.py"
            f"{' --quick' if args.quick else ''}` on {cpu_model()} ({os.cpu_count()} cores), "
            f"numpy {np.__version__}, numba {numba.__version__}; medians of {repeats} "
            "repeats after compilation; a flexible, tilted fibre (E/(eta gamma_dot) = 2e3).",
            "",
            "| Nr | thesis variant, steps/s | corrected variant, steps/s | plain numpy step, "
            "steps/s | numba / numpy |",
            "|---|---|---|---|---|",
            *table,
            "",
            "The thesis variant at Nr = 30 is the reference workload of every timing "
            f"benchmark. {reference.sentence()}",
            "",
        ]
        if 1 in rates and 2 in rates:
            lines.append(f"Many fibres at once (`simulate_many`, Nr = 30, {n_fibres} fibres): "
                         f"{rates[1]:.3g} fibre-steps/s on 1 thread, {rates[2]:.3g} on 2 "
                         f"({rates[2] / rates[1]:.2f}x).")
        if octave:
            lines.append("")
            lines.append(f"The Appendix A listing itself under GNU Octave {octave[0]} ran "
                         f"{octave[1]:.3g} steps/s at Nr = 10 on the same kind of machine "
                         "(recorded when the reference data were made).")
        args.markdown.parent.mkdir(parents=True, exist_ok=True)
        args.markdown.write_text("\n".join(lines) + "\n", encoding="utf-8")


if __name__ == "__main__":
    main()
