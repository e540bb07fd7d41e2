"""Dormand-Prince 5(4) on the rod-chain ODE: adaptive, FSAL, quartic dense output (the
coefficients and step-size control of :class:`scipy.integrate.RK45`; numba loop)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import ode
from . import base
from .base import MAX_FACTOR, MIN_FACTOR, NFEV, NREJECTED, OK, SAFETY, rms_scaled

_DP_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0])
_DP_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]])
_DP_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84])
_DP_E = np.array([-71 / 57600, 0.0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525,
                  1 / 40])
_DP_P = np.array([
    [1.0, -8048581381 / 2820520608, 8663915743 / 2820520608, -12715105075 / 11282082432],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 131558114200 / 32700410799, -68118460800 / 10900136933,
     87487479700 / 32700410799],
    [0.0, -1754552775 / 470086768, 14199869525 / 1410260304, -10690763975 / 1880347072],
    [0.0, 127303824393 / 49829197408, -318862633887 / 49829197408,
     701980252875 / 199316789632],
    [0.0, -282668133 / 205662961, 2019193451 / 616988883, -1453857185 / 822651844],
    [0.0, 40617522 / 29380423, -110615467 / 29380423, 69997945 / 29380423]])


@njit(cache=True)
def dopri5_run(y: np.ndarray, t_eval: np.ndarray, rtol: float, atol: float, project: bool,
               max_steps: int, bound2: float, kappa: np.ndarray, omega_inf: np.ndarray,
               c: np.ndarray, ws: tuple, Y: np.ndarray, K: np.ndarray, y_new: np.ndarray,
               y_stage: np.ndarray, scale: np.ndarray, err: np.ndarray, counts: np.ndarray,
               info: np.ndarray) -> int:
    """Dormand-Prince 5(4) from ``t = 0`` through ``t_eval`` (:class:`scipy.integrate.RK45`).

    Local extrapolation (steps with the 5th-order solution), error of the embedded 4th-
    order one in the RMS norm scaled by ``atol + rtol max(|y|, |y_new|)``, step factor
    ``0.9 err^(-1/5)`` within ``[0.2, 10]`` (no increase right after a rejection), the
    quartic dense output for ``t_eval``. A step whose error is not finite is rejected
    like any other (factor 0.2). ``K`` is ``(7, n)`` scratch. ``info`` as
    :func:`rk4_run`.
    """
    n, Nr = y.shape[0], base.rods_of(y)
    k_out = base.store_initial(y, t_eval, Y, project, Nr, info[2:3])
    if k_out == t_eval.shape[0]:
        return OK
    t, t_end = 0.0, t_eval[-1]
    ode.rhs(y, kappa, omega_inf, c, ws, K[0])
    h_abs = base.initial_step(y, K[0], t_end, 4, rtol, atol, kappa, omega_inf, c, ws,
                              y_stage, K[1], scale)
    counts[NFEV] += 2
    while t < t_end:
        if base.out_of_steps(t, counts, max_steps, info):
            return base.MAX_STEPS
        min_step = base.smallest_step(t)
        rejected = False
        while True:
            if base.underflow(t, h_abs, min_step, info):
                return base.STEP_UNDERFLOW
            t_new = min(t + h_abs, t_end)
            h = t_new - t
            for s in range(1, 6):
                for i in range(n):
                    acc = 0.0
                    for j in range(s):
                        acc += _DP_A[s, j] * K[j, i]
                    y_stage[i] = y[i] + h * acc
                ode.rhs(y_stage, kappa, omega_inf, c, ws, K[s])
            for i in range(n):
                acc = 0.0
                for j in range(6):
                    acc += _DP_B[j] * K[j, i]
                y_new[i] = y[i] + h * acc
            ode.rhs(y_new, kappa, omega_inf, c, ws, K[6])
            counts[NFEV] += 6
            for i in range(n):
                acc = 0.0
                for j in range(7):
                    acc += _DP_E[j] * K[j, i]
                err[i] = h * acc
                scale[i] = atol + max(abs(y[i]), abs(y_new[i])) * rtol
            error_norm = rms_scaled(err, scale)
            if error_norm < 1.0:
                if error_norm == 0.0:
                    factor = MAX_FACTOR
                else:
                    factor = min(MAX_FACTOR, SAFETY * error_norm ** -0.2)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            if not math.isfinite(error_norm):
                h_abs *= MIN_FACTOR
            else:
                h_abs *= max(MIN_FACTOR, SAFETY * error_norm ** -0.2)
            rejected = True
            counts[NREJECTED] += 1
        # dense output for the t_eval in (t, t_new]
        while k_out < t_eval.shape[0] and t_eval[k_out] <= t_new:
            x = (t_eval[k_out] - t) / h
            for i in range(n):
                acc = 0.0
                for j in range(7):
                    q = _DP_P[j, 3]
                    q = q * x + _DP_P[j, 2]
                    q = q * x + _DP_P[j, 1]
                    q = q * x + _DP_P[j, 0]
                    acc += K[j, i] * q
                Y[k_out, i] = y[i] + h * x * acc
            k_out = base.close_output(Y, k_out, t_eval, t_new, y_new, project, Nr, info)
        t = t_new
        for i in range(n):
            y[i] = y_new[i]
        if base.accepted(y, t, h, Nr, kappa, bound2, counts, info):
            return base.UNSTABLE
        if project:
            base.project_units(y, Nr)
            ode.rhs(y, kappa, omega_inf, c, ws, K[0])  # f at the projected state
            counts[NFEV] += 1
        else:
            for i in range(n):
                K[0, i] = K[6, i]  # first same as last
    info[0] = t
    return OK
