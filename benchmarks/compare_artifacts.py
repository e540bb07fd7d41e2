"""Compare two results folders artifact by artifact: which data variables are identical.

    python -m benchmarks.compare_artifacts OLD_RESULTS NEW_RESULTS [--all] [--out FILE]

Every ``*.nc`` below either folder is paired by its path relative to the folder. For each
pair, every data variable and coordinate is compared with xarray: *identical* (same
dimensions, shape, dtype and values, NaN where the other has NaN), else the largest
absolute and relative difference over the elements both hold as finite numbers and the
number of elements whose NaN pattern differs. A variable or file on one side only is
listed as such. Prints a markdown table (only what is not identical unless ``--all``)
and a summary; exits 1 when anything differs, so that a script can check a refactoring
left the artifacts as they were. Not a test: it compares builds made elsewhere.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr


@dataclass(frozen=True)
class Row:
    """One compared variable: ``status`` is identical, differs, dims, old only or new only."""

    file: str
    name: str
    kind: str  # "data" or "coord"
    status: str
    max_abs: float = float("nan")
    max_rel: float = float("nan")
    nan_mismatch: int = 0


def _numeric(a: np.ndarray) -> bool:
    return np.issubdtype(a.dtype, np.number) or np.issubdtype(a.dtype, np.bool_)


def compare_arrays(old: xr.DataArray, new: xr.DataArray) -> tuple[str, float, float, int]:
    """``(status, max_abs, max_rel, nan_mismatch)`` of two variables (module docstring).

    The relative difference of two elements is ``|a - b| / max(|a|, |b|)`` (0 where both
    are 0).
    """
    if old.dims != new.dims or old.shape != new.shape:
        return "dims", float("nan"), float("nan"), 0
    a, b = np.asarray(old.values), np.asarray(new.values)
    if not (_numeric(a) and _numeric(b)):
        same = a.dtype == b.dtype and np.array_equal(a, b)
        return ("identical" if same else "differs"), float("nan"), float("nan"), 0
    if a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind in "fc"):
        return "identical", 0.0, 0.0, 0
    a64, b64 = a.astype(np.float64), b.astype(np.float64)
    nan_a, nan_b = np.isnan(a64), np.isnan(b64)
    both = np.isfinite(a64) & np.isfinite(b64)
    diff = np.abs(a64 - b64)[both]
    scale = np.maximum(np.abs(a64), np.abs(b64))[both]
    rel = np.divide(diff, scale, out=np.zeros_like(diff), where=scale > 0)
    return ("differs", float(diff.max(initial=0.0)), float(rel.max(initial=0.0)),
            int(np.count_nonzero(nan_a != nan_b)))


def compare_datasets(file: str, old: xr.Dataset, new: xr.Dataset) -> Iterator[Row]:
    """Rows for every data variable, then every coordinate, of either dataset."""
    for kind, old_vars, new_vars in (("data", old.data_vars, new.data_vars),
                                     ("coord", old.coords, new.coords)):
        for name in sorted(set(old_vars) | set(new_vars), key=str):
            if name not in new_vars:
                yield Row(file, str(name), kind, "old only")
            elif name not in old_vars:
                yield Row(file, str(name), kind, "new only")
            else:
                yield Row(file, str(name), kind, *compare_arrays(old[name], new[name]))


def compare_folders(old: Path, new: Path) -> list[Row]:
    """Rows for every artifact below ``old`` or ``new`` (a file on one side: one row)."""
    old_files = {p.relative_to(old).as_posix() for p in old.rglob("*.nc")}
    new_files = {p.relative_to(new).as_posix() for p in new.rglob("*.nc")}
    rows: list[Row] = []
    for file in sorted(old_files | new_files):
        if file not in new_files:
            rows.append(Row(file, "*", "file", "old only"))
        elif file not in old_files:
            rows.append(Row(file, "*", "file", "new only"))
        else:
            with xr.open_dataset(old / file) as a, xr.open_dataset(new / file) as b:
                rows.extend(compare_datasets(file, a.load(), b.load()))
    return rows


def table(rows: list[Row], everything: bool = False) -> str:
    """The rows as a markdown table (without the identical ones unless ``everything``)."""
    lines = ["| artifact | variable | kind | status | max abs diff | max rel diff | NaN "
             "mismatches |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if everything or r.status != "identical":
            lines.append(f"| {r.file} | {r.name} | {r.kind} | {r.status} | {r.max_abs:.3g} | "
                         f"{r.max_rel:.3g} | {r.nan_mismatch} |")
    return "\n".join(lines)


def summary(rows: list[Row]) -> str:
    """Counts of artifacts and of variables by status."""
    files = {r.file for r in rows}
    data = [r for r in rows if r.kind == "data"]
    same = sum(r.status == "identical" for r in data)
    return (f"{len(files)} artifacts; data variables: {same} of {len(data)} identical; "
            f"not identical: {sum(r.status != 'identical' for r in rows)} rows "
            "(data, coordinates, files on one side)")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path, help="results folder built before the change")
    parser.add_argument("new", type=Path, help="results folder built after it")
    parser.add_argument("--all", action="store_true", help="list the identical ones too")
    parser.add_argument("--out", type=Path, help="also write the table to this file")
    args = parser.parse_args(argv)
    for folder in (args.old, args.new):
        if not folder.is_dir():
            parser.error(f"{folder} is not a folder")
    rows = compare_folders(args.old, args.new)
    text = f"{table(rows, args.all)}\n\n{summary(rows)}\n"
    print(text, end="")
    if args.out is not None:
        args.out.write_text(text)
    return int(any(r.status != "identical" for r in rows))


if __name__ == "__main__":
    sys.exit(main())
