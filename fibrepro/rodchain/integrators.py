"""Integrators for the rod-chain ODE of :mod:`fibrepro.rodchain.ode`, with their work counts.

:func:`integrate` integrates the corrected rod chain (thesis Sec. 2.3.4, Eqs. 2.73-2.85,
in the ODE form of :mod:`.ode`) from a straight fibre at rest, by one of:

``"rk4"``
    classical Runge-Kutta of order 4 at a fixed step (numba loop);
``"dopri5"``
    Dormand-Prince 5(4), adaptive, FSAL, with its quartic dense output (the coefficients
    and step-size control of :class:`scipy.integrate.RK45`; numba loop);
``"radau"``
    Radau IIA of order 5, adaptive (Hairer & Wanner, *Solving ODEs II*, Sec. IV.8; the
    algorithm of :class:`scipy.integrate.Radau`: simplified Newton on the transformed
    collocation system, Jacobian and factorisations reused across steps) as a numba loop
    whose linear algebra uses the structure of the Jacobian (:func:`structured_factor`):
    the ``p`` and twist unknowns are eliminated rod by rod, leaving a dense system in the
    ``3 Nr`` angular velocities only;
``"scipy-radau"``, ``"scipy-bdf"``, ``"scipy-lsoda"``
    :mod:`scipy.integrate`'s solvers stepped from Python on the numba right-hand side, with
    the Jacobian of :func:`.ode.jacobian` (analytic rows, forward differences for the
    dense ``omega`` rows) as ``jac``.

Each returns the states at ``t_eval`` and an :class:`IntegrationStats` (cf. scipy's
``OdeSolver`` counters ``nfev``, ``njev``, ``nlu``, plus steps and rejected steps).

The unit rod vectors. The exact flow keeps ``|p_i| = 1`` (``p_i' = omega_i x p_i`` is
normal to ``p_i``), but no Runge-Kutta method keeps a quadratic invariant; the numba
methods therefore project (renormalise every ``p_i``) after each accepted step by default
(``project=True``), and the outputs are projected likewise. scipy's solvers cannot be
stopped after each step to project, so they run unprojected and their drift is reported
(:attr:`IntegrationStats.max_unit_error`; it is of the order of the local error).

Stability. As the kernels do (:class:`~.simulate.RodChainUnstable`), every accepted step
is checked: a non-finite state, ``|omega_i| > omega_bound`` or a centre-of-mass slip
``|v_cm - kappa . x_cm| > omega_bound`` raises :class:`~.simulate.RodChainUnstable`, as
does an adaptive step size collapsing below round-off of ``t``. No NaN is returned.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from . import ode
from .parameters import RodChainParameters
from .simulate import OMEGA_BOUND, RodChainUnstable

Method = Literal["rk4", "dopri5", "radau", "scipy-radau", "scipy-bdf", "scipy-lsoda"]
#: fixed-step methods (take ``dt``)
FIXED_STEP: tuple[str, ...] = ("rk4",)
#: adaptive methods (take ``rtol``, ``atol``)
ADAPTIVE: tuple[str, ...] = ("dopri5", "radau", "scipy-radau", "scipy-bdf", "scipy-lsoda")
METHODS: tuple[str, ...] = FIXED_STEP + ADAPTIVE
_SCIPY = {"scipy-radau": "Radau", "scipy-bdf": "BDF", "scipy-lsoda": "LSODA"}

#: status codes of the numba loops
OK, UNSTABLE, STEP_UNDERFLOW, MAX_STEPS = 0, 1, 2, 3
#: positions in the numba loops' integer counters
NFEV, NJEV, NLU, NSTEPS, NREJECTED = range(5)

EPS = float(np.finfo(np.float64).eps)
#: largest accepted | |p_i| - 1 | of the rod directions of a given ``y0``
Y0_UNIT_TOLERANCE = 1e-3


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
        Jacobian evaluations (:func:`.ode.jacobian`, ``7 Nr - 1`` right-hand sides each).
    nlu : int
        Matrix factorisations (scipy's count: Radau factors a real and a complex matrix
        each time, and counts 2).
    n_steps : int
        Accepted steps.
    n_rejected : int or None
        Rejected step attempts: by the error test, or (Radau) by a Newton iteration that
        did not converge; 0 for RK4; None for scipy's solvers, which do not expose it.
    rhs_per_jacobian : int
        Right-hand sides per Jacobian, ``7 Nr - 1``.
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


# ========================================================================= numba core
@njit(cache=True)
def _rms_scaled(x: np.ndarray, scale: np.ndarray) -> float:
    s = 0.0
    for i in range(x.shape[0]):
        r = x[i] / scale[i]
        s += r * r
    return math.sqrt(s / x.shape[0])


@njit(cache=True)
def _project(y: np.ndarray, Nr: int) -> None:
    """Renormalise every ``p_i`` block of ``y``."""
    for i in range(Nr):
        b = 3 * i
        norm = math.sqrt(y[b] * y[b] + y[b + 1] * y[b + 1] + y[b + 2] * y[b + 2])
        y[b] /= norm
        y[b + 1] /= norm
        y[b + 2] /= norm


@njit(cache=True)
def _unit_error(y: np.ndarray, Nr: int) -> float:
    worst = 0.0
    for i in range(Nr):
        b = 3 * i
        e = abs(math.sqrt(y[b] * y[b] + y[b + 1] * y[b + 1] + y[b + 2] * y[b + 2]) - 1.0)
        if e > worst:
            worst = e
    return worst


@njit(cache=True)
def _is_unstable(y: np.ndarray, Nr: int, kappa: np.ndarray, bound2: float) -> bool:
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
def _store(y: np.ndarray, Y: np.ndarray, k: int, project: bool, Nr: int,
           unit_err: np.ndarray) -> None:
    for i in range(y.shape[0]):
        Y[k, i] = y[i]
    e = _unit_error(Y[k], Nr)
    if e > unit_err[0]:
        unit_err[0] = e
    if project:
        _project(Y[k], Nr)


@njit(cache=True)
def _initial_step(y0: np.ndarray, f0: np.ndarray, t_span: float, order: int, rtol: float,
                  atol: float, kappa: np.ndarray, omega_inf: np.ndarray, c: np.ndarray,
                  ws: tuple, y1: np.ndarray, f1: np.ndarray, scale: np.ndarray) -> float:
    """First step as :func:`scipy.integrate._ivp.common.select_initial_step` (Hairer I, II.4)."""
    n = y0.shape[0]
    for i in range(n):
        scale[i] = atol + abs(y0[i]) * rtol
    d0 = _rms_scaled(y0, scale)
    d1 = _rms_scaled(f0, scale)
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


# ------------------------------------------------------------------------------ RK4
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
    Nr = (n - 5) // 7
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
                _project(y, Nr)
            if _is_unstable(y, Nr, kappa, bound2):
                info[0] = t
                return UNSTABLE
        t = t_eval[k] if m > 0 else t
        _store(y, Y, k, project, Nr, info[2:3])
    info[0] = t
    return OK


# --------------------------------------------------------------------------- DOPRI5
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

SAFETY, MIN_FACTOR, MAX_FACTOR = 0.9, 0.2, 10.0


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
    n = y.shape[0]
    Nr = (n - 5) // 7
    t_end = t_eval[-1]
    t = 0.0
    k_out = 0
    while k_out < t_eval.shape[0] and t_eval[k_out] <= 0.0:
        _store(y, Y, k_out, project, Nr, info[2:3])
        k_out += 1
    if k_out == t_eval.shape[0]:
        return OK
    ode.rhs(y, kappa, omega_inf, c, ws, K[0])
    counts[NFEV] += 1
    h_abs = _initial_step(y, K[0], t_end, 4, rtol, atol, kappa, omega_inf, c, ws, y_stage,
                          K[1], scale)
    counts[NFEV] += 1
    while t < t_end:
        if counts[NSTEPS] >= max_steps:
            info[0] = t
            return MAX_STEPS
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        rejected = False
        while True:
            if h_abs < min_step:
                info[0] = t
                info[1] = h_abs
                return STEP_UNDERFLOW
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
            error_norm = _rms_scaled(err, scale)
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
            if t_eval[k_out] == t_new:
                for i in range(n):
                    Y[k_out, i] = y_new[i]
            e = _unit_error(Y[k_out], Nr)
            if e > info[2]:
                info[2] = e
            if project:
                _project(Y[k_out], Nr)
            k_out += 1
        t = t_new
        counts[NSTEPS] += 1
        for i in range(n):
            y[i] = y_new[i]
        info[1] = h
        if _is_unstable(y, Nr, kappa, bound2):
            info[0] = t
            return UNSTABLE
        if project:
            _project(y, Nr)
            ode.rhs(y, kappa, omega_inf, c, ws, K[0])  # f at the projected state
            counts[NFEV] += 1
        else:
            for i in range(n):
                K[0, i] = K[6, i]  # first same as last
    info[0] = t
    return OK


# --------------------------------------------------- structured linear algebra (Radau)
# LU factorisation in place, without allocation: LAPACK's getrf through numba's own
# binding (the one behind np.linalg.inv; resolved by symbol, so the callers stay
# cacheable), or a plain numba loop where that internal binding is missing. Either way a
# C-ordered matrix A is factored as LAPACK sees it, i.e. its transpose: A^T = P L U, with
# U^T in the lower triangle of A (diagonal included) and L^T (unit diagonal) above it.
try:
    from numba.np.linalg import _LAPACK, F_INT_nptype, ensure_lapack, get_blas_kind
except ImportError:  # pragma: no cover - other numba versions
    _LAPACK = None
    F_INT_nptype = np.int64


@njit(cache=True)
def _getrf_loop(a: np.ndarray, ipiv: np.ndarray) -> int:
    """getrf of ``M = a^T`` by partial pivoting, in LAPACK's layout (fallback, ``O(n^3)``)."""
    n = a.shape[0]
    for k in range(n):
        # pivot: largest |M[i, k]| = |a[k, i]| for i >= k
        piv = k
        big = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[k, i]) > big:
                big = abs(a[k, i])
                piv = i
        ipiv[k] = piv + 1
        if big == 0.0:
            return k + 1
        if piv != k:  # swap rows k and piv of M = columns of a
            for j in range(n):
                tmp = a[j, k]
                a[j, k] = a[j, piv]
                a[j, piv] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            a[k, i] *= inv  # L[i, k] = M[i, k] / M[k, k]
        for j in range(k + 1, n):
            mkj = a[j, k]
            if mkj != 0.0:
                for i in range(k + 1, n):
                    a[j, i] -= a[k, i] * mkj
    return 0


