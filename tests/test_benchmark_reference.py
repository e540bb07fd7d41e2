"""The reference workload's unit conversion and report format (benchmarks/reference.py).
Speed itself is never checked: only arithmetic, formats and that the workload runs."""

from __future__ import annotations

import math

import pytest

from benchmarks import reference
from benchmarks.reference import Reference


def test_units_are_seconds_times_speed_over_a_million():
    # 884 s on a host that runs 2.58e5 fibre-steps/s: 884 * 2.58e5 = 2.28072e8 fibre-steps
    ref = Reference(2.58e5)
    assert ref.units(884.0) == pytest.approx(228.072, rel=1e-12)
    assert ref.seconds(1.0) == pytest.approx(1e6 / 2.58e5, rel=1e-12)


def test_a_time_in_ru_transfers_between_hosts_in_proportion_to_their_speed():
    fast, slow = Reference(2.5e5), Reference(5.0e4)  # the slow host 5x slower per core
    units = fast.units(900.0)
    assert slow.seconds(units) == pytest.approx(4500.0, rel=1e-12)
    assert fast.seconds(fast.units(123.4)) == pytest.approx(123.4, rel=1e-12)


def test_relative_speed_is_a_multiple_of_the_reference():
    assert Reference(2.0e5).relative(7.0e5) == pytest.approx(3.5, rel=1e-12)


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, math.inf])
def test_a_speed_that_is_not_positive_and_finite_is_refused(bad):
    with pytest.raises(ValueError, match="steps_per_second must be positive and finite"):
        Reference(bad)


@pytest.mark.parametrize(("seconds", "cell"), [
    (884.0, "884 s = 228 ru"),        # 884 * 2.58e5 / 1e6 = 228.07
    (0.31, "0.31 s = 0.08 ru"),        # 0.0800
    (12.345, "12.3 s = 3.19 ru"),      # 3.185
    (1650.0, "1650 s = 426 ru"),       # 425.7
])
def test_a_table_cell_gives_seconds_and_ru_to_three_figures(seconds, cell):
    assert Reference(2.58e5).both(seconds) == cell


def test_the_report_sentence_states_the_speed_the_workload_and_the_unit():
    text = Reference(2.58e5).sentence()
    assert text.startswith("Reference speed 2.58e+05 fibre-steps/s: ")
    assert "thesis variant, Nr = 30, one thread" in text
    assert "1 ru = the time of 1,000,000 of its fibre-steps = 3.88 s here." in text


def test_the_workload_runs_and_gives_a_reference():
    ref = reference.measure(n_steps=2000, repeats=1)
    assert isinstance(ref, Reference) and ref.steps_per_second > 0
