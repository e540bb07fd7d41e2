"""Saved frames of the corrected rod chain from the states of an ODE integrator.

:func:`~fibrepro.rodchain.integrators.integrate` returns states of the ODE of
:mod:`.ode` (rod directions, angular velocities, twist angles, centre of mass); the
explicit scheme (:func:`~fibrepro.rodchain.simulate`) returns an xarray Dataset of rod
directions, body vectors, rod centres and the end-to-end vector. This module converts the
first into the second, so that the figures and the ensembles read either the same way:

* :func:`rod_centres`: rod centres of a chain with the first rod's centre at the origin
  (consecutive rods share a joint, Eqs. 2.83-2.84); the ensembles' shape measures, which
  do not depend on where the chain sits;
* :func:`chain_centres`: the same chain shifted so that the mean of its rod centres is
  the state's centre of mass, as the corrected scheme places it
  (:func:`~.kernels.centre_of_mass_chain`);
* :func:`body_vectors`: the body-fixed vectors ``u_i``, which the ODE does not carry
  (module docstring of :mod:`.ode`: only the twist angles enter the loads). Given rod 1's
  body vector, the twist angles fix the others exactly; rod 1's is carried from frame to
  frame as the corrected scheme carries it over a step (:func:`~.kernels._carry_body`):
  the minimal rotation taking ``p_1`` to its next direction, then a spin about ``p_1`` by
  the trapezoidal integral of ``omega_1 . p_1``. That is exact in the limit of dense
  frames; between frames ``h`` apart the spin and the transport are second order in
  ``h``, and only the idle common turn of all ``u_i`` about their rods, which no load
  depends on, carries that error. :func:`ode_run` carries it over frames
  :data:`BODY_INTERVAL` apart;
* :func:`ode_run`: :func:`integrate` from a straight fibre at rest (the initial state of
  :func:`simulate`'s corrected variant: the same ``p0``, the mirror-symmetric body vector,
  zero angular velocity, at rest at the origin) at the saved times of
  :func:`~.simulate.save_steps`, as the Dataset of :func:`simulate`.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from numba import njit
from numpy.typing import ArrayLike, NDArray

from . import kernels
from .integrators import IntegrationStats, check_t_eval, integrate
from .ode import Layout
from .parameters import RodChainParameters
from .simulate import OMEGA_BOUND, _dataset, initial_vectors, save_steps

__all__ = ["body_vectors", "chain_centres", "ode_run", "rod_centres"]


def rod_centres(p: NDArray[np.float64], N: float) -> NDArray[np.float64]:
    """Rod centres of a chain with directions ``p`` (..., Nr, 3), first rod at the origin.

    Consecutive rods share a joint (Eqs. 2.83-2.84): ``r_{i+1} = r_i + N (p_i + p_{i+1})``.
    The shape measures do not depend on where the chain sits.
    """
    steps = N * (p[..., :-1, :] + p[..., 1:, :])
    first = np.zeros_like(p[..., :1, :])
    return np.concatenate([first, first + np.cumsum(steps, axis=-2)], axis=-2)


def chain_centres(x_cm: NDArray[np.float64], p: NDArray[np.float64], N: float
                  ) -> NDArray[np.float64]:
    """Rod centres of the chain ``p`` (..., Nr, 3) whose centre of mass is ``x_cm`` (..., 3).

    :func:`rod_centres` shifted so that the mean of the rod centres is ``x_cm``: the
    placement of the corrected scheme (:func:`~.kernels.centre_of_mass_chain`).
    """
    r = rod_centres(p, N)
    return r + (np.asarray(x_cm)[..., None, :] - r.mean(axis=-2, keepdims=True))


@njit(cache=True)
def _carry(a: np.ndarray, b: np.ndarray, q: np.ndarray, angle: float, out: np.ndarray
           ) -> None:
    """``out`` = ``q`` transported from the rod direction ``a`` to ``b`` (minimal rotation)
    and turned by ``angle`` about ``b``, projected normal to ``b`` and normalised."""
    t0, t1, t2 = kernels.transported_body_vector(a[0], a[1], a[2], b[0], b[1], b[2],
                                                 q[0], q[1], q[2])
    cs, sn = math.cos(angle), math.sin(angle)
    n0 = cs * t0 + sn * (b[1] * t2 - b[2] * t1)
    n1 = cs * t1 + sn * (b[2] * t0 - b[0] * t2)
    n2 = cs * t2 + sn * (b[0] * t1 - b[1] * t0)
    d = n0 * b[0] + n1 * b[1] + n2 * b[2]
    n0 -= d * b[0]
    n1 -= d * b[1]
    n2 -= d * b[2]
    norm = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    out[0] = n0 / norm
    out[1] = n1 / norm
    out[2] = n2 / norm


@njit(cache=True)
def _carry_first_rod(t: np.ndarray, p1: np.ndarray, w1: np.ndarray, u0: np.ndarray,
                     u1: np.ndarray) -> None:
    """Rod 1's body vector ``u1`` (frames, 3) carried along ``p1`` with spin ``w1 . p1``."""
    _carry(p1[0], p1[0], u0, 0.0, u1[0])
    for k in range(t.shape[0] - 1):
        s0 = w1[k, 0] * p1[k, 0] + w1[k, 1] * p1[k, 1] + w1[k, 2] * p1[k, 2]
        s1 = w1[k + 1, 0] * p1[k + 1, 0] + w1[k + 1, 1] * p1[k + 1, 1] + w1[k + 1, 2] * p1[k + 1, 2]
        _carry(p1[k], p1[k + 1], u1[k], 0.5 * (s0 + s1) * (t[k + 1] - t[k]), u1[k + 1])