if _LAPACK is not None:
    from numba.extending import overload

    def _getrf(a: np.ndarray, ipiv: np.ndarray) -> int:
        """LU factorisation in place (LAPACK getrf of ``a^T``); returns LAPACK's info."""
        return _getrf_loop(a, ipiv)

    @overload(_getrf)
    def _getrf_overload(a, ipiv):
        ensure_lapack()
        xxgetrf = _LAPACK().numba_xxgetrf(a.dtype)
        kind = ord(get_blas_kind(a.dtype, "getrf"))

        def impl(a, ipiv):
            n = a.shape[0]
            return xxgetrf(kind, n, n, a.ctypes, n, ipiv.ctypes)

        return impl
else:  # pragma: no cover
    _getrf = _getrf_loop


@njit(cache=True)
def _lu_solve(a: np.ndarray, ipiv: np.ndarray, b: np.ndarray, offset: int) -> None:
    """Solve ``A x = b[offset:offset + n]`` in place with the factors of :func:`_getrf`.

    ``A^T = P L U`` gives ``A = U^T L^T P^T``: forward substitution with ``U^T`` (the lower
    triangle of ``a``), back substitution with ``L^T`` (its strict upper triangle, unit
    diagonal), then ``x = P u`` (the interchanges in reverse order). ``O(n^2)``.
    """
    n = a.shape[0]
    for i in range(n):
        acc = b[offset + i]
        for j in range(i):
            acc -= a[i, j] * b[offset + j]
        b[offset + i] = acc / a[i, i]
    for i in range(n - 1, -1, -1):
        acc = b[offset + i]
        for j in range(i + 1, n):
            acc -= a[i, j] * b[offset + j]
        b[offset + i] = acc
    for i in range(n - 1, -1, -1):
        k = ipiv[i] - 1
        if k != i:
            tmp = b[offset + i]
            b[offset + i] = b[offset + k]
            b[offset + k] = tmp


@njit(cache=True)
def _inv3(a00, a01, a02, a10, a11, a12, a20, a21, a22, out: np.ndarray) -> None:
    """``out = A^{-1}`` of a 3x3 matrix (real or complex) by the adjugate."""
    i00 = a11 * a22 - a12 * a21
    i01 = a02 * a21 - a01 * a22
    i02 = a01 * a12 - a02 * a11
    i10 = a12 * a20 - a10 * a22
    i11 = a00 * a22 - a02 * a20
    i12 = a02 * a10 - a00 * a12
    i20 = a10 * a21 - a11 * a20
    i21 = a01 * a20 - a00 * a21
    i22 = a00 * a11 - a01 * a10
    inv_det = 1.0 / (a00 * i00 + a01 * i10 + a02 * i20)
    out[0, 0], out[0, 1], out[0, 2] = i00 * inv_det, i01 * inv_det, i02 * inv_det
    out[1, 0], out[1, 1], out[1, 2] = i10 * inv_det, i11 * inv_det, i12 * inv_det
    out[2, 0], out[2, 1], out[2, 2] = i20 * inv_det, i21 * inv_det, i22 * inv_det


def factor_arrays(Nr: int, dtype: type = np.float64) -> tuple[np.ndarray, ...]:
    """Arrays of one structured factorisation (:func:`structured_factor`) for ``Nr`` rods:
    ``(Dinv, Gp, Gth, S, piv, Ccm, piv_cm)``."""
    m = 3 * Nr
    return (np.empty((Nr, 3, 3), dtype), np.empty((Nr, 3, 3), dtype),
            np.empty((max(Nr - 1, 1), 2, 3), dtype), np.empty((m, m), dtype),
            np.empty(m, F_INT_nptype), np.empty((6, 6), dtype), np.empty(6, F_INT_nptype))


