# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in
# envs/requirements.txt).  Use:
#
#   snakemake --profile profiles/slurm --workflow-profile none                       # paper profile
#   snakemake --profile profiles/slurm --workflow-profile none --config size=full # full resolution
#
# `--workflow-profile none` skips profiles/default, whose memory budget (80 % of one
# workstation's RAM, shared by the running jobs) would otherwise throttle the cluster.
#
# What to set for your cluster:
#   slurm_partition  "" submits to the cluster's default partition (the one `sinfo` marks
#                    with *); set it where there is none or the default does not fit.
#   slurm_account    "" lets the plugin try to guess one and otherwise submits without -A
#                    (your default account); set it where the cluster requires one.
#   Set them in default-resources below (a --default-resources on the command line replaces
#   that whole list, so it would have to repeat mem_mb, runtime and cpus_per_task too).
#   slurm-status-command  the plugin polls job states with sacct by default; a cluster without
#                    accounting (no slurmdbd) needs squeue and a MinJobAge of >= 120 s:
#                    uncomment the line below or pass --slurm-status-command squeue.
# Every job is single-threaded: the integrator caps BLAS at one thread, and the
# map and Monte Carlo work is parallel across shards, not inside one.
# tests/cluster/run_cluster_test.sh runs this profile against a one-node SLURM (opt-in).
executor: slurm
# slurm-status-command: squeue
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
