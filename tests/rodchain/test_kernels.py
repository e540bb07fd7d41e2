"""The numba kernels against dense linear algebra and the plain-numpy reference step."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from fibrepro.rodchain import RodChainParameters, kernels
from fibrepro.rodchain import reference_numpy as ref
from fibrepro.rodchain.simulate import FibreArrays, initial_vectors, initialise, kernel_constants


def random_units(rng: np.random.Generator, n: int) -> np.ndarray:
    x = rng.normal(size=(n, 3))
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def thomas(lower, diag, upper, rhs):
    x = np.empty_like(rhs)
    kernels.block_thomas_solve(lower, diag, upper, rhs, x, np.empty_like(diag),
                               np.empty_like(rhs))
    return x


def dense_from_blocks(lower, diag, upper):
    m = diag.shape[0]
    A = np.zeros((3 * m, 3 * m))
    for j in range(m):
        A[3 * j:3 * j + 3, 3 * j:3 * j + 3] = diag[j]
        if j > 0:
            A[3 * j:3 * j + 3, 3 * j - 3:3 * j] = lower[j]
        if j < m - 1:
            A[3 * j:3 * j + 3, 3 * j + 3:3 * j + 6] = upper[j]
    return A


@given(Nr=st.integers(2, 40), seed=st.integers(0, 2**32 - 1))
def test_block_thomas_equals_dense_solve_of_the_constraint_system(Nr, seed):
    """Random unit rod vectors and right-hand sides: block Thomas = numpy's dense solve."""
    rng = np.random.default_rng(seed)
    p = random_units(rng, Nr)
    m = Nr - 1
    lower, diag, upper = (np.empty((m, 3, 3)) for _ in range(3))
    rhs = np.empty((m, 3))
    zeros = np.zeros((Nr, 3))
    joints = np.zeros((Nr + 1, 3))
    kernels.constraint_system(p, zeros, zeros, zeros, joints, joints, 1.0, 0.1, lower, diag,
                              upper, rhs)
    A = ref.constraint_matrix(p)
    # the numba blocks are the dense matrix of Appendix A, get_X
    np.testing.assert_allclose(dense_from_blocks(lower, diag, upper), A, rtol=0, atol=1e-15)
    b = rng.normal(size=(m, 3)) * 10.0 ** rng.uniform(-3, 3)
    x = thomas(lower, diag, upper, b)
    x_dense = np.linalg.solve(A, b.ravel()).reshape(m, 3)
    np.testing.assert_allclose(x, x_dense, rtol=0, atol=1e-12 * np.abs(x_dense).max())


@given(m=st.integers(1, 30), seed=st.integers(0, 2**32 - 1))
def test_block_thomas_on_general_diagonally_dominant_systems(m, seed):
    """Non-symmetric block-tridiagonal systems (block diagonally dominant: no pivoting)."""
    rng = np.random.default_rng(seed)
    lower, upper = rng.normal(size=(m, 3, 3)), rng.normal(size=(m, 3, 3))
    diag = rng.normal(size=(m, 3, 3)) + 12.0 * np.eye(3)
    b = rng.normal(size=(m, 3))
    x = thomas(lower, diag, upper, b)
    x_dense = np.linalg.solve(dense_from_blocks(lower, diag, upper), b.ravel()).reshape(m, 3)
    np.testing.assert_allclose(x, x_dense, rtol=0, atol=1e-12 * np.abs(x_dense).max())


def test_constraint_matrix_is_symmetric_negative_definite():
    """Why no pivoting is needed: -A is symmetric positive definite for any rod vectors."""
    rng = np.random.default_rng(7)
    for Nr in (2, 3, 10, 40):
        A = ref.constraint_matrix(random_units(rng, Nr))
        np.testing.assert_allclose(A, A.T, atol=0)
        assert np.linalg.eigvalsh(A).max() < 0


def bent_state(params: RodChainParameters, seed: int) -> ref.RodChainState:
    """A fibre bent by ~0.1 rad per joint, moving, with loads consistent with its state.

    The joint angles are kept well away from 0 (and the body vectors well away from the
    planes normal to the next rod), where the listing's ``acos`` angles are ill-conditioned
    (see ``test_listing.py``): there the two implementations agree to ~1e-13.
    """
    rng = np.random.default_rng(seed)
    Nr = params.Nr
    p = np.array([0.6, 0.3, 0.74]) + 0.1 * rng.normal(size=(Nr, 3)).cumsum(axis=0)
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    u = random_units(rng, Nr)
    omega = rng.normal(size=(Nr, 3))
    v = rng.normal(size=(Nr, 3))
    rm = rng.normal(size=3)
    r = ref.rod_centres(rm, p, params.N)
    Fh, Th, Tb, Tt = ref.rod_loads(p, u, omega, r, v, params)
    X = ref.constraint_forces(p, omega, Fh, Th, Tb, Tt, params)
    return ref.RodChainState(p, u, omega, r, v, rm, Fh, Th, Tb, Tt, X)


