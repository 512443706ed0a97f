# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in
# envs/requirements.txt).  Use:
#
#   snakemake --profile profiles/slurm                       # paper profile
#   snakemake --profile profiles/slurm --config profile=full # the dissertation's full resolution
#
# Set your partition/account below (or with --default-resources slurm_partition=...).
# Every job is single-threaded: the integrator caps BLAS at one thread, and the
# map and Monte Carlo work is parallel across shards, not inside one.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_partition: ""
  slurm_account: ""
  cpus_per_task: 1
  mem_mb: 1000
  runtime: 20
set-resources:
  modal_convergence:
    mem_mb: 2000
    runtime: 10
  time_histories_reduced:
    mem_mb: 2000
    runtime: 60
  time_history_full:
    mem_mb: 4000
    runtime: 240
  map_shard:
    # one shard = 3 W_ob rows x 21 speeds x 100 s: ~5 min on one core, < 1 GB
    mem_mb: 2000
    runtime: 60
  map_gather:
    mem_mb: 1000
    runtime: 10
