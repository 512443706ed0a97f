"""The sensitivity study file (config/sensitivity.yaml): candidates change only what they name."""

from __future__ import annotations

import pytest

from drillstring import load_model
from drillstring.config import ConfigError
from drillstring.sensitivity import candidates, study


def test_candidates_change_only_their_overrides():
    params = load_model()
    cands = candidates(params)
    assert cands["default"].hash == params.hash
    assert cands["vr_1e3"].friction_regularisation == 1.0e3
    assert cands["vr_printed_argument"].friction_regularisation == 2 * params.friction_regularisation
    assert cands["lever_arm_geometric_centre"].contact_lever_arm == "geometric_centre"
    for cid, p in cands.items():
        if cid != "default":
            assert p.hash != params.hash
        assert p.contact_stiffness == params.contact_stiffness  # stated by the text: never varied
    assert study()["cases"] == ["c160_105", "c220_60"]


@pytest.mark.parametrize("text, message", [
    ("cases: [c160_105]\n", "candidates"),
    ("candidates: {a: {overrides: {}}}\ncases: [c160_105]\n", "exactly 'overrides'"),
    ("candidates: {a: {overrides: {}, source: s}}\ncases: [c999_1]\n", "unknown"),
    ("candidates: {a: {overrides: {}, source: s}}\n", "cases"),
])
def test_bad_study_files_are_refused(tmp_path, text, message):
    f = tmp_path / "study.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError, match=message):
        study(f)


def test_an_override_of_an_unknown_key_is_refused(tmp_path):
    f = tmp_path / "study.yaml"
    f.write_text("candidates: {a: {overrides: {contact.friction_regularization: 1.0}, source: s}}\ncases: [c160_105]\n")
    with pytest.raises(ConfigError, match="friction_regularization"):
        candidates(load_model(), f)
