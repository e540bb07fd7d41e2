"""Configuration: load, merge and validate ``config/*.yaml`` before any computation.

The schema (``fibrepro/schema/config.schema.yaml``) states every field's type and accepted
range; :func:`validate_config` reports *all* violations at once, each as
``<field path>: <what is wrong> (accepted: <range>)``, so that a user who mistypes a value
learns which field and which range without reading a traceback.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from importlib.resources import files
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from fibrepro.preflight import simulated_counts
from fibrepro.strict_yaml import StrictYAMLError, load_mapping

SCHEMA_FILE = "config.schema.yaml"


class ConfigError(ValueError):
    """A configuration value is missing, unknown, of the wrong type or out of range."""


def load_schema() -> dict[str, Any]:
    """The JSON schema shipped with the package."""
    text = files("fibrepro").joinpath("schema", SCHEMA_FILE).read_text(encoding="utf-8")
    # our own file: libyaml's loader where built (several times faster than PyYAML's)
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


def load_config(*paths: str | Path) -> dict[str, Any]:
    """Read YAML files and merge them left to right (later files override earlier ones).

    Each file is read by :func:`fibrepro.strict_yaml.load_mapping` (YAML 1.2 numbers such
    as ``2e-3``; duplicated keys, alias bombs, deep nesting, empty files and non-mapping
    top levels refused with the file and line).
    """
    merged: dict[str, Any] = {}
    for path in paths:
        try:
            data = load_mapping(path)
        except FileNotFoundError as err:
            hint = ("" if Path(path).suffix in (".yaml", ".yml") else
                    " (a target? Snakemake reads every name after --configfile as a file:"
                    " put targets before --configfile)")
            raise ConfigError(f"config file not found: {path}{hint}") from err
        except IsADirectoryError as err:
            raise ConfigError(f"config file {path} is a directory, not a YAML file") from err
        except StrictYAMLError as err:
            raise ConfigError(f"config file {err}") from err
        except UnicodeDecodeError as err:
            raise ConfigError(f"config file {path} is not UTF-8 text: {err}") from err
        merged = deep_merge(merged, data)
    return merged


def workflow_config(default: str | Path, overrides: Sequence[str | Path],
                    command_line: Mapping[str, Any], replace: bool = False) -> dict[str, Any]:
    """The configuration of a Snakemake run, read by :func:`load_config` instead of Snakemake.

    ``default`` (the Snakefile's ``configfile:``, skipped when ``replace``, Snakemake's
    ``--replace-workflow-config``), then the ``--configfile`` files ``overrides``, then the
    ``--config`` values ``command_line``, merged as Snakemake merges them.
    """
    files = ([] if replace else [default]) + list(overrides)
    return deep_merge(load_config(*files), dict(command_line))


def deep_merge(base: Mapping[str, Any], override: Mapping[str, Any]) -> dict[str, Any]:
    """Recursive dictionary update, as Snakemake applies ``--configfile`` over ``configfile:``."""
    out = copy.deepcopy(dict(base))
    for key, value in override.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _field(path: Iterator[Any] | list[Any]) -> str:
    parts = [str(p) for p in path]
    return ".".join(parts) if parts else "<top level>"


def _accepted(schema: Mapping[str, Any]) -> str:
    """Human-readable range of a schema node: type, bounds, enumerations."""
    bits: list[str] = []
    if "type" in schema:
        bits.append(str(schema["type"]))
    lo = (
        f"> {schema['exclusiveMinimum']}"
        if "exclusiveMinimum" in schema
        else (f">= {schema['minimum']}" if "minimum" in schema else None)
    )
    hi = (
        f"< {schema['exclusiveMaximum']}"
        if "exclusiveMaximum" in schema
        else (f"<= {schema['maximum']}" if "maximum" in schema else None)
    )
    bits += [b for b in (lo, hi) if b]
    if "enum" in schema:
        bits.append("one of " + ", ".join(map(repr, schema["enum"])))
    if "pattern" in schema:
        bits.append(f"matching {schema['pattern']!r}")
    if "minLength" in schema:
        bits.append(f"of at least {schema['minLength']} character(s)")
    if "properties" in schema:
        bits.append("keys: " + ", ".join(schema["properties"]))
    return " ".join(bits) if bits else "see the schema"


def _schema_errors(config: Mapping[str, Any], schema: Mapping[str, Any]) -> list[str]:
    validator = jsonschema.Draft202012Validator(schema)
    messages = []
    for err in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.path))):
        node = err.schema if isinstance(err.schema, Mapping) else {}
        field = _field(list(err.absolute_path))
        if err.validator == "additionalProperties":
            unknown = sorted(set(err.instance) - set(node.get("properties", {})), key=str)
            messages.append(
                f"{field}: unknown key(s) {', '.join(map(repr, unknown))} "
                f"(accepted keys: {', '.join(node.get('properties', {}))})"
            )
        elif err.validator == "required":
            messages.append(f"{field}: {err.message} (accepted: {_accepted(node)})")
        else:
            messages.append(f"{field}: {err.instance!r} is invalid: {err.message} "
                            f"(accepted: {_accepted(node)})")
    return messages


#: largest finite float: a YAML integer beyond it cannot be used as a number
_FLOAT_MAX = 1.7976931348623157e308


def _non_finite(node: Any, path: list[Any]) -> Iterator[str]:
    if isinstance(node, Mapping):
        for key, value in node.items():
            yield from _non_finite(value, [*path, key])
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _non_finite(value, [*path, i])
    elif isinstance(node, float) and not math.isfinite(node):
        yield f"{_field(path)}: {node!r} is not a finite number"
    elif isinstance(node, int) and not isinstance(node, bool) and abs(node) > _FLOAT_MAX:
        yield f"{_field(path)}: {node!r} is not a finite number (beyond the float range)"


#: the single-fibre sections: each has a save_interval and a t_end (Fig. 3.2: per panel)
SINGLE_FIBRE = ("fig_3_1", "fig_3_2", "fig_3_3", "fig_3_4", "fig_3_6", "fig_4_3")


def _grid_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """Cross-field checks, run once every field has the right type and range.

    Grids: ``start < stop``. Single-fibre sections: the save interval is a whole number
    of time steps ``rod_chain.dt`` and no longer than the run; the initial direction is
    not the zero vector; snapshot times and frame windows fit in the run.
    """
    for section in ("fig_4_7", "fig_4_8", "fig_period_vs_stiffness", "fig_validation_continuum",
                    "fig_validation_orbits"):
        for name, grid in (config.get(section) or {}).items():
            if isinstance(grid, Mapping) and {"start", "stop"} <= grid.keys():
                start, stop = grid["start"], grid["stop"]
                if isinstance(start, int | float) and isinstance(stop, int | float):
                    if not start < stop:
                        yield (f"{section}.{name}.stop: {stop!r} is invalid: start ({start}) "
                               "must be smaller than stop")
    dt = float((config.get("rod_chain") or {}).get("dt", 0.0))
    for section in SINGLE_FIBRE:
        sec = config.get(section)
        if not isinstance(sec, Mapping):
            continue
        interval = float(sec["save_interval"])
        if interval / dt > MAX_STEPS:
            yield (f"rod_chain.dt: {dt!r} is invalid: {section}.save_interval ({interval}) "
                   f"would be more than {MAX_STEPS:.0f} steps (2**53, the integers a float "
                   "counts exactly)")
        elif not _whole_multiple(interval, dt):
            yield (f"{section}.save_interval: {interval!r} is invalid: it must be a whole "
                   f"number (>= 1) of time steps rod_chain.dt = {dt!r}")
        spans = ({f"{section}.{p}.t_end": float(sec[p]["t_end"]) for p in ("panel_a", "panel_b")}
                 if section == "fig_3_2" else {f"{section}.t_end": float(sec["t_end"])})
        for field, t_end in spans.items():
            if t_end < interval:
                yield (f"{field}: {t_end!r} is invalid: the run must be at least one save "
                       f"interval ({interval}) long")
        if "p0" in sec and math.hypot(*(float(x) for x in sec["p0"])) == 0.0:
            yield f"{section}.p0: {sec['p0']!r} is invalid: the initial direction must be non-zero"
        t_end = float(sec.get("t_end", math.inf))
        if section == "fig_3_3" and max(float(t) for t in sec["times"]) > t_end:
            yield (f"fig_3_3.times: {sec['times']!r} is invalid: every snapshot time must be "
                   f"at most t_end ({t_end})")
        if section == "fig_3_6":
            window = (int(sec["frames"]) - 1) * float(sec["frame_interval"])
            if window > t_end:
                yield (f"fig_3_6.frame_interval: {sec['frame_interval']!r} is invalid: the "
                       f"{sec['frames']} frames span {window:g}, longer than t_end ({t_end})")
            if float(sec["frame_interval"]) < interval:
                yield (f"fig_3_6.frame_interval: {sec['frame_interval']!r} is invalid: it must "
                       f"be at least save_interval ({interval})")


#: a cross-field check of the configuration: ``check(config)`` yields error lines
ConfigCheck = Callable[[Mapping[str, Any]], Iterator[str]]
#: a cross-field check of one section: ``check(section, config)`` yields error lines
SectionCheck = Callable[[Mapping[str, Any], Mapping[str, Any]], Iterator[str]]


def _section_check(name: str) -> Callable[[SectionCheck], ConfigCheck]:
    """Run the decorated check on section ``name`` only where that section is a mapping
    (absent or of another type, the schema has reported it)."""
    def wrap(check: SectionCheck) -> ConfigCheck:
        @functools.wraps(check)
        def run(config: Mapping[str, Any]) -> Iterator[str]:
            sec = config.get(name)
            return check(sec, config) if isinstance(sec, Mapping) else iter(())
        return run
    return wrap


@_section_check("fig_validation_growth")
def _validation_errors(sec: Mapping[str, Any], config: Mapping[str, Any]) -> Iterator[str]:
    """fig_validation_growth: ``Nr`` ascending, every ``fit_Nr`` among the ``Nr``, the
    threshold bracket ascending, ``held_ar`` a multiple of ``held_Nr``."""
    rods = [int(n) for n in sec["Nr"]]
    if rods != sorted(rods):
        yield f"fig_validation_growth.Nr: {sec['Nr']!r} is invalid: it must be ascending"
    missing = sorted(set(int(n) for n in sec["fit_Nr"]) - set(rods))
    if missing:
        yield (f"fig_validation_growth.fit_Nr: {sec['fit_Nr']!r} is invalid: {missing} not in "
               f"fig_validation_growth.Nr {rods} (the fits are compared with those linear rates)")
    low, high = (float(x) for x in sec["threshold_bracket"])
    if not low < high:
        yield (f"fig_validation_growth.threshold_bracket: {sec['threshold_bracket']!r} is "
               f"invalid: it must be [low, high] with low < high")
    if int(sec["held_ar"]) % int(sec["held_Nr"]):
        yield (f"fig_validation_growth.held_ar: {sec['held_ar']!r} is invalid: not a multiple "
               f"of held_Nr ({sec['held_Nr']!r})")


def _shear_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """fig_validation_shear and _orbits: each aspect ratio a multiple of ``Nr``;
    fig_validation_shear's ``bracket`` ascending."""
    for name in ("fig_validation_shear", "fig_validation_orbits"):
        sec = config.get(name)
        if not isinstance(sec, Mapping):
            continue
        Nr = int(sec["Nr"])
        odd = [int(a) for a in sec["aspect_ratios"] if int(a) % Nr]
        if odd:
            yield (f"{name}.aspect_ratios: {sec['aspect_ratios']!r} is invalid: "
                   f"{odd} not a multiple of Nr = {Nr} (N = ar / Nr beads per rod)")
    sec = config.get("fig_validation_shear")
    if not isinstance(sec, Mapping):
        return
    low, high = (float(x) for x in sec["bracket"])
    if not low < high:
        yield (f"fig_validation_shear.bracket: {sec['bracket']!r} is invalid: it must be "
               "[low, high] with low < high")


