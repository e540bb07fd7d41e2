"""The rod chain as an ODE (fibrepro.rodchain.ode) and its integrators.

(1) the right-hand side is the kernels' physics: same loads and constraint forces for the
same configuration, rates equal to the kernels' own Euler increments, exact kinematic
rod velocities and twist rate; (2) the corrected scheme converges to the ODE solution at
first order; (3) the integrators' orders, tolerances, unit vectors, rigid-limit period,
input checks and instability handling.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import pytest

from fibrepro.rodchain import RodChainParameters, RodChainUnstable, kernels, ode, simulate
from fibrepro.rodchain.integrators import METHODS, integrate, linalg
from fibrepro.rodchain.rigid_limit import chain_period
from fibrepro.rodchain.simulate import initial_vectors, initialise

TILTED = [0.5, 0.5, 1 / math.sqrt(2)]
SHEAR_AND_STRAIN = ((0.0, 0.3, 1.0), (0.1, 0.0, 0.0), (0.0, -0.2, 0.0))


def unit(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    return x / np.linalg.norm(x, axis=-1, keepdims=True)


def rotation(w: np.ndarray, h: float) -> np.ndarray:
    """exp(h [w]_x), rotation by the angle h |w| about w."""
    angle = np.linalg.norm(w) * h
    k = w / np.linalg.norm(w)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def bent_twisted_chain(rng: np.random.Generator, Nr: int):
    """Unit p_i (bent), unit u_i normal to them (twisted), random omega_i."""
    p = unit(np.array([0.3, -0.5, 0.8]) + 0.3 * rng.normal(size=(Nr, 3)).cumsum(axis=0))
    u = unit(rng.normal(size=(Nr, 3)))
    u = unit(u - np.einsum("ij,ij->i", u, p)[:, None] * p)
    return p, u, rng.normal(size=(Nr, 3))


def rhs_of(params: RodChainParameters, y: np.ndarray):
    """f(y) and the workspace left holding that state's geometry, loads and X."""
    ws = ode.workspace(params.Nr)
    f = np.empty(y.size)
    ode.rhs(y, params.kappa_hat, params.omega_inf, ode.ode_constants(params), ws, f)
    return f, ws


def R_over_L(states: np.ndarray, Nr: int) -> np.ndarray:
    return ode.end_to_end_ratio(ode.Layout(Nr).unpack(states)["p"])


def max_error(a: np.ndarray, b: np.ndarray) -> float:
    """max over time of the Euclidean norm of the difference of two (time, 3) series."""
    return float(np.linalg.norm(a - b, axis=-1).max())


# ------------------------------------------------------ (1) one physics with the kernels
def test_twist_rate_is_the_time_derivative_of_the_kernels_signed_twist():
    """Frames turned rigidly by exp(t [omega_i]_x): d theta_i / dt of the kernels' angle
    (central differences) is (p_{i-1} + p_i) . (omega_i - omega_{i-1}) / (1 + p_{i-1} . p_i)."""
    rng = np.random.default_rng(3)
    Nr = 7
    prm = RodChainParameters(Nr=Nr, variant="corrected")
    layout = ode.Layout(Nr)
    for _ in range(5):
        p, u, w = bent_twisted_chain(rng, Nr)

        def twist_at(h: float, p=p, u=u, w=w) -> np.ndarray:
            R = [rotation(w[i], h) for i in range(Nr)]
            theta = np.empty(Nr)
            kernels.twist_angles(np.array([R[i] @ p[i] for i in range(Nr)]),
                                 np.array([R[i] @ u[i] for i in range(Nr)]), theta)
            return theta[1:]

        theta = twist_at(0.0)
        f, _ = rhs_of(prm, layout.pack(p, w, theta, np.zeros(3), np.zeros(3)))
        h = 1e-5
        fd = (twist_at(h) - twist_at(-h)) / (2 * h)
        np.testing.assert_allclose(f[layout.theta], fd, rtol=0, atol=1e-8)


