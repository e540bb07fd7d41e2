"""Hsiao-Daniel wavy lamina: closed form (Eq. 4.8-4.10) against the numerical slice average."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from fibrepro.micromechanics.hsiao_daniel import (
    hsiao_daniel_constants,
    orthotropic_compliance,
    orthotropic_constants,
    waviness_integrals,
    wavy_compliance,
    wavy_stiffness,
)
from fibrepro.micromechanics.hsiao_daniel_alternatives import (
    E_x_text,
    local_fibre_angle,
    nu_xz_text,
    wavy_compliance_numerical,
)
from fibrepro.micromechanics.tandon_weng import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_compliance,
)

# closed form vs quadrature: measured worst case 9e-16 relative (entries and constants)
RTOL = 1e-10
A_OVER_L = [0.0, 0.005, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 3.0]


def lamina(**kw: float) -> np.ndarray:
    p = dict(Ef=100.0, nu_f=0.30, Em=1.0, nu_m=0.35, Vf=0.03, ar=30.0) | kw
    return transversely_isotropic_compliance(tandon_weng_constants(Constituents(**p)))


S_FIG = lamina()
S_DENSE = lamina(Ef=70.0, nu_f=0.22, Em=3.0, nu_m=0.38, Vf=0.3, ar=50.0)


def constants_of(S: np.ndarray) -> dict[str, float]:
    """Engineering constants read from an orthotropic Voigt compliance in x', y', z'."""
    return dict(
        E_x=1 / S[0, 0],
        E_y=1 / S[1, 1],
        E_z=1 / S[2, 2],
        nu_xy=-S[1, 0] / S[0, 0],
        nu_xz=-S[2, 0] / S[0, 0],
        nu_yx=-S[0, 1] / S[1, 1],
        nu_yz=-S[2, 1] / S[1, 1],
        nu_zx=-S[0, 2] / S[2, 2],
        nu_zy=-S[1, 2] / S[2, 2],
        G_yz=1 / S[3, 3],
        G_xz=1 / S[4, 4],
        G_xy=1 / S[5, 5],
    )


@pytest.mark.parametrize("S", [S_FIG, S_DENSE], ids=["fig4.11", "dense"])
@pytest.mark.parametrize("r", A_OVER_L)
def test_closed_form_equals_slice_average(S: np.ndarray, r: float) -> None:
    numeric = wavy_compliance_numerical(S, r)
    closed = hsiao_daniel_constants(S, r)
    for name, value in constants_of(numeric).items():
        assert getattr(closed, name) == pytest.approx(value, rel=RTOL), name
    np.testing.assert_allclose(
        wavy_compliance(S, r), numeric, rtol=RTOL, atol=1e-15 * np.abs(numeric).max()
    )


@settings(max_examples=25, deadline=None)
@given(
    r=st.floats(0.0, 2.0),
    Ef=st.floats(1.0, 500.0),
    nu_f=st.floats(0.0, 0.49),
    nu_m=st.floats(0.0, 0.49),
    Vf=st.floats(0.0, 0.6),
    log_ar=st.floats(np.log(1.1), np.log(1e3)),
)
def test_closed_form_equals_slice_average_property(
    r: float, Ef: float, nu_f: float, nu_m: float, Vf: float, log_ar: float
) -> None:
    S = lamina(Ef=Ef, nu_f=nu_f, nu_m=nu_m, Vf=Vf, ar=float(np.exp(log_ar)))
    numeric = wavy_compliance_numerical(S, r)
    np.testing.assert_allclose(
        wavy_compliance(S, r), numeric, rtol=RTOL, atol=1e-14 * np.abs(numeric).max()
    )


@pytest.mark.parametrize("r", [0.05, 0.3, 1.0])
def test_average_is_orthotropic_spd(r: float) -> None:
    numeric = wavy_compliance_numerical(S_DENSE, r)
    coupling = numeric.copy()
    coupling[:3, :3] = 0.0
    np.fill_diagonal(coupling, 0.0)
    assert np.abs(coupling).max() < 1e-15 * np.abs(numeric).max()  # S15, S46, ... vanish
    np.testing.assert_allclose(numeric, numeric.T, rtol=1e-14, atol=1e-16)
    assert np.all(np.linalg.eigvalsh(numeric) > 0)
    closed = wavy_compliance(S_DENSE, r)
    np.testing.assert_allclose(closed, closed.T, rtol=1e-13)
    assert np.all(np.linalg.eigvalsh(closed) > 0)


def test_straight_fibres_return_the_lamina_exactly() -> None:
    np.testing.assert_array_equal(wavy_compliance(S_DENSE, 0.0), S_DENSE)
    np.testing.assert_allclose(wavy_stiffness(S_DENSE, 0.0), np.linalg.inv(S_DENSE), rtol=1e-14)


@pytest.mark.parametrize("alpha", [0.0, 0.1, 1.0, 6.0, 50.0])
def test_waviness_integral_identities(alpha: float) -> None:
    w = waviness_integrals(alpha)
    assert w.I1 + 2 * w.I3 + w.I5 == pytest.approx(1.0, rel=1e-14)
    assert w.I6 + w.I8 == pytest.approx(1.0, rel=1e-14)


