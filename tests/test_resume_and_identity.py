"""A killed ``./repro build`` resumes by itself, and two builds give byte-identical outputs.

One more CI build besides the session ``build`` fixture: ``./repro build`` is killed (the
whole process group, SIGKILL) while an ensemble shard runs, rerun unchanged and killed
again while the book builds, then rerun to the end. Its outputs are compared with the
fixture's, file by file, byte for byte: every artifact, image and page of the book, the
content of HTML elements of class ``fibrepro-volatile`` (a measured run time, a host
name) masked, and the files of :data:`NOT_COMPARED` left out, each with its reason.

The source tree must not change while the test runs: an artifact records the commit
and whether ``fibrepro/`` has uncommitted edits (``fibrepro.provenance.git_commit``),
and Snakemake reruns what an edited module feeds, so an edit made during the run shows
here as recomputed or differing artifacts.
"""

from __future__ import annotations

import base64
import hashlib
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest

from tests.conftest import ROOT, WORKFLOW_TIMEOUT_S

pytestmark = pytest.mark.workflow

#: files of the book's build that may differ between two builds, and why
NOT_COMPARED = {
    "book/build.log": "the log of the book job, with timings",
    "book/_build/.doctrees": "Sphinx's pickled environment (absolute source paths, times)",
    "book/src": "the staged sources, inputs of the HTML that is compared",
    "book/_build/jupyter_execute": "empty: no notebook is executed",
    "book/_build/html/searchindex.js": ("Sphinx's search index holds the words of the "
                                        "fibrepro-volatile elements (host, run time)"),
}


def _repro(work: Path, log: Path) -> subprocess.Popen:
    cmd = [str(ROOT / "repro"), "build", "--directory", str(work),
           "--configfile", str(ROOT / "config" / "ci.yaml")]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    with open(log, "a", encoding="utf-8") as handle:
        return subprocess.Popen(cmd, cwd=ROOT, stdout=handle, stderr=subprocess.STDOUT,
                                env=env, start_new_session=True)


def _wait_for(proc: subprocess.Popen, log: Path, pattern: str,
              timeout: float = WORKFLOW_TIMEOUT_S) -> str:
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


def _incomplete(work: Path) -> set[str]:
    """The outputs Snakemake marked incomplete in ``work`` (jobs running when it was
    killed): ``.snakemake/incomplete/`` holds one file per output, named by the output's
    path in URL-safe base64, split into folders of ``@``-prefixed chunks."""
    root = work / ".snakemake" / "incomplete"
    out = set()
    for marker in root.rglob("*"):
        if marker.is_file() and marker.name != "migration_underway":
            chunks = [part.lstrip("@") for part in marker.relative_to(root).parts]
            out.add(base64.urlsafe_b64decode("".join(chunks)).decode())
    return out


