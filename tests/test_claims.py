"""The claims registry and its evaluator: every rule passes a faithful result and fails a broken one."""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from drillstring import claims, load_model, results
from drillstring.claims import AGREES, DIFFERS, KIND_ONLY, NOT_COMPUTED, VOCABULARY
from drillstring.config import ConfigError, config_dir

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def params():
    return load_model()


def _member(**kw):
    base = {"severity_index": 0.02, "severe": False, "backward_whirl": False, "whirl_frequency_hz": 1.0,
            "contact": False, "contact_observation": False, "contact_share_observation": 0.0,
            "severity_before_contact": None, "first_contact_s": None, "steady_start_s": 80.0, "diverged": False}
    return dict(base, **kw)


FAITHFUL = {
    "c100_80": _member(),
    "c220_40": _member(severity_index=1.30, severe=True),
    "c160_105": _member(severity_index=0.60, backward_whirl=True, contact=True, contact_observation=True,
                        contact_share_observation=1.0, first_contact_s=10.0),
    "c220_60": _member(severity_index=0.3, backward_whirl=True, contact=True, severity_before_contact=1.2,
                       first_contact_s=30.0),
}


def faithful_run(size: int = 8) -> dict:
    """A candidate run in which every claim the study uses holds: ensembles at the cases and a 3 x 4 map."""
    wob, rpm = [60.0, 140.0, 220.0], [40.0, 70.0, 100.0, 130.0]
    point = {"severe": False, "backward_whirl": False, "contact": False, "diverged": False,
             "linear_max_radial_over_clearance": 0.5}
    pts = {f"{w:g}/{r:g}": dict(point) for w in wob for r in rpm}
    for key in ("140/40", "220/40", "220/70"):  # the onset W_ob rises with speed: 140 kN at 40 rpm, 220 at 70
        pts[key]["severe"] = True
    pts["60/100"].update(contact=True, backward_whirl=True, linear_max_radial_over_clearance=1.2)  # a resonance
    ens = {case: [copy.deepcopy(m) for _ in range(size)] for case, m in FAITHFUL.items()}
    return {"candidate": "x", "status": "ok", "points": pts, "ensembles": ens, "map_wob": wob, "map_rpm": rpm,
            "stiffness": 1e7}


def judge(run, params, cid):
    return claims.evaluate(claims.CandidateRun(params, run), ids=[cid], params=params)[cid]


USED = ["c100_80", "c220_40", "c160_105", "c220_60", "map_severe_zone", "map_resonance_lines"]


def test_the_vocabulary_is_fixed():
    assert VOCABULARY == ("agrees", "agrees in kind, differs in value", "differs", "not computed")
    assert tuple(claims.registry()["vocabulary"]) == VOCABULARY


