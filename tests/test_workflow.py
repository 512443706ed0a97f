"""The Snakemake workflow: what reruns after a change, the model file of a run, lint, packaging.

These tests run Snakemake on a copy of the repository (``tmp_path``), never on the work tree.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from drillstring import load_model

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
COPIED = ("Snakefile", "rules", "report", "config", "notebooks", "src", "manuscript", "profiles")


def _copy_repo(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    for name in COPIED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "build"))
        else:
            shutil.copy2(src, dest / name)
    return dest


def _snakemake(repo: Path, *args, timeout=300) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=str(repo / "src"))
    return subprocess.run([*SNAKEMAKE, "--cores", "1", *args], cwd=repo, capture_output=True, text=True,
                          timeout=timeout, env=env)


@pytest.fixture(scope="module")
def repo(tmp_path_factory):
    return _copy_repo(tmp_path_factory.mktemp("repo"))


# ------------------------------------------------------------------ code is a rerun trigger
def _outputs(repo: Path) -> list[Path]:
    """Every output file of the quick DAG, from Snakemake's own summary."""
    proc = _snakemake(repo, "--config", "size=quick", "--summary")
    assert proc.returncode == 0, proc.stderr
    files = []
    for line in proc.stdout.splitlines()[1:]:
        path = line.split("\t")[0]
        if path and not path.startswith(("logs/", "Building")):
            files.append(repo / path)
    return files


def _jobs(proc: subprocess.CompletedProcess) -> dict[str, int]:
    """Job counts by rule from a dry run's 'Job stats' table."""
    out = proc.stdout + proc.stderr
    stats = out.split("Job stats:")[-1] if "Job stats:" in out else ""
    return {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\w+)\s+(\d+)$", stats, re.M) if m.group(1) != "total"}


@pytest.fixture(scope="module")
def built(repo):
    """The quick DAG with every output present and newer than every input (as after a run)."""
    outputs = _outputs(repo)
    assert len(outputs) > 60
    old = time.time() - 10_000
    for path in repo.rglob("*"):
        if path.is_file():
            os.utime(path, (old, old))
    now = time.time() - 5_000  # one instant for every output: none is newer than another
    for path in outputs:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch()
        os.utime(path, (now, now))
    return repo


def _figures(proc: subprocess.CompletedProcess) -> set[str]:
    """The figures (wildcard ``fig`` of the rule ``figure``) that a dry run would draw."""
    out = proc.stdout + proc.stderr
    return set(re.findall(r"^rule figure:\n(?:    .*\n)*?    wildcards: fig=(\w+)$", out, re.M))


def _dry_run(repo: Path, rel: str) -> subprocess.CompletedProcess:
    target = repo / rel
    now = time.time()
    os.utime(target, (now, now))
    try:
        proc = _snakemake(repo, "--config", "size=quick", "-n", "--rerun-triggers", "mtime")
        assert proc.returncode == 0, proc.stderr
        return proc
    finally:
        old = time.time() - 10_000
        os.utime(target, (old, old))


def _dry_run_after_touching(repo: Path, rel: str) -> dict[str, int]:
    return _jobs(_dry_run(repo, rel))


def test_nothing_to_do_when_every_output_is_newer(built):
    proc = _snakemake(built, "--config", "size=quick", "-n", "--rerun-triggers", "mtime")
    assert proc.returncode == 0 and _jobs(proc) == {}, proc.stdout[-2000:]


SIMULATIONS = {"time_histories_reduced", "time_history_full", "map_shard", "probability_shard",
               "identification_candidate", "lever_arm_comparison", "dispersion", "frf_bands"}


def test_touching_the_integrator_reruns_the_simulations(built):
    jobs = _dry_run_after_touching(built, "src/drillstring/timedomain.py")
    assert SIMULATIONS <= set(jobs), jobs
    assert jobs["map_shard"] == 6 and jobs["probability_shard"] == 6 and jobs["time_history_full"] == 6
    # the modal analysis and the linear model do not run the integrator
    assert "modal_convergence" not in jobs and "linear_model" not in jobs


