# Drill-string reproduction workflow.
#
#   snakemake --cores 2                                 # default size (paper)
#   snakemake --cores 2 --config size=quick             # small sizes, for CI
#   snakemake --cores 2 --config model=config/variants/stabilizers_k1e6.yaml
#
# Simulation rules write stamped result files under results/<size>/; plotting rules run one
# notebook each (notebooks/<figure>.py) and write the figure and the numbers behind it to
# figures/<size>/.  A rule reruns when its inputs change: the model file (and the file a variant
# extends), the library modules it runs (drillstring.provenance.code_files follows the imports),
# its notebook, or the sizes and hashes passed as params.
#
# `snakemake --lint`: every rule is linted clean except "Specify a conda environment or container
# for each rule".  That one is deliberate: the software is the pinned virtual environment of
# envs/requirements.txt (README, Quickstart) that runs Snakemake itself; the rules call its Python
# (params.py) and declare no conda environment, and the README makes no --use-conda claim.

import os
import re
import shlex
import sys
from pathlib import Path

ROOT = Path(workflow.basedir)
# One BLAS thread per job: parallelism comes from the jobs (--cores), and the
# integrator's small products are many times slower with contending threads.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
sys.path.insert(0, str(ROOT / "src"))
from drillstring.config import ConfigError, load_model, load_profile, model_files  # noqa: E402
from drillstring.provenance import code_files  # noqa: E402



def _stop(message):
    """A configuration error of the run: one line on stderr, exit status 2, nothing scheduled."""
    print(f"snakemake: error: {message}", file=sys.stderr)
    sys.exit(2)


# The workflow size: --config size=<name> (a file config/profiles/<name>.yaml).  The former key
# `profile` still works, with a warning: it reads like Snakemake's own --profile option.
_key = "size"
if "profile" in config:
    if "size" in config:
        _stop(f"--config profile={config['profile']} size={config['size']}: give only size (profile is its "
              f"deprecated spelling)")
    _key = "profile"
    print(f"warning: --config profile={config['profile']} is deprecated (it is not Snakemake's --profile); "
          f"use --config size=<name>", file=sys.stderr)
SIZE = str(config.get("size", config.get("profile", "paper")))
if not re.fullmatch(r"[a-z][a-z0-9_]*", SIZE):
    _stop(f"--config {_key}={SIZE!r}: must be the name of a file in config/profiles/ (lowercase letters, "
          f"digits, _), not a path; results land in results/<size>/")
# The model file of this run: an input of every rule that reads it and passed to each job
# (--config), notebook (DRILLSTRING_MODEL on its command line) and the report.
_model = Path(str(config.get("model", "config/model.yaml")))
_model = (_model if _model.is_absolute() else Path.cwd() / _model).resolve()
PROFILE_FILE = f"config/profiles/{SIZE}.yaml"  # this checkout's file, passed to every job and notebook
if not (ROOT / PROFILE_FILE).is_file():
    _stop(f"--config {_key}={SIZE!r}: unknown; available sizes are "
          f"{sorted(p.stem for p in (ROOT / 'config' / 'profiles').glob('*.yaml'))}")
try:
    PROFILE = load_profile(ROOT / PROFILE_FILE)
    MODEL = load_model(_model)
    _model_files = model_files(_model)
except ConfigError as exc:
    _stop(" | ".join(line.strip() for line in str(exc).splitlines()))


def _rel(path):
    path = Path(path).resolve()
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


MODEL_FILE = _rel(_model)
MODEL_INPUTS = [_rel(f) for f in _model_files]
# The default model file: only its paper run refreshes the README's figures (docs/figures/).
DEFAULT_MODEL = MODEL_FILE == "config/model.yaml"
RES = f"results/{SIZE}"
FIG = f"figures/{SIZE}"
PY = sys.executable
# What every job's shell command needs, passed as params (not read from the Snakefile's globals).
JOB = dict(py=PY, size=SIZE, profile=PROFILE_FILE, model=shlex.quote(MODEL_FILE))


