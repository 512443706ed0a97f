"""Benchmark of the central-difference kernel (issue 11): the new kernel against the reference, in one run.

Measured on one core (BLAS capped at one thread), reduced model of mesh 4n (the default
``analysis.reduced_modes``), W_ob = 160 kN:

* simulated seconds per wall second per core of the reference kernel (``tests/reference_integrator.py``)
  and of the new one (``kernel='auto'``), for B = 1, 21 (the top speeds of one map row), 63 (three
  damping models) and a Monte Carlo block of 60 members (3 top speeds x 20 samples of the random
  non-proportional damping of Sec. 5.4.3, built as :func:`drillstring.maps.run_probability_shard` does);
* the "essential BLAS" time at the same batch and step count: the two lateral families'
  mode-matrix products timed as plain matrix products, in three forms of the rows
  (keys ``essential_full``, ``essential_nodal``, ``essential_kernel_rows``) and the nodal form with
  y and z in one product each way (``essential_nodal_stacked``: (2B, n) operands, as the kernel
  multiplies them where the two families' rows differ by sign only),
  ``full`` (``X @ P.T`` and ``G @ P`` with every physical row of ``P``, what the reference kernel
  does each step), ``nodal`` (the same with the rows of v (w) at the nodes only, ``P_v``: the least
  a kernel with wall contact at every node needs) and ``kernel`` (the rows the restricted kernel's
  products use: forward v (w) at the nodes and the slopes of the eccentric elements' nodes, which the
  unbalance needs for the lateral acceleration at its Gauss points; back the rows that carry an
  unbalance force, :class:`~drillstring.projected_forces.RestrictedForces`);
* the ratios ``new / essential_*`` and ``reference / new``; the kernel's own time (the step loop of
  :class:`~drillstring.integrator.CentralDifference`, without the run's set-up: stability limit,
  ``(I + dt/2 C)^-1`` per member) over the essential products as well (``loop_over_essential_*``);
* the part of the step the model's forces fix, timed at the same batch and step count
  (``required_products``: the lateral products exactly as the kernel forms them, over its rows and
  stacked as it stacks them; ``unbalance_pass``: the compiled Gauss-point pass of the unbalance on a
  state of the run) and its ratio to the essential products (``floor_over_essential_*``): a kernel
  that forms these products and this pass gets no lower, whatever it does with the rest of the step
  (the modal update, the bit torque, the torsion family, the indicators); only fewer product rows or
  a cheaper unbalance pass would.  ``loop_over_floor``: how far the kernel's step loop is above it;
  For a batch with a per-member dense lateral damping (the Monte Carlo block) the floor also holds
  the products with the members' ``A^-1 = (I + dt/2 C_i)^-1``: the random damping couples every pair of
  modes, so each member's n x n matrix is read once a step whatever the kernel does.  They are timed
  both ways on the kernel's operands (two right-hand sides, y and z, per member): one BLAS GEMM per
  member with the full matrix (``ainv_products_blas_gemm``) and the compiled product from the packed
  upper triangle (``ainv_products_packed``, half the memory traffic, the kernel's default); the floor
  takes the cheaper.  ``new_step_loop_gemm``: the step loop with the GEMM instead;
* a Monte Carlo block with shared germs (``monte_carlo_shared_55``: 5 samples, each at the 11 speeds of
  the paper profile's row, one matrix per sample): its floor takes the kernel's grouped GEMM (each
  ``A_s^-1`` read once a step for the 22 right-hand sides of its speeds, ``ainv_products_grouped_gemm``);
  ``monte_carlo_shared_over_per_member_loop``: its step loop per member over that of ``monte_carlo_60``;
* the full-DOF model (mesh 4n, every DOF, Rayleigh damping, W_ob = 220 kN, 40 rpm; section
  ``full_dof``): the step loop with the former operators (dense spectral damping, dense ``A^-1`` and
  the full-vector forces, ``kernel='general', damping_form='spectral'``; the complete model with the
  numpy evaluation of the geometric forces) and with the current ones (banded ``b1 M + b2 K``, a banded
  Cholesky solve in a compiled step, gathered rows; the compiled geometric element loop), interleaved;
* the time of the first (compiling, or cache-loading) call of the numba kernels, kept out of the
  timed runs by a warm-up;
* the projected wall time of the maps of each profile (``config/profiles/``): deterministic maps
  (W_ob x rpm x damping models, runs of ``maps.duration``) at the B = 63 rate, probability maps
  (W_ob x rpm x samples x damping models) at the Monte Carlo rate, on 2 and on 100 cores (perfect
  scaling over shards assumed; other workflow steps not counted).

Kernels and the essential products are interleaved (``--repeats`` rounds, best of each kept) so
that both see the same machine load.  Writes ``benchmarks/results/kernel.json``::

    python benchmarks/bench_kernel.py [--duration 5] [--full-duration 1] [--repeats 1] [--out PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from drillstring.config import load_model, load_profile
from drillstring.fem import DOF_PER_NODE, V, W
from drillstring.provenance import stamp
from drillstring.results.files import write_json
from drillstring.stochastic import DAMPING_ID, PURPOSE, germ, random_modal_damping, sample_rng
from drillstring.integrator import CentralDifference, run_settings, simulate
from drillstring.projected_forces import RestrictedForces
from drillstring.timedomain import TimeDomainModel

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from reference_integrator import simulate_reference  # noqa: E402  (the tests' oracle of the integrator)

OUT = Path(__file__).with_name("results") / "kernel.json"


def monte_carlo_block(params, model, damping="rayleigh", rpm=(40.0, 60.0, 80.0), samples=20, wob_index=3):
    """The first block of a probability-map row: members (Omega, sample), one germ each (Sec. 5.4.3)."""
    delta = float(params.document["stochastic"]["map_dispersion"]["value"])
    seed = int(params.document["stochastic"]["seed"]["value"])
    c_det = model.lateral_modal_damping(damping)
    m = c_det.size
    members = [(ir, k) for ir in range(len(rpm)) for k in range(samples)]
    G = np.stack([germ(m, delta, sample_rng(seed, PURPOSE["probability_map"], DAMPING_ID[damping], wob_index, ir, k))
                  for ir, k in members])
    return np.array([rpm[ir] for ir, _ in members]), random_modal_damping(c_det, G)


def monte_carlo_shared_block(params, model, damping="rayleigh", rpm=tuple(np.arange(40.0, 141.0, 10.0)), samples=5):
    """The first block of a probability-map row with shared germs: 5 samples, each at the row's 11 speeds,
    one germ per sample (stream ``(probability_map, damping, k)``), so ``C_hat`` is (5, m, m) for 55 members
    in (sample, Omega) order (:func:`drillstring.maps.run_probability_shard`)."""
    delta = float(params.document["stochastic"]["map_dispersion"]["value"])
    seed = int(params.document["stochastic"]["seed"]["value"])
    c_det = model.lateral_modal_damping(damping)
    G = np.stack([germ(c_det.size, delta, sample_rng(seed, PURPOSE["probability_map"], DAMPING_ID[damping], k))
                  for k in range(samples)])
    return np.tile(np.asarray(rpm, dtype=float), samples), random_modal_damping(c_det, G)


def essential_blas(model, B: int, steps: int, rows: str) -> float:
    """Wall time (s) of ``steps`` rounds of the two lateral families' X @ P.T and G @ P at batch B
    (``nodal_stacked``: one product each way with both families' 2B rows, P of y; ``required``: the
    products exactly as the restricted kernel forms them, the ``kernel`` rows stacked the same way
    where :class:`~drillstring.projected_forces.RestrictedForces` stacks them; with the unbalance pass, the
    part of the step that the model's forces fix, ``floor``)."""
    rng = np.random.default_rng(0)
    mats = []
    restricted = RestrictedForces(model, np.zeros(1), 1e-4) if rows in ("kernel", "required") else None
    stacked = rows == "nodal_stacked" or (rows == "required" and restricted.stacked)
    families = (("y", V),) if stacked else (("y", V), ("z", W))
    n_b = 2 * B if stacked else B
    for f, comp in families:
        if restricted is not None:  # forward over the rows it projects, back over the rows that carry a force
            fwd, back = restricted.PF[f], restricted.PF[f][restricted.first_force_row:]
        else:
            P = model.families[f].P
            fwd = back = P if rows == "full" else P[np.flatnonzero(model.family_all[f] % DOF_PER_NODE == comp)]
        back = np.ascontiguousarray(back)
        mats.append((back, np.ascontiguousarray(fwd.T), rng.standard_normal((n_b, fwd.shape[1])),
                     rng.standard_normal((n_b, back.shape[0]))))
    t0 = time.perf_counter()
    for _ in range(steps):
        for P, PT, X, G in mats:
            X @ PT
            G @ P
    return time.perf_counter() - t0


def unbalance_pass(model, kw, steps: int, warm_steps: int = 200) -> float:
    """Wall time (s) of ``steps`` calls of the compiled unbalance pass (Gauss points of the eccentric
    elements: forces, moments and the torque of the lateral acceleration) on the state of a run of
    ``kw`` after ``warm_steps`` steps, with the arguments of the kernel's own last call (the pass
    overwrites its outputs only, so every call does the same work)."""
    import drillstring._kernels as K

    captured = {}
    original = K.unbalance

    def capture(*args):
        captured["args"] = args
        return original(*args)

    cfg = run_settings(model, kw["rpm"], warm_steps * model.params.analysis["time_step_reduced"], None, 0.01, None, None)
    integ = CentralDifference(model, cfg, kw["damping"], kw.get("lateral_modal_damping")).setup()
    K.unbalance = capture
    try:
        for n in range(cfg.n_steps):
            integ.step(n)
            integ.advance()
    finally:
        K.unbalance = original
    args = captured["args"]
    t0 = time.perf_counter()
    for _ in range(steps):
        original(*args)
    return time.perf_counter() - t0


def ainv_products(model, kw, steps: int) -> dict:
    """Wall time (s) of ``steps`` products of the two lateral right-hand sides with each member's dense
    ``A^-1``: one BLAS GEMM per member with the full matrix (``blas_gemm``, ``(B, 2, n) @ A^-T``) and the
    compiled product from the packed upper triangle (``packed``, the kernel's default); zeros where the
    lateral ``A^-1`` is diagonal."""
    import drillstring._kernels as K

    cfg = run_settings(model, kw["rpm"], 0.05, None, 0.01, None, None)
    integ = CentralDifference(model, cfg, kw["damping"], kw.get("lateral_modal_damping")).setup()
    plan = integ.compiled
    if plan is None or "R" not in plan:
        return {"blas_gemm": 0.0, "packed": 0.0}
    R, D = plan["R"], plan["D"]
    R[...] = np.random.default_rng(0).standard_normal(R.shape)
    Ainv = integ.ops["y"].Ainv.data
    ways = {}
    if "R_groups" in plan:  # shared germs: the kernel's grouped GEMM, and the same matrices once per member
        ways["grouped_gemm"] = lambda: np.matmul(plan["R_groups"], plan["AinvT"], out=plan["D_groups"])
        Ainv = np.repeat(Ainv, R.shape[0] // Ainv.shape[0], axis=0)
    AT = Ainv.transpose(0, 2, 1)
    iu = np.triu_indices(Ainv.shape[1])
    Ap = np.ascontiguousarray(Ainv[:, iu[0], iu[1]])
    out = {}
    ways.update({"blas_gemm": lambda: np.matmul(R, AT, out=D), "packed": lambda: K.sym_pair_product(Ap, R, D)})
    for name, fn in ways.items():
        fn()
        t0 = time.perf_counter()
        for _ in range(steps):
            fn()
        out[name] = time.perf_counter() - t0
    return out


class _NumpyGeometric:
    """The complete model's geometric forces evaluated by numpy (the sum of ``forces()``), as before the
    compiled element loop: the former operators of the ``full_dof`` section."""

    def __enter__(self):
        from drillstring.geometric import GeometricNonlinearity

        self.cls, self.saved = GeometricNonlinearity, GeometricNonlinearity.total
        GeometricNonlinearity.total = lambda self, q, qd, qdd: sum(self.forces(q, qd, qdd))
        return self

    def __exit__(self, *exc):
        self.cls.total = self.saved


def full_dof(params, duration: float, repeats: int) -> dict:
    """Step loops of the full-DOF model, former operators against the current ones (module docstring)."""
    forms = {"former": dict(forces="general", damping_form="spectral"), "new": dict(forces="auto", damping_form="auto")}
    out = {}
    for kind in ("simplified", "complete"):
        model = TimeDomainModel(params, "4n", 220e3, kind="full", geometric=kind == "complete")
        kw = dict(rpm=np.array([40.0]), damping="rayleigh")
        best = {}
        for _ in range(repeats):
            for name, form in forms.items():
                with (_NumpyGeometric() if name == "former" and kind == "complete" else _Nothing()):
                    step_loop(model, kw, 0.01, **form)  # warm-up (compilation, caches)
                    best[name] = min(best.get(name, np.inf), step_loop(model, kw, duration, **form))
        dt = params.analysis["time_step_full"]
        out[kind] = {"dof": model.string.n_dof, "dt_s": dt, "steps": int(round(duration / dt)) + 1,
                     "wall_s": best, "wall_s_per_simulated_s": {k: v / duration for k, v in best.items()},
                     "speedup_new_vs_former": best["former"] / best["new"]}
    return out


class _Nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return None


def step_loop(model, kw, duration, forces: str = "auto", damping_form: str = "auto") -> float:
    """Wall time (s) of the step loop alone (set-up excluded) of the new kernel."""
    cfg = run_settings(model, kw["rpm"], duration, None, 0.01, None, None)
    integ = CentralDifference(model, cfg, kw["damping"], kw.get("lateral_modal_damping"), forces=forces,
                              damping_form=damping_form).setup()
    t0 = time.perf_counter()
    for n in range(cfg.n_steps + 1):
        w = integ.step(n)
        integ.record(n, w)
        if n == cfg.n_steps:
            break
        integ.advance()
    return time.perf_counter() - t0


def profile_projection(rates: dict) -> dict:
    """Projected wall time (h) of each profile's maps on 2 and 100 cores from the measured rates."""
    out = {}
    for name in ("quick", "paper", "full"):
        prof = load_profile(name)
        m, pm = prof["maps"], prof["probability_maps"]
        det = len(m["wob"]) * len(m["rpm"]) * len(m["damping_models"]) * m["duration"]
        prob = len(pm["wob"]) * len(pm["rpm"]) * pm["samples"] * len(pm["damping_models"]) * pm["duration"]
        row = {"deterministic_simulated_s": det, "probability_simulated_s": prob}
        for kernel in ("reference", "new"):
            mc = "monte_carlo_shared_55" if pm["germs"] == "shared" else "monte_carlo_60"
            core_s = det / rates["batch_63"][kernel] + prob / rates[mc][kernel]
            row[kernel] = {"core_h": core_s / 3600, "wall_h_2_cores": core_s / 2 / 3600,
                           "wall_h_100_cores": core_s / 100 / 3600}
        out[name] = row
    return out


def numba_warmup(model) -> dict:
    """First calls of the compiled kernels (compilation, or loading the cache), outside the timed runs."""
    import drillstring._kernels as K

    t0 = time.perf_counter()
    simulate(model, [60.0, 80.0], duration=0.05)
    C = np.broadcast_to(np.diag(model.lateral_modal_damping("rayleigh")), (2,) + (model.families["y"].n,) * 2)
    simulate(model, [60.0, 80.0], duration=0.05, lateral_modal_damping=np.array(C))
    hits = sum(sum(f.stats.cache_hits.values()) for f in vars(K).values() if hasattr(f, "stats"))
    misses = sum(sum(f.stats.cache_misses.values()) for f in vars(K).values() if hasattr(f, "stats"))
    return {"first_calls_s": time.perf_counter() - t0, "cache_hits": hits, "cache_misses": misses}


def _blas_info() -> dict:
    """The BLAS library and its kernel (OpenBLAS: the core type it picked), the CPU and the relevant
    environment, so that a result names the machine it comes from."""
    from threadpoolctl import threadpool_info

    cpu = ""
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                   if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    blas = [{k: i.get(k) for k in ("internal_api", "version", "architecture", "num_threads")}
            for i in threadpool_info() if i.get("user_api") == "blas"]
    import numba

    return {"cpu": cpu, "blas": blas, "numba_cpu": numba.config.CPU_NAME or "host",
            "env": {k: os.environ.get(k) for k in ("OPENBLAS_CORETYPE", "NUMBA_CPU_NAME") if os.environ.get(k)}}


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=5.0, help="simulated time per run (s)")
    ap.add_argument("--repeats", type=int, default=1, help="interleaved rounds (the best of each is kept)")
    ap.add_argument("--full-duration", type=float, default=1.0, help="simulated time of the full-DOF runs (s)")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    params = load_model()
    model = TimeDomainModel(params, "4n", 160e3, kind="reduced")
    dt = params.analysis["time_step_reduced"]
    steps = int(round(args.duration / dt)) + 1
    rpm21 = np.arange(40, 141, 5.0)
    rpm_mc, C_hat = monte_carlo_block(params, model)
    rpm_sh, C_sh = monte_carlo_shared_block(params, model)
    cases = {
        "one_at_a_time": dict(rpm=rpm21[:1], damping="rayleigh"),
        "batch_21": dict(rpm=rpm21, damping="rayleigh"),
        "batch_63": dict(rpm=np.repeat(rpm21, 3), damping=["rayleigh", "adapted", "polynomial"] * 21),
        "monte_carlo_60": dict(rpm=rpm_mc, damping="rayleigh", lateral_modal_damping=C_hat, on_divergence="flag"),
        "monte_carlo_shared_55": dict(rpm=rpm_sh, damping="rayleigh", lateral_modal_damping=C_sh, on_divergence="flag"),
    }
    best = {name: {} for name in cases}
    with threadpool_limits(limits=1, user_api="blas"):
        warm = numba_warmup(model)
        for _ in range(args.repeats):
            for name, kw in cases.items():
                B = len(kw["rpm"])
                for kernel in ("reference", "auto"):
                    t0 = time.perf_counter()
                    run = simulate_reference if kernel == "reference" else simulate  # "auto": simulate's default
                    C = kw.get("lateral_modal_damping")
                    if kernel == "reference" and C is not None and C.shape[0] < B:  # the oracle: one per member
                        C = np.repeat(C, B // C.shape[0], axis=0)
                    run(model, kw["rpm"], kw["damping"], duration=args.duration, lateral_modal_damping=C,
                        on_divergence=kw.get("on_divergence", "raise"))
                    wall = time.perf_counter() - t0
                    best[name][kernel] = min(best[name].get(kernel, np.inf), wall)
                best[name]["loop"] = min(best[name].get("loop", np.inf), step_loop(model, kw, args.duration))
                for rows in ("full", "nodal", "nodal_stacked", "kernel", "required"):
                    key = f"essential_{rows}"
                    best[name][key] = min(best[name].get(key, np.inf), essential_blas(model, B, steps, rows))
                best[name]["unbalance"] = min(best[name].get("unbalance", np.inf), unbalance_pass(model, kw, steps))
                ai = ainv_products(model, kw, steps)
                for k, v in ai.items():
                    best[name][f"ainv_{k}"] = min(best[name].get(f"ainv_{k}", np.inf), v)
                if name == "monte_carlo_60":  # the step loop with a GEMM per member instead
                    CentralDifference.PACKED_AINV = False
                    try:
                        best[name]["loop_gemm"] = min(best[name].get("loop_gemm", np.inf), step_loop(model, kw, args.duration))
                    finally:
                        CentralDifference.PACKED_AINV = True
        full = full_dof(params, args.full_duration, args.repeats)
    res = {"duration_s": args.duration, "steps": steps, "repeats": args.repeats, "n_modes": model.n_modes,
           "lateral_modes": model.families["y"].n, "wob_kN": 160.0, "blas_threads": 1, "numba_warmup": warm}
    rates = {}
    for name, kw in cases.items():
        B = len(kw["rpm"])
        b = best[name]
        # what the model's forces and damping fix: the required products, the unbalance pass and (dense
        # damping) each member's A^-1 read once, by the cheaper of the two ways of forming the product
        ainv = b.get("ainv_grouped_gemm", min(b["ainv_blas_gemm"], b["ainv_packed"]))
        floor = b["essential_required"] + b["unbalance"] + ainv
        rates[name] = {"reference": B * args.duration / b["reference"], "new": B * args.duration / b["auto"]}
        res[name] = {
            "batch": B,
            "wall_s": {"reference": b["reference"], "new": b["auto"], "new_step_loop": b["loop"],
                       "essential_full": b["essential_full"], "essential_nodal": b["essential_nodal"],
                       "essential_kernel_rows": b["essential_kernel"],
                       "essential_nodal_stacked": b["essential_nodal_stacked"],
                       "required_products": b["essential_required"], "unbalance_pass": b["unbalance"],
                       "ainv_products_blas_gemm": b["ainv_blas_gemm"], "ainv_products_packed": b["ainv_packed"],
                       **({"ainv_products_grouped_gemm": b["ainv_grouped_gemm"]} if "ainv_grouped_gemm" in b else {}),
                       "floor": floor, **({"new_step_loop_gemm": b["loop_gemm"]} if "loop_gemm" in b else {})},
            "simulated_s_per_wall_s_per_core": rates[name],
            "speedup_new_vs_reference": b["reference"] / b["auto"],
            "new_over_essential_nodal": b["auto"] / b["essential_nodal"],
            "new_over_essential_nodal_stacked": b["auto"] / b["essential_nodal_stacked"],
            "new_over_essential_full": b["auto"] / b["essential_full"],
            "new_over_essential_kernel_rows": b["auto"] / b["essential_kernel"],
            "loop_over_essential_kernel_rows": b["loop"] / b["essential_kernel"],
            "loop_over_essential_nodal": b["loop"] / b["essential_nodal"],
            "loop_over_essential_full": b["loop"] / b["essential_full"],
            "reference_over_essential_full": b["reference"] / b["essential_full"],
            "floor_over_essential_nodal": floor / b["essential_nodal"],
            "floor_over_essential_nodal_stacked": floor / b["essential_nodal_stacked"],
            "loop_over_floor": b["loop"] / floor,
            **({"loop_gemm_over_loop": b["loop_gemm"] / b["loop"]} if "loop_gemm" in b else {}),
        }
    # shared germs against one germ per member, per member and simulated second, in the same run
    per_member = {name: best[name]["loop"] / len(cases[name]["rpm"]) for name in ("monte_carlo_60", "monte_carlo_shared_55")}
    res["monte_carlo_shared_over_per_member_loop"] = per_member["monte_carlo_shared_55"] / per_member["monte_carlo_60"]
    res["projected_maps"] = profile_projection(rates)
    res["full_dof"] = full
    res["blas"] = _blas_info()
    meta = stamp(params, None, cpus=os.cpu_count())
    meta["parameter_file"] = os.path.relpath(meta["parameter_file"])  # no path of this machine in the JSON
    write_json(args.out, res, meta)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
