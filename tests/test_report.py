"""The report's inputs: the workflow passes every file by role; the report refuses what it cannot read
and builds no model of its own."""

import ast
import json
from pathlib import Path

import pytest

from drillstring import report, results
from drillstring.config import ConfigError, load_profile

PACKAGE = Path(report.__file__).resolve().parent


def test_an_unknown_role_is_refused_with_the_roles_allowed(params, tmp_path):
    f = tmp_path / "lm.json"
    f.write_text("{}")
    with pytest.raises(ConfigError, match=r"unknown role\(s\) \['linear_modle'\].*'linear_model'"):
        report.collect(params, load_profile("quick"), {"linear_modle": f})


def test_a_missing_file_is_refused_by_name(params, tmp_path):
    with pytest.raises(ConfigError, match=r"no such file: linear_model=.*nowhere\.json"):
        report.collect(params, load_profile("quick"), {"linear_model": tmp_path / "nowhere.json"})


def test_the_command_line_takes_role_path_pairs_or_one_folder(tmp_path):
    (tmp_path / "linear_model.json").write_text("{}")
    (tmp_path / "full").mkdir()
    (tmp_path / "full" / "c220_40_complete.npz").write_bytes(b"")
    assert report.input_files(None, tmp_path) == {"linear_model": tmp_path / "linear_model.json",
                                                  "full/c220_40_complete": tmp_path / "full" / "c220_40_complete.npz"}
    assert report.input_files(["reduced=a/b.npz", "full/c1_x=c.npz"]) == {"reduced": "a/b.npz", "full/c1_x": "c.npz"}
    with pytest.raises(ConfigError, match="not ROLE=PATH"):
        report.input_files(["results/quick/linear_model.json"])
    with pytest.raises(ConfigError, match="not both"):
        report.input_files(["reduced=a.npz"], tmp_path)


def test_a_section_appears_exactly_when_its_file_is_given(params, tmp_path):
    lm = tmp_path / "linear_model.json"
    lm.write_text(json.dumps({"dof": 10, "omega_1_rad_s": 1.0, "modes_below_threshold": {"y": 3},
                              "torsional_hz": [0.1] * 8, "lateral_hz": [1.0] * 8,
                              "damping": {"polynomial": {"max_abs_residual_used": 0.0}}}))
    with_lm = report.collect(params, load_profile("quick"), {"linear_model": lm})
    without = report.collect(params, load_profile("quick"), {})
    assert with_lm["linear_model"]["dof"] == 10 and "linear_model" not in without
    assert without["maps"] == {} and without["probability_maps"] == {}


@pytest.mark.parametrize("role", ["linear_model", "identification", "lever_arm", "torque_budget", "sensitivity",
                                  "mechanisms"])
def test_a_json_result_changed_after_writing_is_refused_by_the_report(params, tmp_path, role):
    """Every JSON result the report prints from is read with its checksum verified: a number edited in place
    (the file still parses) stops the report in one line naming the file and its rule."""
    from drillstring.results import ResultFileError, filename
    from drillstring.results.files import write_json

    path = write_json(tmp_path / "results" / "quick" / filename(role), {"value": 0.154509893249884})
    path.write_text(path.read_text().replace("0.154509893249884", "0.164509893249884"))
    with pytest.raises(ResultFileError, match=f"differs from its checksum.*rule {results.RULES[role]} rebuilds it") as err:
        report.collect(params, load_profile("quick"), {role: path})
    assert "\n" not in str(err.value)


@pytest.mark.parametrize("module", ["report", "manuscript"])
def test_the_report_builds_no_model(module):
    """The report layer reads results: it imports none of the modules that build or run a model."""
    builders = {"fem", "timedomain", "integrator", "unbalance", "modal", "maps", "identification", "torque_budget",
                "sensitivity", "workflow", "geometric"}
    imported = set()
    for node in ast.walk(ast.parse((PACKAGE / f"{module}.py").read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            imported |= {(node.module or "").split(".")[0]} if node.module else {a.name for a in node.names}
    assert not imported & builders, sorted(imported & builders)
