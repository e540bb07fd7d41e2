"""The rod-chain model of a flexible fibre in a linear flow (thesis Sec. 2.3.4, Appendix A).

A fibre is a chain of ``Nr`` rigid rods of ``N`` beads each, joined by constraint forces
and by bending and twisting torques (Eqs. 2.69-2.85, after Wang et al. 2006).

Modules
-------
parameters
    :class:`RodChainParameters` and the dimensionless constants they imply.
kernels
    Numba kernels of the variants "thesis" (Appendix A as printed) and "corrected"
    (signed twist by parallel transport, centre of mass driven by the hydrodynamic force,
    ``atan2`` angles), the block-tridiagonal constraint solve and the many-fibre kernel.
reference_numpy
    A plain numpy step of the thesis variant, for cross-checks and benchmarks.
simulate
    :func:`simulate` and :func:`simulate_ensemble`: input checks, stability guard,
    saved frames as an xarray Dataset.
ode
    The corrected variant as a first-order ODE (rod directions, angular velocities, twist
    angles, centre of mass), exact kinematic rod velocities, its Jacobian.
solver
    :func:`solve` and :func:`solve_many`, the one entry point: an :class:`Integrator`
    (the explicit scheme or an ODE integrator) to frames and an ``IntegrationStats``.
lockstep
    The thesis variant's many-fibre kernel: fibres in SIMD lanes, bit-identical to
    :mod:`.kernels`.
integrators
    :func:`~fibrepro.rodchain.integrators.integrate`: RK4, DOPRI5, Radau IIA (numba, with
    a structured linear solve) and scipy's Radau/BDF/LSODA on that ODE, with work counts;
    one module per method.
frames
    ODE states turned into :func:`simulate`'s frames (rod centres, body vectors).
rigid_limit
    The straight chain's Jeffery shape factor and period.

The unit end-to-end vector (Fig. 2.6) is :func:`fibrepro.shapes.end_to_end`, re-exported.
"""

from fibrepro.shapes import end_to_end

from .parameters import RodChainParameters
from .simulate import (
    RodChainUnstable,
    initial_vectors,
    save_steps,
    simulate,
    simulate_ensemble,
    symmetric_body_vector,
)
from .solver import Integrator, solve, solve_many

__all__ = [
    "Integrator",
    "RodChainParameters",
    "RodChainUnstable",
    "end_to_end",
    "initial_vectors",
    "save_steps",
    "simulate",
    "simulate_ensemble",
    "solve",
    "solve_many",
    "symmetric_body_vector",
]
