"""Each public function answers accurately up to the edge of its accepted range and refuses,
by name, just beyond it: complex numbers, overflow, unit vectors in float32, the flow class.

Accurate values at the edges come from closed forms evaluated another way (asymptotics,
the inverse function), not from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro import buckling, jeffery
from fibrepro.cli import main as cli_main
from fibrepro.flow import simple_shear_gradient
from fibrepro.micromechanics import hsiao_daniel as hd
from fibrepro.micromechanics.averaging import global_stiffness
from fibrepro.rodchain.simulate import initial_vectors

SHEAR = simple_shear_gradient(1.0)


@pytest.mark.parametrize(("call", "words"), [
    (lambda: jeffery.shape_factor(2.0 + 1e-3j), "aspect ratio ar must be real"),
    (lambda: jeffery.shape_factor(np.array([3.0 + 0j])), "complex number is not accepted"),
    (lambda: jeffery.jeffery_period(10.0 + 0j), "ar_e must be real"),
    (lambda: jeffery.jeffery_rate([1.0, 0, 0], SHEAR + 0j, 0.5), "kappa must be real"),
    (lambda: buckling.critical_aspect_ratio(2e5 + 1j), "E_over_eta_gamma must be real"),
    (lambda: buckling.buckling_rhs(5.0 + 1j), "rc must be real"),
    (lambda: hd.waviness_from_amplitude(0.1 + 0.1j), "A_over_L must be real"),
    (lambda: initial_vectors([1j, 0, 0]), "p0 must be a 3-vector of finite numbers"),
], ids=["shape-factor", "shape-factor-array", "period", "kappa", "critical-ar", "rhs",
        "waviness", "p0"])
def test_complex_input_is_refused(call, words):
    with pytest.raises(ValueError, match=words):
        call()


def test_shape_factor_does_not_overflow_at_huge_aspect_ratios():
    # lam = (ar^2 - 1)/(ar^2 + 1) = 1 - 2/ar^2 + ...: 1 to rounding beyond ar ~ 1e8
    assert jeffery.shape_factor(1e200) == 1.0
    assert jeffery.shape_factor(1e308) == 1.0
    assert jeffery.shape_factor(1e-200) == -1.0
    # either side of the switch to 1/ar^2 (1e150) the same answer
    assert jeffery.shape_factor(np.nextafter(1e150, 0)) == jeffery.shape_factor(1e150) == 1.0
    assert jeffery.shape_factor(3.0) == 0.8


def test_jeffery_period_edges():
    # T = 2 pi (ae + 1/ae): at ae = 1e-300 it is 2 pi 1e300, finite
    assert jeffery.jeffery_period(1e-300) == pytest.approx(2 * math.pi * 1e300, rel=1e-15)
    with pytest.raises(ValueError, match=r"the Jeffery period .* is not representable "
                                         r"in floating point \(overflow\)"):
        jeffery.jeffery_period(1e-320)
    with pytest.raises(ValueError, match="overflow"):
        jeffery.jeffery_period(1.0, shear_rate=1e-310)


def test_effective_aspect_ratio_edge():
    ar = 1e306
    assert jeffery.effective_aspect_ratio(ar) == pytest.approx(1.24 * ar / math.sqrt(
        math.log(ar)), rel=1e-14)
    with pytest.raises(ValueError, match="effective aspect ratio is not representable"):
        jeffery.effective_aspect_ratio(1.7e308)


def test_orbit_constant_overflow_is_named():
    assert jeffery.orbit_constant([1.0, 1.0, 0.0], 1e-300) == pytest.approx(1e300)
    with pytest.raises(ValueError, match="the orbit constant of a fibre off the shear plane "
                                         "is not representable"):
        jeffery.orbit_constant([1.0, 1e-300, 0.0], 1e-300)
    assert jeffery.orbit_constant([1.0, 0.0, 0.0], 1e-300) == np.inf  # in the shear plane


@pytest.mark.parametrize("trace", [1e-3, -2.0])
def test_velocity_gradient_must_be_traceless(trace):
    kappa = SHEAR.copy()
    kappa[0, 0] = trace
    for call in (lambda: jeffery.jeffery_rate([1.0, 0, 0], kappa, 0.5),
                 lambda: jeffery.exact_orientation([1.0, 0, 0], 1.0, kappa, 0.5),
                 lambda: jeffery.integrate_orientation([1.0, 0, 0], [0.0, 1.0], kappa, 0.5)):
        with pytest.raises(ValueError, match=r"kappa must be traceless \(incompressible"):
            call()


def test_traceless_to_rounding_is_accepted():
    kappa = np.array([[1.0 / 3, 1.0, 0.0], [0.0, 1.0 / 3, 0.0], [0.0, 0.0, -2.0 / 3]])
    assert abs(np.trace(kappa)) < 1e-15  # rounding of thirds
    jeffery.jeffery_rate([1.0, 0, 0], kappa, 0.5)


def test_critical_aspect_ratio_at_its_upper_edge():
    top = buckling.MAX_STIFFNESS_RATIO
    rc = buckling.critical_aspect_ratio(top)
    # the inverse (a closed form) returns the stiffness: the root is accurate at the edge
    assert buckling.critical_stiffness(rc) == pytest.approx(top, rel=1e-12)
    # and the asymptotics: rc^4 = E (ln 2rc - 1.75) / 2
    assert rc == pytest.approx((top * (math.log(2 * rc) - 1.75) / 2) ** 0.25, rel=1e-12)
    with pytest.raises(ValueError, match=r"<= 1e\+300 \(above, rc\^4 overflows\)"):
        buckling.critical_aspect_ratio(1.01e300)
    with pytest.raises(ValueError, match=r"<= 1e\+300"):
        buckling.critical_aspect_ratio(1e307)  # used to saturate at about 9.7e76


def test_critical_stiffness_and_rhs_edges():
    assert np.isfinite(buckling.critical_stiffness(buckling.MAX_ASPECT_RATIO))
    with pytest.raises(ValueError, match=r"<= 1e\+76 \(above, 2 rc\^4 overflows\)"):
        buckling.critical_stiffness(1e77)
    small = buckling.MIN_ASPECT_RATIO
    assert buckling.buckling_rhs(small) == pytest.approx(
        (math.log(2 * small) - 1.75) / (2 * small**4), rel=1e-14)
    with pytest.raises(ValueError, match=r"rc must be finite and >= 1e-75"):
        buckling.buckling_rhs(1e-80)


def test_waviness_integrals_at_the_edge():
    # alpha >> 1: I6 = 1/r ~ 1/alpha, I1 ~ 1/(2 alpha), I3 ~ 1/(2 alpha), I5 -> 1
    alpha = hd.MAX_WAVINESS
    w = hd.waviness_integrals(alpha)
    assert float(w.I6) == pytest.approx(1 / alpha, rel=1e-12)
    assert float(w.I1) == pytest.approx(0.5 / alpha, rel=1e-12)
    assert float(w.I5) == 1.0
    with pytest.raises(ValueError, match=r"accepted: 0 to 1e\+100"):
        hd.waviness_integrals(1e101)
    with pytest.raises(ValueError, match=r"A_over_L must be finite and >= 0, got 1e\+200 "
                                         r"\(accepted: 0 to 1.59e\+99"):
        hd.waviness_from_amplitude(1e200)


def test_rotated_stiffness_overflow_is_named():
    # at 45 degrees C'11 = (C11 + C22 + 2 C12 + 4 C66) / 4: the sum overflows
    c = np.diag([1.7e308, 1.7e308, 1.0, 1.0, 1.0, 1.7e308])
    c[0, 1] = c[1, 0] = 1.7e308
    s = 2**-0.5
    q = np.array([[[s, s, 0.0], [-s, s, 0.0], [0.0, 0.0, 1.0]]])
    with pytest.raises(ValueError, match="the rotated stiffness is not representable"):
        global_stiffness(c, q)
    assert np.isfinite(global_stiffness(c / 1e10, q)).all()


def test_float32_unit_vector_is_accepted_to_its_precision():
    p = np.array([1.0, 2.0, 3.0], dtype=np.float32)
    p /= np.linalg.norm(p)
    assert abs(np.linalg.norm(p.astype(float)) - 1) > 1e-12  # what used to be refused
    p_unit, _ = initial_vectors(p)
    np.testing.assert_allclose(p_unit, np.array([1.0, 2.0, 3.0]) / math.sqrt(14), rtol=1e-6)
    off = np.array([1.0, 2.0, 3.0], dtype=np.float32) / np.float32(3.7)  # |p| = 1.011
    with pytest.raises(ValueError, match=r"p0 must be a unit vector \(\| \|p0\| - 1 \| <= "
                                         r"4.76837e-07\)"):
        initial_vectors(off)
    with pytest.raises(ValueError, match=r"<= 1e-12\), got \|p0\| = 1.0000001"):
        initial_vectors(np.array([1.0000001, 0.0, 0.0]))


@pytest.mark.parametrize("suffix", [".PNG", ".Svg"])
def test_image_suffix_in_any_case(tmp_path, suffix):
    import matplotlib.pyplot as plt

    from fibrepro.savefig import save_figure

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    path = tmp_path / f"a{suffix}"
    save_figure(fig, [path])
    plt.close(fig)
    assert path.stat().st_size > 1000
    with pytest.raises(ValueError, match=r"unsupported image suffix '\.jpg'"):
        save_figure(fig, [tmp_path / "a.jpg"])


def test_cli_render_accepts_upper_case_suffix_and_refuses_jpeg(tmp_path, capsys):
    assert cli_main(["render", "fig_4_7", str(tmp_path / "absent.nc"),
                     str(tmp_path / "x.PNG")]) == 2
    assert "absent.nc does not exist" in capsys.readouterr().err  # past the suffix check
    assert cli_main(["render", "fig_4_7", str(tmp_path / "absent.nc"),
                     str(tmp_path / "x.jpeg")]) == 2
    assert "unsupported image suffix" in capsys.readouterr().err
