# Drill-string reproduction workflow.
#
#   snakemake --cores 2                         # default profile (paper)
#   snakemake --cores 2 --config profile=quick  # small sizes, for CI
#
# Simulation rules write stamped result files under results/<profile>/; plotting
# rules run one notebook each (notebooks/<figure>.py) and write the figure and the
# numbers behind it to figures/<profile>/.  Restyling a figure reruns only its
# plotting rule.  A simulation rule reruns when the parameters it depends on change
# (their hashes are rule params).

import os
import sys
from pathlib import Path

ROOT = Path(workflow.basedir)
# One BLAS thread per job: parallelism comes from the jobs (--cores), and the
# integrator's small products are many times slower with contending threads.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
sys.path.insert(0, str(ROOT / "src"))
from drillstring.config import load_model, load_profile  # noqa: E402  (validates the files)

PROFILE_NAME = config.get("profile", "paper")
# The model file of this run: every job, notebook and the report read it through $DRILLSTRING_MODEL.
MODEL_FILE = Path(config.get("model", str(ROOT / "config" / "model.yaml"))).resolve()
MODEL = load_model(MODEL_FILE)
os.environ["DRILLSTRING_MODEL"] = str(MODEL_FILE)
PROFILE = load_profile(PROFILE_NAME)
RES = f"results/{PROFILE_NAME}"
FIG = f"figures/{PROFILE_NAME}"
PY = sys.executable

# Peak memory of one job of each rule (MB), declared to the scheduler as resources: mem_mb.
# Measured at the paper profile from the benchmark files (max_rss) that every rule writes to
# logs/<profile>/benchmarks/, rounded up with a margin; README "Profiles and their cost" lists
# the measured peaks.  profiles/default caps the sum of the running jobs at 80 % of the RAM.
MEM_MB = {
    "modal_convergence": 1000,
    "linear_model": 800,
    "time_histories_reduced": 800,
    "time_history_full": 1500,
    "map_shard": 800,
    "map_gather": 500,
    "dispersion": 800,
    "frf_bands": 800,
    "probability_shard": 1000,
    "probability_gather": 500,
    "figure": 1200,
    "tables": 600,
    "manuscript": 1000,
    "identification_candidate": 800,
    "identification": 300,
    "lever_arm_comparison": 800,
}
BENCH = f"logs/{PROFILE_NAME}/benchmarks"

# figure notebook -> result files it reads
FIGURES = {
    "fig_3_4_bit_torque": [],
    "fig_3_5_friction": [],
    "fig_5_1_eccentricity": [],
    "fig_a_2_axial_force": [],
    "fig_4_1_damping_fits": [f"{RES}/linear_model.json"],
    "fig_5_10_damping_ratios": [f"{RES}/linear_model.json"],
    "fig_5_2_natural_frequencies": [f"{RES}/modal_convergence.npz"],
    "fig_5_4_mac": [f"{RES}/modal_convergence.npz"],
}
FULL_CASES = ["c220_40", "c100_80", "c220_60"]  # Figs. 5.5-5.7 and D.1-D.3
FULL_RUNS = [f"{RES}/full/{case}_{model}.npz" for case in FULL_CASES for model in ("simplified", "complete")]
FIGURES.update({
    "fig_5_5_complete_vs_simplified_220kN_40rpm": FULL_RUNS,
    "fig_5_6_complete_vs_simplified_100kN_80rpm": FULL_RUNS,
    "fig_5_7_complete_vs_simplified_220kN_60rpm": FULL_RUNS,
    "fig_5_8_bit_speed_cases": [f"{RES}/time_histories_reduced.npz"],
    "fig_5_9_whirl_cases": [f"{RES}/time_histories_reduced.npz"],
    "fig_5_11_damping_models_100kN_80rpm": [f"{RES}/time_histories_reduced.npz"],
    "fig_5_12_damping_models_220kN_40rpm": [f"{RES}/time_histories_reduced.npz"],
    "fig_5_13_damping_models_220kN_60rpm": [f"{RES}/time_histories_reduced.npz"],
    "fig_d_1_full_vs_reduced_100kN_80rpm": FULL_RUNS + [f"{RES}/time_histories_reduced.npz"],
    "fig_d_2_full_vs_reduced_220kN_40rpm": FULL_RUNS + [f"{RES}/time_histories_reduced.npz"],
    "fig_d_3_full_vs_reduced_220kN_60rpm": FULL_RUNS + [f"{RES}/time_histories_reduced.npz"],
})
from drillstring.maps import grid as _map_grid  # noqa: E402

