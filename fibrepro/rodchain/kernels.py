"""Numba kernels of the rod-chain model: variant "thesis" (Appendix A) and "corrected".

Each kernel works in place on preallocated arrays; nothing is allocated inside the time
loop. Rod ``i`` (0-based here, ``i + 1`` in the thesis) has unit direction ``p[i]``,
body-fixed unit vector ``u[i]``, centre ``r[i]``, centre velocity ``v[i]`` and angular
velocity ``omega[i]``. Joint quantities have ``Nr + 1`` rows: ``X[i]``, ``Tb[i]``, ``Tt[i]``
act at the joint at the ``-p`` end of rod ``i`` (the joint between rods ``i - 1`` and
``i``), and rows ``0`` and ``Nr`` (the free ends) stay zero. ``rm`` is the fibre centre
and ``vm`` its velocity (used by the corrected centre only).

The update order of one step is that of Appendix A, main code:

1. ``omega`` from the torque balance (Eq. 2.78) with the previous step's torques and
   constraint forces, prefactor ``3 pi / (8 Re N^3)``;
2. the fibre centre ``rm`` from the mean of the previous rod velocities (Eq. 2.81);
3. ``p`` and ``u`` rotated explicitly by the new ``omega`` and renormalised (Eq. 2.82);
4. rod centres from ``rm`` and ``p`` (Appendix A, get_r; Eqs. 2.83-2.84);
5. rod velocities by finite differences of the centres (Eq. 2.85);
6. hydrodynamic force and torque (Eqs. 2.73-2.74), bending and twisting torques
   (Eqs. 2.75-2.76, with the listing's twist angle);
7. constraint forces ``X`` from the joint continuity (Eqs. 2.79-2.80, Appendix A, get_X),
   by a block-tridiagonal (block Thomas) solve in place of the listing's dense ``A\\R``.

Variant "corrected" changes three of these steps, each switched by a flag in the
constants vector (``FIX_TWIST``, ``FIX_CENTRE``, ``FIX_ANGLES``) so that each can also be
run alone; with all flags off the kernels perform the listing's arithmetic exactly:

* ``FIX_CENTRE`` (steps 2 and 4): the centre of mass has its own velocity ``vm``,
  advanced by the total hydrodynamic force, ``d vm / dt = pi / (2 N Re) mean_i Fh_i``
  (Eq. 2.77 summed over the rods: the constraint forces cancel in pairs and vanish at the
  ends), then ``rm += dt vm``; the rods are placed by the chain geometry of get_r shifted
  so that the mean of their centres is ``rm`` (:func:`centre_of_mass_chain`). Step 5 is
  kept: the finite-difference velocities then have mean ``vm`` exactly, so the total drag
  is the drag on the centre of mass, and the relative motion of the rods is the one
  their positions actually made.
* ``FIX_TWIST`` (steps 3 and 6): the twist of rod ``i`` is measured from the
  parallel-transported body vector of rod ``i - 1`` (:func:`signed_twist_angle`), and each
  body vector is carried with its rod as a rigid frame (:func:`_carry_body`), so that it
  stays a unit vector normal to the rod.
* ``FIX_ANGLES`` (step 6): angles by ``atan2`` of sine and cosine, no ``10 eps`` guards
  (:func:`bending_torques_atan2`).

A further flag, ``DRAG_SLENDER``, replaces the bead drag of step 6 by slender-body drag
(:func:`slender_body_loads`, :mod:`fibrepro.rodchain.drag`); with it off the loads are
Eqs. 2.73-2.74 exactly as before.

Floating-point operations of the thesis variant follow the listing's order where that is
cheap (sums are left to right as the listing writes them), so that the kernels agree with
the listing to round-off. No ``fastmath``: the NaN checks and the reproducibility need
IEEE semantics.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit, prange

#: the listing's guard ``abs(1 - dot) < 10 eps`` (Appendix A, main code)
GUARD = 10.0 * float(np.finfo(np.float64).eps)

#: positions in the float constants vector passed to the kernels
DT, RE, N_BEADS, K_BEND, K_TWIST, OMEGA_BOUND = range(6)
#: positions of the variant's flags (1.0 on, 0.0 off; all off for the thesis variant)
FIX_TWIST, FIX_CENTRE, FIX_ANGLES = range(6, 9)
#: the drag-law flag (1.0: slender-body drag, 0.0: the beads of Eqs. 2.73-2.74) and a
#: rod's slender-body resistances (:func:`fibrepro.rodchain.drag.rod_coefficients`)
DRAG_SLENDER, F_PAR, F_PERP, R_LINE, R_THICK, R_SPIN = range(9, 15)
N_CONSTANTS = 15
#: the state tuple of one fibre, in order (:func:`initialise`, :func:`step`, :func:`run`)
STATE = ("p", "u", "omega", "r", "v", "rm", "vm", "Fh", "Th", "Tb", "Tt", "X")
#: the work tuple of the constraint solve (:func:`constraint_forces`), in order
WORK = ("lower", "diag", "upper", "rhs", "work_c", "work_d")


@njit(cache=True, inline="always")
def _accumulate(scale: float, total: float, x: float) -> tuple[float, float]:
    t = abs(x)
    if t != 0.0:
        if scale == t:
            total += 1.0
        elif scale < t:
            ratio = scale / t
            total *= ratio * ratio
            total += 1.0
            scale = t
        else:
            ratio = t / scale
            total += ratio * ratio
    return scale, total


@njit(cache=True, inline="always")
def norm3(x0: float, x1: float, x2: float) -> float:
    """Euclidean norm of a 3-vector as Octave's ``norm`` computes it (scaled sum of squares).

    Octave 7 accumulates ``scale`` and ``sum (x / scale)^2`` element by element
    (liboctave, oct-norm.cc, ``norm_accumulator_2``); doing the same makes the unit
    vectors of the kernels bit-identical to the listing's where their inputs are. It costs
    a few divisions more than ``sqrt(x0^2 + x1^2 + x2^2)``.
    """
    scale, total = 0.0, 0.0
    scale, total = _accumulate(scale, total, x0)
    scale, total = _accumulate(scale, total, x1)
    scale, total = _accumulate(scale, total, x2)
    return scale * math.sqrt(total)


@njit(cache=True)
def rod_centres(rm: np.ndarray, p: np.ndarray, N: float, r: np.ndarray) -> None:
    """Centres of the rods from the fibre centre and the rod directions (Appendix A, get_r).

    Odd ``Nr``: the middle rod sits at ``rm``; even ``Nr``: the joint between the two
    middle rods sits at ``rm``. Neighbours follow from ``r[i + 1] = r[i] + N (p[i] +
    p[i + 1])`` (Eqs. 2.83-2.84; the listing's left half sums ``p_n + p_{n+1}``, which is
    the geometry; the printed Eq. 2.83 has ``p_{n-1} + p_n`` there). The running sums are
    accumulated in the listing's order, so each rod's sum is bit-identical to the
    listing's re-summation from the middle.
    """
    Nr = p.shape[0]
    if Nr % 2 == 0:
        right = Nr // 2  # rod Nr/2 + 1 of the thesis
        left = right - 1  # rod Nr/2
        for c in range(3):
            r[right, c] = rm[c] + N * p[right, c]
            r[left, c] = rm[c] - N * p[left, c]
    else:
        right = (Nr - 1) // 2
        left = right
        for c in range(3):
            r[right, c] = rm[c]
    for c in range(3):
        s = 0.0
        for i in range(right + 1, Nr):
            s = s + p[i - 1, c] + p[i, c]
            r[i, c] = r[right, c] + N * s
        s = 0.0
        for i in range(left - 1, -1, -1):
            s = s + p[i, c] + p[i + 1, c]
            r[i, c] = r[left, c] - N * s


@njit(cache=True)
def centre_of_mass_chain(rm: np.ndarray, p: np.ndarray, N: float, r: np.ndarray) -> None:
    """Rod centres from the fibre's centre of mass ``rm`` and the rod directions (corrected).

    The chain geometry of :func:`rod_centres` (consecutive rods share a joint,
    ``r[i + 1] = r[i] + N (p[i] + p[i + 1])``, Eqs. 2.83-2.84), shifted rigidly so that
    the mean of the rod centres is ``rm``. The rods have equal masses, so the mean of their
    centres is the fibre's centre of mass.
    """
    Nr = p.shape[0]
    rod_centres(rm, p, N, r)
    for c in range(3):
        s = 0.0
        for i in range(Nr):
            s = s + r[i, c]
        shift = rm[c] - s / Nr
        for i in range(Nr):
            r[i, c] = r[i, c] + shift


@njit(cache=True)
def hydrodynamic_loads(
    omega: np.ndarray,
    r: np.ndarray,
    v: np.ndarray,
    kappa: np.ndarray,
    omega_inf: np.ndarray,
    N: float,
    Fh: np.ndarray,
    Th: np.ndarray,
) -> None:
    """Hydrodynamic force and torque on every rod, in place (Eqs. 2.73-2.74).

    ``Fh[i] = 6 N (kappa . r[i] - v[i])`` and ``Th[i] = -2 N^3 (omega[i] - omega_inf)``.
    """
    Nr = r.shape[0]
    six_N = 6.0 * N
    minus_two_N3 = -2.0 * N**3
    for i in range(Nr):
        for c in range(3):
            flow = kappa[c, 0] * r[i, 0] + kappa[c, 1] * r[i, 1] + kappa[c, 2] * r[i, 2]
            Fh[i, c] = six_N * (flow - v[i, c])
            Th[i, c] = minus_two_N3 * (omega[i, c] - omega_inf[c])


@njit(cache=True)
def slender_body_loads(
    p: np.ndarray,
    omega: np.ndarray,
    r: np.ndarray,
    v: np.ndarray,
    kappa: np.ndarray,
    omega_inf: np.ndarray,
    f_par: float,
    f_perp: float,
    r_line: float,
    r_thick: float,
    r_spin: float,
    Fh: np.ndarray,
    Th: np.ndarray,
) -> None:
    """Slender-body force and torque on every rod, in place (:mod:`fibrepro.rodchain.drag`).

    With ``w = kappa . r[i] - v[i]``, ``D = (kappa + kappa^T) / 2`` and
    ``d = omega[i] - omega_inf``:
    ``Fh[i] = F_perp w + (F_par - F_perp) (p . w) p``;
    ``Th[i] = -(R_line + R_thick) (d - (p . d) p) + R_line p x (D p) - R_spin (p . d) p``,
    with a rod's resistances ``f_par ... r_spin`` of
    :func:`fibrepro.rodchain.drag.rod_coefficients`.
    """
    r_across = r_line + r_thick
    for i in range(r.shape[0]):
        a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
        w0 = kappa[0, 0] * r[i, 0] + kappa[0, 1] * r[i, 1] + kappa[0, 2] * r[i, 2] - v[i, 0]
        w1 = kappa[1, 0] * r[i, 0] + kappa[1, 1] * r[i, 1] + kappa[1, 2] * r[i, 2] - v[i, 1]
        w2 = kappa[2, 0] * r[i, 0] + kappa[2, 1] * r[i, 1] + kappa[2, 2] * r[i, 2] - v[i, 2]
        g = (f_par - f_perp) * (a0 * w0 + a1 * w1 + a2 * w2)
        Fh[i, 0] = f_perp * w0 + g * a0
        Fh[i, 1] = f_perp * w1 + g * a1
        Fh[i, 2] = f_perp * w2 + g * a2
        # D p, then p x (D p)
        e0 = kappa[0, 0] * a0 + 0.5 * ((kappa[0, 1] + kappa[1, 0]) * a1
                                       + (kappa[0, 2] + kappa[2, 0]) * a2)
        e1 = kappa[1, 1] * a1 + 0.5 * ((kappa[1, 0] + kappa[0, 1]) * a0
                                       + (kappa[1, 2] + kappa[2, 1]) * a2)
        e2 = kappa[2, 2] * a2 + 0.5 * ((kappa[2, 0] + kappa[0, 2]) * a0
                                       + (kappa[2, 1] + kappa[1, 2]) * a1)
        x0 = a1 * e2 - a2 * e1
        x1 = a2 * e0 - a0 * e2
        x2 = a0 * e1 - a1 * e0
        d0 = omega[i, 0] - omega_inf[0]
        d1 = omega[i, 1] - omega_inf[1]
        d2 = omega[i, 2] - omega_inf[2]
        dp = a0 * d0 + a1 * d1 + a2 * d2
        Th[i, 0] = -r_across * (d0 - dp * a0) + r_line * x0 - r_spin * dp * a0
        Th[i, 1] = -r_across * (d1 - dp * a1) + r_line * x1 - r_spin * dp * a1
        Th[i, 2] = -r_across * (d2 - dp * a2) + r_line * x2 - r_spin * dp * a2


@njit(cache=True)
def bending_torques_listing(p: np.ndarray, k_b: float, Tb: np.ndarray) -> None:
    """``Tb[i] = -k_b theta_b n_b`` with the listing's ``theta_b = acos(p[i-1] . p[i])``.

    Eq. 2.75 with ``n_b = p[i-1] x p[i] / |p[i-1] x p[i]|`` (Appendix A, main code); the
    torque is set to zero when ``abs(1 - cos) < 10 eps``, as in the listing. ``acos`` of a
    cosine near 1 loses half the digits: an ulp of the cosine moves ``theta_b`` by
    ``eps / theta_b``.
    """
    for i in range(1, p.shape[0]):
        a0, a1, a2 = p[i - 1, 0], p[i - 1, 1], p[i - 1, 2]
        b0, b1, b2 = p[i, 0], p[i, 1], p[i, 2]
        cos_b = a0 * b0 + a1 * b1 + a2 * b2
        if abs(1.0 - cos_b) < GUARD:
            Tb[i, 0] = 0.0
            Tb[i, 1] = 0.0
            Tb[i, 2] = 0.0
        else:
            theta_b = math.acos(cos_b)
            n0 = -a2 * b1 + a1 * b2
            n1 = a2 * b0 - a0 * b2
            n2 = -a1 * b0 + a0 * b1
            norm_n = norm3(n0, n1, n2)
            f = -k_b * theta_b
            Tb[i, 0] = f * (n0 / norm_n)
            Tb[i, 1] = f * (n1 / norm_n)
            Tb[i, 2] = f * (n2 / norm_n)


@njit(cache=True)
def bending_torques_atan2(p: np.ndarray, k_b: float, Tb: np.ndarray) -> None:
    """``Tb[i] = -k_b theta_b n_b`` with ``theta_b = atan2(|p[i-1] x p[i]|, p[i-1] . p[i])``.

    Corrected variant (Eq. 2.75). ``atan2`` of the sine and cosine is accurate to an ulp
    of ``theta_b`` at every angle, where ``acos`` of the cosine loses half the digits near
    0. The torque is written ``-k_b (theta_b / s) (p[i-1] x p[i])`` with
    ``s = |p[i-1] x p[i]|``: ``theta_b / s = theta_b / sin theta_b`` tends to 1 as the
    joint straightens, so the torque vanishes smoothly with the angle and no guard is
    needed (``s = 0`` exactly gives zero torque).
    """
    for i in range(1, p.shape[0]):
        a0, a1, a2 = p[i - 1, 0], p[i - 1, 1], p[i - 1, 2]
        b0, b1, b2 = p[i, 0], p[i, 1], p[i, 2]
        n0 = a1 * b2 - a2 * b1
        n1 = a2 * b0 - a0 * b2
        n2 = a0 * b1 - a1 * b0
        s = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        theta_over_s = math.atan2(s, a0 * b0 + a1 * b1 + a2 * b2) / s if s > 0.0 else 1.0
        f = -k_b * theta_over_s
        Tb[i, 0] = f * n0
        Tb[i, 1] = f * n1
        Tb[i, 2] = f * n2


@njit(cache=True)
def twist_torques_listing(p: np.ndarray, u: np.ndarray, k_t: float, acos_form: bool,
                          Tt: np.ndarray) -> None:
    """``Tt[i] = -k_t theta_t p[i]`` (Eq. 2.76) with the listing's twist angle.

    ``theta_t`` is the angle between ``u[i-1]`` and its projection
    ``w = u[i-1] - (u[i-1] . p[i]) p[i]`` on the plane normal to ``p[i]`` (Appendix A,
    main code), i.e. ``asin |u[i-1] . p[i]|``: it involves ``u[i-1]`` and ``p[i]`` only and
    is never negative. ``acos_form=True`` evaluates it as the listing does,
    ``acos(u[i-1] . w / |w|)`` with the ``10 eps`` guard (the thesis variant);
    ``acos_form=False`` as ``atan2(|u[i-1] x w|, u[i-1] . w)`` (the same angle, accurate
    near 0; for ablation runs only).
    """
    for i in range(1, p.shape[0]):
        q0, q1, q2 = u[i - 1, 0], u[i - 1, 1], u[i - 1, 2]
        b0, b1, b2 = p[i, 0], p[i, 1], p[i, 2]
        qp = q0 * b0 + q1 * b1 + q2 * b2
        w0 = q0 - qp * b0
        w1 = q1 - qp * b1
        w2 = q2 - qp * b2
        if acos_form:
            cos_t = (q0 * w0 + q1 * w1 + q2 * w2) / norm3(w0, w1, w2)
            if abs(1.0 - cos_t) < GUARD:
                Tt[i, 0] = 0.0
                Tt[i, 1] = 0.0
                Tt[i, 2] = 0.0
                continue
            f = -k_t * math.acos(cos_t)
        else:
            c0 = q1 * w2 - q2 * w1
            c1 = q2 * w0 - q0 * w2
            c2 = q0 * w1 - q1 * w0
            f = -k_t * math.atan2(math.sqrt(c0 * c0 + c1 * c1 + c2 * c2),
                                  q0 * w0 + q1 * w1 + q2 * w2)
        Tt[i, 0] = f * b0
        Tt[i, 1] = f * b1
        Tt[i, 2] = f * b2


@njit(cache=True, inline="always")
def transported_body_vector(a0: float, a1: float, a2: float, b0: float, b1: float, b2: float,
                            q0: float, q1: float, q2: float) -> tuple[float, float, float]:
    """``q`` rotated by the minimal rotation taking the unit vector ``a`` to ``b``.

    The rotation about ``a x b`` by the angle between them (parallel transport from rod
    ``i - 1`` to rod ``i``), by Rodrigues' formula in a form free of ``sin`` and of any
    division but one: with ``c = a . b`` and ``n = a x b``,
    ``R q = c q + n x q + (n . q) n / (1 + c)``. Singular only for ``b = -a`` (a joint
    folded back on itself).
    """
    c = a0 * b0 + a1 * b1 + a2 * b2
    n0 = a1 * b2 - a2 * b1
    n1 = a2 * b0 - a0 * b2
    n2 = a0 * b1 - a1 * b0
    g = (n0 * q0 + n1 * q1 + n2 * q2) / (1.0 + c)
    return (c * q0 + (n1 * q2 - n2 * q1) + g * n0,
            c * q1 + (n2 * q0 - n0 * q2) + g * n1,
            c * q2 + (n0 * q1 - n1 * q0) + g * n2)


@njit(cache=True, inline="always")
def signed_twist_angle(p: np.ndarray, u: np.ndarray, i: int) -> float:
    """Signed twist of rod ``i`` relative to rod ``i - 1`` about ``p[i]`` (corrected).

    ``u[i-1]`` is parallel-transported onto rod ``i`` (:func:`transported_body_vector`),
    giving ``t``; the twist is the angle from ``t`` to ``u[i]``, positive when it turns
    right-handedly about ``p[i]``: ``atan2((t x u[i]) . p[i], t . u[i] - (t . p[i])
    (u[i] . p[i]))``. Both arguments are unchanged by components of ``t`` or ``u[i]``
    along ``p[i]``, so the angle is that of their projections on the plane normal to the
    rod. It is zero for a bent but untwisted chain, odd under a mirror reflection and
    unchanged by a rotation of the whole fibre.
    """
    b0, b1, b2 = p[i, 0], p[i, 1], p[i, 2]
    t0, t1, t2 = transported_body_vector(p[i - 1, 0], p[i - 1, 1], p[i - 1, 2], b0, b1, b2,
                                         u[i - 1, 0], u[i - 1, 1], u[i - 1, 2])
    w0, w1, w2 = u[i, 0], u[i, 1], u[i, 2]
    y = (t1 * w2 - t2 * w1) * b0 + (t2 * w0 - t0 * w2) * b1 + (t0 * w1 - t1 * w0) * b2
    x = (t0 * w0 + t1 * w1 + t2 * w2) - (t0 * b0 + t1 * b1 + t2 * b2) * (
        w0 * b0 + w1 * b1 + w2 * b2)
    return math.atan2(y, x)


@njit(cache=True)
def twist_angles(p: np.ndarray, u: np.ndarray, theta: np.ndarray) -> None:
    """``theta[i]`` = the signed twist of rod ``i`` relative to rod ``i - 1`` (``theta[0] = 0``).

    See :func:`signed_twist_angle`; ``theta`` has ``Nr`` entries.
    """
    theta[0] = 0.0
    for i in range(1, p.shape[0]):
        theta[i] = signed_twist_angle(p, u, i)


@njit(cache=True)
def twist_torques_transport(p: np.ndarray, u: np.ndarray, k_t: float, Tt: np.ndarray) -> None:
    """``Tt[i] = -k_t theta_t p[i]`` (Eq. 2.76) with the signed relative twist (corrected).

    ``theta_t`` is the twist of rod ``i`` relative to rod ``i - 1``
    (:func:`signed_twist_angle`). As in Eq. 2.78 (and the listing), ``Tt[i]`` acts on rod
    ``i`` and ``-Tt[i]`` on rod ``i - 1``: a positive twist (``u[i]`` turned right-handedly
    about ``p[i]`` from the transported ``u[i-1]``) is opposed on rod ``i`` and passed on,
    reversed, to rod ``i - 1``, so the pair restores the twist and exerts no net torque.
    """
    for i in range(1, p.shape[0]):
        f = -k_t * signed_twist_angle(p, u, i)
        Tt[i, 0] = f * p[i, 0]
        Tt[i, 1] = f * p[i, 1]
        Tt[i, 2] = f * p[i, 2]


@njit(cache=True)
def rod_loads_variant(chain: tuple, kappa: np.ndarray, omega_inf: np.ndarray, N: float,
                      k_b: float, k_t: float, fix_twist: bool, fix_angles: bool,
                      forces: tuple) -> None:
    """Hydrodynamic force and torque, bending and twisting torques of every rod.

    ``chain`` is ``(p, u, omega, r, v)``, ``forces`` ``(Fh, Th, Tb, Tt)``, written in place:

    * ``Fh[i] = 6 N (kappa . r[i] - v[i])`` (Eq. 2.73);
    * ``Th[i] = -2 N^3 (omega[i] - omega_inf)`` (Eq. 2.74);
    * ``Tb[i] = -k_b theta_b n_b`` with ``theta_b = acos(p[i-1] . p[i])`` and
      ``n_b = p[i-1] x p[i] / |p[i-1] x p[i]|`` (Eq. 2.75, with the listing's angle);
    * ``Tt[i] = -k_t theta_t p[i]`` (Eq. 2.76) with the listing's twist angle
      ``theta_t = acos(u[i-1] . w / |w|)``, ``w = u[i-1] - (u[i-1] . p[i]) p[i]``: it
      involves ``u[i-1]`` and ``p[i]`` only (Appendix A, main code).

    Both angles are set to zero when ``abs(1 - cos) < 10 eps``, as in the listing. The
    corrected forms are switched in by the flags:
    ``fix_twist``: the signed relative twist (:func:`twist_torques_transport`) in place of
    the listing's angle. ``fix_angles``: angles by ``atan2``, no guards
    (:func:`bending_torques_atan2`; the listing's twist angle, where it is kept, likewise).
    Both false: exactly the listing's arithmetic.
    """
    p, u, omega, r, v = chain
    Fh, Th, Tb, Tt = forces
    hydrodynamic_loads(omega, r, v, kappa, omega_inf, N, Fh, Th)
    elastic_torques(p, u, k_b, k_t, fix_twist, fix_angles, Tb, Tt)


@njit(cache=True)
def elastic_torques(p: np.ndarray, u: np.ndarray, k_b: float, k_t: float, fix_twist: bool,
                    fix_angles: bool, Tb: np.ndarray, Tt: np.ndarray) -> None:
    """Bending and twisting torques of :func:`rod_loads_variant` (its flags), in place."""
    if fix_angles:
        bending_torques_atan2(p, k_b, Tb)
    else:
        bending_torques_listing(p, k_b, Tb)
    if fix_twist:
        twist_torques_transport(p, u, k_t, Tt)
    else:
        twist_torques_listing(p, u, k_t, not fix_angles, Tt)


@njit(cache=True)
def loads(p: np.ndarray, u: np.ndarray, omega: np.ndarray, r: np.ndarray, v: np.ndarray,
          kappa: np.ndarray, omega_inf: np.ndarray, constants: np.ndarray, Fh: np.ndarray,
          Th: np.ndarray, Tb: np.ndarray, Tt: np.ndarray) -> None:
    """Every rod's loads as the flags of ``constants`` select them (step 6 of one step).

    The drag law by ``DRAG_SLENDER`` (:func:`slender_body_loads` or
    :func:`hydrodynamic_loads`), then :func:`elastic_torques` by ``FIX_TWIST`` and
    ``FIX_ANGLES``; with every flag off, :func:`rod_loads_variant` with both flags off.
    """
    if constants[DRAG_SLENDER] != 0.0:
        slender_body_loads(p, omega, r, v, kappa, omega_inf, constants[F_PAR],
                           constants[F_PERP], constants[R_LINE], constants[R_THICK],
                           constants[R_SPIN], Fh, Th)
    else:
        hydrodynamic_loads(omega, r, v, kappa, omega_inf, constants[N_BEADS], Fh, Th)
    elastic_torques(p, u, constants[K_BEND], constants[K_TWIST], constants[FIX_TWIST] != 0.0,
                    constants[FIX_ANGLES] != 0.0, Tb, Tt)


@njit(cache=True)
def _coupling_block(q0: float, q1: float, q2: float, out: np.ndarray, j: int) -> None:
    """``out[j] = I - 0.75 (|q|^2 I - q q^T)``, in the listing's order (get_X, Ksm)."""
    out[j, 0, 0] = 1.0 - 0.75 * q1**2 - 0.75 * q2**2
    out[j, 1, 1] = 1.0 - 0.75 * q0**2 - 0.75 * q2**2
    out[j, 2, 2] = 1.0 - 0.75 * q0**2 - 0.75 * q1**2
    out[j, 0, 1] = out[j, 1, 0] = 0.75 * q0 * q1
    out[j, 0, 2] = out[j, 2, 0] = 0.75 * q0 * q2
    out[j, 1, 2] = out[j, 2, 1] = 0.75 * q1 * q2


@njit(cache=True)
def constraint_system(
    p: np.ndarray,
    omega: np.ndarray,
    Fh: np.ndarray,
    Th: np.ndarray,
    Tb: np.ndarray,
    Tt: np.ndarray,
    N: float,
    Re: float,
    lower: np.ndarray,
    diag: np.ndarray,
    upper: np.ndarray,
    rhs: np.ndarray,
) -> None:
    """Blocks and right-hand side of the constraint-force system (Appendix A, get_X).

    Row ``j`` (``0 <= j < Nr - 1``) is the continuity of the joint between rods ``j`` and
    ``j + 1`` (Eq. 2.79 with Eqs. 2.77-2.78 substituted, i.e. Eq. 2.80 with the listing's
    constants ``0.75``, ``0.75 / N``, ``2 Re N^2 / pi``); its unknowns are the forces at
    joints ``j``, ``j + 1`` and ``j + 2`` (``X[j + 1]`` is unknown ``j``). With
    ``B(q) = I - 0.75 (|q|^2 I - q q^T)``::

        lower[j] = B(p[j]),  upper[j] = B(p[j + 1]),
        diag[j]  = -2 I - 0.75 (|p_j|^2 I - p_j p_j^T + |p_{j+1}|^2 I - p_{j+1} p_{j+1}^T),
        rhs[j]   = Fh[j+1] - Fh[j] - 0.75/N (T_j x p_j + T_{j+1} x p_{j+1})
                   - 2 Re N^2 / pi (w_j x (w_j x p_j) + w_{j+1} x (w_{j+1} x p_{j+1}))

    with ``T_j = Th[j] + Tb[j] - Tb[j+1] + Tt[j] - Tt[j+1]`` and ``w = omega``. The matrix
    is symmetric (``lower[j + 1] = upper[j]``) and negative definite, since its quadratic
    form is ``-sum |X_{i+1} - X_i|^2 - 0.75 sum (X_i + X_{i+1}) . (|p|^2 I - p p^T)
    (X_i + X_{i+1})`` with zero end forces; block elimination needs no pivoting.
    ``lower[0]`` and ``upper[Nr - 2]`` are filled but unused.
    """
    c1 = 0.75 / N
    c2 = 2.0 * Re * N**2 / math.pi
    for j in range(p.shape[0] - 1):
        a0, a1, a2 = p[j, 0], p[j, 1], p[j, 2]
        b0, b1, b2 = p[j + 1, 0], p[j + 1, 1], p[j + 1, 2]
        _coupling_block(a0, a1, a2, lower, j)
        _coupling_block(b0, b1, b2, upper, j)
        diag[j, 0, 0] = -2.0 - 0.75 * a1**2 - 0.75 * a2**2 - 0.75 * b1**2 - 0.75 * b2**2
        diag[j, 1, 1] = -2.0 - 0.75 * a0**2 - 0.75 * a2**2 - 0.75 * b0**2 - 0.75 * b2**2
        diag[j, 2, 2] = -2.0 - 0.75 * a0**2 - 0.75 * a1**2 - 0.75 * b0**2 - 0.75 * b1**2
        diag[j, 0, 1] = diag[j, 1, 0] = 0.75 * a0 * a1 + 0.75 * b0 * b1
        diag[j, 0, 2] = diag[j, 2, 0] = 0.75 * a0 * a2 + 0.75 * b0 * b2
        diag[j, 1, 2] = diag[j, 2, 1] = 0.75 * a1 * a2 + 0.75 * b1 * b2
        # torque sums on rods j and j + 1 (atemp and btemp of get_X)
        s0 = Th[j, 0] + Tb[j, 0] - Tb[j + 1, 0] + Tt[j, 0] - Tt[j + 1, 0]
        s1 = Th[j, 1] + Tb[j, 1] - Tb[j + 1, 1] + Tt[j, 1] - Tt[j + 1, 1]
        s2 = Th[j, 2] + Tb[j, 2] - Tb[j + 1, 2] + Tt[j, 2] - Tt[j + 1, 2]
        t0 = Th[j + 1, 0] + Tb[j + 1, 0] - Tb[j + 2, 0] + Tt[j + 1, 0] - Tt[j + 2, 0]
        t1 = Th[j + 1, 1] + Tb[j + 1, 1] - Tb[j + 2, 1] + Tt[j + 1, 1] - Tt[j + 2, 1]
        t2 = Th[j + 1, 2] + Tb[j + 1, 2] - Tb[j + 2, 2] + Tt[j + 1, 2] - Tt[j + 2, 2]
        # my_cross(atemp, p_j) + my_cross(btemp, p_{j+1})
        x0 = (-s2 * a1 + s1 * a2) + (-t2 * b1 + t1 * b2)
        x1 = (s2 * a0 - s0 * a2) + (t2 * b0 - t0 * b2)
        x2 = (-s1 * a0 + s0 * a1) + (-t1 * b0 + t0 * b1)
        # my_double_cross_special(omega, p) = omega x (omega x p), for rods j and j + 1
        w0, w1, w2 = omega[j, 0], omega[j, 1], omega[j, 2]
        z0, z1, z2 = omega[j + 1, 0], omega[j + 1, 1], omega[j + 1, 2]
        y0 = (-(w1**2) * a0 - w2**2 * a0 + w0 * w1 * a1 + w0 * w2 * a2) + (
            -(z1**2) * b0 - z2**2 * b0 + z0 * z1 * b1 + z0 * z2 * b2
        )
        y1 = (w0 * w1 * a0 - w0**2 * a1 - w2**2 * a1 + w1 * w2 * a2) + (
            z0 * z1 * b0 - z0**2 * b1 - z2**2 * b1 + z1 * z2 * b2
        )
        y2 = (w0 * w2 * a0 + w1 * w2 * a1 - w0**2 * a2 - w1**2 * a2) + (
            z0 * z2 * b0 + z1 * z2 * b1 - z0**2 * b2 - z1**2 * b2
        )
        rhs[j, 0] = (Fh[j + 1, 0] - Fh[j, 0]) - c1 * x0 - c2 * y0
        rhs[j, 1] = (Fh[j + 1, 1] - Fh[j, 1]) - c1 * x1 - c2 * y1
        rhs[j, 2] = (Fh[j + 1, 2] - Fh[j, 2]) - c1 * x2 - c2 * y2


@njit(cache=True)
def block_thomas_solve(
    lower: np.ndarray,
    diag: np.ndarray,
    upper: np.ndarray,
    rhs: np.ndarray,
    x: np.ndarray,
    work_c: np.ndarray,
    work_d: np.ndarray,
) -> None:
    """Solve a block-tridiagonal system with 3x3 blocks by block LU without pivoting.

    Row ``j`` reads ``lower[j] x[j-1] + diag[j] x[j] + upper[j] x[j+1] = rhs[j]``
    (``lower[0]`` and ``upper[m-1]`` are ignored). Forward sweep
    ``S_j = diag[j] - lower[j] C_{j-1}``, ``C_j = S_j^{-1} upper[j]``,
    ``d_j = S_j^{-1} (rhs[j] - lower[j] d_{j-1})``; back substitution
    ``x[j] = d_j - C_j x[j+1]``. ``S_j^{-1}`` by the adjugate. O(m) work; stable for the
    symmetric definite constraint system (its Schur complements ``S_j`` stay definite).
    ``work_c`` (m, 3, 3) and ``work_d`` (m, 3) are scratch; ``x`` (m, 3) may be a view.
    """
    _block_thomas(lower, diag, upper, rhs, diag.shape[0], x, 0, work_c, work_d)


@njit(cache=True)
def _block_thomas(
    lower: np.ndarray,
    diag: np.ndarray,
    upper: np.ndarray,
    rhs: np.ndarray,
    m: int,
    x: np.ndarray,
    offset: int,
    work_c: np.ndarray,
    work_d: np.ndarray,
) -> None:
    """:func:`block_thomas_solve` on the first ``m`` blocks, solution to ``x[offset:]``.

    (No array slicing, which costs reference counting in the time loop.)
    """
    # Deliberate twin: lockstep._eliminate_row repeats this elimination lane by lane,
    # operation for operation (the lockstep kernel must stay bit-identical to this one,
    # tests/rodchain/test_lockstep.py), and linalg3.inv3 is the same adjugate inverse for
    # the Radau LU and omega_rows (real or complex entries, no registers carried): edit the
    # three together.
    # C_{j-1} and d_{j-1}, carried in registers from one block to the next
    c00 = c01 = c02 = c10 = c11 = c12 = c20 = c21 = c22 = 0.0
    e0 = e1 = e2 = 0.0
    for j in range(m):
        s00, s01, s02 = diag[j, 0, 0], diag[j, 0, 1], diag[j, 0, 2]
        s10, s11, s12 = diag[j, 1, 0], diag[j, 1, 1], diag[j, 1, 2]
        s20, s21, s22 = diag[j, 2, 0], diag[j, 2, 1], diag[j, 2, 2]
        g0, g1, g2 = rhs[j, 0], rhs[j, 1], rhs[j, 2]
        if j > 0:
            l00, l01, l02 = lower[j, 0, 0], lower[j, 0, 1], lower[j, 0, 2]
            l10, l11, l12 = lower[j, 1, 0], lower[j, 1, 1], lower[j, 1, 2]
            l20, l21, l22 = lower[j, 2, 0], lower[j, 2, 1], lower[j, 2, 2]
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
        # adjugate inverse of S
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
        e0 = i00 * g0 + i01 * g1 + i02 * g2
        e1 = i10 * g0 + i11 * g1 + i12 * g2
        e2 = i20 * g0 + i21 * g1 + i22 * g2
        work_d[j, 0], work_d[j, 1], work_d[j, 2] = e0, e1, e2
        if j < m - 1:
            u00, u01, u02 = upper[j, 0, 0], upper[j, 0, 1], upper[j, 0, 2]
            u10, u11, u12 = upper[j, 1, 0], upper[j, 1, 1], upper[j, 1, 2]
            u20, u21, u22 = upper[j, 2, 0], upper[j, 2, 1], upper[j, 2, 2]
            c00 = i00 * u00 + i01 * u10 + i02 * u20
            c01 = i00 * u01 + i01 * u11 + i02 * u21
            c02 = i00 * u02 + i01 * u12 + i02 * u22
            c10 = i10 * u00 + i11 * u10 + i12 * u20
            c11 = i10 * u01 + i11 * u11 + i12 * u21
            c12 = i10 * u02 + i11 * u12 + i12 * u22
            c20 = i20 * u00 + i21 * u10 + i22 * u20
            c21 = i20 * u01 + i21 * u11 + i22 * u21
            c22 = i20 * u02 + i21 * u12 + i22 * u22
            work_c[j, 0, 0], work_c[j, 0, 1], work_c[j, 0, 2] = c00, c01, c02
            work_c[j, 1, 0], work_c[j, 1, 1], work_c[j, 1, 2] = c10, c11, c12
            work_c[j, 2, 0], work_c[j, 2, 1], work_c[j, 2, 2] = c20, c21, c22
    # back substitution x_j = d_j - C_j x_{j+1}
    y0, y1, y2 = e0, e1, e2
    x[offset + m - 1, 0], x[offset + m - 1, 1], x[offset + m - 1, 2] = y0, y1, y2
    for j in range(m - 2, -1, -1):
        z0 = work_d[j, 0] - (work_c[j, 0, 0] * y0 + work_c[j, 0, 1] * y1 + work_c[j, 0, 2] * y2)
        z1 = work_d[j, 1] - (work_c[j, 1, 0] * y0 + work_c[j, 1, 1] * y1 + work_c[j, 1, 2] * y2)
        z2 = work_d[j, 2] - (work_c[j, 2, 0] * y0 + work_c[j, 2, 1] * y1 + work_c[j, 2, 2] * y2)
        x[offset + j, 0], x[offset + j, 1], x[offset + j, 2] = z0, z1, z2
        y0, y1, y2 = z0, z1, z2


@njit(cache=True)
def constraint_forces(p: np.ndarray, omega: np.ndarray, forces: tuple, N: float, Re: float,
                      X: np.ndarray, work: tuple) -> None:
    """Internal constraint forces ``X`` (``Nr + 1`` joints, ends zero), Appendix A, get_X.

    ``forces`` is ``(Fh, Th, Tb, Tt)`` (:func:`loads`). Builds the system with
    :func:`constraint_system` and solves it with :func:`block_thomas_solve`; ``work`` is
    the tuple :data:`WORK`, its arrays with ``max(Nr - 1, 1)`` rows.
    """
    Fh, Th, Tb, Tt = forces
    lower, diag, upper, rhs, work_c, work_d = work
    Nr = p.shape[0]
    for c in range(3):
        X[0, c] = 0.0
        X[Nr, c] = 0.0
    if Nr < 2:
        return
    m = Nr - 1
    constraint_system(p, omega, Fh, Th, Tb, Tt, N, Re, lower, diag, upper, rhs)
    _block_thomas(lower, diag, upper, rhs, m, X, 1, work_c, work_d)


@njit(cache=True)
def initialise(p0: np.ndarray, u0: np.ndarray, centre: np.ndarray, state: tuple,
               kappa: np.ndarray, omega_inf: np.ndarray, constants: np.ndarray,
               work: tuple) -> None:
    """A straight fibre at rest centred at ``centre`` along ``p0`` (Appendix A, initial_condition).

    Every rod gets ``p0`` and ``u0`` (unit vectors, already normalised by the caller);
    ``omega = v = 0``, ``vm = 0``, ``rm = centre`` (the listing's is the origin); centres
    from :func:`rod_centres` (for a straight fibre the listing's ``rm`` and the centre of
    mass coincide); then the initial loads and constraint forces. ``state`` and ``work``
    are the tuples of :data:`STATE` and :data:`WORK`.
    """
    p, u, omega, r, v, rm, vm, Fh, Th, Tb, Tt, X = state
    N = constants[N_BEADS]
    Nr = p.shape[0]
    for i in range(Nr):
        for c in range(3):
            p[i, c] = p0[c]
            u[i, c] = u0[c]
            omega[i, c] = 0.0
            v[i, c] = 0.0
    for c in range(3):
        rm[c] = centre[c]
        vm[c] = 0.0
    for i in range(Nr + 1):
        for c in range(3):
            Tb[i, c] = 0.0
            Tt[i, c] = 0.0
            X[i, c] = 0.0
    if constants[FIX_CENTRE] != 0.0:
        centre_of_mass_chain(rm, p, N, r)
    else:
        rod_centres(rm, p, N, r)
    loads(p, u, omega, r, v, kappa, omega_inf, constants, Fh, Th, Tb, Tt)
    constraint_forces(p, omega, (Fh, Th, Tb, Tt), N, constants[RE], X, work)


@njit(cache=True, inline="always")
def _rotate(x: np.ndarray, i: int, w0: float, w1: float, w2: float, dt: float) -> None:
    """``x[i] <- (x[i] + omega x x[i] dt) / |...|`` (Eq. 2.82), Octave-style norm."""
    a0, a1, a2 = x[i, 0], x[i, 1], x[i, 2]
    n0 = a0 + (-w2 * a1 + w1 * a2) * dt
    n1 = a1 + (w2 * a0 - w0 * a2) * dt
    n2 = a2 + (-w1 * a0 + w0 * a1) * dt
    norm = norm3(n0, n1, n2)
    x[i, 0] = n0 / norm
    x[i, 1] = n1 / norm
    x[i, 2] = n2 / norm


@njit(cache=True, inline="always")
def _carry_body(a0: float, a1: float, a2: float, p: np.ndarray, u: np.ndarray, i: int,
                spin: float) -> None:
    """Carry ``u[i]`` with its rod from direction ``a`` to ``p[i]``, turning it by ``spin``.

    Corrected variant, step 3. The rod's rotation over the step is split into the swing
    that takes ``a`` to the new ``p[i]`` (the minimal rotation,
    :func:`transported_body_vector`) and the spin ``(omega . a) dt`` about the rod; ``u``
    gets both, ``u <- cos(spin) t + sin(spin) p x t`` with ``t`` the transported ``u``,
    then is projected on the plane normal to ``p[i]`` and normalised (round-off only). So
    ``u`` stays a unit vector normal to its rod and the frame ``(p, u)`` moves rigidly,
    whereas rotating ``p`` and ``u`` separately by Eq. 2.82 (the listing) is not a
    rotation: it loses ``u . p = 0`` at ``O((omega dt)^2)`` per step and turns the
    components of ``u`` along and across ``omega`` by different angles, which the
    twist angle would read as twist. ``p`` itself still follows Eq. 2.82.
    """
    b0, b1, b2 = p[i, 0], p[i, 1], p[i, 2]
    t0, t1, t2 = transported_body_vector(a0, a1, a2, b0, b1, b2, u[i, 0], u[i, 1], u[i, 2])
    cs, sn = math.cos(spin), math.sin(spin)
    n0 = cs * t0 + sn * (b1 * t2 - b2 * t1)
    n1 = cs * t1 + sn * (b2 * t0 - b0 * t2)
    n2 = cs * t2 + sn * (b0 * t1 - b1 * t0)
    d = n0 * b0 + n1 * b1 + n2 * b2
    n0 -= d * b0
    n1 -= d * b1
    n2 -= d * b2
    norm = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    u[i, 0] = n0 / norm
    u[i, 1] = n1 / norm
    u[i, 2] = n2 / norm


@njit(cache=True)
def step(state: tuple, kappa: np.ndarray, omega_inf: np.ndarray, constants: np.ndarray,
         r_old: np.ndarray, work: tuple) -> float:
    """Advance the state by one time step, in place, in Appendix A's order (module doc).

    The flags in ``constants`` (``FIX_TWIST``, ``FIX_CENTRE``, ``FIX_ANGLES``; all zero
    for the thesis variant) switch in the corrected steps; with all three off the
    arithmetic is the listing's, operation for operation.

    Returns the largest ``|omega_i|^2`` after the angular-velocity update and, with
    ``FIX_CENTRE``, also ``|vm - kappa . rm|^2`` (the centre's slip through the fluid), NaN
    if any is NaN, for the caller's stability check. ``state`` and ``work`` as in
    :func:`initialise`; ``r_old`` (Nr, 3) is scratch.
    """
    p, u, omega, r, v, rm, vm, Fh, Th, Tb, Tt, X = state
    Nr = p.shape[0]
    dt = constants[DT]
    Re = constants[RE]
    N = constants[N_BEADS]
    fix_centre = constants[FIX_CENTRE] != 0.0
    fix_twist = constants[FIX_TWIST] != 0.0
    prefactor = 3.0 * math.pi / (Re * 8.0 * N**3)
    omega_max2 = 0.0
    # 1. angular velocities (Eq. 2.78, listing constant)
    for i in range(Nr):
        a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
        f0 = X[i, 0] + X[i + 1, 0]
        f1 = X[i, 1] + X[i + 1, 1]
        f2 = X[i, 2] + X[i + 1, 2]
        m0 = Th[i, 0] + Tb[i, 0] - Tb[i + 1, 0] + Tt[i, 0] - Tt[i + 1, 0] - N * (-a2 * f1 + a1 * f2)
        m1 = Th[i, 1] + Tb[i, 1] - Tb[i + 1, 1] + Tt[i, 1] - Tt[i + 1, 1] - N * (a2 * f0 - a0 * f2)
        m2 = Th[i, 2] + Tb[i, 2] - Tb[i + 1, 2] + Tt[i, 2] - Tt[i + 1, 2] - N * (-a1 * f0 + a0 * f1)
        w0 = omega[i, 0] + dt * (prefactor * m0)
        w1 = omega[i, 1] + dt * (prefactor * m1)
        w2 = omega[i, 2] + dt * (prefactor * m2)
        omega[i, 0] = w0
        omega[i, 1] = w1
        omega[i, 2] = w2
        w_sq = w0 * w0 + w1 * w1 + w2 * w2
        if not (w_sq <= omega_max2):  # also propagates NaN
            omega_max2 = w_sq
    # 2. fibre centre
    if fix_centre:
        # corrected: centre of mass from the total hydrodynamic force (Eq. 2.77 summed over
        # the rods, internal forces cancel), translational prefactor pi / (2 N Re)
        alpha_t = math.pi / (2.0 * N * Re)
        for c in range(3):
            s = 0.0
            for i in range(Nr):
                s = s + Fh[i, c]
            vm[c] = vm[c] + dt * (alpha_t * (s / Nr))
            rm[c] = rm[c] + dt * vm[c]
        slip2 = 0.0
        for c in range(3):
            d = vm[c] - (kappa[c, 0] * rm[0] + kappa[c, 1] * rm[1] + kappa[c, 2] * rm[2])
            slip2 += d * d
        if not (slip2 <= omega_max2):
            omega_max2 = slip2
    else:
        # thesis: from the mean of the previous rod velocities (Eq. 2.81)
        for c in range(3):
            s = 0.0
            for i in range(Nr):
                s = s + v[i, c]
            rm[c] = rm[c] + dt * s / Nr
    # 3. explicit rotation of p (Eq. 2.82) and of u, renormalised
    for i in range(Nr):
        w0, w1, w2 = omega[i, 0], omega[i, 1], omega[i, 2]
        if fix_twist:
            # corrected: u moves with p as a rigid frame (transport + spin), see _carry_body
            a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
            _rotate(p, i, w0, w1, w2, dt)
            _carry_body(a0, a1, a2, p, u, i, (w0 * a0 + w1 * a1 + w2 * a2) * dt)
        else:
            _rotate(p, i, w0, w1, w2, dt)
            _rotate(u, i, w0, w1, w2, dt)
    # 4.-5. rod centres and finite-difference velocities (Eqs. 2.83-2.85)
    for i in range(Nr):
        for c in range(3):
            r_old[i, c] = r[i, c]
    if fix_centre:
        centre_of_mass_chain(rm, p, N, r)
    else:
        rod_centres(rm, p, N, r)
    for i in range(Nr):
        for c in range(3):
            v[i, c] = (r[i, c] - r_old[i, c]) / dt
    # 6.-7. loads and constraint forces at the new state
    loads(p, u, omega, r, v, kappa, omega_inf, constants, Fh, Th, Tb, Tt)
    constraint_forces(p, omega, (Fh, Th, Tb, Tt), N, Re, X, work)
    return omega_max2


@njit(cache=True)
def run(state: tuple, kappa: np.ndarray, omega_inf: np.ndarray, constants: np.ndarray,
        first_step: int, last_step: int, save_steps: np.ndarray, out: tuple,
        r_old: np.ndarray, work: tuple) -> int:
    """Take steps ``first_step .. last_step`` (the state is at ``first_step - 1``).

    After each step ``n`` found in the sorted ``save_steps``, frame ``k`` (its position
    there) of the outputs ``out = (p_out, u_out, r_out, rm_out)`` is written; a ``save_steps``
    entry equal to ``first_step - 1`` saves the incoming state. Stops and returns the step
    at which the value :func:`step` returns (``|omega_i|^2``, and the centre's squared slip
    with ``FIX_CENTRE``) exceeds ``constants[OMEGA_BOUND]^2`` or is NaN; returns -1 when
    all steps were taken. ``state``, ``r_old`` and ``work`` as in :func:`step`.
    """
    bound2 = constants[OMEGA_BOUND] ** 2
    n_save = save_steps.shape[0]
    k = 0
    while k < n_save and save_steps[k] < first_step - 1:
        k += 1
    if k < n_save and save_steps[k] == first_step - 1:
        _write_frame(state, k, out)
        k += 1
    for n in range(first_step, last_step + 1):
        omega_max2 = step(state, kappa, omega_inf, constants, r_old, work)
        if not (omega_max2 <= bound2):
            return n
        if k < n_save and save_steps[k] == n:
            _write_frame(state, k, out)
            k += 1
    return -1


@njit(cache=True)
def _write_frame(state: tuple, k: int, out: tuple) -> None:
    p, u, r, rm = state[0], state[1], state[3], state[5]
    p_out, u_out, r_out, rm_out = out
    for i in range(p.shape[0]):
        for c in range(3):
            p_out[k, i, c] = p[i, c]
            u_out[k, i, c] = u[i, c]
            r_out[k, i, c] = r[i, c]
    for c in range(3):
        rm_out[k, c] = rm[c]


class Fibres(NamedTuple):
    """Many fibres' initial states and the arrays their frames go to.

    Fibre ``f`` starts straight along ``p0[f]`` with body vector ``u0[f]`` (unit vectors),
    centred at ``centre0[f]``; its saved frames go to ``p_out[f]``, ``u_out[f]``,
    ``r_out[f]`` (frames, Nr, 3) and ``rm_out[f]`` (frames, 3); ``failed_at[f]`` receives
    the step at which it went unstable, or -1. Immutable, and a tuple, which is what
    numba's nopython mode accepts (a dataclass it does not).
    """

    p0: np.ndarray
    u0: np.ndarray
    centre0: np.ndarray
    p_out: np.ndarray
    u_out: np.ndarray
    r_out: np.ndarray
    rm_out: np.ndarray
    failed_at: np.ndarray

    @classmethod
    def allocate(cls, p0: np.ndarray, u0: np.ndarray, centre0: np.ndarray, n_frames: int,
                 Nr: int) -> Fibres:
        """These starts (each ``(n_fibres, 3)``) with zeroed frames and ``failed_at = -1``."""
        n = p0.shape[0]
        return cls(p0, u0, centre0, *(np.zeros((n, n_frames, Nr, 3)) for _ in range(3)),
                   np.zeros((n, n_frames, 3)), np.full(n, -1, dtype=np.int64))


class Flow(NamedTuple):
    """What every fibre of a batch shares: the velocity gradient ``kappa`` (nondimensional,
    ``kappa_hat``), the flow's angular velocity ``omega_inf`` and the constants vector
    (indices :data:`DT` ...; :func:`fibrepro.rodchain.simulate.kernel_constants`)."""

    kappa: np.ndarray
    omega_inf: np.ndarray
    constants: np.ndarray


@njit(cache=True)
def _one_of_many(fibres: Fibres, flow: Flow, n_steps: int, save_steps: np.ndarray,
                 f: int) -> None:
    """Fibre ``f`` of :func:`simulate_many`: its own state and work arrays, initialised,
    then :func:`run`. (A function of its own: numba 0.68 loses a store made directly in
    a ``prange`` body into an array unpacked from a tuple argument, but keeps it here.)"""
    p0, u0, centre0, p_out, u_out, r_out, rm_out, failed_at = fibres
    kappa, omega_inf, constants = flow
    Nr = p_out.shape[2]
    m = max(Nr - 1, 1)
    rods = (Nr, 3)
    joints = (Nr + 1, 3)
    state = (np.empty(rods), np.empty(rods), np.empty(rods), np.empty(rods),
             np.empty(rods), np.empty(3), np.empty(3), np.empty(rods), np.empty(rods),
             np.empty(joints), np.empty(joints), np.empty(joints))
    work = (np.empty((m, 3, 3)), np.empty((m, 3, 3)), np.empty((m, 3, 3)),
            np.empty((m, 3)), np.empty((m, 3, 3)), np.empty((m, 3)))
    initialise(p0[f], u0[f], centre0[f], state, kappa, omega_inf, constants, work)
    failed_at[f] = run(state, kappa, omega_inf, constants, 1, n_steps, save_steps,
                       (p_out[f], u_out[f], r_out[f], rm_out[f]), np.empty(rods), work)


@njit(cache=True, parallel=True)
def simulate_many(fibres: Fibres, flow: Flow, n_steps: int, save_steps: np.ndarray) -> None:
    """Many fibres with identical parameters and different initial states, in parallel.

    Every fibre of ``fibres`` is initialised (:func:`initialise`) and advanced ``n_steps``
    steps by :func:`run`, saving after the steps ``save_steps``. Work arrays are allocated
    once per fibre, outside its time loop; ``prange`` spreads the fibres over numba's
    threads (``numba.set_num_threads``).
    """
    for f in prange(fibres.p0.shape[0]):
        _one_of_many(fibres, flow, n_steps, save_steps, f)