def test_touching_a_plot_helper_reruns_only_its_figures(built):
    proc = _dry_run(built, "src/drillstring/plots/frf.py")
    jobs, figures = _jobs(proc), _figures(proc)
    assert not (SIMULATIONS & set(jobs)) and "modal_convergence" not in jobs, jobs
    # the FRF family (Figs. 5.19-5.21) and what imports plots.frf; not the chapter 3 and appendix figures
    assert {"fig_5_19_frf_rayleigh", "fig_5_20_frf_adapted", "fig_5_21_frf_polynomial"} <= figures, figures
    assert 3 <= jobs["figure"] == len(figures) < 20, jobs
    assert not any(f.startswith(("fig_3_", "fig_a_")) for f in figures), figures


def test_touching_the_model_file_reruns_nothing(built):
    """The model file's date is no trigger (an ancient input): its values are, through the parameter hash
    (tests/test_integrity.py edits a comment, then a value, of a built run)."""
    assert _dry_run_after_touching(built, "config/model.yaml") == {}


def test_touching_a_notebook_reruns_only_that_figure(built):
    proc = _dry_run(built, "notebooks/fig_3_4_bit_torque.py")
    assert _jobs(proc)["figure"] == 1 and _figures(proc) == {"fig_3_4_bit_torque"}, _jobs(proc)


FAMILIES = {
    "map": {"fig_5_14_map_rayleigh", "fig_5_15_map_adapted", "fig_5_16_map_polynomial"},
    "frf_band": {"fig_5_19_frf_rayleigh", "fig_5_20_frf_adapted", "fig_5_21_frf_polynomial"},
    "probability_map": {"fig_5_22_probability_rayleigh", "fig_5_23_probability_adapted",
                        "fig_5_24_probability_polynomial"},
    "complete_vs_simplified": {"fig_5_5_complete_vs_simplified_220kN_40rpm",
                               "fig_5_6_complete_vs_simplified_100kN_80rpm",
                               "fig_5_7_complete_vs_simplified_220kN_60rpm"},
    "full_vs_reduced": {"fig_d_1_full_vs_reduced_100kN_80rpm", "fig_d_2_full_vs_reduced_220kN_40rpm",
                        "fig_d_3_full_vs_reduced_220kN_60rpm"},
    "damping_models": {"fig_5_11_damping_models_100kN_80rpm", "fig_5_12_damping_models_220kN_40rpm",
                       "fig_5_13_damping_models_220kN_60rpm"},
}


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_touching_a_family_notebook_reruns_exactly_its_members(built, family):
    proc = _dry_run(built, f"notebooks/{family}.py")
    assert _figures(proc) == FAMILIES[family] and _jobs(proc)["figure"] == 3, _jobs(proc)


def test_touching_the_modal_analysis_resolves_the_modes_once_per_mesh_and_wob(built):
    """The modes are a workflow output: each (mesh, W_ob) is solved by one job, whose file every
    reader of that string takes (quick: meshes n, 2n, 3n at 220 kN; 4n at 100, 160 and 220 kN)."""
    jobs = _dry_run_after_touching(built, "src/drillstring/modal.py")
    assert jobs["modes"] == 6, jobs


def test_a_modes_file_reruns_exactly_its_readers(built):
    proc = _dry_run(built, "results/quick/modes/4n_100kN.npz")
    jobs = _jobs(proc)
    # the map and Monte Carlo shards of the 100 kN row, and the full runs of the 100 kN case
    assert jobs["map_shard"] == 3 and jobs["probability_shard"] == 3, jobs
    assert jobs["time_history_full"] == 2 and jobs["time_histories_reduced"] == 1, jobs
    assert "modal_convergence" not in jobs and "linear_model" not in jobs and "frf_bands" not in jobs, jobs


def test_each_shard_is_given_the_modes_of_its_own_rows(repo):
    proc = _snakemake(repo, "--config", "size=quick", "-n", "-p", "-f", "results/quick/maps/rayleigh/shard_001.nc",
                      "results/quick/probability/rayleigh/shard_000.nc")
    assert proc.returncode == 0, proc.stderr
    commands = [line for line in (proc.stdout + proc.stderr).splitlines() if " map_shard " in line or
                " probability_shard " in line]
    assert len(commands) == 2, commands
    given = {}
    for command in commands:
        args = shlex.split(command.split(" 2> ")[0])
        step = "map_shard" if "map_shard" in args else "probability_shard"
        given[step] = args[args.index("--modes") + 1: args.index("--out")]
    # quick: one W_ob row per shard, rows 100 and 220 kN
    assert given == {"map_shard": ["results/quick/modes/4n_220kN.npz"],
                     "probability_shard": ["results/quick/modes/4n_100kN.npz"]}, given


def test_a_full_run_reruns_only_the_figures_of_its_case(built):
    """Figs. 5.5-5.7 and D.1-D.3 each read the runs of one case, not all six."""
    proc = _dry_run(built, "results/quick/full/c220_40_complete.npz")
    assert _figures(proc) == {"fig_5_5_complete_vs_simplified_220kN_40rpm", "fig_d_2_full_vs_reduced_220kN_40rpm"}


def _job_of(repo: Path, figure: str) -> dict:
    """The DRILLSTRING_JOB that the rule passes to the notebook of ``figure`` (from a dry run's command)."""
    proc = _snakemake(repo, "--config", "size=quick", "-n", "-p", "-f", f"figures/quick/{figure}.png")
    assert proc.returncode == 0, proc.stderr
    command = (proc.stdout + proc.stderr).split("DRILLSTRING_JOB=", 1)[1]
    return json.loads(shlex.split(command)[0])


def test_each_figure_job_declares_exactly_its_files(repo):
    job = _job_of(repo, "fig_5_15_map_adapted")
    assert job["family"] == "map" and job["member"] == {"damping": "adapted", "reference": "rayleigh"}
    assert job["inputs"] == {"map": "results/quick/maps/map_adapted.nc",
                             "reference": "results/quick/maps/map_rayleigh.nc",
                             # every law's map, for the claims that compare the laws
                             **{f"map_{d}": f"results/quick/maps/map_{d}.nc" for d in ("rayleigh", "adapted",
                                                                                      "polynomial")},
                             # the lateral modes at the lightest and heaviest W_ob of the grid
                             "modes/4n_100kN": "results/quick/modes/4n_100kN.npz",
                             "modes/4n_220kN": "results/quick/modes/4n_220kN.npz"}
    assert job["outputs"] == {"png": "figures/quick/fig_5_15_map_adapted.png",
                              "data": "figures/quick/fig_5_15_map_adapted.json"}
    assert job["text"]["title"].startswith("Fig. 5.15") and job["size"] == "quick"
    job = _job_of(repo, "fig_5_24_probability_polynomial")
    laws = ("rayleigh", "adapted", "polynomial")
    assert job["member"] == {"damping": "polynomial", "reference": "rayleigh"}
    assert job["inputs"] == {"pmap": "results/quick/probability/pmap_polynomial.nc",
                             "reference": "results/quick/probability/pmap_rayleigh.nc",
                             **{f"pmap_{d}": f"results/quick/probability/pmap_{d}.nc" for d in laws},
                             **{f"map_{d}": f"results/quick/maps/map_{d}.nc" for d in laws}}
    job = _job_of(repo, "fig_d_1_full_vs_reduced_100kN_80rpm")
    assert job["inputs"] == {"complete": "results/quick/full/c100_80_complete.npz",
                             "simplified": "results/quick/full/c100_80_simplified.npz",
                             "reduced": "results/quick/time_histories_reduced.npz"}
    job = _job_of(repo, "fig_5_12_damping_models_220kN_40rpm")
    assert job["inputs"] == {"reduced": "results/quick/time_histories_reduced.npz",
                             "modes/4n_220kN": "results/quick/modes/4n_220kN.npz"}
    job = _job_of(repo, "fig_5_2_natural_frequencies")
    assert "family" not in job and job["inputs"] == {"modal_convergence": "results/quick/modal_convergence.npz",
                                                     "linear_model": "results/quick/linear_model.json"}


