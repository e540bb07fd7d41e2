"""The continuum reference: two discretisations, exact rigid rates, limits, thresholds."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from fibrepro.elastica import chebyshev, finite_difference, thresholds
from fibrepro.elastica.problem import (
    RIGID_RATES,
    ElasticaProblem,
    free_free_wavenumbers,
    shear_mu,
    tension,
)


def _leading(rates: np.ndarray, floor: float) -> np.ndarray:
    return rates[rates.real > floor]


@pytest.mark.parametrize(("mu", "ratio"), [(30.0, 1.0), (400.0, 0.5), (5000.0, 1.0)])
@pytest.mark.parametrize("parity", ["even", "odd"])
def test_discretisations_agree_to_four_digits(mu: float, ratio: float, parity: str) -> None:
    problem = ElasticaProblem(mu, ratio)
    cheb = chebyshev.eigenvalues(problem, parity=parity)[:5]
    fd = finite_difference.eigenvalues(problem, n=200, count=5, parity=parity)
    np.testing.assert_allclose(fd, cheb, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("mu", [5.0, 300.0, 3000.0])
def test_rigid_motions_grow_at_one_and_two(mu: float) -> None:
    # phi = 1 and phi = s solve the operator exactly (problem module docstring)
    for parity, rate in zip(("even", "odd"), RIGID_RATES, strict=True):
        for rates in (chebyshev.eigenvalues(ElasticaProblem(mu, 0.5), parity=parity),
                      finite_difference.eigenvalues_on_grid(ElasticaProblem(mu, 0.5), 64,
                                                            parity)):
            assert np.min(np.abs(rates - rate)) < 1e-6  # rounding, chebyshev docstring


def test_free_free_wavenumbers() -> None:
    k = free_free_wavenumbers(4)
    np.testing.assert_allclose(k[:2], [4.730040744862704, 7.853204624095838], rtol=1e-12)
    np.testing.assert_allclose(np.cos(k) * np.cosh(k), 1.0, rtol=1e-9)


def test_weak_flow_limit_is_the_free_free_beam() -> None:
    # mu -> 0: the flow terms are negligible, sigma -> -k_n^4 / mu (k_n: cos k cosh k = 1);
    # even modes are n = 1, 3, odd n = 2, 4
    mu = 1e-3
    k = free_free_wavenumbers(4)
    even = chebyshev.eigenvalues(ElasticaProblem(mu), parity="even")
    odd = chebyshev.eigenvalues(ElasticaProblem(mu), parity="odd")
    np.testing.assert_allclose(mu * even[1:3].real, -k[[0, 2]] ** 4, rtol=1e-4)
    np.testing.assert_allclose(mu * odd[1:3].real, -k[[1, 3]] ** 4, rtol=1e-4)


@pytest.mark.parametrize("ratio", [1.0, 0.5])
def test_below_the_first_threshold_every_bending_mode_decays(ratio: float) -> None:
    mu1, parity, k = thresholds.threshold_sequence(ratio, 1, rtol=1e-6)[0]
    assert (parity, k) == ("even", 1)
    for mu, unstable in ((0.95 * mu1, 0), (1.05 * mu1, 1)):
        rates = chebyshev.eigenvalues(ElasticaProblem(mu, ratio))
        bending = [z for z in rates if min(abs(z - r) for r in RIGID_RATES) > 1e-6]
        assert sum(z.real > 0 for z in bending) == unstable


def test_threshold_sequence_alternates_parity_and_both_methods_agree() -> None:
    seq = thresholds.threshold_sequence(1.0, 4, rtol=1e-7)
    assert [(p, k) for _, p, k in seq] == [("even", 1), ("odd", 1), ("even", 2), ("odd", 2)]
    mus = [m for m, _, _ in seq]
    assert all(a < b for a, b in itertools.pairwise(mus))
    # the finite-difference rate changes sign within 1e-4 of the Chebyshev threshold
    for mu, parity, k in seq[:2]:
        below = thresholds.bending_rate(mu * (1 - 1e-4), 1.0, parity, k, "finite_difference")
        above = thresholds.bending_rate(mu * (1 + 1e-4), 1.0, parity, k, "finite_difference")
        assert below < 0.0 < above


def test_tension_vanishes_at_the_ends_and_balances_the_axial_drag() -> None:
    s = np.linspace(-0.5, 0.5, 201)
    for r in (1.0, 0.5):
        T = tension(s, r)
        assert T[0] == pytest.approx(0.0, abs=1e-15) and T[-1] == pytest.approx(0.0, abs=1e-15)
        assert T[100] == pytest.approx(-r / 8)
        # T_s = zeta_par eps_dot s, i.e. r s in these units
        np.testing.assert_allclose(np.gradient(T, s)[1:-1], r * s[1:-1], atol=1e-12)


def test_shear_mu_uses_half_the_shear_rate() -> None:
    assert shear_mu(3.0, 2.0, 10.0, 5.0) == pytest.approx(3.0 * 1.0 * 1e4 / 5.0)


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"mu": 0.0}, "mu"), ({"mu": float("nan")}, "mu"), ({"mu": 1.0, "drag_ratio": -1.0},
                                                        "drag_ratio")])
def test_bad_problem_is_rejected(kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        ElasticaProblem(**kwargs)


def test_bad_discretisation_sizes_are_rejected() -> None:
    with pytest.raises(ValueError, match="Chebyshev intervals"):
        chebyshev.eigenvalues(ElasticaProblem(10.0), n=80)
    with pytest.raises(ValueError, match="grid intervals"):
        finite_difference.eigenvalues(ElasticaProblem(10.0), n=4)
    with pytest.raises(ValueError, match="parity"):
        chebyshev.eigenvalues(ElasticaProblem(10.0), parity="left")
