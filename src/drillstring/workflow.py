"""Simulation steps of the Snakemake workflow, one function per result file.

Each step reads the validated parameters and profile, computes, and writes one
stamped result file atomically.  Plotting lives in ``notebooks/``; restyling a
figure never reruns these steps.

Run one step by hand with::

    python -m drillstring.workflow modal_convergence --profile quick --out results/quick/modal_convergence.npz
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
from pathlib import Path

import numpy as np

from .config import load_model, load_profile
from .damping import MODELS, damping_model, fit_all, reference_points
from .fem import DrillString
from .modal import lateral_shapes_at, mac_diagonal, modal_analysis
from .provenance import stamp, write_json, write_npz

log = logging.getLogger("drillstring.workflow")

STEPS = {}


def step(fn):
    STEPS[fn.__name__] = fn
    return fn


@step
def modal_convergence(params, profile, out: Path) -> None:
    """Natural frequencies of every convergence mesh and the MAC against the reference (Sec. 5.1)."""
    wob = profile["wob_reference"] * 1e3
    meshes = list(profile["mesh.convergence"])
    ref_name = profile["mesh.mac_reference"]
    n_mac = int(profile["mesh.mac_modes"])
    results, arrays = {}, {}
    for name in dict.fromkeys(meshes + [ref_name]):
        t0 = time.perf_counter()
        model = DrillString(params, name, wob)
        results[name] = (model, modal_analysis(model))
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
    meta = stamp(params, profile, wob_N=wob, meshes=meshes, mac_reference=ref_name, mac_modes=n_mac,
                 frequency_threshold_hz=params.analysis["frequency_threshold"])
    write_npz(out, metadata=meta, **arrays)


@step
def linear_model(params, profile, out: Path) -> None:
    """Modes of the simulation mesh at the reference W_ob, damping fits and their dimensional form."""
    wob = profile["wob_reference"] * 1e3
    model = DrillString(params, profile["mesh.simulation"], wob)
    res = modal_analysis(model)
    omega_1 = float(res.families["y"].omega[0])
    wstar, xi = reference_points(params)
    fits = fit_all(params)
    threshold = params.analysis["frequency_threshold"]
    lat = res.families["y"].omega
    inside = lat[lat / (2 * np.pi) <= threshold]
    damping = {}
    for name in MODELS:
        dm = damping_model(params, name, omega_1)
        damping[name] = {
            "dimensionless": dict(zip(dm.fit.names, dm.fit.coefficients.tolist())),
            "dimensional": dm.dimensional_coefficients,
            "used_points": (dm.fit.used_points + 1).tolist(),
            "residual_norm": dm.fit.residual_norm,
            "max_abs_residual_used": float(np.max(np.abs(dm.fit.ratio(wstar[dm.fit.used_points]) - xi[dm.fit.used_points]))),
            "ratio_at_modes": dm.ratio(inside).tolist(),
        }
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Run one simulation step of the workflow.")
    ap.add_argument("step", choices=sorted(STEPS))
    ap.add_argument("--profile", default="paper")
    ap.add_argument("--config", default=None)
    ap.add_argument("--out", required=True)
    ap.add_argument("--log", default=None)
    args = ap.parse_args(argv)
    handlers = [logging.StreamHandler(sys.stderr)]
    if args.log:
        Path(args.log).parent.mkdir(parents=True, exist_ok=True)
        handlers.append(logging.FileHandler(args.log, mode="w"))
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s", handlers=handlers)
    params = load_model(args.config)
    profile = load_profile(args.profile)
    t0 = time.perf_counter()
    STEPS[args.step](params, profile, Path(args.out))
    log.info("%s done in %.1f s -> %s", args.step, time.perf_counter() - t0, args.out)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
