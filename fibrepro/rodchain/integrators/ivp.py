"""Input checks and dispatch of :func:`integrate` (the role of scipy's ``solve_ivp``)."""

from __future__ import annotations

import math
import time

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import ode
from ..parameters import RodChainParameters
from ..simulate import OMEGA_BOUND
from .base import (
    ADAPTIVE,
    EPS,
    FIXED_STEP,
    JACOBIANS,
    METHODS,
    Y0_UNIT_TOLERANCE,
    IntegrationStats,
    Method,
    raise_for_status,
    stats_from_counts,
)
from .dopri5 import dopri5_run
from .linalg import factor_arrays
from .radau import radau_run
from .rk4 import rk4_run
from .scipy_adapter import integrate_scipy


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


def integrate(params: RodChainParameters, p0: ArrayLike, method: Method = "radau", *,
              t_eval: ArrayLike, dt: float | None = None, rtol: float | None = None,
              atol: float | None = None, y0: ArrayLike | None = None,
              centre: ArrayLike | None = None, project: bool = True,
              omega_bound: float = OMEGA_BOUND, max_steps: int = 10_000_000,
              jacobian: str = "analytic") -> tuple[NDArray[np.float64], IntegrationStats]:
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
    jacobian : {"analytic", "differences"}
        How the implicit methods form the dense ``omega`` rows of the Jacobian
        (:func:`.ode.jacobian`): analytically (the default; one right-hand side each) or by
        forward differences (``7 Nr - 1`` right-hand sides each, ``7 Nr + 5`` under
        slender-body drag).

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
    if jacobian not in JACOBIANS:
        raise ValueError(f"jacobian must be one of {JACOBIANS}, got {jacobian!r}")
    differences = jacobian == "differences"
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
        return integrate_scipy(method, y, t, rtol, atol, kappa, omega_inf, c, ws, bound2,
                               omega_bound, max_steps, Y, differences)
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
                           info, differences)
    wall = time.perf_counter() - start
    raise_for_status(status, method, info, omega_bound, counts)
    stats = stats_from_counts(method, counts, info, Nr, wall, ode.jacobian_evaluations(
        Nr, params.drag_law == "slender_body", differences))
    return Y, stats
