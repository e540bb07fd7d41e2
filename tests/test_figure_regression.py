"""Figure-level regression: the data behind each figure against a frozen, independent baseline.

The baselines in tests/baselines/ were made by make_baselines.py from implementations
other than the ones the figures use (Mori-Tanaka from full tensors; a quadrature of the
rotated compliance), on the grids of config/ci.yaml. The unit tests show the two routes
agree to round-off, so the tolerance here is 1e-10 relative: far above round-off (~1e-14)
and far below any physical change (a wrong sign or factor moves these values by >= 1e-3).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from fibrepro.artifacts import read_dataset

pytestmark = pytest.mark.workflow
BASELINES = Path(__file__).resolve().parent / "baselines"
RTOL = 1e-10
CASES = {"fig_4_7": "aspect_ratio", "fig_4_8": "A_over_L"}


def _baseline(name: str) -> dict[str, np.ndarray]:
    with open(BASELINES / f"{name}.csv", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


@pytest.mark.parametrize("name", sorted(CASES))
def test_artifact_matches_independent_baseline(build, name):
    ds = read_dataset(build / "results" / name / f"{name}.nc")
    base = _baseline(name)
    coord = CASES[name]
    np.testing.assert_allclose(ds[coord].values, base[coord], rtol=1e-14, atol=1e-15,
                               err_msg="config/ci.yaml grid changed: rerun make_baselines.py")
    for var in ("E11_over_Em", "E22_over_Em", "nu12"):
        np.testing.assert_allclose(ds[var].values, base[var], rtol=RTOL, err_msg=var)


def test_listing_nu12_differs_from_baseline(build):
    """The Appendix B listing's nu12 (fibre Poisson ratio where Vf belongs) is off."""
    ds = read_dataset(build / "results" / "fig_4_7" / "fig_4_7.nc")
    base = _baseline("fig_4_7")
    assert np.max(np.abs(ds["nu12_thesis_listing"].values / base["nu12"] - 1)) > 1e-3
