"""Classical Runge-Kutta of order 4 at a fixed step on the rod-chain ODE (numba loop)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import ode
from .base import NFEV, NSTEPS, OK, UNSTABLE, is_unstable, project_units, rods_of, store


@njit(cache=True)
def rk4_run(y: np.ndarray, t_eval: np.ndarray, dt: float, project: bool, bound2: float,
            kappa: np.ndarray, omega_inf: np.ndarray, c: np.ndarray, ws: tuple,
            Y: np.ndarray, K: np.ndarray, y_stage: np.ndarray, counts: np.ndarray,
            info: np.ndarray) -> int:
    """Classical RK4 from ``t = 0`` through ``t_eval``; ``y`` (the initial state) is advanced.

    Each output interval ``(t_eval[k-1], t_eval[k]]`` (the first from 0) is split into
    ``m = ceil(length / dt)`` equal steps ``h <= dt``, so the outputs are on the step
    grid (``h = dt`` exactly when the outputs are multiples of ``dt``). ``K`` is
    ``(4, n)`` scratch. ``info[0]``: time reached, ``info[1]``: step size, ``info[2]``:
    the outputs' worst ``| |p| - 1 |``. Returns a status code.
    """
    n = y.shape[0]
    Nr = rods_of(y)
    t = 0.0
    for k in range(t_eval.shape[0]):
        length = t_eval[k] - t
        m = math.ceil(length / dt * (1.0 - 1e-12)) if length > 0.0 else 0
        h = length / m if m > 0 else 0.0
        info[1] = h
        for s in range(m):
            ode.rhs(y, kappa, omega_inf, c, ws, K[0])
            for i in range(n):
                y_stage[i] = y[i] + 0.5 * h * K[0, i]
            ode.rhs(y_stage, kappa, omega_inf, c, ws, K[1])
            for i in range(n):
                y_stage[i] = y[i] + 0.5 * h * K[1, i]
            ode.rhs(y_stage, kappa, omega_inf, c, ws, K[2])
            for i in range(n):
                y_stage[i] = y[i] + h * K[2, i]
            ode.rhs(y_stage, kappa, omega_inf, c, ws, K[3])
            for i in range(n):
                y[i] = y[i] + h / 6.0 * (K[0, i] + 2.0 * K[1, i] + 2.0 * K[2, i] + K[3, i])
            counts[NFEV] += 4
            counts[NSTEPS] += 1
            t = t_eval[k] if s == m - 1 else t + h
            if project:
                project_units(y, Nr)
            if is_unstable(y, Nr, kappa, bound2):
                info[0] = t
                return UNSTABLE
        t = t_eval[k] if m > 0 else t
        store(y, Y, k, project, Nr, info[2:3])
    info[0] = t
    return OK
