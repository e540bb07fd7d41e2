"""Tandon-Weng lamina constants: literal equations, text variants, limits, validation.

The comparison with the independent Mori-Tanaka computation is in test_mori_tanaka.py;
here Mori-Tanaka is the referee that rejects each printed-text variant of Eq. 2.106-2.117.
"""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.micromechanics.eshelby import eshelby_components
from fibrepro.micromechanics.eshelby_alternatives import spheroid_g_text
from fibrepro.micromechanics.mori_tanaka import mori_tanaka_constants
from fibrepro.micromechanics.tandon_weng import (
    Constituents,
    LaminaConstants,
    tandon_weng_constants,
    transversely_isotropic_compliance,
    transversely_isotropic_stiffness,
)

# the thesis's Fig. 4.11 lamina (Ef/Em = 100, nu_f = 0.30, nu_m = 0.35, Vf = 0.03, ar = 30)
# and a stiffer, denser one where differences are larger
FIG_4_11 = dict(Ef=100.0, nu_f=0.30, Em=1.0, nu_m=0.35, Vf=0.03, ar=30.0)
DENSE = dict(Ef=70.0, nu_f=0.22, Em=3.0, nu_m=0.38, Vf=0.25, ar=10.0)
NAMES = ("E11", "E22", "G12", "G23", "nu12", "nu23")


def literal_tandon_weng(
    Ef: float,
    nu_f: float,
    Em: float,
    nu_m: float,
    Vf: float,
    ar: float,
    variant: str = "listing",
) -> dict[str, float]:
    """Eq. 2.106-2.115 transcribed term by term, unscaled (divides by lam_f - lam_m).

    ``variant`` selects one printed-text deviation from the listing at a time:
    "E11_no_A" (2.106), "E22_A5_1-nu" (2.107), "G23_S2233" (2.109), "B1_1+Vf" (2.113),
    "D1_nu_f" (2.114), "g_text" (2.117), "nu12_nu_f" (2.110 as listed).
    """
    lm = Em * nu_m / ((1 + nu_m) * (1 - 2 * nu_m))
    mum = Em / (2 * (1 + nu_m))
    lf = Ef * nu_f / ((1 + nu_f) * (1 - 2 * nu_f))
    muf = Ef / (2 * (1 + nu_f))
    c = eshelby_components(ar, nu_m)
    S1111, S2222, S2233, S2211 = c.s1111, c.s2222, c.s2233, c.s2211
    S1122, S2323, S1212 = c.s1122, c.s2323, c.s1212
    if variant == "g_text":  # recompute every component with the text's g
        q, a2, d, k = ar**2 - 1, ar**2, 1 - nu_m, 1 - 2 * nu_m
        g = spheroid_g_text(ar)
        S1111 = (k + (3 * a2 - 1) / q - (k + 3 * a2 / q) * g) / (2 * d)
        S2222 = 3 * a2 / (8 * d * q) + (k - 9 / (4 * q)) * g / (4 * d)
        S2233 = (a2 / (2 * q) - (k + 3 / (4 * q)) * g) / (4 * d)
        S2211 = -a2 / (2 * d * q) + (3 * a2 / q - k) * g / (4 * d)
        S1122 = -(k + 1 / q) / (2 * d) + (k + 3 / (2 * q)) * g / (2 * d)
        S2323 = (a2 / (2 * q) + (k - 3 / (4 * q)) * g) / (4 * d)
        S1212 = (k - (a2 + 1) / q - 0.5 * (k - 3 * (a2 + 1) / q) * g) / (4 * d)
    shear_diff = (nu_f if variant == "D1_nu_f" else muf) - mum
    D1 = 1 + 2 * shear_diff / (lf - lm)
    D2 = (lm + 2 * mum) / (lf - lm)
    D3 = lm / (lf - lm)
    b1_weight = (1 + Vf) if variant == "B1_1+Vf" else (1 - Vf)
    B1 = Vf * D1 + D2 + b1_weight * (D1 * S1111 + 2 * S2211)
    B2 = Vf + D3 + (1 - Vf) * (D1 * S1122 + S2222 + S2233)
    B3 = Vf + D3 + (1 - Vf) * (S1111 + (1 + D1) * S2211)
    B4 = Vf * D1 + D2 + (1 - Vf) * (S1122 + D1 * S2222 + S2233)
    B5 = Vf + D3 + (1 - Vf) * (S1122 + S2222 + D1 * S2233)
    A1 = D1 * (B4 + B5) - 2 * B2
    A2 = (1 + D1) * B2 - (B4 + B5)
    A3 = B1 - D1 * B3
    A4 = (1 + D1) * B1 - 2 * B3
    A5 = (1 - D1) / (B4 - B5)
    A = 2 * B2 * B3 - B1 * (B4 + B5)
    E11 = Em / (1 + Vf * (A1 + 2 * nu_m * A2) / (1.0 if variant == "E11_no_A" else A))
    a5_factor = (1 - nu_m) if variant == "E22_A5_1-nu" else (1 + nu_m)
    E22 = Em / (1 + Vf * (-2 * nu_m * A3 + (1 - nu_m) * A4 + a5_factor * A5 * A) / (2 * A))
    G12 = mum * (1 + Vf / (mum / (muf - mum) + 2 * (1 - Vf) * S1212))
    s23 = S2233 if variant == "G23_S2233" else S2323
    G23 = mum * (1 + Vf / (mum / (muf - mum) + 2 * (1 - Vf) * s23))
    w = nu_f if variant == "nu12_nu_f" else Vf
    nu12 = (nu_m * A - w * (A3 - nu_m * A4)) / (A + w * (A1 + 2 * nu_m * A2))
    return dict(E11=E11, E22=E22, G12=G12, G23=G23, nu12=nu12, nu23=E22 / (2 * G23) - 1)


