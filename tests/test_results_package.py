"""The package that owns the result files (drillstring.results): the one role -> path table, the maps read and
written by their kinds, the claims' source protocol, and that no other module spells a path of ``results/``.

The references are independent readings and writings of the same files: the gather step
(:func:`drillstring.maps.gather`) for the write side and a direct xarray read of the netCDF for what the claims
read; both are checked on small maps built here, with diverged points, NaN and per-run arrays.
"""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from drillstring import claims, results
from drillstring.config import ConfigError, load_model
from drillstring.results.files import dataset_digest, read_dataset, write_dataset
from drillstring.results import PATHS, Layout

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "drillstring"


# ---------------------------------------------------------------- the table

def test_a_role_names_one_file_and_an_entry_a_rule_output():
    run = Layout("quick")
    assert run.path("map_rayleigh") == "results/quick/maps/map_rayleigh.nc"
    assert run.path("map_{damping}", damping="adapted") == "results/quick/maps/map_adapted.nc"
    assert run.path("full/c220_40_complete") == "results/quick/full/c220_40_complete.npz"
    assert run.path("modes/4n_172.5kN") == "results/quick/modes/4n_172.5kN.npz"
    assert run.path("reduced") == "results/quick/time_histories_reduced.npz"
    assert run.pattern("map_shard/{damping}/{shard}") == "results/quick/maps/{damping}/shard_{shard}.nc"
    assert str(run.figures) == "figures/quick" and str(Layout("paper", Path("/r")).manuscript) == "/r/manuscript/build/paper"
    assert results.resolve("pmap_polynomial") == "probability/pmap_polynomial.nc"
    assert results.resolve("maps/map_rayleigh.nc") == "maps/map_rayleigh.nc"  # a path stays a path
    assert results.step_of("time_histories_reduced.npz") == "time_histories_reduced"
    assert results.step_of("maps/map_rayleigh.nc") == "map_rayleigh"


def test_an_unknown_role_or_a_missing_wildcard_is_one_line():
    with pytest.raises(ConfigError, match=r"^result role 'map': unknown; the roles are \[") as err:
        Layout("quick").path("map")
    assert "\n" not in str(err.value)
    with pytest.raises(ConfigError, match=r"give its wildcard\(s\) \['damping'\]"):
        Layout("quick").path("map_{damping}")
    with pytest.raises(ConfigError, match="not an entry of the path table"):
        Layout("quick").pattern("map_rayleigh")


def test_result_files_finds_the_report_roles_of_a_folder(tmp_path):
    for role in ("linear_model", "map_adapted", "full/c220_40_simplified"):
        path = tmp_path / results.filename(role)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("{}")
    assert results.result_files(tmp_path) == {
        "linear_model": tmp_path / "linear_model.json", "map_adapted": tmp_path / "maps" / "map_adapted.nc",
        "full/c220_40_simplified": tmp_path / "full" / "c220_40_simplified.npz"}
    with pytest.raises(ConfigError, match=r"report inputs: unknown role\(s\) \['maps'\]"):
        results.checked_roles({"maps": tmp_path})


def _strings(path: Path):
    """The string constants and f-strings of a module (a formatted value written ``X``), docstrings left out."""
    tree = ast.parse(path.read_text())
    docstrings = {id(node.body[0].value) for node in ast.walk(tree)
                  if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
                  and node.body and isinstance(node.body[0], ast.Expr) and isinstance(node.body[0].value, ast.Constant)}
    parts = {id(v) for node in ast.walk(tree) if isinstance(node, ast.JoinedStr) for v in node.values}
    for node in ast.walk(tree):
        if isinstance(node, ast.JoinedStr):
            yield node.lineno, "".join(v.value if isinstance(v, ast.Constant) else "X" for v in node.values)
        elif (isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings
              and id(node) not in parts):
            yield node.lineno, node.value


# A file of the table, its wildcards matching anything: what a spelled result path ends with.
TABLE = [re.compile(re.sub(r"\\\{\w+\\\}", ".+", re.escape(p)) + "$") for p in PATHS.values()]


def _spelled(path: Path) -> list[str]:
    """The strings of ``path`` that spell a result path: ``results/...`` or a file of the path table."""
    return [f"{path.relative_to(ROOT)}:{line}: {s!r}" for line, s in _strings(path)
            if "results/" in s or any(t.search(s) for t in TABLE)]


