"""The claims registry and its one evaluator: the dissertation's claims judged by declared rules.

``config/claims.yaml`` holds every claim: the text's statement and numbers, the quantity we compute
for it and the rule that makes a verdict of our value.  :func:`evaluate` judges every claim on one
*source* of results and returns one :class:`Verdict` per claim.  Two sources exist:

* :class:`ResultFiles`: the result files of a workflow size (what the report, the manuscript, the
  site and the notebooks show);
* :class:`CandidateRun`: one candidate of the stabilizer study (``drillstring.identification``),
  scored with the same claim definitions on its own runs.

A quantity is a named function of a source (:data:`QUANTITIES`); for a single-point claim of a
drilling case it is a key of the regime records (:meth:`drillstring.regimes.Regime.member`) of
that case's seeded ensemble.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from .config import ConfigError, _read, config_dir, load_cases
from .damping import MODELS as DAMPING_MODELS  # the three lateral laws, in the order of chapter 4

__all__ = ["VOCABULARY", "AGREES", "KIND_ONLY", "DIFFERS", "NOT_COMPUTED", "Verdict", "registry", "cases",
           "evaluate", "ResultFiles", "CandidateRun", "MapFields", "ProbabilityFields", "QUANTITIES", "text_value"]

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
    return doc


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

    def row(self) -> dict:
        return {"claim": self.claim, "dissertation": self.text, "ours": _show(self.ours), "verdict": self.verdict,
                "reason": self.reason, "where": self.section, "figures": self.figures, "statement": self.statement,
                "provenance": self.provenance, "used_for": self.used_for, "parts": self.parts,
                "value": _plain(self.ours)}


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
    low, high = _interval(part)
    return low <= x <= high


def _interval(part: Mapping) -> tuple[float, float]:
    """The values a value part accepts: ``within``, or the text's value with its ``rel`` / ``abs`` tolerance."""
    if "within" in part:
        return float(part["within"][0]), float(part["within"][1])
    t = float(part["text"])
    tol = float(part["rel"]) * abs(t) if "rel" in part else float(part["abs"])
    return t - tol, t + tol


def _judge_scalar(part, x, params):
    """(holds, ours) of a part on one value or on a list (every entry must hold)."""
    if isinstance(x, (list, tuple)):
        each = [_holds(part, v, params) for v in x]
        return (None if any(e is None for e in each) or not each else all(each)), list(x)
    return _holds(part, x, params), x


def _member_values(part, members: list[dict]) -> list:
    if part["quantity"] == "impact_before_steady_window":
        return [_impact_before_steady(m) for m in members]
    return [m.get(part["quantity"]) for m in members]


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
        low, high = _interval(part)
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
    out = {}
    for cid, c in reg["claims"].items():
        if ids is not None and cid not in ids:
            continue
        members = source.members(c["case"]) if "case" in c else None
        if members is not None:  # a diverged run has no regime to judge
            members = [m for m in members if not m.get("diverged")] or None
        parts, failed, unknown, ours = {}, [], [], {}
        kind_failed = False
        for is_value, part in [(False, p) for p in c.get("kind", [])] + ([(True, c["value"])] if "value" in c else []):
            name = part.get("part", "value")
            if "case" in c:
                holds, got = (None, None) if not members else _judge_ensemble(part, members, params, quorum, is_value)
            else:
                x = source.quantity(part["quantity"], {**c, **part})  # the part's keys select what it reads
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
        out[cid] = Verdict(cid, verdict, shown, reason, c["text"], list(c["figures"]), c["section"],
                           " ".join(str(c["statement"]).split()), c["provenance"], c.get("used_for"), parts)
    return out


def _accepts(part: Mapping) -> str:
    if any(k in part for k in ("within", "rel", "abs")):
        low, high = _interval(part)
        return f"[{_fmt(low)}, {_fmt(high)}]"
    test = next(t for t in part if t in _TESTS)
    return f"{test} {part[test]}"


def _case_summary(c, members, parts, ours) -> dict:
    """What a case claim shows: S's ensemble summary, whirl and contact of the members."""
    S = np.array([m["severity_index"] for m in members], float)
    S = S[np.isfinite(S)]
    summary = {"median": float(np.median(S)), "min": float(S.min()), "max": float(S.max()),
               "members": int(S.size)} if S.size else None
    out = dict(summary or {})
    out["backward_whirl_share"] = float(np.mean([bool(m["backward_whirl"]) for m in members]))
    share = [m.get("contact_share_observation") for m in members]
    share = [float(s) for s in share if s is not None and not math.isnan(float(s))]
    out["contact_share_observation_median"] = float(np.median(share)) if share else None
    return out