@njit(cache=True)
def _twisted_rods(p: np.ndarray, theta: np.ndarray, u: np.ndarray) -> None:
    """``u[:, i]`` for ``i >= 1`` from ``u[:, 0]``: ``u_{i-1}`` transported onto rod ``i``
    and turned by the twist (the inverse of :func:`~.kernels.signed_twist_angle`)."""
    for k in range(p.shape[0]):
        for i in range(1, p.shape[1]):
            _carry(p[k, i - 1], p[k, i], u[k, i - 1], theta[k, i - 1], u[k, i])


def _first_rod(Y: NDArray[np.float64], Nr: int) -> tuple[NDArray[np.float64], ...]:
    """Rod 1's direction and angular velocity from ODE states (frames, 7 Nr + 5)."""
    layout = Layout(Nr)
    return (np.ascontiguousarray(Y[:, layout.p.start:layout.p.start + 3]),
            np.ascontiguousarray(Y[:, layout.omega.start:layout.omega.start + 3]))


def body_vectors(t: ArrayLike, p: ArrayLike, omega: ArrayLike, theta: ArrayLike,
                 u0: ArrayLike) -> NDArray[np.float64]:
    """Body vectors ``u_i`` (frames, Nr, 3) from the ODE states at the times ``t``.

    ``p``, ``omega``: (frames, Nr, 3); ``theta``: (frames, Nr - 1), the twist of rod ``i``
    relative to rod ``i - 1`` (:func:`~.kernels.signed_twist_angle`); ``u0``: rod 1's body
    vector at ``t[0]``. Rod 1's is carried between frames (module docstring), the others
    follow from the twist exactly, so that :func:`~.kernels.signed_twist_angle` of the
    result gives ``theta`` back.
    """
    t_a = np.ascontiguousarray(t, dtype=np.float64)
    p_a = np.ascontiguousarray(p, dtype=np.float64)
    w_a = np.ascontiguousarray(omega, dtype=np.float64)
    th_a = np.ascontiguousarray(theta, dtype=np.float64)
    if p_a.ndim != 3 or p_a.shape[-1] != 3 or w_a.shape != p_a.shape or t_a.shape != (
            p_a.shape[0],) or th_a.shape != (p_a.shape[0], p_a.shape[1] - 1):
        raise ValueError("body_vectors: t (frames,), p and omega (frames, Nr, 3), theta "
                         f"(frames, Nr - 1); got {t_a.shape}, {p_a.shape}, {w_a.shape}, "
                         f"{th_a.shape}")
    u = np.empty_like(p_a)
    u1 = np.empty((t_a.size, 3))
    _carry_first_rod(t_a, np.ascontiguousarray(p_a[:, 0]), np.ascontiguousarray(w_a[:, 0]),
                     np.ascontiguousarray(u0, dtype=np.float64), u1)
    u[:, 0] = u1
    _twisted_rods(p_a, th_a, u)
    return u


#: largest spacing of the frames over which rod 1's body vector is carried (flow units):
#: :func:`ode_run` evaluates the integrator's dense output of rod 1 this often between
#: saved frames. Measured on Fig. 4.3's fibres (Nr = 30, E/(eta gamma_dot) 1e4 and 5e3,
#: Radau at 1e-6, 200 flow units) against a carry over 0.001: ``u`` differs by 5.6e-3,
#: 1.5e-3, 2.4e-4 and 5.9e-5 carried over 0.1, 0.05, 0.02 and 0.01 (second order); the
#: listing's waviness (signs from ``u``) by 1.2e-3 and 7e-5 over 0.1 and 0.05, not at all
#: over 0.02 or less. Over 0.01 the run takes about 5 % longer than over 0.1.
BODY_INTERVAL = 0.01


def _sub_frames(t: NDArray[np.float64], interval: float) -> tuple[NDArray[np.float64], int]:
    """``t`` with each gap split into ``m`` equal parts no longer than ``interval``;
    ``t_fine[::m]`` is ``t`` exactly."""
    if t.size < 2:
        return t, 1
    m = max(1, math.ceil(float(np.max(np.diff(t))) / interval - 1e-9))
    if m == 1:
        return t, 1
    fine = (t[:-1, None] + np.diff(t)[:, None] * (np.arange(m) / m)[None, :]).ravel()
    return np.append(fine, t[-1]), m


def ode_run(params: RodChainParameters, p0: ArrayLike, method: str = "radau", *,
            rtol: float | None = None, atol: float | None = None, dt: float | None = None,
            t_save: ArrayLike | None = None, body_vectors: bool = True,
            omega_bound: float = OMEGA_BOUND, max_steps: int = 10_000_000,
            body_interval: float = BODY_INTERVAL) -> tuple[xr.Dataset, IntegrationStats]:
    """The corrected rod chain by an ODE integrator, as :func:`simulate`'s Dataset.

    ``params``: as for :func:`simulate` (variant ``"corrected"``); the saved times are
    ``t_save``, by default those of :func:`~.simulate.save_steps` times ``params.dt``, the
    times of :func:`simulate`'s frames (``dt`` sets only them). ``method``, ``rtol``,
    ``atol``, ``dt``, ``max_steps``: of :func:`~.integrators.integrate`. The Dataset has
    :func:`simulate`'s variables ``p``, ``u`` (:func:`body_vectors`, carried over the dense
    output every ``body_interval`` at most; with ``body_vectors=False`` not computed and
    absent), ``r`` (:func:`chain_centres`), ``rm`` (the centre of mass), ``p_end_to_end``
    and ``end_to_end_length``, without the ``step`` coordinate (no step of the explicit
    scheme is taken); its attributes add the integrator, its tolerances and its work
    (accepted and rejected steps, right-hand sides). Also returns the integrator's stats.
    """
    steps = save_steps(params)
    t = steps * params.dt if t_save is None else check_t_eval(t_save)
    t_fine, m = _sub_frames(t, float(body_interval)) if body_vectors else (t, 1)
    tolerances = {"rtol": rtol, "atol": atol} if dt is None else {"dt": dt}
    Y, stats = integrate(params, p0, method, t_eval=t_fine,  # type: ignore[arg-type]
                         omega_bound=omega_bound, max_steps=max_steps, **tolerances)
    saved = Layout(params.Nr).unpack(Y[::m])
    p = np.ascontiguousarray(saved["p"])
    u = np.full_like(p, np.nan)
    if body_vectors:
        # rod 1's body vector over the fine frames, the others from the twist at the saved
        _, u_start = initial_vectors(p0, symmetric_u0=True)
        u1 = np.empty((t_fine.size, 3))
        _carry_first_rod(t_fine, *_first_rod(Y, params.Nr), u_start, u1)
        u[:, 0] = u1[::m]
        _twisted_rods(p, np.ascontiguousarray(saved["theta"]), u)
    r = chain_centres(saved["x_cm"], p, params.N)
    ds = _dataset(params, steps if t_save is None else np.zeros(t.size, np.int64), p, u, r,
                  np.ascontiguousarray(saved["x_cm"]), False, omega_bound, params.fixes)
    ds = ds.drop_vars("step").assign_coords(time=("time", t, ds["time"].attrs))
    if not body_vectors:
        ds = ds.drop_vars("u")
    work = {"n_steps": int(stats.n_steps), "n_rejected": int(stats.n_rejected or 0),
            "total_rhs": int(stats.total_rhs)}
    given = {k: float(v) for k, v in tolerances.items() if v is not None}
    ds.attrs.update(integrator=method, **given, body_interval=float(body_interval), **work)
    return ds, stats
