"""Deterministic dynamic maps over weight on bit x top speed (Sec. 5.3.3, Figs. 5.14-5.16).

The grid is split into *shards*, each a group of whole W_ob values.  For one W_ob
all top speeds share the reduced model's modal basis and are integrated as one
batch (:func:`drillstring.integrator.simulate`), so every W_ob row is computed by
exactly the same batched call whichever shard holds it: the map is bit-for-bit
the same for 1 shard or many.  Each shard is written atomically as netCDF;
:func:`gather` checks that every shard is present and was made with the same
parameters, profile and code before assembling the map.

Map files are labelled arrays (xarray, netCDF via h5netcdf) with dims
``damping``, ``wob`` (kN) and ``rpm``, readable without this package.
"""

from __future__ import annotations

import json
import logging
import sys
import time
from pathlib import Path

import numpy as np

from .config import ConfigError, ModelParameters, Profile
from .provenance import stamp
from .results.files import CHECKSUM_ATTR, read_dataset, write_dataset

log = logging.getLogger("drillstring.maps")

__all__ = ["MapGrid", "grid", "shard_wobs", "run_shard", "gather", "VARIABLES", "ShardError"]

def describe(text: str, params: ModelParameters) -> str:
    """A variable's description with the model's severity threshold and steady window filled in."""
    return text.format(threshold=f"{params.analysis['severity_threshold']:g}",
                       window=f"{100 * params.analysis['steady_state_fraction']:g} %")


# name -> (dtype, description); {threshold} and {window} are the model's (describe)
VARIABLES = {
    "severity_index": ("float64", "torsional severity index S (Eq. 5.2), last {window} of the run"),
    "severe": ("int8", "1 where S > {threshold}"),
    "whirl_frequency_hz": ("float64", "dominant whirl frequency at the observation node (Hz, negative = backward)"),
    "backward_whirl": ("int8", "1 where the dominant whirl frequency is negative"),
    "contact": ("int8", "1 where any node touches the wall in the last {window}"),
    "max_radial_over_clearance": ("float64", "max over nodes and the last {window} of r / r_c"),
    "diverged": ("int8", "1 where the integration diverged (other values are NaN)"),
    "contact_observation": ("int8", "1 where the observation node touches the wall in the last {window}"),
    "max_radial_over_clearance_observation": ("float64", "max over the last {window} of r / r_c at the observation node"),
    "first_contact_s": ("float64", "first time any node touches the wall (s); NaN where none does"),
}


class ShardError(ValueError):
    """A shard is missing, or was made with other parameters, profile or code."""


class MapGrid:
    """The W_ob x Omega grid of a profile and its split into shards."""

    def __init__(self, wob_kN, rpm, wob_per_shard: int, damping_models):
        self.wob = np.asarray(wob_kN, dtype=float)
        self.rpm = np.asarray(rpm, dtype=float)
        self.wob_per_shard = int(wob_per_shard)
        self.damping = list(damping_models)
        if self.wob_per_shard < 1:
            raise ConfigError(f"maps.wob_per_shard = {wob_per_shard!r}: must be >= 1")

    @property
    def n_shards(self) -> int:
        return int(np.ceil(self.wob.size / self.wob_per_shard))

    def shard_wobs(self, shard: int) -> np.ndarray:
        if not 0 <= shard < self.n_shards:
            raise ConfigError(f"shard = {shard!r}: must be in 0..{self.n_shards - 1}")
        return self.wob[shard * self.wob_per_shard:(shard + 1) * self.wob_per_shard]



_log = logging.getLogger("drillstring.maps")

class _LogProgress:
    """Progress as whole log lines (at most one per ``interval`` s): what a job's log file can hold."""

    def __init__(self, total: int, desc: str, unit: str, interval: float = 30.0):
        self.total, self.desc, self.unit, self.interval = int(total), desc, unit, interval
        self.n = 0
        self.t0 = self.last = time.perf_counter()

    def update(self, k: int) -> None:
        self.n += int(k)
        now = time.perf_counter()
        if now - self.last >= self.interval or self.n >= self.total:
            self.last = now
            rate = self.n / max(now - self.t0, 1e-9)
            eta = (self.total - self.n) / rate if rate > 0 else float("nan")
            _log.info("%s: %d/%d %s (%.0f %%), %.0f s elapsed, %.0f s left", self.desc, self.n, self.total,
                      self.unit, 100.0 * self.n / max(self.total, 1), now - self.t0, eta)

    def close(self) -> None:
        pass


