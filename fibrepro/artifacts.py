"""Artifacts: xarray Datasets written to netCDF atomically and read back with checks.

Every artifact carries units and long names on its variables and the provenance of
:mod:`fibrepro.provenance` in its global attributes. Writing goes to a temporary file in
the destination folder, then ``os.replace``: an interrupted run leaves either the old file
or none, never half a file; the temporary files of killed writers (named after their host
and process) are removed by the next write of the same artifact.

Integrity: every variable with a dimension is stored with HDF5's Fletcher-32 checksum,
which the library checks on every read, and HDF5 records the file's length in its
superblock. A file that fails to read is removed by :func:`read_dataset` in a workflow
job (:data:`REMOVE_DAMAGED_ENV`) after naming it, so that a rerun regenerates it, and
:func:`remove_damaged` removes truncated artifacts (length short of the recorded one)
whatever their modification time.
"""

from __future__ import annotations

import errno
import os
import socket
import struct
import sys
import tempfile
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import xarray as xr

REQUIRED_ATTRS = ("fibrepro_version", "git_commit", "config", "config_sha256")
_HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


class ArtifactError(RuntimeError):
    """An artifact is missing, unreadable, truncated or lacks what the reader needs."""


class CorruptArtifactError(ArtifactError):
    """The file exists but cannot be read as netCDF (damaged or truncated)."""


def _temp_prefix(path: Path, pid: int | None = None) -> str:
    host = socket.gethostname().replace(".", "_")
    return f".{path.name}.{host}.{os.getpid() if pid is None else pid}."


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def remove_stale_temporaries(path: str | Path) -> list[Path]:
    """Remove the temporary files of ``path`` left by dead writers on this host."""
    path = Path(path)
    host_prefix = _temp_prefix(path, 0)[:-2]  # ".NAME.HOST."
    removed = []
    for tmp in path.parent.glob(f".{path.name}.*.tmp"):
        pid = tmp.name[len(host_prefix):].split(".", 1)[0]
        if tmp.name.startswith(host_prefix) and pid.isdigit() and not _alive(int(pid)):
            tmp.unlink(missing_ok=True)
            removed.append(tmp)
    return removed


#: attribute of a variable whose NaN is a value, not a failure: what a NaN there means
#: (e.g. "no step went unstable"); such a variable may hold no finite value at all
NAN_MEANS = "nan_means"


def _non_finite_variables(ds: xr.Dataset) -> list[str]:
    """Floating data variables that hold an infinity, or no finite value at all without a
    :data:`NAN_MEANS` attribute saying what their NaN stands for."""
    bad = []
    for name, var in ds.data_vars.items():
        if var.size and np.issubdtype(var.dtype, np.floating):
            values = np.asarray(var.values)
            empty = not np.isfinite(values).any() and NAN_MEANS not in var.attrs
            if np.isinf(values).any() or empty:
                bad.append(str(name))
    return bad


def _encoding(ds: xr.Dataset) -> dict[str, dict[str, bool]]:
    """Fletcher-32 for every variable that HDF5 can chunk (those with a dimension)."""
    return {str(name): {"fletcher32": True} for name, var in ds.variables.items() if var.ndim}


def _write_error(path: Path, err: OSError) -> ArtifactError:
    what = {errno.ENOSPC: "the disk is full", errno.EDQUOT: "the disk quota is exceeded",
            errno.EROFS: "the file system is read-only",
            errno.EACCES: "permission denied"}.get(err.errno or 0, err.strerror or str(err))
    return ArtifactError(f"cannot write artifact {path}: {what} ({path.parent})")


