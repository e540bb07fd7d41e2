"""The single-fibre figures: shared helpers, and every module on a tiny configuration.

The module checks run each figure's compute -> render -> measure -> judge on spans of a few flow
units with every rod-chain variant the package has, so that the step the lead takes to
add a variant to ``rod_chain.variants`` is covered before it is taken.
"""

from __future__ import annotations

import copy
import json
import math
from typing import get_args

import numpy as np
import pytest

import fibrepro.figures.common as fc
import fibrepro.figures.single_fibre as sf
from fibrepro.config import validate_config
from fibrepro.figures.fig_3_6 import fold_time
from fibrepro.figures.registry import artifact, figure_module
from fibrepro.rodchain.parameters import VARIANTS

VERDICTS = set(get_args(fc.Verdict))


# ------------------------------------------------------------------ helpers
def test_crossings_and_period_of_a_cosine():
    t = np.linspace(0.0, 30.0, 3001)
    c = sf.crossing_times(t, np.cos(t))
    np.testing.assert_allclose(c, np.pi / 2 + np.pi * np.arange(c.size), atol=1e-5)
    assert sf.period(c) == pytest.approx(2 * np.pi, abs=1e-5)
    assert sf.full_periods(c)[0] == pytest.approx((c[0], c[2]))
    assert math.isnan(sf.period(c[:2]))


def test_crossings_ignore_wobbles_inside_the_hysteresis():
    t = np.linspace(0.0, 30.0, 3001)
    x = np.cos(t) + 0.03 * np.sin(40 * t)  # extra zero crossings near each true one
    raw = np.flatnonzero(np.sign(x[:-1]) != np.sign(x[1:])).size
    c = sf.crossing_times(t, x)
    assert raw > c.size
    assert sf.period(c) == pytest.approx(2 * np.pi, abs=0.05)


def test_orientation_period_of_a_jeffery_orbit():
    """Jeffery's exact orbit at lambda = 0.99 (ae = sqrt(199)) has the period of Eq. 2.10."""
    t = np.linspace(0.0, 300.0, 30001)
    p = sf.jeffery([0.5, 0.5, 0.5**0.5], t, 0.99)
    T, estimates = sf.orientation_period(t, p)
    assert T == pytest.approx(2 * np.pi * (199**0.5 + 199**-0.5), rel=1e-5)
    assert estimates.size >= 4


def test_steps_per_save():
    assert sf.steps_per_save(0.1, 1e-3) == 100
    assert sf.steps_per_save(0.05, 1e-3) == 50
    with pytest.raises(ValueError, match="whole number"):
        sf.steps_per_save(0.1005, 1e-3)


def test_fold_time_is_the_first_minimum_below_half_length():
    t = np.linspace(0.0, 10.0, 101)
    L = 60 - 40 * np.exp(-((t - 3.0) ** 2)) - 45 * np.exp(-((t - 7.0) ** 2))
    assert fold_time(t, L, 60.0) == pytest.approx(3.0, abs=0.1)
    assert math.isnan(fold_time(t, np.full_like(t, 60.0), 60.0))


def test_jeffery_references_of_the_thesis_fibres():
    refs = sf.reference_attrs(10, 10)
    assert refs["period_chain"] == pytest.approx(89.08, abs=0.01)
    assert refs["period_eq_2_8"] == pytest.approx(52.11, abs=0.01)
    assert refs["lambda_chain"] == pytest.approx(0.99)


# ------------------------------------------------------------------ every module, tiny
def _tiny(thesis_config: dict) -> dict:
    """The thesis configuration with spans of a few flow units and every variant."""
    c = copy.deepcopy(thesis_config)
    c["rod_chain"]["variants"] = list(VARIANTS)
    c["fig_3_1"].update(alpha_deg=[30.0, 60.0], t_end=4.0)
    c["fig_3_2"]["panel_a"]["t_end"] = 4.0
    c["fig_3_2"]["panel_b"]["t_end"] = 4.0
    c["fig_3_3"].update(t_end=4.0, times=[0.0, 2.0])
    c["fig_3_4"].update(beads=[1, 3], t_end=3.0)
    c["fig_3_6"].update(t_end=4.0, frames=3, frame_interval=0.5, lead_time=0.5)
    c["fig_4_3"].update(t_end=4.0)
    validate_config(c)
    return c


@pytest.fixture(scope="module")
def tiny_artifacts():
    from fibrepro.config import load_config
    from tests.conftest import ROOT

    config = _tiny(load_config(ROOT / "config" / "config.yaml"))
    names = ("fig_3_1", "fig_3_2", "fig_3_3", "fig_3_4", "fig_3_6", "fig_4_3")
    return config, {name: artifact(name, config) for name in names}