@_section_check("fig_validation_drag")
def _drag_validation_errors(sec: Mapping[str, Any], config: Mapping[str, Any]) -> Iterator[str]:
    """fig_validation_drag: ``rigid_Nr`` and ``growth_Nr`` ascending; one ``period_p0``
    (non-zero) and one ``period_figure`` per ``period_stiffness``; the save interval a
    whole number of steps ``rod_chain.dt``."""
    for key in ("rigid_Nr", "growth_Nr"):
        if [int(n) for n in sec[key]] != sorted(int(n) for n in sec[key]):
            yield f"fig_validation_drag.{key}: {sec[key]!r} is invalid: it must be ascending"
    n = len(sec["period_stiffness"])
    for key in ("period_p0", "period_figure"):
        if len(sec[key]) != n:
            yield (f"fig_validation_drag.{key}: {sec[key]!r} is invalid: it must have one "
                   f"entry per period_stiffness ({n})")
    for i, p0 in enumerate(sec["period_p0"]):
        if math.hypot(*(float(x) for x in p0)) == 0.0:
            yield (f"fig_validation_drag.period_p0.{i}: {p0!r} is invalid: an initial "
                   "direction must be non-zero")
    dt = float((config.get("rod_chain") or {}).get("dt", 0.0))
    steps = float(sec["save_interval"]) / dt if dt > 0 else 0.0
    if not math.isfinite(steps):
        return  # a step too small to divide by: the step's own check names it
    if abs(steps - round(steps)) > 1e-9 * max(1.0, steps) or round(steps) < 1:
        yield (f"fig_validation_drag.save_interval: {sec['save_interval']!r} is invalid: it "
               f"must be a whole number (>= 1) of time steps rod_chain.dt = {dt!r}")