def test_rod_velocities_are_the_time_derivative_of_the_chain_placement():
    """v = centre_of_mass_chain(v_cm, omega x p) is d/dt centre_of_mass_chain(x_cm, p)."""
    rng = np.random.default_rng(4)
    for Nr in (1, 2, 5, 8):
        prm = RodChainParameters(Nr=Nr, variant="corrected")
        layout = ode.Layout(Nr)
        p, _, w = bent_twisted_chain(rng, Nr)
        x_cm, v_cm = rng.normal(size=3), rng.normal(size=3)

        def centres(h: float, p=p, w=w, x_cm=x_cm, v_cm=v_cm, Nr=Nr) -> np.ndarray:
            pp = np.array([rotation(w[i], h) @ p[i] for i in range(Nr)])
            r = np.empty((Nr, 3))
            kernels.centre_of_mass_chain(x_cm + h * v_cm, pp, 1.0, r)
            return r

        _, ws = rhs_of(prm, layout.pack(p, w, np.zeros(Nr - 1), x_cm, v_cm))
        r, v = ws[3], ws[4]
        h = 1e-5
        np.testing.assert_allclose(r, centres(0.0), rtol=0, atol=1e-14)
        np.testing.assert_allclose(v, (centres(h) - centres(-h)) / (2 * h), rtol=0, atol=1e-8)
        np.testing.assert_allclose(v.mean(axis=0), v_cm, rtol=0, atol=1e-14)
        # joint velocities agree: v_i + N omega_i x p_i = v_{i+1} - N omega_{i+1} x p_{i+1}
        q = np.cross(w, p)
        np.testing.assert_allclose(v[:-1] + q[:-1], v[1:] - q[1:], rtol=0, atol=1e-13)


@pytest.mark.parametrize("Nr", [1, 2, 9])
def test_loads_constraint_forces_and_rates_are_the_kernels(Nr):
    """For one bent, twisted, spinning, drifting configuration: rhs's rod centres, loads
    and constraint forces equal the corrected kernels' (rod_loads_variant,
    constraint_forces) given the same (p, u, omega, r, v); its d omega/dt and d v_cm/dt
    equal the corrected kernel step's explicit increments (Eqs. 2.77-2.78) over dt."""
    rng = np.random.default_rng(5)
    prm = RodChainParameters(Nr=Nr, stiffness=2e3, variant="corrected", dt=1e-3,
                             kappa=SHEAR_AND_STRAIN)
    layout = ode.Layout(Nr)
    p, u, w = bent_twisted_chain(rng, Nr)
    theta = np.empty(Nr)
    kernels.twist_angles(p, u, theta)
    x_cm, v_cm = rng.normal(size=3), rng.normal(size=3)
    y = layout.pack(p, w, theta[1:], x_cm, v_cm)
    f, ws = rhs_of(prm, y)
    r, v, Fh, Th, Tb, Tt, X = ws[3], ws[4], ws[5], ws[6], ws[7], ws[8], ws[9]
    # the kernels, same configuration
    arrays, constants = initialise(prm, unit(TILTED), initial_vectors(TILTED,
                                                                      symmetric_u0=True)[1])
    arrays.p[:], arrays.u[:], arrays.omega[:] = p, u, w
    arrays.r[:], arrays.v[:], arrays.rm[:], arrays.vm[:] = r, v, x_cm, v_cm
    loads = (arrays.Fh, arrays.Th, arrays.Tb, arrays.Tt)
    kernels.rod_loads_variant((arrays.p, arrays.u, arrays.omega, arrays.r, arrays.v),
                              prm.kappa_hat, prm.omega_inf, 1.0, prm.bending_constant,
                              prm.torsion_constant, True, True, loads)
    kernels.constraint_forces(arrays.p, arrays.omega, loads, 1.0, prm.Re, arrays.X,
                              arrays.work)
    np.testing.assert_array_equal(Fh, arrays.Fh)
    np.testing.assert_array_equal(Th, arrays.Th)
    np.testing.assert_array_equal(Tb, arrays.Tb)
    np.testing.assert_allclose(Tt, arrays.Tt, rtol=0, atol=1e-13)  # -k_t theta p, same theta
    np.testing.assert_allclose(X, arrays.X, rtol=1e-13, atol=1e-13 * np.abs(X).max())
    # one kernel step from this state: its increments over dt are f
    w_old, vm_old = arrays.omega.copy(), arrays.vm.copy()
    kernels.step(arrays.state, prm.kappa_hat, prm.omega_inf, constants, arrays.r_old,
                 arrays.work)
    dw = f[layout.omega].reshape(Nr, 3)
    np.testing.assert_allclose((arrays.omega - w_old) / prm.dt, dw, rtol=0,
                               atol=1e-9 * np.abs(dw).max())
    np.testing.assert_allclose((arrays.vm - vm_old) / prm.dt, f[layout.v_cm], rtol=0,
                               atol=1e-10)
    np.testing.assert_array_equal(f[layout.p].reshape(Nr, 3), np.cross(w, p))
    np.testing.assert_array_equal(f[layout.x_cm], v_cm)
    drag = 6 * prm.N * prm.translational_prefactor
    np.testing.assert_allclose(f[layout.v_cm], drag * (prm.kappa_hat @ x_cm - v_cm),
                               rtol=1e-12)


