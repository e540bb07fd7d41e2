"""Slender-body drag of the corrected rod chain (fibrepro.rodchain.drag).

(1) the coefficients are Keller & Rubinow's local operator, written here independently;
(2) the kernel's loads are the line drag integrated over each rod by quadrature, plus the
thickness and spin resistances; (3) the straight chain's derived rigid limit
(fibrepro.rodchain.rigid_limit) against the simulated chain, by the explicit scheme and by
Radau on the ODE, and against Eq. 2.10 at Eq. 2.8's aspect ratio as the chain grows;
(4) the Jacobian under this drag; (5) input checks. The bead drag's path is pinned by the
listing and lockstep tests (bit-identical).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.figures.single_fibre import downward_crossings
from fibrepro.jeffery import effective_aspect_ratio, jeffery_period
from fibrepro.rodchain import RodChainParameters, kernels, ode, simulate
from fibrepro.rodchain.drag import (
    SPIN_DRAG,
    THICKNESS_ROTATION,
    check_drag_law,
    rod_coefficients,
    slender_body_coefficients,
    slender_body_drag_ratio,
)
from fibrepro.rodchain.integrators import integrate, linalg
from fibrepro.rodchain.rigid_limit import (
    chain_period,
    slender_chain_effective_aspect_ratio,
    slender_chain_period,
    slender_chain_shape_factor,
)
from fibrepro.rodchain.simulate import kernel_constants

SHEAR_AND_STRAIN = ((0.0, 0.3, 1.0), (0.1, 0.0, 0.0), (0.0, -0.2, 0.0))


def _unit(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


@pytest.mark.parametrize("ar", [3.0, 10.0, 30.0, 1e3])
def test_coefficients_are_keller_rubinow_local_operator(ar):
    """8 pi eta u = [-c (I + tt) + 2 (I - tt)] f, c = ln(eps^2 e), eps = a / L = 1 / (2 ar):
    inverting that operator gives the resistance per length; in units of pi eta."""
    c = math.log((1.0 / (2.0 * ar)) ** 2 * math.e)
    t = _unit([0.3, -0.4, 0.8])
    tt = np.outer(t, t)
    mobility = (-c * (np.eye(3) + tt) + 2.0 * (np.eye(3) - tt)) / 8.0  # u per f, pi eta
    resistance = np.linalg.inv(mobility)
    par, perp = slender_body_coefficients(ar)
    np.testing.assert_allclose(resistance, par * tt + perp * (np.eye(3) - tt), rtol=1e-12)


def test_drag_ratio_tends_to_one_half():
    ratios = [slender_body_drag_ratio(ar) for ar in (10.0, 30.0, 1e3, 1e12)]
    assert ratios == sorted(ratios, reverse=True)
    assert ratios[0] == pytest.approx(0.700, abs=1e-3)
    # r - 1/2 = 1 / (2 (ln 2ar - 1/2)): to 1/2 only logarithmically
    for ar, r in zip((10.0, 30.0, 1e3, 1e12), ratios, strict=True):
        assert r - 0.5 == pytest.approx(1 / (2 * (math.log(2 * ar) - 0.5)), rel=1e-12)
    assert abs(slender_body_drag_ratio(1e100) - 0.5) < 0.003


def test_kernel_loads_are_the_line_drag_over_each_rod():
    """Gauss-Legendre quadrature of zeta(p) (u(x) - x_t) along each rod, x = r_i + s p_i,
    and of its moment s p x f, plus -c_t l (I - pp) and -c_s l pp times omega - Omega."""
    rng = np.random.default_rng(3)
    Nr, N, ar = 4, 2, 25.0
    p = _unit(rng.normal(size=(Nr, 3)))
    omega, r, v = rng.normal(size=(Nr, 3)), rng.normal(size=(Nr, 3)), rng.normal(size=(Nr, 3))
    kappa = np.array(SHEAR_AND_STRAIN)
    omega_inf = 0.5 * np.array([kappa[2, 1] - kappa[1, 2], kappa[0, 2] - kappa[2, 0],
                                kappa[1, 0] - kappa[0, 1]])
    f_par, f_perp, r_line, r_thick, r_spin = rod_coefficients(N, ar)
    Fh, Th = np.empty((Nr, 3)), np.empty((Nr, 3))
    kernels.slender_body_loads(p, omega, r, v, kappa, omega_inf, f_par, f_perp, r_line,
                               r_thick, r_spin, Fh, Th)
    par, perp = slender_body_coefficients(ar)
    nodes, weights = np.polynomial.legendre.leggauss(8)
    half = float(N)  # rod length 2 N
    for i in range(Nr):
        pp = np.outer(p[i], p[i])
        zeta = par * pp + perp * (np.eye(3) - pp)
        F, T = np.zeros(3), np.zeros(3)
        for x, w in zip(nodes, weights, strict=True):
            s = half * x
            point = r[i] + s * p[i]
            slip = kappa @ point - (v[i] + np.cross(omega[i], s * p[i]))
            f = zeta @ slip
            F += half * w * f
            T += half * w * np.cross(s * p[i], f)
        d = omega[i] - omega_inf
        T -= r_thick * (d - pp @ d) + r_spin * (pp @ d)
        np.testing.assert_allclose(Fh[i], F, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(Th[i], T, rtol=1e-12, atol=1e-12)
    assert (r_thick, r_spin) == (THICKNESS_ROTATION * 2 * N, SPIN_DRAG * 2 * N)


def test_closed_forms_of_the_rigid_limit():
    ar = np.array([1.0, 10.0, 30.0, 1e4])
    lam = slender_chain_shape_factor(ar)
    ae = slender_chain_effective_aspect_ratio(ar)
    np.testing.assert_allclose((ae**2 - 1) / (ae**2 + 1), lam, rtol=1e-13)
    _, perp = slender_body_coefficients(30.0)
    L = 60.0
    assert slender_chain_shape_factor(30) == pytest.approx(
        1 / (1 + 12 * THICKNESS_ROTATION / (perp * L**2)), rel=1e-14)
    with pytest.raises(ValueError, match="aspect_ratio"):
        slender_chain_shape_factor(0.5)


def _slender(Nr: int, t_end: float, **kw) -> RodChainParameters:
    base = dict(Nr=Nr, N=1, Re=0.1, stiffness=2e5, dt=1e-3, t_end=t_end, save_every=10,
                variant="corrected", drag_law="slender_body")
    base.update(kw)
    return RodChainParameters(**base)


def _period(ds) -> float:
    crossings = downward_crossings(ds.time.values, ds.p_end_to_end.values[:, 0])
    assert crossings.size >= 2
    return float(np.diff(crossings).mean())


@pytest.mark.parametrize("Nr", [1, 2, 5, 10, 20])
def test_simulated_period_is_the_slender_chain_period(Nr):
    """Explicit scheme at Re = 0.1, dt = 1e-3. Measured: relative differences 1.5e-5
    (Nr = 1) to 1.5e-4 (Nr = 10), from inertia and dt; the bound is 5e-4."""
    T = slender_chain_period(Nr)
    assert _period(simulate(_slender(Nr, 2.2 * T), (1.0, 0.0, 0.0))) == pytest.approx(
        T, rel=5e-4)


def test_radau_period_is_the_slender_chain_period():
    """The ODE form (numba Radau IIA, structured Newton matrix) gives the same period."""
    T = slender_chain_period(10)
    prm = _slender(10, 2.2 * T)
    times = np.arange(0.0, prm.t_end, 0.1)
    states, _ = integrate(prm, [1.0, 0.0, 0.0], "radau", t_eval=times, rtol=1e-8, atol=1e-8)
    ends = ode.Layout(10).unpack(states)["p"].sum(axis=-2)
    ends = ends / np.linalg.norm(ends, axis=-1, keepdims=True)
    crossings = downward_crossings(times, ends[:, 0])
    assert float(np.diff(crossings).mean()) == pytest.approx(T, rel=5e-4)


def test_rigid_limit_approaches_eq_2_10_at_eq_2_8():
    """Against Eq. 2.10 at ae = 1.24 ar / sqrt(ln ar): the bead chain's period is 1.4
    (Nr = 5) to 3.0 (Nr = 1000) times too long, over 1.7 from Nr = 10, and the gap grows
    with Nr; the slender-body chain's is short by a
    relative error that falls with Nr, about as sqrt(ln ar / (ln 2ar + 1/2)) - 1 (module
    rigid_limit), below 15 % from Nr = 40 on and below 8 % at Nr = 1000."""
    Nr = np.array([5, 10, 20, 40, 80, 1000])
    cox = np.array([jeffery_period(effective_aspect_ratio(float(n))) for n in Nr])
    slender = slender_chain_period(Nr)
    beads = chain_period(Nr)
    error = np.abs(slender / cox - 1)
    assert np.all(np.diff(error) < 0)
    assert error[Nr == 40][0] < 0.15 and error[-1] < 0.08
    assert np.all((beads / cox)[Nr >= 10] > 1.7) and np.all(np.diff(beads / cox) > 0)
    # (ae^2 - 1) / ae_Eq2.8^2 = ln ar / (ln 2ar + 1/2): the same leading logarithm
    ae2 = slender_chain_effective_aspect_ratio(Nr) ** 2 - 1.0
    cox2 = np.array([effective_aspect_ratio(float(n)) for n in Nr]) ** 2
    np.testing.assert_allclose(ae2 / cox2, np.log(Nr) / (np.log(2 * Nr) + 0.5), rtol=1e-12)


def test_jacobian_under_slender_body_drag():
    """Every row against central differences; the omega and v_cm rows depend on every
    column now, and nothing falls outside jacobian_sparsity(slender_body=True)."""
    rng = np.random.default_rng(6)
    Nr = 5
    prm = RodChainParameters(Nr=Nr, stiffness=2e3, variant="corrected",
                             kappa=SHEAR_AND_STRAIN, drag_law="slender_body")
    layout = ode.Layout(Nr)
    p = _unit(np.array([0.3, -0.5, 0.8]) + 0.3 * rng.normal(size=(Nr, 3)).cumsum(axis=0))
    y = layout.pack(p, rng.normal(size=(Nr, 3)), 0.1 * rng.normal(size=Nr - 1),
                    rng.normal(size=3), rng.normal(size=3))
    n = layout.size
    c = ode.ode_constants(prm)

    def f(x):
        out = np.empty(n)
        ode.rhs(x, prm.kappa_hat, prm.omega_inf, c, ode.workspace(Nr), out)
        return out

    f0 = f(y)
    J = np.empty((n, n))
    assert ode.jacobian(y, f0, prm.kappa_hat, prm.omega_inf, c, ode.workspace(Nr), J,
                        np.empty(n), np.empty(n)) == 1  # analytic: the rhs at y only
    central = np.empty((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1e-6
        central[:, j] = (f(y + e) - f(y - e)) / 2e-6
    scale = np.abs(central).max()
    np.testing.assert_allclose(J, central, rtol=0, atol=1e-6 * scale)
    assert np.abs(central[layout.v_cm, :layout.size - 6]).max() > 1e-3
    assert np.abs(central[layout.omega, layout.size - 6:]).max() > 1e-3
    pattern = ode.jacobian_sparsity(Nr, slender_body=True)
    assert np.all(J[~pattern] == 0)
    # the structured Newton matrix: exact for the shape and the centre's dependence on
    # it; the omega rows' dependence on the centre left out (linalg.structured_factor)
    sigma = 25.0
    arrays = linalg.factor_arrays(Nr)
    assert linalg.structured_factor(J, sigma, *arrays) == 0
    r = rng.normal(size=n)
    z = np.empty(n)
    linalg.structured_solve(J, sigma, *arrays, r, z)
    J_newton = J.copy()
    J_newton[layout.omega, layout.size - 6:] = 0.0
    dense = np.linalg.solve(sigma * np.eye(n) - J_newton, r)
    np.testing.assert_allclose(z, dense, rtol=0, atol=1e-11 * np.abs(dense).max())


def test_input_checks_and_constants():
    with pytest.raises(ValueError, match="drag_law must be one of"):
        RodChainParameters(variant="corrected", drag_law="stokeslet")
    with pytest.raises(ValueError, match="needs variant 'corrected'"):
        RodChainParameters(drag_law="slender_body")
    with pytest.raises(ValueError, match="drag_law"):
        check_drag_law("cylinder")
    with pytest.raises(ValueError, match="aspect_ratio"):
        slender_body_coefficients(0.9)
    with pytest.raises(ValueError, match="N must be"):
        rod_coefficients(0, 10.0)
    beads = kernel_constants(RodChainParameters(Nr=7, variant="corrected"))
    slender = kernel_constants(RodChainParameters(Nr=7, variant="corrected",
                                                  drag_law="slender_body"))
    assert beads[kernels.DRAG_SLENDER] == 0.0 and slender[kernels.DRAG_SLENDER] == 1.0
    np.testing.assert_array_equal(beads[:kernels.DRAG_SLENDER],
                                  slender[:kernels.DRAG_SLENDER])
