"""Dense and structured linear algebra of the Radau integrator, allocation-free (numba).

LU factorisation in place: LAPACK's getrf through numba's own binding (the one behind
``np.linalg.inv``; resolved by symbol, so the callers stay cacheable), or a plain numba
loop where that internal binding is missing. Either way a C-ordered matrix ``A`` is
factored as LAPACK sees it, i.e. its transpose: ``A^T = P L U``, with ``U^T`` in the lower
triangle of ``A`` (diagonal included) and ``L^T`` (unit diagonal) above it. On top of it,
:func:`structured_factor` and :func:`structured_solve` solve ``(sigma I - J) z = r`` by the
block structure of the rod-chain Jacobian.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..linalg3 import inv3

try:
    from numba.np.linalg import _LAPACK, F_INT_nptype, ensure_lapack, get_blas_kind
except ImportError:  # pragma: no cover - other numba versions
    _LAPACK = None
    F_INT_nptype = np.int64


@njit(cache=True)
def getrf_loop(a: np.ndarray, ipiv: np.ndarray) -> int:
    """getrf of ``M = a^T`` by partial pivoting, in LAPACK's layout (fallback, ``O(n^3)``)."""
    n = a.shape[0]
    for k in range(n):
        # pivot: largest |M[i, k]| = |a[k, i]| for i >= k
        piv = k
        big = abs(a[k, k])
        for i in range(k + 1, n):
            if abs(a[k, i]) > big:
                big = abs(a[k, i])
                piv = i
        ipiv[k] = piv + 1
        if big == 0.0:
            return k + 1
        if piv != k:  # swap rows k and piv of M = columns of a
            for j in range(n):
                tmp = a[j, k]
                a[j, k] = a[j, piv]
                a[j, piv] = tmp
        inv = 1.0 / a[k, k]
        for i in range(k + 1, n):
            a[k, i] *= inv  # L[i, k] = M[i, k] / M[k, k]
        for j in range(k + 1, n):
            mkj = a[j, k]
            if mkj != 0.0:
                for i in range(k + 1, n):
                    a[j, i] -= a[k, i] * mkj
    return 0


if _LAPACK is not None:
    from numba.extending import overload

    def getrf(a: np.ndarray, ipiv: np.ndarray) -> int:
        """LU factorisation in place (LAPACK getrf of ``a^T``); returns LAPACK's info."""
        return getrf_loop(a, ipiv)

    @overload(getrf)
    def _getrf_overload(a, ipiv):
        ensure_lapack()
        xxgetrf = _LAPACK().numba_xxgetrf(a.dtype)
        kind = ord(get_blas_kind(a.dtype, "getrf"))

        def impl(a, ipiv):
            n = a.shape[0]
            return xxgetrf(kind, n, n, a.ctypes, n, ipiv.ctypes)

        return impl
else:  # pragma: no cover
    getrf = getrf_loop


@njit(cache=True)
def lu_solve(a: np.ndarray, ipiv: np.ndarray, b: np.ndarray, offset: int) -> None:
    """Solve ``A x = b[offset:offset + n]`` in place with the factors of :func:`getrf`.

    ``A^T = P L U`` gives ``A = U^T L^T P^T``: forward substitution with ``U^T`` (the lower
    triangle of ``a``), back substitution with ``L^T`` (its strict upper triangle, unit
    diagonal), then ``x = P u`` (the interchanges in reverse order). ``O(n^2)``.
    """
    n = a.shape[0]
    for i in range(n):
        acc = b[offset + i]
        for j in range(i):
            acc -= a[i, j] * b[offset + j]
        b[offset + i] = acc / a[i, i]
    for i in range(n - 1, -1, -1):
        acc = b[offset + i]
        for j in range(i + 1, n):
            acc -= a[i, j] * b[offset + j]
        b[offset + i] = acc
    for i in range(n - 1, -1, -1):
        k = ipiv[i] - 1
        if k != i:
            tmp = b[offset + i]
            b[offset + i] = b[offset + k]
            b[offset + k] = tmp


