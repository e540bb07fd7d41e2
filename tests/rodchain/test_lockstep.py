"""The lockstep kernel gives every fibre the one-fibre kernel's numbers, bit for bit.

:mod:`fibrepro.rodchain.lockstep` claims to do, lane by lane, the arithmetic of
:func:`fibrepro.rodchain.kernels.step` for the thesis variant. The reference here is the
one-fibre kernel (:func:`fibrepro.rodchain.kernels.simulate_many`, which the listing tests
check against Octave), so any reordered sum, fused multiply-add or changed guard shows up as
a difference in the last bit, amplified over the steps.
"""

from __future__ import annotations

import importlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrepro.rodchain import RodChainParameters, kernels, lockstep, simulate_ensemble

sim = importlib.import_module("fibrepro.rodchain.simulate")


def _directions(n: int, seed: int) -> np.ndarray:
    v = np.random.default_rng(seed).normal(size=(n, 3))
    return v / np.linalg.norm(v, axis=1)[:, None]


def _both(params: RodChainParameters, p0: np.ndarray, u0: np.ndarray | None = None):
    pairs = [sim.initial_vectors(p, None if u0 is None else u0[k]) for k, p in enumerate(p0)]
    p_init = np.array([a for a, _ in pairs])
    u_init = np.array([b for _, b in pairs])
    centres = np.zeros(p_init.shape)
    steps = sim.save_steps(params)
    constants = sim.kernel_constants(params)
    out = []
    flow = kernels.Flow(params.kappa_hat, params.omega_inf, constants)
    for many in (kernels.simulate_many, lockstep.simulate_lockstep):
        fibres = kernels.Fibres.allocate(p_init, u_init, centres, steps.size, params.Nr)
        many(fibres, flow, params.n_steps, steps)
        out.append(list(fibres[3:]))
    return out


@pytest.mark.parametrize(("Nr", "n_fibres", "stiffness"), [
    (30, 23, 1.0e4),   # a full batch and a padded one
    (30, 20, 2.0e3),   # one full batch, a flexible fibre
    (10, 5, 2.0e5),    # the stiff fibre, a short batch
    (7, 3, 5.0e3),     # odd Nr (the middle rod at the centre)
    (2, 4, 1.0e4),     # one joint
    (1, 2, 1.0e4),     # no joint: no constraint solve, no angle
])
def test_lockstep_frames_are_bit_identical_to_the_one_fibre_kernel(Nr, n_fibres, stiffness):
    params = RodChainParameters(Nr=Nr, N=1, Re=0.1, stiffness=stiffness, nu=0.3, dt=1e-3,
                                t_end=0.6, save_every=100, variant="thesis")
    scalar, batch = _both(params, _directions(n_fibres, Nr))
    for a, b in zip(scalar, batch, strict=True):
        np.testing.assert_array_equal(a, b)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n_fibres=st.integers(1, 25))
def test_lockstep_agrees_bitwise_for_random_starts_and_body_vectors(seed, n_fibres):
    """Any directions, any body vectors normal to them, any batch filling."""
    p0 = _directions(n_fibres, seed)
    w = _directions(n_fibres, seed + 1)
    u0 = np.cross(p0, w)
    u0 /= np.linalg.norm(u0, axis=1)[:, None]
    params = RodChainParameters(Nr=6, N=1, Re=0.1, stiffness=3.0e3, nu=0.3, dt=2e-3,
                                t_end=0.4, save_every=50, variant="thesis")
    scalar, batch = _both(params, p0, u0)
    for a, b in zip(scalar, batch, strict=True):
        np.testing.assert_array_equal(a, b)


def test_unstable_lanes_are_marked_at_the_one_fibre_kernels_step():
    """At 2e5 and dt = 2e-2 the scheme blows up; each lane stops where its fibre does alone."""
    params = RodChainParameters(Nr=10, N=1, Re=0.1, stiffness=2.0e5, nu=0.3, dt=2e-2,
                                t_end=2.0, save_every=10, variant="thesis")
    scalar, batch = _both(params, _directions(6, 3))
    assert np.all(scalar[-1] > 0)
    np.testing.assert_array_equal(scalar[-1], batch[-1])


def test_simulate_ensemble_marks_unstable_fibres_and_keeps_the_rest():
    stiff = RodChainParameters(Nr=10, N=1, Re=0.1, stiffness=2.0e5, nu=0.3, dt=4e-3,
                               t_end=3.0, save_every=100, variant="thesis")
    p0 = _directions(8, 5)
    ds = simulate_ensemble(stiff, p0, unstable="mark")
    assert len(ds.unstable_fibres) + ds.sizes["fibre"] == 8
    for k, f in enumerate(ds.fibre.values):  # the stable ones are simulate()'s fibres
        one = sim.simulate(stiff, p0[f])
        np.testing.assert_array_equal(ds.p.values[k], one.p.values)
    with pytest.raises(ValueError, match="unstable must be 'raise' or 'mark'"):
        simulate_ensemble(stiff, p0, unstable="ignore")


def test_the_lockstep_kernel_refuses_the_corrected_equations():
    params = RodChainParameters(Nr=4, N=1, Re=0.1, stiffness=1e4, nu=0.3, dt=1e-3, t_end=0.01,
                                save_every=5, variant="corrected")
    constants = sim.kernel_constants(params)
    p0 = _directions(2, 0)
    fibres = kernels.Fibres.allocate(p0, p0, np.zeros((2, 3)), 3, 4)
    with pytest.raises(ValueError, match="thesis variant only"):
        lockstep.simulate_lockstep(fibres, kernels.Flow(params.kappa_hat, params.omega_inf,
                                                        constants), 10, sim.save_steps(params))


_component = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.sampled_from([0.0, -0.0, 1.0, -1.0, 5e-324, 1e308, 0.5]),
)


def _same_norm(x0: float, x1: float, x2: float) -> bool:
    try:
        expected = kernels.norm3(x0, x1, x2)
    except ZeroDivisionError:  # NaN / 0 in the scalar code (python error model): NaN here
        return bool(np.isnan(lockstep.norm3_lanes(x0, x1, x2)))
    got = lockstep.norm3_lanes(x0, x1, x2)
    return bool(np.isnan(expected) and np.isnan(got)) or (
        got == expected and np.signbit(got) == np.signbit(expected))


@settings(max_examples=400, deadline=None)
@given(x0=_component, x1=_component, x2=_component)
def test_norm3_lanes_is_octaves_norm_bit_for_bit(x0, x1, x2):
    """Zeros, equal magnitudes, subnormals, overflow, NaN and infinity included."""
    for args in ((x0, x1, x2), (x1, x2, x0), (x2, x0, x1), (x0, x0, x0)):
        assert _same_norm(*args), args
