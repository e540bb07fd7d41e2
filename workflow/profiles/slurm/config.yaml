# snakemake --profile workflow/profiles/slurm : every rule as a SLURM job, through
# Snakemake's SLURM executor plugin (snakemake-executor-plugin-slurm, tested with 2.8.0
# against SLURM 22.05). See book/howto_cluster.md. Start it from the repository root on
# a login node; the jobs use the same .venv and working tree, so both must be on a file
# system that the compute nodes share.
executor: slurm
# SLURM jobs queued or running at once (the shards of the ensembles are the bulk).
jobs: 100
# Seconds to wait for a job's output file to show up on the login node after the job
# ended (network file systems show new files late).
latency-wait: 60
printshellcmds: true
# A failed job (a node lost, a time limit hit) is resubmitted once, with twice the
# time limit (runtime below grows with `attempt`).
retries: 1

# Job status. The plugin's default is `sacct`, which reads SLURM's accounting database
# (slurmdbd). Where a cluster has none, sacct only says "accounting storage is
# disabled", the plugin never learns that a job ended, and Snakemake waits for ever.
# `squeue --states=all` asks slurmctld, which keeps every finished job for MinJobAge
# seconds (300 by default). The plugin keeps to squeue only while MinJobAge is at least
# 3 x slurm-init-seconds-before-status-checks (here 120 s) and switches to sacct
# otherwise, so leave that setting at 40 unless you know your cluster's MinJobAge
# (`scontrol show config | grep MinJobAge`).
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 40
slurm-status-attempts: 5

default-resources:
  # Set these two for your cluster: uncomment them here (in a copy of this profile), or
  # see book/howto_cluster.md for the command line. Left unset, the plugin tries to
  # guess the account from your past jobs and submits to the default partition.
  # slurm_account: "your_account"
  # slurm_partition: "your_partition"
  # MB per job. A job runs two Snakemake processes (about 250 MB each) and the rule's
  # script (250-310 MB measured for a figure), so 1000 would be tight.
  mem_mb: 2000
  runtime: 30 * attempt  # minutes (sbatch -t)
  cpus_per_task: 1       # every rule is single-threaded

set-resources:
  # One shard of an ensemble (one thread): 10-120 s on one core (benchmarks/ensemble_build.py).
  ensemble_shard:
    mem_mb: 2000
    runtime: 15 * attempt
  ensemble_merge:
    mem_mb: 2000
    runtime: 10 * attempt
  # Closed forms and plots: seconds.
  fig_4_7_artifact:
    runtime: 10 * attempt
  fig_4_8_artifact:
    runtime: 10 * attempt
  render_figure:
    runtime: 10 * attempt
  # Sphinx builds the whole book in one process.
  book:
    mem_mb: 4000
    runtime: 30 * attempt