MAP_GRID = _map_grid(PROFILE)
MAP_DAMPING = MAP_GRID.damping
MAP_FIGURES = {"rayleigh": "fig_5_14_map_rayleigh", "adapted": "fig_5_15_map_adapted", "polynomial": "fig_5_16_map_polynomial"}
for _d in MAP_DAMPING:
    # 5.15 and 5.16 compare with the Rayleigh map
    FIGURES[MAP_FIGURES[_d]] = sorted({f"{RES}/maps/map_{_d}.nc", f"{RES}/maps/map_rayleigh.nc"})
from drillstring.maps import pgrid as _pgrid  # noqa: E402

P_GRID = _pgrid(PROFILE)
PROB_FIGURES = {"rayleigh": "fig_5_22_probability_rayleigh", "adapted": "fig_5_23_probability_adapted",
                "polynomial": "fig_5_24_probability_polynomial"}
PROB_MAPS = [f"{RES}/probability/pmap_{d}.nc" for d in P_GRID.damping]
for _d in P_GRID.damping:
    FIGURES[PROB_FIGURES[_d]] = [f"{RES}/probability/pmap_{_d}.nc"]
FIGURES["fig_mc_convergence"] = PROB_MAPS
FIGURES["fig_5_17_dispersion_error"] = [f"{RES}/dispersion.npz"]
FIGURES["fig_5_18_dispersion_ratios"] = [f"{RES}/dispersion.npz"]
for _n, _d in (("19", "rayleigh"), ("20", "adapted"), ("21", "polynomial")):
    FIGURES[f"fig_5_{_n}_frf_{_d}"] = [f"{RES}/frf_bands.npz"]
TABLES = ["table_4_1", "table_5_1", "table_5_2"]
from drillstring.identification import candidates as _candidates  # noqa: E402

ID_CANDIDATES = list(_candidates(MODEL, PROFILE))
STUDY = "config/identification.yaml"
NOTEBOOKS = list(FIGURES) + ["tables", "identification"]

# Environment a notebook reads its paths from (drillstring.figures.context).
NB_ENV = f"DRILLSTRING_PROFILE={PROFILE_NAME} DRILLSTRING_RESULTS={ROOT}/{RES} MPLBACKEND=Agg"
# One job per notebook: executing it writes the figure, its numbers and the executed notebook.
RUN_NB = (
    "{NB_ENV} DRILLSTRING_FIGURES={ROOT}/{FIG} {PY} -m jupytext --to ipynb --execute "
    "--output {output.notebook}.tmp.ipynb {input.notebook} > {log} 2>&1 && mv {output.notebook}.tmp.ipynb {output.notebook}"
)


# target rules: they run nothing
localrules:
    all,
    figures,


rule all:
    input:
        f"manuscript/build/{PROFILE_NAME}/reproduction.pdf",
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{fig}}.json", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        expand(f"rendered/{PROFILE_NAME}/{{nb}}.ipynb", nb=NOTEBOOKS),
        f"{FIG}/identification.png",


rule figures:
    input:
        f"{FIG}/identification.png",
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),


