"""Numbers for the manuscript: every claim of the registry with its verdict, and the numbers beside them.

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


def _laws_by_speed_band(params, files) -> dict:
    """The damping laws side by side (Sec. 5.3.3, 5.4.3): per speed band of
    :data:`drillstring.map_analysis.SPEED_BANDS`, each law's shares of severe, backward-whirl and contact
    points on its dynamic map, and the never / always / mixed counts of its probability maps."""
    from . import claims
    from .map_analysis import SPEED_BANDS, map_band_shares

    from .damping import MODELS

    laws = [d for d in MODELS if f"map_{d}" in files]
    shares = map_band_shares(files, params, laws) if laws else {}
    src = claims.ResultFiles(params, files)
    stat = claims.QUANTITIES["pmap_stat"]
    classes = {d: {f"{q}_{c}": stat(src, {"model": d, "field": f"p_{q}", "reduce": c})
                   for q in ("severe", "backward") for c in ("never", "always", "mixed")}
               for d in MODELS if f"pmap_{d}" in files}
    return {"bands_rpm": [list(b) for b in SPEED_BANDS], "map_shares": shares, "probability_classes": classes}


def result_files(res: Path) -> dict[str, Path]:
    """Role -> path of the result files of one size folder that the claims read (those that exist)."""
    roles = {"linear_model": res / "linear_model.json", "modal_convergence": res / "modal_convergence.npz",
             "reduced": res / "time_histories_reduced.npz", "dispersion": res / "dispersion.npz",
             **{f"map_{d}": res / "maps" / f"map_{d}.nc" for d in ("rayleigh", "adapted", "polynomial")},
             **{f"pmap_{d}": res / "probability" / f"pmap_{d}.nc" for d in ("rayleigh", "adapted", "polynomial")},
             "frf_bands": res / "frf_bands.npz",
             **{f"full/{p.stem}": p for p in sorted((res / "full").glob("*.npz"))}}
    return {k: v for k, v in roles.items() if v.exists()}


def claim_table(params, files) -> dict:
    """The verdict of every claim of the registry (:func:`drillstring.claims.evaluate`), as rows, with the
    counts the manuscript prints: independent claims of the dissertation (not used for the
    identification) that agree in kind and value, and in kind."""
    from . import claims

    verdicts = claims.evaluate(claims.ResultFiles(params, files), params=params)
    rows = [v.row() for v in verdicts.values()]
    independent = [r for r in rows if r["provenance"] == "dissertation" and r["used_for"] != "identification"]
    counts = {
        "claims": len(rows),
        "independent": len(independent),
        "independent_agree": sum(r["verdict"] == claims.AGREES for r in independent),
        "independent_agree_in_kind": sum(r["verdict"] in (claims.AGREES, claims.KIND_ONLY) for r in independent),
        "used_for_identification": sum(r["used_for"] == "identification" for r in rows),
        "by_verdict": {v: sum(r["verdict"] == v for r in rows) for v in claims.VOCABULARY},
    }
    return {"rows": rows, "counts": counts}


def collect(profile_name: str, model=None) -> dict:
    """Every number the report shows, for the results of ``profile_name`` made with the model file ``model``.

    ``profile_name`` is a size name or the path of its profile file (the results folder is named
    after the file).  The claims and their verdicts come from the registry (:func:`claim_table`); the
    other sections are numbers the report prints beside them.
    """
    params = load_model(model)
    profile = load_profile(profile_name)
    profile_name = profile.name
    res = ROOT / "results" / profile_name
    out: dict = {"profile": profile_name, **claim_table(params, result_files(res)), "notes": []}

    def note(topic, ours, where):
        out["notes"].append({"topic": topic, "ours": ours, "where": where})

    lm_path = res / "linear_model.json"
    if lm_path.exists():
        lm = json.loads(lm_path.read_text())
        out["linear_model"] = {k: lm[k] for k in ("dof", "omega_1_rad_s", "modes_below_threshold")}
        out["linear_model"]["torsional_hz"] = lm["torsional_hz"][:6]
        out["linear_model"]["lateral_hz"] = lm["lateral_hz"][:6]
        out["damping"] = lm["damping"]

    th_path = res / "time_histories_reduced.npz"
    if th_path.exists():
        _, meta = read_npz(th_path)
        out["time_histories"] = meta["cases"]
        out["time_histories_duration_s"] = meta["duration"]
        out["ensemble"] = meta.get("ensemble", {}).get("settings")

    ident = res / "identification.json"
    if ident.exists():
        study = json.loads(ident.read_text())
        top = study["ranking"]
        runs = {r["candidate"]: r for r in study["runs"]}
        best = next(r for r in top if r["candidate"] == study["best"])
        out["identification"] = {
            "best": study["best"], "model_default": study["model_default"], "tied": study["tied"],
            "tie_break": study["tie_break"], "best_agrees": best["agrees"], "best_in_kind": best["in_kind"],
            "claims": len(best["claims"]), "candidates": len(top),
            "best_positions_m": runs[study["best"]]["positions"], "best_stiffness": runs[study["best"]]["stiffness"],
            "table": [{"candidate": r["candidate"], "agrees": r["agrees"], "in_kind": r["in_kind"],
                       **{k: v["verdict"] for k, v in r["claims"].items()}} for r in top],
            "not_agreeing_by_best": [k for k, v in best["claims"].items() if v["verdict"] != "agrees"],
        }
        note("Stabilizer layout and stiffness (not given by the text)",
             f"{len(study['tied'])} candidates tie ({', '.join(study['tied'])}); the rule {study['tie_break']} "
             f"picks {study['best']}" + ("" if study["model_default"] == study["best"]
                                         else f"; the model file holds {study['model_default']}"),
             "identification study")

    arms = res / "lever_arm.json"
    if arms.exists():
        la = json.loads(arms.read_text())
        out["lever_arm"] = {arm: {"agrees": sc["agrees"], "in_kind": sc["in_kind"],
                                  **{c: v["ours"] for c, v in sc["claims"].items()}}
                            for arm, sc in la["scores"].items()}
        note("Lever arm of the contact torque: claims agreeing (kind and value / in kind), Eq. 3.61 vs R_0 x f",
             ", ".join(f"{arm}: {v['agrees']} / {v['in_kind']}" for arm, v in out["lever_arm"].items()), "Sec. 3.3")

    budget = res / "torque_budget.json"
    if budget.exists():
        out["torque_budget"] = {}
        for case, c in json.loads(budget.read_text())["cases"].items():
            lin = c["linear"]
            out["torque_budget"][case] = {
                "wob_kN": c["wob_kN"], "rpm": c["rpm"], "window_s": c["window_s"], "touching_share": c["touching_share"],
                "S": c["bit_speed"]["S"], "target_S": c["target_S"],
                "means_Nm": {k: v["mean_Nm"] for k, v in c["terms"].items()},
                "contact_band_rms_Nm": c["terms"]["contact"]["band_rms_Nm"],
                "unbalance_band_rms_Nm": c["terms"]["unbalance"]["band_rms_Nm"],
                "linear_driven_ratio": {k: v["band_rms_over_simulated"]["driven"] for k, v in lin.items()},
                "linear_first_mode_ratio": lin["contact_and_unbalance"]["band_rms_over_simulated"]["first_torsional_mode"],
                "needed_scale": c["needed"]["scale_of_contact_torque"],
                "needed_first_mode_Nm": (c["needed"]["contact_band_rms_Nm"] or {}).get("first_torsional_mode"),
            }

    sens = res / "sensitivity.json"
    if sens.exists():
        out["sensitivity"] = [
            {"candidate": r["candidate"], "agrees": r["agrees"], "in_kind": r["in_kind"],
             **{f"S_{case}": [v["ensemble_min"], v["ensemble_max"]] for case, v in r["S_ensemble"].items()},
             **{f"contact_mode1_Nm_{case}": b["contact_band_rms_Nm"]["first_torsional_mode"]
                for case, b in r["budgets"].items()}}
            for r in json.loads(sens.read_text())["table"]]

    disp = res / "dispersion.npz"
    if disp.exists():
        _, meta = read_npz(disp)
        out["dispersion"] = meta["summary"]

    frf = res / "frf_bands.npz"
    if frf.exists():
        _, meta = read_npz(frf)
        out["frf"] = meta["summary"]
        worst = max(v["bellos_inman_max_relative_error"] for v in meta["summary"].values())
        note("Bellos-Inman decoupling against the exact non-proportional FRF (the text gives no error)",
             f"max relative error {100 * worst:.2f} %", "Sec. 5.4.2")

    out["maps"] = {}
    for d in ("rayleigh", "adapted", "polynomial"):
        s = _maps_summary(res / "maps" / f"map_{d}.nc")
        if s:
            out["maps"][d] = s
    out["probability_maps"] = {}
    for d in ("rayleigh", "adapted", "polynomial"):
        s = _pmaps_summary(res / "probability" / f"pmap_{d}.nc")
        if s:
            out["probability_maps"][d] = s
    out["laws_by_speed_band"] = _laws_by_speed_band(params, result_files(res))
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
