"""Snakemake script: stage the book (fibrepro.book) and build it with Jupyter Book 1.x.

Jupyter Book runs as a subprocess of this interpreter's environment, with warnings
treated as errors so that a broken reference or a missing image fails the build; its
output goes to the rule's log, whose tail is shown when the build fails.
"""

import subprocess
import sys
from pathlib import Path

from fibrepro.book import stage_book

src = stage_book(Path(snakemake.params.book), Path(snakemake.params.results),
                 Path(snakemake.params.src))
cmd = [str(Path(sys.executable).with_name("jupyter-book")), "build", str(src),
       "--path-output", str(snakemake.params.out), "--warningiserror", "--keep-going"]
with open(snakemake.log[0], "w") as log:
    done = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, check=False)
if done.returncode != 0:
    tail = Path(snakemake.log[0]).read_text(encoding="utf-8").splitlines()[-40:]
    sys.stderr.write("\n".join(tail) + "\n")
    sys.exit(f"jupyter-book build failed (exit {done.returncode}); log: {snakemake.log[0]}")
