"""The claims registry and its one evaluator: the dissertation's claims judged by declared rules.

``config/claims.yaml`` holds every claim: the text's statement and numbers, the quantity we compute
for it and the rule that makes a verdict of our value.  :func:`evaluate` judges every claim on one
*source* of results and returns one :class:`Verdict` per claim.  Two sources exist:

* :class:`drillstring.results.ResultFiles`: the result files of a workflow size (what the report, the
  manuscript, the site and the notebooks show), read by the package that owns them;
* :class:`CandidateRun`: one candidate of the stabilizer study (``drillstring.identification``),
  scored with the same claim definitions on its own runs.

A quantity is a named function of a source (:data:`QUANTITIES`, defined in
:mod:`drillstring.claim_quantities`); for a single-point claim of a drilling case it is a key of the
regime records (:meth:`drillstring.regimes.Regime.member`) of that case's seeded ensemble.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Protocol, runtime_checkable

import numpy as np

from .claim_quantities import QUANTITIES, MapFields, ProbabilityFields, accepted_interval
from .config import ConfigError, _read, config_dir, load_cases

__all__ = ["VOCABULARY", "AGREES", "KIND_ONLY", "DIFFERS", "NOT_COMPUTED", "Verdict", "registry", "cases",
           "evaluate", "CandidateRun", "MapFields", "ProbabilityFields", "QUANTITIES", "text_value",
           "CLASSES", "claim_class", "changes_since", "evaluate_old_rules", "root_cause_tree"]

AGREES, KIND_ONLY, DIFFERS, NOT_COMPUTED = "agrees", "agrees in kind, differs in value", "differs", "not computed"
VOCABULARY = (AGREES, KIND_ONLY, DIFFERS, NOT_COMPUTED)
_TESTS = ("equals", "at_least", "at_most", "above", "below", "exists", "within", "rel", "abs", "lowest", "highest",
          "increasing")
_ORDER_TESTS = ("lowest", "highest", "increasing")  # tests of a comparison across damping models


# ---------------------------------------------------------------- the registry
def registry(path: str | Path | None = None) -> dict:
    """The claims registry (default ``config/claims.yaml``), checked: vocabulary, parts, tests, quantities."""
    path = Path(path) if path is not None else config_dir() / "claims.yaml"
    doc, _ = _read(path)  # the parameter files' reader: missing file, not text, invalid YAML
    if not isinstance(doc, dict) or not isinstance(doc.get("claims"), dict):
        raise ConfigError(f"{path}: needs a mapping 'claims' (claim id -> definition)")
    if tuple(doc.get("vocabulary", ())) != VOCABULARY:
        raise ConfigError(f"{path}: vocabulary = {doc.get('vocabulary')!r}: must be exactly {list(VOCABULARY)}")
    known_cases = doc.get("cases", {})
    for cid, c in doc["claims"].items():
        where = f"{path}: claim {cid!r}"
        for key in ("figures", "section", "statement", "text", "provenance"):
            if key not in c:
                raise ConfigError(f"{where}: missing key {key!r}")
        if c["provenance"] not in ("dissertation", "project"):
            raise ConfigError(f"{where}: provenance = {c['provenance']!r}: allowed are 'dissertation', 'project'")
        if c.get("used_for") not in (None, "identification"):
            raise ConfigError(f"{where}: used_for = {c['used_for']!r}: allowed is 'identification' (or none)")
        _check_discriminates(c.get("discriminates"), where)
        if "root_cause" in c and c["root_cause"] not in (doc.get("root_causes") or {}):
            raise ConfigError(f"{where}: root_cause = {c['root_cause']!r}: no such entry in root_causes; "
                              f"the entries are {sorted(doc.get('root_causes') or {})}")
        if "case" in c and c["case"] not in known_cases:
            raise ConfigError(f"{where}: case = {c['case']!r}: unknown; cases are {list(known_cases)}")
        parts = list(c.get("kind", [])) + ([c["value"]] if "value" in c else [])
        if not parts:
            raise ConfigError(f"{where}: needs a 'kind' list or a 'value' part")
        names = [p.get("part") for p in c.get("kind", [])]
        if any(not n or n == "value" for n in names) or len(set(names)) != len(names):
            raise ConfigError(f"{where}: every kind part needs its own name (not 'value'); got {names}")
        if c.get("sequence") and "case" not in c:
            raise ConfigError(f"{where}: sequence: true needs a case (its parts are combined run by run)")
        for part in parts:
            tests = [t for t in part if t in _TESTS]
            if len(tests) != 1:
                raise ConfigError(f"{where}: part {part!r} needs exactly one test of {list(_TESTS)}")
            q = part.get("quantity")
            if "case" not in c and q not in QUANTITIES:
                raise ConfigError(f"{where}: quantity = {q!r}: unknown; quantities are {sorted(QUANTITIES)}")
    _check_changes(doc, path)
    _check_root_causes(doc, path)
    _resolve_definitions(doc, path)
    return doc


def _check_root_causes(doc: Mapping, path) -> None:
    """``root_causes: {id: {finding: one line, evidence: {computation: ..., shows: ...}}}``: why claims differ.

    ``evidence.computation`` names the computation or result quantity that shows the finding (a module
    function, a result file's field, a claim quantity); ``evidence.shows`` says what it shows.
    """
    for rid, rc in (doc.get("root_causes") or {}).items():
        where = f"{path}: root_causes[{rid!r}]"
        if not isinstance(rc, Mapping) or not str(rc.get("finding", "")).strip():
            raise ConfigError(f"{where}: needs a one-line 'finding'")
        ev = rc.get("evidence")
        if not isinstance(ev, Mapping) or not str(ev.get("computation", "")).strip() or not str(ev.get("shows", "")).strip():
            raise ConfigError(f"{where}: evidence = {ev!r}: needs {{computation: what computes it, shows: what it shows}}")


def root_cause_tree(rows: list[dict], path: str | Path | None = None) -> dict:
    """Root cause -> its finding, evidence and the claims it explains (with their verdicts), and the claims
    that differ or agree only in kind without a root cause (``unexplained``)."""
    reg = registry(path)
    tree = {rid: {"finding": " ".join(str(rc["finding"]).split()), "evidence": dict(rc["evidence"]), "claims": []}
            for rid, rc in (reg.get("root_causes") or {}).items()}
    unexplained = []
    for r in rows:
        rid = reg["claims"][r["claim"]].get("root_cause")
        if rid is not None:
            tree[rid]["claims"].append({"claim": r["claim"], "verdict": r["verdict"]})
        elif r["verdict"] in (DIFFERS, KIND_ONLY):
            unexplained.append(r["claim"])
    return {"causes": tree, "unexplained": unexplained}


def _resolve_definitions(doc: dict, path) -> None:
    """Replace every bound ``"definitions.<name>"`` of a part by the registry's ``definitions`` value."""
    defs = doc.get("definitions", {}) or {}

    def resolve(part, where):
        for t in _TESTS:
            x = part.get(t)
            if isinstance(x, str) and x.startswith("definitions."):
                name = x.partition(".")[2]
                if name not in defs:
                    raise ConfigError(f"{where}: {t} = {x!r}: no such definition; defined are {sorted(defs)}")
                part[t] = float(defs[name])
    for cid, c in doc["claims"].items():
        for part in list(c.get("kind", [])) + ([c["value"]] if "value" in c else []):
            resolve(part, f"{path}: claim {cid!r}")
    for i, ch in enumerate(doc.get("changes", [])):
        old = ch.get("old_rule") or {}
        for part in list(old.get("kind", [])) + ([old["value"]] if "value" in old else []):
            resolve(part, f"{path}: changes[{i}]")


def _check_discriminates(d, where: str) -> None:
    """``discriminates: {value: true|false, reason: "..."}``: whether the claim could fail for a wrong model."""
    if not isinstance(d, Mapping) or not isinstance(d.get("value"), bool) or not str(d.get("reason", "")).strip():
        raise ConfigError(f"{where}: discriminates = {d!r}: needs {{value: true or false, reason: a one-line reason}}")
    if set(d) - {"value", "reason"}:
        raise ConfigError(f"{where}: discriminates: unknown key(s) {sorted(set(d) - {'value', 'reason'})}; "
                          "allowed are value, reason")


_CHANGE_KEYS = ("date", "claim", "old", "new", "reason")


def _check_changes(doc: Mapping, path) -> None:
    """The ``changes:`` log: one entry per rule change, written before the run it judges.

    Each entry names a claim of the registry, the date (ISO), the old and the new rule in words, the
    reason, and optionally ``old_rule:``, the former parts (``kind`` / ``value``) in the registry's own
    form, so that the report can show the verdict the old rule gives on the same run.
    """
    changes = doc.get("changes", [])
    if not isinstance(changes, list):
        raise ConfigError(f"{path}: changes = {changes!r}: must be a list of entries")
    run = doc.get("paper_run_of_record")
    if run is not None and not re.fullmatch(r"\d{4}-\d{2}-\d{2}", str(run)):
        raise ConfigError(f"{path}: paper_run_of_record = {run!r}: must be a date YYYY-MM-DD")
    for i, ch in enumerate(changes):
        where = f"{path}: changes[{i}]"
        if not isinstance(ch, Mapping):
            raise ConfigError(f"{where}: must be a mapping with {list(_CHANGE_KEYS)}")
        missing = [k for k in _CHANGE_KEYS if k not in ch]
        if missing:
            raise ConfigError(f"{where}: missing key(s) {missing}")
        if not re.fullmatch(r"\d{4}-\d{2}-\d{2}", str(ch["date"])):
            raise ConfigError(f"{where}: date = {ch['date']!r}: must be YYYY-MM-DD")
        if ch["claim"] not in doc["claims"]:
            raise ConfigError(f"{where}: claim = {ch['claim']!r}: no such claim in the registry")
        old = ch.get("old_rule")
        if old is not None and not (isinstance(old, Mapping) and ("kind" in old or "value" in old)):
            raise ConfigError(f"{where}: old_rule must hold the former 'kind' list and/or 'value' part")


def claim_class(c: Mapping) -> str:
    """The class a claim is counted in: ``project`` (a check of ours), ``identification`` (scored to choose
    an open value), ``independent`` (the text's, not used to identify, able to fail for a wrong model) or
    ``non-discriminating`` (the text's, but holding by construction or unable to tell a wrong model)."""
    if c["provenance"] == "project":
        return "project"
    if c.get("used_for") == "identification":
        return "identification"
    return "independent" if c["discriminates"]["value"] else "non-discriminating"


CLASSES = ("independent", "non-discriminating", "identification", "project")


def changes_since(path: str | Path | None = None) -> list[dict]:
    """The rule changes dated after the paper run of record (``paper_run_of_record``), oldest first."""
    doc = registry(path)
    run = str(doc.get("paper_run_of_record", "0000-00-00"))
    return [dict(ch) for ch in doc.get("changes", []) if str(ch["date"]) > run]


def cases(path: str | Path | None = None) -> dict[str, tuple[float, float]]:
    """The drilling conditions of Secs. 5.2-5.3: case id -> (W_ob kN, top speed rpm)
    (:func:`drillstring.config.load_cases`)."""
    return load_cases(path)


def text_value(claim_id: str, path: str | Path | None = None):
    """The number the text prints for a claim (its value part's ``text``), for a figure to draw."""
    return registry(path)["claims"][claim_id]["value"]["text"]


# ---------------------------------------------------------------- verdicts
@dataclass
class Verdict:
    """One claim judged: our value (a number, a [min, median, max] ensemble summary or a list), the verdict
    and the reason naming the parts that failed."""

    claim: str
    verdict: str
    ours: Any
    reason: str
    text: str
    figures: list
    section: str
    statement: str
    provenance: str
    used_for: str | None
    parts: dict = field(default_factory=dict)  # part name -> True/False/None
    discriminates: dict = field(default_factory=dict)  # {value: bool, reason: str}
    cls: str = ""  # the class it is counted in (:func:`claim_class`)
    root_cause: str | None = None  # the registry's root_causes entry that explains a difference

    def row(self) -> dict:
        return {"claim": self.claim, "dissertation": self.text, "ours": _show(self.ours), "verdict": self.verdict,
                "reason": self.reason, "where": self.section, "figures": self.figures, "statement": self.statement,
                "provenance": self.provenance, "used_for": self.used_for, "parts": self.parts,
                "discriminates": self.discriminates.get("value"), "discriminates_reason": self.discriminates.get("reason"),
                "class": self.cls, "root_cause": self.root_cause, "value": _plain(self.ours)}


def _plain(x):
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_plain(v) for v in x]
    if isinstance(x, (np.floating, np.integer, np.bool_)):
        return x.item()
    return x


