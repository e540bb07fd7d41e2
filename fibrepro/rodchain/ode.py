"""The corrected rod chain as a first-order ODE ``y' = f(t, y)``, and integrators for it.

Variant "corrected" of :mod:`fibrepro.rodchain.kernels` advances the rod chain of thesis
Sec. 2.3.4 (Eqs. 2.73-2.85) with the first-order explicit scheme of Appendix A: explicit
Euler for the angular velocities, rotation of the rods by the new angular velocities, rod
centres rebuilt from the chain geometry, rod velocities by finite differences of the
centres (Eq. 2.85). Here the same physics is written as an ODE, so that it can be
integrated by any method, to any accuracy, and the error of the thesis scheme measured.

State
-----
For ``Nr`` rods, ``y`` has ``7 Nr + 5`` entries (:class:`Layout`):

=================  ==========  ===============================================
``p``              ``3 Nr``    rod unit directions ``p_i`` (row-major)
``omega``          ``3 Nr``    rod angular velocities ``omega_i``
``theta``          ``Nr - 1``  signed twist of rod ``i`` relative to rod ``i - 1``
``x_cm``           ``3``       centre of mass of the fibre
``v_cm``           ``3``       its velocity
=================  ==========  ===============================================

Why this state. Every load is a function of it: the hydrodynamic force (Eq. 2.73) needs
the rod centres and velocities, which the chain geometry gives from ``x_cm, p`` and
``v_cm, p, omega`` (below); the hydrodynamic torque (Eq. 2.74) needs ``omega``; the
bending torque (Eq. 2.75) needs ``p``; the twisting torque (Eq. 2.76) needs ``p`` and the
twist angles; the constraint forces (Eq. 2.80) need all of these. The body vectors
``u_i`` enter nothing but the twist angles: given the ``p_i`` and the ``Nr - 1`` angles,
the ``u_i`` are fixed up to one common turn of rod 1's body vector about ``p_1``, on which
no load depends. So ``theta`` (``Nr - 1`` numbers) replaces the ``3 Nr`` components of the
``u_i``, which carry ``2 Nr`` constraints (``|u_i| = 1``, ``u_i . p_i = 0``) and that one
idle angle; it also cannot wrap at ``+-pi`` as an angle read off two vectors does. The
``p_i`` are kept as unit 3-vectors (2 degrees of freedom in 3 numbers): any pair of
angles is singular somewhere on the sphere. The centre of mass does not feed back into
the shape (the constraint system uses differences of the rod forces, in which the
uniform part cancels), but it is part of the model and costs 6 numbers.

Equations
---------
With ``q_i = omega_i x p_i`` (``d p_i / dt``, the continuous form of Eq. 2.82):

* ``d p_i / dt = omega_i x p_i``;
* ``d omega_i / dt = 3 pi / (8 Re N^3) [Th_i + Tb_i - Tb_{i+1} + Tt_i - Tt_{i+1}
  - N p_i x (X_i + X_{i+1})]`` (Eq. 2.78 with the listing's prefactor, as the kernels);
* ``d theta_i / dt = (p_{i-1} + p_i) . (omega_i - omega_{i-1}) / (1 + p_{i-1} . p_i)``;
* ``d x_cm / dt = v_cm``, ``d v_cm / dt = pi / (2 N Re) mean_i Fh_i`` (Eq. 2.77 summed
  over the rods, the constraint forces cancelling, as the kernels' ``FIX_CENTRE``).

The rod centres are the kernels' :func:`~.kernels.centre_of_mass_chain` of ``x_cm`` and
the ``p_i`` (consecutive rods share a joint, Eqs. 2.83-2.84, mean of the centres
``x_cm``). That map is linear in ``(x_cm, p)``, so its time derivative is the same map
applied to ``(v_cm, q)``: the rod velocities are ``v = centre_of_mass_chain(v_cm, q)``,
i.e. ``v_i = v_cm + N sum_n c_in q_n`` with the chain's coefficients, the exact kinematic
velocities where the kernels difference the centres (Eq. 2.85). These velocities satisfy
the joint condition ``v_i + N q_i = v_{i+1} - N q_{i+1}`` identically, so the
acceleration that the constraint forces of Eq. 2.80 enforce (Eq. 2.79) is the one the
chain makes; and their mean is ``v_cm``.

The twist rate. The signed twist ``theta_i`` of the kernels
(:func:`~.kernels.signed_twist_angle`) is the turn about ``p_i`` of the relative rotation
``R_i R_{i-1}^T`` of the two rods' frames after the minimal rotation ``T`` taking
``p_{i-1}`` to ``p_i``: ``R_i R_{i-1}^T = Rot(p_i, theta_i) T(p_{i-1}, p_i)``.
Differentiating, with the frames turning at ``omega_i``, ``omega_{i-1}``:
``d theta_i / dt = p_i . (omega_i - R omega_{i-1}) - p_i . Omega_T``, where ``Omega_T``
is the angular velocity of ``T``. ``p_i . R omega_{i-1} = p_{i-1} . omega_{i-1}``, and
``p_i . Omega_T = -(p_{i-1} x p_i) . (q_{i-1} + q_i) / (1 + p_{i-1} . p_i)`` (the
holonomy of the transport; ``T`` leaves ``p_{i-1} x p_i`` fixed); together they collapse
to the formula above: the component of the relative angular velocity along the
bisector of the two rods, divided by ``cos(theta_b / 2)`` (``theta_b`` the bending
angle), i.e. ``p . (omega_i - omega_{i-1})`` for a straight joint. (Checked against finite
differences of the kernels' angle in ``tests/rodchain/test_ode.py``.)

Only the corrected variant is written as an ODE. The thesis variant's centre (Eq. 2.81
with finite-difference velocities) moves by a shape change per step, not per unit time,
and has no ``dt -> 0`` limit (``tests/rodchain/test_corrected.py``); its twist angle (a
function of ``u_{i-1}`` and ``p_i`` only) would need the ``u_i`` in the state. Its rod
directions do converge, at first order, and the work-precision benchmark measures the
thesis scheme against that limit instead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from . import kernels
from .omega_rows import omega_rows
from .parameters import RodChainParameters
from .simulate import _centre, initial_vectors

#: positions in the float constants vector of the right-hand side
C_N, C_RE, C_KB, C_KT, C_ROT, C_TRANS = range(6)
#: the drag-law flag (1.0: slender-body drag) and a rod's slender-body resistances, as the
#: kernels' ``DRAG_SLENDER``, ``F_PAR`` ... ``R_SPIN``
C_SLENDER, C_FPAR, C_FPERP, C_RLINE, C_RTHICK, C_RSPIN = range(6, 12)
N_ODE_CONSTANTS = 12


# ----------------------------------------------------------------------------- layout
@dataclass(frozen=True)
class Layout:
    """Offsets of the blocks of the state vector for ``Nr`` rods (module docstring)."""

    Nr: int

    @property
    def p(self) -> slice:
        return slice(0, 3 * self.Nr)

    @property
    def omega(self) -> slice:
        return slice(3 * self.Nr, 6 * self.Nr)

    @property
    def theta(self) -> slice:
        return slice(6 * self.Nr, 7 * self.Nr - 1)

    @property
    def x_cm(self) -> slice:
        return slice(7 * self.Nr - 1, 7 * self.Nr + 2)

    @property
    def v_cm(self) -> slice:
        return slice(7 * self.Nr + 2, 7 * self.Nr + 5)

    @property
    def size(self) -> int:
        return 7 * self.Nr + 5

    def unpack(self, y: ArrayLike) -> dict[str, NDArray[np.float64]]:
        """The blocks of ``y`` (shape ``(..., size)``) as arrays: ``p`` and ``omega`` with
        shape ``(..., Nr, 3)``, ``theta`` ``(..., Nr - 1)``, ``x_cm`` and ``v_cm``
        ``(..., 3)``."""
        y = np.asarray(y, dtype=np.float64)
        lead = y.shape[:-1]
        return {"p": y[..., self.p].reshape(*lead, self.Nr, 3),
                "omega": y[..., self.omega].reshape(*lead, self.Nr, 3),
                "theta": y[..., self.theta], "x_cm": y[..., self.x_cm],
                "v_cm": y[..., self.v_cm]}

    def pack(self, p: ArrayLike, omega: ArrayLike, theta: ArrayLike, x_cm: ArrayLike,
             v_cm: ArrayLike) -> NDArray[np.float64]:
        """The state vector of one configuration (inverse of :meth:`unpack`)."""
        y = np.empty(self.size)
        y[self.p] = np.asarray(p, dtype=np.float64).reshape(-1)
        y[self.omega] = np.asarray(omega, dtype=np.float64).reshape(-1)
        y[self.theta] = np.asarray(theta, dtype=np.float64).reshape(-1)
        y[self.x_cm] = x_cm
        y[self.v_cm] = v_cm
        return y


def ode_constants(params: RodChainParameters) -> NDArray[np.float64]:
    """Constants of the right-hand side: ``N, Re, k_b, k_t`` and the two prefactors.

    The angular prefactor ``3 pi / (8 Re N^3)`` and the translational ``pi / (2 N Re)``
    are those of the kernels (:attr:`RodChainParameters.angular_prefactor`,
    :attr:`RodChainParameters.translational_prefactor`).
    """
    c = np.empty(N_ODE_CONSTANTS)
    c[C_N] = params.N
    c[C_RE] = params.Re
    c[C_KB] = params.bending_constant
    c[C_KT] = params.torsion_constant
    c[C_ROT] = params.angular_prefactor
    c[C_TRANS] = params.translational_prefactor
    c[C_SLENDER] = float(params.drag_law == "slender_body")
    c[C_FPAR], c[C_FPERP], c[C_RLINE], c[C_RTHICK], c[C_RSPIN] = params.slender_body_resistances
    return c


def workspace(Nr: int) -> tuple[NDArray[np.float64], ...]:
    """Scratch arrays of :func:`rhs` for ``Nr`` rods, allocated once per integration.

    ``(p, omega, q, r, v, Fh, Th, Tb, Tt, X, x_cm, v_cm, lower, diag, upper, rhs, work_c,
    work_d)``: per-rod ``(Nr, 3)``, per-joint ``(Nr + 1, 3)``, the constraint system's
    blocks ``(max(Nr - 1, 1), 3[, 3])``. After a call of :func:`rhs` they hold that
    state's rod centres, velocities, loads and constraint forces.
    """
    m = max(Nr - 1, 1)
    rods = [np.zeros((Nr, 3)) for _ in range(7)]
    joints = [np.zeros((Nr + 1, 3)) for _ in range(3)]
    return (*rods, *joints, np.zeros(3), np.zeros(3), np.zeros((m, 3, 3)),
            np.zeros((m, 3, 3)), np.zeros((m, 3, 3)), np.zeros((m, 3)), np.zeros((m, 3, 3)),
            np.zeros((m, 3)))


# ----------------------------------------------------------------- right-hand side
@njit(cache=True)
def rhs(y: np.ndarray, kappa: np.ndarray, omega_inf: np.ndarray, c: np.ndarray,
        ws: tuple, dydt: np.ndarray) -> None:
    """``dydt = f(y)`` for the corrected rod chain (module docstring), in place.

    The loads are the kernels' functions, so there is one physics: rod centres and
    velocities by :func:`~.kernels.centre_of_mass_chain` (Eqs. 2.83-2.84, and their time
    derivative), :func:`~.kernels.hydrodynamic_loads` (Eqs. 2.73-2.74),
    :func:`~.kernels.bending_torques_atan2` (Eq. 2.75), the twisting torque
    ``-k_t theta_i p_i`` (Eq. 2.76, with the state's signed twist as
    :func:`~.kernels.twist_torques_transport` has it from the body vectors) and
    :func:`~.kernels.constraint_forces` (Eq. 2.80, block Thomas). The flow is autonomous,
    so ``f`` does not depend on ``t``. ``ws`` is :func:`workspace`; nothing is allocated.
    """
    (p, omega, q, r, v, Fh, Th, Tb, Tt, X, x_cm, v_cm, lower, diag, upper, sys_rhs,
     work_c, work_d) = ws
    Nr = p.shape[0]
    N = c[C_N]
    k_t = c[C_KT]
    w_off = 3 * Nr
    th_off = 6 * Nr
    cm_off = 7 * Nr - 1
    for i in range(Nr):
        for k in range(3):
            p[i, k] = y[3 * i + k]
            omega[i, k] = y[w_off + 3 * i + k]
    for k in range(3):
        x_cm[k] = y[cm_off + k]
        v_cm[k] = y[cm_off + 3 + k]
    for i in range(Nr):
        a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
        w0, w1, w2 = omega[i, 0], omega[i, 1], omega[i, 2]
        q[i, 0] = w1 * a2 - w2 * a1
        q[i, 1] = w2 * a0 - w0 * a2
        q[i, 2] = w0 * a1 - w1 * a0
    # rod centres and their exact velocities: the chain map and its time derivative
    kernels.centre_of_mass_chain(x_cm, p, N, r)
    kernels.centre_of_mass_chain(v_cm, q, N, v)
    if c[C_SLENDER] != 0.0:
        kernels.slender_body_loads(p, omega, r, v, kappa, omega_inf, c[C_FPAR], c[C_FPERP],
                                   c[C_RLINE], c[C_RTHICK], c[C_RSPIN], Fh, Th)
    else:
        kernels.hydrodynamic_loads(omega, r, v, kappa, omega_inf, N, Fh, Th)
    for k in range(3):
        Tb[0, k] = 0.0
        Tb[Nr, k] = 0.0
        Tt[0, k] = 0.0
        Tt[Nr, k] = 0.0
    kernels.bending_torques_atan2(p, c[C_KB], Tb)
    for i in range(1, Nr):
        f = -k_t * y[th_off + i - 1]
        Tt[i, 0] = f * p[i, 0]
        Tt[i, 1] = f * p[i, 1]
        Tt[i, 2] = f * p[i, 2]
    kernels.constraint_forces(p, omega, (Fh, Th, Tb, Tt), N, c[C_RE], X,
                              (lower, diag, upper, sys_rhs, work_c, work_d))
    # d p / dt and d omega / dt (Eq. 2.78)
    alpha_r = c[C_ROT]
    for i in range(Nr):
        a0, a1, a2 = p[i, 0], p[i, 1], p[i, 2]
        f0 = X[i, 0] + X[i + 1, 0]
        f1 = X[i, 1] + X[i + 1, 1]
        f2 = X[i, 2] + X[i + 1, 2]
        m0 = Th[i, 0] + Tb[i, 0] - Tb[i + 1, 0] + Tt[i, 0] - Tt[i + 1, 0] - N * (a1 * f2 - a2 * f1)
        m1 = Th[i, 1] + Tb[i, 1] - Tb[i + 1, 1] + Tt[i, 1] - Tt[i + 1, 1] - N * (a2 * f0 - a0 * f2)
        m2 = Th[i, 2] + Tb[i, 2] - Tb[i + 1, 2] + Tt[i, 2] - Tt[i + 1, 2] - N * (a0 * f1 - a1 * f0)
        dydt[3 * i] = q[i, 0]
        dydt[3 * i + 1] = q[i, 1]
        dydt[3 * i + 2] = q[i, 2]
        dydt[w_off + 3 * i] = alpha_r * m0
        dydt[w_off + 3 * i + 1] = alpha_r * m1
        dydt[w_off + 3 * i + 2] = alpha_r * m2
    # twist rates
    for i in range(1, Nr):
        s0 = p[i - 1, 0] + p[i, 0]
        s1 = p[i - 1, 1] + p[i, 1]
        s2 = p[i - 1, 2] + p[i, 2]
        cos_b = p[i - 1, 0] * p[i, 0] + p[i - 1, 1] * p[i, 1] + p[i - 1, 2] * p[i, 2]
        dw = (s0 * (omega[i, 0] - omega[i - 1, 0]) + s1 * (omega[i, 1] - omega[i - 1, 1])
              + s2 * (omega[i, 2] - omega[i - 1, 2]))
        dydt[th_off + i - 1] = dw / (1.0 + cos_b)
    # centre of mass (Eq. 2.77 summed over the rods)
    alpha_t = c[C_TRANS]
    for k in range(3):
        s = 0.0
        for i in range(Nr):
            s = s + Fh[i, k]
        dydt[cm_off + k] = v_cm[k]
        dydt[cm_off + 3 + k] = alpha_t * (s / Nr)


# ------------------------------------------------------------------------ Jacobian
@njit(cache=True)
def jacobian(y: np.ndarray, f0: np.ndarray, kappa: np.ndarray, omega_inf: np.ndarray,
             c: np.ndarray, ws: tuple, J: np.ndarray, y_work: np.ndarray,
             f_work: np.ndarray, differences: bool = False) -> int:
    """The Jacobian ``J = df/dy`` at ``y`` (``f0 = f(y)``), dense ``(n, n)``, in place.

    The rows of ``p``, ``theta`` and the centre of mass are written analytically
    (:func:`jacobian_sparsity` gives their pattern):

    * ``d(omega_i x p_i)/dp_i = [omega_i]_x`` and ``d/d omega_i = -[p_i]_x``;
    * ``theta_i' = s . w / (1 + c)`` with ``s = p_{i-1} + p_i``, ``w = omega_i -
      omega_{i-1}``, ``c = p_{i-1} . p_i``: ``d/d omega_i = -d/d omega_{i-1} =
      s / (1 + c)``, ``d/dp_{i-1} = w / (1 + c) - (s . w) p_i / (1 + c)^2`` and the same
      with ``i - 1`` and ``i`` exchanged;
    * ``x_cm' = v_cm``; ``v_cm' = 6 N alpha_t (kappa . x_cm - v_cm)``, because the mean
      of the rod centres is ``x_cm`` and that of their velocities ``v_cm`` (bead drag;
      under slender-body drag the mean drag depends on the rod directions and the
      differences of the rod drags on the centre's slip, so the ``omega`` and ``v_cm``
      rows are dense in every column).

    The ``omega`` rows (Eq. 2.78 through the constraint solve of Eq. 2.80, which couples
    every rod to every other) are dense in the ``p``, ``omega`` and ``theta`` columns
    (under the bead drag they do not depend on the centre of mass). They are analytic,
    :func:`~.omega_rows.omega_rows` after one evaluation of :func:`rhs` at ``y``; with
    ``differences=True`` they are forward differences of :func:`rhs`, one per column
    (``7 Nr - 1`` evaluations, ``7 Nr + 5`` under slender-body drag; step
    ``sqrt(eps) max(1, |y_j|)``). Returns the number of evaluations of :func:`rhs`
    (:func:`jacobian_evaluations`). ``y_work``, ``f_work`` are scratch of length ``n``;
    ``ws`` is left holding the loads of the last state evaluated.
    """
    n = y.shape[0]
    Nr = (n - 5) // 7
    w_off = 3 * Nr
    th_off = 6 * Nr
    cm_off = 7 * Nr - 1
    for i in range(n):
        for j in range(n):
            J[i, j] = 0.0
    slender = c[C_SLENDER] != 0.0
    n_fd = 0
    if differences:
        n_fd = n if slender else cm_off
    else:  # analytic omega (and slender-body v_cm) rows, from the loads at y
        rhs(y, kappa, omega_inf, c, ws, f_work)
        omega_rows(y, kappa, omega_inf, c[C_N], c[C_RE], c[C_KB], c[C_KT], c[C_ROT], ws, J,
                   slender, c[C_FPAR:C_RSPIN + 1], c[C_TRANS])
    # omega rows by forward differences over the p, omega, theta columns
    root_eps = 1.4901161193847656e-08  # sqrt(2^-52)
    for i in range(n):
        y_work[i] = y[i]
    for j in range(n_fd):
        step = root_eps * max(1.0, abs(y[j]))
        y_work[j] = y[j] + step
        step = y_work[j] - y[j]  # the step actually taken
        rhs(y_work, kappa, omega_inf, c, ws, f_work)
        for i in range(w_off, th_off):
            J[i, j] = (f_work[i] - f0[i]) / step
        if slender:
            for i in range(cm_off + 3, n):
                J[i, j] = (f_work[i] - f0[i]) / step
        y_work[j] = y[j]
    # p rows
    for i in range(Nr):
        b = 3 * i
        p0, p1, p2 = y[b], y[b + 1], y[b + 2]
        w0, w1, w2 = y[w_off + b], y[w_off + b + 1], y[w_off + b + 2]
        # [omega]_x
        J[b, b + 1] = -w2
        J[b, b + 2] = w1
        J[b + 1, b] = w2
        J[b + 1, b + 2] = -w0
        J[b + 2, b] = -w1
        J[b + 2, b + 1] = w0
        # -[p]_x
        J[b, w_off + b + 1] = p2
        J[b, w_off + b + 2] = -p1
        J[b + 1, w_off + b] = -p2
        J[b + 1, w_off + b + 2] = p0
        J[b + 2, w_off + b] = p1
        J[b + 2, w_off + b + 1] = -p0
    # theta rows
    for i in range(1, Nr):
        row = th_off + i - 1
        a = 3 * (i - 1)
        b = 3 * i
        cos_b = y[a] * y[b] + y[a + 1] * y[b + 1] + y[a + 2] * y[b + 2]
        inv = 1.0 / (1.0 + cos_b)
        sw = 0.0
        for k in range(3):
            sw += (y[a + k] + y[b + k]) * (y[w_off + b + k] - y[w_off + a + k])
        for k in range(3):
            s_k = (y[a + k] + y[b + k]) * inv
            J[row, w_off + b + k] = s_k
            J[row, w_off + a + k] = -s_k
            w_k = (y[w_off + b + k] - y[w_off + a + k]) * inv
            J[row, a + k] = w_k - sw * y[b + k] * inv * inv
            J[row, b + k] = w_k - sw * y[a + k] * inv * inv
    # centre of mass rows
    for k in range(3):
        J[cm_off + k, cm_off + 3 + k] = 1.0
    if slender:
        return n_fd if differences else 1
    drag = 6.0 * c[C_N] * c[C_TRANS]
    for k in range(3):
        for m in range(3):
            J[cm_off + 3 + k, cm_off + m] = drag * kappa[k, m]
        J[cm_off + 3 + k, cm_off + 3 + k] = -drag
    return n_fd if differences else 1


def jacobian_evaluations(Nr: int, slender_body: bool = False,
                         differences: bool = False) -> int:
    """Evaluations of :func:`rhs` per :func:`jacobian`: ``1`` for the analytic rows,
    ``7 Nr - 1`` forward differences, ``7 Nr + 5`` under slender-body drag (every
    column)."""
    if not differences:
        return 1
    return 7 * Nr + 5 if slender_body else 7 * Nr - 1


def jacobian_sparsity(Nr: int, slender_body: bool = False) -> NDArray[np.bool_]:
    """Pattern of the Jacobian (True where an entry can be nonzero), ``(n, n)``.

    ``slender_body``: under slender-body drag the mean drag on the centre of mass depends
    on the rod directions and rotations, and the rods' drags differ by their directions
    on the centre's slip, so the ``omega`` and ``v_cm`` rows are full.

    The ``omega`` rows are full in the ``p``, ``omega`` and ``theta`` columns: the
    constraint forces are the solution of a block-tridiagonal system whose inverse, a
    discrete Green's function, couples every joint to every other, and the rod velocities
    sum the rotations of all rods. Those ``3 Nr`` rows hit every one of the ``7 Nr - 1``
    shape columns, so no two columns can share a finite-difference group: a sparsity
    structure (``jac_sparsity`` of :func:`scipy.integrate.solve_ivp`) saves nothing, and
    the integrators here are given :func:`jacobian` instead.
    """
    layout = Layout(Nr)
    S = np.zeros((layout.size, layout.size), dtype=bool)
    cm_off = 7 * Nr - 1
    S[layout.omega, :cm_off] = True
    for i in range(Nr):
        rows = slice(3 * i, 3 * i + 3)
        S[rows, 3 * i:3 * i + 3] = True
        S[rows, 3 * Nr + 3 * i:3 * Nr + 3 * i + 3] = True
    for i in range(1, Nr):
        row = 6 * Nr + i - 1
        for rod in (i - 1, i):
            S[row, 3 * rod:3 * rod + 3] = True
            S[row, 3 * Nr + 3 * rod:3 * Nr + 3 * rod + 3] = True
    S[cm_off:cm_off + 3, cm_off + 3:] = True
    S[cm_off + 3:, cm_off:] = True
    if slender_body:
        S[cm_off + 3:, :] = True
        S[layout.omega, :] = True
    return S


# --------------------------------------------------------------- state utilities
def initial_state(params: RodChainParameters, p0: ArrayLike, *,
                  centre: ArrayLike | None = None) -> NDArray[np.float64]:
    """State of a straight fibre at rest along ``p0`` (Appendix A, initial_condition).

    As :func:`fibrepro.rodchain.kernels.initialise`: every rod along ``p0`` (a unit
    vector, checked by :func:`~.simulate.initial_vectors`), ``omega = 0``, no twist, the
    centre of mass at ``centre`` (default the origin) and at rest. The body vectors of a
    straight untwisted fibre are all equal, so the twist is zero whatever ``u0`` is.
    """
    p_unit, _ = initial_vectors(p0, symmetric_u0=True)
    layout = Layout(params.Nr)
    return layout.pack(np.tile(p_unit, (params.Nr, 1)), np.zeros((params.Nr, 3)),
                       np.zeros(params.Nr - 1), _centre(centre), np.zeros(3))


def end_to_end_ratio(p: ArrayLike) -> NDArray[np.float64]:
    """End-to-end vector over the contour length, ``R / L = mean_i p_i``, shape ``(..., 3)``.

    With consecutive rods sharing a joint (Eqs. 2.83-2.84) the vector from the free end
    of rod 1 to that of rod ``Nr`` (Fig. 2.6, :func:`fibrepro.shapes.end_to_end`) is
    ``2 N sum_i p_i``, and the contour length is ``2 N Nr``. Its direction is the unit
    end-to-end vector and its length the end-to-end distance over ``L``, so the error in
    ``R / L`` measures orientation and shape in one number, and is defined however bent
    the fibre is. ``p``: rod directions, shape ``(..., Nr, 3)``.
    """
    return np.asarray(p, dtype=np.float64).mean(axis=-2)