def write_dataset(ds: xr.Dataset, path: str | Path) -> Path:
    """Write ``ds`` to ``path`` as netCDF-4 with checksums, atomically.

    Refuses (:class:`ArtifactError` naming the path) a dataset without provenance, a
    variable without units or long name, a floating data variable with an infinity or
    without any finite value (unless its :data:`NAN_MEANS` attribute says what NaN means
    there), and a folder that cannot be written (full disk, read-only,
    no permission), in one line.
    """
    path = Path(path)
    missing = [a for a in REQUIRED_ATTRS if a not in ds.attrs]
    if missing:
        raise ArtifactError(f"refusing to write {path}: provenance attributes missing: {missing}")
    for name, var in ds.variables.items():
        if "units" not in var.attrs or "long_name" not in var.attrs:
            raise ArtifactError(f"refusing to write {path}: variable {name!r} needs units and "
                                "long_name attributes")
    bad = _non_finite_variables(ds)
    if bad:
        raise ArtifactError(f"refusing to write {path}: variables {bad} hold an infinity or "
                            "no finite value (an overflow or a failed computation upstream)")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(path)
        fd, tmp = tempfile.mkstemp(prefix=_temp_prefix(path), suffix=".tmp", dir=path.parent)
    except OSError as err:
        raise _write_error(path, err) from err
    os.close(fd)
    try:
        # mkstemp makes the file private (0600); an artifact gets the usual permissions
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        ds.to_netcdf(tmp, engine="netcdf4", format="NETCDF4", encoding=_encoding(ds))
        os.replace(tmp, path)
    except OSError as err:
        Path(tmp).unlink(missing_ok=True)
        raise _write_error(path, err) from err
    except RuntimeError as err:  # netCDF4 reports a full disk as "NetCDF: HDF error"
        Path(tmp).unlink(missing_ok=True)
        raise ArtifactError(f"cannot write artifact {path}: {err} (is the disk of "
                            f"{path.parent} full?)") from err
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def unwritable_folder(folder: str | Path) -> Path | None:
    """The folder (``folder`` or its nearest existing parent) where files cannot be
    created, or None when ``folder`` can be made and written."""
    here = Path(folder).absolute()
    while not here.exists() and here != here.parent:
        here = here.parent
    return None if os.access(here, os.W_OK | os.X_OK) else here


def recorded_length(path: str | Path) -> int | None:
    """The file length HDF5 recorded in the superblock (its end-of-file address).

    None when the file does not start with an HDF5 superblock of a version this reads.
    """
    with open(path, "rb") as handle:
        head = handle.read(96)
    if not head.startswith(_HDF5_SIGNATURE) or len(head) < 12:
        return None
    version = head[8]
    if version >= 2:  # signature, version, sizes of offsets and lengths, flags, 3 addresses
        size, start = head[9], 12
    elif version in (0, 1):  # 16 bytes of versions, sizes and B-tree constants (+4 in v1)
        size, start = head[13], 24 + (4 if version == 1 else 0)
    else:
        return None
    fmt = {4: "<I", 8: "<Q"}.get(size)
    offset = start + 2 * size  # base address, then free-space or extension address
    if fmt is None or len(head) < offset + size:
        return None
    return struct.unpack(fmt, head[offset:offset + size])[0]


def is_truncated(path: str | Path) -> bool:
    """True when ``path`` is shorter than HDF5 recorded or not an HDF5 file at all."""
    length = recorded_length(path)
    return length is None or Path(path).stat().st_size < length


def remove_damaged(paths: Iterable[str | Path], report=sys.stderr) -> list[Path]:
    """Remove every existing artifact of ``paths`` that :func:`is_truncated`; name each.

    A workflow calls this on its outputs before scheduling, so that a damaged file is
    regenerated whatever its modification time.
    """
    removed = []
    for path in map(Path, paths):
        if path.is_file() and is_truncated(path):
            path.unlink()
            removed.append(path)
            print(f"fibrepro: removed the damaged artifact {path} (truncated or not netCDF); "
                  "it will be regenerated", file=report)
    return removed


#: environment variable that makes :func:`read_dataset` remove a file it cannot read (the
#: Snakefile sets it for its jobs, so that a rerun regenerates the file)
REMOVE_DAMAGED_ENV = "FIBREPRO_REMOVE_DAMAGED"


def read_dataset(path: str | Path, variables: tuple[str, ...] = (),
                 remove: bool | None = None) -> xr.Dataset:
    """Load an artifact fully into memory, checking that it is complete.

    Raises :class:`ArtifactError` naming the file when it is missing, not netCDF, truncated,
    fails its checksums, lacks provenance (an attribute of ``REQUIRED_ATTRS`` absent or
    empty) or lacks one of ``variables``. With ``remove`` (default: the environment
    variable :data:`REMOVE_DAMAGED_ENV` is ``1``), a file that cannot be read (not netCDF,
    truncated, a checksum mismatch) is also removed, so that the rerun the message asks
    for regenerates it. ``TypeError`` for a ``path`` that is not a path or ``variables`` given
    as a single string.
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
        if remove is None:
            remove = os.environ.get(REMOVE_DAMAGED_ENV) == "1"
        done = hint
        if remove and path.is_file():
            path.unlink()
            done = "removed it; rerun snakemake to regenerate it"
        raise CorruptArtifactError(f"artifact {path} is corrupt or truncated ({err}); {done}"
                                   ) from err
    missing = [a for a in REQUIRED_ATTRS if not str(ds.attrs.get(a, "")).strip()]
    if missing:
        raise ArtifactError(f"artifact {path} lacks provenance {missing}; {hint}")
    absent = [v for v in variables if v not in ds.variables]
    if absent:
        raise ArtifactError(f"artifact {path} lacks variables {absent}; {hint}")
    return ds
