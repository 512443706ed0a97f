# Default local run on a 2-core workstation: snakemake --profile profiles/local
cores: 2
printshellcmds: true
rerun-incomplete: true
