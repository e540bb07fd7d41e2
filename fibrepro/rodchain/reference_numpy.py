"""Plain-numpy rod-chain step, variant "thesis": a cross-check of the numba kernels.

The same algorithm as :mod:`fibrepro.rodchain.kernels` (Appendix A, main code, with
get_r and get_X), written the direct way: vectorised over rods, the constraint forces
from the dense ``3 (Nr - 1)`` square system assembled as in Appendix A, get_X, and solved
with :func:`numpy.linalg.solve`. It allocates freely and is meant for tests and as the
baseline of ``benchmarks/rodchain_steps.py``, not for production runs.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .kernels import GUARD
from .parameters import RodChainParameters

Array = NDArray[np.float64]


class RodChainState(NamedTuple):
    """State of one fibre after a step: per rod ``(Nr, 3)``, per joint ``(Nr + 1, 3)``.

    ``p``, ``u``: rod directions and body vectors; ``omega``: angular velocities; ``r``,
    ``v``: centres and their velocities; ``rm``: fibre centre (3,); ``Fh``, ``Th``:
    hydrodynamic force and torque on each rod; ``Tb``, ``Tt``, ``X``: bending and
    twisting torques and constraint forces at the joints (rows 0 and Nr zero).
    """

    p: Array
    u: Array
    omega: Array
    r: Array
    v: Array
    rm: Array
    Fh: Array
    Th: Array
    Tb: Array
    Tt: Array
    X: Array


def dot(a: Array, b: Array) -> Array:
    """Row-wise dot products summed left to right, as Appendix A's my_dot."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def octave_norm(x: Array) -> Array:
    """Row-wise Euclidean norms as Octave computes them (see :func:`.kernels.norm3`)."""
    scale = np.zeros(x.shape[:-1])
    total = np.zeros(x.shape[:-1])
    with np.errstate(divide="ignore", invalid="ignore"):
        for c in range(3):
            t = np.abs(x[..., c])
            nonzero = t != 0.0
            same = nonzero & (scale == t)
            grows = nonzero & (scale < t)
            smaller = nonzero & (scale > t)
            up = scale / t
            down = t / scale
            total = np.where(same, total + 1.0, total)
            total = np.where(grows, total * (up * up) + 1.0, total)
            total = np.where(smaller, total + down * down, total)
            scale = np.where(grows, t, scale)
    return scale * np.sqrt(total)


def rod_centres(rm: Array, p: Array, N: int) -> Array:
    """Rod centres from ``rm`` and ``p`` (Appendix A, get_r) by cumulative sums."""
    Nr = p.shape[0]
    r = np.empty_like(p)
    if Nr % 2 == 0:
        right, left = Nr // 2, Nr // 2 - 1
        r[right] = rm + N * p[right]
        r[left] = rm - N * p[left]
    else:
        right = left = (Nr - 1) // 2
        r[right] = rm
    links = p[:-1] + p[1:]  # link j joins the centres of rods j and j + 1
    r[right + 1:] = r[right] + N * np.cumsum(links[right:], axis=0)
    r[:left] = r[left] - N * np.cumsum(links[:left][::-1], axis=0)[::-1]
    return r


def rod_loads(p: Array, u: Array, omega: Array, r: Array, v: Array,
              params: RodChainParameters) -> tuple[Array, Array, Array, Array]:
    """``Fh``, ``Th``, ``Tb``, ``Tt`` of Eqs. 2.73-2.76 with the listing's angles."""
    N = params.N
    Nr = p.shape[0]
    Fh = 6.0 * N * (r @ params.kappa_hat.T - v)
    Th = -2.0 * N**3 * (omega - params.omega_inf)
    Tb = np.zeros((Nr + 1, 3))
    Tt = np.zeros((Nr + 1, 3))
    if Nr > 1:
        cos_b = dot(p[:-1], p[1:])
        bent = np.abs(1.0 - cos_b) >= GUARD
        normal = np.cross(p[:-1], p[1:])
        with np.errstate(invalid="ignore", divide="ignore"):
            normal /= octave_norm(normal)[:, None]
            theta_b = np.arccos(cos_b)
        Tb[1:Nr] = np.where(bent[:, None], -params.bending_constant * theta_b[:, None] * normal,
                            0.0)
        u_prev = u[:-1]
        w = u_prev - dot(u_prev, p[1:])[:, None] * p[1:]
        with np.errstate(invalid="ignore", divide="ignore"):
            cos_t = dot(u_prev, w) / octave_norm(w)
            theta_t = np.arccos(cos_t)
        twisted = ~(np.abs(1.0 - cos_t) < GUARD)
        Tt[1:Nr] = np.where(twisted[:, None], -params.torsion_constant * theta_t[:, None] * p[1:],
                            0.0)
    return Fh, Th, Tb, Tt


