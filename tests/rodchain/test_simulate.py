"""simulate / simulate_ensemble: inputs, invariants, stability guard, parameters."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fibrepro.rodchain import (
    RodChainParameters,
    RodChainUnstable,
    initial_vectors,
    save_steps,
    simulate,
    simulate_ensemble,
)

TILTED = [0.5, 0.5, 1 / math.sqrt(2)]


def small(**kw) -> RodChainParameters:
    base = dict(Nr=7, N=1, Re=0.1, stiffness=2e4, dt=1e-3, t_end=0.5, save_every=50)
    return RodChainParameters(**{**base, **kw})


# ----------------------------------------------------------------- parameters
@pytest.mark.parametrize(
    "field, value",
    [("Nr", 0), ("Nr", 2.5), ("Nr", True), ("N", 0), ("N", "3"), ("Re", 0.0), ("Re", math.nan),
     ("stiffness", -1.0), ("stiffness", math.inf), ("dt", 0.0), ("dt", -1e-3),
     ("t_end", math.inf), ("t_end", 0.0), ("save_every", 0), ("nu", 0.7), ("nu", -1.0),
     ("shear_rate", 0.0), ("variant", "wang")],
)
def test_bad_parameters_raise_value_error_naming_the_field(field, value):
    with pytest.raises(ValueError, match=field):
        small(**{field: value})


def test_bad_kappa_and_t_end_below_dt():
    with pytest.raises(ValueError, match="kappa"):
        small(kappa=((0, 1), (0, 0)))
    with pytest.raises(ValueError, match="kappa"):
        small(kappa=((0, 0, math.nan), (0, 0, 0), (0, 0, 0)))
    with pytest.raises(ValueError, match="t_end"):
        small(t_end=1e-4, dt=1e-3)


def test_derived_constants():
    prm = RodChainParameters(Nr=30, N=2, stiffness=2e5, nu=0.3, Re=0.1)
    assert prm.bending_constant == 2e5 / 16
    assert prm.torsion_constant == pytest.approx(2e5 / 2.6 / 4, rel=1e-15)
    assert prm.aspect_ratio == 60
    assert prm.angular_prefactor == pytest.approx(3 * math.pi / (8 * 0.1 * 8), rel=1e-15)
    assert prm.constraint_coefficients == pytest.approx((0.75, 0.375, 0.8 / math.pi))
    np.testing.assert_array_equal(prm.omega_inf, [0, 0.5, 0])
    assert RodChainParameters(t_end=10, dt=1e-3).n_steps == 10000
    assert RodChainParameters(t_end=0.3, dt=1e-3).n_steps == 300


def test_save_steps_patterns():
    prm = small(t_end=0.5, save_every=100)
    np.testing.assert_array_equal(save_steps(prm), [0, 100, 200, 300, 400, 500])
    np.testing.assert_array_equal(save_steps(prm, True), [0, 99, 199, 299, 399, 499])
    with pytest.raises(ValueError, match="save_every"):
        save_steps(small(save_every=1), True)


# ----------------------------------------------------------------- inputs
@pytest.mark.parametrize(
    "p0, message",
    [([0, 0, 0], "unit"), ([2, 0, 0], "unit"), ([1, 1e-5, 0], "unit"), ([1, 0], "shape"),
     ([[1, 0, 0]], "shape"), ([math.nan, 0, 1], "finite"), ("x", "p0"),
     ([1, 1, 1] / np.sqrt(3), "u0")],
)
def test_bad_p0(p0, message):
    with pytest.raises(ValueError, match=message):
        simulate(small(), p0)


def test_bad_u0_and_accepted_round_off():
    with pytest.raises(ValueError, match="perpendicular"):
        simulate(small(), [1, 0, 0], [0.6, 0.8, 0])
    with pytest.raises(ValueError, match="u0"):
        simulate(small(), [1, 0, 0], [0, 2, 0])
    p, u = initial_vectors([1 + 5e-13, 0, 0])
    assert np.linalg.norm(p) == 1.0 and np.linalg.norm(u) == pytest.approx(1, abs=1e-16)
    np.testing.assert_allclose(u, [0, 1, -1] / np.sqrt(2), atol=1e-16)  # [1,1,1] x p0


# ----------------------------------------------------------------- invariants
def test_unit_vectors_stay_unit_and_dataset_layout():
    prm = small(Nr=12, stiffness=2e3, t_end=2.0, save_every=100)
    ds = simulate(prm, TILTED)
    assert ds.p.dims == ("time", "rod", "xyz") and ds.p_end_to_end.dims == ("time", "xyz")
    assert ds.sizes == {"time": 21, "rod": 12, "xyz": 3}
    np.testing.assert_allclose(ds.time.values, np.arange(21) * 0.1, atol=1e-15)
    for name in ("p", "u", "p_end_to_end"):
        assert np.abs(np.linalg.norm(ds[name].values, axis=-1) - 1).max() < 2e-15
    assert ds.r.attrs["units"] == "fibre radius a" and ds.p.attrs["long_name"]
    # consecutive rods stay joined
    p, r = ds.p.values, ds.r.values
    np.testing.assert_allclose(r[:, :-1] + p[:, :-1], r[:, 1:] - p[:, 1:], atol=1e-12)


def test_rigid_fibre_stays_straight():
    """E/(eta gamma_dot) = 2e5, Nr = 10: joint angles stay below 1e-3 rad for 2 flow units."""
    prm = RodChainParameters(Nr=10, N=1, stiffness=2e5, dt=1e-3, t_end=2.0, save_every=100)
    ds = simulate(prm, TILTED)
    p = ds.p.values
    cos = np.einsum("tij,tij->ti", p[:, 1:], p[:, :-1])
    assert np.arccos(np.clip(cos, -1, 1)).max() < 1e-3
    assert ds.end_to_end_length.values.min() > 20 * (1 - 1e-6)
    assert not np.allclose(ds.p_end_to_end.values[-1], TILTED, atol=0.05)  # it did rotate


def test_single_rod_rotates_like_a_rigid_body():
    """Nr = 1 has no joints: the motion is the same for any stiffness."""
    a = simulate(small(Nr=1, stiffness=2e5), TILTED)
    b = simulate(small(Nr=1, stiffness=1.0), TILTED)
    np.testing.assert_array_equal(a.p.values, b.p.values)


# ----------------------------------------------------------------- stability
def test_unstable_time_step_raises_instead_of_returning_nan():
    prm = RodChainParameters(Nr=10, N=1, stiffness=2e5, dt=0.05, t_end=50.0, save_every=10)
    with pytest.raises(RodChainUnstable, match=r"dt = 0\.05") as info:
        simulate(prm, TILTED)
    error = info.value
    assert isinstance(error, RuntimeError)
    assert error.dt == 0.05 and 0 < error.time < 50.0
    assert f"t = {error.time:.6g}" in str(error) and "smaller dt" in str(error)
    with pytest.raises(RodChainUnstable, match="fibre 0"):
        simulate_ensemble(prm, [TILTED, [1, 0, 0]])


# ----------------------------------------------------------------- ensemble
def test_simulate_ensemble_equals_simulate_on_each_fibre():
    prm = small(Nr=8, stiffness=5e3, t_end=0.6, save_every=100)
    p0 = np.array([TILTED, [1, 0, 0], [0, 0.6, 0.8], [0.48, -0.6, 0.64]])
    ens = simulate_ensemble(prm, p0, listing_save_rows=True)
    assert ens.p.dims == ("fibre", "time", "rod", "xyz")
    for f, p in enumerate(p0):
        one = simulate(prm, p, listing_save_rows=True)
        for name in ("p", "u", "r", "rm", "p_end_to_end"):
            np.testing.assert_array_equal(ens[name].values[f], one[name].values, err_msg=name)
    with pytest.raises(ValueError, match="shape"):
        simulate_ensemble(prm, TILTED)
