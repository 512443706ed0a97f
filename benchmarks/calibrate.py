"""One-minute calibration: what README command 1 (and the other profiles) will cost on *this* machine.

Per-core speed differs by CPU (and by the BLAS kernel OpenBLAS picks) more than by most code changes, so
the README's cost table holds only for the machine it was measured on; this script prints the same three
profiles with their cost here.  This script measures, on one
core with one BLAS thread, the rates that the default run is made of, each on a short run:

* a deterministic-map batch (reduced model, mesh 4n, 63 members: three damping laws x 21 top speeds),
  simulated seconds per wall second per core;
* a Monte Carlo block with shared germs (55 members: 5 samples, each with its dense random lateral
  damping, at 11 speeds, Sec. 5.4.3), and one with a germ per member (60 members), for the profiles
  whose ``probability_maps.germs`` is ``per_point``;
* the full-DOF model, simplified and complete (wall seconds per simulated second);

and projects every profile (``config/profiles/``): the maps at the batch rate, the probability maps at
the Monte Carlo rate, six full-DOF runs of ``time_histories.full_duration`` (three cases x simplified
and complete), and every other job (modes, FRF bands, identification, figures, manuscript) scaled
from the reference run (``benchmarks/results/workflow_paper.json``, plus the jobs added since,
``ADDED_SINCE_REFERENCE_CORE_S``) by the ratio of this machine's map rate to the reference machine's
(``REFERENCE_MAP_RATE``, measured beside it).  The wall time on N
cores is the core time over N, but never below the longest single job.  Writes
``benchmarks/results/calibration.json`` (or ``--out``) and prints the projection::

    python benchmarks/calibrate.py [--seconds 4.0] [--cores 2]

Under ``OPENBLAS_CORETYPE=Haswell NUMBA_CPU_NAME=haswell`` it projects an AVX2-only machine.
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

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kernel import _blas_info, monte_carlo_block, monte_carlo_shared_block, step_loop  # noqa: E402

from drillstring.config import load_model, load_profile  # noqa: E402
from drillstring.provenance import stamp
from drillstring.results.files import write_json  # noqa: E402
from drillstring.timedomain import TimeDomainModel  # noqa: E402

RESULTS = Path(__file__).with_name("results")
OUT = RESULTS / "calibration.json"
FULL_RUNS = {"simplified": 3, "complete": 3}  # Figs. 5.5-5.7 and D.1-D.3: three cases, both models
SIMULATION_FAMILIES = ("map_shard", "probability_shard", "time_history_full")
#: the map-batch rate (simulated s per wall s per core, B = 63) of the reference machine, measured by
#: bench_kernel.py on 2026-12-15 beside the reference run of workflow_paper.json (benchmarks/results/README.md)
REFERENCE_MAP_RATE = 341.0
#: core-seconds of the jobs added to the default run after the reference run of workflow_paper.json (2026-12-15),
#: at the reference machine's speed: the claims' ensembles (identification candidates 1,048 s instead of 234 s,
#: the lever-arm comparison 163 s instead of 35 s, the time histories 35 s more), the torque budget (34 s)
#: and the sensitivity study (5 candidates of 91 s), measured 2026-12-19/20 on this machine with a second job
ADDED_SINCE_REFERENCE_CORE_S = 814 + 128 + 35 + 34 + 5 * 91


def measure(seconds: float) -> dict:
    """The rates of this machine (module docstring), one core, one BLAS thread."""
    params = load_model()
    model = TimeDomainModel(params, "4n", 160e3, kind="reduced")
    rpm21 = np.arange(40, 141, 5.0)
    rpm_mc, C_hat = monte_carlo_block(params, model)
    rpm_sh, C_sh = monte_carlo_shared_block(params, model)
    batches = {
        "map_batch_63": (dict(rpm=np.repeat(rpm21, 3), damping=["rayleigh", "adapted", "polynomial"] * 21), seconds),
        "monte_carlo_60": (dict(rpm=rpm_mc, damping="rayleigh", lateral_modal_damping=C_hat), seconds),
        "monte_carlo_shared_55": (dict(rpm=rpm_sh, damping="rayleigh", lateral_modal_damping=C_sh), seconds),
    }
    rates = {}
    with threadpool_limits(limits=1, user_api="blas"):
        for name, (kw, duration) in batches.items():
            step_loop(model, kw, 0.05)  # warm-up: compilation or the numba cache
            wall = step_loop(model, kw, duration)
            rates[name] = {"members": len(kw["rpm"]), "simulated_s": duration, "wall_s": wall,
                           "simulated_s_per_wall_s_per_core": len(kw["rpm"]) * duration / wall}
        for kind in FULL_RUNS:
            full = TimeDomainModel(params, "4n", 220e3, kind="full", geometric=kind == "complete")
            kw = dict(rpm=np.array([40.0]), damping="rayleigh")
            step_loop(full, kw, 0.01)
            duration = seconds / 8.0
            wall = step_loop(full, kw, duration)
            rates[f"full_{kind}"] = {"simulated_s": duration, "wall_s": wall, "wall_s_per_simulated_s": wall / duration}
    return rates


def reference() -> dict:
    """The reference machine's map rate and the core time of the jobs that are not simulations."""
    flow = json.loads((RESULTS / "workflow_paper.json").read_text())
    fam = flow["families"]
    other = sum(v["wall_s_total"] for k, v in fam.items() if k not in SIMULATION_FAMILIES) + ADDED_SINCE_REFERENCE_CORE_S
    longest_other = max(v["wall_s_max"] for k, v in fam.items() if k not in SIMULATION_FAMILIES)
    return {"map_rate": REFERENCE_MAP_RATE,
            "other_core_s": other, "longest_other_s": longest_other}


