# The dynamic maps of Sec. 5.3.3 (Figs. 5.14-5.16).  Included from the Snakefile (MAP_GRID).

# Dynamic maps: shards of whole W_ob rows (one batch per W_ob), gathered per damping model.
rule map_shard:
    input:
        model=MODEL_INPUTS,
        modes=MODES["map_shard"],
        code=code("drillstring.maps"),
    output:
        ensure(RUN.pattern("map_shard/{damping}/{shard}"), non_empty=True),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        maps=PROFILE.values["maps"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        damping="|".join(DAMPING_MODELS),
        shard="[0-9]{3}",
    benchmark:
        f"{BENCH}/map_shard/{{damping}}_{{shard}}.tsv"
    resources:
        mem_mb=MEM_MB["map_shard"],
        runtime=60,
    log:
        f"logs/{SIZE}/maps/{{damping}}_shard_{{shard}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow map_shard --profile {params.job[profile]} "
        "--config {params.job[model]} --damping {wildcards.damping} --shard {wildcards.shard} --modes {input.modes} --out {output} 2> {log}"


rule map_gather:
    input:
        shards=lambda wc: [RUN.path("map_shard/{damping}/{shard}", damping=wc.damping, shard=f"{i:03d}")
                           for i in range(MAP_GRID.n_shards)],
        code=code("drillstring.maps"),
    # update: Snakemake keeps the map until the job has read and verified every shard, and restores it
    # when the job fails (a damaged shard); the failure names the shard and how to rebuild it
    output:
        update(RUN.pattern("map_{damping}")),
    params:
        job=JOB,
    wildcard_constraints:
        damping="|".join(DAMPING_MODELS),
    benchmark:
        f"{BENCH}/map_gather/{{damping}}.tsv"
    resources:
        mem_mb=MEM_MB["map_gather"],
    log:
        f"logs/{SIZE}/maps/{{damping}}_gather.log",
    shell:
        "{params.job[py]} -m drillstring.workflow gather --profile {params.job[profile]} --config {params.job[model]} "
        "--inputs {input.shards} --out {output} 2> {log}"
