"""Waviness integrals from rod tangents against Eq. 4.9's closed forms and exact shapes."""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.micromechanics.hsiao_daniel import (
    averaged_compliance_entries,
    compliance_entries_from_integrals,
    waviness_integrals,
)
from fibrepro.micromechanics.tandon_weng import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_compliance,
)
from fibrepro.tangent_waviness import tangent_waviness_integrals


def _sine_polygon(A_over_L: float, rods: int) -> np.ndarray:
    """Unit directions of ``rods`` equal-length rods along z = A sin(2 pi x / L), L = 1
    (a rod chain's polygon: the joints equally spaced in arc length)."""
    x = np.linspace(0.0, 1.0, 200001)
    z = A_over_L * np.sin(2 * np.pi * x)
    arc = np.r_[0.0, np.cumsum(np.hypot(np.diff(x), np.diff(z)))]
    s = np.linspace(0.0, arc[-1], rods + 1)
    xs = np.interp(s, arc, x)
    pts = np.stack([xs, np.zeros_like(xs), A_over_L * np.sin(2 * np.pi * xs)], axis=-1)
    d = np.diff(pts, axis=0)
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


@pytest.mark.parametrize("A_over_L", [0.0, 0.02, 0.1, 0.3])
def test_a_fine_sine_polygon_gives_the_closed_forms(A_over_L):
    got = tangent_waviness_integrals(_sine_polygon(A_over_L, 4000), np.array([1.0, 0, 0]))
    want = waviness_integrals(2 * np.pi * A_over_L)
    for name in ("I1", "I3", "I5", "I6", "I8"):
        assert float(getattr(got, name)) == pytest.approx(float(getattr(want, name)),
                                                           abs=1e-6), name


def test_a_c_shaped_bow_is_wavy_though_a_full_wave_sine_fit_sees_nothing():
    # a half circle of rods: angles spread over +-90 degrees; exact averages with weights
    # |cos| over theta uniform in (-pi/2, pi/2): <c^2> = <|c|^3>/<|c|> = (4/3)/2 = 2/3
    theta = np.linspace(-np.pi / 2, np.pi / 2, 20001)[1:-1]
    theta = 0.5 * (theta[1:] + theta[:-1])
    p = np.stack([np.cos(theta), np.zeros_like(theta), np.sin(theta)], axis=-1)
    got = tangent_waviness_integrals(p, np.array([1.0, 0.0, 0.0]))
    assert float(got.I6) == pytest.approx(2 / 3, abs=1e-6)
    assert float(got.I1) == pytest.approx(8 / 15, abs=1e-6)  # <|c|^5>/<|c|> = (16/15)/2


def test_identities_leading_axes_and_bad_input():
    rng = np.random.default_rng(3)
    p = rng.normal(size=(4, 5, 7, 3))
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    d = rng.normal(size=(4, 5, 3))
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    w = tangent_waviness_integrals(p, d)
    assert w.I1.shape == (4, 5)
    np.testing.assert_allclose(w.I1 + 2 * w.I3 + w.I5, 1.0, atol=1e-14)
    assert np.all(w.I5 >= -1e-14) and np.all((w.I6 >= 0) & (w.I6 <= 1))
    with pytest.raises(ValueError, match="shape"):
        tangent_waviness_integrals(p, d[..., :2])
    with pytest.raises(ValueError, match="finite"):
        tangent_waviness_integrals(np.full((3, 3), np.nan), np.array([1.0, 0, 0]))
    normal = tangent_waviness_integrals(np.array([[0.0, 0, 1]]), np.array([1.0, 0, 0]))
    assert np.isnan(normal.I1)


def test_the_compliance_from_closed_form_integrals_is_the_sine_models():
    lamina = tandon_weng_constants(
        Constituents(Ef=100.0, nu_f=0.3, Em=1.0, nu_m=0.35, Vf=0.03, ar=30.0))
    S = transversely_isotropic_compliance(lamina)
    a = averaged_compliance_entries(S, 0.07)
    b = compliance_entries_from_integrals(S, waviness_integrals(2 * np.pi * 0.07))
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])
