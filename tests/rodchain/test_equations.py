"""The printed equations of Sec. 2.3.4 against the listing's: which are consistent.

* Constants of Eqs. 2.77, 2.78, 2.80. The constraint forces ``X`` of Eq. 2.80 are meant
  to make the joints move together (Eq. 2.79) when the rods are advanced by Eqs. 2.77
  and 2.78. Substituting, Eq. 2.80's three coefficients are
  ``alpha_r N^2 / alpha_t``, ``alpha_r N / alpha_t`` and ``N / alpha_t`` for the
  translational and angular prefactors ``alpha_t``, ``alpha_r``. The listing's
  ``0.75, 0.75 / N, 2 Re N^2 / pi`` with its ``alpha_r = 3 pi / (8 Re N^3)`` need
  ``alpha_t = pi / (2 N Re)``, the cylinder's mass in these units; the printed
  ``3, 1 / N, 2 Re N^2`` cannot all hold for any ``alpha_t, alpha_r`` (the first needs
  ``alpha_r N^2 / alpha_t = 3``, the second 1); with the printed Eqs. 2.77-2.78
  (``1 / (2 N Re)``, ``1 / (2 N^3 Re)``) they hold if the 3 is a 1. The listing's ratio
  ``alpha_r / alpha_t = 3 / (4 N^2)`` is that of a rod's moment of inertia about its
  end, ``m L^2 / 3`` with ``L = 2 N a``; about its centre, ``m L^2 / 12``, the ratio is
  ``3 / N^2`` and the coefficients ``3, 3 / N``: the printed 3 is that value.
* Eq. 2.83's left half and the listing's get_r.
* The printed bending and twisting angles divide a dot product by its own absolute value.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.rodchain import RodChainParameters
from fibrepro.rodchain import reference_numpy as ref

PARAMS = RodChainParameters(Nr=5, N=2, Re=0.1, stiffness=2e3)
N, Re = PARAMS.N, PARAMS.Re
#: name -> ((c0, c1, c2) of Eq. 2.80, alpha_t, alpha_r)
CONSTANTS = {
    "listing": ((0.75, 0.75 / N, 2 * Re * N**2 / math.pi), math.pi / (2 * N * Re),
                3 * math.pi / (8 * Re * N**3)),
    "printed": ((3.0, 1 / N, 2 * Re * N**2), 1 / (2 * N * Re), 1 / (2 * N**3 * Re)),
    "printed, 3 -> 1": ((1.0, 1 / N, 2 * Re * N**2), 1 / (2 * N * Re), 1 / (2 * N**3 * Re)),
    "listing get_X, printed 2.77-2.78": ((0.75, 0.75 / N, 2 * Re * N**2 / math.pi),
                                         1 / (2 * N * Re), 1 / (2 * N**3 * Re)),
    # a rod's moment of inertia about its centre, m L^2 / 12, instead of the listing's
    # m L^2 / 3 (about its end): alpha_r = 3 alpha_t / N^2, coefficients 3, 3 / N
    "centroidal inertia": ((3.0, 3.0 / N, 2 * Re * N**2 / math.pi), math.pi / (2 * N * Re),
                           3 * math.pi / (2 * Re * N**3)),
}
CONSISTENT = {"listing": True, "printed": False, "printed, 3 -> 1": True,
              "listing get_X, printed 2.77-2.78": False, "centroidal inertia": True}


def accelerations(p, omega, Fh, T, coefficients, alpha_t, alpha_r):
    """X from Eq. 2.80 with the given coefficients; then dv/dt (2.77) and dw/dt (2.78)."""
    Nr = p.shape[0]
    zeros = np.zeros((Nr + 1, 3))
    X = ref.constraint_forces(p, omega, Fh, T, zeros, zeros, PARAMS, coefficients)
    dv = alpha_t * (Fh + X[:-1] - X[1:])
    dw = alpha_r * (T - N * np.cross(p, X[:-1] + X[1:]))
    return dv, dw


def joint_acceleration_mismatch(p, omega, dv, dw):
    """Eq. 2.79, left side minus right side, at each of the Nr - 1 joints."""
    head = dv + N * np.cross(dw, p) + N * np.cross(omega, np.cross(omega, p))
    tail = dv - N * np.cross(dw, p) - N * np.cross(omega, np.cross(omega, p))
    return head[:-1] - tail[1:]


def worst_joint_mismatch(name: str) -> float:
    """Random rods, spins, forces and torques (20 seeded draws): the largest mismatch of
    the joint accelerations of Eq. 2.79 with the constants ``name``, relative to the
    accelerations themselves."""
    rng = np.random.default_rng(4)
    worst = 0.0
    for _ in range(20):
        p = rng.normal(size=(PARAMS.Nr, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        omega, Fh, T = (rng.normal(size=(PARAMS.Nr, 3)) for _ in range(3))
        dv, dw = accelerations(p, omega, Fh, T, *CONSTANTS[name])
        scale = np.abs(dv).max() + N * np.abs(dw).max()
        worst = max(worst, np.abs(joint_acceleration_mismatch(p, omega, dv, dw)).max() / scale)
    return worst


@pytest.mark.parametrize("name", sorted(CONSTANTS))
def test_which_constants_satisfy_the_joint_condition(name):
    """Random rods, spins, forces and torques: the joint accelerations of Eq. 2.79."""
    worst = worst_joint_mismatch(name)
    if CONSISTENT[name]:
        assert worst < 1e-13
    else:
        assert worst > 0.05


def free_rod_gap(name: str, dt: float, t_end: float = 0.5) -> float:
    """Integrate every rod on its own (Eqs. 2.77-2.78, no get_r) with X from Eq. 2.80.

    A flexible chain, tilted into the compressional quadrant, starts straight and at
    rest; positions, directions and velocities advance by the explicit scheme of the
    listing (velocities first, then positions and directions). Returns the largest joint
    gap ``|r_i + N p_i - (r_{i+1} - N p_{i+1})|`` met, in fibre radii.
    """
    coefficients, alpha_t, alpha_r = CONSTANTS[name]
    Nr = PARAMS.Nr
    p = np.tile([0.5, 0.5, -(0.5**0.5)], (Nr, 1))
    u = np.tile([0.0, 1.0, 0.0], (Nr, 1))
    omega, v = np.zeros((Nr, 3)), np.zeros((Nr, 3))
    r = ref.rod_centres(np.zeros(3), p, N)
    gap = 0.0
    for _ in range(round(t_end / dt)):
        Fh, Th, Tb, _ = ref.rod_loads(p, u, omega, r, v, PARAMS)
        T = Th + Tb[:-1] - Tb[1:]
        dv, dw = accelerations(p, omega, Fh, T, coefficients, alpha_t, alpha_r)
        omega = omega + dt * dw
        v = v + dt * dv
        p = p + dt * np.cross(omega, p)
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        r = r + dt * v
        gap = max(gap, np.abs(r[:-1] + N * p[:-1] - r[1:] + N * p[1:]).max())
    return gap


def test_with_consistent_constants_the_joints_stay_together_over_a_run():
    """Listing constants: the gap is the scheme's first-order error (halves with dt,
    ~4e-4 radii at dt = 1e-3); printed Eqs. 2.77, 2.78, 2.80: the rods drift apart by
    ~0.5 radii in half a flow unit whatever dt."""
    listing = [free_rod_gap("listing", dt) for dt in (1e-3, 5e-4)]
    assert listing[0] < 1e-3
    assert listing[0] / listing[1] == pytest.approx(2.0, rel=0.02)
    printed = free_rod_gap("printed", 1e-3)
    assert printed > 0.2 > 100 * listing[0]


def printed_eq_2_83_left_half(rm, p, N):
    """Eq. 2.83 (odd Nr) as printed: the left half sums ``p_{n-1} + p_n``."""
    Nr = p.shape[0]
    mid = (Nr - 1) // 2  # 0-based index of rod (Nr + 1)/2
    r = ref.rod_centres(rm, p, N)
    for i in range(mid - 1, 0, -1):  # needs p_{n-1}: rod 1 (index 0) has none
        r[i] = rm - N * sum(p[n - 1] + p[n] for n in range(i, mid))
    return r


def test_get_r_is_the_joined_chain_and_printed_eq_2_83_is_not():
    rng = np.random.default_rng(8)
    p = rng.normal(size=(7, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    rm = rng.normal(size=3)
    for r, joined in ((ref.rod_centres(rm, p, 2), True),
                      (printed_eq_2_83_left_half(rm, p, 2), False)):
        gaps = np.linalg.norm(r[:-1] + 2 * p[:-1] - (r[1:] - 2 * p[1:]), axis=1)
        if joined:
            assert gaps.max() < 1e-14
        else:
            assert gaps[:2].max() > 0.1  # the left half comes apart


def test_printed_angle_formulas_can_only_give_zero_or_pi():
    """acos(x / |x|) for a scalar x (Eqs. 2.75-2.76 as printed) is 0 or pi."""
    rng = np.random.default_rng(9)
    x = rng.normal(size=1000)
    printed = np.arccos(x / np.abs(x))
    assert set(np.unique(printed)) == {0.0, math.pi}
