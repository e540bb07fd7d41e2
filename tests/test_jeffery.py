"""Jeffery's equation and its exact solution (thesis Sec. 2.2.2, Eqs. 2.1, 2.8-2.10)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy.optimize import brentq
from scipy.spatial.transform import Rotation

from fibrepro.flow import simple_shear_gradient, vorticity_vector
from fibrepro.jeffery import (
    effective_aspect_ratio,
    exact_orientation,
    integrate_orientation,
    jeffery_period,
    jeffery_rate,
    orbit_constant,
    shape_factor,
    spherical_angles,
    unit_vector,
)

SHEAR = simple_shear_gradient(1.0)
AE_10 = effective_aspect_ratio(10.0)  # the rigid fibre of thesis Figs. 3.1, 3.2a

directions = arrays(np.float64, (3,), elements=st.floats(-1.0, 1.0)).filter(
    lambda p: np.linalg.norm(p) > 0.1)
shape_factors = st.floats(-1.0, 1.0)
aspect_ratios = st.floats(0.2, 50.0)
# traceless: Jeffery's equation is that of an incompressible flow (jeffery._gradient)
gradients = arrays(np.float64, (3, 3), elements=st.floats(-2.0, 2.0)).map(
    lambda k: k - np.trace(k) / 3.0 * np.eye(3))


def _unit(p):
    p = np.asarray(p, dtype=float)
    return p / np.linalg.norm(p, axis=-1, keepdims=True)


# ---------------------------------------------------------------- shape factors


def test_effective_aspect_ratio_values():
    assert effective_aspect_ratio(10.0) == pytest.approx(12.4 / np.sqrt(np.log(10.0)))
    assert AE_10 == pytest.approx(8.1718, abs=1e-4)
    np.testing.assert_allclose(effective_aspect_ratio([10.0, 30.0]),
                               [AE_10, 37.2 / np.sqrt(np.log(30.0))])


@pytest.mark.parametrize("bad", [1.0, 0.5, 0.0, -3.0, np.nan, np.inf])
def test_effective_aspect_ratio_rejects(bad):
    with pytest.raises(ValueError, match=r"aspect ratio ar .*> 1"):
        effective_aspect_ratio(bad)


@given(aspect_ratios)
def test_shape_factor_properties(ar):
    lam = shape_factor(ar)
    assert -1.0 < lam < 1.0
    assert shape_factor(1.0 / ar) == pytest.approx(-lam, abs=1e-12)  # oblate <-> prolate


def test_shape_factor_limits():
    assert shape_factor(1.0) == 0.0
    assert shape_factor(1e8) == pytest.approx(1.0, abs=1e-15)
    with pytest.raises(ValueError, match="ar"):
        shape_factor(0.0)


# ---------------------------------------------------------------- angles (Eq. 2.1)


def test_angle_convention_polar_axis_is_x3():
    # Appendix A 1.2: theta = 0, phi = pi/2 is a fibre along x3
    np.testing.assert_allclose(unit_vector(0.0, np.pi / 2), [0.0, 0.0, 1.0], atol=1e-16)
    # Sec. 4.3: theta = phi = pi/4 is [1/2, 1/2, 1/sqrt(2)]
    np.testing.assert_allclose(unit_vector(np.pi / 4, np.pi / 4), [0.5, 0.5, 2**-0.5])
    np.testing.assert_allclose(unit_vector(np.pi / 2, 0.0), [1.0, 0.0, 0.0], atol=1e-16)
    theta, phi = spherical_angles([0.0, 1.0, 0.0])
    assert theta == pytest.approx(np.pi / 2) and phi == pytest.approx(np.pi / 2)


@given(directions)
def test_angles_round_trip_and_end_symmetry(p):
    theta, phi = spherical_angles(p)
    assert 0.0 <= theta <= np.pi and 0.0 <= phi < 2 * np.pi
    np.testing.assert_allclose(unit_vector(theta, phi), _unit(p), atol=1e-12)
    # Eq. 2.2: -p is (pi - theta, pi + phi)
    np.testing.assert_allclose(unit_vector(np.pi - theta, np.pi + phi), -_unit(p), atol=1e-12)


def test_unit_vector_broadcasts():
    out = unit_vector(np.linspace(0, np.pi, 4)[:, None], np.linspace(0, 2 * np.pi, 5))
    assert out.shape == (4, 5, 3)
    np.testing.assert_allclose(np.linalg.norm(out, axis=-1), 1.0)


# ---------------------------------------------------------------- the rate, Eq. 2.8


def test_rate_sign_fibre_along_gradient_turns_towards_flow():
    """A fibre along x3 (Appendix A's initial condition) in v1 = x3 turns towards +x1."""
    lam = shape_factor(AE_10)
    np.testing.assert_allclose(jeffery_rate([0, 0, 1], SHEAR, lam), [(1 + lam) / 2, 0, 0])
    # and a fibre along the flow turns (slowly, for lam -> 1) towards -x3
    np.testing.assert_allclose(jeffery_rate([1, 0, 0], SHEAR, lam), [0, 0, -(1 - lam) / 2])


@given(directions, gradients, shape_factors)
def test_rate_is_tangent_and_odd(p, kappa, lam):
    rate = jeffery_rate(p, kappa, lam)
    assert abs(np.dot(rate, _unit(p))) < 1e-12
    np.testing.assert_allclose(jeffery_rate(-p, kappa, lam), -rate, atol=1e-15)
    np.testing.assert_allclose(jeffery_rate(3.0 * p, kappa, lam), rate, atol=1e-14)


@given(directions, gradients)
def test_sphere_rate_is_rigid_rotation(p, kappa):
    np.testing.assert_allclose(jeffery_rate(p, kappa, 0.0),
                               np.cross(vorticity_vector(kappa), _unit(p)), atol=1e-12)


# ---------------------------------------------------------------- the exact solution


@given(directions, gradients, shape_factors, st.floats(0.0, 5.0))
def test_exact_solution_satisfies_ode(p0, kappa, lam, t):
    h = 1e-5
    p_minus, p_t, p_plus = exact_orientation(p0, [t - h, t, t + h], kappa, lam)
    np.testing.assert_allclose(np.linalg.norm(p_t), 1.0, atol=1e-14)
    np.testing.assert_allclose((p_plus - p_minus) / (2 * h), jeffery_rate(p_t, kappa, lam),
                               atol=1e-7)


def test_exact_solution_shapes_and_initial_value():
    p0 = _unit(np.random.default_rng(2).normal(size=(4, 3)))
    assert exact_orientation(p0, np.linspace(0, 1, 7), SHEAR, 0.9).shape == (7, 4, 3)
    assert exact_orientation(p0[0], np.linspace(0, 1, 7), SHEAR, 0.9).shape == (7, 3)
    assert exact_orientation(p0, 0.5, SHEAR, 0.9).shape == (4, 3)
    np.testing.assert_allclose(exact_orientation(p0, 0.0, SHEAR, 0.9), p0, atol=1e-15)
    np.testing.assert_allclose(exact_orientation(2 * p0, 0.0, SHEAR, 0.9), p0, atol=1e-15)


@pytest.mark.parametrize("lam", [0.0, 0.5, float(shape_factor(AE_10)), 1.0, -0.7])
@pytest.mark.parametrize("flow", ["shear", "general"])
def test_exact_matches_solve_ivp(lam, flow):
    rng = np.random.default_rng(3)
    kappa = SHEAR if flow == "shear" else rng.normal(scale=0.5, size=(3, 3))
    kappa = kappa - np.trace(kappa) / 3.0 * np.eye(3)
    p0 = _unit(rng.normal(size=(5, 3)))
    t = np.linspace(0.0, 30.0 if flow == "shear" else 5.0, 61)
    exact = exact_orientation(p0, t, kappa, lam)
    ode = integrate_orientation(p0, t, kappa, lam)
    np.testing.assert_allclose(np.linalg.norm(exact, axis=-1), 1.0, atol=1e-14)
    np.testing.assert_allclose(ode, exact, atol=1e-9)


@given(directions, aspect_ratios)
def test_orbit_constant_conserved(p0, ae):
    p0 = _unit(p0)
    if abs(p0[1]) < 0.05:  # C is huge near the shear plane; compare its inverse there
        p0 = _unit(p0 + np.array([0.0, 0.1, 0.0]))
    lam = shape_factor(ae)
    t = np.linspace(0.0, 2.0 * jeffery_period(ae), 97)
    c = orbit_constant(exact_orientation(p0, t, SHEAR, lam), ae)
    np.testing.assert_allclose(c, orbit_constant(p0, ae), rtol=1e-10)


@given(directions, aspect_ratios)
def test_orbit_constant_is_thesis_eq_2_9(p, ae):
    """Eq. 2.9 with alpha from the vorticity axis x2, gamma from x3 in the x1-x3 plane."""
    p = _unit(p)
    if abs(p[1]) < 1e-3:
        p = _unit(p + np.array([0.0, 0.01, 0.0]))
    alpha = np.arccos(p[1])
    gamma = np.arctan2(p[0], p[2])
    c_thesis = np.tan(alpha) * np.sqrt(np.cos(gamma) ** 2 + np.sin(gamma) ** 2 / ae**2)
    # arccos loses precision near the axis (alpha ~ sqrt(eps) ~ 1.5e-8 is unresolved), so
    # the literal Eq. 2.9 is compared with an absolute floor of 1e-7
    assert orbit_constant(p, ae) == pytest.approx(abs(c_thesis), rel=1e-9, abs=1e-7)
    assert orbit_constant(-p, ae) == orbit_constant(p, ae)


def test_orbit_constant_limits():
    assert orbit_constant([0.0, 1.0, 0.0], 5.0) == 0.0  # spinning on the vorticity axis
    assert orbit_constant([1.0, 0.0, 1.0], 5.0) == np.inf  # tumbling in the shear plane
    assert orbit_constant(np.eye(3), 5.0).shape == (3,)


def _p1_zero_crossings(p0, ae, n_periods=3):
    lam = shape_factor(ae)
    period = jeffery_period(ae)
    t = np.linspace(0.0, n_periods * period, 400 * n_periods + 1)
    p1 = exact_orientation(p0, t, SHEAR, lam)[:, 0]
    idx = np.nonzero(np.sign(p1[:-1]) * np.sign(p1[1:]) < 0)[0]

    def f(s):
        return exact_orientation(p0, s, SHEAR, lam)[0]

    return np.array([brentq(f, t[i], t[i + 1], xtol=1e-14, rtol=1e-15) for i in idx])


@pytest.mark.parametrize("ae", [float(AE_10), float(effective_aspect_ratio(30.0)), 1.5, 0.4])
def test_period_matches_eq_2_10(ae):
    p0 = _unit([0.6, 0.3, 0.5])
    crossings = _p1_zero_crossings(p0, ae)
    assert len(crossings) >= 5
    measured = crossings[2:] - crossings[:-2]  # p1 crosses zero twice per period
    np.testing.assert_allclose(measured, jeffery_period(ae), rtol=1e-8)
    # p itself returns after one period; after half of one it is turned by pi about the
    # vorticity axis x2, (p1, p2, p3) -> (-p1, p2, -p3), which is -p only in the shear plane
    half_turn = np.array([-1.0, 1.0, -1.0])
    for frac, expected in [(1.0, p0), (0.5, half_turn * p0)]:
        np.testing.assert_allclose(
            exact_orientation(p0, frac * jeffery_period(ae), SHEAR, shape_factor(ae)),
            expected, atol=1e-11)


def test_period_scales_with_shear_rate():
    assert jeffery_period(AE_10, 2.0) == pytest.approx(jeffery_period(AE_10) / 2)
    kappa = simple_shear_gradient(2.0)
    p0 = _unit([1.0, 0.2, 0.0])
    np.testing.assert_allclose(
        exact_orientation(p0, jeffery_period(AE_10, 2.0), kappa, shape_factor(AE_10)), p0,
        atol=1e-11)
    with pytest.raises(ValueError, match="shear_rate"):
        jeffery_period(AE_10, 0.0)
    with pytest.raises(ValueError, match="ar_e"):
        jeffery_period(-1.0)


@given(directions, gradients, st.floats(-3.0, 3.0))
def test_sphere_rotates_rigidly_with_the_vorticity(p0, kappa, t):
    expected = Rotation.from_rotvec(vorticity_vector(kappa) * t).apply(_unit(p0))
    np.testing.assert_allclose(exact_orientation(p0, t, kappa, 0.0), expected, atol=1e-12)


@given(directions, gradients, shape_factors)
def test_end_symmetry(p0, kappa, lam):
    t = np.array([0.3, 1.7])
    np.testing.assert_allclose(exact_orientation(-p0, t, kappa, lam),
                               -exact_orientation(p0, t, kappa, lam), atol=1e-14)


@pytest.mark.parametrize("lam", [0.0, 0.9, 1.0])
def test_fibre_on_vorticity_axis_stays(lam):
    t = np.linspace(0.0, 100.0, 11)
    e2 = np.array([0.0, 1.0, 0.0])
    np.testing.assert_allclose(exact_orientation(e2, t, SHEAR, lam), np.tile(e2, (11, 1)),
                               atol=1e-14)
    np.testing.assert_allclose(integrate_orientation(e2, t, SHEAR, lam), np.tile(e2, (11, 1)),
                               atol=1e-14)


@given(directions)
def test_infinite_aspect_ratio_aligns_with_flow(p0):
    p0 = _unit(p0)
    if abs(p0[2]) < 0.1:  # with p3 = 0 the fibre (lam = 1) does not move at all
        p0 = _unit(p0 + np.array([0.0, 0.0, 0.2]))
    p = exact_orientation(p0, [1e2, 1e4, 1e6], SHEAR, 1.0)
    misalignment = 1.0 - np.abs(p[:, 0])
    assert np.all(np.diff(misalignment) < 0)
    assert misalignment[-1] < 1e-9


def test_stretching_flow_does_not_overflow():
    kappa = np.diag([1.0, -0.5, -0.5])  # uniaxial extension along x1
    p = exact_orientation(_unit([0.1, 0.5, 0.8]), [1e3, -1e3], kappa, 1.0)
    np.testing.assert_allclose(np.abs(p[0]), [1.0, 0.0, 0.0], atol=1e-12)
    assert abs(p[1, 0]) < 1e-12  # backwards in time: away from x1


# ---------------------------------------------------------------- validation


@pytest.mark.parametrize("bad", [[0.0, 0.0, 0.0], [np.nan, 1.0, 0.0], [1.0, 0.0], 1.0])
def test_bad_directions_rejected(bad):
    for call in (lambda: jeffery_rate(bad, SHEAR, 0.5), lambda: orbit_constant(bad, 2.0),
                 lambda: spherical_angles(bad)):
        with pytest.raises(ValueError, match=r"\bp\b"):
            call()
    with pytest.raises(ValueError, match="p0"):
        exact_orientation(bad, 1.0, SHEAR, 0.5)


@pytest.mark.parametrize("lam", [1.5, -1.01, np.nan])
def test_bad_shape_factor_rejected(lam):
    with pytest.raises(ValueError, match="lam"):
        exact_orientation([1.0, 0.0, 0.0], 1.0, SHEAR, lam)


def test_bad_times_rejected():
    with pytest.raises(ValueError, match="t"):
        exact_orientation([1.0, 0.0, 0.0], [0.0, np.inf], SHEAR, 0.5)
    with pytest.raises(ValueError, match="t"):
        integrate_orientation([1.0, 0.0, 0.0], [1.0, 0.5], SHEAR, 0.5)
    with pytest.raises(ValueError, match="t"):
        integrate_orientation([1.0, 0.0, 0.0], [-1.0], SHEAR, 0.5)
