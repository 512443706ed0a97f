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
    """``python -m drillstring ARGS`` (the package's ``__main__``, the command line's front door)."""
    return subprocess.run(
        [sys.executable, "-m", "drillstring", *args], capture_output=True, text=True, timeout=timeout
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
    assert top.stdout.startswith("usage: drillstring ")
    bare = run()  # no command: one line naming what is missing, exit status 2
    assert bare.returncode == 2 and bare.stderr.count("\n") == 1 and "required: command" in bare.stderr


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


# ------------------------------------------------------------------ bad input: one line, exit status 2
def run_inprocess(argv, capsys):
    """Run the CLI in this process (fast); returns (exit status, stderr lines)."""
    from drillstring.cli import main

    try:
        code = main(argv)
    except SystemExit as exc:  # argparse
        code = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    return code, err


@pytest.mark.parametrize("argv, expected", [
    (["simulate", "--dt", "0"], "--dt = '0': must be a finite float > 0"),
    (["simulate", "--dt", "-0.01"], "--dt = '-0.01': must be a finite float > 0"),
    (["simulate", "--dt", "nan"], "--dt = 'nan': must be a finite float > 0"),
    (["simulate", "--wob", "-5"], "--wob = '-5': must be a finite number >= 0"),
    (["simulate", "--rpm", "0"], "--rpm = '0': must be a finite float > 0"),
    (["simulate", "--duration", "0"], "--duration = '0': must be a finite float > 0"),
    (["simulate", "--modes", "0"], "--modes = '0': must be a finite int > 0"),
    (["simulate", "--mesh", "n", "--modes", "3", "--duration", "1"], "n_modes = 3 (--modes, or analysis.reduced_modes): keeps no torsional mode"),
    (["simulate", "--model", "simplified", "--modes", "10"], "--modes = 10: applies to --model reduced only"),
    (["simulate", "--mesh", "n", "--modes", "30", "--duration", "0.05"], "duration = 0.05 s: its steady window"),
    (["simulate", "--mesh", "n", "--duration", "1"], "dt = 0.01 s is unstable for the reduced model"),
    (["modal", "--mesh", "1000n"], "mesh = '1000n': 100000 elements; the dense modal analysis would need"),
    (["modal", "--mesh", "4x"], "mesh = '4x': must be 'n', '2n', '3n'"),
    (["modal", "--modes", "-1"], "--modes = '-1': must be a finite int > 0"),
])
def test_bad_option_gives_one_line_and_status_2(argv, expected, capsys):
    code, err = run_inprocess(argv, capsys)
    assert code == 2, err
    assert len(err) == 1 and expected in err[0], err
    assert "Traceback" not in err[0]


def test_bad_config_files_give_one_line(tmp_path, capsys):
    bad_yaml = tmp_path / "bad.yaml"
    bad_yaml.write_text("material: [1, 2\n")
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(bytes(range(256)) * 4)
    not_mapping = tmp_path / "list.yaml"
    not_mapping.write_text("- 1\n- 2\n")
    cases = {
        str(bad_yaml): "invalid YAML at line 2",
        str(tmp_path): "is not a file",
        str(binary): "is not text",
        str(not_mapping): "must be a mapping of parameters",
        str(tmp_path / "missing.yaml"): "does not exist",
    }
    for path, expected in cases.items():
        code, err = run_inprocess(["modal", "--mesh", "n", "--config", path], capsys)
        assert code == 2 and len(err) == 1 and expected in err[0], (path, err)


def test_unwritable_map_output_is_refused_before_computing(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    for out in (blocker / "map.nc", tmp_path):
        code, err = run_inprocess(["map", "--profile", "quick", "--out", str(out), "--quiet"], capsys)
        assert code == 2 and len(err) == 1 and f"--out = {str(out)!r}" in err[0], err
    assert not (tmp_path / "rayleigh").exists()  # nothing computed, nothing half-written


def test_closed_pipe_ends_quietly():
    """``drillstring modal | head -1``: no BrokenPipeError traceback when the reader goes away."""
    proc = subprocess.Popen([sys.executable, "-m", "drillstring.cli", "modal", "--mesh", "n", "--modes", "2000"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # the reader is gone before anything is printed
    err = proc.stderr.read().decode()
    proc.wait(timeout=120)
    assert "Traceback" not in err and "BrokenPipe" not in err, err
    assert proc.returncode == 1


def test_workflow_step_reports_a_bad_model_file_in_one_line(tmp_path):
    bad = tmp_path / "m.yaml"
    bad.write_text("gravity: {value: .nan, unit: m/s^2, source: x}\n")
    proc = subprocess.run([sys.executable, "-m", "drillstring.workflow", "linear_model", "--profile", "quick",
                           "--config", str(bad), "--out", str(tmp_path / "o.json")],
                          capture_output=True, text=True, timeout=120)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and "gravity.value = nan: must be a finite number" in proc.stderr, proc.stderr
    assert not any("Traceback" in l for l in lines) and not (tmp_path / "o.json").exists()


@pytest.mark.parametrize("args, expected", [
    (["map_shard", "--damping", "bogus"], "argument --damping: invalid choice: 'bogus'"),
    (["time_history_full", "--case", "bogus"], "argument --case: invalid choice: 'bogus'"),
    (["time_history_full", "--model", "bogus"], "argument --model: invalid choice: 'bogus'"),
    (["identification_candidate", "--candidate", "nope-k1"], "candidate = 'nope-k1': unknown; candidates are"),
    (["linear_model", "--study", "config/identification.yaml"], "--study applies to the identification and sensitivity steps"),
])
def test_workflow_step_options_are_checked(tmp_path, args, expected):
    proc = subprocess.run([sys.executable, "-m", "drillstring.workflow", *args, "--profile", "quick",
                           "--out", str(tmp_path / "o.json")], capture_output=True, text=True, timeout=120)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and expected in proc.stderr and len(lines) == 1, proc.stderr
    assert not (tmp_path / "o.json").exists()


# ------------------------------------------------------------------ simulate
def _cli_simulate(*args, timeout=240):
    """The installed console script (else ``python -m drillstring.cli``) on one BLAS thread."""
    import os

    exe = Path(sys.executable).with_name("drillstring")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "drillstring.cli"]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    return subprocess.run(cmd + list(args), capture_output=True, text=True, timeout=timeout, env=env)


def test_cli_simulate_json():
    proc = _cli_simulate("simulate", "--wob", "220", "--rpm", "40", "--damping", "rayleigh", "--model", "reduced",
                         "--duration", "5", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    types = {"severity_index": float, "severe": bool, "whirl_frequency_hz": float, "backward_whirl": bool,
             "contact": bool, "max_radial_over_clearance": float, "wall_time_s": float}
    for key, typ in types.items():
        assert key in out, key
        assert type(out[key]) is typ, (key, out[key])
    assert out["severity_index"] >= 0 and out["max_radial_over_clearance"] >= 0 and out["wall_time_s"] > 0
    assert out["severe"] is (out["severity_index"] > 0.8)
    assert out["backward_whirl"] is (out["whirl_frequency_hz"] < 0)
    assert out["contact"] is (out["max_radial_over_clearance"] > 1)
    assert out["dt"] == 0.01 and out["rpm"] == 40 and out["wob_kN"] == 220


def test_cli_simulate_torsion_locked_has_no_severity():
    """--torsion locked holds every torsion DOF at Omega t: S is exactly 0 (the default is free)."""
    args = ("simulate", "--wob", "220", "--rpm", "60", "--mesh", "n", "--modes", "60", "--duration", "5", "--json")
    locked, free = (_cli_simulate(*args, *extra) for extra in (("--torsion", "locked"), ()))
    assert locked.returncode == 0 and free.returncode == 0, (locked.stderr, free.stderr)
    locked, free = json.loads(locked.stdout), json.loads(free.stdout)
    assert locked["torsion"] == "locked" and locked["severity_index"] == 0.0
    assert free["torsion"] == "free" and free["severity_index"] > 0.1  # the start-up of the torsion (0.37)


def test_cli_energy_windows_close():
    """drillstring energy: the windows of the balance, each closing to round-off (tests/test_torque_budget.py)."""
    proc = _cli_simulate("energy", "--wob", "220", "--rpm", "60", "--mesh", "n", "--modes", "60", "--duration", "10",
                         "--bin", "4", "--json")
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["windows"] and out["windows"][-1]["t1"] == pytest.approx(10.0, abs=0.02)
    for w in out["windows"]:
        assert abs(w["residual_J"]) < 1e-9 * w["work_scale_J"] and w["severity_index"] >= 0


def test_cli_mechanisms_writes_its_points_and_refuses_a_missing_map(tmp_path):
    out = tmp_path / "mech.json"
    proc = _cli_simulate("mechanisms", "--profile", "quick", "--wob", "220", "--rpm", "60", "--duration", "3",
                         "--out", str(out), "--quiet")
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(out.read_text())
    assert doc["counts"]["points"] == 1 and doc["metadata"]["profile"] == "quick" and "points" in doc
    proc = _cli_simulate("mechanisms", "--map", str(tmp_path / "none.nc"), "--out", str(out))
    assert proc.returncode == 2 and proc.stderr.count("\n") == 1 and "no such file" in proc.stderr


def test_cli_unstable_dt_fails_with_message():
    proc = _cli_simulate("simulate", "--mesh", "n", "--modes", "100", "--duration", "1", "--dt", "1")
    assert proc.returncode != 0
    assert "unstable" in proc.stderr
    assert proc.stdout == ""
