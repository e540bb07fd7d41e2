"""The README's rebuild time is the committed measurement's.

``README.md`` states the full rebuild's wall time (in minutes and seconds), the host, its
reference speed and the time in reference units, which
``benchmarks/results/ensemble_build.md`` holds (``python -m benchmarks.ensemble_build``).
The README is not a book page, so ``tests/test_prose_numbers.py`` does not read it: this
test fails when the table is remeasured and the README is not.
"""

from __future__ import annotations

import re

from tests.conftest import ROOT

TABLE = (ROOT / "benchmarks" / "results" / "ensemble_build.md").read_text(encoding="utf-8")
README = (ROOT / "README.md").read_text(encoding="utf-8")


def measured() -> dict[str, str]:
    """The table's wall time (min, s, ru), host and reference speed, as it prints them."""
    wall = re.search(r"Wall time \*\*([\d.]+) min\*\* \((\d+) s = ([\d.]+) ru\)", TABLE)
    host = re.search(r"ensemble_build` on (.+?) \(\d+ cores\), `snakemake --cores 2 all`",
                     TABLE)
    speed = re.search(r"Reference speed ([\d.e+]+) fibre-steps/s", TABLE)
    assert wall and host and speed, "the table's sentences changed: update this test"
    return {"min": wall[1], "s": wall[2], "ru": wall[3], "host": host[1],
            "speed": f"{float(speed[1]):.3g}"}


def test_the_table_is_of_the_full_build():
    assert "`snakemake --cores 2 all` from an empty results folder" in TABLE


def test_the_readme_states_the_measured_rebuild():
    m = measured()
    row = (f"| {m['s']} s ({m['min']} min) on \"{m['host']}\" (2 cores, idle; "
           f"`benchmarks/results/ensemble_build.md`) | {m['speed']} (same process, after the "
           f"build) | {m['ru']} | {m['ru']} x 10^6 / S s |")
    assert row in README
    assert f"The first `./repro build` took\n{m['min']} min" in README
    assert f"the book in {m['min']} min ({m['s']} s)" in README