@njit(cache=True, inline="always")
def _blocks(n: int) -> tuple[int, int, int, int]:
    """``Nr`` and the offsets of the omega, twist and centre-of-mass blocks of a state of
    size ``n = 7 Nr + 5`` (:class:`~fibrepro.rodchain.ode.Layout`)."""
    Nr = (n - 5) // 7
    return Nr, 3 * Nr, 6 * Nr, 7 * Nr - 1


def factor_arrays(Nr: int, dtype: type = np.float64) -> tuple[np.ndarray, ...]:
    """Arrays of one structured factorisation (:func:`structured_factor`) for ``Nr`` rods:
    ``(Dinv, Gp, Gth, S, piv, Ccm, piv_cm)``."""
    m = 3 * Nr
    return (np.empty((Nr, 3, 3), dtype), np.empty((Nr, 3, 3), dtype),
            np.empty((max(Nr - 1, 1), 2, 3), dtype), np.empty((m, m), dtype),
            np.empty(m, F_INT_nptype), np.empty((6, 6), dtype), np.empty(6, F_INT_nptype))


@njit(cache=True)
def structured_factor(J: np.ndarray, sigma, Dinv: np.ndarray, Gp: np.ndarray,
                      Gth: np.ndarray, S: np.ndarray, piv: np.ndarray, Ccm: np.ndarray,
                      piv_cm: np.ndarray) -> int:
    """Factor ``M = sigma I - J`` (``sigma`` real or complex) by its block structure.

    ``J`` has the pattern of :func:`.ode.jacobian_sparsity`. With ``D_i = (sigma I -
    [omega_i]_x)^{-1}`` (3x3), the ``p`` rows give ``z_p_i = D_i (r_p_i + J_pw_i z_w_i)``
    and the twist rows ``z_th = (r_th + J_thp z_p + J_thw z_w) / sigma``, both local in
    the rods; substituted into the ``omega`` rows they leave the Schur complement
    ``S = sigma I - J_ww - J_wp G_p - J_wth G_th`` (``3 Nr`` square, dense), which is
    LU-factored in place (:func:`getrf`). The centre of mass is a separate 6x6 block
    (the shape drives it, as :func:`structured_solve` accounts). Under slender-body drag
    the ``omega`` rows also depend on the centre's slip once the chain is bent
    (:func:`.ode.jacobian_sparsity`); that coupling is left out of this Newton matrix,
    which changes how fast Newton's iteration converges, not what it converges to.
    Outputs (arrays of :func:`factor_arrays`, of ``sigma``'s type): ``Dinv``,
    ``Gp = D J_pw``, ``Gth`` (coefficients of ``z_w`` of rods ``i - 1`` and ``i`` in
    ``z_th_i``), the factors of ``S`` and of the centre-of-mass block with their pivots.
    Cost: ``(3 Nr)^3 / 3`` multiply-adds, against ``(7 Nr)^3 / 3`` for a dense
    factorisation of ``M``. Returns LAPACK's info (0: success).
    """
    Nr, w_off, th_off, cm_off = _blocks(J.shape[0])
    m = w_off
    for i in range(Nr):
        b = 3 * i
        inv3(sigma - J[b, b], -J[b, b + 1], -J[b, b + 2],
             -J[b + 1, b], sigma - J[b + 1, b + 1], -J[b + 1, b + 2],
             -J[b + 2, b], -J[b + 2, b + 1], sigma - J[b + 2, b + 2], Dinv[i])
        for r in range(3):
            for s in range(3):
                acc = 0.0 * sigma
                for k in range(3):
                    acc += Dinv[i, r, k] * J[b + k, w_off + b + s]
                Gp[i, r, s] = acc
    for i in range(1, Nr):
        row = th_off + i - 1
        for side in range(2):
            rod = i - 1 + side
            b = 3 * rod
            for s in range(3):
                acc = J[row, w_off + b + s] + 0.0 * sigma
                for k in range(3):
                    acc += J[row, b + k] * Gp[rod, k, s]
                Gth[i - 1, side, s] = acc / sigma
    # Schur complement on the angular velocities
    for r in range(m):
        for s in range(m):
            S[r, s] = -J[w_off + r, w_off + s] + 0.0 * sigma
        S[r, r] += sigma
    for r in range(m):
        jr = w_off + r
        for rod in range(Nr):
            b = 3 * rod
            j0, j1, j2 = J[jr, b], J[jr, b + 1], J[jr, b + 2]
            for s in range(3):
                S[r, b + s] -= j0 * Gp[rod, 0, s] + j1 * Gp[rod, 1, s] + j2 * Gp[rod, 2, s]
        for i in range(1, Nr):
            jt = J[jr, th_off + i - 1]
            for side in range(2):
                b = 3 * (i - 1 + side)
                for s in range(3):
                    S[r, b + s] -= jt * Gth[i - 1, side, s]
    info = getrf(S, piv)
    for r in range(6):
        for s in range(6):
            Ccm[r, s] = -J[cm_off + r, cm_off + s] + 0.0 * sigma
        Ccm[r, r] += sigma
    info_cm = getrf(Ccm, piv_cm)
    return info if info != 0 else info_cm