@njit(cache=True)
def structured_factor(J: np.ndarray, sigma, Dinv: np.ndarray, Gp: np.ndarray,
                      Gth: np.ndarray, S: np.ndarray, piv: np.ndarray, Ccm: np.ndarray,
                      piv_cm: np.ndarray) -> int:
    """Factor ``M = sigma I - J`` (``sigma`` real or complex) by its block structure.

    ``J`` has the pattern of :func:`.ode.jacobian_sparsity`. With ``D_i = (sigma I -
    [omega_i]_x)^{-1}`` (3x3), the ``p`` rows give ``z_p_i = D_i (r_p_i + J_pw_i z_w_i)``
    and the twist rows ``z_th = (r_th + J_thp z_p + J_thw z_w) / sigma``, both local in
    the rods; substituted into the ``omega`` rows they leave the Schur complement
    ``S = sigma I - J_ww - J_wp G_p - J_wth G_th`` (``3 Nr`` square, dense), which is
    LU-factored in place (:func:`_getrf`). The centre of mass is a separate 6x6 block.
    Outputs (arrays of :func:`factor_arrays`, of ``sigma``'s type): ``Dinv``,
    ``Gp = D J_pw``, ``Gth`` (coefficients of ``z_w`` of rods ``i - 1`` and ``i`` in
    ``z_th_i``), the factors of ``S`` and of the centre-of-mass block with their pivots.
    Cost: ``(3 Nr)^3 / 3`` multiply-adds, against ``(7 Nr)^3 / 3`` for a dense
    factorisation of ``M``. Returns LAPACK's info (0: success).
    """
    n = J.shape[0]
    Nr = (n - 5) // 7
    w_off = 3 * Nr
    th_off = 6 * Nr
    cm_off = 7 * Nr - 1
    m = 3 * Nr
    for i in range(Nr):
        b = 3 * i
        _inv3(sigma - J[b, b], -J[b, b + 1], -J[b, b + 2],
              -J[b + 1, b], sigma - J[b + 1, b + 1], -J[b + 1, b + 2],
              -J[b + 2, b], -J[b + 2, b + 1], sigma - J[b + 2, b + 2], Dinv[i])
        for r in range(3):
            for s in range(3):
                acc = 0.0 * sigma
                for k in range(3):
                    acc += Dinv[i, r, k] * J[b + k, w_off + b + s]
                Gp[i, r, s] = acc
    for i in range(1, Nr):
        row = th_off + i - 1
        for side in range(2):
            rod = i - 1 + side
            b = 3 * rod
            for s in range(3):
                acc = J[row, w_off + b + s] + 0.0 * sigma
                for k in range(3):
                    acc += J[row, b + k] * Gp[rod, k, s]
                Gth[i - 1, side, s] = acc / sigma
    # Schur complement on the angular velocities
    for r in range(m):
        for s in range(m):
            S[r, s] = -J[w_off + r, w_off + s] + 0.0 * sigma
        S[r, r] += sigma
    for r in range(m):
        jr = w_off + r
        for rod in range(Nr):
            b = 3 * rod
            j0, j1, j2 = J[jr, b], J[jr, b + 1], J[jr, b + 2]
            for s in range(3):
                S[r, b + s] -= j0 * Gp[rod, 0, s] + j1 * Gp[rod, 1, s] + j2 * Gp[rod, 2, s]
        for i in range(1, Nr):
            jt = J[jr, th_off + i - 1]
            for side in range(2):
                b = 3 * (i - 1 + side)
                for s in range(3):
                    S[r, b + s] -= jt * Gth[i - 1, side, s]
    info = _getrf(S, piv)
    for r in range(6):
        for s in range(6):
            Ccm[r, s] = -J[cm_off + r, cm_off + s] + 0.0 * sigma
        Ccm[r, r] += sigma
    info_cm = _getrf(Ccm, piv_cm)
    return info if info != 0 else info_cm