def test_no_module_or_notebook_outside_the_package_spells_a_result_path():
    files = [p for p in PACKAGE.rglob("*.py") if "results" not in p.relative_to(PACKAGE).parts[:1]] + sorted(
        (ROOT / "notebooks").glob("*.py"))
    spelled = [hit for f in files for hit in _spelled(f)]
    assert not spelled, spelled


def _rule_outputs(text: str) -> dict[str, list[str]]:
    """Rule -> the roles of the result files its ``output:`` names (``RUN.pattern("...")``, ``RUN.path("...")``)."""
    outputs = {}
    for block in re.split(r"\n(?=rule \w+:)", text):
        m = re.match(r"rule (\w+):", block)
        out = re.search(r"\n    output:\n(.*?)(?=\n    \w+:|\Z)", block, re.S)
        if m and out:
            outputs[m.group(1)] = re.findall(r"RUN\.(?:pattern|path)\(\"([^\"]+)\"", out.group(1))
    return outputs


def test_every_role_is_the_output_of_the_rule_the_table_names():
    """What a refused file's message names (drillstring.results.files.rebuilt_by) is the rule whose output the
    file is, read from the rules themselves; and no rule spells a result path but through the table."""
    text = "\n".join(p.read_text() for p in [ROOT / "Snakefile", *sorted((ROOT / "rules").glob("*.smk"))])
    made = {results.role_of(role)[0]: rule for rule, roles in _rule_outputs(text).items() for role in roles}
    assert made == results.RULES
    assert "{RES}" not in text and not re.search(r"f\"results/", text)
    assert results.rule_of_path("results/paper/maps/rayleigh/shard_003.nc") == "map_shard"
    assert results.role_of_path("results/quick/full/c220_40_complete.npz") == "full/c220_40_complete"
    assert results.rule_of_path("results/quick/identification/bha-k8.json") == "identification_candidate"
    # a figure's numbers and the command line's map share a role's file name, not a results folder
    assert results.rule_of_path("figures/quick/identification.json") is None
    assert results.rule_of_path("figures/quick/torque_budget.json") is None
    assert results.rule_of_path("drillstring-out/quick/maps/map_rayleigh.nc") is None
    assert results.rule_of_path("/data/run/results/paper/torque_budget.json") == "torque_budget"


def test_a_rule_output_is_read_from_the_rules_text():
    text = ('rule a:\n    input:\n        RUN.path("linear_model"),\n    output:\n        ensure(RUN.pattern('
            '"map_shard/{damping}/{shard}"), non_empty=True),\n    log:\n        "x"\n\n\nrule b:\n    output:\n'
            '        RUN.path("lever_arm"),\n')
    assert _rule_outputs(text) == {"a": ["map_shard/{damping}/{shard}"], "b": ["lever_arm"]}


def _scoring_steps() -> set[str]:
    """The workflow's steps that judge against the claims registry: they call ``score``, ``rank`` or ``evaluate``
    (drillstring.identification, drillstring.claims), whose rules and root causes come from config/claims.yaml."""
    tree = ast.parse((PACKAGE / "workflow.py").read_text())
    steps = set()
    for f in tree.body:
        if isinstance(f, ast.FunctionDef) and any(getattr(d, "id", None) == "step" for d in f.decorator_list):
            called = {n.func.id if isinstance(n.func, ast.Name) else getattr(n.func, "attr", None)
                      for n in ast.walk(f) if isinstance(n, ast.Call)}
            if called & {"score", "rank", "evaluate"}:
                steps.add(f.name)
    return steps


def test_a_step_that_judges_claims_declares_the_registry():
    """A rule whose step scores against the claims has config/claims.yaml among its inputs, so a rule or a root
    cause edited in the registry reruns it (lever_arm_comparison wrote the registry's root causes into its
    scores without declaring it, and the file of a run went stale on them)."""
    text = "\n".join(p.read_text() for p in [ROOT / "Snakefile", *sorted((ROOT / "rules").glob("*.smk"))])
    steps = _scoring_steps()
    assert {"lever_arm_comparison", "identification"} <= steps
    for step in steps:
        block = next(b for b in re.split(r"\n(?=rule \w+:)", text)
                     if re.search(rf"drillstring\.workflow {step} ", b))
        inputs = re.search(r"\n    input:\n(.*?)(?=\n    \w+:)", block, re.S).group(1)
        assert "claims=CLAIMS_FILE" in inputs, f"the rule running step {step} does not declare config/claims.yaml"


