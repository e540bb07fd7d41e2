"""Critical buckle aspect ratio, thesis Sec. 3.2, Eq. 3.1 (Forgacs & Mason)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from fibrepro.buckling import (
    MIN_STIFFNESS_RATIO,
    PEAK_ASPECT_RATIO,
    buckling_rhs,
    critical_aspect_ratio,
    critical_stiffness,
)


def test_thesis_value_for_2e5():
    """Sec. 3.2 / Figs. 3.1-3.2a: E/(eta gamma_dot) = 2e5 gives rc = 21.13."""
    rc = critical_aspect_ratio(2e5)
    assert round(rc, 2) == 21.13
    assert buckling_rhs(rc) == pytest.approx(1 / 2e5, rel=1e-12)


def test_thesis_value_for_2e3_is_not_reproduced():
    """Figs. 3.2b, 3.5 print rc = 4.75 for 2e3; Eq. 3.1 gives 4.713 (4.71 to the printed digits).

    The printed 4.75 would need E/(eta gamma_dot) ~ 2031. Recorded on the errata page.
    """
    rc = critical_aspect_ratio(2e3)
    assert round(rc, 2) == 4.71
    assert rc == pytest.approx(4.7134, abs=1e-4)
    assert critical_stiffness(4.75) == pytest.approx(2031.0, abs=0.5)


def test_peak_and_threshold_found_numerically():
    res = minimize_scalar(lambda r: -buckling_rhs(r), bounds=(2.0, 10.0), method="bounded",
                          options={"xatol": 1e-10})
    peak, top = res.x, -res.fun
    assert peak == pytest.approx(3.7, abs=0.01)
    assert top == pytest.approx(6.7e-4, abs=0.01e-4)
    assert peak == pytest.approx(PEAK_ASPECT_RATIO, rel=1e-6)
    assert 1 / top == pytest.approx(MIN_STIFFNESS_RATIO, rel=1e-10)
    # the right-hand side is negative below exp(1.75)/2 and vanishes at infinity
    assert buckling_rhs(math.exp(1.75) / 2 * 0.99) < 0 < buckling_rhs(math.exp(1.75) / 2 * 1.01)
    assert critical_aspect_ratio(MIN_STIFFNESS_RATIO) == pytest.approx(PEAK_ASPECT_RATIO)


stiffness = st.floats(MIN_STIFFNESS_RATIO * 1.001, 1e12)


@given(stiffness)
def test_round_trip(x):
    rc = critical_aspect_ratio(x)
    assert rc >= PEAK_ASPECT_RATIO
    assert critical_stiffness(rc) == pytest.approx(x, rel=1e-9)


@given(st.floats(PEAK_ASPECT_RATIO * 1.001, 1e3))
def test_inverse_round_trip(rc):
    assert critical_aspect_ratio(critical_stiffness(rc)) == pytest.approx(rc, rel=1e-10)


def test_rc_increases_with_stiffness():
    x = np.geomspace(MIN_STIFFNESS_RATIO * 1.0001, 1e10, 200)
    rc = critical_aspect_ratio(x)
    assert rc.shape == x.shape
    assert np.all(np.diff(rc) > 0)


@pytest.mark.parametrize("bad", [0.0, -1.0, np.nan, np.inf, -np.inf, 1e3, 1490.0])
def test_bad_stiffness_rejected(bad):
    with pytest.raises(ValueError, match=r"E_over_eta_gamma.*1490\.48"):
        critical_aspect_ratio(bad)


@pytest.mark.parametrize("bad", [0.0, -2.0, np.nan, np.inf])
def test_bad_rhs_argument_rejected(bad):
    with pytest.raises(ValueError, match="rc"):
        buckling_rhs(bad)


@pytest.mark.parametrize("bad", [3.0, 0.0, -1.0, np.nan, np.inf])
def test_bad_critical_stiffness_argument_rejected(bad):
    with pytest.raises(ValueError, match="rc"):
        critical_stiffness(bad)
