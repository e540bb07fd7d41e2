"""Artifacts are written atomically, carry provenance, and damaged ones are named."""

from __future__ import annotations

import errno
import io
import json
import os
import socket
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from fibrepro.artifacts import (
    REMOVE_DAMAGED_ENV,
    ArtifactError,
    is_truncated,
    read_dataset,
    recorded_length,
    remove_damaged,
    write_dataset,
)
from fibrepro.provenance import provenance_attrs


def _dataset(**config) -> xr.Dataset:
    x = np.linspace(0.0, 1.0, 5)
    return xr.Dataset(
        {"y": ("x", x**2, {"units": "1", "long_name": "square"})},
        coords={"x": ("x", x, {"units": "1", "long_name": "abscissa"})},
        attrs=provenance_attrs(config or {"section": {"a": 1}}, method="test"),
    )


def test_round_trip_keeps_data_units_and_provenance(tmp_path):
    path = write_dataset(_dataset(), tmp_path / "sub" / "a.nc")
    ds = read_dataset(path, variables=("y",))
    np.testing.assert_array_equal(ds["y"].values, np.linspace(0, 1, 5) ** 2)
    assert ds["y"].attrs["units"] == "1"
    assert json.loads(ds.attrs["config"]) == {"section": {"a": 1}}
    assert json.loads(ds.attrs["numerical_settings"]) == {"method": "test"}
    assert len(ds.attrs["config_sha256"]) == 64


def test_same_input_gives_identical_data_and_attributes(tmp_path):
    a = read_dataset(write_dataset(_dataset(), tmp_path / "a.nc"))
    b = read_dataset(write_dataset(_dataset(), tmp_path / "b.nc"))
    xr.testing.assert_identical(a, b)


def test_config_hash_changes_with_config():
    assert (_dataset(s={"a": 1}).attrs["config_sha256"]
            != _dataset(s={"a": 2}).attrs["config_sha256"])


def test_refuses_to_write_without_provenance_or_units(tmp_path):
    ds = _dataset()
    ds.attrs.pop("git_commit")
    with pytest.raises(ArtifactError, match="provenance"):
        write_dataset(ds, tmp_path / "a.nc")
    ds = _dataset()
    ds["z"] = ("x", np.zeros(5))
    with pytest.raises(ArtifactError, match="'z'"):
        write_dataset(ds, tmp_path / "a.nc")
    assert not list(tmp_path.iterdir())


