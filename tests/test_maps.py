"""Dynamic maps (Sec. 5.3.3): shards, divergence flags, the single-point CLI, gather, the file format.

Every map here uses a tiny profile derived from ``quick``: W_ob = 100 and 220 kN,
40 and 80 rpm, 3 s of simulated time, so that the module stays well under a minute.
The reference for each check is something the map code does not compute itself:
the same grid split differently, the ``drillstring simulate`` command run as a
separate process, a batch with the destabilised member replaced by a normal one,
and plain xarray in a process that never imports this package.
"""

from __future__ import annotations

import copy
import datetime as dt
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from drillstring import load_model
from drillstring import integrator
from drillstring.config import load_profile, parameter_hash
from drillstring.maps import VARIABLES, ShardError, gather, grid, run_shard, write_dataset
from drillstring.regimes import identify
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel

WOB_KN = [100.0, 220.0]
RPM = [40.0, 80.0]
DURATION_S = 3.0
POINT = (220.0, 40.0)  # (kN, rpm): the stick-slip condition of Fig. 5.12
DESTABILISING_DAMPING = -100.0  # 1/s on every lateral mode: grows like exp(50 t), flagged at the first check


pytestmark = pytest.mark.usefixtures("one_blas_thread")


@pytest.fixture(scope="module")
def params():
    return load_model()


def tiny_profile(wob=WOB_KN, rpm=RPM, duration=DURATION_S, wob_per_shard=1, name="tiny"):
    doc = copy.deepcopy(load_profile("quick").document)
    doc["profile"] = name
    maps = doc["maps"]
    maps["wob"]["value"] = list(wob)
    maps["rpm"]["value"] = list(rpm)
    maps["duration"]["value"] = float(duration)
    maps["wob_per_shard"]["value"] = int(wob_per_shard)
    return load_profile(doc)


@pytest.fixture(scope="module")
def profile():
    return tiny_profile()


@pytest.fixture(scope="module")
def shard_files(params, profile, tmp_path_factory):
    """One shard per W_ob (wob_per_shard = 1), written to disk as the workflow does."""
    folder = tmp_path_factory.mktemp("shards")
    g = grid(profile)
    assert g.n_shards == len(WOB_KN)
    files = [folder / f"shard_{i:03d}.nc" for i in range(g.n_shards)]
    for i, f in enumerate(files):
        run_shard(params, profile, "rayleigh", i, out=f, progress=False)
    return files


@pytest.fixture(scope="module")
def sharded_map(shard_files, tmp_path_factory):
    out = tmp_path_factory.mktemp("map") / "map_rayleigh.nc"
    return gather(shard_files, out=out), out


@pytest.fixture(scope="module")
def model_220(params, profile):
    return TimeDomainModel(params, profile["mesh.simulation"], POINT[0] * 1e3, kind="reduced")


def equal_nan(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind == "f" or b.dtype.kind == "f":
        return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)
    return np.array_equal(a, b)


# ------------------------------------------------------------------ 1. shard invariance
def test_map_does_not_depend_on_the_shard_split(params, profile, sharded_map):
    """Each W_ob row is one batched call whichever shard holds it: 2 shards and 1 shard agree bit for bit."""
    many, _ = sharded_map
    one = run_shard(params, profile, "rayleigh", 0, wob_per_shard=len(WOB_KN), progress=False)
    assert one.attrs["n_shards"] == 1 and int(many.attrs["n_shards"]) == len(WOB_KN)
    assert many.sizes == one.sizes
    assert {k: many.sizes[k] for k in ("damping", "wob", "rpm")} == {"damping": 1, "wob": len(WOB_KN), "rpm": len(RPM)}
    np.testing.assert_array_equal(many["wob"], WOB_KN)
    np.testing.assert_array_equal(one["rpm"], RPM)
    for k in VARIABLES:
        assert many[k].dtype == one[k].dtype == np.dtype(VARIABLES[k][0]), k
        assert equal_nan(many[k].values, one[k].values), (k, many[k].values, one[k].values)
    # the grid was really simulated: a finite index everywhere, no divergence
    assert np.isfinite(many["severity_index"]).all() and (many["diverged"] == 0).all()
    # int8 flags carry 0/1 where known
    for k in ("severe", "backward_whirl", "contact"):
        assert set(np.unique(many[k].values)) <= {0, 1}, k


# ------------------------------------------------------------------ 2. divergence
def _lateral_damping_batch(model, n_members, destabilised=()):
    """Full modal damping matrices of the Rayleigh law; members in ``destabilised`` get -100/s on every mode."""
    n = model.families["y"].n
    good = np.diag(model.lateral_modal_damping("rayleigh"))
    batch = np.stack([good] * n_members)
    for i in destabilised:
        batch[i] = DESTABILISING_DAMPING * np.eye(n)
    return batch


