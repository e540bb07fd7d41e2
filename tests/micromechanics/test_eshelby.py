"""Closed-form prolate-spheroid Eshelby tensor against Mura's quadrature, and its limits."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrepro.micromechanics.eshelby import (
    eshelby_components,
    eshelby_tensor,
    spheroid_g,
)
from fibrepro.micromechanics.eshelby_alternatives import (
    eshelby_components_text,
    eshelby_tensor_mura,
    mura_integrals,
    spheroid_g_text,
)

# closed form vs quadrature: |diff| <= RTOL |S| + ATOL component by component. Measured
# worst case 4e-11 relative (ar = 1000, from cancellation in the closed form's small
# S1111 ~ 1e-6) and < 1e-15 absolute.
RTOL, ATOL = 1e-10, 1e-14

ASPECT_RATIOS = [1.05, 1.2, 2.0, 5.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
POISSON = [-0.9, -0.3, 0.0, 0.2, 0.35, 0.49]


def mura(ar: float, nu: float) -> np.ndarray:
    return eshelby_tensor_mura([ar, 1.0, 1.0], nu)


@pytest.mark.parametrize("ar", ASPECT_RATIOS)
@pytest.mark.parametrize("nu", POISSON)
def test_closed_form_matches_mura(ar: float, nu: float) -> None:
    np.testing.assert_allclose(eshelby_tensor(ar, nu), mura(ar, nu), rtol=RTOL, atol=ATOL)


@settings(max_examples=30, deadline=None)
@given(
    log_ar=st.floats(np.log(1.05), np.log(1000.0)),
    nu=st.floats(-0.9, 0.49),
)
def test_closed_form_matches_mura_property(log_ar: float, nu: float) -> None:
    ar = float(np.exp(log_ar))
    np.testing.assert_allclose(eshelby_tensor(ar, nu), mura(ar, nu), rtol=RTOL, atol=ATOL)


class TestMuraIntegrals:
    @pytest.mark.parametrize(
        "axes",
        [(1.0, 1.0, 1.0), (3.0, 1.0, 1.0), (5.0, 2.0, 0.5), (1000.0, 1.0, 1.0), (0.2, 1.0, 1.0)],
    )
    def test_identities(self, axes: tuple[float, float, float]) -> None:
        a = np.array(axes)
        Ii, Iij = mura_integrals(a)
        assert Ii.sum() == pytest.approx(4 * np.pi, rel=1e-13)
        for i in range(3):
            # 3 I_ii + sum_{j != i} I_ij = 4 pi / a_i^2
            others = sum(Iij[i, j] for j in range(3) if j != i)
            assert 3 * Iij[i, i] + others == pytest.approx(4 * np.pi / a[i] ** 2, rel=1e-12)
            # 3 a_i^2 I_ii + sum_{j != i} a_j^2 I_ij = 3 I_i
            others = sum(a[j] ** 2 * Iij[i, j] for j in range(3) if j != i)
            assert 3 * a[i] ** 2 * Iij[i, i] + others == pytest.approx(3 * Ii[i], rel=1e-12)
            for j in range(3):
                if a[i] != a[j]:
                    # I_ij = (I_j - I_i) / (a_i^2 - a_j^2)
                    expect = (Ii[j] - Ii[i]) / (a[i] ** 2 - a[j] ** 2)
                    assert Iij[i, j] == pytest.approx(expect, rel=1e-11)

    def test_sphere_values(self) -> None:
        Ii, Iij = mura_integrals([2.0, 2.0, 2.0])
        np.testing.assert_allclose(Ii, 4 * np.pi / 3, rtol=1e-13)
        np.testing.assert_allclose(Iij, 4 * np.pi / (5 * 4.0), rtol=1e-13)

    def test_scale_free(self) -> None:
        np.testing.assert_allclose(
            eshelby_tensor_mura([30.0, 1.0, 1.0], 0.3),
            eshelby_tensor_mura([300.0, 10.0, 10.0], 0.3),
            rtol=1e-12,
            atol=1e-15,
        )

    def test_bad_axes(self) -> None:
        with pytest.raises(ValueError, match="semi_axes"):
            mura_integrals([1.0, 0.0, 1.0])


@pytest.mark.parametrize("nu", POISSON)
def test_sphere_limit(nu: float) -> None:
    """ar -> 1: the sphere values (closed form is singular at 1, so evaluate at 1 + 1e-4)."""
    c = eshelby_components(1.0 + 1e-4, nu)
    d = 15.0 * (1.0 - nu)
    # distance from the sphere is O(1e-4); round-off of the 1/(ar^2-1)^2 cancellation ~1e-9
    tol = dict(rel=0, abs=1e-4)
    assert c.s1111 == pytest.approx((7 - 5 * nu) / d, **tol)
    assert c.s2222 == pytest.approx((7 - 5 * nu) / d, **tol)
    assert c.s1122 == pytest.approx((5 * nu - 1) / d, **tol)
    assert c.s2211 == pytest.approx((5 * nu - 1) / d, **tol)
    assert c.s2233 == pytest.approx((5 * nu - 1) / d, **tol)
    assert c.s1212 == pytest.approx((4 - 5 * nu) / d, **tol)
    assert c.s2323 == pytest.approx((4 - 5 * nu) / d, **tol)
    # and Mura's quadrature at exactly ar = 1 gives the same sphere
    S = eshelby_tensor_mura([1.0, 1.0, 1.0], nu)
    assert S[0, 0, 0, 0] == pytest.approx((7 - 5 * nu) / d, rel=1e-13)
    assert S[0, 0, 1, 1] == pytest.approx((5 * nu - 1) / d, rel=1e-12, abs=1e-15)
    assert S[0, 1, 0, 1] == pytest.approx((4 - 5 * nu) / d, rel=1e-13)


@pytest.mark.parametrize("nu", POISSON)
def test_cylinder_limit(nu: float) -> None:
    """ar -> infinity: the limits of a circular cylinder (corrections O(ln(ar)/ar^2))."""
    c = eshelby_components(1e6, nu)
    d = 1.0 - nu
    tol = dict(rel=0, abs=1e-10)
    assert c.s1111 == pytest.approx(0.0, **tol)
    assert c.s1122 == pytest.approx(0.0, **tol)
    assert c.s2222 == pytest.approx((5 - 4 * nu) / (8 * d), **tol)
    assert c.s2233 == pytest.approx((4 * nu - 1) / (8 * d), **tol)
    assert c.s2211 == pytest.approx(nu / (2 * d), **tol)
    assert c.s2323 == pytest.approx((3 - 4 * nu) / (8 * d), **tol)
    assert c.s1212 == pytest.approx(0.25, **tol)


def test_g_limits() -> None:
    assert spheroid_g(1.0 + 1e-6) == pytest.approx(2.0 / 3.0, rel=1e-5)
    assert spheroid_g(1e8) == pytest.approx(1.0, rel=1e-12)


class TestTensorStructure:
    def test_minor_symmetries_not_major(self) -> None:
        S = eshelby_tensor(7.0, 0.3)
        np.testing.assert_array_equal(S, S.transpose(1, 0, 2, 3))
        np.testing.assert_array_equal(S, S.transpose(0, 1, 3, 2))
        assert S[0, 0, 1, 1] != pytest.approx(S[1, 1, 0, 0])  # S1122 != S2211

    def test_transverse_isotropy(self) -> None:
        S = eshelby_tensor(7.0, 0.3)
        # transverse shear follows from the transverse normal components
        assert S[1, 2, 1, 2] == pytest.approx(0.5 * (S[1, 1, 1, 1] - S[1, 1, 2, 2]))

    def test_named_components_in_tensor(self) -> None:
        c = eshelby_components(4.0, 0.25)
        S = eshelby_tensor(4.0, 0.25)
        assert S[0, 0, 0, 0] == c.s1111
        assert S[2, 2, 2, 2] == c.s2222
        assert S[2, 2, 1, 1] == c.s2233
        assert S[2, 2, 0, 0] == c.s2211
        assert S[0, 0, 2, 2] == c.s1122
        assert S[2, 1, 2, 1] == c.s2323
        assert S[0, 2, 2, 0] == c.s1212

    def test_vectorised(self) -> None:
        ar = np.array([[2.0], [20.0]])
        nu = np.array([0.1, 0.3, 0.4])
        S = eshelby_tensor(ar, nu)
        assert S.shape == (2, 3, 3, 3, 3, 3)
        np.testing.assert_array_equal(S[1, 2], eshelby_tensor(20.0, 0.4))


@pytest.mark.parametrize("ar", [0.0, -3.0, np.inf, np.nan])
def test_rejects_bad_aspect_ratio(ar: float) -> None:
    with pytest.raises(ValueError, match=r"aspect ratio ar .*> 0"):
        eshelby_tensor(ar, 0.3)


@pytest.mark.parametrize("nu", [-1.0, 0.5, 0.7])
def test_rejects_bad_poisson(nu: float) -> None:
    with pytest.raises(ValueError, match=r"nu_m .*\(-1, 0\.5\)"):
        eshelby_tensor(10.0, nu)


class TestThesisTextVariants:
    """Each printed-text variant of Eq. 2.116-2.117 that differs from the listing is wrong."""

    @pytest.mark.parametrize("name", ["s1111", "s1122", "s1212", "s2211", "s2323"])
    @pytest.mark.parametrize("ar", [2.0, 10.0, 30.0])
    def test_text_component_rejected(self, name: str, ar: float) -> None:
        nu = 0.35
        quadrature = mura(ar, nu)
        index = {
            "s1111": (0, 0, 0, 0),
            "s1122": (0, 0, 1, 1),
            "s1212": (0, 1, 0, 1),
            "s2211": (1, 1, 0, 0),
            "s2323": (1, 2, 1, 2),
        }[name]
        listing = getattr(eshelby_components(ar, nu), name)
        text = eshelby_components_text(ar, nu)[name]
        assert listing == pytest.approx(quadrature[index], rel=RTOL, abs=ATOL)
        assert abs(text - quadrature[index]) > 1e-3 * max(abs(quadrature[index]), 1e-2)

    @pytest.mark.parametrize("ar", [2.0, 10.0, 30.0])
    def test_text_g_rejected(self, ar: float) -> None:
        g_text = spheroid_g_text(ar)
        assert g_text != pytest.approx(spheroid_g(ar), rel=1e-2)
        # the listing's g lies in (2/3, 1) as the potential theory requires; the text's not
        assert 2 / 3 < spheroid_g(ar) < 1
        assert not 2 / 3 < g_text < 1