def test_a_spelled_result_path_is_found(tmp_path, monkeypatch):
    (tmp_path / "m.py").write_text('"""Reads maps/map_rayleigh.nc."""\nA = f"maps/map_{d}.nc"\nB = "linear_model.json"\n'
                                   'C = "results/quick"\nD = "map_rayleigh"\nE = f"{RES}/full/{c}_{m}.npz"\n')
    monkeypatch.setattr(f"{__name__}.ROOT", tmp_path)
    assert [h.split(": ", 1)[1] for h in _spelled(tmp_path / "m.py")] == [
        "'maps/map_X.nc'", "'linear_model.json'", "'results/quick'", "'X/full/X_X.npz'"]


# ---------------------------------------------------------------- the maps

def _shard(shard: int, wob: float, rng) -> xr.Dataset:
    """One shard of a dynamic map on a 1 x 3 grid, the second point diverged, with the attributes gather checks."""
    shape = (1, 1, 3)
    diverged = np.array([[[0, 1, 0]]], np.int8)
    flag = lambda: np.where(diverged == 1, -1, rng.integers(0, 2, shape)).astype(np.int8)  # noqa: E731
    data = {"severe": flag(), "backward_whirl": flag(), "contact": flag(), "diverged": diverged,
            "severity_index": rng.random(shape),  # finite where diverged too: the readers must mask it
            "whirl_frequency_hz": rng.normal(size=shape),
            "max_radial_over_clearance": rng.random(shape), "linear_radial_over_clearance": rng.random(shape)}
    return xr.Dataset({k: (("damping", "wob", "rpm"), v, {"description": k}) for k, v in data.items()},
                      coords={"damping": ["rayleigh"], "wob": ("wob", [wob], {"units": "kN"}),
                              "rpm": ("rpm", [40.0, 80.0, 120.0], {"units": "rpm"})},
                      attrs={"parameter_hash": "h", "profile": "quick", "profile_hash": "p", "damping": "rayleigh",
                             "n_shards": 2, "torsion": "free", "shard": shard, "wall_time_s": 1.0,
                             "code_version": "abc", "duration_s": 3.0,
                             "profile_document": json.dumps({"maps": {"output_interval": {"value": 0.01}}})})


@pytest.fixture
def gathered(tmp_path):
    """A dynamic map written by the frozen gather step (drillstring.maps.gather) from two shards."""
    from drillstring.maps import gather

    rng = np.random.default_rng(3)
    shards = [write_dataset(_shard(i, w, rng), tmp_path / f"shard_{i:03d}.nc") for i, w in enumerate((100.0, 220.0))]
    return gather(shards, tmp_path / "map_rayleigh.nc") and tmp_path / "map_rayleigh.nc"


def test_a_dynamic_map_writes_back_what_the_gather_step_wrote(gathered, tmp_path):
    params = load_model()
    the_map = results.DynamicMap.read(gathered, params)
    assert the_map.damping == "rayleigh" and the_map.wob.tolist() == [100.0, 220.0]
    copy = the_map.write(tmp_path / "copy.nc")
    a, b = read_dataset(gathered), read_dataset(copy)
    xr.testing.assert_identical(a, b)
    assert dataset_digest(a) == dataset_digest(b) == a.attrs["content_sha256"] == b.attrs["content_sha256"]


