"""The flow conventions of fibrepro.flow (thesis Sec. 2.2.2, Sec. 3.2, Appendix A 1.1)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from fibrepro.flow import (
    rate_of_strain,
    shear_rate,
    simple_shear_gradient,
    vorticity_tensor,
    vorticity_vector,
)

finite = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
gradients = arrays(np.float64, (3, 3), elements=finite)
vectors = arrays(np.float64, (3,), elements=finite)


def test_simple_shear_is_v1_equal_gamma_x3():
    """Thesis Sec. 3.2: v1 = gamma_dot x3, v2 = v3 = 0, with v = kappa @ x."""
    gamma_dot = 2.5
    kappa = simple_shear_gradient(gamma_dot)
    x = np.array([0.3, -1.2, 0.7])
    np.testing.assert_array_equal(kappa @ x, [gamma_dot * x[2], 0.0, 0.0])
    np.testing.assert_array_equal(simple_shear_gradient(), [[0, 0, 1], [0, 0, 0], [0, 0, 0]])


def test_simple_shear_vorticity_is_plus_half_gamma_along_x2():
    """omega = curl(v)/2; for v1 = g x3: curl v = (0, dv1/dx3, 0) = (0, g, 0), by hand."""
    np.testing.assert_array_equal(vorticity_vector(simple_shear_gradient(3.0)), [0.0, 1.5, 0.0])


def test_vorticity_vector_is_half_curl_by_finite_differences():
    rng = np.random.default_rng(1)
    kappa = rng.normal(size=(3, 3))

    def v(x):
        return kappa @ x

    h, x0 = 1e-6, rng.normal(size=3)
    grad = np.empty((3, 3))  # grad[i, j] = d v_i / d x_j
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        grad[:, j] = (v(x0 + e) - v(x0 - e)) / (2 * h)
    curl = np.array([grad[2, 1] - grad[1, 2], grad[0, 2] - grad[2, 0], grad[1, 0] - grad[0, 1]])
    np.testing.assert_allclose(vorticity_vector(kappa), curl / 2, atol=1e-8)


@given(gradients, vectors)
def test_decomposition_identities(kappa, p):
    d, w, omega = rate_of_strain(kappa), vorticity_tensor(kappa), vorticity_vector(kappa)
    np.testing.assert_allclose(d + w, kappa, atol=1e-12)
    np.testing.assert_array_equal(d, d.T)
    np.testing.assert_array_equal(w, -w.T)
    assert abs(np.sum(d * w)) < 1e-10  # symmetric : antisymmetric = 0
    np.testing.assert_allclose(w @ p, np.cross(omega, p), atol=1e-10)
    assert np.isclose(np.trace(d), np.trace(kappa))  # div v
    assert np.isclose(shear_rate(kappa) ** 2, 2 * np.trace(d @ d))


@pytest.mark.parametrize("gamma_dot", [1.0, 0.25, -4.0])
def test_shear_rate_of_simple_shear(gamma_dot):
    """Under thesis Eq. 2.10, gamma_dot = sqrt(2 tr D^2): needs D = (kappa + kappa^T)/2."""
    kappa = simple_shear_gradient(gamma_dot)
    assert shear_rate(kappa) == pytest.approx(abs(gamma_dot), rel=1e-15)
    # the printed text's D = kappa + kappa^T (no 1/2) would give twice the shear rate
    d_printed = kappa + kappa.T
    assert np.sqrt(2 * np.trace(d_printed @ d_printed)) == pytest.approx(2 * abs(gamma_dot))


@pytest.mark.parametrize("bad", [np.zeros((2, 3)), np.zeros(9), [[np.nan, 0, 0]] + [[0] * 3] * 2])
def test_bad_gradient_rejected(bad):
    for fn in (rate_of_strain, vorticity_tensor, vorticity_vector, shear_rate):
        with pytest.raises(ValueError, match="kappa"):
            fn(bad)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_bad_shear_rate_rejected(bad):
    with pytest.raises(ValueError, match="shear_rate"):
        simple_shear_gradient(bad)
