"""Units of the parameter files: checked against the dimension each schema leaf declares, converted to it.

The reference is independent of the loader: the SI twin of each file, written by hand (210 GPa is
210.0e+9 Pa), and the factors of the SI prefixes.  A converted file must be the same model as its twin:
the same numbers and the same parameter hash.
"""

from __future__ import annotations

import copy
import math
import subprocess
import sys
import warnings

import pytest

from drillstring import checks, load_model, load_profile
from drillstring.config import ConfigError, config_dir, load_yaml
from drillstring.units import ImplausibleValueWarning, quantity_leaves
from drillstring.fem import DrillString


def _set(document, path, value, unit):
    node = document
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = {"value": value, "unit": unit, "source": "test"}
    return document


def _error(doc) -> str:
    with pytest.raises(ConfigError) as info:
        load_model(doc)
    return str(info.value)


@pytest.mark.parametrize("path, value, unit, si", [
    (("material", "youngs_modulus"), 210, "GPa", 210.0e9),
    (("contact", "stiffness"), 1000, "kN/m", 1.0e6),
    (("sections", 1, "outer_diameter"), 169.2, "mm", 0.1692),
    (("sections", 0, "length"), 2, "km", 2000.0),
    (("borehole", "diameter"), 41.6, "cm", 0.416),
    (("sections", 2, "eccentricity_phase"), 180, "deg", math.pi),
    (("sections", 1, "eccentricity_ratio"), 5, "%", 0.05),
    (("damping", "reference_frequency"), [0.00678, 0.02693, 0.06046, 0.10659, 0.16646, 0.24249], "kHz",
     [6.78, 26.93, 60.46, 106.59, 166.46, 242.49]),
    (("damping", "reference_damping_ratio"), [0.004, 0.002, 0.0027, 0.0038, 0.004, 0.0044], "-",
     [0.40, 0.20, 0.27, 0.38, 0.40, 0.44]),
])
def test_a_compatible_unit_is_converted_and_hashes_as_its_si_twin(document, params, path, value, unit, si):
    doc = _set(copy.deepcopy(document), path, value, unit)
    converted = load_model(doc)
    node = converted.document
    for key in path:
        node = node[key]
    assert node["value"] == si  # exactly: the decimal product, rounded once
    assert converted.hash == params.hash
    assert converted == params  # every typed parameter equal


def test_a_wrong_dimension_is_refused_naming_key_unit_and_dimension(document):
    msg = _error(_set(document, ("material", "youngs_modulus"), 210, "furlongs"))
    assert "material.youngs_modulus.unit = 'furlongs'" in msg
    assert "[length]" in msg and "'Pa'" in msg and "[mass] / [length] / [time] ** 2" in msg


def test_every_bad_unit_is_one_line_and_the_good_ones_are_converted(document):
    """convert_units on a document directly: a line per unit that does not convert, the others in place."""
    import json

    from drillstring.units import convert_units

    schema = json.loads((config_dir() / "schema" / "model.schema.json").read_text())
    _set(document, ("material", "youngs_modulus"), 210, "GPa")
    _set(document, ("contact", "stiffness"), 1e6, "newtons per banana")
    _set(document, ("borehole", "diameter"), 0.4, "s")
    lines = convert_units(document, schema, "m.yaml")
    assert [line.split(":")[1].strip() for line in lines] == ["borehole.diameter.unit = 's'",  # document order
                                                              "contact.stiffness.unit = 'newtons per banana'"]
    assert all(line.startswith("m.yaml: ") for line in lines)
    assert document["material"]["youngs_modulus"] == {"value": 210.0e9, "unit": "Pa", "source": "test"}
    assert document["borehole"]["diameter"]["unit"] == "s"  # left as given: the loader refuses it


def test_an_unknown_unit_is_refused(document):
    msg = _error(_set(document, ("contact", "stiffness"), 1e6, "newtons per banana"))
    assert "contact.stiffness.unit = 'newtons per banana': is not a unit pint knows; give 'N/m'" in msg


def test_angular_and_plain_frequencies_do_not_convert(document):
    # pint counts the radian as 1, so 1 rpm would become 2 pi / 60 Hz instead of 1/60 Hz
    msg = _error(_set(document, ("damping", "reference_frequency"), [400, 1600, 3600, 6400, 10000, 14500], "rpm"))
    assert ("damping.reference_frequency.unit = 'rpm': 'rpm' has an angle to the power 1 and the declared 'Hz' has "
            "no angle") in msg
    msg = _error(_set(document, ("sections", 1, "eccentricity_phase"), 0.5, "-"))
    assert "eccentricity_phase.unit = '-': '-' has no angle and the declared 'rad' has an angle to the power 1" in msg