# ---------------------------------------------------------------- simulations
rule modal_convergence:
    output:
        f"{RES}/modal_convergence.npz",
    params:
        model_hash=MODEL.hash,
        profile_mesh=PROFILE.values["mesh"],
        wob=PROFILE.values["wob_reference"],
    benchmark:
        f"{BENCH}/modal_convergence.tsv"
    resources:
        mem_mb=MEM_MB["modal_convergence"],
    log:
        f"logs/{PROFILE_NAME}/modal_convergence.log",
    shell:
        "{PY} -m drillstring.workflow modal_convergence --profile {PROFILE_NAME} --out {output} --log {log}"


rule linear_model:
    output:
        f"{RES}/linear_model.json",
    params:
        model_hash=MODEL.hash,
        mesh=PROFILE.values["mesh"]["simulation"],
        wob=PROFILE.values["wob_reference"],
    benchmark:
        f"{BENCH}/linear_model.tsv"
    resources:
        mem_mb=MEM_MB["linear_model"],
    log:
        f"logs/{PROFILE_NAME}/linear_model.log",
    shell:
        "{PY} -m drillstring.workflow linear_model --profile {PROFILE_NAME} --out {output} --log {log}"


rule time_histories_reduced:
    output:
        f"{RES}/time_histories_reduced.npz",
    params:
        model_hash=MODEL.hash,
        sizes=PROFILE.values["time_histories"],
        mesh=PROFILE.values["mesh"]["simulation"],
    benchmark:
        f"{BENCH}/time_histories_reduced.tsv"
    resources:
        mem_mb=MEM_MB["time_histories_reduced"],
    log:
        f"logs/{PROFILE_NAME}/time_histories_reduced.log",
    shell:
        "{PY} -m drillstring.workflow time_histories_reduced --profile {PROFILE_NAME} --out {output} --log {log}"


rule time_history_full:
    output:
        f"{RES}/full/{{case}}_{{model}}.npz",
    params:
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
        f"logs/{PROFILE_NAME}/full_{{case}}_{{model}}.log",
    shell:
        "{PY} -m drillstring.workflow time_history_full --profile {PROFILE_NAME} --case {wildcards.case} "
        "--model {wildcards.model} --out {output} --log {log}"


