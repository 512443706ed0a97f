"""Numbers for the manuscript: every claim of the registry with its verdict, and the numbers beside them.

``python -m drillstring.report --profile paper --inputs linear_model=results/paper/linear_model.json ...
--out manuscript/build/paper/numbers.json`` reads the result files it is given, by role (:data:`ROLES`, the path table of :mod:`drillstring.results`),
and writes one JSON document that the Typst manuscript reads; no number in the manuscript is typed by
hand.  The workflow passes every file (rule ``manuscript``); ``--results DIR`` takes the files of one
results folder instead, for a run by hand.  A role that is not given is a section the report leaves out
(and its claims are "not computed").
"""

from __future__ import annotations

import json
import sys
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .config import ConfigError, OneLineParser, load_model, load_profile
from .damping import MODELS
from .provenance import stamp
from .results.files import read_json, write_json
from .results import REPORT_ROLES, ResultFiles, checked_roles, map_band_shares
from .results import result_files as _result_files

# The roles the report reads (drillstring.results.REPORT_ROLES; their paths: drillstring.results.PATHS), and
# "full/<case>_<model>" for the full-DOF runs.  The claims (drillstring.results.ResultFiles) read the same roles.
ROLES = REPORT_ROLES


def _laws_by_speed_band(params, files, src: ResultFiles) -> dict:
    """The damping laws side by side (Sec. 5.3.3, 5.4.3): per speed band of
    :data:`drillstring.map_analysis.SPEED_BANDS`, each law's shares of severe, backward-whirl and contact
    points on its dynamic map, and the never / always / mixed counts of its probability maps."""
    from . import claims
    from .map_analysis import SPEED_BANDS

    laws = [d for d in MODELS if f"map_{d}" in files]
    shares = map_band_shares(src, params, laws) if laws else {}
    stat = claims.QUANTITIES["pmap_stat"]
    classes = {d: {f"{q}_{c}": stat(src, {"model": d, "field": f"p_{q}", "reduce": c})
                   for q in ("severe", "backward") for c in ("never", "always", "mixed")}
               for d in MODELS if f"pmap_{d}" in files}
    return {"bands_rpm": [list(b) for b in SPEED_BANDS], "map_shares": shares, "probability_classes": classes}


def result_files(folder: Path) -> dict[str, Path]:
    """Role -> path of the result files of one results folder that exist (:data:`ROLES`, and every
    full-DOF run in ``full/``): the report's inputs for a run by hand (``--results``)."""
    return _result_files(folder, ROLES)


def _checked_roles(files: Mapping[str, Path]) -> dict[str, Path]:
    """The report's inputs, each a known role naming a file that exists."""
    return checked_roles(files, ROLES, "report inputs")


def claim_table(params, files, source: ResultFiles | None = None) -> dict:
    """The verdict of every claim of the registry (:func:`drillstring.claims.evaluate`), as rows, with the
    counts the manuscript prints.

    The headline is ``by_class``: per class of :func:`drillstring.claims.claim_class` (independent and
    discriminating claims of the text first, then the text's claims that cannot discriminate, those used to
    identify an open value, and the project's checks), how many agree in kind and value, agree in kind
    only, differ and were not computed.  ``rule_changes`` lists the claims whose rule changed since the paper
    run of record, with the verdict of the old rule and of the new one on these results.  ``source``: the
    :class:`~drillstring.results.ResultFiles` of ``files`` when the caller has one (each file is read once).
    """
    from . import claims

    source = source if source is not None else ResultFiles(params, files)
    verdicts = claims.evaluate(source, params=params)
    rows = [v.row() for v in verdicts.values()]
    independent = [r for r in rows if r["class"] == "independent"]
    by_class = {cls: {"claims": sum(r["class"] == cls for r in rows),
                      **{v: sum(r["class"] == cls and r["verdict"] == v for r in rows) for v in claims.VOCABULARY}}
                for cls in claims.CLASSES}
    counts = {
        "claims": len(rows),
        "independent": len(independent),
        "independent_agree": sum(r["verdict"] == claims.AGREES for r in independent),
        "independent_agree_in_kind": sum(r["verdict"] in (claims.AGREES, claims.KIND_ONLY) for r in independent),
        "used_for_identification": sum(r["used_for"] == "identification" for r in rows),
        "by_verdict": {v: sum(r["verdict"] == v for r in rows) for v in claims.VOCABULARY},
        "by_class": by_class,
    }
    old = claims.evaluate_old_rules(source, params=params)
    changes = [{"date": str(ch["date"]), "claim": ch["claim"], "old": " ".join(str(ch["old"]).split()),
                "new": " ".join(str(ch["new"]).split()), "reason": " ".join(str(ch["reason"]).split()),
                "verdict_old_rule": old[ch["claim"]].verdict if ch["claim"] in old else None,
                "verdict_new_rule": verdicts[ch["claim"]].verdict}
               for ch in claims.changes_since()]
    return {"rows": rows, "counts": counts, "rule_changes": changes, "root_causes": claims.root_cause_tree(rows)}


