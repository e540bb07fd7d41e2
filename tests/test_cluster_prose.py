"""The cluster how-to's shard times are those of the committed ensemble build.

``book/howto_cluster.md`` states the range of the mean shard time over the (variant,
stiffness) pairs of ``benchmarks/results/ensemble_build.md`` (its shard time over its
shard count, rounded to seconds). ``tests/test_prose_numbers.py`` would accept those
digits wherever any configuration value happens to print the same, so the range is
computed here from the table's rows and read from the page's sentences.
"""

from __future__ import annotations

import re

from tests.conftest import ROOT

TABLE = ROOT / "benchmarks" / "results" / "ensemble_build.md"
PAGE = ROOT / "book" / "howto_cluster.md"


def mean_shard_times() -> list[float]:
    """Seconds per shard job of every row of the committed build's table (its job time
    cell prints ``"<s> s = <ru> ru"``)."""
    out = []
    for line in TABLE.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) == 8 and cells[2].isdigit():
            out.append(float(cells[4].split(" s = ")[0]) / int(cells[2]))
    return out


def test_the_table_has_every_ensemble():
    assert len(mean_shard_times()) == 8


def test_the_page_states_the_range_of_mean_shard_times():
    times = mean_shard_times()
    low, high = f"{min(times):.0f}", f"{max(times):.0f}"
    assert (low, high) == ("23", "104")
    stated = re.findall(r"(\d+) to (\d+) s on one core", PAGE.read_text(encoding="utf-8"))
    assert stated == [(low, high)] * 2
