"""Command line: ``fibrepro validate-config``, ``preflight``, ``compute``, ``render``,
``stage-book``.

Snakemake's rules call the same functions through ``workflow/scripts``; the CLI is for
using a single step by hand, e.g. ``fibrepro compute fig_4_7 -c config/config.yaml -o x.nc``.
The package modules are imported by the command that needs them, so that ``--help`` and
``validate-config`` answer without loading the figures and their numba kernels.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

#: a ``--config`` key Snakemake accepts (snakemake.cli.parse_config)
_CONFIG_KEY = re.compile(r"[a-zA-Z_][\w-]*\w$")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fibrepro", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    v = sub.add_parser("validate-config", help="check config files against the schema")
    v.add_argument("configs", nargs="+", type=Path, help="YAML files, merged left to right")
    f = sub.add_parser("preflight", help="check the configuration of a snakemake command "
                       "line before it runs (./repro build)")
    f.add_argument("snakemake_args", nargs="*",
                   help="the arguments ./repro build passes to snakemake")
    c = sub.add_parser("compute", help="compute the artifact (netCDF) of one figure")
    c.add_argument("figure", help="figure name, e.g. fig_4_7")
    c.add_argument("-c", "--config", nargs="+", type=Path, default=[Path("config/config.yaml")])
    c.add_argument("-o", "--out", type=Path, required=True, help="netCDF file to write")
    r = sub.add_parser("render", help="draw one figure from its artifact")
    r.add_argument("figure", help="figure name, e.g. fig_4_7")
    r.add_argument("artifact", type=Path)
    r.add_argument("out", nargs="+", help="image files (format from suffix: .png, .svg, .pdf)")
    s = sub.add_parser("stage-book", help="assemble the book sources with figures and tables")
    s.add_argument("--book", type=Path, default=Path("book"))
    s.add_argument("--results", type=Path, default=Path("results"))
    s.add_argument("--out", type=Path, required=True)
    return p


def _snakemake_configs(args: list[str]) -> tuple[list[Path], list[str]]:
    """The ``--configfile`` files and ``--config`` entries of a snakemake command line."""
    files: list[Path] = []
    entries: list[str] = []
    target: list | None = None
    for arg in args:
        if arg.startswith("-"):
            name, _, value = arg.partition("=")
            target = (files if name in ("--configfile", "--configfiles") else
                      entries if name in ("--config", "-C") else None)
            if value and target is not None:
                target.append(Path(value) if target is files else value)
        elif target is files:
            files.append(Path(arg))
        elif target is entries:
            entries.append(arg)
    return files, entries


#: a word of a snakemake command line that names a figure's rule (``fig_4_7``,
#: ``fig_4_7_artifact``): no path, no suffix
_FIGURE_TARGET = re.compile(r"fig_\w+$")


def _figure_names() -> list[str]:
    """Every figure, as the registry finds them (``fibrepro/figures/fig_*.py``), unimported."""
    return sorted(p.stem for p in (Path(__file__).parent / "figures").glob("fig_*.py"))


def _unknown_figures(args: list[str]) -> list[str]:
    """The words of ``args`` that look like a figure's rule but name no figure."""
    names = set(_figure_names())
    rules = names | {f"{n}_artifact" for n in names}
    return [a for a in args if _FIGURE_TARGET.match(a) and a not in rules]


def _preflight(args: list[str]) -> list[str]:
    """Validate the configuration a snakemake command line would use; its warnings."""
    from fibrepro.config import ConfigError, load_config, validate_config
    from fibrepro.preflight import config_warnings

    unknown = _unknown_figures(args)
    if unknown:
        raise ConfigError(f"target {', '.join(map(repr, unknown))}: no such figure (accepted: "
                          f"{', '.join(_figure_names())}, each also as NAME_artifact; or "
                          "all, ensembles, validation, numerics, dt_check, or a file path)")
    files, entries = _snakemake_configs(args)
    for entry in entries:
        key = entry.partition("=")[0]
        if "=" not in entry or not _CONFIG_KEY.match(key):
            raise ConfigError(f"--config {entry!r} is invalid: give top-level key=value "
                              "pairs (a key like 'results'; for a nested value such as "
                              f"{key!r} write it in a YAML file passed with --configfile)")
    config = load_config(Path("config/config.yaml"), *files)
    validate_config(config)
    return config_warnings(config)


def _figure(name: str):
    from fibrepro.figures.registry import figure_module

    return figure_module(name)


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["preflight"] and not {"-h", "--help"} & set(argv[1:2]):
        # snakemake's options are not this parser's: pass them through unparsed, in order
        args = argparse.Namespace(command="preflight", snakemake_args=argv[1:])
    else:
        args = _parser().parse_args(argv)
    from fibrepro.config import ConfigError

    try:
        if args.command == "validate-config":
            from fibrepro.config import load_config, validate_config
            from fibrepro.preflight import config_warnings

            config = load_config(*args.configs)
            validate_config(config)
            for line in config_warnings(config):
                print(f"warning: {line}", file=sys.stderr)
            print("configuration valid")
        elif args.command == "preflight":
            for line in _preflight(args.snakemake_args):
                print(f"fibrepro: warning: {line}", file=sys.stderr)
        elif args.command == "compute":
            from fibrepro.artifacts import write_dataset
            from fibrepro.config import load_config, validate_config

            config = load_config(*args.config)
            validate_config(config)
            module = _figure(args.figure)
            if hasattr(module, "ensembles_needed"):
                raise ValueError(f"figure: {args.figure} is an ensemble figure, made from the "
                                 "merged ensembles of the workflow: build it with "
                                 f"'snakemake --cores 2 {args.figure}'")
            write_dataset(module.compute(config), args.out)
        elif args.command == "render":
            from fibrepro.artifacts import ArtifactError, read_dataset

            bad = [o for o in args.out
                   if Path(o).suffix.lower() not in {".png", ".svg", ".pdf"}]
            if bad:
                raise ValueError(f"out: unsupported image suffix in {bad} (accepted: .png, "
                                 ".svg, .pdf, any case)")
            ds = read_dataset(args.artifact)
            try:
                _figure(args.figure).render(ds, args.out)
            except KeyError as err:  # xarray's lookup of a variable the artifact lacks
                raise ArtifactError(f"artifact {args.artifact} is not a {args.figure} "
                                    f"artifact: {err.args[0] if err.args else err}") from err
        elif args.command == "stage-book":
            from fibrepro.book import stage_book

            stage_book(args.book, args.results, args.out)
    except Exception as err:
        # fibrepro.artifacts (numpy, xarray) is loaded only by the commands that read or
        # write artifacts, so its error class is looked up, not imported
        artifacts = sys.modules.get("fibrepro.artifacts")
        known = (ConfigError, ValueError, OSError) + (
            (artifacts.ArtifactError,) if artifacts else ())
        if not isinstance(err, known):
            raise
        print(f"fibrepro {args.command}: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