def _pmap(path: Path, rng) -> Path:
    """A probability map of 2 x 2 points and 4 runs, one run diverged."""
    shape, runs = (1, 2, 2), (1, 2, 2, 4)
    gone = np.zeros(runs, np.int8)
    gone[0, 1, 0, 2] = 1
    sample = {f"sample_{k}": np.where(gone == 1, -1, rng.integers(0, 2, runs)).astype(np.int8)
              for k in ("severe", "backward_whirl", "contact")}
    valid = (1 - gone).sum(-1)
    counts = {f"{q}_count": (sample[f"sample_{k}"] == 1).sum(-1) for q, k in (("severe", "severe"),
                                                                             ("backward", "backward_whirl"),
                                                                             ("contact", "contact"))}
    data = {**{k: (("damping", "wob", "rpm", "sample"), v) for k, v in {**sample, "sample_diverged": gone}.items()},
            **{k: (("damping", "wob", "rpm"), v) for k, v in counts.items()},
            "valid_count": (("damping", "wob", "rpm"), valid),
            "p_severe": (("damping", "wob", "rpm"), counts["severe_count"] / valid),
            "p_backward": (("damping", "wob", "rpm"), counts["backward_count"] / valid),
            "p_severe_low": (("damping", "wob", "rpm"), rng.random(shape) * 0.1),
            "p_severe_high": (("damping", "wob", "rpm"), 0.9 + rng.random(shape) * 0.1)}
    ds = xr.Dataset(data, coords={"damping": ["adapted"], "wob": [100.0, 220.0], "rpm": [40.0, 80.0]})
    return write_dataset(ds, path)


def _direct_map_fields(path):
    """The claims' arrays of a dynamic map read straight from the netCDF with xarray: the reference the kinds are
    checked against (the claims' former reader of the file)."""
    with xr.open_dataset(path, engine="h5netcdf") as d:
        gone = d["diverged"].values[0] == 1
        return claims.MapFields(d.wob.values, d.rpm.values, *(d[k].values[0].astype(int) for k in
                                ("severe", "backward_whirl", "contact")), d["linear_radial_over_clearance"].values[0],
                                np.where(gone, np.nan, d["severity_index"].values[0]),
                                np.where(gone, np.nan, d["whirl_frequency_hz"].values[0]))


def _direct_pmap_fields(path):
    with xr.open_dataset(path, engine="h5netcdf") as d:
        gone = d["sample_diverged"].values[0] == 1
        flag = lambda k: np.where(gone, np.nan, d[k].values[0].astype(float))  # noqa: E731
        return claims.ProbabilityFields(d.wob.values, d.rpm.values, d["p_severe"].values[0], d["p_backward"].values[0],
                                        flag("sample_severe"), flag("sample_backward_whirl"), flag("sample_contact"))


def test_the_claims_read_the_same_arrays_through_the_kinds(gathered, tmp_path):
    """The package's source gives the claims the arrays a direct read of the netCDF gives (NaN where a run
    diverged)."""
    params = load_model()
    files = {"map_rayleigh": gathered, "pmap_adapted": _pmap(tmp_path / "pmap_adapted.nc", np.random.default_rng(5))}
    ours = results.ResultFiles(params, files)
    for got, want in ((ours.map_fields("rayleigh"), _direct_map_fields(gathered)),
                      (ours.pmap_fields("adapted"), _direct_pmap_fields(files["pmap_adapted"]))):
        assert type(got) is type(want)
        for name in type(want).__dataclass_fields__ if hasattr(type(want), "__dataclass_fields__") else want._fields:
            g, w = getattr(got, name), getattr(want, name)
            assert (g is None) == (w is None), name
            if w is not None:
                np.testing.assert_array_equal(g, w, err_msg=name)
                assert np.asarray(g).dtype == np.asarray(w).dtype, name
    assert np.isnan(ours.map_fields("rayleigh").severity_index[:, 1]).all()  # the diverged points
    assert ours.map_fields("polynomial") is None and ours.pmap_fields("rayleigh") is None


def test_the_report_summaries_of_the_maps(gathered, tmp_path):
    params = load_model()
    the_map = results.DynamicMap.read(gathered, params)
    from drillstring.indicators import map_statistics

    ds = xr.open_dataset(gathered, engine="h5netcdf")
    want = map_statistics(ds.wob.values, ds.rpm.values,
                          **{k: ds[k].values[0].astype(int) for k in ("severe", "backward_whirl", "contact", "diverged")})
    assert the_map.report_summary() == results.grid_maps.no_nan(want)
    pmap = results.ProbabilityMap.read(_pmap(tmp_path / "p.nc", np.random.default_rng(1)), params)
    summary = pmap.report_summary()
    assert summary["points"] == 4 and summary["samples"] == 4