def _fmt(x) -> str:
    if x is None:
        return "none"
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    x = float(x)
    return f"{x:.4g}" if x == 0 or 1e-3 <= abs(x) < 1e5 else f"{x:.3g}"


def _percent(x) -> str:
    return "n/a" if x is None else f"{100 * x:.0f} %"


def _show(ours) -> str:
    if ours is None:
        return "not computed"
    if isinstance(ours, dict) and "median" in ours:
        out = f"{_fmt(ours['median'])} (range {_fmt(ours['min'])}-{_fmt(ours['max'])}, {ours['members']} runs)"
        if "backward_whirl_share" in ours:  # a case: S, then whirl and contact over the ensemble
            out = (f"S {out}; backward whirl in {100 * ours['backward_whirl_share']:.0f} % of the runs; "
                   f"observation node in contact {_percent(ours['contact_share_observation_median'])} of the "
                   f"steady window (median)")
        return out
    if isinstance(ours, dict):
        return "; ".join(f"{k} {_show_one(v)}" for k, v in ours.items())
    if isinstance(ours, (list, tuple)):
        return ", ".join(_fmt(v) for v in ours)
    return _fmt(ours)


def _show_one(v) -> str:
    """One entry of a shown dict: a number, or a comparison across models ("rayleigh 0.1, adapted 0.2")."""
    if isinstance(v, dict):
        return "(" + ", ".join(f"{k} {_fmt(x)}" for k, x in v.items()) + ")"
    if isinstance(v, (list, tuple)):
        return ", ".join(_fmt(x) for x in v)
    return _fmt(v)