@njit(cache=True)
def structured_solve(J: np.ndarray, sigma, Dinv: np.ndarray, Gp: np.ndarray,
                     Gth: np.ndarray, S: np.ndarray, piv: np.ndarray, Ccm: np.ndarray,
                     piv_cm: np.ndarray, r: np.ndarray, z: np.ndarray) -> None:
    """Solve ``(sigma I - J) z = r`` with the factors of :func:`structured_factor`.

    ``z`` and ``r`` are of ``sigma``'s type; ``O(Nr^2)`` operations (the products with
    the dense ``omega`` rows and the triangular solves with the factors of ``S``).
    """
    n = J.shape[0]
    Nr = (n - 5) // 7
    w_off = 3 * Nr
    th_off = 6 * Nr
    cm_off = 7 * Nr - 1
    m = 3 * Nr
    # g_p = D r_p and g_th, kept in z's p and theta slots
    for i in range(Nr):
        b = 3 * i
        r0, r1, r2 = r[b], r[b + 1], r[b + 2]
        for k in range(3):
            z[b + k] = Dinv[i, k, 0] * r0 + Dinv[i, k, 1] * r1 + Dinv[i, k, 2] * r2
    for i in range(1, Nr):
        row = th_off + i - 1
        acc = r[row]
        for side in range(2):
            b = 3 * (i - 1 + side)
            for k in range(3):
                acc += J[row, b + k] * z[b + k]
        z[row] = acc / sigma
    # reduced right-hand side r_w + J_wp g_p + J_wth g_th, then S z_w = it
    for q in range(m):
        jr = w_off + q
        acc = r[jr]
        for j in range(w_off):
            acc += J[jr, j] * z[j]
        for j in range(th_off, cm_off):
            acc += J[jr, j] * z[j]
        z[jr] = acc
    _lu_solve(S, piv, z, w_off)
    # back out p and theta
    for i in range(Nr):
        b = 3 * i
        w0, w1, w2 = z[w_off + b], z[w_off + b + 1], z[w_off + b + 2]
        for k in range(3):
            z[b + k] += Gp[i, k, 0] * w0 + Gp[i, k, 1] * w1 + Gp[i, k, 2] * w2
    for i in range(1, Nr):
        row = th_off + i - 1
        acc = z[row]
        for side in range(2):
            b = w_off + 3 * (i - 1 + side)
            for k in range(3):
                acc += Gth[i - 1, side, k] * z[b + k]
        z[row] = acc
    for q in range(6):
        z[cm_off + q] = r[cm_off + q]
    _lu_solve(Ccm, piv_cm, z, cm_off)


