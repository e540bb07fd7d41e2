"""The rod chain in planar extension from a seeded bent start: the bending mode's growth rate.

A straight chain lies along the compressional axis x1 of ``v = eps_dot (-x1, x2, 0)``
(:func:`fibrepro.flow.planar_extension_gradient`, ``eps_dot = 1`` flow unit), its joints
displaced along x2 by ``amplitude * phi(s)`` with ``phi`` a mode shape of the continuum
(:func:`seed_shape`; ``s`` in ``[-1/2, 1/2]``, displacements in units of ``L``). Rod ``i``
points from joint ``i`` to joint ``i + 1``; every rod's body vector is ``e3``, normal to
the plane of bending.

The measured quantity (:func:`bending_amplitude`): the joints' x2 displacements
``y_j = (1 / Nr) sum_{i < j} p_{i,2}`` (units of ``L``) at ``s_j = j / Nr - 1/2``, less
their least-squares line ``a + b s`` (the rigid translation and rotation, which in this
flow grow at rates 1 and about 2 and would otherwise swamp a slower bending mode),
projected on the seeded shape less its own line. Its logarithm is fitted by least
squares against time over the last two thirds of the run (:func:`fit_rate`): the slope
is the growth rate, with the fit's standard error.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from fibrepro.elastica import chebyshev
from fibrepro.elastica.problem import RIGID_RATES, ElasticaProblem
from fibrepro.rodchain import kernels, ode
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.rodchain.simulate import RodChainUnstable, initialise, save_steps

if TYPE_CHECKING:
    from scipy.interpolate import BarycentricInterpolator

#: the body vector of every rod: normal to the plane of bending
BODY_VECTOR = np.array([0.0, 0.0, 1.0])


def lobatto_weights(n: int) -> NDArray[np.float64]:
    """Barycentric weights of ``n`` Chebyshev-Gauss-Lobatto points: ``(-1)^j``, halved at
    both ends (Berrut & Trefethen 2004, SIAM Rev. 46, 501, Sec. 5; any common factor cancels).

    Given explicitly because scipy's ``BarycentricInterpolator`` otherwise computes them
    after a random permutation of the points, which changes the interpolant's last bits
    from one process to the next.
    """
    w = (-1.0) ** np.arange(n)
    w[[0, -1]] *= 0.5
    return w


def seed_shape(problem: ElasticaProblem, parity: str = "even"
               ) -> tuple[complex, BarycentricInterpolator]:
    """The continuum's fastest bending mode of ``parity``: its rate and its shape ``phi(s)``.

    The mode of largest real rate among those of that parity that are not the rigid
    motion (rates 1 even, 2 odd); the shape (real part, unit maximum) as an interpolant
    through the Chebyshev points.
    """
    from scipy.interpolate import (
        BarycentricInterpolator,  # not at the top: the Snakefile imports this
    )

    sigma, s, phi = chebyshev.modes(problem)
    mirror = phi[:, ::-1]
    sign = 1.0 if parity == "even" else -1.0
    rigid = RIGID_RATES[0] if parity == "even" else RIGID_RATES[1]
    for k in range(sigma.size):
        of_parity = np.max(np.abs(phi[k] - sign * mirror[k])) < 1e-6
        if of_parity and abs(sigma[k] - rigid) > 1e-6:
            return complex(sigma[k]), BarycentricInterpolator(s, phi[k].real,
                                                              wi=lobatto_weights(s.size))
    raise ValueError(f"no bending mode of parity {parity!r} found")


def seeded_directions(Nr: int, phi: BarycentricInterpolator, amplitude: float
                      ) -> NDArray[np.float64]:
    """Unit rod directions ``(Nr, 3)`` through joints at ``(s_j, amplitude phi(s_j), 0)``."""
    s = np.linspace(-0.5, 0.5, Nr + 1)
    y = amplitude * phi(s)
    d = np.stack([np.diff(s), np.diff(y), np.zeros(Nr)], axis=1)
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def joint_displacements(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """x2 displacements of the ``Nr + 1`` joints in units of ``L``, shape ``(..., Nr + 1)``."""
    p2 = np.asarray(p)[..., 1]
    Nr = p2.shape[-1]
    zero = np.zeros((*p2.shape[:-1], 1))
    return np.concatenate([zero, np.cumsum(p2, axis=-1)], axis=-1) / Nr


def _without_line(y: NDArray[np.float64]) -> NDArray[np.float64]:
    n = y.shape[-1]
    s = np.linspace(-0.5, 0.5, n)
    A = np.stack([np.ones(n), s], axis=1)
    coef, *_ = np.linalg.lstsq(A, np.moveaxis(y, -1, 0).reshape(n, -1), rcond=None)
    line = (A @ coef).reshape(n, *y.shape[:-1])
    return y - np.moveaxis(line, 0, -1)


def bending_shape(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """Joint x2 displacements of the frames ``p`` ``(..., Nr, 3)`` less their least-squares line.

    Linear in the x2 components, so it applies to a perturbation of the directions too.
    """
    return _without_line(joint_displacements(p))


def bending_amplitude(p: NDArray[np.float64], seeded: NDArray[np.float64]
                      ) -> NDArray[np.float64]:
    """Amplitude of the seeded bending shape in the frames ``p`` ``(time, Nr, 3)``.

    ``seeded``: the rod directions of the start; the result is 1 at a frame equal to it
    (module docstring).
    """
    shape = bending_shape(seeded)
    return bending_shape(p) @ shape / (shape @ shape)


def fit_rate(t: NDArray[np.float64], amplitude: NDArray[np.float64],
             start_fraction: float = 1.0 / 3.0) -> tuple[float, float]:
    """Slope of ``log |amplitude|`` against ``t`` after ``start_fraction`` of the run, and its
    standard error (ordinary least squares)."""
    keep = t >= t[0] + start_fraction * (t[-1] - t[0])
    x, y = t[keep], np.log(np.abs(amplitude[keep]))
    if x.size < 4 or not np.all(np.isfinite(y)):
        return float("nan"), float("nan")
    X = np.stack([np.ones_like(x), x], axis=1)
    coef, residual, *_ = np.linalg.lstsq(X, y, rcond=None)
    dof = x.size - 2
    s2 = float(residual[0]) / dof if residual.size else 0.0
    cov = s2 * np.linalg.inv(X.T @ X)
    return float(coef[1]), float(np.sqrt(cov[1, 1]))


def run_corrected(params: RodChainParameters, directions: NDArray[np.float64],
                  t_eval: NDArray[np.float64], rtol: float, atol: float
                  ) -> NDArray[np.float64]:
    """Rod directions ``(time, Nr, 3)`` of the corrected chain from ``directions`` at rest
    (Radau IIA on the ODE of :mod:`fibrepro.rodchain.ode`)."""
    layout = ode.Layout(params.Nr)
    y0 = layout.pack(directions, np.zeros((params.Nr, 3)), np.zeros(params.Nr - 1),
                     np.zeros(3), np.zeros(3))
    states, _ = integrate(params, directions[0], "radau", t_eval=t_eval, rtol=rtol,
                          atol=atol, y0=y0)
    return layout.unpack(states)["p"]


def run_thesis(params: RodChainParameters, directions: NDArray[np.float64],
               fixes: frozenset[str] = frozenset(),
               body_vector: NDArray[np.float64] = BODY_VECTOR
               ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Times and rod directions ``(time, Nr, 3)`` of the thesis variant's explicit scheme.

    Started as :func:`fibrepro.rodchain.kernels.initialise` starts a straight fibre, with
    the rods then turned to ``directions`` and the centres, loads and constraint forces of
    that bent state recomputed (the listing's ``get_r``, loads and ``get_X``). ``fixes``:
    ``frozenset()`` (the listing) or ``{"angles"}`` (its ``atan2`` angles without guards,
    an ablation); the others change the centre or twist and are refused.
    ``body_vector``: every rod's body vector, normal to the plane of bending.
    """
    if not fixes <= {"angles"}:
        raise ValueError(f"fixes must be empty or {{'angles'}}, got {sorted(fixes)}")
    arrays, c = initialise(params, directions[0], body_vector, fixes=fixes)
    arrays.p[:] = directions
    arrays.u[:] = body_vector
    N = c[kernels.N_BEADS]
    kernels.rod_centres(arrays.rm, arrays.p, N, arrays.r)
    loads = (arrays.Fh, arrays.Th, arrays.Tb, arrays.Tt)
    kernels.rod_loads_variant((arrays.p, arrays.u, arrays.omega, arrays.r, arrays.v),
                              params.kappa_hat, params.omega_inf, N, c[kernels.K_BEND],
                              c[kernels.K_TWIST], False, "angles" in fixes, loads)
    kernels.constraint_forces(arrays.p, arrays.omega, loads, N, c[kernels.RE], arrays.X,
                              arrays.work)
    steps = save_steps(params)
    n = steps.size
    out = (np.empty((n, params.Nr, 3)), np.empty((n, params.Nr, 3)),
           np.empty((n, params.Nr, 3)), np.empty((n, 3)))
    failed = kernels.run(arrays.state, params.kappa_hat, params.omega_inf, c, 1,
                         params.n_steps, steps, out, arrays.r_old, arrays.work)
    p_out = out[0]
    if failed >= 0 or not np.all(np.isfinite(p_out)):
        raise RodChainUnstable(max(failed, 0) * params.dt, params.dt, int(failed), 1e3)
    return steps * params.dt, p_out


