"""Simulation steps of the Snakemake workflow, one function per result file.

Each step reads the validated parameters and profile, computes, and writes one
stamped result file atomically.  Plotting lives in ``notebooks/``; restyling a
figure never reruns these steps.

Run one step by hand with::

    python -m drillstring.workflow modal_convergence --profile quick --out results/quick/modal_convergence.npz
"""

from __future__ import annotations

import logging
import sys
import time
from pathlib import Path

import numpy as np

from .config import ConfigError, OneLineParser, load_case_groups, load_cases, load_model, load_profile
from .damping import MODELS, fit_report, reference_points
from .fem import DrillString
from .modal import DEGENERATE_TOLERANCE, lateral_shapes_at, mac_diagonal, mac_subspace_diagonal, modal_analysis
from .provenance import stamp
from .results.files import write_json, write_npz
from .results.records import FrfBandFile, TimeHistoryFile

log = logging.getLogger("drillstring.workflow")

STEPS = {}


def step(fn):
    STEPS[fn.__name__] = fn
    return fn


def _store(files):
    """The modes files a job was given (``--modes``): every model the job builds must find its file."""
    from .modal import ModeStore

    return ModeStore(files or (), required=files is not None)


@step
def modes(params, profile, out: Path, mesh: str = "", wob: float | None = None) -> None:
    """Modes of one (mesh, W_ob) (Sec. 3.4), the input every later step and figure reads them from."""
    from .modal import save_modes

    if not mesh or wob is None:
        raise ConfigError(f"modes: --mesh and --wob are required (mesh = {mesh!r}, wob = {wob!r})")
    t0 = time.perf_counter()
    res = modal_analysis(DrillString(params, mesh, float(wob) * 1e3))
    save_modes(res, out)
    log.info("modes of mesh %s at %g kN: %d DOF, %.2f s", mesh, wob, res.model.n_dof, time.perf_counter() - t0)


@step
def modal_convergence(params, profile, out: Path, modes=None) -> None:
    """Natural frequencies of every convergence mesh and the MAC against the reference (Sec. 5.1), per mode
    (``mac/<mesh>``) and with each near-degenerate group as one subspace (``mac_subspace/<mesh>``)."""
    wob = profile["wob_reference"] * 1e3
    meshes = list(profile["mesh.convergence"])
    ref_name = profile["mesh.mac_reference"]
    n_mac = int(profile["mesh.mac_modes"])
    results, arrays = {}, {}
    for name in dict.fromkeys(meshes + [ref_name]):
        t0 = time.perf_counter()
        model = DrillString(params, name, wob)
        results[name] = (model, _store(modes).modal(model))
        log.info("mesh %s: %d DOF, modal analysis %.2f s", name, model.n_dof, time.perf_counter() - t0)
    ref_model, ref_res = results[ref_name]
    # Compare shapes point by point on the reference mesh's nodes (Hermite interpolation).
    x = ref_model.mesh.nodes
    ref_shapes = lateral_shapes_at(ref_res, x, n_mac)
    for name in meshes:
        model, res = results[name]
        arrays[f"torsional_hz/{name}"] = res.torsional_hz
        arrays[f"lateral_hz/{name}"] = res.lateral_hz
        arrays[f"dof/{name}"] = np.array(model.n_dof)
        shapes = lateral_shapes_at(res, x, n_mac)
        arrays[f"mac/{name}"] = mac_diagonal(shapes, ref_shapes)
        arrays[f"mac_subspace/{name}"] = mac_subspace_diagonal(shapes, ref_shapes, res.lateral_hz[:n_mac],
                                                               ref_res.lateral_hz[:n_mac])
    meta = stamp(params, profile, wob_N=wob, meshes=meshes, mac_reference=ref_name, mac_modes=n_mac,
                 frequency_threshold_hz=params.analysis["frequency_threshold"],
                 degenerate_tolerance=DEGENERATE_TOLERANCE)
    write_npz(out, metadata=meta, **arrays)