def code(*modules):
    """Library files a simulation rule runs: the dispatcher drillstring.workflow and the step's modules."""
    return code_files("drillstring.workflow", *modules, toplevel_only=("drillstring.workflow",))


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
    "site": 600,
}
BENCH = f"logs/{SIZE}/benchmarks"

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

ID_CANDIDATES = list(_candidates(MODEL, PROFILE, path=ROOT / "config" / "identification.yaml"))
STUDY = "config/identification.yaml"
NOTEBOOKS = list(FIGURES) + ["tables", "identification"]

# One job per notebook: executing it writes the figure, its numbers and the executed notebook.
# The notebook reads its paths and the model file from the environment set on its command line
# (drillstring.figures.context).
NB = dict(
    JOB,
    env=f"DRILLSTRING_PROFILE={ROOT}/{PROFILE_FILE} DRILLSTRING_MODEL={shlex.quote(str(_model))} DRILLSTRING_RESULTS={ROOT}/{RES} "
    f"DRILLSTRING_FIGURES={ROOT}/{FIG} MPLBACKEND=Agg",
)
RUN_NB = (
    "{params.nb[env]} {params.nb[py]} -m jupytext --to ipynb --execute "
    "--output {output.notebook}.tmp.ipynb {input.notebook} > {log} 2>&1 && mv {output.notebook}.tmp.ipynb {output.notebook} "
    "|| {{ rm -f {output.notebook}.tmp.ipynb; exit 1; }}"
)


def notebook_code(wildcards):
    return code_files(scripts=[f"notebooks/{wildcards.fig}.py"])


import yaml  # noqa: E402

NOTEBOOK_INDEX = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())
# The README shows small copies of the paper run's key figures (docs/figures/, committed).
README_FIGURES = (
    [f"docs/figures/{name}.png" for name in NOTEBOOK_INDEX["readme"]] if SIZE == "paper" and DEFAULT_MODEL else []
)


# target rules run nothing; gathers, the site and the thumbnails take seconds
localrules:
    all,
    figures,
    map_gather,
    probability_gather,
    identification,
    site,
    readme_figures,


rule all:
    input:
        f"manuscript/build/{SIZE}/reproduction.pdf",
        f"site/{SIZE}/index.html",
        README_FIGURES,
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{fig}}.json", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        expand(f"rendered/{SIZE}/{{nb}}.ipynb", nb=NOTEBOOKS),
        f"{FIG}/identification.png",


rule figures:
    input:
        f"{FIG}/identification.png",
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),


# ---------------------------------------------------------------- simulations
# Each job logs to stderr, which the shell sends to its log file: one writer per log.
rule modal_convergence:
    input:
        model=MODEL_INPUTS,
        code=code(),
    output:
        f"{RES}/modal_convergence.npz",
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
        "--config {params.job[model]} --out {output} 2> {log}"


rule linear_model:
    input:
        model=MODEL_INPUTS,
        code=code(),
    output:
        f"{RES}/linear_model.json",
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
        "--config {params.job[model]} --out {output} 2> {log}"


rule time_histories_reduced:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.regimes", "drillstring.timedomain"),
    output:
        f"{RES}/time_histories_reduced.npz",
    params:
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
        "--config {params.job[model]} --out {output} 2> {log}"


rule time_history_full:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.regimes", "drillstring.timedomain"),
    output:
        f"{RES}/full/{{case}}_{{model}}.npz",
    params:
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
        "--config {params.job[model]} --case {wildcards.case} --model {wildcards.model} --out {output} 2> {log}"


# Dynamic maps: shards of whole W_ob rows (one batch per W_ob), gathered per damping model.
rule map_shard:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.maps"),
    output:
        f"{RES}/maps/{{damping}}/shard_{{shard}}.nc",
    params:
        job=JOB,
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
        f"logs/{SIZE}/maps/{{damping}}_shard_{{shard}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow map_shard --profile {params.job[profile]} "
        "--config {params.job[model]} --damping {wildcards.damping} --shard {wildcards.shard} --out {output} 2> {log}"


