"""Shared pieces of the rod-chain ODE integrators: method names, status codes, work counters,
:class:`IntegrationStats`, the scaled RMS norm, the projection onto unit rod directions, the
stability test and the first step (the roles of scipy's ``integrate/_ivp/common.py`` and
``base.py``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numba import njit

from .. import ode
from ..simulate import RodChainUnstable

Method = Literal["rk4", "dopri5", "radau", "scipy-radau", "scipy-bdf", "scipy-lsoda"]
#: fixed-step methods (take ``dt``)
FIXED_STEP: tuple[str, ...] = ("rk4",)
#: adaptive methods (take ``rtol``, ``atol``)
ADAPTIVE: tuple[str, ...] = ("dopri5", "radau", "scipy-radau", "scipy-bdf", "scipy-lsoda")
METHODS: tuple[str, ...] = FIXED_STEP + ADAPTIVE
#: how the implicit methods form the Jacobian's dense rows (:func:`.ode.jacobian`)
JACOBIANS: tuple[str, ...] = ("analytic", "differences")
SCIPY_SOLVERS = {"scipy-radau": "Radau", "scipy-bdf": "BDF", "scipy-lsoda": "LSODA"}

#: status codes of the numba loops
OK, UNSTABLE, STEP_UNDERFLOW, MAX_STEPS = 0, 1, 2, 3
#: positions in the numba loops' integer counters
NFEV, NJEV, NLU, NSTEPS, NREJECTED = range(5)

EPS = float(np.finfo(np.float64).eps)
#: largest accepted | |p_i| - 1 | of the rod directions of a given ``y0``
Y0_UNIT_TOLERANCE = 1e-3


#: step-size control: safety factor and bounds on the change of the step per step
SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0


@dataclass(frozen=True)
class IntegrationStats:
    """Work and outcome of one integration.

    Attributes
    ----------
    method : str
    nfev : int
        Evaluations of the right-hand side by the stepping (stages, Newton iterations,
        error estimates), not counting those inside Jacobians.
    njev : int
        Jacobian evaluations (:func:`.ode.jacobian`).
    nlu : int
        Matrix factorisations (scipy's count: Radau factors a real and a complex matrix
        each time, and counts 2).
    n_steps : int
        Accepted steps.
    n_rejected : int or None
        Rejected step attempts: by the error test, or (Radau) by a Newton iteration that
        did not converge; 0 for RK4; None for scipy's solvers, which do not expose it.
    rhs_per_jacobian : int
        Right-hand sides per Jacobian (:func:`.ode.jacobian_evaluations`): 1 with the
        analytic ``omega`` rows, ``7 Nr - 1`` by forward differences (``7 Nr + 5`` under
        slender-body drag); scipy's solvers evaluate one more (the Jacobian's ``f(y)``).
    wall_time : float
        Seconds spent integrating (after compilation; includes the output).
    max_unit_error : float
        ``max | |p_i| - 1 |`` over the outputs (before their projection, where there is
        one; after the step's projection for the projected numba methods, i.e. round-off).
    """

    method: str
    nfev: int
    njev: int
    nlu: int
    n_steps: int
    n_rejected: int | None
    rhs_per_jacobian: int
    wall_time: float
    max_unit_error: float

    @property
    def total_rhs(self) -> int:
        """All evaluations of the right-hand side: ``nfev + njev * rhs_per_jacobian``."""
        return self.nfev + self.njev * self.rhs_per_jacobian



@njit(cache=True)
def rms_scaled(x: np.ndarray, scale: np.ndarray) -> float:
    s = 0.0
    for i in range(x.shape[0]):
        r = x[i] / scale[i]
        s += r * r
    return math.sqrt(s / x.shape[0])


@njit(cache=True)
def project_units(y: np.ndarray, Nr: int) -> None:
    """Renormalise every ``p_i`` block of ``y``."""
    for i in range(Nr):
        b = 3 * i
        norm = math.sqrt(y[b] * y[b] + y[b + 1] * y[b + 1] + y[b + 2] * y[b + 2])
        y[b] /= norm
        y[b + 1] /= norm
        y[b + 2] /= norm


@njit(cache=True)
def unit_error(y: np.ndarray, Nr: int) -> float:
    worst = 0.0
    for i in range(Nr):
        b = 3 * i
        e = abs(math.sqrt(y[b] * y[b] + y[b + 1] * y[b + 1] + y[b + 2] * y[b + 2]) - 1.0)
        if e > worst:
            worst = e
    return worst


@njit(cache=True)
def is_unstable(y: np.ndarray, Nr: int, kappa: np.ndarray, bound2: float) -> bool:
    """Non-finite state, ``|omega_i|^2 > bound2`` or centre slip ``^2 > bound2``."""
    for i in range(y.shape[0]):
        if not math.isfinite(y[i]):
            return True
    w_off = 3 * Nr
    for i in range(Nr):
        b = w_off + 3 * i
        if y[b] * y[b] + y[b + 1] * y[b + 1] + y[b + 2] * y[b + 2] > bound2:
            return True
    cm = 7 * Nr - 1
    slip2 = 0.0
    for k in range(3):
        d = y[cm + 3 + k] - (kappa[k, 0] * y[cm] + kappa[k, 1] * y[cm + 1]
                             + kappa[k, 2] * y[cm + 2])
        slip2 += d * d
    return slip2 > bound2


@njit(cache=True)
def finish_output(Y: np.ndarray, k: int, project: bool, Nr: int, unit_err: np.ndarray
                  ) -> None:
    """Output ``k`` written: record its worst ``| |p_i| - 1 |`` in ``unit_err[0]``, then
    project it if asked."""
    e = unit_error(Y[k], Nr)
    if e > unit_err[0]:
        unit_err[0] = e
    if project:
        project_units(Y[k], Nr)


@njit(cache=True)
def store(y: np.ndarray, Y: np.ndarray, k: int, project: bool, Nr: int,
          unit_err: np.ndarray) -> None:
    """``Y[k] = y``, then :func:`finish_output`."""
    for i in range(y.shape[0]):
        Y[k, i] = y[i]
    finish_output(Y, k, project, Nr, unit_err)


@njit(cache=True)
def store_initial(y: np.ndarray, t_eval: np.ndarray, Y: np.ndarray, project: bool, Nr: int,
                  unit_err: np.ndarray) -> int:
    """Store ``y`` as every output at ``t <= 0``; returns the first output still to come."""
    k = 0
    while k < t_eval.shape[0] and t_eval[k] <= 0.0:
        store(y, Y, k, project, Nr, unit_err)
        k += 1
    return k


@njit(cache=True)
def rods_of(y: np.ndarray) -> int:
    """Number of rods ``Nr`` of an ODE state ``y`` (``7 Nr + 5`` entries, :mod:`.ode`)."""
    return (y.shape[0] - 5) // 7


@njit(cache=True)
def out_of_steps(t: float, counts: np.ndarray, max_steps: int, info: np.ndarray) -> bool:
    """Whether the step budget is spent (then ``info[0] = t``); an adaptive loop then
    returns ``MAX_STEPS``."""
    if counts[NSTEPS] >= max_steps:
        info[0] = t
        return True
    return False


@njit(cache=True)
def smallest_step(t: float) -> float:
    """Ten ulps of ``t``: an adaptive step below it is a step-size underflow (scipy's rule)."""
    return 10.0 * abs(np.nextafter(t, np.inf) - t)


@njit(cache=True)
def underflow(t: float, h_abs: float, min_step: float, info: np.ndarray) -> bool:
    """Whether ``h_abs < min_step`` (then ``info[0:2] = t, h_abs``); the loop then returns
    ``STEP_UNDERFLOW``."""
    if h_abs < min_step:
        info[0] = t
        info[1] = h_abs
        return True
    return False


@njit(cache=True)
def close_output(Y: np.ndarray, k: int, t_eval: np.ndarray, t_new: float, y_new: np.ndarray,
                 project: bool, Nr: int, info: np.ndarray) -> int:
    """Output ``k`` interpolated in a step ending at ``t_new``: replaced by the step's end
    ``y_new`` when it falls there, then :func:`finish_output`; returns ``k + 1``."""
    if t_eval[k] == t_new:
        for i in range(y_new.shape[0]):
            Y[k, i] = y_new[i]
    finish_output(Y, k, project, Nr, info[2:3])
    return k + 1


@njit(cache=True)
def accepted(y: np.ndarray, t: float, h: float, Nr: int, kappa: np.ndarray, bound2: float,
             counts: np.ndarray, info: np.ndarray) -> bool:
    """Count an accepted step of size ``h`` that reached ``(t, y)``; returns whether ``y``
    is unstable (:func:`is_unstable`; then ``info[0] = t`` and the loop returns
    ``UNSTABLE``)."""
    counts[NSTEPS] += 1
    info[1] = h
    if is_unstable(y, Nr, kappa, bound2):
        info[0] = t
        return True
    return False


@njit(cache=True)
def initial_step(y0: np.ndarray, f0: np.ndarray, t_span: float, order: int, rtol: float,
                 atol: float, kappa: np.ndarray, omega_inf: np.ndarray, c: np.ndarray,
                 ws: tuple, y1: np.ndarray, f1: np.ndarray, scale: np.ndarray) -> float:
    """First step as :func:`scipy.integrate._ivp.common.select_initial_step` (Hairer I, II.4)."""
    n = y0.shape[0]
    for i in range(n):
        scale[i] = atol + abs(y0[i]) * rtol
    d0 = rms_scaled(y0, scale)
    d1 = rms_scaled(f0, scale)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_span)
    for i in range(n):
        y1[i] = y0[i] + h0 * f0[i]
    ode.rhs(y1, kappa, omega_inf, c, ws, f1)
    s = 0.0
    for i in range(n):
        r = (f1[i] - f0[i]) / scale[i]
        s += r * r
    d2 = math.sqrt(s / n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / (order + 1))
    return min(100.0 * h0, h1, t_span)


def stats_from_counts(method: str, counts: np.ndarray, info: np.ndarray, Nr: int,
                      wall: float, rhs_per_jacobian: int) -> IntegrationStats:
    """The :class:`IntegrationStats` of a numba loop's counters and ``info``."""
    return IntegrationStats(method, int(counts[NFEV]), int(counts[NJEV]), int(counts[NLU]),
                            int(counts[NSTEPS]),
                            int(counts[NREJECTED]) if method != "rk4" else 0,
                            rhs_per_jacobian, wall, float(info[2]))


def raise_for_status(status: int, method: str, info: np.ndarray, omega_bound: float,
                     counts: np.ndarray) -> None:
    """Turn a numba loop's status code into its error (nothing for ``OK``)."""
    if status == OK:
        return
    t, h = float(info[0]), float(info[1])
    if status == MAX_STEPS:
        raise RuntimeError(f"{method}: max_steps = {int(counts[NSTEPS])} reached at t = {t:.6g}")
    error = RodChainUnstable(t, h, int(counts[NSTEPS]), omega_bound)
    if status == STEP_UNDERFLOW:
        error.add_note(f"{method}: the adaptive step size fell to {h:.3g}, below round-off "
                       f"of t = {t:.6g}: the solution is blowing up or not smooth.")
    else:
        error.add_note(f"{method}: step {int(counts[NSTEPS])} of size {h:.3g}.")
    raise error
