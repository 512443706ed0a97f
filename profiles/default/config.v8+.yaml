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