rule map_gather:
    input:
        shards=lambda wc: [f"{RES}/maps/{wc.damping}/shard_{i:03d}.nc" for i in range(MAP_GRID.n_shards)],
        code=code_files("drillstring.maps"),
    output:
        f"{RES}/maps/map_{{damping}}.nc",
    params:
        job=JOB,
    wildcard_constraints:
        damping="rayleigh|adapted|polynomial",
    benchmark:
        f"{BENCH}/map_gather/{{damping}}.tsv"
    resources:
        mem_mb=MEM_MB["map_gather"],
    log:
        f"logs/{SIZE}/maps/{{damping}}_gather.log",
    shell:
        "{params.job[py]} -c \"import sys; from drillstring.maps import gather; gather(sys.argv[2:], out=sys.argv[1])\" "
        "{output} {input.shards} > {log} 2>&1"


# Stochastic damping (Sec. 5.4)
rule dispersion:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.stochastic", "drillstring.timedomain"),
    output:
        f"{RES}/dispersion.npz",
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
        "--config {params.job[model]} --out {output} 2> {log}"


rule frf_bands:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.stochastic", "drillstring.timedomain"),
    output:
        f"{RES}/frf_bands.npz",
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
        "--config {params.job[model]} --out {output} 2> {log}"


rule probability_shard:
    input:
        model=MODEL_INPUTS,
        code=code("drillstring.maps"),
    output:
        f"{RES}/probability/{{damping}}/shard_{{shard}}.nc",
    params:
        job=JOB,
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
        f"logs/{SIZE}/probability/{{damping}}_shard_{{shard}}.log",
    shell:
        "{params.job[py]} -m drillstring.workflow probability_shard --profile {params.job[profile]} "
        "--config {params.job[model]} --damping {wildcards.damping} --shard {wildcards.shard} --out {output} 2> {log}"


rule probability_gather:
    input:
        shards=lambda wc: [f"{RES}/probability/{wc.damping}/shard_{i:03d}.nc" for i in range(P_GRID.n_shards)],
        code=code_files("drillstring.maps"),
    output:
        f"{RES}/probability/pmap_{{damping}}.nc",
    params:
        job=JOB,
    wildcard_constraints:
        damping="rayleigh|adapted|polynomial",
    benchmark:
        f"{BENCH}/probability_gather/{{damping}}.tsv"
    resources:
        mem_mb=MEM_MB["probability_gather"],
    log:
        f"logs/{SIZE}/probability/{{damping}}_gather.log",
    shell:
        "{params.job[py]} -c \"import sys; from drillstring.maps import gather; gather(sys.argv[2:], out=sys.argv[1])\" "
        "{output} {input.shards} > {log} 2>&1"


# Identification of the open stabilizer values (README, "Identified values"): one job per candidate.
rule identification_candidate:
    input:
        study=STUDY,
        model=MODEL_INPUTS,
        code=code("drillstring.identification"),
    output:
        f"{RES}/identification/{{candidate}}.json",
    params:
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
        code=code("drillstring.identification"),
        runs=expand(f"{RES}/identification/{{candidate}}.json", candidate=ID_CANDIDATES),
    output:
        f"{RES}/identification.json",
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
        code=code("drillstring.identification"),
    output:
        f"{RES}/lever_arm.json",
    params:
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


rule identification_figure:
    input:
        notebook="notebooks/identification.py",
        model=MODEL_INPUTS,
        data=[f"{RES}/identification.json", f"{RES}/lever_arm.json"],
        code=code_files(scripts=["notebooks/identification.py"]),
    output:
        png=report(f"{FIG}/identification.png", category="Identification of the open values"),
        data=f"{FIG}/identification.json",
        notebook=f"rendered/{SIZE}/identification.ipynb",
    params:
        nb=NB,
        model_hash=MODEL.hash,
        profile_hash=PROFILE.hash,
    benchmark:
        f"{BENCH}/figure/identification.tsv"
    resources:
        mem_mb=MEM_MB["figure"],
    log:
        f"logs/{SIZE}/identification.log",
    shell:
        RUN_NB


