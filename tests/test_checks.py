"""The figure checks (drillstring.checks): the tolerance policy against the committed quick baselines.

Every test works on copies (``tmp_path`` or deep copies in memory); the committed
baselines are only read.
"""

from __future__ import annotations

import copy
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from drillstring import checks, load_model
from drillstring.checks import kinds
from drillstring.checks.policy import describe

BASELINES = Path(__file__).resolve().parent / "baselines" / "quick"
MAP = "fig_5_14_map_rayleigh"
NATURAL = "fig_5_2_natural_frequencies"
DAMPING_100_80 = "fig_5_11_damping_models_100kN_80rpm"
CHAOTIC_FIGURES = r"fig_5_(5|6|7|8|9|11|12|13)_.*|fig_d_[123]_.*|fig_5_1[456]_map_.*|fig_5_2[234]_.*" \
                  r"|fig_mc_convergence|identification"


@pytest.fixture(scope="module")
def baselines() -> dict[str, dict]:
    docs = {p.stem: json.loads(p.read_text()) for p in sorted(BASELINES.glob("*.json"))}
    assert len(docs) >= 30, "the quick baselines are committed"
    return docs


def data_of(baselines, name):
    return copy.deepcopy(baselines[name]["data"])


def roundoff_like(values, seed=0, shift=3):
    """What a platform change does to a chaotic series: 1 % noise on every sample and a shift of a few samples."""
    x = np.asarray(values, dtype=float)
    noise = np.random.default_rng(seed).standard_normal(x.size)
    return np.roll(x * (1.0 + 1e-2 * noise), shift).tolist()


def write_figures(baselines, folder: Path, names=None):
    """A figures folder as the workflow writes it, made from the baselines (data + a blank PNG of the size)."""
    folder.mkdir(parents=True, exist_ok=True)
    for name in names or baselines:
        doc = baselines[name]
        (folder / f"{name}.json").write_text(json.dumps({"metadata": {"figure": name}, **doc["data"]}))
        Image.new("RGB", tuple(doc["image_size"]), "white").save(folder / f"{name}.png")
    return folder


# ------------------------------------------------------------------------------------ (a) baselines
def scaled_tight_floats(name, data, factor):
    """``data`` with every float of the quantities the policy compares tightly multiplied by ``factor``
    (what round-off, or a real change, does to a linear result); keys are built as ``kinds.leaves`` does."""
    tight = {key for key, _ in kinds.leaves(data) if checks.policy_for(name, key).kind == "tight"}

    def scale(node, prefix, inside):
        if isinstance(node, dict):
            return {k: scale(v, f"{prefix}.{k}" if prefix else str(k), inside) for k, v in node.items()}
        if isinstance(node, list):
            whole = inside or prefix in tight  # a list of numbers (or of rows) is one quantity
            return [scale(v, f"{prefix}[{i}]", whole) for i, v in enumerate(node)]
        return node * factor if isinstance(node, float) and (inside or prefix in tight) else node

    return scale(data, "", False)


def test_every_baseline_passes_a_roundoff_change_and_fails_a_large_one(baselines):
    changed = 0
    for name, doc in baselines.items():
        data = data_of(baselines, name)
        assert checks.compare(name, scaled_tight_floats(name, data, 1.0 + 1e-12), doc) == [], name
        large = scaled_tight_floats(name, data, 1.5)
        if large != data:  # the figure has a nonzero tight float
            assert checks.compare(name, large, doc) != [], name
            changed += 1
    assert changed >= 30, changed  # all but the chaotic identification study and the torque budget


def test_check_passes_on_a_figures_folder_made_from_the_baselines(baselines, tmp_path):
    figures = write_figures(baselines, tmp_path / "figures")
    assert checks.check("quick", figures, BASELINES) == []
    assert checks.main(["--profile", "quick", "--figures-dir", str(figures), "--baselines-dir", str(BASELINES)]) == 0


def test_image_size_is_still_checked(baselines, tmp_path):
    figures = write_figures(baselines, tmp_path / "figures", [NATURAL])
    only = tmp_path / "baselines"
    only.mkdir()
    shutil.copy(BASELINES / f"{NATURAL}.json", only)
    Image.new("RGB", (10, 10)).save(figures / f"{NATURAL}.png")
    problems = checks.check("quick", figures, only)
    assert len(problems) == 1 and problems[0].startswith(f"{NATURAL}: image size [10, 10] px")