# ---------------------------------------------------------------- the claims' sources

def _source_calls() -> set[str]:
    """Every attribute the claims' evaluator and quantities take from a source (``source.x``, ``src.x``)."""
    names = set()
    for module in ("claims.py", "claim_quantities.py"):
        for node in ast.walk(ast.parse((PACKAGE / module).read_text())):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in ("source", "src"):
                names.add(node.attr)
    return names


def test_the_protocol_names_everything_the_claims_read_from_a_source():
    members = {n for n in vars(results.ClaimsSource) if not n.startswith("_")} | set(results.ClaimsSource.__annotations__)
    assert _source_calls() == members, (sorted(_source_calls() - members), sorted(members - _source_calls()))


def test_every_source_implements_the_protocol():
    params = load_model()
    for source in (results.ResultFiles(params, {}), claims.CandidateRun(params, {"points": {}, "map_wob": [],
                                                                                  "map_rpm": []})):
        assert isinstance(source, results.ClaimsSource), type(source)
    assert not isinstance(object(), results.ClaimsSource)
    # deriving from the protocol, a source that lost a reader would answer None ("not computed") silently: the
    # result files' source defines every reader itself (the quantity is the protocol's, the same for every source)
    readers = {n for n in vars(claims.ClaimsSource) if not n.startswith("_") and callable(vars(claims.ClaimsSource)[n])}
    inherited = sorted(n for n in readers if getattr(results.ResultFiles, n) is getattr(claims.ClaimsSource, n))
    assert inherited == ["quantity"], inherited


def test_every_path_of_the_table_has_its_rule():
    assert set(results.RULES) == set(results.PATHS)


def test_a_source_deriving_from_the_protocol_answers_none_for_what_it_does_not_hold():
    """The stabilizer study's run defines only the ensembles and the Rayleigh map; the protocol's bodies answer
    the rest (None, no full runs), and a claim on a result it does not hold is "not computed"."""
    params = load_model()
    run = claims.CandidateRun(params, {"points": {}, "map_wob": [], "map_rpm": [], "ensembles": {}})
    assert {n for n in vars(claims.CandidateRun) if not n.startswith("_")} == {"members", "map_fields"}
    assert run.linear_model() is None and run.frf() is None and run.full_runs() == []
    assert run.pmap_fields("rayleigh") is None and run.map_fields("adapted") is None
    verdict = claims.evaluate(run, ids=["mac_mesh_4n"])["mac_mesh_4n"]
    assert verdict.verdict == "not computed", verdict


# ---------------------------------------------------------------- what the writers load

READERS = {"src/drillstring/results/grid_maps.py", "src/drillstring/results/sources.py",
           "src/drillstring/results/stamps.py"}


def test_the_simulation_writers_depend_on_the_files_module_not_on_the_readers():
    """The modules a simulation rule runs (drillstring.provenance.code_files, the rule's inputs) take the result
    files' module and the table from this package and not its readers: editing a reader reruns figures, not
    simulations.  A module importing a reader's name from the package (``from .results import ResultFiles``)
    depends on it.  The same is checked at run time: importing the map writer loads no reader."""
    import subprocess
    import sys

    from drillstring.provenance import code_files

    simulation = set(code_files("drillstring.maps", "drillstring.workflow"))
    assert {"src/drillstring/results/files.py", "src/drillstring/results/layout.py"} <= simulation
    assert not simulation & READERS, sorted(simulation & READERS)
    assert READERS <= set(code_files("drillstring.figures"))
    loaded = subprocess.run([sys.executable, "-c", "import sys, drillstring.maps, drillstring.workflow; print("
                             "sorted(m for m in sys.modules if m.startswith('drillstring.results')))"],
                            capture_output=True, text=True, check=True).stdout
    assert eval(loaded) == ["drillstring.results", "drillstring.results.files", "drillstring.results.layout",
                            "drillstring.results.records"]


def test_a_lazy_name_of_the_package_loads_its_module():
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", "import sys, drillstring.results as r; a = 'drillstring.results.sources'"
                          " in sys.modules; r.ResultFiles; print(a, 'drillstring.results.sources' in sys.modules)"],
                         capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "True"]
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        results.nothing  # noqa: B018
