"""Configuration files as users write them: YAML 1.2 numbers, strict and bounded parsing,
cross-field limits and the warnings given before anything runs.

Each row of ``CASES`` is one input file (an overlay on ``config/config.yaml`` where it is
validated) and the words its message must contain.
"""

from __future__ import annotations

import pytest

from fibrepro.cli import main
from fibrepro.config import ConfigError, load_config, validate_config
from fibrepro.preflight import config_warnings, stability_limits, step_limit
from fibrepro.strict_yaml import MAX_BYTES, MAX_DEPTH
from tests.conftest import ROOT

DEFAULT = ROOT / "config" / "config.yaml"

_bomb = 'a: &a ["x","x","x","x","x","x","x","x","x"]\n' + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 9)}]\n" for i in range(9))

# (id, file text, what is checked, expected words). What: "load" = load_config refuses;
# "config" = the overlay loads and validate_config refuses; "warn" = a valid overlay with
# a warning of config_warnings.
CASES = [
    ("duplicated-leaf", "materials:\n  Vf: 0.1\n  Vf: 0.2\n", "load",
     "line 3: duplicated key 'Vf' (first at line 2)"),
    ("duplicated-section", "fig_4_8:\n  aspect_ratio: 50.0\nfig_4_8: {}\n", "load",
     "line 3: duplicated key 'fig_4_8' (first at line 1)"),
    ("duplicated-json", '{"materials": {"Vf": 0.1, "Vf": 0.2}}', "load",
     "duplicated key 'Vf'"),
    ("duplicated-flow", "materials: {Vf: 0.1, Vf: 0.2}\n", "load", "duplicated key 'Vf'"),
    ("duplicated-in-list", "ensembles:\n  cases:\n    - {stiffness: 1, stiffness: 2}\n",
     "load", "line 3: duplicated key 'stiffness'"),
    ("deep-flow", "a: " + "[" * 40 + "]" * 40 + "\n", "load",
     f"nested deeper than {MAX_DEPTH} levels"),
    ("deep-block", "".join("  " * i + f"k{i}:\n" for i in range(30)) + "  " * 30 + "v: 1\n",
     "load", f"line {MAX_DEPTH}: nested deeper than {MAX_DEPTH}"),
    ("alias-bomb", _bomb, "load", "expands to more than 100000 nodes"),
    ("recursive-alias", "a: &a [1, *a]\n", "load", "recursive document"),
    ("empty", "", "load", "line 1: the file is empty"),
    ("comments-only", "# nothing here\n\n", "load", "the file is empty"),
    ("list-top-level", "- materials\n- fig_4_7\n", "load", "must be a mapping of sections"),
    ("scalar-top-level", "3\n", "load", "not the scalar '3'"),
    ("null-top-level", "~\n", "load", "not the scalar '~'"),
    ("integer-key", "materials:\n  1: 0.1\n", "load", "line 2: key 1 is not a string"),
    ("null-key", "~: 1\n", "load", "key None is not a string"),
    ("boolean-key", "true: 1\n", "load", "key True is not a string"),
    ("two-documents", "materials: {}\n---\nfig_4_8: {}\n", "load",
     "line 2: not valid YAML: expected a single document"),
    ("python-tag", "materials: !!python/object:os.system {}\n", "load",
     "line 1: not valid YAML: could not determine a constructor"),
    ("syntax", "materials: [0.1, 0.2\n", "load", "line 2: not valid YAML"),
    ("tab-indent", "materials:\n\tVf: 0.1\n", "load", "line 2: not valid YAML"),
    ("too-large", "# " + "x" * MAX_BYTES + "\n", "load", "bytes is too large"),
    ("yes-is-not-boolean", "ensembles:\n  mirror_pairs: yes\n", "config",
     "ensembles.mirror_pairs: 'yes' is invalid: 'yes' is not of type 'boolean'"),
    ("date-is-a-string", "materials:\n  Vf: 2001-01-01\n", "config",
     "materials.Vf: '2001-01-01' is invalid"),
    ("inf", "materials:\n  Em: .inf\n", "config", "materials.Em: inf is not a finite number"),
    ("nan", "materials:\n  Vf: .NaN\n", "config", "materials.Vf: nan is not a finite number"),
    ("merge-key", "base: &b {Vf: 0.1}\nmaterials:\n  <<: *b\n", "config",
     "unknown key(s) '<<'"),
    ("results-braces", "results: out/{variant}\n", "config",
     "results: 'out/{variant}' is invalid"),
    ("case-labels-collide",
     "ensembles:\n  cases:\n    - {stiffness: 2000, thesis_dt: 1e-3}\n"
     "    - {stiffness: 2000.0001, thesis_dt: 1e-3}\nfig_4_5: {stiffness: [2000]}\n"
     "fig_3_5: {stiffness: 2000}\nprocessed_part: {stiffness: 2000}\n", "config",
     "share a file label"),
    ("too-many-shards", "ensembles:\n  n_fibres: 20002\n  shard_size: 1\n"
     "processed_part: {jackknife_groups: 73}\n", "config",
     "shards (accepted: at most 10000, the four digits of shard_NNNN.nc)"),
    ("dt-above-stability", "ensembles:\n  cases:\n    - {stiffness: 2e3, thesis_dt: 1e-3}\n"
     "    - {stiffness: 5e3, thesis_dt: 1e-3}\n    - {stiffness: 1e4, thesis_dt: 1e-3}\n"
     "    - {stiffness: 2e5, thesis_dt: 1e-2, thesis_fibres: 100}\n", "warn",
     "ensembles.cases[3].thesis_dt: 0.01 is above the largest stable step of the thesis "
     "scheme, 0.002 at stiffness 100000 and Nr = 30"),
    ("rod-chain-dt-above-stability", "rod_chain:\n  dt: 5e-3\n", "warn",
     "rod_chain.dt (for fig_3_1): 0.005 is above the largest stable step"),
    ("softer-than-map", "fig_3_1:\n  stiffness: 10.0\n", "warn",
     "stiffness 10, Nr = 10 is outside the stability map (not checked)"),
    ("days-of-ensembles", "ensembles:\n  n_fibres: 100000\n  t_end: 3000.0\n", "warn",
     "core-days"),
]


