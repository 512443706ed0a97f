"""Integrity of result files (issue 40): outputs are regular files in folders of their own, damaged inputs are
named in one line with the rule that rebuilds them, and every failure of a command is one line with its
documented exit status."""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from drillstring.cli import main
from drillstring.results.files import ResultFileError, read_dataset, read_npz, write_dataset, write_npz

ROOT = Path(__file__).resolve().parents[1]


def run_inprocess(argv, capsys):
    code = main(argv)
    return code, capsys.readouterr().err.strip().splitlines()


def _small_dataset():
    import xarray as xr

    rng = np.random.default_rng(4)
    return xr.Dataset(
        {"severity_index": (("damping", "wob", "rpm"), rng.random((1, 2, 5))),
         "contact_node": (("damping", "wob", "rpm", "x"), rng.integers(-1, 2, (1, 2, 5, 40)).astype(np.int8))},
        coords={"damping": ["rayleigh"], "wob": ("wob", [100.0, 220.0], {"units": "kN"}),
                "rpm": ("rpm", np.linspace(40, 120, 5)), "x": np.linspace(0, 1000, 40)},
        attrs={"parameter_hash": "22b78467aaaaaaaa", "shard": 0, "n_shards": 1, "wall_time_s": 1.0})


# ------------------------------------------------------------------ outputs are regular files (causes 1, 2, 5)
def _special_file(tmp_path, kind: str) -> Path:
    """A fifo or a directory (any user), or a copy of /dev/null (root only: skipped otherwise)."""
    path = tmp_path / kind.replace(" ", "_")
    if kind == "a fifo":
        os.mkfifo(path)
    elif kind == "a directory":
        path.mkdir()
    else:
        try:
            os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
        except PermissionError:
            pytest.skip("creating a device node needs root; the fifo and the folder are checked without it")
    return path


@pytest.mark.parametrize("kind", ["a character device", "a fifo", "a directory"])
def test_an_existing_output_that_is_not_a_regular_file_is_refused(tmp_path, capsys, kind):
    """It was replaced by the map (a device node, as root) after a whole run."""
    path = _special_file(tmp_path, kind)
    before = path.lstat()
    code, err = run_inprocess(["map", "--profile", "quick", "--out", str(path), "--quiet"], capsys)
    assert code == 2 and len(err) == 1 and f"is {kind}, not a regular file" in err[0], err
    after = path.lstat()
    assert (after.st_mode, after.st_ino, after.st_rdev) == (before.st_mode, before.st_ino, before.st_rdev)
    assert not list(tmp_path.glob("*.shards")) and not (tmp_path / "rayleigh").exists()


def test_map_defaults_outside_the_workflows_results_and_cleans_its_scratch(tmp_path):
    """No --out: the map lands in drillstring-out/<profile>/, never results/ (the workflow's); the shards are
    computed in <out>.shards/ and removed, and a foreign file in the former shared scratch folder is untouched."""
    foreign = tmp_path / "drillstring-out" / "quick" / "rayleigh" / "shard_000.nc"
    foreign.parent.mkdir(parents=True)
    foreign.write_bytes(b"another run's shard")
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"), OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-m", "drillstring.cli", "map", "--profile", "quick", "--quiet"],
                          cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env)
    assert proc.returncode == 0, proc.stderr
    out = Path("drillstring-out") / "quick" / "map_rayleigh.nc"
    assert proc.stdout.strip() == str(out)
    assert not (tmp_path / "results").exists()
    assert read_dataset(tmp_path / out).sizes["wob"] == 2
    assert not (tmp_path / "drillstring-out" / "quick" / "map_rayleigh.nc.shards").exists()
    assert foreign.read_bytes() == b"another run's shard"


def test_a_full_disk_is_one_line_with_status_4_and_leaves_no_shard(tmp_path):
    """``map --out`` on a full file system: exit 4 and one line (it was a segfault, 139, with HDF5 tracebacks)."""
    mnt = tmp_path / "full"
    mnt.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)],
                                           capture_output=True).returncode != 0:
        pytest.skip("mounting a small tmpfs needs root; the full-disk path is also covered by test_edges "
                    "(standard output on /dev/full)")
    try:
        (mnt / "fill").write_bytes(b"\0" * 60_000)
        env = dict(os.environ, PYTHONPATH=str(ROOT / "src"), OPENBLAS_NUM_THREADS="1")
        proc = subprocess.run([sys.executable, "-m", "drillstring.cli", "map", "--profile", "quick", "--quiet",
                               "--out", str(mnt / "map.nc")], capture_output=True, text=True, timeout=300, env=env)
        lines = proc.stderr.strip().splitlines()
        assert proc.returncode == 4 and len(lines) == 1 and "No space left on device" in lines[0], proc.stderr[-3000:]
        assert sorted(p.name for p in mnt.iterdir()) == ["fill"]
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