# ---------------------------------------------------------------------------- Radau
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
              counts: np.ndarray, info: np.ndarray) -> int:
    """Radau IIA (order 5) from ``t = 0`` through ``t_eval``: scipy's algorithm, in numba.

    Simplified Newton iterations on the collocation system, transformed by the
    eigenvectors of the Radau matrix into one real and one complex linear system per
    iteration, both with matrices ``mu / h I - J`` solved by :func:`structured_solve`;
    the Jacobian is recomputed only when Newton converges slowly (more than 2 iterations
    at a rate above 1e-3) or fails, and the factorisations only when ``h`` changes (a
    step-size increase below 1.2 is not taken, to keep them). Error estimate of order 3,
    Gustafsson's predictive step control, the collocation polynomial as dense output and
    as the next step's initial guess. Arrays are allocated once, before the loop.
    ``info`` as :func:`rk4_run`.
    """
    n = y.shape[0]
    Nr = (n - 5) // 7
    t_end = t_eval[-1]
    t = 0.0
    k_out = 0
    while k_out < t_eval.shape[0] and t_eval[k_out] <= 0.0:
        _store(y, Y, k_out, project, Nr, info[2:3])
        k_out += 1
    if k_out == t_eval.shape[0]:
        return OK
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
    counts[NFEV] += 1
    h_abs = _initial_step(y, f, t_end, 3, rtol, atol, kappa, omega_inf, c, ws, y_work,
                          f_work, scale)
    counts[NFEV] += 1
    ode.jacobian(y, f, kappa, omega_inf, c, ws, J, y_work, f_work)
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
        if counts[NSTEPS] >= max_steps:
            info[0] = t
            return MAX_STEPS
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        if h_abs < min_step:
            h_abs = min_step
            h_abs_old = -1.0
            error_norm_old = -1.0
        rejected = False
        accepted = False
        while not accepted:
            if h_abs < min_step:
                info[0] = t
                info[1] = h_abs
                return STEP_UNDERFLOW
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
                    ode.jacobian(y, f, kappa, omega_inf, c, ws, J, y_work, f_work)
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
            error_norm = _rms_scaled(err, scale)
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
                error_norm = _rms_scaled(err, scale)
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
            if t_eval[k_out] == t_new:
                for i in range(n):
                    Y[k_out, i] = y_new[i]
            e = _unit_error(Y[k_out], Nr)
            if e > info[2]:
                info[2] = e
            if project:
                _project(Y[k_out], Nr)
            k_out += 1
        for i in range(n):
            y_old[i] = y[i]
            y[i] = y_new[i]
        t_sol = t
        h_sol = h
        have_sol = True
        t = t_new
        counts[NSTEPS] += 1
        info[1] = h
        if _is_unstable(y, Nr, kappa, bound2):
            info[0] = t
            return UNSTABLE
        if project:
            _project(y, Nr)
        ode.rhs(y, kappa, omega_inf, c, ws, f)
        counts[NFEV] += 1
        if recompute_jac:
            ode.jacobian(y, f, kappa, omega_inf, c, ws, J, y_work, f_work)
            counts[NJEV] += 1
            current_jac = True
        else:
            current_jac = False
        h_abs_old = h_abs
        error_norm_old = error_norm
        h_abs = h_abs * factor
    info[0] = t
    return OK


