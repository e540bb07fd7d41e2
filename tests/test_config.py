"""The configuration is validated before any computation, with errors naming the field."""

from __future__ import annotations

import copy
import math

import pytest

from fibrepro.config import ConfigError, deep_merge, load_config, validate_config


def test_shipped_configs_are_valid(thesis_config, ci_config):
    validate_config(thesis_config)
    validate_config(ci_config)


def test_ci_profile_only_overrides_grids(thesis_config, ci_config):
    assert ci_config["materials"] == thesis_config["materials"]
    assert ci_config["rod_chain"] == thesis_config["rod_chain"]
    for name in ("fig_3_1", "fig_3_2", "fig_3_3", "fig_3_4", "fig_3_6"):
        assert ci_config[name] == thesis_config[name]
    assert ci_config["fig_4_3"]["t_end"] < thesis_config["fig_4_3"]["t_end"]
    assert ci_config["fig_4_8"]["aspect_ratio"] == thesis_config["fig_4_8"]["aspect_ratio"]
    assert ci_config["fig_4_7"]["aspect_ratio"]["num"] < thesis_config["fig_4_7"][
        "aspect_ratio"]["num"]


def _set(config: dict, path: str, value) -> dict:
    out = copy.deepcopy(config)
    *parents, leaf = path.split(".")
    node = out
    for key in parents:
        node = node[int(key)] if isinstance(node, list) else node[key]
    if value is _DELETE:
        del node[leaf]
    elif isinstance(node, list):
        node[int(leaf)] = value
    else:
        node[leaf] = value
    return out


_DELETE = object()

