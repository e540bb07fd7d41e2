"""Mori-Tanaka from tensors: the independent check of the Tandon-Weng closed form."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrepro.micromechanics.eshelby import eshelby_tensor
from fibrepro.micromechanics.mori_tanaka import (
    dilute_concentration,
    engineering_constants_transverse,
    mori_tanaka_constants,
    mori_tanaka_stiffness,
)
from fibrepro.micromechanics.tandon_weng import (
    Constituents,
    tandon_weng_constants,
    transversely_isotropic_compliance,
)
from fibrepro.micromechanics.voigt import (
    isotropic_stiffness,
    rotate_voigt,
    tensor_to_mandel,
    voigt_to_mandel,
)

NAMES = ("E11", "E22", "G12", "G23", "nu12", "nu23")
# Tandon-Weng (Tucker-Liang nu12) vs Mori-Tanaka: measured over 20 000 random draws of the
# ranges below, the worst relative differences were 2e-12 (E11, Ef/Em ~ 800, nu_f ~ 0.48),
# 1e-12 (nu12), 8e-14 (nu23), 3e-14 (E22), 1e-15 (G12, G23): round-off, not model error.
RTOL = 1e-11

lamina = st.fixed_dictionaries(
    dict(
        Ef=st.floats(1.0, 1000.0),
        nu_f=st.floats(0.0, 0.49),
        Em=st.just(1.0),
        nu_m=st.floats(0.0, 0.49),
        Vf=st.floats(0.0, 0.6),
        ar=st.floats(np.log(1.1), np.log(1e3)).map(np.exp),
    )
)
PROPERTY = settings(max_examples=50, deadline=None)


@PROPERTY
@given(lamina)
def test_tandon_weng_equals_mori_tanaka(params: dict) -> None:
    tw = tandon_weng_constants(Constituents(**params))
    mt = mori_tanaka_constants(Constituents(**params))
    for name in NAMES:
        assert getattr(tw, name) == pytest.approx(getattr(mt, name), rel=RTOL), name


@PROPERTY
@given(lamina)
def test_stiffness_equals_tandon_weng_stiffness(params: dict) -> None:
    """The full 6x6 matrices agree, so the MT lamina is transversely isotropic about x1."""
    S_tw = transversely_isotropic_compliance(tandon_weng_constants(Constituents(**params)))
    S_mt = np.linalg.inv(mori_tanaka_stiffness(Constituents(**params)))
    np.testing.assert_allclose(S_mt, S_tw, rtol=RTOL, atol=RTOL * np.abs(S_tw).max())


@PROPERTY
@given(lamina)
def test_symmetric_positive_definite(params: dict) -> None:
    C = mori_tanaka_stiffness(Constituents(**params))
    np.testing.assert_allclose(C, C.T, rtol=1e-12, atol=1e-13 * np.abs(C).max())
    assert np.all(np.linalg.eigvalsh(voigt_to_mandel(C)) > 0)


@PROPERTY
@given(lamina)
def test_invariant_under_rotation_about_fibre(params: dict) -> None:
    C = mori_tanaka_stiffness(Constituents(**params))
    t = 0.7
    Q = np.array([[1.0, 0, 0], [0, np.cos(t), -np.sin(t)], [0, np.sin(t), np.cos(t)]])
    np.testing.assert_allclose(rotate_voigt(C, Q), C, atol=1e-11 * np.abs(C).max())


def test_stiff_fibres_bounded_by_voigt_and_reuss() -> None:
    """Hill bounds: for a stiff-fibre lamina, Reuss <= MT <= Voigt in the Loewner order."""
    Ef, nu_f, Em, nu_m, Vf = 50.0, 0.25, 1.0, 0.35, 0.3
    C = voigt_to_mandel(mori_tanaka_stiffness(Constituents(Ef, nu_f, Em, nu_m, Vf, 20.0)))
    Cm = voigt_to_mandel(isotropic_stiffness(Em, nu_m))
    Cf = voigt_to_mandel(isotropic_stiffness(Ef, nu_f))
    upper = (1 - Vf) * Cm + Vf * Cf
    lower = np.linalg.inv((1 - Vf) * np.linalg.inv(Cm) + Vf * np.linalg.inv(Cf))
    assert np.all(np.linalg.eigvalsh(upper - C) > -1e-12)
    assert np.all(np.linalg.eigvalsh(C - lower) > -1e-12)


@pytest.mark.parametrize("Vf", [0.0, 1.0])
def test_volume_fraction_limits(Vf: float) -> None:
    C = mori_tanaka_stiffness(Constituents(80.0, 0.22, 2.0, 0.38, Vf, 25.0))
    expected = isotropic_stiffness(2.0, 0.38) if Vf == 0.0 else isotropic_stiffness(80.0, 0.22)
    np.testing.assert_allclose(C, expected, rtol=1e-13, atol=1e-13 * np.abs(expected).max())


def test_small_volume_fraction_tends_to_matrix() -> None:
    C = mori_tanaka_stiffness(Constituents(80.0, 0.22, 2.0, 0.38, 1e-9, 25.0))
    np.testing.assert_allclose(C, isotropic_stiffness(2.0, 0.38), rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("Vf", [0.1, 0.5, 0.9])
def test_equal_phases(Vf: float) -> None:
    C = mori_tanaka_stiffness(Constituents(3.0, 0.3, 3.0, 0.3, Vf, 12.0))
    np.testing.assert_allclose(C, isotropic_stiffness(3.0, 0.3), rtol=1e-14, atol=1e-14)


def test_dilute_concentration_of_matrix_is_identity() -> None:
    Cm = voigt_to_mandel(isotropic_stiffness(1.0, 0.3))
    E = tensor_to_mandel(eshelby_tensor(5.0, 0.3))
    np.testing.assert_allclose(dilute_concentration(E, Cm, Cm), np.eye(6), atol=1e-15)


def test_extracted_constants_definition() -> None:
    S = np.diag([1.0, 2.0, 2.0, 5.0, 4.0, 4.0])
    S[0, 1] = S[1, 0] = S[0, 2] = S[2, 0] = -0.3
    S[1, 2] = S[2, 1] = -0.8
    c = engineering_constants_transverse(S)
    assert (c.E11, c.E22, c.G12, c.G23) == (1.0, 0.5, 0.25, 0.2)
    assert c.nu12 == pytest.approx(0.3)
    assert c.nu23 == pytest.approx(0.4)


def test_vectorised() -> None:
    ar = np.array([2.0, 20.0, 200.0])
    C = mori_tanaka_stiffness(Constituents(100.0, 0.3, 1.0, 0.35, 0.1, ar))
    assert C.shape == (3, 6, 6)
    np.testing.assert_allclose(
        C[1], mori_tanaka_stiffness(Constituents(100.0, 0.3, 1.0, 0.35, 0.1, 20.0)))


def test_validation() -> None:
    with pytest.raises(ValueError, match=r"volume fraction Vf .*\[0, 1\]"):
        mori_tanaka_stiffness(Constituents(10.0, 0.3, 1.0, 0.3, 1.2, 10.0))
    with pytest.raises(ValueError, match=r"aspect ratio ar must be finite and > 0"):
        mori_tanaka_stiffness(Constituents(10.0, 0.3, 1.0, 0.3, 0.2, 0.0))
