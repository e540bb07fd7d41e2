"""Lockstep kernel of the thesis variant: many fibres advanced together, one SIMD lane each.

The thesis variant is integrated by the explicit scheme of Appendix A at a fixed step, so
every fibre of an ensemble takes the same number of steps with the same arithmetic, only on
different numbers. This kernel stores a batch of ``B`` fibres side by side, each array with
the fibre as its last (contiguous) index: ``p[i, c, b]`` is component ``c`` of rod ``i`` of
fibre ``b``. Every loop over the rods then has an inner loop over the fibres that the
compiler turns into vector instructions (four fibres per AVX2 instruction), where the
one-fibre kernel of :mod:`fibrepro.rodchain.kernels` does one at a time. The inner loops
are kept simple enough for LLVM's loop vectorizer: every function is inlined into
:func:`_run_batch`, where the batch width :data:`BATCH` is a constant, so all strides are
known; few arrays per loop; a zero row in place of the first row's missing block; the
centres of the last step are swapped out rather than copied.

Each lane does exactly the arithmetic of :func:`fibrepro.rodchain.kernels.step` for the
thesis variant (all fixes off), operation for operation and in the same order: the
vector instructions round each lane as the scalar ones do (IEEE, no ``fastmath``, no fused
multiply-add; the scalar kernel's ``x**2`` is ``x * x`` here, which numba compiles it to),
the inverse cosines are the same libm calls (in a loop of their own, since
they have no vector form), and branches of the scalar code become selects between values
computed both ways. So a fibre's frames are bit-identical to :func:`simulate`'s
(``tests/rodchain/test_lockstep.py`` checks it), and the batch changes speed only. Only the
thesis variant has this path: the corrected variant runs on the adaptive integrators of
:mod:`fibrepro.rodchain.integrators`.

More savings, none changing a bit: work that the listing does rod by rod in separate
passes is done in one pass where it touches the same rod (the torque balance and the
rotation; the velocities and the drag; both joint cosines); the constraint system
(Eqs. 2.79-2.80,
:func:`~fibrepro.rodchain.kernels.constraint_system`) is assembled row by row inside the
block elimination instead of being stored first; the torque sums that Eq. 2.78 and the
constraint system both read are formed once per step; Octave's norm takes one division per
component instead of two (:func:`norm3_lanes`); and divisions use numba's ``error_model =
"numpy"`` (no zero-divisor test per division; a zero divisor gives ``inf`` or NaN, which
the stability check then reports, where the scalar kernel raises ``ZeroDivisionError``).

A fibre whose ``|omega_i|`` exceeds the bound (or becomes NaN) is marked with the step at
which it did, as :func:`~fibrepro.rodchain.kernels.run` reports it, and its lane goes on
with meaningless numbers that touch no other lane; the caller reruns it alone.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from . import kernels
from .kernels import (
    DRAG_SLENDER,
    DT,
    FIX_ANGLES,
    FIX_CENTRE,
    FIX_TWIST,
    GUARD,
    K_BEND,
    K_TWIST,
    N_BEADS,
    OMEGA_BOUND,
    RE,
)

#: fibres per batch, a compile-time constant (so that the compiler sees every array's
#: shape): 20 was the fastest of 8, 16, 20, 25, 32 at Nr = 30 on the 2-core Xeon (when
#: 20 gave 2.3x the one-fibre kernel, 8 gave 1.35x), and it divides the ensembles'
#: 100-fibre shards. A shorter last batch repeats its last fibre in the spare lanes.
BATCH = 20

_fast = {"cache": True, "error_model": "numpy", "inline": "always"}


@njit(cache=True, error_model="numpy", inline="always")
def _accumulate_lanes(scale: float, total: float, x: float) -> tuple[float, float]:
    """One step of Octave's scaled sum of squares, with one division instead of two.

    :func:`fibrepro.rodchain.kernels._accumulate` divides ``scale / t`` when ``t`` is the
    new largest magnitude and ``t / scale`` otherwise; here the smaller is divided by the
    larger, the same quotient in both cases (1 when they are equal, where the scalar code
    adds 1), so a vector lane that evaluates both sides of the branch pays for one
    division. NaN and infinite components give what the scalar code gives.
    """
    t = math.fabs(x)
    if t != t:  # NaN: the scalar code adds NaN to the total
        return scale, t
    ratio = 1.0 if scale == t else min(scale, t) / max(scale, t)
    grows = scale < t
    new_total = total * (ratio * ratio) + 1.0 if grows else total + ratio * ratio
    return (max(scale, t), new_total) if t != 0.0 else (scale, total)


@njit(cache=True, error_model="numpy", inline="always")
def norm3_lanes(x0: float, x1: float, x2: float) -> float:
    """:func:`fibrepro.rodchain.kernels.norm3` (Octave's ``norm``), bit for bit, fewer divisions.

    The first nonzero component sets ``scale = |x|`` and ``total = 1`` (the scalar code's
    ``0 / t = 0`` changes nothing, so no division is needed); the other two use
    :func:`_accumulate_lanes`. Checked against ``norm3`` in ``tests/rodchain/test_lockstep.py``.
    """
    t0 = math.fabs(x0)
    scale, total = (t0, 1.0) if t0 != 0.0 else (0.0, 0.0)
    scale, total = _accumulate_lanes(scale, total, x1)
    scale, total = _accumulate_lanes(scale, total, x2)
    return scale * math.sqrt(total)


@njit(**_fast)
def _torque_sums(Th, Tb, Tt, T) -> None:
    """``T[i] = Th[i] + Tb[i] - Tb[i + 1] + Tt[i] - Tt[i + 1]``, the torque on rod ``i``.

    The sum (in the listing's order) that Eq. 2.78 and the constraint system (``atemp``,
    ``btemp`` of get_X) both read; formed once per step. One flat loop: row ``i + 1`` of
    a joint array is ``3 B`` entries after row ``i``.
    """
    n, row = T.size, 3 * T.shape[2]
    Tf, Thf, Tbf, Ttf = T.reshape(n), Th.reshape(n), Tb.reshape(Tb.size), Tt.reshape(Tt.size)
    for k in range(n):
        Tf[k] = Thf[k] + Tbf[k] - Tbf[k + row] + Ttf[k] - Ttf[k + row]


@njit(**_fast)
def _turn(x, i, b, w0, w1, w2, dt) -> None:
    """``x[i] <- (x[i] + omega x x[i] dt) / |...|`` in lane ``b`` (Eq. 2.82, Octave's norm)."""
    a0, a1, a2 = x[i, 0, b], x[i, 1, b], x[i, 2, b]
    n0 = a0 + (-w2 * a1 + w1 * a2) * dt
    n1 = a1 + (w2 * a0 - w0 * a2) * dt
    n2 = a2 + (-w1 * a0 + w0 * a1) * dt
    norm = norm3_lanes(n0, n1, n2)
    x[i, 0, b] = n0 / norm
    x[i, 1, b] = n1 / norm
    x[i, 2, b] = n2 / norm


@njit(**_fast)
def _spin_and_turn(p, u, X, T, omega, dt, prefactor, N, omega_max2) -> None:
    """Steps 1 and 3: ``omega`` from Eq. 2.78, then ``p`` and ``u`` rotated by it (Eq. 2.82).

    Rod by rod: the torque balance of rod ``i`` reads its old ``p[i]``, which is then
    turned, with ``u[i]``, by the new ``omega[i]`` (the listing's ``omega x p dt`` and
    Octave-style normalisation, :func:`norm3_lanes`); the rods do not interact in either
    step, so doing both per rod is the listing's order. ``omega_max2[b]`` gets the largest
    ``|omega_i|^2`` of lane ``b`` (NaN propagates).
    """
    Nr, B = p.shape[0], p.shape[2]
    for i in range(Nr):
        for b in range(B):
            a0, a1, a2 = p[i, 0, b], p[i, 1, b], p[i, 2, b]
            f0 = X[i, 0, b] + X[i + 1, 0, b]
            f1 = X[i, 1, b] + X[i + 1, 1, b]
            f2 = X[i, 2, b] + X[i + 1, 2, b]
            m0 = T[i, 0, b] - N * (-a2 * f1 + a1 * f2)
            m1 = T[i, 1, b] - N * (a2 * f0 - a0 * f2)
            m2 = T[i, 2, b] - N * (-a1 * f0 + a0 * f1)
            w0 = omega[i, 0, b] + dt * (prefactor * m0)
            w1 = omega[i, 1, b] + dt * (prefactor * m1)
            w2 = omega[i, 2, b] + dt * (prefactor * m2)
            omega[i, 0, b] = w0
            omega[i, 1, b] = w1
            omega[i, 2, b] = w2
            _turn(p, i, b, w0, w1, w2, dt)
            _turn(u, i, b, w0, w1, w2, dt)
    for b in range(B):
        omega_max2[b] = 0.0
    for i in range(Nr):
        for b in range(B):
            w0, w1, w2 = omega[i, 0, b], omega[i, 1, b], omega[i, 2, b]
            w_sq = (w0 * w0) + (w1 * w1) + (w2 * w2)
            largest = omega_max2[b]
            omega_max2[b] = largest if w_sq <= largest else w_sq  # NaN propagates


@njit(**_fast)
def _centre(v, rm, dt, sums) -> None:
    """Step 2: the fibre centre from the mean of the rod velocities (Eq. 2.81)."""
    Nr, B = v.shape[0], v.shape[2]
    for c in range(3):
        for b in range(B):
            sums[b] = 0.0
        for i in range(Nr):
            for b in range(B):
                sums[b] = sums[b] + v[i, c, b]
        for b in range(B):
            rm[c, b] = rm[c, b] + dt * sums[b] / Nr


@njit(**_fast)
def _rod_centres(rm, p, N, r, sums, base) -> None:
    """Step 4: :func:`fibrepro.rodchain.kernels.rod_centres`, lane by lane.

    ``base`` (2, 3, B) holds the centres of the two middle rods (one rod for odd ``Nr``)
    from which the running sums start; ``sums`` (Nr, B) gets the sums, rod by rod.
    """
    Nr, B = p.shape[0], p.shape[2]
    if Nr % 2 == 0:
        right = Nr // 2
        left = right - 1
        for c in range(3):
            for b in range(B):
                base[1, c, b] = rm[c, b] + N * p[right, c, b]
                base[0, c, b] = rm[c, b] - N * p[left, c, b]
    else:
        right = (Nr - 1) // 2
        left = right
        for c in range(3):
            for b in range(B):
                base[1, c, b] = rm[c, b]
                base[0, c, b] = rm[c, b]
    for c in range(3):
        for b in range(B):
            r[right, c, b] = base[1, c, b]
            r[left, c, b] = base[0, c, b]
            sums[right, b] = 0.0
            sums[left, b] = 0.0
        for i in range(right + 1, Nr):
            for b in range(B):
                s = sums[i - 1, b] + p[i - 1, c, b] + p[i, c, b]
                sums[i, b] = s
                r[i, c, b] = base[1, c, b] + N * s
        for i in range(left - 1, -1, -1):
            for b in range(B):
                s = sums[i + 1, b] + p[i, c, b] + p[i + 1, c, b]
                sums[i, b] = s
                r[i, c, b] = base[0, c, b] - N * s


@njit(**_fast)
def _velocities_and_drag(r, r_old, omega, kappa, omega_inf, N, dt, v, Fh, Th) -> None:
    """Step 5 and the drag of step 6, rod by rod (Eqs. 2.85, 2.73, 2.74).

    ``v = (r - r_old) / dt``, then ``Fh = 6 N (kappa . r - v)`` and
    ``Th = -2 N^3 (omega - omega_inf)`` (:func:`fibrepro.rodchain.kernels.hydrodynamic_loads`).
    """
    Nr, B = r.shape[0], r.shape[2]
    six_N = 6.0 * N
    minus_two_N3 = -2.0 * N**3
    for i in range(Nr):
        for b in range(B):
            r0, r1, r2 = r[i, 0, b], r[i, 1, b], r[i, 2, b]
            for c in range(3):
                vc = (r[i, c, b] - r_old[i, c, b]) / dt
                v[i, c, b] = vc
                flow = kappa[c, 0] * r0 + kappa[c, 1] * r1 + kappa[c, 2] * r2
                Fh[i, c, b] = six_N * (flow - vc)
                Th[i, c, b] = minus_two_N3 * (omega[i, c, b] - omega_inf[c])


@njit(**_fast)
def _joint_torques(p, u, k_b, k_t, Tb, Tt, cosine, angle) -> None:
    """Step 6, the bending and twisting torques of
    :func:`fibrepro.rodchain.kernels.rod_loads_variant` with both flags off (Eqs. 2.75-2.76,
    the listing's angles and guards), lane by lane."""
    Nr, B = p.shape[0], p.shape[2]
    # the listing's cosines: bending (p[i-1] . p[i]) in row 0, twist (u[i-1] . w / |w|,
    # w = u[i-1] projected normal to p[i]) in row 1; then their acos; then the torques
    for i in range(1, Nr):
        for b in range(B):
            cosine[0, i, b] = (p[i - 1, 0, b] * p[i, 0, b] + p[i - 1, 1, b] * p[i, 1, b]
                               + p[i - 1, 2, b] * p[i, 2, b])
            q0, q1, q2 = u[i - 1, 0, b], u[i - 1, 1, b], u[i - 1, 2, b]
            b0, b1, b2 = p[i, 0, b], p[i, 1, b], p[i, 2, b]
            qp = q0 * b0 + q1 * b1 + q2 * b2
            w0 = q0 - qp * b0
            w1 = q1 - qp * b1
            w2 = q2 - qp * b2
            cosine[1, i, b] = (q0 * w0 + q1 * w1 + q2 * w2) / norm3_lanes(w0, w1, w2)
    _acos(cosine, angle, Nr)
    for i in range(1, Nr):
        for b in range(B):
            # bending, Eq. 2.75: -k_b theta_b n_b, zero where |1 - cos| < 10 eps
            a0, a1, a2 = p[i - 1, 0, b], p[i - 1, 1, b], p[i - 1, 2, b]
            b0, b1, b2 = p[i, 0, b], p[i, 1, b], p[i, 2, b]
            n0 = -a2 * b1 + a1 * b2
            n1 = a2 * b0 - a0 * b2
            n2 = -a1 * b0 + a0 * b1
            norm_n = norm3_lanes(n0, n1, n2)
            f = -k_b * angle[0, i, b]
            bent = not (math.fabs(1.0 - cosine[0, i, b]) < GUARD)  # NaN keeps its NaN
            Tb[i, 0, b] = f * (n0 / norm_n) if bent else 0.0
            Tb[i, 1, b] = f * (n1 / norm_n) if bent else 0.0
            Tb[i, 2, b] = f * (n2 / norm_n) if bent else 0.0
            # twist, Eq. 2.76: -k_t theta_t p[i], the same guard
            f = -k_t * angle[1, i, b]
            twisted = not (math.fabs(1.0 - cosine[1, i, b]) < GUARD)
            Tt[i, 0, b] = f * b0 if twisted else 0.0
            Tt[i, 1, b] = f * b1 if twisted else 0.0
            Tt[i, 2, b] = f * b2 if twisted else 0.0


@njit(cache=True)
def _acos(cosine, angle, Nr) -> None:
    """``angle = acos(cosine)``, rows ``1 .. Nr - 1`` of both kinds (libm, as the scalar
    kernel calls it).

    Guarded entries (``|1 - cos| < 10 eps``, possibly just above 1) get a NaN here that the
    caller never selects.
    """
    for k in range(2):
        for i in range(1, Nr):
            for b in range(cosine.shape[2]):
                angle[k, i, b] = math.acos(cosine[k, i, b])


@njit(**_fast)
def _coupling(q0: float, q1: float, q2: float
              ) -> tuple[float, float, float, float, float, float]:
    """Entries ``00 11 22 01 02 12`` of ``B(q) = I - 0.75 (|q|^2 I - q q^T)``, symmetric.

    :func:`fibrepro.rodchain.kernels._coupling_block` in the same order of operations: the
    lower (``q = p_j``) and upper (``q = p_{j+1}``) blocks of row ``j``.
    """
    return (1.0 - 0.75 * (q1 * q1) - 0.75 * (q2 * q2),
            1.0 - 0.75 * (q0 * q0) - 0.75 * (q2 * q2),
            1.0 - 0.75 * (q0 * q0) - 0.75 * (q1 * q1),
            0.75 * q0 * q1, 0.75 * q0 * q2, 0.75 * q1 * q2)


@njit(**_fast)
def _eliminate_row(p, omega, T, Fh, N, Re, j, CD) -> None:
    """Row ``j`` of the forward sweep of :func:`fibrepro.rodchain.kernels.block_thomas_solve`.

    The row's blocks and right-hand side are those of
    :func:`fibrepro.rodchain.kernels.constraint_system` (``diag[j]``, ``rhs[j]``, formed
    here in the same order, ``T`` holding the torque sums of :func:`_torque_sums`); then
    ``S = diag[j] - lower[j] C_{j-1}``, ``d_j = S^{-1} (rhs[j] - lower[j] d_{j-1})``,
    ``C_j = S^{-1} upper[j]`` with ``lower[j] = B(p_j)``, ``upper[j] = B(p_{j+1})``
    (:func:`fibrepro.rodchain.kernels._coupling_block`); ``CD[j]`` gets ``C_j``
    (row-major) and ``d_j`` in row ``j + 1``. Row 0 has no lower block: it reads the row
    ``CD[0]`` of zeros (``x - 0.0 = x``, so the result is the scalar kernel's). The last
    row's ``C_j`` is formed with the last rod's block and never read. No branch, so that
    every lane does the same instructions.
    """
    # Deliberate twin of kernels._block_thomas (and of linalg3.inv3's adjugate), kept
    # operation for operation so that the two kernels stay bit-identical: edit them together.
    c1 = 0.75 / N
    c2 = 2.0 * Re * N**2 / math.pi
    for b in range(CD.shape[2]):
        a0, a1, a2 = p[j, 0, b], p[j, 1, b], p[j, 2, b]
        b0, b1, b2 = p[j + 1, 0, b], p[j + 1, 1, b], p[j + 1, 2, b]
        s00 = (-2.0 - 0.75 * (a1 * a1) - 0.75 * (a2 * a2) - 0.75 * (b1 * b1)
               - 0.75 * (b2 * b2))
        s11 = (-2.0 - 0.75 * (a0 * a0) - 0.75 * (a2 * a2) - 0.75 * (b0 * b0)
               - 0.75 * (b2 * b2))
        s22 = (-2.0 - 0.75 * (a0 * a0) - 0.75 * (a1 * a1) - 0.75 * (b0 * b0)
               - 0.75 * (b1 * b1))
        s01 = 0.75 * a0 * a1 + 0.75 * b0 * b1
        s02 = 0.75 * a0 * a2 + 0.75 * b0 * b2
        s12 = 0.75 * a1 * a2 + 0.75 * b1 * b2
        s0, s1, s2 = T[j, 0, b], T[j, 1, b], T[j, 2, b]
        t0, t1, t2 = T[j + 1, 0, b], T[j + 1, 1, b], T[j + 1, 2, b]
        x0 = (-s2 * a1 + s1 * a2) + (-t2 * b1 + t1 * b2)
        x1 = (s2 * a0 - s0 * a2) + (t2 * b0 - t0 * b2)
        x2 = (-s1 * a0 + s0 * a1) + (-t1 * b0 + t0 * b1)
        w0, w1, w2 = omega[j, 0, b], omega[j, 1, b], omega[j, 2, b]
        z0, z1, z2 = omega[j + 1, 0, b], omega[j + 1, 1, b], omega[j + 1, 2, b]
        y0 = (-(w1 * w1) * a0 - (w2 * w2) * a0 + w0 * w1 * a1 + w0 * w2 * a2) + (
            -(z1 * z1) * b0 - (z2 * z2) * b0 + z0 * z1 * b1 + z0 * z2 * b2
        )
        y1 = (w0 * w1 * a0 - (w0 * w0) * a1 - (w2 * w2) * a1 + w1 * w2 * a2) + (
            z0 * z1 * b0 - (z0 * z0) * b1 - (z2 * z2) * b1 + z1 * z2 * b2
        )
        y2 = (w0 * w2 * a0 + w1 * w2 * a1 - (w0 * w0) * a2 - (w1 * w1) * a2) + (
            z0 * z2 * b0 + z1 * z2 * b1 - (z0 * z0) * b2 - (z1 * z1) * b2
        )
        g0 = (Fh[j + 1, 0, b] - Fh[j, 0, b]) - c1 * x0 - c2 * y0
        g1 = (Fh[j + 1, 1, b] - Fh[j, 1, b]) - c1 * x1 - c2 * y1
        g2 = (Fh[j + 1, 2, b] - Fh[j, 2, b]) - c1 * x2 - c2 * y2
        s10, s20, s21 = s01, s02, s12
        l00, l11, l22, l01, l02, l12 = _coupling(a0, a1, a2)
        l10, l20, l21 = l01, l02, l12
        c00, c01, c02 = CD[j, 0, b], CD[j, 1, b], CD[j, 2, b]
        c10, c11, c12 = CD[j, 3, b], CD[j, 4, b], CD[j, 5, b]
        c20, c21, c22 = CD[j, 6, b], CD[j, 7, b], CD[j, 8, b]
        e0, e1, e2 = CD[j, 9, b], CD[j, 10, b], CD[j, 11, b]
        s00 -= l00 * c00 + l01 * c10 + l02 * c20
        s01 -= l00 * c01 + l01 * c11 + l02 * c21
        s02 -= l00 * c02 + l01 * c12 + l02 * c22
        s10 -= l10 * c00 + l11 * c10 + l12 * c20
        s11 -= l10 * c01 + l11 * c11 + l12 * c21
        s12 -= l10 * c02 + l11 * c12 + l12 * c22
        s20 -= l20 * c00 + l21 * c10 + l22 * c20
        s21 -= l20 * c01 + l21 * c11 + l22 * c21
        s22 -= l20 * c02 + l21 * c12 + l22 * c22
        g0 -= l00 * e0 + l01 * e1 + l02 * e2
        g1 -= l10 * e0 + l11 * e1 + l12 * e2
        g2 -= l20 * e0 + l21 * e1 + l22 * e2
        i00 = s11 * s22 - s12 * s21
        i01 = s02 * s21 - s01 * s22
        i02 = s01 * s12 - s02 * s11
        i10 = s12 * s20 - s10 * s22
        i11 = s00 * s22 - s02 * s20
        i12 = s02 * s10 - s00 * s12
        i20 = s10 * s21 - s11 * s20
        i21 = s01 * s20 - s00 * s21
        i22 = s00 * s11 - s01 * s10
        inv_det = 1.0 / (s00 * i00 + s01 * i10 + s02 * i20)
        i00 *= inv_det
        i01 *= inv_det
        i02 *= inv_det
        i10 *= inv_det
        i11 *= inv_det
        i12 *= inv_det
        i20 *= inv_det
        i21 *= inv_det
        i22 *= inv_det
        CD[j + 1, 9, b] = i00 * g0 + i01 * g1 + i02 * g2
        CD[j + 1, 10, b] = i10 * g0 + i11 * g1 + i12 * g2
        CD[j + 1, 11, b] = i20 * g0 + i21 * g1 + i22 * g2
        q0, q1, q2 = p[j + 1, 0, b], p[j + 1, 1, b], p[j + 1, 2, b]
        u00, u11, u22, u01, u02, u12 = _coupling(q0, q1, q2)
        u10, u20, u21 = u01, u02, u12
        CD[j + 1, 0, b] = i00 * u00 + i01 * u10 + i02 * u20
        CD[j + 1, 1, b] = i00 * u01 + i01 * u11 + i02 * u21
        CD[j + 1, 2, b] = i00 * u02 + i01 * u12 + i02 * u22
        CD[j + 1, 3, b] = i10 * u00 + i11 * u10 + i12 * u20
        CD[j + 1, 4, b] = i10 * u01 + i11 * u11 + i12 * u21
        CD[j + 1, 5, b] = i10 * u02 + i11 * u12 + i12 * u22
        CD[j + 1, 6, b] = i20 * u00 + i21 * u10 + i22 * u20
        CD[j + 1, 7, b] = i20 * u01 + i21 * u11 + i22 * u21
        CD[j + 1, 8, b] = i20 * u02 + i21 * u12 + i22 * u22


@njit(**_fast)
def _constraint_forces(p, omega, T, Fh, N, Re, X, CD) -> None:
    """Step 7: the constraint forces ``X`` (Eqs. 2.79-2.80), every lane.

    The system of :func:`fibrepro.rodchain.kernels.constraint_system` solved by the block
    elimination of :func:`fibrepro.rodchain.kernels.block_thomas_solve`, with the same
    arithmetic; ``CD`` (m + 1, 12, B) is scratch.
    """
    Nr, B = p.shape[0], p.shape[2]
    for c in range(3):
        for b in range(B):
            X[0, c, b] = 0.0
            X[Nr, c, b] = 0.0
    if Nr < 2:
        return
    m = Nr - 1
    # CD row j + 1 holds C_j, d_j; row 0 stays zero (module docstring)
    for j in range(m):
        _eliminate_row(p, omega, T, Fh, N, Re, j, CD)
    for c in range(3):
        for b in range(B):
            X[m, c, b] = CD[m, 9 + c, b]
    for j in range(m - 2, -1, -1):
        for b in range(B):
            y0, y1, y2 = X[j + 2, 0, b], X[j + 2, 1, b], X[j + 2, 2, b]
            X[j + 1, 0, b] = CD[j + 1, 9, b] - (CD[j + 1, 0, b] * y0 + CD[j + 1, 1, b] * y1
                                                + CD[j + 1, 2, b] * y2)
            X[j + 1, 1, b] = CD[j + 1, 10, b] - (CD[j + 1, 3, b] * y0 + CD[j + 1, 4, b] * y1
                                                 + CD[j + 1, 5, b] * y2)
            X[j + 1, 2, b] = CD[j + 1, 11, b] - (CD[j + 1, 6, b] * y0 + CD[j + 1, 7, b] * y1
                                                 + CD[j + 1, 8, b] * y2)


@njit(cache=True, error_model="numpy")
def _run_batch(fibres, flow, n_steps, save_steps, first, size) -> None:
    """Fibres ``first .. first + B - 1``: initialise each, then step the batch in lockstep."""
    p0, u0, centre0, p_out, u_out, r_out, rm_out, failed_at = fibres
    kappa, omega_inf, constants = flow
    Nr = p_out.shape[2]
    m = max(Nr - 1, 1)
    dt, Re, N = constants[DT], constants[RE], constants[N_BEADS]
    k_b, k_t = constants[K_BEND], constants[K_TWIST]
    bound2 = constants[OMEGA_BOUND] ** 2
    prefactor = 3.0 * math.pi / (Re * 8.0 * N**3)
    B = BATCH
    rods = (Nr, 3, B)
    p, u, omega, r, v = (np.empty(rods), np.empty(rods), np.empty(rods), np.empty(rods),
                         np.empty(rods))
    Fh, Th, r_old = np.empty(rods), np.empty(rods), np.empty(rods)
    Tb, Tt, X = np.empty((Nr + 1, 3, B)), np.empty((Nr + 1, 3, B)), np.empty((Nr + 1, 3, B))
    rm = np.empty((3, B))
    T, base = np.empty(rods), np.empty((2, 3, B))
    CD = np.zeros((m + 1, 12, B))
    cosine, angle = np.zeros((2, Nr, B)), np.zeros((2, Nr, B))
    sums, omega_max2, chain = np.empty(B), np.empty(B), np.empty((Nr, B))
    # the one-fibre initialisation (kernels.initialise), copied into the lanes
    sp, su, somega, sr, sv = (np.empty((Nr, 3)), np.empty((Nr, 3)), np.empty((Nr, 3)),
                              np.empty((Nr, 3)), np.empty((Nr, 3)))
    sFh, sTh, srm, svm = np.empty((Nr, 3)), np.empty((Nr, 3)), np.empty(3), np.empty(3)
    sTb, sTt, sX = np.empty((Nr + 1, 3)), np.empty((Nr + 1, 3)), np.empty((Nr + 1, 3))
    one = (sp, su, somega, sr, sv, srm, svm, sFh, sTh, sTb, sTt, sX)
    work = (np.empty((m, 3, 3)), np.empty((m, 3, 3)), np.empty((m, 3, 3)), np.empty((m, 3)),
            np.empty((m, 3, 3)), np.empty((m, 3)))
    for b in range(B):
        f = first + min(b, size - 1)  # lanes past the last fibre repeat it
        kernels.initialise(p0[f], u0[f], centre0[f], one, kappa, omega_inf, constants, work)
        for i in range(Nr):
            for c in range(3):
                p[i, c, b], u[i, c, b], omega[i, c, b] = sp[i, c], su[i, c], somega[i, c]
                r[i, c, b], v[i, c, b] = sr[i, c], sv[i, c]
                Fh[i, c, b], Th[i, c, b] = sFh[i, c], sTh[i, c]
        for i in range(Nr + 1):
            for c in range(3):
                Tb[i, c, b], Tt[i, c, b], X[i, c, b] = sTb[i, c], sTt[i, c], sX[i, c]
        for c in range(3):
            rm[c, b] = srm[c]
        failed_at[f] = -1
    _torque_sums(Th, Tb, Tt, T)
    n_save = save_steps.shape[0]
    k = 0
    if n_save > 0 and save_steps[0] == 0:
        _write_frames(p, u, r, rm, 0, first, size, p_out, u_out, r_out, rm_out)
        k = 1
    alive = size
    for n in range(1, n_steps + 1):
        _spin_and_turn(p, u, X, T, omega, dt, prefactor, N, omega_max2)
        _centre(v, rm, dt, sums)
        r, r_old = r_old, r  # the new centres overwrite the oldest ones
        _rod_centres(rm, p, N, r, chain, base)
        _velocities_and_drag(r, r_old, omega, kappa, omega_inf, N, dt, v, Fh, Th)
        _joint_torques(p, u, k_b, k_t, Tb, Tt, cosine, angle)
        _torque_sums(Th, Tb, Tt, T)
        _constraint_forces(p, omega, T, Fh, N, Re, X, CD)
        for b in range(size):
            if failed_at[first + b] < 0 and not (omega_max2[b] <= bound2):
                failed_at[first + b] = n
                alive -= 1
        if alive == 0:
            return
        if k < n_save and save_steps[k] == n:
            _write_frames(p, u, r, rm, k, first, size, p_out, u_out, r_out, rm_out)
            k += 1


@njit(cache=True)
def _write_frames(p, u, r, rm, k, first, size, p_out, u_out, r_out, rm_out) -> None:
    Nr = p.shape[0]
    for b in range(size):
        for i in range(Nr):
            for c in range(3):
                p_out[first + b, k, i, c] = p[i, c, b]
                u_out[first + b, k, i, c] = u[i, c, b]
                r_out[first + b, k, i, c] = r[i, c, b]
        for c in range(3):
            rm_out[first + b, k, c] = rm[c, b]


@njit(cache=True, parallel=True)
def simulate_lockstep(fibres: kernels.Fibres, flow: kernels.Flow, n_steps: int,
                      save_steps: np.ndarray) -> None:
    """:func:`fibrepro.rodchain.kernels.simulate_many` for the thesis variant, in batches.

    The fibres are cut into batches of :data:`BATCH` (the last one shorter) stepped in
    lockstep (module docstring); ``prange`` spreads the batches over numba's threads.
    Same arguments and outputs as ``simulate_many``, except that a fibre that went unstable
    (``failed_at >= 0``) has meaningless frames after that step; the constants' fix flags
    must be off.
    """
    constants = flow.constants
    if (constants[FIX_TWIST] != 0.0 or constants[FIX_CENTRE] != 0.0
            or constants[FIX_ANGLES] != 0.0 or constants[DRAG_SLENDER] != 0.0):
        raise ValueError("simulate_lockstep runs the thesis variant only (all fixes off, "
                         "bead drag)")
    n_fibres = fibres.p0.shape[0]
    n_batches = (n_fibres + BATCH - 1) // BATCH
    for j in prange(n_batches):
        first = j * BATCH
        size = min(BATCH, n_fibres - first)
        # the batch's stores happen inside _run_batch (see kernels._one_of_many for why)
        _run_batch(fibres, flow, n_steps, save_steps, first, size)