def numba_step(state: ref.RodChainState, params: RodChainParameters) -> FibreArrays:
    arrays = FibreArrays.allocate(params.Nr)
    for name in ref.RodChainState._fields:
        getattr(arrays, name)[...] = getattr(state, name)
    kernels.step(arrays.state, params.kappa_hat, params.omega_inf, kernel_constants(params),
                 arrays.r_old, arrays.work)
    return arrays


#: the state proper: exact up to a few ulps after one step
STATE = ("p", "u", "omega", "r", "rm")
#: derived from the state by ill-conditioned or dividing operations: loads from ``acos`` of
#: dot products, ``v`` a finite difference over ``dt``, ``X`` a linear solve
LOADS = ("v", "Fh", "Th", "Tb", "Tt", "X")


def assert_states_close(numba_arrays, numpy_state, state_tol, loads_tol, dt, **overrides):
    for name in ref.RodChainState._fields:
        a, b = getattr(numba_arrays, name), getattr(numpy_state, name)
        scale = max(np.abs(b).max(), 1.0)
        if name == "v":  # (r_new - r_old) / dt: round-off of r over dt
            scale = max(scale, np.abs(numpy_state.r).max() / dt)
        tol = overrides.get(name, state_tol if name in STATE else loads_tol)
        np.testing.assert_allclose(a, b, rtol=0, atol=tol * scale, err_msg=name)


def test_one_step_numba_equals_numpy_reference():
    """One step from bent, moving states: state to 1e-15, loads to 1e-12 (relative)."""
    for Nr, N, stiffness, seed in [(1, 2, 2e5, 0), (2, 1, 2e3, 1), (7, 2, 2e4, 2),
                                   (12, 1, 2e5, 3), (31, 3, 1e4, 4)]:
        params = RodChainParameters(Nr=Nr, N=N, Re=0.1, stiffness=stiffness, dt=1e-3)
        state = bent_state(params, seed)
        assert_states_close(numba_step(state, params), ref.step(state, params), 1e-15, 1e-12,
                            params.dt)


def test_hundreds_of_steps_numba_equals_numpy_reference():
    """300 steps of a flexible fibre from a bent state, and from straight."""
    params = RodChainParameters(Nr=9, N=1, Re=0.1, stiffness=2e3, dt=1e-3, t_end=0.3)
    state = bent_state(params, 11)
    arrays = numba_step(state, params)
    state = ref.step(state, params)
    constants = kernel_constants(params)
    for _ in range(299):
        kernels.step(arrays.state, params.kappa_hat, params.omega_inf, constants,
                     arrays.r_old, arrays.work)
        state = ref.step(state, params)
    assert_states_close(arrays, state, 1e-12, 1e-11, params.dt)
    # from straight the joint angles start at 0, where acos is worst conditioned
    p0, u0 = initial_vectors([0.5, 0.5, -(0.5**0.5)])
    arrays, constants = initialise(params, p0, u0)
    state = ref.initial_state(p0, u0, params)
    assert_states_close(arrays, state, 1e-15, 1e-13, params.dt)
    for _ in range(params.n_steps):
        kernels.step(arrays.state, params.kappa_hat, params.omega_inf, constants,
                     arrays.r_old, arrays.work)
        state = ref.step(state, params)
    bend = np.arccos(np.clip(np.einsum("ij,ij->i", state.p[1:], state.p[:-1]), -1, 1)).max()
    assert bend > 1e-4  # the fibre has bent
    # u spins about p at a rate set by nearly cancelling twist torques, and rm (hence r)
    # is a double sum of shape changes: they drift most (see test_listing.py)
    assert_states_close(arrays, state, 1e-10, 1e-8, params.dt, u=1e-8, r=1e-8, rm=1e-8)


def test_rod_centres_odd_and_even_chains_are_joined():
    """get_r: consecutive rods share their joint, r[i] + N p[i] = r[i+1] - N p[i+1]."""
    rng = np.random.default_rng(3)
    for Nr in (1, 2, 5, 6, 11):
        p = random_units(rng, Nr)
        rm = rng.normal(size=3)
        r = np.empty((Nr, 3))
        kernels.rod_centres(rm, p, 2.0, r)
        np.testing.assert_allclose(r[:-1] + 2 * p[:-1], r[1:] - 2 * p[1:], atol=1e-14)
        np.testing.assert_allclose(r, ref.rod_centres(rm, p, 2), atol=1e-14)
        if Nr % 2:
            np.testing.assert_array_equal(r[Nr // 2], rm)  # middle rod at the centre
        else:
            np.testing.assert_allclose(r[Nr // 2 - 1] + 2 * p[Nr // 2 - 1], rm, atol=1e-15)


def test_octave_style_norm_matches_the_plain_norm_to_an_ulp():
    rng = np.random.default_rng(5)
    for x in rng.normal(size=(200, 3)) * 10.0 ** rng.uniform(-5, 5, size=(200, 1)):
        n = kernels.norm3(*x)
        assert abs(n - np.linalg.norm(x)) <= 4e-16 * n
    assert kernels.norm3(0.0, 0.0, 0.0) == 0.0
    assert kernels.norm3(0.0, -3.0, 4.0) == 5.0