def constraint_matrix(p: Array, c0: float = 0.75) -> Array:
    """Dense ``3 (Nr - 1)`` square matrix of Appendix A, get_X (after dropping the ends).

    Row block ``j`` has ``I - c0 M(p_j)``, ``-2 I - c0 (M(p_j) + M(p_{j+1}))`` and
    ``I - c0 M(p_{j+1})`` in column blocks ``j - 1``, ``j``, ``j + 1``, with
    ``M(q) = |q|^2 I - q q^T``; the listing's ``c0`` is 0.75, the printed Eq. 2.80's 3.
    """
    Nr = p.shape[0]
    m = Nr - 1
    eye = np.eye(3)
    M = np.einsum("i,jk->ijk", np.einsum("ij,ij->i", p, p), eye) - np.einsum("ij,ik->ijk", p, p)
    full = np.zeros((3 * m, 3 * (Nr + 1)))
    for j in range(m):
        rows = slice(3 * j, 3 * j + 3)
        full[rows, 3 * j:3 * j + 3] = eye - c0 * M[j]
        full[rows, 3 * j + 3:3 * j + 6] = -2.0 * eye - c0 * (M[j] + M[j + 1])
        full[rows, 3 * j + 6:3 * j + 9] = eye - c0 * M[j + 1]
    return full[:, 3:3 * Nr]


def constraint_rhs(p: Array, omega: Array, Fh: Array, Th: Array, Tb: Array, Tt: Array,
                   params: RodChainParameters,
                   coefficients: tuple[float, float, float] | None = None) -> Array:
    """Right-hand side of Appendix A, get_X, shape ``(Nr - 1, 3)``.

    ``coefficients`` ``(c0, c1, c2)`` replace the listing's
    ``params.constraint_coefficients`` (``c0`` is the matrix's and unused here).
    """
    _, c1, c2 = params.constraint_coefficients if coefficients is None else coefficients
    torque = Th + Tb[:-1] - Tb[1:] + Tt[:-1] - Tt[1:]
    torque_x_p = np.cross(torque, p)
    centripetal = np.cross(omega, np.cross(omega, p))
    return (Fh[1:] - Fh[:-1]) - c1 * (torque_x_p[:-1] + torque_x_p[1:]) - c2 * (
        centripetal[:-1] + centripetal[1:])


def constraint_forces(p: Array, omega: Array, Fh: Array, Th: Array, Tb: Array, Tt: Array,
                      params: RodChainParameters,
                      coefficients: tuple[float, float, float] | None = None) -> Array:
    """Constraint forces at the ``Nr + 1`` joints, ends zero, by a dense solve.

    ``coefficients`` ``(c0, c1, c2)`` of Eq. 2.80 default to the listing's
    (``params.constraint_coefficients``: 0.75, 0.75 / N, 2 Re N^2 / pi); the printed
    Eq. 2.80 has (3, 1 / N, 2 Re N^2).
    """
    Nr = p.shape[0]
    X = np.zeros((Nr + 1, 3))
    if Nr > 1:
        c = params.constraint_coefficients if coefficients is None else coefficients
        rhs = constraint_rhs(p, omega, Fh, Th, Tb, Tt, params, c).reshape(-1)
        X[1:Nr] = np.linalg.solve(constraint_matrix(p, c[0]), rhs).reshape(Nr - 1, 3)
    return X


def initial_state(p0: Array, u0: Array, params: RodChainParameters) -> RodChainState:
    """A straight fibre at rest at the origin (Appendix A, initial_condition).

    ``p0`` and ``u0`` must already be unit vectors.
    """
    Nr = params.Nr
    p = np.tile(np.asarray(p0, dtype=np.float64), (Nr, 1))
    u = np.tile(np.asarray(u0, dtype=np.float64), (Nr, 1))
    omega = np.zeros((Nr, 3))
    v = np.zeros((Nr, 3))
    rm = np.zeros(3)
    r = rod_centres(rm, p, params.N)
    Fh, Th, Tb, Tt = rod_loads(p, u, omega, r, v, params)
    X = constraint_forces(p, omega, Fh, Th, Tb, Tt, params)
    return RodChainState(p, u, omega, r, v, rm, Fh, Th, Tb, Tt, X)


def step(state: RodChainState, params: RodChainParameters) -> RodChainState:
    """One explicit step in Appendix A's order (see :mod:`fibrepro.rodchain.kernels`)."""
    dt, N = params.dt, params.N
    s = state
    torque = (s.Th + s.Tb[:-1] - s.Tb[1:] + s.Tt[:-1] - s.Tt[1:]
              - N * np.cross(s.p, s.X[:-1] + s.X[1:]))
    omega = s.omega + dt * (params.angular_prefactor * torque)
    rm = s.rm + dt * s.v.sum(axis=0) / params.Nr
    p = s.p + np.cross(omega, s.p) * dt
    p /= octave_norm(p)[:, None]
    u = s.u + np.cross(omega, s.u) * dt
    u /= octave_norm(u)[:, None]
    r = rod_centres(rm, p, N)
    v = (r - s.r) / dt
    Fh, Th, Tb, Tt = rod_loads(p, u, omega, r, v, params)
    X = constraint_forces(p, omega, Fh, Th, Tb, Tt, params)
    return RodChainState(p, u, omega, r, v, rm, Fh, Th, Tb, Tt, X)


def run(p0: Array, u0: Array, params: RodChainParameters, n_steps: int) -> RodChainState:
    """``n_steps`` steps from the straight initial state; checks nothing (tests only)."""
    state = initial_state(p0, u0, params)
    for _ in range(n_steps):
        state = step(state, params)
    if not all(math.isfinite(x) for x in state.p.ravel()):
        raise FloatingPointError("numpy reference run went non-finite")
    return state
