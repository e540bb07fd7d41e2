"""Invariants of the rod chain over random parameters (hypothesis).

For random stiffness (log-uniform 1e2 to 1e6), number of rods, initial orientation and
shear rate, a short run of the explicit scheme (a step that the stability measurements
put well inside the stable range) and of the Radau ODE integrator must keep

* unit rod directions (|p_i| = 1 to round-off);
* joints together (head of rod i = tail of rod i + 1; positions are rebuilt from the
  chain, so this checks the rebuild at every saved frame);
* finite states, or stop with :class:`RodChainUnstable` (never a silent NaN);
* the mirror symmetry of the corrected variant: the run from ``M p0`` is the mirror image;
* the rigid limit: a stiff chain follows Jeffery's equation with ``lambda = 1 - 1/Nr^2``.

Flow-time units make the shear rate drop out of the dimensionless motion: runs at two
shear rates with the same dimensionless stiffness must agree (tested).
"""

from __future__ import annotations

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from fibrepro.flow import simple_shear_gradient
from fibrepro.jeffery import exact_orientation
from fibrepro.rodchain import RodChainParameters, initial_vectors, simulate
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.ode import Layout
from fibrepro.rodchain.rigid_limit import chain_shape_factor

M = np.diag([1.0, -1.0, 1.0])
directions = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1)).filter(
    lambda v: 0.2 < np.linalg.norm(v)).map(lambda v: np.array(v) / np.linalg.norm(v))
stiffness = st.floats(2.0, 6.0).map(lambda x: 10.0**x)


def _dt(E: float) -> float:
    """Well inside the measured stable steps (1e-2 at 2e3 ... 5e-4 at 2e6)."""
    return 2.5e-4 if E > 2.0e5 else 5e-4


@settings(max_examples=25)
@given(E=stiffness, Nr=st.integers(2, 12), p0=directions, variant=st.sampled_from(
    ["thesis", "corrected"]), shear_rate=st.floats(0.1, 10.0))
def test_explicit_scheme_keeps_unit_rods_and_joined_joints(E, Nr, p0, variant, shear_rate):
    # the listing's default body vector [1, 1, 1] x p0 does not exist along [1, 1, 1]
    # (simulate says so, tests/test_bad_input.py); the corrected variant's always does
    assume(variant == "corrected" or np.linalg.norm(np.cross(np.ones(3), p0)) > 1e-6)
    prm = RodChainParameters(Nr=Nr, stiffness=E, dt=_dt(E), t_end=4.0, save_every=400,
                             variant=variant, shear_rate=shear_rate,
                             kappa=tuple(tuple(shear_rate * x for x in row)
                                         for row in simple_shear_gradient(1.0)))
    ds = simulate(prm, p0)
    p, r = ds.p.values, ds.r.values
    assert np.all(np.isfinite(p)) and np.all(np.isfinite(r))
    np.testing.assert_allclose(np.linalg.norm(p, axis=-1), 1.0, atol=1e-12)
    N = prm.N
    gap = (r[:, :-1] + N * p[:, :-1]) - (r[:, 1:] - N * p[:, 1:])
    assert np.max(np.abs(gap)) < 1e-9 * N * Nr


@settings(max_examples=15)
@given(E=stiffness, Nr=st.integers(2, 12), p0=directions)
def test_corrected_variant_is_mirror_symmetric(E, Nr, p0):
    prm = RodChainParameters(Nr=Nr, stiffness=E, dt=_dt(E), t_end=4.0, save_every=400,
                             variant="corrected")
    _, u0 = initial_vectors(p0, symmetric_u0=True)
    a = simulate(prm, p0, u0)
    b = simulate(prm, M @ p0, M @ u0)
    np.testing.assert_array_equal(b.p.values, a.p.values @ M)
    np.testing.assert_array_equal(b.p_end_to_end.values, a.p_end_to_end.values @ M)


@settings(max_examples=15)
@given(E=stiffness, Nr=st.integers(2, 12), p0=directions)
def test_radau_keeps_unit_rods(E, Nr, p0):
    prm = RodChainParameters(Nr=Nr, stiffness=E, variant="corrected")
    Y, stats = integrate(prm, p0, "radau", t_eval=np.linspace(0, 20, 21), rtol=1e-6,
                         atol=1e-6)
    p = Layout(Nr).unpack(Y)["p"]
    assert np.all(np.isfinite(Y))
    np.testing.assert_allclose(np.linalg.norm(p, axis=-1), 1.0, atol=1e-12)
    assert stats.max_unit_error < 1e-6


@settings(max_examples=10)
@given(Nr=st.integers(2, 10), p0=directions)
def test_stiff_chain_follows_jeffery_with_its_own_shape_factor(Nr, p0):
    """The rigid limit; the lag of particle inertia (Re = 0.1) bounds the gap (~0.06)."""
    prm = RodChainParameters(Nr=Nr, stiffness=1.0e6, variant="corrected")
    t = np.linspace(0, 30, 31)
    Y, _ = integrate(prm, p0, "radau", t_eval=t, rtol=1e-8, atol=1e-8)
    R = Layout(Nr).unpack(Y)["p"].mean(axis=1)
    R /= np.linalg.norm(R, axis=-1, keepdims=True)
    J = exact_orientation(p0, t, simple_shear_gradient(1.0), chain_shape_factor(Nr))
    assert np.max(np.linalg.norm(R - J, axis=-1)) < 0.1


def test_the_shear_rate_drops_out_in_flow_units():
    p0 = np.array([0.5, 0.5, 2**-0.5])
    runs = []
    for g in (1.0, 7.0):
        prm = RodChainParameters(Nr=6, stiffness=5e3, dt=1e-3, t_end=5.0, save_every=500,
                                 shear_rate=g, kappa=tuple(tuple(g * x for x in row)
                                                           for row in simple_shear_gradient(1.0)))
        runs.append(simulate(prm, p0).p.values)
    np.testing.assert_allclose(runs[0], runs[1], atol=1e-12)
