# The locked-torsion classification of the Rayleigh map's contact and backward whirl (issue 38;
# drillstring.mechanisms).  Included from the Snakefile; a target of its own, outside `all`.
rule mechanisms:
    input:
        model=MODEL_INPUTS,
        the_map=RUN.path("map_rayleigh"),
        code=code_files("drillstring.cli", "drillstring.mechanisms", toplevel_only=("drillstring.cli",)),
    output:
        RUN.path("mechanisms"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        maps=PROFILE.values["maps"],
    benchmark:
        f"{BENCH}/mechanisms/rayleigh.tsv"
    resources:
        mem_mb=MEM_MB["mechanisms"],
        runtime=120,
    log:
        f"logs/{SIZE}/mechanisms/rayleigh.log",
    shell:
        "{params.job[py]} -m drillstring.cli mechanisms --profile {params.job[profile]} --config {params.job[model]} "
        "--map {input.the_map} --out {output} 2> {log}"
