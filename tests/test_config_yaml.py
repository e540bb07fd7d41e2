"""Configuration files as users write them: YAML 1.2 numbers, strict and bounded parsing,
cross-field limits and the warnings given before anything runs.

Each row of ``CASES`` is one input file (an overlay on ``config/config.yaml`` where it is
validated) and the words its message must contain; the files written out literally, and
those read as written (``ACCEPTED``), are the table ``tests/data/config_files.yaml``.
"""

from __future__ import annotations

import subprocess

import pytest
import yaml

from fibrepro.cli import main
from fibrepro.config import ConfigError, load_config, validate_config
from fibrepro.preflight import config_warnings, stability_limits, step_limit
from fibrepro.strict_yaml import MAX_BYTES, MAX_DEPTH
from tests.conftest import ROOT, snakemake

DEFAULT = ROOT / "config" / "config.yaml"

_bomb = 'a: &a ["x","x","x","x","x","x","x","x","x"]\n' + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join(['*' + chr(97 + i)] * 9)}]\n" for i in range(9))

_map_bomb = "a: &a {" + ", ".join(f"x{j}: 1" for j in range(9)) + "}\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} {{" + ", ".join(f"k{j}: *{chr(97 + i)}" for j in range(9))
    + "}\n" for i in range(9))

#: the literal input files and what each must give (tests/data/config_files.yaml)
FILES = yaml.safe_load((ROOT / "tests" / "data" / "config_files.yaml").read_text(encoding="utf-8"))

#: the inputs built by code, (id, file text, what is checked, expected words); the
#: literal ones are in FILES (what: "load" = load_config refuses; "config" = the overlay
#: loads and validate_config refuses; "warn" = a valid overlay with a warning)
CASES = [
    ("deep-flow", "a: " + "[" * 40 + "]" * 40 + "\n", "load",
     f"nested deeper than {MAX_DEPTH} levels"),
    ("deep-block", "".join("  " * i + f"k{i}:\n" for i in range(30)) + "  " * 30 + "v: 1\n",
     "load", f"line {MAX_DEPTH}: nested deeper than {MAX_DEPTH}"),
    ("alias-bomb", _bomb, "load", "expands to more than 100000 nodes"),
    ("too-large", "# " + "x" * MAX_BYTES + "\n", "load", "bytes is too large"),
    ("mapping-alias-bomb", _map_bomb, "load", "line 5: expands to more than 100000 nodes"),
    ("plain-key-over-1024", "x" * 1100 + ": 1\n", "load",
     "line 1: not valid YAML: mapping values are not allowed here"),
    ("integer-beyond-float", "ensembles:\n  n_fibres: " + "9" * 400 + "\n", "config",
     "is not a finite number (beyond the float range)"),
] + [(r["id"], r["text"], r["what"], r["words"]) for r in FILES["refused"]]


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


# Inputs that are valid as written: each is read to the value shown (id, text, field, value).
ACCEPTED = [(r["id"], r["text"], r["field"], r["value"]) for r in FILES["accepted"]]


@pytest.mark.parametrize(("text", "field", "value"), [c[1:] for c in ACCEPTED],
                         ids=[c[0] for c in ACCEPTED])
def test_file_is_read_as_written(tmp_path, text, field, value):
    path = tmp_path / "mine.yaml"
    path.write_text(text, encoding="utf-8")
    config = load_config(DEFAULT, path)
    validate_config(config)
    got = config
    for key in field.split("."):
        got = got[key]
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


def _repro_build(*args: str) -> subprocess.CompletedProcess:
    """``./repro build ARGS``: its preflight answers before Snakemake reads anything."""
    return subprocess.run([str(ROOT / "repro"), "build", *args], capture_output=True,
                          text=True, cwd=ROOT, timeout=120)  # a hang guard, not a timing


@pytest.mark.parametrize(("args", "words"), [
    (["--config", "fig_4_8.aspect_ratio=50"], "--config 'fig_4_8.aspect_ratio=50' is invalid"),
    (["--config", "results"], "--config 'results' is invalid: give top-level key=value"),
    (["fig_4_99", "--cores", "1"], "target 'fig_4_99': no such figure (accepted: fig_3_1"),
    (["fig_4_7_artefact"], "target 'fig_4_7_artefact': no such figure"),
    (["--configfile", "no/such.yaml"], "config file not found: no/such.yaml"),
    (["--configfile", "config/ci.yaml", "fig_3_5"],
     "config file not found: fig_3_5 (a target? Snakemake reads every name after --configfile"),
], ids=["dotted-config-key", "config-without-value", "unknown-figure", "misspelt-rule",
        "missing-configfile", "target-after-configfile"])
def test_repro_build_refuses_a_bad_command_line(args, words):
    run = _repro_build(*args)
    assert run.returncode == 2, run.stderr[-2000:]
    assert words in run.stderr and "Traceback" not in run.stderr, run.stderr[-2000:]


def test_repro_build_and_validate_config_refuse_a_mapping_alias_bomb(tmp_path, capsys):
    """Plain ``snakemake --configfile`` merges this file itself (snakemake.utils.update_config
    expands every alias: some 4e9 nested updates) before the Snakefile runs, and does not
    come back (README, Working with it); ``./repro build`` and ``validate-config`` refuse it
    from the unexpanded node graph."""
    bomb = tmp_path / "bomb.yaml"
    bomb.write_text(_map_bomb, encoding="utf-8")
    run = _repro_build("--configfile", str(bomb))
    assert run.returncode == 2, run.stderr[-2000:]
    assert f"{bomb}, line 5: expands to more than 100000 nodes" in run.stderr
    assert main(["validate-config", str(DEFAULT), str(bomb)]) == 2
    assert "expands to more than 100000 nodes" in capsys.readouterr().err


@pytest.mark.workflow
def test_plain_snakemake_rereads_its_configfiles_strictly(tmp_path):
    """A list alias bomb and a duplicated key pass Snakemake's own YAML 1.1 reader; the
    Snakefile's reread through fibrepro.config refuses them with the file and line."""
    bad = tmp_path / "bad.yaml"
    bad.write_text(_bomb + "materials:\n  Vf: 0.1\n  Vf: 0.2\n", encoding="utf-8")
    run = snakemake(tmp_path / "work", "-n", extra_config=bad)
    assert run.returncode == 1, run.stderr[-2000:]
    assert f"fibrepro: config file {bad}, line 6: expands to more than" in run.stderr
    assert "Traceback" not in run.stderr