def _bound(x, params) -> float:
    """A test's bound: a number, or the dotted name of a model parameter (``analysis.severity_threshold``)."""
    if isinstance(x, str):
        group, _, key = x.partition(".")
        try:
            return float(getattr(params, group)[key])
        except (AttributeError, KeyError, TypeError):
            raise ConfigError(f"claims: bound {x!r} names no model parameter") from None
    return float(x)


def _missing(x) -> bool:
    return x is None or (isinstance(x, (float, np.floating)) and math.isnan(x))


def _holds_order(part: Mapping, x) -> bool | None:
    """A comparison across damping models: ``x`` maps each model to its value.

    ``lowest`` / ``highest``: the named model's value is strictly below / above every other one;
    ``increasing``: the values strictly increase in the listed order.  None when a value is unknown.
    """
    if not isinstance(x, Mapping) or any(_missing(v) for v in x.values()):
        return None
    if "increasing" in part:
        vals = [float(x[m]) for m in part["increasing"]]
        return all(a < b for a, b in zip(vals, vals[1:]))
    model = part.get("lowest", part.get("highest"))
    others = [float(v) for k, v in x.items() if k != model]
    if "lowest" in part:
        return all(float(x[model]) < v for v in others)
    return all(float(x[model]) > v for v in others)


def _holds(part: Mapping, x, params) -> bool | None:
    """Whether one value ``x`` passes the part's test; None when ``x`` is unknown."""
    if any(t in part for t in _ORDER_TESTS):
        return _holds_order(part, x)
    if isinstance(x, Mapping):  # one value per damping model: each must pass
        each = [_holds(part, v, params) for v in x.values()]
        return None if not each or any(e is None for e in each) else all(each)
    if "exists" in part:
        return (not _missing(x)) == bool(part["exists"])
    if _missing(x):
        return None
    if "equals" in part:
        return bool(x == part["equals"]) if isinstance(part["equals"], bool) else float(x) == float(part["equals"])
    x = float(x)
    if "at_least" in part:
        return x >= _bound(part["at_least"], params)
    if "at_most" in part:
        return x <= _bound(part["at_most"], params)
    if "above" in part:
        return x > _bound(part["above"], params)
    if "below" in part:
        return x < _bound(part["below"], params)
    low, high = accepted_interval(part)
    return low <= x <= high


