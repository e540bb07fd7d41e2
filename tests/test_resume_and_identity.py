"""A killed ``./repro build`` resumes by itself, and two builds give byte-identical outputs.

One more CI build besides the session ``build`` fixture: ``./repro build`` is killed (the
whole process group, SIGKILL) while an ensemble shard runs, rerun unchanged and killed
again while the book builds, then rerun to the end. Its outputs are compared with the
fixture's, file by file, byte for byte.
"""

from __future__ import annotations

import hashlib
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest

from tests.conftest import ROOT

pytestmark = pytest.mark.workflow

#: files of the book's build that may differ between two builds, and why
NOT_COMPARED = {
    "book/build.log": "the log of the book job, with timings",
    "book/_build/.doctrees": "Sphinx's pickled environment (absolute source paths, times)",
    "book/src": "the staged sources, inputs of the HTML that is compared",
    "book/_build/jupyter_execute": "empty: no notebook is executed",
}


def _repro(work: Path, log: Path) -> subprocess.Popen:
    cmd = [str(ROOT / "repro"), "build", "--directory", str(work),
           "--configfile", str(ROOT / "config" / "ci.yaml")]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    with open(log, "a", encoding="utf-8") as handle:
        return subprocess.Popen(cmd, cwd=ROOT, stdout=handle, stderr=subprocess.STDOUT,
                                env=env, start_new_session=True)


def _wait_for(proc: subprocess.Popen, log: Path, pattern: str, timeout: float = 1200) -> str:
    start = time.monotonic()
    while time.monotonic() - start < timeout:
        text = log.read_text(encoding="utf-8", errors="replace")
        if re.search(pattern, text):
            return text
        assert proc.poll() is None, f"build ended before {pattern!r}:\n{text[-3000:]}"
        time.sleep(0.5)
    raise AssertionError(f"no {pattern!r} within {timeout} s")


def _kill(proc: subprocess.Popen) -> None:
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


def _digests(folder: Path) -> dict[str, tuple[str, int]]:
    """``{relative path: (sha256, mtime_ns)}`` of every artifact under ``folder``."""
    return {str(p.relative_to(folder)): (hashlib.sha256(p.read_bytes()).hexdigest(),
                                         p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*.nc"))}


def _outputs(results: Path) -> dict[str, bytes]:
    out = {}
    for path in sorted(results.rglob("*")):
        rel = str(path.relative_to(results))
        if path.is_file() and not any(rel == k or rel.startswith(k + "/")
                                      for k in NOT_COMPARED):
            out[rel] = path.read_bytes()
    return out


@pytest.fixture(scope="module")
def resumed(tmp_path_factory) -> dict:
    work = tmp_path_factory.mktemp("resumed")
    log = work / "repro.log"
    seen: dict = {"work": work}
    # 1. killed while an ensemble shard runs; meanwhile a second build is refused
    proc = _repro(work, log)
    text = _wait_for(proc, log, r"rule ensemble_shard:[^\n]*\n(?:.*\n){0,3}?\s+output: \S+")
    time.sleep(1.0)
    second = subprocess.run([str(ROOT / "repro"), "build", "--directory", str(work),
                             "--configfile", str(ROOT / "config" / "ci.yaml")],
                            capture_output=True, text=True, cwd=ROOT, timeout=300)
    seen["second"] = second
    text = log.read_text(encoding="utf-8", errors="replace")
    _kill(proc)
    seen["running_shards"] = set(re.findall(r"output: (\S+shard_\d{4}\.nc)", text))
    seen["after_kill_1"] = _digests(work / "results")
    seen["temporaries_1"] = sorted(p.name for p in (work / "results").rglob("*.tmp"))
    # 2. rerun unchanged; killed while the book builds
    proc = _repro(work, log)
    _wait_for(proc, log, r"rule book:", timeout=2400)
    time.sleep(3.0)
    _kill(proc)
    seen["after_kill_2"] = _digests(work / "results")
    seen["index_after_kill_2"] = (
        work / "results" / "book" / "_build" / "html" / "index.html").exists()
    # 3. rerun unchanged to the end
    proc = _repro(work, log)
    seen["rc"] = proc.wait(timeout=2400)
    seen["log"] = log.read_text(encoding="utf-8", errors="replace")
    seen["final"] = _digests(work / "results")
    return seen


def test_a_live_build_is_refused_clearly(resumed):
    second = resumed["second"]
    assert second.returncode == 2, second.stderr[-2000:]
    assert "a build is already running in" in second.stderr
    assert "Traceback" not in second.stderr


def test_killed_builds_resume_without_help(resumed):
    assert resumed["rc"] == 0, resumed["log"][-4000:]
    assert resumed["log"].count("cleared the stale lock of a killed build") == 2
    assert "LockException" not in resumed["log"]
    assert not resumed["index_after_kill_2"]


def test_finished_artifacts_are_kept_and_interrupted_ones_recomputed(resumed):
    first, second, final = (resumed[k] for k in ("after_kill_1", "after_kill_2", "final"))
    for snapshot in (first, second):
        for rel, digest in snapshot.items():
            assert final[rel] == digest, f"{rel} was recomputed or changed"
    interrupted = {s.split("results/", 1)[1] for s in resumed["running_shards"]} - set(first)
    assert interrupted, "the first kill should interrupt a shard"
    assert interrupted <= set(final)
    assert not list((resumed["work"] / "results").rglob("*.tmp"))


def test_two_builds_are_byte_identical(build, resumed):
    """Every artifact, image and page of the book, byte for byte (except NOT_COMPARED)."""
    a = _outputs(build / "results")
    b = _outputs(resumed["work"] / "results")
    assert set(a) == set(b), sorted(set(a) ^ set(b))
    differ = sorted(rel for rel in a if a[rel] != b[rel])
    assert not differ, differ
    kinds = {Path(rel).suffix for rel in a}
    assert {".nc", ".png", ".svg", ".html"} <= kinds