#: the sections that pick an integrator (the schema's ``$defs/integrator``)
INTEGRATOR_FIELDS = ("rod_chain.corrected_integrator", "ensembles.corrected")


#: the fixed-step methods of ``$defs/integrator``, which take no tolerance
FIXED_STEP_METHODS = ("scheme", "rk4")


def _map_integrators(config: Mapping[str, Any]) -> Iterator[tuple[str, Any]]:
    """``(field, integrator)`` of every integrator of the stability map."""
    table = ((config.get("numerics") or {}).get("stability_map") or {}).get("integrators")
    if isinstance(table, Mapping):
        for label, entry in table.items():
            if isinstance(entry, Mapping):
                yield (f"numerics.stability_map.integrators.{label}.integrator",
                       entry.get("integrator"))


def _integrator_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """Every integrator (:data:`INTEGRATOR_FIELDS` and the stability map's): an adaptive
    method needs both tolerances, a fixed-step one (its step is set by its section) takes
    none."""
    chosen_at = [(field, (config.get(field.split(".")[0]) or {}).get(field.split(".")[1]))
                 for field in INTEGRATOR_FIELDS] + list(_map_integrators(config))
    for field, chosen in chosen_at:
        if not isinstance(chosen, Mapping):
            continue
        method = chosen.get("method")
        for key in ("rtol", "atol"):
            if method in FIXED_STEP_METHODS and key in chosen:
                yield (f"{field}.{key}: {chosen[key]!r} is invalid: {field}.method "
                       f"{method!r} (a fixed-step method) takes no tolerance, its step is "
                       "set by its section; give rtol and atol only with method radau or "
                       "dopri5")
            elif method not in FIXED_STEP_METHODS and key not in chosen:
                yield (f"{field}: '{key}' is a required property with method {method!r} "
                       "(accepted: a number >= 1e-13 and <= 0.1)")


