"""The stability map's machinery: the ladder, the walk, run outcomes, and an independent
check of a stability limit from the linearised equations."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from fibrepro.config import load_config
from fibrepro.numerics.stability import (
    ORIENTATIONS,
    Fibre,
    Run,
    cell_record,
    largest_stable_step,
    map_integrator,
    run_once,
    step_ladder,
)
from fibrepro.numerics.stability_map import long_recheck, map_block
from fibrepro.numerics.stability_tables import summary_markdown
from fibrepro.rodchain import RodChainParameters, RodChainUnstable, ode, simulate
from fibrepro.rodchain.integrators import integrate

#: the map's settings of the default configuration
MAP = load_config("config/config.yaml")["numerics"]["stability_map"]
#: the labels of its fixed-step integrators, each resolved
FIXED_STEP = {label: map_integrator(MAP, label) for label in MAP["methods"]
              if MAP["integrators"][label]["integrator"]["method"] in ("scheme", "rk4")}


def test_ladder_is_1_2_5_and_bounded():
    assert step_ladder(0.5, 1e-3) == [0.5, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001]
    assert step_ladder(0.3, 0.1) == [0.2, 0.1]
    with pytest.raises(ValueError, match="smallest_step <= largest_step"):
        step_ladder(1e-3, 1e-2)


def _fake(status_by_step):
    def run(dt):
        return Run("fake", status_by_step(dt), dt, math.nan, 1, 1, 0.0, 0.0, 0.0, 1.0)
    return run


def test_walk_stops_at_the_first_stable_rung():
    ladder = step_ladder(0.5, 1e-4)
    stable, tried = largest_stable_step(_fake(lambda dt: "stable" if dt <= 0.01 else
                                              "unstable"), ladder, lambda dt: 1.0, 10.0)
    assert stable.step == 0.01 and [r.step for r in tried] == [0.5, 0.2, 0.1, 0.05, 0.02, 0.01]
    row = cell_record(stable, tried)
    assert row["status"] == "stable" and row["smallest_unstable_step"] == 0.02
    assert row["rungs_tried"] == 6 and row["wall_s"] == 6.0


def test_walk_reports_an_upper_bound_when_a_rung_costs_too_much():
    ladder = step_ladder(0.5, 1e-4)
    stable, tried = largest_stable_step(_fake(lambda dt: "unstable"), ladder,
                                        lambda dt: 1.0 / dt, 30.0)  # 0.02 costs 50
    assert stable is None and tried[-1].status == "budget" and tried[-1].step == 0.02
    row = cell_record(stable, tried)
    assert row["status"] == "budget" and row["budget_step"] == 0.02 and math.isnan(row["step"])


def test_a_step_far_too_large_is_unstable_not_nan():
    fibre = Fibre(Nr=10, stiffness=1e6, orientation="oblique")
    assert sorted(FIXED_STEP) == ["rk4", "scheme-corrected", "scheme-thesis"]
    for method, chosen in FIXED_STEP.items():
        run = run_once(fibre, chosen, 5.0, dt=0.2)
        assert run.status == "unstable", method
        assert 0.0 < run.t_reached <= 5.0


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="orientation must be one of"):
        Fibre(Nr=4, stiffness=1e3, orientation="up")
    with pytest.raises(ValueError, match="'euler' is not one of the configured integrators"):
        map_integrator(MAP, "euler")
    bad = {**MAP, "integrators": {"x": {"variant": "corrected",
                                        "integrator": {"method": "euler"}}}}
    with pytest.raises(ValueError, match=r"integrators\.x\.integrator\.method must be one"):
        map_integrator(bad, "x")
    odd = {**MAP, "integrators": {"x": {"variant": "thesis", "integrator": {"method": "rk4"}}}}
    with pytest.raises(ValueError, match="the thesis variant has no ODE form"):
        map_integrator(odd, "x")
    fibre = Fibre(Nr=4, stiffness=1e3, orientation="flow")
    with pytest.raises(ValueError, match="give dt"):
        run_once(fibre, FIXED_STEP["rk4"], 1.0)
    with pytest.raises(ValueError, match="give dt"):
        run_once(fibre, map_integrator(MAP, "radau"), 1.0, dt=1e-3)


@settings(max_examples=20, deadline=None)
@given(stiffness=st.floats(1e2, 1e7), Nr=st.integers(2, 12),
       orientation=st.sampled_from(sorted(ORIENTATIONS)),
       method=st.sampled_from(sorted(FIXED_STEP)), dt=st.sampled_from(step_ladder(0.5, 5e-4)))
def test_every_run_is_stable_with_its_invariants_or_stops(stiffness, Nr, orientation, method,
                                                          dt):
    """No silent NaN anywhere: run_once raises SilentNaN if a state is not finite."""
    fibre = Fibre(Nr=Nr, stiffness=stiffness, orientation=orientation)
    run = run_once(fibre, FIXED_STEP[method], 2.0, dt=dt)
    assert run.status in ("stable", "unstable")
    if run.status == "stable":
        assert run.t_reached == pytest.approx(2.0)
        assert run.unit_error < 1e-9 and run.joint_gap < 1e-8
        if method != "scheme-thesis":
            # the centre starts where the flow is at rest; the listing's centre update
            # runs away once the fibre bends, whatever dt (errata, Eq. 2.81; at Nr = 2,
            # E = 100, oblique: 1.3e-4 at dt = 0.05, 3.6e-4 at 1e-3)
            assert run.centre_drift < 1e-8


def _rk4_limit(eigenvalues: np.ndarray) -> float:
    """Largest h with |R(h lambda)| <= 1 for every eigenvalue (R: RK4's stability function)."""
    def grows(h: float) -> bool:
        z = h * eigenvalues
        return bool(np.max(np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)) > 1 + 1e-9)
    hs = np.geomspace(1e-6, 1.0, 3000)
    return float(hs[np.argmax([grows(h) for h in hs])])