def _judge_scalar(part, x, params):
    """(holds, ours) of a part on one value or on a list (every entry must hold)."""
    if isinstance(x, (list, tuple)):
        each = [_holds(part, v, params) for v in x]
        return (None if any(e is None for e in each) or not each else all(each)), list(x)
    return _holds(part, x, params), x


def _ratio(a, b):
    return None if _missing(a) or _missing(b) or float(b) == 0.0 else float(a) / float(b)


def _member_values(part, members: list[dict]) -> list:
    """A part's quantity in each member: a key of the regime record, or one of the derived quantities
    ``impact_before_steady_window``, ``whirl_over_rolling`` (the whirl frequency over the pure-rolling
    frequency of Eq. 5.4) and ``whirl_over_top_speed`` (the whirl frequency over the top speed in Hz,
    ``top_hz``, which :func:`judge` adds from the case)."""
    q = part["quantity"]
    if q == "impact_before_steady_window":
        return [_impact_before_steady(m) for m in members]
    if q == "whirl_over_rolling":
        return [_ratio(m.get("whirl_frequency_hz"), m.get("rolling_whirl_hz")) for m in members]
    if q == "whirl_over_top_speed":
        return [_ratio(m.get("whirl_frequency_hz"), part["top_hz"]) for m in members]
    return [m.get(q) for m in members]