def _stability_map_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """The map's ``methods`` name configured integrators; the thesis variant has no ODE
    form, so only the explicit scheme integrates it."""
    section = (config.get("numerics") or {}).get("stability_map") or {}
    table = section.get("integrators")
    if not isinstance(table, Mapping):
        return
    for k, label in enumerate(section.get("methods") or []):
        if label not in table:
            yield (f"numerics.stability_map.methods.{k}: {label!r} is not one of the "
                   f"configured integrators (numerics.stability_map.integrators: "
                   f"{', '.join(map(str, table))})")
    for label, entry in table.items():
        if (isinstance(entry, Mapping) and entry.get("variant") == "thesis"
                and (entry.get("integrator") or {}).get("method") != "scheme"):
            yield (f"numerics.stability_map.integrators.{label}.integrator.method: "
                   f"{entry['integrator'].get('method')!r} is invalid: the thesis variant has "
                   "no ODE form, only the explicit scheme ('scheme') integrates it")


#: most steps in one save interval: beyond 2**53 a float no longer counts them exactly
MAX_STEPS = float(2**53)


def _whole_multiple(value: float, unit: float) -> bool:
    """``value`` is ``n * unit`` for a whole ``1 <= n <= MAX_STEPS`` (to 1e-9 relative)."""
    n = value / unit
    if not n <= MAX_STEPS:  # also inf and nan: a subnormal unit
        return False
    return round(n) >= 1 and abs(n - round(n)) <= 1e-9 * max(1.0, n)