def _digests(folder: Path) -> dict[str, tuple[str, int]]:
    """``{relative path: (sha256, mtime_ns)}`` of every artifact under ``folder``."""
    return {str(p.relative_to(folder)): (hashlib.sha256(p.read_bytes()).hexdigest(),
                                         p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*.nc"))}


#: an element of class fibrepro-volatile and its content (no nested element of its tag)
_VOLATILE = re.compile(rb'(<(\w+)\b[^>]*\bclass="[^"]*\bfibrepro-volatile\b[^"]*"[^>]*>)'
                       rb'.*?(</\2>)', re.DOTALL)


def _outputs(results: Path) -> dict[str, bytes]:
    """``{relative path: bytes}`` of every output file, volatile HTML content masked."""
    out = {}
    for path in sorted(results.rglob("*")):
        rel = str(path.relative_to(results))
        if path.is_file() and not any(rel == k or rel.startswith(k + "/")
                                      for k in NOT_COMPARED):
            data = path.read_bytes()
            out[rel] = _VOLATILE.sub(rb"\1\3", data) if path.suffix == ".html" else data
    return out


def test_volatile_elements_are_masked_and_nothing_else():
    page = (b'<p>built in <span class="fibrepro-volatile">12.5 s</span> on '
            b'<em class="x fibrepro-volatile">host-a</em>, E = <span>2e5</span></p>')
    other = page.replace(b"12.5 s", b"9 s").replace(b"host-a", b"host-b")
    assert _VOLATILE.sub(rb"\1\3", page) == _VOLATILE.sub(rb"\1\3", other)
    assert _VOLATILE.sub(rb"\1\3", page) != _VOLATILE.sub(
        rb"\1\3", page.replace(b"2e5", b"2e4"))


@pytest.fixture(scope="module")
def resumed(tmp_path_factory) -> dict:
    work = tmp_path_factory.mktemp("resumed")
    log = work / "repro.log"
    seen: dict = {"work": work}
    # 1. killed while an ensemble shard runs; meanwhile a second build is refused
    proc = _repro(work, log)
    _wait_for(proc, log, r"rule ensemble_shard:[^\n]*\n(?:.*\n){0,3}?\s+output: \S+")
    time.sleep(1.0)
    second = subprocess.run([str(ROOT / "repro"), "build", "--directory", str(work),
                             "--configfile", str(ROOT / "config" / "ci.yaml")],
                            capture_output=True, text=True, cwd=ROOT, timeout=300)
    seen["second"] = second
    _kill(proc)
    seen["killed_1"] = time.time_ns()
    seen["incomplete_1"] = _incomplete(work)
    seen["after_kill_1"] = _digests(work / "results")
    # 2. rerun unchanged; killed while the book builds
    proc = _repro(work, log)
    _wait_for(proc, log, r"rule book:")
    time.sleep(3.0)
    _kill(proc)
    seen["incomplete_2"] = _incomplete(work)
    seen["after_kill_2"] = _digests(work / "results")
    seen["index_after_kill_2"] = (
        work / "results" / "book" / "_build" / "html" / "index.html").exists()
    # 3. rerun unchanged to the end
    proc = _repro(work, log)
    seen["rc"] = proc.wait(timeout=WORKFLOW_TIMEOUT_S)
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
    """Kept: every artifact on disk at a kill whose job Snakemake had recorded as done
    (same sha256 and mtime at the end). Recomputed: the outputs of the jobs running at
    the kill (Snakemake's incomplete markers), including one that renamed its file into
    place just before the kill, before Snakemake recorded it."""
    final = resumed["final"]
    changed = []
    for kill in (1, 2):
        running = {path.split("results/", 1)[1] for path in resumed[f"incomplete_{kill}"]}
        changed += [rel for rel, digest in resumed[f"after_kill_{kill}"].items()
                    if rel not in running and final.get(rel) != digest]
    assert not changed, f"finished before a kill, then recomputed or changed: {changed}"
    shards = {p for p in resumed["incomplete_1"] if re.search(r"shard_\d{4}\.nc$", p)}
    assert shards, f"the first kill should interrupt a shard: {resumed['incomplete_1']}"
    for path in shards:
        rel = path.split("results/", 1)[1]
        assert final[rel][1] > resumed["killed_1"], f"{rel} was not recomputed"
    assert "results/book/_build/html/index.html" in resumed["incomplete_2"]
    assert len(resumed["after_kill_2"]) > len(resumed["after_kill_1"])
    assert not list((resumed["work"] / "results").rglob("*.tmp"))


def test_two_builds_are_byte_identical(build, resumed):
    """Every artifact, image and page of the book, byte for byte (except NOT_COMPARED)."""
    a = _outputs(build / "results")
    b = _outputs(resumed["work"] / "results")
    assert set(a) == set(b), f"files of one build only: {sorted(set(a) ^ set(b))}"
    differ = sorted(rel for rel in a if a[rel] != b[rel])
    assert not differ, f"{len(differ)} of {len(a)} files differ: {differ}"
    kinds = {Path(rel).suffix for rel in a}
    assert {".nc", ".png", ".svg", ".html"} <= kinds