def _judge_ensemble(part, members: list[dict], params, quorum: float, is_value: bool):
    """(holds, summary) of a part on a case's ensemble (its members that did not diverge).

    A kind part holds when it holds in more than ``quorum`` of those members (a member whose value
    is unknown does not count as holding); a value part agrees when the interval of the text's value
    meets the ensemble's range.
    """
    xs = _member_values(part, members)
    if is_value and ("rel" in part or "abs" in part or "within" in part):
        known = np.array([float(x) for x in xs if not _missing(x)])
        if known.size == 0:
            return None, None
        low, high = accepted_interval(part)
        summary = {"median": float(np.median(known)), "min": float(known.min()), "max": float(known.max()),
                   "members": int(known.size)}
        return bool(known.min() <= high and known.max() >= low), summary
    each = [_holds(part, x, params) for x in xs]
    share = sum(e is True for e in each) / len(each)
    return share > quorum, {"share": share, "members": len(each)}


def _judge_sequence(kind: list, members: list[dict], params, quorum: float) -> tuple[bool, float]:
    """Whether every kind part holds *in the same run* for more than ``quorum`` of the runs."""
    per_part = [[_holds(p, x, params) for x in _member_values(p, members)] for p in kind]
    together = [all(e is True for e in row) for row in zip(*per_part)]
    share = sum(together) / len(together)
    return share > quorum, share


def _impact_before_steady(m: Mapping):
    tc, start = m.get("first_contact_s"), m.get("steady_start_s")
    if start is None:
        return None
    return tc is not None and not math.isnan(float(tc)) and float(tc) < float(start)


def evaluate(source, ids=None, path: str | Path | None = None, params=None) -> dict[str, Verdict]:
    """Judge every claim (or those of ``ids``) on ``source``; claim id -> :class:`Verdict`.

    ``source`` gives :meth:`members` (a case's ensemble records) and :meth:`quantity` (a named
    quantity of the results).  ``params`` (the model) resolves bounds named after parameters.
    """
    reg = registry(path)
    quorum = float(reg.get("ensemble", {}).get("quorum", 0.5))
    params = params if params is not None else getattr(source, "params", None)
    top_hz = _top_speeds_hz(reg)
    return {cid: judge(cid, c, source, params, quorum, top_hz) for cid, c in reg["claims"].items()
            if ids is None or cid in ids}


def _top_speeds_hz(reg: Mapping) -> dict[str, float]:
    """Case id -> top speed in Hz, from the registry's ``cases`` block (read with the registry, not again)."""
    return {cid: float(case["rpm"]) / 60.0 for cid, case in reg.get("cases", {}).items()}


def evaluate_old_rules(source, path: str | Path | None = None, params=None) -> dict[str, Verdict]:
    """The verdicts that the former rules of the changes since the paper run of record give on ``source``:
    claim id -> :class:`Verdict` of the claim with its ``kind`` / ``value`` parts replaced by the entry's
    ``old_rule`` (changes without an ``old_rule``, e.g. a new claim, are left out)."""
    reg = registry(path)
    quorum = float(reg.get("ensemble", {}).get("quorum", 0.5))
    params = params if params is not None else getattr(source, "params", None)
    top_hz = _top_speeds_hz(reg)
    out = {}
    for ch in changes_since(path):
        old = ch.get("old_rule")
        if old is None:
            continue
        c = {k: v for k, v in reg["claims"][ch["claim"]].items() if k not in ("kind", "value", "sequence")}
        c.update(old)
        try:
            out[ch["claim"]] = judge(ch["claim"], c, source, params, quorum, top_hz)
        except KeyError:  # the old rule reads a quantity that no longer exists
            out[ch["claim"]] = Verdict(ch["claim"], NOT_COMPUTED, None, "the old rule's quantity is gone", c["text"],
                                       list(c["figures"]), c["section"], "", c["provenance"], c.get("used_for"))
    return out