@pytest.mark.parametrize("params", [FIG_4_11, DENSE])
def test_scaled_implementation_equals_literal_equations(params: dict) -> None:
    """The removable-singularity-free form of the module equals the equations as written."""
    tw = tandon_weng_constants(Constituents(**params))
    lit = literal_tandon_weng(**params)
    for name in NAMES:
        assert getattr(tw, name) == pytest.approx(lit[name], rel=1e-12), name
    listing = tandon_weng_constants(Constituents(**params), nu12_form="thesis_listing")
    assert listing.nu12 == pytest.approx(
        literal_tandon_weng(**params, variant="nu12_nu_f")["nu12"], rel=1e-12
    )


# (variant, the constants it changes). Each must move that constant away from Mori-Tanaka.
TEXT_VARIANTS = [
    ("E11_no_A", ["E11"]),
    ("E22_A5_1-nu", ["E22"]),
    ("G23_S2233", ["G23"]),
    ("B1_1+Vf", ["E11", "E22", "nu12"]),
    ("D1_nu_f", ["E11", "E22", "nu12"]),
    ("g_text", ["E11", "E22", "G12", "G23", "nu12"]),
    ("nu12_nu_f", ["nu12"]),
]


@pytest.mark.parametrize(("variant", "changed"), TEXT_VARIANTS)
@pytest.mark.parametrize("params", [FIG_4_11, DENSE])
def test_text_variants_disagree_with_mori_tanaka(
    variant: str, changed: list[str], params: dict
) -> None:
    mt = mori_tanaka_constants(Constituents(**params))
    listing = literal_tandon_weng(**params)
    text = literal_tandon_weng(**params, variant=variant)
    for name in changed:
        reference = getattr(mt, name)
        if variant != "nu12_nu_f":
            assert listing[name] == pytest.approx(reference, rel=1e-12), name
        # every variant moves its constant by far more than round-off (>= 0.1 %)
        assert abs(text[name] / reference - 1) > 1e-3, (variant, name)


def test_nu12_forms() -> None:
    """Tucker-Liang (Vf) form equals Mori-Tanaka; the listing's (nu_f) form does not."""
    mt = mori_tanaka_constants(Constituents(**FIG_4_11))
    tl = tandon_weng_constants(Constituents(**FIG_4_11))
    listing = tandon_weng_constants(Constituents(**FIG_4_11), nu12_form="thesis_listing")
    assert tl.nu12 == pytest.approx(mt.nu12, rel=1e-13)
    assert abs(listing.nu12 / mt.nu12 - 1) > 3e-3  # 3.8e-3 at the Fig. 4.11 parameters
    for other in ("E11", "E22", "G12", "G23", "nu23"):
        assert getattr(listing, other) == getattr(tl, other)


def test_vf_zero_is_matrix() -> None:
    Em, nu_m = 2.0, 0.35
    c = tandon_weng_constants(Constituents(80.0, 0.25, Em, nu_m, 0.0, 20.0))
    assert c.E11 == pytest.approx(Em, rel=1e-14)
    assert c.E22 == pytest.approx(Em, rel=1e-14)
    assert c.G12 == pytest.approx(Em / (2 * (1 + nu_m)), rel=1e-14)
    assert c.G23 == pytest.approx(Em / (2 * (1 + nu_m)), rel=1e-14)
    assert c.nu12 == pytest.approx(nu_m, rel=1e-14)
    assert c.nu23 == pytest.approx(nu_m, rel=1e-13)
    # the listing's nu12 does not reduce to the matrix value
    listing = tandon_weng_constants(Constituents(80.0, 0.25, Em, nu_m, 0.0, 20.0),
                                    nu12_form="thesis_listing")
    assert abs(listing.nu12 - nu_m) > 1e-3


