# Ensembles (thesis Secs. 3.3, 4.3, 4.4): sample -> shards -> merge -> figures.
#
#   results/ensembles/<variant>/<case>/shard_NNNN.nc   one job per shard (ensemble_shard)
#   results/ensembles/<variant>/<case>.nc              the merged ensemble (ensemble_merge)
#
# <case> is the stiffness label (2e3, 5e3, 1e4, 2e5). A shard depends only on the
# rod-chain constants, the common ensemble settings and its own case, so editing one case
# reruns that case's shards only; a killed build reruns only the shards it lacks.
from fibrepro.ensemble.design import case_for, ensemble_sections, shard_count

ENSEMBLES = f"{RESULTS}/ensembles"
ENSEMBLE_FIGURES = REGISTRY.ensemble_figures()


def shard_paths(variant, case):
    sections = ensemble_sections(config, case)
    n = shard_count(sections, variant, case_for(sections, case))
    return [f"{ENSEMBLES}/{variant}/{case}/shard_{k:04d}.nc" for k in range(n)]


def ensemble_paths(name):
    """Merged ensembles a figure reads (none for a figure that reads none)."""
    return [f"{ENSEMBLES}/{v}/{c}.nc" for v, c in REGISTRY.ensembles_needed(name, config)]


SHARD_CODE = source_files("fibrepro.ensemble.run")


rule ensemble_shard:
    input:
        code=SHARD_CODE,
        compiled=compiled_kernels(SHARD_CODE, ["{variant}"]),
    output:
        f"{ENSEMBLES}/{{variant}}/{{case}}/shard_{{shard}}.nc",
    wildcard_constraints:
        variant="thesis|corrected",
        case=r"[^/]+",
        shard=r"\d{4}",
    params:
        sections=lambda w: ensemble_sections(config, w.case),
    threads: 1
    # the thesis variant's shards are the long ones: start them first, so that the short
    # corrected shards fill the cores at the end of the build (measured: the last long
    # shard otherwise ran alone for about 30 s)
    priority: lambda w: 1 if w.variant == "thesis" else 0
    resources:
        mem_mb=1000,
        runtime=30,
    script:
        "../scripts/run_shard.py"


rule ensemble_merge:
    input:
        shards=lambda w: shard_paths(w.variant, w.case),
        code=source_files("fibrepro.ensemble.merge"),
    output:
        f"{ENSEMBLES}/{{variant}}/{{case}}.nc",
    wildcard_constraints:
        variant="thesis|corrected",
        case=r"[^/]+",  # else a shard path matches too (case = "2e3/shard_0000")
    params:
        sections=lambda w: ensemble_sections(config, w.case),
    resources:
        mem_mb=2000,
        runtime=10,
    script:
        "../scripts/merge_ensemble.py"


rule ensembles:
    input:
        sorted({p for name in ENSEMBLE_FIGURES for p in ensemble_paths(name)}),

