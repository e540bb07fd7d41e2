"""Seeded runs and fitted growth rates of the rod chain against the elastica."""

from __future__ import annotations

import numpy as np
import pytest

import fibrepro.figures.fig_validation_growth as fig
from fibrepro.elastica.problem import ElasticaProblem
from fibrepro.validation import growth, mapping


def test_fit_recovers_an_exponential() -> None:
    t = np.linspace(0.0, 2.0, 41)
    rate, err = growth.fit_rate(t, 3e-6 * np.exp(-1.7 * t))
    assert rate == pytest.approx(-1.7, rel=1e-12)
    assert err < 1e-10


def test_amplitude_ignores_rigid_motion() -> None:
    _, phi = growth.seed_shape(ElasticaProblem(60.0))
    seeded = growth.seeded_directions(12, phi, 1e-6)
    assert growth.bending_amplitude(seeded[None], seeded)[0] == pytest.approx(1.0)
    # a rigid rotation and translation of the chain leave the bending amplitude alone
    tilted = seeded.copy()
    tilted[:, 1] += 1e-5
    assert growth.bending_amplitude(tilted[None], seeded)[0] == pytest.approx(1.0, rel=1e-6)


def test_seed_shape_is_even_and_not_rigid() -> None:
    sigma, phi = growth.seed_shape(ElasticaProblem(60.0))
    s = np.linspace(-0.5, 0.5, 21)
    np.testing.assert_allclose(phi(s), phi(-s), atol=1e-6)
    assert sigma.real < 0  # below the first threshold (123.5) the C mode decays


def test_corrected_chain_converges_to_the_elastica() -> None:
    # mu = 60 (below the threshold), Re = 1e-5 (inertia ~ 1e-5 relative): the linear
    # rate at Nr = 40 within 1e-3 of the continuum's, and the error falls by about 4
    # (second order) from Nr = 10 to 20
    mu = 60.0
    sigma, phi = growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))
    err = {}
    for Nr in (10, 20, 40):
        params = fig._params(Nr, mu, 1e-5, "corrected", 1e-3, 1.0, 2)
        rate = fig.linear_bending_rate(params, growth.seeded_directions(Nr, phi, 1e-6))
        err[Nr] = abs(rate - sigma.real) / abs(sigma.real)
    assert err[40] < 1e-3
    assert 3.5 < err[10] / err[20] < 4.5


def test_seeded_runs_give_the_linear_rate_in_both_variants() -> None:
    mu, Nr = 250.0, 8
    sigma, _ = growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))
    section = {"amplitude": 1e-6, "thesis_amplitude": 1e-4, "e_folds": 5.0, "max_time": 6.0,
               "frames": 41, "rtol": 1e-8, "atol": 1e-13, "Re": 1e-5, "thesis_Re": 1e-3,
               "thesis_dt": 5e-5}
    _, phi = growth.seed_shape(ElasticaProblem(mu, mapping.DRAG_RATIO))
    seeded = growth.seeded_directions(Nr, phi, 1e-6)
    for variant, Re, tol in (("corrected", 1e-5, 1e-5), ("thesis", 1e-3, 1e-2)):
        linear = fig.linear_bending_rate(fig._params(Nr, mu, Re, "corrected", 1e-3, 1.0, 2),
                                         seeded)
        rate, err = fig._fit(variant, Nr, mu, float(sigma.real), section)[:2]
        assert rate == pytest.approx(linear, rel=tol), variant
        assert err < tol


def test_lobatto_weights_are_scipys_up_to_a_common_factor() -> None:
    """The closed-form weights against scipy's own computation (its random ordering fixed):
    barycentric weights are defined up to one common factor."""
    from scipy.interpolate import BarycentricInterpolator

    x = 0.5 * np.cos(np.pi * np.arange(17) / 16)[::-1]
    computed = BarycentricInterpolator(x, np.zeros_like(x), rng=np.random.default_rng(1)).wi
    closed = growth.lobatto_weights(x.size)
    np.testing.assert_allclose(computed / computed[0], closed / closed[0], rtol=1e-12)


def test_the_seeded_shape_is_the_same_in_every_process() -> None:
    """Two fresh interpreters seed bit-identical rod directions (scipy's default weights
    differ in their last bits between processes; the artifacts must not)."""
    import subprocess
    import sys

    code = ("import hashlib, numpy as np\n"
            "from fibrepro.elastica.problem import ElasticaProblem\n"
            "from fibrepro.validation import growth, mapping\n"
            "phi = growth.seed_shape(ElasticaProblem(60.0, mapping.DRAG_RATIO))[1]\n"
            "d = growth.seeded_directions(12, phi, 1e-6)\n"
            "print(hashlib.sha256(d.tobytes()).hexdigest())\n")
    runs = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                           check=True).stdout for _ in range(3)}
    assert len(runs) == 1, runs
