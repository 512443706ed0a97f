# Simulations of Secs. 5.1-5.3.2: the modal analysis of the meshes, the linear model, the
# reduced-model time histories and the full-model runs (one job per case and model).
# Included from the Snakefile, which defines RUN (the result paths), JOB, MODEL, PROFILE, MEM_MB, BENCH and code().

# The modes of one (mesh, W_ob), solved once and read by every job, figure and the manuscript
# that builds that string (MODES in the Snakefile says which files each reads).
rule modes:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.modal"),
    output:
        RUN.pattern("modes/{mesh}_{wob}kN"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
    wildcard_constraints:
        mesh="[0-9]*n",
        wob="[0-9]+(\\.[0-9]+)?",
    benchmark:
        f"{BENCH}/modes/{{mesh}}_{{wob}}kN.tsv"
    resources:
        mem_mb=MEM_MB["modes"],
    log:
        f"logs/{SIZE}/modes/{{mesh}}_{{wob}}kN.log",
    shell:
        "{params.job[py]} -m drillstring.workflow modes --profile {params.job[profile]} "
        "--config {params.job[model]} --mesh {wildcards.mesh} --wob {wildcards.wob} --out {output} 2> {log}"


# Each job logs to stderr, which the shell sends to its log file: one writer per log.
rule modal_convergence:
    input:
        model=MODEL_INPUTS,
        modes=MODES["convergence"],
        code=code(),
    output:
        RUN.path("modal_convergence"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        profile_mesh=PROFILE.values["mesh"],
        wob=PROFILE.values["wob_reference"],
    benchmark:
        f"{BENCH}/modal_convergence.tsv"
    resources:
        mem_mb=MEM_MB["modal_convergence"],
    log:
        f"logs/{SIZE}/modal_convergence.log",
    shell:
        "{params.job[py]} -m drillstring.workflow modal_convergence --profile {params.job[profile]} "
        "--config {params.job[model]} --modes {input.modes} --out {output} 2> {log}"


rule linear_model:
    input:
        model=MODEL_INPUTS,
        modes=MODES["reference"],
        code=code(),
    output:
        RUN.path("linear_model"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        mesh=PROFILE.values["mesh"]["simulation"],
        wob=PROFILE.values["wob_reference"],
    benchmark:
        f"{BENCH}/linear_model.tsv"
    resources:
        mem_mb=MEM_MB["linear_model"],
    log:
        f"logs/{SIZE}/linear_model.log",
    shell:
        "{params.job[py]} -m drillstring.workflow linear_model --profile {params.job[profile]} "
        "--config {params.job[model]} --modes {input.modes} --out {output} 2> {log}"


rule time_histories_reduced:
    input:
        model=MODEL_INPUTS,
        modes=MODES["cases"],
        code=code("drillstring.regimes", "drillstring.timedomain"),
    output:
        RUN.path("reduced"),
    params:
        cases=CLAIMED_CASES,
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["time_histories"],
        mesh=PROFILE.values["mesh"]["simulation"],
    benchmark:
        f"{BENCH}/time_histories_reduced.tsv"
    resources:
        mem_mb=MEM_MB["time_histories_reduced"],
    log:
        f"logs/{SIZE}/time_histories_reduced.log",
    shell:
        "{params.job[py]} -m drillstring.workflow time_histories_reduced --profile {params.job[profile]} "
        "--config {params.job[model]} --modes {input.modes} --out {output} 2> {log}"


rule torque_budget:
    input:
        model=MODEL_INPUTS,
        modes=modes_files(SIM_MESH, [_CASES[c][0] for c in _CASE_GROUPS["torque_budget"]]),
        claims=CLAIMS_FILE,
        code=code("drillstring.torque_budget", "drillstring.claims"),
    output:
        RUN.path("torque_budget"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["time_histories"],
        mesh=PROFILE.values["mesh"]["simulation"],
    benchmark:
        f"{BENCH}/torque_budget.tsv"
    resources:
        mem_mb=MEM_MB["torque_budget"],
    log:
        f"logs/{SIZE}/torque_budget.log",
    shell:
        "{params.job[py]} -m drillstring.workflow torque_budget --profile {params.job[profile]} "
        "--config {params.job[model]} --modes {input.modes} --out {output} 2> {log}"


rule time_history_full:
    input:
        model=MODEL_INPUTS,
        modes=MODES["case"],
        code=code("drillstring.regimes", "drillstring.timedomain"),
    output:
        RUN.pattern("full/{case}_{model}"),
    params:
        cases=CLAIMED_CASES,
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["time_histories"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        case="c[0-9]+_[0-9]+",
        model="simplified|complete",
    benchmark:
        f"{BENCH}/time_history_full/{{case}}_{{model}}.tsv"
    resources:
        mem_mb=MEM_MB["time_history_full"],
    log:
        f"logs/{SIZE}/full_{{case}}_{{model}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow time_history_full --profile {params.job[profile]} "
        "--config {params.job[model]} --case {wildcards.case} --model {wildcards.model} --modes {input.modes} --out {output} 2> {log}"
