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
from drillstring.provenance import ResultFileError, read_dataset, read_npz, write_dataset, write_npz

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

    shard = write_dataset(_small_dataset(), tmp_path / "maps" / "rayleigh" / "shard_000.nc")
    out = tmp_path / "maps" / "map_rayleigh.nc"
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
    path = tmp_path / "modes" / "4n_220kN.npz"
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
    bad = tmp_path / "modes" / "4n_220kN.npz"
    bad.parent.mkdir()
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
    proc = _snakemake(repo, "--config", "size=quick", target)
    assert proc.returncode == 0, proc.stderr[-3000:]
    good = (repo / target).read_bytes()
    shard = repo / "results/quick/maps/rayleigh/shard_000.nc"
    shard.write_bytes(shard.read_bytes()[:1000])
    proc = _snakemake(repo, "--config", "size=quick", target)
    assert proc.returncode != 0
    log = (repo / "logs/quick/maps/rayleigh_gather.log").read_text()
    assert "results/quick/maps/rayleigh/shard_000.nc: not a readable result file" in log and "Traceback" not in log
    assert (repo / target).read_bytes() == good  # the good map is kept
    proc = _snakemake(repo, "--config", "size=quick", target, "--forcerun", "results/quick/maps/rayleigh/shard_000.nc")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert read_dataset(shard).attrs["shard"] == 0
    np.testing.assert_array_equal(read_dataset(repo / target)["severity_index"].values,
                                  read_dataset_from_bytes(good, tmp_path)["severity_index"].values)


def read_dataset_from_bytes(data: bytes, folder: Path):
    path = folder / "copy.nc"
    path.write_bytes(data)
    return read_dataset(path)