def linear_eigenpairs(params: RodChainParameters
                      ) -> tuple[NDArray[np.complex128], NDArray[np.complex128]]:
    """Eigenvalues and eigenvectors of the corrected chain's Jacobian at the straight state.

    The chain's own linear stability, inertia included:
    :func:`fibrepro.rodchain.ode.jacobian` at rest with every rod along ``e1``; largest
    real part first, eigenvectors as columns in the layout of :class:`~.ode.Layout`.
    """
    layout = ode.Layout(params.Nr)
    y = layout.pack(np.tile([1.0, 0.0, 0.0], (params.Nr, 1)), np.zeros((params.Nr, 3)),
                    np.zeros(params.Nr - 1), np.zeros(3), np.zeros(3))
    c = ode.ode_constants(params)
    ws = ode.workspace(params.Nr)
    f0 = np.empty(layout.size)
    ode.rhs(y, params.kappa_hat, params.omega_inf, c, ws, f0)
    J = np.empty((layout.size, layout.size))
    ode.jacobian(y, f0, params.kappa_hat, params.omega_inf, c, ws, J, np.empty(layout.size),
                 np.empty(layout.size))
    sigma, vectors = np.linalg.eig(J)
    order = np.argsort(-sigma.real, kind="stable")
    return sigma[order], vectors[:, order]
