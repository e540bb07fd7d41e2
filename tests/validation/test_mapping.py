"""The rod chain -> elastica mapping, checked against the chain's own load functions."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from fibrepro.flow import planar_extension_gradient
from fibrepro.rodchain import kernels
from fibrepro.rodchain.parameters import RodChainParameters
from fibrepro.validation import growth, mapping


def _straight(Nr: int, N: int) -> np.ndarray:
    """Rod centres of a straight chain along x1 centred at the origin."""
    r = np.zeros((Nr, 3))
    kernels.rod_centres(np.zeros(3), np.tile([1.0, 0.0, 0.0], (Nr, 1)), float(N), r)
    return r


@pytest.mark.parametrize("N", [1, 3])
def test_drag_per_length_is_three_along_and_across(N: int) -> None:
    Nr = 7
    r = _straight(Nr, N)
    Fh, Th = np.zeros((Nr, 3)), np.zeros((Nr, 3))
    for direction in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])):
        v = np.tile(direction, (Nr, 1))
        kernels.hydrodynamic_loads(np.zeros((Nr, 3)), r, v, np.zeros((3, 3)), np.zeros(3),
                                   float(N), Fh, Th)
        per_length = -Fh.sum(axis=0) / (2.0 * N * Nr)
        np.testing.assert_allclose(per_length, mapping.DRAG_PER_LENGTH * direction, atol=1e-14)


@pytest.mark.parametrize("N", [1, 2, 5])
def test_rod_rotational_drag_is_the_second_moment_of_the_line_drag(N: int) -> None:
    r = _straight(1, N)
    Fh, Th = np.zeros((1, 3)), np.zeros((1, 3))
    kernels.hydrodynamic_loads(np.array([[0.0, 0.0, 1.0]]), r, np.zeros((1, 3)),
                               np.zeros((3, 3)), np.zeros(3), float(N), Fh, Th)
    line, _ = quad(lambda s: mapping.DRAG_PER_LENGTH * s * s, -N, N)
    assert -Th[0, 2] == pytest.approx(line, rel=1e-12)
    assert mapping.rod_rotational_drag(N) == pytest.approx(line, rel=1e-12)


@pytest.mark.parametrize("N", [1, 4])
def test_bending_stiffness_is_moment_per_curvature(N: int) -> None:
    params = RodChainParameters(Nr=2, N=N, stiffness=3.0e4)
    theta = 1e-4
    p = np.array([[1.0, 0.0, 0.0], [np.cos(theta), np.sin(theta), 0.0]])
    Tb = np.zeros((3, 3))
    kernels.bending_torques_atan2(p, params.bending_constant, Tb)
    moment = np.linalg.norm(Tb[1])
    curvature = theta / (2.0 * N)  # joint angle over the joint spacing 2 N a
    assert moment / curvature == pytest.approx(mapping.bending_stiffness(params), rel=1e-9)
    assert mapping.bending_stiffness(params) == pytest.approx(3.0e4 / 4.0)


def test_mu_and_stiffness_are_inverse() -> None:
    for Nr, N, mu in ((10, 1, 60.0), (20, 3, 400.0)):
        E = mapping.stiffness_for_mu(mu, Nr, N)
        params = RodChainParameters(Nr=Nr, N=N, stiffness=E)
        assert mapping.chain_mu(params) == pytest.approx(mu, rel=1e-12)
        assert E == pytest.approx(192.0 * (N * Nr) ** 4 / mu, rel=1e-12)
    # compressional axis of a shear: half the strain rate, mu = 96 ar^4 / E
    params = RodChainParameters(Nr=30, N=1, stiffness=2.0e5)
    assert mapping.chain_mu(params, 0.5) == pytest.approx(96.0 * 30**4 / 2.0e5, rel=1e-12)


@pytest.mark.parametrize("Nr", [4, 9])
def test_chain_rotates_off_the_compressional_axis_at_two_lambda(Nr: int) -> None:
    # the largest linear rate of a stiff straight chain (mu = 192 Nr^4 / E < 0.2) is its
    # rigid in-plane rotation, 2 (1 - 1/Nr^2) (rigid_limit's Jeffery factor); inertia
    # shifts it by about -0.44 Re (measured: -4.4e-5 at Re = 1e-4, -4.4e-6 at 1e-5)
    kappa = tuple(tuple(row) for row in planar_extension_gradient(1.0))
    params = RodChainParameters(Nr=Nr, N=1, Re=1e-5, stiffness=1e7, kappa=kappa,
                                variant="corrected")
    sigma, _ = growth.linear_eigenpairs(params)
    assert sigma[0].real == pytest.approx(mapping.rigid_rotation_rate(Nr), rel=1e-5)


def test_bad_arguments_are_rejected() -> None:
    with pytest.raises(ValueError, match="mu"):
        mapping.stiffness_for_mu(-1.0, 10)
    with pytest.raises(ValueError, match="Nr"):
        mapping.stiffness_for_mu(10.0, 0)
    with pytest.raises(ValueError, match="strain_rate"):
        mapping.chain_mu(RodChainParameters(), 0.0)


def test_slender_body_mu_and_drag_ratio() -> None:
    from fibrepro.rodchain.drag import slender_body_coefficients

    Nr, mu = 12, 150.0
    E = mapping.stiffness_for_mu(mu, Nr, drag_law="slender_body")
    params = RodChainParameters(Nr=Nr, stiffness=E, variant="corrected",
                                drag_law="slender_body")
    assert mapping.chain_mu(params) == pytest.approx(mu, rel=1e-12)
    par, perp = slender_body_coefficients(12.0)
    assert E == pytest.approx(4.0 * perp * 24.0**4 / mu, rel=1e-12)
    assert mapping.drag_ratio(12.0, "slender_body") == pytest.approx(par / perp)
    assert mapping.drag_ratio(12.0) == 1.0
    with pytest.raises(ValueError, match="drag_law"):
        mapping.drag_ratio(12.0, "bead")


@pytest.mark.parametrize("Nr", [4, 9])
def test_slender_chain_rotates_off_the_compressional_axis_at_two_lambda(Nr: int) -> None:
    """Under slender-body drag the Jacobian's rigid rotation is 2 lambda with the
    slender chain's Jeffery factor (rigid_limit), derived independently of the Jacobian."""
    from fibrepro.rodchain.rigid_limit import slender_chain_shape_factor

    kappa = tuple(tuple(row) for row in planar_extension_gradient(1.0))
    params = RodChainParameters(Nr=Nr, N=1, Re=1e-5, stiffness=1e7, kappa=kappa,
                                variant="corrected", drag_law="slender_body")
    sigma, _ = growth.linear_eigenpairs(params)
    assert sigma[0].real == pytest.approx(2.0 * slender_chain_shape_factor(Nr), rel=1e-4)