def test_a_conversion_that_overflows_is_refused(document):
    msg = _error(_set(document, ("material", "youngs_modulus"), 1e300, "GPa"))
    assert "material.youngs_modulus.value = inf: must be a finite number (after converting its unit" in msg


def test_a_unit_string_pint_chokes_on_is_one_line(document):
    for unit in ("m**0", "N/", "(((", "kg m s"):
        msg = _error(_set(copy.deepcopy(document), ("contact", "stiffness"), 1e6, unit))
        assert len(msg.splitlines()) == 1 and f"contact.stiffness.unit = {unit!r}:" in msg, msg


def test_customary_units_convert_exactly():
    # 1 ft = 0.3048 m and 1 in = 0.0254 m by definition: the loader's factors are exact decimals
    doc = load_yaml((config_dir() / "model.yaml").read_text())
    twin = copy.deepcopy(doc)
    doc["sections"][0]["outer_diameter"] = {"value": 0.1492 / 0.0254, "unit": "in", "source": "test"}
    doc["borehole"]["diameter"] = {"value": 0.416 / 0.3048, "unit": "ft", "source": "test"}
    p, q = load_model(doc), load_model(twin)
    assert p.sections[0].outer_diameter == pytest.approx(0.1492, rel=1e-15)
    assert p.borehole_diameter == pytest.approx(0.416, rel=1e-15)
    doc["borehole"]["diameter"] = {"value": 1.0, "unit": "ft", "source": "test"}
    twin["borehole"]["diameter"] = {"value": 0.3048, "unit": "m", "source": "test"}
    assert load_model(doc).hash == load_model(twin).hash and q.hash != load_model(twin).hash


def test_a_label_unit_allows_only_itself(document):
    msg = _error(_set(document, ("damping", "polynomial_dropped_points"), [2, 3], "index"))
    assert "damping.polynomial_dropped_points.unit = 'index': the only unit allowed is '1-based index'" in msg


def test_bounds_apply_to_the_converted_value(document):
    # 5 % is inside the schema's eccentricity ratio bound of 0.5; 60 % is not
    assert load_model(_set(copy.deepcopy(document), ("sections", 1, "eccentricity_ratio"), 5, "%"))
    msg = _error(_set(document, ("sections", 1, "eccentricity_ratio"), 60, "%"))
    assert "sections[1].eccentricity_ratio.value = 0.6: must be <= 0.5" in msg


def test_a_length_in_mm_is_the_same_string():
    # the probe of the issue: a length given in mm made the string buckle
    doc = load_yaml((config_dir() / "model.yaml").read_text())
    for s in doc["sections"]:
        s["length"] = {"value": s["length"]["value"] * 1000.0, "unit": "mm", "source": "test"}
    p = load_model(doc)
    assert p.hash == load_model().hash
    DrillString(p, "n", 220e3).check_positive_definite()


def test_profile_units_convert_column_by_column():
    doc = load_yaml((config_dir() / "profiles" / "quick.yaml").read_text())
    reference = load_profile("quick")
    doc["maps"]["wob"] = {"value": [100.0e3, 220.0e3], "unit": "N", "source": "test"}
    doc["maps"]["duration"] = {"value": 10000, "unit": "ms", "source": "test"}
    doc["probability_maps"]["convergence_points"] = {"value": [[220.0e3, 40], [100.0e3, 80]], "unit": "N, rpm",
                                                     "source": "test"}
    converted = load_profile(doc)
    assert converted["maps.wob"] == reference["maps.wob"]
    assert converted["maps.duration"] == reference["maps.duration"]
    assert converted["probability_maps.convergence_points"] == reference["probability_maps.convergence_points"]
    assert converted.hash == reference.hash
    doc["probability_maps"]["convergence_points"]["unit"] = "N"
    with pytest.raises(ConfigError, match=r"convergence_points.unit = 'N': must have 2 comma-separated unit\(s\)"):
        load_profile(doc)


