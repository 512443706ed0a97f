"""Numbers for the manuscript: every quantitative claim of the dissertation next to ours.

``python -m drillstring.report --profile paper --out manuscript/build/paper/numbers.json``
reads the result files of a profile and writes one JSON document that the Typst
manuscript reads; no number in the manuscript is typed by hand.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from .config import ConfigError, OneLineParser, load_model, load_profile
from .provenance import read_npz, stamp, write_json

ROOT = Path(__file__).resolve().parents[2]


def _rel(ours: float, theirs: float) -> float:
    return (ours - theirs) / theirs


def _maps_summary(path: Path) -> dict | None:
    """The map's shares, by :func:`drillstring.indicators.map_statistics` (the figures' definition)."""
    if not path.exists():
        return None
    import xarray as xr

    from .indicators import map_statistics
    from .map_analysis import no_nan

    with xr.open_dataset(path, engine="h5netcdf") as d:
        flags = {k: d[k].values[0].astype(int) for k in ("severe", "backward_whirl", "contact", "diverged")}
        stats = map_statistics(d.wob.values, d.rpm.values, **flags)
    return no_nan(stats)  # valid JSON, as the figures write it


def _pmaps_summary(path: Path) -> dict | None:
    """The probability map's classes and intervals, by :mod:`drillstring.map_analysis` (the figures' definitions)."""
    if not path.exists():
        return None
    import xarray as xr

    from .map_analysis import probability_classes, wilson_half_width

    with xr.open_dataset(path, engine="h5netcdf") as d:
        ps, pb = d.p_severe.values[0], d.p_backward.values[0]
        lo, hi = d.p_severe_low.values[0], d.p_severe_high.values[0]
        n = d.valid_count.values[0]
    severe = probability_classes(ps, n > 0)
    return {
        "points": int(ps.size),
        "samples": int(np.max(n)),
        "always_severe_fraction": severe["always"] / ps.size,
        "never_severe_fraction": severe["never"] / ps.size,
        "mean_p_backward": float(np.nanmean(pb)),
        "max_wilson_half_width": float(np.nanmax(wilson_half_width(lo, hi))),
    }


def collect(profile_name: str, model=None) -> dict:
    """Every number the report shows, for the results of ``profile_name`` made with the model file ``model``.

    ``profile_name`` is a size name or the path of its profile file (the results folder is named
    after the file).
    """
    params = load_model(model)
    profile = load_profile(profile_name)
    profile_name = profile.name
    res = ROOT / "results" / profile_name
    out: dict = {"profile": profile_name, "rows": []}
    rows = out["rows"]

    def row(claim, theirs, ours, verdict, where):
        rows.append({"claim": claim, "dissertation": theirs, "ours": ours, "verdict": verdict, "where": where})

    lm_path = res / "linear_model.json"
    if lm_path.exists():
        lm = json.loads(lm_path.read_text())
        out["linear_model"] = {k: lm[k] for k in ("dof", "omega_1_rad_s", "modes_below_threshold")}
        out["linear_model"]["torsional_hz"] = lm["torsional_hz"][:6]
        out["linear_model"]["lateral_hz"] = lm["lateral_hz"][:6]
        out["damping"] = lm["damping"]
        f_t1 = lm["torsional_hz"][0]
        row("First torsional frequency, mesh 4n", "about 0.156 Hz", f"{f_t1:.4f} Hz",
            "agrees" if abs(_rel(f_t1, 0.156)) < 0.03 else "differs", "Sec. 5.1")
        n_lat = lm["modes_below_threshold"]["y"]
        row("Lateral frequencies per direction below 5 Hz", "more than 150", f"{n_lat}",
            "agrees" if n_lat > 150 else "differs", "Sec. 5.1")
        poly = lm["damping"]["polynomial"]["dimensionless"]
        zero = [k for k, v in poly.items() if v == 0.0]
        row("Model 3 interpolates the four kept points of Table 4.1", "exact at the known points",
            f"max residual {100 * lm['damping']['polynomial']['max_abs_residual_used']:.3f} % points; "
            f"{', '.join(zero) or 'none'} = 0", "differs" if zero else "agrees", "Sec. 4.1")

    mc_path = res / "modal_convergence.npz"
    if mc_path.exists():
        a, meta = read_npz(mc_path)
        first = {}
        for mesh in meta["meshes"]:
            mac = a[f"mac/{mesh}"]
            bad = np.flatnonzero(mac < 0.99)
            first[mesh] = int(bad[0]) + 1 if bad.size else None  # None: all compared modes correlate
        out["mac_first_below_099"] = first
        if "3n" in first:
            row("MAC of mesh 3n against 5n first drops below 0.99", "near mode 140",
                f"mode {first['3n']}" if first["3n"] else f"never in the first {meta['mac_modes']} modes",
                "differs (close mode pairs mix)", "Sec. 5.1, Fig. 5.4")
        if "4n" in first:
            row("MAC of mesh 4n against 5n first drops below 0.99", "near mode 200",
                f"mode {first['4n']}" if first["4n"] else f"never in the first {meta['mac_modes']} modes",
                "differs (close mode pairs mix)", "Sec. 5.1, Fig. 5.4")

    th_path = res / "time_histories_reduced.npz"
    if th_path.exists():
        _, meta = read_npz(th_path)
        cases = meta["cases"]
        out["time_histories"] = cases
        out["time_histories_duration_s"] = meta["duration"]
        def regime(c):
            return (f"{c['severity_index']:.3f}, {'backward' if c['backward_whirl'] else 'forward'} "
                    f"({c['whirl_frequency_hz']:+.2f} Hz), contact {'yes' if c['contact'] else 'no'} "
                    f"(observation node: {'yes' if c.get('contact_observation') else 'no'})")

        c = cases.get("c220_40/rayleigh")
        if c:
            ok = c["severe"] and abs(_rel(c["severity_index"], 1.328)) <= 0.2
            row("Severity index at 220 kN, 40 rpm", "1.328 (severe), forward whirl", regime(c),
                f"{'agrees' if ok else 'differs'} ({100 * _rel(c['severity_index'], 1.328):+.0f} %)"
                + ("" if not c["backward_whirl"] else "; whirl differs"), "Sec. 5.3.1, Fig. 5.8")
        c = cases.get("c160_105/rayleigh")
        if c:
            ok = c["backward_whirl"] and c.get("contact_observation") and c["severity_index"] < 0.8
            row("Severity index and whirl at 160 kN, 105 rpm", "0.634, backward whirl, permanent contact", regime(c),
                "agrees" if ok else "differs", "Sec. 5.3.1, Figs. 5.8-5.9")
        c = cases.get("c100_80/rayleigh")
        if c:
            ok = not c["backward_whirl"] and c["severity_index"] < 0.1 and not c.get("contact_observation")
            row("Severity index and whirl at 100 kN, 80 rpm", "about 0, forward whirl, no contact", regime(c),
                "agrees" if ok else "differs", "Sec. 5.3.1, Figs. 5.8-5.9")
        c = cases.get("c220_60/rayleigh")
        if c:
            ok = c["severe"] and c["contact"] and c["backward_whirl"]
            row("Regime at 220 kN, 60 rpm", "stick-slip, then impact and backward whirl", regime(c),
                "agrees" if ok else "differs", "Sec. 5.2, Figs. 5.7, 5.13")

    ident = res / "identification.json"
    if ident.exists():
        study = json.loads(ident.read_text())
        top = study["ranking"]
        runs = {r["candidate"]: r for r in study["runs"]}

        def spread(claim):
            vals = [r["claims"][claim].get("S") for r in top if r["claims"][claim].get("S") is not None]
            return [float(min(vals)), float(max(vals))] if vals else None

        out["identification"] = {
            "best": study["best"], "model_default": study["model_default"],
            "best_passed": top[0]["passed"], "claims": len(top[0]["claims"]), "candidates": len(top),
            "best_positions_m": runs[study["best"]]["positions"], "best_stiffness": runs[study["best"]]["stiffness"],
            "table": [{"candidate": r["candidate"], "passed": r["passed"],
                       **{k: v["pass"] for k, v in r["claims"].items()}} for r in top],
            "severity_spread": {c: spread(c) for c in ("c100_80", "c220_40", "c160_105", "c220_60")},
            "failed_by_best": [k for k, v in top[0]["claims"].items() if not v["pass"]],
        }
        row("Stabilizer layout and stiffness (not given)", "springs of wall stiffness k_bw",
            f"{study['best']}: {top[0]['passed']} of {len(top[0]['claims'])} documented claims",
            "identified" if study["model_default"] == study["best"] else "model file differs from the best candidate",
            "Sec. 3, identification study")

    arms = res / "lever_arm.json"
    if arms.exists():
        la = json.loads(arms.read_text())
        cases = {"c100_80": "100/80", "c220_40": "220/40", "c160_105": "160/105", "c220_60": "220/60"}
        out["lever_arm"] = {arm: {"passed": la["scores"][arm]["passed"],
                                  **{c: la["runs"][arm]["points"][k]["severity_index"] for c, k in cases.items()}}
                            for arm in la["runs"]}
        a, b = out["lever_arm"]["mass_centre"], out["lever_arm"]["geometric_centre"]
        row("Lever arm of the contact torque", "b = R_0 - e (Eq. 3.61)",
            "S at (100,80), (220,40), (160,105), (220,60): "
            + ", ".join(f"{a[c]:.2f}/{b[c]:.2f}" for c in cases) + " (Eq. 3.61 / R_0 x f); claims "
            f"{a['passed']} / {b['passed']}", "reported", "Sec. 3.3")

    disp = res / "dispersion.npz"
    if disp.exists():
        _, meta = read_npz(disp)
        out["dispersion"] = meta["summary"]
        bands = {0.1: "below 5 %", 0.3: "5-10 %", 0.5: "10-20 %"}
        for delta, text in bands.items():
            errs = [v["max_error_over_modes"] for k, v in meta["summary"].items() if k.endswith(f"/{delta:g}")]
            med = [v["median_max_error"] for k, v in meta["summary"].items() if k.endswith(f"/{delta:g}")]
            if errs:
                row(f"Max relative error of the damping ratios, delta = {delta:g}", text,
                    f"median over modes {100 * np.mean(med):.1f} %, worst mode {100 * max(errs):.1f} %",
                    "agrees" if {0.1: 0.05, 0.3: 0.10, 0.5: 0.20}[delta] >= np.mean(med) else "differs",
                    "Sec. 5.4.1, Fig. 5.17")

    frf = res / "frf_bands.npz"
    if frf.exists():
        _, meta = read_npz(frf)
        out["frf"] = meta["summary"]
        worst = max(v["bellos_inman_max_relative_error"] for v in meta["summary"].values())
        row("Bellos-Inman decoupling vs exact non-proportional FRF", "used as an approximation (no error given)",
            f"max relative error {100 * worst:.2f} %", "reported", "Sec. 5.4.2")

    out["maps"] = {}
    for d in ("rayleigh", "adapted", "polynomial"):
        s = _maps_summary(res / "maps" / f"map_{d}.nc")
        if s:
            out["maps"][d] = s
    if "rayleigh" in out["maps"]:
        s = out["maps"]["rayleigh"]
        share = s["share_of_severe_points_in_corner"]
        row("Stick-slip region at high W_ob and low speed (model 1 map)", "severe zone grows with W_ob, falls with speed",
            (f"severe at {100 * s['severe_fraction']:.0f} % of the points; {100 * share:.0f} % of them in the "
             f"heavy-W_ob/slow-speed quarter" if share is not None else "no severe point"),
            "agrees" if share is not None and share > 0.5 else "differs", "Sec. 5.3.3, Fig. 5.14")
        row("Backward whirl and impact (model 1 map)", "along a few resonance lines, a minority of points",
            f"backward whirl at {100 * s['backward_whirl_fraction']:.0f} % of points, contact at "
            f"{100 * s['contact_fraction']:.0f} %",
            "agrees" if s["contact_fraction"] <= 0.4 and s["backward_whirl_fraction"] <= 0.5 else "differs",
            "Sec. 5.3.3, Fig. 5.14")
    out["probability_maps"] = {}
    for d in ("rayleigh", "adapted", "polynomial"):
        s = _pmaps_summary(res / "probability" / f"pmap_{d}.nc")
        if s:
            out["probability_maps"][d] = s

    # time steps of Sec. 5 and App. D against our stability limits
    try:
        from .modal import ModeStore
        from .timedomain import TimeDomainModel

        mesh = profile["mesh.simulation"]
        modes = ModeStore(sorted((res / "modes").glob("*.npz")))  # the workflow's modes, where it wrote them
        red = TimeDomainModel(params, mesh, 220e3, kind="reduced", modal=modes).stability_limit()
        full = TimeDomainModel(params, mesh, 220e3, kind="full", modal=modes).stability_limit()
        out["stability"] = {"reduced_limit_s": red, "full_limit_s": full}
        row("Time step of the full model", "2.5e-4 s (converged)", f"stability limit {full:.3g} s",
            "stable" if 2.5e-4 < full else "unstable", "Sec. 5, App. D")
        row("Time step of the reduced model (500 modes)", "1e-2 s (converged)", f"stability limit {red:.3g} s",
            "stable" if 1e-2 < red else "unstable", "Sec. 5, App. D")
    except Exception as exc:  # pragma: no cover - reported in the document
        out["stability_error"] = str(exc)
    out["metadata"] = stamp(params, profile)
    return out


def main(argv=None) -> int:
    ap = OneLineParser(prog="drillstring.report", description="Collect the manuscript's numbers from the result files.")
    ap.add_argument("--profile", default="paper", help="size name or profile file of the run")
    ap.add_argument("--config", default=None, help="model parameter file of the run (default config/model.yaml)")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    try:
        data = collect(args.profile, args.config)
    except ConfigError as exc:
        print(f"drillstring.report: error: {exc}", file=sys.stderr)
        return 2
    meta = data.pop("metadata")
    write_json(args.out, data, meta)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
