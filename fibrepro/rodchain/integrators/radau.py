"""Radau IIA of order 5 on the rod-chain ODE, adaptive (Hairer & Wanner, *Solving ODEs II*,
Sec. IV.8; the algorithm of :class:`scipy.integrate.Radau`: simplified Newton on the
transformed collocation system, Jacobian and factorisations reused across steps), as a
numba loop whose linear algebra uses the structure of the Jacobian
(:func:`~.linalg.structured_factor`)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .. import ode
from . import base
from .base import EPS, MAX_FACTOR, MIN_FACTOR, NFEV, NJEV, NLU, NREJECTED, OK, rms_scaled
from .linalg import structured_factor, structured_solve

_S6 = 6**0.5
_RA_C = np.array([(4 - _S6) / 10, (4 + _S6) / 10, 1.0])
_RA_E = np.array([-13 - 7 * _S6, -13 + 7 * _S6, -1.0]) / 3
_MU_REAL = 3 + 3 ** (2 / 3) - 3 ** (1 / 3)
_MU_COMPLEX = (3 + 0.5 * (3 ** (1 / 3) - 3 ** (2 / 3))
               - 0.5j * (3 ** (5 / 6) + 3 ** (7 / 6)))
_RA_T = np.array([
    [0.09443876248897524, -0.14125529502095421, 0.03002919410514742],
    [0.25021312296533332, 0.20412935229379994, -0.38294211275726192],
    [1.0, 1.0, 0.0]])
_RA_TI = np.array([
    [4.17871859155190428, 0.32768282076106237, 0.52337644549944951],
    [-4.17871859155190428, -0.32768282076106237, 0.47662355450055044],
    [0.50287263494578682, -2.57192694985560522, 0.59603920482822492]])
_RA_P = np.array([
    [13 / 3 + 7 * _S6 / 3, -23 / 3 - 22 * _S6 / 3, 10 / 3 + 5 * _S6],
    [13 / 3 - 7 * _S6 / 3, -23 / 3 + 22 * _S6 / 3, 10 / 3 - 5 * _S6],
    [1 / 3, -8 / 3, 10 / 3]])
NEWTON_MAXITER = 6


@njit(cache=True)
def _radau_newton(y: np.ndarray, h: float, Z: np.ndarray, scale: np.ndarray, tol: float,
                  kappa, omega_inf, c, ws, J, fr: tuple, fc: tuple, F: np.ndarray,
                  W: np.ndarray, y_stage: np.ndarray, f_real: np.ndarray,
                  f_cplx: np.ndarray, d_real: np.ndarray, d_cplx: np.ndarray,
                  counts: np.ndarray, out: np.ndarray) -> bool:
    """Simplified Newton on the collocation system (scipy's solve_collocation_system).

    ``Z`` (3, n) holds the initial guess and receives the solution; ``out[0]`` the
    iterations, ``out[1]`` the last convergence rate (NaN if none). Returns convergence.
    """
    n = y.shape[0]
    m_real = _MU_REAL / h
    m_cplx = _MU_COMPLEX / h
    for a in range(3):
        for i in range(n):
            W[a, i] = _RA_TI[a, 0] * Z[0, i] + _RA_TI[a, 1] * Z[1, i] + _RA_TI[a, 2] * Z[2, i]
    dw_norm_old = -1.0
    rate = np.nan
    converged = False
    k = 0
    for k in range(NEWTON_MAXITER):
        finite = True
        for a in range(3):
            for i in range(n):
                y_stage[i] = y[i] + Z[a, i]
            ode.rhs(y_stage, kappa, omega_inf, c, ws, F[a])
            for i in range(n):
                if not math.isfinite(F[a, i]):
                    finite = False
        counts[NFEV] += 3
        if not finite:
            break
        for i in range(n):
            f_real[i] = (_RA_TI[0, 0] * F[0, i] + _RA_TI[0, 1] * F[1, i]
                         + _RA_TI[0, 2] * F[2, i] - m_real * W[0, i])
            tc = ((_RA_TI[1, 0] + 1j * _RA_TI[2, 0]) * F[0, i]
                  + (_RA_TI[1, 1] + 1j * _RA_TI[2, 1]) * F[1, i]
                  + (_RA_TI[1, 2] + 1j * _RA_TI[2, 2]) * F[2, i])
            f_cplx[i] = tc - m_cplx * (W[1, i] + 1j * W[2, i])
        structured_solve(J, m_real, *fr, f_real, d_real)
        structured_solve(J, m_cplx, *fc, f_cplx, d_cplx)
        s = 0.0
        for i in range(n):
            a0 = d_real[i] / scale[i]
            a1 = d_cplx[i].real / scale[i]
            a2 = d_cplx[i].imag / scale[i]
            s += a0 * a0 + a1 * a1 + a2 * a2
        dw_norm = math.sqrt(s / (3 * n))
        if dw_norm_old >= 0.0:
            rate = dw_norm / dw_norm_old
        if not math.isnan(rate) and (
                rate >= 1.0 or rate ** (NEWTON_MAXITER - k) / (1.0 - rate) * dw_norm > tol):
            break
        for i in range(n):
            W[0, i] += d_real[i]
            W[1, i] += d_cplx[i].real
            W[2, i] += d_cplx[i].imag
        for a in range(3):
            for i in range(n):
                Z[a, i] = _RA_T[a, 0] * W[0, i] + _RA_T[a, 1] * W[1, i] + _RA_T[a, 2] * W[2, i]
        if dw_norm == 0.0 or (not math.isnan(rate) and rate / (1.0 - rate) * dw_norm < tol):
            converged = True
            break
        dw_norm_old = dw_norm
    out[0] = k + 1
    out[1] = rate
    return converged


@njit(cache=True)
def _predict_factor(h_abs: float, h_abs_old: float, error_norm: float,
                    error_norm_old: float) -> float:
    """Gustafsson's step-size predictor (Hairer & Wanner II, Sec. IV.8), as scipy's."""
    if error_norm_old < 0.0 or h_abs_old < 0.0 or error_norm == 0.0:
        multiplier = 1.0
    else:
        multiplier = h_abs / h_abs_old * (error_norm_old / error_norm) ** 0.25
    if error_norm == 0.0:
        return MAX_FACTOR
    return min(1.0, multiplier) * error_norm ** -0.25


@njit(cache=True)
def radau_run(y: np.ndarray, t_eval: np.ndarray, rtol: float, atol: float, project: bool,
              max_steps: int, bound2: float, kappa: np.ndarray, omega_inf: np.ndarray,
              c: np.ndarray, ws: tuple, fr: tuple, fc: tuple, Y: np.ndarray,
              counts: np.ndarray, info: np.ndarray, differences: bool = False) -> int:
    """Radau IIA (order 5) from ``t = 0`` through ``t_eval``: scipy's algorithm, in numba.

    Simplified Newton iterations on the collocation system, transformed by the
    eigenvectors of the Radau matrix into one real and one complex linear system per
    iteration, both with matrices ``mu / h I - J`` solved by :func:`structured_solve`
    (``J`` of :func:`.ode.jacobian`, analytic: one right-hand side per Jacobian);
    the Jacobian is recomputed only when Newton converges slowly (more than 2 iterations
    at a rate above 1e-3) or fails, and the factorisations only when ``h`` changes (a
    step-size increase below 1.2 is not taken, to keep them). Error estimate of order 3,
    Gustafsson's predictive step control, the collocation polynomial as dense output and
    as the next step's initial guess. Arrays are allocated once, before the loop.
    ``info`` as :func:`rk4_run`. ``differences``: the Jacobian's ``omega`` rows by forward
    differences instead of analytically (:func:`.ode.jacobian`).
    """
    n, Nr = y.shape[0], base.rods_of(y)
    k_out = base.store_initial(y, t_eval, Y, project, Nr, info[2:3])
    if k_out == t_eval.shape[0]:
        return OK
    t, t_end = 0.0, t_eval[-1]
    # work arrays (once per run)
    f = np.empty(n)
    J = np.empty((n, n))
    y_work = np.empty(n)
    f_work = np.empty(n)
    y_new = np.empty(n)
    y_old = np.empty(n)
    scale = np.empty(n)
    Z = np.zeros((3, n))
    Q = np.zeros((n, 3))
    F = np.empty((3, n))
    W = np.empty((3, n))
    f_real = np.empty(n)
    d_real = np.empty(n)
    err = np.empty(n)
    f_cplx = np.empty(n, dtype=np.complex128)
    d_cplx = np.empty(n, dtype=np.complex128)
    newton = np.empty(2)

    ode.rhs(y, kappa, omega_inf, c, ws, f)
    h_abs = base.initial_step(y, f, t_end, 3, rtol, atol, kappa, omega_inf, c, ws, y_work,
                              f_work, scale)
    counts[NFEV] += 2
    ode.jacobian(y, f, kappa, omega_inf, c, ws, J, y_work, f_work, differences)
    counts[NJEV] += 1
    current_jac = True
    have_lu = False
    have_sol = False
    h_abs_old = -1.0
    error_norm_old = -1.0
    h_sol = 1.0
    t_sol = 0.0
    newton_tol = max(10.0 * EPS / rtol, min(0.03, rtol**0.5))
    h = 0.0
    error_norm = 0.0
    n_iter = 0.0
    rate = np.nan
    safety = 0.9
    while t < t_end:
        if base.out_of_steps(t, counts, max_steps, info):
            return base.MAX_STEPS
        min_step = base.smallest_step(t)
        if h_abs < min_step:
            h_abs = min_step
            h_abs_old = -1.0
            error_norm_old = -1.0
        rejected = False
        accepted = False
        while not accepted:
            if base.underflow(t, h_abs, min_step, info):
                return base.STEP_UNDERFLOW
            t_new = min(t + h_abs, t_end)
            h = t_new - t
            h_abs = h
            for i in range(n):
                scale[i] = atol + abs(y[i]) * rtol
            converged = False
            while not converged:
                if not have_lu:
                    structured_factor(J, _MU_REAL / h, *fr)
                    structured_factor(J, _MU_COMPLEX / h, *fc)
                    counts[NLU] += 2
                    have_lu = True
                if have_sol:  # initial guess: the last step's collocation polynomial
                    for a in range(3):
                        x = (t + h * _RA_C[a] - t_sol) / h_sol
                        for i in range(n):
                            Z[a, i] = (y_old[i] + ((Q[i, 2] * x + Q[i, 1]) * x + Q[i, 0]) * x
                                       - y[i])
                else:
                    for a in range(3):
                        for i in range(n):
                            Z[a, i] = 0.0
                converged = _radau_newton(y, h, Z, scale, newton_tol, kappa, omega_inf, c,
                                          ws, J, fr, fc, F, W, y_work, f_real, f_cplx,
                                          d_real, d_cplx, counts, newton)
                n_iter = newton[0]
                rate = newton[1]
                if not converged:
                    if current_jac:
                        break
                    ode.jacobian(y, f, kappa, omega_inf, c, ws, J, y_work, f_work, differences)
                    counts[NJEV] += 1
                    current_jac = True
                    have_lu = False
            if not converged:
                h_abs *= 0.5
                have_lu = False
                counts[NREJECTED] += 1
                rejected = True
                continue
            for i in range(n):
                y_new[i] = y[i] + Z[2, i]
            # error estimate (order 3): solve (mu_real/h I - J) e = f + Z^T E / h
            for i in range(n):
                f_work[i] = f[i] + (_RA_E[0] * Z[0, i] + _RA_E[1] * Z[1, i]
                                    + _RA_E[2] * Z[2, i]) / h
            structured_solve(J, _MU_REAL / h, *fr, f_work, err)
            for i in range(n):
                scale[i] = atol + max(abs(y[i]), abs(y_new[i])) * rtol
            error_norm = rms_scaled(err, scale)
            safety = 0.9 * (2 * NEWTON_MAXITER + 1) / (2 * NEWTON_MAXITER + n_iter)
            if rejected and error_norm > 1.0:
                for i in range(n):
                    y_work[i] = y[i] + err[i]
                ode.rhs(y_work, kappa, omega_inf, c, ws, F[0])
                counts[NFEV] += 1
                for i in range(n):
                    f_work[i] = F[0, i] + (_RA_E[0] * Z[0, i] + _RA_E[1] * Z[1, i]
                                           + _RA_E[2] * Z[2, i]) / h
                structured_solve(J, _MU_REAL / h, *fr, f_work, err)
                error_norm = rms_scaled(err, scale)
            if not (error_norm <= 1.0):  # also NaN
                if math.isfinite(error_norm):
                    factor = _predict_factor(h_abs, h_abs_old, error_norm, error_norm_old)
                    h_abs *= max(MIN_FACTOR, safety * factor)
                else:
                    h_abs *= MIN_FACTOR
                have_lu = False
                rejected = True
                counts[NREJECTED] += 1
            else:
                accepted = True
        recompute_jac = n_iter > 2 and rate > 1e-3
        factor = _predict_factor(h_abs, h_abs_old, error_norm, error_norm_old)
        factor = min(MAX_FACTOR, safety * factor)
        if not recompute_jac and factor < 1.2:
            factor = 1.0
        else:
            have_lu = False
        # accept: dense output polynomial Q = Z^T P, outputs in (t, t_new]
        for i in range(n):
            for a in range(3):
                Q[i, a] = Z[0, i] * _RA_P[0, a] + Z[1, i] * _RA_P[1, a] + Z[2, i] * _RA_P[2, a]
        while k_out < t_eval.shape[0] and t_eval[k_out] <= t_new:
            x = (t_eval[k_out] - t) / h
            for i in range(n):
                Y[k_out, i] = y[i] + ((Q[i, 2] * x + Q[i, 1]) * x + Q[i, 0]) * x
            k_out = base.close_output(Y, k_out, t_eval, t_new, y_new, project, Nr, info)
        for i in range(n):
            y_old[i] = y[i]
            y[i] = y_new[i]
        t_sol = t
        h_sol = h
        have_sol = True
        t = t_new
        if base.accepted(y, t, h, Nr, kappa, bound2, counts, info):
            return base.UNSTABLE
        if project:
            base.project_units(y, Nr)
        ode.rhs(y, kappa, omega_inf, c, ws, f)
        counts[NFEV] += 1
        if recompute_jac:
            ode.jacobian(y, f, kappa, omega_inf, c, ws, J, y_work, f_work, differences)
            counts[NJEV] += 1
            current_jac = True
        else:
            current_jac = False
        h_abs_old = h_abs
        error_norm_old = error_norm
        h_abs = h_abs * factor
    info[0] = t
    return OK
