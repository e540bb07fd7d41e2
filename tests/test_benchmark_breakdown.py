"""The per-kind breakdown of a build (benchmarks/breakdown.py) from Snakemake's job
records: sums checked against a timeline worked out by hand; no timing."""

from __future__ import annotations

import base64
import json

import pytest

from benchmarks.breakdown import breakdown, breakdown_of_kinds, kind, read_jobs, table, timeline
from benchmarks.reference import Reference
from fibrepro.numerics.build_timeline import lanes, read_timeline

# (rule, outputs, start, end); two cores, the build from t = 95 to t = 162
JOBS = [("compile_kernels", ["results/kernels/thesis.txt"], 100.0, 110.0),
        ("ensemble_shard", ["results/ensembles/thesis/2e3/shard_0000.nc"], 110.0, 150.0),
        ("ensemble_shard", ["results/ensembles/corrected/2e3/shard_0000.nc"], 110.0, 130.0),
        ("render_figure", ["results/fig_3_1/fig_3_1.png", "results/fig_3_1/fig_3_1.svg"],
         150.0, 155.0),
        ("book", ["results/book/_build/html/index.html"], 155.0, 160.0)]


def _record(folder, output, rule, start, end, job_hash, split=False):
    name = base64.urlsafe_b64encode(output.encode()).decode()
    path = folder / (f"@{name[:8]}/@{name[8:]}" if split else name)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"rule": rule, "starttime": start, "endtime": end,
                                "job_hash": job_hash}))


@pytest.fixture
def workdir(tmp_path):
    meta = tmp_path / ".snakemake" / "metadata"
    for n, (rule, outputs, start, end) in enumerate(JOBS):
        for k, output in enumerate(outputs):
            # as Snakemake writes them: one record per output, the same job hash and end,
            # starts a fraction of a millisecond apart (the render's second output later)
            _record(meta, output, rule, start + 1e-4 * k, end, 1000 + n, split=n == 1)
    (meta / "not-a-record").write_text("{}")
    return tmp_path


def test_jobs_are_read_once_each_whatever_their_outputs(workdir):
    jobs = read_jobs(workdir)
    assert [j.rule for j in jobs] == ["compile_kernels", "ensemble_shard", "ensemble_shard",
                                      "render_figure", "book"]
    assert {j.output for j in jobs if j.rule == "ensemble_shard"} == {
        "results/ensembles/thesis/2e3/shard_0000.nc",
        "results/ensembles/corrected/2e3/shard_0000.nc"}  # one of them in split folders


def test_the_breakdown_adds_up_to_cores_times_wall(workdir):
    parts = breakdown(read_jobs(workdir), 95.0, 162.0, cores=2)
    # by hand, the timeline: 100-110 one core idle (10), 110-130 both busy, 130-150 one
    # idle (20), 150-160 one idle (10): 40 core-s idle; 5 s before on 2 cores, 2 s after
    assert parts == {"compile kernels": 10.0, "thesis shards": 40.0, "corrected shards": 20.0,
                     "renders": 5.0, "book": 5.0, "before the first job": 10.0,
                     "idle between jobs": 40.0, "after the last job": 4.0}
    assert sum(parts.values()) == pytest.approx(2 * 67.0)


def test_no_records_or_bad_bounds_are_refused(tmp_path, workdir):
    with pytest.raises(ValueError, match="no job records"):
        breakdown(read_jobs(tmp_path / "empty"), 0.0, 1.0, cores=2)
    with pytest.raises(ValueError, match="cores must be >= 1 and ended >= started"):
        breakdown(read_jobs(workdir), 10.0, 5.0, cores=2)


def test_the_table_gives_core_time_in_seconds_and_ru_and_the_share(workdir):
    parts = breakdown(read_jobs(workdir), 95.0, 162.0, cores=2)
    lines = table(parts, 2, 67.0, Reference(1.0e6))  # 1 ru = 1 s
    assert lines[0].startswith("Per kind of job, core-seconds of the 2 x 67 s = 134 core-s")
    assert "| thesis shards | 40 s = 40 ru | 30% |" in lines
    assert "| idle between jobs | 40 s = 40 ru | 30% |" in lines
    assert len(lines) == 4 + len(parts)


