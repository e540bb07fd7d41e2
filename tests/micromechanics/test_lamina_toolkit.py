"""Spheres, platelets and aspect ratios near 1: the lamina functions over all ar > 0.

The independent references: Mura's quadrature of the Eshelby tensor of a general
ellipsoid (:func:`eshelby_tensor_mura`, no formula shared with the closed form or its
series), the sphere's Eshelby tensor, and the closed-form Mori-Tanaka moduli of spheres.
"""

import numpy as np
import pytest

from fibrepro.micromechanics import (
    Constituents,
    eshelby_components,
    eshelby_tensor,
    eshelby_tensor_mura,
    mori_tanaka_constants,
    spheroid_g,
    tandon_weng_constants,
)
from fibrepro.micromechanics import eshelby as es

NEAR_ONE = [1.0 - 1e-3, 1.0 - 1e-8, 1.0, 1.0 + 1e-8, 1.0 + 1e-7, 1.0 + 1e-5, 1.0 + 1e-3]
BAND_EDGES = [np.sqrt(1.0 + s * es.SERIES_BAND * f) for s in (-1, 1) for f in (0.999, 1.001)]
OBLATE = [0.001, 0.01, 0.1, 0.5, 0.9]
PHASES = dict(Ef=100.0, nu_f=0.3, Em=1.0, nu_m=0.35, Vf=0.1)


@pytest.mark.parametrize("ar", NEAR_ONE + BAND_EDGES + OBLATE + [1.5, 30.0])
@pytest.mark.parametrize("nu", [-0.5, 0.0, 0.35, 0.49])
def test_eshelby_against_mura_quadrature(ar, nu):
    err = np.abs(eshelby_tensor(ar, nu) - eshelby_tensor_mura([ar, 1.0, 1.0], nu)).max()
    assert err < 2e-13


@pytest.mark.parametrize("nu", [0.0, 0.35])
def test_sphere_values_exactly(nu):
    c = eshelby_components(1.0, nu)
    d = 15.0 * (1.0 - nu)
    for name, value in (("s1111", 7 - 5 * nu), ("s2222", 7 - 5 * nu), ("s1122", 5 * nu - 1),
                        ("s2211", 5 * nu - 1), ("s2233", 5 * nu - 1), ("s1212", 4 - 5 * nu),
                        ("s2323", 4 - 5 * nu)):
        assert getattr(c, name) == pytest.approx(value / d, rel=1e-15, abs=1e-16), name


def test_g_series_meets_the_closed_forms_at_the_band_edge():
    assert spheroid_g(1.0) == pytest.approx(2.0 / 3.0, rel=1e-15)
    for ar in BAND_EDGES:
        x = (ar - 1) * (ar + 1)
        series = es._polyval(np.array([float(c) for c in es._g_series(es.SERIES_TERMS)]), x)
        assert series == pytest.approx(float(es._g_closed(np.array(ar))), rel=1e-13)


def _mori_tanaka_spheres(Ef, nu_f, Em, nu_m, Vf):
    """Closed-form Mori-Tanaka moduli of spherical inclusions (the Hashin-Shtrikman bound
    on the matrix side): bulk and shear modulus, then E and nu."""
    K = lambda E, nu: E / (3 * (1 - 2 * nu))  # noqa: E731
    G = lambda E, nu: E / (2 * (1 + nu))      # noqa: E731
    Km, Gm, Kf, Gf = K(Em, nu_m), G(Em, nu_m), K(Ef, nu_f), G(Ef, nu_f)
    k = Km + Vf * (Kf - Km) / (1 + (1 - Vf) * (Kf - Km) / (Km + 4 * Gm / 3))
    zeta = Gm * (9 * Km + 8 * Gm) / (6 * (Km + 2 * Gm))
    g = Gm + Vf * (Gf - Gm) / (1 + (1 - Vf) * (Gf - Gm) / (Gm + zeta))
    return 9 * k * g / (3 * k + g), (3 * k - 2 * g) / (2 * (3 * k + g)), g


@pytest.mark.parametrize("ar", [1.0, 1.0 + 1e-8, 1.0 - 1e-8, 1.0 + 1e-7])
def test_tandon_weng_spheres_are_the_closed_form(ar):
    """At and near ar = 1 (where the closed form was 0.4 % off at 1 + 1e-7 and 25 % at
    1 + 1e-8) the lamina is isotropic with the spheres' Mori-Tanaka moduli."""
    E, nu, G = _mori_tanaka_spheres(**PHASES)
    c = tandon_weng_constants(Constituents(ar=ar, **PHASES))
    for name, value in (("E11", E), ("E22", E), ("G12", G), ("G23", G), ("nu12", nu),
                        ("nu23", nu)):
        assert float(getattr(c, name)) == pytest.approx(value, rel=1e-7), name


@pytest.mark.parametrize("ar", [0.01, 0.2, 0.7, 1.0, 1.0 + 1e-8, 1.3, 10.0])
def test_tandon_weng_equals_mori_tanaka_at_every_aspect_ratio(ar):
    phases = Constituents(ar=ar, **PHASES)
    tw, mt = tandon_weng_constants(phases), mori_tanaka_constants(phases)
    for name in ("E11", "E22", "G12", "G23", "nu12", "nu23"):
        assert float(getattr(tw, name)) == pytest.approx(float(getattr(mt, name)),
                                                         rel=1e-10), name


def test_platelets_stiffen_their_plane_and_fibres_their_axis():
    """Stiff platelets (axis x1 normal to the plate) reinforce x2 more than x1; fibres the
    reverse; both moduli are continuous through the sphere."""
    plate = tandon_weng_constants(Constituents(ar=0.02, **PHASES))
    fibre = tandon_weng_constants(Constituents(ar=50.0, **PHASES))
    assert plate.E22 > 1.5 * plate.E11 and fibre.E11 > 1.5 * fibre.E22
    ars = np.array([1 - 1e-6, 1 - 1e-9, 1.0, 1 + 1e-9, 1 + 1e-6])
    c = tandon_weng_constants(Constituents(ar=ars, **PHASES))
    assert np.ptp(c.E11) / c.E11[2] < 1e-5 and np.ptp(c.E22) / c.E22[2] < 1e-5
