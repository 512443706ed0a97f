# Workflow profile that Snakemake applies to every run of this Snakefile unless
# --workflow-profile names another one (or `none`).
#
# resources: the memory budget of the machine, shared by the jobs that run at once.
# Every rule declares its peak as resources: mem_mb (Snakefile, MEM_MB), and the
# scheduler never starts a set of jobs whose declared memory adds up to more than this.
# 19,600 MB is 80 % of a 24 GiB workstation; on a larger or smaller machine pass
# --resources mem_mb=<80 % of its RAM in MB>.  On a cluster (profiles/slurm) each job
# gets its own memory: run there with --workflow-profile none.
resources:
  mem_mb: 19600
rerun-incomplete: true
# Snakemake's default --max-jobs-per-timespan is 100/1s. Every scheduling pass then arms a
# new one-second timer, and every job that finishes adds a pass, so on a run of 155 jobs the
# passes per second grow with the jobs done (38 a second after 40 jobs, 58 after 57, about
# 1.7 ms each): measured on a 2-core machine, the scheduler took 6.9 % of the run's CPU time
# and a quarter of a core by the end, time the two jobs could not have. The same rate over a
# ten-second window arms ten times fewer passes (quick workflow: the scheduler's own CPU
# 32.9 s against 72.1 s, wall 434 s against 486 s). The price is up to ten seconds of waiting
# at the start and the end of a run.
max-jobs-per-timespan: "1000/10s"
