"""scipy's Radau, BDF and LSODA stepped from Python on the numba right-hand side of the
rod-chain ODE, with the Jacobian of :func:`~fibrepro.rodchain.ode.jacobian`."""

from __future__ import annotations

import time

import numpy as np
from numpy.typing import NDArray

from .. import ode
from ..simulate import RodChainUnstable
from .base import SCIPY_SOLVERS, IntegrationStats, is_unstable, unit_error


def integrate_scipy(method, y, t, rtol, atol, kappa, omega_inf, c, ws, bound2, omega_bound,
                     max_steps, Y, differences: bool = False
                     ) -> tuple[NDArray[np.float64], IntegrationStats]:
    """Step a scipy OdeSolver over ``[0, t[-1]]`` with the numba right-hand side;
    ``differences`` as :func:`.ode.jacobian`'s."""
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
                     f_work, differences)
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

        solver = getattr(scipy.integrate, SCIPY_SOLVERS[method])(fun, 0.0, y, t[-1], rtol=rtol,
                                                          atol=atol, jac=jac)
        while solver.status == "running":
            message = solver.step()
            if solver.status == "failed":
                error = RodChainUnstable(solver.t, solver.step_size or 0.0, n_steps,
                                         omega_bound)
                error.add_note(f"{method}: {message}")
                raise error
            n_steps += 1
            if not np.all(np.isfinite(solver.y)) or is_unstable(solver.y, Nr, kappa,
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
    unit = max(unit_error(np.ascontiguousarray(row), Nr) for row in Y)
    nlu = int(getattr(solver, "nlu", 0) or 0) if solver is not None else 0
    per_jacobian = 1 + ode.jacobian_evaluations(Nr, c[ode.C_SLENDER] != 0.0, differences)
    stats = IntegrationStats(method, nfev[0], njev[0], nlu, n_steps, None, per_jacobian, wall,
                             float(unit))
    return Y, stats
