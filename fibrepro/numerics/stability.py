"""The stability map: the largest stable step of each rod-chain integrator.

For one fibre (``Nr`` rods, stiffness ``E/(eta gamma_dot)``, an initial orientation) and
one integrator, a *run* integrates the straight fibre at rest for ``t_end`` flow units and
ends in one of three ways:

``"stable"``
    it reached ``t_end`` with a finite state;
``"unstable"``
    it stopped with :class:`~fibrepro.rodchain.RodChainUnstable` (a NaN, an angular
    velocity above the bound, a centre slipping through the fluid, or an adaptive step
    collapsing), at the time recorded;
``"budget"``
    an adaptive method used up its step budget (``max_steps``) first, or a fixed step
    would have cost more than ``max_rod_steps`` (the run is then not started).

No run may end with a non-finite state and no error: :func:`run_once` checks the state
it returns and raises :class:`SilentNaN` if it is not finite, so that such a run would
stop the map instead of being recorded.

Fixed-step methods (the explicit scheme of thesis Appendix A for either model variant,
Sec. 2.3.4 Eqs. 2.73-2.85, and RK4 on the corrected variant's ODE form) are run down a
1-2-5 ladder of steps from the largest (:func:`step_ladder`); the first stable step is the
*largest stable step on the ladder* (the true limit lies between it and the next larger
rung, which was unstable within ``t_end``). Adaptive methods (DOPRI5, Radau IIA) choose
their own steps: their entry is one run at the map's tolerances, with its mean step.

Invariants of each run, at its last state: the largest deviation of a rod direction from
the unit sphere (``| |p_i| - 1 |``), the largest gap at a joint between the ends of
neighbouring rods (``|r_{i+1} - r_i - N (p_i + p_{i+1})|``, zero by construction in the
ODE form, whose positions follow from the directions), and the drift of the centre of
mass from its start at the origin, where simple shear is at rest.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from fibrepro.rodchain import Integrator, RodChainParameters, RodChainUnstable, solve
from fibrepro.rodchain.solver import SCHEME

#: the configuration field that says what each label of the map runs
INTEGRATORS_FIELD = "numerics.stability_map.integrators"
#: right-hand-side evaluations per step of each fixed-step method (cost estimates)
STAGES: dict[str, int] = {SCHEME: 1, "rk4": 4}

#: initial directions of the straight fibre (x1 flow, x2 vorticity, x3 gradient)
ORIENTATIONS: dict[str, tuple[float, float, float]] = {
    "shear_plane": (math.sqrt(0.5), 0.0, math.sqrt(0.5)),
    "vorticity": (0.0, 1.0, 0.0),
    "flow": (1.0, 0.0, 0.0),
    # (1/2, 1/2, 1/sqrt 2), the start of benchmarks/work_precision.py; not (1, 1, 1), for
    # which the listing's default body vector [1, 1, 1] x p0 of the thesis variant vanishes
    "oblique": (0.5, 0.5, math.sqrt(0.5)),
}
STATUSES: tuple[str, ...] = ("stable", "unstable", "budget")


class SilentNaN(RuntimeError):
    """An integrator returned a non-finite state without raising (must never happen)."""


@dataclass(frozen=True)
class Fibre:
    """The fibre and flow constants of a run (``rod_chain`` section: ``N``, ``Re``, ``nu``)."""

    Nr: int
    stiffness: float
    orientation: str
    N: int = 1
    Re: float = 0.1
    nu: float = 0.3

    def __post_init__(self) -> None:
        if self.orientation not in ORIENTATIONS:
            raise ValueError(f"orientation must be one of {tuple(ORIENTATIONS)}, got "
                             f"{self.orientation!r}")

    @property
    def p0(self) -> NDArray[np.float64]:
        return np.array(ORIENTATIONS[self.orientation])

    def parameters(self, variant: str, dt: float, t_end: float) -> RodChainParameters:
        n_steps = max(1, round(t_end / dt))
        return RodChainParameters(Nr=self.Nr, N=self.N, Re=self.Re, stiffness=self.stiffness,
                                  nu=self.nu, dt=dt, t_end=t_end, save_every=n_steps,
                                  variant=variant)


@dataclass(frozen=True)
class MapIntegrator:
    """One integrator of the map: its ``label`` (file names, tables, the artifacts'
    ``integrator`` coordinate), the model ``variant`` it runs and its configured
    :class:`~fibrepro.rodchain.Integrator`. A fixed-step one (the explicit scheme, RK4) is
    run down the ladder, an adaptive one once at its tolerances."""

    label: str
    variant: str
    integrator: Integrator

    @property
    def fixed_step(self) -> bool:
        return not self.integrator.adaptive

    @property
    def stages(self) -> int:
        """Right-hand sides per step (fixed-step methods)."""
        return STAGES[self.integrator.method]

    def at_step(self, dt: float | None) -> Integrator:
        """The integrator of one run: RK4 at the rung ``dt`` (the scheme's step goes into
        the parameters instead; an adaptive one is as configured)."""
        if self.integrator.method == "rk4":
            return Integrator("rk4", dt=dt)
        return self.integrator


def map_integrator(settings: Mapping[str, Any], label: str) -> MapIntegrator:
    """The integrator ``label`` of ``settings["integrators"]`` (the section
    ``numerics.stability_map``), checked: errors name the field."""
    table = settings["integrators"]
    if label not in table:
        raise ValueError(f"numerics.stability_map.methods: {label!r} is not one of the "
                         f"configured integrators ({INTEGRATORS_FIELD}: {', '.join(table)})")
    field = f"{INTEGRATORS_FIELD}.{label}"
    entry = table[label]
    integrator = Integrator.from_config(entry["integrator"], f"{field}.integrator")
    if entry["variant"] == "thesis" and integrator.method != SCHEME:
        raise ValueError(f"{field}.integrator.method: {integrator.method!r} is invalid: the "
                         "thesis variant has no ODE form, only the explicit scheme "
                         f"({SCHEME!r})")
    return MapIntegrator(label, str(entry["variant"]), integrator)


@dataclass(frozen=True)
class Run:
    """Outcome of one run (see the module docstring); NaN where a field does not apply."""

    method: str
    status: str
    step: float            # the fixed step, or the adaptive method's mean step
    t_reached: float       # flow units reached (t_end when stable)
    n_steps: int           # accepted steps taken (0 when not started)
    n_rhs: int             # right-hand-side evaluations (per rod chain)
    unit_error: float      # max | |p_i| - 1 | (adaptive: before each projection)
    joint_gap: float       # max joint gap at the end
    centre_drift: float    # |x_cm(t) - x_cm(0)| at the end
    wall_s: float          # wall time of the run


def step_ladder(largest: float, smallest: float) -> list[float]:
    """The 1-2-5 steps from the largest rung ``<= largest`` down to ``>= smallest``."""
    if not (0.0 < smallest <= largest and math.isfinite(largest)):
        raise ValueError(f"the ladder needs 0 < smallest_step <= largest_step, got "
                         f"{smallest!r} and {largest!r}")
    rungs = []
    for exponent in range(math.floor(math.log10(largest)) + 1,
                          math.floor(math.log10(smallest)) - 2, -1):
        for mantissa in (5.0, 2.0, 1.0):
            step = float(f"{mantissa}e{exponent}")
            if smallest * (1 - 1e-12) <= step <= largest * (1 + 1e-12):
                rungs.append(step)
    return rungs


def _joint_gap(p: NDArray[np.float64], r: NDArray[np.float64], N: float) -> float:
    """Largest ``|r_{i+1} - r_i - N (p_i + p_{i+1})|`` over the joints (0 for one rod)."""
    if p.shape[0] < 2:
        return 0.0
    gap = r[1:] - r[:-1] - N * (p[1:] + p[:-1])
    return float(np.max(np.linalg.norm(gap, axis=-1)))


def _unit_error(p: NDArray[np.float64]) -> float:
    return float(np.max(np.abs(np.linalg.norm(p, axis=-1) - 1.0)))


def _run(fibre: Fibre, chosen: MapIntegrator, t_end: float, *, dt: float | None = None,
         max_steps: int = 10_000_000) -> Run:
    """One run through :func:`fibrepro.rodchain.solve`, saving the start and the end."""
    how = chosen.at_step(dt)
    method = chosen.label
    scheme = how.method == SCHEME
    params = fibre.parameters(chosen.variant, dt if scheme else 1e-3, t_end)
    step = math.nan if dt is None else dt
    start = time.perf_counter()
    try:
        ds, stats = solve(params, fibre.p0, how, t_save=None if scheme else [0.0, t_end],
                          body_vectors=False, max_steps=max_steps)
    except RodChainUnstable as error:
        return Run(method, "unstable", step, float(error.time), int(error.step),
                   int(error.step) if scheme else 0, math.nan, math.nan, math.nan,
                   time.perf_counter() - start)
    except RuntimeError as error:  # the step budget (integrate's max_steps)
        if "max_steps" not in str(error):
            raise
        return Run(method, "budget", math.nan, math.nan, max_steps, 0, math.nan, math.nan,
                   math.nan, time.perf_counter() - start)
    wall = time.perf_counter() - start
    p, r, rm = (ds[name].values[-1] for name in ("p", "r", "rm"))
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(r)) and np.all(np.isfinite(rm))):
        raise SilentNaN(f"{method} returned a non-finite state without an error: {fibre}"
                        + ("" if dt is None else f", dt = {dt}"))
    drift = float(np.linalg.norm(rm - ds["rm"].values[0]))
    if scheme:
        return Run(method, "stable", step, float(ds["time"].values[-1]), stats.n_steps,
                   stats.nfev, _unit_error(p), _joint_gap(p, r, fibre.N), drift, wall)
    # the ODE form places the rods from their directions: no joint gap by construction
    return Run(method, "stable", t_end / stats.n_steps if dt is None else dt, t_end,
               stats.n_steps, stats.nfev, float(stats.max_unit_error), 0.0, drift, wall)


def run_once(fibre: Fibre, chosen: MapIntegrator, t_end: float, *, dt: float | None = None,
             max_steps: int = 1_000_000) -> Run:
    """One run of ``chosen`` on ``fibre`` over ``t_end`` flow units (``dt``: the fixed
    step of a fixed-step integrator; an adaptive one runs at its own tolerances within
    ``max_steps`` accepted steps)."""
    if chosen.fixed_step != (dt is not None):
        raise ValueError(f"{chosen.label}: give dt for a fixed-step integrator and only "
                         f"for one (method {chosen.integrator.method!r}, dt = {dt!r})")
    if chosen.fixed_step:
        return _run(fibre, chosen, t_end, dt=dt)
    return _run(fibre, chosen, t_end, max_steps=max_steps)


def largest_stable_step(run: Callable[[float], Run], ladder: Sequence[float],
                        cost: Callable[[float], float], max_cost: float
                        ) -> tuple[Run | None, list[Run]]:
    """Walk down ``ladder`` until a run is stable: (that run or None, the runs tried).

    A rung whose ``cost`` exceeds ``max_cost`` is not run: the walk ends there with a
    ``"budget"`` entry for it, so that the map reports an upper bound instead.
    """
    tried: list[Run] = []
    for step in ladder:
        if cost(step) > max_cost:
            tried.append(Run("", "budget", step, math.nan, 0, 0, math.nan, math.nan,
                             math.nan, 0.0))
            return None, tried
        outcome = run(step)
        tried.append(outcome)
        if outcome.status == "stable":
            return outcome, tried
    return None, tried


def rod_steps(chosen: MapIntegrator, Nr: int, dt: float, t_end: float) -> float:
    """Cost estimate of a fixed-step run: steps x stages x rods."""
    return chosen.stages * Nr * t_end / dt


def map_cells(methods: Sequence[str], stiffness: Sequence[float], Nr: Sequence[int],
              orientations: Sequence[str]) -> Iterator[tuple[str, float, int, str]]:
    """Every (method, stiffness, Nr, orientation) cell of the map, in a fixed order."""
    for method in methods:
        for n in Nr:
            for E in stiffness:
                for orientation in orientations:
                    yield method, float(E), int(n), orientation


def cell_record(run: Run | None, tried: list[Run]) -> dict[str, object]:
    """One row of the map: the stable run's fields, the rungs tried and the smallest
    unstable step above it."""
    unstable = [r.step for r in tried if r.status == "unstable"]
    budget = [r for r in tried if r.status == "budget"]
    row: dict[str, object] = {
        "status": "stable" if run is not None else ("budget" if budget else "unstable"),
        "rungs_tried": len(tried),
        "smallest_unstable_step": min(unstable) if unstable else math.nan,
        "earliest_blow_up": min((r.t_reached for r in tried if r.status == "unstable"),
                                default=math.nan),
    }
    source = run if run is not None else Run("", "", math.nan, math.nan, 0, 0, math.nan,
                                             math.nan, math.nan, 0.0)
    for key, value in asdict(source).items():
        if key not in ("method", "status"):
            row[key] = value
    if run is None and budget:
        row["step"] = math.nan
        row["budget_step"] = budget[0].step
    else:
        row["budget_step"] = math.nan
    row["wall_s"] = float(sum(r.wall_s for r in tried))
    return row
