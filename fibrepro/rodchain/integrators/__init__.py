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
    the Jacobian of :func:`.ode.jacobian` (analytic; with ``jacobian="differences"``
    forward differences for the dense ``omega`` rows) as ``jac``.

Each returns the states at ``t_eval`` and an :class:`IntegrationStats` (cf. scipy's
``OdeSolver`` counters ``nfev``, ``njev``, ``nlu``, plus steps and rejected steps).

Modules (laid out as scipy's ``integrate/_ivp``): :mod:`.base` (method names, status
codes, counters, stats, norm, projection, stability test, first step), :mod:`.rk4`,
:mod:`.dopri5`, :mod:`.radau` (one numba loop per method), :mod:`.linalg` (the LU
factorisation and the structured solve of Radau), :mod:`.scipy_adapter`, and :mod:`.ivp`
(the input checks and the dispatch of :func:`integrate`). Most callers want
:func:`fibrepro.rodchain.solve` instead, which also runs the explicit scheme and returns
frames.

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

from .base import (
    ADAPTIVE,
    FIXED_STEP,
    METHODS,
    Y0_UNIT_TOLERANCE,
    IntegrationStats,
    Method,
)
from .dopri5 import dopri5_run
from .ivp import check_positive, check_t_eval, integrate
from .linalg import factor_arrays, structured_factor, structured_solve
from .radau import radau_run
from .rk4 import rk4_run

__all__ = [
    "ADAPTIVE",
    "FIXED_STEP",
    "METHODS",
    "Y0_UNIT_TOLERANCE",
    "IntegrationStats",
    "Method",
    "check_positive",
    "check_t_eval",
    "dopri5_run",
    "factor_arrays",
    "integrate",
    "radau_run",
    "rk4_run",
    "structured_factor",
    "structured_solve",
]