@pytest.mark.parametrize("damage", ["not a png", "truncated"])
def test_a_png_that_does_not_open_is_one_problem(baselines, tmp_path, damage):
    figures = write_figures(baselines, tmp_path / "figures", [NATURAL])
    only = tmp_path / "baselines"
    only.mkdir()
    shutil.copy(BASELINES / f"{NATURAL}.json", only)
    png = figures / f"{NATURAL}.png"
    Image.new("RGB", (300, 200), (200, 30, 30)).save(png)
    png.write_bytes(b"this is no image" if damage == "not a png" else png.read_bytes()[:60])
    problems = checks.check("quick", figures, only)
    assert len(problems) == 1 and problems[0].startswith(f"{NATURAL}: image {png} does not open"), problems


# ------------------------------------------------------------------------------------ (b) round-off vs tight
@pytest.mark.parametrize("key", ["radial_mm/rayleigh", "bit_speed_rad_s/adapted"])
def test_roundoff_like_change_of_a_chaotic_series_passes(baselines, key):
    assert checks.policy_for(DAMPING_100_80, key).kind == "series_statistics"
    data = data_of(baselines, DAMPING_100_80)
    data[key] = roundoff_like(data[key])
    assert np.max(np.abs(np.subtract(data[key], baselines[DAMPING_100_80]["data"][key]))) > 1.0  # samples moved
    assert checks.compare(DAMPING_100_80, data, baselines[DAMPING_100_80]) == []


def test_the_same_change_fails_a_tight_quantity(baselines):
    key = "lateral_hz/n"
    assert checks.policy_for(NATURAL, key).kind == "tight"
    data = data_of(baselines, NATURAL)
    data[key] = roundoff_like(data[key], shift=0)
    problems = checks.compare(NATURAL, data, baselines[NATURAL])
    assert len(problems) == 1
    assert problems[0].startswith(f"{NATURAL}: {key!r} moved at index") and "rtol=1e-06" in problems[0]


def test_a_changed_amplitude_of_a_chaotic_series_fails(baselines):
    key = "radial_mm/rayleigh"
    data = data_of(baselines, DAMPING_100_80)
    data[key] = (1.5 * np.asarray(data[key])).tolist()
    problems = checks.compare(DAMPING_100_80, data, baselines[DAMPING_100_80])
    assert problems and all(p.startswith(f"{DAMPING_100_80}: {key!r}") for p in problems)
    assert any("standard deviation" in p and "series_statistics" in p for p in problems)


def test_roundoff_sized_moves_of_nonlinear_indicators_pass(baselines):
    """~10 % on S, a one-bin move of the whirl peak and 10 % on amplitudes are within the policy."""
    name = "fig_5_13_damping_models_220kN_60rpm"
    data = data_of(baselines, name)
    s = data["summary"]["rayleigh"]
    s["severity_index"] *= 1.1
    s["whirl_frequency_hz"] += 0.2494
    s["steady_radial_mean_mm"] *= 0.9
    s["spectrum_peak_mm"] *= 1.1
    assert checks.compare(name, data, baselines[name]) == []


# ------------------------------------------------------------------------------------ (c) physics changes fail
def test_natural_frequencies_one_percent_higher_fail(baselines):
    data = data_of(baselines, NATURAL)
    for key in [k for k in data if k.startswith(("torsional_hz/", "lateral_hz/"))]:
        data[key] = (1.01 * np.asarray(data[key])).tolist()
    problems = checks.compare(NATURAL, data, baselines[NATURAL])
    assert len(problems) == 6
    assert all(p.startswith(f"{NATURAL}: ") for p in problems)


def test_thirty_percent_of_severe_cells_flipped_fail(baselines):
    data = data_of(baselines, MAP)
    severe = np.asarray(data["severe"], dtype=bool)
    flat = severe.ravel()
    flip = np.arange(int(np.ceil(0.3 * flat.size)))
    flat[flip] = ~flat[flip]
    data["severe"] = severe.tolist()
    problems = checks.compare(MAP, data, baselines[MAP])
    assert len(problems) == 1
    assert problems[0].startswith(f"{MAP}: 'severe' {flip.size} of {flat.size} cells changed class")
    assert "class_grid" in problems[0]


def synthetic_map(n=10, severity=0.3):
    s = np.full((n, n), severity)
    return {"severity_threshold": 0.8, "severity_index": s.tolist(), "severe": (s > 0.8).tolist()}


