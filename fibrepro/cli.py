"""Command line: ``fibrepro validate-config``, ``compute``, ``render``, ``stage-book``.

Snakemake's rules call the same functions through ``workflow/scripts``; the CLI is for
using a single step by hand, e.g. ``fibrepro compute fig_4_7 -c config/config.yaml -o x.nc``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from fibrepro.artifacts import ArtifactError, read_dataset, write_dataset
from fibrepro.config import ConfigError, load_config, validate_config
from fibrepro.figures import FIGURES, figure_module


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fibrepro", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    v = sub.add_parser("validate-config", help="check config files against the schema")
    v.add_argument("configs", nargs="+", type=Path, help="YAML files, merged left to right")
    c = sub.add_parser("compute", help="compute the artifact (netCDF) of one figure")
    c.add_argument("figure", choices=sorted(FIGURES))
    c.add_argument("-c", "--config", nargs="+", type=Path, default=[Path("config/config.yaml")])
    c.add_argument("-o", "--out", type=Path, required=True, help="netCDF file to write")
    r = sub.add_parser("render", help="draw one figure from its artifact")
    r.add_argument("figure", choices=sorted(FIGURES))
    r.add_argument("artifact", type=Path)
    r.add_argument("out", nargs="+", help="image files (format from suffix: .png, .svg, .pdf)")
    s = sub.add_parser("stage-book", help="assemble the book sources with figures and tables")
    s.add_argument("--book", type=Path, default=Path("book"))
    s.add_argument("--results", type=Path, default=Path("results"))
    s.add_argument("--out", type=Path, required=True)
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "validate-config":
            validate_config(load_config(*args.configs))
            print("configuration valid")
        elif args.command == "compute":
            config = load_config(*args.config)
            validate_config(config)
            module = figure_module(args.figure)
            if hasattr(module, "ensembles_needed"):
                raise ValueError(f"figure: {args.figure} is an ensemble figure, made from the "
                                 "merged ensembles of the workflow: build it with "
                                 f"'snakemake --cores 2 {args.figure}'")
            write_dataset(module.compute(config), args.out)
        elif args.command == "render":
            bad = [o for o in args.out if Path(o).suffix not in {".png", ".svg", ".pdf"}]
            if bad:
                raise ValueError(f"out: unsupported image suffix in {bad} (accepted: .png, "
                                 ".svg, .pdf)")
            ds = read_dataset(args.artifact)
            try:
                figure_module(args.figure).render(ds, args.out)
            except KeyError as err:  # xarray's lookup of a variable the artifact lacks
                raise ArtifactError(f"artifact {args.artifact} is not a {args.figure} "
                                    f"artifact: {err.args[0] if err.args else err}") from err
        elif args.command == "stage-book":
            from fibrepro.book import stage_book

            stage_book(args.book, args.results, args.out)
    except (ConfigError, ArtifactError, ValueError, OSError) as err:
        print(f"fibrepro {args.command}: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