@pytest.mark.parametrize("differences", [False, True])
def test_jacobian_rows_and_pattern(differences):
    """Every row = central differences: the analytic ones (all of them by default) to
    1e-7, the forward-difference omega rows to 1e-6 relative; no entry outside
    jacobian_sparsity; the evaluations counted as jacobian_evaluations says."""
    rng = np.random.default_rng(6)
    Nr = 6
    prm = RodChainParameters(Nr=Nr, stiffness=2e3, variant="corrected",
                             kappa=SHEAR_AND_STRAIN)
    layout = ode.Layout(Nr)
    p, _, w = bent_twisted_chain(rng, Nr)
    y = layout.pack(p, w, 0.1 * rng.normal(size=Nr - 1), rng.normal(size=3),
                    rng.normal(size=3))
    n = layout.size
    f0, ws = rhs_of(prm, y)
    J = np.empty((n, n))
    evaluations = ode.jacobian(y, f0, prm.kappa_hat, prm.omega_inf, ode.ode_constants(prm), ws,
                               J, np.empty(n), np.empty(n), differences)
    assert evaluations == ode.jacobian_evaluations(Nr, differences=differences)
    assert evaluations == (7 * Nr - 1 if differences else 1)
    central = np.empty((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1e-6
        central[:, j] = (rhs_of(prm, y + e)[0] - rhs_of(prm, y - e)[0]) / 2e-6
    analytic = np.ones(n, dtype=bool)
    analytic[layout.omega] = False
    np.testing.assert_allclose(J[analytic], central[analytic], rtol=0, atol=1e-7)
    scale = np.abs(central[layout.omega]).max()
    np.testing.assert_allclose(J[layout.omega], central[layout.omega], rtol=0,
                               atol=(1e-6 if differences else 1e-8) * scale)
    pattern = ode.jacobian_sparsity(Nr)
    assert np.all(J[~pattern] == 0)
    assert np.abs(central[~pattern]).max() < 1e-9 * scale


@pytest.mark.parametrize("sigma", [25.0, 3.0 - 40.0j])
def test_structured_factorisation_solves_the_shifted_system(sigma):
    """(sigma I - J) z = r by the Schur complement on omega equals a dense solve; the
    plain-loop LU (fallback) equals LAPACK's."""
    rng = np.random.default_rng(7)
    Nr = 8
    prm = RodChainParameters(Nr=Nr, stiffness=1e4, variant="corrected")
    layout = ode.Layout(Nr)
    p, _, w = bent_twisted_chain(rng, Nr)
    y = layout.pack(p, w, 0.1 * rng.normal(size=Nr - 1), np.zeros(3), np.zeros(3))
    n = layout.size
    f0, ws = rhs_of(prm, y)
    J = np.empty((n, n))
    ode.jacobian(y, f0, prm.kappa_hat, prm.omega_inf, ode.ode_constants(prm), ws, J,
                 np.empty(n), np.empty(n))
    cplx = isinstance(sigma, complex)
    arrays = linalg.factor_arrays(Nr, np.complex128 if cplx else np.float64)
    assert linalg.structured_factor(J, sigma, *arrays) == 0
    r = rng.normal(size=n) + (1j * rng.normal(size=n) if cplx else 0)
    z = np.empty(n, dtype=r.dtype)
    linalg.structured_solve(J, sigma, *arrays, r, z)
    dense = np.linalg.solve(sigma * np.eye(n) - J, r)
    np.testing.assert_allclose(z, dense, rtol=0, atol=1e-12 * np.abs(dense).max())
    A = rng.normal(size=(20, 20)) + 5 * np.eye(20) + (0j if cplx else 0)
    a_loop, piv_loop = A.copy(), np.empty(20, arrays[4].dtype)
    assert linalg.getrf_loop(a_loop, piv_loop) == 0
    b = rng.normal(size=20) + (1j if cplx else 0)
    x = b.copy()
    linalg.lu_solve(a_loop, piv_loop, x, 0)
    np.testing.assert_allclose(A @ x, b, rtol=0, atol=1e-12)


# ------------------------------------------- (2) the corrected scheme converges to it
@functools.cache
def reference(stiffness: float, Nr: int = 10, t_end: float = 10.0):
    """The ODE solution by Radau at rtol = atol = 1e-12, R/L every 0.5 flow units."""
    prm = RodChainParameters(Nr=Nr, stiffness=stiffness, variant="corrected")
    t_eval = np.arange(0.0, t_end + 1e-9, 0.5)
    states, _ = integrate(prm, TILTED, "radau", t_eval=t_eval, rtol=1e-12, atol=1e-12)
    return prm, t_eval, R_over_L(states, Nr)


@pytest.mark.parametrize("stiffness", [2e3, 2e5])
def test_corrected_scheme_converges_to_the_ode_at_first_order(stiffness):
    """kernels.run, variant corrected, Nr = 10, 10 flow units: the error in R/L against the
    ODE solution halves with dt (measured ratios 1.9991, 1.9996 at both stiffnesses;
    2.46e-4 at dt = 1e-3)."""
    prm, t_eval, exact = reference(stiffness)
    errors = []
    for dt in (1e-3, 5e-4, 2.5e-4):
        run = dataclasses.replace(prm, dt=dt, t_end=float(t_eval[-1]), save_every=round(0.5 / dt))
        ds = simulate(run, TILTED)
        np.testing.assert_allclose(ds.time.values, t_eval, atol=1e-12)
        errors.append(max_error(ode.end_to_end_ratio(ds.p.values), exact))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    np.testing.assert_allclose(ratios, 2.0, rtol=0.01)
    assert 1e-4 < errors[0] < 5e-4


def test_thesis_scheme_is_first_order_against_its_own_limit():
    """Variant thesis (no ODE form): successive differences of R/L halve with dt."""
    prm = RodChainParameters(Nr=10, stiffness=2e3, t_end=10.0, variant="thesis")
    runs = []
    for dt in (1e-3, 5e-4, 2.5e-4):
        ds = simulate(dataclasses.replace(prm, dt=dt, save_every=round(0.5 / dt)), TILTED)
        runs.append(ode.end_to_end_ratio(ds.p.values))
    d1, d2 = max_error(runs[0], runs[1]), max_error(runs[1], runs[2])
    assert d1 / d2 == pytest.approx(2.0, rel=0.02)


# --------------------------------------------------------------- (3) the integrators
def test_rk4_is_fourth_order():
    """Nr = 10, E/(eta gamma_dot) = 2e3, 10 units: measured error ratios 18.6, 17.6 (-> 16)."""
    prm, t_eval, exact = reference(2e3)
    errors = [max_error(R_over_L(integrate(prm, TILTED, "rk4", t_eval=t_eval, dt=dt)[0], 10),
                        exact) for dt in (0.01, 0.005, 0.0025)]
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 14) & (ratios < 21)), ratios
    assert errors[0] < 1e-7