def judge(cid: str, c: Mapping, source, params, quorum: float, top_hz: Mapping[str, float]) -> Verdict:
    """One claim ``c`` (a registry entry) judged on ``source``; ``top_hz`` gives each case's top speed in Hz, which
    the parts of a case claim (``case``) and the quantities of a claim at a case (``at``) receive as ``top_hz``."""
    members = source.members(c["case"]) if "case" in c else None
    if members is not None:  # a diverged run has no regime to judge
        members = [m for m in members if not m.get("diverged")] or None
    parts, failed, unknown, ours = {}, [], [], {}
    kind_failed = False
    for is_value, part in [(False, p) for p in c.get("kind", [])] + ([(True, c["value"])] if "value" in c else []):
        name = part.get("part", "value")
        if "case" in c:
            part = {**part, "top_hz": top_hz[c["case"]]}
            holds, got = (None, None) if not members else _judge_ensemble(part, members, params, quorum, is_value)
        else:
            at = {"top_hz": top_hz[c["at"]]} if c.get("at") in top_hz else {}
            x = source.quantity(part["quantity"], {**c, **part, **at})  # the part's keys select what it reads
            holds, got = (None, None) if x is None else _judge_scalar(part, x, params)
        parts[name] = holds
        if is_value or "case" not in c:
            ours[name] = got
        if holds is None:
            unknown.append(name)
        elif not holds:
            failed.append(name)
            kind_failed |= not is_value
    if c.get("sequence") and members:  # the kind parts must hold together, run by run
        holds, share = _judge_sequence(c["kind"], members, params, quorum)
        parts["the sequence in one run"] = holds
        if not holds:
            failed.append(f"the sequence in one run ({100 * share:.0f} % of the runs)")
            kind_failed = True
    if kind_failed:  # a failed kind part decides, whatever else is unknown
        verdict = DIFFERS
        reason = "fails: " + ", ".join(failed) + ("; no result for: " + ", ".join(unknown) if unknown else "")
    elif unknown:
        verdict, reason = NOT_COMPUTED, "no result for: " + ", ".join(unknown)
    elif "value" in c and not parts["value"]:
        verdict = KIND_ONLY if c.get("kind") else DIFFERS
        reason = f"value outside {_accepts(c['value'])}" + (" (every kind part holds)" if c.get("kind") else "")
    else:
        verdict, reason = AGREES, "every part holds"
    shown = ours.get("value") if "value" in c else (ours if len(ours) > 1 else next(iter(ours.values()), None))
    if "case" in c and members:
        shown = _case_summary(c, members, parts, ours)
    return Verdict(cid, verdict, shown, reason, c["text"], list(c["figures"]), c["section"],
                   " ".join(str(c["statement"]).split()), c["provenance"], c.get("used_for"), parts,
                   dict(c["discriminates"]), claim_class(c), c.get("root_cause"))


def _accepts(part: Mapping) -> str:
    if any(k in part for k in ("within", "rel", "abs")):
        low, high = accepted_interval(part)
        return f"[{_fmt(low)}, {_fmt(high)}]"
    test = next(t for t in part if t in _TESTS)
    return f"{test} {part[test]}"


def _case_summary(c, members, parts, ours) -> dict:
    """What a case claim shows: S's ensemble summary, whirl and contact of the members."""
    S = np.array([np.nan if m.get("severity_index") is None else m["severity_index"] for m in members], float)
    S = S[np.isfinite(S)]
    summary = {"median": float(np.median(S)), "min": float(S.min()), "max": float(S.max()),
               "members": int(S.size)} if S.size else None
    out = dict(summary or {})
    out["backward_whirl_share"] = float(np.mean([bool(m.get("backward_whirl")) for m in members]))
    share = [m.get("contact_share_observation") for m in members]
    share = [float(s) for s in share if s is not None and not math.isnan(float(s))]
    out["contact_share_observation_median"] = float(np.median(share)) if share else None
    return out