def test_destabilised_member_is_flagged_and_the_others_are_untouched(params, model_220):
    """A negative-definite damping matrix in one member: that member diverges, the batch survives."""
    rpm = [40.0, 60.0, 80.0]
    kw = dict(duration=DURATION_S, on_divergence="flag")
    with np.errstate(all="ignore"):
        bad = simulate(model_220, rpm, "rayleigh", lateral_modal_damping=_lateral_damping_batch(model_220, 3, [1]),
                       **kw)
    ref = simulate(model_220, rpm, "rayleigh", lateral_modal_damping=_lateral_damping_batch(model_220, 3), **kw)
    assert bad.diverged.tolist() == [False, True, False]
    assert not ref.diverged.any()
    assert 0 < bad.diverged_time[1] < DURATION_S and np.isnan(bad.diverged_time[[0, 2]]).all()
    reg = identify(bad, params.analysis["severity_threshold"], model_220.R_o[model_220.obs_node])
    for k in ("severity_index", "whirl_frequency_hz", "max_radial_over_clearance"):
        assert np.isnan(getattr(reg, k)[1]), k
    assert np.isnan(bad.bit_speed[1]).all() and np.isnan(bad.v_obs[1]).all()
    # the same batch size and slot order, so the other members must be bit-identical
    for k in ("bit_speed", "v_obs", "w_obs", "radial_ratio_max", "steady_bit_speed_max", "steady_bit_speed_min",
              "steady_radial_ratio_max", "contact_steady"):
        assert equal_nan(getattr(bad, k)[[0, 2]], getattr(ref, k)[[0, 2]]), k
    assert np.isfinite(ref.bit_speed).all() and np.abs(ref.v_obs).max() > 1e-4  # lateral families excited


def test_every_member_is_either_finite_or_flagged(params, model_220):
    """Invariant of a map point: finite indicators, or diverged with NaN indicators — never a mixture.

    Destabilising damping of several strengths in one batch, 3 s at 40 rpm. Observed
    with the code of this commit: at -10/s the member passes the 1 km check only after
    the last check (t = 2 s), turns NaN by the end and is reported as not diverged with
    a whirl frequency; at -20 and -30/s it is flagged, frozen at rest, grows again in
    the steady window and keeps a finite ``max_radial_over_clearance`` (1e3-1e8).
    """
    strengths = [0.0, -10.0, -20.0, -30.0, -100.0]
    n = model_220.families["y"].n
    good = np.diag(model_220.lateral_modal_damping("rayleigh"))
    batch = np.stack([good if c == 0 else c * np.eye(n) for c in strengths])
    with np.errstate(all="ignore"):
        res = simulate(model_220, [POINT[1]] * len(strengths), "rayleigh", duration=DURATION_S,
                       lateral_modal_damping=batch, on_divergence="flag")
    reg = identify(res, params.analysis["severity_threshold"], model_220.R_o[model_220.obs_node])
    # both branches of the invariant are exercised: the undamped-law member is not flagged, -100/s is
    assert not reg.diverged[0] and reg.diverged[-1], reg.diverged
    problems = []
    for i, c in enumerate(strengths):
        values = {k: float(getattr(reg, k)[i]) for k in ("severity_index", "whirl_frequency_hz",
                                                        "max_radial_over_clearance")}
        finite = [k for k, v in values.items() if np.isfinite(v)]
        if reg.diverged[i] and finite:
            problems.append(f"damping {c:g}/s: flagged diverged but {finite} finite: {values}")
        if not reg.diverged[i] and len(finite) < len(values):
            problems.append(f"damping {c:g}/s: not flagged diverged but {values}")
    assert not problems, "\n".join(problems)