def project(rates: dict, ref: dict, cores: list[int]) -> dict:
    """Core time per family and wall time on each number of cores, for every profile."""
    scale = ref["map_rate"] / rates["map_batch_63"]["simulated_s_per_wall_s_per_core"]
    out = {}
    for name in ("quick", "paper", "full"):
        prof = load_profile(name)
        m, pm, th = prof["maps"], prof["probability_maps"], prof["time_histories"]
        det = len(m["wob"]) * len(m["rpm"]) * len(m["damping_models"]) * m["duration"]
        prob = len(pm["wob"]) * len(pm["rpm"]) * pm["samples"] * len(pm["damping_models"]) * pm["duration"]
        full_runs = {k: n * th["full_duration"] * rates[f"full_{k}"]["wall_s_per_simulated_s"] for k, n in FULL_RUNS.items()}
        core = {
            "maps": det / rates["map_batch_63"]["simulated_s_per_wall_s_per_core"],
            "probability_maps": prob / rates["monte_carlo_shared_55" if pm["germs"] == "shared" else "monte_carlo_60"][
                "simulated_s_per_wall_s_per_core"],
            "full_dof": sum(full_runs.values()),
            "other_jobs": ref["other_core_s"] * scale if name == "paper" else None,
        }
        longest = max(th["full_duration"] * rates["full_complete"]["wall_s_per_simulated_s"], ref["longest_other_s"] * scale)
        row = {"core_s": core, "longest_job_s": longest}
        if core["other_jobs"] is not None:
            total = sum(core.values())
            row["core_h"] = total / 3600
            row["wall_h"] = {str(n): max(total / n, longest) / 3600 for n in cores}
        out[name] = row
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=4.0, help="simulated seconds per reduced batch (full runs: 1/8)")
    ap.add_argument("--cores", type=int, nargs="+", default=[2], help="core counts to project the wall time on")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    if not args.seconds > 0:
        ap.error(f"--seconds {args.seconds!r}: must be > 0")
    if any(n < 1 for n in args.cores):
        ap.error(f"--cores {args.cores}: every core count must be >= 1")
    t0 = time.perf_counter()
    rates = measure(args.seconds)
    ref = reference()
    res = {"rates": rates, "reference": ref, "projection": project(rates, ref, args.cores),
           "machine": _blas_info(), "calibration_wall_s": time.perf_counter() - t0}
    meta = stamp(load_model(), None, cpus=os.cpu_count())
    meta["parameter_file"] = os.path.relpath(meta["parameter_file"])
    write_json(args.out, res, meta)
    paper = res["projection"]["paper"]
    print(f"machine: {res['machine']['cpu']}, BLAS {[b['architecture'] for b in res['machine']['blas']]}")
    for k, v in paper["core_s"].items():
        print(f"  {k:>17}: {v / 3600:6.2f} core-h")
    for n, h in paper["wall_h"].items():
        print(f"README command 1 (paper profile) on {n} cores: about {h:.2f} h (core time {paper['core_h']:.2f} h)")
    print()
    print(profiles_table(res["projection"], args.cores))


def profiles_table(projection: dict, cores: list[int]) -> str:
    """The README's three profiles with their cost on this machine, as a Markdown table.

    The jobs that are not simulations are projected for the paper profile only; the full profile runs
    the same ones on larger grids, so its row adds the paper's (a lower bound), and the quick row counts
    its simulations alone (its tests, notebooks and manuscript take minutes)."""
    other = projection["paper"]["core_s"]["other_jobs"]
    head = "| profile | core-hours | " + " | ".join(f"on {n} cores" for n in cores) + " |"
    rows = [head, "|---|---|" + "---|" * len(cores)]
    for name, note in (("quick", " (simulations only)"), ("paper", ""), ("full", " (at least)")):
        row = projection[name]
        core = sum(v for k, v in row["core_s"].items() if k != "other_jobs") + (other if name != "quick" else 0.0)
        longest = row["longest_job_s"] if name != "quick" else 0.0  # the reference's longest job is a paper job
        walls = [max(core / n, longest) / 3600 for n in cores]
        rows.append(f"| `{name}`{note} | {core / 3600:.2f} | " + " | ".join(f"{h:.2f} h" for h in walls) + " |")
    return "\n".join(rows)


if __name__ == "__main__":
    main()
