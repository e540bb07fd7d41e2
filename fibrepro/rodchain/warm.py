"""Compile the rod-chain kernels into numba's on-disk cache before the jobs that use them.

Every kernel is ``@njit(cache=True)``: the first process that calls it with given argument
types compiles it and stores the machine code; later processes load it. Two jobs that
start together on an empty cache both compile the same kernels side by side, so the
build runs :func:`warm_up` first, once per kernel group, and the jobs that use the
kernels wait for it (rule ``compile_kernels``, ``workflow/rules/kernels.smk``).

A group is a variant's kernels as the shards and figures call them, through the one entry
point :mod:`.solver` on a tiny problem (a few steps of the explicit scheme, a short Radau
run), so that the argument types, and with them numba's cache entries, are the ones the
real runs look up:

``"thesis"``
    the lockstep kernel (:func:`~.solver.solve_many`, 2 fibres) and the one-fibre kernel
    (:func:`~.solver.solve`: a fibre rerun alone after an instability, the single-fibre
    figures);
``"corrected"``
    the ODE right-hand side and Radau IIA (the ensembles' and the single-fibre figures'
    integrator), with and without body vectors.

The warm-up changes no result: it only fills the cache that the jobs would fill
themselves.
"""

from __future__ import annotations

import time

import numpy as np

from .parameters import RodChainParameters
from .solver import SCHEME, Integrator, solve, solve_many

#: the kernel groups, one compile job each
GROUPS = ("thesis", "corrected")
_P0 = np.array([[0.5, 0.5, 2**-0.5], [1.0, 0.0, 0.0]])


def _tiny(variant: str) -> RodChainParameters:
    """A 4-rod fibre over 0.01 flow units, saved every 5 steps of 1e-3."""
    return RodChainParameters(Nr=4, N=1, Re=0.1, stiffness=1e4, nu=0.3, dt=1e-3,
                              t_end=0.01, save_every=5, variant=variant)


def warm_up(group: str) -> float:
    """Compile (or load from numba's cache) the kernels of ``group`` (one of
    :data:`GROUPS`); return the seconds it took."""
    if group not in GROUPS:
        raise ValueError(f"group must be one of {', '.join(GROUPS)}, got {group!r}")
    start = time.perf_counter()
    params = _tiny(group)
    if group == "thesis":
        scheme = Integrator(SCHEME)
        solve_many(params, _P0, scheme, unstable="mark")
        solve(params, _P0[0], scheme)
    else:
        radau = Integrator("radau", rtol=1e-4, atol=1e-4)
        t = np.array([0.0, 0.005, 0.01])
        for body_vectors in (False, True):
            solve(params, _P0[0], radau, t_save=t, body_vectors=body_vectors)
    return time.perf_counter() - start
