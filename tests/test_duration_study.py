"""The duration study: its file, the ranking with the declared tie-break, and the duration of every run."""

from __future__ import annotations

import copy

import pytest
import yaml

from drillstring import load_model, load_profile
from drillstring.config import ConfigError, config_dir
from drillstring.duration_study import apply, candidates, rank, run_candidate, study

from test_claims import USED, faithful_run


@pytest.fixture(scope="module")
def params():
    return load_model()


def _study_file(tmp_path, change):
    doc = yaml.safe_load((config_dir() / "duration_study.yaml").read_text())
    change(doc)
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_the_committed_study_declares_its_candidates_claims_and_rule():
    doc = study()
    assert list(candidates()) == ["t30", "t40", "t50", "t60", "t80", "t100"]
    assert sorted(doc["claims"]["value"]) == sorted(USED)  # the stabilizer study's six, no independent claim
    assert doc["tie_break"]["value"] == "longest"


@pytest.mark.parametrize("change, message", [
    (lambda d: d.update(tolerance={"value": 0.1}), r"unknown keys \['tolerance'\]; the study has exactly"),
    (lambda d: d["candidates"].update(value=[30.0, 0.0]), r"candidates.value\[1\] = 0.0: must be a finite duration > 0 s"),
    (lambda d: d["candidates"].update(value=[-5.0]), r"candidates.value\[0\] = -5.0: must be a finite duration > 0 s"),
    (lambda d: d["candidates"].update(value=[float("nan")]), r"candidates.value\[0\] = nan: must be a finite duration"),
    (lambda d: d["candidates"].update(unit="min"), r"candidates.unit = 'min': the study is written in s"),
    (lambda d: d.pop("tie_break"), r"tie_break is not declared; give tie_break: \{value, unit, source\} before any run"),
    (lambda d: d["tie_break"].update(value="closest"), r"tie_break = 'closest': allowed are \['longest'\]"),
    (lambda d: d["claims"]["value"].append("pmap_model3"), r"claims = .*: must be the registry's claims marked"),
])
def test_a_bad_study_file_is_refused_in_one_line(tmp_path, change, message):
    path = _study_file(tmp_path, change)
    with pytest.raises(ConfigError, match=message) as info:
        study(path)
    assert "\n" not in str(info.value) and str(path) in str(info.value)


def _run(candidate: str, seconds: float, broken_claim: str | None = None) -> dict:
    """A synthetic run of one candidate; ``broken_claim`` fails one claim (c100_80: backward whirl)."""
    run = dict(faithful_run(), candidate=candidate, duration_s=seconds)
    if broken_claim == "c100_80":
        for m in run["ensembles"]["c100_80"]:
            m["backward_whirl"] = True
    elif broken_claim == "c220_40":
        for m in run["ensembles"]["c220_40"]:
            m["severity_index"] = 2.0  # still severe and forward: agrees in kind only
    return run


def test_the_longest_of_the_tied_durations_is_picked(params):
    """t100 agrees with one claim fewer, so the tie is t30 / t50 / t60 and the declared rule picks t60,
    neither the shortest tied (t30) nor the longest candidate (t100)."""
    runs = [_run("t100", 100.0, "c100_80"), _run("t60", 60.0), _run("t30", 30.0), _run("t50", 50.0),
            _run("t40", 40.0, "c220_40"), dict(_run("t80", 80.0), status="buckles at 220 kN")]
    out = rank(runs, params)
    assert out["tied"] == ["t30", "t50", "t60"] and out["best"] == "t60" and out["tie_break"] == "longest"
    order = [c for c, _ in out["ranking"]]
    assert order == ["t30", "t50", "t60", "t40", "t100", "t80"]
    scores = dict(out["ranking"])
    assert (scores["t60"]["agrees"], scores["t60"]["in_kind"]) == (len(USED), len(USED))
    assert (scores["t40"]["agrees"], scores["t40"]["in_kind"]) == (len(USED) - 1, len(USED))
    assert scores["t100"]["claims"]["c100_80"]["verdict"] == "differs"


def test_a_run_of_another_duration_is_refused(params):
    with pytest.raises(ConfigError, match="rank: run t50 lasted 100.0 s, not the candidate's 50 s; rerun it"):
        rank([_run("t50", 100.0)], params)
    with pytest.raises(ConfigError, match=r"candidates \['t45'\] are not in the study file"):
        rank([_run("t45", 45.0)], params)


def test_the_runner_gives_every_run_the_candidate_duration(tmp_path):
    """Tiny durations on the quick profile's coarse map with an ensemble of two: every point and every
    ensemble member starts its steady window at 80 % of the candidate's duration, and the profile the
    runner uses carries the duration in every key the study names."""
    path = _study_file(tmp_path, lambda d: d["candidates"].update(value=[0.5, 1.0]))
    quick = load_profile("quick")
    doc = copy.deepcopy(quick.document)
    doc["time_histories"]["ensemble_size"]["value"] = 2
    profile = load_profile(doc)
    for cid, seconds in (("t0.5", 0.5), ("t1", 1.0)):
        p = apply(profile, cid, path)
        for key in ("time_histories.reduced_duration", "maps.duration", "identification.duration"):
            assert p[key] == seconds
        assert p["probability_maps.duration"] == quick["probability_maps.duration"]  # not in applies_to
    run = run_candidate(load_model(), profile, "t0.5", path)
    assert run["status"] == "ok" and run["duration_s"] == 0.5
    members = list(run["points"].values()) + [m for ms in run["ensembles"].values() for m in ms]
    assert len(run["points"]) == 4 + 3 and sum(len(ms) for ms in run["ensembles"].values()) == 2 * 4
    for m in members:
        assert m["steady_start_s"] == pytest.approx(0.8 * 0.5)


def test_a_variant_profile_is_written_at_the_candidate_duration(tmp_path, capsys):
    from drillstring.duration_study import main

    out = tmp_path / "quick_t50.yaml"
    assert main(["profile", "--profile", "quick", "--candidate", "t50", "--out", str(out)]) == 0
    variant = load_profile(out)
    assert variant.name == "quick_t50" and variant["maps.duration"] == 50.0
    assert variant["mesh.simulation"] == load_profile("quick")["mesh.simulation"]
    assert main(["profile", "--profile", "quick", "--out", str(tmp_path / "x.yaml")]) == 2
    assert capsys.readouterr().err.strip().endswith("profile needs --candidate (one of "
                                                    "['t30', 't40', 't50', 't60', 't80', 't100'])")


def test_the_rank_command_writes_the_table_and_the_pick(tmp_path, params):
    import json

    from drillstring.duration_study import main
    from drillstring.provenance import stamp
    from drillstring.results.files import write_json

    inputs = []
    for cid, seconds in candidates().items():
        path = tmp_path / f"{cid}.json"
        write_json(path, dict(_run(cid, seconds, "c100_80" if seconds > 60 else None), wall_time_s=1.0),
                   metadata=stamp(params))
        inputs.append(str(path))
    out = tmp_path / "ranking.json"
    assert main(["rank", "--profile", "quick", "--out", str(out), "--inputs", *inputs]) == 0
    doc = json.loads(out.read_text())
    assert doc["tied"] == ["t30", "t40", "t50", "t60"] and doc["best"] == "t60" and doc["best_duration_s"] == 60.0
    row = doc["table"][0]
    assert row["candidate"] == "t30" and row["c160_105"]["members"] == 8 and doc["metadata"]["parameter_hash"]
    assert main(["rank", "--profile", "quick", "--out", str(out), "--inputs", *inputs[:-1]]) == 2
