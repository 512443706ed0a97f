"""Sensitivity of the contact-induced torsion to the values the text leaves open (``config/sensitivity.yaml``).

Each candidate of the study file is the model file with a few values overridden (dotted keys of
``config/model.yaml``), fixed before any run.  :func:`run_candidate` runs it through the identification
study's points (:func:`drillstring.identification.run_points`: the claimed cases, each as its seeded
ensemble, and the coarse Rayleigh map) and the torque budget of the study's cases
(:func:`drillstring.torque_budget.budget_summary`); :func:`table` scores every candidate with the claims
registry (:func:`drillstring.identification.score`) and gives the ensemble range of the severity index at
each case, so that a change smaller than the chaotic spread reads as no change.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from .config import ConfigError, ModelParameters, Profile, config_dir, load_yaml

__all__ = ["study", "candidates", "run_candidate", "table"]


def study(path: str | Path | None = None) -> dict:
    """The study file (default ``config/sensitivity.yaml``), checked: candidates with ``overrides`` and a
    ``source``, and the cases of the table."""
    path = Path(path) if path is not None else config_dir() / "sensitivity.yaml"
    try:
        doc = load_yaml(path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot read the sensitivity study: {str(exc).splitlines()[0]}") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("candidates"), dict) or not doc["candidates"]:
        raise ConfigError(f"{path}: needs a non-empty mapping 'candidates' (id -> overrides, source)")
    for cid, cand in doc["candidates"].items():
        if not isinstance(cand, dict) or set(cand) != {"overrides", "source"} or not isinstance(cand["overrides"], dict):
            raise ConfigError(f"{path}: candidate {cid!r} must have exactly 'overrides' (a mapping) and 'source'")
    cases = doc.get("cases")
    if not isinstance(cases, list) or not cases:
        raise ConfigError(f"{path}: needs a non-empty list 'cases' (claims cases of config/claims.yaml)")
    from .claims import cases as claimed

    unknown = sorted(set(cases) - set(claimed()))
    if unknown:
        raise ConfigError(f"{path}: cases {unknown} unknown; the registry's cases are {sorted(claimed())}")
    return doc


def candidates(params: ModelParameters, path=None) -> dict[str, ModelParameters]:
    """Candidate id -> the model with its overrides (each checked by the model's schema)."""
    return _candidate_models(params, study(path))


def _candidate_models(params: ModelParameters, doc: dict) -> dict[str, ModelParameters]:
    """:func:`candidates` of a study document already read."""
    out = {}
    for cid, cand in doc["candidates"].items():
        p = params
        for key, value in cand["overrides"].items():
            p = p.replace_value(key, value)
        out[cid] = p
    return out


def run_candidate(params: ModelParameters, profile: Profile, candidate: str, path=None) -> dict:
    """The identification points and the torque budget of the study's cases for one candidate."""
    from .claims import cases as claimed
    from .identification import run_points
    from .timedomain import TimeDomainModel
    from .torque_budget import LINEAR_CHECK_FRACTION, budget_summary, record_window

    doc = study(path)
    known = _candidate_models(params, doc)
    if candidate not in known:
        raise ConfigError(f"candidate = {candidate!r}: unknown; candidates are {list(known)}")
    p = known[candidate]
    run = run_points(p, profile, candidate)
    budgets = {}
    if run["status"] == "ok":
        conditions = claimed()
        for case in doc["cases"]:
            wob, rpm = conditions[case]
            model = TimeDomainModel(p, profile["mesh.simulation"], wob * 1e3, kind="reduced")
            win = record_window(model, rpm, "rayleigh", duration=float(profile["identification.duration"]),
                                steady_fraction=LINEAR_CHECK_FRACTION)
            s = budget_summary(model, win)
            budgets[case] = {"S_last_half": s["bit_speed"]["S"], "touching_share": s["touching_share"],
                             "contact_mean_Nm": s["terms"]["contact"]["mean_Nm"],
                             "contact_band_rms_Nm": s["terms"]["contact"]["band_rms_Nm"],
                             "linear_driven_ratio": s["linear"]["contact_and_unbalance"]["band_rms_over_simulated"]["driven"]}
    return {"candidate": candidate, "overrides": doc["candidates"][candidate]["overrides"],
            "source": doc["candidates"][candidate]["source"], "budgets": budgets, **run}


def table(runs: list[dict], params: ModelParameters, path=None) -> list[dict]:
    """One row per candidate, in the study file's order: the registry's counts and verdicts, the
    ensemble range (and the unperturbed run) of S at each case, and the budget's key numbers."""
    from .identification import score

    doc = study(path)
    order = list(doc["candidates"])
    by_id = {r["candidate"]: r for r in runs}
    missing = sorted(set(order) - set(by_id))
    if missing:
        raise ConfigError(f"sensitivity: no result for candidates {missing}")
    known = _candidate_models(params, doc)
    rows = []
    for cid in order:
        r = by_id[cid]
        sc = score(r, known[cid])
        ranges = {}
        for case in doc["cases"]:
            members = r.get("ensembles", {}).get(case, [])
            S = [m["severity_index"] for m in members if m.get("severity_index") is not None]
            ranges[case] = {"ensemble_min": min(S) if S else None, "ensemble_max": max(S) if S else None,
                            "members": len(S)}
        rows.append({"candidate": cid, "overrides": r["overrides"], "agrees": sc["agrees"], "in_kind": sc["in_kind"],
                     "verdicts": {c: v["verdict"] for c, v in sc["claims"].items()}, "S_ensemble": ranges,
                     "budgets": r["budgets"], "status": r["status"]})
    return rows