@pytest.mark.parametrize("alpha", [0.1, 1.0, 6.0])
def test_waviness_integrals_are_averages(alpha: float) -> None:
    """I1 = <c^4>, I3 = <c^2 s^2>, I5 = <s^4>, I6 = <c^2>, I8 = <s^2> over one wavelength."""

    def mean(f):
        return quad(lambda t: f(local_fibre_angle(alpha, t)), 0, 1, epsabs=0, epsrel=1e-13)[0]

    w = waviness_integrals(alpha)
    assert w.I1 == pytest.approx(mean(lambda th: np.cos(th) ** 4), rel=1e-12)
    assert w.I3 == pytest.approx(mean(lambda th: (np.cos(th) * np.sin(th)) ** 2), rel=1e-12)
    assert w.I5 == pytest.approx(mean(lambda th: np.sin(th) ** 4), rel=1e-12)
    assert w.I6 == pytest.approx(mean(lambda th: np.cos(th) ** 2), rel=1e-12)
    assert w.I8 == pytest.approx(mean(lambda th: np.sin(th) ** 2), rel=1e-12)


def test_reciprocity_and_trends() -> None:
    r = np.linspace(0.0, 0.5, 11)
    c = hsiao_daniel_constants(S_FIG, r)
    np.testing.assert_allclose(c.nu_xy / c.E_x, c.nu_yx / c.E_y, rtol=1e-13)
    np.testing.assert_allclose(c.nu_xz / c.E_x, c.nu_zx / c.E_z, rtol=1e-13)
    np.testing.assert_allclose(c.nu_yz / c.E_y, c.nu_zy / c.E_z, rtol=1e-13)
    assert np.all(np.diff(c.E_x) < 0)  # waviness softens the fibre direction
    np.testing.assert_allclose(c.E_y, c.E_y[0])  # y' is the rotation axis: unchanged


def test_vectorised() -> None:
    r = np.array([0.0, 0.1, 0.4])
    S = wavy_compliance(S_FIG, r)
    assert S.shape == (3, 6, 6)
    np.testing.assert_allclose(S[2], wavy_compliance(S_FIG, 0.4))
    stack = np.stack([S_FIG, S_DENSE])
    assert wavy_stiffness(stack, 0.1).shape == (2, 6, 6)


def test_compliance_layout_eq_4_10() -> None:
    c = hsiao_daniel_constants(S_DENSE, 0.2)
    S = orthotropic_compliance(c)
    np.testing.assert_allclose(S, wavy_compliance(S_DENSE, 0.2), rtol=1e-14, atol=1e-18)
    assert S[0, 1] == pytest.approx(-c.nu_yx / c.E_y)
    assert S[1, 0] == pytest.approx(-c.nu_xy / c.E_x)
    assert S[0, 2] == pytest.approx(-c.nu_zx / c.E_z)
    assert S[2, 1] == pytest.approx(-c.nu_yz / c.E_y)
    assert (S[3, 3], S[4, 4], S[5, 5]) == (1 / c.G_yz, 1 / c.G_xz, 1 / c.G_xy)
    back = orthotropic_constants(S)
    for name, value in vars(c).items():
        assert getattr(back, name) == pytest.approx(value, rel=1e-14), name
        assert constants_of(S)[name] == pytest.approx(value, rel=1e-14), name


class TestThesisTextVariants:
    @pytest.mark.parametrize("r", [0.02, 0.1, 0.5])
    def test_product_form_of_nu_xz_rejected(self, r: float) -> None:
        reference = constants_of(wavy_compliance_numerical(S_FIG, r))["nu_xz"]
        assert hsiao_daniel_constants(S_FIG, r).nu_xz == pytest.approx(reference, rel=RTOL)
        assert abs(nu_xz_text(S_FIG, r) / reference - 1) > 1e-2

    def test_product_form_is_not_unit_consistent(self) -> None:
        """Rescaling the moduli must leave a Poisson ratio unchanged; the product does not."""
        r = 0.1
        assert hsiao_daniel_constants(1e3 * S_FIG, r).nu_xz == pytest.approx(
            hsiao_daniel_constants(S_FIG, r).nu_xz, rel=1e-13
        )
        assert nu_xz_text(1e3 * S_FIG, r) != pytest.approx(nu_xz_text(S_FIG, r), rel=1e-2)

    @pytest.mark.parametrize("r", [0.02, 0.1, 0.5])
    def test_missing_I1_in_E_x_rejected(self, r: float) -> None:
        reference = constants_of(wavy_compliance_numerical(S_FIG, r))["E_x"]
        assert abs(E_x_text(S_FIG, r) / reference - 1) > 1e-3

    def test_mislabelled_line_is_nu_zx(self) -> None:
        """The text's first 'nu_z'y'' line (with S11 + S22 - S66) is -S_31/S_33 = nu_z'x'."""
        r = 0.2
        num = constants_of(wavy_compliance_numerical(S_FIG, r))
        c = hsiao_daniel_constants(S_FIG, r)
        assert c.nu_zx == pytest.approx(num["nu_zx"], rel=RTOL)
        assert c.nu_zy == pytest.approx(num["nu_zy"], rel=RTOL)
        assert abs(c.nu_zx / num["nu_zy"] - 1) > 1e-2


@pytest.mark.parametrize("bad", [-0.1, np.inf, np.nan])
def test_validation_amplitude(bad: float) -> None:
    with pytest.raises(ValueError, match=r"A_over_L must be finite and >= 0"):
        hsiao_daniel_constants(S_FIG, bad)
    with pytest.raises(ValueError, match=r"A_over_L"):
        wavy_compliance_numerical(S_FIG, bad)


def test_validation_lamina() -> None:
    orthotropic = S_FIG.copy()
    orthotropic[2, 2] *= 1.1
    with pytest.raises(ValueError, match="transversely isotropic"):
        hsiao_daniel_constants(orthotropic, 0.1)
    with pytest.raises(ValueError, match=r"\(6, 6\)"):
        hsiao_daniel_constants(np.eye(3), 0.1)
