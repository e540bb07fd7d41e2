"""The single-fibre figures' integrators: the corrected variant on Radau meets its target.

The target (``rod_chain.corrected_integrator`` in config/config.yaml): an error of at most
``TARGET = 1e-4`` in the end-to-end vector over the contour length, ``R/L = mean_i p_i``
(:func:`fibrepro.rodchain.ode.end_to_end_ratio`; the largest Euclidean norm of the
difference over the saved frames of the figure's window). Checked here on figure cases
cheap enough for a test, at the shipped configuration:

* against Radau at ``rtol = atol = 1e-10`` (which agrees with 1e-11 to 2e-10 on every
  figure case): Figs. 3.1 (every start), 3.2 (a) and 3.6; measured 4e-7 to 2.5e-6;
* against the explicit scheme (corrected variant) as ``dt -> 0`` on Fig. 3.1's start at
  75 degrees: the scheme is first order (error 4.8e-4 at dt = 5e-4, 2.4e-4 at 2.5e-4), and
  the Richardson extrapolation ``2 R(dt/2) - R(dt)`` of the two meets Radau to 2.1e-6,
  Radau's own error there (2.2e-6 against 1e-10). So Radau converges to the scheme's
  limit, from the same initial condition.

The figures whose windows are too long for a test (Figs. 3.2 (b), 4.3 and the period
figure, up to 800 flow units) were measured the same way, largest error 3.8e-5 (Fig. 4.3
at 2e5); the pages of the book give each figure's number.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

import fibrepro.figures.single_fibre as sf
from fibrepro.figures.fig_3_1 import initial_directions
from fibrepro.rodchain import Integrator, simulate
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.ode import Layout, end_to_end_ratio

#: the error target of the figures' corrected variant in R/L
TARGET = 1.0e-4
#: tolerances of the reference solution
TIGHT = 1.0e-10


def _reference(config, p0, **kwargs):
    params = sf.parameters(config, **kwargs)
    t = np.arange(0, params.n_steps + 1, params.save_every) * params.dt
    Y, _ = integrate(params, sf.unit(p0), "radau", t_eval=t, rtol=TIGHT, atol=TIGHT)
    return t, end_to_end_ratio(Layout(params.Nr).unpack(Y)["p"])


def _error(ds, ref):
    return float(np.linalg.norm(ds["p"].values.mean(axis=-2) - ref, axis=-1).max())


def test_the_shipped_configuration_runs_the_corrected_variant_on_radau(thesis_config):
    assert sf.integrator(thesis_config, "thesis") == Integrator("scheme")
    how = sf.integrator(thesis_config, "corrected")
    assert how.method == "radau" and how.rtol <= 1e-6 and how.atol <= 1e-6


@pytest.mark.parametrize("case", ["fig_3_1", "fig_3_2a", "fig_3_6"])
def test_radau_meets_the_target_against_a_tight_tolerance(thesis_config, case):
    """Measured (largest over the window): Fig. 3.1 4e-7 to 2.2e-6 (75 degrees), Fig. 3.2 (a)
    2.5e-6, Fig. 3.6 4.9e-7."""
    c = thesis_config
    if case == "fig_3_1":
        s = c["fig_3_1"]
        runs = [(p, {"Nr": s["Nr"], "stiffness": s["stiffness"], "t_end": s["t_end"],
                     "save_interval": s["save_interval"]})
                for p in initial_directions(s["alpha_deg"])]
    elif case == "fig_3_2a":
        s = c["fig_3_2"]
        runs = [(s["p0"], {"Nr": s["panel_a"]["Nr"], "stiffness": s["panel_a"]["stiffness"],
                           "t_end": s["panel_a"]["t_end"], "save_interval": s["save_interval"]})]
    else:
        s = c["fig_3_6"]
        runs = [(s["p0"], {"Nr": s["Nr"], "stiffness": s["stiffness"], "t_end": s["t_end"],
                           "save_interval": s["save_interval"]})]
    for p0, kw in runs:
        ds = sf.run(c, p0, variant="corrected", **kw)
        t, ref = _reference(c, p0, variant="corrected", **kw)
        np.testing.assert_array_equal(ds["time"].values, t)
        assert _error(ds, ref) <= TARGET / 10, (case, p0)


def test_radau_is_the_limit_of_the_explicit_scheme(thesis_config):
    """Fig. 3.1 at 75 degrees: the scheme's error halves with dt, and its Richardson
    extrapolation meets the Radau run to its own error (measured 2.1e-6)."""
    s = thesis_config["fig_3_1"]
    p0 = initial_directions([75.0])[0]
    kw = {"Nr": s["Nr"], "stiffness": s["stiffness"], "t_end": s["t_end"],
          "save_interval": s["save_interval"], "variant": "corrected"}
    radau = sf.run(thesis_config, p0, **kw)["p"].values.mean(axis=-2)
    scheme = {}
    for dt in (5e-4, 2.5e-4):
        c = copy.deepcopy(thesis_config)
        c["rod_chain"]["dt"] = dt
        c["rod_chain"]["corrected_integrator"] = {"method": "scheme"}
        scheme[dt] = sf.run(c, p0, **kw)["p"].values.mean(axis=-2)
    coarse, fine = (float(np.linalg.norm(scheme[dt] - radau, axis=-1).max())
                    for dt in (5e-4, 2.5e-4))
    assert coarse == pytest.approx(2 * fine, rel=0.05)  # first order, measured 2.0
    richardson = 2 * scheme[2.5e-4] - scheme[5e-4]
    assert float(np.linalg.norm(richardson - radau, axis=-1).max()) < 1e-5


def test_the_scheme_stays_selectable_and_the_thesis_variant_never_leaves_it(thesis_config):
    s = thesis_config["fig_3_2"]
    kw = {"Nr": 5, "stiffness": 2e3, "t_end": 3.0, "save_interval": s["save_interval"]}
    scheme = copy.deepcopy(thesis_config)
    scheme["rod_chain"]["corrected_integrator"] = {"method": "scheme"}
    for variant in ("thesis", "corrected"):
        direct = simulate(sf.parameters(thesis_config, variant=variant, **kw),
                          sf.unit(s["p0"]))["p"].values
        np.testing.assert_array_equal(sf.run(scheme, s["p0"], variant=variant, **kw)["p"]
                                      .values, direct)
        if variant == "thesis":  # whatever the corrected variant's integrator
            np.testing.assert_array_equal(
                sf.run(thesis_config, s["p0"], variant=variant, **kw)["p"].values, direct)
    bad = copy.deepcopy(thesis_config)
    bad["rod_chain"]["corrected_integrator"] = {"method": "rk45"}
    with pytest.raises(ValueError, match=r"corrected_integrator\.method"):
        sf.integrator(bad, "corrected")
    del bad["rod_chain"]["corrected_integrator"]
    with pytest.raises(ValueError, match="corrected_integrator is missing"):
        sf.integrator(bad, "corrected")


def test_artifacts_record_each_variants_integrator(thesis_config):
    settings = sf.numerical_settings(thesis_config)["integrators"]
    assert settings["thesis"]["method"] == "scheme" and settings["thesis"]["dt"] == 1e-3
    chosen = thesis_config["rod_chain"]["corrected_integrator"]
    assert settings["corrected"]["method"] == chosen["method"]
    assert settings["corrected"]["rtol"] == chosen["rtol"]
    assert settings["corrected"]["atol"] == chosen["atol"]