def test_failed_write_leaves_old_file_and_no_temporary(tmp_path, monkeypatch):
    path = write_dataset(_dataset(), tmp_path / "a.nc")
    before = path.read_bytes()

    def explode(self, *args, **kwargs):
        raise KeyboardInterrupt("killed mid-write")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", explode)
    with pytest.raises(KeyboardInterrupt):
        write_dataset(_dataset(s={"b": 2}), path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["a.nc"]


def test_missing_truncated_and_foreign_files_are_named(tmp_path):
    with pytest.raises(ArtifactError, match=r"nope\.nc does not exist"):
        read_dataset(tmp_path / "nope.nc")
    path = write_dataset(_dataset(), tmp_path / "a.nc")
    data = path.read_bytes()
    truncated = tmp_path / "truncated.nc"
    truncated.write_bytes(data[: len(data) // 2])
    with pytest.raises(ArtifactError, match=r"truncated\.nc is corrupt or truncated"):
        read_dataset(truncated)
    garbage = tmp_path / "garbage.nc"
    garbage.write_text("not a netCDF file")
    with pytest.raises(ArtifactError, match=r"garbage\.nc"):
        read_dataset(garbage)
    plain = tmp_path / "plain.nc"
    xr.Dataset({"y": ("x", np.zeros(3))}).to_netcdf(plain)
    with pytest.raises(ArtifactError, match="lacks provenance"):
        read_dataset(plain)
    with pytest.raises(ArtifactError, match="lacks variables"):
        read_dataset(path, variables=("E11",))


def test_artifacts_are_readable_by_the_group_like_any_file(tmp_path):
    """Not the 0600 of the temporary file: a shared cluster folder needs group read."""
    umask = os.umask(0o022)
    try:
        path = write_dataset(_dataset(), tmp_path / "a.nc")
    finally:
        os.umask(umask)
    assert stat.S_IMODE(path.stat().st_mode) == 0o644


# ------------------------------------------------------------------ integrity (issue 18)

def test_every_dimensioned_variable_carries_a_checksum(tmp_path):
    import netCDF4

    path = write_dataset(_dataset(), tmp_path / "a.nc")
    with netCDF4.Dataset(path) as nc:
        assert all(nc[v].filters()["fletcher32"] for v in nc.variables if nc[v].ndim)


def _flip_a_data_bit(path, ds) -> None:
    """Flip one bit inside the stored values of ``y`` (found by their bytes)."""
    data = bytearray(path.read_bytes())
    start = data.find(ds["y"].values.astype("<f8").tobytes())
    assert start > 0
    data[start + 8 * 3 + 6] ^= 0x10  # an exponent bit of y[3]
    path.write_bytes(bytes(data))


def test_a_flipped_bit_in_the_data_is_detected_and_removed_in_a_workflow(tmp_path,
                                                                           monkeypatch):
    ds = _dataset()
    path = write_dataset(ds, tmp_path / "a.nc")
    _flip_a_data_bit(path, ds)
    with pytest.raises(ArtifactError, match=r"a\.nc is corrupt or truncated .*delete it"):
        read_dataset(path)
    assert path.exists()  # outside a workflow only named
    monkeypatch.setenv(REMOVE_DAMAGED_ENV, "1")
    with pytest.raises(ArtifactError, match=r"a\.nc is corrupt .*removed it; rerun"):
        read_dataset(path)
    assert not path.exists()


def test_truncated_artifacts_are_found_and_removed_whatever_their_mtime(tmp_path):
    good = write_dataset(_dataset(), tmp_path / "good.nc")
    bad = write_dataset(_dataset(), tmp_path / "bad.nc")
    stamp = bad.stat().st_mtime
    bad.write_bytes(bad.read_bytes()[:-100])
    os.utime(bad, (stamp, stamp))  # the old modification time: Snakemake sees nothing new
    assert recorded_length(good) == good.stat().st_size
    assert not is_truncated(good) and is_truncated(bad)
    report = io.StringIO()
    assert remove_damaged([good, bad, tmp_path / "absent.nc"], report=report) == [bad]
    assert good.exists() and not bad.exists()
    assert f"removed the damaged artifact {bad}" in report.getvalue()


def test_a_killed_writers_temporary_file_is_removed_by_the_next_write(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    pid = int(dead.stdout)
    host = socket.gethostname().replace(".", "_")
    stale = tmp_path / f".a.nc.{host}.{pid}.x1y2.tmp"
    live = tmp_path / f".a.nc.{host}.{os.getpid()}.z3.tmp"  # a writer that still runs
    foreign = tmp_path / f".a.nc.otherhost.{pid}.q.tmp"  # another machine's
    for tmp in (stale, live, foreign):
        tmp.write_bytes(b"partial")
    write_dataset(_dataset(), tmp_path / "a.nc")
    assert not stale.exists() and live.exists() and foreign.exists()


@pytest.mark.parametrize("values", [[1.0, np.inf, 2.0], [np.nan, np.nan, np.nan]],
                         ids=["infinity", "all-nan"])
def test_non_finite_data_is_refused(tmp_path, values):
    ds = _dataset()
    ds["bad"] = ("z", np.array(values), {"units": "1", "long_name": "bad"})
    with pytest.raises(ArtifactError, match=r"variables \['bad'\] hold an infinity or no "
                                            "finite value"):
        write_dataset(ds, tmp_path / "a.nc")
    assert not list(tmp_path.iterdir())


def test_some_nan_is_allowed(tmp_path):
    """Missing entries (e.g. a fibre that went unstable) are NaN in a finite variable."""
    ds = _dataset()
    ds["partly"] = ("z", np.array([1.0, np.nan]), {"units": "1", "long_name": "partly"})
    write_dataset(ds, tmp_path / "a.nc")


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only folders")
def test_read_only_folder_is_one_line_naming_the_path(tmp_path):
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o555)
    try:
        with pytest.raises(ArtifactError) as info:
            write_dataset(_dataset(), folder / "a.nc")
    finally:
        folder.chmod(0o755)
    assert str(folder / "a.nc") in str(info.value) and "\n" not in str(info.value)


@pytest.mark.parametrize(("code", "words"), [(errno.ENOSPC, "the disk is full"),
                                             (errno.EROFS, "the file system is read-only"),
                                             (errno.EACCES, "permission denied")])
def test_write_failures_are_one_line_naming_the_path(tmp_path, monkeypatch, code, words):
    def fail(self, *args, **kwargs):
        raise OSError(code, os.strerror(code))

    monkeypatch.setattr(xr.Dataset, "to_netcdf", fail)
    with pytest.raises(ArtifactError) as info:
        write_dataset(_dataset(), tmp_path / "a.nc")
    message = str(info.value)
    assert message.startswith(f"cannot write artifact {tmp_path / 'a.nc'}: {words}")
    assert "\n" not in message
    assert not list(tmp_path.iterdir())


def test_netcdf_hdf_error_on_write_is_named(tmp_path, monkeypatch):
    """netCDF4 reports a full disk as RuntimeError('NetCDF: HDF error')."""
    def fail(self, *args, **kwargs):
        raise RuntimeError("NetCDF: HDF error")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", fail)
    with pytest.raises(ArtifactError, match=r"cannot write artifact .*a\.nc: NetCDF: HDF "
                                            r"error \(is the disk of .* full\?\)"):
        write_dataset(_dataset(), tmp_path / "a.nc")


def test_unwritable_folder_names_the_nearest_existing_parent(tmp_path, monkeypatch):
    from fibrepro.artifacts import unwritable_folder

    assert unwritable_folder(tmp_path / "new" / "deeper") is None
    monkeypatch.setattr(os, "access", lambda path, mode: Path(path) != tmp_path)
    assert unwritable_folder(tmp_path / "new" / "deeper") == tmp_path
