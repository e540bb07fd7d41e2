# The dt check (book page "Numerics and performance"): the thesis variant's
# ensembles again at numerics.dt_check.thesis_dt (the thesis's dt = 1e-3), and every
# ensemble figure's verdicts recomputed with them. Not part of the default target:
#
#   snakemake --cores 2 dt_check
#
#   results/numerics/dt_check/ensembles/thesis/<case>/shard_NNNN.nc   (dt_check_shard)
#   results/numerics/dt_check/ensembles/thesis/<case>.nc              (dt_check_merge)
#   results/numerics/dt_check/dt_check.{nc,md}                        (dt_check_compare)
#   benchmarks/results/dt_check.{md,nc}                               (dt_check: published)
#
# The shard and merge jobs are those of ensembles.smk with the check's sections: the
# ensemble's own sections with thesis_dt replaced (fibrepro.numerics.dt_check.check_config).
# Cases already at the check's step are not rerun. The published table and artifact are
# no rule's output, so the book (which reads benchmarks/results/*.md) and the ensemble
# figures (which read the published dt_check.nc for their numerical errors,
# fibrepro.figures.step_error) never pull the check in.
from fibrepro.figures import step_error as STEP_ERROR
from fibrepro.numerics import dt_check as DT

DT_CHECK = f"{RESULTS}/numerics/dt_check"
DT_CHECK_CASES = DT.rerun_cases(config, ENSEMBLE_FIGURES)
DT_CHECK_PUBLISHED = STEP_ERROR.PUBLISHED


def dt_check_sections(case):
    """One check ensemble's sections: the normal ensemble's, at the check's step."""
    return DT.check_config(ensemble_sections(config, case), DT.check_dt(config))


def dt_check_shards(case):
    sections = dt_check_sections(case)
    n = shard_count(sections, "thesis", case_for(sections, case))
    return [f"{DT_CHECK}/ensembles/thesis/{case}/shard_{k:04d}.nc" for k in range(n)]


use rule ensemble_shard as dt_check_shard with:
    output:
        f"{DT_CHECK}/ensembles/{{variant}}/{{case}}/shard_{{shard}}.nc",
    wildcard_constraints:
        variant="thesis",
        case=r"[^/]+",
        shard=r"\d{4}",
    params:
        sections=lambda w: dt_check_sections(w.case),


use rule ensemble_merge as dt_check_merge with:
    input:
        shards=lambda w: dt_check_shards(w.case),
        code=source_files("fibrepro.ensemble.merge"),
    output:
        f"{DT_CHECK}/ensembles/{{variant}}/{{case}}.nc",
    wildcard_constraints:
        variant="thesis",
        case=r"[^/]+",
    params:
        sections=lambda w: dt_check_sections(w.case),


rule dt_check_compare:
    input:
        ensembles=sorted({p for name in ENSEMBLE_FIGURES for p in ensemble_paths(name)}),
        check=[f"{DT_CHECK}/ensembles/thesis/{c}.nc" for c in DT_CHECK_CASES],
        code=source_files("fibrepro.numerics.dt_check"),
    output:
        nc=f"{DT_CHECK}/dt_check.nc",
        md=f"{DT_CHECK}/dt_check.md",
    params:
        figures=ENSEMBLE_FIGURES,
        sections=lambda w: DT.config_sections(config, ENSEMBLE_FIGURES),
    resources:
        mem_mb=4000,
        runtime=20,
    script:
        "../scripts/dt_check.py"


if DT_CHECK_CASES:

    rule dt_check:
        input:
            md=rules.dt_check_compare.output.md,
            nc=rules.dt_check_compare.output.nc,
        params:
            md=ROOT / "benchmarks" / "results" / "dt_check.md",
            nc=ROOT / DT_CHECK_PUBLISHED,
        localrule: True
        script:
            "../scripts/dt_check_publish.py"

else:  # every case already at the check's step: refuse rather than publish a void table

    rule dt_check:
        localrule: True
        run:
            raise WorkflowError(
                "dt_check: every ensemble case already runs the thesis variant at "
                f"numerics.dt_check.thesis_dt = {DT.check_dt(config):g}; nothing to compare "
                "(the published benchmarks/results/dt_check.md is left as it is). Give "
                "ensembles.cases[*].thesis_dt other steps in a --configfile overlay, or "
                "another numerics.dt_check.thesis_dt, to check them.")
