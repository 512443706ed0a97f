# Drill-string reproduction workflow.
#
#   snakemake --cores 2                                 # default size (paper)
#   snakemake --cores 2 --config size=quick             # small sizes, for CI
#   snakemake --cores 2 --config model=config/variants/stabilizers_k1e6.yaml
#
# Simulation rules write stamped result files under results/<size>/; the figure rule runs one
# notebook per figure (notebooks/<figure>.py, or the family notebook notebooks/<family>.py that
# draws several figures of one kind, one member each) and writes the figure and the numbers behind
# it to figures/<size>/.  The Snakefile owns every path: FIGURES below declares, per figure and by
# role, exactly the result files its notebook reads, and the rule hands them to the notebook in its
# job (DRILLSTRING_JOB, drillstring.figures).  A rule reruns when its inputs change: the values of the
# model file (its parameter hash, a param; the file itself is an ancient input), the library modules it
# runs (drillstring.provenance.code_files follows the imports), its notebook, or the sizes, hashes and the
# job passed as params.
#
# This file holds the configuration (size, model, grids), the MEM_MB table, what each figure reads
# and the targets; the rules live in rules/*.smk by chapter:
#   rules/simulations.smk     modal analysis, linear model, time histories (Secs. 5.1-5.3.2)
#   rules/maps.smk            dynamic maps, shards and gather (Sec. 5.3.3)
#   rules/stochastic.smk      random damping: dispersion, FRF bands, probability maps (Sec. 5.4)
#   rules/identification.smk  the identification of the open stabilizer values
#   rules/figures.smk         the figure notebooks, the tables and the identification figure
#   rules/report.smk          the reproduction report, the browsable site, the README thumbnails
#
# `snakemake --lint`: every rule is linted clean except "Specify a conda environment or container
# for each rule".  That one is deliberate: the software is the pinned virtual environment of
# envs/requirements.txt (README, Quickstart) that runs Snakemake itself; the rules call its Python
# (params.py) and declare no conda environment, and the README makes no --use-conda claim.

import os
import re
import shlex
import sys
import warnings
from pathlib import Path

ROOT = Path(workflow.basedir)
# One BLAS thread per job: parallelism comes from the jobs (--cores), and the
# integrator's small products are many times slower with contending threads.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
sys.path.insert(0, str(ROOT / "src"))
from drillstring.config import ConfigError, ImplausibleValueWarning, load_model, load_profile, model_files  # noqa: E402
from drillstring.provenance import code_files  # noqa: E402

# The helpers (_stop, _rel, the figure jobs): defined before the configuration below uses them.
include: "rules/common.smk"

# The workflow size: --config size=<name> (a file config/profiles/<name>.yaml).  The former key
# `profile` still works, with a warning: it reads like Snakemake's own --profile option.
_CONFIG_KEYS = ("size", "model", "profile")  # profile: the deprecated spelling of size
_unknown = sorted(set(config) - set(_CONFIG_KEYS))
if _unknown:
    _stop(f"--config {' '.join(f'{k}={config[k]}' for k in _unknown)}: unknown key(s) {_unknown}; the workflow reads "
          f"size=<name of config/profiles/*.yaml> and model=<model file>")
for _k in ("size", "model", "profile"):
    if _k in config and (config[_k] is None or str(config[_k]).strip() == ""):
        _stop(f"--config {_k}=: empty; give a value ({'a size of config/profiles/' if _k != 'model' else 'a model file'})")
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
# (--config), notebook (the `model` of its DRILLSTRING_JOB) and the report.
_model = Path(str(config.get("model", "config/model.yaml")))
_model = (_model if _model.is_absolute() else Path.cwd() / _model).resolve()
PROFILE_FILE = f"config/profiles/{SIZE}.yaml"  # this checkout's file, passed to every job and notebook
if not (ROOT / PROFILE_FILE).is_file():
    _stop(f"--config {_key}={SIZE!r}: unknown; available sizes are "
          f"{sorted(p.stem for p in (ROOT / 'config' / 'profiles').glob('*.yaml'))}")
