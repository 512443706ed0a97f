"""Benchmark of the map kernel: the reduced model's step, batched over top speeds.

Reports, measured in one run on one core (BLAS capped at one thread):

* simulated seconds per wall second per core, one drilling condition at a time
  and batched (B = the 21 top speeds of one W_ob row, and 63 = three damping models);
* the machine's measured single-thread DGEMM throughput (GFLOP/s, 1000^3 product),
  and the fraction of it the step kernel reaches (its flop count is the
  modal <-> physical products, which dominate: 4 B n_phys n_modes per family);
* the projected wall time of the paper maps (3 x 441 runs of 100 s) on 2 cores.

Writes ``benchmarks/results/maps.json``::

    python benchmarks/bench_maps.py [--duration 5]
"""

from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from drillstring.config import load_model
from drillstring.provenance import stamp
from drillstring.results.files import write_json
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel

OUT = Path(__file__).with_name("results") / "maps.json"


def gemm_gflops(n: int = 1000, repeats: int = 3) -> float:
    a, b = np.random.default_rng(0).random((2, n, n))
    a @ b
    best = np.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        a @ b
        best = min(best, time.perf_counter() - t0)
    return 2.0 * n**3 / best / 1e9


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=5.0)
    args = ap.parse_args(argv)
    params = load_model()
    model = TimeDomainModel(params, "4n", 160e3, kind="reduced")
    rpm21 = np.arange(40, 141, 5.0)
    res = {"duration_s": args.duration, "n_modes": model.n_modes}
    with threadpool_limits(limits=1, user_api="blas"):
        res["gemm_gflops_1_thread"] = gemm_gflops()
        cases = {
            "one_at_a_time": (rpm21[:1], "rayleigh"),
            "batch_21": (rpm21, "rayleigh"),
            "batch_63": (np.repeat(rpm21, 3), ["rayleigh", "adapted", "polynomial"] * 21),
        }
        for name, (rpm, damping) in cases.items():
            t0 = time.perf_counter()
            simulate(model, rpm, damping, duration=args.duration)
            wall = time.perf_counter() - t0
            B = len(rpm)
            steps = int(round(args.duration / params.analysis["time_step_reduced"]))
            flops = 0.0
            for fam in model.families.values():
                flops += 4.0 * B * fam.P.shape[0] * fam.P.shape[1] * steps
            res[name] = {
                "batch": B,
                "wall_s": wall,
                "simulated_s_per_wall_s_per_core": B * args.duration / wall,
                "kernel_gflops": flops / wall / 1e9,
            }
            res[name]["fraction_of_gemm"] = res[name]["kernel_gflops"] / res["gemm_gflops_1_thread"]
    base = res["one_at_a_time"]["simulated_s_per_wall_s_per_core"]
    for name in ("batch_21", "batch_63"):
        res[name]["speedup_vs_one_at_a_time"] = res[name]["simulated_s_per_wall_s_per_core"] / base
    rate = res["batch_21"]["simulated_s_per_wall_s_per_core"]
    res["projected_paper_maps_wall_min_on_2_cores"] = 3 * 441 * 100.0 / rate / 2 / 60
    meta = stamp(params, None, cpus=os.cpu_count())
    meta["parameter_file"] = os.path.relpath(meta["parameter_file"])  # no path of this machine in the JSON
    write_json(OUT, res, meta)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