#: shards of one ensemble that the file names ``shard_NNNN.nc`` can hold
MAX_SHARDS = 10_000


def _ensemble_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """Cross-field checks of the ``ensembles`` section and the figures that read it."""
    ens = config.get("ensembles")
    if not isinstance(ens, Mapping):
        return
    n, paired = int(ens["n_fibres"]), bool(ens["mirror_pairs"])
    if paired and n % 2:
        yield (f"ensembles.n_fibres: {n!r} is invalid: with mirror_pairs it must be even "
               "(each fibre has its mirror image)")
    interval, t_end = float(ens["save_interval"]), float(ens["t_end"])
    if not _whole_multiple(t_end, interval):
        yield (f"ensembles.t_end: {t_end!r} is invalid: it must be a whole number (>= 1) of "
               f"save intervals ({interval})")
    stiffnesses = [float(case["stiffness"]) for case in ens["cases"]]
    if len(set(stiffnesses)) != len(stiffnesses):
        yield f"ensembles.cases: stiffnesses {stiffnesses} are invalid: each must be unique"
    else:
        # fibrepro.ensemble.design.case_id names a case by its stiffness to 7 digits
        labels = [f"{s:.6e}" for s in stiffnesses]
        if len(set(labels)) != len(labels):
            yield (f"ensembles.cases: stiffnesses {stiffnesses} are invalid: two of them share "
                   "a file label (7 significant digits); make them differ in the first 7")
    size = int(ens["shard_size"])
    for k, case in enumerate(ens["cases"]):
        for variant, count in simulated_counts(ens, case).items():
            if math.ceil(count / size) > MAX_SHARDS:
                yield (f"ensembles.shard_size: {size!r} is invalid: case {k} of the {variant} "
                       f"variant would have {math.ceil(count / size)} shards (accepted: at "
                       f"most {MAX_SHARDS}, the four digits of shard_NNNN.nc)")
    for k, case in enumerate(ens["cases"]):
        dt = float(case["thesis_dt"])
        if not _whole_multiple(interval, dt):
            yield (f"ensembles.cases[{k}].thesis_dt: {dt!r} is invalid: save_interval "
                   f"({interval}) must be a whole number of steps, at most "
                   f"{MAX_STEPS:.0f}")
        m = case.get("thesis_fibres")
        if m is not None and (m > n or (paired and m % 2)):
            yield (f"ensembles.cases[{k}].thesis_fibres: {m!r} is invalid: it must be at most "
                   f"n_fibres ({n})" + (" and even (mirror pairs)" if paired else ""))
    units = n // 2 if paired else n
    part = config.get("processed_part")
    if isinstance(part, Mapping):
        groups = int(part["jackknife_groups"])
        if groups > units or units % groups:
            yield (f"processed_part.jackknife_groups: {groups!r} is invalid: it must divide the "
                   f"{units} independent {'pairs' if paired else 'fibres'} of the ensemble")
    wanted = {"fig_3_5.stiffness": [(config.get("fig_3_5") or {}).get("stiffness")],
              "fig_4_5.stiffness": (config.get("fig_4_5") or {}).get("stiffness") or [],
              "processed_part.stiffness": [(part or {}).get("stiffness")],
              "fig_drift_orientation.stiffness":
                  (config.get("fig_drift_orientation") or {}).get("stiffness") or []}
    for field, values in wanted.items():
        for value in values:
            if value is not None and float(value) not in stiffnesses:
                yield (f"{field}: {value!r} is invalid: it must be the stiffness of one of "
                       f"ensembles.cases {stiffnesses}")


