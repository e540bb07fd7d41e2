"""The ``omega`` rows of the corrected rod chain's Jacobian, analytic.

The angular accelerations of :func:`fibrepro.rodchain.ode.rhs` (Eq. 2.78 with the
constraint forces of Eq. 2.80) are, rod by rod,
``omega_i' = alpha [T_i - N p_i x Y_i]`` with ``T_i = Th_i + Tb_i - Tb_{i+1} + Tt_i -
Tt_{i+1}`` and ``Y_i = X_i + X_{i+1}`` (the forces at the rod's two joints). The joint
forces solve the block-tridiagonal system of :func:`~.kernels.constraint_system`, whose
row ``j`` (the joint between rods ``j`` and ``j + 1``) reads, with
``K_i = |p_i|^2 I - p_i p_i^T``,

    ``(X_j - 2 X_{j+1} + X_{j+2}) - 0.75 (K_j Y_j + K_{j+1} Y_{j+1}) = beta_j + beta_{j+1}``,
    ``beta_i = 6 N^2 (kappa p_i - q_i) - (0.75 / N) T_i x p_i
    - (2 Re N^2 / pi) omega_i x (omega_i x p_i)``,

because under the bead drag (Eq. 2.73) the difference of two neighbours' forces involves
only the differences of their centres and velocities, ``N (p_j + p_{j+1})`` and
``N (q_j + q_{j+1})`` (Eqs. 2.83-2.84), ``q_i = omega_i x p_i``. Differentiating,
``A dX = g`` with ``g_j = h_j + h_{j+1}``, ``h_i = d beta_i + 0.75 dK_i Y_i``: a
perturbation of one rod's ``p`` or ``omega``, or of one twist angle, changes ``h`` on at
most three neighbouring rods, and ``dX`` follows from one block forward and back sweep
with the factors of ``A`` (computed once per Jacobian). Then
``d omega_i' = alpha [dT_i - N (dp_i x Y_i + p_i x dY_i)]``.

The local derivatives: ``dq = d omega x p + omega x dp``; ``dTh_i = -2 N^3 d omega_i``
(Eq. 2.74); ``dTt_k = -k_t (d theta_k p_k + theta_k dp_k)`` (Eq. 2.76);
``dK Y = 2 (p . dp) Y - dp (p . Y) - p (dp . Y)``; and for the bending torque (Eq. 2.75,
:func:`~.kernels.bending_torques_atan2`) ``Tb = -k_b phi n`` with ``n = a x b``,
``c = a . b``, ``s = |n|``, ``phi = atan2(s, c) / s``:
``dTb = -k_b [(phi_u 2 n . dn + phi_c dc) n + phi dn]``, ``phi_c = -1 / (s^2 + c^2)``,
``phi_u = d phi / d(s^2) = (s c / (s^2 + c^2) - atan2(s, c)) / (2 s^3)``, which for
``t = s / c`` small is evaluated by its series ``(-2/3 + 4 t^2/5 - 6 t^4/7 + 8 t^6/9) /
(2 c^3)`` (the closed form cancels there).

Under slender-body drag (:mod:`fibrepro.rodchain.drag`) a rod's force depends on its
absolute slip ``w_i = kappa r_i - v_i``, and ``r_i = x_cm + N sum_n c_in p_n``,
``v_i = v_cm + N sum_n c_in q_n`` (the chain map, :func:`~.kernels.centre_of_mass_chain`),
so every rod's force moves with every column: ``dFh_i = F_perp dw_i + (F_par - F_perp)
((dp_i . w_i + p_i . dw_i) p_i + (p_i . w_i) dp_i)`` enters ``g_j`` as
``dFh_{j+1} - dFh_j`` (not through ``beta``), its mean gives the ``v_cm`` rows, and the
torque's derivative replaces ``-2 N^3 d omega_i``.

These are the exact derivatives of the right-hand side as the code computes it (the
``p_i`` need not be unit vectors). Cost: ``O(Nr)`` per column, about a tenth of a
right-hand side, against one right-hand side per column for forward differences.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import kernels
from .linalg3 import inv3

#: below this ``s / c``, ``phi_u`` by its series (truncation ``(10/11) t^8 < 1e-16``)
_SERIES_T = 1e-2


@njit(cache=True)
def _phi_u(s: float, c: float) -> float:
    """``d phi / d(s^2)`` of ``phi = atan2(s, c) / s`` (module docstring)."""
    if c > 0.0 and s < _SERIES_T * c:
        t2 = (s / c) ** 2
        return (-2.0 / 3.0 + t2 * (0.8 + t2 * (-6.0 / 7.0 + t2 * (8.0 / 9.0)))) / (2.0 * c**3)
    if s == 0.0:
        return 0.0
    return (s * c / (s * s + c * c) - math.atan2(s, c)) / (2.0 * s**3)


@njit(cache=True)
def _bend_base(p: np.ndarray, bend: np.ndarray) -> None:
    """Per joint ``k``: ``bend[k] = (phi, phi_u, phi_c)`` of the bending torque at the
    state (module docstring), ``bend[0]`` unused."""
    for k in range(1, p.shape[0]):
        c = 0.0
        s2 = 0.0
        for r in range(3):
            c += p[k - 1, r] * p[k, r]
            u, v = (r + 1) % 3, (r + 2) % 3
            n_r = p[k - 1, u] * p[k, v] - p[k - 1, v] * p[k, u]
            s2 += n_r * n_r
        s = math.sqrt(s2)
        bend[k, 0] = math.atan2(s, c) / s if s > 0.0 else 1.0
        bend[k, 1] = _phi_u(s, c)
        bend[k, 2] = -1.0 / (s * s + c * c)


@njit(cache=True, inline="always")
def _bend_tangent(p: np.ndarray, dp: np.ndarray, k: int, k_b: float, bend: np.ndarray,
                  out: np.ndarray) -> None:
    """``out[k] = dTb_k`` of joint ``k`` (rods ``k - 1``, ``k``) for the rod change ``dp``,
    ``bend`` of :func:`_bend_base`."""
    a0, a1, a2 = p[k - 1, 0], p[k - 1, 1], p[k - 1, 2]
    b0, b1, b2 = p[k, 0], p[k, 1], p[k, 2]
    da0, da1, da2 = dp[k - 1, 0], dp[k - 1, 1], dp[k - 1, 2]
    db0, db1, db2 = dp[k, 0], dp[k, 1], dp[k, 2]
    n0 = a1 * b2 - a2 * b1
    n1 = a2 * b0 - a0 * b2
    n2 = a0 * b1 - a1 * b0
    dn0 = (da1 * b2 - da2 * b1) + (a1 * db2 - a2 * db1)
    dn1 = (da2 * b0 - da0 * b2) + (a2 * db0 - a0 * db2)
    dn2 = (da0 * b1 - da1 * b0) + (a0 * db1 - a1 * db0)
    dc = (da0 * b0 + da1 * b1 + da2 * b2) + (a0 * db0 + a1 * db1 + a2 * db2)
    phi = bend[k, 0]
    dphi = bend[k, 1] * 2.0 * (n0 * dn0 + n1 * dn1 + n2 * dn2) + bend[k, 2] * dc
    out[k, 0] = -k_b * (dphi * n0 + phi * dn0)
    out[k, 1] = -k_b * (dphi * n1 + phi * dn1)
    out[k, 2] = -k_b * (dphi * n2 + phi * dn2)


@njit(cache=True)
def _factor(lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, m: int,
            Sinv: np.ndarray, C: np.ndarray) -> None:
    """Block LU of the constraint system (as :func:`~.kernels.block_thomas_solve`):
    ``Sinv[j] = S_j^{-1}`` (:func:`.linalg3.inv3`), ``C[j] = S_j^{-1} upper[j]``,
    ``S_j = diag[j] - lower[j] C[j-1]``."""
    S = np.empty((3, 3))
    for j in range(m):
        for r in range(3):
            for s in range(3):
                acc = diag[j, r, s]
                if j > 0:
                    for k in range(3):
                        acc -= lower[j, r, k] * C[j - 1, k, s]
                S[r, s] = acc
        inv3(S[0, 0], S[0, 1], S[0, 2], S[1, 0], S[1, 1], S[1, 2], S[2, 0], S[2, 1], S[2, 2],
             Sinv[j])
        for r in range(3):
            for s in range(3):
                C[j, r, s] = (Sinv[j, r, 0] * upper[j, 0, s] + Sinv[j, r, 1] * upper[j, 1, s]
                              + Sinv[j, r, 2] * upper[j, 2, s])


@njit(cache=True, inline="always")
def _cross_into(a0, a1, a2, b0, b1, b2, out: np.ndarray, i: int, scale: float) -> None:
    """``out[i] += scale (a x b)``."""
    out[i, 0] += scale * (a1 * b2 - a2 * b1)
    out[i, 1] += scale * (a2 * b0 - a0 * b2)
    out[i, 2] += scale * (a0 * b1 - a1 * b0)


@njit(cache=True, inline="always")
def _h_rod(i: int, p, omega, T, Yv, kappa, dp, dw, dT, six_N2: float, c1: float, c2: float,
           h: np.ndarray) -> None:
    """``h[i] = d beta_i + 0.75 dK_i Y_i`` (module docstring) for the changes ``dp``,
    ``dw`` (of ``omega``) and ``dT`` of rod ``i``."""
    a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
    w0, w1, w2 = omega[i, 0], omega[i, 1], omega[i, 2]
    e0, e1, e2 = dp[i, 0], dp[i, 1], dp[i, 2]
    d0, d1, d2 = dw[i, 0], dw[i, 1], dw[i, 2]
    for k in range(3):
        h[i, k] = six_N2 * (kappa[k, 0] * e0 + kappa[k, 1] * e1 + kappa[k, 2] * e2)
    # - 6 N^2 dq, dq = dw x p + w x dp
    _cross_into(d0, d1, d2, a0, a1, a2, h, i, -six_N2)
    _cross_into(w0, w1, w2, e0, e1, e2, h, i, -six_N2)
    # - c1 (dT x p + T x dp)
    _cross_into(dT[i, 0], dT[i, 1], dT[i, 2], a0, a1, a2, h, i, -c1)
    _cross_into(T[i, 0], T[i, 1], T[i, 2], e0, e1, e2, h, i, -c1)
    # - c2 d[w (w . p) - p |w|^2]
    wp = w0 * a0 + w1 * a1 + w2 * a2
    dwp = d0 * a0 + d1 * a1 + d2 * a2 + w0 * e0 + w1 * e1 + w2 * e2
    ww = w0 * w0 + w1 * w1 + w2 * w2
    wdw = w0 * d0 + w1 * d1 + w2 * d2
    h[i, 0] -= c2 * (d0 * wp + w0 * dwp - e0 * ww - 2.0 * a0 * wdw)
    h[i, 1] -= c2 * (d1 * wp + w1 * dwp - e1 * ww - 2.0 * a1 * wdw)
    h[i, 2] -= c2 * (d2 * wp + w2 * dwp - e2 * ww - 2.0 * a2 * wdw)
    # + 0.75 dK Y, dK Y = 2 (p . dp) Y - dp (p . Y) - p (dp . Y)
    y0, y1, y2 = Yv[i, 0], Yv[i, 1], Yv[i, 2]
    pdp = a0 * e0 + a1 * e1 + a2 * e2
    pY = a0 * y0 + a1 * y1 + a2 * y2
    dpY = e0 * y0 + e1 * y1 + e2 * y2
    h[i, 0] += 0.75 * (2.0 * pdp * y0 - e0 * pY - a0 * dpY)
    h[i, 1] += 0.75 * (2.0 * pdp * y1 - e1 * pY - a1 * dpY)
    h[i, 2] += 0.75 * (2.0 * pdp * y2 - e2 * pY - a2 * dpY)


@njit(cache=True)
def _slender_torque_tangent(i: int, p, omega, omega_inf, kappa, dp, dw, resist,
                            out: np.ndarray) -> None:
    """``out[i] += dTh_i`` of the slender-body torque (:func:`~.kernels.slender_body_loads`)
    for the changes ``dp``, ``dw`` of rod ``i``; ``resist = (f_par, f_perp, r_line,
    r_thick, r_spin)``."""
    r_line, r_across, r_spin = resist[2], resist[2] + resist[3], resist[4]
    a = p[i]
    e = dp[i]
    dd = dw[i]
    d = omega[i] - omega_inf
    pd = a[0] * d[0] + a[1] * d[1] + a[2] * d[2]
    dpd = e[0] * d[0] + e[1] * d[1] + e[2] * d[2] + a[0] * dd[0] + a[1] * dd[1] + a[2] * dd[2]
    Da = np.empty(3)
    De = np.empty(3)
    for k in range(3):
        Da[k] = 0.0
        De[k] = 0.0
        for s in range(3):
            sym = 0.5 * (kappa[k, s] + kappa[s, k])
            Da[k] += sym * a[s]
            De[k] += sym * e[s]
    for k in range(3):
        u, v = (k + 1) % 3, (k + 2) % 3
        cross = (e[u] * Da[v] - e[v] * Da[u]) + (a[u] * De[v] - a[v] * De[u])
        out[i, k] += (-r_across * (dd[k] - dpd * a[k] - pd * e[k]) + r_line * cross
                      - r_spin * (dpd * a[k] + pd * e[k]))


@njit(cache=True)
def _slender_force_tangents(col: int, p, omega, r, v, kappa, chain, resist, N: float,
                            dFh: np.ndarray) -> None:
    """``dFh[i]`` of every rod's slender-body force for the unit change of state entry
    ``col``: the slip ``w_i = kappa r_i - v_i`` changes by ``N chain[i, n] (kappa e -
    omega_n x e)`` for ``p_n``, by ``-N chain[i, n] e x p_n`` for ``omega_n``, by
    ``kappa e`` for ``x_cm`` and ``-e`` for ``v_cm``, not for a twist angle; and
    ``dFh = F_perp dw + (F_par - F_perp) ((dp . w + p . dw) p + (p . w) dp)``."""
    Nr = p.shape[0]
    f_par, f_perp = resist[0], resist[1]
    w_off, th_off, cm_off = 3 * Nr, 6 * Nr, 7 * Nr - 1
    u = np.zeros(3)
    rod = -1
    k = 0
    uniform = False
    if col < w_off:
        rod, k = col // 3, col % 3
        for s in range(3):
            u[s] = kappa[s, k]
        u[(k + 1) % 3] -= omega[rod, (k + 2) % 3]  # - omega x e_k
        u[(k + 2) % 3] += omega[rod, (k + 1) % 3]
    elif col < th_off:
        n, k = (col - w_off) // 3, (col - w_off) % 3
        u[(k + 1) % 3] += p[n, (k + 2) % 3]  # - e_k x p_n
        u[(k + 2) % 3] -= p[n, (k + 1) % 3]
        rod = -2 - n
    elif col >= cm_off:
        uniform = True
        k = (col - cm_off) % 3
        if col < cm_off + 3:
            for s in range(3):
                u[s] = kappa[s, k]
        else:
            u[k] = -1.0
    for i in range(Nr):
        if uniform:
            scale = 1.0
        elif rod >= 0:
            scale = N * chain[i, rod]
        elif rod <= -2:
            scale = N * chain[i, -2 - rod]
        else:
            scale = 0.0
        wi0 = kappa[0, 0] * r[i, 0] + kappa[0, 1] * r[i, 1] + kappa[0, 2] * r[i, 2] - v[i, 0]
        wi1 = kappa[1, 0] * r[i, 0] + kappa[1, 1] * r[i, 1] + kappa[1, 2] * r[i, 2] - v[i, 1]
        wi2 = kappa[2, 0] * r[i, 0] + kappa[2, 1] * r[i, 1] + kappa[2, 2] * r[i, 2] - v[i, 2]
        dw0, dw1, dw2 = scale * u[0], scale * u[1], scale * u[2]
        a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
        pw = a0 * wi0 + a1 * wi1 + a2 * wi2
        g = a0 * dw0 + a1 * dw1 + a2 * dw2
        own = rod == i  # dp_i = e_k
        if own:
            g += wi0 if k == 0 else (wi1 if k == 1 else wi2)
        dFh[i, 0] = f_perp * dw0 + (f_par - f_perp) * (g * a0 + (pw if own and k == 0 else 0.0))
        dFh[i, 1] = f_perp * dw1 + (f_par - f_perp) * (g * a1 + (pw if own and k == 1 else 0.0))
        dFh[i, 2] = f_perp * dw2 + (f_par - f_perp) * (g * a2 + (pw if own and k == 2 else 0.0))


@njit(cache=True)
def omega_rows(y: np.ndarray, kappa: np.ndarray, omega_inf: np.ndarray, N: float, Re: float,
               k_b: float, k_t: float, alpha: float, ws: tuple, J: np.ndarray,
               slender: bool, resist: np.ndarray, alpha_t: float) -> None:
    """``J[omega rows, :] = d omega' / dy`` at ``y`` (and under slender-body drag the
    ``v_cm`` rows).

    ``ws`` is the workspace of :func:`fibrepro.rodchain.ode.rhs` holding the state ``y``
    (its rods, loads, constraint forces and system, i.e. just after ``rhs(y)``); ``N``,
    ``Re``, ``k_b``, ``k_t``, ``alpha = 3 pi / (8 Re N^3)`` and ``alpha_t = pi / (2 N
    Re)`` as the right-hand side's constants. Bead drag (``slender`` False): writes the
    ``3 Nr`` rows ``omega`` in the ``7 Nr - 1`` columns before the centre of mass (those
    rows do not depend on it). Slender-body drag (``resist = (f_par, f_perp, r_line,
    r_thick, r_spin)``): the rods' forces depend on their absolute slips, so the ``omega``
    and ``v_cm`` rows are written in every column, with ``dFh`` of
    :func:`_slender_force_tangents` in the constraint system and ``dTh`` of
    :func:`_slender_torque_tangent` in the torques. Nothing else of ``J`` is touched.
    Module docstring for the derivation.
    """
    p, omega, _, r, v, _, Th, Tb, Tt, X, _, _, lower, diag, upper, _, _, _ = ws
    Nr = p.shape[0]
    m = Nr - 1
    w_off, th_off, cm_off = 3 * Nr, 6 * Nr, 7 * Nr - 1
    six_N2 = 0.0 if slender else 6.0 * N * N  # the bead drag's force differences
    c1 = 0.75 / N
    c2 = 2.0 * Re * N**2 / math.pi
    two_N3 = 2.0 * N**3
    T = np.empty((Nr, 3))
    Yv = np.empty((Nr, 3))
    for i in range(Nr):
        for k in range(3):
            T[i, k] = Th[i, k] + Tb[i, k] - Tb[i + 1, k] + Tt[i, k] - Tt[i + 1, k]
            Yv[i, k] = X[i, k] + X[i + 1, k]
    mm = max(m, 1)
    Sinv = np.zeros((mm, 3, 3))
    C = np.zeros((mm, 3, 3))
    if m > 0:
        _factor(lower, diag, upper, m, Sinv, C)
    bend = np.empty((Nr, 3))
    _bend_base(p, bend)
    n_col = y.shape[0] if slender else cm_off
    for row in range(w_off, th_off):
        for col in range(n_col):
            J[row, col] = 0.0
    chain = np.zeros((Nr, Nr))  # r_i = x_cm + N sum_n chain[i, n] p_n (slender only)
    dFh = np.zeros((Nr, 3))
    if slender:
        unit_p = np.zeros((Nr, 3))
        centres = np.empty((Nr, 3))
        origin = np.zeros(3)
        for n in range(Nr):
            unit_p[n, 0] = 1.0
            kernels.centre_of_mass_chain(origin, unit_p, 1.0, centres)
            unit_p[n, 0] = 0.0
            for i in range(Nr):
                chain[i, n] = centres[i, 0]
    dp = np.zeros((Nr, 3))
    dw = np.zeros((Nr, 3))
    dth = np.zeros(Nr + 1)
    dTb = np.zeros((Nr + 1, 3))
    dTt = np.zeros((Nr + 1, 3))
    dT = np.zeros((Nr, 3))
    h = np.zeros((Nr + 1, 3))
    # G[j + 1, :, col]: row j of A dX = g for every column, then dX_{j+1} in place
    G = np.zeros((Nr + 1, 3, n_col))
    for col in range(n_col):
        # the perturbed entry and the rods it reaches
        if col < w_off:
            rod = col // 3
            dp[rod, col % 3] = 1.0
        elif col < th_off:
            rod = (col - w_off) // 3
            dw[rod, (col - w_off) % 3] = 1.0
        elif col < cm_off:
            rod = col - th_off + 1
            dth[rod] = 1.0
        else:  # the centre of mass: only the slender-body forces see it
            rod = 0
        lo, hi = max(0, rod - 1), min(Nr - 1, rod + 1)
        if col >= cm_off:
            lo, hi = 1, 0
        for k in range(max(1, lo), min(Nr - 1, hi + 1) + 1):
            _bend_tangent(p, dp, k, k_b, bend, dTb)
            for s in range(3):
                dTt[k, s] = -k_t * (dth[k] * p[k, s] + y[th_off + k - 1] * dp[k, s])
        for i in range(lo, hi + 1):
            for s in range(3):
                dT[i, s] = (dTb[i, s] - dTb[i + 1, s] + dTt[i, s] - dTt[i + 1, s]
                            - (0.0 if slender else two_N3 * dw[i, s]))
            if slender:
                _slender_torque_tangent(i, p, omega, omega_inf, kappa, dp, dw, resist, dT)
            _h_rod(i, p, omega, T, Yv, kappa, dp, dw, dT, six_N2, c1, c2, h)
            # the local part alpha [dT_i - N dp_i x Y_i]
            e0, e1, e2 = dp[i, 0], dp[i, 1], dp[i, 2]
            y0, y1, y2 = Yv[i, 0], Yv[i, 1], Yv[i, 2]
            J[w_off + 3 * i, col] = alpha * (dT[i, 0] - N * (e1 * y2 - e2 * y1))
            J[w_off + 3 * i + 1, col] = alpha * (dT[i, 1] - N * (e2 * y0 - e0 * y2))
            J[w_off + 3 * i + 2, col] = alpha * (dT[i, 2] - N * (e0 * y1 - e1 * y0))
        for j in range(max(0, lo - 1), min(m - 1, hi) + 1):
            for s in range(3):
                G[j + 1, s, col] = h[j, s] + h[j + 1, s]
        if slender:  # the forces' differences, every row; their mean drives v_cm
            _slender_force_tangents(col, p, omega, r, v, kappa, chain, resist, N, dFh)
            for j in range(m):
                for s in range(3):
                    G[j + 1, s, col] += dFh[j + 1, s] - dFh[j, s]
            for s in range(3):
                acc = 0.0
                for i in range(Nr):
                    acc += dFh[i, s]
                J[cm_off + 3 + s, col] = alpha_t * (acc / Nr)
        # back to zero
        dp[rod] = 0.0
        dw[rod] = 0.0
        dth[rod] = 0.0
        for k in range(lo, hi + 2):
            for s in range(3):
                dTb[k, s] = 0.0
                dTt[k, s] = 0.0
                h[k, s] = 0.0
    # A dX = G for every column at once: forward sweep, back substitution (rows j + 1)
    for j in range(m):
        for col in range(n_col):
            g0, g1, g2 = G[j + 1, 0, col], G[j + 1, 1, col], G[j + 1, 2, col]
            if j > 0:
                x0, x1, x2 = G[j, 0, col], G[j, 1, col], G[j, 2, col]
                g0 -= lower[j, 0, 0] * x0 + lower[j, 0, 1] * x1 + lower[j, 0, 2] * x2
                g1 -= lower[j, 1, 0] * x0 + lower[j, 1, 1] * x1 + lower[j, 1, 2] * x2
                g2 -= lower[j, 2, 0] * x0 + lower[j, 2, 1] * x1 + lower[j, 2, 2] * x2
            for s in range(3):
                G[j + 1, s, col] = Sinv[j, s, 0] * g0 + Sinv[j, s, 1] * g1 + Sinv[j, s, 2] * g2
    for j in range(m - 2, -1, -1):
        for col in range(n_col):
            x0, x1, x2 = G[j + 2, 0, col], G[j + 2, 1, col], G[j + 2, 2, col]
            for s in range(3):
                G[j + 1, s, col] -= C[j, s, 0] * x0 + C[j, s, 1] * x1 + C[j, s, 2] * x2
    # the coupled part - alpha N p_i x (dX_i + dX_{i+1}), added to the local part
    for i in range(Nr):
        a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
        for col in range(n_col):
            z0 = G[i, 0, col] + G[i + 1, 0, col]
            z1 = G[i, 1, col] + G[i + 1, 1, col]
            z2 = G[i, 2, col] + G[i + 1, 2, col]
            J[w_off + 3 * i, col] -= alpha * N * (a1 * z2 - a2 * z1)
            J[w_off + 3 * i + 1, col] -= alpha * N * (a2 * z0 - a0 * z2)
            J[w_off + 3 * i + 2, col] -= alpha * N * (a0 * z1 - a1 * z0)
