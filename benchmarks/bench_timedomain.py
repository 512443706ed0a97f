"""Benchmark of the time integration: seconds of wall time per simulated second.

Measures, in one run (the machine is shared, so only ratios measured together
are meaningful):

* the reduced model (500 modes) one drilling condition at a time and batched,
  B = 1, 8, 32, 128 (wall time per member);
* the full model (every DOF, simplified);
* ``scipy.integrate.solve_ivp`` (RK45, explicit, adaptive) on the same reduced problem.

Writes ``benchmarks/results/timedomain.json``::

    python benchmarks/bench_timedomain.py [--duration 5] [--batches 1 8 32 128]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
import scipy.integrate

from drillstring.config import load_model
from drillstring.provenance import stamp
from drillstring.results.files import write_json
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel, rpm_to_rad_s

OUT = Path(__file__).with_name("results") / "timedomain.json"


def reduced_ode(model: TimeDomainModel, rpm: float, damping: str):
    """First-order form of the reduced model for solve_ivp (bit torque explicit, no lagged accelerations)."""
    Omega = np.array([rpm_to_rad_s(rpm)])
    fams = model.families
    sizes = [fams[f].n for f in ("y", "z", "torsion")]
    n = sum(sizes)
    cdiag = {f: model.lateral_modal_damping(damping) for f in ("y", "z")}
    p = model.params
    om_t = fams["torsion"].omega
    cdiag["torsion"] = p.damping["torsional_b1"] + p.damping["torsional_b2"] * om_t**2
    f_top = fams["torsion"].to_generalised(model.topdrive_force(Omega))
    zeros = np.zeros((1, model.n_all))

    def rhs(t, y):
        x, xd = y[:n], y[n:]
        q = np.zeros((1, model.n_all))
        qd = np.zeros((1, model.n_all))
        off = 0
        parts = {}
        for f, k in zip(("y", "z", "torsion"), sizes):
            parts[f] = (x[off:off + k], xd[off:off + k])
            q[:, model.family_all[f]] = fams[f].to_physical(x[None, off:off + k])
            qd[:, model.family_all[f]] = fams[f].to_physical(xd[None, off:off + k])
            off += k
        F = model.nonlinear_forces(q, qd, zeros, Omega * t, Omega, include_bit=True)
        acc = []
        for f in ("y", "z", "torsion"):
            xf, xdf = parts[f]
            G = fams[f].to_generalised(F[:, model.family_all[f]])[0]
            if f == "torsion":
                G = G + f_top[0]
            acc.append(G - cdiag[f] * xdf - fams[f].omega**2 * xf)
        return np.concatenate([xd, np.concatenate(acc)])

    return rhs, 2 * n


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=5.0, help="simulated seconds per measurement")
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 8, 32, 128])
    ap.add_argument("--full-duration", type=float, default=0.5)
    ap.add_argument("--ivp-duration", type=float, default=2.0)
    args = ap.parse_args(argv)
    params = load_model()
    wob, damping = 220e3, "rayleigh"
    model = TimeDomainModel(params, "4n", wob, kind="reduced")
    results = {"duration_s": args.duration, "wob_kN": wob / 1e3, "n_modes": model.n_modes, "batched": {}}

    # one at a time: B runs of one member each, timed for B = 1 (a single run)
    t_single, _ = timed(lambda: simulate(model, [60.0], damping, duration=args.duration))
    results["reduced_one_at_a_time_s_per_sim_s"] = t_single / args.duration
    for B in args.batches:
        rpm = np.linspace(40, 140, B)
        t, _ = timed(lambda: simulate(model, rpm, damping, duration=args.duration))
        results["batched"][str(B)] = {
            "wall_s": t,
            "s_per_sim_s_per_member": t / args.duration / B,
            "speedup_vs_one_at_a_time": (t_single / args.duration) / (t / args.duration / B),
        }

    full = TimeDomainModel(params, "4n", wob, kind="full")
    t_full, _ = timed(lambda: simulate(full, [60.0], damping, duration=args.full_duration))
    results["full_s_per_sim_s"] = t_full / args.full_duration
    results["full_dof"] = full.string.n_dof

    rhs, n_state = reduced_ode(model, 60.0, damping)
    t_ivp, sol = timed(lambda: scipy.integrate.solve_ivp(rhs, (0.0, args.ivp_duration), np.zeros(n_state),
                                                         method="RK45", rtol=1e-6, atol=1e-9))
    results["solve_ivp_rk45_s_per_sim_s"] = t_ivp / args.ivp_duration
    results["solve_ivp_rhs_evaluations"] = int(sol.nfev)
    results["ratios"] = {
        "full_over_reduced": results["full_s_per_sim_s"] / results["reduced_one_at_a_time_s_per_sim_s"],
        "solve_ivp_over_central_difference": results["solve_ivp_rk45_s_per_sim_s"] / results["reduced_one_at_a_time_s_per_sim_s"],
        "best_batched_speedup": max(v["speedup_vs_one_at_a_time"] for v in results["batched"].values()),
    }
    meta = stamp(params, None, machine=platform.machine(), cpus=os.cpu_count(), numpy=np.__version__)
    meta["parameter_file"] = os.path.relpath(meta["parameter_file"])  # no path of this machine in the JSON
    write_json(OUT, results, meta)
    print(json.dumps(results, indent=1))


if __name__ == "__main__":
    main()