def test_every_shipped_file_is_in_its_declared_units_and_plausible():
    files = [config_dir() / "model.yaml", *sorted((config_dir() / "variants").glob("*.yaml"))]
    with warnings.catch_warnings():
        warnings.simplefilter("error", ImplausibleValueWarning)
        for f in files:
            load_model(f)
        profiles = sorted((config_dir() / "profiles").glob("*.yaml"))
        for f in profiles:
            load_profile(f)
    import json

    from drillstring.config import _extend

    loaded = []  # the documents as written, before any conversion
    for f in files:
        raw = load_yaml(f.read_text())
        loaded.append((_extend(raw, f.parent, str(f)) if "extends" in raw else raw, "model.schema.json"))
    loaded += [(load_yaml(f.read_text()), "profile.schema.json") for f in profiles]

    for document, schema_name in loaded:
        raw = json.loads((config_dir() / "schema" / schema_name).read_text())
        leaves = list(quantity_leaves(raw, document))
        assert len(leaves) > 30
        for where, leaf, props in leaves:  # written in the declared unit: nothing was converted
            assert leaf["unit"] == props["unit"]["x-unit"], (where, leaf["unit"])


# ------------------------------------------------------------------ plausibility and bounds
def test_an_implausible_modulus_warns_once_and_runs_on(document, capsys):
    _set(document, ("material", "youngs_modulus"), 1e300, "Pa")
    with pytest.warns(ImplausibleValueWarning) as record:
        load_model(document)
    assert len(record) == 1
    text = str(record[0].message)
    assert "material.youngs_modulus.value = 1e+300 Pa: outside the plausible range [4e+10, 7e+11] Pa" in text
    assert "the run goes on" in text


def test_the_cli_prints_an_implausible_value_in_one_line_and_refuses_the_singular_stiffness(tmp_path):
    variant = tmp_path / "e.yaml"
    variant.write_text(f"extends: {config_dir() / 'model.yaml'}\noverrides:\n"
                       "  material.youngs_modulus: {value: 1.0e+300, unit: Pa, source: probe}\n")
    run = subprocess.run([sys.executable, "-m", "drillstring.cli", "modal", "--mesh", "4n", "--config", str(variant)],
                         capture_output=True, text=True, timeout=300)
    err = run.stderr.strip().splitlines()
    assert run.returncode != 0
    assert len(err) == 2, run.stderr
    assert err[0].startswith("drillstring: warning: ") and "youngs_modulus.value = 1e+300 Pa" in err[0]
    assert err[1].startswith("drillstring: error: the stiffness matrix is numerically singular")


def test_a_wall_of_zero_stiffness_is_refused_with_the_reason(document):
    msg = _error(_set(document, ("contact", "stiffness"), 0, "N/m"))
    assert "contact.stiffness.value = 0: must be > 0 (a wall of zero stiffness does not push back" in msg


def test_a_huge_element_count_is_refused_with_the_bound(document):
    _set(document, ("sections", 0, "elements"), 100_000_000, "-")
    with pytest.warns(ImplausibleValueWarning, match="elements"):
        p = load_model(document)
    with pytest.raises(ConfigError) as info:
        DrillString(p, "n", 220e3)
    msg = str(info.value)
    assert "mesh = 'n': 100000052 elements" in msg and "at most 5791 elements in all" in msg
    # the bound is the dense modal analysis' 4 GiB: 5791 elements fit, 5792 do not
    from drillstring.fem import DENSE_MODAL_LIMIT_BYTES, dense_modal_bytes

    assert dense_modal_bytes(5791) <= DENSE_MODAL_LIMIT_BYTES < dense_modal_bytes(5792)


def test_checks_of_an_installed_package_say_where_the_baselines_live(tmp_path, monkeypatch, capsys):
    # as after `pip install .` (no -e): the module lives in site-packages, run outside a checkout
    monkeypatch.setattr(checks, "__file__", str(tmp_path / "venv" / "lib" / "site-packages" / "drillstring" / "checks.py"))
    monkeypatch.chdir(tmp_path)
    assert checks.checkout_root() is None
    assert checks.main(["--profile", "quick"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "the baselines live in a checkout" in err and "--baselines-dir <checkout>/tests/baselines/quick" in err


def test_every_plausible_range_is_ordered_and_sourced():
    import json

    found = 0
    for name in ("model.schema.json", "profile.schema.json"):
        text = (config_dir() / "schema" / name).read_text()

        def visit(node):
            nonlocal found
            if isinstance(node, dict):
                rule = node.get("x-plausible")
                if rule is not None:
                    lo, hi = rule["range"]
                    assert lo < hi and len(rule["source"]) > 20, rule
                    found += 1
                for v in node.values():
                    visit(v)
            elif isinstance(node, list):
                for v in node:
                    visit(v)

        visit(json.loads(text))
    assert found >= 10