def test_run_shard_records_a_diverged_point(params, profile, shard_files, monkeypatch):
    """run_shard marks a point whose integration diverges; the other points of the row are unchanged.

    ``drillstring.integrator.simulate`` is wrapped so that the member at (220 kN, 40 rpm)
    gets a strongly negative lateral damping (a per-member damping law, so the other
    members keep the diagonal path of the real map and must be bit-identical).
    """
    import xarray as xr

    real = integrator.simulate

    def destabilised(model, rpm, damping="rayleigh", *args, **kwargs):
        if model.wob != POINT[0] * 1e3:
            return real(model, rpm, damping, *args, **kwargs)
        normal = model.lateral_modal_damping
        model.lateral_modal_damping = lambda name, *family: (
            np.full_like(normal("rayleigh", *family), DESTABILISING_DAMPING) if name == "custom"
            else normal(name, *family))
        names = ["custom" if r == POINT[1] else damping for r in np.atleast_1d(rpm)]
        with np.errstate(all="ignore"):
            return real(model, rpm, names, *args, **kwargs)

    monkeypatch.setattr(integrator, "simulate", destabilised)
    i_wob = WOB_KN.index(POINT[0])
    got = run_shard(params, profile, "rayleigh", i_wob, progress=False)
    with xr.open_dataset(shard_files[i_wob], engine="h5netcdf") as f:
        want = f.load()
    j = RPM.index(POINT[1])
    others = [r for r in range(len(RPM)) if r != j]
    assert got["diverged"].values[0, 0].tolist() == [1 if r == j else 0 for r in range(len(RPM))]
    for k in VARIABLES:
        if k == "diverged":
            continue
        value = got[k].values[0, 0, j]
        if VARIABLES[k][0] == "int8":
            assert value == -1, (k, value)  # unknown
        else:
            assert np.isnan(value), (k, value)
        assert equal_nan(got[k].values[0, 0, others], want[k].values[0, 0, others]), k


# ------------------------------------------------------------------ 3. one map point = drillstring simulate
def test_map_point_equals_the_simulate_command(params, profile, sharded_map):
    ds, _ = sharded_map
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
    proc = subprocess.run(
        [sys.executable, "-m", "drillstring.cli", "simulate", "--wob", f"{POINT[0]:g}", "--rpm", f"{POINT[1]:g}",
         "--damping", "rayleigh", "--model", "reduced", "--mesh", profile["mesh.simulation"],
         "--duration", f"{profile['maps.duration']:g}", "--json"],
        capture_output=True, text=True, timeout=120, env=env)
    assert proc.returncode == 0, proc.stderr
    cli = json.loads(proc.stdout)
    point = ds.sel(damping="rayleigh", wob=POINT[0], rpm=POINT[1])
    assert cli["parameter_hash"] == ds.attrs["parameter_hash"]
    assert cli["severity_index"] == pytest.approx(float(point["severity_index"]), rel=1e-3)
    assert cli["max_radial_over_clearance"] == pytest.approx(float(point["max_radial_over_clearance"]), rel=1e-3)
    # one bin of the whirl spectrum of the steady window (last 20 %, recorded every output_interval)
    n_steady = int(round(params.analysis["steady_state_fraction"] * profile["maps.duration"]
                         / profile["maps.output_interval"])) + 1
    bin_hz = 1.0 / (n_steady * profile["maps.output_interval"])
    assert abs(cli["whirl_frequency_hz"] - float(point["whirl_frequency_hz"])) <= bin_hz * (1 + 1e-9)
    assert not cli["diverged"] and int(point["diverged"]) == 0
    # a flag is compared exactly unless its indicator sits within the tolerance of the threshold
    threshold = params.analysis["severity_threshold"]
    compared = []
    if abs(cli["severity_index"] - threshold) > 1e-3 * threshold:
        assert cli["severe"] is bool(point["severe"] == 1)
        compared.append("severe")
    if abs(cli["max_radial_over_clearance"] - 1.0) > 1e-3:
        assert cli["contact"] is bool(point["contact"] == 1)
        compared.append("contact")
    # backward whirl is a negative whirl frequency, and the map's lies within one bin of the command's: the
    # sign is shared when the command's is at least one bin above zero or more than one bin below
    f = cli["whirl_frequency_hz"]
    if f >= bin_hz * (1 - 1e-9) or f < -bin_hz * (1 + 1e-9):
        assert cli["backward_whirl"] is bool(point["backward_whirl"] == 1)
        compared.append("backward_whirl")
    # at this point no indicator sits on its threshold: every flag is compared
    assert compared == ["severe", "contact", "backward_whirl"], (compared, cli)


# ------------------------------------------------------------------ 4. gather refuses bad shard sets
def test_gather_refuses_a_missing_shard(shard_files, tmp_path):
    with pytest.raises(ShardError, match=r"shards \[1\] are missing"):
        gather(shard_files[:1])
    absent = tmp_path / "shard_001.nc"
    with pytest.raises(ShardError) as exc:
        gather([shard_files[0], absent])
    assert str(absent) in str(exc.value) and "missing" in str(exc.value)
    with pytest.raises(ShardError, match="no shard files"):
        gather([])


@pytest.mark.parametrize("key, value", [("parameter_hash", "0123456789abcdef"), ("profile", "paper"),
                                        ("profile_hash", "fedcba9876543210"), ("torsion", "locked")])
