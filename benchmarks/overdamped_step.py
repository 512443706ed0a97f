"""Accuracy of the reduced model's time step with the heavily over-damped modes of damping model 3.

Model 3 (Eq. 4.12 interpolated through the kept points of Table 4.1) gives damping ratios above 1
to about 40 % of the kept lateral modes (xi reaches ~25 at the last one).  The centred damping of the
central-difference scheme stays stable for any damping, but the fast root of such a mode becomes a
slowly decaying alternating one.  This study asks whether that costs accuracy at the text's step
dt = 1e-2 s: each drilling case runs with the three damping models at dt = 1e-2 s and at dt/4, and
the indicators (S, the largest radial displacement over the clearance, contact share, whirl) are
compared.  Model 1 (no mode above xi = 0.05) measures the step's own error in the same run.

Writes ``benchmarks/results/overdamped_step.json``::

    python benchmarks/overdamped_step.py [--duration 100]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from drillstring.config import load_model
from drillstring.damping import MODELS, damping_model
from drillstring.provenance import stamp
from drillstring.results.files import write_json
from drillstring.integrator import simulate
from drillstring.timedomain import TimeDomainModel

OUT = Path(__file__).with_name("results") / "overdamped_step.json"
CASES = {"c100_80": (100.0, 80.0), "c220_40": (220.0, 40.0), "c220_60": (220.0, 60.0), "c160_105": (160.0, 105.0)}
INDICATORS = ("severity_index", "max_radial_over_clearance_observation", "contact_share_observation",
              "whirl_frequency_hz", "backward_whirl")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=100.0)
    ap.add_argument("--mesh", default="4n")
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    params = load_model()
    dt0 = float(params.analysis["time_step_reduced"])
    cases = {}
    for name, (wob, rpm) in CASES.items():
        model = TimeDomainModel(params, args.mesh, wob * 1e3, kind="reduced")
        om = model.families["y"].omega
        xi = damping_model(params, "polynomial", model.omega_1).ratio(om)
        entry = {"modes_per_family": int(om.size), "last_mode_hz": float(om[-1] / (2 * np.pi)),
                 "last_mode_wstar": float(om[-1] / model.omega_1), "model3_xi_last": float(xi[-1]),
                 "model3_modes_xi_above_1": int(np.sum(xi > 1)), "runs": {}}
        for dt in (dt0, dt0 / 4):
            t0 = time.perf_counter()
            res = simulate(model, [rpm] * len(MODELS), list(MODELS), duration=args.duration, dt=dt, output_dt=dt0)
            reg = model.regime(res)
            entry["runs"][f"{dt:g}"] = {"wall_s": time.perf_counter() - t0,
                                        **{m: {k: reg.member(i)[k] for k in INDICATORS} for i, m in enumerate(MODELS)}}
        coarse, fine = entry["runs"][f"{dt0:g}"], entry["runs"][f"{dt0 / 4:g}"]
        entry["change_with_step"] = {m: {k: float(coarse[m][k]) - float(fine[m][k]) for k in INDICATORS[:4]}
                                     for m in MODELS}
        cases[name] = entry
        print(name, {m: {k: round(v, 4) for k, v in d.items()} for m, d in entry["change_with_step"].items()}, flush=True)
    write_json(args.out, {"duration_s": args.duration, "dt_s": [dt0, dt0 / 4], "cases": cases},
               metadata=stamp(params, benchmark="overdamped_step", mesh=args.mesh))


if __name__ == "__main__":
    main()
