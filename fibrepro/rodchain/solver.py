"""One entry point for integrating rod chains: :func:`solve` (one fibre), :func:`solve_many`.

An :class:`Integrator` names how a rod chain is advanced:

``"scheme"``
    the explicit scheme of Appendix A (:func:`~.simulate.simulate`, Eqs. 2.78, 2.82) at
    ``params.dt``, for either variant; the only form the thesis variant has;
``"rk4"``, ``"dopri5"``, ``"radau"``, ``"scipy-radau"``, ``"scipy-bdf"``, ``"scipy-lsoda"``
    an integrator of the corrected variant's ODE (:mod:`.ode`,
    :func:`~.integrators.integrate`), its states turned into the scheme's frames by
    :func:`~.frames.ode_run`.

Whichever it is, :func:`solve` returns the frames as the Dataset of
:func:`~.simulate.simulate` and the work as an :class:`~.integrators.IntegrationStats`.
The explicit scheme evaluates the loads once per step: it reports ``n_steps`` steps,
``nfev = n_steps`` right-hand sides, no rejected step, no Jacobian, no factorisation.

In a configuration an integrator is a mapping ``{method, rtol, atol}`` (the schema's
``$defs/integrator``), read by :meth:`Integrator.from_config`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from .frames import ode_run
from .integrators import ADAPTIVE, METHODS, IntegrationStats, check_positive
from .parameters import RodChainParameters
from .simulate import OMEGA_BOUND, RodChainUnstable, save_steps, simulate, simulate_ensemble

SCHEME = "scheme"
#: every method an :class:`Integrator` may name
INTEGRATOR_METHODS: tuple[str, ...] = (SCHEME, *METHODS)
#: relative tolerance on saved times matching the explicit scheme's step grid
TIME_TOLERANCE = 1e-9


@dataclass(frozen=True)
class Integrator:
    """How a rod chain is integrated (module docstring).

    ``rtol`` and ``atol`` (both required) belong to the adaptive methods
    (:data:`~.integrators.ADAPTIVE`); ``dt`` (optional, default ``params.dt``) to
    ``"rk4"``; the explicit scheme takes neither, its step is ``params.dt``.
    """

    method: str
    rtol: float | None = None
    atol: float | None = None
    dt: float | None = None

    def __post_init__(self) -> None:
        if self.method not in INTEGRATOR_METHODS:
            raise ValueError(f"method must be one of {INTEGRATOR_METHODS}, got {self.method!r}")
        adaptive = self.method in ADAPTIVE
        for name in ("rtol", "atol"):
            value = getattr(self, name)
            if adaptive:
                if value is None:
                    raise ValueError(f"{name} is required with method {self.method!r} "
                                     "(a number > 0)")
                object.__setattr__(self, name, check_positive(name, value))
            elif value is not None:
                raise ValueError(f"{name} applies to the adaptive methods {ADAPTIVE}, not to "
                                 f"{self.method!r}")
        if self.dt is not None:
            if self.method != "rk4":
                raise ValueError(f"dt applies to method 'rk4' only, not to {self.method!r} "
                                 "(the explicit scheme's step is params.dt)")
            object.__setattr__(self, "dt", check_positive("dt", self.dt))

    @classmethod
    def from_config(cls, section: Mapping[str, Any], field: str) -> Integrator:
        """The integrator of a configuration mapping ``{method, rtol, atol}`` at ``field``
        (a dotted path, named in every error)."""
        if not isinstance(section, Mapping):
            raise ValueError(f"{field} must be a mapping with keys method, rtol, atol, got "
                             f"{section!r}")
        unknown = sorted(set(section) - {"method", "rtol", "atol"}, key=str)
        if unknown:
            raise ValueError(f"{field}: unknown key(s) {unknown} (accepted: method, rtol, atol)")
        try:
            return cls(str(section.get("method")), section.get("rtol"), section.get("atol"))
        except ValueError as error:
            raise ValueError(f"{field}.{error}") from None

    @property
    def adaptive(self) -> bool:
        return self.method in ADAPTIVE

    def settings(self) -> dict[str, Any]:
        """``{"method": ...}`` plus whichever of ``rtol``, ``atol``, ``dt`` are set."""
        out: dict[str, Any] = {"method": self.method}
        out.update({k: getattr(self, k) for k in ("rtol", "atol", "dt")
                    if getattr(self, k) is not None})
        return out


def _check_integrator(integrator: object) -> Integrator:
    if not isinstance(integrator, Integrator):
        raise ValueError(f"integrator must be a fibrepro.rodchain.Integrator, got "
                         f"{type(integrator).__name__}")
    return integrator


def _scheme_times(params: RodChainParameters, t_save: ArrayLike | None) -> None:
    """The explicit scheme saves at its own steps: ``t_save`` must be those times."""
    if t_save is None:
        return
    expected = save_steps(params) * params.dt
    given = np.asarray(t_save, dtype=float).reshape(-1)
    if given.shape != expected.shape or not np.allclose(
            given, expected, rtol=TIME_TOLERANCE, atol=TIME_TOLERANCE * params.dt):
        raise ValueError("t_save: the explicit scheme saves every params.save_every steps of "
                         f"params.dt ({expected.size} times from 0 to {expected[-1]:g}); "
                         "give those times or None")


def _unit_error(p: NDArray[np.float64]) -> float:
    return float(np.max(np.abs(np.linalg.norm(p, axis=-1) - 1.0)))


def scheme_stats(params: RodChainParameters, wall: float, p: NDArray[np.float64]
                 ) -> IntegrationStats:
    """The explicit scheme's work: one load evaluation per step, nothing rejected."""
    return IntegrationStats(SCHEME, params.n_steps, 0, 0, params.n_steps, 0, 0, wall,
                            _unit_error(p))