@pytest.mark.parametrize("method", ["dopri5", "radau", "scipy-radau"])
def test_adaptive_methods_meet_their_tolerance(method):
    """Error in R/L over 10 units below rtol = atol, and shrinking with it (measured at
    1e-4 / 1e-6: dopri5 5e-7 / 6e-9, radau 9e-6 / 1.4e-7)."""
    prm, t_eval, exact = reference(2e3)
    errors = {}
    for tol in (1e-4, 1e-6):
        states, stats = integrate(prm, TILTED, method, t_eval=t_eval, rtol=tol, atol=tol)
        errors[tol] = max_error(R_over_L(states, 10), exact)
        assert errors[tol] < tol
        assert stats.n_steps > 0 and stats.nfev > stats.n_steps
        if method != "dopri5":
            assert stats.njev >= 1 and stats.nlu >= 2
    assert errors[1e-6] < 0.1 * errors[1e-4]


def test_unit_rod_vectors():
    """Projected runs keep |p_i| = 1 to round-off; without projection RK4 drifts by
    O(dt^4) (measured 3.0e-8 at dt = 5e-3, 3.7e-11 at 1e-3 over 10 units), Radau by the
    order of its tolerance (1.1e-7 at 1e-6)."""
    prm, t_eval, _ = reference(2e3)
    layout = ode.Layout(10)
    states, stats = integrate(prm, TILTED, "rk4", t_eval=t_eval, dt=5e-3)
    assert stats.max_unit_error < 1e-15
    np.testing.assert_allclose(np.linalg.norm(layout.unpack(states)["p"], axis=-1), 1.0,
                               rtol=0, atol=1e-15)
    drift = {dt: integrate(prm, TILTED, "rk4", t_eval=t_eval, dt=dt, project=False)[1]
             .max_unit_error for dt in (5e-3, 2.5e-3)}
    assert 1e-9 < drift[5e-3] < 1e-7
    assert 10 < drift[5e-3] / drift[2.5e-3] < 24  # ~ 2^4
    _, stats = integrate(prm, TILTED, "radau", t_eval=t_eval, rtol=1e-6, atol=1e-6,
                         project=False)
    assert 1e-9 < stats.max_unit_error < 1e-6