def test_the_tolerance_check_shards_are_a_kind_of_their_own(workdir):
    from benchmarks.breakdown import Job

    job = Job("tol_check_shard",
              "results/numerics/tol_check/ensembles/corrected/2e3/shard_0000.nc", 0.0, 1.0)
    assert kind(job) == "tolerance-check shards"


def test_the_timeline_record_is_what_the_book_reads(workdir, tmp_path):
    record = timeline(read_jobs(workdir), 95.0, 67.0, 2, "test host", Reference(2.0e5))
    assert [(j["kind"], j["start"], j["end"]) for j in record["jobs"]] == [
        ("compile kernels", 5.0, 15.0), ("corrected shards", 15.0, 35.0),
        ("thesis shards", 15.0, 55.0), ("renders", 55.0, 60.0), ("book", 60.0, 65.0)]
    path = tmp_path / "build.json"
    path.write_text(json.dumps(record))
    back = read_timeline(path)
    assert back == record
    # by hand: the compile job on core 0; the corrected shard (the shorter of the two
    # starting at 15) on core 1, never used, so free longest; the thesis shard on core 0;
    # the render on core 1 (free since 35), the book on core 0 (free since 55)
    assert lanes([j["start"] for j in back["jobs"]], [j["end"] for j in back["jobs"]],
                 2) == [0, 1, 0, 1, 0]


def test_overlapping_records_are_counted_apart_from_idle_time():
    # two cores, 0-30 s: a, b on core 1 (b's record starts 1 s before a's ends), c on
    # core 2 from 0 to 20, then nothing: by hand, idle 10 core-s (core 2, 20-30 minus
    # none), records overlapping 1 core-s (three jobs running from 9 to 10)
    jobs = [("thesis shards", 0.0, 10.0), ("thesis shards", 9.0, 30.0),
            ("renders", 0.0, 20.0)]
    parts = breakdown_of_kinds(jobs, 0.0, 30.0, cores=2)
    assert parts == {"thesis shards": 31.0, "renders": 20.0, "before the first job": 0.0,
                     "idle between jobs": 10.0, "after the last job": 0.0,
                     "overlap of job records": -1.0}
    assert sum(parts.values()) == pytest.approx(2 * 30.0)


def test_the_table_of_a_record_is_printed_from_its_kinds(tmp_path, capsys, monkeypatch):
    from benchmarks import breakdown as bd

    record = {"host": "h", "cores": 2, "wall_s": 30.0, "reference_speed": 1.0e6,
              "kinds": list(bd.KINDS),
              "jobs": [{"rule": "ensemble_shard", "kind": "thesis shards", "start": 0.0,
                        "end": 30.0}]}
    path = tmp_path / "build.json"
    path.write_text(json.dumps(record))
    monkeypatch.setattr("sys.argv", ["breakdown", str(path)])
    bd.main()
    out = capsys.readouterr().out
    assert "| thesis shards | 30 s = 30 ru | 50% |" in out
    assert "| idle between jobs | 30 s = 30 ru | 50% |" in out


def test_the_shard_table_counts_shard_jobs_from_the_records(tmp_path):
    import numpy as np
    import xarray as xr

    from benchmarks.ensemble_build import shard_rows

    meta = tmp_path / ".snakemake" / "metadata"
    _record(meta, "results/ensembles/thesis/2e3/shard_0000.nc", "ensemble_shard", 0.0, 40.0, 1)
    _record(meta, "results/ensembles/thesis/2e3/shard_0001.nc", "ensemble_shard", 0.0, 60.0, 2)
    # the tolerance check's shard of the same case is not one of the ensemble's shards
    _record(meta, "results/numerics/tol_check/ensembles/thesis/2e3/shard_0000.nc",
            "tol_check_shard", 60.0, 70.0, 3)
    ens = tmp_path / "results" / "ensembles" / "thesis"
    ens.mkdir(parents=True)
    xr.Dataset({"simulated": ("fibre", np.ones(4, bool)), "dt": ("fibre", np.full(4, 1e-3))},
               coords={"time": [0.0, 10.0]}).to_netcdf(ens / "2e3.nc")
    rows = shard_rows(read_jobs(tmp_path), tmp_path / "results" / "ensembles")
    # by hand: 2 jobs, 100 s, 4 fibres of 1e4 steps each: 400 fibre-steps/s
    assert rows == [("thesis", "2e3", 2, 4, 100.0, 25.0, "400")]
