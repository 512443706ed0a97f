"""Identification of the run duration, scored against the dissertation like the stabilizers.

The dissertation gives no duration; in this model the regimes of the contact cases change with it (the
torsion that the first impact excites decays while the contact persists).  ``config/duration_study.yaml``
fixes, before any run, the candidate durations, the profile keys that take them, the claims that score
them and the tie-break rule.  :func:`apply` gives a profile with one candidate's duration in every key of
``applies_to``; :func:`run_candidate` runs the identification study's points with it
(:func:`drillstring.identification.run_points`: the seeded ensembles at the claimed cases and the coarse
Rayleigh map); :func:`rank` scores the runs with the registry's rules
(:func:`drillstring.identification.rank_scores`) and applies the declared tie-break; :func:`summary`
gives the numbers of the study table (S at the contact cases, whirl and contact share).

A candidate that is not picked stays a variant: ``python -m drillstring.duration_study profile`` writes
the profile with its duration (``config/profiles/<name>.yaml``, run with ``--config size=<name>``).

Command line::

    python -m drillstring.duration_study candidate --profile paper --candidate t50 --out results/.../t50.json
    python -m drillstring.duration_study rank --profile paper --inputs results/.../t*.json --out ranking.json
    python -m drillstring.duration_study profile --profile paper --candidate t50 --out config/profiles/paper_t50.yaml
"""

from __future__ import annotations

import copy
import logging
import math
import sys
from pathlib import Path

import numpy as np
import yaml

from .config import (ConfigError, ModelParameters, OneLineParser, Profile, config_dir, load_model, load_profile,
                     load_yaml)


__all__ = ["study", "candidates", "apply", "run_candidate", "rank", "summary", "TIE_BREAKS", "main"]

TIE_BREAKS = ("longest",)
KEYS = ("candidates", "applies_to", "claims", "tie_break")
# the contact cases whose S, whirl and contact share the study table shows
TABLE_CASES = ("c160_105", "c220_60")