@step
def linear_model(params, profile, out: Path, modes=None) -> None:
    """Modes of the simulation mesh at the reference W_ob, damping fits and their dimensional form."""
    wob = profile["wob_reference"] * 1e3
    model = DrillString(params, profile["mesh.simulation"], wob)
    res = _store(modes).modal(model)
    omega_1 = float(res.families["y"].omega[0])
    wstar, xi = reference_points(params)
    threshold = params.analysis["frequency_threshold"]
    inside = res.omega_below("y", threshold)
    damping = fit_report(params, omega_1, inside)
    data = {
        "mesh": model.mesh.name,
        "dof": model.n_dof,
        "wob_N": wob,
        "omega_1_rad_s": omega_1,
        "torsional_hz": res.torsional_hz[:30],
        "lateral_hz": res.lateral_hz[:200],
        "modes_below_threshold": res.modes_below(threshold),
        "lateral_hz_inside_threshold": inside / (2 * np.pi),
        "reference_wstar": wstar,
        "reference_xi": xi,
        "damping": damping,
        "torsional_damping": {"b1": params.damping["torsional_b1"], "b2": params.damping["torsional_b2"]},
    }
    write_json(out, data, stamp(params, profile))


# Drilling conditions of Secs. 5.2-5.3 and App. D: name -> (W_ob kN, top speed rpm), and which of them each
# step runs (the damping-law comparison, the torque budget), both from the claims registry
CASES = load_cases()
CASE_GROUPS = load_case_groups()


def _signals(result, regime, member: int, prefix: str) -> dict:
    """The arrays of run ``prefix`` (``<case>/<damping>``) of member ``member`` of a batch, in the layout of a
    time-history file (:meth:`drillstring.results.records.TimeHistoryFile.run_arrays`)."""
    return TimeHistoryFile.run_arrays(prefix, {"t": result.t, "bit_speed": result.bit_speed[member],
                                               "v_obs": result.v_obs[member], "w_obs": result.w_obs[member],
                                               "radial_ratio_max": result.radial_ratio_max[member]},
                                      regime.member(member))


def _progress_logger(label):
    def report(n, total):
        if n % 10000 == 0:
            log.info("%s: step %d of %d (%.0f %%)", label, n, total, 100.0 * n / max(total, 1))
    return report


@step
def time_histories_reduced(params, profile, out: Path, modes=None) -> None:
    """Reduced-model runs of every case: Rayleigh for all cases, the three damping models for Figs. 5.11-5.13.

    Members with the same W_ob share a modal basis and run as one batch.
    """
    from .ensembles import ensemble_key, ensemble_settings, run_ensemble
    from .integrator import simulate
    from .timedomain import TimeDomainModel

    duration = profile["time_histories.reduced_duration"]
    out_dt = profile["time_histories.output_interval"]
    jobs: dict[float, list[tuple[str, float, str]]] = {}
    for name, (wob, rpm) in CASES.items():
        models = MODELS if name in CASE_GROUPS["damping_models"] else ("rayleigh",)
        for dm in models:
            jobs.setdefault(wob, []).append((name, rpm, dm))
    arrays, cases_meta, ensembles, stability = {}, {}, {}, {}
    for wob, members in jobs.items():
        model = TimeDomainModel(params, profile["mesh.simulation"], wob * 1e3, kind="reduced", modal=_store(modes))
        rpm = [m[1] for m in members]
        damping = [m[2] for m in members]
        t0 = time.perf_counter()
        res = simulate(model, rpm, damping, duration=duration, output_dt=out_dt,
                       progress=_progress_logger(f"W_ob {wob:g} kN"))
        log.info("W_ob %g kN: %d members, %.1f s wall for %g s simulated", wob, len(members), time.perf_counter() - t0, duration)
        reg = model.regime(res)
        for i, (name, r, dm) in enumerate(members):
            arrays.update(_signals(res, reg, i, f"{name}/{dm}"))
            cases_meta[f"{name}/{dm}"] = {"wob_kN": wob, "rpm": r, "damping": dm, **reg.member(i)}
        arrays[f"modes/{wob:g}"] = np.array([model.families[f].n for f in ("y", "z", "torsion")])
        stability[f"{wob:g}"] = model.stability_limit()
        # the seeded ensemble of every run above, in its own batch: the spread of the chaotic indicators.
        # Keyed by the case for Rayleigh damping, "<case>/<damping>" for the other laws (ensemble_key).
        t0 = time.perf_counter()
        runs = run_ensemble(model, rpm, damping, **ensemble_settings(profile), duration=duration, output_dt=out_dt)
        ensembles.update({ensemble_key(name, dm): r for (name, _, dm), r in zip(members, runs)})
        log.info("W_ob %g kN: ensemble of %d x %d runs, %.1f s wall", wob, len(members), len(runs[0]),
                 time.perf_counter() - t0)
    meta = stamp(params, profile, kind="reduced", n_modes=int(params.analysis["reduced_modes"]),
                 dt=params.analysis["time_step_reduced"], duration=duration, cases=cases_meta, stability_limit_s=stability,
                 ensemble={"settings": ensemble_settings(profile), "members": ensembles})
    TimeHistoryFile(arrays, meta).write(out)


