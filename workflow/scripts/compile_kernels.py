"""Snakemake script: compile one kernel group into numba's cache (fibrepro.rodchain.warm)."""

import sys
from pathlib import Path

from fibrepro.rodchain.warm import warm_up

group = snakemake.wildcards.group
seconds = warm_up(group)
# the time goes to the log; the stamp is the same for every build
print(f"fibrepro: {group} kernels compiled or loaded in {seconds:.1f} s", file=sys.stderr)
Path(snakemake.output[0]).write_text(
    f"numba kernels of the {group} group compiled into the cache (fibrepro.rodchain.warm)\n",
    encoding="utf-8")