try:
    with warnings.catch_warnings():  # the Snakefile prints them itself, one line each
        warnings.simplefilter("ignore", ImplausibleValueWarning)
        PROFILE = load_profile(ROOT / PROFILE_FILE)
        MODEL = load_model(_model)
    for _line in MODEL.implausible:  # a value outside its plausible range: one line, and the run goes on
        print(f"warning: {_line}", file=sys.stderr)
    _model_files = model_files(_model)
except ConfigError as exc:
    _stop(" | ".join(line.strip() for line in str(exc).splitlines()))
# relative to the repository when inside it, else the absolute resolved path (a model elsewhere)
MODEL_FILE = _rel(_model)
# The model files are inputs flagged ancient: their date never reruns a job, their values do, through the
# parameter hash every rule that reads them passes as params (model_hash).  A comment or a unit rewrite with
# the same hash reruns nothing; another model file (a variant) changes the set of inputs and reruns.
MODEL_INPUTS = [ancient(_rel(f)) for f in _model_files]
# The default model file: only its paper run refreshes the README's figures (docs/figures/).
DEFAULT_MODEL = MODEL_FILE == "config/model.yaml"
# Every result file's path comes from the one role -> path table (drillstring.results.PATHS): RUN.path(role)
# names a file, RUN.pattern(entry) a rule's output with its wildcards.
from drillstring.results import Layout as _Layout, REPORT_ROLES as _REPORT_ROLES  # noqa: E402

RUN = _Layout(SIZE)
RES = str(RUN.results)
FIG = str(RUN.figures)
PY = sys.executable
# What every job's shell command needs, passed as params (not read from the Snakefile's globals).
JOB = dict(py=PY, size=SIZE, profile=PROFILE_FILE, model=shlex.quote(MODEL_FILE))
# The model and profile files as the notebooks get them (`model` and `profile` of DRILLSTRING_JOB):
# absolute resolved paths, so a model file outside the repository reaches them too.
NOTEBOOK_MODEL = str(_model)
NOTEBOOK_PROFILE = str(ROOT / PROFILE_FILE)


# Peak memory of one job of each rule (MB), declared to the scheduler as resources: mem_mb.
# Measured at the paper profile from the benchmark files (max_rss) that every rule writes to
# logs/<profile>/benchmarks/, rounded up with a margin; README "Profiles and their cost" lists
# the measured peaks.  profiles/default caps the sum of the running jobs at 80 % of the RAM.
MEM_MB = {
    "modal_convergence": 1000,
    "linear_model": 800,
    "time_histories_reduced": 800,
    "torque_budget": 800,
    "sensitivity_candidate": 800,
    "sensitivity": 400,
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
    "modes": 600,
}
BENCH = f"{RUN.logs}/benchmarks"

import yaml  # noqa: E402

from drillstring.identification import candidates as _candidates  # noqa: E402
from drillstring.damping import MODELS as DAMPING_MODELS  # noqa: E402  (the lateral laws' names)
from drillstring.maps import grid as _map_grid, pgrid as _pgrid  # noqa: E402

from drillstring.sensitivity import study as _sensitivity_study  # noqa: E402

STUDY = "config/identification.yaml"
SENSITIVITY = "config/sensitivity.yaml"
try:  # what the profile selects of the grids and studies: a bad entry is one line, like the model's
    MAP_GRID = _map_grid(PROFILE)
    P_GRID = _pgrid(PROFILE)
    # the identification study of this checkout (not of whichever checkout the package was installed from)
    ID_CANDIDATES = list(_candidates(MODEL, PROFILE, path=ROOT / STUDY))
    SENS_CANDIDATES = list(_sensitivity_study(ROOT / SENSITIVITY)["candidates"])
except ConfigError as exc:
    _stop(f"{PROFILE_FILE}: " + " | ".join(line.strip() for line in str(exc).splitlines()))
# The claims registry: the cases, the claims and their rules (drillstring.claims).  The simulation
# rules take only its drilling cases (and which of them the stabilizer study scores) as params, so a
# change of a claim's rule reruns the verdicts (ranking, figures, report), not the simulations.
CLAIMS_FILE = "config/claims.yaml"
from drillstring.claims import cases as _claims_cases  # noqa: E402
from drillstring.identification import identification_claims as _identification_claims  # noqa: E402

