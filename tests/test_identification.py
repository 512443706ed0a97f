"""The stabilizer identification study: candidate layouts, the claim scores and the ranking."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from drillstring import load_model, load_profile
from drillstring.config import ConfigError
from drillstring.identification import CLAIMS, candidates, layout_positions, rank, score
from drillstring.indicators import stick_slip_corner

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
    assert np.all(np.diff(pos) <= 30.0 + 1e-9) or pos.size == 9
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


def test_stick_slip_corner():
    q = stick_slip_corner([20, 120, 220], [40, 90, 140])
    assert q.tolist() == [[False, False, False], [True, True, False], [True, True, False]]


def _run(**override):
    """A synthetic candidate run in which every claim holds."""
    base = {"severity_index": 0.0, "severe": False, "whirl_frequency_hz": 1.0, "backward_whirl": False,
            "contact": False, "contact_observation": False}
    pts = {
        "100/80": dict(base, severity_index=0.02),
        "220/40": dict(base, severity_index=1.30, severe=True, whirl_frequency_hz=0.5),
        "160/105": dict(base, severity_index=0.60, backward_whirl=True, whirl_frequency_hz=-2.0, contact=True,
                        contact_observation=True),
        "220/60": dict(base, severity_index=0.9, severe=True, backward_whirl=True, whirl_frequency_hz=-1.3,
                       contact=True),
    }
    wob, rpm = [60.0, 140.0, 220.0], [40.0, 70.0, 100.0, 130.0]
    for w in wob:
        for r in rpm:
            key = f"{w:g}/{r:g}"
            if key not in pts:
                pts[key] = dict(base)
    pts["220/40"]["contact"] = False
    run = {"candidate": "x", "status": "ok", "points": pts, "map_wob": wob, "map_rpm": rpm}
    for key, changes in override.items():
        pts[key.replace("_", "/")].update(changes)
    return run


def test_score_passes_every_claim_of_a_faithful_run():
    s = score(_run())
    assert s["passed"] == len(CLAIMS), {k: v for k, v in s["claims"].items() if not v["pass"]}
    assert s["severity_error"] == pytest.approx(abs(1.30 - 1.328) / 1.328 + abs(0.60 - 0.634) / 0.634)


@pytest.mark.parametrize("point, change, claim", [
    ("100_80", {"contact_observation": True}, "c100_80"),
    ("100_80", {"backward_whirl": True}, "c100_80"),
    ("220_40", {"severity_index": 1.70}, "c220_40"),  # 28 % above 1.328
    ("220_40", {"backward_whirl": True}, "c220_40_forward"),
    ("160_105", {"contact_observation": False}, "c160_105"),
    ("160_105", {"severity_index": 0.85}, "c160_105"),
    ("220_60", {"backward_whirl": False}, "c220_60"),
    ("60_130", {"severity_index": 0.9, "severe": True}, "map_severe_zone"),  # severe outside the quarter
])
def test_score_fails_the_claim_that_is_broken(point, change, claim):
    s = score(_run(**{point: change}))
    assert not s["claims"][claim]["pass"]
    assert s["passed"] == len(CLAIMS) - 1


def test_map_contact_bound_is_40_percent():
    run = _run()
    keys = [k for k in run["points"] if k not in ("100/80", "160/105", "220/60", "220/40")]
    grid = [f"{w:g}/{r:g}" for w in run["map_wob"] for r in run["map_rpm"]]
    for k in grid[:5]:  # 5 of 12 = 42 %
        run["points"][k]["contact"] = True
    assert not score(run)["claims"]["map_contact"]["pass"]
    run["points"][grid[0]]["contact"] = False  # 4 of 12 = 33 %
    assert score(run)["claims"]["map_contact"]["pass"]
    assert keys


def test_rank_orders_by_claims_then_severity_error():
    good = _run()
    worse_s = copy.deepcopy(good)
    worse_s["candidate"] = "y"
    worse_s["points"]["220/40"]["severity_index"] = 1.1
    failing = _run(**{"100_80": {"backward_whirl": True}})
    failing["candidate"] = "z"
    good["candidate"] = "x"
    assert [c for c, _ in rank([failing, worse_s, good])] == ["x", "y", "z"]
    broken = dict(good, candidate="b", status="buckles at 220 kN")
    assert rank([broken, good])[-1][0] == "b"


def test_study_file_refuses_nan_in_one_line(tmp_path):
    import yaml

    from drillstring.config import ConfigError, config_dir
    from drillstring.identification import _study

    doc = yaml.safe_load((config_dir() / "identification.yaml").read_text())
    claim = next(iter(doc["claims"]))
    doc["claims"][claim]["wob"] = float("nan")
    path = tmp_path / "study.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as info:
        _study(path)
    assert str(info.value) == f"{path}: claims.{claim}.wob = nan: must be a finite number"
