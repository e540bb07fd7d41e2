"""Smoke test of benchmarks/skip_work.py: its quick mode runs, writes its files, and every
saving gives the same answer as the work it skips. Timings are not checked."""

from __future__ import annotations

import json
import os
import subprocess
import sys

from tests.conftest import ROOT


def test_skip_work_quick_mode_agrees_and_writes_its_files(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg", "PYTHONPATH": str(ROOT)}
    run = subprocess.run([sys.executable, "-m", "benchmarks.skip_work", "--quick", "--out",
                          str(tmp_path)], capture_output=True, text=True, cwd=ROOT, env=env,
                         timeout=300)
    assert run.returncode == 0, run.stderr[-4000:]
    record = json.loads((tmp_path / "skip_work.json").read_text(encoding="utf-8"))
    markdown = (tmp_path / "skip_work.md").read_text(encoding="utf-8")
    assert record["quick"] is True
    assert record["reference_fibre_steps_per_s"] > 0  # benchmarks/reference.py, same run
    assert "Reference speed " in markdown and " ru = the time of " in markdown
    rows = record["rows"]
    savings = {r["saving"].split(".")[0] for r in rows}
    assert savings == {"1", "2", "3", "4", "5"}
    for r in rows:
        assert r["agrees"], r
        for name, check in r["checks"].items():
            assert check["max_difference"] <= check["tolerance"], (r["compared"], name)
    # every saving but the shared ensembles (one file per case, read by every figure that
    # needs it, by construction) is checked numerically
    unchecked = [r["compared"] for r in rows if not r["checks"]]
    assert all(c.startswith("ensemble ") and " read by " in c for c in unchecked), unchecked
    assert "| saving | what is compared | measure | with | without | ratio | agreement |" \
        in markdown
    assert "DISAGREES" not in markdown and "Quick mode" in markdown
    assert len([line for line in markdown.splitlines() if line.startswith("| ")]) \
        == len(rows) + 1