def collect(params, profile, files: Mapping[str, Path]) -> dict:
    """Every number the report shows, from the result files ``files`` (role -> path, :data:`ROLES`) of a run
    of the model ``params`` (:class:`drillstring.config.ModelParameters`) at ``profile``.

    The claims and their verdicts come from the registry (:func:`claim_table`); the other sections are
    numbers the report prints beside them, each present when its file is given.
    """
    files = _checked_roles(files)
    src = ResultFiles(params, files)  # every file the claims judge, read once through its kind (drillstring.results)
    out: dict = {"profile": profile.name, **claim_table(params, files, src), "notes": []}

    def note(topic, ours, where):
        out["notes"].append({"topic": topic, "ours": ours, "where": where})

    if "linear_model" in files:
        lm = src.linear_model()
        out["linear_model"] = {k: lm[k] for k in ("dof", "omega_1_rad_s", "modes_below_threshold")}
        out["linear_model"]["torsional_hz"] = lm["torsional_hz"][:6]
        out["linear_model"]["lateral_hz"] = lm["lateral_hz"][:6]
        out["damping"] = lm["damping"]

    if "reduced" in files:
        meta = src.reduced()
        out["time_histories"] = meta["cases"]
        out["time_histories_duration_s"] = meta["duration"]
        out["ensemble"] = meta.get("ensemble", {}).get("settings")

    if "identification" in files:
        study = read_json(files["identification"])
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

    if "lever_arm" in files:
        la = read_json(files["lever_arm"])
        out["lever_arm"] = {arm: {"agrees": sc["agrees"], "in_kind": sc["in_kind"],
                                  **{c: v["ours"] for c, v in sc["claims"].items()}}
                            for arm, sc in la["scores"].items()}
        note("Lever arm of the contact torque: claims agreeing (kind and value / in kind), Eq. 3.61 vs R_0 x f",
             ", ".join(f"{arm}: {v['agrees']} / {v['in_kind']}" for arm, v in out["lever_arm"].items()), "Sec. 3.3")

    if "torque_budget" in files:
        out["torque_budget"] = {}
        for case, c in read_json(files["torque_budget"])["cases"].items():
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

    if "sensitivity" in files:
        out["sensitivity"] = [
            {"candidate": r["candidate"], "agrees": r["agrees"], "in_kind": r["in_kind"],
             **{f"S_{case}": [v["ensemble_min"], v["ensemble_max"]] for case, v in r["S_ensemble"].items()},
             **{f"contact_mode1_Nm_{case}": b["contact_band_rms_Nm"]["first_torsional_mode"]
                for case, b in r["budgets"].items()}}
            for r in read_json(files["sensitivity"])["table"]]

    if "mechanisms" in files:
        mech = src.mechanisms()
        from .results_io import no_nan

        out["mechanisms"] = no_nan({"flagged": mech["counts"]["flagged"], "points": mech["counts"]["points"],
                                    "duration_s": mech["duration_s"], "from_rest": mech["bands"],
                                    "from_orbit": mech["bands_from_orbit"]})  # a band without points: share None
        note("Contact and backward whirl of the model-1 map with the torsion locked (from the linear orbit): "
             "stick-slip-driven / resonance-driven / other per speed band",
             "; ".join(f"{band} rpm: " + " / ".join(str(b[c]["count"]) for c in mech["classes"])
                       for band, b in mech["bands_from_orbit"].items()), "drillstring.mechanisms")

    if "dispersion" in files:
        out["dispersion"] = src.dispersion()

    if "frf_bands" in files:
        out["frf"] = src.frf()["meta"]["summary"]
        worst = max(v["bellos_inman_max_relative_error"] for v in out["frf"].values())
        note("Bellos-Inman decoupling against the exact non-proportional FRF (the text gives no error)",
             f"max relative error {100 * worst:.2f} %", "Sec. 5.4.2")

    out["maps"] = {d: src.dynamic_map(d).report_summary() for d in MODELS if f"map_{d}" in files}
    out["probability_maps"] = {d: src.probability_map(d).report_summary() for d in MODELS if f"pmap_{d}" in files}
    out["laws_by_speed_band"] = _laws_by_speed_band(params, files, src)
    out["metadata"] = stamp(params, profile)
    return out


def input_files(pairs, results=None) -> dict[str, Path]:
    """The report's inputs from the command line: ``ROLE=PATH`` pairs, or every file of a results folder."""
    if pairs and results:
        raise ConfigError("give either --inputs ROLE=PATH ... or --results DIR, not both")
    if results:
        return result_files(Path(results))
    bad = [p for p in pairs or () if "=" not in p]
    if bad:
        raise ConfigError(f"--inputs: {bad[0]!r} is not ROLE=PATH (roles: {sorted(ROLES)} and full/<case>_<model>)")
    return dict(p.split("=", 1) for p in pairs or ())


def add_input_arguments(ap) -> None:
    """The model, profile and result-file arguments of the report (and of the manuscript, which runs it)."""
    ap.add_argument("--profile", default="paper", help="size name or profile file of the run")
    ap.add_argument("--config", default=None, help="model parameter file of the run (default config/model.yaml)")
    ap.add_argument("--inputs", nargs="+", default=None, metavar="ROLE=PATH",
                    help=f"result files by role: {', '.join(ROLES)}, full/<case>_<model>")
    ap.add_argument("--results", default=None, metavar="DIR",
                    help="take every result file of this folder instead of --inputs (a run by hand)")


def collect_from_arguments(args) -> dict:
    """:func:`collect` for the parsed arguments of :func:`add_input_arguments`."""
    return collect(load_model(args.config), load_profile(args.profile), input_files(args.inputs, args.results))


def main(argv=None) -> int:
    ap = OneLineParser(prog="drillstring.report", description="Collect the manuscript's numbers from the result files.")
    add_input_arguments(ap)
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    try:
        data = collect_from_arguments(args)
    except ConfigError as exc:
        print(f"drillstring.report: error: {exc}", file=sys.stderr)
        return 2
    meta = data.pop("metadata")
    write_json(args.out, data, meta)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