# Dynamic maps: shards of whole W_ob rows (one batch per W_ob), gathered per damping model.
rule map_shard:
    output:
        f"{RES}/maps/{{damping}}/shard_{{shard}}.nc",
    params:
        model_hash=MODEL.hash,
        maps=PROFILE.values["maps"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        damping="rayleigh|adapted|polynomial",
        shard="[0-9]{3}",
    benchmark:
        f"{BENCH}/map_shard/{{damping}}_{{shard}}.tsv"
    resources:
        mem_mb=MEM_MB["map_shard"],
        runtime=60,
    log:
        f"logs/{PROFILE_NAME}/maps/{{damping}}_shard_{{shard}}.log",
    shell:
        "{PY} -m drillstring.workflow map_shard --profile {PROFILE_NAME} --damping {wildcards.damping} "
        "--shard {wildcards.shard} --out {output} --log {log} 2>> {log}"


rule map_gather:
    input:
        lambda wc: [f"{RES}/maps/{wc.damping}/shard_{i:03d}.nc" for i in range(MAP_GRID.n_shards)],
    output:
        f"{RES}/maps/map_{{damping}}.nc",
    wildcard_constraints:
        damping="rayleigh|adapted|polynomial",
    benchmark:
        f"{BENCH}/map_gather/{{damping}}.tsv"
    resources:
        mem_mb=MEM_MB["map_gather"],
    log:
        f"logs/{PROFILE_NAME}/maps/{{damping}}_gather.log",
    shell:
        "{PY} -c \"import sys; from drillstring.maps import gather; gather(sys.argv[2:], out=sys.argv[1])\" "
        "{output} {input} > {log} 2>&1"


# Stochastic damping (Sec. 5.4)
rule dispersion:
    output:
        f"{RES}/dispersion.npz",
    params:
        model_hash=MODEL.hash,
        sizes=PROFILE.values["stochastic"],
    benchmark:
        f"{BENCH}/dispersion.tsv"
    resources:
        mem_mb=MEM_MB["dispersion"],
    log:
        f"logs/{PROFILE_NAME}/dispersion.log",
    shell:
        "{PY} -m drillstring.workflow dispersion --profile {PROFILE_NAME} --out {output} --log {log}"


rule frf_bands:
    output:
        f"{RES}/frf_bands.npz",
    params:
        model_hash=MODEL.hash,
        sizes=PROFILE.values["stochastic"],
    benchmark:
        f"{BENCH}/frf_bands.tsv"
    resources:
        mem_mb=MEM_MB["frf_bands"],
        runtime=30,
    log:
        f"logs/{PROFILE_NAME}/frf_bands.log",
    shell:
        "{PY} -m drillstring.workflow frf_bands --profile {PROFILE_NAME} --out {output} --log {log}"


rule probability_shard:
    output:
        f"{RES}/probability/{{damping}}/shard_{{shard}}.nc",
    params:
        model_hash=MODEL.hash,
        sizes=PROFILE.values["probability_maps"],
        mesh=PROFILE.values["mesh"]["simulation"],
    wildcard_constraints:
        damping="rayleigh|adapted|polynomial",
        shard="[0-9]{3}",
    benchmark:
        f"{BENCH}/probability_shard/{{damping}}_{{shard}}.tsv"
    resources:
        mem_mb=MEM_MB["probability_shard"],
        runtime=120,
    log:
        f"logs/{PROFILE_NAME}/probability/{{damping}}_shard_{{shard}}.log",
    shell:
        "{PY} -m drillstring.workflow probability_shard --profile {PROFILE_NAME} --damping {wildcards.damping} "
        "--shard {wildcards.shard} --out {output} --log {log} 2>> {log}"


rule probability_gather:
    input:
        lambda wc: [f"{RES}/probability/{wc.damping}/shard_{i:03d}.nc" for i in range(P_GRID.n_shards)],
    output:
        f"{RES}/probability/pmap_{{damping}}.nc",
    wildcard_constraints:
        damping="rayleigh|adapted|polynomial",
    benchmark:
        f"{BENCH}/probability_gather/{{damping}}.tsv"
    resources:
        mem_mb=MEM_MB["probability_gather"],
    log:
        f"logs/{PROFILE_NAME}/probability/{{damping}}_gather.log",
    shell:
        "{PY} -c \"import sys; from drillstring.maps import gather; gather(sys.argv[2:], out=sys.argv[1])\" "
        "{output} {input} > {log} 2>&1"


# Identification of the open stabilizer values (README, "Identified values"): one job per candidate.
rule identification_candidate:
    input:
        STUDY,
    output:
        f"{RES}/identification/{{candidate}}.json",
    params:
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
        f"logs/{PROFILE_NAME}/identification/{{candidate}}.log",
    shell:
        "{PY} -m drillstring.workflow identification_candidate --profile {PROFILE_NAME} "
        "--candidate {wildcards.candidate} --out {output} --log {log}"


rule identification:
    input:
        study=STUDY,
        runs=expand(f"{RES}/identification/{{candidate}}.json", candidate=ID_CANDIDATES),
    output:
        f"{RES}/identification.json",
    params:
        model_hash=MODEL.hash,
    benchmark:
        f"{BENCH}/identification.tsv"
    resources:
        mem_mb=MEM_MB["identification"],
    log:
        f"logs/{PROFILE_NAME}/identification/rank.log",
    shell:
        "{PY} -m drillstring.workflow identification --profile {PROFILE_NAME} --out {output} --log {log} "
        "--inputs {input.runs}"


rule lever_arm_comparison:
    input:
        STUDY,
    output:
        f"{RES}/lever_arm.json",
    params:
        model_hash=MODEL.hash,
        sizes=PROFILE.values["identification"],
        mesh=PROFILE.values["mesh"]["simulation"],
    benchmark:
        f"{BENCH}/lever_arm_comparison.tsv"
    resources:
        mem_mb=MEM_MB["lever_arm_comparison"],
        runtime=30,
    log:
        f"logs/{PROFILE_NAME}/lever_arm.log",
    shell:
        "{PY} -m drillstring.workflow lever_arm_comparison --profile {PROFILE_NAME} --out {output} --log {log}"


rule identification_figure:
    input:
        notebook="notebooks/identification.py",
        data=[f"{RES}/identification.json", f"{RES}/lever_arm.json"],
        plotting=["src/drillstring/figures.py"],
    output:
        png=report(f"{FIG}/identification.png", category="Identification of the open values"),
        data=f"{FIG}/identification.json",
        notebook=f"rendered/{PROFILE_NAME}/identification.ipynb",
    params:
        model_hash=MODEL.hash,
    benchmark:
        f"{BENCH}/figure/identification.tsv"
    resources:
        mem_mb=MEM_MB["figure"],
    log:
        f"logs/{PROFILE_NAME}/identification.log",
    shell:
        RUN_NB


# ---------------------------------------------------------------- figures
# One plotting rule per chapter so that `snakemake --report` groups the figures.
CHAPTERS = {
    "fig_3_": "Chapter 3: drill-string model",
    "fig_4_": "Chapter 4: damping models",
    "fig_5_": "Chapter 5: results",
    "fig_mc_": "Chapter 5: results",
    "fig_a_": "Appendix A: axial force",
    "fig_d_": "Appendix D: modal reduction",
}
for _prefix, _chapter in CHAPTERS.items():

    rule:
        name:
            f"figure_{_prefix.strip('_')}"
        input:
            notebook="notebooks/{fig}.py",
            data=lambda wc: FIGURES[wc.fig],
            # the shared drawing code: restyling a family of figures reruns exactly those plots
            plotting=["src/drillstring/figures.py"] + sorted(str(p) for p in (ROOT / "src/drillstring/plots").glob("*.py")),
        output:
            png=report(f"{FIG}/{{fig}}.png", category=_chapter),
            data=f"{FIG}/{{fig}}.json",
            notebook=f"rendered/{PROFILE_NAME}/{{fig}}.ipynb",
        params:
            model_hash=MODEL.hash,
        wildcard_constraints:
            fig=_prefix + "[A-Za-z0-9_]+",
        benchmark:
            f"{BENCH}/figure/{{fig}}.tsv"
        resources:
            mem_mb=MEM_MB["figure"],
        log:
            f"logs/{PROFILE_NAME}/{{fig}}.log",
        shell:
            RUN_NB


rule tables:
    input:
        notebook="notebooks/tables.py",
    output:
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        f"{FIG}/tables.json",
        notebook=f"rendered/{PROFILE_NAME}/tables.ipynb",
    params:
        model_hash=MODEL.hash,
    benchmark:
        f"{BENCH}/tables.tsv"
    resources:
        mem_mb=MEM_MB["tables"],
    log:
        f"logs/{PROFILE_NAME}/tables.log",
    shell:
        RUN_NB


rule manuscript:
    input:
        "manuscript/main.typ",
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        f"{FIG}/identification.png",
        f"{RES}/linear_model.json",
        f"{RES}/modal_convergence.npz",
        f"{RES}/identification.json",
        f"{RES}/lever_arm.json",
    output:
        pdf=report(f"manuscript/build/{PROFILE_NAME}/reproduction.pdf", category="Manuscript"),
        numbers=f"manuscript/build/{PROFILE_NAME}/numbers.json",
    benchmark:
        f"{BENCH}/manuscript.tsv"
    resources:
        mem_mb=MEM_MB["manuscript"],
    log:
        f"logs/{PROFILE_NAME}/manuscript.log",
    shell:
        "{PY} -m drillstring.manuscript --profile {PROFILE_NAME} --out {output.pdf} > {log} 2>&1"
