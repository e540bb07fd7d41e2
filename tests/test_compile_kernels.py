"""Compile once per build (fibrepro.rodchain.warm, workflow/rules/kernels.smk).

What is checked is work, never time: numba's own counters say whether a process compiled
a kernel (a cache miss) or loaded it (a hit), and Snakemake's dry run says which jobs a
change reruns. Runs Snakemake: wrap it in the build lock on a shared machine.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from fibrepro.rodchain.warm import GROUPS, warm_up
from tests.conftest import ROOT, snakemake

#: the numba cache hits and misses of every fibrepro kernel the process touched
COUNT = """
import sys
from numba.core.registry import CPUDispatcher
hits = misses = 0
for name, module in list(sys.modules.items()):
    if name.startswith("fibrepro"):
        for obj in vars(module).values():
            if isinstance(obj, CPUDispatcher):
                hits += sum(obj.stats.cache_hits.values())
                misses += sum(obj.stats.cache_misses.values())
print(hits, misses)
"""
#: a CI-profile shard of each variant named, run the way its job runs it
PROBE = """
import sys
from fibrepro.config import load_config
from fibrepro.ensemble.design import case_for, ensemble_sections
from fibrepro.ensemble.run import run_shard
config = load_config("config/config.yaml", "config/ci.yaml")
sections = ensemble_sections(config, "2e3")
for variant in sys.argv[1:]:
    run_shard(sections, variant, case_for(sections, "2e3"), 0, progress=False)
""" + COUNT


def _python(code: str, *args: str, cache: Path) -> str:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": str(ROOT)}
    run = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                         cwd=ROOT, env=env, timeout=1200)
    assert run.returncode == 0, run.stderr[-3000:]
    return run.stdout


@pytest.fixture(scope="module")
def warm_cache(tmp_path_factory) -> Path:
    """An empty numba cache filled by the warm-up of every group, in a process of its own
    (which, on the empty cache, must have compiled: the counters see a compile)."""
    cache = tmp_path_factory.mktemp("numba_cache")
    out = _python("import sys\nfrom fibrepro.rodchain.warm import warm_up\n"
                  "for g in sys.argv[1:]: warm_up(g)\n" + COUNT, *GROUPS, cache=cache)
    hits, misses = map(int, out.split())
    assert misses > 0, (hits, misses)
    return cache


def test_an_unknown_group_is_refused_by_name():
    with pytest.raises(ValueError, match="group must be one of thesis, corrected, got 'x'"):
        warm_up("x")


def test_a_shard_after_the_warm_up_compiles_nothing(warm_cache):
    hits, misses = map(int, _python(PROBE, "thesis", "corrected", cache=warm_cache).split())
    assert misses == 0 and hits > 0, (hits, misses)


def _tree(destination: Path) -> Path:
    """A copy of the checkout's files (tracked, and untracked ones git does not ignore)."""
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "--cached", "--others",
                            "--exclude-standard"], capture_output=True, text=True,
                           check=True).stdout.split()
    for name in files:
        if (ROOT / name).is_file():
            (destination / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, destination / name)
    return destination


def _scheduled(run: subprocess.CompletedProcess) -> set[str]:
    assert run.returncode == 0, run.stderr[-3000:]
    return {line.split()[1].rstrip(":") for line in run.stdout.splitlines()
            if line.startswith("rule ")}


def test_the_stamp_orders_the_jobs_and_reruns_them_only_with_a_kernel(warm_cache, tmp_path):
    tree = _tree(tmp_path / "tree")
    work = tmp_path / "work"
    env = {"PYTHONPATH": str(tree), "NUMBA_CACHE_DIR": str(warm_cache)}
    target = "results/ensembles/thesis/2e3/shard_0000.nc"
    run = snakemake(work, target, snakefile=tree / "Snakefile", env=env)
    assert run.returncode == 0, run.stderr[-3000:]
    log = run.stderr
    assert "rule compile_kernels:" in log and "fibrepro: thesis kernels compiled" in log
    assert log.index("rule compile_kernels:") < log.index("rule ensemble_shard:")
    assert "kernels/corrected.txt" not in log  # a thesis shard waits for its group only

    def dry() -> set[str]:
        return _scheduled(snakemake(work, target, "--dry-run", snakefile=tree / "Snakefile",
                                    env=env))

    assert dry() == set()
    (work / "results" / "kernels" / "thesis.txt").unlink()
    assert dry() == set(), "a missing stamp alone reruns nothing"
    warm = tree / "fibrepro" / "rodchain" / "warm.py"
    warm.write_text(warm.read_text(encoding="utf-8") + "\n# an edit\n", encoding="utf-8")
    assert dry() == set(), "editing the warm-up reruns no job"
    kernel = tree / "fibrepro" / "rodchain" / "kernels.py"
    kernel.write_text(kernel.read_text(encoding="utf-8") + "\n# an edit\n", encoding="utf-8")
    assert dry() == {"compile_kernels", "ensemble_shard"}