# ---------------------------------------------------------------- quantities
QUANTITIES: dict[str, Callable] = {}


def quantity(fn):
    QUANTITIES[fn.__name__] = fn
    return fn


@dataclass
class MapFields:
    """A dynamic map's flags on its (W_ob, rpm) grid, shape ``(len(wob), len(rpm))``; 1 yes, 0 no, -1 unknown."""

    wob: np.ndarray
    rpm: np.ndarray
    severe: np.ndarray
    backward_whirl: np.ndarray
    contact: np.ndarray
    linear_ratio: np.ndarray | None  # largest r / r_c of the linear steady unbalance orbit; None: not stored
    severity_index: np.ndarray | None = None  # S per point (NaN unknown); None: not given

    def select(self, band=None, wob_band=None) -> np.ndarray:
        """Points of the grid inside the speed band and the W_ob band (each [low, high], inclusive; None: all)."""
        return _grid_select(self.wob, self.rpm, band, wob_band)


@dataclass
class ProbabilityFields:
    """A Monte Carlo probability map on its (W_ob, rpm) grid, shape ``(len(wob), len(rpm))`` (NaN unknown), and
    the per-sample flags behind it, shape ``(len(wob), len(rpm), samples)`` (1 yes, 0 no, NaN diverged)."""

    wob: np.ndarray
    rpm: np.ndarray
    p_severe: np.ndarray
    p_backward: np.ndarray
    severe: np.ndarray
    backward_whirl: np.ndarray
    contact: np.ndarray

    def probability(self, field: str) -> np.ndarray:
        """``p_severe``, ``p_backward``, ``p_contact`` or ``p_severe_contact`` (severe and in contact in the
        same sample: the impact-driven severe torsion) per point, over its valid samples."""
        if field in ("p_severe", "p_backward"):
            return getattr(self, field)
        flags = {"p_contact": self.contact, "p_severe_contact": self.severe * self.contact}[field]
        with np.errstate(invalid="ignore"):
            return np.nanmean(flags, axis=-1)

    def select(self, band=None, wob_band=None) -> np.ndarray:
        return _grid_select(self.wob, self.rpm, band, wob_band)


def _grid_select(wob, rpm, band, wob_band) -> np.ndarray:
    inside = lambda x, b: np.ones(x.size, bool) if b is None else (x >= b[0] - 1e-9) & (x <= b[1] + 1e-9)  # noqa: E731
    return inside(np.asarray(wob, float), wob_band)[:, None] & inside(np.asarray(rpm, float), band)[None, :]


@quantity
def first_torsional_hz(src, claim):
    lm = src.linear_model()
    return None if lm is None else lm["torsional_hz"][0]


@quantity
def lateral_modes_below_threshold(src, claim):
    lm = src.linear_model()
    return None if lm is None else int(lm["modes_below_threshold"]["y"])


@quantity
def mac_first_divergent_mode(src, claim):
    """First lateral mode (1-based) of ``claim['mesh']`` whose MAC falls below ``analysis.mac_converged``.

    When none of the compared modes does: one past the last of them if they reach beyond the
    interval the claim accepts (the mesh diverges later than the text says), else None (the
    compared modes cannot tell)."""
    mc = src.modal_convergence()
    if mc is None or claim["mesh"] not in mc["meshes"]:
        return None
    mac = mc["mac"][claim["mesh"]]
    bad = np.flatnonzero(mac < float(src.params.analysis["mac_converged"]))
    if bad.size:
        return int(bad[0]) + 1
    # none below among the compared modes: a verdict only where they reach past the accepted interval
    return int(mac.size) + 1 if mac.size > _interval(claim["value"])[1] else None


@quantity
def polynomial_max_residual(src, claim):
    lm = src.linear_model()
    return None if lm is None else float(lm["damping"]["polynomial"]["max_abs_residual_used"])


@quantity
def stability_limit_full_s(src, claim):
    """Smallest stability limit of the full-DOF runs given (each run's own model, Sec. 5.2 / App. D)."""
    limits = [m["stability_limit_s"] for m in src.full_runs() if "stability_limit_s" in m]
    return min(limits) if limits else None