# ---------------------------------------------------------------- figures
# One plotting rule per chapter so that `snakemake --report` groups the figures.  Each figure
# depends on the library files its notebook imports: restyling one family of figures reruns
# exactly those plots.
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
            model=MODEL_INPUTS,
            data=lambda wc: FIGURES[wc.fig],
            code=notebook_code,
        output:
            png=report(f"{FIG}/{{fig}}.png", category=_chapter),
            data=f"{FIG}/{{fig}}.json",
            notebook=f"rendered/{SIZE}/{{fig}}.ipynb",
        params:
            nb=NB,
            model_hash=MODEL.hash,
            profile_hash=PROFILE.hash,
        wildcard_constraints:
            fig=f"{_prefix}[A-Za-z0-9_]+",
        benchmark:
            f"{BENCH}/figure/{{fig}}.tsv"
        resources:
            mem_mb=MEM_MB["figure"],
        log:
            f"logs/{SIZE}/{{fig}}.log",
        shell:
            RUN_NB


rule tables:
    input:
        notebook="notebooks/tables.py",
        model=MODEL_INPUTS,
        code=code_files(scripts=["notebooks/tables.py"]),
    output:
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        f"{FIG}/tables.json",
        notebook=f"rendered/{SIZE}/tables.ipynb",
    params:
        nb=NB,
        model_hash=MODEL.hash,
        profile_hash=PROFILE.hash,
    benchmark:
        f"{BENCH}/tables.tsv"
    resources:
        mem_mb=MEM_MB["tables"],
    log:
        f"logs/{SIZE}/tables.log",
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
        model=MODEL_INPUTS,
        code=code_files("drillstring.manuscript"),
    output:
        pdf=report(f"manuscript/build/{SIZE}/reproduction.pdf", category="Manuscript"),
        numbers=f"manuscript/build/{SIZE}/numbers.json",
    params:
        job=JOB,
    benchmark:
        f"{BENCH}/manuscript.tsv"
    resources:
        mem_mb=MEM_MB["manuscript"],
    log:
        f"logs/{SIZE}/manuscript.log",
    shell:
        "{params.job[py]} -m drillstring.manuscript --profile {params.job[profile]} --config {params.job[model]} "
        "--out {output.pdf} > {log} 2>&1"


# ---------------------------------------------------------------- browsable view
rule site:
    input:
        "notebooks/index.yaml",
        expand(f"rendered/{SIZE}/{{nb}}.ipynb", nb=NOTEBOOKS),
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        f"{FIG}/identification.png",
        f"manuscript/build/{SIZE}/reproduction.pdf",
        f"manuscript/build/{SIZE}/numbers.json",
        code=code_files("drillstring.site"),
    output:
        f"site/{SIZE}/index.html",
    params:
        job=JOB,
    benchmark:
        f"{BENCH}/site.tsv"
    resources:
        mem_mb=MEM_MB["site"],
    log:
        f"logs/{SIZE}/site.log",
    shell:
        "{params.job[py]} -m drillstring.site --size {params.job[size]} --out site/{params.job[size]} > {log} 2>&1"


rule readme_figures:
    input:
        pngs=[f"figures/paper/{Path(f).name}" for f in README_FIGURES],
        code=code_files("drillstring.site"),
    output:
        README_FIGURES,
    params:
        job=JOB,
        pairs=" ".join(f"figures/paper/{Path(f).name}:{f}" for f in README_FIGURES),
    benchmark:
        f"{BENCH}/readme_figures.tsv"
    resources:
        mem_mb=MEM_MB["site"],
    log:
        f"logs/{SIZE}/readme_figures.log",
    shell:
        "{params.job[py]} -m drillstring.site --thumbnails {params.pairs} > {log} 2>&1"
