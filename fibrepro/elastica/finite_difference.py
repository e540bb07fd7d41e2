"""The elastica eigenproblem by finite differences: the second, independent discretisation.

A uniform grid ``s_j = -1/2 + j h`` (``j = 0..n``, ``h = 1 / n``), second-order central
differences for ``phi'``, ``phi''`` and ``phi''''`` at every node, and two ghost nodes
beyond each end fixed by the central-difference forms of the free-end conditions:
``phi'' = 0`` gives ``phi_{-1} = 2 phi_0 - phi_1`` and ``phi''' = 0`` gives
``phi_{-2} = phi_2 - 4 phi_1 + 4 phi_0`` (mirrored at ``s = 1/2``). Linear functions
are reproduced exactly, so the rigid rates 1 and 2 are exact on every grid. The other
eigenvalues converge at second order in ``h``; :func:`eigenvalues` combines the grids
``n`` and ``2 n`` by Richardson extrapolation, ``(4 sigma_{2n} - sigma_n) / 3``, pairing
the eigenvalues of the two grids by nearest value.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .problem import ElasticaProblem, parity_block, sort_rates

#: default number of intervals of the coarser grid
DEFAULT_N = 300

#: central-difference weights on the nodes ``j-2 .. j+2`` (times ``h^-order``)
_STENCILS = {
    1: np.array([0.0, -0.5, 0.0, 0.5, 0.0]),
    2: np.array([0.0, 1.0, -2.0, 1.0, 0.0]),
    4: np.array([1.0, -4.0, 6.0, -4.0, 1.0]),
}


def ghost_map(m: int) -> NDArray[np.float64]:
    """``G`` with ``(phi_{-2}, ..., phi_{m+1}) = G @ (phi_0, ..., phi_{m-1})`` (free ends)."""
    G = np.zeros((m + 4, m))
    G[2:m + 2] = np.eye(m)
    G[1, :2] = (2.0, -1.0)                      # phi_{-1}
    G[0, :3] = (4.0, -4.0, 1.0)                 # phi_{-2}
    G[m + 2, m - 2:] = (-1.0, 2.0)              # phi_{m}
    G[m + 3, m - 3:] = (1.0, -4.0, 4.0)         # phi_{m+1}
    return G


def operator(problem: ElasticaProblem, n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The ``(n + 1, n + 1)`` difference operator and the grid ``s`` (ghosts eliminated)."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 8:
        raise ValueError(f"n (grid intervals) must be an integer >= 8, got {n!r}")
    h = 1.0 / n
    m = n + 1
    s = -0.5 + h * np.arange(m)
    G = ghost_map(m)
    c0, c1, c2, c4 = problem.coefficients(s)
    rows = np.arange(m)
    L = np.diag(c0)
    for order, coefficient in ((1, c1), (2, c2), (4, c4)):
        W = np.zeros((m, m + 4))
        for offset, weight in enumerate(_STENCILS[order]):
            W[rows, rows + offset] = weight / h**order
        L = L + coefficient[:, None] * (W @ G)
    return L, s


def eigenvalues_on_grid(problem: ElasticaProblem, n: int, parity: str | None = None
                        ) -> NDArray[np.complex128]:
    """Growth rates on the grid of ``n`` intervals, largest real part first (second order)."""
    L, _ = operator(problem, n)
    if parity is not None:
        L = parity_block(L, parity)
    import scipy.linalg  # not at the top: the Snakefile imports this

    return sort_rates(scipy.linalg.eigvals(L))


def eigenvalues(problem: ElasticaProblem, n: int = DEFAULT_N, count: int = 12,
                parity: str | None = None) -> NDArray[np.complex128]:
    """The ``count`` rates of largest real part, Richardson-extrapolated from ``n`` and ``2 n``."""
    coarse = eigenvalues_on_grid(problem, n, parity)[:count]
    fine = eigenvalues_on_grid(problem, 2 * n, parity)
    paired = np.array([fine[np.argmin(np.abs(fine - z))] for z in coarse])
    return sort_rates((4.0 * paired - coarse) / 3.0)