@pytest.mark.parametrize(("stiffness", "Nr"), [(1e7, 10), (1e5, 10)])
def test_rk4_limit_matches_linear_stability(stiffness, Nr):
    """Independent of the map: about the steady state of a fibre along the vorticity (it
    spins about its axis), RK4 is stable where |R(h lambda)| <= 1 for every eigenvalue of
    the Jacobian. A perturbed steady state must stay bounded at 0.8 h* and blow up (with
    RodChainUnstable, not a NaN) at 1.25 h*."""
    params = RodChainParameters(Nr=Nr, stiffness=stiffness, variant="corrected")
    Y, _ = integrate(params, [0.0, 1.0, 0.0], "radau", t_eval=[0.0, 50.0], rtol=1e-10,
                     atol=1e-12)
    y = Y[-1].copy()
    kappa, omega_inf = params.kappa_hat, params.omega_inf
    c, ws, n = ode.ode_constants(params), ode.workspace(Nr), y.size
    f0 = np.empty(n)
    ode.rhs(y, kappa, omega_inf, c, ws, f0)
    assert np.max(np.abs(f0)) < 1e-12  # a steady state
    J = np.empty((n, n))
    ode.jacobian(y, f0, kappa, omega_inf, c, ws, J, np.empty(n), np.empty(n))
    h_star = _rk4_limit(np.linalg.eigvals(J))
    layout = ode.Layout(Nr)
    parts = layout.unpack(y)
    rng = np.random.default_rng(7)
    p = parts["p"] + 1e-6 * rng.standard_normal(parts["p"].shape)
    p /= np.linalg.norm(p, axis=-1, keepdims=True)
    y_perturbed = layout.pack(p, parts["omega"], parts["theta"], parts["x_cm"], parts["v_cm"])
    integrate(params, None, "rk4", dt=0.8 * h_star, t_eval=[0.0, 20.0], y0=y_perturbed)
    with pytest.raises(RodChainUnstable):
        integrate(params, None, "rk4", dt=1.25 * h_star, t_eval=[0.0, 20.0], y0=y_perturbed)