def test_class_grid_allows_ten_percent_of_cells_and_the_threshold_band():
    base = {"data": synthetic_map()}
    few = synthetic_map()
    sev = np.asarray(few["severe"])
    sev.ravel()[:10] = True  # 10 of 100 cells
    few["severe"] = sev.tolist()
    assert checks.compare(MAP, few, base) == []
    many = synthetic_map()
    sev = np.asarray(many["severe"])
    sev.ravel()[:30] = True
    many["severe"] = sev.tolist()
    assert any("'severe' 30 of 100 cells changed class" in p for p in checks.compare(MAP, many, base))
    # cells next to the threshold (S within 0.15 of 0.8) may flip, however many
    near = {"data": synthetic_map(severity=0.75)}
    flipped = synthetic_map(severity=0.75)
    flipped["severe"] = np.ones((10, 10), dtype=bool).tolist()
    assert checks.compare(MAP, flipped, near) == []


def test_severity_class_and_whirl_direction_changes_fail(baselines):
    name = "fig_5_9_whirl_cases"
    data = data_of(baselines, name)
    data["summary"]["c100_80"]["whirl_frequency_hz"] *= -1  # forward -> backward
    problems = checks.compare(name, data, baselines[name])
    assert problems == [p for p in problems if p.startswith(f"{name}: 'summary.c100_80.whirl_frequency_hz'")]
    assert problems and "whirl_frequency" in problems[0]
    name = "fig_5_13_damping_models_220kN_60rpm"
    data = data_of(baselines, name)
    data["summary"]["rayleigh"]["severity_index"] = 0.7
    data["summary"]["rayleigh"]["severe"] = False
    problems = checks.compare(name, data, baselines[name])
    assert {re.match(r"\S+: '([^']+)'", p).group(1) for p in problems} == {"summary.rayleigh.severity_index",
                                                                           "summary.rayleigh.severe"}
    assert all(p.startswith(f"{name}: ") for p in problems)


def test_a_run_that_starts_touching_the_wall_fails(baselines):
    name = "fig_5_13_damping_models_220kN_60rpm"
    data = data_of(baselines, name)
    data["summary"]["rayleigh"]["contact_any_node"] = True
    data["summary"]["rayleigh"]["first_contact_any_node_s"] = 12.0
    problems = checks.compare(name, data, baselines[name])
    assert len(problems) == 2 and all(p.startswith(f"{name}: 'summary.rayleigh.") for p in problems)


def test_probability_map_keeps_its_classes(baselines):
    name = "fig_5_22_probability_rayleigh"
    data = data_of(baselines, name)
    p = np.asarray(data["p_severe"])
    p[0, 0] = 0.25  # one run of four becomes severe: never -> mixed
    data["p_severe"] = p.tolist()
    problems = checks.compare(name, data, baselines[name])
    assert problems and all(x.startswith(f"{name}: 'p_severe'") for x in problems)


# ------------------------------------------------------------------------------------ (d) the policy itself
def test_each_quantity_has_exactly_one_rule(baselines):
    used = set()
    for name, doc in baselines.items():
        for key, _ in checks.leaves(doc["data"]):
            matching = [i for i, rule in enumerate(checks.POLICY) if rule.match(name, key)]
            assert len(matching) == 1, (name, key, [checks.POLICY[i] for i in matching])
            used.update(matching)
    assert used == set(range(len(checks.POLICY))), "a rule that no quick quantity uses"
    for rule in checks.POLICY:
        assert rule.kind in checks.KINDS and rule.reason


def test_no_nonlinear_quantity_gets_a_tight_rule_by_accident(baselines):
    for name, doc in baselines.items():
        if not re.fullmatch(CHAOTIC_FIGURES, name):
            continue
        for key, value in checks.leaves(doc["data"]):
            rule = checks.policy_for(name, key)  # raises for a quantity no rule matches
            if re.match(r"(radial_mm|bit_speed_rad_s|spectrum_mm)/", key):
                assert rule.kind == "series_statistics", (name, key)
            if rule.kind in ("tight", "exact"):  # only settings, grids, linear quantities and names
                assert re.search(r"(wob_kN|rpm|duration_s|clearance_m|radius_m|fraction|threshold|_s$|_hz|hz/|"
                                 r"omega_rad_s|dissertation|damping|points|samples|dispersion|rolling|lateral|case|"
                                 r"reference_relative_change|candidates|claims|model_default)", key), (name, key)


