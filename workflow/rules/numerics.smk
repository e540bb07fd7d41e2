# Numerics (book page "Numerics and performance"): the stability map, outside `all`.
#
#   snakemake --cores 2 numerics      remeasure, then copy to numerics.publish
#                                     (benchmarks/results/, committed; CI: under results/)
#
#   results/numerics/stability/<integrator>_Nr<Nr>.nc   one job per integrator and Nr
#   results/numerics/stability/long_<integrator>.nc     the long rechecks (fixed steps)
#   results/numerics/stability_map.{nc,md}              merged map and its tables
#
# The book draws its numerics figures from the published copies in benchmarks/results/
# (rule numerics_figures, part of the book), so `all` never reruns the measurements.
STABILITY = config["numerics"]["stability_map"]
NUMERICS = f"{RESULTS}/numerics"
PUBLISHED = ROOT / "benchmarks" / "results"   # what the book shows
PUBLISH = config["numerics"]["publish"]        # where `numerics` copies a new measurement
NUMERICS_FIGURES = [f"{NUMERICS}/{name}.{ext}"
                    for name in ("stability_map", "work_precision", "build_timeline")
                    for ext in IMAGE_FORMATS] + [f"{NUMERICS}/work_precision.md"]


# the long rechecks: the explicit scheme (the thesis's claim that a stable step stays stable)
LONG_METHODS = [m for m in STABILITY["methods"]
                if STABILITY["integrators"][m]["integrator"]["method"] == "scheme"]


def stability_sections():
    return {"settings": STABILITY,
            "rod_chain": {k: config["rod_chain"][k] for k in ("N", "Re", "nu")}}


rule stability_block:
    input:
        code=source_files("fibrepro.numerics.stability_map"),
    output:
        f"{NUMERICS}/stability/{{integrator}}_Nr{{Nr}}.nc",
    wildcard_constraints:
        integrator="|".join(STABILITY["methods"]),
        Nr=r"\d+",
    params:
        sections=stability_sections(),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=120,
    script:
        "../scripts/stability_block.py"


rule stability_long:
    input:
        block=f"{NUMERICS}/stability/{{integrator}}_Nr{STABILITY['long_Nr']}.nc",
        code=source_files("fibrepro.numerics.stability_map"),
    output:
        f"{NUMERICS}/stability/long_{{integrator}}.nc",
    wildcard_constraints:
        integrator="|".join(LONG_METHODS) or "none",
    params:
        sections=stability_sections(),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=120,
    script:
        "../scripts/stability_long.py"


rule stability_map:
    input:
        blocks=expand(f"{NUMERICS}/stability/{{integrator}}_Nr{{Nr}}.nc",
                      integrator=STABILITY["methods"], Nr=STABILITY["Nr"]),
        long=expand(f"{NUMERICS}/stability/long_{{integrator}}.nc", integrator=LONG_METHODS),
        code=source_files("fibrepro.numerics.stability_tables"),
    output:
        nc=f"{NUMERICS}/stability_map.nc",
        long=f"{NUMERICS}/stability_long.nc",
        md=f"{NUMERICS}/stability_map.md",
    params:
        sections=stability_sections(),
    script:
        "../scripts/stability_merge.py"


rule stability_thesis_cases:
    input:
        code=source_files("fibrepro.numerics.stability_findings"),
    output:
        f"{NUMERICS}/stability_thesis_cases.nc",
    params:
        sections=stability_sections(),
    threads: 1
    resources:
        mem_mb=1000,
        runtime=60,
    script:
        "../scripts/stability_thesis_cases.py"


rule numerics:
    """Remeasure the numerics and publish them to benchmarks/results/ (committed)."""
    input:
        cases=f"{NUMERICS}/stability_thesis_cases.nc",
        nc=f"{NUMERICS}/stability_map.nc",
        long=f"{NUMERICS}/stability_long.nc",
        md=f"{NUMERICS}/stability_map.md",
    output:
        touch(f"{NUMERICS}/published"),
    shell:
        "mkdir -p {PUBLISH} && cp {input.nc} {input.long} {input.md} {input.cases} {PUBLISH}/"


rule numerics_figures:
    input:
        stability=PUBLISHED / "stability_map.nc",
        work_precision=PUBLISHED / "work_precision.csv",
        summary=PUBLISHED / "work_precision.json",
        timeline=PUBLISHED / "ensemble_build.json",
        code=source_files("fibrepro.numerics.plots")
             + source_files("fibrepro.numerics.build_timeline"),
    output:
        NUMERICS_FIGURES,
    script:
        "../scripts/render_numerics.py"


# The timed benchmarks of the Numerics and Performance pages. Each takes every core
# (threads: ALL_CORES), so Snakemake runs it alone: a timing is never taken beside
# another job. `snakemake --cores 2 numerics_benchmarks` reruns them all and publishes.
try:  # every core of this run; an executor without a core count (SLURM) gets one
    ALL_CORES = int(workflow.cores)
except Exception:
    ALL_CORES = 1
BENCHMARKS = {
    "work_precision": ["work_precision.csv", "work_precision.json"],
    "work_precision_figures": ["work_precision_figures.csv", "work_precision_figures.md"],
    "skip_work": ["skip_work.md", "skip_work.json"],
}


rule benchmark:
    input:
        code="benchmarks/{name}.py",
    output:
        touch(f"{NUMERICS}/benchmarks/{{name}}/stamp"),
    wildcard_constraints:
        name="|".join(BENCHMARKS),
    threads: ALL_CORES
    params:
        out=lambda w: f"{NUMERICS}/benchmarks/{w.name}",
        python=sys.executable,
    shell:
        "{params.python} -m benchmarks.{wildcards.name} --out {params.out}"


rule numerics_benchmarks:
    """Rerun every timed benchmark of the Numerics page and publish its results."""
    input:
        [f"{NUMERICS}/benchmarks/{name}/stamp" for name in BENCHMARKS],
    output:
        touch(f"{NUMERICS}/benchmarks/published"),
    run:
        import shutil

        Path(PUBLISH).mkdir(parents=True, exist_ok=True)
        for name, files in BENCHMARKS.items():
            for f in files:
                shutil.copy(f"{NUMERICS}/benchmarks/{name}/{f}", f"{PUBLISH}/{f}")