# (field, bad value, words the message must contain besides the field path)
BAD = [
    ("fig_validation_growth.fit_Nr", [30], "not in fig_validation_growth.Nr"),
    ("fig_validation_growth.Nr", [20, 10], "ascending"),
    ("fig_validation_growth.threshold_bracket", [250.0, 60.0], "low < high"),
    ("fig_validation_growth.threshold_bracket", [60.0], "too short"),
    ("fig_validation_growth.held_ar", 30, "not a multiple of held_Nr"),
    ("fig_validation_growth.held_atol", 0.0, "minimum"),
    ("fig_validation_drag.rigid_Nr", [5, 2], "ascending"),
    ("fig_validation_drag.growth_Nr", [40, 20], "ascending"),
    ("fig_validation_drag.period_figure", ["a"], "one entry per period_stiffness"),
    ("fig_validation_drag.period_p0.0", [0.0, 0.0, 0.0], "must be non-zero"),
    ("fig_validation_drag.save_interval", 0.0015, "whole number"),
    ("fig_validation_drag.periods", 0.5, "minimum"),
    ("fig_validation_growth.Re", 0.0, "minimum"),
    ("fig_validation_shear.aspect_ratios", [10, 25], "not a multiple of Nr"),
    ("fig_validation_shear.bracket", [2.0, 0.5], "low < high"),
    ("fig_validation_shear.start_angle_deg", -60.0, "-45"),
    ("fig_validation_shear.growth_factor", 1.0, "1"),
    ("fig_validation_orbits.aspect_ratios", [15], "not a multiple of Nr"),
    ("fig_validation_shear.drag_laws", ["cylinder"], "is not one of"),
    ("fig_validation_orbits.drag_laws", [], "should be non-empty"),
    ("fig_validation_orbits.stiffness.stop", 0.01, "smaller than stop"),
    ("fig_validation_continuum.drag_ratios", [0.0], "0"),
    ("fig_validation_continuum.mu.stop", 5.0, "smaller than stop"),
    ("materials.Vf", 0.0, "> 0"),
    ("materials.Vf", 1.0, "< 1"),
    ("materials.Vf", -0.2, "> 0"),
    ("materials.Vf", "0.03", "not of type 'number'"),
    ("materials.Vf", math.nan, "not a finite number"),
    ("materials.nu_m", 0.5, "< 0.5"),
    ("materials.nu_m", -1.0, "> -1"),
    ("materials.nu_f", 0.7, "< 0.5"),
    ("materials.nu_f", True, "not of type 'number'"),
    ("materials.Em", 0.0, "> 0"),
    ("materials.Em", -3.0, "> 0"),
    ("materials.Em", math.inf, "not a finite number"),
    ("materials.Ef_over_Em", 0, "> 0"),
    ("materials.Ef_over_Em", None, "not of type 'number'"),
    ("materials.Vf", _DELETE, "required"),
    ("materials.colour", "blue", "unknown key"),
    ("fig_4_7.aspect_ratio.start", 1.0, "> 1"),
    ("fig_4_7.aspect_ratio.start", 0.5, "> 1"),
    ("fig_4_7.aspect_ratio.num", 1, ">= 2"),
    ("fig_4_7.aspect_ratio.num", 10.5, "not of type 'integer'"),
    ("fig_4_7.aspect_ratio.stop", 1.05, "smaller than stop"),
    ("fig_4_7.aspect_ratio", [1.1, 10], "not of type 'object'"),
    ("fig_4_8.aspect_ratio", 1.0, "> 1"),
    ("fig_4_8.A_over_L.start", -0.1, ">= 0"),
    ("fig_4_8.A_over_L.stop", 0.0, "smaller than stop"),
    ("fig_4_8.A_over_L", _DELETE, "required"),
    ("fig_4_8.extra", 1, "unknown key"),
    ("results", "", "at least 1 character"),
    ("results", 3, "not of type 'string'"),
    ("fig_4_9", {}, "unknown key"),
    # single fibres: the shared rod-chain section
    ("rod_chain.N", 0, ">= 1"),
    ("rod_chain.N", 1.5, "not of type 'integer'"),
    ("rod_chain.Re", 0.0, "> 0"),
    ("rod_chain.nu", 0.6, "<= 0.5"),
    ("rod_chain.nu", -1.0, "> -1"),
    ("rod_chain.dt", 0.0, "> 0"),
    ("rod_chain.dt", 0.5, "<= 0.1"),
    ("rod_chain.dt", "1e-3", "not of type 'number'"),
    ("rod_chain.variants", [], "should be non-empty"),
    ("rod_chain.variants", ["thesis", "thesis"], "non-unique"),
    ("rod_chain.variants.0", "listing", "is not one of"),
    ("rod_chain.variants", "thesis", "not of type 'array'"),
    ("rod_chain.variants", _DELETE, "required"),
    ("rod_chain.drag_law", "cylinder", "is not one of"),
    ("rod_chain.drag_law", 1, "not of type 'string'"),
    ("rod_chain.tolerance", 1e-3, "unknown key"),
    ("rod_chain.corrected_integrator", _DELETE, "required"),
    ("rod_chain.corrected_integrator.method", "rk4", "is not one of"),
    ("rod_chain.corrected_integrator.method", _DELETE, "required"),
    ("rod_chain.corrected_integrator.method", "scheme", "takes no tolerance"),
    ("rod_chain.corrected_integrator.rtol", 0.0, ">= 1e-13"),
    ("rod_chain.corrected_integrator.rtol", "1e-6", "not of type 'number'"),
    ("rod_chain.corrected_integrator.rtol", _DELETE, "required"),
    ("rod_chain.corrected_integrator.atol", 1.0, "<= 0.1"),
    ("rod_chain.corrected_integrator.atol", _DELETE, "required"),
    ("rod_chain.corrected_integrator.order", 5, "unknown key"),
    # ensembles.corrected: the same integrator definition, adaptive methods only
    ("ensembles.corrected.method", "scheme", "is not one of"),
    ("ensembles.corrected.method", "rk4", "is not one of"),
    ("ensembles.corrected.method", _DELETE, "required"),
    ("ensembles.corrected.rtol", 0.0, ">= 1e-13"),
    ("ensembles.corrected.rtol", _DELETE, "required"),
    ("ensembles.corrected.atol", "1e-4", "not of type 'number'"),
    ("ensembles.corrected.atol", _DELETE, "required"),
    ("ensembles.corrected.order", 5, "unknown key"),
    # single fibres: the figures
    ("fig_3_1.Nr", 0, ">= 1"),
    ("fig_3_1.stiffness", 0.0, "> 0"),
    ("fig_3_1.stiffness", -2e5, "> 0"),
    ("fig_3_1.alpha_deg.0", 90.0, "< 90"),
    ("fig_3_1.alpha_deg.0", 0.0, "> 0"),
    ("fig_3_1.alpha_deg", [], "should be non-empty"),
    ("fig_3_1.t_end", 0.0, "> 0"),
    ("fig_3_1.t_end", 0.05, "at least one save interval"),
    ("fig_3_1.save_interval", 0.0, "> 0"),
    ("fig_3_1.save_interval", 0.1005, "whole number"),
    ("fig_3_2.p0", [1.0, 0.0], "too short"),
    ("fig_3_2.p0", [0.0, 0.0, 0.0], "non-zero"),
    ("fig_3_2.p0.1", "x", "not of type 'number'"),
    ("fig_3_2.p0.2", math.nan, "not a finite number"),
    ("fig_3_2.panel_a.Nr", 2.5, "not of type 'integer'"),
    ("fig_3_2.panel_b.t_end", 0.01, "at least one save interval"),
    ("fig_3_2.panel_b.colour", "red", "unknown key"),
    ("fig_3_2.panel_a", _DELETE, "required"),
    ("fig_3_3.times.0", -1.0, ">= 0"),
    ("fig_3_3.times", [0.0, 1000.0], "at most t_end"),
    ("fig_3_4.beads", [1], "too short"),
    ("fig_3_4.beads", [1, 1], "non-unique"),
    ("fig_3_4.beads.1", 0, ">= 1"),
    ("fig_3_6.frames", 1, ">= 2"),
    ("fig_3_6.frame_interval", 0.0, "> 0"),
    ("fig_3_6.frame_interval", 0.01, "at least save_interval"),
    ("fig_3_6.frame_interval", 50.0, "longer than t_end"),
    ("fig_3_6.lead_time", -1.0, ">= 0"),
    ("fig_4_3.stiffness", [2e5], "too short"),
    ("fig_4_3.stiffness", [2e5, 2e5], "non-unique"),
    ("fig_4_3.stiffness.1", 0.0, "> 0"),
    ("fig_4_3.save_interval", 1e-4, "whole number"),
    ("fig_4_3", _DELETE, "required"),
    ("numerics.dt_check.thesis_dt", 0.0, "> 0"),
    ("numerics.dt_check.thesis_dt", 0.5, "<= 0.1"),
    ("numerics.stability_map.methods", ["euler"], "'euler' is not one of the configured"),
    ("numerics.stability_map.integrators.scheme-thesis.integrator.method", "rk4", "no ODE form"),
    ("numerics.stability_map.integrators.radau.integrator.rtol", _DELETE, "required"),
    ("numerics.stability_map.integrators.rk4.integrator.method", "euler", "is not one of"),
    ("numerics.stability_map.integrators.dopri5.integrator.rtol", 1.0, "<= 0.1"),
    ("numerics.stability_map.methods", [], "should be non-empty"),
    ("numerics.stability_map.orientations", ["up"], "is not one of"),
    ("numerics.stability_map.Nr", [1], ">= 2"),
    ("numerics.stability_map.Nr", [10, 10], "non-unique"),
    ("numerics.stability_map.stiffness.0", -1.0, "> 0"),
    ("numerics.stability_map.smallest_step", 1.0, "at most largest_step"),
    ("numerics.stability_map.long_Nr", 7, "one of numerics.stability_map.Nr"),
    ("numerics.stability_map.max_steps", 0, ">= 1"),
    ("numerics.stability_map.integrators.radau.integrator.atol", 0.0, ">= 1e-13"),
    ("numerics.publish", "", "should be non-empty"),
    ("numerics", _DELETE, "required"),
    ("fig_beads_per_rod.beads", [1, 4], "must divide aspect_ratio"),
    ("fig_beads_per_rod.beads", [1], "too short"),
    ("fig_beads_per_rod.aspect_ratio", 1, ">= 2"),
    ("fig_drift_orientation.stiffness", [3e3], "stiffness of one of ensembles.cases"),
    ("fig_drift_reynolds.Re", [0.1, 0.0], "> 0"),
    ("fig_drift_reynolds.t_end", 50.0, "> 100"),
    ("fig_drift_reynolds.n_fibres", 2, ">= 4"),
    ("fig_modulus_ratio.A_over_L", [], "should be non-empty"),
    ("fig_modulus_ratio.aspect_ratio_range", [5.0], "too short"),
    ("tensor_models.closures", ["ort"], "is not one of"),
    ("tensor_models.closures", [], "should be non-empty"),
    ("tensor_models.closures", ["ibof", "ibof"], "non-unique"),
    ("tensor_models.fit_closure", "orw3", "is not one of"),
    ("tensor_models.rtol", 0.0, "> 0"),
    ("tensor_models.rtol", 0.01, "<= 0.001"),
    ("tensor_models", _DELETE, "required"),
]