def test_rigid_limit_period_from_the_ode():
    """Nr = 10 at E/(eta gamma_dot) = 2e5, p0 = x1: the period of the unit end-to-end
    vector is the rigid chain's Jeffery period with lambda = 1 - 1/Nr^2 (rigid_limit.py)
    to 1.45e-5 (measured; Re = 0.1 inertia and the finite stiffness; the kernels' scheme
    at dt = 1e-3 adds its O(dt) error to reach 4e-5)."""
    Nr = 10
    T = chain_period(Nr)
    prm = RodChainParameters(Nr=Nr, stiffness=2e5, variant="corrected")
    t_eval = np.arange(0.0, 2.2 * T, 0.01)
    states, _ = integrate(prm, [1.0, 0.0, 0.0], "radau", t_eval=t_eval, rtol=1e-8, atol=1e-8)
    x = unit(R_over_L(states, Nr))[:, 0]
    i = np.flatnonzero((x[:-1] > 0) & (x[1:] <= 0))
    crossings = t_eval[i] - x[i] * (t_eval[i + 1] - t_eval[i]) / (x[i + 1] - x[i])
    assert crossings.size >= 2
    measured = float(np.diff(crossings).mean())
    assert abs(measured / T - 1) < 1e-4


def test_all_methods_agree_and_report_their_work():
    prm = RodChainParameters(Nr=5, stiffness=5e3, variant="corrected")
    t_eval = np.array([0.0, 0.5, 1.0, 1.0, 2.0])
    results = {}
    for method in METHODS:
        kw = {"dt": 1e-3} if method == "rk4" else {"rtol": 1e-8, "atol": 1e-10}
        states, stats = integrate(prm, TILTED, method, t_eval=t_eval, **kw)
        assert stats.method == method and stats.n_steps > 0 and stats.wall_time > 0
        assert stats.rhs_per_jacobian == (2 if method.startswith("scipy-") else 1)
        assert stats.total_rhs == stats.nfev + stats.njev * stats.rhs_per_jacobian
        np.testing.assert_allclose(states[0], ode.initial_state(prm, TILTED), rtol=0, atol=1e-15)
        np.testing.assert_array_equal(states[2], states[3])
        results[method] = R_over_L(states, 5)
    for method in METHODS:
        assert max_error(results[method], results["radau"]) < 1e-6, method