@pytest.mark.parametrize("name, key, kind", [
    ("fig_5_2_natural_frequencies", "lateral_hz/n", "tight"),
    ("fig_5_4_mac", "mac/n", "tight"),
    ("fig_4_1_damping_fits", "coefficients.rayleigh.b1*", "tight"),
    ("fig_5_19_frf_rayleigh", "prop/0.1/min_m", "tight"),
    ("fig_5_18_dispersion_ratios", "xi_rnd_percent/rayleigh/0.1", "tight"),
    ("fig_5_17_dispersion_error", "identity_error.rayleigh/0.1", "negligible"),
    ("fig_3_4_bit_torque", "bit_torque_N_m", "tight"),
    ("fig_a_2_axial_force", "axial_force_N", "tight"),
    ("fig_5_1_eccentricity", "e_z_m", "tight"),
    ("fig_5_11_damping_models_100kN_80rpm", "radial_mm/rayleigh", "series_statistics"),
    ("fig_5_11_damping_models_100kN_80rpm", "t_s", "tight"),
    ("fig_5_8_bit_speed_cases", "bit_speed_rad_s/c220_40", "series_statistics"),
    ("fig_5_9_whirl_cases", "spectrum_mm/c160_105", "series_statistics"),
    ("fig_5_9_whirl_cases", "spectrum_hz/c160_105", "tight"),
    ("fig_5_13_damping_models_220kN_60rpm", "spectrum_mm/rayleigh", "series_statistics"),
    ("fig_5_5_complete_vs_simplified_220kN_40rpm", "bit_speed_rad_s/complete", "series_statistics"),
    ("fig_5_5_complete_vs_simplified_220kN_40rpm", "max_radial_difference_mm", "negligible"),
    ("fig_d_1_full_vs_reduced_100kN_80rpm", "radial_mm/reduced", "series_statistics"),
    ("fig_d_1_full_vs_reduced_100kN_80rpm", "comparisons.reduced_vs_complete.max_radial_difference_mm", "indicator"),
    ("fig_5_13_damping_models_220kN_60rpm", "summary.rayleigh.severity_index", "severity"),
    ("fig_5_13_damping_models_220kN_60rpm", "summary.rayleigh.severe", "class"),
    ("fig_5_13_damping_models_220kN_60rpm", "summary.rayleigh.max_radial_over_clearance_any_node", "indicator"),
    ("fig_5_9_whirl_cases", "summary.c100_80.whirl_frequency_hz", "whirl_frequency"),
    ("fig_5_9_whirl_cases", "summary.c160_105.contact_any_node", "class"),
    ("fig_5_8_bit_speed_cases", "summary.c220_40.severity_index", "severity"),
    ("fig_5_14_map_rayleigh", "severity_index", "map_statistics"),
    ("fig_5_14_map_rayleigh", "severe", "class_grid"),
    ("fig_5_14_map_rayleigh", "backward_whirl", "class_grid"),
    ("fig_5_14_map_rayleigh", "summary.severe_fraction", "fraction"),
    ("fig_5_22_probability_rayleigh", "p_severe", "map_statistics"),
    ("fig_5_22_probability_rayleigh", "summary.severe.always", "count"),
    ("fig_mc_convergence", "220kN_40rpm/rayleigh/run_rms_mm", "map_statistics"),
    ("fig_mc_convergence", "220kN_40rpm/rayleigh/summary.p_severe", "fraction"),
    ("identification", "verdict_matrix", "class"),
    ("identification", "tied[0]", "class"),
    ("identification", "severity_220kN_40rpm_min_median_max", "severity"),
])
def test_named_quantities_get_the_expected_kind(name, key, kind):
    assert checks.policy_for(name, key).kind == kind


def test_the_baselines_need_no_change(baselines, tmp_path):
    """The policy is in the code: rewriting the baselines from unchanged figures leaves every file as it is."""
    figures = write_figures(baselines, tmp_path / "figures")
    copy_dir = tmp_path / "baselines"
    shutil.copytree(BASELINES, copy_dir)
    written = checks.update_baselines("quick", figures, copy_dir)
    assert len(written) == len(baselines)
    assert {status for _, status in written} == {"unchanged"}