def _progress_bar(total: int, desc: str, unit: str):
    """A tqdm bar on a terminal; whole log lines otherwise (a job's stderr goes to its log file)."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, desc=desc, file=sys.stderr, mininterval=1.0, unit=unit)
    return _LogProgress(total, desc, unit)

def grid(profile: Profile, wob_per_shard: int | None = None) -> MapGrid:
    m = profile["maps"]
    return MapGrid(m["wob"], m["rpm"], wob_per_shard or m["wob_per_shard"], m["damping_models"])


def shard_wobs(profile: Profile, shard: int) -> np.ndarray:
    return grid(profile).shard_wobs(shard)


def _attrs(params: ModelParameters, profile: Profile, **extra) -> dict:
    meta = stamp(params, profile, **extra)
    meta["parameters"] = json.dumps(params.document, sort_keys=True)
    meta["profile_document"] = json.dumps(profile.document, sort_keys=True)
    return {k: (v if isinstance(v, (str, int, float)) else json.dumps(v)) for k, v in meta.items()}


def run_shard(params: ModelParameters, profile: Profile, damping: str, shard: int, out: Path | None = None,
              wob_per_shard: int | None = None, progress: bool = True, modes=None, torsion: str = "free"):
    """Simulate every point of one shard for one damping model; return (and write) an xarray Dataset.

    ``modes`` (a :class:`~drillstring.modal.ModeStore`) gives the modes of each W_ob; solved here when None.
    ``torsion``: ``'free'`` (the model) or ``'locked'`` (every torsion DOF held at Omega t, the mechanism
    runs; :data:`drillstring.integrator.TORSION_MODES`), recorded in the ``torsion`` attribute."""
    import xarray as xr


    from .integrator import simulate
    from .timedomain import TimeDomainModel

    g = grid(profile, wob_per_shard)
    wobs = g.shard_wobs(shard)
    maps = profile["maps"]
    duration = float(maps["duration"])
    mesh = profile["mesh.simulation"]
    data = {k: np.full((1, wobs.size, g.rpm.size), np.nan) for k in VARIABLES}
    contact_nodes = None  # (1, n_wob, n_rpm, n_nodes): where the steady window touches
    linear = np.full((1, wobs.size, g.rpm.size), np.nan)
    t0 = time.perf_counter()
    bar = None
    if progress:
        bar = _progress_bar(wobs.size * int(round(duration / params.analysis["time_step_reduced"])),
                            f"map {damping} shard {shard}", "step")
    for i, wob in enumerate(wobs):
        model = TimeDomainModel(params, mesh, wob * 1e3, kind="reduced", modal=modes)
        last = [0]

        def report(n, total):
            if bar is not None:
                bar.update(n - last[0])
                last[0] = n

        res = simulate(model, g.rpm, damping, duration=duration, output_dt=maps["output_interval"],
                       on_divergence="flag", progress=report, torsion=torsion)
        if bar is not None:
            bar.update(int(round(duration / res.dt)) - last[0])
        reg = model.regime(res)
        for k in VARIABLES:
            value = getattr(reg, k).astype(float)
            if VARIABLES[k][0] == "int8" and k != "diverged":
                value[reg.diverged] = np.nan  # unknown where the run diverged
            data[k][0, i] = value
        if contact_nodes is None:
            node_x = res.node_x
            contact_nodes = np.zeros((1, wobs.size, g.rpm.size, node_x.size), np.int8)
        contact_nodes[0, i] = np.where(reg.diverged[:, None], -1, res.contact_nodes_steady)
        # the linear check of the resonance lines: the steady unbalance orbit without wall or bit torque
        linear[0, i] = (model.steady_unbalance_radius(g.rpm, damping) / model.r_c[None, :]).max(axis=1)
        log.info("W_ob %g kN: %d top speeds, %d diverged, %.1f s wall", wob, g.rpm.size, int(reg.diverged.sum()),
                 time.perf_counter() - t0)
    if bar is not None:
        bar.close()
    variables = {k: (("damping", "wob", "rpm"), np.where(np.isnan(v), -1, v).astype(VARIABLES[k][0])
                     if VARIABLES[k][0] == "int8" else v, {"description": describe(VARIABLES[k][1], params)}) for k, v in data.items()}
    variables["contact_node"] = (("damping", "wob", "rpm", "x"), contact_nodes,
                                 {"description": describe("1 where the node at x touches the wall in the last {window} "
                                                          "(contact_positions_m); -1 where the run diverged", params)})
    variables["linear_radial_over_clearance"] = (
        ("damping", "wob", "rpm"), linear,
        {"description": "largest r / r_c along the string of the linear steady unbalance orbit of this damping "
                        "model (no wall, no bit torque; TimeDomainModel.steady_unbalance_radius)"})
    ds = xr.Dataset(
        variables,
        coords={"damping": [damping], "wob": ("wob", wobs, {"units": "kN", "long_name": "weight on bit"}),
                "rpm": ("rpm", g.rpm, {"units": "rpm", "long_name": "top-drive speed"}),
                "x": ("x", node_x, {"units": "m", "long_name": "node position below the top drive"})},
        attrs=_attrs(params, profile, damping=damping, shard=shard, n_shards=g.n_shards, duration_s=duration,
                     dt_s=params.analysis["time_step_reduced"], n_modes=int(params.analysis["reduced_modes"]),
                     torsion=torsion, wall_time_s=time.perf_counter() - t0),
    )
    if out is not None:
        write_dataset(ds, out)
    return ds


# What makes a shard foreign.  The code version is recorded, not enforced: shards computed
# before and after an edit that does not touch the numbers (a docstring, a log line) belong
# together; the gathered map lists every code version that contributed.
IDENTITY_KEYS = ("parameter_hash", "profile", "profile_hash", "damping", "n_shards", "torsion")


def gather(shard_files, out: Path | None = None):
    """Assemble shard files into one map; refuse missing or foreign shards with a clear error.

    Every shard is read and its checksum verified (:func:`drillstring.results.files.read_dataset`) before
    ``out`` is written: a damaged shard raises :class:`~drillstring.results.files.ResultFileError`, naming it
    and the rule that rebuilds it, and leaves ``out`` as it was."""
    import xarray as xr

    files = [Path(f) for f in shard_files]
    if not files:
        raise ShardError("no shard files given")
    for f in files:
        if not f.exists():
            raise ShardError(f"shard file {f} is missing")
    parts = [read_dataset(f) for f in files]
    ref = parts[0].attrs
    for f, d in zip(files, parts):
        for k in IDENTITY_KEYS:
            if str(d.attrs.get(k)) != str(ref.get(k)):
                raise ShardError(
                    f"shard {f} is foreign: its {k} = {d.attrs.get(k)!r} but {files[0]} has {ref.get(k)!r}; "
                    f"remove it and rerun the shard")
    n = int(ref["n_shards"])
    got = sorted(int(d.attrs["shard"]) for d in parts)
    if got != list(range(n)):
        missing = sorted(set(range(n)) - set(got))
        dup = sorted({s for s in got if got.count(s) > 1})
        raise ShardError(f"shards {missing} are missing (have {got} of 0..{n - 1}; duplicates {dup})")
    ds = xr.concat(sorted(parts, key=lambda d: int(d.attrs["shard"])), dim="wob", combine_attrs="override")
    attrs = {k: v for k, v in ref.items() if k not in ("shard", "wall_time_s", CHECKSUM_ATTR)}
    attrs["wall_time_s_total"] = float(sum(float(d.attrs["wall_time_s"]) for d in parts))
    versions = sorted({str(d.attrs.get("code_version")) for d in parts})
    attrs["code_version"] = versions[0] if len(versions) == 1 else ",".join(versions)
    if len(versions) > 1:
        log.warning("shards were computed with %d code versions: %s", len(versions), versions)
    attrs["created"] = stamp()["created"]
    ds.attrs = attrs
    if out is not None:
        write_dataset(ds, out)
    return ds


# ---------------------------------------------------------------------------- probability maps
PROBABILITY_VARIABLES = {
    "severe_count": "samples with S > {threshold}",
    "backward_count": "samples with a dominant backward whirl",
    "contact_count": "samples touching the wall in the last {window}",
    "valid_count": "samples that did not diverge (the N of the probabilities)",
    "diverged_count": "samples whose integration diverged",
    "p_severe": "P(S > {threshold}) = severe_count / valid_count",
    "p_backward": "P(backward whirl) = backward_count / valid_count",
    "p_severe_low": "95 % Wilson interval of p_severe, lower bound",
    "p_severe_high": "95 % Wilson interval of p_severe, upper bound",
    "p_backward_low": "95 % Wilson interval of p_backward, lower bound",
    "p_backward_high": "95 % Wilson interval of p_backward, upper bound",
}


def pgrid(profile: Profile) -> MapGrid:
    m = profile["probability_maps"]
    return MapGrid(m["wob"], m["rpm"], m["wob_per_shard"], m["damping_models"])


def run_probability_shard(params: ModelParameters, profile: Profile, damping: str, shard: int, out: Path | None = None,
                          progress: bool = True, wob_per_shard: int | None = None, modes=None):
    """Monte Carlo over random non-proportional damping for the points of one shard (Sec. 5.4.3).

    ``probability_maps.germs`` says which members share a random germ G (Eq. 4.20):

    - ``shared`` (common random numbers): sample ``k`` draws its germ from the stream
      ``(probability_map, damping, k)`` and keeps it at every point of the map. Sample ``k`` is
      one drill string of uncertain damping run at every (W_ob, Omega); its matrix
      ``C_k = L^T G_k L`` changes with W_ob through the modes, not with the speed. The members
      of a block are whole samples at every speed of the row, (sample, Omega) order, and the
      step applies each sample's ``A^-1`` to all its speeds in one product.
    - ``per_point``: every (W_ob, Omega, sample) member draws its own germ from the stream
      ``(probability_map, damping, W_ob index, Omega index, sample)``; blocks of
      ``batch_size`` members in (Omega, sample) order.

    Either way each point's N samples are independent draws of the ensemble, and the blocks
    depend only on the W_ob row, so the numbers do not depend on the sharding.
    """
    import xarray as xr


    from .stochastic import DAMPING_ID, GERM_SHARING, PURPOSE, germ, random_modal_damping, sample_rng, wilson_interval
    from .integrator import simulate
    from .timedomain import TimeDomainModel

    pm = profile["probability_maps"]
    g = MapGrid(pm["wob"], pm["rpm"], wob_per_shard or pm["wob_per_shard"], pm["damping_models"])
    wobs = g.shard_wobs(shard)
    first = shard * g.wob_per_shard
    N = int(pm["samples"])
    sharing = pm["germs"]
    if sharing not in GERM_SHARING:
        raise ConfigError(f"probability_maps.germs = {sharing!r}: allowed are {list(GERM_SHARING)}")
    delta = float(params.document["stochastic"]["map_dispersion"]["value"])
    seed = int(params.document["stochastic"]["seed"]["value"])
    duration = float(pm["duration"])
    shape = (1, wobs.size, g.rpm.size, N)
    per_sample = {k: np.full(shape, np.nan) for k in ("severity_index", "whirl_frequency_hz", "max_radial_over_clearance",
                                                      "radial_rms", "severe", "backward_whirl", "contact", "diverged")}
    t0 = time.perf_counter()
    batch, n_rpm = int(pm["batch_size"]), g.rpm.size
    if sharing == "shared":  # whole samples per block, each at every speed of the row
        per_block = max(1, batch // n_rpm)
        blocks = [[(ir, k) for k in range(k0, min(k0 + per_block, N)) for ir in range(n_rpm)]
                  for k0 in range(0, N, per_block)]
    else:
        members = [(ir, k) for ir in range(n_rpm) for k in range(N)]
        blocks = [members[i:i + batch] for i in range(0, len(members), batch)]
    bar = None
    if progress:
        bar = _progress_bar(wobs.size * len(blocks), f"probability map {damping} shard {shard}", "batch")
    for i, wob in enumerate(wobs):
        iw = first + i
        model = TimeDomainModel(params, profile["mesh.simulation"], wob * 1e3, kind="reduced", modal=modes)
        c_det = model.lateral_modal_damping(damping)
        m = c_det.size
        for block in blocks:
            if sharing == "shared":
                keys = [(k,) for _, k in block[::n_rpm]]  # one germ per sample of the block
            else:
                keys = [(iw, ir, k) for ir, k in block]
            G = np.stack([germ(m, delta, sample_rng(seed, PURPOSE["probability_map"], DAMPING_ID[damping], *key))
                          for key in keys])
            C_hat = random_modal_damping(c_det, G)
            rpm = np.array([g.rpm[ir] for ir, _ in block])
            res = simulate(model, rpm, damping, duration=duration, output_dt=pm["output_interval"],
                           lateral_modal_damping=C_hat, on_divergence="flag")
            reg = model.regime(res)
            steady = res.t >= res.steady_start - 1e-12
            rms = np.sqrt(np.nanmean(res.v_obs[:, steady] ** 2 + res.w_obs[:, steady] ** 2, axis=1))
            for j, (ir, k) in enumerate(block):
                for key in ("severity_index", "whirl_frequency_hz", "max_radial_over_clearance", "severe",
                            "backward_whirl", "contact", "diverged"):
                    per_sample[key][0, i, ir, k] = float(getattr(reg, key)[j])
                per_sample["radial_rms"][0, i, ir, k] = rms[j]
            if bar is not None:
                bar.update(1)
        log.info("W_ob %g kN: %d members, %.1f s wall", wob, n_rpm * N, time.perf_counter() - t0)
    if bar is not None:
        bar.close()
    div = per_sample["diverged"] > 0
    ok = ~div
    counts = {
        "severe_count": np.sum((per_sample["severe"] > 0) & ok, axis=-1),
        "backward_count": np.sum((per_sample["backward_whirl"] > 0) & ok, axis=-1),
        "contact_count": np.sum((per_sample["contact"] > 0) & ok, axis=-1),
        "valid_count": np.sum(ok, axis=-1),
        "diverged_count": np.sum(div, axis=-1),
    }
    with np.errstate(invalid="ignore", divide="ignore"):
        counts["p_severe"] = counts["severe_count"] / counts["valid_count"]
        counts["p_backward"] = counts["backward_count"] / counts["valid_count"]
    counts["p_severe_low"], counts["p_severe_high"] = wilson_interval(counts["severe_count"], counts["valid_count"])
    counts["p_backward_low"], counts["p_backward_high"] = wilson_interval(counts["backward_count"], counts["valid_count"])
    dims3 = ("damping", "wob", "rpm")
    dims4 = dims3 + ("sample",)
    variables = {k: (dims3, np.asarray(v), {"description": describe(PROBABILITY_VARIABLES[k], params)}) for k, v in counts.items()}
    for k, v in per_sample.items():
        variables[f"sample_{k}"] = (dims4, v, {"description": f"{k} of each sample (NaN where diverged)"})
    ds = xr.Dataset(
        variables,
        coords={"damping": [damping], "wob": ("wob", wobs, {"units": "kN"}), "rpm": ("rpm", g.rpm, {"units": "rpm"}),
                "sample": np.arange(N)},
        attrs=_attrs(params, profile, damping=damping, shard=shard, n_shards=g.n_shards, duration_s=duration,
                     dispersion=delta, seed=seed, samples=N, germs=sharing, n_modes=int(params.analysis["reduced_modes"]),
                     torsion="free", wall_time_s=time.perf_counter() - t0),
    )
    if out is not None:
        write_dataset(ds, out)
    return ds
