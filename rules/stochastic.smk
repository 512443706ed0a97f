# Random damping, Sec. 5.4: the dispersion of the damping ratios (Figs. 5.17-5.18), the FRF
# bands (Figs. 5.19-5.21) and the Monte Carlo probability maps (Figs. 5.22-5.24).  Included
# from the Snakefile (P_GRID).

rule dispersion:
    input:
        model=MODEL_INPUTS,
        modes=MODES["reference"],
        code=code("drillstring.stochastic", "drillstring.timedomain"),
    output:
        RUN.path("dispersion"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["stochastic"],
    benchmark:
        f"{BENCH}/dispersion.tsv"
    resources:
        mem_mb=MEM_MB["dispersion"],
    log:
        f"logs/{SIZE}/dispersion.log",
    shell:
        "{params.job[py]} -m drillstring.workflow dispersion --profile {params.job[profile]} "
        "--config {params.job[model]} --modes {input.modes} --out {output} 2> {log}"


rule frf_bands:
    input:
        model=MODEL_INPUTS,
        modes=MODES["reference"],
        code=code("drillstring.stochastic", "drillstring.timedomain"),
    output:
        RUN.path("frf_bands"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["stochastic"],
    benchmark:
        f"{BENCH}/frf_bands.tsv"
    resources:
        mem_mb=MEM_MB["frf_bands"],
        runtime=30,
    log:
        f"logs/{SIZE}/frf_bands.log",
    shell:
        "{params.job[py]} -m drillstring.workflow frf_bands --profile {params.job[profile]} "
        "--config {params.job[model]} --modes {input.modes} --out {output} 2> {log}"


rule probability_shard:
    input:
        model=MODEL_INPUTS,
        modes=MODES["probability_shard"],
        code=code("drillstring.maps"),
    output:
        ensure(RUN.pattern("pmap_shard/{damping}/{shard}"), non_empty=True),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["probability_maps"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        damping="|".join(DAMPING_MODELS),
        shard="[0-9]{3}",
    benchmark:
        f"{BENCH}/probability_shard/{{damping}}_{{shard}}.tsv"
    resources:
        mem_mb=MEM_MB["probability_shard"],
        runtime=120,
    log:
        f"logs/{SIZE}/probability/{{damping}}_shard_{{shard}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow probability_shard --profile {params.job[profile]} "
        "--config {params.job[model]} --damping {wildcards.damping} --shard {wildcards.shard} --modes {input.modes} --out {output} 2> {log}"


rule probability_gather:
    input:
        shards=lambda wc: [RUN.path("pmap_shard/{damping}/{shard}", damping=wc.damping, shard=f"{i:03d}")
                           for i in range(P_GRID.n_shards)],
        code=code("drillstring.maps"),
    # update: Snakemake keeps the map until the job has read and verified every shard, and restores it
    # when the job fails (a damaged shard); the failure names the shard and how to rebuild it
    output:
        update(RUN.pattern("pmap_{damping}")),
    params:
        job=JOB,
    wildcard_constraints:
        damping="|".join(DAMPING_MODELS),
    benchmark:
        f"{BENCH}/probability_gather/{{damping}}.tsv"
    resources:
        mem_mb=MEM_MB["probability_gather"],
    log:
        f"logs/{SIZE}/probability/{{damping}}_gather.log",
    shell:
        "{params.job[py]} -m drillstring.workflow gather --profile {params.job[profile]} --config {params.job[model]} "
        "--inputs {input.shards} --out {output} 2> {log}"
