"""Bad or edge inputs get one clear error naming the input, its value and what is allowed."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from drillstring import checks, load_model
from drillstring.config import ConfigError, config_dir, load_yaml
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel, _Family


def test_a_key_given_twice_in_yaml_is_refused(tmp_path):
    with pytest.raises(Exception, match=r"'mu' is given twice \(first at line 2\)"):
        load_yaml("a: 1\nmu: 0.3\nb: 2\nmu: 0.5\n")
    variant = tmp_path / "variant.yaml"
    variant.write_text(f"extends: {config_dir() / 'model.yaml'}\noverrides:\n"
                       "  contact.friction_coefficient: {value: 0.3, unit: '-', source: x}\n"
                       "  contact.friction_coefficient: {value: 0.5, unit: '-', source: y}\n")
    with pytest.raises(ConfigError, match=r"invalid YAML at line 4.*'contact.friction_coefficient' is given twice"):
        load_model(variant)
    assert load_yaml("a: {b: 1}\nc: [1, 2]\n") == {"a": {"b": 1}, "c": [1, 2]}  # ordinary files unchanged


def test_a_number_that_yaml_reads_as_text_gets_a_hint():
    with pytest.raises(ConfigError, match=r"must be of type number \(YAML reads 210e9 as text.*210.0e\+9\)"):
        load_model().replace_value("material.youngs_modulus", "210e9")


def test_run_length_bounds():
    model = TimeDomainModel(load_model(), "n", 160e3, kind="reduced", n_modes=40)
    with pytest.raises(ConfigError, match=r"duration = 1e-09 s: shorter than one time step \(dt = 0.01 s\)"):
        simulate(model, [60.0], duration=1e-9)
    with pytest.raises(ConfigError, match=r"duration = 1e\+13 s: 1e\+15 steps; at most 1e\+08 steps a run"):
        simulate(model, [60.0], duration=1e13)
    with pytest.raises(ConfigError, match=r"dt = 1e-07 s, duration = 100 s: 1e\+09 steps; at most 1e\+08 steps a run"):
        simulate(model, [60.0], duration=100.0, dt=1e-7)
    with pytest.raises(ConfigError, match=r"duration = 500000 s: 200 run\(s\) .* 298 GiB; at most 4 GiB are allowed"):
        simulate(model, np.full(200, 60.0), duration=5e5, output_dt=0.01)


def test_stability_limit_of_a_model_without_lateral_modes():
    """A reduced model that keeps no lateral mode: the limit comes from torsion alone (no IndexError)."""
    model = TimeDomainModel(load_model(), "n", 160e3, kind="reduced", n_modes=40)
    torsion_only = model.stability_limit()
    for f in ("y", "z"):
        fam = model.families[f]
        model.families[f] = _Family(f, fam.dof, fam.P[:, :0], fam.omega[:0])
    limit = model.stability_limit()
    assert np.isfinite(limit) and limit >= torsion_only
    np.testing.assert_allclose(limit, 2.0 / model.families["torsion"].omega.max(), rtol=1e-12)


@pytest.mark.parametrize("content, why", [
    (b'{"figure": "x", "data": {"a": 1', "is not valid JSON (line 1"),
    (b"\xff\xfe\x00binary", "is not text"),
    (b'[1, 2, 3]', "holds a JSON list, not an object"),
    (b'{"figure": "x"}', "lacks the key(s) ['data']"),
])
def test_checks_report_a_broken_baseline_in_one_line(tmp_path, content, why):
    base, figs = tmp_path / "baselines", tmp_path / "figures"
    base.mkdir()
    figs.mkdir()
    (base / "fig_x.json").write_bytes(content)
    problems = checks.check("quick", figures_dir=figs, baselines_dir=base)
    assert len(problems) == 1 and problems[0].startswith("fig_x: baseline") and why in problems[0], problems


def test_checks_report_broken_figure_data_in_one_line(tmp_path):
    base, figs = tmp_path / "baselines", tmp_path / "figures"
    base.mkdir()
    figs.mkdir()
    (base / "fig_x.json").write_text(json.dumps({"figure": "fig_x", "image_size": [1, 1], "data": {"a": 1}}))
    import matplotlib.pyplot as plt

    plt.imsave(figs / "fig_x.png", np.zeros((1, 1)))
    (figs / "fig_x.json").write_text('{"a": ')
    problems = checks.check("quick", figures_dir=figs, baselines_dir=base)
    assert problems == [f"fig_x: figure data {figs / 'fig_x.json'} is not valid JSON (line 1, column 7: Expecting value); "
                        f"rerun its figure"], problems


def test_variant_files_name_what_is_missing(tmp_path):
    no_extends = tmp_path / "a.yaml"
    no_extends.write_text("overrides:\n  contact.friction_coefficient: {value: 0.3, unit: '-', source: x}\n")
    with pytest.raises(ConfigError, match="has 'overrides' but no 'extends'"):
        load_model(no_extends)
    empty = tmp_path / "b.yaml"
    empty.write_text("extends:\noverrides: {}\n")
    with pytest.raises(ConfigError, match="extends is empty"):
        load_model(empty)
    with pytest.raises(ConfigError, match=r"parameter file '': empty"):
        load_model("")


def test_cli_outputs_that_cannot_be_written(tmp_path, capsys):
    from drillstring.cli import main

    assert main(["map", "--profile", "quick", "--out", ""]) == 2
    assert "--out = '': empty" in capsys.readouterr().err
    blocker = tmp_path / "afile"
    blocker.write_text("x")
    assert main(["map", "--profile", "quick", "--out", str(blocker / "map.nc")]) == 2
    assert "is a file, not a folder" in capsys.readouterr().err


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full, a device where every write fails")
def test_cli_output_to_a_full_device_is_one_error():
    with open("/dev/full", "w") as full:
        proc = subprocess.run([sys.executable, "-m", "drillstring.cli", "modal", "--mesh", "n", "--modes", "2"],
                              stdout=full, stderr=subprocess.PIPE, text=True, timeout=300)
    assert proc.returncode == 4 and "cannot write the output" in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr
