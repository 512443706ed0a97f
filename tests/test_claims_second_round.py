"""The claims of the second round: each new rule holds on a faithful synthetic result and fails on a broken one.

The synthetic results have a known answer: a sine of known period and lag, a resonance line of known
slope, samples of one point with and without contact, the worked example of Eq. 4.25 recomputed by hand.
"""

from __future__ import annotations

import copy
import dataclasses

import numpy as np
import pytest
import yaml

from drillstring import claims, load_model, results
from drillstring.claim_quantities import (EQ_4_23_G, EQ_4_25_PRINTED, MapFields, ProbabilityFields, parting_time,
                                          phase_lag_cycles, stick_slip_period)
from drillstring.claims import AGREES, DIFFERS, KIND_ONLY, NOT_COMPUTED, RunSignals
from drillstring.config import ConfigError, config_dir


@pytest.fixture(scope="module")
def params():
    return load_model()


class FakeFiles(results.ResultFiles):
    """ResultFiles with in-memory contents and runs."""

    def __init__(self, params, runs=None, **contents):
        super().__init__(params, {})
        self._cache.update(contents)
        self.runs = runs or {}

    def full_run(self, case, model):
        return self.runs.get(("full", case, model))

    def reduced_run(self, case, damping):
        return self.runs.get(("reduced", case, damping))


def verdict(src, cid, params):
    return claims.evaluate(src, ids=[cid], params=params)[cid]


# ------------------------------------------------------------------ the registry's new keys
def test_the_registry_holds_the_second_round(params):
    reg = claims.registry()
    assert len(reg["claims"]) >= 55
    sections = {c["section"] for c in reg["claims"].values()}
    assert "Sec. 5.2" in sections and "App. D" in sections
    for cid, c in reg["claims"].items():
        assert isinstance(c["discriminates"]["value"], bool) and c["discriminates"]["reason"].strip(), cid
    assert reg["changes"] and all(ch["claim"] in reg["claims"] for ch in reg["changes"])


