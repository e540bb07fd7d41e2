"""The one entry point :func:`fibrepro.rodchain.solve`: the same frames as the paths it
chooses between, the same work counters from every integrator, clear errors."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from fibrepro.rodchain import (
    Integrator,
    RodChainParameters,
    simulate,
    simulate_ensemble,
    solve,
    solve_many,
)
from fibrepro.rodchain.frames import ode_run
from fibrepro.rodchain.integrators import integrate

P0 = np.array([0.5, 0.5, 2**-0.5])
BASE = {"Nr": 5, "N": 1, "Re": 0.1, "stiffness": 1e3, "nu": 0.3, "dt": 1e-3, "t_end": 2.0,
        "save_every": 100}


def _params(variant: str) -> RodChainParameters:
    return RodChainParameters(variant=variant, **BASE)


@pytest.mark.parametrize("variant", ["thesis", "corrected"])
def test_the_scheme_is_simulate_and_counts_one_load_evaluation_per_step(variant):
    params = _params(variant)
    ds, stats = solve(params, P0, Integrator("scheme"))
    xr.testing.assert_identical(ds, simulate(params, P0))
    # 2 flow units at dt = 1e-3: 2000 steps, each one evaluation of the loads
    assert (stats.method, stats.n_steps, stats.nfev, stats.total_rhs) == ("scheme", 2000,
                                                                         2000, 2000)
    assert (stats.n_rejected, stats.njev, stats.nlu) == (0, 0, 0)
    assert stats.wall_time > 0.0 and stats.max_unit_error < 1e-12


@pytest.mark.parametrize("method", ["radau", "dopri5"])
def test_an_ode_integrator_is_ode_run_with_integrates_counters(method):
    params = _params("corrected")
    how = Integrator(method, rtol=1e-6, atol=1e-6)
    ds, stats = solve(params, P0, how)
    reference, _ = ode_run(params, P0, method, rtol=1e-6, atol=1e-6)
    xr.testing.assert_identical(ds, reference)
    _, direct = integrate(params, P0, method, t_eval=ds["time"].values, rtol=1e-6, atol=1e-6)
    for name in ("nfev", "njev", "nlu", "n_steps", "n_rejected"):
        assert getattr(stats, name) == getattr(direct, name), name
    assert stats.n_steps > 0 and stats.n_rejected is not None


def test_rk4_takes_its_step_from_the_integrator():
    params = _params("corrected")
    _, stats = solve(params, P0, Integrator("rk4", dt=2e-3))
    assert (stats.n_steps, stats.nfev, stats.n_rejected) == (1000, 4000, 0)


def test_saved_times_and_body_vectors_are_optional():
    params = _params("corrected")
    how = Integrator("radau", rtol=1e-6, atol=1e-6)
    full, _ = solve(params, P0, how)
    t = np.array([0.0, 0.5, 2.0])
    lean, _ = solve(params, P0, how, t_save=t, body_vectors=False)
    assert "u" not in lean and np.array_equal(lean["time"].values, t)
    # the dense output at a saved time does not depend on the other saved times
    np.testing.assert_array_equal(lean["p"].values[[0, 2]], full["p"].values[[0, -1]])
    with pytest.raises(ValueError, match="t_save"):
        solve(params, P0, Integrator("scheme"), t_save=t)


def test_many_fibres_are_the_ensemble_or_one_at_a_time():
    starts = np.array([P0, [0.0, 0.6, 0.8], [1.0, 0.0, 0.0]])
    thesis = _params("thesis")
    ds, stats = solve_many(thesis, starts, Integrator("scheme"))
    xr.testing.assert_identical(ds, simulate_ensemble(thesis, starts))
    assert [s.n_steps for s in stats] == [2000] * 3
    corrected = _params("corrected")
    how = Integrator("dopri5", rtol=1e-6, atol=1e-6)
    ds, stats = solve_many(corrected, starts, how)
    for f, p in enumerate(starts):
        one, st = solve(corrected, p, how)
        np.testing.assert_array_equal(ds["p"].values[f], one["p"].values)
        assert stats[f].n_steps == st.n_steps


@pytest.mark.parametrize(("kwargs", "words"), [
    ({"method": "euler"}, "method must be one of"),
    ({"method": "radau", "rtol": 1e-6}, "atol is required"),
    ({"method": "radau", "rtol": -1.0, "atol": 1e-6}, "rtol must be a finite real number > 0"),
    ({"method": "radau", "rtol": float("nan"), "atol": 1e-6}, "rtol must be a finite real"),
    ({"method": "scheme", "rtol": 1e-6}, "rtol applies to the adaptive methods"),
    ({"method": "rk4", "atol": 1e-6}, "atol applies to the adaptive methods"),
    ({"method": "scheme", "dt": 1e-3}, "dt applies to method 'rk4' only"),
    ({"method": "rk4", "dt": True}, "dt must be a finite real number > 0"),
])
def test_a_bad_integrator_is_refused_by_name(kwargs, words):
    with pytest.raises(ValueError, match=words):
        Integrator(**kwargs)


def test_a_configured_integrator_names_its_field():
    section = {"method": "radau", "rtol": 1e-4, "atol": 1e-4}
    assert Integrator.from_config(section, "x.y") == Integrator("radau", 1e-4, 1e-4)
    assert Integrator.from_config(section, "x.y").settings() == section
    with pytest.raises(ValueError, match=r"x\.y\.atol is required"):
        Integrator.from_config({"method": "radau", "rtol": 1e-4}, "x.y")
    with pytest.raises(ValueError, match=r"x\.y: unknown key\(s\) \['order'\]"):
        Integrator.from_config({**section, "order": 5}, "x.y")
    with pytest.raises(ValueError, match=r"integrator must be a fibrepro\.rodchain\.Integrator"):
        solve(_params("corrected"), P0, {"method": "radau"})  # type: ignore[arg-type]
