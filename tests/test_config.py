"""The configuration is validated before any computation, with errors naming the field."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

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

#: (field, bad value or _DELETE, words the message must contain besides the field path):
#: the table tests/data/config_errors.yaml, where a row of two deletes the field
BAD = [(row[0], _DELETE, row[1]) if len(row) == 2 else tuple(row) for row in yaml.safe_load(
    (Path(__file__).parent / "data" / "config_errors.yaml").read_text(encoding="utf-8"))]


@pytest.mark.parametrize(("field", "value", "words"), BAD,
                         ids=[f"{f} deleted" if v is _DELETE else f"{f}={v!r}"
                              for f, v, _ in BAD])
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