from drillstring.config import load_case_groups as _case_groups  # noqa: E402

CLAIMED_CASES = {"cases": {k: list(v) for k, v in _claims_cases(ROOT / CLAIMS_FILE).items()},
                 "groups": _case_groups(ROOT / CLAIMS_FILE),
                 "identification": _identification_claims(ROOT / CLAIMS_FILE)}

# The modes of each (mesh, W_ob) are solved once, by the rule modes, and read by every job, figure
# and the manuscript that builds that string (drillstring.modal.ModeStore checks each file against
# the string it is read for). What each reader needs:
from drillstring.workflow import CASE_GROUPS as _CASE_GROUPS, CASES as _CASES  # noqa: E402

SIM_MESH = PROFILE["mesh.simulation"]
WOB_REF = float(PROFILE["wob_reference"])
_CONVERGENCE_MESHES = list(dict.fromkeys([*PROFILE["mesh.convergence"], PROFILE["mesh.mac_reference"]]))
MODES = {
    "convergence": [f for m in _CONVERGENCE_MESHES for f in modes_files(m, [WOB_REF])],
    "reference": modes_files(SIM_MESH, [WOB_REF]),
    "cases": modes_files(SIM_MESH, [wob for wob, _ in _CASES.values()]),
    "case": lambda wc: modes_files(SIM_MESH, [_CASES[wc.case][0]]),
    "map_shard": lambda wc: modes_files(SIM_MESH, MAP_GRID.shard_wobs(int(wc.shard))),
    "probability_shard": lambda wc: modes_files(SIM_MESH, P_GRID.shard_wobs(int(wc.shard))),
}

# What each notebook shows (number, chapter, caption) and, for a family figure, its family,
# member and prose: notebooks/index.yaml.
NOTEBOOK_INDEX = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())
# The README shows small copies of the paper run's key figures (docs/figures/, committed).
README_FIGURES = (
    [f"docs/figures/{name}.png" for name in NOTEBOOK_INDEX["readme"]] if SIZE == "paper" and DEFAULT_MODEL else []
)


# ---------------------------------------------------------------- what each figure reads
# figure -> {role: result file}: exactly the files its notebook reads (ctx.input(role)).  A
# single-figure notebook's inputs are listed here; a family figure's follow from its member
# (notebooks/index.yaml) by FAMILY_INPUTS.
FIGURES = {
    "fig_3_4_bit_torque": {},
    "fig_3_5_friction": {},
    "fig_5_1_eccentricity": {},
    "fig_a_2_axial_force": {},
    "fig_4_1_damping_fits": results_of("linear_model"),
    "fig_5_10_damping_ratios": results_of("linear_model"),
    "fig_5_2_natural_frequencies": results_of("modal_convergence", "linear_model"),
    "fig_5_4_mac": {**results_of("modal_convergence"), **modes_roles(MODES["convergence"])},
    "fig_5_8_bit_speed_cases": results_of("reduced"),
    "fig_5_9_whirl_cases": {**results_of("reduced"),
                            **modes_roles(modes_files(SIM_MESH, [_CASES[c][0] for c in _CASE_GROUPS["whirl_spectra"]]))},
    "fig_5_17_dispersion_error": results_of("dispersion"),
    "fig_5_18_dispersion_ratios": results_of("dispersion"),
    "fig_mc_convergence": results_of(*(f"pmap_{d}" for d in P_GRID.damping)),
    "torque_budget": results_of("torque_budget", "sensitivity"),
    "mechanisms": results_of("mechanisms", "map_rayleigh"),
}
FAMILY_INPUTS = {
    # Figs. 5.14-5.16: the map of the member's law and, for 5.15 and 5.16, the Rayleigh map
    # and the modes of the lightest and heaviest W_ob of the grid
    # and the modes of the lightest and heaviest W_ob of the grid; every law's map (map_<law>) for the
    # claims that compare the laws
    "map": lambda m: {"map": RUN.path(f"map_{m['damping']}"),
                      **({"reference": RUN.path(f"map_{m['reference']}")} if m.get("reference") else {}),
                      **results_of(*(f"map_{d}" for d in MAP_GRID.damping)),
                      **modes_roles(modes_files(SIM_MESH, sorted({min(MAP_GRID.wob), max(MAP_GRID.wob)})))},
    # Figs. 5.19-5.21: one file holds the bands of every law
    "frf_band": lambda m: {**results_of("frf_bands"), **modes_roles(MODES["reference"])},
    # Figs. 5.22-5.24: the member's map and, for 5.23 and 5.24, the Rayleigh one; every law's probability
    # map and dynamic map (its linear orbit marks the resonances) for the claims
    "probability_map": lambda m: {"pmap": RUN.path(f"pmap_{m['damping']}"),
                                  **({"reference": RUN.path(f"pmap_{m['reference']}")} if m.get("reference") else {}),
                                  **results_of(*(f"pmap_{d}" for d in P_GRID.damping)),
                                  **results_of(*(f"map_{d}" for d in P_GRID.damping if d in MAP_GRID.damping))},
    # Figs. 5.5-5.7: the two full runs of the member's case, not those of the other cases
    "complete_vs_simplified": lambda m: {k: RUN.path(f"full/{m['case']}_{k}") for k in ("simplified", "complete")},
    # Figs. D.1-D.3: the two full runs of the case and the reduced runs
    "full_vs_reduced": lambda m: {**{k: RUN.path(f"full/{m['case']}_{k}") for k in ("complete", "simplified")},
                                  **results_of("reduced")},
    # Figs. 5.11-5.13
    "damping_models": lambda m: {**results_of("reduced"),
                                 **modes_roles(modes_files(SIM_MESH, [_CASES[m["case"]][0]]))},
}


