"""Artifacts are written atomically, carry provenance, and damaged ones are named."""

from __future__ import annotations

import json
import os
import stat

import numpy as np
import pytest
import xarray as xr

from fibrepro.artifacts import ArtifactError, read_dataset, write_dataset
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
