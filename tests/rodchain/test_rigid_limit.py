"""The stiff rod chain follows Jeffery's equation with its own shape factor 1 - 1/Nr^2.

The shape factor is derived in fibrepro.rodchain.rigid_limit from the model's drag laws
(Eqs. 2.73-2.74); here it is checked against the simulated chain, an independent route
through the full dynamics (inertia, constraint forces, bending).
"""

from __future__ import annotations

import numpy as np
import pytest

import fibrepro.jeffery as jf
from fibrepro.figures.single_fibre import downward_crossings
from fibrepro.flow import simple_shear_gradient
from fibrepro.rodchain import RodChainParameters, simulate
from fibrepro.rodchain.rigid_limit import (
    chain_effective_aspect_ratio,
    chain_period,
    chain_shape_factor,
)


def _run(Nr: int, t_end: float, p0=(1.0, 0.0, 0.0)):
    params = RodChainParameters(Nr=Nr, N=1, Re=0.1, stiffness=2e5, dt=1e-3, t_end=t_end,
                                save_every=10)
    return simulate(params, p0)


def test_closed_forms():
    assert chain_shape_factor(10) == pytest.approx(0.99)
    assert chain_effective_aspect_ratio(10) == pytest.approx(np.sqrt(199.0))
    assert chain_period(1) == pytest.approx(4 * np.pi)  # a lone rod spins with omega = 1/2
    ae = chain_effective_aspect_ratio(np.arange(1, 50))
    lam = chain_shape_factor(np.arange(1, 50))
    np.testing.assert_allclose((ae**2 - 1) / (ae**2 + 1), lam, rtol=1e-14)
    with pytest.raises(ValueError, match="Nr"):
        chain_shape_factor(0)
    with pytest.raises(ValueError, match="Nr"):
        chain_shape_factor(2.5)


@pytest.mark.parametrize("Nr", [1, 2, 5, 10])
def test_simulated_period_is_the_chain_period(Nr):
    """Measured: relative differences 1e-7 (Nr = 1) to 4e-5 (Nr = 10), from Re = 0.1
    inertia and dt; the bound 2e-4 is far below the 42 % gap to Eq. 2.8's cylinder."""
    T = chain_period(Nr)
    ds = _run(Nr, 2.2 * T)
    crossings = downward_crossings(ds.time.values, ds.p_end_to_end.values[:, 0])
    assert crossings.size >= 2
    measured = float(np.diff(crossings).mean())
    assert measured == pytest.approx(T, rel=2e-4)


def test_chain_is_not_the_cylinder_of_eq_2_8():
    """The thesis compares with Eq. 2.10 at ae = 1.24 ar/sqrt(ln ar): 52.1, not 89.1."""
    thesis = jf.jeffery_period(jf.effective_aspect_ratio(10.0))
    assert thesis == pytest.approx(52.11, abs=0.01)
    assert chain_period(10) == pytest.approx(89.08, abs=0.01)


def test_trajectory_follows_jeffery_with_the_chain_shape_factor():
    """Over one orbit the stiff chain tracks Jeffery's exact solution with lambda = 0.99;
    the remaining gap is particle inertia and shrinks in proportion to Re (measured:
    1.0e-2 at Re = 0.1, 8.8e-4 at Re = 0.01). Eq. 2.8's cylinder is off by O(1)."""
    p0 = np.array([0.5, 0.5, 1 / np.sqrt(2)])
    errors = {}
    for Re, dt in ((0.1, 1e-3), (0.01, 3e-4)):
        params = RodChainParameters(Nr=10, N=1, Re=Re, stiffness=2e5, dt=dt, t_end=90.0,
                                    save_every=10)
        ds = simulate(params, p0)
        t = ds.time.values
        jeffery = jf.exact_orientation(p0, t, simple_shear_gradient(), chain_shape_factor(10))
        errors[Re] = np.abs(ds.p_end_to_end.values - jeffery).max()
    assert errors[0.1] < 1.5e-2
    assert errors[0.01] < 0.15 * errors[0.1]
    lam_cylinder = jf.shape_factor(jf.effective_aspect_ratio(10.0))
    cylinder = jf.exact_orientation(p0, t, simple_shear_gradient(), lam_cylinder)
    assert np.abs(ds.p_end_to_end.values - cylinder).max() > 0.3
