"""benchmarks.compare_artifacts: identical variables found, differences measured, one-sided
variables and files named (hand-made datasets with known differences)."""

from pathlib import Path

import numpy as np
import xarray as xr

from benchmarks.compare_artifacts import compare_folders, main


def _write(folder: Path, name: str, ds: xr.Dataset) -> None:
    (folder / name).parent.mkdir(parents=True, exist_ok=True)
    ds.to_netcdf(folder / name)


def _pair(tmp_path: Path) -> tuple[Path, Path]:
    old, new = tmp_path / "old", tmp_path / "new"
    x = xr.DataArray(np.array([1.0, np.nan, 4.0]), dims="k")
    base = xr.Dataset({"same": x, "moved": x, "gone": x, "label": ("k", ["a", "b", "c"])},
                      coords={"k": [0, 1, 2]})
    _write(old, "fig/a.nc", base)
    changed = base.drop_vars("gone").assign(
        moved=("k", np.array([1.5, np.nan, np.nan])), extra=x)
    _write(new, "fig/a.nc", changed)
    _write(old, "only_old.nc", base)
    return old, new


def test_each_variable_gets_its_status_and_the_differences_their_size(tmp_path):
    rows = {(r.file, r.name): r for r in compare_folders(*_pair(tmp_path))}
    assert rows[("fig/a.nc", "same")].status == "identical"
    assert rows[("fig/a.nc", "label")].status == "identical"
    assert rows[("fig/a.nc", "k")].status == "identical"
    moved = rows[("fig/a.nc", "moved")]
    # 1 -> 1.5: absolute 0.5, relative 0.5 / 1.5; 4 -> NaN is one NaN mismatch
    assert moved.status == "differs"
    assert moved.max_abs == 0.5
    assert np.isclose(moved.max_rel, 1 / 3)
    assert moved.nan_mismatch == 1
    assert rows[("fig/a.nc", "gone")].status == "old only"
    assert rows[("fig/a.nc", "extra")].status == "new only"
    assert rows[("only_old.nc", "*")].status == "old only"


def test_the_exit_status_says_whether_anything_differs(tmp_path, capsys):
    old, new = _pair(tmp_path)
    assert main([str(old), str(new)]) == 1
    assert "| fig/a.nc | moved | data | differs | 0.5 |" in capsys.readouterr().out
    assert main([str(old), str(old)]) == 0