def study(path: str | Path | None = None) -> dict:
    """The duration study file (default ``config/duration_study.yaml``), checked: exactly the keys of
    :data:`KEYS`, positive finite candidate durations in s, profile keys of durations, the registry's
    identification claims and a declared tie-break."""
    from .identification import identification_claims

    path = Path(path) if path is not None else config_dir() / "duration_study.yaml"
    try:
        doc = load_yaml(path.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise ConfigError(f"{path}: cannot read the duration study: {str(exc).splitlines()[0]}") from None
    if not isinstance(doc, dict):
        raise ConfigError(f"{path}: must be a mapping with the keys {list(KEYS)}")
    unknown = sorted(set(doc) - set(KEYS))
    if unknown:
        raise ConfigError(f"{path}: unknown keys {unknown}; the study has exactly {list(KEYS)}")
    for key in KEYS:
        if not isinstance(doc.get(key), dict) or "value" not in doc[key]:
            raise ConfigError(f"{path}: {key} is not declared; give {key}: {{value, unit, source}} before any run")
    cand = doc["candidates"]
    if cand.get("unit") != "s":
        raise ConfigError(f"{path}: candidates.unit = {cand.get('unit')!r}: the study is written in s "
                          f"(its candidate ids name the seconds, t50 = 50 s)")
    values = cand["value"]
    if not isinstance(values, list) or not values:
        raise ConfigError(f"{path}: candidates.value = {values!r}: must be a non-empty list of durations (s)")
    for i, t in enumerate(values):
        if isinstance(t, bool) or not isinstance(t, (int, float)) or not (math.isfinite(t) and t > 0):
            raise ConfigError(f"{path}: candidates.value[{i}] = {t!r}: must be a finite duration > 0 s")
    ids = [candidate_id(t) for t in values]
    if len(set(ids)) != len(ids):
        raise ConfigError(f"{path}: candidates.value = {values!r}: two candidates share an id ({ids})")
    if doc["tie_break"]["value"] not in TIE_BREAKS:
        raise ConfigError(f"{path}: tie_break = {doc['tie_break']['value']!r}: allowed are {list(TIE_BREAKS)}")
    registry = identification_claims()
    if sorted(doc["claims"]["value"] or []) != sorted(registry):
        raise ConfigError(f"{path}: claims = {doc['claims']['value']!r}: must be the registry's claims marked "
                          f"used_for: identification, {registry} (the independent claims stay independent)")
    return doc


def candidate_id(seconds: float) -> str:
    """The id of a candidate duration: ``t50`` for 50 s (``t2.5`` for 2.5 s)."""
    return f"t{float(seconds):g}"


def candidates(path=None) -> dict[str, float]:
    """Candidate id -> duration (s), in the study file's order."""
    return {candidate_id(t): float(t) for t in study(path)["candidates"]["value"]}


def _profile_keys(profile: Profile, doc: dict, origin) -> list[str]:
    """The study's ``applies_to`` keys, each a duration (s) of the profile."""
    keys = doc["applies_to"]["value"]
    for key in keys:
        node = profile.document
        try:
            for part in key.split("."):
                node = node[part]
        except (KeyError, TypeError):
            raise ConfigError(f"{origin}: applies_to {key!r}: no such key in profile {profile.name!r}") from None
        if not (isinstance(node, dict) and node.get("unit") == "s"):
            raise ConfigError(f"{origin}: applies_to {key!r}: not a duration (unit s) of profile {profile.name!r}")
    return list(keys)


def apply(profile: Profile, candidate: str, path=None, name: str | None = None) -> Profile:
    """``profile`` with the candidate's duration in every key of the study's ``applies_to``, each source
    naming the study (validated like any profile; ``name``, when given, renames it)."""
    doc = study(path)
    known = candidates(path)
    if candidate not in known:
        raise ConfigError(f"candidate = {candidate!r}: unknown; candidates are {list(known)}")
    out = copy.deepcopy(profile.document)
    origin = path or "config/duration_study.yaml"
    for key in _profile_keys(profile, doc, origin):
        node = out
        for part in key.split("."):
            node = node[part]
        node["value"] = known[candidate]
        node["source"] = f"duration study candidate {candidate} (config/duration_study.yaml)"
    if name is not None:
        out["profile"] = name
    return load_profile(out)


def run_candidate(params: ModelParameters, profile: Profile, candidate: str, path=None) -> dict:
    """:func:`drillstring.identification.run_points` with the profile at one candidate's duration."""
    from .identification import run_points

    p = apply(profile, candidate, path)
    return {"candidate": candidate, "profile_hash": p.hash, **run_points(params, p, candidate)}


def rank(runs: list[dict], params: ModelParameters, path=None) -> dict:
    """Candidates best first by (claims that agree, claims that agree in kind), with the tie at the top.

    Returns ``ranking`` ([(candidate, score)]), ``tied`` (the runs with the best counts, in the study's
    order) and ``best``: the one of them the study's ``tie_break`` picks (``longest``: the longest
    duration).  A run that could not be made is never tied or picked.
    """
    from .identification import rank_scores

    rule = study(path)["tie_break"]["value"]
    known = candidates(path)
    order = list(known)
    unknown = sorted({r["candidate"] for r in runs} - set(order))
    if unknown:
        raise ConfigError(f"rank: candidates {unknown} are not in the study file; candidates are {order}")
    for r in runs:
        if r.get("duration_s") != known[r["candidate"]]:
            raise ConfigError(f"rank: run {r['candidate']} lasted {r.get('duration_s')!r} s, "
                              f"not the candidate's {known[r['candidate']]:g} s; rerun it")
    ranking, tied = rank_scores(runs, params, order)
    if rule == "longest":
        best = max(tied, key=lambda c: known[c])
    return {"ranking": ranking, "tied": tied, "best": best, "tie_break": rule}


def summary(run: dict) -> dict:
    """The study table's numbers of one run at each of :data:`TABLE_CASES`: the ensemble's median and
    range of S, how many members whirl backward, and the mean contact share of the observation node."""
    out = {}
    for case in TABLE_CASES:
        members = run.get("ensembles", {}).get(case) or []
        S = [m["severity_index"] for m in members if m.get("severity_index") is not None]
        share = [m["contact_share_observation"] for m in members if m.get("contact_share_observation") is not None]
        out[case] = {"members": len(members),
                     "S_median": float(np.median(S)) if S else None,
                     "S_min": min(S) if S else None, "S_max": max(S) if S else None,
                     "backward": sum(bool(m["backward_whirl"]) for m in members),
                     "contact_share_mean": float(np.mean(share)) if share else None}
    return out


def main(argv=None) -> int:
    from .provenance import atomic_path, stamp
    from .results.files import write_json

    ap = OneLineParser(prog="drillstring.duration_study",
                       description="Identify the run duration (config/duration_study.yaml).")
    ap.add_argument("command", choices=["candidate", "rank", "profile"],
                    help="candidate: run one candidate; rank: score and rank the runs; profile: write a variant "
                         "profile at one candidate's duration")
    ap.add_argument("--profile", default="paper", help="workflow size: quick, paper (default) or full")
    ap.add_argument("--config", default=None, help="model parameter file (default config/model.yaml)")
    ap.add_argument("--study", default=None, help="study file (default config/duration_study.yaml)")
    ap.add_argument("--candidate", default=None, help="candidate id, e.g. t50 (candidate, profile)")
    ap.add_argument("--inputs", nargs="+", default=None, help="candidate result files (rank)")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(message)s", stream=sys.stderr)
    out = Path(args.out)
    try:
        params = load_model(args.config)
        profile = load_profile(args.profile)
        if args.command in ("candidate", "profile") and args.candidate is None:
            raise ConfigError(f"{args.command} needs --candidate (one of {list(candidates(args.study))})")
        if args.command == "candidate":
            run = run_candidate(params, profile, args.candidate, args.study)
            write_json(out, run, metadata=stamp(params, profile, candidate=args.candidate,
                                                duration_s=run["duration_s"]))
        elif args.command == "rank":
            if not args.inputs:
                raise ConfigError("rank needs --inputs (the candidates' result files)")
            from .workflow import _candidate_runs

            runs = _candidate_runs(args.inputs, params)
            missing = sorted(set(candidates(args.study)) - {r["candidate"] for r in runs})
            if missing:
                raise ConfigError(f"--inputs: no result for candidates {missing}")
            ranked = rank(runs, params, args.study)
            table = [{"candidate": c, "duration_s": candidates(args.study)[c], "agrees": s["agrees"],
                      "in_kind": s["in_kind"], "verdicts": {k: v["verdict"] for k, v in s["claims"].items()},
                      **summary(next(r for r in runs if r["candidate"] == c))} for c, s in ranked["ranking"]]
            write_json(out, {"table": table, "ranking": [{"candidate": c, **s} for c, s in ranked["ranking"]],
                             "best": ranked["best"], "best_duration_s": candidates(args.study)[ranked["best"]],
                             "tied": ranked["tied"], "tie_break": ranked["tie_break"],
                             "wall_time_s": {r["candidate"]: r["wall_time_s"] for r in runs}},
                       metadata=stamp(params, profile))
        else:
            variant = apply(profile, args.candidate, args.study, name=out.stem)
            with atomic_path(out) as tmp:
                tmp.write_text(f"# The profile {profile.name} at duration study candidate {args.candidate} "
                               f"(config/duration_study.yaml), written by drillstring.duration_study.\n"
                               + yaml.safe_dump(variant.document, sort_keys=False, width=200))
    except ConfigError as exc:
        print(f"drillstring.duration_study: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
