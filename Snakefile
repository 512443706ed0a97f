# Drill-string reproduction workflow.
#
#   snakemake --cores 2                                 # default size (paper)
#   snakemake --cores 2 --config size=quick             # small sizes, for CI
#   snakemake --cores 2 --config model=config/variants/stabilizers_k1e6.yaml
#
# Simulation rules write stamped result files under results/<size>/; the figure rule runs one
# notebook per figure (notebooks/<figure>.py, or the family notebook notebooks/<family>.py that
# draws several figures of one kind, one member each) and writes the figure and the numbers behind
# it to figures/<size>/.  The workflow owns every path: FIGURES (rules/setup.smk) declares, per figure and by
# role, exactly the result files its notebook reads, and the rule hands them to the notebook in its
# job (DRILLSTRING_JOB, drillstring.figures).  A rule reruns when its inputs change: the values of the
# model file (its parameter hash, a param; the file itself is an ancient input), the library modules it
# runs (drillstring.provenance.code_files follows the imports), its notebook, or the sizes, hashes and the
# job passed as params.
#
# This file holds the configuration (size, model, profile), the MEM_MB table, the local rules and the two
# targets; the rest is included:
#   rules/common.smk          helpers (_stop, _rel, the figure jobs, the result paths of drillstring.results)
#   rules/setup.smk           the run's plan: grids, studies, cases, modes, what each figure and the report read
#   rules/simulations.smk     modal analysis, linear model, time histories (Secs. 5.1-5.3.2)
#   rules/maps.smk            dynamic maps, shards and gather (Sec. 5.3.3)
#   rules/stochastic.smk      random damping: dispersion, FRF bands, probability maps (Sec. 5.4)
#   rules/identification.smk  the identification of the open stabilizer values
#   rules/duration.smk        the identification of the run duration
#   rules/figures.smk         the figure notebooks (the identification figure among them) and the tables
#   rules/report.smk          the reproduction report, the browsable site, the README thumbnails
#   rules/mechanisms.smk      the locked-torsion classification of the Rayleigh map's contact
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

# The workflow size: --config size=<name> (a file config/profiles/<name>.yaml).  The former key `profile` is
# refused with a hint: it reads like Snakemake's own --profile option, which is another thing.
_CONFIG_KEYS = ("size", "model")
if "profile" in config:
    _stop(f"--config profile={config['profile']}: the key is size (profile reads like Snakemake's own --profile "
          f"option); use --config size={config['profile']}")
_unknown = sorted(set(config) - set(_CONFIG_KEYS))
if _unknown:
    _stop(f"--config {' '.join(f'{k}={config[k]}' for k in _unknown)}: unknown key(s) {_unknown}; the workflow reads "
          f"size=<name of config/profiles/*.yaml> and model=<model file>")
for _k in _CONFIG_KEYS:
    if _k in config and (config[_k] is None or str(config[_k]).strip() == ""):
        _stop(f"--config {_k}=: empty; give a value ({'a size of config/profiles/' if _k != 'model' else 'a model file'})")
_key = "size"
SIZE = str(config.get("size", "paper"))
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
from drillstring.results import Layout as _Layout, REPORT_ROLES as _REPORT_ROLES, role_of_path as _role_of_path  # noqa: E402

RUN = _Layout(SIZE)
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
    "mechanisms": 800,
}
BENCH = f"{RUN.logs}/benchmarks"

# target rules run nothing; gathers, the site and the thumbnails take seconds
localrules:
    all,
    figures,
    map_gather,
    probability_gather,
    identification,
    site,
    readme_figures,


# The plan of the run: grids, studies, cases, modes, what each figure and the report read.
include: "rules/setup.smk"


# The targets, here because the first rule of the main Snakefile is the default (an included file's is not):
# all (every figure, table, rendered notebook, the report, the site and the duration study) and figures.
rule all:
    input:
        f"manuscript/build/{SIZE}/reproduction.pdf",
        f"site/{SIZE}/index.html",
        README_FIGURES,
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{fig}}.json", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),
        expand(f"rendered/{SIZE}/{{nb}}.ipynb", nb=NOTEBOOKS),
        RUN.path("duration_study"),


rule figures:
    input:
        expand(f"{FIG}/{{fig}}.png", fig=FIGURES),
        expand(f"{FIG}/{{table}}.csv", table=TABLES),


# The rules, by chapter.
include: "rules/simulations.smk"
include: "rules/maps.smk"
include: "rules/stochastic.smk"
include: "rules/identification.smk"
include: "rules/duration.smk"
include: "rules/figures.smk"
include: "rules/report.smk"
include: "rules/mechanisms.smk"
