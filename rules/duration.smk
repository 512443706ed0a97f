# The identification of the run duration (config/duration_study.yaml; issue 38): one job per candidate
# duration, each the identification study's points at that duration, then the ranking.  Included from the
# Snakefile after rules/identification.smk; the jobs have the identification candidates' sizes, so they
# take their memory.
from drillstring.duration_study import candidates as _duration_candidates  # noqa: E402

DURATION_STUDY = "config/duration_study.yaml"
DURATION_CANDIDATES = list(_duration_candidates(ROOT / DURATION_STUDY))


rule duration_candidate:
    input:
        study=DURATION_STUDY,
        model=MODEL_INPUTS,
        code=code("drillstring.duration_study", "drillstring.identification"),
    output:
        RUN.pattern("duration/{candidate}"),
    params:
        cases=CLAIMED_CASES,
        job=JOB,
        model_hash=MODEL.hash,
        sizes=PROFILE.values["identification"],
        ensemble={k: PROFILE.values["time_histories"][k]
                  for k in ("ensemble_size", "ensemble_amplitude", "ensemble_seed")},
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        candidate="t[0-9.]+",
    benchmark:
        f"{BENCH}/duration_candidate/{{candidate}}.tsv"
    resources:
        mem_mb=MEM_MB["identification_candidate"],
        runtime=30,
    log:
        f"logs/{SIZE}/duration/{{candidate}}.log",
    shell:
        "{params.job[py]} -m drillstring.duration_study candidate --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --candidate {wildcards.candidate} --out {output} 2> {log}"


rule duration_study:
    input:
        study=DURATION_STUDY,
        model=MODEL_INPUTS,
        claims=CLAIMS_FILE,
        code=code("drillstring.duration_study", "drillstring.identification"),
        runs=[RUN.path("duration/{candidate}", candidate=c) for c in DURATION_CANDIDATES],
    output:
        RUN.path("duration_study"),
    params:
        job=JOB,
        model_hash=MODEL.hash,
    resources:
        mem_mb=MEM_MB["identification"],
    log:
        f"logs/{SIZE}/duration/rank.log",
    shell:
        "{params.job[py]} -m drillstring.duration_study rank --profile {params.job[profile]} "
        "--config {params.job[model]} --study {input.study} --out {output} --inputs {input.runs} 2> {log}"