@step
def time_history_full(params, profile, out: Path, case: str = "c220_40", model_kind: str = "simplified",
                      modes=None) -> None:
    """One full-DOF run (simplified or complete model, Rayleigh damping) of a case (Figs. 5.5-5.7, D.1-D.3)."""

    from .integrator import simulate
    from .timedomain import TimeDomainModel

    wob, rpm = CASES[case]
    duration = profile["time_histories.full_duration"]
    model = TimeDomainModel(params, profile["mesh.simulation"], wob * 1e3, kind="full",
                            geometric=(model_kind == "complete"), modal=_store(modes))
    t0 = time.perf_counter()
    res = simulate(model, [rpm], "rayleigh", duration=duration, output_dt=profile["time_histories.output_interval"],
                   progress=_progress_logger(f"{case} {model_kind}"))
    wall = time.perf_counter() - t0
    reg = model.regime(res)
    arrays = _signals(res, reg, 0, f"{case}/{model_kind}")
    meta = stamp(params, profile, kind="full", model=model_kind, case=case, wob_kN=wob, rpm=rpm, dt=res.dt,
                 duration=duration, wall_time_s=wall, dof=model.string.n_dof, regime=reg.member(0),
                 stability_limit_s=model.stability_limit())
    TimeHistoryFile(arrays, meta).write(out)


def _torque_target(case: str, params) -> float:
    """The severity index a torque-budget case should reach: the text's value where its claim gives one
    (c160_105), else the severity threshold (c220_60: severe stick-slip)."""
    from .claims import registry

    value = registry()["claims"].get(case, {}).get("value")
    return float(value["text"]) if value else float(params.analysis["severity_threshold"])


@step
def torque_budget(params, profile, out: Path, modes=None) -> None:
    """Torque budget and linear check of the two cases whose torsion the text ties to the wall contact
    (c160_105: a torsional vibration "induced by the contact", the target S its claim's value; c220_60: severe
    stick-slip, then impact, the target the severity threshold), reduced model, Rayleigh damping, over the
    last half of each run (:mod:`drillstring.torque_budget`)."""
    from .timedomain import TimeDomainModel
    from .torque_budget import LINEAR_CHECK_FRACTION, budget_summary, record_window

    duration = profile["time_histories.reduced_duration"]
    cases = {}
    for case in CASE_GROUPS["torque_budget"]:
        target = _torque_target(case, params)
        wob, rpm = CASES[case]
        model = TimeDomainModel(params, profile["mesh.simulation"], wob * 1e3, kind="reduced", modal=_store(modes))
        t0 = time.perf_counter()
        win = record_window(model, rpm, "rayleigh", duration=duration, steady_fraction=LINEAR_CHECK_FRACTION)
        cases[case] = {"wob_kN": wob, "rpm": rpm, "target_S": target, **budget_summary(model, win, target)}
        log.info("%s: torque budget over the last %g s in %.1f s", case, cases[case]["window_s"], time.perf_counter() - t0)
    write_json(out, {"cases": cases}, metadata=stamp(params, profile, duration=duration,
                                                     window_fraction=LINEAR_CHECK_FRACTION))