@quantity
def stability_limit_reduced_s(src, claim):
    """Smallest stability limit of the reduced models of the time histories (one per W_ob)."""
    meta = src.reduced()
    limits = list((meta or {}).get("stability_limit_s", {}).values())
    return min(limits) if limits else None


@quantity
def dispersion_median_error_range(src, claim):
    """Per damping model, the median over the used modes of the maximum relative error at ``claim['delta']``."""
    summary = src.dispersion()
    if summary is None:
        return None
    vals = [float(v["median_max_error"]) for k, v in sorted(summary.items()) if k.endswith(f"/{claim['delta']:g}")]
    return vals or None


def _map(src, claim) -> MapFields | None:
    return src.map_fields(claim.get("damping", "rayleigh"))


def _share(mask, where) -> float | None:
    where = np.asarray(where, bool)
    return float(np.asarray(mask, bool)[where].mean()) if where.any() else None


@quantity
def map_severe_zone_recedes(src, claim):
    """Whether the severe zone shrinks with speed (:func:`drillstring.indicators.severe_zone_recedes` of the
    map's :func:`~drillstring.indicators.severe_onset`); None without a severe point."""
    from .indicators import severe_onset, severe_zone_recedes

    m = _map(src, claim)
    return None if m is None else severe_zone_recedes(severe_onset(m.wob, m.rpm, m.severe))


@quantity
def map_contact_fraction(src, claim):
    m = _map(src, claim)
    return None if m is None else _share(m.contact == 1, m.contact >= 0)


@quantity
def map_backward_fraction(src, claim):
    m = _map(src, claim)
    return None if m is None else _share(m.backward_whirl == 1, m.backward_whirl >= 0)


def _resonance(src, claim):
    """(map, known points, points whose linear steady unbalance orbit reaches the clearance); None without
    a map or without its linear orbit."""
    m = _map(src, claim)
    if m is None or m.linear_ratio is None:
        return None
    return m, m.contact >= 0, m.linear_ratio >= 1.0


@quantity
def map_contact_on_resonance_share(src, claim):
    """Share of the contact points whose linear steady unbalance orbit reaches the clearance."""
    r = _resonance(src, claim)
    if r is None:
        return None
    m, known, on = r
    return _share(on, known & (m.contact == 1))


@quantity
def map_contact_rate_on_minus_off(src, claim):
    """P(contact | linear orbit reaches the clearance) - P(contact | it does not); None where a set is empty."""
    r = _resonance(src, claim)
    if r is None:
        return None
    m, known, on = r
    a, b = _share(m.contact == 1, known & on), _share(m.contact == 1, known & ~on)
    return None if a is None or b is None else a - b


# ---------------------------------------------------------------- comparisons of the damping models
# Every quantity below reads the keys of its part (merged over the claim's): ``models`` (default: the
# three laws) or one ``model`` / ``damping``; it returns one value per model (a dict, which the order
# tests compare) or, with ``model``, one number.


def _per_model(claim, fn):
    """``{model: fn(model)}`` over the claim's models, one value for ``model:``; None if any is unknown."""
    if "model" in claim:
        return fn(claim["model"])
    out = {m: fn(m) for m in claim.get("models", claim.get("increasing", DAMPING_MODELS))}
    return None if any(v is None for v in out.values()) else out


def _ensemble_values(src, claim, model) -> np.ndarray | None:
    from .regimes import ensemble_key

    members = src.members(ensemble_key(claim["at"], model))
    if not members:
        return None
    vals = [m.get(claim["field"]) for m in members if not m.get("diverged")]
    vals = np.array([np.nan if v is None else float(v) for v in vals], float)
    return vals[np.isfinite(vals)] if np.isfinite(vals).any() else None


@quantity
def ensemble_median(src, claim):
    """Median over the seeded ensemble of case ``at`` of the regime record ``field`` (members that did not diverge)."""
    return _per_model(claim, lambda m: None if (v := _ensemble_values(src, claim, m)) is None else float(np.median(v)))


@quantity
def ensemble_share(src, claim):
    """Share of the ensemble's members (case ``at``) whose record ``field`` equals ``is``."""
    from .regimes import ensemble_key

    def share(model):
        members = [m for m in (src.members(ensemble_key(claim["at"], model)) or []) if not m.get("diverged")]
        return float(np.mean([m.get(claim["field"]) == claim["is"] for m in members])) if members else None
    return _per_model(claim, share)