@njit(cache=True)
def structured_solve(J: np.ndarray, sigma, Dinv: np.ndarray, Gp: np.ndarray,
                     Gth: np.ndarray, S: np.ndarray, piv: np.ndarray, Ccm: np.ndarray,
                     piv_cm: np.ndarray, r: np.ndarray, z: np.ndarray) -> None:
    """Solve ``(sigma I - J) z = r`` with the factors of :func:`structured_factor`.

    ``z`` and ``r`` are of ``sigma``'s type; ``O(Nr^2)`` operations (the products with
    the dense ``omega`` rows and the triangular solves with the factors of ``S``).
    """
    Nr, w_off, th_off, cm_off = _blocks(J.shape[0])
    m = w_off
    # g_p = D r_p and g_th, kept in z's p and theta slots
    for i in range(Nr):
        b = 3 * i
        r0, r1, r2 = r[b], r[b + 1], r[b + 2]
        for k in range(3):
            z[b + k] = Dinv[i, k, 0] * r0 + Dinv[i, k, 1] * r1 + Dinv[i, k, 2] * r2
    for i in range(1, Nr):
        row = th_off + i - 1
        acc = r[row]
        for side in range(2):
            b = 3 * (i - 1 + side)
            for k in range(3):
                acc += J[row, b + k] * z[b + k]
        z[row] = acc / sigma
    # reduced right-hand side r_w + J_wp g_p + J_wth g_th, then S z_w = it
    for q in range(m):
        jr = w_off + q
        acc = r[jr]
        for j in range(w_off):
            acc += J[jr, j] * z[j]
        for j in range(th_off, cm_off):
            acc += J[jr, j] * z[j]
        z[jr] = acc
    lu_solve(S, piv, z, w_off)
    # back out p and theta
    for i in range(Nr):
        b = 3 * i
        w0, w1, w2 = z[w_off + b], z[w_off + b + 1], z[w_off + b + 2]
        for k in range(3):
            z[b + k] += Gp[i, k, 0] * w0 + Gp[i, k, 1] * w1 + Gp[i, k, 2] * w2
    for i in range(1, Nr):
        row = th_off + i - 1
        acc = z[row]
        for side in range(2):
            b = w_off + 3 * (i - 1 + side)
            for k in range(3):
                acc += Gth[i - 1, side, k] * z[b + k]
        z[row] = acc
    # the centre of mass, driven by the shape where the drag depends on it (slender-body
    # drag; with the bead drag those entries of J are zero)
    for q in range(6):
        acc = r[cm_off + q]
        for j in range(cm_off):
            acc += J[cm_off + q, j] * z[j]
        z[cm_off + q] = acc
    lu_solve(Ccm, piv_cm, z, cm_off)