def _candidate_runs(inputs, params) -> list[dict]:
    """The candidate result files of a study (``--inputs``), each refused unless computed with ``params``
    (and readable: :func:`drillstring.results.files.read_json` verifies its checksum)."""
    from .results.files import read_json

    runs = [read_json(f) for f in inputs]
    for f, r in zip(inputs, runs):
        if r["metadata"]["parameter_hash"] != params.hash:
            raise ConfigError(f"--inputs: {f} was computed with other parameters "
                              f"({r['metadata']['parameter_hash']} != {params.hash}); rerun it")
    return runs


@step
def sensitivity_candidate(params, profile, out: Path, candidate: str | None = None, study=None) -> None:
    """One candidate of the sensitivity study (config/sensitivity.yaml): the identification points and the
    torque budget of the study's cases with the candidate's overrides."""
    from .sensitivity import run_candidate

    if candidate is None:
        raise ConfigError("sensitivity_candidate needs --candidate")
    write_json(out, run_candidate(params, profile, candidate, study), metadata=stamp(params, profile))


@step
def sensitivity(params, profile, out: Path, inputs=(), study=None) -> None:
    """The sensitivity study's table: every candidate scored with the claims registry, with the ensemble
    ranges of S at the study's cases."""
    from .sensitivity import table

    write_json(out, {"table": table(_candidate_runs(inputs, params), params, study)}, metadata=stamp(params, profile))


@step
def map_shard(params, profile, out: Path, damping: str = "rayleigh", shard: int = 0, modes=None) -> None:
    """One shard of a dynamic map (Sec. 5.3.3): whole W_ob rows, every top speed, one damping model."""
    from .maps import run_shard

    run_shard(params, profile, damping, int(shard), out=out, modes=_store(modes))


@step
def gather(params, profile, out: Path, inputs=()) -> None:
    """A map from its shards (``--inputs``), dynamic or probability map (rules map_gather, probability_gather).

    A missing, foreign or damaged shard stops the step with one line naming it; ``out`` is written only
    when every shard was read and verified."""
    from .maps import ShardError
    from .maps import gather as gather_shards

    try:
        gather_shards(inputs, out=out)
    except ShardError as exc:
        raise ConfigError(str(exc)) from None


@step
def probability_shard(params, profile, out: Path, damping: str = "rayleigh", shard: int = 0, modes=None) -> None:
    """One shard of a Monte Carlo probability map (Sec. 5.4.3)."""
    from .maps import run_probability_shard

    run_probability_shard(params, profile, damping, int(shard), out=out, modes=_store(modes))


@step
def dispersion(params, profile, out: Path, modes=None) -> None:
    """Damping ratios read from the diagonal of random modal damping matrices (Sec. 5.4.1, Figs. 5.17-5.18).

    For each damping model and dispersion: ``xi_rnd_ik = C_hat_ii / (2 omega_i)`` for the kept lateral
    modes of the reduced model at the reference W_ob, and the maximum relative error over the samples.
    """
    from .stochastic import ratio_dispersion
    from .timedomain import TimeDomainModel

    st = params.document["stochastic"]
    seed = int(st["seed"]["value"])
    deltas = [float(d) for d in st["dispersions"]["value"]]
    N = int(profile["stochastic.dispersion_samples"])
    wob = profile["wob_reference"]
    model = TimeDomainModel(params, profile["mesh.simulation"], wob * 1e3, kind="reduced", modal=_store(modes))
    om = model.families["y"].omega
    m = om.size
    arrays = {"omega": om}
    summary = {}
    for name in MODELS:
        c = model.lateral_modal_damping(name)
        arrays[f"{name}/xi_det"] = c / (2 * om)
        for idelta, delta in enumerate(deltas):
            xi, err, summary[f"{name}/{delta:g}"] = ratio_dispersion(c, om, delta, N, seed, name, idelta)
            arrays[f"{name}/{delta:g}/xi_samples"] = xi
            arrays[f"{name}/{delta:g}/max_relative_error"] = err
    meta = stamp(params, profile, wob_kN=wob, m=m, samples=N, dispersions=deltas, summary=summary)
    write_npz(out, metadata=meta, **arrays)


