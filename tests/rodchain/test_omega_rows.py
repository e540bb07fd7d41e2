"""The analytic omega rows of the corrected ODE's Jacobian (fibrepro.rodchain.omega_rows).

Independent references: central differences of the right-hand side (truncation error
``O(h^2)``, far below the forward differences' ``O(sqrt(eps))``) on random chain states,
bent or straight, twisted, spinning, in random linear flows, under either drag law; the
forward-difference rows (``jacobian="differences"``) must agree with them to their own
accuracy. And a corrected Radau run with either Jacobian reaches the same solution to
well within its tolerance.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrepro.rodchain import RodChainParameters, ode
from fibrepro.rodchain.integrators import integrate
from tests.rodchain.test_ode import TILTED, R_over_L, rhs_of, unit


def _state(seed: int, Nr: int, bend: float, straight: bool) -> np.ndarray:
    """Random rods (``bend``: the spread of their directions; ``straight``: all along the
    first, where the bending torque's ``theta / sin theta`` takes its limit), angular
    velocities, twists, centre of mass and velocity."""
    rng = np.random.default_rng(seed)
    p = unit(rng.normal(size=3) + bend * rng.normal(size=(Nr, 3)).cumsum(axis=0))
    if straight:
        p[:] = p[0]
    y = ode.Layout(Nr).pack(p, rng.normal(size=(Nr, 3)), 0.3 * rng.normal(size=Nr - 1),
                            rng.normal(size=3), rng.normal(size=3))
    return y


def _jacobian(prm: RodChainParameters, y: np.ndarray, differences: bool) -> np.ndarray:
    n = y.size
    f0, ws = rhs_of(prm, y)
    J = np.empty((n, n))
    ode.jacobian(y, f0, prm.kappa_hat, prm.omega_inf, ode.ode_constants(prm), ws, J,
                 np.empty(n), np.empty(n), differences)
    return J


def _central(prm: RodChainParameters, y: np.ndarray, rows) -> np.ndarray:
    n = y.size
    out = np.empty((np.arange(n)[rows].size, n))
    for j in range(n):
        h = 1e-5 * max(1.0, abs(y[j]))
        e = np.zeros(n)
        e[j] = h
        out[:, j] = (rhs_of(prm, y + e)[0][rows] - rhs_of(prm, y - e)[0][rows]) / (2 * h)
    return out


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), Nr=st.integers(2, 9),
       bend=st.sampled_from([1e-4, 0.05, 0.4]), straight=st.booleans(),
       stiffness=st.sampled_from([1e2, 2e3, 2e5]),
       flow=st.lists(st.floats(-1, 1), min_size=9, max_size=9),
       drag_law=st.sampled_from(["beads", "slender_body"]))
def test_analytic_omega_rows_equal_central_and_forward_differences(seed, Nr, bend, straight,
                                                                   stiffness, flow, drag_law):
    """The rows the analytic code writes: omega (and, under slender-body drag, v_cm)."""
    prm = RodChainParameters(Nr=Nr, stiffness=stiffness, variant="corrected",
                             kappa=np.reshape(flow, (3, 3)), drag_law=drag_law)
    y = _state(seed, Nr, bend, straight)
    layout = ode.Layout(Nr)
    rows = layout.omega if drag_law == "beads" else np.r_[layout.omega, layout.v_cm]
    analytic = _jacobian(prm, y, False)
    forward = _jacobian(prm, y, True)
    central = _central(prm, y, rows)
    scale = max(np.abs(central).max(), 1.0)
    # central differences' truncation and round-off: at most 3.4e-10 of the largest
    # entry over 150 such states, where forward differences miss by 3e-9 to 1e-7
    assert np.abs(analytic[rows] - central).max() < 1.5e-9 * scale
    # forward differences: O(sqrt(eps)) of the entries' scale
    assert np.abs(forward[rows] - central).max() < 1e-5 * scale
    # every other row is the same analytic code either way
    others = np.ones(y.size, dtype=bool)
    others[rows] = False
    np.testing.assert_array_equal(analytic[others], forward[others])


@pytest.mark.parametrize("drag_law", ["beads", "slender_body"])
def test_radau_with_either_jacobian_reaches_the_same_solution(drag_law):
    """A bent, tumbling fibre over 20 flow units at rtol = atol = 1e-4 (the ensembles'):
    same accepted steps within a few, states within 1e-6, far inside the tolerance; the
    analytic Jacobian costs one right-hand side, the differenced one a column each."""
    Nr = 10
    prm = RodChainParameters(Nr=Nr, stiffness=2e3, variant="corrected", drag_law=drag_law)
    t_eval = np.linspace(0.0, 20.0, 41)
    runs = {jac: integrate(prm, TILTED, "radau", t_eval=t_eval, rtol=1e-4, atol=1e-4,
                           jacobian=jac) for jac in ("analytic", "differences")}
    (ya, sa), (yd, sd) = runs["analytic"], runs["differences"]
    assert sa.rhs_per_jacobian == 1
    assert sd.rhs_per_jacobian == 7 * Nr + (5 if drag_law == "slender_body" else -1)
    assert abs(sa.n_steps - sd.n_steps) <= 3
    assert np.abs(R_over_L(ya, Nr) - R_over_L(yd, Nr)).max() < 1e-6
    assert np.abs(ya - yd).max() < 1e-5


def test_jacobian_choice_is_checked():
    prm = RodChainParameters(Nr=3, stiffness=2e3, variant="corrected")
    with pytest.raises(ValueError, match="jacobian must be one of"):
        integrate(prm, TILTED, "radau", t_eval=[0.0, 1.0], rtol=1e-4, atol=1e-4,
                  jacobian="exact")