def solve(params: RodChainParameters, p0: ArrayLike, integrator: Integrator, *,
          t_save: ArrayLike | None = None, body_vectors: bool = True,
          omega_bound: float = OMEGA_BOUND, max_steps: int = 10_000_000
          ) -> tuple[xr.Dataset, IntegrationStats]:
    """Integrate one straight fibre at rest along the unit vector ``p0``.

    ``t_save``: the saved times (default, and for the explicit scheme the only choice,
    ``save_steps(params) * params.dt``). ``body_vectors=False`` omits ``u`` from an ODE
    integrator's frames (it is carried over sub-frames, :func:`~.frames.ode_run`) and
    from the scheme's. ``omega_bound``: the stability bound; ``max_steps``: the step
    budget of the adaptive methods (exceeding it raises ``RuntimeError``).

    Returns the frames (the Dataset of :func:`~.simulate.simulate`; from an ODE integrator
    without the ``step`` coordinate) and the work. Raises ``ValueError`` on bad input and
    :class:`~.simulate.RodChainUnstable` when the integration blows up.
    """
    how = _check_integrator(integrator)
    if how.method == SCHEME:
        _scheme_times(params, t_save)
        start = time.perf_counter()
        ds = simulate(params, p0, omega_bound=omega_bound)
        stats = scheme_stats(params, time.perf_counter() - start, ds["p"].values)
    else:
        ds, stats = ode_run(params, p0, how.method, rtol=how.rtol, atol=how.atol, dt=how.dt,
                            t_save=t_save, body_vectors=body_vectors,
                            omega_bound=omega_bound, max_steps=max_steps)
    if not body_vectors:
        ds = ds.drop_vars("u", errors="ignore")
    return ds, stats


def solve_many(params: RodChainParameters, p0: ArrayLike, integrator: Integrator, *,
               t_save: ArrayLike | None = None, body_vectors: bool = True,
               omega_bound: float = OMEGA_BOUND, unstable: str = "raise"
               ) -> tuple[xr.Dataset, list[IntegrationStats]]:
    """:func:`solve` from each row of ``p0`` (``(n_fibres, 3)``), same parameters.

    The explicit scheme runs the fibres together (:func:`~.simulate.simulate_ensemble`:
    lockstep batches for the thesis variant, bit-identical to one fibre at a time); an
    ODE integrator runs them one after the other. The Dataset has a leading ``fibre``
    dimension; the stats are per returned fibre (the scheme's wall time is the ensemble's
    share per fibre). ``unstable="mark"`` returns the stable fibres only, coordinate
    ``fibre`` their rows of ``p0``, and names the others in the attributes
    ``unstable_fibres`` and ``unstable_steps`` (adaptive methods: the accepted steps
    reached) instead of raising.
    """
    how = _check_integrator(integrator)
    if unstable not in ("raise", "mark"):
        raise ValueError(f"unstable must be 'raise' or 'mark', got {unstable!r}")
    starts = np.asarray(p0, dtype=float)
    if how.method == SCHEME:
        _scheme_times(params, t_save)
        start = time.perf_counter()
        ds = simulate_ensemble(params, starts, omega_bound=omega_bound, unstable=unstable)
        wall = (time.perf_counter() - start) / max(starts.shape[0], 1)
        stats = [scheme_stats(params, wall, ds["p"].values[f]) for f in range(ds.sizes["fibre"])]
        return (ds if body_vectors else ds.drop_vars("u")), stats
    if starts.ndim != 2 or starts.shape[1] != 3 or starts.shape[0] < 1:
        raise ValueError(f"p0 must have shape (n_fibres, 3), got {starts.shape}")
    runs, stats, kept, bad, bad_steps = [], [], [], [], []
    for f, p in enumerate(starts):
        try:
            ds, st = solve(params, p, how, t_save=t_save, body_vectors=body_vectors,
                           omega_bound=omega_bound)
        except RodChainUnstable as error:
            if unstable == "raise":
                raise RodChainUnstable(error.time, error.dt, error.step, error.omega_bound,
                                       fibre=f) from error
            bad.append(f)
            bad_steps.append(int(error.step))
            continue
        runs.append(ds)
        stats.append(st)
        kept.append(f)
    if not runs:
        raise RodChainUnstable(float("nan"), float("nan"), bad_steps[0], omega_bound,
                               fibre=bad[0])
    out = xr.concat(runs, dim="fibre", combine_attrs="drop_conflicts")
    if unstable == "mark":
        out = out.assign_coords(fibre=("fibre", np.array(kept), {"long_name": "row of p0"}))
        out.attrs.update(unstable_fibres=bad, unstable_steps=bad_steps)
    return out, stats