@step
def frf_bands(params, profile, out: Path, modes=None) -> None:
    """FRF envelopes of the lateral plane under unbalance at constant rotation (Sec. 5.4.2, Figs. 5.19-5.21).

    The bands are :func:`drillstring.stochastic.unbalance_frf_bands` of the reduced model at the
    reference weight on bit, for every damping law and the dispersions of the model file.
    """
    from .stochastic import unbalance_frf_bands
    from .timedomain import TimeDomainModel

    st = params.document["stochastic"]
    deltas = [float(d) for d in st["dispersions"]["value"]]
    N = int(profile["stochastic.frf_samples"])
    wob = profile["wob_reference"]
    model = TimeDomainModel(params, profile["mesh.simulation"], wob * 1e3, kind="reduced", modal=_store(modes))
    bands = unbalance_frf_bands(model, MODELS, deltas, N, seed=int(st["seed"]["value"]),
                                frequency_range=tuple(float(v) for v in st["frf_frequency_range"]["value"]),
                                frequencies=int(profile["stochastic.frf_frequencies"]))
    meta = stamp(params, profile, wob_kN=wob, m=model.families["y"].omega.size, samples=N, dispersions=deltas,
                 observation_node=model.obs_node, summary=bands.summary,
                 natural_frequencies_hz=[float(f) for f in bands.natural_frequency_hz])
    FrfBandFile(bands.arrays(), meta).write(out)


@step
def identification_candidate(params, profile, out: Path, candidate: str = "", study=None) -> None:
    """Regimes of one stabilizer candidate at the documented cases and on a coarse map (identification study)."""
    from .identification import run_candidate

    run = run_candidate(params, profile, candidate, study)
    write_json(out, run, metadata=stamp(params, profile, candidate=candidate))


@step
def lever_arm_comparison(params, profile, out: Path, study=None) -> None:
    """The documented cases and the coarse map with both lever arms of the contact torque (Eq. 3.61 vs R_0 x f)."""
    from .identification import run_lever_arms, score

    runs = run_lever_arms(params, profile)
    scores = {arm: score(r, params) for arm, r in runs.items()}
    write_json(out, {"runs": runs, "scores": scores}, metadata=stamp(params, profile))


@step
def identification(params, profile, out: Path, inputs=(), study=None) -> None:
    """Score every candidate against the dissertation's claims and rank them (identification study)."""
    from .identification import candidates, rank

    runs = _candidate_runs(inputs, params)
    missing = sorted(set(candidates(params, profile, study)) - {r["candidate"] for r in runs})
    if missing:
        raise ConfigError(f"--inputs: no result for candidates {missing}")
    ranked = rank(runs, params, study)
    current = {"positions": [float(x) for x in params.stabilizer_positions], "stiffness": params.stabilizer_stiffness}
    default = next((r["candidate"] for r in runs if r["positions"] == current["positions"]
                    and r["stiffness"] == current["stiffness"]), None)
    write_json(out, {"ranking": [{"candidate": c, **s} for c, s in ranked["ranking"]], "runs": runs,
                     "best": ranked["best"], "tied": ranked["tied"], "tie_break": ranked["tie_break"],
                     "model_default": default, "model_stabilizers": current},
               metadata=stamp(params, profile))