@quantity
def ensemble_relative_spread(src, claim):
    """(largest - smallest) / mean of the models' ensemble medians of ``field`` at case ``at``: how far the laws differ."""
    med = ensemble_median(src, {k: v for k, v in claim.items() if k != "model"})
    if med is None:
        return None
    vals = np.array(list(med.values()), float)
    return float((vals.max() - vals.min()) / abs(vals.mean())) if vals.mean() != 0 else None


def _map_flag(m: MapFields, flag: str, torsion_level: float | None):
    """(flag per point, known points) of a dynamic map: severe, backward_whirl, contact, or impact_torsion
    (contact with S >= ``torsion_level``, the torsional vibration an impact induces)."""
    if flag == "resonance":  # the linear steady unbalance orbit reaches the clearance
        if m.linear_ratio is None:
            return None, None
        return m.linear_ratio >= 1.0, np.isfinite(m.linear_ratio)
    if flag == "impact_torsion":
        if m.severity_index is None:
            return None, None
        with np.errstate(invalid="ignore"):
            return (m.contact == 1) & (m.severity_index >= float(torsion_level)), (m.contact >= 0) & np.isfinite(m.severity_index)
    a = getattr(m, flag)
    return a == 1, a >= 0


@quantity
def map_band_share(src, claim):
    """Share of a dynamic map's known points in the speed ``band`` (rpm, inclusive; default all) and ``wob_band``
    showing ``flag`` (severe, backward_whirl, contact, impact_torsion with ``torsion_level``)."""
    def share(model):
        m = src.map_fields(model)
        if m is None:
            return None
        flag, known = _map_flag(m, claim["flag"], claim.get("torsion_level"))
        return None if flag is None else _share(flag, known & m.select(claim.get("band"), claim.get("wob_band")))
    return _per_model(claim, share)


@quantity
def map_band_share_ratio(src, claim):
    """``map_band_share`` of model ``numerator`` over that of ``denominator`` (None where the denominator is 0)."""
    base = {k: v for k, v in claim.items() if k not in ("model", "models")}
    a = map_band_share(src, {**base, "model": claim["numerator"]})
    b = map_band_share(src, {**base, "model": claim["denominator"]})
    return None if a is None or not b else a / b


@quantity
def map_flag_share_in_band(src, claim):
    """Share of the points showing ``flag`` that lie in the speed ``band``: where on the map the flag sits."""
    def share(model):
        m = src.map_fields(model)
        if m is None:
            return None
        flag, known = _map_flag(m, claim["flag"], claim.get("torsion_level"))
        return None if flag is None else _share(m.select(claim.get("band"), claim.get("wob_band")), known & flag)
    return _per_model(claim, share)


def _frf_measure(src, claim, model):
    """One FRF band measure of ``model`` at dispersion ``delta`` over the frequencies of ``window`` (Hz, [low, high);
    ``outside: true`` for the frequencies outside it), reduced by ``reduce`` (mean or max):
    ``width_prop`` / ``width_nonprop`` (relative band width, max / min - 1), ``gap`` (the non-prop edges'
    relative distance from the prop ones, drillstring.frf_analysis.FrfBands.gap)."""
    frf = src.frf()
    if frf is None or model not in frf["models"]:
        return None
    f = frf["frequency_hz"]
    lo, hi = claim.get("window", [f.min(), f.max() + 1.0])
    sel = (f >= lo) & (f < hi)
    if claim.get("outside"):
        sel = ~sel
    key = f"{model}/{float(claim['delta']):g}"
    p_lo, p_hi = frf["bands"][f"{key}/prop"]
    n_lo, n_hi = frf["bands"][f"{key}/nonprop"]
    values = {"width_prop": p_hi / p_lo - 1.0, "width_nonprop": n_hi / n_lo - 1.0,
              "gap": np.maximum(np.abs(n_hi - p_hi) / p_hi, np.abs(n_lo - p_lo) / p_lo)}[claim["measure"]]
    if not sel.any():
        return 0.0 if claim.get("reduce", "mean") == "max" else None
    return float(getattr(np, claim.get("reduce", "mean"))(values[sel]))


@quantity
def frf_band_measure(src, claim):
    """A measure of the FRF bands (see :func:`_frf_measure`) per damping model."""
    return _per_model(claim, lambda m: _frf_measure(src, claim, m))


@quantity
def frf_width_ratio(src, claim):
    """Mean non-prop over mean prop relative band width of a model in ``window`` at ``delta``: how much the
    off-diagonal terms of the random damping widen the band."""
    def ratio(model):
        a = _frf_measure(src, {**claim, "measure": "width_nonprop", "reduce": "mean"}, model)
        b = _frf_measure(src, {**claim, "measure": "width_prop", "reduce": "mean"}, model)
        return None if a is None or not b else a / b
    return _per_model(claim, ratio)