def test_map_block_and_tables_on_the_ci_grid():
    config = load_config("config/config.yaml", "config/ci.yaml")
    settings_, rod_chain = config["numerics"]["stability_map"], config["rod_chain"]
    settings_ = {**settings_, "stiffness": [1e4], "Nr": [4], "orientations": ["flow"],
                 "long_Nr": 4, "t_end": 20.0, "long_t_end": 40.0}
    block = map_block(settings_, rod_chain, "scheme-corrected", 4)
    assert block.sizes == {"integrator": 1, "Nr": 1, "stiffness": 1, "orientation": 1}
    assert str(block["status"].values.item()) == "stable"
    step = float(block["step"].values.item())
    assert float(block["smallest_unstable_step"].values.item()) > step
    # the found step is stable and the next rung up is not (both rerun here)
    fibre = Fibre(Nr=4, stiffness=1e4, orientation="flow")
    scheme = map_integrator(settings_, "scheme-corrected")
    assert run_once(fibre, scheme, 20.0, dt=step).status == "stable"
    up = float(block["smallest_unstable_step"].values.item())
    assert run_once(fibre, scheme, 20.0, dt=up).status == "unstable"
    long = long_recheck(settings_, rod_chain, "scheme-corrected", block)
    assert float(long["step"].values.item()) <= step
    text = summary_markdown(block, long)
    assert "| scheme-corrected | 4 |" in text and "none returned a NaN" in text
    assert "numerical_settings" in block.attrs and "config_sha256" in block.attrs


def test_listing_twist_blows_up_a_long_stiff_fibre_at_any_step():
    """The book's finding on the map's thesis-variant holes (Nr = 100, E = 1e5): the
    listing's equations blow up when the fibre starts to buckle, at the same flow time for
    steps a factor of two apart (so not a step-size instability), and the twist fix alone
    removes it."""
    times = []
    for dt in (1e-3, 5e-4):
        params = RodChainParameters(Nr=100, stiffness=1e5, dt=dt, t_end=120.0,
                                    save_every=round(120.0 / dt), variant="thesis")
        with pytest.raises(RodChainUnstable) as error:
            simulate(params, [1.0, 0.0, 0.0])
        times.append(error.value.time)
    assert 90.0 < times[0] < 120.0 and abs(times[0] - times[1]) < 2.0
    params = RodChainParameters(Nr=100, stiffness=1e5, dt=1e-3, t_end=120.0, save_every=120000,
                                variant="thesis")
    assert np.all(np.isfinite(simulate(params, [1.0, 0.0, 0.0], fixes={"twist"})["p"].values))


def test_merged_blocks_read_from_disk_keep_every_name(tmp_path):
    """Blocks written and read back carry a string width each; the merge must not cut the
    longer names ("scheme-corrected") or statuses ("unstable") to the first block's."""
    from fibrepro.artifacts import read_dataset, write_dataset
    from fibrepro.numerics.stability_map import merge_blocks

    config = load_config("config/config.yaml", "config/ci.yaml")
    settings_ = {**config["numerics"]["stability_map"], "stiffness": [1e3], "Nr": [3],
                 "orientations": ["flow"], "t_end": 2.0, "largest_step": 0.5}
    paths = []
    for method in ("radau", "scheme-corrected"):
        block = map_block(settings_, config["rod_chain"], method, 3)
        paths.append(write_dataset(block, tmp_path / f"{method}.nc"))
    merged = merge_blocks([read_dataset(p) for p in paths], settings_, config["rod_chain"])
    again = read_dataset(write_dataset(merged, tmp_path / "merged.nc"))
    assert list(again["integrator"].values) == ["radau", "scheme-corrected"]
    assert set(again["status"].values.ravel()) <= {"stable", "unstable", "budget"}
