"""Parameter files: values against Table 5.1, and every validation error.

Every error message must name the key, the offending value and what is allowed.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
import yaml

from conftest import (
    E_TABLE,
    ECC_RATIO_TABLE,
    G_ACC_TABLE,
    HOLE_TABLE,
    NU_TABLE,
    RHO_TABLE,
    SECTIONS_TABLE,
    tube_area,
)
from drillstring import BucklingError, ConfigError, DrillString, load_model, load_profile
from drillstring.config import parameter_hash
from drillstring.fem import mesh_multiplier


# ------------------------------------------------------------------ values
def test_default_parameters_are_table_5_1(params):
    assert params.youngs_modulus == pytest.approx(E_TABLE, rel=1e-12)
    assert params.poisson_ratio == pytest.approx(NU_TABLE, rel=1e-12)
    assert params.density == pytest.approx(RHO_TABLE, rel=1e-12)
    assert params.gravity == pytest.approx(G_ACC_TABLE, rel=1e-12)
    assert params.borehole_diameter == pytest.approx(HOLE_TABLE, rel=1e-12)
    assert [s.name for s in params.sections] == [s[0] for s in SECTIONS_TABLE]
    for sec, (name, length, do, di), ecc in zip(params.sections, SECTIONS_TABLE, ECC_RATIO_TABLE):
        assert sec.length == pytest.approx(length, rel=1e-12), name
        assert sec.outer_diameter == pytest.approx(do, rel=1e-12), name
        assert sec.inner_diameter == pytest.approx(di, rel=1e-12), name
        assert sec.eccentricity_ratio == pytest.approx(ecc, abs=1e-15), name
    # Table 5.1: b1 = 0.35 1/s, b2 = 0.06 s, k_s = 1e6 N/m, mu = 0.30, a0..a3
    assert params.damping["torsional_b1"] == pytest.approx(0.35)
    assert params.damping["torsional_b2"] == pytest.approx(0.06)
    assert params.contact_stiffness == pytest.approx(1e6)
    assert params.friction_coefficient == pytest.approx(0.30)
    assert [params.bit_rock[k] for k in ("a0", "a1", "a2", "a3")] == pytest.approx([0.024, 1.910, 8.500, 5.470])


def test_shear_modulus_from_poisson_ratio(params):
    # docs/model_notes.md row 9: G = E / (2 (1 + nu)) = 80.77 GPa
    assert params.shear_modulus == pytest.approx(210e9 / 2.6, rel=1e-12)


def test_section_properties_of_a_tube(params):
    for sec, (_, _, do, di) in zip(params.sections, SECTIONS_TABLE):
        # independent: area as the difference of two discs, I from int y^2 dA of a disc (pi r^4/4)
        ro, ri = do / 2, di / 2
        assert sec.area == pytest.approx(math.pi * (ro**2 - ri**2), rel=1e-13)
        assert sec.second_moment == pytest.approx(math.pi * (ro**4 - ri**4) / 4, rel=1e-13)
        assert sec.polar_moment == pytest.approx(math.pi * (ro**4 - ri**4) / 2, rel=1e-13)


def test_total_length_and_weight(params):
    assert params.total_length == pytest.approx(2581.59, abs=1e-9)
    weight = sum(RHO_TABLE * G_ACC_TABLE * tube_area(do, di) * length for _, length, do, di in SECTIONS_TABLE)
    assert params.total_weight == pytest.approx(weight, rel=1e-12)
    # about 1.85 MN hook load before W_ob: a sanity bound from the pipe alone (~1.0 MN)
    assert 1.5e6 < weight < 2.2e6


def test_parameter_hash_depends_on_values_only(document):
    h0 = parameter_hash(document)
    doc = copy.deepcopy(document)
    doc["material"]["density"]["source"] = "a different note"
    doc["material"]["density"]["unit"] = "kg m^-3"
    assert parameter_hash(doc) == h0
    doc["material"]["density"]["value"] = 7801.0
    assert parameter_hash(doc) != h0


def test_replace_value_changes_one_quantity(params):
    p2 = params.replace_value("sections.1.length", 300.0)
    assert p2.sections[1].length == 300.0
    assert p2.total_length == pytest.approx(params.total_length + 300.0 - 273.11)
    assert params.sections[1].length == 273.11  # original untouched


def test_profiles_load():
    for name in ("quick", "paper"):
        prof = load_profile(name)
        assert prof.name == name
        assert prof["wob_reference"] == pytest.approx(220.0)


# ------------------------------------------------------------------ validation errors
def _set(doc, dotted, value):
    node = doc
    parts = dotted.split(".")
    for p in parts[:-1]:
        node = node[int(p)] if isinstance(node, list) else node[p]
    last = parts[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def _error(doc) -> str:
    with pytest.raises(ConfigError) as info:
        load_model(doc)
    return str(info.value)


def test_unknown_key(document):
    document["material"]["shear_modulus"] = {"value": 80e9, "unit": "Pa", "source": "typo"}
    msg = _error(document)
    assert "material" in msg
    assert "unknown key(s) ['shear_modulus']" in msg
    assert "allowed keys are ['density', 'poisson_ratio', 'youngs_modulus']" in msg


def test_unknown_top_level_key(document):
    document["gravityy"] = {"value": 9.81, "unit": "m/s^2", "source": "typo"}
    msg = _error(document)
    assert "'gravityy'" in msg and "allowed keys are" in msg and "'gravity'" in msg


def test_missing_key(document):
    del document["material"]["density"]
    msg = _error(document)
    assert "material" in msg
    assert "'density' is missing (required)" in msg


def test_missing_unit_of_a_quantity(document):
    del document["sections"][2]["length"]["unit"]
    msg = _error(document)
    assert "sections[2].length" in msg and "'unit' is missing (required)" in msg


def test_negative_length(document):
    document["sections"][1]["length"]["value"] = -5.0
    msg = _error(document)
    assert "sections[1].length.value = -5.0: must be > 0" in msg


def test_zero_length_is_rejected(document):
    document["sections"][0]["length"]["value"] = 0.0
    assert "sections[0].length.value = 0.0: must be > 0" in _error(document)


def test_negative_stabilizer_stiffness(document):
    document["stabilizers"]["stiffness"]["value"] = -1.0e6
    assert "stabilizers.stiffness.value = -1000000.0: must be > 0" in _error(document)


def test_negative_contact_stiffness(document):
    document["contact"]["stiffness"]["value"] = -1.0
    assert "contact.stiffness.value = -1.0: must be > 0 (a wall of zero stiffness" in _error(document)


def test_negative_youngs_modulus(document):
    document["material"]["youngs_modulus"]["value"] = -210e9
    assert "material.youngs_modulus.value = -210000000000.0: must be > 0" in _error(document)


def test_poisson_ratio_above_one_half(document):
    document["material"]["poisson_ratio"]["value"] = 0.5
    assert "material.poisson_ratio.value = 0.5: must be < 0.5" in _error(document)


def test_wrong_type(document):
    document["sections"][0]["elements"]["value"] = 4.5
    assert "sections[0].elements.value = 4.5: must be of type integer" in _error(document)


@pytest.mark.parametrize("inner", [0.2023, 0.25])
def test_inner_diameter_not_below_outer(document, inner):
    document["sections"][2]["inner_diameter"]["value"] = inner
    msg = _error(document)
    assert f"sections[2].inner_diameter.value = {inner!r}: must be < outer_diameter (0.2023 m)" in msg
    assert "'bha_2'" in msg


@pytest.mark.parametrize("x", [3000.0, 2581.59, 0.0, -10.0])
def test_stabilizer_outside_the_string(document, x):
    document["stabilizers"]["positions"]["value"] = [2000.0, x]
    msg = _error(document)
    assert f"stabilizers.positions.value[1] = {x!r}: must lie inside the string" in msg
    assert "0 < x < 2581.59 m" in msg
    assert "positions.value[0]" not in msg  # the valid one is not reported


def test_outer_diameter_not_below_hole(document):
    document["sections"][3]["outer_diameter"]["value"] = 0.5
    msg = _error(document)
    assert "borehole.diameter.value = 0.416: must exceed the outer diameter" in msg
    assert "'bha_3' (0.5 m)" in msg


def test_duplicate_section_names(document):
    document["sections"][1]["name"] = "drill_pipe"
    assert "names must be unique" in _error(document)


def test_damping_table_lengths_must_agree(document):
    document["damping"]["reference_frequency"]["value"] = [6.78, 26.93]
    msg = _error(document)
    assert "damping.reference_frequency" in msg and "reference_damping_ratio (6)" in msg


def test_dropped_point_not_in_table(document):
    document["damping"]["polynomial_dropped_points"]["value"] = [2, 7]
    assert "polynomial_dropped_points: 7 is not a point of Table 4.1 (1..6)" in _error(document)


def test_all_problems_are_reported_together(document):
    document["sections"][1]["length"]["value"] = -5.0
    document["stabilizers"]["stiffness"]["value"] = -3.0
    msg = _error(document)
    assert "sections[1].length.value = -5.0" in msg
    assert "stabilizers.stiffness.value = -3.0" in msg


def test_error_names_the_file(tmp_path, document):
    document["sections"][1]["length"]["value"] = -5.0
    path = tmp_path / "model.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(ConfigError) as info:
        load_model(path)
    assert f"{path}: sections[1].length.value = -5.0: must be > 0" in str(info.value)


def test_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="does not exist"):
        load_model(tmp_path / "nope.yaml")


def test_replace_value_is_validated(params):
    with pytest.raises(ConfigError, match=r"sections\[1\]\.length\.value = -5\.0: must be > 0"):
        params.replace_value("sections.1.length", -5.0)


def test_unknown_profile():
    with pytest.raises(ConfigError) as info:
        load_profile("nonexistent")
    msg = str(info.value)
    assert "profile = 'nonexistent': unknown" in msg
    assert "'paper'" in msg and "'quick'" in msg


@pytest.mark.parametrize("mesh", ["7x", "n2", "", "0n", "4 n"])
def test_bad_mesh_name(mesh):
    with pytest.raises(ConfigError) as info:
        mesh_multiplier(mesh)
    msg = str(info.value)
    assert f"mesh = {mesh!r}" in msg and "must be 'n', '2n', '3n'" in msg


def test_bad_mesh_name_in_model(params):
    with pytest.raises(ConfigError, match=r"mesh = '7x': must be 'n', '2n'"):
        DrillString(params, "7x", 220e3)


def test_mesh_multiplier_must_be_positive():
    with pytest.raises(ConfigError, match="multiplier must be >= 1"):
        mesh_multiplier(0)
    assert [mesh_multiplier(m) for m in ("n", "2n", "5n", " 3n ", 4)] == [1, 2, 5, 3, 4]


@pytest.mark.parametrize("wob", [np.nan, np.inf])
def test_wob_must_be_finite(params, wob):
    # A negative W_ob (the bit pulled) stays allowed in the library: the beam tests use it for tension.
    with pytest.raises(ConfigError, match=f"wob = {wob!r}: must be a finite force in N"):
        DrillString(params, "n", wob)


def test_buckling_wob_is_a_validation_error(params):
    # Without stabilizers the BHA buckles at 220 kN (docs/model_notes.md §2).
    with pytest.raises(BucklingError) as info:
        DrillString(params, "n", 220e3, stabilizers=False)
    msg = str(info.value)
    assert isinstance(info.value, ConfigError)
    assert "wob = 220 kN" in msg
    assert "not positive definite" in msg
    assert "lowest eigenvalue -" in msg
    assert "allowed: a weight on bit below the first buckling load" in msg


def test_variant_file_changes_only_what_it_names(tmp_path):
    """A variant (extends + overrides) equals the base model with the named quantity replaced."""
    from drillstring.config import config_dir

    base = load_model()
    var = tmp_path / "soft.yaml"
    var.write_text(
        f"extends: {config_dir() / 'model.yaml'}\n"
        "overrides:\n"
        "  stabilizers.stiffness: {value: 2.0e+6, unit: N/m, source: test}\n"
        "  sections.1.elements: {value: 7, unit: '-', source: test}\n"
    )
    v = load_model(var)
    assert v.stabilizer_stiffness == 2.0e6 and v.sections[1].elements == 7
    assert v.stabilizer_positions == base.stabilizer_positions
    assert v.hash != base.hash
    assert base.replace_value("stabilizers.stiffness", 2.0e6).replace_value("sections.1.elements", 7).hash == v.hash


def test_variant_file_with_unknown_key_is_refused(tmp_path):
    from drillstring.config import config_dir

    var = tmp_path / "bad.yaml"
    var.write_text(f"extends: {config_dir() / 'model.yaml'}\noverrides:\n  stabilizers.stifness: {{value: 1, unit: N/m, source: x}}\n")
    with pytest.raises(ConfigError, match="overrides.stabilizers.stifness: no such quantity"):
        load_model(var)
    var.write_text(f"extends: {config_dir() / 'model.yaml'}\nprofile: x\n")
    with pytest.raises(ConfigError, match="only 'extends' and 'overrides'"):
        load_model(var)


# ------------------------------------------------------------------ NaN, inf and cross-field rules
def _numeric_leaves(node, where=()):
    if isinstance(node, bool):
        return
    if isinstance(node, (int, float)):
        yield where
    elif isinstance(node, dict):
        for k, v in node.items():
            yield from _numeric_leaves(v, where + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _numeric_leaves(v, where + (i,))


def _dotted(where):
    out = ""
    for p in where:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _set(doc, where, value):
    node = doc
    for p in where[:-1]:
        node = node[p]
    node[where[-1]] = value


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_every_numeric_leaf_of_the_model_refuses_nan_and_inf(default_document, bad):
    leaves = [w for w in _numeric_leaves(default_document) if w[0] != "schema_version"]
    assert len(leaves) > 60  # every value of Tables 4.1, 5.1, 5.2 and the defaults
    for where in leaves:
        doc = copy.deepcopy(default_document)
        _set(doc, where, bad)
        with pytest.raises(ConfigError) as info:
            load_model(doc)
        assert f"{_dotted(where)} = {bad!r}: must be a finite number" in str(info.value), where


def test_every_numeric_leaf_of_a_profile_refuses_nan():
    doc = load_profile("quick").document
    leaves = list(_numeric_leaves(doc))
    assert len(leaves) > 20
    for where in leaves:
        d = copy.deepcopy(doc)
        _set(d, where, math.nan)
        with pytest.raises(ConfigError, match=r"must be a finite number"):
            load_profile(d)


@pytest.mark.parametrize("text, key", [
    ("severity_threshold: {value: .nan, unit: '-', source: x}", "analysis.severity_threshold.value = nan"),
    ("a1: {value: .inf, unit: s/rad, source: x}", "bit_rock.a1.value = inf"),
])
def test_yaml_nan_and_inf_spellings_are_refused(tmp_path, default_document, text, key):
    doc = copy.deepcopy(default_document)
    section = "analysis" if "severity" in text else "bit_rock"
    doc[section].update(yaml.safe_load(text))
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(ConfigError) as info:
        load_model(path)
    assert str(info.value) == f"{path}: {key}: must be a finite number"  # one line


def test_infinite_borehole_is_refused(document):
    document["borehole"]["diameter"]["value"] = math.inf
    assert "borehole.diameter.value = inf: must be a finite number" in _error(document)


def test_duplicate_stabilizer_positions(document):
    document["stabilizers"]["positions"]["value"] = [2000.0, 2273.11, 2000.0]
    assert "stabilizers.positions.value = [2000.0, 2273.11, 2000.0]: must be distinct (repeated: [2000.0])" \
        in _error(document)


def test_polynomial_order_above_the_points_kept(document):
    document["damping"]["polynomial_order"]["value"] = 4  # 6 points, 2 dropped: at most order 3
    assert "damping.polynomial_order.value = 4: must be <= 3 (the 4 points of Table 4.1 kept" in _error(document)


def test_reversed_frf_frequency_range(document):
    document["stochastic"]["frf_frequency_range"]["value"] = [3.0, 0.05]
    assert "stochastic.frf_frequency_range.value = [3.0, 0.05]: must be increasing" in _error(document)


def test_profile_name_must_equal_its_file_name(tmp_path):
    doc = load_profile("quick").document
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(doc))  # says profile: quick
    with pytest.raises(ConfigError, match=r"profile = 'quick': must equal the file name 'mine'"):
        load_profile(path)


def test_a_single_problem_is_one_line(document):
    document["sections"][1]["length"]["value"] = -5.0
    assert len(_error(document).splitlines()) == 1


def test_defaults_are_package_data():
    """config/ ships as drillstring.defaults: the schemas, profiles and model are found through it."""
    from drillstring.config import config_dir

    d = config_dir()
    for rel in ("model.yaml", "identification.yaml", "schema/model.schema.json", "schema/profile.schema.json",
                "profiles/quick.yaml", "profiles/paper.yaml", "profiles/full.yaml"):
        assert (d / rel).is_file(), rel


def test_variant_overrides_must_be_a_mapping(tmp_path):
    from drillstring.config import config_dir

    var = tmp_path / "v.yaml"
    var.write_text(f"extends: {config_dir() / 'model.yaml'}\noverrides:\n  - stabilizers.stiffness\n")
    with pytest.raises(ConfigError, match=r"overrides = list: must be a mapping"):
        load_model(var)


def test_defaults_come_from_the_checkout_of_the_code():
    from pathlib import Path

    import drillstring
    from drillstring.config import config_dir

    package = Path(drillstring.__file__).resolve().parent
    if package.parent.name != "src":
        pytest.skip("drillstring is installed, not imported from a source checkout")
    assert config_dir() == package.parents[1] / "config"  # a source checkout (editable install or PYTHONPATH)


def test_stamp_records_the_files_and_their_sha256(tmp_path):
    import hashlib

    from drillstring.config import config_dir
    from drillstring.provenance import stamp

    var = tmp_path / "v.yaml"
    var.write_text(f"extends: {config_dir() / 'model.yaml'}\noverrides:\n"
                   "  stabilizers.stiffness: {value: 1.0e+6, unit: N/m, source: test}\n")
    meta = stamp(load_model(var))
    files = meta["parameter_files_sha256"]
    assert len(files) == 2 and files[str(var)] == hashlib.sha256(var.read_bytes()).hexdigest()
    assert meta["parameter_hash"] == load_model().replace_value("stabilizers.stiffness", 1.0e6).hash
    assert meta["parameter_hash"] != load_model().hash