def test_equal_phases_need_no_division_by_zero() -> None:
    """lam_f = lam_m and mu_f = mu_m: the thesis's D_i divide by zero; this module does not."""
    with np.errstate(all="raise"):
        c = tandon_weng_constants(Constituents(3.0, 0.3, 3.0, 0.3, 0.4, 15.0))
    assert c.E11 == pytest.approx(3.0, rel=1e-14)
    assert c.E22 == pytest.approx(3.0, rel=1e-14)
    assert c.nu12 == pytest.approx(0.3, rel=1e-14)
    assert c.G23 == pytest.approx(3.0 / 2.6, rel=1e-14)


def test_stiffening_trends() -> None:
    """E11 grows with aspect ratio towards a plateau; stiff fibres stiffen the lamina."""
    ar = np.array([2.0, 5.0, 10.0, 30.0, 100.0, 1000.0])
    c = tandon_weng_constants(Constituents(100.0, 0.3, 1.0, 0.35, 0.1, ar))
    assert np.all(np.diff(c.E11) > 0)
    assert np.all(c.E22 > 1.0)
    assert c.E11[-1] < 0.1 * 100.0 + 0.9 * 1.0  # below the Voigt (rule of mixtures) bound


def test_vectorised_matches_scalar() -> None:
    Vf = np.array([0.0, 0.1, 0.3])
    ar = np.array([[5.0], [50.0]])
    c = tandon_weng_constants(Constituents(100.0, 0.3, 1.0, 0.35, Vf, ar))
    assert c.E11.shape == (2, 3)
    s = tandon_weng_constants(Constituents(100.0, 0.3, 1.0, 0.35, 0.3, 50.0))
    for name in NAMES:
        assert getattr(c, name)[1, 2] == pytest.approx(getattr(s, name), rel=1e-15)


class TestLaminaMatrices:
    def test_compliance_layout(self) -> None:
        c = LaminaConstants(E11=10.0, E22=2.0, G12=0.8, G23=0.7, nu12=0.3, nu23=0.4)
        S = transversely_isotropic_compliance(c)
        np.testing.assert_allclose(np.diag(S), [0.1, 0.5, 0.5, 1 / 0.7, 1 / 0.8, 1 / 0.8])
        assert S[0, 1] == S[1, 0] == S[0, 2] == S[2, 0] == pytest.approx(-0.03)
        assert S[1, 2] == S[2, 1] == pytest.approx(-0.2)
        off = S.copy()
        off[:3, :3] = 0
        np.fill_diagonal(off, 0)
        assert not off.any()

    def test_stiffness_is_inverse_and_spd(self) -> None:
        c = tandon_weng_constants(Constituents(**DENSE))
        S = transversely_isotropic_compliance(c)
        C = transversely_isotropic_stiffness(c)
        np.testing.assert_allclose(C @ S, np.eye(6), atol=1e-13)
        np.testing.assert_allclose(C, C.T, rtol=1e-13)
        assert np.all(np.linalg.eigvalsh(C) > 0)
        # transverse isotropy: C44 = (C22 - C23) / 2
        assert C[3, 3] == pytest.approx(0.5 * (C[1, 1] - C[1, 2]), rel=1e-12)

    def test_stacked(self) -> None:
        c = tandon_weng_constants(Constituents(100.0, 0.3, 1.0, 0.35, np.array([0.05, 0.1]), 30.0))
        assert transversely_isotropic_stiffness(c).shape == (2, 6, 6)


@pytest.mark.parametrize(
    ("override", "pattern"),
    [
        (dict(Vf=1.0), r"volume fraction Vf .*\[0, 1\)"),
        (dict(Vf=-0.1), r"volume fraction Vf"),
        (dict(ar=0.0), r"aspect ratio ar .*> 0"),
        (dict(Ef=0.0), r"fibre Young's modulus .*> 0"),
        (dict(Em=-1.0), r"matrix Young's modulus"),
        (dict(nu_f=0.5), r"fibre Poisson ratio .*\(-1, 0\.5\)"),
        (dict(nu_m=-1.0), r"matrix Poisson ratio"),
        (dict(Vf=np.nan), r"volume fraction"),
    ],
)
def test_validation(override: dict, pattern: str) -> None:
    with pytest.raises(ValueError, match=pattern):
        tandon_weng_constants(Constituents(**{**FIG_4_11, **override}))


def test_an_unknown_nu12_form_is_refused() -> None:
    with pytest.raises(ValueError, match=r"nu12_form"):
        tandon_weng_constants(Constituents(**FIG_4_11), nu12_form="text")  # type: ignore[arg-type]