for _name, _entry in NOTEBOOK_INDEX.items():
    if isinstance(_entry, dict) and _entry.get("family") and in_this_size(_entry):
        FIGURES[_name] = FAMILY_INPUTS[_entry["family"]](_entry["member"])


TABLES = ["table_4_1", "table_5_1", "table_5_2"]
NOTEBOOKS = list(FIGURES) + ["tables", "identification"]

# What the report reads (drillstring.results.REPORT_ROLES): every result file of this size that a claim or a
# section of the report reads, by role; the rule manuscript passes them all.
REPORT_INPUTS = {
    **{role: path for inputs in FIGURES.values() for role, path in inputs.items() if role in _REPORT_ROLES},
    **{f"full/{Path(path).stem}": path for inputs in FIGURES.values() for path in inputs.values()
       if path.startswith(f"{RES}/full/")},
    **results_of("identification", "lever_arm", "torque_budget", "sensitivity"),
}

# One job per figure: executing its notebook writes the figure, its numbers and the executed
# notebook.  The rule passes the job in one environment variable (drillstring.figures.context):
# DRILLSTRING_JOB='{"figure": ..., "member": ..., "inputs": {role: path}, "outputs": ...}',
# paths relative to the working directory, where the notebook runs (--run-path .), except the
# profile and model files (absolute).  A failed notebook leaves no temporary notebook behind.
NB = dict(JOB, env="MPLBACKEND=Agg")
RUN_NB = (
    "DRILLSTRING_JOB={params.job} {params.nb[env]} {params.nb[py]} -m jupytext --to ipynb --execute --run-path . "
    "--output {output.notebook}.tmp.ipynb {input.notebook} > {log} 2>&1 "
    "&& mv {output.notebook}.tmp.ipynb {output.notebook} "
    "|| {{ rm -f {output.notebook}.tmp.ipynb; exit 1; }}"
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
        f"{RES}/duration_study.json",
        f"{FIG}/identification.png",


rule figures:
    input:
        f"{FIG}/identification.png",
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),


include: "rules/simulations.smk"
include: "rules/maps.smk"
include: "rules/stochastic.smk"
include: "rules/identification.smk"
include: "rules/duration.smk"
include: "rules/figures.smk"
include: "rules/report.smk"
include: "rules/mechanisms.smk"
