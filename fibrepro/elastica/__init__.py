"""The linearised slender elastica in a compressional flow: an independent continuum reference.

A straight, inextensible Euler-Bernoulli fibre of length ``L`` and bending stiffness ``B``
lies along the compressional axis ``x1`` of the planar extension ``u = eps_dot (-x1, x2, 0)``.
The fluid acts on it by local (resistive-force) drag, ``zeta_par`` per length along the
fibre and ``zeta_perp`` across; its ends are free. The modules, written without reference
to the rod chain:

problem
    The base-state tension and the perturbation operator in the dimensionless form of
    :func:`~fibrepro.elastica.problem.perturbation_coefficients`, the groups ``mu`` and
    ``zeta_par / zeta_perp``, the free-free beam wavenumbers of the ``mu -> 0`` limit.
chebyshev
    The eigenproblem by Chebyshev collocation (boundary rows eliminated).
finite_difference
    The same eigenproblem by second-order finite differences with ghost points and
    Richardson extrapolation: the second, independent discretisation.
thresholds
    The values of ``mu`` at which successive bending modes become unstable.
"""

from .problem import (
    RIGID_RATES,
    ElasticaProblem,
    free_free_wavenumbers,
    tension,
)

__all__ = ["RIGID_RATES", "ElasticaProblem", "free_free_wavenumbers", "tension"]
