"""The stabilizer identification study: candidate layouts, the claim scores and the ranking."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from drillstring import load_model, load_profile
from drillstring.config import ConfigError
from drillstring.identification import candidates, layout_positions, rank

from test_claims import USED, faithful_run

# section lengths of Table 5.1 (m), top to bit
LENGTHS = [2000.0, 273.11, 115.55, 163.63, 29.30]


@pytest.fixture(scope="module")
def params():
    return load_model()


def test_junctions_are_the_section_ends(params):
    ends = np.cumsum(LENGTHS)[:-1]
    np.testing.assert_allclose(layout_positions(params, None, []), ends, atol=1e-4)


def test_spacing_inside_sections(params):
    """BHA 3 (163.63 m) gets 5 inner stabilizers 27.27 m apart; BHA 4 (29.3 m) none: it is already < 30 m."""
    pos = np.array(layout_positions(params, 30.0, ["bha_3", "bha_4"]))
    top3 = sum(LENGTHS[:3])
    inner = pos[(pos > top3 + 1e-6) & (pos < top3 + LENGTHS[3] - 1e-6)]
    np.testing.assert_allclose(inner, top3 + LENGTHS[3] / 6 * np.arange(1, 6), atol=1e-4)
    # no gap inside a spaced section is wider than the spacing; BHA 4 gets no inner stabilizer
    assert np.all(np.diff(np.r_[top3, inner, top3 + LENGTHS[3]]) <= 30.0 + 1e-9)
    top4 = top3 + LENGTHS[3]
    assert not np.any((pos > top4 + 1e-6) & (pos < top4 + LENGTHS[4] - 1e-6))
    assert pos.size == 4 + 5
    with pytest.raises(ConfigError, match="section 'bha_9' unknown"):
        layout_positions(params, 30.0, ["bha_9"])


def test_candidates_cover_layouts_times_stiffnesses(params):
    c = candidates(params)
    assert len(c) == 12
    assert c["junctions-k6"]["stiffness"] == 1e6 and c["bha-k9"]["stiffness"] == 1e9
    # the former project default is a candidate
    assert c["junctions-k6"]["positions"] == [2000.0, 2273.11, 2388.66, 2552.29]
    quick = candidates(params, load_profile("quick"))
    assert list(quick) == ["junctions-k6", "bha34-k8"]


def test_rank_orders_by_agreement_and_states_the_tie(params):
    """Candidates with the same counts tie; the study's rule (least stiff) picks among them."""
    good = dict(faithful_run(), candidate="junctions-k8", stiffness=1e8)
    twin = dict(copy.deepcopy(good), candidate="junctions-k7", stiffness=1e7)
    kind_only = copy.deepcopy(good)
    kind_only.update(candidate="junctions-k6", stiffness=1e6)
    for m in kind_only["ensembles"]["c220_40"]:
        m["severity_index"] = 2.0  # severe and forward, but 50 % above the text's value
    failing = copy.deepcopy(good)
    failing.update(candidate="bha-k6", stiffness=1e6)
    for m in failing["ensembles"]["c100_80"]:
        m["backward_whirl"] = True
    broken = dict(good, candidate="bha-k9", stiffness=1e9, status="buckles at 220 kN")
    out = rank([failing, broken, kind_only, good, twin], params)
    order = [c for c, _ in out["ranking"]]
    assert order[:2] == ["junctions-k7", "junctions-k8"]  # the study file's order among equals
    assert order[2:] == ["junctions-k6", "bha-k6", "bha-k9"]
    assert out["tied"] == ["junctions-k7", "junctions-k8"] and out["best"] == "junctions-k7"
    scores = dict(out["ranking"])
    assert scores["junctions-k6"]["agrees"] == len(USED) - 1 and scores["junctions-k6"]["in_kind"] == len(USED)
    assert scores["bha-k9"]["agrees"] == 0
    assert scores["junctions-k8"]["claims"]["c220_40"]["verdict"] == "agrees"


def test_the_least_stiff_rule_breaks_a_tie_across_layouts(params):
    a = dict(faithful_run(), candidate="bha-k7", stiffness=1e7)
    b = dict(faithful_run(), candidate="junctions-k9", stiffness=1e9)
    out = rank([b, a], params)
    assert out["tied"] == ["junctions-k9", "bha-k7"] and out["best"] == "bha-k7"


def test_study_file_refuses_nan_in_one_line(tmp_path):
    import yaml

    from drillstring.config import ConfigError, config_dir
    from drillstring.identification import _study

    doc = yaml.safe_load((config_dir() / "identification.yaml").read_text())
    doc["layouts"]["bha"]["spacing"]["value"] = float("nan")
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as info:
        _study(path)
    assert str(info.value) == f"{path}: layouts.bha.spacing.value = nan: must be a finite number"


def test_study_file_refuses_an_unknown_tie_break(tmp_path):
    import yaml

    from drillstring.config import ConfigError, config_dir
    from drillstring.identification import _study

    doc = yaml.safe_load((config_dir() / "identification.yaml").read_text())
    doc["tie_break"]["value"] = "closest"
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError, match="tie_break = 'closest': allowed are"):
        _study(path)


def test_a_failed_run_is_never_tied_or_picked(params):
    """Runs that agree with nothing tie with a string that buckles only if the failed run is ranked."""
    nothing = faithful_run()
    nothing.update(candidate="junctions-k8", stiffness=1e8)
    for ms in nothing["ensembles"].values():
        for m in ms:
            m.update(severe=True, backward_whirl=True, contact_observation=True, severity_before_contact=None)
    for p in nothing["points"].values():
        p["severe"] = True
    broken = dict(faithful_run(), candidate="junctions-k6", stiffness=1e6, status="buckles at 220 kN")
    out = rank([broken, nothing], params)
    assert out["best"] == "junctions-k8" and out["tied"] == ["junctions-k8"]
    assert [c for c, _ in out["ranking"]] == ["junctions-k8", "junctions-k6"]
    with pytest.raises(ConfigError, match="no candidate run could be made"):
        rank([broken], params)
    with pytest.raises(ConfigError, match=r"candidates \['x-k1'\] are not in the study file"):
        rank([dict(nothing, candidate="x-k1")], params)


def test_the_study_is_refused_in_other_units(tmp_path):
    from drillstring.config import ConfigError, config_dir
    from drillstring.identification import _study

    text = (config_dir() / "identification.yaml").read_text()
    assert "unit: N/m" in text
    bad = tmp_path / "study.yaml"
    bad.write_text(text.replace("unit: N/m", "unit: kN/m", 1))
    with pytest.raises(ConfigError, match=r"stiffness.unit = 'kN/m': the study is written in N/m"):
        _study(bad)
