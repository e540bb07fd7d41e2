# fibrepro: rebuild every computational figure of the thesis and the book.
#
#   snakemake --cores 2                 everything (figures + book)
#   snakemake --cores 2 fig_4_7         one figure (any module fibrepro/figures/fig_*.py)
#   snakemake --cores 2 ensembles       every merged ensemble, no figures
#   snakemake --cores 2 dt_check        the thesis variant's ensembles at dt = 1e-3 (not in all)
#   snakemake --cores 2 validation      the rod chain against the linearised elastica
#   snakemake --cores 2 numerics        remeasure the stability map (slow; not in `all`)
#   snakemake --profile workflow/profiles/ci     the small CI profile
#
# The rules only wire files; the work is done by the fibrepro package.
import os
import sys
from pathlib import Path

import fibrepro.figures.registry as REGISTRY
from fibrepro.artifacts import REMOVE_DAMAGED_ENV, remove_damaged, unwritable_folder
from fibrepro.config import ConfigError, validate_config, workflow_config
from fibrepro.preflight import config_warnings
from fibrepro.sources import source_files

configfile: Path(workflow.basedir) / "config" / "config.yaml"

# the same files read again by fibrepro's strict loader (YAML 1.2 numbers, duplicated keys
# refused, ...), replacing what Snakemake's YAML 1.1 reader made of them
try:
    _settings = workflow.config_settings
    _config = workflow_config(Path(workflow.basedir) / "config" / "config.yaml",
                              workflow.overwrite_configfiles, _settings.config,
                              _settings.replace_workflow_config)
    validate_config(_config)
except ConfigError as err:
    sys.stderr.write(f"fibrepro: {err}\n")
    sys.exit(1)
config.clear()
config.update(_config)
for _line in config_warnings(config):
    sys.stderr.write(f"fibrepro: warning: {_line}\n")

RESULTS = config["results"]
if (_blocked := unwritable_folder(RESULTS)) is not None:
    sys.stderr.write(f"fibrepro: cannot write the results folder {RESULTS}: {_blocked} is "
                     "read-only or not yours (set results: in a config file to another)\n")
    sys.exit(1)
# a truncated artifact is removed (and so regenerated) whatever its modification time
remove_damaged(Path(RESULTS).rglob("*.nc"))
os.environ[REMOVE_DAMAGED_ENV] = "1"  # and a job's read_dataset removes what fails to read
ROOT = Path(workflow.basedir)
FIGURES = list(REGISTRY.FIGURES)  # every fibrepro/figures/fig_*.py
IMAGE_FORMATS = ["png", "svg"]


def figure_files(name):
    return expand(f"{RESULTS}/{name}/{name}.{{ext}}", ext=IMAGE_FORMATS)


def figure_code(name):
    """The package modules behind a figure: editing one reruns that figure only."""
    return source_files(f"fibrepro.figures.{name}")


include: "workflow/rules/kernels.smk"
include: "workflow/rules/ensembles.smk"
include: "workflow/rules/tol_check.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/validation.smk"
include: "workflow/rules/dt_check.smk"
include: "workflow/rules/render.smk"
include: "workflow/rules/numerics.smk"
include: "workflow/rules/book.smk"


rule all:
    default_target: True
    input:
        [figure_files(name) for name in FIGURES],
        f"{RESULTS}/book/_build/html/index.html",
