"""The ``drillstring`` command line, run as a separate process."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from drillstring import load_model


def run(*args, timeout=120):
    return subprocess.run(
        [sys.executable, "-m", "drillstring.cli", *args], capture_output=True, text=True, timeout=timeout
    )


@pytest.fixture(scope="module")
def modal_json():
    proc = run("modal", "--mesh", "4n", "--wob", "220", "--json")
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def test_modal_json_dof_and_frequencies(modal_json):
    out = modal_json
    assert out["dof"] == 2000 and type(out["dof"]) is int  # Table 5.2, mesh 4n
    assert out["mesh"] == "4n" and out["wob_kN"] == 220.0
    for key in ("torsional_hz", "lateral_hz"):
        f = out[key]
        assert isinstance(f, list) and len(f) == 50  # --modes default
        assert all(isinstance(v, float) and v > 0 for v in f)
        assert all(a <= b for a, b in zip(f, f[1:])), f"{key} not ascending"
    # docs/model_notes.md §3: first torsional ~0.156 Hz, lowest lateral ~0.05 Hz
    assert out["torsional_hz"][0] == pytest.approx(0.156, rel=0.03)
    assert out["lateral_hz"][0] == pytest.approx(0.05, rel=0.3)
    # each lateral y/z pair listed once: no repeated frequency in the list
    assert all(b - a > 1e-9 * b for a, b in zip(out["lateral_hz"], out["lateral_hz"][1:]))
    assert out["modes_below_threshold"]["y"] > 150


def test_modal_help_lists_every_option():
    proc = run("modal", "--help")
    assert proc.returncode == 0
    for opt in ("--mesh", "--wob", "--modes", "--no-stabilizers", "--config", "--json", "--help"):
        assert opt in proc.stdout, opt
    top = run("--help")
    assert top.returncode == 0 and "modal" in top.stdout and "simulate" in top.stdout


def test_console_script_is_installed():
    exe = Path(sys.executable).with_name("drillstring")  # the venv's bin/drillstring
    assert exe.exists()
    proc = subprocess.run([exe, "modal", "--help"], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0 and "--mesh" in proc.stdout


def test_bad_mesh_exits_2_with_message():
    proc = run("modal", "--mesh", "7x", "--json")
    assert proc.returncode == 2
    assert proc.stdout == ""
    assert "mesh = '7x'" in proc.stderr
    assert "must be 'n', '2n', '3n'" in proc.stderr


def test_buckling_wob_exits_2_with_message():
    proc = run("modal", "--mesh", "n", "--no-stabilizers", "--wob", "220")
    assert proc.returncode == 2
    assert "not positive definite" in proc.stderr and "wob = 220 kN" in proc.stderr


def test_invalid_config_file_exits_2(tmp_path):
    doc = load_model().document
    doc["sections"][1]["length"]["value"] = -5.0
    path = tmp_path / "model.yaml"
    path.write_text(yaml.safe_dump(doc))
    proc = run("modal", "--mesh", "n", "--config", str(path))
    assert proc.returncode == 2
    assert "sections[1].length.value = -5.0: must be > 0" in proc.stderr