# ------------------------------------------------------------------ the model file of a run
VARIANT = """extends: {base}
overrides:
  material.density: {{value: 8100.0, unit: kg/m^3, source: "test: a heavier steel"}}
"""


def test_alternative_model_reaches_the_job_and_its_stamp(tmp_path):
    repo = _copy_repo(tmp_path)
    variant = repo / "config" / "variants" / "heavy.yaml"
    variant.write_text(VARIANT.format(base="../model.yaml"))
    results = {}
    for label, extra in (("default", []), ("heavy", ["model=config/variants/heavy.yaml"])):
        proc = _snakemake(repo, "--config", "size=quick", *extra, "-f", "results/quick/linear_model.json")
        assert proc.returncode == 0, proc.stderr[-3000:]
        results[label] = json.loads((repo / "results/quick/linear_model.json").read_text())
        log = (repo / "logs/quick/linear_model.log").read_text().splitlines()
        assert log and all(re.match(r"\d{4}-\d\d-\d\d ", line) for line in log), log  # one writer, whole lines
    default, heavy = results["default"], results["heavy"]
    expected_hash = load_model(variant).hash
    assert heavy["metadata"]["parameter_hash"] == expected_hash != default["metadata"]["parameter_hash"]
    assert heavy["metadata"]["parameter_file"] == "config/variants/heavy.yaml"
    # a heavier string: the torsional frequencies fall by sqrt(7800 / 8100) (G I_p unchanged, inertia
    # rho I_p); the lowest lateral mode is a tensioned string whose tension per unit mass,
    # g (L - x) - W_ob / (rho A), grows with rho, so it rises
    ratio = (7800.0 / 8100.0) ** 0.5
    assert heavy["torsional_hz"][0] == pytest.approx(default["torsional_hz"][0] * ratio, rel=1e-6)
    assert heavy["lateral_hz"][0] > default["lateral_hz"][0]


def test_the_former_profile_key_is_refused_with_the_key_to_use(repo):
    proc = _snakemake(repo, "--config", "profile=quick", "-n", "results/quick/linear_model.json")
    errors = [line for line in proc.stderr.splitlines() if "error" in line.lower()]
    assert proc.returncode == 2 and len(errors) == 1, proc.stderr
    assert "--config profile=quick: the key is size" in errors[0] and "use --config size=quick" in errors[0]


@pytest.mark.parametrize("config, expected", [
    (["size=/some/path.yaml"], "--config size='/some/path.yaml': must be the name of a file in config/profiles/"),
    (["size=Quick"], "--config size='Quick': must be the name of a file in config/profiles/"),
    (["size=../x"], "--config size='../x': must be the name of a file in config/profiles/"),
    (["size=nosuch"], "--config size='nosuch': unknown; available sizes are ['full', 'paper', 'quick']"),
    (["profile=quick", "size=quick"], "--config profile=quick: the key is size"),
    (["model=config"], "parameter file"),
])
def test_a_bad_run_configuration_is_one_line_with_status_2(repo, config, expected):
    proc = _snakemake(repo, "--config", *config, "-n")
    errors = [line for line in proc.stderr.splitlines() if "error" in line.lower() or "Traceback" in line]
    assert proc.returncode == 2 and len(errors) == 1 and expected in errors[0], proc.stderr