@_section_check("fig_beads_per_rod")
def _beads_errors(sec: Mapping[str, Any], config: Mapping[str, Any]) -> Iterator[str]:
    """Every ``fig_beads_per_rod.beads`` divides its aspect ratio (Nr = ar / N)."""
    ar = int(sec["aspect_ratio"])
    for k, N in enumerate(sec["beads"]):
        if ar % int(N):
            yield (f"fig_beads_per_rod.beads[{k}]: {N!r} is invalid: it must divide "
                   f"aspect_ratio ({ar}), the fibre being Nr = aspect_ratio / N rods")


def _numerics_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """Cross-field checks of ``numerics.stability_map``."""
    smap = config["numerics"]["stability_map"]
    if smap["smallest_step"] > smap["largest_step"]:
        yield (f"numerics.stability_map.smallest_step: {smap['smallest_step']!r} is invalid: "
               f"it must be at most largest_step ({smap['largest_step']!r})")
    if smap["long_Nr"] not in smap["Nr"]:
        yield (f"numerics.stability_map.long_Nr: {smap['long_Nr']!r} is invalid: it must be "
               f"one of numerics.stability_map.Nr {smap['Nr']}")


def _results_errors(config: Mapping[str, Any]) -> Iterator[str]:
    """``results`` is a folder name without control characters (line breaks, tabs, NUL),
    which Snakemake's job lines and the shell would split or cut."""
    results = str(config["results"])
    bad = sorted({f"#x{ord(c):02x}" for c in results if ord(c) < 0x20 or ord(c) == 0x7F})
    if bad:
        yield (f"results: {results!r} is invalid: it holds the control character(s) "
               f"{', '.join(bad)} (accepted: a folder name of printable characters)")


def validate_config(config: Mapping[str, Any]) -> None:
    """Check a merged configuration; raise :class:`ConfigError` listing every problem."""
    if not isinstance(config, Mapping):
        raise ConfigError(f"configuration must be a mapping, not {type(config).__name__}")
    problems = list(_non_finite(config, []))
    problems += _schema_errors(config, load_schema())
    if not problems:  # cross-field checks assume the types are right
        problems += list(_grid_errors(config))
        problems += list(_integrator_errors(config))
        problems += list(_stability_map_errors(config))
        problems += list(_validation_errors(config))
        problems += list(_shear_errors(config))
        problems += list(_drag_validation_errors(config))
        problems += list(_ensemble_errors(config))
        problems += list(_numerics_errors(config))
        problems += list(_beads_errors(config))
        problems += list(_results_errors(config))
    if problems:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(problems))


def section_hash(section: Any) -> str:
    """SHA-256 of a configuration section in canonical JSON (sorted keys)."""
    blob = json.dumps(section, sort_keys=True, separators=(",", ":")).encode()
    return hashlib.sha256(blob).hexdigest()