def test_closed_standard_output_is_one_line_with_status_4():
    """``drillstring modal --json >&-``: sys.stdout is None (it was an AttributeError)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    proc = subprocess.run(f"{sys.executable} -m drillstring.cli modal --mesh n --json >&-", shell=True,
                          capture_output=False, stderr=subprocess.PIPE, text=True, timeout=120, env=env)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 4 and len(lines) == 1 and "standard output is closed" in lines[0], proc.stderr


# ------------------------------------------------------------------ damaged inputs are named (causes 3, 4, 9)
def test_a_truncated_shard_is_named_with_the_rule_that_rebuilds_it(tmp_path):
    from drillstring.maps import gather

    run = tmp_path / "results" / "quick"
    shard = write_dataset(_small_dataset(), run / "maps" / "rayleigh" / "shard_000.nc")
    out = run / "maps" / "map_rayleigh.nc"
    out.write_bytes(b"the good map of an earlier run")
    shard.write_bytes(shard.read_bytes()[: shard.stat().st_size // 2])
    with pytest.raises(ResultFileError) as err:
        gather([shard], out=out)
    text = str(err.value)
    assert len(text.splitlines()) == 1 and text.startswith(f"{shard}: not a readable result file")
    assert "rule map_shard rebuilds it" in text and f"--forcerun {shard.as_posix()}" in text
    assert out.read_bytes() == b"the good map of an earlier run"  # nothing written before the inputs are sound


def test_flipped_bits_of_a_shard_are_an_error_or_change_nothing(tmp_path):
    """300 single-bit flips spread over a shard: each one is refused on read, or the values read are the
    written ones (a flip in unused bytes).  Without the content checksum some flips change contact_node."""
    path = write_dataset(_small_dataset(), tmp_path / "shard_000.nc")
    good = path.read_bytes()
    written = read_dataset(path)
    refused = 0
    for k, pos in enumerate(np.linspace(0, len(good) - 1, 300).astype(int)):
        data = bytearray(good)
        data[pos] ^= 1 << (k % 8)
        path.write_bytes(bytes(data))
        try:
            got = read_dataset(path)
        except ResultFileError as exc:
            assert "not a readable result file" in str(exc)
            refused += 1
            continue
        for name in written.variables:
            np.testing.assert_array_equal(got[name].values, written[name].values, err_msg=f"byte {pos}: {name}")
        assert {k: str(v) for k, v in got.attrs.items()} == {k: str(v) for k, v in written.attrs.items()}
    assert refused > 0


def test_a_content_change_behind_a_valid_netcdf_is_refused(tmp_path):
    """A file HDF5 reads without complaint but whose values changed after writing fails its checksum."""
    import h5py

    path = write_dataset(_small_dataset(), tmp_path / "shard_000.nc")
    with h5py.File(path, "r+") as f:
        f["contact_node"][0, 0, 0, 0] = 7
    with pytest.raises(ResultFileError, match="differs from its checksum"):
        read_dataset(path)


@pytest.mark.parametrize("damage", ["truncated", "garbage", "pickled", "bare_npy"])
def test_a_damaged_modes_file_is_one_line_naming_the_rule_modes(tmp_path, damage):
    path = tmp_path / "results" / "paper" / "modes" / "4n_220kN.npz"
    write_npz(path, metadata={"parameter_hash": "x"}, omega=np.arange(1000.0))
    if damage == "truncated":
        path.write_bytes(path.read_bytes()[:300])
    elif damage == "garbage":
        path.write_bytes(os.urandom(2000))
    elif damage == "pickled":
        np.savez(path, metadata=np.array([{"a": 1}], dtype=object))
    else:
        with open(path, "wb") as f:
            np.save(f, np.arange(3.0))
    with pytest.raises(ResultFileError) as err:
        read_npz(path)
    text = str(err.value)
    assert len(text.splitlines()) == 1 and text.startswith(f"{path}: not a readable result file")
    assert "rule modes rebuilds it" in text


def test_a_workflow_job_given_a_garbage_modes_file_stops_in_one_line(tmp_path):
    bad = tmp_path / "results" / "quick" / "modes" / "4n_220kN.npz"
    bad.parent.mkdir(parents=True)
    bad.write_bytes(b"PK\x03\x04 not really a zip archive")
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"), OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-m", "drillstring.workflow", "linear_model", "--profile", "quick",
                           "--modes", str(bad), "--out", str(tmp_path / "o.json")],
                          capture_output=True, text=True, timeout=300, env=env)
    lines = [l for l in proc.stderr.strip().splitlines() if "error" in l]
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert len(lines) == 1 and f"{bad}: not a readable result file" in lines[0] and "rule modes" in lines[0]
    assert not (tmp_path / "o.json").exists()


@pytest.mark.slow
def test_a_truncated_shard_is_rebuilt_and_the_good_map_is_kept(tmp_path):
    """The workflow: truncate a shard of a built map.  The plain rerun fails in the gather, naming the shard,
    and Snakemake restores the map (output flagged ``update``); the rerun the line advises rebuilds the shard
    and the map."""
    sys.path.insert(0, str(ROOT / "tests"))
    from test_workflow import _copy_repo, _snakemake

    repo = _copy_repo(tmp_path / "repo")
    target = "results/quick/maps/map_rayleigh.nc"
    proc = _snakemake(repo, target, "--config", "size=quick")
    assert proc.returncode == 0, proc.stderr[-3000:]
    good = (repo / target).read_bytes()
    shard = repo / "results/quick/maps/rayleigh/shard_000.nc"
    shard.write_bytes(shard.read_bytes()[:1000])
    proc = _snakemake(repo, target, "--config", "size=quick")
    assert proc.returncode != 0
    log = (repo / "logs/quick/maps/rayleigh_gather.log").read_text()
    assert "results/quick/maps/rayleigh/shard_000.nc: not a readable result file" in log and "Traceback" not in log
    assert (repo / target).read_bytes() == good  # the good map is kept
    proc = _snakemake(repo, target, "--forcerun", "results/quick/maps/rayleigh/shard_000.nc", "--config", "size=quick")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert read_dataset(shard).attrs["shard"] == 0
    np.testing.assert_array_equal(read_dataset(repo / target)["severity_index"].values,
                                  read_dataset_from_bytes(good, tmp_path)["severity_index"].values)


def read_dataset_from_bytes(data: bytes, folder: Path):
    path = folder / "copy.nc"
    path.write_bytes(data)
    return read_dataset(path)


# ------------------------------------------------------------------ values that name files (cause 6)
def test_a_converted_weight_on_bit_names_and_computes_the_same_model():
    """49458.0 lbf = 220.000145 kN: the profile rounds it to whole newtons, so the modes file it names
    (4n_220kN.npz, whose rule parses W_ob back from the name) is the W_ob the map computes."""
    import yaml

    from drillstring.config import config_dir, load_profile
    from drillstring.modal import modes_name

    doc = yaml.safe_load((config_dir() / "profiles" / "quick.yaml").read_text())
    doc["wob_reference"] = {"value": 49458.0, "unit": "lbf", "source": "a test"}
    doc["maps"]["wob"] = {"value": [22480.9, 49458.0], "unit": "lbf", "source": "a test"}
    profile = load_profile(doc)
    assert profile["wob_reference"] == 220.0
    for wob_kN in [profile["wob_reference"], *profile["maps.wob"]]:
        name = modes_name("4n", wob_kN * 1e3)
        parsed = float(name.removeprefix("4n_").removesuffix("kN"))  # what rule modes passes as --wob
        assert parsed * 1e3 == wob_kN * 1e3, (name, wob_kN)
    assert modes_name("4n", 1234567.0) == "4n_1234.567kN"  # every digit of a whole-newton W_ob


# ------------------------------------------------------------------ truthful messages (causes 13-16, 18)
def test_round_off_of_a_stiff_spring_is_singular_not_buckling():
    """stabilizers.stiffness 1e20 N/m at W_ob = 0: the negative lowest eigenvalue is round-off (it was reported
    as "wob = 0 kN buckles the string"); a W_ob that does buckle the string is still called buckling."""
    import warnings

    from drillstring import load_model
    from drillstring.fem import BucklingError, DrillString

    params = load_model()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # 1e20 N/m is outside the plausible range: one warning
        stiff = params.replace_value("stabilizers.stiffness", 1e20)
    with pytest.raises(BucklingError, match="numerically singular") as err:
        DrillString(stiff, "n", 0.0)
    assert "buckles" not in str(err.value)
    with pytest.raises(BucklingError, match="wob = 2000 kN buckles the string"):
        DrillString(params, "n", 2000e3, stabilizers=False)


def test_duplicate_reference_frequencies_are_refused_at_load():
    import copy

    from drillstring import load_model
    from drillstring.config import ConfigError

    doc = copy.deepcopy(load_model().document)
    f = doc["damping"]["reference_frequency"]["value"]
    f[2] = f[1]
    repeated = r"damping.reference_frequency.value = .*must be distinct \(repeated: \[26.93\]\)"
    with pytest.raises(ConfigError, match=repeated):
        load_model(doc)


def test_a_nan_in_the_extended_file_is_named_in_that_file(tmp_path):
    """A variant extending a file that holds .nan: the message names that file (it named the variant)."""
    from drillstring import load_model
    from drillstring.config import ConfigError, config_dir

    base = tmp_path / "base.yaml"
    base.write_text((config_dir() / "model.yaml").read_text().replace(
        "gravity: {value: 9.81", "gravity: {value: .nan", 1))
    assert ".nan" in base.read_text()
    variant = tmp_path / "variant.yaml"
    variant.write_text("extends: base.yaml\n"
                       "overrides:\n  stabilizers.stiffness: {value: 1.0e+7, unit: N/m, source: x}\n")
    with pytest.raises(ConfigError) as err:
        load_model(variant)
    assert str(err.value).startswith(f"{base}: gravity.value = nan: must be a finite number"), str(err.value)


@pytest.fixture(scope="module")
def reduced_4n():
    from drillstring import load_model
    from drillstring.timedomain import TimeDomainModel

    return TimeDomainModel(load_model(), "4n", 220e3, kind="reduced")  # what simulate runs by default


def test_the_minimum_duration_advised_is_the_one_that_works(reduced_4n):
    """simulate --duration 0.02 advised >= 0.16 s, which was then refused with >= 0.32 s: the advice used the
    window of the short run, not the configured steady fraction.  Now the advice is the same from any short
    run, is accepted, and one step less is refused."""
    import re

    from drillstring.config import ConfigError
    from drillstring.integrator import simulate

    def advice(duration):
        with pytest.raises(ConfigError, match="must be >=") as err:
            reduced_4n.regime(simulate(reduced_4n, [40.0], duration=duration))
        return float(re.search(r"must be >= ([0-9.e+-]+) s", str(err.value)).group(1))

    dt = reduced_4n.params.analysis["time_step_reduced"]
    need = advice(0.02)
    assert advice(0.05) == need and advice(need - dt) == need
    reduced_4n.regime(simulate(reduced_4n, [40.0], duration=need))  # accepted
    for longer in (need + dt, need + 2 * dt, need + 7 * dt):
        reduced_4n.regime(simulate(reduced_4n, [40.0], duration=longer))


def test_an_output_interval_that_is_not_a_multiple_of_dt_is_refused(reduced_4n):
    """maps.output_interval 0.015 s with dt = 0.01 s was rounded to 0.02 s silently."""
    from drillstring.config import ConfigError
    from drillstring.integrator import simulate

    with pytest.raises(ConfigError, match=r"output_dt = 0.015 s .*not a whole multiple of dt = 0.01 s"):
        simulate(reduced_4n, [40.0], duration=1.0, output_dt=0.015)
    res = simulate(reduced_4n, [40.0], duration=1.0, output_dt=0.03)
    assert res.t[1] - res.t[0] == pytest.approx(0.03)


# ------------------------------------------------------------------ progress on long work (cause 20)
def test_a_long_simulate_reports_progress_with_rate_and_time_left():
    """``simulate --duration 10000`` printed nothing for hours; the callback simulate calls every 1000 steps
    now prints the simulated time, its rate and the time left (nothing during the first seconds)."""
    import io
    import re

    from drillstring.cli import Progress

    out = io.StringIO()
    progress = Progress(100.0, after=0.0, interval=0.0, stream=out)
    progress.t0 -= 10.0  # 10 s of wall have passed
    progress(2500, 10000)  # a quarter of the run: 25 s simulated in 10 s
    line = out.getvalue().strip()
    assert re.fullmatch(r"simulate: 25 of 100 s simulated \(25 %\), 2\.5 s per s of wall, about 30 s left", line), line
    quiet = io.StringIO()
    Progress(100.0, stream=quiet)(2500, 10000)  # a run that has just started says nothing yet
    assert quiet.getvalue() == ""


# ------------------------------------------------------------------ the figure checks on bad files (causes 10, 11, 17)
BASELINES = ROOT / "tests" / "baselines" / "quick"
MAP_FIGURE = "fig_5_14_map_rayleigh"


def _figures_folder(folder: Path, names) -> Path:
    """A figures folder as the workflow writes it, made from the committed baselines."""
    import json

    from PIL import Image

    folder.mkdir(parents=True, exist_ok=True)
    for name in names:
        doc = json.loads((BASELINES / f"{name}.json").read_text())
        (folder / f"{name}.json").write_text(json.dumps({"metadata": {"figure": name}, **doc["data"]}))
        Image.new("RGB", tuple(doc["image_size"]), "white").save(folder / f"{name}.png")
    return folder


@pytest.mark.parametrize("content, why", [('{"figure": "x", "data": {', "is not valid JSON"),
                                          ("[1, 2]", "holds a JSON list, not an object")])
def test_explain_on_a_bad_baseline_is_one_line(tmp_path, capsys, content, why):
    from drillstring import checks

    folder = tmp_path / "baselines"
    folder.mkdir()
    shutil.copy(BASELINES / f"{MAP_FIGURE}.json", folder)
    (folder / "fig_bad.json").write_text(content)
    assert checks.main(["--profile", "quick", "--explain", "--baselines-dir", str(folder)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "fig_bad.json" in err[0] and why in err[0] and "--update" in err[0], err


@pytest.mark.parametrize("damage, expected", [
    ("truncated json", "is not valid JSON"),
    ("missing png", "does not open"),
    ("not a png", "does not open"),
    ("baselines under a file", "cannot write the baselines"),
])
def test_update_on_bad_figure_files_is_one_line_and_writes_nothing(tmp_path, capsys, damage, expected):
    from drillstring import checks

    names = ["fig_5_2_natural_frequencies", MAP_FIGURE]
    figures = _figures_folder(tmp_path / "figures", names)
    out = tmp_path / "baselines"
    if damage == "truncated json":
        path = figures / f"{MAP_FIGURE}.json"
        path.write_text(path.read_text()[:200])
    elif damage == "missing png":
        (figures / f"{MAP_FIGURE}.png").unlink()
    elif damage == "not a png":
        (figures / f"{MAP_FIGURE}.png").write_text("not an image")
    else:
        (tmp_path / "afile").write_text("")
        out = tmp_path / "afile" / "baselines"
    assert checks.main(["--profile", "quick", "--update", "--figures-dir", str(figures),
                        "--baselines-dir", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and expected in err[0], err
    assert damage == "baselines under a file" or MAP_FIGURE in err[0]
    assert not out.exists()  # every input was read before anything was written


def test_update_into_a_read_only_file_system_is_one_line(tmp_path, capsys):
    from drillstring import checks

    out = tmp_path / "ro"
    out.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=64k", "tmpfs", str(out)],
                                           capture_output=True).returncode != 0:
        pytest.skip("a read-only mount needs root (root writes through permissions); test_update_on_bad_figure_"
                    "files_is_one_line_and_writes_nothing covers a folder that cannot be made")
    try:
        figures = _figures_folder(tmp_path / "figures", [MAP_FIGURE])
        assert checks.main(["--profile", "quick", "--update", "--figures-dir", str(figures),
                            "--baselines-dir", str(out)]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "cannot write the baselines" in err[0] and "Read-only file system" in err[0], err
    finally:
        subprocess.run(["umount", str(out)], check=False)


def test_a_two_d_quantity_that_changed_shape_is_said_so():
    """A map whose rows no longer have one length: "changed shape", not "is new; regenerate the baselines"."""
    import json

    from drillstring.checks import compare

    baseline = json.loads((BASELINES / f"{MAP_FIGURE}.json").read_text())
    data = json.loads(json.dumps(baseline["data"]))
    rows = data["severity_index"]
    assert len(rows) >= 2 and len({len(r) for r in rows}) == 1
    rows[-1] = rows[-1][:-1]  # one row a cell short
    problems = compare(MAP_FIGURE, data, baseline)
    assert len(problems) == 1 and "quantity 'severity_index' changed shape: baseline (" in problems[0], problems
    assert "is new" not in problems[0]


# ------------------------------------------------------------------ the workflow's configuration (cause 12)
def test_an_unknown_identification_candidate_stops_the_workflow_in_one_line(tmp_path):
    import yaml

    sys.path.insert(0, str(ROOT / "tests"))
    from test_workflow import _copy_repo, _snakemake

    repo = _copy_repo(tmp_path / "repo")
    doc = yaml.safe_load((repo / "config/profiles/quick.yaml").read_text())
    doc["profile"] = {**doc["profile"], "value": "bad"} if isinstance(doc["profile"], dict) else "bad"
    doc["identification"]["candidates"]["value"] = ["nope-k1"]
    (repo / "config/profiles/bad.yaml").write_text(yaml.safe_dump(doc))
    proc = _snakemake(repo, "-n", "--config", "size=bad")
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == 2 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert lines[-1].startswith("snakemake: error: config/profiles/bad.yaml: identification.candidates: ['nope-k1'] "
                                "unknown"), lines[-3:]


def test_a_json_result_carries_a_checksum_verified_on_read(tmp_path):
    """write_json stamps the data's SHA-256; an edited number or a truncated file is refused by read_json and
    by result_stamp (what every figure runs on its inputs), naming the file."""
    from drillstring.results.files import read_json, write_json
    from drillstring.results import result_stamp

    path = write_json(tmp_path / "linear_model.json", {"omega_1_rad_s": 0.314, "xi": [0.4, float("nan")],
                                                      "damping": {"b1": 1e-3, 7: "seven"}}, {"parameter_hash": "h"})
    doc = read_json(path)
    assert doc["omega_1_rad_s"] == 0.314 and result_stamp(path)["parameter_hash"] == "h"
    path.write_text(path.read_text().replace("0.314", "0.315"))
    with pytest.raises(ResultFileError, match="differs from its checksum"):
        result_stamp(path)
    path.write_text(path.read_text()[:40])
    with pytest.raises(ResultFileError) as err:
        read_json(path)
    assert str(err.value).startswith(f"{path}: not a readable result file (JSONDecodeError")


# ------------------------------------------------------------------ rerun on the parameters (issue item 8)
@pytest.mark.slow
def test_a_comment_edit_of_the_model_reruns_nothing_and_a_value_edit_reruns_its_readers(tmp_path):
    sys.path.insert(0, str(ROOT / "tests"))
    from test_workflow import _copy_repo, _snakemake

    repo = _copy_repo(tmp_path / "repo")
    target = "results/quick/linear_model.json"
    proc = _snakemake(repo, target, "--config", "size=quick")
    assert proc.returncode == 0, proc.stderr[-3000:]

    def planned():
        dry = _snakemake(repo, target, "-n", "--config", "size=quick")
        assert dry.returncode == 0, dry.stderr[-2000:]
        return dry.stdout + dry.stderr

    model = repo / "config" / "model.yaml"
    text = model.read_text()
    model.write_text("# a comment changes the bytes, not the values\n" + text)
    assert "Nothing to be done" in planned()
    model.write_text(text.replace("youngs_modulus: {value: 210.0e+9, unit: Pa",
                                  "youngs_modulus: {value: 210, unit: GPa"))
    assert model.read_text() != text and "Nothing to be done" in planned()  # the same hash in other units
    model.write_text(text.replace("youngs_modulus: {value: 210.0e+9", "youngs_modulus: {value: 200.0e+9"))
    assert model.read_text() != text
    out = planned()
    assert "rule linear_model:" in out and "rule modes:" in out, out[-2000:]


def test_a_refusal_crosses_a_process_boundary():
    """A ResultFileError raised in a worker (a process pool of shards) pickles and unpickles to the same line."""
    import pickle

    err = ResultFileError("results/paper/maps/rayleigh/shard_003.nc", "differs from its checksum")
    back = pickle.loads(pickle.dumps(err))
    assert type(back) is ResultFileError and str(back) == str(err)
    assert back.path == err.path and back.reason == err.reason
