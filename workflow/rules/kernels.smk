# Numba's cache filled once per build, before the jobs that use the kernels
# (fibrepro.rodchain.warm): without it the first jobs of a fresh build each compile the
# same kernels side by side.
#
#   results/kernels/<group>.txt   one job per kernel group (thesis, corrected)
#
# A job whose code includes every kernel source waits for the groups it uses, through an
# ancient() input: the stamp orders the jobs and never reruns them by itself. Whatever
# reruns a stamp (an edited kernel source) reruns such a job anyway, so a stamp is given
# only to a job whose code inputs hold all of KERNEL_CODE.
from fibrepro.rodchain.warm import GROUPS as KERNEL_GROUPS

# the kernel sources; warm.py itself is left out, so that editing the warm-up reruns no job
KERNEL_CODE = [f for f in source_files("fibrepro.rodchain.warm")
               if not f.endswith(os.path.join("rodchain", "warm.py"))]


def kernel_stamp(group):
    return f"{RESULTS}/kernels/{group}.txt"


def compiled_kernels(code, groups=KERNEL_GROUPS):
    """The stamps a job with these code inputs waits for: none unless it uses the kernels."""
    if not set(KERNEL_CODE) <= set(code):
        return []
    return [ancient(kernel_stamp(g)) for g in groups]


rule compile_kernels:
    input:
        code=KERNEL_CODE,
    output:
        kernel_stamp("{group}"),
    wildcard_constraints:
        group="|".join(KERNEL_GROUPS),
    threads: 1
    priority: 2  # before the shards (priority 1): they wait for it
    script:
        "../scripts/compile_kernels.py"