# ------------------------------------------------------------------------------------ (e) --update
def test_update_with_no_figure_data_exits_2(tmp_path, capsys):
    empty = tmp_path / "figures"
    empty.mkdir()
    out = tmp_path / "baselines"
    assert checks.main(["--profile", "quick", "--update", "--figures-dir", str(empty),
                        "--baselines-dir", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert "nothing to update" in err and "\n" not in err
    assert not out.exists()
    assert checks.main(["--profile", "quick", "--update", "--figures-dir", str(tmp_path / "absent"),
                        "--baselines-dir", str(out)]) == 2


def test_update_reports_changed_and_unchanged(baselines, tmp_path, capsys):
    names = [NATURAL, MAP]
    figures = write_figures(baselines, tmp_path / "figures", names)
    data = json.loads((figures / f"{NATURAL}.json").read_text())
    data["threshold_hz"] = 6.0
    (figures / f"{NATURAL}.json").write_text(json.dumps(data))
    out = tmp_path / "baselines"
    out.mkdir()
    for n in names:
        shutil.copy(BASELINES / f"{n}.json", out)
    assert checks.main(["--profile", "quick", "--update", "--figures-dir", str(figures), "--baselines-dir", str(out)]) == 0
    text = capsys.readouterr().out
    assert f"{NATURAL}.json: changed" in text and f"{MAP}.json: unchanged" in text
    assert "1 changed, 0 new, 1 unchanged" in text
    assert json.loads((out / f"{NATURAL}.json").read_text())["data"]["threshold_hz"] == 6.0
    assert json.loads((BASELINES / f"{NATURAL}.json").read_text())["data"]["threshold_hz"] == 5.0


# ------------------------------------------------------------------------------------ (f) unmatched keys, --explain
def test_a_renamed_quantity_matches_no_rule_and_is_an_error(baselines):
    name = "fig_5_13_damping_models_220kN_60rpm"
    data, base = data_of(baselines, name), copy.deepcopy(baselines[name])
    for doc in (data, base["data"]):  # renamed in the figure and in its regenerated baseline
        doc["summary"]["rayleigh"]["severity_idx"] = doc["summary"]["rayleigh"].pop("severity_index")
    with pytest.raises(checks.UnmatchedQuantity) as info:
        checks.compare(name, data, base)
    msg = str(info.value)
    assert msg.startswith(f"{name}: quantity 'summary.rayleigh.severity_idx' of the figure data {name}.json "
                          "matches no rule")
    assert "--explain" in msg and "add Rule(" in msg and "drillstring/checks/policy.py" in msg
    with pytest.raises(checks.UnmatchedQuantity, match="no rule names this figure"):
        checks.policy_for("fig_9_9_new_figure", "anything")


def test_the_command_line_reports_an_unmatched_quantity_in_one_line(baselines, tmp_path, capsys):
    figures = write_figures(baselines, tmp_path / "figures", [NATURAL])
    only = tmp_path / "baselines"
    only.mkdir()
    doc = copy.deepcopy(baselines[NATURAL])
    new_name = "fig_5_2_natural_frequencies_renamed"
    (only / f"{new_name}.json").write_text(json.dumps({**doc, "figure": new_name}))
    for suffix in (".json", ".png"):
        (figures / f"{NATURAL}{suffix}").rename(figures / f"{new_name}{suffix}")
    assert checks.main(["--profile", "quick", "--figures-dir", str(figures), "--baselines-dir", str(only)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"{new_name}: quantity" in err and "matches no rule" in err


def test_explain_prints_every_rule_and_every_kind(capsys):
    assert checks.main(["--profile", "quick", "--explain", "--baselines-dir", str(BASELINES)]) == 0
    out = capsys.readouterr().out
    for i, rule in enumerate(checks.POLICY, 1):
        assert f"  {i}\t" in out and f"\t{rule.keys}\t{describe(rule)}\t{rule.reason}\n" in out, rule
    for kind in checks.KINDS:
        assert f"  {kind}: " in out
    assert f"{NATURAL}\tlateral_hz/n\ttight\t" in out  # and the rule of every quantity of the baselines


def test_the_severity_threshold_comes_from_the_figure_else_the_model_file(baselines):
    assert kinds.model_severity_threshold() == load_model().analysis["severity_threshold"]
    base = {"data": {"severity_case": 0.55}}
    assert checks.compare("identification", {"severity_case": 0.45}, base) == []  # both below the model's
    base["data"]["severity_threshold"] = 0.5
    problems = checks.compare("identification", {"severity_case": 0.45, "severity_threshold": 0.5}, base)
    assert len(problems) == 1 and "crosses the severity threshold 0.5" in problems[0]


def test_the_root_is_found_when_asked(tmp_path, monkeypatch):
    installed = tmp_path / "site-packages" / "drillstring" / "checks" / "__init__.py"
    monkeypatch.setattr(checks, "__file__", str(installed))
    (tmp_path / "tests" / "baselines").mkdir(parents=True)
    monkeypatch.chdir(tmp_path)
    assert checks.root() == tmp_path
