"""Configuration files as users write them: YAML 1.2 numbers, strict and bounded parsing,
cross-field limits and the warnings given before anything runs.

Each row of ``CASES`` is one input file (an overlay on ``config/config.yaml`` where it is
validated) and the words its message must contain.
"""

from __future__ import annotations

import subprocess

import pytest

from fibrepro.cli import main
from fibrepro.config import ConfigError, load_config, validate_config
from fibrepro.preflight import config_warnings, stability_limits, step_limit
from fibrepro.strict_yaml import MAX_BYTES, MAX_DEPTH
from tests.conftest import ROOT, snakemake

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

_map_bomb = "a: &a {" + ", ".join(f"x{j}: 1" for j in range(9)) + "}\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} {{" + ", ".join(f"k{j}: *{chr(97 + i)}" for j in range(9))
    + "}\n" for i in range(9))

# Second round: inputs a user may write by accident (encodings, tags, keys, numbers at
# the edges, empty or misplaced sections), each with its message.
CASES += [
    ("nul-byte", "rod_chain:\n  dt: 1e-3\x00\n", "load",
     "line 2: not valid YAML: the character #x0000 is not allowed"),
    ("mapping-alias-bomb", _map_bomb, "load", "line 5: expands to more than 100000 nodes"),
    ("tagged-int-not-integer", "ensembles:\n  n_fibres: !!int abc\n", "load",
     "line 2: 'abc' tagged !!int is not an integer"),
    ("tagged-float-not-number", "rod_chain:\n  dt: !!float abc\n", "load",
     "line 2: 'abc' tagged !!float is not a number"),
    ("unknown-tag", "rod_chain:\n  dt: !mytag 1\n", "load",
     "line 2: not valid YAML: could not determine a constructor for the tag '!mytag'"),
    ("list-key", "[a, b]: 1\n", "load", "line 1: a key is a list, not a string"),
    ("mapping-key", "{a: 1}: 1\n", "load", "line 1: a key is a mapping, not a string"),
    ("explicit-complex-key", "? - a\n  - b\n: 1\n", "load", "a key is a list, not a string"),
    ("flow-list-top-level", "[materials]\n", "load", "top level must be a mapping of sections"),
    ("plain-key-over-1024", "x" * 1100 + ": 1\n", "load",
     "line 1: not valid YAML: mapping values are not allowed here"),
    ("no-break-space-indent", "rod_chain:\n\u00a0 dt: 1e-3\n", "config",
     "<top level>: unknown key(s) '\\xa0 dt'"),
    ("quoted-number", "materials:\n  Vf: '0.1'\n", "config",
     "materials.Vf: '0.1' is invalid: '0.1' is not of type 'number' (accepted: number > 0 < 1)"),
    ("str-tag-number", "materials:\n  Vf: !!str 0.1\n", "config",
     "materials.Vf: '0.1' is invalid"),
    ("underscore-digits", "materials:\n  Vf: 1_000\n", "config",
     "'1_000' is not of type 'number'"),
    ("boolean-for-number", "materials:\n  Vf: true\n", "config",
     "materials.Vf: True is invalid: True is not of type 'number'"),
    ("fraction-for-integer", "ensembles:\n  n_fibres: 100.5\n", "config",
     "ensembles.n_fibres: 100.5 is invalid: 100.5 is not of type 'integer'"),
    ("integer-beyond-float", "ensembles:\n  n_fibres: " + "9" * 400 + "\n", "config",
     "is not a finite number (beyond the float range)"),
    ("negative-zero-step", "rod_chain:\n  dt: -0.0\n", "config",
     "rod_chain.dt: -0.0 is invalid: -0.0 is less than or equal to the minimum of 0"),
    ("subnormal-step", "rod_chain:\n  dt: 5e-324\n", "config",
     "rod_chain.dt: 5e-324 is invalid: fig_3_1.save_interval (0.1) would be more than "
     "9007199254740992 steps"),
    ("subnormal-ensemble-step", "ensembles:\n  cases:\n    - {stiffness: 2e3, thesis_dt: 5e-324}\n"
     "    - {stiffness: 5e3, thesis_dt: 1e-3}\n    - {stiffness: 1e4, thesis_dt: 1e-3}\n"
     "    - {stiffness: 2e5, thesis_dt: 1e-3}\n", "config",
     "ensembles.cases[0].thesis_dt: 5e-324 is invalid: save_interval (1.0) must be a whole "
     "number of steps, at most 9007199254740992"),
    ("hex-step", "rod_chain:\n  dt: 0x10\n", "config",
     "rod_chain.dt: 16 is invalid: 16 is greater than the maximum of 0.1"),
    ("step-with-unit", "rod_chain:\n  dt: 1e-3 s\n", "config",
     "rod_chain.dt: '1e-3 s' is invalid: '1e-3 s' is not of type 'number'"),
    ("nan-word", "materials:\n  Vf: NaN\n", "config", "materials.Vf: 'NaN' is invalid"),
    ("json-nan", '{"materials": {"Vf": NaN}}', "config", "materials.Vf: 'NaN' is invalid"),
    ("infinity-word", "materials:\n  Em: Infinity\n", "config",
     "materials.Em: 'Infinity' is invalid"),
    ("null-tag", "rod_chain:\n  dt: !!null ''\n", "config",
     "rod_chain.dt: None is invalid: None is not of type 'number'"),
    ("set-tag", "rod_chain:\n  variants: !!set {thesis, corrected}\n", "config",
     "is not of type 'array'"),
    ("omap-tag", "materials: !!omap [{Vf: 0.1}]\n", "config",
     "materials: [('Vf', 0.1)] is invalid: [('Vf', 0.1)] is not of type 'object'"),
    ("binary-tag", "results: !!binary aGVsbG8=\n", "config", "results: b'hello' is invalid"),
    ("timestamp-tag", "results: !!timestamp 2001-01-01\n", "config",
     "results: datetime.date(2001, 1, 1) is invalid"),
    ("no-variant", "rod_chain:\n  variants: []\n", "config",
     "rod_chain.variants: [] is invalid: [] should be non-empty"),
    ("variant-twice", "rod_chain:\n  variants: [thesis, thesis]\n", "config",
     "has non-unique elements"),
    ("variant-capitalised", "rod_chain:\n  variants: [Thesis]\n", "config",
     "rod_chain.variants.0: 'Thesis' is invalid: 'Thesis' is not one of ['thesis', 'corrected']"),
    ("results-empty", "results: ''\n", "config", "results: '' is invalid: '' should be non-empty"),
    ("results-null", "results:\n", "config", "results: None is invalid"),
    ("results-line-break", 'results: "out\\nput"\n', "config",
     "results: 'out\\nput' is invalid: it holds the control character(s) #x0a"),
    ("results-tab", 'results: "out\\tput"\n', "config", "control character(s) #x09"),
    ("section-null", "materials:\n", "config",
     "materials: None is invalid: None is not of type 'object'"),
    ("section-list", "materials: [1, 2]\n", "config", "materials: [1, 2] is invalid"),
    ("section-capitalised", "Materials: {Vf: 0.1}\n", "config",
     "<top level>: unknown key(s) 'Materials'"),
    ("unknown-figure-section", "fig_4_99: {aspect_ratio: 10}\n", "config",
     "<top level>: unknown key(s) 'fig_4_99'"),
    ("key-with-trailing-space", "materials: {'Vf ': 0.1}\n", "config",
     "materials: unknown key(s) 'Vf '"),
    ("anchor-holder-key", "base: &x 0.1\nmaterials: {Vf: *x}\n", "config",
     "<top level>: unknown key(s) 'base'"),
    ("section-aliased-elsewhere", "materials: &m {Vf: 0.1}\nfig_4_8: *m\n", "config",
     "fig_4_8: unknown key(s) 'Vf'"),
    ("no-ensemble-case", "ensembles:\n  cases: []\n", "config",
     "ensembles.cases: [] is invalid: [] should be non-empty"),
    ("case-without-step", "ensembles:\n  cases:\n    - {stiffness: 2e3}\n", "config",
     "ensembles.cases.0: 'thesis_dt' is a required property"),
    ("case-as-number", "ensembles:\n  cases: [2e3]\n", "config",
     "ensembles.cases.0: 2000.0 is invalid: 2000.0 is not of type 'object'"),
    ("exponent-fibre-count", "ensembles:\n  n_fibres: 3.1e3\n", "config",
     "processed_part.jackknife_groups: 20 is invalid: it must divide the 1550 independent pairs"),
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


# Inputs that are valid as written: each is read to the value shown (field path, value).
ACCEPTED = [
    ("byte-order-mark", "\ufeffrod_chain:\n  dt: 2e-3\nfig_3_1: {save_interval: 0.1}\n",
     "rod_chain.dt", 2e-3),
    ("windows-line-ends", "rod_chain:\r\n  dt: 2e-3\r\nfig_3_1: {save_interval: 0.1}\r\n",
     "rod_chain.dt", 2e-3),
    ("yaml-1.1-directive", "%YAML 1.1\n---\nrod_chain: {dt: 2e-3}\n"
     "fig_3_1: {save_interval: 0.1}\n", "rod_chain.dt", 2e-3),
    ("document-end-marker", "rod_chain: {dt: 2e-3}\nfig_3_1: {save_interval: 0.1}\n...\n",
     "rod_chain.dt", 2e-3),
    ("float-tag-on-quoted", "rod_chain:\n  dt: !!float '2e-3'\nfig_3_1: {save_interval: 0.1}\n",
     "rod_chain.dt", 2e-3),
    ("json-trailing-comma", '{"materials": {"Vf": 0.2,}}', "materials.Vf", 0.2),
    ("leading-zero-is-decimal", "ensembles:\n  seed: 0042\n", "ensembles.seed", 42),
    ("whole-float-for-integer", "ensembles:\n  shard_size: 100.0\n", "ensembles.shard_size",
     100.0),
]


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
], ids=["dotted-config-key", "config-without-value", "unknown-figure", "misspelt-rule",
        "missing-configfile"])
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