def test_a_model_file_outside_the_repository_reaches_the_notebooks(repo, tmp_path):
    outside = tmp_path / "elsewhere" / "my model.yaml"  # a space: the path must be quoted
    outside.parent.mkdir()
    outside.write_text(VARIANT.format(base=repo / "config" / "model.yaml"))
    proc = _snakemake(repo, "--config", "size=quick", f"model={outside}", "-n", "-p", "-f",
                      "figures/quick/fig_5_10_damping_ratios.png")
    assert proc.returncode == 0, proc.stderr
    # the notebook gets the model in its job (DRILLSTRING_JOB, shell-quoted JSON): the absolute path
    job = json.loads(shlex.split((proc.stdout + proc.stderr).split("DRILLSTRING_JOB=", 1)[1])[0])
    assert job["model"] == str(outside.resolve())
    # a variant run leaves the README's figures alone (only the default model's paper run makes them)
    paper = _snakemake(repo, "--config", f"model={outside}", "-n")
    assert paper.returncode == 0 and "readme_figures" not in paper.stdout
    assert "readme_figures" in _snakemake(repo, "-n").stdout


# ------------------------------------------------------------------ Snakemake conventions
def test_lint_is_clean_except_the_justified_conda_lint(repo):
    proc = subprocess.run([*SNAKEMAKE, "--lint"], cwd=repo, capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PYTHONPATH=str(repo / "src")))
    findings = set(re.findall(r"^\s+\* (.+?):?$", proc.stdout + proc.stderr, re.M))
    kinds = {f.split(" in line")[0].split(":")[0] for f in findings}
    assert kinds <= {"Specify a conda environment or container for each rule."}, kinds
    assert "Specify a conda environment or container" in (ROOT / "Snakefile").read_text()  # the justification


# ------------------------------------------------------------------ packaging
def test_regular_install_finds_its_defaults_from_another_directory(tmp_path):
    """``pip install .`` (not editable): the schema, profiles and model come as package data."""
    wheels = tmp_path / "wheels"
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                            "-w", str(wheels), str(ROOT)], capture_output=True, text=True, timeout=300)
    if build.returncode != 0 and "bdist_wheel" in build.stderr:
        pytest.skip("setuptools of this environment cannot build wheels offline (envs/requirements.txt pins one)")
    assert build.returncode == 0, build.stderr
    target = tmp_path / "site"
    inst = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q", "--target",
                           str(target), *map(str, wheels.glob("*.whl"))], capture_output=True, text=True, timeout=300)
    assert inst.returncode == 0, inst.stderr
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    code = ("import drillstring, drillstring.config as c; from pathlib import Path; "
            "m = c.load_model(); p = c.load_profile('quick'); "
            "print(Path(drillstring.__file__).parent, c.config_dir(), m.hash, p.name)")
    proc = subprocess.run([sys.executable, "-c", code], cwd=elsewhere, capture_output=True, text=True, timeout=120,
                          env=dict(os.environ, PYTHONPATH=str(target)))
    assert proc.returncode == 0, proc.stderr
    package, defaults, model_hash, profile = proc.stdout.split()
    assert Path(package).is_relative_to(target) and Path(defaults).is_relative_to(target)
    assert model_hash == load_model().hash and profile == "quick"


# ------------------------------------------------------------------ logs
def test_progress_in_a_job_log_is_whole_lines(monkeypatch, caplog):
    """Without a terminal (a workflow job), progress is logged as whole lines, not a tqdm bar's \\r frames."""
    import io
    import logging

    from drillstring import maps

    monkeypatch.setattr(sys, "stderr", io.StringIO())
    bar = maps._progress_bar(100, "map rayleigh shard 0", "step")
    assert isinstance(bar, maps._LogProgress)
    bar.interval = 0.0
    with caplog.at_level(logging.INFO, logger="drillstring.maps"):
        for _ in range(4):
            bar.update(25)
    lines = [r.getMessage() for r in caplog.records]
    assert len(lines) == 4 and lines[-1].startswith("map rayleigh shard 0: 100/100 step (100 %)")
    assert not any("\r" in line for line in lines) and sys.stderr.getvalue() == ""