@pytest.mark.parametrize(("text", "what", "words"), [c[1:] for c in CASES],
                         ids=[c[0] for c in CASES])
def test_file_gets_a_clear_message(tmp_path, text, what, words):
    path = tmp_path / "mine.yaml"
    path.write_text(text, encoding="utf-8")
    if what == "load":
        with pytest.raises(ConfigError) as info:
            load_config(DEFAULT, path)
        assert str(path) in str(info.value)
    else:
        config = load_config(DEFAULT, path)
        if what == "config":
            with pytest.raises(ConfigError) as info:
                validate_config(config)
        else:
            validate_config(config)
            warnings = config_warnings(config)
            assert any(words in line for line in warnings), warnings
            return
    assert words in str(info.value), str(info.value)


@pytest.mark.parametrize(("text", "value"), [
    ("2e-3", 2e-3), ("1E5", 1e5), (".5", 0.5), ("+1.5e3", 1.5e3), ("-2.E-1", -0.2),
    ("0777", 777), ("0o17", 15), ("0x1F", 31), ("10", 10), ("1.0e+2", 100.0),
])
def test_yaml_1_2_numbers(tmp_path, text, value):
    path = tmp_path / "n.yaml"
    path.write_text(f"rod_chain:\n  dt: {text}\n", encoding="utf-8")
    got = load_config(path)["rod_chain"]["dt"]
    assert got == value and type(got) is type(value)


def test_exponent_without_dot_is_a_valid_time_step(tmp_path):
    """The issue's example: ``dt: 2e-3`` read as a string was refused as 'not a number'."""
    path = tmp_path / "dt.yaml"
    path.write_text("rod_chain:\n  dt: 2e-3\nfig_3_1:\n  save_interval: 1e-1\n")
    config = load_config(DEFAULT, path)
    validate_config(config)
    assert config["rod_chain"]["dt"] == 0.002


def test_directory_and_non_utf8_files_are_named(tmp_path):
    with pytest.raises(ConfigError, match="is a directory"):
        load_config(tmp_path)
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("results: r\u00e9sultats\n".encode("latin-1"))
    with pytest.raises(ConfigError, match=r"latin\.yaml is not UTF-8"):
        load_config(latin)


def test_shipped_configurations_give_no_warning(thesis_config, ci_config):
    assert config_warnings(thesis_config) == []
    assert config_warnings(ci_config) == []


def test_step_limit_takes_the_softer_and_smaller_map_cell():
    limits = stability_limits()
    assert limits, "benchmarks/results/stability_map.md is committed"
    # thesis scheme, Nr = 30: 2e-3 at 1e5, 5e-4 at 1e6 (stability_map.md)
    assert step_limit(2e5, 30, limits) == (limits[30][1e5], 1e5, 30)
    assert step_limit(1e5, 50, limits) == (limits[30][1e5], 1e5, 30)
    assert step_limit(1e9, 1, limits) == (limits[2][1e7], 1e7, 2)
    assert step_limit(99.0, 30, limits) is None


def test_preflight_refuses_a_dotted_config_key(capsys):
    assert main(["preflight", "--cores", "2", "--config", "fig_4_8.aspect_ratio=50"]) == 2
    err = capsys.readouterr().err
    assert "--config 'fig_4_8.aspect_ratio=50' is invalid" in err and "--configfile" in err


def test_preflight_reads_configfiles_strictly(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(_bomb)
    assert main(["preflight", "fig_4_7", "--configfile", str(bomb)]) == 2
    assert f"{bomb}, line 6: expands to more than" in capsys.readouterr().err
    fine = tmp_path / "fine.yaml"
    fine.write_text("rod_chain:\n  dt: 5e-3\n")
    assert main(["preflight", f"--configfile={fine}", "--cores", "2"]) == 0
    assert "fibrepro: warning: rod_chain.dt" in capsys.readouterr().err


def test_validate_config_prints_warnings(tmp_path, capsys):
    fine = tmp_path / "fine.yaml"
    fine.write_text("rod_chain:\n  dt: 5e-3\n")
    assert main(["validate-config", str(DEFAULT), str(fine)]) == 0
    out = capsys.readouterr()
    assert "configuration valid" in out.out and "warning: rod_chain.dt" in out.err
