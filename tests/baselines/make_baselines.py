"""Regenerate the figure-regression baselines from the *independent* implementations.

The baselines are not today's output of the code under test. Fig. 4.7's comes from the
Mori-Tanaka stiffness assembled from full tensors (Eqs. 2.95, 2.99, 2.105) instead of the
Tandon-Weng closed form the figure plots; Fig. 4.8's from the lamina compliance rotated
and averaged over one wavelength by adaptive quadrature, starting from that same
Mori-Tanaka lamina, instead of the Hsiao-Daniel closed form. Both are evaluated on the
grids of config/ci.yaml, the profile the workflow tests build.

    python tests/baselines/make_baselines.py
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from fibrepro.config import load_config
from fibrepro.figures.common import linear_grid, log_grid, materials
from fibrepro.micromechanics import (
    Constituents,
    mori_tanaka_stiffness,
    orthotropic_constants,
    wavy_compliance_numerical,
)

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def _write(path: Path, header: list[str], rows: list[list[float]]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as handle:
        out = csv.writer(handle)
        out.writerow(header)
        out.writerows([[repr(float(v)) for v in row] for row in rows])


def main() -> None:
    config = load_config(ROOT / "config" / "config.yaml", ROOT / "config" / "ci.yaml")
    mat = materials(config)
    Em = mat["Em"]
    rows = []
    for ar in log_grid(config["fig_4_7"]["aspect_ratio"]):
        S = np.linalg.inv(mori_tanaka_stiffness(Constituents(ar=ar, **mat)))
        rows.append([ar, 1 / S[0, 0] / Em, 1 / S[1, 1] / Em, -S[0, 1] / S[0, 0]])
    _write(HERE / "fig_4_7.csv", ["aspect_ratio", "E11_over_Em", "E22_over_Em", "nu12"], rows)

    S_lamina = np.linalg.inv(mori_tanaka_stiffness(
        Constituents(ar=config["fig_4_8"]["aspect_ratio"], **mat)))
    rows = []
    for a_over_l in linear_grid(config["fig_4_8"]["A_over_L"]):
        c = orthotropic_constants(wavy_compliance_numerical(S_lamina, a_over_l))
        rows.append([a_over_l, c.E_x / Em, c.E_y / Em, c.nu_xy])
    _write(HERE / "fig_4_8.csv", ["A_over_L", "E11_over_Em", "E22_over_Em", "nu12"], rows)


if __name__ == "__main__":
    main()