def test_registry_refuses_another_vocabulary_and_unknown_quantities(tmp_path):
    doc = yaml.safe_load((config_dir() / "claims.yaml").read_text())
    bad = copy.deepcopy(doc)
    bad["vocabulary"] = ["agrees", "roughly", "differs", "not computed"]
    (tmp_path / "v.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ConfigError, match="vocabulary"):
        claims.registry(tmp_path / "v.yaml")
    bad = copy.deepcopy(doc)
    bad["claims"]["torsional_frequency_4n"]["value"]["quantity"] = "first_torsional_frequency"
    (tmp_path / "q.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ConfigError, match="quantity = 'first_torsional_frequency': unknown"):
        claims.registry(tmp_path / "q.yaml")
    bad = copy.deepcopy(doc)
    bad["claims"]["c220_40"]["value"]["abs"] = 0.1  # two tests in one part
    (tmp_path / "t.yaml").write_text(yaml.safe_dump(bad))
    with pytest.raises(ConfigError, match="exactly one test"):
        claims.registry(tmp_path / "t.yaml")


def test_the_study_scores_the_claims_marked_for_identification():
    from drillstring.identification import identification_claims

    assert identification_claims() == USED


def test_a_faithful_run_agrees_with_every_claim_of_the_study(params):
    v = claims.evaluate(claims.CandidateRun(params, faithful_run()), ids=USED, params=params)
    assert {c: x.verdict for c, x in v.items()} == {c: AGREES for c in USED}, {c: x.reason for c, x in v.items()}


@pytest.mark.parametrize("case, change, part", [
    ("c100_80", {"backward_whirl": True}, "forward whirl"),
    ("c100_80", {"contact_observation": True}, "no contact at the observation node"),
    ("c220_40", {"severe": False}, "severe"),
    ("c220_40", {"backward_whirl": True}, "forward whirl"),
    ("c160_105", {"backward_whirl": False}, "backward whirl"),
    ("c160_105", {"contact_share_observation": 0.85}, "permanent contact"),  # touching, but not permanently
    ("c160_105", {"severe": True}, "not severe"),
    ("c220_60", {"severity_before_contact": 0.7}, "severe before the first impact"),  # below the 0.8 threshold
    ("c220_60", {"first_contact_s": None}, "impact before the steady window"),
    ("c220_60", {"first_contact_s": 85.0}, "impact before the steady window"),  # the impact falls in the window
    ("c220_60", {"backward_whirl": False}, "backward whirl after the impact"),
])
def test_a_broken_kind_part_makes_the_claim_differ_and_is_named(params, case, change, part):
    run = faithful_run()
    for m in run["ensembles"][case]:
        m.update(change)
    v = judge(run, params, case)
    assert v.verdict == DIFFERS
    assert part in v.reason and v.parts[part] is False


def test_the_sequence_must_hold_within_one_run(params):
    """c220_60: stick-slip before the impact in some runs and backward whirl in others is no sequence."""
    run = faithful_run(size=8)
    for k, m in enumerate(run["ensembles"]["c220_60"]):
        if k < 3:
            m["backward_whirl"] = False  # 5 of 8 whirl backward
        elif k < 6:
            m["severity_before_contact"] = 0.5  # 5 of 8 severe before the impact
    v = judge(run, params, "c220_60")
    assert v.parts["backward whirl after the impact"] and v.parts["severe before the first impact"]
    assert v.verdict == DIFFERS and "the sequence in one run (25 % of the runs)" in v.reason


def test_diverged_and_unknown_runs_do_not_count_for_a_kind_part(params):
    run = faithful_run(size=8)
    for m in run["ensembles"]["c100_80"][:5]:  # five diverged runs read as forward whirl and not severe
        m.update(diverged=True, severity_index=float("nan"))
    for m in run["ensembles"]["c100_80"][5:]:
        m["backward_whirl"] = True
    assert judge(run, params, "c100_80").verdict == DIFFERS  # the three runs that count whirl backward
    run = faithful_run(size=8)
    for m in run["ensembles"]["c220_60"][:4]:  # no regime before the impact in half of the runs
        m["severity_before_contact"] = None
    v = judge(run, params, "c220_60")
    assert v.verdict == DIFFERS and v.parts["severe before the first impact"] is False
    for m in run["ensembles"]["c220_60"]:
        m["diverged"] = True
    assert judge(run, params, "c220_60").verdict == NOT_COMPUTED


def test_a_kind_part_holds_on_more_than_the_quorum_of_the_ensemble(params):
    run = faithful_run(size=8)
    for m in run["ensembles"]["c160_105"][:4]:  # 4 of 8: not more than half
        m["backward_whirl"] = False
    assert judge(run, params, "c160_105").verdict == DIFFERS
    run["ensembles"]["c160_105"][3]["backward_whirl"] = True  # 5 of 8
    assert judge(run, params, "c160_105").verdict == AGREES


def test_the_value_is_judged_on_the_ensemble_range(params):
    run = faithful_run(size=8)
    for k, m in enumerate(run["ensembles"]["c160_105"]):  # S from 0.05 to 0.085, as a contact case of ours
        m["severity_index"] = 0.05 + 0.005 * k
    v = judge(run, params, "c160_105")
    assert v.verdict == KIND_ONLY and "value outside" in v.reason
    assert v.ours["min"] == pytest.approx(0.05) and v.ours["max"] == pytest.approx(0.085)
    assert v.ours["median"] == pytest.approx(np.median(0.05 + 0.005 * np.arange(8)))
    run["ensembles"]["c160_105"][-1]["severity_index"] = 0.52  # the range now reaches 0.634 - 20 %
    assert judge(run, params, "c160_105").verdict == AGREES


def test_the_c220_40_value_tolerance_is_two_sided(params):
    for s, verdict in ((1.59, AGREES), (1.60, KIND_ONLY), (1.07, AGREES), (1.06, KIND_ONLY)):
        run = faithful_run(size=1)
        run["ensembles"]["c220_40"][0]["severity_index"] = s
        assert judge(run, params, "c220_40").verdict == verdict, s


def test_a_missing_ensemble_is_not_computed(params):
    run = faithful_run()
    del run["ensembles"]["c220_60"]
    v = judge(run, params, "c220_60")
    assert v.verdict == NOT_COMPUTED


def test_the_severe_zone_must_grow_with_wob_and_fall_with_speed(params):
    run = faithful_run()
    run["points"]["60/70"]["severe"] = True  # onset 140 kN at 40 rpm, then 60 kN at 70 rpm: it falls
    v = judge(run, params, "map_severe_zone")
    assert v.verdict == DIFFERS and "severe zone recedes with speed" in v.reason
    run = faithful_run()
    for key in ("220/100", "220/130"):  # severe at every speed from 220 kN (and from 140 at 40 rpm)
        run["points"][key]["severe"] = True
    run["points"]["140/40"]["severe"] = False
    assert judge(run, params, "map_severe_zone").verdict == DIFFERS  # a zone that does not shrink
    run = faithful_run()
    for p in run["points"].values():
        p["severe"] = False
    assert judge(run, params, "map_severe_zone").verdict == NOT_COMPUTED  # no trend without an onset


def test_contact_off_the_resonances_fails_the_resonance_lines(params):
    run = faithful_run()
    run["points"]["220/130"]["contact"] = True  # off resonance: 1 of 2 contact points on one
    v = judge(run, params, "map_resonance_lines")
    assert v.verdict == DIFFERS and "most contact points on a resonance" in v.reason
    run = faithful_run()
    for p in run["points"].values():  # contact everywhere: not a minority, and no likelier on a resonance
        p["contact"] = True
    v = judge(run, params, "map_resonance_lines")
    assert v.verdict == DIFFERS
    assert v.parts["contact at a minority of points"] is False
    assert v.parts["contact likelier on a resonance than off it"] is False
    for p in run["points"].values():  # no contact at all: no resonance lines either
        p["contact"] = False
    v = judge(run, params, "map_resonance_lines")
    assert v.verdict == DIFFERS and v.reason.startswith("fails: contact at some points")
    assert v.reason.endswith("no result for: most contact points on a resonance")  # no contact point to share


class FakeFiles(results.ResultFiles):
    """ResultFiles with in-memory contents for the readers of the claims."""

    def __init__(self, params, **contents):
        super().__init__(params, {})
        self._cache.update(contents)


def test_dispersion_bands_are_two_sided(params):
    def verdict(medians):
        summary = {f"{m}/0.3": {"median_max_error": x} for m, x in zip(("adapted", "polynomial", "rayleigh"), medians)}
        src = FakeFiles(params, dispersion=summary)
        return claims.evaluate(src, ids=["dispersion_error_0.3"], params=params)["dispersion_error_0.3"].verdict
    assert verdict([0.06, 0.07, 0.09]) == AGREES
    assert verdict([0.0, 0.07, 0.09]) == DIFFERS  # a median of 0 is not "5-10 %"
    assert verdict([0.06, 0.07, 0.11]) == DIFFERS  # every model must lie in the band


def test_the_mac_index_is_computed_from_the_mac(params):
    def first(mac):
        src = FakeFiles(params, modal_convergence={"meshes": ["3n"], "mac": {"3n": np.ones(200)},
                                                   "mac_subspace": {"3n": np.asarray(mac)}})
        v = claims.evaluate(src, ids=["mac_mesh_3n"], params=params)["mac_mesh_3n"]
        return v.ours, v.verdict
    mac = np.ones(200)
    mac[129:] = 0.5  # mode 130 is the first below the limit: within 15 % of 140
    assert first(mac) == (130, AGREES)
    mac[:] = 1.0
    mac[59] = 0.9
    assert first(mac) == (60, DIFFERS)
    assert first(np.ones(200)) == (201, DIFFERS)  # never diverges: past the last compared mode, beyond 161
    src = FakeFiles(params, modal_convergence={"meshes": ["4n"], "mac": {"4n": np.ones(200)},
                                               "mac_subspace": {"4n": np.ones(200)}})
    v = claims.evaluate(src, ids=["mac_mesh_4n"], params=params)["mac_mesh_4n"]
    assert v.verdict == NOT_COMPUTED  # "close to mode 200" accepts up to 230: 200 compared modes cannot tell
    # the rule reads the subspace MAC: a dip of the per-mode MAC alone (a degenerate pair) is no divergence
    per_mode = np.ones(200)
    per_mode[141:143] = 0.83
    src = FakeFiles(params, modal_convergence={"meshes": ["4n"], "mac": {"4n": per_mode}, "mac_subspace": {"4n": np.ones(200)}})
    assert claims.evaluate(src, ids=["mac_mesh_4n"], params=params)["mac_mesh_4n"].verdict == NOT_COMPUTED
    src = FakeFiles(params, modal_convergence={"meshes": ["4n"], "mac": {"4n": per_mode}})  # a file without it
    assert claims.evaluate(src, ids=["mac_mesh_4n"], params=params)["mac_mesh_4n"].verdict == NOT_COMPUTED


def test_bounds_named_after_parameters_follow_the_model(params):
    src = FakeFiles(params, reduced={"stability_limit_s": {"100": 0.02, "220": 0.015}})
    v = claims.evaluate(src, ids=["time_step_reduced"], params=params)["time_step_reduced"]
    assert v.ours == 0.015 and v.verdict == AGREES
    src = FakeFiles(params, reduced={"stability_limit_s": {"220": 0.5 * params.analysis["time_step_reduced"]}})
    assert claims.evaluate(src, ids=["time_step_reduced"], params=params)["time_step_reduced"].verdict == DIFFERS


def test_every_claim_names_figures_of_the_workflow_and_every_case_figure_has_its_claims():
    index = yaml.safe_load((ROOT / "notebooks" / "index.yaml").read_text())
    reg = claims.registry()
    for cid, c in reg["claims"].items():
        assert c["figures"], cid
        for fig in c["figures"]:
            assert fig in index, (cid, fig)
    named = {f for c in reg["claims"].values() for f in c["figures"]}
    for fig in ("fig_5_2_natural_frequencies", "fig_5_4_mac", "fig_5_8_bit_speed_cases", "fig_5_14_map_rayleigh",
                "fig_5_17_dispersion_error", "fig_4_1_damping_fits"):
        assert fig in named, fig


def test_no_claim_number_is_typed_outside_the_registry():
    """The text's values with a fraction (1.328, 0.634, ...) appear in no module and no notebook."""
    reg = claims.registry()
    numbers = {str(c["value"]["text"]) for c in reg["claims"].values()
               if "value" in c and isinstance(c["value"]["text"], float) and c["value"]["text"] % 1
               and len(str(c["value"]["text"])) >= 5}
    assert {"1.328", "0.634", "0.156"} <= numbers
    files = list((ROOT / "src" / "drillstring").glob("*.py")) + list((ROOT / "notebooks").glob("*.py")) \
        + [ROOT / "notebooks" / "index.yaml"]
    for f in files:
        text = f.read_text()
        for n in numbers:
            assert not re.search(rf"(?<![\d.]){re.escape(n)}(?!\d)", text), (f.name, n)


def test_report_claim_table_on_a_tiny_results_folder(tmp_path, params):
    from drillstring.results.files import write_npz
    from drillstring.report import claim_table, result_files

    (tmp_path / "linear_model.json").write_text(json.dumps({
        "torsional_hz": [0.150], "modes_below_threshold": {"y": 160},
        "damping": {"polynomial": {"max_abs_residual_used": 0.004}}}))
    members = {case: [dict(m) for _ in range(3)] for case, m in FAITHFUL.items()}
    members["c160_105"] = [dict(FAITHFUL["c160_105"], severity_index=s) for s in (0.05, 0.06, 0.07)]
    write_npz(tmp_path / "time_histories_reduced.npz", metadata={
        "ensemble": {"members": members}, "stability_limit_s": {"220": 0.05}}, dummy=np.zeros(1))
    table = claim_table(params, result_files(tmp_path))
    rows = {r["claim"]: r for r in table["rows"]}
    assert rows["torsional_frequency_4n"]["verdict"] == DIFFERS  # 0.150 is 3.8 % below 0.156
    assert rows["lateral_modes_below_threshold"]["verdict"] == AGREES
    assert rows["polynomial_interpolates"]["verdict"] == KIND_ONLY  # from Table 4.1 itself: 5 % off, not visible
    assert rows["c160_105"]["verdict"] == KIND_ONLY
    assert rows["c160_105"]["ours"] == ("S 0.06 (range 0.05-0.07, 3 runs); backward whirl in 100 % of the runs; "
                                        "observation node in contact 100 % of the steady window (median)")
    assert rows["c220_40"]["verdict"] == AGREES
    assert rows["map_severe_zone"]["verdict"] == NOT_COMPUTED
    assert rows["time_step_reduced"]["verdict"] == AGREES
    assert rows["mac_mesh_3n"]["verdict"] == NOT_COMPUTED
    c = table["counts"]
    independent = [r for r in rows.values() if r["class"] == "independent"]
    assert all(r["provenance"] == "dissertation" and r["used_for"] is None and r["discriminates"] for r in independent)
    assert c["independent"] == len(independent)
    # the one agreement, lateral_modes_below_threshold, holds by construction: not counted as independent
    assert rows["lateral_modes_below_threshold"]["class"] == "non-discriminating"
    assert c["independent_agree"] == sum(r["verdict"] == AGREES for r in independent) == 0
    assert c["by_class"]["non-discriminating"]["agrees"] == 1
    assert rows["time_step_reduced"]["provenance"] == "project"  # a consistency check, not counted
    assert c["used_for_identification"] == len(USED)
    assert sum(c["by_verdict"].values()) == len(rows)


def test_report_collect_states_the_tie_on_a_tiny_results_folder(tmp_path, params):
    """report.collect on a results folder with only a stabilizer study: the tie, the rule and the counts."""
    from drillstring import report
    from drillstring.identification import rank

    from drillstring.config import load_profile

    res = tmp_path / "results" / "quick"
    res.mkdir(parents=True)
    runs = [dict(faithful_run(), candidate=c, stiffness=k, positions=[2000.0]) for c, k in
            (("junctions-k8", 1e8), ("junctions-k7", 1e7))]
    ranked = rank(runs, params)
    (res / "identification.json").write_text(json.dumps({
        "ranking": [{"candidate": c, **s} for c, s in ranked["ranking"]], "runs": runs, "best": ranked["best"],
        "tied": ranked["tied"], "tie_break": ranked["tie_break"], "model_default": "junctions-k7"}))
    out = report.collect(params, load_profile("quick"), report.result_files(res))
    ident = out["identification"]
    assert ident["tied"] == ["junctions-k7", "junctions-k8"] and ident["best"] == "junctions-k7"
    assert ident["best_agrees"] == len(USED) and ident["not_agreeing_by_best"] == []
    assert any("2 candidates tie (junctions-k7, junctions-k8)" in n["ours"] for n in out["notes"])
    # no result file of the claims: every claim is "not computed" (but the two computed from the parameters
    # alone: the dropped points of Table 4.1 and the worked example of Eq. 4.25), none counted as agreeing
    from_parameters = {"polynomial_interpolates", "eq_4_25_example"}
    assert {r["verdict"] for r in out["rows"] if r["claim"] not in from_parameters} == {NOT_COMPUTED}
    assert out["counts"]["independent_agree"] == 0


# ------------------------------------------------------------------ the damping models compared
class Comparison:
    """A claims source with only what the comparison claims read: ensembles per law, dynamic maps, probability
    maps and FRF bands, each given by the test."""

    def __init__(self, params, ensembles=None, maps=None, pmaps=None, frf=None):
        self.params, self.ensembles, self.maps, self.pmaps, self._frf = params, ensembles or {}, maps or {}, \
            pmaps or {}, frf

    def members(self, key):
        return self.ensembles.get(key)

    def map_fields(self, damping):
        return self.maps.get(damping)

    def pmap_fields(self, damping):
        return self.pmaps.get(damping)

    def frf(self):
        return self._frf

    def quantity(self, name, claim):
        return claims.QUANTITIES[name](self, claim)


def ensembles_of(case, per_law: dict, size=4):
    """``per_law``: law -> record overrides; the ensemble keys of drillstring.ensembles.ensemble_key."""
    from drillstring.ensembles import ensemble_key

    return {ensemble_key(case, law): [_member(**kw) for _ in range(size)] for law, kw in per_law.items()}


C100 = {"rayleigh": dict(max_radial_over_clearance_observation=0.70, radial_low_frequency_share_settled=0.10),
        "adapted": dict(max_radial_over_clearance_observation=0.72, radial_low_frequency_share_settled=0.12),
        "polynomial": dict(max_radial_over_clearance_observation=0.60, radial_low_frequency_share_settled=0.40)}


def verdict_of(src, params, cid):
    return claims.evaluate(src, ids=[cid], params=params)[cid]


def test_a_comparison_across_laws_agrees_only_when_the_named_law_is_strictly_first(params):
    v = verdict_of(Comparison(params, ensembles_of("c100_80", C100)), params, "models_c100_80")
    assert v.verdict == AGREES, v.reason
    assert v.ours["model 3 has the lowest radial amplitude"] == {"rayleigh": 0.70, "adapted": 0.72, "polynomial": 0.60}
    tied = copy.deepcopy(C100)
    tied["polynomial"]["max_radial_over_clearance_observation"] = 0.70  # a tie is not "lowest"
    v = verdict_of(Comparison(params, ensembles_of("c100_80", tied)), params, "models_c100_80")
    assert v.verdict == DIFFERS and "model 3 has the lowest radial amplitude" in v.reason
    severe = copy.deepcopy(C100)
    severe["adapted"].update(severe=True)
    v = verdict_of(Comparison(params, ensembles_of("c100_80", severe)), params, "models_c100_80")
    assert v.verdict == DIFFERS and "every law converges to the top speed" in v.reason
    # a law without its ensemble: not computed
    partial = ensembles_of("c100_80", {k: C100[k] for k in ("rayleigh", "adapted")})
    assert verdict_of(Comparison(params, partial), params, "models_c100_80").verdict == NOT_COMPUTED
    # runs too short for the settled window (NaN share): not computed, whatever the steady window's share says
    short = {law: dict(m, radial_low_frequency_share_settled=float("nan"), radial_low_frequency_share=0.5)
             for law, m in C100.items()}
    assert verdict_of(Comparison(params, ensembles_of("c100_80", short)), params, "models_c100_80").verdict == NOT_COMPUTED


def test_the_c220_60_comparison_reads_spreads_and_the_order_of_the_extents(params):
    laws = {"rayleigh": dict(severity_index=0.5, mean_radial_over_clearance_observation=1.00, whirl_extent_hz=4.0,
                             whirl_extent_windowed_hz=4.0, max_radial_over_clearance_observation=1.01),
            "adapted": dict(severity_index=1.2, mean_radial_over_clearance_observation=1.02, whirl_extent_hz=7.0,
                            whirl_extent_windowed_hz=7.0, max_radial_over_clearance_observation=1.01),
            "polynomial": dict(severity_index=0.2, mean_radial_over_clearance_observation=0.99, whirl_extent_hz=2.2,
                               whirl_extent_windowed_hz=1.9, max_radial_over_clearance_observation=1.03)}
    src = Comparison(params, ensembles_of("c220_60", laws))
    v = verdict_of(src, params, "models_c220_60")
    assert v.verdict == AGREES, v.reason
    assert v.ours["torsional speeds differ strongly"] == pytest.approx((1.2 - 0.2) / np.mean([0.5, 1.2, 0.2]))
    assert v.ours["radial responses alike"] == pytest.approx(0.03 / np.mean([1.0, 1.02, 0.99]))
    for law, cid in (("rayleigh", "whirl_extent_model1"), ("adapted", "whirl_extent_model2"),
                     ("polynomial", "whirl_extent_model3")):
        assert verdict_of(src, params, cid).verdict == AGREES
    laws["adapted"]["whirl_extent_hz"] = 3.0  # narrower than model 1: the order fails
    laws["adapted"]["whirl_extent_windowed_hz"] = 3.0  # still within 7.5 Hz: the one-sided bound holds
    src = Comparison(params, ensembles_of("c220_60", laws))
    assert "whirl spectrum widens from model 3 to 1 to 2" in verdict_of(src, params, "models_c220_60").reason
    assert verdict_of(src, params, "whirl_extent_model2").verdict == AGREES
    laws["adapted"]["whirl_extent_windowed_hz"] = 7.6  # beyond the bound
    src = Comparison(params, ensembles_of("c220_60", laws))
    assert verdict_of(src, params, "whirl_extent_model2").verdict == DIFFERS


def _map(rpm_flags: dict, severity=None, linear=None):
    """A 2 x 7 map over 40..140 rpm (steps of ~17 rpm, two points per band); ``rpm_flags``: flag -> (2, 7) array."""
    wob, rpm = np.array([100.0, 200.0]), np.array([40.0, 60.0, 80.0, 100.0, 115.0, 130.0, 140.0])
    zero = np.zeros((2, 7), int)
    get = lambda k: np.asarray(rpm_flags.get(k, zero), int)  # noqa: E731
    S = np.full((2, 7), 0.05) if severity is None else np.asarray(severity, float)
    return claims.MapFields(wob, rpm, get("severe"), get("backward_whirl"), get("contact"),
                            None if linear is None else np.asarray(linear, float), S)


def test_map_comparisons_count_shares_per_speed_band(params):
    high = np.zeros((2, 7), int)
    high[:, 4:] = 1  # every point at 115-140 rpm
    some_high = np.zeros((2, 7), int)
    some_high[0, 4:] = 1
    maps = {"rayleigh": _map({"backward_whirl": some_high, "contact": some_high}),
            "adapted": _map({"backward_whirl": high, "contact": high})}
    v = verdict_of(Comparison(params, maps=maps), params, "map_model2_high_speed")
    assert v.verdict == AGREES, v.reason
    assert v.ours["more contact at 110-140 rpm"] == {"rayleigh": 0.5, "adapted": 1.0}
    maps["adapted"] = maps["rayleigh"]  # the same share: not more
    assert verdict_of(Comparison(params, maps=maps), params, "map_model2_high_speed").verdict == DIFFERS
    # model 3: ordering 3 < 1 < 2 and at most 3/4 of model 1
    one = np.zeros((2, 7), int)
    one[0, 6] = 1
    three = some_high
    four = high
    maps = {"polynomial": _map({"backward_whirl": np.zeros((2, 7), int)}), "rayleigh": _map({"backward_whirl": three}),
            "adapted": _map({"backward_whirl": four})}
    assert verdict_of(Comparison(params, maps=maps), params, "map_model3_backward").verdict == AGREES
    maps["polynomial"] = _map({"backward_whirl": three - one})  # 2 of model 1's 3 points: below three quarters
    v = verdict_of(Comparison(params, maps=maps), params, "map_model3_backward")
    assert v.ours["model 3 at most 3/4 of model 1"] == pytest.approx(2 / 3) and v.verdict == AGREES
    maps["polynomial"] = _map({"backward_whirl": three})
    v = verdict_of(Comparison(params, maps=maps), params, "map_model3_backward")
    assert v.verdict == DIFFERS and "model 3 at most 3/4 of model 1" in v.reason


def test_impact_induced_torsion_needs_contact_and_s_above_the_level(params):
    severe_low = np.zeros((2, 7), int)
    severe_low[1, :2] = 1  # 40 and 60 rpm at 200 kN
    contact = np.zeros((2, 7), int)
    contact[0, 3] = 1
    S = np.full((2, 7), 0.05)
    S[1, :2] = 1.5
    S[0, 3] = 0.5  # contact with S >= 0.4: impact-induced torsion in model 1
    maps = {"polynomial": _map({"severe": severe_low, "contact": contact}),
            "rayleigh": _map({"severe": severe_low, "contact": contact}, severity=S)}
    assert verdict_of(Comparison(params, maps=maps), params, "map_model3_low_speed").verdict == AGREES
    S3 = S.copy()
    maps["polynomial"] = _map({"severe": severe_low, "contact": contact}, severity=S3)  # as much as model 1
    v = verdict_of(Comparison(params, maps=maps), params, "map_model3_low_speed")
    assert v.verdict == DIFFERS and "fewer impact-induced torsion points than model 1" in v.reason
    severe_high = severe_low.copy()
    severe_high[0, 6] = 1  # a severe point at 140 rpm: 2 of 3 at low speed
    maps["polynomial"] = _map({"severe": severe_high})
    v = verdict_of(Comparison(params, maps=maps), params, "map_model3_low_speed")
    assert v.ours["severe points at 40-70 rpm"] == pytest.approx(2 / 3) and "severe points at 40-70 rpm" in v.reason


def _frf(gap_at=None, delta_gap=0.5, widths=None):
    """FRF bands of two laws on 0.05-3 Hz: prop bands +-1 %; the non-prop ones equal to them except a 20 % gap
    near ``gap_at`` Hz at ``delta_gap``; ``widths``: law -> (relative non-prop width below 1.8 Hz, at 2.6-3 Hz)."""
    f = np.linspace(0.05, 3.0, 300)
    bands = {}
    for law in ("rayleigh", "polynomial"):
        for d in (0.1, 0.3, 0.5):
            lo, hi = np.full(f.size, 0.99), np.full(f.size, 1.01)
            bands[f"{law}/{d:g}/prop"] = (lo, hi)
            n_lo, n_hi = lo.copy(), hi.copy()
            if gap_at is not None and d == delta_gap:
                near = np.abs(f - gap_at) < 0.1
                n_hi = np.where(near, 1.25, n_hi)
            if widths and law in widths and d == 0.5:
                start, end = widths[law]
                n_hi = np.where(f < 1.8, 0.99 * (1 + start), np.where(f >= 2.6, 0.99 * (1 + end), n_hi))
            bands[f"{law}/{d:g}/nonprop"] = (n_lo, n_hi)
    return {"frequency_hz": f, "models": ["rayleigh", "polynomial"], "bands": bands, "meta": {}}


def test_the_frf_gap_must_sit_near_2_hz_and_only_at_the_largest_dispersion(params):
    assert verdict_of(Comparison(params, frf=_frf(gap_at=2.0)), params, "frf_gap_near_2hz").verdict == AGREES
    v = verdict_of(Comparison(params, frf=_frf(gap_at=1.0)), params, "frf_gap_near_2hz")
    assert v.verdict == DIFFERS and "a visible gap near 2 Hz at delta 0.5" in v.reason
    assert "no visible gap elsewhere at delta 0.5" in v.reason
    v = verdict_of(Comparison(params, frf=_frf(gap_at=2.0, delta_gap=0.3)), params, "frf_gap_near_2hz")
    assert "no visible gap at delta 0.3" in v.reason
    assert verdict_of(Comparison(params), params, "frf_gap_near_2hz").verdict == NOT_COMPUTED


def test_model3_frf_band_widens_at_the_end_of_the_interval(params):
    ok = _frf(widths={"polynomial": (0.02, 0.15), "rayleigh": (0.02, 0.02)})
    v = verdict_of(Comparison(params, frf=ok), params, "frf_model3_end_of_interval")
    assert v.verdict == AGREES, v.reason
    assert v.ours["off-diagonal terms widen the band"] == pytest.approx(0.15 / (1.01 / 0.99 - 1), rel=1e-9)
    faint = _frf(widths={"polynomial": (0.02, 0.06), "rayleigh": (0.02, 0.02)})  # 1.5 x its prop band, not visible
    v = verdict_of(Comparison(params, frf=faint), params, "frf_model3_end_of_interval")
    assert v.verdict == DIFFERS and v.reason == "fails: visibly wide at the end"
    flat = _frf(widths={"polynomial": (0.10, 0.10), "rayleigh": (0.02, 0.02)})
    v = verdict_of(Comparison(params, frf=flat), params, "frf_model3_end_of_interval")
    assert v.verdict == DIFFERS and "wider at the end than below 1.8 Hz" in v.reason


def _pmap(p_severe, p_backward, severe, contact, backward=None):
    wob, rpm = np.array([100.0, 200.0]), np.array([40.0, 60.0, 80.0, 100.0, 115.0, 130.0, 140.0])
    sev = np.asarray(severe, float)
    return claims.ProbabilityFields(wob, rpm, np.asarray(p_severe, float), np.asarray(p_backward, float), sev,
                                    np.zeros_like(sev) if backward is None else np.asarray(backward, float),
                                    np.asarray(contact, float))


def test_probability_map_claims_read_resonances_from_the_same_laws_map(params):
    n = 10
    severe = np.zeros((2, 7, n))
    severe[1, :2] = 1  # always severe at 200 kN, 40-60 rpm
    severe[0, 3, :3] = 1  # 0.3 at 100 kN / 100 rpm, a resonance point
    contact = np.zeros((2, 7, n))
    contact[0, 3, :5] = 1
    p_sev = severe.mean(axis=-1)
    p_bw = np.zeros((2, 7))
    p_bw[0, 3] = 0.6
    linear = np.full((2, 7), 0.5)
    linear[0, 3] = 1.3
    src = Comparison(params, pmaps={"rayleigh": _pmap(p_sev, p_bw, severe, contact)},
                     maps={"rayleigh": _map({}, linear=linear)})
    v = verdict_of(src, params, "pmap_two_zones")
    assert v.verdict == AGREES, v.reason
    assert v.ours["few mixed points"] == pytest.approx(1 / 14)
    assert verdict_of(src, params, "pmap_severe_near_resonance").verdict == AGREES
    v = verdict_of(src, params, "pmap_backward_resonance")
    assert v.ours["backward whirl on the resonances"] == pytest.approx(0.6)
    # a grid that does not lie on the map's: the resonance parts are not computed
    src.maps["rayleigh"] = claims.MapFields(np.array([90.0, 210.0]), src.pmaps["rayleigh"].rpm, *(np.zeros((2, 7), int),) * 3,
                                            linear, None)
    assert verdict_of(src, params, "pmap_severe_near_resonance").verdict == NOT_COMPUTED


def test_impact_lowers_the_chance_of_severe_torsion_read_from_the_samples(params):
    n = 10
    severe = np.zeros((2, 7, n))
    contact = np.zeros((2, 7, n))
    severe[1, 0, 4:] = 1  # at 200 kN / 40 rpm the 6 runs without contact are severe, the 4 with contact not
    contact[1, 0, :4] = 1
    contact[0, 0, :2] = severe[0, 0, :2] = 1  # impact-driven severe torsion at low speed (100 kN / 40 rpm)
    pm = _pmap(severe.mean(-1), np.zeros((2, 7)), severe, contact)
    src = Comparison(params, pmaps={"rayleigh": pm})
    pooled = claims.QUANTITIES["pmap_severe_given_contact_minus_without"]  # the former rule's quantity
    assert pooled(src, {"model": "rayleigh", "wob_band": [180, 220]}) == pytest.approx(0.0 - 6 / 66)
    v = verdict_of(src, params, "pmap_impact_severe")  # the rule of 2026-12-24: point by point
    # 40-70 rpm: +1 at 100 kN / 40 rpm (2/2 severe in contact, 0/8 clear) and -1 at 200 kN / 40 rpm (0/4, 6/6)
    assert v.ours["contact raises P(severe) at low speed"] == pytest.approx(0.0)
    assert v.ours["impact lowers P(severe) at high W_ob"] == pytest.approx(-1.0)
    assert v.parts["it raises it more at low than at high speed"] is None  # no point at 110-140 rpm has both kinds
    assert v.verdict == DIFFERS and v.reason.startswith("fails: contact raises P(severe) at low speed")
