# The identification of the open stabilizer values (README, "Identified values"; not in the
# dissertation).  Included from the Snakefile (ID_CANDIDATES, STUDY).  Its figure is drawn by
# rules/figures.smk.

# One job per candidate, then the ranking.
rule identification_candidate:
    input:
        study=STUDY,
        model=MODEL_INPUTS,
        code=code("drillstring.identification"),
    output:
        RUN.pattern("identification/{candidate}"),
    params:
        cases=CLAIMED_CASES,
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["identification"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        candidate="[a-z0-9]+-k[0-9]+",
    benchmark:
        f"{BENCH}/identification_candidate/{{candidate}}.tsv"
    resources:
        mem_mb=MEM_MB["identification_candidate"],
        runtime=30,
    log:
        f"logs/{SIZE}/identification/{{candidate}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow identification_candidate --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --candidate {wildcards.candidate} --out {output} 2> {log}"


rule identification:
    input:
        study=STUDY,
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        code=code("drillstring.identification"),
        runs=[RUN.path("identification/{candidate}", candidate=c) for c in ID_CANDIDATES],
    output:
        RUN.path("identification"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
    benchmark:
        f"{BENCH}/identification.tsv"
    resources:
        mem_mb=MEM_MB["identification"],
    log:
        f"logs/{SIZE}/identification/rank.log",
    shell:
        "{params.job[py]} -m drillstring.workflow identification --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --out {output} --inputs {input.runs} 2> {log}"


rule lever_arm_comparison:
    input:
        study=STUDY,
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        code=code("drillstring.identification"),
    output:
        RUN.path("lever_arm"),
    params:
        cases=CLAIMED_CASES,
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["identification"],
        mesh=PROFILE.values["mesh"]["simulation"],
    benchmark:
        f"{BENCH}/lever_arm_comparison.tsv"
    resources:
        mem_mb=MEM_MB["lever_arm_comparison"],
        runtime=30,
    log:
        f"logs/{SIZE}/lever_arm.log",
    shell:
        "{params.job[py]} -m drillstring.workflow lever_arm_comparison --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --out {output} 2> {log}"


# The sensitivity of the contact-induced torsion to the values the text leaves open (config/sensitivity.yaml;
# README, "Contact-induced torsion"): one job per candidate, then the table.
rule sensitivity_candidate:
    input:
        study=SENSITIVITY,
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        code=code("drillstring.sensitivity", "drillstring.identification", "drillstring.torque_budget"),
    output:
        RUN.pattern("sensitivity/{candidate}"),
    params:
        cases=CLAIMED_CASES,
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["identification"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        candidate="[a-z0-9_]+",
    benchmark:
        f"{BENCH}/sensitivity_candidate/{{candidate}}.tsv"
    resources:
        mem_mb=MEM_MB["sensitivity_candidate"],
        runtime=30,
    log:
        f"logs/{SIZE}/sensitivity/{{candidate}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow sensitivity_candidate --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --candidate {wildcards.candidate} --out {output} 2> {log}"


rule sensitivity:
    input:
        study=SENSITIVITY,
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        code=code("drillstring.sensitivity", "drillstring.identification"),
        runs=[RUN.path("sensitivity/{candidate}", candidate=c) for c in SENS_CANDIDATES],
    output:
        RUN.path("sensitivity"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
    benchmark:
        f"{BENCH}/sensitivity.tsv"
    resources:
        mem_mb=MEM_MB["sensitivity"],
    log:
        f"logs/{SIZE}/sensitivity/table.log",
    shell:
        "{params.job[py]} -m drillstring.workflow sensitivity --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --out {output} --inputs {input.runs} 2> {log}"
