"""The Performance page's build timeline (fibrepro.numerics.build_timeline): jobs put on
cores without overlap, bad records refused by name, the figure drawn."""

from __future__ import annotations

import itertools
import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs

from fibrepro.artifacts import ArtifactError
from fibrepro.numerics.build_timeline import lanes, read_timeline, render_build_timeline


@hs.composite
def schedules(draw):
    """Jobs run by a scheduler on ``cores`` cores: each core runs its jobs one after
    another, with gaps; returns (cores, starts, ends)."""
    cores = draw(hs.integers(1, 4))
    starts, ends = [], []
    for _ in range(cores):
        t = draw(hs.floats(0, 50))
        for _ in range(draw(hs.integers(0, 6))):
            t += draw(hs.floats(0, 20))  # idle before the job
            length = draw(hs.floats(0, 100))
            starts.append(t)
            ends.append(t + length)
            t += length
    return cores, starts, ends


@settings(max_examples=200, deadline=None)
@given(schedules())
def test_jobs_run_on_cores_land_on_cores_without_overlap(schedule):
    cores, starts, ends = schedule
    core = lanes(starts, ends, cores)
    assert len(core) == len(starts) and set(core) <= set(range(cores))
    for c in range(cores):
        mine = sorted((starts[i], ends[i]) for i in range(len(core)) if core[i] == c)
        for (_, end), (start, _) in itertools.pairwise(mine):
            assert start >= end


def test_a_job_that_starts_just_before_the_last_one_ends_shares_its_core():
    # a record that starts before the last one on its core ends still follows it there
    assert lanes([0.0, 9.5, 0.0], [10.0, 20.0, 30.0], 2) == [0, 0, 1]
    assert lanes([0.0, 10.0, 0.0], [10.0, 20.0, 30.0], 3) == [0, 2, 1]  # a core free longer


def test_lanes_refuse_inconsistent_jobs():
    with pytest.raises(ValueError, match="differ in length"):
        lanes([0.0], [], 1)
    with pytest.raises(ValueError, match="end at or after its start"):
        lanes([2.0], [1.0], 1)
    with pytest.raises(ValueError, match="cores must be at least 1"):
        lanes([0.0], [1.0], 0)


RECORD = {"host": "test host", "cores": 2, "wall_s": 70.0, "reference_speed": 2.5e5,
          "kinds": ["thesis shards", "figure artifacts", "book"],
          "jobs": [{"rule": "ensemble_shard", "kind": "thesis shards", "start": 1.0, "end": 50.0},
                   {"rule": "fig_3_1_artifact", "kind": "figure artifacts", "start": 1.0,
                    "end": 20.0},
                   {"rule": "book", "kind": "book", "start": 50.5, "end": 69.0}]}


@pytest.mark.parametrize("record, named", [
    ("not json", "cannot be read"),
    (json.dumps([1, 2]), "field 'cores'"),
    (json.dumps({**RECORD, "wall_s": "70"}), "field 'wall_s'"),
    (json.dumps({**RECORD, "jobs": [{"rule": "book"}]}), r"jobs\[0\] lacks"),
])
def test_bad_records_are_refused_by_name(tmp_path, record, named):
    path = tmp_path / "build.json"
    path.write_text(record)
    with pytest.raises(ArtifactError, match=named):
        read_timeline(path)


def test_the_timeline_is_drawn(tmp_path):
    path = tmp_path / "build.json"
    path.write_text(json.dumps(RECORD))
    out = [tmp_path / "fig" / "build_timeline.png", tmp_path / "fig" / "build_timeline.svg"]
    render_build_timeline(read_timeline(path), out)
    assert all(p.stat().st_size > 1000 for p in out)
    assert "core 2" in out[1].read_text(encoding="utf-8")