def test_t_eval_not_from_zero_and_a_given_state():
    prm = RodChainParameters(Nr=4, stiffness=5e3, variant="corrected")
    full, _ = integrate(prm, TILTED, "radau", t_eval=[0.0, 1.0, 2.0], rtol=1e-10, atol=1e-12)
    late, _ = integrate(prm, TILTED, "radau", t_eval=[2.0], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(late[0], full[2], rtol=0, atol=1e-8)
    # restart from the state at t = 1: one more unit lands on the state at t = 2
    again, _ = integrate(prm, None, "radau", t_eval=[1.0], y0=full[1], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(again[0], full[2], rtol=0, atol=1e-8)


def test_bad_inputs_name_the_argument():
    prm = RodChainParameters(Nr=4, variant="corrected")
    t = [0.0, 1.0]
    with pytest.raises(ValueError, match="method"):
        integrate(prm, TILTED, "euler", t_eval=t)
    for bad in (0.0, -1e-3, math.nan, math.inf):
        with pytest.raises(ValueError, match=r"^rtol"):
            integrate(prm, TILTED, "radau", t_eval=t, rtol=bad)
        with pytest.raises(ValueError, match=r"^atol"):
            integrate(prm, TILTED, "dopri5", t_eval=t, atol=bad)
        with pytest.raises(ValueError, match=r"^dt"):
            integrate(prm, TILTED, "rk4", t_eval=t, dt=bad)
    with pytest.raises(ValueError, match="dt applies"):
        integrate(prm, TILTED, "radau", t_eval=t, dt=1e-3)
    with pytest.raises(ValueError, match="rtol/atol apply"):
        integrate(prm, TILTED, "rk4", t_eval=t, rtol=1e-6)
    with pytest.raises(ValueError, match="variant"):
        integrate(RodChainParameters(Nr=4), TILTED, "radau", t_eval=t)
    for bad_t in ([], [1.0, 0.5], [-1.0, 1.0], [0.0, math.nan]):
        with pytest.raises(ValueError, match="t_eval"):
            integrate(prm, TILTED, "radau", t_eval=bad_t)
    with pytest.raises(ValueError, match="p0"):
        integrate(prm, [1.0, 1.0, 0.0], "radau", t_eval=t)
    with pytest.raises(ValueError, match="y0"):
        integrate(prm, TILTED, "radau", t_eval=t, y0=np.zeros(5))
    with pytest.raises(ValueError, match="omega_bound"):
        integrate(prm, TILTED, "radau", t_eval=t, omega_bound=0.0)
    with pytest.raises(ValueError, match="max_steps"):
        integrate(prm, TILTED, "radau", t_eval=t, max_steps=0)


def test_instability_raises_rod_chain_unstable_not_nan():
    """RK4 beyond its stability limit (|lambda| dt > 2.8: dt = 0.01 at 2e5) is stopped by
    the omega check; every method stops on the bound (here 0.1, exceeded by the flow's
    rotation 1/2); an exhausted max_steps is a RuntimeError."""
    prm = RodChainParameters(Nr=10, stiffness=2e5, variant="corrected")
    t = np.arange(0.0, 5.0, 0.5)
    with pytest.raises(RodChainUnstable, match="unstable") as caught:
        integrate(prm, TILTED, "rk4", t_eval=t, dt=0.01)
    assert caught.value.dt == pytest.approx(0.01) and caught.value.time < 1.0
    for method in METHODS:
        kw = {"dt": 1e-3} if method == "rk4" else {"rtol": 1e-4, "atol": 1e-4}
        with pytest.raises(RodChainUnstable):
            integrate(prm, TILTED, method, t_eval=t, omega_bound=0.1, **kw)
    with pytest.raises(RuntimeError, match="max_steps"):
        integrate(prm, TILTED, "dopri5", t_eval=t, rtol=1e-6, max_steps=10)
