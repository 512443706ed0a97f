"""The notebooks' context: the job the workflow passes (DRILLSTRING_JOB), the fallback without one,
and the figure families of notebooks/index.yaml."""

from __future__ import annotations

import json
import re
import warnings
from pathlib import Path

import pytest

from drillstring import figures
from drillstring.config import ConfigError
from drillstring.figures import JobError

ROOT = Path(__file__).resolve().parents[1]
INDEX = figures.read_index(ROOT / "notebooks" / "index.yaml")
FAMILIES = sorted({e["family"] for e in INDEX.values() if e.get("family")})


@pytest.fixture
def clean_env(monkeypatch):
    for var in (figures.JOB_VARIABLE, "DRILLSTRING_FIGURE", "DRILLSTRING_PROFILE", "DRILLSTRING_RESULTS",
                "DRILLSTRING_FIGURES", "DRILLSTRING_MODEL"):
        monkeypatch.delenv(var, raising=False)
    return monkeypatch


def _gathered_map(path: Path, **attrs) -> Path:
    """A gathered netCDF map with the attributes of a stamp (``attrs``), as ``drillstring.maps`` writes one."""
    import numpy as np
    import xarray as xr

    path.parent.mkdir(parents=True, exist_ok=True)
    xr.Dataset({"severe": (("wob", "rpm"), np.zeros((1, 2)))}, coords={"wob": [100.0], "rpm": [60.0, 120.0]},
               attrs=attrs).to_netcdf(path, engine="h5netcdf")
    return path


def _job(tmp_path, **overrides) -> dict:
    for name in ("map_adapted.nc", "map_rayleigh.nc"):
        _gathered_map(tmp_path / name)
    job = {"figure": "fig_5_15_map_adapted", "family": "map", "member": {"damping": "adapted", "reference": "rayleigh"},
           "text": {"title": "Fig. 5.15 — a title", "claims": "- a claim"}, "size": "quick",
           "inputs": {"map": str(tmp_path / "map_adapted.nc"), "reference": str(tmp_path / "map_rayleigh.nc")},
           "outputs": {"png": str(tmp_path / "out" / "f.png"), "data": str(tmp_path / "out" / "f.json")}}
    job.update(overrides)
    return job


def test_job_gives_the_member_the_declared_inputs_and_outputs(clean_env, tmp_path):
    clean_env.setenv(figures.JOB_VARIABLE, json.dumps(_job(tmp_path)))
    ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")
    assert ctx.name == "fig_5_15_map_adapted" and ctx.member["damping"] == "adapted" and ctx.from_job
    assert ctx.profile_name == "quick"
    # the declared path, whatever default the notebook names
    assert ctx.input("map", "maps/elsewhere.nc") == tmp_path / "map_adapted.nc"
    assert ctx.output("png") == tmp_path / "out" / "f.png"
    assert ctx.markdown("title", heading=2).data == "## Fig. 5.15 — a title"
    with pytest.raises(JobError, match="declares no input 'frf_bands'"):
        ctx.input("frf_bands", "frf_bands.npz")
    # a declared input the notebook never read is a wrong declaration: save refuses
    with pytest.raises(JobError, match=r"inputs \['reference'\] that the notebook did not read"):
        ctx.check_inputs_read()
    ctx.input("reference")
    ctx.check_inputs_read()
    assert set(ctx.stamp()["inputs"]) == {"map", "reference"} and ctx.stamp()["member"]["damping"] == "adapted"
    assert "map: " in ctx.describe() and "family map" in ctx.describe()


def test_an_input_is_checked_against_the_current_parameters_whatever_its_kind(clean_env, tmp_path):
    """The stamp of a gathered map (.nc attributes) is recorded and its parameter hash checked, like that of a
    .json or .npz result; its profile is compared by its reader on the one section that made it."""
    clean_env.setenv(figures.JOB_VARIABLE, json.dumps(_job(tmp_path)))
    ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")
    stale = {"code_version": "abc1234", "created": "2026-01-01T00:00:00+00:00", "parameter_hash": "0123456789abcdef",
             "profile_hash": "another", "profile_document": "{}"}
    _gathered_map(tmp_path / "map_adapted.nc", **stale)
    # another model's map: refused (the figure would be stamped with this model's hash and drawn from that one)
    with pytest.raises(ConfigError, match="was made with parameter_hash 0123456789abcdef.*never drawn from a result "
                                          "of another model"):
        ctx.input("map")
    _gathered_map(tmp_path / "map_adapted.nc", **{**stale, "parameter_hash": ctx.params.hash})
    with pytest.warns(UserWarning) as caught:  # the same model, another profile: its reader compares the section
        warnings.warn("placeholder")
        ctx.input("map")
    assert not [w for w in caught if "profile_hash" in str(w.message)]
    assert ctx.stamp()["inputs"]["map"]["code_version"] == "abc1234"
    assert ctx.stamp()["inputs"]["map"]["profile_hash"] == "another"
    current = {"parameter_hash": ctx.params.hash, "profile_hash": ctx.profile.hash}
    _gathered_map(tmp_path / "map_rayleigh.nc", **current)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ctx.input("reference")
    # a result without a profile document is compared on its whole profile
    (tmp_path / "r.json").write_text(json.dumps({"metadata": {**current, "profile_hash": "another"}}))
    clean_env.setenv(figures.JOB_VARIABLE, json.dumps(_job(tmp_path, inputs={"r": str(tmp_path / "r.json")})))
    with pytest.warns(UserWarning, match="was made with profile_hash another"):
        figures.context(family="map", default="fig_5_14_map_rayleigh").input("r")