# ======================================================================== interface
def check_positive(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise ValueError(f"{name} must be a finite real number > 0, got {value!r}")
    x = float(value)
    if not (math.isfinite(x) and x > 0.0):
        raise ValueError(f"{name} must be a finite real number > 0, got {value!r}")
    return x


def check_t_eval(t_eval: ArrayLike) -> NDArray[np.float64]:
    try:
        t = np.array(t_eval, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError(f"t_eval must be a 1-D array of times >= 0: {error}") from None
    if t.ndim > 1:
        raise ValueError(f"t_eval must be a 1-D array of times >= 0, got shape {t.shape}")
    t = t.reshape(-1)
    if t.size == 0 or not np.all(np.isfinite(t)) or t[0] < 0.0 or np.any(np.diff(t) < 0.0):
        raise ValueError("t_eval must be a non-empty, non-decreasing 1-D array of finite "
                         f"times >= 0 (flow units from the start), got {t_eval!r}")
    return t


def _raise_for(status: int, method: str, info: NDArray[np.float64], omega_bound: float,
               counts: NDArray[np.int64]) -> None:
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


def integrate(params: RodChainParameters, p0: ArrayLike, method: Method = "radau", *,
              t_eval: ArrayLike, dt: float | None = None, rtol: float | None = None,
              atol: float | None = None, y0: ArrayLike | None = None,
              centre: ArrayLike | None = None, project: bool = True,
              omega_bound: float = OMEGA_BOUND, max_steps: int = 10_000_000,
              ) -> tuple[NDArray[np.float64], IntegrationStats]:
    """Integrate the corrected rod chain (ODE of :mod:`.ode`) and report the work.

    Parameters
    ----------
    params : RodChainParameters
        Physical parameters; ``variant`` must be ``"corrected"`` (the thesis variant has
        no ODE form, :mod:`.ode`). ``params.dt`` is the default ``dt`` of the fixed-step
        method; ``params.t_end`` and ``save_every`` are not used (``t_eval`` is).
    p0 : array_like, shape (3,)
        Direction of the straight fibre at rest at ``t = 0`` (unit vector; Appendix A,
        initial_condition). Ignored when ``y0`` is given.
    method : {"rk4", "dopri5", "radau", "scipy-radau", "scipy-bdf", "scipy-lsoda"}
        See the module docstring.
    t_eval : array_like
        Non-decreasing output times ``>= 0`` (a scalar or 1-D); the integration runs from 0
        to the last.
    dt : float, optional
        Step of ``"rk4"`` (> 0; default ``params.dt``); each output interval is split into
        equal steps no longer than ``dt``. Only for fixed-step methods.
    rtol, atol : float, optional
        Tolerances of the adaptive methods (> 0; defaults 1e-6 and 1e-9), on the local
        error scaled as ``atol + rtol |y|`` in the RMS norm (scipy's convention). ``rtol``
        below ``100 eps`` is raised to it, as scipy does. Only for adaptive methods.
    y0 : array_like, optional
        A full initial state (:class:`.ode.Layout`) instead of the straight fibre; finite,
        its ``p_i`` unit vectors to within ``Y0_UNIT_TOLERANCE`` (1e-3).
    centre : array_like, shape (3,), optional
        Initial centre of mass (default the origin).
    project : bool
        Renormalise the ``p_i`` after every accepted step and in the outputs. Numba
        methods only: scipy's solvers always run unprojected (the flag is ignored).
    omega_bound : float
        Stability bound on ``|omega_i|`` and on the centre's slip (flow units).
    max_steps : int
        Bound on the number of accepted steps.

    Returns
    -------
    states : ndarray, shape (len(t_eval), 7 Nr + 5)
        The state at each output time (:meth:`.ode.Layout.unpack`).
    stats : IntegrationStats

    Raises
    ------
    ValueError
        Unknown ``method``; ``dt``, ``rtol`` or ``atol`` not finite and > 0, or given to
        the wrong kind of method; bad ``t_eval``, ``p0``, ``y0``; a non-bool ``project``;
        a thesis-variant ``params``.
    RodChainUnstable
        The solution blew up (NaN, ``|omega| > omega_bound``, centre slip, or an adaptive
        step collapsing).
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if not isinstance(params, RodChainParameters):
        raise ValueError(f"params must be a RodChainParameters, got {type(params).__name__}")
    if params.variant != "corrected":
        raise ValueError("params.variant must be 'corrected': the ODE is the corrected "
                         f"variant's physics, got {params.variant!r}")
    omega_bound = check_positive("omega_bound", omega_bound)
    if not isinstance(project, bool | np.bool_):
        raise ValueError(f"project must be a bool, got {project!r}")
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or (
            max_steps < 1):
        raise ValueError(f"max_steps must be an integer >= 1, got {max_steps!r}")
    if method in FIXED_STEP:
        if rtol is not None or atol is not None:
            raise ValueError(f"rtol/atol apply to the adaptive methods {ADAPTIVE}, not to "
                             f"{method!r} (give dt)")
        step = check_positive("dt", params.dt if dt is None else dt)
    else:
        if dt is not None:
            raise ValueError(f"dt applies to the fixed-step methods {FIXED_STEP}, not to "
                             f"{method!r} (give rtol/atol)")
        rtol = max(check_positive("rtol", 1e-6 if rtol is None else rtol), 100 * EPS)
        atol = check_positive("atol", 1e-9 if atol is None else atol)
    t = check_t_eval(t_eval)
    Nr = params.Nr
    layout = ode.Layout(Nr)
    if y0 is None:
        y = ode.initial_state(params, p0, centre=centre)
    else:
        try:
            y = np.array(y0, dtype=np.float64).reshape(-1)
        except (TypeError, ValueError) as error:
            raise ValueError(f"y0 must be a finite state vector of length {layout.size} "
                             f"(7 Nr + 5): {error}") from None
        if y.shape != (layout.size,) or not np.all(np.isfinite(y)):
            raise ValueError(f"y0 must be a finite state vector of length {layout.size} "
                             f"(7 Nr + 5), got shape {np.shape(y0)}")
        p_error = float(np.max(np.abs(np.linalg.norm(layout.unpack(y)["p"], axis=-1) - 1.0)))
        if p_error > Y0_UNIT_TOLERANCE:
            raise ValueError(f"y0 must hold unit rod directions p_i (| |p_i| - 1 | <= "
                             f"{Y0_UNIT_TOLERANCE:g}), got a deviation of {p_error:.3g}")
    kappa, omega_inf = params.kappa_hat, params.omega_inf
    c = ode.ode_constants(params)
    ws = ode.workspace(Nr)
    bound2 = omega_bound**2
    n = layout.size
    Y = np.empty((t.size, n))
    counts = np.zeros(5, dtype=np.int64)
    info = np.zeros(3)
    if method.startswith("scipy-"):
        return _integrate_scipy(method, y, t, rtol, atol, kappa, omega_inf, c, ws, bound2,
                                omega_bound, max_steps, Y)
    start = time.perf_counter()
    if method == "rk4":
        status = rk4_run(y, t, step, project, bound2, kappa, omega_inf, c, ws, Y,
                         np.empty((4, n)), np.empty(n), counts, info)
    elif method == "dopri5":
        status = dopri5_run(y, t, rtol, atol, project, max_steps, bound2, kappa, omega_inf,
                            c, ws, Y, np.empty((7, n)), np.empty(n), np.empty(n), np.empty(n),
                            np.empty(n), counts, info)
    else:
        status = radau_run(y, t, rtol, atol, project, max_steps, bound2, kappa, omega_inf, c,
                           ws, factor_arrays(Nr), factor_arrays(Nr, np.complex128), Y, counts,
                           info)
    wall = time.perf_counter() - start
    _raise_for(status, method, info, omega_bound, counts)
    stats = IntegrationStats(method, int(counts[NFEV]), int(counts[NJEV]), int(counts[NLU]),
                             int(counts[NSTEPS]),
                             int(counts[NREJECTED]) if method != "rk4" else 0,
                             7 * Nr - 1, wall, float(info[2]))
    return Y, stats


def _integrate_scipy(method, y, t, rtol, atol, kappa, omega_inf, c, ws, bound2, omega_bound,
                     max_steps, Y) -> tuple[NDArray[np.float64], IntegrationStats]:
    """Step a scipy OdeSolver over ``[0, t[-1]]`` with the numba right-hand side."""
    n = y.size
    Nr = (n - 5) // 7
    nfev = [0]

    def fun(_t: float, state: NDArray[np.float64]) -> NDArray[np.float64]:
        out = np.empty(n)
        ode.rhs(state, kappa, omega_inf, c, ws, out)
        nfev[0] += 1
        return out

    J = np.empty((n, n))
    f0, y_work, f_work = np.empty(n), np.empty(n), np.empty(n)
    njev = [0]

    def jac(_t: float, state: NDArray[np.float64]) -> NDArray[np.float64]:
        ode.rhs(state, kappa, omega_inf, c, ws, f0)
        ode.jacobian(np.ascontiguousarray(state), f0, kappa, omega_inf, c, ws, J, y_work,
                     f_work)
        njev[0] += 1
        return J.copy()

    start = time.perf_counter()
    k = 0
    while k < t.size and t[k] <= 0.0:
        Y[k] = y
        k += 1
    n_steps = 0
    solver = None
    if k < t.size:
        import scipy.integrate  # here: a shard job would pay 0.2 s to import it

        solver = getattr(scipy.integrate, _SCIPY[method])(fun, 0.0, y, t[-1], rtol=rtol,
                                                          atol=atol, jac=jac)
        while solver.status == "running":
            message = solver.step()
            if solver.status == "failed":
                error = RodChainUnstable(solver.t, solver.step_size or 0.0, n_steps,
                                         omega_bound)
                error.add_note(f"{method}: {message}")
                raise error
            n_steps += 1
            if not np.all(np.isfinite(solver.y)) or _is_unstable(solver.y, Nr, kappa,
                                                                 bound2):
                raise RodChainUnstable(solver.t, solver.step_size, n_steps, omega_bound)
            if n_steps >= max_steps:
                raise RuntimeError(f"{method}: max_steps = {n_steps} reached at t = "
                                   f"{solver.t:.6g}")
            if k < t.size and t[k] <= solver.t:
                dense = solver.dense_output()
                while k < t.size and t[k] <= solver.t:
                    Y[k] = solver.y if t[k] == solver.t else dense(t[k])
                    k += 1
    wall = time.perf_counter() - start
    unit = max(_unit_error(np.ascontiguousarray(row), Nr) for row in Y)
    nlu = int(getattr(solver, "nlu", 0) or 0) if solver is not None else 0
    stats = IntegrationStats(method, nfev[0], njev[0], nlu, n_steps, None, 7 * Nr - 1, wall,
                             float(unit))
    return Y, stats