@pytest.mark.parametrize("name", ["fig_3_1", "fig_3_2", "fig_3_3", "fig_3_4", "fig_3_6",
                                  "fig_4_3", "fig_4_4"])
def test_module_computes_renders_and_measures(tiny_artifacts, tmp_path, name):
    _, artifacts = tiny_artifacts
    module = figure_module(name)
    ds = (artifact(name, {}, runs=artifacts["fig_4_3"]) if name == "fig_4_4"
          else artifacts[name])
    assert ds.attrs["title"].startswith("Thesis Fig.")
    assert list(ds["variant"].values) == list(VARIANTS)
    for var in ds.variables.values():
        assert var.attrs["units"] and var.attrs["long_name"], var.name
    paths = [str(tmp_path / f"{name}.png"), str(tmp_path / f"{name}.svg")]
    module.render(ds, paths)
    assert all((tmp_path / f"{name}.{ext}").stat().st_size > 1000 for ext in ("png", "svg"))
    integrators = json.loads(ds.attrs["numerical_settings"])["integrators"]
    assert set(integrators) == set(VARIANTS)
    assert integrators["thesis"]["method"] == "scheme"
    found = fc.findings(module, ds)
    assert found and all(f.verdict in VERDICTS for f in found)
    assert all(f.claim and f.criterion and f.converged in ("yes", "no", "n/a")
               for f in found)
    assert {f.variant for f in found} - {"-"} == set(VARIANTS)  # every variant is judged


def test_frame_ticks_are_round_values_inside_the_frame():
    # the largest 1, 2 or 5 times a power of ten at most 0.7 half: between 0.28 and 0.7
    assert sf.frame_ticks(30.0) == [-20.0, 0.0, 20.0]
    assert sf.frame_ticks(5.0) == [-2.0, 0.0, 2.0]
    assert sf.frame_ticks(1.0) == pytest.approx([-0.5, 0.0, 0.5])
    for half in np.geomspace(0.3, 3000.0, 41):
        step = sf.frame_ticks(float(half))[2]
        assert 0.28 * half <= step <= 0.7 * half


@pytest.mark.parametrize("name", ["fig_3_3", "fig_3_6"])
def test_every_3d_frame_names_its_axes_and_shows_its_scale(tiny_artifacts, tmp_path,
                                                          monkeypatch, name):
    """Each drawn 3-D frame: the flow, vorticity and gradient axes named in fibre radii,
    a cube one contour length wide, and tick values that are the tick positions."""
    import fibrepro.figures.style as st

    _, artifacts = tiny_artifacts
    ds = artifacts[name]
    drawn = []
    monkeypatch.setattr(st, "save", lambda fig, paths: drawn.append(fig))
    figure_module(name).render(ds, [str(tmp_path / f"{name}.png")])
    frames = [ax for ax in drawn[0].axes if ax.name == "3d" and ax.lines]
    n_frames = ds.sizes["snapshot" if name == "fig_3_3" else "frame"]
    assert len(frames) == n_frames * ds.sizes["variant"]
    half = 0.5 * ds.attrs["contour_length"]
    for ax in frames:
        for axis, symbol, direction, limits in zip(
                (ax.xaxis, ax.yaxis, ax.zaxis), ("x_1", "x_2", "x_3"),
                ("flow", "vort", "grad"), (ax.get_xlim(), ax.get_ylim(), ax.get_zlim()),
                strict=True):
            assert f"${symbol}/a$" in axis.get_label_text()
            assert direction in axis.get_label_text()
            assert limits == pytest.approx((-half, half))
            shown = [float(t.get_text().replace("\u2212", "-")) for t in axis.get_ticklabels()]
            assert shown == pytest.approx(list(axis.get_ticklocs()))
            assert max(shown) > 0.25 * half and min(shown) < -0.25 * half
    import matplotlib.pyplot as plt

    plt.close(drawn[0])


def test_fig_4_4_is_derived_not_simulated(tiny_artifacts):
    """Fig. 4.4's artifact is Fig. 4.3's waviness, with the same runs and provenance."""
    _, artifacts = tiny_artifacts
    runs = artifacts["fig_4_3"]
    ds = figure_module("fig_4_4").derive(runs)
    np.testing.assert_array_equal(ds["A_over_L"].values, runs["A_over_L"].values)
    assert ds.attrs["config_sha256"] == runs.attrs["config_sha256"]
    assert "p_end_to_end" not in ds