def _write(tmp_path, doc, name="r.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc))
    return path


def test_a_claim_without_discriminates_or_a_change_of_no_claim_is_refused(tmp_path):
    doc = yaml.safe_load((config_dir() / "claims.yaml").read_text())
    bad = copy.deepcopy(doc)
    del bad["claims"]["c220_40"]["discriminates"]
    with pytest.raises(ConfigError, match="claim 'c220_40': discriminates = None"):
        claims.registry(_write(tmp_path, bad))
    bad = copy.deepcopy(doc)
    bad["claims"]["c220_40"]["discriminates"] = {"value": "yes", "reason": "x"}
    with pytest.raises(ConfigError, match="discriminates"):
        claims.registry(_write(tmp_path, bad))
    bad = copy.deepcopy(doc)
    bad["changes"][0]["claim"] = "no_such_claim"
    with pytest.raises(ConfigError, match=r"changes\[0\]: claim = 'no_such_claim'"):
        claims.registry(_write(tmp_path, bad))
    bad = copy.deepcopy(doc)
    bad["changes"][0]["date"] = "yesterday"
    with pytest.raises(ConfigError, match="date = 'yesterday'"):
        claims.registry(_write(tmp_path, bad))


def test_one_definition_of_visible_reaches_every_claim_that_uses_it(tmp_path):
    doc = yaml.safe_load((config_dir() / "claims.yaml").read_text())
    reg = claims.registry()
    gap = [p for p in reg["claims"]["frf_gap_near_2hz"]["kind"] if p["part"] == "a visible gap near 2 Hz at delta 0.5"][0]
    wide = [p for p in reg["claims"]["frf_model3_end_of_interval"]["kind"] if p["part"] == "visibly wide at the end"][0]
    assert gap["above"] == wide["above"] == doc["definitions"]["visible"]
    changed = copy.deepcopy(doc)
    changed["definitions"]["visible"] = 0.2
    reg2 = claims.registry(_write(tmp_path, changed))
    assert [p for p in reg2["claims"]["frf_gap_near_2hz"]["kind"] if "above" in p][0]["above"] == 0.2
    del changed["definitions"]["visible"]
    with pytest.raises(ConfigError, match="no such definition"):
        claims.registry(_write(tmp_path, changed, "s.yaml"))


def test_the_classes_and_the_headline_counts(params):
    reg = claims.registry()
    classes = {cid: claims.claim_class(c) for cid, c in reg["claims"].items()}
    assert classes["time_step_full"] == "project"
    assert classes["c220_40"] == "identification"
    assert classes["dispersion_error_0.3"] == "non-discriminating"
    assert classes["lateral_modes_below_threshold"] == "non-discriminating"
    assert classes["complete_simplified_c220_40"] == "independent"
    from drillstring.report import claim_table

    table = claim_table(params, {})
    by_class = table["counts"]["by_class"]
    assert sum(v["claims"] for v in by_class.values()) == len(reg["claims"])
    assert by_class["independent"]["claims"] == table["counts"]["independent"]
    # nothing given: every claim that reads results is not computed, whatever its class
    assert by_class["independent"]["agrees"] <= 4  # only the claims computed from the parameters alone


def test_the_old_rule_is_judged_beside_the_new_one(params):
    src = FakeFiles(params, linear_model={"damping": {"polynomial": {"max_abs_residual_used": 3e-12}}})
    old = claims.evaluate_old_rules(src, params=params)
    assert old["polynomial_interpolates"].verdict == AGREES  # the former rule: the kept points are exact
    new = verdict(src, "polynomial_interpolates", params)
    assert new.verdict == KIND_ONLY  # the dropped points miss Table 4.1's rounding, but not visibly
    from drillstring.report import claim_table

    rows = {r["claim"]: r for r in claim_table(params, {})["rule_changes"]}
    assert {"polynomial_interpolates", "pmap_impact_severe", "whirl_extent_model1"} <= set(rows)
    assert all(r["verdict_new_rule"] in claims.VOCABULARY for r in rows.values())


# ------------------------------------------------------------------ Sec. 4.1 and Eq. 4.25
def _with_reference(params, xi_percent):
    damping = dict(params.damping, reference_damping_ratio=list(xi_percent))
    return dataclasses.replace(params, damping=damping)


def test_the_dropped_points_are_judged_against_table_4_1(params):
    from drillstring.damping import fit_damping, reference_points

    wstar, xi = reference_points(params)
    fit = fit_damping(params, "polynomial")
    exact = 100 * xi.copy()
    dropped = np.setdiff1d(np.arange(wstar.size), fit.used_points)
    exact[dropped] = 100 * fit.ratio(wstar[dropped])  # a table whose dropped points lie on the interpolant
    assert verdict(FakeFiles(_with_reference(params, exact)), "polynomial_interpolates", params).verdict == AGREES
    off = exact.copy()
    off[dropped] *= 1.05  # 5 %: outside the rounding, not visible
    assert verdict(FakeFiles(_with_reference(params, off)), "polynomial_interpolates", params).verdict == KIND_ONLY
    off[dropped] *= 1.2 / 1.05  # 20 %: a visible discrepancy
    assert verdict(FakeFiles(_with_reference(params, off)), "polynomial_interpolates", params).verdict == DIFFERS


def test_model_2_against_model_1_from_laws_of_known_shape(params):
    """A table drawn from model 2's own law: model 2 fits it exactly, and Rayleigh (linear growth) must lie
    above it at high w* and (by the 1/w* term's weight) the gap's sign is set by the laws, not the data."""
    from drillstring.claim_quantities import damping_ratio_relative_gap

    wstar = np.asarray(params.damping["reference_frequency"], float) / params.damping["reference_frequency"][0]
    xi = 0.5 * (0.004 / wstar + 0.002 * np.sqrt(wstar))
    p = _with_reference(params, 100 * xi)
    src = FakeFiles(p, linear_model={"omega_1_rad_s": 0.29})
    gap_high = damping_ratio_relative_gap(src, {"first": "adapted", "second": "rayleigh", "wstar": [60.0, 100.0],
                                                "reduce": "max"})
    assert gap_high < 0  # sqrt growth stays below linear growth far out
    from drillstring.damping import fit_damping

    w = np.geomspace(60.0, 100.0, 200)
    a, b = fit_damping(p, "adapted").ratio(w), fit_damping(p, "rayleigh").ratio(w)
    assert np.isclose(gap_high, np.max((a - b) / b))


def test_the_worked_example_of_eq_4_25(params):
    # by hand: C_ij / sqrt(c_i c_j) = 2 G_ij with c_i = xi_i w_i, since L = diag(sqrt(2 c_i))
    by_hand = 2 * EQ_4_23_G
    assert np.isclose(np.max(np.abs(by_hand - EQ_4_25_PRINTED)), 0.1816)  # the (1, 3) sign and 2 x 1.0983
    v = verdict(FakeFiles(params), "eq_4_25_example", params)
    assert v.verdict == KIND_ONLY and np.isclose(v.ours, 0.1816)


# ------------------------------------------------------------------ two runs compared (Sec. 5.2, App. D)
def _run(t, radial, speed, regime):
    base = {"severe": False, "backward_whirl": False, "contact": False, "severity_index": 0.05,
            "mean_radial_over_clearance_observation": 0.5, "severity_before_contact": None}
    return RunSignals(t, radial, speed, np.where(radial > 1.0, 1.5, 0.5), dict(base, **regime), {})


def test_parting_time_and_phase_lag_on_signals_of_known_answer():
    t = np.arange(0.0, 100.0, 0.01)
    omega = 2 * np.pi * 40 / 60
    period = 7.0
    a = omega * (1 + 0.9 * np.sin(2 * np.pi * t / period))
    assert np.isclose(stick_slip_period(t, a), period, rtol=2e-3)
    lag = 0.1  # cycles
    b = omega * (1 + 0.9 * np.sin(2 * np.pi * (t / period - lag)))
    assert np.isclose(phase_lag_cycles(t, a, b, period), lag, atol=0.01 / period + 1e-9)
    assert np.isclose(phase_lag_cycles(t, b, a, period), -lag, atol=0.01 / period + 1e-9)
    r = np.full_like(t, 1e-3)
    assert parting_time(t, r, a, r, a, omega) is None
    c = a.copy()
    c[t >= 42.0] += 0.2 * omega
    assert np.isclose(parting_time(t, r, a, r, c, omega), 42.0)


def test_the_phase_lag_claim_sees_a_growing_and_a_constant_lag(params):
    t = np.arange(0.0, 100.0, 0.01)
    omega = 2 * np.pi * 40 / 60
    a = omega * (1 + 0.9 * np.sin(2 * np.pi * t / 7.0))
    r = np.full_like(t, 0.5)
    sev = {"severe": True, "severity_index": 1.3}

    def judge(b):
        runs = {("reduced", "c220_40", "rayleigh"): _run(t, r, a, sev), ("full", "c220_40", "complete"): _run(t, r, b, sev)}
        return verdict(FakeFiles(params, runs), "reduced_complete_c220_40", params)
    growing = omega * (1 + 0.9 * np.sin(2 * np.pi * (t / 7.0 - 0.002 * t)))  # 0.2 cycles behind at 100 s
    assert judge(growing).verdict == AGREES
    constant = omega * (1 + 0.9 * np.sin(2 * np.pi * (t / 7.0 - 0.1)))
    v = judge(constant)
    assert v.verdict == DIFFERS and v.parts["the lag grows"] is False
    slipping = omega * (1 + 0.9 * np.sin(2 * np.pi * t / 7.0 * 1.3))  # another period
    assert judge(slipping).parts["alike stick-slip period"] is False


def test_the_runs_must_part_after_the_impact_and_keep_the_regime(params):
    t = np.arange(0.0, 60.0, 0.01)
    omega = 2 * np.pi * 60 / 60
    speed = omega * (1 + 0.9 * np.sin(2 * np.pi * t / 5.0))
    radial = np.where(t > 30.0, 1.2, 0.3)  # both touch at 30 s
    reg = {"backward_whirl": True, "contact": True, "severity_before_contact": 1.2}

    def judge(other_speed, other_radial=radial, **regime):
        runs = {("full", "c220_60", "complete"): _run(t, radial, speed, reg),
                ("full", "c220_60", "simplified"): _run(t, other_radial, other_speed, dict(reg, **regime))}
        return verdict(FakeFiles(params, runs), "complete_simplified_c220_60", params)
    after = speed + np.where(t > 33.0, 0.5 * omega, 0.0)
    assert judge(after).verdict == AGREES
    before = speed + np.where(t > 20.0, 0.5 * omega, 0.0)
    assert judge(before).parts["they part after the first impact"] is False
    assert judge(speed).parts["the runs part"] is False
    assert judge(after, backward_whirl=False).parts["same regime"] is False
    late = np.where(t > 35.0, 1.2, 0.3)
    assert judge(after, late).parts["the same first impact"] is False


def test_alike_runs_are_alike_and_different_ones_are_not(params):
    t = np.arange(0.0, 20.0, 0.01)
    r, s = np.full_like(t, 0.3), np.full_like(t, 8.4)

    def judge(**regime):
        runs = {("full", "c100_80", "complete"): _run(t, r, s, {}),
                ("full", "c100_80", "simplified"): _run(t, r, s, regime)}
        return verdict(FakeFiles(params, runs), "complete_simplified_c100_80", params)
    assert judge().verdict == AGREES
    assert judge(severity_index=0.2).parts["alike torsion"] is False
    assert judge(mean_radial_over_clearance_observation=0.7).parts["alike radial amplitude"] is False
    assert judge(contact=True).parts["same regime"] is False
    assert verdict(FakeFiles(params), "complete_simplified_c100_80", params).verdict == NOT_COMPUTED


# ------------------------------------------------------------------ the maps
def _map(lin=None, backward=None, whirl=None):
    wob = np.array([20.0, 60.0, 100.0, 140.0, 180.0, 220.0])
    rpm = np.arange(40.0, 141.0, 5.0)
    z = np.zeros((wob.size, rpm.size), int)
    return MapFields(wob, rpm, z, z if backward is None else backward, z, lin, np.zeros(z.shape), whirl)


def test_the_resonance_line_slope_is_read_from_the_linear_orbit(params):
    base = _map()
    lin = np.zeros((base.wob.size, base.rpm.size))
    for i, w in enumerate(base.wob):  # one line from 100 rpm at 20 kN to 80 rpm at 220 kN
        lin[i, np.argmin(np.abs(base.rpm - (100.0 - 0.1 * (w - 20.0))))] = 1.5
    src = FakeFiles(params, **{"map_rayleigh": _map(lin)})
    v = verdict(src, "map_resonance_lines_slope", params)
    assert v.verdict == AGREES and np.isclose(v.ours["the lines slope"], 4.0, atol=0.5)  # 20 rpm = 4 steps
    flat = np.zeros_like(lin)
    flat[:, 8] = 1.5
    assert verdict(FakeFiles(params, **{"map_rayleigh": _map(flat)}), "map_resonance_lines_slope", params).verdict == DIFFERS
    steep = np.zeros_like(lin)
    for i in range(lin.shape[0]):
        steep[i, 4 * i] = 1.5  # 100 rpm across the range: not slight
    v = verdict(FakeFiles(params, **{"map_rayleigh": _map(steep)}), "map_resonance_lines_slope", params)
    assert v.parts["slightly"] is False


def test_several_backward_frequencies_at_one_speed(params):
    m = _map()
    back = np.zeros_like(m.severe)
    whirl = np.full(back.shape, 1.0)
    back[1:3, 5] = 1
    whirl[1, 5], whirl[2, 5] = -1.40, -1.45  # within 10 %: one frequency
    v = verdict(FakeFiles(params, **{"map_rayleigh": _map(backward=back, whirl=whirl)}), "map_backward_frequencies", params)
    assert v.verdict == DIFFERS and v.ours == 1
    whirl[2, 5] = -2.2
    v = verdict(FakeFiles(params, **{"map_rayleigh": _map(backward=back, whirl=whirl)}), "map_backward_frequencies", params)
    assert v.verdict == AGREES and v.ours == 2


# ------------------------------------------------------------------ the probability maps
def _pmap(raise_low: float, raise_high: float, raise_heavy: float, n: int = 40):
    """A probability map whose samples at each point touch in half the runs; contact adds ``raise`` to the share
    of severe samples at low speed (40-70 rpm), at high speed and on the heaviest row."""
    wob = np.array([100.0, 200.0])
    rpm = np.array([50.0, 90.0, 130.0])
    con = np.zeros((2, 3, n))
    con[..., : n // 2] = 1
    sev = np.zeros((2, 3, n))
    for i, w in enumerate(wob):
        for j, r in enumerate(rpm):
            d = raise_heavy if w >= 180 else (raise_low if r <= 70 else raise_high if r >= 110 else 0.0)
            base = 0.4
            k_con, k_clear = int(round((base + max(d, 0)) * n / 2)), int(round((base - min(d, 0)) * n / 2))
            sev[i, j, :k_con] = 1
            sev[i, j, n // 2: n // 2 + k_clear] = 1
    p = sev.mean(axis=-1)
    return ProbabilityFields(wob, rpm, p, np.zeros_like(p), sev, np.zeros_like(sev), con)


def test_contact_raises_severity_at_the_same_point(params):
    def judge(*raises):
        return verdict(FakeFiles(params, **{"pmap_rayleigh": _pmap(*raises)}), "pmap_impact_severe", params)
    assert judge(0.3, 0.1, -0.2).verdict == AGREES
    v = judge(0.1, 0.3, -0.2)  # contact raises it more at high speed
    assert v.parts["it raises it more at low than at high speed"] is False
    assert judge(0.3, 0.1, 0.2).parts["impact lowers P(severe) at high W_ob"] is False
    assert judge(-0.1, -0.3, -0.2).parts["contact raises P(severe) at low speed"] is False


# ------------------------------------------------------------------ Sec. 5.1 and Eq. 5.4
def test_mesh_convergence_is_read_against_the_finest_mesh(params, tmp_path):
    from drillstring.results.files import write_npz

    thr = float(params.analysis["frequency_threshold"])
    ref_t = np.linspace(0.15, 2 * thr, 20)
    ref_l = np.linspace(0.05, 2 * thr, 400)
    arrays = {"torsional_hz/n": ref_t * 1.005, "torsional_hz/2n": ref_t, "torsional_hz/5n": ref_t,
              "lateral_hz/n": ref_l * 1.03, "lateral_hz/2n": ref_l * 1.002, "lateral_hz/5n": ref_l,
              "mac/n": np.ones(200), "mac/2n": np.ones(200), "mac/5n": np.ones(200)}
    path = tmp_path / "mc.npz"
    write_npz(path, metadata={"meshes": ["n", "2n", "5n"]}, **arrays)
    src = results.ResultFiles(params, {"modal_convergence": path})
    assert verdict(src, "torsional_converged_mesh_n", params).verdict == AGREES
    assert verdict(src, "lateral_converged_mesh_2n", params).verdict == AGREES
    arrays["lateral_hz/n"] = ref_l * 1.002  # mesh n converged already: the text's "only from 2n" fails
    write_npz(path, metadata={"meshes": ["n", "2n", "5n"]}, **arrays)
    src = results.ResultFiles(params, {"modal_convergence": path})
    assert verdict(src, "lateral_converged_mesh_2n", params).parts["mesh n not converged"] is False


def test_the_whirl_frequency_claims_read_the_case_and_eq_5_4(params):
    class Members(results.ResultFiles):
        def __init__(self, params, members):
            super().__init__(params, {})
            self._members = members

        def members(self, case):
            return self._members.get(case)
    roll = [{"whirl_frequency_hz": -1.43, "rolling_whirl_hz": -1.40, "diverged": False}] * 8
    slide = [{"whirl_frequency_hz": -0.8, "rolling_whirl_hz": -1.40, "diverged": False}] * 8
    assert verdict(Members(params, {"c160_105": roll}), "rolling_whirl_frequency", params).verdict == AGREES
    assert verdict(Members(params, {"c160_105": slide}), "rolling_whirl_frequency", params).verdict == DIFFERS
    sync = [{"whirl_frequency_hz": 80 / 60 * 1.01, "diverged": False}] * 8
    off = [{"whirl_frequency_hz": 80 / 60 * 1.2, "diverged": False}] * 8
    assert verdict(Members(params, {"c100_80": sync}), "forward_whirl_synchronous", params).verdict == AGREES
    assert verdict(Members(params, {"c100_80": off}), "forward_whirl_synchronous", params).verdict == DIFFERS


# ------------------------------------------------------------------ root causes
def test_root_causes_name_their_evidence_and_explain_differences(tmp_path):
    doc = yaml.safe_load((config_dir() / "claims.yaml").read_text())
    bad = copy.deepcopy(doc)
    bad["claims"]["c220_40"]["root_cause"] = "no_such_cause"
    with pytest.raises(ConfigError, match="root_cause = 'no_such_cause'"):
        claims.registry(_write(tmp_path, bad))
    bad = copy.deepcopy(doc)
    next(iter(bad["root_causes"].values()))["evidence"] = {"computation": "x"}
    with pytest.raises(ConfigError, match="needs {computation"):
        claims.registry(_write(tmp_path, bad))
    rows = [{"claim": "eq_4_25_example", "verdict": KIND_ONLY}, {"claim": "c220_40", "verdict": DIFFERS},
            {"claim": "c100_80", "verdict": AGREES}]
    tree = claims.root_cause_tree(rows)
    assert tree["causes"]["text_eq_4_25_arithmetic"]["claims"] == [{"claim": "eq_4_25_example", "verdict": KIND_ONLY}]
    assert tree["unexplained"] == ["c220_40"]  # differs, no cause; c100_80 agrees and needs none


def test_the_site_shows_the_classes_and_the_tree():
    from drillstring.site import _claims_section

    numbers = {"counts": {"by_class": {"independent": {"claims": 2, "agrees": 1, "differs": 1}}},
               "root_causes": {"causes": {"cause_a": {"finding": "a finding", "evidence": {"computation": "f()"},
                                                      "claims": [{"claim": "x", "verdict": DIFFERS}]}},
                               "unexplained": ["y"]}}
    html_ = _claims_section(numbers)
    assert "<td>independent</td><td>2</td><td>1</td><td>0</td><td>1</td>" in html_
    assert "cause_a" in html_ and "x: differs" in html_ and "without a root cause yet: y" in html_
    assert _claims_section({}) == ""


def test_impact_torsion_is_torsion_the_wall_causes(params):
    """A point counts when the wall brings S from below 0.4 to 0.4 or more; stick-slip that touches (S high with
    and without the wall) does not."""
    def judge(points):
        mech = {"points": points, "counts": {"points": 10}}
        return verdict(FakeFiles(params, mechanisms=mech), "map_impact_torsion_exists", params)
    stick_slip_touching = {"severity_index": 1.2, "no_wall_severity_index": 1.1}
    caused = {"severity_index": 0.5, "no_wall_severity_index": 0.1}
    v = judge([stick_slip_touching])
    assert v.verdict == DIFFERS and v.ours == 0.0
    v = judge([stick_slip_touching, caused])
    assert v.verdict == AGREES and v.ours == pytest.approx(0.1)
    assert verdict(FakeFiles(params), "map_impact_torsion_exists", params).verdict == NOT_COMPUTED
