# The tolerance check (fibrepro.numerics.tol_check; book page "Numerics and performance"):
# the corrected variant's first numerics.tolerance_check.fibres simulated fibres of each
# case again, at ensembles.corrected's rtol and atol divided by numerics.tolerance_check.ratio.
# Part of every build: each ensemble figure's artifact rule (figures.smk) reads the refined
# shards of its corrected cases and measures its numbers on the subsample at both
# tolerances, which gives the corrected numbers their numerical error.
#
#   results/numerics/tol_check/ensembles/corrected/<case>/shard_0000.nc   (tol_check_shard)
#
# The shard job is ensemble_shard's with the check's sections: one shard of the first
# fibres (shard_size = fibres) at the finer tolerance (tol_check.check_sections).
from fibrepro.numerics import tol_check as TOL

TOL_CHECK = f"{RESULTS}/numerics/tol_check"
TOL_SKIP = set(config["numerics"]["tolerance_check"]["skip"])
if _skip_errors := TOL.skip_errors(config["numerics"]["tolerance_check"]["skip"],
                                   REGISTRY.ensemble_figures()):
    sys.stderr.write("fibrepro: invalid configuration:\n  " + "\n  ".join(_skip_errors) + "\n")
    sys.exit(1)


def tol_check_sections(case):
    """One refined subsample's sections: the ensemble's own, the first fibres, finer."""
    return TOL.check_sections(ensemble_sections(config, case),
                              config["numerics"]["tolerance_check"])


def tol_check_shards(name):
    """The refined shards a figure's artifact reads (none for a skipped figure)."""
    if name in TOL_SKIP:
        return []
    return [f"{TOL_CHECK}/ensembles/corrected/{c}/shard_0000.nc"
            for v, c in REGISTRY.ensembles_needed(name, config) if v == "corrected"]


use rule ensemble_shard as tol_check_shard with:
    output:
        f"{TOL_CHECK}/ensembles/{{variant}}/{{case}}/shard_{{shard}}.nc",
    wildcard_constraints:
        variant="corrected",
        case=r"[^/]+",
        shard="0000",
    params:
        sections=lambda w: tol_check_sections(w.case),