def test_gather_refuses_a_foreign_shard(shard_files, tmp_path, key, value):
    import xarray as xr

    with xr.open_dataset(shard_files[1], engine="h5netcdf") as f:
        foreign = f.load()
    assert str(foreign.attrs[key]) != value
    foreign.attrs[key] = value
    path = write_dataset(foreign, tmp_path / "shard_001_foreign.nc")
    with pytest.raises(ShardError) as exc:
        gather([shard_files[0], path])
    msg = str(exc.value)
    assert str(path) in msg and key in msg and value in msg and "foreign" in msg, msg


def test_a_torsion_locked_shard_has_no_severity(params, profile):
    """torsion = 'locked' (drillstring map --torsion locked): S = 0 at every point, recorded in the attributes."""
    ds = run_shard(params, profile, "rayleigh", 1, progress=False, torsion="locked")
    assert ds.attrs["torsion"] == "locked"
    assert np.all(ds["severity_index"].values == 0.0) and np.all(ds["severe"].values == 0)


def test_gather_records_every_code_version(shard_files, tmp_path):
    """Shards from two code versions are gathered, and the map names both versions."""
    import xarray as xr

    with xr.open_dataset(shard_files[1], engine="h5netcdf") as f:
        other = f.load()
    original = str(other.attrs["code_version"])
    other.attrs["code_version"] = "another-commit"
    path = write_dataset(other, tmp_path / "shard_001_other_code.nc")
    ds = gather([shard_files[0], path])
    assert set(ds.attrs["code_version"].split(",")) == {original, "another-commit"}


# ------------------------------------------------------------------ 5. the file format
def test_map_file_opens_with_plain_xarray(params, profile, sharded_map):
    """The map is self-describing: a process that never imports drillstring can read it."""
    _, path = sharded_map
    script = (
        "import json, sys\n"
        "import xarray as xr\n"
        "with xr.open_dataset(sys.argv[1], engine='h5netcdf') as ds:\n"
        "    out = {'dims': {k: list(v.dims) for k, v in ds.data_vars.items()},\n"
        "           'dtypes': {k: str(v.dtype) for k, v in ds.data_vars.items()},\n"
        "           'coords': {k: ds[k].values.tolist() for k in ('damping', 'wob', 'rpm')},\n"
        "           'attrs': {k: str(v) for k, v in ds.attrs.items()}}\n"
        "assert not any(m.split('.')[0] == 'drillstring' for m in sys.modules), 'drillstring was imported'\n"
        "print(json.dumps(out))\n"
    )
    proc = subprocess.run([sys.executable, "-c", script, str(path)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert set(out["dims"]) == set(VARIABLES) | {"contact_node", "linear_radial_over_clearance"}
    assert out["dtypes"].pop("linear_radial_over_clearance") == "float64"
    assert out["dims"].pop("linear_radial_over_clearance") == ["damping", "wob", "rpm"]
    assert out["dims"].pop("contact_node") == ["damping", "wob", "rpm", "x"]
    assert out["dtypes"]["contact_node"] == "int8"
    for k, dims in out["dims"].items():
        assert dims == ["damping", "wob", "rpm"], k
        assert out["dtypes"][k] == VARIABLES[k][0], k
    assert out["coords"] == {"damping": ["rayleigh"], "wob": WOB_KN, "rpm": RPM}
    attrs = out["attrs"]
    for key in ("parameter_hash", "code_version", "created", "parameters", "profile"):
        assert attrs.get(key), key
    assert attrs["parameter_hash"] == params.hash and attrs["profile"] == profile.name
    # the stored parameters are the full model document and hash to the stored hash
    stored = json.loads(attrs["parameters"])
    assert stored == params.document and parameter_hash(stored) == attrs["parameter_hash"]
    assert dt.datetime.fromisoformat(attrs["created"]).tzinfo is not None
    assert float(attrs["duration_s"]) == DURATION_S


def test_gathered_map_keeps_units_and_descriptions(shard_files, sharded_map):
    import xarray as xr

    ds, path = sharded_map
    with xr.open_dataset(shard_files[0], engine="h5netcdf") as shard, xr.open_dataset(path, engine="h5netcdf") as f:
        for d in (shard, ds, f):
            assert d["wob"].attrs.get("units") == "kN" and d["rpm"].attrs.get("units") == "rpm"
            for k in VARIABLES:
                # the model's steady window (the last 20 %) and severity threshold (0.8) written in
                expected = VARIABLES[k][1].replace("{window}", "20 %").replace("{threshold}", "0.8")
                assert d[k].attrs.get("description") == expected, k
