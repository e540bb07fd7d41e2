"""Smoke test of benchmarks/work_precision_figures.py: its quick mode runs, writes its files,
and Radau's error in R/L falls as its tolerance tightens. Timings are not checked."""

from __future__ import annotations

import csv
import math
import os
import subprocess
import sys
from itertools import pairwise

from tests.conftest import ROOT


def test_work_precision_figures_quick_mode(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": str(ROOT)}
    run = subprocess.run([sys.executable, "-m", "benchmarks.work_precision_figures", "--quick",
                          "--out", str(tmp_path)], capture_output=True, text=True, cwd=ROOT,
                         env=env, timeout=300)
    assert run.returncode == 0, run.stderr[-4000:]
    with open(tmp_path / "work_precision_figures.csv", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    markdown = (tmp_path / "work_precision_figures.md").read_text(encoding="utf-8")

    cases = {r["case"] for r in rows}
    single = sorted(c for c in cases if c.startswith("fig_4_3"))
    ensembles = sorted(c for c in cases if c.startswith("ensemble"))
    assert len(single) == 3 and len(ensembles) == 2, cases
    for r in rows:
        assert r["status"] in ("ok", "unstable", "reference"), r
        measures = ("error_RL", "error_waviness") if r["case"] in single else ("error_aij",)
        for m in measures:
            if r["status"] == "ok":  # an error for every run that finished, never NaN
                assert r[m] != "" and math.isfinite(float(r[m])), (r, m)
            else:  # none for a reference or a run that blew up
                assert r[m] == "", (r, m)
        if r["status"] != "unstable":
            assert float(r["seconds"]) > 0, r

    # Radau's error in R/L falls as the tolerance tightens, for every fibre of Fig. 4.3
    for case in single:
        radau = sorted((r for r in rows if r["case"] == case and r["method"] == "radau"
                        and r["status"] == "ok"), key=lambda r: -float(r["value"]))
        assert len(radau) >= 2, case
        errors = [float(r["error_RL"]) for r in radau]
        assert all(b < a for a, b in pairwise(errors)), (case, errors)
        # and each variant has its explicit runs, the thesis variant's against its own limit
        for variant in ("corrected", "thesis"):
            assert any(r["case"] == case and r["variant"] == variant
                       and r["method"] == "explicit" for r in rows), (case, variant)

    assert "Quick mode" in markdown
    for heading in ("### Single fibres", "### Small ensembles", "### Speed-up at equal error"):
        assert heading in markdown
    assert "Monte Carlo standard error" in markdown
    table = [line for line in markdown.splitlines() if line.startswith("| fig_4_3")
             or line.startswith("| ensemble")]
    speed_up_rows = sum(2 * 4 for _ in single) + sum(2 for _ in ensembles)
    assert len(table) == len(rows) + speed_up_rows
