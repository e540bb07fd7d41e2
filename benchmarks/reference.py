"""The reference workload: a machine's speed in one number, so times transfer between hosts.

Every timing benchmark runs this small fixed workload in its own process and reports its
times twice: in seconds and in **reference units** (ru). The workload is the thesis
variant's one-fibre kernel (:func:`fibrepro.rodchain.kernels.run`, Appendix A's explicit
scheme) on one flexible, tilted fibre of ``Nr = 30`` rods (``E/(eta gamma_dot) = 2e3``,
``dt = 1e-3``), :data:`N_STEPS` steps on one thread, the median of :data:`REPEATS` runs
after a warm-up that also compiles it (a few seconds in all). Its speed ``S`` is in
fibre-steps per second, and

    1 ru = the time of :data:`STEPS_PER_UNIT` (10^6) fibre-steps of that kernel,
    time in ru = time in seconds * S / 10^6.

A job that takes ``T`` ru takes about ``T * 10^6 / S`` seconds on a host whose reference
speed is ``S``, as far as the job's work scales like the kernel's (numba arithmetic on one
core; a build on ``--cores n`` compares with builds on ``n`` cores). Editing the kernel
changes the unit: tables measured before and after such a change are not in the same ru.

Usage: ``python -m benchmarks.reference [--ru T ...]`` prints this host's speed and, for
each ``T``, the seconds ``T`` ru take here.
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
import time

import numpy as np

from fibrepro.rodchain import RodChainParameters, kernels
from fibrepro.rodchain.simulate import initial_vectors, initialise

NR = 30
N_STEPS = 200_000
REPEATS = 3
STEPS_PER_UNIT = 1.0e6
P0 = (0.5, 0.5, 2**-0.5)


def params_for(Nr: int, variant: str = "thesis") -> RodChainParameters:
    """The reference fibre's parameters at ``Nr`` rods (flexible: every joint bends)."""
    return RodChainParameters(Nr=Nr, N=1, Re=0.1, stiffness=2e3, dt=1e-3, t_end=1.0,
                              variant=variant)


def one_fibre_steps_per_second(Nr: int, n_steps: int, repeats: int,
                               variant: str = "thesis") -> float:
    """Median steps per second of ``kernels.run`` on the reference fibre over ``repeats``
    runs of ``n_steps`` steps, after one more run that compiles and warms it."""
    prm = params_for(Nr, variant)
    p0, u0 = initial_vectors(list(P0), symmetric_u0="u0" in prm.fixes)
    saves = np.array([0], dtype=np.int64)
    rates = []
    for _ in range(repeats + 1):  # the first is the warm-up
        arrays, constants = initialise(prm, p0, u0)
        out = [np.empty((1, Nr, 3)) for _ in range(3)] + [np.empty((1, 3))]
        start = time.perf_counter()
        failed = kernels.run(arrays.state, prm.kappa_hat, prm.omega_inf, constants, 1,
                             n_steps, saves, tuple(out), arrays.r_old, arrays.work)
        rates.append(n_steps / (time.perf_counter() - start))
        if failed >= 0:
            raise RuntimeError(f"the reference fibre went unstable at step {failed}")
    return statistics.median(rates[1:])


@dataclasses.dataclass(frozen=True)
class Reference:
    """A host's reference speed: ``steps_per_second`` fibre-steps per second of the
    reference workload."""

    steps_per_second: float

    def __post_init__(self) -> None:
        if not (np.isfinite(self.steps_per_second) and self.steps_per_second > 0):
            raise ValueError("steps_per_second must be positive and finite, got "
                             f"{self.steps_per_second!r}")

    def units(self, seconds: float) -> float:
        """``seconds`` on this host in reference units: ``seconds * S / 10^6``."""
        return seconds * self.steps_per_second / STEPS_PER_UNIT

    def seconds(self, units: float) -> float:
        """The seconds ``units`` ru take on this host: ``units * 10^6 / S``."""
        return units * STEPS_PER_UNIT / self.steps_per_second

    def sentence(self) -> str:
        """The benchmark report's sentence that states the reference speed and the unit."""
        return (f"Reference speed {self.steps_per_second:.3g} fibre-steps/s: the "
                f"one-fibre kernel, thesis variant, Nr = {NR}, one thread "
                f"(`python -m benchmarks.reference`); 1 ru = the time of "
                f"{STEPS_PER_UNIT:,.0f} of its fibre-steps = "
                f"{self.seconds(1.0):.3g} s here.")

    def relative(self, rate: float) -> float:
        """A speed in fibre-steps per second as a multiple of the reference speed."""
        return rate / self.steps_per_second

    def both(self, seconds: float) -> str:
        """``seconds`` in seconds and in ru, for a table cell: ``"884 s = 228 ru"``."""
        return f"{_figure(seconds)} s = {_figure(self.units(seconds))} ru"


def _figure(x: float) -> str:
    """``x`` to three significant digits, without an exponent from 100 up."""
    return f"{x:.0f}" if abs(x) >= 100 else f"{x:.3g}"


def measure(n_steps: int = N_STEPS, repeats: int = REPEATS) -> Reference:
    """Run the reference workload now, in this process (one numba thread), and return
    this host's :class:`Reference`. The caller's numba thread count is restored."""
    import numba

    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        return Reference(one_fibre_steps_per_second(NR, n_steps, repeats))
    finally:
        numba.set_num_threads(threads)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ru", type=float, nargs="*", default=[],
                        help="reference units to convert to this host's seconds")
    args = parser.parse_args()
    ref = measure()
    print(ref.sentence())
    for units in args.ru:
        print(f"{units:g} ru = {_figure(ref.seconds(units))} s on this host")


if __name__ == "__main__":
    main()
