"""The elastica eigenproblem by Chebyshev collocation, boundary rows eliminated.

On the Chebyshev-Gauss-Lobatto points ``x_j = cos(pi j / n)`` mapped to ``s = x / 2``, the
operator of :mod:`~fibrepro.elastica.problem` is collocated with the differentiation
matrices of Trefethen (*Spectral Methods in MATLAB*, SIAM 2000, ch. 6). The four
conditions ``phi'' = phi''' = 0`` at ``s = +-1/2`` fix the values at the two outermost
points of each end in terms of the interior ones; substituting them leaves an ordinary
eigenproblem of size ``n - 3``.

Spectral accuracy, limited by rounding: the fourth-derivative matrix grows like ``n^8``,
so the rates carry an absolute rounding error of about ``1e-16 n^8 / mu``. Measured: the
leading rates agree to 1e-8 between ``n = 32`` and ``n = 48`` for ``mu`` from 10 to 1e4,
and at ``n = 64`` spurious rates of size 1e9 appear. ``n`` is therefore limited to
:data:`MAX_N`.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .problem import ElasticaProblem, parity_block, sort_rates

#: default number of Chebyshev intervals
DEFAULT_N = 48
#: largest accepted ``n``: beyond it rounding in the ``n^8``-sized fourth derivative spoils
#: the spectrum (module docstring)
MAX_N = 56
#: the Chebyshev indices of the eliminated values, two at each end, for ``n`` intervals
EDGE = (0, 1, -2, -1)


def differentiation_matrix(n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Chebyshev points ``x`` (descending, ``n + 1`` of them) and the first-derivative matrix.

    Trefethen's ``cheb``; the diagonal by the negative-sum trick, so that constants are
    differentiated to zero exactly.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 8 <= n <= MAX_N:
        raise ValueError(f"n (Chebyshev intervals) must be an integer in [8, {MAX_N}], "
                         f"got {n!r}")
    j = np.arange(n + 1)
    x = np.cos(np.pi * j / n)
    c = np.where((j == 0) | (j == n), 2.0, 1.0) * (-1.0) ** j
    dx = x[:, None] - x[None, :]
    D = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    D -= np.diag(D.sum(axis=1))
    return x, D


def operator(problem: ElasticaProblem, n: int = DEFAULT_N
             ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The reduced operator, the interior points and the boundary map.

    Returns ``(A, s, E)``: ``A`` of shape ``(n - 3, n - 3)`` acts on the values at the
    interior points ``s = x[2:n-1] / 2`` (descending), and ``E @ phi_interior`` gives the
    eliminated values at ``x[[0, 1, n-1, n]]``.
    """
    x, Dx = differentiation_matrix(n)
    s = 0.5 * x
    D1 = 2.0 * Dx  # d/ds = 2 d/dx
    D2 = D1 @ D1
    D3 = D2 @ D1
    D4 = D2 @ D2
    c0, c1, c2, c4 = problem.coefficients(s)
    L = np.diag(c0) + c1[:, None] * D1 + c2[:, None] * D2 + c4[:, None] * D4
    edge = np.array([0, 1, n - 1, n])
    interior = np.arange(2, n - 1)
    C = np.vstack([D2[0], D3[0], D2[n], D3[n]])  # phi'' = phi''' = 0 at both ends
    E = -np.linalg.solve(C[:, edge], C[:, interior])
    A = L[np.ix_(interior, interior)] + L[np.ix_(interior, edge)] @ E
    return A, s[interior], E


def eigenvalues(problem: ElasticaProblem, n: int = DEFAULT_N, parity: str | None = None
                ) -> NDArray[np.complex128]:
    """Growth rates ``sigma`` (units of ``eps_dot``), largest real part first.

    ``parity`` ``"even"`` or ``"odd"`` keeps the modes of that parity only (the interior
    points are symmetric about ``s = 0``); None, all.
    """
    A, _, _ = operator(problem, n)
    if parity is not None:
        A = parity_block(A, parity)
    import scipy.linalg  # not at the top: the Snakefile imports this

    return sort_rates(scipy.linalg.eigvals(A))


def modes(problem: ElasticaProblem, n: int = DEFAULT_N
          ) -> tuple[NDArray[np.complex128], NDArray[np.float64], NDArray[np.complex128]]:
    """Growth rates, all ``n + 1`` points ``s`` (ascending) and mode shapes ``phi[k, j]``.

    Ordered as :func:`eigenvalues`; each shape is scaled to unit maximum modulus, real
    and positive where that maximum is.
    """
    import scipy.linalg  # not at the top: the Snakefile imports this

    A, _, E = operator(problem, n)
    sigma, vectors = scipy.linalg.eig(A)
    order = np.argsort(-sigma.real, kind="stable")
    full = np.empty((n + 1, vectors.shape[1]), dtype=np.complex128)
    full[2:n - 1] = vectors
    full[[0, 1, n - 1, n]] = E @ vectors
    phi = full[::-1, order].T
    peak = phi[np.arange(phi.shape[0]), np.argmax(np.abs(phi), axis=1)]
    x, _ = differentiation_matrix(n)
    return sigma[order], 0.5 * x[::-1], phi / peak[:, None]