@quantity
def frf_width_end_over_start(src, claim):
    """Mean non-prop relative band width in ``window`` over that in ``start`` (Hz) at ``delta``."""
    def ratio(model):
        a = _frf_measure(src, {**claim, "measure": "width_nonprop", "reduce": "mean"}, model)
        b = _frf_measure(src, {**claim, "measure": "width_nonprop", "reduce": "mean", "window": claim["start"]}, model)
        return None if a is None or not b else a / b
    return _per_model(claim, ratio)


def _pmap_points(src, claim, model):
    """(probability map, selected points) of ``model``: speed ``band``, ``wob_band`` and, with ``resonance``
    true / false, the points whose linear steady unbalance orbit of the same law's dynamic map reaches /
    does not reach the clearance (the probability grid must lie on the map's)."""
    pm = src.pmap_fields(model)
    if pm is None:
        return None, None
    sel = pm.select(claim.get("band"), claim.get("wob_band"))
    if "resonance" in claim:
        m = src.map_fields(model)
        if m is None or m.linear_ratio is None:
            return None, None
        iw = [np.flatnonzero(np.isclose(m.wob, w)) for w in pm.wob]
        ir = [np.flatnonzero(np.isclose(m.rpm, r)) for r in pm.rpm]
        if any(i.size == 0 for i in iw + ir):
            return None, None
        on = m.linear_ratio[np.ix_([i[0] for i in iw], [i[0] for i in ir])] >= 1.0
        sel = sel & (on if claim["resonance"] else ~on)
    return pm, sel


@quantity
def pmap_stat(src, claim):
    """A statistic of a probability map over the selected points (:func:`_pmap_points`) of ``field``
    (``p_severe``, ``p_backward``, ``p_contact``, ``p_severe_contact``): ``reduce`` = mean, max, mixed
    (count of points with 0 < P < 1), mixed_share, never, always, or small (count with 0 < P <= 0.5)."""
    def stat(model):
        pm, sel = _pmap_points(src, claim, model)
        if pm is None:
            return None
        p = pm.probability(claim["field"])[sel]
        p = p[np.isfinite(p)]
        how = claim.get("reduce", "mean")
        if how in ("mean", "max"):
            return float(getattr(np, how)(p)) if p.size else None
        counts = {"mixed": (p > 0) & (p < 1), "never": p == 0, "always": p == 1, "small": (p > 0) & (p <= 0.5)}
        if how == "mixed_share":
            return float(np.mean(counts["mixed"])) if p.size else None
        return int(np.sum(counts[how]))
    return _per_model(claim, stat)


@quantity
def pmap_mean_difference(src, claim):
    """Mean of ``field`` over the points selected by ``first`` minus that over ``second`` (each a selection of
    :func:`_pmap_points`: band, wob_band, resonance)."""
    def diff(model):
        means = []
        for key in ("first", "second"):
            sub = {k: v for k, v in claim.items() if k not in ("first", "second", "band", "wob_band", "resonance")}
            means.append(pmap_stat(src, {**sub, **claim[key], "model": model, "reduce": "mean"}))
        return None if None in means else means[0] - means[1]
    return _per_model(claim, diff)


@quantity
def pmap_severe_given_contact_minus_without(src, claim):
    """P(severe | contact) - P(severe | no contact), pooled over the samples of the selected points: whether the
    impact raises (> 0) or lowers (< 0) the chance of severe torsion there."""
    def diff(model):
        pm, sel = _pmap_points(src, claim, model)
        if pm is None:
            return None
        sev, con = pm.severe[sel].ravel(), pm.contact[sel].ravel()
        ok = np.isfinite(sev) & np.isfinite(con)
        sev, con = sev[ok], con[ok] == 1
        if not con.any() or con.all():
            return None
        return float(sev[con].mean() - sev[~con].mean())
    return _per_model(claim, diff)