def test_the_job_names_the_profile_and_model_files_of_the_run(clean_env, tmp_path):
    """The workflow passes its own checkout's profile file and the model file (absolute paths)."""
    profile = tmp_path / "profiles" / "quick.yaml"
    profile.parent.mkdir()
    profile.write_text((ROOT / "config" / "profiles" / "quick.yaml").read_text())
    model = tmp_path / "elsewhere" / "my model.yaml"
    model.parent.mkdir()
    model.write_text((ROOT / "config" / "model.yaml").read_text())
    clean_env.setenv(figures.JOB_VARIABLE, json.dumps(_job(tmp_path, profile=str(profile), model=str(model))))
    ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")
    assert ctx.profile_file == str(profile) and ctx.profile.name == "quick" and ctx.profile_name == "quick"
    assert ctx.stamp()["parameter_file"] == str(model) and ctx.stamp()["profile"] == "quick"
    # a file of the wrong size is refused before any computing
    profile.write_text(profile.read_text().replace("profile: quick", "profile: paper", 1))
    with pytest.raises(ConfigError, match="must equal the file name .quick."):
        figures.context(family="map", default="fig_5_14_map_rayleigh")


def test_without_a_job_the_profile_may_be_a_file(clean_env, tmp_path):
    clean_env.setenv("DRILLSTRING_PROFILE", str(ROOT / "config" / "profiles" / "quick.yaml"))
    ctx = figures.context("fig_3_4_bit_torque")
    assert ctx.profile_name == "quick" and ctx.profile_file.endswith("quick.yaml") and ctx.profile.name == "quick"
    assert ctx.figures == ROOT / "figures" / "quick"


def test_a_job_for_another_notebook_is_refused(clean_env, tmp_path):
    clean_env.setenv(figures.JOB_VARIABLE, json.dumps(_job(tmp_path)))
    with pytest.raises(JobError, match="family 'map'"):
        figures.context(family="frf_band", default="fig_5_19_frf_rayleigh")
    with pytest.raises(JobError, match="is for figure 'fig_5_15_map_adapted'"):
        figures.context("fig_5_2_natural_frequencies")


@pytest.mark.parametrize("value, message", [("{not json", "not JSON"), ('["a"]', "JSON object"),
                                            ('{"figure": "x", "paths": {}}', "unknown keys")])
def test_a_malformed_job_is_refused(value, message):
    with pytest.raises(JobError, match=message):
        figures.read_job(value)


def test_without_a_job_the_default_member_and_paths(clean_env, tmp_path):
    clean_env.setenv("DRILLSTRING_PROFILE", "quick")
    clean_env.setenv("DRILLSTRING_RESULTS", str(tmp_path))
    (tmp_path / "maps").mkdir()
    _gathered_map(tmp_path / "maps" / "map_rayleigh.nc")
    ctx = figures.context(family="map", default="fig_5_14_map_rayleigh")
    assert ctx.name == "fig_5_14_map_rayleigh" and ctx.member == {"damping": "rayleigh"} and not ctx.from_job
    assert ctx.text["title"].startswith("Fig. 5.14")
    assert ctx.input("map", "maps/map_rayleigh.nc") == tmp_path / "maps" / "map_rayleigh.nc"
    assert ctx.output("png", "fig_5_14_map_rayleigh.png").name == "fig_5_14_map_rayleigh.png"
    ctx.check_inputs_read()  # nothing declared, nothing to check
    with pytest.raises(FileNotFoundError, match="drillstring.workflow"):
        ctx.input("reference", "maps/map_adapted.nc")
    # another member of the family, chosen by name
    clean_env.setenv("DRILLSTRING_FIGURE", "fig_5_16_map_polynomial")
    assert figures.context(family="map", default="fig_5_14_map_rayleigh").member["reference"] == "rayleigh"
    clean_env.setenv("DRILLSTRING_FIGURE", "fig_5_19_frf_rayleigh")
    with pytest.raises(JobError, match="not a figure of family 'map'"):
        figures.context(family="map", default="fig_5_14_map_rayleigh")


@pytest.mark.parametrize("family", FAMILIES)
def test_each_family_has_one_notebook_whose_default_is_a_member(family):
    members = figures.family_members(family, INDEX)
    assert len(members) >= 2
    source = (ROOT / "notebooks" / f"{family}.py").read_text()
    default = re.search(rf'figures\.context\(family="{family}", default="(\w+)"\)', source)
    assert default and default.group(1) in members, f"notebooks/{family}.py"
    for name, entry in members.items():
        assert entry["member"] and {"title", "claims"} <= set(entry["text"]), name
        assert entry["text"]["title"].startswith(entry["number"].split("/")[0]), name
        assert not (ROOT / "notebooks" / f"{name}.py").exists(), f"{name} is drawn by notebooks/{family}.py"


def test_every_figure_of_the_index_has_a_notebook():
    for name, entry in INDEX.items():
        notebook = ROOT / "notebooks" / f"{entry.get('family') or name}.py"
        assert notebook.exists(), name