def test_the_run_reads_the_parameter_files_of_its_own_checkout(tmp_path):
    """Profiles and the identification study come from the Snakefile's checkout, whatever the venv points to."""
    repo = _copy_repo(tmp_path)
    quick = repo / "config" / "profiles" / "quick.yaml"
    quick.write_text(quick.read_text().replace("duration: {value: 10.0", "duration: {value: -10.0", 1))
    proc = _snakemake(repo, "--config", "size=quick", "-n")
    assert proc.returncode == 2 and f"{repo}/config/profiles/quick.yaml" in proc.stderr, proc.stderr
    assert "must be > 0" in proc.stderr
    dry = _snakemake(_copy_repo(tmp_path / "b"), "--config", "size=quick", "-n", "-p", "-f",
                     "results/quick/identification/junctions-k6.json")
    assert "--profile config/profiles/quick.yaml" in dry.stdout and "--study config/identification.yaml" in dry.stdout


@pytest.mark.parametrize("arg, message", [
    ("modle=config/model.yaml", "--config modle=config/model.yaml: unknown key(s) ['modle']"),
    ("size=", "--config size=: empty"),
])
def test_a_misspelt_or_empty_config_key_stops_the_workflow(repo, arg, message):
    proc = _snakemake(repo, "-n", "--config", arg)
    assert proc.returncode != 0 and message in proc.stderr + proc.stdout, proc.stderr[-2000:]


def test_an_implausible_value_is_one_warning_line_and_the_workflow_plans_on(repo, tmp_path):
    variant = tmp_path / "stiff.yaml"
    variant.write_text(f"extends: {repo / 'config' / 'model.yaml'}\noverrides:\n"
                       "  material.youngs_modulus: {value: 1.0e+300, unit: Pa, source: probe}\n")
    proc = _snakemake(repo, "-n", "--config", "size=quick", f"model={variant}")
    warned = [line for line in proc.stderr.splitlines() if line.startswith("warning: ")]
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert len(warned) == 1 and "youngs_modulus.value = 1e+300 Pa: outside the plausible range" in warned[0]
    assert sum("youngs_modulus" in line for line in proc.stderr.splitlines()) == 1, proc.stderr[-2000:]  # once


def test_a_unit_of_another_dimension_stops_the_workflow(repo, tmp_path):
    variant = tmp_path / "furlongs.yaml"
    variant.write_text(f"extends: {repo / 'config' / 'model.yaml'}\noverrides:\n"
                       "  material.youngs_modulus: {value: 210, unit: furlongs, source: probe}\n")
    proc = _snakemake(repo, "-n", "--config", "size=quick", f"model={variant}")
    assert proc.returncode != 0
    assert "material.youngs_modulus.unit = 'furlongs': has dimension [length]" in proc.stderr + proc.stdout


def test_the_cluster_test_expects_the_jobs_of_the_dry_run_outside_localrules(tmp_path):
    # the expectation of tests/cluster/run_cluster_test.sh, derived from the workflow (it was a typed count)
    sys.path.insert(0, str(ROOT / "tests" / "cluster"))
    import expected_jobs

    repo = _copy_repo(tmp_path)
    local = expected_jobs.local_rules((repo / "Snakefile").read_text())
    assert {"all", "map_gather", "probability_gather"} <= local
    assert "map_shard" not in local and "modes" not in local
    proc = _snakemake(repo, "results/quick/maps/map_rayleigh.nc", "-n", "--quiet", "rules", "--config", "size=quick")
    assert proc.returncode == 0, proc.stderr[-2000:]
    counts = expected_jobs.job_counts(proc.stdout + proc.stderr)
    from drillstring.config import load_profile
    from drillstring.maps import grid

    quick = load_profile("quick")
    assert counts["map_shard"] == grid(quick).n_shards and counts["map_gather"] == 1
    assert counts["modes"] == len(quick["maps.wob"])  # the modes of each W_ob row, mesh of the maps
