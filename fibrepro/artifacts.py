"""Artifacts: xarray Datasets written to netCDF atomically and read back with checks.

Every artifact carries units and long names on its variables and the provenance of
:mod:`fibrepro.provenance` in its global attributes. Writing goes to a temporary file in
the destination folder, then ``os.replace``: an interrupted run leaves either the old file
or none, never half a file.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import xarray as xr

REQUIRED_ATTRS = ("fibrepro_version", "git_commit", "config", "config_sha256")


class ArtifactError(RuntimeError):
    """An artifact is missing, unreadable, truncated or lacks what the reader needs."""


class CorruptArtifactError(ArtifactError):
    """The file exists but cannot be read as netCDF (damaged or truncated)."""


def write_dataset(ds: xr.Dataset, path: str | Path) -> Path:
    """Write ``ds`` to ``path`` as netCDF-4, atomically."""
    path = Path(path)
    missing = [a for a in REQUIRED_ATTRS if a not in ds.attrs]
    if missing:
        raise ArtifactError(f"refusing to write {path}: provenance attributes missing: {missing}")
    for name, var in ds.variables.items():
        if "units" not in var.attrs or "long_name" not in var.attrs:
            raise ArtifactError(f"refusing to write {path}: variable {name!r} needs units and "
                                "long_name attributes")
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        # mkstemp makes the file private (0600); an artifact gets the usual permissions
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4")
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def read_dataset(path: str | Path, variables: tuple[str, ...] = ()) -> xr.Dataset:
    """Load an artifact fully into memory, checking that it is complete.

    Raises :class:`ArtifactError` naming the file when it is missing, not netCDF, truncated,
    lacks provenance (an attribute of ``REQUIRED_ATTRS`` absent or empty) or lacks one of
    ``variables``; the message says how to regenerate it. ``TypeError`` for a ``path`` that
    is not a path or ``variables`` given as a single string.
    """
    if not isinstance(path, str | os.PathLike):
        raise TypeError(f"path must be a str or os.PathLike, got {type(path).__name__}")
    if isinstance(variables, str):
        raise TypeError(f"variables must be a tuple of variable names, not the str "
                        f"{variables!r}")
    path = Path(path)
    hint = "delete it and rerun snakemake to regenerate it"
    if not path.exists():
        raise ArtifactError(f"artifact {path} does not exist; run snakemake to make it")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except Exception as err:  # netCDF4/HDF5 raise several unrelated types for damaged files
        raise CorruptArtifactError(f"artifact {path} is corrupt or truncated ({err}); {hint}"
                                   ) from err
    missing = [a for a in REQUIRED_ATTRS if not str(ds.attrs.get(a, "")).strip()]
    if missing:
        raise ArtifactError(f"artifact {path} lacks provenance {missing}; {hint}")
    absent = [v for v in variables if v not in ds.variables]
    if absent:
        raise ArtifactError(f"artifact {path} lacks variables {absent}; {hint}")
    return ds