# ---------------------------------------------------------------- sources
@dataclass
class RunSignals:
    """One stored time history at the observation node: instants (s), radial displacement (m), bit speed
    (rad/s), the largest r / r_c over the nodes, the run's regime record and its file's metadata."""

    t: np.ndarray
    radial: np.ndarray
    bit_speed: np.ndarray
    radial_ratio_max: np.ndarray
    regime: dict
    meta: dict


@runtime_checkable
class ClaimsSource(Protocol):
    """The results a claim is judged on (:func:`evaluate`); every reader returns None (an empty list for
    :meth:`full_runs`) for a result the source does not hold.

    A source implements the methods it holds results for; one that derives from this class (:class:`ResultFiles`,
    :class:`CandidateRun`) takes the protocol's bodies for the others: None, and the quantity of
    :data:`QUANTITIES` for :meth:`quantity`."""

    params: Any  # the model (drillstring.config.ModelParameters): bounds named after parameters

    def members(self, case: str) -> list[dict] | None:
        """The regime records of the seeded ensemble of drilling case ``case``."""

    def quantity(self, name: str, claim: Mapping) -> Any:
        """The named quantity (:data:`drillstring.claims.QUANTITIES`) for the part ``claim``."""
        return QUANTITIES[name](self, claim)

    def linear_model(self) -> dict | None:
        """The linear model's summary (``linear_model.json``)."""

    def modal_convergence(self) -> dict | None:
        """Meshes, MAC and natural frequencies of the convergence study."""

    def reduced(self) -> dict | None:
        """The metadata of the reduced-model time histories."""

    def reduced_run(self, case: str, damping: str):
        """One reduced-model run (:class:`drillstring.claims.RunSignals`)."""

    def full_runs(self) -> list[dict]:
        """The metadata of every full-DOF run."""
        return []

    def full_run(self, case: str, model: str):
        """One full-DOF run (:class:`drillstring.claims.RunSignals`)."""

    def dispersion(self) -> dict | None:
        """The dispersion study's summary."""

    def dispersion_arrays(self) -> dict | None:
        """The dispersion study's arrays."""

    def frf(self) -> dict | None:
        """The FRF bands of every law."""

    def map_fields(self, damping: str):
        """The dynamic map of ``damping`` (:class:`drillstring.claim_quantities.MapFields`)."""

    def pmap_fields(self, damping: str):
        """The probability map of ``damping`` (:class:`drillstring.claim_quantities.ProbabilityFields`)."""

    def mechanisms(self) -> dict | None:
        """The locked-torsion classification of the Rayleigh map."""


class CandidateRun(ClaimsSource):
    """One run of the stabilizer study (:func:`drillstring.identification.run_points`) as a claims source:
    its ensembles at the claimed cases and its coarse Rayleigh map; every other result is the protocol's None."""

    def __init__(self, params, run: Mapping):
        self.params, self.run = params, run

    def members(self, case: str):
        return self.run.get("ensembles", {}).get(case)

    def map_fields(self, damping: str):
        if damping != "rayleigh":
            return None
        wob, rpm = np.asarray(self.run["map_wob"], float), np.asarray(self.run["map_rpm"], float)
        pts = [[self.run["points"][f"{w:g}/{r:g}"] for r in rpm] for w in wob]
        flag = lambda k: np.array([[-1 if p["diverged"] else int(p[k]) for p in row] for row in pts])  # noqa: E731
        lin = np.array([[p["linear_max_radial_over_clearance"] for p in row] for row in pts])
        return MapFields(wob, rpm, flag("severe"), flag("backward_whirl"), flag("contact"), lin)


def print_verdicts(verdicts: Mapping[str, Verdict]) -> None:
    """Print each verdict as "claim: text / ours / verdict (reason)", the form every notebook shows."""
    for v in verdicts.values():
        print(f"{v.claim} ({v.section}{', used to identify the stabilizers' if v.used_for else ''})\n"
              f"    text:    {v.text}\n    ours:    {_show(v.ours)}\n    verdict: {v.verdict} ({v.reason})")