@pytest.mark.parametrize(("field", "value", "words"), BAD,
                         ids=[f"{f}={v!r}" for f, v, _ in BAD])
def test_bad_value_is_reported_with_field_and_range(thesis_config, field, value, words):
    bad = _set(thesis_config, field, value)
    with pytest.raises(ConfigError) as info:
        validate_config(bad)
    message = str(info.value)
    parent = field.rsplit(".", 1)[0] if value is _DELETE or words == "unknown key" else field
    assert parent in message, message
    assert words in message, message


def test_all_problems_are_reported_at_once(thesis_config):
    bad = _set(_set(thesis_config, "materials.Vf", 2.0), "materials.nu_m", 0.9)
    with pytest.raises(ConfigError) as info:
        validate_config(bad)
    message = str(info.value)
    assert "materials.Vf" in message and "materials.nu_m" in message


def test_non_mapping_config_is_rejected():
    with pytest.raises(ConfigError, match="mapping"):
        validate_config([1, 2])  # type: ignore[arg-type]


def test_load_config_errors_name_the_file(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        load_config(tmp_path / "missing.yaml")
    broken = tmp_path / "broken.yaml"
    broken.write_text("materials: [1, 2\n")
    with pytest.raises(ConfigError, match=r"broken\.yaml"):
        load_config(broken)
    scalar = tmp_path / "scalar.yaml"
    scalar.write_text("3\n")
    with pytest.raises(ConfigError, match="mapping"):
        load_config(scalar)


def test_deep_merge_is_recursive_and_pure():
    base = {"a": {"b": 1, "c": 2}, "d": 3}
    merged = deep_merge(base, {"a": {"c": 20}, "e": 5})
    assert merged == {"a": {"b": 1, "c": 20}, "d": 3, "e": 5}
    assert base == {"a": {"b": 1, "c": 2}, "d": 3}


def test_the_corrected_variant_may_run_the_explicit_scheme(thesis_config):
    """``method: scheme`` (the explicit scheme at rod_chain.dt) needs no tolerances."""
    config = _set(thesis_config, "rod_chain.corrected_integrator", {"method": "scheme"})
    validate_config(config)
