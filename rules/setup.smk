# The plan of one run, derived from the configuration of the Snakefile (SIZE, PROFILE, MODEL, RUN):
# the grids and studies the profile selects, the claims' drilling cases, the modes files each reader
# needs, what each figure reads (FIGURES) and what the report reads (REPORT_INPUTS).  Included from
# the Snakefile after its configuration; it defines no rules.  Every result path comes from the one
# role -> path table of drillstring.results (RUN.path, results_of, modes_files).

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
    # the identification of the open stabilizer values and the lever-arm comparison (not a dissertation figure)
    "identification": results_of("identification", "lever_arm"),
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
NOTEBOOKS = list(FIGURES) + ["tables"]

# What the report reads (drillstring.results.REPORT_ROLES): every result file of this size that a claim or a
# section of the report reads, by role; the rule manuscript passes them all.
REPORT_INPUTS = {
    **{role: path for inputs in FIGURES.values() for role, path in inputs.items() if role in _REPORT_ROLES},
    **{role: path for inputs in FIGURES.values() for path in inputs.values()
       for role in [_role_of_path(path) or ""] if role.startswith("full/")},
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
