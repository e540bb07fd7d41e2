"""The chain's own buckling threshold by root-finding (fibrepro.validation.threshold)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.elastica.thresholds import threshold as continuum_threshold
from fibrepro.figures.fig_validation_growth import _linear_rate
from fibrepro.validation import threshold


def test_zero_crossing_finds_a_known_root() -> None:
    calls = []

    def rate(mu: float) -> float:
        calls.append(mu)
        return math.log(mu / 123.0) * (1.0 + mu / 500.0)

    assert threshold.zero_crossing(rate, (60.0, 250.0), 1e-12) == pytest.approx(123.0,
                                                                                 rel=1e-11)
    assert all(60.0 * (1 - 1e-12) <= m <= 250.0 * (1 + 1e-12) for m in calls)


@pytest.mark.parametrize(("bracket", "words"), [
    ((250.0, 60.0), "0 < low < high"), ((0.0, 60.0), "0 < low < high"),
    ((60.0,), "two numbers"), (("a", 60.0), "two numbers"),
    ((60.0, float("inf")), "0 < low < high")])
def test_bad_brackets_are_named(bracket, words) -> None:
    with pytest.raises(ValueError, match="threshold_bracket") as err:
        threshold.zero_crossing(lambda mu: mu - 100.0, bracket)
    assert words in str(err.value)


def test_a_rate_that_does_not_change_sign_is_refused() -> None:
    with pytest.raises(ValueError, match=r"does not change sign .* rates 40 and 150"):
        threshold.zero_crossing(lambda mu: mu - 20.0, (60.0, 170.0))
    with pytest.raises(ValueError, match="not finite at mu"):
        threshold.zero_crossing(lambda mu: float("nan") if 70 < mu < 160 else mu - 100.0,
                                (60.0, 170.0))


def test_corrected_threshold_converges_to_the_continuum_at_second_order() -> None:
    """The corrected chain's zero of its linear bending rate (Jacobian eigenvalue, Re
    1e-5) at Nr = 8, 16, 32 against the elastica's first threshold, computed by the
    independent continuum code: the distance falls at about second order in 1/Nr (the
    rods' missing strain torque is an O(1/Nr^2) error, fibrepro.validation.mapping) and is
    below 1e-3 at Nr = 32."""
    mu1 = continuum_threshold(1.0, "even", 1)
    assert mu1 == pytest.approx(123.50, abs=5e-3)
    rods = np.array([8, 16, 32])
    found = np.array([threshold.zero_crossing(lambda mu, n=int(n): _linear_rate(n, mu, 1e-5),
                                              (60.0, 250.0), 1e-10) for n in rods])
    error = found / mu1 - 1.0
    assert np.all(error > 0.0)  # the chain is stiffer against buckling than the elastica
    order = np.log(error[:-1] / error[1:]) / np.log(2.0)
    assert np.all((order > 1.7) & (order < 2.3)), order
    assert error[-1] < 1e-3