# ---------------------------------------------------------------- sources
class ResultFiles:
    """The results of one workflow size, read from the files named in ``files`` (role -> path).

    Roles: ``linear_model``, ``modal_convergence``, ``reduced`` (time histories with their
    ensembles), ``full/<case>_<model>`` (full-DOF runs), ``dispersion``, ``map_<damping>``, ``pmap_<damping>``
    (probability maps), ``frf_bands``.  A role not given reads as missing ("not computed").
    """

    def __init__(self, params, files: Mapping[str, str | Path]):
        self.params = params
        self.files = {k: Path(v) for k, v in files.items()}
        self._cache: dict[str, Any] = {}

    def _read(self, role, reader):
        if role not in self._cache:
            path = self.files.get(role)
            self._cache[role] = reader(path) if path is not None else None
        return self._cache[role]

    def linear_model(self):
        import json

        return self._read("linear_model", lambda p: json.loads(p.read_text()))

    def modal_convergence(self):
        from .provenance import read_npz

        def read(p):
            a, meta = read_npz(p)
            return {"meshes": meta["meshes"], "mac": {m: a[f"mac/{m}"] for m in meta["meshes"]}}
        return self._read("modal_convergence", read)

    def reduced(self):
        from .provenance import read_npz

        return self._read("reduced", lambda p: read_npz(p)[1])

    def members(self, case: str):
        meta = self.reduced()
        if meta is None:
            return None
        return meta.get("ensemble", {}).get("members", {}).get(case)

    def dispersion(self):
        from .provenance import read_npz

        return self._read("dispersion", lambda p: read_npz(p)[1]["summary"])

    def full_runs(self) -> list[dict]:
        """Metadata of every full-DOF run given (roles ``full/<case>_<model>``)."""
        from .provenance import read_npz

        return [self._read(role, lambda p: read_npz(p)[1]) for role in sorted(self.files) if role.startswith("full/")]

    def map_fields(self, damping: str):
        def read(p):
            import xarray as xr

            with xr.open_dataset(p, engine="h5netcdf") as d:
                lin = d["linear_radial_over_clearance"].values[0] if "linear_radial_over_clearance" in d else None
                S = np.where(d["diverged"].values[0] == 1, np.nan, d["severity_index"].values[0])
                return MapFields(d.wob.values, d.rpm.values, *(d[k].values[0].astype(int) for k in
                                 ("severe", "backward_whirl", "contact")), lin, S)
        return self._read(f"map_{damping}", read)

    def pmap_fields(self, damping: str):
        """The Monte Carlo probability map of ``damping`` (role ``pmap_<damping>``)."""
        def read(p):
            import xarray as xr

            with xr.open_dataset(p, engine="h5netcdf") as d:
                gone = d["sample_diverged"].values[0] == 1
                flag = lambda k: np.where(gone, np.nan, d[k].values[0].astype(float))  # noqa: E731
                return ProbabilityFields(d.wob.values, d.rpm.values, d["p_severe"].values[0], d["p_backward"].values[0],
                                         flag("sample_severe"), flag("sample_backward_whirl"), flag("sample_contact"))
        return self._read(f"pmap_{damping}", read)

    def frf(self):
        """The FRF bands of every law (role ``frf_bands``): frequencies, laws and (min, max) per law, delta, kind."""
        from .provenance import read_npz

        def read(p):
            a, meta = read_npz(p)
            models = [m for m in DAMPING_MODELS if f"{m}/deterministic" in a]
            bands = {k[: -len("/min")]: (a[k], a[k[: -len("/min")] + "/max"]) for k in a if k.endswith("/min")}
            return {"frequency_hz": a["frequency_hz"], "models": models, "bands": bands, "meta": meta}
        return self._read("frf_bands", read)

    def quantity(self, name: str, claim: Mapping):
        return QUANTITIES[name](self, claim)


class CandidateRun:
    """One run of the stabilizer study (:func:`drillstring.identification.run_points`) as a claims source:
    its ensembles at the claimed cases and its coarse Rayleigh map."""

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

    def linear_model(self):
        return None

    def pmap_fields(self, damping: str):
        return None

    def frf(self):
        return None

    def full_runs(self):
        return []

    def reduced(self):
        return None

    def modal_convergence(self):
        return None

    def dispersion(self):
        return None

    def quantity(self, name: str, claim: Mapping):
        return QUANTITIES[name](self, claim)


def print_verdicts(verdicts: Mapping[str, Verdict]) -> None:
    """Print each verdict as "claim: text / ours / verdict (reason)", the form every notebook shows."""
    for v in verdicts.values():
        print(f"{v.claim} ({v.section}{', used to identify the stabilizers' if v.used_for else ''})\n"
              f"    text:    {v.text}\n    ours:    {_show(v.ours)}\n    verdict: {v.verdict} ({v.reason})")