def main(argv=None) -> int:
    ap = OneLineParser(prog="drillstring.workflow", description="Run one simulation step of the workflow.")
    ap.add_argument("step", choices=sorted(STEPS))
    ap.add_argument("--profile", default="paper", help="workflow size: quick, paper (default) or full")
    ap.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--log", default=None,
                    help="write the log to this file instead of stderr (the workflow redirects stderr instead, "
                         "so that each log file has one writer)")
    ap.add_argument("--case", default=None, choices=sorted(CASES), help="drilling case of time_history_full")
    ap.add_argument("--model", default=None, choices=["simplified", "complete"],
                    help="simplified or complete (time_history_full)")
    ap.add_argument("--damping", default=None, choices=list(MODELS),
                    help="damping model (map_shard, probability_shard)")
    ap.add_argument("--shard", type=int, default=None, help="shard index (map_shard)")
    ap.add_argument("--candidate", default=None,
                    help="candidate of the study file (identification_candidate, sensitivity_candidate)")
    ap.add_argument("--inputs", nargs="+", default=None, help="candidate result files (identification, sensitivity)")
    ap.add_argument("--modes", nargs="+", default=None,
                    help="modes files (rule 'modes') of every (mesh, W_ob) the step builds; without it the step "
                         "solves the modes itself")
    ap.add_argument("--mesh", default=None, help="mesh of the modes step (n, 2n, ...)")
    ap.add_argument("--wob", type=float, default=None, help="weight on bit of the modes step (kN)")
    ap.add_argument("--study", default=None,
                    help="study file (identification steps: default config/identification.yaml; sensitivity steps: "
                         "config/sensitivity.yaml)")
    args = ap.parse_args(argv)
    if args.log:
        Path(args.log).parent.mkdir(parents=True, exist_ok=True)
        handler = logging.FileHandler(args.log, mode="w")
    else:
        handler = logging.StreamHandler(sys.stderr)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s", handlers=[handler])
    try:
        params = load_model(args.config)
        profile = load_profile(args.profile)
    except ConfigError as exc:
        print(f"drillstring.workflow: error: {exc}", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    kwargs = {}
    if args.case is not None:
        kwargs["case"] = args.case
    if args.model is not None:
        kwargs["model_kind"] = args.model
    if args.damping is not None:
        kwargs["damping"] = args.damping
    if args.shard is not None:
        kwargs["shard"] = args.shard
    if args.candidate is not None:
        kwargs["candidate"] = args.candidate
    if args.inputs:
        kwargs["inputs"] = args.inputs
    elif args.step == "gather":
        print("drillstring.workflow: error: gather needs --inputs (the shard files)", file=sys.stderr)
        return 2
    if args.mesh is not None or args.wob is not None:
        if args.step != "modes":
            print(f"drillstring.workflow: error: --mesh and --wob apply to the modes step, not {args.step}",
                  file=sys.stderr)
            return 2
        kwargs.update(mesh=args.mesh or "", wob=args.wob)
    if args.modes is not None:
        if args.step in ("modes",) or args.step.startswith(("identification", "lever_arm", "sensitivity")):
            print(f"drillstring.workflow: error: --modes does not apply to {args.step}", file=sys.stderr)
            return 2
        kwargs["modes"] = args.modes
    if args.study is not None:
        if not args.step.startswith(("identification", "lever_arm", "sensitivity")):
            print(f"drillstring.workflow: error: --study applies to the identification and sensitivity steps, "
                  f"not {args.step}", file=sys.stderr)
            return 2
        kwargs["study"] = args.study
    try:
        STEPS[args.step](params, profile, Path(args.out), **kwargs)
    except ConfigError as exc:
        print(f"drillstring.workflow: error: {exc}", file=sys.stderr)
        return 2
    log.info("%s done in %.1f s -> %s", args.step, time.perf_counter() - t0, args.out)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
